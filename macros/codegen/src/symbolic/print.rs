//! Printing: Unicode text and LaTeX for review, Rust tokens (with shared subexpressions) for code.

use std::cell::RefCell;
use std::fmt;

use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};

use super::expr::{At, Expr, ExprMap, Field, Node, Param, Sym};

/// How one notation spells the pieces of an expression.
trait Notation {
    fn symbol(&self, s: &Sym) -> String;
    fn number(&self, x: f64) -> String;
    /// What follows a base raised to the power `n`.
    fn power(&self, n: i32) -> String;
    /// A function's name and argument: `{0}name{1}argument{2}`.
    const FUNCTION: [&'static str; 3];
    /// A fraction: `{0}numerator{1}denominator{2}`.
    const FRACTION: [&'static str; 3];
    /// Parentheses.
    const PAREN: [&'static str; 2] = ["(", ")"];
    const TIMES: &'static str;
    const MINUS: &'static str;
    /// Which notation, for the cache of rendered expressions.
    const NOTATION: Dialect;
}

/// The notations whose renderings [`with_render_cache`] keeps.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Dialect {
    Unicode,
    Latex,
    MathMl,
}

/// Rendered expressions by expression, notation and width budget, and widths, while
/// [`with_render_cache`] runs.
#[derive(Default)]
pub(crate) struct RenderCache {
    text: ExprMap<Vec<(Dialect, usize, String)>>,
    widths: ExprMap<usize>,
}

thread_local! {
    static CACHE: RefCell<Option<RenderCache>> = const { RefCell::new(None) };
}

/// Runs `f` with every expression rendered (in any notation) once: a report prints the same
/// subexpressions in many equations.
pub(crate) fn with_render_cache<T>(f: impl FnOnce() -> T) -> T {
    let outer = CACHE.with(|c| c.borrow_mut().replace(RenderCache::default()));
    let out = f();
    CACHE.with(|c| *c.borrow_mut() = outer);
    out
}

/// Writes `render`'s text to `out`, or what it wrote before for the same arguments while a cache
/// is active.
pub(crate) fn write_cached(
    dialect: Dialect,
    e: &Expr,
    budget: usize,
    out: &mut String,
    render: impl FnOnce(&mut String),
) {
    // Without a cache, written from the cache, or to be written and kept.
    let (active, written) = CACHE.with(|c| match c.borrow().as_ref() {
        None => (false, false),
        Some(c) => match c.text.get(e).and_then(|v| v.iter().find(|(d, b, _)| *d == dialect && *b == budget))
        {
            Some((_, _, text)) => {
                out.push_str(text);
                (true, true)
            }
            None => (true, false),
        },
    });
    if written {
        return;
    }
    let start = out.len();
    render(out);
    if active {
        let text = out[start..].to_string();
        CACHE.with(|c| {
            if let Some(c) = c.borrow_mut().as_mut() {
                match c.text.get_mut(e) {
                    Some(v) => v.push((dialect, budget, text)),
                    None => c.text.insert(e.clone(), vec![(dialect, budget, text)]),
                }
            }
        });
    }
}

/// `width()`, kept like a rendering ([`write_cached`]).
pub(crate) fn cached_width(e: &Expr, width: impl FnOnce() -> usize) -> usize {
    let known = CACHE.with(|c| c.borrow().as_ref().map(|c| c.widths.get(e).copied()));
    match known {
        None => width(),
        Some(Some(w)) => w,
        Some(None) => {
            let w = width();
            CACHE.with(|c| {
                if let Some(c) = c.borrow_mut().as_mut() {
                    c.widths.insert(e.clone(), w);
                }
            });
            w
        }
    }
}

fn subscript(n: usize) -> String {
    n.to_string().chars().map(|c| char::from_u32(0x2080 + c.to_digit(10).unwrap_or(0)).unwrap_or(c)).collect()
}

fn superscript(n: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::new();
    if n < 0 {
        s.push('⁻');
    }
    for c in n.unsigned_abs().to_string().chars() {
        s.push(DIGITS[c.to_digit(10).unwrap_or(0) as usize]);
    }
    s
}

pub(crate) fn plain_number(x: f64) -> String {
    if let Some(d) = [2.0, 3.0, 4.0, 6.0]
        .into_iter()
        .find(|d| x.fract() != 0.0 && (x * d).fract() == 0.0 && x.abs() < 100.0)
    {
        return format!("{}/{}", (x * d) as i64, d as i64);
    }
    if x.fract() == 0.0 && x.abs() < 1e6 {
        format!("{}", x as i64)
    } else if x.abs() >= 1e6 || x.abs() < 1e-3 {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

struct Unicode;
/// The letter of a parameter, as the text and MathML printers write it.
pub fn param_letter(p: Param) -> &'static str {
    match p {
        Param::E => "E",
        Param::Rho => "ρ",
        Param::A => "A",
        Param::L => "l",
        Param::Eta => "η",
        Param::I => "I",
    }
}

impl Notation for Unicode {
    const TIMES: &'static str = " ";
    const MINUS: &'static str = "−";
    const NOTATION: Dialect = Dialect::Unicode;
    fn symbol(&self, s: &Sym) -> String {
        match s {
            Sym::Param(p, i) => format!("{}{}", param_letter(*p), subscript(*i)),
            Sym::Joint { joint, order } => match order {
                0 => format!("φ{}", subscript(*joint)),
                1 => format!("ω{}", subscript(*joint)),
                2 => format!("ε{}", subscript(*joint)),
                n => format!("φ{}⁽{}⁾", subscript(*joint), superscript(*n as i32)),
            },
            Sym::Absolute { link, order } => match order {
                0 => format!("θ{}", subscript(*link)),
                1 => format!("Ω{}", subscript(*link)),
                2 => format!("Ω\u{307}{}", subscript(*link)),
                n => format!("θ{}⁽{}⁾", subscript(*link), superscript(*n as i32)),
            },
            Sym::Field { field, link, ds, dt, at } => {
                let dots = match dt {
                    0 => String::new(),
                    1 => "\u{307}".into(),
                    2 => "\u{308}".into(),
                    n => format!("⁽{}⁾", superscript(*n as i32)),
                };
                let (letter, axis) = match field {
                    Field::Axial => ("u", ""),
                    Field::GlobalX => ("u", "X"),
                    Field::GlobalY => ("u", "Y"),
                    Field::Transverse => ("v", ""),
                };
                let primes = match ds {
                    0 => String::new(),
                    1 => "′".into(),
                    2 => "″".into(),
                    n => format!("⁽{}⁾", superscript(*n as i32)),
                };
                let at = match at {
                    At::S => String::new(),
                    At::Base => "(0)".into(),
                    At::Tip => format!("(l{})", subscript(*link)),
                };
                format!("{letter}{dots}{}{axis}{primes}{at}", subscript(*link))
            }
            Sym::SteadyForce { link, ds } => {
                let primes = match ds {
                    0 => String::new(),
                    1 => "′".into(),
                    2 => "″".into(),
                    n => format!("⁽{}⁾", superscript(*n as i32)),
                };
                format!("N⁰{}{primes}", subscript(*link))
            }
            Sym::Coord => "s".into(),
            Sym::Load(i) => format!("f{}", subscript(*i)),
            Sym::FreqSq => "w²".into(),
            Sym::ImagFreq => "(i w)".into(),
            Sym::Integral(i) => format!("∫₀^l{} u{} ds", subscript(*i), subscript(*i)),
            Sym::TipForce(i) => format!("F{}", subscript(*i)),
            Sym::WaveNumberSq(i) => format!("k{}²", subscript(*i)),
            Sym::StaticLoad(i) => format!("g{}", subscript(*i)),
            Sym::OuterMass(i) => format!("M{}", subscript(*i)),
            Sym::Payload { inertia } => if *inertia { "Jₚ" } else { "mₚ" }.into(),
            Sym::Hub { joint, inertia } => {
                format!("{}ₕ{}", if *inertia { "J" } else { "m" }, subscript(*joint))
            }
            Sym::BaseVelocity { link, across, dt } => {
                let order =
                    if *dt == 0 { String::new() } else { format!("⁽{}⁾", superscript(i32::from(*dt))) };
                format!("ṗ{}{}{order}", subscript(*link), if *across { "⊥" } else { "∥" })
            }
            Sym::Named(n) => n.clone(),
        }
    }
    fn number(&self, x: f64) -> String {
        plain_number(x)
    }
    fn power(&self, n: i32) -> String {
        superscript(n)
    }
    const FUNCTION: [&'static str; 3] = ["", "(", ")"];
    const FRACTION: [&'static str; 3] = ["", "/", ""];
}

struct Latex;
impl Notation for Latex {
    const TIMES: &'static str = " \\, ";
    const MINUS: &'static str = "-";
    const NOTATION: Dialect = Dialect::Latex;
    fn symbol(&self, s: &Sym) -> String {
        match s {
            Sym::Param(p, i) => {
                let name = match p {
                    Param::E => "E",
                    Param::Rho => "\\rho",
                    Param::A => "A",
                    Param::L => "l",
                    Param::Eta => "\\eta",
                    Param::I => "I",
                };
                format!("{name}_{{{i}}}")
            }
            Sym::Joint { joint, order } => match order {
                0 => format!("\\varphi_{{{joint}}}"),
                1 => format!("\\omega_{{{joint}}}"),
                2 => format!("\\varepsilon_{{{joint}}}"),
                n => format!("\\varphi_{{{joint}}}^{{({n})}}"),
            },
            Sym::Absolute { link, order } => match order {
                0 => format!("\\theta_{{{link}}}"),
                1 => format!("\\Omega_{{{link}}}"),
                2 => format!("\\dot{{\\Omega}}_{{{link}}}"),
                n => format!("\\theta_{{{link}}}^{{({n})}}"),
            },
            Sym::Field { field, link, ds, dt, at } => {
                let (letter, axis) = match field {
                    Field::Axial => ("u", ""),
                    Field::GlobalX => ("u", "X"),
                    Field::GlobalY => ("u", "Y"),
                    Field::Transverse => ("v", ""),
                };
                let base = match dt {
                    0 => letter.to_string(),
                    1 => format!("\\dot{{{letter}}}"),
                    2 => format!("\\ddot{{{letter}}}"),
                    n => format!("{letter}^{{({n})}}"),
                };
                let primes = "'".repeat(*ds as usize);
                let at = match at {
                    At::S => String::new(),
                    At::Base => "(0)".into(),
                    At::Tip => format!("(l_{{{link}}})"),
                };
                format!("{base}_{{{link}{axis}}}{primes}{at}")
            }
            Sym::SteadyForce { link, ds } => format!("N^{{0}}_{{{link}}}{}", "'".repeat(*ds as usize)),
            Sym::Coord => "s".into(),
            Sym::Load(i) => format!("f_{{{i}}}"),
            Sym::FreqSq => "w^{2}".into(),
            Sym::ImagFreq => "(i w)".into(),
            Sym::Integral(i) => format!("\\int_0^{{l_{{{i}}}}} u_{{{i}}} \\, ds"),
            Sym::TipForce(i) => format!("F_{{{i}}}"),
            Sym::WaveNumberSq(i) => format!("k_{{{i}}}^{{2}}"),
            Sym::StaticLoad(i) => format!("g_{{{i}}}"),
            Sym::OuterMass(i) => format!("M_{{{i}}}"),
            Sym::Payload { inertia } => if *inertia { "J_{p}" } else { "m_{p}" }.into(),
            Sym::Hub { joint, inertia } => format!("{}_{{h{joint}}}", if *inertia { "J" } else { "m" }),
            Sym::BaseVelocity { link, across, dt } => {
                let order = if *dt == 0 { String::new() } else { format!("^{{({dt})}}") };
                format!("\\dot{{p}}_{{{link}{}}}{order}", if *across { "\\perp" } else { "\\parallel" })
            }
            Sym::Named(n) => n.clone(),
        }
    }
    fn number(&self, x: f64) -> String {
        let s = plain_number(x);
        if let Some((p, q)) = s.split_once('/') {
            return format!("\\tfrac{{{p}}}{{{q}}}");
        }
        match s.split_once('e') {
            Some((m, e)) => format!("{m} \\cdot 10^{{{e}}}"),
            None => s,
        }
    }
    fn power(&self, n: i32) -> String {
        format!("^{{{n}}}")
    }
    const FUNCTION: [&'static str; 3] = ["\\", "\\left(", "\\right)"];
    const FRACTION: [&'static str; 3] = ["\\frac{", "}{", "}"];
    const PAREN: [&'static str; 2] = ["\\left(", "\\right)"];
}

/// Writes `e` as a factor (parenthesised if it is a sum or signed product).
fn write_factor<N: Notation>(n: &N, e: &Expr, out: &mut String) {
    let paren = match e.node() {
        Node::Add(_) | Node::Mul(_) => true,
        Node::Num(x) => x.value() < 0.0,
        _ => false,
    };
    if paren {
        out.push_str(N::PAREN[0]);
        write(n, e, out);
        out.push_str(N::PAREN[1]);
    } else {
        write(n, e, out);
    }
}

/// The base of a factor (`x` for `x^n`): factors are shown in the order of their bases, so that
/// `ρ₁ A₁ Ω₁² u₁` reads parameters, then rates, then fields.
fn base_of(e: &Expr) -> &Expr {
    match e.node() {
        Node::Pow(b, _) => b,
        _ => e,
    }
}

/// Display rank of a term: highest time derivative of a field first, then highest `s` derivative.
pub(crate) fn term_rank(t: &Expr) -> (std::cmp::Reverse<u8>, std::cmp::Reverse<u8>) {
    let mut best = (0u8, 0u8);
    fn walk(e: &Expr, best: &mut (u8, u8)) {
        match e.node() {
            Node::Sym(Sym::Field { ds, dt, .. }) => *best = (*best).max((dt + 1, *ds)),
            _ => e.child_slice().iter().for_each(|c| walk(c, best)),
        }
    }
    walk(t, &mut best);
    (std::cmp::Reverse(best.0), std::cmp::Reverse(best.1))
}

/// The factors of a monomial `m` in display order (by base), split into the numerator's and
/// the denominator's, each of the latter with its exponent made positive. Every printer writes
/// a monomial from these.
pub(crate) fn fraction_parts(m: &Expr) -> (Vec<Expr>, Vec<(Expr, i32)>) {
    match m.node() {
        Node::Mul(f) => fraction_parts_of(f),
        _ if m.is_one() => fraction_parts_of(&[]),
        _ => fraction_parts_of(std::slice::from_ref(m)),
    }
}

/// [`fraction_parts`] of the monomial of `factors`.
fn fraction_parts_of(factors: &[Expr]) -> (Vec<Expr>, Vec<(Expr, i32)>) {
    let mut factors = factors.to_vec();
    factors.sort_by(|a, b| base_of(a).cmp(base_of(b)));
    let mut num = Vec::new();
    let mut den = Vec::new();
    for f in factors {
        match f.node() {
            Node::Pow(b, e) if *e < 0 => den.push((b.clone(), -e)),
            _ => num.push(f),
        }
    }
    (num, den)
}

/// Writes the monomial `c` times `factors` (`c >= 0`, no numeric factor among them) without
/// sign: numerator factors over denominator factors.
fn write_monomial<N: Notation>(n: &N, c: f64, factors: &[Expr], out: &mut String) {
    let (top, bottom) = fraction_parts_of(factors);
    if !bottom.is_empty() {
        out.push_str(N::FRACTION[0]);
    }
    let start = out.len();
    if c != 1.0 || (top.is_empty() && bottom.is_empty()) {
        out.push_str(&n.number(c));
    }
    for f in &top {
        if out.len() > start {
            out.push_str(N::TIMES);
        }
        write_factor(n, f, out);
    }
    if out.len() == start {
        out.push('1');
    }
    if bottom.is_empty() {
        return;
    }
    out.push_str(N::FRACTION[1]);
    for (k, (b, e)) in bottom.iter().enumerate() {
        if k > 0 {
            out.push_str(N::TIMES);
        }
        write_factor(n, b, out);
        if *e != 1 {
            out.push_str(&n.power(*e));
        }
    }
    out.push_str(N::FRACTION[2]);
}

/// The factors of a term's monomial and its coefficient.
fn monomial_of(t: &Expr) -> (f64, &[Expr]) {
    match t.node() {
        Node::Num(x) => (x.value(), &[]),
        Node::Mul(f) => match f[0].as_num() {
            Some(c) => (c, &f[1..]),
            None => (1.0, f.as_slice()),
        },
        _ => (1.0, std::slice::from_ref(t)),
    }
}

fn render<N: Notation>(n: &N, e: &Expr) -> String {
    let mut out = String::new();
    write(n, e, &mut out);
    out
}

/// Writes `e`, from the cache of renderings where one is active.
fn write<N: Notation>(n: &N, e: &Expr, out: &mut String) {
    write_cached(N::NOTATION, e, usize::MAX, out, |out| write_node(n, e, out));
}

fn write_node<N: Notation>(n: &N, e: &Expr, out: &mut String) {
    match e.node() {
        Node::Num(x) => {
            let v = x.value();
            if v < 0.0 {
                out.push_str(N::MINUS);
                out.push_str(&n.number(-v));
            } else {
                out.push_str(&n.number(v));
            }
        }
        Node::Sym(s) => out.push_str(&n.symbol(s)),
        Node::Add(terms) => {
            let mut terms = terms.clone();
            terms.sort_by_cached_key(term_rank);
            for (i, t) in terms.iter().enumerate() {
                let (c, factors) = monomial_of(t);
                match (i, c < 0.0) {
                    (0, false) => {}
                    (0, true) => out.push_str(N::MINUS),
                    (_, false) => out.push_str(" + "),
                    (_, true) => {
                        out.push(' ');
                        out.push_str(N::MINUS);
                        out.push(' ');
                    }
                }
                write_monomial(n, c.abs(), factors, out);
            }
        }
        Node::Mul(_) => {
            let (c, factors) = monomial_of(e);
            if c < 0.0 {
                out.push_str(N::MINUS);
            }
            write_monomial(n, c.abs(), factors, out);
        }
        Node::Pow(_, k) if *k < 0 => write_monomial(n, 1.0, std::slice::from_ref(e), out),
        Node::Pow(b, k) => {
            write_factor(n, b, out);
            out.push_str(&n.power(*k));
        }
        Node::Sin(x) | Node::Cos(x) => {
            out.push_str(N::FUNCTION[0]);
            out.push_str(if matches!(e.node(), Node::Sin(_)) { "sin" } else { "cos" });
            out.push_str(N::FUNCTION[1]);
            write(n, x, out);
            out.push_str(N::FUNCTION[2]);
        }
    }
}

/// Unicode text, e.g. `ρ₁ (w² + Ω₁²)/E₁`.
pub fn unicode(e: &Expr) -> String {
    render(&Unicode, e)
}

/// Expressions debug-print in the Unicode notation.
impl fmt::Debug for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&unicode(self))
    }
}

/// LaTeX, e.g. `\frac{\rho_{1} \, \left(w^{2} + \Omega_{1}^{2}\right)}{E_{1}}`.
pub fn latex(e: &Expr) -> String {
    render(&Latex, e)
}

/// One binding of emitted code, to be written in a scalar.
#[derive(Clone)]
enum Binding {
    /// `let name: scalar = value;`
    Value(Ident, TokenStream),
    /// `let name: scalar = private::function(argument);`
    Call(Ident, Ident, TokenStream),
    /// `let (sin, cos): (scalar, scalar) = private::sin_cos(argument);`
    SinCos(Ident, Ident, TokenStream),
}

/// Code for expressions, in no scalar yet: the bindings of their shared subexpressions and their
/// values (which only name the bindings' scalar through them).
#[derive(Clone)]
pub struct Emitted {
    bindings: Vec<Binding>,
    values: Vec<TokenStream>,
}

impl Emitted {
    /// The statements and the value expressions in the float type `scalar`, `private` being the
    /// path of the runtime's float functions in it.
    pub fn tokens(
        &self,
        private: &TokenStream,
        scalar: &TokenStream,
    ) -> (Vec<TokenStream>, Vec<TokenStream>) {
        let lets = self
            .bindings
            .iter()
            .map(|b| match b {
                Binding::Value(name, value) => quote! { let #name: #scalar = #value; },
                Binding::Call(name, f, x) => quote! { let #name: #scalar = #private::#f(#x); },
                Binding::SinCos(s, c, x) => {
                    quote! { let (#s, #c): (#scalar, #scalar) = #private::sin_cos(#x); }
                }
            })
            .collect();
        (lets, self.values.clone())
    }
}

/// Emits Rust code for expressions, computing every shared subexpression and every `sin`/`cos`
/// once, in `let __tN` bindings.
pub struct RustEmitter<'a> {
    leaf: &'a dyn Fn(&Sym) -> TokenStream,
    number: &'a dyn Fn(f64) -> TokenStream,
    uses: ExprMap<usize>,
    bound: ExprMap<Ident>,
    lets: Vec<Binding>,
}

impl<'a> RustEmitter<'a> {
    /// `leaf` spells each symbol and `number` each (non-negative) number.
    pub fn new(leaf: &'a dyn Fn(&Sym) -> TokenStream, number: &'a dyn Fn(f64) -> TokenStream) -> Self {
        RustEmitter { leaf, number, uses: ExprMap::default(), bound: ExprMap::default(), lets: Vec::new() }
    }

    fn count(&mut self, e: &Expr) {
        let first = match self.uses.get_mut(e) {
            Some(n) => {
                *n += 1;
                false
            }
            None => {
                self.uses.insert(e.clone(), 1);
                true
            }
        };
        if first {
            for c in e.child_slice() {
                self.count(c);
            }
        }
    }

    /// The code of `roots`, in order.
    pub fn emit(mut self, roots: &[Expr]) -> Emitted {
        for r in roots {
            self.count(r);
        }
        let values = roots.iter().map(|r| self.value(r)).collect();
        Emitted { bindings: self.lets, values }
    }

    fn name(&self) -> Ident {
        format_ident!("__t{}", self.lets.len(), span = Span::call_site())
    }

    fn bind(&mut self, e: &Expr, tokens: TokenStream) -> TokenStream {
        let name = self.name();
        self.lets.push(Binding::Value(name.clone(), tokens));
        self.bound.insert(e.clone(), name.clone());
        quote! { #name }
    }

    fn value(&mut self, e: &Expr) -> TokenStream {
        if let Some(name) = self.bound.get(e) {
            return quote! { #name };
        }
        let tokens = match e.node() {
            Node::Num(x) => {
                let lit = (self.number)(x.value().abs());
                return if x.value() < 0.0 {
                    quote! { (-#lit) }
                } else {
                    quote! { #lit }
                };
            }
            Node::Sym(s) => return (self.leaf)(s),
            Node::Add(terms) => {
                // A coefficient shared by every term is multiplied once: `(a + b) * c`.
                let shared = terms[0].split_coefficient().0.abs();
                let common = shared != 1.0 && terms.iter().all(|t| t.split_coefficient().0.abs() == shared);
                let mut out = TokenStream::new();
                for (i, t) in terms.iter().enumerate() {
                    let (c, m) = t.split_coefficient();
                    let magnitude = if common { 1.0 } else { c.abs() };
                    let body = self.value(&Expr::mul([Expr::num(magnitude), m]));
                    out.extend(match (i, c < 0.0) {
                        (0, false) => quote! { #body },
                        (0, true) => quote! { -#body },
                        (_, false) => quote! { + #body },
                        (_, true) => quote! { - #body },
                    });
                }
                if common {
                    let c = (self.number)(shared);
                    quote! { ((#out) * #c) }
                } else {
                    quote! { (#out) }
                }
            }
            Node::Mul(f) if f.len() > 1 && f[0].as_num() == Some(-1.0) => {
                // `-(a * b)`, not `a * b * (-1.0)`.
                let rest = self.value(&Expr::mul(f[1..].iter().cloned()));
                quote! { (-#rest) }
            }
            Node::Mul(f) => {
                // Symbols first, the numeric coefficient last: `a * b * 2.0`.
                let mut parts: Vec<TokenStream> = f[1..].iter().map(|g| self.value(g)).collect();
                let head = self.value(&f[0]);
                if f[0].as_num().is_some() {
                    parts.push(head);
                } else {
                    parts.insert(0, head);
                }
                let mut it = parts.into_iter();
                let first = it.next().unwrap_or_else(|| (self.number)(1.0));
                let rest = it.map(|p| quote! { * #p });
                quote! { (#first #(#rest)*) }
            }
            Node::Pow(b, n) => {
                let base = self.value(b);
                let shared = matches!(b.node(), Node::Sym(_)) || self.bound.contains_key(b);
                let base = if shared { base } else { self.bind(b, base) };
                let k = n.unsigned_abs() as usize;
                let product = std::iter::repeat_n(&base, k).enumerate().map(|(i, b)| {
                    if i == 0 {
                        quote! { #b }
                    } else {
                        quote! { * #b }
                    }
                });
                let product = quote! { (#(#product)*) };
                if *n < 0 {
                    let one = (self.number)(1.0);
                    quote! { (#one / #product) }
                } else {
                    product
                }
            }
            Node::Sin(x) | Node::Cos(x) => {
                // Sine and cosine of one angle, both used: one evaluation of both.
                let (sin, cos) = (x.sin(), x.cos());
                let paired = [&sin, &cos].iter().all(|t| matches!(t.node(), Node::Sin(_) | Node::Cos(_)))
                    && self.uses.contains_key(if matches!(e.node(), Node::Sin(_)) { &cos } else { &sin });
                let x = self.value(x);
                if paired {
                    let n = self.lets.len();
                    let (s, c) = (format_ident!("__s{}", n), format_ident!("__c{}", n));
                    self.lets.push(Binding::SinCos(s.clone(), c.clone(), x));
                    self.bound.insert(sin, s);
                    self.bound.insert(cos, c);
                    return self.value(e);
                }
                let f = format_ident!("{}", if matches!(e.node(), Node::Sin(_)) { "sin" } else { "cos" });
                let name = self.name();
                self.lets.push(Binding::Call(name.clone(), f, x));
                self.bound.insert(e.clone(), name.clone());
                return quote! { #name };
            }
        };
        if self.uses.get(e).copied().unwrap_or(0) > 1 { self.bind(e, tokens) } else { tokens }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::parse_test_expr as e;
    use proc_macro2::Literal;

    #[test]
    fn unicode_and_latex_spell_the_model() {
        let rho = Expr::sym(Sym::Param(Param::Rho, 1));
        let big_e = Expr::sym(Sym::Param(Param::E, 1));
        let omega = Expr::sym(Sym::Absolute { link: 1, order: 1 });
        let z = &rho * (Expr::sym(Sym::FreqSq) + omega.pow(2)) / &big_e;
        assert_eq!(unicode(&z), "ρ₁ (w² + Ω₁²)/E₁");
        assert_eq!(latex(&z), "\\frac{\\rho_{1} \\, \\left(w^{2} + \\Omega_{1}^{2}\\right)}{E_{1}}");
        assert_eq!(unicode(&e("a - 2*b")), "a − 2 b");
        let u = Expr::sym(Sym::Field { field: Field::Axial, link: 2, ds: 0, dt: 2, at: At::Tip });
        assert_eq!(unicode(&u), "u\u{308}₂(l₂)");
    }

    /// `expr` is the lower layer: it must not reach into the printers (its `Debug` lives here).
    #[test]
    fn expressions_do_not_depend_on_the_printers() {
        let source = include_str!("expr.rs");
        for needle in ["print::", "unicode(", "latex(", "RustEmitter"] {
            assert!(!source.contains(needle), "expr.rs mentions {needle}");
        }
        assert_eq!(format!("{:?}", e("a - 2*b")), "a − 2 b");
    }

    #[test]
    fn rust_code_computes_each_shared_subexpression_once() {
        let leaf = |s: &Sym| match s {
            Sym::Named(n) => {
                let id = format_ident!("{}", n);
                quote! { #id }
            }
            _ => quote! { unreachable },
        };
        let x = e("sin(a + b) * c + sin(a + b) * (a + b)^2");
        let number = |x: f64| {
            let x = Literal::f64_unsuffixed(x);
            quote! { #x }
        };
        let (lets, values) =
            RustEmitter::new(&leaf, &number).emit(&[x]).tokens(&quote! { rt }, &quote! { f64 });
        let code = quote! { #(#lets)* #(#values)* }.to_string();
        assert_eq!(code.matches("rt :: sin").count(), 1, "{code}");
        assert_eq!(code.matches("(a + b)").count(), 1, "{code}");
    }
}
