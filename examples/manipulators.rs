//! The paper's two- and three-link manipulators in the coupled model beside its decoupled one:
//! dynamic flexibility of the chain's tip, and the difference the joints make against elbow angle
//! and rotation rate. `cargo run --release --example manipulators`; figures go to
//! `target/manipulators/`.

#[path = "support/chains.rs"]
mod chains;
#[path = "support/compare.rs"]
mod compare;
#[path = "support/figure.rs"]
mod figure;
#[path = "support/sample.rs"]
mod sample;

use std::f64::consts::PI;
use std::path::PathBuf;

// Public, so that `cargo doc --example manipulators` shows their derived equations.
pub use chains::{
    BendingGripperArm, BendingRod, FlexibleArm, GripperArm, LoadedBendingRod, ThreeLink, TwoLink,
};
use figure::{Panel, Scale, Series, figure, line_chart};
use transflex::{Complex, Error, Link, Modes, Payload, Pose};

/// The excitation frequencies of the flexibility figures, rad/s.
const W_LO: f64 = 30.0;
const W_HI: f64 = 30_000.0;
/// The y range of the flexibility figures, m/N.
const CLIP: (f64, f64) = (1e-11, 1e-4);

const TWO_LINKS: &str = "Links 1 and 2: E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l₁ = 1 m, l₂ = 0.6 m, \
                         η = 0 (undamped).";
const THREE_LINKS: &str = "Links: upper E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l = 1 m, η = 0.002; \
                           fore E = 70 GPa, ρ = 2700 kg/m³, A = 6·10⁻⁵ m², l = 0.7 m, η = 0; \
                           hand (steel) E = 210 GPa, ρ = 7850 kg/m³, A = 2·10⁻⁵ m², l = 0.3 m, η = 0.";

/// A receptance against the excitation frequency, m/N.
type Flexibility<'a> = &'a dyn Fn(f64) -> Result<Complex<f64>, Error>;

/// The lowest natural frequencies that a solver writes (enough to pass `W_HI`).
fn modes(found: Result<[f64; 10], Error>) -> Vec<f64> {
    found.map(|w| w.to_vec()).unwrap_or_default()
}

