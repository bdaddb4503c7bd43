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
//! The coefficients `g`, `beta`, `tau`, `lambda` are derived by the macro from the chain's
//! kinematics (`Coupled::coupling`); this module only assembles and solves.

use nalgebra::{Const, DimMin};

use crate::basis::{Scalar, integrals, particular};
use crate::error::finite;
use crate::linalg::solve;
use crate::rod::Base;
use crate::{Complex, Error, Pose};

/// The derived coefficients of a chain's coupled system at one pose and frequency (indices
/// from 0; see the module docs for their place in the equations).
#[derive(Clone, Copy, Debug)]
pub struct Coupling<const N: usize> {
    /// `g_km`: `G_k = g_km T_m / (1 + i eta_k)`.
    pub base_load: [[Complex<f64>; N]; N],
    /// The coefficient of `U_j'(l_j)` (before the complex modulus): `E_j A_j`.
    pub balance_own: [f64; N],
    /// `beta_jk`: the coefficient of `int_0^{l_k} U_k ds` at the tip of link `j`.
    pub balance_integral: [[Complex<f64>; N]; N],
    /// `tau_jm`: the coefficient of `T_m` at the tip of link `j`.
    pub balance_tip: [[Complex<f64>; N]; N],
    /// `lambda_j`: the right side at the tip of link `j` per unit tip force.
    pub balance_load: [f64; N],
    /// The chain's tip displacement along `e_N` is `sum_m tip_projection[m] T_m`.
    pub tip_projection: [f64; N],
    /// Point `s` of link `k` moves along `e_k` by `U_k(s) + sum_m point_projection[k][m] T_m`.
    pub point_projection: [[f64; N]; N],
}

/// A chain as derived by the macro. `N` is its number of links.
pub trait Coupled<const N: usize> {
    /// How the base of each link is held, as coefficients on `[U_k(0), U_k'(0)]`.
    const BASE: [[f64; 2]; N];
    /// Link lengths, m.
    const LENGTH: [f64; N];
    /// Loss factors.
    const LOSS_FACTOR: [f64; N];
    /// How link 1's base is held.
    const BASE_KIND: Base;
    /// `z_k` of the undamped field equations at `w^2 = w_sq`, 1/m^2.
    fn wave_numbers_sq(pose: &Pose<N>, w_sq: f64) -> [f64; N];
    /// The derived coefficients at excitation `w`.
    fn coupling(pose: &Pose<N>, w: f64) -> Coupling<N>;
}

/// The solved fields: `U_k(s) = a_k C(s) + b_k S(s) + G_k D(s)`.
struct Fields<const N: usize> {
    z: [Complex<f64>; N],
    a: [Complex<f64>; N],
    b: [Complex<f64>; N],
    load: [Complex<f64>; N],
    tips: [Complex<f64>; N],
    coupling: Coupling<N>,
}

