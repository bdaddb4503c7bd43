//! Free vibrations of the frozen pose: the zeros of the undamped determinant in the complex `w`
//! plane (eigenvalues, natural frequencies, modes) and on the imaginary axis (growth rates).

use super::*;

/// The scale of the spectrum, `pi min(c_k) / sum(l_k)`, rad/s; from the wave numbers' slopes.
pub(super) fn spectral_scale<const N: usize, Ch: Coupled<N>>(co: &Coefficients<N>) -> Real {
    let total: Real = Ch::LENGTH.iter().sum();
    // z = c0 - (rho/E) (i w)^2: the slope -c2 is 1 / c^2.
    let slowest = co
        .wave_number
        .iter()
        .map(|p| float::sqrt(1.0 / (-p[2]).max(Real::MIN_POSITIVE)))
        .fold(Real::INFINITY, Real::min);
    super::super::consts::PI * slowest / total
}

/// Bound on `|Im w|` searched: twice the sum of the rates plus the square root of the sum of the
/// accelerations (plus a floor), rad/s.
pub(super) fn imaginary_bound<const N: usize>(pose: &Pose<N>, scale: Real) -> Real {
    let rates: Real = pose.rates.iter().map(|r| r.abs()).sum();
    let accelerations: Real = pose.accelerations.iter().map(|e| e.abs()).sum();
    2.0 * rates + 2.0 * float::sqrt(accelerations) + 1e-3 * scale
}

/// The least distance, as a fraction of the spectral scale, between the real axis and the
/// horizontal edges of the complex search.
pub(super) const EDGE_CLEARANCE: Real = 0.02;

/// The oscillatory free vibrations: every zero of the undamped determinant with
/// `delta <= Re w <= reach`, `|Im w| <= bound`, multiplicities repeated, into `out` sorted by
/// `Re w`; `reach` is sized so that between `wanted` and `out.len()` zeros are inside (doubled
/// until enough, bisected back where too many), so `out` holds all of them and thus the lowest.
/// Returns how many there are. (The imaginary axis, where the non-oscillatory modes lie, is left
/// to [`growth_rates`].)
pub(super) fn free_vibrations<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    wanted: usize,
    out: &mut [Complex<Real>],
) -> Result<usize, Error> {
    pose.check()?;
    let co = Ch::coefficients(pose);
    let scale = spectral_scale::<N, Ch>(&co);
    // Zeros near the real axis stay at least `bound` from the horizontal edges; the edges are
    // sampled four times per that distance, so no pair of zeros slips between two samples.
    let bound = imaginary_bound(pose, scale).max(EDGE_CLEARANCE * scale);
    let step = 0.25 * bound;
    let delta = AXIS_MARGIN * scale;
    let det = |w: Complex<Real>| determinant::<N, D, Ch>(&co, w);
    // Reach far enough along Re w for the wanted zeros (doubling); the odd factor keeps the
    // edge off the regularly spaced frequencies of uniform chains.
    let mut reach = scale * (wanted as Real + 1.5) * 1.073_1;
    let (mut too_few, mut too_many) = (delta, Real::INFINITY);
    for _ in 0..60 {
        let found = zeros_in(&det, (delta, reach), (-bound, bound), step, out)?;
        if found >= wanted && found <= out.len() {
            return Ok(found);
        }
        if found < wanted {
            too_few = reach;
        } else {
            too_many = reach;
        }
        reach = if too_many.is_finite() { 0.5 * (too_few + too_many) } else { 2.0 * reach };
    }
    Err(Error::NoConvergence)
}

/// Room for the zeros of one search: [`MAX_MODES`] and a margin for the zeros that a search
/// region holds beyond the wanted ones.
pub(super) const MAX_ZEROS: usize = MAX_MODES + 8;

pub use crate::results::SpectralMethod;

/// The lowest `wanted` oscillatory zeros `w` of the undamped determinant, ascending in `Re w`:
/// counted on the real axis at a conservative pose ([`Counting::frequencies`]), otherwise followed
/// from the conservative pose's and certified ([`followed_zeros`]), falling back to the search of
/// the complex plane where the certificate fails. `co` are the pose's coefficients.
pub(super) fn lowest_zeros<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
    wanted: usize,
) -> Result<([Complex<Real>; MAX_ZEROS], SpectralMethod), Error> {
    let mut zeros = [Complex::new(0.0, 0.0); MAX_ZEROS];
    if conservative(pose) {
        let mut roots = [Root { at: 0.0, slope: 0.0 }; MAX_ZEROS];
        let counted = roots.get_mut(..wanted).ok_or(Error::NoConvergence)?;
        Counting::new::<Ch>(co).frequencies::<D, Ch>(counted, |_| Accuracy::Bracket(FULL_PRECISION))?;
        for (z, root) in zeros.iter_mut().zip(counted.iter()) {
            *z = Complex::new(root.at, 0.0);
        }
        return Ok((zeros, SpectralMethod::Counted));
    }
    match followed_zeros::<N, D, Ch>(pose, co, wanted) {
        Some((zeros, steps)) => Ok((zeros, SpectralMethod::Followed(steps))),
        None => Ok((searched_zeros::<N, D, Ch>(pose, wanted)?, SpectralMethod::Searched)),
    }
}

