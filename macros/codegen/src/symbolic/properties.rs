//! Properties of the engine on seeded random expressions (sums, products, integer powers of
//! either sign, `sin`/`cos`, numbers): expansion is idempotent and, like simplification, keeps
//! the value; `d/dt` agrees with finite differences along a trajectory; the Unicode printer's
//! text parses back (through `parse_test_expr`) to the expression.
//!
//! Values are compared against a rounding-error scale: for a tree evaluated in floating point the
//! error is of order `eps * scale`, with `scale` the value computed with every term and factor
//! replaced by its magnitude (see [`scale`]). Points near a pole are skipped, and counted.

use super::diff::dt;
use super::expr::{At, Expr, Field, Node, Param, Sym};
use super::print::unicode;
use super::rules::simplify;

/// SplitMix64: a tiny, seeded, reproducible generator.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    /// Uniform in `[lo, hi)`.
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

const NUMBERS: [f64; 10] = [1.0, 2.0, 3.0, 0.5, 1.5, -1.0, -2.0, -0.5, 0.25, 4.0];

/// A random expression of at most `depth` levels over `leaves` and [`NUMBERS`].
fn random_expr(r: &mut Rng, depth: u32, leaves: &[Expr]) -> Expr {
    node(r, depth, depth, leaves, false)
}

/// A random polynomial: sums, products and positive powers only.
fn random_polynomial(r: &mut Rng, depth: u32, leaves: &[Expr]) -> Expr {
    node(r, depth, depth, leaves, true)
}

/// A random subtree: a leaf at depth 0, or with probability 1/6 below the root.
fn node(r: &mut Rng, depth: u32, root: u32, leaves: &[Expr], polynomial: bool) -> Expr {
    if depth == 0 || (depth < root && r.below(6) == 0) {
        return if r.below(10) < 7 {
            leaves[r.below(leaves.len())].clone()
        } else {
            Expr::num(NUMBERS[r.below(NUMBERS.len())])
        };
    }
    let sub = |r: &mut Rng| node(r, depth - 1, root, leaves, polynomial);
    match r.below(if polynomial { 5 } else { 7 }) {
        0 | 1 => {
            let n = 2 + r.below(2);
            Expr::add((0..n).map(|_| sub(r)).collect::<Vec<_>>())
        }
        2 | 3 => {
            let n = 2 + r.below(2);
            Expr::mul((0..n).map(|_| sub(r)).collect::<Vec<_>>())
        }
        4 if polynomial => sub(r).pow(2 + r.below(2) as i32),
        4 => sub(r).pow([-2, -1, 2, 3][r.below(4)]),
        5 => sub(r).sin(),
        _ => sub(r).cos(),
    }
}

/// The rounding-error scale of evaluating `e` (module docs); `None` at (or near) a pole, where
/// a base raised to a negative power has lost most of its digits to cancellation, or where a
/// value is not finite.
fn scale(e: &Expr, at: &impl Fn(&Sym) -> f64) -> Option<f64> {
    let s = match e.node() {
        Node::Num(n) => n.value().abs(),
        Node::Sym(s) => at(s).abs(),
        Node::Add(t) => t.iter().map(|t| scale(t, at)).sum::<Option<f64>>()?,
        Node::Mul(f) => f.iter().map(|f| scale(f, at)).product::<Option<f64>>()?,
        Node::Pow(b, n) if *n > 0 => scale(b, at)?.powi(*n),
        // d(b^n) = n b^(n-1) db: the relative error of b, magnified n times.
        Node::Pow(b, n) => {
            let (v, s) = (b.eval(at).abs(), scale(b, at)?);
            if v < 1e-3 * s || v < 1e-6 {
                return None;
            }
            v.powi(*n) * f64::from(n.abs()) * (s / v)
        }
        // |sin x|, |cos x| <= 1, and their error is at most that of x.
        Node::Sin(x) | Node::Cos(x) => 1.0 + scale(x, at)?,
    };
    s.is_finite().then_some(s)
}

