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
    /// The move from `start` by `travel` (rad) in `duration` (s): `Err(NonFinite)` unless every
    /// angle is finite, `Err(Duration)` unless the duration is finite and positive.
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
        Pose {
            angles: core::array::from_fn(|j| self.start[j] + self.travel[j] * (tau - sin / two_pi)),
            rates: core::array::from_fn(|j| self.travel[j] / self.duration * (one - cos)),
            accelerations: core::array::from_fn(|j| {
                two_pi * self.travel[j] / (self.duration * self.duration) * sin
            }),
        }
    }
}
