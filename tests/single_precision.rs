//! The solvers in `f32` against the same solvers in `f64` on random chains and poses: what a
//! single-precision FPU gets. Natural frequencies to 1e-5 relative; the receptance to 1e-4
//! relative wherever the frequency is at least 10 % from a natural frequency and the response
//! at least 3 % of the static one (away from an antiresonance, where the receptance passes
//! through zero and any rounding is large against it), to 3e-4 from 1 % and 1 % on; closer, the
//! error grows as 1 / distance: measured and printed. Steady states to 1e-4; growth rates past
//! the critical speed as many, to 1e-4.

#[path = "support/figures.rs"]
mod figures;
#[path = "support/rng.rs"]
mod rng;

use figures::figure;
use transflex::{Complex, Pose};

macro_rules! chains {
    ($($name:ident: $base:ident [$(($e:expr, $rho:expr, $a:expr, $l:expr, $eta:expr)),+]),+ $(,)?) => {
        $(transflex::chain! {
            pub struct $name {
                base: $base,
                $(link(E = $e, rho = $rho, A = $a, l = $l, eta = $eta),)+
            }
        })+
    };
}

chains! {
    Fixed1: fixed [(70e9, 2700.0, 1e-4, 0.9, 0.0)],
    Free1: free [(210e9, 7850.0, 4e-5, 0.7, 0.0)],
    Fixed2: fixed [(70e9, 2700.0, 1e-4, 1.0, 0.0), (70e9, 2700.0, 1e-4, 0.6, 0.002)],
    Free2: free [(110e9, 4430.0, 8e-5, 0.5, 0.0), (135e9, 1600.0, 3e-5, 0.4, 0.0)],
    Fixed3: fixed [(70e9, 2700.0, 1e-4, 0.7, 0.0), (210e9, 7850.0, 2e-4, 0.5, 0.0), (70e9, 2700.0, 5e-5, 0.4, 0.01)],
    Free3: free [(135e9, 1600.0, 1e-4, 0.6, 0.0), (70e9, 2700.0, 6e-5, 0.45, 0.0), (210e9, 7850.0, 2e-5, 0.3, 0.0)],
    Fixed6: fixed [(70e9, 2700.0, 1e-4, 0.5, 0.0), (70e9, 2700.0, 9e-5, 0.45, 0.0), (70e9, 2700.0, 8e-5, 0.4, 0.0),
        (70e9, 2700.0, 7e-5, 0.35, 0.0), (210e9, 7850.0, 3e-5, 0.3, 0.0), (210e9, 7850.0, 2e-5, 0.25, 0.0)],
}

const MODES: usize = 6;
const POSES_PER_CHAIN: usize = 40;

/// The worst relative differences seen, and what they were measured on.
#[derive(Default)]
struct Worst {
    frequency: f64,
    frequencies: usize,
    /// Receptance, by the distance of `w` from the nearest natural frequency (relative): at
    /// least 1e-1, 1e-2, 1e-3.
    receptance: [f64; 3],
    receptances: [usize; 3],
    /// Receptance at least 10 % from a natural frequency and 3 % of the static response.
    documented: f64,
    /// Receptance where it is below 1 % of the static one.
    at_antiresonance: f64,
    /// Mode shapes (normalised to 1), absolute.
    shape: f64,
    steady: f64,
    /// Growth rates past the critical speed (relative), and how many.
    growth: f64,
    growth_rates: usize,
}

fn relative(a: Complex<f64>, b: Complex<f32>) -> f64 {
    (a - Complex::new(f64::from(b.re), f64::from(b.im))).norm() / a.norm()
}

