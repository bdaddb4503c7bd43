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

use crate::derived::{Chain, Coefficients};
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
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Damping<T = f64> {
    mass: T,
    stiffness: T,
    /// Times each link's declared loss factor, added to `stiffness` on that link.
    per_loss_factor: T,
}

impl<T: Real> Damping<T> {
    /// No damping.
    pub fn none() -> Self {
        Damping { mass: T::ZERO, stiffness: T::ZERO, per_loss_factor: T::ZERO }
    }

    /// Rayleigh damping, the same on every link: `mass` (1/s) times its own mass, `stiffness`
    /// (s) times its elastic stiffness.
    pub fn rayleigh(mass: T, stiffness: T) -> Self {
        Damping { mass, stiffness, per_loss_factor: T::ZERO }
    }

    /// The loss factor `eta` on every link, matched at `w` rad/s: `stiffness = eta / w`.
    pub fn loss_factor_at(eta: T, w: T) -> Self {
        Damping::rayleigh(T::ZERO, eta / w)
    }

    /// Each link's declared loss factor `eta_k` (`chain!`'s `eta`), matched at `w` rad/s:
    /// `stiffness_k = eta_k / w`. At `w` the harmonic response is the damped `receptance`.
    pub fn declared_loss_factors_at(w: T) -> Self {
        Damping { mass: T::ZERO, stiffness: T::ZERO, per_loss_factor: T::one() / w }
    }

    /// The stiffness-proportional coefficient of a link with the loss factor `eta`, s.
    fn stiffness_of(&self, eta: T) -> T {
        self.stiffness + self.per_loss_factor * eta
    }

    /// `Err(NonFinite)` for a non-finite or negative coefficient.
    fn check(&self) -> Result<(), Error> {
        for x in [self.mass, self.stiffness, self.per_loss_factor] {
            if !x.is_finite() || x < T::ZERO {
                return Err(Error::NonFinite { what: "damping (finite and >= 0)" });
            }
        }
        Ok(())
    }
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
    damping: Damping<T>,
    basis: [LinkBasis<M, T>; N],
    lengths: [T; N],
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
    /// with [`Simulation::apply_forces`]). `Start::Steady` is refused where `steady_state` is: past
    /// a critical speed, and for a free base in motion. (From other starts a pose past a critical
    /// speed is simulated: its response grows, as the diverging mode does.)
    pub fn new(
        pose: &Pose<N, C::Scalar>,
        start: Start<N, M, C::Scalar>,
        damping: Damping<C::Scalar>,
    ) -> Result<Self, Error> {
        if let Start::Steady = start {
            C::steady_state(pose)?;
        }
        crate::solvers::rod::check_scalar::<C::Scalar>(
            <C::Derived as crate::derived::Coupled<N>>::MAGNITUDES,
        )?;
        let state = operator::start::<N, M, C::Scalar, C::Derived>(pose, start, damping)?;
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
        let (k, s) = at.check(&self.state.lengths)?;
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
        let (k, s) = at.check(&self.state.lengths)?;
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

    /// The elastic energy `sum_k E_k A_k int U_k'^2 ds / 2`, J.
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
