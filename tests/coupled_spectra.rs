//! Free vibrations of the coupled chain: eigenvalues, natural frequencies, growth rates, mode
//! shapes and critical speeds against the special cases of MODEL section 5.

#[path = "../examples/support/chains.rs"]
mod chains;
#[path = "support/figures.rs"]
mod figures;

use std::f64::consts::PI;

use chains::{FixedRod, FreeRod};
use figures::figure;
use transflex::{Complex, Error, Link, Pose};

transflex::chain! {
    pub struct EqualPair {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.8),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.8),
    }
}

transflex::chain! {
    pub struct FreePair {
        base: free,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5),
    }
}

const C: f64 = 5091.750772173155;
const TOL: f64 = 1e-9;

#[test]
fn single_links_through_the_coupled_search_match_the_closed_forms() {
    for omega in [0.0, 100.0, 1000.0] {
        let pose = Pose::new([0.0], [omega]);
        let lambda: [Complex<f64>; 6] = FixedRod::new().eigenvalues(&pose).unwrap();
        for (n, l) in lambda.iter().enumerate() {
            let want = ((C * (2 * n + 1) as f64 * PI / 2.0).powi(2) - omega * omega).sqrt();
            // Re lambda = -Im w is zero for this conservative system up to the determinant's roundoff.
            assert!((l.im - want).abs() < TOL * want && l.re.abs() < 1e-7 * want, "fixed {n}: {l} vs {want}");
        }
        let lambda: [Complex<f64>; 6] = FreeRod::new().eigenvalues(&pose).unwrap();
        for (n, l) in lambda.iter().enumerate() {
            let want = ((C * (n + 1) as f64 * PI).powi(2) - omega * omega).sqrt();
            assert!((l.im - want).abs() < TOL * want, "free {n}: {l} vs {want}");
        }
    }
    let critical = FixedRod::new().critical_speed(&[0.0]).unwrap();
    assert!((critical - PI * C / 2.0).abs() < TOL * critical, "{critical}");
}

#[test]
fn collinear_equal_links_vibrate_as_one_long_rod() {
    let long = 1.6;
    for omega in [0.0, 300.0, 2000.0] {
        let pose = Pose::rigid([0.7, 0.0], omega);
        let w: [f64; 10] = EqualPair::new().natural_frequencies(&pose).unwrap();
        for (n, got) in w.iter().enumerate() {
            let want = ((C * (2 * n + 1) as f64 * PI / (2.0 * long)).powi(2) - omega * omega).sqrt();
            assert!((got - want).abs() < TOL * want, "Omega {omega}, mode {n}: {got} vs {want}");
        }
    }
    // Many at once: the search region is sized to hold them all, none missed at the top.
    let many: [f64; 80] = EqualPair::new().natural_frequencies(&Pose::at_rest()).unwrap();
    for (n, got) in many.iter().enumerate() {
        let want = C * (2 * n + 1) as f64 * PI / (2.0 * long);
        assert!((got - want).abs() < TOL * want, "mode {n} of 80: {got} vs {want}");
    }
    let critical = EqualPair::new().critical_speed(&[0.3, 0.0]).unwrap();
    assert!((critical - PI * C / (2.0 * long)).abs() < TOL * critical, "{critical}");
    // The first mode of the long rod, seen on link 1 and normalised by the larger tip value:
    // T_1 = sin(pi/4) > T_2 = 1 - sin(pi/4), so U_1(s) = sin(pi s / 2L) / sin(pi/4).
    let modes = EqualPair::new().modes::<3>(&Pose::at_rest()).unwrap();
    for s in [0.0, 0.2, 0.5, 0.8] {
        let u = EqualPair::new().mode_shape(&Pose::at_rest(), 0, Link(0).at(s)).unwrap();
        let want = (PI * s / (2.0 * long)).sin() / (PI / 4.0).sin();
        assert!((u - Complex::new(want, 0.0)).norm() < 1e-11, "s {s}: {u} vs {want}");
        // The computed-once modes give the same shape, for every mode and on both links.
        assert!((modes.shape(0, Link(0).at(s)).unwrap() - u).norm() < 1e-12);
        for mode in 0..3 {
            // Mode n of the long rod, sin((2n + 1) pi x / 2L), scaled by its larger tip value.
            let shape = |x: f64| ((2 * mode + 1) as f64 * PI * x / (2.0 * long)).sin();
            let scale = [shape(0.8), shape(1.6) - shape(0.8)]
                .into_iter()
                .fold(0.0, |m: f64, t| if t.abs() > m.abs() { t } else { m });
            let on_link_two = modes.shape(mode, Link(1).at(s)).unwrap();
            let want = (shape(0.8 + s) - shape(0.8)) / scale;
            assert!(
                (on_link_two - Complex::new(want, 0.0)).norm() < 1e-11,
                "mode {mode}, s {s}: {on_link_two}"
            );
        }
    }
}

