//! The discretised equations of motion at one instant, assembled from the chain's derived
//! coefficients at that instant's pose, and the trapezoidal (Newmark average-acceleration) step.

#![allow(clippy::needless_range_loop, reason = "assembly and elimination index rows and columns together")]

use super::basis::{Family, LinkBasis};
use super::{Damping, DampingCoefficients, Start, State};
use crate::derived::{Coefficients, Coupled};
use crate::solvers::rod::End;
use crate::{Error, Pose, Real};

/// The `N M` unknowns, per link and trial function.
pub(crate) type Vector<const N: usize, const M: usize, T> = [[T; M]; N];
/// A matrix on [`Vector`]s: `matrix[k][i][q][j]`, row `(k, i)`, column `(q, j)`.
type Matrix<const N: usize, const M: usize, T> = [[Vector<N, M, T>; M]; N];

/// The equations `M q'' + C q' + K q = f` at one pose and load, entry by entry.
///
/// Row `(k, i)` is link `k`'s field equation `U'' + z_k U = G_k + h0_k + h1_k s` tested with
/// `phi_ki` and multiplied by `-E_k A_k`, its tip force `E_k A_k U_k'(l_k)` taken from the force
/// balance at the tip. Every derived coefficient is a polynomial `c0 + c1 (i w) + c2 (i w)^2`
/// whose powers of `i w` are time derivatives: `c0` goes to `K`, `c1` to `C`, `c2` to `M`.
struct Operator<'a, const N: usize, const M: usize, T> {
    basis: &'a [LinkBasis<M, T>; N],
    co: &'a Coefficients<N, T>,
    damping: DampingCoefficients<T>,
    /// The links' declared loss factors (for [`Damping::declared_loss_factors_at`]).
    loss_factor: [T; N],
}

impl<'a, const N: usize, const M: usize, T: Real> Operator<'a, N, M, T> {
    /// The equations of the chain `Ch` with the coefficients `co` of one pose.
    fn of<Ch: Coupled<N>>(
        basis: &'a [LinkBasis<M, T>; N],
        co: &'a Coefficients<N, T>,
        damping: DampingCoefficients<T>,
    ) -> Self {
        Operator { basis, co, damping, loss_factor: Ch::LINKS.map(|l| T::from_f64(l.loss_factor)) }
    }

    /// The coefficients `[K, C, M]` of unknown `(q, j)` in row `(k, i)`.
    fn entry(&self, k: usize, i: usize, q: usize, j: usize) -> [T; 3] {
        let co = self.co;
        let (bk, bq) = (&self.basis[k], &self.basis[q]);
        let ea = co.balance_own[k];
        let mut e = [T::ZERO; 3];
        for (d, e) in e.iter_mut().enumerate() {
            // The tip values' part of the force at tip k (every link's).
            let mut x = co.balance_tip[k][q][d] * bk.tip[i] * bq.tip[j];
            if q < k {
                // The uniform load of link k's base acceleration, from the inner tips.
                x += ea * co.base_load[k][q][d] * bk.integral[i] * bq.tip[j];
            } else if q > k {
                // The inertia of the outer links at tip k.
                x += co.balance_integral[k][q][d] * bk.tip[i] * bq.integral[j];
            } else {
                x -= ea * co.wave_number[k][d] * bk.mass[i][j];
            }
            *e = x;
        }
        if q == k {
            let elastic = ea * bk.stiffness[i][j];
            let own_mass = -(ea * co.wave_number[k][2]) * bk.mass[i][j];
            e[0] += elastic;
            e[1] = e[1]
                + self.damping.mass * own_mass
                + self.damping.stiffness_of(self.loss_factor[k]) * elastic;
        }
        e
    }

    /// The axial force at every tip `k` along `e_k`: the outer links' rigid-motion inertia, and
    /// the tip forces (`forces[j]` along `e_j` at the tip of link `j`, pushing tip `k <= j` by
    /// its component along `e_k`).
    fn tip_loads(&self, forces: &[T; N]) -> [T; N] {
        let mut at_tip = self.co.static_balance;
        for ((j, &f), towards) in forces.iter().enumerate().zip(&self.co.point_projection) {
            for ((k, load), &along) in at_tip.iter_mut().enumerate().zip(towards) {
                if k == j {
                    *load += f;
                } else if k < j {
                    *load += f * along;
                }
            }
        }
        at_tip
    }

    /// `f` in row `(k, i)`, given the [`Operator::tip_loads`]: the tip's load and the link's own
    /// static load.
    fn load(&self, k: usize, i: usize, tip_loads: &[T; N]) -> T {
        let co = self.co;
        let b = &self.basis[k];
        b.tip[i] * tip_loads[k]
            - co.balance_own[k] * (co.static_uniform[k] * b.integral[i] + co.static_linear[k] * b.moment[i])
    }

