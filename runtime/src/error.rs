use core::fmt;

use crate::Real;

/// Everything a generated solver can refuse, with what was wrong.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An input was NaN or infinite, or so large that the wave number it makes overflows.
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
    /// A mode index past the modes computed (a [`crate::Modes`] of `M` modes holds `0..M`).
    ModeOutOfRange {
        /// The index given (0 is the lowest mode).
        mode: usize,
        /// The highest index accepted.
        max: usize,
    },
    /// The undamped system was evaluated at one of its resonances (or anti-resonances of the
    /// boundary system), where the response is unbounded, or within the resolution of the scalar
    /// of one: nearer than its relative pivot threshold (`Real::SINGULAR_PIVOT`, `1e-13` in f64,
    /// `5e-5` in f32), where it cannot be told apart from one.
    AtResonance {
        /// The frequency given, rad/s.
        w: f64,
        /// The resolution of the scalar solved in (relative).
        resolution: f64,
    },
    /// The frozen pose is at or past a critical speed: an elastic mode diverges (a real
    /// eigenvalue `lambda = i w > 0`), so neither a stable static state nor a bounded forced
    /// response about it exists. Every frequency-domain solver but `growth_rates` (which reports
    /// the divergence rates) refuses such a pose, and so does the time domain's `Start::Steady`.
    PastCriticalSpeed {
        /// The largest absolute rotation rate `|Omega_k|` of the links, rad/s.
        rate: f64,
        /// The largest absolute angular acceleration of the links, rad/s^2 (a pose may diverge by
        /// its accelerations or its relative rates below the rigid critical speed).
        acceleration: f64,
        /// The rigid rotation rate, at the pose's joint angles, at which the first elastic mode
        /// diverges, rad/s (`pi c / (2 l)` for one fixed-base rod, `pi c / l` for a free one).
        critical: f64,
    },
    /// A chain whose base is free to slide along its rotating guide drifts along it while any
    /// link turns or accelerates (the links' inertia loads the guide): there is no steady state.
    FreeBaseDrift {
        /// The first link (from 0 at the base) whose absolute rotation rate or angular
        /// acceleration is not zero.
        link: usize,
        /// That link's absolute rotation rate `Omega`, rad/s (0 where it only accelerates).
        rate: f64,
    },
    /// The eigenvalue search did not converge (it would take a non-finite or absurd parameter).
    NoConvergence,
    /// A move's duration that is not a positive finite number of seconds.
    Duration {
        /// The duration given, s.
        duration: f64,
    },
    /// A time step that is not a positive finite number of seconds.
    TimeStep {
        /// The step given, s.
        dt: f64,
    },
    /// The discretised equations of a time step (or of the start) are singular: a free base
    /// under a steady load along its guide, or a pose exactly at a critical speed.
    SingularStep {
        /// The time at which the step would end, s.
        t: f64,
    },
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
                write!(
                    f,
                    "mode index {mode} out of range: the highest index resolved is {max} (0 is the lowest mode)"
                )
            }
            Error::AtResonance { w, resolution } => write!(
                f,
                "undamped response is unbounded at w = {w} rad/s: a resonance, or within this precision's resolution ({resolution:e} relative) of one; add a loss factor `eta`, move off it, or solve in f64"
            ),
            // At the critical speed, to the count's tolerance, or past it.
            Error::PastCriticalSpeed { rate, critical, .. } if rate >= 0.999 * critical => write!(
                f,
                "rotation rate {rate} rad/s is at or past the critical speed {critical} rad/s: no stable steady state"
            ),
            Error::PastCriticalSpeed { rate, acceleration: 0.0, critical } => write!(
                f,
                "the joints' relative rates (links up to {rate} rad/s) make an elastic mode diverge below the rigid critical speed {critical} rad/s: no stable steady state"
            ),
            Error::PastCriticalSpeed { rate, acceleration, critical } => write!(
                f,
                "the pose (links up to {rate} rad/s and {acceleration} rad/s^2) makes an elastic mode diverge, below the rigid critical speed {critical} rad/s: no stable steady state"
            ),
            Error::FreeBaseDrift { link, rate } => write!(
                f,
                "a free base drifts along its guide while link {link} turns (at {rate} rad/s) or accelerates: there is no steady state"
            ),
            Error::NoConvergence => write!(f, "the eigenvalue search did not converge"),
            Error::Duration { duration } => {
                write!(f, "a move's duration must be a positive finite number of seconds, got {duration}")
            }
            Error::TimeStep { dt } => {
                write!(f, "time step must be a positive finite number of seconds, got {dt}")
            }
            Error::SingularStep { t } => write!(
                f,
                "the equations of motion are singular at t = {t} s (a free base pushed along its guide, or a critical speed)"
            ),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for Error {}

impl Error {
    /// [`Error::AtResonance`] at `w`, with the resolution of its scalar.
    pub(crate) fn at_resonance<T: Real>(w: T) -> Error {
        Error::AtResonance { w: w.to_f64(), resolution: T::SINGULAR_PIVOT.to_f64() }
    }
}

/// `Err(NonFinite)` unless `x` is finite.
pub(crate) fn finite<T: Real>(x: T, what: &'static str) -> Result<T, Error> {
    if x.is_finite() { Ok(x) } else { Err(Error::NonFinite { what }) }
}

/// What [`Error::NonFinite`] names when the inputs are finite but the wave number they make is not.
pub(crate) const OVERFLOW: &str = "k^2 = rho (w^2 + Omega^2) / E (w or a rate so large that it overflows)";

/// The excitation frequency `w`, rad/s: finite and `>= 0`.
pub(crate) fn check_frequency<T: Real>(w: T) -> Result<T, Error> {
    finite(w, "w")?;
    if w < T::ZERO { Err(Error::NegativeFrequency { w: w.to_f64() }) } else { Ok(w) }
}
