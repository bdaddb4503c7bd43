use core::fmt;

use crate::Real;

/// Everything a generated solver can refuse, with what was wrong.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An input was NaN or infinite, or a quantity made from finite inputs overflows: the wave
    /// number of a large `w` or rate, a move's peak rate or acceleration, a damping's `eta / w`.
    NonFinite {
        /// Which input, or the quantity that overflows.
        what: &'static str,
    },
    /// The excitation frequency was negative.
    NegativeFrequency {
        /// The frequency given, rad/s.
        w: f64,
    },
    /// A position `s` outside `[0, l]` of its link, farther than the rounding that
    /// [`crate::Point::ROUNDING`] allows (a position within it is the end).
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
    /// A link, or a point on it, named on another chain than the one given it (`Arm::FORE` given
    /// to another chain's solver): `Link(k)` is the `k`-th link of any chain.
    LinkOfAnotherChain {
        /// The link's index.
        link: usize,
    },
    /// More growth rates exist than the buffer given for them holds (none is dropped silently).
    TooManyRates {
        /// How many growth rates there are (`usize::MAX`: more than a count holds).
        rates: usize,
        /// How many the buffer holds.
        room: usize,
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
    /// A search or a carry along a link did not converge within its budget (every loop of the
    /// solvers is bounded: an extreme pose, frequency or parameter is refused rather than
    /// computed without end).
    NoConvergence,
    /// A solver that does not model the bending of links yet was asked about a chain with a
    /// bending link (one declared with `I`): its answer would leave the bending out.
    BendingNotModelled {
        /// Which solver.
        solver: &'static str,
    },
    /// A bending quantity (a transverse displacement, slope, bending moment or shear force, a
    /// bending mode) of a link rigid in bending (declared without `I`):
    /// the model has no bending for it.
    RigidInBending,
    /// A bending link's spectrum, modes or growth rates at a pose whose rates change: an angular
    /// acceleration makes its field circulatory (the Euler force), and these are found at
    /// constant rates only.
    ChangingRate {
        /// Which solver.
        solver: &'static str,
    },
    /// A move's duration that is not a positive finite number of seconds.
    Duration {
        /// The duration given, s.
        duration: f64,
    },
    /// A damping coefficient or loss factor that is negative: it would feed energy into the
    /// chain instead of dissipating it.
    NegativeDamping {
        /// Which input (`damping.mass`, `damping.stiffness` or `damping.eta`).
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// The frequency at which [`crate::Damping::loss_factor_at`] or
    /// [`crate::Damping::declared_loss_factors_at`] matches a loss factor is zero or negative
    /// (the matching divides by it).
    DampingFrequency {
        /// The frequency given, rad/s.
        w: f64,
    },
    /// A simulation of no trial functions per link (`M = 0`; the generated `simulation::<0>`
    /// fails the build instead).
    NoTrialFunctions,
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
            Error::NonFinite { what } => {
                write!(f, "`{what}` is not finite (NaN, infinite, or beyond the scalar's range)")
            }
            Error::NegativeFrequency { w } => {
                write!(f, "excitation frequency must be >= 0 rad/s, got {}", Number(w))
            }
            Error::PositionOutsideLink { s, length } => {
                write!(f, "position s = {} m lies outside the link [0, {}] m", Number(s), Number(length))
            }
            Error::LinkOutOfRange { link, links } => {
                write!(f, "link index {link} out of range: the chain has {links} link(s)")
            }
            Error::LinkOfAnotherChain { link } => write!(
                f,
                "link {link} was named on another chain: give this chain its own constants, or `Link({link})`"
            ),
            Error::TooManyRates { rates: usize::MAX, room } => write!(
                f,
                "more growth rates exist than a count holds (a pose far past its critical speed); the buffer holds {room}"
            ),
            Error::TooManyRates { rates, room } => write!(
                f,
                "{rates} growth rates exist and the buffer holds {room}: give one of {rates} or more"
            ),
            Error::ModeOutOfRange { mode, max } => {
                write!(
                    f,
                    "mode index {mode} out of range: the highest index resolved is {max} (0 is the lowest mode)"
                )
            }
            Error::AtResonance { w, resolution } => write!(
                f,
                "undamped response is unbounded at w = {} rad/s: a resonance, or within this precision's resolution ({} relative) of one; add a loss factor `eta`, move off it, or solve in f64",
                Number(w),
                Number(resolution)
            ),
            // At the critical speed, to the count's tolerance, or past it.
            Error::PastCriticalSpeed { rate, critical, .. } if rate >= 0.999 * critical => write!(
                f,
                "rotation rate {} rad/s is at or past the critical speed {} rad/s: no stable steady state",
                Number(rate),
                Number(critical)
            ),
            Error::PastCriticalSpeed { rate, acceleration: 0.0, critical } => write!(
                f,
                "the joints' relative rates (links up to {} rad/s) make an elastic mode diverge below the rigid critical speed {} rad/s: no stable steady state",
                Number(rate),
                Number(critical)
            ),
            Error::PastCriticalSpeed { rate, acceleration, critical } => write!(
                f,
                "the pose (links up to {} rad/s and {} rad/s^2) makes an elastic mode diverge, below the rigid critical speed {} rad/s: no stable steady state",
                Number(rate),
                Number(acceleration),
                Number(critical)
            ),
            Error::FreeBaseDrift { link, rate } => write!(
                f,
                "a free base drifts along its guide while link {link} turns (at {} rad/s) or accelerates: there is no steady state",
                Number(rate)
            ),
            Error::NoConvergence => {
                write!(
                    f,
                    "the computation did not converge within its budget (an extreme pose, frequency or parameter)"
                )
            }
            Error::BendingNotModelled { solver } => write!(
                f,
                "{solver} is not modelled yet for a link that bends (one declared with `I`), and a link of this chain bends"
            ),
            Error::RigidInBending => write!(
                f,
                "the link is rigid in bending (it declares no `I`): it has no bending to give (no transverse displacement, bending moment, shear force or bending mode)"
            ),
            Error::ChangingRate { solver } => write!(
                f,
                "{solver} of a bending link are found at constant rates only: the pose's angular acceleration makes its field circulatory (the Euler force)"
            ),
            Error::Duration { duration } => write!(
                f,
                "a move's duration must be a positive finite number of seconds, got {}",
                Number(duration)
            ),
            Error::NegativeDamping { what, value } => {
                write!(f, "`{what}` must be >= 0 (damping dissipates), got {}", Number(value))
            }
            Error::DampingFrequency { w } => {
                write!(f, "a loss factor is matched at a frequency that must be > 0 rad/s, got {}", Number(w))
            }
            Error::NoTrialFunctions => {
                write!(f, "a simulation takes at least one trial function per link (M = 0 given)")
            }
            Error::TimeStep { dt } => {
                write!(f, "time step must be a positive finite number of seconds, got {}", Number(dt))
            }
            Error::SingularStep { t } => write!(
                f,
                "the equations of motion are singular at t = {} s (a free base pushed along its guide, or a critical speed)",
                Number(t)
            ),
        }
    }
}

