//! Expansion time of `chain!` per chain size, in the profile it is run in (the dev profile by
//! default, as users build the macro): `cargo run -p transflex-codegen --example expansion_time
//! [links ...]`. Each size is expanded a few times and the fastest run printed, with the growth
//! exponent between consecutive sizes.

use std::str::FromStr;
use std::time::{Duration, Instant};

/// A chain of `n` links of varied parameters, the first one damped.
fn chain(n: usize) -> String {
    let links: Vec<String> = (0..n)
        .map(|i| {
            let eta = if i == 0 { ", eta = 0.002" } else { "" };
            format!("link(E = 70e9, rho = 2700.0, A = {}e-5, l = {}{eta})", 10 - i % 7, 1.0 - 0.05 * i as f64)
        })
        .collect();
    format!("pub struct Arm {{ base: fixed, {} }}", links.join(", "))
}

fn time(n: usize, runs: usize) -> Duration {
    let src = chain(n);
    (0..runs)
        .map(|_| {
            let tokens = proc_macro2::TokenStream::from_str(&src).unwrap();
            let start = Instant::now();
            let out = transflex_codegen::expand(tokens);
            let elapsed = start.elapsed();
            assert!(!out.to_string().contains("compile_error"), "{n} links: {out}");
            elapsed
        })
        .min()
        .unwrap_or_default()
}

fn main() {
    let sizes: Vec<usize> = std::env::args().skip(1).map(|a| a.parse().expect("a number of links")).collect();
    let sizes = if sizes.is_empty() { vec![1, 2, 3, 4, 6, 8, 12] } else { sizes };
    let mut previous: Option<(usize, f64)> = None;
    for n in sizes {
        let t = time(n, if n <= 6 { 5 } else { 2 }).as_secs_f64();
        let growth = previous
            .map(|(m, s)| format!("  exponent {:.2}", (t / s).ln() / (n as f64 / m as f64).ln()))
            .unwrap_or_default();
        println!("{n:>3} links  {:>9.2} ms{growth}", t * 1e3);
        previous = Some((n, t));
    }
}
