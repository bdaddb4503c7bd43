//! A payload at the tip of the last link and hubs at the joints (BENDING §1, §5). Declared in
//! `chain!` or (a payload) set on the chain value at run time, the payload loads the decoupled
//! model's last link along it (the rod with a tip mass, in closed form) and across it (the
//! cantilever with a tip mass and rotary inertia, the 4x4 boundary determinant of BENDING §5);
//! in the coupled chain the payload and the hubs are lumped masses on its axial field (a
//! collinear chain is one long rod with them; any other against the finite elements).

#[path = "support/fe.rs"]
mod fe;
#[path = "support/figures.rs"]
mod figures;
#[path = "support/harmonic.rs"]
mod harmonic;
#[path = "support/rng.rs"]
mod rng;

use figures::figure;
use transflex::{Complex, Error, Link, Payload, Pose};
use transflex_runtime::solvers::beam::{BeamField, Cantilever};
use transflex_runtime::solvers::spectrum::bracketed_zero;

const E: f64 = 70e9;
const RHO: f64 = 2700.0;
const A: f64 = 1e-4;
const L: f64 = 1.0;
const I: f64 = A * A / 12.0;
/// The link's own mass `rho A l`, kg.
const LINK_MASS: f64 = RHO * A * L;

transflex::chain! {
    /// The paper's rod fixed at the origin, carrying a payload of its own mass.
    pub struct LoadedRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        payload(m = 0.27),
    }
}

transflex::chain! {
    /// The same rod, its payload set at run time only.
    pub struct RuntimeRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        payload(m = 0.0),
    }
}

transflex::chain! {
    /// The same rod without a payload.
    pub struct BareRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    /// The paper's link, square section, bending, with a payload of mass and inertia.
    pub struct LoadedBeam {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 1e-4 * 1e-4 / 12.0),
        payload(mass = 0.27, inertia = 0.002),
    }
}

transflex::chain! {
    /// A two-link arm whose forearm bends and carries a gripper.
    pub struct LoadedArm {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link fore(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.7, I = 1e-4 * 1e-4 / 12.0),
        payload(m = 0.5, J = 1e-3),
    }
}

/// `sqrt(E / rho)`, m/s.
fn wave_speed() -> f64 {
    (E / RHO).sqrt()
}

/// The roots `x_n` of the fixed rod's tip-mass equation `x tan x = a` (`a = rho A l / m_p`), one
/// in each `(n pi, n pi + pi/2)`.
fn tip_mass_roots(a: f64, count: usize) -> Vec<f64> {
    (0..count)
        .map(|n| {
            let lo = n as f64 * std::f64::consts::PI;
            let hi = lo + std::f64::consts::FRAC_PI_2 * (1.0 - 1e-15);
            let f = |x: f64| x * x.sin() - a * x.cos();
            bracketed_zero(&f, (lo, f(lo)), (hi, f(hi)), None, hi).expect("one root in each branch")
        })
        .collect()
}

