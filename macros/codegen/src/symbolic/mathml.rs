//! Printing for the browser: MathML Core (presentation markup), which browsers render natively,
//! so that the derived equations read as mathematics in rustdoc with no script and no network.
//!
//! Terms and factors come in the order of the Unicode and LaTeX printers. A sum wider than its
//! budget (in characters of its Unicode spelling, roughly) is broken into left-aligned rows of an
//! `<mtable>`, each continuation row starting with its sign.

use super::expr::{At, Expr, Field, Node, Sym};
use super::print::{
    Dialect, cached_width, fraction_parts, param_letter, plain_number, term_rank, write_cached,
};

/// The width of a displayed line, in characters: what the rustdoc page shows without scrolling.
pub const LINE: usize = 96;

const TIMES: &str = "<mspace width=\"0.1667em\"/>";

fn mi(s: &str) -> String {
    format!("<mi>{s}</mi>")
}

fn mn(s: &str) -> String {
    format!("<mn>{s}</mn>")
}

fn sub(base: String, index: usize) -> String {
    format!("<msub>{base}{}</msub>", mn(&index.to_string()))
}

fn paren(s: String) -> String {
    format!("<mrow><mo>(</mo>{s}<mo>)</mo></mrow>")
}

/// The symbol with its dots (time derivatives) and primes (derivatives in `s`).
fn symbol(s: &Sym) -> String {
    match s {
        Sym::Param(p, i) => sub(mi(param_letter(*p)), *i),
        Sym::Joint { joint, order } => match order {
            0 => sub(mi("φ"), *joint),
            1 => sub(mi("ω"), *joint),
            2 => sub(mi("ε"), *joint),
            n => format!(
                "<msubsup>{}{}{}</msubsup>",
                mi("φ"),
                mn(&joint.to_string()),
                paren(mn(&n.to_string()))
            ),
        },
        Sym::Absolute { link, order } => match order {
            0 => sub(mi("θ"), *link),
            1 => sub(mi("Ω"), *link),
            2 => sub(dotted(mi("Ω"), 1), *link),
            n => format!(
                "<msubsup>{}{}{}</msubsup>",
                mi("θ"),
                mn(&link.to_string()),
                paren(mn(&n.to_string()))
            ),
        },
        Sym::Field { field, link, ds, dt, at } => {
            let axis = match field {
                Field::Axial => String::new(),
                Field::GlobalX => mi("X"),
                Field::GlobalY => mi("Y"),
                Field::Transverse => String::new(),
            };
            let index = format!("<mrow>{}{axis}</mrow>", mn(&link.to_string()));
            let letter = if *field == Field::Transverse { "v" } else { "u" };
            let u = dotted(mi(letter), *dt);
            let body = match ds {
                0 => format!("<msub>{u}{index}</msub>"),
                // Primes on the baseline: a math font's prime glyph is raised already (as a
                // superscript it would be scaled down twice).
                n @ 1..=3 => format!(
                    "<mrow><msub>{u}{index}</msub><mo lspace=\"0\" rspace=\"0\">{}</mo></mrow>",
                    ["′", "″", "‴"][*n as usize - 1]
                ),
                n => format!("<msubsup>{u}{index}{}</msubsup>", paren(mn(&n.to_string()))),
            };
            match at {
                At::S => body,
                At::Base => format!("<mrow>{body}{}</mrow>", paren(mn("0"))),
                At::Tip => format!("<mrow>{body}{}</mrow>", paren(sub(mi("l"), *link))),
            }
        }
        Sym::SteadyForce { link, ds } => {
            let n = format!("<msubsup>{}{}{}</msubsup>", mi("N"), mn(&link.to_string()), mn("0"));
            match ds {
                0 => n,
                d => {
                    format!("<mrow>{n}<mo lspace=\"0\" rspace=\"0\">{}</mo></mrow>", "′".repeat(*d as usize))
                }
            }
        }
        Sym::Coord => mi("s"),
        Sym::Load(i) => sub(mi("f"), *i),
        Sym::FreqSq => format!("<msup>{}{}</msup>", mi("w"), mn("2")),
        Sym::ImagFreq => paren(format!("{}{}", mi("i"), mi("w"))),
        // Parenthesised: it is a factor among others, `ρ₂ A₂ (∫ u₂ ds) Ω₂²`.
        Sym::Integral(i) => paren(integral(*i, sub(mi("u"), *i))),
        Sym::TipForce(i) => sub(mi("F"), *i),
        Sym::WaveNumberSq(i) => format!("<msubsup>{}{}{}</msubsup>", mi("k"), mn(&i.to_string()), mn("2")),
        Sym::StaticLoad(i) => sub(mi("g"), *i),
        Sym::OuterMass(i) => sub(mi("M"), *i),
        Sym::Payload { inertia } => {
            format!("<msub>{}{}</msub>", mi(if *inertia { "J" } else { "m" }), mi("p"))
        }
        Sym::Hub { joint, inertia } => format!(
            "<msub>{}<mrow>{}{}</mrow></msub>",
            mi(if *inertia { "J" } else { "m" }),
            mi("h"),
            mn(&joint.to_string())
        ),
        Sym::BaseVelocity { link, across, dt } => {
            let p = format!(
                "<msub>{}<mrow>{}<mo lspace=\"0\" rspace=\"0\">{}</mo></mrow></msub>",
                dotted(mi("p"), 1),
                mn(&link.to_string()),
                if *across { "⊥" } else { "∥" }
            );
            if *dt == 0 { p } else { format!("<msup>{p}{}</msup>", paren(mn(&dt.to_string()))) }
        }
        // Free symbols: spelled in MathML already, or a plain name.
        Sym::Named(n) if n.starts_with('<') => n.clone(),
        Sym::Named(n) => mi(&escape(n)),
    }
}

