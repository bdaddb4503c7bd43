//! The coupled chain in the frequency domain: joints transmit motion and force.
//!
//! Link `k` obeys `U_k'' + z_k U_k = G_k` with the uniform load `G_k = sum_m g_km T_m` of its base
//! acceleration (linear in the inner tip values `T_m = U_m(l_m)`), so that
//! `U_k(s) = a_k C(s) + b_k S(s) + G_k D(s)` with the particular solution `D` of
//! [`crate::basis::particular`]. The unknowns `(a_k, b_k, T_k)` of all links solve one complex
//! `3N x 3N` system on the stack:
//!
//! ```text
//! base of link k:      BASE_k . [U_k(0), U_k'(0)] = 0
//! tip value of link k: T_k - U_k(l_k) = 0
//! force at tip j:      E*_j A_j U_j'(l_j) + sum_k beta_jk int U_k + sum_m tau_jm T_m = F lambda_j
//! ```
//!
//! Every coefficient is a polynomial `c0 + c1 (i w) + c2 (i w)^2` derived by the macro from the
//! chain's kinematics ([`Coupled::coefficients`]). The submodules follow the solvers: `system`
//! assembles the system at one frequency and solves the forced response (reduced to the tip
//! values), `free` searches the complex `w` plane for the zeros of its determinant (the free
//! vibrations), `stability` decides whether a pose is past a critical speed, and `statics` solves
//! the steady state at `w = 0`.

#![allow(clippy::needless_range_loop, reason = "assembly loops index several per-link arrays together")]

mod count;
mod follow;
mod free;
mod stability;
mod statics;
mod system;

pub use free::*;
pub use stability::*;
pub use statics::*;
pub use system::*;

use crate::basis::{Scalar, cubic, float, integrals, particular};
use crate::error::{OVERFLOW, check_frequency, finite};
use crate::linalg::{self, negative_eigenvalues, solve};
use crate::modes::{LinkField, MAX_MODES, Modes, normalise};
use crate::rod::{self, Rod, end_is_free};
use crate::spectrum::{
    FULL_PRECISION, bisect_sign_change, first_past, nth_eigenvalue, secant, sort_by, zeros_in, zeros_inside,
};

use crate::steady::{LinkSteadyState, SteadyState};
use crate::{Complex, Error, Point, Pose};
use count::*;
use follow::*;

/// `[c0, c1, c2]`: the polynomial `c0 + c1 (i w) + c2 (i w)^2`.
pub type Poly = [f64; 3];

#[inline]
fn eval(p: &Poly, iw: Complex<f64>) -> Complex<f64> {
    (iw * p[2] + p[1]) * iw + p[0]
}

/// The derived coefficients of a chain's coupled system at one pose (indices from 0; see the
/// module docs for their place in the equations).
#[derive(Clone, Copy, Debug)]
pub struct Coefficients<const N: usize> {
    /// `z_k`, the undamped wave-number square of link `k`: `rho_k (w^2 + Omega_k^2) / E_k`.
    pub wave_number: [Poly; N],
    /// `g_km`: `G_k = g_km T_m / (1 + i eta_k)`.
    pub base_load: [[Poly; N]; N],
    /// The coefficient of `U_j'(l_j)` (before the complex modulus): `E_j A_j`.
    pub balance_own: [f64; N],
    /// `beta_jk`: the coefficient of `int_0^{l_k} U_k ds` at the tip of link `j`.
    pub balance_integral: [[Poly; N]; N],
    /// `tau_jm`: the coefficient of `T_m` at the tip of link `j`.
    pub balance_tip: [[Poly; N]; N],
    /// `lambda_j`: the right side at the tip of link `j` per unit tip force.
    pub balance_load: [f64; N],
    /// The chain's tip displacement along `e_N` is `sum_m tip_projection[m] T_m`.
    pub tip_projection: [f64; N],
    /// Steady state: the uniform part `h0_k` of link `k`'s static load `G_k + h0_k + h1_k s`.
    pub static_uniform: [f64; N],
    /// Steady state: the linear part `h1_k`.
    pub static_linear: [f64; N],
    /// Steady state: the right side of the force balance at the tip of `j` (the outer links'
    /// rigid inertia).
    pub static_balance: [f64; N],
    /// Point `s` of link `k` moves along `e_k` by `U_k(s) + sum_m point_projection[k][m] T_m`.
    pub point_projection: [[f64; N]; N],
}

/// A chain as derived by the macro. `N` is its number of links.
pub trait Coupled<const N: usize> {
    /// How the base of each link is held, as coefficients on `[U_k(0), U_k'(0)]`.
    const BASE: [[f64; 2]; N];
    /// Link lengths, m.
    const LENGTH: [f64; N];
    /// Axial stiffnesses `E_k A_k`, N.
    const AXIAL_STIFFNESS: [f64; N];
    /// Wave speeds `c_k = sqrt(E_k / rho_k)`, m/s.
    const WAVE_SPEED: [f64; N];
    /// Loss factors.
    const LOSS_FACTOR: [f64; N];
    /// The first link as a rod. A chain of one link is that rod (the same derived equations):
    /// every solver then takes the rod's path, the one routing policy for `N = 1`.
    type FirstLink: Rod<N>;
    /// The derived coefficients at a pose.
    fn coefficients(pose: &Pose<N>) -> Coefficients<N>;
}

/// Whether the chain's base slides along its guide (read off the derived base functional).
const fn base_slides<const N: usize, Ch: Coupled<N>>() -> bool {
    end_is_free(Ch::BASE[0][0])
}

/// The absolute quantities of the links from the joints' relative ones, `sum_{j <= k} x_j`:
/// rates `Omega_k` from `omega_j`, accelerations from `eps_j`.
fn absolute<const N: usize>(relative: &[f64; N]) -> [f64; N] {
    let mut sum = 0.0;
    relative.map(|r| {
        sum += r;
        sum
    })
}

/// The largest modulus of `v`.
fn largest<const N: usize>(v: [f64; N]) -> f64 {
    v.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
}
