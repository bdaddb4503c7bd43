//! The `chain!` procedural macro of transflex; the work is done by `transflex-codegen`.

use proc_macro::TokenStream;

/// Declares a planar chain of elastic links and generates its derived equations and solvers.
/// See the `transflex` crate for the DSL.
#[proc_macro]
pub fn chain(input: TokenStream) -> TokenStream {
    transflex_codegen::expand(input.into()).into()
}
