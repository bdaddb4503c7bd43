//! The coupled chain of bending links in the frequency domain (BENDING §2–4): each link's axial
//! and bending fields carried along it ([`crate::solvers::beam`]), every joint passing the state
//! on to the next link.
//!
//! Each link's state is taken in the frame of its rigid motion: `(U, V)` is the displacement of
//! its point from where the rigid motion puts it, which holds its base's displacement and the
//! turn of the inner links' tip slopes, and `V'` its slope from the rigid axis. The strains do not
//! see that rigid part (`U'`, `V''` are the link's own), and the steady axial force `N0` follows
//! the material's tangent, so that across the link the force is `-Q = N0 V' - E I V'''`: in that
//! frame a link obeys the field equations of the one link turning at its rate, as derived
//! ([`crate::derived::Rod::bending_field`]). Through the joint at the tip of link `k`, the frame
//! of link `k + 1` being link `k`'s turned by `phi = theta_(k+1) - theta_k`:
//!
//! ```text
//! (U, V)_(k+1)(0)   = R(-phi) (U, V)_k(l_k)                    the displacement is continuous
//! V'_(k+1)(0)       = V'_k(l_k)                                the motor holds the joint's angle
//! (N, -Q)_(k+1)(0)  = R(-phi) [(N, -Q)_k(l_k) - B_k (U, V)_k(l_k)]   the force, through the hub
//! M_(k+1)(0)        = M_k(l_k) - J_k w^2 V'_k(l_k)
//! ```
//!
//! `B_k` the hub's inertia in link `k`'s frame (`m_k (w^2 + Omega^2)` along, `m_k (2 i w Omega +
//! dOmega/dt)` across: the derived field's per unit mass), the payload's at the last tip. A
//! joint's base acceleration is then the one link `k`'s frame gives its tip: where every link
//! turns at the same rate (at rest, or the chain turning rigidly, accelerating or not), it is the
//! one link `k + 1`'s frame gives its base, and the links' equations hold as they are. Poses with
//! relative joint rates or accelerations are refused (`BendingNotModelled`): the difference of
//! the two frames' accelerations loads the outer links, which this path does not carry yet.
//!
//! The forced responses carry the three base unknowns of the clamped base through every link
//! and joint and meet the tip's conditions, and bring the solution back to any point
//! ([`BendingChain::bases`]); the joint transmissibility carries a unit slope jump at its joint as
//! a fourth state; the natural frequencies are isolated by Wittrick and Williams' count over
//! every link's segments and joints ([`super::super::beam::count_chain`]), so that none is
//! missed, and polished on the characteristic function; the modes are the null vectors of the
//! tip's conditions brought back; the steady state's bending is the static problem in the rigid
//! position's shift ([`BendingChain::static_bending`]); the critical speed is where the static
//! count first turns positive ([`critical_speed_of`]). `docs/model.md` §10 gives the whole.

use super::super::beam::{
    self, BeamField, Block, Cantilever, ChainStaticBending, State, Tension, carry, count_chain,
};
use super::super::spectrum::{counted, counted_to, first_past};
use super::*;
use crate::ChainMode;

/// What every solver of a chain of bending links checks first: the scalar, the pose, and what
/// this path does not model (a chain mixing links with and without `I`; a free base, which the
/// macro refuses to declare; relative joint rates or accelerations).
#[inline(always)]
fn check_pose<const N: usize, T: Real, Ch: Coupled<N>>(pose: &Pose<N, T>) -> Result<(), Error> {
    check_scalar::<T>(Ch::MAGNITUDES)?;
    pose.check()?;
    if Ch::FLEXURAL_RIGIDITIES.iter().any(|&ei| ei <= 0.0) {
        return Err(Error::BendingNotModelled {
            solver: "the coupled chain mixing links with and without `I`",
        });
    }
    if base_slides::<N, Ch>() {
        return Err(Error::BendingNotModelled {
            solver: "the coupled chain of bending links on a free base",
        });
    }
    if pose.rates[1..].iter().chain(&pose.accelerations[1..]).any(|&r| r != T::ZERO) {
        return Err(Error::BendingNotModelled {
            solver: "the coupled chain of bending links whose joints turn (relative joint rates or accelerations)",
        });
    }
    Ok(())
}

/// Every link's field and tip body at one frequency, and the frame carried through it: at its tip,
/// and at its base with the map to it from the tip's.
struct Frames<const N: usize, T: Real> {
    fields: [BeamField<Complex<T>>; N],
    bodies: [Block<Complex<T>>; N],
    frames: [Frame<T, 3>; N],
}

/// The frame of `C` states carried through a link: at its tip, and at its base with the map to
/// it from the tip's.
type Frame<T, const C: usize> = ([State<Complex<T>>; C], beam::Interior<Complex<T>, C>);

/// The frame carried to the last tip, with the last link's tip body there.
type AtTip<T> = ([State<Complex<T>>; 3], Block<Complex<T>>);

/// How near the count isolates each natural frequency before its polish, relative: well above
/// the count's own resolution near a low frequency in single precision (about 2e-3: the segments'
/// stiffness dwarfs the inertia there), near enough that the characteristic function is close to
/// linear across the bracket.
const ISOLATION: f64 = 1e-2;

