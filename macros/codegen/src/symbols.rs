//! The vocabulary the derivation is written in: the named symbols of a chain (parameters,
//! joint and absolute angles, axial fields at a point or an end), equations, and the few term
//! operations that both the kinematics ([`crate::derive`]) and the coupled system
//! ([`crate::coupled`]) use.

use crate::symbolic::{At, Expr, Field, Node, Param, Sym};

/// `lhs = rhs`.
#[derive(Clone, Debug)]
pub struct Equation {
    /// Left side.
    pub lhs: Expr,
    /// Right side.
    pub rhs: Expr,
}

pub(crate) fn equation(lhs: Expr, rhs: Expr) -> Equation {
    Equation { lhs, rhs }
}

pub(crate) fn param(p: Param, i: usize) -> Expr {
    Expr::sym(Sym::Param(p, i))
}
pub(crate) fn joint(j: usize, order: u8) -> Expr {
    Expr::sym(Sym::Joint { joint: j, order })
}
pub(crate) fn absolute(i: usize, order: u8) -> Expr {
    Expr::sym(Sym::Absolute { link: i, order })
}
pub(crate) fn field(i: usize, ds: u8, dt: u8, at: At) -> Expr {
    Expr::sym(Sym::Field { field: Field::Axial, link: i, ds, dt, at })
}
pub(crate) fn global_field(f: Field, i: usize, ds: u8, dt: u8) -> Expr {
    Expr::sym(Sym::Field { field: f, link: i, ds, dt, at: At::S })
}
pub(crate) fn s() -> Expr {
    Expr::sym(Sym::Coord)
}

/// `theta_i`, `Omega_i`, `dOmega_i/dt` as sums of the joint quantities.
pub(crate) fn absolute_definition(i: usize, order: u8) -> Expr {
    Expr::add((1..=i).map(|j| joint(j, order)))
}

pub(crate) fn has_field_of(e: &Expr, pred: impl Fn(u8, u8) -> bool) -> bool {
    e.contains(&|s: &Sym| matches!(s, Sym::Field { ds, dt, .. } if pred(*ds, *dt)))
}

/// Terms free of every field: the rigid part of an expression.
pub(crate) fn field_free(e: &Expr) -> Expr {
    Expr::add(
        e.expand().terms().into_iter().filter(|t| !t.contains(&|s: &Sym| matches!(s, Sym::Field { .. }))),
    )
}

/// Pulls the factors common to every term of a sum out in front: `a b + a c -> a (b + c)`.
pub fn factor_common(e: &Expr) -> Expr {
    let terms = e.expand().terms();
    if terms.len() < 2 {
        return e.clone();
    }
    let powers = |t: &Expr| -> Vec<(Expr, i32)> {
        let (_, m) = t.split_coefficient();
        let fs = match m.node() {
            Node::Mul(f) => f.clone(),
            _ => vec![m.clone()],
        };
        fs.into_iter()
            .map(|f| match f.node() {
                Node::Pow(b, n) => (b.clone(), *n),
                _ => (f, 1),
            })
            .collect()
    };
    let mut common = powers(&terms[0]);
    for t in &terms[1..] {
        let p = powers(t);
        common = common
            .into_iter()
            .filter_map(|(b, n)| {
                p.iter().find(|(c, _)| *c == b).and_then(|(_, m)| {
                    let k = if n > 0 && *m > 0 {
                        n.min(*m)
                    } else if n < 0 && *m < 0 {
                        n.max(*m)
                    } else {
                        0
                    };
                    (k != 0).then_some((b, k))
                })
            })
            .collect();
    }
    if common.is_empty() {
        return e.clone();
    }
    let front = Expr::mul(common.iter().map(|(b, n)| b.pow(*n)));
    let inner = Expr::add(terms.iter().map(|t| t * front.pow(-1)));
    Expr::mul([front, inner])
}