/// The method [`eigenvalues`] takes at a pose for the lowest `M` (diagnostics of the tests).
#[doc(hidden)]
pub fn spectral_method<const N: usize, const D: usize, const M: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
) -> Result<SpectralMethod, Error> {
    if N == 1 {
        return Ok(SpectralMethod::Counted);
    }
    pose.check()?;
    let co = Ch::coefficients(pose);
    check_stable::<N, D, Ch>(pose, &co)?;
    Ok(lowest_zeros::<N, D, Ch>(pose, &co, M)?.1)
}

/// The lowest `wanted` oscillatory zeros by the search of the complex plane alone
/// ([`free_vibrations`]): the reference the tests hold the counting and following methods against.
pub(super) fn searched_zeros<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    wanted: usize,
) -> Result<[Complex<Real>; MAX_ZEROS], Error> {
    let mut zeros = [Complex::new(0.0, 0.0); MAX_ZEROS];
    let found = free_vibrations::<N, D, Ch>(pose, wanted, &mut zeros)?;
    if found < wanted {
        return Err(Error::NoConvergence);
    }
    Ok(zeros)
}

/// [`eigenvalues`] by the search of the complex plane alone, without counting or following:
/// the independent reference of the tests.
#[doc(hidden)]
pub fn eigenvalues_by_search<const N: usize, const D: usize, const M: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
) -> Result<[Complex<Real>; M], Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    pose.check()?;
    check_stable::<N, D, Ch>(pose, &Ch::coefficients(pose))?;
    let zeros = searched_zeros::<N, D, Ch>(pose, M)?;
    Ok(core::array::from_fn(|m| eigenvalue_of(zeros[m])))
}

/// The eigenvalue `lambda = i w` of a zero `w`.
pub(super) fn eigenvalue_of(w: Complex<Real>) -> Complex<Real> {
    Complex::new(-w.im, w.re)
}

/// The lowest `M` eigenvalues `lambda = i w` of the oscillatory free vibrations (`Im lambda > 0`,
/// ascending in `Im lambda`); `Re lambda > 0` is a growing mode.
pub fn eigenvalues<const N: usize, const D: usize, const M: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
) -> Result<[Complex<Real>; M], Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    if N == 1 {
        let w = rod::natural_frequencies::<N, M, Ch::FirstLink>(pose)?;
        return Ok(w.map(|w| Complex::new(0.0, w)));
    }
    pose.check()?;
    let co = Ch::coefficients(pose);
    check_stable::<N, D, Ch>(pose, &co)?;
    let (zeros, _) = lowest_zeros::<N, D, Ch>(pose, &co, M)?;
    Ok(core::array::from_fn(|m| eigenvalue_of(zeros[m])))
}

/// The lowest `M` natural frequencies (rad/s, ascending): the imaginary parts of the
/// eigenvalues `lambda = i w` of the oscillatory free vibrations.
pub fn natural_frequencies<const N: usize, const D: usize, const M: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
) -> Result<[Real; M], Error> {
    Ok(eigenvalues::<N, D, M, Ch>(pose)?.map(|l| l.im))
}

/// Growth rates (1/s, largest first) of the non-oscillatory free vibrations, the zeros
/// `w = -i sigma` of the determinant on the imaginary axis (where the undamped system is real),
/// with a zero rate for the rigid drift of a free base at rest (a double zero at `w = 0`).
/// Returns how many, each as often as its multiplicity.
///
/// A conservative pose whose count finds no mode at or below `NEAR_ZERO` of the spectral scale
/// (no drift, no divergence: the static stiffness positive definite) has none, without any
/// search: its gyroscopic terms do no work, so by Lagrange–Dirichlet every free vibration is
/// oscillatory. Every other pose counts its zeros by the argument principle in `lambda = i w`
/// (`rates_by_count`); where that count cannot be made, the sign scan of the imaginary axis
/// (`rates_by_scan`) answers.
pub fn growth_rates<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    out: &mut [Real],
) -> Result<usize, Error> {
    rates_of::<N, D, Ch>(pose, out, true)
}

