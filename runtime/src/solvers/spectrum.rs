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

use super::basis::Scalar;
use crate::real::c;
use crate::{Complex, Error, Real};

/// The relative width of a bracket refined to the last bit, in units of rounding.
const FULL_PRECISION: f64 = 4.0;

/// Iteration budget of every search loop.
const MAX_STEPS: usize = 400;

/// A phase step, as a fraction of `pi`, below which two samples of an edge resolve its change:
/// at most a quarter turn's half (`pi / 4`) leaves no room for a zero's full turn between them.
const PHASE_STEP: f64 = 0.25;

/// The factor by which the modulus may change between two samples of an edge (its logarithm
/// bounds what a nearby zero can hide, as [`PHASE_STEP`] bounds the phase).
const STRETCH_STEP: f64 = 4.0;

/// How often a phase step is halved before the edge counts as passing through a zero: `2^-40`
/// of the sampling step is below any distance the callers keep from a zero.
const REFINEMENT_DEPTH: u32 = 40;

/// A winding this far (in turns) from a whole number is no count: a zero too near the edge.
const WHOLE_TURN: f64 = 0.1;

/// The finest uniform sampling step, as a fraction of the rectangle's size (a floor for a
/// caller's step; the refinement resolves below it).
const FINEST_STEP: f64 = 1e-6;

/// Samples per edge, at least, of a count with a uniform step ([`zeros_in`]'s subdivisions).
const COUNT_SAMPLES: u32 = 16;

/// Samples per edge, at least, of a count with a step that follows the nearest zero.
const INSIDE_SAMPLES: u32 = 4;

/// Samples per side of the square around a zero found that proves it ([`one_zero_in_square`]).
const SQUARE_SAMPLES: u32 = 3;

/// Iteration budget of the secant method (superlinear: a few steps from the starts it is given).
const SECANT_STEPS: usize = 40;

/// The safety factor on the secant method's own error model before it counts as settled.
const SECANT_SAFETY: f64 = 10.0;

/// Iteration budget of Newton's method from a subdivided rectangle's centre.
const NEWTON_STEPS: usize = 80;

/// Newton's difference step is at least this fraction of the centre's modulus (a rectangle far
/// from the origin has rounding relative to its position, not its size).
const NEWTON_FLOOR: f64 = 1e-3;

/// How often a rectangle whose edge passes through a zero is enlarged before the count gives up.
const ENLARGEMENTS: usize = 8;

/// The enlargement, per attempt, as a fraction of the rectangle's size.
const ENLARGEMENT: f64 = 1e-4;
/// The far edges' steps against the near ones' in an enlargement (right edge against left, bottom
/// against top): unequal and incommensurate, so that no enlargement moves all four edges alike
/// and keeps a zero on one of them.
const ENLARGEMENT_SKEW: (f64, f64) = (1.7, 1.3);

/// The most rectangles pending in the subdivision (its depth-first stack).
const SUBDIVISION_DEPTH: usize = 128;

/// The most rectangles the subdivision visits.
const SUBDIVISIONS: usize = 20_000;

/// Where a rectangle is cut in two, as fractions of its longer side, tried in turn: off the
/// middle, so that a zero on a symmetric split line is unlikely, and unlike each other.
const CUTS: [f64; 4] = [0.513_7, 0.461_1, 0.557_3, 0.389_9];

/// The most evaluations of the function one winding count takes ([`zeros_inside`],
/// [`mirrored_zeros_inside`]): its edges are sampled at the distance of the zeros the caller
/// keeps from them, so that an edge crowded by more zeros than any spectrum the solvers ask for
/// has (an extreme pose) ends the count instead of sampling without end.
const COUNT_EVALUATIONS: usize = 20_000;

/// The most evaluations of the function one search of every zero in a rectangle takes
/// ([`zeros_in`], its subdivisions' counts and Newton's steps together).
const SEARCH_EVALUATIONS: usize = 400_000;

/// `f`, evaluated at most `budget` times: NaN after that, which every count and refinement
/// takes for a failure, so that no search runs without end.
fn budgeted<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    budget: usize,
) -> impl Fn(Complex<T>) -> Complex<T> + '_ {
    let left = core::cell::Cell::new(budget);
    move |w| match left.get().checked_sub(1) {
        Some(n) => {
            left.set(n);
            f(w)
        }
        None => Complex::new(T::NAN, T::NAN),
    }
}

/// How far [`nth_eigenvalue`] refines an eigenvalue.
#[derive(Clone, Copy, Debug)]
pub enum Accuracy<T> {
    /// Until a bracket this narrow (relative) holds it ([`Accuracy::full`]: to the last bit).
    Bracket(T),
    /// Until an iterate moves by less than this fraction of the current bracket's distance from
    /// the isolating bracket's ends (less than the eigenvalue's distance from its neighbours): an
    /// estimate, for a start that a later step refines and checks.
    Estimate(T),
}

impl<T: Real> Accuracy<T> {
    /// A bracket refined to the last bit.
    pub fn full() -> Self {
        Accuracy::Bracket(c::<T>(FULL_PRECISION) * T::EPSILON)
    }
}

/// The counting function at one point, `count = #{eigenvalues < at}`, with the characteristic
/// function's value there where computing the count gave it too (NaN where it did not): the
/// isolating brackets' ends then cost no further evaluation.
#[derive(Clone, Copy, Debug)]
pub struct Probe<T> {
    /// Where.
    pub at: T,
    /// The number of eigenvalues below `at`.
    pub count: usize,
    /// The characteristic function at `at`, or NaN.
    pub value: T,
}

impl<T: Real> Probe<T> {
    /// A count without the characteristic function's value.
    pub fn count(at: T, count: usize) -> Probe<T> {
        Probe { at, count, value: T::NAN }
    }
}

/// An eigenvalue as [`nth_eigenvalue`] finds it, with the probes the next search can start from.
#[derive(Clone, Copy, Debug)]
pub struct Isolated<T> {
    /// The eigenvalue, with the characteristic function's slope there where known.
    pub root: Root<T>,
    /// Where a bracket isolated it, the probe at that bracket's upper end (its count is `n + 1`:
    /// where the next search may start, clear of this eigenvalue).
    pub above: Option<Probe<T>>,
    /// The lowest probe taken whose count exceeds `n + 1` (an upper end for the next search).
    pub beyond: Option<Probe<T>>,
}

