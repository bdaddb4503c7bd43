//! What the solvers return, in their scalar (`f64` or `f32`); a link's field is evaluated by the
//! solvers' `field` module.

use core::fmt;

use crate::derived::LinkConstants;
use crate::error::finite;
use crate::solvers::beam::{self, BeamField, BendingState, Cantilever, LinkBending};
use crate::{Complex, Error, Link, Point, Real};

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
    /// The identity of the chain (its named links carry it).
    pub(crate) chain: u64,
}

/// The static state of one link: displacement and axial force along it and, for a link that
/// bends (declared with `I`), its static bending: transverse displacement, slope, bending moment
/// and shear force.
#[derive(Clone, Copy, PartialEq)]
pub struct LinkSteadyState<T = f64> {
    pub(crate) z: T,
    pub(crate) a: T,
    pub(crate) b: T,
    pub(crate) uniform: T,
    pub(crate) linear: T,
    /// The static bending of a bending link; `None` for a link rigid in bending.
    pub(crate) bending: Option<LinkBending<T>>,
    /// The link's constants, as derived (a reference to them: the result stays small, and each
    /// accessor converts the one it reads).
    pub(crate) link: &'static LinkConstants,
}

/// The static state of every link of an `N`-link chain.
#[derive(Clone, Copy, PartialEq)]
pub struct SteadyState<const N: usize, T = f64> {
    pub(crate) links: [LinkSteadyState<T>; N],
    /// The identity of the chain (its named links carry it).
    pub(crate) chain: u64,
}

impl<const N: usize, const M: usize, T: Real> Modes<N, M, T> {
    /// The eigenvalues `lambda = i w`: `Im lambda` the natural frequency, rad/s, ascending;
    /// `Re lambda > 0` a growing mode (a frozen-pose effect of relative joint rates).
    pub fn eigenvalues(&self) -> &[Complex<T>; M] {
        &self.eigenvalues
    }

    /// The natural frequencies `Im lambda`, rad/s, ascending.
    pub fn frequencies(&self) -> [T; M] {
        self.eigenvalues.map(|l| l.im)
    }

    /// Mode `mode` (0 = lowest) at a point: that link's own axial field, normalised as the type's
    /// documentation says. Costs one evaluation of the exact basis.
    #[inline]
    pub fn shape(&self, mode: usize, at: Point) -> Result<Complex<T>, Error> {
        let Some(fields) = self.fields.get(mode) else {
            return Err(Error::ModeOutOfRange { mode, max: M.saturating_sub(1) });
        };
        // A point of another link than these modes cover: out of their range.
        let link = at.link.index_in(self.chain)?;
        let local = link.checked_sub(self.first_link).unwrap_or(usize::MAX);
        let (k, s) = match Link(local).at(at.s).check(&self.lengths) {
            Err(Error::LinkOutOfRange { .. }) => {
                return Err(Error::LinkOutOfRange { link, links: self.first_link + N });
            }
            checked => checked?,
        };
        Ok(fields[k].value(self.lengths[k], s))
    }
}

impl<const N: usize, const M: usize, T: Real> fmt::Debug for Modes<N, M, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Modes").field("eigenvalues", &self.eigenvalues).finish()
    }
}

impl<T: Real> LinkSteadyState<T> {
    fn check(&self, s: f64) -> Result<T, Error> {
        Link(0).at(s).check(&[self.length()]).map(|(_, s)| s)
    }

    /// Axial displacement of the tip relative to the link's joint, `u(l)`, m (the elongation).
    pub fn tip_displacement(&self) -> T {
        self.at(self.length()).0
    }

    /// Axial force at the root, `E A u'(0)`, N (tension positive).
    pub fn root_force(&self) -> T {
        T::from_f64(self.link.axial_stiffness) * self.at(T::ZERO).1
    }

    /// Axial displacement at `s` (m from the joint) relative to the joint, m.
    pub fn displacement(&self, s: f64) -> Result<T, Error> {
        Ok(self.at(self.check(s)?).0)
    }

    /// Axial force `E A u'(s)` at `s`, N.
    pub fn axial_force(&self, s: f64) -> Result<T, Error> {
        Ok(T::from_f64(self.link.axial_stiffness) * self.at(self.check(s)?).1)
    }

    /// Axial stress `N / A = E u'(s)` at `s`, Pa (tension positive); `Err(NonFinite)` where a
    /// finite force over a small area overflows the scalar.
    pub fn axial_stress(&self, s: f64) -> Result<T, Error> {
        finite(self.axial_force(s)? / T::from_f64(self.link.area), "the axial stress N / A")
    }

    /// The link's length, m.
    pub fn length(&self) -> T {
        T::from_f64(self.link.length)
    }

