//! The coupled chain in the frequency domain: joints transmit motion and force.
//!
//! Link `k` obeys `U_k'' + z_k U_k = G_k` with the uniform load `G_k = sum_m g_km T_m` of its base
//! acceleration (linear in the inner tip values `T_m = U_m(l_m)`), so that
//! `U_k(s) = a_k C(s) + b_k S(s) + G_k D(s)` with the particular solution `D` of
//! [`crate::basis::particular`]. The unknowns `(a_k, b_k, T_k)` of all links solve one complex
//! `3N x 3N` system on the stack:
//!
//! ```text
//! base of link k:      BASE_k . [U_k(0), U_k'(0)] = 0
//! tip value of link k: T_k - U_k(l_k) = 0
//! force at tip j:      E*_j A_j U_j'(l_j) + sum_k beta_jk int U_k + sum_m tau_jm T_m = F lambda_j
//! ```
//!
//! Every coefficient is a polynomial `c0 + c1 (i w) + c2 (i w)^2` derived by the macro from the
//! chain's kinematics ([`Coupled::coefficients`]); this module assembles, solves, and searches the
//! complex `w` plane for the zeros of the system's determinant (the free vibrations).

#![allow(clippy::needless_range_loop, reason = "assembly loops index several per-link arrays together")]

use nalgebra::{Const, DimMin, SMatrix, SVector};

use crate::basis::{Scalar, cubic, float, integrals, particular};
use crate::error::{OVERFLOW, check_frequency, finite};
use crate::linalg::solve;
use crate::modes::{LinkField, MAX_MODES, Modes, normalise};
use crate::rod::{self, Rod, end_is_free};
use crate::spectrum::{bisect_sign_change, zeros_in};
use crate::steady::{LinkSteadyState, SteadyState};
use crate::{Complex, Error, Point, Pose};

/// `[c0, c1, c2]`: the polynomial `c0 + c1 (i w) + c2 (i w)^2`.
pub type Poly = [f64; 3];

#[inline]
fn eval(p: &Poly, iw: Complex<f64>) -> Complex<f64> {
    (iw * p[2] + p[1]) * iw + p[0]
}

/// The derived coefficients of a chain's coupled system at one pose (indices from 0; see the
/// module docs for their place in the equations).
#[derive(Clone, Copy, Debug)]
pub struct Coefficients<const N: usize> {
    /// `z_k`, the undamped wave-number square of link `k`: `rho_k (w^2 + Omega_k^2) / E_k`.
    pub wave_number: [Poly; N],
    /// `g_km`: `G_k = g_km T_m / (1 + i eta_k)`.
    pub base_load: [[Poly; N]; N],
    /// The coefficient of `U_j'(l_j)` (before the complex modulus): `E_j A_j`.
    pub balance_own: [f64; N],
    /// `beta_jk`: the coefficient of `int_0^{l_k} U_k ds` at the tip of link `j`.
    pub balance_integral: [[Poly; N]; N],
    /// `tau_jm`: the coefficient of `T_m` at the tip of link `j`.
    pub balance_tip: [[Poly; N]; N],
    /// `lambda_j`: the right side at the tip of link `j` per unit tip force.
    pub balance_load: [f64; N],
    /// The chain's tip displacement along `e_N` is `sum_m tip_projection[m] T_m`.
    pub tip_projection: [f64; N],
    /// Steady state: the uniform part `h0_k` of link `k`'s static load `G_k + h0_k + h1_k s`.
    pub static_uniform: [f64; N],
    /// Steady state: the linear part `h1_k`.
    pub static_linear: [f64; N],
    /// Steady state: the right side of the force balance at the tip of `j` (the outer links'
    /// rigid inertia).
    pub static_balance: [f64; N],
    /// Point `s` of link `k` moves along `e_k` by `U_k(s) + sum_m point_projection[k][m] T_m`.
    pub point_projection: [[f64; N]; N],
}

/// A chain as derived by the macro. `N` is its number of links.
pub trait Coupled<const N: usize> {
    /// How the base of each link is held, as coefficients on `[U_k(0), U_k'(0)]`.
    const BASE: [[f64; 2]; N];
    /// Link lengths, m.
    const LENGTH: [f64; N];
    /// Axial stiffnesses `E_k A_k`, N.
    const AXIAL_STIFFNESS: [f64; N];
    /// Wave speeds `c_k = sqrt(E_k / rho_k)`, m/s.
    const WAVE_SPEED: [f64; N];
    /// Loss factors.
    const LOSS_FACTOR: [f64; N];
    /// The first link as a rod. A chain of one link is that rod (the same derived equations):
    /// every solver then takes the rod's path, the one routing policy for `N = 1`.
    type FirstLink: Rod<N>;
    /// The derived coefficients at a pose.
    fn coefficients(pose: &Pose<N>) -> Coefficients<N>;
}

/// Whether the chain's base slides along its guide (read off the derived base functional).
const fn base_slides<const N: usize, Ch: Coupled<N>>() -> bool {
    end_is_free(Ch::BASE[0][0])
}

