//! Solvers for one link seen as a rod rotating with its absolute rate (the decoupled model).
//!
//! The macro derives, from the link's axial equation of motion and boundary conditions, an
//! implementation of [`Rod`]: the wave number `z(w^2)`, the static load, and the boundary
//! functionals. The functions here turn those into receptance, spectra, modes and steady state
//! using the exact basis of [`super::basis`].

use super::basis::{SERIES_LIMIT, Scalar, cubic, end_values, particular};
use super::beam::{Cantilever, StaticBending, Tension};
use super::field::normalise;
use super::linalg::{det2, solve};
use super::spectrum::{Accuracy, Probe, first_past, nth_eigenvalue};
use crate::derived::Rod;
use crate::error::{OVERFLOW, check_frequency, finite};
use crate::real::c;
use crate::results::{BendingMode, LinkField, LinkSteadyState, Modes};
use crate::{Complex, Error, Link, MAX_MODES, Payload, Pose, Real};

/// Whether a boundary functional leaves the end's displacement free (a force condition, as at a
/// free base or the loaded tip) rather than prescribing it or tying it to the force: its
/// coefficient on the displacement is zero.
pub const fn end_is_free(functional_on_displacement: f64) -> bool {
    functional_on_displacement == 0.0
}

/// How an end is held, read off its boundary functional's coefficients on the end's displacement
/// and slope: the one place where a condition is interpreted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum End {
    /// By its displacement, `U = 0`.
    Pinned,
    /// By its force alone, `E A U' = 0` (or a given load).
    Free,
    /// By an axial spring at a base, `E A U'(0) = k U(0)`: `U'(0) = sigma U(0)` with
    /// `sigma = k / (E A)` > 0, 1/m.
    Spring(f64),
}

impl End {
    /// The base held by `b0 U(0) + b1 U'(0) = 0`.
    pub(crate) const fn base(b0: f64, b1: f64) -> End {
        if b1 == 0.0 {
            End::Pinned
        } else if end_is_free(b0) {
            End::Free
        } else {
            End::Spring(-b0 / b1)
        }
    }
}

/// What a link's scalar must hold: its derived constants, every one a normal number there
/// (`Err(NonFinite)` otherwise: the chain is solved in f64, or its units rescaled).
#[inline(always)]
pub(crate) fn check_scalar<T: Real>(magnitudes: [f64; 2]) -> Result<(), Error> {
    if T::holds(magnitudes) { Ok(()) } else { Err(Error::NonFinite { what: OUT_OF_RANGE }) }
}

/// What a chain whose constants leave the scalar's range reports when solved in it.
const OUT_OF_RANGE: &str =
    "a derived constant of the chain in this scalar (outside its range, f32's say: solve in f64)";

/// How the rod's ends are held: `(base, tip)`.
const fn ends<const N: usize, R: Rod<N>>() -> (End, End) {
    const {
        let [base, tip] = R::BOUNDARY;
        // Each condition holds its own end; the tip by its displacement or by its force alone
        // (the counts and the reductions here know no spring at the tip), a base also by a
        // stiffening spring.
        assert!(
            base[2] == 0.0 && base[3] == 0.0 && tip[0] == 0.0 && tip[1] == 0.0,
            "an end condition involves the other end"
        );
        assert!(base[0] != 0.0 || base[1] != 0.0, "an empty base condition");
        assert!(base[0] == 0.0 || base[1] == 0.0 || -base[0] / base[1] > 0.0, "a softening base spring");
        assert!((tip[2] == 0.0) != (tip[3] == 0.0), "a mixed tip condition");
    }
    let tip = if end_is_free(R::BOUNDARY[1][2]) { End::Free } else { End::Pinned };
    (End::base(R::BOUNDARY[0][0], R::BOUNDARY[0][1]), tip)
}

/// The rod's length in its scalar.
#[inline(always)]
fn length<const N: usize, T: Real, R: Rod<N>>() -> T {
    c(R::LINK.length)
}

/// The boundary system on the basis coefficients `(a, b)` of `U = a C + b S`.
///
/// `modulus` is `E*/E = 1 + i eta`: the derivative end values enter the conditions only through
/// the axial force `E A U'`, which the complex modulus scales. `body` is a payload's end
/// stiffness `m_p c_u` at the tip ([`tip_body`]): its inertia against the tip's displacement in
/// the tip's force condition.
#[inline]
fn boundary_rows<const N: usize, R: Rod<N>, S: Scalar>(
    z: S,
    tip: (S, S),
    modulus: S,
    body: S::Real,
) -> [[S; 2]; 2] {
    let mut ends = end_values(z, length::<N, S::Real, R>(), tip);
    for derivative in [1, 3] {
        ends[derivative] = ends[derivative].map(|v| v * modulus);
    }
    core::array::from_fn(|row| {
        core::array::from_fn(|col| {
            // The functionals are constants: the zero ones drop out at compile time.
            let condition = (0..4).fold(S::real(S::Real::ZERO), |acc, e| {
                let f = R::BOUNDARY[row][e];
                if f == 0.0 { acc } else { acc + ends[e][col] * S::Real::from_f64(f) }
            });
            if row == 1 && body != S::Real::ZERO { condition - ends[2][col] * body } else { condition }
        })
    })
}

/// A payload's terms in the tip's force condition at `w^2 = w_sq`, `[m_p c_u, m_p c_0]` (N/m and
/// N) of `E A U'(l) = F + m_p (c_u U(l) + c_0)` ([`Rod::payload_acceleration`]); zero without
/// one. Only a tip held by its force carries a body.
#[inline(always)]
fn tip_body<const N: usize, T: Real, R: Rod<N>>(pose: &Pose<N, T>, w_sq: T, payload: Payload<T>) -> [T; 2] {
    let mass = carried_mass::<N, T, R>(payload);
    if mass == T::ZERO {
        return [T::ZERO; 2];
    }
    R::payload_acceleration(pose, w_sq).map(|c| mass * c)
}

/// The mass of `payload` that the link's tip carries: all of it at a tip held by its force, none
/// at a pinned one.
#[inline(always)]
fn carried_mass<const N: usize, T: Real, R: Rod<N>>(payload: Payload<T>) -> T {
    if end_is_free(R::BOUNDARY[1][2]) { payload.mass } else { T::ZERO }
}