    /// The static bending at `s` (m from the joint): the state the link's other bending accessors
    /// read. `Err(RigidInBending)` for a link declared without `I`.
    pub fn bending(&self, s: f64) -> Result<BendingState<T>, Error> {
        let bending = self.bending.ok_or(Error::RigidInBending)?;
        bending.at(self.check(s)?)
    }

    /// Transverse displacement `v0(s)` along the link frame's `e_y` at `s`, m.
    pub fn transverse_displacement(&self, s: f64) -> Result<T, Error> {
        Ok(self.bending(s)?.transverse_displacement)
    }

    /// Slope `v0'(s)` at `s`, rad.
    pub fn slope(&self, s: f64) -> Result<T, Error> {
        Ok(self.bending(s)?.slope)
    }

    /// Bending moment `E I v0''(s)` at `s`, N m: what the part beyond `s` exerts on the part
    /// before it, counterclockwise positive.
    pub fn bending_moment(&self, s: f64) -> Result<T, Error> {
        Ok(self.bending(s)?.bending_moment)
    }

    /// Shear force at `s` along `e_y`, N: `N0 v0' - E I v0'''`, the force across the link that
    /// the part beyond `s` exerts on the part before it.
    pub fn shear_force(&self, s: f64) -> Result<T, Error> {
        Ok(self.bending(s)?.shear_force)
    }

    /// Bending moment at the root, N m: what the link exerts on its joint (the joint's torque
    /// holds it).
    pub fn root_bending_moment(&self) -> Result<T, Error> {
        Ok(self.bending.ok_or(Error::RigidInBending)?.root_moment())
    }

    /// Shear force at the root along `e_y`, N: what the link exerts on its joint across it.
    pub fn root_shear_force(&self) -> Result<T, Error> {
        Ok(self.bending.ok_or(Error::RigidInBending)?.root_shear())
    }
}

impl<T: Real> fmt::Debug for LinkSteadyState<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("LinkSteadyState")
            .field("tip_displacement", &self.tip_displacement())
            .field("root_force", &self.root_force())
            .field("root_bending_moment", &self.root_bending_moment().ok())
            .field("root_shear_force", &self.root_shear_force().ok())
            .field("tip_bending", &self.bending(self.link.length).ok())
            .field("length", &self.length())
            .finish()
    }
}

impl<const N: usize, T: Real> SteadyState<N, T> {
    /// Each link's tip displacement relative to its joint, `u_k(l_k)`, m, base to tip.
    pub fn tip_displacements(&self) -> [T; N] {
        self.links.map(|l| l.tip_displacement())
    }

    /// Each link's axial force at its root, `E_k A_k u_k'(0)`, N (tension positive).
    pub fn root_forces(&self) -> [T; N] {
        self.links.map(|l| l.root_force())
    }

    /// Axial displacement at a point, relative to its link's joint, m.
    pub fn displacement(&self, at: Point) -> Result<T, Error> {
        let (k, _) = at.check_in(self.chain, &self.links.map(|l| l.link.length))?;
        self.links[k].displacement(at.s)
    }

    /// Axial force at a point, N.
    pub fn axial_force(&self, at: Point) -> Result<T, Error> {
        let (k, _) = at.check_in(self.chain, &self.links.map(|l| l.link.length))?;
        self.links[k].axial_force(at.s)
    }

    /// Axial stress `N / A` at a point, Pa (tension positive).
    pub fn axial_stress(&self, at: Point) -> Result<T, Error> {
        let (k, _) = at.check_in(self.chain, &self.links.map(|l| l.link.length))?;
        self.links[k].axial_stress(at.s)
    }

    /// The static bending at a point of a bending link (`Err(RigidInBending)` on a link
    /// declared without `I`): its transverse displacement, slope, bending moment and shear force
    /// ([`LinkSteadyState::bending`]).
    pub fn bending(&self, at: Point) -> Result<BendingState<T>, Error> {
        let (k, _) = at.check_in(self.chain, &self.links.map(|l| l.link.length))?;
        self.links[k].bending(at.s)
    }

    /// The links' states, base to tip.
    pub fn links(&self) -> &[LinkSteadyState<T>; N] {
        &self.links
    }
}

impl<const N: usize, T: Real> fmt::Debug for SteadyState<N, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SteadyState")
            .field("tip_displacements", &self.tip_displacements())
            .field("root_forces", &self.root_forces())
            .field("root_bending_moments", &self.links.map(|l| l.root_bending_moment().ok()))
            .finish()
    }
}

