//! The time domain against the frequency domain, the closed forms of MODEL section 6 and the
//! integrator's invariants.

#[path = "../examples/support/chains.rs"]
mod chains;
#[path = "support/fe.rs"]
mod fe;
#[path = "support/figures.rs"]
mod figures;
#[path = "support/harmonic.rs"]
mod harmonic;
#[path = "../examples/support/moves.rs"]
mod moves;
#[path = "support/steady.rs"]
mod steady;

use std::f64::consts::PI;

use chains::{FixedRod, TwoLink, UndampedThreeLink};
use figures::figure;
use harmonic::harmonic_response;
use nalgebra::{DMatrix, DVector};
use transflex::{
    Chain, ConstantRates, Cycloidal, Damping, Error, Link, Motion, Payload, Pose, Simulation, Start,
};

type Complex64 = transflex::Complex<f64>;

transflex::chain! {
    /// The two-link arm with a loss factor on each link.
    pub struct DampedTwoLink {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = 0.02),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6, eta = 0.01),
    }
}

transflex::chain! {
    pub struct FreePair {
        base: free,
        link(E = 210e9, rho = 7850.0, A = 2e-4, l = 0.8),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5),
    }
}

#[test]
fn harmonic_response_matches_the_receptance() {
    let rod = FixedRod::new();
    let pose = Pose::new([0.0], [1000.0]);
    let mut worst: f64 = 0.0;
    for w in [3000.0, 12000.0] {
        let exact = rod.receptance(&pose, w).unwrap();
        let sim = rod.simulation::<8>(&pose, Start::Steady, Damping::none()).unwrap();
        let response = harmonic_response(sim, w);
        let error = (response - exact).norm() / exact.norm();
        println!("rod, w = {w}: {response:.7e} against {exact:.7e}, relative error {error:.1e}");
        figure(&format!("motion.harmonic_response.rod.w_{w}"), format!("{error:.1e}"));
        worst = worst.max(error);
    }
    let arm = TwoLink::new();
    // Turning rigidly (the coefficients are constant in time), the joint bent.
    let pose = Pose::rigid([0.3, 1.2], 300.0);
    for w in [3000.0, 9000.0] {
        let exact = arm.receptance(&pose, w).unwrap();
        let sim = arm.simulation::<8>(&pose, Start::Steady, Damping::none()).unwrap();
        let response = harmonic_response(sim, w);
        let error = (response - exact).norm() / exact.norm();
        println!("two links, w = {w}: {response:.7e} against {exact:.7e}, relative error {error:.1e}");
        figure(&format!("motion.harmonic_response.two_links.w_{w}"), format!("{error:.1e}"));
        worst = worst.max(error);
    }
    assert!(worst < 1e-4, "worst relative error {worst:.2e}");
}

/// The eigenvalues of the discretised model, from its free response: one step of `dt` from every
/// unit state gives the step's propagator `P`, whose eigenvalues are the trapezoidal rule's
/// `z = (1 + lambda dt / 2) / (1 - lambda dt / 2)` of the model's `lambda = i w`; mapped back,
/// `lambda = (2 / dt)(z - 1)/(z + 1)`. Returns the frequencies `Im lambda > 0`, ascending, and
/// the frequencies the step itself reproduces, `arg(z) / dt`.
fn free_response_frequencies<const N: usize, const M: usize, C: Chain<N, Scalar = f64>>(
    pose: &Pose<N>,
    dt: f64,
) -> (Vec<f64>, Vec<f64>) {
    let z = propagator_eigenvalues::<N, M, C>(pose, dt, Damping::none());
    let one = Complex64::new(1.0, 0.0);
    let mut model: Vec<f64> =
        z.iter().map(|z| ((z - one) / (z + one) * (2.0 / dt)).im).filter(|w| *w > 1.0).collect();
    let mut stepped: Vec<f64> = z.iter().map(|z| z.arg() / dt).filter(|w| *w > 1e-3).collect();
    model.sort_by(f64::total_cmp);
    stepped.sort_by(f64::total_cmp);
    (model, stepped)
}

/// The eigenvalues of one step's propagator at a frozen pose: the step from every unit state
/// less the step from rest (the static loads make the step affine).
fn propagator_eigenvalues<const N: usize, const M: usize, C: Chain<N, Scalar = f64>>(
    pose: &Pose<N>,
    dt: f64,
    damping: Damping,
) -> Vec<Complex64> {
    let d = N * M;
    let motion = ConstantRates { angles: pose.angles, rates: pose.rates };
    let after_one_step = |q: [[f64; M]; N], v: [[f64; M]; N]| {
        let mut sim = Simulation::<N, M, C>::new(
            pose,
            Start::State { displacement: q, velocity: v },
            damping,
            Payload::NONE,
        )
        .unwrap();
        sim.step(dt, &motion.pose(dt), &[0.0; N]).unwrap();
        (*sim.coordinates(), *sim.velocities())
    };
    let (q0, v0) = after_one_step([[0.0; M]; N], [[0.0; M]; N]);
    let mut propagator = DMatrix::<f64>::zeros(2 * d, 2 * d);
    for col in 0..2 * d {
        let (mut q, mut v) = ([[0.0; M]; N], [[0.0; M]; N]);
        let unit = if col < d { &mut q } else { &mut v };
        unit[(col % d) / M][col % M] = 1.0;
        let (q, v) = after_one_step(q, v);
        for row in 0..d {
            let (k, j) = (row / M, row % M);
            propagator[(row, col)] = q[k][j] - q0[k][j];
            propagator[(d + row, col)] = v[k][j] - v0[k][j];
        }
    }
    propagator.complex_eigenvalues().iter().copied().collect()
}

