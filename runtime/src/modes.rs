//! Free vibrations computed once: the eigenvalues of a frozen pose and, for each, the fields of
//! every link, so that any mode is evaluated at any point without a new search.

use core::fmt;

use crate::basis::{Scalar, particular};
use crate::{Complex, Error, Link, Point};

/// The most modes one search resolves, for every chain: `Modes<N, M>` and the spectra
/// `natural_frequencies::<M>` / `eigenvalues::<M>` take `M <= MAX_MODES`, checked when the call is built (`cargo build`).
pub const MAX_MODES: usize = 88;

/// One link's field in one mode: `U(s) = a C(s) + b S(s) + g D(s)` on the exact basis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LinkField {
    pub(crate) z: Complex<f64>,
    pub(crate) a: Complex<f64>,
    pub(crate) b: Complex<f64>,
    pub(crate) load: Complex<f64>,
}

impl LinkField {
    pub(crate) const ZERO: LinkField = LinkField {
        z: Complex::new(0.0, 0.0),
        a: Complex::new(0.0, 0.0),
        b: Complex::new(0.0, 0.0),
        load: Complex::new(0.0, 0.0),
    };

    /// `U(s)` on a link of length `l`.
    #[inline]
    pub(crate) fn value(&self, l: f64, s: f64) -> Complex<f64> {
        let (c, sb) = Complex::basis(self.z, l, s);
        let (d, _) = particular(self.z, l, (c, sb));
        self.a * c + self.b * sb + self.load * d
    }

    pub(crate) fn scaled(self, by: Complex<f64>) -> LinkField {
        LinkField { z: self.z, a: self.a * by, b: self.b * by, load: self.load * by }
    }
}

/// Scales the fields of one mode so that the tip value of largest modulus among all links is 1.
pub(crate) fn normalise<const N: usize>(fields: [LinkField; N], lengths: &[f64; N]) -> [LinkField; N] {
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

/// The lowest `M` oscillatory free vibrations of a frozen pose: eigenvalues `lambda = i w`
/// (ascending in `Im lambda`, the natural frequency) and mode shapes.
///
/// A mode shape is each link's own axial field `U_k(s)` (relative to its joint), complex, scaled
/// so that the tip value `U_k(l_k)` of largest modulus among all links is exactly 1. For one rod
/// this is `U(l) = 1 = max |U|`. The shapes are real at rest and for a collinear chain; in
/// rotation the Coriolis coupling between bent links, and relative joint rates, make them complex.
///
/// It lives on the stack: 16 bytes per eigenvalue and 64 per link and mode (`Modes<3, 10>` is
/// 2 kB), so a firmware asks for the few modes it uses.
#[derive(Clone, Copy, PartialEq)]
pub struct Modes<const N: usize, const M: usize> {
    pub(crate) eigenvalues: [Complex<f64>; M],
    pub(crate) fields: [[LinkField; N]; M],
    pub(crate) lengths: [f64; N],
    /// The chain's index of the first link these modes cover: 0 for a chain's modes, the link's
    /// own for the decoupled model's modes of one link.
    pub(crate) first_link: usize,
}

impl<const N: usize, const M: usize> Modes<N, M> {
    /// The eigenvalues `lambda = i w`: `Im lambda` the natural frequency, rad/s, ascending;
    /// `Re lambda > 0` a growing mode (a frozen-pose effect of relative joint rates).
    pub fn eigenvalues(&self) -> &[Complex<f64>; M] {
        &self.eigenvalues
    }

    /// The natural frequencies `Im lambda`, rad/s, ascending.
    pub fn frequencies(&self) -> [f64; M] {
        self.eigenvalues.map(|l| l.im)
    }

    /// Mode `mode` (0 = lowest) at a point: that link's own axial field, normalised as the type's
    /// documentation says. Costs one evaluation of the exact basis.
    pub fn shape(&self, mode: usize, at: Point) -> Result<Complex<f64>, Error> {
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
