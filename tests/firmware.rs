//! The firmware's values against the host's: `examples/firmware` runs on a Cortex-M4F under
//! QEMU (`.ci/run` builds and runs it and passes its output in `TRANSFLEX_FIRMWARE_OUTPUT`);
//! every value it printed in f64 must equal the host's computation of the same list (the same
//! code, `examples/firmware/src/chains.rs`) to 1e-12 relative, and every value it printed in f32
//! the host's f64 one within the documented accuracy of single precision (docs/verification.md:
//! eigenvalues 1e-5, receptances away from resonances and steady states 1e-4).

#[path = "support/figures.rs"]
mod figures;

use figures::figure;

include!("../examples/firmware/src/chains.rs");

/// `(quantity, value)` lines of the firmware's output in one scalar (`"f64"`, `"f32"`), and
/// whether it finished.
fn firmware_output(text: &str, scalar: &str) -> (Vec<(String, f64)>, bool) {
    let prefix = format!("{scalar} ");
    let values = text
        .lines()
        .filter_map(|line| line.strip_prefix(prefix.as_str()))
        .map(|rest| {
            let (name, value) = rest.split_once(' ').expect("`<scalar> <name> <value>`");
            (name.to_string(), value.parse().expect("a number"))
        })
        .collect();
    (values, text.lines().any(|l| l == "done"))
}

/// The largest relative difference of `target` from `host`, each value checked against its
/// tolerance: `tolerance(name)`. A complex value's parts are compared against its modulus.
fn compare(target: &[(String, f64)], host: &[(String, f64)], tolerance: impl Fn(&str) -> f64) -> f64 {
    assert_eq!(
        target.len(),
        host.len(),
        "the firmware printed {} values, the host computes {}",
        target.len(),
        host.len()
    );
    let mut worst = 0.0f64;
    for (i, ((name, got), (want_name, want))) in target.iter().zip(host).enumerate() {
        assert_eq!(name, want_name, "value {i}");
        let scale = match name.rsplit_once('.') {
            Some((_, "re")) => host[i].1.hypot(host[i + 1].1),
            Some((_, "im")) => host[i - 1].1.hypot(host[i].1),
            _ => want.abs(),
        };
        let error = (got - want).abs() / scale;
        worst = worst.max(error);
        assert!(
            error <= tolerance(name),
            "{name} (value {i}): target {got:e}, host {want:e}, relative {error:.1e}"
        );
    }
    worst
}

#[test]
#[ignore = "needs the firmware's output from QEMU: `.ci/run` sets TRANSFLEX_FIRMWARE_OUTPUT"]
fn every_value_printed_by_the_firmware_is_the_hosts() {
    let path =
        std::env::var("TRANSFLEX_FIRMWARE_OUTPUT").expect("TRANSFLEX_FIRMWARE_OUTPUT: the firmware's output");
    let text = std::fs::read_to_string(&path).expect("the firmware's output file");
    let (double, finished) = firmware_output(&text, "f64");
    assert!(finished, "the firmware did not finish:\n{text}");
    let (single, _) = firmware_output(&text, "f32");
    let mut host = Vec::new();
    values::<f64>(&mut |name, x| host.push((name.to_string(), x))).unwrap();
    let worst_double = compare(&double, &host, |_| 1e-12);
    let worst_single = compare(&single, &host, |name| if name.contains("eigenvalue") { 1e-5 } else { 1e-4 });
    eprintln!(
        "firmware (Cortex-M4F) against host: {} values; f64 worst relative difference {worst_double:.1e}, f32 (against the host's f64) {worst_single:.1e}",
        host.len()
    );
    figure("firmware_against_host.values", host.len());
    figure("firmware_against_host.f64.worst", figures::error(worst_double));
    figure("firmware_against_host.f32.worst", format!("{worst_single:.1e}"));
}
