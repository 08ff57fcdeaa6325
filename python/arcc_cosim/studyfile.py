"""A study described in a TOML or JSON file, for `python -m arcc_cosim STUDY`.

    system = "../rocket_ascent/SystemStructure.ssd"   # relative to this file
    outputs = ["vehicle_dynamics.periapsis_altitude_m", "time"]
    stop_when = ["guidance.mission_complete"]
    stop_time = 4000.0                                 # optional, as step, extra_args, timeout_s

    [parameters]                                       # a full grid ...
    "aerodynamics.cg_m" = [42.0, 44.0, 46.0]

    [monte_carlo]                                      # ... or a Monte Carlo ...
    n = 100
    seed = 7
    [monte_carlo.distributions]
    "engine.rocket_throat_area_m2" = ["normal", 0.035, 0.0015]

    rows = [{ "aerodynamics.cg_m" = 43.0 }]            # ... or explicit rows

Exactly one of `parameters`, `monte_carlo` and `rows`.
"""
from __future__ import annotations

import json
import pathlib
import tomllib

from .cases import StudyError
from .study import Study

RUN_OPTIONS = ("stop_time", "step", "extra_args", "timeout_s")
KNOWN = {"system", "outputs", "stop_when", "parameters", "monte_carlo", "rows", *RUN_OPTIONS}


def load_study(path: str | pathlib.Path) -> Study:
    """The Study a `.toml` or `.json` file describes (errors name the file and the key)."""
    path = pathlib.Path(path)
    try:
        text = path.read_text(encoding="utf-8")
        spec = json.loads(text) if path.suffix == ".json" else tomllib.loads(text)
    except (OSError, ValueError) as e:  # TOMLDecodeError and JSONDecodeError are ValueErrors
        raise StudyError(f"{path}: {e}") from e
    unknown = sorted(set(spec) - KNOWN)
    if unknown:
        raise StudyError(f"{path}: unknown key(s) {', '.join(unknown)} "
                         f"(known: {', '.join(sorted(KNOWN))})")
    if "system" not in spec:
        raise StudyError(f"{path}: no `system`")
    kinds = [k for k in ("parameters", "monte_carlo", "rows") if k in spec]
    if len(kinds) != 1:
        raise StudyError(f"{path}: give exactly one of parameters, monte_carlo, rows "
                         f"(got {kinds or 'none'})")
    system = path.parent / spec["system"]
    common = dict(outputs=spec.get("outputs", ()), stop_when=spec.get("stop_when", ()),
                  **{k: spec[k] for k in RUN_OPTIONS if k in spec})
    try:
        if kinds[0] == "parameters":
            return Study(system, spec["parameters"], **common)
        if kinds[0] == "rows":
            return Study.from_table(system, spec["rows"], **common)
        mc = spec["monte_carlo"]
        missing = [k for k in ("n", "seed", "distributions") if k not in mc]
        if missing:
            raise StudyError(f"monte_carlo needs {', '.join(missing)}")
        dists = {name: tuple(d) if isinstance(d, list) else d
                 for name, d in mc["distributions"].items()}
        return Study.monte_carlo(system, mc["n"], dists, mc["seed"], **common)
    except StudyError as e:
        raise StudyError(f"{path}: {e}") from e
