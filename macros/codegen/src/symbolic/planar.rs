//! Dot products of planar vectors written in rotating unit vectors.
//!
//! The kinematics of a chain are sums over its links of terms along `e(phi) = (cos phi, sin phi)`
//! and `e⊥(phi) = (-sin phi, cos phi)`. With `A = sum_j p_j e(phi_j) + q_j e⊥(phi_j)` and `B` alike,
//!
//! ```text
//! A . B = sum_{j,k} (p_j P_k + q_j Q_k) cos(phi_j - phi_k) + (p_j Q_k - q_j P_k) sin(phi_j - phi_k)
//! ```
//!
//! which is what the simplifier makes of the dot product of the components, every product of a
//! `cos`/`sin` pair joined into the cosine or sine of a difference: here it is built directly,
//! without multiplying the components out into the products of all their terms and joining those
//! pairwise. A component that does not have that form (a term with two trigonometric factors, a
//! power of one, components that are not those of one rotating vector per angle) is left to the
//! simplifier.

use super::expr::{Expr, Node};
use super::rules::simplify;

/// One angle's part `p e(phi) + q e⊥(phi)` of a vector, `phi` being `sign * angle` with `angle`
/// the argument its `sin`/`cos` factors carry (zero for the fixed axes).
struct Part {
    angle: Expr,
    sign: f64,
    p: Expr,
    q: Expr,
}

/// The coefficients of `cos(angle)` and `sin(angle)` in the terms of the components `x` and `y`.
#[derive(Default)]
struct Components {
    x_cos: Vec<Expr>,
    x_sin: Vec<Expr>,
    y_cos: Vec<Expr>,
    y_sin: Vec<Expr>,
}

/// `(angle, is_sin, cofactor)` of a term with at most one `sin`/`cos` factor, that one to the
/// first power (no factor: the angle zero, as a cosine); `None` for any other term.
fn trig_factor(t: &Expr) -> Option<(Expr, bool, Expr)> {
    let factors = match t.node() {
        Node::Mul(f) => f.as_slice(),
        _ => std::slice::from_ref(t),
    };
    let mut found: Option<(usize, Expr, bool)> = None;
    for (i, f) in factors.iter().enumerate() {
        let trig = match f.node() {
            Node::Sin(x) => Some((x.clone(), true)),
            Node::Cos(x) => Some((x.clone(), false)),
            Node::Pow(b, _) if matches!(b.node(), Node::Sin(_) | Node::Cos(_)) => return None,
            _ => None,
        };
        if let Some((x, is_sin)) = trig {
            if found.is_some() {
                return None;
            }
            found = Some((i, x, is_sin));
        }
    }
    Some(match found {
        None => (Expr::zero(), false, t.clone()),
        Some((i, x, is_sin)) => {
            let others = factors.iter().enumerate().filter(|(k, _)| *k != i).map(|(_, f)| f.clone());
            (x, is_sin, Expr::mul(others))
        }
    })
}

/// The parts of the vector `(x, y)`, angles in order of first appearance; `None` where it is not
/// a sum of rotating vectors, one orientation per angle.
fn parts(x: &Expr, y: &Expr) -> Option<Vec<Part>> {
    let mut angles: Vec<(Expr, Components)> = Vec::new();
    for (component, e) in [(0, x), (1, y)] {
        for t in e.expand().terms() {
            let (angle, is_sin, cofactor) = trig_factor(&t)?;
            let k = match angles.iter().position(|(a, _)| *a == angle) {
                Some(k) => k,
                None => {
                    angles.push((angle, Components::default()));
                    angles.len() - 1
                }
            };
            let c = &mut angles[k].1;
            match (component, is_sin) {
                (0, false) => c.x_cos.push(cofactor),
                (0, true) => c.x_sin.push(cofactor),
                (_, false) => c.y_cos.push(cofactor),
                (_, true) => c.y_sin.push(cofactor),
            }
        }
    }
    let mut out = Vec::with_capacity(angles.len());
    for (angle, c) in angles {
        let [x_cos, x_sin, y_cos, y_sin] = [c.x_cos, c.x_sin, c.y_cos, c.y_sin].map(Expr::add);
        // e(phi) = (cos, sin), e⊥(phi) = (-sin, cos); e(-phi) = (cos, -sin), e⊥(-phi) = (sin, cos).
        let part = if angle.is_zero() {
            // The fixed axes: e(0) and e⊥(0).
            Part { angle, sign: 1.0, p: x_cos, q: y_cos }
        } else if y_sin == x_cos && x_sin == -&y_cos {
            Part { angle, sign: 1.0, p: x_cos, q: y_cos }
        } else if y_sin == -&x_cos && y_cos == x_sin {
            Part { angle, sign: -1.0, p: x_cos, q: y_cos }
        } else {
            return None;
        };
        out.push(part);
    }
    Some(out)
}

