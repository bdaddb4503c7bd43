//! The coupled system at one frequency: its parts, the whole `3N x 3N` matrix (whose determinant
//! is the characteristic function), its reduction to the tip values (the counts and the
//! characteristic function from `N x N` work), and the forced response: the transfer solve of a
//! serial chain, or the whole system.

use super::*;

/// The assembled system at one `w` and the per-link quantities the fields are built from.
pub(super) struct System<const N: usize, const D: usize, T> {
    pub(super) m: [[Complex<T>; D]; D],
    pub(super) rhs: [Complex<T>; D],
    pub(super) z: [Complex<T>; N],
    pub(super) g: [[Complex<T>; N]; N],
    pub(super) tip: [(Complex<T>, Complex<T>); N],
    pub(super) d_tip: [Complex<T>; N],
    pub(super) int_d: [Complex<T>; N],
}

/// The per-link quantities of the system at one `w`: basis and particular solutions at the tips,
/// the loads and the force-balance coefficients (the latter divided by `E_j A_j`, a constant, so
/// that the determinant stays analytic in `w`), in the scalar `S` of `i w` (complex, or real on
/// the real axis of `i w` undamped).
pub(super) struct Parts<const N: usize, S> {
    pub(super) modulus: [S; N],
    pub(super) z: [S; N],
    pub(super) tip: [(S, S); N],
    pub(super) d_tip: [S; N],
    pub(super) ints: [(S, S, S); N],
    pub(super) g: [[S; N]; N],
    pub(super) beta: [[S; N]; N],
    pub(super) tau: [[S; N]; N],
}

/// Whether the coefficients have the serial chain's structure that [`parts`] and [`reduce`]
/// skip the zeros of: no base load from an outer or the own link, no own or inner link's
/// inertia in a force balance.
fn serial_structure<const N: usize, T: Real>(co: &Coefficients<N, T>) -> bool {
    (0..N).all(|k| {
        (0..N).all(|q| {
            (q < k || co.base_load[k][q] == [T::ZERO; 3])
                && (q > k || co.balance_integral[k][q] == [T::ZERO; 3])
        })
    })
}

/// The parts at (possibly complex) `w`; `damped` applies the loss factors.
pub(super) fn parts<const N: usize, T: Real, Ch: Coupled<N>>(
    co: &Coefficients<N, T>,
    w: Complex<T>,
    damped: bool,
) -> Parts<N, Complex<T>> {
    let iw = Complex::new(-w.im, w.re);
    let constants = Constants::<N, T>::of::<Ch>();
    let modulus: [Complex<T>; N] = core::array::from_fn(|k| {
        Complex::new(T::ONE, if damped { constants.loss_factor[k] } else { T::ZERO })
    });
    parts_at::<N, Complex<T>, Ch>(co, iw, modulus)
}