/// The fixed rod with a tip mass `m` turning at `rate`: its natural frequencies in closed form,
/// `k_n l = x_n`, `k^2 = rho (w^2 + Omega^2) / E`.
fn rod_frequencies(m: f64, rate: f64, count: usize) -> Vec<f64> {
    tip_mass_roots(LINK_MASS / m, count)
        .into_iter()
        .map(|x| ((wave_speed() * x / L).powi(2) - rate * rate).sqrt())
        .collect()
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn a_rod_with_a_tip_mass_has_the_closed_form_spectrum_at_rest_and_turning() {
    let mut worst: f64 = 0.0;
    for m in [0.27, 0.01, 0.5, 5.0, 200.0] {
        let rod = RuntimeRod::new().with_payload(Payload::new(m, 0.0).unwrap()).unwrap();
        // The critical speed, where the first root's frequency reaches zero (187 rad/s at m = 200).
        let critical = tip_mass_roots(LINK_MASS / m, 1)[0] / L * wave_speed();
        for rate in [0.0, 100.0, 1000.0, 2000.0] {
            let pose = Pose::new([0.0], [rate]);
            if rate > critical {
                let past = rod.natural_frequencies::<8>(&pose);
                assert!(matches!(past, Err(Error::PastCriticalSpeed { .. })), "m {m}, rate {rate}: {past:?}");
                continue;
            }
            let found: [f64; 8] = rod.natural_frequencies(&pose).unwrap();
            let closed = rod_frequencies(m, rate, 8);
            for (f, c) in found.iter().zip(&closed) {
                worst = worst.max(relative(*f, *c));
            }
            let decoupled: [f64; 8] = rod.link_natural_frequencies(&pose, Link(0)).unwrap();
            assert_eq!(decoupled, found, "one link: one rod");
        }
    }
    figure("payload.rod_spectra.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-12, "{worst:e}");
}

#[test]
fn a_rod_with_a_tip_mass_has_the_closed_form_receptance_mode_shapes_steady_state_and_critical_speed() {
    let m = 0.27;
    let rod = LoadedRod::new();
    let ea = E * A;
    // Receptance U(l)/F = sin kl / (E A k cos kl - m (w^2 + Omega^2) sin kl).
    let mut worst: f64 = 0.0;
    for rate in [0.0, 300.0, 2000.0] {
        let pose = Pose::new([0.0], [rate]);
        for w in [10.0, 2500.0, 7000.0, 12_000.0, 40_000.0] {
            let k = (RHO * (w * w + rate * rate) / E).sqrt();
            let closed = (k * L).sin() / (ea * k * (k * L).cos() - m * (w * w + rate * rate) * (k * L).sin());
            let found = rod.receptance(&pose, w).unwrap();
            assert_eq!(found.im, 0.0);
            worst = worst.max(relative(found.re, closed));
            // The tip mass's inertia counts away from the static limit.
            let bare = BareRod::new().receptance(&pose, w).unwrap().re;
            assert!(w < 100.0 || relative(bare, closed) > 1e-3, "w {w}: the payload changes the receptance");
        }
        // Mode n: U = sin(k_n s) / sin(k_n l).
        let x = tip_mass_roots(LINK_MASS / m, 4);
        for (n, xn) in x.iter().enumerate() {
            for s in [0.2, 0.5, 0.9] {
                let found = rod.mode_shape(&pose, n, Link(0).at(s)).unwrap();
                let closed = (xn * s / L).sin() / xn.sin();
                worst = worst.max((found.re - closed).abs());
            }
        }
    }
    figure("payload.rod_receptance_modes.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-11, "{worst:e}");

    // Steady state: u0 = B sin(k s) - s, B = E A / (E A k cos kl - m Omega^2 sin kl), so that
    // E A u0'(l) = m Omega^2 (l + u0(l)) (the payload's pull), and the root force E A (B k - 1).
    // (`B k - 1` and `B sin kl - l` written without their cancellations at small `k l`, the
    // rates kept where the second's, `1e-16 / (k l)^2`, is below the tolerance.)
    for rate in [200.0, 500.0, 3000.0] {
        let k = rate * (RHO / E).sqrt();
        let (x, pull) = (k * L, m * rate * rate);
        let denominator = ea * k * x.cos() - pull * x.sin();
        let steady = rod.steady_state(&Pose::new([0.0], [rate])).unwrap();
        let tip = steady.tip_displacements()[0];
        let root = steady.root_forces()[0];
        let closed_tip = (ea * (x.sin() - x * x.cos()) + L * pull * x.sin()) / denominator;
        let closed_root = ea * (ea * k * 2.0 * (x / 2.0).sin().powi(2) + pull * x.sin()) / denominator;
        assert!(relative(tip, closed_tip) < 1e-10, "rate {rate}: {tip:e} against {closed_tip:e}");
        assert!(relative(root, closed_root) < 1e-12, "rate {rate}: {root:e} against {closed_root:e}");
        // The pull of a payload of the link's own mass: more than the link's own pull (rho A l^2 / 2).
        let bare = BareRod::new().steady_state(&Pose::new([0.0], [rate])).unwrap().root_forces()[0];
        assert!(root > 2.9 * bare, "rate {rate}: {root} against {bare}");
    }

    // The critical speed: x tan x = rho A l / m at x = Omega l sqrt(rho / E).
    let [x] = tip_mass_roots(LINK_MASS / m, 1)[..] else { unreachable!() };
    let critical = x / L * wave_speed();
    let found = rod.critical_speed(&[0.0]).unwrap();
    // (The solvers' critical speed is where the first frequency enters the band they count as
    // non-oscillatory, `w^2` within 1e-12 of the scale `(pi c / l)^2`: 7e-12 below the root here.)
    assert!(relative(found, critical) < 1e-10, "{found} against {critical}");
    figure("payload.rod_critical_speed.relative", format!("{:.1e}", relative(found, critical)));
    assert!(found < BareRod::new().critical_speed(&[0.0]).unwrap());
    let past = rod.natural_frequencies::<2>(&Pose::new([0.0], [1.001 * critical]));
    assert!(matches!(past, Err(Error::PastCriticalSpeed { .. })), "{past:?}");
    let mut rates = [0.0; 2];
    assert_eq!(rod.growth_rates(&Pose::new([0.0], [0.999 * critical]), &mut rates).unwrap(), 0);
    assert_eq!(rod.growth_rates(&Pose::new([0.0], [1.001 * critical]), &mut rates).unwrap(), 1);
}

/// The roots `x = beta l` of the clamped beam with a tip mass `m` and rotary inertia `J` at rest
/// (BENDING §5): with `V = a (cosh - cos) + b (sinh - sin)` of `beta s`, the tip's conditions
/// `E I V''(l) = J w^2 V'(l)` and `E I V'''(l) = -m w^2 V(l)` (`w^2 = E I beta^4 / (rho A)`)
/// are the boundary determinant with the clamp's two rows eliminated, multiplied out:
///
/// ```text
/// 1 + cos x cosh x + mu x (cos x sinh x - sin x cosh x) - iota x^3 (sinh x cos x + sin x cosh x)
///   + mu iota x^4 (1 - cos x cosh x) = 0,    mu = m / (rho A l),  iota = J / (rho A l^3)
/// ```
///
/// divided by `cosh x` (which keeps its digits at large `x`); `cos x cosh x = -1` without a body.
fn tip_body_beam_roots(m: f64, j: f64, up_to: f64) -> Vec<f64> {
    let (mu, iota) = (m / LINK_MASS, j / (LINK_MASS * L * L));
    let determinant = |x: f64| {
        let (sech, tanh, c, s) = (1.0 / x.cosh(), x.tanh(), x.cos(), x.sin());
        sech + c + mu * x * (c * tanh - s) - iota * x.powi(3) * (tanh * c + s)
            + mu * iota * x.powi(4) * (sech - c)
    };
    let steps = 20_000;
    let mut roots = Vec::new();
    for k in 0..steps {
        let (lo, hi) = (up_to * k as f64 / steps as f64 + 1e-9, up_to * (k + 1) as f64 / steps as f64);
        if determinant(lo).signum() != determinant(hi).signum() {
            roots.push(
                bracketed_zero(&determinant, (lo, determinant(lo)), (hi, determinant(hi)), None, hi).unwrap(),
            );
        }
    }
    roots
}

#[test]
fn a_bending_link_with_a_payload_at_rest_has_the_closed_form_spectrum() {
    let (m, j) = (0.27, 0.002);
    let beam = LoadedBeam::new();
    assert_eq!(beam.payload(), Payload { mass: m, inertia: j });
    let found: [f64; 10] = beam.natural_frequencies(&Pose::new([0.0], [0.0])).unwrap();
    // At rest the fields do not couple: the spectrum is the bending roots' and the rod's,
    // interleaved.
    let bending_scale = (E * I / (RHO * A * L.powi(4))).sqrt();
    let mut closed: Vec<f64> =
        tip_body_beam_roots(m, j, 60.0).into_iter().map(|x| x * x * bending_scale).collect();
    closed.extend(rod_frequencies(m, 0.0, 3));
    closed.sort_by(f64::total_cmp);
    let worst = found.iter().zip(&closed).map(|(f, c)| relative(*f, *c)).fold(0.0, f64::max);
    figure("payload.beam_at_rest.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-10, "{found:?} against {:?}", &closed[..10]);
    // Without the payload the first bending frequency is the cantilever's, 3.516 of the scale.
    let free = LoadedBeam::new().with_payload(Payload::NONE).unwrap();
    let [first]: [f64; 1] = free.natural_frequencies(&Pose::new([0.0], [0.0])).unwrap();
    assert!(relative(first, 1.875_104_068_711_961_2_f64.powi(2) * bending_scale) < 1e-10);
    assert!(found[0] < 0.6 * first, "the payload lowers the first bending frequency");
}

/// The declared link's bending solvers against the runtime's cantilever with the same tip body,
/// made by hand: the payload reaches every one of them, turning and accelerating.
#[test]
fn every_bending_solver_of_the_last_link_carries_the_payload() {
    let payload = Payload { mass: 0.4, inertia: 0.003 };
    let beam = LoadedBeam::new().with_payload(payload).unwrap();
    let period = (RHO * A * L.powi(4) / (E * I)).sqrt();
    for eta in [0.0, 3.0, 9.0] {
        let rate = eta / period;
        let pose = Pose::new([0.0], [rate]);
        let hand = Cantilever { ea: E * A, ei: E * I, rho_a: RHO * A, length: L, rate, tip: payload };
        let found: [f64; 6] = beam.link_natural_frequencies(&pose, Link(0)).unwrap();
        let by_hand: [f64; 6] = hand.natural_frequencies().unwrap();
        for (f, h) in found.iter().zip(&by_hand) {
            assert!(relative(*f, *h) < 1e-12, "eta {eta}: {found:?} against {by_hand:?}");
        }
        let mode = beam.link_bending_mode(&pose, Link(0), 1).unwrap();
        let by_hand_mode = hand.mode(1).unwrap();
        assert!(relative(mode.frequency(), by_hand_mode.frequency()) < 1e-12);
        for s in [0.3, 1.0] {
            let (a, b) = (mode.at(s).unwrap(), by_hand_mode.at(s).unwrap());
            for k in 0..2 {
                assert!((a[k] - b[k]).norm() < 1e-10, "eta {eta}, s {s}: {a:?} against {b:?}");
            }
        }
        // The forced field on (U, V): the hand-made cantilever's on (U, W) with the Coriolis
        // couplings turned a quarter period (`V = i W`).
        let tension = hand.tension().unwrap();
        let bare = LoadedBeam::new().with_payload(Payload::NONE).unwrap();
        for w in [20.0, 150.0, 3000.0] {
            let real = hand.field(w, tension);
            let field = BeamField {
                ea: real.ea,
                ei: real.ei,
                length: real.length,
                a_uu: real.a_uu.into(),
                a_uv: Complex::new(0.0, -real.a_uv),
                a_vu: Complex::new(0.0, real.a_vu),
                a_vv: real.a_vv.into(),
                tension,
                modulus: Complex::new(1.0, 0.0),
            };
            let close = |a: Complex<f64>, b: Complex<f64>, what: &str| {
                assert!(
                    (a - b).norm() <= 1e-10 * b.norm().max(1e-300),
                    "eta {eta}, w {w}, {what}: {a} against {b}"
                );
            };
            let matrix = beam.link_receptance_matrix(&pose, Link(0), w).unwrap();
            let by_hand = hand.tip_receptance(w, &field).unwrap();
            for (row, hand_row) in matrix.iter().zip(&by_hand) {
                for (x, y) in row.iter().zip(hand_row) {
                    close(*x, *y, "receptance");
                }
            }
            let moved = beam.link_transmissibility(&pose, Link(0), w).unwrap();
            for (x, y) in moved.iter().zip(&hand.transmissibility(w, &field).unwrap()) {
                close(*x, *y, "transmissibility");
            }
            let free = bare.link_receptance_matrix(&pose, Link(0), w).unwrap();
            assert!(
                (matrix[1][1] - free[1][1]).norm() > 1e-3 * free[1][1].norm(),
                "w {w}: the payload counts"
            );
        }
    }
}

/// Under an angular acceleration `a` at rest the link bends statically under `-rho A a s` along
/// it, the payload's inertia `-m a l` across its tip and its rotary inertia's `-J a`: by
/// superposition of the cantilever's closed forms, `E I v(l) = 11 q l^5 / 120 + P l^3 / 3 +
/// M l^2 / 2` and the root moment `q l^3 / 3 + P l + M` (`q = -rho A a`, `P = -m a l`, `M = -J a`).
#[test]
fn the_static_bending_of_a_link_carries_its_payload() {
    let (m, j) = (0.27, 0.002);
    for a in [30.0, -12.5] {
        let pose = Pose::new([0.0], [0.0]).with_accelerations([a]);
        let steady = LoadedBeam::new().link_steady_state(&pose, Link(0)).unwrap();
        let (q, p, moment) = (-RHO * A * a, -m * a * L, -j * a);
        let ei = E * I;
        let tip = (11.0 * q * L.powi(5) / 120.0 + p * L.powi(3) / 3.0 + moment * L * L / 2.0) / ei;
        let root = q * L.powi(3) / 3.0 + p * L + moment;
        let found = steady.transverse_displacement(L).unwrap();
        assert!(relative(found, tip) < 1e-10, "a {a}: {found:e} against {tip:e}");
        let found = steady.root_bending_moment().unwrap();
        assert!(relative(found, root) < 1e-10, "a {a}: {found:e} against {root:e}");
    }
}

#[test]
fn a_runtime_payload_gives_what_the_declared_one_gives() {
    let declared = LoadedRod::new();
    let runtime = RuntimeRod::new().with_payload(Payload::new(0.27, 0.0).unwrap()).unwrap();
    let pose = Pose::new([0.0], [700.0]);
    assert_eq!(declared.receptance(&pose, 3000.0).unwrap(), runtime.receptance(&pose, 3000.0).unwrap());
    assert_eq!(
        declared.natural_frequencies::<5>(&pose).unwrap(),
        runtime.natural_frequencies::<5>(&pose).unwrap()
    );
    assert_eq!(
        declared.steady_state(&pose).unwrap().tip_displacements(),
        runtime.steady_state(&pose).unwrap().tip_displacements()
    );
    // No payload is the free tip, whose closed forms the general path meets to rounding.
    let none = RuntimeRod::new();
    assert_eq!(none.payload(), Payload::NONE);
    for (w, rate) in [(3000.0, 0.0), (12_000.0, 800.0)] {
        let pose = Pose::new([0.0], [rate]);
        let (a, b) = (none.receptance(&pose, w).unwrap(), BareRod::new().receptance(&pose, w).unwrap());
        assert!(relative(a.re, b.re) < 1e-13, "{a} against {b}");
        let fa: [f64; 4] = none.natural_frequencies(&pose).unwrap();
        let fb: [f64; 4] = BareRod::new().natural_frequencies(&pose).unwrap();
        for (x, y) in fa.iter().zip(&fb) {
            assert!(relative(*x, *y) < 1e-13, "{fa:?} against {fb:?}");
        }
    }
    // A changed payload is a changed chain value.
    assert_ne!(declared, declared.with_payload(Payload::new(0.3, 0.0).unwrap()).unwrap());
    assert_eq!(format!("{declared:?}"), "LoadedRod { payload: Payload { mass: 0.27, inertia: 0.0 } }");
}

transflex::chain! {
    /// A rod with a payload of 185 times its own mass: solved in f64, refused in f32.
    pub struct OverloadedRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        payload(m = 50.0),
    }
}

#[test]
fn a_payload_out_of_range_is_refused() {
    for (mass, inertia) in
        [(-0.1, 0.0), (f64::NAN, 0.0), (0.0, -1e-300), (f64::INFINITY, 0.0), (0.1, f64::NAN)]
    {
        let refused = LoadedRod::new().with_payload(Payload { mass, inertia });
        assert!(matches!(refused, Err(Error::NonFinite { .. })), "{mass}, {inertia}: {refused:?}");
        assert!(Payload::new(mass, inertia).is_err());
    }
    // Heavier than `Real::HEAVIEST_BODY` times the link (1e6 in f64, 100 in f32) its lowest mode
    // would lie within the spectra's resolution of zero: refused where it is set, and a declared
    // one in the scalar that cannot resolve it.
    let heavy = |m: f64| Payload::new(m, 0.0).unwrap();
    assert!(LoadedRod::new().with_payload(heavy(0.99e6 * LINK_MASS)).is_ok());
    assert!(matches!(LoadedRod::new().with_payload(heavy(1.01e6 * LINK_MASS)), Err(Error::NonFinite { .. })));
    assert!(LoadedRod::new().with_payload(Payload::new(0.0, 1.01e6 * LINK_MASS * L * L).unwrap()).is_err());
    let in_f32 = |m: f32| LoadedRod::<f32>::new().with_payload(Payload::new(m, 0.0).unwrap());
    assert!(in_f32(99.0 * LINK_MASS as f32).is_ok() && in_f32(101.0 * LINK_MASS as f32).is_err());
    let at_rest = Pose::of([0.0f32], [0.0]);
    let refused = OverloadedRod::<f32>::new().natural_frequencies::<2>(&at_rest);
    assert!(matches!(refused, Err(Error::NonFinite { .. })), "{refused:?}");
    let [w]: [f64; 1] = OverloadedRod::new().natural_frequencies(&Pose::at_rest()).unwrap();
    let [x] = tip_mass_roots(LINK_MASS / 50.0, 1)[..] else { unreachable!() };
    assert!(relative(w, x / L * wave_speed()) < 1e-12, "{w}");
}

#[test]
fn the_decoupled_model_carries_the_payload_on_the_last_link_only() {
    let arm = LoadedArm::new();
    let pose = Pose::new([0.0, 0.3], [20.0, 0.0]);
    // The decoupled model carries it on the last link only.
    let carried: [f64; 3] = arm.link_natural_frequencies(&pose, LoadedArm::FORE).unwrap();
    let free: [f64; 3] =
        arm.with_payload(Payload::NONE).unwrap().link_natural_frequencies(&pose, LoadedArm::FORE).unwrap();
    assert!(carried[0] < 0.7 * free[0], "{carried:?} against {free:?}");
    let upper: [f64; 3] = arm.link_natural_frequencies(&pose, LoadedArm::UPPER).unwrap();
    let upper_free: [f64; 3] =
        arm.with_payload(Payload::NONE).unwrap().link_natural_frequencies(&pose, LoadedArm::UPPER).unwrap();
    assert_eq!(upper, upper_free, "the payload is at the last link's tip only");
}

transflex::chain! {
    /// Two collinear links of one material and section, with a payload: one rod of 1.7 m.
    pub struct LoadedPair {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.7),
        payload(m = 0.5),
    }
}

transflex::chain! {
    /// The same links with a hub at their joint: a rod with a lumped mass 1 m from its base.
    pub struct HubbedPair {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        hub(m = 0.3, J = 1e-3),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.7),
    }
}

/// The fixed rod of length `length` with a point mass `m` at `a` from its base and a free tip,
/// turning rigidly at `rate` (BENDING §5's "collinear chain ... is one long beam", axially): with
/// `U = A sin(k s)` inside and `B cos(k (L - s))` outside, the mass's jump in force
/// `E A [U'] = -m (w^2 + Omega^2) U(a)`, its frequencies solve
/// `cos(k L) = (m k / (rho A)) sin(k a) cos(k (L - a))` (`m (w^2 + Omega^2) = m E k^2 / rho`).
/// At `a = L` it is the tip mass's `x tan x = rho A L / m`.
fn lumped_rod_frequencies(length: f64, a: f64, m: f64, rate: f64, count: usize) -> Vec<f64> {
    let mu = m / (RHO * A);
    let f = |k: f64| (k * length).cos() - mu * k * (k * a).sin() * (k * (length - a)).cos();
    let (steps, top) = (40_000, (count as f64 + 1.0) * std::f64::consts::PI / length);
    let mut out = Vec::new();
    for i in 0..steps {
        let (lo, hi) = (top * i as f64 / steps as f64 + 1e-12, top * (i + 1) as f64 / steps as f64);
        if f(lo).signum() != f(hi).signum() && out.len() < count {
            let k = bracketed_zero(&f, (lo, f(lo)), (hi, f(hi)), None, hi).unwrap();
            out.push(((wave_speed() * k).powi(2) - rate * rate).sqrt());
        }
    }
    out
}

#[test]
fn a_collinear_pair_with_a_payload_is_one_long_rod_with_a_tip_mass() {
    let length = 1.7;
    let mut worst: f64 = 0.0;
    for m in [0.5, 2.0, 0.02] {
        let pair = LoadedPair::new().with_payload(Payload::new(m, 0.0).unwrap()).unwrap();
        let critical = {
            let [x] = tip_mass_roots(RHO * A * length / m, 1)[..] else { unreachable!() };
            x / length * wave_speed()
        };
        for rate in [0.0, 300.0, 0.8 * critical] {
            let pose = Pose::rigid([0.0, 0.0], rate);
            let found: [f64; 5] = pair.natural_frequencies(&pose).unwrap();
            let closed = lumped_rod_frequencies(length, length, m, rate, 5);
            for (f, c) in found.iter().zip(&closed) {
                worst = worst.max(relative(*f, *c));
            }
            // The tip receptance of the long rod with the tip mass.
            for w in [900.0, 4000.0, 11_000.0] {
                let k = (RHO * (w * w + rate * rate) / E).sqrt();
                let (x, ea) = (k * length, E * A);
                let closed = x.sin() / (ea * k * x.cos() - m * (w * w + rate * rate) * x.sin());
                let found = pair.receptance(&pose, w).unwrap();
                worst = worst.max(relative(found.re, closed));
            }
        }
        let found = pair.critical_speed(&[0.0, 0.0]).unwrap();
        assert!(relative(found, critical) < 1e-9, "m {m}: critical speed {found} against {critical}");
        // Its steady state: the long rod's, pulled by the payload.
        let rate = 0.5 * critical;
        let k = rate / wave_speed();
        let (x, pull, ea) = (k * length, m * rate * rate, E * A);
        let denominator = ea * k * x.cos() - pull * x.sin();
        let closed_tip = (ea * (x.sin() - x * x.cos()) + length * pull * x.sin()) / denominator;
        let steady = pair.steady_state(&Pose::rigid([0.0, 0.0], rate)).unwrap();
        let tip: f64 = steady.tip_displacements().iter().sum();
        assert!(relative(tip, closed_tip) < 1e-9, "m {m}: {tip:e} against {closed_tip:e}");
    }
    figure("payload.coupled_long_rod.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-10, "{worst:e}");
}

#[test]
fn a_hub_between_collinear_links_is_a_lumped_mass_along_one_rod() {
    let pair = HubbedPair::new();
    let mut worst: f64 = 0.0;
    for rate in [0.0, 500.0, 2000.0] {
        let pose = Pose::rigid([0.0, 0.0], rate);
        let found: [f64; 6] = pair.natural_frequencies(&pose).unwrap();
        let closed = lumped_rod_frequencies(1.7, 1.0, 0.3, rate, 6);
        for (f, c) in found.iter().zip(&closed) {
            worst = worst.max(relative(*f, *c));
        }
    }
    figure("payload.coupled_hub.worst", format!("{worst:.1e}"));
    assert!(worst < 1e-10, "{worst:e}");
}

transflex::chain! {
    /// Three links of two materials with a hub at each joint and a payload.
    pub struct Gripper {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.9),
        hub(m = 0.8),
        link(E = 210e9, rho = 7850.0, A = 3e-5, l = 0.6),
        hub(m = 0.25, J = 2e-4),
        link(E = 70e9, rho = 2700.0, A = 4e-5, l = 0.4),
        payload(m = 0.4, J = 1e-3),
    }
}

/// Random poses (bent joints, rigid rotation, relative rates and accelerations) of the gripper
/// with random payloads, against the finite elements with the same point masses: the receptance
/// (extrapolated from 16 and 32 elements a link) and, at the conservative poses, the spectrum (10
/// elements a link).
#[test]
fn a_chain_with_hubs_and_a_payload_matches_the_finite_elements() {
    let links = [
        fe::LinkParams { e: 70e9, rho: 2700.0, a: 1e-4, l: 0.9, eta: 0.0 },
        fe::LinkParams { e: 210e9, rho: 7850.0, a: 3e-5, l: 0.6, eta: 0.0 },
        fe::LinkParams { e: 70e9, rho: 2700.0, a: 4e-5, l: 0.4, eta: 0.0 },
    ];
    let mut rng = rng::Rng(4242);
    let (mut worst_receptance, mut worst_frequency): (f64, f64) = (0.0, 0.0);
    for case in 0..12 {
        let m = rng.range(0.0, 1.5);
        let chain = Gripper::new().with_payload(Payload::new(m, 0.0).unwrap()).unwrap();
        let masses = [0.8, 0.25, m];
        let angles = [rng.range(-3.0, 3.0), rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)];
        let rigid = case % 2 == 0;
        let rates = if rigid { [rng.range(-400.0, 400.0), 0.0, 0.0] } else { [200.0, -80.0, 50.0] };
        let accelerations = if rigid { [0.0; 3] } else { [rng.range(-300.0, 300.0), 0.0, 0.0] };
        let pose = Pose::new(angles, rates).with_accelerations(accelerations);
        for w in [rng.range(100.0, 3000.0), rng.range(3000.0, 20_000.0)] {
            let found = match chain.receptance(&pose, w) {
                Ok(z) => z,
                Err(Error::AtResonance { .. }) => continue,
                Err(e) => panic!("case {case}: {e}"),
            };
            let element = |ne| {
                fe::receptance_carrying(&links, &masses, false, &angles, &rates, &accelerations, w, ne).0
            };
            let (coarse, fine) = (element(16), element(32));
            // Cubic elements: the error falls as h^6 in a receptance; the extrapolation's own
            // error well below the difference.
            let extrapolated = fine + (fine - coarse) / 63.0;
            let error = (found - extrapolated).norm() / extrapolated.norm();
            assert!(error < 1e-6, "case {case}, w {w}: {found} against {extrapolated} ({error:e})");
            worst_receptance = worst_receptance.max(error);
        }
        if rigid {
            let found: [f64; 4] = chain.natural_frequencies(&pose).unwrap();
            let elements = fe::eigenvalues_carrying(&links, &masses, false, &angles, &rates, 10);
            for (f, e) in found.iter().zip(&elements) {
                let error = relative(*f, e.im);
                assert!(error < 1e-6, "case {case}: {found:?} against {elements:?}");
                worst_frequency = worst_frequency.max(error);
            }
        }
    }
    figure("payload.coupled_fe.receptance", format!("{worst_receptance:.1e}"));
    figure("payload.coupled_fe.frequencies", format!("{worst_frequency:.1e}"));
}