/// What the base condition alone fixes, read off its functional at compile time: a pinned base
/// (`U(0)` only) makes `a = 0`, a sliding one (`U'(0)` only) `b = 0`; `None` for a spring.
/// The 2x2 boundary system then reduces to one equation: the closed form the derivation implies.
const fn base_fixes<const N: usize, R: Rod<N>>() -> Option<usize> {
    match ends::<N, R>().0 {
        End::Pinned => Some(0),
        End::Free => Some(1),
        End::Spring(_) => None,
    }
}

/// `s` checked against the rod's length.
fn check_position<const N: usize, T: Real, R: Rod<N>>(s: f64) -> Result<T, Error> {
    Link(0).at(s).check(&[length::<N, T, R>()]).map(|(_, s)| s)
}

/// `U(s)` of the forced response to a unit tip force, in `S` (real when undamped), the tip
/// carrying the end stiffness `body` of a payload.
#[inline]
fn forced_response<const N: usize, R: Rod<N>, S: Scalar>(
    z: S,
    modulus: S,
    body: S::Real,
    s: S::Real,
) -> Option<S> {
    let l = length::<N, S::Real, R>();
    let tip = S::basis(z, l, l);
    let rows = boundary_rows::<N, R, S>(z, tip, modulus, body);
    let load = R::TIP_LOAD.map(|x| S::real(c(x)));
    let [a, b] = match base_fixes::<N, R>() {
        // The base's right side is 0 (no force at the base): the other coefficient follows from
        // the tip row alone; singular where that row's pivot vanishes against the row.
        Some(fixed) if R::TIP_LOAD[0] == 0.0 => {
            let free = 1 - fixed;
            let pivot = rows[1][free];
            let size = Scalar::magnitude(rows[1][0]) + Scalar::magnitude(rows[1][1]);
            let pivot_size = Scalar::magnitude(pivot);
            if pivot_size.is_nan() || pivot_size <= S::Real::SINGULAR_PIVOT * size {
                return None;
            }
            let mut x = [S::real(S::Real::ZERO); 2];
            x[free] = load[1] / pivot;
            x
        }
        _ => solve(rows, load)?,
    };
    let (c, sb) = if s == l { tip } else { S::basis(z, l, s) };
    Some(a * c + b * sb)
}

/// The eigenvalues in closed form, where the derivation makes them one (the base pinned or
/// sliding, the tip loaded by a force alone): `k_n l = (n + turns) pi`, `turns` 1/2 for a pinned
/// base (the fixed-free rod) and 0 for a sliding one (the free-free rod, `n = 0` its drift).
const fn closed_form_turns<const N: usize, R: Rod<N>>() -> Option<f64> {
    let tip = R::BOUNDARY[1];
    match base_fixes::<N, R>() {
        Some(fixed) if R::TIP_LOAD[0] == 0.0 && tip[2] == 0.0 && tip[3] != 0.0 => {
            Some(if fixed == 0 { 0.5 } else { 0.0 })
        }
        _ => None,
    }
}

/// The undamped tip receptance in closed form, where the derivation makes it one: the base
/// pinned or sliding (read off its functional), the tip loaded by a force alone and `z > 0`
/// clear of the series range. Solving the boundary system on the basis by hand,
///
/// ```text
/// pinned:  U(l) =  (F / t) tan(k l) / k      sliding:  U(l) = -(F / t) cot(k l) / k
/// ```
///
/// with `t` the tip functional's coefficient on `U'(l)` and `F` its load: `tan(kl)/(EAk)` and
/// `-cot(kl)/(EAk)` for the derived `t = E A`. `Some(None)` at a resonance, by the same test as
/// the general solve (the pivot against its row); `None` where the closed form does not apply.
#[inline]
fn tip_closed_form<const N: usize, T: Real, R: Rod<N>>(z: T) -> Option<Option<T>> {
    let pinned = closed_form_turns::<N, R>()? != 0.0;
    let l = length::<N, T, R>();
    if R::LINK.loss_factor != 0.0 || z * l * l < c(SERIES_LIMIT) {
        return None;
    }
    let k = z.sqrt();
    let kl = k * l;
    let t = kl.tan();
    let gain: T = c(R::TIP_LOAD[1] / R::BOUNDARY[1][3]);
    // The pivot against its row: C against |z l S| + |C| / l (pinned), z l S against the same
    // (sliding), both divided by |C| / l: 1 against |kl tan(kl)| + 1, or the reverse.
    let slope = (kl * t).abs();
    let singular = T::SINGULAR_PIVOT * (slope + T::ONE);
    let resonant = if pinned { T::ONE <= singular } else { slope <= singular };
    Some((!resonant && t.is_finite()).then(|| if pinned { gain * t / k } else { -gain / (t * k) }))
}

/// Axial displacement at `s` per unit harmonic axial tip force at `w`, m/N (a bending link's:
/// the along-along entry of its [`point_receptance_matrix`]).
///
/// With the complex modulus `E (1 + i eta)`, `z = rho (w^2 + Omega^2) / E*`; an undamped link
/// (`eta = 0`, known at compile time) is solved in real arithmetic. `payload` is the body at the
/// link's tip ([`Payload::NONE`] but for a chain's last link).
pub fn point_receptance<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    w: T,
    s: f64,
    payload: Payload<T>,
) -> Result<Complex<T>, Error> {
    if R::FLEXURAL_RIGIDITY > 0.0 {
        return Ok(point_receptance_matrix::<N, T, R>(pose, w, s, payload)?[0][0]);
    }
    check_scalar::<T>(R::MAGNITUDES)?;
    let s = check_position::<N, T, R>(s)?;
    response::<N, T, R>(pose, w, s, payload)
}

