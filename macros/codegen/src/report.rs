//! The reviewable output: every derived equation of a chain, in Unicode text or LaTeX, followed
//! by the declared parameter values. This is what `Name::EQUATIONS` and `Name::EQUATIONS_LATEX`
//! hold and what the generated struct's documentation shows.

use crate::derive::Derivation;
use crate::model::{Base, Chain};
use crate::symbolic::{At, Expr, Matrix, Param, Sym, latex, unicode};
use crate::symbols::{Equation, field, param};

/// A printer of expressions in one notation.
type Printer = fn(&Expr) -> String;

/// How one notation writes the report's pieces.
struct Style {
    expr: Printer,
    title: fn(&str) -> String,
    unit: fn(&str) -> String,
    heading: fn(&str) -> String,
    line: fn(&str, String) -> String,
    labelled: fn(&str, String) -> String,
    matrix: fn(&Matrix, Printer) -> String,
    names: Names,
}

/// Spellings of the compound names used in the report.
struct Names {
    q_rel: fn(usize) -> String,
    q_abs: fn(usize) -> String,
    r: fn(usize, u8) -> String,
    energy: fn(&str, usize) -> String,
    integral: fn(usize, String) -> String,
    along: fn(usize) -> String,
    across: &'static str,
    integrate: fn(usize, String) -> String,
    equals: &'static str,
}

fn sub(n: usize) -> String {
    n.to_string().chars().map(|c| char::from_u32(0x2080 + c.to_digit(10).unwrap_or(0)).unwrap_or(c)).collect()
}

const TEXT: Style = Style {
    expr: unicode,
    title: |t| format!("{t}\n"),
    unit: |u| format!(" {u}"),
    heading: |h| format!("\n## {h}\n"),
    line: |name, body| format!("  {name} = {body}\n"),
    labelled: |label, body| format!("  {label}: {body}\n"),
    matrix: |m, f| {
        let rows: Vec<String> = (0..m.rows())
            .map(|i| {
                let cols: Vec<String> = (0..m.cols()).map(|j| f(m.at(i, j))).collect();
                cols.join(", ")
            })
            .collect();
        if m.cols() == 1 { format!("[{}]ᵀ", rows.join(", ")) } else { format!("[[{}]]", rows.join("], [")) }
    },
    names: Names {
        q_rel: |i| format!("Q{}{}", sub(i - 1), sub(i)),
        q_abs: |i| format!("Q{}{}", sub(0), sub(i)),
        r: |i, order| match order {
            0 => format!("r{}", sub(i)),
            1 => format!("dr{}/dt", sub(i)),
            _ => format!("d²r{}/dt²", sub(i)),
        },
        energy: |kind, i| format!("{kind}{}", sub(i)),
        integral: |k, body| format!("∫₀^l{} ρ{} A{} [{body}] ds", sub(k), sub(k), sub(k)),
        along: |i| format!("along e{}", sub(i)),
        across: "across",
        integrate: |i, body| format!("∫₀^l{} [{body}] ds", sub(i)),
        equals: " = ",
    },
};

const LATEX: Style = Style {
    expr: latex,
    title: |t| format!("% {t}\n"),
    unit: |u| format!(" \\,\\mathrm{{{u}}}"),
    heading: |h| format!("\n% {h}\n"),
    line: |name, body| format!("{name} = {body} \\\\\n"),
    labelled: |label, body| format!("\\text{{{label}:}} \\quad {body} \\\\\n"),
    matrix: |m, f| {
        let rows: Vec<String> = (0..m.rows())
            .map(|i| (0..m.cols()).map(|j| f(m.at(i, j))).collect::<Vec<_>>().join(" & "))
            .collect();
        format!("\\begin{{bmatrix}} {} \\end{{bmatrix}}", rows.join(" \\\\ "))
    },
    names: Names {
        q_rel: |i| format!("Q_{{{}{}}}", i - 1, i),
        q_abs: |i| format!("Q_{{0{i}}}"),
        r: |i, order| match order {
            0 => format!("r_{{{i}}}"),
            1 => format!("\\dot{{r}}_{{{i}}}"),
            _ => format!("\\ddot{{r}}_{{{i}}}"),
        },
        energy: |kind, i| format!("{kind}_{{{i}}}"),
        integral: |k, body| format!("\\int_0^{{l_{{{k}}}}} \\rho_{{{k}}} A_{{{k}}} \\left[{body}\\right] ds"),
        along: |i| format!("\\text{{along }} e_{{{i}}}:"),
        across: "\\text{across:}",
        integrate: |i, body| format!("\\int_0^{{l_{{{i}}}}} \\left[{body}\\right] ds"),
        equals: " = ",
    },
};

fn eq(style: &Style, e: &Equation) -> String {
    format!("{}{}{}", (style.expr)(&e.lhs), style.names.equals, (style.expr)(&e.rhs))
}

