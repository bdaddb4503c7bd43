//! Reviewed snapshots of what `chain!` generates: the pretty-printed expansion and the derived
//! equations of the seed's fixed rod, free rod, two-link and three-link manipulators.

use proc_macro2::{Group, Literal, TokenStream, TokenTree};
use quote::quote;

/// Long string literals (the equations, repeated in the docs) shortened in the expansion
/// snapshot: they have snapshots of their own.
fn shorten_long_strings(tokens: TokenStream) -> TokenStream {
    tokens
        .into_iter()
        .map(|tt| match tt {
            TokenTree::Group(g) => {
                let mut inner = Group::new(g.delimiter(), shorten_long_strings(g.stream()));
                inner.set_span(g.span());
                TokenTree::Group(inner)
            }
            TokenTree::Literal(l) if l.to_string().len() > 300 => TokenTree::Literal(Literal::string(
                &format!("<{} characters: see the equations snapshot>", l.to_string().len()),
            )),
            other => other,
        })
        .collect()
}

fn expansion(input: TokenStream) -> String {
    let out = shorten_long_strings(transflex_codegen::expand(input));
    let file: syn::File = syn::parse2(out).expect("the expansion parses as a file");
    prettyplease::unparse(&file)
}

fn equations(input: TokenStream) -> String {
    let decl = input.to_string();
    let (chain, d) = transflex_codegen::derive_source(&decl).expect("derives");
    format!(
        "{}\n\n==== LaTeX ====\n{}",
        transflex_codegen::report::text(&chain, &d),
        transflex_codegen::report::latex_report(&chain, &d)
    )
}

fn fixed_rod() -> TokenStream {
    quote! {
        /// The seed's rod fixed at the origin.
        pub struct FixedRod {
            base: fixed,
            link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        }
    }
}

fn free_rod() -> TokenStream {
    quote! {
        /// The seed's rod free to slide along its guide.
        pub struct FreeRod {
            base: free,
            link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        }
    }
}

fn two_link() -> TokenStream {
    quote! {
        pub struct TwoLink {
            base: fixed,
            link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
            link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
        }
    }
}

fn three_link() -> TokenStream {
    quote! {
        pub struct ThreeLink {
            base: fixed,
            link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = 0.002),
            link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7),
            link hand(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.3),
        }
    }
}

#[test]
fn expansion_fixed_rod() {
    insta::assert_snapshot!(expansion(fixed_rod()));
}

#[test]
fn expansion_free_rod() {
    insta::assert_snapshot!(expansion(free_rod()));
}

#[test]
fn expansion_two_link() {
    insta::assert_snapshot!(expansion(two_link()));
}

#[test]
fn expansion_three_link() {
    insta::assert_snapshot!(expansion(three_link()));
}

#[test]
fn equations_fixed_rod() {
    insta::assert_snapshot!(equations(fixed_rod()));
}

#[test]
fn equations_free_rod() {
    insta::assert_snapshot!(equations(free_rod()));
}

#[test]
fn equations_two_link() {
    insta::assert_snapshot!(equations(two_link()));
}

#[test]
fn equations_three_link() {
    insta::assert_snapshot!(equations(three_link()));
}
