//! The free vibrations of a non-conservative pose (relative joint rates, accelerations), followed
//! from the conservative pose's and certified by one count in the complex plane.
//!
//! Relative rates and accelerations make the frozen system non-conservative, its eigenvalues
//! complex and no inertia count applies. They perturb the conservative pose with the same angles
//! turning rigidly at the base joint's rate, whose frequencies the count isolates exactly and
//! regula falsi estimates ([`counted_frequencies`]). From each of those, the secant method
//! converges to the zero of the characteristic function it has moved to. The result is certified by the argument principle:
//! the characteristic function is real in `i w`, so `f(-conj w) = conj f(w)`, and its winding
//! around the rectangle `[-reach, reach] x [-b, b]`, symmetric about the imaginary axis and with
//! its right edge midway between the last wanted zero and the next, follows from the right half of
//! the edge alone. With the found zeros and their mirror images divided out a winding of zero
//! proves that no oscillatory zero is missed below `reach` and none lies on the imaginary axis.
//! Where it is not zero (a zero on the axis; a free base's drift is one at every pose, so its
//! chains go there directly), the rectangle `[w_1 / 2, reach] x [-b, b]` is wound instead (the
//! found zeros divided out, the winding zero). The rectangle is tall (`b` at least 1.5 times the
//! spectral scale, well beyond the zeros' bound), so its long edges see a smooth phase and need
//! few samples. Where any step fails (a zero followed to a neighbour's, a count that disagrees), the
//! caller searches the complex plane instead.

use super::*;

/// The lowest `wanted` oscillatory zeros of a non-conservative pose, ascending in `Re w`, and the
/// number of steps they were followed in, when following and the certificate succeed.
pub(super) fn followed_zeros<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
    wanted: usize,
) -> Option<([Complex<Real>; MAX_ZEROS], usize)> {
    if wanted == 0 || wanted + 1 > MAX_ZEROS {
        return None;
    }
    let mut rigid = Pose::rigid_of(pose.angles, 0.0);
    rigid.rates[0] = pose.rates[0];
    let reference = Ch::coefficients(&rigid);
    if diverging_count::<N, Ch>(&reference) != 0 {
        return None;
    }
    // One zero beyond the wanted ones places the certificate's right edge.
    let mut start = [0.0; MAX_ZEROS];
    // Starts need not be exact: the secant method refines them at the pose.
    let starts = start.get_mut(..=wanted)?;
    counted_frequencies::<N, D, Ch>(&reference, starts, Accuracy::Estimate(START_TOLERANCE)).ok()?;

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
    for steps in [1, 4, 16] {
        let mut zeros = [Complex::new(0.0, 0.0); MAX_ZEROS];
        for (z, &w) in zeros.iter_mut().zip(start.iter().take(wanted + 1)) {
            *z = Complex::new(w, 0.0);
        }
        let followed = (1..=steps).all(|i| {
            let co = at(i as Real / steps as Real);
            let f = |w: Complex<Real>| characteristic::<N, D, Ch>(&co, w);
            zeros.iter_mut().take(wanted + 1).all(|z| secant(&f, *z, scale).map(|w| *z = w).is_some())
        });
        if followed && let Some(certified) = certify::<N, D, Ch>(pose, co, wanted, scale, zeros) {
            return Some((certified, steps));
        }
    }
    None
}

/// `zeros` (the `wanted + 1` followed zeros) sorted, when they are distinct and the winding number
/// of the characteristic function around the lowest `wanted` of them is `wanted`: that of the
/// function with them divided out is zero.
fn certify<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
    wanted: usize,
    scale: Real,
    mut zeros: [Complex<Real>; MAX_ZEROS],
) -> Option<[Complex<Real>; MAX_ZEROS]> {
    let f = |w: Complex<Real>| characteristic::<N, D, Ch>(co, w);
    let found = zeros.get_mut(..=wanted)?;
    sort_by(found, |a, b| a.re < b.re);
    // Distinct: two starts that converged to one zero leave another unfound.
    let resolution = RESOLUTION * scale;
    for i in 1..found.len() {
        if Scalar::magnitude(found[i] - found[i - 1]) <= resolution {
            return None;
        }
    }
    let (&last, &next) = (found.get(wanted.checked_sub(1)?)?, found.get(wanted)?);
    let gap = next.re - last.re;
    let height = found.iter().fold(0.0, |h: Real, z| h.max(z.im.abs()));
    let bound = imaginary_bound(pose, scale).max(height);
    let b = (1.5 * scale).max(2.0 * bound);
    if gap <= resolution {
        return None;
    }
    let inner = found.get(..wanted)?;
    let right = 0.5 * (last.re + next.re);
    // First around the rectangle `[-right, right] x [-b, b]`, symmetric about the imaginary axis,
    // from its right half alone (the characteristic function is real in `i w`, so that
    // `f(-conj w) = conj f(w)`), with the found zeros and their mirror images divided out: the
    // rest winds `2 n + m` times, `n` the zeros missed with `0 < Re w < right` and `m` those on
    // the imaginary axis, so that a winding of zero leaves neither.
    let mirrored = |w: Complex<Real>| {
        inner.iter().fold(f(w), |acc, z| acc / ((w - z) * (w + z.conj()) / (scale * scale)))
    };
    // Each edge sampled at half the distance the nearest zero keeps from it (see below): on the
    // right edge the M-th and next, half a gap away, on the others the band `|Im w| <= bound`.
    let step = |w: Complex<Real>| 0.5 * (w.im.abs() - bound).max(0.5 * gap).min(b - bound);
    // (A free base's drift is a zero on the imaginary axis at every pose: its chains go straight
    // to the rectangle below.)
    if !base_slides::<N, Ch>() && mirrored_zeros_inside(&mirrored, right, b, &step) == Some(0) {
        return Some(zeros);
    }
    // Where zeros lie on the imaginary axis, around `[w_1 / 2, right]` alone.
    // The found zeros divided out (each factor scaled to stay in range): the rest winds zero
    // times exactly when no other zero is inside, and its phase is smooth along the edges.
    let rest = |w: Complex<Real>| inner.iter().fold(f(w), |acc, z| acc / ((w - z) / scale));
    // Each edge sampled at half the distance the nearest zero keeps from it: the found zeros,
    // and outside the band `|Im w| <= bound` no zero at all (a pair of zeros that distance from
    // an edge turns the phase between two samples by at most 1 rad, which the adaptive sampling
    // resolves). The left edge runs at half the lowest frequency, clear of the non-oscillatory
    // zeros on the imaginary axis.
    let left = 0.5 * found[0].re;
    // Near the real axis the nearest zeros of the right edge are the M-th and next, half a gap
    // away; those of the left edge the lowest and the imaginary axis's, `left` away.
    let near = |w: Complex<Real>| if w.re - left > right - w.re { 0.5 * gap } else { left };
    let step = |w: Complex<Real>| 0.5 * (w.im.abs() - bound).max(near(w)).min(b - bound);
    let inside = zeros_inside(&rest, (left, right), (-b, b), &step)?;
    (inside == 0).then_some(zeros)
}
