//! What the macro derives for a chain, as the traits the solvers take: the links as rods
//! ([`Rod`]) and the coupled chain ([`Coupled`]).
//!
//! The derived constants are given in `f64`, as derived; the solvers round them to their
//! scalar. The derived functions of the pose are generic over the scalar: one implementation
//! serves both precisions. Whether a scalar holds the derived constants at all is the one
//! thing that differs between them ([`Rod::MAGNITUDES`], [`Real::holds`]).

use crate::{Pose, Real};

/// One link's constants, each named: as derived (in `f64`, [`Rod::LINK`], to which a steady
/// state refers), or in a solver's scalar. A link's new constant is one more field here.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkConstants<T = f64> {
    /// Length `l`, m.
    pub length: T,
    /// Cross-section's area `A`, m².
    pub area: T,
    /// Axial stiffness `E A`, N.
    pub axial_stiffness: T,
    /// Wave speed `c = sqrt(E / rho)`, m/s.
    pub wave_speed: T,
    /// Loss factor `eta`: the modulus is `E (1 + i eta)` in the frequency domain.
    pub loss_factor: T,
}

impl LinkConstants {
    /// The constants in the scalar `T`.
    #[inline(always)]
    pub fn to<T: Real>(&self) -> LinkConstants<T> {
        let LinkConstants { length, area, axial_stiffness, wave_speed, loss_factor } = *self;
        LinkConstants {
            length: T::from_f64(length),
            area: T::from_f64(area),
            axial_stiffness: T::from_f64(axial_stiffness),
            wave_speed: T::from_f64(wave_speed),
            loss_factor: T::from_f64(loss_factor),
        }
    }
}

/// One link as derived by the macro. `N` is the chain's number of joints.
pub trait Rod<const N: usize> {
    /// The link's constants.
    const LINK: LinkConstants;
    /// Boundary conditions as linear functionals on `[U(0), U'(0), U(l), U'(l)]`: row 0 at the
    /// base, row 1 at the tip. How the ends are held is read from these alone.
    const BOUNDARY: [[f64; 4]; 2];
    /// Right-hand side of [`Rod::BOUNDARY`] per unit axial tip force.
    const TIP_LOAD: [f64; 2];
    /// The least and largest nonzero magnitude among the constants of the link's derivation
    /// (those above and those of its functions below): a scalar that does not hold them
    /// ([`Real::holds`]) refuses the link (`Error::NonFinite`).
    const MAGNITUDES: [f64; 2];
    /// The identity of the chain the link belongs to (its named links carry it: see
    /// [`crate::Link`]).
    const CHAIN: u64;

    /// The link's absolute rotation rate `Omega_i`, rad/s.
    fn absolute_rate<T: Real>(pose: &Pose<N, T>) -> T;
    /// `z = k^2` of the undamped field equation `U'' + z U = ...` at `w^2 = w_sq`, 1/m^2.
    fn wave_number_sq<T: Real>(pose: &Pose<N, T>, w_sq: T) -> T;
    /// `g` of the static field equation `u'' + z(0) u = -g s` (the centrifugal load), 1/m^3.
    fn static_load<T: Real>(pose: &Pose<N, T>) -> T;

    /// The acceleration along the link of a body at its tip, per unit of the body's mass, as
    /// `[c_u, c_0]` at `w^2 = w_sq`: in the frequency domain it is `-(c_u U(l) + c_0)`
    /// (`c_u = w^2 + Omega^2` and `c_0 = Omega^2 l` for a link turning about its joint), so that
    /// a payload of mass `m_p` makes the tip's condition `E A U'(l) = F + m_p (c_u U(l) + c_0)`;
    /// 1/s^2 and m/s^2. Derived for the last link of a chain that declares a payload; zero (no
    /// body at the tip) for every other.
    #[inline]
    fn payload_acceleration<T: Real>(pose: &Pose<N, T>, w_sq: T) -> [T; 2] {
        let _ = (pose, w_sq);
        [T::ZERO; 2]
    }

    /// The acceleration along the link of its point `s` when it turns by a small angle `psi` about
    /// its joint, per unit `s` and `psi`: `[c0, c1, c2]` of `c0 + c1 (i w) + c2 (i w)^2`
    /// (`-(dOmega/dt + 2 Omega i w)`: the Euler and Coriolis forces of the turn), 1/s^2. What a
    /// harmonic joint angle drives the axial field of a link rigid in bending with.
    fn joint_rotation<T: Real>(pose: &Pose<N, T>) -> Poly<T>;

