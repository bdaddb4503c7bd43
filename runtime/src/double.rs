//! The solvers in double precision (`f64`), from the sources in `solvers/`.

/// The scalar of these solvers.
pub type Real = f64;
pub(crate) use core::f64::consts;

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
