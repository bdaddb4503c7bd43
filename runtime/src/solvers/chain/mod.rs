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
//! chain's kinematics ([`crate::derived::Coupled::coefficients`]). Every solver enters through
//! [`route`] (the scalar and the pose checked; one link is its own rod) and then works on a
//! [`Frozen`] pose: the pose with its coefficients and spectral scale, one value. The submodules
//! follow the solvers: `system` assembles the whole system at one frequency and routes the
//! forced response, `transfer` solves it in `O(N)` through the joints of a serial chain (from
//! the derived factors [`crate::derived::Coupled::serial`]), `count` counts the free vibrations
//! of a conservative pose and `follow` follows and certifies them at other poses, `vibrations`
//! holds the spectral solvers (with the complex search they fall back to) and the growth rates,
//! `stability` decides whether a pose is past a critical speed, and `steady` solves the steady
//! state at `w = 0`.

#![allow(clippy::needless_range_loop, reason = "assembly loops index several per-link arrays together")]

mod bending;
mod count;
mod follow;
mod stability;
mod steady;
mod system;
mod transfer;
mod vibrations;

pub use bending::{bending_mode, point_receptance_matrix, receptance_matrix, transmissibility};
pub use stability::critical_speed;
pub use steady::steady_state;
pub use system::{point_receptance, receptance};
pub use vibrations::{eigenvalues, growth_rates, mode_shape, modes, natural_frequencies};

/// The independent reference paths the tests hold the solvers against: not in the product.
#[cfg(feature = "reference")]
pub mod reference {
    pub use super::stability::check_stable_by_scan;
    pub use super::system::receptance_whole_system;
    pub use super::vibrations::{
        SpectralMethod, eigenvalues_by_search, growth_rates_by_scan, spectral_method,
    };
}

use core::marker::PhantomData;

use super::basis::{Scalar, cubic, integrals, particular};
use super::field::normalise;
use super::linalg::{self, solve};
use super::rod::{self, End, check_scalar, end_is_free, end_stiffness_negatives};
#[cfg(feature = "reference")]
use super::spectrum::bisect_sign_change;
use super::spectrum::{
    Accuracy, Band, Probe, Root, bracketed_zero, first_past, mirrored_zeros_inside, nth_eigenvalue,
    one_zero_in_square, real_axis_zeros_inside, real_zero, secant, sort_by, zeros_in, zeros_inside,
};
use crate::derived::{Coefficients, Coupled, LinkConstants, Poly, Serial};
use crate::error::{OVERFLOW, check_frequency, finite};
use crate::real::c;
use crate::results::{LinkField, LinkSteadyState, Modes, SteadyState};
use crate::{Complex, Error, MAX_MODES, Payload, Point, Pose, Real};
use bending::*;
use count::*;
use stability::*;
use steady::axial_steady_state;
use system::*;
use transfer::*;
use vibrations::*;

/// Where a chain solver goes: one link is its own rod (the same derived equations), every other
/// chain is solved as a chain.
pub(super) enum Route {
    /// `N = 1`: the rod's solvers, which make their own checks.
    Rod,
    /// Two links or more, the scalar and the pose checked.
    Chain,
}

/// The entry of every chain solver: one link routed to its rod; otherwise the scalar checked to
/// hold the chain's constants and the pose to be finite.
#[inline(always)]
pub(super) fn route<const N: usize, T: Real, Ch: Coupled<N>>(pose: &Pose<N, T>) -> Result<Route, Error> {
    if N == 1 {
        return Ok(Route::Rod);
    }
    if Ch::BENDS {
        // The bending chain's solvers enter before this; what comes here does not model it.
        return Err(Error::BendingNotModelled { solver: "this solver of a coupled chain of several links" });
    }
    check_scalar::<T>(Ch::MAGNITUDES)?;
    pose.check()?;
    Ok(Route::Chain)
}

/// A frozen pose of the chain `Ch` (of `D = 3 N` unknowns) and its payload's mass, with its
/// derived coefficients and its spectral scale, made together from the pose so that they cannot disagree: what the solvers
/// past the entry take.
pub(super) struct Frozen<const N: usize, const D: usize, T, Ch> {
    pub(super) pose: Pose<N, T>,
    /// The payload's mass, kg (in the coefficients' outer masses).
    pub(super) payload: T,
    pub(super) co: Coefficients<N, T>,
    /// The spectrum's scale, [`Constants::scale`].
    pub(super) scale: T,
    chain: PhantomData<Ch>,
}