/// `base` with `n` dots above (`n` time derivatives), or a parenthesised order beyond two.
pub fn dotted(base: String, n: u8) -> String {
    match n {
        0 => base,
        1 => format!("<mover accent=\"true\">{base}<mo>˙</mo></mover>"),
        2 => format!("<mover accent=\"true\">{base}<mo>¨</mo></mover>"),
        n => format!("<msup>{base}{}</msup>", paren(mn(&n.to_string()))),
    }
}

/// `∫₀^{l_i} body ds`.
pub fn integral(i: usize, body: String) -> String {
    format!(
        "<mrow><msubsup><mo>∫</mo>{}{}</msubsup>{body}{TIMES}<mi mathvariant=\"normal\">d</mi><mi>s</mi></mrow>",
        mn("0"),
        sub(mi("l"), i)
    )
}

/// Text for `<mtext>` or attribute-free HTML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn number(x: f64) -> String {
    let s = plain_number(x);
    if let Some((p, q)) = s.split_once('/') {
        return format!("<mfrac>{}{}</mfrac>", mn(p), mn(q));
    }
    match s.split_once('e') {
        Some((m, e)) => {
            let e = e.replace('-', "−");
            format!("<mrow>{}<mo>·</mo><msup>{}{}</msup></mrow>", mn(m), mn("10"), mn(&e))
        }
        None => mn(&s),
    }
}

/// Approximate displayed width of `e` in characters (that of its Unicode spelling).
fn width(e: &Expr) -> usize {
    cached_width(e, || width_of(e))
}

fn width_of(e: &Expr) -> usize {
    match e.node() {
        Node::Num(x) => plain_number(x.value()).len(),
        Node::Sym(s) => match s {
            Sym::Field { at: At::S, .. } => 3,
            Sym::Field { .. } => 7,
            Sym::Integral(_) => 9,
            Sym::ImagFreq => 5,
            Sym::Named(n) if n.starts_with('<') => 3,
            Sym::Named(n) => n.chars().count(),
            _ => 2,
        },
        Node::Add(terms) => terms.iter().map(|t| width(t) + 3).sum::<usize>() - 3,
        Node::Mul(f) => {
            let (mut num, mut den) = (0, 0);
            for g in f {
                match g.node() {
                    Node::Pow(b, k) if *k < 0 => den += width(b) + 2,
                    _ => num += factor_width(g) + 1,
                }
            }
            num.max(den)
        }
        Node::Pow(b, k) if *k < 0 => width(b) + 1,
        Node::Pow(b, _) => factor_width(b) + 1,
        Node::Sin(x) | Node::Cos(x) => width(x) + 5,
    }
}

fn factor_width(e: &Expr) -> usize {
    match e.node() {
        Node::Add(_) | Node::Mul(_) => width(e) + 2,
        _ => width(e),
    }
}

/// `e` as a factor (parenthesised if it is a sum or signed product); sums may break within
/// `budget`.
fn factor(e: &Expr, budget: usize) -> String {
    let mut out = String::new();
    write_factor(e, budget, &mut out);
    out
}