/// Every link's field and tip body at one frequency.
type Links<const N: usize, T> = ([BeamField<Complex<T>>; N], [Block<Complex<T>>; N]);

/// A chain of bending links at a pose: each link's constants, its field as derived, its steady
/// axial force and the body at its tip, and the turn of its frame from the one before.
pub(super) struct BendingChain<const N: usize, T> {
    /// Each link as the one rotating link it is in its frame (its tip body the hub there, the
    /// last the payload).
    links: [Cantilever<T>; N],
    loss_factor: [T; N],
    /// `[a_uu, a_uv, a_vu, a_vv]` per link, as derived.
    fields: [[Poly<T>; 4]; N],
    /// `N0(s)` per link: the axial steady state's (BENDING §3, stage 1).
    tension: [Tension<T>; N],
    /// `[cos phi_k, sin phi_k]`, as derived.
    turns: [[T; 2]; N],
    /// The axial steady state (stage 1), whose `N0` the tension is.
    axial: SteadyState<N, T>,
    /// The chain's angular acceleration `dOmega/dt`, rad/s^2 (every link's: it turns as one).
    acceleration: T,
}

impl<const N: usize, T: Real> BendingChain<N, T> {
    /// The chain `Ch` at `pose` carrying `payload`, the pose checked ([`check_pose`]) and its axial
    /// steady state solved (`Err(PastCriticalSpeed)` past a critical speed, where it does not
    /// exist).
    pub(super) fn of<const D: usize, Ch: Coupled<N>>(
        pose: &Pose<N, T>,
        payload: Payload<T>,
    ) -> Result<Self, Error> {
        check_pose::<N, T, Ch>(pose)?;
        let steady = axial_steady_state::<N, D, T, Ch>(pose, payload)?;
        let constants = Ch::LINKS.map(|l| l.to::<T>());
        let rates = absolute(&pose.rates);
        let links = core::array::from_fn(|k| {
            let link = constants[k];
            let [mass, inertia] = Ch::HUBS[k].map(c::<T>);
            Cantilever {
                ea: link.axial_stiffness,
                ei: c(Ch::FLEXURAL_RIGIDITIES[k]),
                rho_a: link.axial_stiffness / (link.wave_speed * link.wave_speed),
                length: link.length,
                rate: rates[k],
                tip: if k + 1 == N { payload } else { Payload { mass, inertia } },
            }
        });
        let tension = core::array::from_fn(|k| {
            let s = &steady.links[k];
            let (ea, l) = (constants[k].axial_stiffness, constants[k].length);
            Tension {
                at_base: ea * s.b / l,
                slope_at_base: ea * (s.uniform - s.z * s.a),
                wave_number_sq: s.z,
                constant: ea * s.linear,
            }
        });
        Ok(BendingChain {
            links,
            loss_factor: constants.map(|l| l.loss_factor),
            fields: Ch::bending_fields(pose),
            tension,
            turns: Ch::frame_turns(pose),
            axial: steady,
            acceleration: pose.accelerations[0],
        })
    }

    /// Link `k`'s field at `i w = iw` on `(U, V)`, with the complex modulus `modulus`.
    #[inline(always)]
    fn field_at(&self, k: usize, iw: Complex<T>, modulus: Complex<T>) -> BeamField<Complex<T>> {
        let at = |p: Poly<T>| Complex::new(p[0], T::ZERO) + iw * p[1] + iw * iw * p[2];
        let [a_uu, a_uv, a_vu, a_vv] = self.fields[k].map(at);
        let link = &self.links[k];
        BeamField {
            ea: link.ea,
            ei: link.ei,
            length: link.length,
            a_uu,
            a_uv,
            a_vu,
            a_vv,
            tension: self.tension[k],
            modulus,
        }
    }

    /// Every link's field at `i w` with the modulus `modulus(k)`, and the inertia of the body at
    /// its tip at `w` in that field ([`Cantilever::body`]).
    fn links_at(&self, w: T, modulus: impl Fn(usize) -> Complex<T>) -> Links<N, T> {
        let iw = Complex::new(T::ZERO, w);
        let fields: [BeamField<Complex<T>>; N] = core::array::from_fn(|k| self.field_at(k, iw, modulus(k)));
        let bodies = core::array::from_fn(|k| self.links[k].body(w, &fields[k]));
        (fields, bodies)
    }

    /// The links' fields, damped by their loss factors.
    fn damped(&self, k: usize) -> Complex<T> {
        Complex::new(T::ONE, self.loss_factor[k])
    }