/// The `n`-th eigenvalue (0-based, ascending, counted from the most negative), given the counting
/// function `probe` ([`Probe`]) and the characteristic function whose simple zeros are the
/// eigenvalues. `lo` is a probe taken with `lo.count <= n` (a hint: it is lowered until that
/// holds) and `hi`, where there is one, a probe taken with `hi.count > n` above it (otherwise
/// searched for upward from `lo` in steps from `scale`, a positive magnitude); the result is
/// refined as `accuracy` says.
pub fn nth_eigenvalue<T: Real>(
    probe: impl Fn(T) -> Probe<T>,
    characteristic: impl Fn(T) -> T,
    n: usize,
    (mut lo, hi): (Probe<T>, Option<Probe<T>>),
    scale: T,
    accuracy: Accuracy<T>,
) -> Result<Isolated<T>, Error> {
    let mut step = scale.abs().max(T::MIN_POSITIVE);
    let mut steps = 0;
    // Every count is taken once: each costs a factorisation.
    while lo.count > n {
        let at = lo.at - step;
        step *= T::TWO;
        steps += 1;
        if steps > MAX_STEPS || !at.is_finite() {
            return Err(Error::NoConvergence);
        }
        lo = probe(at);
    }
    let mut step = scale.abs().max(T::MIN_POSITIVE);
    let mut hi = match hi {
        Some(hi) if hi.count > n && hi.at > lo.at => hi,
        _ => probe(lo.at + step),
    };
    while hi.count <= n {
        lo = hi;
        step *= T::TWO;
        steps += 1;
        let at = lo.at + step;
        if steps > MAX_STEPS || !at.is_finite() {
            return Err(Error::NoConvergence);
        }
        hi = probe(at);
    }
    // Now lo.count <= n < hi.count. Shrink until the bracket holds eigenvalue n alone, keeping
    // the lowest upper end passed over whose count exceeds n + 1.
    let mut beyond = None;
    while lo.count != n || hi.count != n + 1 {
        let mid = T::HALF * (lo.at + hi.at);
        if mid <= lo.at || mid >= hi.at {
            // Coincident eigenvalues, resolved to the last bit.
            return Ok(Isolated { root: Root { at: mid, slope: T::NAN }, above: None, beyond: None });
        }
        let m = probe(mid);
        if m.count > n {
            if hi.count > n + 1 {
                beyond = Some(hi);
            }
            hi = m;
        } else {
            lo = m;
        }
        steps += 1;
        if steps > MAX_STEPS {
            return Err(Error::NoConvergence);
        }
    }
    let count = |x: T| probe(x).count;
    let root = refine(&count, &characteristic, n, lo, hi, accuracy);
    Ok(Isolated { root, above: Some(hi), beyond })
}

/// The `M` eigenvalues from the `first`-th on (0-based, ascending) of a spectrum that has none
/// below zero, each isolated by the counting function `count` ([`nth_eigenvalue`]: none is
/// missed) and refined on `characteristic` (NaN everywhere: on the count alone) to the scalar's
/// resolution. A count that fails ends the search and is what the call returns (its probe then
/// counts everything below it); `Err(negative)` where the count at zero is not zero.
pub fn counted<T: Real, const M: usize>(
    count: impl Fn(T) -> Result<usize, Error>,
    characteristic: impl Fn(T) -> T,
    first: usize,
    scale: T,
    negative: Error,
) -> Result<[T; M], Error> {
    counted_to(count, characteristic, first, scale, negative, Accuracy::full())
}

/// [`counted`] refined as `accuracy` says.
pub fn counted_to<T: Real, const M: usize>(
    count: impl Fn(T) -> Result<usize, Error>,
    characteristic: impl Fn(T) -> T,
    first: usize,
    scale: T,
    negative: Error,
    accuracy: Accuracy<T>,
) -> Result<[T; M], Error> {
    let failed = core::cell::Cell::new(None);
    let probe = |w: T| match count(w) {
        Ok(n) => Probe::count(w, n),
        Err(e) => {
            failed.set(Some(e));
            Probe::count(w, usize::MAX)
        }
    };
    let mut lo = probe(T::ZERO);
    if let Some(e) = failed.get() {
        return Err(e);
    }
    if lo.count != 0 {
        return Err(negative);
    }
    let mut out = [T::ZERO; M];
    let mut hi = None;
    for (n, slot) in out.iter_mut().enumerate() {
        let found = nth_eigenvalue(probe, &characteristic, first + n, (lo, hi), scale, accuracy);
        if let Some(e) = failed.get() {
            return Err(e);
        }
        let found = found?;
        *slot = found.root.at;
        if let Some(above) = found.above {
            lo = above;
        }
        hi = found.beyond;
    }
    Ok(out)
}

/// A zero of the characteristic function and its slope there (from the last two evaluations,
/// NaN where unknown).
#[derive(Clone, Copy, Debug)]
pub struct Root<T> {
    /// Where.
    pub at: T,
    /// The characteristic function's slope.
    pub slope: T,
}

