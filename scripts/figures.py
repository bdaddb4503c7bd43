#!/usr/bin/env python3
"""Regenerates the measured figures of docs/verification.md and docs/firmware.md from the
commands that print them, so that no figure is copied into the documents by hand.

    scripts/figures.py tests              run the test suite (--nocapture) and take its figures
                                          (with TRANSFLEX_FIRMWARE_OUTPUT set, as `.ci/run` sets
                                          it, the ignored firmware comparison too)
    scripts/figures.py bench              run the benchmarks and take their medians and ratios
    scripts/figures.py firmware [OUTPUT]  take the firmware's costs (OUTPUT: what `cargo run
                                          --release` printed in examples/firmware; run it when
                                          not given) and the probes' flash from
                                          arm-none-eabi-size
    scripts/figures.py check              list the documents' figures by the command that
                                          measures them, and any without a value

A figure in a document is written `<!--fig NAME-->VALUE<!--/fig-->`: the commands above replace
VALUE with the figure NAME as measured. The tests print theirs as lines `figure NAME VALUE`
(tests/support/figures.rs; dotted names, `closed_forms.fixed_rod_receptance.worst`). The
benchmarks' names are divan's paths, `<bench>/<module>/<function>` (the bench target, the
function's module in it if any, the function: `coupled/first_three_frequencies_2_links/
counted_turning_rigidly`), each the median as divan prints it, `...:fastest` its fastest sample;
and the ratios and per-link times defined in RATIOS, from the same run. The firmware's are
`firmware.<scalar>.<solver>.<what>`. The firmware's cost table is written whole between
`<!--table firmware-->` and `<!--/table-->`. Figures the run did not produce keep their values,
and are listed.
"""

import math
import os
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOCS = [ROOT / "docs" / "verification.md", ROOT / "docs" / "firmware.md", ROOT / "README.md"]
# A figure's value holds no comment: a marker left open cannot swallow the text up to the next.
FIGURE = re.compile(r"<!--fig ([^ >]+)-->((?:(?!<!--).)*?)<!--/fig-->", re.S)

# The firmware's table: a row's label, its solver as the firmware prints it, and the flash
# probes of its f64 and f32 builds (`None`: none; a text in parentheses: that text instead; a
# probe's name may be followed by a note).
FIRMWARE_ROWS = [
    ("two-link `receptance`", "two.receptance", "flash_two_receptance", "flash_two_receptance_f32"),
    ("three-link `receptance`", "three.receptance", "flash_three_receptance", None),
    ("two-link `link_receptance` (decoupled, one rod)", "two.link_receptance", "flash_two_link_receptance", None),
    ("two-link `natural_frequencies::<3>`, turning rigidly (counted)", "two.natural_frequencies_3",
     "flash_two_natural_frequencies", "flash_two_natural_frequencies_f32"),
    ("three-link `natural_frequencies::<3>`, turning rigidly (counted)", "three.natural_frequencies_3",
     "flash_three_natural_frequencies", None),
    ("two-link `natural_frequencies::<3>`, joint rates (followed, certified)", "two.natural_frequencies_3.moving",
     "(same)", "(same)"),
    ("three-link `natural_frequencies::<3>`, joint rates (followed, certified)", "three.natural_frequencies_3.moving",
     "(same)", "(same)"),
    ("two-link `link_natural_frequencies::<3>` (one rod, closed form)", "two.link_natural_frequencies_3", None, None),
    ("two-link `modes::<3>`", "two.modes_3", "flash_two_modes (with one `shape`)", None),
    ("`Modes::shape`, one value", "two.modes_3.shape", None, None),
    ("two-link `steady_state`", "two.steady_state", "flash_two_steady_state", "flash_two_steady_state_f32"),
    ("three-link `steady_state`", "three.steady_state", "flash_three_steady_state", None),
    ("two-link `Simulation::step`, 4 trial functions per link, mid-move", "two.simulation.step",
     "flash_two_simulation_step", "flash_two_simulation_step_f32 (with `new`)"),
    ("bending rod `natural_frequencies::<3>`, turning at 30 rad/s (counted)", "bend.natural_frequencies_3",
     None, None),
    ("bending rod `receptance`, turning at 30 rad/s", "bend.receptance", None, None),
    ("bending rod `steady_state`, turning at 30 rad/s and accelerating (static bending)", "bend.steady_state",
     None, None),
    ("bending rod `link_transmissibility`, turning at 30 rad/s", "bend.transmissibility", None, None),
    ("bending rod `link_bending_mode` (second mode) with one shape value, turning at 30 rad/s", "bend.mode",
     None, None),
    ("bending rod carrying a part set at run time (`with_payload`), `natural_frequencies::<3>` at 30 rad/s",
     "bend.payload.natural_frequencies_3", None, None),
    ("two-link arm with an elbow motor and the part, `natural_frequencies::<3>`, turning rigidly (coupled, "
     "general path)", "gripper.natural_frequencies_3", None, None),
    ("two-link arm whose links both bend, with an elbow motor and the part, `natural_frequencies::<3>`, "
     "turning at 8 rad/s (coupled chain of bending links, counted)", "flex.natural_frequencies_3", None, None),
    ("the same, `receptance_matrix`", "flex.receptance_matrix", None, None),
]

