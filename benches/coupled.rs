//! The coupled chain's exact receptance for 1, 2, 3, 6 and 12 links, its first ten natural
//! frequencies for 1 to 6 links and its growth rates far past the critical speed, against the
//! whole-system solve, the complex-plane search and the sign scan (the tests' references) and the
//! independent finite-element model of the test suite at the mesh that matches it to 1e-6, in one
//! run: `cargo bench --bench coupled`.

#[path = "../examples/support/chains.rs"]
mod chains;
#[path = "../tests/support/reference.rs"]
mod reference;
use reference::Reference;

#[path = "../tests/support/fe.rs"]
mod fe;

use chains::{FixedRod, TwoLink, UndampedThreeLink};
use divan::black_box;
use fe::LinkParams;
use transflex::{Complex, Link, Pose};

transflex::chain! {
    /// The three-link arm (its upper and hand links damped) on a free base.
    pub struct FreeThreeLink {
        base: free,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = 0.002),
        link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7),
        link hand(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.3, eta = 0.01),
    }
}

transflex::chain! {
    pub struct Six {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5),
        link(E = 70e9, rho = 2700.0, A = 9e-5, l = 0.45),
        link(E = 70e9, rho = 2700.0, A = 8e-5, l = 0.4),
        link(E = 70e9, rho = 2700.0, A = 7e-5, l = 0.35),
        link(E = 210e9, rho = 7850.0, A = 3e-5, l = 0.3),
        link(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.25),
    }
}

transflex::chain! {
    pub struct Twelve {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.3),
        link(E = 70e9, rho = 2700.0, A = 9.5e-5, l = 0.29),
        link(E = 70e9, rho = 2700.0, A = 9e-5, l = 0.28),
        link(E = 70e9, rho = 2700.0, A = 8.5e-5, l = 0.27),
        link(E = 70e9, rho = 2700.0, A = 8e-5, l = 0.26),
        link(E = 70e9, rho = 2700.0, A = 7.5e-5, l = 0.25),
        link(E = 110e9, rho = 4430.0, A = 7e-5, l = 0.24),
        link(E = 110e9, rho = 4430.0, A = 6e-5, l = 0.23),
        link(E = 110e9, rho = 4430.0, A = 5e-5, l = 0.22),
        link(E = 210e9, rho = 7850.0, A = 4e-5, l = 0.21),
        link(E = 210e9, rho = 7850.0, A = 3e-5, l = 0.2),
        link(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.19),
    }
}

fn main() {
    divan::main();
}

/// A twelve-link pose: angles and rates of unlike sizes and signs.
fn twelve_links() -> Pose<12> {
    Pose::new(
        core::array::from_fn(|k| 0.3 * (k as f64 * 1.7).sin()),
        core::array::from_fn(|k| 100.0 / (k + 1) as f64 * if k % 2 == 0 { 1.0 } else { -1.0 }),
    )
}

const W: f64 = 3000.0;

#[divan::bench]
fn exact_1_link(b: divan::Bencher) {
    let pose = Pose::new([0.2], [100.0]);
    b.bench_local(|| FixedRod::new().point_receptance(black_box(&pose), black_box(W), Link(0).at(1.0)));
}

#[divan::bench]
fn exact_2_links(b: divan::Bencher) {
    let pose = Pose::new([0.2, 1.0], [100.0, 50.0]);
    b.bench_local(|| TwoLink::new().receptance(black_box(&pose), black_box(W)));
}

#[divan::bench]
fn exact_3_links(b: divan::Bencher) {
    let pose = Pose::new([0.2, 1.0, -0.7], [100.0, 50.0, -30.0]);
    b.bench_local(|| UndampedThreeLink::new().receptance(black_box(&pose), black_box(W)));
}

#[divan::bench]
fn exact_6_links(b: divan::Bencher) {
    let pose = Pose::new([0.2, 1.0, -0.7, 0.4, 0.3, -0.2], [100.0, 50.0, -30.0, 20.0, 10.0, 5.0]);
    b.bench_local(|| Six::new().receptance(black_box(&pose), black_box(W)));
}

