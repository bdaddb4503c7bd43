//! The coupled chain of bending links (BENDING §2–5): its receptance matrix and its natural
//! frequencies against the closed form of the collinear chain at rest (one long beam) and against
//! an independent finite-element model of the chain (Hermite beam elements in each link's frame,
//! the joints as constraints, the steady axial force from the axial finite elements), at rest and
//! turning rigidly, with hubs and a payload.

#[path = "support/beam_fe.rs"]
mod beam_fe;
#[path = "support/bending_chains.rs"]
mod bending_chains;
#[path = "support/fe.rs"]
mod fe;
#[path = "support/figures.rs"]
mod figures;
#[path = "support/rng.rs"]
mod rng;

use beam_fe::{BeamChain, RotatingBeam};
use bending_chains::{BendingGripper, Constants, GRIPPER, GRIPPER_HUB, THREE, THREE_HUBS, ThreeUnlike};
use fe::{LinkParams, SteadyAxial};
use figures::{error, figure};
use transflex::{Complex, Error, Payload, Pose};
use transflex_runtime::solvers::spectrum::bracketed_zero;

transflex::chain! {
    /// Two equal aluminium links, square section: collinear, one beam of twice the length.
    pub struct TwoBeams {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5, I = 1e-8 / 12.0),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5, I = 1e-8 / 12.0),
    }
}

transflex::chain! {
    /// Three equal links: one beam of three times the length.
    pub struct ThreeBeams {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.4, I = 1e-8 / 12.0),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.4, I = 1e-8 / 12.0),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.4, I = 1e-8 / 12.0),
    }
}

transflex::chain! {
    /// `TwoBeams` with a motor at the joint and a gripper at the tip, each with a rotary inertia.
    pub struct HubbedBeams {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5, I = 1e-8 / 12.0),
        hub(m = 0.3, J = 2e-3),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5, I = 1e-8 / 12.0),
        payload(m = 0.2, J = 1e-3),
    }
}

transflex::chain! {
    /// One beam of `TwoBeams`' whole length.
    pub struct OneBeam {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 1e-8 / 12.0),
    }
}

transflex::chain! {
    /// `BendingGripper` rigid in bending: the axial model of the same arm.
    pub struct RigidGripper {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.8),
        hub(m = 0.4, J = 2e-4),
        link fore(E = 200e9, rho = 7800.0, A = 4e-5, l = 0.6),
        payload(m = 0.3, J = 1e-4),
    }
}

transflex::chain! {
    /// A chain mixing a link rigid in bending with a bending one: refused by the coupled model.
    pub struct Mixed {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5, I = 1e-8 / 12.0),
    }
}

const TWO: [Constants; 2] = [[70e9, 2700.0, 1e-4, 0.5, 1e-8 / 12.0]; 2];

/// The roots `beta L` of the cantilever's `cos x cosh x = -1`, the `n`-th (from 0).
fn cantilever_root(n: usize) -> f64 {
    let f = |x: f64| x.cos() * x.cosh() + 1.0;
    let guess = (n as f64 + 0.5) * std::f64::consts::PI;
    let (lo, hi) = (guess - 0.6, guess + 0.6);
    bracketed_zero(&f, (lo, f(lo)), (hi, f(hi)), None, guess).expect("a root near (n + 1/2) pi")
}

#[test]
fn collinear_equal_beams_at_rest_are_one_long_beam() {
    // E I / (rho A) and the long beam's length.
    let (e, rho, a, i): (f64, f64, f64, f64) = (70e9, 2700.0, 1e-4, 1e-8 / 12.0);
    let speed = (e * i / (rho * a)).sqrt();
    let check = |frequencies: &[f64], length: f64| -> f64 {
        frequencies
            .iter()
            .enumerate()
            .map(|(n, w)| {
                let beta_l = cantilever_root(n);
                let exact = beta_l * beta_l * speed / (length * length);
                ((w - exact) / exact).abs()
            })
            .fold(0.0, f64::max)
    };
    // The first 5 modes are bending below the first axial one (7998 rad/s for 1 m).
    let two: [f64; 5] = TwoBeams::new().natural_frequencies(&Pose::at_rest()).unwrap();
    let three: [f64; 5] = ThreeBeams::new().natural_frequencies(&Pose::at_rest()).unwrap();
    let (e2, e3) = (check(&two, 1.0), check(&three, 1.2));
    figure("bending_chain.collinear.two", error(e2));
    figure("bending_chain.collinear.three", error(e3));
    assert!(e2 < 1e-10 && e3 < 1e-10, "{two:?} {three:?}: {e2:e} {e3:e}");
}