/// Regula falsi with the Anderson-Bjoerck correction on the characteristic function inside an
/// isolating bracket (its ends' values taken from the probes where they hold them), with a
/// bisection on the count wherever the determinant gives no sign change; done when the bracket
/// is within the tolerance of the eigenvalue, or for an estimate when an iterate moved by less
/// than it.
fn refine<T: Real>(
    count: &impl Fn(T) -> usize,
    characteristic: &impl Fn(T) -> T,
    n: usize,
    lo: Probe<T>,
    hi: Probe<T>,
    accuracy: Accuracy<T>,
) -> Root<T> {
    // The accuracy wanted inside the bracket `[a, b]`: relative to the eigenvalue, or for an
    // estimate to the distance from the isolating bracket's ends (its neighbours lie beyond).
    let estimate = matches!(accuracy, Accuracy::Estimate(_));
    let unit = |a: T, b: T| match accuracy {
        Accuracy::Bracket(t) => t * a.abs().max(b.abs()),
        Accuracy::Estimate(t) => t * (a - lo.at).min(hi.at - b),
    };
    let value = |p: Probe<T>| if p.value.is_finite() { p.value } else { characteristic(p.at) };
    let (mut a, mut b) = (lo.at, hi.at);
    let (mut fa, mut fb) = (value(lo), value(hi));
    // The last two evaluations, undamped, for the slope.
    let mut last = [(a, fa), (b, fb)];
    let slope = |last: &[(T, T); 2]| (last[1].1 - last[0].1) / (last[1].0 - last[0].0);
    let mut side = 0i8;
    let mut previous = T::NAN;
    for _ in 0..MAX_STEPS {
        let unit = unit(a, b);
        if b - a <= unit {
            break;
        }
        let sign_change = fa.is_finite() && fb.is_finite() && fa.signum() != fb.signum();
        let x = if sign_change {
            let x = (a * fb - b * fa) / (fb - fa);
            // At least half the tolerance inside either end (Dekker's safeguard): once the
            // iterate has converged, the next step lands across the eigenvalue and closes the
            // bracket, instead of creeping up to it from one side.
            let margin = T::HALF * unit;
            if x > a && x < b { x.max(a + margin).min(b - margin) } else { T::HALF * (a + b) }
        } else {
            T::HALF * (a + b)
        };
        if estimate && (x - previous).abs() <= unit {
            return Root { at: x, slope: slope(&last) };
        }
        previous = x;
        let fx = characteristic(x);
        last = [last[1], (x, fx)];
        if fx == T::ZERO {
            return Root { at: x, slope: slope(&last) };
        }
        // The bracket holds one eigenvalue, the one zero of the (entire) characteristic function:
        // where its ends differ in sign, the sign at `x` tells the side; otherwise the count does
        // (the eigenvalue lies where it jumps n -> n + 1).
        let above = if sign_change && fx.is_finite() { fx.signum() == fb.signum() } else { count(x) > n };
        // An end kept twice in a row has its value scaled down (Anderson-Bjoerck), so that it
        // moves too: superlinear where plain regula falsi would stall on one side.
        let damping = |kept: T, replaced: T| {
            let m = T::ONE - fx / replaced;
            if m > T::ZERO && m.is_finite() { kept * m } else { kept * T::HALF }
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
    Root { at: if fa.abs() < fb.abs() { a } else { b }, slope: slope(&last) }
}

/// A zero of the continuous real `f` in `[a, b]`, whose ends' values `fa` and `fb` differ in sign,
/// by inverse quadratic interpolation through the last three points evaluated (at first the
/// bracket's ends and `beside`, a point known outside it; the secant through the last two where
/// three do not interpolate), kept inside the bracket that every evaluation narrows (Brent's
/// safeguard: an iterate that would leave it, or would not move by less than half the step
/// before the last, is its midpoint instead), settled where an iterate moves by no more than
/// `CONVERGED` of `scale` (or the bracket is that narrow). `None` where `f` is not finite, the
/// ends do not differ in sign, or it does not settle within its budget.
pub fn bracketed_zero<T: Real>(
    f: &impl Fn(T) -> T,
    (mut a, mut fa): (T, T),
    (mut b, mut fb): (T, T),
    beside: Option<(T, T)>,
    scale: T,
) -> Option<T> {
    if !(fa.is_finite() && fb.is_finite() && fa.signum() != fb.signum() && a < b) {
        return None;
    }
    let settled = T::CONVERGED * scale;
    // The last three points evaluated, the latest last (a point known beside the bracket first,
    // where there is one), and the last two steps (Brent's test: an interpolated step is taken
    // where it is less than half the step before the last).
    let first = beside.filter(|p| p.1.is_finite() && p.1 != fa && p.1 != fb).unwrap_or((a, fa));
    let mut last = [first, (a, fa), (b, fb)];
    let mut steps = [b - a; 2];
    for _ in 0..SECANT_STEPS {
        let [(x0, f0), (x1, f1), (x2, f2)] = last;
        let secant = x2 - f2 * (x2 - x1) / (f2 - f1);
        let interpolated = if f0 != f1 && f0 != f2 && x0 != x1 {
            // The quadratic in `f` through the three points, at `f = 0` (Lagrange's form).
            x0 * f1 * f2 / ((f0 - f1) * (f0 - f2))
                + x1 * f0 * f2 / ((f1 - f0) * (f1 - f2))
                + x2 * f0 * f1 / ((f2 - f0) * (f2 - f1))
        } else {
            secant
        };
        let step = (interpolated - x2).abs();
        if step <= settled {
            return Some(interpolated.max(a).min(b));
        }
        let x = if interpolated > a && interpolated < b && step < T::HALF * steps[0] {
            interpolated
        } else {
            T::HALF * (a + b)
        };
        let fx = f(x);
        if fx == T::ZERO {
            return Some(x);
        }
        if !fx.is_finite() {
            return None;
        }
        if fx.signum() == fa.signum() {
            (a, fa) = (x, fx);
        } else {
            (b, fb) = (x, fx);
        }
        if b - a <= settled {
            return Some(if fa.abs() < fb.abs() { a } else { b });
        }
        steps = [steps[1], (x - x2).abs()];
        last = [last[1], last[2], (x, fx)];
    }
    None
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
pub fn first_past<T: Real>(past: impl Fn(T) -> bool, mut lo: T, mut hi: T) -> Result<T, Error> {
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(Error::NoConvergence);
    }
    for _ in 0..64 {
        if past(hi) {
            break;
        }
        (lo, hi) = (hi, T::TWO * hi);
    }
    if !past(hi) {
        return Err(Error::NoConvergence);
    }
    loop {
        let mid = T::HALF * (lo + hi);
        if mid <= lo || mid >= hi {
            return Ok(hi);
        }
        if past(mid) { hi = mid } else { lo = mid }
    }
}

/// The zero of the continuous real `f` in `[a, b]`, where `f(a) = fa` and `f(b)` differ in sign,
/// by bisection to the last bit.
#[cfg(feature = "reference")]
pub fn bisect_sign_change<T: Real>(f: impl Fn(T) -> T, mut a: T, mut b: T, mut fa: T) -> T {
    for _ in 0..MAX_STEPS {
        let m = T::HALF * (a + b);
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
    T::HALF * (a + b)
}

/// A rectangle `[re.0, re.1] x [im.0, im.1]` of the complex plane.
#[derive(Clone, Copy, Debug)]
struct Rect<T> {
    re: (T, T),
    im: (T, T),
}

impl<T: Real> Rect<T> {
    fn size(&self) -> T {
        (self.re.1 - self.re.0).max(self.im.1 - self.im.0)
    }
    fn center(&self) -> Complex<T> {
        Complex::new(T::HALF * (self.re.0 + self.re.1), T::HALF * (self.im.0 + self.im.1))
    }
    fn contains(&self, w: Complex<T>) -> bool {
        w.re >= self.re.0 && w.re < self.re.1 && w.im >= self.im.0 && w.im < self.im.1
    }
    /// The two parts across the longer side, cut at fraction `cut` (off the middle, so that a
    /// zero on a symmetric split line is unlikely).
    fn halves(&self, cut: T) -> (Rect<T>, Rect<T>) {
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
fn arg<T: Real>(z: Complex<T>) -> T {
    z.im.atan2(z.re)
}

/// The change of `arg f` from `a` to `b`, sampled finely enough that each step turns the phase
/// of `f(w) exp(+-i growth w)` by less than `pi / 4` while its modulus changes by less than a
/// factor 4; `None` where a zero sits on the segment (or too close to resolve). The factor, of
/// the sign of `Im w` on the step (none on a step across the real axis), takes out the growth
/// `exp(-+i growth w)` of an entire function of exponential type `growth` away from the real
/// axis, whose own phase change along the step, `-+growth Re(b - a)`, is exact: only what remains
/// is sampled. (Any factor gives the same change where the samples resolve it.) Each resolved
/// step is passed to `seen` in order, with the change of the tilted function (`f` with its growth
/// taken out) along it.
fn phase_change<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    (a, fa): (Complex<T>, Complex<T>),
    (b, fb): (Complex<T>, Complex<T>),
    growth: T,
    depth: u32,
    seen: &mut impl FnMut((Complex<T>, Complex<T>), (Complex<T>, Complex<T>), T),
) -> Option<T> {
    let tilt = if a.im >= T::ZERO && b.im >= T::ZERO {
        growth
    } else if a.im <= T::ZERO && b.im <= T::ZERO {
        -growth
    } else {
        T::ZERO
    };
    // The phase of `fb / fa` (of `fb conj(fa)`, without a division) ...
    let shift = tilt * (b - a).re;
    let turn_angle = T::TWO * T::PI;
    let turns = (arg(fb * fa.conj()) + shift) / turn_angle;
    // ... and of the tilted ratio, a small angle where the samples are fine enough.
    let turn = turn_angle * (turns - (turns + T::HALF).floor());
    let rise = tilt * (b - a).im;
    let stretch =
        Scalar::magnitude(fb) / Scalar::magnitude(fa) * if rise == T::ZERO { T::ONE } else { (-rise).exp() };
    if turn.abs() < c::<T>(PHASE_STEP) * T::PI && stretch < c(STRETCH_STEP) && stretch > c(1.0 / STRETCH_STEP)
    {
        seen((a, fa), (b, fb), turn);
        return Some(turn - shift);
    }
    if depth == 0 {
        return None;
    }
    let m = (a + b) * T::HALF;
    let fm = f(m);
    if !usable(fm) {
        return None;
    }
    Some(
        phase_change(f, (a, fa), (m, fm), growth, depth - 1, seen)?
            + phase_change(f, (m, fm), (b, fb), growth, depth - 1, seen)?,
    )
}

/// Whether a complex value is finite and not zero (a value of `f` with a phase, a slope to divide
/// by).
fn usable<T: Real>(z: Complex<T>) -> bool {
    z.re.is_finite() && z.im.is_finite() && Scalar::magnitude(z) != T::ZERO
}

/// The number of zeros of the analytic `f` inside `r` (the winding number of `f` along its edge),
/// sampling each edge at least every `step` before refining adaptively: two zeros passed between
/// two samples would turn the phase by a full turn and go unseen, so `step` must be below the
/// distance of the zeros from the edges that the caller keeps.
fn count<T: Real>(f: &impl Fn(Complex<T>) -> Complex<T>, r: &Rect<T>, step: T) -> Option<usize> {
    let step = step.max(r.size() * c(FINEST_STEP));
    winding(f, r, &|_| step, COUNT_SAMPLES, T::ZERO)
}

/// [`count`] with a sampling step that varies along the edge: `step(w)` is the step allowed
/// at `w` (a fraction of the distance from `w` of the nearest zero the caller allows), at least
/// `least` samples per edge, and the growth of an `f` of exponential type `growth` taken out
/// ([`phase_change`]; zero for none).
fn winding<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    r: &Rect<T>,
    step: &impl Fn(Complex<T>) -> T,
    least: u32,
    growth: T,
) -> Option<usize> {
    let (x, y) = (r.re, r.im);
    // Each edge sampled at least `least` times.
    let least = T::from_usize(least as usize);
    let (across, up) = ((x.1 - x.0) / least, (y.1 - y.0) / least);
    let path = [
        (Complex::new(x.0, y.0), T::ZERO),
        (Complex::new(x.1, y.0), across),
        (Complex::new(x.1, y.1), up),
        (Complex::new(x.0, y.1), across),
        (Complex::new(x.0, y.0), up),
    ];
    whole_turns(path_phase(f, &path, step, growth, &mut |_, _, _| {})? / (T::TWO * T::PI))
}

/// The change of `arg f` along the polygonal path through `vertices`, each of its edges sampled
/// as [`edge_phase`] samples them, in steps no longer than the vertex's second element on the
/// edge that ends there (each vertex evaluated once; a path that closes on its first vertex
/// reuses its value). Each resolved step is passed to `seen` in order, with its change.
fn path_phase<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    vertices: &[(Complex<T>, T)],
    step: &impl Fn(Complex<T>) -> T,
    growth: T,
    seen: &mut impl FnMut((Complex<T>, Complex<T>), (Complex<T>, Complex<T>), T),
) -> Option<T> {
    let (&(first, _), rest) = vertices.split_first()?;
    let f_first = f(first);
    let (mut total, mut from) = (T::ZERO, (first, f_first));
    for &(to, longest) in rest {
        let known = (to == first).then_some(f_first);
        let (phase, f_to) = edge_phase(f, from, (to, known), &|w| step(w).min(longest), growth, seen)?;
        total += phase;
        from = (to, f_to);
    }
    Some(total)
}

/// The change of `arg f` along the segment from `p` to `q`, sampled at least every `step(w)`,
/// refined adaptively ([`phase_change`], with `growth`), and `f(q)`; `None` where a zero is on
/// it or too near. `f(p)` is given, `f(q)` where known. Each resolved step is passed to `seen`.
fn edge_phase<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    (p, fp): (Complex<T>, Complex<T>),
    (q, fq): (Complex<T>, Option<Complex<T>>),
    step: &impl Fn(Complex<T>) -> T,
    growth: T,
    seen: &mut impl FnMut((Complex<T>, Complex<T>), (Complex<T>, Complex<T>), T),
) -> Option<(T, Complex<T>)> {
    if !usable(fp) {
        return None;
    }
    let length = Scalar::magnitude(q - p);
    let (mut t, mut a) = (T::ZERO, p);
    let mut fa = fp;
    let mut total = T::ZERO;
    while t < length {
        // The step allowed at both ends of the next segment.
        let h0 = step(a);
        let h = h0.min(step(p + (q - p) * ((t + h0) / length).min(T::ONE)));
        t = (t + h).min(length);
        let (b, fb) = match fq {
            Some(fq) if t >= length => (q, fq),
            _ => {
                let b = if t >= length { q } else { p + (q - p) * (t / length) };
                (b, f(b))
            }
        };
        if !usable(fb) {
            return None;
        }
        total += phase_change(f, (a, fa), (b, fb), growth, REFINEMENT_DEPTH, seen)?;
        a = b;
        fa = fb;
    }
    Some((total, fa))
}

/// `turns` as a whole number of turns, `None` where it is not one (a zero too near an edge).
fn whole_turns<T: Real>(turns: T) -> Option<usize> {
    let rounded = (turns + T::HALF).floor();
    if (turns - rounded).abs() > c(WHOLE_TURN) || rounded < T::ZERO {
        return None;
    }
    Some(rounded.to_usize())
}

/// The winding number of `f` around the rectangle `[-right, right] x [-height, height]`, for an
/// `f` with the mirror symmetry `f(-conj w) = conj f(w)` about the imaginary axis, from its right
/// half alone: the left half's phase change equals the right half's, so that the whole turns by
/// twice the change of `arg f` from `-i height` along the bottom, right and top edges to
/// `i height`. It counts `2 n + m`, with `n` the zeros of positive real part inside and `m`
/// those on the imaginary axis. Sampled as [`zeros_inside`] samples, with the growth of an `f`
/// of exponential type `growth` taken out (zero for none); `None` where an edge passes through
/// or too near a zero.
pub fn mirrored_zeros_inside<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    right: T,
    height: T,
    step: &impl Fn(Complex<T>) -> T,
    growth: T,
) -> Option<usize> {
    let f = budgeted(f, COUNT_EVALUATIONS);
    // The bottom and top edges sampled at least twice, the right edge four times.
    let (across, up) = (T::HALF * right, T::HALF * height);
    let path = [
        (Complex::new(T::ZERO, -height), T::ZERO),
        (Complex::new(right, -height), across),
        (Complex::new(right, height), up),
        (Complex::new(T::ZERO, height), across),
    ];
    whole_turns(path_phase(&f, &path, step, growth, &mut |_, _, _| {})? / T::PI)
}

