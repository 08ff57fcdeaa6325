"""arcc_cosim's study descriptions, without a cluster (issue 17): bad descriptions refused by
name, case keys that are stable across processes and follow the system's contents, the
distribution specs of a Monte Carlo, the binary found on PATH, and the reading of a run's last
CSV row."""
import os
import subprocess
import sys

import numpy as np
import pytest

import arcc_cosim
from arcc_cosim import Study, StudyError
from conftest import ARCC_BIN, ROOT

SYSTEM = ROOT / "examples" / "rocket_ascent" / "SystemStructure.ssd"


def test_prop_bad_study_descriptions_are_refused_by_name():
    with pytest.raises(StudyError, match="engine.k: expected a list"):
        Study(SYSTEM, {"engine.k": 3.0})
    with pytest.raises(StudyError, match="engine.k: the list of values is empty"):
        Study(SYSTEM, {"engine.k": []})
    with pytest.raises(StudyError, match="not a `component.variable` name"):
        Study(SYSTEM, {"thrust": [1.0]})
    with pytest.raises(StudyError, match="engine.k: nan is not a finite number"):
        Study(SYSTEM, {"engine.k": [float("nan")]})
    with pytest.raises(StudyError, match="engine.k: unknown distribution 'gamma'"):
        Study.monte_carlo(SYSTEM, 3, {"engine.k": ("gamma", 1.0)}, seed=1)
    with pytest.raises(StudyError, match="engine.k: normal takes 2 argument"):
        Study.monte_carlo(SYSTEM, 3, {"engine.k": ("normal", 1.0)}, seed=1)
    with pytest.raises(StudyError, match="a seed is required"):
        Study.monte_carlo(SYSTEM, 3, {"engine.k": ("normal", 1.0, 2.0)}, seed=None)
    with pytest.raises(StudyError, match=r"row 1: parameters"):
        Study.from_table(SYSTEM, [{"a.x": 1.0}, {"a.y": 1.0}])
    with pytest.raises(StudyError, match="both a parameter and an output"):
        Study(SYSTEM, {"a.x": [1.0]}, outputs=["a.x"])
    with pytest.raises(StudyError, match="keep_csv=True needs an out_dir"):
        Study(SYSTEM, {"a.x": [1.0]}).run(keep_csv=True)


def test_prop_case_keys_are_stable_and_cover_values_and_settings():
    a = Study(SYSTEM, {"a.x": [1.0, 2.0]}, ["a.y"], stop_time=5.0)
    # The same in another Python process with another string-hash seed (resuming relies on it).
    code = ("import arcc_cosim, sys; print(arcc_cosim.Study(sys.argv[1], {'a.x': [1.0, 2.0]}, "
            "['a.y'], stop_time=5.0).keys())")
    other = subprocess.run([sys.executable, "-c", code, str(SYSTEM)], capture_output=True,
                           text=True, check=True, env={**os.environ, "PYTHONHASHSEED": "123"})
    assert other.stdout.strip() == str(a.keys())
    assert a.keys() == Study(SYSTEM, {"a.x": [np.float64(1.0), 2.0]}, ["a.y"], stop_time=5.0).keys()
    assert a.keys()[0] != Study(SYSTEM, {"a.x": [1]}, ["a.y"], stop_time=5.0).keys()[0]
    assert a.keys()[0] != Study(SYSTEM, {"a.x": [1.0]}, ["a.y"], stop_time=6.0).keys()[0]
    assert a.keys()[0] != Study(SYSTEM, {"a.x": [1.0]}, ["a.z"], stop_time=5.0).keys()[0]


class Constant:
    """A scipy.stats-like frozen distribution: rvs(size, random_state)."""

    def __init__(self, value):
        self.value = value

    def rvs(self, size, random_state):
        assert isinstance(random_state, np.random.Generator)
        return np.full(size, self.value)


def test_prop_distribution_specs_and_rvs_objects():
    study = Study.monte_carlo(SYSTEM, 50, {"a.x": ("choice", [1.0, 2.0]),
                                           "a.y": ("triangular", 0.0, 1.0, 4.0),
                                           "a.z": Constant(7.5),
                                           "a.w": ("lognormal", 0.0, 0.1)}, seed=3)
    assert {c["a.x"] for c in study.cases} == {1.0, 2.0}
    assert all(0.0 <= c["a.y"] <= 4.0 for c in study.cases)
    assert all(c["a.z"] == 7.5 for c in study.cases)
    assert all(c["a.w"] > 0 for c in study.cases)


def test_prop_the_binary_is_found_on_path_or_refused_by_name(monkeypatch):
    monkeypatch.setenv("PATH", str(ARCC_BIN.parent))
    assert arcc_cosim.runner.resolve_arcc(None) == str(ARCC_BIN)
    with pytest.raises(arcc_cosim.WorkerEnvironmentError, match="no executable `arcc-missing`"):
        arcc_cosim.runner.resolve_arcc("arcc-missing")


def test_prop_last_row_reads_the_end_of_a_long_csv(tmp_path):
    long = tmp_path / "long.csv"
    rows = [f"{i * 0.5!r},{i * 1.25!r}" for i in range(20000)]   # ~300 kB: beyond one block
    long.write_text("time,a.y\n" + "\n".join(rows) + "\n")
    assert arcc_cosim.runner.last_row(str(long)) == {"time": 9999.5, "a.y": 24998.75}
    short = tmp_path / "short.csv"
    short.write_text("time,a.y\n0.0,1.5\n")
    assert arcc_cosim.runner.last_row(str(short)) == {"time": 0.0, "a.y": 1.5}
    empty = tmp_path / "empty.csv"
    empty.write_text("time,a.y\n")
    assert arcc_cosim.runner.last_row(str(empty)) == {}
    # A last row (80 kB) longer than a block: the block grows until the whole row is in.
    wide = tmp_path / "wide.csv"
    names = [f"c.v{i}" for i in range(20000)]
    wide.write_text("time," + ",".join(names) + "\n0.0," + ",".join(["1.0"] * 20000) + "\n1.0,"
                    + ",".join(["2.5"] * 20000) + "\n")
    row = arcc_cosim.runner.last_row(str(wide))
    assert row["time"] == 1.0 and row["c.v19999"] == 2.5 and len(row) == 20001


def test_prop_case_keys_follow_the_systems_contents_not_its_path(tmp_path):
    """A rebuilt FMU is a new case (its stored results are not resumed); a moved copy of the
    same files is the same case."""
    import shutil
    fmu = ROOT / "target" / "fmu" / "vehicle_dynamics.fmu"
    for d in ["a", "b"]:
        (tmp_path / d).mkdir()
        shutil.copy(fmu, tmp_path / d / "vd.fmu")
        (tmp_path / d / "s.ssd").write_text(
            '<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/'
            'SystemStructureDescription" version="1.0" name="s"><ssd:System name="root">'
            '<ssd:Elements><ssd:Component name="vehicle_dynamics" source="vd.fmu"/>'
            '</ssd:Elements></ssd:System></ssd:SystemStructureDescription>')
    key = lambda d: Study(tmp_path / d / "s.ssd", {"a.x": [1.0]}).keys()[0]  # noqa: E731
    assert key("a") == key("b")
    with (tmp_path / "b" / "vd.fmu").open("ab") as f:
        f.write(b"\0")
    assert key("a") != key("b")
