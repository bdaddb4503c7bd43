//! A bending link in the decoupled model, the rotating cantilever (BENDING §4–5): the runtime's
//! series solution against an independent finite-element model, over the nondimensional rate
//! `eta = Omega T` from 0 to 12, `T = sqrt(rho A l^4 / (E I))`, with and without a tip body.

#[path = "support/beam_fe.rs"]
mod beam_fe;
#[path = "support/figures.rs"]
mod figures;

use figures::figure;

use beam_fe::RotatingBeam;
use transflex_runtime::Payload;
use transflex_runtime::solvers::beam::Cantilever;
use transflex_runtime::solvers::spectrum::bracketed_zero;

/// The paper's aluminium link, square section.
const E: f64 = 70e9;
const RHO: f64 = 2700.0;
const A: f64 = 1e-4;
const I: f64 = A * A / 12.0;
const L: f64 = 1.0;

/// The bending time `T = sqrt(rho A l^4 / (E I))` of the link of section `A` and `I`: the rate
/// `eta / T` is `eta` nondimensional.
fn bending_time(i: f64) -> f64 {
    (RHO * A * L.powi(4) / (E * i)).sqrt()
}

#[test]
fn the_rotating_cantilever_matches_the_finite_elements_from_rest_to_eta_12() {
    let period = bending_time(I);
    let up_to = 1500.0;
    let (mut worst, mut finest, mut published): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for (mass, inertia) in [(0.0, 0.0), (0.27, 0.002)] {
        for eta in [0.0, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0] {
            let rate = eta / period;
            let tip = Payload { mass, inertia };
            let c = Cantilever { ea: E * A, ei: E * I, rho_a: RHO * A, length: L, rate, tip };
            let fe = RotatingBeam {
                ea: E * A,
                ei: E * I,
                rho_a: RHO * A,
                l: L,
                rate,
                tip_mass: mass,
                tip_inertia: inertia,
            };
            let (coarse, fine) = (fe.frequencies(24, up_to), fe.frequencies(48, up_to));
            let series = determinant_zeros(&c, 1.0, up_to, 1500);
            assert_eq!(series.len(), fine.len(), "eta {eta}, tip {tip:?}: {series:?} against {fine:?}");
            assert_eq!(coarse.len(), fine.len());
            for (n, ((s, f), g)) in series.iter().zip(&fine).zip(&coarse).enumerate() {
                // Cubic elements converge as h^4 in frequency: the finer mesh is 16 times nearer
                // than the two meshes are to each other, and their extrapolation nearer still.
                let discretisation = (g - f).abs() / 15.0;
                let extrapolated = f - (g - f) / 15.0;
                // (Slowest next to a neutral mode: a tip body's pull against its spin softening
                // leaves the in-plane turn about the base to E I alone, the difference of terms
                // the elements resolve as h^4 each.)
                assert!(
                    discretisation < 1e-4 * f,
                    "eta {eta}, mode {n}: the elements have not converged: {f}, {g}"
                );
                let error = (s / extrapolated - 1.0).abs();
                // The extrapolation leaves the next order, h^6: up to 1e-7 next to the neutral
                // mode, 1e-9 elsewhere. (Without the Coriolis coupling the first frequency at
                // eta = 12 moves by 1e-3, without the geometric stiffness by a factor: see the
                // runtime's tests.)
                assert!(
                    error < 2e-7,
                    "eta {eta}, tip {tip:?}, mode {n}: series {s}, elements {f} (extrapolated {extrapolated})"
                );
                worst = worst.max(error);
                finest = finest.max((s / f - 1.0).abs());
            }
            if mass == 0.0 {
                // Hodges & Rutkowski's first flapwise frequencies of the inextensible rotating
                // cantilever; in the plane of rotation the spin softening takes Omega^2 off its
                // square. What differs is this model's: the axial stretch (`(Omega l / c)^2`,
                // 1.2e-3 at eta = 12) and the Coriolis coupling with the axial field.
                let flapwise = match eta as u32 {
                    0 => 3.5160,
                    1 => 3.6816,
                    2 => 4.1373,
                    4 => 5.5850,
                    6 => 7.3604,
                    8 => 9.2568,
                    10 => 11.2023,
                    _ => 13.1702,
                };
                let in_plane = f64::sqrt(flapwise * flapwise - eta * eta);
                let found = series[0] * period;
                println!("eta {eta}: first in-plane frequency w T = {found:.5}, published {in_plane:.5}");
                assert!((found / in_plane - 1.0).abs() < 1e-3, "eta {eta}: {found} against {in_plane}");
                published = published.max((found / in_plane - 1.0).abs());
            }
        }
    }
    println!(
        "series against the elements extrapolated from 24 and 48: worst relative difference {worst:.1e} (against 48 elements {finest:.1e})"
    );
    figure("bending.elements.worst", format!("{worst:.1e}"));
    figure("bending.elements.finest", format!("{finest:.1e}"));
    figure("bending.published.worst", format!("{published:.1e}"));
}

#[path = "support/rng.rs"]
mod rng;

/// Random cantilevers: rates from rest to eta = 12, with and without a tip body.
fn random_cantilevers(count: usize, seed: u64) -> Vec<(Cantilever<f64>, RotatingBeam)> {
    let mut rng = rng::Rng(seed);
    let period = bending_time(I);
    (0..count)
        .map(|k| {
            let rate = rng.range(0.0, 12.0) / period * if k % 2 == 0 { 1.0 } else { -1.0 };
            let (mass, inertia) =
                if k % 3 == 0 { (0.0, 0.0) } else { (rng.range(0.0, 0.5), rng.range(0.0, 0.005)) };
            both_models(E * I, rate, Payload { mass, inertia })
        })
        .collect()
}

/// The link of the paper's section but for its `E I`, turning at `rate` with the body `tip`: the
/// runtime's cantilever and the finite elements' beam.
fn both_models(ei: f64, rate: f64, tip: Payload<f64>) -> (Cantilever<f64>, RotatingBeam) {
    let c = Cantilever { ea: E * A, ei, rho_a: RHO * A, length: L, rate, tip };
    let fe = RotatingBeam {
        ea: E * A,
        ei,
        rho_a: RHO * A,
        l: L,
        rate,
        tip_mass: tip.mass,
        tip_inertia: tip.inertia,
    };
    (c, fe)
}

#[test]
fn the_count_and_the_frequencies_are_the_finite_elements() {
    let up_to = 1500.0;
    let (mut counted, mut compared, mut worst) = (0, 0, 0.0f64);
    for (c, fe) in random_cantilevers(32, 7) {
        let tension = c.tension().unwrap();
        let (coarse, fine) = (fe.frequencies(24, up_to), fe.frequencies(48, up_to));
        let reference: Vec<f64> = fine.iter().zip(&coarse).map(|(f, g)| f - (g - f) / 15.0).collect();
        // The count at points between and beside the frequencies.
        let mut rng = rng::Rng(counted as u64 + 1);
        for _ in 0..10 {
            let w = rng.range(0.0, up_to);
            if reference.iter().any(|f| (w / f - 1.0).abs() < 1e-5) {
                continue;
            }
            let expected = reference.iter().filter(|f| **f < w).count();
            assert_eq!(c.count_below(w, tension).unwrap(), expected, "{c:?} at {w}: {reference:?}");
            counted += 1;
        }
        // Every frequency below 1500 rad/s, each isolated by the count: none missed, none
        // spurious (the next counted one lies above). (Against the elements extrapolated: to
        // 1e-6 next to the neutral mode of a heavy tip body turning fast, where they converge
        // slowest.)
        let found: [f64; 8] = c.natural_frequencies().unwrap();
        assert!(
            reference.len() < 8 && found[reference.len()] > up_to * (1.0 - 1e-6),
            "{c:?}: {found:?} against {reference:?}"
        );
        for (n, (w, f)) in found.iter().zip(&reference).enumerate() {
            assert!((w / f - 1.0).abs() < 1e-6, "{c:?}, mode {n}: {w} against {f}");
            worst = worst.max((w / f - 1.0).abs());
            compared += 1;
        }
    }
    println!(
        "{counted} counts equal to the finite elements'; {compared} frequencies below 1500 rad/s within {worst:.1e}, none missed or spurious"
    );
    figure("bending.count.counts", counted);
    figure("bending.count.frequencies", compared);
    figure("bending.count.worst", format!("{worst:.1e}"));
}

