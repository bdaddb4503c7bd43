//! The examples' figures (examples/support/figure.rs): each panel's legend beside it lists that
//! panel's curves alone, and the line styles drawn in one figure are told apart.

#[path = "../examples/support/figure.rs"]
mod figure;

use figure::{Panel, Scale, Series, figure};

/// Every text of an SVG written by plotters, with its `y`: `(y, text)`.
fn texts(svg: &str) -> Vec<(f64, String)> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let y = t.split(" y=\"").nth(1)?.split('"').next()?.parse().ok()?;
            let text = t.split_once('>')?.1.split("</text>").next()?.trim().to_string();
            Some((y, text))
        })
        .collect()
}

/// A two-panel figure: the upper panel's labels are drawn in its own height, once each, and the
/// lower panel's in the lower half; a label in both panels appears in both legends.
#[test]
fn each_panel_has_its_own_legend() {
    let path = std::env::temp_dir().join(format!("transflex-figure-{}.svg", std::process::id()));
    let line = |a: f64| vec![(0.0, a), (1.0, 2.0 * a)];
    figure(
        &path,
        "two panels",
        &["a note".into()],
        vec![
            Panel::new(
                "x",
                "y",
                Scale::Linear,
                vec![
                    Series::new("upper curve", line(1.0)),
                    Series::new("upper marker", line(1.5)).dotted(),
                    Series::new("upper marker", line(1.7)).dotted(),
                    Series::new("shared curve", line(2.0)),
                ],
            ),
            Panel::new(
                "x",
                "y",
                Scale::Linear,
                vec![
                    Series::new("lower curve", line(3.0)),
                    Series::new("lower reference", line(4.0)).dashed(),
                    Series::new("shared curve", line(2.0)),
                ],
            ),
        ],
    )
    .unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    std::fs::remove_file(&path).ok();
    let texts = texts(&svg);
    let at = |label: &str| texts.iter().filter(|(_, t)| t == label).map(|(y, _)| *y).collect::<Vec<f64>>();
    // The panels' boundary: between the two x-axis descriptions, the upper one's is the lower
    // edge of the upper panel.
    let x_labels = at("x");
    assert_eq!(x_labels.len(), 2, "{texts:?}");
    let boundary = x_labels[0].min(x_labels[1]);
    for upper in ["upper curve", "upper marker"] {
        let ys = at(upper);
        assert!(ys.len() == 1 && ys[0] < boundary, "{upper}: {ys:?} against {boundary}");
    }
    for lower in ["lower curve", "lower reference"] {
        let ys = at(lower);
        assert!(ys.len() == 1 && ys[0] > boundary, "{lower}: {ys:?} against {boundary}");
    }
    let shared = at("shared curve");
    assert!(
        shared.len() == 2 && shared.iter().any(|y| *y < boundary) && shared.iter().any(|y| *y > boundary)
    );
}

/// The solid, dashed and dotted styles are three different strokes.
#[test]
fn line_styles_differ() {
    use figure::Line;
    let patterns = [Line::Solid, Line::Dashed, Line::Dotted].map(Line::pattern);
    assert!(patterns[0].is_none() && patterns[1].is_some() && patterns[2].is_some());
    assert_ne!(patterns[1], patterns[2]);
}