/// [`point_receptance`] at a checked position.
#[inline(always)]
fn response<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    w: T,
    s: T,
    payload: Payload<T>,
) -> Result<Complex<T>, Error> {
    pose.check()?;
    let w = check_frequency(w)?;
    check_stable::<N, T, R>(pose, payload)?;
    let z = finite(R::wave_number_sq(pose, w * w), OVERFLOW)?;
    let [body, _] = tip_body::<N, T, R>(pose, w * w, payload);
    if s == length::<N, T, R>()
        && body == T::ZERO
        && let Some(u) = tip_closed_form::<N, T, R>(z)
    {
        return u.map(|u| Complex::new(u, T::ZERO)).ok_or_else(|| Error::at_resonance(w));
    }
    let u = if R::LINK.loss_factor == 0.0 {
        forced_response::<N, R, T>(z, T::ONE, body, s).map(|u| Complex::new(u, T::ZERO))
    } else {
        let modulus = Complex::new(T::ONE, c(R::LINK.loss_factor));
        forced_response::<N, R, Complex<T>>(Complex::new(z, T::ZERO) / modulus, modulus, body, s)
    };
    u.ok_or_else(|| Error::at_resonance(w))
}

/// Tip displacement per unit harmonic axial tip force at `w` (dynamic flexibility), m/N.
///
/// Inlined into the caller with the whole path above it (the generated method and the chain's
/// `N = 1` routing): a call would cost more than the closed form's arithmetic (the spills
/// around `tan`, the `Result` in memory).
#[inline(always)]
pub fn receptance<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    w: T,
    payload: Payload<T>,
) -> Result<Complex<T>, Error> {
    if R::FLEXURAL_RIGIDITY > 0.0 {
        return Ok(bending_receptance::<N, T, R>(pose, w, None, payload)?[0][0]);
    }
    check_scalar::<T>(R::MAGNITUDES)?;
    response::<N, T, R>(pose, w, length::<N, T, R>(), payload)
}

/// The tip receptance matrix at `w`, m/N: the tip's displacement along and across the link per
/// unit harmonic force along and across it, `[[along/along, along/across], [across/along,
/// across/across]]`. A bending link's is [`bending_receptance`]; a link rigid in bending does not
/// move across, and its matrix is its [`receptance`] alone, `[[alpha, 0], [0, 0]]`.
pub fn receptance_matrix<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    w: T,
    payload: Payload<T>,
) -> Result<[[Complex<T>; 2]; 2], Error> {
    if R::FLEXURAL_RIGIDITY > 0.0 {
        return bending_receptance::<N, T, R>(pose, w, None, payload);
    }
    Ok(along_only(receptance::<N, T, R>(pose, w, payload)?))
}

/// The receptance matrix of a link rigid in bending: its axial receptance `alpha` alone,
/// `[[alpha, 0], [0, 0]]` (it does not move across).
fn along_only<T: Real>(alpha: Complex<T>) -> [[Complex<T>; 2]; 2] {
    let zero = Complex::new(T::ZERO, T::ZERO);
    [[alpha, zero], [zero, zero]]
}

/// `#{eigenvalues lambda_n < lambda}` by Wittrick-Williams: the clamped-clamped eigenvalues below
/// `lambda` plus the negative eigenvalues of the dynamic stiffness on the ends left free by the
/// boundary functionals, `K = E A / (l S(l)) [[C(l), -1], [-1, C(l)]]` on `(U(0), U(l))`.
///
/// The inertia of `K` is read from signs that are exact in floating point: with one end free the
/// diagonal entry `C / S`; with both free the eigenvalues `(C - 1) / S = -2 sin^2(kl/2) / S` and
/// `(C + 1) / S = 2 cos^2(kl/2) / S` (the forms `C -+ 1` would cancel near `kl = m pi`). A `k l`
/// beyond any count (past every critical speed) saturates. A payload adds its end stiffness
/// `-m_p c_u` to the tip's entry (a lumped mass: no clamped eigenvalue of its own).
fn count_below<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    lambda: T,
    payload: Payload<T>,
) -> usize {
    let z = R::wave_number_sq(pose, lambda);
    let l = length::<N, T, R>();
    if z <= T::ZERO {
        // cosh / sinh: K is positive semi-definite and no clamped eigenvalue lies below.
        return 0;
    }
    let kl = z.sqrt() * l;
    let clamped = (kl / T::PI).floor().to_usize();
    let (s, c) = kl.sin_cos();
    if s == T::ZERO {
        return clamped; // exactly at a clamped eigenvalue: measure zero, K undefined
    }
    let (base, tip) = ends::<N, R>();
    let body = tip_body::<N, T, R>(pose, lambda, payload)[0] / crate::real::c::<T>(R::LINK.axial_stiffness);
    clamped.saturating_add(end_stiffness_negatives(z.sqrt(), kl, (s, c), base, tip, body))
}

/// The negative eigenvalues of a rod's dynamic stiffness on its ends' displacements that are not
/// pinned, over `E A`: `(k / sin kl) [[cos kl, -1], [-1, cos kl]]` (base, tip), a base spring
/// adding `sigma` to the base's entry and a tip body its end stiffness `-tau` (over `E A`, 1/m) to
/// the tip's. With the clamped rod's eigenvalues below `k^2`, `floor(k l / pi)`, they count the
/// held rod's (Wittrick–Williams). `(s, c)` are `sin kl`, `cos kl`, `s != 0`.
pub(crate) fn end_stiffness_negatives<T: Real>(
    k: T,
    kl: T,
    (s, c): (T, T),
    base: End,
    tip: End,
    tau: T,
) -> usize {
    // The sign of `x / s`, the entries' common factor.
    let negative = |x: T| usize::from(x != T::ZERO && (x < T::ZERO) != (s < T::ZERO));
    // `[[k c + sigma s, -k], [-k, k c - tau s]] / s` with both ends free: its determinant (times
    // `s^2`) `s (k c (sigma - tau) - s (k^2 + sigma tau))`, negative where its eigenvalues have
    // opposite signs; else both have the sign of the trace over `s`.
    let both_free = |sigma: T| {
        let det = s * (k * c * (sigma - tau) - s * (k * k + sigma * tau));
        let trace = T::TWO * k * c + (sigma - tau) * s;
        if det < T::ZERO {
            1
        } else if det == T::ZERO {
            negative(trace)
        } else {
            2 * negative(trace)
        }
    };
    match (base, tip) {
        (End::Pinned, End::Pinned) => 0,
        (End::Free, End::Pinned) => negative(c),
        (End::Pinned, End::Free) => negative(k * c - tau * s),
        (End::Spring(sigma), End::Pinned) => negative(k * c + T::from_f64(sigma) * s),
        (End::Free, End::Free) if tau != T::ZERO => both_free(T::ZERO),
        (End::Free, End::Free) => {
            // The eigenvalues `(C - 1) / S = -2 sin^2(kl/2) / S` and `(C + 1) / S = 2 cos^2(kl/2) / S`
            // (the forms `C -+ 1` would cancel near `kl = m pi`).
            let (sh, ch) = (T::HALF * kl).sin_cos();
            negative(-sh * sh) + negative(ch * ch)
        }
        (End::Spring(sigma), End::Free) => both_free(T::from_f64(sigma)),
        // A spring holds a base only.
        (_, End::Spring(_)) => 0,
    }
}

