//! The coupled system at one frequency: its parts, the whole `3N x 3N` matrix (whose determinant
//! is the characteristic function), its reduction to the tip values (the counts and the
//! characteristic function from `N x N` work), and the forced response: the transfer solve of a
//! serial chain, or the whole system.

use super::*;
use crate::traits::Serial;

/// The assembled system at one `w` and the per-link quantities the fields are built from.
pub(super) struct System<const N: usize, const D: usize> {
    pub(super) m: [[Complex<Real>; D]; D],
    pub(super) rhs: [Complex<Real>; D],
    pub(super) z: [Complex<Real>; N],
    pub(super) g: [[Complex<Real>; N]; N],
    pub(super) tip: [(Complex<Real>, Complex<Real>); N],
    pub(super) d_tip: [Complex<Real>; N],
    pub(super) int_d: [Complex<Real>; N],
}

/// The per-link quantities of the system at one `w`: basis and particular solutions at the tips,
/// the loads and the force-balance coefficients (the latter divided by `E_j A_j`, a constant, so
/// that the determinant stays analytic in `w`).
pub(super) struct Parts<const N: usize> {
    pub(super) modulus: [Complex<Real>; N],
    pub(super) z: [Complex<Real>; N],
    pub(super) tip: [(Complex<Real>, Complex<Real>); N],
    pub(super) d_tip: [Complex<Real>; N],
    pub(super) ints: [(Complex<Real>, Complex<Real>, Complex<Real>); N],
    pub(super) g: [[Complex<Real>; N]; N],
    pub(super) beta: [[Complex<Real>; N]; N],
    pub(super) tau: [[Complex<Real>; N]; N],
}

/// Whether the coefficients have the serial chain's structure that [`parts`] and [`reduce`]
/// skip the zeros of: no base load from an outer or the own link, no own or inner link's
/// inertia in a force balance.
fn serial_structure<const N: usize>(co: &Coefficients<N>) -> bool {
    (0..N).all(|k| {
        (0..N).all(|q| {
            (q < k || co.base_load[k][q] == [0.0; 3]) && (q > k || co.balance_integral[k][q] == [0.0; 3])
        })
    })
}

/// The parts at (possibly complex) `w`; `damped` applies the loss factors.
pub(super) fn parts<const N: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
    w: Complex<Real>,
    damped: bool,
) -> Parts<N> {
    let iw = Complex::new(-w.im, w.re);
    let modulus: [Complex<Real>; N] =
        core::array::from_fn(|k| Complex::new(1.0, if damped { Ch::LOSS_FACTOR[k] } else { 0.0 }));
    // `1 / (1 + i eta)`, exactly 1 for an undamped link (no division on the common path).
    let compliance: [Complex<Real>; N] = core::array::from_fn(|k| {
        if modulus[k].im == 0.0 { Complex::new(1.0, 0.0) } else { Complex::new(1.0, 0.0) / modulus[k] }
    });
    let z: [Complex<Real>; N] = core::array::from_fn(|k| eval(&co.wave_number[k], iw) * compliance[k]);
    let tip: [(Complex<Real>, Complex<Real>); N] =
        core::array::from_fn(|k| Complex::basis(z[k], Ch::LENGTH[k], Ch::LENGTH[k]));
    let d_tip: [Complex<Real>; N] = core::array::from_fn(|k| particular(z[k], Ch::LENGTH[k], tip[k]).0);
    let ints = core::array::from_fn(|k| integrals(z[k], Ch::LENGTH[k], tip[k], d_tip[k]));
    debug_assert!(serial_structure(co), "a base load from an outer link, or an inner link's inertia");
    let zero = Complex::new(0.0, 0.0);
    // The chain is serial: link k's base moves with the inner tips (q < k) only.
    let g = core::array::from_fn(|k| {
        core::array::from_fn(|q| if q < k { eval(&co.base_load[k][q], iw) * compliance[k] } else { zero })
    });
    let own_inverse: [Real; N] = core::array::from_fn(|k| 1.0 / co.balance_own[k]);
    let scaled = |p: &[[Poly; N]; N], k: usize, q: usize| eval(&p[k][q], iw) * own_inverse[k];
    Parts {
        modulus,
        z,
        tip,
        d_tip,
        ints,
        g,
        // ... and the force at tip j carries the inertia of the outer links (q > j) only.
        beta: core::array::from_fn(|k| {
            core::array::from_fn(|q| if q > k { scaled(&co.balance_integral, k, q) } else { zero })
        }),
        tau: core::array::from_fn(|k| core::array::from_fn(|q| scaled(&co.balance_tip, k, q))),
    }
}

