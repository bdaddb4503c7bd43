//! Small dense matrices of expressions (rotation matrices, vectors).

use super::expr::Expr;
use super::planar::planar_dot;
use super::rules::simplify;

/// A `rows x cols` matrix, row-major.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Matrix {
    rows: usize,
    cols: usize,
    data: Vec<Expr>,
}

impl Matrix {
    /// From rows of entries (all rows of one length).
    pub fn from_rows(rows: Vec<Vec<Expr>>) -> Self {
        let cols = rows.first().map_or(0, Vec::len);
        debug_assert!(rows.iter().all(|r| r.len() == cols));
        Matrix { rows: rows.len(), cols, data: rows.into_iter().flatten().collect() }
    }

    /// A column vector.
    pub fn column(entries: Vec<Expr>) -> Self {
        Matrix { rows: entries.len(), cols: 1, data: entries }
    }

    /// The rotation about Z by `angle`, 3x3.
    pub fn rot_z(angle: &Expr) -> Self {
        let (c, s) = (angle.cos(), angle.sin());
        let (o, i) = (Expr::zero(), Expr::one());
        Matrix::from_rows(vec![
            vec![c.clone(), -s.clone(), o.clone()],
            vec![s, c, o.clone()],
            vec![o.clone(), o, i],
        ])
    }

    /// The unit vector `e_x` (3-vector).
    pub fn e_x() -> Self {
        Matrix::column(vec![Expr::one(), Expr::zero(), Expr::zero()])
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Entry `(i, j)`.
    pub fn at(&self, i: usize, j: usize) -> &Expr {
        &self.data[i * self.cols + j]
    }

    /// The matrix product.
    pub fn mul(&self, other: &Matrix) -> Matrix {
        debug_assert_eq!(self.cols, other.rows);
        let data = (0..self.rows)
            .flat_map(|i| {
                (0..other.cols)
                    .map(move |j| Expr::add((0..self.cols).map(|k| self.at(i, k) * other.at(k, j))))
            })
            .collect();
        Matrix { rows: self.rows, cols: other.cols, data }
    }

    /// The transpose.
    pub fn transpose(&self) -> Matrix {
        let data = (0..self.cols).flat_map(|j| (0..self.rows).map(move |i| self.at(i, j).clone())).collect();
        Matrix { rows: self.cols, cols: self.rows, data }
    }

    /// Entry-wise map.
    pub fn map(&self, f: impl Fn(&Expr) -> Expr) -> Matrix {
        Matrix { rows: self.rows, cols: self.cols, data: self.data.iter().map(f).collect() }
    }

    /// Entry-wise sum.
    pub fn add(&self, other: &Matrix) -> Matrix {
        debug_assert_eq!((self.rows, self.cols), (other.rows, other.cols));
        let data = self.data.iter().zip(&other.data).map(|(a, b)| a + b).collect();
        Matrix { rows: self.rows, cols: self.cols, data }
    }

    /// Scalar multiple.
    pub fn scale(&self, k: &Expr) -> Matrix {
        self.map(|e| k * e)
    }

    /// The dot product of two column vectors.
    pub fn dot(&self, other: &Matrix) -> Expr {
        Expr::add(self.data.iter().zip(&other.data).map(|(a, b)| a * b))
    }

    /// `simplify(self.dot(other))` for two planar 3-vectors (zero third components), computed in
    /// rotating unit vectors where both have that form ([`planar_dot`]).
    pub fn dot_simplified(&self, other: &Matrix) -> Expr {
        self.scaled_dot_simplified(other, &Expr::one())
    }

    /// `simplify(k * self.dot(other))` for a monomial `k`, like [`Matrix::dot_simplified`].
    pub fn scaled_dot_simplified(&self, other: &Matrix, k: &Expr) -> Expr {
        let planar = |m: &Matrix| m.rows == 3 && m.cols == 1 && m.data[2].is_zero();
        if planar(self) && planar(other) {
            planar_dot([&self.data[0], &self.data[1]], [&other.data[0], &other.data[1]], k)
        } else {
            simplify(&(k * self.dot(other)))
        }
    }

    /// `self.mul(other).simplified()`, each entry's dot product by [`Matrix::dot_simplified`].
    pub fn mul_simplified(&self, other: &Matrix) -> Matrix {
        debug_assert_eq!(self.cols, other.rows);
        let row = |i: usize| Matrix::column((0..self.cols).map(|k| self.at(i, k).clone()).collect());
        let col = |j: usize| Matrix::column((0..other.rows).map(|k| other.at(k, j).clone()).collect());
        let data = (0..self.rows)
            .flat_map(|i| (0..other.cols).map(move |j| row(i).dot_simplified(&col(j))))
            .collect();
        Matrix { rows: self.rows, cols: other.cols, data }
    }

    /// Every entry simplified by the trigonometric rules.
    pub fn simplified(&self) -> Matrix {
        self.map(simplify)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::parse_test_expr as e;

    #[test]
    fn composed_rotations_simplify_to_the_rotation_by_the_summed_angle() {
        let q = Matrix::rot_z(&e("a")).mul(&Matrix::rot_z(&e("b"))).mul(&Matrix::rot_z(&e("c")));
        let q = q.simplified();
        assert_eq!(q, Matrix::rot_z(&e("a + b + c")));
    }

    #[test]
    fn a_rotation_times_its_transpose_is_the_identity() {
        let q = Matrix::rot_z(&e("a + b"));
        let i = q.transpose().mul(&q).simplified();
        assert_eq!(i, Matrix::rot_z(&Expr::zero()));
    }
}
