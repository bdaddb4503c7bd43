//! The solvers in double precision (`f64`), from the sources in `solvers/`.

/// The scalar of these solvers.
pub type Real = f64;
pub(crate) use core::f64::consts;

/// The solvers' unit tests, at double precision's tolerances: compiled in this precision.
macro_rules! double_precision_tests {
    ($($tests:tt)*) => { $($tests)* };
}

include!("solvers/modules.rs");

/// The tolerances of these solvers, scaled to the scalar's precision (`solvers/precision.rs`).
pub(crate) mod precision {
    use super::Real;

    include!("solvers/precision.rs");
    tolerances!(double);
}
