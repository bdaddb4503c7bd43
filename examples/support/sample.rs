//! Frequency grids for dynamic-flexibility curves that resolve every resonance and antiresonance.
//!
//! An undamped receptance is infinite at a resonance and zero at an antiresonance; on a uniform
//! grid the drawn peak heights and dip depths are whatever the nearest samples happen to give. The
//! grid here adds, about each resonance the solver reports and about each sign change of `Re α`
//! (bisected: a resonance or an antiresonance, damped or not), samples at relative distances from
//! 10⁻¹ down to 10⁻¹¹, so that every peak rises beyond and every dip falls below any stated clip
//! limit and a damped peak is drawn at its true height.

use transflex::{Complex, Error};

/// A receptance against the excitation frequency, m/N.
pub type Receptance<'a> = &'a dyn Fn(f64) -> Result<Complex<f64>, Error>;

/// Relative distances of the refinement about a feature: 10^(-k/8), k = 8..=88.
fn offsets() -> impl Iterator<Item = f64> {
    (8..=88).map(|k| 10f64.powf(-(k as f64) / 8.0))
}

/// `n + 1` evenly spaced points on `[lo, hi]`, refined about `resonances` and about every sign
/// change of `Re f` between them; ascending, within `[lo, hi]`.
pub fn refined_grid(f: Receptance, lo: f64, hi: f64, n: usize, resonances: &[f64]) -> Vec<f64> {
    let uniform: Vec<f64> = (0..=n).map(|i| lo + (hi - lo) * i as f64 / n as f64).collect();
    let mut features: Vec<f64> = resonances.iter().copied().filter(|w| (lo..=hi).contains(w)).collect();
    let values: Vec<Option<f64>> = uniform.iter().map(|&w| f(w).ok().map(|a| a.re)).collect();
    for i in 0..n {
        match (values[i], values[i + 1]) {
            (Some(a), Some(b)) if (a < 0.0) != (b < 0.0) => {
                features.push(bisect(f, uniform[i], uniform[i + 1], a))
            }
            (None, _) => features.push(uniform[i]),
            _ => {}
        }
    }
    let mut grid = uniform;
    for &w in &features {
        grid.push(w);
        for d in offsets() {
            grid.extend([w * (1.0 - d), w * (1.0 + d)]);
        }
    }
    grid.retain(|w| (lo..=hi).contains(w));
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    grid
}

/// The sign change of `Re f` in `[a, b]` (`Re f(a) = fa`), to the last bit; an exact resonance
/// (an error) is returned as it is met.
fn bisect(f: Receptance, mut a: f64, mut b: f64, fa: f64) -> f64 {
    for _ in 0..80 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        match f(m) {
            Ok(v) if (v.re < 0.0) == (fa < 0.0) => a = m,
            Ok(_) => b = m,
            Err(_) => return m,
        }
    }
    0.5 * (a + b)
}

/// `(w, |f(w)|)` on `grid`, skipping the exact resonances.
pub fn magnitude(f: Receptance, grid: &[f64]) -> Vec<(f64, f64)> {
    grid.iter().filter_map(|&w| f(w).ok().map(|a| (w, a.norm()))).collect()
}

/// `|f|` on a uniform grid of `n` intervals on `[lo, hi]` refined about `resonances` and every
/// sign change of `Re f`.
pub fn flexibility(f: Receptance, lo: f64, hi: f64, n: usize, resonances: &[f64]) -> Vec<(f64, f64)> {
    magnitude(f, &refined_grid(f, lo, hi, n, resonances))
}

/// States why a chain's resonance peaks are finite although its links may be undamped: the
/// frozen-pose eigenvalues `λ` (as `eigenvalues` writes them) lie off the imaginary axis.
#[allow(dead_code, reason = "each example uses the helpers it needs")]
pub fn off_axis_note(curve: &str, eigenvalues: &[Complex<f64>]) -> String {
    let re: Vec<String> = eigenvalues.iter().map(|l| format!("{:.2}", l.re).replace('-', "−")).collect();
    format!(
        "The {curve} has finite peaks, drawn at their true height: its frozen-pose eigenvalues λ lie off \
         the imaginary axis (Re λ = {} 1/s for the lowest {}).",
        re.join(", "),
        re.len()
    )
}
