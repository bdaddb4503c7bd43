//! Step 1: tokens to [`ChainDecl`].

use syn::parse::{Parse, ParseStream};
use syn::{Attribute, Ident, Token, Visibility, braced, parenthesized};

use crate::ast::{BaseDecl, BodyDecl, ChainDecl, LinkDecl, ParamDecl};

impl Parse for ChainDecl {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        if !input.peek(Token![struct]) {
            return Err(input.error("expected `struct Name { ... }`"));
        }
        input.parse::<Token![struct]>()?;
        let name: Ident = input.parse()?;
        let body;
        braced!(body in input);
        let mut bases = Vec::new();
        let mut links = Vec::new();
        let mut payloads = Vec::new();
        let mut hubs = Vec::new();
        while !body.is_empty() {
            let keyword: Ident = body.parse().map_err(|e| {
                syn::Error::new(
                    e.span(),
                    "expected `base: fixed`, `base: free`, `base: spring(k = ...)`, `link(...)`, `hub(...)` or `payload(...)`",
                )
            })?;
            match keyword.to_string().as_str() {
                "base" => {
                    if !body.peek(Token![:]) {
                        return Err(
                            body.error("expected `base: fixed`, `base: free` or `base: spring(k = ...)`")
                        );
                    }
                    body.parse::<Token![:]>()?;
                    let kind: Ident = body.parse().map_err(|e| {
                        syn::Error::new(
                            e.span(),
                            "expected `fixed`, `free` or `spring(k = ...)` after `base:`",
                        )
                    })?;
                    let params = if body.peek(syn::token::Paren) {
                        let content;
                        let paren = parenthesized!(content in body);
                        Some((parse_params(&content)?, paren.span.join()))
                    } else {
                        None
                    };
                    bases.push(BaseDecl { keyword, kind, params });
                }
                "link" => links.push(parse_link(keyword, &body)?),
                "payload" => payloads.push((links.len(), parse_body(keyword, &body)?)),
                "hub" => hubs.push((links.len(), parse_body(keyword, &body)?)),
                other => {
                    return Err(syn::Error::new(
                        keyword.span(),
                        format!(
                            "expected `base: ...`, `link(...)`, `hub(...)` or `payload(...)`, found `{other}`"
                        ),
                    ));
                }
            }
            if body.is_empty() {
                break;
            }
            if !body.peek(Token![,]) {
                return Err(body.error("expected `,` between chain items"));
            }
            body.parse::<Token![,]>()?;
        }
        if !input.is_empty() {
            return Err(input.error("unexpected tokens after the chain's `{ ... }`"));
        }
        Ok(ChainDecl { attrs, vis, name, bases, links, payloads, hubs })
    }
}

fn parse_link(keyword: Ident, input: ParseStream) -> syn::Result<LinkDecl> {
    let name = if input.peek(Ident) { Some(input.parse::<Ident>()?) } else { None };
    if !input.peek(syn::token::Paren) {
        return Err(input.error("expected `(E = ..., rho = ..., A = ..., l = ...)` after `link`"));
    }
    let content;
    let paren = parenthesized!(content in input);
    let params = parse_params(&content)?;
    Ok(LinkDecl { keyword, name, params, paren: paren.span.join() })
}

/// `(m = ..., J = ...)` after `payload` or `hub`.
fn parse_body(keyword: Ident, input: ParseStream) -> syn::Result<BodyDecl> {
    if !input.peek(syn::token::Paren) {
        return Err(input.error(format!("expected `(m = ..., J = ...)` after `{keyword}`")));
    }
    let content;
    let paren = parenthesized!(content in input);
    let params = parse_params(&content)?;
    Ok(BodyDecl { keyword, params, paren: paren.span.join() })
}

/// `key = value, ...` inside a parameter list.
fn parse_params(content: ParseStream) -> syn::Result<Vec<ParamDecl>> {
    let mut params = Vec::new();
    while !content.is_empty() {
        let key: Ident =
            content.parse().map_err(|e| syn::Error::new(e.span(), "expected a parameter `key = value`"))?;
        if !content.peek(Token![=]) {
            let found = if content.is_empty() { "end of list".to_string() } else { found(content) };
            return Err(content.error(format!("expected `{key} = <number>`, found {found}")));
        }
        content.parse::<Token![=]>()?;
        if content.is_empty() || content.peek(Token![,]) {
            return Err(content.error(format!("expected a value after `{key} =`")));
        }
        let value: syn::Expr = content.parse()?;
        params.push(ParamDecl { key, value });
        if content.is_empty() {
            break;
        }
        if !content.peek(Token![,]) {
            return Err(
                content.error(format!("expected `,` after the value of `{}`", params[params.len() - 1].key))
            );
        }
        content.parse::<Token![,]>()?;
    }
    Ok(params)
}

/// The next token, quoted, for "found ..." messages.
fn found(input: ParseStream) -> String {
    input.cursor().token_tree().map_or_else(|| "nothing".to_string(), |(tt, _)| format!("`{tt}`"))
}
