//! transflex derives, at compile time, the equations of the longitudinal vibrations of planar
//! chains of elastic links in rotation (the transportation effect: centrifugal, Coriolis and
//! Euler terms) and generates monomorphic, allocation-free solvers for them.
//!
//! ```
//! transflex::chain! {
//!     /// The seed's rod fixed at the origin.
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
//! let mut w = [0.0; 3];
//! rod.natural_frequencies(&pose, &mut w).unwrap();
//! assert!((w[0] - 7935.34).abs() < 0.01);
//! println!("{}", FixedRod::EQUATIONS);
//! # let _ = alpha;
//! ```
//!
//! # The declaration
//!
//! `chain! { <attributes> <vis> struct Name { base: fixed | free, link [name](...), ... } }`
//!
//! - `base:` `fixed` pins link 1 at the origin (`u_1(0) = 0`); `free` lets it slide along its
//!   rotating guide (`E_1 A_1 u_1'(0) = 0`). Optional, `fixed` by default; at most once.
//! - `link(E = .., rho = .., A = .., l = .., eta = ..)`: Young's modulus (Pa), density (kg/m³,
//!   also spelled `ρ`), cross-section (m²), length (m), all finite and positive, and the optional
//!   loss factor `eta` (also `η`, >= 0, default 0) used as the complex modulus `E (1 + i eta)`.
//!   One or more links, base to tip. A link may be named (`link upper(...)`): the name becomes
//!   the index constant `Name::UPPER`.
//! - Values are constant expressions: integer and float literals, unary `-`, `+ - * /`,
//!   parentheses, the constants of `core::f64::consts` spelled with their path
//!   (`core::f64::consts::PI / 4.0`), and `.sqrt()` / `.powi(n)`.
//!
//! Mistakes are compile errors on the offending token; see `docs/dsl.md`.
//!
//! # What is generated
//!
//! For `struct Name` with `N` links: `Name::LINKS`, `Name::new()` (and `Default`), an index
//! constant per named link, `Name::EQUATIONS` / `Name::EQUATIONS_LATEX` (every derived equation,
//! then the parameters; also in the struct's documentation), and the solvers:
//!
//! - the coupled chain, whose joints transmit motion and force: `receptance`,
//!   `point_receptance`, `natural_frequencies`, `eigenvalues`, `mode_shape`, `growth_rates`,
//!   `critical_speed`, `steady_state`;
//! - the seed's decoupled model, per link (`link` from 0): `link_receptance`,
//!   `link_point_receptance`, `link_natural_frequencies`, `link_mode_shape`, `link_growth_rates`,
//!   `link_steady_state`.
//!
//! Every solver takes a frozen [`Pose`], returns a [`Result`] with an [`Error`] for bad input,
//! never allocates and never panics. The model and its derivation are in `docs/model.md`.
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
//! let tip = arm.receptance(&pose, 2000.0).unwrap();
//! let mut lambda = [Complex::new(0.0, 0.0); 3];
//! arm.eigenvalues(&pose, &mut lambda).unwrap(); // i w: real parts ~0 in rigid rotation
//! let critical = arm.critical_speed(&pose).unwrap();
//! let statics = arm.steady_state(&pose).unwrap();
//! assert!(statics.root_force[Arm::UPPER] > statics.root_force[Arm::FORE]);
//! # let _ = (tip, critical);
//! ```
#![no_std]
#![deny(missing_docs)]

pub use transflex_macros::chain;
pub use transflex_runtime::{
    Complex, Error, Link, LinkSteadyState, MAX_MODES, Modes, Point, Pose, SteadyState,
};

/// The names a user of generated chains needs.
pub mod prelude {
    pub use crate::{
        Complex, Error, Link, LinkSteadyState, MAX_MODES, Modes, Point, Pose, SteadyState, chain,
    };
}

/// What generated code calls; not a public API.
#[doc(hidden)]
pub mod __private {
    pub use transflex_runtime::basis::float;
    pub use transflex_runtime::chain::{self, Coefficients, Coupled};
    pub use transflex_runtime::rod::{self, Rod};
}

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctest;
