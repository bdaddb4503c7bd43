//! A link's field evaluated anywhere on the exact basis: one mode's (`U(s)`, complex) and the
//! steady state's (`u(s)` and `u'(s)`).

use super::basis::{Scalar, cubic, particular};
use crate::results::{LinkField, LinkSteadyState};
use crate::{Complex, Real};

impl<T: Real> LinkField<T> {
    pub(crate) const ZERO: LinkField<T> = LinkField {
        z: Complex::new(T::ZERO, T::ZERO),
        a: Complex::new(T::ZERO, T::ZERO),
        b: Complex::new(T::ZERO, T::ZERO),
        load: Complex::new(T::ZERO, T::ZERO),
    };

    /// `U(s) = a C(s) + b S(s) + load D(s)` on a link of length `l`: inlined into its callers
    /// (a call returns the complex value through memory).
    #[inline(always)]
    pub(crate) fn value(&self, l: T, s: T) -> Complex<T> {
        let (c, sb) = Complex::basis(self.z, l, s);
        let (d, _) = particular(self.z, l, (c, sb));
        self.a * c + self.b * sb + self.load * d
    }

    fn scaled(self, by: Complex<T>) -> LinkField<T> {
        LinkField { z: self.z, a: self.a * by, b: self.b * by, load: self.load * by }
    }
}

/// Scales the fields of one mode so that the tip value of largest modulus among all links is 1:
/// the one normalisation of every chain's modes.
pub(crate) fn normalise<const N: usize, T: Real>(
    fields: [LinkField<T>; N],
    lengths: &[T; N],
) -> [LinkField<T>; N] {
    let mut reference = Complex::new(T::ZERO, T::ZERO);
    for (f, &l) in fields.iter().zip(lengths) {
        let tip = f.value(l, l);
        if tip.norm_sqr() > reference.norm_sqr() {
            reference = tip;
        }
    }
    let by = Complex::new(T::ONE, T::ZERO) / reference;
    fields.map(|f| f.scaled(by))
}

impl<T: Real> LinkSteadyState<T> {
    /// `u(s)` and `u'(s)` of `u'' + z u = q0 + q1 s`: `u(s) = a C(s) + b S(s) + q0 D(s) + q1 E(s)`
    /// with the entire particular solutions `D`, `E` of [`super::basis`], so that no `1 / z` is
    /// ever formed and the state is as accurate at 0.01 rad/s as at 1000 rad/s.
    pub(crate) fn at(&self, s: T) -> (T, T) {
        let (z, l) = (self.z, self.length());
        if s == T::ZERO {
            // C(0) = 1, S(0) = 0, S'(0) = 1 / l; the particular parts start at rest.
            return (self.a, self.b / l);
        }
        let (c, sb) = T::basis(z, l, s);
        let (d, d_slope) = particular(z, l, (c, sb));
        // `cubic`'s second value, the integral of E over the link, is not needed here.
        let (e, _) = cubic(z, l, s, sb, T::ZERO);
        let u = self.a * c + self.b * sb + self.uniform * d + self.linear * e;
        let slope = -self.a * z * l * sb + self.b * c / l + self.uniform * d_slope + self.linear * d;
        (u, slope)
    }
}