transflex::chain! {
    /// The paper's link, bending: a square section, `I = A^2 / 12`.
    pub struct BendingRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 1e-8 / 12.0),
    }
}

transflex::chain! {
    /// A two-link arm whose fore link bends (the upper one is rigid in bending).
    pub struct BendingArm {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7, I = 3.6e-9 / 12.0),
    }
}

/// The runtime's cantilever of the same link, its field written by hand (`Cantilever::field`).
fn by_hand(e: f64, rho: f64, a: f64, l: f64, i: f64, rate: f64) -> Cantilever<f64> {
    Cantilever { ea: e * a, ei: e * i, rho_a: rho * a, length: l, rate, tip: Payload::NONE }
}

#[test]
fn a_declared_bending_link_has_the_derived_fields_frequencies() {
    use transflex::{Error, Pose};
    let period = bending_time(I);
    for eta in [0.0, 3.0, 12.0] {
        let rate = eta / period;
        let pose = Pose::new([0.4], [rate]);
        let derived: [f64; 6] = BendingRod::new().natural_frequencies(&pose).unwrap();
        let expected: [f64; 6] = by_hand(E, RHO, A, L, I, rate).natural_frequencies().unwrap();
        for (n, (d, e)) in derived.iter().zip(&expected).enumerate() {
            assert!((d / e - 1.0).abs() < 1e-13, "eta {eta}, mode {n}: derived {d}, by hand {e}");
        }
        // At rest, the closed form's first root: 3.516 / T.
        if eta == 0.0 {
            assert!((derived[0] * period / 3.516_015_2 - 1.0).abs() < 1e-7, "{}", derived[0] * period);
        }
    }
    // The fore link of the arm, turning at the absolute rate Omega_1 + Omega_2 in the decoupled
    // model; the upper link, rigid in bending, keeps its axial spectrum.
    let pose = Pose::new([0.3, -0.8], [20.0, 35.0]);
    let arm = BendingArm::new();
    let fore: [f64; 4] = arm.link_natural_frequencies(&pose, BendingArm::FORE).unwrap();
    let expected: [f64; 4] = by_hand(E, RHO, 6e-5, 0.7, 3.6e-9 / 12.0, 55.0).natural_frequencies().unwrap();
    for (d, e) in fore.iter().zip(&expected) {
        assert!((d / e - 1.0).abs() < 1e-13, "fore link: derived {d}, by hand {e}");
    }
    let upper: [f64; 1] = arm.link_natural_frequencies(&pose, BendingArm::UPPER).unwrap();
    assert!(upper[0] > 7000.0, "the upper link's first frequency is its axial one: {}", upper[0]);
    // What does not model bending yet refuses rather than answer without it.
    let refused = |r: Result<(), Error>| matches!(r, Err(Error::BendingNotModelled { .. }));
    let rod = BendingRod::new();
    let at_rest = Pose::at_rest();
    assert!(refused(rod.modes::<2>(&at_rest).map(|_| ())));
    assert!(refused(arm.steady_state(&pose).map(|_| ())));
    assert!(refused(arm.natural_frequencies::<2>(&pose).map(|_| ())));
    assert!(refused(arm.receptance(&pose, 10.0).map(|_| ())));
    // The fore link's decoupled receptance along it: the along-along entry of its tip matrix.
    let along = arm.link_receptance(&pose, BendingArm::FORE, 10.0).unwrap();
    let c = by_hand(E, RHO, 6e-5, 0.7, 3.6e-9 / 12.0, 55.0);
    let tension = c.tension().unwrap();
    let (w, rho_a) = (10.0, RHO * 6e-5);
    let field = transflex_runtime::solvers::beam::BeamField {
        a_uu: transflex::Complex::new(c.field(w, tension).a_uu, 0.0),
        a_uv: transflex::Complex::new(0.0, 2.0 * rho_a * 55.0 * w),
        a_vu: transflex::Complex::new(0.0, 2.0 * rho_a * 55.0 * w),
        a_vv: transflex::Complex::new(c.field(w, tension).a_vv, 0.0),
        ea: c.ea,
        ei: c.ei,
        length: c.length,
        tension,
        modulus: transflex::Complex::new(1.0, 0.0),
    };
    let by_hand_matrix = c.tip_receptance(w, &field).unwrap();
    let by_hand_along = by_hand_matrix[0][0];
    assert!((along - by_hand_along).norm() < 1e-12 * along.norm(), "{along} against {by_hand_along}");
    // Its whole tip matrix, turning (the Coriolis coupling across); the upper link, rigid in
    // bending, does not move across.
    let matrix = arm.link_receptance_matrix(&pose, BendingArm::FORE, w).unwrap();
    let largest = by_hand_matrix.iter().flatten().fold(0.0f64, |m, z| m.max(z.norm()));
    for (d, h) in matrix.iter().flatten().zip(by_hand_matrix.iter().flatten()) {
        assert!(
            (d - h).norm() < 1e-12 * largest,
            "fore link's matrix: {matrix:?} against {by_hand_matrix:?}"
        );
    }
    assert!(matrix[0][1].norm() > 1e-6 * largest, "turning couples along and across: {matrix:?}");
    let upper = arm.link_receptance_matrix(&pose, BendingArm::UPPER, w).unwrap();
    let zero = transflex::Complex::new(0.0, 0.0);
    assert_eq!(upper, [[arm.link_receptance(&pose, BendingArm::UPPER, w).unwrap(), zero], [zero, zero]]);
    // Inside the fore link: its point receptance matrix is the hand-written field's, its first
    // entry the point receptance; the upper link's is its point receptance alone.
    let at = BendingArm::FORE.at(0.35);
    let point = arm.link_point_receptance_matrix(&pose, w, at).unwrap();
    let by_hand_point = c.point_receptance(w, &field, 0.35).unwrap();
    for (d, h) in point.iter().flatten().zip(by_hand_point.iter().flatten()) {
        assert!(
            (d - h).norm() < 1e-12 * largest,
            "fore link's point matrix: {point:?} against {by_hand_point:?}"
        );
    }
    assert_eq!(point[0][0], arm.link_point_receptance(&pose, w, at).unwrap());
    let upper_at = BendingArm::UPPER.at(0.5);
    let upper_point = arm.link_point_receptance_matrix(&pose, w, upper_at).unwrap();
    assert_eq!(upper_point, [[arm.link_point_receptance(&pose, w, upper_at).unwrap(), zero], [zero, zero]]);
    assert!(arm.link_point_receptance_matrix(&pose, w, BendingArm::FORE.at(0.71)).is_err());
    assert!(refused(
        arm.simulation::<2>(&pose, transflex::Start::AtRest, transflex::Damping::none()).map(|_| ())
    ));
    // An accelerating link's field is circulatory (the Euler force): its spectrum and modes are
    // refused as taken at constant rates only.
    let accelerating = Pose::new([0.4], [10.0]).with_accelerations([5.0]);
    let changing = |r: Result<(), Error>| matches!(r, Err(Error::ChangingRate { .. }));
    assert!(changing(rod.natural_frequencies::<2>(&accelerating).map(|_| ())));
    assert!(changing(rod.link_bending_mode(&accelerating, transflex::Link(0), 0).map(|_| ())));
}

