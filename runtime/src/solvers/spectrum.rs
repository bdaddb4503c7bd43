//! Eigenvalues, none missed and none spurious.
//!
//! For a self-adjoint boundary problem the eigen-parameter is `lambda = w^2`. A counting function
//! `J(lambda)` (the number of eigenvalues strictly below `lambda`, from the Wittrick-Williams
//! theorem) isolates the n-th eigenvalue by bisection; a sign change of the (entire)
//! characteristic determinant inside the isolating bracket then refines it by the Anderson-Bjoerck
//! variant of regula falsi.
//!
//! Where the eigenvalues are complex (the coupled chain, gyroscopic and, at a frozen pose with
//! relative joint rates, non-conservative), [`zeros_in`] finds every zero of an analytic
//! determinant in a rectangle of the complex `w` plane by the argument principle: the winding
//! number of the determinant along the rectangle's edge counts the zeros inside, bisection
//! isolates them, and Newton's method refines each.

use super::consts::PI;

use super::Real;
use super::basis::{Scalar, float};
use super::precision::{CLUSTER, CONVERGED, NEWTON_STEP, SECANT_START};
use crate::{Complex, Error};

/// The relative width of a bracket refined to the last bit.
pub const FULL_PRECISION: Real = 4.0 * Real::EPSILON;

/// Iteration budget of every search loop.
const MAX_STEPS: usize = 400;

/// How far [`nth_eigenvalue`] refines an eigenvalue.
#[derive(Clone, Copy, Debug)]
pub enum Accuracy {
    /// Until a bracket this narrow (relative) holds it ([`FULL_PRECISION`]: to the last bit).
    Bracket(Real),
    /// Until an iterate moves by less than this (relative): an estimate, for a start that a
    /// later step refines and checks.
    Estimate(Real),
}

/// The `n`-th eigenvalue (0-based, ascending, counted from the most negative), given the counting
/// function `count(lambda) = #{eigenvalues < lambda}` and the characteristic function whose
/// simple zeros are the eigenvalues. `lo` is a value with `count(lo) <= n` (a hint: it is lowered
/// until that holds), `scale` a positive magnitude to start the upper search from; the result is
/// refined as `accuracy` says. Returns the eigenvalue and, where a bracket isolated it, that
/// bracket's upper end (`count` there is `n + 1`: where the next search may start, clear of
/// this eigenvalue).
pub fn nth_eigenvalue(
    count: impl Fn(Real) -> usize,
    characteristic: impl Fn(Real) -> Real,
    n: usize,
    mut lo: Real,
    scale: Real,
    accuracy: Accuracy,
) -> Result<(Real, Option<Real>), Error> {
    let mut step = scale.abs().max(Real::MIN_POSITIVE);
    let mut steps = 0;
    // Every count is taken once: each costs a factorisation.
    let mut c_lo = count(lo);
    while c_lo > n {
        lo -= step;
        step *= 2.0;
        steps += 1;
        if steps > MAX_STEPS || !lo.is_finite() {
            return Err(Error::NoConvergence);
        }
        c_lo = count(lo);
    }
    let mut step = scale.abs().max(Real::MIN_POSITIVE);
    let mut hi = lo + step;
    let mut c_hi = count(hi);
    while c_hi <= n {
        (lo, c_lo) = (hi, c_hi);
        step *= 2.0;
        hi += step;
        steps += 1;
        if steps > MAX_STEPS || !hi.is_finite() {
            return Err(Error::NoConvergence);
        }
        c_hi = count(hi);
    }
    // Now count(lo) <= n < count(hi). Shrink until the bracket holds eigenvalue n alone.
    while c_lo != n || c_hi != n + 1 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return Ok((mid, None)); // coincident eigenvalues, resolved to the last bit
        }
        let c = count(mid);
        if c > n {
            hi = mid;
            c_hi = c;
        } else {
            lo = mid;
            c_lo = c;
        }
        steps += 1;
        if steps > MAX_STEPS {
            return Err(Error::NoConvergence);
        }
    }
    Ok((refine(&count, &characteristic, n, lo, hi, accuracy), Some(hi)))
}

