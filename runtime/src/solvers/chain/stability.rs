//! Whether a frozen pose is past a critical speed, the one test of every solver, and the critical
//! speed itself.

use super::*;

/// The fraction of [`divergence_bound`] below which a pose counts as clear of it, with nothing
/// computed: a margin for the rounding of the bound and of the pose's size.
const CLEAR: f64 = 0.99;

/// The fraction of [`divergence_bound`] from which the non-conservative poses' crossings and the
/// critical speed's bisection start: below the bound, where nothing has crossed.
const BELOW_BOUND: f64 = 0.98;

/// The scan in rate samples every this fraction of [`divergence_bound`]: two crossings closer
/// than that pass unseen (the reference the count is held against).
const SCAN_STEP: f64 = 0.5;

/// The most samples of the scan in rate: a pose so far past the bound that the scan would take
/// more, and whose count failed, is not decided (`Error::NoConvergence`).
const SCAN_SAMPLES: usize = 4096;

/// The zeros of the static characteristic function are counted in a square whose edges are
/// sampled this many times per side at least.
const STATIC_SAMPLES: f64 = 4.0;

/// The square around `w = 0` in which [`near_zero_frequency`] counts zeros, as fractions of its
/// half-width: off-centre, so that no edge runs through `w = 0`.
const NEAR_ZERO_EDGES: ([f64; 2], [f64; 2]) = ([-0.97, 1.03], [-1.01, 0.99]);

/// A rotation rate below which no elastic mode of the chain can diverge, rad/s:
/// `(pi / 2 L) sqrt(min E_k A_k / max rho_k A_k)` with `L` the chain's total length.
///
/// In rigid rotation the static stiffness is the strain energy less the centrifugal softening
/// `Omega^2 / 2 int rho A |delta r|^2`. Every point moves by at most the integral of the axial
/// strain from the base along the chain (the joints are compatible), so the softening is at most
/// that of a straight rod of length `L`, whose Rayleigh quotient is at least
/// `(pi / 2 L)^2 min(E A) / max(rho A)`. A free base only adds a rigid drift: by interlacing,
/// its elastic modes diverge no earlier than the pinned chain's. A base spring `k` moves every
/// point by the base's `u_0` too: with `|delta r|^2 <= 2 u_0^2 + 2 (int |strain|)^2` the softening
/// is at most `Omega^2 m u_0^2` (`m` the chain's mass) plus twice the pinned chain's, so that
/// the bound is the smaller of `sqrt(k / 2 m)` and the pinned chain's over `sqrt 2`.
pub(super) fn divergence_bound<const N: usize, T: Real, Ch: Coupled<N>>(payload: T) -> T {
    let constants = Constants::<N, T>::of::<Ch>();
    let total = constants.length.iter().fold(T::ZERO, |sum, &l| sum + l);
    let stiffest_softening = (0..N).fold((T::INFINITY, T::ZERO), |(ea, rho_a), k| {
        let (stiffness, speed) = (constants.axial_stiffness[k], constants.wave_speed[k]);
        (ea.min(stiffness), rho_a.max(stiffness / (speed * speed)))
    });
    // Lumped bodies (hubs, a payload) of mass `m` soften by at most `Omega^2 m L S / min(E A)`
    // (each point within `L` of the base moves by at most `sqrt(L S / min(E A))`, `S` twice the
    // strain energy), so that `Omega^2 < min(E A) / (max(rho A) (2 L / pi)^2 + m L)`.
    let lumped = c::<T>(Ch::HUB_MASS) + payload;
    let reach = T::TWO * total / T::PI;
    let pinned = (stiffest_softening.0 / (stiffest_softening.1 * reach * reach + lumped * total)).sqrt();
    match End::base(Ch::BASE[0][0], Ch::BASE[0][1]) {
        End::Spring(sigma) => {
            let spring = T::from_f64(sigma) * constants.axial_stiffness[0];
            let mass = (0..N).fold(T::ZERO, |m, k| {
                let speed = constants.wave_speed[k];
                m + constants.axial_stiffness[k] / (speed * speed) * constants.length[k]
            }) + lumped;
            (spring / (T::TWO * mass)).sqrt().min(pinned / T::TWO.sqrt())
        }
        End::Pinned | End::Free => pinned,
    }
}