    /// `S = w0 K + w1 C + w2 M` and `f - K q - C v`.
    fn combined(
        &self,
        weights: [T; 3],
        q: &Vector<N, M, T>,
        v: &Vector<N, M, T>,
        forces: &[T; N],
    ) -> (Matrix<N, M, T>, Vector<N, M, T>) {
        let mut s = [[[[T::ZERO; M]; N]; M]; N];
        let mut r = [[T::ZERO; M]; N];
        let tip_loads = self.tip_loads(forces);
        for k in 0..N {
            for i in 0..M {
                let mut rhs = self.load(k, i, &tip_loads);
                for q_ in 0..N {
                    for j in 0..M {
                        let e = self.entry(k, i, q_, j);
                        s[k][i][q_][j] = weights[0] * e[0] + weights[1] * e[1] + weights[2] * e[2];
                        rhs = rhs - e[0] * q[q_][j] - e[1] * v[q_][j];
                    }
                }
                r[k][i] = rhs;
            }
        }
        (s, r)
    }
}

/// `|x|`.
fn abs<T: Real>(x: T) -> T {
    if x < T::ZERO { -x } else { x }
}

/// Solves `s x = r` by Gaussian elimination with partial pivoting (rows scaled to their largest
/// entry first); `None` if a pivot vanishes against its row. Unknowns and rows are ordered link
/// by link, `(k, i)` before `(k, i + 1)`; every index is a loop variable over `0..N` or `0..M`,
/// so that no bounds check is left in the compiled loops. (The solvers' own elimination,
/// `linalg`, takes a flat `D x D` matrix; here `D = N M` cannot be a const generic.)
fn solve<const N: usize, const M: usize, T: Real>(
    mut s: Matrix<N, M, T>,
    mut r: Vector<N, M, T>,
) -> Option<Vector<N, M, T>> {
    for k in 0..N {
        for i in 0..M {
            let scale = s[k][i].iter().flatten().fold(T::ZERO, |m, &x| if abs(x) > m { abs(x) } else { m });
            if !scale.is_finite() || scale <= T::ZERO {
                return None;
            }
            let inverse = T::one() / scale;
            s[k][i] = s[k][i].map(|link| link.map(|x| x * inverse));
            r[k][i] *= inverse;
        }
    }
    // A pivot at rounding level against its (unit) row: the step's matrix is singular.
    let tiny = T::STEP_SINGULAR;
    for pk in 0..N {
        for pi in 0..M {
            // The largest entry of column (pk, pi) on or below the diagonal.
            let mut best = (pk, pi);
            let mut size = abs(s[pk][pi][pk][pi]);
            for k in pk..N {
                for i in 0..M {
                    if (k, i) > (pk, pi) && abs(s[k][i][pk][pi]) > size {
                        (best, size) = ((k, i), abs(s[k][i][pk][pi]));
                    }
                }
            }
            if !size.is_finite() || size <= tiny {
                return None;
            }
            for k in pk..N {
                for i in 0..M {
                    if (k, i) == best && best != (pk, pi) {
                        (s[k][i], s[pk][pi]) = (s[pk][pi], s[k][i]);
                        (r[k][i], r[pk][pi]) = (r[pk][pi], r[k][i]);
                    }
                }
            }
            let pivot_row = s[pk][pi];
            let p = pivot_row[pk][pi];
            for k in pk..N {
                for i in 0..M {
                    if (k, i) <= (pk, pi) {
                        continue;
                    }
                    let factor = s[k][i][pk][pi] / p;
                    if factor == T::ZERO {
                        continue;
                    }
                    for (row, pivot) in s[k][i].iter_mut().flatten().zip(pivot_row.iter().flatten()) {
                        *row -= factor * *pivot;
                    }
                    r[k][i] -= factor * r[pk][pi];
                }
            }
        }
    }
    let mut x = [[T::ZERO; M]; N];
    for k in (0..N).rev() {
        for i in (0..M).rev() {
            let mut sum = r[k][i];
            for q in k..N {
                for j in 0..M {
                    if (q, j) > (k, i) {
                        sum -= s[k][i][q][j] * x[q][j];
                    }
                }
            }
            x[k][i] = sum / s[k][i][k][i];
        }
    }
    Some(x)
}

/// The refusal of a step whose coefficients or state would overflow the scalar.
fn overflow() -> Error {
    Error::NonFinite {
        what: "the step (its rates, accelerations or loads so large that the state overflows)",
    }
}

/// Whether every entry of the vectors is finite.
fn all_finite<const N: usize, const M: usize, const K: usize, T: Real>(
    vectors: [&Vector<N, M, T>; K],
) -> bool {
    vectors.iter().all(|v| v.iter().flatten().all(|x| x.is_finite()))
}