    /// Carries the frame `states` at the base of link `links.start` through the links `links` and
    /// the joint after each (the fields `fields`, the hubs' inertia `bodies`), keeping each link's
    /// frame at its tip and at its base in `frames[k]` where `frames` is given: the states at the
    /// base of link `links.end`, or at the last tip where that is `N`.
    fn carry_links<const C: usize>(
        &self,
        (fields, bodies): &Links<N, T>,
        links: core::ops::Range<usize>,
        mut states: [State<Complex<T>>; C],
        mut frames: Option<&mut [Frame<T, C>; N]>,
    ) -> Result<[State<Complex<T>>; C], Error> {
        // Each link with its tip body and the turn into the next one's frame (none past the last):
        // by iterators, no index for the optimiser to prove in range.
        let next_turns = self.turns.iter().skip(1).map(Some).chain([None]);
        let chosen = fields.iter().zip(bodies).zip(next_turns).enumerate().take(links.end).skip(links.start);
        for (k, ((field, body), turn)) in chosen {
            let tip = match frames.as_deref_mut().and_then(|frames| frames.get_mut(k)) {
                Some(slot) => {
                    let (carried, base) = beam::carry_through(field, &states, T::ZERO)?;
                    *slot = (carried.tip, base);
                    carried.tip
                }
                None => carry(field, &states)?.tip,
            };
            states = match turn {
                Some(&turn) => tip.map(|y| Self::through_joint(turn, body, &y)),
                None => tip,
            };
        }
        Ok(states)
    }

    /// The state at the base of the link after a joint of the state `y` at the tip of the link
    /// before (the module's joint conditions), the joint turning the frame by `(cos phi, sin phi)`,
    /// `body` the inertia of the hub there.
    fn through_joint(
        [cos, sin]: [T; 2],
        body: &Block<Complex<T>>,
        y: &State<Complex<T>>,
    ) -> State<Complex<T>> {
        let [u, n, v, slope, moment, shear] = *y;
        let d = [u, v, slope];
        let inertia = |i: usize| body[i][0] * d[0] + body[i][1] * d[1] + body[i][2] * d[2];
        let (along, across, moment) = (n - inertia(0), -shear - inertia(1), moment - inertia(2));
        [
            u * cos + v * sin,
            along * cos + across * sin,
            v * cos - u * sin,
            slope,
            moment,
            -(across * cos - along * sin),
        ]
    }

    /// The frame carried from the clamped base through every link and joint to the last tip, at
    /// `w` with the links' moduli `modulus(k)`, and the last link's tip body there.
    fn carried(&self, w: T, modulus: impl Fn(usize) -> Complex<T>) -> Result<AtTip<T>, Error> {
        let links = self.links_at(w, modulus);
        let tip = self.carry_links(&links, 0..N, self.links[0].clamped_base(), None)?;
        Ok((tip, links.1[N - 1]))
    }

    /// The characteristic function at the real `w`: the determinant of the last tip's conditions
    /// on the undamped frame carried to it ([`Cantilever::tip_determinant`]), complex (the joints
    /// turn the displacement along one link into one across the next, a quarter period apart in
    /// rotation) and entire, its zeros on the real axis the natural frequencies.
    fn characteristic(&self, w: T) -> Result<Complex<T>, Error> {
        let (tip, body) = self.carried(w, |_| Complex::new(T::ONE, T::ZERO))?;
        Ok(self.links[N - 1].tip_determinant(&body, &tip))
    }

    /// The zero of the characteristic function next to `estimate` (within `reach` of it,
    /// relative): the secant of the complex function along the real axis, where near a simple
    /// zero it is `c (w - w0)`, its quotient's real part the step. `None` where it leaves the
    /// reach or does not settle to the scalar's resolution.
    fn polished(&self, estimate: T, reach: T) -> Option<T> {
        let (lo, hi) = (estimate * (T::ONE - reach), estimate * (T::ONE + reach));
        let (mut a, mut b) = (lo, hi);
        let (mut fa, mut fb) = (self.characteristic(a).ok()?, self.characteristic(b).ok()?);
        for _ in 0..32 {
            let slope = (fb - fa) / Complex::new(b - a, T::ZERO);
            let next = b - (fb / slope).re;
            if !(next >= lo && next <= hi) {
                return None;
            }
            if (next - b).abs() <= c::<T>(64.0) * T::EPSILON * next {
                return Some(next);
            }
            (a, fa) = (b, fb);
            (b, fb) = (next, self.characteristic(next).ok()?);
        }
        None
    }

    /// The state at the tip of the link before a joint whose state at the base of the link after it
    /// is `y`: the joint conditions of [`Self::through_joint`] solved back.
    fn back_through_joint(
        [cos, sin]: [T; 2],
        body: &Block<Complex<T>>,
        y: &State<Complex<T>>,
    ) -> State<Complex<T>> {
        let [u, n, v, slope, moment, shear] = *y;
        let (u, v) = (u * cos - v * sin, u * sin + v * cos);
        let (along, across) = (n * cos + shear * sin, n * sin - shear * cos);
        let d = [u, v, slope];
        let inertia = |i: usize| body[i][0] * d[0] + body[i][1] * d[1] + body[i][2] * d[2];
        [u, along + inertia(0), v, slope, moment + inertia(2), -(across + inertia(1))]
    }

    /// Every link's field (its modulus `modulus(k)`) and tip body at `w`, and the frame carried
    /// through it from the clamped base: at its tip, and at its base with the map to it from the
    /// tip's ([`beam::carry_through`]).
    fn frames(&self, w: T, modulus: impl Fn(usize) -> Complex<T>) -> Result<Frames<N, T>, Error> {
        let links = self.links_at(w, modulus);
        let (zero, one) = (Complex::new(T::ZERO, T::ZERO), Complex::new(T::ONE, T::ZERO));
        let unset = ([[zero; 6]; 3], beam::Interior { frame: [[zero; 6]; 3], map: [[one; 3]; 3] });
        let mut frames = [unset; N];
        self.carry_links(&links, 0..N, self.links[0].clamped_base(), Some(&mut frames))?;
        let (fields, bodies) = links;
        Ok(Frames { fields, bodies, frames })
    }

