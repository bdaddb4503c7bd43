//! An independent discretisation of the coupled chain: cubic finite elements along every link,
//! assembled from d'Alembert's principle with the position vector built numerically,
//!
//! ```text
//! sum_k int rho_k A_k dr_k . d2r_k/dt2 ds + sum_k int E*_k A_k du_k' u_k' ds = F e_N . dr_N(l_N)
//! r_k(s) = sum_{j<k} (l_j + T_j) e_j + (s + u_k(s)) e_k
//! ```
//!
//! in the frequency domain at a frozen pose: a point `x e_j` carried by frame `j` accelerates
//! as `((i w)^2 - Omega_j^2) x e_j + (2 i w Omega_j + dOmega_j/dt) x n_j`. Point masses at the
//! links' tips (hubs, a payload: the `_carrying` functions' `masses`) add `m dr . d2r/dt2` there. Nothing of
//! the exact solver (its basis, its derived coefficients) is used.

#![allow(clippy::needless_range_loop, reason = "element loops index shape functions and DOFs together")]
#![allow(dead_code, reason = "each test or bench that includes the reference model uses part of it")]

use nalgebra::{DMatrix, DVector};
use transflex::Complex;

/// One link's parameters.
#[derive(Clone, Copy, Debug)]
pub struct LinkParams {
    pub e: f64,
    pub rho: f64,
    pub a: f64,
    pub l: f64,
    pub eta: f64,
}

/// 4-point Gauss-Legendre on [0, 1].
const GAUSS: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_87, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// Cubic Lagrange shape functions on [0, 1] (nodes 0, 1/3, 2/3, 1) and their derivatives.
fn shape(x: f64) -> ([f64; 4], [f64; 4]) {
    let nodes = [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0];
    let mut n = [0.0; 4];
    let mut dn = [0.0; 4];
    for a in 0..4 {
        let mut value = 1.0;
        let mut slope = 0.0;
        for b in 0..4 {
            if b == a {
                continue;
            }
            let denom = nodes[a] - nodes[b];
            let mut term = 1.0 / denom;
            for c in 0..4 {
                if c != a && c != b {
                    term *= (x - nodes[c]) / (nodes[a] - nodes[c]);
                }
            }
            slope += term;
            value *= (x - nodes[b]) / denom;
        }
        n[a] = value;
        dn[a] = slope;
    }
    (n, dn)
}

/// How link 1's base node is held: fixed, free along its guide, or by an axial spring (N/m);
/// `true` is a free base, `false` a fixed one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Support {
    Fixed,
    Free,
    Spring(f64),
}

impl From<bool> for Support {
    fn from(free: bool) -> Self {
        if free { Support::Free } else { Support::Fixed }
    }
}

/// The assembled FE system at `i w = iw` (any complex value): matrix, load vector per unit tip
/// force, the tip DOF of each link, and the projection of each tip on `e_N`.
struct Assembled {
    m: DMatrix<Complex<f64>>,
    rhs: DVector<Complex<f64>>,
    /// The rigid motion's inertial load: `-int rho A dr . d2r_rigid/dt2` with
    /// `r_rigid = sum_{j<k} l_j e_j + s e_k` (a unit vector `e_j` accelerating as
    /// `-Omega_j^2 e_j + dOmega_j/dt n_j`).
    rigid: DVector<f64>,
    tips: Vec<usize>,
    along_tip: Vec<f64>,
}