/// The `n`-th eigenvalue `lambda = w^2` of the undamped link (0-based, ascending from the most
/// negative), searched from `lo`.
fn eigenvalue<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    n: usize,
    lo: T,
    payload: Payload<T>,
) -> Result<T, Error> {
    let scale = reference_eigenvalue::<N, T, R>();
    if let Some(turns) = closed_form_turns::<N, R>()
        && carried_mass::<N, T, R>(payload) == T::ZERO
    {
        // `z` is linear in `lambda = w^2` (rho (w^2 + Omega^2) / E): its slope from a difference
        // over the spectrum's scale, where the rate's part cannot cancel it away.
        let z0 = R::wave_number_sq(pose, T::ZERO);
        let slope = (R::wave_number_sq(pose, scale) - z0) / scale;
        let k = (T::from_usize(n) + c(turns)) * T::PI / length::<N, T, R>();
        return Ok((k * k - z0) / slope);
    }
    let probe = |lam| Probe::count(lam, count_below::<N, T, R>(pose, lam, payload));
    let l = length::<N, T, R>();
    let isolated = nth_eigenvalue(
        probe,
        |lam| {
            let z = R::wave_number_sq(pose, lam);
            let [body, _] = tip_body::<N, T, R>(pose, lam, payload);
            det2(boundary_rows::<N, R, T>(z, T::basis(z, l, l), T::ONE, body))
        },
        n,
        (probe(lo), None),
        scale,
        Accuracy::full(),
    )?;
    Ok(isolated.root.at)
}

/// `(pi c / l)^2`: the scale of the spectrum.
fn reference_eigenvalue<const N: usize, T: Real, R: Rod<N>>() -> T {
    let w = T::PI * c(R::LINK.wave_speed / R::LINK.length);
    w * w
}

/// How many eigenvalues are non-oscillatory (`lambda <= NEUTRAL_EIGENVALUE` times the scale).
fn non_oscillatory<const N: usize, T: Real, R: Rod<N>>(pose: &Pose<N, T>, payload: Payload<T>) -> usize {
    count_below::<N, T, R>(pose, T::NEUTRAL_EIGENVALUE * reference_eigenvalue::<N, T, R>(), payload)
}

/// How many elastic modes diverge at the frozen pose, or are so close to it that the spectrum
/// counts them non-oscillatory: the eigenvalues up to `NEUTRAL_EIGENVALUE` of the scale, less
/// the rigid drift of a rod free at both ends (`lambda = -Omega^2`, or 0 at rest: not an elastic
/// mode).
fn diverging<const N: usize, T: Real, R: Rod<N>>(pose: &Pose<N, T>, payload: Payload<T>) -> usize {
    let neutral = non_oscillatory::<N, T, R>(pose, payload);
    neutral.saturating_sub(usize::from(ends::<N, R>() == (End::Free, End::Free)))
}

/// `Err(PastCriticalSpeed)` where an elastic mode diverges: the one stability test of the rod
/// solvers.
pub(crate) fn check_stable<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<(), Error> {
    // Below `(k l)^2 = clear_of_divergence` at `w = 0` no mode diverges: no trigonometry on the
    // poses a machine runs at.
    let l = length::<N, T, R>();
    let kl_sq = R::wave_number_sq(pose, T::ZERO) * l * l;
    if kl_sq < clear_of_divergence::<N, T, R>(pose, payload, kl_sq) * (T::ONE - T::SCREEN_MARGIN)
        || diverging::<N, T, R>(pose, payload) == 0
    {
        return Ok(());
    }
    Err(past_critical::<N, T, R>(pose, payload)?)
}

/// A `(k l)^2 = x^2` of the static field equation below which no mode of the rod diverges
/// (`kl_sq` the pose's). Bounds below a root of `x tan x = a` come from
/// `x tan x < pi^2 x^2 / (pi^2 - 4 x^2)` below `pi/2` (Becker–Stark): the root lies above
/// `a pi^2 / (pi^2 + 4 a)`.
///
/// - Ends held by displacement or force: `(pi/2)^2`, the fixed-free rod's first divergence,
///   the lowest of them.
/// - A base spring diverges first, at `k l tan(k l) = sigma l`.
/// - A pinned base and a payload's end stiffness `tau = m_p c_u / (E A)` at the tip diverge at
///   `k l tan(k l) = k^2 l / tau = 1 / r`, `r = tau l / (k l)^2` (the payload's mass over the
///   link's, `m_p / (rho A l)`, for a link turning about its joint): `pi^2 / (r pi^2 + 4)`.
/// - Any other end with a payload: 0 (the count decides).
fn clear_of_divergence<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
    kl_sq: T,
) -> T {
    let quarter_turn = T::HALF * T::PI;
    let pi_sq = T::PI * T::PI;
    let [body, _] = tip_body::<N, T, R>(pose, T::ZERO, payload);
    let carries = body != T::ZERO;
    match ends::<N, R>().0 {
        End::Spring(sigma) if !carries => {
            let x = c::<T>(sigma) * length::<N, T, R>();
            x * pi_sq / (pi_sq + T::from_f64(4.0) * x)
        }
        End::Pinned | End::Free if !carries => quarter_turn * quarter_turn,
        End::Pinned if kl_sq > T::ZERO => {
            let r = body / c::<T>(R::LINK.axial_stiffness) * length::<N, T, R>() / kl_sq;
            let bound = pi_sq / (r * pi_sq + T::from_f64(4.0));
            if bound.is_finite() { bound } else { T::ZERO }
        }
        _ => T::ZERO,
    }
}

