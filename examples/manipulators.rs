//! The seed's two- and three-link manipulators in the coupled model beside its decoupled one:
//! dynamic flexibility of the chain's tip, and the difference the joints make against elbow angle
//! and rotation rate. `cargo run --release --example manipulators`; figures go to
//! `target/manipulators/`.

#[path = "support/compare.rs"]
mod compare;
#[path = "support/figure.rs"]
mod figure;

use std::f64::consts::PI;
use std::path::PathBuf;

use figure::{Scale, Series, line_chart};
use transflex::{Complex, Error, Pose};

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

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target").join("manipulators");
    std::fs::create_dir_all(&out)?;
    let mut written = Vec::new();
    let grid: Vec<f64> = (1..=5000).map(|i| 30_000.0 * i as f64 / 5000.0).collect();
    let curve = |label: &str, f: &dyn Fn(f64) -> Result<Complex<f64>, Error>| {
        Series::new(label, grid.iter().filter_map(|&w| f(w).ok().map(|a| (w, a.norm()))).collect())
    };

    let two = Pose::new([0.0, PI / 3.0], [100.0, 50.0]);
    let series = vec![
        curve("coupled chain, tip along e2", &|w| TwoLink::new().receptance(&two, w)),
        curve("decoupled link 2 alone", &|w| TwoLink::new().link_receptance(1, &two, w)),
        curve("decoupled link 1 alone", &|w| TwoLink::new().link_receptance(0, &two, w)),
    ];
    let path = out.join("two_link_coupled_vs_decoupled.svg");
    line_chart(
        &path,
        "Two-link arm, elbow 60 deg, omega = (100, 50) rad/s",
        &[],
        "excitation frequency w, rad/s",
        "|alpha|, m/N",
        Scale::Log,
        series,
    )?;
    written.push(path);

    let three = Pose::new([0.0, PI / 3.0, -PI / 4.0], [100.0, 50.0, -30.0]);
    let series = vec![
        curve("coupled chain, tip along e3", &|w| ThreeLink::new().receptance(&three, w)),
        curve("decoupled hand alone", &|w| ThreeLink::new().link_receptance(ThreeLink::HAND, &three, w)),
    ];
    let path = out.join("three_link_coupled_vs_decoupled.svg");
    line_chart(
        &path,
        "Three-link arm, omega = (100, 50, -30) rad/s",
        &[],
        "excitation frequency w, rad/s",
        "|alpha|, m/N",
        Scale::Log,
        series,
    )?;
    written.push(path);

    // The tip flexibility against the elbow angle at a few excitation frequencies.
    let angles: Vec<f64> = (0..=180).map(|d| d as f64).collect();
    let series: Vec<Series> = [1000.0, 3000.0, 6000.0]
        .into_iter()
        .map(|w| {
            Series::new(
                format!("w = {w} rad/s"),
                angles
                    .iter()
                    .filter_map(|&deg| {
                        let pose = Pose::new([0.0, deg.to_radians()], [100.0, 0.0]);
                        TwoLink::new().receptance(&pose, w).ok().map(|a| (deg, a.norm()))
                    })
                    .collect(),
            )
        })
        .collect();
    let path = out.join("two_link_flexibility_vs_elbow.svg");
    line_chart(
        &path,
        "Two-link arm turning rigidly at 100 rad/s: tip flexibility",
        &[],
        "elbow angle phi2, deg",
        "|alpha|, m/N",
        Scale::Log,
        series,
    )?;
    written.push(path);

    // Campbell diagrams: the first natural frequencies against the rigid rotation rate, with the
    // critical speed at which the first one reaches zero.
    let bent2 = [0.0, PI / 3.0];
    let critical = TwoLink::new().critical_speed(&Pose::new(bent2, [0.0; 2]))?;
    let path = out.join("two_link_campbell.svg");
    campbell(
        &path,
        "Two-link arm, elbow 60 deg, turning rigidly: Campbell diagram",
        critical,
        &|rate, w| TwoLink::new().natural_frequencies(&Pose::rigid(bent2, rate), w),
    )?;
    written.push(path);
    let bent3 = [0.0, PI / 3.0, -PI / 4.0];
    let critical = ThreeLink::new().critical_speed(&Pose::new(bent3, [0.0; 3]))?;
    let path = out.join("three_link_campbell.svg");
    campbell(
        &path,
        "Three-link arm, elbows 60 and -45 deg, turning rigidly: Campbell diagram",
        critical,
        &|rate, w| ThreeLink::new().natural_frequencies(&Pose::rigid(bent3, rate), w),
    )?;
    written.push(path);

    // The first natural frequencies against the elbow angle, at rest and turning.
    let mut by_angle: Vec<Series> = Vec::new();
    for rate in [0.0, 2000.0] {
        let mut modes: Vec<Series> = (0..3)
            .map(|n| Series::new(format!("mode {}, Omega = {rate} rad/s", n + 1), Vec::new()))
            .collect();
        for deg in (0..=180).step_by(5) {
            let mut w = [0.0; 3];
            TwoLink::new()
                .natural_frequencies(&Pose::rigid([0.0, f64::to_radians(deg as f64)], rate), &mut w)?;
            for (series, w) in modes.iter_mut().zip(w) {
                series.points.push((deg as f64, w));
            }
        }
        by_angle.extend(modes);
    }
    let path = out.join("two_link_frequencies_vs_elbow.svg");
    line_chart(
        &path,
        "Two-link arm: first natural frequencies against the elbow angle",
        &[],
        "elbow angle phi2, deg",
        "natural frequency, rad/s",
        Scale::Linear,
        by_angle,
    )?;
    written.push(path);

    // Mode shapes drawn along the chain.
    let path = out.join("two_link_mode_shapes.svg");
    let pose = Pose::rigid(bent2, 500.0);
    mode_shapes(
        &path,
        "Two-link arm, elbow 60 deg, Omega = 500 rad/s: mode shapes",
        &[1.0, 0.6],
        &|mode, link, s| TwoLink::new().mode_shape(&pose, mode, link, s),
    )?;
    written.push(path);
    let path = out.join("three_link_mode_shapes.svg");
    let pose = Pose::rigid(bent3, 500.0);
    mode_shapes(
        &path,
        "Three-link arm, Omega = 500 rad/s: mode shapes",
        &[1.0, 0.7, 0.3],
        &|mode, link, s| ThreeLink::new().mode_shape(&pose, mode, link, s),
    )?;
    written.push(path);

    println!("Two-link arm turning rigidly: the tip's |alpha| along e2, coupled chain against link 2 alone");
    compare::elbow_table(
        &|p, w| TwoLink::new().receptance(p, w),
        &|p, w| TwoLink::new().link_receptance(1, p, w),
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

/// Natural frequencies of a chain turning rigidly at a rate, written into the slice.
type Frequencies<'a> = &'a dyn Fn(f64, &mut [f64]) -> Result<usize, Error>;

/// The first four natural frequencies against the rigid rotation rate up to the critical speed,
/// which is marked.
fn campbell(
    path: &std::path::Path,
    title: &str,
    critical: f64,
    frequencies: Frequencies,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut series: Vec<Series> =
        (0..4).map(|n| Series::new(format!("mode {}", n + 1), Vec::new())).collect();
    for i in 0..=60 {
        let rate = 0.98 * critical * i as f64 / 60.0;
        let mut w = [0.0; 4];
        frequencies(rate, &mut w)?;
        for (s, w) in series.iter_mut().zip(w) {
            s.points.push((rate, w));
        }
    }
    let top = series.iter().flat_map(|s| s.points.iter().map(|p| p.1)).fold(0.0, f64::max);
    series.push(Series::new(
        format!("critical speed {critical:.0} rad/s"),
        vec![(critical, 0.0), (critical, top)],
    ));
    line_chart(
        path,
        title,
        &[],
        "rotation rate Omega, rad/s",
        "natural frequency, rad/s",
        Scale::Linear,
        series,
    )
}

/// The first three modes drawn along the chain: each link's own axial field (real part; the
/// modes are real for rigid rotation) against the arc length from the base.
fn mode_shapes(
    path: &std::path::Path,
    title: &str,
    lengths: &[f64],
    shape: &dyn Fn(usize, usize, f64) -> Result<Complex<f64>, Error>,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut series = Vec::new();
    for mode in 0..3 {
        let mut points = Vec::new();
        for (link, &l) in lengths.iter().enumerate() {
            let offset: f64 = lengths[..link].iter().sum();
            for i in 0..=50 {
                let s = l * i as f64 / 50.0;
                points.push((offset + s, shape(mode, link, s)?.re));
            }
        }
        series.push(Series::new(format!("mode {}", mode + 1), points));
    }
    line_chart(
        path,
        title,
        &[],
        "arc length along the chain from the base, m",
        "own axial field U_i(s), largest tip = 1",
        Scale::Linear,
        series,
    )
}