    /// `E I`, N m^2, of a link that bends in the chain's plane; 0 (the default) for one rigid in
    /// bending.
    const FLEXURAL_RIGIDITY: f64 = 0.0;
    /// A bending link's field in the frequency domain: `[a_uu, a_uv, a_vu, a_vv]` of
    /// `N' = -a_uu U - a_uv V`, `Q' = a_vv V - a_vu U` (`N = E A U'`, `Q = E I V''' - N0 V'`), each a
    /// polynomial in `i w`, N/m^2 ([`crate::solvers::beam`]). Zero for a link rigid in bending.
    #[inline]
    fn bending_field<T: Real>(pose: &Pose<N, T>) -> [Poly<T>; 4] {
        let _ = pose;
        [[T::ZERO; 3]; 4]
    }
    /// A bending link's rigid-motion acceleration across it, `[c0, c1]` of `c0 + c1 s` (m/s^2 and
    /// 1/s^2): the load `-rho A (c0 + c1 s)` of its static bending. Zero for a link rigid in
    /// bending.
    #[inline]
    fn transverse_acceleration<T: Real>(pose: &Pose<N, T>) -> [T; 2] {
        let _ = pose;
        [T::ZERO; 2]
    }
}

/// `[c0, c1, c2]`: the polynomial `c0 + c1 (i w) + c2 (i w)^2`.
pub type Poly<T> = [T; 3];

/// Calls `$then!` with the coupled system's coefficients, each once with its layout, what it is
/// (for diagnostics) and its documentation: the runtime's [`Coefficients`] and the macro's
/// derivation and emission of them are all made from this one list.
///
/// Layouts: [`PolyVector`], [`PolySquare`], [`RealVector`], [`RealSquare`] (the real ones
/// independent of `w`).
#[doc(hidden)]
#[macro_export]
macro_rules! coupled_coefficients {
    ($then:ident) => {
        $then! {
            /// `z_k`, the undamped wave-number square of link `k`: `rho_k (w^2 + Omega_k^2) / E_k`.
            wave_number: PolyVector, "the wave number k² of a link";
            /// `g_km`: link `k`'s uniform load `G_k = g_km T_m / (1 + i eta_k)` from its base's
            /// acceleration.
            base_load: PolySquare, "the load G of a link's base acceleration";
            /// The coefficient of `U_j'(l_j)` (before the complex modulus): `E_j A_j`.
            balance_own: RealVector, "the axial stiffness E A in a joint's force balance";
            /// `beta_jk`: the coefficient of `int_0^{l_k} U_k ds` at the tip of link `j`.
            balance_integral: PolySquare, "the outer links' inertia in a joint's force balance";
            /// `tau_jm`: the coefficient of `T_m` at the tip of link `j`.
            balance_tip: PolySquare, "the tip values' inertia in a joint's force balance";
            /// `lambda_j`: the right side at the tip of link `j` per unit tip force.
            balance_load: RealVector, "the tip force in a joint's force balance";
            /// The chain's tip displacement along `e_N` is `sum_m tip_projection[m] T_m`.
            tip_projection: RealVector, "the tip displacement along the last link";
            /// Steady state: the uniform part `h0_k` of link `k`'s static load `G_k + h0_k + h1_k s`.
            static_uniform: RealVector, "the uniform static load of a link";
            /// Steady state: the linear part `h1_k`.
            static_linear: RealVector, "the centrifugal static load of a link";
            /// Steady state: the right side of the force balance at the tip of `j` (the outer
            /// links' rigid inertia).
            static_balance: RealVector, "the outer links' rigid inertia at a joint";
            /// Point `s` of link `k` moves along `e_k` by `U_k(s) + sum_m point_projection[k][m] T_m`.
            point_projection: RealSquare, "a point's displacement along its link";
        }
    };
}

