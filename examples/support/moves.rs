//! Rest-to-rest moves of a two-link arm in the time domain: the tip's vibration during and after
//! a cycloidal move, its residual amplitude against the move time, and the move shaped by
//! zero-vibration (ZV) input shapers. Shared by examples/motion.rs, examples/paper.rs and the
//! shaper's test.

#![allow(dead_code, reason = "each user takes the parts it needs")]

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};
use transflex::{Chain, Cycloidal, Damping, Error, Motion, Pose, Simulation, Start};

/// Trial functions per link.
pub const TRIAL_FUNCTIONS: usize = 6;
/// Time steps per period of the highest frequency followed.
const STEPS_PER_PERIOD: f64 = 40.0;
/// Periods of the first mode over which the residual vibration is measured after a move.
const RESIDUAL_PERIODS: f64 = 10.0;

/// The joints' start and travel: from `(0, pi/2)` by `(1.0, -0.8)` rad.
pub const START: [f64; 2] = [0.0, PI / 2.0];
pub const TRAVEL: [f64; 2] = [1.0, -0.8];

/// Where the joints rest after the move.
pub fn end() -> [f64; 2] {
    [START[0] + TRAVEL[0], START[1] + TRAVEL[1]]
}

/// The cycloidal move of [`START`] by [`TRAVEL`] in `duration` seconds.
pub fn cycloidal(duration: f64) -> Result<Cycloidal<2>, Error> {
    Cycloidal::new(START, TRAVEL, duration)
}

/// A move convolved with one ZV shaper per frequency in `w` (undamped: two impulses of 1/2,
/// the second half a period `pi / w` late): `2^k` copies of the move, delayed by every sum of a
/// subset of the half periods and averaged. Still rest to rest; it ends `sum pi / w` later.
#[derive(Clone, Debug)]
pub struct Shaped {
    pub base: Cycloidal<2>,
    delays: Vec<f64>,
}

impl Shaped {
    pub fn new(base: Cycloidal<2>, w: &[f64]) -> Self {
        let mut delays = vec![0.0];
        for w in w {
            delays = delays.iter().flat_map(|d| [*d, d + PI / w]).collect();
        }
        Shaped { base, delays }
    }

    /// When the shaped move comes to rest, s.
    pub fn end(&self) -> f64 {
        self.base.duration() + self.delays.iter().fold(0.0, |m: f64, d| m.max(*d))
    }
}

impl Motion<2> for Shaped {
    fn pose(&self, t: f64) -> Pose<2> {
        let weight = 1.0 / self.delays.len() as f64;
        let mut sum = Pose::new([0.0; 2], [0.0; 2]);
        for d in &self.delays {
            let p = self.base.pose(t - d);
            for j in 0..2 {
                sum.angles[j] += weight * p.angles[j];
                sum.rates[j] += weight * p.rates[j];
                sum.accelerations[j] += weight * p.accelerations[j];
            }
        }
        sum
    }
}

/// The arm from rest along `motion` until `until`, with the time step for `highest` rad/s,
/// `observe` called at every sample.
fn simulate<C: Chain<2, Scalar = f64>>(
    motion: &impl Motion<2>,
    until: f64,
    highest: f64,
    observe: impl FnMut(&Simulation<2, TRIAL_FUNCTIONS, C>),
) -> Result<(), Error> {
    let dt = 2.0 * PI / highest / STEPS_PER_PERIOD;
    let mut sim = Simulation::<2, TRIAL_FUNCTIONS, C>::new(
        &motion.pose(0.0),
        Start::AtRest,
        Damping::none(),
        transflex::Payload::NONE,
    )?;
    sim.run(motion, |_, _| [0.0; 2], dt, (until / dt).ceil() as usize, observe)
}

/// The tip's elastic displacement along the last link (m), sampled along `motion` from rest
/// until `until`, with the time step for `highest` rad/s.
pub fn tip_history<C: Chain<2, Scalar = f64>>(
    motion: &impl Motion<2>,
    until: f64,
    highest: f64,
) -> Result<Vec<(f64, f64)>, Error> {
    let mut out = Vec::new();
    simulate::<C>(motion, until, highest, |s| out.push((s.time(), s.tip_displacement())))?;
    Ok(out)
}

/// The largest axial force at each link's root along `motion` until `until`, N.
pub fn largest_root_forces<C: Chain<2, Scalar = f64>>(
    motion: &impl Motion<2>,
    until: f64,
    highest: f64,
) -> Result<[f64; 2], Error> {
    let mut largest = [0.0f64; 2];
    simulate::<C>(motion, until, highest, |s| {
        for (m, f) in largest.iter_mut().zip(s.root_forces()) {
            *m = m.max(f.abs());
        }
    })?;
    Ok(largest)
}

