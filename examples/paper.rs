//! Reproduces the paper: the rod fixed at the origin and the free rod (natural frequencies
//! beside the closed forms, mode shapes, dynamic flexibility at several rotation rates), the
//! two-link manipulator's derived equations, and the per-link dynamic flexibility of the two-
//! and three-link manipulators in the paper's (decoupled) model; then the two-link arm in motion
//! (residual vibration after cycloidal moves, and the moves shaped; examples/motion.rs draws it).
//!
//! `cargo run --release --example paper`; figures go to `target/paper/`.

#[path = "support/chains.rs"]
mod chains;
#[path = "support/compare.rs"]
mod compare;
#[path = "support/figure.rs"]
mod figure;
#[path = "support/moves.rs"]
mod moves;
#[path = "support/sample.rs"]
mod sample;

use std::f64::consts::PI;
use std::path::PathBuf;

use chains::{FixedRod, FreeRod, ThreeLink, TwoLink};
use figure::{Panel, Scale, Series, figure, line_chart};
use transflex::{Error, Link, Pose};

const C: f64 = 5091.750772173155; // sqrt(70e9 / 2700), m/s

/// A dynamic flexibility at one excitation frequency, m/N.
type Flexibility = Result<transflex::Complex<f64>, Error>;
/// A flexibility against the excitation frequency.
type Receptance = Box<dyn Fn(f64) -> Flexibility>;
/// A labelled flexibility curve with its natural frequencies.
type Curve = (String, Receptance, Vec<f64>);

/// The excitation frequencies of the dynamic-flexibility figures, rad/s.
const W_LO: f64 = 50.0;
const W_HI: f64 = 50_000.0;
/// The y range of the undamped dynamic-flexibility figures, m/N.
const CLIP: (f64, f64) = (1e-11, 1e-4);

fn clip_note() -> String {
    "An undamped receptance is infinite at a resonance and zero at an antiresonance: the curves \
     are sampled densely about each (relative distances 10⁻¹ to 10⁻¹¹) and clipped to the drawn \
     range 10⁻¹¹ … 10⁻⁴ m/N, so those peaks and dips run off the plot."
        .into()
}

