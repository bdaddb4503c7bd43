//! Trigonometric rewrite rules, as data, and the simplifier that applies them to fixpoint.
//!
//! Each rule joins two terms of a sum that share a coefficient `c` (up to sign) and a cofactor
//! `R`. Matching works on the expanded sum, so a rule fires wherever its pair occurs inside any
//! larger sum, whatever the other factors are.

use std::collections::{BTreeMap, BTreeSet};

use super::expr::{Expr, Node};

/// Which trigonometric factors a term must carry: `(sin a, cos a, sin b, cos b)` powers.
#[derive(Clone, Copy)]
struct Pattern {
    sin_a: i32,
    cos_a: i32,
    sin_b: i32,
    cos_b: i32,
}

/// A two-term identity `c R P1 + (sign c) R P2 -> c R result(a, b)`.
pub struct Rule {
    /// Short name, used in tests and in the derivation log.
    pub name: &'static str,
    /// The identity, as a formula.
    pub identity: &'static str,
    first: Pattern,
    second: Pattern,
    /// `+1` when the second term has the first's coefficient, `-1` when its negative.
    sign: f64,
    /// `false` for one-angle rules (`b` is `a`).
    two_angles: bool,
    result: fn(&Expr, &Expr) -> Expr,
}

const fn p(sin_a: i32, cos_a: i32, sin_b: i32, cos_b: i32) -> Pattern {
    Pattern { sin_a, cos_a, sin_b, cos_b }
}

/// The rule set, tried in order.
pub const RULES: &[Rule] = &[
    Rule {
        name: "cos_sum",
        identity: "cos a cos b - sin a sin b = cos(a + b)",
        first: p(0, 1, 0, 1),
        second: p(1, 0, 1, 0),
        sign: -1.0,
        two_angles: true,
        result: |a, b| (a + b).cos(),
    },
    Rule {
        name: "cos_difference",
        identity: "cos a cos b + sin a sin b = cos(a - b)",
        first: p(0, 1, 0, 1),
        second: p(1, 0, 1, 0),
        sign: 1.0,
        two_angles: true,
        result: |a, b| (a - b).cos(),
    },
    Rule {
        name: "sin_sum",
        identity: "sin a cos b + cos a sin b = sin(a + b)",
        first: p(1, 0, 0, 1),
        second: p(0, 1, 1, 0),
        sign: 1.0,
        two_angles: true,
        result: |a, b| (a + b).sin(),
    },
    Rule {
        name: "sin_difference",
        identity: "sin a cos b - cos a sin b = sin(a - b)",
        first: p(1, 0, 0, 1),
        second: p(0, 1, 1, 0),
        sign: -1.0,
        two_angles: true,
        result: |a, b| (a - b).sin(),
    },
    Rule {
        name: "pythagoras",
        identity: "sin^2 a + cos^2 a = 1",
        first: p(2, 0, 0, 0),
        second: p(0, 2, 0, 0),
        sign: 1.0,
        two_angles: false,
        result: |_, _| Expr::one(),
    },
];

/// A term as coefficient times a map of factor bases to powers.
#[derive(Clone, PartialEq)]
struct Term {
    coefficient: f64,
    powers: BTreeMap<Expr, i32>,
}

impl Term {
    fn of(e: &Expr) -> Term {
        let (coefficient, m) = e.split_coefficient();
        let mut powers = BTreeMap::new();
        let factors = match m.node() {
            Node::Mul(f) => f.clone(),
            _ if m == Expr::one() => vec![],
            _ => vec![m.clone()],
        };
        for f in factors {
            match f.node() {
                Node::Pow(b, n) => *powers.entry(b.clone()).or_insert(0) += n,
                _ => *powers.entry(f.clone()).or_insert(0) += 1,
            }
        }
        Term { coefficient, powers }
    }

    fn expr(&self) -> Expr {
        Expr::mul(
            std::iter::once(Expr::num(self.coefficient)).chain(self.powers.iter().map(|(b, n)| b.pow(*n))),
        )
    }

