//! One time step of the chain in motion (4 trial functions per link, along a cycloidal move),
//! against one step of the test suite's finite-element model along the same move (assembled at
//! the new pose and solved by nalgebra's LU), in one run: `cargo bench --bench motion`.

#[path = "../examples/support/chains.rs"]
mod chains;
#[path = "../tests/support/fe.rs"]
mod fe;

use chains::{TwoLink, UndampedThreeLink};
use divan::black_box;
use fe::LinkParams;
use nalgebra::DVector;
use transflex::{Cycloidal, Damping, Motion, Pose, Simulation, Start};

fn main() {
    divan::main();
}

const DT: f64 = 5e-6;
/// A move long against the benchmark's steps, so that every step sees rates and accelerations.
const DURATION: f64 = 1e3;

fn move_of<const N: usize>() -> Cycloidal<N> {
    Cycloidal::new([0.3; N], [1e3; N], DURATION).unwrap()
}

/// Steps a simulation along the move, one step per iteration.
fn bench_steps<const N: usize, const M: usize, C: transflex::Chain<N, Scalar = f64>>(b: divan::Bencher) {
    let motion = move_of::<N>();
    let mut sim = Simulation::<N, M, C>::new(
        &motion.pose(0.0),
        Start::AtRest,
        Damping::none(),
        transflex::Payload::NONE,
    )
    .unwrap();
    let mut t = 0.0;
    b.bench_local(|| {
        t += DT;
        sim.step(black_box(DT), &motion.pose(t), &black_box([1.0; N])).unwrap();
        sim.tip_displacement()
    });
}

#[divan::bench]
fn step_2_links_4_per_link(b: divan::Bencher) {
    bench_steps::<2, 4, TwoLink>(b);
}

#[divan::bench]
fn step_3_links_4_per_link(b: divan::Bencher) {
    bench_steps::<3, 4, UndampedThreeLink>(b);
}

/// The finite-element model's step at the new pose: its matrices assembled, then the
/// trapezoidal rule's solve.
fn bench_finite_element_steps<const N: usize>(b: divan::Bencher, links: &[LinkParams], elements: usize) {
    let motion = move_of::<N>();
    let at = |t: f64| {
        let p: Pose<N> = motion.pose(t);
        fe::time_domain(links, false, &p.angles, &p.rates, &p.accelerations, elements)
    };
    let n = at(0.0).k.nrows();
    let (mut x, mut v, mut a) =
        (DVector::<f64>::zeros(n), DVector::<f64>::zeros(n), DVector::<f64>::zeros(n));
    let mut t = 0.0;
    b.bench_local(|| {
        t += DT;
        let s = at(t);
        (x, v, a) = fe::trapezoidal_step(&s, &s.load, DT, (&x, &v, &a));
        x[s.tips[N - 1]]
    });
}

const ALUMINIUM: LinkParams = LinkParams { e: 70e9, rho: 2700.0, a: 1e-4, l: 1.0, eta: 0.0 };

/// Two cubic elements per link (6 unknowns per link, against the simulation's 4).
#[divan::bench]
fn finite_elements_2_links_2_per_link(b: divan::Bencher) {
    bench_finite_element_steps::<2>(b, &[ALUMINIUM, LinkParams { l: 0.6, ..ALUMINIUM }], 2);
}

#[divan::bench]
fn finite_elements_3_links_2_per_link(b: divan::Bencher) {
    let links = [
        ALUMINIUM,
        LinkParams { a: 6e-5, l: 0.7, ..ALUMINIUM },
        LinkParams { e: 210e9, rho: 7850.0, a: 2e-5, l: 0.3, eta: 0.0 },
    ];
    bench_finite_element_steps::<3>(b, &links, 2);
}

/// The finite-element step without its assembly: the matrices of one pose kept, one LU solve of
/// the step's matrix per step (the bare linear algebra of 12 unknowns).
#[divan::bench]
fn finite_elements_2_links_2_per_link_solve_only(b: divan::Bencher) {
    let links = [ALUMINIUM, LinkParams { l: 0.6, ..ALUMINIUM }];
    let p: Pose<2> = move_of::<2>().pose(1.0);
    let s = fe::time_domain(&links, false, &p.angles, &p.rates, &p.accelerations, 2);
    let n = s.k.nrows();
    let (mut x, mut v, mut a) =
        (DVector::<f64>::zeros(n), DVector::<f64>::zeros(n), DVector::<f64>::zeros(n));
    b.bench_local(|| {
        (x, v, a) = fe::trapezoidal_step(black_box(&s), &s.load, DT, (&x, &v, &a));
        x[s.tips[1]]
    });
}
