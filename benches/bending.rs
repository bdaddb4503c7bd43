//! A bending link's solvers against the finite-element model of the tests, in one run:
//! `cargo bench --bench bending`. The paper's link with `I = A^2 / 12`, turning at
//! `eta = Omega sqrt(rho A l^4 / (E I))` of 0, 6 and 12.

#[path = "../tests/support/beam_fe.rs"]
mod beam_fe;
#[path = "../tests/support/bending_chains.rs"]
mod bending_chains;

use beam_fe::RotatingBeam;
use divan::black_box;
use transflex::Pose;

transflex::chain! {
    /// The paper's link, bending.
    pub struct BendingRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 1e-8 / 12.0),
    }
}

const E: f64 = 70e9;
const RHO: f64 = 2700.0;
const A: f64 = 1e-4;
const I: f64 = 1e-8 / 12.0;

fn main() {
    divan::main();
}

/// The finite-element model of the link at `eta`.
fn elements(eta: f64) -> RotatingBeam {
    RotatingBeam {
        ea: E * A,
        ei: E * I,
        rho_a: RHO * A,
        l: 1.0,
        rate: rate(eta),
        tip_mass: 0.0,
        tip_inertia: 0.0,
    }
}

/// The rate of `eta`, rad/s.
fn rate(eta: f64) -> f64 {
    eta / (RHO * A / (E * I)).sqrt()
}

/// The first six natural frequencies, axial and bending (counted).
#[divan::bench(args = [0.0, 6.0, 12.0])]
fn natural_frequencies_6(bencher: divan::Bencher, eta: f64) {
    let pose = Pose::new([0.3], [rate(eta)]);
    bencher.bench_local(|| BendingRod::new().natural_frequencies::<6>(black_box(&pose)));
}

/// The receptance along the link (the tip matrix's first entry) at 200 rad/s.
#[divan::bench(args = [0.0, 6.0, 12.0])]
fn receptance(bencher: divan::Bencher, eta: f64) {
    let pose = Pose::new([0.3], [rate(eta)]);
    bencher.bench_local(|| BendingRod::new().receptance(black_box(&pose), black_box(200.0)));
}

/// The point receptance matrix at mid-length at 200 rad/s (the frame carried through the point
/// and the tip's solution brought back to it).
#[divan::bench(args = [0.0, 6.0, 12.0])]
fn point_receptance_matrix(bencher: divan::Bencher, eta: f64) {
    let pose = Pose::new([0.3], [rate(eta)]);
    let at = transflex::Link(0).at(0.5);
    bencher.bench_local(|| {
        BendingRod::new().link_point_receptance_matrix(black_box(&pose), black_box(200.0), at)
    });
}

/// The steady state with its static bending under an angular acceleration of 100 rad/s^2, and
/// its tip's transverse displacement read.
#[divan::bench(args = [0.0, 6.0, 12.0])]
fn steady_state(bencher: divan::Bencher, eta: f64) {
    let pose = Pose::new([0.3], [rate(eta)]).with_accelerations([100.0]);
    bencher.bench_local(|| {
        BendingRod::new()
            .steady_state(black_box(&pose))
            .and_then(|s| s.links()[0].transverse_displacement(1.0))
    });
}

/// The elements' static bending under the same load, 64 Hermite elements.
#[divan::bench(args = [0.0, 6.0, 12.0], sample_count = 10)]
fn finite_elements_static_64(bencher: divan::Bencher, eta: f64) {
    let fe = elements(eta);
    bencher.bench_local(|| black_box(&fe).static_bending(64, 100.0));
}

/// The joint transmissibility at 200 rad/s.
#[divan::bench(args = [0.0, 6.0, 12.0])]
fn transmissibility(bencher: divan::Bencher, eta: f64) {
    let pose = Pose::new([0.3], [rate(eta)]);
    bencher.bench_local(|| {
        BendingRod::new().link_transmissibility(black_box(&pose), transflex::Link(0), black_box(200.0))
    });
}

/// The finite elements' joint transmissibility at 200 rad/s, 24 Hermite elements.
#[divan::bench(args = [0.0, 6.0, 12.0], sample_count = 10)]
fn finite_elements_transmissibility_24(bencher: divan::Bencher, eta: f64) {
    let fe = elements(eta);
    bencher.bench_local(|| black_box(&fe).transmissibility(24, 200.0, 0.0));
}

