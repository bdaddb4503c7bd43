use crate::Real;
use crate::error::{Error, finite};

/// The frozen joint state of an `N`-link chain: relative joint angles `phi_j` (rad), rates
/// `omega_j` (rad/s) and angular accelerations `eps_j` (rad/s^2), joint `j` driving link `j`.
///
/// Absolute quantities follow by summation: `theta_i = phi_1 + ... + phi_i`, and likewise the
/// absolute rate `Omega_i` and acceleration; the generated solvers compute those sums as derived.
///
/// The scalar `T` (`f64` unless given) is the precision every solver computes in: a pose in
/// `f32`, with a frequency in `f32`, runs the solver in single precision.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose<const N: usize, T = f64> {
    /// Relative joint angles `phi_j`, rad.
    pub angles: [T; N],
    /// Relative joint rates `omega_j = d phi_j / dt`, rad/s.
    pub rates: [T; N],
    /// Relative joint accelerations `eps_j = d omega_j / dt`, rad/s^2.
    pub accelerations: [T; N],
}

impl<const N: usize> Pose<N> {
    /// A pose with the given angles and rates and no angular acceleration (in `f64`;
    /// [`Pose::of`] in another scalar).
    pub const fn new(angles: [f64; N], rates: [f64; N]) -> Self {
        Pose { angles, rates, accelerations: [0.0; N] }
    }

    /// All joints at zero angle, at rest (in `f64`; `Pose::<N, f32>::default()` in `f32`).
    pub const fn at_rest() -> Self {
        Pose::new([0.0; N], [0.0; N])
    }

    /// A pose whose every relative rate is zero but the first: the chain turns rigidly at `rate`
    /// (in `f64`; [`Pose::rigid_of`] in another scalar).
    pub const fn rigid(angles: [f64; N], rate: f64) -> Self {
        Pose::rigid_of(angles, rate)
    }
}

impl<const N: usize, T: Real> Pose<N, T> {
    /// A pose in the scalar `T` with the given angles and rates and no angular acceleration:
    /// `Pose::<2, f32>::of([0.2, 1.0], [100.0, 50.0])` runs the solvers in single precision.
    pub const fn of(angles: [T; N], rates: [T; N]) -> Self {
        Pose { angles, rates, accelerations: [T::ZERO; N] }
    }

    /// [`Pose::rigid`] in the scalar `T`.
    pub const fn rigid_of(angles: [T; N], rate: T) -> Self {
        let mut rates = [T::ZERO; N];
        if N > 0 {
            rates[0] = rate;
        }
        Pose::of(angles, rates)
    }

    /// The same pose in the scalar `U` (rounded to it).
    pub fn cast<U: Real>(&self) -> Pose<N, U> {
        let to = |v: [T; N]| v.map(|x| U::from_f64(x.to_f64()));
        Pose { angles: to(self.angles), rates: to(self.rates), accelerations: to(self.accelerations) }
    }

    /// The same pose with the given joint accelerations.
    pub const fn with_accelerations(mut self, accelerations: [T; N]) -> Self {
        self.accelerations = accelerations;
        self
    }

    /// `Err(NonFinite)` if any component is NaN or infinite.
    pub fn check(&self) -> Result<(), Error> {
        for &a in &self.angles {
            finite(a, "pose.angles")?;
        }
        for &r in &self.rates {
            finite(r, "pose.rates")?;
        }
        for &e in &self.accelerations {
            finite(e, "pose.accelerations")?;
        }
        Ok(())
    }
}

impl<const N: usize, T: Real> Default for Pose<N, T> {
    /// All joints at zero angle, at rest.
    fn default() -> Self {
        Pose::of([T::ZERO; N], [T::ZERO; N])
    }
}