/// One mode of a bending link in the decoupled model (the link turning at its absolute rate,
/// clamped at its joint, free at its tip: the rotating cantilever), undamped: its natural
/// frequency and its shape along and across the link.
///
/// Turning, the Coriolis force couples the fields a quarter period apart: the shape is
/// `(U(s), V(s)) = (U, i W)` with `U` and `W` real, the displacement across the link a quarter
/// period behind the one along it (`v = -W sin(w t)` where `u = U cos(w t)`). At rest a mode is
/// axial (`W = 0`) or bending (`U = 0`). The shape is normalised to a unit tip displacement,
/// `U(l)^2 + W(l)^2 = 1`, the larger of `U(l)` and `W(l)` positive.
#[derive(Clone, Copy, Debug)]
pub struct BendingMode<T: Real = f64> {
    pub(crate) frequency: T,
    pub(crate) cantilever: Cantilever<T>,
    /// The undamped field at the frequency, on `(U, W)`.
    pub(crate) field: BeamField<T>,
}

/// The nodes and weights of 8-point Gauss–Legendre quadrature on `[-1, 1]` (the nodes' positive
/// half; the rule is symmetric).
const GAUSS_8: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// The panels the energy integrals start from and the most they are refined to (doubling).
const PANELS: (usize, usize) = (4, 256);

impl<T: Real> BendingMode<T> {
    /// The natural frequency `w`, rad/s.
    pub fn frequency(&self) -> T {
        self.frequency
    }

    /// `[U(s), V(s)]`, the displacement along and across the link at `s` (m from its joint),
    /// normalised as the type says (`V` is `i W`): one carry of the link's frame.
    pub fn at(&self, s: f64) -> Result<[Complex<T>; 2], Error> {
        let s = Link(0).at(s).check(&[self.cantilever.length]).map(|(_, s)| s)?;
        let ([state], _) = self.cantilever.mode_states(self.frequency, &self.field, &[s])?;
        Ok([Complex::new(state[0], T::ZERO), Complex::new(T::ZERO, state[2])])
    }

    /// `[axial, bending]`: the shares of the mode's kinetic energy in the axial and in the
    /// transverse field, `int rho A U^2 ds` against `int rho A W^2 ds` (a tip body's mass
    /// with the tip's `U(l)^2` and `W(l)^2`, its rotary inertia with `W'(l)^2`), summing to one.
    ///
    /// The integrals are composite 8-point Gauss–Legendre on equal panels, doubled from 4 until
    /// two successive ones agree to `0.01 sqrt(epsilon)` of the total, or until their difference,
    /// below `sqrt(epsilon)`, no longer falls by 4 (the states' own rounding: a mode whose tip
    /// barely moves, scaled to a unit tip displacement); `Err(NoConvergence)` past 256 panels.
    pub fn energy_shares(&self) -> Result<[T; 2], Error> {
        let c = self.cantilever;
        let rule = gauss_8();
        let integrals = |panels: usize| -> Result<[T; 2], Error> {
            let half = c.length / T::from_usize(2 * panels);
            let mut sum = [T::ZERO; 2];
            let mut tip = [T::ZERO; 6];
            for p in 0..panels {
                let mid = half * T::from_usize(2 * p + 1);
                let points = rule.map(|(x, _)| mid + half * T::from_f64(x));
                let (states, at_tip) = c.mode_states(self.frequency, &self.field, &points)?;
                for (state, &(_, weight)) in states.iter().zip(&rule) {
                    let weight = T::from_f64(weight) * half * c.rho_a;
                    sum[0] += weight * state[0] * state[0];
                    sum[1] += weight * state[2] * state[2];
                }
                tip = at_tip;
            }
            // The tip body: its mass with the tip's displacements, its rotary inertia with the slope.
            let m = c.tip.mass;
            Ok([sum[0] + m * tip[0] * tip[0], sum[1] + m * tip[2] * tip[2] + c.tip.inertia * tip[3] * tip[3]])
        };
        shares(integrals)
    }
}

/// The 8-point Gauss–Legendre rule on `[-1, 1]`, its nodes ascending, with their weights.
fn gauss_8() -> [(f64, f64); 8] {
    core::array::from_fn(|k| if k < 4 { (-GAUSS_8[3 - k].0, GAUSS_8[3 - k].1) } else { GAUSS_8[k - 4] })
}