/// The parts at `i w` in the scalar `S`, each link's axial modulus `modulus` times its own
/// (`1 + i eta` damped, 1 undamped).
#[inline(always)]
pub(super) fn parts_at<const N: usize, S: Scalar, Ch: Coupled<N>>(
    co: &Coefficients<N, S::Real>,
    iw: S,
    modulus: [S; N],
) -> Parts<N, S> {
    let (zero, one) = (S::real(S::Real::ZERO), S::real(S::Real::ONE));
    let constants = Constants::<N, S::Real>::of::<Ch>();
    let l = constants.length;
    // `1 / (1 + i eta)`, exactly 1 for an undamped link (no division on the common path).
    let compliance: [S; N] = core::array::from_fn(|k| if modulus[k] == one { one } else { one / modulus[k] });
    let z: [S; N] = core::array::from_fn(|k| eval(&co.wave_number[k], iw) * compliance[k]);
    let tip: [(S, S); N] = core::array::from_fn(|k| S::basis(z[k], l[k], l[k]));
    let d_tip: [S; N] = core::array::from_fn(|k| particular(z[k], l[k], tip[k]).0);
    let ints = core::array::from_fn(|k| integrals(z[k], l[k], tip[k], d_tip[k]));
    debug_assert!(serial_structure(co), "a base load from an outer link, or an inner link's inertia");
    // The chain is serial: link k's base moves with the inner tips (q < k) only.
    let g = core::array::from_fn(|k| {
        core::array::from_fn(|q| if q < k { eval(&co.base_load[k][q], iw) * compliance[k] } else { zero })
    });
    let own_inverse: [S::Real; N] = core::array::from_fn(|k| S::Real::ONE / co.balance_own[k]);
    let scaled = |p: &[[Poly<S::Real>; N]; N], k: usize, q: usize| eval(&p[k][q], iw) * own_inverse[k];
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
pub(super) fn assemble<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    co: &Coefficients<N, T>,
    w: Complex<T>,
    damped: bool,
) -> System<N, D, T> {
    const { assert!(D == 3 * N, "the coupled system has 3 unknowns per link") };
    let p = parts::<N, T, Ch>(co, w, damped);
    let constants = Constants::<N, T>::of::<Ch>();
    let zero = Complex::new(T::ZERO, T::ZERO);
    let mut m = [[zero; D]; D];
    let mut rhs = [zero; D];
    let (a, b, t) = (0, N, 2 * N); // column offsets of a_k, b_k, T_k
    for k in 0..N {
        let l = constants.length[k];
        let (c, s) = p.tip[k];
        // Base: U(0) = a, U'(0) = b / l.
        let (b0, b1) = constants.base[k];
        m[k][a + k] = Complex::new(b0, T::ZERO);
        m[k][b + k] = Complex::new(b1, T::ZERO);
        // Tip value: T_k - a C(l) - b S(l) - D(l) sum_m g_km T_m = 0.
        let row = N + k;
        m[row][t + k] += Complex::new(T::ONE, T::ZERO);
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
        rhs[row] = Complex::new(co.balance_load[k] / co.balance_own[k], T::ZERO);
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
pub(super) struct Reduced<const N: usize, S: Scalar> {
    pub(super) matrix: [[S; N]; N],
    /// The least `|det(block_k)|` relative to the block's size.
    pub(super) conditioning: S::Real,
    /// `det [[b0, b1], [C, S]]` of each link, minus that of its block above (the links clamped at
    /// their tip values are singular at its zeros).
    pub(super) block_determinant: [S; N],
}

/// A link's block `[[b0, b1], [C(l), S(l)]]` (its base condition on `(U(0), U'(0))` and its tip
/// value), which `(alpha, beta) = (0, 1)` solves: its determinant `S b0 - C b1` and that relative
/// to the sizes of both rows (a product of row norms bounds the determinant; NaN stays NaN).
pub(super) fn link_block<S: Scalar>((c, s): (S, S), (b0, b1): (S::Real, S::Real)) -> (S, S::Real) {
    let det = s * b0 - c * b1;
    (det, det.magnitude() / ((b0.abs() + b1.abs()) * (c.magnitude() + s.magnitude())))
}

pub(super) fn reduce<const N: usize, S: Scalar, Ch: Coupled<N>>(p: &Parts<N, S>) -> Reduced<N, S> {
    // The links' lengths and base conditions read as constants (not through `Constants::of`,
    // whose whole table is built here otherwise).
    let length: [S::Real; N] = core::array::from_fn(|k| c(Ch::LINKS[k].length));
    let (zero, one) = (S::real(S::Real::ZERO), S::real(S::Real::ONE));
    let mut conditioning = S::Real::INFINITY;
    let mut block_determinant = [zero; N];
    // Per link: its own tip force per unit base solution (`own`), the integral's through the
    // basis (`through_integral`), and its row of `Y = (I - D G) T`, with `G` strictly lower
    // triangular (a link's base moves with the inner tips only): the products with its
    // structural zeros are left out. (Loops, not `array::from_fn`: its closures are not all
    // inlined here.)
    let mut own = [zero; N];
    let mut through_integral = [zero; N];
    let mut ay = [[zero; N]; N];
    for k in 0..N {
        let [b0, b1] = Ch::BASE[k];
        let (b0, b1) = (c::<S::Real>(b0), c::<S::Real>(b1) / length[k]);
        let (det, relative) = link_block(p.tip[k], (b0, b1));
        conditioning = conditioning.min(relative);
        block_determinant[k] = det;
        let inverse = one / det;
        let (alpha, beta) = (inverse * -b1, inverse * b0);
        let (l, (cos, sin)) = (length[k], p.tip[k]);
        own[k] = p.modulus[k] * (-(p.z[k] * sin) * l * alpha + cos * (S::Real::ONE / l) * beta);
        through_integral[k] = alpha * p.ints[k].0 + beta * p.ints[k].1;
        for r in 0..N {
            if r < k {
                ay[k][r] = -(p.d_tip[k] * p.g[k][r]);
            }
        }
        ay[k][k] = one;
    }
    let mut matrix = [[zero; N]; N];
    for k in 0..N {
        let tip_force = p.modulus[k] * p.tip[k].1 * length[k];
        for r in 0..N {
            let mut x = p.tau[k][r];
            if r <= k {
                x = x + own[k] * ay[k][r];
            }
            if r < k {
                x = x + tip_force * p.g[k][r];
            }
            // (Over every `q` with a test, not a filtered range: a loop over `N` unrolls.)
            for q in 0..N {
                if q > k && q >= r {
                    let mut y = through_integral[q] * ay[q][r];
                    if r < q {
                        y = y + p.ints[q].2 * p.g[q][r];
                    }
                    x = x + p.beta[k][q] * y;
                }
            }
            matrix[k][r] = x;
        }
    }
    Reduced { matrix, conditioning, block_determinant }
}

/// The solved fields `U_k(s) = a_k C(s) + b_k S(s) + G_k D(s)` and the tip values `T_k`.
pub(super) struct Fields<const N: usize, T> {
    pub(super) links: [LinkField<T>; N],
    pub(super) tips: [Complex<T>; N],
}

impl<const N: usize, T: Real> Fields<N, T> {
    pub(super) fn from_solution<const D: usize>(sys: &System<N, D, T>, x: &[Complex<T>; D]) -> Self {
        let tips: [Complex<T>; N] = core::array::from_fn(|k| x[2 * N + k]);
        let links = core::array::from_fn(|k| LinkField {
            z: sys.z[k],
            a: x[k],
            b: x[N + k],
            load: (0..N).fold(Complex::new(T::ZERO, T::ZERO), |acc, q| acc + sys.g[k][q] * tips[q]),
        });
        Fields { links, tips }
    }
}

/// The forced response at `w` (checked) by the whole `3N x 3N` system, of a stable pose.
fn forced<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    frozen: &Frozen<N, D, T, Ch>,
    w: T,
) -> Result<Fields<N, T>, Error> {
    let sys = assemble::<N, D, T, Ch>(&frozen.co, Complex::new(w, T::ZERO), true);
    for z in &sys.z {
        finite(z.re, OVERFLOW)?;
    }
    let x = solve(sys.m, sys.rhs).ok_or_else(|| Error::at_resonance(w))?;
    Ok(Fields::from_solution(&sys, &x))
}

/// The forced response at `w` (checked) of a serial chain by the transfer solve through its
/// joints, in `O(N)`: the stability test computes the derived coefficients only where the pose
/// is not clear of divergence. `Ok(None)` where the caller solves the whole system instead
/// (next to a link's clamped frequency, where the sweep would lose digits, or a wave number
/// beyond the range of `T`, which the whole system reports).
fn transferred<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    w: T,
) -> Result<Option<Transferred<N, T>>, Error> {
    // (A serial chain carries no payload: the macro's check refuses the transfer to one.)
    check_stable_at::<N, D, T, Ch>(pose, T::ZERO)?;
    let serial = Ch::serial(pose);
    match transfer_response::<N, T, Ch>(&serial, w) {
        Some(Some(fields)) => Ok(Some((fields, serial))),
        Some(None) => Err(Error::at_resonance(w)),
        None => Ok(None),
    }
}