/// A band around the real axis, symmetric about it: `re.0 <= Re z <= re.1` (`re.0 > 0`),
/// `|Im z| <= max(height, slope Re z)` (level at `height`, widening past `Re z = height / slope`
/// where `slope > 0`).
#[derive(Clone, Copy, Debug)]
pub struct Band<T> {
    /// The band's ends along the real axis.
    pub re: (T, T),
    /// Its half-height, up to where it widens.
    pub height: T,
    /// The slope of its half-height against `Re z` where it widens (zero for none).
    pub slope: T,
}

impl<T: Real> Band<T> {
    /// Its half-height at `Re z = x`.
    pub fn half_height(&self, x: T) -> T {
        self.height.max(self.slope * x)
    }
}

/// The number of zeros of an `f` real on the real axis (`f(conj z) = conj f(z)`) inside the band
/// `band`: its winding is twice the change of `arg f` along the upper half of the edge, from the
/// band's right end up, across and down to its left end (both real, where `f` is real), so that
/// only that half is sampled, at least every `step(z)`, with the growth `exp(growth z)` of an `f`
/// of exponential type `growth` taken out ([`phase_change`], in `w = -i z`: also the turn
/// `exp(i growth Im z)` up the widening edge); `None` where an edge passes through or too near a
/// zero.
///
/// Where each zero lies is marked too, into `marks` (as many as it holds): the phase (with the
/// growth taken out) rises by `pi` as the path passes over a zero inside, by `pi / 2` up to the
/// point above a real one, so that the `j`-th zero from the right (0-based) is marked where the
/// phase has risen to `(j + 1/2) pi`, at the zero of the line through the two samples it rose
/// between: an estimate, where the zeros lie farther apart than the band is high, of where to
/// look.
pub fn real_axis_zeros_inside<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    band: &Band<T>,
    step: &impl Fn(Complex<T>) -> T,
    growth: T,
    marks: &mut [Complex<T>],
) -> Option<usize> {
    // In `w = -i z`, where the band lies below the real axis (`Im w = -Re z < 0`), the half
    // plane whose growth `phase_change` takes out.
    let z_of = |w: Complex<T>| Complex::new(-w.im, w.re);
    let w_of = |z: Complex<T>| Complex::new(z.im, -z.re);
    let f = budgeted(f, COUNT_EVALUATIONS);
    let g = |w: Complex<T>| f(z_of(w));
    let ((a, b), h) = (band.re, band.height);
    // The band's upper edge: level at `h` up to its kink, rising beyond (where `b` is past it).
    let kink = if band.slope > T::ZERO { (h / band.slope).max(a) } else { b };
    let (kink, top) = if kink < b { (kink, band.slope * b) } else { (b, h) };
    // Each long edge sampled at least twice, the short ones once.
    let path = [
        (w_of(Complex::new(b, T::ZERO)), T::ZERO),
        (w_of(Complex::new(b, top)), top),
        (w_of(Complex::new(kink, h)), T::HALF * Scalar::magnitude(Complex::new(b - kink, top - h))),
        (w_of(Complex::new(a, h)), T::HALF * (kink - a)),
        (w_of(Complex::new(a, T::ZERO)), h),
    ];
    // The phase risen so far, in half turns (a resolved step turns it by less than a quarter of
    // one, so that it passes at most one mark).
    let mut risen = T::ZERO;
    let mut seen = |(p, fp): (Complex<T>, Complex<T>), (q, fq): (Complex<T>, Complex<T>), change: T| {
        let after = risen + change / T::PI;
        let level = (after - T::HALF).floor();
        if change > T::ZERO
            && level >= T::ZERO
            && level + T::HALF > risen
            && let Some(mark) = marks.get_mut(level.to_usize())
        {
            let (p, q) = (z_of(p), z_of(q));
            // The zero of the line through both samples of the tilted function `f exp(-growth z)`
            // (smoother than `f`); where that line has none, the point along the step where the
            // phase rose to the mark.
            let (sin, cos) = (-growth * (q.im - p.im)).sin_cos();
            let tilt = Complex::new(cos, sin) * (-growth * (q.re - p.re)).exp();
            let fq = fq * tilt;
            let at = q - fq * (q - p) / (fq - fp);
            let along = (level + T::HALF - risen) / (after - risen);
            *mark = if at.re.is_finite() && at.im.is_finite() { at } else { p + (q - p) * along };
        }
        risen = after;
    };
    whole_turns(path_phase(&g, &path, &|w| step(z_of(w)), growth, &mut seen)? / T::PI)
}

