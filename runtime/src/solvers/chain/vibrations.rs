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

/// The half-height, as a fraction of the spectral scale, of the band around the real axis whose
/// zeros certify the growth rates found where they are fewer than the static stiffness's negative
/// eigenvalues: below the lowest frequency of a chain turning rigidly but at few poses (so that
/// its short left edge, next to the imaginary axis, keeps clear of the zeros there; a frequency
/// below it costs that edge's refinement some thirty samples). Its right edge runs as far past
/// the largest rate.
const AXIS_BAND: f64 = 0.25;

/// That band's sampling step as a fraction of its half-height there: the real zeros keep that
/// distance from its long edges.
const AXIS_SAMPLING: f64 = 0.8;

/// The band widens, past `Re lambda = AXIS_BAND / AXIS_SLOPE` spectral scales, to this slope of
/// its half-height against `Re lambda`: its samples, as far apart as its edge is from the real
/// axis, grow in step with it, so that its count takes the logarithm of the reach in samples, not
/// the reach. (Complex pairs inside it, a quarter of their real part or less from the real axis,
/// are left to the band without the slope.)
const AXIS_SLOPE: f64 = 0.25;

/// The sign scan of the growth rates steps this many spectral scales at most along the real axis
/// (a chain's rates lie about a scale apart, as its frequencies do): rates closer than that may
/// share a step unseen, and are found where the band's count marks them.
const AXIS_GRID: f64 = 0.5;

/// The most steps of that scan (a pose so far past the critical speed that it would take more
/// takes longer ones).
const MAX_GRID: usize = 4 * MAX_ZEROS;

