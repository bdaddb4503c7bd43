//! An independent discretisation of a bending link turning at a constant rate and clamped at its
//! base: cubic Hermite elements for both fields (`u, u', v, v'` at every node), assembled from
//! the kinetic and strain energies in the frame turning with the link,
//!
//! ```text
//! T = 1/2 int rho A [(u_t - Omega v)^2 + (v_t + Omega (s + u))^2] ds + 1/2 m_p |r_t(l)|^2 + 1/2 J_p v_t'(l)^2
//! V = 1/2 int [E A u'^2 + E I v''^2 + N0 v'^2] ds
//! ```
//!
//! with `N0(s) = E A u0'(s)` the closed-form steady axial force of the rotating rod (the tip
//! body's pull included). Lagrange's equations give `M q_tt + G q_t + (K - Omega^2 M) q = 0`, `G`
//! the skew Coriolis matrix; the natural frequencies are the imaginary parts of the eigenvalues of
//! its first-order form. Nothing of the runtime's series or its frame is used.

#![allow(clippy::needless_range_loop, reason = "element loops index shape functions and DOFs together")]
#![allow(dead_code, reason = "each test that includes the reference model uses part of it")]

use nalgebra::DMatrix;
use transflex::Complex;
use transflex_runtime::solvers::spectrum::bracketed_zero;

/// A bending link turning at `rate`, clamped at its base, with a tip body.
#[derive(Clone, Copy, Debug)]
pub struct RotatingBeam {
    pub ea: f64,
    pub ei: f64,
    pub rho_a: f64,
    pub l: f64,
    pub rate: f64,
    pub tip_mass: f64,
    pub tip_inertia: f64,
}

/// 5-point Gauss-Legendre on [0, 1]: exact for the mass matrices (degree 6) and, to far below the
/// discretisation error, for the smooth `N0`.
const GAUSS: [(f64, f64); 5] = [
    (0.046_910_077_030_668_0, 0.118_463_442_528_094_5),
    (0.230_765_344_947_158_5, 0.239_314_335_249_683_2),
    (0.5, 0.284_444_444_444_444_4),
    (0.769_234_655_052_841_5, 0.239_314_335_249_683_2),
    (0.953_089_922_969_332, 0.118_463_442_528_094_5),
];

