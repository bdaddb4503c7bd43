//! The steady state of a fixed-free rod rotating at `Omega` (MODEL section 5), written without
//! cancellation so that it is a reference to 1e-15 at any rate down to 0:
//! `u(s) = sin(beta s) / (beta cos(beta l)) - s = [s (sinc(beta s) - 1) + 2 s sin^2(beta l / 2)] / cos(beta l)`
//! and the root force `E A (1 / cos(beta l) - 1) = E A 2 sin^2(beta l / 2) / cos(beta l)`, `beta = Omega / c`.

#![allow(dead_code, reason = "each test takes the parts it needs")]

/// `sin(x) / x - 1`, by its series where the direct form cancels.
fn sinc_minus_one(x: f64) -> f64 {
    if x.abs() > 0.5 {
        return x.sin() / x - 1.0;
    }
    // sum_{n >= 1} (-x^2)^n / (2n + 1)!
    let (mut term, mut sum) = (1.0, 0.0);
    for n in 1..12 {
        term *= -x * x / ((2 * n) as f64 * (2 * n + 1) as f64);
        sum += term;
    }
    sum
}

/// `u(s)`, m, for `beta = Omega / c` (1/m) on a rod of length `l`.
pub fn displacement(beta: f64, l: f64, s: f64) -> f64 {
    let half = (0.5 * beta * l).sin();
    (s * sinc_minus_one(beta * s) + 2.0 * s * half * half) / (beta * l).cos()
}

/// `u'(0) = 1 / cos(beta l) - 1`: the root force over `E A`.
pub fn root_strain(beta: f64, l: f64) -> f64 {
    let half = (0.5 * beta * l).sin();
    2.0 * half * half / (beta * l).cos()
}

/// `u'(s) = cos(beta s) / cos(beta l) - 1`, written as a product without cancellation: the axial
/// stress over `E`.
pub fn strain(beta: f64, l: f64, s: f64) -> f64 {
    2.0 * (0.5 * beta * (l + s)).sin() * (0.5 * beta * (l - s)).sin() / (beta * l).cos()
}