/// The lowest frozen-pose eigenvalues `λ` of a chain, if they were found.
fn eigenvalues(found: Result<[Complex<f64>; 3], Error>) -> Vec<Complex<f64>> {
    found.map(|e| e.to_vec()).unwrap_or_default()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target").join("manipulators");
    std::fs::create_dir_all(&out)?;
    let mut written = Vec::new();
    let curve = |label: &str, f: Flexibility, resonances: Vec<f64>| {
        Series::new(label, sample::flexibility(f, W_LO, W_HI, 5000, &resonances))
    };
    let clip_note = "An undamped receptance is infinite at a resonance and zero at an antiresonance: the curves \
     are sampled densely about each (relative distances 10⁻¹ to 10⁻¹¹) and clipped to the drawn \
     range 10⁻¹¹ … 10⁻⁴ m/N, so those peaks and dips run off the plot.";

    let two = Pose::new([0.0, PI / 3.0], [100.0, 50.0]);
    let series = vec![
        curve(
            "coupled chain, tip along e₂",
            &|w| TwoLink::new().receptance(&two, w),
            modes(TwoLink::new().natural_frequencies(&two)),
        ),
        curve(
            "decoupled link 2 alone",
            &|w| TwoLink::new().link_receptance(&two, Link(1), w),
            modes(TwoLink::new().link_natural_frequencies(&two, Link(1))),
        ),
        curve(
            "decoupled link 1 alone",
            &|w| TwoLink::new().link_receptance(&two, Link(0), w),
            modes(TwoLink::new().link_natural_frequencies(&two, Link(0))),
        ),
    ];
    let path = out.join("two_link_coupled_vs_decoupled.svg");
    figure(
        &path,
        "Two-link arm, elbow 60°, joint rates ω₁ = 100, ω₂ = 50 rad/s: tip flexibility |α(w)|",
        &[
            TWO_LINKS.into(),
            "Pose: φ₁ = 0, φ₂ = 60°; joint rates ω₁ = 100 rad/s, ω₂ = 50 rad/s (absolute rates Ω₁ = 100, \
             Ω₂ = 150 rad/s). Coupled: the whole chain, base motion of link 2 included, force and \
             displacement at the tip along link 2 (e₂). Decoupled: each link a rod of its own at its \
             absolute rate, force at its tip."
                .into(),
            clip_note.into(),
            sample::off_axis_note("coupled chain", &eigenvalues(TwoLink::new().eigenvalues(&two))),
        ],
        vec![
            Panel::new("excitation frequency w, rad/s", "|α(w)|, m/N", Scale::Log, series)
                .y_range(CLIP.0, CLIP.1),
        ],
    )?;
    written.push(path);

    let three = Pose::new([0.0, PI / 3.0, -PI / 4.0], [100.0, 50.0, -30.0]);
    let series = vec![
        curve(
            "coupled chain, tip along e₃",
            &|w| ThreeLink::new().receptance(&three, w),
            modes(ThreeLink::new().natural_frequencies(&three)),
        ),
        curve(
            "decoupled hand alone",
            &|w| ThreeLink::new().link_receptance(&three, ThreeLink::HAND, w),
            modes(ThreeLink::new().link_natural_frequencies(&three, ThreeLink::HAND)),
        ),
    ];
    let path = out.join("three_link_coupled_vs_decoupled.svg");
    figure(
        &path,
        "Three-link arm, joint rates ω = (100, 50, −30) rad/s: tip flexibility |α(w)|",
        &[
            THREE_LINKS.into(),
            "Pose: φ = (0, 60°, −45°); joint rates ω₁ = 100, ω₂ = 50, ω₃ = −30 rad/s (absolute rates \
             Ω = (100, 150, 120) rad/s). Coupled: the whole chain, force and displacement at the tip \
             along the hand (e₃); its resonances are damped through the upper link. Decoupled: the \
             hand as a rod of its own at its absolute rate."
                .into(),
            clip_note.into(),
            sample::off_axis_note("coupled chain", &eigenvalues(ThreeLink::new().eigenvalues(&three))),
        ],
        vec![
            Panel::new("excitation frequency w, rad/s", "|α(w)|, m/N", Scale::Log, series)
                .y_range(CLIP.0, CLIP.1),
        ],
    )?;
    written.push(path);

    // The tip flexibility against the elbow angle at a few excitation frequencies.
    // Sampled like a frequency sweep: refined about every sign change of Re α (the antiresonances
    // that the elbow angle sweeps through).
    let series: Vec<Series> = [1000.0, 3000.0, 6000.0]
        .into_iter()
        .map(|w| {
            let at = move |deg: f64| {
                TwoLink::new().receptance(&Pose::new([0.0, deg.to_radians()], [100.0, 0.0]), w)
            };
            Series::new(format!("w = {w} rad/s"), sample::flexibility(&at, 0.0, 180.0, 720, &[]))
        })
        .collect();
    let path = out.join("two_link_flexibility_vs_elbow.svg");
    figure(
        &path,
        "Two-link arm turning rigidly at Ω = 100 rad/s: tip flexibility |α| against the elbow angle",
        &[
            TWO_LINKS.into(),
            "Pose: φ₁ = 0, elbow angle φ₂ on the axis; joint rates ω₁ = 100 rad/s, ω₂ = 0 (the chain \
             turns rigidly). Coupled chain: force and displacement at the tip along link 2, harmonic at \
             the excitation frequency w of each curve. At w = 6000 rad/s (above the first natural \
             frequency) two antiresonances pass: |α| → 0 there, drawn clipped at 10⁻¹⁰ m/N."
                .into(),
        ],
        vec![Panel::new("elbow angle φ₂, deg", "|α|, m/N", Scale::Log, series).y_range(1e-10, 1e-6)],
    )?;
    written.push(path);

    // Campbell diagrams: the first natural frequencies against the rigid rotation rate, with the
    // critical speed at which the first one reaches zero.
    let bent2 = [0.0, PI / 3.0];
    let critical = TwoLink::new().critical_speed(&bent2)?;
    let path = out.join("two_link_campbell.svg");
    campbell(
        &path,
        "Two-link arm, elbow 60°, turning rigidly at Ω: Campbell diagram",
        &[TWO_LINKS.into(), "Pose: φ = (0, 60°); joint rates ω₁ = Ω, ω₂ = 0; coupled chain.".into()],
        critical,
        &|rate| TwoLink::new().natural_frequencies(&Pose::rigid(bent2, rate)),
    )?;
    written.push(path);
    let bent3 = [0.0, PI / 3.0, -PI / 4.0];
    let critical = ThreeLink::new().critical_speed(&bent3)?;
    let path = out.join("three_link_campbell.svg");
    campbell(
        &path,
        "Three-link arm, elbows 60° and −45°, turning rigidly at Ω: Campbell diagram",
        &[
            THREE_LINKS.into(),
            "Pose: φ = (0, 60°, −45°); joint rates ω₁ = Ω, ω₂ = ω₃ = 0; coupled chain, undamped \
             frequencies."
                .into(),
        ],
        critical,
        &|rate| ThreeLink::new().natural_frequencies(&Pose::rigid(bent3, rate)),
    )?;
    written.push(path);

    // The first natural frequencies against the elbow angle, at rest and turning.
    let mut by_angle: Vec<Series> = Vec::new();
    for rate in [0.0, 2000.0] {
        let mut modes: Vec<Series> = (0..3)
            .map(|n| {
                let label = if rate == 0.0 {
                    format!("mode {}, at rest", n + 1)
                } else {
                    format!("mode {}, Ω = {rate} rad/s", n + 1)
                };
                let series = Series::new(label, Vec::new()).color(n);
                if rate == 0.0 { series } else { series.dashed() }
            })
            .collect();
        for deg in 0..=180 {
            let w: [f64; 3] =
                TwoLink::new().natural_frequencies(&Pose::rigid([0.0, f64::to_radians(deg as f64)], rate))?;
            for (series, w) in modes.iter_mut().zip(w) {
                series.points.push((deg as f64, w));
            }
        }
        by_angle.extend(modes);
    }
    let shifts: Vec<Series> = (0..3)
        .map(|n| {
            let (rest, turning) = (&by_angle[n].points, &by_angle[n + 3].points);
            let points = rest.iter().zip(turning).map(|(&(deg, a), &(_, b))| (deg, b - a)).collect();
            Series::new(format!("mode {}, Ω = 2000 rad/s", n + 1), points).color(n).dashed()
        })
        .collect();
    let path = out.join("two_link_frequencies_vs_elbow.svg");
    figure(
        &path,
        "Two-link arm: the first natural frequencies against the elbow angle, at rest and turning",
        &[
            TWO_LINKS.into(),
            "Pose: φ₁ = 0, elbow angle φ₂ on the axis; at rest, or turning rigidly at Ω = 2000 rad/s \
             (ω₁ = 2000 rad/s, ω₂ = 0); coupled chain. Lower panel: the shift wₙ(Ω) − wₙ(0) that the \
             rotation makes, which the upper panel shows only for mode 1."
                .into(),
        ],
        vec![
            Panel::new("elbow angle φ₂, deg", "natural frequency wₙ, rad/s", Scale::Linear, by_angle),
            Panel::new("elbow angle φ₂, deg", "wₙ(Ω) − wₙ(0), rad/s", Scale::Linear, shifts),
        ],
    )?;
    written.push(path);

    // Mode shapes drawn along the chain.
    let path = out.join("two_link_mode_shapes.svg");
    let pose = Pose::rigid(bent2, 500.0);
    mode_shapes(
        &path,
        "Two-link arm, elbow 60°, turning rigidly at Ω = 500 rad/s: the first three mode shapes",
        &[TWO_LINKS.into(), "Pose: φ = (0, 60°); joint rates ω₁ = 500 rad/s, ω₂ = 0; coupled chain.".into()],
        &[1.0, 0.6],
        &TwoLink::new().modes::<3>(&pose)?,
    )?;
    written.push(path);
    let path = out.join("three_link_mode_shapes.svg");
    let pose = Pose::rigid(bent3, 500.0);
    mode_shapes(
        &path,
        "Three-link arm, elbows 60° and −45°, turning rigidly at Ω = 500 rad/s: the first three mode shapes",
        &[
            THREE_LINKS.into(),
            "Pose: φ = (0, 60°, −45°); joint rates ω₁ = 500 rad/s, ω₂ = ω₃ = 0; coupled chain.".into(),
        ],
        &[1.0, 0.7, 0.3],
        &ThreeLink::new().modes::<3>(&pose)?,
    )?;
    written.push(path);

    // A bending link: its first bending frequencies against its rate (eta = Omega T), the rate's
    // line w = Omega beside them, and what the spin softening alone would leave.
    let path = out.join("bending_rod_campbell.svg");
    bending_campbell(&path)?;
    written.push(path);
    // Its first mode shapes at rest and turning fast.
    let path = out.join("bending_rod_modes.svg");
    bending_modes(&path)?;
    written.push(path);
    // Carrying a payload: its tip receptance matrix and its joint transmissibility, with its zeros.
    let path = out.join("bending_rod_receptance.svg");
    bending_receptance(&path)?;
    written.push(path);
    // Its bending and axial modes together against the rate, with the payload.
    let path = out.join("loaded_rod_campbell.svg");
    loaded_campbell(&path)?;
    written.push(path);
    // A bending forearm's modes drawn on the arm, at rest and turning.
    let path = out.join("bending_arm_modes.svg");
    bending_arm_modes(&path)?;
    written.push(path);
    // Its frequencies, and the coupled arm's, against the payload's mass (set at run time).
    let path = out.join("payload_frequencies.svg");
    payload_frequencies(&path)?;
    written.push(path);
    // An arm whose links both bend, as one coupled chain: its spectrum against the rate, the
    // elbow angle and the payload; its modes drawn on it; its joints' transmissibilities.
    let path = out.join("flexible_arm_frequencies.svg");
    flexible_arm_frequencies(&path)?;
    written.push(path);
    let path = out.join("flexible_arm_modes.svg");
    flexible_arm_modes(&path)?;
    written.push(path);
    let path = out.join("flexible_arm_transmissibility.svg");
    flexible_arm_transmissibility(&path)?;
    written.push(path);

    println!("Two-link arm turning rigidly: the tip's |alpha| along e2, coupled chain against link 2 alone");
    compare::elbow_table(
        &|p, w| TwoLink::new().receptance(p, w),
        &|p, w| TwoLink::new().link_receptance(p, Link(1), w),
        &[0.0, 30.0, 60.0, 90.0, 120.0, 180.0],
        &[0.0, 100.0, 1000.0],
        &[1000.0, 3000.0],
    )?;
    println!("\nFigures written to {}:", out.display());
    for p in written {
        println!("  {}", p.display());
    }
    Ok(())
}

