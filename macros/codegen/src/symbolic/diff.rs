//! Exact differentiation: in time (chain rule through joint angles, absolute angles and fields)
//! and along the link coordinate `s`.

use super::expr::{At, Expr, Node, Sym};

/// `d/dt`: `phi -> omega -> eps -> ...`, `theta -> Omega -> dOmega/dt`, `u -> u_t -> u_tt`;
/// parameters, `s` and `w` are constant.
pub fn dt(e: &Expr) -> Expr {
    match e.node() {
        Node::Num(_) => Expr::zero(),
        Node::Sym(s) => match s {
            Sym::Joint { joint, order } => Expr::sym(Sym::Joint { joint: *joint, order: order + 1 }),
            Sym::Absolute { link, order } => Expr::sym(Sym::Absolute { link: *link, order: order + 1 }),
            Sym::Field { field, link, ds, dt, at } => {
                Expr::sym(Sym::Field { field: *field, link: *link, ds: *ds, dt: dt + 1, at: *at })
            }
            Sym::BaseVelocity { link, across, dt } => {
                Expr::sym(Sym::BaseVelocity { link: *link, across: *across, dt: dt + 1 })
            }
            Sym::Param(..)
            | Sym::Coord
            | Sym::FreqSq
            | Sym::ImagFreq
            | Sym::Integral(_)
            | Sym::TipForce(_)
            | Sym::WaveNumberSq(_)
            | Sym::StaticLoad(_)
            | Sym::Load(_)
            | Sym::SteadyForce { .. }
            | Sym::OuterMass(_)
            | Sym::Payload { .. }
            | Sym::Hub { .. }
            | Sym::Named(_) => Expr::zero(),
        },
        Node::Add(t) => Expr::add(t.iter().map(dt)),
        Node::Mul(f) => product_rule(f, dt),
        Node::Pow(b, n) => Expr::num(*n as f64) * b.pow(n - 1) * dt(b),
        Node::Sin(x) => x.cos() * dt(x),
        Node::Cos(x) => -x.sin() * dt(x),
    }
}

/// `d/ds` along the link: `u(s) -> u'(s)`, `s -> 1`; end values and everything else are constant.
pub fn ds(e: &Expr) -> Expr {
    match e.node() {
        Node::Num(_) => Expr::zero(),
        Node::Sym(s) => match s {
            Sym::Field { field, link, ds, dt, at: At::S } => {
                Expr::sym(Sym::Field { field: *field, link: *link, ds: ds + 1, dt: *dt, at: At::S })
            }
            Sym::SteadyForce { link, ds } => Expr::sym(Sym::SteadyForce { link: *link, ds: ds + 1 }),
            Sym::Coord => Expr::one(),
            _ => Expr::zero(),
        },
        Node::Add(t) => Expr::add(t.iter().map(ds)),
        Node::Mul(f) => product_rule(f, ds),
        Node::Pow(b, n) => Expr::num(*n as f64) * b.pow(n - 1) * ds(b),
        Node::Sin(x) => x.cos() * ds(x),
        Node::Cos(x) => -x.sin() * ds(x),
    }
}

/// `(f1 f2 ... fn)' = sum_i f1 ... fi' ... fn`.
fn product_rule(f: &[Expr], d: fn(&Expr) -> Expr) -> Expr {
    Expr::add(
        (0..f.len())
            .map(|i| Expr::mul(f.iter().enumerate().map(|(j, g)| if i == j { d(g) } else { g.clone() }))),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::parse_test_expr as e;

    fn phi(j: usize, order: u8) -> Expr {
        Expr::sym(Sym::Joint { joint: j, order })
    }

    #[test]
    fn chain_rule_through_joint_angles() {
        let x = (phi(1, 0) + phi(2, 0)).cos();
        assert_eq!(dt(&x), -(phi(1, 0) + phi(2, 0)).sin() * (phi(1, 1) + phi(2, 1)));
        let second = dt(&dt(&phi(1, 0).sin())).expand();
        let expected = (-(phi(1, 0).sin()) * phi(1, 1).pow(2) + phi(1, 0).cos() * phi(1, 2)).expand();
        assert_eq!(second, expected);
    }

    #[test]
    fn product_and_power_rules() {
        let u =
            Expr::sym(Sym::Field { field: crate::symbolic::Field::Axial, link: 1, ds: 0, dt: 0, at: At::S });
        let ut = dt(&u);
        assert_eq!(dt(&(u.pow(3))), Expr::num(3.0) * u.pow(2) * ut.clone());
        assert_eq!(ds(&(Expr::sym(Sym::Coord) * u.clone())), u.clone() + Expr::sym(Sym::Coord) * ds(&u));
        assert_eq!(dt(&e("x*y")), Expr::zero());
    }
}
