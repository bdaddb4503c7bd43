//! Step 4: the generated code. Each link becomes a hidden type implementing the runtime's `Rod`
//! trait, its coefficients being the derived expressions with the parameters substituted
//! (constants folded, shared subexpressions computed once); the chain's struct gets the solvers.

use std::cell::RefCell;

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::coupled::{CoupledSystem, NamedEntries, powers_of_iw};
use crate::derive::{Derivation, LinkDerivation};
use crate::model::{Chain, Link};
use crate::report;
use crate::symbolic::{Expr, ExprMap, Node, Param, RustEmitter, Sym};
use crate::symbols::{absolute, absolute_definition};

/// Why the emitter stopped.
#[derive(Debug)]
pub enum EmitError {
    /// A derived constant is not representable for the declared parameters: their magnitudes
    /// overflow or underflow `f64`. Reported on those parameters.
    NonFinite {
        /// What the constant is.
        what: String,
        /// The parameters it is made of, `(link from 1, parameter)`.
        params: Vec<(usize, Param)>,
    },
    /// The derivation produced something the emitter cannot write: a defect of transflex.
    Internal(String),
}

impl From<String> for EmitError {
    fn from(m: String) -> Self {
        EmitError::Internal(m)
    }
}

/// The parameters `(link, parameter)` that `e` is made of, in order of first appearance (an
/// outer mass of a chain of `n` links is made of the outer links' `rho`, `A` and `l`).
fn parameters_of(e: &Expr, n: usize) -> Vec<(usize, Param)> {
    let mut out = Vec::new();
    let mut stack = vec![e.clone()];
    while let Some(x) = stack.pop() {
        let made_of: Vec<(usize, Param)> = match x.node() {
            Node::Sym(Sym::Param(p, i)) => vec![(*i, *p)],
            Node::Sym(Sym::OuterMass(j)) => {
                (j + 1..=n).flat_map(|k| [(k, Param::Rho), (k, Param::A), (k, Param::L)]).collect()
            }
            _ => Vec::new(),
        };
        for pair in made_of {
            if !out.contains(&pair) {
                out.push(pair);
            }
        }
        stack.extend(x.children());
    }
    out
}

/// The constant part of the outer mass `M_j` ([`Sym::OuterMass`]) of `chain`: the links' beyond
/// link `j`, `sum_(k>j) rho_k A_k l_k`, and the hubs' at the joints from `j`'s tip on. (A
/// payload's mass, also outside every link, is the chain value's: [`numeric`] adds its symbol.)
fn outer_mass_of(chain: &Chain, j: usize) -> f64 {
    let links: f64 = chain
        .links
        .iter()
        .skip(j)
        .map(|l| value_of(l, Param::Rho) * value_of(l, Param::A) * value_of(l, Param::L))
        .sum();
    links + chain.hubs.iter().filter(|(k, _)| *k >= j).map(|(_, h)| h.mass).sum::<f64>()
}

/// Whether every number in `e` is representable: finite, and zero or normal (a subnormal
/// number is what is left of an underflow).
fn all_finite(e: &Expr) -> bool {
    let mut stack = vec![e.clone()];
    while let Some(x) = stack.pop() {
        if let Some(v) = x.as_num()
            && (!v.is_finite() || (v != 0.0 && !v.is_normal()))
        {
            return false;
        }
        stack.extend(x.children());
    }
    true
}

/// The value of parameter `p` of a link.
fn value_of(link: &Link, p: Param) -> f64 {
    *link.params.get(p)
}

/// What the emission of one chain computes of its expressions once, for every expression sharing
/// a subtree: the numeric forms of subtrees, which numeric subtrees are representable and the
/// powers of `i w` of the coefficients.
#[derive(Default)]
struct Memo {
    numeric: ExprMap<Expr>,
    finite: ExprMap<bool>,
    powers: ExprMap<[Expr; 3]>,
}

thread_local! {
    /// The memo of the emission running on this thread (its chain's parameters fixed).
    static MEMO: RefCell<Option<Memo>> = const { RefCell::new(None) };
}

/// Runs `f` with a fresh [`Memo`], dropped when it returns (or unwinds).
fn with_memo<T>(f: impl FnOnce() -> T) -> T {
    struct Reset(Option<Memo>);
    impl Drop for Reset {
        fn drop(&mut self) {
            let outer = self.0.take();
            MEMO.with(|m| *m.borrow_mut() = outer);
        }
    }
    let _reset = Reset(MEMO.with(|m| m.borrow_mut().replace(Memo::default())));
    f()
}

/// Whether every number of `e` is representable, with the verdicts on subtrees kept in `known`.
fn all_finite_with(e: &Expr, known: &mut ExprMap<bool>) -> bool {
    if let Some(&k) = known.get(e) {
        return k;
    }
    let ok = match e.as_num() {
        Some(v) => v.is_finite() && (v == 0.0 || v.is_normal()),
        None => e.child_slice().iter().all(|c| all_finite_with(c, known)),
    };
    known.insert(e.clone(), ok);
    ok
}

/// Substitutes the declared numbers for the parameters and the joint sums for the absolutes
/// (kept as sums: `Omega_3` is computed once as `omega_1 + omega_2 + omega_3`), and checks that
/// every folded constant is finite.
fn numeric(e: &Expr, chain: &Chain, what: &str) -> Result<Expr, EmitError> {
    let links = &chain.links;
    let payload = || match chain.payload {
        Some(_) => Expr::sym(Sym::Payload { inertia: false }),
        None => Expr::zero(),
    };
    let f = |s: &Sym| match s {
        Sym::Param(p, i) => Some(Expr::num(value_of(&links[i - 1], *p))),
        Sym::OuterMass(j) => Some(Expr::num(outer_mass_of(chain, *j)) + payload()),
        Sym::Hub { joint, inertia: false } => chain.hub(*joint).map(|h| Expr::num(h.mass)),
        Sym::Absolute { link, order } => Some(absolute_definition(*link, *order)),
        _ => None,
    };
    let (out, finite) = MEMO.with(|m| match m.borrow_mut().as_mut() {
        Some(memo) => {
            let out = e.substitute_with(&f, &mut memo.numeric);
            let finite = all_finite_with(&out, &mut memo.finite);
            (out, finite)
        }
        None => {
            let out = e.substitute(&f);
            let finite = all_finite(&out);
            (out, finite)
        }
    });
    if finite {
        Ok(out)
    } else {
        Err(EmitError::NonFinite { what: what.to_string(), params: parameters_of(e, links.len()) })
    }
}

/// [`powers_of_iw`], computed once per expression while a [`Memo`] is active.
fn powers(e: &Expr) -> Result<[Expr; 3], String> {
    if let Some(known) = MEMO.with(|m| m.borrow().as_ref().and_then(|memo| memo.powers.get(e).cloned())) {
        return Ok(known);
    }
    let p = powers_of_iw(e)?;
    MEMO.with(|m| {
        if let Some(memo) = m.borrow_mut().as_mut() {
            memo.powers.insert(e.clone(), p.clone());
        }
    });
    Ok(p)
}

