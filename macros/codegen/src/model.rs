//! Step 2: [`ChainDecl`] to a validated [`Chain`]: every parameter known, present once, finite and
//! in range. All mistakes are collected so that one build reports each of them.

use proc_macro2::Span;
use syn::{Attribute, Ident, Visibility};

use crate::ast::{ChainDecl, LinkDecl};
use crate::consteval::evaluate;
use crate::symbolic::{At, Expr, Param};
use crate::symbols::{Equation, equation, field, param};

/// How the chain's first link is held at the origin. Everything downstream (the derived boundary
/// functionals, and through them the runtime's spectral counts and drift checks) follows from
/// [`Base::condition`]: a new kind of base is a variant, its keyword and its condition here.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Base {
    /// `u_1(0) = 0`.
    Fixed,
    /// `E_1 A_1 u_1'(0) = 0`: sliding along its rotating guide.
    Free,
}

impl Base {
    /// Every kind with its keyword in the DSL.
    pub const KINDS: [(Base, &'static str); 2] = [(Base::Fixed, "fixed"), (Base::Free, "free")];

    /// The keyword of this kind.
    pub fn keyword(self) -> &'static str {
        Base::KINDS.iter().find(|(b, _)| *b == self).map_or("", |(_, k)| k)
    }

    /// The condition at the base `s = 0` of link `link` (from 1) held this way.
    pub fn condition(self, link: usize) -> Equation {
        match self {
            Base::Fixed => equation(field(link, 0, 0, At::Base), Expr::zero()),
            Base::Free => equation(
                param(Param::E, link) * param(Param::A, link) * field(link, 1, 0, At::Base),
                Expr::zero(),
            ),
        }
    }
}

/// One validated link.
#[derive(Clone)]
pub struct Link {
    /// The user's name, if any.
    pub name: Option<Ident>,
    /// Young's modulus, Pa.
    pub e: f64,
    /// Density, kg/m^3.
    pub rho: f64,
    /// Cross-section, m^2.
    pub a: f64,
    /// Length, m.
    pub l: f64,
    /// Loss factor.
    pub eta: f64,
    /// Each parameter as declared, in the order `E`, `rho`, `A`, `l`, `eta` (`None` when not
    /// given: only `eta`, which defaults to 0).
    pub declared: [Option<Declared>; 5],
    /// The span of the link's parameter list.
    pub paren: Span,
}

/// One declared parameter value: its source text, and its tokens for diagnostics on what is
/// derived from it.
#[derive(Clone)]
pub struct Declared {
    /// The expression as written, e.g. `70e9` or `1.0 / 2.0`.
    pub text: String,
    /// `true` for a plain number literal, whose text is its value.
    pub literal: bool,
    /// The expression's tokens.
    pub expr: syn::Expr,
}

impl Declared {
    fn of(value: &syn::Expr) -> Self {
        let text = quote::ToTokens::to_token_stream(value).to_string();
        // Token spacing as a person writes it: `core::f64::consts::PI`, `(1.0 / 2.0)`, `-1`.
        let text = text.replace(" :: ", "::").replace(":: ", "::").replace("( ", "(").replace(" )", ")");
        let text = match text.strip_prefix("- ") {
            Some(rest) => format!("-{rest}"),
            None => text,
        };
        Declared { text, literal: matches!(value, syn::Expr::Lit(_)), expr: value.clone() }
    }
}

/// A validated chain.
pub struct Chain {
    /// Attributes to pass through.
    pub attrs: Vec<Attribute>,
    /// Visibility.
    pub vis: Visibility,
    /// The struct's name.
    pub name: Ident,
    /// The base condition of link 1.
    pub base: Base,
    /// The links, base to tip.
    pub links: Vec<Link>,
}

/// The parameter keys, canonical spelling first, then accepted aliases.
const KEYS: &[(&str, &[&str])] =
    &[("E", &["E"]), ("rho", &["rho", "ρ"]), ("A", &["A"]), ("l", &["l"]), ("eta", &["eta", "η"])];

/// Names that generated items already use.
const RESERVED: &[&str] = &["LINKS", "EQUATIONS", "EQUATIONS_LATEX"];

/// Collects errors so that all of them are reported at once.
#[derive(Default)]
struct Errors(Option<syn::Error>);

impl Errors {
    fn push(&mut self, span: Span, message: impl std::fmt::Display) {
        self.add(syn::Error::new(span, message));
    }

    /// An error over all of `tokens` (a whole expression such as `-70e9`, not its first token).
    fn push_spanned(&mut self, tokens: &impl quote::ToTokens, message: impl std::fmt::Display) {
        self.add(syn::Error::new_spanned(tokens, message));
    }