/// [`growth_rates`] by the sign scan of the imaginary axis alone, without the count or the
/// Lagrange–Dirichlet shortcut: the reference the tests hold the count against.
#[doc(hidden)]
pub fn growth_rates_by_scan<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    out: &mut [Real],
) -> Result<usize, Error> {
    rates_of::<N, D, Ch>(pose, out, false)
}

/// [`growth_rates`], counted (`by_count`) or scanned.
fn rates_of<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    out: &mut [Real],
    by_count: bool,
) -> Result<usize, Error> {
    if N == 1 {
        return rod::growth_rates::<N, Ch::FirstLink>(pose, out);
    }
    pose.check()?;
    let co = Ch::coefficients(pose);
    if by_count && conservative(pose) && non_oscillatory_count::<N, Ch>(&co) == 0 {
        return Ok(0);
    }
    let drift = drifts_at_rest::<N, D, Ch>(&co);
    let mut rates = Rates { out, count: 0 };
    if drift {
        rates.push(0.0);
    }
    if !by_count || rates_by_count::<N, D, Ch>(pose, &co, &mut rates).is_none() {
        // Only the drift is kept of what a failed count had found.
        rates.count = usize::from(drift);
        rates_by_scan::<N, D, Ch>(pose, &co, &mut rates);
    }
    Ok(rates.sorted())
}

/// The growth rates found so far: at most `out.len()` kept, all counted.
struct Rates<'a> {
    out: &'a mut [Real],
    count: usize,
}

impl Rates<'_> {
    fn push(&mut self, rate: Real) {
        if let Some(slot) = self.out.get_mut(self.count) {
            *slot = rate;
        }
        self.count += 1;
    }
    /// The kept rates sorted largest first; how many there are.
    fn sorted(self) -> usize {
        let kept = self.count.min(self.out.len());
        if let Some(rates) = self.out.get_mut(..kept) {
            sort_by(rates, |a, b| a > b);
        }
        self.count
    }
}

/// The characteristic function of `lambda = i w` (real on the real axis: polynomials in
/// `i w = lambda` with real coefficients), whose real zeros `sigma > 0` are the growth rates.
fn in_lambda<const N: usize, const D: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
    lambda: Complex<Real>,
) -> Complex<Real> {
    characteristic::<N, D, Ch>(co, Complex::new(lambda.im, -lambda.re))
}

/// Whether `w = 0` is a zero of the determinant: only for the drift of a free base at rest.
fn drifts_at_rest<const N: usize, const D: usize, Ch: Coupled<N>>(co: &Coefficients<N>) -> bool {
    let probe = in_lambda::<N, D, Ch>(co, Complex::new(1e-3 * spectral_scale::<N, Ch>(co), 0.0)).re.abs();
    in_lambda::<N, D, Ch>(co, Complex::new(0.0, 0.0)).re.abs() <= ZERO_DRIFT * probe
}

/// The growth rates in `(GROWTH_FLOOR scale, bound]` by the argument principle: every zero of
/// the characteristic function in `lambda` inside the rectangle `[floor, 3/2 bound] x [-h, h]`
/// (`h` half the bound on `|Re lambda|`), counted along its edge and isolated by halving
/// ([`zeros_in`]); the real ones are the rates, the others (complex pairs `sigma +- i nu`,
/// oscillatory and slow) are left to the oscillatory spectrum. No zero is farther than the
/// bound from the imaginary axis of `w`, so the right edge keeps half the bound from every
/// zero. `None` where an edge cannot be kept clear of a zero (the caller scans instead).
fn rates_by_count<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
    rates: &mut Rates,
) -> Option<()> {
    let scale = spectral_scale::<N, Ch>(co);
    let bound = imaginary_bound(pose, scale);
    let height = 0.5 * bound;
    let f = |lambda: Complex<Real>| in_lambda::<N, D, Ch>(co, lambda);
    let mut zeros = [Complex::new(0.0, 0.0); MAX_ZEROS];
    let found =
        zeros_in(&f, (GROWTH_FLOOR * scale, 1.5 * bound), (-height, height), 0.25 * height, &mut zeros).ok()?;
    // More zeros than room: the rectangle holds a cluster this precision cannot tell apart.
    let found = zeros.get(..found)?;
    for z in found {
        // A real zero's Newton iterates stay real to rounding; a pair's members are apart.
        if z.im.abs() <= RESOLUTION * scale {
            rates.push(z.re);
        }
    }
    Some(())
}

