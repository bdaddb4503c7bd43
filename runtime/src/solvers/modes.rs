//! Free vibrations computed once: the eigenvalues of a frozen pose and, for each, the fields of
//! every link, so that any mode is evaluated at any point without a new search.

use super::Real;
use super::basis::{Scalar, particular};
use super::types::LinkField;
use crate::Complex;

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
