//! Reproduces the seed paper: the rod fixed at the origin and the free rod (natural frequencies
//! beside the closed forms, mode shapes, dynamic flexibility at several rotation rates), the
//! two-link manipulator's derived equations, and the per-link dynamic flexibility of the two-
//! and three-link manipulators in the seed's (decoupled) model.
//!
//! `cargo run --release --example paper`; figures go to `target/paper/`.

#[path = "support/compare.rs"]
mod compare;
#[path = "support/figure.rs"]
mod figure;

use std::f64::consts::PI;
use std::path::PathBuf;

use figure::{Scale, Series, line_chart};
use transflex::{Error, Pose};

transflex::chain! {
    /// The seed's aluminium rod, pinned at the origin.
    pub struct FixedRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    /// The seed's rod, free to slide along its rotating guide.
    pub struct FreeRod {
        base: free,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    /// The seed's two-link manipulator.
    pub struct TwoLink {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
    }
}

transflex::chain! {
    /// A three-link arm: aluminium upper and fore links, a steel hand.
    pub struct ThreeLink {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = 0.002),
        link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7),
        link hand(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.3),
    }
}

const C: f64 = 5091.750772173155; // sqrt(70e9 / 2700), m/s

/// A dynamic flexibility at one excitation frequency, m/N.
type Flexibility = Result<transflex::Complex<f64>, Error>;
/// A labelled flexibility curve.
type Curve = (String, Box<dyn Fn(f64) -> Flexibility>);

/// `|alpha(w)|` on the frequency grid of the dynamic-flexibility figures (resonances skipped).
fn wide_points(f: &dyn Fn(f64) -> Flexibility) -> Vec<(f64, f64)> {
    grid(50.0, 50_000.0, 6000).into_iter().filter_map(|w| f(w).ok().map(|a| (w, a.norm()))).collect()
}

