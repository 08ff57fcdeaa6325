"""arcc_cosim on a real Dask LocalCluster of worker processes (issue 17).

Every study flies examples/rocket_ascent (the ascent on the pure rocket) for a few seconds of
simulated time (the runway roll), so a case takes tens of milliseconds. The truth of the outputs is `arcc run` and `arcc sweep`
themselves, run here directly on the same cases: the same deterministic binary on the same
inputs, so the values must be equal bit for bit (no tolerance).
"""
import csv
import itertools
import json
import os
import signal
import stat
import subprocess
import sys
import threading
import time

import numpy as np
import pandas as pd
import pytest
from dask.distributed import Client, LocalCluster

import arcc_cosim
from arcc_cosim import Study
from conftest import ARCC_BIN, ROOT

SYSTEM = ROOT / "examples" / "rocket_ascent" / "SystemStructure.ssd"
OUTPUTS = ["vehicle_dynamics.speed_m_s", "vehicle_dynamics.mass_kg", "time"]
#: Simulated seconds per run: the runway roll, where speed and mass depend on both parameters.
STOP_TIME = 20.0
GRID = {"vehicle_dynamics.dry_mass_kg": [30000.0, 40000.0],
        "engine.rocket_throat_area_m2": [0.03, 0.035, 0.04]}


def need_binaries():
    if not ARCC_BIN.is_file():
        pytest.fail(f"{ARCC_BIN} is missing: run `cargo build --release` first")
    for fmu in ["vehicle_dynamics", "aerodynamics", "guidance", "rocket_engine"]:
        if not (ROOT / "target" / "fmu" / f"{fmu}.fmu").is_file():
            pytest.fail(f"target/fmu/{fmu}.fmu is missing: run `arcc package` first")


def cluster_client(n_workers):
    need_binaries()
    cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0")
    return cluster, Client(cluster)


@pytest.fixture(scope="module")
def client2():
    cluster, client = cluster_client(2)
    yield client
    client.close()
    cluster.close()


def counting_arcc(tmp_path, sleep_s=0.0):
    """A wrapper of the real binary that logs every invocation (its arguments) to a file,
    then runs arcc: the count of lines is the count of runs actually started."""
    log = tmp_path / "invocations.log"
    script = tmp_path / "arcc-counting"
    script.write_text(f'#!/bin/sh\necho "$*" >> "{log}"\nsleep {sleep_s}\nexec "{ARCC_BIN}" "$@"\n')
    script.chmod(script.stat().st_mode | stat.S_IXUSR)
    return script, log


def invocations(log):
    return log.read_text().splitlines() if log.exists() else []


def arcc_run_last_row(case, tmp_path):
    """The reference: `arcc run` of one case, directly, and the last row of its CSV."""
    out = tmp_path / "direct.csv"
    cmd = [str(ARCC_BIN), "run", str(SYSTEM), "--stop-time", repr(STOP_TIME), "--out", str(out),
           "--record", "vehicle_dynamics.speed_m_s,vehicle_dynamics.mass_kg"]
    for k, v in case.items():
        cmd += ["--set", f"{k}={v!r}"]
    subprocess.run(cmd, check=True, capture_output=True)
    with out.open() as f:
        rows = list(csv.DictReader(f))
    return {k: float(v) for k, v in rows[-1].items()}


