//! Reviewed snapshots of what `chain!` generates: the pretty-printed expansion and the derived
//! equations of the paper's fixed rod, free rod, two-link and three-link manipulators.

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

/// The struct documentation: markdown headings and a parameter table, every equation one line of
/// HTML (a MathML block that markdown passes through untouched).
fn documentation(input: TokenStream) -> String {
    let (chain, d) = transflex_codegen::derive_source(&input.to_string()).expect("derives");
    transflex_codegen::report::html(&chain, &d)
}

fn check_documentation(doc: &str) {
    assert!(doc.starts_with("# Derived equations\n"), "{doc}");
    let mut equations = 0;
    for line in doc.lines() {
        if line.starts_with("<div") {
            assert!(line.ends_with("</math></div>"), "one equation a line: {line}");
            assert_eq!(line.matches("<math display=\"block\">").count(), 1, "{line}");
            assert!(!line.contains("\\u{"), "{line}");
            equations += 1;
        } else {
            assert!(!line.contains("<math"), "math outside an equation line: {line}");
        }
    }
    assert!(equations > 20, "{equations} equations");
    for heading in
        ["## Chain", "## Link 1", "### Kinematics", "### Axial equation of motion", "## Coupled chain"]
    {
        assert!(doc.contains(&format!("\n{heading}\n")), "no {heading}");
    }
    assert!(doc.contains("| Link | E (Pa) |"), "parameter table");
}

#[test]
fn documentation_is_mathml_under_headings() {
    for chain in [fixed_rod(), free_rod(), two_link(), three_link()] {
        check_documentation(&documentation(chain));
    }
    let doc = documentation(three_link());
    assert!(doc.contains("| 1 (`upper`) | `70e9` | `2700.0` | `1e-4` | `1.0` | `0.002` |"), "{doc}");
    assert!(doc.contains("<msubsup><mi>E</mi><mn>1</mn><mo>*</mo></msubsup>"), "damped link 1");
}

#[test]
fn parameters_are_printed_as_declared() {
    let (chain, d) = transflex_codegen::derive_source(
        "struct P { link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.8), link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0 / 2.0) }",
    )
    .expect("derives");
    let text = transflex_codegen::report::text(&chain, &d);
    assert!(text.contains("l₁ = 0.8 m"), "{text}");
    assert!(text.contains("l₂ = 1.0 / 2.0 = 0.5 m"), "{text}");
    assert!(text.contains("η₂ = 0 (not declared)"), "{text}");
}

fn fixed_rod() -> TokenStream {
    quote! {
        /// The paper's rod fixed at the origin.
        pub struct FixedRod {
            base: fixed,
            link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        }
    }
}

fn free_rod() -> TokenStream {
    quote! {
        /// The paper's rod free to slide along its guide.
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

/// The paper's rod bending (`I = A^2 / 12` of its square section).
fn bending_rod() -> TokenStream {
    quote! {
        pub struct BendingRod {
            base: fixed,
            link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 1e-8 / 12.0),
        }
    }
}

#[test]
fn expansion_bending_rod() {
    insta::assert_snapshot!(expansion(bending_rod()));
}

#[test]
fn equations_bending_rod() {
    insta::assert_snapshot!(equations(bending_rod()));
}

#[test]
fn a_bending_link_documents_its_field() {
    let doc = documentation(bending_rod());
    check_documentation(&doc);
    assert!(doc.contains("\n### Bending in the link frame (decoupled model)\n"), "{doc}");
    assert!(doc.contains("| Link | E (Pa) | ρ (kg/m³) | A (m²) | l (m) | η | I (m⁴) |"), "{doc}");
    // A chain rigid in bending has no column for I.
    assert!(!documentation(fixed_rod()).contains("I (m⁴)"));
}

/// A two-link arm whose forearm bends, with a hub at its elbow and a payload at its tip.
fn gripper_arm() -> TokenStream {
    quote! {
        pub struct GripperArm {
            base: fixed,
            link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
            hub(m = 0.8, J = 2e-3),
            link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7, I = 3.6e-9 / 12.0),
            payload(m = 0.5, J = 1e-3),
        }
    }
}

#[test]
fn expansion_gripper_arm() {
    insta::assert_snapshot!(expansion(gripper_arm()));
}

#[test]
fn equations_gripper_arm() {
    insta::assert_snapshot!(equations(gripper_arm()));
}

#[test]
fn a_payload_and_a_hub_are_documented() {
    let doc = documentation(gripper_arm());
    check_documentation(&doc);
    assert!(doc.contains("\n### Payload at the tip (decoupled model)\n"), "{doc}");
    assert!(doc.contains("carries a payload of mass m_p = `0.5` kg"), "{doc}");
    assert!(doc.contains("A hub at the tip of link 1 (the joint of links 1 and 2): mass `0.8` kg"), "{doc}");
}