macro_rules! check_chain {
    ($chain:ident, $n:literal, $rng:expr, $worst:expr) => {{
        for case in 0..POSES_PER_CHAIN {
            let angles: [f64; $n] = core::array::from_fn(|_| $rng.range(-3.1, 3.1));
            let critical = $chain::new().critical_speed(&angles).unwrap();
            let mut rates = [0.0; $n];
            if case % 4 >= 1 {
                rates[0] = $rng.range(-0.5, 0.5) * critical;
            }
            if case % 4 >= 2 {
                for r in rates.iter_mut().skip(1) {
                    *r = $rng.range(-0.1, 0.1) * critical;
                }
            }
            let mut pose = Pose::new(angles, rates);
            if case % 4 == 3 {
                pose = pose.with_accelerations(core::array::from_fn(|_| {
                    $rng.range(-0.01, 0.01) * critical * critical
                }));
            }
            // Poses whose angles round to f32 make the same chain in both precisions.
            let single: Pose<$n, f32> = pose.cast();
            let pose: Pose<$n> = single.cast();
            let want: [Complex<f64>; MODES] = $chain::new().eigenvalues(&pose).unwrap();
            let got: [Complex<f32>; MODES] = $chain::new().eigenvalues(&single).unwrap();
            for (w, g) in want.iter().zip(&got) {
                let e = relative(*w, *g);
                assert!(e < 1e-5, "{} at {pose:?}: eigenvalue {w} vs {g} (f32)", stringify!($chain));
                $worst.frequency = $worst.frequency.max(e);
                $worst.frequencies += 1;
            }
            let Ok(static_response) = $chain::new().receptance(&pose, 0.0) else { continue };
            for _ in 0..8 {
                let w = $rng.range(0.05, 1.2) * want[MODES - 1].im;
                let distance = want.iter().map(|l| (w - l.im).abs() / l.im).fold(f64::INFINITY, f64::min);
                let (Ok(a), Ok(b)) =
                    ($chain::new().receptance(&pose, w), $chain::new().receptance(&single, w as f32))
                else {
                    continue;
                };
                let e = relative(a, b);
                if a.norm() < 1e-2 * static_response.norm() {
                    $worst.at_antiresonance = $worst.at_antiresonance.max(e);
                    continue;
                }
                for (k, bound) in [1e-1, 1e-2, 1e-3].into_iter().enumerate() {
                    if distance >= bound {
                        $worst.receptance[k] = $worst.receptance[k].max(e);
                        $worst.receptances[k] += 1;
                    }
                }
                let ratio = a.norm() / static_response.norm();
                if distance >= 0.1 && ratio >= 0.03 {
                    $worst.documented = $worst.documented.max(e);
                    assert!(
                        e < 1e-4,
                        "{} at {pose:?}, w = {w} ({distance:.1e} off): {a} vs {b}",
                        stringify!($chain)
                    );
                }
                if distance >= 1e-2 {
                    assert!(
                        e < 3e-4,
                        "{} at {pose:?}, w = {w} ({distance:.1e} off): {a} vs {b}",
                        stringify!($chain)
                    );
                }
            }
            // Mode shapes are normalised to a largest tip value of 1: their error is absolute.
            if let (Ok(a), Ok(b)) = ($chain::new().modes::<3>(&pose), $chain::new().modes::<3>(&single)) {
                for mode in 0..3 {
                    for link in 0..$n {
                        // Every link of these chains is at least 0.25 m long.
                        for s in [0.05, 0.15, 0.25] {
                            let at = transflex::Link(link).at(s);
                            let (u, v) = (a.shape(mode, at).unwrap(), b.shape(mode, at).unwrap());
                            let e = (u - Complex::new(f64::from(v.re), f64::from(v.im))).norm();
                            assert!(e < 2e-4, "{} mode {mode} at {at:?}: {u} vs {v}", stringify!($chain));
                            $worst.shape = $worst.shape.max(e);
                        }
                    }
                }
            }
            // Past the critical speed: the growth rates, as many and alike.
            let mut past = pose;
            past.rates[0] = 1.3 * critical * if pose.rates[0] < 0.0 { -1.0 } else { 1.0 };
            let past_single: Pose<$n, f32> = past.cast();
            let past: Pose<$n> = past_single.cast();
            let (mut a, mut b) = ([0.0f64; 8], [0.0f32; 8]);
            let na = $chain::new().growth_rates(&past, &mut a).unwrap();
            let nb = $chain::new().growth_rates(&past_single, &mut b).unwrap();
            assert_eq!(na, nb, "{} at {past:?}: {a:?} vs {b:?} (f32)", stringify!($chain));
            for (x, y) in a.iter().zip(&b).take(na) {
                let e = (x - f64::from(*y)).abs() / x.abs().max(1e-300);
                assert!(e < 1e-4, "{} at {past:?}: growth rate {x} vs {y} (f32)", stringify!($chain));
                $worst.growth = $worst.growth.max(e);
                $worst.growth_rates += 1;
            }
            if let (Ok(a), Ok(b)) = ($chain::new().steady_state(&pose), $chain::new().steady_state(&single)) {
                for (x, y) in a.root_forces().iter().zip(b.root_forces()) {
                    let e = (x - f64::from(y)).abs() / x.abs().max(1e-300);
                    assert!(e < 1e-4, "{}: root force {x} vs {y}", stringify!($chain));
                    $worst.steady = $worst.steady.max(e);
                }
            }
        }
    }};
}

