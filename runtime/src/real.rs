//! The scalar of a computation, `f64` or `f32`: what the pose, the frequency and every result of
//! a solver are given in, and everything the solvers need to know of it.
//!
//! The solvers are written once, generic over `T: Real`; monomorphisation gives each precision
//! its own code. What differs between the precisions is here and nowhere else: the float
//! functions (the standard library's with `std`, `libm`'s without) and the table of tolerances,
//! one row per decision with its value in each precision side by side.

use core::fmt;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// Defines [`Real`] with the tolerance table `$name: $ty = $double, $single`, and its two
/// implementations, so that every row is declared once with both of its values.
macro_rules! scalar {
    ($($(#[$doc:meta])* $name:ident: $ty:ty = $double:expr, $single:expr;)*) => {
        /// `f64` or `f32` (sealed). Every generated solver is generic over it: a pose and
        /// frequency in `f32` run every computation in single precision, for the FPU of a
        /// Cortex-M4F.
        ///
        /// It carries the float functions the solvers call and their tolerances (the associated
        /// constants below), each with its value in this precision.
        pub trait Real:
            Copy
            + PartialOrd
            + fmt::Debug
            + fmt::Display
            + fmt::LowerExp
            + num_traits::NumAssign
            + Default
            + Add<Output = Self>
            + Sub<Output = Self>
            + Mul<Output = Self>
            + Div<Output = Self>
            + Neg<Output = Self>
            + sealed::Sealed
            + 'static
        {
            /// Zero.
            const ZERO: Self;
            /// One.
            const ONE: Self;
            /// One half.
            const HALF: Self;
            /// Two.
            const TWO: Self;
            /// pi.
            const PI: Self;
            /// The machine epsilon: the gap between 1 and the next value.
            const EPSILON: Self;
            /// The least positive normal value.
            const MIN_POSITIVE: Self;
            /// The largest finite value.
            const MAX: Self;
            /// Positive infinity.
            const INFINITY: Self;
            /// Negative infinity.
            const NEG_INFINITY: Self;
            /// Not a number.
            const NAN: Self;

            /// `x` rounded to this scalar.
            fn from_f64(x: f64) -> Self;
            /// The value in `f64` (exact).
            fn to_f64(self) -> f64;
            /// `n` rounded to this scalar.
            fn from_usize(n: usize) -> Self;
            /// The value truncated toward zero to a count, saturating (NaN and negative values
            /// give 0, values beyond `usize::MAX` give `usize::MAX`).
            fn to_usize(self) -> usize;
            /// Whether every nonzero magnitude in `[least, largest]` is a normal number of this
            /// scalar: a chain whose derived constants span such a range is solved in it.
            #[inline(always)]
            fn holds([least, largest]: [f64; 2]) -> bool {
                least >= Self::MIN_POSITIVE.to_f64() && largest <= Self::MAX.to_f64()
            }

            /// Whether the value is neither infinite nor NaN.
            fn is_finite(self) -> bool;
            /// Whether the value is NaN.
            fn is_nan(self) -> bool;
            /// `|x|`.
            fn abs(self) -> Self;
            /// The larger of two values (the other where one is NaN).
            fn max(self, other: Self) -> Self;
            /// The smaller of two values (the other where one is NaN).
            fn min(self, other: Self) -> Self;
            /// `1` with the sign of the value (of `-0` too), NaN for NaN.
            fn signum(self) -> Self;
            /// Square root.
            fn sqrt(self) -> Self;
            /// Sine.
            fn sin(self) -> Self;
            /// Cosine.
            fn cos(self) -> Self;
            /// Tangent.
            fn tan(self) -> Self;
            /// Hyperbolic sine.
            fn sinh(self) -> Self;
            /// Hyperbolic cosine.
            fn cosh(self) -> Self;
            /// Inverse hyperbolic tangent.
            fn atanh(self) -> Self;
            /// Exponential.
            fn exp(self) -> Self;
            /// `e^x - 1`, accurate near zero.
            fn exp_m1(self) -> Self;
            /// Round toward negative infinity.
            fn floor(self) -> Self;
            /// Round toward positive infinity.
            fn ceil(self) -> Self;
            /// Four-quadrant arctangent of `self / x`.
            fn atan2(self, x: Self) -> Self;
            /// `sqrt(x^2 + y^2)` without overflow.
            fn hypot(self, y: Self) -> Self;
            /// `(sin x, cos x)` in one evaluation (`libm`'s, also with `std`: the standard
            /// library's `sin_cos` makes two calls and measured slower).
            fn sin_cos(self) -> (Self, Self);
            /// `(sinh x, cosh x)` from one exponential (`exp_m1` near zero, where `e^x - e^-x`
            /// would cancel).
            #[inline]
            fn sinh_cosh(self) -> (Self, Self) {
                let x = self;
                if x.abs() < Self::HALF {
                    let m = x.exp_m1();
                    // sinh = (m + m / (m + 1)) / 2, cosh = 1 + m^2 / (2 (m + 1))
                    let inverse = Self::ONE / (m + Self::ONE);
                    (Self::HALF * (m + m * inverse), Self::ONE + Self::HALF * m * m * inverse)
                } else {
                    let e = x.abs().exp();
                    let (s, c) = (Self::HALF * (e - Self::ONE / e), Self::HALF * (e + Self::ONE / e));
                    (if x < Self::ZERO { -s } else { s }, c)
                }
            }

            $($(#[$doc])* const $name: $ty;)*
        }

        impl Real for f64 {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const HALF: Self = 0.5;
            const TWO: Self = 2.0;
            const PI: Self = core::f64::consts::PI;
            const EPSILON: Self = f64::EPSILON;
            const MIN_POSITIVE: Self = f64::MIN_POSITIVE;
            const MAX: Self = f64::MAX;
            const INFINITY: Self = f64::INFINITY;
            const NEG_INFINITY: Self = f64::NEG_INFINITY;
            const NAN: Self = f64::NAN;
            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self
            }
            #[inline(always)]
            fn from_usize(n: usize) -> Self {
                n as f64
            }
            #[inline(always)]
            fn to_usize(self) -> usize {
                self as usize
            }
            float_functions!(f64);
            $(const $name: $ty = $double;)*
        }

        impl Real for f32 {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const HALF: Self = 0.5;
            const TWO: Self = 2.0;
            const PI: Self = core::f32::consts::PI;
            const EPSILON: Self = f32::EPSILON;
            const MIN_POSITIVE: Self = f32::MIN_POSITIVE;
            const MAX: Self = f32::MAX;
            const INFINITY: Self = f32::INFINITY;
            const NEG_INFINITY: Self = f32::NEG_INFINITY;
            const NAN: Self = f32::NAN;
            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as f32
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                f64::from(self)
            }
            #[inline(always)]
            fn from_usize(n: usize) -> Self {
                n as f32
            }
            #[inline(always)]
            fn to_usize(self) -> usize {
                self as usize
            }
            float_functions!(f32);
            $(const $name: $ty = $single;)*
        }
    };
}

/// The float functions of one scalar: `core`'s where it has them, otherwise the standard
/// library's with `std` and `libm`'s without.
macro_rules! float_functions {
    ($t:ty) => {
        #[inline(always)]
        fn is_finite(self) -> bool {
            <$t>::is_finite(self)
        }
        #[inline(always)]
        fn is_nan(self) -> bool {
            <$t>::is_nan(self)
        }
        #[inline(always)]
        fn abs(self) -> Self {
            <$t>::abs(self)
        }
        #[inline(always)]
        fn max(self, other: Self) -> Self {
            <$t>::max(self, other)
        }
        #[inline(always)]
        fn min(self, other: Self) -> Self {
            <$t>::min(self, other)
        }
        #[inline(always)]
        fn signum(self) -> Self {
            <$t>::signum(self)
        }
        float_functions!(@library $t; sqrt, sin, cos, tan, sinh, cosh, atanh, exp, floor, ceil);
        #[inline]
        fn exp_m1(self) -> Self {
            libm::Libm::<$t>::expm1(self)
        }
        #[inline]
        fn atan2(self, x: Self) -> Self {
            #[cfg(feature = "std")]
            {
                <$t>::atan2(self, x)
            }
            #[cfg(not(feature = "std"))]
            {
                libm::Libm::<$t>::atan2(self, x)
            }
        }
        #[inline]
        fn hypot(self, y: Self) -> Self {
            #[cfg(feature = "std")]
            {
                <$t>::hypot(self, y)
            }
            #[cfg(not(feature = "std"))]
            {
                libm::Libm::<$t>::hypot(self, y)
            }
        }
        #[inline]
        fn sin_cos(self) -> (Self, Self) {
            libm::Libm::<$t>::sincos(self)
        }
    };
    (@library $t:ty; $($name:ident),*) => {$(
        #[inline]
        fn $name(self) -> Self {
            #[cfg(feature = "std")]
            {
                <$t>::$name(self)
            }
            #[cfg(not(feature = "std"))]
            {
                libm::Libm::<$t>::$name(self)
            }
        }
    )*};
}

scalar! {
    /// Numbers between this and `SAFE_SQUARE_MAX` square without overflow or underflow.
    SAFE_SQUARE_MIN: Self = 1e-150, 1e-18;
    /// See `SAFE_SQUARE_MIN`.
    SAFE_SQUARE_MAX: Self = 1e150, 1e18;
    /// Relative pivot below which a boundary system counts as singular (the response is
    /// unbounded): a few hundred units of rounding in f64, where a pivot that small is rounding
    /// left of a cancelled one; in f32 the same rounding is relatively larger.
    SINGULAR_PIVOT: Self = 1e-13, 5e-5;
    /// Amplification of rounding (a pivot's cancellation times a tip value's) beyond which the
    /// transfer solve hands over to the whole system: past it the sweep keeps fewer than half
    /// of the precision's digits.
    TRANSFER_LOSS: Self = 1e7, 3e2;
    /// Relative size, against the first clamped eigenvalue `(pi c / l)^2`, below which an
    /// eigenvalue `lambda = w^2` counts as non-oscillatory (zero frequency, a drift or neutral
    /// mode).
    NEUTRAL_EIGENVALUE: Self = 1e-12, 1e-5;
    /// The heaviest body (a payload, a hub) in units of the link it sits at the tip of (its mass
    /// against `rho A l`, its rotary inertia against `rho A l^3`): a heavier one's lowest mode,
    /// `w^2 ~ (pi c / l)^2 / (pi^2 m / (rho A l))`, would lie within a few decades of
    /// `NEUTRAL_EIGENVALUE`, where the spectra take it for a neutral mode and the critical speed
    /// is found short of the true one by the band's width.
    HEAVIEST_BODY: Self = 1e6, 1e2;
    /// Relative margin of the rod's stability screen on `(k l)^2` below `(pi / 2)^2`, beyond the
    /// rounding of `k l`.
    SCREEN_MARGIN: Self = 1e-9, 1e-5;
    /// The first relative step off a point where a count is undefined in floating point.
    COUNT_NUDGE: Self = 1e-12, 1e-6;
    /// The farthest relative step off it (past the band where a pole swamps the stiffness).
    COUNT_REACH: Self = 1e-7, 1e-2;
    /// Least relative determinant of a link's block for the reduced system (below it the whole
    /// system is solved).
    REDUCED_CONDITIONING: Self = 1e-4, 1e-2;
    /// Relative distance below an eigenvalue from which the next one is searched.
    NEXT_BELOW: Self = 1e-9, 1e-5;
    /// Where the estimates of the counted frequencies the following starts from stop: a move
    /// below this fraction of the bracket's distance from the isolating bracket's ends (see
    /// `Accuracy::Estimate`).
    START_TOLERANCE: Self = 3e-3, 3e-3;
    /// Whether a followed zero's first secant step runs along the conservative pose's slope (in
    /// `f32` it lands so near the zero that the next secant slopes are noisy; a first difference
    /// `SECANT_START` long instead).
    FOLLOW_ALONG_SLOPE: bool = true, false;
    /// Relative distance (of the spectral scale) below which two followed zeros are one.
    RESOLUTION: Self = 1e-9, 1e-4;
    /// Fraction of the spectral scale the complex search keeps off the imaginary axis, where the
    /// non-oscillatory modes lie.
    AXIS_MARGIN: Self = 1e-7, 1e-3;
    /// A free vibration this close to `w = 0`, as a fraction of the spectral scale, counts as
    /// having reached zero: the pose is at the critical speed.
    NEAR_ZERO: Self = 1e-5, 3e-3;
    /// Relative size of the determinant at `w = 0`, against a probe off it, at which a free base
    /// at rest has its drift as a double zero there.
    ZERO_DRIFT: Self = 1e-9, 1e-4;
    /// Fraction of the spectral scale from which growth rates are scanned.
    GROWTH_FLOOR: Self = 1e-6, 1e-3;
    /// Relative shifts off an eigenvalue for the inverse iteration of its mode, tried in turn:
    /// a few units of rounding (the shape's error grows in proportion to the shift), larger only
    /// where the system is exactly singular in working precision there too.
    MODE_SHIFTS: [Self; 3] = [1e-14, 1e-12, 1e-10], [1e-7, 1e-6, 1e-5];
    /// First secant step, as a fraction of the scale.
    SECANT_START: Self = 1e-7, 1e-3;
    /// A Newton or secant step this small, as a fraction of the scale, has converged.
    CONVERGED: Self = 1e-14, 2e-6;
    /// Size, as a fraction of the search rectangle, below which a cluster of zeros is one
    /// multiple zero.
    CLUSTER: Self = 1e-10, 1e-5;
    /// Central-difference step of Newton's method, as a fraction of the region's size.
    NEWTON_STEP: Self = 1e-7, 1e-3;
    /// The largest relative pivot, against the row's scale, below which a time step's
    /// elimination counts its matrix singular: a few units of rounding of the assembled sums.
    STEP_SINGULAR: Self = 64.0 * f64::EPSILON, 64.0 * f32::EPSILON;
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for f32 {}
}

/// `x` in the scalar `T`: for the constants of the formulas (`c::<T>(0.25) * bound`).
#[inline(always)]
pub(crate) fn c<T: Real>(x: f64) -> T {
    T::from_f64(x)
}
