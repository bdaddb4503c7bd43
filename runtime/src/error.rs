use core::fmt;

/// Everything a generated solver can refuse, with what was wrong.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An input was NaN or infinite.
    NonFinite {
        /// Which input.
        what: &'static str,
    },
    /// The excitation frequency was negative.
    NegativeFrequency {
        /// The frequency given, rad/s.
        w: f64,
    },
    /// A position `s` outside `[0, l]` of its link.
    PositionOutsideLink {
        /// The position given, m.
        s: f64,
        /// The link's length, m.
        length: f64,
    },
    /// A link index past the chain's last link.
    LinkOutOfRange {
        /// The index given.
        link: usize,
        /// How many links the chain has.
        links: usize,
    },
    /// A mode index past the highest mode the solvers resolve ([`crate::rod::MAX_MODE`]).
    ModeOutOfRange {
        /// The index given (0 is the lowest mode).
        mode: usize,
        /// The highest index accepted.
        max: usize,
    },
    /// The undamped system was evaluated exactly at one of its resonances (or anti-resonances of
    /// the boundary system), where the response is unbounded.
    AtResonance {
        /// The frequency given, rad/s.
        w: f64,
    },
    /// The rotation rate is at or past the link's critical speed: no stable static state exists.
    PastCriticalSpeed {
        /// The absolute rotation rate of the link, rad/s.
        rate: f64,
        /// The critical rate `pi c / (2 l)` of the fixed-base link, rad/s.
        critical: f64,
    },
    /// A rod whose base is free to slide drifts outward while it rotates: there is no steady state.
    FreeBaseDrift {
        /// The absolute rotation rate of the link, rad/s.
        rate: f64,
    },
    /// The eigenvalue search did not converge (it would take a non-finite or absurd parameter).
    NoConvergence,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NonFinite { what } => write!(f, "`{what}` must be finite (got NaN or infinity)"),
            Error::NegativeFrequency { w } => {
                write!(f, "excitation frequency must be >= 0 rad/s, got {w}")
            }
            Error::PositionOutsideLink { s, length } => {
                write!(f, "position s = {s} m lies outside the link [0, {length}] m")
            }
            Error::LinkOutOfRange { link, links } => {
                write!(f, "link index {link} out of range: the chain has {links} link(s)")
            }
            Error::ModeOutOfRange { mode, max } => {
                write!(f, "mode index {mode} out of range: at most {max} is resolved")
            }
            Error::AtResonance { w } => write!(
                f,
                "undamped response is unbounded at w = {w} rad/s (a resonance); add a loss factor `eta` or move off it"
            ),
            Error::PastCriticalSpeed { rate, critical } => write!(
                f,
                "rotation rate {rate} rad/s is at or past the critical speed {critical} rad/s: no stable steady state"
            ),
            Error::FreeBaseDrift { rate } => {
                write!(f, "a free-base rod rotating at {rate} rad/s drifts outward: there is no steady state")
            }
            Error::NoConvergence => write!(f, "the eigenvalue search did not converge"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for Error {}

/// `Err(NonFinite)` unless `x` is finite.
pub(crate) fn finite(x: f64, what: &'static str) -> Result<f64, Error> {
    if x.is_finite() { Ok(x) } else { Err(Error::NonFinite { what }) }
}