/// The roots of `alpha tan(alpha) = ratio` (a fixed rod with a tip mass `m / ratio`), ascending.
fn tip_mass_roots(ratio: f64, count: usize) -> Vec<f64> {
    (0..count)
        .map(|n| {
            // One root in each (n pi, n pi + pi/2): bisection on alpha sin - ratio cos.
            let (mut a, mut b) = (n as f64 * PI + 1e-12, n as f64 * PI + PI / 2.0 - 1e-12);
            let f = |x: f64| x * x.sin() - ratio * x.cos();
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if f(a).signum() == f(m).signum() { a = m } else { b = m }
            }
            0.5 * (a + b)
        })
        .collect()
}

#[test]
fn a_right_angle_elbow_at_rest_is_a_tip_mass_rod_and_a_fixed_free_rod() {
    let l = 0.8;
    let mut want: Vec<f64> = tip_mass_roots(1.0, 10).into_iter().map(|a| a * C / l).collect();
    want.extend((0..10).map(|n| (2 * n + 1) as f64 * PI / 2.0 * C / l));
    want.sort_by(f64::total_cmp);
    let pose = Pose::new([0.4, PI / 2.0], [0.0, 0.0]);
    let w: [f64; 12] = EqualPair::new().natural_frequencies(&pose).unwrap();
    for (n, (got, want)) in w.iter().zip(&want).enumerate() {
        assert!((got - want).abs() < TOL * want, "mode {n}: {got} vs {want}");
    }
}

