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
const CLEARANCE: Real = 0.25;

/// The certificate's sampling step as a fraction of the distance the nearest zero keeps (see
/// `certify`).
const SAMPLING: Real = 0.8;

/// The lowest `wanted` oscillatory zeros of a non-conservative pose, ascending in `Re w`, and the
/// number of steps they were followed in, when following and the certificate succeed.
pub(super) fn followed_zeros<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
    wanted: usize,
) -> Option<([Complex<Real>; MAX_ZEROS], usize)> {
    if wanted == 0 || wanted > MAX_ZEROS {
        return None;
    }
    let mut rigid = Pose::rigid_of(pose.angles, 0.0);
    rigid.rates[0] = pose.rates[0];
    let reference = Ch::coefficients(&rigid);
    let counting = Counting::new::<Ch>(&reference);
    if counting.floor.count != usize::from(base_slides::<N, Ch>()) {
        return None; // a mode of the conservative pose diverging
    }
    let mut start = [Root { at: 0.0, slope: Real::NAN }; MAX_ZEROS];
    // Starts need not be exact: the secant method refines them at the pose, its first step
    // along the conservative pose's slope.
    let starts = start.get_mut(..wanted)?;
    let accuracy = Accuracy::Estimate(START_TOLERANCE);
    let from = counting.frequencies::<D, Ch>(starts, |_| accuracy).ok()?;
    // The next zero places the certificate's right edge: the conservative pose's lies above a
    // probe well clear of the last wanted one, or where it is nearer, is estimated (at most once).
    let last_start = starts.last()?.at;
    let clearance = CLEARANCE * counting.scale;
    let clear = counting.clear_above::<Ch>((wanted, last_start), from, clearance);
    let mut next_start = None;

    // Followed along the path that turns the relative rates and accelerations on, in one step
    // and, where that lands two starts on one zero (a large perturbation), in more.
    let scale = spectral_scale::<N, Ch>(co);
    // The coefficients at fraction `t` of the path (the pose's own at its end).
    let at = |t: Real| {
        if t >= 1.0 {
            return *co;
        }
        let mut p = *pose;
        for r in p.rates.iter_mut().skip(1) {
            *r *= t;
        }
        p.accelerations = p.accelerations.map(|e| e * t);
        Ch::coefficients(&p)
    };
    // Every secant's first step along the conservative pose's slope (near enough where the steps
    // are small), where the precision allows it.
    let first_slope = |root: &Root| Complex::new(if FOLLOW_ALONG_SLOPE { root.slope } else { Real::NAN }, 0.0);
    for steps in [1, 4, 16] {
        let mut zeros = [Complex::new(0.0, 0.0); MAX_ZEROS];
        for (z, root) in zeros.iter_mut().zip(start.iter().take(wanted)) {
            *z = Complex::new(root.at, 0.0);
        }
        let followed = (1..=steps).all(|i| {
            let co = at(i as Real / steps as Real);
            let f = |w: Complex<Real>| characteristic::<N, D, Ch>(&co, w);
            zeros.iter_mut().zip(start.iter()).take(wanted).all(|(z, root)| {
                secant(&f, *z, first_slope(root), scale).map(|found| *z = found).is_some()
            })
        });
        if !followed {
            continue;
        }
        // Where the next zero lies, give or take, with the next taken to move no farther than
        // twice as far as the followed ones did: above the clear probe; where that comes too near
        // the last found zero, at the conservative pose's estimate; where that is not well clear
        // either, where it is followed to at the pose.
        let moved = zeros.iter().zip(start.iter()).take(wanted).fold(0.0, |m: Real, (z, root)| {
            m.max(Scalar::magnitude(*z - Complex::new(root.at, 0.0)))
        });
        let last = zeros.iter().take(wanted).fold(Real::NEG_INFINITY, |m: Real, z| m.max(z.re));
        let below_next = clear.map(|p| p.at - 2.0 * moved).filter(|&at| at - last >= 0.5 * clearance);
        let next = if let Some(at) = below_next {
            (at, 0.0)
        } else {
            let estimate = match next_start {
                Some(estimate) => estimate,
                None => counting.next_frequency::<D, Ch>(wanted, from, accuracy).ok()?.0,
            };
            next_start = Some(estimate);
            let uncertain = 2.0 * moved + START_TOLERANCE * estimate.at;
            if uncertain <= 0.125 * (estimate.at - last) {
                (estimate.at, uncertain)
            } else {
                let f = |w: Complex<Real>| characteristic::<N, D, Ch>(co, w);
                let Some(z) = secant(&f, Complex::new(estimate.at, 0.0), first_slope(&estimate), scale) else {
                    continue;
                };
                (z.re, 0.0)
            }
        };
        if let Some(certified) = certify::<N, D, Ch>(pose, co, wanted, scale, zeros, next) {
            return Some((certified, steps));
        }
    }
    None
}