    fn add(&mut self, e: syn::Error) {
        match &mut self.0 {
            Some(all) => all.combine(e),
            None => self.0 = Some(e),
        }
    }
}

/// Validates the declaration.
pub fn validate(decl: ChainDecl) -> syn::Result<Chain> {
    let mut errors = Errors::default();
    let base = match decl.bases.as_slice() {
        [] => Base::Fixed,
        [first, rest @ ..] => {
            for extra in rest {
                errors.push(extra.keyword.span(), "duplicate `base`: a chain has one base condition");
            }
            let word = first.kind.to_string();
            match Base::KINDS.iter().find(|(_, k)| *k == word) {
                Some((base, _)) => *base,
                None => {
                    let expected: Vec<String> = Base::KINDS.iter().map(|(_, k)| format!("`{k}`")).collect();
                    errors.push(
                        first.kind.span(),
                        format!("unknown base kind `{word}`; expected {}", expected.join(" or ")),
                    );
                    Base::Fixed
                }
            }
        }
    };
    if decl.links.is_empty() {
        errors.push(
            decl.name.span(),
            "a chain needs at least one `link(E = ..., rho = ..., A = ..., l = ...)`",
        );
    }
    let links: Vec<Link> = decl.links.iter().map(|l| validate_link(l, &mut errors)).collect();
    let mut seen: Vec<String> = Vec::new();
    for link in &decl.links {
        if let Some(name) = &link.name {
            let upper = constant_name(name);
            if syn::parse_str::<Ident>(&upper).is_err() {
                errors.push(
                    name.span(),
                    format!("link name `{name}` does not give a constant name (`{upper}`)"),
                );
            } else if seen.contains(&upper) {
                errors.push(name.span(), format!("duplicate link name `{name}`"));
            } else if RESERVED.contains(&upper.as_str()) {
                errors.push(name.span(), format!("link name `{name}` would shadow the generated `{upper}`"));
            }
            seen.push(upper);
        }
    }
    match errors.0 {
        Some(e) => Err(e),
        None => Ok(Chain { attrs: decl.attrs, vis: decl.vis, name: decl.name, base, links }),
    }
}

fn validate_link(decl: &LinkDecl, errors: &mut Errors) -> Link {
    let mut values: [Option<f64>; 5] = [None; 5];
    let mut given: [bool; 5] = [false; 5];
    let mut declared: [Option<Declared>; 5] = Default::default();
    for p in &decl.params {
        let key = p.key.to_string();
        let Some(slot) = KEYS.iter().position(|(_, aliases)| aliases.contains(&key.as_str())) else {
            let expected = KEYS.iter().map(|(k, _)| format!("`{k}`")).collect::<Vec<_>>().join(", ");
            let hint = suggestion(&key).map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default();
            errors.push(p.key.span(), format!("unknown parameter `{key}`; expected one of {expected}{hint}"));
            continue;
        };
        if given[slot] {
            let canonical = KEYS[slot].0;
            let alias = if key == canonical { String::new() } else { format!(" (written `{key}`)") };
            errors.push(p.key.span(), format!("duplicate parameter `{canonical}`{alias}"));
            continue;
        }
        given[slot] = true;
        declared[slot] = Some(Declared::of(&p.value));
        match evaluate(&p.value) {
            Ok(v) => {
                let canonical = KEYS[slot].0;
                let in_range =
                    if canonical == "eta" { v.is_finite() && v >= 0.0 } else { v.is_finite() && v > 0.0 };
                if in_range {
                    values[slot] = Some(v);
                } else if canonical == "eta" {
                    errors.push_spanned(&p.value, format!("`eta` must be finite and >= 0, found {v}"));
                } else {
                    errors.push_spanned(&p.value, format!("`{canonical}` must be finite and > 0, found {v}"));
                }
            }
            Err(e) => errors.add(e),
        }
    }
    let missing: Vec<&str> = (0..4).filter(|&i| !given[i]).map(|i| KEYS[i].0).collect();
    if !missing.is_empty() {
        let list = missing.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", ");
        let noun = if missing.len() == 1 { "parameter" } else { "parameters" };
        errors.push(decl.paren, format!("missing {noun} {list} in `link(...)`"));
    }
    Link {
        name: decl.name.clone(),
        e: values[0].unwrap_or(1.0),
        rho: values[1].unwrap_or(1.0),
        a: values[2].unwrap_or(1.0),
        l: values[3].unwrap_or(1.0),
        eta: values[4].unwrap_or(0.0),
        declared,
        paren: decl.paren,
    }
}

/// The position of a parameter in [`KEYS`] and [`Link::declared`].
fn slot(p: Param) -> usize {
    match p {
        Param::E => 0,
        Param::Rho => 1,
        Param::A => 2,
        Param::L => 3,
        Param::Eta => 4,
    }
}

/// The error for a derived constant that is not finite in `f64`: one message on each declared
/// parameter it is made of, naming them all.
pub fn non_finite_error(chain: &Chain, what: &str, params: &[(usize, Param)]) -> syn::Error {
    let names: Vec<String> = params
        .iter()
        .map(|&(i, p)| {
            let link = &chain.links[i - 1];
            let value = [link.e, link.rho, link.a, link.l, link.eta][slot(p)];
            format!("`{}` = {value:e} of link {i}", KEYS[slot(p)].0)
        })
        .collect();
    let message = format!(
        "{what} is not representable in f64 for these parameters ({}): their magnitudes overflow or underflow; rescale the units",
        names.join(", ")
    );
    let mut errors = Errors::default();
    for &(i, p) in params {
        let link = &chain.links[i - 1];
        match &link.declared[slot(p)] {
            Some(declared) => errors.push_spanned(&declared.expr, &message),
            None => errors.push(link.paren, &message),
        }
    }
    errors.0.unwrap_or_else(|| syn::Error::new(chain.name.span(), message))
}

/// The index constant a link name becomes: `upper` -> `UPPER` (raw identifiers unraw'd).
pub fn constant_name(name: &Ident) -> String {
    syn::ext::IdentExt::unraw(name).to_string().to_uppercase()
}

/// The closest known key by edit distance, when it is close.
fn suggestion(key: &str) -> Option<&'static str> {
    KEYS.iter()
        .flat_map(|(k, aliases)| aliases.iter().map(move |a| (*k, *a)))
        .map(|(k, a)| (k, edit_distance(key, a)))
        .filter(|&(_, d)| d <= 2)
        .min_by_key(|&(_, d)| d)
        .map(|(k, _)| k)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_find_near_misses_only() {
        assert_eq!(suggestion("rh"), Some("rho"));
        assert_eq!(suggestion("e"), Some("E"));
        assert_eq!(suggestion("length"), None);
        assert_eq!(suggestion("et"), Some("eta"));
    }
}
