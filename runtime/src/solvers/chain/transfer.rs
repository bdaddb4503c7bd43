//! The serial chain in `O(N)`: a transfer solve through the joints, for the forced response and
//! for the static characteristic function that the stability test counts the zeros of.
//!
//! Every coupling of the chain passes through its joints as a vector in the plane: the base of
//! link `k` accelerates with `P_k = sum_{m<k} a_m T_m` (the inner tips carried along), and the
//! joint at the tip of link `j` carries the outer links' inertia `Phi_j` (both per unit
//! frequency-domain amplitude, [`crate::derived::Serial`]). Link `k`'s field, given its tip value
//! `T_k` and its uniform load `G_k = g_k . P_k` (`g_k = e_k / c_k^2`, over the complex modulus),
//! is `U_k = (T_k - G_k D(l)) (alpha C + beta S) + G_k D` with its base condition in
//! `(alpha, beta)`, so that
//!
//! ```text
//! U_k'(l) = p_k T_k + q_k G_k        int U_k = r_k T_k + t_k G_k
//! ```
//!
//! One sweep from the tip inward writes the outer chain's inertia as an impedance on the base's
//! acceleration, `Phi_{k-1} = Z_k P_k + phi_k` (a complex `2 x 2` matrix and vector; `Z_N = 0`):
//! the force balance at tip `k`, `E*_k A_k U_k'(l) + e_k . Phi_k = (e_k . e_N) F` with
//! `Phi_k = Z_{k+1} (P_k + a_k T_k) + phi_{k+1}`, gives `T_k = h_k . P_k + tau_k`, and
//!
//! ```text
//! Phi_{k-1} = Phi_k + rho_k A_k (a_k int U_k + l_k P_k)
//! ```
//!
//! is linear in `P_k` again. The base of the chain does not accelerate (`P_1 = 0`), and one sweep
//! outward gives every `T_k`, `P_k` and field. The cost is a fixed number of operations per link.
//! The whole system's determinant is `prod_k (-det block_k) d_k / (E_k A_k)` with the pivots
//! `d_k` of the inward sweep: the reduced system's determinant, its unknowns eliminated from the
//! tip (equal to the reduced system's characteristic function to rounding).

use super::*;

type Vector<T> = [Complex<T>; 2];
type Matrix<T> = [[Complex<T>; 2]; 2];

#[inline]
fn dot<T: Real>(a: &Vector<T>, b: &Vector<T>) -> Complex<T> {
    a[0] * b[0] + a[1] * b[1]
}

#[inline]
fn real<T: Real>(a: &[T; 2]) -> Vector<T> {
    [Complex::new(a[0], T::ZERO), Complex::new(a[1], T::ZERO)]
}

/// `m v`.
#[inline]
fn apply<T: Real>(m: &Matrix<T>, v: &Vector<T>) -> Vector<T> {
    [m[0][0] * v[0] + m[0][1] * v[1], m[1][0] * v[0] + m[1][1] * v[1]]
}

/// `m^T v`.
#[inline]
fn apply_transposed<T: Real>(m: &Matrix<T>, v: &Vector<T>) -> Vector<T> {
    [m[0][0] * v[0] + m[1][0] * v[1], m[0][1] * v[0] + m[1][1] * v[1]]
}

/// One link's part of the transfer solve at one `w`.
#[derive(Clone, Copy)]
struct Link<T> {
    z: Complex<T>,
    /// `(alpha, beta)`: the basis coefficients per unit `Y = T - G D(l)`.
    basis: (Complex<T>, Complex<T>),
    d_tip: Complex<T>,
    /// `g_k`: `G_k = g_k . P_k`.
    load: Vector<T>,
    motion: Vector<T>,
    /// `T_k = h_k . P_k + tau_k`.
    h: Vector<T>,
    tau: Complex<T>,
    /// How much of its terms the pivot lost to cancellation.
    cancelled: T,
}