#[test]
fn single_precision_agrees_with_double_as_documented() {
    let mut rng = rng::Rng(32);
    let rng = &mut rng;
    let mut worst = Worst::default();
    check_chain!(Fixed1, 1, rng, worst);
    check_chain!(Free1, 1, rng, worst);
    check_chain!(Fixed2, 2, rng, worst);
    check_chain!(Free2, 2, rng, worst);
    check_chain!(Fixed3, 3, rng, worst);
    check_chain!(Free3, 3, rng, worst);
    check_chain!(Fixed6, 6, rng, worst);
    eprintln!(
        "f32 vs f64: {} eigenvalues, worst {:.1e}; receptance {:.1e} at >= 10 % and >= 3 % of static; worst {:.1e} / {:.1e} / {:.1e} at >= 10 % / 1 % / 0.1 % from a natural frequency ({:?} values), {:.1e} below 1 % of the static response; mode shapes worst {:.1e} (absolute, normalised to 1); steady root forces worst {:.1e}; {} growth rates past the critical speed, worst {:.1e}",
        worst.frequencies,
        worst.frequency,
        worst.documented,
        worst.receptance[0],
        worst.receptance[1],
        worst.receptance[2],
        worst.receptances,
        worst.at_antiresonance,
        worst.shape,
        worst.steady,
        worst.growth_rates,
        worst.growth
    );
    figure("single_precision.eigenvalues.count", worst.frequencies);
    figure("single_precision.eigenvalues.worst", format!("{:.1e}", worst.frequency));
    figure("single_precision.receptance.documented", format!("{:.1e}", worst.documented));
    figure("single_precision.receptance.from_1_percent", format!("{:.1e}", worst.receptance[1]));
    figure("single_precision.receptance.from_0_1_percent", format!("{:.1e}", worst.receptance[2]));
    figure("single_precision.receptance.near_antiresonance", format!("{:.1e}", worst.at_antiresonance));
    figure("single_precision.mode_shapes.worst", format!("{:.1e}", worst.shape));
    figure("single_precision.root_forces.worst", format!("{:.1e}", worst.steady));
    figure("single_precision.growth_rates.count", worst.growth_rates);
    figure("single_precision.growth_rates.worst", format!("{:.1e}", worst.growth));
}

transflex::chain! {
    /// A rod whose axial stiffness (1e39 N) is beyond f32's range.
    pub struct Stiff {
        base: fixed,
        link(E = 1e39, rho = 2700.0, A = 1.0, l = 1.0),
    }
}

