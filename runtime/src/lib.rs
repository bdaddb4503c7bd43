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

#[cfg(any(test, feature = "std"))]
extern crate std;

pub mod basis;
pub mod chain;
mod error;
pub mod linalg;
mod modes;
mod point;
mod pose;
pub mod rod;
pub mod spectrum;
mod steady;

pub use error::Error;
pub use modes::{MAX_MODES, Modes};
pub use num_complex::Complex;
pub use point::{Link, Point};
pub use pose::Pose;
pub use steady::{LinkSteadyState, SteadyState};
