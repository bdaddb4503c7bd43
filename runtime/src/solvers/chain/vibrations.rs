//! Free vibrations of the frozen pose: the zeros of the undamped determinant in the complex `w`
//! plane (eigenvalues, natural frequencies, modes) and on the imaginary axis (growth rates).

use super::*;

/// The least distance, as a fraction of the spectral scale, between the real axis and the
/// horizontal edges of the complex search.
const EDGE_CLEARANCE: f64 = 0.02;

/// A floor of the bound on `|Im w|`, as a fraction of the spectral scale (a pose at rest has
/// every zero on the real axis, which the search must still keep clear of its edges).
const BOUND_FLOOR: f64 = 1e-3;

/// The complex search samples its edges this many times per the distance its zeros keep from
/// them, so that no pair of zeros slips between two samples.
const SEARCH_SAMPLES: f64 = 4.0;

/// The complex search's first reach along `Re w`, in spectral scales: the wanted zeros and
/// [`REACH_MARGIN`] more (a uniform chain's frequencies are about a scale apart), times an odd
/// factor that keeps the edge off the regularly spaced frequencies of uniform chains.
const REACH_FACTOR: f64 = 1.073_1;

/// See [`REACH_FACTOR`].
const REACH_MARGIN: f64 = 1.5;

/// The paths from the system without gyroscopic terms to the pose's, in this many equal steps,
/// tried in turn (the growth rates' following, as the frequencies').
const FOLLOWING_STEPS: [usize; 3] = [1, 4, 16];

/// The half-height, as a fraction of the spectral scale, of the thin rectangle around the real
/// axis that certifies the real growth rates found when they are fewer than the static
/// stiffness's negative eigenvalues: below the lowest frequency of a chain turning rigidly (its
/// short left edge keeps clear of the imaginary axis's zeros).
const AXIS_BAND: f64 = 0.25;

/// That rectangle's sampling step as a fraction of its half-height: the real zeros keep that
/// distance from its long edges.
const AXIS_SAMPLING: f64 = 0.8;

/// How often the complex search resizes its reach before it gives up.
const REACH_ATTEMPTS: usize = 60;

/// The sign scan of the growth rates takes this many steps along the imaginary axis.
#[cfg(feature = "reference")]
const SCAN: usize = 4000;

/// Where the drift of a free base at rest is probed, as a fraction of the spectral scale: off
/// `w = 0` by far more than its rounding, well below the first frequency.
const DRIFT_PROBE: f64 = 1e-3;

/// The count of the growth rates reaches this many times the bound on their size, so that its
/// right edge keeps half the bound from every zero.
const RATES_REACH: f64 = 1.5;

/// The shifted point of the inverse iteration of a mode is off its eigenvalue by a multiple of
/// `|w|` plus this fraction of the spectral scale (a mode near `w = 0` still moves off it).
const SHIFT_FLOOR: f64 = 1e-2;

/// Bound on `|Im w|` searched: twice the sum of the rates plus the square root of the sum of the
/// accelerations (plus a floor), rad/s.
pub(super) fn imaginary_bound<const N: usize, T: Real>(pose: &Pose<N, T>, scale: T) -> T {
    let rates = pose.rates.iter().fold(T::ZERO, |sum, r| sum + r.abs());
    let accelerations = pose.accelerations.iter().fold(T::ZERO, |sum, e| sum + e.abs());
    T::TWO * rates + T::TWO * accelerations.sqrt() + c::<T>(BOUND_FLOOR) * scale
}

/// Room for the zeros of one search: [`MAX_MODES`] and a margin for the zeros that a search
/// region holds beyond the wanted ones.
pub(super) const MAX_ZEROS: usize = MAX_MODES + 8;

/// How the free vibrations of a pose were found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpectralMethod {
    /// Counted on the real axis (a conservative pose).
    Counted,
    /// Followed from the conservative pose in this many steps, and certified.
    Followed(usize),
    /// The certificate failed: searched in the complex plane.
    Searched,
}