/// The pose with its rates scaled by `t` and its accelerations by `t^2`.
pub(super) fn scaled<const N: usize, T: Real>(pose: &Pose<N, T>, t: T) -> Pose<N, T> {
    Pose {
        angles: pose.angles,
        rates: pose.rates.map(|r| r * t),
        accelerations: pose.accelerations.map(|e| e * t * t),
    }
}

/// The size of a pose against [`divergence_bound`]: its largest absolute rate, or the square
/// root of its largest absolute acceleration, whichever is larger, rad/s.
fn size_of<const N: usize, T: Real>(pose: &Pose<N, T>) -> T {
    largest(absolute(&pose.rates)).max(largest(absolute(&pose.accelerations)).sqrt())
}

/// Whether the pose is clear of [`divergence_bound`] (its size below [`CLEAR`] of it): nothing
/// diverges there and the lowest frequency stays clear of zero, with nothing computed.
pub(super) fn clear_of_divergence<const N: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: T,
) -> bool {
    size_of(pose) < c::<T>(CLEAR) * divergence_bound::<N, T, Ch>(payload)
}

/// `Err(PastCriticalSpeed)` where an elastic mode diverges at a checked pose, its coefficients
/// computed only where it is not clear of divergence.
pub(super) fn check_stable_at<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: T,
) -> Result<(), Error> {
    if clear_of_divergence::<N, T, Ch>(pose, payload) {
        return Ok(());
    }
    Frozen::<N, D, T, Ch>::at(pose, payload).check_stable()
}

impl<const N: usize, const D: usize, T: Real, Ch: Coupled<N>> Frozen<N, D, T, Ch> {
    /// `Err(PastCriticalSpeed)` where an elastic mode diverges at the frozen pose: the one
    /// stability test of the chain solvers.
    ///
    /// Below [`divergence_bound`] (the absolute rates, and the square roots of the absolute
    /// accelerations, all smaller) nothing diverges and nothing is computed. Above it, a
    /// conservative pose (the chain turning rigidly and steadily) is decided by one count: the
    /// modes at or below `NEAR_ZERO` of the spectral scale ([`Frozen::diverging_count`]),
    /// exact by the inertia theorem. A non-conservative pose has no inertia count (its static
    /// stiffness is not symmetric): with its rates scaled by `t` (accelerations by `t^2`) from
    /// the bound up to the pose, a static eigenvalue crosses zero where the static
    /// characteristic function of `mu = t^2` does, and its real zeros are counted by the
    /// argument principle ([`crossing_by_count`]; the scan in rate of
    /// [`Frozen::crossing_by_scan`] where that count cannot be made), with a test for a
    /// frequency near zero at the pose.
    pub(super) fn check_stable(&self) -> Result<(), Error> {
        // Clear of divergence nothing is computed (a solver that goes on checks what it computes).
        if clear_of_divergence::<N, T, Ch>(&self.pose, self.payload) {
            return Ok(());
        }
        if let Err(overflow) = self.check_finite() {
            // Turning rigidly faster than the critical speed (the divergences only grow with the
            // rate): past it, whatever the coefficients' range.
            let rate = largest(absolute(&self.pose.rates));
            let past = conservative(&self.pose)
                && divergence_speed::<N, D, T, Ch>(&self.pose.angles, self.payload)
                    .is_ok_and(|critical| rate > critical);
            return Err(if past { past_critical::<N, D, T, Ch>(&self.pose, self.payload) } else { overflow });
        }
        self.verdict(true)
    }

    /// `Err(NonFinite)` where the pose's rates or accelerations are so large that its derived
    /// coefficients overflow the scalar.
    pub(super) fn check_finite(&self) -> Result<(), Error> {
        if self.co.is_finite() { Ok(()) } else { Err(overflow()) }
    }

