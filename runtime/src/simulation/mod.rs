//! The chain in motion: the time-domain response along a prescribed joint motion.
//!
//! Each link's axial displacement is expanded in `M` trial functions ([`basis`]), and the
//! equations of motion at every instant are the frequency domain's derived coefficients at that
//! instant's pose read as differential operators (`i w` is `d/dt`: the derivation is of the
//! instantaneous equations, the frequency domain freezes them). Galerkin's method gives
//! `M(t) q'' + C(t) q' + K(t) q = f(t)` with `N M` unknowns, stepped by the trapezoidal rule
//! (Newmark's average acceleration): second order, unconditionally stable, no numerical damping
//! of the stiff high modes, and for constant coefficients it conserves every quadratic invariant
//! of the undamped system exactly (the rotating frame's energy integral among them).

mod basis;
mod operator;

use core::marker::PhantomData;

use crate::derived::{Chain, Coefficients, Coupled};
use crate::error::finite;
use crate::{Error, Motion, Point, Pose, Real};
use basis::LinkBasis;

/// The most unknowns (links times trial functions per link) a [`Simulation`] takes, checked when
/// the call is built: a step's matrix lives on the stack, `(N M)^2` scalars, which the step holds
/// about three times (at the limit 128 KiB each in f64).
pub const MAX_UNKNOWNS: usize = 128;

/// Causal damping for the time domain: `C += mass M_k + stiffness_k K_k` on every link `k`'s own
/// mass `M_k = rho_k A_k int phi phi` and elastic stiffness `K_k = E_k A_k int phi' phi'`.
///
/// The frequency domain's loss factor `eta` (hysteretic, `E (1 + i eta)`: no causal time-domain
/// equivalent) acts on the same elastic stiffness; at one frequency `w` the stiffness-
/// proportional `stiffness_k = eta_k / w` dissipates exactly as it does (`i w stiffness_k K_k =
/// i eta_k K_k`): [`Damping::loss_factor_at`] for one loss factor on every link,
/// [`Damping::declared_loss_factors_at`] for each link's declared `eta`. Above `w` it dissipates
/// more, below less. For one link, a mode of frequency `w` has the damping ratio
/// `mass / (2 w) + stiffness w_el^2 / (2 w)`, `w_el` its frequency without the centrifugal
/// softening; in a chain the joints' inertia coupling is not damped, so the ratios of its modes
/// are not that formula (`docs/model.md` §9).
///
/// The constructors take any value; the simulation refuses, when it is built, a coefficient or
/// loss factor that is negative ([`Error::NegativeDamping`]), a matching frequency `w` that is
/// zero or negative ([`Error::DampingFrequency`]), and a NaN or infinite one, or an `eta / w`
/// that overflows ([`Error::NonFinite`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Damping<T = f64>(Given<T>);

/// A [`Damping`] as its constructor was given it, for the simulation to check and name what is
/// wrong.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Given<T> {
    Rayleigh { mass: T, stiffness: T },
    LossFactor { eta: T, w: T },
    DeclaredLossFactors { w: T },
}

impl<T: Real> Damping<T> {
    /// No damping.
    pub fn none() -> Self {
        Damping::rayleigh(T::ZERO, T::ZERO)
    }

    /// Rayleigh damping, the same on every link: `mass` (1/s) times its own mass, `stiffness`
    /// (s) times its elastic stiffness. Both finite and `>= 0`.
    pub fn rayleigh(mass: T, stiffness: T) -> Self {
        Damping(Given::Rayleigh { mass, stiffness })
    }

    /// The loss factor `eta` (finite, `>= 0`) on every link, matched at `w` rad/s (finite,
    /// `> 0`): `stiffness = eta / w`.
    pub fn loss_factor_at(eta: T, w: T) -> Self {
        Damping(Given::LossFactor { eta, w })
    }

    /// Each link's declared loss factor `eta_k` (`chain!`'s `eta`), matched at `w` rad/s (finite,
    /// `> 0`): `stiffness_k = eta_k / w`. At `w` the harmonic response is the damped `receptance`.
    pub fn declared_loss_factors_at(w: T) -> Self {
        Damping(Given::DeclaredLossFactors { w })
    }

