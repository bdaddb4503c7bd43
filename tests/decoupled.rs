//! The paper's manipulators in its own (decoupled) model: every link an independent rod turning
//! at its absolute rate, fixed at its joint; link 1 with the chain's base condition.

#[path = "../examples/support/chains.rs"]
mod chains;
#[path = "support/figures.rs"]
mod figures;
#[path = "support/steady.rs"]
mod steady;

use figures::figure;

use chains::TwoLink;
use transflex::{Complex, Error, Link, Pose};

transflex::chain! {
    /// A free base under a three-link arm with mixed materials and damping.
    pub struct ThreeLink {
        base: free,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = 0.002),
        link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7),
        link hand(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.3, eta = 0.01),
    }
}

/// `tan(k l) / (E* A k)` (fixed base) or `-cot(k l) / (E* A k)` (free base).
fn closed_form(fixed: bool, w: f64, omega: f64, [e, rho, a, l, eta]: [f64; 5]) -> Complex<f64> {
    let e_star = Complex::new(e, e * eta);
    let k = (Complex::new((w * w + omega * omega) * rho, 0.0) / e_star).sqrt();
    // sin / cos rather than `tan`: num-complex's tan(x) = sin 2x / (cos 2x + cosh 2y) cancels
    // near the poles.
    let t = (k * l).sin() / (k * l).cos();
    if fixed { t / (e_star * a * k) } else { -Complex::new(1.0, 0.0) / (t * e_star * a * k) }
}

#[test]
fn each_link_turns_at_its_absolute_rate() {
    let pose = Pose::new([0.2, 1.1], [300.0, -120.0]);
    let links = [[70e9, 2700.0, 1e-4, 1.0, 0.0], [70e9, 2700.0, 1e-4, 0.6, 0.0]];
    let absolute = [300.0, 180.0];
    let (mut worst, mut worst_frequency) = (0.0f64, 0.0f64);
    for (i, (p, omega)) in links.into_iter().zip(absolute).enumerate() {
        for w in (1..300).map(|j| 37.0 * j as f64 + 0.5) {
            let got = TwoLink::new().link_receptance(&pose, Link(i), w).unwrap();
            let want = closed_form(true, w, omega, p);
            worst = worst.max((got - want).norm() / want.norm());
        }
        let f: [f64; 4] = TwoLink::new().link_natural_frequencies(&pose, Link(i)).unwrap();
        let c = (p[0] / p[1]).sqrt();
        for (n, got) in f.iter().enumerate() {
            let want = ((c * (2 * n + 1) as f64 * std::f64::consts::PI / (2.0 * p[3])).powi(2)
                - omega * omega)
                .sqrt();
            worst_frequency = worst_frequency.max((got - want).abs() / want);
            assert!((got - want).abs() / want < 1e-9, "link {i} mode {n}: {got} vs {want}");
        }
    }
    figure("decoupled.absolute_rates.receptance.worst", format!("{worst:.1e}"));
    figure("decoupled.absolute_rates.frequencies.worst", format!("{worst_frequency:.1e}"));
    assert!(worst < 1e-9, "{worst:e}");
    // Link 2 sees omega_1 + omega_2, not omega_2 alone: a different rate changes its answer.
    let other = Pose::new([0.2, 1.1], [300.0, 0.0]);
    let a = TwoLink::new().link_receptance(&pose, Link(1), 5000.0).unwrap();
    let b = TwoLink::new().link_receptance(&other, Link(1), 5000.0).unwrap();
    assert!((a - b).norm() > 1e-6 * a.norm());
}