impl<const N: usize, const D: usize, T: Real, Ch: Coupled<N>> Frozen<N, D, T, Ch> {
    /// The oscillatory free vibrations: every zero of the undamped determinant with
    /// `delta <= Re w <= reach`, `|Im w| <= bound`, multiplicities repeated, into `out` sorted by
    /// `Re w`; `reach` is sized so that between `wanted` and `out.len()` zeros are inside
    /// (doubled until enough, bisected back where too many), so `out` holds all of them and thus
    /// the lowest. Returns how many there are. (The imaginary axis, where the non-oscillatory
    /// modes lie, is left to the growth rates.)
    fn free_vibrations(&self, wanted: usize, out: &mut [Complex<T>]) -> Result<usize, Error> {
        let scale = self.scale;
        // Zeros near the real axis stay at least `bound` from the horizontal edges.
        let bound = imaginary_bound(&self.pose, scale).max(c::<T>(EDGE_CLEARANCE) * scale);
        let step = bound / c(SEARCH_SAMPLES);
        let delta = T::AXIS_MARGIN * scale;
        let det = |w: Complex<T>| determinant::<N, D, T, Ch>(&self.co, w);
        // Reach far enough along Re w for the wanted zeros (doubling).
        let mut reach = scale * (T::from_usize(wanted) + c(REACH_MARGIN)) * c(REACH_FACTOR);
        let (mut too_few, mut too_many) = (delta, T::INFINITY);
        for _ in 0..REACH_ATTEMPTS {
            let found = zeros_in(&det, (delta, reach), (-bound, bound), step, out)?;
            if found >= wanted && found <= out.len() {
                return Ok(found);
            }
            if found < wanted {
                too_few = reach;
            } else {
                too_many = reach;
            }
            reach = if too_many.is_finite() { T::HALF * (too_few + too_many) } else { T::TWO * reach };
        }
        Err(Error::NoConvergence)
    }

    /// The lowest `wanted` oscillatory zeros `w` of the undamped determinant, ascending in
    /// `Re w`: counted on the real axis at a conservative pose ([`Counting::frequencies`]),
    /// otherwise followed from the conservative pose's and certified
    /// ([`Frozen::followed_zeros`]), falling back to the search of the complex plane where the
    /// certificate fails.
    fn lowest_zeros(&self, wanted: usize) -> Result<([Complex<T>; MAX_ZEROS], SpectralMethod), Error> {
        let mut zeros = [Complex::new(T::ZERO, T::ZERO); MAX_ZEROS];
        if conservative(&self.pose) {
            let mut roots = [Root { at: T::ZERO, slope: T::ZERO }; MAX_ZEROS];
            let counted = roots.get_mut(..wanted).ok_or(Error::NoConvergence)?;
            Counting::new(self).frequencies(counted, |_| Accuracy::full())?;
            for (z, root) in zeros.iter_mut().zip(counted.iter()) {
                *z = Complex::new(root.at, T::ZERO);
            }
            return Ok((zeros, SpectralMethod::Counted));
        }
        match self.followed_zeros(wanted) {
            Some((zeros, steps)) => Ok((zeros, SpectralMethod::Followed(steps))),
            None => Ok((self.searched_zeros(wanted)?, SpectralMethod::Searched)),
        }
    }

    /// The lowest `wanted` oscillatory zeros by the search of the complex plane alone
    /// ([`Frozen::free_vibrations`]): the fallback, and the reference the tests hold the
    /// counting and following methods against.
    fn searched_zeros(&self, wanted: usize) -> Result<[Complex<T>; MAX_ZEROS], Error> {
        let mut zeros = [Complex::new(T::ZERO, T::ZERO); MAX_ZEROS];
        let found = self.free_vibrations(wanted, &mut zeros)?;
        if found < wanted {
            return Err(Error::NoConvergence);
        }
        Ok(zeros)
    }