/// The paper's rod bending (`BendingRod`, `I = A^2 / 12`): its first three natural frequencies,
/// all bending (the first axial one is at 7998 rad/s), against its rate from rest to
/// `eta = Omega T = 12` (`T = sqrt(rho A l^4 / (E I))`), with the rate's line `w = Omega` and, for
/// the first mode, its frequency at rest less the spin softening, `sqrt(w0^2 - Omega^2)`: what
/// the geometric stiffness of the steady force lifts it from.
fn bending_campbell(path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let period = (2700.0f64 * 1e-4 / (70e9 * 1e-8 / 12.0)).sqrt();
    let top_rate = 12.0 / period;
    let mut series: Vec<Series> =
        (0..3).map(|n| Series::new(format!("bending mode {}", n + 1), Vec::new()).color(n)).collect();
    let mut softened = Series::new("mode 1, spin softening alone", Vec::new()).dotted().color(0);
    let first_at_rest = BendingRod::new().natural_frequencies::<1>(&Pose::at_rest())?[0];
    for i in 0..=120 {
        let rate = top_rate * i as f64 / 120.0;
        let w: [f64; 3] = BendingRod::new().natural_frequencies(&Pose::new([0.0], [rate]))?;
        for (s, w) in series.iter_mut().zip(w) {
            s.points.push((rate, w));
        }
        if rate < first_at_rest {
            softened.points.push((rate, (first_at_rest * first_at_rest - rate * rate).sqrt()));
        }
    }
    series.push(softened);
    series.push(Series::new("w = Ω", vec![(0.0, 0.0), (top_rate, top_rate)]).dashed().color(7));
    figure(
        path,
        "The paper's rod bending in its plane, turning at Ω: Campbell diagram",
        &[
            "Link: E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l = 1 m, square section (I = A²/12 = \
             8.3·10⁻¹⁰ m⁴), clamped at its joint, free tip; decoupled model."
                .into(),
            format!(
                "Ω from rest to η = ΩT = 12, T = √(ρAl⁴/EI) = {:.4} s. In the plane of rotation the spin \
                 softening −ρAΩ²v takes Ω² off the square of each frequency, and the steady axial \
                 force's geometric stiffness (N⁰v′)′ puts back more: at low rates the first mode's square grows by \
                 about 0.19 Ω². Without it (dotted, √(w₀² − Ω²)) the first mode would stop oscillating at Ω = w₀ \
                 = {first_at_rest:.1} rad/s.",
                period
            ),
        ],
        vec![
            Panel::new("rotation rate Ω, rad/s", "natural frequency, rad/s", Scale::Linear, series)
                .x_range(0.0, top_rate),
        ],
    )
}

/// The paper's rod bending: the shapes across it, `W(s)` (`V = i W`), of its first three modes at
/// rest (dashed) and turning at `eta = 12` (solid), normalised to a unit tip displacement, with
/// their frequencies and the share of their kinetic energy in the axial field.
fn bending_modes(path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let period = (2700.0f64 * 1e-4 / (70e9 * 1e-8 / 12.0)).sqrt();
    let mut series = Vec::new();
    let mut shares = Vec::new();
    for (eta, dashed) in [(0.0, true), (12.0, false)] {
        let pose = Pose::new([0.0], [eta / period]);
        for n in 0..3 {
            let mode = BendingRod::new().link_bending_mode(&pose, Link(0), n)?;
            let [axial, _] = mode.energy_shares()?;
            if eta > 0.0 {
                shares.push(format!("{axial:.1e}"));
            }
            let points = (0..=100)
                .map(|i| {
                    let s = i as f64 / 100.0;
                    Ok((s, mode.at(s)?[1].im))
                })
                .collect::<Result<Vec<_>, Error>>()?;
            let label = format!("mode {}, η = {eta}: w = {:.1} rad/s", n + 1, mode.frequency());
            let line = Series::new(label, points).color(n);
            series.push(if dashed { line.dashed() } else { line });
        }
    }
    figure(
        path,
        "The paper's rod bending in its plane: its first three mode shapes, at rest and turning",
        &[
            "Link: E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l = 1 m, I = A²/12, clamped at its joint, \
             free tip; decoupled model (link_bending_mode)."
                .into(),
            format!(
                "Displacement across the link, W(s), normalised to a unit tip displacement; dashed at \
                 rest, solid turning at η = ΩT = 12 (Ω = {:.0} rad/s), where the steady axial force, \
                 largest at the joint, straightens the shapes there (the first one towards a string's). \
                 Turning, the Coriolis force couples the axial field a quarter period ahead; its share of \
                 the kinetic energy is 0 at rest and {} for the three modes at η = 12: the slender link \
                 bends alone.",
                12.0 / period,
                shares.join(", ")
            ),
        ],
        vec![
            Panel::new("s, m from the joint", "W(s), per unit tip displacement", Scale::Linear, series)
                .x_range(0.0, 1.0),
        ],
    )
}

