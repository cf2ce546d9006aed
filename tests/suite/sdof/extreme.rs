//! The scalar models at the extremes of the floating-point range (no silently wrong
//! answer anywhere in it): each input against its exact value, computed with
//! mpmath at 1200 digits for the exact input doubles (free, forced, step and impulse
//! responses by superposing the exact characteristic roots and the exact steady state,
//! which at that precision cancels harmlessly), to within a few ulps times the
//! conditioning of the answer.

// The exact values are quoted with the 20 digits mpmath printed (rounded to the nearest
// double by the parser), so that they can be checked against the script's output.
#![allow(clippy::excessive_precision)]

use vibration::forcing::{Harmonic, Step};
use vibration::{
    ChainLink, ClosedForm, DampingRegime, MassSpringDamper, MdofSystem, ParallelRlc, QuarterCar,
    QuarterCarParameters, ScalarSystem, SecondOrderSystem, SeriesRlc, VibrationError,
};

/// The distance from `lib` to `exact` in units of the last place of `exact`.
fn ulps(lib: f64, exact: f64) -> f64 {
    if lib == exact {
        return 0.0;
    }
    let a = exact.abs();
    let ulp = f64::from_bits(a.to_bits() + 1) - a;
    (lib - exact).abs() / ulp
}

#[track_caller]
fn close(what: &str, lib: f64, exact: f64, max_ulps: f64) {
    let d = ulps(lib, exact);
    println!("{what:>44}: {lib:e} vs exact {exact:e} ({d:.2} ulp)");
    assert!(
        d <= max_ulps,
        "{what}: {lib:e} vs {exact:e}: {d} ulp > {max_ulps}"
    );
}

fn msd(m: f64, c: f64, k: f64) -> MassSpringDamper<f64> {
    MassSpringDamper::new(m, c, k).unwrap()
}

#[test]
fn regime_is_right_at_every_scale() {
    assert_eq!(msd(1.0, 1e160, 1.0).regime(), DampingRegime::Overdamped);
    assert_eq!(msd(1.0, 1.4e154, 1.0).regime(), DampingRegime::Overdamped);
    let s = msd(2.2250738585072014e-308, 5e-324, 3.0);
    assert_eq!(s.regime(), DampingRegime::Underdamped);
    let wd = s.damped_natural_frequency().expect("underdamped").value();
    close(
        "ω_d of (2.2e-308, 5e-324, 3)",
        wd,
        1.1611502276392736129e154,
        2.0,
    );
    let ld = s.log_decrement().expect("underdamped");
    close(
        "δ of (2.2e-308, 5e-324, 3)",
        ld,
        6.0076093772978762443e-170,
        4.0,
    );
    close(
        "ζ of (2.2e-308, 5e-324, 3)",
        s.damping_ratio(),
        9.5614072856218026857e-171,
        2.0,
    );
    // Exactly critical at any scale.
    for e in [-1000, -500, 0, 500, 1000] {
        let p = 2f64.powi(e);
        assert_eq!(
            msd(p, 2.0 * p, p).regime(),
            DampingRegime::Critical,
            "2^{e}"
        );
    }
}

#[test]
fn derived_quantities_without_spurious_overflow() {
    let s = msd(1e155, 1e155, 1e155);
    close("ζ of (1e155)³", s.damping_ratio(), 0.5, 0.0);
    close("c_c of (1e155)³", s.critical_damping(), 2e155, 0.0);
    close("Q of (1e155)³", s.quality_factor(), 1.0, 0.0);
    let s = msd(1e-160, 1e-160, 1e-160);
    close("ζ of (1e-160)³", s.damping_ratio(), 0.5, 0.0);
    close("Q of (1e-160)³", s.quality_factor(), 1.0, 0.0);
    let s = msd(1e-162, 1e-170, 1e-162);
    close(
        "ζ of (1e-162, 1e-170, 1e-162)",
        s.damping_ratio(),
        5.0000000000000001463e-9,
        1.0,
    );
    close(
        "Q of (1e-162, 1e-170, 1e-162)",
        s.quality_factor(),
        99999999.999999997074,
        1.0,
    );
    let s = MassSpringDamper::new(1e20_f32, 1e20, 1e20).unwrap();
    assert_eq!((s.damping_ratio(), s.quality_factor()), (0.5, 1.0));
    let s = msd(1e-200, 0.0, 1e120);
    close(
        "ω₀ of (1e-200, 0, 1e120)",
        s.natural_frequency().value(),
        9.9999999999999999895e159,
        1.0,
    );
    // The rate σ = c/2m when 2m overflows.
    close(
        "σ of (1e308, 1e308, 0)",
        msd(1e308, 1e308, 0.0).decay_rate(),
        0.5,
        0.0,
    );
}