/// The chain in motion carries its payload: its harmonic response turning rigidly is the
/// receptance's.
#[test]
fn the_simulation_carries_the_payload() {
    let pair = LoadedPair::new();
    let pose = Pose::rigid([0.3, 1.1], 200.0);
    let w = 3000.0;
    let exact = pair.receptance(&pose, w).unwrap();
    let free = pair.with_payload(Payload::NONE).unwrap().receptance(&pose, w).unwrap();
    let sim = pair.simulation::<8>(&pose, transflex::Start::Steady, transflex::Damping::none()).unwrap();
    let response = harmonic::harmonic_response(sim, w);
    let error = (response - exact).norm() / exact.norm();
    figure("payload.simulation.harmonic", format!("{error:.1e}"));
    assert!(error < 1e-4, "{response} against {exact} ({error:e})");
    assert!((free - exact).norm() > 0.05 * exact.norm(), "the payload changes the response");
}

/// A heavy payload nearly pins the tip across: a mode whose tip barely moves, scaled to a unit tip
/// displacement, has its shares of energy to the rounding of its states, and gives them.
#[test]
fn the_energy_shares_of_a_mode_whose_tip_barely_moves_are_found() {
    let payload = Payload::new(1.35, 6.075e-4).unwrap();
    let beam = LoadedBeam::new().with_payload(payload).unwrap();
    let rate = 6.0 / (RHO * A * L.powi(4) / (E * I)).sqrt();
    let mode = beam.link_bending_mode(&Pose::new([0.0], [rate]), Link(0), 2).unwrap();
    let [along, across] = mode.energy_shares().unwrap();
    assert!((along + across - 1.0).abs() < 1e-12 && across > 0.999, "{along}, {across}");
    // Its tip moves along the link (the Coriolis force), hardly across.
    let [u, v] = mode.at(L).unwrap();
    assert!(u.re > 0.99 && v.im.abs() < 0.05, "{u}, {v}");
}

