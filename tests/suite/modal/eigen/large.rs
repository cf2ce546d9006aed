#![allow(clippy::needless_range_loop)]
#![allow(clippy::excessive_precision)]
//! More than 256 degrees of freedom, not a chain: the dense path on faer's
//! decompositions, the frequencies below `0.03 ω_max` refined by compensated Rayleigh
//! quotients.
use super::{omega, rel};
use nalgebra::{DMatrix, DVector};
use vibration::MdofSystem;
use vibration::modal::Modes;

/// A small deterministic generator (SplitMix64), uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `K += s (eᵢ − eⱼ)(eᵢ − eⱼ)ᵀ`.
fn spring(k: &mut DMatrix<f64>, i: usize, j: usize, s: f64) {
    k[(i, i)] += s;
    k[(j, j)] += s;
    k[(i, j)] -= s;
    k[(j, i)] -= s;
}

/// `n` masses (1..10 kg, with `n` random mass couplings keeping `M` diagonally
/// dominant) on a chain of springs (1..100 N/m) with `2n` extra springs between random
/// pairs: `M` and `K` dense-stored, symmetric positive definite, not a chain.
fn random_system(n: usize) -> (DMatrix<f64>, DMatrix<f64>) {
    let mut r = Rng(0x5eed);
    let mut m = DMatrix::from_fn(n, n, |i, j| if i == j { 1.0 + 9.0 * r.next() } else { 0.0 });
    for _ in 0..n {
        let (i, j) = (
            (r.next() * n as f64) as usize,
            (r.next() * n as f64) as usize,
        );
        if i != j {
            let c = 0.05 * r.next();
            m[(i, j)] += c;
            m[(j, i)] += c;
        }
    }
    let mut k = DMatrix::zeros(n, n);
    k[(0, 0)] = 1.0 + 99.0 * r.next();
    for i in 1..n {
        spring(&mut k, i - 1, i, 1.0 + 99.0 * r.next());
    }
    for _ in 0..2 * n {
        let (i, j) = (
            (r.next() * n as f64) as usize,
            (r.next() * n as f64) as usize,
        );
        if i != j {
            spring(&mut k, i, j, 10.0 * r.next());
        }
    }
    (m, k)
}

/// `max |aᵢⱼ|`.
fn max_abs(a: &DMatrix<f64>) -> f64 {
    a.iter().fold(0.0, |s, x| s.max(x.abs()))
}

/// Frequencies from `natural_frequencies` and `Modes::new` agree (the same path, with and
/// without shapes requested), the shapes are M-orthonormal to `1e-11` (`n ε κ`-sized
/// loss of orthogonality of a backward-stable eigensolver after `L⁻ᵀ`, κ(M) ≈ 10 here)
/// and the residuals `‖Kφⱼ − ωⱼ² Mφⱼ‖∞` are below `64 n ε ‖K‖max ‖φⱼ‖∞` (a backward
/// stable eigenpair of `L⁻¹KL⁻ᵀ`, mapped back through a well-conditioned `L`).
#[test]
fn random_dense_264_dof_shapes_and_frequencies() {
    // Past the 256 degrees of freedom where the large path starts.
    let n = 264;
    let (m, k) = random_system(n);
    let sys = MdofSystem::new(m.clone(), DMatrix::zeros(n, n), k.clone()).unwrap();
    let w = omega(&sys);
    let modes = Modes::new(&sys).unwrap();
    let wm: Vec<f64> = modes.frequencies().iter().map(|x| x.value()).collect();
    assert_eq!(w.len(), n);
    assert!(w.iter().all(|x| x.is_finite() && *x > 0.0));
    assert!(w.windows(2).all(|p| p[0] <= p[1]), "not ascending");
    for j in 0..n {
        assert!(
            rel(wm[j], w[j]) <= 1e-12,
            "ω_{j}: Modes {} vs {}",
            wm[j],
            w[j]
        );
    }
    let phi = modes.shapes();
    let mphi = &m * phi;
    let gram = phi.transpose() * &mphi;
    let off = max_abs(&(gram - DMatrix::<f64>::identity(n, n)));
    assert!(off <= 1e-11, "‖ΦᵀMΦ − I‖max = {off:e}");
    let kphi = &k * phi;
    let kmax = max_abs(&k);
    let mut worst = 0.0_f64;
    for j in 0..n {
        let l = wm[j] * wm[j];
        let res: DVector<f64> = kphi.column(j) - mphi.column(j) * l;
        let scale = kmax * phi.column(j).amax();
        let r = res.amax() / scale;
        worst = worst.max(r);
        assert!(
            r <= 64.0 * n as f64 * f64::EPSILON,
            "mode {j}: ‖Kφ − ω²Mφ‖∞ = {r:e} ‖K‖‖φ‖"
        );
    }
    assert!(worst.is_finite());
}

/// 300 unit masses on unit links with an extra 0.5 N/m spring between masses 149 and
/// 151 (not a chain). References: `tools/eigen_reference.py`, bisection at 60 digits
/// on the inertia of `K − λM` (to 40 digits), ω₀…ω₇ and the top two.
///
/// ω_max ≈ 2, so ω₀…ω₅ (≤ 0.0576 < 0.0316 ω_max) are refined: their compensated Rayleigh
/// quotients are accurate to a few ε relative (the shape's error, `ε λ_max / gap` ≈
/// 2e-12, enters squared); asserted to `16 ε`. The rest carry the eigensolver's
/// absolute error of a few `ε λ_max` in `ω²`: asserted `|δω| ≤ 8 ε ω_max² / ω`.
#[test]
fn coupled_uniform_chain_of_300_against_mpmath() {
    let n = 300;
    let m = DMatrix::<f64>::identity(n, n);
    let mut k = DMatrix::zeros(n, n);
    k[(0, 0)] = 1.0;
    for i in 1..n {
        spring(&mut k, i - 1, i, 1.0);
    }
    spring(&mut k, 149, 151, 0.5);
    let w = omega(&MdofSystem::new(m, DMatrix::zeros(n, n), k).unwrap());
    let low = [
        5.235913238728549835532157e-3,
        1.570841859369779049852184e-2,
        2.617747852970292053340207e-2,
        3.665321937116310344802885e-2,
        4.711398599046853630846983e-2,
        5.759618544062302186667253e-2,
        6.80431508597218094182835e-2,
        7.853500737462506922891212e-2,
    ];
    let top = [1.999972293211161574116795, 1.999972871209170199806418];
    let wmax = top[1];
    let eps = f64::EPSILON;
    let check = |j: usize, want: f64| {
        let refined = want < 0.0316 * wmax;
        let e = rel(w[j], want);
        let tol = if refined {
            16.0 * eps
        } else {
            8.0 * eps * wmax * wmax / (want * want)
        };
        eprintln!("ω_{j}: rel {:.2} ε (refined {refined})", e / eps);
        assert!(
            e <= tol,
            "ω_{j}: {:e} vs {want:e}, rel {e:.1e} > {tol:.1e}",
            w[j]
        );
    };
    for (j, &want) in low.iter().enumerate() {
        check(j, want);
    }
    check(n - 2, top[0]);
    check(n - 1, top[1]);
}
