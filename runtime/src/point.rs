//! Typed indices: a link of the chain and a material point on it, so that a link index cannot be
//! swapped with a mode index, nor a position with a frequency, without a compile error.

use core::fmt;

use crate::Error;
use crate::error::finite;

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
    pub fn check<const N: usize>(self, lengths: &[f64; N]) -> Result<(usize, f64), Error> {
        let link = self.link.0;
        if link >= N {
            return Err(Error::LinkOutOfRange { link, links: N });
        }
        let s = finite(self.s, "s")?;
        if !(0.0..=lengths[link]).contains(&s) {
            return Err(Error::PositionOutsideLink { s, length: lengths[link] });
        }
        Ok((link, s))
    }
}
