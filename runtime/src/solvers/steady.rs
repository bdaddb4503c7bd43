//! The static axial state under steady rotation (the transportation effect on the static
//! configuration), one type for both models.
//!
//! Each link's static field obeys `u'' + z u = q0 + q1 s` (`z = rho Omega^2 / E`, the uniform and
//! linear loads from the base acceleration, the centrifugal force and the outer links), so
//! `u(s) = a C(s) + b S(s) + q0 D(s) + q1 E(s)` with the entire particular solutions `D`, `E` of
//! [`super::basis`]: no `1 / z` is ever formed, and the state is as accurate at 0.01 rad/s as at
//! 1000 rad/s.

use super::Real;
use super::basis::{Scalar, cubic, particular};
use super::types::LinkSteadyState;

impl LinkSteadyState {
    /// `u(s)` and `u'(s)`.
    pub(crate) fn at(&self, s: Real) -> (Real, Real) {
        let (z, l) = (self.z, self.length);
        if s == 0.0 {
            // C(0) = 1, S(0) = 0, S'(0) = 1 / l; the particular parts start at rest.
            return (self.a, self.b / l);
        }
        let (c, sb) = Real::basis(z, l, s);
        let (d, d_slope) = particular(z, l, (c, sb));
        // `cubic`'s second value, the integral of E over the link, is not needed here.
        let (e, _) = cubic(z, l, s, sb, 0.0);
        let u = self.a * c + self.b * sb + self.uniform * d + self.linear * e;
        let slope = -self.a * z * l * sb + self.b * c / l + self.uniform * d_slope + self.linear * d;
        (u, slope)
    }
}