/// The square that proves a complex zero found near the real axis reaches this fraction `1/4`
/// of the distance `d` to its nearest neighbour (the real axis, the band's edge, another zero
/// found): the others lie `d (1 - sqrt(2) / 4)` or more from its samples, four times their
/// spacing `d / 6`, and turn the phase between two of them by a quarter of a radian at most.
const BOX_FRACTION: f64 = 0.25;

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

    /// The growth rates of a conservative pose turning at the rate `omega != 0` (its static
    /// stiffness with `negative` negative eigenvalues): the real zeros of the characteristic
    /// function in `lambda`, found on the real axis and certified by a count.
    ///
    /// Turning rigidly and steadily the chain is gyroscopic, `M u'' + G u' + K u = 0` in the
    /// turning frame, with `K = K_e - omega^2 M` (the strain energy less the centrifugal
    /// softening, which for a planar chain is `omega^2` times the kinetic metric). A real zero
    /// `sigma` has a mode `u` with `u* (K + sigma G + sigma^2 M) u = 0`, whose real part
    /// (`u* G u` is imaginary) makes `sigma^2 = -u* K u / u* M u`: no rate exceeds a `reach` at
    /// which `K + reach^2 M` is positive definite, as `|omega| + h` is ([`Frozen::rates_reach`]
    /// proves it by a count; `h` is the band's half-height, [`AXIS_BAND`]).
    ///
    /// The characteristic function is real on the real axis: its changes of sign bracket the
    /// rates ([`Frozen::rates_on_the_axis`], in real arithmetic). They are all where they are as
    /// many as `negative`: a gyroscopic system has at most as many eigenvalues of positive real
    /// part as its static stiffness has negative eigenvalues (its Hamiltonian–Krein index,
    /// `k = n_real + 2 n_complex + 2 n_imaginary^-`), and each bracket holds one at least.
    /// Otherwise the zeros of the characteristic function with those found divided out are
    /// counted inside a band around the real axis ([`Frozen::residual_rates`]): the rest of the
    /// rates lie there, each found from where the count marked it. `None` where that fails (a
    /// complex pair inside the band, a count that cannot be made): the caller searches the band.
    fn rates_near_the_axis(&self, negative: usize, rates: &mut Rates<'_, T>) -> Option<()> {
        let scale = self.scale;
        let height = c::<T>(AXIS_BAND) * scale;
        let reach = self.rates_reach(height)?;
        let floor = T::GROWTH_FLOOR * scale;
        // The characteristic function with its exponential growth along the real axis taken
        // out (a positive factor: the same signs and zeros), smoother to interpolate.
        let growth = Constants::<N, T>::of::<Ch>().exponential_type();
        let value = |sigma: T| self.characteristic_real(sigma) * (-growth * sigma).exp();
        let mut found = [T::ZERO; MAX_ZEROS];
        let mut real = self.rates_on_the_axis((floor, reach), &value, &mut found)?;
        // Fewer than the static stiffness's negative eigenvalues: the band, widening first (fewer
        // samples), then thin where a complex pair inside the wide one took the place of a rate.
        if real != negative
            && ![c::<T>(AXIS_SLOPE), T::ZERO].iter().any(|&slope| {
                self.residual_rates((floor, reach), (height, slope), &value, &mut found, &mut real)
            })
        {
            return None;
        }
        for &rate in found.iter().take(real) {
            rates.push(rate);
        }
        Some(())
    }

    /// The real zeros of the (real) `value` in `(floor, reach)` that its changes of sign bracket,
    /// into `found`, and how many: on a grid of steps at most [`AXIS_GRID`] long, each step
    /// whose ends differ in sign refined inside it ([`bracketed_zero`]); where `value` comes
    /// nearest zero at a grid point without changing sign about it (a pair of zeros closer than
    /// a step may lie beside it), each step beside it is split at its midpoint, and a change of
    /// sign there brackets both. Each found zero lies in its own bracket, apart from the others
    /// by more than twice `RESOLUTION` of the scale. `None` where `found` has no room.
    fn rates_on_the_axis(
        &self,
        (floor, reach): (T, T),
        value: &impl Fn(T) -> T,
        found: &mut [T; MAX_ZEROS],
    ) -> Option<usize> {
        let scale = self.scale;
        let apart = T::TWO * T::RESOLUTION * scale;
        let steps = ((reach - floor) / (c::<T>(AXIS_GRID) * scale)).ceil().to_usize().clamp(1, MAX_GRID);
        let mut real = 0;
        let mut push = |zero: Option<T>| -> Option<()> {
            if let Some(z) = zero.filter(|&z| found.iter().take(real).all(|r| (*r - z).abs() > apart)) {
                *found.get_mut(real)? = z;
                real += 1;
            }
            Some(())
        };
        // The zero inside a bracket (none where an end is a zero: a zero at a grid point is
        // found there, once), `beside` a point known outside it.
        let inside = |lower: (T, T), upper: (T, T), beside| {
            if lower.1 == T::ZERO || upper.1 == T::ZERO {
                None
            } else {
                bracketed_zero(value, lower, upper, beside, scale)
            }
        };
        let mut lower = (floor, value(floor));
        let mut before: Option<(T, T)> = None;
        for i in 1..=steps {
            let x = if i < steps {
                floor + (reach - floor) * T::from_usize(i) / T::from_usize(steps)
            } else {
                reach
            };
            let upper = (x, value(x));
            push((upper.1 == T::ZERO).then_some(x))?;
            push(inside(lower, upper, before))?;
            if let Some(left) = before {
                let sign = lower.1.signum();
                if left.1.signum() == sign
                    && upper.1.signum() == sign
                    && lower.1.abs() < left.1.abs()
                    && lower.1.abs() < upper.1.abs()
                {
                    for (p, q) in [(left, lower), (lower, upper)] {
                        let m = T::HALF * (p.0 + q.0);
                        let middle = (m, value(m));
                        push((middle.1 == T::ZERO).then_some(m))?;
                        if middle.1.signum() != sign {
                            push(inside(p, middle, None))?;
                            push(inside(middle, q, None))?;
                        }
                    }
                }
            }
            before = Some(lower);
            lower = upper;
        }
        Some(real)
    }

    /// Whether the `real` rates `found` (distinct zeros inside `(floor, reach)`), with more found
    /// from the count's marks, are all there are: the zeros of the characteristic function with
    /// those found divided out ([`Frozen::divided`]) are counted inside the band `band`
    /// ([`real_axis_zeros_inside`]: `|Im lambda| <= h`, widening to a slope), each edge sampled at
    /// [`AXIS_SAMPLING`] of the distance the real axis keeps from it (the short left edge clear of
    /// the imaginary axis's zeros where `h` is below the lowest frequency, see [`AXIS_BAND`]).
    /// The count is of the zeros inside less those found (the quotient is smooth where
    /// they lie, and needs few samples): none inside leaves no other rate. Where some are, each
    /// is sought from its mark ([`Frozen::residual_zero`]), and where those found account for the
    /// count, the real ones found are all the rates.
    fn residual_rates(
        &self,
        (floor, reach): (T, T),
        band: (T, T),
        value: &impl Fn(T) -> T,
        found: &mut [T; MAX_ZEROS],
        real: &mut usize,
    ) -> bool {
        let growth = Constants::<N, T>::of::<Ch>().exponential_type();
        let known = found.get(..*real).unwrap_or(&[]);
        let f = |lambda: Complex<T>| self.divided(lambda, reach, known, &[]);
        let band = Band { re: (floor, reach), height: band.0, slope: band.1 };
        let step = |w: Complex<T>| c::<T>(AXIS_SAMPLING) * band.height.max(w.im);
        let mut marks = [Complex::new(T::NAN, T::NAN); MAX_ZEROS];
        let Some(residual) = real_axis_zeros_inside(&f, &band, &step, growth, &mut marks) else {
            return false;
        };
        let Some(marks) = marks.get(..residual) else { return false };
        // The pairs of complex zeros found inside, by their member above the real axis.
        let mut pairs = [Complex::new(T::ZERO, T::ZERO); MAX_ZEROS];
        let mut paired = 0;
        let scanned = *real;
        let accounted = |real: usize, paired: usize| real - scanned + 2 * paired;
        // Each mark tried twice: a secant that found another zero than its own leaves its own to
        // a later mark.
        for &mark in marks.iter().chain(marks) {
            if accounted(*real, paired) >= residual {
                break;
            }
            let reals = found.get(..*real).unwrap_or(&[]);
            let complex = pairs.get(..paired).unwrap_or(&[]);
            match self.residual_zero(mark, &band, value, (reals, complex)) {
                Some(Residual::Real(z)) => {
                    if let Some(slot) = found.get_mut(*real) {
                        *slot = z;
                        *real += 1;
                    }
                }
                Some(Residual::Pair(z)) => {
                    if let Some(slot) = pairs.get_mut(paired) {
                        *slot = z;
                        paired += 1;
                    }
                }
                None => {}
            }
        }
        accounted(*real, paired) == residual
    }

    /// A zero inside the band `band` that the residual count marked at `mark`, not among the
    /// real ones `reals` nor the complex pairs `complex` already found there, and proved to be
    /// one. On the real axis, with those found divided out of `value` (so that none is found
    /// twice: a change of sign of the quotient is a zero of `value` other than theirs):
    ///
    /// - a real zero where the quotient changes sign between the mark and half the band's
    ///   half-height to either side, refined inside that bracket ([`bracketed_zero`]);
    /// - where it does not, the parabola through those three values: where its vertex dips
    ///   across zero, a real pair there, bracketed alike; where it keeps its sign, its complex
    ///   zeros `x0 +- i y0` (a pair of zeros this near the real axis makes the quotient about
    ///   `A ((x - x0)^2 + y0^2)`) are where the secant method starts, below.
    ///
    /// Otherwise the secant method on the quotient the count wound around (those found divided
    /// out too, [`Frozen::divided`]) from there or the mark, kept to the band: a zero it settles
    /// on within `RESOLUTION` of the real axis is proved by a change of sign within that of it
    /// ([`real_zero`]), a complex one (with its conjugate, a pair of zeros inside) by the count
    /// of one zero inside a small square around it that lies inside the band, apart from every
    /// other zero found ([`one_zero_in_square`], [`BOX_FRACTION`]).
    fn residual_zero(
        &self,
        mark: Complex<T>,
        band: &Band<T>,
        value: &impl Fn(T) -> T,
        (reals, complex): (&[T], &[Complex<T>]),
    ) -> Option<Residual<T>> {
        let scale = self.scale;
        let resolution = T::RESOLUTION * scale;
        let (floor, reach) = band.re;
        let half_height = |re: T| band.half_height(re);
        // The real quotient: `value` with the real zeros found (and their mirror images) divided
        // out.
        let deflated = |sigma: T| reals.iter().fold(value(sigma), |v, &r| v / ((sigma - r) * (sigma + r)));
        let new = |z: &T| reals.iter().all(|r| (*r - *z).abs() > T::TWO * resolution);
        // A real zero proved by its change of sign within `window` of `start`, inside the band
        // and apart from those found.
        let proved = |start: T, window: T| {
            let near = |sigma: T| if (sigma - start).abs() < window { deflated(sigma) } else { T::NAN };
            let (z, (lo, hi)) = real_zero(&near, start, scale, resolution)?;
            (lo > floor && hi < reach && new(&z)).then_some(Residual::Real(z))
        };
        // A change of sign of the real quotient about the mark (half the band's half-height to
        // either side, inside the band) brackets a real zero.
        let spread = T::HALF * half_height(mark.re);
        let at = |x: T| {
            let x = x.max(floor + resolution).min(reach - resolution);
            (x, deflated(x))
        };
        let [left, middle, right] = [at(mark.re - spread), at(mark.re), at(mark.re + spread)];
        let bracket = |p: (T, T), q: (T, T)| {
            let (lower, upper) = if p.0 < q.0 { (p, q) } else { (q, p) };
            bracketed_zero(&deflated, lower, upper, None, scale).filter(new)
        };
        if let Some(z) = bracket(left, middle).or_else(|| bracket(middle, right)) {
            return Some(Residual::Real(z));
        }
        // Without one, the parabola through the three: where its vertex dips across zero, a real
        // pair brackets there; where it does not, its complex pair `x +- i y` (a pair of zeros
        // this near the real axis makes the quotient about `A ((x - x0)^2 + y0^2)`) is where the
        // secant method starts.
        let mut start = None;
        let curvature = (right.1 - T::TWO * middle.1 + left.1) / (T::TWO * spread * spread);
        let tilt = (right.1 - left.1) / (T::TWO * spread);
        let vertex = middle.0 - tilt / (T::TWO * curvature);
        let square = (middle.1 - tilt * tilt / (T::TWO * T::TWO * curvature)) / curvature;
        if vertex.is_finite() && square.is_finite() && (vertex - middle.0).abs() < spread {
            if square > T::ZERO {
                // (Where the pair is nearer the axis than the samples are apart: the parabola is
                // the quotient's near it.)
                start = Some(Complex::new(vertex, square.sqrt())).filter(|z| z.im < spread);
            } else {
                let bottom = at(vertex);
                let side = if vertex < middle.0 { left } else { right };
                if let Some(z) = bracket(side, bottom).or_else(|| bracket(bottom, middle)) {
                    return Some(Residual::Real(z));
                }
            }
        }
        // The quotient, fenced to the band (NaN outside, where the secant method stops).
        let inside = |z: Complex<T>| z.re > floor && z.re < reach && z.im.abs() < half_height(z.re);
        let g = |lambda: Complex<T>| {
            if inside(lambda) {
                self.divided(lambda, reach, reals, complex)
            } else {
                Complex::new(T::NAN, T::NAN)
            }
        };
        let no_slope = Complex::new(T::NAN, T::ZERO);
        let z = start
            .and_then(|start| secant(&g, start, no_slope, scale))
            .or_else(|| secant(&g, mark, no_slope, scale))?;
        // (A zero at `conj lambda` is one at `lambda`: the function is real.)
        let z = Complex::new(z.re, z.im.abs());
        if z.im <= resolution {
            return proved(z.re, half_height(z.re));
        }
        // The square's half-side: a fraction of the distance to the real axis, the band's edge
        // and every zero found (its own square apart from theirs).
        let edge = (half_height(z.re) - z.im).min(z.re - floor).min(reach - z.re);
        let apart = reals
            .iter()
            .map(|&r| Scalar::magnitude(z - r))
            .chain(complex.iter().map(|&p| Scalar::magnitude(z - p)))
            .fold(z.im.min(edge), |m, d| m.min(d));
        let half = c::<T>(BOX_FRACTION) * apart;
        let f = |lambda: Complex<T>| self.divided(lambda, reach, reals, complex);
        (half > resolution && one_zero_in_square(&f, z, half)).then_some(Residual::Pair(z))
    }

    /// The characteristic function at `lambda` with the real zeros `reals` and the complex pairs
    /// `pairs` (by their member above the real axis) divided out, each with its mirror image
    /// (the function is even), and as many zeros at `-reach` (far left of the band) multiplied in,
    /// so that the quotient keeps the function's growth.
    fn divided(&self, lambda: Complex<T>, reach: T, reals: &[T], pairs: &[Complex<T>]) -> Complex<T> {
        let far = lambda + reach;
        let far2 = far * far;
        let v = reals.iter().fold(self.in_lambda(lambda), |v, &z| v * (far2 / ((lambda - z) * (lambda + z))));
        pairs.iter().fold(v, |v, &z| {
            let zc = z.conj();
            v * (far2 / ((lambda - z) * (lambda + z))) * (far2 / ((lambda - zc) * (lambda + zc)))
        })
    }

    /// Where the growth rates of a conservative pose end: `|omega| + height`, proved by the count
    /// of `K + reach^2 M` (none negative); `None` where it finds one (the caller counts instead).
    fn rates_reach(&self, height: T) -> Option<T> {
        let omega = self.pose.rates.first().map_or(T::ZERO, |r| r.abs());
        let reach = omega + height;
        let free = self.gyroscopic(T::ZERO);
        let count = free.count_real(reach).or_else(|| free.count_real(reach * (T::ONE + T::COUNT_NUDGE)))?;
        (count == 0).then_some(reach)
    }

    /// The growth rates of a conservative pose by the search of every zero inside the band of
    /// [`Frozen::rates_near_the_axis`] ([`zeros_in`]): the real ones, where the count alone did
    /// not prove them all. `None` where the search fails.
    fn rates_in_the_band(&self, rates: &mut Rates<'_, T>) -> Option<()> {
        let scale = self.scale;
        let height = c::<T>(AXIS_BAND) * scale;
        let reach = self.rates_reach(height)?;
        let f = |lambda: Complex<T>| self.in_lambda(lambda);
        let mut zeros = [Complex::new(T::ZERO, T::ZERO); MAX_ZEROS];
        let re = (T::GROWTH_FLOOR * scale, reach);
        let step = c::<T>(AXIS_SAMPLING) * height;
        let found = zeros_in(&f, re, (-height, height), step, &mut zeros).ok()?;
        for z in zeros.get(..found)? {
            if z.im.abs() <= T::RESOLUTION * scale {
                rates.push(z.re);
            }
        }
        Some(())
    }

    /// [`growth_rates`] of a checked pose: `Err(NoConvergence)` where they cannot be counted, or
    /// a rate found is not finite.
    fn rates(&self, out: &mut [T]) -> Result<usize, Error> {
        let conservative = conservative(&self.pose);
        let turning = self.pose.rates.iter().any(|r| *r != T::ZERO);
        // Turning, the static stiffness's negative eigenvalues (the diverged modes, and a free
        // base's drift; at `w = 0` the gyroscopic terms vanish: counted in real arithmetic, or
        // where that count is undefined, next to it); at rest, the modes at or below `NEAR_ZERO`
        // of the scale (a free base's drift, whose static stiffness is zero). None leaves none
        // (Lagrange–Dirichlet).
        let negative = match (conservative, turning) {
            (false, _) => 0,
            (true, true) => self.count_real(T::ZERO).unwrap_or_else(|| self.count_near(T::ZERO).count),
            (true, false) => self.non_oscillatory_count(),
        };
        if conservative && negative == 0 {
            return Ok(0);
        }
        // (Only a pose at rest has a zero at `w = 0`: a free base's drift.)
        let drift = !(conservative && turning) && self.drifts_at_rest();
        let mut rates = Rates { out, count: 0 };
        if drift {
            rates.push(T::ZERO);
        }
        let counted = conservative
            && turning
            && (self.rates_near_the_axis(negative, &mut rates).is_some() || {
                rates.count = 0;
                self.rates_in_the_band(&mut rates).is_some()
            });
        if !counted {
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
            let frozen = Frozen::<N, D, T, Ch>::at(pose, T::ZERO);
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
        Route::Rod => eigenvalues::<N, D, M, T, Ch>(pose, Payload::NONE),
        Route::Chain => {
            let frozen = Frozen::<N, D, T, Ch>::at(pose, T::ZERO);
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
    payload: Payload<T>,
) -> Result<[Complex<T>; M], Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    if N > 1 && Ch::BENDS {
        // Undamped and conservative: `lambda = i w`.
        let w = bending_frequencies::<N, D, M, T, Ch>(pose, payload)?;
        return Ok(w.map(|w| Complex::new(T::ZERO, w)));
    }
    match route::<N, T, Ch>(pose)? {
        Route::Rod => {
            let w = rod::natural_frequencies::<N, M, T, Ch::FirstLink>(pose, payload)?;
            Ok(w.map(|w| Complex::new(T::ZERO, w)))
        }
        Route::Chain => {
            let frozen = Frozen::<N, D, T, Ch>::at(pose, payload.mass);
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
    payload: Payload<T>,
) -> Result<[T; M], Error> {
    if N > 1 && Ch::BENDS {
        return bending_frequencies::<N, D, M, T, Ch>(pose, payload);
    }
    Ok(eigenvalues::<N, D, M, T, Ch>(pose, payload)?.map(|l| l.im))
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
/// oscillatory. A conservative pose turning past it finds its rates as the changes of sign of the
/// characteristic function along the real axis of `lambda = i w` (in real arithmetic, up to a
/// reach proved by a count), certified by their number against the static stiffness's negative
/// eigenvalues or by the count of the zeros left inside a band around that axis
/// (`rates_near_the_axis`); every other pose, and one whose rates cannot be certified so, counts
/// its zeros by the argument principle in `lambda` (`rates_by_count`), and where that count
/// cannot be made within its budget the pose is refused (`Error::NoConvergence`).
pub fn growth_rates<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    out: &mut [T],
    payload: Payload<T>,
) -> Result<usize, Error> {
    if N > 1 && Ch::BENDS {
        return bending_growth_rates::<N, D, T, Ch>(pose, payload);
    }
    match route::<N, T, Ch>(pose)? {
        Route::Rod => rod::growth_rates::<N, T, Ch::FirstLink>(pose, out, payload),
        Route::Chain => {
            let frozen = Frozen::<N, D, T, Ch>::at(pose, payload.mass);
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
        Route::Rod => rod::growth_rates::<N, T, Ch::FirstLink>(pose, out, Payload::NONE),
        Route::Chain => {
            let frozen = Frozen::<N, D, T, Ch>::at(pose, T::ZERO);
            frozen.check_finite()?;
            frozen.rates_scanned(out)
        }
    }
}

/// A zero the residual count of the growth rates' band marked, proved: a real one, or a complex
/// pair by its member above the real axis.
enum Residual<T> {
    Real(T),
    Pair(Complex<T>),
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
    payload: Payload<T>,
) -> Result<Modes<N, M, T>, Error> {
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    if N > 1 && Ch::BENDS {
        return Err(Error::BendingNotModelled {
            solver: "`modes` of a chain of bending links (its axial shapes alone would leave out the bending: `bending_mode` gives each mode)",
        });
    }
    if let Route::Rod = route::<N, T, Ch>(pose)? {
        let found = rod::modes::<N, M, T, Ch::FirstLink>(pose, payload)?;
        return Ok(Modes {
            eigenvalues: found.map(|(w, _)| Complex::new(T::ZERO, w)),
            fields: found.map(|(_, f)| [f; N]),
            lengths: lengths::<N, T, Ch>(),
            first_link: 0,
            chain: Ch::CHAIN,
        });
    }
    let frozen = Frozen::<N, D, T, Ch>::at(pose, payload.mass);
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
    payload: Payload<T>,
) -> Result<Complex<T>, Error> {
    if N > 1 && Ch::BENDS {
        return Err(Error::BendingNotModelled {
            solver: "`mode_shape` of a chain of bending links (its axial shape alone would leave out the bending: `bending_mode` gives each mode's `U` and `V`)",
        });
    }
    let length = lengths::<N, T, Ch>();
    let (link, s) = at.check_in(Ch::CHAIN, &length)?;
    if let Route::Rod = route::<N, T, Ch>(pose)? {
        return rod::mode_shape::<N, T, Ch::FirstLink>(pose, mode, at.s, payload);
    }
    if mode >= MAX_MODES {
        return Err(Error::ModeOutOfRange { mode, max: MAX_MODES - 1 });
    }
    let frozen = Frozen::<N, D, T, Ch>::at(pose, payload.mass);
    frozen.check_finite()?;
    frozen.check_stable()?;
    let (zeros, _) = frozen.lowest_zeros(mode + 1)?;
    Ok(frozen.mode_fields(zeros[mode])?[link].value(length[link], s))
}
