#!/usr/bin/env python3
"""What reusing ARCC engine solutions between macro steps would cost in accuracy, measured on
the default ascent's own air-breathing flight (docs/engine.md, "Tabulation, measured").

The ascent is flown to `--stop-time` (past the change to the rocket phase) with `arcc run`,
one row per macro step. Every row holds the engine's direct solution at that step's inputs.
The script then replays the cheapest reuse scheme that a table built during the run
(in situ) could use: a direct solution every K steps, and in between the secant through the
last two of them, extrapolated along the flight path. Any table costs at least this many
direct solutions per step. A table with its own Jacobian (in-situ adaptive tabulation,
S. B. Pope, Combust. Theory Modelling 1, 1997) needs more: one extra solution per input
column. Its error at the same spacing is of the same order, since it is also first order.

Printed, for each K: the direct solutions per step (1/K), the steps that would report the
wrong operating phase, and each output's error at its median, 99th percentile and worst
step. The errors are relative to the output's largest magnitude over the run.

    python3 scripts/engine_reuse_error.py [--stop-time 205] [--json FILE]

Standard library only. Needs `target/release/arcc` and the packaged FMUs (`arcc package`).
"""

import argparse
import csv
import json
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ARCC = ROOT / "target" / "release" / "arcc"
SYSTEM = ROOT / "examples" / "master_ascent" / "SystemStructure.ssd"
INPUTS = ["guidance.throttle"]
OUTPUTS = ["engine.thrust_axial_n", "engine.thrust_normal_n", "engine.thrust_moment_nm",
           "engine.propellant_flow_kg_s", "engine.air_flow_kg_s"]
PHASE = "engine.operating_phase"
SPACINGS = (2, 5, 10, 25, 50)


def fly(stop_time):
    """The ascent's rows, one per macro step, as columns of floats."""
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "ab.csv"
        args = [str(ARCC), "run", str(SYSTEM), "--stop-time", str(stop_time), "--out", str(out),
                "--record", ",".join(INPUTS + OUTPUTS + [PHASE])]
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode != 0 or not out.exists():
            raise SystemExit(f"arcc run failed: {p.stderr.strip()}")
        rows = list(csv.DictReader(open(out)))
    return {c: [float(r[c]) for r in rows] for c in rows[0]}


def percentile(sorted_values, q):
    return sorted_values[min(len(sorted_values) - 1, int(q * len(sorted_values)))]


def replay(v, k_spacing):
    """Errors of the secant reuse with a direct solution every `k_spacing` steps."""
    n = len(v["time"])
    phase = v[PHASE]
    scale = {y: max(abs(a) for a in v[y]) or 1.0 for y in OUTPUTS}
    errors = {y: [] for y in OUTPUTS}
    wrong_phase = reused = 0
    for k0 in range(k_spacing, n - k_spacing, k_spacing):
        for j in range(1, k_spacing):
            k = k0 + j
            if phase[k0] == 3.0 and phase[k] == 3.0:
                continue  # the rocket phase: not what the table is for
            reused += 1
            wrong_phase += phase[k] != phase[k0]
            for y in OUTPUTS:
                a = v[y]
                guess = a[k0] + (a[k0] - a[k0 - k_spacing]) * j / k_spacing
                errors[y].append(abs(guess - a[k]) / scale[y])
    out = {"k": k_spacing, "direct_per_step": 1.0 / k_spacing, "reused_steps": reused,
           "wrong_phase_steps": wrong_phase, "outputs": {}}
    for y, e in errors.items():
        e.sort()
        out["outputs"][y] = {"p50": percentile(e, 0.5), "p99": percentile(e, 0.99), "max": e[-1]}
    return out


def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--stop-time", type=float, default=205.0)
    a.add_argument("--json", type=Path, help="also write the table as JSON here")
    args = a.parse_args()
    v = fly(args.stop_time)
    n = len(v["time"])
    phase = v[PHASE]
    throttle = v["guidance.throttle"]
    air = sum(1 for p in phase if p != 3.0)
    changes = sum(1 for i in range(1, n) if phase[i] != phase[i - 1])
    moved = sum(1 for i in range(1, n) if throttle[i] != throttle[i - 1])
    print(f"{n} macro steps to t = {v['time'][-1]:.2f} s, {air} of them air-breathing; "
          f"{changes} phase changes; the throttle moves on {moved} steps")
    table = [replay(v, k) for k in SPACINGS]
    for t in table:
        line = (f"K {t['k']:3d}: {t['direct_per_step']:.2f} direct/step, wrong phase on "
                f"{t['wrong_phase_steps']}/{t['reused_steps']} reused steps |")
        for y, e in t["outputs"].items():
            line += f" {y.split('.')[1]} {e['p50']:.0e} / {e['p99']:.0e} / {e['max']:.0e} |"
        print(line)
    print("(each output: median / 99th percentile / worst step, relative to its largest |value|)")
    if args.json:
        args.json.write_text(json.dumps({"macro_steps": n, "air_breathing_steps": air,
                                         "phase_changes": changes, "throttle_moves": moved,
                                         "spacings": table}, indent=1) + "\n")


if __name__ == "__main__":
    main()