/// One link's own part at its wave number: the basis coefficients `(alpha, beta)` per unit
/// `Y = T - G D(l)`, `D(l)`, and `U'(l)`, `int U` per unit `T` and `G`.
struct Own<S> {
    basis: (S, S),
    d_tip: S,
    /// `(p, q)`: `U'(l) = p T + q G`.
    slope: (S, S),
    /// `(r, t)`: `int U = r T + t G`.
    integral: (S, S),
    /// The determinant of the link's block, `S(l) b0 - C(l) b1`.
    block: S,
}

impl<T: Real> Own<T> {
    fn complex(self) -> Own<Complex<T>> {
        let c = |x: T| Complex::new(x, T::ZERO);
        Own {
            basis: (c(self.basis.0), c(self.basis.1)),
            d_tip: c(self.d_tip),
            slope: (c(self.slope.0), c(self.slope.1)),
            integral: (c(self.integral.0), c(self.integral.1)),
            block: c(self.block),
        }
    }
}

/// [`Own`] for the base condition `b0 U(0) + b1 U'(0) = 0`; `None` where the link's block is
/// near singular (next to its clamped frequency).
fn own_part<S: Scalar>(z: S, l: S::Real, (b0, b1): (S::Real, S::Real)) -> Option<Own<S>> {
    let tip = S::basis(z, l, l);
    let (cl, sl) = tip;
    let d_tip = particular(z, l, tip).0;
    let (int_c, int_s, int_d) = integrals(z, l, tip, d_tip);
    let (det, conditioning) = link_block(tip, (b0, b1));
    if conditioning.is_nan() || conditioning <= S::Real::REDUCED_CONDITIONING {
        return None;
    }
    let inverse = S::real(S::Real::ONE) / det;
    let (alpha, beta) = (inverse * -b1, inverse * b0);
    let slope = -(z * sl) * l * alpha + cl * (S::Real::ONE / l) * beta;
    let integral = alpha * int_c + beta * int_s;
    Some(Own {
        basis: (alpha, beta),
        d_tip,
        slope: (slope, sl * l - slope * d_tip),
        integral: (integral, int_d - integral * d_tip),
        block: det,
    })
}

/// One link's state at the frequency (or static scaling) the sweep runs at: its wave number,
/// its points' acceleration per unit displacement, its complex modulus and `1 / modulus`.
struct LinkAt<T> {
    z: Complex<T>,
    motion: Vector<T>,
    modulus: Complex<T>,
    compliance: Complex<T>,
}

/// Why a sweep stopped.
enum Stop {
    /// A link's own block near singular or a wave number not finite: the whole system decides.
    Whole,
    /// A pivot lost to cancellation: a resonance.
    Resonance,
}

