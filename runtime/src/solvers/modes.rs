//! Free vibrations computed once: the eigenvalues of a frozen pose and, for each, the fields of
//! every link, so that any mode is evaluated at any point without a new search.

use core::fmt;

use super::Real;
use super::basis::{Scalar, particular};
use super::types::{LinkField, Modes};
use crate::{Complex, Error, Link, Point};

impl LinkField {
    pub(crate) const ZERO: LinkField = LinkField {
        z: Complex::new(0.0, 0.0),
        a: Complex::new(0.0, 0.0),
        b: Complex::new(0.0, 0.0),
        load: Complex::new(0.0, 0.0),
    };

    /// `U(s)` on a link of length `l`.
    #[inline]
    pub(crate) fn value(&self, l: Real, s: Real) -> Complex<Real> {
        let (c, sb) = Complex::basis(self.z, l, s);
        let (d, _) = particular(self.z, l, (c, sb));
        self.a * c + self.b * sb + self.load * d
    }

    pub(crate) fn scaled(self, by: Complex<Real>) -> LinkField {
        LinkField { z: self.z, a: self.a * by, b: self.b * by, load: self.load * by }
    }
}

/// Scales the fields of one mode so that the tip value of largest modulus among all links is 1.
pub(crate) fn normalise<const N: usize>(fields: [LinkField; N], lengths: &[Real; N]) -> [LinkField; N] {
    let mut reference = Complex::new(0.0, 0.0);
    for (f, &l) in fields.iter().zip(lengths) {
        let tip = f.value(l, l);
        if tip.norm_sqr() > reference.norm_sqr() {
            reference = tip;
        }
    }
    let by = Complex::new(1.0, 0.0) / reference;
    fields.map(|f| f.scaled(by))
}

impl<const N: usize, const M: usize> Modes<N, M> {
    /// The eigenvalues `lambda = i w`: `Im lambda` the natural frequency, rad/s, ascending;
    /// `Re lambda > 0` a growing mode (a frozen-pose effect of relative joint rates).
    pub fn eigenvalues(&self) -> &[Complex<Real>; M] {
        &self.eigenvalues
    }

    /// The natural frequencies `Im lambda`, rad/s, ascending.
    pub fn frequencies(&self) -> [Real; M] {
        self.eigenvalues.map(|l| l.im)
    }

    /// Mode `mode` (0 = lowest) at a point: that link's own axial field, normalised as the type's
    /// documentation says. Costs one evaluation of the exact basis.
    pub fn shape(&self, mode: usize, at: Point) -> Result<Complex<Real>, Error> {
        if mode >= M {
            return Err(Error::ModeOutOfRange { mode, max: M.saturating_sub(1) });
        }
        // A point of another link than these modes cover: out of their range.
        let local = at.link.0.checked_sub(self.first_link).unwrap_or(usize::MAX);
        let (k, s) = match Link(local).at(at.s).check(&self.lengths) {
            Err(Error::LinkOutOfRange { .. }) => {
                return Err(Error::LinkOutOfRange { link: at.link.0, links: self.first_link + N });
            }
            checked => checked?,
        };
        Ok(self.fields[mode][k].value(self.lengths[k], s))
    }
}

impl<const N: usize, const M: usize> fmt::Debug for Modes<N, M> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Modes").field("eigenvalues", &self.eigenvalues).finish()
    }
}