#[test]
fn three_links_with_a_free_base_and_named_indices() {
    assert_eq!(
        (ThreeLink::LINKS, ThreeLink::UPPER, ThreeLink::FORE, ThreeLink::HAND),
        (3, Link(0), Link(1), Link(2))
    );
    let pose = Pose::new([0.0, 0.4, -0.3], [50.0, 20.0, -10.0]);
    let links =
        [[70e9, 2700.0, 1e-4, 1.0, 0.002], [70e9, 2700.0, 6e-5, 0.7, 0.0], [210e9, 7850.0, 2e-5, 0.3, 0.01]];
    let absolute = [50.0, 70.0, 60.0];
    for (i, (p, omega)) in links.into_iter().zip(absolute).enumerate() {
        let link = Link(i);
        for w in [10.0, 900.0, 12_345.0, 40_000.0] {
            let got = ThreeLink::new().link_receptance(&pose, link, w).unwrap();
            let want = closed_form(link != ThreeLink::UPPER, w, omega, p);
            assert!((got - want).norm() / want.norm() < 1e-9, "link {i} w {w}: {got} vs {want}");
        }
        let mut rates = [0.0; 2];
        let drifting = ThreeLink::new().link_growth_rates(&pose, link, &mut rates).unwrap();
        assert_eq!(drifting, usize::from(link == ThreeLink::UPPER), "only the free-base link drifts");
        if link == ThreeLink::UPPER {
            assert!((rates[0] - omega).abs() < 1e-6 * omega);
        }
    }
    assert_eq!(
        ThreeLink::new().link_steady_state(&pose, ThreeLink::UPPER),
        Err(Error::FreeBaseDrift { link: 0, rate: 50.0 })
    );
    // The hand, a steel rod of 0.3 m fixed at its joint, turns at 50 + 20 - 10 = 60 rad/s.
    let hand = ThreeLink::new().link_steady_state(&pose, ThreeLink::HAND).unwrap();
    let (ea, beta) = (210e9 * 2e-5, 60.0 / (210e9f64 / 7850.0).sqrt());
    let (force, tip) = (ea * steady::root_strain(beta, 0.3), steady::displacement(beta, 0.3, 0.3));
    assert!((hand.root_force() - force).abs() < 1e-12 * force, "{} vs {force}", hand.root_force());
    assert!((hand.tip_displacement() - tip).abs() < 1e-12 * tip, "{} vs {tip}", hand.tip_displacement());
    // The hand's modes computed once: the same frequencies and shapes as the one-shot calls, and
    // points of another link refused.
    let modes = ThreeLink::new().link_modes::<3>(&pose, ThreeLink::HAND).unwrap();
    let frequencies: [f64; 3] = ThreeLink::new().link_natural_frequencies(&pose, ThreeLink::HAND).unwrap();
    assert_eq!(modes.frequencies(), frequencies);
    for mode in 0..3 {
        let at = ThreeLink::HAND.at(0.17);
        let (once, one_shot) =
            (modes.shape(mode, at).unwrap(), ThreeLink::new().link_mode_shape(&pose, mode, at).unwrap());
        assert!((once - one_shot).norm() < 1e-13, "{once} vs {one_shot}");
    }
    assert!(matches!(modes.shape(0, ThreeLink::FORE.at(0.1)), Err(Error::LinkOutOfRange { link: 1, .. })));
    assert!(matches!(
        ThreeLink::new().link_receptance(&pose, Link(3), 1.0),
        Err(Error::LinkOutOfRange { link: 3, links: 3 })
    ));
}

transflex::chain! {
    /// A raw identifier as a link name: its constant is the unraw'd name in capitals.
    pub struct RawName {
        link r#fn(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

#[test]
fn raw_link_names_make_plain_constants_and_the_base_defaults_to_fixed() {
    assert_eq!(RawName::FN, Link(0));
    let mut rates = [0.0; 1];
    // Fixed by default: no drift mode.
    assert_eq!(RawName::new().growth_rates(&Pose::new([0.0], [10.0]), &mut rates), Ok(0));
}

/// A chain value is its type: `Copy`, `Default`, and equal to any other value of it in either
/// scalar (`Eq` with no bound on the scalar, which is not `Eq` itself).
#[test]
fn a_chain_value_is_plain_data() {
    fn plain<T: Copy + Default + Eq + std::fmt::Debug>() {}
    plain::<TwoLink>();
    plain::<TwoLink<f32>>();
    assert_eq!(TwoLink::<f64>::new(), TwoLink::default());
    assert_eq!(format!("{:?}", TwoLink::<f32>::new()), "TwoLink");
}