fn render(chain: &Chain, d: &Derivation, style: &Style) -> String {
    let f = style.expr;
    let n = chain.links.len();
    let base = match chain.base {
        Base::Fixed => "fixed",
        Base::Free => "free",
    };
    let mut out = String::new();
    out.push_str(&(style.title)(&format!(
        "{}: planar chain of {n} elastic link(s) in rotation, base {base}",
        chain.name
    )));
    out.push_str(&(style.heading)("Absolute angle, rate and acceleration of each link"));
    for defs in &d.absolutes {
        for e in defs {
            out.push_str(&(style.line)(&f(&e.lhs), f(&e.rhs)));
        }
    }
    for l in &d.links {
        let i = l.index;
        out.push_str(&(style.heading)(&format!("Link {i}: kinematics")));
        out.push_str(&(style.line)(&(style.names.q_rel)(i), (style.matrix)(&l.q_relative, f)));
        if i > 1 {
            let raw = format!(
                "{} {} = {}",
                (style.names.q_abs)(i - 1),
                (style.names.q_rel)(i),
                (style.matrix)(&l.q_product, f)
            );
            out.push_str(&(style.line)(&(style.names.q_abs)(i), raw));
        }
        out.push_str(&(style.line)(&(style.names.q_abs)(i), (style.matrix)(&l.q_absolute, f)));
        for (order, m) in [&l.position, &l.velocity, &l.acceleration].into_iter().enumerate() {
            out.push_str(&(style.line)(&(style.names.r)(i, order as u8), (style.matrix)(m, f)));
        }
        out.push_str(&(style.heading)(&format!(
            "Link {i}: acceleration in the link frame (Q_0{i}^T d2r_{i}/dt2)"
        )));
        for t in &l.local_terms {
            let body = format!(
                "{} {}; {} {}",
                (style.names.along)(i),
                f(&t.axial),
                style.names.across,
                f(&t.transverse)
            );
            out.push_str(&(style.labelled)(t.name, body));
        }
        out.push_str(&(style.heading)(&format!("Link {i}: kinetic and strain energy")));
        out.push_str(&(style.line)(
            &(style.names.energy)("T", i),
            (style.names.integrate)(i, f(&l.kinetic_density)),
        ));
        out.push_str(&(style.line)(
            &(style.names.energy)("V", i),
            (style.names.integrate)(i, f(&l.strain_density)),
        ));
        out.push_str(&(style.heading)(&format!("Link {i}: axial equation of motion")));
        out.push_str(&(style.labelled)("coupled", eq(style, &l.axial_coupled)));
        out.push_str(&(style.labelled)("decoupled", eq(style, &l.axial_decoupled)));
        out.push_str(&(style.labelled)("decoupled, global X", eq(style, &l.global_x)));
        out.push_str(&(style.labelled)("decoupled, global Y", eq(style, &l.global_y)));
        out.push_str(&(style.heading)(&format!(
            "Link {i}: decoupled boundary conditions and frequency domain"
        )));
        out.push_str(&(style.labelled)("base", eq(style, &l.boundary[0])));
        out.push_str(&(style.labelled)("tip", eq(style, &l.boundary[1])));
        let (u, u2) = (field(i, 0, 0, At::S), field(i, 2, 0, At::S));
        let k2 = Expr::sym(Sym::WaveNumberSq(i));
        let g = Expr::sym(Sym::StaticLoad(i));
        let harmonic = eq(style, &Equation { lhs: &u2 + &k2 * &u, rhs: Expr::zero() });
        out.push_str(&(style.labelled)("field equation for u = U(s) exp(i w t)", harmonic));
        out.push_str(&(style.line)(&f(&k2), f(&l.wave_number_sq)));
        let statics = eq(style, &Equation { lhs: &u2 + &k2 * &u, rhs: -(&g * Expr::sym(Sym::Coord)) });
        out.push_str(&(style.labelled)("static field equation (k at w = 0)", statics));
        out.push_str(&(style.line)(&f(&g), f(&l.static_load)));
    }
    out.push_str(&(style.heading)("Coupled chain: force balance at each link's tip"));
    for b in &d.joint_balance {
        let mut rhs = f(&b.external);
        for (k, integrand) in &b.inertia {
            rhs.push_str(&format!(" − {}", (style.names.integral)(*k, f(integrand))));
        }
        out.push_str(&(style.line)(&f(&b.axial_force), rhs));
    }
    {
        let system = &d.coupled;
        out.push_str(&(style.heading)(
            "Coupled chain in the frequency domain (each u is its amplitude U in u = U exp(i w t); a time derivative is a factor (i w))",
        ));
        let n = chain.links.len();
        for (k, e) in system.equations.iter().enumerate() {
            let label = match k {
                k if k < n => format!("field equation, link {}", k + 1),
                k if k < 2 * n => format!("force balance, tip of link {}", k - n + 1),
                _ => "tip displacement along the last link".to_string(),
            };
            out.push_str(&(style.labelled)(&label, eq(style, e)));
        }
        for k in 1..=n {
            let compatibility = Equation { lhs: field(k, 0, 0, At::Base), rhs: Expr::zero() };
            let joint = if k == 1 {
                "base condition, link 1".to_string()
            } else {
                format!("compatibility at joint {k}")
            };
            if k > 1 || chain.base == Base::Fixed {
                out.push_str(&(style.labelled)(&joint, eq(style, &compatibility)));
            }
        }
        for k in 0..n {
            let load = &system.static_uniform[k] + &system.static_linear[k] * Expr::sym(Sym::Coord);
            out.push_str(&(style.labelled)(
                &format!("steady state, link {}: static load beyond G", k + 1),
                f(&load),
            ));
        }
        for (j, b) in system.static_balance.iter().enumerate() {
            out.push_str(&(style.labelled)(
                &format!("steady state, tip of link {}: rigid inertia of the outer links", j + 1),
                f(b),
            ));
        }
    }
    out.push_str(&(style.heading)("Parameters"));
    for (k, link) in chain.links.iter().enumerate() {
        let i = k + 1;
        if let Some(name) = &link.name {
            out.push_str(&(style.title)(&format!("link {i}: {name}")));
        }
        let values = [
            (Param::E, link.e, "Pa"),
            (Param::Rho, link.rho, "kg/m^3"),
            (Param::A, link.a, "m^2"),
            (Param::L, link.l, "m"),
            (Param::Eta, link.eta, ""),
        ];
        for (p, v, u) in values {
            let unit = if u.is_empty() { String::new() } else { (style.unit)(u) };
            out.push_str(&(style.line)(&f(&param(p, i)), format!("{}{unit}", f(&Expr::num(v)))));
        }
    }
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