/// The cubic Hermite functions on an element of length `h` at `x = s/h` in [0, 1], with their
/// first and second derivatives in `s`: coefficients of `(w(0), w'(0), w(h), w'(h))`.
fn hermite(x: f64, h: f64) -> [[f64; 4]; 3] {
    let (x2, x3) = (x * x, x * x * x);
    [
        [1.0 - 3.0 * x2 + 2.0 * x3, h * (x - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, h * (x3 - x2)],
        [(-6.0 * x + 6.0 * x2) / h, 1.0 - 4.0 * x + 3.0 * x2, (6.0 * x - 6.0 * x2) / h, 3.0 * x2 - 2.0 * x],
        [(-6.0 + 12.0 * x) / (h * h), (-4.0 + 6.0 * x) / h, (6.0 - 12.0 * x) / (h * h), (6.0 * x - 2.0) / h],
    ]
}

impl RotatingBeam {
    /// The steady axial force at `s`: `E A (A k cos(k s) - 1)` with
    /// `A k = 1 / (cos kl - mu sin(kl)/k)`, `mu = m_p Omega^2 / (E A)`.
    pub fn steady_force(&self, s: f64) -> f64 {
        let k = (self.rho_a / self.ea).sqrt() * self.rate.abs();
        if k == 0.0 {
            return 0.0;
        }
        let mu = self.tip_mass * self.rate * self.rate / self.ea;
        let ak = 1.0 / ((k * self.l).cos() - mu * (k * self.l).sin() / k);
        self.ea * (ak * (k * s).cos() - 1.0)
    }

    /// `(M, G, K)` on the free DOFs (`u, u', v, v'` of nodes 1..=n: the base's `u, v, v'` are
    /// clamped, its `u'` is free).
    fn matrices(&self, elements: usize) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let (m, g, k, free) = self.assembled(elements);
        let pick = |a: &DMatrix<f64>| DMatrix::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])]);
        (pick(&m), pick(&g), pick(&k))
    }

    /// The stiffness on every DOF, the clamped ones included, and the free DOFs.
    fn stiffness_and_free_dofs(&self, elements: usize) -> (DMatrix<f64>, Vec<usize>) {
        let (_, _, k, free) = self.assembled(elements);
        (k, free)
    }

    /// `(M, G, K)` on every DOF, and the free ones.
    fn assembled(&self, elements: usize) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, Vec<usize>) {
        self.assembled_with(elements, &|s| self.steady_force(s))
    }

    /// [`Self::assembled`] with the steady axial force `n0(s)` (a chain's, where the link is one).
    fn assembled_with(
        &self,
        elements: usize,
        n0: &dyn Fn(f64) -> f64,
    ) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, Vec<usize>) {
        let nodes = elements + 1;
        let dofs = 4 * nodes;
        let (mut m, mut g, mut k) =
            (DMatrix::zeros(dofs, dofs), DMatrix::zeros(dofs, dofs), DMatrix::zeros(dofs, dofs));
        let h = self.l / elements as f64;
        let omega = self.rate;
        for e in 0..elements {
            // Element DOFs: u at (4e, 4e+1, 4e+4, 4e+5), v at (4e+2, 4e+3, 4e+6, 4e+7).
            let ui = [4 * e, 4 * e + 1, 4 * e + 4, 4 * e + 5];
            let vi = [4 * e + 2, 4 * e + 3, 4 * e + 6, 4 * e + 7];
            for (x, weight) in GAUSS {
                let [n, dn, ddn] = hermite(x, h);
                let w = weight * h;
                let n0 = n0((e as f64 + x) * h);
                for a in 0..4 {
                    for b in 0..4 {
                        let mass = self.rho_a * n[a] * n[b] * w;
                        m[(ui[a], ui[b])] += mass;
                        m[(vi[a], vi[b])] += mass;
                        // Spin softening -Omega^2 rho A (u du + v dv).
                        k[(ui[a], ui[b])] += self.ea * dn[a] * dn[b] * w - omega * omega * mass;
                        k[(vi[a], vi[b])] +=
                            (self.ei * ddn[a] * ddn[b] + n0 * dn[a] * dn[b]) * w - omega * omega * mass;
                        // Coriolis: rho A (-2 Omega v_t) in the axial row, (2 Omega u_t) in the
                        // transverse one.
                        g[(ui[a], vi[b])] -= 2.0 * omega * mass;
                        g[(vi[a], ui[b])] += 2.0 * omega * mass;
                    }
                }
            }
        }
        // The tip body: mass on u and v, rotary inertia on v', its Coriolis and spin softening.
        let (tu, tv, ts) = (4 * elements, 4 * elements + 2, 4 * elements + 3);
        let mp = self.tip_mass;
        m[(tu, tu)] += mp;
        m[(tv, tv)] += mp;
        m[(ts, ts)] += self.tip_inertia;
        k[(tu, tu)] -= omega * omega * mp;
        k[(tv, tv)] -= omega * omega * mp;
        g[(tu, tv)] -= 2.0 * omega * mp;
        g[(tv, tu)] += 2.0 * omega * mp;
        // Clamp the base's u, v, v' (rows and columns 0, 2, 3).
        let free: Vec<usize> = (0..dofs).filter(|d| ![0, 2, 3].contains(d)).collect();
        (m, g, k, free)
    }

    /// The natural frequencies below `up_to`, ascending, with `elements` elements.
    ///
    /// In first-order form `B z_t = A z` with `z = (q, q_t)`, `B = diag(K, M)` and the skew
    /// `A = [[0, K], [-K, -G]]`; with `B = L L^T` (below the critical speed `K` is positive),
    /// `y = L^T z` obeys `y_t = S y` with `S = L^-1 A L^-T` skew, whose eigenvalues `+-i w` make
    /// the frequencies the singular values of `S`, each twice. (The eigenvalues of the
    /// unsymmetric first-order form would lose six digits to the range between the axial
    /// elements' stiffness and the bending modes' inertia.)
    pub fn frequencies(&self, elements: usize, up_to: f64) -> Vec<f64> {
        let (m, g, k) = self.matrices(elements);
        let n = m.nrows();
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        let mut b = DMatrix::zeros(2 * n, 2 * n);
        for i in 0..n {
            for j in 0..n {
                a[(i, n + j)] = k[(i, j)];
                a[(n + i, j)] = -k[(i, j)];
                a[(n + i, n + j)] = -g[(i, j)];
                b[(i, j)] = k[(i, j)];
                b[(n + i, n + j)] = m[(i, j)];
            }
        }
        let l = b.cholesky().expect("a positive stiffness: below the critical speed").l();
        let l_inv = l.try_inverse().expect("a regular factor");
        let s = &l_inv * a * l_inv.transpose();
        let mut singular: Vec<f64> = s.singular_values().iter().copied().collect();
        singular.sort_by(f64::total_cmp);
        // Each frequency twice (`+i w` and `-i w`), to about 1e-9: where the chain is near a
        // neutral mode (a tip body's pull against its spin softening leaves the in-plane
        // rotation about the base to `E I` alone) `K` is far from well conditioned, and its
        // factor's rounding reaches 1e-5. So each is refined to a zero of the determinant of
        // the real symmetric `K - w^2 M + w G'` (with `v = i v'` the Hermitian
        // `K - w^2 M + i w G` made real: `G'` has the blocks `-G_uv` and `-G_uv^T`), which
        // changes sign there.
        let guesses: Vec<f64> =
            singular.chunks(2).map(|pair| 0.5 * (pair[0] + pair[1])).filter(|w| *w < up_to).collect();
        let symmetric = |w: f64| Self::dynamic_stiffness(&m, &g, &k, w);
        // The determinant's sign and the logarithm of its size, from one LU factorisation.
        let log_det = |w: f64| {
            let lu = symmetric(w).lu();
            let u = lu.u();
            let sign: f64 = lu.p().determinant();
            (0..n).fold((sign, 0.0), |(s, log), i| (s * u[(i, i)].signum(), log + u[(i, i)].abs().ln()))
        };
        guesses
            .into_iter()
            .map(|guess| {
                let reference = log_det(guess).1;
                let f = |w: f64| {
                    let (sign, log) = log_det(w);
                    sign * (log - reference).exp()
                };
                let width = [1e-7, 1e-6, 1e-5, 1e-4, 1e-3]
                    .into_iter()
                    .find(|r| f(guess * (1.0 - r)).signum() != f(guess * (1.0 + r)).signum())
                    .expect("a sign change of the determinant beside each singular value");
                let (lo, hi) = (guess * (1.0 - width), guess * (1.0 + width));
                // Settled at 1e-10 of the frequency: the determinant's rounding is about that.
                bracketed_zero(&f, (lo, f(lo)), (hi, f(hi)), None, 1e4 * guess)
                    .expect("a zero in the bracket")
            })
            .collect()
    }
}

