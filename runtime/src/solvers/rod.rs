//! Solvers for one link seen as a rod rotating with its absolute rate (the decoupled model).
//!
//! The macro derives, from the link's axial equation of motion and boundary conditions, an
//! implementation of [`Rod`]: the wave number `z(w^2)`, the static load, and the boundary
//! functionals. The functions here turn those into receptance, spectra, modes and steady state
//! using the exact basis of [`super::basis`].

use super::consts::PI;

use super::Real;
use super::basis::{SERIES_LIMIT, Scalar, cubic, end_values, float, particular};
use super::linalg::{SINGULAR_PIVOT, det2, solve};
use super::modes::normalise;
use super::precision::SCREEN_MARGIN;
use super::spectrum::{Accuracy, FULL_PRECISION, Probe, first_past, nth_eigenvalue};
use super::types::{LinkField, LinkSteadyState, Modes, Pose, Rod};
use crate::MAX_MODES;
use crate::error::{OVERFLOW, check_frequency, finite};
use crate::{Complex, Error, Link};

pub use super::precision::NEUTRAL_EIGENVALUE;

/// Whether a boundary functional leaves the end's displacement free (a force condition, as at a
/// free base or the loaded tip) rather than prescribing it: its coefficient on the displacement
/// is zero. The one place where how an end is held is interpreted.
pub const fn end_is_free(functional_on_displacement: Real) -> bool {
    functional_on_displacement == 0.0
}

/// Which ends of the rod are free to move: `(base, tip)`.
const fn free_ends<const N: usize, R: Rod<N>>() -> (bool, bool) {
    const {
        let [base, tip] = R::BOUNDARY;
        // Each condition holds its own end by its displacement or by its force alone: the
        // spectral count and the reductions here know no spring or mixed end, which a new kind
        // of end condition would have to teach them.
        assert!(
            base[2] == 0.0 && base[3] == 0.0 && tip[0] == 0.0 && tip[1] == 0.0,
            "an end condition involves the other end"
        );
        assert!((base[0] == 0.0) != (base[1] == 0.0), "a mixed base condition");
        assert!((tip[2] == 0.0) != (tip[3] == 0.0), "a mixed tip condition");
    }
    (end_is_free(R::BOUNDARY[0][0]), end_is_free(R::BOUNDARY[1][2]))
}

/// The boundary system on the basis coefficients `(a, b)` of `U = a C + b S`.
///
/// `modulus` is `E*/E = 1 + i eta`: the derivative end values enter the conditions only through
/// the axial force `E A U'`, which the complex modulus scales.
#[inline]
fn boundary_rows<const N: usize, R: Rod<N>, T: Scalar>(z: T, tip: (T, T), modulus: T) -> [[T; 2]; 2] {
    let mut ends = end_values(z, R::LENGTH, tip);
    for derivative in [1, 3] {
        ends[derivative] = ends[derivative].map(|v| v * modulus);
    }
    core::array::from_fn(|row| {
        core::array::from_fn(|col| {
            // The functionals are constants: the zero ones drop out at compile time.
            (0..4).fold(T::real(0.0), |acc, e| {
                if R::BOUNDARY[row][e] == 0.0 { acc } else { acc + ends[e][col] * R::BOUNDARY[row][e] }
            })
        })
    })
}

/// What the base condition alone fixes, read off its functional at compile time: a pinned base
/// (`U(0)` only) makes `a = 0`, a sliding one (`U'(0)` only) `b = 0`; `None` for a mixed one.
/// The 2x2 boundary system then reduces to one equation: the closed form the derivation implies.
const fn base_fixes<const N: usize, R: Rod<N>>() -> Option<usize> {
    let row = R::BOUNDARY[0];
    if row[2] != 0.0 || row[3] != 0.0 || (row[0] == 0.0) == (row[1] == 0.0) {
        None
    } else if row[1] == 0.0 {
        Some(0)
    } else {
        Some(1)
    }
}