/// `true` if the tree holds a non-finite number (a singular subexpression folded to `inf`).
fn has_non_finite(e: &Expr) -> bool {
    match e.as_num() {
        Some(x) => !x.is_finite(),
        None => e.children().iter().any(has_non_finite),
    }
}

/// The smallest `|b|` of the bases `b` raised to negative powers in `e` (`inf` if none).
fn nearest_pole(e: &Expr, at: &impl Fn(&Sym) -> f64) -> f64 {
    let own = match e.node() {
        Node::Pow(b, n) if *n < 0 => b.eval(at).abs(),
        _ => f64::INFINITY,
    };
    e.children().iter().map(|c| nearest_pole(c, at)).fold(own, f64::min)
}

fn named(names: &[&str]) -> Vec<Expr> {
    names.iter().map(|n| Expr::named(n)).collect()
}

/// Values of the named symbols, fresh for each point.
fn point(r: &mut Rng) -> impl Fn(&Sym) -> f64 + use<> {
    let values: Vec<f64> = (0..5).map(|_| r.uniform(-2.0, 2.0)).collect();
    move |s: &Sym| match s {
        Sym::Named(n) => values[(n.as_bytes()[0] - b'a') as usize],
        _ => f64::NAN,
    }
}

/// Worst observed `|difference| / max(scale, 1)` and the counts, for the test's summary line.
#[derive(Default)]
struct Worst {
    ratio: f64,
    compared: usize,
    skipped: usize,
}
impl Worst {
    /// Checks that every `(expression, value)` of `pairs` has the first one's value within
    /// `tol * max(scale, 1)`.
    fn check(&mut self, what: &str, e: &Expr, pairs: &[(&Expr, f64)], scale: f64, tol: f64) {
        let reference = pairs[0].1;
        for (other, value) in &pairs[1..] {
            let ratio = (value - reference).abs() / scale.max(1.0);
            assert!(ratio <= tol, "{what}: {e:?} = {reference} but {other:?} = {value} (scale {scale})");
            self.ratio = self.ratio.max(ratio);
        }
        self.compared += 1;
    }
}

const CASES: usize = 2000;
const TOLERANCE: f64 = 1e-9;

#[test]
fn expansion_is_idempotent_and_a_sum_of_monomials() {
    let mut r = Rng(0x5eed_0001);
    // Few symbols make sums that cancel to equal factors only once expanded more likely.
    let (few, many) = (named(&["a", "b"]), named(&["a", "b", "c", "d", "e"]));
    for case in 0..CASES {
        let e = random_expr(&mut r, 3, if case % 2 == 0 { &few } else { &many });
        let x = e.expand();
        assert_eq!(x.expand(), x, "expand is not idempotent on {e:?}");
        for t in x.terms() {
            assert!(is_monomial(&t), "{t:?} in the expansion of {e:?} is no monomial");
        }
    }
}

/// The expansion of a polynomial is unique, so a product of a polynomial `p` and a disguised copy
/// `q = p + r s - expand(r s)` (equal to `p` only once expanded) expands like `p^2`: the product
/// rebuilt from expanded factors merges `p p` into `p^2`, which must be multiplied out as well.
#[test]
fn factors_equal_only_once_expanded_still_multiply_out() {
    let mut r = Rng(0x5eed_0003);
    let leaves = named(&["a", "b", "c"]);
    for _ in 0..CASES / 4 {
        let p = random_polynomial(&mut r, 2, &leaves);
        let rs = random_polynomial(&mut r, 1, &leaves) * random_polynomial(&mut r, 1, &leaves);
        let q = &p + &rs - rs.expand();
        let x = Expr::named("x");
        let expected = (&x * p.pow(2)).expand();
        assert_eq!(Expr::mul([x, p.clone(), q]).expand(), expected, "p = {p:?}, r s = {rs:?}");
    }
}

