//! The exact solution basis of one rod's axial field equation.
//!
//! In the frequency domain each link obeys `U'' + z U = q` with `z = k^2 = rho (w^2 + Omega^2) / E*`
//! (derived per link by the macro). The homogeneous solutions used everywhere are
//!
//! ```text
//! C(z, s) = cos(k s)            C' = -z l S
//! S(z, s) = sin(k s) / (k l)    S' = C / l
//! ```
//!
//! Both are entire functions of `z` (no branch at `z = 0`, real and hyperbolic for `z < 0`), and
//! dimensionless, so boundary systems built from them stay well scaled and pass smoothly through
//! the free rod's drift mode (`z = 0`) and past the critical speed (`z < 0`).

use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::real::c;
use crate::{Complex, Real};

/// Below this `|z s^2|` the basis is evaluated from its Taylor series (error < 1e-25).
pub(crate) const SERIES_LIMIT: f64 = 1e-6;

/// Below this `|z s^2|` the particular solutions `E` and the integrals are evaluated from their
/// series (five terms: the next is below `1e-2^5 / 9!`, under f64's rounding), where the closed
/// forms' `1 / z` would cancel.
const PARTICULAR_SERIES_LIMIT: f64 = 1e-2;

/// A number the rod solvers work in: a [`Real`] (undamped spectra) or a `Complex` of one
/// (complex modulus, receptance).
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Mul<<Self as Scalar>::Real, Output = Self>
    + Add<<Self as Scalar>::Real, Output = Self>
    + PartialEq
{
    /// The real scalar of its parts.
    type Real: Real;
    /// The real number `x`.
    fn real(x: Self::Real) -> Self;
    /// The 1-norm `|re| + |im|`: a magnitude for scaling and singularity tests, within a factor
    /// `sqrt(2)` of the modulus and cheaper.
    fn magnitude(self) -> Self::Real;
    /// The complex conjugate (the number itself for a real).
    fn conj(self) -> Self;
    /// The squared modulus `re^2 + im^2`.
    fn norm_sqr(self) -> Self::Real;
    /// The number as a complex one.
    fn complex(self) -> Complex<Self::Real>;
    /// `(C(z, s), S(z, s))` for a link of length `l`.
    fn basis(z: Self, l: Self::Real, s: Self::Real) -> (Self, Self);
}

impl<T: Real> Scalar for T {
    type Real = T;
    #[inline]
    fn real(x: T) -> Self {
        x
    }
    #[inline]
    fn magnitude(self) -> T {
        self.abs()
    }
    #[inline]
    fn conj(self) -> T {
        self
    }
    #[inline]
    fn norm_sqr(self) -> T {
        self * self
    }
    #[inline]
    fn complex(self) -> Complex<T> {
        Complex::new(self, T::ZERO)
    }
    #[inline]
    fn basis(z: T, l: T, s: T) -> (T, T) {
        let x = z * s * s;
        if x.abs() < c(SERIES_LIMIT) {
            return series(x, s / l);
        }
        if z > T::ZERO {
            // cos(k s), sin(k s) / (k l)
            let k = z.sqrt();
            let (sin, cos) = (k * s).sin_cos();
            (cos, sin / (k * l))
        } else {
            // z = -kappa^2: cosh(kappa s), sinh(kappa s) / (kappa l)
            let kappa = (-z).sqrt();
            ((kappa * s).cosh(), (kappa * s).sinh() / (kappa * l))
        }
    }
}

impl<T: Real> Scalar for Complex<T> {
    type Real = T;
    #[inline]
    fn real(x: T) -> Self {
        Complex::new(x, T::ZERO)
    }
    #[inline]
    fn magnitude(self) -> T {
        self.re.abs() + self.im.abs()
    }
    #[inline]
    fn conj(self) -> Self {
        Complex::new(self.re, -self.im)
    }
    #[inline]
    fn norm_sqr(self) -> T {
        self.re * self.re + self.im * self.im
    }
    #[inline]
    fn complex(self) -> Complex<T> {
        self
    }
    #[inline]
    fn basis(z: Self, l: T, s: T) -> (Self, Self) {
        if z.im == T::ZERO {
            // Undamped at a real frequency: real arithmetic (no hyperbolic parts to compute).
            let (c, sb) = T::basis(z.re, l, s);
            return (Complex::new(c, T::ZERO), Complex::new(sb, T::ZERO));
        }
        let x = z * (s * s);
        if x.magnitude() < c(SERIES_LIMIT) {
            return series(x, s / l);
        }
        let k = csqrt(z);
        let ks = k * s;
        // cos(a + ib) = cos a cosh b - i sin a sinh b;  sin(a + ib) = sin a cosh b + i cos a sinh b
        let (sa, ca) = ks.re.sin_cos();
        let (sb, cb) = ks.im.sinh_cosh();
        let cos = Complex::new(ca * cb, -sa * sb);
        let sin = Complex::new(sa * cb, ca * sb);
        (cos, sin / (k * l))
    }
}