#[divan::bench]
fn exact_12_links(b: divan::Bencher) {
    let pose = twelve_links();
    b.bench_local(|| Twelve::new().receptance(black_box(&pose), black_box(W)));
}

/// The three-link arm by cubic finite elements, 4 per link (relative difference from the exact
/// solver below 1e-6 here; tests/coupled.rs shows the convergence).
#[divan::bench]
fn finite_elements_3_links_4_per_link(b: divan::Bencher) {
    let links = [
        LinkParams { e: 70e9, rho: 2700.0, a: 1e-4, l: 1.0, eta: 0.0 },
        LinkParams { e: 70e9, rho: 2700.0, a: 6e-5, l: 0.7, eta: 0.0 },
        LinkParams { e: 210e9, rho: 7850.0, a: 2e-5, l: 0.3, eta: 0.0 },
    ];
    let (angles, rates, eps) = ([0.2, 1.0, -0.7], [100.0, 50.0, -30.0], [0.0; 3]);
    let exact = UndampedThreeLink::new().receptance(&Pose::new(angles, rates), W).unwrap_or_default();
    let fe4 = fe::receptance(&links, false, &angles, &rates, &eps, W, 4).0;
    assert!((fe4 - exact).norm() < 1e-6 * exact.norm(), "mesh does not match: {fe4} vs {exact}");
    b.bench_local(|| fe::receptance(&links, false, black_box(&angles), &rates, &eps, black_box(W), 4));
}

/// The first three natural frequencies of the two-link arm: counted (the arm turning rigidly),
/// followed and certified (with a relative joint rate), and the complex-plane search that both
/// replaced, kept as their reference.
mod first_three_frequencies_2_links {
    use super::*;

    const RIGID: Pose<2> = Pose::rigid([0.2, 1.0], 100.0);
    const MOVING: Pose<2> = Pose::new([0.2, 1.0], [100.0, 50.0]);

    #[divan::bench]
    fn counted_turning_rigidly(b: divan::Bencher) {
        b.bench_local(|| TwoLink::new().natural_frequencies::<3>(black_box(&RIGID)));
    }

    #[divan::bench]
    fn followed_with_a_joint_rate(b: divan::Bencher) {
        b.bench_local(|| TwoLink::new().natural_frequencies::<3>(black_box(&MOVING)));
    }

    #[divan::bench]
    fn search_turning_rigidly(b: divan::Bencher) {
        b.bench_local(|| Reference::<TwoLink, 2, 6>::eigenvalues_by_search::<3>(black_box(&RIGID)));
    }

    #[divan::bench]
    fn search_with_a_joint_rate(b: divan::Bencher) {
        b.bench_local(|| Reference::<TwoLink, 2, 6>::eigenvalues_by_search::<3>(black_box(&MOVING)));
    }
}

/// The three-link arm's first ten natural frequencies, counted, followed and by the search.
mod first_ten_frequencies_3_links {
    use super::*;

    const RIGID: Pose<3> = Pose::rigid([0.2, 1.0, -0.7], 100.0);
    const MOVING: Pose<3> = Pose::new([0.2, 1.0, -0.7], [100.0, 50.0, -30.0]);

    #[divan::bench]
    fn counted_turning_rigidly(b: divan::Bencher) {
        b.bench_local(|| UndampedThreeLink::new().natural_frequencies::<10>(black_box(&RIGID)));
    }

    #[divan::bench]
    fn followed_with_joint_rates(b: divan::Bencher) {
        b.bench_local(|| UndampedThreeLink::new().natural_frequencies::<10>(black_box(&MOVING)));
    }

    #[divan::bench]
    fn search_turning_rigidly(b: divan::Bencher) {
        b.bench_local(|| {
            Reference::<UndampedThreeLink, 3, 9>::eigenvalues_by_search::<10>(black_box(&RIGID))
        });
    }