#[test]
fn the_free_chains_drift_and_its_relative_rate_make_complex_eigenvalues() {
    // A free base under two collinear links turning rigidly: a free-free rod of 1 m drifting at Omega.
    let mut rates = [0.0; 4];
    let pose = Pose::rigid([0.0, 0.0], 50.0);
    assert_eq!(FreePair::new().growth_rates(&pose, &mut rates), Ok(1));
    assert!((rates[0] - 50.0).abs() < 1e-6, "{rates:?}");
    let w: [f64; 3] = FreePair::new().natural_frequencies(&pose).unwrap();
    for (n, got) in w.iter().enumerate() {
        let want = ((C * (n + 1) as f64 * PI).powi(2) - 2500.0).sqrt();
        assert!((got - want).abs() < TOL * want, "{got} vs {want}");
    }
    // Its critical speed is where its first elastic mode diverges, (c pi / 1 m)^2 = Omega^2
    // (the drift is a rigid mode at any rate), and every solver refuses the pose past it,
    // naming the same speed.
    let critical = FreePair::new().critical_speed(&[0.0, 0.0]).unwrap();
    assert!((critical - PI * C).abs() < TOL * critical, "{critical}");
    let past = Pose::rigid([0.0, 0.0], 1.01 * PI * C);
    match FreePair::new().receptance(&past, 1000.0) {
        Err(Error::PastCriticalSpeed { critical, .. }) => {
            assert!((critical - PI * C).abs() < TOL * critical, "{critical}")
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(FreePair::new().natural_frequencies::<2>(&past), Err(Error::PastCriticalSpeed { .. })));
    assert!(FreePair::new().receptance(&Pose::rigid([0.0, 0.0], 0.99 * PI * C), 1000.0).is_ok());
    // A bent elbow with a relative joint rate: the frozen system is not conservative; its
    // eigenvalues leave the imaginary axis, the more so the faster the joint turns.
    let slow: [Complex<f64>; 2] =
        EqualPair::new().eigenvalues(&Pose::new([0.0, 1.0], [100.0, 20.0])).unwrap();
    let fast: [Complex<f64>; 2] =
        EqualPair::new().eigenvalues(&Pose::new([0.0, 1.0], [100.0, 200.0])).unwrap();
    // Re lambda grows in proportion to the relative rate (10 times the rate: 1.83 -> 18.2 1/s).
    let ratio = fast[0].re / slow[0].re;
    assert!(slow[0].re > 1.0 && (8.0..12.0).contains(&ratio), "{slow:?} {fast:?}");
    let conservative: [Complex<f64>; 2] =
        EqualPair::new().eigenvalues(&Pose::new([0.0, 1.0], [100.0, 0.0])).unwrap();
    assert!(conservative[0].re.abs() < 1e-6 * conservative[0].im, "{conservative:?}");
    eprintln!(
        "elbow 1 rad, Omega_1 = 100: lambda_1 = {} (omega_2 = 0), {} (20), {} (200)",
        conservative[0], slow[0], fast[0]
    );
    figure(
        "coupled_spectra.rigid_rotation.re_over_im",
        figures::error(conservative[0].re.abs() / conservative[0].im),
    );
}

#[test]
fn steady_state_of_collinear_links_is_the_long_rods_and_of_an_elbow_a_tip_mass_rods() {
    let (ea, long) = (70e9 * 1e-4, 1.6);
    for omega in [100.0, 1000.0, 3000.0] {
        // Collinear, turning rigidly: u(s) = sin(beta s) / (beta cos(beta L)) - s along 1.6 m.
        let beta = omega / C;
        let u = |s: f64| (beta * s).sin() / (beta * (beta * long).cos()) - s;
        let du = |s: f64| (beta * s).cos() / (beta * long).cos() - 1.0;
        let st = EqualPair::new().steady_state(&Pose::rigid([0.4, 0.0], omega)).unwrap();
        assert!(
            (st.tip_displacements()[0] - u(0.8)).abs() < TOL * u(0.8),
            "{} vs {}",
            st.tip_displacements()[0],
            u(0.8)
        );
        let own = u(1.6) - u(0.8);
        assert!((st.tip_displacements()[1] - own).abs() < TOL * own);
        assert!((st.root_forces()[0] - ea * du(0.0)).abs() < TOL * ea * du(0.0));
        assert!((st.root_forces()[1] - ea * du(0.8)).abs() < TOL * ea * du(0.8));
        assert!((st.displacement(Link(1).at(0.3)).unwrap() - (u(1.1) - u(0.8))).abs() < TOL * u(1.1));

        // A right-angle elbow: link 2 is a rod of its own (its base acceleration is across it);
        // link 1 carries link 2's centrifugal force m_2 Omega^2 (l_1 + u_1(l_1)) at its tip.
        let st = EqualPair::new().steady_state(&Pose::rigid([0.0, PI / 2.0], omega)).unwrap();
        let (l, m2) = (0.8, 2700.0 * 1e-4 * 0.8);
        let single = (beta * l).sin() / (beta * (beta * l).cos()) - l;
        assert!(
            (st.tip_displacements()[1] - single).abs() < TOL * single,
            "{} vs {single}",
            st.tip_displacements()[1]
        );
        let amplitude = ea / (ea * beta * (beta * l).cos() - m2 * omega * omega * (beta * l).sin());
        let tip = amplitude * (beta * l).sin() - l;
        assert!(
            (st.tip_displacements()[0] - tip).abs() < TOL * tip,
            "{} vs {tip}",
            st.tip_displacements()[0]
        );
    }
    let past = EqualPair::new().steady_state(&Pose::rigid([0.0, 0.0], 1.2 * PI * C / (2.0 * long)));
    assert!(matches!(past, Err(transflex::Error::PastCriticalSpeed { .. })), "{past:?}");
    let drifting = FreePair::new().steady_state(&Pose::rigid([0.0, 0.0], 10.0));
    assert_eq!(drifting, Err(Error::FreeBaseDrift { link: 0, rate: 10.0 }));
    // Link 1 turning at 10 rad/s and link 2 back at -10: link 1's guide turns, the chain drifts.
    let counter = FreePair::new().steady_state(&Pose::new([0.0, 0.5], [10.0, -10.0]));
    assert_eq!(counter, Err(Error::FreeBaseDrift { link: 0, rate: 10.0 }));
    let outer = FreePair::new().steady_state(&Pose::new([0.0, 0.5], [0.0, 7.0]));
    assert_eq!(outer, Err(Error::FreeBaseDrift { link: 1, rate: 7.0 }));
}

transflex::chain! {
    /// Link 2 (pi/2 m, A chosen so that alpha tan(alpha) = m1/m2 at alpha = 1): at a right-angle
    /// elbow at rest, link 1's first tip-mass frequency and link 2's first fixed-free frequency
    /// are both exactly c (rad/s): a coincident pair.
    pub struct CoincidentElbow {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link(E = 70e9, rho = 2700.0, A = 4.087688549950185e-5, l = core::f64::consts::FRAC_PI_2),
    }
}

#[test]
fn a_coincident_pair_of_frequencies_is_found_twice() {
    let pose = Pose::new([0.0, PI / 2.0], [0.0, 0.0]);
    let w: [f64; 6] = CoincidentElbow::new().natural_frequencies(&pose).unwrap();
    // The union of the tip-mass rod (alpha tan alpha = tan 1, w = alpha c / 1 m) and the
    // fixed-free rod of pi/2 m (w = (2n + 1) c).
    let mut want: Vec<f64> = tip_mass_roots(1.0f64.tan(), 6).into_iter().map(|a| a * C).collect();
    want.extend((0..6).map(|n| (2 * n + 1) as f64 * C));
    want.sort_by(f64::total_cmp);
    assert!((want[0] - C).abs() < 1e-9 * C && (want[1] - C).abs() < 1e-9 * C, "{want:?}");
    for (n, (got, want)) in w.iter().zip(&want).enumerate() {
        assert!((got - want).abs() < 1e-7 * want, "mode {n}: {got} vs {want}");
    }
}

transflex::chain! {
    /// Three unequal links of two materials.
    pub struct Mixed {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
        link(E = 110e9, rho = 4430.0, A = 6e-5, l = 0.45),
        link(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.3),
    }
}

transflex::chain! {
    /// Three links on a free base.
    pub struct FreeMixed {
        base: free,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5),
        link(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.4),
        link(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.25),
    }
}