impl<const N: usize, const D: usize, T: Real, Ch: Coupled<N>> Frozen<N, D, T, Ch> {
    /// The pose with its coefficients (the pose checked by [`route`], or made from a checked one),
    /// inlined so that the coefficients are built in place (a solver checks its stability with
    /// [`Frozen::check_stable`] before it goes on: it is not moved through a `Result`).
    #[inline(always)]
    pub(super) fn at(pose: &Pose<N, T>, payload: T) -> Self {
        Frozen {
            pose: *pose,
            payload,
            co: Ch::coefficients(pose, payload),
            scale: Constants::<N, T>::of::<Ch>().scale(),
            chain: PhantomData,
        }
    }
}

/// The refusal of a pose whose rates or accelerations are so large that what a solver computes
/// from them (the derived coefficients, a response) overflows the scalar.
pub(super) fn overflow() -> Error {
    Error::NonFinite {
        what: "pose (its rates or angular accelerations so large that the solution overflows)",
    }
}

/// `z`, or the refusal of an overflow where it is not finite: every response a solver returns is
/// finite.
pub(super) fn finite_response<T: Real>(z: Complex<T>) -> Result<Complex<T>, Error> {
    if z.re.is_finite() && z.im.is_finite() { Ok(z) } else { Err(overflow()) }
}

/// The chain's derived constants in the scalar `T`, each array converted whole from the
/// derivation's `f64`: conversions of constants, which the compiler folds (a conversion at run
/// time, indexing the `f64` arrays, would be a software call on an FPU without double precision).
#[derive(Clone, Copy)]
pub(super) struct Constants<const N: usize, T> {
    /// `l_k`, m.
    pub(super) length: [T; N],
    /// `E_k A_k`, N.
    pub(super) axial_stiffness: [T; N],
    /// `c_k`, m/s.
    pub(super) wave_speed: [T; N],
    /// `eta_k`.
    pub(super) loss_factor: [T; N],
    /// Each link's base condition on `(U(0), U'(0))` as `(b0, b1 / l)`.
    pub(super) base: [(T, T); N],
}

impl<const N: usize, T: Real> Constants<N, T> {
    #[inline(always)]
    pub(super) fn of<Ch: Coupled<N>>() -> Self {
        let links = Ch::LINKS.map(|l| l.to::<T>());
        let length = links.map(|l| l.length);
        let base: [[T; 2]; N] = Ch::BASE.map(|b| b.map(c));
        Constants {
            length,
            axial_stiffness: links.map(|l| l.axial_stiffness),
            wave_speed: links.map(|l| l.wave_speed),
            loss_factor: links.map(|l| l.loss_factor),
            base: core::array::from_fn(|k| (base[k][0], base[k][1] / length[k])),
        }
    }
}

impl<const N: usize, T: Real> Constants<N, T> {
    /// `pi min(c_k) / sum(l_k)`, rad/s: the scale of the spectrum (the lowest frequency of the
    /// chain's slowest material over its whole length), from constants alone.
    #[inline(always)]
    pub(super) fn scale(&self) -> T {
        let total = self.length.iter().fold(T::ZERO, |sum, &l| sum + l);
        let slowest = self.wave_speed.iter().fold(T::INFINITY, |m, &c| m.min(c));
        T::PI * slowest / total
    }

    /// `sum_k l_k / c_k`, s: the exponential type of the characteristic function (the time a wave
    /// takes along the whole chain).
    #[inline(always)]
    pub(super) fn exponential_type(&self) -> T {
        (0..N).fold(T::ZERO, |sum, k| sum + self.length[k] / self.wave_speed[k])
    }
}

/// The links' lengths in the scalar `T`.
#[inline(always)]
fn lengths<const N: usize, T: Real, Ch: Coupled<N>>() -> [T; N] {
    Constants::<N, T>::of::<Ch>().length
}

/// A derived polynomial `c0 + c1 (i w) + c2 (i w)^2` at `i w` (real on the real axis of `i w`,
/// where the growth rates lie, complex elsewhere).
#[inline]
fn eval<S: Scalar>(p: &Poly<S::Real>, iw: S) -> S {
    (iw * p[2] + p[1]) * iw + p[0]
}

/// Whether the chain's base slides along its guide (read off the derived base functional).
const fn base_slides<const N: usize, Ch: Coupled<N>>() -> bool {
    end_is_free(Ch::BASE[0][0])
}

/// The absolute quantities of the links from the joints' relative ones, `sum_{j <= k} x_j`:
/// rates `Omega_k` from `omega_j`, accelerations from `eps_j`.
fn absolute<const N: usize, T: Real>(relative: &[T; N]) -> [T; N] {
    let mut sum = T::ZERO;
    relative.map(|r| {
        sum += r;
        sum
    })
}

/// The largest modulus of `v`.
fn largest<const N: usize, T: Real>(v: [T; N]) -> T {
    v.iter().fold(T::ZERO, |m: T, x| m.max(x.abs()))
}