/// The inward sweep: each link's part of the solve and the characteristic function
/// `prod_k (-det block_k) d_k / (E_k A_k)`, the whole system's determinant. `resonance` stops at
/// a pivot lost to cancellation (a forced response there is unbounded); the characteristic
/// function goes on through it.
fn sweep<const N: usize, T: Real, Ch: Coupled<N>>(
    serial: &Serial<N, T>,
    at: impl Fn(usize) -> LinkAt<T>,
    resonance: bool,
) -> Result<([Link<T>; N], Complex<T>), Stop> {
    let zero = Complex::new(T::ZERO, T::ZERO);
    let one = Complex::new(T::ONE, T::ZERO);
    let last = real(serial.axis.get(N.wrapping_sub(1)).ok_or(Stop::Whole)?);
    let mut links = [Link {
        z: zero,
        basis: (zero, zero),
        d_tip: zero,
        load: [zero; 2],
        motion: [zero; 2],
        h: [zero; 2],
        tau: zero,
        cancelled: T::ONE,
    }; N];
    let mut determinant = one;
    let constants = Constants::<N, T>::of::<Ch>();
    // Inward: the outer chain's impedance `Z` and inertia `phi` at the base of link k.
    let (mut impedance, mut inertia): (Matrix<T>, Vector<T>) = ([[zero; 2]; 2], [zero; 2]);
    for k in (0..N).rev() {
        let l = constants.length[k];
        let LinkAt { z, motion, modulus, compliance } = at(k);
        if !z.re.is_finite() {
            return Err(Stop::Whole);
        }
        // T arithmetic where the link is undamped at a real frequency.
        let base = constants.base[k];
        let own =
            if z.im == T::ZERO { own_part(z.re, l, base).map(Own::complex) } else { own_part(z, l, base) };
        let Own { basis: (alpha, beta), d_tip, slope: (p, q), integral: (r, t), block } =
            own.ok_or(Stop::Whole)?;
        let axis = real(&serial.axis[k]);
        let speed = constants.wave_speed[k];
        let slowness = T::ONE / (speed * speed);
        let load = [compliance * (axis[0] * slowness), compliance * (axis[1] * slowness)];
        let ea = constants.axial_stiffness[k];
        let rho_a = ea * slowness;
        // The force balance at tip k: d T_k = (e_k . e_N) - e_k . phi - (E* A q g + Z^T e_k) . P_k.
        // (The last link carries no outer chain: Z = 0, phi = 0.)
        let outer = k + 1 < N;
        let carried = if outer { apply(&impedance, &motion) } else { [zero; 2] };
        let stiffness_part = modulus * ea * p;
        let carried_part = if outer { dot(&axis, &carried) } else { zero };
        let pivot = stiffness_part + carried_part;
        determinant = determinant * -block * pivot * (T::ONE / ea);
        // A pivot lost to cancellation, as the elimination of a whole system judges it: at (or
        // numerically indistinguishable from) a resonance.
        let pivot_size = Scalar::magnitude(pivot);
        let terms = Scalar::magnitude(stiffness_part) + Scalar::magnitude(carried_part);
        if resonance
            && (pivot_size.is_nan() || pivot_size == T::ZERO || pivot_size <= T::SINGULAR_PIVOT * terms)
        {
            return Err(Stop::Resonance);
        }
        let per = one / pivot;
        let load_at_tip = if outer { dot(&axis, &last) - dot(&axis, &inertia) } else { one };
        let tau = load_at_tip * per;
        // The first link's base is still (P_1 = 0): nothing more to carry inward.
        let mut h = [zero; 2];
        if k > 0 {
            let through = if outer { apply_transposed(&impedance, &axis) } else { [zero; 2] };
            let own = modulus * ea * q;
            h = [-(own * load[0] + through[0]) * per, -(own * load[1] + through[1]) * per];
            // Phi_{k-1} = (Z + rho A l I + rho A t a g^T) P + (Z a + rho A r a) T + phi, T = h . P + tau.
            let u = [carried[0] + motion[0] * (r * rho_a), carried[1] + motion[1] * (r * rho_a)];
            for i in 0..2 {
                for j in 0..2 {
                    let diagonal = if i == j { rho_a * l } else { T::ZERO };
                    impedance[i][j] += motion[i] * load[j] * (t * rho_a) + u[i] * h[j] + diagonal;
                }
                inertia[i] += u[i] * tau;
            }
        }
        links[k] =
            Link { z, basis: (alpha, beta), d_tip, load, motion, h, tau, cancelled: terms / pivot_size };
    }
    Ok((links, determinant))
}

