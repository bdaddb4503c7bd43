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
    /// The parameters' values.
    pub params: Parameters<f64>,
    /// Each parameter as declared (`None` when not given: only those with a default).
    pub declared: Parameters<Option<Declared>>,
    /// The span of the link's parameter list.
    pub paren: Span,
}

/// One value per link parameter, each a named field: the validated values ([`Link::params`]),
/// the declared expressions ([`Link::declared`]). A new parameter is a field here, a [`Param`]
/// variant and its [`Param::spec`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Parameters<V> {
    /// Young's modulus `E`, Pa.
    pub e: V,
    /// Density `rho`, kg/m^3.
    pub rho: V,
    /// Cross-section's area `A`, m^2.
    pub a: V,
    /// Length `l`, m.
    pub l: V,
    /// Loss factor `eta`.
    pub eta: V,
}

impl<V> Parameters<V> {
    /// The value of `p`.
    pub fn get(&self, p: Param) -> &V {
        match p {
            Param::E => &self.e,
            Param::Rho => &self.rho,
            Param::A => &self.a,
            Param::L => &self.l,
            Param::Eta => &self.eta,
        }
    }

    fn get_mut(&mut self, p: Param) -> &mut V {
        match p {
            Param::E => &mut self.e,
            Param::Rho => &mut self.rho,
            Param::A => &mut self.a,
            Param::L => &mut self.l,
            Param::Eta => &mut self.eta,
        }
    }
}

/// What the language knows of a link parameter.
pub struct ParamSpec {
    /// The canonical key, then the accepted aliases.
    pub keys: &'static [&'static str],
    /// The unit, in ASCII (`kg/m^3`; empty for a ratio) and as displayed (`kg/m³`).
    pub unit: (&'static str, &'static str),
    /// The value of a parameter that may be left out (`None`: it must be given).
    pub default: Option<f64>,
    /// Whether 0 is in range (otherwise the value must be `> 0`; always finite).
    pub zero_allowed: bool,
}

impl Param {
    /// Every parameter, in the order of the reports' lists and tables.
    pub const ALL: [Param; 5] = [Param::E, Param::Rho, Param::A, Param::L, Param::Eta];

    /// Its keys, unit, default and range.
    pub fn spec(self) -> ParamSpec {
        let (keys, unit, default, zero_allowed): (&[&str], _, _, _) = match self {
            Param::E => (&["E"], ("Pa", "Pa"), None, false),
            Param::Rho => (&["rho", "ρ"], ("kg/m^3", "kg/m³"), None, false),
            Param::A => (&["A"], ("m^2", "m²"), None, false),
            Param::L => (&["l"], ("m", "m"), None, false),
            Param::Eta => (&["eta", "η"], ("", ""), Some(0.0), true),
        };
        ParamSpec { keys, unit, default, zero_allowed }
    }

    /// The canonical key (`rho` for `ρ`).
    pub fn key(self) -> &'static str {
        self.spec().keys[0]
    }

    /// The parameter a key names, canonical or an alias.
    fn of_key(key: &str) -> Option<Param> {
        Param::ALL.into_iter().find(|p| p.spec().keys.contains(&key))
    }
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
    let mut values: Parameters<Option<f64>> = Parameters::default();
    let mut declared: Parameters<Option<Declared>> = Parameters::default();
    for p in &decl.params {
        let key = p.key.to_string();
        let Some(param) = Param::of_key(&key) else {
            let expected = Param::ALL.map(|p| format!("`{}`", p.key())).join(", ");
            let hint = suggestion(&key).map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default();
            errors.push(p.key.span(), format!("unknown parameter `{key}`; expected one of {expected}{hint}"));
            continue;
        };
        let canonical = param.key();
        if declared.get(param).is_some() {
            let alias = if key == canonical { String::new() } else { format!(" (written `{key}`)") };
            errors.push(p.key.span(), format!("duplicate parameter `{canonical}`{alias}"));
            continue;
        }
        *declared.get_mut(param) = Some(Declared::of(&p.value));
        match evaluate(&p.value) {
            Ok(v) => {
                let spec = param.spec();
                if v.is_finite() && (v > 0.0 || (spec.zero_allowed && v == 0.0)) {
                    *values.get_mut(param) = Some(v);
                } else {
                    let range = if spec.zero_allowed { ">= 0" } else { "> 0" };
                    errors.push_spanned(
                        &p.value,
                        format!("`{canonical}` must be finite and {range}, found {v}"),
                    );
                }
            }
            Err(e) => errors.add(e),
        }
    }
    let missing: Vec<String> = Param::ALL
        .into_iter()
        .filter(|&p| p.spec().default.is_none() && declared.get(p).is_none())
        .map(|p| format!("`{}`", p.key()))
        .collect();
    if !missing.is_empty() {
        let noun = if missing.len() == 1 { "parameter" } else { "parameters" };
        errors.push(decl.paren, format!("missing {noun} {} in `link(...)`", missing.join(", ")));
    }
    // A value left out, or refused (with its error above), is the default or 1: what the derivation
    // runs on while the build fails on its errors.
    let mut params = Parameters::default();
    for p in Param::ALL {
        *params.get_mut(p) = values.get(p).or(p.spec().default).unwrap_or(1.0);
    }
    Link { name: decl.name.clone(), params, declared, paren: decl.paren }
}

/// The error for a derived constant that is not finite in `f64`: one message on each declared
/// parameter it is made of, naming them all.
pub fn non_finite_error(chain: &Chain, what: &str, params: &[(usize, Param)]) -> syn::Error {
    let names: Vec<String> = params
        .iter()
        .map(|&(i, p)| {
            let link = &chain.links[i - 1];
            format!("`{}` = {:e} of link {i}", p.key(), link.params.get(p))
        })
        .collect();
    let message = format!(
        "{what} is not representable in f64 for these parameters ({}): their magnitudes overflow or underflow; rescale the units",
        names.join(", ")
    );
    let mut errors = Errors::default();
    for &(i, p) in params {
        let link = &chain.links[i - 1];
        match link.declared.get(p) {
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
    Param::ALL
        .into_iter()
        .flat_map(|p| p.spec().keys.iter().map(move |a| (p.key(), *a)))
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