/// The residual vibration after a move that comes to rest at `end`, over the
/// [`RESIDUAL_PERIODS`] periods of `w[0]` that follow: the largest tip displacement, m, and the
/// tip amplitude of each of the modes `w` (the free vibration at rest is `sum_k a_k cos(w_k t) +
/// b_k sin(w_k t)`, fitted by least squares), m.
pub fn residual<C: Chain<2, Scalar = f64>>(
    motion: &impl Motion<2>,
    end: f64,
    w: &[f64; 3],
) -> Result<(f64, [f64; 3]), Error> {
    let history = tip_history::<C>(motion, end + RESIDUAL_PERIODS * 2.0 * PI / w[0], w[2])?;
    let after: Vec<(f64, f64)> = history.into_iter().filter(|(t, _)| *t >= end).collect();
    let largest = after.iter().fold(0.0, |m: f64, (_, u)| m.max(u.abs()));
    let basis = DMatrix::from_fn(after.len(), 6, |r, c| {
        let phase = w[c / 2] * (after[r].0 - end);
        if c % 2 == 0 { phase.cos() } else { phase.sin() }
    });
    let values = DVector::from_iterator(after.len(), after.iter().map(|(_, u)| *u));
    let fit = basis.svd(true, true).solve(&values, 1e-12).map_err(|_| Error::NoConvergence)?;
    Ok((largest, core::array::from_fn(|k| fit[2 * k].hypot(fit[2 * k + 1]))))
}

/// One move time's residual vibration: plain, shaped for the first mode, shaped for the first two.
pub struct Residuals {
    pub duration: f64,
    pub plain: f64,
    /// The plain move's residual tip amplitude in each of the first three modes.
    pub plain_modes: [f64; 3],
    pub first_mode: f64,
    pub first_mode_modes: [f64; 3],
    pub two_modes: f64,
    pub two_modes_modes: [f64; 3],
}

/// [`Residuals`] of the cycloidal move of `duration`, the shapers designed from the natural
/// frequencies `w` of the final pose.
pub fn residuals<C: Chain<2, Scalar = f64>>(duration: f64, w: &[f64; 3]) -> Result<Residuals, Error> {
    let plain = cycloidal(duration)?;
    let first = Shaped::new(plain, &w[..1]);
    let two = Shaped::new(plain, &w[..2]);
    let (plain_largest, plain_modes) = residual::<C>(&plain, duration, w)?;
    let (first_largest, first_mode_modes) = residual::<C>(&first, first.end(), w)?;
    let (two_largest, two_modes_modes) = residual::<C>(&two, two.end(), w)?;
    Ok(Residuals {
        duration,
        plain: plain_largest,
        plain_modes,
        first_mode: first_largest,
        first_mode_modes,
        two_modes: two_largest,
        two_modes_modes,
    })
}

/// Move times are sampled every `1 / PER_PERIOD` of the first mode's period at the final pose.
pub const PER_PERIOD: usize = 16;
/// The longest move of the residual study, in periods of the first mode.
pub const LONGEST: usize = 16;
/// The shortest move over which the shapers' reduction is summarised, in periods of the first
/// mode: shorter moves stress the links' roots past the yield of aluminium alloys (the stresses
/// grow as `1 / T^2`; examples/motion.rs prints them).
pub const REDUCTION_FROM: usize = 6;

/// The move times of the residual study from `from` periods of the first mode to [`LONGEST`],
/// every `1 / PER_PERIOD` period, s (`period` the first mode's, s). Every call gives the same
/// times for the same move, bit for bit.
pub fn move_times(period: f64, from: usize) -> Vec<f64> {
    (from * PER_PERIOD..=LONGEST * PER_PERIOD).map(|i| period * i as f64 / PER_PERIOD as f64).collect()
}

/// [`Residuals`] of the cycloidal move at each of `durations`, the shapers designed from `w`.
pub fn residual_study<C: Chain<2, Scalar = f64>>(
    durations: &[f64],
    w: &[f64; 3],
) -> Result<Vec<Residuals>, Error> {
    durations.iter().map(|&d| residuals::<C>(d, w)).collect()
}

/// The shapers' reduction of the largest residual (plain over shaped) over the moves of
/// [`REDUCTION_FROM`] to [`LONGEST`] periods: what both examples print and the docs quote.
#[derive(Clone, Copy, Debug)]
pub struct Reduction {
    /// How many moves.
    pub moves: usize,
    /// ZV for the first two modes: the median, least and most.
    pub median: f64,
    pub least: f64,
    pub most: f64,
    /// ZV for the first mode alone: the median.
    pub first_mode: f64,
}

impl Reduction {
    /// Over those of `rows` that last [`REDUCTION_FROM`] periods or more (`period` the first
    /// mode's, s); NaN without such rows.
    pub fn of(rows: &[Residuals], period: f64) -> Self {
        let shortest = move_times(period, REDUCTION_FROM)[0];
        let sorted = |f: &dyn Fn(&Residuals) -> f64| {
            let mut r: Vec<f64> = rows.iter().filter(|r| r.duration >= shortest).map(f).collect();
            r.sort_by(f64::total_cmp);
            r
        };
        let two = sorted(&|r| r.plain / r.two_modes);
        let one = sorted(&|r| r.plain / r.first_mode);
        let at = |r: &[f64], k: usize| r.get(k).copied().unwrap_or(f64::NAN);
        Reduction {
            moves: two.len(),
            median: at(&two, two.len() / 2),
            least: at(&two, 0),
            most: at(&two, two.len().wrapping_sub(1)),
            first_mode: at(&one, one.len() / 2),
        }
    }
}

/// The [`Reduction`] of the shapers designed from the final pose's frequencies `w`, computed over
/// its own move times.
pub fn reduction<C: Chain<2, Scalar = f64>>(w: &[f64; 3]) -> Result<Reduction, Error> {
    let period = 2.0 * PI / w[0];
    let rows = residual_study::<C>(&move_times(period, REDUCTION_FROM), w)?;
    Ok(Reduction::of(&rows, period))
}