/// A product of symbols, `sin`/`cos` of expanded arguments, powers of those and negative powers
/// of expanded sums.
fn is_monomial(t: &Expr) -> bool {
    let factor = |f: &Expr| match f.node() {
        Node::Num(_) | Node::Sym(_) => true,
        Node::Sin(x) | Node::Cos(x) => x.terms().iter().all(is_monomial),
        Node::Pow(b, n) => match b.node() {
            Node::Add(terms) => *n < 0 && terms.iter().all(is_monomial),
            _ => is_monomial(b),
        },
        Node::Add(_) | Node::Mul(_) => false,
    };
    match t.node() {
        Node::Mul(f) => f.iter().all(factor),
        Node::Add(_) => false,
        _ => factor(t),
    }
}

#[test]
fn expansion_and_simplification_keep_the_value() {
    let mut r = Rng(0x5eed_0002);
    let leaves = named(&["a", "b", "c", "d", "e"]);
    let mut worst = Worst::default();
    let mut singular = 0;
    for _ in 0..CASES {
        let e = random_expr(&mut r, 3, &leaves);
        let (x, s) = (e.expand(), simplify(&e));
        if has_non_finite(&x) || has_non_finite(&s) {
            singular += 1;
            continue;
        }
        for _ in 0..3 {
            let at = point(&mut r);
            let scales = [scale(&e, &at), scale(&x, &at), scale(&s, &at)];
            let Some(sc) = scales.iter().copied().sum::<Option<f64>>() else {
                worst.skipped += 1;
                continue;
            };
            let pairs = [(&e, e.eval(&at)), (&x, x.eval(&at)), (&s, s.eval(&at))];
            worst.check("expand/simplify", &e, &pairs, sc, TOLERANCE);
        }
    }
    eprintln!(
        "expand/simplify: {} points compared, {} skipped near poles, {singular} singular cases, worst error {:.1e} of scale",
        worst.compared, worst.skipped, worst.ratio
    );
    assert!(worst.skipped * 10 < worst.compared && singular * 20 < CASES);
}

/// `f(t) = A sin(w t + p) + B t + C t^2/2` and its derivatives, with `(A, w, p, B, C)` drawn
/// from `key`: one smooth trajectory per chain of time derivatives.
fn wave(key: u64, order: u8, t: f64) -> f64 {
    let mut r = Rng(key.wrapping_mul(0x2545_f491_4f6c_dd1d));
    let (a, w, p) = (r.uniform(0.5, 1.5), r.uniform(0.5, 2.0), r.uniform(0.0, 6.3));
    let (b, c) = (r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0));
    let x = w * t + p + f64::from(order) * std::f64::consts::FRAC_PI_2;
    a * w.powi(i32::from(order)) * x.sin()
        + match order {
            0 => b * t + c * t * t / 2.0,
            1 => b + c * t,
            2 => c,
            _ => 0.0,
        }
}

/// Every symbol at time `t` of one consistent motion: `phi_j -> omega_j -> eps_j` are one
/// trajectory's derivatives, `theta_i = phi_1 + ... + phi_i`, each field (point, axis and `s`
/// derivative) its own trajectory in `t`; parameters and free symbols are constant.
fn along(t: f64) -> impl Fn(&Sym) -> f64 {
    move |s: &Sym| match s {
        Sym::Joint { joint, order } => wave(*joint as u64, *order, t),
        Sym::Absolute { link, order } => (1..=*link).map(|j| wave(j as u64, *order, t)).sum(),
        Sym::Field { field, link, ds, dt, at } => {
            let key = 100 + 64 * (*field as u64) + 16 * (*at as u64) + 4 * (*link as u64) + u64::from(*ds);
            wave(key, *dt, t)
        }
        Sym::Param(p, i) => 1.0 + 0.25 * (*p as usize + *i) as f64,
        _ => 0.7,
    }
}

/// `f'(t)` by the fourth-order central difference.
fn central_difference(f: impl Fn(f64) -> f64, t: f64, h: f64) -> f64 {
    (f(t - 2.0 * h) - 8.0 * f(t - h) + 8.0 * f(t + h) - f(t + 2.0 * h)) / (12.0 * h)
}