/// The number of zeros of the analytic `f` in `re x im`, the edges sampled at least every
/// `step(w)` at `w` (below the distance from `w` of every zero, see `count`), with the growth of
/// an `f` of exponential type `growth` taken out (zero for none); `None` where an edge passes
/// through a zero or too near one to resolve.
pub fn zeros_inside<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    re: (T, T),
    im: (T, T),
    step: &impl Fn(Complex<T>) -> T,
    growth: T,
) -> Option<usize> {
    winding(&budgeted(f, COUNT_EVALUATIONS), &Rect { re, im }, step, INSIDE_SAMPLES, growth)
}

/// Whether the analytic `f` has exactly one zero inside the square of half-side `half` around
/// `centre` (a zero found, whose neighbours lie farther than the square reaches): its winding
/// along the edge, each side sampled [`SQUARE_SAMPLES`] times (a zero at the centre turns the
/// phase by at most `2 atan(1/3) = 37` degrees between two samples, less than the refinement's
/// threshold), refined adaptively where the others turn it more.
pub fn one_zero_in_square<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    centre: Complex<T>,
    half: T,
) -> bool {
    let square = Rect { re: (centre.re - half, centre.re + half), im: (centre.im - half, centre.im + half) };
    let samples = T::from_usize(SQUARE_SAMPLES as usize);
    winding(&budgeted(f, COUNT_EVALUATIONS), &square, &|_| T::TWO * half / samples, SQUARE_SAMPLES, T::ZERO)
        == Some(1)
}

