"""The Windows binaries (issue 13): every packaged FMU holds binaries/win64/<id>.dll beside
binaries/linux64/<id>.so (`arcc package --win64`, cross-compiled for x86_64-pc-windows-gnu
with mingw-w64), the DLL exports every fmi2 function the Linux library does, and one FMU runs
under Wine through a tiny C host (tests/win64/host.c, built here with mingw-w64) to the same
trajectory as its Linux binary in our master.

The FMI 3.0 archives (target/fmu3/<id>.fmu) hold the same libraries as
binaries/x86_64-windows/<id>.dll; every one of them runs under Wine through the FMI 3.0 host
(tests/win64/host3.c) to the outputs that fmpy gets from the archive's Linux library.

The tools (x86_64-w64-mingw32-gcc, -objdump, wine) come from Debian's gcc-mingw-w64-x86-64 and
wine64; `.ci/run` installs them and sets ARCC_REQUIRE_WIN64=1, so that in CI a missing tool is
a failure, not a skip.
"""
import os
import pathlib
import shutil
import subprocess
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.util import read_csv

from conftest import FMU_DIR, ROOT
from master_support import run_arcc
from test_fmi3_fmus import CASES as FMI3_CASES

IDS = sorted(p.name for p in (ROOT / "fmus").iterdir() if (p / "Cargo.toml").is_file())
HOST_C = ROOT / "tests" / "win64" / "host.c"
HOST3_C = ROOT / "tests" / "win64" / "host3.c"
FMU3_DIR = FMU_DIR.with_name("fmu3")
FMI3_IDS = sorted(p.stem for p in (ROOT / "modeldescriptions" / "fmi3").glob("*.xml"))
SHIM_C = ROOT / "tests" / "win64" / "bcryptprimitives.c"


def tool(name: str) -> str:
    path = shutil.which(name)
    if path is None:
        message = f"{name} not found (Debian: gcc-mingw-w64-x86-64, wine64)"
        if os.environ.get("ARCC_REQUIRE_WIN64") == "1":
            pytest.fail(message)
        pytest.skip(message)
    return path


def archive(fmu_id: str) -> zipfile.ZipFile:
    path = FMU_DIR / f"{fmu_id}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -- package --win64` first")
    return zipfile.ZipFile(path)


def exports(objdump: str, path: pathlib.Path, dynamic: bool) -> set:
    flag = "-T" if dynamic else "-p"
    out = subprocess.run([objdump, flag, str(path)], check=True, capture_output=True, text=True).stdout
    return {w for line in out.splitlines() for w in line.split() if w.startswith("fmi2")}


@pytest.mark.parametrize("fmu_id", IDS)
def test_prop_every_fmu_holds_a_win64_dll_exporting_every_fmi2_function(fmu_id, tmp_path):
    objdump = tool("x86_64-w64-mingw32-objdump")
    with archive(fmu_id) as z:
        names = z.namelist()
        assert f"binaries/linux64/{fmu_id}.so" in names
        assert f"binaries/win64/{fmu_id}.dll" in names, names
        z.extract(f"binaries/win64/{fmu_id}.dll", tmp_path)
        z.extract(f"binaries/linux64/{fmu_id}.so", tmp_path)
    dll = exports(objdump, tmp_path / "binaries" / "win64" / f"{fmu_id}.dll", dynamic=False)
    so = exports("objdump", tmp_path / "binaries" / "linux64" / f"{fmu_id}.so", dynamic=True)
    # The FMI 2.0 co-simulation interface (FMI 2.0.4, sections 2.1 and 4.2).
    cs = {"fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
          "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
          "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
          "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean",
          "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
          "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
          "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
          "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
          "fmi2GetBooleanStatus", "fmi2GetStringStatus"}
    assert cs <= so, cs - so
    assert dll == so, (dll ^ so)