    /// Each link's state at its base of the solution whose weights on the last tip's frame are
    /// `weights`: brought back link by link, through the frame at its base and the map to it from
    /// its tip's, and back through each joint onto the frame at the tip of the link before (its
    /// projections on that frame's orthonormal states).
    fn bases(
        &self,
        frames: &Frames<N, T>,
        mut weights: [Complex<T>; 3],
    ) -> Result<[State<Complex<T>>; N], Error> {
        let mut bases = [[Complex::new(T::ZERO, T::ZERO); 6]; N];
        for k in (0..N).rev() {
            let base = frames.frames[k].1.state(&weights);
            bases[k] = base;
            if k > 0 {
                let tip_before = Self::back_through_joint(self.turns[k], &frames.bodies[k - 1], &base);
                weights = beam::weights_on(&frames.fields[k - 1], &frames.frames[k - 1].0, &tip_before)?;
            }
        }
        Ok(bases)
    }

    /// The free vibration at the natural frequency `w`: the null vector of the last tip's
    /// conditions on the frame carried there, brought back to each link's base ([`Self::bases`]),
    /// normalised as [`ChainMode`] says.
    fn mode(&self, w: T, chain: u64) -> Result<ChainMode<N, T>, Error> {
        let frames = self.frames(w, |_| Complex::new(T::ONE, T::ZERO))?;
        let tip = &frames.frames[N - 1].0;
        let weights =
            super::linalg::null_vector(&self.links[N - 1].tip_conditions(&frames.bodies[N - 1], tip));
        // Normalised at the last tip.
        let at_tip = beam::state_of(tip, &weights);
        let (u, v) = (at_tip[0], at_tip[2]);
        let norm = (u.norm_sqr() + v.norm_sqr()).sqrt();
        if !(norm > T::ZERO && norm.is_finite()) {
            return Err(Error::NonFinite { what: "a mode of the chain whose last tip does not move" });
        }
        let larger = if u.norm_sqr() >= v.norm_sqr() { u } else { v };
        let phase = larger.conj() / Complex::new(larger.norm_sqr().sqrt() * norm, T::ZERO);
        let bases = self.bases(&frames, weights.map(|x| x * phase))?;
        let masses = self.links.map(|l| (l.rho_a, l.tip));
        Ok(ChainMode { frequency: w, fields: frames.fields, bases, masses, chain })
    }

    /// The point receptance matrix at `w` at the point `s` of link `k` (damped by the links' loss
    /// factors): its displacement along and across its link per unit harmonic force along and
    /// across the last link at its tip, laid out as [`Self::tip_receptance`]'s. The forced
    /// solutions' weights on the last tip's frame, brought back to link `k`'s base
    /// ([`Self::bases`]) and carried from there to `s`.
    fn point_receptance(&self, w: T, k: usize, s: T) -> Result<[[Complex<T>; 2]; 2], Error> {
        if k >= N {
            return Err(Error::LinkOutOfRange { link: k, links: N });
        }
        let frames = self.frames(w, |k| self.damped(k))?;
        let last = &self.links[N - 1];
        let weights = last.tip_weights(w, &frames.bodies[N - 1], &frames.frames[N - 1].0)?;
        let mut out = [[Complex::new(T::ZERO, T::ZERO); 2]; 2];
        for (force, weights) in weights.into_iter().enumerate() {
            let bases = self.bases(&frames, weights)?;
            let state = beam::state_at(&frames.fields[k], &bases[k], s)?;
            out[0][force] = finite_response(state[0])?;
            out[1][force] = finite_response(state[2])?;
        }
        Ok(out)
    }