/// The runtime's chain as the finite elements take it: links, their hubs and payload as each
/// link's tip body, and the tension of the axial finite elements.
struct Reference {
    beams: Vec<RotatingBeam>,
    links: Vec<LinkParams>,
    masses: Vec<f64>,
}

impl Reference {
    fn of(constants: &[Constants], hubs: &[[f64; 2]], payload: Payload, rate: f64) -> Self {
        let n = constants.len();
        let bodies: Vec<[f64; 2]> =
            (0..n).map(|k| if k + 1 == n { [payload.mass, payload.inertia] } else { hubs[k] }).collect();
        let beams = constants
            .iter()
            .zip(&bodies)
            .map(|(&[e, rho, a, l, i], &[tip_mass, tip_inertia])| RotatingBeam {
                ea: e * a,
                ei: e * i,
                rho_a: rho * a,
                l,
                rate,
                tip_mass,
                tip_inertia,
            })
            .collect();
        let links =
            constants.iter().map(|&[e, rho, a, l, _]| LinkParams { e, rho, a, l, eta: 0.0 }).collect();
        Reference { beams, links, masses: bodies.iter().map(|b| b[0]).collect() }
    }

    /// The finite elements' chain at the joint angles `angles` with the steady axial force of the
    /// axial finite elements, called with it.
    fn chain<R>(&self, angles: &[f64], then: impl FnOnce(&BeamChain) -> R) -> R {
        let rate = self.beams[0].rate;
        let steady = SteadyAxial::solve(&self.links, &self.masses, angles, rate, AXIAL_ELEMENTS);
        let tension = |k: usize, s: f64| steady.force(k, s);
        then(&BeamChain { links: self.beams.clone(), angles: angles.to_vec(), tension: &tension })
    }

    /// How many eigenvalues of the finite elements' static stiffness are negative.
    fn static_negatives(&self, angles: &[f64], elements: usize) -> usize {
        self.chain(angles, |chain| chain.assembled(elements).static_negatives())
    }

    /// The finite elements' frequencies next to the runtime's `ours` (all but the last), their
    /// count below the middle of the last two (the number of the others, where none is missed and
    /// none spurious), and the receptance matrix at `w`, at the joint angles `angles` (the first
    /// link's unused), `elements` per link.
    fn solve(
        &self,
        angles: &[f64],
        ours: &[f64],
        w: f64,
        elements: usize,
    ) -> (Vec<f64>, usize, [[Complex<f64>; 2]; 2]) {
        let (below, last) = ours.split_at(ours.len() - 1);
        let between = 0.5 * (below[below.len() - 1] + last[0]);
        self.chain(angles, |chain| {
            let fe = chain.assembled(elements);
            let receptance = chain.assembled(RECEPTANCE_ELEMENTS).receptance(w, 0.0);
            (fe.frequencies_near(below), fe.count_below(between), receptance)
        })
    }
}

/// Finite elements per link: their error on the first five frequencies of the chains here is
/// below 1e-7 (it falls as `h^4`: the elbow's test).
const ELEMENTS: usize = 60;

/// Finite elements per link for the receptance matrix: past about 40 the rounding of solving
/// `K - w^2 M` at a low frequency (its stiffness growing as `h^-3` against the inertia) outgrows
/// the discretisation's error.
const RECEPTANCE_ELEMENTS: usize = 30;

/// Cubic axial elements per link for the steady axial force: its error is far below the bending
/// elements'.
const AXIAL_ELEMENTS: usize = 12;

/// The largest relative difference of two receptance matrices, against the largest entry.
fn matrix_error(a: &[[Complex<f64>; 2]; 2], b: &[[Complex<f64>; 2]; 2]) -> f64 {
    let size = b.iter().flatten().fold(0.0f64, |m, z| m.max(z.norm()));
    a.iter().flatten().zip(b.iter().flatten()).fold(0.0, |m, (x, y)| m.max((x - y).norm() / size))
}