/// A literal for a positive constant computed from `params` of `link` (1-based): it must be a
/// normal number (a product of declared positive values that underflows to 0 is an error).
fn constant(x: f64, what: &str, link: usize, params: &[Param]) -> Result<Literal, EmitError> {
    if x.is_normal() && x > 0.0 {
        Ok(Literal::f64_unsuffixed(x))
    } else {
        Err(EmitError::NonFinite {
            what: what.to_string(),
            params: params.iter().map(|p| (link, *p)).collect(),
        })
    }
}

/// The least and largest nonzero magnitude among the numbers a derived impl is made of: what a
/// scalar must hold to solve the chain (`Rod::MAGNITUDES`, `Coupled::MAGNITUDES`).
#[derive(Clone, Copy, Debug)]
struct Magnitudes {
    least: f64,
    largest: f64,
}

impl Magnitudes {
    fn new() -> Self {
        Magnitudes { least: f64::INFINITY, largest: 0.0 }
    }

    fn add(&mut self, x: f64) {
        let x = x.abs();
        if x != 0.0 {
            self.least = self.least.min(x);
            self.largest = self.largest.max(x);
        }
    }

    fn join(&mut self, other: Magnitudes) {
        self.least = self.least.min(other.least);
        self.largest = self.largest.max(other.largest);
    }