/// `sum_{n < TERMS} (-x)^n / (first + 2n)!`, by Horner: every small-argument series of the basis
/// and its particular solutions has this form (`C: first 0`, `S: 1`, `D: 2`, `E, int D: 3`,
/// `int E: 4`).
#[inline]
fn factorial_series<S: Scalar, const TERMS: usize>(x: S, first: usize) -> S {
    // In the scalar itself (`f32`'s coefficients in `f32`: no double-precision arithmetic).
    let count = |k: usize| S::Real::from_usize(k);
    let mut coefficients = [S::Real::ZERO; TERMS];
    let mut c = (1..=first).fold(S::Real::ONE, |acc, k| acc / count(k));
    for (n, slot) in coefficients.iter_mut().enumerate() {
        *slot = c;
        let m = first + 2 * n;
        c = -c / count((m + 1) * (m + 2));
    }
    coefficients.iter().rev().fold(S::real(S::Real::ZERO), |acc, &c| acc * x + S::real(c))
}

/// `C = 1 - x/2 + x^2/24 - x^3/720`, `S = (s/l)(1 - x/6 + x^2/120 - x^3/5040)` with `x = z s^2`.
#[inline]
fn series<S: Scalar>(x: S, s_over_l: S::Real) -> (S, S) {
    (factorial_series::<S, 4>(x, 0), factorial_series::<S, 4>(x, 1) * s_over_l)
}

/// Principal square root of a complex number, without cancellation: the larger of the two
/// parts comes from `sqrt((r + |re|) / 2)`, the other from `im / (2 * that)` (the form
/// `sqrt((r - re) / 2)` would lose `im` entirely near the positive real axis).
#[inline]
pub fn csqrt<T: Real>(z: Complex<T>) -> Complex<T> {
    let size = z.re.abs().max(z.im.abs());
    // The plain modulus where its squares cannot overflow or underflow.
    let r = if size > T::SAFE_SQUARE_MIN && size < T::SAFE_SQUARE_MAX {
        (z.re * z.re + z.im * z.im).sqrt()
    } else {
        z.re.hypot(z.im)
    };
    if r == T::ZERO {
        return Complex::new(T::ZERO, T::ZERO);
    }
    let t = (T::HALF * (r + z.re.abs())).sqrt();
    if z.re >= T::ZERO {
        Complex::new(t, z.im / (T::TWO * t))
    } else {
        Complex::new(z.im.abs() / (T::TWO * t), if z.im < T::ZERO { -t } else { t })
    }
}

/// The four end values `[U(0), U'(0), U(l), U'(l)]` of the basis functions `C` and `S`, as the
/// columns of a 4x2 table: the boundary functionals derived by the macro act on these.
/// `(c, s)` are the tip values `S::basis(z, l, l)`.
#[inline]
pub fn end_values<S: Scalar>(z: S, l: S::Real, (c, s): (S, S)) -> [[S; 2]; 4] {
    let (zero, one) = (S::real(S::Real::ZERO), S::Real::ONE);
    [
        [S::real(one), zero],          // C(0) = 1, S(0) = 0
        [zero, S::real(one / l)],      // C'(0) = 0, S'(0) = 1 / l
        [c, s],                        // C(l), S(l)
        [-(z * s) * l, c * (one / l)], // C'(l) = -z l S(l), S'(l) = C(l) / l
    ]
}