#[test]
fn free_response_spectrum_matches_the_natural_frequencies() {
    let dt = 2e-6;
    let mut worst: f64 = 0.0;
    // The worst of each kind of chain, for the figures.
    let mut by_kind: Vec<(&str, f64)> = Vec::new();
    let mut check = |name: &'static str, model: &[f64], exact: &[f64]| {
        for (m, e) in model.iter().zip(exact) {
            let error = (m - e).abs() / e;
            println!("{name}: {m:.6} rad/s against {e:.6}, relative error {error:.1e}");
            worst = worst.max(error);
            match by_kind.iter_mut().find(|(kind, _)| *kind == name) {
                Some((_, w)) => *w = w.max(error),
                None => by_kind.push((name, error)),
            }
        }
    };
    let rod = FixedRod::new();
    let pose = Pose::new([0.0], [1000.0]);
    let (model, _) = free_response_frequencies::<1, 12, FixedRod>(&pose, dt);
    check("rod", &model[..3], &rod.natural_frequencies::<3>(&pose).unwrap());
    let arm = TwoLink::new();
    for pose in [Pose::rigid([0.3, 1.2], 300.0), Pose::new([0.0, PI / 2.0], [0.0, 0.0])] {
        let (model, _) = free_response_frequencies::<2, 12, TwoLink>(&pose, dt);
        check("two links", &model[..3], &arm.natural_frequencies::<3>(&pose).unwrap());
    }
    // The free base at rest: its drift is a zero frequency (not counted), the rest elastic.
    let pair = FreePair::new();
    let pose = Pose::new([0.4, -0.9], [0.0, 0.0]);
    let (model, _) = free_response_frequencies::<2, 12, FreePair>(&pose, dt);
    check("free base", &model[..3], &pair.natural_frequencies::<3>(&pose).unwrap());
    for (kind, w) in &by_kind {
        figure(&format!("motion.free_response.{}.worst", kind.replace(' ', "_")), format!("{w:.1e}"));
    }
    assert!(worst < 1e-5, "worst relative error {worst:.2e}");
}

/// The trapezoidal step reproduces a frequency `w` as `(2 / dt) atan(w dt / 2)`: second order.
#[test]
fn the_step_is_second_order_in_time() {
    let pose = Pose::rigid([0.3, 1.2], 300.0);
    let mut errors = Vec::new();
    for dt in [4e-5, 2e-5, 1e-5] {
        let (model, stepped) = free_response_frequencies::<2, 6, TwoLink>(&pose, dt);
        let error = (stepped[0] - model[0]).abs() / model[0];
        let predicted = (2.0 / dt) * (model[0] * dt / 2.0).atan();
        assert!(
            (stepped[0] - predicted).abs() < 1e-9 * model[0],
            "the step's dispersion is the trapezoidal rule's"
        );
        errors.push(error);
    }
    let orders: Vec<f64> = errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    println!("first frequency's error {errors:?}, orders {orders:.3?}");
    figure("motion.step_dispersion.errors", figures::errors(&errors));
    figure("motion.step_dispersion.orders", figures::orders(&orders, 2));
    assert!(orders.iter().all(|p| (p - 2.0).abs() < 0.05), "orders {orders:?}");
}

/// Convergence in the number of trial functions per link: the first three frequencies of the
/// two-link arm, and the static tip deflection under centrifugal load.
#[test]
fn convergence_in_trial_functions() {
    let arm = TwoLink::new();
    let pose = Pose::rigid([0.3, 1.2], 300.0);
    let exact = arm.natural_frequencies::<3>(&pose).unwrap();
    let statics = arm.steady_state(&pose).unwrap().tip_displacements();
    // Root forces from the links' equilibrium converge with the displacements; from the slopes,
    // slowly.
    let root = arm.steady_state(&pose).unwrap().root_forces();
    let worst =
        |forces: [f64; 2]| forces.iter().zip(&root).map(|(f, e)| (f - e).abs() / e.abs()).fold(0.0, f64::max);
    let sim = arm.simulation::<8>(&pose, Start::Steady, Damping::none()).unwrap();
    let (equilibrium, slopes) =
        (worst(sim.root_forces()), worst([0, 1].map(|k| sim.axial_force(Link(k).at(0.0)).unwrap())));
    println!("root forces, M = 8: from the equilibrium {equilibrium:.1e}, from the slopes {slopes:.1e}");
    figure("motion.root_forces.from_equilibrium", format!("{equilibrium:.1e}"));
    figure("motion.root_forces.from_slopes", format!("{slopes:.1e}"));
    assert!(equilibrium < 1e-7 && slopes > 1e-3);
    let (f2, s2) = at_trial_functions::<2>(&pose, &exact, &statics);
    let (f4, s4) = at_trial_functions::<4>(&pose, &exact, &statics);
    let (f8, s8) = at_trial_functions::<8>(&pose, &exact, &statics);
    println!(
        "frequencies' worst error M = 2, 4, 8: {f2:.2e} {f4:.2e} {f8:.2e}; orders {:.2} {:.2}",
        (f2 / f4).log2(),
        (f4 / f8).log2()
    );
    println!(
        "static tips' worst error M = 2, 4, 8: {s2:.2e} {s4:.2e} {s8:.2e}; orders {:.2} {:.2}",
        (s2 / s4).log2(),
        (s4 / s8).log2()
    );
    figure("motion.trial_functions.frequencies.errors", figures::errors(&[f2, f4, f8]));
    figure(
        "motion.trial_functions.frequencies.orders",
        figures::orders(&[(f2 / f4).log2(), (f4 / f8).log2()], 1),
    );
    figure("motion.trial_functions.static_tips.errors", figures::errors(&[s2, s4, s8]));
    figure(
        "motion.trial_functions.static_tips.orders",
        figures::orders(&[(s2 / s4).log2(), (s4 / s8).log2()], 1),
    );
    assert!(f8 < f4 && f4 < f2 && s8 < s4 && s4 < s2, "monotone convergence");
    assert!((f4 / f8).log2() > 2.5 && (s4 / s8).log2() > 2.5, "at least third order in M");
}

