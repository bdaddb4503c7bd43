//! The engine behind `transflex::chain!`: parse the declaration, validate it, derive its
//! equations symbolically, emit the solvers.
//!
//! ```text
//! tokens --parse--> ast::ChainDecl --validate--> model::Chain --derive--> derive::Derivation --emit--> tokens
//! ```
//!
//! It is an ordinary library so that every step is unit-testable and usable outside a macro.

pub mod ast;
mod consteval;
pub mod coupled;
pub mod derive;
pub mod derived;
pub mod emit;
pub mod model;
mod parse;
pub mod report;
pub mod symbolic;
pub mod symbols;

use proc_macro2::{Span, TokenStream};

/// Runs the pipeline on the body of a `chain!` invocation.
pub fn expand(input: TokenStream) -> TokenStream {
    let tokens = run(input);
    // Every expression of the derivation is dropped by now.
    symbolic::release_dead_nodes();
    tokens
}

fn run(input: TokenStream) -> TokenStream {
    let decl: ast::ChainDecl = match syn::parse2(input) {
        Ok(d) => d,
        Err(e) => return e.to_compile_error(),
    };
    let (name, vis) = (decl.name.clone(), decl.vis.clone());
    let chain = match model::validate(decl) {
        Ok(c) => c,
        Err(e) => return emit::fallback(&name, &vis, e),
    };
    let emitted =
        derive::derive(&chain).map_err(emit::EmitError::Internal).and_then(|d| emit::emit(&chain, &d));
    match emitted {
        Ok(tokens) => tokens,
        Err(emit::EmitError::NonFinite { what, params }) => {
            emit::fallback(&name, &vis, model::non_finite_error(&chain, &what, &params))
        }
        Err(emit::EmitError::Internal(msg)) => {
            let e = syn::Error::new(Span::call_site(), format!("transflex internal derivation error: {msg}"));
            emit::fallback(&name, &vis, e)
        }
    }
}

/// Parses, validates and derives a declaration given as source text (for tests and tools).
pub fn derive_source(src: &str) -> syn::Result<(model::Chain, derive::Derivation)> {
    let decl: ast::ChainDecl = syn::parse_str(src)?;
    let chain = model::validate(decl)?;
    let d = derive::derive(&chain).map_err(|m| syn::Error::new(Span::call_site(), m))?;
    Ok((chain, d))
}