    /// [`Frozen::check_stable`], a non-conservative pose's crossing counted (`by_count`) or
    /// scanned.
    fn verdict(&self, by_count: bool) -> Result<(), Error> {
        let pose = &self.pose;
        if clear_of_divergence::<N, T, Ch>(pose, self.payload) {
            return Ok(());
        }
        // A conservative pose: one count at (next to) `w = 0`.
        if conservative(pose) {
            return if self.diverging_count() == 0 {
                Ok(())
            } else {
                Err(past_critical::<N, D, T, Ch>(pose, self.payload))
            };
        }
        let start = c::<T>(BELOW_BOUND) * divergence_bound::<N, T, Ch>(self.payload) / size_of(pose);
        let counted = if by_count && Ch::SERIAL { crossing_by_count::<N, T, Ch>(pose, start) } else { None };
        let crossed = match counted {
            Some(crossed) => crossed,
            None => self.crossing_by_scan(start).ok_or(Error::NoConvergence)?,
        };
        if !crossed && !self.near_zero_frequency() {
            return Ok(());
        }
        Err(past_critical::<N, D, T, Ch>(pose, self.payload))
    }

    /// Whether the static determinant changes sign between the fraction `start` of the pose's
    /// rates (accelerations by its square) and the pose, sampled every [`SCAN_STEP`] of the
    /// divergence bound in rate: two crossings closer than that pass unseen. `None` where that
    /// takes more than [`SCAN_SAMPLES`] samples and none crossed.
    fn crossing_by_scan(&self, start: T) -> Option<bool> {
        let pose = &self.pose;
        let det_at =
            |t: T| static_determinant::<N, D, T, Ch>(&Ch::coefficients(&scaled(pose, t), self.payload));
        let step = c::<T>(SCAN_STEP) * divergence_bound::<N, T, Ch>(self.payload) / size_of(pose);
        let mut t = start;
        let mut previous = det_at(t);
        // Up to the first crossing only: a pose far past the critical speed costs no more samples
        // than one just past it.
        for _ in 0..SCAN_SAMPLES {
            t = (t + step).min(T::ONE);
            let current = if t >= T::ONE { static_determinant::<N, D, T, Ch>(&self.co) } else { det_at(t) };
            if !current.is_finite() || current == T::ZERO || current.signum() != previous.signum() {
                return Some(true);
            }
            if t >= T::ONE {
                return Some(false);
            }
            previous = current;
        }
        None
    }

    /// Whether a free vibration lies within `NEAR_ZERO` of the spectral scale from `w = 0`.
    fn near_zero_frequency(&self) -> bool {
        let delta = T::NEAR_ZERO * self.scale;
        let det = |w: Complex<T>| determinant::<N, D, T, Ch>(&self.co, w);
        let mut zeros = [Complex::new(T::ZERO, T::ZERO); 4];
        let ([left, right], [bottom, top]) = NEAR_ZERO_EDGES;
        let edges = |a: f64, b: f64| (c::<T>(a) * delta, c::<T>(b) * delta);
        let sampling = delta / c(STATIC_SAMPLES);
        !matches!(zeros_in(&det, edges(left, right), edges(bottom, top), sampling, &mut zeros), Ok(0))
    }
}

/// [`Frozen::check_stable`] with the non-conservative poses' scan in rate instead of the count
/// (the reference the tests hold the count against).
#[cfg(feature = "reference")]
pub fn check_stable_by_scan<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
) -> Result<(), Error> {
    match route::<N, T, Ch>(pose)? {
        Route::Rod => rod::check_stable::<N, T, Ch::FirstLink>(pose, Payload::NONE),
        Route::Chain => {
            let frozen = Frozen::<N, D, T, Ch>::at(pose, T::ZERO);
            frozen.check_finite()?;
            frozen.verdict(false)
        }
    }
}

