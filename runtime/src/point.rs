//! Typed indices: a link of the chain and a material point on it, so that a link index cannot be
//! swapped with a mode index, nor a position with a frequency, without a compile error.

use core::fmt;

use crate::error::finite;
use crate::{Error, Real};

/// A link of a chain, counted from the base: `Link(0)` is the link at the base joint. A named
/// link's index constant (`Arm::FORE`) is a `Link`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Link(pub usize);

impl Link {
    /// The material point `s` metres from this link's joint (its base).
    pub const fn at(self, s: f64) -> Point {
        Point { link: self, s }
    }

    /// The index from 0 at the base, for indexing per-link arrays.
    pub const fn index(self) -> usize {
        self.0
    }
}

impl fmt::Debug for Link {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Link({})", self.0)
    }
}

/// A material point: `s` metres along `link` from its joint, `0 <= s <= l`. Written
/// `Arm::FORE.at(0.3)` or `Link(1).at(0.3)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// The link.
    pub link: Link,
    /// Distance from the link's joint, m.
    pub s: f64,
}

impl Point {
    /// The link index and `s`, checked against the chain's link lengths: `LinkOutOfRange`,
    /// `NonFinite` or `PositionOutsideLink` otherwise.
    pub fn check<const N: usize, T: Real>(self, lengths: &[T; N]) -> Result<(usize, T), Error> {
        let link = self.link.0;
        let Some(&length) = lengths.get(link) else {
            return Err(Error::LinkOutOfRange { link, links: N });
        };
        let s = finite(self.s, "s")?;
        // Compared in the solver's scalar, in which the length is given (the tip of a link
        // declared 0.7 m long is `at(0.7)` in f32 too).
        let at = T::from_f64(s);
        if !(at >= T::ZERO && at <= length) {
            return Err(Error::PositionOutsideLink { s, length: length.to_f64() });
        }
        Ok((link, at))
    }
}
