//! A base held by an axial spring, `base: spring(k = ...)`: `E A u'(0) = k u(0)`. The rod against
//! its closed forms (`k l tan(k l) = sigma l` with `sigma = k / (E A)`: frequencies, critical speed
//! and growth rate; receptance; steady state), its limits (a stiff spring is the fixed base, a
//! soft one the free base), and a two-link arm against the finite elements with the spring at
//! their base node (receptance, eigenvalues, steady state) and its time domain against its steady
//! state.

#[path = "../examples/support/chains.rs"]
mod chains;
#[path = "support/fe.rs"]
mod fe;
#[path = "support/figures.rs"]
mod figures;

use chains::FixedRod;
use fe::{LinkParams, Support};
use figures::figure;
use nalgebra::DVector;
use transflex::{Complex, Cycloidal, Damping, Error, Link, Motion, Pose, Start};

/// The spring's stiffness, N/m.
const K: f64 = 2e7;
const E: f64 = 70e9;
const RHO: f64 = 2700.0;
const A: f64 = 1e-4;
const L: f64 = 1.0;

transflex::chain! {
    /// The paper's rod held at the origin by an axial spring.
    pub struct SpringRod {
        base: spring(k = 2e7),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    /// The paper's rod on a spring a thousand times stiffer than the rod (`k l / E A = 2857`).
    pub struct StiffSpringRod {
        base: spring(k = 2e10),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    /// The paper's two-link arm on a spring.
    pub struct SpringArm {
        base: spring(k = 2e7),
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link fore(E = 210e9, rho = 7850.0, A = 4e-5, l = 0.6),
    }
}

fn c() -> f64 {
    (E / RHO).sqrt()
}

/// `sigma = k / (E A)`, 1/m.
fn sigma() -> f64 {
    K / (E * A)
}

/// The `n`-th root (from 0) of `x tan x = sigma l`, in `(n pi, n pi + pi/2)`, by bisection.
fn root(n: usize) -> f64 {
    let f = |x: f64| x * x.sin() - sigma() * L * x.cos();
    let (mut lo, mut hi) = (n as f64 * std::f64::consts::PI, (n as f64 + 0.5) * std::f64::consts::PI);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (f(hi) > 0.0) { hi = mid } else { lo = mid }
    }
    0.5 * (lo + hi)
}

/// The displacement at `s` per unit tip force: `U = a (cos k s + sigma sin(k s) / k)` with
/// `a = 1 / (E A (sigma cos k l - k sin k l))`, `k^2 = (w^2 + Omega^2) / c^2`.
fn receptance(w: f64, omega: f64, s: f64) -> f64 {
    let k = (w * w + omega * omega).sqrt() / c();
    let a = 1.0 / (E * A * (sigma() * (k * L).cos() - k * (k * L).sin()));
    a * ((k * s).cos() + sigma() * (k * s).sin() / k)
}

fn rel(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs()
}

#[test]
fn the_spring_held_rod_matches_its_closed_forms() {
    let rod = SpringRod::new();
    let (mut worst_w, mut worst_r) = (0.0f64, 0.0f64);
    // Frequencies: `w_n^2 = (c x_n / l)^2 - Omega^2`, below the critical speed `c x_0 / l`.
    let critical = c() * root(0) / L;
    for omega in [0.0, 0.3 * critical, 0.9 * critical] {
        let pose = Pose::new([0.2], [omega]);
        let got: [f64; 5] = rod.natural_frequencies(&pose).unwrap();
        for (n, w) in got.iter().enumerate() {
            let x = root(n);
            let want = ((c() * x / L).powi(2) - omega * omega).sqrt();
            worst_w = worst_w.max(rel(*w, want));
        }
        for w in [300.0, 2000.0, 7000.0, 20000.0] {
            for s in [0.0, 0.4, L] {
                let got = rod.point_receptance(&pose, w, Link(0).at(s)).unwrap();
                worst_r = worst_r.max(rel(got.re, receptance(w, omega, s)));
                assert_eq!(got.im, 0.0);
            }
            assert_eq!(
                rod.receptance(&pose, w).unwrap().re,
                rod.point_receptance(&pose, w, Link(0).at(L)).unwrap().re
            );
        }
    }
    eprintln!("spring-held rod: frequencies worst relative error {worst_w:.1e}, receptance {worst_r:.1e}");
    figure("spring.rod.frequencies.worst", format!("{worst_w:.1e}"));
    figure("spring.rod.receptance.worst", format!("{worst_r:.1e}"));
    assert!(worst_w < 1e-12 && worst_r < 1e-11, "{worst_w:e} {worst_r:e}");

    // The critical speed, `x_0 tan x_0 = sigma l` at `w = 0`, and past it the growth rate
    // `sqrt(Omega^2 - (c x_0 / l)^2)` and refusals.
    let got = rod.critical_speed(&[0.2]).unwrap();
    eprintln!("spring-held rod: critical speed {got:.6} rad/s, closed form {critical:.6}");
    // The count takes a frequency within `NEUTRAL_EIGENVALUE` (1e-12) of the spectrum's scale
    // `(pi c / l)^2` as diverging: the speed comes `1e-12 pi^2 / 2 x_0^2` early, 4e-12.
    assert!(rel(got, critical) < 1e-11, "{got} vs {critical}");
    let past = Pose::new([0.2], [1.5 * critical]);
    let mut rates = [0.0; 2];
    assert_eq!(rod.growth_rates(&past, &mut rates), Ok(1));
    let want = ((1.5 * critical).powi(2) - critical * critical).sqrt();
    assert!(rel(rates[0], want) < 1e-10, "{} vs {want}", rates[0]);
    assert!(matches!(rod.steady_state(&past), Err(Error::PastCriticalSpeed { .. })));
    assert!(matches!(rod.receptance(&past, 100.0), Err(Error::PastCriticalSpeed { .. })));
    // A spring does not drift: no rate below the critical speed.
    assert_eq!(rod.growth_rates(&Pose::new([0.2], [0.9 * critical]), &mut rates), Ok(0));
}

#[test]
fn the_spring_held_rods_steady_state_matches_the_closed_form() {
    // `u'' + beta^2 u = -beta^2 s`, `u = a cos(beta s) + b sin(beta s) - s`, `u'(0) = sigma u(0)`,
    // `u'(l) = 0`: `a = 2 sin^2(beta l / 2) / (sigma cos(beta l) - beta sin(beta l))`,
    // `b = (1 + sigma a) / beta`.
    let mut worst = 0.0f64;
    let critical = c() * root(0) / L;
    for omega in [10.0, 100.0, 0.3 * critical, 0.9 * critical] {
        let beta = omega / c();
        let half = (0.5 * beta * L).sin();
        let a = 2.0 * half * half / (sigma() * (beta * L).cos() - beta * (beta * L).sin());
        let b = (1.0 + sigma() * a) / beta;
        let u = |s: f64| a * (beta * s).cos() + b * (beta * s).sin() - s;
        let state = SpringRod::new().steady_state(&Pose::new([0.0], [omega])).unwrap();
        for s in [0.0, 0.25, 0.5, L] {
            worst = worst.max(rel(state.displacement(Link(0).at(s)).unwrap(), u(s)));
        }
        // The root force is the spring's: `E A u'(0) = k u(0)`.
        worst = worst.max(rel(state.root_forces()[0], K * a));
    }
    eprintln!("spring-held rod: steady state worst relative error {worst:.1e}");
    figure("spring.rod.steady_state.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
fn a_stiff_spring_is_the_fixed_base() {
    let pose = Pose::new([0.0], [800.0]);
    let stiff: [f64; 4] = StiffSpringRod::new().natural_frequencies(&pose).unwrap();
    let fixed: [f64; 4] = FixedRod::new().natural_frequencies(&pose).unwrap();
    for (s, f) in stiff.iter().zip(fixed) {
        // `x_n` moves from `(n + 1/2) pi` by about `(n + 1/2) pi / (sigma l)`: below 1e-3 here.
        let r = (f - s) / f;
        assert!(r > 0.0 && r < 1.2e-3, "{s} vs {f}");
    }
}

/// The arm's links for the finite elements.
fn arm() -> [LinkParams; 2] {
    [
        LinkParams { e: 70e9, rho: 2700.0, a: 1e-4, l: 1.0, eta: 0.0 },
        LinkParams { e: 210e9, rho: 7850.0, a: 4e-5, l: 0.6, eta: 0.0 },
    ]
}

#[test]
fn the_spring_held_arm_matches_the_finite_elements() {
    let arm_ = SpringArm::new();
    let links = arm();
    let base = Support::Spring(K);
    let (mut worst_r, mut worst_e) = (0.0f64, 0.0f64);
    for (angles, rates, accelerations) in [
        ([0.0, 0.0], [0.0, 0.0], [0.0, 0.0]),
        ([0.3, 1.1], [150.0, 0.0], [0.0, 0.0]),
        ([0.5, -0.8], [100.0, 80.0], [0.0, 0.0]),
        ([-0.4, 0.7], [120.0, -60.0], [300.0, 100.0]),
    ] {
        let pose = Pose::new(angles, rates).with_accelerations(accelerations);
        for w in [400.0, 3000.0, 9000.0] {
            let want = fe::receptance(&links, base, &angles, &rates, &accelerations, w, 32).0;
            let got = arm_.receptance(&pose, w).unwrap();
            worst_r = worst_r.max((got - want).norm() / want.norm());
        }
        // The finite elements' eigenvalues are of the gyroscopic system without accelerations.
        if accelerations == [0.0, 0.0] {
            let want = fe::eigenvalues(&links, base, &angles, &rates, 32);
            let got: [Complex<f64>; 4] = arm_.eigenvalues(&pose).unwrap();
            for (g, w) in got.iter().zip(&want) {
                worst_e = worst_e.max((g - w).norm() / w.norm());
            }
        }
    }
    eprintln!(
        "spring-held arm against 32 elements per link: receptance worst relative error {worst_r:.1e}, eigenvalues {worst_e:.1e}"
    );
    figure("spring.arm.fe_receptance.worst", format!("{worst_r:.1e}"));
    figure("spring.arm.fe_eigenvalues.worst", format!("{worst_e:.1e}"));
    assert!(worst_r < 1e-9 && worst_e < 1e-8, "{worst_r:e} {worst_e:e}");

    // The critical speed: where the finite elements' static stiffness turns indefinite.
    let critical = arm_.critical_speed(&[0.3, 1.1]).unwrap();
    let negatives = |rate: f64| fe::static_negative_eigenvalues(&links, base, &[0.3, 1.1], &[rate, 0.0], 32);
    assert_eq!(negatives(0.99 * critical), 0);
    assert!(negatives(1.01 * critical) > 0);
}

#[test]
fn the_spring_held_arm_starts_at_its_steady_state_in_the_time_domain() {
    // Turning rigidly at a constant rate, a simulation started at the steady state stays there:
    // its root forces are the steady state's (to the trial functions' convergence), the spring's
    // `k u(0)` among them.
    let arm_ = SpringArm::new();
    let pose = Pose::new([0.3, 1.1], [150.0, 0.0]);
    let steady = arm_.steady_state(&pose).unwrap().root_forces();
    fn worst<const M: usize>(pose: &Pose<2>, steady: &[f64; 2]) -> f64 {
        let mut sim = SpringArm::new().simulation::<M>(pose, Start::Steady, Damping::none()).unwrap();
        let mut worst = 0.0f64;
        for _ in 0..200 {
            sim.step(1e-5, pose, &[0.0, 0.0]).unwrap();
            for (got, want) in sim.root_forces().iter().zip(steady) {
                worst = worst.max(rel(*got, *want));
            }
        }
        worst
    }
    let by_m = [worst::<4>(&pose, &steady), worst::<8>(&pose, &steady), worst::<16>(&pose, &steady)];
    assert!(by_m[2] < by_m[1] && by_m[1] < by_m[0], "converging in trial functions: {by_m:?}");
    let worst = by_m[2];
    eprintln!(
        "spring-held arm: simulated root forces against the steady state, worst by 4/8/16 trial functions {}",
        figures::errors(&by_m)
    );
    figure("spring.arm.simulation_steady.by_trial_functions", figures::errors(&by_m));
    assert!(worst < 1e-8, "{worst:e}");
}

#[test]
fn the_spring_held_arm_moves_as_the_finite_elements_do() {
    // A cycloidal move with a tip force ramped up smoothly over 2 ms from rest, against the
    // finite elements (12 cubic elements per link, the spring at the base node) stepped by the
    // same trapezoidal rule.
    let motion = Cycloidal::new([0.0, 0.5], [0.8, -0.6], 5e-3).unwrap();
    let (dt, steps) = (5e-6, 1200);
    let force =
        |t: f64| if t < 2e-3 { 100.0 * (1.0 - (std::f64::consts::PI * t / 2e-3).cos()) } else { 200.0 };
    let mut sim =
        SpringArm::new().simulation::<16>(&motion.pose(0.0), Start::AtRest, Damping::none()).unwrap();
    let mut simulated = Vec::new();
    sim.run(&motion, |t, _| [0.0, force(t)], dt, steps, |s| simulated.push(s.tip_displacement())).unwrap();
    let links = arm();
    let at = |t: f64| {
        let p: Pose<2> = motion.pose(t);
        fe::time_domain(&links, Support::Spring(K), &p.angles, &p.rates, &p.accelerations, 12)
    };
    let start = at(0.0);
    let n = start.k.nrows();
    let (mut x, mut v, mut a) =
        (DVector::<f64>::zeros(n), DVector::<f64>::zeros(n), DVector::<f64>::zeros(n));
    let tip = |s: &fe::TimeDomain, x: &DVector<f64>| {
        s.tips.iter().zip(&s.along_tip).map(|(d, p)| x[*d] * p).sum::<f64>()
    };
    let mut elements = vec![tip(&start, &x)];
    for i in 1..=steps {
        let s = at(i as f64 * dt);
        (x, v, a) = fe::trapezoidal_step(&s, &(&s.load * force(i as f64 * dt) + &s.rigid), dt, (&x, &v, &a));
        elements.push(tip(&s, &x));
    }
    let size = elements.iter().fold(0.0f64, |m, u| m.max(u.abs()));
    let worst = simulated.iter().zip(&elements).fold(0.0f64, |m, (s, e)| m.max((s - e).abs())) / size;
    eprintln!(
        "spring-held arm along a move: tip displacement against the finite elements {worst:.1e} of its largest ({:.3} mm)",
        size * 1e3
    );
    figure("spring.arm.move_vs_fe.worst", format!("{worst:.1e}"));
    assert!(worst < 2e-5, "{worst:e}");
}

transflex::chain! {
    pub struct RigidSpringRod {
        base: spring(k = 1e300),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

#[test]
fn a_spring_of_1e300_is_the_fixed_base() {
    let pose = Pose::new([0.0], [300.0]);
    // k = 1e300 is the fixed base to rounding.
    let rigid: [f64; 3] = RigidSpringRod::new().natural_frequencies(&pose).unwrap();
    let fixed: [f64; 3] = FixedRod::new().natural_frequencies(&pose).unwrap();
    for (r, f) in rigid.iter().zip(fixed) {
        assert!(rel(*r, f) < 1e-12, "{r} vs {f}");
    }
    let w = 2500.0;
    let (r, f) =
        (RigidSpringRod::new().receptance(&pose, w).unwrap(), FixedRod::new().receptance(&pose, w).unwrap());
    assert!((r - f).norm() < 1e-12 * f.norm(), "{r} vs {f}");
    assert!(RigidSpringRod::new().steady_state(&pose).is_ok());
}
