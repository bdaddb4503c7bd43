//! One link's coupled axial and bending fields in the frequency domain, carried along the link
//! (BENDING §2–3): the transfer of the state from the link's base to its tip.
//!
//! For `u = U e^{iwt}`, `v = V e^{iwt}` in the link's frame, a link that bends obeys
//!
//! ```text
//! N' = -a_uu U - a_uv V          N = E A U'        (axial balance)
//! Q' =  a_vv V - a_vu U          Q = E I V''' - N0 V'   (transverse balance)
//! ```
//!
//! with the moment `M = E I V''` and `M' = Q + N0 V'`. A link turning at `Omega` has
//! `a_uu = a_vv = rho A (w^2 + Omega^2)` and `a_uv = a_vu = rho A (2 i w Omega + dOmega/dt)`: the
//! spin softening `-rho A Omega^2 V` and the Coriolis coupling of the two fields; the steady axial
//! force `N0(s)` stiffens the bending (the geometric stiffness). `N0` varies along the link: it
//! solves `N0'' = -k^2 N0 + c`, the form every link's steady axial force has (MODEL §4; `k^2` the
//! steady field's wave number, of either sign), so the system has no closed-form solution.
//!
//! It is carried instead by its Taylor series, segment by segment, in the dimensionless state
//! `y = (U/l, N/(E A), V/l, V', M l/(E I), Q l^2/(E I))` of `x = s/l`. Each segment's series is
//! cut where a majorant bounds what is left: in the weighted max-norm `|y|_d = max d_i |y_i|`,
//! whose weights `d` make every entry of the constant part of the system at most `nu`, the
//! solution is majorised by `Y' = (nu + sum_m T_m t^m) Y`, `T_m` the norms of the tension's
//! Taylor coefficients (Cauchy's majorants: every Taylor coefficient of `y`, by the same recursion,
//! is at most `Y`'s). `Y(h)` is known in closed form, so `Y(h)` minus the partial sum of its own
//! series bounds the truncation of `y`'s: the error the method reports is that bound, summed over
//! the segments, not an assumption about the series' decay. Between segments the states are
//! orthonormalised (see [`Carried`]), so that the solutions growing along the link do not swamp
//! the others.
#![allow(clippy::needless_range_loop, reason = "the series' recursions index several arrays together")]

use super::basis::Scalar;
use crate::real::c;
use crate::{Error, Payload, Real};

/// Most Taylor terms of one segment's series: the segments are short enough (`nu h <=`
/// [`SEGMENT_REACH`]) that the majorant's terms fall below f64's rounding within about 20.
pub const MAX_TERMS: usize = 32;

/// Most segments along one link: the reach `nu` grows as the square root of `w` (the bending
/// wave number); a link needs about `nu` segments, and 256 cover `beta l` past 200.
pub const MAX_SEGMENTS: usize = 256;

/// The majorant's exponent `nu h` a segment spans: its series then falls at least as `1 / n!`,
/// and the states it carries grow by at most `e` before they are orthonormalised again.
pub const SEGMENT_REACH: f64 = 1.0;

/// The steady axial force `N0(s)` along a link, as the solution of `N0'' = -k^2 N0 + c` through
/// its value and slope at the base: `N0 = E A u0'` of a steady state `u0'' + k^2 u0 = -g s - h`,
/// with `c = -E A g`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tension<T> {
    /// `N0(0)`, N.
    pub at_base: T,
    /// `N0'(0)`, N/m.
    pub slope_at_base: T,
    /// `k^2` of the steady field, 1/m^2 (negative past the critical speed).
    pub wave_number_sq: T,
    /// `c`, N/m^2.
    pub constant: T,
}

impl<T: Real> Tension<T> {
    /// No steady axial force (a link at rest).
    pub const NONE: Tension<T> =
        Tension { at_base: T::ZERO, slope_at_base: T::ZERO, wave_number_sq: T::ZERO, constant: T::ZERO };

    /// The steady force of a rod held at its base (`u0(0) = 0`) with a free tip
    /// (`u0'(l) = 0`) under `u0'' + z u0 = -g s`: `u0 = g (sin(k s) / (k^3 cos kl) - s / k^2)`,
    ///
    /// ```text
    /// N0(0) = E A g (1 - cos kl) / (k^2 cos kl) = E A g 2 sin^2(kl/2) / (k^2 cos kl)
    /// ```
    ///
    /// (`E A g l^2 / 2` at `z = 0`, with `cosh` for `z < 0`). `None` at and past the critical
    /// speed (`cos kl <= 0`).
    pub fn of_free_tip(ea: T, z: T, g: T, l: T) -> Option<Tension<T>> {
        let ratio = if z > T::ZERO {
            let kl = z.sqrt() * l;
            let cos = kl.cos();
            if cos.is_nan() || cos <= T::ZERO {
                return None;
            }
            let half = (T::HALF * kl).sin();
            T::TWO * half * half / (z * cos)
        } else if z < T::ZERO {
            let kl = (-z).sqrt() * l;
            let half = (T::HALF * kl).sinh();
            T::TWO * half * half / (-z * kl.cosh())
        } else {
            T::HALF * l * l
        };
        let at_base = ea * g * ratio;
        at_base.is_finite().then_some(Tension {
            at_base,
            slope_at_base: T::ZERO,
            wave_number_sq: z,
            constant: -ea * g,
        })
    }

    /// The steady force of the same rod whose tip carries a body: `E A u0'(l) = pull +
    /// stiffness u0(l)` (a payload's `m_p Omega^2 l` and `m_p Omega^2`). It is the free tip's
    /// force plus `Y cos(k s)` (the field's solution that keeps `u0(0) = 0`), whose tip
    /// condition gives
    ///
    /// ```text
    /// Y (cos kl - stiffness sin(kl) / (k E A)) = pull + stiffness u0_free(l),
    /// u0_free(l) = g l^3 (tan kl - kl) / (kl)^3
    /// ```
    ///
    /// (`cosh`, `sinh` and `kl - tanh kl` for `z < 0`; the ratio by its series below
    /// `kl = 0.1`, where the difference would cancel). `None` at and past the critical speed,
    /// where the bracket on `Y` is no longer positive.
    pub fn of_loaded_tip(ea: T, z: T, g: T, l: T, [stiffness, pull]: [T; 2]) -> Option<Tension<T>> {
        let free = Tension::of_free_tip(ea, z, g, l)?;
        if stiffness == T::ZERO && pull == T::ZERO {
            return Some(free);
        }
        let x = (z.abs()).sqrt() * l;
        let (cos, sinc, stretch) = if z >= T::ZERO {
            let sinc = if x == T::ZERO { l } else { x.sin() / x * l };
            (x.cos(), sinc, Self::tan_excess(x, T::ONE))
        } else {
            (x.cosh(), x.sinh() / x * l, Self::tan_excess(x, -T::ONE))
        };
        let bracket = cos - stiffness * sinc / ea;
        if bracket.is_nan() || bracket <= T::ZERO {
            return None;
        }
        let free_tip = g * l * l * l * stretch;
        let at_base = free.at_base + (pull + stiffness * free_tip) / bracket;
        at_base.is_finite().then_some(Tension { at_base, ..free })
    }

    /// `(tan x - x) / x^3` (`sign` 1) or `(x - tanh x) / x^3` (`sign` -1), `x >= 0`: by the
    /// Taylor series `1/3 + sign 2 x^2/15 + 17 x^4/315 + ...` below `x = 0.1` (the tail past
    /// `x^10` under `1e-15` of the sum), directly above.
    fn tan_excess(x: T, sign: T) -> T {
        if x < T::from_f64(0.1) {
            let x2 = sign * x * x;
            let series = [
                1.0 / 3.0,
                2.0 / 15.0,
                17.0 / 315.0,
                62.0 / 2835.0,
                1382.0 / 155_925.0,
                21844.0 / 6_081_075.0,
            ];
            series.iter().rev().fold(T::ZERO, |acc, &k| acc * x2 + T::from_f64(k))
        } else if sign > T::ZERO {
            (x.tan() - x) / (x * x * x)
        } else {
            (x - x.sinh() / x.cosh()) / (x * x * x)
        }
    }
}

/// One link's field equations in the frequency domain (the module's system), at one `w`.
#[derive(Clone, Copy, Debug)]
pub struct BeamField<S: Scalar> {
    /// `E A`, N.
    pub ea: S::Real,
    /// `E I`, N m^2.
    pub ei: S::Real,
    /// `l`, m.
    pub length: S::Real,
    /// `a_uu`, N/m^2 (`rho A (w^2 + Omega^2)` turning).
    pub a_uu: S,
    /// `a_uv`, N/m^2.
    pub a_uv: S,
    /// `a_vu`, N/m^2.
    pub a_vu: S,
    /// `a_vv`, N/m^2.
    pub a_vv: S,
    /// The steady axial force `N0(s)`.
    pub tension: Tension<S::Real>,
    /// `E*/E = 1 + i eta`, the complex modulus of a damped link (`N = E* A U'`,
    /// `M = E* I V''`); 1 undamped.
    pub modulus: S,
}

/// The link's state at a point: `(U, N, V, V', M, Q)`, with `N = E A U'`, `M = E I V''` and
/// `Q = E I V''' - N0 V'`, in SI units.
pub type State<S> = [S; 6];

/// Where the states are carried: the orthonormal frame of the tip states that the base states
/// span, and the method's bound on its error.
///
/// Carried as they are, the solutions that grow along a bending link (as `cosh(beta s)`) would
/// swamp the others: a boundary determinant of them cancels `e^(2 beta l)` against its value, and
/// a mode past the fifth would lose ten digits. So the states are orthonormalised after every
/// segment (in the weighted inner product of the dimensionless state), and what is carried is the
/// frame: the tip states `tip` are `Y R^-1` of the tip states `Y` of the base states given, `R`
/// upper triangular with a positive diagonal. A determinant of end conditions on them has the
/// sign and the zeros of the one on `Y` (it differs by `det R > 0`), and any combination of `Y`
/// is one of them.
#[derive(Clone, Copy, Debug)]
pub struct Carried<S: Scalar, const C: usize> {
    /// The frame at the tip, in SI units (see [`State`]).
    pub tip: [State<S>; C],
    /// A bound on the truncation of the frame's states in the weighted norm of the
    /// dimensionless state, each of norm one: every segment's bound on what its series leaves
    /// out, as the frame it starts from is carried, summed (to first order in them).
    pub error: S::Real,
}

/// The dimensionless system on `x = s/l`: `y' = A y`, with the tension's entry `tau(x)`.
#[derive(Clone, Copy)]
struct System<S: Scalar> {
    /// `E / E*`: the strains of the forces `N` and `M`.
    compliance: S,
    lambda_a: S,
    c_uv: S,
    lambda_b: S,
    c_vu: S,
    /// `tau(0)`, `tau'(0)` and `tau'' = -kappa tau + gamma`, all on `x`.
    tau: [S::Real; 2],
    kappa: S::Real,
    gamma: S::Real,
    /// The scales of the norm's weights `d = (1, 1/k_a, 1, 1/k_b, 1/k_b^2, 1/k_b^3)`: with them
    /// every entry of `A` is at most about `k_a` or `k_b`, the fields' wave numbers times `l`.
    k_a: S::Real,
    k_b: S::Real,
}

