//! The macro never panics on input: every truncation and every single-token deletion or
//! duplication of a valid declaration expands to code or to a compile error, without panicking.

use std::str::FromStr;

use proc_macro2::{TokenStream, TokenTree};

const DECLARATION: &str = "/// Doc.
    pub struct Arm {
        base: free,
        link upper(E = 70e9, rho = 2700.0, A = 2.0 * 1e-4, l = core::f64::consts::PI / 4.0, eta = 0.01),
        link(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.3),
    }";

/// The token trees of `s`, flattened depth-first with their groups' delimiters as text.
fn pieces(ts: TokenStream, out: &mut Vec<String>) {
    for tt in ts {
        match tt {
            TokenTree::Group(g) => {
                let (open, close) = match g.delimiter() {
                    proc_macro2::Delimiter::Parenthesis => ("(", ")"),
                    proc_macro2::Delimiter::Brace => ("{", "}"),
                    proc_macro2::Delimiter::Bracket => ("[", "]"),
                    proc_macro2::Delimiter::None => ("", ""),
                };
                out.push(open.to_string());
                pieces(g.stream(), out);
                out.push(close.to_string());
            }
            other => out.push(other.to_string()),
        }
    }
}

fn expands_without_panic(src: &str) -> bool {
    let Ok(tokens) = TokenStream::from_str(src) else { return true }; // not even tokens: rustc rejects it first
    std::panic::catch_unwind(|| transflex_codegen::expand(tokens)).is_ok()
}

#[test]
fn mangled_declarations_never_panic() {
    let mut words = Vec::new();
    pieces(TokenStream::from_str(DECLARATION).unwrap(), &mut words);
    assert!(expands_without_panic(DECLARATION));
    let mut tried = 0;
    for cut in 0..=words.len() {
        assert!(
            expands_without_panic(&words[..cut].join(" ")),
            "truncated at {cut}: {}",
            words[..cut].join(" ")
        );
        tried += 1;
    }
    for i in 0..words.len() {
        let mut dropped = words.clone();
        dropped.remove(i);
        assert!(expands_without_panic(&dropped.join(" ")), "without token {i}: {}", dropped.join(" "));
        let mut doubled = words.clone();
        doubled.insert(i, words[i].clone());
        assert!(expands_without_panic(&doubled.join(" ")), "token {i} doubled: {}", doubled.join(" "));
        tried += 2;
    }
    assert!(tried > 150, "{tried}");
}
