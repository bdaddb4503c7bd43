//! What the solvers return, for both scalars (`f64`, `f32`): their methods are in each
//! precision's solvers.

use crate::Complex;

/// The most modes one search resolves, for every chain: `Modes<N, M>` and the spectra
/// `natural_frequencies::<M>` / `eigenvalues::<M>` take `M <= MAX_MODES`, checked when the call is built (`cargo build`).
pub const MAX_MODES: usize = 88;

/// One link's field in one mode: `U(s) = a C(s) + b S(s) + g D(s)` on the exact basis.
#[derive(Clone, Copy, Debug, PartialEq)]
#[doc(hidden)]
pub struct LinkField<T> {
    pub(crate) z: Complex<T>,
    pub(crate) a: Complex<T>,
    pub(crate) b: Complex<T>,
    pub(crate) load: Complex<T>,
}

/// The lowest `M` oscillatory free vibrations of a frozen pose: eigenvalues `lambda = i w`
/// (ascending in `Im lambda`, the natural frequency) and mode shapes.
///
/// A mode shape is each link's own axial field `U_k(s)` (relative to its joint), complex, scaled
/// so that the tip value `U_k(l_k)` of largest modulus among all links is exactly 1. For one rod
/// this is `U(l) = 1 = max |U|`. The shapes are real at rest and for a collinear chain; in
/// rotation the Coriolis coupling between bent links, and relative joint rates, make them complex.
///
/// It lives on the stack: 16 bytes per eigenvalue and 64 per link and mode (`Modes<3, 10>` is
/// 2 kB), so a firmware asks for the few modes it uses.
#[derive(Clone, Copy, PartialEq)]
pub struct Modes<const N: usize, const M: usize, T = f64> {
    pub(crate) eigenvalues: [Complex<T>; M],
    pub(crate) fields: [[LinkField<T>; N]; M],
    pub(crate) lengths: [T; N],
    /// The chain's index of the first link these modes cover: 0 for a chain's modes, the link's
    /// own for the decoupled model's modes of one link.
    pub(crate) first_link: usize,
}

/// The static axial state of one link: displacement and axial force along it.
#[derive(Clone, Copy, PartialEq)]
pub struct LinkSteadyState<T = f64> {
    pub(crate) z: T,
    pub(crate) a: T,
    pub(crate) b: T,
    pub(crate) uniform: T,
    pub(crate) linear: T,
    pub(crate) length: T,
    pub(crate) axial_stiffness: T,
}

/// The static axial state of every link of an `N`-link chain.
#[derive(Clone, Copy, PartialEq)]
pub struct SteadyState<const N: usize, T = f64> {
    pub(crate) links: [LinkSteadyState<T>; N],
}
