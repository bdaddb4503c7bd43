//! The free vibrations of a non-conservative pose (relative joint rates, accelerations), followed
//! from the conservative pose's and certified by one count in the complex plane.
//!
//! Relative rates and accelerations make the frozen system non-conservative, its eigenvalues
//! complex and no inertia count applies. They perturb the conservative pose with the same angles
//! turning rigidly at the base joint's rate, whose frequencies the count isolates exactly and
//! regula falsi estimates ([`Counting::frequencies`]). From each of those the secant method, its
//! first step along the conservative pose's slope, converges to the zero of the characteristic
//! function it has moved to. The result is certified by the argument principle: the
//! characteristic function is real in `i w`, so `f(-conj w) = conj f(w)`, and its winding around
//! the rectangle `[-reach, reach] x [-b, b]`, symmetric about the imaginary axis and with its
//! right edge between the last wanted zero and the next (a count bounds the next), follows from
//! the right half of the edge alone. A winding of twice the found zeros proves that no
//! oscillatory zero is missed below `reach` and none lies on the imaginary axis. Where it is not
//! that (a zero on the axis; a free base's drift is one at every pose, so its chains go there
//! directly), the rectangle `[w_1 / 2, reach] x [-b, b]` is wound instead (once per found zero).
//! The rectangle is tall (`b` at least 1.5 times the spectral scale, well beyond the zeros'
//! bound), and the windings take the characteristic function's exponential growth out of their
//! samples, so that its long edges see a smooth phase and need few samples. Where any step fails
//! (a zero followed to a neighbour's, a count that disagrees), the caller searches the complex
//! plane instead.

use super::*;

/// How far above the last wanted frequency of the conservative pose, as a fraction of the
/// spectral scale, a probe below the next keeps the certificate's right edge clear of both.
const CLEARANCE: f64 = 0.25;

/// The certificate's sampling step as a fraction of the distance the nearest zero keeps (see
/// `certify`).
const SAMPLING: f64 = 0.8;

/// The paths from the conservative pose to the pose, in this many equal steps, tried in turn:
/// one, and where that lands two starts on one zero (a large perturbation), more.
const FOLLOWING_STEPS: [usize; 3] = [1, 4, 16];

/// How far the next zero is taken to move, as a multiple of the farthest the followed ones did.
const NEXT_MOVES: f64 = 2.0;

/// The largest uncertainty of the next zero's estimate, as a fraction of its distance from the
/// last found zero, with which the certificate's right edge is placed between them.
const NEXT_UNCERTAINTY: f64 = 0.125;

/// The certificate's rectangle reaches at least this many spectral scales above and below the
/// real axis (and twice the zeros' bound): tall, so that its long edges are far from every zero.
const CERTIFICATE_HEIGHT: f64 = 1.5;