/// Whether a static eigenvalue crosses zero between the fraction `start` of the pose's rates
/// and the pose (`mu = t^2` from `start^2` to 1), by the argument principle: the static
/// characteristic function is entire in `mu` ([`static_characteristic`]), its zeros in the
/// square `[start^2, 1] x [-(1 - start^2), 1 - start^2]` are counted along its edge and isolated
/// ([`zeros_in`]), and a real one is a crossing (a complex pair is none: the static stiffness of a
/// non-conservative pose is not symmetric). The function is real on the real axis, so that a
/// change of sign between the ends decides a crossing at once. `None` where the count cannot be
/// made.
fn crossing_by_count<const N: usize, T: Real, Ch: Coupled<N>>(pose: &Pose<N, T>, start: T) -> Option<bool> {
    let serial = Ch::serial(pose);
    let from = start * start;
    let width = T::ONE - from;
    let nan = Complex::new(T::NAN, T::NAN);
    let f = |mu: Complex<T>| static_characteristic::<N, T, Ch>(&serial, mu).unwrap_or(nan);
    // Real on the real axis: a change of sign between the ends is a crossing, without a count.
    let (at_start, at_pose) = (f(Complex::new(from, T::ZERO)).re, f(Complex::new(T::ONE, T::ZERO)).re);
    if at_start.is_finite() && at_pose.is_finite() && at_start.signum() != at_pose.signum() {
        return Some(true);
    }
    let mut zeros = [Complex::new(T::ZERO, T::ZERO); 8];
    let found = zeros_in(&f, (from, T::ONE), (-width, width), width / c(STATIC_SAMPLES), &mut zeros).ok()?;
    let found = zeros.get(..found)?;
    Some(found.iter().any(|z| z.im.abs() <= T::RESOLUTION * width))
}

/// The refusal of a pose past the critical speed: its largest absolute link rate and
/// acceleration, and the critical speed at the pose's angles.
pub(super) fn past_critical<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: T,
) -> Error {
    Error::PastCriticalSpeed {
        rate: largest(absolute(&pose.rates)).to_f64(),
        acceleration: largest(absolute(&pose.accelerations)).to_f64(),
        critical: divergence_speed::<N, D, T, Ch>(&pose.angles, payload).map_or(f64::NAN, Real::to_f64),
    }
}

/// The rigid rotation rate (joints locked at `angles`) at which the first elastic mode diverges:
/// where the static stiffness first has a negative eigenvalue ([`Frozen::diverged_count`]).
pub(super) fn divergence_speed<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    angles: &[T; N],
    payload: T,
) -> Result<T, Error> {
    // Rigid rotation is conservative: the count of the static stiffness's negative eigenvalues
    // grows with the rate (the centrifugal softening `-Omega^2 M_c` is semi-definite), so a
    // bisection on it from the proven bound finds the first divergence to the last bit.
    let past =
        |rate: T| Frozen::<N, D, T, Ch>::at(&Pose::rigid_of(*angles, rate), payload).diverged_count() > 0;
    let bound = divergence_bound::<N, T, Ch>(payload);
    first_past(past, c::<T>(BELOW_BOUND) * bound, T::TWO * bound)
}

/// The rigid rotation rate at the joint angles `angles` (the chain turning as one) at which its
/// first elastic mode diverges, rad/s: past it every solver but `growth_rates` refuses the pose
/// (the `critical` of `Error::PastCriticalSpeed`). A free base also drifts along its guide at any
/// nonzero rate: a rigid mode, which `growth_rates` reports and [`steady_state`] refuses.
pub fn critical_speed<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    angles: &[T; N],
    payload: Payload<T>,
) -> Result<T, Error> {
    if N > 1 && Ch::BENDS {
        return bending_critical_speed::<N, D, T, Ch>(angles, payload);
    }
    match route::<N, T, Ch>(&Pose::of(*angles, [T::ZERO; N]))? {
        Route::Rod => rod::critical_speed::<N, T, Ch::FirstLink>(angles, payload),
        Route::Chain => divergence_speed::<N, D, T, Ch>(angles, payload.mass),
    }
}