/// `s` checked against the rod's length.
fn check_position<const N: usize, R: Rod<N>>(s: Real) -> Result<Real, Error> {
    Link(0).at(crate::Real::to_f64(s)).check(&[R::LENGTH]).map(|(_, s)| s)
}

/// `U(s)` of the forced response to a unit tip force, in `T` (real when undamped).
#[inline]
fn forced_response<const N: usize, R: Rod<N>, T>(z: T, modulus: T, s: Real) -> Option<T>
where
    T: Scalar,
{
    let l = R::LENGTH;
    let tip = T::basis(z, l, l);
    let rows = boundary_rows::<N, R, T>(z, tip, modulus);
    let load = R::TIP_LOAD.map(<T as Scalar>::real);
    let [a, b] = match base_fixes::<N, R>() {
        // The base's right side is 0 (no force at the base): the other coefficient follows from
        // the tip row alone; singular where that row's pivot vanishes against the row.
        Some(fixed) if R::TIP_LOAD[0] == 0.0 => {
            let free = 1 - fixed;
            let pivot = rows[1][free];
            let size = Scalar::magnitude(rows[1][0]) + Scalar::magnitude(rows[1][1]);
            let pivot_size = Scalar::magnitude(pivot);
            if pivot_size.is_nan() || pivot_size <= super::linalg::SINGULAR_PIVOT * size {
                return None;
            }
            let mut x = [<T as Scalar>::real(0.0); 2];
            x[free] = load[1] / pivot;
            x
        }
        _ => solve(rows, load)?,
    };
    let (c, sb) = if s == l { tip } else { T::basis(z, l, s) };
    Some(a * c + b * sb)
}