/// The assembled system at one `w` and the per-link quantities the fields are built from.
struct System<const N: usize, const D: usize> {
    m: [[Complex<f64>; D]; D],
    rhs: [Complex<f64>; D],
    z: [Complex<f64>; N],
    g: [[Complex<f64>; N]; N],
    tip: [(Complex<f64>, Complex<f64>); N],
    d_tip: [Complex<f64>; N],
    int_d: [Complex<f64>; N],
}

/// The per-link quantities of the system at one `w`: basis and particular solutions at the tips,
/// the loads and the force-balance coefficients (the latter divided by `E_j A_j`, a constant, so
/// that the determinant stays analytic in `w`).
struct Parts<const N: usize> {
    modulus: [Complex<f64>; N],
    z: [Complex<f64>; N],
    tip: [(Complex<f64>, Complex<f64>); N],
    d_tip: [Complex<f64>; N],
    ints: [(Complex<f64>, Complex<f64>, Complex<f64>); N],
    g: [[Complex<f64>; N]; N],
    beta: [[Complex<f64>; N]; N],
    tau: [[Complex<f64>; N]; N],
    load: [Complex<f64>; N],
}

/// The parts at (possibly complex) `w`; `damped` applies the loss factors.
fn parts<const N: usize, Ch: Coupled<N>>(co: &Coefficients<N>, w: Complex<f64>, damped: bool) -> Parts<N> {
    let iw = Complex::new(-w.im, w.re);
    let modulus: [Complex<f64>; N] =
        core::array::from_fn(|k| Complex::new(1.0, if damped { Ch::LOSS_FACTOR[k] } else { 0.0 }));
    let z: [Complex<f64>; N] = core::array::from_fn(|k| eval(&co.wave_number[k], iw) / modulus[k]);
    let tip: [(Complex<f64>, Complex<f64>); N] =
        core::array::from_fn(|k| Complex::basis(z[k], Ch::LENGTH[k], Ch::LENGTH[k]));
    let d_tip: [Complex<f64>; N] =
        core::array::from_fn(|k| particular(z[k], Ch::LENGTH[k], Ch::LENGTH[k], tip[k].1).0);
    let ints = core::array::from_fn(|k| integrals(z[k], Ch::LENGTH[k], tip[k], d_tip[k]));
    let g = core::array::from_fn(|k| core::array::from_fn(|q| eval(&co.base_load[k][q], iw) / modulus[k]));
    let scaled = |p: &[[Poly; N]; N]| -> [[Complex<f64>; N]; N] {
        core::array::from_fn(|k| core::array::from_fn(|q| eval(&p[k][q], iw) * (1.0 / co.balance_own[k])))
    };
    Parts {
        modulus,
        z,
        tip,
        d_tip,
        ints,
        g,
        beta: scaled(&co.balance_integral),
        tau: scaled(&co.balance_tip),
        load: core::array::from_fn(|k| Complex::new(co.balance_load[k] / co.balance_own[k], 0.0)),
    }
}

/// Assembles the whole `3N x 3N` system at (possibly complex) `w` (its determinant is the
/// characteristic function of the free vibrations); `damped` applies the loss factors.
fn assemble<const N: usize, const D: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
    w: Complex<f64>,
    damped: bool,
) -> System<N, D> {
    const { assert!(D == 3 * N, "the coupled system has 3 unknowns per link") };
    let p = parts::<N, Ch>(co, w, damped);
    let zero = Complex::new(0.0, 0.0);
    let mut m = [[zero; D]; D];
    let mut rhs = [zero; D];
    let (a, b, t) = (0, N, 2 * N); // column offsets of a_k, b_k, T_k
    for k in 0..N {
        let l = Ch::LENGTH[k];
        let (c, s) = p.tip[k];
        // Base: U(0) = a, U'(0) = b / l.
        m[k][a + k] = Complex::new(Ch::BASE[k][0], 0.0);
        m[k][b + k] = Complex::new(Ch::BASE[k][1] / l, 0.0);
        // Tip value: T_k - a C(l) - b S(l) - D(l) sum_m g_km T_m = 0.
        let row = N + k;
        m[row][t + k] += Complex::new(1.0, 0.0);
        m[row][a + k] -= c;
        m[row][b + k] -= s;
        for q in 0..N {
            m[row][t + q] -= p.d_tip[k] * p.g[k][q];
        }
        // Force balance at the tip of k, over E_k A_k: its own axial force (1 + i eta) U'(l),
        // with U'(l) = -a z l S(l) + b C(l) / l + G l S(l) ...
        let row = 2 * N + k;
        let own = p.modulus[k];
        m[row][a + k] += own * (-(p.z[k] * s) * l);
        m[row][b + k] += own * (c / l);
        for q in 0..N {
            m[row][t + q] += own * s * l * p.g[k][q];
        }
        // ... the inertia of every outer link q through int U_q = a int C + b int S + G int D ...
        for q in 0..N {
            let (int_c, int_s, int_d) = p.ints[q];
            m[row][a + q] += p.beta[k][q] * int_c;
            m[row][b + q] += p.beta[k][q] * int_s;
            for r in 0..N {
                m[row][t + r] += p.beta[k][q] * int_d * p.g[q][r];
            }
            // ... and the tip values.
            m[row][t + q] += p.tau[k][q];
        }
        rhs[row] = p.load[k];
    }
    System { m, rhs, z: p.z, g: p.g, tip: p.tip, d_tip: p.d_tip, int_d: p.ints.map(|i| i.2) }
}

