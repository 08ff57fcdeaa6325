"""The cases of a study: parameter values, their canonical form, and the stable case key.

A case is a mapping from a parameter name (`component.variable`, as `arcc run --set` takes it)
to one value (a float, an int or a bool). Its key is a hash of the canonical JSON of the case
and of the run settings, so the same case run the same way has the same key on any machine and
in any Python process (resuming relies on it).
"""
from __future__ import annotations

import hashlib
import itertools
import json
import math
import numbers
from typing import Any, Iterable, Mapping

#: Hex digits of the sha256 kept in a case key: 64 bits, so a collision among even 10^6 cases
#: has a probability near 3e-8 (birthday bound n^2 / 2^65).
KEY_HEX_DIGITS = 16


class StudyError(ValueError):
    """A study description that cannot be run (names the parameter or case and the reason)."""


def canonical_value(name: str, value: Any) -> bool | int | float:
    """The value as a plain Python bool, int or float; numpy scalars are unwrapped.

    Raises StudyError naming the parameter for anything else (strings, None, NaN, infinity:
    `arcc run` refuses non-finite parameter values, so they are refused here first).
    """
    if hasattr(value, "item") and not isinstance(value, (bool, int, float)):
        value = value.item()  # numpy scalar
    if isinstance(value, bool):
        return value
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        value = float(value)
        if not math.isfinite(value):
            raise StudyError(f"parameter {name}: {value} is not a finite number")
        return value
    raise StudyError(f"parameter {name}: {value!r} is not a number or a boolean")


def check_name(name: Any) -> str:
    """A parameter or output name must be `component.variable` (or `time` for an output)."""
    if not isinstance(name, str) or "." not in name.strip(". "):
        raise StudyError(f"{name!r} is not a `component.variable` name")
    return name


def canonical_case(case: Mapping[str, Any]) -> dict:
    """The case with checked names and canonical values, in its given order."""
    return {check_name(k): canonical_value(k, v) for k, v in case.items()}


def grid(parameters: Mapping[str, Iterable[Any]]) -> list[dict]:
    """The full grid of a dict of lists: every combination, the last parameter varying
    fastest. An empty dict is one case without parameters."""
    names = list(parameters)
    axes = []
    for name in names:
        values = parameters[name]
        if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
            raise StudyError(f"parameter {name}: expected a list of values, got {values!r}")
        values = list(values)
        if not values:
            raise StudyError(f"parameter {name}: the list of values is empty")
        axes.append(values)
    return [canonical_case(dict(zip(names, combo))) for combo in itertools.product(*axes)]


def table(rows: Iterable[Mapping[str, Any]]) -> list[dict]:
    """Explicit cases, one per row (dicts, or a pandas DataFrame's records). Every row must
    name the same parameters."""
    if hasattr(rows, "to_dict"):
        rows = rows.to_dict("records")  # a pandas DataFrame
    cases = [canonical_case(r) for r in rows]
    if cases:
        names = set(cases[0])
        for i, c in enumerate(cases):
            if set(c) != names:
                raise StudyError(
                    f"row {i}: parameters {sorted(c)} differ from row 0's {sorted(names)}"
                )
    return cases


def format_value(value: bool | int | float) -> str:
    """The text `arcc run --set` parses back to the same value (repr of a float is the
    shortest text that reads back to the same double)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value)


def case_key(case: Mapping[str, Any], settings: Mapping[str, Any]) -> str:
    """The stable key of a case run with the given settings: a sha256 prefix of the
    canonical JSON (keys sorted, floats as their shortest round-trip text)."""
    text = json.dumps({"case": dict(case), "settings": dict(settings)}, sort_keys=True,
                      separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:KEY_HEX_DIGITS]


def describe(case: Mapping[str, Any]) -> str:
    """A short text naming a case, for error messages."""
    return ", ".join(f"{k}={format_value(v)}" for k, v in case.items()) or "(no parameters)"