#[test]
fn a_bending_link_in_single_precision() {
    use transflex::Pose;
    let period = bending_time(I);
    let mut worst: f64 = 0.0;
    for k in 0..=48 {
        let eta = 0.25 * k as f64;
        let single: Pose<1, f32> = Pose::rigid_of([0.2], (eta / period) as f32);
        let double: Pose<1> = single.cast();
        let want: [f64; 6] = BendingRod::new().natural_frequencies(&double).unwrap();
        let got: [f32; 6] = BendingRod::<f32>::new()
            .natural_frequencies(&single)
            .unwrap_or_else(|e| panic!("eta {eta}: {e}"));
        for (w, g) in want.iter().zip(&got) {
            let e = (f64::from(*g) / w - 1.0).abs();
            assert!(e < 2e-5, "eta {eta}: {w} in f64, {g} in f32");
            worst = worst.max(e);
        }
    }
    println!(
        "f32 against f64, the first six frequencies at eta = 0 to 12: worst relative difference {worst:.1e}"
    );
    figure("bending.single_precision.worst", format!("{worst:.1e}"));
    // The modes' shapes (against the unit tip displacement) and energy shares.
    let mut mode_worst: f64 = 0.0;
    for eta in [0.0, 4.0, 12.0] {
        let single: Pose<1, f32> = Pose::rigid_of([0.2], (eta / period) as f32);
        let double: Pose<1> = single.cast();
        for n in [0, 2, 7] {
            let want = BendingRod::new().link_bending_mode(&double, transflex::Link(0), n).unwrap();
            let got = BendingRod::<f32>::new().link_bending_mode(&single, transflex::Link(0), n).unwrap();
            for x in [0.3, 0.7, 1.0] {
                let ([wu, wv], [gu, gv]) = (want.at(x).unwrap(), got.at(x).unwrap());
                let e = (f64::from(gu.re) - wu.re).abs().max((f64::from(gv.im) - wv.im).abs());
                mode_worst = mode_worst.max(e);
            }
            let (ws, gs) = (want.energy_shares().unwrap(), got.energy_shares().unwrap());
            mode_worst = mode_worst.max((f64::from(gs[0]) - ws[0]).abs());
        }
    }
    assert!(mode_worst < 1e-4, "bending modes in f32: {mode_worst}");
    println!("f32 against f64, bending mode shapes and energy shares: {mode_worst:.1e}");
    figure("bending.single_precision.modes", format!("{mode_worst:.1e}"));
    // The tip and point receptance matrices, away from resonances (at 0.3, 0.55 and 1.6 times the
    // first bending frequency, and between the second and third), against each matrix's largest
    // entry.
    let mut receptance_worst: f64 = 0.0;
    for eta in [0.0, 2.0, 6.0, 12.0] {
        let single: Pose<1, f32> = Pose::rigid_of([0.2], (eta / period) as f32);
        let double: Pose<1> = single.cast();
        let f: [f64; 3] = BendingRod::new().natural_frequencies(&double).unwrap();
        for w in [0.3 * f[0], 0.55 * f[0], 1.6 * f[0], 0.5 * (f[1] + f[2])] {
            for at in [None, Some(0.4), Some(0.85)] {
                let (got, want) = match at {
                    None => (
                        BendingRod::<f32>::new().link_receptance_matrix(
                            &single,
                            transflex::Link(0),
                            w as f32,
                        ),
                        BendingRod::new().link_receptance_matrix(
                            &double,
                            transflex::Link(0),
                            f64::from(w as f32),
                        ),
                    ),
                    Some(s) => (
                        BendingRod::<f32>::new().link_point_receptance_matrix(
                            &single,
                            w as f32,
                            transflex::Link(0).at(s),
                        ),
                        BendingRod::new().link_point_receptance_matrix(
                            &double,
                            f64::from(w as f32),
                            transflex::Link(0).at(s),
                        ),
                    ),
                };
                let (got, want) = (got.unwrap(), want.unwrap());
                let largest = want.iter().flatten().fold(0.0f64, |m, z| m.max(z.norm()));
                for (g, w_) in got.iter().flatten().zip(want.iter().flatten()) {
                    let e = (transflex::Complex::new(f64::from(g.re), f64::from(g.im)) - w_).norm() / largest;
                    assert!(e < 1e-4, "eta {eta}, w {w}, at {at:?}: {got:?} in f32, {want:?} in f64");
                    receptance_worst = receptance_worst.max(e);
                }
            }
        }
    }
    println!(
        "f32 against f64, the tip and point receptance matrices: worst {receptance_worst:.1e} of the largest entry"
    );
    figure("bending.single_precision.receptance", format!("{receptance_worst:.1e}"));
}

/// The Euler-Bernoulli cantilever's tip receptance at rest, `V(l) / F`:
/// `(sin x cosh x - cos x sinh x) / (E I beta^3 (1 + cos x cosh x))`, `x = beta l`
/// (`l^3 / (3 E I)` as `w -> 0`).
fn bending_closed_form(ei: f64, rho_a: f64, l: f64, w: f64) -> f64 {
    let beta = (rho_a * w * w / ei).sqrt().sqrt();
    let x = beta * l;
    (x.sin() * x.cosh() - x.cos() * x.sinh()) / (ei * beta.powi(3) * (1.0 + x.cos() * x.cosh()))
}