#[test]
fn the_bending_chain_matches_the_finite_elements_at_rest_and_turning() {
    let mut rng = rng::Rng(0x6265_6e64);
    let (mut worst_frequency, mut worst_receptance): (f64, f64) = (0.0, 0.0);
    let (mut compared, mut diverging) = (0, 0);
    for case in 0..8 {
        let turning = case % 2 == 1;
        let angles = [rng.range(-1.0, 1.0), rng.range(-2.5, 2.5)];
        let payload = Payload { mass: rng.range(0.0, 0.6), inertia: rng.range(0.0, 3e-4) };
        let arm = BendingGripper::new().with_payload(payload).unwrap();
        // Up to past the first bending frequency at rest (about 9 rad/s with no payload).
        let rate = if turning { rng.range(5.0, 40.0) } else { 0.0 };
        let reference = Reference::of(&GRIPPER, &[GRIPPER_HUB], payload, rate);
        let pose = Pose::rigid_of(angles, rate);
        let frequencies: Result<[f64; 6], Error> = arm.natural_frequencies(&pose);
        let Ok(frequencies) = frequencies else {
            // A folded arm turning fast enough diverges statically (its fore link in
            // compression): past its critical speed, which the finite elements' static stiffness
            // finds too (a negative eigenvalue appears there).
            let Err(Error::PastCriticalSpeed { critical, .. }) = frequencies else {
                panic!("{frequencies:?}")
            };
            assert!(critical < rate && critical == arm.critical_speed(&angles).unwrap(), "{critical} {rate}");
            let negatives = |rate: f64| {
                let reference = Reference::of(&GRIPPER, &[GRIPPER_HUB], payload, rate);
                reference.static_negatives(&angles, ELEMENTS)
            };
            let (below, above) = (negatives(critical * (1.0 - 1e-4)), negatives(critical * (1.0 + 1e-4)));
            assert!(below == 0 && above > 0, "{below} {above} at {critical}");
            diverging += 1;
            continue;
        };
        // Conservative: no growth rate, the eigenvalues on the imaginary axis.
        assert_eq!(arm.growth_rates(&pose, &mut []), Ok(0));
        let eigenvalues: [Complex<f64>; 6] = arm.eigenvalues(&pose).unwrap();
        assert!(eigenvalues.iter().zip(&frequencies).all(|(l, w)| l.re == 0.0 && l.im == *w));
        let w = rng.range(0.3, 0.9) * frequencies[1];
        let receptance = arm.receptance_matrix(&pose, w).unwrap();
        let (fe, count, fe_receptance) = reference.solve(&angles, &frequencies, w, ELEMENTS);
        assert_eq!(count, 5, "{frequencies:?} {fe:?}");
        for (ours, theirs) in frequencies.iter().zip(&fe) {
            worst_frequency = worst_frequency.max(((ours - theirs) / theirs).abs());
        }
        worst_receptance = worst_receptance.max(matrix_error(&receptance, &fe_receptance));
        compared += 1;
    }
    figure("bending_chain.fe.gripper.frequencies", error(worst_frequency));
    figure("bending_chain.fe.gripper.receptance", error(worst_receptance));
    figure("bending_chain.fe.gripper.compared", compared);
    figure("bending_chain.fe.gripper.diverging", diverging);
    assert!(compared >= 6, "{compared} compared");
    assert!(worst_frequency < 1e-6, "{worst_frequency:e}");
    assert!(worst_receptance < 1e-6, "{worst_receptance:e}");
}

#[test]
fn three_unlike_links_match_the_finite_elements() {
    let mut rng = rng::Rng(0x0074_6872_6565);
    let (mut worst_frequency, mut worst_receptance): (f64, f64) = (0.0, 0.0);
    for rate in [0.0, 25.0] {
        let angles = [0.0, rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)];
        let pose = Pose::rigid_of(angles, rate);
        let frequencies: [f64; 6] = ThreeUnlike::new().natural_frequencies(&pose).unwrap();
        let w = 0.5 * (frequencies[2] + frequencies[3]);
        let receptance = ThreeUnlike::new().receptance_matrix(&pose, w).unwrap();
        let reference = Reference::of(&THREE, &THREE_HUBS, Payload::NONE, rate);
        let (fe, count, fe_receptance) = reference.solve(&angles, &frequencies, w, ELEMENTS);
        assert_eq!(count, 5, "{frequencies:?} {fe:?}");
        for (ours, theirs) in frequencies.iter().zip(&fe) {
            worst_frequency = worst_frequency.max(((ours - theirs) / theirs).abs());
        }
        worst_receptance = worst_receptance.max(matrix_error(&receptance, &fe_receptance));
    }
    figure("bending_chain.fe.three.frequencies", error(worst_frequency));
    figure("bending_chain.fe.three.receptance", error(worst_receptance));
    assert!(worst_frequency < 1e-6, "{worst_frequency:e}");
    assert!(worst_receptance < 1e-6, "{worst_receptance:e}");
}