/// The particular solution of `U'' + z U = 1` with `U(0) = U'(0) = 0`,
/// `D(s) = (1 - C(s)) / z`, and its slope `D'(s) = l S(s)`, from the basis `(C(s), S(s))` at
/// `s` (entire in `z`, like the basis). Since `1 - C^2 = z l^2 S^2`, `D = l^2 S^2 / (1 + C)`,
/// free of the cancellation `1 - C` suffers for small `k s`; where `1 + C` is small instead
/// (`k s` near `pi`), `1 - C` is near 2 and the first form is exact. No further trigonometry.
#[inline]
pub fn particular<S: Scalar>(z: S, l: S::Real, (c, sb): (S, S)) -> (S, S) {
    let one = S::real(S::Real::ONE);
    let d = if (one + c).magnitude() >= S::Real::ONE { sb * sb * (l * l) / (one + c) } else { (one - c) / z };
    (d, sb * l)
}

/// The particular solution of `U'' + z U = s` with `U(0) = U'(0) = 0`,
/// `E(s) = (s - l S(s)) / z` (series `s^3/6 - z s^5/120 + ...` for small `z s^2`; `E' = D`), and
/// its integral over `[0, l]`, `(l^2/2 - D(l)) / z` (series `l^4/24 - z l^6/720 + ...`).
#[inline]
pub fn cubic<S: Scalar>(z: S, l: S::Real, s: S::Real, basis_s: S, d_l: S) -> (S, S) {
    let x = z * (s * s);
    let e = if x.magnitude() < c(PARTICULAR_SERIES_LIMIT) {
        factorial_series::<S, 5>(x, 3) * (s * s * s)
    } else {
        (S::real(s) - basis_s * l) / z
    };
    let y = z * (l * l);
    let int_e = if y.magnitude() < c(PARTICULAR_SERIES_LIMIT) {
        factorial_series::<S, 5>(y, 4) * (l * l * l * l)
    } else {
        (S::real(S::Real::HALF * l * l) - d_l) / z
    };
    (e, int_e)
}

/// `(int C, int S, int D)` over `[0, l]`, given the tip values `(C(l), S(l))` and `D(l)`:
/// `int C = l S(l)`, `int S = D(l) / l`, `int D = l (1 - S(l)) / z` (series for small `z l^2`).
#[inline]
pub fn integrals<S: Scalar>(z: S, l: S::Real, (_, s): (S, S), d_tip: S) -> (S, S, S) {
    let x = z * (l * l);
    let int_d = if x.magnitude() < c(PARTICULAR_SERIES_LIMIT) {
        factorial_series::<S, 5>(x, 3) * (l * l * l)
    } else {
        (S::real(S::Real::ONE) - s) * l / z
    };
    (s * l, d_tip * (S::Real::ONE / l), int_d)
}

// The unit tests check the algorithms at double precision's tolerances.
#[cfg(test)]
mod tests {
    use super::*;

    type Real = f64;

    #[test]
    fn basis_matches_trigonometric_and_hyperbolic_forms() {
        let l = 0.8;
        for &(z, s) in &[(25.0, 0.3), (-16.0, 0.7), (1e-9, 0.5), (400.0, 0.8)] {
            let (c, sb) = Real::basis(z, l, s);
            let (ce, se) = if z > 0.0 {
                let k = z.sqrt();
                ((k * s).cos(), (k * s).sin() / (k * l))
            } else {
                let k = (-z).sqrt();
                ((k * s).cosh(), (k * s).sinh() / (k * l))
            };
            assert!((c - ce).abs() < 1e-13 && (sb - se).abs() < 1e-13, "z = {z}");
        }
    }

    #[test]
    fn factorial_series_are_the_taylor_coefficients() {
        let x = 0.37;
        assert!(
            (factorial_series::<Real, 4>(x, 0) - (1.0 - x / 2.0 + x * x / 24.0 - x * x * x / 720.0)).abs()
                < 1e-15
        );
        let want =
            1.0 / 24.0 - x / 720.0 + x * x / 40320.0 - x * x * x / 3628800.0 + x * x * x * x / 479001600.0;
        assert!((factorial_series::<Real, 5>(x, 4) - want).abs() < 1e-17);
        // cos(k s) = C: the 4-term series at x = (k s)^2 = 1e-6 is exact to roundoff.
        assert!((factorial_series::<Real, 4>(1e-6, 0) - 1e-3f64.cos()).abs() < 1e-16);
    }

