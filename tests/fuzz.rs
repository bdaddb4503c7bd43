//! Random and extreme run-time input, as a fuzzer would try it, through every solver of a fixed
//! and a free-base two-link arm, in f64 and f32, in the dev profile (overflow checks on): no
//! panic, no call that does not return, every `Ok` finite, every refusal's message true.

#[path = "support/figures.rs"]
mod figures;
#[path = "support/rng.rs"]
mod rng;

use std::cell::Cell;
use std::sync::mpsc;
use std::time::Duration;

use figures::figure;
use rng::Rng;
use transflex::{Complex, Cycloidal, Damping, Error, Link, Payload, Pose, Real, Start};

transflex::chain! {
    /// A fixed two-link arm of aluminium and steel, the fore link damped.
    pub struct Arm {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link fore(E = 210e9, rho = 7850.0, A = 4e-5, l = 0.8, eta = 0.01),
    }
}

transflex::chain! {
    /// The bending fore link carrying a payload, set at run time to extremes.
    pub struct Gripper {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link fore(E = 210e9, rho = 7850.0, A = 4e-5, l = 0.8, eta = 0.01, I = 1.3e-10),
        payload(m = 0.5, J = 1e-3),
    }
}

transflex::chain! {
    /// One rod with a payload: the chain solvers' own path to it.
    pub struct LoadedRod {
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        payload(m = 0.27),
    }
}

transflex::chain! {
    /// A free-base pair.
    pub struct Slider {
        base: free,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5),
    }
}

transflex::chain! {
    /// The fixed arm with both links bending (the solvers that model bending answer, the others
    /// refuse).
    pub struct BendArm {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 8.3e-10),
        link fore(E = 210e9, rho = 7850.0, A = 4e-5, l = 0.8, eta = 0.01, I = 1.3e-10),
    }
}

/// Values a fuzzer reaches for.
const EXTREMES: [f64; 22] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    10.0,
    9294.0,
    1e6,
    -1e6,
    1e30,
    -1e30,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e-300,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
    std::f64::consts::PI,
];

/// An extreme value, or an ordinary one of the given size.
fn pick(rng: &mut Rng, size: f64) -> f64 {
    if rng.next() < 0.5 {
        EXTREMES[(rng.next() * EXTREMES.len() as f64) as usize]
    } else {
        rng.range(-size, size)
    }
}

fn finite<T: Real>(x: T) -> bool {
    x.is_finite()
}

fn finite_complex<T: Real>(z: Complex<T>) -> bool {
    z.re.is_finite() && z.im.is_finite()
}

/// What the refusal says must hold: a critical speed named is a speed, and a rate it says is past
/// it is.
fn check_refusal(e: &Error, what: &str) {
    let text = e.to_string();
    assert!(!text.is_empty(), "{what}: {e:?}");
    assert!(text.len() < 400, "{what}: a message of {} characters: {text}", text.len());
    if let Error::PastCriticalSpeed { rate, critical, .. } = *e {
        assert!(critical.is_nan() || critical >= 0.0, "{what}: {e:?}");
        if text.starts_with("rotation rate") {
            assert!(rate >= 0.999 * critical, "{what}: {text}");
        }
    }
}

thread_local! {
    /// The calls checked on this thread: answered, refused (each test's calls run on a thread
    /// of their own, `within`).
    static CALLS: Cell<(usize, usize)> = const { Cell::new((0, 0)) };
}

/// Checks one call's result: finite where `Ok`, a true refusal otherwise.
fn check<V>(what: &str, result: Result<V, Error>, ok_is_finite: impl Fn(&V) -> bool) {
    let (answered, refused) = CALLS.get();
    match result {
        Ok(v) => {
            assert!(ok_is_finite(&v), "{what}: an Ok that is not finite");
            CALLS.set((answered + 1, refused));
        }
        Err(e) => {
            check_refusal(&e, what);
            CALLS.set((answered, refused + 1));
        }
    }
}

