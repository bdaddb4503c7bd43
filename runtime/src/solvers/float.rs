//! Float functions in the solvers' scalar: `std` when it is on, `libm` otherwise.

use super::Real;

macro_rules! unary {
    ($($(#[$doc:meta])* $name:ident),*) => {$(
        $(#[$doc])*
        #[inline]
        pub fn $name(x: Real) -> Real {
            #[cfg(feature = "std")]
            {
                x.$name()
            }
            #[cfg(not(feature = "std"))]
            {
                libm::Libm::<Real>::$name(x)
            }
        }
    )*};
}
unary!(
    /// Square root.
    sqrt,
    /// Sine.
    sin,
    /// Cosine.
    cos,
    /// Tangent.
    tan,
    /// Hyperbolic sine.
    sinh,
    /// Hyperbolic cosine.
    cosh,
    /// Inverse hyperbolic tangent.
    atanh,
    /// Exponential.
    exp,
    /// Round toward negative infinity.
    floor,
    /// Round toward positive infinity.
    ceil
);

/// `(sin x, cos x)` in one evaluation (libm's, also with `std`: the standard library's
/// `sin_cos` makes two calls and measured 1.2 times slower here).
#[inline]
pub fn sin_cos(x: Real) -> (Real, Real) {
    libm::Libm::<Real>::sincos(x)
}

/// `(sinh x, cosh x)` from one exponential (`expm1` near zero, where `e^x - e^-x` would
/// cancel).
#[inline]
pub fn sinh_cosh(x: Real) -> (Real, Real) {
    if x.abs() < 0.5 {
        let m = libm::Libm::<Real>::expm1(x);
        // sinh = (m + m / (m + 1)) / 2, cosh = 1 + m^2 / (2 (m + 1))
        let inverse = 1.0 / (m + 1.0);
        (0.5 * (m + m * inverse), 1.0 + 0.5 * m * m * inverse)
    } else {
        let e = libm::Libm::<Real>::exp(x.abs());
        let (s, c) = (0.5 * (e - 1.0 / e), 0.5 * (e + 1.0 / e));
        (if x < 0.0 { -s } else { s }, c)
    }
}

/// Four-quadrant arctangent of `y / x`.
#[inline]
pub fn atan2(y: Real, x: Real) -> Real {
    #[cfg(feature = "std")]
    {
        y.atan2(x)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::Libm::<Real>::atan2(y, x)
    }
}

/// `sqrt(x^2 + y^2)` without overflow.
#[inline]
pub fn hypot(x: Real, y: Real) -> Real {
    #[cfg(feature = "std")]
    {
        x.hypot(y)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::Libm::<Real>::hypot(x, y)
    }
}