#[allow(clippy::too_many_arguments, reason = "the chain, its pose, the frequency and the mesh")]
fn assemble(
    links: &[LinkParams],
    masses: &[f64],
    base: impl Into<Support>,
    angles: &[f64],
    rates: &[f64],
    accelerations: &[f64],
    iw: Complex<f64>,
    elements: usize,
) -> Assembled {
    let n = links.len();
    let nodes = 3 * elements; // per link, node 0 (the base) excluded
    // DOF numbering: link k's nodes 1..=nodes at offset, plus link 1's base node if free.
    let base = base.into();
    let moves = base != Support::Fixed;
    let base_dof = if moves { Some(0) } else { None };
    let first = usize::from(moves);
    let dof = |k: usize, node: usize| -> Option<usize> {
        if node == 0 { if k == 0 { base_dof } else { None } } else { Some(first + k * nodes + node - 1) }
    };
    let size = first + n * nodes;
    let tip_dof = |k: usize| first + k * nodes + nodes - 1;

    let theta: Vec<f64> = (0..n).map(|k| angles[..=k].iter().sum()).collect();
    let omega: Vec<f64> = (0..n).map(|k| rates[..=k].iter().sum()).collect();
    let omega_dot: Vec<f64> = (0..n).map(|k| accelerations[..=k].iter().sum()).collect();
    let axis = |k: usize| [theta[k].cos(), theta[k].sin()];
    let normal = |k: usize| [-theta[k].sin(), theta[k].cos()];
    // Acceleration per unit axial displacement carried by frame k.
    let accel = |k: usize| -> [Complex<f64>; 2] {
        let along = iw * iw - omega[k] * omega[k];
        let across = iw * (2.0 * omega[k]) + omega_dot[k];
        let (e, nrm) = (axis(k), normal(k));
        [along * e[0] + across * nrm[0], along * e[1] + across * nrm[1]]
    };

    let mut m = DMatrix::<Complex<f64>>::zeros(size, size);
    let mut rhs = DVector::<Complex<f64>>::zeros(size);
    let mut rigid = DVector::<f64>::zeros(size);
    // The rigid acceleration of the unit vector of frame k.
    let rigid_accel = |k: usize| -> [f64; 2] {
        let (e, nrm) = (axis(k), normal(k));
        let (a, b) = (-omega[k] * omega[k], omega_dot[k]);
        [a * e[0] + b * nrm[0], a * e[1] + b * nrm[1]]
    };
    for (k, p) in links.iter().enumerate() {
        let h = p.l / elements as f64;
        let e_star = Complex::new(p.e, p.e * p.eta);
        for el in 0..elements {
            for &(x, weight) in &GAUSS {
                let (nv, dn) = shape(x);
                let ds = weight * h;
                // Virtual displacement and acceleration of the point, as (dof, vector) pairs.
                let mut virtual_: Vec<(usize, [f64; 2])> = (0..k).map(|j| (tip_dof(j), axis(j))).collect();
                let mut actual: Vec<(usize, [Complex<f64>; 2])> =
                    (0..k).map(|j| (tip_dof(j), accel(j))).collect();
                let e_k = axis(k);
                let a_k = accel(k);
                for a in 0..4 {
                    if let Some(d) = dof(k, 3 * el + a) {
                        virtual_.push((d, [nv[a] * e_k[0], nv[a] * e_k[1]]));
                        actual.push((d, [a_k[0] * nv[a], a_k[1] * nv[a]]));
                    }
                }
                for &(i, v) in &virtual_ {
                    for &(j, acc) in &actual {
                        m[(i, j)] += (acc[0] * v[0] + acc[1] * v[1]) * (p.rho * p.a * ds);
                    }
                }
                // The point's rigid acceleration: the inner links' lengths and its own position.
                let s = (el as f64 + x) * h;
                let mut a_rigid = [0.0; 2];
                for j in 0..=k {
                    let (length, r) = (if j < k { links[j].l } else { s }, rigid_accel(j));
                    a_rigid = [a_rigid[0] + length * r[0], a_rigid[1] + length * r[1]];
                }
                for &(i, v) in &virtual_ {
                    rigid[i] -= (a_rigid[0] * v[0] + a_rigid[1] * v[1]) * (p.rho * p.a * ds);
                }
                // Strain energy: E* A du' u'.
                for a in 0..4 {
                    for b in 0..4 {
                        if let (Some(i), Some(j)) = (dof(k, 3 * el + a), dof(k, 3 * el + b)) {
                            m[(i, j)] += e_star * (p.a * dn[a] * dn[b] / (h * h) * ds);
                        }
                    }
                }
            }
        }
    }
    // A point mass at the tip of link k moves with every tip up to its own, and rigidly with the
    // links' lengths: `m dr . d2r/dt2` with `r = sum_{j<=k} (l_j + T_j) e_j`.
    for (k, &mass) in masses.iter().enumerate().take(n) {
        if mass == 0.0 {
            continue;
        }
        let mut a_rigid = [0.0; 2];
        for j in 0..=k {
            let r = rigid_accel(j);
            a_rigid = [a_rigid[0] + links[j].l * r[0], a_rigid[1] + links[j].l * r[1]];
        }
        for i in 0..=k {
            let v = axis(i);
            for j in 0..=k {
                let acc = accel(j);
                m[(tip_dof(i), tip_dof(j))] += (acc[0] * v[0] + acc[1] * v[1]) * mass;
            }
            rigid[tip_dof(i)] -= (a_rigid[0] * v[0] + a_rigid[1] * v[1]) * mass;
        }
    }
    if let Support::Spring(k) = base {
        m[(0, 0)] += Complex::new(k, 0.0);
    }
    let e_n = axis(n - 1);
    let along_tip: Vec<f64> = (0..n).map(|j| e_n[0] * axis(j)[0] + e_n[1] * axis(j)[1]).collect();
    for j in 0..n {
        rhs[tip_dof(j)] += Complex::new(along_tip[j], 0.0);
    }
    Assembled { m, rhs, rigid, tips: (0..n).map(tip_dof).collect(), along_tip }
}