fn solve_fields<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: f64,
) -> Result<Fields<N>, Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    const { assert!(D == 3 * N, "the coupled system has 3 unknowns per link") };
    pose.check()?;
    finite(w, "w")?;
    if w < 0.0 {
        return Err(Error::NegativeFrequency { w });
    }
    let coupling = Ch::coupling(pose, w);
    let z_real = Ch::wave_numbers_sq(pose, w * w);
    let zero = Complex::new(0.0, 0.0);
    // Per link: z, the basis and particular solution at the tip, their integrals, and g / (1 + i eta).
    let modulus: [Complex<f64>; N] = core::array::from_fn(|k| Complex::new(1.0, Ch::LOSS_FACTOR[k]));
    let z: [Complex<f64>; N] = core::array::from_fn(|k| Complex::new(z_real[k], 0.0) / modulus[k]);
    let tip: [(Complex<f64>, Complex<f64>); N] =
        core::array::from_fn(|k| Complex::basis(z[k], Ch::LENGTH[k], Ch::LENGTH[k]));
    let d_tip: [Complex<f64>; N] =
        core::array::from_fn(|k| particular(z[k], Ch::LENGTH[k], Ch::LENGTH[k], tip[k].1).0);
    let ints: [(Complex<f64>, Complex<f64>, Complex<f64>); N] =
        core::array::from_fn(|k| integrals(z[k], Ch::LENGTH[k], tip[k], d_tip[k]));
    let g: [[Complex<f64>; N]; N] = core::array::from_fn(|k| coupling.base_load[k].map(|g| g / modulus[k]));

    let mut m = [[zero; D]; D];
    let mut rhs = [zero; D];
    let (a, b, t) = (0, N, 2 * N); // column offsets of a_k, b_k, T_k
    for k in 0..N {
        let l = Ch::LENGTH[k];
        let (c, s) = tip[k];
        // Base: U(0) = a, U'(0) = b / l.
        m[k][a + k] = Complex::new(Ch::BASE[k][0], 0.0);
        m[k][b + k] = Complex::new(Ch::BASE[k][1] / l, 0.0);
        // Tip value: T_k - a C(l) - b S(l) - D(l) sum_m g_km T_m = 0.
        let row = N + k;
        m[row][t + k] += Complex::new(1.0, 0.0);
        m[row][a + k] -= c;
        m[row][b + k] -= s;
        for q in 0..N {
            m[row][t + q] -= d_tip[k] * g[k][q];
        }
        // Force balance at the tip of k: its own axial force E* A U'(l), with
        // U'(l) = -a z l S(l) + b C(l) / l + G l S(l) ...
        let row = 2 * N + k;
        let own = modulus[k] * coupling.balance_own[k];
        m[row][a + k] += own * (-(z[k] * s) * l);
        m[row][b + k] += own * (c / l);
        for q in 0..N {
            m[row][t + q] += own * s * l * g[k][q];
        }
        // ... the inertia of every outer link q through int U_q = a int C + b int S + G int D ...
        for q in 0..N {
            let beta = coupling.balance_integral[k][q];
            let (int_c, int_s, int_d) = ints[q];
            m[row][a + q] += beta * int_c;
            m[row][b + q] += beta * int_s;
            for r in 0..N {
                m[row][t + r] += beta * int_d * g[q][r];
            }
            // ... and the tip values.
            m[row][t + q] += coupling.balance_tip[k][q];
        }
        rhs[row] = Complex::new(coupling.balance_load[k], 0.0);
    }
    let x = solve(m, rhs).ok_or(Error::AtResonance { w })?;
    let tips: [Complex<f64>; N] = core::array::from_fn(|k| x[t + k]);
    let load = core::array::from_fn(|k| (0..N).fold(zero, |acc, q| acc + g[k][q] * tips[q]));
    Ok(Fields {
        z,
        a: core::array::from_fn(|k| x[a + k]),
        b: core::array::from_fn(|k| x[b + k]),
        load,
        tips,
        coupling,
    })
}

/// Tip displacement of the chain along `e_N`, base motion included, per unit harmonic axial tip
/// force at `w` (dynamic flexibility), m/N.
pub fn receptance<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: f64,
) -> Result<Complex<f64>, Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    let f = solve_fields::<N, D, Ch>(pose, w)?;
    Ok((0..N).fold(Complex::new(0.0, 0.0), |acc, m| acc + f.tips[m] * f.coupling.tip_projection[m]))
}

/// Displacement of point `s` of `link` along the link's own axis, base motion included, per unit
/// harmonic axial tip force at `w`, m/N.
pub fn point_receptance<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: f64,
    link: usize,
    s: f64,
) -> Result<Complex<f64>, Error>
where
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    if link >= N {
        return Err(Error::LinkOutOfRange { link, links: N });
    }
    finite(s, "s")?;
    let l = Ch::LENGTH[link];
    if !(0.0..=l).contains(&s) {
        return Err(Error::PositionOutsideLink { s, length: l });
    }
    let f = solve_fields::<N, D, Ch>(pose, w)?;
    let (c, sb) = Complex::basis(f.z[link], l, s);
    let (d, _) = particular(f.z[link], l, s, sb);
    let own = f.a[link] * c + f.b[link] * sb + f.load[link] * d;
    let base =
        (0..N).fold(Complex::new(0.0, 0.0), |acc, m| acc + f.tips[m] * f.coupling.point_projection[link][m]);
    Ok(own + base)
}