fn write_factor(e: &Expr, budget: usize, out: &mut String) {
    let inner = match e.node() {
        Node::Add(_) | Node::Mul(_) => budget.saturating_sub(2),
        Node::Num(x) if x.value() < 0.0 => budget,
        _ => return write(e, budget, out),
    };
    out.push_str("<mrow><mo>(</mo>");
    write(e, inner, out);
    out.push_str("<mo>)</mo></mrow>");
}

/// Writes a monomial without sign, as a fraction where it has a denominator.
fn write_monomial(c: f64, m: &Expr, budget: usize, out: &mut String) {
    let (top, bottom) = fraction_parts(m);
    if !bottom.is_empty() {
        out.push_str("<mfrac><mrow>");
    }
    let start = out.len();
    if c != 1.0 || (top.is_empty() && bottom.is_empty()) {
        out.push_str(&number(c));
    }
    for f in &top {
        if out.len() > start {
            out.push_str(TIMES);
        }
        write_factor(f, budget, out);
    }
    if out.len() == start {
        out.push_str("<mn>1</mn>");
    }
    if bottom.is_empty() {
        return;
    }
    out.push_str("</mrow><mrow>");
    for (k, (b, e)) in bottom.iter().enumerate() {
        if k > 0 {
            out.push_str(TIMES);
        }
        if *e == 1 {
            write_factor(b, budget, out);
        } else {
            out.push_str("<msup><mrow>");
            write_factor(b, budget, out);
            out.push_str("</mrow>");
            out.push_str(&mn(&e.to_string()));
            out.push_str("</msup>");
        }
    }
    out.push_str("</mrow></mfrac>");
}

/// The terms of a sum in display order, each as (negative, unsigned body, width).
fn terms(terms: &[Expr], budget: usize) -> Vec<(bool, String, usize)> {
    let mut terms = terms.to_vec();
    terms.sort_by_cached_key(term_rank);
    terms
        .iter()
        .map(|t| {
            let (c, m) = t.split_coefficient();
            let mut body = String::new();
            write_monomial(c.abs(), &m, budget, &mut body);
            (c < 0.0, body, width(t))
        })
        .collect()
}

fn sign(negative: bool) -> &'static str {
    if negative { "<mo form=\"infix\">−</mo>" } else { "<mo form=\"infix\">+</mo>" }
}

fn render(e: &Expr, budget: usize) -> String {
    let mut out = String::new();
    write(e, budget, &mut out);
    out
}

/// Writes `e`, from the cache of renderings where one is active.
fn write(e: &Expr, budget: usize, out: &mut String) {
    write_cached(Dialect::MathMl, e, budget, out, |out| match e.node() {
        Node::Sym(s) => out.push_str(&symbol(s)),
        Node::Mul(_) => {
            let (c, m) = e.split_coefficient();
            out.push_str(if c < 0.0 { "<mrow><mo>−</mo>" } else { "<mrow>" });
            write_monomial(c.abs(), &m, budget, out);
            out.push_str("</mrow>");
        }
        Node::Pow(_, k) if *k < 0 => {
            out.push_str("<mrow>");
            write_monomial(1.0, e, budget, out);
            out.push_str("</mrow>");
        }
        Node::Sin(x) | Node::Cos(x) => {
            out.push_str(if matches!(e.node(), Node::Sin(_)) {
                "<mrow><mi>sin</mi>"
            } else {
                "<mrow><mi>cos</mi>"
            });
            out.push_str("<mo>&#x2061;</mo><mrow><mo>(</mo>");
            write(x, usize::MAX, out);
            out.push_str("<mo>)</mo></mrow></mrow>");
        }
        _ => out.push_str(&render_node(e, budget)),
    });
}

