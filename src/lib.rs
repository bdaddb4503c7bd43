//! transflex derives, at compile time, the equations of the longitudinal vibrations of planar
//! chains of elastic links in rotation (the transportation effect: centrifugal, Coriolis and
//! Euler terms), after *Longitudinal vibrations of mechanical systems with the transportation
//! effect*, and generates monomorphic, allocation-free solvers for them.
//!
//! ```
//! transflex::chain! {
//!     /// The paper's rod fixed at the origin.
//!     pub struct FixedRod {
//!         base: fixed,
//!         link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
//!     }
//! }
//!
//! use transflex::Pose;
//! let rod = FixedRod::new();
//! let pose = Pose::new([0.0], [1000.0]); // turning at 1000 rad/s
//! let alpha = rod.receptance(&pose, 5000.0).unwrap(); // m/N
//! let w: [f64; 3] = rod.natural_frequencies(&pose).unwrap();
//! assert!((w[0] - 7935.34).abs() < 0.01);
//! println!("{}", FixedRod::EQUATIONS);
//! # let _ = alpha;
//! ```
//!
//! # The declaration
//!
//! `chain! { <attributes> <vis> struct Name { base: fixed | free | spring(k = ..), link [name](...), ... } }`
//!
//! - `base:` `fixed` pins link 1 at the origin (`u_1(0) = 0`); `free` lets it slide along its
//!   rotating guide (`E_1 A_1 u_1'(0) = 0`); `spring(k = ..)` holds it there by an axial spring
//!   of stiffness `k`, N/m (`E_1 A_1 u_1'(0) = k u_1(0)`; no softer than `k l_1 / E_1 A_1 = 1e-3`,
//!   which the solvers could not tell from a free base). Optional, `fixed` by default; at most
//!   once.
//! - `link(E = .., rho = .., A = .., l = .., eta = ..)`: Young's modulus (Pa), density (kg/m³,
//!   also spelled `ρ`, which makes rustc warn `mixed_script_confusables` in the declaring crate:
//!   prefer `rho`), cross-section (m²), length (m), all finite and positive, and the optional
//!   loss factor `eta` (also `η`, >= 0, default 0) used as the complex modulus `E (1 + i eta)`.
//!   One or more links, base to tip. A link may be named (`link upper(...)`): the name becomes
//!   the constant `Name::UPPER`, a [`Link`](struct@Link). Links count from 0 at the base in the
//!   API (`Link(0)`), from 1 in the equations and the compile-time diagnostics.
//! - Values are constant expressions: integer and float literals, unary `-`, `+ - * /`,
//!   parentheses, the constants of `core::f64::consts` spelled with their path
//!   (`core::f64::consts::PI / 4.0`), and `.sqrt()` / `.powi(n)`.
//!
//! Mistakes are compile errors on the offending token, and so is a derived constant (such as
//! `E A`) that is not finite in `f64`; see `docs/dsl.md`.
//!
//! # What is generated
//!
//! For `struct Name` with `N` links: `Name::LINKS`, `Name::new()` (and `Default`), a
//! [`Link`](struct@Link) constant per named link, `Name::EQUATIONS` / `Name::EQUATIONS_LATEX` (every derived equation,
//! then the parameters; rendered as mathematics in the struct's documentation), and the solvers.
//! One argument order for all of them: the pose first (`critical_speed` takes the joint angles
//! alone); then, where they apply, the link, the
//! frequency, the mode and the point ([`Point`], written `Name::UPPER.at(s)`):
//!
//! - the coupled chain, whose joints transmit motion and force: `receptance(pose, w)`,
//!   `point_receptance(pose, w, at)`, `natural_frequencies::<M>(pose)`, `eigenvalues::<M>(pose)`,
//!   `modes::<M>(pose)` (a [`Modes`]: eigenvalues and shapes computed once),
//!   `mode_shape(pose, mode, at)`, `growth_rates(pose, out)`, `critical_speed(angles)`,
//!   `steady_state(pose)` (a [`SteadyState`]);
//! - the paper's decoupled model, each link an independent rod: `link_receptance(pose, link, w)`,
//!   `link_point_receptance(pose, w, at)`, `link_natural_frequencies::<M>(pose, link)`,
//!   `link_modes::<M>(pose, link)`, `link_mode_shape(pose, mode, at)`,
//!   `link_growth_rates(pose, link, out)`,
//!   `link_steady_state(pose, link)` (a [`LinkSteadyState`]);
//! - the chain in motion: `simulation::<M>(pose, start, damping)`, a [`Simulation`] with `M`
//!   trial functions per link that [`Simulation::step`]s along a [`Motion`] (a closure, or
//!   [`ConstantRates`], or the rest-to-rest [`Cycloidal`] move), its matrices the derived
//!   coefficients at each instant's pose, with causal [`Damping`].
//!
//! A chain of one link is its own rod: every solver of it takes the rod's path. `M` is at most
//! [`MAX_MODES`], checked when the call is built. Every solver takes a frozen [`Pose`], returns a
//! [`Result`] with an [`Error`] for bad input or for a pose past the critical speed (all but
//! `growth_rates`, which reports the divergence), never allocates and never panics. The model
//! and its derivation are in `docs/model.md`.
//!
//! ```
//! transflex::chain! {
//!     pub struct Arm {
//!         base: fixed,
//!         link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
//!         link fore(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
//!     }
//! }
//!
//! use transflex::{Complex, Pose};
//! let arm = Arm::new();
//! let pose = Pose::new([0.0, 1.0], [100.0, 0.0]); // elbow at 1 rad, turning rigidly
//! let tip = arm.point_receptance(&pose, 2000.0, Arm::FORE.at(0.6)).unwrap();
//! let lambda: [Complex<f64>; 3] = arm.eigenvalues(&pose).unwrap(); // i w: real parts ~0 in rigid rotation
//! assert!(lambda[0].re.abs() < 1e-6 * lambda[0].im);
//! let modes = arm.modes::<3>(&pose).unwrap();
//! let shape = modes.shape(0, Arm::UPPER.at(0.5)).unwrap();
//! let critical = arm.critical_speed(&pose.angles).unwrap();
//! let statics = arm.steady_state(&pose).unwrap();
//! let forces = statics.root_forces();
//! assert!(forces[Arm::UPPER.index()] > forces[Arm::FORE.index()]);
//! # let _ = (tip, shape, critical);
//! ```
#![no_std]
#![deny(missing_docs)]

pub use transflex_macros::chain;
pub use transflex_runtime::derived::Chain;
pub use transflex_runtime::{
    BendingMode, BendingState, ChainMode, Complex, ConstantRates, Cycloidal, Damping, Error, Link,
    LinkSteadyState, MAX_MODES, MAX_UNKNOWNS, Modes, Motion, Payload, Point, Pose, Real, Simulation, Start,
    SteadyState,
};

/// The names a user of generated chains needs.
pub mod prelude {
    pub use crate::{
        BendingMode, BendingState, Chain, ChainMode, Complex, ConstantRates, Cycloidal, Damping, Error, Link,
        LinkSteadyState, MAX_MODES, MAX_UNKNOWNS, Modes, Motion, Payload, Point, Pose, Real, Simulation,
        Start, SteadyState, chain,
    };
}

/// What generated code calls; not a public API.
#[doc(hidden)]
pub mod __private {
    pub use transflex_runtime::Real;
    pub use transflex_runtime::derived::{Coefficients, Coupled, LinkConstants, Rod, Serial};
    pub use transflex_runtime::solvers::{chain, rod};
}

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctest;