#[test]
fn the_tip_receptance_is_the_closed_forms_at_rest_and_the_elements_turning() {
    use transflex::{Complex, Pose};
    let (ea, ei, rho_a) = (E * A, E * I, RHO * A);
    // At rest: along, the rod's tan(kl) / (E A k); across, the beam's closed form.
    for w in [5.0, 30.0, 100.0, 700.0, 2000.0, 5000.0] {
        let k = w * (RHO / E).sqrt();
        let along = (k * L).tan() / (ea * k);
        let got = BendingRod::new().receptance(&Pose::at_rest(), w).unwrap();
        assert!((got.re / along - 1.0).abs() < 1e-12 && got.im == 0.0, "w {w}: {got} against {along}");
        let c = by_hand(E, RHO, A, L, I, 0.0);
        let field = |w: f64| transflex_runtime::solvers::beam::BeamField {
            ea,
            ei,
            length: L,
            a_uu: Complex::new(rho_a * w * w, 0.0),
            a_uv: Complex::new(0.0, 0.0),
            a_vu: Complex::new(0.0, 0.0),
            a_vv: Complex::new(rho_a * w * w, 0.0),
            tension: transflex_runtime::solvers::beam::Tension::NONE,
            modulus: Complex::new(1.0, 0.0),
        };
        let matrix =
            BendingRod::new().link_receptance_matrix(&Pose::at_rest(), transflex::Link(0), w).unwrap();
        let by_hand = c.tip_receptance(w, &field(w)).unwrap();
        assert!(
            matrix
                .iter()
                .flatten()
                .zip(by_hand.iter().flatten())
                .all(|(d, h)| (d - h).norm() <= 1e-13 * h.norm())
        );
        assert_eq!(matrix[0][0], got, "its first entry is the receptance");
        let across = bending_closed_form(ei, rho_a, L, w);
        assert!((matrix[1][1].re / across - 1.0).abs() < 1e-11, "w {w}: {} against {across}", matrix[1][1]);
        assert!(matrix[0][1].norm() == 0.0 && matrix[1][0].norm() == 0.0, "uncoupled at rest");
    }
    // Turning and damped: against the elements (extrapolated), the whole matrix.
    let period = bending_time(I);
    let mut worst: f64 = 0.0;
    let mut point_worst: f64 = 0.0;
    for (eta, loss, w) in [(2.0, 0.0, 20.0), (6.0, 0.0, 150.0), (12.0, 0.01, 300.0), (12.0, 0.0, 1200.0)] {
        let rate = eta / period;
        let c = by_hand(E, RHO, A, L, I, rate);
        let tension = c.tension().unwrap();
        let real = c.field(w, tension);
        // On (U, V): the couplings of the real form are i times the complex ones.
        let field = transflex_runtime::solvers::beam::BeamField {
            ea,
            ei,
            length: L,
            a_uu: Complex::new(real.a_uu, 0.0),
            a_uv: Complex::new(0.0, 2.0 * rho_a * rate * w),
            a_vu: Complex::new(0.0, 2.0 * rho_a * rate * w),
            a_vv: Complex::new(real.a_vv, 0.0),
            tension,
            modulus: Complex::new(1.0, loss),
        };
        let matrix = c.tip_receptance(w, &field).unwrap();
        let fe = RotatingBeam { ea, ei, rho_a, l: L, rate, tip_mass: 0.0, tip_inertia: 0.0 };
        let (coarse, fine) = (fe.receptance(24, w, loss), fe.receptance(48, w, loss));
        let scale = matrix.iter().flatten().map(|z| z.norm()).fold(0.0, f64::max);
        for i in 0..2 {
            for j in 0..2 {
                let extrapolated = fine[i][j] + (fine[i][j] - coarse[i][j]) / 15.0;
                let e = (matrix[i][j] - extrapolated).norm() / scale;
                assert!(e < 1e-6, "eta {eta}, w {w}, entry {i}{j}: {} against {extrapolated}", matrix[i][j]);
                worst = worst.max(e);
            }
        }
        // Inside the link: the point receptance matrix at a quarter, half and three quarters of
        // the length, against the elements' nodes there; at the tip it is the tip's, at the
        // clamp zero.
        for quarter in 1..=3 {
            let s = L * quarter as f64 / 4.0;
            let point = c.point_receptance(w, &field, s).unwrap();
            let (coarse, fine) = (
                fe.point_receptance(24, w, loss, 6 * quarter),
                fe.point_receptance(48, w, loss, 12 * quarter),
            );
            for i in 0..2 {
                for j in 0..2 {
                    let extrapolated = fine[i][j] + (fine[i][j] - coarse[i][j]) / 15.0;
                    let e = (point[i][j] - extrapolated).norm() / scale;
                    assert!(
                        e < 1e-6,
                        "eta {eta}, w {w}, s {s}, entry {i}{j}: {} against {extrapolated}",
                        point[i][j]
                    );
                    point_worst = point_worst.max(e);
                }
            }
        }
        let at_tip = c.point_receptance(w, &field, L).unwrap();
        assert!(
            at_tip
                .iter()
                .flatten()
                .zip(matrix.iter().flatten())
                .all(|(p, t)| (p - t).norm() <= 1e-14 * scale)
        );
        assert!(
            c.point_receptance(w, &field, 0.0).unwrap().iter().flatten().all(|z| z.norm() <= 1e-14 * scale)
        );
        assert!(c.point_receptance(w, &field, L * (1.0 + 1e-9)).is_err());
    }
    println!("the tip receptance matrix against the elements: worst {worst:.1e} of its largest entry");
    println!(
        "the point receptance matrix inside the link: worst {point_worst:.1e} of the tip's largest entry"
    );
    figure("bending.receptance.elements", format!("{worst:.1e}"));
    figure("bending.point_receptance.elements", format!("{point_worst:.1e}"));
}

/// The static bending of a turning cantilever under an angular acceleration (BENDING §3, stage 2:
/// the steady force's geometric stiffness, the spin softening, the tip body's inertia) against
/// the elements on 16, 32 and 64, extrapolated twice (Hermite elements converge as `h^4` at the
/// nodes and in the clamp's reactions, then as `h^6`; finer meshes reach the rounding of their
/// stiffness, about 1e-8 at 96). Without the spin softening the worst entry is 93 % off, without
/// the geometric stiffness 560 %.
#[test]
fn the_static_bending_is_the_finite_elements_turning() {
    let period = bending_time(I);
    let mut rng = rng::Rng(11);
    let mut worst: f64 = 0.0;
    for (c, fe) in random_cantilevers(24, 5) {
        let acceleration = rng.range(-2.0, 2.0) / (period * period);
        let tension = c.tension().unwrap();
        let softening = c.rho_a * c.rate * c.rate;
        let bent = c.static_bending(softening, [0.0, acceleration], acceleration, tension).unwrap();
        let (tip, root) = (bent.at(c.length).unwrap(), bent.at(0.0).unwrap());
        let series = [tip.transverse_displacement, tip.slope, root.bending_moment, root.shear_force];
        let meshes = [16, 32, 64].map(|n| fe.static_bending(n, acceleration));
        for k in 0..4 {
            // Richardson's extrapolation twice: the h^4 term, then the h^6 term.
            let once = |c: usize| (16.0 * meshes[c + 1][k] - meshes[c][k]) / 15.0;
            let reference = (64.0 * once(1) - once(0)) / 63.0;
            let error = (series[k] - reference).abs() / reference.abs();
            assert!(error < 1e-8, "{c:?} at {acceleration}, entry {k}: {} against {reference}", series[k]);
            worst = worst.max(error);
        }
    }
    figure("bending.static_bending_fe.worst", format!("{worst:.1e}"));
}