#[test]
fn the_90_degree_elbow_at_rest_matches_the_finite_elements_as_they_converge() {
    // At rest a right-angled elbow puts one link's bending against the other's axial motion.
    let angles = [0.0, std::f64::consts::FRAC_PI_2];
    let frequencies: [f64; 6] = TwoBeams::new().natural_frequencies(&Pose::rigid(angles, 0.0)).unwrap();
    let reference = Reference::of(&TWO, &[[0.0, 0.0]], Payload::NONE, 0.0);
    // The finite elements' error at 20, 40 and 80 elements per link: it falls as h^4 (Hermite
    // cubics) towards the series' values, which are its limit.
    let errors: Vec<f64> = [20, 40, 80]
        .into_iter()
        .map(|elements| {
            let (fe, count, _) = reference.solve(&angles, &frequencies, 10.0, elements);
            assert_eq!(count, 5, "{frequencies:?} {fe:?}");
            frequencies.iter().zip(&fe).fold(0.0f64, |m, (a, b)| m.max(((a - b) / b).abs()))
        })
        .collect();
    let orders: Vec<f64> = errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    figure("bending_chain.fe.elbow.frequencies", error(errors[2]));
    figure("bending_chain.fe.elbow.orders", figures::orders(&orders, 2));
    assert!(errors[2] < 1e-7, "{errors:?}");
    assert!(orders.iter().all(|&p| p > 3.8), "{orders:?}");
}

#[test]
fn what_the_bending_chain_does_not_model_is_refused() {
    let refused = |r: Result<[f64; 3], Error>| matches!(r, Err(Error::BendingNotModelled { .. }));
    assert!(refused(Mixed::new().natural_frequencies(&Pose::at_rest())));
    let joint_turning = Pose::new([0.2, 0.4], [3.0, 1.0]);
    assert!(refused(TwoBeams::new().natural_frequencies(&joint_turning)));
    let accelerating = Pose::rigid_of([0.2, 0.4], 3.0).with_accelerations([2.0, 0.0]);
    assert!(matches!(
        TwoBeams::new().natural_frequencies::<3>(&accelerating),
        Err(Error::ChangingRate { .. })
    ));
    // The forced response of a chain accelerating as one is modelled.
    assert!(TwoBeams::new().receptance_matrix(&accelerating, 10.0).is_ok());
}

#[test]
fn single_precision_follows_double() {
    // The arm at rest and turning, folded and stretched: f32 against f64.
    let (mut frequency, mut receptance): (f64, f64) = (0.0, 0.0);
    for (angles, rate) in [([0.3, 1.2], 0.0), ([0.0, 0.0], 8.0), ([-0.4, -1.9], 12.0)] {
        let pose = Pose::rigid_of(angles, rate);
        let single: Pose<2, f32> = pose.cast();
        let ours: [f64; 6] = BendingGripper::new().natural_frequencies(&pose).unwrap();
        let got: [f32; 6] = BendingGripper::<f32>::new().natural_frequencies(&single).unwrap();
        for (w, g) in ours.iter().zip(&got) {
            frequency = frequency.max(((f64::from(*g) - w) / w).abs());
        }
        let w = 0.5 * (ours[1] + ours[2]);
        let double = BendingGripper::new().receptance_matrix(&pose, w).unwrap();
        let single = BendingGripper::<f32>::new().receptance_matrix(&single, w as f32).unwrap();
        let single = single.map(|row| row.map(|z| Complex::new(f64::from(z.re), f64::from(z.im))));
        receptance = receptance.max(matrix_error(&single, &double));
    }
    figure("bending_chain.f32.frequencies", error(frequency));
    figure("bending_chain.f32.receptance", error(receptance));
    // At rest single precision resolves the frequencies to its rounding (1e-7); turning, its error
    // grows with the rate, to 6e-5 for the folded arm at 12 rad/s (the joints' turn of the frame
    // into the next link's units costs digits the stretched arm does not lose).
    assert!(frequency < 2e-4, "{frequency:e}");
    assert!(receptance < 1e-4, "{receptance:e}");
}