fn at_trial_functions<const M: usize>(pose: &Pose<2>, exact: &[f64; 3], statics: &[f64; 2]) -> (f64, f64) {
    let (model, _) = free_response_frequencies::<2, M, TwoLink>(pose, 1e-6);
    let frequencies = model.iter().zip(exact).map(|(m, e)| (m - e).abs() / e).fold(0.0, f64::max);
    let sim = TwoLink::new().simulation::<M>(pose, Start::Steady, Damping::none()).unwrap();
    let tips = sim.tip_values();
    let statics = tips.iter().zip(statics).map(|(t, e)| (t - e).abs() / e.abs()).fold(0.0, f64::max);
    (frequencies, statics)
}

/// MODEL section 6: a rod spun up suddenly, undeformed, oscillates about its steady state,
/// `u(s, t) = u_s(s) - sum_n a_n U_n(s) cos(w_n t)`.
#[test]
fn sudden_spin_up_oscillates_about_the_steady_state() {
    let (e, rho, l, omega) = (70e9_f64, 2700.0, 1.0, 1000.0);
    let (c, beta) = ((e / rho).sqrt(), omega / (e / rho).sqrt());
    let pose = Pose::new([0.0], [omega]);
    let mut sim = FixedRod::new().simulation::<12>(&pose, Start::AtRest, Damping::none()).unwrap();
    // The series, its coefficients by Simpson's rule on u_s.
    let modes: Vec<(f64, f64)> = (1..=40)
        .map(|n| {
            let kappa = (2 * n - 1) as f64 * PI / (2.0 * l);
            let samples = 2000;
            let h = l / samples as f64;
            let coefficient: f64 = (0..=samples)
                .map(|i| {
                    let s = i as f64 * h;
                    let weight = if i == 0 || i == samples {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    weight * h / 3.0 * steady::displacement(beta, l, s) * (kappa * s).sin()
                })
                .sum::<f64>()
                * 2.0
                / l;
            (coefficient * (kappa * l).sin(), ((c * kappa).powi(2) - omega * omega).sqrt())
        })
        .collect();
    let steady_tip = steady::displacement(beta, l, l);
    let exact = |t: f64| steady_tip - modes.iter().map(|(a, w)| a * (w * t).cos()).sum::<f64>();
    let motion = ConstantRates { angles: [0.0], rates: [omega] };
    let (mut worst, mut highest): (f64, f64) = (0.0, 0.0);
    sim.run(
        &motion,
        |_, _| [0.0],
        2e-7,
        20_000,
        |s| {
            worst = worst.max((s.tip_displacement() - exact(s.time())).abs());
            highest = highest.max(s.tip_displacement());
        },
    )
    .unwrap();
    println!(
        "sudden spin-up: tip within {:.1e} of the series (of u_s(l) = {steady_tip:.4e}); peak {:.4} u_s(l)",
        worst / steady_tip,
        highest / steady_tip
    );
    figure("motion.sudden_spin_up.worst", format!("{:.1e}", worst / steady_tip));
    figure("motion.sudden_spin_up.peak", format!("{:.4}", highest / steady_tip));
    assert!(worst < 1e-4 * steady_tip);
    assert!((highest / steady_tip - 2.0).abs() < 0.05, "the tip swings to about twice the steady deflection");
}

/// A slow spin-up follows the steady state at the instantaneous rate (with its rates and
/// accelerations: link 1's Euler term acts across its own axis, and loads link 2 through the joint).
#[test]
fn slow_spin_up_follows_the_steady_state() {
    let arm = TwoLink::new();
    let (final_rate, ramp) = (400.0, 0.05);
    // Smooth in rate and acceleration: Omega = final (3 x^2 - 2 x^3), x = t / ramp.
    let motion = move |t: f64| {
        let x = (t / ramp).clamp(0.0, 1.0);
        let rate = final_rate * x * x * (3.0 - 2.0 * x);
        let angle = final_rate * ramp * x * x * x * (1.0 - 0.5 * x);
        let acceleration = if x < 1.0 { final_rate * 6.0 * x * (1.0 - x) / ramp } else { 0.0 };
        Pose::new([angle, 0.8], [rate, 0.0]).with_accelerations([acceleration, 0.0])
    };
    let mut sim = arm.simulation::<8>(&motion(0.0), Start::AtRest, Damping::none()).unwrap();
    let (mut worst, mut reference, mut worst_force, mut force): (f64, f64, f64, f64) = (0.0, 0.0, 0.0, 0.0);
    sim.run(
        &motion,
        |_, _| [0.0; 2],
        2e-6,
        25_000,
        |s| {
            if s.time() > 0.2 * ramp {
                let steady = arm.steady_state(s.pose()).unwrap();
                let (exact, tips) = (steady.tip_displacements(), s.tip_values());
                let (exact_forces, forces) = (steady.root_forces(), s.root_forces());
                for k in 0..2 {
                    worst = worst.max((tips[k] - exact[k]).abs());
                    reference = reference.max(exact[k].abs());
                    worst_force = worst_force.max((forces[k] - exact_forces[k]).abs());
                    force = force.max(exact_forces[k].abs());
                }
            }
        },
    )
    .unwrap();
    println!(
        "slow spin-up: tips within {:.1e}, root forces within {:.1e} of the instantaneous steady state",
        worst / reference,
        worst_force / force
    );
    figure("motion.slow_spin_up.tips", format!("{:.1e}", worst / reference));
    figure("motion.slow_spin_up.root_forces", format!("{:.1e}", worst_force / force));
    assert!(worst < 2e-3 * reference && worst_force < 2e-3 * force);
}

/// Rigid rotation at a constant rate, undamped: the rotating frame's energy integral is conserved
/// over 10^5 steps.
#[test]
fn the_energy_integral_is_conserved() {
    let arm = TwoLink::new();
    let pose = Pose::rigid([0.3, 1.2], 300.0);
    let start = Start::State {
        displacement: [[1e-6, 0.0, 3e-7, 0.0], [0.0, 2e-7, 0.0, -1e-7]],
        velocity: [[0.0; 4]; 2],
    };
    let mut sim = arm.simulation::<4>(&pose, start, Damping::none()).unwrap();
    let motion = ConstantRates { angles: pose.angles, rates: pose.rates };
    let (dt, force) = (1e-6, [0.0, 5.0]);
    sim.apply_forces(&force).unwrap();
    let initial = sim.energy_integral();
    let mut worst: f64 = 0.0;
    sim.run(&motion, |_, _| force, dt, 100_000, |s| worst = worst.max((s.energy_integral() - initial).abs()))
        .unwrap();
    println!("energy integral: relative drift {:.1e} over 1e5 steps", worst / initial.abs());
    figure("motion.energy_integral.drift", format!("{:.1e}", worst / initial.abs()));
    assert!(worst < 1e-9 * initial.abs());
}

/// Viscous damping decays the free vibration at the designed rate: `loss_factor_at(eta, w1)`
/// acts on the elastic stiffness as the loss factor does, so the first mode's damping ratio is
/// `(eta / 2)(w_elastic / w1)^2`, `w_elastic` its frequency without the centrifugal softening
/// (the frequency domain's modal loss factor, exactly).
#[test]
fn damping_matches_the_loss_factor_at_its_frequency() {
    let pose = Pose::new([0.0], [1000.0]);
    let w1 = FixedRod::new().natural_frequencies::<1>(&pose).unwrap()[0];
    let elastic = FixedRod::new().natural_frequencies::<1>(&Pose::at_rest()).unwrap()[0];
    let eta = 0.02;
    let dt = 1e-6;
    let one = Complex64::new(1.0, 0.0);
    let lambda = propagator_eigenvalues::<1, 6, FixedRod>(&pose, dt, Damping::loss_factor_at(eta, w1))
        .iter()
        .map(|z| (z - one) / (z + one) * (2.0 / dt))
        .filter(|l| l.im > 1.0)
        .min_by(|a, b| a.im.total_cmp(&b.im))
        .unwrap();
    let zeta = -lambda.re / lambda.norm();
    let expected = eta / 2.0 * (elastic / w1).powi(2);
    println!("first mode damping ratio {zeta:.7} against {expected:.7}");
    figure("motion.loss_factor.damping_ratio", format!("{zeta:.7}"));
    figure("motion.loss_factor.expected", format!("{expected:.7}"));
    assert!((zeta - expected).abs() < 1e-4 * expected);
    // Mass-proportional: every mode of one link decays at `mass / 2`.
    let alpha = 200.0;
    let decay: Vec<f64> = propagator_eigenvalues::<1, 6, FixedRod>(&pose, dt, Damping::rayleigh(alpha, 0.0))
        .iter()
        .map(|z| (z - one) / (z + one) * (2.0 / dt))
        .filter(|l| l.im > 1.0 && l.im < 5e4)
        .map(|l| -l.re)
        .collect();
    println!("mass-proportional damping {alpha}: decay rates {decay:.6?} (alpha / 2 = {})", alpha / 2.0);
    let off = decay.iter().map(|d| (d - alpha / 2.0).abs() / (alpha / 2.0)).fold(0.0, f64::max);
    figure("motion.mass_proportional.decay_rates.worst", format!("{off:.0e}"));
    assert!(decay.len() >= 3 && decay.iter().all(|d| (d - alpha / 2.0).abs() < 1e-6 * alpha));
}

#[test]
fn bad_input_is_refused() {
    let arm = TwoLink::new();
    let pose = Pose::rigid([0.3, 1.2], 300.0);
    let mut sim = arm.simulation::<4>(&pose, Start::AtRest, Damping::none()).unwrap();
    assert_eq!(sim.step(0.0, &pose, &[0.0; 2]), Err(Error::TimeStep { dt: 0.0 }));
    assert_eq!(sim.step(-1e-6, &pose, &[0.0; 2]), Err(Error::TimeStep { dt: -1e-6 }));
    assert!(matches!(sim.step(1e-6, &pose, &[f64::NAN, 0.0]), Err(Error::NonFinite { .. })));
    assert!(matches!(
        sim.step(1e-6, &Pose::new([f64::INFINITY, 0.0], [0.0; 2]), &[0.0; 2]),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(sim.time(), 0.0, "a refused step leaves the state");
    assert!(matches!(sim.displacement(Link(2).at(0.1)), Err(Error::LinkOutOfRange { .. })));
    assert!(matches!(sim.axial_force(Link(1).at(0.7)), Err(Error::PositionOutsideLink { .. })));
    // Damping: a negative coefficient is refused as negative, a zero or negative matching
    // frequency as such, NaN as non-finite; each message says so.
    let refusal = |damping| arm.simulation::<4>(&pose, Start::AtRest, damping).err();
    assert_eq!(
        refusal(Damping::rayleigh(-100.0, 0.0)),
        Some(Error::NegativeDamping { what: "damping.mass", value: -100.0 })
    );
    assert_eq!(refusal(Damping::loss_factor_at(0.01, 0.0)), Some(Error::DampingFrequency { w: 0.0 }));
    assert_eq!(refusal(Damping::declared_loss_factors_at(-5.0)), Some(Error::DampingFrequency { w: -5.0 }));
    assert_eq!(
        refusal(Damping::rayleigh(0.0, f64::NAN)),
        Some(Error::NonFinite { what: "damping.stiffness" })
    );
    for (damping, says) in [
        (Damping::rayleigh(-100.0, 0.0), "`damping.mass` must be >= 0"),
        (Damping::loss_factor_at(-0.01, 100.0), "`damping.eta` must be >= 0"),
        (Damping::loss_factor_at(0.01, 0.0), "must be > 0 rad/s, got 0"),
        (Damping::loss_factor_at(0.01, f64::NAN), "`damping.w` is not finite"),
    ] {
        let text = refusal(damping).map(|e| e.to_string()).unwrap_or_default();
        assert!(text.contains(says), "{text}");
    }
    // Past the critical speed, `Start::Steady` is refused as `steady_state` is; other starts
    // simulate the divergence.
    let past = Pose::rigid([0.3, 1.2], 1.5 * arm.critical_speed(&[0.3, 1.2]).unwrap());
    assert!(matches!(
        arm.simulation::<4>(&past, Start::Steady, Damping::none()).err(),
        Some(Error::PastCriticalSpeed { .. })
    ));
    assert_eq!(
        arm.simulation::<4>(&past, Start::Steady, Damping::none()).err(),
        arm.steady_state(&past).err()
    );
    assert!(arm.simulation::<4>(&past, Start::AtRest, Damping::none()).is_ok());
    // A move's duration must be positive and finite, its angles finite.
    for duration in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(Cycloidal::new([0.0; 2], [1.0; 2], duration), Err(Error::Duration { .. })));
    }
    assert!(matches!(Cycloidal::new([f64::NAN, 0.0], [1.0; 2], 1.0), Err(Error::NonFinite { .. })));
    // A duration so short that the peak acceleration overflows.
    assert!(matches!(Cycloidal::new([0.0; 2], [1.0; 2], 1e-300), Err(Error::NonFinite { .. })));
    assert!(matches!(sim.apply_forces(&[0.0, f64::INFINITY]), Err(Error::NonFinite { .. })));
    // A free base turning has no static state to start from (as `steady_state`); at rest it does.
    let pair = FreePair::new();
    let turning = Pose::new([0.0, 0.0], [0.0, 10.0]);
    assert_eq!(
        pair.simulation::<4>(&turning, Start::Steady, Damping::none()).err(),
        pair.steady_state(&turning).err()
    );
    let at_rest =
        pair.simulation::<4>(&Pose::new([0.0, 0.0], [0.0, 0.0]), Start::Steady, Damping::none()).unwrap();
    assert_eq!(at_rest.tip_values(), [0.0; 2]);
}

/// A force at an inner tip enters as the frequency domain's tip force does at the last: the
/// derived load of the chain's tip force is the projection the simulation applies.
#[test]
fn tip_forces_on_every_link_follow_the_derived_projections() {
    let arm = TwoLink::new();
    let pose = Pose::rigid([0.3, 1.2], 0.0);
    // Static response to a unit force at the last tip: the receptance at w = 0.
    let dt = 1e-5;
    let damped = Damping::rayleigh(2.0 * 0.7 * 8000.0, 0.0);
    let mut slow = arm.simulation::<8>(&pose, Start::AtRest, damped).unwrap();
    slow.run(&|_| pose, |_, _| [0.0, 1.0], dt, 20_000, |_| {}).unwrap();
    let exact = arm.receptance(&pose, 0.0).unwrap().re;
    let error = (slow.tip_displacement() - exact).abs() / exact;
    println!("static tip response to the last tip's force: relative error {error:.1e}");
    figure("motion.static_response.last_tip", figures::error(error));
    assert!(error < 1e-12);
    // The inner tip's force of the same size along e_1 moves the inner tip by the inner link's
    // compliance alone (the outer link rides on it rigidly at rest).
    let mut inner = arm.simulation::<8>(&pose, Start::AtRest, damped).unwrap();
    inner.run(&|_| pose, |_, _| [1.0, 0.0], dt, 20_000, |_| {}).unwrap();
    let compliance = 1.0 / (70e9 * 1e-4);
    let error = (inner.tip_values()[0] - compliance).abs() / compliance;
    println!("static inner tip under its own force: relative error {error:.1e}");
    figure("motion.static_response.inner_tip", figures::error(error));
    assert!(error < 1e-12);
}

/// The cycloid's rates and accelerations are its angles' derivatives (central differences), and
/// it rests at both ends.
#[test]
fn the_cycloidal_move_is_consistent() {
    let m = Cycloidal::new([0.2, -1.0], [1.0, -0.8], 0.01).unwrap();
    let h = 1e-7;
    for i in 1..100 {
        let t = 0.01 * i as f64 / 100.0;
        let (before, at, after) = (m.pose(t - h), m.pose(t), m.pose(t + h));
        for j in 0..2 {
            let rate = (after.angles[j] - before.angles[j]) / (2.0 * h);
            let acceleration = (after.rates[j] - before.rates[j]) / (2.0 * h);
            assert!((rate - at.rates[j]).abs() < 1e-6 * (1.0 + at.rates[j].abs()), "rate at t = {t}");
            assert!(
                (acceleration - at.accelerations[j]).abs() < 1e-4 * (1.0 + at.accelerations[j].abs()),
                "at t = {t}"
            );
        }
    }
    assert_eq!(m.pose(-1.0), Pose::new([0.2, -1.0], [0.0, 0.0]));
    assert_eq!(m.pose(f64::NAN), Pose::new([0.2, -1.0], [0.0, 0.0]));
    assert_eq!(m.pose(0.02).angles, m.end());
    assert_eq!(m.pose(0.02).rates, [0.0; 2]);
}

/// A move with a tip force, every coefficient and load varying in time, against an independent
/// discretisation: the cubic finite elements of tests/support/fe.rs, built from d'Alembert's
/// principle with the position vector (the rigid motion's inertial loads from the rigid
/// acceleration of every point, none of the derived coefficients), integrated by the same rule.
#[test]
fn a_forced_move_agrees_with_finite_elements() {
    let links = [
        fe::LinkParams { e: 70e9, rho: 2700.0, a: 1e-4, l: 1.0, eta: 0.0 },
        fe::LinkParams { e: 70e9, rho: 2700.0, a: 1e-4, l: 0.6, eta: 0.0 },
    ];
    let motion = moves::cycloidal(6e-3).unwrap();
    let pulse = |t: f64| if t < 1e-3 { 100.0 * (PI * t / 1e-3).sin().powi(2) } else { 0.0 };
    let (dt, steps) = (2e-6, 4000);
    let times: Vec<f64> = (0..=steps).map(|n| n as f64 * dt).collect();
    let mut modal = Vec::new();
    let mut sim = TwoLink::new().simulation::<12>(&motion.pose(0.0), Start::AtRest, Damping::none()).unwrap();
    sim.run(&motion, |t, _| [0.0, pulse(t)], dt, steps, |s| modal.push(s.tip_displacement())).unwrap();
    let size = modal.iter().fold(0.0, |m: f64, u| m.max(u.abs()));
    let mut errors = Vec::new();
    for elements in [2, 4, 8] {
        let fe_tip = finite_elements_along(&links, &motion, &pulse, &times, elements);
        let error = fe_tip.iter().zip(&modal).fold(0.0, |m: f64, (a, b)| m.max((a - b).abs())) / size;
        println!(
            "forced move: finite elements ({elements} cubic per link) against the simulation: {error:.2e} of the largest tip displacement {size:.3e} m"
        );
        errors.push(error);
    }
    figure("motion.forced_move_vs_fe.errors", figures::errors(&errors));
    figure("motion.forced_move_vs_fe.largest_tip", format!("{:.2} mm", size * 1e3));
    assert!(errors[2] < errors[1] && errors[1] < errors[0], "the finite elements converge to the simulation");
    assert!(errors[2] < 2e-5, "agreement {:.2e}", errors[2]);
}

/// The finite-element model stepped by the trapezoidal rule along `motion` under the tip force
/// `force(t)`: its tip displacement along the last link at every time.
fn finite_elements_along(
    links: &[fe::LinkParams],
    motion: &impl Motion<2>,
    force: &impl Fn(f64) -> f64,
    times: &[f64],
    elements: usize,
) -> Vec<f64> {
    let at = |t: f64| {
        let p = motion.pose(t);
        fe::time_domain(links, false, &p.angles, &p.rates, &p.accelerations, elements)
    };
    let start = at(times[0]);
    let n = start.k.nrows();
    let (mut x, mut v, mut a) =
        (DVector::<f64>::zeros(n), DVector::<f64>::zeros(n), DVector::<f64>::zeros(n));
    let tip = |s: &fe::TimeDomain, x: &DVector<f64>| {
        s.tips.iter().zip(&s.along_tip).map(|(d, p)| x[*d] * p).sum::<f64>()
    };
    let mut out = vec![tip(&start, &x)];
    for w in times.windows(2) {
        let (t, dt) = (w[1], w[1] - w[0]);
        let s = at(t);
        (x, v, a) = fe::trapezoidal_step(&s, &(&s.load * force(t) + &s.rigid), dt, (&x, &v, &a));
        out.push(tip(&s, &x));
    }
    out
}

/// Convergence of the simulated move in the number of trial functions and in the time step: the
/// tip displacement along the move of examples/motion.rs.
#[test]
fn a_move_converges_in_trial_functions_and_time_step() {
    let motion = moves::cycloidal(6e-3).unwrap();
    let until = 8e-3;
    let history = |m: usize, dt: f64| -> Vec<f64> {
        let steps = (until / dt).round() as usize;
        let mut out = Vec::new();
        macro_rules! run {
            ($m:literal) => {{
                let mut sim = TwoLink::new()
                    .simulation::<$m>(&motion.pose(0.0), Start::AtRest, Damping::none())
                    .unwrap();
                sim.run(&motion, |_, _| [0.0; 2], dt, steps, |s| out.push(s.tip_displacement())).unwrap();
            }};
        }
        match m {
            3 => run!(3),
            6 => run!(6),
            12 => run!(12),
            _ => run!(16),
        }
        out
    };
    // In time: M = 6, dt halved twice against a fine reference (every 4th sample shared).
    let reference = history(6, 0.25e-6);
    let size = reference.iter().fold(0.0, |m: f64, u| m.max(u.abs()));
    let in_time: Vec<f64> = [4e-6, 2e-6, 1e-6]
        .iter()
        .map(|&dt| {
            let h = history(6, dt);
            let stride = (dt / 0.25e-6).round() as usize;
            h.iter().enumerate().fold(0.0, |m: f64, (i, u)| m.max((u - reference[i * stride]).abs())) / size
        })
        .collect();
    let time_orders: Vec<f64> = in_time.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    // In trial functions: dt = 1e-6, against M = 16.
    let reference = history(16, 1e-6);
    let in_space: Vec<f64> = [3, 6, 12]
        .iter()
        .map(|&m| {
            history(m, 1e-6).iter().zip(&reference).fold(0.0, |e: f64, (a, b)| e.max((a - b).abs())) / size
        })
        .collect();
    let space_orders: Vec<f64> = in_space.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    println!("move: errors in time step 4, 2, 1 us {in_time:?}, orders {time_orders:.2?}");
    println!("move: errors in trial functions 3, 6, 12 {in_space:?}, orders {space_orders:.2?}");
    figure("motion.move.time_step.errors", figures::errors(&in_time));
    figure("motion.move.time_step.orders", figures::orders(&time_orders, 2));
    figure("motion.move.trial_functions.errors", figures::errors(&in_space));
    figure("motion.move.trial_functions.orders", figures::orders(&space_orders, 1));
    assert!(time_orders.iter().all(|p| (p - 2.0).abs() < 0.2), "second order in time: {time_orders:?}");
    assert!(space_orders.iter().all(|p| *p > 2.0), "convergence in trial functions: {space_orders:?}");
}

/// The shapers of examples/motion.rs and examples/paper.rs, summarised as both print it (one
/// computation, `moves::reduction`). ZV for the first two modes of the final pose reduces the
/// largest residual displacement tenfold in the median over move times of 6 to 16 periods of the
/// first mode (not at every one: the loads are not linear in the joint command, so no shaper of
/// the command cancels them exactly, and the plain move's own residual has minima); ZV for the
/// first mode alone leaves the second mode's residual.
#[test]
fn input_shaping_reduces_the_residual_vibration() {
    let end = moves::end();
    let w: [f64; 3] = TwoLink::new().natural_frequencies(&Pose::new(end, [0.0, 0.0])).unwrap();
    let r = moves::reduction::<TwoLink>(&w).unwrap();
    println!(
        "residual reduction over {} moves of 6 to 16 periods: ZV(w1, w2) median {:.1} x ({:.1} ... {:.1} x); ZV(w1) median {:.1} x",
        r.moves, r.median, r.least, r.most, r.first_mode
    );
    figure("motion.shapers.moves", r.moves);
    figure("motion.shapers.two_modes.median", format!("{:.1}", r.median));
    figure("motion.shapers.two_modes.least", format!("{:.1}", r.least));
    figure("motion.shapers.two_modes.most", format!("{:.1}", r.most));
    figure("motion.shapers.first_mode.median", format!("{:.1}", r.first_mode));
    assert_eq!(r.moves, 161, "6 to 16 periods every 1/16 period");
    assert!(r.median >= 10.0, "median reduction {:.1}", r.median);
    assert!(r.least > 1.0 && r.least <= r.median && r.median <= r.most);
    assert!(r.first_mode > 1.5 && r.first_mode < r.median, "the first mode's shaper alone helps less");
    // The figure's longer grid, summarised, gives the same numbers: its moves from 6 periods on
    // are these, bit for bit.
    let period = 2.0 * PI / w[0];
    let longer = moves::move_times(period, 4);
    let from_six = moves::move_times(period, moves::REDUCTION_FROM);
    assert_eq!(&longer[longer.len() - from_six.len()..], &from_six[..]);
}

/// The same move in single precision (the firmware's FPU), against double.
#[test]
fn single_precision_follows_double() {
    let (duration, dt, steps) = (6e-3, 2e-6, 4000);
    let double = moves::cycloidal(duration).unwrap();
    let single = Cycloidal::<2, f32>::new(
        double.start().map(|x| x as f32),
        double.travel().map(|x| x as f32),
        duration as f32,
    )
    .unwrap();
    let mut tips64 = Vec::new();
    let mut sim = TwoLink::new().simulation::<6>(&double.pose(0.0), Start::AtRest, Damping::none()).unwrap();
    sim.run(&double, |_, _| [0.0; 2], dt, steps, |s| tips64.push(s.tip_displacement())).unwrap();
    let mut tips32 = Vec::new();
    let mut sim =
        TwoLink::<f32>::new().simulation::<6>(&single.pose(0.0), Start::AtRest, Damping::none()).unwrap();
    sim.run(&single, |_, _| [0.0; 2], dt as f32, steps, |s| tips32.push(s.tip_displacement())).unwrap();
    let size = tips64.iter().fold(0.0, |m: f64, u| m.max(u.abs()));
    let error =
        tips64.iter().zip(&tips32).fold(0.0, |m: f64, (a, b)| m.max((a - f64::from(*b)).abs())) / size;
    println!(
        "f32 against f64 along the 6 ms move, {steps} steps: {error:.1e} of the largest tip displacement"
    );
    figure("motion.single_precision_move.worst", format!("{error:.1e}"));
    assert!(error < 2e-5);
}

/// The spectrum of a free response as a signal: the two-link arm turning rigidly, released from a
/// disturbed static state, its tip displacement sampled at every step; the matrix-pencil method
/// (the sampled response of a linear system is a sum of exponentials `z^n`) finds the `z`, the
/// trapezoidal rule's Cayley transform maps them back, and the lowest three frequencies are
/// compared with `natural_frequencies`.
#[test]
fn the_released_arm_rings_at_its_natural_frequencies() {
    const M: usize = 12;
    let arm = TwoLink::new();
    let pose = Pose::rigid([0.3, 1.2], 300.0);
    let steady = arm.simulation::<M>(&pose, Start::Steady, Damping::none()).unwrap();
    let mut disturbed = *steady.coordinates();
    for (k, link) in disturbed.iter_mut().enumerate() {
        for (j, q) in link.iter_mut().enumerate() {
            *q += 1e-6 / (1.0 + (k * M + j) as f64);
        }
    }
    let start = Start::State { displacement: disturbed, velocity: [[0.0; M]; 2] };
    let mut sim = arm.simulation::<M>(&pose, start, Damping::none()).unwrap();
    let motion = ConstantRates { angles: pose.angles, rates: pose.rates };
    let dt = 2e-6;
    let mut signal = Vec::new();
    sim.run(&motion, |_, _| [0.0; 2], dt, 1500, |s| signal.push(s.tip_displacement())).unwrap();
    // Matrix pencil: the right singular vectors of the Hankel matrix, shifted by one sample.
    let pencil = signal.len() / 3;
    let hankel = DMatrix::from_fn(signal.len() - pencil, pencil + 1, |r, c| signal[r + c]);
    let svd = hankel.svd(false, true);
    let largest = svd.singular_values[0];
    let rank = svd.singular_values.iter().filter(|s| **s > 1e-11 * largest).count();
    let v = svd.v_t.unwrap().transpose();
    let shifted = |from: usize| v.view((from, 0), (pencil, rank)).into_owned();
    let (v0, v1) = (shifted(0), shifted(1));
    let poles = (v0.pseudo_inverse(1e-14).unwrap() * v1).complex_eigenvalues();
    let one = Complex64::new(1.0, 0.0);
    let mut frequencies: Vec<f64> =
        poles.iter().map(|z| ((z - one) / (z + one) * (2.0 / dt)).im).filter(|w| *w > 1.0).collect();
    frequencies.sort_by(f64::total_cmp);
    let exact = arm.natural_frequencies::<3>(&pose).unwrap();
    let worst = frequencies.iter().zip(&exact).map(|(w, e)| (w - e).abs() / e).fold(0.0, f64::max);
    println!(
        "released arm: {rank} exponentials in the tip signal; the lowest three frequencies {:.3?} against {exact:.3?}, worst {worst:.1e}",
        &frequencies[..3]
    );
    figure("motion.released_arm.exponentials", rank);
    figure("motion.released_arm.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-5);
}

/// `run`'s force law sees the state at each step's start: the same as a hand-written loop of
/// `step`s with a sampled feedback (here a spring on the tip, `F = -k u`).
#[test]
fn run_feeds_the_state_back_as_a_sampled_controller() {
    let arm = TwoLink::new();
    let motion = moves::cycloidal(6e-3).unwrap();
    let (dt, steps, k) = (5e-6, 1600, 2e6);
    let mut by_run = arm.simulation::<6>(&motion.pose(0.0), Start::AtRest, Damping::none()).unwrap();
    by_run.run(&motion, |_, s| [0.0, -k * s.tip_displacement()], dt, steps, |_| {}).unwrap();
    let mut by_hand = arm.simulation::<6>(&motion.pose(0.0), Start::AtRest, Damping::none()).unwrap();
    for n in 1..=steps {
        let t = n as f64 * dt;
        let force = [0.0, -k * by_hand.tip_displacement()];
        by_hand.step(t - by_hand.time(), &motion.pose(t), &force).unwrap();
    }
    assert_eq!(by_run.coordinates(), by_hand.coordinates());
    assert_eq!(by_run.time(), by_hand.time());
}

/// A long run in f32 keeps its clock: the time is kept in f64 whatever the scalar. An f32 clock
/// stops resolving the step after 2^24 steps (and resolves it worse before): here 2^24 + 16 steps
/// of 1 s, each of which must be taken whole.
#[test]
fn a_long_f32_run_keeps_its_clock() {
    let steps = (1 << 24) + 16;
    let start = Start::State { displacement: [[1e-6_f32]], velocity: [[0.0]] };
    let mut rod = FixedRod::<f32>::new().simulation::<1>(&Pose::default(), start, Damping::none()).unwrap();
    let mut taken = 0usize;
    rod.run(&|_| Pose::<1, f32>::default(), |_, _| [0.0], 1.0, steps, |_| taken += 1).unwrap();
    assert_eq!(taken, steps + 1);
    assert_eq!(f64::from(rod.time()), steps as f64);
}

/// With each link's declared loss factor matched at the forcing frequency, the steady harmonic
/// response is the damped `receptance` (the loss factor and the stiffness-proportional damping
/// act alike on the elastic stiffness at that frequency); the free vibrations die out on the way.
#[test]
fn declared_loss_factors_give_the_damped_receptance() {
    let arm = DampedTwoLink::new();
    let pose = Pose::rigid([0.3, 1.2], 300.0);
    let mut worst: f64 = 0.0;
    for w in [3000.0, 9000.0] {
        let exact = arm.receptance(&pose, w).unwrap();
        let sim = arm.simulation::<8>(&pose, Start::Steady, Damping::declared_loss_factors_at(w)).unwrap();
        let response = harmonic_response(sim, w);
        let error = (response - exact).norm() / exact.norm();
        println!("damped two links, w = {w}: {response:.6e} against {exact:.6e}, relative error {error:.1e}");
        figure(&format!("motion.declared_loss_factors.w_{w}"), format!("{error:.1e}"));
        worst = worst.max(error);
        assert!(exact.im.abs() > 1e-3 * exact.norm(), "the damping shows in the reference");
    }
    assert!(worst < 1e-4, "worst relative error {worst:.2e}");
}

/// A force at the last tip enters the simulation through the derived projections of the tips
/// (`point_projection`, which carries forces at every tip) exactly as the frequency domain's
/// derived tip load (`balance_load`) enters the receptance.
#[test]
fn the_tip_loads_projections_are_the_frequency_domains() {
    use transflex::__private::Coupled;
    fn check<const N: usize, C: Chain<N, Scalar = f64>>(poses: &[Pose<N>]) {
        for pose in poses {
            let co = <C::Derived as Coupled<N>>::coefficients(pose, 0.0);
            for k in 0..N {
                let projected = if k == N - 1 { 1.0 } else { co.point_projection[N - 1][k] };
                assert!((projected - co.balance_load[k]).abs() < 1e-15, "link {k} at {pose:?}");
            }
        }
    }
    check::<2, TwoLink>(&[Pose::new([0.3, 1.2], [10.0, -4.0]), Pose::new([-2.0, 0.4], [0.0, 30.0])]);
    check::<3, UndampedThreeLink>(&[
        Pose::new([0.3, 1.2, -0.7], [10.0, -4.0, 2.0]).with_accelerations([1.0, 2.0, 3.0]),
        Pose::new([-2.0, 0.4, 2.5], [0.0, 30.0, 0.0]),
    ]);
}