impl<S: Scalar> System<S> {
    fn of(f: &BeamField<S>) -> Self {
        let l = f.length;
        let (l2, one) = (l * l, S::Real::ONE);
        let axial = l2 / f.ea;
        let bending = l2 * l2 / f.ei;
        let lambda_a = f.a_uu * axial;
        let lambda_b = f.a_vv * bending;
        let k_a = lambda_a.magnitude().sqrt().max(one);
        let t = f.tension;
        // The bending wave number, or the tension's where it dominates (`tau / k_b` is then at
        // most `k_b`): every entry of the weighted system stays below about `k_b`.
        let tension = (t.at_base * l2 / f.ei).abs().sqrt();
        let k_b = lambda_b.magnitude().sqrt().sqrt().max(tension).max(one);
        System {
            compliance: S::real(one) / f.modulus,
            lambda_a,
            c_uv: f.a_uv * axial,
            lambda_b,
            c_vu: f.a_vu * bending,
            tau: [t.at_base * l2 / f.ei, t.slope_at_base * l2 * l / f.ei],
            kappa: t.wave_number_sq * l2,
            gamma: t.constant * l2 * l2 / f.ei,
            k_a,
            k_b,
        }
    }

    /// The weights `d_i` of the norm.
    fn weights(&self) -> [S::Real; 6] {
        let one = S::Real::ONE;
        let kb = self.k_b;
        [one, one / self.k_a, one, one / kb, one / (kb * kb), one / (kb * kb * kb)]
    }

    /// The largest weighted row sum of the constant part of `A` with the tension `tau`: the
    /// majorant's rate `nu`.
    fn reach(&self, tau: S::Real) -> S::Real {
        let (ka, kb) = (self.k_a, self.k_b);
        let kb3 = kb * kb * kb;
        let rows = [
            ka,
            (self.lambda_a.magnitude() + self.c_uv.magnitude()) / ka,
            kb,
            kb,
            kb + tau.abs() / kb,
            (self.lambda_b.magnitude() + self.c_vu.magnitude()) / kb3,
        ];
        rows.into_iter().fold(S::Real::ZERO, |m, r| m.max(r))
    }
}

/// The dimensionless state of `state`: `(U/l, N/(E A), V/l, V', M l/(E I), Q l^2/(E I))`.
fn scaled<S: Scalar>(f: &BeamField<S>, y: &State<S>) -> State<S> {
    let l = f.length;
    let one = S::Real::ONE;
    let factors = [one / l, one / f.ea, one / l, one, l / f.ei, l * l / f.ei];
    core::array::from_fn(|i| y[i] * factors[i])
}

/// The SI state of the dimensionless `y`.
fn unscaled<S: Scalar>(f: &BeamField<S>, y: &State<S>) -> State<S> {
    let l = f.length;
    let one = S::Real::ONE;
    let factors = [l, f.ea, l, one, f.ei / l, f.ei / (l * l)];
    core::array::from_fn(|i| y[i] * factors[i])
}

/// Carries the base states `base` (SI units) to the link's tip.
///
/// `Err(NonFinite)` where a coefficient or a state is not finite, `Err(NoConvergence)` where the
/// link needs more than [`MAX_SEGMENTS`] segments (a frequency or rate far past its modes) or a
/// segment's series does not settle within [`MAX_TERMS`].
pub fn carry<S: Scalar, const C: usize>(
    f: &BeamField<S>,
    base: &[State<S>; C],
) -> Result<Carried<S, C>, Error> {
    let system = checked(f)?;
    let mut leg = Leg::start(f, &system, base)?;
    leg.to(&system, S::Real::ONE, &mut [])?;
    Ok(leg.carried(f))
}

/// The frame carried to the tip as [`carry`] carries it, and through the point `at` (m, in
/// `[0, l]`) on the way: the frame there and the map from the tip's frame back to it.
///
/// A combination `c` of the tip's frame is the solution whose state at `at` is the frame there
/// times `map c`. Each orthonormalisation past `at` is `F_new = F_old R^-1` (`R` upper
/// triangular, Gram-Schmidt's), so the weights of one solution on the frames before and after
/// are `c_old = R^-1 c_new`: `map` is the product of the `R^-1` past `at`, built by the same
/// column operations as the frame (Conte's orthonormalisation with its back substitution).
pub fn carry_through<S: Scalar, const C: usize>(
    f: &BeamField<S>,
    base: &[State<S>; C],
    at: S::Real,
) -> Result<(Carried<S, C>, Interior<S, C>), Error> {
    let (carried, [interior]) = carry_through_points(f, base, &[at])?;
    Ok((carried, interior))
}

/// [`carry_through`] through each of the points `points` (m, ascending in `[0, l]`) in one carry:
/// a map per point, each taking the column operations past its point.
pub fn carry_through_points<S: Scalar, const C: usize, const P: usize>(
    f: &BeamField<S>,
    base: &[State<S>; C],
    points: &[S::Real; P],
) -> Result<(Carried<S, C>, [Interior<S, C>; P]), Error> {
    let system = checked(f)?;
    let mut leg = Leg::start(f, &system, base)?;
    let zero = S::real(S::Real::ZERO);
    let mut frames = [[[zero; 6]; C]; P];
    let mut maps: [[[S; C]; C]; P] = [identity(); P];
    for (k, &at) in points.iter().enumerate() {
        let point = at / f.length;
        if !(point >= leg.x && point <= S::Real::ONE) {
            return Err(Error::NonFinite {
                what: "a point along a bending link (outside it, or out of order)",
            });
        }
        leg.to(&system, point, &mut maps[..k])?;
        frames[k] = core::array::from_fn(|j| unscaled(f, &leg.y[j]));
    }
    leg.to(&system, S::Real::ONE, &mut maps)?;
    let interiors = core::array::from_fn(|k| Interior { frame: frames[k], map: maps[k] });
    Ok((leg.carried(f), interiors))
}

/// The state at `at` (m from the base, in `[0, l]`) of the one solution whose base state is
/// `base`: carried as [`carry`] carries a frame of one state, its scale kept by the same column
/// operations on a companion (the product of the norms it was divided by).
pub fn state_at<S: Scalar>(f: &BeamField<S>, base: &State<S>, at: S::Real) -> Result<State<S>, Error> {
    let system = checked(f)?;
    let point = at / f.length;
    if !(point >= S::Real::ZERO && point <= S::Real::ONE) {
        return Err(Error::NonFinite { what: "a point along a bending link (outside it)" });
    }
    let weights = system.weights();
    let mut y = [scaled(f, base)];
    let mut scale = [[[S::real(S::Real::ONE)]]];
    if orthonormalise(&mut y, &weights, &mut scale).is_none() {
        return Err(Error::NonFinite { what: "the base state of a bending link (zero or not finite)" });
    }
    let mut leg = Leg { y, weights, x: S::Real::ZERO, tau: system.tau, error: S::Real::ZERO };
    leg.to(&system, point, &mut scale)?;
    let inverse = S::real(S::Real::ONE) / scale[0][0][0];
    Ok(unscaled(f, &leg.y[0]).map(|x| x * inverse))
}

/// The weights on the frame `frame` (a carried one: orthonormal in the weighted inner product of
/// the link's dimensionless state) of the state `y` in its span: its projections on the frame's
/// states.
pub fn weights_on<S: Scalar, const C: usize>(
    f: &BeamField<S>,
    frame: &[State<S>; C],
    y: &State<S>,
) -> Result<[S; C], Error> {
    let mut out = [S::real(S::Real::ZERO); C];
    for (weight, state) in out.iter_mut().zip(frame) {
        *weight = inner(f, y, state)?;
    }
    Ok(out)
}

/// The inner product `<a, b>` of two states in which a carried frame is orthonormal: the
/// weighted one of the link's dimensionless state.
pub fn inner<S: Scalar>(f: &BeamField<S>, a: &State<S>, b: &State<S>) -> Result<S, Error> {
    let d = checked(f)?.weights();
    let (a, b) = (scaled(f, a), scaled(f, b));
    Ok((0..6).fold(S::real(S::Real::ZERO), |acc, i| acc + a[i] * b[i].conj() * (d[i] * d[i])))
}

/// The identity map of a frame's weights.
fn identity<S: Scalar, const C: usize>() -> [[S; C]; C] {
    core::array::from_fn(|i| {
        core::array::from_fn(|j| S::real(if i == j { S::Real::ONE } else { S::Real::ZERO }))
    })
}

/// The frame of [`carry_through`] at its interior point.
#[derive(Clone, Copy, Debug)]
pub struct Interior<S: Scalar, const C: usize> {
    /// The frame at the point, in SI units.
    pub frame: [State<S>; C],
    /// `map[i][j]`: the weight on the frame's state `i` here of the tip frame's state `j`.
    pub map: [[S; C]; C],
}

impl<S: Scalar, const C: usize> Interior<S, C> {
    /// The state at the point of the solution `weights` of the tip's frame.
    pub fn state(&self, weights: &[S; C]) -> State<S> {
        let zero = S::real(S::Real::ZERO);
        let here: [S; C] =
            core::array::from_fn(|i| (0..C).fold(zero, |acc, j| acc + self.map[i][j] * weights[j]));
        state_of(&self.frame, &here)
    }
}

/// The state of the combination `weights` of the states `frame`.
pub fn state_of<S: Scalar, const C: usize>(frame: &[State<S>; C], weights: &[S; C]) -> State<S> {
    let zero = S::real(S::Real::ZERO);
    core::array::from_fn(|k| (0..C).fold(zero, |acc, j| acc + weights[j] * frame[j][k]))
}

/// A receptance matrix, `[[along/along, along/across], [across/along, across/across]]`, from the
/// state under a unit force along (`0`) and across (`1`).
fn displacements<T: Real>(state: impl Fn(usize) -> State<crate::Complex<T>>) -> [[crate::Complex<T>; 2]; 2] {
    let [along, across] = [state(0), state(1)];
    [[along[0], across[0]], [along[2], across[2]]]
}

/// A frame being carried along a link, orthonormalised after every segment.
struct Leg<S: Scalar, const C: usize> {
    y: [State<S>; C],
    weights: [S::Real; 6],
    x: S::Real,
    tau: [S::Real; 2],
    error: S::Real,
}

impl<S: Scalar, const C: usize> Leg<S, C> {
    /// The base states, dimensionless and orthonormalised.
    fn start(f: &BeamField<S>, system: &System<S>, base: &[State<S>; C]) -> Result<Self, Error> {
        let weights = system.weights();
        let mut y: [State<S>; C] = core::array::from_fn(|j| scaled(f, &base[j]));
        if orthonormalise(&mut y, &weights, &mut []).is_none() {
            return Err(Error::NonFinite {
                what: "the base states of a bending link (dependent or not finite)",
            });
        }
        Ok(Leg { y, weights, x: S::Real::ZERO, tau: system.tau, error: S::Real::ZERO })
    }

    /// Carries the frame on to `end` (of the length), the link from where it is to `end` cut
    /// into equal segments; each of `maps` takes the same column operations as the frame.
    fn to(&mut self, system: &System<S>, end: S::Real, maps: &mut [[[S; C]; C]]) -> Result<(), Error> {
        for _ in 0..MAX_SEGMENTS {
            if self.x >= end {
                return Ok(());
            }
            let h = segment_length(c::<S::Real>(SEGMENT_REACH) / system.reach(self.tau[0]), end - self.x);
            let tail = segment(system, &mut self.y, &mut self.tau, h)?;
            // The frame is remade from the carried states: their errors, by its pivots' inverse.
            let Some(least_pivot) = orthonormalise(&mut self.y, &self.weights, maps) else {
                return Err(Error::NonFinite { what: "the state along a bending link" });
            };
            self.error += tail / least_pivot;
            self.x = if end - self.x - h <= S::Real::EPSILON { end } else { self.x + h };
        }
        Err(Error::NoConvergence)
    }

    /// The frame at the tip, in SI units, with its bound.
    fn carried(&self, f: &BeamField<S>) -> Carried<S, C> {
        Carried { tip: core::array::from_fn(|j| unscaled(f, &self.y[j])), error: self.error }
    }
}

/// The next segment's length: at most `longest`, the rest of the link `rest` cut into equal
/// parts. (A last segment of what is left over could be a sliver, whose dynamic stiffness of
/// order `1/h^3` the count's Schur complements would cancel to its last digits.)
fn segment_length<T: Real>(longest: T, rest: T) -> T {
    if longest.is_nan() || longest >= rest {
        return rest;
    }
    let parts = (rest / longest).ceil();
    rest / parts
}