/// `[axial, bending]` shares of a mode's kinetic energy from its integrals over `panels` equal
/// panels (`integrals(panels)`), doubled from [`PANELS`]`.0` until two successive ones agree to
/// `0.01 sqrt(epsilon)` of the total, or until their difference, below `sqrt(epsilon)`, no longer
/// falls by 4 (the states' own rounding: a mode whose tip barely moves, scaled up to a unit tip
/// displacement); `Err(NoConvergence)` past [`PANELS`]`.1`.
fn shares<T: Real>(integrals: impl Fn(usize) -> Result<[T; 2], Error>) -> Result<[T; 2], Error> {
    let tolerance = T::from_f64(0.01) * T::EPSILON.sqrt();
    let mut panels = PANELS.0;
    let mut coarse = integrals(panels)?;
    let mut last_change = T::INFINITY;
    while panels < PANELS.1 {
        panels *= 2;
        let fine = integrals(panels)?;
        let total = fine[0] + fine[1];
        if !(total > T::ZERO && total.is_finite()) {
            return Err(Error::NonFinite { what: "the kinetic energy of a bending mode" });
        }
        let change = ((fine[0] - coarse[0]).abs() + (fine[1] - coarse[1]).abs()) / total;
        // Converged; or settled on the rounding of the states themselves, which each panel's
        // carry makes anew: the rule's error falls as `panels^-16`, so two doublings that no
        // longer shrink the change by 4 are that floor.
        let settled = change > T::from_f64(0.25) * last_change && change <= T::EPSILON.sqrt();
        if change <= tolerance || settled {
            return Ok([fine[0] / total, fine[1] / total]);
        }
        last_change = change;
        coarse = fine;
    }
    Err(Error::NoConvergence)
}

/// One free vibration of the coupled chain of bending links, undamped at a frozen pose at rest or
/// turning rigidly: its natural frequency and its shape along and across every link.
///
/// The shape at a point is `[U, V]`, its displacement along and across its link from where the
/// rigid motion puts it, in the link's frame (the inner links' tip displacements and slopes
/// included). It is complex: turning, the Coriolis force puts the displacement across a link a
/// quarter period behind the one along it, and a bent joint turns the one into the other. It is
/// normalised to a unit displacement of the last tip, `|U(l)|^2 + |V(l)|^2 = 1`, the larger of
/// the two real and positive.
#[derive(Clone, Copy, Debug)]
pub struct ChainMode<const N: usize, T: Real = f64> {
    pub(crate) frequency: T,
    /// Each link's undamped field at the frequency, on `(U, V)`.
    pub(crate) fields: [BeamField<Complex<T>>; N],
    /// Each link's state at its base.
    pub(crate) bases: [beam::State<Complex<T>>; N],
    /// Each link's mass per length `rho A`, kg/m, and the body at its tip (a hub, the payload).
    pub(crate) masses: [(T, crate::Payload<T>); N],
    /// The identity of the chain (its named links carry it).
    pub(crate) chain: u64,
}

impl<const N: usize, T: Real> ChainMode<N, T> {
    /// The natural frequency `w`, rad/s.
    pub fn frequency(&self) -> T {
        self.frequency
    }

    /// `[U, V]` at `at`, normalised as the type says: one carry of its link's base state to it.
    pub fn at(&self, at: Point) -> Result<[Complex<T>; 2], Error> {
        let lengths = self.fields.map(|f| f.length);
        let (k, s) = at.check_in(self.chain, &lengths)?;
        let (Some(field), Some(base)) = (self.fields.get(k), self.bases.get(k)) else {
            return Err(Error::LinkOutOfRange { link: k, links: N });
        };
        let state = beam::state_at(field, base, s)?;
        Ok([state[0], state[2]])
    }

    /// `[axial, bending]`: the shares of the mode's kinetic energy in the axial and in the
    /// transverse fields of all the links, `sum int rho A |U|^2 ds` against `sum int rho A |V|^2
    /// ds` (each hub's and the payload's mass with its point's `|U|^2` and `|V|^2`, its rotary
    /// inertia with `|V'|^2`), summing to one; integrated as [`BendingMode::energy_shares`]
    /// integrates them, each point one carry of its link's base state.
    pub fn energy_shares(&self) -> Result<[T; 2], Error> {
        let rule = gauss_8();
        let integrals = |panels: usize| -> Result<[T; 2], Error> {
            let mut sum = [T::ZERO; 2];
            for ((field, base), (rho_a, body)) in self.fields.iter().zip(&self.bases).zip(&self.masses) {
                let half = field.length / T::from_usize(2 * panels);
                for p in 0..panels {
                    let mid = half * T::from_usize(2 * p + 1);
                    for &(x, weight) in &rule {
                        let state = beam::state_at(field, base, mid + half * T::from_f64(x))?;
                        let weight = T::from_f64(weight) * half * *rho_a;
                        sum[0] += weight * state[0].norm_sqr();
                        sum[1] += weight * state[2].norm_sqr();
                    }
                }
                let tip = beam::state_at(field, base, field.length)?;
                sum[0] += body.mass * tip[0].norm_sqr();
                sum[1] += body.mass * tip[2].norm_sqr() + body.inertia * tip[3].norm_sqr();
            }
            Ok(sum)
        };
        shares(integrals)
    }
}
