//! The reviewable output: every derived equation of a chain, in Unicode text, LaTeX or MathML,
//! followed by the declared parameter values. The text and LaTeX are what `Name::EQUATIONS` and
//! `Name::EQUATIONS_LATEX` hold; the MathML page is the generated struct's documentation.

use crate::derive::Derivation;
use crate::model::{Base, Body, Chain, Declared, Link};
use crate::symbolic::mathml::{self, LINE, dotted, escape};
use crate::symbolic::{At, Expr, Matrix, Param, Sym, latex, unicode};
use crate::symbols::{Equation, field, param};

/// A printer of expressions in one notation.
type Printer = fn(&Expr) -> String;

/// How one notation writes the report's pieces.
struct Style {
    expr: Printer,
    equation: fn(&Expr, &Expr) -> String,
    title: fn(&str) -> String,
    /// A section heading: `(group, title)` for a nested page (MathML), else the flat heading.
    heading: fn(&str) -> String,
    group: Option<fn(&str) -> String>,
    line: fn(&str, String) -> String,
    labelled: fn(&str, String) -> String,
    note: fn(&str) -> String,
    matrix: fn(&Matrix, Printer) -> String,
    parameters: fn(&Chain, &Style) -> String,
    names: Names,
}

/// Spellings of the compound names used in the report.
struct Names {
    q_rel: fn(usize) -> String,
    q_abs: fn(usize) -> String,
    /// A name with a parenthesised remark: `Q₀₂ (simplified)`.
    remark: fn(String, &str) -> String,
    /// `a b` (a product of names).
    product: fn(String, String) -> String,
    r: fn(usize, u8) -> String,
    energy: fn(&str, usize) -> String,
    integral: fn(usize, String) -> String,
    /// `along eᵢ: a; across: t`.
    local: fn(usize, String, String) -> String,
    integrate: fn(usize, String) -> String,
    minus: &'static str,
    equals: &'static str,
    /// The complex modulus `E_i*` in this notation.
    modulus: fn(usize) -> String,
    /// `E_i` starred in printed text (so that it keeps its place among the factors).
    star: fn(&str, usize) -> String,
    /// A parameter not declared, at its default.
    undeclared: fn(String) -> String,
    /// Its definition `E_i (1 + i η_i)`.
    modulus_def: fn(usize) -> String,
    /// A declared value: its literal text, or the expression and its value.
    declared: fn(&Declared, f64) -> String,
    unit: fn(&str) -> String,
}

fn sub(n: usize) -> String {
    n.to_string().chars().map(|c| char::from_u32(0x2080 + c.to_digit(10).unwrap_or(0)).unwrap_or(c)).collect()
}

/// A value in decimal notation (`0.5`, `7e10`): never as a fraction, for the parameter list.
fn decimal(v: f64) -> String {
    if v != 0.0 && (v.abs() >= 1e6 || v.abs() < 1e-3) { format!("{v:e}") } else { format!("{v}") }
}

/// A literal as LaTeX: `70e9` -> `70 \cdot 10^{9}`.
fn latex_literal(text: &str) -> String {
    match text.split_once(['e', 'E']) {
        Some((m, e)) if !text.starts_with("0x") => format!("{m} \\cdot 10^{{{}}}", e.trim_start_matches('+')),
        _ => text.to_string(),
    }
}

fn math_sub(name: &str, i: usize) -> String {
    format!("<msub><mi>{name}</mi><mn>{i}</mn></msub>")
}

