//! Prescribed joint motion: the pose of the chain as a function of time.
//!
//! The joints are kinematically driven (the model's assumption): a [`Motion`] gives the relative
//! angles, rates and accelerations at every instant, and the time-domain solver reads the derived
//! coefficients of the chain at that pose.

use crate::error::finite;
use crate::{Error, Pose, Real};

/// The joints' prescribed motion: the pose at time `t`, s. Its rates and accelerations must be
/// the time derivatives of its angles (the solver takes them as given).
///
/// Any closure `Fn(T) -> Pose<N, T>` is a motion.
pub trait Motion<const N: usize, T = f64> {
    /// The pose at `t`.
    fn pose(&self, t: T) -> Pose<N, T>;
}

impl<const N: usize, T, F: Fn(T) -> Pose<N, T>> Motion<N, T> for F {
    fn pose(&self, t: T) -> Pose<N, T> {
        self(t)
    }
}

/// Every joint turning at a constant relative rate from the angles it has at `t = 0`:
/// `phi_j(t) = phi_j(0) + omega_j t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantRates<const N: usize, T = f64> {
    /// The angles at `t = 0`, rad.
    pub angles: [T; N],
    /// The relative rates, rad/s.
    pub rates: [T; N],
}

impl<const N: usize, T: Real> Motion<N, T> for ConstantRates<N, T> {
    fn pose(&self, t: T) -> Pose<N, T> {
        Pose::of(core::array::from_fn(|j| self.angles[j] + self.rates[j] * t), self.rates)
    }
}

/// A cycloidal rest-to-rest move: every joint travels `travel_j` from `start_j` in `duration`
/// seconds, with rate and acceleration zero at both ends, and rests there after:
///
/// ```text
/// phi_j = start_j + travel_j (tau - sin(2 pi tau) / (2 pi)),  tau = t / duration in [0, 1]
/// omega_j = (travel_j / duration) (1 - cos(2 pi tau)),  eps_j = (2 pi travel_j / duration^2) sin(2 pi tau)
/// ```
///
/// Before `t = 0` the joints rest at `start`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycloidal<const N: usize, T = f64> {
    start: [T; N],
    travel: [T; N],
    duration: T,
}

impl<const N: usize, T: Real> Cycloidal<N, T> {
    /// The move from `start` by `travel` (rad) in `duration` (s). `Err(Duration)` unless the
    /// duration is finite and positive; `Err(NonFinite)` unless every start and travel is finite,
    /// and so is, in the scalar `T`, every joint's end angle `start + travel`, peak rate
    /// `2 travel / duration` and peak acceleration `2 pi travel / duration^2` (a move too short
    /// for its travel, or a travel near the scalar's largest value, overflows them).
    pub fn new(start: [T; N], travel: [T; N], duration: T) -> Result<Self, Error> {
        for &x in &start {
            finite(x, "start")?;
        }
        for &x in &travel {
            finite(x, "travel")?;
        }
        if !duration.is_finite() || duration <= T::ZERO {
            return Err(Error::Duration { duration: duration.to_f64() });
        }
        let two = T::from_f64(2.0);
        for j in 0..N {
            let (rate, acceleration) = peaks(travel[j], duration);
            finite(start[j] + travel[j], "start + travel (the move's end overflows)")?;
            finite(two * rate, "2 travel / duration (the move's peak rate overflows)")?;
            finite(acceleration, "2 pi travel / duration^2 (the move's peak acceleration overflows)")?;
        }
        Ok(Cycloidal { start, travel, duration })
    }

    /// The angles at rest before the move, rad.
    pub fn start(&self) -> [T; N] {
        self.start
    }

    /// Each joint's travel, rad.
    pub fn travel(&self) -> [T; N] {
        self.travel
    }

    /// The move time, s.
    pub fn duration(&self) -> T {
        self.duration
    }

    /// The angles at rest after the move.
    pub fn end(&self) -> [T; N] {
        core::array::from_fn(|j| self.start[j] + self.travel[j])
    }
}

impl<const N: usize, T: Real> Motion<N, T> for Cycloidal<N, T> {
    fn pose(&self, t: T) -> Pose<N, T> {
        // Before the move, and at a NaN time (which compares false with everything).
        if t.partial_cmp(&T::ZERO) != Some(core::cmp::Ordering::Greater) {
            return Pose::of(self.start, [T::ZERO; N]);
        }
        if t >= self.duration {
            return Pose::of(self.end(), [T::ZERO; N]);
        }
        let two_pi = T::from_f64(core::f64::consts::TAU);
        let tau = t / self.duration;
        let (sin, cos) = (two_pi * tau).sin_cos();
        let one = T::one();
        let peaks: [(T, T); N] = core::array::from_fn(|j| peaks(self.travel[j], self.duration));
        Pose {
            angles: core::array::from_fn(|j| self.start[j] + self.travel[j] * (tau - sin / two_pi)),
            rates: core::array::from_fn(|j| peaks[j].0 * (one - cos)),
            accelerations: core::array::from_fn(|j| peaks[j].1 * sin),
        }
    }
}

