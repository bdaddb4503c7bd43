//! Expansion time of `chain!` per chain size, in the profile it is run in (the dev profile by
//! default, as users build the macro): `cargo run -p transflex-codegen --example expansion_time
//! [links ...]`. Each size is expanded a few times and the fastest run printed, with the growth
//! exponent between consecutive sizes.
//!
//! The escaping of the equations' string literals runs in the macro's own code, unoptimised, inside
//! a compiler as here (about a quarter of the expansion's instructions in `rustc` at 6 links); it
//! grows with the text the report prints rather than with the derivation, so the time it takes is
//! measured apart and the expansion is also given without it.

use std::str::FromStr;
use std::time::{Duration, Instant};

#[path = "../tests/support/sized_chain.rs"]
mod sized_chain;
use sized_chain::chain;

/// The fastest of `runs` runs of `f`.
fn fastest(runs: usize, mut f: impl FnMut() -> Duration) -> Duration {
    (0..runs).map(|_| f()).min().unwrap_or_default()
}

/// `(expansion, of which the escaping of the equations' string literals)`.
fn time(n: usize, runs: usize) -> (Duration, Duration) {
    let src = chain(n);
    let expansion = fastest(runs, || {
        let tokens = proc_macro2::TokenStream::from_str(&src).unwrap();
        let start = Instant::now();
        let out = transflex_codegen::expand(tokens);
        let elapsed = start.elapsed();
        assert!(!out.to_string().contains("compile_error"), "{n} links: {out}");
        elapsed
    });
    let (chain, d) = transflex_codegen::derive_source(&src).unwrap();
    let reports = [
        transflex_codegen::report::text(&chain, &d),
        transflex_codegen::report::latex_report(&chain, &d),
        transflex_codegen::report::html(&chain, &d),
    ];
    let escaping = fastest(runs, || {
        let start = Instant::now();
        for r in &reports {
            std::hint::black_box(proc_macro2::Literal::string(r));
        }
        start.elapsed()
    });
    (expansion, escaping)
}

fn main() {
    let sizes: Vec<usize> = std::env::args().skip(1).map(|a| a.parse().expect("a number of links")).collect();
    let sizes = if sizes.is_empty() { vec![1, 2, 3, 4, 6, 8, 12] } else { sizes };
    println!("links   expansion  (exponent)   escaping   without it  (exponent)");
    let mut previous: Option<(usize, f64, f64)> = None;
    for n in sizes {
        let (total, escaping) = time(n, if n <= 6 { 5 } else { 3 });
        let (total, escaping) = (total.as_secs_f64(), escaping.as_secs_f64());
        let without = (total - escaping).max(0.0);
        let exponent = |now: f64, before: f64, m: usize| (now / before).ln() / (n as f64 / m as f64).ln();
        let (e_total, e_without) = previous.map_or((String::new(), String::new()), |(m, t, w)| {
            (format!("({:.2})", exponent(total, t, m)), format!("({:.2})", exponent(without, w, m)))
        });
        println!(
            "{n:>5} {:>9.1} ms {e_total:>8} {:>8.1} ms {:>9.1} ms {e_without:>8}",
            total * 1e3,
            escaping * 1e3,
            without * 1e3
        );
        previous = Some((n, total, without));
    }
}
