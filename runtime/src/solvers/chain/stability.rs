//! Whether a frozen pose is past a critical speed, the one test of every solver, and the critical
//! speed itself.

use super::*;

/// A rotation rate below which no elastic mode of the chain can diverge, rad/s:
/// `(pi / 2 L) sqrt(min E_k A_k / max rho_k A_k)` with `L` the chain's total length.
///
/// In rigid rotation the static stiffness is the strain energy less the centrifugal softening
/// `Omega^2 / 2 int rho A |delta r|^2`. Every point moves by at most the integral of the axial
/// strain from the base along the chain (the joints are compatible), so the softening is at most
/// that of a straight rod of length `L`, whose Rayleigh quotient is at least
/// `(pi / 2 L)^2 min(E A) / max(rho A)`. A free base only adds a rigid drift: by interlacing,
/// its elastic modes diverge no earlier than the pinned chain's.
pub(super) fn divergence_bound<const N: usize, Ch: Coupled<N>>() -> Real {
    let total: Real = Ch::LENGTH.iter().sum();
    let stiffest_softening = (0..N).fold((Real::INFINITY, 0.0 as Real), |(ea, rho_a), k| {
        let c = Ch::WAVE_SPEED[k];
        (ea.min(Ch::AXIAL_STIFFNESS[k]), rho_a.max(Ch::AXIAL_STIFFNESS[k] / (c * c)))
    });
    super::super::consts::PI / (2.0 * total) * float::sqrt(stiffest_softening.0 / stiffest_softening.1)
}

/// The pose with its rates scaled by `t` and its accelerations by `t^2`.
pub(super) fn scaled<const N: usize>(pose: &Pose<N>, t: Real) -> Pose<N> {
    Pose {
        angles: pose.angles,
        rates: pose.rates.map(|r| r * t),
        accelerations: pose.accelerations.map(|e| e * t * t),
    }
}

/// The size of a pose against [`divergence_bound`]: its largest absolute rate, or the square
/// root of its largest absolute acceleration, whichever is larger, rad/s.
fn size_of<const N: usize>(pose: &Pose<N>) -> Real {
    largest(absolute(&pose.rates)).max(float::sqrt(largest(absolute(&pose.accelerations))))
}

/// Whether the pose is clear of [`divergence_bound`] (its size below 0.99 of it): nothing
/// diverges there and the lowest frequency stays clear of zero, with nothing computed.
pub(super) fn clear_of_divergence<const N: usize, Ch: Coupled<N>>(pose: &Pose<N>) -> bool {
    size_of(pose) < 0.99 * divergence_bound::<N, Ch>()
}

/// `Err(PastCriticalSpeed)` where an elastic mode diverges at the frozen pose: the one stability
/// test of the chain solvers.
///
/// Below [`divergence_bound`] (the absolute rates, and the square roots of the absolute
/// accelerations, all smaller) nothing diverges and nothing is computed. Above it, a
/// conservative pose (the chain turning rigidly and steadily) is decided by one count: the
/// modes at or below [`NEAR_ZERO`] of the spectral scale ([`diverging_count`]), exact by the
/// inertia theorem. A non-conservative pose has no inertia count (its static stiffness is not
/// symmetric): with its rates scaled by `t` (accelerations by `t^2`) from the bound up to the
/// pose, a static eigenvalue crosses zero where the static characteristic function of
/// `mu = t^2` does, and its real zeros are counted by the argument principle
/// ([`crossing_by_count`]; the scan in rate of [`crossing_by_scan`] where that count cannot be
/// made), with a test for a frequency near zero at the pose.
pub(super) fn check_stable<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
) -> Result<(), Error> {
    verdict::<N, D, Ch>(pose, co, true)
}

/// [`check_stable`] with the non-conservative poses' scan in rate instead of the count (the
/// reference the tests hold the count against).
#[doc(hidden)]
pub fn check_stable_by_scan<const N: usize, const D: usize, Ch: Coupled<N>>(pose: &Pose<N>) -> Result<(), Error> {
    pose.check()?;
    verdict::<N, D, Ch>(pose, &Ch::coefficients(pose), false)
}

/// [`check_stable`], a non-conservative pose's crossing counted (`by_count`) or scanned.
fn verdict<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
    by_count: bool,
) -> Result<(), Error> {
    if N == 1 {
        return rod::check_stable::<N, Ch::FirstLink>(pose);
    }
    if clear_of_divergence::<N, Ch>(pose) {
        return Ok(());
    }
    // A conservative pose: one count at (next to) `w = 0`.
    if conservative(pose) {
        return if diverging_count::<N, Ch>(co) == 0 { Ok(()) } else { Err(past_critical::<N, D, Ch>(pose)) };
    }
    let start = 0.98 * divergence_bound::<N, Ch>() / size_of(pose);
    let counted = if by_count && Ch::SERIAL { crossing_by_count::<N, Ch>(pose, start) } else { None };
    let crossed = counted.unwrap_or_else(|| crossing_by_scan::<N, D, Ch>(pose, co, start));
    if !crossed && !near_zero_frequency::<N, D, Ch>(co) {
        return Ok(());
    }
    Err(past_critical::<N, D, Ch>(pose))
}

