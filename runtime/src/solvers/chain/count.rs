//! The conservative pose's free vibrations by counting (Wittrick-Williams), the stability test
//! and the critical speed as counts at `w = 0`.
//!
//! Where the joints are locked (no relative rate) and nothing accelerates, the chain turns
//! rigidly and steadily: in the turning frame it is a gyroscopic system `M u'' + G u' + K u = f`
//! with `M`, `K` symmetric and `G` skew, whose dynamic stiffness `K + i w G - w^2 M` is Hermitian
//! at real `w`. Condensed on the tip values `T_k` (the links' interiors solved exactly), it is
//! `K_T(w) = diag(E_k A_k) R(w)` with `R` the reduced system of [`reduce`], and by
//! Haynsworth's inertia additivity the number of negative eigenvalues of the whole dynamic
//! stiffness is
//!
//! ```text
//! J(w) = J_0(w) + s(K_T(w))
//! ```
//!
//! with `s` the negative eigenvalues of the `N x N` matrix `K_T` and `J_0` those of the links
//! clamped at their tip values (rods at their own rates: `k l = n pi`, or `(n - 1/2) pi` for a
//! link whose base slides). Where the static stiffness is positive definite (below the critical
//! speed) every `x` has exactly one positive root `w` of `x* (K + i w G - w^2 M) x`, the
//! eigenvalues are the min-max values of that root (the gyroscopic Rayleigh functional), and
//! `J(w)` is the number of natural frequencies below `w`, none missed. A free base adds one
//! negative direction, its drift, counted once at every `w > 0`.

use super::*;

/// Whether the pose is conservative: the chain turns rigidly (every joint's relative rate but
/// the base joint's is zero) and steadily (no angular acceleration).
pub(super) fn conservative<const N: usize>(pose: &Pose<N>) -> bool {
    pose.rates.iter().skip(1).all(|r| *r == 0.0) && pose.accelerations.iter().all(|e| *e == 0.0)
}

/// The number of eigenvalues of the links clamped at their tip values below `w`, from their
/// wave numbers at `w` (rods at their own absolute rates).
fn clamped_count<const N: usize, Ch: Coupled<N>>(z: &[Complex<Real>; N]) -> usize {
    (0..N)
        .map(|k| {
            if z[k].re <= 0.0 {
                return 0;
            }
            let turns = float::sqrt(z[k].re) * Ch::LENGTH[k] / super::super::consts::PI;
            // A sliding base: k l = (n - 1/2) pi; a pinned one: k l = n pi.
            let shift = if end_is_free(Ch::BASE[k][0]) { 0.5 } else { 0.0 };
            // Saturating: a rate too large for any count is past every critical speed.
            float::floor(turns + shift) as usize
        })
        .fold(0, usize::saturating_add)
}

/// `J(w)`: the number of eigenvalues of the conservative pose's dynamic stiffness below `w`
/// (natural frequencies below `w`, plus the drift of a free base), from the inertia of the
/// tip-value dynamic stiffness `diag(E_k A_k) R(w)` (Hermitian) and the links' wave numbers, with
/// the characteristic function at `w` from the same factorisation (NaN next to a link's clamped
/// frequency, where [`characteristic`] takes the whole system instead). `None` exactly at a zero
/// of `K_T` or a clamped eigenvalue (measure zero: the caller moves off it).
pub(super) fn count_below<const N: usize, Ch: Coupled<N>>(co: &Coefficients<N>, w: Real) -> Option<(usize, Real)> {
    let p = parts::<N, Ch>(co, Complex::new(w, 0.0), false);
    let r = reduce::<N, Ch>(&p);
    let stiffness: [[Complex<Real>; N]; N] =
        core::array::from_fn(|k| core::array::from_fn(|q| r.matrix[k][q] * co.balance_own[k]));
    let (negatives, det_stiffness) = linalg::inertia(stiffness)?;
    let value = if reduced_holds(&r) {
        let det_r = det_stiffness / co.balance_own.iter().product::<Real>();
        from_reduced(&r, Complex::new(det_r, 0.0)).re
    } else {
        Real::NAN
    };
    Some((clamped_count::<N, Ch>(&p.z).saturating_add(negatives), value))
}

