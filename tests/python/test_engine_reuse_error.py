"""The replay of scripts/engine_reuse_error.py (docs/benchmarks.md, "Tabulation, measured"):
on outputs whose secant error is known in closed form, it reports that error, and it counts
the steps that a reuse would put in the wrong phase."""

import importlib.util
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "engine_reuse_error.py"
spec = importlib.util.spec_from_file_location("engine_reuse_error", SCRIPT)
reuse = importlib.util.module_from_spec(spec)
spec.loader.exec_module(reuse)


def columns(n, output, phase=lambda k: 0.0):
    v = {"time": [0.02 * k for k in range(n)], reuse.PHASE: [phase(k) for k in range(n)]}
    for y in reuse.OUTPUTS:
        v[y] = [output(k) for k in range(n)]
    return v


@pytest.mark.parametrize("k_spacing", reuse.SPACINGS)
def test_a_linear_output_is_reused_without_error(k_spacing):
    t = reuse.replay(columns(400, lambda k: 3.0 + 0.5 * k), k_spacing)
    for e in t["outputs"].values():
        # Round-off of the secant on values up to 200: a few ulp of the largest value.
        assert e["max"] <= 1e-15
    assert t["wrong_phase_steps"] == 0
    assert t["direct_per_step"] == pytest.approx(1.0 / k_spacing, rel=1e-15)


@pytest.mark.parametrize("k_spacing", reuse.SPACINGS)
def test_a_quadratic_output_has_the_secants_closed_form_error(k_spacing):
    # y = k²: the secant through k0 − K and k0, taken to k0 + j, misses by j(j + K). The worst
    # is at j = K − 1; over the largest |y| = (n − 1)².
    n = 400
    t = reuse.replay(columns(n, lambda k: float(k * k)), k_spacing)
    worst = (k_spacing - 1) * (2 * k_spacing - 1) / (n - 1) ** 2
    for e in t["outputs"].values():
        # The closed form in floating point: exact integers below 2^53, one division.
        assert e["max"] == pytest.approx(worst, rel=1e-12)


def test_a_phase_change_between_direct_solutions_is_counted_and_the_rocket_is_skipped():
    # Phase 1 up to step 103, then the rocket (3), never reused.
    v = columns(200, lambda k: 1.0, phase=lambda k: 1.0 if k <= 103 else 3.0)
    t = reuse.replay(v, 10)
    # Direct solution at 100: steps 104-109 are rocket but reused from phase 1.
    assert t["wrong_phase_steps"] == 6
    # Reused: 9 steps after each direct solution from 10 to 100 (10 of them); after 110 the
    # rocket's steps are not counted.
    assert t["reused_steps"] == 10 * 9
