//! No panic and no silent NaN from the structures module on arbitrary input, f64 and
//! f32: every builder, the exact stepper, response spectra and histories, and the modal
//! combinations return a finite value or a typed error.

use crate::common::wild;
use proptest::prelude::*;
use vibration::structures::{
    Beam, BeamProperties, BeamSupport, BuildingDamping, DenHartog, GroundMotion, NigamJennings,
    PeakSearch, ResponseSpectrum, ShearBuilding, Spring, Storey, TunedMassDamper, cqc,
    cqc_correlation, fixed_fixed_chain, response_history, spectral_ordinate, srss,
};
use vibration::{ChainLink, MassSpringDamper, Real, SecondOrderSystem};

fn builders<T: Real>(e: [f64; 6], idx: usize) -> Result<(), TestCaseError> {
    let t = |i: usize| T::lit(e[i % 6]);
    let links: Vec<ChainLink<T>> = (0..3)
        .map(|i| ChainLink {
            mass: t(i),
            stiffness: t(i + 1),
            damping: t(i + 2),
        })
        .collect();
    if let Ok(c) = fixed_fixed_chain(
        &links,
        Spring {
            stiffness: t(3),
            damping: t(4),
        },
    ) {
        let _ = c.natural_frequencies();
    }
    let storeys: Vec<Storey<T>> = (0..3)
        .map(|i| Storey {
            mass: t(i),
            stiffness: t(i + 3),
        })
        .collect();
    for damping in [
        BuildingDamping::None,
        BuildingDamping::Rayleigh {
            alpha: t(4),
            beta: t(5),
        },
    ] {
        if let Ok(b) = ShearBuilding::new(&storeys, damping) {
            let _ = b.natural_frequencies();
            let load = b.earthquake_load(t(5));
            prop_assert_eq!(load.len(), 3);
            if let Ok(d) = TunedMassDamper::new(t(0), t(1), t(2)) {
                let _ = (d.natural_frequency(), d.damping_ratio());
                if let Ok(w) = b.with_tuned_mass_damper(idx % 5, d) {
                    prop_assert_eq!(w.dof(), 4);
                }
            }
        }
    }
    if let Ok(d) = TunedMassDamper::den_hartog(t(0), t(1), t(2)) {
        prop_assert!(d.mass().finite() && d.stiffness().finite() && d.damping().finite());
        if let Ok(p) = MassSpringDamper::new(t(3), t(4), t(5)) {
            let _ = d.attach_to_sdof(&p);
        }
    }
    if let Ok(h) = DenHartog::new(t(0)) {
        let _ = (
            h.frequency_ratio(),
            h.damping_ratio(),
            h.peak_amplification(),
        );
    }
    let p = BeamProperties {
        length: t(0),
        flexural_rigidity: t(1),
        mass_per_length: t(2),
    };
    for support in [
        BeamSupport::SimplySupported,
        BeamSupport::Cantilever,
        BeamSupport::Clamped,
    ] {
        let _ = support.beta_l::<T>(idx % 50);
        if let Ok(b) = Beam::new(p, support, idx % 7) {
            let _ = (b.midspan_dof(), b.deflection_dof(idx), b.rotation_dof(idx));
            let _ = b.natural_frequencies();
            if let Ok(w) = b.exact_frequencies(3) {
                prop_assert!(w.iter().all(|x| x.value().finite()));
            }
            let _ = b.with_rayleigh_damping(t(3), t(4));
        }
    }
    let _ = Beam::new(p, BeamSupport::Cantilever, usize::MAX);
    Ok(())
}

fn spectra<T: Real>(
    dt: f64,
    samples: Vec<f64>,
    q: [f64; 4],
    factor: usize,
) -> Result<(), TestCaseError> {
    let samples: Vec<T> = samples.into_iter().map(T::lit).collect();
    let t = |i: usize| T::lit(q[i]);
    if let Ok(s) = NigamJennings::new(t(0), t(1), t(2)) {
        let (u, v) = s.step(t(3), t(3), t(3), t(3));
        let _ = (
            u,
            v,
            s.absolute_acceleration(u, v),
            s.transition(),
            s.input_weights(),
        );
    }
    let Ok(g) = GroundMotion::new(T::lit(dt), samples) else {
        return Ok(());
    };
    let _ = (
        g.peak_acceleration(),
        g.peak_displacement(),
        g.integrate_velocity(),
        g.times(),
    );
    let searches = [
        PeakSearch::Samples,
        PeakSearch::Subdivided { factor },
        PeakSearch::Subdivided { factor: usize::MAX },
    ];
    for search in searches {
        if let Ok(o) = spectral_ordinate(&g, t(0), t(1), search) {
            prop_assert!(
                o.sd.finite() && o.psa.finite() && o.paa.finite() && o.psv.finite(),
                "{o:?}"
            );
        }
        if let Ok(h) = response_history(&g, t(2), t(3), search) {
            prop_assert!(h.displacement.iter().all(|x| x.finite()));
        }
        if let Ok(s) = ResponseSpectrum::with_peak_search(&g, &[t(0), t(2)], &[t(1), t(3)], search)
        {
            prop_assert_eq!(s.ordinates().len(), 4);
            let _ = (s.get(1, 1), s.get(2, 0), s.curve(5).count());
        }
    }
    let _ = ResponseSpectrum::new(&g, &[], &[t(1)]);
    let _ = ResponseSpectrum::new(&g, &[t(0)], &[]);
    let peaks = [t(0), t(1), t(2)];
    for r in [
        srss(&peaks),
        cqc(&peaks, &[t(3), t(2), t(1)], &[t(0), t(1), t(2)]),
        cqc(&peaks, &[t(3)], &[t(0)]),
    ]
    .into_iter()
    .flatten()
    {
        prop_assert!(r.finite() && r >= T::zero());
    }
    if let Ok(r) = cqc_correlation(t(0), t(1), t(2), t(3)) {
        prop_assert!(r.finite() && (T::zero()..=T::one()).contains(&r), "{r}");
    }
    Ok(())
}

proptest! {
    #![proptest_config(crate::common::persisted(ProptestConfig::with_cases(300)))]

    #[test]
    fn structures_builders_never_panic_f64(e in proptest::array::uniform6(wild()), idx in 0usize..100) {
        builders::<f64>(e, idx)?;
    }

    #[test]
    fn structures_builders_never_panic_f32(e in proptest::array::uniform6(wild()), idx in 0usize..100) {
        builders::<f32>(e, idx)?;
    }

    #[test]
    fn spectra_never_panic_f64(dt in wild(), samples in proptest::collection::vec(wild(), 0..12),
                               q in proptest::array::uniform4(wild()), factor in 0usize..6) {
        spectra::<f64>(dt, samples, q, factor)?;
    }

    #[test]
    fn spectra_never_panic_f32(dt in wild(), samples in proptest::collection::vec(wild(), 0..12),
                               q in proptest::array::uniform4(wild()), factor in 0usize..6) {
        spectra::<f32>(dt, samples, q, factor)?;
    }
}
