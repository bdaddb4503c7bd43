//! Step 4: the generated code. Each link becomes a hidden type implementing the runtime's `Rod`
//! trait, its coefficients being the derived expressions with the parameters substituted
//! (constants folded, shared subexpressions computed once); the chain's struct gets the solvers.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::coupled::{CoupledSystem, coupled_system, powers_of_iw};
use crate::derive::{Derivation, LinkDerivation, absolute_definition};
use crate::model::{Base, Chain, Link};
use crate::report;
use crate::symbolic::{Expr, Param, RustEmitter, Sym};

/// Substitutes the declared numbers for the parameters and the joint sums for the absolutes
/// (kept as sums: `Omega_3` is computed once as `omega_1 + omega_2 + omega_3`).
fn numeric(e: &Expr, links: &[Link]) -> Expr {
    e.substitute(&|s| match s {
        Sym::Param(p, i) => {
            let l = &links[i - 1];
            Some(Expr::num(match p {
                Param::E => l.e,
                Param::Rho => l.rho,
                Param::A => l.a,
                Param::L => l.l,
                Param::Eta => l.eta,
            }))
        }
        Sym::Absolute { link, order } => Some(absolute_definition(*link, *order)),
        _ => None,
    })
}

/// The bindings and values of `exprs` (one shared set of `let __tN`), reading the pose and `w^2`.
fn bodies(exprs: &[Expr], links: &[Link]) -> Result<(Vec<TokenStream>, Vec<TokenStream>), String> {
    let exprs: Vec<Expr> = exprs.iter().map(|e| numeric(e, links)).collect();
    let unknown = std::cell::RefCell::new(None);
    let leaf = |s: &Sym| -> TokenStream {
        match s {
            Sym::Joint { joint, order } if *order <= 2 => {
                let j = Literal::usize_unsuffixed(joint - 1);
                match order {
                    0 => quote! { __pose.angles[#j] },
                    1 => quote! { __pose.rates[#j] },
                    _ => quote! { __pose.accelerations[#j] },
                }
            }
            Sym::FreqSq => quote! { __w_sq },
            other => {
                *unknown.borrow_mut() = Some(format!("{other:?}"));
                quote! { 0.0 }
            }
        }
    };
    let out = RustEmitter::new(quote! { ::transflex::__private::float }, &leaf).emit(&exprs);
    match unknown.into_inner() {
        Some(s) => Err(format!("symbol {s} has no numeric value in generated code")),
        None => Ok(out),
    }
}

/// `{ let __t0 = ...; value }` for `e`.
fn body(e: &Expr, links: &[Link]) -> Result<TokenStream, String> {
    let (lets, values) = bodies(std::slice::from_ref(e), links)?;
    Ok(quote! { #(#lets)* #(#values)* })
}

fn number(e: &Expr, links: &[Link], what: &str) -> Result<Literal, String> {
    numeric(e, links).as_num().map(Literal::f64_unsuffixed).ok_or_else(|| format!("{what} is not a constant"))
}

fn link_impl(l: &LinkDerivation, chain: &Chain, ty: &syn::Ident) -> Result<TokenStream, String> {
    let n = Literal::usize_unsuffixed(chain.links.len());
    let link = &chain.links[l.index - 1];
    let length = Literal::f64_unsuffixed(link.l);
    let stiffness = Literal::f64_unsuffixed(link.e * link.a);
    let speed = Literal::f64_unsuffixed((link.e / link.rho).sqrt());
    let eta = Literal::f64_unsuffixed(link.eta);
    let base = match l.base {
        Base::Fixed => quote! { ::transflex::__private::Base::Fixed },
        Base::Free => quote! { ::transflex::__private::Base::Free },
    };
    let mut rows = Vec::new();
    for row in &l.functionals {
        let entries = row
            .iter()
            .map(|e| number(e, &chain.links, "a boundary functional"))
            .collect::<Result<Vec<_>, _>>()?;
        rows.push(quote! { [#(#entries),*] });
    }
    let load =
        l.tip_load.iter().map(|e| number(e, &chain.links, "the tip load")).collect::<Result<Vec<_>, _>>()?;
    let rate = body(&crate::derive::absolute(l.index, 1), &chain.links)?;
    let z = body(&l.wave_number_sq, &chain.links)?;
    let g = body(&l.static_load, &chain.links)?;
    let doc = format!(
        "Link {}: k² = {}, g = {}.",
        l.index,
        crate::symbolic::unicode(&l.wave_number_sq),
        crate::symbolic::unicode(&l.static_load)
    );
    Ok(quote! {
        #[doc = #doc]
        #[doc(hidden)]
        pub struct #ty;
        impl ::transflex::__private::Rod<#n> for #ty {
            const LENGTH: f64 = #length;
            const AXIAL_STIFFNESS: f64 = #stiffness;
            const WAVE_SPEED: f64 = #speed;
            const LOSS_FACTOR: f64 = #eta;
            const BASE: ::transflex::__private::Base = #base;
            const BOUNDARY: [[f64; 4]; 2] = [#(#rows),*];
            const TIP_LOAD: [f64; 2] = [#(#load),*];
            #[inline]
            fn absolute_rate(__pose: &::transflex::Pose<#n>) -> f64 { #rate }
            #[inline]
            fn wave_number_sq(__pose: &::transflex::Pose<#n>, __w_sq: f64) -> f64 { #z }
            #[inline]
            fn static_load(__pose: &::transflex::Pose<#n>) -> f64 { #g }
        }
    })
}

/// The chain's `Coupled` impl: the coupled system's coefficients as derived, each a polynomial in
/// `i w` whose real coefficients depend on the pose, all computed in one function with shared
/// subexpressions.
fn coupled_impl(
    chain: &Chain,
    sys: &CoupledSystem,
    links: &[syn::Ident],
    ty: &syn::Ident,
) -> Result<TokenStream, String> {
    let n = chain.links.len();
    let nl = Literal::usize_unsuffixed(n);
    // Every coefficient as the polynomial [c0, c1, c2] in (i w), in a fixed order.
    let mut roots = Vec::new();
    let polynomials: Vec<&Expr> = sys
        .base_load
        .iter()
        .chain(&sys.balance_integral)
        .chain(&sys.balance_tip)
        .flatten()
        .chain(&sys.wave_number)
        .collect();
    for e in &polynomials {
        roots.extend(powers_of_iw(e)?);
    }
    let polynomial_count = roots.len();
    let reals: Vec<&Expr> = sys
        .balance_own
        .iter()
        .chain(&sys.balance_load)
        .chain(&sys.tip_projection)
        .chain(&sys.static_uniform)
        .chain(&sys.static_linear)
        .chain(&sys.static_balance)
        .chain(sys.point_projection.iter().flatten())
        .collect();
    for e in &reals {
        let [c0, c1, c2] = powers_of_iw(e)?;
        if !c1.is_zero() || !c2.is_zero() {
            return Err(format!("coefficient {e:?} was expected to be independent of w"));
        }
        roots.push(c0);
    }
    let (lets, values) = bodies(&roots, &chain.links)?;
    let poly: Vec<TokenStream> = values[..polynomial_count].chunks(3).map(|c| quote! { [#(#c),*] }).collect();
    let real = &values[polynomial_count..];
    let square =
        |v: &[TokenStream]| -> Vec<TokenStream> { v.chunks(n).map(|row| quote! { [#(#row),*] }).collect() };
    let base_load = square(&poly[..n * n]);
    let balance_integral = square(&poly[n * n..2 * n * n]);
    let balance_tip = square(&poly[2 * n * n..3 * n * n]);
    let wave_number = &poly[3 * n * n..];
    let (own, rest) = real.split_at(n);
    let (load, rest) = rest.split_at(n);
    let (tip, rest) = rest.split_at(n);
    let (uniform, rest) = rest.split_at(n);
    let (linear, rest) = rest.split_at(n);
    let (static_balance, rest) = rest.split_at(n);
    let point = square(rest);
    let mut base = Vec::new();
    for f in &sys.base_functionals {
        let entries =
            f.iter().map(|e| number(e, &chain.links, "a base functional")).collect::<Result<Vec<_>, _>>()?;
        base.push(quote! { [#(#entries),*] });
    }
    let kind = match chain.base {
        Base::Fixed => quote! { ::transflex::__private::Base::Fixed },
        Base::Free => quote! { ::transflex::__private::Base::Free },
    };
    let rod = quote! { ::transflex::__private::Rod<#nl> };
    Ok(quote! {
        #[doc(hidden)]
        pub struct #ty;
        impl ::transflex::__private::Coupled<#nl> for #ty {
            const BASE: [[f64; 2]; #nl] = [#(#base),*];
            const LENGTH: [f64; #nl] = [#(<#links as #rod>::LENGTH),*];
            const LOSS_FACTOR: [f64; #nl] = [#(<#links as #rod>::LOSS_FACTOR),*];
            const BASE_KIND: ::transflex::__private::Base = #kind;
            #[inline]
            fn coefficients(__pose: &::transflex::Pose<#nl>) -> ::transflex::__private::Coefficients<#nl> {
                #(#lets)*
                ::transflex::__private::Coefficients {
                    wave_number: [#(#wave_number),*],
                    base_load: [#(#base_load),*],
                    balance_own: [#(#own),*],
                    balance_integral: [#(#balance_integral),*],
                    balance_tip: [#(#balance_tip),*],
                    balance_load: [#(#load),*],
                    tip_projection: [#(#tip),*],
                    static_uniform: [#(#uniform),*],
                    static_linear: [#(#linear),*],
                    static_balance: [#(#static_balance),*],
                    point_projection: [#(#point),*],
                }
            }
        }
    })
}

/// One `match link { 0 => f::<__Link0>(args), ... }` dispatch.
fn dispatch(types: &[syn::Ident], n: &Literal, solver: TokenStream, args: TokenStream) -> TokenStream {
    let arms = types.iter().enumerate().map(|(k, ty)| {
        let k = Literal::usize_unsuffixed(k);
        quote! { #k => ::transflex::__private::rod::#solver::<#n, #ty>(#args), }
    });
    quote! {
        match link {
            #(#arms)*
            _ => ::core::result::Result::Err(::transflex::Error::LinkOutOfRange { link, links: #n }),
        }
    }
}

/// The generated items.
pub fn emit(chain: &Chain, d: &Derivation) -> Result<TokenStream, String> {
    let n = Literal::usize_unsuffixed(chain.links.len());
    let name = &chain.name;
    let vis = &chain.vis;
    let attrs = &chain.attrs;
    let types: Vec<syn::Ident> =
        (0..chain.links.len()).map(|k| format_ident!("__{}Link{}", name, k)).collect();
    let impls =
        d.links.iter().zip(&types).map(|(l, ty)| link_impl(l, chain, ty)).collect::<Result<Vec<_>, _>>()?;
    let chain_ty = format_ident!("__{}Chain", name);
    let unknowns = Literal::usize_unsuffixed(3 * chain.links.len());
    let coupled = coupled_impl(chain, &coupled_system(d)?, &types, &chain_ty)?;
    let text = report::text(chain, d);
    let tex = report::latex_report(chain, d);
    let struct_doc = format!("\n\n{}", report::html(chain, d));
    let link_consts = chain.links.iter().enumerate().filter_map(|(k, l)| {
        l.name.as_ref().map(|id| {
            // Validated to be an identifier by `model::validate`.
            let c = syn::Ident::new(&crate::model::constant_name(id), id.span());
            let doc = format!("Index of link `{id}` (link {} from the base).", k + 1);
            let k = Literal::usize_unsuffixed(k);
            quote! { #[doc = #doc] pub const #c: usize = #k; }
        })
    });
    let pose = quote! { &::transflex::Pose<#n> };
    let result = |t: TokenStream| quote! { ::core::result::Result<#t, ::transflex::Error> };
    let r_complex = result(quote! { ::transflex::Complex<f64> });
    let r_f64 = result(quote! { f64 });
    let r_usize = result(quote! { usize });
    let r_steady = result(quote! { ::transflex::SteadyState });
    let r_chain_steady = result(quote! { ::transflex::ChainSteadyState<#n> });
    let d_receptance = dispatch(&types, &n, quote! { receptance }, quote! { pose, w });
    let d_point = dispatch(&types, &n, quote! { point_receptance }, quote! { pose, w, s });
    let d_freq = dispatch(&types, &n, quote! { natural_frequencies }, quote! { pose, out });
    let d_mode = dispatch(&types, &n, quote! { mode_shape }, quote! { pose, mode, s });
    let d_growth = dispatch(&types, &n, quote! { growth_rates }, quote! { pose, out });
    let d_steady = dispatch(&types, &n, quote! { steady_state }, quote! { pose });
    // A single link's coupled system is its own rod: the 2x2 rod solver answers it directly.
    let receptance = if chain.links.len() == 1 {
        let ty = &types[0];
        quote! { ::transflex::__private::rod::receptance::<1, #ty>(pose, w) }
    } else {
        quote! { ::transflex::__private::chain::receptance::<#n, #unknowns, #chain_ty>(pose, w) }
    };
    let single = if chain.links.len() == 1 {
        let ty = &types[0];
        quote! {
            /// The lowest `out.len()` natural frequencies, rad/s, ascending; returns how many were written.
            pub fn natural_frequencies(&self, pose: #pose, out: &mut [f64]) -> #r_usize {
                ::transflex::__private::rod::natural_frequencies::<1, #ty>(pose, out)
            }
            /// Mode `mode` (0 = lowest) of `link` (0 here) at `s`, normalised to `max |U| = 1`
            /// with a non-negative tip value; real for a single link.
            pub fn mode_shape(&self, pose: #pose, mode: usize, link: usize, s: f64) -> #r_complex {
                if link != 0 {
                    return ::core::result::Result::Err(::transflex::Error::LinkOutOfRange { link, links: 1 });
                }
                ::transflex::__private::rod::mode_shape::<1, #ty>(pose, mode, s)
                    .map(|u| ::transflex::Complex::new(u, 0.0))
            }
            /// Growth rates (1/s, largest first) of the non-oscillatory modes; returns how many exist.
            pub fn growth_rates(&self, pose: #pose, out: &mut [f64]) -> #r_usize {
                ::transflex::__private::rod::growth_rates::<1, #ty>(pose, out)
            }
        }
    } else {
        let chain_fn =
            |f: TokenStream| quote! { ::transflex::__private::chain::#f::<#n, #unknowns, #chain_ty> };
        let (freq, mode, growth) = (
            chain_fn(quote! { natural_frequencies }),
            chain_fn(quote! { mode_shape }),
            chain_fn(quote! { growth_rates }),
        );
        quote! {
            /// Coupled chain: the lowest `out.len()` natural frequencies, rad/s, ascending (the
            /// imaginary parts of the oscillatory eigenvalues, see `eigenvalues`); returns how
            /// many were written.
            pub fn natural_frequencies(&self, pose: #pose, out: &mut [f64]) -> #r_usize {
                #freq(pose, out)
            }
            /// Coupled chain: mode `mode` (0 = lowest) of `link` at `s`, the link's own axial
            /// field, complex, normalised so that the largest tip value of all links is 1.
            pub fn mode_shape(&self, pose: #pose, mode: usize, link: usize, s: f64) -> #r_complex {
                #mode(pose, mode, link, s)
            }
            /// Coupled chain: growth rates (1/s, largest first) of the non-oscillatory modes;
            /// returns how many exist.
            pub fn growth_rates(&self, pose: #pose, out: &mut [f64]) -> #r_usize {
                #growth(pose, out)
            }
        }
    };
    let (eigen, critical) = (
        quote! { ::transflex::__private::chain::eigenvalues::<#n, #unknowns, #chain_ty> },
        quote! { ::transflex::__private::chain::critical_speed::<#n, #unknowns, #chain_ty> },
    );
    Ok(quote! {
        #(#attrs)*
        #[doc = #struct_doc]
        #[derive(::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug, ::core::default::Default, ::core::cmp::PartialEq, ::core::cmp::Eq)]
        #vis struct #name {
            __private: (),
        }

        // Folded parameter values can be digits of a well-known constant (l = FRAC_PI_2).
        #[allow(clippy::approx_constant)]
        const _: () = {
            // The reports' literals, kept out of the documented constants: rustdoc would print
            // them, escaped, as the constants' values.
            const __EQUATIONS: &str = #text;
            const __EQUATIONS_LATEX: &str = #tex;
            #(#impls)*
            #coupled

            impl #name {
                /// Number of links.
                pub const LINKS: usize = #n;
                #(#link_consts)*
                /// The derived equations of this chain (Unicode text), then its parameter values
                /// (rendered as mathematics in this type's documentation).
                pub const EQUATIONS: &'static str = __EQUATIONS;
                /// The derived equations of this chain in LaTeX, then its parameter values.
                pub const EQUATIONS_LATEX: &'static str = __EQUATIONS_LATEX;

                /// The chain (all of its data is in its type).
                pub const fn new() -> Self {
                    #name { __private: () }
                }

                /// Decoupled model: tip displacement of `link` per unit axial force at its tip,
                /// harmonic at `w` rad/s, the link turning as an independent rod at its absolute rate.
                pub fn link_receptance(&self, link: usize, pose: #pose, w: f64) -> #r_complex {
                    #d_receptance
                }
                /// Decoupled model: displacement at `s` of `link` per unit axial tip force.
                pub fn link_point_receptance(&self, link: usize, pose: #pose, w: f64, s: f64) -> #r_complex {
                    #d_point
                }
                /// Decoupled model: the lowest `out.len()` natural frequencies of `link`, rad/s, ascending.
                pub fn link_natural_frequencies(&self, link: usize, pose: #pose, out: &mut [f64]) -> #r_usize {
                    #d_freq
                }
                /// Decoupled model: mode `mode` (0 = lowest) of `link` at `s`, `max |U| = 1`, `U(l) >= 0`.
                pub fn link_mode_shape(&self, link: usize, pose: #pose, mode: usize, s: f64) -> #r_f64 {
                    #d_mode
                }
                /// Decoupled model: growth rates (1/s, largest first) of `link`'s non-oscillatory modes.
                pub fn link_growth_rates(&self, link: usize, pose: #pose, out: &mut [f64]) -> #r_usize {
                    #d_growth
                }
                /// Decoupled model: static deformation of `link` under its steady rotation.
                pub fn link_steady_state(&self, link: usize, pose: #pose) -> #r_steady {
                    #d_steady
                }

                /// Dynamic flexibility of the coupled chain: the tip's displacement along the last
                /// link, base motion included, per unit harmonic axial tip force at `w` rad/s, m/N
                /// (complex: Coriolis coupling and loss factors).
                pub fn receptance(&self, pose: #pose, w: f64) -> #r_complex {
                    #receptance
                }
                /// Coupled chain: displacement of point `s` of `link` along that link's axis, base
                /// motion included, per unit harmonic axial tip force at `w` rad/s, m/N.
                pub fn point_receptance(&self, pose: #pose, w: f64, link: usize, s: f64) -> #r_complex {
                    ::transflex::__private::chain::point_receptance::<#n, #unknowns, #chain_ty>(pose, w, link, s)
                }
                /// Coupled chain, undamped, frozen pose: the eigenvalues `lambda = i w` of the
                /// oscillatory free vibrations (`Im lambda` the frequency, rad/s, ascending;
                /// `Re lambda > 0` a growing mode); returns how many were written.
                pub fn eigenvalues(&self, pose: #pose, out: &mut [::transflex::Complex<f64>]) -> #r_usize {
                    #eigen(pose, out)
                }
                /// The lowest rigid rotation rate (joints locked at `pose.angles`, the chain
                /// turning as one) at which a mode stops oscillating, rad/s.
                pub fn critical_speed(&self, pose: #pose) -> #r_f64 {
                    #critical(pose)
                }
                /// Coupled chain: the static deformation and axial force of every link under the
                /// steady motion (the transportation effect on the static configuration).
                pub fn steady_state(&self, pose: #pose) -> #r_chain_steady {
                    ::transflex::__private::chain::steady_state::<#n, #unknowns, #chain_ty>(
                        pose,
                        [#(<#types as ::transflex::__private::Rod<#n>>::AXIAL_STIFFNESS),*],
                    )
                }
                #single
            }
        };
    })
}

/// What is emitted after a compile error: the struct and its constructor, so that the user sees
/// the real error rather than a cascade of unresolved names.
pub fn fallback(decl_name: &syn::Ident, vis: &syn::Visibility, error: syn::Error) -> TokenStream {
    let e = error.to_compile_error();
    quote! {
        #e
        #vis struct #decl_name { __private: () }
        impl #decl_name {
            /// The chain (its declaration has errors).
            pub const fn new() -> Self { #decl_name { __private: () } }
        }
    }
}