/// A cycloid's half peak rate `travel / duration` and its peak acceleration
/// `2 pi travel / duration^2`, the latter divided by the duration twice (`duration^2` underflows
/// to zero for a duration that the quotients survive). [`Cycloidal::new`] checks that both, and
/// twice the first, are finite; the pose multiplies them by `1 - cos` (at most 2) and `sin`.
fn peaks<T: Real>(travel: T, duration: T) -> (T, T) {
    let rate = travel / duration;
    (rate, T::from_f64(core::f64::consts::TAU) * (rate / duration))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Whether every angle, rate and acceleration of the move is finite at many instants.
    fn finite_along<const N: usize, T: Real>(m: &Cycloidal<N, T>) -> bool {
        (0..=1000).all(|i| {
            let p = m.pose(m.duration() * T::from_f64(i as f64 / 1000.0));
            p.angles.iter().chain(&p.rates).chain(&p.accelerations).all(|x| x.is_finite())
        })
    }

    fn refused_as_non_finite<const N: usize, T: Real>(r: Result<Cycloidal<N, T>, Error>) -> bool {
        matches!(r, Err(Error::NonFinite { .. }))
    }

    /// A move is accepted only if its end angles, peak rates and peak accelerations are finite in
    /// its scalar: then so is its pose at every instant.
    #[test]
    fn extreme_moves_are_refused_or_finite() {
        // Durations so short that the peak acceleration (1e-300: 6e600) or rate overflows.
        for duration in [1e-300, 1e-160, 5e-324, f64::MIN_POSITIVE, 1e-309] {
            assert!(refused_as_non_finite(Cycloidal::new([0.0], [1.0], duration)), "{duration}");
        }
        // The largest travel: its peak rate overflows in one second, not in four.
        assert!(refused_as_non_finite(Cycloidal::new([0.0], [f64::MAX], 1.0)));
        assert!(refused_as_non_finite(Cycloidal::new([0.0], [-f64::MAX], 1.0)));
        let far = Cycloidal::new([0.0], [f64::MAX], 4.0);
        assert!(far.as_ref().is_ok_and(finite_along), "{far:?}");
        // An end beyond the largest angle.
        assert!(refused_as_non_finite(Cycloidal::new([f64::MAX], [f64::MAX], 1e10)));
        assert!(Cycloidal::new([f64::MAX], [-f64::MAX], 1e10).is_ok_and(|m| finite_along(&m)));
        // Zero travel (and -0.0) in the shortest duration: at rest, nothing to overflow.
        for travel in [0.0, -0.0] {
            let still = Cycloidal::new([0.5], [travel], 5e-324);
            assert!(still.as_ref().is_ok_and(finite_along), "{still:?}");
        }
        // A short move whose square of the duration underflows but whose quotients do not.
        let short = Cycloidal::new([0.0], [1e-200], 1e-170);
        assert!(short.as_ref().is_ok_and(finite_along), "{short:?}");
        // A subnormal travel: in a second it is finite, in as short a time its acceleration is not.
        assert!(Cycloidal::new([0.0], [5e-324], 1.0).is_ok_and(|m| finite_along(&m)));
        assert!(refused_as_non_finite(Cycloidal::new([0.0], [5e-324], 5e-324)));
        // Non-finite starts and travels; durations that are not positive and finite.
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(Cycloidal::new([x, 0.0], [1.0; 2], 1.0), Err(Error::NonFinite { what: "start" }));
            assert_eq!(Cycloidal::new([0.0; 2], [1.0, x], 1.0), Err(Error::NonFinite { what: "travel" }));
        }
        for duration in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, -1e-300] {
            let r = Cycloidal::new([0.0], [1.0], duration);
            assert!(matches!(r, Err(Error::Duration { duration: d }) if d.to_bits() == duration.to_bits()));
        }
    }

    /// The same in f32, whose range ends at 3.4e38 and whose subnormals start below 1.2e-38.
    #[test]
    fn extreme_f32_moves_are_refused_or_finite() {
        for duration in [1e-20f32, 1e-30, 1e-40, f32::MIN_POSITIVE] {
            assert!(refused_as_non_finite(Cycloidal::new([0.0f32], [1.0], duration)), "{duration}");
        }
        assert!(refused_as_non_finite(Cycloidal::new([0.0f32], [f32::MAX], 1.0)));
        assert!(refused_as_non_finite(Cycloidal::new([f32::MAX], [f32::MAX], 1e10)));
        assert!(Cycloidal::new([0.0f32], [f32::MAX], 4.0).is_ok_and(|m| finite_along(&m)));
        assert!(Cycloidal::new([0.0f32], [1.0], 1e-15).is_ok_and(|m| finite_along(&m)));
        assert!(Cycloidal::new([0.0f32], [-0.0], 1e-45).is_ok_and(|m| finite_along(&m)));
        // 1e-300 s rounds to 0 in f32: no duration at all.
        let r = Cycloidal::new([0.0f32], [1.0], f32::from_f64(1e-300));
        assert!(matches!(r, Err(Error::Duration { duration }) if duration == 0.0));
        assert_eq!(Cycloidal::new([f32::NAN], [1.0], 1.0), Err(Error::NonFinite { what: "start" }));
    }
}
