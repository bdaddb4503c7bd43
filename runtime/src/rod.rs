//! Solvers for one link seen as a rod rotating with its absolute rate (the decoupled model).
//!
//! The macro derives, from the link's axial equation of motion and boundary conditions, an
//! implementation of [`Rod`]: the wave number `z(w^2)`, the static load, and the boundary
//! functionals. The functions here turn those into receptance, spectra, modes and steady state
//! using the exact basis of [`crate::basis`].

use core::f64::consts::PI;

use crate::basis::{Scalar, end_values, float};
use crate::error::finite;
use crate::linalg::{det2, solve};
use crate::spectrum::nth_eigenvalue;
use crate::{Complex, Error, Pose};

/// The highest mode index the solvers accept (0 is the lowest).
pub const MAX_MODE: usize = 1 << 16;

/// Relative size, against the first clamped eigenvalue `(pi c / l)^2`, below which an eigenvalue
/// `lambda = w^2` counts as non-oscillatory (zero frequency, a drift or neutral mode).
pub const NEUTRAL_EIGENVALUE: f64 = 1e-12;

/// How the base (`s = 0`) of the link is held.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Base {
    /// `u(0) = 0`: pinned at the joint.
    Fixed,
    /// `E A u'(0) = 0`: free to slide along its rotating guide.
    Free,
}

/// One link as derived by the macro. `N` is the chain's number of joints.
pub trait Rod<const N: usize> {
    /// Length `l`, m.
    const LENGTH: f64;
    /// Axial stiffness `E A`, N.
    const AXIAL_STIFFNESS: f64;
    /// Wave speed `c = sqrt(E / rho)`, m/s.
    const WAVE_SPEED: f64;
    /// Loss factor `eta`: the modulus is `E (1 + i eta)` in the frequency domain.
    const LOSS_FACTOR: f64;
    /// How the base is held.
    const BASE: Base;
    /// Boundary conditions as linear functionals on `[U(0), U'(0), U(l), U'(l)]`: row 0 at the
    /// base, row 1 at the tip.
    const BOUNDARY: [[f64; 4]; 2];
    /// Right-hand side of [`Rod::BOUNDARY`] per unit axial tip force.
    const TIP_LOAD: [f64; 2];

    /// The link's absolute rotation rate `Omega_i`, rad/s.
    fn absolute_rate(pose: &Pose<N>) -> f64;
    /// `z = k^2` of the undamped field equation `U'' + z U = ...` at `w^2 = w_sq`, 1/m^2.
    fn wave_number_sq(pose: &Pose<N>, w_sq: f64) -> f64;
    /// `g` of the static field equation `u'' + z(0) u = -g s` (the centrifugal load), 1/m^3.
    fn static_load(pose: &Pose<N>) -> f64;
}

/// The boundary system on the basis coefficients `(a, b)` of `U = a C + b S`.
///
/// `modulus` is `E*/E = 1 + i eta`: the derivative end values enter the conditions only through
/// the axial force `E A U'`, which the complex modulus scales.
#[inline]
fn boundary_rows<const N: usize, R: Rod<N>, T: Scalar>(z: T, tip: (T, T), modulus: T) -> [[T; 2]; 2] {
    let mut ends = end_values(z, R::LENGTH, tip);
    for derivative in [1, 3] {
        ends[derivative] = ends[derivative].map(|v| v * modulus);
    }
    core::array::from_fn(|row| {
        core::array::from_fn(|col| {
            (0..4).fold(T::real(0.0), |acc, e| acc + ends[e][col] * R::BOUNDARY[row][e])
        })
    })
}

fn check_frequency(w: f64) -> Result<f64, Error> {
    finite(w, "w")?;
    if w < 0.0 { Err(Error::NegativeFrequency { w }) } else { Ok(w) }
}

fn check_position<const N: usize, R: Rod<N>>(s: f64) -> Result<f64, Error> {
    finite(s, "s")?;
    if !(0.0..=R::LENGTH).contains(&s) {
        return Err(Error::PositionOutsideLink { s, length: R::LENGTH });
    }
    Ok(s)
}