def test_prop_grid_shape_columns_and_order(client2):
    df = Study(SYSTEM, GRID, OUTPUTS, stop_time=STOP_TIME).run(
        client2, arcc=str(ARCC_BIN), progress=False)
    assert list(df.columns) == list(GRID) + OUTPUTS + arcc_cosim.study.STATUS_COLUMNS
    assert len(df) == 6
    # The last parameter varies fastest, as itertools.product.
    assert [tuple(r) for r in df[list(GRID)].itertuples(index=False)] == list(
        itertools.product(*GRID.values()))
    assert (df["error"] == "").all(), df["error"].tolist()
    assert (df["stop_reason"] == "stop time reached").all()
    assert (df["time"] == STOP_TIME).all() and (df["end_time_s"] == STOP_TIME).all()
    assert (df["wall_time_s"] > 0).all()
    assert df["case_id"].is_unique
    # Physics, so that the parameters demonstrably reached the FMUs: at the same throat area
    # the heavier vehicle is slower and exactly 10 t heavier (same propellant flow).
    light, heavy = df[df["vehicle_dynamics.dry_mass_kg"] == 30000.0], df[
        df["vehicle_dynamics.dry_mass_kg"] == 40000.0]
    assert (heavy["vehicle_dynamics.speed_m_s"].values < light["vehicle_dynamics.speed_m_s"].values).all()
    # 1e-6 kg: the masses are ~3e5 kg, so this is a few ulp of float64 (the difference of two
    # separately integrated masses), far below one kilogram.
    np.testing.assert_allclose(heavy["vehicle_dynamics.mass_kg"].values
                               - light["vehicle_dynamics.mass_kg"].values, 10000.0, atol=1e-6)


def test_prop_study_equals_arcc_run_and_arcc_sweep(client2, tmp_path):
    df = Study(SYSTEM, GRID, OUTPUTS, stop_time=STOP_TIME).run(
        client2, arcc=str(ARCC_BIN), progress=False)
    # Against `arcc run` of three of the cases, run directly.
    for i in [0, 3, 5]:
        case = {k: float(df.loc[i, k]) for k in GRID}
        ref = arcc_run_last_row(case, tmp_path)
        for out in OUTPUTS:
            assert df.loc[i, out] == ref[out], (case, out)
    # Against `arcc sweep` of the same grid, locally (rayon).
    summary = tmp_path / "sweep.csv"
    cmd = [str(ARCC_BIN), "sweep", str(SYSTEM), "--stop-time", repr(STOP_TIME),
           "--report", "vehicle_dynamics.speed_m_s,vehicle_dynamics.mass_kg", "--summary", str(summary)]
    for k, values in GRID.items():
        cmd += ["--param", f"{k}=" + ",".join(map(repr, values))]
    subprocess.run(cmd, check=True, capture_output=True)
    sweep = pd.read_csv(summary)
    merged = df.merge(sweep, on=list(GRID), suffixes=("", "_sweep"))
    assert len(merged) == len(df) == len(sweep)
    for out in ["vehicle_dynamics.speed_m_s", "vehicle_dynamics.mass_kg"]:
        assert (merged[out] == merged[out + "_sweep"]).all(), out
    assert (merged["stop_reason"] == merged["stop_reason_sweep"]).all()


def test_prop_failing_cases_are_error_rows_and_the_others_finish(client2):
    rows = [{"vehicle_dynamics.dry_mass_kg": 35000.0},
            {"vehicle_dynamics.dry_mass_kg": -1.0},     # outside the FMU's range
            {"vehicle_dynamics.dry_mass_kg": 36000.0}]
    study = Study.from_table(SYSTEM, rows, OUTPUTS, stop_time=STOP_TIME)
    df = study.run(client2, arcc=str(ARCC_BIN), progress=False)
    assert df.loc[[0, 2], "error"].tolist() == ["", ""]
    assert np.isfinite(df.loc[[0, 2], "vehicle_dynamics.speed_m_s"]).all()
    err = df.loc[1, "error"]
    # The error names the case (its key and its values) and arcc's reason.
    assert study.keys()[1] in err and "vehicle_dynamics.dry_mass_kg=-1.0" in err
    assert "`dry_mass_kg` = -1 is outside its range" in err
    assert np.isnan(df.loc[1, "vehicle_dynamics.speed_m_s"]) and df.loc[1, "stop_reason"] == ""

    # A parameter that names no variable fails every case, each as its own row.
    df = Study(SYSTEM, {"engine.no_such_variable": [1.0, 2.0]}, OUTPUTS, stop_time=1.0).run(
        client2, arcc=str(ARCC_BIN), progress=False)
    assert all("no variable `engine.no_such_variable`" in e for e in df["error"])

    # No binary on the worker: Dask retries the task, then the study records the error.
    df = Study(SYSTEM, {}, OUTPUTS, stop_time=1.0).run(
        client2, arcc="/nonexistent/arcc", retries=1, progress=False)
    assert "WorkerEnvironmentError" in df.loc[0, "error"]
    assert "/nonexistent/arcc" in df.loc[0, "error"]


