//! Step 2: [`ChainDecl`] to a validated [`Chain`]: every parameter known, present once, finite and
//! in range. All mistakes are collected so that one build reports each of them.

use proc_macro2::Span;
use syn::{Attribute, Ident, Visibility};

use crate::ast::{BaseDecl, BodyDecl, ChainDecl, LinkDecl};
use crate::consteval::evaluate;
use crate::symbolic::{At, Expr, Param};
use crate::symbols::{Equation, equation, field, param};

/// How the chain's first link is held at the origin. Everything downstream (the derived boundary
/// functionals, and through them the runtime's counts, drift checks and trial functions) follows
/// from [`Base::condition`]: a new kind of base is a variant, its keyword and parameter in
/// [`Base::KINDS`], and its condition here.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Base {
    /// `u_1(0) = 0`.
    Fixed,
    /// `E_1 A_1 u_1'(0) = 0`: sliding along its rotating guide.
    Free,
    /// `E_1 A_1 u_1'(0) = k u_1(0)`: sliding along its rotating guide, held at the origin by an
    /// axial spring of stiffness `k`, N/m.
    Spring {
        /// `k`, N/m.
        stiffness: f64,
    },
}

/// A base kind's one parameter: its key and unit.
pub struct BaseParam {
    /// The key, `k`.
    pub key: &'static str,
    /// The unit, `N/m`.
    pub unit: &'static str,
}