/// Tip displacement along `e_N` per unit axial tip force, and each link's tip value `T_k`.
pub fn receptance(
    links: &[LinkParams],
    base: impl Into<Support>,
    angles: &[f64],
    rates: &[f64],
    accelerations: &[f64],
    w: f64,
    elements: usize,
) -> (Complex<f64>, Vec<Complex<f64>>) {
    receptance_carrying(links, &[], base, angles, rates, accelerations, w, elements)
}

/// [`receptance`] of the chain carrying a point mass `masses[k]` at the tip of each link `k`
/// (hubs at the joints, a payload at the last tip; missing entries 0).
#[allow(clippy::too_many_arguments, reason = "the chain, its bodies, its pose, the frequency and the mesh")]
pub fn receptance_carrying(
    links: &[LinkParams],
    masses: &[f64],
    base: impl Into<Support>,
    angles: &[f64],
    rates: &[f64],
    accelerations: &[f64],
    w: f64,
    elements: usize,
) -> (Complex<f64>, Vec<Complex<f64>>) {
    let base: Support = base.into();
    let a = assemble(links, masses, base, angles, rates, accelerations, Complex::new(0.0, w), elements);
    let x = a.m.lu().solve(&a.rhs).expect("the FE system is regular away from resonances");
    let tips: Vec<Complex<f64>> = a.tips.iter().map(|&d| x[d]).collect();
    (tips.iter().zip(&a.along_tip).map(|(t, p)| t * *p).sum(), tips)
}

/// The undamped FE eigenvalues `lambda = i w` with `Im lambda > 0`, ascending: the system is
/// `K + lambda G + lambda^2 M`, read off samples at `lambda = 0, +-L` (`L` of the order of the
/// frequencies, so that `L^2 M` is not lost against `K`), solved as the companion eigenproblem
/// `[[0, I], [-M^-1 K, -M^-1 G]]` (in `mu = lambda / L`) by a complex Schur decomposition.
pub fn eigenvalues(
    links: &[LinkParams],
    base: impl Into<Support>,
    angles: &[f64],
    rates: &[f64],
    elements: usize,
) -> Vec<Complex<f64>> {
    eigenvalues_carrying(links, &[], base, angles, rates, elements)
}

