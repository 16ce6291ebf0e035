"""README.md's benchmark table, rendered from the benchmarks' own output.

Three sources, each saved as JSON under benches/results/ so that the table can be rendered
again (and checked) without re-running them:

- bench.json: ``gearkv bench --json`` (the rated case as given, on the pair law, and the same
  case on the lumped law);
- criterion.json: the medians (ns) of the criterion benches of gearmesh-model, gearmesh-fmu and
  gear-engineering, read from target/criterion/*/new/{benchmark,estimates}.json;
- scipy.json: ``python benches/compare_scipy.py --json`` (needs scipy).

    python benches/table.py --run      # run all three (minutes), save them, rewrite README.md
    python benches/table.py --collect  # save criterion's last results and rewrite README.md
    python benches/table.py            # rewrite README.md from the saved results
    python benches/table.py --check    # exit 1 if README.md's table is not what they render

Only the lines between ``<!-- bench-table:begin -->`` and ``<!-- bench-table:end -->`` are
written. This formats numbers; it computes nothing of the physics.
"""
import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benches" / "results"
BEGIN, END = "<!-- bench-table:begin -->", "<!-- bench-table:end -->"
GEARKV = os.environ.get("GEARKV") or str(ROOT / "target" / "release" / "gearkv")
CRITERION_CRATES = ["gearmesh-model", "gearmesh-fmu", "gear-engineering"]

# Criterion benches quoted, by their full id: (what, command).
STEP_24_6 = "internal step, 24+6 harmonics, backlash+runouts+pitch of both gears"
CRITERION_ROWS = [
    (f"{STEP_24_6}, lumped law",
     "one internal RK4 step, lumped law, 24 stiffness + 6 TE harmonics, backlash, both runouts, pitch deviations of both gears (20 µs communication steps)",
     "cargo bench -p gearmesh-model"),
    (f"{STEP_24_6}, pair law",
     "the same on the tooth-pair-resolved law (εα 1.6, 65-sample k_pair, tip relief; its event location included)",
     "cargo bench -p gearmesh-model"),
    (f"{STEP_24_6}, lumped law, lateral DOFs and friction",
     "the lumped-law step with lateral DOFs (1e9 N/m supports) and flank friction (μ 0.06)",
     "cargo bench -p gearmesh-model"),
    ("internal step, 32+32 harmonics, backlash+runouts+pitch, tabulated",
     "one internal RK4 step at 32 + 32 harmonics, tabulated excitation",
     "cargo bench -p gearmesh-model"),
    ("internal step, 32+32 harmonics, backlash+runouts+pitch, analytic",
     "the same with the series evaluated at every call",
     "cargo bench -p gearmesh-model"),
    ("excitation, 24+6, tabulated",
     "one evaluation of k, e, de/dφ1 from the table (any number of harmonics)",
     "cargo bench -p gearmesh-model"),
    ("excitation, 24+6, analytic",
     "the same from the series at 24 + 6",
     "cargo bench -p gearmesh-model"),
    ("parameters checked and tabulated, 32+32 harmonics",
     "building the parameters with their table, 32 + 32 harmonics",
     "cargo bench -p gearmesh-model"),
    ("FMI doStep cycle with one internal step",
     "FMI 2.0 importer cycle (set 2 inputs, doStep of one internal step, get 5 outputs)",
     "cargo bench -p gearmesh-fmu"),
    ("FMI 3.0 doStep cycle with one internal step",
     "the same through the FMI 3.0 calls",
     "cargo bench -p gearmesh-fmu"),
    ("internal step in 1 ms doSteps",
     "one internal step inside long doSteps (the cycles' overhead is the difference)",
     "cargo bench -p gearmesh-fmu"),
    ("mesh_stiffness_series rated (relief, 24 harmonics)",
     "the rated pair's mesh stiffness series (potential energy, tip relief, 24 harmonics)",
     "cargo bench -p gear-engineering"),
]


def duration(ns):
    """ns as ns, µs, ms or s with three significant figures."""
    for scale, unit in [(1e9, "s"), (1e6, "ms"), (1e3, "µs"), (1.0, "ns")]:
        if ns >= scale or unit == "ns":
            v = ns / scale
            return f"{v:.3g} {unit}" if v < 100 else f"{v:.0f} {unit}"
    raise AssertionError