/// Every solver of a two-link chain `$chain` at one pose, frequency and point, in `$t`.
macro_rules! every_solver {
    ($chain:ident, $t:ty, $pose:expr, $w:expr, $s:expr, $what:expr) => {
        every_solver!(value $chain::<$t>::new(), $t, $pose, $w, $s, $what)
    };
    (value $arm:expr, $t:ty, $pose:expr, $w:expr, $s:expr, $what:expr) => {{
        let arm = $arm;
        let pose: Pose<2, $t> = $pose;
        let w: $t = $w;
        let what: &str = $what;
        let at = Link(1).at($s);
        check(&format!("{what} receptance"), arm.receptance(&pose, w), |z| finite_complex(*z));
        check(&format!("{what} point_receptance"), arm.point_receptance(&pose, w, at), |z| {
            finite_complex(*z)
        });
        check(&format!("{what} natural_frequencies"), arm.natural_frequencies::<3>(&pose), |v| {
            v.iter().all(|x| finite(*x))
        });
        check(&format!("{what} eigenvalues"), arm.eigenvalues::<2>(&pose), |v| {
            v.iter().all(|z| finite_complex(*z))
        });
        check(&format!("{what} modes"), arm.modes::<2>(&pose), |m| {
            m.eigenvalues().iter().all(|z| finite_complex(*z)) && m.shape(1, at).map_or(true, finite_complex)
        });
        check(&format!("{what} mode_shape"), arm.mode_shape(&pose, 1, at), |z| finite_complex(*z));
        let mut rates = [<$t>::ZERO; 8];
        check(&format!("{what} growth_rates"), arm.growth_rates(&pose, &mut rates), |&n| {
            rates.iter().take(n).all(|x| finite(*x) && *x >= <$t>::ZERO)
        });
        check(&format!("{what} critical_speed"), arm.critical_speed(&pose.angles), |x| finite(*x));
        check(&format!("{what} steady_state"), arm.steady_state(&pose), |s| {
            s.root_forces().iter().all(|x| finite(*x))
                && s.tip_displacements().iter().all(|x| finite(*x))
                && s.axial_force(at).map_or(true, finite)
                && s.axial_stress(at).map_or(true, finite)
        });
        check(&format!("{what} link_receptance"), arm.link_receptance(&pose, Link(0), w), |z| {
            finite_complex(*z)
        });
        check(
            &format!("{what} link_receptance_matrix"),
            arm.link_receptance_matrix(&pose, Link(1), w),
            |m| m.iter().flatten().all(|z| finite_complex(*z)),
        );
        check(
            &format!("{what} link_point_receptance_matrix"),
            arm.link_point_receptance_matrix(&pose, w, at),
            |m| m.iter().flatten().all(|z| finite_complex(*z)),
        );
        check(
            &format!("{what} link_natural_frequencies"),
            arm.link_natural_frequencies::<2>(&pose, Link(1)),
            |v| v.iter().all(|x| finite(*x)),
        );
        check(&format!("{what} link_steady_state"), arm.link_steady_state(&pose, Link(1)), |state| {
            // A link rigid in bending refuses its bending (checked as a refusal), a bending one
            // answers finite values.
            let bending = |b: Result<transflex::BendingState<$t>, Error>| {
                b.map_or_else(
                    |e| {
                        check_refusal(&e, what);
                        true
                    },
                    |b| {
                        [b.transverse_displacement, b.slope, b.bending_moment, b.shear_force]
                            .iter()
                            .all(|x| finite(*x))
                    },
                )
            };
            let moment = state.root_bending_moment().map_or(true, finite);
            finite(state.root_force())
                && state.axial_stress(0.0).map_or(true, finite)
                && moment
                && state.root_shear_force().map_or(true, finite)
                && bending(state.bending($s))
        });
        check(&format!("{what} link_point_receptance"), arm.link_point_receptance(&pose, w, at), |z| {
            finite_complex(*z)
        });
        check(&format!("{what} link_modes"), arm.link_modes::<2>(&pose, Link(0)), |m| {
            m.frequencies().iter().all(|x| finite(*x))
        });
        check(&format!("{what} link_mode_shape"), arm.link_mode_shape(&pose, 1, at), |z| finite_complex(*z));
        check(&format!("{what} link_transmissibility"), arm.link_transmissibility(&pose, Link(1), w), |t| {
            t.iter().all(|z| finite_complex(*z))
        });
        check(&format!("{what} link_bending_mode"), arm.link_bending_mode(&pose, Link(1), 1), |m| {
            // The shape's refusals are checked as the others' are; what it answers is finite.
            let shape = m.at($s).map_or_else(
                |e| {
                    check_refusal(&e, what);
                    true
                },
                |[u, v]| finite_complex(u) && finite_complex(v),
            );
            let shares = m.energy_shares().map_or_else(
                |e| {
                    check_refusal(&e, what);
                    true
                },
                |[a, b]| finite(a) && finite(b) && a >= <$t>::ZERO && b >= <$t>::ZERO,
            );
            finite(m.frequency()) && shape && shares
        });
        let mut rates = [<$t>::ZERO; 4];
        check(
            &format!("{what} link_growth_rates"),
            arm.link_growth_rates(&pose, Link(1), &mut rates),
            |&n| rates.iter().take(n).all(|x| finite(*x) && *x >= <$t>::ZERO),
        );
    }};
}

