//! The solvers, written once over the scalar (`T: Real`), in the order of the pipeline:
//!
//! - [`basis`]: the exact solution basis of one link's axial field equation and its particular
//!   solutions;
//! - [`beam`]: one bending link's coupled axial and bending fields, carried from its base to its tip
//!   by Taylor series with a bounded tail; the rotating cantilever;
//! - [`linalg`]: small dense solves, determinants and inertia counts on the stack;
//! - [`spectrum`]: eigenvalues by counting and isolation on the real axis, zeros of analytic
//!   functions by the argument principle in the complex plane;
//! - `field`: a link's field evaluated anywhere, a mode's or a steady state's;
//! - [`rod`]: one link as a rod turning at its absolute rate (the decoupled model);
//! - [`chain`]: the coupled chain.

pub mod basis;
pub mod beam;
pub mod chain;
mod field;
pub mod linalg;
pub mod rod;
pub mod spectrum;