/// Assembles the whole `3N x 3N` system at (possibly complex) `w` (its determinant is the
/// characteristic function of the free vibrations); `damped` applies the loss factors.
pub(super) fn assemble<const N: usize, const D: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
    w: Complex<Real>,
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
        rhs[row] = Complex::new(co.balance_load[k] / co.balance_own[k], 0.0);
    }
    System { m, rhs, z: p.z, g: p.g, tip: p.tip, d_tip: p.d_tip, int_d: p.ints.map(|i| i.2) }
}

/// The system reduced to the `N` tip values: each link's base row and tip-value row give its
/// basis coefficients as `(a_k, b_k) = (alpha_k, beta_k) Y_k` with `Y = (I - D G) T` (the tip
/// value less the particular part), and the force balances become `R T = F` with
///
/// ```text
/// R = (diag(w) + B diag(v)) (I - D G) + (diag(E* l S) + B diag(int D)) G + tau
/// w_k = (1 + i eta_k) (-z_k l_k S_k alpha_k + C_k / l_k beta_k),  v_q = alpha_q int C_q + beta_q int S_q
/// ```
///
/// (`R` is the Schur complement of the links' `2 x 2` blocks `[[B0_k, B1_k / l_k], [-C_k, -S_k]]`,
/// so `det` of the whole system is `prod_k det(block_k) det(R)`: the characteristic function of
/// the spectral methods, except next to a link's clamped frequency, where a block is singular
/// and `R` loses the digits its pole swamps.)
pub(super) struct Reduced<const N: usize> {
    pub(super) matrix: [[Complex<Real>; N]; N],
    /// The least `|det(block_k)|` relative to the block's size.
    pub(super) conditioning: Real,
    /// `det [[b0, b1], [C, S]]` of each link, minus that of its block above (the links clamped at
    /// their tip values are singular at its zeros).
    pub(super) block_determinant: [Complex<Real>; N],
}

/// A link's block `[[b0, b1], [C(l), S(l)]]` (its base condition on `(U(0), U'(0))` and its tip
/// value), which `(alpha, beta) = (0, 1)` solves: its determinant `S b0 - C b1` and that relative
/// to the sizes of both rows (a product of row norms bounds the determinant; NaN stays NaN).
pub(super) fn link_block<T: Scalar>((c, s): (T, T), (b0, b1): (Real, Real)) -> (T, Real) {
    let det = s * b0 - c * b1;
    (det, det.magnitude() / ((b0.abs() + b1.abs()) * (c.magnitude() + s.magnitude())))
}

