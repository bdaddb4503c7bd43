//! The generated receptance of the paper's fixed rod against hand-written closed forms, in one
//! run: `cargo bench --bench receptance`. The ratio of the medians is what the docs report.

#[path = "../examples/support/chains.rs"]
mod chains;

use chains::FixedRod;
use divan::black_box;
use transflex::{Complex, Pose};

transflex::chain! {
    pub struct DampedRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = 0.01),
    }
}

const E: f64 = 70e9;
const RHO: f64 = 2700.0;
const A: f64 = 1e-4;
const L: f64 = 1.0;

fn main() {
    divan::main();
}

/// 64 excitation frequencies across the first five modes.
fn frequencies() -> Vec<f64> {
    (0..64).map(|i| 100.0 + 1234.5 * i as f64).collect()
}

/// Sums `receptance` over [`frequencies`] at 1000 rad/s, timed.
fn bench_receptance(
    bencher: divan::Bencher,
    receptance: impl Fn(&Pose<1>, f64) -> Result<Complex<f64>, transflex::Error>,
) {
    let pose = Pose::new([0.0], [1000.0]);
    let ws = frequencies();
    bencher.bench_local(|| {
        let mut acc = Complex::new(0.0, 0.0);
        for &w in &ws {
            acc += receptance(black_box(&pose), black_box(w)).unwrap_or_default();
        }
        acc
    });
}

#[divan::bench]
fn generated_receptance(bencher: divan::Bencher) {
    bench_receptance(bencher, |pose, w| FixedRod::new().receptance(pose, w));
}

/// `tan(k l) / (E A k)`, real: the undamped closed form.
#[divan::bench]
fn closed_form_real(bencher: divan::Bencher) {
    let ws = frequencies();
    bencher.bench_local(|| {
        let mut acc = 0.0;
        for &w in &ws {
            let omega = black_box(1000.0);
            let w = black_box(w);
            let k = ((w * w + omega * omega) * RHO / E).sqrt();
            acc += (k * L).tan() / (E * A * k);
        }
        acc
    });
}

#[divan::bench]
fn generated_damped_receptance(bencher: divan::Bencher) {
    bench_receptance(bencher, |pose, w| DampedRod::new().receptance(pose, w));
}

/// `tan(k l) / (E* A k)` with the complex modulus `E* = E (1 + i eta)`, `eta = 0.01`: the
/// baseline of the damped solver.
#[divan::bench]
fn closed_form_damped(bencher: divan::Bencher) {
    let ws = frequencies();
    bencher.bench_local(|| {
        let mut acc = Complex::new(0.0, 0.0);
        for &w in &ws {
            let omega = black_box(1000.0);
            let e_star = Complex::new(E, E * black_box(0.01));
            let k = (Complex::new((black_box(w).powi(2) + omega * omega) * RHO, 0.0) / e_star).sqrt();
            acc += (k * L).sin() / ((k * L).cos() * e_star * A * k);
        }
        acc
    });
}

#[divan::bench]
fn generated_first_ten_frequencies(bencher: divan::Bencher) {
    let rod = FixedRod::new();
    let pose = Pose::new([0.0], [1000.0]);
    bencher.bench_local(|| rod.natural_frequencies::<10>(black_box(&pose)).unwrap_or_default());
}

/// The rod's steady state (a closed form: one 2x2 solve on the exact basis) against one
/// receptance evaluation of the same rod.
mod steady_state {
    use super::*;

    #[divan::bench]
    fn generated_steady_state(bencher: divan::Bencher) {
        let pose = Pose::new([0.0], [1000.0]);
        bencher.bench_local(|| FixedRod::new().steady_state(black_box(&pose)).map(|s| s.root_forces()[0]));
    }

    #[divan::bench]
    fn generated_one_receptance(bencher: divan::Bencher) {
        let pose = Pose::new([0.0], [1000.0]);
        bencher.bench_local(|| FixedRod::new().receptance(black_box(&pose), black_box(3000.0)));
    }

    /// `E A (1 / cos(beta l) - 1)`, the closed form of the root force.
    #[divan::bench]
    fn closed_form_root_force(bencher: divan::Bencher) {
        bencher.bench_local(|| {
            let beta = black_box(1000.0) * (RHO / E).sqrt();
            E * A * (1.0 / (beta * L).cos() - 1.0)
        });
    }
}
