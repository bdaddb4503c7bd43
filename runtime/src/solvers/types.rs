//! This precision's names for the shared types and traits, so that the solvers read the same in
//! both (`Pose<N>` is a pose in this precision's scalar).

use super::Real;

/// A pose in this precision.
pub type Pose<const N: usize> = crate::Pose<N, Real>;
/// Free vibrations in this precision.
pub type Modes<const N: usize, const M: usize> = crate::results::Modes<N, M, Real>;
/// One link's field in one mode, in this precision.
pub type LinkField = crate::results::LinkField<Real>;
/// One link's steady state in this precision.
pub type LinkSteadyState = crate::results::LinkSteadyState<Real>;
/// A chain's steady state in this precision.
pub type SteadyState<const N: usize> = crate::results::SteadyState<N, Real>;
/// A chain's derived coefficients in this precision.
pub type Coefficients<const N: usize> = crate::traits::Coefficients<N, Real>;
/// A polynomial in `i w` in this precision.
pub type Poly = crate::traits::Poly<Real>;

/// A link derived for this precision.
pub trait Rod<const N: usize>: crate::traits::Rod<N, Real> {}
impl<const N: usize, T: crate::traits::Rod<N, Real>> Rod<N> for T {}

/// A chain derived for this precision.
pub trait Coupled<const N: usize>: crate::traits::Coupled<N, Real> {}
impl<const N: usize, T: crate::traits::Coupled<N, Real>> Coupled<N> for T {}
