//! `HarmonicResponse::at` against a 60-digit oracle at hostile points
//! (`tests/data/harmonic_beats/harmonic_hostile.py`): the beat nodes of a lightly
//! damped, detuned system (ζ = 1e-9, ω/ω₀ = 1.01, t = j·200π), where the steady state
//! and the transient cancel to 1e-6 of their size although the nodes are far apart. The
//! textbook sum lost 1796 units of `u(scale + S)` there before it checked the size of
//! its parts (the gate is the reference data's 16).
use serde_json::Value;
use vibration::{ClosedForm, MassSpringDamper, forcing::Harmonic};

fn units(row: &Value) -> [f64; 3] {
    let n = |k: &str| row[k].as_f64().unwrap();
    let s = MassSpringDamper::new(n("m"), n("c"), n("k")).unwrap();
    let r = s
        .harmonic_response(
            Harmonic::new(n("F0"), n("omega"), n("phi")).unwrap(),
            n("x0"),
            n("v0"),
        )
        .unwrap();
    let t = n("t");
    let got = r.at(t).unwrap();
    let (x, v, a) = (n("x"), n("v"), n("a"));
    let w0 = (n("k") / n("m")).sqrt();
    let f = n("F0") * (n("omega") * t + n("phi")).cos();
    let scale = x.hypot(v / w0);
    let sc = [
        scale,
        w0 * scale,
        (n("k") * x.abs() + n("c") * v.abs() + f.abs()) / n("m"),
    ];
    let sens = [n("S_x"), n("S_v"), n("S_a")];
    let u = f64::EPSILON / 2.0;
    let e = [got.x - x, got.v - v, got.a - a];
    let out = [0, 1, 2].map(|i| e[i].abs() / (u * (sc[i] + sens[i])));
    println!(
        "t {t:e} c {} x {:e} (exact {x:e}) units {:?}",
        n("c"),
        got.x,
        out
    );
    out
}

#[test]
fn harmonic_hostile_points() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/harmonic_beats/harmonic_hostile.jsonl"
    ))
    .unwrap();
    let mut worst = 0.0f64;
    for l in text.lines() {
        let row: Value = serde_json::from_str(l).unwrap();
        worst = worst.max(units(&row).iter().cloned().fold(0.0, f64::max));
    }
    println!("worst {worst}");
    assert!(worst <= 16.0, "worst error {worst} units of u(scale+S)");
}