/// The zeros of `f` in `[lo, hi]`: the sign changes of `Re f` on a log grid of `n` points where
/// `|f|` is small against its neighbours (not a resonance's, through infinity), bisected.
fn zeros_of(f: &dyn Fn(f64) -> Result<Complex<f64>, Error>, lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let grid: Vec<f64> = (0..=n).map(|i| lo * (hi / lo).powf(i as f64 / n as f64)).collect();
    let mut out = Vec::new();
    for pair in grid.windows(2) {
        let (Ok(a), Ok(b)) = (f(pair[0]), f(pair[1])) else { continue };
        if (a.re < 0.0) == (b.re < 0.0) {
            continue;
        }
        let (mut x0, mut x1, mut f0) = (pair[0], pair[1], a.re);
        for _ in 0..80 {
            let m = 0.5 * (x0 + x1);
            match f(m) {
                Ok(v) if (v.re < 0.0) == (f0 < 0.0) => (x0, f0) = (m, v.re),
                Ok(_) => x1 = m,
                Err(_) => break,
            }
        }
        let at = 0.5 * (x0 + x1);
        // A zero, not a pole: the value there is small against the interval's ends.
        if f(at).is_ok_and(|v| v.norm() < 1e-6 * a.norm().max(b.norm())) {
            out.push(at);
        }
    }
    out
}

/// The paper's rod bending, carrying the gripper's part of 0.27 kg (its own mass): its tip
/// receptance matrix turning at `eta = 6` (along and across, and their Coriolis coupling), and its
/// joint transmissibility (the tip's displacement per unit harmonic joint angle) at rest, whose
/// zeros are marked (the non-minimum-phase zeros a controller of the joint must respect), and
/// turning.
fn bending_receptance(path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let period = (2700.0f64 * 1e-4 / (70e9 * 1e-8 / 12.0)).sqrt();
    let (rest, turning) = (Pose::new([0.0], [0.0]), Pose::new([0.0], [6.0 / period]));
    let rod = LoadedBendingRod::new();
    let resonances = |pose: &Pose<1>| modes(rod.natural_frequencies::<10>(pose));
    let (lo, hi) = (3.0, 3000.0);
    let turning_resonances = resonances(&turning);
    let entry = |row: usize, col: usize| {
        move |w: f64| rod.link_receptance_matrix(&turning, Link(0), w).map(|m| m[row][col])
    };
    let receptance = [(0, 0, "along / along"), (1, 1, "across / across"), (0, 1, "along / across")]
        .into_iter()
        .enumerate()
        .map(|(n, (row, col, label))| {
            Series::new(label, sample::flexibility(&entry(row, col), lo, hi, 3000, &turning_resonances))
                .color(n)
        })
        .collect();
    let moved =
        |pose: Pose<1>, k: usize| move |w: f64| rod.link_transmissibility(&pose, Link(0), w).map(|t| t[k]);
    let zeros = zeros_of(&moved(rest, 1), lo, hi, 4000);
    let mut transmissibility = vec![
        Series::new(
            "across, at rest",
            sample::flexibility(&moved(rest, 1), lo, hi, 3000, &resonances(&rest)),
        )
        .dashed()
        .color(0),
        Series::new(
            "across, turning at η = 6",
            sample::flexibility(&moved(turning, 1), lo, hi, 3000, &turning_resonances),
        )
        .color(0),
        Series::new(
            "along, turning at η = 6",
            sample::flexibility(&moved(turning, 0), lo, hi, 3000, &turning_resonances),
        )
        .color(1),
    ];
    for (n, &z) in zeros.iter().enumerate() {
        let label = if n == 0 { "real zero at rest" } else { "" };
        transmissibility.push(Series::new(label, vec![(z, 1e-7), (z, 1e1)]).dotted().color(7));
    }
    let listed: Vec<String> = zeros.iter().map(|z| format!("{z:.1}")).collect();
    figure(
        path,
        "The paper's rod bending with a payload: tip receptance matrix and joint transmissibility",
        &[
            "Link: E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l = 1 m, I = A²/12, clamped at its joint, \
             undamped; at its tip a part of 0.27 kg and 1.2·10⁻⁴ kg m²; decoupled model."
                .into(),
            "Top: |α| of the tip receptance matrix turning at η = ΩT = 6 (88 rad/s), m/N \
             (link_receptance_matrix): along the link per force along it, across per force across, and \
             the Coriolis coupling between them."
                .into(),
            format!(
                "Bottom: the joint transmissibility (link_transmissibility), the tip's displacement per radian \
                 of the joint's harmonic angle, m/rad: across it l = 1 m slowly (the rigid turn), its \
                 resonances those of the link clamped at its joint. Between them it does not vanish: the \
                 non-minimum-phase zeros of a joint-to-tip transfer function lie off the real axis of w (at \
                 w = ±iσ, real s = iw); at rest (dashed) it has one real zero here (dotted, {} rad/s). \
                 Turning at η = 6 the payload's pull stiffens the link (its resonances rise) and the Coriolis \
                 force drives the tip along. The curves are sampled densely about each resonance and sign \
                 change, clipped to the drawn range.",
                listed.join(", ")
            ),
        ],
        vec![
            Panel::new("frequency w, rad/s", "|α|, m/N", Scale::Log, receptance).y_range(1e-9, 1e-1),
            Panel::new("frequency w, rad/s", "|T|, m/rad", Scale::Log, transmissibility).y_range(1e-7, 1e1),
        ],
    )
}