    /// `[least, largest]` (`[1, 1]` where there is no nonzero number: every scalar holds it).
    fn tokens(&self) -> TokenStream {
        let (least, largest) = if self.largest == 0.0 { (1.0, 1.0) } else { (self.least, self.largest) };
        let (least, largest) = (Literal::f64_unsuffixed(least), Literal::f64_unsuffixed(largest));
        quote! { [#least, #largest] }
    }
}

/// The generated functions are generic over the scalar `__T`; a number `x` in them is
/// `__c(x)`, `__c` the scalar's `from_f64` (bound in each body that has one). Counts the numbers
/// written and joins their magnitudes.
fn scalar_number(found: &std::cell::RefCell<(Magnitudes, usize)>) -> impl Fn(f64) -> TokenStream + '_ {
    move |x: f64| {
        let mut found = found.borrow_mut();
        found.0.add(x);
        found.1 += 1;
        let x = Literal::f64_unsuffixed(x);
        quote! { __c(#x) }
    }
}

/// The bindings and values of `exprs` (one shared set of `let __tN`), reading the pose and `w^2`,
/// in the generic scalar `__T`; the magnitudes of their numbers join `magnitudes`.
fn bodies(
    exprs: &[(Expr, String)],
    chain: &Chain,
    magnitudes: &mut Magnitudes,
) -> Result<(Vec<TokenStream>, Vec<TokenStream>), EmitError> {
    let exprs: Vec<Expr> = exprs.iter().map(|(e, what)| numeric(e, chain, what)).collect::<Result<_, _>>()?;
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
            // The coupled coefficients' outer masses (the chain value's payload).
            Sym::Payload { inertia: false } => quote! { __payload_mass },
            other => {
                *unknown.borrow_mut() = Some(format!("{other:?}"));
                quote! { 0.0 }
            }
        }
    };
    let found = std::cell::RefCell::new((Magnitudes::new(), 0));
    let number = scalar_number(&found);
    let code = RustEmitter::new(&leaf, &number).emit(&exprs);
    drop(number);
    if let Some(s) = unknown.into_inner() {
        return Err(EmitError::Internal(format!("symbol {s} has no numeric value in generated code")));
    }
    let (found, numbers) = found.into_inner();
    magnitudes.join(found);
    let real = quote! { <__T as ::transflex::__private::Real> };
    let (mut lets, values) = code.tokens(&real, &quote! { __T });
    if numbers > 0 {
        lets.insert(0, quote! { let __c = <__T as ::transflex::__private::Real>::from_f64; });
    }
    Ok((lets, values))
}

/// `{ let __t0 = ...; value }` for `e`.
fn body(e: &Expr, chain: &Chain, what: &str, magnitudes: &mut Magnitudes) -> Result<TokenStream, EmitError> {
    let (lets, values) = bodies(&[(e.clone(), what.to_string())], chain, magnitudes)?;
    Ok(quote! { #(#lets)* #(#values)* })
}

fn number(e: &Expr, chain: &Chain, what: &str) -> Result<f64, EmitError> {
    numeric(e, chain, what)?.as_num().ok_or_else(|| EmitError::Internal(format!("{what} is not a constant")))
}

/// A link's `Rod` impl and the magnitudes of its numbers.
fn link_impl(
    l: &LinkDerivation,
    chain: &Chain,
    ty: &syn::Ident,
    id: u64,
) -> Result<(TokenStream, Magnitudes), EmitError> {
    let n = Literal::usize_unsuffixed(chain.links.len());
    let i = l.index;
    let link = &chain.links[i - 1].params;
    let mut magnitudes = Magnitudes::new();
    let mut constant = |x: f64, what: &str, params: &[Param]| {
        magnitudes.add(x);
        constant(x, what, i, params)
    };
    let length = constant(link.l, "the length", &[Param::L])?;
    let area = constant(link.a, "the cross-section's area", &[Param::A])?;
    let stiffness = constant(link.e * link.a, "the axial stiffness E A", &[Param::E, Param::A])?;
    let speed =
        constant((link.e / link.rho).sqrt(), "the wave speed sqrt(E / rho)", &[Param::E, Param::Rho])?;
    // The solvers compute in `w^2` and the rates' squares: the square of the rod's spectral scale
    // `pi c / l` must be a number of the scalar, or every solver of it is meaningless.
    let scale = std::f64::consts::PI * (link.e / link.rho).sqrt() / link.l;
    constant(
        scale * scale,
        "the square of the link's lowest frequency scale (pi c / l)²",
        &[Param::E, Param::Rho, Param::L],
    )?;
    let flexural_rigidity = match l.bending {
        Some(_) => Some(constant(link.e * link.i, "the flexural rigidity E I", &[Param::E, Param::I])?),
        None => None,
    };
    // Validated finite and >= 0, and emitted as declared: nothing is derived from it here.
    magnitudes.add(link.eta);
    let eta = Literal::f64_unsuffixed(link.eta);
    let mut value = |e: &Expr, what: &str| {
        let x = number(e, chain, what)?;
        magnitudes.add(x);
        Ok::<_, EmitError>(Literal::f64_unsuffixed(x))
    };
    let mut rows = Vec::new();
    for row in &l.functionals {
        let entries = row.iter().map(|e| value(e, "a boundary condition")).collect::<Result<Vec<_>, _>>()?;
        rows.push(quote! { [#(#entries),*] });
    }
    let load = l.tip_load.iter().map(|e| value(e, "the tip load")).collect::<Result<Vec<_>, _>>()?;
    let rate = body(&absolute(i, 1), chain, "the absolute rate", &mut magnitudes)?;
    let z = body(&l.wave_number_sq, chain, "the wave number k²", &mut magnitudes)?;
    let g = body(&l.static_load, chain, "the static load", &mut magnitudes)?;
    let turn = l
        .joint_rotation
        .iter()
        .map(|e| body(e, chain, "the acceleration of a turn about the joint", &mut magnitudes))
        .collect::<Result<Vec<_>, _>>()?;
    let doc = format!(
        "Link {}: k² = {}, g = {}.",
        i,
        crate::symbolic::unicode(&l.wave_number_sq),
        crate::symbolic::unicode(&l.static_load)
    );
    let real = quote! { ::transflex::__private::Real };
    let pose = quote! { &::transflex::Pose<#n, __T> };
    // A bending link's rigidity and field (a link rigid in bending keeps the trait's defaults:
    // its code is what it was before bending was modelled).
    let bending = match (&l.bending, flexural_rigidity) {
        (Some(b), Some(ei)) => {
            let mut rows = Vec::new();
            for p in &b.field {
                let entries = p
                    .iter()
                    .map(|e| body(e, chain, "a coefficient of the bending field", &mut magnitudes))
                    .collect::<Result<Vec<_>, _>>()?;
                // Each a block: a body computes its shared subexpressions first.
                rows.push(quote! { [#({ #entries }),*] });
            }
            let across = b
                .rigid_transverse
                .iter()
                .map(|e| body(e, chain, "the rigid acceleration across the link", &mut magnitudes))
                .collect::<Result<Vec<_>, _>>()?;
            quote! {
                const FLEXURAL_RIGIDITY: f64 = #ei;
                #[inline]
                fn bending_field<__T: #real>(__pose: #pose) -> [[__T; 3]; 4] { [#(#rows),*] }
                #[inline]
                fn transverse_acceleration<__T: #real>(__pose: #pose) -> [__T; 2] { [#({ #across }),*] }
            }
        }
        _ => TokenStream::new(),
    };
    // The payload's acceleration along the last link, per unit of its mass (the mass itself is
    // the chain value's, at run time).
    let payload = match &l.payload {
        Some(p) => {
            let along = p
                .along
                .iter()
                .map(|e| body(e, chain, "the payload's acceleration", &mut magnitudes))
                .collect::<Result<Vec<_>, _>>()?;
            quote! {
                #[inline]
                fn payload_acceleration<__T: #real>(__pose: #pose, __w_sq: __T) -> [__T; 2] { [#({ #along }),*] }
            }
        }
        None => TokenStream::new(),
    };
    let range = magnitudes.tokens();
    let tokens = quote! {
        #[doc = #doc]
        #[doc(hidden)]
        pub struct #ty;
        impl ::transflex::__private::Rod<#n> for #ty {
            const LINK: ::transflex::__private::LinkConstants = ::transflex::__private::LinkConstants {
                length: #length,
                area: #area,
                axial_stiffness: #stiffness,
                wave_speed: #speed,
                loss_factor: #eta,
            };
            const BOUNDARY: [[f64; 4]; 2] = [#(#rows),*];
            const TIP_LOAD: [f64; 2] = [#(#load),*];
            const MAGNITUDES: [f64; 2] = #range;
            const CHAIN: u64 = #id;
            #[inline]
            fn absolute_rate<__T: #real>(__pose: #pose) -> __T { #rate }
            #[inline]
            fn wave_number_sq<__T: #real>(__pose: #pose, __w_sq: __T) -> __T { #z }
            #[inline]
            fn static_load<__T: #real>(__pose: #pose) -> __T { #g }
            #[inline]
            fn joint_rotation<__T: #real>(__pose: #pose) -> [__T; 3] { [#({ #turn }),*] }
            #bending
            #payload
        }
    };
    Ok((tokens, magnitudes))
}

/// Whether the coupled system's coefficients, as derived, are the products of the
/// [`crate::coupled::SerialFactors`] a serial chain's transfer solve takes: checked as numeric
/// identities at four pseudo-random poses and frequencies (the coefficients are polynomials in
/// the rates, `i w` and the sines and cosines of the angles, so that unequal expressions differ
/// at almost every point). Where they are not, the solvers keep the general path.
fn serial_holds(sys: &CoupledSystem, chain: &Chain) -> bool {
    // The transfer solve's factors have no lumped bodies: a chain with a hub or a payload takes
    // the general path.
    if chain.payload.is_some() || !chain.hubs.is_empty() {
        return false;
    }
    let links = &chain.links;
    let n = links.len();
    let (co, f) = (&sys.coefficients, &sys.serial);
    let param = |p: Param, k: usize| Expr::num(value_of(&links[k], p));
    let dot = |a: &[Expr; 2], b: &[Expr; 2]| &a[0] * &b[0] + &a[1] * &b[1];
    let rho_a = |k: usize| param(Param::Rho, k) * param(Param::A, k);
    let mut pairs: Vec<(Expr, Expr)> = Vec::new();
    for k in 0..n {
        pairs.push((co.balance_own[k].clone(), param(Param::E, k) * param(Param::A, k)));
        pairs.push((co.balance_load[k].clone(), dot(&f.axis[k], &f.axis[n - 1])));
        pairs.push((co.tip_projection[k].clone(), dot(&f.axis[n - 1], &f.axis[k])));
        if k > 0 {
            pairs.push((sys.base_functionals[k][0].clone(), Expr::one()));
            pairs.push((sys.base_functionals[k][1].clone(), Expr::zero()));
        }
        for m in 0..n {
            let (below, above) = (m < k, m > k);
            let base = if below {
                param(Param::Rho, k) / param(Param::E, k) * dot(&f.axis[k], &f.motion[m])
            } else {
                Expr::zero()
            };
            pairs.push((co.base_load[k][m].clone(), base));
            let integral = if above { rho_a(m) * dot(&f.axis[k], &f.motion[m]) } else { Expr::zero() };
            pairs.push((co.balance_integral[k][m].clone(), integral));
            // The mass outside links k and m (indices from 0: `M` of link `max + 1` from 1).
            let outer = Expr::num(outer_mass_of(chain, k.max(m) + 1));
            pairs.push((co.balance_tip[k][m].clone(), outer * dot(&f.axis[k], &f.motion[m])));
            let point = if below { dot(&f.axis[k], &f.axis[m]) } else { Expr::zero() };
            pairs.push((co.point_projection[k][m].clone(), point));
        }
    }
    // Each side as its terms, once: the value is their sum and the rounding it carries is of
    // the sum of their moduli. The parameters and the absolute angles are given their values
    // where the terms are evaluated (substituted, the sums of joint quantities would multiply
    // out into a number of terms growing with the square of the chain's length); a value that is
    // not finite fails the comparison.
    let pairs: Vec<(Vec<Expr>, Vec<Expr>)> =
        pairs.iter().map(|(a, b)| (a.expand().terms(), b.expand().terms())).collect();
    (0..4u32).all(|point| {
        // A small deterministic sequence: angles within a turn, rates, accelerations and i w of
        // unlike sizes.
        let x = |i: u32| (f64::from(i * 7919 + point * 104_729 + 13) * 0.618_033_988_749_895).fract() - 0.5;
        let joint = |joint: usize, order: u8| {
            let i = joint as u32 * 3 + u32::from(order);
            [6.0, 80.0, 900.0].get(usize::from(order)).map_or(f64::NAN, |size| size * x(i))
        };
        // theta_k, Omega_k and dOmega_k/dt: the sums of the joints' up to k.
        let mut absolute = vec![[0.0; 3]; n + 1];
        for k in 1..=n {
            for order in 0..3u8 {
                absolute[k][usize::from(order)] = absolute[k - 1][usize::from(order)] + joint(k, order);
            }
        }
        let value = |s: &Sym| match s {
            Sym::Joint { joint: j, order } => joint(*j, *order),
            Sym::Absolute { link, order } if (1..=n).contains(link) => {
                absolute[*link].get(usize::from(*order)).copied().unwrap_or(f64::NAN)
            }
            Sym::Param(p, k) if (1..=n).contains(k) => value_of(&links[k - 1], *p),
            Sym::OuterMass(j) => outer_mass_of(chain, *j),
            Sym::ImagFreq => 4000.0 * x(1000),
            _ => f64::NAN,
        };
        // The terms share their factors: each evaluated once at this point.
        let mut known = ExprMap::default();
        let mut sums = |terms: &[Expr]| {
            terms
                .iter()
                .map(|t| t.eval_with(&value, &mut known))
                .fold((0.0, 0.0), |(sum, size), x| (sum + x, size + x.abs()))
        };
        pairs.iter().all(|(a, b)| {
            let ((a, size_a), (b, size_b)) = (sums(a), sums(b));
            (a - b).abs() <= 1e-10 * (size_a + size_b)
        })
    })
}

/// One function body computing the named fields (shared subexpressions once) and each field's
/// initialiser, `name: [...]` laid out as the runtime's type of its layout.
fn named_values(
    fields: &[NamedEntries],
    of: &str,
    chain: &Chain,
    magnitudes: &mut Magnitudes,
) -> Result<(Vec<TokenStream>, Vec<TokenStream>), EmitError> {
    let n = chain.links.len();
    // One list of roots for the shared subexpressions; each field remembers its range.
    let mut roots: Vec<(Expr, String)> = Vec::new();
    let mut ranges = Vec::with_capacity(fields.len());
    for f in fields {
        let start = roots.len();
        let what = format!("{} ({of})", f.what);
        for e in &f.entries {
            let [c0, c1, c2] = powers(e)?;
            if f.layout.polynomial() {
                roots.extend([c0, c1, c2].into_iter().map(|c| (c, what.clone())));
            } else if c1.is_zero() && c2.is_zero() {
                roots.push((c0, what.clone()));
            } else {
                return Err(EmitError::Internal(format!("{}: {e:?} depends on w", f.name)));
            }
        }
        ranges.push(start..roots.len());
    }
    let (lets, values) = bodies(&roots, chain, magnitudes)?;
    let rows = |v: &[TokenStream], width: usize| -> Vec<TokenStream> {
        v.chunks(width).map(|c| quote! { [#(#c),*] }).collect()
    };
    let inits = fields
        .iter()
        .zip(ranges)
        .map(|(f, range)| {
            let entries = &values[range];
            let entries = if f.layout.polynomial() { rows(entries, 3) } else { entries.to_vec() };
            let value = match f.layout.row(n) {
                Some(width) => rows(&entries, width),
                None => entries,
            };
            let field = format_ident!("{}", f.name);
            quote! { #field: [#(#value),*] }
        })
        .collect();
    Ok((lets, inits))
}

/// The chain's `Coupled` impl: the coupled system's coefficients as derived, each a polynomial in
/// `i w` whose real coefficients depend on the pose, all computed in one function with shared
/// subexpressions, written field by field.
fn coupled_impl(
    chain: &Chain,
    sys: &CoupledSystem,
    serial: bool,
    links: &[syn::Ident],
    ty: &syn::Ident,
    mut magnitudes: Magnitudes,
    id: u64,
) -> Result<TokenStream, EmitError> {
    let n = chain.links.len();
    let nl = Literal::usize_unsuffixed(n);
    let (lets, inits) = named_values(&sys.coefficients.fields(), "coupled system", chain, &mut magnitudes)?;
    let mut base = Vec::new();
    for f in &sys.base_functionals {
        let entries = f
            .iter()
            .map(|e| {
                let x = number(e, chain, "a base condition")?;
                magnitudes.add(x);
                Ok(Literal::f64_unsuffixed(x))
            })
            .collect::<Result<Vec<_>, EmitError>>()?;
        base.push(quote! { [#(#entries),*] });
    }
    // The serial factors, where the coefficients are their products (zeros elsewhere: unused).
    let mut serial_fields = sys.serial.fields();
    if !serial {
        for f in &mut serial_fields {
            f.entries.fill(Expr::zero());
        }
    }
    let (serial_lets, serial_inits) =
        named_values(&serial_fields, "a serial factor", chain, &mut magnitudes)?;
    let rod = quote! { ::transflex::__private::Rod<#nl> };
    let first = &links[0];
    let real = quote! { ::transflex::__private::Real };
    let pose = quote! { &::transflex::Pose<#nl, __T> };
    // Only a chain with a bending link says so (the trait's default, `false`, is the others').
    // Only a chain with a bending link says so (the trait's defaults are the others'): its
    // links' rigidities and fields, its hubs, and the turns of its frames as derived.
    let bends = if chain.links.iter().any(|l| l.params.i > 0.0) {
        let mut turns = Vec::with_capacity(n);
        for turn in &sys.frame_turns {
            let entries = turn
                .iter()
                .map(|e| body(e, chain, "the turn of a link's frame", &mut magnitudes))
                .collect::<Result<Vec<_>, _>>()?;
            turns.push(quote! { [#({ #entries }),*] });
        }
        let hubs = (1..=n).map(|j| {
            let [m, inertia] =
                chain.hub(j).map_or([0.0; 2], |h| [h.mass, h.inertia]).map(Literal::f64_unsuffixed);
            quote! { [#m, #inertia] }
        });
        quote! {
            const BENDS: bool = true;
            const FLEXURAL_RIGIDITIES: [f64; #nl] = [#(<#links as #rod>::FLEXURAL_RIGIDITY),*];
            const HUBS: [[f64; 2]; #nl] = [#(#hubs),*];
            #[inline]
            fn bending_fields<__T: #real>(__pose: #pose) -> [[[__T; 3]; 4]; #nl] {
                [#(<#links as #rod>::bending_field(__pose)),*]
            }
            #[inline]
            fn frame_turns<__T: #real>(__pose: #pose) -> [[__T; 2]; #nl] { [#(#turns),*] }
        }
    } else {
        TokenStream::new()
    };
    let range = magnitudes.tokens();
    // The hubs' mass, lumped at the joints (the divergence bound's; the trait's default is 0).
    let hub_mass = match chain.hubs.iter().map(|(_, h)| h.mass).sum::<f64>() {
        0.0 => TokenStream::new(),
        m => {
            let m = Literal::f64_unsuffixed(m);
            quote! { const HUB_MASS: f64 = #m; }
        }
    };
    Ok(quote! {
        #[doc(hidden)]
        pub struct #ty;
        impl ::transflex::__private::Coupled<#nl> for #ty {
            const BASE: [[f64; 2]; #nl] = [#(#base),*];
            #hub_mass
            const LINKS: [::transflex::__private::LinkConstants; #nl] = [#(<#links as #rod>::LINK),*];
            const MAGNITUDES: [f64; 2] = #range;
            const CHAIN: u64 = #id;
            const SERIAL: bool = #serial;
            #bends
            type FirstLink = #first;
            #[inline]
            fn coefficients<__T: #real>(__pose: #pose, __payload_mass: __T) -> ::transflex::__private::Coefficients<#nl, __T> {
                #(#lets)*
                ::transflex::__private::Coefficients { #(#inits),* }
            }
            #[inline]
            fn serial<__T: #real>(__pose: #pose) -> ::transflex::__private::Serial<#nl, __T> {
                #(#serial_lets)*
                ::transflex::__private::Serial { #(#serial_inits),* }
            }
        }
    })
}

/// One `match link.0 { 0 => rod::f::<N, [M,] T, __Link0>(args), ... }` dispatch over the links
/// as rods.
/// The `match` of a decoupled solver on the link: each link's rod, the last with the chain's
/// `payload`.
fn dispatch(
    types: &[syn::Ident],
    n: &Literal,
    id: u64,
    solver: syn::Ident,
    modes: TokenStream,
    args: TokenStream,
    payload: &TokenStream,
) -> TokenStream {
    let arms = types.iter().enumerate().map(|(k, ty)| {
        let body = if k + 1 == types.len() { payload.clone() } else { quote! { ::transflex::Payload::NONE } };
        let k = Literal::usize_unsuffixed(k);
        quote! { ::core::result::Result::Ok(#k) => ::transflex::__private::rod::#solver::<#n, #modes T, #ty>(#args, #body), }
    });
    let id = Literal::u64_suffixed(id);
    quote! {
        match link.index_in(#id) {
            #(#arms)*
            ::core::result::Result::Ok(link) => ::core::result::Result::Err(::transflex::Error::LinkOutOfRange { link, links: #n }),
            ::core::result::Result::Err(e) => ::core::result::Result::Err(e),
        }
    }
}

/// The identity of a chain that its named links carry (`Link::of_chain`): a hash (FNV-1a) of
/// its name and its derived equations with their parameters, never 0 (`Link(k)`'s any chain).
fn chain_identity(name: &str, equations: &str) -> u64 {
    let hash = name
        .bytes()
        .chain([0])
        .chain(equations.bytes())
        .fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3));
    hash.max(1)
}

/// The generated items.
pub fn emit(chain: &Chain, d: &Derivation) -> Result<TokenStream, EmitError> {
    with_memo(|| emit_items(chain, d))
}

fn emit_items(chain: &Chain, d: &Derivation) -> Result<TokenStream, EmitError> {
    let n = Literal::usize_unsuffixed(chain.links.len());
    let name = &chain.name;
    let vis = &chain.vis;
    let attrs = &chain.attrs;
    let types: Vec<syn::Ident> =
        (0..chain.links.len()).map(|k| format_ident!("__{}Link{}", name, k)).collect();
    let chain_ty = format_ident!("__{}Chain", name);
    let name_text = syn::ext::IdentExt::unraw(name).to_string();
    let unknowns = Literal::usize_unsuffixed(3 * chain.links.len());
    let serial = serial_holds(&d.coupled, chain);
    let text = report::text(chain, d);
    let id = chain_identity(&name_text, &text);
    let id_literal = Literal::u64_suffixed(id);
    // The links and the chain as derived, generic over the scalar: a scalar that does not hold
    // their numbers (f32 for a chain of extreme magnitudes) refuses them at run time.
    let derived = {
        let mut magnitudes = Magnitudes::new();
        let mut link_impls = Vec::with_capacity(types.len());
        for (l, ty) in d.links.iter().zip(&types) {
            let (tokens, m) = link_impl(l, chain, ty, id)?;
            magnitudes.join(m);
            link_impls.push(tokens);
        }
        // The chain's spectral scale `pi min(c_k) / sum(l_k)`, squared, likewise.
        let total: f64 = chain.links.iter().map(|l| l.params.l).sum();
        let (slowest, c) = chain.links.iter().enumerate().fold((0, f64::INFINITY), |(k, c), (i, l)| {
            let ci = (l.params.e / l.params.rho).sqrt();
            if ci < c { (i, ci) } else { (k, c) }
        });
        let scale = std::f64::consts::PI * c / total;
        if !(scale * scale).is_normal() {
            let mut params: Vec<(usize, Param)> = (1..=chain.links.len()).map(|i| (i, Param::L)).collect();
            params.extend([(slowest + 1, Param::E), (slowest + 1, Param::Rho)]);
            return Err(EmitError::NonFinite {
                what: "the square of the chain's lowest frequency scale (pi min c / sum l)²".into(),
                params,
            });
        }
        magnitudes.add(scale * scale);
        let coupled = coupled_impl(chain, &d.coupled, serial, &types, &chain_ty, magnitudes, id)?;
        quote! { #(#link_impls)* #coupled }
    };
    let tex = report::latex_report(chain, d);
    let struct_doc = format!("\n\n{}", report::html(chain, d));
    let link_consts = chain.links.iter().enumerate().filter_map(|(k, l)| {
        l.name.as_ref().map(|id| {
            // Validated to be an identifier by `model::validate`.
            let c = syn::Ident::new(&crate::model::constant_name(id), id.span());
            let doc = format!("Link `{id}`: `Link({k})`, counting from 0 at the base.");
            let k = Literal::usize_unsuffixed(k);
            quote! { #[doc = #doc] pub const #c: ::transflex::Link = ::transflex::Link::of_chain(#k, #id_literal); }
        })
    });
    let pose = quote! { &::transflex::Pose<#n, T> };
    let result = |t: TokenStream| quote! { ::core::result::Result<#t, ::transflex::Error> };
    let r_complex = result(quote! { ::transflex::Complex<T> });
    let (payload_field, value_impls, constructors) = value_items(chain, name, &name_text, &result);
    let r_real = result(quote! { T });
    let r_usize = result(quote! { usize });
    let r_frequencies = result(quote! { [T; M] });
    let r_eigenvalues = result(quote! { [::transflex::Complex<T>; M] });
    let link = quote! { ::transflex::Link };
    // A chain that declares a payload carries it in its value (set at run time); every other
    // chain's last link has a free tip.
    let payload = match chain.payload {
        Some(_) => quote! { self.__payload()? },
        None => quote! { ::transflex::Payload::NONE },
    };
    let point = quote! { ::transflex::Point };
    // Every solver is generic over the scalar of the pose, `T`: the chain solvers take the chain
    // (of `3 N` unknowns), the decoupled model's the link's rod.
    let chain_solver = |solver: &str, modes: bool| {
        let f = format_ident!("{}", solver);
        let m = if modes {
            quote! { M, }
        } else {
            TokenStream::new()
        };
        quote! { ::transflex::__private::chain::#f::<#n, #unknowns, #m T, #chain_ty> }
    };
    let receptance = chain_solver("receptance", false);
    // The receptance matrix of a chain with bending links (the others' tips move along the last
    // link only: `receptance`).
    let receptance_matrix = if chain.links.iter().any(|l| l.params.i > 0.0) {
        let solver = chain_solver("receptance_matrix", false);
        let mode_solver = chain_solver("bending_mode", false);
        let point_solver = chain_solver("point_receptance_matrix", false);
        let transmissibility_solver = chain_solver("transmissibility", false);
        quote! {
            /// Coupled chain of bending links: the tip's displacement along and across the last
            /// link per unit harmonic force along and across it at the tip, at `w` rad/s,
            /// `[[along/along, along/across], [across/along, across/across]]`, m/N (its first
            /// entry is `receptance`).
            pub fn receptance_matrix(&self, pose: #pose, w: T) -> ::core::result::Result<[[::transflex::Complex<T>; 2]; 2], ::transflex::Error> {
                #solver(pose, w, #payload)
            }
            /// Coupled chain of bending links: the displacement of the point `at` along and
            /// across its link per unit harmonic force along and across the last link at its tip,
            /// at `w` rad/s, laid out as `receptance_matrix`'s (its first entry is
            /// `point_receptance`), m/N.
            pub fn point_receptance_matrix(&self, pose: #pose, w: T, at: ::transflex::Point) -> ::core::result::Result<[[::transflex::Complex<T>; 2]; 2], ::transflex::Error> {
                #point_solver(pose, w, at, #payload)
            }
            /// Coupled chain of bending links: the joint transmissibility, the last tip's
            /// displacement along and across the last link per unit harmonic angle of the joint
            /// at the base of `joint` (`Link(0)` the base's) at `w` rad/s, `[along, across]`,
            /// m/rad: the transfer function a controller of the flexible arm is designed on.
            pub fn transmissibility(&self, pose: #pose, joint: ::transflex::Link, w: T) -> ::core::result::Result<[::transflex::Complex<T>; 2], ::transflex::Error> {
                #transmissibility_solver(pose, joint, w, #payload)
            }
            /// Coupled chain of bending links, undamped, at rest or turning rigidly: mode `mode`
            /// (0 = lowest), its frequency and its shape along and across every link
            /// (`transflex::ChainMode`).
            pub fn bending_mode(&self, pose: #pose, mode: usize) -> ::core::result::Result<::transflex::ChainMode<#n, T>, ::transflex::Error> {
                #mode_solver(pose, mode, #payload)
            }
        }
    } else {
        TokenStream::new()
    };
    let point_receptance = chain_solver("point_receptance", false);
    let natural_frequencies = chain_solver("natural_frequencies", true);
    let eigenvalues = chain_solver("eigenvalues", true);
    let modes = chain_solver("modes", true);
    let mode_shape = chain_solver("mode_shape", false);
    let growth_rates = chain_solver("growth_rates", false);
    let critical_speed = chain_solver("critical_speed", false);
    let steady_state = chain_solver("steady_state", false);
    let link_solver = |solver: &str, modes: bool, args: TokenStream| {
        let m = if modes {
            quote! { M, }
        } else {
            TokenStream::new()
        };
        dispatch(&types, &n, id, format_ident!("{}", solver), m, args, &payload)
    };
    let link_receptance = link_solver("receptance", false, quote! { pose, w });
    let link_receptance_matrix = link_solver("receptance_matrix", false, quote! { pose, w });
    let link_point_receptance = link_solver("point_receptance", false, quote! { pose, w, at.s });
    let link_point_receptance_matrix =
        link_solver("point_receptance_matrix", false, quote! { pose, w, at.s });
    let link_natural_frequencies = link_solver("natural_frequencies", true, quote! { pose });
    let link_mode_shape = link_solver("mode_shape", false, quote! { pose, mode, at.s });
    let link_bending_mode = link_solver("bending_mode", false, quote! { pose, mode });
    let link_transmissibility = link_solver("transmissibility", false, quote! { pose, w });
    let link_modes = link_solver("link_modes", true, quote! { pose, link });
    let link_growth_rates = link_solver("growth_rates", false, quote! { pose, out });
    let link_steady_state = link_solver("steady_state", false, quote! { pose });
    Ok(quote! {
        #(#attrs)*
        #[doc = #struct_doc]
        #vis struct #name<T = f64> {
            #[doc(hidden)]
            __private: ::core::marker::PhantomData<T>,
            #payload_field
        }

        // Folded parameter values can be digits of a well-known constant (l = FRAC_PI_2).
        #[allow(clippy::approx_constant)]
        const _: () = {
            // The reports' literals, kept out of the documented constants: rustdoc would print
            // them, escaped, as the constants' values (and prints no value at all for a call).
            const __EQUATIONS: &str = #text;
            const __EQUATIONS_LATEX: &str = #tex;
            #derived

            impl<T: ::transflex::Real> ::transflex::Chain<#n> for #name<T> {
                type Scalar = T;
                type Derived = #chain_ty;
                fn steady_state(pose: #pose, payload: ::transflex::Payload<T>) -> ::core::result::Result<::transflex::SteadyState<#n, T>, ::transflex::Error> {
                    #steady_state(pose, payload)
                }
            }

            #value_impls

            impl #name {
                /// Number of links.
                pub const LINKS: usize = #n;
                #(#link_consts)*
                /// The derived equations of this chain (Unicode text), then its parameter values
                /// (rendered as mathematics in this type's documentation).
                pub const EQUATIONS: &'static str = ::core::convert::identity(__EQUATIONS);
                /// The derived equations of this chain in LaTeX, then its parameter values.
                pub const EQUATIONS_LATEX: &'static str = ::core::convert::identity(__EQUATIONS_LATEX);

            }

            /// The solvers, in the scalar `T` of the pose and frequency (`f64`, or `f32` for a
            /// single-precision FPU).
            impl<T: ::transflex::Real> #name<T> {
                #constructors

                /// Dynamic flexibility of the coupled chain: the tip's displacement along the last
                /// link, base motion included, per unit harmonic axial tip force at `w` rad/s, m/N
                /// (complex: Coriolis coupling and loss factors).
                #[inline(always)]
                pub fn receptance(&self, pose: #pose, w: T) -> #r_complex {
                    #receptance(pose, w, #payload)
                }
                #receptance_matrix
                /// Coupled chain: displacement of the point `at` along its link's axis, base
                /// motion included, per unit harmonic axial tip force at `w` rad/s, m/N.
                pub fn point_receptance(&self, pose: #pose, w: T, at: #point) -> #r_complex {
                    #point_receptance(pose, w, at, #payload)
                }
                /// Coupled chain, undamped, frozen pose: the lowest `M` natural frequencies, rad/s,
                /// ascending (`M <= transflex::MAX_MODES`, checked when the call is built).
                pub fn natural_frequencies<const M: usize>(&self, pose: #pose) -> #r_frequencies {
                    #natural_frequencies(pose, #payload)
                }
                /// Coupled chain, undamped, frozen pose: the lowest `M` eigenvalues `lambda = i w`
                /// of the oscillatory free vibrations (`Im lambda` the frequency, rad/s, ascending;
                /// `Re lambda > 0` a growing mode; `M <= transflex::MAX_MODES`).
                pub fn eigenvalues<const M: usize>(&self, pose: #pose) -> #r_eigenvalues {
                    #eigenvalues(pose, #payload)
                }
                /// Coupled chain, undamped, frozen pose: the lowest `M` free vibrations computed
                /// once, eigenvalues and mode shapes, to evaluate any mode anywhere
                /// (`M <= transflex::MAX_MODES`).
                pub fn modes<const M: usize>(&self, pose: #pose) -> ::core::result::Result<::transflex::Modes<#n, M, T>, ::transflex::Error> {
                    #modes(pose, #payload)
                }
                /// Coupled chain: mode `mode` (0 = lowest) at the point `at`, normalised as
                /// `transflex::Modes` says; one eigenvalue search per call (use `modes` to draw a shape).
                pub fn mode_shape(&self, pose: #pose, mode: usize, at: #point) -> #r_complex {
                    #mode_shape(pose, mode, at, #payload)
                }
                /// Coupled chain: growth rates (1/s, largest first) of the non-oscillatory modes
                /// (a free base's drift, diverging modes past a critical speed), written to the
                /// start of `out`; returns how many exist (`Error::TooManyRates` where `out` holds
                /// fewer).
                pub fn growth_rates(&self, pose: #pose, out: &mut [T]) -> #r_usize {
                    #growth_rates(pose, out, #payload)
                }
                /// The rigid rotation rate at the joint angles `angles` (rad; the chain turning as
                /// one) at which the first elastic mode diverges, rad/s: past it every
                /// frequency-domain solver but `growth_rates` refuses the pose, and the time
                /// domain's `Start::Steady`. (A free base also drifts at any nonzero rate:
                /// `growth_rates` reports it, `steady_state` refuses it.)
                pub fn critical_speed(&self, angles: &[T; #n]) -> #r_real {
                    #critical_speed(angles, #payload)
                }
                /// Coupled chain: the static deformation and axial force of every link under the
                /// steady motion (the transportation effect on the static configuration).
                pub fn steady_state(&self, pose: #pose) -> ::core::result::Result<::transflex::SteadyState<#n, T>, ::transflex::Error> {
                    #steady_state(pose, #payload)
                }

                /// Coupled chain in motion, from `t = 0` at `pose`: `M` trial functions per link,
                /// stepped in time along the joints' motion (see `transflex::Simulation`).
                pub fn simulation<const M: usize>(
                    &self,
                    pose: #pose,
                    start: ::transflex::Start<#n, M, T>,
                    damping: ::transflex::Damping<T>,
                ) -> ::core::result::Result<::transflex::Simulation<#n, M, Self>, ::transflex::Error> {
                    const {
                        ::core::assert!(M > 0, "`simulation::<M>` takes M >= 1 trial functions per link");
                        ::core::assert!(
                            #n * M <= ::transflex::MAX_UNKNOWNS,
                            "`simulation::<M>` takes at most transflex::MAX_UNKNOWNS unknowns (links times M)"
                        );
                    }
                    ::transflex::Simulation::new(pose, start, damping, #payload)
                }

                /// Decoupled model: tip displacement of `link` per unit axial force at its tip,
                /// harmonic at `w` rad/s, the link turning as an independent rod at its absolute rate.
                pub fn link_receptance(&self, pose: #pose, link: #link, w: T) -> #r_complex {
                    #link_receptance
                }
                /// Decoupled model: the tip receptance matrix of `link` at `w` rad/s, m/N: its
                /// tip's displacement along and across it per unit harmonic force along and across
                /// it, `[[along/along, along/across], [across/along, across/across]]` (the first
                /// entry is `link_receptance`). A link rigid in bending does not move across: its
                /// other entries are 0.
                pub fn link_receptance_matrix(&self, pose: #pose, link: #link, w: T) -> ::core::result::Result<[[::transflex::Complex<T>; 2]; 2], ::transflex::Error> {
                    #link_receptance_matrix
                }
                /// Decoupled model: displacement at the point `at` per unit axial force at the tip
                /// of its link.
                pub fn link_point_receptance(&self, pose: #pose, w: T, at: #point) -> #r_complex {
                    let link = at.link;
                    #link_point_receptance
                }
                /// Decoupled model: the point receptance matrix at `at`, m/N: the displacement
                /// there along and across its link per unit harmonic force along and across it at
                /// the link's tip, laid out as `link_receptance_matrix`'s (the first entry is
                /// `link_point_receptance`). A link rigid in bending does not move across: its
                /// other entries are 0.
                pub fn link_point_receptance_matrix(&self, pose: #pose, w: T, at: #point) -> ::core::result::Result<[[::transflex::Complex<T>; 2]; 2], ::transflex::Error> {
                    let link = at.link;
                    #link_point_receptance_matrix
                }
                /// Decoupled model: the lowest `M` natural frequencies of `link`, rad/s, ascending
                /// (`M <= transflex::MAX_MODES`).
                pub fn link_natural_frequencies<const M: usize>(&self, pose: #pose, link: #link) -> #r_frequencies {
                    #link_natural_frequencies
                }
                /// Decoupled model: the lowest `M` modes of `link`, computed once (`M <=
                /// transflex::MAX_MODES`): `shape(mode, at)` takes points of that link.
                pub fn link_modes<const M: usize>(&self, pose: #pose, link: #link) -> ::core::result::Result<::transflex::Modes<1, M, T>, ::transflex::Error> {
                    #link_modes
                }
                /// Decoupled model: mode `mode` (0 = lowest) of the point's link at the point,
                /// normalised to a tip value of 1 (which is `max |U|`); one search per call.
                pub fn link_mode_shape(&self, pose: #pose, mode: usize, at: #point) -> #r_complex {
                    let link = at.link;
                    #link_mode_shape
                }
                /// Decoupled model: mode `mode` (0 = lowest) of the bending `link` (declared with
                /// `I`), the rotating cantilever clamped at its joint: its frequency, its shape
                /// along and across the link and its shares of axial and bending energy
                /// (`Error::RigidInBending` for a link without `I`, whose modes
                /// `link_mode_shape` gives); one search per call.
                pub fn link_bending_mode(&self, pose: #pose, link: #link, mode: usize) -> ::core::result::Result<::transflex::BendingMode<T>, ::transflex::Error> {
                    #link_bending_mode
                }
                /// Decoupled model: the joint transmissibility of the bending `link` (declared
                /// with `I`) at `w`: its tip's displacement along and across it, in the frame
                /// turning at its steady rate, per unit harmonic angle of its joint, m/rad
                /// (`Error::RigidInBending` for a link without `I`).
                pub fn link_transmissibility(&self, pose: #pose, link: #link, w: T) -> ::core::result::Result<[::transflex::Complex<T>; 2], ::transflex::Error> {
                    #link_transmissibility
                }
                /// Decoupled model: growth rates (1/s, largest first) of `link`'s non-oscillatory
                /// modes, written to the start of `out`; returns how many exist
                /// (`Error::TooManyRates` where `out` holds fewer).
                pub fn link_growth_rates(&self, pose: #pose, link: #link, out: &mut [T]) -> #r_usize {
                    #link_growth_rates
                }
                /// Decoupled model: static deformation of `link` under its steady rotation.
                pub fn link_steady_state(&self, pose: #pose, link: #link) -> ::core::result::Result<::transflex::LinkSteadyState<T>, ::transflex::Error> {
                    #link_steady_state
                }
            }
        };
    })
}

/// The chain value's field, its value traits and its constructors. A chain without a payload is all in its type: it prints as its name, any two values
/// of it are equal whatever the scalar (no bound on `T`, which `derive` would add), and `new` is
/// `const`. A chain with one carries it (`m_p`, `J_p`): `new` gives the declared one,
/// `with_payload` another, checked.
fn value_items(
    chain: &Chain,
    name: &syn::Ident,
    name_text: &str,
    result: &dyn Fn(TokenStream) -> TokenStream,
) -> (TokenStream, TokenStream, TokenStream) {
    let phantom = quote! { __private: ::core::marker::PhantomData };
    let Some(declared) = &chain.payload else {
        let impls = quote! {
            impl<T> ::core::fmt::Debug for #name<T> {
                fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                    f.write_str(#name_text)
                }
            }
            impl<T> ::core::clone::Clone for #name<T> {
                fn clone(&self) -> Self {
                    *self
                }
            }
            impl<T> ::core::marker::Copy for #name<T> {}
            impl<T> ::core::default::Default for #name<T> {
                fn default() -> Self {
                    #name { #phantom }
                }
            }
            impl<T> ::core::cmp::PartialEq for #name<T> {
                fn eq(&self, _: &Self) -> bool {
                    true
                }
            }
            impl<T> ::core::cmp::Eq for #name<T> {}
        };
        let new = quote! {
            /// The chain (all of its data is in its type), solved in `T`.
            pub const fn new() -> Self {
                #name { #phantom }
            }
        };
        return (TokenStream::new(), impls, new);
    };
    let (mass, inertia) = (Literal::f64_unsuffixed(declared.mass), Literal::f64_unsuffixed(declared.inertia));
    // The last link, which the payload is measured against (`Real::HEAVIEST_BODY`).
    let last = &chain.links[chain.links.len() - 1].params;
    let (link_mass, link_length) =
        (Literal::f64_unsuffixed(last.rho * last.a * last.l), Literal::f64_unsuffixed(last.l));
    let field = quote! {
        /// The payload at the tip of the last link.
        payload: ::transflex::Payload<T>,
    };
    let impls = quote! {
        impl<T: ::core::fmt::Debug> ::core::fmt::Debug for #name<T> {
            fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                f.debug_struct(#name_text).field("payload", &self.payload).finish()
            }
        }
        impl<T: ::core::marker::Copy> ::core::clone::Clone for #name<T> {
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<T: ::core::marker::Copy> ::core::marker::Copy for #name<T> {}
        impl<T: ::transflex::Real> ::core::default::Default for #name<T> {
            fn default() -> Self {
                Self::new()
            }
        }
        impl<T: ::core::cmp::PartialEq> ::core::cmp::PartialEq for #name<T> {
            fn eq(&self, other: &Self) -> bool {
                self.payload == other.payload
            }
        }
    };
    let r_self = result(quote! { Self });
    let doc_new = format!(
        " The chain with its declared payload (`m = {}` kg, `J = {}` kg m²), solved in `T`.",
        declared.mass, declared.inertia
    );
    let constructors = quote! {
        #[doc = #doc_new]
        pub fn new() -> Self {
            #name {
                #phantom,
                payload: ::transflex::Payload { mass: T::from_f64(#mass), inertia: T::from_f64(#inertia) },
            }
        }
        /// The same chain carrying `payload` at the tip of its last link instead (its mass and
        /// inertia finite and >= 0: `Error::NonFinite` otherwise): the derived equations keep
        /// `m_p` and `J_p` as symbols, so nothing is rebuilt.
        pub fn with_payload(self, payload: ::transflex::Payload<T>) -> #r_self {
            ::core::result::Result::Ok(#name { payload: payload.checked_on(T::from_f64(#link_mass), T::from_f64(#link_length))?, ..self })
        }
        /// The payload as the solvers take it: at most `Real::HEAVIEST_BODY` times the last link
        /// in the scalar `T` (a declared one is checked in the scalar it is solved in).
        #[doc(hidden)]
        #[inline(always)]
        fn __payload(&self) -> ::core::result::Result<::transflex::Payload<T>, ::transflex::Error> {
            self.payload.checked_on(T::from_f64(#link_mass), T::from_f64(#link_length))
        }
        /// The payload at the tip of the last link.
        pub fn payload(&self) -> ::transflex::Payload<T> {
            self.payload
        }
    };
    (field, impls, constructors)
}

/// What is emitted after a compile error: the struct and its constructor, so that the user sees
/// the real error rather than a cascade of unresolved names.
pub fn fallback(decl_name: &syn::Ident, vis: &syn::Visibility, error: syn::Error) -> TokenStream {
    let e = error.to_compile_error();
    quote! {
        #e
        #vis struct #decl_name<T = f64> { __private: ::core::marker::PhantomData<T> }
        impl<T> #decl_name<T> {
            /// The chain (its declaration has errors).
            pub const fn new() -> Self { #decl_name { __private: ::core::marker::PhantomData } }
        }
        impl<T> ::core::fmt::Debug for #decl_name<T> {
            fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                f.write_str(::core::stringify!(#decl_name))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The identity check accepts the chain's own kinematics and refuses any factor off by a
    /// sign, a term or a part in a thousand.
    #[test]
    fn the_serial_factors_are_checked_against_the_derived_coefficients() {
        let src = "struct T { base: free, link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0), \
                   link(E = 210e9, rho = 7850.0, A = 4e-5, l = 0.6), link(E = 70e9, rho = 2700.0, A = 2e-5, l = 0.3) }";
        let (chain, d) = crate::derive_source(src).unwrap();
        assert!(serial_holds(&d.coupled, &chain));
        let corrupt = |f: &dyn Fn(&mut CoupledSystem)| {
            let mut sys = d.coupled.clone();
            f(&mut sys);
            serial_holds(&sys, &chain)
        };
        assert!(!corrupt(&|s| s.serial.motion[1][0] = -s.serial.motion[1][0].clone()));
        assert!(!corrupt(&|s| s.serial.motion[0][1] = Expr::num(1.001) * &s.serial.motion[0][1]));
        // The Coriolis term of the middle link dropped.
        assert!(!corrupt(&|s| {
            let [c0, _, c2] = powers_of_iw(&s.serial.motion[1][1]).unwrap();
            let iw = Expr::sym(Sym::ImagFreq);
            s.serial.motion[1][1] = c0 + c2 * iw.pow(2);
        }));
        assert!(!corrupt(&|s| s.serial.axis[2] = [s.serial.axis[2][1].clone(), s.serial.axis[2][0].clone()]));
        // A coefficient as derived that is not the product: a base load from an outer link.
        assert!(!corrupt(&|s| s.coefficients.base_load[0][2] = s.coefficients.base_load[2][0].clone()));
    }
}
