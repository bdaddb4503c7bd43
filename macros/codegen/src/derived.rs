//! What the derivation yields for each link and each joint: the data that the coupled system
//! ([`crate::coupled`]), the emitter and the report read, apart from the derivation that
//! produces it ([`crate::derive`]).

use crate::model::Base;
use crate::symbolic::{Expr, Matrix};
use crate::symbols::Equation;

/// One named part of the link-frame acceleration.
#[derive(Clone, Debug)]
pub struct AccelerationTerm {
    /// `relative`, `centrifugal`, `Coriolis`, `Euler`, or `base (transport)`.
    pub name: &'static str,
    /// Component along the link, `e_i`.
    pub axial: Expr,
    /// Component across the link, `e_i` turned by +90 degrees.
    pub transverse: Expr,
}

/// The derivation for one link (numbered from 1).
#[derive(Clone, Debug)]
pub struct LinkDerivation {
    /// Link number, from 1.
    pub index: usize,
    /// `Q_{i-1,i} = Rz(phi_i)`.
    pub q_relative: Matrix,
    /// `Q_{0i} = Q_{0,i-1} Q_{i-1,i}` as multiplied out, before simplification.
    pub q_product: Matrix,
    /// `Q_{0i}` simplified by the trigonometric rules, then written in the absolute angle.
    pub q_absolute: Matrix,
    /// `r_i(s, t)` in the global frame (coupled kinematics: the base at the deformed tips).
    pub position: Matrix,
    /// `dr_i/dt`.
    pub velocity: Matrix,
    /// `d2r_i/dt2`.
    pub acceleration: Matrix,
    /// `Q_{0i}^T d2r_i/dt2`, split by kind.
    pub local_terms: Vec<AccelerationTerm>,
    /// `[dp_i/dt along, across]`, the velocity of the link's base in its frame, in the inner
    /// link's (`dp_(i-1)/dt` and its own motion at its tip, turned by `theta_(i-1) - theta_i`; zero
    /// for link 1, whose base point is fixed).
    pub base_velocity: [Expr; 2],
    /// Kinetic energy per unit length, `1/2 rho A |dr/dt|^2`, in the link's frame: the base
    /// velocity `dp_i/dt` plus the link's own.
    pub kinetic_density: Expr,
    /// Strain energy per unit length, `1/2 E A u'^2`.
    pub strain_density: Expr,
    /// The axial equation of the coupled chain.
    pub axial_coupled: Equation,
    /// The axial equation of the decoupled model (an independent rod turning at `Omega_i`).
    pub axial_decoupled: Equation,
    /// Its projection on the global X axis in `u_iX = u_i cos(theta_i)`, `u_iY = u_i sin(theta_i)`.
    pub global_x: Equation,
    /// Its projection on the global Y axis.
    pub global_y: Equation,
    /// The decoupled model's base and tip conditions.
    pub boundary: [Equation; 2],
    /// The decoupled model's base condition kind.
    pub base: Base,
    /// `z = k_i^2` of the frequency-domain equation `U'' + z U = 0`, in `w^2` and `Omega_i`.
    pub wave_number_sq: Expr,
    /// `g` of the static equation `u'' + z(0) u = -g s`.
    pub static_load: Expr,
    /// [`LinkDerivation::boundary`] as coefficients on `[U(0), U'(0), U(l), U'(l)]`.
    pub functionals: [[Expr; 4]; 2],
    /// Right-hand side of the functionals per unit tip force.
    pub tip_load: [Expr; 2],
    /// Its bending, for a link with `I` (`None`: rigid in bending).
    pub bending: Option<BendingDerivation>,
    /// The acceleration along the link of its point `s` when it turns by a small angle `psi`
    /// about its joint (the decoupled model's frame turning at `Omega_i`), per unit `s`, as
    /// `[c0, c1, c2]` of `(c0 + c1 (i w) + c2 (i w)^2) psi`: `-(dOmega/dt + 2 Omega (i w))`, the
    /// Euler and Coriolis forces of the turn (what a harmonic joint angle drives the axial field
    /// of a link rigid in bending with: its joint transmissibility).
    pub joint_rotation: [Expr; 3],
    /// The payload at its tip, for the last link of a chain that declares one.
    pub payload: Option<PayloadDerivation>,
}