impl RotatingBeam {
    /// The real symmetric `K - w^2 M + w G'` on the free DOFs (`v = i v'` on the transverse
    /// ones, which makes the Hermitian `K - w^2 M + i w G` real).
    fn dynamic_stiffness(m: &DMatrix<f64>, g: &DMatrix<f64>, k: &DMatrix<f64>, w: f64) -> DMatrix<f64> {
        let n = m.nrows();
        // The free DOFs are the base's `u'` and then `u, u', v, v'` of every node past it.
        let transverse: Vec<bool> = (0..n).map(|i| i >= 1 && matches!((i - 1) % 4, 2 | 3)).collect();
        DMatrix::from_fn(n, n, |i, j| {
            let coriolis = match (transverse[i], transverse[j]) {
                (false, true) => -w * g[(i, j)],
                (true, false) => w * g[(i, j)],
                _ => 0.0,
            };
            k[(i, j)] - w * w * m[(i, j)] + coriolis
        })
    }

    /// The mode at the natural frequency `w` (one of [`Self::frequencies`]'): `U` and `W` (`v =
    /// i W`) at the nodes, base to tip, normalised to `U(l)^2 + W(l)^2 = 1` with the larger
    /// positive, and `[axial, bending]` shares of its kinetic energy (the mass matrix's quadratic
    /// form on the axial and on the transverse DOFs): the null vector of the dynamic stiffness,
    /// by inverse iteration.
    pub fn mode(&self, elements: usize, w: f64) -> (Vec<[f64; 2]>, [f64; 2]) {
        let (m, g, k) = self.matrices(elements);
        // Inverse iteration: at a frequency to rounding, two solves leave the null vector.
        let lu = Self::dynamic_stiffness(&m, &g, &k, w).lu();
        let mut q = nalgebra::DVector::from_element(m.nrows(), 1.0);
        for _ in 0..3 {
            q = lu.solve(&q).expect("a factor of the dynamic stiffness near, not at, its zero");
            q /= q.norm();
        }
        let q: Vec<f64> = q.iter().copied().collect();
        // Free DOF 0 is the base's u'; node j >= 1 has u, u', v, v' at 4 j - 3 ..= 4 j.
        let nodal = |j: usize| if j == 0 { [0.0, 0.0] } else { [q[4 * j - 3], q[4 * j - 1]] };
        let [u, v] = nodal(elements);
        let larger = if u.abs() >= v.abs() { u } else { v };
        let scale = larger.signum() / u.hypot(v);
        let shape = (0..=elements).map(|j| nodal(j).map(|x| x * scale)).collect();
        let transverse: Vec<bool> = (0..q.len()).map(|i| i >= 1 && matches!((i - 1) % 4, 2 | 3)).collect();
        let mut energy = [0.0; 2];
        for i in 0..q.len() {
            for j in 0..q.len() {
                if transverse[i] == transverse[j] {
                    energy[usize::from(transverse[i])] += q[i] * m[(i, j)] * q[j];
                }
            }
        }
        let total = energy[0] + energy[1];
        (shape, [energy[0] / total, energy[1] / total])
    }

    /// The tip's displacement along and across the link per unit harmonic tip force along and
    /// across it at `w`, `[[along/along, along/across], [across/along, across/across]]`: the
    /// solve of `(K - w^2 M + i w G) q = F` (loss factor `eta` on the stiffness of the elastic
    /// energies: `E* = E (1 + i eta)`).
    pub fn receptance(&self, elements: usize, w: f64, eta: f64) -> [[Complex<f64>; 2]; 2] {
        self.point_receptance(elements, w, eta, elements)
    }

