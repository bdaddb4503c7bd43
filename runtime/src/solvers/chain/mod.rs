//! The coupled chain in the frequency domain: joints transmit motion and force.
//!
//! Link `k` obeys `U_k'' + z_k U_k = G_k` with the uniform load `G_k = sum_m g_km T_m` of its base
//! acceleration (linear in the inner tip values `T_m = U_m(l_m)`), so that
//! `U_k(s) = a_k C(s) + b_k S(s) + G_k D(s)` with the particular solution `D` of
//! [`super::basis::particular`]. The unknowns `(a_k, b_k, T_k)` of all links solve one complex
//! `3N x 3N` system on the stack:
//!
//! ```text
//! base of link k:      BASE_k . [U_k(0), U_k'(0)] = 0
//! tip value of link k: T_k - U_k(l_k) = 0
//! force at tip j:      E*_j A_j U_j'(l_j) + sum_k beta_jk int U_k + sum_m tau_jm T_m = F lambda_j
//! ```
//!
//! Every coefficient is a polynomial `c0 + c1 (i w) + c2 (i w)^2` derived by the macro from the
//! chain's kinematics ([`crate::traits::Coupled::coefficients`]). The submodules follow the
//! solvers: `system` assembles the whole system at one frequency and routes the forced response,
//! `transfer` solves it in `O(N)` through the joints of a serial chain (from the derived factors
//! [`crate::traits::Coupled::serial`]), `count` counts the free vibrations of a conservative pose
//! and `follow` follows and certifies them at other poses, `free` holds the spectral solvers (with
//! the complex search they fall back to) and the growth rates (with the sign scan theirs fall
//! back to), `stability` decides whether a pose is past a critical speed, and `statics` solves
//! the steady state at `w = 0`.

#![allow(clippy::needless_range_loop, reason = "assembly loops index several per-link arrays together")]

mod count;
mod follow;
mod free;
mod stability;
mod statics;
mod system;
mod transfer;

pub use free::*;
pub use stability::*;
pub use statics::*;
pub use system::*;

use super::Real;
use super::basis::{Scalar, cubic, float, integrals, particular};
use super::linalg::{self, SINGULAR_PIVOT, solve};
use super::modes::normalise;
use super::precision::{
    AXIS_MARGIN, COUNT_NUDGE, COUNT_REACH, FOLLOW_ALONG_SLOPE, GROWTH_FLOOR, MODE_SHIFTS, NEAR_ZERO, NEXT_BELOW,
    REDUCED_CONDITIONING, RESOLUTION, START_TOLERANCE, TRANSFER_LOSS, ZERO_DRIFT,
};
use super::rod::{self, end_is_free};
use super::spectrum::{
    Accuracy, FULL_PRECISION, Probe, Root, bisect_sign_change, first_past, mirrored_zeros_inside, nth_eigenvalue, secant, sort_by,
    zeros_in, zeros_inside,
};
use super::types::{Coefficients, Coupled, LinkField, LinkSteadyState, Modes, Poly, Pose, SteadyState};
use crate::MAX_MODES;
use crate::error::{OVERFLOW, check_frequency, finite};

use crate::{Complex, Error, Point};
use count::*;
use follow::*;
use transfer::*;

#[inline]
fn eval(p: &Poly, iw: Complex<Real>) -> Complex<Real> {
    (iw * p[2] + p[1]) * iw + p[0]
}

/// Whether the chain's base slides along its guide (read off the derived base functional).
const fn base_slides<const N: usize, Ch: Coupled<N>>() -> bool {
    end_is_free(Ch::BASE[0][0])
}

/// The absolute quantities of the links from the joints' relative ones, `sum_{j <= k} x_j`:
/// rates `Omega_k` from `omega_j`, accelerations from `eps_j`.
fn absolute<const N: usize>(relative: &[Real; N]) -> [Real; N] {
    let mut sum = 0.0;
    relative.map(|r| {
        sum += r;
        sum
    })
}

/// The largest modulus of `v`.
fn largest<const N: usize>(v: [Real; N]) -> Real {
    v.iter().fold(0.0, |m: Real, x| m.max(x.abs()))
}