#[test]
fn rlc_quality_factor_at_extremes() {
    // Issue order (L, R, C) = (5e-324, 0, 1e100): lossless, documented Q = +∞.
    assert_eq!(
        SeriesRlc::new(0.0, 5e-324, 1e100).unwrap().quality_factor(),
        f64::INFINITY
    );
    let q = SeriesRlc::new(1e-300, 1e-200, 1e200)
        .unwrap()
        .quality_factor();
    // One more rounding than the exact √(L/C)/R: the stored elastance 1/C.
    close(
        "Q of series (R, L, C) = (1e-300, 1e-200, 1e200)",
        q,
        9.9999999999999998112e99,
        2.0,
    );
    let q = SeriesRlc::new(1e300, 1e200, 1e-200)
        .unwrap()
        .quality_factor();
    close(
        "Q of series (1e300, 1e200, 1e-200)",
        q,
        9.9999999999999994131e-101,
        2.0,
    );
    let q = ParallelRlc::new(1e-150, 1e-250, 1e200)
        .unwrap()
        .quality_factor();
    close(
        "Q of parallel (1e-150, 1e-250, 1e200)",
        q,
        9.9999999999999996416e74,
        3.0,
    );
    // A lossless tank has conductance 0: Q = +∞.
    assert_eq!(
        ParallelRlc::lossless(1e-250, 1e200)
            .unwrap()
            .quality_factor(),
        f64::INFINITY
    );
}

#[test]
fn closed_forms_at_extremes() {
    // k/m underflows (1e-400), ω₀ = 1e-200 does not.
    let m = msd(1e200, 0.0, 1e-200)
        .free_response(1.0, 0.0)
        .unwrap()
        .at(1e200)
        .unwrap();
    close(
        "free (1e200, 0, 1e-200) x(1e200)",
        m.x,
        0.54030230586813973767,
        2.0,
    );
    close(
        "free (1e200, 0, 1e-200) v(1e200)",
        m.v,
        -8.4147098480789649884e-201,
        2.0,
    );
    // ζ = 5e159: the fast root 1e160 and its square are far out of reach of a naive form.
    let s = msd(1.0, 1e160, 1.0);
    let m = s.free_response(1.0, 0.0).unwrap().at(1.0).unwrap();
    close("free (1, 1e160, 1) x(1)", m.x, 1.0, 0.0);
    close(
        "free (1, 1e160, 1) v(1)",
        m.v,
        -9.9999999999999999347e-161,
        2.0,
    );
    let x = s
        .harmonic_response(Harmonic::cosine(1.0, 1.0).unwrap(), 0.0, 0.0)
        .unwrap();
    close(
        "harmonic (1, 1e160, 1) x(1)",
        x.at(1.0).unwrap().x,
        8.4147098480789650116e-161,
        4.0,
    );
    let x = s.impulse_response(1.0, 0.0).unwrap().at(1.0).unwrap().x;
    close(
        "impulse (1, 1e160, 1) x(1)",
        x,
        9.9999999999999999347e-161,
        2.0,
    );
    let x = s
        .step_response(Step::constant(1.0).unwrap())
        .unwrap()
        .at(1.0)
        .unwrap()
        .x;
    close(
        "step (1, 1e160, 1) x(1)",
        x,
        9.9999999999999999347e-161,
        2.0,
    );
}

