//! The numeric runtime behind `transflex::chain!`.
//!
//! The macro derives, for every link of a declared chain, the coefficients of its axial field
//! equation and its boundary conditions, and emits them as an implementation of [`rod::Rod`]
//! (the link as an independent rod) and of [`chain::Coupled`] (the whole chain). This crate
//! holds what those coefficients are fed to: the exact rod basis ([`basis`]), small
//! stack-allocated linear solves ([`linalg`]), eigenvalue counting and isolation ([`spectrum`]),
//! and the solvers ([`rod`], [`chain`]) with their results ([`Modes`], [`SteadyState`]).
//!
//! `#![no_std]`, no heap allocation anywhere; float functions go through `libm` unless the `std`
//! feature is on.
#![no_std]
#![deny(missing_docs)]
#![allow(
    clippy::duplicate_mod,
    reason = "the solvers are compiled once per scalar from one source: `double`, `single`"
)]

#[cfg(any(test, feature = "std"))]
extern crate std;

mod error;
mod point;
mod pose;
mod real;
pub mod results;
pub mod traits;

pub mod double;
pub mod single;

pub use error::Error;
pub use num_complex::Complex;
pub use point::{Link, Point};
pub use pose::Pose;
pub use real::Real;
pub use results::{LinkSteadyState, MAX_MODES, Modes, SteadyState};