/// The paper's rod bending with the gripper's part of its own mass (`LoadedBendingRod`): its first
/// eight natural frequencies, bending and axial together, against its rate up to 1500 rad/s
/// (`eta` = 22 at 1500 / 68: where a bending link's carry still fits its segment budget), with the
/// mode that holds most of its energy in the axial field traced on each axial branch
/// (`energy_shares`): the
/// centrifugal stiffening lifts the bending modes through the axial one, which the Coriolis
/// coupling makes them veer from.
fn loaded_campbell(path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let rod = LoadedBendingRod::new();
    let top = 1500.0;
    let mut lines: Vec<Vec<(f64, f64)>> = vec![Vec::new(); 8];
    let mut axial: [Vec<(f64, f64)>; 2] = [Vec::new(), Vec::new()];
    for i in 0..=40 {
        let rate = top * i as f64 / 40.0;
        let pose = Pose::new([0.0], [rate]);
        let w: [f64; 8] = rod.natural_frequencies(&pose)?;
        for (line, &w) in lines.iter_mut().zip(&w) {
            line.push((rate, w));
        }
        // On each axial branch (below and above 10 000 rad/s here) the mode with the largest share
        // of its kinetic energy in the axial field, where that share is a substantial one.
        let mut best = [(0.0, 0.0); 2];
        for n in 0..8 {
            let mode = rod.link_bending_mode(&pose, Link(0), n)?;
            let (share, w) = (mode.energy_shares()?[0], mode.frequency());
            let branch = usize::from(w > 10_000.0);
            if share > best[branch].0 {
                best[branch] = (share, w);
            }
        }
        // (A branch not among the first eight modes, the second at low rates, is left out.)
        for (trace, (share, w)) in axial.iter_mut().zip(best) {
            if share > 0.3 {
                trace.push((rate, w));
            }
        }
    }
    let mut series: Vec<Series> = lines
        .into_iter()
        .enumerate()
        .map(|(n, p)| Series::new(format!("mode {}", n + 1), p).color(n))
        .collect();
    for (k, trace) in axial.into_iter().enumerate() {
        let label = ["first axial branch", "second axial branch"][k];
        series.push(Series::new(label, trace).dashed().color(7));
    }
    figure(
        path,
        "The paper's rod bending with a payload: bending and axial modes against the rate",
        &[
            "Link: E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l = 1 m, I = A²/12, clamped at its joint, turning at \
             Ω; at its tip a part of 0.27 kg (the link's own mass) and 1.2·10⁻⁴ kg m²; decoupled model."
                .into(),
            "Its first eight natural frequencies (natural_frequencies, axial and bending interleaved, none \
             missed), numbered in ascending order at each rate. The steady axial force, the payload's pull most of \
             it, stiffens every bending mode (the first rises from 23 to 456 rad/s); they rise through the \
             first axial one (4381 rad/s at rest) and, higher, through the second, which the dashed lines \
             trace (the mode with the largest axial share of its kinetic energy, link_bending_mode's \
             energy_shares): where they meet, the Coriolis coupling makes the modes veer rather than cross, \
             and the axial character passes from one to the next."
                .into(),
        ],
        vec![Panel::new("rotation rate Ω, rad/s", "natural frequency, rad/s", Scale::Linear, series).x_range(0.0, top)],
    )
}

/// The forearm of `BendingGripperArm` (its gripper at the tip) at its elbow of 60°: its first
/// three modes (decoupled model, the forearm clamped at the elbow and turning at its absolute
/// rate) drawn on the arm, the displacement along and across the link, `U` and `W` (`V = i W`),
/// scaled to 0.1 m at its largest; at rest (dashed) and turning at 60 rad/s (solid).
fn bending_arm_modes(path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let elbow = PI / 3.0;
    let (along, across) = ([elbow.cos(), elbow.sin()], [-elbow.sin(), elbow.cos()]);
    let (l1, l2, scale) = (1.0, 0.7, 0.1);
    let mut series = vec![
        Series::new("the arm undeformed", vec![(0.0, 0.0), (l1, 0.0), (l1 + l2 * along[0], l2 * along[1])])
            .color(7),
    ];
    let mut frequencies = Vec::new();
    for (rate, dashed) in [(0.0, true), (60.0, false)] {
        let pose = Pose::new([0.0, elbow], [rate, 0.0]);
        for n in 0..3 {
            let mode = BendingGripperArm::new().link_bending_mode(&pose, BendingGripperArm::FORE, n)?;
            frequencies.push(format!("{:.0}", mode.frequency()));
            let shape = (0..=100)
                .map(|i| {
                    let s = l2 * i as f64 / 100.0;
                    mode.at(s).map(|[u, v]| (s, u.re, v.im))
                })
                .collect::<Result<Vec<_>, Error>>()?;
            // Scaled to `scale` at its largest displacement (a heavy gripper nearly pins the tip
            // of the higher modes: their unit tip displacement is a small part of them).
            let largest = shape.iter().fold(0.0f64, |m, &(_, u, w)| m.max(u.hypot(w)));
            let points = shape
                .iter()
                .map(|&(s, u, w)| {
                    let (du, dw) = (scale * u / largest, scale * w / largest);
                    (l1 + (s + du) * along[0] + dw * across[0], (s + du) * along[1] + dw * across[1])
                })
                .collect();
            let label = format!("mode {}, Ω = {rate} rad/s: {:.0} rad/s", n + 1, mode.frequency());
            let line = Series::new(label, points).color(n);
            series.push(if dashed { line.dashed() } else { line });
        }
    }
    figure(
        path,
        "A bending forearm's first modes drawn on the arm, at rest and turning",
        &[
            "Arm: upper link 1 m (E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², rigid in bending), a 0.6 kg motor at \
             the elbow, forearm 0.7 m (A = 6·10⁻⁵ m², I = 3·10⁻¹⁰ m⁴) at 60° to it carrying a gripper of 0.2 kg \
             and 1·10⁻⁴ kg m²; decoupled model: the forearm clamped at the elbow, turning at its absolute rate."
                .into(),
            "Each mode's displacement along and across the forearm (U and W of link_bending_mode, V = i W \
             turning: the transverse field a quarter period behind the axial one), scaled to 0.1 m at its \
             largest and drawn on the arm to scale; dashed at rest, solid with the whole arm turning at 60 \
             rad/s, where the steady axial force of the turn (the gripper's pull and the forearm's own) \
             raises the frequencies and changes the shapes little."
                .into(),
        ],
        vec![
            Panel::new("x, m", "y, m", Scale::Linear, series).x_range(-0.1, 1.73).y_range(-0.15, 0.75),
        ],
    )
}

/// A gripper's part of mass `m`: a compact body of radius 3 cm, `J = m r^2 / 2`.
fn gripper(m: f64) -> Result<Payload, Error> {
    Payload::new(m, 0.5 * m * 0.03 * 0.03)
}