/// The solvers only a chain of bending links has, at one pose, frequency and point, in `$t`.
macro_rules! bending_chain_solvers {
    ($chain:ident, $t:ty, $pose:expr, $w:expr, $s:expr, $what:expr) => {{
        let arm = $chain::<$t>::new();
        let pose: Pose<2, $t> = $pose;
        let w: $t = $w;
        let what: &str = $what;
        let at = Link(1).at($s);
        let matrix = |m: &[[Complex<$t>; 2]; 2]| m.iter().flatten().all(|z| finite_complex(*z));
        check(&format!("{what} receptance_matrix"), arm.receptance_matrix(&pose, w), matrix);
        check(&format!("{what} point_receptance_matrix"), arm.point_receptance_matrix(&pose, w, at), matrix);
        for joint in [Link(0), Link(1), Link(7)] {
            check(&format!("{what} transmissibility"), arm.transmissibility(&pose, joint, w), |t| {
                t.iter().all(|z| finite_complex(*z))
            });
        }
        check(&format!("{what} bending_mode"), arm.bending_mode(&pose, 1).and_then(|m| m.at(at)), |v| {
            v.iter().all(|z| finite_complex(*z))
        });
        check(
            &format!("{what} steady bending"),
            arm.steady_state(&pose).and_then(|st| st.bending(at)),
            |b| {
                finite(b.transverse_displacement)
                    && finite(b.slope)
                    && finite(b.bending_moment)
                    && finite(b.shear_force)
            },
        );
    }};
}

/// A pose of extremes and ordinary values.
fn extreme_pose(rng: &mut Rng) -> Pose<2> {
    Pose::new([pick(rng, 3.0), pick(rng, 3.0)], [pick(rng, 300.0), pick(rng, 300.0)])
        .with_accelerations([pick(rng, 3000.0), pick(rng, 3000.0)])
}

/// Runs `f` on its own thread and fails if it has not returned within `limit`: a solver that
/// does not return is a failure, not a hung test.
fn within(limit: Duration, name: &'static str, f: impl FnOnce() + Send + 'static) {
    let (done, finished) = mpsc::channel();
    let worker = std::thread::spawn(move || {
        f();
        let _ = done.send(());
    });
    match finished.recv_timeout(limit) {
        Ok(()) => worker.join().expect("the fuzz thread panicked"),
        Err(mpsc::RecvTimeoutError::Disconnected) => {
            if let Err(panic) = worker.join() {
                std::panic::resume_unwind(panic);
            }
        }
        Err(mpsc::RecvTimeoutError::Timeout) => panic!("{name}: a call did not return within {limit:?}"),
    }
}