impl<const N: usize, const D: usize, T: Real, Ch: Coupled<N>> Frozen<N, D, T, Ch> {
    /// The lowest `wanted` oscillatory zeros of a non-conservative pose, ascending in `Re w`, and
    /// the number of steps they were followed in, when following and the certificate succeed.
    pub(super) fn followed_zeros(&self, wanted: usize) -> Option<([Complex<T>; MAX_ZEROS], usize)> {
        if wanted == 0 || wanted > MAX_ZEROS {
            return None;
        }
        let pose = &self.pose;
        let mut rigid = Pose::rigid_of(pose.angles, T::ZERO);
        rigid.rates[0] = pose.rates[0];
        let reference = Frozen::<N, D, T, Ch>::at(&rigid, self.payload);
        let counting = Counting::new(&reference);
        if counting.floor.count != usize::from(base_slides::<N, Ch>()) {
            return None; // a mode of the conservative pose diverging
        }
        let mut start = [Root { at: T::ZERO, slope: T::NAN }; MAX_ZEROS];
        // Starts need not be exact: the secant method refines them at the pose, its first step
        // along the conservative pose's slope.
        let starts = start.get_mut(..wanted)?;
        let accuracy = Accuracy::Estimate(T::START_TOLERANCE);
        let from = counting.frequencies(starts, |_| accuracy).ok()?;
        // The next zero places the certificate's right edge: the conservative pose's lies above
        // a probe well clear of the last wanted one, or where it is nearer, is estimated (at most
        // once).
        let last_start = starts.last()?.at;
        let clearance = c::<T>(CLEARANCE) * self.scale;
        let clear = counting.clear_above((wanted, last_start), from, clearance);
        let mut next_start = None;

        // Followed along the path that turns the relative rates and accelerations on.
        let scale = self.scale;
        // The pose at fraction `t` of the path (the pose's own at its end).
        let along = |t: T| {
            let mut p = *pose;
            for r in p.rates.iter_mut().skip(1) {
                *r *= t;
            }
            p.accelerations = p.accelerations.map(|e| e * t);
            Frozen::<N, D, T, Ch>::at(&p, self.payload)
        };
        // Every secant's first step along the conservative pose's slope (near enough where the
        // steps are small), where the precision allows it.
        let first_slope =
            |root: &Root<T>| Complex::new(if T::FOLLOW_ALONG_SLOPE { root.slope } else { T::NAN }, T::ZERO);
        let zero = Complex::new(T::ZERO, T::ZERO);
        for steps in FOLLOWING_STEPS {
            let mut zeros = [zero; MAX_ZEROS];
            for (z, root) in zeros.iter_mut().zip(start.iter().take(wanted)) {
                *z = Complex::new(root.at, T::ZERO);
            }
            let followed = (1..=steps).all(|i| {
                let step_at = (i < steps).then(|| along(T::from_usize(i) / T::from_usize(steps)));
                let frozen = step_at.as_ref().unwrap_or(self);
                let f = |w: Complex<T>| frozen.characteristic(w);
                zeros.iter_mut().zip(start.iter()).take(wanted).all(|(z, root)| {
                    secant(&f, *z, first_slope(root), scale).map(|found| *z = found).is_some()
                })
            });
            if !followed {
                continue;
            }
            // Where the next zero lies, give or take, with the next taken to move no farther
            // than [`NEXT_MOVES`] times as far as the followed ones did: above the clear probe;
            // where that comes too near the last found zero, at the conservative pose's
            // estimate; where that is not well clear either, where it is followed to at the pose.
            let moved =
                zeros.iter().zip(start.iter()).take(wanted).fold(T::ZERO, |m, (z, root)| {
                    m.max(Scalar::magnitude(*z - Complex::new(root.at, T::ZERO)))
                });
            let moves = c::<T>(NEXT_MOVES) * moved;
            let last = zeros.iter().take(wanted).fold(T::NEG_INFINITY, |m, z| m.max(z.re));
            let below_next = clear.map(|p| p.at - moves).filter(|&at| at - last >= T::HALF * clearance);
            let next = if let Some(at) = below_next {
                (at, T::ZERO)
            } else {
                let estimate = match next_start {
                    Some(estimate) => estimate,
                    None => counting.next_frequency(wanted, from, accuracy).ok()?.0,
                };
                next_start = Some(estimate);
                let uncertain = moves + T::START_TOLERANCE * estimate.at;
                if uncertain <= c::<T>(NEXT_UNCERTAINTY) * (estimate.at - last) {
                    (estimate.at, uncertain)
                } else {
                    let f = |w: Complex<T>| self.characteristic(w);
                    let start = Complex::new(estimate.at, T::ZERO);
                    let Some(z) = secant(&f, start, first_slope(&estimate), scale) else {
                        continue;
                    };
                    (z.re, T::ZERO)
                }
            };
            if let Some(certified) = self.certify(wanted, zeros, next) {
                return Some((certified, steps));
            }
        }
        None
    }