    #[test]
    fn complex_square_root_is_accurate_near_the_real_axis() {
        for &(re, im) in
            &[(4.0f64, 1e-12f64), (4.0, -3e-9), (-9.0, 1e-10), (-9.0, -2e-14), (0.0, 2.0), (1e8, 1.0)]
        {
            let z = Complex::new(re, im);
            let k = csqrt(z);
            let back = k * k;
            assert!((back.re - re).abs() <= 1e-15 * re.abs().max(1.0), "{z}: {k}");
            assert!((back.im - im).abs() <= 1e-15 * im.abs().max(1e-300), "{z}: {k} squared {back}");
            assert!(k.re >= 0.0);
        }
    }

    #[test]
    fn sinh_cosh_from_one_exponential_match_the_library() {
        for &x in &[-40.0f64, -3.0, -0.7, -0.5, -0.49, -1e-3, -1e-12, 0.0, 1e-12, 1e-3, 0.3, 0.5, 2.0, 30.0] {
            let (s, c) = crate::Real::sinh_cosh(x);
            let (ws, wc) = (x.sinh(), x.cosh());
            assert!(
                (s - ws).abs() <= 2.0 * Real::EPSILON * ws.abs()
                    && (c - wc).abs() <= 2.0 * Real::EPSILON * wc,
                "{x}: {s} {c}"
            );
        }
    }

    /// Simpson's weight of node `i` of `n` (even) panels, over the panel width.
    fn simpson_weight(i: usize, n: usize) -> Real {
        (if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        }) / 3.0
    }

    #[test]
    fn particular_solution_and_integrals_match_quadrature() {
        let l = 0.7;
        for &z in &[30.0f64, -20.0, 1e-9, 250.0] {
            let zc = Complex::new(z, 0.01 * z);
            let (c, s) = Complex::basis(zc, l, l);
            let (d, _) = particular(zc, l, (c, s));
            // D = (1 - C) / z where that is well conditioned.
            if z.abs() > 1.0 {
                assert!((d - (Complex::new(1.0, 0.0) - c) / zc).magnitude() < 1e-13);
            }
            let (ic, is, id) = integrals(zc, l, (c, s), d);
            // Simpson's rule with 2000 panels.
            let n = 2000;
            let h = l / n as Real;
            let mut acc = [Complex::new(0.0, 0.0); 3];
            for i in 0..=n {
                let (x, weight) = (i as Real * h, simpson_weight(i, n) * h);
                let (cx, sx) = Complex::basis(zc, l, x);
                let (dx, _) = particular(zc, l, (cx, sx));
                for (a, v) in acc.iter_mut().zip([cx, sx, dx]) {
                    *a += v * weight;
                }
            }
            // E(s) and its integral, by the same rule.
            let (_, int_e) = cubic(zc, l, l, s, d);
            let mut acc_e = Complex::new(0.0, 0.0);
            for i in 0..=n {
                let (x, weight) = (i as Real * h, simpson_weight(i, n) * h);
                let (_, sx) = Complex::basis(zc, l, x);
                acc_e += cubic(zc, l, x, sx, d).0 * weight;
            }
            assert!((int_e - acc_e).magnitude() < 1e-10 * acc_e.magnitude(), "z {z}: {int_e} vs {acc_e}");
            for (got, want) in [ic, is, id].into_iter().zip(acc) {
                assert!(
                    (got - want).magnitude() < 1e-10 * want.magnitude().max(1e-3),
                    "z {z}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn complex_basis_agrees_with_real_on_the_real_axis_and_the_wronskian_holds() {
        let l = 1.3;
        for &z in &[37.0, -12.0, 1e-8] {
            let (c, s) = Real::basis(z, l, 1.1);
            let (cc, sc) = Complex::basis(Complex::new(z, 0.0), l, 1.1);
            assert!((cc.re - c).abs() < 1e-13 && (sc.re - s).abs() < 1e-13);
            assert!(cc.im.abs() < 1e-15 && sc.im.abs() < 1e-15);
        }
        // C^2 + z l^2 S^2 = cos^2 + sin^2 = 1 holds for complex z too.
        let z = Complex::new(50.0, -0.3);
        let (c, s) = Complex::basis(z, l, 0.9);
        let w = c * c + z * s * s * (l * l);
        assert!((w - Complex::new(1.0, 0.0)).magnitude() < 1e-12);
    }
}