def rows(bench, criterion, scipy):
    """The table's rows, (what, figure, how), from the three sources' JSON."""
    out = []
    for law in bench["laws"]:
        tag = law["label"]
        out.append((
            f"one Kv point at the rated speed, {tag}: {law['kv_point_simulated_s']:.3f} s simulated to a detected steady state, start-up and FMU load included",
            f"{law['kv_point_cpu_best_s'] * 1e3:.1f} ms CPU (best), {law['kv_point_median_s'] * 1e3:.1f} ms wall (median); Kv {law['kv']:.4f}",
            "gearkv bench --json"))
        if "shooting_kv" in law:
            out.append((
                f"the same point by shooting (the periodic orbit: Newton on the period map, its multipliers too), {law['law']} law: {law['shooting_simulated_s']:.3f} s simulated",
                f"{law['shooting_kv_point_cpu_best_s'] * 1e3:.1f} ms CPU (best), {law['shooting_kv_point_median_s'] * 1e3:.1f} ms wall (median); Kv {law['shooting_kv']:.4f}",
                "gearkv bench --json"))
        out.append((
            f"cost per simulated second at the rated speed, {law['law']} law",
            f"{law['cpu_s_per_simulated_s']:.3f} s CPU",
            "gearkv bench --json"))
        out.append((
            f"{law['sweep_points']}-point sweep 6,000–70,000 r/min, {law['law']} law, parallel",
            f"{law['sweep_wall_s']:.2f} s wall on {law['threads']} threads, {law['sweep_cpu_s_per_simulated_s']:.3f} s CPU per simulated second",
            "gearkv bench --json"))
    for bench_id, what, how in CRITERION_ROWS:
        if bench_id not in criterion:
            sys.exit(f"benches/table.py: no criterion result for {bench_id!r} (run {how})")
        out.append((what, f"{duration(criterion[bench_id])} CPU (median)", how))
    out.append((
        f"a SciPy model of the same system on the lumped law (solve_ivp RK45, rtol 1e-8), {scipy['scipy_simulated_s'] * 1e3:g} ms simulated",
        f"{scipy['scipy_cpu_s_per_simulated_s']:.1f} s CPU per simulated second ({scipy['scipy_steps']} steps, {scipy['scipy_rhs_evaluations']} right-hand sides)",
        "python benches/compare_scipy.py --json"))
    out.append((
        "gearkv's speed-up on the lumped law against that SciPy model",
        f"{scipy['ratio']:.0f}× ({scipy['gearkv_cpu_s_per_simulated_s']:.3f} s CPU per simulated second)",
        "python benches/compare_scipy.py --json"))
    return out


def render(bench, criterion, scipy):
    """The lines between the markers."""
    lines = ["| what | figure | how |", "|---|---|---|"]
    lines += [f"| {w} | {f} | `{h}` |" for w, f, h in rows(bench, criterion, scipy)]
    return "\n".join(lines)


def collect_criterion():
    """{full bench id: median ns} of every criterion result under target/criterion."""
    found = {}
    for est in sorted((ROOT / "target" / "criterion").glob("*/new/estimates.json")):
        meta = json.loads((est.parent / "benchmark.json").read_text())
        found[meta["full_id"]] = json.loads(est.read_text())["median"]["point_estimate"]
    wanted = {b for b, _, _ in CRITERION_ROWS}
    missing = wanted - found.keys()
    if missing:
        sys.exit(f"benches/table.py: target/criterion lacks {sorted(missing)}")
    return {k: found[k] for k in sorted(wanted)}


def save(name, doc):
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / name).write_text(json.dumps(doc, indent=2, ensure_ascii=False) + "\n")


def load(name):
    path = RESULTS / name
    if not path.exists():
        sys.exit(f"benches/table.py: {path} missing (python benches/table.py --run)")
    return json.loads(path.read_text())


def splice(readme, table):
    """README text with the lines between the markers replaced by `table`."""
    if readme.count(BEGIN) != 1 or readme.count(END) != 1 or readme.index(BEGIN) > readme.index(END):
        sys.exit(f"README.md: need one {BEGIN} before one {END}")
    head, rest = readme.split(BEGIN)
    _, tail = rest.split(END)
    return f"{head}{BEGIN}\n{table}\n{END}{tail}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--run", action="store_true", help="run the benchmarks and save their output first")
    mode.add_argument("--collect", action="store_true", help="save criterion's last results first")
    mode.add_argument("--check", action="store_true", help="only compare README.md with the rendering")
    ap.add_argument("--readme", type=Path, default=ROOT / "README.md")
    a = ap.parse_args()
    if a.run:
        run = lambda *cmd: subprocess.run(cmd, check=True, cwd=ROOT, capture_output=True, text=True).stdout
        save("bench.json", json.loads(run(GEARKV, "bench", "--json")))
        crates = [x for c in CRITERION_CRATES for x in ("-p", c)]
        subprocess.run(["cargo", "bench", *crates], check=True, cwd=ROOT)
        save("scipy.json", json.loads(run(sys.executable, "benches/compare_scipy.py", "--json")))
    if a.run or a.collect:
        save("criterion.json", collect_criterion())
    readme = a.readme.read_text()
    new = splice(readme, render(load("bench.json"), load("criterion.json"), load("scipy.json")))
    if a.check:
        if new != readme:
            sys.exit("README.md's benchmark table is not what benches/table.py renders from benches/results/")
        return
    a.readme.write_text(new)


if __name__ == "__main__":
    main()