/// `simplify(k (a_x b_x + a_y b_y))`, built in rotating unit vectors where both vectors have
/// that form (`k` a monomial, multiplied into every term).
pub fn planar_dot(a: [&Expr; 2], b: [&Expr; 2], k: &Expr) -> Expr {
    let naive = || simplify(&(k * (a[0] * b[0] + a[1] * b[1])));
    let (Some(pa), Some(pb)) = (parts(a[0], a[1]), parts(b[0], b[1])) else {
        return naive();
    };
    // One angle turning both ways: the rules have no double angle, `cos(a)^2 - sin(a)^2` stays.
    if pa.iter().any(|j| pb.iter().any(|k| j.angle == k.angle && j.sign != k.sign)) {
        return naive();
    }
    // Every product of a term of one vector's coefficient with one of the other's and the
    // trigonometric factor, summed once.
    let mut terms = Vec::new();
    let mut products = |x: &Expr, y: &Expr, negated: bool, trig: &Expr| {
        if trig.is_zero() {
            return;
        }
        for a in x.terms() {
            for b in y.terms() {
                let mut factors = vec![a.clone(), b, trig.clone()];
                if negated {
                    factors.push(Expr::num(-1.0));
                }
                if !k.is_one() {
                    factors.push(k.clone());
                }
                terms.push(Expr::mul(factors));
            }
        }
    };
    for j in &pa {
        let phi = Expr::num(j.sign) * &j.angle;
        for l in &pb {
            let difference = &phi - Expr::num(l.sign) * &l.angle;
            let (cos, sin) = (difference.cos(), difference.sin());
            products(&j.p, &l.p, false, &cos);
            products(&j.q, &l.q, false, &cos);
            products(&j.p, &l.q, false, &sin);
            products(&j.q, &l.p, true, &sin);
        }
    }
    Expr::add(terms)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::parse_test_expr as e;

    /// `sum_j p_j e(phi_j) + q_j e⊥(phi_j)` as components.
    fn rotating(parts: &[(&str, &str, &str)]) -> [Expr; 2] {
        let mut x = Expr::zero();
        let mut y = Expr::zero();
        for (phi, p, q) in parts {
            let (phi, p, q) = (e(phi), e(p), e(q));
            x = x + &p * phi.cos() - &q * phi.sin();
            y = y + &p * phi.sin() + &q * phi.cos();
        }
        [x.expand(), y.expand()]
    }

    #[test]
    fn dot_products_are_those_the_simplifier_gives() {
        let cases = [
            (vec![("a", "x + 2*y", "z"), ("b", "w", "x*z")], vec![("a", "1", "0"), ("c", "y", "2*w")]),
            // An angle whose sine and cosine carry its negative (a counter-rotating part), and the
            // fixed axes.
            (vec![("b - a", "x", "y"), ("0", "z", "w")], vec![("a - c", "y*z", "x"), ("c", "1", "w")]),
            // One angle turning both ways (left to the simplifier).
            (vec![("a - b", "x", "y"), ("0", "z", "w")], vec![("b - a", "y*z", "x"), ("c", "1", "w")]),
            (vec![("a", "x", "y"), ("b", "z", "0")], vec![("a", "x", "y"), ("b", "z", "0")]),
        ];
        let turning_back = rotating(&cases[1].0);
        let turning_back = parts(&turning_back[0], &turning_back[1]).unwrap();
        assert!(turning_back.iter().any(|p| p.sign < 0.0), "b - a is the negative of a - b");
        for (a, b) in cases {
            let (a, b) = (rotating(&a), rotating(&b));
            let naive = simplify(&(&a[0] * &b[0] + &a[1] * &b[1]));
            assert_eq!(planar_dot([&a[0], &a[1]], [&b[0], &b[1]], &Expr::one()), naive);
            let k = e("3*x*y");
            assert_eq!(
                planar_dot([&a[0], &a[1]], [&b[0], &b[1]], &k),
                simplify(&(&k * (&a[0] * &b[0] + &a[1] * &b[1])))
            );
        }
    }

    #[test]
    fn other_components_are_left_to_the_simplifier() {
        let x = e("cos(a)*cos(b)*z + sin(a)");
        let y = e("cos(a)^2 - x");
        let naive = simplify(&(&x * &x + &y * &y));
        assert!(parts(&x, &y).is_none());
        assert_eq!(planar_dot([&x, &y], [&x, &y], &Expr::one()), naive);
        // Components of no single rotating vector per angle: cos a along both axes.
        let (x, y) = (e("cos(a)"), e("cos(a)"));
        assert!(parts(&x, &y).is_none());
        assert_eq!(planar_dot([&x, &y], [&y, &x], &Expr::one()), simplify(&(&x * &y + &y * &x)));
    }
}