    /// The joint transmissibility at `w` (damped by the links' loss factors): the last tip's
    /// displacement along and across the last link per unit harmonic angle of joint `j` (0 the
    /// base's), m/rad.
    ///
    /// The joint's angle turns everything beyond it: in the links' frames of the rigid motion it
    /// is a unit jump of the slope at the base of link `j` (`V'_j(0) = V'_(j-1)(l) + 1`, `V'_0(0)
    /// = 1` at the base), the rest of the joint's conditions and the free tip's as they are, so
    /// that the rigid turn, its centrifugal, Coriolis and Euler loads, the turn of the steady
    /// force and the elastic response are all in the one solution. The three solutions of the
    /// clamped base, carried to link `j`'s base, and the unit slope there are carried on as a
    /// frame of four; its weights meet the last tip's three conditions and the one that the
    /// solution's state at link `j`'s base holds the unit slope once (its share of the slope
    /// state beyond the span of the other three, the solution brought back from the tip as
    /// [`Self::bases`] brings it).
    fn transmissibility(&self, w: T, j: usize) -> Result<[Complex<T>; 2], Error> {
        if j >= N {
            return Err(Error::LinkOutOfRange { link: j, links: N });
        }
        let zero = Complex::new(T::ZERO, T::ZERO);
        let links = self.links_at(w, |k| self.damped(k));
        // The clamped base's solutions carried to link j's base.
        let before = self.carry_links(&links, 0..j, self.links[0].clamped_base(), None)?;
        let (fields, bodies) = &links;
        let mut slope = [zero; 6];
        slope[3] = Complex::new(T::ONE, T::ZERO);
        // The slope's share of a state `x = B a + alpha slope` at link j's base: `alpha =
        // <x, e> / <slope, e>`, `e` the slope less its projection on the span of `B`.
        let f = &fields[j];
        let mut gram = [[zero; 3]; 3];
        let mut right = [zero; 3];
        for r in 0..3 {
            for c in 0..3 {
                gram[r][c] = beam::inner(f, &before[c], &before[r])?;
            }
            right[r] = beam::inner(f, &slope, &before[r])?;
        }
        let a = super::linalg::solve(gram, right)
            .ok_or(Error::NonFinite { what: "the solutions at a joint (dependent)" })?;
        let beyond: State<Complex<T>> =
            core::array::from_fn(|i| slope[i] - (0..3).fold(zero, |acc, c| acc + before[c][i] * a[c]));
        let unit = beam::inner(f, &slope, &beyond)?;
        let share = |x: &State<Complex<T>>| beam::inner(f, x, &beyond).map(|v| v / unit);
        // The four carried on from link j.
        let one = Complex::new(T::ONE, T::ZERO);
        let unset = ([[zero; 6]; 4], beam::Interior { frame: [[zero; 6]; 4], map: [[one; 4]; 4] });
        let mut frames = [unset; N];
        self.carry_links(&links, j..N, [before[0], before[1], before[2], slope], Some(&mut frames))?;
        let tip = &frames[N - 1].0;
        let [r0, r1, r2] = self.links[N - 1].tip_conditions(&bodies[N - 1], tip);
        // The slope's share, per unit weight of each of the tip frame's states.
        let mut r3 = [zero; 4];
        for (i, entry) in r3.iter_mut().enumerate() {
            let mut weights = [zero; 4];
            weights[i] = one;
            // Back from the last link to link j, each link after j through its joint onto the
            // tip frame of the one before (by pairs of links: no index for the optimiser to prove).
            let after_j = frames.iter().zip(&self.turns).skip(j + 1);
            let before = frames.iter().zip(bodies.iter().zip(fields.iter())).skip(j);
            for ((frame, turn), (tip_frame, (body, field))) in after_j.zip(before).rev() {
                let tip_before = Self::back_through_joint(*turn, body, &frame.1.state(&weights));
                weights = beam::weights_on(field, &tip_frame.0, &tip_before)?;
            }
            *entry = share(&frames[j].1.state(&weights))?;
        }
        let weights = super::linalg::solve([r0, r1, r2, r3], [zero, zero, zero, one])
            .ok_or_else(|| Error::at_resonance(w))?;
        let at_tip = beam::state_of(tip, &weights);
        Ok([finite_response(at_tip[0])?, finite_response(at_tip[2])?])
    }

    /// The static bending of every link (BENDING §3, stage 2): the static problem at `w = 0`, the
    /// steady force `N0` of stage 1 its geometric stiffness.
    ///
    /// In the frame of a link's rigid motion the rigid motion's loads are the field's own inertia
    /// on the rigid position `P(s) = p + s e_x` (`p` the link's base point in its frame): turning as
    /// one, a point of the chain accelerates as `L(P + W)` with `L` the frame's operator, so that in
    /// `Z = W + P` the balances are the homogeneous field's, with the axial force `N + E A`
    /// (`E A Z_x' = N + E A`). The clamped base is `Z = 0`, a joint passes `Z` turned and the
    /// hub's inertia on it as it does `W`; what is left are constants: at each joint the links'
    /// `E A` (`(E A_(k+1), 0) - R(-phi) (E A_k, 0)` on the force) and the hub's rotary inertia
    /// `J dOmega/dt` on the moment, at the tip the last link's `E A` and the payload's `J_p
    /// dOmega/dt`. Their particular solution is carried from the first joint that has one
    /// (`beam::state_at`), the clamped base's three states as a frame, and the tip's conditions
    /// fix the frame's weights; each link's base state is the two brought back to it.
    fn static_bending(&self) -> Result<[ChainStaticBending<T>; N], Error> {
        let (zero, one) = (Complex::new(T::ZERO, T::ZERO), Complex::new(T::ONE, T::ZERO));
        let re = |x: T| Complex::new(x, T::ZERO);
        let frames = self.frames(T::ZERO, |_| one)?;
        let accel = self.acceleration;
        // The constants at the joint at the tip of link `k`, on the state at the base of `k + 1`.
        let source = |k: usize| -> State<Complex<T>> {
            let [cos, sin] = self.turns[k + 1];
            let (before, after) = (self.links[k].ea, self.links[k + 1].ea);
            [
                zero,
                re(after - cos * before),
                zero,
                zero,
                re(self.links[k].tip.inertia * accel),
                re(-sin * before),
            ]
        };
        // The particular solution at each link's base, and at the last tip.
        let mut particular = [[zero; 6]; N];
        let mut at_tip = [zero; 6];
        let mut started = false;
        for k in 0..N {
            if k > 0 {
                let mapped = if started {
                    Self::through_joint(self.turns[k], &frames.bodies[k - 1], &at_tip)
                } else {
                    [zero; 6]
                };
                let constant = source(k - 1);
                particular[k] = core::array::from_fn(|i| mapped[i] + constant[i]);
                started = started || particular[k].iter().any(|x| *x != zero);
            }
            if started {
                at_tip = beam::state_at(&frames.fields[k], &particular[k], self.links[k].length)?;
            }
        }
        // The tip's conditions (dimensionless: over E A, E I / l^2, E I / l) on the frame, less the
        // particular's: `N + E A - m_p L_x(Z) = E A`, `-Q - m_p L_y(Z) = 0`, `M = -J_p dOmega/dt`.
        let last = &self.links[N - 1];
        let bodies = &frames.bodies[N - 1];
        let rows = last.tip_conditions(bodies, &frames.frames[N - 1].0);
        let [[p0], [p1], [p2]] = last.tip_conditions(bodies, &[at_tip]);
        let rhs = [one - p0, -p1, re(-last.tip.inertia * accel * last.length / last.ei) - p2];
        let weights = super::linalg::solve(rows, rhs)
            .ok_or(Error::NonFinite { what: "the static bending stiffness of the chain (singular)" })?;
        let homogeneous = self.bases(&frames, weights)?;
        let mut out = [ChainStaticBending {
            constants: [T::ZERO; 3],
            coefficients: [T::ZERO; 4],
            tension: Tension::NONE,
            base: [T::ZERO; 6],
        }; N];
        for (k, slot) in out.iter_mut().enumerate() {
            let f = &frames.fields[k];
            let base: [T; 6] = core::array::from_fn(|i| (homogeneous[k][i] + particular[k][i]).re);
            if !base.iter().all(|x| x.is_finite()) {
                return Err(Error::NonFinite { what: "the static bending of the chain" });
            }
            *slot = ChainStaticBending {
                constants: [f.ea, f.ei, f.length],
                coefficients: [f.a_uu.re, f.a_uv.re, f.a_vu.re, f.a_vv.re],
                tension: f.tension,
                base,
            };
        }
        Ok(out)
    }