    /// `zeros` (the `wanted` followed zeros) sorted, when they are distinct and the
    /// characteristic function winds around them and no other zero. `next` is where the next
    /// zero lies on the real axis, give or take its second element (no nearer than their
    /// difference): the rectangle's right edge runs between it and the last found zero.
    fn certify(
        &self,
        wanted: usize,
        mut zeros: [Complex<T>; MAX_ZEROS],
        (next, uncertain): (T, T),
    ) -> Option<[Complex<T>; MAX_ZEROS]> {
        let scale = self.scale;
        let f = |w: Complex<T>| self.characteristic(w);
        let found = zeros.get_mut(..wanted)?;
        sort_by(found, |a, b| a.re < b.re);
        // Distinct: two starts that converged to one zero leave another unfound.
        let resolution = T::RESOLUTION * scale;
        for i in 1..found.len() {
            if Scalar::magnitude(found[i] - found[i - 1]) <= resolution {
                return None;
            }
        }
        let last = *found.get(wanted.checked_sub(1)?)?;
        let right = T::HALF * (last.re + next);
        // The least distance of the right edge from the last found zero and from the next.
        let gap = T::TWO * (right - last.re).min(next - uncertain - right);
        let height = found.iter().fold(T::ZERO, |h, z| h.max(z.im.abs()));
        let bound = imaginary_bound(&self.pose, scale).max(height);
        let b = (c::<T>(CERTIFICATE_HEIGHT) * scale).max(T::TWO * bound);
        // The found zeros must lie clear of the imaginary axis, in the right half of the
        // rectangle below (a mirror image found in place of its zero is the same mode, and would
        // let another go missing) and right of the left edge of the one after it.
        let left = T::HALF * found[0].re;
        if gap <= resolution || left <= T::ZERO {
            return None;
        }
        // Away from the real axis the characteristic function grows as
        // `exp(|Im w| sum_k l_k / c_k)` and turns as `exp(-+i Re w sum_k l_k / c_k)` (each link's
        // `cos(k_k l_k)` and `sin(k_k l_k)`, with `k_k -> w / c_k`): its exponential type, which the
        // windings take out so that their samples need resolve only the rest.
        let growth = Constants::<N, T>::of::<Ch>().exponential_type();
        let sampling = c::<T>(SAMPLING);
        // The found zeros are distinct zeros inside each rectangle below: a winding of exactly
        // theirs leaves no other. (Dividing them out would change nothing: the argument principle
        // counts zeros less poles.)
        // First around the rectangle `[-right, right] x [-b, b]`, symmetric about the imaginary
        // axis, from its right half alone (the characteristic function is real in `i w`, so that
        // `f(-conj w) = conj f(w)`): it winds `2 n + m` times, `n` the zeros with
        // `0 < Re w < right` and `m` those on the imaginary axis, so that a winding of
        // `2 wanted` leaves neither a missed zero nor one on the axis.
        // Each edge sampled at `SAMPLING` of the distance the nearest zero keeps from it (see
        // below): from the horizontal edges the band `|Im w| <= bound`, from the right edge the
        // M-th and next zeros, half a gap to the side, and the band above or below.
        let clear = |w: Complex<T>, across: T| across.hypot((w.im.abs() - bound).max(T::ZERO));
        let step = |w: Complex<T>| sampling * if w.re < right { b - bound } else { clear(w, T::HALF * gap) };
        // (A free base's drift is a zero on the imaginary axis at every pose: its chains go
        // straight to the rectangle below.)
        if !base_slides::<N, Ch>() && mirrored_zeros_inside(&f, right, b, &step, growth) == Some(2 * wanted) {
            return Some(zeros);
        }
        // Where zeros lie on the imaginary axis, around `[w_1 / 2, right]` alone: it winds once
        // per zero inside.
        // Each edge sampled at `SAMPLING` of the distance the nearest zero keeps from it: the
        // found zeros, and outside the band `|Im w| <= bound` no zero at all (a zero that
        // distance from an edge turns the phase between two samples by at most
        // `2 atan(0.4) = 0.76` rad, a pair by 1.5: less than a turn, which the adaptive sampling
        // sees and resolves). The left edge runs at half the lowest frequency, clear of the
        // non-oscillatory zeros on the imaginary axis. The nearest zeros of the right edge are
        // the M-th and next, half a gap to the side; those of the left edge the lowest and the
        // imaginary axis's, `left` to the side.
        let step = |w: Complex<T>| {
            sampling
                * if w.re >= right {
                    clear(w, T::HALF * gap)
                } else if w.re <= left {
                    clear(w, left)
                } else {
                    b - bound
                }
        };
        let inside = zeros_inside(&f, (left, right), (-b, b), &step, growth)?;
        (inside == wanted).then_some(zeros)
    }
}