#[test]
fn every_solver_answers_extreme_input_with_a_finite_value_or_a_true_refusal() {
    within(Duration::from_secs(240), "extreme input", || {
        let mut rng = Rng(2027);
        for case in 0..400 {
            let pose = extreme_pose(&mut rng);
            let w = pick(&mut rng, 20_000.0);
            let s = if rng.next() < 0.3 { pick(&mut rng, 1.0) } else { rng.range(0.0, 0.8) };
            let what = format!("case {case} at {pose:?}, w = {w:e}, s = {s:e}");
            every_solver!(Arm, f64, pose, w, s, &what);
            every_solver!(Slider, f64, pose, w, s.min(0.5), &what);
            every_solver!(Arm, f32, pose.cast(), w as f32, s, &format!("{what} (f32)"));
        }
        let (answered, refused) = CALLS.get();
        figure("fuzz.extreme_input.calls", answered + refused);
        figure("fuzz.extreme_input.answered", answered);
        figure("fuzz.extreme_input.refused", refused);
    });
}

#[test]
fn the_bending_solvers_answer_extreme_input_with_a_finite_value_or_a_true_refusal() {
    within(Duration::from_secs(240), "extreme input to a bending arm", || {
        let mut rng = Rng(2031);
        for case in 0..150 {
            let pose = extreme_pose(&mut rng);
            // Constant rates in half the cases: the bending frequencies' poses.
            let pose = if case % 2 == 0 { pose.with_accelerations([0.0, 0.0]) } else { pose };
            let w = pick(&mut rng, 20_000.0);
            let s = if rng.next() < 0.3 { pick(&mut rng, 1.0) } else { rng.range(0.0, 0.8) };
            let what = format!("bending case {case} at {pose:?}, w = {w:e}, s = {s:e}");
            every_solver!(BendArm, f64, pose, w, s, &what);
            every_solver!(BendArm, f32, pose.cast(), w as f32, s, &format!("{what} (f32)"));
            // Turning as one (the chain of bending links' poses) in the other half.
            let rigid = if case % 2 == 1 { Pose { rates: [pose.rates[0], 0.0], ..pose } } else { pose };
            bending_chain_solvers!(BendArm, f64, rigid, w, s, &what);
            bending_chain_solvers!(BendArm, f32, rigid.cast(), w as f32, s, &format!("{what} (f32)"));
        }
        // Ordinary poses too: the bending solvers answer there.
        for case in 0..40 {
            let pose = Pose::new(
                [rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)],
                [rng.range(-200.0, 200.0), rng.range(-200.0, 200.0)],
            );
            let w = rng.range(0.0, 3000.0);
            let what = format!("bending case {case} at {pose:?}, w = {w}");
            let arm = BendArm::new();
            let f: [f64; 4] =
                arm.link_natural_frequencies(&pose, Link(1)).unwrap_or_else(|e| panic!("{what}: {e}"));
            assert!(
                f.iter().all(|x| x.is_finite() && *x > 0.0) && f.windows(2).all(|p| p[0] <= p[1]),
                "{what}: {f:?}"
            );
            let z = arm.link_receptance(&pose, Link(0), w);
            check(&what, z, |z| finite_complex(*z));
            every_solver!(BendArm, f64, pose, w, 0.4, &what);
        }
    });
}