def test_prop_monte_carlo_same_rows_on_1_and_2_workers(client2, tmp_path):
    dists = {"vehicle_dynamics.dry_mass_kg": ("normal", 35000.0, 700.0),
             "engine.rocket_throat_area_m2": ("uniform", 0.03, 0.04)}
    study = Study.monte_carlo(SYSTEM, 12, dists, seed=7, outputs=OUTPUTS, stop_time=STOP_TIME)
    # The cases are the documented draws: each column in turn from default_rng(seed).
    g = np.random.default_rng(7)
    mass, throat = g.normal(35000.0, 700.0, 12), g.uniform(0.03, 0.04, 12)
    assert [c["vehicle_dynamics.dry_mass_kg"] for c in study.cases] == mass.tolist()
    assert [c["engine.rocket_throat_area_m2"] for c in study.cases] == throat.tolist()

    cluster1, client1 = cluster_client(1)
    try:
        one = Study.monte_carlo(SYSTEM, 12, dists, seed=7, outputs=OUTPUTS,
                                stop_time=STOP_TIME).run(client1, tmp_path / "one",
                                                         arcc=str(ARCC_BIN), progress=False)
    finally:
        client1.close()
        cluster1.close()
    two = study.run(client2, tmp_path / "two", arcc=str(ARCC_BIN), progress=False)
    cols = [c for c in one.columns if c != "wall_time_s"]
    pd.testing.assert_frame_equal(one[cols], two[cols])
    assert (two["error"] == "").all()
    workers = {json.loads(p.read_text())["worker"] for p in (tmp_path / "two" / "cases").glob("*.json")}
    assert len(workers) == 2, f"the 2-worker study ran on {workers}"

    other = Study.monte_carlo(SYSTEM, 12, dists, seed=8, outputs=OUTPUTS, stop_time=STOP_TIME)
    assert other.cases != study.cases


def test_prop_resume_skips_finished_cases(client2, tmp_path):
    arcc, log = counting_arcc(tmp_path)
    out = tmp_path / "study"
    rows = [{"vehicle_dynamics.dry_mass_kg": m} for m in [30000.0, 35000.0, -5.0, 40000.0]]
    first = Study.from_table(SYSTEM, rows, OUTPUTS, stop_time=STOP_TIME).run(
        client2, out, arcc=str(arcc), keep_csv=True, progress=False)
    assert len(invocations(log)) == 4 and first.attrs["ran"] == 4
    files = sorted((out / "cases").glob("*.json"))
    assert len(files) == 4 and len(list((out / "runs").glob("*.csv"))) == 3  # no CSV of the failure
    mtimes = {p: p.stat().st_mtime_ns for p in files}
    # The kept CSV's last row is the row's outputs.
    key = first.loc[0, "case_id"]
    with (out / "runs" / f"{key}.csv").open() as f:
        last = list(csv.DictReader(f))[-1]
    assert float(last["vehicle_dynamics.speed_m_s"]) == first.loc[0, "vehicle_dynamics.speed_m_s"]

    # Again: nothing runs (the failed case is done too), nothing is rewritten, same table.
    again = Study.from_table(SYSTEM, rows, OUTPUTS, stop_time=STOP_TIME).run(
        client2, out, arcc=str(arcc), keep_csv=True, progress=False)
    assert len(invocations(log)) == 4
    assert again.attrs == {"ran": 0, "skipped": 4}
    assert {p: p.stat().st_mtime_ns for p in files} == mtimes
    pd.testing.assert_frame_equal(first, again)

    # Two cases more: only they run. Then retry_failed reruns only the failed one.
    more = rows + [{"vehicle_dynamics.dry_mass_kg": 45000.0}, {"vehicle_dynamics.dry_mass_kg": 50000.0}]
    df = Study.from_table(SYSTEM, more, OUTPUTS, stop_time=STOP_TIME).run(
        client2, out, arcc=str(arcc), progress=False)
    assert len(invocations(log)) == 6 and df.attrs["ran"] == 2
    pd.testing.assert_frame_equal(df.iloc[:4], first)
    Study.from_table(SYSTEM, more, OUTPUTS, stop_time=STOP_TIME).run(
        client2, out, arcc=str(arcc), retry_failed=True, progress=False)
    assert len(invocations(log)) == 7 and "dry_mass_kg=-5.0" in invocations(log)[-1]
    # Another stop time is another case: the key covers the run settings.
    Study.from_table(SYSTEM, rows[:1], OUTPUTS, stop_time=STOP_TIME / 2).run(
        client2, out, arcc=str(arcc), progress=False)
    assert len(invocations(log)) == 8