const TEXT: Style = Style {
    expr: unicode,
    equation: |l, r| format!("{} = {}", unicode(l), unicode(r)),
    title: |t| format!("{t}\n"),
    heading: |h| format!("\n## {h}\n"),
    group: None,
    line: |name, body| format!("  {name} = {body}\n"),
    labelled: |label, body| format!("  {label}: {body}\n"),
    note: |n| format!("  ({n})\n"),
    matrix: |m, f| {
        let rows: Vec<String> = (0..m.rows())
            .map(|i| {
                let cols: Vec<String> = (0..m.cols()).map(|j| f(m.at(i, j))).collect();
                cols.join(", ")
            })
            .collect();
        if m.cols() == 1 { format!("[{}]ᵀ", rows.join(", ")) } else { format!("[[{}]]", rows.join("], [")) }
    },
    parameters: list_parameters,
    names: Names {
        q_rel: |i| format!("Q{}{}", sub(i - 1), sub(i)),
        q_abs: |i| format!("Q{}{}", sub(0), sub(i)),
        remark: |name, r| format!("{name} ({r})"),
        product: |a, b| format!("{a} {b}"),
        r: |i, order| match order {
            0 => format!("r{}", sub(i)),
            1 => format!("dr{}/dt", sub(i)),
            _ => format!("d²r{}/dt²", sub(i)),
        },
        energy: |kind, i| format!("{kind}{}", sub(i)),
        integral: |k, body| format!("∫₀^l{} ρ{} A{} [{body}] ds", sub(k), sub(k), sub(k)),
        local: |i, a, t| format!("along e{} {a}; across {t}", sub(i)),
        integrate: |i, body| format!("∫₀^l{} [{body}] ds", sub(i)),
        minus: " − ",
        equals: " = ",
        modulus: |i| format!("E{}*", sub(i)),
        star: |text, i| {
            let (plain, starred) = (format!("E{}", sub(i)), format!("E{}*", sub(i)));
            let mut out = String::with_capacity(text.len() + 8);
            let mut rest = text;
            while let Some(at) = rest.find(&plain) {
                let after = &rest[at + plain.len()..];
                let digit = after.chars().next().is_some_and(|c| ('₀'..='₉').contains(&c));
                out.push_str(&rest[..at]);
                out.push_str(if digit { &plain } else { &starred });
                rest = after;
            }
            out.push_str(rest);
            out
        },
        undeclared: |v| format!("{v} (not declared)"),
        modulus_def: |i| format!("E{} (1 + i η{})", sub(i), sub(i)),
        declared: |d, v| if d.literal { d.text.clone() } else { format!("{} = {}", d.text, decimal(v)) },
        unit: |u| format!(" {u}"),
    },
};

const LATEX: Style = Style {
    expr: latex,
    equation: |l, r| format!("{} = {}", latex(l), latex(r)),
    title: |t| format!("% {t}\n"),
    heading: |h| format!("\n% {h}\n"),
    group: None,
    line: |name, body| format!("{name} = {body} \\\\\n"),
    // (`_` escaped: a label may name a coefficient, `a_uv`.)
    labelled: |label, body| format!("\\text{{{}:}} \\quad {body} \\\\\n", label.replace('_', "\\_")),
    note: |n| format!("% ({n})\n"),
    matrix: |m, f| {
        let rows: Vec<String> = (0..m.rows())
            .map(|i| (0..m.cols()).map(|j| f(m.at(i, j))).collect::<Vec<_>>().join(" & "))
            .collect();
        format!("\\begin{{bmatrix}} {} \\end{{bmatrix}}", rows.join(" \\\\ "))
    },
    parameters: list_parameters,
    names: Names {
        q_rel: |i| format!("Q_{{{}{}}}", i - 1, i),
        q_abs: |i| format!("Q_{{0{i}}}"),
        remark: |name, r| format!("{name} \\ \\text{{({r})}}"),
        product: |a, b| format!("{a} {b}"),
        r: |i, order| match order {
            0 => format!("r_{{{i}}}"),
            1 => format!("\\dot{{r}}_{{{i}}}"),
            _ => format!("\\ddot{{r}}_{{{i}}}"),
        },
        energy: |kind, i| format!("{kind}_{{{i}}}"),
        integral: |k, body| format!("\\int_0^{{l_{{{k}}}}} \\rho_{{{k}}} A_{{{k}}} \\left[{body}\\right] ds"),
        local: |i, a, t| format!("\\text{{along }} e_{{{i}}}: {a}; \\text{{across:}} {t}"),
        integrate: |i, body| format!("\\int_0^{{l_{{{i}}}}} \\left[{body}\\right] ds"),
        minus: " - ",
        equals: " = ",
        modulus: |i| format!("E^{{*}}_{{{i}}}"),
        star: |text, i| text.replace(&format!("E_{{{i}}}"), &format!("E^{{*}}_{{{i}}}")),
        undeclared: |v| format!("{v} \\ \\text{{(not declared)}}"),
        modulus_def: |i| format!("E_{{{i}}} \\, \\left(1 + i \\, \\eta_{{{i}}}\\right)"),
        declared: |d, v| {
            if d.literal {
                latex_literal(&d.text)
            } else {
                format!("\\texttt{{{}}} = {}", d.text.replace('_', "\\_"), latex_literal(&decimal(v)))
            }
        },
        unit: |u| format!(" \\,\\mathrm{{{}}}", u.replace(' ', "\\,")),
    },
};

