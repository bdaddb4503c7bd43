//! Small dense solves on the stack.
#![allow(clippy::needless_range_loop, reason = "index loops mirror the elimination formulas")]

use super::basis::Scalar;
use crate::{Complex, Real};

/// Bunch-Parlett's threshold `(1 + sqrt 17) / 8` between a `1 x 1` and a `2 x 2` pivot of the
/// symmetric elimination: it bounds the element growth.
const BUNCH_PARLETT: f64 = 0.640_388_2;

/// Solves `m x = b`: Cramer's rule for `D = 2`, otherwise Gaussian elimination with partial
/// pivoting after scaling each row to unit max-norm.
///
/// Returns `None` when the system is singular relative to its size (for `D = 2`,
/// `|det| <= SINGULAR_PIVOT * |row 1| |row 2|`; otherwise a pivot of the scaled system below
/// `Real::SINGULAR_PIVOT` times the largest): at, or numerically indistinguishable from, a resonance.
pub fn solve<S: Scalar, const D: usize>(m: [[S; D]; D], b: [S; D]) -> Option<[S; D]> {
    eliminate(m, b, S::Real::SINGULAR_PIVOT)
}

/// Solves `m x = b` however near singular `m` is (any nonzero pivot): one step of inverse
/// iteration next to an eigenvalue, whose solution is the null vector. `None` at an exactly
/// zero pivot.
pub fn solve_near_singular<S: Scalar, const D: usize>(m: [[S; D]; D], b: [S; D]) -> Option<[S; D]> {
    eliminate(m, b, S::Real::ZERO)
}

/// [`solve`] with a given relative pivot threshold (`D = 2` by Cramer's rule).
fn eliminate<S: Scalar, const D: usize>(m: [[S; D]; D], b: [S; D], singular: S::Real) -> Option<[S; D]> {
    if D == 2 {
        // x = (d b0 - b b1) / det, y = (a b1 - c b0) / det
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let size = (Scalar::magnitude(m[0][0]) + Scalar::magnitude(m[0][1]))
            * (Scalar::magnitude(m[1][0]) + Scalar::magnitude(m[1][1]));
        let det_size = Scalar::magnitude(det);
        if det_size.is_nan() || det_size == S::Real::ZERO || det_size <= singular * size {
            return None;
        }
        let x = (m[1][1] * b[0] - m[0][1] * b[1]) / det;
        let y = (m[0][0] * b[1] - m[1][0] * b[0]) / det;
        return Some(core::array::from_fn(|i| if i == 0 { x } else { y }));
    }
    let (mut a, mut x) = (m, b);
    for i in 0..D {
        let scale = a[i].iter().map(|v| Scalar::magnitude(*v)).fold(S::Real::ZERO, Real::max);
        if scale == S::Real::ZERO || !scale.is_finite() {
            return None;
        }
        let inverse = S::Real::ONE / scale;
        a[i] = a[i].map(|v| v * inverse);
        x[i] = x[i] * inverse;
    }
    let (_, lo, hi) = forward(&mut a, &mut x)?;
    if lo <= singular * hi {
        return None;
    }
    for j in (0..D).rev() {
        let mut v = x[j];
        for k in j + 1..D {
            v = v - a[j][k] * x[k];
        }
        x[j] = v / a[j][j];
    }
    Some(x)
}

/// A null vector of the singular 3x3 `m` (of rank two): the largest of the cross products of
/// two of its rows, each orthogonal (without conjugation) to both.
pub fn null_vector<S: Scalar>(m: &[[S; 3]; 3]) -> [S; 3] {
    let cross = |a: &[S; 3], b: &[S; 3]| {
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    };
    let size = |v: &[S; 3]| v.iter().fold(S::Real::ZERO, |acc, x| acc + x.norm_sqr());
    [cross(&m[0], &m[1]), cross(&m[1], &m[2]), cross(&m[2], &m[0])]
        .into_iter()
        .fold([S::real(S::Real::ZERO); 3], |best, c| if size(&c) > size(&best) { c } else { best })
}

/// Determinant of a 2x2 matrix, `a d - b c`.
#[inline]
pub fn det2<S: Scalar>(m: [[S; 2]; 2]) -> S {
    m[0][0] * m[1][1] - m[0][1] * m[1][0]
}

