//! Typed indices: a link of the chain and a material point on it, so that a link index cannot be
//! swapped with a mode index, nor a position with a frequency, without a compile error.

use core::fmt;

use crate::error::finite;
use crate::{Error, Real};

/// A link of a chain, counted from the base: `Link(0)` is the link at the base joint.
///
/// A named link's constant (`Arm::FORE`) belongs to its chain: a point on it given to another
/// chain's solver is refused (`Error::LinkOfAnotherChain`), while `Link(k)` is the `k`-th link of
/// whichever chain it is given to. Links compare, order and hash by their index alone.
#[derive(Clone, Copy)]
pub struct Link {
    index: usize,
    /// The chain the link was named on (`ANY_CHAIN` for `Link(k)`).
    chain: u64,
}

/// The chain of a link made by [`Link()`]: any.
const ANY_CHAIN: u64 = 0;

/// The `index`-th link (from 0 at the base) of whichever chain it is given to.
#[allow(non_snake_case, reason = "written `Link(k)`, as the type it makes")]
pub const fn Link(index: usize) -> Link {
    Link { index, chain: ANY_CHAIN }
}

impl Link {
    /// The `index`-th link of the chain whose identity is `chain` (a generated chain's named links).
    #[doc(hidden)]
    pub const fn of_chain(index: usize, chain: u64) -> Link {
        Link { index, chain }
    }

    /// The material point `s` metres from this link's joint (its base).
    pub const fn at(self, s: f64) -> Point {
        Point { link: self, s }
    }

    /// The index from 0 at the base, for indexing per-link arrays.
    pub const fn index(self) -> usize {
        self.index
    }

    /// The index, for the chain whose identity is `chain`: `Err(LinkOfAnotherChain)` for a link
    /// named on another chain.
    #[doc(hidden)]
    pub const fn index_in(self, chain: u64) -> Result<usize, Error> {
        if self.chain == ANY_CHAIN || self.chain == chain {
            Ok(self.index)
        } else {
            Err(Error::LinkOfAnotherChain { link: self.index })
        }
    }
}

impl PartialEq for Link {
    fn eq(&self, other: &Self) -> bool {
        self.index == other.index
    }
}

impl Eq for Link {}

impl PartialOrd for Link {
    fn partial_cmp(&self, other: &Self) -> Option<core::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Link {
    fn cmp(&self, other: &Self) -> core::cmp::Ordering {
        self.index.cmp(&other.index)
    }
}

impl core::hash::Hash for Link {
    fn hash<H: core::hash::Hasher>(&self, state: &mut H) {
        self.index.hash(state);
    }
}

impl fmt::Debug for Link {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Link({})", self.index)
    }
}

/// A material point: `s` metres along `link` from its joint, `0 <= s <= l`. Written
/// `Arm::FORE.at(0.3)` or `Link(1).at(0.3)`.
///
/// A position computed to land on an end (the last value of a `linspace` over `[0, l]`, say
/// `0.8000000000000002` on a 0.8 m link) is taken as that end: `s` may lie up to
/// [`Point::ROUNDING`] units of rounding of the length outside `[0, l]`, in the solver's scalar,
/// and is then clamped to the end. Beyond that it is [`crate::Error::PositionOutsideLink`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// The link.
    pub link: Link,
    /// Distance from the link's joint, m.
    pub s: f64,
}

impl Point {
    /// How far outside `[0, l]` a position is still taken as the nearer end: this many times
    /// `l` times the machine epsilon of the solver's scalar, 4 to 8 units in the last place of
    /// `l` (8.9e-16 l in f64, 4.8e-7 l in f32). The same distance below 0 as above `l`: a
    /// position computed from the length errs by its rounding, at either end.
    pub const ROUNDING: f64 = 4.0;

    /// [`Point::check`] for the chain whose identity is `chain`: `Err(LinkOfAnotherChain)` first
    /// for a point on a link named on another chain.
    #[doc(hidden)]
    pub fn check_in<const N: usize, T: Real>(
        self,
        chain: u64,
        lengths: &[T; N],
    ) -> Result<(usize, T), Error> {
        self.link.index_in(chain)?;
        self.check(lengths)
    }