/// The dimensionless system of `f`, checked: `Err(NonFinite)` where a coefficient is not finite
/// (or a stiffness or the length not positive), or the steady force's is not.
fn checked<S: Scalar>(f: &BeamField<S>) -> Result<System<S>, Error> {
    let zero = S::Real::ZERO;
    let finite = |x: S| x.magnitude().is_finite();
    let positive = |x: S::Real| x > zero && x.is_finite();
    if !(positive(f.ea)
        && positive(f.ei)
        && positive(f.length)
        && [f.a_uu, f.a_uv, f.a_vu, f.a_vv].into_iter().all(finite)
        // |E*/E| >= 1 (a loss factor >= 0) keeps the reach a bound on the compliant entries.
        && finite(f.modulus)
        && f.modulus.norm_sqr() >= S::Real::ONE)
    {
        return Err(Error::NonFinite { what: "a coefficient of the link's bending field" });
    }
    let system = System::of(f);
    let [tau0, tau1] = system.tau;
    if ![tau0, tau1, system.kappa, system.gamma, system.k_a, system.k_b].into_iter().all(Real::is_finite) {
        return Err(Error::NonFinite { what: "the steady axial force of a bending link" });
    }
    Ok(system)
}

/// Gram-Schmidt (modified) on the states `y` in the inner product `sum_i d_i^2 a_i conj(b_i)`:
/// `y` becomes an orthonormal frame of the same span, each state less its projections on the
/// ones before. The smallest pivot (the norm a state keeps past those projections, at least
/// a rounding's worth of its own norm); `None` where a state is not finite or depends on the
/// ones before. Each of `companions` (columns `companion[..][j]` beside the states `y[j]`) takes
/// the same column operations: it becomes `companion R^-1` where `y` became `y R^-1`.
fn orthonormalise<S: Scalar, const C: usize>(
    y: &mut [State<S>; C],
    d: &[S::Real; 6],
    companions: &mut [[[S; C]; C]],
) -> Option<S::Real> {
    let dot = |a: &State<S>, b: &State<S>| {
        (0..6).fold(S::real(S::Real::ZERO), |acc, i| acc + a[i] * b[i].conj() * (d[i] * d[i]))
    };
    let mut least = S::Real::INFINITY;
    for j in 0..C {
        for i in 0..j {
            let projection = dot(&y[j], &y[i]);
            let q = y[i];
            for k in 0..6 {
                y[j][k] = y[j][k] - projection * q[k];
            }
            for row in companions.iter_mut().flatten() {
                row[j] = row[j] - projection * row[i];
            }
        }
        let norm = (0..6).fold(S::Real::ZERO, |acc, k| acc + y[j][k].norm_sqr() * d[k] * d[k]).sqrt();
        if !(norm.is_finite() && norm > S::Real::ZERO) {
            return None;
        }
        let inverse = S::Real::ONE / norm;
        for k in 0..6 {
            y[j][k] = y[j][k] * inverse;
        }
        for row in companions.iter_mut().flatten() {
            row[j] = row[j] * inverse;
        }
        least = least.min(norm);
    }
    Some(least)
}

/// Carries the dimensionless states `y` and the tension `tau = (tau, tau')` over `h`: the bound
/// on the truncation of its series, relative to the weighted max-norm of each state at its start.
fn segment<S: Scalar, const C: usize>(
    system: &System<S>,
    y: &mut [State<S>; C],
    tau: &mut [S::Real; 2],
    h: S::Real,
) -> Result<S::Real, Error> {
    let zero = S::Real::ZERO;
    // The tension's Taylor coefficients on the segment, scaled by h^m: t_{m+2} from t_m.
    let mut t = [zero; MAX_TERMS + 2];
    t[0] = tau[0];
    t[1] = tau[1] * h;
    let h2 = h * h;
    for m in 0..MAX_TERMS {
        let source = if m == 0 { system.gamma * h2 } else { zero };
        t[m + 2] = (source - system.kappa * h2 * t[m]) / S::Real::from_usize((m + 1) * (m + 2));
    }
    // Their norms `T_m h^m` in the weighted norm, less the constant part (which `nu` carries),
    // and the majorant's exponent `int_0^h alpha = nu h + h sum_m T_m h^m / (m + 1)`. The
    // coefficients beyond the table fall at least by `r = kappa h^2 / ((M + 1)(M + 2))` every
    // two: a geometric sum bounds them.
    let nu = system.reach(tau[0]);
    let variation: [S::Real; MAX_TERMS + 2] =
        core::array::from_fn(|m| if m == 0 { zero } else { t[m].abs() / system.k_b });
    let r = system.kappa.abs() * h2 / S::Real::from_usize((MAX_TERMS + 1) * (MAX_TERMS + 2));
    if r.is_nan() || r >= S::Real::HALF {
        return Err(Error::NoConvergence);
    }
    let beyond = (variation[MAX_TERMS] + variation[MAX_TERMS + 1]) * r / (S::Real::ONE - r);
    let exponent = (1..MAX_TERMS + 2).fold(beyond, |acc, m| acc + variation[m] / S::Real::from_usize(m + 1));
    let growth = (nu * h + h * exponent).exp();

    // The tension's terms that count: past a few they carry `kappa h^2`, the steady field's
    // stretch, and fall below the rounding of the first (an exact zero at rest).
    let size = t[0].abs() + t[1].abs() + t[2].abs();
    let counted = (0..MAX_TERMS + 2).rev().find(|&m| t[m].abs() > S::Real::EPSILON * size).unwrap_or(0);
    // Every column's scaled Taylor coefficients `z_n = y_n h^n` (the V' history for the
    // tension's convolution) and the majorant's `b_n`, from `b_0 = 1`.
    let mut slopes = [[S::real(zero); MAX_TERMS + 1]; C];
    let mut z = *y;
    let mut sums = *y;
    let mut b = [zero; MAX_TERMS + 1];
    b[0] = S::Real::ONE;
    let mut majorised = S::Real::ONE;
    // The rounding of the difference below: the sum of up to MAX_TERMS terms and the exponential.
    let settled = c::<S::Real>(64.0) * S::Real::EPSILON * growth;
    for n in 0..MAX_TERMS {
        let step = h / S::Real::from_usize(n + 1);
        for (j, zj) in z.iter_mut().enumerate() {
            slopes[j][n] = zj[3];
            // sum_{m=0..n} t_m z_{n-m}[3] (t_0 included: the tension at the segment's start), by
            // iterators: no index the optimiser must prove in range.
            let history = slopes[j].iter().take(n + 1).rev();
            let tension = history
                .zip(t.iter())
                .take(counted + 1)
                .fold(S::real(zero), |acc, (slope, tm)| acc + *slope * *tm);
            let [u, nn, v, slope, moment, shear] = *zj;
            *zj = [
                nn * system.compliance * step,
                -(system.lambda_a * u + system.c_uv * v) * step,
                slope * step,
                moment * system.compliance * step,
                (shear + tension) * step,
                (system.lambda_b * v - system.c_vu * u) * step,
            ];
            for i in 0..6 {
                sums[j][i] = sums[j][i] + zj[i];
            }
        }
        let earlier = b.iter().take(n).rev().zip(variation.iter().skip(1));
        let convolved = earlier.fold(nu * b[n], |acc, (bm, vm)| acc + *vm * *bm);
        b[n + 1] = convolved * step;
        majorised += b[n + 1];
        let tail = growth - majorised;
        // Done where the terms left are a rounding of the majorant and its tail is too.
        if b[n + 1] <= S::Real::EPSILON * growth && tail <= settled {
            // Rounding of the difference: the tail is at least the next term's bound.
            let tail = tail.max(zero);
            *y = sums;
            let mut next = [zero; 2];
            for m in 0..MAX_TERMS + 2 {
                next[0] += t[m];
                if m > 0 {
                    next[1] += S::Real::from_usize(m) * t[m];
                }
            }
            *tau = [next[0], next[1] / h];
            return Ok(tail);
        }
    }
    Err(Error::NoConvergence)
}

/// A 3x3 block of the dynamic stiffness, on the end displacements `(U, V, V')`.
pub type Block<S> = [[S; 3]; 3];

/// Where the end displacements `(U, V, V')` and their conjugate end forces `(N, -Q, M)` (at a
/// segment's far end; their negatives at its near end) sit in the dimensionless state, with the
/// forces' signs.
const DISPLACEMENTS: [usize; 3] = [0, 2, 3];
const FORCES: [usize; 3] = [1, 5, 4];
const FORCE_SIGNS: [f64; 3] = [1.0, -1.0, 1.0];

/// The first eigenvalue `(beta h)^4` of a clamped-clamped beam, `beta h = 4.7300407448627`: a
/// segment whose inertia stays below it (and below the clamped rod's `(pi / h)^2`) has no natural
/// frequency of its own below `w`, so that the count is its ends' alone (Wittrick-Williams).
const CLAMPED_BEAM: f64 = 500.563_901_740_1;

/// The number of natural frequencies below `w` of a link clamped at its base whose tip carries
/// the end stiffness `-tip` (a body's inertia at `w`, on `(U, V, V')` in SI units), the field
/// `f` being self-adjoint at `w` ([`count_along`]): the chain of this one link.
pub fn count_below<S: Scalar>(f: &BeamField<S>, tip: Block<S>) -> Result<usize, Error> {
    let straight = [S::Real::ONE, S::Real::ZERO];
    count_chain(&[*f], &[tip], &[straight])
}

/// The number of natural frequencies below `w` of a chain of bending links clamped at its base,
/// each link's field `fields[k]` self-adjoint at `w` ([`count_along`]), the joint at its tip
/// carrying the end stiffness `-bodies[k]` (a hub's inertia at `w`, the last a payload's; on
/// `(U, V, V')` in SI units and the link's frame), the frame of link `k` the one before turned
/// by `turns[k] = (cos phi_k, sin phi_k)` (`turns[0]` unused). Wittrick and Williams' count over
/// all the links' segments: a joint's node is the tip node of the link before, less its body,
/// [`turned`] into the next link's frame, where that link's first segment completes it.
pub fn count_chain<S: Scalar, const N: usize>(
    fields: &[BeamField<S>; N],
    bodies: &[Block<S>; N],
    turns: &[[S::Real; 2]; N],
) -> Result<usize, Error> {
    let mut count = 0;
    let mut pending = None;
    for k in 0..N {
        let (along, tip) = count_along(&fields[k], pending)?;
        count += along;
        let mut node = less(tip, &bodies[k]);
        if k + 1 == N {
            return Ok(count + counted(&mut node)?);
        }
        pending = Some(turned(&node, turns[k + 1]));
    }
    Ok(count)
}