/// The forced system reduced to the `N` tip values: each link's base row and tip-value row give
/// its basis coefficients as `(a_k, b_k) = (alpha_k, beta_k) Y_k` with `Y = (I - D G) T` (the
/// tip value less the particular part), and the force balances become `R T = F` with
///
/// ```text
/// R = (diag(w) + B diag(v)) (I - D G) + (diag(E* l S) + B diag(int D)) G + tau
/// w_k = (1 + i eta_k) (-z_k l_k S_k alpha_k + C_k / l_k beta_k),  v_q = alpha_q int C_q + beta_q int S_q
/// ```
///
/// `None` where a link's own 2x2 block is near singular (within `1e-4` of its size, next to the
/// link's own clamped frequency, where the reduction would amplify rounding: the whole system is
/// then solved instead); `Some(None)` at a resonance of the chain.
fn solve_reduced<const N: usize, Ch: Coupled<N>>(p: &Parts<N>) -> Option<Option<Fields<N>>>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let zero = Complex::new(0.0, 0.0);
    let mut basis = [(zero, zero); N];
    for k in 0..N {
        let (c, s) = p.tip[k];
        let (b0, b1) = (Ch::BASE[k][0], Ch::BASE[k][1] / Ch::LENGTH[k]);
        // [[b0, b1], [C, S]] (alpha, beta) = (0, 1)
        let det = s * b0 - c * b1;
        let size = Scalar::magnitude(s) * b0.abs() + Scalar::magnitude(c) * b1.abs();
        if Scalar::magnitude(det).is_nan() || Scalar::magnitude(det) <= 1e-4 * size {
            return None;
        }
        basis[k] = (Complex::new(-b1, 0.0) / det, Complex::new(b0, 0.0) / det);
    }
    let ay: [[Complex<f64>; N]; N] = core::array::from_fn(|k| {
        core::array::from_fn(|r| Complex::new(if k == r { 1.0 } else { 0.0 }, 0.0) - p.d_tip[k] * p.g[k][r])
    });
    let own: [Complex<f64>; N] = core::array::from_fn(|k| {
        let (l, (c, s), (alpha, beta)) = (Ch::LENGTH[k], p.tip[k], basis[k]);
        p.modulus[k] * (-(p.z[k] * s) * l * alpha + c * (1.0 / l) * beta)
    });
    let through_integral: [Complex<f64>; N] =
        core::array::from_fn(|q| basis[q].0 * p.ints[q].0 + basis[q].1 * p.ints[q].1);
    let mut reduced = [[zero; N]; N];
    for k in 0..N {
        for r in 0..N {
            let mut x =
                own[k] * ay[k][r] + p.modulus[k] * p.tip[k].1 * Ch::LENGTH[k] * p.g[k][r] + p.tau[k][r];
            for q in 0..N {
                x += p.beta[k][q] * (through_integral[q] * ay[q][r] + p.ints[q].2 * p.g[q][r]);
            }
            reduced[k][r] = x;
        }
    }
    let Some(tips) = solve(reduced, p.load) else { return Some(None) };
    let links = core::array::from_fn(|k| {
        let y = (0..N).fold(zero, |acc, r| acc + ay[k][r] * tips[r]);
        LinkField {
            z: p.z[k],
            a: basis[k].0 * y,
            b: basis[k].1 * y,
            load: (0..N).fold(zero, |acc, q| acc + p.g[k][q] * tips[q]),
        }
    });
    Some(Some(Fields { links, tips }))
}

/// The solved fields `U_k(s) = a_k C(s) + b_k S(s) + G_k D(s)` and the tip values `T_k`.
struct Fields<const N: usize> {
    links: [LinkField; N],
    tips: [Complex<f64>; N],
}

impl<const N: usize> Fields<N> {
    fn from_solution<const D: usize>(sys: &System<N, D>, x: &[Complex<f64>; D]) -> Self {
        let tips: [Complex<f64>; N] = core::array::from_fn(|k| x[2 * N + k]);
        let links = core::array::from_fn(|k| LinkField {
            z: sys.z[k],
            a: x[k],
            b: x[N + k],
            load: (0..N).fold(Complex::new(0.0, 0.0), |acc, q| acc + sys.g[k][q] * tips[q]),
        });
        Fields { links, tips }
    }
}

