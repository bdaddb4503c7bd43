//! What the macro derives for a chain, as the traits the solvers of both scalars take: the
//! links as rods ([`Rod`]) and the coupled chain ([`Coupled`]), implemented for `f64` and `f32`
//! (the same derived constants, rounded to the scalar).

use crate::Pose;

/// One link as derived by the macro. `N` is the chain's number of joints.
pub trait Rod<const N: usize, T> {
    /// Length `l`, m.
    const LENGTH: T;
    /// Axial stiffness `E A`, N.
    const AXIAL_STIFFNESS: T;
    /// Wave speed `c = sqrt(E / rho)`, m/s.
    const WAVE_SPEED: T;
    /// Loss factor `eta`: the modulus is `E (1 + i eta)` in the frequency domain.
    const LOSS_FACTOR: T;
    /// Boundary conditions as linear functionals on `[U(0), U'(0), U(l), U'(l)]`: row 0 at the
    /// base, row 1 at the tip. How the ends are held is read from these alone.
    const BOUNDARY: [[T; 4]; 2];
    /// Right-hand side of [`Rod::BOUNDARY`] per unit axial tip force.
    const TIP_LOAD: [T; 2];
    /// Whether every derived constant is representable in `T` (false for an f32 derivation of a
    /// chain whose constants leave f32's range: its solvers then return an error).
    const REPRESENTABLE: bool = true;

    /// The link's absolute rotation rate `Omega_i`, rad/s.
    fn absolute_rate(pose: &Pose<N, T>) -> T;
    /// `z = k^2` of the undamped field equation `U'' + z U = ...` at `w^2 = w_sq`, 1/m^2.
    fn wave_number_sq(pose: &Pose<N, T>, w_sq: T) -> T;
    /// `g` of the static field equation `u'' + z(0) u = -g s` (the centrifugal load), 1/m^3.
    fn static_load(pose: &Pose<N, T>) -> T;
}

/// `[c0, c1, c2]`: the polynomial `c0 + c1 (i w) + c2 (i w)^2`.
pub type Poly<T> = [T; 3];

/// The derived coefficients of a chain's coupled system at one pose (indices from 0; see the
/// module docs for their place in the equations).
#[derive(Clone, Copy, Debug)]
pub struct Coefficients<const N: usize, T> {
    /// `z_k`, the undamped wave-number square of link `k`: `rho_k (w^2 + Omega_k^2) / E_k`.
    pub wave_number: [Poly<T>; N],
    /// `g_km`: `G_k = g_km T_m / (1 + i eta_k)`.
    pub base_load: [[Poly<T>; N]; N],
    /// The coefficient of `U_j'(l_j)` (before the complex modulus): `E_j A_j`.
    pub balance_own: [T; N],
    /// `beta_jk`: the coefficient of `int_0^{l_k} U_k ds` at the tip of link `j`.
    pub balance_integral: [[Poly<T>; N]; N],
    /// `tau_jm`: the coefficient of `T_m` at the tip of link `j`.
    pub balance_tip: [[Poly<T>; N]; N],
    /// `lambda_j`: the right side at the tip of link `j` per unit tip force.
    pub balance_load: [T; N],
    /// The chain's tip displacement along `e_N` is `sum_m tip_projection[m] T_m`.
    pub tip_projection: [T; N],
    /// Steady state: the uniform part `h0_k` of link `k`'s static load `G_k + h0_k + h1_k s`.
    pub static_uniform: [T; N],
    /// Steady state: the linear part `h1_k`.
    pub static_linear: [T; N],
    /// Steady state: the right side of the force balance at the tip of `j` (the outer links'
    /// rigid inertia).
    pub static_balance: [T; N],
    /// Point `s` of link `k` moves along `e_k` by `U_k(s) + sum_m point_projection[k][m] T_m`.
    pub point_projection: [[T; N]; N],
}

/// A serial chain's coupling as the products of two vectors per link, in the global frame
/// (what the transfer solve takes, in `O(N)`): the base load of link `k` is
/// `G_k = e_k . sum_{m<k} a_m T_m / c_k^2`, the force balance at tip `j` projects the outer links'
/// inertia `sum_{k>j} rho_k A_k (a_k int U_k + l_k sum_{m<k} a_m T_m)` on `e_j`, and
/// displacements project the links' axes on one another.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Serial<const N: usize, T> {
    /// `z_k`, as in [`Coefficients::wave_number`].
    pub wave_number: [Poly<T>; N],
    /// `a_k`: the acceleration of link `k`'s points per unit axial displacement,
    /// `((i w)^2 - Omega_k^2) e_k + (2 i w Omega_k + dOmega_k/dt) e_k^perp`, by component.
    pub motion: [[Poly<T>; 2]; N],
    /// `e_k = [cos theta_k, sin theta_k]`.
    pub axis: [[T; 2]; N],
}

/// A chain as derived by the macro. `N` is its number of links.
pub trait Coupled<const N: usize, T> {
    /// How the base of each link is held, as coefficients on `[U_k(0), U_k'(0)]`.
    const BASE: [[T; 2]; N];
    /// Link lengths, m.
    const LENGTH: [T; N];
    /// Axial stiffnesses `E_k A_k`, N.
    const AXIAL_STIFFNESS: [T; N];
    /// Wave speeds `c_k = sqrt(E_k / rho_k)`, m/s.
    const WAVE_SPEED: [T; N];
    /// Loss factors.
    const LOSS_FACTOR: [T; N];
    /// Whether every derived constant is representable in `T` (see [`Rod::REPRESENTABLE`]).
    const REPRESENTABLE: bool = true;
    /// Whether the derived coefficients are the products of [`Coupled::serial`] (checked by the
    /// macro): the solvers then take the transfer solve.
    const SERIAL: bool;
    /// The first link as a rod. A chain of one link is that rod (the same derived equations):
    /// every solver then takes the rod's path, the one routing policy for `N = 1`.
    type FirstLink: Rod<N, T>;
    /// The derived coefficients at a pose.
    fn coefficients(pose: &Pose<N, T>) -> Coefficients<N, T>;
    /// The serial factors at a pose (meaningful where [`Coupled::SERIAL`]).
    fn serial(pose: &Pose<N, T>) -> Serial<N, T>;
}

/// A chain derived in both scalars: what the generated methods take, for any `T: Real`.
pub trait DerivedChain<const N: usize>: Coupled<N, f64> + Coupled<N, f32> {}
impl<const N: usize, C: Coupled<N, f64> + Coupled<N, f32>> DerivedChain<N> for C {}

/// A declared chain in its scalar: what a [`crate::Simulation`] is generic over
/// (`Simulation<2, 4, TwoLink>`). Every `chain!` struct implements it.
pub trait Chain<const N: usize> {
    /// The scalar the chain is solved in.
    type Scalar: crate::Real;
    /// The derived chain behind it.
    #[doc(hidden)]
    type Derived: DerivedChain<N>;
    /// The chain's `steady_state` (whose refusals `Start::Steady` shares).
    #[doc(hidden)]
    fn steady_state(
        pose: &Pose<N, Self::Scalar>,
    ) -> Result<crate::SteadyState<N, Self::Scalar>, crate::Error>;
}

/// A link derived in both scalars.
pub trait DerivedLink<const N: usize>: Rod<N, f64> + Rod<N, f32> {}
impl<const N: usize, L: Rod<N, f64> + Rod<N, f32>> DerivedLink<N> for L {}
