//! Trigonometric rewrite rules, as data, and the simplifier that applies them to fixpoint.
//!
//! Each rule joins two terms of a sum that share a coefficient `c` (up to sign) and a cofactor
//! `R`. Matching works on the expanded sum, so a rule fires wherever its pair occurs inside any
//! larger sum, whatever the other factors are.

use super::expr::{Expr, ExprMap, Node};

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

/// A term as coefficient times its factor bases with their powers, sorted by base.
#[derive(Clone, PartialEq)]
struct Term {
    coefficient: f64,
    powers: Vec<(Expr, i32)>,
}

impl Term {
    fn of(e: &Expr) -> Term {
        let (coefficient, m) = e.split_coefficient();
        let factors = match m.node() {
            Node::Mul(f) => f.as_slice(),
            _ if m.is_one() => &[],
            _ => std::slice::from_ref(&m),
        };
        let mut powers: Vec<(Expr, i32)> = Vec::with_capacity(factors.len());
        for f in factors {
            let (base, n) = match f.node() {
                Node::Pow(b, n) => (b, *n),
                _ => (f, 1),
            };
            match powers.iter_mut().find(|(b, _)| b == base) {
                Some((_, k)) => *k += n,
                None => powers.push((base.clone(), n)),
            }
        }
        powers.sort_by(|x, y| x.0.cmp(&y.0));
        Term { coefficient, powers }
    }

    fn expr(&self) -> Expr {
        Expr::mul(
            std::iter::once(Expr::num(self.coefficient)).chain(self.powers.iter().map(|(b, n)| b.pow(*n))),
        )
    }

    fn power(&self, base: &Expr) -> i32 {
        self.powers.iter().find(|(b, _)| b == base).map_or(0, |(_, n)| *n)
    }

    /// The cofactor left after removing `pattern` on angles `(a, b)` (each given as its sine
    /// and cosine), if the term has it.
    fn without(&self, pattern: Pattern, a: &(Expr, Expr), b: &(Expr, Expr)) -> Option<Vec<(Expr, i32)>> {
        let wanted =
            [(&a.0, pattern.sin_a), (&a.1, pattern.cos_a), (&b.0, pattern.sin_b), (&b.1, pattern.cos_b)];
        if wanted.iter().any(|(base, n)| *n != 0 && self.power(base) < *n) {
            return None;
        }
        let removed = |base: &Expr| wanted.iter().filter(|(b, _)| *b == base).map(|(_, n)| n).sum::<i32>();
        Some(
            self.powers
                .iter()
                .map(|(base, n)| (base.clone(), n - removed(base)))
                .filter(|(base, n)| *n != 0 || removed(base) == 0)
                .collect(),
        )
    }

    /// The distinct angles `x` of the `sin x` / `cos x` factors of this term, in order, each
    /// with the powers of its sine and its cosine. (The factor bases are sorted with every `sin`
    /// before every `cos`, so one angle need not repeat adjacently.)
    fn angles(&self) -> Vec<(&Expr, i32, i32)> {
        let mut angles: Vec<(&Expr, i32, i32)> = Vec::new();
        for (base, n) in &self.powers {
            let (x, sin) = match base.node() {
                Node::Sin(x) => (x, true),
                Node::Cos(x) => (x, false),
                _ => continue,
            };
            let k = match angles.iter().position(|(a, _, _)| *a == x) {
                Some(k) => k,
                None => {
                    angles.push((x, 0, 0));
                    angles.len() - 1
                }
            };
            if sin {
                angles[k].1 += n;
            } else {
                angles[k].2 += n;
            }
        }
        angles.sort_by(|x, y| x.0.cmp(y.0));
        angles
    }
}

/// A place where a rule could join two terms: the rule, its angles, the common cofactor and the
/// coefficient of the first term (the second carries it times the rule's sign).
type MatchKey = (usize, Expr, Expr, Vec<(Expr, i32)>, u64);

/// Of one term, `(rule group, a, b)` with the cofactor and the index of the partner's monomial
/// among the terms, if it is one.
type Lookup = ((usize, usize, usize), Vec<(Expr, i32)>, Option<usize>);

impl Pattern {
    fn same(self, o: Pattern) -> bool {
        (self.sin_a, self.cos_a, self.sin_b, self.cos_b) == (o.sin_a, o.cos_a, o.sin_b, o.cos_b)
    }
    /// The pattern with its angles exchanged.
    fn swapped(self) -> Pattern {
        p(self.sin_b, self.cos_b, self.sin_a, self.cos_a)
    }
}

impl Rule {
    /// Whether exchanging the angles maps the rule's pair of terms onto itself: an occurrence
    /// on `(b, a)` is then the pair of the one on `(a, b)`, whose key comes first.
    fn symmetric(&self) -> bool {
        self.two_angles && self.first.same(self.first.swapped()) && self.second.same(self.second.swapped())
    }
}