/// The forced response at `w`: the system reduced to the tip values, or the whole system where a
/// link's own block is singular.
fn forced<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: f64,
    reduce: bool,
) -> Result<(Fields<N>, Coefficients<N>), Error>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    pose.check()?;
    let w = check_frequency(w)?;
    let co = Ch::coefficients(pose);
    check_stable::<N, D, Ch>(pose, &co)?;
    let p = parts::<N, Ch>(&co, Complex::new(w, 0.0), true);
    for z in &p.z {
        finite(z.re, OVERFLOW)?;
    }
    if let Some(fields) = if reduce { solve_reduced::<N, Ch>(&p) } else { None } {
        return Ok((fields.ok_or(Error::AtResonance { w })?, co));
    }
    let sys = assemble::<N, D, Ch>(&co, Complex::new(w, 0.0), true);
    let x = solve(sys.m, sys.rhs).ok_or(Error::AtResonance { w })?;
    Ok((Fields::from_solution(&sys, &x), co))
}

/// Tip displacement of the chain along `e_N`, base motion included, per unit harmonic axial tip
/// force at `w` (dynamic flexibility), m/N.
pub fn receptance<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: f64,
) -> Result<Complex<f64>, Error>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    if N == 1 {
        return rod::receptance::<N, Ch::FirstLink>(pose, w);
    }
    let (f, co) = forced::<N, D, Ch>(pose, w, true)?;
    Ok((0..N).fold(Complex::new(0.0, 0.0), |acc, m| acc + f.tips[m] * co.tip_projection[m]))
}

/// [`receptance`] from the whole `3N x 3N` system, without the reduction to the tip values: the
/// reference that the tests and benchmarks hold the reduced solve against.
pub fn receptance_whole_system<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: f64,
) -> Result<Complex<f64>, Error>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    let (f, co) = forced::<N, D, Ch>(pose, w, false)?;
    Ok((0..N).fold(Complex::new(0.0, 0.0), |acc, m| acc + f.tips[m] * co.tip_projection[m]))
}

/// Displacement of a point along its link's own axis, base motion included, per unit harmonic
/// axial tip force at `w`, m/N.
pub fn point_receptance<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: f64,
    at: Point,
) -> Result<Complex<f64>, Error>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    let (link, s) = at.check(&Ch::LENGTH)?;
    if N == 1 {
        return rod::point_receptance::<N, Ch::FirstLink>(pose, w, s);
    }
    let (f, co) = forced::<N, D, Ch>(pose, w, true)?;
    let base = (0..N).fold(Complex::new(0.0, 0.0), |acc, m| acc + f.tips[m] * co.point_projection[link][m]);
    Ok(f.links[link].value(Ch::LENGTH[link], s) + base)
}

/// The determinant of the undamped system at complex `w`.
fn determinant<const N: usize, const D: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
    w: Complex<f64>,
) -> Complex<f64>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    let sys = assemble::<N, D, Ch>(co, w, false);
    SMatrix::<Complex<f64>, D, D>::from_fn(|i, j| sys.m[i][j]).lu().determinant()
}

/// The scale of the spectrum, `pi min(c_k) / sum(l_k)`, rad/s; from the wave numbers' slopes.
fn spectral_scale<const N: usize, Ch: Coupled<N>>(co: &Coefficients<N>) -> f64 {
    let total: f64 = Ch::LENGTH.iter().sum();
    // z = c0 - (rho/E) (i w)^2: the slope -c2 is 1 / c^2.
    let slowest = co
        .wave_number
        .iter()
        .map(|p| float::sqrt(1.0 / (-p[2]).max(f64::MIN_POSITIVE)))
        .fold(f64::INFINITY, f64::min);
    core::f64::consts::PI * slowest / total
}

/// Bound on `|Im w|` searched: twice the sum of the rates plus the square root of the sum of the
/// accelerations (plus a floor), rad/s.
fn imaginary_bound<const N: usize>(pose: &Pose<N>, scale: f64) -> f64 {
    let rates: f64 = pose.rates.iter().map(|r| r.abs()).sum();
    let accelerations: f64 = pose.accelerations.iter().map(|e| e.abs()).sum();
    2.0 * rates + 2.0 * float::sqrt(accelerations) + 1e-3 * scale
}

/// The least distance, as a fraction of the spectral scale, between the real axis and the
/// horizontal edges of the complex search.
const EDGE_CLEARANCE: f64 = 0.02;

/// The complex search keeps this fraction of the spectral scale off the imaginary axis, where
/// the non-oscillatory modes lie ([`growth_rates`] finds those).
const AXIS_MARGIN: f64 = 1e-7;