#[test]
fn mode_shapes_match_the_finite_elements() {
    // The arm bent and turning, with its payload: the first five modes, along and across every
    // link, at every tenth of each link.
    let angles = [0.4, -1.3];
    let payload = Payload { mass: 0.3, inertia: 1e-4 };
    let rate = 9.0;
    let arm = BendingGripper::new();
    let pose = Pose::rigid_of(angles, rate);
    let reference = Reference::of(&GRIPPER, &[GRIPPER_HUB], payload, rate);
    let frequencies: [f64; 6] = arm.natural_frequencies(&pose).unwrap();
    let elements = 60;
    let mut worst_share: f64 = 0.0;
    let (worst, largest_across) = reference.chain(&angles, |chain| {
        let fe = chain.assembled(elements);
        let fe_frequencies = fe.frequencies_near(&frequencies[..5]);
        let mut worst: f64 = 0.0;
        let mut largest_across: f64 = 0.0;
        for (n, &w) in fe_frequencies.iter().enumerate() {
            let mode = arm.bending_mode(&pose, n).unwrap();
            assert_eq!(mode.frequency(), frequencies[n]);
            let [axial, bending] = mode.energy_shares().unwrap();
            let fe_shares = chain.energy_shares(elements, w);
            worst_share = worst_share.max((axial - fe_shares[0]).abs());
            assert!((axial + bending - 1.0).abs() < 1e-12);
            let shape = fe.mode(w);
            for (k, &[.., l, _]) in GRIPPER.iter().enumerate() {
                for node in (6..=elements).step_by(6) {
                    let s = l * node as f64 / elements as f64;
                    let ours = mode.at(transflex::Link(k).at(s)).unwrap();
                    let theirs = shape[k][node - 1];
                    worst = worst.max((ours[0] - theirs[0]).norm().max((ours[1] - theirs[1]).norm()));
                    largest_across = largest_across.max(ours[1].norm());
                }
            }
        }
        (worst, largest_across)
    });
    figure("bending_chain.fe.modes", error(worst));
    figure("bending_chain.fe.energy_shares", error(worst_share));
    assert!(worst_share < 1e-6, "{worst_share:e}");
    // The shapes are of order one: a tip displacement of one, larger inside the links.
    assert!(largest_across > 0.5, "{largest_across}");
    assert!(worst < 1e-5, "{worst:e}");
}

#[test]
fn point_receptances_match_the_finite_elements() {
    // Three unlike links bent and turning: at the middle and the tip of every link.
    let angles = [0.0, 0.9, -1.4];
    let rate = 15.0;
    let pose = Pose::rigid_of(angles, rate);
    let chain = ThreeUnlike::new();
    let frequencies: [f64; 3] = chain.natural_frequencies(&pose).unwrap();
    let w = 0.5 * (frequencies[1] + frequencies[2]);
    let reference = Reference::of(&THREE, &THREE_HUBS, Payload::NONE, rate);
    let worst = reference.chain(&angles, |fe| {
        let fe = fe.assembled(RECEPTANCE_ELEMENTS);
        let mut worst: f64 = 0.0;
        for (k, &[.., l, _]) in THREE.iter().enumerate() {
            for node in [RECEPTANCE_ELEMENTS / 2, RECEPTANCE_ELEMENTS] {
                let s = l * node as f64 / RECEPTANCE_ELEMENTS as f64;
                let ours = chain.point_receptance_matrix(&pose, w, transflex::Link(k).at(s)).unwrap();
                worst = worst.max(matrix_error(&ours, &fe.point_receptance(w, 0.0, k, node)));
                assert_eq!(chain.point_receptance(&pose, w, transflex::Link(k).at(s)).unwrap(), ours[0][0]);
            }
        }
        // The last tip's is the receptance matrix.
        let tip = chain.point_receptance_matrix(&pose, w, transflex::Link(2).at(THREE[2][3])).unwrap();
        assert!(matrix_error(&tip, &chain.receptance_matrix(&pose, w).unwrap()) < 1e-12);
        worst
    });
    figure("bending_chain.fe.point_receptance", error(worst));
    assert!(worst < 1e-6, "{worst:e}");
}