/// The refusal of a pose past the critical speed: the link's rate and the speed itself.
fn past_critical<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<Error, Error> {
    Ok(Error::PastCriticalSpeed {
        rate: R::absolute_rate(pose).abs().to_f64(),
        acceleration: 0.0,
        critical: divergence_speed::<N, T, R>(&pose.angles, payload)?.to_f64(),
    })
}

/// The rigid rotation rate at which the first elastic mode diverges, from the derived wave
/// number: bracketed by doubling, then bisected on the count to the last bit.
fn divergence_speed<const N: usize, T: Real, R: Rod<N>>(
    angles: &[T; N],
    payload: Payload<T>,
) -> Result<T, Error> {
    let past = |rate: T| diverging::<N, T, R>(&Pose::rigid_of(*angles, rate), payload) > 0;
    first_past(past, T::ZERO, T::PI * c(R::LINK.wave_speed / R::LINK.length))
}

/// The rigid rotation rate at the given joint angles at which the rod's first elastic mode
/// diverges, rad/s (`pi c / (2 l)` pinned, `pi c / l` free at both ends): past it every solver
/// but `growth_rates` refuses the pose. (A rod free at its base also drifts along its guide at
/// any nonzero rate: a rigid mode, which `growth_rates` reports and `steady_state` refuses.)
pub fn critical_speed<const N: usize, T: Real, R: Rod<N>>(
    angles: &[T; N],
    payload: Payload<T>,
) -> Result<T, Error> {
    check_scalar::<T>(R::MAGNITUDES)?;
    for &a in angles {
        finite(a, "angles")?;
    }
    divergence_speed::<N, T, R>(angles, payload)
}

/// The lowest `M` natural frequencies (rad/s, ascending) of the undamped link: for a bending
/// link axial and bending together, of its derived field ([`bending_frequencies`]).
pub fn natural_frequencies<const N: usize, const M: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<[T; M], Error> {
    if R::FLEXURAL_RIGIDITY > 0.0 {
        return bending_frequencies::<N, M, T, R>(pose, payload);
    }
    Ok(modes_with::<N, M, T, R, false>(pose, payload)?.map(|(w, _)| w))
}

/// `Err(BendingNotModelled)` for a bending link: the solvers that do not model its bending yet.
#[inline(always)]
fn refuse_bending<const N: usize, R: Rod<N>>(solver: &'static str) -> Result<(), Error> {
    if R::FLEXURAL_RIGIDITY > 0.0 { Err(Error::BendingNotModelled { solver }) } else { Ok(()) }
}

/// The natural frequencies of a bending link turning at its absolute rate, clamped at its joint
/// with a free tip (the rotating cantilever, [`super::beam::Cantilever`]), of the field as
/// derived ([`Rod::bending_field`]) and the steady force of its derived static load.
fn bending_frequencies<const N: usize, const M: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<[T; M], Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    let link = Conservative::of::<N, R>(pose, "the natural frequencies", payload)?;
    link.cantilever.frequencies_of(|w| link.at(w))
}

/// Mode `mode` (0 = the lowest natural frequency) of a bending link turning at a constant rate,
/// clamped at its joint with a free tip (the rotating cantilever, of the field as derived): its
/// frequency, found as [`natural_frequencies`] finds it, with the field there for its shape and
/// its energy shares ([`BendingMode`]). `Err(RigidInBending)` for a link without `I` (its modes
/// are axial: [`mode_shape`]).
pub fn bending_mode<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    mode: usize,
    payload: Payload<T>,
) -> Result<BendingMode<T>, Error> {
    if R::FLEXURAL_RIGIDITY <= 0.0 {
        return Err(Error::RigidInBending);
    }
    let link = Conservative::of::<N, R>(pose, "the modes", payload)?;
    let [frequency] = link.cantilever.frequencies_from(|w| link.at(w), mode)?;
    Ok(BendingMode { frequency, cantilever: link.cantilever, field: link.at(frequency) })
}

/// A bending link's cantilever with its derived field, undamped, for the solvers that take the
/// link as a conservative gyroscopic system (its spectrum, its growth rates).
struct Conservative<T> {
    cantilever: Cantilever<T>,
    tension: Tension<T>,
    /// `[a_uu, a_uv, a_vu, a_vv]` as derived ([`Rod::bending_field`]).
    coefficients: [[T; 3]; 4],
}

impl<T: Real> Conservative<T> {
    /// The link's, its pose and stability checked.
    ///
    /// Undamped at a constant rate the field is real on `(U, W)`, `V = i W`: `a_uu` and `a_vv`
    /// are even in `i w` and the couplings odd, `a_uv (i W) = -c1 w W`. An angular acceleration
    /// adds an even part to the couplings (the Euler force, circulatory):
    /// `Err(ChangingRate)` naming `solver`.
    fn of<const N: usize, R: Rod<N>>(
        pose: &Pose<N, T>,
        solver: &'static str,
        payload: Payload<T>,
    ) -> Result<Self, Error> {
        check_scalar::<T>(R::MAGNITUDES)?;
        pose.check()?;
        check_stable::<N, T, R>(pose, payload)?;
        let coefficients = R::bending_field(pose);
        let [a_uu, a_uv, a_vu, a_vv] = coefficients;
        if a_uv[0] != T::ZERO || a_vu[0] != T::ZERO || a_uu[1] != T::ZERO || a_vv[1] != T::ZERO {
            return Err(Error::ChangingRate { solver });
        }
        let (cantilever, tension) = cantilever::<N, T, R>(pose, payload)?;
        Ok(Conservative { cantilever, tension, coefficients })
    }

    /// The field at the real frequency `w`, on `(U, W)`.
    fn at(&self, w: T) -> super::beam::BeamField<T> {
        let [a_uu, a_uv, a_vu, a_vv] = self.coefficients;
        super::beam::BeamField {
            ea: self.cantilever.ea,
            ei: self.cantilever.ei,
            length: self.cantilever.length,
            a_uu: a_uu[0] - a_uu[2] * w * w,
            a_uv: -a_uv[1] * w,
            a_vu: a_vu[1] * w,
            a_vv: a_vv[0] - a_vv[2] * w * w,
            tension: self.tension,
            modulus: T::ONE,
        }
    }
}