    #[divan::bench]
    fn search_with_joint_rates(b: divan::Bencher) {
        b.bench_local(|| {
            Reference::<UndampedThreeLink, 3, 9>::eigenvalues_by_search::<10>(black_box(&MOVING))
        });
    }
}

/// The first ten natural frequencies of the coupled chain with joint rates (followed and
/// certified), 1 to 6 links, and the finite-element model's.
mod first_ten_frequencies {
    use super::*;

    #[divan::bench]
    fn exact_1_link(b: divan::Bencher) {
        let pose = Pose::new([0.2], [100.0]);
        b.bench_local(|| FixedRod::new().eigenvalues::<10>(black_box(&pose)));
    }

    #[divan::bench]
    fn exact_2_links(b: divan::Bencher) {
        let pose = Pose::new([0.2, 1.0], [100.0, 50.0]);
        b.bench_local(|| TwoLink::new().natural_frequencies::<10>(black_box(&pose)));
    }

    #[divan::bench]
    fn exact_3_links(b: divan::Bencher) {
        let pose = Pose::new([0.2, 1.0, -0.7], [100.0, 50.0, -30.0]);
        b.bench_local(|| UndampedThreeLink::new().natural_frequencies::<10>(black_box(&pose)));
    }

    #[divan::bench]
    fn exact_6_links(b: divan::Bencher) {
        let pose = Pose::new([0.2, 1.0, -0.7, 0.4, 0.3, -0.2], [100.0, 50.0, -30.0, 20.0, 10.0, 5.0]);
        b.bench_local(|| Six::new().natural_frequencies::<10>(black_box(&pose)));
    }

    /// The three-link arm's FE spectrum at 20 cubic elements per link, the coarsest of 8, 12,
    /// 16, 20 at which the first ten eigenvalues are within 1e-6 of the exact ones (3.1e-7);
    /// tests/coupled_spectra.rs shows the convergence.
    #[divan::bench(sample_count = 10, sample_size = 1)]
    fn finite_elements_3_links_20_per_link(b: divan::Bencher) {
        let links = [
            LinkParams { e: 70e9, rho: 2700.0, a: 1e-4, l: 1.0, eta: 0.0 },
            LinkParams { e: 70e9, rho: 2700.0, a: 6e-5, l: 0.7, eta: 0.0 },
            LinkParams { e: 210e9, rho: 7850.0, a: 2e-5, l: 0.3, eta: 0.0 },
        ];
        let (angles, rates) = ([0.2, 1.0, -0.7], [100.0, 50.0, -30.0]);
        let exact: [Complex<f64>; 10] =
            UndampedThreeLink::new().eigenvalues(&Pose::new(angles, rates)).unwrap_or_default();
        let approx = fe::eigenvalues(&links, false, &angles, &rates, 20);
        let worst = exact.iter().zip(&approx).map(|(e, a)| (e - a).norm() / e.norm()).fold(0.0, f64::max);
        assert!(worst < 1e-6, "mesh does not match: {worst:e}");
        b.bench_local(|| fe::eigenvalues(&links, false, black_box(&angles), &rates, 20));
    }
}

/// Mode shapes of the two-link arm: the free vibrations computed once (`modes`), then one shape
/// value per call, against the one-shot `mode_shape`, which searches the spectrum on every call,
/// and against one receptance evaluation (the cost a shape value should have).
mod mode_shapes_2_links {
    use super::*;

    fn pose() -> Pose<2> {
        Pose::new([0.2, 1.0], [100.0, 50.0])
    }

    #[divan::bench]
    fn computed_once_then_per_point(b: divan::Bencher) {
        let modes = TwoLink::new().modes::<3>(&pose()).unwrap();
        b.bench_local(|| modes.shape(black_box(2), black_box(Link(1).at(0.37))));
    }

    #[divan::bench]
    fn one_shot_per_point(b: divan::Bencher) {
        let pose = pose();
        b.bench_local(|| {
            TwoLink::new().mode_shape(black_box(&pose), black_box(2), black_box(Link(1).at(0.37)))
        });
    }