/// The fields of a transfer solve and the serial factors it was made from.
type Transferred<const N: usize, T> = (Fields<N, T>, Serial<N, T>);

/// Tip displacement of the chain along `e_N`, base motion included, per unit harmonic axial tip
/// force at `w` (dynamic flexibility), m/N.
///
/// The routing is inlined so that one rod's closed form inlines into the caller
/// ([`rod::receptance`]); the chain's solve stays one call.
#[inline(always)]
pub fn receptance<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    w: T,
    payload: Payload<T>,
) -> Result<Complex<T>, Error> {
    if N > 1 && Ch::BENDS {
        // The along-along entry of the bending chain's receptance matrix.
        return Ok(receptance_matrix::<N, D, T, Ch>(pose, w, payload)?[0][0]);
    }
    match route::<N, T, Ch>(pose)? {
        Route::Rod => rod::receptance::<N, T, Ch::FirstLink>(pose, w, payload),
        Route::Chain => chain_receptance::<N, D, T, Ch>(pose, w, payload.mass),
    }
}

/// [`receptance`] of two links and more: the transfer solve of a serial chain, the whole system
/// next to a link's clamped frequency (or where the coefficients are not the serial products).
#[inline(never)]
fn chain_receptance<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    w: T,
    payload: T,
) -> Result<Complex<T>, Error> {
    let w = check_frequency(w)?;
    if Ch::SERIAL
        && let Some((f, serial)) = transferred::<N, D, T, Ch>(pose, w)?
    {
        return finite_response(carried_along(&serial, &f.tips, N));
    }
    whole_system_receptance::<N, D, T, Ch>(pose, w, payload)
}

