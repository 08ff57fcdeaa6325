#!/usr/bin/env python3
"""The largest dry mass that each engine still takes to orbit on the same gross mass: a
bisection over `vehicle_dynamics.dry_mass_kg` with `arcc run`, the propellant load being the
gross mass minus the dry mass (split between the tanks in the ratio of the system's
vehicle_dynamics.ssv when it has separate tanks).

A run "reaches orbit" when it ends on `guidance.mission_complete` with its lowest altitude under
J2 (`vehicle_dynamics.j2_periapsis_altitude_m`, the periapsis the guidance targets) within 2 km
of 100 km and its apoapsis within 10 km of 400 km (the ascent's requirement).

    python3 scripts/max_dry_mass.py [--gross-kg 350000] [--tolerance-kg 250]

Standard library only. Prints one line per engine and writes out/max_dry_mass.json.
"""

import argparse
import csv
import json
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ARCC = ROOT / "target" / "release" / "arcc"
SYSTEMS = {"arcc": ROOT / "examples/master_ascent/SystemStructure.ssd",
           "rocket": ROOT / "examples/rocket_ascent/SystemStructure.ssd"}
NS = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"


def ssv_parameters(ssd):
    p = {}
    for ssv in ssd.parent.glob("*.ssv"):  # component-level sets: <component>.ssv
        for e in ET.parse(ssv).iter(f"{NS}Parameter"):
            (v,) = [c for c in e if c.get("value") is not None]
            p[f"{ssv.stem}.{e.get('name')}"] = float(v.get("value"))
    return p


def reaches_orbit(ssd, dry_kg, gross_kg, lox_share):
    prop = gross_kg - dry_kg
    sets = [f"vehicle_dynamics.dry_mass_kg={dry_kg}", f"vehicle_dynamics.propellant_mass_kg={prop}"]
    if lox_share is not None:
        sets += [f"vehicle_dynamics.lox_mass_kg={prop * lox_share}",
                 f"vehicle_dynamics.lh2_mass_kg={prop * (1 - lox_share)}"]
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "r.csv"
        args = [str(ARCC), "run", str(ssd), "--out", str(out), "--output-interval", "10",
                "--record", "vehicle_dynamics.j2_periapsis_altitude_m,vehicle_dynamics.apoapsis_altitude_m,guidance.mission_complete",
                "--stop-when", "guidance.mission_complete", "--stop-when", "vehicle_dynamics.altitude_m < -1",
                "--stop-when", "vehicle_dynamics.propellant_exhausted"]
        for s in sets:
            args += ["--set", s]
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode != 0 or not out.exists():
            return False, p.stderr.strip().splitlines()[-1:] or ["no results"]
        last = list(csv.DictReader(open(out)))[-1]
    pe = float(last["vehicle_dynamics.j2_periapsis_altitude_m"])
    ap = float(last["vehicle_dynamics.apoapsis_altitude_m"])
    done = float(last["guidance.mission_complete"]) != 0.0
    ok = done and abs(pe - 100e3) <= 2e3 and abs(ap - 400e3) <= 10e3
    return ok, [f"J2 periapsis {pe / 1e3:.2f} km, apoapsis {ap / 1e3:.2f} km, complete {done}"]


def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--gross-kg", type=float, default=350000.0)
    a.add_argument("--tolerance-kg", type=float, default=250.0)
    a.add_argument("--out", type=Path, default=ROOT / "out" / "max_dry_mass.json")
    args = a.parse_args()
    result = {}
    for name, ssd in SYSTEMS.items():
        p = ssv_parameters(ssd)
        lox = p.get("vehicle_dynamics.lox_mass_kg", 0.0)
        lh2 = p.get("vehicle_dynamics.lh2_mass_kg", 0.0)
        share = lox / (lox + lh2) if lox + lh2 > 0 else None
        lo = p["vehicle_dynamics.dry_mass_kg"]
        ok, why = reaches_orbit(ssd, lo, args.gross_kg, share)
        if not ok:
            raise SystemExit(f"{name}: the nominal dry mass {lo} kg does not reach orbit: {why}")
        hi = lo + 20000.0
        while reaches_orbit(ssd, hi, args.gross_kg, share)[0]:
            lo, hi = hi, hi + 20000.0
        while hi - lo > args.tolerance_kg:
            mid = 0.5 * (lo + hi)
            ok, why = reaches_orbit(ssd, mid, args.gross_kg, share)
            print(f"  {name}: dry {mid:.0f} kg -> {'orbit' if ok else 'no orbit'} ({why[0]})", flush=True)
            lo, hi = (mid, hi) if ok else (lo, mid)
        result[name] = {"max_dry_mass_kg": lo, "first_failing_kg": hi,
                        "propellant_mass_fraction": (args.gross_kg - lo) / args.gross_kg}
        print(f"{name}: largest dry mass to orbit {lo:.0f} kg (fails at {hi:.0f} kg) on "
              f"{args.gross_kg:.0f} kg gross: propellant fraction {(args.gross_kg - lo) / args.gross_kg:.3f}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"gross_mass_kg": args.gross_kg, **result}, indent=2) + "\n")


if __name__ == "__main__":
    main()