#[test]
fn steady_state_at_extreme_damping_force() {
    let s = msd(1e-10, 1e300, 0.0);
    let r = s
        .harmonic_response(Harmonic::new(1.0, 1e300, 0.0).unwrap(), 0.0, 0.0)
        .unwrap();
    // −π/2 − 1e-10 (the phase of 1/(−mω² + icω) with cω = 1e600, mω² = 1e590).
    close(
        "steady_phase",
        r.steady_phase().unwrap(),
        -1.5707963268948966192,
        1.0,
    );
    // The exact amplitude 1e-600 underflows: 0 is the value, not an error.
    assert_eq!(r.steady_amplitude(), Ok(0.0));
    // The steady velocity ω|H|F₀ = 1e-300 is representable although |H| is not.
    let v = r.steady_state(0.0).unwrap();
    close("steady v(0)", v.v, 9.9999999999999994749e-301, 4.0);
}

#[test]
fn tiny_times_keep_the_forced_part() {
    let s = msd(1.0, 0.0, 1.0)
        .step_response(Step::constant(1e30).unwrap())
        .unwrap();
    for (t, exact) in [
        (1e-150, 5.0000000000000001624e-271),
        (1e-155, 5.0000000000000002425e-281),
        (1e-158, 5.0000000000000007439e-287),
        (1e-160, 4.9999999999999999858e-291),
        (1e-162, 4.9999999999999996403e-295),
    ] {
        close(
            &format!("step 1e30 at t = {t:e}"),
            s.at(t).unwrap().x,
            exact,
            2.0,
        );
    }
    let r = msd(1e-20, 0.0, 1e-20)
        .harmonic_response(Harmonic::new(1.0, 2.0, 0.0).unwrap(), 0.0, 0.0)
        .unwrap();
    close(
        "harmonic (1e-20, 0, 1e-20) at 1e-160",
        r.at(1e-160).unwrap().x,
        5.0000000000000001606e-301,
        2.0,
    );
    let r = msd(1e-20, 2e-21, 1e-20)
        .harmonic_response(Harmonic::new(1.0, 0.5, 0.3).unwrap(), 0.0, 0.0)
        .unwrap();
    close(
        "harmonic (1e-20, 2e-21, 1e-20) at 1e-162",
        r.at(1e-162).unwrap().x,
        4.776682445628029938e-305,
        2.0,
    );
}

fn car(scale: f64) -> QuarterCar<f64> {
    QuarterCar::new(QuarterCarParameters {
        sprung_mass: scale,
        unsprung_mass: scale,
        suspension_stiffness: scale,
        suspension_damping: 0.0,
        tyre_stiffness: scale,
        tyre_damping: 0.0,
    })
    .unwrap()
}

#[test]
fn quarter_car_at_extreme_scales() {
    // ω⁴ − 3ω² + 1 = 0: ω = (√5 ∓ 1)/2, for every common scale of the parameters.
    let (lo, hi) = (0.61803398874989484820, 1.6180339887498948482);
    for scale in [1e-160, 1.0, 1e200, 1e-300, 1e300] {
        let w = car(scale).natural_frequencies().unwrap();
        close(&format!("ω₁ at scale {scale:e}"), w[0].value(), lo, 2.0);
        close(&format!("ω₂ at scale {scale:e}"), w[1].value(), hi, 2.0);
        // At ω = 1/2: D = 5/16, body 16/5, wheel 12/5, travel 4/5, tyre 7/5.
        let r = car(scale).road_response(0.5).unwrap();
        close(&format!("body at scale {scale:e}"), r.body.re, 3.2, 4.0);
        close(&format!("wheel at scale {scale:e}"), r.wheel.re, 2.4, 4.0);
        close(
            &format!("travel at scale {scale:e}"),
            r.suspension_travel.re,
            0.8,
            4.0,
        );
        close(
            &format!("tyre at scale {scale:e}"),
            r.tyre_deflection.re,
            1.4,
            4.0,
        );
    }
}