const L: f64 = 1.0;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target").join("paper");
    std::fs::create_dir_all(&out)?;

    frequency_table(
        "Rod fixed at the origin",
        &[0.0, 10.0, 100.0, 1000.0],
        |pose| FixedRod::new().natural_frequencies(pose),
        |n, omega| ((C * (2 * n + 1) as f64 * PI / (2.0 * L)).powi(2) - omega * omega).sqrt(),
    )?;
    frequency_table(
        "Free rod",
        &[0.0, 10.0, 25.0, 50.0, 75.0, 100.0],
        |pose| FreeRod::new().natural_frequencies(pose),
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
    let rod = "Rod: E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l = 1 m, η = 0 (undamped), \
               c = √(E/ρ) = 5092 m/s; Ω is the absolute rotation rate of the rod.";
    // The paper's Fig. 5 and 6: the first three mode shapes (at rest; rotation leaves them unchanged).
    for (name, file, shape) in [
        ("fixed", "fig5_fixed_rod_modes.svg", FixedRod::new().modes::<3>(&Pose::at_rest())?),
        ("free", "fig6_free_rod_modes.svg", FreeRod::new().modes::<3>(&Pose::at_rest())?),
    ] {
        let mut series = Vec::new();
        for mode in 0..3 {
            let points = (0..=400).map(|i| {
                let s = L * i as f64 / 400.0;
                shape.shape(mode, Link(0).at(s)).map(|u| (s, u.re))
            });
            series.push(Series::new(format!("mode {}", mode + 1), points.collect::<Result<_, _>>()?));
        }
        let path = out.join(file);
        line_chart(
            &path,
            &format!("Rod {name} at the origin: the first three axial mode shapes U(s)"),
            &[
                rod.into(),
                "Drawn at rest (Ω = 0); rotation lowers the natural frequencies but leaves the shapes \
                 unchanged. Each shape is normalised to its tip value, U(l) = 1, which is max |U|."
                    .into(),
            ],
            "position along the rod s, m",
            "U(s) / max |U|",
            Scale::Linear,
            series,
        )?;
        written.push(path);
    }

    // The paper's Fig. 7 and 8: |dynamic flexibility| against excitation frequency, with the relative
    // change that rotation makes (the curves themselves coincide to the line width), and details
    // at the first resonance, where the transportation effect is visible.
    let free_rates = [0.0, 10.0, 25.0, 50.0, 75.0, 100.0];
    let fixed_rates = [0.0, 10.0, 100.0, 1000.0];
    let free = |omega: f64| move |w: f64| FreeRod::new().receptance(&Pose::new([0.0], [omega]), w);
    let fixed = |omega: f64| move |w: f64| FixedRod::new().receptance(&Pose::new([0.0], [omega]), w);
    let free_modes = |omega: f64| modes(FreeRod::new().natural_frequencies(&Pose::new([0.0], [omega])));
    let fixed_modes = |omega: f64| modes(FixedRod::new().natural_frequencies(&Pose::new([0.0], [omega])));
    let path = out.join("fig7_free_rod_flexibility.svg");
    rate_family(
        &path,
        "Free rod turning at the absolute rate Ω: tip dynamic flexibility |α(w)|",
        &[rod.into(), "Base free to slide along the rotating guide; harmonic axial force at the tip.".into()],
        &free_rates,
        &|o| Box::new(free(o)),
        &|o| free_modes(o),
    )?;
    written.push(path);
    let path = out.join("fig8_fixed_rod_flexibility.svg");
    rate_family(
        &path,
        "Rod fixed at the origin, turning at the absolute rate Ω: tip dynamic flexibility |α(w)|",
        &[rod.into(), "Base pinned at the rotation axis; harmonic axial force at the tip.".into()],
        &fixed_rates,
        &|o| Box::new(fixed(o)),
        &|o| fixed_modes(o),
    )?;
    written.push(path);
    let path = out.join("fig7_detail_free_rod_first_resonance.svg");
    first_resonance(
        &path,
        "Free rod: the first resonance w₁ moves down as the absolute rate Ω grows",
        rod,
        &free_rates,
        &|o| Box::new(free(o)),
        &|o| free_modes(o),
        &[((-0.45, 0.1), (1e-3, 1e1))],
    )?;
    written.push(path);
    let path = out.join("fig8_detail_fixed_rod_first_resonance.svg");
    first_resonance(
        &path,
        "Fixed rod: the first resonance w₁ moves down as the absolute rate Ω grows",
        rod,
        &fixed_rates,
        &|o| Box::new(fixed(o)),
        &|o| fixed_modes(o),
        &[((-75.0, 10.0), (1e-6, 1e-2)), ((-0.8, 0.1), (1e-4, 1e0))],
    )?;
    written.push(path);

    let two_links = "Links 1 and 2: E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l₁ = 1 m, l₂ = 0.6 m, \
                     η = 0 (undamped).";
    let pose = Pose::new([0.0, PI / 2.0], [100.0, 50.0]);
    let path = out.join("two_link_flexibility.svg");
    flexibility_figure(
        &path,
        "Two-link manipulator, decoupled model: tip flexibility of each link, joint rates ω₁ = 100, \
         ω₂ = 50 rad/s",
        &[
            two_links.into(),
            "Pose: φ₁ = 0, φ₂ = 90°; joint rates ω₁ = 100 rad/s, ω₂ = 50 rad/s, so the links turn at \
             the absolute rates Ω₁ = 100 rad/s and Ω₂ = 150 rad/s. Each link is a rod of its own, \
             link 1 fixed at the origin, link 2 fixed at the elbow; axial force at the link's tip."
                .into(),
        ],
        (0..TwoLink::LINKS)
            .map(|link| -> Curve {
                (
                    format!("link {}", link + 1),
                    Box::new(move |w| TwoLink::new().link_receptance(&pose, Link(link), w)),
                    modes(TwoLink::new().link_natural_frequencies(&pose, Link(link))),
                )
            })
            .collect(),
    )?;
    written.push(path);

    let three_links = "Links: upper E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l = 1 m, η = 0.002; \
                       fore E = 70 GPa, ρ = 2700 kg/m³, A = 6·10⁻⁵ m², l = 0.7 m, η = 0; \
                       hand (steel) E = 210 GPa, ρ = 7850 kg/m³, A = 2·10⁻⁵ m², l = 0.3 m, η = 0.";
    let pose = Pose::new([0.0, PI / 3.0, -PI / 4.0], [100.0, 50.0, -30.0]);
    let path = out.join("three_link_flexibility.svg");
    flexibility_figure(
        &path,
        "Three-link manipulator, decoupled model: tip flexibility of each link, joint rates \
         ω = (100, 50, −30) rad/s",
        &[
            three_links.into(),
            "Pose: φ = (0, 60°, −45°); joint rates ω₁ = 100, ω₂ = 50, ω₃ = −30 rad/s, so the links turn \
             at the absolute rates Ω = (100, 150, 120) rad/s. The upper link is damped: its peaks \
             are drawn at their true height."
                .into(),
        ],
        [("upper", ThreeLink::UPPER), ("fore", ThreeLink::FORE), ("hand", ThreeLink::HAND)]
            .into_iter()
            .map(|(name, link)| -> Curve {
                (
                    format!("link {} ({name})", link.index() + 1),
                    Box::new(move |w| ThreeLink::new().link_receptance(&pose, link, w)),
                    modes(ThreeLink::new().link_natural_frequencies(&pose, link)),
                )
            })
            .collect(),
    )?;
    written.push(path);

    // Beyond the paper: the coupled chain, where joints transmit motion and force.
    println!("\n=== Two-link manipulator, coupled chain against the paper's decoupled link 2 ===");
    compare::elbow_table(
        &|p, w| TwoLink::new().receptance(p, w),
        &|p, w| TwoLink::new().link_receptance(p, Link(1), w),
        &[0.0, 60.0, 90.0],
        &[0.0, 100.0],
        &[2000.0],
    )?;
    let pose = Pose::new([0.0, PI / 3.0], [100.0, 50.0]);
    let path = out.join("two_link_coupled_vs_decoupled.svg");
    flexibility_figure(
        &path,
        "Two-link arm, elbow 60°, joint rates ω₁ = 100, ω₂ = 50 rad/s: coupled chain against \
         decoupled link 2",
        &[
            two_links.into(),
            "Pose: φ₁ = 0, φ₂ = 60°; joint rates ω₁ = 100 rad/s, ω₂ = 50 rad/s (absolute rates \
             Ω₁ = 100, Ω₂ = 150 rad/s). Coupled: the whole chain, base motion of link 2 included, \
             force and displacement at the tip along link 2 (e₂)."
                .into(),
            sample::off_axis_note("coupled chain", &TwoLink::new().eigenvalues::<3>(&pose)?),
        ],
        vec![
            (
                "coupled chain, tip along e₂".into(),
                Box::new(move |w| TwoLink::new().receptance(&pose, w)),
                modes(TwoLink::new().natural_frequencies(&pose)),
            ),
            (
                "decoupled link 2".into(),
                Box::new(move |w| TwoLink::new().link_receptance(&pose, Link(1), w)),
                modes(TwoLink::new().link_natural_frequencies(&pose, Link(1))),
            ),
        ],
    )?;
    written.push(path);

    // The arm in motion: what the paper's frozen-pose analysis leads to along a move.
    let end = moves::end();
    let w: [f64; 3] = TwoLink::new().natural_frequencies(&Pose::new(end, [0.0, 0.0]))?;
    println!(
        "\n=== Two-link arm in motion: cycloidal moves from (0, 90°) by (1.0, -0.8) rad ===\n\
         residual tip vibration after the move (largest over 10 periods of w1 = {:.1} rad/s at the final pose), \
         plain and with ZV shapers for the final pose's first one and two modes",
        w[0]
    );
    for duration in [8e-3, 12e-3, 20e-3] {
        let r = moves::residuals::<TwoLink>(duration, &w)?;
        println!(
            "  T = {:>4.1} ms: plain {:.3e} m, ZV(w1) {:.3e} m, ZV(w1, w2) {:.3e} m ({:.1} x less)",
            duration * 1e3,
            r.plain,
            r.first_mode,
            r.two_modes,
            r.plain / r.two_modes
        );
    }

    // The same moves and the same computation as examples/motion.rs, which draws them.
    let reduction = moves::reduction::<TwoLink>(&w)?;
    println!(
        "  over the {} moves of {} to {} periods of w1 (every 1/{} period): ZV(w1, w2) reduces the residual \
         {:.1} x in the median ({:.1} ... {:.1} x), ZV(w1) {:.1} x; examples/motion.rs draws it against the move time",
        reduction.moves,
        moves::REDUCTION_FROM,
        moves::LONGEST,
        moves::PER_PERIOD,
        reduction.median,
        reduction.least,
        reduction.most,
        reduction.first_mode
    );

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
    solve: impl Fn(&Pose<1>) -> Result<[f64; 3], Error>,
    closed_form: impl Fn(usize, f64) -> f64,
) -> Result<(), Error> {
    println!("\n=== {title}: natural frequencies, rad/s ===");
    println!(
        "{:>10} | {:>12} {:>12} {:>12} | {:>12} {:>12} {:>12} | {:>9}",
        "Omega", "w1", "w2", "w3", "w1 exact", "w2 exact", "w3 exact", "max rel"
    );
    for &omega in rates {
        let w = solve(&Pose::new([0.0], [omega]))?;
        let exact: Vec<f64> = (0..3).map(|n| closed_form(n, omega)).collect();
        let err = w.iter().zip(&exact).map(|(a, b)| (a - b).abs() / b).fold(0.0, f64::max);
        println!(
            "{omega:>10.1} | {:>12.2} {:>12.2} {:>12.2} | {:>12.2} {:>12.2} {:>12.2} | {err:>9.1e}",
            w[0], w[1], w[2], exact[0], exact[1], exact[2]
        );
    }
    Ok(())
}