/// `U(s)` of the forced response to a unit tip force, in `T` (real when undamped).
#[inline]
fn forced_response<const N: usize, R: Rod<N>, T>(z: T, modulus: T, s: f64) -> Option<T>
where
    T: Scalar + nalgebra::ComplexField,
{
    let l = R::LENGTH;
    let tip = T::basis(z, l, l);
    let rows = boundary_rows::<N, R, T>(z, tip, modulus);
    let [a, b] = solve(rows, R::TIP_LOAD.map(<T as Scalar>::real))?;
    let (c, sb) = if s == l { tip } else { T::basis(z, l, s) };
    Some(a * c + b * sb)
}

/// Axial displacement at `s` per unit harmonic axial tip force at `w`, m/N.
///
/// With the complex modulus `E (1 + i eta)`, `z = rho (w^2 + Omega^2) / E*`; an undamped link
/// (`eta = 0`, known at compile time) is solved in real arithmetic.
pub fn point_receptance<const N: usize, R: Rod<N>>(
    pose: &Pose<N>,
    w: f64,
    s: f64,
) -> Result<Complex<f64>, Error> {
    pose.check()?;
    let w = check_frequency(w)?;
    let s = check_position::<N, R>(s)?;
    let z = R::wave_number_sq(pose, w * w);
    let u = if R::LOSS_FACTOR == 0.0 {
        forced_response::<N, R, f64>(z, 1.0, s).map(|u| Complex::new(u, 0.0))
    } else {
        let modulus = Complex::new(1.0, R::LOSS_FACTOR);
        forced_response::<N, R, Complex<f64>>(Complex::new(z, 0.0) / modulus, modulus, s)
    };
    u.ok_or(Error::AtResonance { w })
}

/// Tip displacement per unit harmonic axial tip force at `w` (dynamic flexibility), m/N.
pub fn receptance<const N: usize, R: Rod<N>>(pose: &Pose<N>, w: f64) -> Result<Complex<f64>, Error> {
    point_receptance::<N, R>(pose, w, R::LENGTH)
}

/// `#{eigenvalues lambda_n < lambda}` by Wittrick-Williams: the clamped-clamped eigenvalues below
/// `lambda` plus the negative eigenvalues of the dynamic stiffness on the unconstrained ends,
/// `K = E A / (l S(l)) [[C(l), -1], [-1, C(l)]]` on `(U(0), U(l))`.
///
/// The inertia of `K` is read from signs that are exact in floating point: for the fixed base
/// the tip entry `C / S`; for the free base the eigenvalues `(C - 1) / S = -2 sin^2(kl/2) / S` and
/// `(C + 1) / S = 2 cos^2(kl/2) / S` (the forms `C -+ 1` would cancel near `kl = m pi`).
fn count_below<const N: usize, R: Rod<N>>(pose: &Pose<N>, lambda: f64) -> usize {
    let z = R::wave_number_sq(pose, lambda);
    let l = R::LENGTH;
    if z <= 0.0 {
        // cosh / sinh: K is positive semi-definite and no clamped eigenvalue lies below.
        return 0;
    }
    let kl = float::sqrt(z) * l;
    let clamped = float::floor(kl / PI) as usize;
    let (c, s) = (float::cos(kl), float::sin(kl));
    if s == 0.0 {
        return clamped; // exactly at a clamped eigenvalue: measure zero, K undefined
    }
    let negative = |x: f64| usize::from(x != 0.0 && (x < 0.0) != (s < 0.0));
    let stiffness_negatives = match R::BASE {
        Base::Fixed => negative(c),
        Base::Free => {
            let (sh, ch) = (float::sin(0.5 * kl), float::cos(0.5 * kl));
            negative(-sh * sh) + negative(ch * ch)
        }
    };
    clamped + stiffness_negatives
}

/// The `n`-th eigenvalue `lambda = w^2` of the undamped link (0-based, ascending from the most
/// negative), searched from `lo`.
fn eigenvalue<const N: usize, R: Rod<N>>(pose: &Pose<N>, n: usize, lo: f64) -> Result<f64, Error> {
    let scale = reference_eigenvalue::<N, R>();
    nth_eigenvalue(
        |lam| count_below::<N, R>(pose, lam),
        |lam| {
            let z = R::wave_number_sq(pose, lam);
            det2(boundary_rows::<N, R, f64>(z, f64::basis(z, R::LENGTH, R::LENGTH), 1.0))
        },
        n,
        lo,
        scale,
    )
}