#[path = "support/reference.rs"]
mod reference;
use reference::Reference;

#[path = "support/fe.rs"]
mod fe;
#[path = "support/rng.rs"]
mod rng;

/// Every solver says the same about a pose: past the critical speed each refuses it, below it
/// each answers. The verdict of the solvers is checked against an independent one: the number of
/// negative eigenvalues of the finite-element static stiffness (8 cubic elements per link), a
/// diverging elastic mode being one beyond a free base's drift.
#[test]
fn every_solver_agrees_on_whether_a_pose_is_past_the_critical_speed() {
    let al = |l, a| fe::LinkParams { e: 70e9, rho: 2700.0, a, l, eta: 0.0 };
    let steel = |l, a| fe::LinkParams { e: 210e9, rho: 7850.0, a, l, eta: 0.0 };
    let fixed_links = [
        al(0.6, 1e-4),
        fe::LinkParams { e: 110e9, rho: 4430.0, a: 6e-5, l: 0.45, eta: 0.0 },
        steel(0.3, 2e-5),
    ];
    let free_links = [al(0.5, 1e-4), al(0.4, 6e-5), steel(0.25, 2e-5)];
    let mut rng = rng::Rng(4242);
    let mut counts = [0usize; 2];
    let mut growth = [0usize; 2];
    for case in 0..40 {
        let free = case % 2 == 1;
        let links = if free { &free_links } else { &fixed_links };
        let angles = [rng.range(-1.5, 1.5), rng.range(-2.5, 2.5), rng.range(-2.5, 2.5)];
        let diverging = |rate: f64| {
            fe::static_negative_eigenvalues(links, free, &angles, &[rate, 0.0, 0.0], 8) > usize::from(free)
        };
        // The reference critical speed: where the FE static stiffness loses definiteness.
        let (mut lo, mut hi) = (1.0f64, 1e5f64);
        for _ in 0..40 {
            let mid = (lo * hi).sqrt();
            if diverging(mid) { hi = mid } else { lo = mid }
        }
        let critical = hi;
        // Rigid rotation between 0.2 and 3 times the critical speed, 1 % away from it.
        let mut factor = rng.range(0.2, 3.0);
        if (factor - 1.0).abs() < 0.01 {
            factor = 1.5;
        }
        let pose = Pose::rigid(angles, factor * critical);
        let past = diverging(factor * critical);
        assert_eq!(past, factor > 1.0, "case {case}: FE verdict at {factor} x {critical}");
        let verdicts = if free {
            let m = FreeMixed::new();
            [
                m.receptance(&pose, 500.0).err(),
                m.point_receptance(&pose, 500.0, Link(1).at(0.2)).err(),
                m.natural_frequencies::<2>(&pose).err(),
                m.eigenvalues::<2>(&pose).err(),
                m.modes::<2>(&pose).err(),
                m.mode_shape(&pose, 0, Link(0).at(0.1)).err(),
            ]
        } else {
            let m = Mixed::new();
            [
                m.receptance(&pose, 500.0).err(),
                m.point_receptance(&pose, 500.0, Link(1).at(0.2)).err(),
                m.natural_frequencies::<2>(&pose).err(),
                m.eigenvalues::<2>(&pose).err(),
                m.modes::<2>(&pose).err(),
                m.steady_state(&pose).err(),
            ]
        };
        for verdict in verdicts {
            match verdict {
                None => assert!(!past, "case {case}: answered past the critical speed ({factor})"),
                Some(Error::PastCriticalSpeed { critical: named, .. }) => {
                    assert!(past, "case {case}: refused below the critical speed ({factor})");
                    assert!((named - critical).abs() < 1e-5 * critical, "{named} vs {critical}");
                }
                Some(other) => panic!("case {case}: {other:?}"),
            }
        }
        if !free {
            assert!((Mixed::new().critical_speed(&angles).unwrap() - critical).abs() < 1e-5 * critical);
            // Growth rates: none below the critical speed (answered by the count, no scan). Past
            // it, the real ones number at most the FE stiffness's diverging directions and have
            // their parity: the determinant on the imaginary axis starts with the sign of the
            // static stiffness's and ends positive, and gyroscopic coupling can turn a pair of
            // divergences into a flutter (complex) pair or stabilise it, but not one alone.
            let mut rates = [0.0; 4];
            let found = Mixed::new().growth_rates(&pose, &mut rates).unwrap();
            let negative =
                fe::static_negative_eigenvalues(links, false, &angles, &[factor * critical, 0.0, 0.0], 8);
            if past {
                assert!(
                    found <= negative && found % 2 == negative % 2,
                    "case {case}: {found} rates, {negative} negative"
                );
                growth[usize::from(found > 0)] += 1;
            } else {
                assert_eq!(found, 0, "case {case}");
            }
        }
        counts[usize::from(past)] += 1;
    }
    eprintln!(
        "stability verdicts: {} poses below, {} past the critical speed ({} fixed-base ones with growth rates, {} with none)",
        counts[0], counts[1], growth[1], growth[0]
    );
    figure("coupled_spectra.stability_vs_fe.below", counts[0]);
    figure("coupled_spectra.stability_vs_fe.past", counts[1]);
    figure("coupled_spectra.stability_vs_fe.past_with_rates", growth[1]);
    figure("coupled_spectra.stability_vs_fe.past_without_rates", growth[0]);
    assert!(counts[0] > 8 && counts[1] > 8);
}