#[test]
fn quarter_car_imaginary_parts_are_componentwise_accurate() {
    let car = QuarterCar::new(QuarterCarParameters {
        sprung_mass: 131.73680446052944,
        unsprung_mass: 11.561715890787287,
        suspension_stiffness: 6706.617123566539,
        suspension_damping: 7.712209033128827,
        tyre_stiffness: 88584.96792878566,
        tyre_damping: 0.0,
    })
    .unwrap();
    let r = car.road_response(0.1002113413471467).unwrap();
    // Im(Z_u/Z_r) = −kt cs ms² ω⁵/|D|²: a product of the inputs, conditioning ≈ 12.
    close("wheel.im", r.wheel.im, -3.3962200351830749281e-13, 16.0);
    close(
        "tyre_deflection.im",
        r.tyre_deflection.im,
        -3.3962200351830749281e-13,
        16.0,
    );
    close("body.im", r.body.im, -2.2741253931709837666e-8, 16.0);
    close(
        "suspension_travel.im",
        r.suspension_travel.im,
        -2.2740914309706319359e-8,
        16.0,
    );
    close("body.re", r.body.re, 1.0002135494147115555, 4.0);
    close("wheel.re", r.wheel.re, 1.0000162480499583996, 4.0);
}

#[test]
fn errors_say_what_happened() {
    // A static load on a damped free mass: unbounded drift, not undamped resonance.
    let r = msd(1.0, 0.5, 0.0)
        .harmonic_response(Harmonic::cosine(1.0, 0.0).unwrap(), 0.0, 0.0)
        .unwrap();
    for e in [
        r.steady_amplitude().map(|_| ()),
        r.steady_phase().map(|_| ()),
        r.steady_state(1.0).map(|_| ()),
        r.transient(1.0).map(|_| ()),
    ] {
        assert!(matches!(e, Err(VibrationError::Unbounded { .. })), "{e:?}");
    }
    // The total response exists: x = F₀/c·(t − m/c·(1 − e^{−ct/m})).
    let x = r.at(2.0).unwrap().x;
    close(
        "free mass pushed by F₀ = 1 at t = 2",
        x,
        2.0 * (2.0 - 2.0 * (1.0 - (-1.0f64).exp())),
        4.0,
    );
    // Undamped resonance keeps its own variant.
    let r = msd(1.0, 0.0, 4.0)
        .harmonic_response(Harmonic::cosine(1.0, 2.0).unwrap(), 0.0, 0.0)
        .unwrap();
    assert!(matches!(
        r.steady_amplitude(),
        Err(VibrationError::UndampedResonance { .. })
    ));
    // The quarter car's rigid-body modes at ω = 0.
    for (ks, kt) in [(0.0, 2e5), (2e4, 0.0)] {
        let car = QuarterCar::new(QuarterCarParameters {
            sprung_mass: 300.0,
            unsprung_mass: 40.0,
            suspension_stiffness: ks,
            suspension_damping: 1.5e3,
            tyre_stiffness: kt,
            tyre_damping: 0.0,
        })
        .unwrap();
        assert!(matches!(
            car.road_response(0.0),
            Err(VibrationError::Unbounded { .. })
        ));
        assert!(car.road_response(1.0).is_ok());
    }
    // An overflowing diagonal sum of a chain is an overflow, not non-finite input.
    let link = ChainLink {
        mass: 1.0,
        stiffness: f64::MAX,
        damping: 0.0,
    };
    assert!(matches!(
        MdofSystem::chain(&[link, link]),
        Err(VibrationError::Overflow {
            quantity: "chain stiffness matrix"
        })
    ));
    let link = ChainLink {
        mass: 1.0,
        stiffness: 1.0,
        damping: f64::MAX,
    };
    assert!(matches!(
        MdofSystem::chain(&[link, link]),
        Err(VibrationError::Overflow {
            quantity: "chain damping matrix"
        })
    ));
}