/// [`count_below`] at `w`, or where it is undefined in floating point the count nearest to `w`
/// (without the characteristic function's value), searched outward up to `COUNT_REACH` of `w` (or of
/// the spectral scale). It is undefined at a zero pivot: at an eigenvalue, or next to a link's
/// clamped frequency, where the pole of `K_T` swamps its finite part (within about `1e-8` of it).
/// Off by one there only when an eigenvalue is that close, which the spectrum's refinement
/// settles on the determinant's sign.
fn count_near<const N: usize, Ch: Coupled<N>>(co: &Coefficients<N>, w: Real, scale: Real) -> Probe {
    if let Some((count, value)) = count_below::<N, Ch>(co, w) {
        return Probe { at: w, count, value };
    }
    let unit = w.abs().max(scale);
    let mut offset = COUNT_NUDGE * unit;
    while offset <= COUNT_REACH * unit {
        for x in [w + offset, w - offset] {
            if let Some((count, _)) = count_below::<N, Ch>(co, x) {
                return Probe::count(w, count);
            }
        }
        offset *= 4.0;
    }
    // Nowhere defined: the stiffness is not finite (a rate beyond the range of Real), past
    // every critical speed.
    Probe::count(w, usize::MAX / 2)
}

/// How many modes are non-oscillatory at a conservative pose: `J` at [`NEAR_ZERO`] of the
/// spectral scale (the drift of a free base, and any mode diverging or this near divergence).
pub(super) fn non_oscillatory_count<const N: usize, Ch: Coupled<N>>(co: &Coefficients<N>) -> usize {
    let scale = spectral_scale::<N, Ch>(co);
    count_near::<N, Ch>(co, NEAR_ZERO * scale, scale).count
}

/// How many elastic modes diverge (or are within [`NEAR_ZERO`] of it) at a conservative pose:
/// the non-oscillatory count less a free base's drift.
pub(super) fn diverging_count<const N: usize, Ch: Coupled<N>>(co: &Coefficients<N>) -> usize {
    non_oscillatory_count::<N, Ch>(co).saturating_sub(usize::from(base_slides::<N, Ch>()))
}

/// How many elastic modes have diverged at a conservative pose: the negative eigenvalues of its
/// static stiffness, `J(0)`, less a free base's drift.
pub(super) fn diverged_count<const N: usize, Ch: Coupled<N>>(co: &Coefficients<N>) -> usize {
    let scale = spectral_scale::<N, Ch>(co);
    count_near::<N, Ch>(co, 0.0, scale).count.saturating_sub(usize::from(base_slides::<N, Ch>()))
}

/// The characteristic function of the free vibrations, entire in `w`: `det(block_k) det(R)`
/// over the links' `2 x 2` blocks (the determinant of the whole system, from `N x N` work),
/// or the whole `3N x 3N` determinant next to a link's clamped frequency, where the reduction
/// would amplify rounding.
pub(super) fn characteristic<const N: usize, const D: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
    w: Complex<Real>,
) -> Complex<Real> {
    let p = parts::<N, Ch>(co, w, false);
    let r = reduce::<N, Ch>(&p);
    if !reduced_holds(&r) {
        return determinant::<N, D, Ch>(co, w);
    }
    from_reduced(&r, linalg::determinant(r.matrix))
}

/// Whether the reduced system gives the characteristic function: no link's block near singular.
fn reduced_holds<const N: usize>(r: &Reduced<N>) -> bool {
    r.conditioning > REDUCED_CONDITIONING
}

/// The characteristic function from the reduced system's determinant `det_r`: the whole
/// system's blocks are `[[B0_k, B1_k / l_k], [-C_k, -S_k]]`, each minus `block_determinant`, so
/// that `det = (-1)^N prod_k block_determinant_k det(R)`.
fn from_reduced<const N: usize>(r: &Reduced<N>, det_r: Complex<Real>) -> Complex<Real> {
    r.block_determinant.iter().fold(det_r, |acc, b| acc * -*b)
}

/// The counting function of a conservative pose as the spectrum's searches probe it: its
/// coefficients, its spectral scale, and the probe at [`NEAR_ZERO`] of that scale whose count,
/// the non-oscillatory modes ([`non_oscillatory_count`]), the counts leave out (and where the
/// first frequency's search starts).
pub(super) struct Counting<'a, const N: usize> {
    co: &'a Coefficients<N>,
    pub(super) scale: Real,
    pub(super) floor: Probe,
}

