"""Fault handling of `arcc run`, end to end: each fault gets its message, and the results CSV
stays intact (load and check faults are found before the CSV is opened, so an earlier results
file is untouched; a run that fails mid-way keeps every row up to the failure, readable by
fmpy.util.read_csv)."""
import pathlib
import zipfile

import numpy as np
import pytest
from fmpy.util import read_csv

from master_support import master_fmu, run_arcc, write_ssd

PREVIOUS = "time,x\n0.0,1.0\n"


def run_failing(tmp_path, ssd, *extra):
    out = tmp_path / "results.csv"
    out.write_text(PREVIOUS)
    p = run_arcc("run", ssd, "--out", out, *extra, check=False)
    assert p.returncode == 1, p.stderr
    return p.stderr, out


def repack(src, dst, replace):
    """Copies the FMU archive `src` to `dst`, passing each entry through replace(name, data)."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for item in zin.infolist():
            zout.writestr(item.filename, replace(item.filename, zin.read(item.filename)))
    return dst


def single(tmp_path, fmu):
    return write_ssd(tmp_path, [("g", fmu)], [], stop=1.0, step=0.1)


def test_corrupted_zip(tmp_path):
    bad = tmp_path / "bad.fmu"
    data = master_fmu("mt_gain").read_bytes()
    bad.write_bytes(data[: len(data) // 2])
    err, out = run_failing(tmp_path, single(tmp_path, bad))
    assert "bad.fmu: corrupted or not a zip archive" in err
    assert out.read_text() == PREVIOUS


def test_missing_symbol(tmp_path):
    libm = next(p for p in ["/lib/x86_64-linux-gnu/libm.so.6", "/usr/lib/x86_64-linux-gnu/libm.so.6",
                            "/lib64/libm.so.6"] if pathlib.Path(p).is_file())
    so = pathlib.Path(libm).read_bytes()
    bad = repack(master_fmu("mt_gain"), tmp_path / "nosym.fmu", lambda n, d: so if n.endswith(".so") else d)
    err, out = run_failing(tmp_path, single(tmp_path, bad))
    assert "nosym.fmu: missing symbol fmi2GetTypesPlatform in binaries/linux64/mt_gain.so" in err
    assert out.read_text() == PREVIOUS


def test_malformed_xml(tmp_path):
    bad = repack(master_fmu("mt_gain"), tmp_path / "badxml.fmu",
                 lambda n, d: d[: len(d) - 40] if n == "modelDescription.xml" else d)
    err, out = run_failing(tmp_path, single(tmp_path, bad))
    assert "badxml.fmu/modelDescription.xml: malformed XML" in err
    assert out.read_text() == PREVIOUS


def test_unit_mismatch(tmp_path):
    ssd = write_ssd(tmp_path, [("engine", master_fmu("mt_rocket")), ("body", master_fmu("mt_point_mass"))],
                    [("engine.thrust_n", "body.propellant_flow_kg_s")], stop=1.0, step=0.1)
    err, out = run_failing(tmp_path, ssd)
    assert "SystemStructure.ssd: 1 problem(s) in the connections and settings" in err
    assert "engine.thrust_n -> body.propellant_flow_kg_s: unit mismatch: N (kg.m.s^-2) to kg/s (kg.s^-1)" in err
    assert out.read_text() == PREVIOUS


def test_type_mismatch(tmp_path):
    ssd = write_ssd(tmp_path, [("engine", master_fmu("mt_rocket")), ("body", master_fmu("mt_point_mass"))],
                    [("engine.burnout", "body.force_n")], stop=1.0, step=0.1)
    err, out = run_failing(tmp_path, ssd)
    assert "engine.burnout -> body.force_n: type mismatch: Boolean output to Real input" in err
    assert out.read_text() == PREVIOUS


def test_fmi2error_mid_run_keeps_rows(tmp_path):
    ssd = write_ssd(tmp_path, [("f", master_fmu("mt_faulty"))], [], stop=1.0, step=0.1,
                    params={"f.error_time_s": 0.55})
    err, out = run_failing(tmp_path, ssd)
    assert "f: fmi2DoStep returned fmi2Error at t = 0.5 s" in err
    assert "planned failure at error_time_s = 0.55" in err
    assert "(the 6 rows up to the failure are in" in err
    r = read_csv(out)
    np.testing.assert_allclose(r["time"], [0.0, 0.1, 0.2, 0.3, 0.4, 0.5], rtol=0, atol=1e-12)
    # x' = u = 1: x equals time on every kept row.
    np.testing.assert_allclose(r["f.x"], r["time"], rtol=0, atol=1e-12)


def test_discard_rollback_completes(tmp_path):
    """Steps above 0.03 s are discarded: the master restores, halves and retries, and the run
    reaches the stop time with the integral exact."""
    ssd = write_ssd(tmp_path, [("f", master_fmu("mt_faulty"))], [], stop=1.0, step=0.1,
                    params={"f.max_step_s": 0.03})
    out = tmp_path / "results.csv"
    p = run_arcc("run", ssd, "--out", out)
    assert "20 rejected" in p.stderr
    r = read_csv(out)
    assert r["time"][-1] == pytest.approx(1.0, abs=1e-12)
    assert r["f.x"][-1] == pytest.approx(1.0, abs=1e-12)
    # Without rollback the same Discard ends the run with a clear message.
    p = run_arcc("run", ssd, "--out", out, "--no-rollback", check=False)
    assert p.returncode == 1
    assert "f returned fmi2Discard (it reached t = 0 s, its fmi2LastSuccessfulTime)" in p.stderr
    assert "not every FMU can restore its state" in p.stderr


def test_bad_settings_leave_no_results_file(tmp_path):
    """A setting the master refuses before the first step (a negative tolerance, a negative
    step) is named, and no header-only results file is left behind."""
    ssd = write_ssd(tmp_path, [("f", master_fmu("mt_faulty"))], [], stop=1.0, step=0.1)
    out = tmp_path / "results.csv"
    for args, message in [(["--variable-step", "-1"], "the variable-step tolerance must be a positive number, got -1"),
                          (["--step", "-0.1"], "a positive step (start 0 s, stop 1 s, step -0.1 s)")]:
        p = run_arcc("run", ssd, "--out", out, *args, check=False)
        assert p.returncode == 1, p.stderr
        assert message in p.stderr, p.stderr
        assert "(no results were written)" in p.stderr
        assert not out.exists()
