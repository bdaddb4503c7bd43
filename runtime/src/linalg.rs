//! Small dense solves on the stack.
#![allow(clippy::needless_range_loop, reason = "index loops mirror the elimination formulas")]

use nalgebra::{ComplexField, Const, DimMin, SMatrix, SVector};

use crate::basis::Scalar;

/// Relative pivot below which a boundary system counts as singular (the response is unbounded).
pub const SINGULAR_PIVOT: f64 = 1e-13;

/// Solves `m x = b`: Cramer's rule for `D = 2`, otherwise LU with partial pivoting after
/// scaling each row to unit max-norm.
///
/// Returns `None` when the system is singular relative to its size (for `D = 2`,
/// `|det| <= SINGULAR_PIVOT * |row 1| |row 2|`; otherwise a pivot of the scaled system below
/// [`SINGULAR_PIVOT`] times the largest): at, or numerically indistinguishable from, a resonance.
pub fn solve<T, const D: usize>(m: [[T; D]; D], b: [T; D]) -> Option<[T; D]>
where
    T: Scalar + ComplexField,
    Const<D>: DimMin<Const<D>, Output = Const<D>>,
{
    if D == 2 {
        // x = (d b0 - b b1) / det, y = (a b1 - c b0) / det
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let size = (Scalar::magnitude(m[0][0]) + Scalar::magnitude(m[0][1]))
            * (Scalar::magnitude(m[1][0]) + Scalar::magnitude(m[1][1]));
        let det_size = Scalar::magnitude(det);
        if det_size.is_nan() || det_size <= SINGULAR_PIVOT * size {
            return None;
        }
        let x = (m[1][1] * b[0] - m[0][1] * b[1]) / det;
        let y = (m[0][0] * b[1] - m[1][0] * b[0]) / det;
        return Some(core::array::from_fn(|i| if i == 0 { x } else { y }));
    }
    let mut a = SMatrix::<T, D, D>::from_fn(|i, j| m[i][j]);
    let mut rhs = SVector::<T, D>::from_fn(|i, _| b[i]);
    for i in 0..D {
        let scale = (0..D).map(|j| Scalar::magnitude(m[i][j])).fold(0.0, f64::max);
        if scale == 0.0 || !scale.is_finite() {
            return None;
        }
        for j in 0..D {
            a[(i, j)] = a[(i, j)] * (1.0 / scale);
        }
        rhs[i] = rhs[i] * (1.0 / scale);
    }
    let lu = a.lu();
    let u = lu.u();
    let pivots = (0..D).map(|i| Scalar::magnitude(u[(i, i)]));
    let (lo, hi) = pivots.fold((f64::INFINITY, 0.0_f64), |(lo, hi), p| (lo.min(p), hi.max(p)));
    if lo.is_nan() || lo <= SINGULAR_PIVOT * hi {
        return None;
    }
    if !lu.solve_mut(&mut rhs) {
        return None;
    }
    Some(core::array::from_fn(|i| rhs[i]))
}

/// Determinant of a 2x2 matrix, `a d - b c`.
#[inline]
pub fn det2<T: Scalar>(m: [[T; 2]; 2]) -> T {
    m[0][0] * m[1][1] - m[0][1] * m[1][0]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Complex;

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
            let r: f64 = (0..3).map(|j| m3[i][j] * x[j]).sum::<f64>() - [1.0, 2.0, 3.0][i];
            assert!(r.abs() < 1e-14);
        }
        assert!(solve([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]], [1.0, 0.0, 0.0]).is_none());
    }
}