/// The eigenvalues in closed form, where the derivation makes them one (the base pinned or
/// sliding, the tip loaded by a force alone): `k_n l = (n + turns) pi`, `turns` 1/2 for a pinned
/// base (the fixed-free rod) and 0 for a sliding one (the free-free rod, `n = 0` its drift).
const fn closed_form_turns<const N: usize, R: Rod<N>>() -> Option<Real> {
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
fn tip_closed_form<const N: usize, R: Rod<N>>(z: Real) -> Option<Option<Real>> {
    let pinned = closed_form_turns::<N, R>()? != 0.0;
    let l = R::LENGTH;
    if R::LOSS_FACTOR != 0.0 || z * l * l < SERIES_LIMIT {
        return None;
    }
    let k = float::sqrt(z);
    let kl = k * l;
    let t = float::tan(kl);
    let gain = R::TIP_LOAD[1] / R::BOUNDARY[1][3];
    // The pivot against its row: C against |z l S| + |C| / l (pinned), z l S against the same
    // (sliding), both divided by |C| / l: 1 against |kl tan(kl)| + 1, or the reverse.
    let slope = (kl * t).abs();
    let resonant =
        if pinned { 1.0 <= SINGULAR_PIVOT * (slope + 1.0) } else { slope <= SINGULAR_PIVOT * (slope + 1.0) };
    Some((!resonant && t.is_finite()).then(|| if pinned { gain * t / k } else { -gain / (t * k) }))
}

/// Axial displacement at `s` per unit harmonic axial tip force at `w`, m/N.
///
/// With the complex modulus `E (1 + i eta)`, `z = rho (w^2 + Omega^2) / E*`; an undamped link
/// (`eta = 0`, known at compile time) is solved in real arithmetic.
pub fn point_receptance<const N: usize, R: Rod<N>>(
    pose: &Pose<N>,
    w: Real,
    s: Real,
) -> Result<Complex<Real>, Error> {
    let s = check_position::<N, R>(s)?;
    response::<N, R>(pose, w, s)
}

/// [`point_receptance`] at a checked position.
#[inline(always)]
fn response<const N: usize, R: Rod<N>>(pose: &Pose<N>, w: Real, s: Real) -> Result<Complex<Real>, Error> {
    pose.check()?;
    let w = check_frequency(w)?;
    check_stable::<N, R>(pose)?;
    let z = finite(R::wave_number_sq(pose, w * w), OVERFLOW)?;
    if s == R::LENGTH
        && let Some(u) = tip_closed_form::<N, R>(z)
    {
        return u.map(|u| Complex::new(u, 0.0)).ok_or(Error::AtResonance { w: crate::Real::to_f64(w) });
    }
    let u = if R::LOSS_FACTOR == 0.0 {
        forced_response::<N, R, Real>(z, 1.0, s).map(|u| Complex::new(u, 0.0))
    } else {
        let modulus = Complex::new(1.0, R::LOSS_FACTOR);
        forced_response::<N, R, Complex<Real>>(Complex::new(z, 0.0) / modulus, modulus, s)
    };
    u.ok_or(Error::AtResonance { w: crate::Real::to_f64(w) })
}

/// Tip displacement per unit harmonic axial tip force at `w` (dynamic flexibility), m/N.
///
/// Inlined into the caller with the whole path above it (the generated method, the scalar's
/// dispatch, the chain's `N = 1` routing): as a call it measured 1.25 times the bare closed form
/// (the call, the spills around `tan`, the `Result` in memory), inlined 1.02 times.
#[inline(always)]
pub fn receptance<const N: usize, R: Rod<N>>(pose: &Pose<N>, w: Real) -> Result<Complex<Real>, Error> {
    response::<N, R>(pose, w, R::LENGTH)
}

/// `#{eigenvalues lambda_n < lambda}` by Wittrick-Williams: the clamped-clamped eigenvalues below
/// `lambda` plus the negative eigenvalues of the dynamic stiffness on the ends left free by the
/// boundary functionals, `K = E A / (l S(l)) [[C(l), -1], [-1, C(l)]]` on `(U(0), U(l))`.
///
/// The inertia of `K` is read from signs that are exact in floating point: with one end free the
/// diagonal entry `C / S`; with both free the eigenvalues `(C - 1) / S = -2 sin^2(kl/2) / S` and
/// `(C + 1) / S = 2 cos^2(kl/2) / S` (the forms `C -+ 1` would cancel near `kl = m pi`).
fn count_below<const N: usize, R: Rod<N>>(pose: &Pose<N>, lambda: Real) -> usize {
    let z = R::wave_number_sq(pose, lambda);
    let l = R::LENGTH;
    if z <= 0.0 {
        // cosh / sinh: K is positive semi-definite and no clamped eigenvalue lies below.
        return 0;
    }
    let kl = float::sqrt(z) * l;
    let clamped = float::floor(kl / PI) as usize;
    let (c, s) = (float::cos(kl), float::sin(kl));
    if s == 0.0 {
        return clamped; // exactly at a clamped eigenvalue: measure zero, K undefined
    }
    let negative = |x: Real| usize::from(x != 0.0 && (x < 0.0) != (s < 0.0));
    let stiffness_negatives = match free_ends::<N, R>() {
        (false, false) => 0,
        (true, false) | (false, true) => negative(c),
        (true, true) => {
            let (sh, ch) = (float::sin(0.5 * kl), float::cos(0.5 * kl));
            negative(-sh * sh) + negative(ch * ch)
        }
    };
    clamped + stiffness_negatives
}

/// The `n`-th eigenvalue `lambda = w^2` of the undamped link (0-based, ascending from the most
/// negative), searched from `lo`.
fn eigenvalue<const N: usize, R: Rod<N>>(pose: &Pose<N>, n: usize, lo: Real) -> Result<Real, Error> {
    let scale = reference_eigenvalue::<N, R>();
    if let Some(turns) = closed_form_turns::<N, R>() {
        // `z` is linear in `lambda = w^2` (rho (w^2 + Omega^2) / E): its slope from a difference
        // over the spectrum's scale, where the rate's part cannot cancel it away.
        let z0 = R::wave_number_sq(pose, 0.0);
        let slope = (R::wave_number_sq(pose, scale) - z0) / scale;
        let k = (n as Real + turns) * PI / R::LENGTH;
        return Ok((k * k - z0) / slope);
    }
    let probe = |lam| Probe::count(lam, count_below::<N, R>(pose, lam));
    let isolated = nth_eigenvalue(
        probe,
        |lam| {
            let z = R::wave_number_sq(pose, lam);
            det2(boundary_rows::<N, R, Real>(z, Real::basis(z, R::LENGTH, R::LENGTH), 1.0))
        },
        n,
        (probe(lo), None),
        scale,
        Accuracy::Bracket(FULL_PRECISION),
    )?;
    Ok(isolated.root.at)
}

/// `(pi c / l)^2`: the scale of the spectrum.
fn reference_eigenvalue<const N: usize, R: Rod<N>>() -> Real {
    let w = PI * R::WAVE_SPEED / R::LENGTH;
    w * w
}

/// How many eigenvalues are non-oscillatory (`lambda <= ` [`NEUTRAL_EIGENVALUE`] times the scale).
fn non_oscillatory<const N: usize, R: Rod<N>>(pose: &Pose<N>) -> usize {
    count_below::<N, R>(pose, NEUTRAL_EIGENVALUE * reference_eigenvalue::<N, R>())
}

/// How many elastic modes diverge at the frozen pose, or are so close to it that the spectrum
/// counts them non-oscillatory: the eigenvalues up to [`NEUTRAL_EIGENVALUE`] of the scale, less
/// the rigid drift of a rod free at both ends (`lambda = -Omega^2`, or 0 at rest: not an elastic
/// mode).
fn diverging<const N: usize, R: Rod<N>>(pose: &Pose<N>) -> usize {
    let neutral = non_oscillatory::<N, R>(pose);
    neutral.saturating_sub(usize::from(free_ends::<N, R>() == (true, true)))
}

/// `Err(PastCriticalSpeed)` where an elastic mode diverges: the one stability test of the rod
/// solvers.
pub(crate) fn check_stable<const N: usize, R: Rod<N>>(pose: &Pose<N>) -> Result<(), Error> {
    // Below `k l = pi / 2` at `w = 0` no end condition lets a mode diverge (the lowest is the
    // fixed-free rod's): no trigonometry on the poses a machine runs at.
    let kl_sq = R::wave_number_sq(pose, 0.0) * R::LENGTH * R::LENGTH;
    if kl_sq < 0.25 * PI * PI * (1.0 - SCREEN_MARGIN) || diverging::<N, R>(pose) == 0 {
        return Ok(());
    }
    Err(past_critical::<N, R>(pose)?)
}

/// The refusal of a pose past the critical speed: the link's rate and the speed itself.
fn past_critical<const N: usize, R: Rod<N>>(pose: &Pose<N>) -> Result<Error, Error> {
    Ok(Error::PastCriticalSpeed {
        rate: crate::Real::to_f64(R::absolute_rate(pose).abs()),
        critical: crate::Real::to_f64(divergence_speed::<N, R>(&pose.angles)?),
    })
}

/// The rigid rotation rate at which the first elastic mode diverges, from the derived wave
/// number: bracketed by doubling, then bisected on the count to the last bit.
fn divergence_speed<const N: usize, R: Rod<N>>(angles: &[Real; N]) -> Result<Real, Error> {
    let past = |rate: Real| diverging::<N, R>(&Pose::rigid_of(*angles, rate)) > 0;
    first_past(past, 0.0, PI * R::WAVE_SPEED / R::LENGTH)
}

/// The rigid rotation rate at the given joint angles at which the rod's first elastic mode
/// diverges, rad/s (`pi c / (2 l)` pinned, `pi c / l` free at both ends): past it every solver
/// but `growth_rates` refuses the pose. (A rod free at its base also drifts along its guide at
/// any nonzero rate: a rigid mode, which `growth_rates` reports and `steady_state` refuses.)
pub fn critical_speed<const N: usize, R: Rod<N>>(angles: &[Real; N]) -> Result<Real, Error> {
    for &a in angles {
        crate::error::finite(a, "angles")?;
    }
    divergence_speed::<N, R>(angles)
}

/// The lowest `M` natural frequencies (rad/s, ascending) of the undamped link.
pub fn natural_frequencies<const N: usize, const M: usize, R: Rod<N>>(
    pose: &Pose<N>,
) -> Result<[Real; M], Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    pose.check()?;
    check_stable::<N, R>(pose)?;
    let first = non_oscillatory::<N, R>(pose);
    let mut lo = -reference_eigenvalue::<N, R>();
    let mut out = [0.0; M];
    for (m, slot) in out.iter_mut().enumerate() {
        let lam = eigenvalue::<N, R>(pose, first + m, lo)?;
        *slot = float::sqrt(lam.max(0.0));
        lo = lam;
    }
    Ok(out)
}

