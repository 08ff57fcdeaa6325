"""Helpers of the master's Python tests: test FMUs, PythonFMU builds, systems, running arcc."""
import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig
import textwrap

import pytest

from conftest import ARCC_BIN, ROOT, TARGET

TEST_FMU_DIR = TARGET / "fmu" / "test"
IDS = ["mt_gain", "mt_integrator", "mt_rocket", "mt_point_mass", "mt_faulty"]


def master_fmu(fmu_id: str) -> pathlib.Path:
    """A test FMU from tests/fmus, packaged by the master's Rust tests (built here if missing)."""
    path = TEST_FMU_DIR / f"{fmu_id}.fmu"
    if not path.is_file():
        subprocess.run(
            ["cargo", "test", "--release", "--test", "master_run", "val_integrator"],
            cwd=ROOT, check=True, capture_output=True,
        )
    if not path.is_file():
        pytest.fail(f"{path} is missing after `cargo test --release --test master_run`")
    return path


def python_env() -> dict:
    """The environment a host needs for PythonFMU binaries: libpython preloaded, the venv on
    PYTHONPATH."""
    libdir = sysconfig.get_config_var("LIBDIR")
    ldlib = sysconfig.get_config_var("LDLIBRARY") or f"libpython{sys.version_info.major}.{sys.version_info.minor}.so"
    libpython = pathlib.Path(libdir) / ldlib
    if not libpython.is_file():
        pytest.skip(f"{libpython} not found: PythonFMU binaries need a shared libpython")
    site = sysconfig.get_paths()["purelib"]
    env = dict(os.environ)
    env["LD_PRELOAD"] = str(libpython)
    env["PYTHONPATH"] = os.pathsep.join([site, env.get("PYTHONPATH", "")])
    return env


PY_ROCKET = '''
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class PyRocket(Fmi2Slave):
    author = "arcc-cosim tests"
    description = "Constant-thrust rocket engine: thrust = throttle * thrust_max_n (feedthrough)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.throttle = 1.0
        self.thrust_max_n = 20000.0
        self.register_variable(Real("throttle", causality=Fmi2Causality.input))
        self.register_variable(Real("thrust_max_n", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.fixed))
        self.register_variable(Real("thrust_n", causality=Fmi2Causality.output,
                                    getter=lambda: self.throttle * self.thrust_max_n))

    def do_step(self, current_time, step_size):
        return True
'''

PY_GAIN = '''
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class PyGain(Fmi2Slave):
    author = "arcc-cosim tests"
    description = "y = k u + b, direct feedthrough"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 0.0
        self.k = 1.0
        self.b = 0.0
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("k", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))
        self.register_variable(Real("b", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))
        self.register_variable(Real("y", causality=Fmi2Causality.output, getter=lambda: self.k * self.u + self.b))

    def do_step(self, current_time, step_size):
        return True
'''


def build_pythonfmu(dest: pathlib.Path, name: str, source: str) -> pathlib.Path:
    """Builds `<name>.fmu` with PythonFMU from `source` into `dest`."""
    pytest.importorskip("pythonfmu")
    script = dest / f"{name}.py"
    script.write_text(textwrap.dedent(source))
    subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(script), "-d", str(dest)],
                   check=True, capture_output=True)
    return dest / f"{name}.fmu"


def write_ssd(dest: pathlib.Path, components, connections, stop, step, params=None) -> pathlib.Path:
    """An SSP 1.0 SystemStructure.ssd in `dest`. components: [(name, fmu path)], connections:
    [("a.y", "b.u")], params: {"a.k": 1.0}. FMUs are copied next to the .ssd (libcosim wants
    relative sources)."""
    params = params or {}
    comps = []
    for name, fmu in components:
        local = dest / pathlib.Path(fmu).name
        if not local.exists():
            shutil.copy(fmu, local)
        binds = "".join(
            f'<ssv:Parameter name="{k.split(".", 1)[1]}"><ssv:Real value="{v!r}"/></ssv:Parameter>'
            for k, v in params.items() if k.split(".", 1)[0] == name
        )
        if binds:
            binds = ('<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>'
                     f'<ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>{binds}</ssv:Parameters>'
                     '</ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>')
        # Connectors of the connected variables (libcosim requires them to be declared).
        conn = [f'<ssd:Connector name="{a.split(".", 1)[1]}" kind="output"><ssc:Real/></ssd:Connector>'
                for a, _ in connections if a.split(".", 1)[0] == name]
        conn += [f'<ssd:Connector name="{b.split(".", 1)[1]}" kind="input"><ssc:Real/></ssd:Connector>'
                 for _, b in connections if b.split(".", 1)[0] == name]
        conn = f'<ssd:Connectors>{"".join(conn)}</ssd:Connectors>' if conn else ""
        comps.append(f'<ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" '
                     f'source="{local.name}">{conn}{binds}</ssd:Component>')
    conns = []
    for a, b in connections:
        (ae, ac), (be, bc) = a.split(".", 1), b.split(".", 1)
        conns.append(f'<ssd:Connection startElement="{ae}" startConnector="{ac}" endElement="{be}" endConnector="{bc}"/>')
    text = f'''<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="test">
  <ssd:System name="root">
    <ssd:Elements>{"".join(comps)}</ssd:Elements>
    <ssd:Connections>{"".join(conns)}</ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{stop!r}"><ssd:Annotations>
    <ssc:Annotation type="org.arcc-cosim.master"><Master stepSize="{step!r}"/></ssc:Annotation>
  </ssd:Annotations></ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
'''
    path = dest / "SystemStructure.ssd"
    path.write_text(text)
    return path


def run_arcc(*args, env=None, check=True):
    """Runs the release `arcc` binary; returns the CompletedProcess."""
    if not ARCC_BIN.is_file():
        pytest.fail(f"{ARCC_BIN} is missing: run `cargo build --release` first")
    p = subprocess.run([str(ARCC_BIN), *map(str, args)], capture_output=True, text=True, env=env)
    if check and p.returncode != 0:
        pytest.fail(f"arcc {' '.join(map(str, args))} failed:\n{p.stderr}")
    return p


def bound_parameters(ssd: pathlib.Path) -> dict:
    """Every parameter the .ssd binds on its components (component-level .ssv files):
    {"guidance.transition_mach": 4.0}. Real values as floats, others as text."""
    import xml.etree.ElementTree as ET

    ns_ssd = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
    ns_ssv = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
    out = {}
    for c in ET.parse(ssd).iter(f"{ns_ssd}Component"):
        for b in c.iter(f"{ns_ssd}ParameterBinding"):
            for p in ET.parse(ssd.parent / b.get("source")).iter(f"{ns_ssv}Parameter"):
                (val,) = [e for e in p if e.get("value") is not None]
                value = float(val.get("value")) if val.tag.endswith("Real") else val.get("value")
                out[f"{c.get('name')}.{p.get('name')}"] = value
    return out
