//! The numeric runtime behind `transflex::chain!`.
//!
//! The macro derives, for every link of a declared chain, the coefficients of its axial field
//! equation and its boundary conditions, and emits them as implementations of [`traits::Rod`]
//! (the link as an independent rod) and of [`traits::Coupled`] (the whole chain), in `f64` and in
//! `f32`. This crate holds what those coefficients are fed to: the solvers, written once in
//! `src/solvers/` over a scalar and compiled in both precisions ([`double`], [`single`]): the
//! exact rod basis, small stack-allocated linear solves, eigenvalue counting and isolation, the
//! rod and chain solvers; their results ([`Modes`], [`SteadyState`]) and the scalar trait
//! ([`Real`]) through which the generated methods pick the precision.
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
mod motion;
mod point;
mod pose;
mod real;
pub mod results;
mod simulation;
pub mod traits;

pub mod double;
pub mod single;

pub use error::Error;
pub use motion::{ConstantRates, Cycloidal, Motion};
pub use num_complex::Complex;
pub use point::{Link, Point};
pub use pose::Pose;
pub use real::Real;
pub use results::{LinkSteadyState, MAX_MODES, Modes, SteadyState};
#[doc(hidden)]
pub use simulation::State;
pub use simulation::{Damping, MAX_UNKNOWNS, Simulation, Start};