/// A number as the messages print it: positionally (`{}`) for magnitudes from 1e-4 to below 1e6
/// and zero, in exponent form (`{:e}`) beyond, so that 1e200 prints as `1e200` and not as 201
/// digits, nor 1e-300 as 300 zeros; NaN and the infinities as `NaN`, `inf`, `-inf`. Both forms
/// are the shortest that read back as the same `f64`.
struct Number(f64);

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (x, size) = (self.0, self.0.abs());
        if !x.is_finite() || size == 0.0 || (1e-4..1e6).contains(&size) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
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

#[cfg(test)]
mod tests {
    use std::string::{String, ToString};
    use std::vec::Vec;

    use super::*;

    /// Every variant with a number in it, built from one value.
    fn every_variant(x: f64) -> [Error; 10] {
        [
            Error::NegativeFrequency { w: x },
            Error::PositionOutsideLink { s: x, length: x },
            Error::AtResonance { w: x, resolution: x },
            Error::PastCriticalSpeed { rate: x, acceleration: x, critical: x },
            Error::FreeBaseDrift { link: 1, rate: x },
            Error::Duration { duration: x },
            Error::NegativeDamping { what: "damping.mass", value: x },
            Error::DampingFrequency { w: x },
            Error::TimeStep { dt: x },
            Error::SingularStep { t: x },
        ]
    }