/// Calls `$then!` with the factors of a serial chain's coupling (see [`Serial`]), as
/// [`coupled_coefficients!`] does for the coefficients. Layouts: [`PolyVector`], [`PolyPair`],
/// [`RealPair`].
#[doc(hidden)]
#[macro_export]
macro_rules! serial_factors {
    ($then:ident) => {
        $then! {
            /// `z_k`, as in [`Coefficients::wave_number`].
            wave_number: PolyVector, "the wave number k² of a link";
            /// `a_k`: the acceleration of link `k`'s points per unit axial displacement,
            /// `((i w)^2 - Omega_k^2) e_k + (2 i w Omega_k + dOmega_k/dt) e_k^perp`, by component.
            motion: PolyPair, "a link's acceleration per unit axial displacement";
            /// `e_k = [cos theta_k, sin theta_k]`.
            axis: RealPair, "a link's axis";
        }
    };
}

/// A polynomial in `i w` per link.
pub type PolyVector<const N: usize, T> = [Poly<T>; N];
/// A polynomial in `i w` per pair of links.
pub type PolySquare<const N: usize, T> = [[Poly<T>; N]; N];
/// A plane vector of polynomials in `i w` per link.
pub type PolyPair<const N: usize, T> = [[Poly<T>; 2]; N];
/// A number per link.
pub type RealVector<const N: usize, T> = [T; N];
/// A number per pair of links.
pub type RealSquare<const N: usize, T> = [[T; N]; N];
/// A plane vector per link.
pub type RealPair<const N: usize, T> = [[T; 2]; N];

