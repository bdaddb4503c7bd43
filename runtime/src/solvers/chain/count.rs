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

/// The probes a search starts from: one below the frequency it seeks, and one above where
/// there is one.
pub(super) type Starts<T> = (Probe<T>, Option<Probe<T>>);

/// How much farther each probe of [`Frozen::count_near`] steps off an undefined count.
const NUDGE_GROWTH: f64 = 4.0;

/// The most steps of [`Frozen::count_near`] (`NUDGE_GROWTH^NUDGES` is beyond the ratio
/// `COUNT_REACH / COUNT_NUDGE` of either precision).
const NUDGES: usize = 12;

/// How often [`Counting::clear_above`] halves its probe towards the last frequency.
const CLEAR_HALVINGS: usize = 4;

/// Whether the pose is conservative: the chain turns rigidly (every joint's relative rate but
/// the base joint's is zero) and steadily (no angular acceleration).
pub(super) fn conservative<const N: usize, T: Real>(pose: &Pose<N, T>) -> bool {
    pose.rates.iter().skip(1).all(|r| *r == T::ZERO) && pose.accelerations.iter().all(|e| *e == T::ZERO)
}

/// The number of eigenvalues of the links clamped at their tip values below `w`, from their
/// wave numbers at `w` (rods at their own absolute rates).
fn clamped_count<const N: usize, T: Real, Ch: Coupled<N>>(z: &[Complex<T>; N]) -> usize {
    let length = lengths::<N, T, Ch>();
    (0..N)
        .map(|k| {
            if z[k].re <= T::ZERO {
                return 0;
            }
            let kl = z[k].re.sqrt() * length[k];
            let turns = kl / T::PI;
            // Saturating: a rate too large for any count is past every critical speed.
            match End::base(Ch::BASE[k][0], Ch::BASE[k][1]) {
                // k l = n pi.
                End::Pinned => turns.floor().to_usize(),
                // k l = (n - 1/2) pi.
                End::Free => (turns + T::HALF).floor().to_usize(),
                // The clamped rod's eigenvalues and the base's stiffness entry.
                base @ End::Spring(_) => {
                    let (s, c) = kl.sin_cos();
                    let clamped = turns.floor().to_usize();
                    if s == T::ZERO {
                        clamped
                    } else {
                        clamped.saturating_add(end_stiffness_negatives(
                            kl / length[k],
                            kl,
                            (s, c),
                            base,
                            End::Pinned,
                            T::ZERO,
                        ))
                    }
                }
            }
        })
        .fold(0, usize::saturating_add)
}

/// Whether the reduced system gives the characteristic function: no link's block near singular.
fn reduced_holds<const N: usize, S: Scalar>(r: &Reduced<N, S>) -> bool {
    r.conditioning > S::Real::REDUCED_CONDITIONING
}

/// The characteristic function from the reduced system's determinant `det_r`: the whole
/// system's blocks are `[[B0_k, B1_k / l_k], [-C_k, -S_k]]`, each minus `block_determinant`, so
/// that `det = (-1)^N prod_k block_determinant_k det(R)`.
fn from_reduced<const N: usize, S: Scalar>(r: &Reduced<N, S>, det_r: S) -> S {
    r.block_determinant.iter().fold(det_r, |acc, b| acc * -*b)
}

impl<const N: usize, const D: usize, T: Real, Ch: Coupled<N>> Frozen<N, D, T, Ch> {
    /// `J(w)`: the number of eigenvalues of the conservative pose's dynamic stiffness below `w`
    /// (natural frequencies below `w`, plus the drift of a free base), from the inertia of the
    /// tip-value dynamic stiffness `diag(E_k A_k) R(w)` (Hermitian) and the links' wave numbers,
    /// with the characteristic function at `w` from the same factorisation (NaN next to a
    /// link's clamped frequency, where [`Frozen::characteristic`] takes the whole system
    /// instead). `None` exactly at a zero of `K_T` or a clamped eigenvalue (measure zero: the
    /// caller moves off it).
    pub(super) fn count_below(&self, w: T) -> Option<(usize, T)> {
        let co = &self.co;
        let p = parts::<N, T, Ch>(co, Complex::new(w, T::ZERO), false);
        let r = reduce::<N, Complex<T>, Ch>(&p);
        let stiffness: [[Complex<T>; N]; N] =
            core::array::from_fn(|k| core::array::from_fn(|q| r.matrix[k][q] * co.balance_own[k]));
        let (negatives, det_stiffness) = linalg::inertia(stiffness)?;
        let value = if reduced_holds(&r) {
            let det_r = det_stiffness / co.balance_own.iter().fold(T::ONE, |product, &x| product * x);
            from_reduced(&r, Complex::new(det_r, T::ZERO)).re
        } else {
            T::NAN
        };
        Some((clamped_count::<N, T, Ch>(&p.z).saturating_add(negatives), value))
    }

