//! The solvers in single precision (`f32`), from the sources in `solvers/`.

/// The scalar of these solvers.
pub type Real = f32;
pub(crate) use core::f32::consts;

/// The solvers' unit tests are at double precision's tolerances: not compiled in this one.
macro_rules! double_precision_tests {
    ($($tests:tt)*) => {};
}

include!("solvers/modules.rs");

/// The tolerances of these solvers, scaled to the scalar's precision (`solvers/precision.rs`).
pub(crate) mod precision {
    use super::Real;

    include!("solvers/precision.rs");
    tolerances!(single);
}