/// At and next to the critical speed every solver says the same, to the last bits of the rate;
/// far past it (or at absurd rates) the refusal is as quick as just past it; a frequency or rate
/// too large for `f64` is an error, not a resonance.
#[test]
fn solvers_agree_at_the_critical_speed_and_far_past_it() {
    for angles in [[0.0, 0.0], [0.0, 1.0]] {
        let critical = EqualPair::new().critical_speed(&angles).unwrap();
        for f in [1.0 - 1e-6, 1.0 - 1e-9, 1.0 - 1e-12, 1.0 - 1e-14, 1.0, 1.0 + 1e-12, 1.0 + 1e-6] {
            let pose = Pose::rigid(angles, f * critical);
            let verdicts = [
                EqualPair::new().receptance(&pose, 700.0).err(),
                EqualPair::new().natural_frequencies::<2>(&pose).err(),
                EqualPair::new().modes::<2>(&pose).err(),
                EqualPair::new().steady_state(&pose).err(),
            ];
            let first = verdicts[0];
            assert!(
                matches!(first, None | Some(Error::PastCriticalSpeed { .. })),
                "{angles:?} at {f}: {first:?}"
            );
            for v in verdicts {
                assert_eq!(v.is_some(), first.is_some(), "{angles:?} at {f}: {verdicts:?}");
            }
            if f >= 1.0 {
                assert!(first.is_some(), "{angles:?}: answered at {f} of the critical speed");
            }
            if f <= 1.0 - 1e-9 {
                assert!(first.is_none(), "{angles:?}: refused at {f} of the critical speed");
            }
        }
        for rate in [1e6, 1e12, 1e300] {
            assert!(matches!(
                EqualPair::new().receptance(&Pose::rigid(angles, rate), 700.0),
                Err(Error::PastCriticalSpeed { .. })
            ));
        }
    }
    assert!(matches!(
        EqualPair::new().receptance(&Pose::rigid([0.0, 1.0], 10.0), 1e300),
        Err(Error::NonFinite { .. })
    ));
    // A free base under an angular acceleration alone: the outer link's tangential inertia
    // pushes the base along its guide.
    let pushed =
        FreePair::new().steady_state(&Pose::new([0.0, 1.0], [0.0, 0.0]).with_accelerations([1.0, 0.0]));
    assert_eq!(pushed, Err(Error::FreeBaseDrift { link: 0, rate: 0.0 }));
}