    /// [`Frozen::count_below`] at `w = -i lambda` for a real `lambda` of a pose without gyroscopic
    /// terms (`K + lambda^2 M`, real symmetric: its negative eigenvalues the growth rates above
    /// `lambda`), in real arithmetic. `None` exactly at a zero
    /// of `K_T` or a clamped eigenvalue.
    pub(super) fn count_real(&self, lambda: T) -> Option<usize> {
        let co = &self.co;
        let p = parts_at::<N, T, Ch>(co, lambda, [T::ONE; N]);
        let r = reduce::<N, T, Ch>(&p);
        let stiffness: [[Complex<T>; N]; N] = core::array::from_fn(|k| {
            core::array::from_fn(|q| Complex::new(r.matrix[k][q] * co.balance_own[k], T::ZERO))
        });
        let (negatives, _) = linalg::inertia(stiffness)?;
        let z = p.z.map(|z| Complex::new(z, T::ZERO));
        Some(clamped_count::<N, T, Ch>(&z).saturating_add(negatives))
    }

    /// [`Frozen::count_below`] at `w`, or where it is undefined in floating point the count
    /// nearest to `w` (without the characteristic function's value), searched outward up to
    /// `COUNT_REACH` of `w` (or of the spectral scale). It is undefined at a zero pivot: at an
    /// eigenvalue, or next to a link's clamped frequency, where the pole of `K_T` swamps its
    /// finite part (within about `1e-8` of it). Off by one there only when an eigenvalue is that
    /// close, which the spectrum's refinement settles on the determinant's sign.
    pub(super) fn count_near(&self, w: T) -> Probe<T> {
        if let Some((count, value)) = self.count_below(w) {
            return Probe { at: w, count, value };
        }
        let unit = w.abs().max(self.scale);
        let mut offset = T::COUNT_NUDGE * unit;
        // At most `NUDGES` steps (`COUNT_REACH` is reached in fewer; an infinite `unit`, never).
        for _ in 0..NUDGES {
            let within = offset <= T::COUNT_REACH * unit;
            if !within {
                break;
            }
            for x in [w + offset, w - offset] {
                if let Some((count, _)) = self.count_below(x) {
                    return Probe::count(w, count);
                }
            }
            offset *= c(NUDGE_GROWTH);
        }
        // Nowhere defined: the stiffness is not finite (a rate beyond the range of T), past
        // every critical speed.
        Probe::count(w, usize::MAX / 2)
    }

    /// How many modes are non-oscillatory at a conservative pose: `J` at `NEAR_ZERO` of the
    /// spectral scale (the drift of a free base, and any mode diverging or this near divergence).
    pub(super) fn non_oscillatory_count(&self) -> usize {
        self.count_near(T::NEAR_ZERO * self.scale).count
    }

    /// How many elastic modes diverge (or are within `NEAR_ZERO` of it) at a conservative pose:
    /// the non-oscillatory count less a free base's drift.
    pub(super) fn diverging_count(&self) -> usize {
        self.non_oscillatory_count().saturating_sub(usize::from(base_slides::<N, Ch>()))
    }

    /// How many elastic modes have diverged at a conservative pose: the negative eigenvalues of
    /// its static stiffness, `J(0)`, less a free base's drift.
    pub(super) fn diverged_count(&self) -> usize {
        self.count_near(T::ZERO).count.saturating_sub(usize::from(base_slides::<N, Ch>()))
    }

    /// The characteristic function of the free vibrations, entire in `w`: `det(block_k) det(R)`
    /// over the links' `2 x 2` blocks (the determinant of the whole system, from `N x N` work),
    /// or the whole `3N x 3N` determinant next to a link's clamped frequency, where the reduction
    /// would amplify rounding.
    pub(super) fn characteristic(&self, w: Complex<T>) -> Complex<T> {
        let p = parts::<N, T, Ch>(&self.co, w, false);
        let r = reduce::<N, Complex<T>, Ch>(&p);
        if !reduced_holds(&r) {
            return determinant::<N, D, T, Ch>(&self.co, w);
        }
        from_reduced(&r, linalg::determinant(r.matrix))
    }