/// `(pi c / l)^2`: the scale of the spectrum.
fn reference_eigenvalue<const N: usize, R: Rod<N>>() -> f64 {
    let w = PI * R::WAVE_SPEED / R::LENGTH;
    w * w
}

/// How many eigenvalues are non-oscillatory (`lambda <= ` [`NEUTRAL_EIGENVALUE`] times the scale).
fn non_oscillatory<const N: usize, R: Rod<N>>(pose: &Pose<N>) -> usize {
    count_below::<N, R>(pose, NEUTRAL_EIGENVALUE * reference_eigenvalue::<N, R>())
}

/// The lowest `out.len()` natural frequencies (rad/s, ascending) of the undamped link; returns
/// how many were written (all of `out`: the spectrum is unbounded).
pub fn natural_frequencies<const N: usize, R: Rod<N>>(
    pose: &Pose<N>,
    out: &mut [f64],
) -> Result<usize, Error> {
    pose.check()?;
    let first = non_oscillatory::<N, R>(pose);
    let mut lo = -reference_eigenvalue::<N, R>();
    for (m, slot) in out.iter_mut().enumerate() {
        let lam = eigenvalue::<N, R>(pose, first + m, lo)?;
        *slot = float::sqrt(lam.max(0.0));
        lo = lam;
    }
    Ok(out.len())
}

/// The growth rates `sqrt(-lambda)` (1/s, largest first) of the non-oscillatory modes: the free
/// base's drift (rate `Omega`, zero at rest) and, past the critical speed, the diverging modes.
/// Returns how many there are; at most `out.len()` are written.
pub fn growth_rates<const N: usize, R: Rod<N>>(pose: &Pose<N>, out: &mut [f64]) -> Result<usize, Error> {
    pose.check()?;
    let total = non_oscillatory::<N, R>(pose);
    let mut lo = -reference_eigenvalue::<N, R>();
    for (m, slot) in out.iter_mut().take(total).enumerate() {
        let lam = eigenvalue::<N, R>(pose, m, lo)?;
        *slot = float::sqrt((-lam).max(0.0));
        lo = lam;
    }
    Ok(total)
}

/// Mode `mode` (0 = lowest natural frequency) at `s`, normalised to `max |U| = 1` over the link
/// with `U(l) >= 0`.
pub fn mode_shape<const N: usize, R: Rod<N>>(pose: &Pose<N>, mode: usize, s: f64) -> Result<f64, Error> {
    pose.check()?;
    let s = check_position::<N, R>(s)?;
    if mode > MAX_MODE {
        return Err(Error::ModeOutOfRange { mode, max: MAX_MODE });
    }
    let first = non_oscillatory::<N, R>(pose);
    let lam = eigenvalue::<N, R>(pose, first + mode, -reference_eigenvalue::<N, R>())?;
    let z = R::wave_number_sq(pose, lam);
    let l = R::LENGTH;
    let [r0, r1] = boundary_rows::<N, R, f64>(z, f64::basis(z, l, l), 1.0);
    // Null vector of the singular 2x2 system from its better-conditioned row.
    let (a, b) = if float::hypot(r0[0], r0[1]) >= float::hypot(r1[0], r1[1]) {
        (r0[1], -r0[0])
    } else {
        (r1[1], -r1[0])
    };
    let l = R::LENGTH;
    let value = |s: f64| {
        let (c, sb) = f64::basis(z, l, s);
        a * c + b * sb
    };
    let peak = max_abs(z, l, a, b, value);
    let sign = if value(l) < 0.0 { -1.0 } else { 1.0 };
    Ok(sign * value(s) / peak)
}