    /// The fields of the free vibration at the zero `w` of the undamped determinant, normalised
    /// (largest tip value 1): one step of inverse iteration next to `w`, whose solution is the
    /// null vector. Its error grows in proportion to the shift off `w`, so the shift is a few
    /// units of rounding (`MODE_SHIFTS`), and larger only where the system is exactly singular
    /// in working precision there too. It is real, so that the null vector of a real system (a
    /// pose at rest) stays real.
    fn mode_fields(&self, w: Complex<T>) -> Result<[LinkField<T>; N], Error> {
        for shift in T::MODE_SHIFTS {
            let at =
                w + Complex::new(shift * (Scalar::magnitude(w) + c::<T>(SHIFT_FLOOR) * self.scale), T::ZERO);
            let sys = assemble::<N, D, T, Ch>(&self.co, at, false);
            if let Some(x) = linalg::solve_near_singular(sys.m, [Complex::new(T::ONE, T::ZERO); D]) {
                return Ok(normalise(Fields::from_solution(&sys, &x).links, &lengths::<N, T, Ch>()));
            }
        }
        Err(Error::NoConvergence)
    }

    /// The characteristic function of `lambda = i w` (real on the real axis: polynomials in
    /// `i w = lambda` with real coefficients), whose real zeros `sigma > 0` are the growth rates.
    fn in_lambda(&self, lambda: Complex<T>) -> Complex<T> {
        self.characteristic(Complex::new(lambda.im, -lambda.re))
    }

    /// Whether `w = 0` is a zero of the determinant: only for the drift of a free base at rest.
    fn drifts_at_rest(&self) -> bool {
        let probe = self.in_lambda(Complex::new(c::<T>(DRIFT_PROBE) * self.scale, T::ZERO)).re.abs();
        self.in_lambda(Complex::new(T::ZERO, T::ZERO)).re.abs() <= T::ZERO_DRIFT * probe
    }

    /// The growth rates in `(GROWTH_FLOOR scale, bound]` by the argument principle: every zero
    /// of the characteristic function in `lambda` inside the rectangle
    /// `[floor, RATES_REACH bound] x [-h, h]` (`h` half the bound on `|Re lambda|`), counted
    /// along its edge and isolated by halving ([`zeros_in`]); the real ones are the rates, the
    /// others (complex pairs `sigma +- i nu`, oscillatory and slow) are left to the oscillatory
    /// spectrum. No zero is farther than the bound from the imaginary axis of `w`, so the right
    /// edge keeps half the bound from every zero. `None` where an edge cannot be kept clear of a
    /// zero (the caller scans instead).
    fn rates_by_count(&self, rates: &mut Rates<'_, T>) -> Option<()> {
        let scale = self.scale;
        let bound = imaginary_bound(&self.pose, scale);
        let height = T::HALF * bound;
        let f = |lambda: Complex<T>| self.in_lambda(lambda);
        let mut zeros = [Complex::new(T::ZERO, T::ZERO); MAX_ZEROS];
        let re = (T::GROWTH_FLOOR * scale, c::<T>(RATES_REACH) * bound);
        let found = zeros_in(&f, re, (-height, height), height / c(SEARCH_SAMPLES), &mut zeros).ok()?;
        // More zeros than room: the rectangle holds a cluster this precision cannot tell apart.
        let found = zeros.get(..found)?;
        for z in found {
            // A real zero's Newton iterates stay real to rounding; a pair's members are apart.
            if z.im.abs() <= T::RESOLUTION * scale {
                rates.push(z.re);
            }
        }
        Some(())
    }