    /// The coefficients a step takes: each input finite and `>= 0`, a matching frequency `> 0`,
    /// and the coefficients they make finite.
    fn resolve(&self) -> Result<DampingCoefficients<T>, Error> {
        let matched = |w: T| {
            finite(w, "damping.w")?;
            if w <= T::ZERO { Err(Error::DampingFrequency { w: w.to_f64() }) } else { Ok(w) }
        };
        let overflow = |x: T| {
            let what = "eta / w (a matching frequency so small that it overflows)";
            if x.is_finite() { Ok(x) } else { Err(Error::NonFinite { what }) }
        };
        let mut c = DampingCoefficients::NONE;
        match self.0 {
            Given::Rayleigh { mass, stiffness } => {
                c.mass = coefficient(mass, "damping.mass")?;
                c.stiffness = coefficient(stiffness, "damping.stiffness")?;
            }
            Given::LossFactor { eta, w } => {
                let eta = coefficient(eta, "damping.eta")?;
                c.stiffness = overflow(eta / matched(w)?)?;
            }
            Given::DeclaredLossFactors { w } => c.per_loss_factor = overflow(T::one() / matched(w)?)?,
        }
        Ok(c)
    }
}

/// What a step reads of a [`Damping`]: `C += mass M_k + (stiffness + per_loss_factor eta_k) K_k`
/// on link `k` of declared loss factor `eta_k`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct DampingCoefficients<T> {
    mass: T,
    stiffness: T,
    per_loss_factor: T,
}

impl<T: Real> DampingCoefficients<T> {
    /// No damping.
    const NONE: Self = DampingCoefficients { mass: T::ZERO, stiffness: T::ZERO, per_loss_factor: T::ZERO };

    /// The stiffness-proportional coefficient of a link with the loss factor `eta`, s.
    fn stiffness_of(&self, eta: T) -> T {
        self.stiffness + self.per_loss_factor * eta
    }
}

/// `x` if finite and `>= 0`; `NonFinite` or `NegativeDamping` naming `what` otherwise.
fn coefficient<T: Real>(x: T, what: &'static str) -> Result<T, Error> {
    finite(x, what)?;
    if x < T::ZERO { Err(Error::NegativeDamping { what, value: x.to_f64() }) } else { Ok(x) }
}

impl<T: Real> Default for Damping<T> {
    fn default() -> Self {
        Damping::none()
    }
}

/// The elastic state the simulation starts from, at `t = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start<const N: usize, const M: usize, T = f64> {
    /// Undeformed and without elastic velocity.
    AtRest,
    /// The static deformation of the initial pose (the discretised steady state), at rest.
    Steady,
    /// The given coordinates of every link's trial functions (see [`Simulation::coordinates`])
    /// and their rates.
    State {
        /// Coordinates, m.
        displacement: [[T; M]; N],
        /// Their time derivatives, m/s.
        velocity: [[T; M]; N],
    },
}

/// What a step reads and writes.
#[doc(hidden)]
#[derive(Clone, Copy, Debug)]
pub struct State<const N: usize, const M: usize, T> {
    /// In f64 whatever `T`: an f32 clock stops resolving a step after 2^24 of them (and rounds the
    /// steps before).
    time: f64,
    pose: Pose<N, T>,
    forces: [T; N],
    q: [[T; M]; N],
    v: [[T; M]; N],
    a: [[T; M]; N],
    damping: DampingCoefficients<T>,
    basis: [LinkBasis<M, T>; N],
    lengths: [T; N],
    /// The payload's mass at the chain's tip, kg (in the coefficients' outer masses).
    payload: T,
    /// The derived coefficients at `pose`.
    co: Coefficients<N, T>,
}

