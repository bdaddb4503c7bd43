//! Every compile-time diagnostic of `chain!`, with its committed `.stderr`.

#[test]
fn diagnostics() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