/// [`eigenvalues`] of the chain carrying point masses at its links' tips ([`receptance_carrying`]).
pub fn eigenvalues_carrying(
    links: &[LinkParams],
    masses: &[f64],
    base: impl Into<Support>,
    angles: &[f64],
    rates: &[f64],
    elements: usize,
) -> Vec<Complex<f64>> {
    let base: Support = base.into();
    let undamped: Vec<LinkParams> = links.iter().map(|p| LinkParams { eta: 0.0, ..*p }).collect();
    let zeros = vec![0.0; links.len()];
    let at = |lambda: f64| {
        assemble(&undamped, masses, base, angles, rates, &zeros, Complex::new(lambda, 0.0), elements).m
    };
    const L: f64 = 1e4;
    let (k, plus, minus) = (at(0.0), at(L), at(-L));
    let g = (&plus - &minus) * Complex::new(0.5 / L, 0.0);
    let m = ((&plus + &minus) * Complex::new(0.5, 0.0) - &k) * Complex::new(1.0 / (L * L), 0.0);
    let n = k.nrows();
    // In mu = lambda / L the companion matrix is O(1) for the low modes: far better conditioned.
    let m_inv = (m * Complex::new(L * L, 0.0)).try_inverse().expect("the FE mass matrix is regular");
    let (mk, mg) = (&m_inv * &k, &m_inv * (g * Complex::new(L, 0.0)));
    let mut companion = DMatrix::<Complex<f64>>::zeros(2 * n, 2 * n);
    for i in 0..n {
        companion[(i, n + i)] = Complex::new(1.0, 0.0);
        for j in 0..n {
            companion[(n + i, j)] = -mk[(i, j)];
            companion[(n + i, n + j)] = -mg[(i, j)];
        }
    }
    let (_, t) = nalgebra::Schur::new(companion).unpack();
    let mut out: Vec<Complex<f64>> = (0..2 * n).map(|i| t[(i, i)] * L).filter(|l| l.im > 1e-6).collect();
    out.sort_by(|a, b| a.im.total_cmp(&b.im));
    out
}

/// How many eigenvalues of the FE static stiffness (the system at `w = 0`) at a frozen pose have
/// a negative real part: the statically diverging modes (a free base's drift among them while
/// it turns). Counted on the symmetric part, which in rigid rotation is the whole.
pub fn static_negative_eigenvalues(
    links: &[LinkParams],
    base: impl Into<Support>,
    angles: &[f64],
    rates: &[f64],
    elements: usize,
) -> usize {
    let base: Support = base.into();
    let zeros = vec![0.0; links.len()];
    let k = assemble(links, &[], base, angles, rates, &zeros, Complex::new(0.0, 0.0), elements).m;
    let real = DMatrix::<f64>::from_fn(k.nrows(), k.ncols(), |i, j| 0.5 * (k[(i, j)].re + k[(j, i)].re));
    real.symmetric_eigenvalues().iter().filter(|&&l| l < 0.0).count()
}

/// The undamped FE equations of motion `M x'' + G x' + K x = f` at the pose's instant (any
/// rates and accelerations), read off the system at `i w = 0, +-L`: the time domain's reference.
pub struct TimeDomain {
    pub k: DMatrix<f64>,
    pub g: DMatrix<f64>,
    pub m: DMatrix<f64>,
    /// The load per unit axial force at the last tip.
    pub load: DVector<f64>,
    /// The rigid motion's inertial load (centrifugal, Euler, the bases' accelerations).
    pub rigid: DVector<f64>,
    /// The tip DOF of each link and its projection on `e_N`.
    pub tips: Vec<usize>,
    pub along_tip: Vec<f64>,
}