    /// The tip receptance matrix at `w` (damped by the links' loss factors): the displacement of
    /// the last tip along and across the last link per unit harmonic force along and across it,
    /// `[[along/along, along/across], [across/along, across/across]]`, m/N.
    pub(super) fn tip_receptance(&self, w: T) -> Result<[[Complex<T>; 2]; 2], Error> {
        let (tip, body) = self.carried(w, |k| self.damped(k))?;
        let last = &self.links[N - 1];
        let response = last.tip_response(w, &body, &tip)?;
        let finite = |z: &Complex<T>| z.re.is_finite() && z.im.is_finite();
        if response.iter().flatten().all(finite) { Ok(response) } else { Err(overflow()) }
    }

    /// The number of natural frequencies below `w` ([`count_chain`]).
    fn count_below(&self, w: T) -> Result<usize, Error> {
        let (fields, bodies) = self.links_at(w, |_| Complex::new(T::ONE, T::ZERO));
        count_chain(&fields, &bodies, &self.turns)
    }

    /// The lowest `M` natural frequencies, axial and bending together, ascending, of a chain at
    /// constant rates whose static stiffness is positive ([`stable`]): each isolated by the count
    /// (so that none is missed) to [`ISOLATION`] of itself, then polished on the characteristic
    /// function to the scalar's resolution ([`Self::polished`]), or, where the polish does not
    /// settle in the bracket, resolved on the count.
    fn natural_frequencies<const M: usize>(&self) -> Result<[T; M], Error> {
        const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
        self.frequencies_from(0)
    }

    /// [`Self::natural_frequencies`] from the `first`-th on.
    fn frequencies_from<const M: usize>(&self, first: usize) -> Result<[T; M], Error> {
        let scale = self.scale();
        let reach = c::<T>(ISOLATION);
        let count = |w: T| self.count_below(w);
        let isolated: [T; M] =
            counted_to(count, |_| T::NAN, first, scale, Error::NoConvergence, Accuracy::Bracket(reach))?;
        let mut out = isolated;
        for (n, slot) in out.iter_mut().enumerate() {
            *slot = match self.polished(isolated[n], T::TWO * reach) {
                Some(w) => w,
                None => counted::<T, 1>(count, |_| T::NAN, first + n, scale, Error::NoConvergence)?[0],
            };
        }
        Ok(out)
    }

    /// `Ok(())` where the static stiffness is positive (no natural frequency below zero: the
    /// count at `w = 0`), the refusal of a pose past the chain's critical speed otherwise.
    fn check_stable<const D: usize, Ch: Coupled<N>>(
        &self,
        pose: &Pose<N, T>,
        payload: Payload<T>,
    ) -> Result<(), Error> {
        if self.count_below(T::ZERO)? == 0 {
            return Ok(());
        }
        let rates = absolute(&pose.rates).map(|r| r.abs().to_f64());
        let accelerations = absolute(&pose.accelerations).map(|r| r.abs().to_f64());
        let largest = |v: [f64; N]| v.into_iter().fold(0.0, f64::max);
        Err(Error::PastCriticalSpeed {
            rate: largest(rates),
            acceleration: largest(accelerations),
            critical: critical_speed_of::<N, D, T, Ch>(&pose.angles, payload)?.to_f64(),
        })
    }