/// Every pair of `terms` that a rule could join, by its key, with the indices of its first-
/// and second-pattern terms. A first-pattern occurrence determines its partner term entirely
/// (coefficient, cofactor and pattern), and the terms of a canonical sum are distinct: the
/// partner is looked up by its monomial, so that each term is matched in one pass without
/// comparing every pair of terms. Rules of the same patterns (a sum and a difference) share the
/// lookup, and of a symmetric rule only the occurrence whose key comes first is listed (the
/// other one pairs the same two terms, later).
fn candidates(terms: &[Expr]) -> Vec<(MatchKey, usize, usize)> {
    // Every rule's first pattern is of degree two in sines and cosines: other terms can only be
    // partners.
    let firsts: Vec<usize> = (0..terms.len()).filter(|&i| trig_degree(&terms[i]) >= 2).collect();
    if firsts.is_empty() {
        return Vec::new();
    }
    let by_monomial: ExprMap<usize> =
        terms.iter().enumerate().map(|(i, t)| (t.split_coefficient().1, i)).collect();
    // The first rule of the same patterns as each.
    let group: Vec<usize> = RULES
        .iter()
        .map(|r| {
            RULES
                .iter()
                .position(|q| {
                    q.first.same(r.first) && q.second.same(r.second) && q.two_angles == r.two_angles
                })
                .unwrap_or(0)
        })
        .collect();
    let mut out = Vec::new();
    for i in firsts {
        let t = &terms[i];
        let term = Term::of(t);
        let angles = term.angles();
        if angles.is_empty() {
            continue;
        }
        let mut looked_up: Vec<Lookup> = Vec::new();
        for (r, rule) in RULES.iter().enumerate() {
            let p = rule.first;
            let symmetric = rule.symmetric();
            for (ka, &(a, sin_a, cos_a)) in angles.iter().enumerate() {
                if sin_a < p.sin_a || cos_a < p.cos_a {
                    continue;
                }
                for (kb, &(b, sin_b, cos_b)) in angles.iter().enumerate() {
                    if (kb != ka) != rule.two_angles || sin_b < p.sin_b || cos_b < p.cos_b {
                        continue;
                    }
                    if symmetric && kb < ka {
                        continue;
                    }
                    let key = (group[r], ka, kb);
                    let k = match looked_up.iter().position(|(k, _, _)| *k == key) {
                        Some(k) => k,
                        None => {
                            let (trig_a, trig_b) = ((a.sin(), a.cos()), (b.sin(), b.cos()));
                            let Some(rest) = term.without(p, &trig_a, &trig_b) else { continue };
                            let q = rule.second;
                            let partner = Expr::mul(rest.iter().map(|(base, n)| base.pow(*n)).chain([
                                trig_a.0.pow(q.sin_a),
                                trig_a.1.pow(q.cos_a),
                                trig_b.0.pow(q.sin_b),
                                trig_b.1.pow(q.cos_b),
                            ]));
                            looked_up.push((key, rest, by_monomial.get(&partner).copied()));
                            looked_up.len() - 1
                        }
                    };
                    let (_, rest, partner) = &looked_up[k];
                    let wanted = (term.coefficient * rule.sign).to_bits();
                    if let Some(j) = *partner
                        && j != i
                        && terms[j].coefficient().to_bits() == wanted
                    {
                        out.push(((r, a.clone(), b.clone(), rest.clone(), term.coefficient.to_bits()), i, j));
                    }
                }
            }
        }
    }
    out
}

/// The total power of the `sin`/`cos` factors of a term (negative powers not counted).
fn trig_degree(t: &Expr) -> i32 {
    let factors = match t.node() {
        Node::Mul(f) => f.as_slice(),
        _ => std::slice::from_ref(t),
    };
    let mut degree = 0;
    for f in factors {
        degree += match f.node() {
            Node::Sin(_) | Node::Cos(_) => 1,
            Node::Pow(b, n) if *n > 0 && matches!(b.node(), Node::Sin(_) | Node::Cos(_)) => *n,
            _ => 0,
        };
    }
    degree
}

/// Joins as many disjoint pairs of `terms` as the rules allow, in one pass, in the order of
/// their keys; `None` if none.
fn join_pass(terms: &[Expr]) -> Option<Vec<Expr>> {
    let mut pairs = candidates(terms);
    if pairs.is_empty() {
        return None;
    }
    pairs.sort_by(|x, y| x.0.cmp(&y.0));
    let mut used = vec![false; terms.len()];
    let mut joined = Vec::new();
    for ((r, a, b, rest, coefficient), i, j) in pairs {
        if used[i] || used[j] {
            continue;
        }
        used[i] = true;
        used[j] = true;
        let cofactor = Term { coefficient: f64::from_bits(coefficient), powers: rest };
        joined.push(cofactor.expr() * (RULES[r].result)(&a, &b));
    }
    joined.extend(terms.iter().zip(&used).filter(|(_, u)| !**u).map(|(t, _)| t.clone()));
    Some(joined)
}

/// Expands and applies [`RULES`] to every sum until none fires. Memoised per node, as is each
/// pass over a subtree: a subtree shared by many expressions is simplified once.
pub fn simplify(e: &Expr) -> Expr {
    e.simplified_by(|e| {
        let mut current = e.expand();
        loop {
            let next = join_everywhere(&current);
            if next == current {
                return current;
            }
            current = next.expand();
        }
    })
}

/// One bottom-up pass: every sum's terms joined by the rules until none fires, after its
/// children were.
fn join_everywhere(e: &Expr) -> Expr {
    e.joined_by(|e| {
        let children = e.child_slice();
        let rebuilt = if children.is_empty() {
            e.clone()
        } else {
            let new: Vec<Expr> = children.iter().map(join_everywhere).collect();
            if new.iter().zip(children).all(|(a, b)| a == b) { e.clone() } else { e.with_children(new) }
        };
        match rebuilt.node() {
            Node::Add(_) if rebuilt.is_marked() => rebuilt,
            Node::Add(terms) => {
                let mut terms = terms.clone();
                while let Some(joined) = join_pass(&terms) {
                    terms = Expr::add(joined).expand().terms();
                }
                let out = Expr::add(terms);
                // No rule joins two of its terms: the next pass over it need not look again.
                out.mark();
                out
            }
            _ => rebuilt,
        }
    })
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
        assert_eq!(t.angles(), vec![(&e("a"), 1, 1), (&e("b"), 1, 2)]);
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