/// A declared bending link's steady state (BENDING §3, stage 2) is the runtime's hand-written
/// cantilever's static bending under the Euler acceleration `dOmega/dt s` across it, with the
/// spin softening `rho A Omega^2` and the steady force (the derivation supplies both: a sign or a
/// term lost there is a difference of order 1); at rest it is the closed form; the arm's fore
/// link turns at its joints' absolute rate and acceleration; f32 follows f64; a link rigid in
/// bending has no bending state to give.
#[test]
fn a_declared_bending_links_steady_state_is_its_static_bending() {
    use transflex::{Error, Pose};
    let (rho_a, ei) = (RHO * A, E * I);
    // At rest, E I v'''' = -q s (q = rho A dOmega/dt), clamped and free: v(l) = -11 q l^5 / (120 E I),
    // v'(l) = -q l^4 / (8 E I), M(0) = -q l^3 / 3, -Q(0) = -q l^2 / 2; M and Q vanish at the tip.
    let acceleration = 40.0;
    let q = rho_a * acceleration;
    let state =
        BendingRod::new().steady_state(&Pose::new([0.2], [0.0]).with_accelerations([acceleration])).unwrap();
    let link = &state.links()[0];
    let tip = link.bending(L).unwrap();
    let root = [-q * L.powi(3) / 3.0, -q * L * L / 2.0];
    let expected = [
        (tip.transverse_displacement, -11.0 * q * L.powi(5) / (120.0 * ei)),
        (tip.slope, -q * L.powi(4) / (8.0 * ei)),
        (link.root_bending_moment().unwrap(), root[0]),
        (link.root_shear_force().unwrap(), root[1]),
        (state.bending(transflex::Link(0).at(0.0)).unwrap().bending_moment, root[0]),
    ];
    for (k, (got, want)) in expected.into_iter().enumerate() {
        assert!((got / want - 1.0).abs() < 1e-13, "entry {k}: {got} against the closed form {want}");
    }
    assert!(
        tip.bending_moment.abs() < 1e-13 * root[0].abs() && tip.shear_force.abs() < 1e-13 * root[1].abs(),
        "{tip:?}"
    );
    assert_eq!(link.tip_displacement(), 0.0, "at rest the link does not stretch");
    // Turning, at eta = Omega T = 2, 6 and 12, accelerating either way: the derived against the
    // hand-written, at points along the link.
    let period = (rho_a * L.powi(4) / ei).sqrt();
    let mut worst: f64 = 0.0;
    for (eta, acceleration) in [(2.0, 30.0), (6.0, -250.0), (12.0, 1000.0), (12.0, 0.0)] {
        let rate = eta / period;
        let pose = Pose::new([0.7], [rate]).with_accelerations([acceleration]);
        let derived = BendingRod::new().steady_state(&pose).unwrap().links()[0];
        let c = by_hand(E, RHO, A, L, I, rate);
        let hand =
            c.static_bending(rho_a * rate * rate, [0.0, acceleration], 0.0, c.tension().unwrap()).unwrap();
        let scale = hand.at(L).unwrap().transverse_displacement.abs().max(f64::MIN_POSITIVE);
        for s in [0.0, 0.25, 0.6, 1.0] {
            let (got, want) = (derived.bending(s).unwrap(), hand.at(s).unwrap());
            let error = (got.transverse_displacement - want.transverse_displacement).abs() / scale;
            assert!(error < 1e-12, "eta {eta}, s {s}: {got:?} against {want:?}");
            assert!((got.bending_moment - want.bending_moment).abs() <= 1e-12 * hand.root_moment().abs());
            worst = worst.max(error);
        }
        assert_eq!(
            derived.transverse_displacement(L).unwrap(),
            derived.bending(L).unwrap().transverse_displacement
        );
        if acceleration == 0.0 {
            assert_eq!(derived.root_bending_moment().unwrap(), 0.0, "a link turning steadily stays straight");
        }
    }
    // The stiffening: at eta = 12 the same acceleration bends the link less than half as much as
    // at rest.
    let bent = |eta: f64| {
        let pose = Pose::new([0.0], [eta / period]).with_accelerations([100.0]);
        BendingRod::new().steady_state(&pose).unwrap().links()[0].transverse_displacement(L).unwrap()
    };
    assert!(bent(12.0).abs() < 0.5 * bent(0.0).abs(), "{} against {} at rest", bent(12.0), bent(0.0));
    // And on, far faster (the solutions growing as the tension's e^(sqrt(N0 l^2 / EI) s) are
    // carried as an orthonormal frame): the deflection keeps falling with the rate.
    let fast = [12.0, 40.0, 100.0, 150.0].map(bent);
    assert!(fast.windows(2).all(|p| p[1].abs() < p[0].abs() && p[1] * p[0] > 0.0), "{fast:?}");
    // The problem is linear: an acceleration of 1e6 rad/s^2 at rest is the closed form too.
    let huge = BendingRod::new().steady_state(&Pose::new([0.0], [0.0]).with_accelerations([1e6])).unwrap();
    let expected = -1e6 * rho_a * L.powi(3) / 3.0;
    let got = huge.links()[0].root_bending_moment().unwrap();
    assert!((got / expected - 1.0).abs() < 1e-13, "{got} against {expected}");
    // The arm's fore link in the decoupled model: its joints' absolute rate 55 rad/s and
    // acceleration 3 - 7 = -4 rad/s^2; the upper link is rigid in bending.
    let pose = Pose::new([0.3, -0.8], [20.0, 35.0]).with_accelerations([3.0, -7.0]);
    let arm = BendingArm::new();
    let fore = arm.link_steady_state(&pose, BendingArm::FORE).unwrap();
    let c = by_hand(E, RHO, 6e-5, 0.7, 3.6e-9 / 12.0, 55.0);
    let hand = c.static_bending(c.rho_a * 55.0 * 55.0, [0.0, -4.0], 0.0, c.tension().unwrap()).unwrap();
    let (got, want) = (fore.root_bending_moment().unwrap(), hand.root_moment());
    assert!((got / want - 1.0).abs() < 1e-12, "fore link: {got} against {want}");
    assert!(got > 0.0, "a link decelerating counterclockwise bends forward: {got}");
    let upper = arm.link_steady_state(&pose, BendingArm::UPPER).unwrap();
    assert!(matches!(upper.root_bending_moment(), Err(Error::RigidInBending)));
    assert!(matches!(upper.bending(0.5), Err(Error::RigidInBending)));
    assert!(upper.root_force() > 0.0, "its axial state stays");
    // Points: a rounding past the tip is the tip, beyond it refused.
    assert!(
        fore.bending(0.7 + 1e-16).is_ok() && fore.bending(0.71).is_err() && fore.bending(f64::NAN).is_err()
    );
    // f32 against f64 at eta = 6.
    let single: Pose<1, f32> = Pose::new([0.7], [6.0 / period]).with_accelerations([-250.0]).cast();
    let one = BendingRod::<f32>::new().steady_state(&single).unwrap().links()[0];
    let double = BendingRod::<f64>::new().steady_state(&single.cast()).unwrap().links()[0];
    let (tip, moments) = (
        double.bending(L).unwrap(),
        [double.root_bending_moment().unwrap(), double.root_shear_force().unwrap()],
    );
    let mut single_worst: f64 = 0.0;
    for s in [0.0, 0.5, 1.0] {
        let (g, w) = (one.bending(s).unwrap(), double.bending(s).unwrap());
        let entries = [
            (g.transverse_displacement, w.transverse_displacement, tip.transverse_displacement),
            (g.slope, w.slope, tip.slope),
            (g.bending_moment, w.bending_moment, moments[0]),
            (g.shear_force, w.shear_force, moments[1]),
        ];
        for (k, (g, w, scale)) in entries.into_iter().enumerate() {
            let error: f64 = (f64::from(g) - w).abs() / scale.abs();
            assert!(error < 3e-5, "f32 at {s}, entry {k}: {g} against {w}");
            single_worst = single_worst.max(error);
        }
    }
    println!(
        "the static bending, derived against hand-written: worst {worst:.1e}; f32 against f64: {single_worst:.1e}"
    );
    figure("bending.static_bending_derived.worst", format!("{worst:.1e}"));
    figure("bending.static_bending_single.worst", format!("{single_worst:.1e}"));
}