/// Natural frequencies against the payload's mass, from none to five times the link's own
/// (0.27 kg), each set at run time on one chain value: the paper's rod bending (its first three
/// bending frequencies and its first axial one, at rest and turning at `eta = 6`, decoupled
/// model), and the two-link arm with a motor at its elbow (its first three, axial, coupled
/// chain, at rest at a right-angled elbow and turning rigidly at 300 rad/s).
fn payload_frequencies(path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let period = (2700.0f64 * 1e-4 / (70e9 * 1e-8 / 12.0)).sqrt();
    let masses: Vec<f64> = (0..=60).map(|i| 1.35 * i as f64 / 60.0).collect();
    let mut bending = Vec::new();
    let mut axial = Vec::new();
    for (eta, dashed) in [(0.0, true), (6.0, false)] {
        let pose = Pose::new([0.0], [eta / period]);
        let mut lines: Vec<Vec<(f64, f64)>> = vec![Vec::new(); 4];
        for &m in &masses {
            let rod = LoadedBendingRod::new().with_payload(gripper(m)?)?;
            // Each mode by the field that holds most of its kinetic energy: the first three
            // bending ones and the first axial one (the eighth mode without a payload).
            let (mut bends, mut found_axial) = (0, false);
            for n in 0..10 {
                let mode = rod.link_bending_mode(&pose, Link(0), n)?;
                let [along, _] = mode.energy_shares()?;
                if along > 0.5 && !found_axial {
                    lines[3].push((m, mode.frequency()));
                    found_axial = true;
                } else if along <= 0.5 && bends < 3 {
                    lines[bends].push((m, mode.frequency()));
                    bends += 1;
                }
                if found_axial && bends == 3 {
                    break;
                }
            }
        }
        for (n, points) in lines.into_iter().enumerate() {
            let label = match n {
                3 => format!("first axial mode, η = {eta}"),
                _ => format!("bending mode {}, η = {eta}", n + 1),
            };
            let line = Series::new(label, points).color(n);
            let line = if dashed { line.dashed() } else { line };
            if n == 3 { axial.push(line) } else { bending.push(line) }
        }
    }
    let mut coupled = Vec::new();
    for (pose, name, dashed) in [
        (Pose::new([0.0, PI / 2.0], [0.0, 0.0]), "at rest, elbow 90°", true),
        (Pose::rigid([0.0, PI / 2.0], 300.0), "turning at 300 rad/s", false),
    ] {
        let mut lines: Vec<Vec<(f64, f64)>> = vec![Vec::new(); 3];
        for &m in &masses {
            let arm = GripperArm::new().with_payload(gripper(m)?)?;
            let w: [f64; 3] = arm.natural_frequencies(&pose)?;
            for (line, &w) in lines.iter_mut().zip(&w) {
                line.push((m, w));
            }
        }
        for (n, points) in lines.into_iter().enumerate() {
            let line = Series::new(format!("mode {}, {name}", n + 1), points).color(n);
            coupled.push(if dashed { line.dashed() } else { line });
        }
    }
    figure(
        path,
        "Natural frequencies against the payload's mass, set at run time",
        &[
            "Payload: a compact part of radius 3 cm at the tip, J = m r²/2, from none to 1.35 kg (five times \
             the bending link's own mass), each set on one chain value (with_payload): nothing is rebuilt."
                .into(),
            "Top: the paper's rod bending (E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², l = 1 m, I = A²/12), \
             clamped at its joint, decoupled model; dashed at rest, solid turning at η = ΩT = 6. Its first \
             bending frequency falls as 1/√m once the payload outweighs the link; turning, the payload's \
             centrifugal pull stiffens it (the geometric stiffness of the steady axial force it adds). \
             Middle: its first axial mode, lowered by the tip mass (at rest and at η = 6, 88 rad/s, the \
             lines coincide: the rate is far below the axial critical speed, 2200 rad/s with the heaviest \
             payload)."
                .into(),
            "Bottom: the two-link arm (links 1 m and 0.6 m, E = 70 GPa, ρ = 2700 kg/m³, A = 1·10⁻⁴ m², rigid in \
             bending) with a 0.6 kg motor at its elbow, its first three axial frequencies, coupled chain: \
             dashed at rest at a right-angled elbow, solid turning rigidly at 300 rad/s."
                .into(),
        ],
        vec![
            Panel::new("payload mass, kg", "bending frequency, rad/s", Scale::Linear, bending).x_range(0.0, 1.35),
            Panel::new("payload mass, kg", "axial frequency, rad/s", Scale::Linear, axial).x_range(0.0, 1.35),
            Panel::new("payload mass, kg", "coupled arm frequency, rad/s", Scale::Linear, coupled)
                .x_range(0.0, 1.35),
        ],
    )
}

/// Natural frequencies of a chain turning rigidly at a rate, written into the slice.
type Frequencies<'a> = &'a dyn Fn(f64) -> Result<[f64; 4], Error>;

/// The first four natural frequencies against the rigid rotation rate up to the critical speed,
/// which is marked.
fn campbell(
    path: &std::path::Path,
    title: &str,
    notes: &[String],
    critical: f64,
    frequencies: Frequencies,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut series: Vec<Series> =
        (0..4).map(|n| Series::new(format!("mode {}", n + 1), Vec::new())).collect();
    for i in 0..=240 {
        let rate = 0.995 * critical * i as f64 / 240.0;
        let w = frequencies(rate)?;
        for (s, w) in series.iter_mut().zip(w) {
            s.points.push((rate, w));
        }
    }
    let top = series.iter().flat_map(|s| s.points.iter().map(|p| p.1)).fold(0.0, f64::max);
    series.push(
        Series::new(format!("critical speed, {critical:.0} rad/s"), vec![(critical, 0.0), (critical, top)])
            .dashed()
            .color(7),
    );
    let mut notes = notes.to_vec();
    notes.push(format!(
        "Drawn up to 0.995 of the critical speed {critical:.1} rad/s, where the first mode stops \
         oscillating."
    ));
    figure(
        path,
        title,
        &notes,
        vec![
            Panel::new("rigid rotation rate Ω, rad/s", "natural frequency, rad/s", Scale::Linear, series)
                .x_range(0.0, 1.04 * critical),
        ],
    )
}