/// Wittrick and Williams' count along one link, from the node at its base to the one at its tip.
///
/// The link is cut into segments each too short to have a natural frequency of its own below `w`
/// when clamped at both ends (its inertia, the largest eigenvalue of
/// `[[a_uu, a_uv], [conj a_uv, a_vv]]`, below what the clamped rod's and the clamped beam's first
/// modes need, the beam's less what a compression could take off), and the count is the number
/// of negative eigenvalues of the dynamic stiffness of their ends, counted by the inertia of its
/// block Schur complements node by node. Every eigenvalue of the stiffness falls with `w`, a
/// gyroscopic one too (a mode of a conservative gyroscopic system is of positive type:
/// `x^H (2 w M - i G) x = (x^H K x + w^2 x^H M x) / w > 0`), so each passes zero once, at a
/// natural frequency.
///
/// `base` is the block of the node at the base (SI units, in the link's frame: what the links
/// before it left, [`turned`] into it), or `None` for a clamped base. Returns the negative
/// eigenvalues counted at the nodes completed (the base's included) and the tip node's block in
/// SI units, which the caller completes (a body's inertia, the next link) and counts. The field
/// must be self-adjoint at the real `w`: undamped, `a_uu` and `a_vv` real and
/// `a_vu = -conj(a_uv)` (on `(U, V)` in rotation, where the couplings are imaginary, or on
/// `(U, W)`, `V = i W`, where they are real).
fn count_along<S: Scalar>(f: &BeamField<S>, base: Option<Block<S>>) -> Result<(usize, Block<S>), Error> {
    let real = |x: S| x.conj() == x;
    if f.a_vu != -f.a_uv.conj() || !real(f.a_uu) || !real(f.a_vv) || f.modulus != S::real(S::Real::ONE) {
        return Err(Error::NonFinite { what: "a count of a bending link's field that is not self-adjoint" });
    }
    let system = checked(f)?;
    let l = f.length;
    let (zero, one) = (S::Real::ZERO, S::Real::ONE);
    // The largest eigenvalue of the inertia, and its limits per segment of length h (in x).
    let (a, b, cc) = (f.a_uu.magnitude(), f.a_vv.magnitude(), f.a_uv.magnitude());
    let inertia = S::Real::HALF * (a + b) + (S::Real::HALF * (a - b)).hypot(cc);
    let ei_l2 = f.ei / (l * l);
    let units = Units::of(f);
    let mut x = zero;
    let mut tau = system.tau;
    let mut count = 0;
    // The diagonal block of the last node reached, less what eliminating the nodes before it
    // took (a clamped base's none: the count starts at the first segment's far end).
    let mut pending: Option<Block<S>> = base.map(|b| units.weighted(&b));
    for _ in 0..MAX_SEGMENTS {
        let mut h = segment_length(c::<S::Real>(SEGMENT_REACH) / system.reach(tau[0]), one - x);
        // Shorter where the segment's own clamped modes could reach w.
        for _ in 0..64 {
            // The largest compression over the segment, N (the dimensionless tension times E I / l^2).
            let (hl2, p) = (h * h * l * l, compression(&system, tau, h) * ei_l2);
            let rod = inertia * hl2 / f.ea < c::<S::Real>(core::f64::consts::PI * core::f64::consts::PI);
            let beam = inertia * hl2 * hl2
                < (f.ei - p * hl2 * c::<S::Real>(1.0 / (core::f64::consts::PI * core::f64::consts::PI)))
                    * c::<S::Real>(CLAMPED_BEAM);
            if rod && beam {
                break;
            }
            h = S::Real::HALF * h;
        }
        let mut columns: [State<S>; 6] =
            core::array::from_fn(|j| core::array::from_fn(|i| S::real(if i == j { one } else { zero })));
        segment(&system, &mut columns, &mut tau, h)?;
        let [near, coupling, coupling_back, far] = stiffness(&columns, &units.weights)?;
        let diagonal = match pending {
            None => far,
            Some(mut node) => {
                // The node is complete with this segment's near end: its block's negative
                // eigenvalues are counted, and it is eliminated into the next node's.
                for i in 0..3 {
                    for j in 0..3 {
                        node[i][j] = node[i][j] + near[i][j];
                    }
                }
                count += counted(&mut node)?;
                let mut solved: Block<S> = [[S::real(zero); 3]; 3];
                for j in 0..3 {
                    let column = core::array::from_fn(|i| coupling[i][j]);
                    let column = super::linalg::solve_near_singular(node, column)
                        .or_else(|| super::linalg::solve_near_singular(nudged(node), column))
                        .ok_or(Error::NonFinite { what: "the dynamic stiffness of a bending link" })?;
                    for i in 0..3 {
                        solved[i][j] = column[i];
                    }
                }
                core::array::from_fn(|i| {
                    core::array::from_fn(|j| {
                        far[i][j]
                            - (0..3).fold(S::real(zero), |acc, k| acc + coupling_back[i][k] * solved[k][j])
                    })
                })
            }
        };
        x = if one - x - h <= S::Real::EPSILON { one } else { x + h };
        if x >= one {
            return Ok((count, units.si(&diagonal)));
        }
        pending = Some(diagonal);
    }
    Err(Error::NoConvergence)
}

/// The negative eigenvalues of a node's block. A node singular to the last bit (`w` a natural
/// frequency of the links before it, to rounding) is counted, and then eliminated, a rounding
/// above it ([`nudged`]): its zero eigenvalue is not below `w`.
fn counted<S: Scalar>(node: &mut Block<S>) -> Result<usize, Error> {
    negatives(node).or_else(|_| {
        *node = nudged(*node);
        negatives(node)
    })
}

/// `node` with a rounding of its largest entry added to its diagonal: a block singular to the
/// last bit made definite in the direction its count takes (a zero eigenvalue is not negative).
fn nudged<S: Scalar>(mut node: Block<S>) -> Block<S> {
    let largest = node.iter().flatten().fold(S::Real::ZERO, |m, x| m.max(x.magnitude()));
    let shift = c::<S::Real>(4.0) * S::Real::EPSILON * largest;
    for (i, row) in node.iter_mut().enumerate() {
        row[i] = row[i] + shift;
    }
    node
}

/// `a - b`.
fn less<S: Scalar>(a: Block<S>, b: &Block<S>) -> Block<S> {
    core::array::from_fn(|i| core::array::from_fn(|j| a[i][j] - b[i][j]))
}

/// The block `node` of a joint (SI units, in the frame of the link before it) in the frame of the
/// link after it, turned by `turn = (cos phi, sin phi)` (the frame after is the one before
/// turned by `phi`): with `d_before = T d_after`, `T` the turn of `(U, V)` (the slope is the
/// same in both), the block is `T^T node T`, a congruence, so that its inertia is the same.
fn turned<S: Scalar>(node: &Block<S>, [cos, sin]: [S::Real; 2]) -> Block<S> {
    let zero = S::Real::ZERO;
    let t = [[cos, -sin, zero], [sin, cos, zero], [zero, zero, S::Real::ONE]];
    let right: Block<S> = core::array::from_fn(|i| {
        core::array::from_fn(|j| (0..3).fold(S::real(zero), |acc, k| acc + node[i][k] * t[k][j]))
    });
    core::array::from_fn(|i| {
        core::array::from_fn(|j| (0..3).fold(S::real(zero), |acc, k| acc + right[k][j] * t[k][i]))
    })
}

/// A link's units for its count: the force weights making each segment's stiffness symmetric
/// (the work of each pair, over `E I / l`: `alpha^2 = E A l^2 / (E I)` for the axial pair),
/// balanced by the congruence that divides the axial row and column by `alpha` (the inertia is
/// the same; the axial entries come to the size of the bending ones, which single precision
/// needs), and the scales between the dimensionless and the SI blocks.
struct Units<R> {
    weights: [[R; 3]; 2],
    /// The SI block's entry `(i, j)` times `to_weighted[i][j]` is the weighted block's: a positive
    /// multiple `l / (E I)` of the congruence by `diag(l / alpha, l, 1)`.
    to_weighted: [[R; 3]; 3],
}

impl<R: Real> Units<R> {
    fn of<S: Scalar<Real = R>>(f: &BeamField<S>) -> Self {
        let (l, one) = (f.length, R::ONE);
        let alpha = (f.ea * l * l / f.ei).sqrt();
        let weights = [[alpha, one, one], [one / alpha, one, one]];
        let displacement_scale = [l, l, one];
        let force_scale = [f.ea, f.ei / (l * l), f.ei / l];
        let to_weighted = core::array::from_fn(|i| {
            core::array::from_fn(|j| displacement_scale[j] / force_scale[i] * weights[0][i] * weights[1][j])
        });
        Units { weights, to_weighted }
    }

    fn weighted<S: Scalar<Real = R>>(&self, si: &Block<S>) -> Block<S> {
        core::array::from_fn(|i| core::array::from_fn(|j| si[i][j] * self.to_weighted[i][j]))
    }

    fn si<S: Scalar<Real = R>>(&self, weighted: &Block<S>) -> Block<S> {
        core::array::from_fn(|i| core::array::from_fn(|j| weighted[i][j] * (R::ONE / self.to_weighted[i][j])))
    }
}

/// The largest compression `-N0` over a segment of length `h` from `tau` (dimensionless, on
/// `x`; zero for a tension): the tension's value less the sum of its Taylor terms' sizes.
fn compression<S: Scalar>(system: &System<S>, tau: [S::Real; 2], h: S::Real) -> S::Real {
    let zero = S::Real::ZERO;
    let h2 = h * h;
    let mut terms = [tau[0], tau[1] * h];
    let mut spread = terms[1].abs();
    for m in 0..MAX_TERMS {
        let source = if m == 0 { system.gamma * h2 } else { zero };
        let next = (source - system.kappa * h2 * terms[m % 2]) / S::Real::from_usize((m + 1) * (m + 2));
        terms[m % 2] = next;
        spread += next.abs();
    }
    (spread - tau[0]).max(zero)
}

/// The number of negative eigenvalues of the Hermitian 3x3 block `m` (made exactly Hermitian
/// first: its rounding's asymmetry is no part of it).
fn negatives<S: Scalar>(m: &Block<S>) -> Result<usize, Error> {
    let hermitian: [[crate::Complex<S::Real>; 3]; 3] = core::array::from_fn(|i| {
        core::array::from_fn(|j| (m[i][j] + m[j][i].conj()).complex() * S::Real::HALF)
    });
    super::linalg::inertia(hermitian)
        .map(|(n, _)| n)
        .ok_or(Error::NonFinite { what: "the dynamic stiffness of a bending link" })
}

/// A segment's dynamic stiffness on its end displacements, from its transfer matrix `columns`
/// (the dimensionless states carried from the unit ones): with `d` the displacements and `g`
/// the conjugate forces, `d1 = T_dd d0 + T_dg g0`, `g1 = T_gd d0 + T_gg g0`, so
///
/// ```text
/// (-g0, g1) = [[T_dg^-1 T_dd, -T_dg^-1], [T_gd - T_gg T_dg^-1 T_dd, T_gg T_dg^-1]] (d0, d1)
/// ```
///
/// each row by its force's weight `weights[0]` (symmetric then) and each column by `weights[1]`
/// (a congruence with the row weights' balance). `(near, coupling, coupling back, far)`.
fn stiffness<S: Scalar>(
    columns: &[State<S>; 6],
    weights: &[[S::Real; 3]; 2],
) -> Result<[Block<S>; 4], Error> {
    let zero = S::real(S::Real::ZERO);
    let one = S::Real::ONE;
    // The transfer's blocks: rows and columns by displacement or force.
    let entry = |row: (bool, usize), column: (bool, usize)| {
        let (row_is_force, i) = row;
        let (column_is_force, j) = column;
        let (start, start_sign) =
            if column_is_force { (FORCES[j], c::<S::Real>(FORCE_SIGNS[j])) } else { (DISPLACEMENTS[j], one) };
        let (end, end_sign) =
            if row_is_force { (FORCES[i], c::<S::Real>(FORCE_SIGNS[i])) } else { (DISPLACEMENTS[i], one) };
        columns[start][end] * start_sign * end_sign
    };
    let block = |rows: bool, cols: bool| -> Block<S> {
        core::array::from_fn(|i| core::array::from_fn(|j| entry((rows, i), (cols, j))))
    };
    let (dd, dg, gd, gg) = (block(false, false), block(false, true), block(true, false), block(true, true));
    // T_dg^-1 column by column.
    let mut inverse: Block<S> = [[zero; 3]; 3];
    for j in 0..3 {
        let unit = core::array::from_fn(|i| if i == j { S::real(one) } else { zero });
        let column = super::linalg::solve(dg, unit)
            .ok_or(Error::NonFinite { what: "the transfer of a bending link's segment" })?;
        for i in 0..3 {
            inverse[i][j] = column[i];
        }
    }
    let product = |a: &Block<S>, b: &Block<S>| -> Block<S> {
        core::array::from_fn(|i| {
            core::array::from_fn(|j| (0..3).fold(zero, |acc, k| acc + a[i][k] * b[k][j]))
        })
    };
    let near = product(&inverse, &dd);
    let coupling = inverse.map(|row| row.map(|v| -v));
    let far = product(&gg, &inverse);
    let back_part = product(&far, &dd);
    let coupling_back: Block<S> =
        core::array::from_fn(|i| core::array::from_fn(|j| gd[i][j] - back_part[i][j]));
    let [rows, columns] = weights;
    let weigh = |m: Block<S>| -> Block<S> {
        core::array::from_fn(|i| core::array::from_fn(|j| m[i][j] * rows[i] * columns[j]))
    };
    Ok([weigh(near), weigh(coupling), weigh(coupling_back), weigh(far)])
}