#[test]
fn time_derivatives_match_finite_differences_along_a_trajectory() {
    let joint = |joint, order| Expr::sym(Sym::Joint { joint, order });
    let absolute = |link, order| Expr::sym(Sym::Absolute { link, order });
    let field = |field, link, ds, dt, at| Expr::sym(Sym::Field { field, link, ds, dt, at });
    let leaves = [
        joint(1, 0),
        joint(2, 0),
        joint(1, 1),
        joint(2, 2),
        absolute(1, 0),
        absolute(2, 0),
        absolute(2, 1),
        field(Field::Axial, 1, 0, 0, At::S),
        field(Field::Axial, 1, 1, 0, At::S),
        field(Field::GlobalX, 2, 0, 1, At::Tip),
        Expr::sym(Sym::Param(Param::Rho, 1)),
        Expr::named("a"),
    ];
    let (h, tol) = (1e-3, 1e-6);
    let mut r = Rng(0x5eed_0004);
    let (mut worst, mut unresolved) = (Worst::default(), 0);
    for _ in 0..CASES {
        let e = random_expr(&mut r, 3, &leaves);
        let first = dt(&e);
        let second = dt(&first);
        let t = r.uniform(-1.0, 1.0);
        let stencil = [-2.0, -1.0, 0.0, 1.0, 2.0].map(|k| t + k * h);
        let scales: Option<f64> =
            stencil.iter().flat_map(|&s| [&e, &first, &second].map(|x| scale(x, &along(s)))).sum();
        // Within a few steps of a pole the differences measure the pole, not the derivative.
        let near = [&e, &first].iter().map(|x| nearest_pole(x, &along(t))).fold(f64::INFINITY, f64::min);
        let (Some(sc), false) = (scales, near < 0.1) else {
            worst.skipped += 1;
            continue;
        };
        for (f, d) in [(&e, &first), (&first, &second)] {
            // Two step sizes: where they disagree the motion is too fast for the stencil (e.g.
            // `cos(1/eps^4)` with small `eps`), and the case says nothing about `d/dt`.
            let coarse = central_difference(|s| f.eval(&along(s)), t, h);
            let fine = central_difference(|s| f.eval(&along(s)), t, h / 2.0);
            if (coarse - fine).abs() > 0.1 * tol * sc.max(1.0) {
                unresolved += 1;
                continue;
            }
            worst.check("d/dt", f, &[(d, d.eval(&along(t))), (f, fine)], sc, tol);
        }
    }
    eprintln!(
        "d/dt: {} derivatives compared, {} cases skipped near poles, {unresolved} unresolved by the \
         differences, worst error {:.1e} of scale",
        worst.compared, worst.skipped, worst.ratio
    );
    assert!(worst.skipped * 10 < CASES && unresolved * 10 < CASES);
}