/// A bending link's growth rates: none below its critical speed at constant rates, certified by
/// the count of its static stiffness's negative eigenvalues (which does see one: a field softened
/// past its first bending frequency at rest counts it); refused where its rate changes and past
/// its critical speed.
#[test]
fn a_bending_link_has_no_growth_rates_below_its_critical_speed() {
    use transflex::{Error, Pose};
    let period = bending_time(I);
    let mut rates = [0.0; 4];
    for eta in [0.0, 1.0, 6.0, 12.0, 100.0] {
        let pose = Pose::rigid_of([0.4], eta / period);
        assert_eq!(BendingRod::new().growth_rates(&pose, &mut rates), Ok(0), "eta {eta}");
    }
    let critical = BendingRod::new().critical_speed(&[0.4]).unwrap();
    // Near the critical speed (eta about 540) the steady force needs more segments than a carry
    // takes: refused, as the frequencies are there.
    let near = Pose::rigid_of([0.4], 0.999 * critical);
    assert!(matches!(BendingRod::new().growth_rates(&near, &mut rates), Err(Error::NoConvergence)));
    assert!(BendingRod::new().natural_frequencies::<1>(&near).is_err());
    let past = BendingRod::new().growth_rates(&Pose::rigid_of([0.4], 1.01 * critical), &mut rates);
    assert!(matches!(past, Err(Error::PastCriticalSpeed { .. })), "{past:?}");
    let accelerating = Pose::new([0.4], [10.0]).with_accelerations([5.0]);
    let refused = BendingRod::new().growth_rates(&accelerating, &mut rates);
    assert!(matches!(refused, Err(Error::ChangingRate { .. })), "{refused:?}");
    // The count behind the Ok(0) sees a negative static stiffness: the link at rest softened by
    // 1.5 times its first bending frequency's inertia.
    let c = by_hand(E, RHO, A, L, I, 0.0);
    let first = 3.516_015_2 / period;
    let softened = transflex_runtime::solvers::beam::BeamField {
        a_vv: 1.5 * c.rho_a * first * first,
        ..c.field(0.0, transflex_runtime::solvers::beam::Tension::NONE)
    };
    assert_eq!(c.count_of(0.0, &softened), Ok(1));
    assert_eq!(c.count_of(0.0, &c.field(0.0, transflex_runtime::solvers::beam::Tension::NONE)), Ok(0));
}

transflex::chain! {
    /// `BendingArm` with neither link bending: what its upper link must stay.
    pub struct PlainArm {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7),
    }
}

/// A chain that mixes links with and without `I` keeps, for the links without it, today's
/// results: the bending arm's upper link answers every decoupled solver exactly as the same arm
/// declared without any `I` does, at rest, turning and accelerating.
#[test]
fn a_link_without_i_beside_a_bending_one_keeps_its_results() {
    use transflex::Pose;
    let (bending, plain) = (BendingArm::new(), PlainArm::new());
    for pose in [
        Pose::at_rest(),
        Pose::new([0.3, -0.8], [20.0, 35.0]),
        Pose::new([1.1, 0.4], [-150.0, 60.0]).with_accelerations([30.0, -10.0]),
    ] {
        let (b, p) = (BendingArm::UPPER, PlainArm::UPPER);
        let frequencies: [f64; 3] = bending.link_natural_frequencies(&pose, b).unwrap();
        assert_eq!(frequencies, plain.link_natural_frequencies::<3>(&pose, p).unwrap());
        for w in [10.0, 3000.0, 12_000.0] {
            assert_eq!(bending.link_receptance(&pose, b, w), plain.link_receptance(&pose, p, w));
            let (at_b, at_p) = (b.at(0.6), p.at(0.6));
            assert_eq!(
                bending.link_point_receptance(&pose, w, at_b),
                plain.link_point_receptance(&pose, w, at_p)
            );
        }
        let (sb, sp) =
            (bending.link_steady_state(&pose, b).unwrap(), plain.link_steady_state(&pose, p).unwrap());
        assert_eq!((sb.root_force(), sb.tip_displacement()), (sp.root_force(), sp.tip_displacement()));
        assert_eq!(sb.axial_force(0.4), sp.axial_force(0.4));
        let (mut rb, mut rp) = ([0.0; 2], [0.0; 2]);
        assert_eq!(bending.link_growth_rates(&pose, b, &mut rb), plain.link_growth_rates(&pose, p, &mut rp));
        assert_eq!(rb, rp);
        assert_eq!(bending.link_mode_shape(&pose, 1, b.at(0.5)), plain.link_mode_shape(&pose, 1, p.at(0.5)));
    }
}

/// The cantilever's bending mode at rest at `x = s / l`, `cosh - cos - sigma (sinh - sin)` of
/// `bl x`, `sigma = (cosh bl + cos bl) / (sinh bl + sin bl)`.
fn cantilever_shape(bl: f64, x: f64) -> f64 {
    let sigma = (bl.cosh() + bl.cos()) / (bl.sinh() + bl.sin());
    let b = bl * x;
    b.cosh() - b.cos() - sigma * (b.sinh() - b.sin())
}