# The benchmarks, in this order, each run once with these arguments (the receptance's rows take
# nanoseconds to a microsecond: more and larger samples).
BENCHES = [
    ("receptance", ["--sample-size", "512", "--sample-count", "200"]),
    ("coupled", []),
    ("motion", []),
    ("bending", []),
]

# Figures derived from the medians of one run: name, numerator, denominator, significant digits.
# A denominator that is a path makes a ratio (`0.49 ×`); one that is a number divides the time
# (`130 ns`, a time per link).
RATIOS = [
    # One rod (benches/receptance.rs).
    ("ratio.rod_receptance", "receptance/generated_receptance", "receptance/closed_form_real", 2),
    ("ratio.rod_receptance.fastest", "receptance/generated_receptance:fastest",
     "receptance/closed_form_real:fastest", 3),
    ("ratio.rod_damped_receptance", "receptance/generated_damped_receptance", "receptance/closed_form_damped", 2),
    ("ratio.rod_steady_state", "receptance/steady_state/generated_steady_state",
     "receptance/steady_state/generated_one_receptance", 3),
    ("ratio.rod_steady_state.fastest", "receptance/steady_state/generated_steady_state:fastest",
     "receptance/steady_state/generated_one_receptance:fastest", 3),
    ("ratio.rod_steady_state_per_root_force", "receptance/steady_state/generated_steady_state",
     "receptance/steady_state/closed_form_root_force", 2),
    # Chains (benches/coupled.rs).
    ("ratio.three_link_transfer", "coupled/exact_3_links", "coupled/whole_system_receptance/exact_3_links", 2),
    ("ratio.twelve_link_transfer", "coupled/exact_12_links", "coupled/whole_system_receptance/exact_12_links", 2),
    ("coupled/exact_2_links:per_link", "coupled/exact_2_links", 2, 3),
    ("coupled/exact_3_links:per_link", "coupled/exact_3_links", 3, 3),
    ("coupled/exact_6_links:per_link", "coupled/exact_6_links", 6, 3),
    ("coupled/exact_12_links:per_link", "coupled/exact_12_links", 12, 3),
    ("ratio.fe_receptance_3_links", "coupled/finite_elements_3_links_4_per_link", "coupled/exact_3_links", 2),
    ("ratio.two_link_rigid_search", "coupled/first_three_frequencies_2_links/search_turning_rigidly",
     "coupled/first_three_frequencies_2_links/counted_turning_rigidly", 3),
    ("ratio.two_link_moving_search", "coupled/first_three_frequencies_2_links/search_with_a_joint_rate",
     "coupled/first_three_frequencies_2_links/followed_with_a_joint_rate", 3),
    ("ratio.three_link_rigid_search", "coupled/first_ten_frequencies_3_links/search_turning_rigidly",
     "coupled/first_ten_frequencies_3_links/counted_turning_rigidly", 3),
    ("ratio.three_link_moving_search", "coupled/first_ten_frequencies_3_links/search_with_joint_rates",
     "coupled/first_ten_frequencies_3_links/followed_with_joint_rates", 3),
    ("ratio.shape_per_receptance", "coupled/mode_shapes_2_links/computed_once_then_per_point",
     "coupled/mode_shapes_2_links/receptance", 2),
    ("ratio.growth_rates_per_scan", "coupled/growth_rates_2_links/counted_past_the_critical_speed",
     "coupled/growth_rates_2_links/scan_past_the_critical_speed", 2),
    ("ratio.growth_rates_per_scan.joint_rate", "coupled/growth_rates_2_links/counted_past_it_with_a_joint_rate",
     "coupled/growth_rates_2_links/scan_past_it_with_a_joint_rate", 2),
    ("ratio.growth_rates_3_links_per_scan.fixed", "coupled/growth_rates_3_links/fixed_base_times_critical/10",
     "coupled/growth_rates_3_links/scan_fixed_base_at_ten_times", 2),
    ("ratio.growth_rates_3_links_per_scan.free", "coupled/growth_rates_3_links/free_base_times_critical/10",
     "coupled/growth_rates_3_links/scan_free_base_at_ten_times", 2),
    # A bending link and a payload (benches/bending.rs).
    ("ratio.payload_runtime.frequencies", "bending/payload/frequencies_6_runtime",
     "bending/payload/frequencies_6_declared", 3),
    ("ratio.payload_runtime.receptance_matrix", "bending/payload/receptance_matrix_runtime",
     "bending/payload/receptance_matrix_declared", 3),
    ("ratio.payload_runtime.rod_receptance", "bending/payload/rod_receptance_runtime",
     "bending/payload/rod_receptance_declared", 3),
    ("ratio.payload_cost.frequencies", "bending/payload/frequencies_6_declared", "bending/payload/frequencies_6_none", 3),
    ("ratio.payload_cost.rod_receptance", "bending/payload/rod_receptance_declared",
     "bending/payload/rod_receptance_none", 2),
    ("ratio.bending_transmissibility_per_fe", "bending/transmissibility/6",
     "bending/finite_elements_transmissibility_24/6", 2),
    ("ratio.bending_mode_per_fe", "bending/mode_shape_and_energy_shares/6", "bending/finite_elements_mode_24/6", 2),
    ("ratio.bending_chain_receptance_per_fe", "bending/chain/tip_receptance_matrix_2_links",
     "bending/chain/finite_elements_receptance_30", 2),
    ("ratio.bending_chain_receptance_turning_per_rest", "bending/chain/tip_receptance_matrix_2_links",
     "bending/chain/tip_receptance_matrix_2_links_at_rest", 2),
    # The time step (benches/motion.rs).
    ("ratio.step_2_links_per_fe", "motion/step_2_links_4_per_link", "motion/finite_elements_2_links_2_per_link", 2),
    ("ratio.step_3_links_per_fe", "motion/step_3_links_4_per_link", "motion/finite_elements_3_links_2_per_link", 2),
    ("ratio.step_2_links_per_fe_solve", "motion/step_2_links_4_per_link",
     "motion/finite_elements_2_links_2_per_link_solve_only", 2),
]


