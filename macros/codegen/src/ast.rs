//! The declaration as written, with the spans of every token a diagnostic may point at.

use proc_macro2::Span;
use syn::{Attribute, Ident, Visibility};

/// `pub struct Name { base: fixed, link(...), ... }`.
pub struct ChainDecl {
    /// Outer attributes, doc comments among them; passed through to the struct.
    pub attrs: Vec<Attribute>,
    /// Visibility of the struct.
    pub vis: Visibility,
    /// The struct's name.
    pub name: Ident,
    /// Every `base: kind` item (validation rejects more than one).
    pub bases: Vec<BaseDecl>,
    /// The `link` items in order.
    pub links: Vec<LinkDecl>,
    /// Every `payload(...)` item, with the number of links declared before it (validation
    /// rejects more than one, and one before the last link).
    pub payloads: Vec<(usize, BodyDecl)>,
    /// Every `hub(...)` item, with the number of links declared before it (validation places
    /// each at the joint between two links).
    pub hubs: Vec<(usize, BodyDecl)>,
}

/// `payload(m = ..., J = ...)`, the body at the tip of the last link, or `hub(m = ..., J = ...)`,
/// the body at a joint.
pub struct BodyDecl {
    /// The `payload` or `hub` keyword.
    pub keyword: Ident,
    /// The parameters as written.
    pub params: Vec<ParamDecl>,
    /// The span of the parenthesised parameter list.
    pub paren: Span,
}

/// `base: fixed`, `base: spring(k = ...)`.
pub struct BaseDecl {
    /// The `base` keyword.
    pub keyword: Ident,
    /// The kind: `fixed`, `free` or `spring`.
    pub kind: Ident,
    /// The kind's parameters as written, and the span of their list (`None`: no list).
    pub params: Option<(Vec<ParamDecl>, Span)>,
}

/// `link name(key = value, ...)`.
pub struct LinkDecl {
    /// The `link` keyword.
    pub keyword: Ident,
    /// The optional link name.
    pub name: Option<Ident>,
    /// The parameters as written.
    pub params: Vec<ParamDecl>,
    /// The span of the parenthesised parameter list.
    pub paren: Span,
}

/// `key = value`.
pub struct ParamDecl {
    /// The key as written (`rho` and `ρ` both appear here).
    pub key: Ident,
    /// The value expression, evaluated at expansion time.
    pub value: syn::Expr,
}