#[test]
fn joint_transmissibilities_match_the_finite_elements() {
    // The arm bent and turning, each joint driven, between and past its first modes.
    let angles = [0.3, 1.1];
    let payload = Payload { mass: 0.3, inertia: 1e-4 };
    let rate = 6.0;
    let arm = BendingGripper::new();
    let pose = Pose::rigid_of(angles, rate);
    let frequencies: [f64; 3] = arm.natural_frequencies(&pose).unwrap();
    let reference = Reference::of(&GRIPPER, &[GRIPPER_HUB], payload, rate);
    let worst = reference.chain(&angles, |fe| {
        let mut worst: f64 = 0.0;
        for joint in 0..2 {
            for w in [0.5 * frequencies[0], 0.5 * (frequencies[0] + frequencies[1]), 1.3 * frequencies[2]] {
                let ours = arm.transmissibility(&pose, transflex::Link(joint), w).unwrap();
                let theirs = fe.transmissibility(ELEMENTS, w, 0.0, joint);
                let size = theirs[0].norm().max(theirs[1].norm());
                worst = worst.max((ours[0] - theirs[0]).norm().max((ours[1] - theirs[1]).norm()) / size);
            }
        }
        worst
    });
    figure("bending_chain.fe.transmissibility", error(worst));
    assert!(worst < 1e-6, "{worst:e}");
}

#[test]
fn the_steady_bending_of_a_bent_turning_chain_matches_the_finite_elements() {
    // A bent chain turning at a constant rate bends in its steady state: its centrifugal load has a
    // component across every outer link.
    let mut worst: f64 = 0.0;
    let mut largest: f64 = 0.0;
    for (angles, rate) in [([0.0, 0.9, -1.4], 15.0), ([0.3, -0.6, 1.1], 25.0)] {
        let pose = Pose::rigid_of(angles, rate);
        let steady = ThreeUnlike::new().steady_state(&pose).unwrap();
        let reference = Reference::of(&THREE, &THREE_HUBS, Payload::NONE, rate);
        let elements = 40;
        let fe = reference.chain(&angles, |chain| chain.static_bending(elements));
        for (k, &[.., l, _]) in THREE.iter().enumerate() {
            // Deflections relative to the link's largest, slopes to its largest.
            let size = fe[k].iter().fold([0.0f64; 2], |m, v| [m[0].max(v[0].abs()), m[1].max(v[1].abs())]);
            largest = largest.max(size[0]);
            for node in (4..=elements).step_by(4) {
                let s = l * node as f64 / elements as f64;
                let ours = steady.bending(transflex::Link(k).at(s)).unwrap();
                let [v, slope] = fe[k][node];
                worst = worst.max(((ours.transverse_displacement - v) / size[0]).abs());
                worst = worst.max(((ours.slope - slope) / size[1]).abs());
            }
        }
    }
    figure("bending_chain.fe.static_bending", error(worst));
    // The chain bends visibly: micrometres to millimetres at these rates.
    assert!(largest > 1e-6, "{largest:e}");
    assert!(worst < 1e-6, "{worst:e}");
}