/// A bending link's static state at a point: its transverse displacement and slope, and the
/// moment and the force across the link that the part beyond the point exerts on the part
/// before it (at the root: what the link exerts on its joint).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BendingState<T> {
    /// `v0`, m, along the link frame's `e_y`.
    pub transverse_displacement: T,
    /// `v0'`, rad.
    pub slope: T,
    /// `M = E I v0''`, N m.
    pub bending_moment: T,
    /// `-Q = N0 v0' - E I v0'''`, N, along `e_y`.
    pub shear_force: T,
}

/// The static bending of a link clamped at its base (BENDING §3, stage 2): the steady axial force
/// `N0` of the pose stiffening it, the spin softening and the rigid motion's transverse load
/// across it, `E I v0'''' - (N0 v0')' - rho A Omega^2 v0 = -rho A (c0 + c1 s)`.
///
/// The load is linear in `s`, and is carried as a state of the system itself: with no axial
/// inertia the axial pair solves `U' = N / (E A)`, `N' = 0`, so the state `U = (c0 + c1 s) /
/// kappa`, `N = E A c1 / kappa` is exact, and the coupling `a_vu = rho A kappa` turns it into the
/// load `-a_vu U` of `Q' = a_vv V - a_vu U` (`kappa = E I / (rho A l^4)` keeps the coupling of
/// the size of the bending stiffness, whatever the load). The solution is the load's state plus
/// the clamped base's unit moment and shear, in the proportions that meet the tip's conditions:
/// the three are carried as a frame, orthonormalised on the way ([`carry_through`]), so that the
/// solutions growing along a fast-turning link do not swamp the others, and the conditions are
/// solved on the frame at the tip (the load's share there read off its exact axial pair).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticBending<T> {
    /// `[E A, E I, l]`.
    constants: [T; 3],
    /// The static system's `a_vu` (the load's coupling) and `a_vv` (the spin softening).
    coupling: [T; 2],
    tension: Tension<T>,
    /// The base states: the load's, the unit moment's and the unit shear's.
    columns: [[T; 6]; 3],
    /// The load's axial pair at the tip, dimensionless (`U / l`, `N / (E A)`).
    load_at_tip: [T; 2],
    /// The tip body's `m_p Omega^2`.
    body_stiffness: T,
    /// The moment and the force the tip carries, dimensionless (over `E I / l`, `E I / l^2`).
    tip_loads: [T; 2],
    /// The solution's states at the base and at the tip (the points read most).
    base: [T; 6],
    tip: [T; 6],
}

/// The static bending of a link of the coupled chain of bending links (BENDING §3, stage 2, as
/// the chain solves it: `runtime/src/solvers/chain/bending.rs`): its static field (at `w = 0`) and
/// its state at its base, in the frame of its rigid motion and shifted by the rigid position
/// (`Z = (U, V) + P`, in which the rigid motion's loads are the field's own inertia). The state at
/// a point is one carry of the base state; its bending is taken from the joint's tangent (the
/// displacement and slope less the base's and the base's turn), as a link alone has it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainStaticBending<T> {
    /// `[E A, E I, l]`.
    pub(crate) constants: [T; 3],
    /// `[a_uu, a_uv, a_vu, a_vv]` at `w = 0`.
    pub(crate) coefficients: [T; 4],
    pub(crate) tension: Tension<T>,
    pub(crate) base: [T; 6],
}

impl<T: Real> ChainStaticBending<T> {
    /// The static field.
    fn field(&self) -> BeamField<T> {
        let [ea, ei, length] = self.constants;
        let [a_uu, a_uv, a_vu, a_vv] = self.coefficients;
        BeamField { ea, ei, length, a_uu, a_uv, a_vu, a_vv, tension: self.tension, modulus: T::ONE }
    }

    /// The state at `s`, m from the base.
    pub fn at(&self, s: T) -> Result<BendingState<T>, Error> {
        let y = if s == T::ZERO { self.base } else { state_at(&self.field(), &self.base, s)? };
        let b = &self.base;
        Ok(BendingState {
            transverse_displacement: y[2] - b[2] - b[3] * s,
            slope: y[3] - b[3],
            bending_moment: y[4],
            shear_force: -y[5],
        })
    }
}

/// A link's static bending: a link alone (the decoupled model's, or a chain of one link) or one
/// of the coupled chain of bending links.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LinkBending<T> {
    /// A link alone, clamped at its joint.
    Alone(StaticBending<T>),
    /// A link of the coupled chain.
    InChain(ChainStaticBending<T>),
}

impl<T: Real> LinkBending<T> {
    /// The state at `s`, m from the base ([`StaticBending::at`], [`ChainStaticBending::at`]).
    pub fn at(&self, s: T) -> Result<BendingState<T>, Error> {
        match self {
            LinkBending::Alone(b) => b.at(s),
            LinkBending::InChain(b) => b.at(s),
        }
    }

    /// The moment at the root, N m: what the link exerts on its joint.
    pub fn root_moment(&self) -> T {
        match self {
            LinkBending::Alone(b) => b.root_moment(),
            LinkBending::InChain(b) => b.base[4],
        }
    }

    /// The force across the link at the root, N: what the link exerts on its joint.
    pub fn root_shear(&self) -> T {
        match self {
            LinkBending::Alone(b) => b.root_shear(),
            LinkBending::InChain(b) => -b.base[5],
        }
    }
}

impl<T: Real> StaticBending<T> {
    /// The static system.
    fn field(&self) -> BeamField<T> {
        let [ea, ei, length] = self.constants;
        let [a_vu, a_vv] = self.coupling;
        let zero = T::ZERO;
        BeamField {
            ea,
            ei,
            length,
            a_uu: zero,
            a_uv: zero,
            a_vu,
            a_vv,
            tension: self.tension,
            modulus: T::ONE,
        }
    }

    /// The solution's states at `s` and at the tip: the frame carried through `s` to the tip, the
    /// tip's conditions solved on it, the solution brought back to `s`.
    fn solve(&self, s: T) -> Result<(State<T>, State<T>), Error> {
        let [ea, ei, l] = self.constants;
        let (carried, interior) = carry_through(&self.field(), &self.columns, s)?;
        let [g_u, g_n] = self.load_at_tip;
        let share = |y: &State<T>| (y[0] / l * g_u + y[1] / ea * g_n) / (g_u * g_u + g_n * g_n);
        let moment = |y: &State<T>| y[4] * l / ei;
        let shear = |y: &State<T>| (-y[5] - self.body_stiffness * y[2]) * l * l / ei;
        let tips = &carried.tip;
        let rows = [
            [share(&tips[0]), share(&tips[1]), share(&tips[2])],
            [moment(&tips[0]), moment(&tips[1]), moment(&tips[2])],
            [shear(&tips[0]), shear(&tips[1]), shear(&tips[2])],
        ];
        let [m, q] = self.tip_loads;
        let weights = super::linalg::solve(rows, [T::ONE, m, q])
            .ok_or(Error::NonFinite { what: "the static bending stiffness of a link (singular)" })?;
        let (here, tip) = (interior.state(&weights), state_of(tips, &weights));
        if !here.iter().chain(&tip).all(|x: &T| x.is_finite()) {
            return Err(Error::NonFinite { what: "the static bending of a link" });
        }
        Ok((here, tip))
    }

    /// The state at `s`, m from the base (`Err(NonFinite)` outside `[0, l]`).
    pub fn at(&self, s: T) -> Result<BendingState<T>, Error> {
        let [_, _, v, slope, moment, shear] = match s {
            s if s == T::ZERO => self.base,
            s if s == self.constants[2] => self.tip,
            s => self.solve(s)?.0,
        };
        Ok(BendingState { transverse_displacement: v, slope, bending_moment: moment, shear_force: -shear })
    }

    /// The moment at the root, N m: what the link exerts on its joint.
    pub fn root_moment(&self) -> T {
        self.base[4]
    }

    /// The force across the link at the root, N: what the link exerts on its joint.
    pub fn root_shear(&self) -> T {
        -self.base[5]
    }
}

/// One link turning at a constant rate, clamped at its base (a hub of radius zero), its tip free
/// or carrying a body: the decoupled model's bending link (BENDING §4).
///
/// Its undamped spectrum is real: with `V = i W` (the transverse field a quarter period behind
/// the axial one), every coefficient of the system at a real `w` is real,
/// `a_uv = -2 rho A Omega w` and `a_vu = 2 rho A Omega w` on `(U, W)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cantilever<T> {
    /// `E A`, N.
    pub ea: T,
    /// `E I`, N m^2.
    pub ei: T,
    /// `rho A`, kg/m.
    pub rho_a: T,
    /// `l`, m.
    pub length: T,
    /// `Omega`, rad/s.
    pub rate: T,
    /// The body at the tip.
    pub tip: Payload<T>,
}

impl<T: Real> Cantilever<T> {
    /// The steady axial force: `u0'' + k^2 u0 = -k^2 s` with `k^2 = rho A Omega^2 / (E A)`,
    /// `u0(0) = 0` and the tip body's pull `E A u0'(l) = m_p Omega^2 (l + u0(l))`
    /// ([`Tension::of_loaded_tip`], the one form of it):
    ///
    /// ```text
    /// N0(0) = E A (1 - cos kl + mu sin(kl)/k) / (cos kl - mu sin(kl)/k),   mu = m_p Omega^2 / (E A)
    /// ```
    ///
    /// (`rho A Omega^2 l^2 / 2 + m_p Omega^2 l` as `k -> 0`). `Err(PastCriticalSpeed)` at and
    /// past the critical speed, where the denominator vanishes (`pi c / (2 l)` without a body).
    pub fn tension(&self) -> Result<Tension<T>, Error> {
        let positive = |x: T| x > T::ZERO && x.is_finite();
        let held = |x: T| x >= T::ZERO && x.is_finite();
        if !(positive(self.ea) && positive(self.ei) && positive(self.rho_a) && positive(self.length)) {
            return Err(Error::NonFinite {
                what: "a stiffness, the mass per length or the length of a cantilever",
            });
        }
        if !(self.rate.is_finite() && held(self.tip.mass) && held(self.tip.inertia)) {
            return Err(Error::NonFinite { what: "the rate or the tip body of a cantilever" });
        }
        self.tension_at(self.rate).map_or_else(
            || {
                let past = |rate: T| self.tension_at(rate).is_none();
                let critical = super::spectrum::first_past(past, T::ZERO, self.rate.abs())?;
                Err(Error::PastCriticalSpeed {
                    rate: self.rate.abs().to_f64(),
                    acceleration: 0.0,
                    critical: critical.to_f64(),
                })
            },
            Ok,
        )
    }

    /// The steady force at the rate `rate`: the static load `g = k^2` and the tip body's pull
    /// `m_p Omega^2` per unit `l + u0(l)`. `None` at and past the critical speed.
    fn tension_at(&self, rate: T) -> Option<Tension<T>> {
        let z = self.rho_a * rate * rate / self.ea;
        let pull = self.tip.mass * rate * rate;
        Tension::of_loaded_tip(self.ea, z, z, self.length, [pull, pull * self.length])
    }

