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
/// is sampled. (Any factor gives the same change where the samples resolve it.)
fn phase_change<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    (a, fa): (Complex<T>, Complex<T>),
    (b, fb): (Complex<T>, Complex<T>),
    growth: T,
    depth: u32,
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
        phase_change(f, (a, fa), (m, fm), growth, depth - 1)?
            + phase_change(f, (m, fm), (b, fb), growth, depth - 1)?,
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
    whole_turns(path_phase(f, &path, step, growth)? / (T::TWO * T::PI))
}

/// The change of `arg f` along the polygonal path through `vertices`, each of its edges sampled
/// as [`edge_phase`] samples them, in steps no longer than the vertex's second element on the
/// edge that ends there (each vertex evaluated once; a path that closes on its first vertex
/// reuses its value).
fn path_phase<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    vertices: &[(Complex<T>, T)],
    step: &impl Fn(Complex<T>) -> T,
    growth: T,
) -> Option<T> {
    let (&(first, _), rest) = vertices.split_first()?;
    let f_first = f(first);
    let (mut total, mut from) = (T::ZERO, (first, f_first));
    for &(to, longest) in rest {
        let known = (to == first).then_some(f_first);
        let (phase, f_to) = edge_phase(f, from, (to, known), &|w| step(w).min(longest), growth)?;
        total += phase;
        from = (to, f_to);
    }
    Some(total)
}

/// The change of `arg f` along the segment from `p` to `q`, sampled at least every `step(w)`,
/// refined adaptively ([`phase_change`], with `growth`), and `f(q)`; `None` where a zero is on
/// it or too near. `f(p)` is given, `f(q)` where known.
fn edge_phase<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    (p, fp): (Complex<T>, Complex<T>),
    (q, fq): (Complex<T>, Option<Complex<T>>),
    step: &impl Fn(Complex<T>) -> T,
    growth: T,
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
        total += phase_change(f, (a, fa), (b, fb), growth, REFINEMENT_DEPTH)?;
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
    whole_turns(path_phase(&f, &path, step, growth)? / T::PI)
}

/// The number of zeros inside the rectangle `[a, b] x [-h, h]` of an `f` real on the real axis
/// (`f(conj z) = conj f(z)`): its winding is twice the change of `arg f` along the upper half of
/// the edge, from `b` up, across and down to `a` (both real, where `f` is real), so that only
/// that half is sampled, at least every `step(z)`; `None` where an edge passes through or too
/// near a zero.
pub fn real_axis_zeros_inside<T: Real>(
    f: &impl Fn(Complex<T>) -> Complex<T>,
    (a, b): (T, T),
    h: T,
    step: &impl Fn(Complex<T>) -> T,
) -> Option<usize> {
    let f = budgeted(f, COUNT_EVALUATIONS);
    // The long edge sampled at least twice, the short ones once.
    let path = [
        (Complex::new(b, T::ZERO), T::ZERO),
        (Complex::new(b, h), h),
        (Complex::new(a, h), T::HALF * (b - a)),
        (Complex::new(a, T::ZERO), h),
    ];
    whole_turns(path_phase(&f, &path, step, T::ZERO)? / T::PI)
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
