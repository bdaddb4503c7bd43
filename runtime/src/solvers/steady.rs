//! The static axial state under steady rotation (the transportation effect on the static
//! configuration), one type for both models.
//!
//! Each link's static field obeys `u'' + z u = q0 + q1 s` (`z = rho Omega^2 / E`, the uniform and
//! linear loads from the base acceleration, the centrifugal force and the outer links), so
//! `u(s) = a C(s) + b S(s) + q0 D(s) + q1 E(s)` with the entire particular solutions `D`, `E` of
//! [`crate::basis`]: no `1 / z` is ever formed, and the state is as accurate at 0.01 rad/s as at
//! 1000 rad/s.

use core::fmt;

use super::Real;
use super::basis::{Scalar, cubic, particular};
use super::types::{LinkSteadyState, SteadyState};
use crate::{Error, Link, Point};

impl LinkSteadyState {
    /// `u(s)` and `u'(s)`.
    fn at(&self, s: Real) -> (Real, Real) {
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

    fn check(&self, s: Real) -> Result<Real, Error> {
        Link(0).at(s).check(&[self.length]).map(|(_, s)| s)
    }

    /// Axial displacement of the tip relative to the link's joint, `u(l)`, m (the elongation).
    pub fn tip_displacement(&self) -> Real {
        self.at(self.length).0
    }

    /// Axial force at the root, `E A u'(0)`, N (tension positive).
    pub fn root_force(&self) -> Real {
        self.axial_stiffness * self.at(0.0).1
    }

    /// Axial displacement at `s` (m from the joint) relative to the joint, m.
    pub fn displacement(&self, s: Real) -> Result<Real, Error> {
        Ok(self.at(self.check(s)?).0)
    }

    /// Axial force `E A u'(s)` at `s`, N.
    pub fn axial_force(&self, s: Real) -> Result<Real, Error> {
        Ok(self.axial_stiffness * self.at(self.check(s)?).1)
    }

    /// The link's length, m.
    pub fn length(&self) -> Real {
        self.length
    }
}

impl fmt::Debug for LinkSteadyState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("LinkSteadyState")
            .field("tip_displacement", &self.tip_displacement())
            .field("root_force", &self.root_force())
            .field("length", &self.length)
            .finish()
    }
}

impl<const N: usize> SteadyState<N> {
    /// Each link's tip displacement relative to its joint, `u_k(l_k)`, m, base to tip.
    pub fn tip_displacements(&self) -> [Real; N] {
        self.links.map(|l| l.tip_displacement())
    }

    /// Each link's axial force at its root, `E_k A_k u_k'(0)`, N (tension positive).
    pub fn root_forces(&self) -> [Real; N] {
        self.links.map(|l| l.root_force())
    }

    /// Axial displacement at a point, relative to its link's joint, m.
    pub fn displacement(&self, at: Point) -> Result<Real, Error> {
        let (k, s) = at.check(&self.links.map(|l| l.length))?;
        self.links[k].displacement(s)
    }

    /// Axial force at a point, N.
    pub fn axial_force(&self, at: Point) -> Result<Real, Error> {
        let (k, s) = at.check(&self.links.map(|l| l.length))?;
        self.links[k].axial_force(s)
    }

    /// The links' states, base to tip.
    pub fn links(&self) -> &[LinkSteadyState; N] {
        &self.links
    }
}

impl<const N: usize> fmt::Debug for SteadyState<N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SteadyState")
            .field("tip_displacements", &self.tip_displacements())
            .field("root_forces", &self.root_forces())
            .finish()
    }
}