/// The growth rates `sqrt(-lambda)` (1/s, largest first) of the non-oscillatory modes: the free
/// base's drift (rate `Omega`, zero at rest) and, past the critical speed, the diverging modes.
/// Returns how many there are; at most `out.len()` are written.
pub fn growth_rates<const N: usize, R: Rod<N>>(pose: &Pose<N>, out: &mut [Real]) -> Result<usize, Error> {
    pose.check()?;
    let total = non_oscillatory::<N, R>(pose);
    let mut lo = -reference_eigenvalue::<N, R>();
    for (m, slot) in out.iter_mut().take(total).enumerate() {
        let lam = eigenvalue::<N, R>(pose, m, lo)?;
        *slot = float::sqrt((-lam).max(0.0));
        lo = lam;
    }
    Ok(total)
}

/// Mode `mode` (0 = lowest natural frequency), searched from `lo` on: its eigenvalue
/// `lambda = w^2` and its field, normalised to `U(l) = 1` (which is `max |U|` for a rod).
fn mode<const N: usize, R: Rod<N>>(
    pose: &Pose<N>,
    mode: usize,
    lo: Real,
) -> Result<(Real, LinkField), Error> {
    let first = non_oscillatory::<N, R>(pose);
    let lam = eigenvalue::<N, R>(pose, first + mode, lo)?;
    let z = R::wave_number_sq(pose, lam);
    let l = R::LENGTH;
    let tip = Real::basis(z, l, l);
    let [r0, r1] = boundary_rows::<N, R, Real>(z, tip, 1.0);
    // Null vector of the singular 2x2 system from its better-conditioned row.
    let (a, b) = if float::hypot(r0[0], r0[1]) >= float::hypot(r1[0], r1[1]) {
        (r0[1], -r0[0])
    } else {
        (r1[1], -r1[0])
    };
    let c = |x: Real| Complex::new(x, 0.0);
    let field = LinkField { z: c(z), a: c(a), b: c(b), load: c(0.0) };
    // The one normalisation of every chain's modes: the (here only) tip value is 1.
    let [field] = normalise([field], &[l]);
    Ok((lam, field))
}