    /// The growth rates in `(GROWTH_FLOOR scale, bound]` by a sign scan of the characteristic
    /// function on the imaginary axis in [`SCAN`] steps, each change refined by bisection: two
    /// zeros closer than a step, and a double one, go unseen (the tests' reference).
    #[cfg(feature = "reference")]
    fn rates_by_scan(&self, rates: &mut Rates<'_, T>) {
        let scale = self.scale;
        let bound = imaginary_bound(&self.pose, scale);
        let det = |sigma: T| self.in_lambda(Complex::new(sigma, T::ZERO)).re;
        let (mut lo, mut f_lo) = (T::GROWTH_FLOOR * scale, det(T::GROWTH_FLOOR * scale));
        for i in 1..=SCAN {
            let hi = bound * T::from_usize(i) / T::from_usize(SCAN);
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

    /// The same pose with its gyroscopic terms (the coefficients' first powers of `i w`: the
    /// Coriolis coupling) scaled by `t`.
    fn gyroscopic(&self, t: T) -> Self {
        Frozen { pose: self.pose, co: self.co.map_polynomials(|[c0, c1, c2]| [c0, c1 * t, c2]), ..*self }
    }

    /// The growth rates of a conservative pose, followed from its system without gyroscopic
    /// terms and certified by their number.
    ///
    /// Turning rigidly and steadily the chain is gyroscopic, `M u'' + G u' + K u = 0` in the
    /// turning frame; `k` negative eigenvalues of `K` (the static count `J(0)`: the diverged
    /// modes and a free base's drift). Without `G` its growth rates are the `sigma` at which
    /// `K + sigma^2 M` is singular, exactly `k` of them: the negative eigenvalues of
    /// `K + sigma^2 M` number the rates above `sigma` ([`Frozen::count_at`] at `w = -i sigma`),
    /// which isolate each by bisection and estimate it by regula falsi as the spectrum's counts
    /// do. From those the secant method follows them to the system with `G` (in one step, or
    /// where two land on one zero, in more). A gyroscopic system has at most `k` eigenvalues of
    /// positive real part, real ones and complex pairs together (the count of its
    /// Hamiltonian–Krein index: `k = n_real + 2 n_complex + 2 n_imaginary^-`), so `k` distinct
    /// real rates found are all of them. `None` where fewer are found (a pair turned complex by
    /// the gyroscopic coupling, or a following that failed): the caller counts instead.
    fn rates_by_following(&self, rates: &mut Rates<'_, T>) -> Option<()> {
        let total = self.count_near(T::ZERO).count;
        if total == 0 {
            return Some(());
        }
        if total > MAX_ZEROS {
            return None;
        }
        let scale = self.scale;
        let free = self.gyroscopic(T::ZERO);
        // In `x = -sigma`, the rates above `sigma` are the eigenvalues below `x`; every rate
        // lies in `(0, bound]`, past which the count is `total` again (`K + sigma^2 M` is even in
        // `sigma`): clamped there.
        let bound = imaginary_bound(&self.pose, scale);
        let probe = |x: T| {
            if x >= -T::GROWTH_FLOOR * scale {
                return Probe::count(x, total);
            }
            match free.count_at(Complex::new(T::ZERO, x)) {
                Some((count, value)) => Probe { at: x, count, value },
                None => Probe::count(
                    x,
                    free.count_at(Complex::new(T::ZERO, x * (T::ONE + T::COUNT_NUDGE)))
                        .map_or(total, |c| c.0),
                ),
            }
        };
        let characteristic = |x: T| free.in_lambda(Complex::new(-x, T::ZERO)).re;
        let mut starts = [Root { at: T::ZERO, slope: T::NAN }; MAX_ZEROS];
        let mut from = (probe(-c::<T>(RATES_REACH) * bound), None);
        let accuracy = Accuracy::Estimate(T::START_TOLERANCE);
        for (n, slot) in starts.iter_mut().take(total).enumerate() {
            let isolated = nth_eigenvalue(probe, characteristic, n, from, scale, accuracy).ok()?;
            *slot = isolated.root;
            from = (isolated.above?, isolated.beyond);
        }
        // From each `sigma_0 = -x` to the gyroscopic system's zero of `f(lambda)` (its slope in
        // `lambda` the opposite of the count's in `x`).
        let first_slope =
            |root: &Root<T>| Complex::new(if T::FOLLOW_ALONG_SLOPE { -root.slope } else { T::NAN }, T::ZERO);
        let resolution = T::RESOLUTION * scale;
        let f = |sigma: T| self.in_lambda(Complex::new(sigma, T::ZERO)).re;
        // A real rate: positive, real, and the (real) characteristic function changes sign
        // across it.
        let is_rate = |z: &Complex<T>| {
            let (below, above) = (f(z.re - resolution), f(z.re + resolution));
            z.im.abs() <= resolution
                && z.re > T::GROWTH_FLOOR * scale
                && below.is_finite()
                && above.is_finite()
                && below.signum() != above.signum()
        };
        // The distinct real rates among the followed zeros (those the secant settled on).
        let mut found = [T::ZERO; MAX_ZEROS];
        let mut real;
        // With more than one, the thin rectangle's count first: none inside is no rate.
        let mut near_the_axis = (total > 1).then(|| self.real_zeros_near_the_axis());
        if near_the_axis == Some(Some(0)) {
            return Some(());
        }
        for steps in FOLLOWING_STEPS {
            let mut zeros = [Some(Complex::new(T::ZERO, T::ZERO)); MAX_ZEROS];
            for (z, root) in zeros.iter_mut().zip(&starts).take(total) {
                *z = Some(Complex::new(-root.at, T::ZERO));
            }
            for i in 1..=steps {
                let step = (i < steps).then(|| self.gyroscopic(T::from_usize(i) / T::from_usize(steps)));
                let frozen = step.as_ref().unwrap_or(self);
                let f = |lambda: Complex<T>| frozen.in_lambda(lambda);
                for (z, root) in zeros.iter_mut().zip(&starts).take(total) {
                    *z = z.and_then(|z| secant(&f, z, first_slope(root), scale));
                }
            }
            real = 0;
            // The zeros of a conservative pose come in pairs `+-lambda` (its characteristic
            // function is even): a followed zero at `-sigma` is the rate `sigma`.
            for z in zeros.iter().take(total).flatten().map(|z| Complex::new(z.re.abs(), z.im)) {
                let new = found.iter().take(real).all(|r| (*r - z.re).abs() > resolution);
                if let (true, true, Some(slot)) = (new, is_rate(&z), found.get_mut(real)) {
                    *slot = z.re;
                    real += 1;
                }
            }
            // All `k` found, or as many as the zeros inside a thin rectangle around the real
            // axis (the rest are complex, or imaginary of the other signature).
            if real == total
                || *near_the_axis.get_or_insert_with(|| self.real_zeros_near_the_axis()) == Some(real)
            {
                for &rate in found.iter().take(real) {
                    rates.push(rate);
                }
                return Some(());
            }
        }
        None
    }

    /// The number of zeros of the characteristic function in `lambda` inside the rectangle
    /// `[GROWTH_FLOOR scale, RATES_REACH bound] x [-h, h]` around the real axis, `h` a fraction
    /// of the spectral scale ([`AXIS_BAND`], below the lowest frequency of a chain, so that the
    /// short left edge keeps clear of the imaginary axis's zeros): real on the real axis, it
    /// winds twice as far as along the rectangle's upper half ([`real_axis_zeros_inside`]), each
    /// edge sampled at [`AXIS_SAMPLING`] of the distance its nearest zeros keep (the real axis's
    /// from the long edges). `None` where an edge passes too near a zero.
    fn real_zeros_near_the_axis(&self) -> Option<usize> {
        let scale = self.scale;
        let height = c::<T>(AXIS_BAND) * scale;
        let re = (T::GROWTH_FLOOR * scale, c::<T>(RATES_REACH) * imaginary_bound(&self.pose, scale));
        let step = |_: Complex<T>| c::<T>(AXIS_SAMPLING) * height;
        real_axis_zeros_inside(&|lambda: Complex<T>| self.in_lambda(lambda), re, height, &step)
    }

    /// [`growth_rates`] of a checked pose: `Err(NoConvergence)` where they cannot be counted, or
    /// a rate found is not finite.
    fn rates(&self, out: &mut [T]) -> Result<usize, Error> {
        let conservative = conservative(&self.pose);
        if conservative && self.non_oscillatory_count() == 0 {
            return Ok(0);
        }
        let drift = self.drifts_at_rest();
        let mut rates = Rates { out, count: 0 };
        if drift {
            rates.push(T::ZERO);
        }
        let followed = conservative && !drift && self.rates_by_following(&mut rates).is_some();
        if !followed {
            rates.count = usize::from(drift);
            self.rates_by_count(&mut rates).ok_or(Error::NoConvergence)?;
        }
        rates.finished()
    }

    /// [`growth_rates`] of a checked pose by the sign scan alone (the tests' reference).
    #[cfg(feature = "reference")]
    fn rates_scanned(&self, out: &mut [T]) -> Result<usize, Error> {
        let mut rates = Rates { out, count: 0 };
        if self.drifts_at_rest() {
            rates.push(T::ZERO);
        }
        self.rates_by_scan(&mut rates);
        rates.finished()
    }
}

/// The method [`eigenvalues`] takes at a pose for the lowest `M` (diagnostics of the tests).
#[cfg(feature = "reference")]
pub fn spectral_method<const N: usize, const D: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
) -> Result<SpectralMethod, Error> {
    match route::<N, T, Ch>(pose)? {
        Route::Rod => Ok(SpectralMethod::Counted),
        Route::Chain => {
            let frozen = Frozen::<N, D, T, Ch>::at(pose);
            frozen.check_finite()?;
            frozen.check_stable()?;
            Ok(frozen.lowest_zeros(M)?.1)
        }
    }
}

/// [`eigenvalues`] by the search of the complex plane alone, without counting or following:
/// the independent reference of the tests.
#[cfg(feature = "reference")]
pub fn eigenvalues_by_search<const N: usize, const D: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
) -> Result<[Complex<T>; M], Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    match route::<N, T, Ch>(pose)? {
        Route::Rod => eigenvalues::<N, D, M, T, Ch>(pose),
        Route::Chain => {
            let frozen = Frozen::<N, D, T, Ch>::at(pose);
            frozen.check_finite()?;
            frozen.check_stable()?;
            let zeros = frozen.searched_zeros(M)?;
            Ok(core::array::from_fn(|m| eigenvalue_of(zeros[m])))
        }
    }
}

