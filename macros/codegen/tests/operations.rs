//! The cost of the generated code per chain size: the arithmetic operations and the `sin`/`cos`
//! evaluations of the functions that compute a pose's coefficients, counted in the emitted
//! tokens and held to the counts recorded when this check was written. A derivation that leaves
//! more terms, or a common-subexpression elimination that shares less, fails here before it
//! shows in a benchmark.

use std::str::FromStr;

use proc_macro2::{Delimiter, TokenStream, TokenTree};

#[path = "support/sized_chain.rs"]
mod sized_chain;
use sized_chain::chain;

/// Operations and trigonometric calls of one generated function body.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Cost {
    /// `+`, `-` (binary or negation, not the sign of a literal), `*` and `/`.
    arithmetic: usize,
    /// Calls of `sin`, `cos` or `sin_cos` (one evaluation of both).
    trigonometric: usize,
}

impl std::ops::AddAssign for Cost {
    fn add_assign(&mut self, o: Cost) {
        self.arithmetic += o.arithmetic;
        self.trigonometric += o.trigonometric;
    }
}

fn count(body: TokenStream, cost: &mut Cost) {
    let tokens: Vec<TokenTree> = body.into_iter().collect();
    for (i, t) in tokens.iter().enumerate() {
        match t {
            TokenTree::Group(g) => count(g.stream(), cost),
            TokenTree::Punct(p) if matches!(p.as_char(), '+' | '*' | '/') => cost.arithmetic += 1,
            TokenTree::Punct(p) if p.as_char() == '-' => {
                // A literal is written `x` or, in the generic scalar, `__c(x)`.
                let literal = match tokens.get(i + 1) {
                    Some(TokenTree::Literal(_)) => true,
                    Some(TokenTree::Ident(id)) => id == "__c",
                    _ => false,
                };
                let unary = i == 0 || matches!(tokens[i - 1], TokenTree::Punct(_));
                if !(literal && unary) {
                    cost.arithmetic += 1;
                }
            }
            TokenTree::Ident(id) if matches!(id.to_string().as_str(), "sin" | "cos" | "sin_cos") => {
                cost.trigonometric += 1
            }
            _ => {}
        }
    }
}

fn mentions(tokens: &TokenStream, name: &str) -> bool {
    tokens.clone().into_iter().any(|t| match t {
        TokenTree::Ident(i) => i == name,
        TokenTree::Group(g) => mentions(&g.stream(), name),
        _ => false,
    })
}

/// Every `fn name<...>(__pose: ...) ... { body }` of the expansion, with its cost.
fn pose_functions(tokens: TokenStream, out: &mut Vec<(String, Cost)>) {
    let tokens: Vec<TokenTree> = tokens.into_iter().collect();
    let mut i = 0;
    while i < tokens.len() {
        // The parameter list: the first parenthesised group after the name (past any generics).
        let params = || {
            tokens[i + 2..].iter().find_map(|t| match t {
                TokenTree::Group(g) if g.delimiter() == Delimiter::Parenthesis => Some(g.stream()),
                _ => None,
            })
        };
        if let TokenTree::Ident(f) = &tokens[i]
            && f == "fn"
            && let Some(TokenTree::Ident(name)) = tokens.get(i + 1)
            && params().is_some_and(|p| mentions(&p, "__pose"))
        {
            let body = tokens[i + 3..].iter().find_map(|t| match t {
                TokenTree::Group(g) if g.delimiter() == Delimiter::Brace => Some(g.stream()),
                _ => None,
            });
            let mut cost = Cost::default();
            count(body.unwrap_or_default(), &mut cost);
            out.push((name.to_string(), cost));
        } else if let TokenTree::Group(g) = &tokens[i] {
            pose_functions(g.stream(), out);
        }
        i += 1;
    }
}

fn cost_of(n: usize) -> (Cost, Vec<(String, Cost)>) {
    let out = transflex_codegen::expand(TokenStream::from_str(&chain(n)).unwrap());
    assert!(!out.to_string().contains("compile_error"), "{n} links: {out}");
    let mut functions = Vec::new();
    pose_functions(out, &mut functions);
    // A layout this check does not recognise must fail it, not pass it with nothing counted.
    let names: Vec<&str> = functions.iter().map(|(name, _)| name.as_str()).collect();
    for wanted in ["coefficients", "wave_number_sq"] {
        assert!(
            names.contains(&wanted),
            "{n} links: no function {wanted} taking the pose found in {names:?}"
        );
    }
    // Per function name, summed over the links.
    let mut by_name: Vec<(String, Cost)> = Vec::new();
    let mut total = Cost::default();
    for (name, cost) in functions {
        total += cost;
        match by_name.iter_mut().find(|(n, _)| *n == name) {
            Some((_, c)) => *c += cost,
            None => by_name.push((name, cost)),
        }
    }
    (total, by_name)
}

/// `(links, arithmetic operations, trigonometric calls)` of the f64 code as recorded (with each
/// link's `joint_rotation`, the acceleration of a turn about its joint, a few operations a link).
const RECORDED: &[(usize, usize, usize)] =
    &[(1, 14, 0), (2, 72, 2), (3, 197, 5), (4, 383, 9), (6, 942, 20), (8, 1757, 35), (12, 4187, 77)];

#[test]
fn the_generated_code_costs_no_more_than_recorded() {
    let mut failures = Vec::new();
    for &(n, arithmetic, trigonometric) in RECORDED {
        let (total, by_name) = cost_of(n);
        println!("{n:>2} links: {total:?} ({by_name:?})");
        if total.arithmetic > arithmetic || total.trigonometric > trigonometric {
            failures.push(format!(
                "{n} links: {} operations and {} sin/cos, recorded {arithmetic} and {trigonometric}",
                total.arithmetic, total.trigonometric
            ));
        }
    }
    assert!(failures.is_empty(), "the generated code got more expensive:\n{}", failures.join("\n"));
}