/// Gaussian elimination with partial pivoting (by the 1-norm of the entries) of `a`, applied to
/// `x` too: `a` becomes upper triangular. Returns the sign of the row permutation and the least
/// and largest pivot sizes; `None` at a zero or non-finite pivot. No allocation, no panic.
fn forward<S: Scalar, const D: usize>(
    a: &mut [[S; D]; D],
    x: &mut [S; D],
) -> Option<(S::Real, S::Real, S::Real)> {
    let (mut sign, mut lo, mut hi) = (S::Real::ONE, S::Real::INFINITY, S::Real::ZERO);
    for j in 0..D {
        let p =
            (j..D).fold(
                j,
                |best, i| if Scalar::magnitude(a[i][j]) > Scalar::magnitude(a[best][j]) { i } else { best },
            );
        if p != j {
            a.swap(p, j);
            x.swap(p, j);
            sign = -sign;
        }
        let pivot = a[j][j];
        let size = Scalar::magnitude(pivot);
        (lo, hi) = (lo.min(size), hi.max(size));
        if size == S::Real::ZERO || !size.is_finite() {
            return None;
        }
        let inverse = S::real(S::Real::ONE) / pivot;
        for i in j + 1..D {
            let f = a[i][j] * inverse;
            for k in j + 1..D {
                let t = a[j][k];
                a[i][k] = a[i][k] - f * t;
            }
            let t = x[j];
            x[i] = x[i] - f * t;
        }
    }
    Some((sign, lo, hi))
}

/// Determinant of a small matrix, complex or real: the product of the pivots of `forward` (zero
/// at a zero pivot), or for one or two rows the products themselves (no division).
pub fn determinant<S: Scalar, const D: usize>(mut a: [[S; D]; D]) -> S {
    if D == 1 {
        return a[0][0];
    }
    if D == 2 {
        return a[0][0] * a[1][1] - a[0][1] * a[1][0];
    }
    let zero = S::real(S::Real::ZERO);
    let mut unused = [zero; D];
    match forward(&mut a, &mut unused) {
        Some((sign, _, _)) => (0..D).fold(S::real(sign), |det, j| det * a[j][j]),
        None => zero,
    }
}

/// The number of negative eigenvalues of the Hermitian matrix `a` (its inertia, by Sylvester's
/// law) and its determinant: the signs of the pivots of a symmetric elimination,
/// `P A P^H = L B L^H`, with `1 x 1` pivots on the largest remaining diagonal entry and `2 x 2`
/// pivots where the diagonal is small against the off-diagonal (Bunch-Parlett), so that no small
/// pivot amplifies rounding. (No
/// threshold on the pivots: a dynamic stiffness next to a pole has entries of very different
/// size, whose Schur complements are still exact in sign.) The determinant is the product of the
/// pivots' (the symmetric swaps leave it unchanged). `None` where a pivot is exactly zero or not
/// finite.
pub fn inertia<T: Real, const D: usize>(mut a: [[Complex<T>; D]; D]) -> Option<(usize, T)> {
    let alpha = T::from_f64(BUNCH_PARLETT);
    let mut negatives = 0;
    let mut determinant = T::ONE;
    let mut j = 0;
    while j < D {
        // The largest diagonal and off-diagonal entries of the remaining block.
        let (mut d_at, mut d_max) = (j, T::ZERO);
        let (mut o_at, mut o_max) = ((j, j), T::ZERO);
        for i in j..D {
            if a[i][i].re.abs() > d_max {
                (d_at, d_max) = (i, a[i][i].re.abs());
            }
            for k in i + 1..D {
                if Scalar::magnitude(a[i][k]) > o_max {
                    (o_at, o_max) = ((i, k), Scalar::magnitude(a[i][k]));
                }
            }
        }
        if !(d_max.max(o_max) > T::ZERO && d_max.is_finite() && o_max.is_finite()) {
            return None;
        }
        if d_max >= alpha * o_max {
            swap_symmetric(&mut a, j, d_at);
            let pivot = a[j][j].re;
            negatives += usize::from(pivot < T::ZERO);
            determinant *= pivot;
            for i in j + 1..D {
                let f = a[i][j] / pivot;
                for k in j + 1..D {
                    let t = a[j][k];
                    a[i][k] -= f * t;
                }
            }
            j += 1;
        } else if j + 1 < D {
            // A 2 x 2 pivot [[p, q], [conj q, r]] with |q|^2 > p r: one negative eigenvalue.
            swap_symmetric(&mut a, j, o_at.0);
            swap_symmetric(&mut a, j + 1, o_at.1);
            let (p, q, r) = (a[j][j].re, a[j][j + 1], a[j + 1][j + 1].re);
            let det = p * r - q.norm_sqr();
            determinant *= det;
            negatives += if det < T::ZERO {
                1
            } else if p + r < T::ZERO {
                2
            } else {
                0
            };
            // Eliminate rows below with the block's inverse [[r, -q], [-conj q, p]] / det.
            for i in j + 2..D {
                let (x, y) = (a[i][j], a[i][j + 1]);
                let f0 = (x * r - y * q.conj()) / det;
                let f1 = (y * p - x * q) / det;
                for k in j + 2..D {
                    let (t0, t1) = (a[j][k], a[j + 1][k]);
                    a[i][k] -= f0 * t0 + f1 * t1;
                }
            }
            j += 2;
        } else {
            // Unreachable: a last 1 x 1 block has no off-diagonal entry to prefer.
            return None;
        }
    }
    Some((negatives, determinant))
}