/// A payload's extremes: any finite mass and inertia `>= 0` is a payload (a `1e300` kg one, a
/// subnormal one), which every solver answers or refuses truly; anything else is refused when it
/// is set.
#[test]
fn a_payload_of_extreme_mass_is_answered_or_refused() {
    within(Duration::from_secs(240), "extreme payloads", || {
        let mut rng = Rng(2039);
        for case in 0..120 {
            let (mass, inertia) = (pick(&mut rng, 10.0), pick(&mut rng, 0.1));
            let payload = Payload { mass, inertia };
            let set = Gripper::new().with_payload(payload);
            // Finite, >= 0, and at most 1e6 times the fore link (`Real::HEAVIEST_BODY` of f64).
            let link_mass = 7850.0 * 4e-5 * 0.8;
            let valid = |x: f64, limit: f64| x.is_finite() && x >= 0.0 && x <= limit;
            let expected = valid(mass, 1e6 * link_mass) && valid(inertia, 1e6 * link_mass * 0.64);
            assert_eq!(set.is_ok(), expected, "case {case}: {payload:?} -> {set:?}");
            let (Ok(arm), Ok(rod)) = (set, LoadedRod::new().with_payload(payload)) else { continue };
            let pose =
                if case % 2 == 0 { Pose::new([0.3, -1.0], [20.0, 5.0]) } else { extreme_pose(&mut rng) };
            let w = pick(&mut rng, 20_000.0);
            let what = format!("payload case {case}, {payload:?} at {pose:?}, w = {w:e}");
            every_solver!(value arm, f64, pose, w, 0.5, &what);
            let arm32 =
                Gripper::<f32>::new().with_payload(Payload { mass: mass as f32, inertia: inertia as f32 });
            if let Ok(arm32) = arm32 {
                every_solver!(value arm32, f32, pose.cast(), w as f32, 0.5, &format!("{what} (f32)"));
            }
            let one =
                Pose::new([pose.angles[0]], [pose.rates[0]]).with_accelerations([pose.accelerations[0]]);
            check(&format!("{what}: rod receptance"), rod.receptance(&one, w), |z| finite_complex(*z));
            check(&format!("{what}: rod frequencies"), rod.natural_frequencies::<3>(&one), |v| {
                v.iter().all(|x| finite(*x))
            });
            check(&format!("{what}: rod steady state"), rod.steady_state(&one), |s| {
                s.tip_displacements().iter().all(|x| finite(*x))
            });
            check(&format!("{what}: rod critical speed"), rod.critical_speed(&one.angles), |x| finite(*x));
            check(&format!("{what}: rod mode shape"), rod.mode_shape(&one, 2, Link(0).at(0.7)), |z| {
                finite_complex(*z)
            });
        }
        let (answered, refused) = CALLS.get();
        figure("fuzz.extreme_payload.answered", answered);
        figure("fuzz.extreme_payload.refused", refused);
    });
}

/// Extremes that once could hang or overflow: a huge angular acceleration at far angles, every
/// rate at `f64::MAX`.
#[test]
fn the_reported_extremes_return() {
    within(Duration::from_secs(60), "reported extremes", || {
        let poses = [
            Pose::new([1e6, -1e6], [0.0, 0.0]).with_accelerations([-1e300, 0.0]),
            Pose::new([0.3, 1.0], [f64::MAX, f64::MAX]),
            Pose::new([0.3, 1.0], [10.0, 0.0]).with_accelerations([-1e30, 0.0]),
            Pose::new([0.3, 1.0], [f64::MAX, 0.0]),
        ];
        for pose in poses {
            every_solver!(Arm, f64, pose, 2000.0, 0.5, &format!("{pose:?}"));
        }
        // At -1e30 rad/s^2 the refusal says what is past the critical speed: the acceleration.
        let e = Arm::new().receptance(&poses[2], 2000.0).unwrap_err();
        let text = e.to_string();
        assert!(text.contains("rad/s^2"), "{text}");
    });
}