/// The receptance matrix of a bending link at `w` at the point `at` (m from its joint; the tip
/// when `None`): its displacement there along and across it per unit harmonic force along and
/// across it at the tip (the tip's along-along entry is the link's `receptance`), of its field as
/// derived, damped by its loss factor: the link turning at its absolute rate, clamped at its
/// joint, free at its tip ([`super::beam::Cantilever::tip_receptance`],
/// [`super::beam::Cantilever::point_receptance`]).
pub fn bending_receptance<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    w: T,
    at: Option<T>,
    payload: Payload<T>,
) -> Result<[[Complex<T>; 2]; 2], Error> {
    let (w, cantilever, field) = forced::<N, T, R>(pose, w, payload)?;
    match at {
        Some(s) => cantilever.point_receptance(w, &field, s),
        None => cantilever.tip_receptance(w, &field),
    }
}

/// What a bending link's forced responses solve: the frequency (checked), the link's
/// cantilever and its field as derived there, damped by its loss factor.
type Forced<T> = (T, Cantilever<T>, super::beam::BeamField<Complex<T>>);

/// The [`Forced`] problem of a bending link at `w`.
fn forced<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    w: T,
    payload: Payload<T>,
) -> Result<Forced<T>, Error> {
    check_scalar::<T>(R::MAGNITUDES)?;
    pose.check()?;
    let w = check_frequency(w)?;
    check_stable::<N, T, R>(pose, payload)?;
    let (cantilever, tension) = cantilever::<N, T, R>(pose, payload)?;
    let iw = Complex::new(T::ZERO, w);
    let at_w = |p: [T; 3]| Complex::new(p[0], T::ZERO) + iw * p[1] + iw * iw * p[2];
    let [a_uu, a_uv, a_vu, a_vv] = R::bending_field(pose).map(at_w);
    let field = super::beam::BeamField {
        ea: cantilever.ea,
        ei: cantilever.ei,
        length: cantilever.length,
        a_uu,
        a_uv,
        a_vu,
        a_vv,
        tension,
        modulus: Complex::new(T::ONE, c(R::LINK.loss_factor)),
    };
    Ok((w, cantilever, field))
}

/// The joint transmissibility at `w`: the tip's displacement along and across the link (in the
/// frame turning at its steady rate) per unit harmonic angle of its joint, m/rad, damped by its
/// loss factor, the link clamped at its joint. A bending link's is its field's as derived
/// ([`super::beam::Cantilever::transmissibility`]); a link rigid in bending turns rigidly
/// across, `l` per radian, and along it the turn's Euler and Coriolis forces drive its axial
/// field ([`rigid_transmissibility`]).
pub fn transmissibility<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    w: T,
    payload: Payload<T>,
) -> Result<[Complex<T>; 2], Error> {
    if R::FLEXURAL_RIGIDITY <= 0.0 {
        return rigid_transmissibility::<N, T, R>(pose, w, payload);
    }
    let (w, cantilever, field) = forced::<N, T, R>(pose, w, payload)?;
    cantilever.transmissibility(w, &field)
}

/// [`transmissibility`] of a link rigid in bending. Turned by `psi e^{i w t}` about its joint, its
/// point `s` accelerates along it by `p(i w) s psi` ([`Rod::joint_rotation`]: `-(dOmega/dt + 2
/// Omega i w) s`), so that, with `z = rho (w^2 + Omega^2) / E*`,
///
/// ```text
/// U'' + z U = q s,   q = p (rho / E*) = p / (c^2 (1 + i eta)),
/// E* A U'(l) = m_p (c_u U(l) - p l)        (a payload's inertia in the turn)
/// ```
///
/// solved as `U = a C + b S + q E(s)` (`E` the entire particular solution of `U'' + z U = s`) with
/// the link's boundary rows; across, the tip turns with the link, `l`. `Err(AtResonance)` at a
/// natural frequency of the link.
fn rigid_transmissibility<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    w: T,
    payload: Payload<T>,
) -> Result<[Complex<T>; 2], Error> {
    check_scalar::<T>(R::MAGNITUDES)?;
    pose.check()?;
    let w = check_frequency(w)?;
    check_stable::<N, T, R>(pose, payload)?;
    let l = length::<N, T, R>();
    let iw = Complex::new(T::ZERO, w);
    let [c0, c1, c2] = R::joint_rotation(pose);
    let p = Complex::new(c0, T::ZERO) + iw * c1 + iw * iw * c2;
    let modulus = Complex::new(T::ONE, c(R::LINK.loss_factor));
    let speed: T = c(R::LINK.wave_speed);
    let z = finite(R::wave_number_sq(pose, w * w), OVERFLOW)?;
    let z = Complex::new(z, T::ZERO) / modulus;
    let q = p / (modulus * (speed * speed));
    let [body, _] = tip_body::<N, T, R>(pose, w * w, payload);
    let carried = carried_mass::<N, T, R>(payload);
    let tip = Complex::<T>::basis(z, l, l);
    let rows = boundary_rows::<N, R, Complex<T>>(z, tip, modulus, body);
    // The particular part's end values, `q [E(0), E'(0), E(l), E'(l)] = q [0, 0, E(l), D(l)]`, its
    // derivatives through the complex modulus as the rows take them.
    let (d_l, _) = particular(z, l, tip);
    let (e_l, _) = cubic(z, l, l, tip.1, d_l);
    let ends = [Complex::new(T::ZERO, T::ZERO), Complex::new(T::ZERO, T::ZERO), q * e_l, q * d_l * modulus];
    let rhs: [Complex<T>; 2] = core::array::from_fn(|row| {
        let particular =
            (0..4).fold(Complex::new(T::ZERO, T::ZERO), |acc, e| acc + ends[e] * c::<T>(R::BOUNDARY[row][e]));
        if row == 1 { -particular + ends[2] * body - p * (carried * l) } else { -particular }
    });
    let [a, b] = solve(rows, rhs).ok_or_else(|| Error::at_resonance(w))?;
    let along = a * tip.0 + b * tip.1 + q * e_l;
    if !(along.re.is_finite() && along.im.is_finite()) {
        return Err(Error::NonFinite { what: OVERFLOW });
    }
    Ok([along, Complex::new(l, T::ZERO)])
}