/// `Err(NonFinite)` unless every load is finite.
fn check_forces<const N: usize, T: Real>(forces: &[T; N]) -> Result<(), Error> {
    for &f in forces {
        crate::error::finite(f, "forces")?;
    }
    Ok(())
}

/// The elastic state at `t = 0`, its acceleration from the equations of motion, the chain
/// carrying a payload of mass `payload` (checked).
pub(crate) fn start<const N: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    start: Start<N, M, T>,
    damping: Damping<T>,
    payload: T,
) -> Result<State<N, M, T>, Error> {
    pose.check()?;
    let damping = damping.resolve()?;
    if M == 0 {
        return Err(Error::NoTrialFunctions);
    }
    const {
        assert!(
            N * M <= super::MAX_UNKNOWNS,
            "at most transflex::MAX_UNKNOWNS unknowns (links times trial functions) in a simulation"
        )
    };
    let basis: [LinkBasis<M, T>; N] = core::array::from_fn(|k| {
        // The derived base functional: `U(0) = 0`, `U'(0) = 0` or a spring.
        let length = T::from_f64(Ch::LINKS[k].length);
        match End::base(Ch::BASE[k][0], Ch::BASE[k][1]) {
            End::Pinned => LinkBasis::new(Family::Pinned, length),
            End::Free => LinkBasis::new(Family::Sliding, length),
            End::Spring(sigma) => LinkBasis::new(Family::Spring, length).held_by_spring(T::from_f64(sigma)),
        }
    });
    let co = Ch::coefficients(pose, payload);
    let op = Operator::of::<Ch>(&basis, &co, damping);
    let zero = [[T::ZERO; M]; N];
    let forces = [T::ZERO; N];
    let (q, v) = match start {
        Start::AtRest => (zero, zero),
        Start::Steady => {
            // The chain's `steady_state` has ruled out a pose past a critical speed and a free base
            // in motion (`Simulation::new`).
            let (k, f) = op.combined([T::one(), T::ZERO, T::ZERO], &zero, &zero, &forces);
            // No load, no deformation (also where a free base at rest makes `K` singular).
            if f.iter().flatten().all(|x| *x == T::ZERO) {
                (zero, zero)
            } else {
                (solve(k, f).ok_or(Error::SingularStep { t: 0.0 })?, zero)
            }
        }
        Start::State { displacement, velocity } => {
            for x in displacement.iter().chain(&velocity).flatten() {
                crate::error::finite(*x, "start state")?;
            }
            (displacement, velocity)
        }
    };
    let (m, r) = op.combined([T::ZERO, T::ZERO, T::one()], &q, &v, &forces);
    let a = solve(m, r).ok_or(Error::SingularStep { t: 0.0 })?;
    if !co.is_finite() || !all_finite([&q, &v, &a]) {
        return Err(overflow());
    }
    Ok(State {
        time: 0.0,
        pose: *pose,
        forces,
        q,
        v,
        a,
        damping,
        basis,
        lengths: Ch::LINKS.map(|l| T::from_f64(l.length)),
        payload,
        co,
    })
}

/// New tip forces at the state's instant (a step in the load): the acceleration follows from the
/// equations of motion.
pub(crate) fn apply<const N: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    state: &mut State<N, M, T>,
    forces: &[T; N],
) -> Result<(), Error> {
    check_forces(forces)?;
    let op = Operator::of::<Ch>(&state.basis, &state.co, state.damping);
    let (m, r) = op.combined([T::ZERO, T::ZERO, T::one()], &state.q, &state.v, forces);
    let a = solve(m, r).ok_or(Error::SingularStep { t: state.time })?;
    if !all_finite([&a]) {
        return Err(overflow());
    }
    state.a = a;
    state.forces = *forces;
    Ok(())
}