    /// The link index and `s`, checked against the chain's link lengths: `LinkOutOfRange`,
    /// `NonFinite` or `PositionOutsideLink` otherwise. A position within [`Point::ROUNDING`]
    /// units of rounding outside the link is returned as the end it is next to.
    pub fn check<const N: usize, T: Real>(self, lengths: &[T; N]) -> Result<(usize, T), Error> {
        let link = self.link.index;
        let Some(&length) = lengths.get(link) else {
            return Err(Error::LinkOutOfRange { link, links: N });
        };
        let s = finite(self.s, "s")?;
        // Compared in the solver's scalar, in which the length is given (the tip of a link
        // declared 0.7 m long is `at(0.7)` in f32 too).
        let at = T::from_f64(s);
        if at >= T::ZERO && at <= length {
            return Ok((link, at));
        }
        let slack = T::from_f64(Self::ROUNDING) * T::EPSILON * length;
        if at < T::ZERO && at >= -slack {
            Ok((link, T::ZERO))
        } else if at > length && at <= length + slack {
            Ok((link, length))
        } else {
            Err(Error::PositionOutsideLink { s, length: length.to_f64() })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The last of `n + 1` points from 0 to `l` as a user's `linspace` computes it, both ways:
    /// `n (l / n)` and `n l / n`.
    fn linspace_ends(l: f64, n: usize) -> [f64; 2] {
        [n as f64 * (l / n as f64), n as f64 * l / n as f64]
    }

    /// The last point of a `linspace` over a link may overshoot its length by rounding; it is
    /// then the tip, exactly. (One that falls short is a point inside, as it is.)
    #[test]
    fn a_linspace_endpoint_is_the_tip() {
        let l = 0.8;
        assert_eq!(linspace_ends(l, 11)[0], 0.8000000000000002, "the rounding this test is about");
        assert_eq!(Link(0).at(0.8000000000000002).check(&[l]), Ok((0, l)));
        let mut overshoots = 0;
        for l in [0.1, 0.3, 0.6, 0.7, 0.8, 1.0, 1.3, 2.9, 1e-3, 123.4, 1e-12, 7e5] {
            for n in 1..300 {
                for last in linspace_ends(l, n) {
                    overshoots += usize::from(last > l);
                    assert_eq!(Link(0).at(last).check(&[l]), Ok((0, last.min(l))), "l = {l}, n = {n}");
                }
            }
        }
        assert!(overshoots > 100, "{overshoots}");
    }

    /// In f32: a linspace computed in f32 and handed over in f64, and one computed in f64 from
    /// the declared length, against the link's length in f32.
    #[test]
    fn an_f32_linspace_endpoint_is_the_tip() {
        let mut overshoots = 0;
        for l in [0.1f32, 0.3, 0.6, 0.7, 0.8, 1.3, 2.9] {
            for n in 1..300 {
                for last in [n as f32 * (l / n as f32), n as f32 * l / n as f32] {
                    overshoots += usize::from(last > l);
                    let s = f64::from(last);
                    assert_eq!(Link(0).at(s).check(&[l]), Ok((0, last.min(l))), "l = {l}, n = {n}");
                }
                for last in linspace_ends(f64::from(l), n) {
                    let (_, at) = Link(0).at(last).check(&[l]).unwrap_or((0, f32::NAN));
                    assert!(at <= l && at >= l * (1.0 - f32::EPSILON), "l = {l}, n = {n}");
                }
            }
        }
        assert!(overshoots > 100, "{overshoots}");
    }

    /// A hair below 0 is the joint; beyond the allowance either way is outside.
    #[test]
    fn beyond_the_rounding_is_outside() {
        let l = 0.8;
        assert_eq!(Link(0).at(-1e-17).check(&[l]), Ok((0, 0.0)));
        assert_eq!(Link(0).at(-0.0).check(&[l]), Ok((0, -0.0)));
        for s in [l + 1e-9, -1e-9, l * (1.0 + 8.0 * f64::EPSILON), -8.0 * f64::EPSILON * l, 1e300] {
            assert_eq!(
                Link(0).at(s).check(&[l]),
                Err(Error::PositionOutsideLink { s, length: l }),
                "s = {s}"
            );
        }
        let l32 = 0.8f32;
        for s in [0.8 + 1e-6, -1e-6, 1e300] {
            assert_eq!(
                Link(0).at(s).check(&[l32]),
                Err(Error::PositionOutsideLink { s, length: f64::from(l32) }),
                "s = {s}"
            );
        }
        assert_eq!(Link(0).at(f64::NAN).check(&[l]), Err(Error::NonFinite { what: "s" }));
        assert_eq!(Link(0).at(f64::INFINITY).check(&[l]), Err(Error::NonFinite { what: "s" }));
        assert_eq!(Link(1).at(0.1).check(&[l]), Err(Error::LinkOutOfRange { link: 1, links: 1 }));
    }
}