/// A chain of `N` links in motion, `M` trial functions per link, in the scalar of the chain `C`
/// (`Simulation<2, 4, TwoLink>`, or `Simulation<2, 4, TwoLink<f32>>` in single precision).
///
/// [`step`](Simulation::step) advances one sample without allocating: what a control loop or a
/// firmware runs. [`run`](Simulation::run) drives a whole [`Motion`] and calls an observer per
/// sample.
#[derive(Clone, Copy, Debug)]
pub struct Simulation<const N: usize, const M: usize, C: Chain<N>> {
    state: State<N, M, C::Scalar>,
    chain: PhantomData<C>,
}

impl<const N: usize, const M: usize, C: Chain<N>> Simulation<N, M, C> {
    /// A simulation at `t = 0` in `pose`, from `start`, with `damping`, no tip force (apply one
    /// with [`Simulation::apply_forces`]), the chain carrying `payload` at its tip (its mass
    /// loads the axial field; [`crate::Payload::NONE`] for none). `Start::Steady` is refused where
    /// `steady_state` is: past a critical speed, and for a free base in motion. (From other
    /// starts a pose past a critical speed is simulated: its response grows, as the diverging
    /// mode does.)
    pub fn new(
        pose: &Pose<N, C::Scalar>,
        start: Start<N, M, C::Scalar>,
        damping: Damping<C::Scalar>,
        payload: crate::Payload<C::Scalar>,
    ) -> Result<Self, Error> {
        if <C::Derived as crate::derived::Coupled<N>>::BENDS {
            return Err(Error::BendingNotModelled { solver: "the time domain (`Simulation`)" });
        }
        let payload = payload.checked()?;
        if let Start::Steady = start {
            C::steady_state(pose, payload)?;
        }
        crate::solvers::rod::check_scalar::<C::Scalar>(
            <C::Derived as crate::derived::Coupled<N>>::MAGNITUDES,
        )?;
        let state = operator::start::<N, M, C::Scalar, C::Derived>(pose, start, damping, payload.mass)?;
        Ok(Simulation { state, chain: PhantomData })
    }

    /// Applies the tip `forces` (as [`Simulation::step`] takes them) from now on, without a step:
    /// a step in the load at the present instant (the acceleration follows from the equations of
    /// motion; the energy integral then counts the new load).
    pub fn apply_forces(&mut self, forces: &[C::Scalar; N]) -> Result<(), Error> {
        operator::apply::<N, M, C::Scalar, C::Derived>(&mut self.state, forces)
    }

    /// Advances by `dt` seconds, to the `pose` of the joints at the step's end, under the axial
    /// `forces` at the step's end (`forces[k]` at the tip of link `k`, along its axis: the last
    /// one is `receptance`'s tip force). `Err` for a non-positive `dt`, a non-finite input, or a
    /// singular step (the state is then unchanged).
    pub fn step(
        &mut self,
        dt: C::Scalar,
        pose: &Pose<N, C::Scalar>,
        forces: &[C::Scalar; N],
    ) -> Result<(), Error> {
        operator::step::<N, M, C::Scalar, C::Derived>(&mut self.state, dt, pose, forces)
    }

    /// Runs `steps` steps of `dt` along `motion`, calling `observe` at the start and after every
    /// step. The tip forces at the end of each step are `forces(t, &self)`, `t` the step's end and
    /// `self` the state at its start (a feedback law sees the state one step late, as a sampled
    /// controller does).
    pub fn run(
        &mut self,
        motion: &impl Motion<N, C::Scalar>,
        mut forces: impl FnMut(C::Scalar, &Self) -> [C::Scalar; N],
        dt: C::Scalar,
        steps: usize,
        mut observe: impl FnMut(&Self),
    ) -> Result<(), Error> {
        let (start, dt_f64) = (self.state.time, dt.to_f64());
        observe(self);
        for n in 1..=steps {
            // From the start, not accumulated (no drift of the sampling instants), in f64.
            let t = start + dt_f64 * n as f64;
            let at = C::Scalar::from_f64(t);
            let load = forces(at, self);
            self.step(C::Scalar::from_f64(t - self.state.time), &motion.pose(at), &load)?;
            observe(self);
        }
        Ok(())
    }

    /// The time, s.
    pub fn time(&self) -> C::Scalar {
        C::Scalar::from_f64(self.state.time)
    }