/// The eigenvalue `lambda = i w` of a zero `w`.
fn eigenvalue_of<T: Real>(w: Complex<T>) -> Complex<T> {
    Complex::new(-w.im, w.re)
}

/// The lowest `M` eigenvalues `lambda = i w` of the oscillatory free vibrations (`Im lambda > 0`,
/// ascending in `Im lambda`); `Re lambda > 0` is a growing mode.
pub fn eigenvalues<const N: usize, const D: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
) -> Result<[Complex<T>; M], Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    match route::<N, T, Ch>(pose)? {
        Route::Rod => {
            let w = rod::natural_frequencies::<N, M, T, Ch::FirstLink>(pose)?;
            Ok(w.map(|w| Complex::new(T::ZERO, w)))
        }
        Route::Chain => {
            let frozen = Frozen::<N, D, T, Ch>::at(pose);
            frozen.check_finite()?;
            frozen.check_stable()?;
            let (zeros, _) = frozen.lowest_zeros(M)?;
            Ok(core::array::from_fn(|m| eigenvalue_of(zeros[m])))
        }
    }
}

/// The lowest `M` natural frequencies (rad/s, ascending): the imaginary parts of the
/// eigenvalues `lambda = i w` of the oscillatory free vibrations.
pub fn natural_frequencies<const N: usize, const D: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
) -> Result<[T; M], Error> {
    Ok(eigenvalues::<N, D, M, T, Ch>(pose)?.map(|l| l.im))
}