/// The page's layout: a math font where one is installed (stretchy brackets need one), equations
/// left-aligned and indented under their labels, and no scroll bars around them (each sum is
/// broken into rows that fit).
const STYLE: &str = "<style>\
.transflex-eq { overflow-x: auto; overflow-y: hidden; padding: 0.1em 0; }\
.transflex-eq math { font-family: 'STIX Two Math', 'Latin Modern Math', 'DejaVu Math TeX Gyre', math; \
text-align: left; margin: 0.2em 0 0.5em 2em; }\
.transflex-eq mtd { text-align: left; }\
.transflex-matrix > mtr > mtd { padding: 0.3em 0.6em; }\
</style>";

/// One displayed equation of the MathML page (a block of HTML on one line: markdown leaves it
/// alone).
fn math_line(label: Option<&str>, body: String) -> String {
    let label = label.map(|l| format!("<span>{}:</span>", escape(l))).unwrap_or_default();
    format!("<div class=\"transflex-eq\">{label}<math display=\"block\">{body}</math></div>\n")
}

const MATHML: Style = Style {
    expr: |e| mathml::mathml_block(e, LINE - 12),
    equation: mathml::mathml_equation,
    title: |t| format!("\n{}\n\n", escape(t)),
    heading: |h| format!("\n### {h}\n\n"),
    group: Some(|g| format!("\n## {g}\n\n")),
    line: |name, body| math_line(None, format!("<mrow>{name}<mo>=</mo>{body}</mrow>")),
    labelled: |label, body| math_line(Some(label), body),
    note: |n| format!("\n{}\n\n", escape(n)),
    matrix: |m, _| {
        let budget = LINE / (m.cols() + 1);
        let rows: String = (0..m.rows())
            .map(|i| {
                let cols: String = (0..m.cols())
                    .map(|j| format!("<mtd>{}</mtd>", mathml::mathml_block(m.at(i, j), budget)))
                    .collect();
                format!("<mtr>{cols}</mtr>")
            })
            .collect();
        format!("<mrow><mo>[</mo><mtable class=\"transflex-matrix\">{rows}</mtable><mo>]</mo></mrow>")
    },
    parameters: table_parameters,
    names: Names {
        q_rel: |i| format!("<msub><mi>Q</mi><mn>{}{i}</mn></msub>", i - 1),
        q_abs: |i| format!("<msub><mi>Q</mi><mn>0{i}</mn></msub>"),
        remark: |name, r| format!("{name}<mspace width=\"0.5em\"/><mtext>({})</mtext>", escape(r)),
        product: |a, b| format!("<mrow>{a}<mspace width=\"0.1667em\"/>{b}</mrow>"),
        r: |i, order| format!("<msub>{}<mn>{i}</mn></msub>", dotted("<mi>r</mi>".into(), order)),
        energy: |kind, i| math_sub(kind, i),
        integral: |k, body| {
            let density = format!("{}<mspace width=\"0.1667em\"/>{}", math_sub("ρ", k), math_sub("A", k));
            mathml::integral(k, format!("{density}<mrow><mo>[</mo>{body}<mo>]</mo></mrow>"))
        },
        local: |i, a, t| {
            format!(
                "<mtable><mtr><mtd><mtext>along&#xA0;</mtext>{}<mo>:</mo></mtd><mtd>{a}</mtd></mtr><mtr><mtd><mtext>across:</mtext></mtd><mtd>{t}</mtd></mtr></mtable>",
                math_sub("e", i)
            )
        },
        integrate: |i, body| mathml::integral(i, format!("<mrow><mo>[</mo>{body}<mo>]</mo></mrow>")),
        minus: "<mo>−</mo>",
        equals: "<mo>=</mo>",
        modulus: |i| format!("<msubsup><mi>E</mi><mn>{i}</mn><mo>*</mo></msubsup>"),
        star: |text, i| {
            text.replace(
                &format!("<msub><mi>E</mi><mn>{i}</mn></msub>"),
                &format!("<msubsup><mi>E</mi><mn>{i}</mn><mo>*</mo></msubsup>"),
            )
        },
        undeclared: |v| format!("{v} (not declared)"),
        modulus_def: |i| {
            format!(
                "{}<mspace width=\"0.1667em\"/><mrow><mo>(</mo><mn>1</mn><mo>+</mo><mi>i</mi><mspace width=\"0.1667em\"/>{}<mo>)</mo></mrow>",
                math_sub("E", i),
                math_sub("η", i)
            )
        },
        declared: |d, v| {
            let text = format!("`{}`", d.text.replace('|', "\\|"));
            if d.literal { text } else { format!("{text} = {}", decimal(v)) }
        },
        unit: |u| u.to_string(),
    },
};

fn eq(style: &Style, e: &Equation) -> String {
    (style.equation)(&e.lhs, &e.rhs)
}