/// The oscillatory free vibrations: every zero of the undamped determinant with
/// `delta <= Re w <= reach`, `|Im w| <= bound`, multiplicities repeated, into `out` sorted by
/// `Re w`; `reach` is sized so that between `wanted` and `out.len()` zeros are inside (doubled
/// until enough, bisected back where too many), so `out` holds all of them and thus the lowest.
/// Returns how many there are. (The imaginary axis, where the non-oscillatory modes lie, is left
/// to [`growth_rates`].)
fn free_vibrations<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    wanted: usize,
    out: &mut [Complex<f64>],
) -> Result<usize, Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    pose.check()?;
    let co = Ch::coefficients(pose);
    let scale = spectral_scale::<N, Ch>(&co);
    // Zeros near the real axis stay at least `bound` from the horizontal edges; the edges are
    // sampled four times per that distance, so no pair of zeros slips between two samples.
    let bound = imaginary_bound(pose, scale).max(EDGE_CLEARANCE * scale);
    let step = 0.25 * bound;
    let delta = AXIS_MARGIN * scale;
    let det = |w: Complex<f64>| determinant::<N, D, Ch>(&co, w);
    // Reach far enough along Re w for the wanted zeros (doubling); the odd factor keeps the
    // edge off the regularly spaced frequencies of uniform chains.
    let mut reach = scale * (wanted as f64 + 1.5) * 1.073_1;
    let (mut too_few, mut too_many) = (delta, f64::INFINITY);
    for _ in 0..60 {
        let found = zeros_in(&det, (delta, reach), (-bound, bound), step, out)?;
        if found >= wanted && found <= out.len() {
            return Ok(found);
        }
        if found < wanted {
            too_few = reach;
        } else {
            too_many = reach;
        }
        reach = if too_many.is_finite() { 0.5 * (too_few + too_many) } else { 2.0 * reach };
    }
    Err(Error::NoConvergence)
}

/// Room for the zeros of one search: [`MAX_MODES`] and a margin for the zeros that a search
/// region holds beyond the wanted ones.
const MAX_ZEROS: usize = MAX_MODES + 8;

/// The lowest `wanted` oscillatory zeros `w` of the undamped determinant, ascending in `Re w`.
fn lowest_zeros<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    wanted: usize,
) -> Result<[Complex<f64>; MAX_ZEROS], Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    let mut zeros = [Complex::new(0.0, 0.0); MAX_ZEROS];
    let found = free_vibrations::<N, D, Ch>(pose, wanted, &mut zeros)?;
    if found < wanted {
        return Err(Error::NoConvergence);
    }
    Ok(zeros)
}

/// The eigenvalue `lambda = i w` of a zero `w`.
fn eigenvalue_of(w: Complex<f64>) -> Complex<f64> {
    Complex::new(-w.im, w.re)
}

/// The lowest `M` eigenvalues `lambda = i w` of the oscillatory free vibrations (`Im lambda > 0`,
/// ascending in `Im lambda`); `Re lambda > 0` is a growing mode.
pub fn eigenvalues<const N: usize, const D: usize, const M: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
) -> Result<[Complex<f64>; M], Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    if N == 1 {
        let w = rod::natural_frequencies::<N, M, Ch::FirstLink>(pose)?;
        return Ok(w.map(|w| Complex::new(0.0, w)));
    }
    pose.check()?;
    check_stable::<N, D, Ch>(pose, &Ch::coefficients(pose))?;
    let zeros = lowest_zeros::<N, D, Ch>(pose, M)?;
    Ok(core::array::from_fn(|m| eigenvalue_of(zeros[m])))
}

/// The lowest `M` natural frequencies (rad/s, ascending): the imaginary parts of the
/// eigenvalues `lambda = i w` of the oscillatory free vibrations.
pub fn natural_frequencies<const N: usize, const D: usize, const M: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
) -> Result<[f64; M], Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    Ok(eigenvalues::<N, D, M, Ch>(pose)?.map(|l| l.im))
}

/// Growth rates (1/s, largest first) of the non-oscillatory free vibrations, the zeros
/// `w = -i sigma` of the determinant on the imaginary axis (where the undamped system is real):
/// `sigma` in `(0, bound]` by a sign scan with `SCAN` steps and bisection, and a zero rate for the
/// rigid drift of a free base at rest (a double zero at `w = 0`). Returns how many.
pub fn growth_rates<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    out: &mut [f64],
) -> Result<usize, Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    const SCAN: usize = 4000;
    if N == 1 {
        return rod::growth_rates::<N, Ch::FirstLink>(pose, out);
    }
    pose.check()?;
    let co = Ch::coefficients(pose);
    let scale = spectral_scale::<N, Ch>(&co);
    let bound = imaginary_bound(pose, scale);
    let det = |sigma: f64| determinant::<N, D, Ch>(&co, Complex::new(0.0, -sigma)).re;
    let mut count = 0;
    let mut push = |rate: f64, count: &mut usize| {
        if *count < out.len() {
            out[*count] = rate;
        }
        *count += 1;
    };
    // w = 0 is a zero of the determinant only for the drift of a free base at rest.
    let probe = det(1e-3 * scale).abs();
    if det(0.0).abs() <= 1e-9 * probe {
        push(0.0, &mut count);
    }
    let (mut lo, mut f_lo) = (1e-6 * scale, det(1e-6 * scale));
    for i in 1..=SCAN {
        let hi = bound * i as f64 / SCAN as f64;
        if hi <= lo {
            continue;
        }
        let f_hi = det(hi);
        if f_lo.signum() != f_hi.signum() {
            push(bisect_sign_change(det, lo, hi, f_lo), &mut count);
        }
        lo = hi;
        f_lo = f_hi;
    }
    let kept = count.min(out.len());
    out[..kept].sort_unstable_by(|a, b| b.total_cmp(a));
    Ok(count)
}

