//! Eigenvalues of a self-adjoint boundary problem, none missed and none spurious.
//!
//! The eigen-parameter is `lambda = w^2`. A counting function `J(lambda)` (the number of
//! eigenvalues strictly below `lambda`, from the Wittrick-Williams theorem) isolates the n-th
//! eigenvalue by bisection; a sign change of the (entire) characteristic determinant inside the
//! isolating bracket then refines it by the Illinois variant of regula falsi.

use crate::Error;

/// Iteration budget of every search loop.
const MAX_STEPS: usize = 400;

/// The `n`-th eigenvalue (0-based, ascending, counted from the most negative), given the counting
/// function `count(lambda) = #{eigenvalues < lambda}` and the characteristic function whose
/// simple zeros are the eigenvalues. `lo` is a value with `count(lo) <= n` (a hint: it is lowered
/// until that holds), `scale` a positive magnitude to start the upper search from.
pub fn nth_eigenvalue(
    count: impl Fn(f64) -> usize,
    characteristic: impl Fn(f64) -> f64,
    n: usize,
    mut lo: f64,
    scale: f64,
) -> Result<f64, Error> {
    let mut step = scale.abs().max(f64::MIN_POSITIVE);
    let mut steps = 0;
    while count(lo) > n {
        lo -= step;
        step *= 2.0;
        steps += 1;
        if steps > MAX_STEPS || !lo.is_finite() {
            return Err(Error::NoConvergence);
        }
    }
    let mut step = scale.abs().max(f64::MIN_POSITIVE);
    let mut hi = lo + step;
    while count(hi) <= n {
        lo = hi;
        step *= 2.0;
        hi += step;
        steps += 1;
        if steps > MAX_STEPS || !hi.is_finite() {
            return Err(Error::NoConvergence);
        }
    }
    // Now count(lo) <= n < count(hi). Shrink until the bracket holds eigenvalue n alone.
    let (mut c_lo, mut c_hi) = (count(lo), count(hi));
    while c_lo != n || c_hi != n + 1 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return Ok(mid); // coincident eigenvalues, resolved to the last bit
        }
        let c = count(mid);
        if c > n {
            hi = mid;
            c_hi = c;
        } else {
            lo = mid;
            c_lo = c;
        }
        steps += 1;
        if steps > MAX_STEPS {
            return Err(Error::NoConvergence);
        }
    }
    Ok(refine(&count, &characteristic, n, lo, hi))
}

/// Illinois regula falsi on the characteristic function inside an isolating bracket, with a
/// bisection on the count wherever the determinant gives no sign change.
fn refine(
    count: &impl Fn(f64) -> usize,
    characteristic: &impl Fn(f64) -> f64,
    n: usize,
    mut a: f64,
    mut b: f64,
) -> f64 {
    let (mut fa, mut fb) = (characteristic(a), characteristic(b));
    let mut side = 0i8;
    for _ in 0..MAX_STEPS {
        if b - a <= 4.0 * f64::EPSILON * a.abs().max(b.abs()) {
            break;
        }
        let x = if fa.is_finite() && fb.is_finite() && fa.signum() != fb.signum() {
            let x = (a * fb - b * fa) / (fb - fa);
            if x > a && x < b { x } else { 0.5 * (a + b) }
        } else {
            0.5 * (a + b)
        };
        let fx = characteristic(x);
        if fx == 0.0 {
            return x;
        }
        // Stay on the count's side of truth: the eigenvalue lies where count jumps n -> n + 1.
        if count(x) > n {
            b = x;
            fb = fx;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        } else {
            a = x;
            fa = fx;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        }
    }
    if fa.abs() < fb.abs() { a } else { b }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn finds_each_eigenvalue_of_a_known_spectrum_in_order() {
        // Eigenvalues lambda_n = ((2n + 1) pi / 2)^2 - 3, shifted below zero for n = 0 when it is.
        let shift = 3.0;
        let count = |lam: f64| {
            let z = lam + shift;
            if z <= 0.0 { 0 } else { libm::floor(libm::sqrt(z) / PI + 0.5) as usize }
        };
        let characteristic = |lam: f64| libm::cos(libm::sqrt((lam + shift).max(0.0)));
        for n in 0..20 {
            let exact = ((2 * n + 1) as f64 * PI / 2.0).powi(2) - shift;
            let got = nth_eigenvalue(count, characteristic, n, -10.0, 1.0).unwrap();
            assert!((got - exact).abs() <= 1e-13 * exact.abs().max(1.0), "n = {n}: {got} vs {exact}");
        }
    }
}
