//! The firmware's values against the host's: `examples/firmware` runs on a Cortex-M4F under
//! QEMU (`.ci/run` builds and runs it and passes its output in `TRANSFLEX_FIRMWARE_OUTPUT`);
//! every value it printed must equal the host's computation of the same list (the same code,
//! `examples/firmware/src/chains.rs`) to 1e-12 relative. The target does f64 in software and its
//! float functions are `libm`'s, the host's are `std`'s.

include!("../examples/firmware/src/chains.rs");

/// `(quantity, value)` lines of the firmware's output, and whether it finished.
fn firmware_output(text: &str) -> (Vec<(String, f64)>, bool) {
    let values = text
        .lines()
        .filter_map(|line| line.strip_prefix("f64 "))
        .map(|rest| {
            let (name, value) = rest.split_once(' ').expect("`f64 <name> <value>`");
            (name.to_string(), value.parse().expect("a number"))
        })
        .collect();
    (values, text.lines().any(|l| l == "done"))
}

#[test]
#[ignore = "needs the firmware's output from QEMU: `.ci/run` sets TRANSFLEX_FIRMWARE_OUTPUT"]
fn every_value_printed_by_the_firmware_is_the_hosts() {
    let path =
        std::env::var("TRANSFLEX_FIRMWARE_OUTPUT").expect("TRANSFLEX_FIRMWARE_OUTPUT: the firmware's output");
    let text = std::fs::read_to_string(&path).expect("the firmware's output file");
    let (target, finished) = firmware_output(&text);
    assert!(finished, "the firmware did not finish:\n{text}");
    let mut host = Vec::new();
    values(&mut |name, x| host.push((name.to_string(), x))).unwrap();
    assert_eq!(
        target.len(),
        host.len(),
        "the firmware printed {} values, the host computes {}",
        target.len(),
        host.len()
    );
    let mut worst = 0.0f64;
    for (i, ((name, got), (want_name, want))) in target.iter().zip(&host).enumerate() {
        assert_eq!(name, want_name, "value {i}");
        // A complex value's parts are compared against its modulus.
        let scale = match name.rsplit_once('.') {
            Some((_, "re")) => host[i].1.hypot(host[i + 1].1),
            Some((_, "im")) => host[i - 1].1.hypot(host[i].1),
            _ => want.abs(),
        };
        let error = (got - want).abs() / scale;
        worst = worst.max(error);
        assert!(error <= 1e-12, "{name} (value {i}): target {got:e}, host {want:e}, relative {error:.1e}");
    }
    eprintln!(
        "firmware (Cortex-M4F, f64) against host: {} values, worst relative difference {worst:.1e}",
        host.len()
    );
}