def test_prop_killed_worker_tasks_are_retried(tmp_path):
    """SIGKILL one of two worker processes while it runs a case: Dask reschedules its task
    on the other (or the restarted) worker and the study is complete, without errors."""
    arcc, log = counting_arcc(tmp_path, sleep_s=1.5)
    cluster, client = cluster_client(2)
    try:
        pids = client.run(os.getpid)
        killed = {}

        def kill_when_both_run():
            deadline = time.monotonic() + 60
            while len(invocations(log)) < 2 and time.monotonic() < deadline:
                time.sleep(0.05)
            busy = [w for w, keys in client.processing().items() if keys]
            killed["worker"] = busy[0]
            os.kill(pids[busy[0]], signal.SIGKILL)

        killer = threading.Thread(target=kill_when_both_run)
        killer.start()
        rows = [{"vehicle_dynamics.dry_mass_kg": 30000.0 + 1000.0 * i} for i in range(4)]
        df = Study.from_table(SYSTEM, rows, OUTPUTS, stop_time=1.0).run(
            client, arcc=str(arcc), progress=False)
        killer.join()
    finally:
        client.close()
        cluster.close()
    assert "worker" in killed
    assert (df["error"] == "").all(), df["error"].tolist()
    assert (df["stop_reason"] == "stop time reached").all()
    started = invocations(log)
    # The killed worker's case was started twice: once there, once again after the kill.
    assert len(started) > len(rows), started
    # ...and every case ran (the temp CSV path differs per run: compare the --set part).
    assert len({line.split("--set", 1)[1] for line in started}) == len(rows)


def test_prop_shipped_system_gives_the_same_rows(client2, tmp_path):
    cases = {"vehicle_dynamics.dry_mass_kg": [30000.0, 40000.0]}
    shared = Study(SYSTEM, cases, OUTPUTS, stop_time=STOP_TIME).run(
        client2, arcc=str(ARCC_BIN), progress=False)
    shipped = Study(SYSTEM, cases, OUTPUTS, stop_time=STOP_TIME).run(
        client2, arcc=str(ARCC_BIN), ship=True, progress=False)
    cols = [c for c in shared.columns if c != "wall_time_s"]
    pd.testing.assert_frame_equal(shared[cols], shipped[cols])
    # The bundle is a self-contained .ssp: the .ssd at its root, every source under resources/.
    import io
    import zipfile
    names = zipfile.ZipFile(io.BytesIO(arcc_cosim.shipping.bundle(SYSTEM))).namelist()
    assert names[0] == "SystemStructure.ssd"
    assert sorted(n.split("_", 1)[1] for n in names[1:]) == sorted(
        ["vehicle_dynamics.ssv", "aerodynamics.ssv", "guidance.ssv",
         "vehicle_dynamics.fmu", "aerodynamics.fmu", "guidance.fmu", "rocket_engine.fmu"])