    /// Each number of a message as it prints.
    #[test]
    fn numbers_print_readably() {
        for (x, text) in [
            (1e200, "1e200"),
            (-1e200, "-1e200"),
            (1e-300, "1e-300"),
            (5e-324, "5e-324"),
            (f64::MAX, "1.7976931348623157e308"),
            (1234567.0, "1.234567e6"),
            (999999.5, "999999.5"),
            (7e10, "7e10"),
            (0.8000000000000002, "0.8000000000000002"),
            (-100.0, "-100"),
            (1e-4, "0.0001"),
            (9.9e-5, "9.9e-5"),
            (0.0, "0"),
            (-0.0, "-0"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(Number(x).to_string(), text);
            // Read back as the same number.
            if x.is_finite() {
                assert_eq!(text.parse::<f64>().ok(), Some(x), "{text}");
            }
        }
    }

    /// The message of every variant with 1e200, 1e-300, NaN and ordinary values: the number
    /// appears in its readable form, never as a run of digits.
    #[test]
    fn every_message_prints_its_numbers_readably() {
        for (x, text) in
            [(1e200, "1e200"), (1e-300, "1e-300"), (f64::NAN, "NaN"), (2.5, "2.5"), (-3e7, "-3e7")]
        {
            for e in every_variant(x) {
                let message = e.to_string();
                assert!(message.contains(text), "{message}");
                let longest_digits =
                    message.split(|c: char| !c.is_ascii_digit()).map(str::len).max().unwrap_or(0);
                assert!(longest_digits < 18, "{message}");
            }
        }
        // The variants with two numbers print both.
        let two = Error::PositionOutsideLink { s: 0.8000000000001, length: 0.8 }.to_string();
        assert_eq!(two, "position s = 0.8000000000001 m lies outside the link [0, 0.8] m");
        let two = Error::PastCriticalSpeed { rate: 1e200, acceleration: 0.0, critical: 7996.5 }.to_string();
        assert!(two.contains("1e200 rad/s") && two.contains("7996.5 rad/s"), "{two}");
        // The messages without numbers.
        let others: Vec<String> = [
            Error::NonFinite { what: "w" },
            Error::LinkOutOfRange { link: 3, links: 2 },
            Error::ModeOutOfRange { mode: 9, max: 2 },
            Error::NoConvergence,
            Error::BendingNotModelled { solver: "`receptance`" },
            Error::RigidInBending,
            Error::ChangingRate { solver: "the natural frequencies" },
        ]
        .iter()
        .map(ToString::to_string)
        .collect();
        assert_eq!(others[0], "`w` is not finite (NaN, infinite, or beyond the scalar's range)");
        assert!(others[1].contains("3") && others[1].contains("2 link(s)"));
        assert!(others[2].contains("9") && others[2].contains("is 2"));
        assert!(others[3].contains("did not converge"));
        assert!(others[4].contains("`receptance` is not modelled yet") && others[4].contains("`I`"));
        assert!(others[5].contains("rigid in bending") && others[5].contains("no `I`"));
        assert!(
            others[6].starts_with("the natural frequencies of a bending link are found at constant rates")
        );
    }

    /// Damping's refusals: a negative coefficient as negative, a zero frequency as not positive.
    #[test]
    fn damping_messages_say_what_is_wrong() {
        let text = Error::NegativeDamping { what: "damping.mass", value: -100.0 }.to_string();
        assert_eq!(text, "`damping.mass` must be >= 0 (damping dissipates), got -100");
        let text = Error::DampingFrequency { w: 0.0 }.to_string();
        assert_eq!(text, "a loss factor is matched at a frequency that must be > 0 rad/s, got 0");
    }
}
