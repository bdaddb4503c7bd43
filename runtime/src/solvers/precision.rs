// The tolerances of the solvers, one per decision, with its value in each precision (`f64`,
// `f32`, side by side): each copy of the solvers takes its column (`double`, `single`).

/// The constants of one column of the table below, in `Real`.
macro_rules! tolerances {
    ($column:ident) => {
        tolerances! { @$column
        /// Numbers between this and `SAFE_SQUARE_MAX` square without overflow or underflow.
        SAFE_SQUARE_MIN: Real = 1e-150, 1e-18;
        /// See `SAFE_SQUARE_MIN`.
        SAFE_SQUARE_MAX: Real = 1e150, 1e18;
        /// Relative pivot below which a boundary system counts as singular (the response is unbounded).
        SINGULAR_PIVOT: Real = 1e-13, 5e-5;
        /// Amplification of rounding (a pivot's cancellation times a tip value's) beyond which the transfer solve hands over to the whole system.
        TRANSFER_LOSS: Real = 1e7, 3e2;
        /// Relative size, against the first clamped eigenvalue `(pi c / l)^2`, below which an eigenvalue `lambda = w^2` counts as non-oscillatory (zero frequency, a drift or neutral mode).
        NEUTRAL_EIGENVALUE: Real = 1e-12, 1e-5;
        /// Relative margin of the rod's stability screen on `(k l)^2` below `(pi / 2)^2`, beyond the rounding of `k l`.
        SCREEN_MARGIN: Real = 1e-9, 1e-5;
        /// The first relative step off a point where a count is undefined in floating point.
        COUNT_NUDGE: Real = 1e-12, 1e-6;
        /// The farthest relative step off it (past the band where a pole swamps the stiffness).
        COUNT_REACH: Real = 1e-7, 1e-2;
        /// Least relative determinant of a link's block for the reduced system (below it the whole system is solved).
        REDUCED_CONDITIONING: Real = 1e-4, 1e-2;
        /// Relative distance below an eigenvalue from which the next one is searched.
        NEXT_BELOW: Real = 1e-9, 1e-5;
        /// Where the estimates of the counted frequencies the following starts from stop: a move below this fraction of the bracket's distance from the isolating bracket's ends (see `Accuracy::Estimate`).
        START_TOLERANCE: Real = 3e-3, 3e-3;
        /// Whether a followed zero's first secant step runs along the conservative pose's slope (in `f32` it lands so near the zero that the next secant slopes are noisy: a followed zero ended 4.6e-6 off; a first difference `SECANT_START` long instead).
        FOLLOW_ALONG_SLOPE: bool = true, false;
        /// Relative distance (of the spectral scale) below which two followed zeros are one.
        RESOLUTION: Real = 1e-9, 1e-4;
        /// Fraction of the spectral scale the complex search keeps off the imaginary axis, where the non-oscillatory modes lie.
        AXIS_MARGIN: Real = 1e-7, 1e-3;
        /// A free vibration this close to `w = 0`, as a fraction of the spectral scale, counts as having reached zero: the pose is at the critical speed.
        NEAR_ZERO: Real = 1e-5, 3e-3;
        /// Relative size of the determinant at `w = 0`, against a probe off it, at which a free base at rest has its drift as a double zero there.
        ZERO_DRIFT: Real = 1e-9, 1e-4;
        /// Fraction of the spectral scale from which growth rates are scanned.
        GROWTH_FLOOR: Real = 1e-6, 1e-3;
        /// Relative shifts off an eigenvalue for the inverse iteration of its mode, tried in turn.
        MODE_SHIFTS: [Real; 3] = [1e-14, 1e-12, 1e-10], [1e-7, 1e-6, 1e-5];
        /// First secant step, as a fraction of the scale.
        SECANT_START: Real = 1e-7, 1e-3;
        /// A Newton or secant step this small, as a fraction of the scale, has converged.
        CONVERGED: Real = 1e-14, 2e-6;
        /// Size, as a fraction of the search rectangle, below which a cluster of zeros is one multiple zero.
        CLUSTER: Real = 1e-10, 1e-5;
        /// Central-difference step of Newton's method, as a fraction of the region's size.
        NEWTON_STEP: Real = 1e-7, 1e-3;
        }
    };
    (@double $($(#[$doc:meta])* $name:ident: $ty:ty = $double:expr, $single:expr;)*) => {
        $($(#[$doc])* pub const $name: $ty = $double;)*
    };
    (@single $($(#[$doc:meta])* $name:ident: $ty:ty = $double:expr, $single:expr;)*) => {
        $($(#[$doc])* pub const $name: $ty = $single;)*
    };
}