/// The point receptance matrix at `s` (m from the joint) at `w`, m/N: the displacement there
/// along and across the link per unit harmonic force along and across it at the tip, laid out
/// as [`receptance_matrix`]'s. A link rigid in bending does not move across: `[[alpha(s), 0],
/// [0, 0]]`, `alpha(s)` its [`point_receptance`].
pub fn point_receptance_matrix<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    w: T,
    s: f64,
    payload: Payload<T>,
) -> Result<[[Complex<T>; 2]; 2], Error> {
    if R::FLEXURAL_RIGIDITY > 0.0 {
        return bending_receptance::<N, T, R>(pose, w, Some(check_position::<N, T, R>(s)?), payload);
    }
    Ok(along_only(point_receptance::<N, T, R>(pose, w, s, payload)?))
}

/// A bending link as the decoupled model has it, the rotating cantilever clamped at its joint,
/// its tip free or carrying `payload`, with the steady force of its derived static load and of
/// the payload's derived pull.
fn cantilever<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<(Cantilever<T>, Tension<T>), Error> {
    let link = R::LINK.to::<T>();
    let (ea, length) = (link.axial_stiffness, link.length);
    let (z, g) = (R::wave_number_sq(pose, T::ZERO), R::static_load(pose));
    let body = tip_body::<N, T, R>(pose, T::ZERO, payload);
    let tension =
        Tension::of_loaded_tip(ea, z, g, length, body).ok_or(Error::NonFinite { what: OVERFLOW })?;
    let cantilever = Cantilever {
        ea,
        ei: c(R::FLEXURAL_RIGIDITY),
        rho_a: ea / (link.wave_speed * link.wave_speed),
        length,
        rate: R::absolute_rate(pose),
        tip: payload,
    };
    Ok((cantilever, tension))
}

/// The growth rates `sqrt(-lambda)` (1/s, largest first) of the non-oscillatory modes: the free
/// base's drift (rate `Omega`, zero at rest) and, past the critical speed, the diverging modes.
/// Returns how many there are, written to the start of `out` (`Err(TooManyRates)` where `out`
/// holds fewer).
pub fn growth_rates<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    out: &mut [T],
    payload: Payload<T>,
) -> Result<usize, Error> {
    if R::FLEXURAL_RIGIDITY > 0.0 {
        return bending_growth_rates::<N, T, R>(pose, payload);
    }
    check_scalar::<T>(R::MAGNITUDES)?;
    pose.check()?;
    let total = non_oscillatory::<N, T, R>(pose, payload);
    if total > out.len() {
        return Err(Error::TooManyRates { rates: total, room: out.len() });
    }
    let mut lo = -reference_eigenvalue::<N, T, R>();
    for (m, slot) in out.iter_mut().take(total).enumerate() {
        let lam = eigenvalue::<N, T, R>(pose, m, lo, payload)?;
        *slot = (-lam).max(T::ZERO).sqrt();
        lo = lam;
    }
    Ok(total)
}

/// A bending link's growth rates (none, or a refusal): below its critical speed (past it the
/// steady state the link vibrates about does not exist, `PastCriticalSpeed`) and at constant
/// rates the link is a conservative gyroscopic system, which has a non-oscillatory mode only
/// where its static stiffness is not positive definite, that is where the count of frequencies
/// below `w = 0` (its negative eigenvalues, [`super::beam::count_below`]) is not zero. The
/// count certifies the `Ok(0)`; a pose whose count is not zero, or whose rates change (the
/// Euler force is circulatory), is refused.
fn bending_growth_rates<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<usize, Error> {
    let link = Conservative::of::<N, R>(pose, "the growth rates", payload)?;
    match link.cantilever.count_of(T::ZERO, &link.at(T::ZERO))? {
        0 => Ok(0),
        _ => Err(Error::BendingNotModelled {
            solver: "the growth rates of a bending link whose static stiffness is not positive",
        }),
    }
}

/// Mode `mode` (0 = lowest natural frequency), searched from `lo` on: its eigenvalue
/// `lambda = w^2` and, where `FIELD`, its field, normalised to `U(l) = 1` (which is `max |U|`
/// for a rod without a payload).
fn mode<const N: usize, T: Real, R: Rod<N>, const FIELD: bool>(
    pose: &Pose<N, T>,
    first: usize,
    mode: usize,
    lo: T,
    payload: Payload<T>,
) -> Result<(T, LinkField<T>), Error> {
    let lam = eigenvalue::<N, T, R>(pose, first + mode, lo, payload)?;
    if !FIELD {
        return Ok((lam, LinkField::ZERO));
    }
    let z = R::wave_number_sq(pose, lam);
    let l = length::<N, T, R>();
    let tip = T::basis(z, l, l);
    let [body, _] = tip_body::<N, T, R>(pose, lam, payload);
    let [r0, r1] = boundary_rows::<N, R, T>(z, tip, T::ONE, body);
    // Null vector of the singular 2x2 system from its better-conditioned row.
    let (a, b) = if r0[0].hypot(r0[1]) >= r1[0].hypot(r1[1]) { (r0[1], -r0[0]) } else { (r1[1], -r1[0]) };
    let re = |x: T| Complex::new(x, T::ZERO);
    let field = LinkField { z: re(z), a: re(a), b: re(b), load: re(T::ZERO) };
    let [field] = normalise([field], &[l]);
    Ok((lam, field))
}

/// The lowest `M` modes of the link (frequencies and, where `FIELDS`, shapes), computed once.
fn modes_with<const N: usize, const M: usize, T: Real, R: Rod<N>, const FIELDS: bool>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<[(T, LinkField<T>); M], Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    check_scalar::<T>(R::MAGNITUDES)?;
    pose.check()?;
    check_stable::<N, T, R>(pose, payload)?;
    let first = non_oscillatory::<N, T, R>(pose, payload);
    let mut out = [(T::ZERO, LinkField::ZERO); M];
    let mut lo = -reference_eigenvalue::<N, T, R>();
    for (m, slot) in out.iter_mut().enumerate() {
        let (lam, field) = mode::<N, T, R, FIELDS>(pose, first, m, lo, payload)?;
        *slot = (lam.max(T::ZERO).sqrt(), field);
        lo = lam;
    }
    Ok(out)
}