impl<'a, const N: usize> Counting<'a, N> {
    pub(super) fn new<Ch: Coupled<N>>(co: &'a Coefficients<N>) -> Self {
        let scale = spectral_scale::<N, Ch>(co);
        Counting { co, scale, floor: count_near::<N, Ch>(co, NEAR_ZERO * scale, scale) }
    }

    /// The count of the oscillatory frequencies below `w`, with the characteristic function's
    /// value there ([`Probe`]): zero up to the floor.
    fn probe<Ch: Coupled<N>>(&self, w: Real) -> Probe {
        if w <= self.floor.at {
            return Probe::count(w, 0);
        }
        let p = count_near::<N, Ch>(self.co, w, self.scale);
        Probe { count: p.count.saturating_sub(self.floor.count), ..p }
    }

    /// The lowest `out.len()` natural frequencies (with the characteristic function's slopes
    /// there), ascending, into `out`: each isolated by bisection on the count and refined as
    /// `accuracy` says (of its index) by regula falsi on the characteristic function (real on
    /// the real axis), none missed and none spurious. Returns the probes the search of the next
    /// frequency would start from (one below it, and one above where a search passed it).
    pub(super) fn frequencies<const D: usize, Ch: Coupled<N>>(
        &self,
        out: &mut [Root],
        accuracy: impl Fn(usize) -> Accuracy,
    ) -> Result<(Probe, Option<Probe>), Error> {
        // No frequency below the floor but the non-oscillatory modes, which the counts leave out.
        let mut from = (Probe { count: 0, ..self.floor }, None);
        for (n, slot) in out.iter_mut().enumerate() {
            (*slot, from) = self.next_frequency::<D, Ch>(n, from, accuracy(n))?;
        }
        Ok(from)
    }

    /// The `n`-th natural frequency as [`Counting::frequencies`] finds it, its search started
    /// from the probes `from` (one below it, and one above where there is one), and the probes
    /// the next search starts from.
    pub(super) fn next_frequency<const D: usize, Ch: Coupled<N>>(
        &self,
        n: usize,
        from: (Probe, Option<Probe>),
        accuracy: Accuracy,
    ) -> Result<(Root, (Probe, Option<Probe>)), Error> {
        let probe = |w: Real| self.probe::<Ch>(w);
        let real = |w: Real| characteristic::<N, D, Ch>(self.co, Complex::new(w, 0.0)).re;
        let isolated = nth_eigenvalue(probe, real, n, from, self.scale, accuracy)?;
        // An estimate's next search from above this eigenvalue's isolating bracket (the
        // characteristic function is not small there: regula falsi does not creep off a zero);
        // a full refinement's from just below it (a wide bracket costs it more steps than the
        // creeping).
        let lo = match (accuracy, isolated.above) {
            (Accuracy::Estimate(_), Some(above)) => above,
            _ => probe(isolated.root.at * (1.0 - NEXT_BELOW)),
        };
        Ok((isolated.root, (lo, isolated.beyond)))
    }

    /// A probe between the `wanted`-th natural frequency, `last`, and the next, at least
    /// `clearance` above `last` (the next frequency lies above it): the lower of the probes
    /// `from` that [`Counting::frequencies`] returned, or a new one one spectral scale above
    /// `last` (midway between them where the upper one is taken), bisected back towards it up to
    /// four times where it passes the next frequency. `None` where the next frequency is nearer
    /// `last` than that, or not found so.
    pub(super) fn clear_above<Ch: Coupled<N>>(
        &self,
        (wanted, last): (usize, Real),
        (lo, mut hi): (Probe, Option<Probe>),
        clearance: Real,
    ) -> Option<Probe> {
        if lo.count != wanted {
            return None;
        }
        if lo.at - last >= clearance {
            return Some(lo);
        }
        for _ in 0..4 {
            let at = match hi {
                Some(hi) => 0.5 * (lo.at + hi.at),
                None => last + self.scale,
            };
            if at - last < clearance {
                return None;
            }
            let p = self.probe::<Ch>(at);
            if p.count == wanted {
                return Some(p);
            }
            if p.count < wanted {
                return None; // not a counting function's: refuse
            }
            hi = Some(p);
        }
        None
    }
}