/// The third mode (its frequency searched), its shape at one point and its energy shares.
#[divan::bench(args = [0.0, 6.0, 12.0])]
fn mode_shape_and_energy_shares(bencher: divan::Bencher, eta: f64) {
    let pose = Pose::new([0.3], [rate(eta)]);
    bencher.bench_local(|| {
        let mode = BendingRod::new().link_bending_mode(black_box(&pose), transflex::Link(0), 2)?;
        Ok::<_, transflex::Error>((mode.at(black_box(0.6))?, mode.energy_shares()?))
    });
}

/// The finite elements' third mode at its frequency (24 Hermite elements): the frequencies
/// below 1500 rad/s, then the null vector at the third.
#[divan::bench(args = [0.0, 6.0, 12.0], sample_count = 10)]
fn finite_elements_mode_24(bencher: divan::Bencher, eta: f64) {
    let fe = elements(eta);
    bencher.bench_local(|| {
        let fe = black_box(&fe);
        let w = fe.frequencies(24, 1500.0)[2];
        fe.mode(24, w)
    });
}

/// The finite elements' frequencies below 1500 rad/s (the first five), 24 Hermite elements.
#[divan::bench(args = [0.0, 6.0, 12.0], sample_count = 10)]
fn finite_elements_24(bencher: divan::Bencher, eta: f64) {
    let fe = elements(eta);
    bencher.bench_local(|| black_box(&fe).frequencies(24, 1500.0));
}

/// A payload declared in `chain!` against the same payload set on the chain value at run time
/// (one code path: the payload is the value's either way), and the link without one, at
/// `eta = 6`: the bending link's spectrum and tip receptance matrix, and a rod's receptance
/// (whose free tip has a closed form that a tip mass turns into the general 2x2 solve).
mod payload {
    use divan::black_box;
    use transflex::{Payload, Pose};

    use super::{BendingRod, rate};

    transflex::chain! {
        /// The paper's link, bending, with a gripper at its tip.
        pub struct LoadedBendingRod {
            base: fixed,
            link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 1e-8 / 12.0),
            payload(m = 0.27, J = 2e-3),
        }
    }

    transflex::chain! {
        /// The paper's rod fixed at the origin, with a tip mass.
        pub struct LoadedRod {
            base: fixed,
            link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
            payload(m = 0.27),
        }
    }

    transflex::chain! {
        /// The paper's rod fixed at the origin.
        pub struct Rod {
            base: fixed,
            link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        }
    }

    /// The payload of `LoadedBendingRod`, set at run time on a value declared with another.
    fn runtime() -> LoadedBendingRod {
        LoadedBendingRod::new().with_payload(Payload { mass: 0.27, inertia: 2e-3 }).unwrap()
    }

    fn pose() -> Pose<1> {
        Pose::new([0.3], [rate(6.0)])
    }

    #[divan::bench]
    fn frequencies_6_declared(bencher: divan::Bencher) {
        let (chain, pose) = (LoadedBendingRod::new(), pose());
        bencher.bench_local(|| black_box(chain).natural_frequencies::<6>(black_box(&pose)));
    }

    #[divan::bench]
    fn frequencies_6_runtime(bencher: divan::Bencher) {
        let (chain, pose) = (runtime(), pose());
        bencher.bench_local(|| black_box(chain).natural_frequencies::<6>(black_box(&pose)));
    }

    #[divan::bench]
    fn frequencies_6_none(bencher: divan::Bencher) {
        let pose = pose();
        bencher.bench_local(|| BendingRod::new().natural_frequencies::<6>(black_box(&pose)));
    }

    #[divan::bench]
    fn receptance_matrix_declared(bencher: divan::Bencher) {
        let (chain, pose) = (LoadedBendingRod::new(), pose());
        bencher.bench_local(|| {
            black_box(chain).link_receptance_matrix(black_box(&pose), transflex::Link(0), 200.0)
        });
    }

    #[divan::bench]
    fn receptance_matrix_runtime(bencher: divan::Bencher) {
        let (chain, pose) = (runtime(), pose());
        bencher.bench_local(|| {
            black_box(chain).link_receptance_matrix(black_box(&pose), transflex::Link(0), 200.0)
        });
    }

    #[divan::bench]
    fn rod_receptance_declared(bencher: divan::Bencher) {
        let (chain, pose) = (LoadedRod::new(), Pose::new([0.3], [300.0]));
        bencher.bench_local(|| black_box(chain).receptance(black_box(&pose), black_box(5000.0)));
    }

    #[divan::bench]
    fn rod_receptance_runtime(bencher: divan::Bencher) {
        let chain = LoadedRod::new().with_payload(Payload { mass: 0.27, inertia: 0.0 }).unwrap();
        let pose = Pose::new([0.3], [300.0]);
        bencher.bench_local(|| black_box(chain).receptance(black_box(&pose), black_box(5000.0)));
    }

    #[divan::bench]
    fn rod_receptance_none(bencher: divan::Bencher) {
        let pose = Pose::new([0.3], [300.0]);
        bencher.bench_local(|| Rod::new().receptance(black_box(&pose), black_box(5000.0)));
    }
}

