//! The measured figures the documents quote: a test prints each as one line `figure NAME VALUE`
//! on stderr, and `scripts/figures.py tests` (which runs the suite with `--nocapture`) writes
//! VALUE into every `<!--fig NAME-->VALUE<!--/fig-->` of docs/verification.md. NAME is dotted
//! and stable (`file.check.quantity`); VALUE is formatted as the document writes it (`{:.1e}`
//! for an error, a plain count for a count), so that no figure is copied into a document by hand.

/// Prints the figure `name` with its value, as the documents write it.
pub fn figure(name: &str, value: impl std::fmt::Display) {
    // One line, written whole: tests running side by side do not split it.
    let line = format!("figure {name} {value}");
    eprintln!("{line}");
}

/// A list of errors as the documents write one (`8.3e-7, 1.3e-8, 2.1e-10`).
#[allow(dead_code, reason = "each test binary uses some of the helpers")]
pub fn errors(values: &[f64]) -> String {
    values.iter().map(|e| format!("{e:.1e}")).collect::<Vec<_>>().join(", ")
}

/// Convergence orders as the documents write them, to `decimals` places (`1.94, 2.07`).
#[allow(dead_code, reason = "each test binary uses some of the helpers")]
pub fn orders(values: &[f64], decimals: usize) -> String {
    values.iter().map(|order| format!("{order:.decimals$}")).collect::<Vec<_>>().join(", ")
}

/// An error as the documents write one, `0` where it is exactly zero (`0.0e0` otherwise).
#[allow(dead_code, reason = "each test binary uses some of the helpers")]
pub fn error(value: f64) -> String {
    if value == 0.0 { "0".to_string() } else { format!("{value:.1e}") }
}