/// The lowest natural frequencies that a solver writes (enough to pass `W_HI`).
fn modes(found: Result<[f64; 12], Error>) -> Vec<f64> {
    found.map(|w| w.to_vec()).unwrap_or_default()
}

/// `|α(w)|` of each curve, clipped, sampled about the resonances and antiresonances.
fn flexibility_figure(
    path: &std::path::Path,
    title: &str,
    notes: &[String],
    curves: Vec<Curve>,
) -> Result<(), Box<dyn std::error::Error>> {
    let series = curves
        .iter()
        .map(|(label, f, modes)| Series::new(label.clone(), sample::flexibility(f, W_LO, W_HI, 6000, modes)))
        .collect();
    let mut notes = notes.to_vec();
    notes.push(clip_note());
    figure(
        path,
        title,
        &notes,
        vec![
            Panel::new("excitation frequency w, rad/s", "|α(w)|, m/N", Scale::Log, series)
                .y_range(CLIP.0, CLIP.1),
        ],
    )
}

/// A rod's `|α(w)|` at each absolute rate, over the relative change against the rod at rest,
/// `| |α(w; Ω)| / |α(w; 0)| − 1 |` (the curves of the first panel coincide to the line width).
fn rate_family(
    path: &std::path::Path,
    title: &str,
    notes: &[String],
    rates: &[f64],
    receptance: &dyn Fn(f64) -> Receptance,
    modes: &dyn Fn(f64) -> Vec<f64>,
) -> Result<(), Box<dyn std::error::Error>> {
    let at_rest = receptance(0.0);
    let rest_grid = sample::refined_grid(&*at_rest, W_LO, W_HI, 6000, &modes(0.0));
    let (mut curves, mut change) = (Vec::new(), Vec::new());
    for &o in rates {
        let f = receptance(o);
        let mut grid = sample::refined_grid(&*f, W_LO, W_HI, 6000, &modes(o));
        let label = format!("Ω = {o} rad/s");
        curves.push(Series::new(label.clone(), sample::magnitude(&*f, &grid)));
        if o != 0.0 {
            grid.extend_from_slice(&rest_grid);
            grid.sort_by(f64::total_cmp);
            grid.dedup();
            let points = grid
                .iter()
                .filter_map(|&w| Some((w, (f(w).ok()?.norm() / at_rest(w).ok()?.norm() - 1.0).abs())))
                .collect();
            change.push(Series::new(label, points));
        }
    }
    let mut notes = notes.to_vec();
    notes.push(clip_note());
    notes.push(
        "Lower panel: the relative change of |α| that rotation makes, clipped to 10⁻⁸ … 10²; it \
         grows as Ω² away from the resonances and peaks where the resonances and antiresonances \
         have moved."
            .into(),
    );
    figure(
        path,
        title,
        &notes,
        vec![
            Panel::new("excitation frequency w, rad/s", "|α(w)|, m/N", Scale::Log, curves)
                .y_range(CLIP.0, CLIP.1)
                .nested(),
            Panel::new("excitation frequency w, rad/s", "| |α(w; Ω)| / |α(w; 0)| − 1 |", Scale::Log, change)
                .y_range(1e-8, 1e2),
        ],
    )
}

