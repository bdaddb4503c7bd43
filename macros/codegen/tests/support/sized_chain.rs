// The chain of `n` links that the expansion-time benchmark (`examples/expansion_time.rs`) times and
// the operation-count check (`tests/operations.rs`) counts, declared once so that both measure the
// same chains.

/// The `chain!` input of a fixed-base chain of `n` links of unlike parameters, the first one
/// damped.
pub fn chain(n: usize) -> String {
    let links: Vec<String> = (0..n)
        .map(|i| {
            let eta = if i == 0 { ", eta = 0.002" } else { "" };
            format!("link(E = 70e9, rho = 2700.0, A = {}e-5, l = {}{eta})", 10 - i % 7, 1.0 - 0.05 * i as f64)
        })
        .collect();
    format!("pub struct Arm {{ base: fixed, {} }}", links.join(", "))
}