#[test]
fn a_bending_links_modes_are_the_closed_forms_at_rest_and_the_elements_turning() {
    use transflex::{Error, Link, Pose};
    let period = bending_time(I);
    let rod = BendingRod::new();
    let rest = Pose::new([0.4], [0.0]);
    // At rest the fields part: the bending modes are the closed form's, all bending; the first
    // axial mode (the eighth, above seven bending ones) is sin(pi s / 2 l), all axial.
    let mut worst_rest = 0.0f64;
    // The roots of cos(bl) cosh(bl) = -1, to rounding: cos x + 1 / cosh x changes sign once
    // within half a unit of (n + 1/2) pi.
    let root = |n: usize| {
        let f = |x: f64| x.cos() + 1.0 / x.cosh();
        let centre = (n as f64 + 0.5) * std::f64::consts::PI;
        let (mut lo, mut hi) = (centre - 0.5, centre + 0.5);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid).signum() == f(lo).signum() { lo = mid } else { hi = mid }
        }
        0.5 * (lo + hi)
    };
    for (mode, bl) in [0, 1, 2, 4].map(|n| (n, root(n))) {
        let m = rod.link_bending_mode(&rest, Link(0), mode).unwrap();
        assert!((m.frequency() * period / (bl * bl) - 1.0).abs() < 1e-10, "mode {mode}: {}", m.frequency());
        for x in [0.1, 0.25, 0.5, 0.8, 1.0] {
            let [u, v] = m.at(x * L).unwrap();
            let expected = cantilever_shape(bl, x) / cantilever_shape(bl, 1.0);
            assert!(u.norm() < 1e-12 && v.re == 0.0, "mode {mode} at {x}: {u} {v}");
            worst_rest = worst_rest.max((v.im - expected).abs());
            assert!((v.im - expected).abs() < 1e-10, "mode {mode} at {x}: {} against {expected}", v.im);
        }
        let [axial, bending] = m.energy_shares().unwrap();
        assert!(axial < 1e-20 && (bending - 1.0).abs() < 1e-15, "mode {mode}: {axial} {bending}");
    }
    let axial_mode = rod.link_bending_mode(&rest, Link(0), 7).unwrap();
    let c = (E / RHO).sqrt();
    assert!((axial_mode.frequency() / (std::f64::consts::FRAC_PI_2 * c / L) - 1.0).abs() < 1e-10);
    for x in [0.2, 0.5, 1.0] {
        let [u, v] = axial_mode.at(x * L).unwrap();
        assert!((u.re - (std::f64::consts::FRAC_PI_2 * x).sin()).abs() < 1e-9 && v.norm() < 1e-12, "{u} {v}");
    }
    let [axial, bending] = axial_mode.energy_shares().unwrap();
    assert!((axial - 1.0).abs() < 1e-15 && bending < 1e-20, "{axial} {bending}");

    // Turning, with and without a tip body: the shapes at the nodes and the energy shares
    // against the finite elements' null vectors (20 and 40 elements, extrapolated as h^4). The
    // paper's slender link, whose first modes bend almost alone, and stubby ones (slenderness
    // l sqrt(A / I) from 8 to 16) whose axial mode lies among the first bending ones, where the
    // Coriolis force mixes the fields.
    let mut rng = rng::Rng(29);
    let stubby = (0..5).map(|k| {
        let (slenderness, eta) = (rng.range(8.0, 16.0), rng.range(0.0, 6.0));
        let i = A * L * L / (slenderness * slenderness);
        let rate = eta / bending_time(i);
        let (mass, inertia) =
            if k % 2 == 0 { (0.0, 0.0) } else { (rng.range(0.0, 0.5), rng.range(0.0, 0.005)) };
        both_models(E * i, rate, Payload { mass, inertia })
    });
    let (mut worst_shape, mut worst_share, mut mixed, mut compared) = (0.0f64, 0.0f64, 0.0f64, 0);
    for (c, fe) in random_cantilevers(5, 23).into_iter().chain(stubby) {
        let modes: Vec<_> = (0..4).map(|n| c.mode(n).unwrap()).collect();
        let up_to = modes[3].frequency() * 1.01;
        let spectra = [20, 40].map(|elements| fe.frequencies(elements, up_to));
        for (n, mode) in modes.iter().enumerate() {
            let [(coarse, coarse_shares), (fine, fine_shares)] =
                [0, 1].map(|k| fe.mode([20, 40][k], spectra[k][n]));
            let extrapolate = |f: f64, g: f64| f + (f - g) / 15.0;
            for j in 0..=20 {
                let [u, v] = mode.at(L * j as f64 / 20.0).unwrap();
                let [fu, fw] = [0, 1].map(|k| extrapolate(fine[2 * j][k], coarse[j][k]));
                let error = (u.re - fu).abs().max((v.im - fw).abs());
                worst_shape = worst_shape.max(error);
                assert!(error < 1e-6, "{c:?}, mode {n} at node {j}: ({u}, {v}) against ({fu}, {fw})");
            }
            let shares = mode.energy_shares().unwrap();
            let fe_shares = [0, 1].map(|k| extrapolate(fine_shares[k], coarse_shares[k]));
            let error = (shares[0] - fe_shares[0]).abs();
            worst_share = worst_share.max(error);
            mixed = mixed.max(shares[0].min(shares[1]));
            assert!(error < 1e-7, "{c:?}, mode {n}: shares {shares:?} against {fe_shares:?}");
            compared += 1;
        }
    }
    println!(
        "bending modes: at rest within {worst_rest:.1e} of the closed form; {compared} modes turning, shapes within {worst_shape:.1e} and axial energy shares within {worst_share:.1e} of the elements (the most mixed mode {mixed:.2} in its lesser field)"
    );
    assert!(mixed > 0.1, "the stubby links mix the fields: {mixed}");
    figure("bending.modes.rest", format!("{worst_rest:.1e}"));
    figure("bending.modes.compared", compared);
    figure("bending.modes.shape", format!("{worst_shape:.1e}"));
    figure("bending.modes.share", format!("{worst_share:.1e}"));
    // A link rigid in bending has no bending modes; the mode's index is bounded.
    let arm = BendingArm::new();
    let pose = Pose::new([0.3, -0.8], [20.0, 35.0]);
    assert!(matches!(arm.link_bending_mode(&pose, BendingArm::UPPER, 0), Err(Error::RigidInBending)));
    // The refusal names the mode asked for.
    assert!(matches!(
        rod.link_bending_mode(&rest, Link(0), 10_000),
        Err(Error::ModeOutOfRange { mode: 10_000, max: 87 })
    ));
    let hand = by_hand(E, RHO, A, L, I, 0.0);
    assert!(matches!(hand.mode(usize::MAX), Err(Error::ModeOutOfRange { mode: usize::MAX, .. })));
    assert!(matches!(rod.link_bending_mode(&rest, Link(3), 0), Err(Error::LinkOutOfRange { .. })));
    // What Debug shows of a bending link's steady state: its root moment and its tip's bending.
    let accelerating = Pose::new([0.4], [0.0]).with_accelerations([50.0]);
    let steady = rod.steady_state(&accelerating).unwrap();
    let shown = format!("{steady:?}");
    assert!(shown.contains("root_bending_moments: [Some("), "{shown}");
    let shown = format!("{:?}", steady.links()[0]);
    assert!(
        shown.contains("tip_bending: Some(BendingState {") && shown.contains("root_shear_force: Some("),
        "{shown}"
    );
    let rigid = format!("{:?}", arm.link_steady_state(&pose, BendingArm::UPPER).unwrap());
    assert!(rigid.contains("root_bending_moment: None") && rigid.contains("tip_bending: None"), "{rigid}");
}

/// The zeros of the cantilever's tip determinant in `(lo, hi)`, by its sign changes on `steps`
/// points spaced evenly in `sqrt(w)` (as a beam's frequencies are), each refined.
fn determinant_zeros(c: &Cantilever<f64>, lo: f64, hi: f64, steps: usize) -> Vec<f64> {
    let tension = c.tension().unwrap();
    let f = |w: f64| c.determinant(w, tension).unwrap().0;
    let at = |i: usize| (lo.sqrt() + (hi.sqrt() - lo.sqrt()) * i as f64 / steps as f64).powi(2);
    let mut out = Vec::new();
    let mut previous = (at(0), f(at(0)));
    for i in 1..=steps {
        let next = (at(i), f(at(i)));
        if previous.1.signum() != next.1.signum() {
            out.push(bracketed_zero(&f, previous, next, None, hi).unwrap());
        }
        previous = next;
    }
    out
}

#[test]
fn the_spectrum_is_certified_on_a_thousand_random_cantilevers() {
    // Random links (slenderness l sqrt(A / I) from 8, where the axial mode lies among the first
    // bending ones, to 400), rates to eta = 12 both ways, two in three with a tip body: the first
    // six frequencies as the count isolates them, against the determinant's sign changes up to
    // halfway to the seventh (an
    // independent search: no count), the scan refined around any frequency it missed (two
    // frequencies closer than its step). None missed, none spurious.
    let mut rng = rng::Rng(41);
    let (mut frequencies, mut refined, mut worst) = (0, 0, 0.0f64);
    for k in 0..1000 {
        let slenderness = (rng.range(8f64.ln(), 400f64.ln())).exp();
        let i = A * L * L / (slenderness * slenderness);
        let eta = rng.range(0.0, 12.0) * if k % 2 == 0 { 1.0 } else { -1.0 };
        let rate = eta / bending_time(i);
        let mass = RHO * A * L;
        let tip = if k % 3 == 0 {
            Payload::NONE
        } else {
            Payload { mass: rng.range(0.0, 2.0) * mass, inertia: rng.range(0.0, 0.1) * mass * L * L }
        };
        // A stubby link with a heavy tip body reaches its axial critical speed before eta = 12:
        // halve the rate until it turns below it.
        let rate = (0..20)
            .map(|h| rate * 0.5f64.powi(h))
            .find(|&rate| both_models(E * i, rate, tip).0.tension().is_ok())
            .unwrap_or(0.0);
        let (c, _) = both_models(E * i, rate, tip);
        let seven: [f64; 7] = c.natural_frequencies().unwrap_or_else(|e| panic!("{c:?}: {e}"));
        let found = &seven[..6];
        // Up to halfway to the seventh: a frequency missed below it would be a zero there.
        let hi = 0.5 * (seven[5] + seven[6]);
        let mut zeros = determinant_zeros(&c, found[0] * 1e-3, hi, 200);
        // Where the scan has fewer, two frequencies lie within one of its steps: look closer.
        if zeros.len() < 6 {
            refined += 1;
            zeros =
                found.iter().flat_map(|w| determinant_zeros(&c, w * 0.97, (w * 1.03).min(hi), 600)).collect();
            zeros.sort_by(f64::total_cmp);
            zeros.dedup_by(|a, b| (*a / *b - 1.0).abs() < 1e-9);
        }
        assert_eq!(zeros.len(), 6, "{c:?}: the count's {found:?}, the determinant's {zeros:?}");
        for (w, z) in found.iter().zip(&zeros) {
            worst = worst.max((w / z - 1.0).abs());
            assert!((w / z - 1.0).abs() < 1e-12, "{c:?}: {found:?} against {zeros:?}");
        }
        frequencies += 6;
    }
    println!(
        "1000 random cantilevers: {frequencies} frequencies equal to the determinant's zeros within {worst:.1e} ({refined} scans refined), none missed or spurious"
    );
    figure("bending.certified.frequencies", frequencies);
    figure("bending.certified.refined", refined);
    figure("bending.certified.worst", format!("{worst:.1e}"));
}

