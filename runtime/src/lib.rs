//! The numeric runtime behind `transflex::chain!`.
//!
//! The macro derives, for every link of a declared chain, the coefficients of its axial field
//! equation and its boundary conditions, and emits them as implementations of [`derived::Rod`]
//! (the link as an independent rod) and of [`derived::Coupled`] (the whole chain). This crate
//! holds what those coefficients are fed to: the solvers ([`solvers`]), written once over the
//! scalar [`Real`] (`f64` or `f32`): the exact rod basis, small stack-allocated linear solves,
//! eigenvalue counting and isolation, the rod and chain solvers; their results ([`Modes`],
//! [`SteadyState`]); and the time domain ([`Simulation`]).
//!
//! `#![no_std]`, no heap allocation anywhere; float functions go through `libm` unless the `std`
//! feature is on. The `reference` feature adds the independent reference paths the tests hold
//! the solvers against ([`solvers::chain::reference`]); nothing that ships uses them.
#![no_std]
#![deny(missing_docs)]

#[cfg(any(test, feature = "std"))]
extern crate std;

pub mod derived;
mod error;
mod motion;
mod payload;
mod point;
mod pose;
mod real;
pub mod results;
mod simulation;
pub mod solvers;

pub use error::Error;
pub use motion::{ConstantRates, Cycloidal, Motion};
pub use num_complex::Complex;
pub use payload::Payload;
pub use point::{Link, Point};
pub use pose::Pose;
pub use real::Real;
pub use results::{BendingMode, ChainMode, LinkSteadyState, MAX_MODES, Modes, SteadyState};
#[doc(hidden)]
pub use simulation::State;
pub use simulation::{Damping, MAX_UNKNOWNS, Simulation, Start};
pub use solvers::beam::BendingState;