def test_val_vehicle_dynamics_dll_under_wine_matches_the_linux_binary(tmp_path):
    """vehicle_dynamics coasting from 200 km at 7400 m/s for 60 s in 50 ms steps: the DLL
    under Wine and the .so in our master agree to 1e-12 relative. They are the same Rust
    code; only the C math libraries (mingw-w64's against glibc's sin, cos, atan2, exp) round
    differently in the last bit (measured: 9e-15 relative on the altitude after 60 s, 2.6e-12
    relative on the flight-path angle near zero, 6e-16 rad)."""
    gcc = tool("x86_64-w64-mingw32-gcc")
    wine = tool("wine")
    host = tmp_path / "host.exe"
    subprocess.run([gcc, "-O2", "-Wall", "-Werror", "-o", str(host), str(HOST_C)], check=True)
    # Wine 8.0 lacks bcryptprimitives.dll, which Rust's std imports (see the file's comment).
    subprocess.run([gcc, "-O2", "-Wall", "-Werror", "-shared", "-o", str(tmp_path / "bcryptprimitives.dll"),
                    str(SHIM_C), "-ladvapi32"], check=True)
    with archive("vehicle_dynamics") as z:
        z.extract("binaries/win64/vehicle_dynamics.dll", tmp_path)
        md = z.read("modelDescription.xml").decode()
    guid = md.split('guid="', 1)[1].split('"', 1)[0]
    vr = {}
    for name in ["start_in_flight", "initial_altitude_m", "initial_speed_m_s", "altitude_m", "speed_m_s",
                 "latitude_rad", "flight_path_angle_rad"]:
        vr[name] = md.split(f'name="{name}" valueReference="', 1)[1].split('"', 1)[0]
    outputs = ["altitude_m", "speed_m_s", "latitude_rad", "flight_path_angle_rad"]
    dll = "Z:" + str(tmp_path / "binaries" / "win64" / "vehicle_dynamics.dll").replace("/", "\\")
    env = dict(os.environ, WINEPREFIX=str(tmp_path / "wineprefix"), WINEDEBUG="-all")
    p = subprocess.run([wine, str(host), dll, guid, "file:///", "0.05", "1200", f"b{vr['start_in_flight']}=1",
                        f"{vr['initial_altitude_m']}=200000", f"{vr['initial_speed_m_s']}=7400",
                        *[vr[o] for o in outputs]], capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    lines = [line.split() for line in p.stdout.splitlines() if line.strip()]
    wine_rows = np.array([float(v) for _, _, v in lines]).reshape(-1, len(outputs))
    out = tmp_path / "linux.csv"
    run_arcc("run", FMU_DIR / "vehicle_dynamics.fmu", "--set", "vehicle_dynamics.start_in_flight=true",
             "--set", "vehicle_dynamics.initial_altitude_m=200000", "--set", "vehicle_dynamics.initial_speed_m_s=7400",
             "--step", "0.05", "--stop-time", "60",
             "--record", ",".join(f"vehicle_dynamics.{o}" for o in outputs), "--out", out)
    ours = read_csv(out)
    assert len(ours) == len(wine_rows) == 1201
    for k, o in enumerate(outputs):
        col = ours[f"vehicle_dynamics.{o}"]
        # The flight-path angle comes from r.v / (|r| |v|) near 0, so its rounding is absolute,
        # about 1e-16 rad (measured 6e-16): hence the floor of 1e-14 on the absolute bound.
        atol = max(1e-12 * np.max(np.abs(col)), 1e-14)
        np.testing.assert_allclose(wine_rows[:, k], col, rtol=1e-12, atol=atol, err_msg=o)
    # A real trajectory: the vehicle has moved along its orbit.
    assert ours["vehicle_dynamics.latitude_rad"][-1] != ours["vehicle_dynamics.latitude_rad"][0]


@pytest.fixture(scope="module")
def fmi3_host(tmp_path_factory):
    """host3.exe with the bcryptprimitives.dll stand-in beside it, and a Wine prefix, built
    once for the FMI 3.0 runs."""
    gcc = tool("x86_64-w64-mingw32-gcc")
    wine = tool("wine")
    d = tmp_path_factory.mktemp("win64_fmi3")
    host = d / "host3.exe"
    subprocess.run([gcc, "-O2", "-Wall", "-Wextra", "-Werror", "-o", str(host), str(HOST3_C)], check=True)
    subprocess.run([gcc, "-O2", "-Wall", "-Werror", "-shared", "-o", str(d / "bcryptprimitives.dll"),
                    str(SHIM_C), "-ladvapi32"], check=True)
    env = dict(os.environ, WINEPREFIX=str(d / "wineprefix"), WINEDEBUG="-all")
    return wine, host, env


def host3_arguments(md, case) -> tuple:
    """The start values and constant inputs of a test_fmi3_fmus case as host3 arguments
    (VR=VALUE, iVR=VALUE for an input, bVR=0|1), and the Float64 outputs (name, vr)."""
    var = {v.name: v for v in md.modelVariables}
    args = []
    values = dict(case.get("start_values", {}))
    inputs = case.get("input")
    if inputs is not None:
        values.update({n: inputs[n][0].item() for n in inputs.dtype.names if n != "time"})
    for name, x in values.items():
        v = var[name]
        if v.type == "Boolean":
            args.append(f"b{v.valueReference}={int(bool(x))}")
        else:
            assert v.type == "Float64", (name, v.type)
            prefix = "i" if v.causality == "input" else ""
            args.append(f"{prefix}{v.valueReference}={float(x)!r}")  # repr: the same double back
    outputs = [(v.name, v.valueReference) for v in md.modelVariables
               if v.causality == "output" and v.type == "Float64"]
    return args, outputs


# The bound on |Wine - Linux| / |Linux| for each FMU's outputs: at the first communication
# point, and after it. The same Rust code compiled for two targets; only the C math libraries
# underneath (mingw-w64's msvcrt against glibc: pow, exp, log, sin, cos, atan2) may round
# differently in the last bit. Measured on these cases: aerodynamics, guidance and
# rocket_engine bit-identical; vehicle_dynamics 5e-13 at most (the density's exponential,
# through the dynamic pressure), hence 1e-11 for the explicit models. arcc_engine closes its
# cycle by iterative searches (Brent on the air flow to 1e-10 of its bracket, the burner's
# equilibrium) which start cold at t = 0, where a last-bit difference steers them to another
# point within their tolerances: 3.4e-5 on station 5's pressure (the nearly choked station;
# 1.3e-6 on the thrust); from the next point on they start warm from the previous answer, and
# agree to 1.6e-9. Hence 1e-4, then 1e-7. Any ABI mistake (an argument in the wrong place, a
# bool read as an int, an input not set) is orders of magnitude larger.
WINE_RTOL = {"arcc_engine": (1e-4, 1e-7)}
WINE_RTOL_EXPLICIT = (1e-11, 1e-11)


@pytest.mark.parametrize("fmu_id", FMI3_IDS)
def test_prop_fmi3_dll_under_wine_matches_the_linux_library_in_fmpy(fmu_id, fmi3_host, tmp_path):
    """Every FMI 3.0 FMU's Windows DLL, run under Wine by host3.c on the case of
    test_fmi3_fmus.py (its start values, its constant inputs, its step as the communication step,
    its stop time), against fmpy's run of the same archive's Linux library: the same calls on
    the same time grid (fmpy's communication points k h, each step the difference of two) give
    every Float64 output to the bound of WINE_RTOL (see there why)."""
    wine, host, env = fmi3_host
    path = FMU3_DIR / f"{fmu_id}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -- package --win64` first")
    dll_name = f"binaries/x86_64-windows/{fmu_id}.dll"
    with zipfile.ZipFile(path) as z:
        if dll_name not in z.namelist():
            # Packaged without --win64 (scripts/test-all does it only with the Rust target and
            # mingw-w64 there): a skip, but a failure in CI, as for a missing tool.
            message = f"{path} has no {dll_name}: run `cargo run --release -- package --win64`"
            if os.environ.get("ARCC_REQUIRE_WIN64") == "1":
                pytest.fail(message)
            pytest.skip(message)
        z.extract(dll_name, tmp_path)
    md = fmpy.read_model_description(str(path))
    case = FMI3_CASES[fmu_id]
    steps = round(case["stop_time"] / case["step_size"])
    args, outputs = host3_arguments(md, case)
    assert outputs, fmu_id
    dll = "Z:" + str(tmp_path / dll_name).replace("/", "\\")
    p = subprocess.run([wine, str(host), dll, md.instantiationToken, repr(case["step_size"]), str(steps),
                        *args, *[str(vr) for _, vr in outputs]],
                       capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    lines = [line.split() for line in p.stdout.splitlines() if line.strip()]
    assert len(lines) == (steps + 1) * len(outputs), p.stdout[-2000:]
    wine_time = np.array([float(t) for t, _, _ in lines]).reshape(-1, len(outputs))[:, 0]
    wine_rows = np.array([float(v) for _, _, v in lines]).reshape(-1, len(outputs))

    # fmpy's Co-Simulation communication step is its output interval (by default the
    # model's defaultExperiment stepSize, not `step_size`): the case's step, given as that.
    ours = fmpy.simulate_fmu(str(path), **case, output_interval=case["step_size"])
    assert len(ours) == steps + 1
    # The same communication points, exactly: both are k h.
    np.testing.assert_array_equal(wine_time, ours["time"])
    # Not a run of zeros, which two broken builds could agree on.
    assert any(np.any(ours[n] != 0.0) for n, _ in outputs), fmu_id
    first, after = WINE_RTOL.get(fmu_id, WINE_RTOL_EXPLICIT)
    for k, (name, _) in enumerate(outputs):
        # atol 0: an exact zero on one side must be an exact zero on the other.
        np.testing.assert_allclose(wine_rows[:1, k], ours[name][:1], rtol=first, atol=0.0,
                                   err_msg=f"{name} at t = 0")
        np.testing.assert_allclose(wine_rows[1:, k], ours[name][1:], rtol=after, atol=0.0, err_msg=name)
