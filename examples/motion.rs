//! The two-link arm in motion: cycloidal rest-to-rest moves of its joints, the tip's axial
//! vibration during and after them, the residual vibration against the move time, and the move
//! shaped by zero-vibration (ZV) input shapers designed from the natural frequencies of the final
//! pose. `cargo run --release --example motion`; figures go to `target/motion/`.

#[path = "support/chains.rs"]
mod chains;
#[path = "support/figure.rs"]
mod figure;
#[path = "support/moves.rs"]
mod moves;

use std::f64::consts::PI;
use std::path::PathBuf;

use chains::TwoLink;
use figure::{Panel, Scale, Series, figure};
use moves::{LONGEST, PER_PERIOD, REDUCTION_FROM, Reduction, Residuals, Shaped, TRIAL_FUNCTIONS};
use transflex::{Motion, Pose};

/// Both links' Young's modulus (Pa) and cross-section (m²), as declared.
const MODULUS: f64 = 70e9;
const AREA: f64 = 1e-4;

const ARM: &str = "Links 1 and 2: E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l₁ = 1 m, l₂ = 0.6 m, fixed base, \
                   undamped.";
const MOVE: &str = "Cycloidal rest-to-rest move of both joints from (φ₁, φ₂) = (0, 90°) by (1.0, −0.8) rad \
                    in T: φⱼ = φⱼ₀ + Dⱼ (τ − sin(2πτ)/(2π)), τ = t/T; rates and accelerations vanish at both ends.";