/// A link rigid in bending turns rigidly across, `l` per radian of its joint, and along it the
/// turn's Coriolis force `-2 Omega (i w) s psi` drives its axial field: with
/// `U = B sin(k s) + (q/z) s`, `q = -2 Omega i w / c^2`, `z = (w^2 + Omega^2)/c^2` and the tip's
/// `E A U'(l) = m (w^2 + Omega^2) U(l) - m p l`, `B = -E A q / (z (E A k cos kl - m c^2 z sin kl))`.
/// A very stiff bending link, which turns as a rigid one, has the same along component.
#[test]
fn a_link_rigid_in_bending_has_its_joint_transmissibility_in_closed_form() {
    let ea = E * A;
    let c2 = wave_speed().powi(2);
    let mut worst: f64 = 0.0;
    for m in [0.0, 0.27, 1.0] {
        let rod = RuntimeRod::new().with_payload(Payload::new(m, 0.0).unwrap()).unwrap();
        for rate in [0.0, 150.0, 1500.0] {
            let pose = Pose::new([0.4], [rate]);
            for w in [30.0, 900.0, 6000.0] {
                let [along, across] = rod.link_transmissibility(&pose, Link(0), w).unwrap();
                let z = (w * w + rate * rate) / c2;
                let k = z.sqrt();
                let q = Complex::new(0.0, -2.0 * rate * w / c2);
                let b = -q * ea / (z * (ea * k * (k * L).cos() - m * c2 * z * (k * L).sin()));
                let closed = b * (k * L).sin() + q * (L / z);
                let error = (along - closed).norm() / closed.norm().max(1e-300);
                if rate == 0.0 {
                    assert_eq!(along.norm(), 0.0, "at rest nothing drives the axial field");
                } else {
                    worst = worst.max(error);
                }
                assert_eq!(across, Complex::new(L, 0.0));
            }
        }
    }
    figure("payload.rigid_transmissibility.worst", format!("{worst:.1e}"));
    // (The closed form's two terms cancel to `q l^3 / 3` slowly: it keeps 1e-12 there.)
    assert!(worst < 1e-10, "{worst:e}");
}