/// Growth rates (1/s, largest first) of the non-oscillatory free vibrations, the zeros
/// `w = -i sigma` of the determinant on the imaginary axis (where the undamped system is real),
/// with a zero rate for the rigid drift of a free base at rest (a double zero at `w = 0`).
/// Returns how many, each as often as its multiplicity, written to the start of `out`
/// (`Err(TooManyRates)` where `out` holds fewer).
///
/// A conservative pose whose count finds no mode at or below `NEAR_ZERO` of the spectral scale
/// (no drift, no divergence: the static stiffness positive definite) has none, without any
/// search: its gyroscopic terms do no work, so by Lagrange–Dirichlet every free vibration is
/// oscillatory. A conservative pose past it follows its rates from the system without
/// gyroscopic terms and certifies them by their number (`rates_by_following`); every other pose,
/// and one whose rates cannot be certified so, counts its zeros by the argument principle in
/// `lambda = i w` (`rates_by_count`), and where that count cannot be made within its budget the
/// pose is refused (`Error::NoConvergence`).
pub fn growth_rates<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    out: &mut [T],
) -> Result<usize, Error> {
    match route::<N, T, Ch>(pose)? {
        Route::Rod => rod::growth_rates::<N, T, Ch::FirstLink>(pose, out),
        Route::Chain => {
            let frozen = Frozen::<N, D, T, Ch>::at(pose);
            frozen.check_finite()?;
            frozen.rates(out)
        }
    }
}