/// A zoom: the x window about `w₁(Ω = 0)` and the y range, rad/s and m/N.
type Window = ((f64, f64), (f64, f64));

/// Zooms on the first resonance at each rate: `|α|` against `w − w₁(Ω = 0)`, one panel per
/// `(x window, y range)`.
fn first_resonance(
    path: &std::path::Path,
    title: &str,
    rod: &str,
    rates: &[f64],
    receptance: &dyn Fn(f64) -> Receptance,
    modes: &dyn Fn(f64) -> Vec<f64>,
    windows: &[Window],
) -> Result<(), Box<dyn std::error::Error>> {
    let w1 = modes(0.0)[0];
    let mut panels = Vec::new();
    for &((lo, hi), (y0, y1)) in windows {
        let series = rates
            .iter()
            .map(|&o| {
                let f = receptance(o);
                let shift = modes(o)[0] - w1;
                let points = sample::flexibility(&*f, w1 + lo, w1 + hi, 4000, &modes(o));
                let label = if o == 0.0 {
                    format!("Ω = 0: w₁ = {w1:.2} rad/s")
                } else {
                    format!("Ω = {o} rad/s: Δw₁ = {shift:.4} rad/s").replace('-', "−")
                };
                Series::new(label, points.into_iter().map(|(w, a)| (w - w1, a)).collect())
            })
            .collect();
        panels.push(
            Panel::new(
                &format!("w − w₁(Ω = 0), rad/s   (w₁(Ω = 0) = {w1:.2} rad/s)"),
                "|α(w)|, m/N",
                Scale::Log,
                series,
            )
            .x_range(lo, hi)
            .y_range(y0, y1),
        );
    }
    figure(
        path,
        title,
        &[
            rod.into(),
            "Δw₁ = w₁(Ω) − w₁(0), from the solver; the closed form w₁(Ω)² = w₁(0)² − Ω² gives the shift −Ω²/(2 w₁) to first order. Undamped: each \
             curve runs off the plot at its own resonance (clipped to the drawn range)."
                .into(),
        ],
        panels,
    )
}