/// The first three modes drawn along the chain: each link's own axial field (its real part; the
/// Coriolis coupling of the bent links adds an imaginary part, whose size the notes state)
/// against the arc length from the base.
fn mode_shapes<const N: usize>(
    path: &std::path::Path,
    title: &str,
    notes: &[String],
    lengths: &[f64; N],
    modes: &Modes<N, 3>,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut series = Vec::new();
    let mut imaginary = 0.0f64;
    for mode in 0..3 {
        let mut points = Vec::new();
        for (link, &l) in lengths.iter().enumerate() {
            if link > 0 {
                points.push((f64::NAN, f64::NAN)); // each link's own field: no line across a joint
            }
            let offset: f64 = lengths[..link].iter().sum();
            for i in 0..=200 {
                let s = l * i as f64 / 200.0;
                let u = modes.shape(mode, Link(link).at(s))?;
                imaginary = imaginary.max(u.im.abs());
                points.push((offset + s, u.re));
            }
        }
        series.push(Series::new(format!("mode {}", mode + 1), points));
    }
    let joints: Vec<String> = lengths
        .iter()
        .scan(0.0, |at, l| {
            *at += l;
            Some(format!("{at:.1} m"))
        })
        .collect();
    let mut notes = notes.to_vec();
    notes.push(format!(
        "Each link's own axial field Uᵢ(s) (real part) against the arc length from the base; the links \
         end at {}. Normalised so that the largest tip value of all links is 1. The Coriolis coupling \
         of the bent links makes the shapes complex: their imaginary parts, not drawn, reach {:.3}.",
        joints.join(", "),
        imaginary
    ));
    line_chart(
        path,
        title,
        &notes,
        "arc length along the chain from the base, m",
        "axial field Uᵢ(s)",
        Scale::Linear,
        series,
    )
}

/// `FlexibleArm`'s description, for the notes of its figures.
const FLEXIBLE_ARM: &str = "Arm: upper link 0.8 m (A = 1·10⁻⁴ m², I = 1.2·10⁻⁹ m⁴), a 0.4 kg motor (2·10⁻⁴ kg m²) at \
     the elbow, fore link 0.6 m (A = 6·10⁻⁵ m², I = 3·10⁻¹⁰ m⁴), both aluminium (E = 70 GPa, ρ = 2700 \
     kg/m³) and bending; a gripper's part of 0.3 kg and 1·10⁻⁴ kg m² at the tip (set at run time); \
     coupled model, undamped.";

/// `FlexibleArm`'s first natural frequencies, bending and axial together, against the rigid rate
/// (the elbow stretched and at 90°), against the elbow angle (at rest and turning) and against the
/// payload's mass: the coupled chain of bending links.
fn flexible_arm_frequencies(path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let arm = FlexibleArm::new();
    let modes = 4;
    // Each mode's line over `xs`, up to the first `x` past a critical speed.
    let lines = |points: &dyn Fn(f64) -> Result<[f64; 4], Error>,
                 xs: &[f64]|
     -> Result<Vec<Vec<(f64, f64)>>, Error> {
        let mut lines = vec![Vec::new(); modes];
        for &x in xs {
            let w = match points(x) {
                Err(Error::PastCriticalSpeed { .. }) => break,
                found => found?,
            };
            for (line, w) in lines.iter_mut().zip(w) {
                line.push((x, w));
            }
        }
        Ok(lines)
    };
    // Against the rate: stretched and at a right angle.
    let rates: Vec<f64> = (0..=60).map(|i| 60.0 * i as f64 / 60.0).collect();
    let mut by_rate = Vec::new();
    for (elbow, dashed) in [(0.0, false), (PI / 2.0, true)] {
        let found = lines(&|rate| arm.natural_frequencies(&Pose::rigid([0.0, elbow], rate)), &rates)?;
        for (n, points) in found.into_iter().enumerate() {
            let label = if dashed {
                format!("mode {}, elbow 90°", n + 1)
            } else {
                format!("mode {}, stretched", n + 1)
            };
            let line = Series::new(label, points).color(n);
            by_rate.push(if dashed { line.dashed() } else { line });
        }
    }
    by_rate.push(Series::new("w = Ω", vec![(5.0, 5.0), (60.0, 60.0)]).dotted().color(7));
    // Against the elbow angle: at rest and turning at 30 rad/s.
    let elbows: Vec<f64> = (0..=72).map(|i| 180.0 * i as f64 / 72.0).collect();
    let mut by_elbow = Vec::new();
    for (rate, dashed) in [(0.0, true), (30.0, false)] {
        let found =
            lines(&|deg| arm.natural_frequencies(&Pose::rigid([0.0, deg.to_radians()], rate)), &elbows)?;
        for (n, points) in found.into_iter().enumerate() {
            let label = format!("mode {}, Ω = {rate} rad/s", n + 1);
            let line = Series::new(label, points).color(n);
            by_elbow.push(if dashed { line.dashed() } else { line });
        }
    }
    // Against the payload's mass, at rest and elbow 90°.
    // Finer where a light part already moves the frequencies most.
    let masses: Vec<f64> = (0..=40).map(|i| 2.0 * (i as f64 / 40.0).powi(2)).collect();
    let elbow = Pose::rigid([0.0, PI / 2.0], 0.0);
    let found =
        lines(&|m| FlexibleArm::new().with_payload(gripper(m)?)?.natural_frequencies(&elbow), &masses)?;
    let by_mass = found
        .into_iter()
        .enumerate()
        .map(|(n, p)| Series::new(format!("mode {}", n + 1), p).color(n))
        .collect();
    let critical = arm.critical_speed(&[0.0, 2.6])?;
    let folded = by_elbow.iter().filter_map(|s| s.points.last().map(|p| p.0)).fold(180.0f64, f64::min);
    figure(
        path,
        "An arm whose links both bend, as one coupled chain: its first four frequencies",
        &[
            FLEXIBLE_ARM.into(),
            "Top: against the rigid rate Ω, elbow stretched (solid) and at 90° (dashed): the steady pull \
             stiffens every mode of the stretched arm; with the elbow at 90° the first mode softens instead, \
             the spin softening outgrowing what the pull adds to it (the dotted line is w = Ω)."
                .into(),
            format!(
                "Middle: against the elbow angle at rest (dashed) and turning at 30 rad/s (solid): folding the \
                 arm trades the upper link's bending against the fore link's axial motion, and folded far the \
                 turn compresses the fore link until its static stiffness fails: turning at 30 rad/s the arm \
                 diverges past an elbow of {folded:.0}°, where the line ends (its critical speed at 2.6 rad is \
                 {critical:.1} rad/s)."
            ),
            "Bottom: at rest, elbow 90°, against the mass of the gripper's part (a compact body of radius \
             3 cm), set at run time on the chain value (with_payload): no rebuild."
                .into(),
        ],
        vec![
            Panel::new("rigid rotation rate Ω, rad/s", "natural frequency, rad/s", Scale::Log, by_rate)
                .y_range(5.0, 1000.0),
            Panel::new("elbow angle, degrees", "natural frequency, rad/s", Scale::Log, by_elbow)
                .y_range(5.0, 1000.0),
            Panel::new("payload mass, kg", "natural frequency, rad/s", Scale::Log, by_mass)
                .y_range(5.0, 1000.0),
        ],
    )
}