#[test]
fn the_steady_bending_of_collinear_links_under_an_angular_acceleration_is_one_beams() {
    // Two collinear links accelerating as one are the long beam accelerating: its root moment, its
    // moment at the joint, its deflections relative to the root and to the joint's tangent (to the
    // order of the steady strain, at most this fraction of it).
    let mut worst: f64 = 0.0;
    for (rate, acceleration) in [(0.0f64, 40.0f64), (20.0, -25.0), (45.0, 60.0)] {
        let pose = Pose::rigid_of([0.3, 0.0], rate).with_accelerations([acceleration, 0.0]);
        let chain: transflex::SteadyState<2> = TwoBeams::new().steady_state(&pose).unwrap();
        let beam = OneBeam::new()
            .steady_state(&Pose::rigid_of([0.3], rate).with_accelerations([acceleration]))
            .unwrap();
        let at = |k: usize, s: f64| chain.bending(transflex::Link(k).at(s)).unwrap();
        let long = |s: f64| beam.bending(transflex::Link(0).at(s)).unwrap();
        let moment = long(0.0).bending_moment.abs();
        let (joint, tip) = (long(0.5), long(1.0));
        let deflection = tip.transverse_displacement.abs();
        let relative = tip.transverse_displacement - joint.transverse_displacement - 0.5 * joint.slope;
        for (ours, theirs, size) in [
            (at(0, 0.0).bending_moment, long(0.0).bending_moment, moment),
            (at(1, 0.0).bending_moment, joint.bending_moment, moment),
            (at(1, 0.0).shear_force, joint.shear_force, moment),
            (at(0, 0.5).transverse_displacement, joint.transverse_displacement, deflection),
            (at(0, 0.25).slope, long(0.25).slope, tip.slope.abs()),
            (at(1, 0.5).transverse_displacement, relative, deflection),
            (at(1, 0.5).slope, tip.slope - joint.slope, tip.slope.abs()),
        ] {
            // The chain's static problem keeps the centrifugal and Euler forces on the steady
            // stretch, which the one link's stage 2 leaves out: they differ by the order of the
            // steady strain, `rho (Omega^2 + |dOmega/dt|) l^2 / E`.
            let strain = 2700.0 * (rate * rate + acceleration.abs()) / 70e9;
            let difference = ((ours - theirs) / size).abs();
            assert!(difference < strain, "{rate} {acceleration}: {ours:e} {theirs:e}");
            worst = worst.max(difference / strain);
        }
    }
    figure("bending_chain.static_bending.long_beam", format!("{worst:.2}"));
}

#[test]
fn a_straight_arm_keeps_the_axial_critical_speed_a_folded_one_diverges_in_bending() {
    let arm = BendingGripper::new();
    let straight = arm.critical_speed(&[0.0, 0.0]).unwrap();
    assert_eq!(straight, RigidGripper::new().critical_speed(&[0.0, 0.0]).unwrap());
    let folded = arm.critical_speed(&[0.0, 2.8]).unwrap();
    assert!(folded < 0.05 * straight, "{folded} {straight}");
    // Past it every solver refuses the pose, naming it.
    let past = Pose::rigid_of([0.0, 2.8], 1.1 * folded);
    let named = |e: Error| matches!(e, Error::PastCriticalSpeed { critical, .. } if critical == folded);
    assert!(named(arm.receptance_matrix(&past, 10.0).unwrap_err()));
    assert!(named(arm.transmissibility(&past, transflex::Link(1), 10.0).unwrap_err()));
    assert!(named(arm.natural_frequencies::<2>(&past).unwrap_err()));
    assert!(named(arm.steady_state(&past).unwrap_err()));
    // Past the axial critical speed too, the folded arm's is named.
    let far = Pose::rigid_of([0.0, 2.8], 1.01 * RigidGripper::new().critical_speed(&[0.0, 2.8]).unwrap());
    assert!(named(arm.receptance_matrix(&far, 10.0).unwrap_err()));
    figure("bending_chain.critical_speed.straight", format!("{straight:.1}"));
    figure("bending_chain.critical_speed.folded", format!("{folded:.2}"));
}

/// The certification of [`the_spectrum_of_500_random_arms_is_certified`] and its three-link
/// twin: at `cases` random poses (elbows all round, rates to past the first bending frequency,
/// `chain(rng, rate)` drawing the rest and solving), the elements' count (10 elements a link)
/// between consecutive frequencies of ours is each time the number below, so that ours misses
/// none and has none spurious; past the critical speed both refuse. `(certified, diverging)`.
fn certify(
    cases: usize,
    seed: u64,
    chain: impl Fn(&mut rng::Rng, f64) -> (Result<[f64; 6], Error>, Reference, Vec<f64>),
) -> (usize, usize) {
    let mut rng = rng::Rng(seed);
    let (mut checked, mut diverging) = (0, 0);
    for case in 0..cases {
        let rate = if rng.next() < 0.3 { 0.0 } else { rng.range(-40.0, 40.0) };
        let (ours, reference, angles) = chain(&mut rng, rate);
        let fe = reference.chain(&angles, |chain| chain.assembled(10));
        let frequencies = match ours {
            Ok(f) => f,
            Err(Error::PastCriticalSpeed { .. }) => {
                assert!(fe.static_negatives() > 0, "case {case}: refused, the elements stable");
                diverging += 1;
                continue;
            }
            Err(e) => panic!("case {case}: {e}"),
        };
        assert_eq!(fe.static_negatives(), 0, "case {case}: answered, the elements diverging");
        let probes =
            std::iter::once(0.5 * frequencies[0]).chain(frequencies.windows(2).map(|p| 0.5 * (p[0] + p[1])));
        for (n, w) in probes.enumerate() {
            assert_eq!(fe.count_below(w), n, "case {case}: {frequencies:?}, the elements' count at {w}");
        }
        checked += 1;
    }
    (checked, diverging)
}