/// The frozen-pose steady state's tip displacement along the last link, m: each link's static
/// elongation at the pose's rates and accelerations, the inner one projected by `e₁·e₂ = cos φ₂`.
fn frozen_tip(pose: &Pose<2>) -> Result<f64, transflex::Error> {
    let tips = TwoLink::new().steady_state(pose)?.tip_displacements();
    Ok(tips[1] + pose.angles[1].cos() * tips[0])
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target").join("motion");
    std::fs::create_dir_all(&out)?;
    let arm = TwoLink::new();
    let end = moves::end();
    let w: [f64; 3] = arm.natural_frequencies(&Pose::new(end, [0.0, 0.0]))?;
    let period = 2.0 * PI / w[0];
    println!(
        "Final pose (φ₁, φ₂) = ({:.3}, {:.3}) rad at rest: natural frequencies {:.1}, {:.1}, {:.1} rad/s; \
         first period {:.4} ms",
        end[0],
        end[1],
        w[0],
        w[1],
        w[2],
        period * 1e3
    );
    let freq_note = format!(
        "Shapers designed from the natural frequencies of the final pose at rest, w₁ = {:.0}, w₂ = {:.0} rad/s \
         (ZV: two impulses of ½, the second π/w late; for two modes the two shapers convolved). \
         Simulated with {TRIAL_FUNCTIONS} trial functions per link and the trapezoidal rule at 40 steps per \
         period of w₃ = {:.0} rad/s.",
        w[0], w[1], w[2]
    );
    let mut written = Vec::new();

    // The tip during and after three moves, against the frozen-pose steady state.
    let mut panels = Vec::new();
    println!("\nDuring the move: simulated tip against the frozen-pose steady state (quasi-static)");
    let mut stresses = Vec::new();
    for duration in [8e-3, 12e-3, 20e-3] {
        let plain = moves::cycloidal(duration)?;
        let shaped = Shaped::new(plain, &w[..2]);
        let until = duration + 8.0 * period;
        let history = moves::tip_history::<TwoLink>(&plain, until, w[2])?;
        let shaped_history = moves::tip_history::<TwoLink>(&shaped, until, w[2])?;
        let mut frozen = Vec::new();
        let (mut deviation, mut size): (f64, f64) = (0.0, 0.0);
        for &(t, u) in history.iter().step_by(4) {
            let f = frozen_tip(&plain.pose(t))?;
            frozen.push((t * 1e3, f * 1e3));
            if t <= duration {
                deviation = deviation.max((u - f).abs());
                size = size.max(f.abs());
            }
        }
        let forces = moves::largest_root_forces::<TwoLink>(&plain, until, w[2])?;
        let stress = forces[0].max(forces[1]) / AREA;
        println!(
            "  T = {:>4.1} ms ({:>4.1} periods of w₁): largest deviation {:.2} % of the largest quasi-static deflection {:.3} mm; \
             largest root stress {:.0} MPa (strain {:.1e})",
            duration * 1e3,
            duration / period,
            100.0 * deviation / size,
            size * 1e3,
            stress * 1e-6,
            stress / MODULUS
        );
        stresses.push(format!("{:.0} MPa at {:.0} ms", stress * 1e-6, duration * 1e3));
        let mm = |h: &[(f64, f64)]| h.iter().map(|(t, u)| (t * 1e3, u * 1e3)).collect::<Vec<_>>();
        panels.push(Panel::new(
            &format!(
                "time t, ms (move time T = {:.0} ms, {:.1} periods of w₁)",
                duration * 1e3,
                duration / period
            ),
            "tip displacement, mm",
            Scale::Linear,
            vec![
                Series::new("simulated, plain move", mm(&history)),
                Series::new("frozen-pose steady state", frozen).dashed(),
                Series::new("simulated, ZV-shaped (modes 1, 2)", mm(&shaped_history)),
            ],
        ));
    }
    let path = out.join("move_tip.svg");
    figure(
        &path,
        "Two-link arm, cycloidal moves: axial tip displacement during and after the move",
        &[
            ARM.into(),
            MOVE.into(),
            "Elastic displacement of the tip along link 2, base motion (link 1's elongation) included. The \
             frozen-pose steady state is the static deformation at the instantaneous pose, rates and \
             accelerations: what the frequency-domain solvers give without the time domain."
                .into(),
            format!(
                "The largest axial stress at a link's root during the move: {}. It grows as 1/T²: \
                 moves faster than about 7 ms pass the yield stress of aluminium alloys (about 250 MPa), \
                 where the linearly elastic model still answers but a real arm would yield.",
                stresses.join(", ")
            ),
            freq_note.clone(),
        ],
        panels,
    )?;
    written.push(path);

    // Residual vibration against the move time, with and without shaping.
    // From 4 periods: the reduction's moves and some shorter ones.
    let durations = moves::move_times(period, 4);
    let rows = moves::residual_study::<TwoLink>(&durations, &w)?;
    let ms = |f: &dyn Fn(&Residuals) -> f64| {
        rows.iter().map(|r| (r.duration * 1e3, f(r) * 1e3)).collect::<Vec<_>>()
    };
    let (lo, hi) = (1e-5, 1.0);
    let mut modal_series = vec![
        Series::new("plain move, mode 1", ms(&|r| r.plain_modes[0])),
        Series::new("plain move, mode 2", ms(&|r| r.plain_modes[1])),
        Series::new("plain move, mode 3", ms(&|r| r.plain_modes[2])),
    ];
    for n in 4..=16 {
        let t = n as f64 * period * 1e3;
        modal_series.push(Series::new("T = n · 2π/w₁", vec![(t, lo), (t, hi)]).dotted().color(7));
    }
    let residual_series = vec![
        Series::new("plain move", ms(&|r| r.plain)),
        Series::new("ZV for mode 1", ms(&|r| r.first_mode)),
        Series::new("ZV for modes 1 and 2", ms(&|r| r.two_modes)),
    ];
    // The shapers' reduction over the moves of REDUCTION_FROM periods and more, as examples/paper.rs
    // prints it (the same moves, the same computation).
    let reduction = Reduction::of(&rows, period);
    let over = format!(
        "over the {} moves of {REDUCTION_FROM} to {LONGEST} periods of w₁ (every 1/{PER_PERIOD} period)",
        reduction.moves
    );
    let ratio =
        |f: &dyn Fn(&Residuals) -> f64| rows.iter().map(|r| (r.duration * 1e3, f(r))).collect::<Vec<_>>();
    let x_range = (durations[0] * 1e3, durations[durations.len() - 1] * 1e3);
    let path = out.join("move_residual.svg");
    figure(
        &path,
        "Two-link arm: residual tip vibration after a cycloidal move, against the move time",
        &[
            ARM.into(),
            MOVE.into(),
            "Residual: the tip's displacement along link 2 over the 10 periods of w₁ after the arm comes to \
             rest; top, the amplitude of each mode in it (fitted at the final pose's natural frequencies); \
             middle, its largest value. The first mode's residual has its minima one period 2π/w₁ of the \
             final pose apart, as a lone oscillator's would be, but not at whole numbers of periods (dotted, \
             where a lone oscillator driven by the cycloid's acceleration would rest): at T ≈ (n + 0.37) · 2π/w₁. \
             For a move 100 times smaller they fall at whole periods: the shift is the large move's, whose \
             loads grow with the square of the rates (centrifugal) and turn with the elbow (the frequencies \
             along the move, above the final pose's, would shift them earlier, not later). The second mode \
             dominates the largest displacement. Moves below about 7 ms pass the yield stress of aluminium \
             alloys at a root (see the other figure)."
                .into(),
            format!(
                "Bottom: the shapers' reduction of the largest residual. {}{}, ZV for modes 1 and 2 reduces \
                 it {:.1} × in the median ({:.1} … {:.1} ×), ZV for mode 1 alone {:.1} × (the second mode \
                 remains). A shaper cancels the vibration of a linear, time-invariant system \
                 exactly; here the loads are not linear in the joint command (centrifugal ∝ Ω², \
                 directions ∝ cos, sin of the angles), so the shaped moves keep a residual, and the ratio \
                 dips where the plain move's own residual has a minimum.",
                over[..1].to_uppercase(),
                &over[1..],
                reduction.median,
                reduction.least,
                reduction.most,
                reduction.first_mode
            ),
            freq_note,
        ],
        vec![
            Panel::new("move time T, ms", "residual amplitude per mode, mm", Scale::Log, modal_series)
                .y_range(lo, hi)
                .x_range(x_range.0, x_range.1),
            Panel::new("move time T, ms", "largest residual displacement, mm", Scale::Log, residual_series)
                .y_range(lo, hi)
                .x_range(x_range.0, x_range.1),
            Panel::new(
                "move time T, ms",
                "plain residual / shaped residual",
                Scale::Log,
                vec![
                    Series::new("ZV for mode 1", ratio(&|r| r.plain / r.first_mode)),
                    Series::new("ZV for modes 1 and 2", ratio(&|r| r.plain / r.two_modes)),
                    Series::new("10 ×", vec![(x_range.0, 10.0), (x_range.1, 10.0)]).dashed().color(7),
                ],
            )
            .x_range(x_range.0, x_range.1),
        ],
    )?;
    written.push(path);

    println!("\nResidual tip vibration after the move, mm (largest over 10 periods of w₁ at rest)");
    println!("  T, ms   periods   plain       ZV(w₁)      ZV(w₁, w₂)  reduction");
    for r in rows.iter().step_by(16) {
        println!(
            "  {:>5.2}   {:>5.2}     {:.3e}   {:.3e}   {:.3e}   {:>5.1} ×",
            r.duration * 1e3,
            r.duration / period,
            r.plain * 1e3,
            r.first_mode * 1e3,
            r.two_modes * 1e3,
            r.plain / r.two_modes
        );
    }
    let minima: Vec<String> = rows
        .windows(3)
        .filter(|r| r[1].plain_modes[0] < r[0].plain_modes[0] && r[1].plain_modes[0] < r[2].plain_modes[0])
        .map(|r| format!("{:.2}", r[1].duration / period))
        .collect();
    println!("  the first mode's residual is least at T = {} periods of w₁", minima.join(", "));
    println!(
        "  {over}: ZV(w₁, w₂) reduces the residual {:.1} × in the median ({:.1} … {:.1} ×), ZV(w₁) {:.1} ×",
        reduction.median, reduction.least, reduction.most, reduction.first_mode
    );
    println!("\nFigures:");
    for p in &written {
        println!("  {}", p.display());
    }
    Ok(())
}
