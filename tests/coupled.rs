//! The coupled chain's exact receptance: special cases in closed form, and an independent
//! finite-element discretisation (tests/support/fe.rs) converging to it.

#[path = "support/reference.rs"]
mod reference;
use reference::Reference;

#[path = "support/fe.rs"]
mod fe;
#[path = "support/figures.rs"]
mod figures;

use fe::LinkParams;
use figures::figure;
use transflex::{Complex, Error, Link, Pose};

transflex::chain! {
    pub struct Rod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.6),
    }
}

transflex::chain! {
    /// Two equal links; collinear they are one rod of length 1.6 m.
    pub struct EqualPair {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.8),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.8),
    }
}

transflex::chain! {
    pub struct DampedSingle {
        base: free,
        link(E = 210e9, rho = 7850.0, A = 3e-5, l = 0.45, eta = 0.01),
    }
}

transflex::chain! {
    pub struct MixedTwo {
        base: free,
        link(E = 70e9, rho = 2700.0, A = 1.2e-4, l = 0.55, eta = 0.004),
        link(E = 210e9, rho = 7850.0, A = 4e-5, l = 0.35),
    }
}

transflex::chain! {
    pub struct MixedThree {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
        link(E = 110e9, rho = 4430.0, A = 6e-5, l = 0.45, eta = 0.002),
        link(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.3),
    }
}

transflex::chain! {
    pub struct MixedFour {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5, eta = 0.001),
        link(E = 70e9, rho = 2700.0, A = 8e-5, l = 0.4),
        link(E = 200e9, rho = 8000.0, A = 3e-5, l = 0.35, eta = 0.003),
        link(E = 120e9, rho = 4500.0, A = 2e-5, l = 0.25),
    }
}

const AL: LinkParams = LinkParams { e: 70e9, rho: 2700.0, a: 1e-4, l: 0.8, eta: 0.0 };

/// `sin(k l) / (cos(k l) E* A k)` of a fixed-free rod.
fn fixed_free(p: LinkParams, w: f64, omega: f64) -> Complex<f64> {
    let e_star = Complex::new(p.e, p.e * p.eta);
    let k = (Complex::new((w * w + omega * omega) * p.rho, 0.0) / e_star).sqrt();
    (k * p.l).sin() / ((k * p.l).cos() * e_star * p.a * k)
}