/// Regula falsi with the Anderson-Bjoerck correction on the characteristic function inside an
/// isolating bracket, with a bisection on the count wherever the determinant gives no sign
/// change; done when the bracket is within the tolerance of the eigenvalue, or for an estimate
/// when an iterate moved by less than it.
fn refine(
    count: &impl Fn(Real) -> usize,
    characteristic: &impl Fn(Real) -> Real,
    n: usize,
    mut a: Real,
    mut b: Real,
    accuracy: Accuracy,
) -> Real {
    let (tolerance, estimate) = match accuracy {
        Accuracy::Bracket(t) => (t, false),
        Accuracy::Estimate(t) => (t, true),
    };
    let (mut fa, mut fb) = (characteristic(a), characteristic(b));
    let mut side = 0i8;
    let mut previous = Real::NAN;
    for _ in 0..MAX_STEPS {
        if b - a <= tolerance * a.abs().max(b.abs()) {
            break;
        }
        let sign_change = fa.is_finite() && fb.is_finite() && fa.signum() != fb.signum();
        let x = if sign_change {
            let x = (a * fb - b * fa) / (fb - fa);
            // At least half the tolerance inside either end (Dekker's safeguard): once the
            // iterate has converged, the next step lands across the eigenvalue and closes the
            // bracket, instead of creeping up to it from one side.
            let margin = 0.5 * tolerance * a.abs().max(b.abs());
            if x > a && x < b { x.max(a + margin).min(b - margin) } else { 0.5 * (a + b) }
        } else {
            0.5 * (a + b)
        };
        if estimate && (x - previous).abs() <= tolerance * x.abs() {
            return x;
        }
        previous = x;
        let fx = characteristic(x);
        if fx == 0.0 {
            return x;
        }
        // The bracket holds one eigenvalue, the one zero of the (entire) characteristic function:
        // where its ends differ in sign, the sign at `x` tells the side; otherwise the count does
        // (the eigenvalue lies where it jumps n -> n + 1).
        let above = if sign_change && fx.is_finite() { fx.signum() == fb.signum() } else { count(x) > n };
        // An end kept twice in a row has its value scaled down (Anderson-Bjoerck), so that it
        // moves too: superlinear where plain regula falsi would stall on one side.
        let damping = |kept: Real, replaced: Real| {
            let m = 1.0 - fx / replaced;
            if m > 0.0 && m.is_finite() { kept * m } else { kept * 0.5 }
        };
        if above {
            if side == 1 {
                fa = damping(fa, fb);
            }
            b = x;
            fb = fx;
            side = 1;
        } else {
            if side == -1 {
                fb = damping(fb, fa);
            }
            a = x;
            fa = fx;
            side = -1;
        }
    }
    if fa.abs() < fb.abs() { a } else { b }
}

/// Sorts a short slice in place by `before` (insertion sort: a handful of zeros or rates at a
/// time, and unlike `core`'s sorts no check, and so no panic, for an inconsistent order).
pub fn sort_by<T>(v: &mut [T], before: impl Fn(&T, &T) -> bool) {
    for i in 1..v.len() {
        let mut j = i;
        while j > 0 && before(&v[j], &v[j - 1]) {
            v.swap(j, j - 1);
            j -= 1;
        }
    }
}

/// The least `x > lo` at which the monotone predicate `past` holds (to the last bit), given that
/// it fails at `lo`: bracketed by doubling from `hi`, then bisected.
pub fn first_past(past: impl Fn(Real) -> bool, mut lo: Real, mut hi: Real) -> Result<Real, Error> {
    for _ in 0..64 {
        if past(hi) {
            break;
        }
        (lo, hi) = (hi, 2.0 * hi);
    }
    if !past(hi) {
        return Err(Error::NoConvergence);
    }
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return Ok(hi);
        }
        if past(mid) { hi = mid } else { lo = mid }
    }
}

