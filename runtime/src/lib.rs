//! The numeric runtime behind `transflex::chain!`.
//!
//! The macro derives, for every link of a declared chain, the coefficients of its axial field
//! equation and its boundary conditions, and emits them as an implementation of [`rod::Rod`].
//! This crate holds what those coefficients are fed to: the exact rod basis
//! ([`basis`]), small stack-allocated linear solves ([`linalg`]), eigenvalue counting and
//! isolation ([`spectrum`]), and the rod solvers themselves ([`rod`]).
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
mod pose;
pub mod rod;
pub mod spectrum;

pub use error::Error;
pub use nalgebra::Complex;
pub use pose::Pose;
pub use rod::{Base, SteadyState};