impl Base {
    /// Every kind's keyword in the DSL and its parameter, if it takes one.
    pub const KINDS: [(&'static str, Option<BaseParam>); 3] =
        [("fixed", None), ("free", None), ("spring", Some(BaseParam { key: "k", unit: "N/m" }))];

    /// The kind of a keyword with its parameter's value (1 where it has none).
    fn of(keyword: &str, value: f64) -> Option<Base> {
        match keyword {
            "fixed" => Some(Base::Fixed),
            "free" => Some(Base::Free),
            "spring" => Some(Base::Spring { stiffness: value }),
            _ => None,
        }
    }

    /// The keyword of this kind.
    pub fn keyword(self) -> &'static str {
        match self {
            Base::Fixed => "fixed",
            Base::Free => "free",
            Base::Spring { .. } => "spring",
        }
    }

    /// The condition at the base `s = 0` of link `link` (from 1) held this way.
    pub fn condition(self, link: usize) -> Equation {
        let force = || param(Param::E, link) * param(Param::A, link) * field(link, 1, 0, At::Base);
        match self {
            Base::Fixed => equation(field(link, 0, 0, At::Base), Expr::zero()),
            Base::Free => equation(force(), Expr::zero()),
            Base::Spring { stiffness } => {
                equation(force(), Expr::num(stiffness) * field(link, 0, 0, At::Base))
            }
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
    /// Second moment of area `I` of bending in the chain's plane, m^4 (0: rigid in bending).
    pub i: V,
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
            Param::I => &self.i,
        }
    }

    fn get_mut(&mut self, p: Param) -> &mut V {
        match p {
            Param::E => &mut self.e,
            Param::Rho => &mut self.rho,
            Param::A => &mut self.a,
            Param::L => &mut self.l,
            Param::Eta => &mut self.eta,
            Param::I => &mut self.i,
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
    pub const ALL: [Param; 6] = [Param::E, Param::Rho, Param::A, Param::L, Param::Eta, Param::I];

    /// Its keys, unit, default and range.
    pub fn spec(self) -> ParamSpec {
        let (keys, unit, default, zero_allowed): (&[&str], _, _, _) = match self {
            Param::E => (&["E"], ("Pa", "Pa"), None, false),
            Param::Rho => (&["rho", "ρ"], ("kg/m^3", "kg/m³"), None, false),
            Param::A => (&["A"], ("m^2", "m²"), None, false),
            Param::L => (&["l"], ("m", "m"), None, false),
            Param::Eta => (&["eta", "η"], ("", ""), Some(0.0), true),
            // Left out (or 0), the link is rigid in bending.
            Param::I => (&["I"], ("m^4", "m⁴"), Some(0.0), true),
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
    /// The base's parameter as declared (a spring's `k`).
    pub base_declared: Option<Declared>,
    /// The links, base to tip.
    pub links: Vec<Link>,
    /// The body at the tip of the last link, where one is declared.
    pub payload: Option<Body>,
    /// The hubs, each at the joint between links `j` and `j + 1` (`j` from 1: the tip of link
    /// `j`), in order.
    pub hubs: Vec<(usize, Body)>,
}

impl Chain {
    /// The hub at the tip of link `j` (from 1), where one is declared.
    pub fn hub(&self, j: usize) -> Option<&Body> {
        self.hubs.iter().find(|(k, _)| *k == j).map(|(_, b)| b)
    }
}

/// A validated `payload(m = ..., J = ...)` or `hub(m = ..., J = ...)`: a rigid body's mass and
/// rotary inertia about its centre. A payload's are the values the chain value starts with (the
/// derivation keeps them as the symbols `m_p`, `J_p`, set at run time); a hub's are constants.
pub struct Body {
    /// `m`, kg.
    pub mass: f64,
    /// `J`, kg m^2.
    pub inertia: f64,
    /// `m` and `J` as declared.
    pub declared: [Option<Declared>; 2],
}

impl Body {
    /// The keys (canonical first, then the aliases) and ASCII units of `m` and `J`.
    pub const KEYS: [(&'static [&'static str], &'static str); 2] =
        [(&["m", "mass"], "kg"), (&["J", "inertia"], "kg m^2")];
}

/// The softest base spring, as `k l / (E A)` of the first link: below it the spring's own mode,
/// whose frequency is `sqrt(k l / E A) / pi` of the link's spectral scale `pi c / l`, falls within
/// the resolution the spectra take as non-oscillatory in single precision (a frequency squared
/// below `1e-5` of the scale's, `NEUTRAL_EIGENVALUE`): the solvers could not tell it from a free
/// base's drift.
const SOFTEST_SPRING: f64 = 1e-3;

/// The heaviest payload, and hub, in units of the link it sits at the tip of (mass against
/// `rho A l`, rotary inertia against `rho A l^3`): the runtime's `Real::HEAVIEST_BODY` of f64,
/// and of f32 for a hub (a constant of the chain in both scalars).
const HEAVIEST_PAYLOAD: f64 = 1e6;
const HEAVIEST_HUB: f64 = 1e2;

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
    let (base, base_declared) = match decl.bases.as_slice() {
        [] => (Base::Fixed, None),
        [first, rest @ ..] => {
            for extra in rest {
                errors.push(extra.keyword.span(), "duplicate `base`: a chain has one base condition");
            }
            validate_base(first, &mut errors)
        }
    };
    if decl.links.is_empty() {
        errors.push(
            decl.name.span(),
            "a chain needs at least one `link(E = ..., rho = ..., A = ..., l = ...)`",
        );
    }
    let links: Vec<Link> = decl.links.iter().map(|l| validate_link(l, &mut errors)).collect();
    let payload = match decl.payloads.as_slice() {
        [] => None,
        [(before, first), rest @ ..] => {
            for (_, extra) in rest {
                errors.push(
                    extra.keyword.span(),
                    "duplicate `payload`: a chain carries one, at the tip of its last link",
                );
            }
            if *before < links.len() {
                errors.push(
                    first.keyword.span(),
                    "declare `payload(...)` after the last link: it sits at the last link's tip (a body at a joint \
                     between two links is a `hub(...)`)",
                );
            }
            validate_body(first, links.last(), &mut errors)
        }
    };
    let mut hubs: Vec<(usize, Body)> = Vec::new();
    for (before, decl) in &decl.hubs {
        let joint = *before;
        if joint == 0 || joint >= links.len() {
            errors.push(
                decl.keyword.span(),
                "a hub sits at a joint between two links: declare it between their `link(...)` items \
                 (the body at the last link's tip is its `payload(...)`)",
            );
            validate_body(decl, None, &mut errors);
        } else if hubs.iter().any(|(j, _)| *j == joint) {
            errors.push(
                decl.keyword.span(),
                format!("duplicate `hub` at the joint between links {joint} and {}", joint + 1),
            );
        } else if let Some(body) = validate_body(decl, links.get(joint - 1), &mut errors) {
            hubs.push((joint, body));
        }
    }
    // The bending of a link is modelled clamped at its base (its joint, or a fixed base).
    if let (Some(first), false) = (links.first(), base == Base::Fixed)
        && let Some(declared) = first.declared.i.as_ref().filter(|_| first.params.i > 0.0)
    {
        errors.push_spanned(
            &declared.expr,
            format!(
                "a bending first link (`I` > 0) needs `base: fixed`: the bending of a link on a `{}` base is not modelled yet",
                base.keyword()
            ),
        );
    }
    if let (Base::Spring { stiffness }, Some(declared), Some(first)) = (base, &base_declared, links.first()) {
        let softness = stiffness * first.params.l / (first.params.e * first.params.a);
        if softness < SOFTEST_SPRING {
            errors.push_spanned(
                &declared.expr,
                format!(
                    "a base spring this soft (k l / E A = {softness:.1e} for link 1, below {SOFTEST_SPRING:e}) is a free \
                     base to the solvers' resolution (its own frequency, sqrt(k l / E A) / pi of the \
                     link's lowest, counts as a drift): declare `base: free`"
                ),
            );
        }
    }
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
        None => Ok(Chain {
            attrs: decl.attrs,
            vis: decl.vis,
            name: decl.name,
            base,
            base_declared,
            links,
            payload,
            hubs,
        }),
    }
}

/// The base kind and its parameter: a kind that takes one needs it, finite and > 0; one that
/// takes none refuses a list.
fn validate_base(decl: &BaseDecl, errors: &mut Errors) -> (Base, Option<Declared>) {
    let word = decl.kind.to_string();
    let Some((_, param)) = Base::KINDS.iter().find(|(k, _)| *k == word) else {
        let expected: Vec<String> = Base::KINDS
            .iter()
            .map(|(k, p)| match p {
                Some(p) => format!("`{k}({} = ...)`", p.key),
                None => format!("`{k}`"),
            })
            .collect();
        errors
            .push(decl.kind.span(), format!("unknown base kind `{word}`; expected {}", expected.join(", ")));
        return (Base::Fixed, None);
    };
    let mut value = None;
    let mut declared = None;
    match (param, &decl.params) {
        (None, None) => {}
        (None, Some((_, span))) => errors.push(*span, format!("base `{word}` takes no parameters")),
        (Some(p), None) => {
            errors.push(decl.kind.span(), format!("base `{word}` needs `{word}({} = ...)`, N/m", p.key))
        }
        (Some(p), Some((params, span))) => {
            for given in params {
                if given.key != p.key {
                    errors.push(
                        given.key.span(),
                        format!("unknown parameter `{}` of base `{word}`; expected `{}`", given.key, p.key),
                    );
                } else if declared.is_some() {
                    errors.push(given.key.span(), format!("duplicate parameter `{}`", p.key));
                } else {
                    declared = Some(Declared::of(&given.value));
                    match evaluate(&given.value) {
                        Ok(v) if v.is_normal() && v > 0.0 => value = Some(v),
                        Ok(v) if v > 0.0 && v.is_finite() => errors.push_spanned(
                            &given.value,
                            format!("`{}` = {v:e} is below f64's normal range; rescale the units", p.key),
                        ),
                        Ok(v) => errors.push_spanned(
                            &given.value,
                            format!("`{}` must be finite and > 0, found {v}", p.key),
                        ),
                        Err(e) => errors.add(e),
                    }
                }
            }
            if declared.is_none() {
                errors.push(*span, format!("missing parameter `{}` in `{word}(...)`", p.key));
            }
        }
    }
    // A value refused above leaves the base's declaration out (its error is reported).
    let declared = declared.filter(|_| value.is_some());
    (Base::of(&word, value.unwrap_or(1.0)).unwrap_or(Base::Fixed), declared)
}

/// A payload's or hub's mass and inertia, each finite and `>= 0` (0 where left out, not both),
/// and each of a size the link it sits at the tip of (`beside`) can be measured against in `f64`
/// (`m / (rho A l)` and `J / (rho A l^3)`: the solvers form them).
fn validate_body(decl: &BodyDecl, beside: Option<&Link>, errors: &mut Errors) -> Option<Body> {
    let item = decl.keyword.to_string();
    let mut values = [None, None];
    let mut declared: [Option<Declared>; 2] = [None, None];
    let mut valid = true;
    for p in &decl.params {
        let key = p.key.to_string();
        let Some(k) = Body::KEYS.iter().position(|(keys, _)| keys.contains(&key.as_str())) else {
            let all: Vec<&str> = Body::KEYS.iter().flat_map(|(keys, _)| keys.iter().copied()).collect();
            let hint = all
                .iter()
                .map(|a| (*a, edit_distance(&key, a)))
                .filter(|&(_, d)| d <= 2)
                .min_by_key(|&(_, d)| d)
                .map(|(a, _)| {
                    let canonical =
                        Body::KEYS.iter().find(|(keys, _)| keys.contains(&a)).map_or(a, |(k, _)| k[0]);
                    format!(" (did you mean `{canonical}`?)")
                })
                .unwrap_or_default();
            errors.push(
                p.key.span(),
                format!("unknown parameter `{key}` of `{item}`; expected `m` (kg) or `J` (kg m²){hint}"),
            );
            valid = false;
            continue;
        };
        let canonical = Body::KEYS[k].0[0];
        if declared[k].is_some() {
            let alias = if key == canonical { String::new() } else { format!(" (written `{key}`)") };
            errors.push(p.key.span(), format!("duplicate parameter `{canonical}`{alias}"));
            valid = false;
            continue;
        }
        declared[k] = Some(Declared::of(&p.value));
        match evaluate(&p.value) {
            Ok(v) if v == 0.0 || (v.is_normal() && v > 0.0) => values[k] = Some(v),
            Ok(v) if v > 0.0 && v.is_finite() => {
                errors.push_spanned(
                    &p.value,
                    format!("`{canonical}` = {v:e} is below f64's normal range; rescale the units"),
                );
                valid = false;
            }
            Ok(v) => {
                errors.push_spanned(&p.value, format!("`{canonical}` must be finite and >= 0, found {v}"));
                valid = false;
            }
            Err(e) => {
                errors.add(e);
                valid = false;
            }
        }
    }
    if decl.params.is_empty() {
        let hint = if item == "payload" { ": `payload(m = 0.0)` for one set at run time only" } else { "" };
        errors.push(decl.paren, format!("a {item} needs `m = ...` (kg) or `J = ...` (kg m²), or both{hint}"));
        return None;
    }
    let [mass, inertia] = values.map(|v| v.unwrap_or(0.0));
    // A payload is the chain value's, checked in the scalar it is solved in (f32's limit is 100):
    // declared, it takes f64's. A hub is a constant of both.
    let (heaviest, scalars) = if item == "payload" {
        (HEAVIEST_PAYLOAD, " (f64's limit; f32 refuses one above 100 times at run time)")
    } else {
        (HEAVIEST_HUB, " in f32 (the limit of both scalars for a constant of the chain)")
    };
    if let Some(link) = beside {
        let link_mass = link.params.rho * link.params.a * link.params.l;
        for (k, (ratio, of)) in
            [(mass / link_mass, "ρ A l"), (inertia / (link_mass * link.params.l * link.params.l), "ρ A l³")]
                .into_iter()
                .enumerate()
        {
            let Some(d) = &declared[k] else { continue };
            let key = Body::KEYS[k].0[0];
            if !(ratio == 0.0 || ratio.is_normal()) {
                errors.push_spanned(
                    &d.expr,
                    format!(
                        "`{key}` / ({of}) of its link ({ratio:e}) is not representable in f64: their magnitudes overflow or underflow; rescale the units"
                    ),
                );
                valid = false;
            } else if ratio > heaviest {
                errors.push_spanned(
                    &d.expr,
                    format!(
                        "a {item} this heavy (`{key}` = {ratio:.1e} times its link's {of}, above {heaviest:e}) puts the chain's lowest \
                         mode within the spectra's resolution of zero{scalars}"
                    ),
                );
                valid = false;
            }
        }
    }
    valid.then_some(Body { mass, inertia, declared })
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
