#![allow(
    mixed_script_confusables,
    reason = "the one test of the alias `ρ` (which every other declaration spells `rho`)"
)]

//! Single-link solvers against the closed forms of the model (MODEL section 5), to 1e-9 relative.

#[path = "../examples/support/chains.rs"]
mod chains;
#[path = "support/figures.rs"]
mod figures;
#[path = "support/steady.rs"]
mod steady;

use figures::figure;

use chains::FixedRod;
use transflex::{Complex, Error, Link, Pose};

transflex::chain! {
    /// The paper's rod, free to slide along its guide; its density spelled with the alias `ρ`,
    /// whose closed forms below show it read as `rho`.
    pub struct FreeRod {
        base: free,
        link(E = 70e9, ρ = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    /// A damped steel rod of another length, to exercise every parameter.
    pub struct DampedFixed {
        base: fixed,
        link(E = 210e9, rho = 7850.0, A = 2.0 * 1e-5, l = 0.35, eta = 0.02),
    }
}

transflex::chain! {
    pub struct DampedFree {
        base: free,
        link(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.35, eta = 0.002),
    }
}

const E: f64 = 70e9;
const RHO: f64 = 2700.0;
const A: f64 = 1e-4;
const L: f64 = 1.0;
const TOL: f64 = 1e-9;

fn c() -> f64 {
    (E / RHO).sqrt()
}

/// `k = sqrt((w^2 + Omega^2) rho / E*)`, complex.
fn k(w: f64, omega: f64, e: f64, rho: f64, eta: f64) -> Complex<f64> {
    let e_star = Complex::new(e, e * eta);
    (Complex::new((w * w + omega * omega) * rho, 0.0) / e_star).sqrt()
}

fn fixed_closed_form(w: f64, omega: f64, e: f64, rho: f64, a: f64, l: f64, eta: f64) -> Complex<f64> {
    let k = k(w, omega, e, rho, eta);
    // sin / cos rather than `tan`: num-complex's tan(x) = sin 2x / (cos 2x + cosh 2y) cancels
    // near the poles.
    (k * l).sin() / ((k * l).cos() * Complex::new(e, e * eta) * a * k)
}

fn free_closed_form(w: f64, omega: f64, e: f64, rho: f64, a: f64, l: f64, eta: f64) -> Complex<f64> {
    let k = k(w, omega, e, rho, eta);
    -(k * l).cos() / ((k * l).sin() * Complex::new(e, e * eta) * a * k)
}

fn rel(a: Complex<f64>, b: Complex<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

/// Excitation frequencies spread over the first ten modes, none within 1e-6 of a resonance.
fn frequencies() -> impl Iterator<Item = f64> {
    (0..400).map(|i| 17.0 + 251.3 * i as f64)
}

#[test]
fn fixed_rod_receptance_matches_tan_kl_over_eak() {
    let rod = FixedRod::new();
    let mut worst = 0.0f64;
    for omega in [0.0, 10.0, 100.0, 1000.0, 5000.0] {
        for w in frequencies() {
            let got = rod.receptance(&Pose::new([0.3], [omega]), w).unwrap();
            let want = fixed_closed_form(w, omega, E, RHO, A, L, 0.0);
            worst = worst.max(rel(got, want));
        }
    }
    eprintln!("fixed rod receptance: worst relative error {worst:.1e} (2000 points)");
    figure("closed_forms.fixed_rod_receptance.worst", format!("{worst:.1e}"));
    assert!(worst < TOL, "worst relative error {worst:e}");
}

#[test]
fn free_rod_receptance_matches_minus_cot_kl_over_eak() {
    let rod = FreeRod::new();
    let mut worst = 0.0f64;
    for omega in [0.0, 10.0, 25.0, 50.0, 75.0, 100.0, 2000.0] {
        for w in frequencies() {
            let got = rod.receptance(&Pose::new([0.0], [omega]), w).unwrap();
            let want = free_closed_form(w, omega, E, RHO, A, L, 0.0);
            worst = worst.max(rel(got, want));
        }
    }
    eprintln!("free rod receptance: worst relative error {worst:.1e} (2800 points)");
    figure("closed_forms.free_rod_receptance.worst", format!("{worst:.1e}"));
    assert!(worst < TOL, "worst relative error {worst:e}");
}

#[test]
fn damped_receptance_uses_the_complex_modulus() {
    let (e, rho, a, l) = (210e9, 7850.0, 2e-5, 0.35);
    let mut worst = 0.0f64;
    for omega in [0.0, 300.0, 3000.0] {
        for w in frequencies().map(|w| w * 2.7) {
            let pose = Pose::new([1.0], [omega]);
            let got = DampedFixed::new().receptance(&pose, w).unwrap();
            worst = worst.max(rel(got, fixed_closed_form(w, omega, e, rho, a, l, 0.02)));
            let got = DampedFree::new().receptance(&pose, w).unwrap();
            worst = worst.max(rel(got, free_closed_form(w, omega, e, rho, a, l, 0.002)));
        }
    }
    eprintln!("damped receptance (both bases): worst relative error {worst:.1e} (2400 points)");
    figure("closed_forms.damped_receptance.worst", format!("{worst:.1e}"));
    assert!(worst < TOL, "worst relative error {worst:e}");
    // Damping makes the response finite and lossy exactly at the undamped resonance.
    let w1 = (210e9f64 / 7850.0).sqrt() * std::f64::consts::PI / (2.0 * l);
    let at = DampedFixed::new().receptance(&Pose::at_rest(), w1).unwrap();
    assert!(at.im < 0.0 && at.norm().is_finite());
}

#[test]
fn the_papers_tabulated_frequencies() {
    let w: [f64; 3] = FixedRod::new().natural_frequencies(&Pose::at_rest()).unwrap();
    for (got, want) in w.iter().zip([7998.10, 23994.31, 39990.52]) {
        assert!((got - want).abs() < 0.006, "{got} vs {want}");
    }
    let w: [f64; 3] = FixedRod::new().natural_frequencies(&Pose::new([0.0], [1000.0])).unwrap();
    for (got, want) in w.iter().zip([7935.34, 23973.46, 39978.01]) {
        assert!((got - want).abs() < 0.006, "{got} vs {want}");
    }
    let w: [f64; 3] = FreeRod::new().natural_frequencies(&Pose::at_rest()).unwrap();
    for (got, want) in w.iter().zip([15996.21, 31992.41, 47988.62]) {
        assert!((got - want).abs() < 0.006, "{got} vs {want}");
    }
}

#[test]
fn first_ten_frequencies_match_the_closed_forms() {
    let pi = std::f64::consts::PI;
    let mut worst = 0.0f64;
    for omega in [0.0, 10.0, 100.0, 1000.0, 7000.0] {
        let pose = Pose::new([0.0], [omega]);
        let w: [f64; 10] = FixedRod::new().natural_frequencies(&pose).unwrap();
        for (n, got) in w.iter().enumerate() {
            let want = ((c() * (2 * n + 1) as f64 * pi / (2.0 * L)).powi(2) - omega * omega).sqrt();
            worst = worst.max((got - want).abs() / want);
            assert!((got - want).abs() / want < TOL, "fixed, Omega {omega}, n {n}: {got} vs {want}");
        }
        let w: [f64; 10] = FreeRod::new().natural_frequencies(&pose).unwrap();
        for (n, got) in w.iter().enumerate() {
            let want = ((c() * (n + 1) as f64 * pi / L).powi(2) - omega * omega).sqrt();
            worst = worst.max((got - want).abs() / want);
            assert!((got - want).abs() / want < TOL, "free, Omega {omega}, n {n}: {got} vs {want}");
        }
    }
    eprintln!("first ten frequencies, both bases, five rates: worst relative error {worst:.1e}");
    figure("closed_forms.first_ten_frequencies.worst", format!("{worst:.1e}"));
}

#[test]
fn past_the_critical_speed_the_first_mode_becomes_a_growth_rate() {
    let pi = std::f64::consts::PI;
    let critical = pi * c() / (2.0 * L);
    let omega = 1.5 * critical;
    let pose = Pose::new([0.0], [omega]);
    let mut rates = [0.0; 4];
    assert_eq!(FixedRod::new().growth_rates(&pose, &mut rates), Ok(1));
    let want = (omega * omega - critical * critical).sqrt();
    assert!((rates[0] - want).abs() / want < TOL, "{} vs {want}", rates[0]);
    // Every other solver refuses the unstable frozen pose, naming the critical speed.
    let refused = |e: Result<(), Error>| match e {
        Err(Error::PastCriticalSpeed { rate, critical: at, .. }) => {
            assert!(
                (rate - omega).abs() < 1e-12 * omega && (at - critical).abs() < TOL * critical,
                "{rate} {at}"
            )
        }
        other => panic!("{other:?}"),
    };
    let rod = FixedRod::new();
    refused(rod.receptance(&pose, 100.0).map(drop));
    refused(rod.natural_frequencies::<2>(&pose).map(drop));
    refused(rod.eigenvalues::<2>(&pose).map(drop));
    refused(rod.modes::<2>(&pose).map(drop));
    refused(rod.mode_shape(&pose, 0, Link(0).at(0.5)).map(drop));
    refused(rod.steady_state(&pose).map(drop));
    refused(rod.link_receptance(&pose, Link(0), 100.0).map(drop));
    refused(rod.link_natural_frequencies::<2>(&pose, Link(0)).map(drop));
    refused(rod.link_steady_state(&pose, Link(0)).map(drop));
    assert!((rod.critical_speed(&[0.3]).unwrap() - critical).abs() < TOL * critical);
    // At and next to it every solver says the same: the first mode is reported (not dropped)
    // while its frequency is above the neutral threshold, and refused with it.
    let solvers_critical = rod.critical_speed(&[0.0]).unwrap();
    for f in [1.0 - 1e-9, 1.0 - 1e-12, 1.0 - 1e-13, 1.0, 1.0 + 1e-13] {
        let pose = Pose::new([0.0], [f * solvers_critical]);
        let w = rod.natural_frequencies::<2>(&pose);
        let (r, st) = (rod.receptance(&pose, 100.0).err(), rod.steady_state(&pose).err());
        assert_eq!((w.is_err(), r.is_some(), st.is_some()), (w.is_err(), w.is_err(), w.is_err()), "{f}");
        if let Ok(w) = w {
            assert!(w[0] < 1e-3 * critical, "{f}: the first mode was dropped: {w:?}");
        }
        if f <= 1.0 - 1e-9 || f >= 1.0 {
            assert_eq!(w.is_err(), f >= 1.0, "{f}: {w:?}");
        }
    }
    // Below it there is none.
    assert_eq!(FixedRod::new().growth_rates(&Pose::new([0.0], [0.99 * critical]), &mut rates), Ok(0));
}

#[test]
fn the_free_rods_drift_mode_grows_at_the_rotation_rate() {
    let mut rates = [0.0; 2];
    for omega in [10.0, 25.0, 100.0, 4000.0] {
        assert_eq!(FreeRod::new().growth_rates(&Pose::new([0.0], [omega]), &mut rates), Ok(1));
        assert!((rates[0] - omega).abs() / omega < 1e-7, "{} vs {omega}", rates[0]);
    }
    // At rest the drift is the paper's straight-line mode: zero rate, not a frequency.
    assert_eq!(FreeRod::new().growth_rates(&Pose::at_rest(), &mut rates), Ok(1));
    assert!(rates[0].abs() < 1e-3);
    assert_eq!(FixedRod::new().growth_rates(&Pose::at_rest(), &mut rates), Ok(0));
}

#[test]
fn mode_shapes_are_the_closed_forms_normalised() {
    let pi = std::f64::consts::PI;
    let mut worst = 0.0f64;
    for omega in [0.0, 1000.0] {
        let pose = Pose::new([0.0], [omega]);
        for mode in 0..5 {
            for i in 0..=40 {
                let s = L * i as f64 / 40.0;
                let fixed = FixedRod::new().mode_shape(&pose, mode, Link(0).at(s)).unwrap();
                // sin((2n + 1) pi s / 2l) has tip value (-1)^n: flipped to make it >= 0.
                let want = ((2 * mode + 1) as f64 * pi * s / (2.0 * L)).sin()
                    * if mode % 2 == 0 { 1.0 } else { -1.0 };
                worst = worst.max((fixed.re - want).abs());
                assert!(
                    (fixed.re - want).abs() < 1e-9 && fixed.im == 0.0,
                    "fixed mode {mode} s {s}: {fixed} vs {want}"
                );
                let free = FreeRod::new().mode_shape(&pose, mode, Link(0).at(s)).unwrap();
                let n = (mode + 1) as f64;
                let sign = if (mode + 1) % 2 == 0 { 1.0 } else { -1.0 }; // cos(n pi) >= 0 at the tip
                let want = sign * (n * pi * s / L).cos();
                worst = worst.max((free.re - want).abs());
                assert!((free.re - want).abs() < 1e-9, "free mode {mode} s {s}: {} vs {want}", free.re);
            }
        }
    }
    eprintln!("mode shapes 1-5, both bases: worst absolute error {worst:.1e} (U(l) = 1 = max |U|)");
    figure("closed_forms.mode_shapes.worst", format!("{worst:.1e}"));
    // Computed once, evaluated anywhere: the same values as the one-shot calls.
    let pose = Pose::new([0.0], [1000.0]);
    let modes = FixedRod::new().modes::<5>(&pose).unwrap();
    let frequencies: [f64; 5] = FixedRod::new().natural_frequencies(&pose).unwrap();
    assert_eq!(modes.frequencies(), frequencies);
    for mode in 0..5 {
        let at = Link(0).at(0.37);
        let (once, one_shot) =
            (modes.shape(mode, at).unwrap(), FixedRod::new().mode_shape(&pose, mode, at).unwrap());
        assert!((once - one_shot).norm() < 1e-13, "{once} vs {one_shot}");
    }
    assert!(matches!(modes.shape(5, Link(0).at(0.1)), Err(Error::ModeOutOfRange { mode: 5, max: 4 })));
}

#[test]
fn steady_state_matches_the_closed_form_at_every_rate_and_diverges_at_the_critical_speed() {
    let (mut worst_force, mut worst_u, mut worst_stress) = (0.0f64, 0.0f64, 0.0f64);
    // Down to 0.01 rad/s, where a particular solution -g s / z would cancel with the
    // homogeneous part (relative error 1e-4 there): 1e-12 at every rate.
    for omega in [0.01, 0.1, 1.0, 10.0, 100.0, 1000.0, 5000.0, 7900.0] {
        let beta = omega / c();
        let pose = Pose::new([0.0], [omega]);
        let chain = FixedRod::new().steady_state(&pose).unwrap();
        let rod = FixedRod::new().link_steady_state(&pose, Link(0)).unwrap();
        let force = E * A * steady::root_strain(beta, L);
        for got in [chain.root_forces()[0], rod.root_force()] {
            worst_force = worst_force.max((got - force).abs() / force);
        }
        for got in [chain.tip_displacements()[0], rod.tip_displacement()] {
            let want = steady::displacement(beta, L, L);
            worst_u = worst_u.max((got - want).abs() / want);
        }
        for i in 1..=10 {
            let s = L * i as f64 / 10.0;
            let u = steady::displacement(beta, L, s);
            // The chain-level and the decoupled solver, both against the closed form.
            for got in [chain.displacement(Link(0).at(s)).unwrap(), rod.displacement(s).unwrap()] {
                worst_u = worst_u.max((got - u).abs() / u.abs());
            }
            // The stress N / A from the declared area, against E u'(s) (relative to its root value:
            // it vanishes at the tip).
            let stress = E * steady::strain(beta, L, s);
            for got in [chain.axial_stress(Link(0).at(s)).unwrap(), rod.axial_stress(s).unwrap()] {
                worst_stress = worst_stress.max((got - stress).abs() / (E * steady::root_strain(beta, L)));
            }
        }
        assert!(chain.axial_force(Link(0).at(L)).unwrap().abs() < 1e-9 * force);
        assert!(rod.axial_force(L).unwrap().abs() < 1e-9 * force);
    }
    eprintln!(
        "steady state, 0.01 to 7900 rad/s: root force worst relative error {worst_force:.1e}, displacement {worst_u:.1e}, axial stress {worst_stress:.1e} (of the root stress)"
    );
    figure("closed_forms.steady_state.root_force.worst", format!("{worst_force:.1e}"));
    figure("closed_forms.steady_state.displacement.worst", format!("{worst_u:.1e}"));
    figure("closed_forms.steady_state.axial_stress.worst", format!("{worst_stress:.1e}"));
    assert!(
        worst_force < 1e-12 && worst_u < 1e-12 && worst_stress < 1e-12,
        "{worst_force:e} {worst_u:e} {worst_stress:e}"
    );
    let critical = std::f64::consts::PI * c() / (2.0 * L);
    assert!(matches!(
        FixedRod::new().steady_state(&Pose::new([0.0], [1.01 * critical])),
        Err(Error::PastCriticalSpeed { .. })
    ));
    assert_eq!(
        FreeRod::new().steady_state(&Pose::new([0.0], [5.0])),
        Err(Error::FreeBaseDrift { link: 0, rate: 5.0 })
    );
    // A free rod's critical speed is where its first elastic mode diverges, pi c / l; it drifts
    // (a rigid mode) at any rate below that, which is why its steady state is refused.
    let free_critical = FreeRod::new().critical_speed(&[0.0]).unwrap();
    assert!((free_critical - 2.0 * critical).abs() < TOL * free_critical, "{free_critical}");
    match FreeRod::new().receptance(&Pose::new([0.0], [1.01 * free_critical]), 100.0) {
        Err(Error::PastCriticalSpeed { critical: named, .. }) => assert_eq!(named, free_critical),
        other => panic!("{other:?}"),
    }
    let rest = FreeRod::new().steady_state(&Pose::at_rest()).unwrap();
    assert_eq!((rest.tip_displacements()[0], rest.root_forces()[0]), (0.0, 0.0));
    // What Debug shows is what the user can read.
    assert_eq!(format!("{:?}", FixedRod::<f64>::new()), "FixedRod");
    let shown = format!("{:?}", FixedRod::new().steady_state(&Pose::new([0.0], [100.0])).unwrap());
    assert!(
        shown.starts_with("SteadyState { tip_displacements: [") && shown.contains("root_forces"),
        "{shown}"
    );
}

#[test]
fn bad_input_is_an_error_that_says_what_was_wrong() {
    let rod = FixedRod::new();
    let ok = Pose::new([0.0], [10.0]);
    assert_eq!(rod.receptance(&ok, -1.0), Err(Error::NegativeFrequency { w: -1.0 }));
    assert!(matches!(rod.receptance(&ok, f64::NAN), Err(Error::NonFinite { what: "w" })));
    assert!(matches!(rod.receptance(&Pose::new([f64::INFINITY], [0.0]), 1.0), Err(Error::NonFinite { .. })));
    assert!(matches!(rod.mode_shape(&ok, 0, Link(0).at(1.5)), Err(Error::PositionOutsideLink { .. })));
    assert!(matches!(
        rod.mode_shape(&ok, 0, Link(1).at(0.5)),
        Err(Error::LinkOutOfRange { link: 1, links: 1 })
    ));
    assert!(matches!(
        rod.mode_shape(&ok, usize::MAX, Link(0).at(0.5)),
        Err(Error::ModeOutOfRange { mode: usize::MAX, max }) if max == transflex::MAX_MODES - 1
    ));
    assert!(matches!(
        rod.link_receptance(&ok, Link(3), 1.0),
        Err(Error::LinkOutOfRange { link: 3, links: 1 })
    ));
    // Exactly at a computed resonance of the undamped rod.
    let w: [f64; 2] = rod.natural_frequencies(&ok).unwrap();
    for wn in w {
        let e = rod.receptance(&ok, wn).unwrap_err();
        assert!(matches!(e, Error::AtResonance { .. }), "{e}");
        assert!(e.to_string().contains("resonance"));
    }
    let text = Error::PositionOutsideLink { s: 1.5, length: 1.0 }.to_string();
    assert!(text.contains("1.5") && text.contains("outside"), "{text}");
}

/// `ρ` makes rustc warn `mixed_script_confusables` in a crate that declares it: every declaration
/// of the project's examples, tests and documents spells the density `rho`, but this file's
/// `FreeRod` (the alias's test) and the duplicate-key diagnostic's test (which names the alias).
#[test]
fn declarations_spell_the_density_rho() {
    fn files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
        for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let path = entry.path();
            if path.is_dir() {
                if !path.ends_with("target") && !path.ends_with(".git") {
                    files(&path, out);
                }
            } else if path.extension().is_some_and(|e| e == "rs" || e == "md") {
                out.push(path);
            }
        }
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut all = vec![root.join("README.md")];
    for dir in ["docs", "examples", "tests", "benches", "src", "macros", "runtime"] {
        files(&root.join(dir), &mut all);
    }
    let allowed = [root.join("tests/closed_forms.rs"), root.join("tests/ui/duplicate_key.rs")];
    let mut found = Vec::new();
    for path in all.iter().filter(|file| !allowed.contains(file)) {
        let text = std::fs::read_to_string(path).unwrap_or_default();
        for (n, line) in text.lines().enumerate() {
            // A declared value runs to the next `,` or `)` without a space (`ρ = 2700.0,`); a
            // quantity in prose has its unit after one (`ρ = 2700 kg/m³`).
            for (at, _) in line.match_indices("ρ = ") {
                let value = &line[at + "ρ = ".len()..];
                let end = value.find([',', ')']).unwrap_or(value.len());
                if end > 0 && !value[..end].contains(' ') {
                    found.push(format!("{}:{}: {}", path.display(), n + 1, line.trim()));
                }
            }
        }
    }
    assert!(all.len() > 50, "{} files", all.len());
    assert!(found.is_empty(), "declarations spelling the density `ρ`:\n{}", found.join("\n"));
}