/// `max |a C(s) + b S(s)|` over `[0, l]`: the endpoints and the interior stationary points.
fn max_abs(z: f64, l: f64, a: f64, b: f64, value: impl Fn(f64) -> f64) -> f64 {
    let mut peak = value(0.0).abs().max(value(l).abs());
    if z > 0.0 {
        // U = R cos(k s - phi), R = hypot(a, b / (k l)): a crest at k s = phi + m pi.
        let k = float::sqrt(z);
        let amplitude = float::hypot(a, b / (k * l));
        let phi = float::atan2(b / (k * l), a);
        let phi = if phi < 0.0 { phi + PI } else { phi };
        if phi / k <= l {
            peak = peak.max(amplitude);
        }
    } else if z < 0.0 {
        // U' = 0 where tanh(kappa s) = -b / (a kappa l).
        let kappa = float::sqrt(-z);
        let t = -b / (a * kappa * l);
        if t.abs() < 1.0 {
            let s = float::atanh(t) / kappa;
            if (0.0..=l).contains(&s) {
                peak = peak.max(value(s).abs());
            }
        }
    }
    peak
}

/// The static axial state of a link under steady rotation: `u(s) = a C(s) + b S(s) + u_p(s)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyState {
    /// Axial displacement of the tip `u(l)`, m (the static elongation).
    pub tip_displacement: f64,
    /// Axial force at the root `E A u'(0)`, N (tension positive).
    pub root_force: f64,
    z: f64,
    a: f64,
    b: f64,
    /// `u_p = p1 s + p3 s^3`.
    p1: f64,
    p3: f64,
    length: f64,
    axial_stiffness: f64,
}

impl SteadyState {
    /// Static axial displacement at `s`, m.
    pub fn displacement(&self, s: f64) -> Result<f64, Error> {
        let s = self.check(s)?;
        let (c, sb) = f64::basis(self.z, self.length, s);
        Ok(self.a * c + self.b * sb + self.p1 * s + self.p3 * s * s * s)
    }

    /// Static axial force `E A u'(s)` at `s`, N.
    pub fn axial_force(&self, s: f64) -> Result<f64, Error> {
        let s = self.check(s)?;
        let l = self.length;
        let (c, sb) = f64::basis(self.z, l, s);
        let slope = -self.a * self.z * l * sb + self.b * c / l + self.p1 + 3.0 * self.p3 * s * s;
        Ok(self.axial_stiffness * slope)
    }

    fn check(&self, s: f64) -> Result<f64, Error> {
        finite(s, "s")?;
        if (0.0..=self.length).contains(&s) {
            Ok(s)
        } else {
            Err(Error::PositionOutsideLink { s, length: self.length })
        }
    }
}

/// The static deformation under the centrifugal load `u'' + z(0) u = -g s` with the link's
/// boundary conditions and no tip force.
pub fn steady_state<const N: usize, R: Rod<N>>(pose: &Pose<N>) -> Result<SteadyState, Error> {
    pose.check()?;
    let rate = R::absolute_rate(pose);
    let z = R::wave_number_sq(pose, 0.0);
    let g = R::static_load(pose);
    let l = R::LENGTH;
    if R::BASE == Base::Free && (z != 0.0 || g != 0.0) {
        return Err(Error::FreeBaseDrift { rate });
    }
    let critical = PI * R::WAVE_SPEED / (2.0 * l);
    if count_below::<N, R>(pose, 0.0) > 0 {
        return Err(Error::PastCriticalSpeed { rate, critical });
    }
    // Particular solution of u'' + z u = -g s: -(g / z) s, or -g s^3 / 6 when z = 0.
    let (p1, p3) = if z != 0.0 { (-g / z, 0.0) } else { (0.0, -g / 6.0) };
    let particular_ends = [0.0, p1, p1 * l + p3 * l * l * l, p1 + 3.0 * p3 * l * l];
    let rhs = R::BOUNDARY.map(|row| -(0..4).map(|e| row[e] * particular_ends[e]).sum::<f64>());
    let (a, b) = if rhs == [0.0, 0.0] {
        (0.0, 0.0)
    } else {
        let [a, b] = solve(boundary_rows::<N, R, f64>(z, f64::basis(z, l, l), 1.0), rhs)
            .ok_or(Error::PastCriticalSpeed { rate, critical })?;
        (a, b)
    };
    let mut state = SteadyState {
        tip_displacement: 0.0,
        root_force: 0.0,
        z,
        a,
        b,
        p1,
        p3,
        length: l,
        axial_stiffness: R::AXIAL_STIFFNESS,
    };
    state.tip_displacement = state.displacement(l)?;
    state.root_force = state.axial_force(0.0)?;
    Ok(state)
}