/// The complex field of [`Cantilever::field`] at `w` on `(U, V)` (`V` itself, not `i W`),
/// damped by `eta`: the forced responses' field, written by hand.
fn forced_field(
    c: &Cantilever<f64>,
    w: f64,
    eta: f64,
) -> transflex_runtime::solvers::beam::BeamField<transflex::Complex<f64>> {
    use transflex::Complex;
    let real = c.field(w, c.tension().unwrap());
    let coriolis = Complex::new(0.0, 2.0 * c.rho_a * c.rate * w);
    transflex_runtime::solvers::beam::BeamField {
        ea: real.ea,
        ei: real.ei,
        length: real.length,
        a_uu: Complex::new(real.a_uu, 0.0),
        a_uv: coriolis,
        a_vu: coriolis,
        a_vv: Complex::new(real.a_vv, 0.0),
        tension: real.tension,
        modulus: Complex::new(1.0, eta),
    }
}

#[test]
fn the_joint_transmissibility_is_the_closed_form_at_rest_and_the_elements_turning() {
    use transflex::{Complex, Link, Pose};
    let rod = BendingRod::new();
    let rest = Pose::new([0.4], [0.0]);
    // At rest the beam alone: v = c1 (cosh - cos) + c2 (sinh - sin) + sin(b s) / b, slope 1 at
    // the clamp, no moment or shear at the tip; the axial field does not move.
    let closed_form = |w: f64| {
        let b = (RHO * A * w * w / (E * I)).powf(0.25);
        let bl = b * L;
        let (ch, sh, cs, sn) = (bl.cosh(), bl.sinh(), bl.cos(), bl.sin());
        // v''(l) and v'''(l), over b^2 and b^3: rows on (c1, c2) and the sine's part.
        let m = [[ch + cs, sh + sn], [sh - sn, ch + cs]];
        let rhs = [sn / b, cs / b];
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let c1 = (rhs[0] * m[1][1] - m[0][1] * rhs[1]) / det;
        let c2 = (m[0][0] * rhs[1] - m[1][0] * rhs[0]) / det;
        c1 * (ch - cs) + c2 * (sh - sn) + sn / b
    };
    let mut worst_rest = 0.0f64;
    for w in [0.5, 20.0, 100.0, 400.0, 2000.0] {
        let [along, across] = rod.link_transmissibility(&rest, Link(0), w).unwrap();
        let expected = closed_form(w);
        worst_rest = worst_rest.max((across.re / expected - 1.0).abs());
        assert!(
            (across.re / expected - 1.0).abs() < 1e-9 && across.im == 0.0,
            "w {w}: {across} against {expected}"
        );
        assert!(along.norm() < 1e-12 * expected.abs(), "w {w}: {along}");
    }
    // Slowly, the rigid rotation: l per radian.
    let [_, slow] = rod.link_transmissibility(&rest, Link(0), 1e-3).unwrap();
    assert!((slow.re / L - 1.0).abs() < 1e-9, "{slow}");
    // Turning, damped or not, with tip bodies: against the elements' solve with the clamp's slope
    // held, extrapolated from 24 and 48 elements; the derived field's equal to the hand-written.
    let (mut worst, mut compared) = (0.0f64, 0);
    let (mut without_coriolis, mut worst_along) = (f64::INFINITY, 0.0f64);
    for (c, fe) in random_cantilevers(8, 31) {
        let first = c.natural_frequencies::<1>().unwrap()[0];
        for (ratio, eta) in [(0.4, 0.0), (1.7, 0.01), (4.5, 0.0)] {
            let w = ratio * first;
            let got = c.transmissibility(w, &forced_field(&c, w, eta)).unwrap();
            let [coarse, fine] = [24, 48].map(|elements| fe.transmissibility(elements, w, eta));
            let reference: [Complex<f64>; 2] =
                core::array::from_fn(|k| fine[k] + (fine[k] - coarse[k]) / 15.0);
            let size = reference[0].norm().max(reference[1].norm());
            let error = (0..2).map(|k| (got[k] - reference[k]).norm()).fold(0.0, f64::max) / size;
            worst = worst.max(error);
            assert!(error < 1e-6, "{c:?} at {w} (eta {eta}): {got:?} against {reference:?}");
            // The Coriolis force's share: left out, the along component is far off.
            if c.rate != 0.0 {
                let mut field = forced_field(&c, w, eta);
                field.a_uv = Complex::new(0.0, 0.0);
                field.a_vu = Complex::new(0.0, 0.0);
                let plain = c.transmissibility(w, &field).unwrap();
                let along = reference[0].norm();
                without_coriolis = without_coriolis.min((plain[0] - reference[0]).norm() / along);
                worst_along = worst_along.max((got[0] - reference[0]).norm() / along);
            }
            compared += 1;
        }
    }
    // The along component, the Coriolis force's alone (the centrifugal pull's change with the
    // joint's rate): within its own size of the elements', and left out without it.
    assert!(worst_along < 1e-6, "the along component: {worst_along}");
    assert!(without_coriolis > 0.5, "without the Coriolis coupling: {without_coriolis}");
    // The declared link's, of its derived field, is the hand-written field's.
    let period = bending_time(I);
    let turning = Pose::new([0.4], [6.0 / period]);
    let hand = by_hand(E, RHO, A, L, I, 6.0 / period);
    for w in [30.0, 250.0] {
        let derived = rod.link_transmissibility(&turning, Link(0), w).unwrap();
        let written = hand.transmissibility(w, &forced_field(&hand, w, 0.0)).unwrap();
        for k in 0..2 {
            assert!((derived[k] - written[k]).norm() <= 1e-12 * written[1].norm(), "{derived:?} {written:?}");
        }
    }
    println!(
        "joint transmissibility: at rest within {worst_rest:.1e} of the closed form; {compared} turning within {worst:.1e} of the elements (the along component within {worst_along:.1e} of its size; without the Coriolis coupling at least {without_coriolis:.2} off)"
    );
    figure("bending.transmissibility.rest", format!("{worst_rest:.1e}"));
    figure("bending.transmissibility.compared", compared);
    figure("bending.transmissibility.elements", format!("{worst:.1e}"));
    figure("bending.transmissibility.along", format!("{worst_along:.1e}"));
    figure("bending.transmissibility.without_coriolis", format!("{without_coriolis:.2}"));
    let arm = BendingArm::new();
    let pose = Pose::new([0.3, -0.8], [20.0, 35.0]);
    // The upper link, rigid in bending, turns rigidly across (its along component is
    // tests/payload.rs's closed form).
    let [_, across] = arm.link_transmissibility(&pose, BendingArm::UPPER, 10.0).unwrap();
    assert_eq!(across.re, 1.0);
    assert!(arm.link_transmissibility(&pose, BendingArm::FORE, 10.0).is_ok());
}
