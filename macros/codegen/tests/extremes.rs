//! Valid but extreme magnitudes: every parameter passes validation on its own, yet a derived
//! constant (`E A`, `rho / E`, `sqrt(E / rho)`, a folded coupled coefficient) overflows or
//! underflows `f64`. The macro must answer with a compile error naming those parameters, never
//! panic, and expand normally as long as every derived constant is finite.

use std::str::FromStr;

use proc_macro2::TokenStream;

/// Expands `link(...)` lists and returns the compile error messages (empty when none).
fn errors(links: &str) -> Vec<String> {
    errors_on("fixed", links)
}

/// [`errors`] with the base `base`.
fn errors_on(base: &str, links: &str) -> Vec<String> {
    let src = format!("pub struct Arm {{ base: {base}, {links} }}");
    let tokens = TokenStream::from_str(&src).unwrap();
    let out = std::panic::catch_unwind(|| transflex_codegen::expand(tokens))
        .unwrap_or_else(|_| panic!("the macro panicked on {links}"));
    let text = out.to_string();
    text.split("compile_error !")
        .skip(1)
        .map(|rest| rest.split('"').nth(1).unwrap_or_default().to_string())
        .collect()
}

#[test]
fn overflowing_derived_constants_are_errors_on_their_parameters() {
    let cases = [
        ("link(E = 1e200, rho = 2700.0, A = 1e200, l = 1.0)", "E A", &["`E`", "`A`"][..]),
        ("link(E = 1e-300, rho = 1e300, A = 1e-4, l = 1.0)", "", &["`E`", "`rho`"][..]),
        ("link(E = 1e300, rho = 1e-300, A = 1e-4, l = 1.0)", "", &["`E`", "`rho`"][..]),
        ("link(E = 1e-300, rho = 1e-300, A = 1e-300, l = 1e-300)", "E A", &["`E`", "`A`"][..]),
        (
            "link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0), link(E = 1e-300, rho = 1e300, A = 1e-4, l = 0.5)",
            "",
            &["link 2"][..],
        ),
        // A link so long that its lowest frequency (8e-297 rad/s) squared underflows: every
        // solver, computing in `w^2`, would be meaningless.
        (
            "link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1e300)",
            "lowest frequency",
            &["`l`", "`E`", "`rho`"][..],
        ),
        (
            "link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0), link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1e300)",
            "lowest frequency",
            &["`l`"][..],
        ),
    ];
    for (links, constant, named) in cases {
        let messages = errors(links);
        assert!(!messages.is_empty(), "no error for {links}");
        for m in &messages {
            assert!(m.contains("not representable") && m.contains(constant), "{links}: {m}");
            for name in named {
                assert!(m.contains(name), "{links}: {m} does not name {name}");
            }
        }
    }
}

#[test]
fn large_but_finite_magnitudes_expand() {
    for links in [
        "link(E = 1e150, rho = 1e140, A = 1e-100, l = 1e3)",
        "link(E = 1e-50, rho = 1e-60, A = 1e100, l = 1e-3)",
        "link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1e-6, eta = 1e6)",
    ] {
        assert_eq!(errors(links), Vec::<String>::new(), "{links}");
    }
}

#[test]
fn random_magnitudes_never_panic() {
    // SplitMix64: every parameter between 1e-300 and 1e300, so that some products overflow.
    let mut state = 0x5eed_u64;
    let mut next = || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        (z ^ (z >> 31)) as f64 / u64::MAX as f64
    };
    let mut magnitude = || format!("1e{}", (600.0 * next() - 300.0).round());
    for _ in 0..40 {
        let links = format!(
            "link(E = {}, rho = {}, A = {}, l = {}), link(E = {}, rho = {}, A = {}, l = {})",
            magnitude(),
            magnitude(),
            magnitude(),
            magnitude(),
            magnitude(),
            magnitude(),
            magnitude(),
            magnitude()
        );
        let _ = errors(&links); // an error or code; a panic fails inside `errors`
        let spring = format!("spring(k = {})", magnitude());
        let _ = errors_on(&spring, &links);
    }
}

#[test]
fn extreme_base_springs_expand() {
    let link = "link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0)";
    for k in ["1e300", "1.7976931348623157e308"] {
        assert_eq!(errors_on(&format!("spring(k = {k})"), link), Vec::<String>::new(), "{k}");
    }
    // A subnormal stiffness is refused on its token; one too soft to tell from a free base too.
    let messages = errors_on("spring(k = 5e-324)", link);
    assert!(messages.len() == 1 && messages[0].contains("`k`"), "{messages:?}");
    let messages = errors_on("spring(k = 1e-300)", link);
    assert!(messages.len() == 1 && messages[0].contains("`base: free`"), "{messages:?}");
}