/// The fields of the free vibration at the zero `w` of the undamped determinant, normalised
/// (largest tip value 1): one step of inverse iteration next to `w`, whose solution is the null
/// vector.
fn mode_fields<const N: usize, const D: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
    w: Complex<f64>,
) -> Result<[LinkField; N], Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    let sys = assemble::<N, D, Ch>(co, w * (1.0 + 1e-11), false);
    let lu = SMatrix::<Complex<f64>, D, D>::from_fn(|i, j| sys.m[i][j]).lu();
    let mut x = SVector::<Complex<f64>, D>::from_element(Complex::new(1.0, 0.0));
    if !lu.solve_mut(&mut x) {
        return Err(Error::NoConvergence);
    }
    let x: [Complex<f64>; D] = core::array::from_fn(|i| x[i]);
    Ok(normalise(Fields::from_solution(&sys, &x).links, &Ch::LENGTH))
}

/// The lowest `M` free vibrations, eigenvalues and mode shapes, computed once ([`Modes`]).
pub fn modes<const N: usize, const D: usize, const M: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
) -> Result<Modes<N, M>, Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    const { assert!(M <= MAX_MODES, "at most transflex::MAX_MODES modes are resolved per call") };
    if N == 1 {
        let found = rod::modes::<N, M, Ch::FirstLink>(pose)?;
        return Ok(Modes {
            eigenvalues: found.map(|(w, _)| Complex::new(0.0, w)),
            fields: found.map(|(_, f)| [f; N]),
            lengths: Ch::LENGTH,
        });
    }
    pose.check()?;
    let co = Ch::coefficients(pose);
    check_stable::<N, D, Ch>(pose, &co)?;
    let zeros = lowest_zeros::<N, D, Ch>(pose, M)?;
    let mut fields = [[LinkField::ZERO; N]; M];
    for (slot, &w) in fields.iter_mut().zip(&zeros) {
        *slot = mode_fields::<N, D, Ch>(&co, w)?;
    }
    Ok(Modes { eigenvalues: core::array::from_fn(|m| eigenvalue_of(zeros[m])), fields, lengths: Ch::LENGTH })
}

/// Mode `mode` (0 = lowest natural frequency) at a point: a one-shot [`Modes::shape`] (the
/// eigenvalue search runs on every call; compute [`modes`] once to draw a shape).
pub fn mode_shape<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    mode: usize,
    at: Point,
) -> Result<Complex<f64>, Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    let (link, s) = at.check(&Ch::LENGTH)?;
    if mode >= MAX_MODES {
        return Err(Error::ModeOutOfRange { mode, max: MAX_MODES - 1 });
    }
    if N == 1 {
        return rod::mode_shape::<N, Ch::FirstLink>(pose, mode, s);
    }
    pose.check()?;
    let co = Ch::coefficients(pose);
    check_stable::<N, D, Ch>(pose, &co)?;
    let zeros = lowest_zeros::<N, D, Ch>(pose, mode + 1)?;
    Ok(mode_fields::<N, D, Ch>(&co, zeros[mode])?[link].value(Ch::LENGTH[link], s))
}

/// `det` of the undamped system at `w = 0`, real.
fn static_determinant<const N: usize, const D: usize, Ch: Coupled<N>>(co: &Coefficients<N>) -> f64
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    determinant::<N, D, Ch>(co, Complex::new(0.0, 0.0)).re
}

/// A rotation rate below which no elastic mode of the chain can diverge, rad/s:
/// `(pi / 2 L) sqrt(min E_k A_k / max rho_k A_k)` with `L` the chain's total length.
///
/// In rigid rotation the static stiffness is the strain energy less the centrifugal softening
/// `Omega^2 / 2 int rho A |delta r|^2`. Every point moves by at most the integral of the axial
/// strain from the base along the chain (the joints are compatible), so the softening is at most
/// that of a straight rod of length `L`, whose Rayleigh quotient is at least
/// `(pi / 2 L)^2 min(E A) / max(rho A)`. A free base only adds a rigid drift: by interlacing,
/// its elastic modes diverge no earlier than the pinned chain's.
fn divergence_bound<const N: usize, Ch: Coupled<N>>() -> f64 {
    let total: f64 = Ch::LENGTH.iter().sum();
    let stiffest_softening = (0..N).fold((f64::INFINITY, 0.0f64), |(ea, rho_a), k| {
        let c = Ch::WAVE_SPEED[k];
        (ea.min(Ch::AXIAL_STIFFNESS[k]), rho_a.max(Ch::AXIAL_STIFFNESS[k] / (c * c)))
    });
    core::f64::consts::PI / (2.0 * total) * float::sqrt(stiffest_softening.0 / stiffest_softening.1)
}