    /// [`Self::receptance`]'s displacements at node `node` (at `node l / elements`, 1 to
    /// `elements`) instead of the tip: the point receptance matrix there.
    #[allow(dead_code, reason = "each test binary uses some of the model")]
    pub fn point_receptance(&self, elements: usize, w: f64, eta: f64, node: usize) -> [[Complex<f64>; 2]; 2] {
        let elastic = RotatingBeam { rate: 0.0, ..*self };
        // The elastic stiffness alone (EA, EI) is what the loss factor scales; the geometric and
        // spin-softening parts are the rotation's.
        let (_, _, k_elastic) =
            RotatingBeam { rate: 0.0, tip_mass: 0.0, tip_inertia: 0.0, ..elastic }.matrices(elements);
        let (m, g, k) = self.matrices(elements);
        let n = m.nrows();
        let a = DMatrix::from_fn(n, n, |i, j| {
            Complex::new(k[(i, j)] - w * w * m[(i, j)], eta * k_elastic[(i, j)] + w * g[(i, j)])
        });
        let lu = a.lu();
        // Node k's u and v are the free DOFs 4 k - 3 and 4 k - 1 (the tip's at k = elements).
        let (tu, tv) = (4 * elements - 3, 4 * elements - 1);
        let (pu, pv) = (4 * node - 3, 4 * node - 1);
        let mut out = [[Complex::new(0.0, 0.0); 2]; 2];
        for (column, dof) in [tu, tv].into_iter().enumerate() {
            let mut f = nalgebra::DVector::from_element(n, Complex::new(0.0, 0.0));
            f[dof] = Complex::new(1.0, 0.0);
            let x = lu.solve(&f).expect("off resonance");
            out[0][column] = x[pu];
            out[1][column] = x[pv];
        }
        out
    }
}

impl RotatingBeam {
    /// The joint transmissibility at `w`: the tip's displacement along and across the link per
    /// unit harmonic slope of its clamp (the joint's angle), `[along, across]`, m/rad: the
    /// harmonic solve `(K (1 + i eta) - w^2 M + i w G) q = 0` on the free DOFs with the base's
    /// `v'` held at 1 (its column moved to the right side), the loss factor on the elastic
    /// stiffness alone.
    pub fn transmissibility(&self, elements: usize, w: f64, eta: f64) -> [Complex<f64>; 2] {
        let elastic = RotatingBeam { rate: 0.0, tip_mass: 0.0, tip_inertia: 0.0, ..*self };
        let (_, _, k_elastic, _) = elastic.assembled(elements);
        let (m, g, k, free) = self.assembled(elements);
        let dynamic = |i: usize, j: usize| {
            Complex::new(k[(i, j)] - w * w * m[(i, j)], eta * k_elastic[(i, j)] + w * g[(i, j)])
        };
        let n = free.len();
        let a = DMatrix::from_fn(n, n, |i, j| dynamic(free[i], free[j]));
        // The base's v' is DOF 3.
        let f = nalgebra::DVector::from_fn(n, |i, _| -dynamic(free[i], 3));
        let x = a.lu().solve(&f).expect("off resonance");
        // The tip's u and v are the free DOFs 4 n - 3 and 4 n - 1 of n elements.
        [x[4 * elements - 3], x[4 * elements - 1]]
    }

    /// The static bending under the angular acceleration `acceleration` (BENDING §3, stage 2):
    /// `K q = f` with the consistent load of `-rho A acceleration s`, the tip body's force
    /// `-m_p acceleration l` on its `v` and moment `-J_p acceleration` on its `v'`.
    /// `[v(l), v'(l), root moment, root force across]`, the last two what the link exerts on its
    /// base: the negatives of the clamp's reactions `K_full q - f` on `v'` and `v`.
    pub fn static_bending(&self, elements: usize, acceleration: f64) -> [f64; 4] {
        let (k_full, free) = self.stiffness_and_free_dofs(elements);
        let h = self.l / elements as f64;
        let mut f = nalgebra::DVector::zeros(k_full.nrows());
        for e in 0..elements {
            let vi = [4 * e + 2, 4 * e + 3, 4 * e + 6, 4 * e + 7];
            for (x, weight) in GAUSS {
                let [n, _, _] = hermite(x, h);
                let s = (e as f64 + x) * h;
                for a in 0..4 {
                    f[vi[a]] += -self.rho_a * acceleration * s * n[a] * weight * h;
                }
            }
        }
        let (tv, ts) = (4 * elements + 2, 4 * elements + 3);
        f[tv] += -self.tip_mass * acceleration * self.l;
        f[ts] += -self.tip_inertia * acceleration;
        let k = DMatrix::from_fn(free.len(), free.len(), |i, j| k_full[(free[i], free[j])]);
        let rhs = nalgebra::DVector::from_fn(free.len(), |i, _| f[free[i]]);
        let solved = k.lu().solve(&rhs).expect("a regular static stiffness");
        let mut q = nalgebra::DVector::zeros(k_full.nrows());
        for (i, d) in free.iter().enumerate() {
            q[*d] = solved[i];
        }
        let reaction = &k_full * &q - &f;
        [q[tv], q[ts], -reaction[3], -reaction[2]]
    }
}