/// The lowest `M` modes of the link (frequencies and shapes), computed once.
pub(crate) fn modes<const N: usize, const M: usize, R: Rod<N>>(
    pose: &Pose<N>,
) -> Result<[(Real, LinkField); M], Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    pose.check()?;
    check_stable::<N, R>(pose)?;
    let mut out = [(0.0, LinkField::ZERO); M];
    let mut lo = -reference_eigenvalue::<N, R>();
    for (m, slot) in out.iter_mut().enumerate() {
        let (lam, field) = mode::<N, R>(pose, m, lo)?;
        *slot = (float::sqrt(lam.max(0.0)), field);
        lo = lam;
    }
    Ok(out)
}

/// The lowest `M` modes of the link (the chain's link `link`), computed once, as a [`Modes`] of
/// that one link.
pub fn link_modes<const N: usize, const M: usize, R: Rod<N>>(
    pose: &Pose<N>,
    link: Link,
) -> Result<Modes<1, M>, Error> {
    let found = modes::<N, M, R>(pose)?;
    Ok(Modes {
        eigenvalues: found.map(|(w, _)| Complex::new(0.0, w)),
        fields: found.map(|(_, f)| [f]),
        lengths: [R::LENGTH],
        first_link: link.0,
    })
}

/// Mode `mode` (0 = lowest natural frequency) at `s`, normalised to `U(l) = 1 = max |U|`: one
/// eigenvalue search (microseconds), then one basis evaluation.
pub fn mode_shape<const N: usize, R: Rod<N>>(
    pose: &Pose<N>,
    mode_index: usize,
    s: Real,
) -> Result<Complex<Real>, Error> {
    pose.check()?;
    let s = check_position::<N, R>(s)?;
    if mode_index >= MAX_MODES {
        return Err(Error::ModeOutOfRange { mode: mode_index, max: MAX_MODES - 1 });
    }
    check_stable::<N, R>(pose)?;
    let (_, field) = mode::<N, R>(pose, mode_index, -reference_eigenvalue::<N, R>())?;
    Ok(field.value(R::LENGTH, s))
}