/// The pose with its rates scaled by `t` and its accelerations by `t^2`.
fn scaled<const N: usize>(pose: &Pose<N>, t: f64) -> Pose<N> {
    Pose {
        angles: pose.angles,
        rates: pose.rates.map(|r| r * t),
        accelerations: pose.accelerations.map(|e| e * t * t),
    }
}

/// `Err(PastCriticalSpeed)` where an elastic mode diverges at the frozen pose: the one stability
/// test of the chain solvers.
///
/// Below [`divergence_bound`] (the absolute rates, and the square roots of the absolute
/// accelerations, all smaller) nothing diverges and nothing is computed. Above it, the pose's
/// rates are scaled by `t` (accelerations by `t^2`) from the bound up to the pose: the
/// determinant at `w = 0` vanishes exactly where a static eigenvalue crosses zero, so its sign
/// changes, sampled every half bound in rate, count the diverging modes (two crossings closer
/// than half the bound could pass unseen; the counting search of the spectrum will close that).
fn check_stable<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    co: &Coefficients<N>,
) -> Result<(), Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    if N == 1 {
        return rod::check_stable::<N, Ch::FirstLink>(pose);
    }
    let largest = |v: [f64; N]| v.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    let size = largest(absolute_rates(pose))
        .max(float::sqrt(largest(absolute_rates(&Pose { rates: pose.accelerations, ..*pose }))));
    let bound = divergence_bound::<N, Ch>();
    // Clear of the bound nothing diverges and the lowest frequency stays clear of zero.
    if size < 0.99 * bound {
        return Ok(());
    }
    let det_at = |t: f64| static_determinant::<N, D, Ch>(&Ch::coefficients(&scaled(pose, t)));
    let step = 0.5 * bound / size;
    let mut t = 0.98 * bound / size;
    let mut previous = det_at(t);
    // Up to the first crossing only: a pose far past the critical speed costs no more samples
    // than one just past it.
    let crossed = loop {
        t = (t + step).min(1.0);
        let current = if t >= 1.0 { static_determinant::<N, D, Ch>(co) } else { det_at(t) };
        if !current.is_finite() || current == 0.0 || current.signum() != previous.signum() {
            break true;
        }
        if t >= 1.0 {
            break false;
        }
        previous = current;
    };
    if !crossed && !near_zero_frequency::<N, D, Ch>(co) {
        return Ok(());
    }
    Err(Error::PastCriticalSpeed {
        rate: largest(absolute_rates(pose)),
        critical: divergence_speed::<N, D, Ch>(&pose.angles).unwrap_or(f64::NAN),
    })
}

/// A free vibration this close to `w = 0`, as a fraction of the spectral scale, counts as
/// having reached zero: the pose is at the critical speed (to about `1e-10` of it in rate). The
/// complex search, which keeps `AXIS_MARGIN` (a hundredth of this) off the axis, does not
/// resolve zeros so close to its edge.
const NEAR_ZERO: f64 = 1e-5;

/// Whether a free vibration lies within [`NEAR_ZERO`] of the spectral scale from `w = 0`.
fn near_zero_frequency<const N: usize, const D: usize, Ch: Coupled<N>>(co: &Coefficients<N>) -> bool
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    let delta = NEAR_ZERO * spectral_scale::<N, Ch>(co);
    let det = |w: Complex<f64>| determinant::<N, D, Ch>(co, w);
    let mut zeros = [Complex::new(0.0, 0.0); 4];
    // Off-centre edges, so that no edge runs through w = 0.
    !matches!(
        zeros_in(
            &det,
            (-0.97 * delta, 1.03 * delta),
            (-1.01 * delta, 0.99 * delta),
            0.25 * delta,
            &mut zeros
        ),
        Ok(0)
    )
}

/// `Omega_k = omega_1 + ... + omega_k`.
fn absolute_rates<const N: usize>(pose: &Pose<N>) -> [f64; N] {
    let mut sum = 0.0;
    pose.rates.map(|r| {
        sum += r;
        sum
    })
}

/// The rigid rotation rate (joints locked at `angles`) at which the first elastic mode diverges:
/// the first zero in `Omega` of the determinant at `w = 0`, by a scan and bisection.
fn divergence_speed<const N: usize, const D: usize, Ch: Coupled<N>>(angles: &[f64; N]) -> Result<f64, Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    let at = |rate: f64| static_determinant::<N, D, Ch>(&Ch::coefficients(&Pose::rigid(*angles, rate)));
    let scale = spectral_scale::<N, Ch>(&Ch::coefficients(&Pose::new(*angles, [0.0; N])));
    let steps = 800;
    let top = 8.0 * scale;
    let mut lo = 1e-6 * scale;
    let mut f_lo = at(lo);
    for i in 1..=steps {
        let hi = top * i as f64 / steps as f64;
        let f_hi = at(hi);
        if f_lo == 0.0 {
            return Ok(lo);
        }
        if f_lo.signum() != f_hi.signum() {
            return Ok(bisect_sign_change(at, lo, hi, f_lo));
        }
        lo = hi;
        f_lo = f_hi;
    }
    Err(Error::NoConvergence)
}