/// The declared parameters of `link`: symbol, value, ASCII unit, as declared.
fn declared_values(link: &Link) -> impl Iterator<Item = (Param, f64, &'static str, Option<&Declared>)> {
    Param::ALL
        .into_iter()
        .filter(|p| *p != Param::I || link.declared.i.is_some())
        .map(|p| (p, *link.params.get(p), p.spec().unit.0, link.declared.get(p).as_ref()))
}

/// The parameters of the table's columns: `I` only where a link bends (a chain rigid in bending
/// reads as it did before bending was modelled).
fn shown_parameters(chain: &Chain) -> Vec<Param> {
    let bends = chain.links.iter().any(|l| l.declared.i.is_some());
    Param::ALL.into_iter().filter(|p| *p != Param::I || bends).collect()
}

/// The parameters one a line (text and LaTeX).
fn list_parameters(chain: &Chain, style: &Style) -> String {
    let f = style.expr;
    let mut out = String::new();
    if let (Base::Spring { stiffness }, Some(declared)) = (chain.base, &chain.base_declared) {
        let value = (style.names.declared)(declared, stiffness);
        out.push_str(&(style.title)("base: spring"));
        out.push_str(&(style.line)(&f(&Expr::named("k")), format!("{value}{}", (style.names.unit)("N/m"))));
    }
    for (k, link) in chain.links.iter().enumerate() {
        let i = k + 1;
        if let Some(name) = &link.name {
            out.push_str(&(style.title)(&format!("link {i}: {name}")));
        }
        for (p, v, u, declared) in declared_values(link) {
            let unit = if u.is_empty() { String::new() } else { (style.names.unit)(u) };
            let value = match declared {
                Some(d) => (style.names.declared)(d, v),
                None => (style.names.undeclared)(f(&Expr::num(v))),
            };
            out.push_str(&(style.line)(&f(&param(p, i)), format!("{value}{unit}")));
        }
        if let Some(hub) = chain.hub(i) {
            out.push_str(&(style.title)(&format!("hub at the tip of link {i}")));
            for ((inertia, v), (_, unit)) in
                [(false, hub.mass), (true, hub.inertia)].into_iter().zip(Body::KEYS)
            {
                let value = match &hub.declared[usize::from(inertia)] {
                    Some(d) => (style.names.declared)(d, v),
                    None => (style.names.undeclared)(f(&Expr::num(v))),
                };
                let symbol = f(&Expr::sym(Sym::Hub { joint: i, inertia }));
                out.push_str(&(style.line)(&symbol, format!("{value}{}", (style.names.unit)(unit))));
            }
        }
    }
    if let Some(p) = &chain.payload {
        out.push_str(&(style.title)("payload (the chain value's at the start; set at run time)"));
        for ((inertia, v), (_, unit)) in [(false, p.mass), (true, p.inertia)].into_iter().zip(Body::KEYS) {
            let value = match &p.declared[usize::from(inertia)] {
                Some(d) => (style.names.declared)(d, v),
                None => (style.names.undeclared)(f(&Expr::num(v))),
            };
            out.push_str(&(style.line)(
                &f(&Expr::sym(Sym::Payload { inertia })),
                format!("{value}{}", (style.names.unit)(unit)),
            ));
        }
    }
    out
}

/// The parameters as a markdown table (the MathML page).
fn table_parameters(chain: &Chain, style: &Style) -> String {
    let mut out = String::from("\nAs declared (an expression with its value).\n\n");
    if let (Base::Spring { stiffness }, Some(declared)) = (chain.base, &chain.base_declared) {
        let value = (style.names.declared)(declared, stiffness);
        out.push_str(&format!("The base is held by a spring of stiffness k = {value} N/m.\n\n"));
    }
    out.push_str("| Link |");
    let shown = shown_parameters(chain);
    for &p in &shown {
        let letter = crate::symbolic::param_letter(p);
        match p.spec().unit.1 {
            "" => out.push_str(&format!(" {letter} |")),
            unit => out.push_str(&format!(" {letter} ({unit}) |")),
        }
    }
    out.push_str(&format!("\n|---|{}\n", "---|".repeat(shown.len())));
    for (k, link) in chain.links.iter().enumerate() {
        let name = link.name.as_ref().map(|n| format!(" (`{n}`)")).unwrap_or_default();
        out.push_str(&format!("| {}{name} |", k + 1));
        for &p in &shown {
            let (v, declared) = (*link.params.get(p), link.declared.get(p).as_ref());
            let value = match declared {
                Some(d) => (style.names.declared)(d, v),
                None => (style.names.undeclared)(v.to_string()),
            };
            out.push_str(&format!(" {value} |"));
        }
        out.push('\n');
    }
    for (j, hub) in &chain.hubs {
        let value = |k: usize, v: f64| match &hub.declared[k] {
            Some(d) => (style.names.declared)(d, v),
            None => (style.names.undeclared)(v.to_string()),
        };
        out.push_str(&format!(
            "\nA hub at the tip of link {j} (the joint of links {j} and {}): mass {} kg, rotary inertia {} kg m².\n",
            j + 1,
            value(0, hub.mass),
            value(1, hub.inertia)
        ));
    }
    if let Some(p) = &chain.payload {
        let value = |k: usize, v: f64| match &p.declared[k] {
            Some(d) => (style.names.declared)(d, v),
            None => (style.names.undeclared)(v.to_string()),
        };
        out.push_str(&format!(
            "\nThe tip of the last link carries a payload of mass m_p = {} kg and rotary inertia J_p = {} kg m² \
             (the chain value's at the start; set at run time).\n",
            value(0, p.mass),
            value(1, p.inertia)
        ));
    }
    out
}

