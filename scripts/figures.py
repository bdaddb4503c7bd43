#!/usr/bin/env python3
"""Regenerates the measured figures of docs/verification.md and docs/firmware.md from the
commands that print them, so that no figure is copied into the documents by hand.

    scripts/figures.py tests              run the test suite (--nocapture) and take its figures
    scripts/figures.py bench              run the benchmarks and take their medians and ratios
    scripts/figures.py firmware [OUTPUT]  take the firmware's costs (OUTPUT: what `cargo run
                                          --release` printed in examples/firmware; run it when
                                          not given) and the probes' flash from
                                          arm-none-eabi-size
    scripts/figures.py check              list the documents' figures and any without a value

A figure in a document is written `<!--fig NAME-->VALUE<!--/fig-->`: the commands above replace
VALUE with the figure NAME as measured. The tests print theirs as lines `figure NAME VALUE`
(tests/support/figures.rs); the benchmarks' names are divan's paths (`coupled/exact_3_links`,
medians) and the ratios defined in RATIOS; the firmware's are `firmware.<scalar>.<solver>.<what>`.
The firmware's cost table is written whole between `<!--table firmware-->` and `<!--/table-->`.
Figures the run did not produce keep their values, and are listed.
"""

import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOCS = [ROOT / "docs" / "verification.md", ROOT / "docs" / "firmware.md", ROOT / "README.md"]
FIGURE = re.compile(r"<!--fig ([^ >]+)-->(.*?)<!--/fig-->", re.S)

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
]

# Ratios of two benchmark medians: name, numerator, denominator.
RATIOS = [
    ("ratio.rod_receptance", "receptance/fixed_rod_receptance", "receptance/bare_closed_form"),
    ("ratio.rod_steady_state", "receptance/fixed_rod_steady_state", "receptance/fixed_rod_receptance"),
    ("ratio.three_link_transfer", "coupled/exact_3_links", "coupled/whole_system_3_links"),
    ("ratio.twelve_link_transfer", "coupled/exact_12_links", "coupled/whole_system_12_links"),
    ("ratio.two_link_rigid_search", "coupled/natural_frequencies_2_links/search_turning_rigidly",
     "coupled/natural_frequencies_2_links/turning_rigidly"),
    ("ratio.two_link_moving_search", "coupled/natural_frequencies_2_links/search_with_a_joint_rate",
     "coupled/natural_frequencies_2_links/with_a_joint_rate"),
    ("ratio.three_link_rigid_search", "coupled/natural_frequencies_3_links/search_turning_rigidly",
     "coupled/natural_frequencies_3_links/turning_rigidly"),
    ("ratio.three_link_moving_search", "coupled/natural_frequencies_3_links/search_with_joint_rates",
     "coupled/natural_frequencies_3_links/with_joint_rates"),
    ("ratio.shape_per_receptance", "coupled/mode_shape_per_point", "coupled/exact_2_links"),
    ("ratio.step_per_fe", "motion/step_2_links/exact", "motion/step_2_links/finite_elements"),
    ("ratio.step3_per_fe", "motion/step_3_links/exact", "motion/step_3_links/finite_elements"),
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
    out = run(["cargo", "test", "--workspace", "--", "--nocapture", "--test-threads", "2"])
    figures = {}
    for line in out.splitlines():
        m = re.match(r"\s*figure (\S+) (.+?)\s*$", line)
        if m:
            figures[m.group(1)] = m.group(2)
    return figures


def parse_divan(out, bench):
    """divan's tree of medians: `├─ name   fastest │ slowest │ median │ mean │ ...`."""
    figures, path = {}, []
    for line in out.splitlines():
        m = re.match(r"^([│ ]*)(?:[├╰]─ )?(\S+)\s+(?:│\s*)?([0-9.]+ [nµm]?s)?", line)
        if not m or "fastest" in line:
            continue
        depth = len(m.group(1).replace("│", " ")) // 3
        name = m.group(2)
        if name in ("│", "╰", "├") or name.startswith("Timer"):
            continue
        path = path[:depth] + [name]
        cells = [c.strip() for c in line.split("│")]
        times = [c for c in cells if re.fullmatch(r"[0-9.]+ [nµm]?s", c)]
        if len(times) >= 3:
            figures[f"{bench}/{'/'.join(path)}"] = times[2]
    return figures


def seconds(text):
    value, unit = text.split()
    return float(value) * {"ns": 1e-9, "µs": 1e-6, "ms": 1e-3, "s": 1.0}[unit]


def from_bench():
    figures = {}
    for bench in ["receptance", "coupled", "motion"]:
        figures.update(parse_divan(run(["cargo", "bench", "--bench", bench]), bench))
    for name, top, bottom in RATIOS:
        if top in figures and bottom in figures:
            figures[name] = f"{seconds(figures[top]) / seconds(figures[bottom]):.2f} ×"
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
        for doc in DOCS:
            for m in FIGURE.finditer(doc.read_text()):
                print(f"{doc.relative_to(ROOT)}: {m.group(1)} = {m.group(2)}")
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