fn rel(a: Complex<f64>, b: Complex<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn a_single_links_point_receptance_is_the_rods_closed_form() {
    // Fixed base: U(s) = sin(k s) / (E A k cos(k l)); free base: U(s) = -cos(k s) / (E* A k sin(k l)).
    let k = |p: LinkParams, w: f64, omega: f64| {
        (Complex::new((w * w + omega * omega) * p.rho, 0.0) / Complex::new(p.e, p.e * p.eta)).sqrt()
    };
    let fixed = LinkParams { l: 1.6, ..AL };
    let free = LinkParams { e: 210e9, rho: 7850.0, a: 3e-5, l: 0.45, eta: 0.01 };
    let mut worst = 0.0f64;
    for (omega, w) in [(0.0, 1500.0), (300.0, 4200.0), (2500.0, 9000.0)] {
        let pose = Pose::new([0.4], [omega]);
        for frac in [0.0, 0.3, 0.77, 1.0] {
            let (kf, s) = (k(fixed, w, omega), frac * fixed.l);
            let want = (kf * s).sin() / ((kf * fixed.l).cos() * fixed.e * fixed.a * kf);
            let got = Rod::new().point_receptance(&pose, w, Link(0).at(s)).unwrap();
            if want.norm() > 0.0 {
                worst = worst.max(rel(got, want));
            } else {
                assert_eq!(got, Complex::new(0.0, 0.0));
            }
            let (kd, s) = (k(free, w, omega), frac * free.l);
            let e_star = Complex::new(free.e, free.e * free.eta);
            let want = -(kd * s).cos() / ((kd * free.l).sin() * e_star * free.a * kd);
            worst =
                worst.max(rel(DampedSingle::new().point_receptance(&pose, w, Link(0).at(s)).unwrap(), want));
        }
    }
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
fn collinear_equal_links_are_one_long_rod() {
    let long = LinkParams { l: 1.6, ..AL };
    let mut worst = 0.0f64;
    for omega in [0.0, 150.0, 1200.0] {
        // All joints locked in line, the chain turning rigidly.
        let pose = Pose::rigid([0.3, 0.0], omega);
        for w in [100.0, 2100.0, 4321.0, 9000.0, 17_000.0] {
            let got = EqualPair::new().receptance(&pose, w).unwrap();
            worst = worst.max(rel(got, fixed_free(long, w, omega)));
            // The joint moves as the long rod's point s = 0.8: sin(k s) / (E A k cos(k L)).
            let k = ((w * w + omega * omega) * AL.rho / AL.e).sqrt();
            let joint = (k * 0.8).sin() / (AL.e * AL.a * k * (k * 1.6).cos());
            let got = EqualPair::new().point_receptance(&pose, w, Link(0).at(0.8)).unwrap();
            worst = worst.max((got.re - joint).abs() / joint.abs());
        }
    }
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
fn a_right_angle_elbow_at_rest_leaves_link_one_unloaded() {
    let pose = Pose::new([0.0, std::f64::consts::FRAC_PI_2], [0.0, 0.0]);
    for w in [700.0, 5000.0, 12_000.0] {
        let got = EqualPair::new().receptance(&pose, w).unwrap();
        assert!(rel(got, fixed_free(AL, w, 0.0)) < 1e-9);
        let joint = EqualPair::new().point_receptance(&pose, w, Link(0).at(0.8)).unwrap();
        assert!(joint.norm() < 1e-12 * got.norm(), "{joint}");
    }
}

#[test]
fn coupled_solver_refuses_bad_input() {
    let pose = Pose::new([0.0, 1.0], [10.0, 5.0]);
    let c = EqualPair::new();
    assert!(matches!(c.receptance(&pose, -1.0), Err(Error::NegativeFrequency { .. })));
    assert!(matches!(c.receptance(&pose, f64::NAN), Err(Error::NonFinite { .. })));
    assert!(matches!(c.point_receptance(&pose, 10.0, Link(2).at(0.1)), Err(Error::LinkOutOfRange { .. })));
    assert!(matches!(
        c.point_receptance(&pose, 10.0, Link(1).at(0.9)),
        Err(Error::PositionOutsideLink { .. })
    ));
    assert!(matches!(c.receptance(&Pose::new([f64::NAN, 0.0], [0.0; 2]), 1.0), Err(Error::NonFinite { .. })));
}

/// A point named on one chain (`Left::FORE`) given to another chain's solvers is refused, where
/// `Link(k)` is any chain's `k`-th link; both chains have a link of that index.
#[test]
fn a_point_of_another_chain_is_refused() {
    transflex::chain! {
        struct Left { link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0), link fore(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6) }
    }
    transflex::chain! {
        struct Right { link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0), link fore(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5) }
    }
    let pose = Pose::new([0.0, 1.0], [10.0, 0.0]);
    let another = |e| matches!(e, Err(Error::LinkOfAnotherChain { link: 1 }));
    let (left, right) = (Left::new(), Right::new());
    assert!(another(right.point_receptance(&pose, 10.0, Left::FORE.at(0.3)).map(|_| ())));
    assert!(another(right.mode_shape(&pose, 0, Left::FORE.at(0.3)).map(|_| ())));
    assert!(another(right.link_receptance(&pose, Left::FORE, 10.0).map(|_| ())));
    assert!(another(right.link_point_receptance(&pose, 10.0, Left::FORE.at(0.3)).map(|_| ())));
    assert!(another(right.link_modes::<2>(&pose, Left::FORE).map(|_| ())));
    assert!(another(right.modes::<2>(&pose).unwrap().shape(0, Left::FORE.at(0.3)).map(|_| ())));
    assert!(another(right.steady_state(&pose).unwrap().axial_force(Left::FORE.at(0.3)).map(|_| ())));
    // Its own constants, and `Link(1)`, are accepted; the link compares by index.
    assert!(right.point_receptance(&pose, 10.0, Right::FORE.at(0.3)).is_ok());
    assert!(right.point_receptance(&pose, 10.0, Link(1).at(0.3)).is_ok());
    assert!(left.point_receptance(&pose, 10.0, Left::FORE.at(0.3)).is_ok());
    assert_eq!(Left::FORE, Right::FORE);
    assert_eq!(Left::FORE, Link(1));
    let text = right.point_receptance(&pose, 10.0, Left::FORE.at(0.3)).unwrap_err().to_string();
    assert!(text.contains("another chain"), "{text}");
}

/// The last point of a `linspace` over a 0.8 m link, `0.8000000000000002`, is the link's end:
/// every solver that takes a point gives there exactly what it gives at `0.8`, in f64 and f32
/// (a position a few units of rounding outside the link is the end it is next to). A position
/// 1e-9 m beyond the end is outside.
#[test]
fn a_linspace_endpoint_is_the_links_end() {
    let (l, n) = (0.8, 11);
    let last = (0..=n).map(|i| i as f64 * (l / n as f64)).next_back().unwrap_or(l);
    assert_eq!(last, 0.8000000000000002);
    let c = EqualPair::new();
    let pose = Pose::new([0.0, 1.0], [100.0, 0.0]);
    let modes = c.modes::<2>(&pose).unwrap();
    let statics = c.steady_state(&pose).unwrap();
    let link_statics = c.link_steady_state(&pose, Link(1)).unwrap();
    for link in [Link(0), Link(1)] {
        let (end, past) = (link.at(l), link.at(last));
        assert_eq!(c.point_receptance(&pose, 3000.0, past), c.point_receptance(&pose, 3000.0, end));
        assert_eq!(modes.shape(1, past), modes.shape(1, end));
        assert_eq!(statics.displacement(past), statics.displacement(end));
        assert_eq!(statics.axial_force(past), statics.axial_force(end));
        let beyond = link.at(l + 1e-9);
        assert_eq!(
            c.point_receptance(&pose, 3000.0, beyond),
            Err(Error::PositionOutsideLink { s: l + 1e-9, length: l })
        );
        assert!(matches!(modes.shape(1, beyond), Err(Error::PositionOutsideLink { .. })));
    }
    assert_eq!(link_statics.displacement(last), link_statics.displacement(l));
    assert!(link_statics.displacement(l + 1e-9).is_err());
    // Slightly below the joint is the joint.
    assert_eq!(
        c.point_receptance(&pose, 3000.0, Link(1).at(-1e-17)),
        c.point_receptance(&pose, 3000.0, Link(1).at(0.0))
    );
    // In f32, an f32 linspace's last point, which overshoots 0.8f32 by one unit.
    let c32 = EqualPair::<f32>::new();
    let pose32 = pose.cast::<f32>();
    let last32 = (0..=3).map(|i| i as f32 * (0.8f32 / 3.0)).next_back().unwrap_or(0.8);
    assert!(last32 > 0.8f32, "{last32}");
    let (end, past) = (Link(1).at(0.8), Link(1).at(f64::from(last32)));
    assert_eq!(c32.point_receptance(&pose32, 3000.0, past), c32.point_receptance(&pose32, 3000.0, end));
    assert!(c32.point_receptance(&pose32, 3000.0, Link(1).at(0.8 + 1e-6)).is_err());
}

#[path = "support/rng.rs"]
mod rng;
use rng::Rng;

type Solver<const N: usize> = fn(&Pose<N>, f64) -> Result<Complex<f64>, Error>;

/// A random pose (angles, rates and accelerations) and frequency for the comparisons with FE.
fn pose_and_frequency<const N: usize>(rng: &mut Rng) -> (Pose<N>, f64) {
    let angles: [f64; N] = core::array::from_fn(|_| rng.range(-2.5, 2.5));
    let rates: [f64; N] = core::array::from_fn(|_| rng.range(-150.0, 150.0));
    let accelerations: [f64; N] = core::array::from_fn(|_| rng.range(-2000.0, 2000.0));
    (Pose::new(angles, rates).with_accelerations(accelerations), rng.range(1000.0, 9000.0))
}

/// Exact against FE at 2, 4, 8, 16, 32 elements per link for random poses and frequencies;
/// returns the worst relative error at the finest mesh and checks that refinement converges.
/// The first pose's errors at 2 to 16 elements are the figure `coupled.fe_receptance.<name>.by_mesh`.
fn against_fe<const N: usize>(
    name: &str,
    links: &[LinkParams],
    free: bool,
    exact: Solver<N>,
    rng: &mut Rng,
) -> f64 {
    let mut worst = 0.0f64;
    for sample in 0..4 {
        let (pose, w) = pose_and_frequency::<N>(rng);
        let (angles, rates, accelerations) = (pose.angles, pose.rates, pose.accelerations);
        let want = exact(&pose, w).unwrap();
        let errors: Vec<f64> = [2, 4, 8, 16, 32]
            .iter()
            .map(|&ne| rel(fe::receptance(links, free, &angles, &rates, &accelerations, w, ne).0, want))
            .collect();
        for pair in errors.windows(2) {
            assert!(
                pair[1] < pair[0] || pair[1] < 1e-9,
                "FE does not converge toward the exact solver: {errors:?}"
            );
        }
        worst = worst.max(errors[errors.len() - 1]);
        let shown: Vec<String> = errors.iter().map(|e| format!("{e:.1e}")).collect();
        eprintln!("  {N} link(s), w = {w:.0}: FE relative error by mesh 2/4/8/16/32: {}", shown.join(" "));
        if sample == 0 {
            figure(&format!("coupled.fe_receptance.{name}.by_mesh"), figures::errors(&errors[..4]));
        }
    }
    worst
}

#[test]
fn finite_elements_converge_to_the_exact_coupled_receptance() {
    let mut rng = Rng(2026);
    let al = |l, a, eta| LinkParams { e: 70e9, rho: 2700.0, a, l, eta };
    let st = |e, rho, l, a, eta| LinkParams { e, rho, a, l, eta };
    let mut worst = 0.0f64;
    worst = worst.max(against_fe::<1>(
        "damped_single",
        &[st(210e9, 7850.0, 0.45, 3e-5, 0.01)],
        true,
        |p, w| DampedSingle::new().receptance(p, w),
        &mut rng,
    ));
    worst = worst.max(against_fe::<2>(
        "equal_pair",
        &[al(0.8, 1e-4, 0.0), al(0.8, 1e-4, 0.0)],
        false,
        |p, w| EqualPair::new().receptance(p, w),
        &mut rng,
    ));
    worst = worst.max(against_fe::<2>(
        "mixed_two",
        &[al(0.55, 1.2e-4, 0.004), st(210e9, 7850.0, 0.35, 4e-5, 0.0)],
        true,
        |p, w| MixedTwo::new().receptance(p, w),
        &mut rng,
    ));
    worst = worst.max(against_fe::<3>(
        "mixed_three",
        &[al(0.6, 1e-4, 0.0), st(110e9, 4430.0, 0.45, 6e-5, 0.002), st(210e9, 7850.0, 0.3, 2e-5, 0.0)],
        false,
        |p, w| MixedThree::new().receptance(p, w),
        &mut rng,
    ));
    worst = worst.max(against_fe::<4>(
        "mixed_four",
        &[
            al(0.5, 1e-4, 0.001),
            al(0.4, 8e-5, 0.0),
            st(200e9, 8000.0, 0.35, 3e-5, 0.003),
            st(120e9, 4500.0, 0.25, 2e-5, 0.0),
        ],
        false,
        |p, w| MixedFour::new().receptance(p, w),
        &mut rng,
    ));
    eprintln!("coupled receptance vs FE (32 cubic elements per link): worst relative difference {worst:.1e}");
    figure("coupled.fe_receptance.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-6, "{worst:e}");
}

/// Point receptances at every joint (each link's tip, along its own axis: its tip value and the
/// inner tips carried along) against the finite elements' tip values at 32 elements per link.
#[test]
fn point_receptances_at_the_joints_match_finite_elements() {
    type Point<const N: usize> = fn(&Pose<N>, f64, transflex::Point) -> Result<Complex<f64>, Error>;
    fn check<const N: usize>(links: &[LinkParams], free: bool, exact: Point<N>, rng: &mut Rng) -> f64 {
        let mut worst = 0.0f64;
        for _ in 0..3 {
            let (pose, w) = pose_and_frequency::<N>(rng);
            let (angles, rates, accelerations) = (pose.angles, pose.rates, pose.accelerations);
            let (_, tips) = fe::receptance(links, free, &angles, &rates, &accelerations, w, 32);
            let theta: Vec<f64> =
                angles.iter().scan(0.0, |sum, a| Some(*sum + a).inspect(|t| *sum = *t)).collect();
            let size = tips.iter().fold(0.0f64, |m, t| m.max(t.norm()));
            for k in 0..N {
                let want = (0..k).fold(tips[k], |acc, m| acc + tips[m] * (theta[k] - theta[m]).cos());
                let got = exact(&pose, w, Link(k).at(links[k].l)).unwrap();
                worst = worst.max((got - want).norm() / size);
            }
        }
        worst
    }
    let mut rng = Rng(77);
    let al = |l, a, eta| LinkParams { e: 70e9, rho: 2700.0, a, l, eta };
    let st = |e, rho, l, a, eta| LinkParams { e, rho, a, l, eta };
    let worst = [
        check::<2>(
            &[al(0.55, 1.2e-4, 0.004), st(210e9, 7850.0, 0.35, 4e-5, 0.0)],
            true,
            |p, w, at| MixedTwo::new().point_receptance(p, w, at),
            &mut rng,
        ),
        check::<3>(
            &[al(0.6, 1e-4, 0.0), st(110e9, 4430.0, 0.45, 6e-5, 0.002), st(210e9, 7850.0, 0.3, 2e-5, 0.0)],
            false,
            |p, w, at| MixedThree::new().point_receptance(p, w, at),
            &mut rng,
        ),
        check::<4>(
            &[
                al(0.5, 1e-4, 0.001),
                al(0.4, 8e-5, 0.0),
                st(200e9, 8000.0, 0.35, 3e-5, 0.003),
                st(120e9, 4500.0, 0.25, 2e-5, 0.0),
            ],
            false,
            |p, w, at| MixedFour::new().point_receptance(p, w, at),
            &mut rng,
        ),
    ]
    .into_iter()
    .fold(0.0f64, f64::max);
    eprintln!(
        "point receptances at the joints vs FE (32 per link), of the largest tip value: worst {worst:.1e}"
    );
    figure("coupled.joint_receptances_vs_fe.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-6, "{worst:e}");
}

#[test]
fn coupled_and_decoupled_models_side_by_side() {
    let c = EqualPair::new();
    let ratio = |deg: f64, rate: f64, w: f64| {
        let pose = Pose::rigid([0.0, deg.to_radians()], rate);
        c.receptance(&pose, w).unwrap().norm() / c.link_receptance(&pose, Link(1), w).unwrap().norm()
    };
    // Collinear, the coupled tip is the long rod's: about three times as flexible at 2000 rad/s.
    let long = LinkParams { l: 1.6, ..AL };
    let expected = fixed_free(long, 2000.0, 0.0).norm() / fixed_free(AL, 2000.0, 0.0).norm();
    assert!((ratio(0.0, 0.0, 2000.0) - expected).abs() < 1e-9 * expected);
    // The elbow at 90 degrees isolates link 2 at rest; in rotation only the Coriolis coupling
    // through link 1 remains, and it grows with the rate.
    assert!((ratio(90.0, 0.0, 2000.0) - 1.0).abs() < 1e-12);
    let (slow, fast) = (ratio(90.0, 100.0, 2000.0) - 1.0, ratio(90.0, 1000.0, 2000.0) - 1.0);
    assert!(slow.abs() > 1e-7 && fast.abs() > 50.0 * slow.abs(), "{slow:e} {fast:e}");
    // In between, the joint transmits a fraction cos(phi) of the load into link 1.
    assert!(ratio(60.0, 0.0, 2000.0) > 1.1);
}

type Spectrum<const N: usize> = fn(&Pose<N>) -> Result<[Complex<f64>; 4], Error>;

/// The first four undamped eigenvalues against the FE spectrum on three meshes (elements per
/// link; finer for short, stiff chains whose fourth mode is high) at a random pose and rates;
/// checks the convergence and returns the error at the finest mesh.
fn spectrum_against_fe<const N: usize>(
    links: &[LinkParams],
    free: bool,
    exact: Spectrum<N>,
    meshes: [usize; 3],
    rng: &mut Rng,
) -> f64 {
    let angles: [f64; N] = core::array::from_fn(|_| rng.range(-2.5, 2.5));
    let rates: [f64; N] = core::array::from_fn(|_| rng.range(-150.0, 150.0));
    let lambda = exact(&Pose::new(angles, rates)).unwrap();
    let errors: Vec<f64> = meshes
        .iter()
        .map(|&ne| {
            let approx = fe::eigenvalues(links, free, &angles, &rates, ne);
            lambda.iter().zip(&approx).map(|(e, a)| (e - a).norm() / e.norm()).fold(0.0, f64::max)
        })
        .collect();
    for pair in errors.windows(2) {
        assert!(pair[1] < pair[0] || pair[1] < 1e-9, "FE spectrum does not converge: {errors:?}");
    }
    let shown: Vec<String> = errors.iter().map(|e| format!("{e:.1e}")).collect();
    eprintln!(
        "  {N} link(s): FE relative eigenvalue error (first 4) at {meshes:?} elements per link: {}",
        shown.join(" ")
    );
    figure(&format!("coupled.fe_spectrum.links_{N}.by_mesh"), figures::errors(&errors));
    errors[errors.len() - 1]
}

#[test]
fn finite_element_spectra_converge_to_the_exact_eigenvalues() {
    let mut rng = Rng(77);
    let al = |l, a| LinkParams { e: 70e9, rho: 2700.0, a, l, eta: 0.0 };
    let st = |e, rho, l, a| LinkParams { e, rho, a, l, eta: 0.0 };
    let mut worst = 0.0f64;
    worst = worst.max(spectrum_against_fe::<1>(
        &[st(210e9, 7850.0, 0.45, 3e-5)],
        true,
        |p| DampedSingle::new().eigenvalues(p),
        [8, 16, 32],
        &mut rng,
    ));
    worst = worst.max(spectrum_against_fe::<2>(
        &[al(0.55, 1.2e-4), st(210e9, 7850.0, 0.35, 4e-5)],
        true,
        |p| MixedTwo::new().eigenvalues(p),
        [4, 8, 16],
        &mut rng,
    ));
    worst = worst.max(spectrum_against_fe::<3>(
        &[al(0.6, 1e-4), st(110e9, 4430.0, 0.45, 6e-5), st(210e9, 7850.0, 0.3, 2e-5)],
        false,
        |p| MixedThree::new().eigenvalues(p),
        [2, 4, 8],
        &mut rng,
    ));
    worst = worst.max(spectrum_against_fe::<4>(
        &[al(0.5, 1e-4), al(0.4, 8e-5), st(200e9, 8000.0, 0.35, 3e-5), st(120e9, 4500.0, 0.25, 2e-5)],
        false,
        |p| MixedFour::new().eigenvalues(p),
        [2, 4, 8],
        &mut rng,
    ));
    eprintln!("coupled eigenvalues vs FE (finest meshes): worst relative difference {worst:.1e}");
    figure("coupled.fe_spectrum.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-6, "{worst:e}");
}

/// At a link's own clamped frequency (`sin(k l) = 0`: its block of the reduced tip-value system is
/// singular) the receptance comes from the whole system; it must continue the reduced solution
/// on either side.
#[test]
fn the_receptance_is_continuous_through_a_links_clamped_frequency() {
    // Link 1 of `MixedThree` (aluminium, 0.6 m) is clamped-clamped resonant at pi c / 0.6.
    let pose = Pose::new([0.3, 1.1, -0.6], [40.0, 0.0, 0.0]);
    let clamped = ((std::f64::consts::PI / 0.6) * (70e9f64 / 2700.0).sqrt()).hypot(0.0);
    // Omega = 40 rad/s shifts it: k^2 = rho (w^2 + Omega^2) / E.
    let clamped = (clamped * clamped - 40.0 * 40.0).sqrt();
    let at = |w: f64| MixedThree::new().receptance(&pose, w).unwrap();
    for h in [1e-3, 1e-5] {
        let (below, here, above) = (at(clamped * (1.0 - h)), at(clamped), at(clamped * (1.0 + h)));
        let middle = (below + above) * 0.5;
        // The second difference of a smooth curve: O(h^2) of the value (its curvature here, next
        // to a resonance, is about 80 w^-2).
        assert!((here - middle).norm() < 200.0 * h * h * here.norm(), "{h}: {here} vs {middle}");
    }
}

/// The transfer solve through the joints against the whole `3N x 3N` system, at random poses
/// (rates, accelerations) and frequencies of damped and undamped chains of 2 to 4 links, both
/// bases.
#[test]
fn the_transfer_solve_is_the_whole_system() {
    // The macro found every chain's coefficients to be the serial factors' products (checked as
    // the test compiles).
    const { assert!(Reference::<MixedTwo, 2, 6>::SERIAL && Reference::<EqualPair, 2, 6>::SERIAL) };
    const { assert!(Reference::<MixedThree, 3, 9>::SERIAL && Reference::<MixedFour, 4, 12>::SERIAL) };
    let mut rng = Rng(31);
    let mut worst = 0.0f64;
    for _ in 0..60 {
        let w = rng.range(100.0, 30_000.0);
        let p2 = Pose::new(
            [rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)],
            [rng.range(-200.0, 200.0), rng.range(-200.0, 200.0)],
        )
        .with_accelerations([rng.range(-3000.0, 3000.0), rng.range(-3000.0, 3000.0)]);
        let p3 = Pose::new(
            [rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)],
            [rng.range(-200.0, 200.0), 0.0, rng.range(-200.0, 200.0)],
        );
        let p4 = Pose::rigid([0.1, rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), 0.4], rng.range(0.0, 500.0));
        let pairs = [
            (
                MixedTwo::new().receptance(&p2, w),
                Reference::<MixedTwo, 2, 6>::receptance_whole_system(&p2, w),
            ),
            (
                EqualPair::new().receptance(&p2, w),
                Reference::<EqualPair, 2, 6>::receptance_whole_system(&p2, w),
            ),
            (
                MixedThree::new().receptance(&p3, w),
                Reference::<MixedThree, 3, 9>::receptance_whole_system(&p3, w),
            ),
            (
                MixedFour::new().receptance(&p4, w),
                Reference::<MixedFour, 4, 12>::receptance_whole_system(&p4, w),
            ),
        ];
        for (transfer, whole) in pairs {
            let (transfer, whole) = (transfer.unwrap(), whole.unwrap());
            worst = worst.max(rel(transfer, whole));
        }
    }
    eprintln!("transfer against whole system, 240 receptances: worst relative difference {worst:.1e}");
    figure("coupled.transfer_vs_whole_system.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-10, "{worst:e}");
}