/// `text` with `E_k` starred (the complex modulus `E_k*`) for every damped link `k`.
fn complex_modulus(text: String, chain: &Chain, style: &Style) -> String {
    (1..=chain.links.len())
        .filter(|k| chain.links[k - 1].params.eta != 0.0)
        .fold(text, |t, k| (style.names.star)(&t, k))
}

/// Writes a section heading: the group (once, on a nested page) and the title.
fn section(out: &mut String, style: &Style, last: &mut String, group: &str, title: &str, flat: &str) {
    match style.group {
        Some(g) => {
            if group != last {
                out.push_str(&g(group));
                *last = group.to_string();
            }
            if !title.is_empty() {
                out.push_str(&(style.heading)(title));
            }
        }
        None => out.push_str(&(style.heading)(flat)),
    }
}

fn render(chain: &Chain, d: &Derivation, style: &Style) -> String {
    crate::symbolic::with_render_cache(|| render_uncached(chain, d, style))
}

fn render_uncached(chain: &Chain, d: &Derivation, style: &Style) -> String {
    let f = style.expr;
    let n = chain.links.len();
    let base = chain.base.keyword();
    let mut out = String::new();
    let mut group = String::new();
    out.push_str(&(style.title)(&format!(
        "{}: planar chain of {n} elastic link(s) in rotation, base {base}",
        chain.name
    )));
    section(
        &mut out,
        style,
        &mut group,
        "Chain",
        "Absolute angle, rate and acceleration of each link",
        "Absolute angle, rate and acceleration of each link",
    );
    for defs in &d.absolutes {
        for e in defs {
            out.push_str(&(style.line)(&f(&e.lhs), f(&e.rhs)));
        }
    }
    for l in &d.links {
        let i = l.index;
        let link = &chain.links[i - 1];
        let g = format!("Link {i}");
        section(&mut out, style, &mut group, &g, "Kinematics", &format!("Link {i}: kinematics"));
        let names = &style.names;
        if i == 1 {
            let rel = (names.remark)((names.q_abs)(1), "joint rotation");
            out.push_str(&(style.line)(&rel, (style.matrix)(&l.q_relative, f)));
            let abs = (names.remark)((names.q_abs)(1), "in the absolute angle");
            out.push_str(&(style.line)(&abs, (style.matrix)(&l.q_absolute, f)));
        } else {
            out.push_str(&(style.line)(&(names.q_rel)(i), (style.matrix)(&l.q_relative, f)));
            let product = (names.product)((names.q_abs)(i - 1), (names.q_rel)(i));
            let multiplied = (names.remark)((names.q_abs)(i), "multiplied out");
            let body = format!("{product}{}{}", names.equals, (style.matrix)(&l.q_product, f));
            out.push_str(&(style.line)(&multiplied, body));
            let simplified = (names.remark)((names.q_abs)(i), "simplified");
            out.push_str(&(style.line)(&simplified, (style.matrix)(&l.q_absolute, f)));
        }
        for (order, m) in [&l.position, &l.velocity, &l.acceleration].into_iter().enumerate() {
            out.push_str(&(style.line)(&(names.r)(i, order as u8), (style.matrix)(m, f)));
        }
        section(
            &mut out,
            style,
            &mut group,
            &g,
            &format!("Acceleration in the link frame (Q{}{}ᵀ d²r{}/dt²)", sub(0), sub(i), sub(i)),
            &format!("Link {i}: acceleration in the link frame (Q_0{i}^T d2r_{i}/dt2)"),
        );
        for t in &l.local_terms {
            out.push_str(&(style.labelled)(t.name, (names.local)(i, f(&t.axial), f(&t.transverse))));
        }
        section(
            &mut out,
            style,
            &mut group,
            &g,
            "Kinetic and strain energy",
            &format!("Link {i}: kinetic and strain energy"),
        );
        if i > 1 {
            out.push_str(&(style.note)(&format!(
                "ṗ{s}∥ and ṗ{s}⊥ are the velocity of the link's base (the tip of link {}) along and across \
                 the link",
                i - 1,
                s = sub(i)
            )));
            for (across, v) in [false, true].into_iter().zip(&l.base_velocity) {
                let symbol = Expr::sym(Sym::BaseVelocity { link: i, across, dt: 0 });
                out.push_str(&(style.line)(&f(&symbol), f(v)));
            }
        }
        out.push_str(&(style.line)(&(names.energy)("T", i), (names.integrate)(i, f(&l.kinetic_density))));
        out.push_str(&(style.line)(&(names.energy)("V", i), (names.integrate)(i, f(&l.strain_density))));
        section(
            &mut out,
            style,
            &mut group,
            &g,
            "Axial equation of motion",
            &format!("Link {i}: axial equation of motion"),
        );
        out.push_str(&(style.labelled)("coupled", eq(style, &l.axial_coupled)));
        out.push_str(&(style.labelled)("decoupled", eq(style, &l.axial_decoupled)));
        out.push_str(&(style.labelled)("decoupled, global X", eq(style, &l.global_x)));
        out.push_str(&(style.labelled)("decoupled, global Y", eq(style, &l.global_y)));
        section(
            &mut out,
            style,
            &mut group,
            &g,
            "Decoupled boundary conditions and frequency domain",
            &format!("Link {i}: decoupled boundary conditions and frequency domain"),
        );
        out.push_str(&(style.labelled)("base", eq(style, &l.boundary[0])));
        out.push_str(&(style.labelled)("tip", eq(style, &l.boundary[1])));
        let (u, u2) = (field(i, 0, 0, At::S), field(i, 2, 0, At::S));
        let k2 = Expr::sym(Sym::WaveNumberSq(i));
        let gs = Expr::sym(Sym::StaticLoad(i));
        let harmonic = eq(style, &Equation { lhs: &u2 + &k2 * &u, rhs: Expr::zero() });
        out.push_str(&(style.labelled)("field equation for u = U(s) exp(i w t)", harmonic));
        let damped = link.params.eta != 0.0;
        if damped {
            // The forced response divides k² by the complex modulus (the runtime's loss factor).
            let z = complex_modulus(f(&l.wave_number_sq), chain, style);
            out.push_str(&(style.line)(&f(&k2), z));
            out.push_str(&(style.line)(&(names.modulus)(i), (names.modulus_def)(i)));
            out.push_str(&(style.note)(&format!(
                "η{s} ≠ 0: the forced response (receptance) uses the complex modulus E{s}* = E{s} (1 + i η{s}), \
                 in k{s}² and in the tip force E{s}* A{s} u{s}′(l{s}); the natural frequencies, growth rates, \
                 mode shapes and the steady state are those of the undamped link, with E{s}",
                s = sub(i)
            )));
        } else {
            out.push_str(&(style.line)(&f(&k2), f(&l.wave_number_sq)));
        }
        let statics = eq(style, &Equation { lhs: &u2 + &k2 * &u, rhs: -(&gs * Expr::sym(Sym::Coord)) });
        let static_label = if damped {
            "static field equation (k at w = 0, modulus E)"
        } else {
            "static field equation (k at w = 0)"
        };
        out.push_str(&(style.labelled)(static_label, statics));
        out.push_str(&(style.line)(&f(&gs), f(&l.static_load)));
        if let Some(b) = &l.bending {
            section(
                &mut out,
                style,
                &mut group,
                &g,
                "Bending in the link frame (decoupled model)",
                &format!("Link {i}: bending in the link frame (decoupled model)"),
            );
            out.push_str(&(style.note)(&format!(
                "r{s} = Q{z}{s} ((s + u{s}) eₓ + v{s} e_y): the acceleration in the link frame, along and across \
                 (the Coriolis terms couple the two fields, −Ω{s}² v{s} softens the bending, the steady axial \
                 force's (N⁰{s} v{s}′)′ stiffens it)",
                s = sub(i),
                z = sub(0)
            )));
            out.push_str(&(style.labelled)("along", f(&b.acceleration[0])));
            out.push_str(&(style.labelled)("across", f(&b.acceleration[1])));
            for t in &b.terms {
                let label = match t.name {
                    "centrifugal" => "centrifugal (across, on v: the spin softening)",
                    "Coriolis" => "Coriolis (the coupling of the fields)",
                    other => other,
                };
                out.push_str(&(style.labelled)(label, (names.local)(i, f(&t.axial), f(&t.transverse))));
            }
            out.push_str(&(style.labelled)(
                "geometric stiffness of the steady axial force",
                f(&b.geometric_stiffness),
            ));
            out.push_str(&(style.labelled)("axial balance", eq(style, &b.axial)));
            out.push_str(&(style.labelled)("transverse balance", eq(style, &b.transverse)));
            let iw = Expr::sym(Sym::ImagFreq);
            let poly = |p: &[Expr; 3]| f(&Expr::add((0..3).map(|k| &p[k] * iw.pow(k as i32))));
            out.push_str(&(style.note)(&format!(
                "frequency domain, u = U(s) exp(i w t) and v = V(s) exp(i w t): N{s}′ = −a_uu U − a_uv V and \
                 Q{s}′ = a_vv V − a_vu U, with N{s} = E{s} A{s} U′ and Q{s} = E{s} I{s} V‴ − N⁰{s} V′",
                s = sub(i)
            )));
            for (name, p) in ["a_uu", "a_uv", "a_vu", "a_vv"].into_iter().zip(&b.field) {
                out.push_str(&(style.labelled)(name, poly(p)));
            }
            out.push_str(&(style.note)(&format!(
                "steady state: v⁰{s} solves E{s} I{s} v⁰{s}⁗ − (N⁰{s} v⁰{s}′)′ − a_vv(0) v⁰{s} = −ρ{s} A{s} a⁰{s}, \
                 clamped at the joint and free at the tip; a_vv(0), at w = 0, is the spin softening and \
                 a⁰{s} the rigid acceleration across the link (the across line without the fields)",
                s = sub(i)
            )));
            let [c0, c1] = &b.rigid_transverse;
            out.push_str(&(style.labelled)(
                "rigid acceleration across",
                f(&(c0 + c1 * Expr::sym(Sym::Coord))),
            ));
        }
        if let Some(p) = &l.payload {
            section(
                &mut out,
                style,
                &mut group,
                &g,
                "Payload at the tip (decoupled model)",
                &format!("Link {i}: payload at the tip (decoupled model)"),
            );
            out.push_str(&(style.note)(&format!(
                "a rigid body of mass mₚ and rotary inertia Jₚ about its centre, which sits at the tip of link {i}: \
                 kept as symbols, their values the chain value's (declared, or set at run time); it loads the \
                 tip by its inertia in the link frame, turning with the link{}",
                if l.bending.is_some() { " and its tip slope" } else { "" }
            )));
            out.push_str(&(style.labelled)("kinetic energy", f(&p.kinetic_energy)));
            out.push_str(&(style.labelled)("acceleration along", f(&p.acceleration[0])));
            if l.bending.is_some() {
                out.push_str(&(style.labelled)("acceleration across", f(&p.acceleration[1])));
            }
            for (label, c) in
                ["tip: axial force", "tip: shear force", "tip: bending moment"].into_iter().zip(&p.conditions)
            {
                out.push_str(&(style.labelled)(label, eq(style, c)));
            }
            out.push_str(&(style.note)(&format!(
                "frequency domain: the acceleration along is −(c_u U{s}(l{s}) + c₀), so that \
                 E{s} A{s} U{s}′(l{s}) = F{s} + mₚ (c_u U{s}(l{s}) + c₀)",
                s = sub(i)
            )));
            out.push_str(&(style.labelled)("c_u", f(&p.along[0])));
            out.push_str(&(style.labelled)("c₀", f(&p.along[1])));
        }
    }
    section(
        &mut out,
        style,
        &mut group,
        "Coupled chain",
        "Force balance at each link's tip",
        "Coupled chain: force balance at each link's tip",
    );
    if !d.outer_mass.is_empty() {
        out.push_str(&(style.note)(
            "the outer links move with the tip of every link inside them: Mⱼ is the mass outside link j, \
             and each link's acceleration is split into its inner links' tip accelerations and that of \
             its own motion about its base",
        ));
    }
    if chain.payload.is_some() || !chain.hubs.is_empty() {
        out.push_str(&(style.note)(
            "a hub at the tip of link j (its mass mₕⱼ) and the payload at the last link's tip (mₚ) are mass \
             outside link j moving with its tip: they enter Mⱼ (the payload as Mₙ = mₚ), lumped; their \
             rotary inertia is turned rigidly by the joints and loads no axial field",
        ));
    }
    for m in &d.outer_mass {
        out.push_str(&(style.line)(&f(&m.lhs), f(&m.rhs)));
    }
    for b in &d.joint_balance {
        let mut rhs = f(&b.external);
        for (mass, projection) in &b.translation {
            if !projection.is_zero() {
                rhs.push_str(style.names.minus);
                rhs.push_str(&f(&(mass * projection)));
            }
        }
        for (k, integrand) in &b.own {
            rhs.push_str(style.names.minus);
            rhs.push_str(&(style.names.integral)(*k, f(integrand)));
        }
        out.push_str(&(style.line)(&f(&b.axial_force), rhs));
    }
    {
        let system = &d.coupled;
        section(
            &mut out,
            style,
            &mut group,
            "Coupled chain",
            "Frequency domain",
            "Coupled chain in the frequency domain (each u is its amplitude U in u = U exp(i w t); a time derivative is a factor (i w))",
        );
        if style.group.is_some() {
            out.push_str(&(style.note)(
                "Each u is its amplitude U in u = U exp(i w t); a time derivative is a factor (i w).",
            ));
        }
        let damped: Vec<String> = (1..=n)
            .filter(|k| chain.links[k - 1].params.eta != 0.0)
            .map(|k| format!("E{s}* = E{s} (1 + i η{s})", s = sub(k)))
            .collect();
        if !damped.is_empty() {
            out.push_str(&(style.note)(&format!(
                "damped links: {} in place of E, as in the receptances; the eigenvalues, natural \
                 frequencies, critical speed and steady state are those of the undamped chain",
                damped.join(", ")
            )));
        }
        out.push_str(&(style.note)(
            "Gₖ, the right side of link k's field equation, is the load of the acceleration of the link's \
             base (the tips of the inner links)",
        ));
        let equations = &system.equations;
        let labelled = equations
            .field
            .iter()
            .enumerate()
            .map(|(k, e)| (format!("field equation, link {} (its right side is G{})", k + 1, sub(k + 1)), e))
            .chain(
                equations
                    .balance
                    .iter()
                    .enumerate()
                    .map(|(j, e)| (format!("force balance, tip of link {}", j + 1), e)),
            )
            .chain([("tip displacement along the last link".to_string(), &equations.tip_displacement)]);
        for (label, e) in labelled {
            out.push_str(&(style.labelled)(&label, complex_modulus(eq(style, e), chain, style)));
        }
        for l in &d.links {
            let joint = if l.index == 1 {
                "base condition, link 1".to_string()
            } else {
                format!("compatibility at joint {}", l.index)
            };
            out.push_str(&(style.labelled)(&joint, eq(style, &l.boundary[0])));
        }
        section(&mut out, style, &mut group, "Coupled chain", "Steady state", "Coupled chain: steady state");
        out.push_str(&(style.note)(
            "the static deformation under the steady motion solves uₖ″ + kₖ² uₖ = Gₖ + h₀ + h₁ s at w = 0 \
             with the fields at rest: the static load h₀ + h₁ s of the rigid motion on top of the \
             base-acceleration load Gₖ of the field equation",
        ));
        for k in 0..n {
            let co = &system.coefficients;
            let load = &co.static_uniform[k] + &co.static_linear[k] * Expr::sym(Sym::Coord);
            out.push_str(&(style.labelled)(
                &format!("steady state, link {}: static load h₀ + h₁ s on top of G{}", k + 1, sub(k + 1)),
                f(&load),
            ));
        }
        for (j, b) in system.coefficients.static_balance.iter().enumerate() {
            out.push_str(&(style.labelled)(
                &format!("steady state, tip of link {}: rigid inertia of the outer links", j + 1),
                f(b),
            ));
        }
    }
    section(&mut out, style, &mut group, "Parameters", "", "Parameters");
    out.push_str(&(style.parameters)(chain, style));
    out
}

/// The report in Unicode text.
pub fn text(chain: &Chain, d: &Derivation) -> String {
    render(chain, d, &TEXT)
}

/// The report in LaTeX (one displayed equation a line, `%` headings).
pub fn latex_report(chain: &Chain, d: &Derivation) -> String {
    render(chain, d, &LATEX)
}

/// The report as a rustdoc page: markdown headings, each equation in MathML (`<math
/// display="block">`, rendered natively by browsers), the parameters in a table.
pub fn html(chain: &Chain, d: &Derivation) -> String {
    format!("# Derived equations\n\n{STYLE}\n{}", render(chain, d, &MATHML))
}