/// The static deformation under the centrifugal load `u'' + z(0) u = -g s` with the link's
/// boundary conditions and no tip force: `u = a C + b S - g E(s)` with the entire particular
/// solution `E`, exact down to `Omega = 0`.
pub fn steady_state<const N: usize, R: Rod<N>>(pose: &Pose<N>) -> Result<LinkSteadyState, Error> {
    pose.check()?;
    let z = R::wave_number_sq(pose, 0.0);
    let g = R::static_load(pose);
    let l = R::LENGTH;
    if free_ends::<N, R>() == (true, true) && (z != 0.0 || g != 0.0) {
        return Err(Error::FreeBaseDrift { link: 0, rate: crate::Real::to_f64(R::absolute_rate(pose)) });
    }
    check_stable::<N, R>(pose)?;
    // End values of the particular part -g E(s): E(0) = E'(0) = 0, E'(l) = D(l).
    let tip = Real::basis(z, l, l);
    let (d_l, _) = particular(z, l, tip);
    // A pinned or sliding base and a free tip: the tip row alone, u'(l) = 0, in closed form.
    if let Some(turns) = closed_form_turns::<N, R>() {
        let (a, b) = if turns != 0.0 {
            (0.0, g * d_l * l / tip.0) // b C(l) / l - g D(l) = 0
        } else if g == 0.0 {
            (0.0, 0.0)
        } else {
            (-g * d_l / (z * l * tip.1), 0.0) // -a z l S(l) - g D(l) = 0
        };
        if !(a.is_finite() && b.is_finite()) {
            return Err(past_critical::<N, R>(pose)?);
        }
        return Ok(LinkSteadyState {
            z,
            a,
            b,
            uniform: 0.0,
            linear: -g,
            length: l,
            axial_stiffness: R::AXIAL_STIFFNESS,
        });
    }
    let (e_l, _) = cubic(z, l, l, tip.1, d_l);
    let particular_ends = [0.0, 0.0, -g * e_l, -g * d_l];
    let rhs = R::BOUNDARY.map(|row| -(0..4).map(|e| row[e] * particular_ends[e]).sum::<Real>());
    let (a, b) = if rhs == [0.0, 0.0] {
        (0.0, 0.0)
    } else {
        match solve(boundary_rows::<N, R, Real>(z, tip, 1.0), rhs) {
            Some([a, b]) => (a, b),
            // Singular only at the critical speed itself (the count is 0 just below it).
            None => return Err(past_critical::<N, R>(pose)?),
        }
    };
    Ok(LinkSteadyState { z, a, b, uniform: 0.0, linear: -g, length: l, axial_stiffness: R::AXIAL_STIFFNESS })
}