    /// [`Frozen::characteristic`] at `w = -i lambda` for a real `lambda` (the real axis of
    /// `lambda = i w`, where it is real and the growth rates lie), in real arithmetic: the same
    /// reduction with every quantity real (undamped), or the whole system's determinant next to
    /// a link's clamped frequency.
    pub(super) fn characteristic_real(&self, lambda: T) -> T {
        let p = parts_at::<N, T, Ch>(&self.co, lambda, [T::ONE; N]);
        let r = reduce::<N, T, Ch>(&p);
        if !reduced_holds(&r) {
            return determinant::<N, D, T, Ch>(&self.co, Complex::new(T::ZERO, -lambda)).re;
        }
        from_reduced(&r, linalg::determinant(r.matrix))
    }
}

/// The counting function of a conservative pose as the spectrum's searches probe it: the frozen
/// pose, and the probe at `NEAR_ZERO` of its spectral scale whose count, the non-oscillatory
/// modes ([`Frozen::non_oscillatory_count`]), the counts leave out (and where the first
/// frequency's search starts).
pub(super) struct Counting<'a, const N: usize, const D: usize, T, Ch> {
    pub(super) at: &'a Frozen<N, D, T, Ch>,
    pub(super) floor: Probe<T>,
}

impl<'a, const N: usize, const D: usize, T: Real, Ch: Coupled<N>> Counting<'a, N, D, T, Ch> {
    pub(super) fn new(at: &'a Frozen<N, D, T, Ch>) -> Self {
        Counting { at, floor: at.count_near(T::NEAR_ZERO * at.scale) }
    }

    /// The count of the oscillatory frequencies below `w`, with the characteristic function's
    /// value there ([`Probe`]): zero up to the floor.
    fn probe(&self, w: T) -> Probe<T> {
        if w <= self.floor.at {
            return Probe::count(w, 0);
        }
        let p = self.at.count_near(w);
        Probe { count: p.count.saturating_sub(self.floor.count), ..p }
    }

    /// The lowest `out.len()` natural frequencies (with the characteristic function's slopes
    /// there), ascending, into `out`: each isolated by bisection on the count and refined as
    /// `accuracy` says (of its index) by regula falsi on the characteristic function (real on
    /// the real axis), none missed and none spurious. Returns the probes the search of the next
    /// frequency would start from (one below it, and one above where a search passed it).
    pub(super) fn frequencies(
        &self,
        out: &mut [Root<T>],
        accuracy: impl Fn(usize) -> Accuracy<T>,
    ) -> Result<Starts<T>, Error> {
        // No frequency below the floor but the non-oscillatory modes, which the counts leave out.
        let mut from = (Probe { count: 0, ..self.floor }, None);
        for (n, slot) in out.iter_mut().enumerate() {
            (*slot, from) = self.next_frequency(n, from, accuracy(n))?;
        }
        Ok(from)
    }

    /// The `n`-th natural frequency as [`Counting::frequencies`] finds it, its search started
    /// from the probes `from` (one below it, and one above where there is one), and the probes
    /// the next search starts from.
    pub(super) fn next_frequency(
        &self,
        n: usize,
        from: Starts<T>,
        accuracy: Accuracy<T>,
    ) -> Result<(Root<T>, Starts<T>), Error> {
        let probe = |w: T| self.probe(w);
        let real = |w: T| self.at.characteristic(Complex::new(w, T::ZERO)).re;
        let isolated = nth_eigenvalue(probe, real, n, from, self.at.scale, accuracy)?;
        // An estimate's next search from above this eigenvalue's isolating bracket (the
        // characteristic function is not small there: regula falsi does not creep off a zero);
        // a full refinement's from just below it (a wide bracket costs it more steps than the
        // creeping).
        let lo = match (accuracy, isolated.above) {
            (Accuracy::Estimate(_), Some(above)) => above,
            _ => probe(isolated.root.at * (T::ONE - T::NEXT_BELOW)),
        };
        Ok((isolated.root, (lo, isolated.beyond)))
    }

    /// A probe between the `wanted`-th natural frequency, `last`, and the next, at least
    /// `clearance` above `last` (the next frequency lies above it): the lower of the probes
    /// `from` that [`Counting::frequencies`] returned, or a new one one spectral scale above
    /// `last` (midway between them where the upper one is taken), bisected back towards it up to
    /// [`CLEAR_HALVINGS`] times where it passes the next frequency. `None` where the next
    /// frequency is nearer `last` than that, or not found so.
    pub(super) fn clear_above(
        &self,
        (wanted, last): (usize, T),
        (lo, mut hi): Starts<T>,
        clearance: T,
    ) -> Option<Probe<T>> {
        if lo.count != wanted {
            return None;
        }
        if lo.at - last >= clearance {
            return Some(lo);
        }
        for _ in 0..CLEAR_HALVINGS {
            let at = match hi {
                Some(hi) => T::HALF * (lo.at + hi.at),
                None => last + self.at.scale,
            };
            if at - last < clearance {
                return None;
            }
            let p = self.probe(at);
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