fn render_node(e: &Expr, budget: usize) -> String {
    match e.node() {
        Node::Num(x) => {
            let v = x.value();
            if v < 0.0 { format!("<mrow><mo>−</mo>{}</mrow>", number(-v)) } else { number(v) }
        }
        Node::Sym(s) => symbol(s),
        Node::Add(ts) => {
            let broken = width(e) > budget;
            let ts = terms(ts, if broken { budget.saturating_sub(4) } else { usize::MAX });
            let mut rows: Vec<String> = Vec::new();
            let mut row = String::new();
            let mut used = 0;
            for (i, (negative, body, w)) in ts.into_iter().enumerate() {
                if broken && used > 0 && used + w + 3 > budget {
                    rows.push(std::mem::take(&mut row));
                    used = 2;
                }
                match (i, negative) {
                    (0, false) => {}
                    (0, true) => row.push_str("<mo>−</mo>"),
                    _ => row.push_str(sign(negative)),
                }
                row.push_str(&body);
                used += w + 3;
            }
            if rows.is_empty() {
                return format!("<mrow>{row}</mrow>");
            }
            rows.push(row);
            let rows: String = rows
                .iter()
                .enumerate()
                .map(|(k, r)| {
                    let indent = if k == 0 { "" } else { "<mspace width=\"1.5em\"/>" };
                    format!("<mtr><mtd columnalign=\"left\">{indent}{r}</mtd></mtr>")
                })
                .collect();
            format!("<mtable columnalign=\"left\" displaystyle=\"true\">{rows}</mtable>")
        }
        // Written by `write`.
        Node::Mul(_) | Node::Sin(_) | Node::Cos(_) => render(e, budget),
        Node::Pow(_, k) if *k < 0 => render(e, budget),
        // A primed field to a power reads better as `(u′)²`.
        Node::Pow(b, k) if matches!(b.node(), Node::Sym(Sym::Field { ds: 1.., .. })) => {
            format!("<msup>{}{}</msup>", paren(symbol_of(b)), mn(&k.to_string()))
        }
        Node::Pow(b, k) => {
            let base = factor(b, usize::MAX);
            // `Ω₁²` as one sub-superscript, not a superscript beside the subscript.
            match base.strip_prefix("<msub>").and_then(|b| b.strip_suffix("</msub>")) {
                Some(inner) if matches!(b.node(), Node::Sym(_)) => {
                    format!("<msubsup>{inner}{}</msubsup>", mn(&k.to_string()))
                }
                _ => format!("<msup><mrow>{base}</mrow>{}</msup>", mn(&k.to_string())),
            }
        }
    }
}

fn symbol_of(e: &Expr) -> String {
    match e.node() {
        Node::Sym(s) => symbol(s),
        _ => render(e, usize::MAX),
    }
}

/// `e` in MathML on one line (a fragment for a `<math>` element).
pub fn mathml(e: &Expr) -> String {
    render(e, usize::MAX)
}

/// `e` in MathML, its sums broken into rows wherever wider than `budget` characters.
pub fn mathml_block(e: &Expr, budget: usize) -> String {
    render(e, budget)
}

/// `lhs = rhs` in MathML, broken into rows so that it fits a line of [`LINE`] characters.
pub fn mathml_equation(lhs: &Expr, rhs: &Expr) -> String {
    let (a, b) = (width(lhs), width(rhs));
    let (ba, bb) = if a + b + 3 <= LINE {
        (usize::MAX, usize::MAX)
    } else if a <= LINE / 2 {
        (usize::MAX, LINE - a - 3)
    } else if b <= LINE / 2 {
        (LINE - b - 3, usize::MAX)
    } else {
        (LINE / 2, LINE / 2)
    };
    format!("<mrow>{}<mo>=</mo>{}</mrow>", render(lhs, ba), render(rhs, bb))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::parse_test_expr as p;

    #[test]
    fn spells_dots_primes_fractions_and_functions() {
        let u = Expr::sym(Sym::Field { field: Field::Axial, link: 2, ds: 1, dt: 2, at: At::Tip });
        let m = mathml(&u);
        assert!(m.contains("<mo>¨</mo>") && m.contains(">′</mo>") && m.contains("<mi>l</mi>"), "{m}");
        let f = mathml(&(p("a") * p("b + c").sin() / p("d")));
        assert!(f.starts_with("<mrow><mfrac>") && f.contains("<mi>sin</mi>"), "{f}");
        assert_eq!(mathml(&Expr::num(0.5)), "<mfrac><mn>1</mn><mn>2</mn></mfrac>");
        assert!(mathml(&Expr::num(7e10)).contains("<msup><mn>10</mn><mn>10</mn></msup>"));
    }

    #[test]
    fn long_sums_break_into_rows_and_short_ones_do_not() {
        let long = p("a*b*c + d*e*f - g*h*i + j*k*l + m*n*o - q*r*t + v*x*y");
        assert!(!mathml(&long).contains("<mtable"));
        let rows = mathml_block(&long, 20);
        assert!(rows.matches("<mtr>").count() >= 3, "{rows}");
        assert!(!mathml_block(&p("a + b"), 20).contains("<mtable"));
    }
}