#[test]
fn the_spectrum_of_500_random_arms_is_certified() {
    let (checked, diverging) = certify(500, 0x6365_7274, |rng, rate| {
        let payload = Payload { mass: rng.range(0.0, 0.8), inertia: rng.range(0.0, 4e-4) };
        let angles = [rng.range(-3.1, 3.1), rng.range(-3.1, 3.1)];
        let arm = BendingGripper::new().with_payload(payload).unwrap();
        let found = arm.natural_frequencies(&Pose::rigid_of(angles, rate));
        (found, Reference::of(&GRIPPER, &[GRIPPER_HUB], payload, rate), angles.to_vec())
    });
    figure("bending_chain.certified.arms", checked);
    figure("bending_chain.certified.arms_diverging", diverging);
    assert!(checked >= 450, "{checked}");
}

#[test]
fn the_spectrum_of_500_random_three_link_chains_is_certified() {
    let (checked, diverging) = certify(500, 0x7468_7265, |rng, rate| {
        let angles = [0.0, rng.range(-3.1, 3.1), rng.range(-3.1, 3.1)];
        let found = ThreeUnlike::new().natural_frequencies(&Pose::rigid_of(angles, rate));
        (found, Reference::of(&THREE, &THREE_HUBS, Payload::NONE, rate), angles.to_vec())
    });
    figure("bending_chain.certified.three", checked);
    figure("bending_chain.certified.three_diverging", diverging);
    assert!(checked >= 450, "{checked}");
}

#[test]
fn an_accelerating_chain_at_rest_carries_its_bodies_angular_momentum_at_its_joints() {
    // At rest, under an angular acceleration alone, the moment at a section is the rate of change
    // of the angular momentum about it of everything beyond it: the links' `rho A dOmega/dt s`,
    // the hub's mass at the joint and its rotary inertia, the payload's; so the root moment is
    // `-(rho A L^3 / 3 + m_h a^2 + J_h + m_p L^2 + J_p) dOmega/dt`, and the fore link's root
    // moment (beyond the hub) `-(int_a^L rho A s (s - a) ds + m_p L (L - a) + J_p) dOmega/dt`.
    let (rho_a, a, l): (f64, f64, f64) = (2700.0 * 1e-4, 0.5, 1.0);
    let ([m_h, j_h], [m_p, j_p]): ([f64; 2], [f64; 2]) = ([0.3, 2e-3], [0.2, 1e-3]);
    let mut worst: f64 = 0.0;
    for acceleration in [40.0f64, -250.0] {
        let pose = Pose::rigid_of([0.3, 0.0], 0.0).with_accelerations([acceleration, 0.0]);
        let steady = HubbedBeams::new().steady_state(&pose).unwrap();
        let moment = |k: usize| steady.bending(transflex::Link(k).at(0.0)).unwrap().bending_moment;
        let root = -(rho_a * l * l * l / 3.0 + m_h * a * a + j_h + m_p * l * l + j_p) * acceleration;
        // int_a^L s (s - a) ds = (L^3 - a^3) / 3 - a (L^2 - a^2) / 2.
        let beyond = (l * l * l - a * a * a) / 3.0 - a * (l * l - a * a) / 2.0;
        let fore = -(rho_a * beyond + m_p * l * (l - a) + j_p) * acceleration;
        // Up to the Euler force on the steady stretch, of the order of the steady strain
        // `rho |dOmega/dt| l^2 / E`, which the chain's static problem keeps.
        let strain = 2700.0 * acceleration.abs() * l * l / 70e9;
        for (ours, exact) in [(moment(0), root), (moment(1), fore)] {
            let difference = ((ours - exact) / exact).abs();
            assert!(difference < strain, "{acceleration}: {ours:e} against {exact:e}");
            worst = worst.max(difference / strain);
        }
    }
    // The rotary inertias are about one per cent of the moments, a thousand times the steady
    // strain: a flipped sign or a missing body fails.
    figure("bending_chain.static_bending.angular_momentum", format!("{worst:.2}"));
}