/// `n` points evenly spaced on `[lo, hi]`.
fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..=n).map(|i| lo + (hi - lo) * i as f64 / n as f64).collect()
}
const L: f64 = 1.0;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target").join("paper");
    std::fs::create_dir_all(&out)?;

    frequency_table(
        "Rod fixed at the origin",
        &[0.0, 10.0, 100.0, 1000.0],
        |pose, w| FixedRod::new().natural_frequencies(pose, w),
        |n, omega| ((C * (2 * n + 1) as f64 * PI / (2.0 * L)).powi(2) - omega * omega).sqrt(),
    )?;
    frequency_table(
        "Free rod",
        &[0.0, 10.0, 25.0, 50.0, 75.0, 100.0],
        |pose, w| FreeRod::new().natural_frequencies(pose, w),
        |n, omega| ((C * (n + 1) as f64 * PI / L).powi(2) - omega * omega).sqrt(),
    )?;
    let mut drift = [0.0; 1];
    for omega in [0.0, 10.0, 100.0] {
        FreeRod::new().growth_rates(&Pose::new([0.0], [omega]), &mut drift)?;
        println!(
            "free rod at Omega = {omega:>5} rad/s: drift mode, growth rate {:.6} 1/s (closed form {omega})",
            drift[0]
        );
    }

    println!("\n=== Two-link manipulator: derived equations ===\n{}", TwoLink::EQUATIONS);

    let mut written = Vec::new();
    // The seed's Fig. 5 and 6: the first three mode shapes (at rest; rotation leaves them unchanged).
    for (name, file, shape) in [
        (
            "fixed",
            "fig5_fixed_rod_modes.svg",
            &(|m, s| FixedRod::new().mode_shape(&Pose::at_rest(), m, 0, s))
                as &dyn Fn(usize, f64) -> Result<transflex::Complex<f64>, Error>,
        ),
        ("free", "fig6_free_rod_modes.svg", &|m, s| FreeRod::new().mode_shape(&Pose::at_rest(), m, 0, s)),
    ] {
        let mut series = Vec::new();
        for mode in 0..3 {
            let points = (0..=200).map(|i| {
                let s = L * i as f64 / 200.0;
                shape(mode, s).map(|u| (s, u.re))
            });
            series.push(Series {
                label: format!("mode {}", mode + 1),
                points: points.collect::<Result<_, _>>()?,
            });
        }
        let path = out.join(file);
        line_chart(
            &path,
            &format!("Rod {name} at the origin: first three axial modes"),
            "s, m",
            "U(s) / max|U|",
            Scale::Linear,
            &series,
        )?;
        written.push(path);
    }

    // The seed's Fig. 7 and 8: |dynamic flexibility| against excitation frequency, and details at
    // the first resonance, where the transportation effect is visible.
    let wide = grid(50.0, 50_000.0, 6000);
    let free_rates = [0.0, 10.0, 25.0, 50.0, 75.0, 100.0];
    let fixed_rates = [0.0, 10.0, 100.0, 1000.0];
    let free = |omega: f64| move |w: f64| FreeRod::new().receptance(&Pose::new([0.0], [omega]), w);
    let fixed = |omega: f64| move |w: f64| FixedRod::new().receptance(&Pose::new([0.0], [omega]), w);
    let at_rates = |rates: &[f64], solver: &dyn Fn(f64) -> Box<dyn Fn(f64) -> Flexibility>| -> Vec<Curve> {
        rates.iter().map(|&o| (format!("Omega = {o} rad/s"), solver(o))).collect()
    };
    let figures: Vec<(&str, String, Vec<f64>, Vec<Curve>)> = vec![
        (
            "fig7_free_rod_flexibility.svg",
            "Free rod: dynamic flexibility |alpha(w)|".into(),
            wide.clone(),
            at_rates(&free_rates, &|o| Box::new(free(o))),
        ),
        (
            "fig8_fixed_rod_flexibility.svg",
            "Rod fixed at the origin: dynamic flexibility |alpha(w)|".into(),
            wide.clone(),
            at_rates(&fixed_rates, &|o| Box::new(fixed(o))),
        ),
        (
            "fig7_detail_free_rod_first_resonance.svg",
            "Free rod: the first resonance moves down as the rate grows".into(),
            grid(15_980.0, 16_005.0, 4000),
            at_rates(&free_rates, &|o| Box::new(free(o))),
        ),
        (
            "fig8_detail_fixed_rod_first_resonance.svg",
            "Fixed rod: the first resonance moves down as the rate grows".into(),
            grid(7_900.0, 8_030.0, 4000),
            at_rates(&fixed_rates, &|o| Box::new(fixed(o))),
        ),
        (
            "two_link_flexibility.svg",
            "Two-link manipulator (decoupled), omega = (100, 50) rad/s".into(),
            wide.clone(),
            (0..TwoLink::LINKS)
                .map(|link| -> Curve {
                    let pose = Pose::new([0.0, PI / 2.0], [100.0, 50.0]);
                    (
                        format!("link {}", link + 1),
                        Box::new(move |w| TwoLink::new().link_receptance(link, &pose, w)),
                    )
                })
                .collect(),
        ),
        (
            "three_link_flexibility.svg",
            "Three-link manipulator (decoupled), omega = (100, 50, -30) rad/s".into(),
            wide,
            [("upper", ThreeLink::UPPER), ("fore", ThreeLink::FORE), ("hand", ThreeLink::HAND)]
                .into_iter()
                .map(|(name, link)| -> Curve {
                    let pose = Pose::new([0.0, PI / 3.0, -PI / 4.0], [100.0, 50.0, -30.0]);
                    (
                        format!("link {} ({name})", link + 1),
                        Box::new(move |w| ThreeLink::new().link_receptance(link, &pose, w)),
                    )
                })
                .collect(),
        ),
    ];
    for (file, title, ws, curves) in figures {
        let series: Vec<Series> = curves
            .iter()
            .map(|(label, f)| Series {
                label: label.clone(),
                // Resonances themselves (undamped, exactly singular) are skipped, not plotted.
                points: ws.iter().filter_map(|&w| f(w).ok().map(|a| (w, a.norm()))).collect(),
            })
            .collect();
        let path = out.join(file);
        line_chart(&path, &title, "excitation frequency w, rad/s", "|alpha|, m/N", Scale::Log, &series)?;
        written.push(path);
    }

    // Beyond the seed: the coupled chain, where joints transmit motion and force.
    println!("\n=== Two-link manipulator, coupled chain against the seed's decoupled link 2 ===");
    compare::elbow_table(
        &|p, w| TwoLink::new().receptance(p, w),
        &|p, w| TwoLink::new().link_receptance(1, p, w),
        &[0.0, 60.0, 90.0],
        &[0.0, 100.0],
        &[2000.0],
    )?;
    let pose = Pose::new([0.0, PI / 3.0], [100.0, 50.0]);
    let series: Vec<Series> = [
        (
            "coupled chain, tip along e2",
            &(|w| TwoLink::new().receptance(&pose, w)) as &dyn Fn(f64) -> Flexibility,
        ),
        ("decoupled link 2", &|w| TwoLink::new().link_receptance(1, &pose, w)),
    ]
    .iter()
    .map(|(label, f)| Series { label: label.to_string(), points: wide_points(f) })
    .collect();
    let path = out.join("two_link_coupled_vs_decoupled.svg");
    line_chart(
        &path,
        "Two-link arm, elbow 60 deg, omega = (100, 50) rad/s",
        "excitation frequency w, rad/s",
        "|alpha|, m/N",
        Scale::Log,
        &series,
    )?;
    written.push(path);

    println!("\nFigures written to {}:", out.display());
    for p in written {
        println!("  {}", p.display());
    }
    Ok(())
}

/// Prints the first three natural frequencies at each rate beside the closed form.
fn frequency_table(
    title: &str,
    rates: &[f64],
    solve: impl Fn(&Pose<1>, &mut [f64]) -> Result<usize, Error>,
    closed_form: impl Fn(usize, f64) -> f64,
) -> Result<(), Error> {
    println!("\n=== {title}: natural frequencies, rad/s ===");
    println!(
        "{:>10} | {:>12} {:>12} {:>12} | {:>12} {:>12} {:>12} | {:>9}",
        "Omega", "w1", "w2", "w3", "w1 exact", "w2 exact", "w3 exact", "max rel"
    );
    for &omega in rates {
        let mut w = [0.0; 3];
        solve(&Pose::new([0.0], [omega]), &mut w)?;
        let exact: Vec<f64> = (0..3).map(|n| closed_form(n, omega)).collect();
        let err = w.iter().zip(&exact).map(|(a, b)| (a - b).abs() / b).fold(0.0, f64::max);
        println!(
            "{omega:>10.1} | {:>12.2} {:>12.2} {:>12.2} | {:>12.2} {:>12.2} {:>12.2} | {err:>9.1e}",
            w[0], w[1], w[2], exact[0], exact[1], exact[2]
        );
    }
    Ok(())
}