    /// The field at the real frequency `w`, on `(U, W)`.
    pub fn field(&self, w: T, tension: Tension<T>) -> BeamField<T> {
        let inertia = self.rho_a * (w * w + self.rate * self.rate);
        let coriolis = T::TWO * self.rho_a * self.rate * w;
        BeamField {
            ea: self.ea,
            ei: self.ei,
            length: self.length,
            a_uu: inertia,
            a_uv: -coriolis,
            a_vu: coriolis,
            a_vv: inertia,
            tension,
            modulus: T::ONE,
        }
    }

    /// The determinant of the tip conditions on the frame carried from the three base unknowns
    /// `(N, M, Q)` of the clamped base (`U = W = W' = 0`): zero at the natural frequencies, of the
    /// sign of the conditions' determinant on the base unknowns themselves, and of order one. The tip's conditions, the body's inertia in the rotating frame:
    ///
    /// ```text
    /// N = m_p (w^2 + Omega^2) U - 2 m_p Omega w W,   M = J_p w^2 W',   Q = 2 m_p Omega w U - m_p (w^2 + Omega^2) W
    /// ```
    pub fn determinant(&self, w: T, tension: Tension<T>) -> Result<(T, Carried<T, 3>), Error> {
        self.determinant_of(w, &self.field(w, tension))
    }

    /// The number of natural frequencies below `w` ([`count_below`]).
    pub fn count_below(&self, w: T, tension: Tension<T>) -> Result<usize, Error> {
        self.count_of(w, &self.field(w, tension))
    }

    /// [`Self::count_below`] with the field `field` at `w` (a derived one, on `(U, W)`).
    pub fn count_of(&self, w: T, field: &BeamField<T>) -> Result<usize, Error> {
        let m = self.tip.mass;
        let pull = m * (w * w + self.rate * self.rate);
        let coriolis = T::TWO * m * self.rate * w;
        let zero = T::ZERO;
        // The body's end stiffness on (U, W, W'), with the conjugate forces (N, -Q, M).
        let body = [[pull, -coriolis, zero], [-coriolis, pull, zero], [zero, zero, self.tip.inertia * w * w]];
        count_below(field, body)
    }

    /// The `M` lowest natural frequencies, axial and bending together, ascending: each isolated
    /// by the count ([`Self::count_below`]), so that none is missed, and refined on the
    /// determinant. `Err(PastCriticalSpeed)` without a steady state.
    pub fn natural_frequencies<const M: usize>(&self) -> Result<[T; M], Error> {
        let tension = self.tension()?;
        self.frequencies_of(|w| self.field(w, tension))
    }

    /// Mode `n` (0 = the lowest) of the link's hand-written field ([`Self::field`]), found as
    /// [`Self::natural_frequencies`] finds the frequencies.
    pub fn mode(&self, n: usize) -> Result<crate::BendingMode<T>, Error> {
        let tension = self.tension()?;
        let [frequency] = self.frequencies_from(|w| self.field(w, tension), n)?;
        Ok(crate::BendingMode { frequency, cantilever: *self, field: self.field(frequency, tension) })
    }

    /// [`Self::natural_frequencies`] of the fields `field(w)` (the link's as derived, say), each
    /// real and self-adjoint at a real `w`, on `(U, W)`; the cantilever's constants give the
    /// scale of the search and the tip body.
    pub fn frequencies_of<const M: usize>(&self, field: impl Fn(T) -> BeamField<T>) -> Result<[T; M], Error> {
        self.frequencies_from(field, 0)
    }

    /// The `M` natural frequencies from the `first`-th on (0 = the lowest) of the fields
    /// `field(w)`, as [`Self::frequencies_of`] finds them (`Err(ModeOutOfRange)` past the
    /// [`crate::MAX_MODES`]-th).
    pub fn frequencies_from<const M: usize>(
        &self,
        field: impl Fn(T) -> BeamField<T>,
        first: usize,
    ) -> Result<[T; M], Error> {
        let past = first.saturating_add(M);
        if past > crate::MAX_MODES {
            // The first mode asked for past the last one resolved.
            return Err(Error::ModeOutOfRange {
                mode: first.max(crate::MAX_MODES),
                max: crate::MAX_MODES - 1,
            });
        }
        // The scale of the first bending mode, (1.875 / l)^2 sqrt(E I / (rho A)).
        let scale = c::<T>(3.5) * (self.ei / self.rho_a).sqrt() / (self.length * self.length);
        let characteristic = |w: T| self.determinant_of(w, &field(w)).map_or(T::NAN, |(d, _)| d);
        // At rest in the frame the static stiffness is positive (the tension's outweighs the spin
        // softening): no frequency below zero.
        super::spectrum::counted(
            |w| self.count_of(w, &field(w)),
            characteristic,
            first,
            scale,
            Error::NoConvergence,
        )
    }

    /// The tip receptance matrix at `w` of the field `field` (complex: damped, accelerating,
    /// on `(U, V)`): the tip's displacement along and across the link per unit harmonic force
    /// along and across it, `[[along/along, along/across], [across/along, across/across]]`, m/N.
    ///
    /// The frame carried from the clamped base is combined to meet the tip's conditions under
    /// the force `F`: `N = F_a + m_p (w^2 + Omega^2) U + m_p c V`,
    /// `-Q = F_t + m_p (w^2 + Omega^2) V - m_p c U` (`c = 2 i w Omega + dOmega/dt`, the body's
    /// inertia in the turning frame) and `M = J_p w^2 V'`. `Err(AtResonance)` where those
    /// conditions are singular to the scalar's resolution.
    pub fn tip_receptance(
        &self,
        w: T,
        field: &BeamField<crate::Complex<T>>,
    ) -> Result<[[crate::Complex<T>; 2]; 2], Error> {
        let carried = carry(field, &self.clamped_base())?;
        self.tip_response(w, &self.body(w, field), &carried.tip)
    }

    /// The point receptance matrix at `s` (m from the base) at `w`: the displacement along and
    /// across the link at `s` per unit harmonic force along and across it at the tip, laid out
    /// as [`Self::tip_receptance`]'s (which it is at `s = l`). The frame is carried through `s`
    /// and the tip's solution brought back to it ([`carry_through`]).
    pub fn point_receptance(
        &self,
        w: T,
        field: &BeamField<crate::Complex<T>>,
        s: T,
    ) -> Result<[[crate::Complex<T>; 2]; 2], Error> {
        let (carried, interior) = carry_through(field, &self.clamped_base(), s)?;
        let weights = self.tip_weights(w, &self.body(w, field), &carried.tip)?;
        Ok(displacements(|force| interior.state(&weights[force])))
    }

    /// The clamped base's three free states: unit axial force, moment and shear (`U = V = V' =
    /// 0`), in the units that make them of one size.
    pub fn clamped_base(&self) -> [State<crate::Complex<T>>; 3] {
        type C<T> = crate::Complex<T>;
        let (l, zero) = (self.length, C::new(T::ZERO, T::ZERO));
        [
            [zero, C::new(self.ea, T::ZERO), zero, zero, zero, zero],
            [zero, zero, zero, zero, C::new(self.ei / l, T::ZERO), zero],
            [zero, zero, zero, zero, zero, C::new(self.ei / (l * l), T::ZERO)],
        ]
    }

    /// The weights on the tip's frame `tip` of the solutions under a unit force along (`[0]`)
    /// and across (`[1]`) the link at the tip, the tip body's inertia `body` ([`Self::body`])
    /// included.
    pub fn tip_weights(
        &self,
        w: T,
        body: &Block<crate::Complex<T>>,
        tip: &[State<crate::Complex<T>>; 3],
    ) -> Result<[[crate::Complex<T>; 3]; 2], Error> {
        type C<T> = crate::Complex<T>;
        let (l, zero) = (self.length, C::new(T::ZERO, T::ZERO));
        let (ea, ei) = (self.ea, self.ei);
        let rows = self.tip_conditions(body, tip);
        let mut out = [[zero; 3]; 2];
        for (force, (weights, scale)) in out.iter_mut().zip([ea, ei / (l * l)]).enumerate() {
            let mut rhs = [zero; 3];
            rhs[force] = C::new(T::ONE / scale, T::ZERO);
            *weights = super::linalg::solve(rows, rhs).ok_or_else(|| Error::at_resonance(w))?;
        }
        Ok(out)
    }

    /// The receptance matrix at the tip (laid out as [`Self::tip_receptance`]'s) of the frame
    /// `tip` carried to it, the tip carrying the body's inertia `body`.
    pub fn tip_response(
        &self,
        w: T,
        body: &Block<crate::Complex<T>>,
        tip: &[State<crate::Complex<T>>; 3],
    ) -> Result<[[crate::Complex<T>; 2]; 2], Error> {
        let weights = self.tip_weights(w, body, tip)?;
        Ok(displacements(|force| state_of(tip, &weights[force])))
    }

    /// The determinant of the tip's conditions on the frame `tip` carried to it, the tip carrying
    /// the body's inertia `body` (dimensionless rows, [`Self::tip_conditions`]): zero where the
    /// frame holds a free vibration.
    pub fn tip_determinant(
        &self,
        body: &Block<crate::Complex<T>>,
        tip: &[State<crate::Complex<T>>; 3],
    ) -> crate::Complex<T> {
        super::linalg::determinant(self.tip_conditions(body, tip))
    }

    /// The inertia of the tip body at `w` in the link's field `field` (complex: damped,
    /// accelerating, on `(U, V)`), on the tip's `(U, V, V')` to the forces `(N, -Q, M)`: its mass
    /// accelerating as the link's frame carries the tip, `m_p (w^2 + Omega^2)` along and across
    /// and `m_p c` between them (`c = 2 i w Omega + dOmega/dt`, the field's couplings per unit
    /// mass), and its rotary inertia `J_p w^2` with the tip's slope.
    pub fn body(&self, w: T, field: &BeamField<crate::Complex<T>>) -> Block<crate::Complex<T>> {
        type C<T> = crate::Complex<T>;
        let m = self.tip.mass;
        let pull = C::new(m * (w * w + self.rate * self.rate), T::ZERO);
        let per_mass = C::new(m / self.rho_a, T::ZERO);
        let zero = C::new(T::ZERO, T::ZERO);
        [
            [pull, field.a_uv * per_mass, zero],
            [-(field.a_vu * per_mass), pull, zero],
            [zero, zero, C::new(self.tip.inertia * w * w, T::ZERO)],
        ]
    }

    /// The tip's conditions on the tip states `tip`, the tip carrying the body's inertia `body`:
    /// row `k` condition `k` on each state, the axial force, the shear and the moment in the
    /// dimensionless units (over `E A`, `E I / l^2` and `E I / l`).
    pub fn tip_conditions<const K: usize>(
        &self,
        body: &Block<crate::Complex<T>>,
        tip: &[State<crate::Complex<T>>; K],
    ) -> [[crate::Complex<T>; K]; 3] {
        let l = self.length;
        let (ea, ei) = (self.ea, self.ei);
        let scale = [T::ONE / ea, l * l / ei, l / ei];
        core::array::from_fn(|k| {
            core::array::from_fn(|j| {
                let [u, n, v, slope, moment, shear] = tip[j];
                let force = [n, -shear, moment][k];
                let inertia = body[k][0] * u + body[k][1] * v + body[k][2] * slope;
                (force - inertia) * scale[k]
            })
        })
    }