/// The coupled chain of bending links, against the finite-element chain of the tests at the same
/// pose: the two-link arm with a motor hub and a gripper's payload, bent at the elbow and turning
/// at 8 rad/s, and three unlike links.
mod chain {
    use super::beam_fe::{BeamChain, RotatingBeam};
    use super::bending_chains::{BendingGripper, GRIPPER, GRIPPER_HUB, ThreeUnlike};
    use divan::black_box;
    use transflex::Pose;

    const ANGLES: [f64; 2] = [0.3, 1.2];
    const RATE: f64 = 8.0;

    fn pose() -> Pose<2> {
        Pose::rigid(ANGLES, RATE)
    }

    /// Between the first two frequencies.
    const W: f64 = 30.0;

    #[divan::bench]
    fn tip_receptance_matrix_2_links(bencher: divan::Bencher) {
        let (arm, pose) = (BendingGripper::new(), pose());
        bencher.bench_local(|| arm.receptance_matrix(black_box(&pose), black_box(W)));
    }

    /// At rest: no count at `w = 0` proves the pose stable (the turning one's does).
    #[divan::bench]
    fn tip_receptance_matrix_2_links_at_rest(bencher: divan::Bencher) {
        let (arm, pose) = (BendingGripper::new(), Pose::rigid(ANGLES, 0.0));
        bencher.bench_local(|| arm.receptance_matrix(black_box(&pose), black_box(W)));
    }

    #[divan::bench(sample_count = 20)]
    fn natural_frequencies_6_2_links(bencher: divan::Bencher) {
        let (arm, pose) = (BendingGripper::new(), pose());
        bencher.bench_local(|| arm.natural_frequencies::<6>(black_box(&pose)));
    }

    #[divan::bench(sample_count = 20)]
    fn natural_frequencies_6_3_links(bencher: divan::Bencher) {
        let (chain, pose) = (ThreeUnlike::new(), Pose::rigid([0.0, 0.5, -1.0], RATE));
        bencher.bench_local(|| chain.natural_frequencies::<6>(black_box(&pose)));
    }

    #[divan::bench]
    fn transmissibility_2_links(bencher: divan::Bencher) {
        let (arm, pose) = (BendingGripper::new(), pose());
        bencher.bench_local(|| arm.transmissibility(black_box(&pose), transflex::Link(1), black_box(W)));
    }

    /// The finite-element chain's tip receptance matrix at the same pose with 30 elements a link
    /// (the tests' accuracy for it), its steady axial force given (a closed form stands in for the
    /// axial elements: the solve is what is timed).
    #[divan::bench(sample_count = 10)]
    fn finite_elements_receptance_30(bencher: divan::Bencher) {
        // The links with their tip bodies: the hub, and the payload as declared.
        let bodies = [GRIPPER_HUB, [0.3, 1e-4]];
        let links: Vec<RotatingBeam> = GRIPPER
            .iter()
            .zip(bodies)
            .map(|(&[e, rho, a, l, i], [tip_mass, tip_inertia])| RotatingBeam {
                ea: e * a,
                ei: e * i,
                rho_a: rho * a,
                l,
                rate: RATE,
                tip_mass,
                tip_inertia,
            })
            .collect();
        let tension = |k: usize, s: f64| links[k].steady_force(s);
        let chain = BeamChain { links: links.clone(), angles: ANGLES.to_vec(), tension: &tension };
        bencher.bench_local(|| chain.assembled(black_box(30)).receptance(black_box(W), 0.0));
    }
}