transflex::chain! {
    /// An arm whose first link's cross-section (1e-300 m²) leaves f32's range, and so its axial
    /// stiffness and its inertia.
    pub struct Thin {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-300, l = 1.0),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
    }
}

transflex::chain! {
    /// A rod of a modulus (1e-300 Pa) beyond f32's range.
    pub struct Soft {
        base: fixed,
        link(E = 1e-300, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

/// Chains whose constants leave f32's range build, and every f32 solver refuses them at run
/// time (`Error::NonFinite`), as docs/dsl.md promises.
#[test]
fn chains_of_tiny_constants_build_and_are_refused_in_f32() {
    let single: Pose<2, f32> = Pose::of([0.0, 1.0], [1.0, 0.0]);
    let refused = |r: Result<(), transflex::Error>| matches!(r, Err(transflex::Error::NonFinite { .. }));
    assert!(refused(Thin::<f32>::new().receptance(&single, 10.0).map(|_| ())));
    assert!(refused(Thin::<f32>::new().natural_frequencies::<2>(&single).map(|_| ())));
    assert!(refused(Thin::<f32>::new().steady_state(&single).map(|_| ())));
    assert!(refused(Thin::<f32>::new().critical_speed(&single.angles).map(|_| ())));
    assert!(refused(Thin::<f32>::new().link_receptance(&single, transflex::Link(0), 10.0).map(|_| ())));
    let rod: Pose<1, f32> = Pose::of([0.0], [0.0]);
    assert!(refused(Soft::<f32>::new().receptance(&rod, 1e-140).map(|_| ())));
    assert!(refused(
        Soft::<f32>::new()
            .simulation::<2>(&rod, transflex::Start::AtRest, transflex::Damping::none())
            .map(|_| ())
    ));
    // In f64 the soft rod is a rod: at rest its receptance is `tan(kl)/(EAk)`.
    let (w, c) = (1e-150, (1e-300f64 / 2700.0).sqrt());
    let k = w / c;
    let want = k.tan() / (1e-300 * 1e-4 * k);
    let got = Soft::new().receptance(&Pose::new([0.0], [0.0]), w).unwrap();
    assert!((got.re - want).abs() < 1e-9 * want.abs(), "{got} vs {want}");
}

#[test]
fn a_chain_beyond_f32s_range_is_solved_in_f64_and_refused_in_f32() {
    let alpha = Stiff::new().receptance(&Pose::new([0.0], [10.0]), 1e3).unwrap();
    assert!((alpha.re - 1e-39).abs() < 1e-6 * 1e-39, "{alpha}");
    let single: Pose<1, f32> = Pose::of([0.0], [10.0]);
    assert!(matches!(Stiff::new().receptance(&single, 1e3), Err(transflex::Error::NonFinite { .. })));
    assert!(matches!(
        Stiff::new().natural_frequencies::<2>(&single),
        Err(transflex::Error::NonFinite { .. })
    ));
}

/// What code generic over the scalar can do: call the solvers and print their results.
fn report<T: transflex::Real>(arm: &Fixed2<T>, pose: &Pose<2, T>) -> Result<String, transflex::Error> {
    let alpha = arm.receptance(pose, T::from_f64(3000.0))?;
    let w: [T; 3] = arm.natural_frequencies(pose)?;
    Ok(format!(
        "alpha = {alpha:e}, |alpha|^2 = {:e}, w = {:.1} {:.1} {:.1}",
        alpha.norm_sqr(),
        w[0],
        w[1],
        w[2]
    ))
}

#[test]
fn code_generic_over_the_scalar_runs_in_both() {
    let pose = Pose::new([0.2, 1.0], [100.0, 50.0]);
    let (double, single) =
        (report(&Fixed2::new(), &pose).unwrap(), report(&Fixed2::new(), &pose.cast::<f32>()).unwrap());
    // The frequencies, printed to 0.1 rad/s, agree.
    assert_eq!(double.split("w = ").nth(1), single.split("w = ").nth(1), "{double}\n{single}");
}