    #[divan::bench]
    fn receptance(b: divan::Bencher) {
        let pose = pose();
        b.bench_local(|| TwoLink::new().receptance(black_box(&pose), black_box(W)));
    }
}

/// The coupled steady state (one solve at w = 0, no spectral scan) against one receptance.
mod steady_state {
    use super::*;

    #[divan::bench]
    fn exact_2_links(b: divan::Bencher) {
        let pose = Pose::new([0.2, 1.0], [100.0, 50.0]);
        b.bench_local(|| TwoLink::new().steady_state(black_box(&pose)).map(|s| s.root_forces()[0]));
    }

    #[divan::bench]
    fn exact_3_links(b: divan::Bencher) {
        let pose = Pose::new([0.2, 1.0, -0.7], [100.0, 50.0, -30.0]);
        b.bench_local(|| UndampedThreeLink::new().steady_state(black_box(&pose)).map(|s| s.root_forces()[0]));
    }
}

/// The receptance from the whole `3N x 3N` system, the algorithm the transfer solve replaced,
/// measured in the same run as its reference.
mod whole_system_receptance {
    use super::*;

    #[divan::bench]
    fn exact_2_links(b: divan::Bencher) {
        let pose = Pose::new([0.2, 1.0], [100.0, 50.0]);
        b.bench_local(|| Reference::<TwoLink, 2, 6>::receptance_whole_system(black_box(&pose), black_box(W)));
    }

    #[divan::bench]
    fn exact_3_links(b: divan::Bencher) {
        let pose = Pose::new([0.2, 1.0, -0.7], [100.0, 50.0, -30.0]);
        b.bench_local(|| {
            Reference::<UndampedThreeLink, 3, 9>::receptance_whole_system(black_box(&pose), black_box(W))
        });
    }

    #[divan::bench]
    fn exact_6_links(b: divan::Bencher) {
        let pose = Pose::new([0.2, 1.0, -0.7, 0.4, 0.3, -0.2], [100.0, 50.0, -30.0, 20.0, 10.0, 5.0]);
        b.bench_local(|| Reference::<Six, 6, 18>::receptance_whole_system(black_box(&pose), black_box(W)));
    }

    #[divan::bench]
    fn exact_12_links(b: divan::Bencher) {
        let pose = twelve_links();
        b.bench_local(|| {
            Reference::<Twelve, 12, 36>::receptance_whole_system(black_box(&pose), black_box(W))
        });
    }
}

/// Growth rates of the two-link arm: below its critical speed the count at `NEAR_ZERO` answers (no
/// non-oscillatory mode); past it, turning rigidly, they are found on the real axis of
/// `lambda = i w` and certified, and with a joint rate counted by the argument principle; against
/// the sign scan (the tests' reference).
mod growth_rates_2_links {
    use super::*;

    fn past(relative: f64) -> Pose<2> {
        let critical = TwoLink::new().critical_speed(&[0.2, 1.0]).unwrap_or_default();
        Pose::new([0.2, 1.0], [1.2 * critical, relative * critical])
    }

    #[divan::bench]
    fn below_the_critical_speed(b: divan::Bencher) {
        let pose = Pose::rigid([0.2, 1.0], 100.0);
        b.bench_local(|| TwoLink::new().growth_rates(black_box(&pose), &mut [0.0; 4]));
    }

    #[divan::bench]
    fn counted_past_the_critical_speed(b: divan::Bencher) {
        let pose = past(0.0);
        b.bench_local(|| TwoLink::new().growth_rates(black_box(&pose), &mut [0.0; 4]));
    }

    #[divan::bench]
    fn counted_past_it_with_a_joint_rate(b: divan::Bencher) {
        let pose = past(0.1);
        b.bench_local(|| TwoLink::new().growth_rates(black_box(&pose), &mut [0.0; 4]));
    }

    #[divan::bench]
    fn scan_past_the_critical_speed(b: divan::Bencher) {
        let pose = past(0.0);
        b.bench_local(|| Reference::<TwoLink, 2, 6>::growth_rates_by_scan(black_box(&pose), &mut [0.0; 4]));
    }