transflex::chain! {
    /// A rod and an arm of a density of 1e300 kg/m³: critical speeds of 4e-145 rad/s.
    pub struct DenseRod {
        base: fixed,
        link(E = 70e9, rho = 1e300, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    /// See [`DenseRod`].
    pub struct DenseArm {
        base: fixed,
        link(E = 70e9, rho = 1e300, A = 1e-4, l = 1.0),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
    }
}

/// A chain so dense that its critical speed is 4e-145 rad/s: at 1 rad/s every solver refuses the
/// pose as past it (never an `Ok` of a steady state that does not exist), and the rod's counts
/// of huge arguments saturate instead of overflowing.
#[test]
fn a_dense_chain_is_past_its_critical_speed_at_one_radian_per_second() {
    let past = |r: Result<(), Error>| matches!(r, Err(Error::PastCriticalSpeed { .. }));
    let rod_pose = Pose::new([0.0], [1.0]);
    assert!(past(DenseRod::new().steady_state(&rod_pose).map(|_| ())));
    assert!(past(DenseRod::new().receptance(&rod_pose, 10.0).map(|_| ())));
    assert!(past(DenseRod::new().natural_frequencies::<2>(&rod_pose).map(|_| ())));
    let critical = DenseRod::new().critical_speed(&[0.0]).unwrap();
    let c = (70e9f64 / 1e300).sqrt();
    // To the count's tolerance: a mode within `NEUTRAL_EIGENVALUE` of the scale counts as diverged.
    assert!((critical - std::f64::consts::FRAC_PI_2 * c).abs() < 1e-11 * critical, "{critical:e}");
    // At 1 rad/s every mode of frequency below 1 rad/s at rest diverges: 1.2e144 of them, more
    // than any count holds.
    let mut rates = [0.0; 4];
    let e = DenseRod::new().growth_rates(&rod_pose, &mut rates).unwrap_err();
    assert_eq!(e, Error::TooManyRates { rates: usize::MAX, room: 4 });
    assert!(e.to_string().contains("more growth rates"), "{e}");
    let arm_pose = Pose::new([0.0, 0.5], [1.0, 0.0]);
    assert!(past(DenseArm::new().steady_state(&arm_pose).map(|_| ())));
    assert!(past(DenseArm::new().receptance(&arm_pose, 10.0).map(|_| ())));
    assert!(past(DenseArm::new().natural_frequencies::<2>(&arm_pose).map(|_| ())));
    // At rest it vibrates, slowly: the rod's first frequency `pi c / 2 l`.
    let w = DenseRod::new().natural_frequencies::<1>(&Pose::new([0.0], [0.0])).unwrap()[0];
    assert!((w - std::f64::consts::FRAC_PI_2 * c).abs() < 1e-12 * w, "{w:e}");
}

/// Growth rates into a buffer that holds fewer than exist: refused, none dropped silently.
#[test]
fn growth_rates_need_room_for_every_rate() {
    // The free pair turning: its drift, and past the critical speed a diverging mode.
    let critical = Slider::new().critical_speed(&[0.0, 0.0]).unwrap();
    let pose = Pose::new([0.0, 0.0], [1.5 * critical, 0.0]);
    let mut room = [0.0; 8];
    let rates = Slider::new().growth_rates(&pose, &mut room).unwrap();
    assert!(rates >= 2, "{rates}");
    let mut one = [0.0; 1];
    assert_eq!(Slider::new().growth_rates(&pose, &mut one), Err(Error::TooManyRates { rates, room: 1 }));
    let rod = Pose::new([0.0], [2.0 * DenseRod::new().critical_speed(&[0.0]).unwrap()]);
    assert_eq!(DenseRod::new().growth_rates(&rod, &mut []), Err(Error::TooManyRates { rates: 1, room: 0 }));
}

/// Moves and steps of extreme durations, travels and time steps: refused or finite.
#[test]
fn the_time_domain_answers_extreme_input() {
    within(Duration::from_secs(120), "time domain", || {
        let mut rng = Rng(77);
        // Moves refused, simulations refused, runs refused, runs of every step.
        let mut tally = [0usize; 4];
        for case in 0..150 {
            let (travel, duration, dt) = (pick(&mut rng, 2.0), pick(&mut rng, 0.02), pick(&mut rng, 1e-5));
            let Ok(motion) = Cycloidal::new([0.0, 1.0], [travel, -travel], duration) else {
                tally[0] += 1;
                continue;
            };
            let start = transflex::Motion::pose(&motion, 0.0);
            let sim = Arm::new().simulation::<3>(&start, Start::AtRest, Damping::none());
            let Ok(mut sim) = sim else {
                tally[1] += 1;
                continue;
            };
            let result = sim.run(
                &motion,
                |_, _| [0.0, pick(&mut Rng(case), 10.0)],
                dt,
                20,
                |s| {
                    assert!(
                        s.tip_displacement().is_finite(),
                        "case {case}: travel {travel:e}, duration {duration:e}, dt {dt:e} at t = {:e}",
                        s.time()
                    );
                },
            );
            if let Err(e) = result {
                check_refusal(&e, &format!("case {case}"));
                tally[2] += 1;
            } else {
                tally[3] += 1;
            }
        }
        figure("fuzz.time_domain.moves_refused", tally[0]);
        figure("fuzz.time_domain.simulations_refused", tally[1]);
        figure("fuzz.time_domain.runs_refused", tally[2]);
        figure("fuzz.time_domain.runs", tally[3]);
    });
}