pub(super) fn reduce<const N: usize, Ch: Coupled<N>>(p: &Parts<N>) -> Reduced<N> {
    let zero = Complex::new(0.0, 0.0);
    let mut basis = [(zero, zero); N];
    let mut conditioning = Real::INFINITY;
    let mut block_determinant = [zero; N];
    for k in 0..N {
        let (b0, b1) = (Ch::BASE[k][0], Ch::BASE[k][1] / Ch::LENGTH[k]);
        let (det, relative) = link_block(p.tip[k], (b0, b1));
        conditioning = conditioning.min(relative);
        block_determinant[k] = det;
        basis[k] = (Complex::new(-b1, 0.0) / det, Complex::new(b0, 0.0) / det);
    }
    // `Y = (I - D G) T`, with `G` strictly lower triangular (a link's base moves with the inner
    // tips only): the products with its structural zeros are left out.
    let ay: [[Complex<Real>; N]; N] = core::array::from_fn(|k| {
        core::array::from_fn(|r| match r.cmp(&k) {
            core::cmp::Ordering::Less => -(p.d_tip[k] * p.g[k][r]),
            core::cmp::Ordering::Equal => Complex::new(1.0, 0.0),
            core::cmp::Ordering::Greater => zero,
        })
    });
    let own: [Complex<Real>; N] = core::array::from_fn(|k| {
        let (l, (c, s), (alpha, beta)) = (Ch::LENGTH[k], p.tip[k], basis[k]);
        p.modulus[k] * (-(p.z[k] * s) * l * alpha + c * (1.0 / l) * beta)
    });
    let through_integral: [Complex<Real>; N] =
        core::array::from_fn(|q| basis[q].0 * p.ints[q].0 + basis[q].1 * p.ints[q].1);
    let mut matrix = [[zero; N]; N];
    for k in 0..N {
        let tip_force = p.modulus[k] * p.tip[k].1 * Ch::LENGTH[k];
        for r in 0..N {
            let mut x = p.tau[k][r];
            if r <= k {
                x += own[k] * ay[k][r];
            }
            if r < k {
                x += tip_force * p.g[k][r];
            }
            for q in (k + 1..N).filter(|&q| r <= q) {
                let mut y = through_integral[q] * ay[q][r];
                if r < q {
                    y += p.ints[q].2 * p.g[q][r];
                }
                x += p.beta[k][q] * y;
            }
            matrix[k][r] = x;
        }
    }
    Reduced { matrix, conditioning, block_determinant }
}

/// The solved fields `U_k(s) = a_k C(s) + b_k S(s) + G_k D(s)` and the tip values `T_k`.
pub(super) struct Fields<const N: usize> {
    pub(super) links: [LinkField; N],
    pub(super) tips: [Complex<Real>; N],
}

impl<const N: usize> Fields<N> {
    pub(super) fn from_solution<const D: usize>(sys: &System<N, D>, x: &[Complex<Real>; D]) -> Self {
        let tips: [Complex<Real>; N] = core::array::from_fn(|k| x[2 * N + k]);
        let links = core::array::from_fn(|k| LinkField {
            z: sys.z[k],
            a: x[k],
            b: x[N + k],
            load: (0..N).fold(Complex::new(0.0, 0.0), |acc, q| acc + sys.g[k][q] * tips[q]),
        });
        Fields { links, tips }
    }
}

/// The forced response at `w` by the whole `3N x 3N` system.
pub(super) fn forced<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: Real,
) -> Result<(Fields<N>, Coefficients<N>), Error> {
    pose.check()?;
    let w = check_frequency(w)?;
    let co = Ch::coefficients(pose);
    check_stable::<N, D, Ch>(pose, &co)?;
    let sys = assemble::<N, D, Ch>(&co, Complex::new(w, 0.0), true);
    for z in &sys.z {
        finite(z.re, OVERFLOW)?;
    }
    let x = solve(sys.m, sys.rhs).ok_or(Error::AtResonance { w: crate::Real::to_f64(w) })?;
    Ok((Fields::from_solution(&sys, &x), co))
}

/// The forced response at `w` of a serial chain by the transfer solve through its joints, in
/// `O(N)` (the derived coefficients are computed only where the stability test needs them);
/// `Ok(None)` where the caller solves the whole system instead (next to a link's clamped
/// frequency, where the sweep would lose digits, or a wave number beyond the range of `Real`,
/// which the whole system reports).
fn transferred<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: Real,
) -> Result<Option<(Fields<N>, Serial<N, Real>)>, Error> {
    pose.check()?;
    let w = check_frequency(w)?;
    if !clear_of_divergence::<N, Ch>(pose) {
        check_stable::<N, D, Ch>(pose, &Ch::coefficients(pose))?;
    }
    let serial = Ch::serial(pose);
    match transfer_response::<N, Ch>(&serial, w) {
        Some(Some(fields)) => Ok(Some((fields, serial))),
        Some(None) => Err(Error::AtResonance { w: crate::Real::to_f64(w) }),
        None => Ok(None),
    }
}