/// The lowest rigid rotation rate at the joint angles `angles` (the chain turning as one) above
/// which it has no stable steady state, rad/s: where its first elastic mode diverges, or 0 for a
/// free base, which drifts along its guide at any rate (as [`steady_state`] reports).
pub fn critical_speed<const N: usize, const D: usize, Ch: Coupled<N>>(angles: &[f64; N]) -> Result<f64, Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    if N == 1 {
        return rod::critical_speed::<N, Ch::FirstLink>(angles);
    }
    Pose::new(*angles, [0.0; N]).check()?;
    if base_slides::<N, Ch>() { Ok(0.0) } else { divergence_speed::<N, D, Ch>(angles) }
}

/// The static deformation of every link under the chain's steady motion (centrifugal loads, the
/// rigid acceleration of each link's base, the outer links' inertia at every joint), no tip load:
/// `U_k(s) = a_k C(s) + b_k S(s) + (G_k + h0_k) D(s) + h1_k E(s)`.
///
/// An error where no steady state exists: a free base drifts while any link turns or accelerates
/// (`Error::FreeBaseDrift`, naming the first such link); past a critical speed an elastic mode
/// diverges (`Error::PastCriticalSpeed`).
pub fn steady_state<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
) -> Result<SteadyState<N>, Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    if N == 1 {
        let link = rod::steady_state::<N, Ch::FirstLink>(pose)?;
        return Ok(SteadyState { links: [link; N] });
    }
    pose.check()?;
    let slides = base_slides::<N, Ch>();
    if slides {
        // The outer links' centrifugal and tangential inertia pushes the base along its guide.
        let rates = absolute_rates(pose);
        let accelerations = absolute_rates(&Pose { rates: pose.accelerations, ..*pose });
        if let Some(link) = (0..N).find(|&k| rates[k] != 0.0 || accelerations[k] != 0.0) {
            return Err(Error::FreeBaseDrift { link, rate: rates[link] });
        }
    }
    let co = Ch::coefficients(pose);
    check_stable::<N, D, Ch>(pose, &co)?;
    let mut sys = assemble::<N, D, Ch>(&co, Complex::new(0.0, 0.0), false);
    // The static loads h0 + h1 s enter through D and E: move their terms to the right side.
    let zero = Complex::new(0.0, 0.0);
    let cubics: [(Complex<f64>, Complex<f64>); N] =
        core::array::from_fn(|k| cubic(sys.z[k], Ch::LENGTH[k], Ch::LENGTH[k], sys.tip[k].1, sys.d_tip[k]));
    for k in 0..N {
        let (h0, h1) = (co.static_uniform[k], co.static_linear[k]);
        let l = Ch::LENGTH[k];
        sys.rhs[k] = zero;
        sys.rhs[N + k] = sys.d_tip[k] * h0 + cubics[k].0 * h1;
        let mut rhs = Complex::new(co.static_balance[k] / co.balance_own[k], 0.0);
        rhs -= sys.tip[k].1 * (l * h0) + sys.d_tip[k] * h1;
        for q in 0..N {
            let beta = eval(&co.balance_integral[k][q], zero) / co.balance_own[k];
            rhs -= beta * (sys.int_d[q] * co.static_uniform[q] + cubics[q].1 * co.static_linear[q]);
        }
        sys.rhs[2 * N + k] = rhs;
    }
    // No load, no deformation (also where the system is singular: a free base at rest).
    let x = if sys.rhs.iter().all(|r| *r == zero) {
        [zero; D]
    } else {
        match solve(sys.m, sys.rhs) {
            Some(x) => x,
            // Singular at rest with a load along the guide: the free base is pushed along it.
            None if slides => return Err(Error::FreeBaseDrift { link: 0, rate: 0.0 }),
            None => {
                return Err(Error::PastCriticalSpeed {
                    rate: absolute_rates(pose).iter().fold(0.0, |m: f64, r| m.max(r.abs())),
                    critical: divergence_speed::<N, D, Ch>(&pose.angles).unwrap_or(f64::NAN),
                });
            }
        }
    };
    let fields = Fields::from_solution(&sys, &x);
    let links = core::array::from_fn(|k| {
        let f = &fields.links[k];
        LinkSteadyState {
            z: f.z.re,
            a: f.a.re,
            b: f.b.re,
            uniform: f.load.re + co.static_uniform[k],
            linear: co.static_linear[k],
            length: Ch::LENGTH[k],
            axial_stiffness: Ch::AXIAL_STIFFNESS[k],
        }
    });
    Ok(SteadyState { links })
}