/// The zero of the analytic `f` next to `start` by the secant method (one evaluation per step),
/// `Some` if it settles to `CONVERGED` of `scale` (`1e-14` in f64). `slope` is an
/// estimate of `f'` near the zero (from a neighbouring function whose zero `start` is) for the
/// first step, or NaN for none (a first difference `SECANT_START` of the scale long instead).
///
/// Settled means the last step, or the error the secant method's own model predicts for the
/// next iterate, is that small: `e_{n+1} = |f''/(2 f')| e_n e_{n-1}`, the curvature from the
/// divided difference of the last three evaluations (ten times over, for safety), so that the
/// iterate that would only confirm convergence is not evaluated.
pub fn secant<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    start: Complex<T>,
    slope: Complex<T>,
    scale: T,
) -> Option<Complex<T>> {
    let settled = T::CONVERGED * scale;
    let (mut w0, mut f0) = (start, f(start));
    let mut w1 =
        if usable(slope) { w0 - f0 / slope } else { start + Complex::new(T::SECANT_START * scale, T::ZERO) };
    if usable(slope) && Scalar::magnitude(w1 - w0) <= settled {
        return Some(w1);
    }
    let mut f1 = f(w1);
    // The point before `w0` and the secant slope through it and `w0`, once there are three.
    let mut before: Option<(Complex<T>, Complex<T>)> = None;
    for _ in 0..SECANT_STEPS {
        if Scalar::magnitude(f1) == T::ZERO {
            return Some(w1);
        }
        let slope = (f1 - f0) / (w1 - w0);
        if !usable(slope) {
            return None;
        }
        let dw = f1 / slope;
        let last_step = Scalar::magnitude(w1 - w0);
        // |f'' / (2 f')| from the divided difference of the last three points.
        let curvature = match before {
            Some((w_before, s_before)) => Scalar::magnitude((slope - s_before) / (w1 - w_before) / slope),
            None => T::INFINITY,
        };
        before = Some((w0, slope));
        (w0, f0) = (w1, f1);
        w1 -= dw;
        let step = Scalar::magnitude(dw);
        if step <= settled || c::<T>(SECANT_SAFETY) * curvature * step * last_step <= settled {
            return Some(w1);
        }
        f1 = f(w1);
    }
    None
}

/// A real zero of the continuous real `f` next to `start` by the secant method (as [`secant`]:
/// settled to `CONVERGED` of `scale`), with the proof that it is one: an interval around it, within
/// `within` of it, whose ends `f` takes of opposite signs (the last evaluated iterate, and across
/// the zero from it an iterate or, where none was taken there, one more evaluation). `None` where
/// the iteration does not settle or no such change of sign is found.
pub fn real_zero<T: Real>(f: &impl Fn(T) -> T, start: T, scale: T, within: T) -> Option<(T, (T, T))> {
    let (z, taken) = settled_secant(f, start, scale)?;
    // The last evaluated iterate, next to the zero, and its sign (an exact zero is its own
    // proof).
    let (near, f_near) = taken[1];
    if f_near == T::ZERO {
        return Some((near, (near, near)));
    }
    if (near - z).abs() > within || !f_near.is_finite() {
        return None;
    }
    let across = if near < z { T::ONE } else { -T::ONE };
    let (far, f_far) = taken[0];
    let other =
        if (far - z) * across > T::ZERO && (far - z).abs() <= within && f_far.signum() != f_near.signum() {
            far
        } else {
            let x = z + across * within;
            let fx = f(x);
            if !(fx.is_finite() && fx.signum() != f_near.signum()) {
                return None;
            }
            x
        };
    Some((z, (near.min(other), near.max(other))))
}

/// The secant method on the real `f` from `start`, its first step a difference `SECANT_START` of
/// `scale` long, settled as [`secant`] settles: the zero, and the last two iterates evaluated
/// (the latest last). `None` where it does not settle within its budget.
fn settled_secant<T: Real>(f: &impl Fn(T) -> T, start: T, scale: T) -> Option<(T, [(T, T); 2])> {
    let settled = T::CONVERGED * scale;
    let (mut x0, mut f0) = (start, f(start));
    let mut x1 = start + T::SECANT_START * scale;
    let mut f1 = f(x1);
    let mut taken = [(x0, f0), (x1, f1)];
    let mut before: Option<(T, T)> = None;
    for _ in 0..SECANT_STEPS {
        if f1 == T::ZERO {
            return Some((x1, taken));
        }
        let slope = (f1 - f0) / (x1 - x0);
        if !(slope.is_finite() && slope != T::ZERO && f1.is_finite()) {
            return None;
        }
        let dx = f1 / slope;
        let last_step = (x1 - x0).abs();
        let curvature = match before {
            Some((x_before, s_before)) => ((slope - s_before) / (x1 - x_before) / slope).abs(),
            None => T::INFINITY,
        };
        before = Some((x0, slope));
        (x0, f0) = (x1, f1);
        x1 -= dx;
        let step = dx.abs();
        if step <= settled || c::<T>(SECANT_SAFETY) * curvature * step * last_step <= settled {
            return Some((x1, taken));
        }
        f1 = f(x1);
        taken = [taken[1], (x1, f1)];
    }
    None
}

/// Newton's method from `start` with a central-difference derivative; `Some` if it settles.
fn newton<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    start: Complex<T>,
    step: T,
    scale: T,
) -> Option<Complex<T>> {
    let mut w = start;
    for _ in 0..NEWTON_STEPS {
        let fw = f(w);
        if Scalar::magnitude(fw) == T::ZERO {
            return Some(w);
        }
        let h = Complex::new(step, T::ZERO);
        let slope = (f(w + h) - f(w - h)) / (h * T::TWO);
        if Scalar::magnitude(slope) == T::ZERO {
            return None;
        }
        let dw = fw / slope;
        w -= dw;
        if Scalar::magnitude(dw) <= T::CONVERGED * scale {
            return Some(w);
        }
    }
    None
}