/// The growth rates in `(GROWTH_FLOOR scale, bound]` by a sign scan of the characteristic
/// function on the imaginary axis in `SCAN` steps, each change refined by bisection: two zeros
/// closer than a step, and a double one, go unseen.
fn rates_by_scan<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
    rates: &mut Rates,
) {
    const SCAN: usize = 4000;
    let scale = spectral_scale::<N, Ch>(co);
    let bound = imaginary_bound(pose, scale);
    let det = |sigma: Real| in_lambda::<N, D, Ch>(co, Complex::new(sigma, 0.0)).re;
    let (mut lo, mut f_lo) = (GROWTH_FLOOR * scale, det(GROWTH_FLOOR * scale));
    for i in 1..=SCAN {
        let hi = bound * i as Real / SCAN as Real;
        if hi <= lo {
            continue;
        }
        let f_hi = det(hi);
        if f_lo.signum() != f_hi.signum() {
            rates.push(bisect_sign_change(det, lo, hi, f_lo));
        }
        lo = hi;
        f_lo = f_hi;
    }
}

/// The fields of the free vibration at the zero `w` of the undamped determinant, normalised
/// (largest tip value 1): one step of inverse iteration next to `w`, whose solution is the null
/// vector. Its error grows in proportion to the shift off `w` (measured: the f64 shapes of two
/// collinear links 2e-10 off the closed form at a shift of 1e-11 relative, 2e-13 at 1e-14; f32
/// shapes 5.7e-3 off f64 at 1e-5, 6.7e-5 at 1e-7), so the shift is a few units of rounding,
/// and larger only where the system is exactly singular in working precision there too. It is
/// real, so that the null vector of a real system (a pose at rest) stays real.
pub(super) fn mode_fields<const N: usize, const D: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
    w: Complex<Real>,
) -> Result<[LinkField; N], Error> {
    let scale = spectral_scale::<N, Ch>(co);
    for shift in MODE_SHIFTS {
        let at = w + Complex::new(shift * (Scalar::magnitude(w) + 1e-2 * scale), 0.0);
        let sys = assemble::<N, D, Ch>(co, at, false);
        if let Some(x) = linalg::solve_near_singular(sys.m, [Complex::new(1.0, 0.0); D]) {
            return Ok(normalise(Fields::from_solution(&sys, &x).links, &Ch::LENGTH));
        }
    }
    Err(Error::NoConvergence)
}

/// The lowest `M` free vibrations, eigenvalues and mode shapes, computed once ([`Modes`]).
pub fn modes<const N: usize, const D: usize, const M: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
) -> Result<Modes<N, M>, Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    if N == 1 {
        let found = rod::modes::<N, M, Ch::FirstLink>(pose)?;
        return Ok(Modes {
            eigenvalues: found.map(|(w, _)| Complex::new(0.0, w)),
            fields: found.map(|(_, f)| [f; N]),
            lengths: Ch::LENGTH,
            first_link: 0,
        });
    }
    pose.check()?;
    let co = Ch::coefficients(pose);
    check_stable::<N, D, Ch>(pose, &co)?;
    let (zeros, _) = lowest_zeros::<N, D, Ch>(pose, &co, M)?;
    let mut fields = [[LinkField::ZERO; N]; M];
    for (slot, &w) in fields.iter_mut().zip(&zeros) {
        *slot = mode_fields::<N, D, Ch>(&co, w)?;
    }
    Ok(Modes {
        eigenvalues: core::array::from_fn(|m| eigenvalue_of(zeros[m])),
        fields,
        lengths: Ch::LENGTH,
        first_link: 0,
    })
}

/// Mode `mode` (0 = lowest natural frequency) at a point: a one-shot [`Modes::shape`] (the
/// eigenvalue search runs on every call; compute [`modes`] once to draw a shape).
pub fn mode_shape<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    mode: usize,
    at: Point,
) -> Result<Complex<Real>, Error> {
    let (link, s) = at.check(&Ch::LENGTH)?;
    if N == 1 {
        return rod::mode_shape::<N, Ch::FirstLink>(pose, mode, s);
    }
    if mode >= MAX_MODES {
        return Err(Error::ModeOutOfRange { mode, max: MAX_MODES - 1 });
    }
    pose.check()?;
    let co = Ch::coefficients(pose);
    check_stable::<N, D, Ch>(pose, &co)?;
    let (zeros, _) = lowest_zeros::<N, D, Ch>(pose, &co, mode + 1)?;
    Ok(mode_fields::<N, D, Ch>(&co, zeros[mode])?[link].value(Ch::LENGTH[link], s))
}