    /// The joint transmissibility at `w` of the field `field` (complex: damped, accelerating):
    /// the tip's displacement along and across the link, in the frame turning at the link's
    /// steady rate, per unit harmonic angle of its joint, m/rad.
    ///
    /// The joint's angle turns the clamp: the link's motion in the frame turning at its steady
    /// rate is a solution of the field equations with `U(0) = V(0) = 0` and the slope
    /// `V'(0) = 1` at the base, its tip free (the tip body's inertia included), so no load is
    /// needed: the rigid rotation, its centrifugal, Coriolis and Euler loads and the elastic
    /// response are all in the one solution. The clamped base's three free states and the unit
    /// slope are carried as an orthonormal frame (and brought back to the base, [`carry_through`]
    /// at `s = 0`), and the four weights meet the three tip conditions and the slope.
    /// `Err(AtResonance)` where those conditions are singular to the scalar's resolution (at a
    /// natural frequency of the link clamped at its joint).
    pub fn transmissibility(
        &self,
        w: T,
        field: &BeamField<crate::Complex<T>>,
    ) -> Result<[crate::Complex<T>; 2], Error> {
        type C<T> = crate::Complex<T>;
        let zero = C::new(T::ZERO, T::ZERO);
        let [axial, moment, shear] = self.clamped_base();
        let slope = [zero, zero, zero, C::new(T::ONE, T::ZERO), zero, zero];
        let (carried, base) = carry_through(field, &[axial, moment, shear, slope], T::ZERO)?;
        let [r0, r1, r2] = self.tip_conditions(&self.body(w, field), &carried.tip);
        // The base's slope of the weights `c` on the tip's frame: the frame at the base times
        // the map back to it.
        let at_base: [C<T>; 4] =
            core::array::from_fn(|j| (0..4).fold(zero, |acc, i| acc + base.frame[i][3] * base.map[i][j]));
        let one = C::new(T::ONE, T::ZERO);
        let weights = super::linalg::solve([r0, r1, r2, at_base], [zero, zero, zero, one])
            .ok_or_else(|| Error::at_resonance(w))?;
        let tip = state_of(&carried.tip, &weights);
        Ok([tip[0], tip[2]])
    }

    /// The static bending of the link ([`StaticBending`]) under the transverse acceleration
    /// `c0 + c1 s` of its frame's rigid motion (`load = [c0, c1]`: `dOmega/dt s` for a link turning
    /// about its joint), with the spin softening `softening = rho A Omega^2` and the steady force
    /// `tension`. The tip body's inertia loads the tip: `-Q = m_p Omega^2 V - m_p (c0 + c1 l)` and
    /// `M = -J_p acceleration`, `acceleration` the frame's angular acceleration.
    ///
    /// `Err(NonFinite)` where a coefficient is not finite or the static stiffness is singular
    /// (which the steady force keeps it from being below the critical speed).
    pub fn static_bending(
        &self,
        softening: T,
        load: [T; 2],
        acceleration: T,
        tension: Tension<T>,
    ) -> Result<StaticBending<T>, Error> {
        let (l, zero) = (self.length, T::ZERO);
        let (ea, ei) = (self.ea, self.ei);
        let [c0, c1] = load;
        if !(c0.is_finite() && c1.is_finite() && softening.is_finite() && acceleration.is_finite()) {
            return Err(Error::NonFinite { what: "the static load of a bending link" });
        }
        // Without a load the load's state is any one that loads nothing (a_vu = 0).
        let loaded = c0 != zero || c1 != zero;
        let kappa = ei / (self.rho_a * l * l * l * l);
        let (generator, along) = if loaded { (c0 / kappa, c1 / kappa) } else { (l, zero) };
        let columns = [
            [generator, ea * along, zero, zero, zero, zero],
            [zero, zero, zero, zero, ei / l, zero],
            [zero, zero, zero, zero, zero, ei / (l * l)],
        ];
        // The tip's conditions, in the dimensionless units (over E I / l and E I / l^2):
        // M = -J_p acceleration, -Q - m_p Omega^2 V = -m_p (c0 + c1 l).
        let m = self.tip.mass;
        let tip_loads = [-self.tip.inertia * acceleration * l / ei, -m * (c0 + c1 * l) * l * l / ei];
        let load_at_tip = [(generator + along * l) / l, along];
        if !tip_loads.iter().chain(&load_at_tip).all(|x| x.is_finite()) {
            return Err(Error::NonFinite { what: "the static load of a bending link" });
        }
        let unsolved = StaticBending {
            constants: [ea, ei, l],
            coupling: [if loaded { self.rho_a * kappa } else { zero }, softening],
            tension,
            columns,
            load_at_tip,
            body_stiffness: m * softening / self.rho_a,
            tip_loads,
            base: [zero; 6],
            tip: [zero; 6],
        };
        let (base, tip) = unsolved.solve(zero)?;
        Ok(StaticBending { base, tip, ..unsolved })
    }

    /// [`Self::determinant`] with the field `field` at `w`.
    fn determinant_of(&self, w: T, field: &BeamField<T>) -> Result<(T, Carried<T, 3>), Error> {
        let carried = carry(field, &self.real_clamped_base())?;
        Ok((super::linalg::determinant(self.free_tip(w, &carried.tip)), carried))
    }

    /// [`Self::clamped_base`] of the real (undamped, `(U, W)`) field.
    fn real_clamped_base(&self) -> [State<T>; 3] {
        self.clamped_base().map(|state| state.map(|x| x.re))
    }

    /// The undamped tip's conditions on the real (`(U, W)`) tip states `tip` at `w`, entry
    /// `[k][j]` condition `k` on state `j`: the axial force, the moment and the shear against
    /// the tip body's inertia, each in the dimensionless state's units (divided by `E A`,
    /// `E I / l` and `E I / l^2`).
    fn free_tip(&self, w: T, tip: &[State<T>; 3]) -> [[T; 3]; 3] {
        let (l, ea, ei) = (self.length, self.ea, self.ei);
        let m = self.tip.mass;
        let pull = m * (w * w + self.rate * self.rate);
        let coriolis = T::TWO * m * self.rate * w;
        let rotary = self.tip.inertia * w * w;
        core::array::from_fn(|k| {
            core::array::from_fn(|j| {
                let [u, n, v, slope, moment, shear] = tip[j];
                match k {
                    0 => (n - pull * u + coriolis * v) / ea,
                    1 => (moment - rotary * slope) * l / ei,
                    _ => (shear - coriolis * u + pull * v) * l * l / ei,
                }
            })
        })
    }