/// Whether a static eigenvalue crosses zero between the fraction `start` of the pose's rates
/// and the pose (`mu = t^2` from `start^2` to 1), by the argument principle: the static
/// characteristic function is entire in `mu` ([`static_characteristic`]), its zeros in the
/// square `[start^2, 1] x [-(1 - start^2), 1 - start^2]` are counted along its edge and isolated
/// ([`zeros_in`]), and a real one is a crossing (a complex pair is none: the static stiffness of a
/// non-conservative pose is not symmetric). The function is real on the real axis, so that a
/// change of sign between the ends decides a crossing at once. `None` where the count cannot be
/// made.
fn crossing_by_count<const N: usize, Ch: Coupled<N>>(pose: &Pose<N>, start: Real) -> Option<bool> {
    let serial = Ch::serial(pose);
    let from = start * start;
    let width = 1.0 - from;
    let nan = Complex::new(Real::NAN, Real::NAN);
    let f = |mu: Complex<Real>| static_characteristic::<N, Ch>(&serial, mu).unwrap_or(nan);
    // Real on the real axis: a change of sign between the ends is a crossing, without a count.
    let (at_start, at_pose) = (f(Complex::new(from, 0.0)).re, f(Complex::new(1.0, 0.0)).re);
    if at_start.is_finite() && at_pose.is_finite() && at_start.signum() != at_pose.signum() {
        return Some(true);
    }
    let mut zeros = [Complex::new(0.0, 0.0); 8];
    let found = zeros_in(&f, (from, 1.0), (-width, width), 0.25 * width, &mut zeros).ok()?;
    let found = zeros.get(..found)?;
    Some(found.iter().any(|z| z.im.abs() <= RESOLUTION * width))
}

/// Whether the static determinant changes sign between the fraction `start` of the pose's rates
/// (accelerations by its square) and the pose, sampled every half divergence bound in rate: two
/// crossings closer than that pass unseen.
fn crossing_by_scan<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
    start: Real,
) -> bool {
    let det_at = |t: Real| static_determinant::<N, D, Ch>(&Ch::coefficients(&scaled(pose, t)));
    let step = 0.5 * divergence_bound::<N, Ch>() / size_of(pose);
    let mut t = start;
    let mut previous = det_at(t);
    // Up to the first crossing only: a pose far past the critical speed costs no more samples
    // than one just past it.
    loop {
        t = (t + step).min(1.0);
        let current = if t >= 1.0 { static_determinant::<N, D, Ch>(co) } else { det_at(t) };
        if !current.is_finite() || current == 0.0 || current.signum() != previous.signum() {
            return true;
        }
        if t >= 1.0 {
            return false;
        }
        previous = current;
    }
}

/// The refusal of a pose past the critical speed: the largest absolute link rate and the
/// critical speed at the pose's angles.
pub(super) fn past_critical<const N: usize, const D: usize, Ch: Coupled<N>>(pose: &Pose<N>) -> Error {
    Error::PastCriticalSpeed {
        rate: crate::Real::to_f64(largest(absolute(&pose.rates))),
        critical: divergence_speed::<N, D, Ch>(&pose.angles).map_or(f64::NAN, crate::Real::to_f64),
    }
}

/// Whether a free vibration lies within [`NEAR_ZERO`] of the spectral scale from `w = 0`.
pub(super) fn near_zero_frequency<const N: usize, const D: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
) -> bool {
    let delta = NEAR_ZERO * spectral_scale::<N, Ch>(co);
    let det = |w: Complex<Real>| determinant::<N, D, Ch>(co, w);
    let mut zeros = [Complex::new(0.0, 0.0); 4];
    // Off-centre edges, so that no edge runs through w = 0.
    !matches!(
        zeros_in(
            &det,
            (-0.97 * delta, 1.03 * delta),
            (-1.01 * delta, 0.99 * delta),
            0.25 * delta,
            &mut zeros
        ),
        Ok(0)
    )
}

/// The rigid rotation rate (joints locked at `angles`) at which the first elastic mode diverges:
/// where the static stiffness first has a negative eigenvalue ([`diverged_count`]).
pub(super) fn divergence_speed<const N: usize, const D: usize, Ch: Coupled<N>>(
    angles: &[Real; N],
) -> Result<Real, Error> {
    // Rigid rotation is conservative: the count of the static stiffness's negative eigenvalues
    // grows with the rate (the centrifugal softening `-Omega^2 M_c` is semi-definite), so a
    // bisection on it from the proven bound finds the first divergence to the last bit.
    let past = |rate: Real| diverged_count::<N, Ch>(&Ch::coefficients(&Pose::rigid_of(*angles, rate))) > 0;
    let bound = divergence_bound::<N, Ch>();
    first_past(past, 0.98 * bound, 2.0 * bound)
}

/// The rigid rotation rate at the joint angles `angles` (the chain turning as one) at which its
/// first elastic mode diverges, rad/s: past it every solver but `growth_rates` refuses the pose
/// (the `critical` of `Error::PastCriticalSpeed`). A free base also drifts along its guide at any
/// nonzero rate: a rigid mode, which `growth_rates` reports and [`steady_state`] refuses.
pub fn critical_speed<const N: usize, const D: usize, Ch: Coupled<N>>(
    angles: &[Real; N],
) -> Result<Real, Error> {
    if N == 1 {
        return rod::critical_speed::<N, Ch::FirstLink>(angles);
    }
    Pose::of(*angles, [0.0; N]).check()?;
    divergence_speed::<N, D, Ch>(angles)
}