/// A chain of bending links turning rigidly at one rate about its fixed base: each link the
/// [`RotatingBeam`] it is in its own frame (its tip body the hub there, the last the payload), in
/// the frame of its rigid motion (`u, v` the displacement from where the rigid motion puts the
/// point, which holds the inner links' tips' displacements and slopes), with the steady axial
/// force `N0` of the chain (its closure per link). Link `k`'s base node is not free: its `u, v`
/// are the tip's of link `k - 1` turned by `-phi_k` (the joint angle between their frames) and
/// its `v'` is the tip's (the motor holds the angle), its `u'` its own; the first link's base is
/// clamped. The links' matrices, assembled through that map, are the chain's `M q_tt + G q_t +
/// K q = F`. Nothing of the runtime's series, joints or count is used.
pub struct BeamChain<'a> {
    pub links: Vec<RotatingBeam>,
    /// `phi_k`, rad (the first unused: the chain turns rigidly).
    pub angles: Vec<f64>,
    /// `N0_k(s)`, N.
    pub tension: &'a dyn Fn(usize, f64) -> f64,
}

impl BeamChain<'_> {
    /// `(M, G, K, K_elastic)` on the chain's DOFs, the last the stiffness of `E A` and `E I`
    /// alone (what a loss factor scales), and the DOFs of the last tip's `u` and `v`.
    fn matrices(&self, elements: usize) -> ([DMatrix<f64>; 4], [usize; 2]) {
        self.matrices_jumping(elements, None)
    }

    /// [`Self::matrices`] with, where `jump` names a joint, one more DOF after the others: the
    /// joint's angle, a jump of the slope from the link before to the link after it (the base's
    /// slope itself for joint 0).
    fn matrices_jumping(&self, elements: usize, jump: Option<usize>) -> ([DMatrix<f64>; 4], [usize; 2]) {
        let local = 4 * (elements + 1);
        let (map, global, tip) = self.dof_map(elements, jump);
        let mut matrices = [(); 4].map(|_| DMatrix::<f64>::zeros(global, global));
        for (k, link) in self.links.iter().enumerate() {
            let tension = |s: f64| (self.tension)(k, s);
            let (m, g, stiffness, _) = link.assembled_with(elements, &tension);
            let elastic = RotatingBeam { rate: 0.0, tip_mass: 0.0, tip_inertia: 0.0, ..*link }
                .assembled_with(elements, &|_| 0.0)
                .2;
            let maps = &map[k];
            for (matrix, part) in matrices.iter_mut().zip([&m, &g, &stiffness, &elastic]) {
                for i in 0..local {
                    for j in 0..local {
                        let value = part[(i, j)];
                        if value == 0.0 {
                            continue;
                        }
                        for &(gi, ci) in &maps[i] {
                            for &(gj, cj) in &maps[j] {
                                matrix[(gi, gj)] += ci * value * cj;
                            }
                        }
                    }
                }
            }
        }
        (matrices, tip)
    }

    /// Each link's local DOFs (`u, u', v, v'` of its nodes `0..=elements`) as combinations of the
    /// chain's (`(global DOF, coefficient)` pairs), how many the chain has (one more, the joint's
    /// angle, where `jump` names a joint), and the last tip's `u` and `v`.
    #[allow(clippy::type_complexity, reason = "a map of lists of pairs, read where it is built")]
    fn dof_map(
        &self,
        elements: usize,
        jump: Option<usize>,
    ) -> (Vec<Vec<Vec<(usize, f64)>>>, usize, [usize; 2]) {
        let n = self.links.len();
        let local = 4 * (elements + 1);
        // Each link's own DOFs: its base's u', then u, u', v, v' of its nodes 1..=elements.
        let own = 1 + 4 * elements;
        let angle = n * own;
        let global = angle + usize::from(jump.is_some());
        let own_dof = |k: usize, node: usize, c: usize| -> usize {
            if node == 0 { k * own } else { k * own + 1 + 4 * (node - 1) + c }
        };
        // Each local DOF as a combination of the chain's: `(global DOF, coefficient)` pairs.
        let map = |k: usize, node: usize, c: usize| -> Vec<(usize, f64)> {
            if node > 0 || c == 1 {
                return vec![(own_dof(k, node, c), 1.0)];
            }
            let jumped = if jump == Some(k) && c == 3 { vec![(angle, 1.0)] } else { Vec::new() };
            if k == 0 {
                return jumped;
            }
            // u, v, v' of the base node of link k from the tip of link k - 1.
            let (sin, cos) = self.angles[k].sin_cos();
            let (pu, pv, ps) =
                (own_dof(k - 1, elements, 0), own_dof(k - 1, elements, 2), own_dof(k - 1, elements, 3));
            match c {
                0 => vec![(pu, cos), (pv, sin)],
                2 => vec![(pu, -sin), (pv, cos)],
                _ => [vec![(ps, 1.0)], jumped].concat(),
            }
        };
        let maps = (0..n).map(|k| (0..local).map(|d| map(k, d / 4, d % 4)).collect()).collect();
        (maps, global, [own_dof(n - 1, elements, 0), own_dof(n - 1, elements, 2)])
    }

    /// The static bending turning at the constant rate of the links (BENDING §3, stage 2, in the
    /// frame of each link's rigid motion): `K q = f` with `K` the stiffness less the spin softening,
    /// the geometric stiffness of the steady axial force included, and `f` the consistent load of
    /// the rigid motion's centrifugal force `rho A Omega^2 P(s)` on every link (`P` the point's
    /// rigid position in its link's frame) and `m Omega^2 P` on the hubs and the payload. Per link,
    /// `[v, v']` at its nodes `0..=elements` taken from its joint's tangent (the displacement less
    /// the base's and its turn): the link's own bending.
    pub fn static_bending(&self, elements: usize) -> Vec<Vec<[f64; 2]>> {
        let ([_, _, k, _], _) = self.matrices(elements);
        let (map, global, _) = self.dof_map(elements, None);
        let mut f = nalgebra::DVector::<f64>::zeros(global);
        let mut base = [0.0, 0.0];
        for (link, (beam, maps)) in self.links.iter().zip(&map).enumerate() {
            if link > 0 {
                // The base point of this link in its own frame: the tip before, turned by -phi.
                let before = &self.links[link - 1];
                let (x, y) = (base[0] + before.l, base[1]);
                let (sin, cos) = self.angles[link].sin_cos();
                base = [cos * x + sin * y, -sin * x + cos * y];
            }
            let h = beam.l / elements as f64;
            let omega2 = beam.rate * beam.rate;
            let mut local = vec![0.0; 4 * (elements + 1)];
            for e in 0..elements {
                for (x, weight) in GAUSS {
                    let [n, _, _] = hermite(x, h);
                    let s = (e as f64 + x) * h;
                    for a in 0..4 {
                        let dof = 4 * e + [0, 1, 4, 5][a];
                        local[dof] += beam.rho_a * omega2 * (base[0] + s) * n[a] * weight * h;
                        local[dof + 2] += beam.rho_a * omega2 * base[1] * n[a] * weight * h;
                    }
                }
            }
            let tip = 4 * elements;
            local[tip] += beam.tip_mass * omega2 * (base[0] + beam.l);
            local[tip + 2] += beam.tip_mass * omega2 * base[1];
            for (d, value) in local.iter().enumerate() {
                for &(g, c) in &maps[d] {
                    f[g] += c * value;
                }
            }
        }
        let q = k.lu().solve(&f).expect("a regular static stiffness below the critical speed");
        let value = |k: usize, d: usize| map[k][d].iter().map(|&(g, c)| c * q[g]).sum::<f64>();
        (0..self.links.len())
            .map(|k| {
                let h = self.links[k].l / elements as f64;
                let (v0, slope0) = (value(k, 2), value(k, 3));
                (0..=elements)
                    .map(|node| {
                        let s = node as f64 * h;
                        [value(k, 4 * node + 2) - v0 - slope0 * s, value(k, 4 * node + 3) - slope0]
                    })
                    .collect()
            })
            .collect()
    }

    /// The last tip's displacement along and across the last link per unit harmonic angle of
    /// joint `joint` (0 the base's) at `w`, `[along, across]`: the harmonic solve with the joint's
    /// angle held at 1 (its column moved to the right side), the loss factor `eta` on the elastic
    /// stiffness.
    pub fn transmissibility(&self, elements: usize, w: f64, eta: f64, joint: usize) -> [Complex<f64>; 2] {
        let ([m, g, k, elastic], tip) = self.matrices_jumping(elements, Some(joint));
        let n = m.nrows() - 1;
        let dynamic = |i: usize, j: usize| {
            Complex::new(k[(i, j)] - w * w * m[(i, j)], eta * elastic[(i, j)] + w * g[(i, j)])
        };
        let a = DMatrix::from_fn(n, n, dynamic);
        let f = nalgebra::DVector::from_fn(n, |i, _| -dynamic(i, n));
        let x = a.lu().solve(&f).expect("off resonance");
        [x[tip[0]], x[tip[1]]]
    }

    /// `[axial, bending]` shares of the kinetic energy of the free vibration at the natural
    /// frequency `w` (one of [`AssembledChain::frequencies_near`]'): each link's mass matrix on
    /// its axial and on its transverse DOFs (its tip body's mass with `u` and `v`, its rotary
    /// inertia with `v'`), the vibration's local DOFs taken through the joints' map.
    pub fn energy_shares(&self, elements: usize, w: f64) -> [f64; 2] {
        let q = self.assembled(elements).null_vector(w);
        let (map, _, _) = self.dof_map(elements, None);
        let mut energy = [0.0; 2];
        for (k, link) in self.links.iter().enumerate() {
            let tension = |s: f64| (self.tension)(k, s);
            let (m, _, _, _) = link.assembled_with(elements, &tension);
            let local: Vec<Complex<f64>> = map[k]
                .iter()
                .map(|pairs| pairs.iter().map(|&(g, c)| q[g] * c).sum::<Complex<f64>>())
                .collect();
            for i in 0..local.len() {
                for j in 0..local.len() {
                    let (across_i, across_j) = (i % 4 >= 2, j % 4 >= 2);
                    if across_i == across_j && m[(i, j)] != 0.0 {
                        energy[usize::from(across_i)] += (local[i].conj() * local[j]).re * m[(i, j)];
                    }
                }
            }
        }
        let total = energy[0] + energy[1];
        [energy[0] / total, energy[1] / total]
    }

    /// The chain's matrices with `elements` per link.
    pub fn assembled(&self, elements: usize) -> AssembledChain {
        let (matrices, tip) = self.matrices(elements);
        AssembledChain { matrices, tip, shape: [self.links.len(), elements] }
    }
}

