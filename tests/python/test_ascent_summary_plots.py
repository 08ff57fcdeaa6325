"""The ascent summary's plot axes (scripts/ascent_summary.py): whole ticks of 1, 2, 2.5 or 5
times a power of ten that cover the data, and panels that draw them."""

import importlib.util
import math
import random
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "ascent_summary.py"
spec = importlib.util.spec_from_file_location("ascent_summary", SCRIPT)
summary = importlib.util.module_from_spec(spec)
spec.loader.exec_module(summary)


def mantissa(step):
    return step / 10 ** math.floor(math.log10(step) + 1e-12)


@pytest.mark.parametrize("seed", range(5))
def test_prop_nice_range_covers_the_data_in_four_to_twelve_whole_ticks(seed):
    rng = random.Random(seed)
    for _ in range(200):
        lo = rng.uniform(-1e4, 1e4) * 10 ** rng.randint(-6, 3)
        # Spans of at least 1e-6 of the values: a plotted quantity that varies less is drawn
        # flat, and below that the ticks' own round-off (1e-16 of the values) shows.
        hi = lo + max(abs(rng.gauss(0, 1)) * 10 ** rng.randint(-6, 6), 1e-6 * abs(lo) + 1e-9)
        (a, b), step = summary.nice_range(lo, hi)
        # Round-off of the floor/ceil in units of the step: 1e-9 of a step.
        assert a <= lo + 1e-9 * step and b >= hi - 1e-9 * step, (lo, hi, a, b, step)
        assert any(abs(mantissa(step) - m) < 1e-9 for m in (1, 2, 2.5, 5, 10)), step
        n = round((b - a) / step)
        assert abs((b - a) / step - n) < 1e-6 and 4 <= n <= 12, (lo, hi, a, b, step)
        assert abs(a / step - round(a / step)) < 1e-6


def test_known_axes():
    assert summary.nice_range(0, 223.5) == ((0, 250), 50)
    assert summary.nice_range(0, 12) == ((0, 12), 2)
    assert summary.nice_range(0, 77.29) == ((0, 80), 20)
    assert summary.nice_range(0, 3, 1) == ((0, 3), 1)


def test_panel_labels_are_the_ticks():
    out, sx, sy = summary.panel(0, 0, 100, 100, (0, 12), (350, 565), "Mach", "Isp (s)", "t")
    labels = [o.split(">")[1].split("<")[0] for o in out if 'font-size="11"' in o]
    assert labels == ["0", "2", "4", "6", "8", "10", "12",
                      "350", "400", "450", "500", "550", "600"]
    assert sx(12) == 100 and sy(600) == 0


def test_a_panel_of_states_names_its_ticks():
    out, _, _ = summary.panel(0, 0, 100, 100, (0, 250), (0, 3), "time (s)", "", "engine phase",
                              ystep=1, ynames=summary.PHASE_NAMES["engine phase"])
    labels = [o.split(">")[1].split("<")[0] for o in out if 'text-anchor="end"' in o]
    assert labels == ["ejector", "ram", "scram", "rocket"]
    # Ticks beyond the names keep their numbers.
    out, _, _ = summary.panel(0, 0, 100, 100, (0, 1), (0, 5), "t", "", "p", ystep=1,
                              ynames=["a", "b"])
    labels = [o.split(">")[1].split("<")[0] for o in out if 'text-anchor="end"' in o]
    assert labels == ["a", "b", "2", "3", "4", "5"]


def test_the_guidance_phase_names_follow_the_guidance_phases():
    # src/guidance/io.rs numbers its phases in doc comments `/// N: ...`, one per variant.
    io = (Path(__file__).resolve().parents[2] / "src" / "guidance" / "io.rs").read_text()
    enum = io.split("pub enum Phase {", 1)[1].split("}", 1)[0]
    numbered = [ln.strip() for ln in enum.splitlines() if ln.strip().startswith("/// ")
                and ln.strip()[4:5].isdigit()]
    assert len(numbered) == len(summary.PHASE_NAMES["guidance phase"])
    assert [int(ln[4:].split(":")[0]) for ln in numbered] == list(range(len(numbered)))