    /// The cofactor left after removing `pattern` on angles `(a, b)`, if the term has it.
    fn without(&self, pattern: Pattern, a: &Expr, b: &Expr) -> Option<BTreeMap<Expr, i32>> {
        let mut rest = self.powers.clone();
        for (base, n) in [
            (a.sin(), pattern.sin_a),
            (a.cos(), pattern.cos_a),
            (b.sin(), pattern.sin_b),
            (b.cos(), pattern.cos_b),
        ] {
            if n == 0 {
                continue;
            }
            let have = rest.get(&base).copied().unwrap_or(0);
            if have < n {
                return None;
            }
            if have == n {
                rest.remove(&base);
            } else {
                rest.insert(base, have - n);
            }
        }
        Some(rest)
    }

    /// The distinct angles `x` of the `sin x` / `cos x` factors of this term, in order. (The
    /// factor bases are sorted with every `sin` before every `cos`, so one angle need not
    /// repeat adjacently: a set removes the duplicates.)
    fn angles(&self) -> Vec<Expr> {
        let angles: BTreeSet<Expr> = self
            .powers
            .keys()
            .filter_map(|b| match b.node() {
                Node::Sin(x) | Node::Cos(x) => Some(x.clone()),
                _ => None,
            })
            .collect();
        angles.into_iter().collect()
    }
}

/// A place where a rule could join two terms: the rule, its angles, the common cofactor and the
/// coefficient the partner must carry.
type MatchKey = (usize, Expr, Expr, Vec<(Expr, i32)>, u64);

/// Every pattern occurrence in `terms`, keyed so that a first-pattern occurrence and its
/// second-pattern partner share the key: one pass finds all joinable pairs without comparing
/// every pair of terms.
fn occurrences(parsed: &[Term]) -> (BTreeMap<MatchKey, Vec<usize>>, BTreeMap<MatchKey, Vec<usize>>) {
    let mut firsts: BTreeMap<MatchKey, Vec<usize>> = BTreeMap::new();
    let mut seconds: BTreeMap<MatchKey, Vec<usize>> = BTreeMap::new();
    for (idx, term) in parsed.iter().enumerate() {
        let angles = term.angles();
        for (r, rule) in RULES.iter().enumerate() {
            for a in &angles {
                let bs: Vec<&Expr> =
                    if rule.two_angles { angles.iter().filter(|b| *b != a).collect() } else { vec![a] };
                for b in bs {
                    if let Some(rest) = term.without(rule.first, a, b) {
                        let key =
                            (r, a.clone(), b.clone(), rest.into_iter().collect(), term.coefficient.to_bits());
                        firsts.entry(key).or_default().push(idx);
                    }
                    if let Some(rest) = term.without(rule.second, a, b) {
                        let wanted = (term.coefficient / rule.sign).to_bits();
                        seconds
                            .entry((r, a.clone(), b.clone(), rest.into_iter().collect(), wanted))
                            .or_default()
                            .push(idx);
                    }
                }
            }
        }
    }
    (firsts, seconds)
}

/// Joins as many disjoint pairs of `terms` as the rules allow, in one pass; `None` if none.
fn join_pass(terms: &[Expr]) -> Option<Vec<Expr>> {
    let parsed: Vec<Term> = terms.iter().map(Term::of).collect();
    let (firsts, seconds) = occurrences(&parsed);
    let mut used = vec![false; terms.len()];
    let mut joined = Vec::new();
    for (key, first_idx) in &firsts {
        let Some(second_idx) = seconds.get(key) else { continue };
        let (r, a, b, rest, coefficient) = key;
        for &i in first_idx {
            if used[i] {
                continue;
            }
            if let Some(&j) = second_idx.iter().find(|&&j| j != i && !used[j]) {
                used[i] = true;
                used[j] = true;
                let cofactor = Term {
                    coefficient: f64::from_bits(*coefficient),
                    powers: rest.iter().cloned().collect(),
                };
                joined.push(cofactor.expr() * (RULES[*r].result)(a, b));
            }
        }
    }
    if joined.is_empty() {
        return None;
    }
    joined.extend(terms.iter().zip(&used).filter(|(_, u)| !**u).map(|(t, _)| t.clone()));
    Some(joined)
}