/// A [`BeamChain`]'s `(M, G, K, K_elastic)` and the DOFs of its last tip's `u` and `v`.
pub struct AssembledChain {
    matrices: [DMatrix<f64>; 4],
    tip: [usize; 2],
    /// Links and elements per link.
    shape: [usize; 2],
}

impl AssembledChain {
    /// How many eigenvalues of the static stiffness `K` (spin softening and geometric stiffness
    /// included) are negative: the statically diverging modes of the turning chain.
    pub fn static_negatives(&self) -> usize {
        let [_, _, k, _] = &self.matrices;
        let symmetric = (k + k.transpose()) * 0.5;
        symmetric.symmetric_eigenvalues().iter().filter(|&&l| l < 0.0).count()
    }

    /// The last tip's displacement along and across the last link per unit harmonic force along
    /// and across it at `w`, laid out as [`RotatingBeam::receptance`]'s, the loss factor `eta` on
    /// the elastic stiffness.
    pub fn receptance(&self, w: f64, eta: f64) -> [[Complex<f64>; 2]; 2] {
        self.point_receptance(w, eta, self.shape[0] - 1, self.shape[1])
    }

    /// [`Self::receptance`]'s displacements at node `node` (1 to `elements`) of link `link`
    /// instead of the last tip: the point receptance matrix there.
    pub fn point_receptance(&self, w: f64, eta: f64, link: usize, node: usize) -> [[Complex<f64>; 2]; 2] {
        let [m, g, k, elastic] = &self.matrices;
        let tip = self.tip;
        let at = link * (1 + 4 * self.shape[1]) + 1 + 4 * (node - 1);
        let point = [at, at + 2];
        let n = m.nrows();
        // Scaled symmetrically by the stiffness's diagonal: the axial and the bending DOFs' sizes
        // differ by orders of magnitude, which an unscaled elimination loses digits to.
        let scale: Vec<f64> = (0..n).map(|i| 1.0 / k[(i, i)].abs().sqrt()).collect();
        let a = DMatrix::from_fn(n, n, |i, j| {
            Complex::new(k[(i, j)] - w * w * m[(i, j)], eta * elastic[(i, j)] + w * g[(i, j)])
                * (scale[i] * scale[j])
        });
        let lu = a.lu();
        let mut out = [[Complex::new(0.0, 0.0); 2]; 2];
        for (column, &dof) in tip.iter().enumerate() {
            let mut f = nalgebra::DVector::from_element(n, Complex::new(0.0, 0.0));
            f[dof] = Complex::new(scale[dof], 0.0);
            let x = lu.solve(&f).expect("off resonance");
            out[0][column] = x[point[0]] * scale[point[0]];
            out[1][column] = x[point[1]] * scale[point[1]];
        }
        out
    }