/// The struct of one list of [`coupled_coefficients!`] or [`serial_factors!`].
macro_rules! layout_struct {
    ($(#[$struct_doc:meta])* $name:ident; $($(#[$doc:meta])* $field:ident: $layout:ident, $what:literal;)*) => {
        $(#[$struct_doc])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $name<const N: usize, T> {
            $($(#[$doc])* pub $field: $layout<N, T>,)*
        }

        impl<const N: usize, T: Real> $name<N, T> {
            /// The same with every polynomial in `i w` mapped by `f` (the real entries as they
            /// are).
            pub fn map_polynomials(&self, f: impl Fn(Poly<T>) -> Poly<T>) -> Self {
                $name { $($field: layout_struct!(@map f, self.$field, $layout),)* }
            }

            /// Whether every entry is finite (a pose's rates or accelerations can be so large
            /// that they overflow).
            pub fn is_finite(&self) -> bool {
                true $(&& layout_struct!(@finite self.$field, $layout))*
            }
        }
    };
    (@map $f:ident, $value:expr, PolyVector) => { $value.map(|p| $f(p)) };
    (@map $f:ident, $value:expr, PolySquare) => { $value.map(|row| row.map(|p| $f(p))) };
    (@map $f:ident, $value:expr, PolyPair) => { $value.map(|pair| pair.map(|p| $f(p))) };
    (@map $f:ident, $value:expr, RealVector) => { $value };
    (@map $f:ident, $value:expr, RealSquare) => { $value };
    (@map $f:ident, $value:expr, RealPair) => { $value };
    (@finite $value:expr, PolyVector) => { $value.iter().flatten().all(|x| x.is_finite()) };
    (@finite $value:expr, PolySquare) => { $value.iter().flatten().flatten().all(|x| x.is_finite()) };
    (@finite $value:expr, PolyPair) => { $value.iter().flatten().flatten().all(|x| x.is_finite()) };
    (@finite $value:expr, RealVector) => { $value.iter().all(|x| x.is_finite()) };
    (@finite $value:expr, RealSquare) => { $value.iter().flatten().all(|x| x.is_finite()) };
    (@finite $value:expr, RealPair) => { $value.iter().flatten().all(|x| x.is_finite()) };
}

macro_rules! coefficients_struct {
    ($($list:tt)*) => {
        layout_struct! {
            /// The derived coefficients of a chain's coupled system at one pose (indices from 0;
            /// see the chain solvers' module docs for their place in the equations).
            Coefficients; $($list)*
        }
    };
}
coupled_coefficients!(coefficients_struct);

macro_rules! serial_struct {
    ($($list:tt)*) => {
        layout_struct! {
            /// A serial chain's coupling as the products of two vectors per link, in the first
            /// link's frame (what the transfer solve takes, in `O(N)`): the base load of link `k`
            /// is `G_k = e_k . sum_{m<k} a_m T_m / c_k^2`, the force balance at tip `j` projects
            /// the outer links' inertia `sum_{k>j} rho_k A_k (a_k int U_k + l_k sum_{m<k} a_m T_m)`
            /// on `e_j`, and displacements project the links' axes on one another.
            Serial; $($list)*
        }
    };
}
serial_factors!(serial_struct);

/// A chain as derived by the macro. `N` is its number of links.
pub trait Coupled<const N: usize> {
    /// How the base of each link is held, as coefficients on `[U_k(0), U_k'(0)]`.
    const BASE: [[f64; 2]; N];
    /// The links' constants, base to tip.
    const LINKS: [LinkConstants; N];
    /// The least and largest nonzero magnitude among the derivation's constants (see
    /// [`Rod::MAGNITUDES`]).
    const MAGNITUDES: [f64; 2];
    /// The identity of the chain (its named links carry it: see [`crate::Link`]).
    const CHAIN: u64;
    /// Whether the derived coefficients are the products of [`Coupled::serial`] (checked by the
    /// macro): the solvers then take the transfer solve.
    const SERIAL: bool;
    /// Whether a link bends ([`Rod::FLEXURAL_RIGIDITY`] > 0): the coupled chain's solvers then
    /// take the bending chain's path ([`crate::solvers::chain`]), or refuse where they do not
    /// model it yet.
    const BENDS: bool = false;
    /// Each link's [`Rod::FLEXURAL_RIGIDITY`], N m^2 (0 rigid in bending).
    const FLEXURAL_RIGIDITIES: [f64; N] = [0.0; N];
    /// The hub at the tip of each link as `[m_h, J_h]`, kg and kg m^2 (zeros where there is none;
    /// the last link's tip carries the payload, given at run time).
    const HUBS: [[f64; 2]; N] = [[0.0; 2]; N];
    /// Each link's [`Rod::bending_field`] at the pose (zeros for a chain without bending).
    #[inline]
    fn bending_fields<T: Real>(pose: &Pose<N, T>) -> [[Poly<T>; 4]; N] {
        let _ = pose;
        [[[T::ZERO; 3]; 4]; N]
    }
    /// The turn of each link's frame from the one before, `[cos phi_k, sin phi_k]` with
    /// `phi_k = theta_k - theta_(k-1)` (`[1, 0]` for the first link), as derived from the
    /// frames' rotations `Q_(0,k-1)^T Q_0k`: what a joint turns the displacement and force across
    /// it by. Derived for a chain with bending (`[1, 0]` everywhere for the others, unused).
    #[inline]
    fn frame_turns<T: Real>(pose: &Pose<N, T>) -> [[T; 2]; N] {
        let _ = pose;
        [[T::ONE, T::ZERO]; N]
    }
    /// The first link as a rod. A chain of one link is that rod (the same derived equations):
    /// every solver then takes the rod's path, the one routing policy for `N = 1`.
    type FirstLink: Rod<N>;
    /// The mass of the chain's hubs, kg, lumped at its joints (in the outer masses of the
    /// coefficients; the chain solvers' bound on the divergence speed reads it).
    const HUB_MASS: f64 = 0.0;
    /// The derived coefficients at a pose, the chain carrying a payload of mass `payload_mass` at
    /// its tip (in the outer masses `M_j`; 0 for none).
    fn coefficients<T: Real>(pose: &Pose<N, T>, payload_mass: T) -> Coefficients<N, T>;
    /// The serial factors at a pose (meaningful where [`Coupled::SERIAL`]).
    fn serial<T: Real>(pose: &Pose<N, T>) -> Serial<N, T>;
}

/// A declared chain in its scalar: what a [`crate::Simulation`] is generic over
/// (`Simulation<2, 4, TwoLink>`). Every `chain!` struct implements it.
pub trait Chain<const N: usize> {
    /// The scalar the chain is solved in.
    type Scalar: Real;
    /// The derived chain behind it.
    #[doc(hidden)]
    type Derived: Coupled<N>;
    /// The chain's `steady_state` carrying `payload` (whose refusals `Start::Steady` shares).
    #[doc(hidden)]
    fn steady_state(
        pose: &Pose<N, Self::Scalar>,
        payload: crate::Payload<Self::Scalar>,
    ) -> Result<crate::SteadyState<N, Self::Scalar>, crate::Error>;
}