/// Swaps rows and columns `i` and `k` (a congruence: the inertia is unchanged).
fn swap_symmetric<T: Real, const D: usize>(a: &mut [[Complex<T>; D]; D], i: usize, k: usize) {
    if i == k {
        return;
    }
    a.swap(i, k);
    for row in a.iter_mut() {
        row.swap(i, k);
    }
}

// The unit tests check the algorithms at double precision's tolerances.
#[cfg(test)]
mod tests {
    use super::*;

    type Real = f64;

    /// `Q diag(d) Q^H` for a unitary `Q` built from two complex plane rotations.
    fn hermitian_with_eigenvalues(d: [Real; 3]) -> [[Complex<Real>; 3]; 3] {
        let (c1, s1) = (0.8, Complex::new(0.36, 0.48));
        let (c2, s2) = (0.6, Complex::new(0.0, 0.8));
        let g1 = [
            [Complex::new(c1, 0.0), -s1.conj(), Complex::new(0.0, 0.0)],
            [s1, Complex::new(c1, 0.0), Complex::new(0.0, 0.0)],
            [Complex::new(0.0, 0.0), Complex::new(0.0, 0.0), Complex::new(1.0, 0.0)],
        ];
        let g2 = [
            [Complex::new(1.0, 0.0), Complex::new(0.0, 0.0), Complex::new(0.0, 0.0)],
            [Complex::new(0.0, 0.0), Complex::new(c2, 0.0), -s2.conj()],
            [Complex::new(0.0, 0.0), s2, Complex::new(c2, 0.0)],
        ];
        let q: [[Complex<Real>; 3]; 3] = core::array::from_fn(|i| {
            core::array::from_fn(|j| (0..3).fold(Complex::new(0.0, 0.0), |acc, k| acc + g1[i][k] * g2[k][j]))
        });
        core::array::from_fn(|i| {
            core::array::from_fn(|j| {
                (0..3).fold(Complex::new(0.0, 0.0), |acc, k| acc + q[i][k] * d[k] * q[j][k].conj())
            })
        })
    }

    fn inertia_count<const D: usize>(a: [[Complex<Real>; D]; D]) -> Option<usize> {
        Some(inertia(a)?.0)
    }

    #[test]
    fn counts_the_negative_eigenvalues_of_hermitian_matrices() {
        for (d, want) in [
            ([3.0, 2.0, 1.0], 0),
            ([3.0, -2.0, 1.0], 1),
            ([-3.0, 2.0, -1e-9], 2),
            ([-3.0, -2.0, -1.0], 3),
            // Entries of very different size, as next to a pole of a dynamic stiffness.
            ([1e19, -3e-5, 2.0], 1),
        ] {
            assert_eq!(inertia_count(hermitian_with_eigenvalues(d)), Some(want), "{d:?}");
        }
        // A zero diagonal: only a 2 x 2 pivot sees the indefinite pair.
        let pair = [
            [Complex::new(0.0, 0.0), Complex::new(0.0, 2.0)],
            [Complex::new(0.0, -2.0), Complex::new(0.0, 0.0)],
        ];
        assert_eq!(inertia_count(pair), Some(1));
        assert_eq!(inertia_count([[Complex::new(0.0, 0.0); 2]; 2]), None);
        let det = determinant(hermitian_with_eigenvalues([3.0, -2.0, 0.5]));
        assert!((det - Complex::new(-3.0, 0.0)).norm() < 1e-14, "{det}");
    }