/// Growth rates turning rigidly from half to ten times the critical speed (400 random poses of
/// a three-link arm on each base, angles at random): counted without a scan, every rate the scan
/// of the imaginary axis finds among them to 1e-9, and as many as the finite-element static
/// stiffness's diverging directions, or fewer by pairs (a gyroscopic system's real rates number at
/// most its static stiffness's negative eigenvalues, with their parity: the Hamiltonian–Krein
/// count; a free base's drift, a rate `Ω`, among both).
#[test]
fn growth_rates_far_past_the_critical_speed_against_the_finite_elements() {
    let link = |e, rho, a, l| fe::LinkParams { e, rho, a, l, eta: 0.0 };
    let fixed =
        [link(70e9, 2700.0, 1e-4, 0.6), link(110e9, 4430.0, 6e-5, 0.45), link(210e9, 7850.0, 2e-5, 0.3)];
    let free =
        [link(70e9, 2700.0, 1e-4, 0.5), link(70e9, 2700.0, 6e-5, 0.4), link(210e9, 7850.0, 2e-5, 0.25)];
    let mut rng = rng::Rng(1015);
    let (mut poses, mut unstable, mut rates, mut fewer, mut worst) = (0, 0, 0, 0, 0.0f64);
    macro_rules! poses_of {
        ($chain:ty, $links:expr, $free:expr) => {
            for case in 0..400 {
                let angles = [rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)];
                let critical = <$chain>::new().critical_speed(&angles).unwrap();
                let factor = 0.5 * 20.0f64.powf(rng.next());
                let pose = Pose::rigid(angles, factor * critical);
                let (mut got, mut want) = ([0.0; 32], [0.0; 32]);
                let found = <$chain>::new()
                    .growth_rates(&pose, &mut got)
                    .unwrap_or_else(|e| panic!("{} case {case}: {e}", stringify!($chain)));
                let scanned = Reference::<$chain, 3, 9>::growth_rates_by_scan(&pose, &mut want).unwrap();
                for w in &want[..scanned] {
                    let error = got[..found].iter().map(|g| (g - w).abs() / w).fold(f64::INFINITY, f64::min);
                    assert!(
                        error < 1e-9,
                        "{} case {case}: the scan's rate {w} not counted ({:?})",
                        stringify!($chain),
                        &got[..found]
                    );
                    worst = worst.max(error);
                }
                let negative = fe::static_negative_eigenvalues(
                    &$links,
                    $free,
                    &angles,
                    &[factor * critical, 0.0, 0.0],
                    8,
                );
                assert!(
                    found <= negative && found % 2 == negative % 2,
                    "{} case {case} at {factor:.2} x: {found} rates, {negative} negative",
                    stringify!($chain)
                );
                poses += 1;
                unstable += usize::from(found > 0);
                rates += found;
                fewer += usize::from(found < negative);
            }
        };
    }
    poses_of!(Mixed, fixed, false);
    poses_of!(FreeMixed, free, true);
    eprintln!(
        "growth rates from 0.5 to 10 times the critical speed: {poses} poses, {unstable} with rates, {rates} rates, {fewer} with fewer than the diverging directions (pairs turned complex), worst against the scan {worst:.1e}"
    );
    figure("coupled_spectra.growth_far_past.poses", poses);
    figure("coupled_spectra.growth_far_past.unstable", unstable);
    figure("coupled_spectra.growth_far_past.rates", rates);
    figure("coupled_spectra.growth_far_past.fewer", fewer);
    figure("coupled_spectra.growth_far_past.worst", format!("{worst:.1e}"));
    assert!(unstable > 400 && fewer > 0, "{unstable} unstable, {fewer} with fewer");
}