transflex::chain! {
    /// The paper's link, bending and a thousand times stiffer in bending than its square section.
    pub struct StiffBeam {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 1e3 * 1e-4 * 1e-4 / 12.0),
        payload(m = 0.3),
    }
}

#[test]
fn a_stiff_bending_link_turns_as_a_rigid_one() {
    let rod = RuntimeRod::new().with_payload(Payload::new(0.3, 0.0).unwrap()).unwrap();
    let pose = Pose::new([0.0], [300.0]);
    for w in [5.0, 15.0] {
        let [rigid_along, rigid_across] = rod.link_transmissibility(&pose, Link(0), w).unwrap();
        let [along, across] = StiffBeam::new().link_transmissibility(&pose, Link(0), w).unwrap();
        // Well below its first bending frequency (690 rad/s with the payload) the stiff link's turn
        // is a rigid one's to the order of (w / w_1)^2 and of the steady strain.
        assert!(
            (along - rigid_along).norm() < 2e-3 * rigid_along.norm(),
            "w {w}: {along} against {rigid_along}"
        );
        assert!((across - rigid_across).norm() < 2e-3 * L, "w {w}: {across} against {rigid_across}");
    }
}

/// In single precision, a payload set at run time: the bending link's spectrum and receptance
/// matrix and the coupled gripper's spectrum against f64.
#[test]
fn single_precision_carries_the_payload() {
    let pose = Pose::new([0.3], [60.0]);
    let payload = Payload::new(0.4, 3e-4).unwrap();
    let double: [f64; 5] =
        LoadedBeam::new().with_payload(payload).unwrap().natural_frequencies(&pose).unwrap();
    let single: [f32; 5] = LoadedBeam::<f32>::new()
        .with_payload(Payload::new(0.4, 3e-4).unwrap())
        .unwrap()
        .natural_frequencies(&pose.cast())
        .unwrap();
    let mut worst: f64 = 0.0;
    for (d, s) in double.iter().zip(&single) {
        worst = worst.max(relative(f64::from(*s), *d));
    }
    let pose3 = Pose::rigid([0.2, 1.0, -0.5], 150.0);
    let double: [f64; 4] = Gripper::new().natural_frequencies(&pose3).unwrap();
    let single: [f32; 4] = Gripper::<f32>::new().natural_frequencies(&pose3.cast()).unwrap();
    for (d, s) in double.iter().zip(&single) {
        worst = worst.max(relative(f64::from(*s), *d));
    }
    figure("payload.single_precision.frequencies", format!("{worst:.1e}"));
    assert!(worst < 1e-5, "{worst:e}");
}