    /// The scale of the first bending mode of the chain stretched out as one beam, rad/s.
    fn scale(&self) -> T {
        let total = self.links.iter().fold(T::ZERO, |sum, l| sum + l.length);
        let slowest = self.links.iter().fold(T::INFINITY, |m, l| m.min((l.ei / l.rho_a).sqrt()));
        c::<T>(3.5) * slowest / (total * total)
    }
}

/// The rigid rotation rate at the joint angles `angles` at which the chain of bending links first
/// diverges, rad/s: where its static stiffness (the geometric stiffness of the steady axial
/// force, the spin softening) first has a negative eigenvalue (a folded arm, whose outer links
/// are in compression), or else the axial critical speed of the chain rigid in bending, where its
/// steady axial force diverges.
///
/// The static count is taken at rates doubling from the scale of the first bending mode, up to
/// [`BELOW_AXIAL`] of the axial critical speed or as far as the carry reaches (its segments span
/// the steady force's wave number, which grows with the rate: about 0.4 of the axial critical
/// speed for a slender link), and bisected to the last bit between the last rate it found stable
/// and the first it found diverging. A chain that stays stable as far as the count reaches keeps
/// the axial critical speed; the poses between, where no count can be made, every solver refuses
/// (`NoConvergence`).
fn critical_speed_of<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    angles: &[T; N],
    payload: Payload<T>,
) -> Result<T, Error> {
    let axial = divergence_speed::<N, D, T, Ch>(angles, payload.mass)?;
    let below = axial * c::<T>(BELOW_AXIAL);
    let diverged = |rate: T| -> Result<bool, Error> {
        match BendingChain::<N, T>::of::<D, Ch>(&Pose::rigid_of(*angles, rate), payload) {
            Err(Error::PastCriticalSpeed { .. }) => Ok(true),
            Err(e) => Err(e),
            Ok(chain) => Ok(chain.count_below(T::ZERO)? > 0),
        }
    };
    let at_rest = BendingChain::<N, T>::of::<D, Ch>(&Pose::rigid_of(*angles, T::ZERO), payload)?;
    let (mut stable, mut rate) = (T::ZERO, at_rest.scale().min(below));
    for _ in 0..64 {
        match diverged(rate) {
            Ok(true) => break,
            Ok(false) if rate >= below => return Ok(axial),
            Ok(false) => (stable, rate) = (rate, (T::TWO * rate).min(below)),
            // Past the carry's reach: stable as far as it goes.
            Err(Error::NoConvergence) => return Ok(axial),
            Err(e) => return Err(e),
        }
    }
    let failed = core::cell::Cell::new(None);
    let past = |r: T| {
        diverged(r).unwrap_or_else(|e| {
            failed.set(Some(e));
            true
        })
    };
    let critical = first_past(past, stable, rate);
    match failed.get() {
        Some(e) => Err(e),
        None => critical,
    }
}

/// How near the axial critical speed the static count of [`critical_speed_of`] looks for a
/// divergence in bending, relative.
const BELOW_AXIAL: f64 = 0.9;

/// The chain at `pose` ([`BendingChain::of`]), a pose past the axial critical speed refused
/// naming the chain's own ([`critical_speed_of`]: a folded arm's is its bending's).
fn chain_at<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<BendingChain<N, T>, Error> {
    match BendingChain::<N, T>::of::<D, Ch>(pose, payload) {
        Err(Error::PastCriticalSpeed { rate, acceleration, .. }) => Err(Error::PastCriticalSpeed {
            rate,
            acceleration,
            critical: critical_speed_of::<N, D, T, Ch>(&pose.angles, payload)?.to_f64(),
        }),
        chain => chain,
    }
}

/// The chain at `pose` below its critical speed: the same pose at a constant rate (the Euler
/// force of an angular acceleration is circulatory: stability is the conservative pose's) has a
/// positive static stiffness ([`BendingChain::check_stable`]; a count at `w = 0`, of about the
/// cost of two receptances, which a chain at rest needs none of). What every solver of the chain
/// takes: receptances, spectra, modes and steady state say the same about a pose.
fn checked<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<BendingChain<N, T>, Error> {
    let chain = chain_at::<N, D, T, Ch>(pose, payload)?;
    if pose.rates[0] == T::ZERO {
        // At rest (at its constant rate) the static stiffness is the clamped chain's elastic one:
        // positive, no count needed.
    } else if chain.acceleration == T::ZERO {
        chain.check_stable::<D, Ch>(pose, payload)?;
    } else {
        let constant_rate = Pose { accelerations: [T::ZERO; N], ..*pose };
        chain_at::<N, D, T, Ch>(&constant_rate, payload)?.check_stable::<D, Ch>(&constant_rate, payload)?;
    }
    Ok(chain)
}

/// The tip receptance matrix of the coupled chain of bending links ([`BendingChain::tip_receptance`]).
pub fn receptance_matrix<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    w: T,
    payload: Payload<T>,
) -> Result<[[Complex<T>; 2]; 2], Error> {
    if N == 1 {
        return rod::receptance_matrix::<N, T, Ch::FirstLink>(pose, w, payload);
    }
    if !Ch::BENDS {
        return Err(Error::RigidInBending);
    }
    let w = check_frequency(w)?;
    checked::<N, D, T, Ch>(pose, payload)?.tip_receptance(w)
}