    #[test]
    fn the_inertia_count_gives_the_determinant_too() {
        // The product of the pivots, 1 x 1 and 2 x 2 alike, against the eigenvalues' product.
        for d in [[3.0, 2.0, 1.0], [3.0, -2.0, 0.5], [-3.0, 2.0, -1e-3], [1e3, -0.25, 2.0]] {
            let (negatives, det) = inertia(hermitian_with_eigenvalues(d)).unwrap();
            let want = d[0] * d[1] * d[2];
            assert_eq!(negatives, d.iter().filter(|x| **x < 0.0).count());
            assert!((det - want).abs() <= 1e-12 * want.abs(), "{d:?}: {det} vs {want}");
        }
        let pair = [
            [Complex::new(0.0, 0.0), Complex::new(0.0, 2.0)],
            [Complex::new(0.0, -2.0), Complex::new(1.0, 0.0)],
        ];
        assert_eq!(inertia(pair), Some((1, -4.0)));
        // Two rows: the products, as the elimination has them.
        assert_eq!(determinant(pair), Complex::new(-4.0, 0.0));
    }

    #[test]
    fn three_rows_match_the_cofactor_expansion_complex_and_real() {
        // The pivot in each row in turn (the largest in the first column), complex entries, and
        // the same matrix's real part in real arithmetic.
        let base = [[0.3, -1.2, 2.0], [0.7, 0.4, -0.9], [-0.2, 1.1, 0.5]];
        let cofactors = |m: [[Complex<Real>; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        for first in 0..3 {
            let entry = |i: usize, j: usize, im: Real| {
                let scale = if i == first && j == 0 { 5.0 } else { 1.0 };
                Complex::new(base[i][j] * scale, im * (i + 2 * j) as Real)
            };
            let m: [[Complex<Real>; 3]; 3] =
                core::array::from_fn(|i| core::array::from_fn(|j| entry(i, j, 0.1)));
            let (got, want) = (determinant(m), cofactors(m));
            assert!(
                Scalar::magnitude(got - want) <= 1e-14 * Scalar::magnitude(want),
                "{first}: {got} vs {want}"
            );
            let real: [[Real; 3]; 3] =
                core::array::from_fn(|i| core::array::from_fn(|j| entry(i, j, 0.0).re));
            let want = cofactors(core::array::from_fn(|i| core::array::from_fn(|j| entry(i, j, 0.0)))).re;
            assert!((determinant(real) - want).abs() <= 1e-14 * want.abs(), "{first}: real");
        }
        assert_eq!(determinant([[0.0, 1.0, 2.0], [0.0, 3.0, 4.0], [0.0, 5.0, 6.0]]), 0.0);
    }

    #[test]
    fn solves_a_complex_system_and_refuses_a_singular_one() {
        let m = [
            [Complex::new(2.0, 1.0), Complex::new(0.5, 0.0)],
            [Complex::new(-1.0, 0.0), Complex::new(3.0, -2.0)],
        ];
        let b = [Complex::new(1.0, 0.0), Complex::new(0.0, 1.0)];
        let x = solve(m, b).unwrap();
        for i in 0..2 {
            let r = m[i][0] * x[0] + m[i][1] * x[1] - b[i];
            assert!(Scalar::magnitude(r) < 1e-14);
        }
        assert!(solve([[1.0, 2.0], [2.0, 4.0]], [1.0, 0.0]).is_none());
        let m3 = [[4.0, 1.0, 0.5], [1.0, -3.0, 2.0], [0.0, 2.0, 5.0]];
        let x = solve(m3, [1.0, 2.0, 3.0]).unwrap();
        for i in 0..3 {
            let r: Real = (0..3).map(|j| m3[i][j] * x[j]).sum::<Real>() - [1.0, 2.0, 3.0][i];
            assert!(r.abs() < 1e-14);
        }
        assert!(solve([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]], [1.0, 0.0, 0.0]).is_none());
    }
}