/// Every zero (with multiplicity) of the analytic `f` in `re x im`, sorted by `Re w`, into `out`;
/// returns how many zeros there are (more than `out.len()` means `out` holds only some of them:
/// the caller sizes the rectangle). Edges are first sampled every `step` (see `count`).
pub fn zeros_in<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    re: (T, T),
    im: (T, T),
    step: T,
    out: &mut [Complex<T>],
) -> Result<usize, Error> {
    let f = &budgeted(f, SEARCH_EVALUATIONS);
    let scale = (re.1 - re.0).abs().max((im.1 - im.0).abs());
    let tiny = T::CLUSTER * scale;
    // A rectangle whose edge passes through a zero is enlarged a little and tried again.
    let mut whole = Rect { re, im };
    let mut total = None;
    for k in 0..ENLARGEMENTS {
        total = count(f, &whole, step);
        if total.is_some() {
            break;
        }
        let grow = c::<T>(ENLARGEMENT) * scale * T::from_usize(k + 1);
        whole = Rect {
            re: (whole.re.0 - grow, whole.re.1 + c::<T>(ENLARGEMENT_SKEW.0) * grow),
            im: (whole.im.0 - c::<T>(ENLARGEMENT_SKEW.1) * grow, whole.im.1 + grow),
        };
    }
    let total = total.ok_or(Error::NoConvergence)?;
    let mut found = 0;
    let mut stack = [(whole, 0usize); SUBDIVISION_DEPTH];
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
        if steps > SUBDIVISIONS {
            return Err(Error::NoConvergence);
        }
        if n == 1 {
            let centre = r.center();
            let step =
                T::NEWTON_STEP * r.size().max(c::<T>(NEWTON_FLOOR) * Scalar::magnitude(centre)).max(tiny);
            if let Some(w) = newton(f, centre, step, scale)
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
        let split = CUTS.iter().find_map(|&cut| {
            let (first, second) = r.halves(c(cut));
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
#[cfg(test)]
mod tests {
    use super::*;

    type Real = f64;
    use core::f64::consts::PI;

    #[test]
    fn finds_each_eigenvalue_of_a_known_spectrum_in_order() {
        // Eigenvalues lambda_n = ((2n + 1) pi / 2)^2 - 3, shifted below zero for n = 0 when it is.
        let shift = 3.0;
        let count = |lam: Real| {
            let z = lam + shift;
            if z <= 0.0 { 0 } else { Real::floor(Real::sqrt(z) / PI + 0.5) as usize }
        };
        let characteristic = |lam: Real| Real::cos(Real::sqrt((lam + shift).max(0.0)));
        for n in 0..20 {
            let exact = ((2 * n + 1) as Real * PI / 2.0).powi(2) - shift;
            let probe = |lam: Real| Probe::count(lam, count(lam));
            let isolated =
                nth_eigenvalue(probe, characteristic, n, (probe(-10.0), None), 1.0, Accuracy::full())
                    .unwrap();
            let got = isolated.root.at;
            assert!((got - exact).abs() <= 1e-13 * exact.abs().max(1.0), "n = {n}: {got} vs {exact}");
        }
    }

    #[test]
    fn the_winding_count_sees_a_zero_left_out_of_those_divided_out() {
        // sin(pi w) has the zeros 1, 2, 3 in (0.5, 3.5) x (-1, 1).
        let f = |w: Complex<Real>| {
            let (x, y) = (PI * w.re, PI * w.im);
            Complex::new(Real::sin(x) * Real::cosh(y), Real::cos(x) * Real::sinh(y))
        };
        let step = |_: Complex<Real>| 0.1;
        let divided =
            |zeros: &'static [Real]| move |w: Complex<Real>| zeros.iter().fold(f(w), |acc, &z| acc / (w - z));
        assert_eq!(zeros_inside(&f, (0.5, 3.5), (-1.0, 1.0), &step, 0.0), Some(3));
        assert_eq!(zeros_inside(&divided(&[1.0, 2.0, 3.0]), (0.5, 3.5), (-1.0, 1.0), &step, 0.0), Some(0));
        assert_eq!(zeros_inside(&divided(&[1.0, 3.0]), (0.5, 3.5), (-1.0, 1.0), &step, 0.0), Some(1));
        // A zero divided out that is not one: a pole inside, seen as a winding of -1 (refused).
        assert_eq!(zeros_inside(&divided(&[1.0, 2.0, 3.0, 2.5]), (0.5, 3.5), (-1.0, 1.0), &step, 0.0), None);
    }

    #[test]
    fn a_bracketed_zero_settles_inside_its_bracket() {
        let cos = |x: Real| Real::cos(x);
        let z = bracketed_zero(&cos, (1.0, cos(1.0)), (2.0, cos(2.0)), None, 1.0).unwrap();
        assert!((z - PI / 2.0).abs() < 1e-14, "{z}");
        // With a point beside the bracket to interpolate through from the first step.
        let cube = |x: Real| x * x * x - 2.0;
        let z =
            bracketed_zero(&cube, (0.5, cube(0.5)), (3.0, cube(3.0)), Some((0.0, cube(0.0))), 1.0).unwrap();
        assert!((z - Real::cbrt(2.0)).abs() < 1e-14, "{z}");
        // Ends of one sign, a reversed bracket, a function not finite inside: none.
        assert_eq!(bracketed_zero(&cos, (0.0, cos(0.0)), (1.0, cos(1.0)), None, 1.0), None);
        assert_eq!(bracketed_zero(&cos, (2.0, cos(2.0)), (1.0, cos(1.0)), None, 1.0), None);
        let pole = |x: Real| if x > 1.2 { Real::NAN } else { cos(x) };
        assert_eq!(bracketed_zero(&pole, (1.0, cos(1.0)), (2.0, cos(2.0)), None, 1.0), None);
    }

    #[test]
    fn a_real_zero_comes_with_a_change_of_sign_around_it() {
        let f = |x: Real| x * x - 2.0;
        let (z, (lo, hi)) = real_zero(&f, 1.3, 1.0, 1e-9).unwrap();
        assert!((z - Real::sqrt(2.0)).abs() < 1e-14, "{z}");
        assert!(lo <= z && z <= hi && hi - lo <= 2e-9, "{lo} {hi}");
        assert!(f(lo) * f(hi) <= 0.0);
        // A double zero, which no change of sign proves: none.
        let square = |x: Real| (x - 1.0) * (x - 1.0);
        assert_eq!(real_zero(&square, 1.3, 1.0, 1e-9), None);
    }

    #[test]
    fn a_square_around_a_zero_holds_it_alone() {
        // Zeros at 1 +- 0.5 i and 3.
        let (a, b) = (Complex::new(1.0, 0.5), Complex::new(1.0, -0.5));
        let f = |z: Complex<Real>| (z - a) * (z - b) * (z - 3.0);
        assert!(one_zero_in_square(&f, Complex::new(1.02, 0.49), 0.2));
        // Both members of the pair inside, and none.
        assert!(!one_zero_in_square(&f, Complex::new(1.0, 0.0), 0.7));
        assert!(!one_zero_in_square(&f, Complex::new(2.0, 0.0), 0.3));
    }

    #[test]
    fn the_band_count_marks_each_zero_from_the_right() {
        // Real on the real axis: the zeros 1 and 2, and the pair 3 +- 0.1 i.
        let f = |z: Complex<Real>| (z - 1.0) * (z - 2.0) * ((z - 3.0) * (z - 3.0) + 0.01);
        let step = |_: Complex<Real>| 0.05;
        let band = Band { re: (0.5, 4.0), height: 0.3, slope: 0.0 };
        let mut marks = [Complex::new(Real::NAN, Real::NAN); 4];
        assert_eq!(real_axis_zeros_inside(&f, &band, &step, 0.0, &mut marks), Some(4));
        for (mark, near) in marks.iter().zip([3.0, 3.0, 2.0, 1.0]) {
            assert!((mark.re - near).abs() < 0.3 && mark.im.abs() < 0.3, "{marks:?}");
        }
        // A band widening to a slope of 1/4 past `Re z = 1.2` holds the pair 7 +- i as well.
        let g = |z: Complex<Real>| f(z) * ((z - 7.0) * (z - 7.0) + 1.0);
        let widening = Band { re: (0.5, 8.0), height: 0.3, slope: 0.25 };
        let step = |z: Complex<Real>| 0.1 * widening.half_height(z.re.abs().max(z.im.abs()));
        assert_eq!(real_axis_zeros_inside(&g, &widening, &step, 0.0, &mut []), Some(6));
        assert_eq!(real_axis_zeros_inside(&g, &band, &step, 0.0, &mut []), Some(4));
    }

    #[test]
    fn the_mirrored_count_takes_twice_the_right_half_and_the_axis_once() {
        // A real polynomial in i w: zeros at +-1, +-2 and on the imaginary axis at w = 0.5 i.
        let f = |w: Complex<Real>| {
            let iw = Complex::new(-w.im, w.re);
            (w * w - 1.0) * (w * w - 4.0) * (iw + Complex::new(0.5, 0.0))
        };
        let step = |_: Complex<Real>| 0.1;
        assert_eq!(mirrored_zeros_inside(&f, 3.0, 1.0, &step, 0.0), Some(5));
        assert_eq!(mirrored_zeros_inside(&f, 1.5, 1.0, &step, 0.0), Some(3));
        // The axis zero left out of a shorter rectangle.
        assert_eq!(mirrored_zeros_inside(&f, 1.5, 0.4, &step, 0.0), Some(2));
        // Every zero divided out with its mirror image: none left.
        let divided = |w: Complex<Real>| {
            let iw = Complex::new(-w.im, w.re);
            f(w) / ((w * w - 1.0) * (w * w - 4.0) * (iw + Complex::new(0.5, 0.0)))
        };
        assert_eq!(mirrored_zeros_inside(&divided, 3.0, 1.0, &step, 0.0), Some(0));
    }

    #[test]
    fn the_growth_taken_out_leaves_the_count_and_saves_samples() {
        // cos(pi w): real in i w, of exponential type pi, zeros at +-1/2, +-3/2, ...; with one
        // more zero pair off the axis, w = 1.2 + 0.05 i and its mirror image.
        let extra = Complex::new(1.2, 0.05);
        let evaluations = core::cell::Cell::new(0);
        let f = |w: Complex<Real>, with_extra: bool| {
            evaluations.set(evaluations.get() + 1);
            let (x, y) = (PI * w.re, PI * w.im);
            let cos = Complex::new(Real::cos(x) * Real::cosh(y), -Real::sin(x) * Real::sinh(y));
            if with_extra { cos * (w - extra) * (w + extra.conj()) } else { cos }
        };
        // Sampled at a quarter of the distance of the nearest zero: 0.5 from the right edge at 2, and
        // far above the zeros near the real axis on the others.
        let step = |w: Complex<Real>| 0.25 * (w.im.abs() - 0.1).max(0.5);
        for (with_extra, want) in [(false, 4), (true, 6)] {
            let g = |w: Complex<Real>| f(w, with_extra);
            evaluations.set(0);
            assert_eq!(mirrored_zeros_inside(&g, 2.0, 6.0, &step, 0.0), Some(want));
            let plain = evaluations.get();
            evaluations.set(0);
            assert_eq!(mirrored_zeros_inside(&g, 2.0, 6.0, &step, PI), Some(want));
            let tilted = evaluations.get();
            // Without the growth taken out, |cos| grows as exp(pi |Im w|) up the right edge and
            // its phase turns by pi per unit along the far edges: more samples resolve that.
            assert!(5 * tilted < 3 * plain, "{tilted} samples with the growth taken out, {plain} without");
            evaluations.set(0);
            assert_eq!(zeros_inside(&g, (0.25, 2.0), (-6.0, 6.0), &step, PI), Some(want / 2));
        }
    }

    #[test]
    fn samples_at_the_nearest_zeros_distance_see_a_cluster_next_to_the_edge() {
        // cos(pi w) with two more zeros at 1.5 +- 0.3 i (and their mirror images): three zeros
        // half a unit from the right edge at 2, whose nearest zeros (at 1.5 and 2.5, and the band
        // |Im w| <= 0.35) it is sampled at that distance from, the horizontal edges at 6 at
        // theirs: each zero turns the phase by at most 0.93 rad between two samples, and the
        // refinement resolves the cluster's turn.
        let cos = |w: Complex<Real>| {
            let (x, y) = (PI * w.re, PI * w.im);
            Complex::new(Real::cos(x) * Real::cosh(y), -Real::sin(x) * Real::sinh(y))
        };
        let (up, down) = (Complex::new(1.5, 0.3), Complex::new(1.5, -0.3));
        let cluster = |w: Complex<Real>| cos(w) * (w - up) * (w + up.conj()) * (w - down) * (w + down.conj());
        let (band, height, right) = (0.35, 6.0, 2.0);
        let step = |w: Complex<Real>| {
            if w.re < right { height - band } else { Real::hypot(0.5, (w.im.abs() - band).max(0.0)) }
        };
        assert_eq!(mirrored_zeros_inside(&cos, right, height, &step, PI), Some(4));
        assert_eq!(mirrored_zeros_inside(&cluster, right, height, &step, PI), Some(8));
    }

    #[test]
    fn the_secant_method_settles_from_a_neighbouring_slope_or_none() {
        // A zero at 1.3 + 0.2 i of exp(w) (w - z): started from 1.25 with the slope of a
        // neighbouring function, or with none.
        let z = Complex::new(1.3, 0.2);
        let evaluations = core::cell::Cell::new(0);
        let f = |w: Complex<Real>| {
            evaluations.set(evaluations.get() + 1);
            let e = Real::exp(w.re);
            Complex::new(e * Real::cos(w.im), e * Real::sin(w.im)) * (w - z)
        };
        let cost = |slope: Complex<Real>| {
            evaluations.set(0);
            let w = secant(&f, Complex::new(1.25, 0.0), slope, 1.0).unwrap();
            assert!(Scalar::magnitude(w - z) < 1e-14, "{w} from slope {slope}");
            evaluations.get()
        };
        // The neighbouring slope (f' = 3.6 + 0.7 i at the zero) saves the first difference's
        // evaluations: 5 against 8.
        let (along, differenced) = (cost(Complex::new(3.5, 0.0)), cost(Complex::new(Real::NAN, 0.0)));
        assert!(along < differenced && differenced <= 8, "{along} and {differenced} evaluations");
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