    #[divan::bench]
    fn scan_past_it_with_a_joint_rate(b: divan::Bencher) {
        let pose = past(0.1);
        b.bench_local(|| Reference::<TwoLink, 2, 6>::growth_rates_by_scan(black_box(&pose), &mut [0.0; 4]));
    }
}

/// Growth rates of the three-link arm turning rigidly at angles (0.3, 1.0, -0.5), from just past
/// its critical speed to ten times it, on a fixed and a free base (found on the real axis and
/// certified: more rates, and complex pairs among them, the faster it turns); against the sign
/// scan at ten times it.
mod growth_rates_3_links {
    use super::*;

    const ANGLES: [f64; 3] = [0.3, 1.0, -0.5];
    const FACTORS: [f64; 4] = [1.05, 4.0, 8.5, 10.0];

    fn fixed(factor: f64) -> Pose<3> {
        Pose::rigid(ANGLES, factor * UndampedThreeLink::new().critical_speed(&ANGLES).unwrap_or_default())
    }

    fn free(factor: f64) -> Pose<3> {
        Pose::rigid(ANGLES, factor * FreeThreeLink::new().critical_speed(&ANGLES).unwrap_or_default())
    }

    #[divan::bench(args = FACTORS)]
    fn fixed_base_times_critical(b: divan::Bencher, factor: f64) {
        let pose = fixed(factor);
        b.bench_local(|| UndampedThreeLink::new().growth_rates(black_box(&pose), &mut [0.0; 16]));
    }

    #[divan::bench(args = FACTORS)]
    fn free_base_times_critical(b: divan::Bencher, factor: f64) {
        let pose = free(factor);
        b.bench_local(|| FreeThreeLink::new().growth_rates(black_box(&pose), &mut [0.0; 16]));
    }

    #[divan::bench]
    fn scan_fixed_base_at_ten_times(b: divan::Bencher) {
        let pose = fixed(10.0);
        b.bench_local(|| {
            Reference::<UndampedThreeLink, 3, 9>::growth_rates_by_scan(black_box(&pose), &mut [0.0; 16])
        });
    }

    #[divan::bench]
    fn scan_free_base_at_ten_times(b: divan::Bencher) {
        let pose = free(10.0);
        b.bench_local(|| {
            Reference::<FreeThreeLink, 3, 9>::growth_rates_by_scan(black_box(&pose), &mut [0.0; 16])
        });
    }
}

/// The stability test of a pose with a relative joint rate above the divergence bound (every
/// solver runs it first): the count of the static characteristic function's real zeros in the
/// square rate, against the scan in rate (the tests' reference), below and past the critical speed.
mod stability_with_a_joint_rate_2_links {
    use super::*;

    fn pose(base: f64) -> Pose<2> {
        let critical = TwoLink::new().critical_speed(&[0.2, 1.0]).unwrap_or_default();
        Pose::new([0.2, 1.0], [base * critical, 0.04 * critical])
    }

    #[divan::bench]
    fn counted_below_the_critical_speed(b: divan::Bencher) {
        let pose = pose(0.95);
        b.bench_local(|| TwoLink::new().receptance(black_box(&pose), black_box(W)));
    }

    #[divan::bench]
    fn scan_below_the_critical_speed(b: divan::Bencher) {
        let pose = pose(0.95);
        b.bench_local(|| Reference::<TwoLink, 2, 6>::check_stable_by_scan(black_box(&pose)));
    }

    #[divan::bench]
    fn counted_past_the_critical_speed(b: divan::Bencher) {
        let pose = pose(1.3);
        b.bench_local(|| TwoLink::new().receptance(black_box(&pose), black_box(W)));
    }

    #[divan::bench]
    fn scan_past_the_critical_speed(b: divan::Bencher) {
        let pose = pose(1.3);
        b.bench_local(|| Reference::<TwoLink, 2, 6>::check_stable_by_scan(black_box(&pose)));
    }
}