/// Tip displacement of the chain along `e_N`, base motion included, per unit harmonic axial tip
/// force at `w` (dynamic flexibility), m/N.
///
/// The routing is inlined so that one rod's closed form inlines into the caller
/// ([`rod::receptance`]); the chain's solve stays one call.
#[inline(always)]
pub fn receptance<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: Real,
) -> Result<Complex<Real>, Error> {
    if N == 1 {
        return rod::receptance::<N, Ch::FirstLink>(pose, w);
    }
    chain_receptance::<N, D, Ch>(pose, w)
}

/// [`receptance`] of two links and more: the transfer solve of a serial chain, the whole system
/// next to a link's clamped frequency (or where the coefficients are not the serial products).
#[inline(never)]
fn chain_receptance<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: Real,
) -> Result<Complex<Real>, Error> {
    if Ch::SERIAL
        && let Some((f, serial)) = transferred::<N, D, Ch>(pose, w)?
    {
        return Ok(carried_along(&serial, &f.tips, N));
    }
    receptance_whole_system::<N, D, Ch>(pose, w)
}

/// The chain's tip displacement along `e_N`: `sum_m tip_projection[m] T_m`.
fn tip_displacement<const N: usize>(f: &Fields<N>, co: &Coefficients<N>) -> Complex<Real> {
    (0..N).fold(Complex::new(0.0, 0.0), |acc, m| acc + f.tips[m] * co.tip_projection[m])
}

/// [`receptance`] from the whole `3N x 3N` system, without the transfer solve: the reference
/// that the tests and benchmarks hold it against.
pub fn receptance_whole_system<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: Real,
) -> Result<Complex<Real>, Error> {
    let (f, co) = forced::<N, D, Ch>(pose, w)?;
    Ok(tip_displacement(&f, &co))
}

/// Displacement of a point along its link's own axis, base motion included, per unit harmonic
/// axial tip force at `w`, m/N.
pub fn point_receptance<const N: usize, const D: usize, Ch: Coupled<N>>(
    pose: &Pose<N>,
    w: Real,
    at: Point,
) -> Result<Complex<Real>, Error> {
    let (link, s) = at.check(&Ch::LENGTH)?;
    if N == 1 {
        return rod::point_receptance::<N, Ch::FirstLink>(pose, w, s);
    }
    if Ch::SERIAL
        && let Some((f, serial)) = transferred::<N, D, Ch>(pose, w)?
    {
        return Ok(f.links[link].value(Ch::LENGTH[link], s) + carried_along(&serial, &f.tips, link));
    }
    let (f, co) = forced::<N, D, Ch>(pose, w)?;
    let base = (0..N).fold(Complex::new(0.0, 0.0), |acc, m| acc + f.tips[m] * co.point_projection[link][m]);
    Ok(f.links[link].value(Ch::LENGTH[link], s) + base)
}

/// The determinant of the whole undamped system at complex `w`.
pub(super) fn determinant<const N: usize, const D: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
    w: Complex<Real>,
) -> Complex<Real> {
    let sys = assemble::<N, D, Ch>(co, w, false);
    linalg::determinant(sys.m)
}

/// `det` of the undamped system at `w = 0`, real.
pub(super) fn static_determinant<const N: usize, const D: usize, Ch: Coupled<N>>(
    co: &Coefficients<N>,
) -> Real {
    determinant::<N, D, Ch>(co, Complex::new(0.0, 0.0)).re
}