pub fn time_domain(
    links: &[LinkParams],
    base: impl Into<Support>,
    angles: &[f64],
    rates: &[f64],
    accelerations: &[f64],
    elements: usize,
) -> TimeDomain {
    let base: Support = base.into();
    let undamped: Vec<LinkParams> = links.iter().map(|p| LinkParams { eta: 0.0, ..*p }).collect();
    let at = |iw: f64| {
        assemble(&undamped, &[], base, angles, rates, accelerations, Complex::new(iw, 0.0), elements)
    };
    const L: f64 = 1e4;
    let (zero, plus, minus) = (at(0.0), at(L), at(-L));
    let re = |m: &DMatrix<Complex<f64>>| m.map(|x| x.re);
    let (k, p, n) = (re(&zero.m), re(&plus.m), re(&minus.m));
    let g = (&p - &n) * (0.5 / L);
    let m = ((&p + &n) * 0.5 - &k) * (1.0 / (L * L));
    TimeDomain {
        k,
        g,
        m,
        load: zero.rhs.map(|x| x.re),
        rigid: zero.rigid,
        tips: zero.tips,
        along_tip: zero.along_tip,
    }
}

/// One trapezoidal (Newmark average-acceleration) step of `M x'' + G x' + K x = f` with the
/// matrices `s` of the step's end and the load `f` there: `(x, v, a)` advanced by `dt`.
pub fn trapezoidal_step(
    s: &TimeDomain,
    f: &DVector<f64>,
    dt: f64,
    (x, v, a): (&DVector<f64>, &DVector<f64>, &DVector<f64>),
) -> (DVector<f64>, DVector<f64>, DVector<f64>) {
    let xp = x + v * dt + a * (0.25 * dt * dt);
    let vp = v + a * (0.5 * dt);
    let lhs = &s.m + &s.g * (0.5 * dt) + &s.k * (0.25 * dt * dt);
    let rhs = f - &s.g * &vp - &s.k * &xp;
    let a = lhs.lu().solve(&rhs).expect("the step's matrix is regular");
    (xp + &a * (0.25 * dt * dt), vp + &a * (0.5 * dt), a)
}

/// The steady axial state of the chain turning rigidly at `rate` at the joint angles `angles`
/// (every link rigid in bending, the joints transmitting force: BENDING §3, stage 1), carrying
/// the point masses `masses` at its links' tips: the static solve `K u = f` of the system at
/// `w = 0` under the rigid motion's centrifugal load.
pub struct SteadyAxial {
    x: DVector<f64>,
    links: Vec<LinkParams>,
    elements: usize,
}

impl SteadyAxial {
    pub fn solve(links: &[LinkParams], masses: &[f64], angles: &[f64], rate: f64, elements: usize) -> Self {
        let n = links.len();
        let mut rates = vec![0.0; n];
        rates[0] = rate;
        let zeros = vec![0.0; n];
        let undamped: Vec<LinkParams> = links.iter().map(|p| LinkParams { eta: 0.0, ..*p }).collect();
        let a = assemble(
            &undamped,
            masses,
            Support::Fixed,
            angles,
            &rates,
            &zeros,
            Complex::new(0.0, 0.0),
            elements,
        );
        let k = a.m.map(|x| x.re);
        let x = k.lu().solve(&a.rigid).expect("a regular static stiffness below the critical speed");
        SteadyAxial { x, links: undamped, elements }
    }

    /// The axial force `E A u'(s)` of link `k` at `s`, N.
    pub fn force(&self, k: usize, s: f64) -> f64 {
        let p = &self.links[k];
        let h = p.l / self.elements as f64;
        let el = ((s / h).floor() as usize).min(self.elements - 1);
        let x = s / h - el as f64;
        let (_, dn) = shape(x);
        let nodes = 3 * self.elements;
        let value = |node: usize| if node == 0 { 0.0 } else { self.x[k * nodes + node - 1] };
        let slope: f64 = (0..4).map(|a| dn[a] * value(3 * el + a)).sum();
        p.e * p.a * slope / h
    }
}