    /// The undamped mode at the natural frequency `w` of the real field `field` (on `(U, W)`,
    /// `V = i W`): its states at the points `points` (m from the joint, ascending, in `[0, l]`)
    /// and at the tip, normalised to a unit tip displacement, `U(l)^2 + W(l)^2 = 1`, its larger
    /// component positive. The frame is carried once, through every point
    /// ([`carry_through_points`]), and the mode is the null vector of the tip's
    /// conditions on it (the cross product of their two rows that span the most).
    ///
    /// `Err(NonFinite)` where a point is outside the link or out of order, or the tip does not
    /// move (no normalisation).
    pub fn mode_states<const P: usize>(
        &self,
        w: T,
        field: &BeamField<T>,
        points: &[T; P],
    ) -> Result<([State<T>; P], State<T>), Error> {
        let (carried, interiors) = carry_through_points(field, &self.real_clamped_base(), points)?;
        let tip = carried.tip;
        let null = super::linalg::null_vector(&self.free_tip(w, &tip));
        let at_tip = state_of(&tip, &null);
        let (u, v) = (at_tip[0], at_tip[2]);
        let norm = u.hypot(v);
        if !(norm > T::ZERO && norm.is_finite()) {
            return Err(Error::NonFinite { what: "a bending mode whose tip does not move" });
        }
        let larger = if u.abs() >= v.abs() { u } else { v };
        let scale = if larger < T::ZERO { -T::ONE / norm } else { T::ONE / norm };
        let weights = null.map(|x| x * scale);
        Ok((interiors.map(|interior| interior.state(&weights)), state_of(&tip, &weights)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::spectrum::bracketed_zero;
    use std::vec::Vec;
    use std::{format, println};

    /// A figure the documents quote (`tests/support/figures.rs` prints them alike for the other
    /// test binaries): `figure NAME VALUE` on stderr, read by `scripts/figures.py tests`.
    fn figure(name: &str, value: impl core::fmt::Display) {
        std::eprintln!("figure {name} {value}");
    }

    /// The paper's aluminium link with a square section: `I = A^2 / 12`.
    fn link(rate: f64, tip: Payload<f64>) -> Cantilever<f64> {
        let (e, rho, a, l) = (70e9, 2700.0, 1e-4, 1.0);
        Cantilever { ea: e * a, ei: e * a * a / 12.0, rho_a: rho * a, length: l, rate, tip }
    }

    /// The zeros of `f` in `(lo, hi)`, by sign changes on `steps` intervals, each refined.
    fn zeros(f: impl Fn(f64) -> f64, lo: f64, hi: f64, steps: usize) -> Vec<f64> {
        let mut out = Vec::new();
        let mut previous = (lo, f(lo));
        for i in 1..=steps {
            let w = lo + (hi - lo) * i as f64 / steps as f64;
            let next = (w, f(w));
            if previous.1.signum() != next.1.signum() {
                out.push(bracketed_zero(&f, previous, next, None, hi).unwrap());
            }
            previous = next;
        }
        out
    }

    fn spectrum(c: &Cantilever<f64>, hi: f64, steps: usize) -> Vec<f64> {
        let tension = c.tension().unwrap();
        zeros(|w| c.determinant(w, tension).unwrap().0, 1e-3, hi, steps)
    }

    /// The roots of `cos x cosh x = -1` (BENDING §5), the first five as printed there.
    const CANTILEVER: [f64; 5] = [1.875104069, 4.694091133, 7.854757438, 10.99554073, 14.13716839];

    #[test]
    fn a_cantilever_at_rest_has_the_closed_forms_bending_and_axial_frequencies() {
        let c = link(0.0, Payload::NONE);
        let bending = (c.ei / (c.rho_a * c.length.powi(4))).sqrt();
        let axial = core::f64::consts::FRAC_PI_2 * (c.ea / c.rho_a).sqrt() / c.length;
        // Below 1.1 times the first axial frequency (7998 rad/s): eight bending modes, it among them.
        let found = spectrum(&c, 1.1 * axial, 4000);
        // The roots of cos x cosh x + 1, refined from the five printed above and, past them,
        // from (2n - 1) pi / 2; as cos x + 1 / cosh x, a function of order one.
        let g = |x: f64| x.cos() + 1.0 / x.cosh();
        let guesses =
            CANTILEVER.into_iter().chain((6..=8).map(|n| (2 * n - 1) as f64 * core::f64::consts::FRAC_PI_2));
        let beta_l: Vec<f64> = guesses
            .map(|x| bracketed_zero(&g, (x - 0.1, g(x - 0.1)), (x + 0.1, g(x + 0.1)), None, 1.0).unwrap())
            .collect();
        for (refined, printed) in beta_l.iter().zip(CANTILEVER) {
            assert!((refined - printed).abs() < 1e-8, "{refined} against {printed}");
        }
        let mut expected: Vec<f64> = beta_l.iter().map(|x| x * x * bending).collect();
        expected.insert(7, axial);
        assert_eq!(found.len(), expected.len(), "{found:?}");
        let mut worst: f64 = 0.0;
        for (n, (w, e)) in found.iter().zip(&expected).enumerate() {
            let tolerance = 1e-13;
            println!("mode {n}: {w} rad/s, {:.1e} from the closed form", w / e - 1.0);
            assert!((w / e - 1.0).abs() < tolerance, "mode {n}: {w} against {e}");
            worst = worst.max((w / e - 1.0).abs());
        }
        assert!((found[0] - 51.7).abs() < 0.05, "{}", found[0]);
        // Counted: none missed, each isolated by the count and refined on the determinant.
        let counted: [f64; 9] = c.natural_frequencies().unwrap();
        for (n, (w, e)) in counted.iter().zip(&expected).enumerate() {
            assert!((w / e - 1.0).abs() < 1e-13, "mode {n}: {w} counted against {e}");
            worst = worst.max((w / e - 1.0).abs());
        }
        figure("beam.cantilever_at_rest.worst", format!("{worst:.1e}"));
        let tension = c.tension().unwrap();
        for (n, pair) in expected.windows(2).enumerate() {
            let between = 0.5 * (pair[0] + pair[1]);
            assert_eq!(c.count_below(between, tension).unwrap(), n + 1, "between modes {n} and {}", n + 1);
        }
    }

    /// The cantilever with a tip body at rest: from `V = a (cos - cosh) + b (sin - sinh)` of
    /// `beta s` (clamped), the 2x2 determinant of `E I V''(l) = J w^2 V'(l)` and
    /// `E I V'''(l) = -m w^2 V(l)` on `(a, b)` is, with `x = beta l`, `mu = m / (rho A l)` and
    /// `j = J / (rho A l^3)`, twice
    ///
    /// ```text
    /// 1 + cos x cosh x + mu x (cos x sinh x - sin x cosh x) - j x^3 (sin x cosh x + cos x sinh x)
    ///   + mu j x^4 (1 - cos x cosh x)
    /// ```
    ///
    /// (BENDING §5's boundary determinant once the base fixes two of its four coefficients;
    /// `cos x cosh x = -1` without the body). Divided by `cosh x` here, so that it is of order
    /// one and its zeros exact to rounding.
    fn tip_body_determinant(c: &Cantilever<f64>, w: f64) -> f64 {
        let x = (c.rho_a * w * w / c.ei).sqrt().sqrt() * c.length;
        let mu = c.tip.mass / (c.rho_a * c.length);
        let j = c.tip.inertia / (c.rho_a * c.length.powi(3));
        let (s, co, th, sech) = (x.sin(), x.cos(), x.tanh(), 1.0 / x.cosh());
        sech + co + mu * x * (co * th - s) - j * x.powi(3) * (s + co * th) + mu * j * x.powi(4) * (sech - co)
    }

    #[test]
    fn a_tip_body_at_rest_matches_its_boundary_determinant() {
        let mass = 0.27; // the link's own mass
        let mut worst: f64 = 0.0;
        for tip in [
            Payload { mass, inertia: 0.0 },
            Payload { mass, inertia: 0.02 },
            Payload { mass: 0.0, inertia: 0.01 },
        ] {
            let c = link(0.0, tip);
            let hi = 3000.0;
            let exact = zeros(|w| tip_body_determinant(&c, w), 1e-3, hi, 6000);
            let found = spectrum(&c, hi, 3000);
            assert!(exact.len() >= 3, "{exact:?}");
            assert_eq!(found.len(), exact.len(), "{tip:?}: {found:?} against {exact:?}");
            for (w, e) in found.iter().zip(&exact) {
                println!("{tip:?}: {w} rad/s, {:.1e} from the closed form", w / e - 1.0);
                assert!((w / e - 1.0).abs() < 1e-11, "{tip:?}: {w} against {e}");
                worst = worst.max((w / e - 1.0).abs());
            }
        }
        figure("beam.tip_body_at_rest.worst", format!("{worst:.1e}"));
    }

    #[test]
    fn the_steady_force_is_the_rotating_rods() {
        // N0(0) = E A (1/cos kl - 1) without a body: the closed form of MODEL §4.
        let c = link(3000.0, Payload::NONE);
        let k = (c.rho_a / c.ea).sqrt() * c.rate;
        let t = c.tension().unwrap();
        let exact = c.ea * (1.0 / (k * c.length).cos() - 1.0);
        assert!((t.at_base / exact - 1.0).abs() < 1e-14, "{} against {exact}", t.at_base);
        // Slow, with a body: the inextensible limit rho A Omega^2 l^2 / 2 + m Omega^2 l.
        let c = link(10.0, Payload { mass: 0.5, inertia: 0.0 });
        let limit = c.rho_a * 100.0 / 2.0 + 0.5 * 100.0;
        // (to the stretch's relative order (kl)^2 = 3.9e-6)
        assert!((c.tension().unwrap().at_base / limit - 1.0).abs() < 1e-5);
        // At the critical speed of the rod, pi c / (2 l): no steady state.
        let critical = core::f64::consts::FRAC_PI_2 * (c.ea / c.rho_a).sqrt() / c.length;
        match link(1.0001 * critical, Payload::NONE).tension() {
            Err(Error::PastCriticalSpeed { critical: found, .. }) => {
                assert!((found / critical - 1.0).abs() < 1e-12, "{found} against {critical}")
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn every_term_of_the_field_moves_the_first_frequency_turning_fast() {
        // eta = Omega sqrt(rho A l^4 / (E I)) = 12, where the finite elements hold it to 2e-7.
        let c = link(12.0 * 14.698_618_394_803_28, Payload::NONE);
        let tension = c.tension().unwrap();
        let first = |change: &dyn Fn(&mut BeamField<f64>)| {
            let f = |w: f64| {
                let mut field = c.field(w, tension);
                change(&mut field);
                c.determinant_of(w, &field).unwrap().0
            };
            zeros(f, 1.0, 200.0, 400).first().copied()
        };
        let full = first(&|_| {}).unwrap();
        let coriolis = first(&|f| (f.a_uv, f.a_vu) = (0.0, 0.0)).unwrap();
        // Without it the spin softening wins past the first frequency at rest (51.7 rad/s):
        // the mode diverges, no real frequency is left.
        let stiffening = first(&|f| f.tension = Tension::NONE);
        println!(
            "eta 12: w = {full}, without Coriolis {coriolis}, without the geometric stiffness {stiffening:?}"
        );
        assert!((coriolis / full - 1.0).abs() > 1e-4);
        assert_eq!(stiffening, None);
        figure("beam.without_coriolis.shift", format!("{:.1e}", (coriolis / full - 1.0).abs()));
    }

    #[test]
    fn the_count_agrees_with_the_determinant_under_compression() {
        // A link of 0.5 m at rest under a uniform compression of 60 % of its Euler load
        // (pi^2 E I / (4 l^2)): the count between each two zeros of the determinant is the
        // number below.
        let mut c = link(0.0, Payload::NONE);
        c.length = 0.5;
        let euler = core::f64::consts::PI.powi(2) * c.ei / (4.0 * c.length * c.length);
        let compressed =
            Tension { at_base: -0.6 * euler, slope_at_base: 0.0, wave_number_sq: 0.0, constant: 0.0 };
        let field = |w: f64| c.field(w, compressed);
        let found = zeros(|w| c.determinant_of(w, &field(w)).unwrap().0, 1.0, 20_000.0, 8000);
        assert!(found.len() >= 4, "{found:?}");
        for (n, pair) in found.windows(2).enumerate() {
            let between = 0.5 * (pair[0] + pair[1]);
            assert_eq!(
                c.count_of(between, &field(between)).unwrap(),
                n + 1,
                "between {} and {}",
                pair[0],
                pair[1]
            );
        }
        // The compression softens the first mode: below the free cantilever's.
        let free = zeros(|w| c.determinant_of(w, &c.field(w, Tension::NONE)).unwrap().0, 1.0, 20_000.0, 8000);
        assert!(found[0] < free[0], "{} against {}", found[0], free[0]);
    }

    /// At rest under the angular acceleration `a`: `E I v'''' = -rho A a s` with the tip body's
    /// force `P = -m_p a l` and moment `C = -J_p a` at the free end, in closed form,
    ///
    /// ```text
    /// E I v = -q (s^5/120 - l^2 s^3/12 + l^3 s^2/6) + P (l s^2/2 - s^3/6) + C s^2/2,   q = rho A a
    /// ```
    #[test]
    fn the_static_bending_at_rest_is_the_closed_form() {
        let mut worst: f64 = 0.0;
        for (tip, a) in [(Payload::NONE, 30.0), (Payload { mass: 0.4, inertia: 0.02 }, -12.5)] {
            let c = link(0.0, tip);
            let (l, ei) = (c.length, c.ei);
            let q = c.rho_a * a;
            let (p, m) = (-tip.mass * a * l, -tip.inertia * a);
            let bent = c.static_bending(0.0, [0.0, a], a, Tension::NONE).unwrap();
            let expected = |s: f64| {
                let (s2, s3, l2, l3) = (s * s, s * s * s, l * l, l * l * l);
                BendingState {
                    transverse_displacement: (-q * (s3 * s2 / 120.0 - l2 * s3 / 12.0 + l3 * s2 / 6.0)
                        + p * (l * s2 / 2.0 - s3 / 6.0)
                        + m * s2 / 2.0)
                        / ei,
                    slope: (-q * (s2 * s2 / 24.0 - l2 * s2 / 4.0 + l3 * s / 3.0)
                        + p * (l * s - s2 / 2.0)
                        + m * s)
                        / ei,
                    bending_moment: -q * (s3 / 6.0 - l2 * s / 2.0 + l3 / 3.0) + p * (l - s) + m,
                    shear_force: -q * (l2 - s2) / 2.0 + p,
                }
            };
            // Scales: the tip's displacement and slope, the root's moment and force.
            let root = expected(0.0);
            let tip_state = expected(l);
            let scales =
                [tip_state.transverse_displacement, tip_state.slope, root.bending_moment, root.shear_force]
                    .map(f64::abs);
            for s in [0.0, 0.1, 0.37, 0.5, 0.81, 1.0] {
                let (got, want) = (bent.at(s).unwrap(), expected(s));
                let pairs = [
                    (got.transverse_displacement, want.transverse_displacement),
                    (got.slope, want.slope),
                    (got.bending_moment, want.bending_moment),
                    (got.shear_force, want.shear_force),
                ];
                for (k, ((g, w), scale)) in pairs.into_iter().zip(scales).enumerate() {
                    let error = (g - w).abs() / scale;
                    assert!(error < 1e-13, "{tip:?} at {s}, entry {k}: {g} against {w}");
                    worst = worst.max(error);
                }
            }
            assert!((bent.root_moment() - root.bending_moment).abs() < 1e-13 * scales[2]);
            assert!((bent.root_shear() - root.shear_force).abs() < 1e-13 * scales[3]);
            assert!(bent.at(1.0 + 1e-9).is_err() && bent.at(-1e-9).is_err() && bent.at(f64::NAN).is_err());
        }
        figure("beam.static_bending_at_rest.worst", format!("{worst:.1e}"));
    }

    #[test]
    fn the_carried_state_is_bounded_by_the_method() {
        // At the seventh bending mode and turning: the bound stays within a few hundred roundings.
        let c = link(40.0, Payload { mass: 0.3, inertia: 0.01 });
        let tension = c.tension().unwrap();
        let (_, carried) = c.determinant(7000.0, tension).unwrap();
        assert!(carried.error <= 1e-13, "{}", carried.error);
    }

    #[test]
    fn extreme_input_is_refused_or_finite() {
        let extremes = [f64::NAN, f64::INFINITY, -1.0, 0.0, -0.0, 5e-324, 1e-300, 1e300, f64::MAX];
        let base = link(40.0, Payload { mass: 0.3, inertia: 0.01 });
        for (k, x) in extremes.into_iter().enumerate() {
            for field in 0..7 {
                let mut c = base;
                match field {
                    0 => c.ea = x,
                    1 => c.ei = x,
                    2 => c.rho_a = x,
                    3 => c.length = x,
                    4 => c.rate = x,
                    5 => c.tip.mass = x,
                    _ => c.tip.inertia = x,
                }
                let w = [1.0, x, 300.0][k % 3];
                if let Ok(t) = c.tension() {
                    for v in [t.at_base, t.wave_number_sq, t.constant] {
                        assert!(!v.is_nan() || x.is_nan(), "{c:?}: {t:?}");
                    }
                    if let Ok((d, carried)) = c.determinant(w, t) {
                        assert!(d.is_finite() && carried.error.is_finite(), "{c:?} at {w}: {d}");
                    }
                    let _ = c.count_below(w, t);
                }
                if let Ok(found) = c.natural_frequencies::<3>() {
                    assert!(found.iter().all(|w| w.is_finite() && *w >= 0.0), "{c:?}: {found:?}");
                }
            }
        }
    }
}