/// [`receptance`] of a checked pose and frequency by the whole system.
fn whole_system_receptance<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    w: T,
    payload: T,
) -> Result<Complex<T>, Error> {
    let frozen = Frozen::<N, D, T, Ch>::at(pose, payload);
    frozen.check_stable()?;
    let f = forced::<N, D, T, Ch>(&frozen, w)?;
    finite_response(
        (0..N).fold(Complex::new(T::ZERO, T::ZERO), |acc, m| acc + f.tips[m] * frozen.co.tip_projection[m]),
    )
}

/// [`receptance`] from the whole `3N x 3N` system, without the transfer solve: the reference
/// that the tests and benchmarks hold it against.
#[cfg(feature = "reference")]
pub fn receptance_whole_system<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    w: T,
) -> Result<Complex<T>, Error> {
    match route::<N, T, Ch>(pose)? {
        Route::Rod => rod::receptance::<N, T, Ch::FirstLink>(pose, w, Payload::NONE),
        Route::Chain => whole_system_receptance::<N, D, T, Ch>(pose, check_frequency(w)?, T::ZERO),
    }
}

/// Displacement of a point along its link's own axis, base motion included, per unit harmonic
/// axial tip force at `w`, m/N.
pub fn point_receptance<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    w: T,
    at: Point,
    payload: Payload<T>,
) -> Result<Complex<T>, Error> {
    if N > 1 && Ch::BENDS {
        // The along-along entry of the bending chain's point receptance matrix.
        return Ok(point_receptance_matrix::<N, D, T, Ch>(pose, w, at, payload)?[0][0]);
    }
    if let Route::Rod = route::<N, T, Ch>(pose)? {
        at.check_in(Ch::CHAIN, &lengths::<N, T, Ch>())?;
        return rod::point_receptance::<N, T, Ch::FirstLink>(pose, w, at.s, payload);
    }
    let length = lengths::<N, T, Ch>();
    let (link, s) = at.check_in(Ch::CHAIN, &length)?;
    let w = check_frequency(w)?;
    let l = length[link];
    if Ch::SERIAL
        && let Some((f, serial)) = transferred::<N, D, T, Ch>(pose, w)?
    {
        return finite_response(f.links[link].value(l, s) + carried_along(&serial, &f.tips, link));
    }
    let frozen = Frozen::<N, D, T, Ch>::at(pose, payload.mass);
    frozen.check_stable()?;
    let f = forced::<N, D, T, Ch>(&frozen, w)?;
    let projection = &frozen.co.point_projection[link];
    let base = (0..N).fold(Complex::new(T::ZERO, T::ZERO), |acc, m| acc + f.tips[m] * projection[m]);
    finite_response(f.links[link].value(l, s) + base)
}

/// The determinant of the whole undamped system at complex `w`.
pub(super) fn determinant<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    co: &Coefficients<N, T>,
    w: Complex<T>,
) -> Complex<T> {
    let sys = assemble::<N, D, T, Ch>(co, w, false);
    linalg::determinant(sys.m)
}

/// `det` of the undamped system at `w = 0`, real.
pub(super) fn static_determinant<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    co: &Coefficients<N, T>,
) -> T {
    determinant::<N, D, T, Ch>(co, Complex::new(T::ZERO, T::ZERO)).re
}