/// Expands and applies [`RULES`] to every sum until none fires.
pub fn simplify(e: &Expr) -> Expr {
    let mut current = e.expand();
    loop {
        let next = current.map_bottom_up(&mut |node| match node.node() {
            Node::Add(terms) => {
                let mut terms = terms.clone();
                while let Some(joined) = join_pass(&terms) {
                    terms = Expr::add(joined).expand().terms();
                }
                Expr::add(terms)
            }
            _ => node,
        });
        if next == current {
            return current;
        }
        current = next.expand();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::Sym;
    use crate::symbolic::parse_test_expr as e;

    macro_rules! simplifies {
        ($($from:literal => $to:literal),* $(,)?) => {$(
            assert_eq!(simplify(&e($from)), simplify(&e($to)), "{} => {}", $from, $to);
        )*};
    }

    #[test]
    fn each_rule_fires_on_its_pattern() {
        simplifies!(
            "cos(a)*cos(b) - sin(a)*sin(b)" => "cos(a + b)",
            "cos(a)*cos(b) + sin(a)*sin(b)" => "cos(a - b)",
            "sin(a)*cos(b) + cos(a)*sin(b)" => "sin(a + b)",
            "sin(a)*cos(b) - cos(a)*sin(b)" => "sin(a - b)",
            "sin(a)^2 + cos(a)^2" => "1",
        );
    }

    #[test]
    fn rules_fire_inside_larger_sums_with_cofactors() {
        simplifies!(
            "3*x*y*cos(a)*cos(b) - 3*x*y*sin(a)*sin(b) + z" => "3*x*y*cos(a + b) + z",
            "x*sin(a)^2 + x*cos(a)^2 + y" => "x + y",
            "cos(a)*cos(b+c) - sin(a)*sin(b+c)" => "cos(a + b + c)",
            "-(cos(a)*sin(b) + sin(a)*cos(b))" => "-sin(a + b)",
        );
    }

    #[test]
    fn unrelated_terms_are_left_alone() {
        let x = e("cos(a)*cos(b) + sin(a)*sin(c)");
        assert_eq!(simplify(&x), x.expand());
        let y = e("cos(a)*cos(b) - 2*sin(a)*sin(b)");
        assert_ne!(simplify(&y), e("cos(a + b)"));
    }

    #[test]
    fn each_angle_is_listed_once() {
        let t = Term::of(&e("x*sin(a)*cos(a)*sin(b)*cos(b)^2"));
        assert_eq!(t.angles(), vec![e("a"), e("b")]);
    }

    /// `P1 + sign P2 = result` holds for the rule data itself, tested by evaluation at
    /// pseudo-random angles (the `identity` text is for people; this checks what runs).
    #[test]
    fn every_rule_is_an_identity() {
        let monomial = |q: Pattern, a: &Expr, b: &Expr| {
            a.sin().pow(q.sin_a) * a.cos().pow(q.cos_a) * b.sin().pow(q.sin_b) * b.cos().pow(q.cos_b)
        };
        let (a, b) = (e("a"), e("b"));
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut uniform = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 20.0 - 10.0
        };
        for rule in RULES {
            let b = if rule.two_angles { b.clone() } else { a.clone() };
            let lhs = monomial(rule.first, &a, &b) + Expr::num(rule.sign) * monomial(rule.second, &a, &b);
            let rhs = (rule.result)(&a, &b);
            for _ in 0..200 {
                let (va, vb) = (uniform(), uniform());
                let at = |s: &Sym| match s {
                    Sym::Named(n) if n == "a" => va,
                    Sym::Named(n) if n == "b" => vb,
                    _ => f64::NAN,
                };
                let (l, r) = (lhs.eval(&at), rhs.eval(&at));
                assert!((l - r).abs() < 1e-12, "{}: {l} != {r} at a = {va}, b = {vb}", rule.name);
            }
            assert_eq!(simplify(&(e("3*x") * &lhs)), simplify(&(e("3*x") * rhs)), "{}", rule.name);
        }
    }
}