/// `FlexibleArm`'s first three modes drawn on its geometry, elbow 60°, at rest and turning: the
/// displacement along and across each link (`ChainMode::at`, its real part: the shape at the
/// instant the last tip is at its largest displacement), scaled and added to the arm.
fn flexible_arm_modes(path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let arm = FlexibleArm::new();
    let elbow = PI / 3.0;
    let lengths = [0.8, 0.6];
    let (scale, samples) = (0.12, 60);
    let axes = [[1.0, 0.0], [elbow.cos(), elbow.sin()]];
    let base = [[0.0, 0.0], [lengths[0], 0.0]];
    let mut series = vec![
        Series::new(
            "the arm undeformed",
            vec![
                (0.0, 0.0),
                (lengths[0], 0.0),
                (lengths[0] + lengths[1] * axes[1][0], lengths[1] * axes[1][1]),
            ],
        )
        .color(7),
    ];
    let mut largest_imaginary: f64 = 0.0;
    for (rate, dashed) in [(0.0, true), (30.0, false)] {
        let pose = Pose::rigid([0.0, elbow], rate);
        for n in 0..3 {
            let mode = arm.bending_mode(&pose, n)?;
            let mut shape = Vec::new();
            for (k, &l) in lengths.iter().enumerate() {
                for i in 0..=samples {
                    let s = l * i as f64 / samples as f64;
                    let [u, v] = mode.at(Link(k).at(s))?;
                    largest_imaginary = largest_imaginary.max(u.im.abs().max(v.im.abs()));
                    shape.push((k, s, u.re, v.re));
                }
            }
            let largest = shape.iter().fold(0.0f64, |m, &(_, _, u, v)| m.max(u.hypot(v)));
            let points = shape
                .iter()
                .map(|&(k, s, u, v)| {
                    let ([ex, ey], [bx, by]) = (axes[k], base[k]);
                    let (du, dv) = (scale * u / largest, scale * v / largest);
                    (bx + (s + du) * ex - dv * ey, by + (s + du) * ey + dv * ex)
                })
                .collect();
            let label = format!("mode {}, Ω = {rate} rad/s: {:.1} rad/s", n + 1, mode.frequency());
            let line = Series::new(label, points).color(n);
            series.push(if dashed { line.dashed() } else { line });
        }
    }
    figure(
        path,
        "An arm whose links both bend: its first modes drawn on it, at rest and turning",
        &[
            FLEXIBLE_ARM.into(),
            format!(
                "Elbow at 60°. Each mode's displacement along and across every link (bending_mode's U and V, \
                 in each link's frame of its rigid motion, so that the fore link carries the upper link's tip \
                 displacement and slope), its real part, scaled to 0.12 m at its largest and drawn on the arm \
                 to scale; dashed at rest, solid turning at 30 rad/s. Turning, the Coriolis force and the bent \
                 elbow make the shapes complex: their imaginary part, a quarter period later, reaches \
                 {largest_imaginary:.2} of the unit tip displacement."
            ),
        ],
        vec![Panel::new("x, m", "y, m", Scale::Linear, series).x_range(-0.15, 1.35).y_range(-0.25, 0.75)],
    )
}

/// `FlexibleArm`'s joint transmissibilities: the tip's displacement across the fore link per unit
/// harmonic angle of the base joint and of the elbow, at rest and turning, with the natural
/// frequencies where they resonate and the real zeros between.
fn flexible_arm_transmissibility(path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let arm = FlexibleArm::new();
    let (lo, hi) = (1.0, 700.0);
    let mut panels = Vec::new();
    let mut notes = vec![FLEXIBLE_ARM.into()];
    for (joint, name) in [(0, "the base joint"), (1, "the elbow")] {
        let mut series = Vec::new();
        for (rate, dashed) in [(0.0, true), (30.0, false)] {
            let pose = Pose::rigid([0.0, PI / 3.0], rate);
            let resonances = modes(arm.natural_frequencies::<10>(&pose));
            let across = move |w: f64| arm.transmissibility(&pose, Link(joint), w).map(|t| t[1]);
            let along = move |w: f64| arm.transmissibility(&pose, Link(joint), w).map(|t| t[0]);
            let line = Series::new(
                format!("across, Ω = {rate} rad/s"),
                sample::flexibility(&across, lo, hi, 3000, &resonances),
            )
            .color(0);
            series.push(if dashed { line.dashed() } else { line });
            let line = Series::new(
                format!("along, Ω = {rate} rad/s"),
                sample::flexibility(&along, lo, hi, 3000, &resonances),
            )
            .color(1);
            series.push(if dashed { line.dashed() } else { line });
            if rate == 0.0 {
                let zeros = zeros_of(&across, lo, hi, 4000);
                // One series, broken between the zeros.
                let marks = zeros.iter().flat_map(|&z| [(z, 1e-7), (z, 1e2), (f64::NAN, f64::NAN)]).collect();
                series.push(Series::new("real zeros across, at rest", marks).dotted().color(7));
                let listed: Vec<String> = zeros.iter().map(|z| format!("{z:.1}")).collect();
                notes.push(match listed.is_empty() {
                    true => format!("Driven by {name}: no real zero across at rest below {hi} rad/s."),
                    false => format!(
                        "Driven by {name}: real zeros across at rest at {} rad/s (dotted).",
                        listed.join(", ")
                    ),
                });
            }
        }
        panels.push(
            Panel::new("frequency w, rad/s", &format!("|T| of {name}, m/rad"), Scale::Log, series)
                .y_range(1e-7, 1e2),
        );
    }
    notes.push(
        "Elbow at 60°: the tip's displacement along and across the fore link per radian of the joint's \
         harmonic angle (transmissibility), at rest (dashed) and turning at 30 rad/s (solid). Slowly both \
         turn the arm as if rigid: per radian of the base joint the tip moves across the fore link by its \
         radius's projection on the fore link's axis (1.0 m) and along it by the projection across it \
         (0.69 m), per radian of the elbow across by the fore link's length (0.6 m). The zeros off the real axis of \
         w (at real s = iw: the non-minimum-phase ones of a joint-to-tip transfer function) are not drawn. \
         Sampled densely about each resonance and sign change, clipped to the drawn range."
            .into(),
    );
    figure(path, "An arm whose links both bend: its joints' transmissibilities", &notes, panels)
}