/// The tip values and fields of the forced response at real `w`, damped: `None` where a link's
/// own block is near singular (next to its clamped frequency), a wave number is not finite, or
/// the sweep loses more than [`TRANSFER_LOSS`] to cancellation (next to a resonance of an outer
/// part of the chain on a still base), and the caller solves the whole system; `Some(None)` at a
/// resonance of the chain.
pub(super) fn transfer_response<const N: usize, T: Real, Ch: Coupled<N>>(
    serial: &Serial<N, T>,
    w: T,
) -> Option<Option<Fields<N, T>>> {
    let iw = Complex::new(T::ZERO, w);
    let one = Complex::new(T::ONE, T::ZERO);
    let loss_factor = Constants::<N, T>::of::<Ch>().loss_factor;
    let at = |k: usize| {
        let modulus = Complex::new(T::ONE, loss_factor[k]);
        let compliance = if modulus.im == T::ZERO { one } else { one / modulus };
        LinkAt {
            z: eval(&serial.wave_number[k], iw) * compliance,
            motion: [eval(&serial.motion[k][0], iw), eval(&serial.motion[k][1], iw)],
            modulus,
            compliance,
        }
    };
    let links = match sweep::<N, T, Ch>(serial, at, true) {
        Ok((links, _)) => links,
        Err(Stop::Whole) => return None,
        Err(Stop::Resonance) => return Some(None),
    };
    // Outward: the base of the chain is still, `P_1 = 0`.
    let zero = Complex::new(T::ZERO, T::ZERO);
    let mut base = [zero; 2];
    let mut tips = [zero; N];
    let mut fields = [LinkField::ZERO; N];
    for k in 0..N {
        let link = &links[k];
        let load = dot(&link.load, &base);
        let (carried, tau) = (dot(&link.h, &base), link.tau);
        let tip = carried + tau;
        // Next to a resonance of the outer chain on a still base, the pivot is small and the tip
        // value the difference of large terms: the rounding of both, amplified.
        let loss =
            link.cancelled * (Scalar::magnitude(carried) + Scalar::magnitude(tau)) / Scalar::magnitude(tip);
        if loss.is_nan() || loss > T::TRANSFER_LOSS {
            return None;
        }
        let y = tip - load * link.d_tip;
        fields[k] = LinkField { z: link.z, a: link.basis.0 * y, b: link.basis.1 * y, load };
        tips[k] = tip;
        base = [base[0] + link.motion[0] * tip, base[1] + link.motion[1] * tip];
    }
    Some(Some(Fields { links: fields, tips }))
}

/// The static characteristic function of the pose with every rate scaled by `sqrt(mu)` (and
/// every acceleration by `mu`), at complex `mu`: at `w = 0` the wave numbers and the
/// accelerations per unit displacement are `mu` times the pose's, so that it is entire in `mu`
/// and its real zeros are where a static eigenvalue crosses zero on the way from rest to the
/// pose. `None` where a link's block is near singular (a pole of the reduction).
pub(super) fn static_characteristic<const N: usize, T: Real, Ch: Coupled<N>>(
    serial: &Serial<N, T>,
    mu: Complex<T>,
) -> Option<Complex<T>> {
    let one = Complex::new(T::ONE, T::ZERO);
    let at = |k: usize| LinkAt {
        z: mu * serial.wave_number[k][0],
        motion: [mu * serial.motion[k][0][0], mu * serial.motion[k][1][0]],
        modulus: one,
        compliance: one,
    };
    sweep::<N, T, Ch>(serial, at, false).ok().map(|(_, determinant)| determinant)
}

/// The displacement along `e_k` of the base of link `k` (the inner tips carried along),
/// `e_k . sum_{m<k} e_m T_m`; `k = N` gives the chain's tip along `e_N`, `T_N` included.
pub(super) fn carried_along<const N: usize, T: Real>(
    serial: &Serial<N, T>,
    tips: &[Complex<T>; N],
    k: usize,
) -> Complex<T> {
    let zero = Complex::new(T::ZERO, T::ZERO);
    let Some(axis) = serial.axis.get(k.min(N.saturating_sub(1))) else { return zero };
    let axis = real(axis);
    (0..k.min(N)).fold(zero, |acc, m| acc + dot(&axis, &real(&serial.axis[m])) * tips[m])
}
