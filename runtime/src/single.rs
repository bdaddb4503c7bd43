//! The solvers in single precision (`f32`), from the sources in `solvers/`.

/// The scalar of these solvers.
pub type Real = f32;
pub(crate) use core::f32::consts;

/// The solvers' unit tests are at double precision's tolerances: not compiled in this one.
macro_rules! double_precision_tests {
    ($($tests:tt)*) => {};
}

#[path = "solvers/basis.rs"]
pub mod basis;
#[path = "solvers/chain/mod.rs"]
pub mod chain;
#[path = "solvers/float.rs"]
pub mod float;
#[path = "solvers/linalg.rs"]
pub mod linalg;
#[path = "solvers/modes.rs"]
mod modes;
#[path = "solvers/rod.rs"]
pub mod rod;
#[path = "solvers/spectrum.rs"]
pub mod spectrum;
#[path = "solvers/steady.rs"]
mod steady;
#[path = "solvers/types.rs"]
pub mod types;

/// The tolerances of these solvers, scaled to the scalar's precision (one list, one value per
/// precision).
pub(crate) mod precision {
    use super::Real;

    /// Numbers between this and `SAFE_SQUARE_MAX` square without overflow or underflow.
    pub const SAFE_SQUARE_MIN: Real = 1e-18;
    /// See `SAFE_SQUARE_MIN`.
    pub const SAFE_SQUARE_MAX: Real = 1e18;
    /// Relative pivot below which a boundary system counts as singular (the response is unbounded).
    pub const SINGULAR_PIVOT: Real = 5e-5;
    /// Relative size, against the first clamped eigenvalue `(pi c / l)^2`, below which an eigenvalue `lambda = w^2` counts as non-oscillatory (zero frequency, a drift or neutral mode).
    pub const NEUTRAL_EIGENVALUE: Real = 1e-5;
    /// Relative margin of the rod's stability screen on `(k l)^2` below `(pi / 2)^2`, beyond the rounding of `k l`.
    pub const SCREEN_MARGIN: Real = 1e-5;
    /// The first relative step off a point where a count is undefined in floating point.
    pub const COUNT_NUDGE: Real = 1e-6;
    /// The farthest relative step off it (past the band where a pole swamps the stiffness).
    pub const COUNT_REACH: Real = 1e-2;
    /// Least relative determinant of a link's block for the reduced system (below it the whole system is solved).
    pub const REDUCED_CONDITIONING: Real = 1e-2;
    /// Relative distance below an eigenvalue from which the next one is searched.
    pub const NEXT_BELOW: Real = 1e-5;
    /// Relative accuracy of the counted frequencies the following starts from.
    pub const START_TOLERANCE: Real = 1e-4;
    /// Relative distance (of the spectral scale) below which two followed zeros are one.
    pub const RESOLUTION: Real = 1e-4;
    /// Fraction of the spectral scale the complex search keeps off the imaginary axis, where the non-oscillatory modes lie.
    pub const AXIS_MARGIN: Real = 1e-3;
    /// A free vibration this close to `w = 0`, as a fraction of the spectral scale, counts as having reached zero: the pose is at the critical speed.
    pub const NEAR_ZERO: Real = 3e-3;
    /// Relative size of the determinant at `w = 0`, against a probe off it, at which a free base at rest has its drift as a double zero there.
    pub const ZERO_DRIFT: Real = 1e-4;
    /// Fraction of the spectral scale from which growth rates are scanned.
    pub const GROWTH_FLOOR: Real = 1e-3;
    /// Relative shifts off an eigenvalue for the inverse iteration of its mode, tried in turn.
    pub const MODE_SHIFTS: [Real; 3] = [1e-5, 1e-4, 1e-3];
    /// First secant step, as a fraction of the scale.
    pub const SECANT_START: Real = 1e-3;
    /// A Newton or secant step this small, as a fraction of the scale, has converged.
    pub const CONVERGED: Real = 2e-6;
    /// Size, as a fraction of the search rectangle, below which a cluster of zeros is one multiple zero.
    pub const CLUSTER: Real = 1e-5;
    /// Central-difference step of Newton's method, as a fraction of the region's size.
    pub const NEWTON_STEP: Real = 1e-3;
}