def spaced(n):
    """An integer with thin spaces between groups of three digits, as the documents write it."""
    return f"{n:,}".replace(",", " ")


def run(command, cwd=ROOT):
    print("$", " ".join(command), file=sys.stderr)
    done = subprocess.run(command, cwd=cwd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.stderr.write(done.stdout[-4000:] + done.stderr[-4000:])
        sys.exit(f"{' '.join(command)} failed")
    return done.stdout + done.stderr


def substitute(figures):
    """Writes every figure into the documents; returns the names of those left without one."""
    missing = set()
    for doc in DOCS:
        text = doc.read_text()

        def replace(m):
            name = m.group(1)
            if name not in figures:
                missing.add(name)
                return m.group(0)
            return f"<!--fig {name}-->{figures[name]}<!--/fig-->"

        new = FIGURE.sub(replace, text)
        if new != text:
            doc.write_text(new)
            print(f"updated {doc.relative_to(ROOT)}", file=sys.stderr)
    return missing


def from_tests():
    command = ["cargo", "test", "--workspace", "--", "--nocapture", "--test-threads", "2"]
    if os.environ.get("TRANSFLEX_FIRMWARE_OUTPUT"):
        command.append("--include-ignored")
    out = run(command)
    figures = {}
    for line in out.splitlines():
        m = re.match(r"\s*figure (\S+) (.+?)\s*$", line)
        if m:
            figures[m.group(1)] = m.group(2)
    return figures


TIME = r"[0-9.]+ (?:ps|ns|µs|μs|ms|s)"


def parse_divan(out, bench):
    """divan's tree: a header `<bench>  fastest │ slowest │ median │ mean │ samples │ iters`, then
    one line per module or function, `├─ name  1.25 µs │ 3.123 µs │ 1.259 µs │ 1.484 µs │ 10 │ 100`
    (a module's cells empty), indented by three characters (`│  ` or spaces) per level. Returns
    `<bench>/<path>` -> the median and `<bench>/<path>:fastest` -> the fastest sample."""
    figures, path = {}, []
    for line in out.splitlines():
        m = re.match(r"^((?:│  |   )*)[├╰]─ (\S+)(.*)$", line)
        if not m:
            continue
        depth = len(m.group(1)) // 3
        path = path[:depth] + [m.group(2)]
        cells = [c.strip() for c in m.group(3).split("│")]
        if len(cells) >= 4 and all(re.fullmatch(TIME, c) for c in cells[:4]):
            name = f"{bench}/{'/'.join(path)}"
            figures[name] = cells[2]
            figures[f"{name}:fastest"] = cells[0]
    return figures


def seconds(text):
    value, unit = text.split()
    return float(value) * {"ps": 1e-12, "ns": 1e-9, "µs": 1e-6, "μs": 1e-6, "ms": 1e-3, "s": 1.0}[unit]


def significant(x, digits):
    """`x` to `digits` significant digits, trailing zeros kept (0.050); from 10^(digits - 1) on,
    whole (443)."""
    if x == 0 or not math.isfinite(x):
        return f"{x:g}"
    decimals = max(0, digits - 1 - math.floor(math.log10(abs(x))))
    return f"{x:.{decimals}f}"


def duration(s, digits):
    """A time in the unit that puts it between 1 and 1000, as divan prints one."""
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if s >= scale:
            return f"{significant(s / scale, digits)} {unit}"
    return f"{significant(s / 1e-12, digits)} ps"


def derived(figures):
    """The RATIOS of the medians in `figures`."""
    out = {}
    for name, top, bottom, digits in RATIOS:
        if top not in figures or (isinstance(bottom, str) and bottom not in figures):
            continue
        if isinstance(bottom, str):
            out[name] = f"{significant(seconds(figures[top]) / seconds(figures[bottom]), digits)} ×"
        else:
            out[name] = duration(seconds(figures[top]) / bottom, digits)
    return out


def from_bench():
    figures = {}
    for bench, args in BENCHES:
        command = ["cargo", "bench", "--bench", bench] + (["--", *args] if args else [])
        figures.update(parse_divan(run(command), bench))
    figures.update(derived(figures))
    return figures


def from_firmware(output):
    firmware = ROOT / "examples" / "firmware"
    if output is None:
        text = run(["cargo", "run", "--release"], cwd=firmware)
    else:
        text = pathlib.Path(output).read_text()
    costs = {}
    for line in text.splitlines():
        m = re.match(r"cost (f64|f32) (\S+) instructions (\d+) stack (\d+)", line)
        if m:
            costs[(m.group(1), m.group(2))] = (int(m.group(3)), int(m.group(4)))
    probes = sorted(p.stem for p in (firmware / "src" / "bin").glob("flash_*.rs"))
    run(["cargo", "build", "--release", "--bins"], cwd=firmware)
    release = firmware / "target" / "thumbv7em-none-eabihf" / "release"
    sizes = {}
    for line in run(["arm-none-eabi-size", "transflex-firmware", *probes], cwd=release).splitlines()[1:]:
        cells = line.split()
        sizes[cells[-1]] = int(cells[0])
    baseline = sizes["flash_baseline"]

    def flash(probe):
        if probe is None:
            return "–"
        if probe.startswith("("):
            return probe
        name, _, note = probe.partition(" ")
        return (spaced(sizes[name] - baseline) + " " + note).strip()

    rows = [
        "| solver | f64 instructions | f32 instructions | f64 / f32 | stack f64 / f32, bytes | flash f64 / f32, bytes |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    figures = {"firmware.flash.baseline": spaced(baseline), "firmware.flash.whole": spaced(sizes["transflex-firmware"])}
    for probe, size in sizes.items():
        figures[f"firmware.flash.{probe}"] = spaced(size - baseline)
    for label, solver, flash64, flash32 in FIRMWARE_ROWS:
        (i64, s64), (i32, s32) = costs[("f64", solver)], costs[("f32", solver)]
        rows.append(
            f"| {label} | {spaced(i64)} | {spaced(i32)} | {i64 / i32:.1f} | {spaced(s64)} / {spaced(s32)} "
            f"| {flash(flash64)} / {flash(flash32)} |"
        )
        for scalar, (i, s) in (("f64", (i64, s64)), ("f32", (i32, s32))):
            figures[f"firmware.{scalar}.{solver}.instructions"] = spaced(i)
            figures[f"firmware.{scalar}.{solver}.stack"] = spaced(s)
            # At one instruction a cycle of a 168 MHz Cortex-M4F.
            us = i / 168.0
            figures[f"firmware.{scalar}.{solver}.at_168_mhz"] = f"{us:.0f} µs" if us < 1000 else f"{us / 1000:.2g} ms"
        figures[f"firmware.ratio.{solver}"] = f"{i64 / i32:.1f}"
    doc = ROOT / "docs" / "firmware.md"
    text = doc.read_text()
    table = "<!--table firmware-->\n" + "\n".join(rows) + "\n<!--/table-->"
    text = re.sub(r"<!--table firmware-->.*?<!--/table-->", lambda _: table, text, flags=re.S)
    doc.write_text(text)
    return figures


def kind(name):
    """Which command measures the figure `name`."""
    if name.startswith("firmware."):
        return "firmware"
    if "/" in name or name.startswith("ratio."):
        return "bench"
    return "tests"


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in ("tests", "bench", "firmware", "check"):
        sys.exit(__doc__)
    what = sys.argv[1]
    if what == "check":
        found = []
        for doc in DOCS:
            for m in FIGURE.finditer(doc.read_text()):
                found.append((kind(m.group(1)), str(doc.relative_to(ROOT)), m.group(1), m.group(2)))
        for command in ("tests", "bench", "firmware"):
            names = {name for k, _, name, _ in found if k == command}
            print(f"== {command}: {len(names)} figures")
            for k, doc, name, value in found:
                if k == command:
                    print(f"{doc}: {name} = {value}")
        values = {}
        for _, doc, name, value in found:
            values.setdefault(name, set()).add(value)
        for name, seen in sorted(values.items()):
            if "" in {v.strip() for v in seen}:
                print(f"no value: {name}", file=sys.stderr)
            elif len(seen) > 1:
                print(f"unlike values of {name}: {sorted(seen)}", file=sys.stderr)
        return
    figures = {"tests": from_tests, "bench": from_bench}.get(what, lambda: None)()
    if what == "firmware":
        figures = from_firmware(sys.argv[2] if len(sys.argv) > 2 else None)
    missing = substitute(figures)
    left = sorted(n for n in missing if kind(n) == what)
    for name in left:
        print(f"no figure {name} in this run", file=sys.stderr)


if __name__ == "__main__":
    main()