/// [`growth_rates`] by the sign scan of the imaginary axis alone, without the count or the
/// Lagrange–Dirichlet shortcut: the reference the tests hold the count against.
#[cfg(feature = "reference")]
pub fn growth_rates_by_scan<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    out: &mut [T],
) -> Result<usize, Error> {
    match route::<N, T, Ch>(pose)? {
        Route::Rod => rod::growth_rates::<N, T, Ch::FirstLink>(pose, out),
        Route::Chain => {
            let frozen = Frozen::<N, D, T, Ch>::at(pose);
            frozen.check_finite()?;
            frozen.rates_scanned(out)
        }
    }
}

/// The growth rates found so far: at most `out.len()` kept, all counted.
struct Rates<'a, T> {
    out: &'a mut [T],
    count: usize,
}

impl<T: Real> Rates<'_, T> {
    fn push(&mut self, rate: T) {
        if let Some(slot) = self.out.get_mut(self.count) {
            *slot = rate;
        }
        self.count += 1;
    }
    /// The rates sorted largest first, and how many there are: `Err(TooManyRates)` where `out`
    /// holds fewer, `Err(NoConvergence)` where one is not finite.
    fn finished(self) -> Result<usize, Error> {
        let room = self.out.len();
        let rates = self.out.get_mut(..self.count).ok_or(Error::TooManyRates { rates: self.count, room })?;
        sort_by(rates, |a, b| a > b);
        if rates.iter().any(|r| !r.is_finite()) {
            return Err(Error::NoConvergence);
        }
        Ok(self.count)
    }
}

/// The lowest `M` free vibrations, eigenvalues and mode shapes, computed once ([`Modes`]).
pub fn modes<const N: usize, const D: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
) -> Result<Modes<N, M, T>, Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    if let Route::Rod = route::<N, T, Ch>(pose)? {
        let found = rod::modes::<N, M, T, Ch::FirstLink>(pose)?;
        return Ok(Modes {
            eigenvalues: found.map(|(w, _)| Complex::new(T::ZERO, w)),
            fields: found.map(|(_, f)| [f; N]),
            lengths: lengths::<N, T, Ch>(),
            first_link: 0,
            chain: Ch::CHAIN,
        });
    }
    let frozen = Frozen::<N, D, T, Ch>::at(pose);
    frozen.check_finite()?;
    frozen.check_stable()?;
    let (zeros, _) = frozen.lowest_zeros(M)?;
    let mut fields = [[LinkField::ZERO; N]; M];
    for (slot, &w) in fields.iter_mut().zip(&zeros) {
        *slot = frozen.mode_fields(w)?;
    }
    Ok(Modes {
        eigenvalues: core::array::from_fn(|m| eigenvalue_of(zeros[m])),
        fields,
        lengths: lengths::<N, T, Ch>(),
        first_link: 0,
        chain: Ch::CHAIN,
    })
}

/// Mode `mode` (0 = lowest natural frequency) at a point: a one-shot [`Modes::shape`] (the
/// eigenvalue search runs on every call; compute [`modes`] once to draw a shape).
pub fn mode_shape<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    mode: usize,
    at: Point,
) -> Result<Complex<T>, Error> {
    let length = lengths::<N, T, Ch>();
    let (link, s) = at.check_in(Ch::CHAIN, &length)?;
    if let Route::Rod = route::<N, T, Ch>(pose)? {
        return rod::mode_shape::<N, T, Ch::FirstLink>(pose, mode, at.s);
    }
    if mode >= MAX_MODES {
        return Err(Error::ModeOutOfRange { mode, max: MAX_MODES - 1 });
    }
    let frozen = Frozen::<N, D, T, Ch>::at(pose);
    frozen.check_finite()?;
    frozen.check_stable()?;
    let (zeros, _) = frozen.lowest_zeros(mode + 1)?;
    Ok(frozen.mode_fields(zeros[mode])?[link].value(length[link], s))
}