/// One trapezoidal step to `t + dt`, at which the joints are at `pose` and the tip forces are
/// `forces`:
///
/// ```text
/// q+ = q + dt v + dt^2/4 (a + a+),   v+ = v + dt/2 (a + a+),
/// (M + dt/2 C + dt^2/4 K)(t+) a+ = f(t+) - C(t+)(v + dt/2 a) - K(t+)(q + dt v + dt^2/4 a)
/// ```
pub(crate) fn step<const N: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    state: &mut State<N, M, T>,
    dt: T,
    pose: &Pose<N, T>,
    forces: &[T; N],
) -> Result<(), Error> {
    if !dt.is_finite() || dt <= T::ZERO {
        return Err(Error::TimeStep { dt: dt.to_f64() });
    }
    pose.check()?;
    check_forces(forces)?;
    let half = T::from_f64(0.5) * dt;
    let quarter = T::from_f64(0.25) * dt * dt;
    let predicted_q: Vector<N, M, T> = core::array::from_fn(|k| {
        core::array::from_fn(|j| state.q[k][j] + dt * state.v[k][j] + quarter * state.a[k][j])
    });
    let predicted_v: Vector<N, M, T> =
        core::array::from_fn(|k| core::array::from_fn(|j| state.v[k][j] + half * state.a[k][j]));
    let co = Ch::coefficients(pose, state.payload);
    let op = Operator::of::<Ch>(&state.basis, &co, state.damping);
    let (s, r) = op.combined([quarter, half, T::one()], &predicted_q, &predicted_v, forces);
    let time = state.time + dt.to_f64();
    // Coefficients that overflow make the matrix's rows non-finite, which the solve refuses.
    let a = solve(s, r)
        .ok_or_else(|| if co.is_finite() { Error::SingularStep { t: time } } else { overflow() })?;
    let q: Vector<N, M, T> =
        core::array::from_fn(|k| core::array::from_fn(|j| predicted_q[k][j] + quarter * a[k][j]));
    let v: Vector<N, M, T> =
        core::array::from_fn(|k| core::array::from_fn(|j| predicted_v[k][j] + half * a[k][j]));
    // A refused step leaves the state as it was.
    if !all_finite([&q, &v, &a]) {
        return Err(overflow());
    }
    state.q = q;
    state.v = v;
    state.a = a;
    state.time = time;
    state.pose = *pose;
    state.forces = *forces;
    state.co = co;
    Ok(())
}

/// `v.M v / 2 + q.K q / 2 - f.q` at the state's pose and loads: with constant coefficients,
/// symmetric `M` and `K` and a skew `C` (a chain turning rigidly at a constant rate, undamped,
/// under constant loads) its time derivative `-v.C v` vanishes: the energy integral of the
/// rotating frame (`T2 - T0 + V`, the Jacobi integral, relative to the undeformed chain).
pub(crate) fn energy_integral<const N: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    state: &State<N, M, T>,
) -> T {
    let op = Operator::of::<Ch>(&state.basis, &state.co, DampingCoefficients::NONE);
    let half = T::from_f64(0.5);
    let mut sum = T::ZERO;
    let tip_loads = op.tip_loads(&state.forces);
    for k in 0..N {
        for i in 0..M {
            sum -= op.load(k, i, &tip_loads) * state.q[k][i];
            for q in 0..N {
                for j in 0..M {
                    let e = op.entry(k, i, q, j);
                    sum +=
                        half * (state.v[k][i] * e[2] * state.v[q][j] + state.q[k][i] * e[0] * state.q[q][j]);
                }
            }
        }
    }
    sum
}

/// Every link's root force from its equilibrium rather than its slope: the force at the tip from
/// the force balance, less the link's distributed loads and inertia integrated along it,
///
/// ```text
/// N_k(0) = N_k(l) - E_k A_k int (G_k + h0_k + h1_k s - z_k(d/dt) U_k) ds
/// N_k(l) = tip load_k - sum_{q>k} beta_kq(d/dt) int U_q - sum_m tau_km(d/dt) T_m
/// ```
///
/// with `U`, `U'` and `U''` from the state's coordinates, rates and accelerations: it converges
/// as the displacements do (the slope `U'(0)` of the trial functions converges slowly).
pub(crate) fn root_forces<const N: usize, const M: usize, T: Real, Ch: Coupled<N>>(
    state: &State<N, M, T>,
) -> [T; N] {
    let co = &state.co;
    let op = Operator::of::<Ch>(&state.basis, co, DampingCoefficients::NONE);
    let tip_loads = op.tip_loads(&state.forces);
    let derivatives = [&state.q, &state.v, &state.a];
    // int U_k^(d) ds and T_k^(d), d = 0, 1, 2.
    let integral: [[T; 3]; N] = core::array::from_fn(|k| {
        derivatives.map(|x| (0..M).fold(T::ZERO, |acc, j| acc + state.basis[k].integral[j] * x[k][j]))
    });
    let tip: [[T; 3]; N] = core::array::from_fn(|k| {
        derivatives.map(|x| (0..M).fold(T::ZERO, |acc, j| acc + state.basis[k].tip[j] * x[k][j]))
    });
    core::array::from_fn(|k| {
        let l = state.lengths[k];
        let mut at_tip = tip_loads[k];
        let mut along = co.static_uniform[k] * l + co.static_linear[k] * l * l * T::from_f64(0.5);
        for d in 0..3 {
            along -= co.wave_number[k][d] * integral[k][d];
            for q in 0..N {
                at_tip -= co.balance_tip[k][q][d] * tip[q][d];
                if q > k {
                    at_tip -= co.balance_integral[k][q][d] * integral[q][d];
                } else if q < k {
                    along += co.base_load[k][q][d] * tip[q][d] * l;
                }
            }
        }
        at_tip - co.balance_own[k] * along
    })
}