/// The zero of the continuous real `f` in `[a, b]`, where `f(a) = fa` and `f(b)` differ in sign,
/// by bisection to the last bit.
pub fn bisect_sign_change(f: impl Fn(Real) -> Real, mut a: Real, mut b: Real, mut fa: Real) -> Real {
    for _ in 0..MAX_STEPS {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let fm = f(m);
        if fm.signum() == fa.signum() {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// A rectangle `[re.0, re.1] x [im.0, im.1]` of the complex plane.
#[derive(Clone, Copy, Debug)]
struct Rect {
    re: (Real, Real),
    im: (Real, Real),
}

impl Rect {
    fn size(&self) -> Real {
        (self.re.1 - self.re.0).max(self.im.1 - self.im.0)
    }
    fn center(&self) -> Complex<Real> {
        Complex::new(0.5 * (self.re.0 + self.re.1), 0.5 * (self.im.0 + self.im.1))
    }
    fn contains(&self, w: Complex<Real>) -> bool {
        w.re >= self.re.0 && w.re < self.re.1 && w.im >= self.im.0 && w.im < self.im.1
    }
    /// The two parts across the longer side, cut at fraction `cut` (off the middle, so that a
    /// zero on a symmetric split line is unlikely).
    fn halves(&self, cut: Real) -> (Rect, Rect) {
        if self.re.1 - self.re.0 >= self.im.1 - self.im.0 {
            let m = self.re.0 + cut * (self.re.1 - self.re.0);
            (Rect { re: (self.re.0, m), ..*self }, Rect { re: (m, self.re.1), ..*self })
        } else {
            let m = self.im.0 + cut * (self.im.1 - self.im.0);
            (Rect { im: (self.im.0, m), ..*self }, Rect { im: (m, self.im.1), ..*self })
        }
    }
}

/// Phase of `z`.
fn arg(z: Complex<Real>) -> Real {
    float::atan2(z.im, z.re)
}

/// The change of `arg f` from `a` to `b`, sampled finely enough that each step turns by less
/// than `pi / 8` while `|f|` changes by less than a factor `e`; `None` where a zero sits on the
/// segment (or too close to resolve).
fn phase_change(
    f: &impl Fn(Complex<Real>) -> Complex<Real>,
    a: Complex<Real>,
    b: Complex<Real>,
    fa: Complex<Real>,
    fb: Complex<Real>,
    depth: u32,
) -> Option<Real> {
    let ratio = fb / fa;
    let turn = arg(ratio);
    let stretch = Scalar::magnitude(ratio);
    if turn.abs() < PI / 4.0 && stretch < 4.0 && stretch > 0.25 {
        return Some(turn);
    }
    if depth == 0 {
        return None;
    }
    let m = (a + b) * 0.5;
    let fm = f(m);
    if !(fm.re.is_finite() && fm.im.is_finite()) || Scalar::magnitude(fm) == 0.0 {
        return None;
    }
    Some(phase_change(f, a, m, fa, fm, depth - 1)? + phase_change(f, m, b, fm, fb, depth - 1)?)
}

/// The number of zeros of the analytic `f` inside `r` (the winding number of `f` along its edge),
/// sampling each edge at least every `step` before refining adaptively: two zeros passed between
/// two samples would turn the phase by a full turn and go unseen, so `step` must be below the
/// distance of the zeros from the edges that the caller keeps.
fn count(f: &impl Fn(Complex<Real>) -> Complex<Real>, r: &Rect, step: Real) -> Option<usize> {
    let step = step.max(r.size() * 1e-6);
    winding(f, r, &|_| step, 16)
}

/// [`count`] with a sampling step that varies along the edge: `step(w)` is the step allowed
/// at `w` (a fraction of the distance from `w` of the nearest zero the caller allows), and at
/// least `least` samples per edge.
fn winding(
    f: &impl Fn(Complex<Real>) -> Complex<Real>,
    r: &Rect,
    step: &impl Fn(Complex<Real>) -> Real,
    least: u32,
) -> Option<usize> {
    let corners = [
        Complex::new(r.re.0, r.im.0),
        Complex::new(r.re.1, r.im.0),
        Complex::new(r.re.1, r.im.1),
        Complex::new(r.re.0, r.im.1),
    ];
    let mut total = 0.0;
    for e in 0..4 {
        total += edge_phase(f, corners[e], corners[(e + 1) % 4], step, least)?;
    }
    whole_turns(total / (2.0 * PI))
}

/// The change of `arg f` along the segment from `p` to `q`, sampled at least every `step(w)` and
/// `least` times, refined adaptively ([`phase_change`]); `None` where a zero is on it or too near.
fn edge_phase(
    f: &impl Fn(Complex<Real>) -> Complex<Real>,
    p: Complex<Real>,
    q: Complex<Real>,
    step: &impl Fn(Complex<Real>) -> Real,
    least: u32,
) -> Option<Real> {
    let length = Scalar::magnitude(q - p);
    let (mut t, mut a) = (0.0, p);
    let mut fa = f(a);
    let mut total = 0.0;
    while t < length {
        // The step allowed at both ends of the next segment, and at least `least` per edge.
        let h0 = step(a).min(length / least as Real);
        let h = h0.min(step(p + (q - p) * ((t + h0) / length).min(1.0)));
        t = (t + h).min(length);
        let b = if t >= length { q } else { p + (q - p) * (t / length) };
        let fb = f(b);
        if !(fb.re.is_finite() && fb.im.is_finite()) || Scalar::magnitude(fb) == 0.0 {
            return None;
        }
        total += phase_change(f, a, b, fa, fb, 40)?;
        a = b;
        fa = fb;
    }
    Some(total)
}

/// `turns` as a whole number of turns, `None` where it is not one (a zero too near an edge).
fn whole_turns(turns: Real) -> Option<usize> {
    let rounded = float::floor(turns + 0.5);
    if (turns - rounded).abs() > 0.1 || rounded < 0.0 {
        return None;
    }
    Some(rounded as usize)
}

/// The winding number of `f` around the rectangle `[-right, right] x [-height, height]`, for an
/// `f` with the mirror symmetry `f(-conj w) = conj f(w)` about the imaginary axis, from its right
/// half alone: the left half's phase change equals the right half's, so that the whole turns by
/// twice the change of `arg f` from `-i height` along the bottom, right and top edges to
/// `i height`. It counts `2 n + m`, with `n` the zeros of positive real part inside and `m`
/// those on the imaginary axis. Sampled as [`zeros_inside`] samples; `None` where an edge passes
/// through or too near a zero.
pub fn mirrored_zeros_inside(
    f: &impl Fn(Complex<Real>) -> Complex<Real>,
    right: Real,
    height: Real,
    step: &impl Fn(Complex<Real>) -> Real,
) -> Option<usize> {
    let corners = [
        Complex::new(0.0, -height),
        Complex::new(right, -height),
        Complex::new(right, height),
        Complex::new(0.0, height),
    ];
    let mut total = 0.0;
    for e in 0..3 {
        total += edge_phase(f, corners[e], corners[e + 1], step, 4)?;
    }
    whole_turns(total / PI)
}

/// The number of zeros of the analytic `f` in `re x im`, the edges sampled at least every
/// `step(w)` at `w` (below the distance from `w` of every zero, see `count`); `None` where an
/// edge passes through a zero or too near one to resolve.
pub fn zeros_inside(
    f: &impl Fn(Complex<Real>) -> Complex<Real>,
    re: (Real, Real),
    im: (Real, Real),
    step: &impl Fn(Complex<Real>) -> Real,
) -> Option<usize> {
    winding(f, &Rect { re, im }, step, 4)
}

/// The zero of the analytic `f` next to `start` by the secant method (one evaluation per step),
/// `Some` if it settles to `1e-14` of `scale`.
pub fn secant(
    f: &impl Fn(Complex<Real>) -> Complex<Real>,
    start: Complex<Real>,
    scale: Real,
) -> Option<Complex<Real>> {
    let (mut w0, mut w1) = (start, start + Complex::new(SECANT_START * scale, 0.0));
    let (mut f0, mut f1) = (f(w0), f(w1));
    for _ in 0..40 {
        if Scalar::magnitude(f1) == 0.0 {
            return Some(w1);
        }
        let slope = (f1 - f0) / (w1 - w0);
        if Scalar::magnitude(slope) == 0.0 || !(slope.re.is_finite() && slope.im.is_finite()) {
            return None;
        }
        let dw = f1 / slope;
        (w0, f0) = (w1, f1);
        w1 -= dw;
        if Scalar::magnitude(dw) <= CONVERGED * scale {
            return Some(w1);
        }
        f1 = f(w1);
    }
    None
}

/// Newton's method from `start` with a central-difference derivative; `Some` if it settles.
fn newton(
    f: &impl Fn(Complex<Real>) -> Complex<Real>,
    start: Complex<Real>,
    step: Real,
    scale: Real,
) -> Option<Complex<Real>> {
    let mut w = start;
    for _ in 0..80 {
        let fw = f(w);
        if Scalar::magnitude(fw) == 0.0 {
            return Some(w);
        }
        let h = Complex::new(step, 0.0);
        let slope = (f(w + h) - f(w - h)) / (h * 2.0);
        if Scalar::magnitude(slope) == 0.0 {
            return None;
        }
        let dw = fw / slope;
        w -= dw;
        if Scalar::magnitude(dw) <= CONVERGED * scale {
            return Some(w);
        }
    }
    None
}

/// Every zero (with multiplicity) of the analytic `f` in `re x im`, sorted by `Re w`, into `out`;
/// returns how many zeros there are (more than `out.len()` means `out` holds only some of them:
/// the caller sizes the rectangle). Edges are first sampled every `step` (see `count`).
pub fn zeros_in(
    f: &impl Fn(Complex<Real>) -> Complex<Real>,
    re: (Real, Real),
    im: (Real, Real),
    step: Real,
    out: &mut [Complex<Real>],
) -> Result<usize, Error> {
    let scale = (re.1 - re.0).abs().max((im.1 - im.0).abs());
    let tiny = CLUSTER * scale;
    // A rectangle whose edge passes through a zero is enlarged a little and tried again.
    let mut whole = Rect { re, im };
    let mut total = None;
    for k in 0..8 {
        total = count(f, &whole, step);
        if total.is_some() {
            break;
        }
        let grow = 1e-4 * scale * (k + 1) as Real;
        whole = Rect {
            re: (whole.re.0 - grow, whole.re.1 + 1.7 * grow),
            im: (whole.im.0 - 1.3 * grow, whole.im.1 + grow),
        };
    }
    let total = total.ok_or(Error::NoConvergence)?;
    let mut found = 0;
    let mut stack = [(whole, 0usize); 128];
    stack[0] = (whole, total);
    let mut top = 1;
    let mut steps = 0;
    while top > 0 {
        top -= 1;
        let Some(&(r, n)) = stack.get(top) else { return Err(Error::NoConvergence) };
        steps += 1;
        if n == 0 {
            continue;
        }
        if steps > 20_000 {
            return Err(Error::NoConvergence);
        }
        if n == 1 {
            let c = r.center();
            let step = NEWTON_STEP * r.size().max(1e-3 * Scalar::magnitude(c)).max(tiny);
            if let Some(w) = newton(f, c, step, scale)
                && r.contains(w)
            {
                if found < out.len() {
                    out[found] = w;
                }
                found += 1;
                continue;
            }
        }
        if r.size() < tiny {
            // A multiple zero (or a cluster closer than the resolution): its centre, n times.
            for _ in 0..n {
                if found < out.len() {
                    out[found] = r.center();
                }
                found += 1;
            }
            continue;
        }
        // A cut through (or too near) a zero cannot be counted: cut elsewhere.
        let split = [0.513_7, 0.461_1, 0.557_3, 0.389_9].iter().find_map(|&cut| {
            let (first, second) = r.halves(cut);
            count(f, &first, step).map(|n1| (first, second, n1))
        });
        let (first, second, n1) = split.ok_or(Error::NoConvergence)?;
        if n1 > n {
            return Err(Error::NoConvergence);
        }
        let Some(slots) = stack.get_mut(top..top + 2) else { return Err(Error::NoConvergence) };
        slots[0] = (first, n1);
        slots[1] = (second, n - n1);
        top += 2;
    }
    let kept = found.min(out.len());
    sort_by(&mut out[..kept], |a, b| a.re < b.re);
    Ok(found)
}

// The unit tests check the algorithms at double precision's tolerances.
double_precision_tests! {
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_each_eigenvalue_of_a_known_spectrum_in_order() {
        // Eigenvalues lambda_n = ((2n + 1) pi / 2)^2 - 3, shifted below zero for n = 0 when it is.
        let shift = 3.0;
        let count = |lam: Real| {
            let z = lam + shift;
            if z <= 0.0 { 0 } else { float::floor(float::sqrt(z) / PI + 0.5) as usize }
        };
        let characteristic = |lam: Real| float::cos(float::sqrt((lam + shift).max(0.0)));
        for n in 0..20 {
            let exact = ((2 * n + 1) as Real * PI / 2.0).powi(2) - shift;
            let (got, _) =
                nth_eigenvalue(count, characteristic, n, -10.0, 1.0, Accuracy::Bracket(FULL_PRECISION)).unwrap();
            assert!((got - exact).abs() <= 1e-13 * exact.abs().max(1.0), "n = {n}: {got} vs {exact}");
        }
    }

    #[test]
    fn the_winding_count_sees_a_zero_left_out_of_those_divided_out() {
        // sin(pi w) has the zeros 1, 2, 3 in (0.5, 3.5) x (-1, 1).
        let f = |w: Complex<Real>| {
            let (x, y) = (PI * w.re, PI * w.im);
            Complex::new(float::sin(x) * float::cosh(y), float::cos(x) * float::sinh(y))
        };
        let step = |_: Complex<Real>| 0.1;
        let divided =
            |zeros: &'static [Real]| move |w: Complex<Real>| zeros.iter().fold(f(w), |acc, &z| acc / (w - z));
        assert_eq!(zeros_inside(&f, (0.5, 3.5), (-1.0, 1.0), &step), Some(3));
        assert_eq!(zeros_inside(&divided(&[1.0, 2.0, 3.0]), (0.5, 3.5), (-1.0, 1.0), &step), Some(0));
        assert_eq!(zeros_inside(&divided(&[1.0, 3.0]), (0.5, 3.5), (-1.0, 1.0), &step), Some(1));
        // A zero divided out that is not one: a pole inside, seen as a winding of -1 (refused).
        assert_eq!(zeros_inside(&divided(&[1.0, 2.0, 3.0, 2.5]), (0.5, 3.5), (-1.0, 1.0), &step), None);
    }

    #[test]
    fn the_mirrored_count_takes_twice_the_right_half_and_the_axis_once() {
        // A real polynomial in i w: zeros at +-1, +-2 and on the imaginary axis at w = 0.5 i.
        let f = |w: Complex<Real>| {
            let iw = Complex::new(-w.im, w.re);
            (w * w - 1.0) * (w * w - 4.0) * (iw + Complex::new(0.5, 0.0))
        };
        let step = |_: Complex<Real>| 0.1;
        assert_eq!(mirrored_zeros_inside(&f, 3.0, 1.0, &step), Some(5));
        assert_eq!(mirrored_zeros_inside(&f, 1.5, 1.0, &step), Some(3));
        // The axis zero left out of a shorter rectangle.
        assert_eq!(mirrored_zeros_inside(&f, 1.5, 0.4, &step), Some(2));
        // Every zero divided out with its mirror image: none left.
        let divided = |w: Complex<Real>| {
            let iw = Complex::new(-w.im, w.re);
            f(w) / ((w * w - 1.0) * (w * w - 4.0) * (iw + Complex::new(0.5, 0.0)))
        };
        assert_eq!(mirrored_zeros_inside(&divided, 3.0, 1.0, &step), Some(0));
    }

    #[test]
    fn finds_every_zero_of_a_polynomial_with_multiplicity() {
        // (w - 1)(w - 2 - 0.5i)(w - 2 + 0.5i)(w - 3i)^2 (w + 0.5)
        let roots = [
            Complex::new(1.0, 0.0),
            Complex::new(2.0, 0.5),
            Complex::new(2.0, -0.5),
            Complex::new(0.0, 3.0),
            Complex::new(0.0, 3.0),
            Complex::new(-0.5, 0.0),
        ];
        let f = |w: Complex<Real>| roots.iter().fold(Complex::new(1.0, 0.0), |acc, r| acc * (w - r));
        let mut out = [Complex::new(0.0, 0.0); 8];
        assert_eq!(zeros_in(&f, (-0.1, 4.0), (-4.0, 4.0), 0.05, &mut out), Ok(5));
        let want = [
            Complex::new(0.0, 3.0),
            Complex::new(0.0, 3.0),
            Complex::new(1.0, 0.0),
            Complex::new(2.0, -0.5),
            Complex::new(2.0, 0.5),
        ];
        let mut got: [Complex<Real>; 5] = core::array::from_fn(|i| out[i]);
        got.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        for (g, w) in got.iter().zip(want) {
            assert!(Scalar::magnitude(g - w) < 1e-8, "{g} vs {w}");
        }
    }
}
}