    /// The joints' pose now.
    pub fn pose(&self) -> &Pose<N, C::Scalar> {
        &self.state.pose
    }

    /// The coordinates of every link's trial functions, m (link `k`'s field is
    /// `U_k(s) = sum_j coordinates[k][j] phi_kj(s)`; docs/model.md lists the `phi_kj`).
    pub fn coordinates(&self) -> &[[C::Scalar; M]; N] {
        &self.state.q
    }

    /// Their rates, m/s.
    pub fn velocities(&self) -> &[[C::Scalar; M]; N] {
        &self.state.v
    }

    /// Every link's elastic tip displacement `U_k(l_k)` along its own axis, m.
    pub fn tip_values(&self) -> [C::Scalar; N] {
        core::array::from_fn(|k| {
            (0..M).fold(C::Scalar::ZERO, |acc, j| acc + self.state.basis[k].tip[j] * self.state.q[k][j])
        })
    }

    /// The chain's tip displacement along the last link, base motion included, m (what
    /// `receptance` gives per unit tip force in the frequency domain).
    pub fn tip_displacement(&self) -> C::Scalar {
        let tips = self.tip_values();
        (0..N).fold(C::Scalar::ZERO, |acc, m| acc + self.state.co.tip_projection[m] * tips[m])
    }

    /// The elastic displacement of a point along its link's axis, base motion included, m.
    pub fn displacement(&self, at: Point) -> Result<C::Scalar, Error> {
        let (k, s) = at.check_in(<C::Derived as Coupled<N>>::CHAIN, &self.state.lengths)?;
        let (Some(basis), Some(q), Some(projection)) =
            (self.state.basis.get(k), self.state.q.get(k), self.state.co.point_projection.get(k))
        else {
            return Err(Error::LinkOutOfRange { link: k, links: N });
        };
        let values = basis.at(s);
        let own = values.iter().zip(q).fold(C::Scalar::ZERO, |acc, (v, q)| acc + v.0 * *q);
        let tips = self.tip_values();
        Ok(projection.iter().zip(&tips).fold(own, |acc, (p, t)| acc + *p * *t))
    }

    /// The axial force `E A U'(s)` at a point, N, from the trial functions' slopes (which
    /// converge more slowly in `M` than the displacements: at a root, [`Simulation::root_forces`]
    /// is the accurate one).
    pub fn axial_force(&self, at: Point) -> Result<C::Scalar, Error> {
        let (k, s) = at.check_in(<C::Derived as Coupled<N>>::CHAIN, &self.state.lengths)?;
        let (Some(basis), Some(q), Some(&stiffness)) =
            (self.state.basis.get(k), self.state.q.get(k), self.state.co.balance_own.get(k))
        else {
            return Err(Error::LinkOutOfRange { link: k, links: N });
        };
        let slope = basis.at(s).iter().zip(q).fold(C::Scalar::ZERO, |acc, (v, q)| acc + v.1 * *q);
        Ok(stiffness * slope)
    }

    /// Every link's axial force at its root, N (tension positive), base to tip: from the link's
    /// equilibrium (the force at its tip less its loads and inertia along it), which converges
    /// as fast as the displacements.
    pub fn root_forces(&self) -> [C::Scalar; N] {
        operator::root_forces::<N, M, C::Scalar, C::Derived>(&self.state)
    }

    /// The elastic energy `sum_k E_k A_k int U_k'^2 ds / 2`, with a base spring's `k U_1(0)^2 / 2`, J.
    pub fn elastic_energy(&self) -> C::Scalar {
        let mut sum = C::Scalar::ZERO;
        for k in 0..N {
            let (b, q) = (&self.state.basis[k], &self.state.q[k]);
            let mut link = C::Scalar::ZERO;
            for i in 0..M {
                for j in 0..M {
                    link += q[i] * b.stiffness[i][j] * q[j];
                }
            }
            sum += self.state.co.balance_own[k] * link;
        }
        C::Scalar::from_f64(0.5) * sum
    }