/// The chain of bending links at a pose whose static stiffness is positive
/// ([`BendingChain::check_stable`]).
/// At constant rates only (`Err(ChangingRate)` naming `solver`: an angular acceleration makes the
/// field circulatory, the Euler force, and the count does not hold).
fn stable<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
    solver: &'static str,
) -> Result<BendingChain<N, T>, Error> {
    let chain = chain_at::<N, D, T, Ch>(pose, payload)?;
    if chain.fields.iter().any(|[_, a_uv, a_vu, _]| a_uv[0] != T::ZERO || a_vu[0] != T::ZERO) {
        return Err(Error::ChangingRate { solver });
    }
    chain.check_stable::<D, Ch>(pose, payload)?;
    Ok(chain)
}

/// The steady state of the coupled chain of bending links: the axial steady state (stage 1 of
/// BENDING §3) with every link's static bending (stage 2, [`BendingChain::static_bending`]). The
/// pose must turn as one (accelerating or not) below its critical speed: the one at the same
/// rate and angles without the acceleration (the Euler force is circulatory: stability is the
/// conservative pose's).
pub(super) fn bending_steady_state<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<SteadyState<N, T>, Error> {
    let chain = checked::<N, D, T, Ch>(pose, payload)?;
    let bending = chain.static_bending()?;
    let mut steady = chain.axial;
    for (link, bending) in steady.links.iter_mut().zip(bending) {
        link.bending = Some(beam::LinkBending::InChain(bending));
    }
    Ok(steady)
}

/// The joint transmissibility of the coupled chain of bending links for the joint at the base of
/// the link `joint` (`Link(0)` the base's) ([`BendingChain::transmissibility`]).
pub fn transmissibility<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    joint: crate::Link,
    w: T,
    payload: Payload<T>,
) -> Result<[Complex<T>; 2], Error> {
    let joint = joint.index_in(Ch::CHAIN)?;
    if joint >= N {
        return Err(Error::LinkOutOfRange { link: joint, links: N });
    }
    if N == 1 {
        return rod::transmissibility::<N, T, Ch::FirstLink>(pose, w, payload);
    }
    let w = check_frequency(w)?;
    checked::<N, D, T, Ch>(pose, payload)?.transmissibility(w, joint)
}

/// The point receptance matrix of the coupled chain of bending links at `at`
/// ([`BendingChain::point_receptance`]).
pub fn point_receptance_matrix<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    w: T,
    at: Point,
    payload: Payload<T>,
) -> Result<[[Complex<T>; 2]; 2], Error> {
    let lengths = Constants::<N, T>::of::<Ch>().length;
    let (k, s) = at.check_in(Ch::CHAIN, &lengths)?;
    if N == 1 {
        return rod::point_receptance_matrix::<N, T, Ch::FirstLink>(pose, w, s.to_f64(), payload);
    }
    let w = check_frequency(w)?;
    checked::<N, D, T, Ch>(pose, payload)?.point_receptance(w, k, s)
}

/// The natural frequencies of the coupled chain of bending links
/// ([`BendingChain::natural_frequencies`]).
pub(super) fn bending_frequencies<const N: usize, const D: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<[T; M], Error> {
    stable::<N, D, T, Ch>(pose, payload, "the natural frequencies")?.natural_frequencies()
}

/// Mode `mode` (0 = the lowest natural frequency) of the coupled chain of bending links: its
/// frequency found as [`bending_frequencies`] finds it, its shape ([`ChainMode`]).
pub fn bending_mode<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    mode: usize,
    payload: Payload<T>,
) -> Result<ChainMode<N, T>, Error> {
    if mode >= MAX_MODES {
        return Err(Error::ModeOutOfRange { mode, max: MAX_MODES - 1 });
    }
    let chain = stable::<N, D, T, Ch>(pose, payload, "the modes")?;
    let [frequency] = chain.frequencies_from(mode)?;
    chain.mode(frequency, Ch::CHAIN)
}

/// The growth rates of the coupled chain of bending links: none. Below its critical speed and at
/// constant rates it is a conservative gyroscopic system with a positive static stiffness (the
/// count at `w = 0`, which certifies the `Ok(0)`), whose free vibrations are all oscillatory
/// (Lagrange–Dirichlet); past it the pose is refused (`PastCriticalSpeed`), and one whose rates
/// change too (`ChangingRate`: the Euler force is circulatory).
pub(super) fn bending_growth_rates<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<usize, Error> {
    stable::<N, D, T, Ch>(pose, payload, "the growth rates").map(|_| 0)
}

/// The critical speed of the coupled chain of bending links ([`critical_speed_of`]), its angles
/// checked.
pub(super) fn bending_critical_speed<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    angles: &[T; N],
    payload: Payload<T>,
) -> Result<T, Error> {
    check_pose::<N, T, Ch>(&Pose::of(*angles, [T::ZERO; N]))?;
    critical_speed_of::<N, D, T, Ch>(angles, payload)
}