    /// The free vibration at the natural frequency `w` (one of [`Self::frequencies_near`]'):
    /// `[u, v]` at nodes 1 to `elements` of every link, in its frame, normalised to a unit
    /// displacement of the last tip with the larger of its two components real and positive.
    /// The null vector of the dynamic stiffness, by inverse iteration.
    pub fn mode(&self, w: f64) -> Vec<Vec<[Complex<f64>; 2]>> {
        let q = self.null_vector(w);
        let [u, v] = [q[self.tip[0]], q[self.tip[1]]];
        let larger = if u.norm() >= v.norm() { u } else { v };
        let phase = larger.conj() / (larger.norm() * (u.norm_sqr() + v.norm_sqr()).sqrt());
        let [links, elements] = self.shape;
        let own = 1 + 4 * elements;
        (0..links)
            .map(|k| {
                (1..=elements)
                    .map(|node| {
                        let at = k * own + 1 + 4 * (node - 1);
                        [q[at] * phase, q[at + 2] * phase]
                    })
                    .collect()
            })
            .collect()
    }

    /// The null vector of the dynamic stiffness at the natural frequency `w`, of unit norm: by
    /// inverse iteration.
    fn null_vector(&self, w: f64) -> nalgebra::DVector<Complex<f64>> {
        let lu = Self::dynamic(&self.matrices, w).lu();
        let n = self.matrices[0].nrows();
        let mut q = nalgebra::DVector::from_element(n, Complex::new(1.0, 0.0));
        for _ in 0..3 {
            q = lu.solve(&q).expect("a factor of the dynamic stiffness near, not at, its zero");
            q /= Complex::new(q.norm(), 0.0);
        }
        q
    }