def test_prop_study_file_on_the_command_line_gives_the_same_rows(client2, tmp_path):
    """`python -m arcc_cosim study.toml` (its own LocalCluster) against the same Monte Carlo
    built in Python; a JSON file with a failing row exits 1 and names the case."""
    (tmp_path / "study.toml").write_text(f'''
system = "{SYSTEM}"
outputs = {json.dumps(OUTPUTS)}
stop_time = {STOP_TIME}
[monte_carlo]
n = 4
seed = 11
[monte_carlo.distributions]
"vehicle_dynamics.dry_mass_kg" = ["normal", 35000.0, 700.0]
''')
    summary = tmp_path / "table.csv"
    p = subprocess.run([sys.executable, "-m", "arcc_cosim", str(tmp_path / "study.toml"),
                        "--workers", "2", "--arcc", str(ARCC_BIN), "--summary", str(summary),
                        "--no-progress"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    cli = pd.read_csv(summary, keep_default_na=False, na_values=[""])
    ref = Study.monte_carlo(SYSTEM, 4, {"vehicle_dynamics.dry_mass_kg": ("normal", 35000.0, 700.0)},
                            11, OUTPUTS, stop_time=STOP_TIME).run(client2, arcc=str(ARCC_BIN),
                                                                   progress=False)
    for col in ["vehicle_dynamics.dry_mass_kg", *OUTPUTS, "case_id"]:
        assert cli[col].tolist() == ref[col].tolist(), col

    (tmp_path / "rows.json").write_text(json.dumps({
        "system": str(SYSTEM), "outputs": OUTPUTS, "stop_time": 1.0,
        "rows": [{"vehicle_dynamics.dry_mass_kg": 35000.0}, {"vehicle_dynamics.dry_mass_kg": -3.0}]}))
    p = subprocess.run([sys.executable, "-m", "arcc_cosim", str(tmp_path / "rows.json"),
                        "--workers", "1", "--arcc", str(ARCC_BIN), "--summary", str(summary),
                        "--no-progress"], capture_output=True, text=True)
    assert p.returncode == 1 and "2 cases (2 run, 0 resumed, 1 failed)" in p.stderr, p.stderr
    assert "vehicle_dynamics.dry_mass_kg=-3.0" in p.stderr and "outside its range" in p.stderr

    (tmp_path / "bad.toml").write_text(f'system = "{SYSTEM}"\nparameters = {{}}\nrows = []\n')
    p = subprocess.run([sys.executable, "-m", "arcc_cosim", str(tmp_path / "bad.toml")],
                       capture_output=True, text=True)
    assert p.returncode == 2 and "exactly one of parameters, monte_carlo, rows" in p.stderr


def test_prop_progress_is_dasks_text_bar(client2, capsys):
    df = Study(SYSTEM, {"vehicle_dynamics.dry_mass_kg": [35000.0, 36000.0]}, OUTPUTS,
               stop_time=1.0).run(client2, arcc=str(ARCC_BIN), progress=True)
    assert (df["error"] == "").all()
    assert "100% Completed" in capsys.readouterr().out


def test_prop_a_run_over_its_timeout_is_killed_and_an_error_row(client2):
    # The whole ascent takes over a second; 0.3 s of wall time cannot be enough for it.
    df = Study(SYSTEM, {}, OUTPUTS, ["guidance.mission_complete"], timeout_s=0.3).run(
        client2, arcc=str(ARCC_BIN), progress=False)
    assert "did not finish within 0.3 s and was killed" in df.loc[0, "error"]
    assert 0.3 <= df.loc[0, "wall_time_s"]


def test_prop_out_dir_on_an_fsspec_store_resumes_too(client2, tmp_path):
    """An object-store URL (fsspec's in-memory file system, which lives in the client process,
    where every result file is written)."""
    import fsspec
    arcc, log = counting_arcc(tmp_path)
    url = f"memory://arcc-cosim-test-{os.getpid()}"
    study = Study(SYSTEM, {"vehicle_dynamics.dry_mass_kg": [30000.0, 40000.0]}, OUTPUTS,
                  stop_time=1.0)
    first = study.run(client2, url, arcc=str(arcc), keep_csv=True, progress=False)
    again = study.run(client2, url, arcc=str(arcc), keep_csv=True, progress=False)
    assert len(invocations(log)) == 2 and again.attrs["skipped"] == 2
    pd.testing.assert_frame_equal(first, again)
    fs = fsspec.filesystem("memory")
    root = url.removeprefix("memory://")
    assert len(fs.ls(f"/{root}/cases")) == 2 and len(fs.ls(f"/{root}/runs")) == 2
    with fs.open(f"/{root}/results.csv") as f:
        table = pd.read_csv(f, dtype={"error": str, "stop_reason": str}).fillna(
            {"error": "", "stop_reason": ""})
    assert table["case_id"].tolist() == first["case_id"].tolist()
    fs.rm(f"/{root}", recursive=True)


def test_prop_one_study_file_runs_in_arcc_sweep_and_on_dask_with_the_same_rows(client2, tmp_path):
    """Issue 17: `arcc sweep --study FILE` (rayon, locally) and the Python package
    (`arcc_cosim.studyfile.load_study`, on Dask) read one TOML file and give the same grid
    in the same order, with the same outputs, bit for bit; rows too."""
    from arcc_cosim.studyfile import load_study

    study = tmp_path / "study.toml"
    study.write_text(f'''
system = "{SYSTEM}"
outputs = ["vehicle_dynamics.speed_m_s", "vehicle_dynamics.mass_kg", "time"]
stop_time = {STOP_TIME}
[parameters]
"vehicle_dynamics.dry_mass_kg" = [35000.0, 36000.0]
"aerodynamics.drag_scale" = [1.0, 1.1, 0.9]
''')
    summary = tmp_path / "sweep.csv"
    subprocess.run([str(ARCC_BIN), "sweep", "--study", str(study), "--summary", str(summary)],
                   check=True, capture_output=True)
    sweep = pd.read_csv(summary)
    df = load_study(study).run(client2, arcc=str(ARCC_BIN), progress=False)
    names = ["vehicle_dynamics.dry_mass_kg", "aerodynamics.drag_scale"]
    # The same cases in the same order (the first key outermost, as itertools.product).
    assert sweep[names].values.tolist() == df[names].values.tolist()
    assert list(sweep.columns[1:3]) == names
    for out in ["vehicle_dynamics.speed_m_s", "vehicle_dynamics.mass_kg"]:
        assert sweep[out].tolist() == df[out].tolist(), out
    assert sweep["end_time_s"].tolist() == df["time"].tolist()

    rows = tmp_path / "rows.json"
    rows.write_text(json.dumps({"system": str(SYSTEM), "outputs": OUTPUTS, "stop_time": STOP_TIME,
                                "rows": [{"vehicle_dynamics.dry_mass_kg": 36500.0},
                                         {"vehicle_dynamics.dry_mass_kg": 34500.0}]}))
    subprocess.run([str(ARCC_BIN), "sweep", "--study", str(rows), "--summary", str(summary)],
                   check=True, capture_output=True)
    sweep = pd.read_csv(summary)
    df = load_study(rows).run(client2, arcc=str(ARCC_BIN), progress=False)
    assert sweep["vehicle_dynamics.mass_kg"].tolist() == df["vehicle_dynamics.mass_kg"].tolist()
    # The Dask-only keys are refused by name.
    bad = tmp_path / "bad.toml"
    bad.write_text(f'system = "{SYSTEM}"\ntimeout_s = 5.0\nrows = [{{ "aerodynamics.drag_scale" = 1.0 }}]\n')
    p = subprocess.run([str(ARCC_BIN), "sweep", "--study", str(bad)], capture_output=True, text=True)
    assert p.returncode != 0 and "timeout_s are options of the Dask runner" in p.stderr, p.stderr