/// `zeros` (the `wanted` followed zeros) sorted, when they are distinct and the characteristic
/// function winds around them and no other zero. `next` is where the next zero lies on the real
/// axis, give or take its second element (no nearer than their difference): the rectangle's
/// right edge runs between it and the last found zero.
fn certify<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
    wanted: usize,
    scale: Real,
    mut zeros: [Complex<Real>; MAX_ZEROS],
    (next, uncertain): (Real, Real),
) -> Option<[Complex<Real>; MAX_ZEROS]> {
    let f = |w: Complex<Real>| characteristic::<N, D, Ch>(co, w);
    let found = zeros.get_mut(..wanted)?;
    sort_by(found, |a, b| a.re < b.re);
    // Distinct: two starts that converged to one zero leave another unfound.
    let resolution = RESOLUTION * scale;
    for i in 1..found.len() {
        if Scalar::magnitude(found[i] - found[i - 1]) <= resolution {
            return None;
        }
    }
    let last = *found.get(wanted.checked_sub(1)?)?;
    let right = 0.5 * (last.re + next);
    // The least distance of the right edge from the last found zero and from the next.
    let gap = 2.0 * (right - last.re).min(next - uncertain - right);
    let height = found.iter().fold(0.0, |h: Real, z| h.max(z.im.abs()));
    let bound = imaginary_bound(pose, scale).max(height);
    let b = (1.5 * scale).max(2.0 * bound);
    // The found zeros must lie clear of the imaginary axis, in the right half of the rectangle
    // below (a mirror image found in place of its zero is the same mode, and would let another
    // go missing) and right of the left edge of the one after it.
    let left = 0.5 * found[0].re;
    if gap <= resolution || left <= 0.0 {
        return None;
    }
    let growth = exponential_type::<N, Ch>(co);
    // The found zeros are distinct zeros inside each rectangle below: a winding of exactly
    // theirs leaves no other. (Dividing them out would change nothing: the argument principle
    // counts zeros less poles.)
    // First around the rectangle `[-right, right] x [-b, b]`, symmetric about the imaginary axis,
    // from its right half alone (the characteristic function is real in `i w`, so that
    // `f(-conj w) = conj f(w)`): it winds `2 n + m` times, `n` the zeros with `0 < Re w < right`
    // and `m` those on the imaginary axis, so that a winding of `2 wanted` leaves neither a
    // missed zero nor one on the axis.
    // Each edge sampled at `SAMPLING` of the distance the nearest zero keeps from it (see below): from the
    // horizontal edges the band `|Im w| <= bound`, from the right edge the M-th and next zeros, half
    // a gap to the side, and the band above or below.
    let clear = |w: Complex<Real>, across: Real| float::hypot(across, (w.im.abs() - bound).max(0.0));
    let step = |w: Complex<Real>| SAMPLING * if w.re < right { b - bound } else { clear(w, 0.5 * gap) };
    // (A free base's drift is a zero on the imaginary axis at every pose: its chains go straight
    // to the rectangle below.)
    if !base_slides::<N, Ch>() && mirrored_zeros_inside(&f, right, b, &step, growth) == Some(2 * wanted) {
        return Some(zeros);
    }
    // Where zeros lie on the imaginary axis, around `[w_1 / 2, right]` alone: it winds once per
    // zero inside.
    // Each edge sampled at `SAMPLING` of the distance the nearest zero keeps from it: the found
    // zeros, and outside the band `|Im w| <= bound` no zero at all (a zero that distance from an
    // edge turns the phase between two samples by at most `2 atan(0.4) = 0.76` rad, a pair by 1.5:
    // less than a turn, which the adaptive sampling sees and resolves). The left edge runs at
    // half the lowest frequency, clear of the non-oscillatory zeros on the imaginary axis.
    // The nearest zeros of the right edge are the M-th and next, half a gap to the side; those of
    // the left edge the lowest and the imaginary axis's, `left` to the side.
    let step = |w: Complex<Real>| {
        SAMPLING * if w.re >= right {
            clear(w, 0.5 * gap)
        } else if w.re <= left {
            clear(w, left)
        } else {
            b - bound
        }
    };
    let inside = zeros_inside(&f, (left, right), (-b, b), &step, growth)?;
    (inside == wanted).then_some(zeros)
}

/// The exponential type of the characteristic function, `sum_k l_k / c_k`: away from the real axis
/// it grows as `exp(|Im w| sum_k l_k / c_k)` and turns as `exp(-+i Re w sum_k l_k / c_k)` (each
/// link's `cos(k_k l_k)` and `sin(k_k l_k)`, with `k_k -> w / c_k`), which the certificate's
/// windings take out so that their samples need resolve only the rest.
fn exponential_type<const N: usize, Ch: Coupled<N>>(co: &Coefficients<N>) -> Real {
    // z = c0 + c2 (i w)^2 + ...: the slope -c2 is 1 / c^2.
    (0..N).map(|k| Ch::LENGTH[k] * float::sqrt((-co.wave_number[k][2]).max(0.0))).sum()
}