    /// The largest `|i - j|` of an entry of the matrices: the DOFs are numbered link by link and
    /// node by node, so that they are banded (a joint couples the DOFs on either side of it).
    fn bandwidth(&self) -> usize {
        let m = &self.matrices;
        let n = m[0].nrows();
        let mut band = 0;
        for i in 0..n {
            for j in 0..n {
                if m.iter().any(|a| a[(i, j)] != 0.0) {
                    band = band.max(i.abs_diff(j));
                }
            }
        }
        band
    }

    /// The Hermitian dynamic stiffness `K - w^2 M + i w G` at the real `w`.
    fn dynamic(matrices: &[DMatrix<f64>; 4], w: f64) -> DMatrix<Complex<f64>> {
        let [m, g, k, _] = matrices;
        DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| {
            Complex::new(k[(i, j)] - w * w * m[(i, j)], w * g[(i, j)])
        })
    }

    /// How many natural frequencies lie below `w`: the negative eigenvalues of the Hermitian
    /// dynamic stiffness at `w` (each falls with `w` and passes zero at a natural frequency of the
    /// conservative gyroscopic system, `K` positive).
    pub fn count_below(&self, w: f64) -> usize {
        let d = Self::dynamic(&self.matrices, w);
        let hermitian = (&d + d.adjoint()) * Complex::new(0.5, 0.0);
        hermitian.symmetric_eigenvalues().iter().filter(|&&l| l < 0.0).count()
    }

    /// The natural frequency of the finite elements next to each of `near`: a zero of the real
    /// determinant of the Hermitian dynamic stiffness bracketed within 1 % of it (its sign from
    /// the phases of the LU pivots, its size from their logarithms).
    pub fn frequencies_near(&self, near: &[f64]) -> Vec<f64> {
        let band = self.bandwidth();
        let log_det = |w: f64| banded_log_determinant(Self::dynamic(&self.matrices, w), band);
        near.iter()
            .map(|&guess| {
                let reference = log_det(guess).1;
                let f = |w: f64| {
                    let (sign, log) = log_det(w);
                    sign * (log - reference).exp()
                };
                let width = [1e-5, 1e-4, 1e-3, 1e-2]
                    .into_iter()
                    .find(|r| f(guess * (1.0 - r)).signum() != f(guess * (1.0 + r)).signum())
                    .expect("a sign change of the determinant within 1 % of each frequency");
                let (lo, hi) = (guess * (1.0 - width), guess * (1.0 + width));
                // Settled to about 1e-10 of the frequency, far below the discretisation's error.
                bracketed_zero(&f, (lo, f(lo)), (hi, f(hi)), None, 1e4 * guess)
                    .expect("a zero in the bracket")
            })
            .collect()
    }
}

/// The sign and the logarithm of the modulus of the determinant of `a`, real (`a` Hermitian),
/// by Gaussian elimination with partial pivoting inside its band of half-width `band` (the
/// pivoting widens the upper band to `2 band`): `O(n band^2)` where a dense LU is `O(n^3)`.
fn banded_log_determinant(mut a: DMatrix<Complex<f64>>, band: usize) -> (f64, f64) {
    let n = a.nrows();
    let mut phase = Complex::new(1.0, 0.0);
    let mut log = 0.0;
    for j in 0..n {
        let last = (j + band).min(n - 1);
        let pivot_row =
            (j..=last).max_by(|&p, &q| a[(p, j)].norm().total_cmp(&a[(q, j)].norm())).expect("rows");
        if pivot_row != j {
            a.swap_rows(pivot_row, j);
            phase = -phase;
        }
        let pivot = a[(j, j)];
        phase *= pivot / pivot.norm();
        log += pivot.norm().ln();
        let right = (j + 2 * band).min(n - 1);
        for i in j + 1..=last {
            let factor = a[(i, j)] / pivot;
            if factor == Complex::new(0.0, 0.0) {
                continue;
            }
            for k in j..=right {
                let t = a[(j, k)];
                a[(i, k)] -= factor * t;
            }
        }
    }
    (phase.re.signum(), log)
}