/// The lowest `M` modes of the link (frequencies and shapes), computed once.
pub(crate) fn modes<const N: usize, const M: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<[(T, LinkField<T>); M], Error> {
    refuse_bending::<N, R>("the modes")?;
    modes_with::<N, M, T, R, true>(pose, payload)
}

/// The lowest `M` modes of the link (the chain's link `link`), computed once, as a [`Modes`] of
/// that one link.
pub fn link_modes<const N: usize, const M: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    link: Link,
    payload: Payload<T>,
) -> Result<Modes<1, M, T>, Error> {
    let found = modes::<N, M, T, R>(pose, payload)?;
    Ok(Modes {
        eigenvalues: found.map(|(w, _)| Complex::new(T::ZERO, w)),
        fields: found.map(|(_, f)| [f]),
        lengths: [length::<N, T, R>()],
        first_link: link.index_in(R::CHAIN)?,
        chain: R::CHAIN,
    })
}

/// Mode `mode` (0 = lowest natural frequency) at `s`, normalised to `U(l) = 1` (`max |U|`
/// without a payload): one eigenvalue search (microseconds), then one basis evaluation.
pub fn mode_shape<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    mode_index: usize,
    s: f64,
    payload: Payload<T>,
) -> Result<Complex<T>, Error> {
    refuse_bending::<N, R>("the mode shapes")?;
    check_scalar::<T>(R::MAGNITUDES)?;
    pose.check()?;
    let s = check_position::<N, T, R>(s)?;
    if mode_index >= MAX_MODES {
        return Err(Error::ModeOutOfRange { mode: mode_index, max: MAX_MODES - 1 });
    }
    check_stable::<N, T, R>(pose, payload)?;
    let first = non_oscillatory::<N, T, R>(pose, payload);
    let lo = -reference_eigenvalue::<N, T, R>();
    let (_, field) = mode::<N, T, R, true>(pose, first, mode_index, lo, payload)?;
    Ok(field.value(length::<N, T, R>(), s))
}

/// The static deformation under the centrifugal load `u'' + z(0) u = -g s` with the link's
/// boundary conditions and no tip force: `u = a C + b S - g E(s)` with the entire particular
/// solution `E`, exact down to `Omega = 0`, a payload's pull `m_p c_0` and end stiffness
/// `m_p c_u` at the tip ([`Rod::payload_acceleration`] at `w = 0`); for a bending link also its
/// static bending ([`static_bending`]).
pub fn steady_state<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<LinkSteadyState<T>, Error> {
    check_scalar::<T>(R::MAGNITUDES)?;
    pose.check()?;
    let z = R::wave_number_sq(pose, T::ZERO);
    let g = R::static_load(pose);
    let l = length::<N, T, R>();
    if ends::<N, R>() == (End::Free, End::Free) && (z != T::ZERO || g != T::ZERO) {
        return Err(Error::FreeBaseDrift { link: 0, rate: R::absolute_rate(pose).to_f64() });
    }
    check_stable::<N, T, R>(pose, payload)?;
    let bending = if R::FLEXURAL_RIGIDITY > 0.0 {
        Some(super::beam::LinkBending::Alone(static_bending::<N, T, R>(pose, payload)?))
    } else {
        None
    };
    let state = |a: T, b: T| LinkSteadyState {
        z,
        a,
        b,
        uniform: T::ZERO,
        linear: -g,
        bending,
        link: const { &R::LINK },
    };
    // End values of the particular part -g E(s): E(0) = E'(0) = 0, E'(l) = D(l).
    let tip = T::basis(z, l, l);
    let (d_l, _) = particular(z, l, tip);
    let [body, pull] = tip_body::<N, T, R>(pose, T::ZERO, payload);
    // A pinned or sliding base and a free tip: the tip row alone, u'(l) = 0, in closed form.
    if let Some(turns) = closed_form_turns::<N, R>()
        && body == T::ZERO
        && pull == T::ZERO
    {
        let (a, b) = if turns != 0.0 {
            (T::ZERO, g * d_l * l / tip.0) // b C(l) / l - g D(l) = 0
        } else if g == T::ZERO {
            (T::ZERO, T::ZERO)
        } else {
            (-g * d_l / (z * l * tip.1), T::ZERO) // -a z l S(l) - g D(l) = 0
        };
        if !(a.is_finite() && b.is_finite()) {
            return Err(past_critical::<N, T, R>(pose, payload)?);
        }
        return Ok(state(a, b));
    }
    let (e_l, _) = cubic(z, l, l, tip.1, d_l);
    let particular_ends = [T::ZERO, T::ZERO, -g * e_l, -g * d_l];
    // The rows on `(a, b)` equal each condition's right side less its particular part: the tip's
    // is `E A u'(l) - m_p c_u u(l) = m_p c_0`.
    let mut rhs =
        R::BOUNDARY.map(|row| -(0..4).fold(T::ZERO, |acc, e| acc + c::<T>(row[e]) * particular_ends[e]));
    rhs[1] += pull + body * particular_ends[2];
    let (a, b) = if rhs == [T::ZERO; 2] {
        (T::ZERO, T::ZERO)
    } else {
        match solve(boundary_rows::<N, R, T>(z, tip, T::ONE, body), rhs) {
            Some([a, b]) if a.is_finite() && b.is_finite() => (a, b),
            // Singular only at the critical speed itself (the count is 0 just below it).
            _ => return Err(past_critical::<N, T, R>(pose, payload)?),
        }
    };
    Ok(state(a, b))
}

/// A bending link's static bending in the pose (BENDING §3, stage 2): the cantilever under its
/// rigid motion's acceleration across it ([`Rod::transverse_acceleration`]), softened by its
/// derived spin softening (`a_vv` at `w = 0`) and stiffened by the steady axial force.
fn static_bending<const N: usize, T: Real, R: Rod<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<StaticBending<T>, Error> {
    let (cantilever, tension) = cantilever::<N, T, R>(pose, payload)?;
    let softening = R::bending_field(pose)[3][0];
    // The frame's angular acceleration, which a payload's rotary inertia resists: the rate of
    // the link's own rigid acceleration across it, `c1` of `c0 + c1 s` (`dOmega/dt` for a link
    // turning about its joint).
    let load = R::transverse_acceleration(pose);
    cantilever.static_bending(softening, load, load[1], tension)
}