/// The Unicode text of an expression in named symbols, rewritten in the test notation of
/// [`parse_test_expr`]: superscripts become `^n`, `−` becomes `-` (unary `0-`), juxtaposition
/// `*`, scientific numbers plain decimals, and a fraction bar's denominator (every factor after
/// it, up to the end of the term) is parenthesised.
fn to_test_notation(text: &str) -> String {
    const SUPERSCRIPTS: &str = "⁰¹²³⁴⁵⁶⁷⁸⁹";
    let mut plain = String::new();
    let mut in_superscript = false;
    for c in text.chars() {
        let digit = SUPERSCRIPTS.chars().position(|s| s == c);
        if (digit.is_some() || c == '⁻') && !in_superscript {
            plain.push('^');
        }
        in_superscript = digit.is_some() || c == '⁻';
        match digit {
            Some(d) => plain.push(char::from(b'0' + d as u8)),
            None if c == '⁻' => plain.push('-'),
            None => plain.push(c),
        }
    }
    let plain = plain.replace(" + ", "+").replace(" − ", "-");
    let mut out = String::new();
    let (mut depth, mut open) = (0usize, Vec::new());
    let bytes: Vec<char> = plain.chars().collect();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let close_bars = |out: &mut String, open: &mut Vec<usize>, depth: usize| {
            while open.last() == Some(&depth) {
                open.pop();
                out.push(')');
            }
        };
        match c {
            '−' => out.push_str("0-"),
            ' ' => out.push('*'),
            '(' => {
                depth += 1;
                out.push('(');
            }
            ')' => {
                close_bars(&mut out, &mut open, depth);
                depth -= 1;
                out.push(')');
            }
            '+' | '-' => {
                close_bars(&mut out, &mut open, depth);
                out.push(c);
            }
            '/' if !bytes.get(i + 1).is_some_and(char::is_ascii_digit) => {
                open.push(depth);
                out.push_str("/(");
            }
            d if d.is_ascii_digit() => {
                let start = i;
                while i + 1 < bytes.len() && (bytes[i + 1].is_ascii_digit() || bytes[i + 1] == '.') {
                    i += 1;
                }
                if bytes.get(i + 1) == Some(&'e') {
                    i += 2;
                    while i + 1 < bytes.len() && (bytes[i + 1].is_ascii_digit() || bytes[i + 1] == '-') {
                        i += 1;
                    }
                }
                let token: String = bytes[start..=i].iter().collect();
                let value: f64 = token.parse().unwrap_or_else(|_| panic!("number {token} in {text}"));
                out.push_str(&format!("{value}"));
            }
            _ => out.push(c),
        }
        i += 1;
    }
    out.extend(open.iter().map(|_| ')'));
    out
}

#[test]
fn unicode_text_parses_back_to_the_expression() {
    let mut r = Rng(0x5eed_0005);
    let leaves = named(&["a", "b", "c", "d"]);
    let (mut exact, mut expanded, mut numeric) = (0, 0, Worst::default());
    for case in 0..CASES {
        let e = random_expr(&mut r, 3, &leaves);
        let e = if case % 2 == 0 { e } else { e.expand() };
        let text = unicode(&e);
        let back = super::parse_test_expr(&to_test_notation(&text));
        if back == e {
            exact += 1;
            continue;
        }
        // Parsing builds products in another order, and `2 (a + b)` alone is `2 a + 2 b`
        // while `2 (a + b) c` keeps its 2 outside: equal trees only once expanded.
        if back.expand() == e.expand() {
            expanded += 1;
            continue;
        }
        // Numbers such as 1/3 print as fractions that need not parse back to the same bits.
        for _ in 0..3 {
            let at = point(&mut r);
            let Some(sc) = scale(&e, &at) else { continue };
            numeric.check("unicode", &e, &[(&e, e.eval(&at)), (&back, back.eval(&at))], sc, 1e-12);
        }
    }
    eprintln!(
        "unicode: of {CASES}, {exact} parse back identically, {expanded} equal once expanded, the rest equal in \
         value (worst {:.1e} of scale)",
        numeric.ratio
    );
    assert!(exact + expanded + 10 >= CASES);
}

/// What `integrate_polynomial` and `powers_of_iw` rely on: every term of an expanded polynomial
/// is `c x^p` with `c` free of `x`, and the terms put back together are the expansion.
#[test]
fn expanded_polynomials_split_into_powers_of_a_symbol() {
    let mut r = Rng(0x5eed_0006);
    let leaves = named(&["a", "b", "c"]);
    let a = Sym::Named("a".into());
    for _ in 0..CASES {
        let e = random_polynomial(&mut r, 3, &leaves);
        let x = e.expand();
        let rebuilt = Expr::add(x.terms().iter().map(|t| {
            let (p, c) = t.split_power(&a).unwrap_or_else(|| panic!("{t:?} of {e:?} splits no power of a"));
            assert!(p >= 0, "{t:?}");
            c * Expr::sym(a.clone()).pow(p)
        }));
        assert_eq!(rebuilt, x, "{e:?}");
    }
}