/// The payload at the tip of the last link in the decoupled model: the body's energy and its
/// inertia in the tip's conditions, its mass `m_p` and inertia `J_p` kept as symbols.
#[derive(Clone, Debug)]
pub struct PayloadDerivation {
    /// `1/2 m_p |dr(l)/dt|^2 + 1/2 J_p (rate of the tip's frame)^2`, in the link's frame.
    pub kinetic_energy: Expr,
    /// The body's acceleration in the link's frame, along and across the link (across: zero for
    /// a link rigid in bending).
    pub acceleration: [Expr; 2],
    /// The tip's conditions with the body's inertia: the axial force, and for a bending link the
    /// shear and the moment.
    pub conditions: Vec<Equation>,
    /// `[c_u, c_0]` of the acceleration along the link in the frequency domain,
    /// `-(c_u U(l) + c_0)`, in `w^2` and the pose (what `Rod::payload_acceleration` computes).
    pub along: [Expr; 2],
}

/// A bending link in the decoupled model: the link in its own frame turning at `Omega_i`, its
/// two fields coupled by the transportation effect.
#[derive(Clone, Debug)]
pub struct BendingDerivation {
    /// `Q_{0i}^T d2r/dt2` of `r = Q_{0i} ((s + u) e_x + v e_y)`: along and across the link.
    pub acceleration: [Expr; 2],
    /// [`BendingDerivation::acceleration`] split by kind (relative, centrifugal: across, on `v`,
    /// the spin softening; Coriolis: the coupling of the fields; Euler).
    pub terms: Vec<AccelerationTerm>,
    /// `(N0 v')' = N0' v' + N0 v''`: the geometric stiffness of the steady axial force.
    pub geometric_stiffness: Expr,
    /// The axial balance `rho A a_x - E A u'' = 0`.
    pub axial: Equation,
    /// The transverse balance `rho A a_y + E I v'''' - (N0 v')' = 0`.
    pub transverse: Equation,
    /// `E I`.
    pub flexural_rigidity: Expr,
    /// The frequency-domain coefficients `[a_uu, a_uv, a_vu, a_vv]` of
    /// `N' = -a_uu U - a_uv V`, `Q' = a_vv V - a_vu U` (`N = E A U'`, `Q = E I V''' - N0 V'`),
    /// each as `[c0, c1, c2]` of `c0 + c1 (i w) + c2 (i w)^2`.
    pub field: [[Expr; 3]; 4],
    /// `[c0, c1]` of the rigid motion's acceleration across the link, `c0 + c1 s` (the static
    /// bending's load is `-rho A (c0 + c1 s)`).
    pub rigid_transverse: [Expr; 2],
}

/// Force balance at the tip of link `j` in the coupled chain:
/// `E_j A_j u_j'(l_j) = external - M_j e_j . sum_(m<=j) a_m(l_m) - sum_(j<m<N) M_m (e_j . a_m(l_m))
///  - sum_(k>j) int_0^{l_k} rho_k A_k (e_j . a_k) ds`,
///
/// with `a_k` the acceleration of link `k`'s own motion about its base (the outer links move with
/// the tip of every link inside them).
#[derive(Clone, Debug)]
pub struct JointBalance {
    /// The link `j` whose tip it is.
    pub link: usize,
    /// `E_j A_j u_j'(l_j)`.
    pub axial_force: Expr,
    /// The e_j-component of the external tip load `F e_N`.
    pub external: Expr,
    /// `(M_j, e_j . sum_(m<=j) a_m(l_m))`, then `(M_m, e_j . a_m(l_m))` for `j < m < N`: a mass
    /// outside a tip and the projection of what moves it (none at the last tip).
    pub translation: Vec<(Expr, Expr)>,
    /// `(k, e_j . a_k)` for the outer links `k > j`: the own motion's acceleration along the link.
    pub own: Vec<(usize, Expr)>,
}