    /// The rotating frame's energy integral `q'.M q' / 2 + q.K q / 2 - f.q` at the present pose
    /// and loads, J: conserved while the chain turns rigidly at a constant rate, undamped, under
    /// constant tip forces (the Jacobi integral, `T2 - T0 + V` relative to the undeformed chain).
    pub fn energy_integral(&self) -> C::Scalar {
        operator::energy_integral::<N, M, C::Scalar, C::Derived>(&self.state)
    }
}

#[cfg(test)]
mod tests {
    use std::string::ToString;

    use super::*;

    /// Each refusal names what is wrong: a negative coefficient as negative, a zero or negative
    /// matching frequency as such, NaN and infinities as non-finite; in both scalars.
    #[test]
    fn damping_refusals_say_what_is_wrong() {
        let negative = |what, value| Err(Error::NegativeDamping { what, value });
        let non_finite = |what| Err(Error::NonFinite { what });
        assert_eq!(Damping::rayleigh(-100.0, 0.0).resolve().map(|_| ()), negative("damping.mass", -100.0));
        assert_eq!(Damping::rayleigh(0.0, -1e-6).resolve().map(|_| ()), negative("damping.stiffness", -1e-6));
        assert_eq!(Damping::rayleigh(f64::NAN, 0.0).resolve().map(|_| ()), non_finite("damping.mass"));
        assert_eq!(
            Damping::rayleigh(0.0, f64::INFINITY).resolve().map(|_| ()),
            non_finite("damping.stiffness")
        );
        assert_eq!(
            Damping::loss_factor_at(-0.01, 100.0).resolve().map(|_| ()),
            negative("damping.eta", -0.01)
        );
        assert_eq!(Damping::loss_factor_at(f64::NAN, 100.0).resolve().map(|_| ()), non_finite("damping.eta"));
        for w in [0.0, -0.0, -100.0] {
            assert_eq!(
                Damping::loss_factor_at(0.01, w).resolve().map(|_| ()),
                Err(Error::DampingFrequency { w })
            );
            assert_eq!(
                Damping::declared_loss_factors_at(w).resolve().map(|_| ()),
                Err(Error::DampingFrequency { w })
            );
        }
        for w in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(Damping::loss_factor_at(0.01, w).resolve().map(|_| ()), non_finite("damping.w"));
            assert_eq!(Damping::declared_loss_factors_at(w).resolve().map(|_| ()), non_finite("damping.w"));
        }
        // A positive frequency so small that `eta / w` or `1 / w` overflows.
        for d in [Damping::loss_factor_at(1.0, 1e-310), Damping::declared_loss_factors_at(1e-310)] {
            assert!(
                matches!(d.resolve().map(|_| ()), Err(Error::NonFinite { what }) if what.starts_with("eta / w"))
            );
        }
        assert_eq!(
            Damping::<f32>::rayleigh(-100.0, 0.0).resolve().map(|_| ()),
            negative("damping.mass", -100.0)
        );
        assert_eq!(
            Damping::<f32>::loss_factor_at(0.01, 0.0).resolve().map(|_| ()),
            Err(Error::DampingFrequency { w: 0.0 })
        );
        assert!(matches!(
            Damping::<f32>::declared_loss_factors_at(1e-39).resolve().map(|_| ()),
            Err(Error::NonFinite { .. })
        ));
        // A finite negative damping and a matching frequency of 0: neither is called non-finite.
        for d in [Damping::rayleigh(-100.0, 0.0), Damping::loss_factor_at(0.01, 0.0)] {
            let text = d.resolve().map(|_| ()).map_err(|e| e.to_string()).err().unwrap_or_default();
            assert!(!text.is_empty() && !text.contains("finite"), "{text}");
        }
        // What is accepted.
        for d in [
            Damping::none(),
            Damping::rayleigh(10.0, 1e-6),
            Damping::rayleigh(-0.0, 0.0),
            Damping::loss_factor_at(0.0, 1.0),
            Damping::loss_factor_at(0.02, 5000.0),
            Damping::declared_loss_factors_at(5000.0),
            Damping::loss_factor_at(0.01, 1e-300),
        ] {
            assert_eq!(d.resolve().map(|_| ()), Ok(()), "{d:?}");
        }
    }
}
