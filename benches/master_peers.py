"""Peers of the master's benchmark (run by benches/master.rs): the same four-FMU chain
(integrator -> gain -> gain -> integrator, our test FMUs) stepped by an fmpy FMU2Slave loop,
by libcosim pinned to one core, and as an fmu-manipulation-toolbox fmucontainer FMU.
Prints one JSON object: nanoseconds per macro step for each peer that ran.

Usage: master_peers.py FMU_DIR [STEPS [CONTAINER_COPY.fmu]]"""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile

H = 1e-3
CHAIN = [("i1", "mt_integrator"), ("g1", "mt_gain"), ("g2", "mt_gain"), ("i2", "mt_integrator")]
LINKS = [("i1", "x", "g1", "u"), ("g1", "y", "g2", "u"), ("g2", "y", "i2", "u")]


def ssd(sources):
    comps = []
    for name, _ in CHAIN:
        conns = [f'<ssd:Connector name="{p}" kind="output"><ssc:Real/></ssd:Connector>' for a, p, _, _ in LINKS if a == name]
        conns += [f'<ssd:Connector name="{p}" kind="input"><ssc:Real/></ssd:Connector>' for _, _, b, p in LINKS if b == name]
        comps.append(f'<ssd:Component name="{name}" source="{sources[name]}"><ssd:Connectors>{"".join(conns)}</ssd:Connectors></ssd:Component>')
    links = "".join(f'<ssd:Connection startElement="{a}" startConnector="{x}" endElement="{b}" endConnector="{y}"/>' for a, x, b, y in LINKS)
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="chain">
<ssd:System name="root"><ssd:Elements>{"".join(comps)}</ssd:Elements><ssd:Connections>{links}</ssd:Connections></ssd:System>
<ssd:DefaultExperiment startTime="0" stopTime="1000"/></ssd:SystemStructureDescription>'''


def open_slave(path, name, validate=True):
    """An fmpy FMU2Slave of the FMU at `path`, instantiated and initialized at t = 0; also its
    model description."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(str(path), validate=validate)
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s, md


def step_alone(s, steps):
    """ns per fmi2DoStep of `s` alone over `steps` steps; then frees it."""
    t0 = time.perf_counter()
    for n in range(steps):
        s.doStep(n * H, H)
    dt = time.perf_counter() - t0
    s.terminate()
    s.freeInstance()
    return 1e9 * dt / steps


def fmpy_loop(fmus, steps):
    slaves = {}
    for name, fid in CHAIN:
        s, md = open_slave(fmus / f"{fid}.fmu", name)
        slaves[name] = (s, {v.name: v.valueReference for v in md.modelVariables})
    out = {"i1": "x", "g1": "y", "g2": "y", "i2": "x"}
    val = {n: 0.0 for n, _ in CHAIN}
    t0 = time.perf_counter()
    for n in range(steps):
        t = n * H
        for name, _ in CHAIN:
            s, vr = slaves[name]
            for a, _, b, _ in LINKS:
                if b == name:
                    s.setReal([vr["u"]], [val[a]])
            s.doStep(t, H)
            val[name] = s.getReal([vr[out[name]]])[0]
    dt = time.perf_counter() - t0
    for s, _ in slaves.values():
        s.terminate()
        s.freeInstance()
    return 1e9 * dt / steps


def libcosim(d, steps):
    from libcosimpy.CosimExecution import CosimExecution
    os.sched_setaffinity(0, {0})
    ex = CosimExecution.from_ssp_file(str(d), step_size=int(round(H * 1e9)))
    ex.step(10)
    t0 = time.perf_counter()
    ex.step(steps)
    return 1e9 * (time.perf_counter() - t0) / steps


def container(d, fmus, steps):
    res = d / "resources"
    res.mkdir(exist_ok=True)
    for name, fid in CHAIN:
        shutil.copy(fmus / f"{fid}.fmu", res / f"{name}.fmu")
    (d / "SystemStructure.ssd").write_text(ssd({n: f"resources/{n}.fmu" for n, _ in CHAIN}))
    ssp = d / "chain.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        z.write(d / "SystemStructure.ssd", "SystemStructure.ssd")
        for name, _ in CHAIN:
            z.write(res / f"{name}.fmu", f"resources/{name}.fmu")
    exe = pathlib.Path(sys.executable).parent / "fmucontainer"
    subprocess.run([str(exe), "-container", f"{ssp.name}:{H}", "-fmu-directory", str(d)], cwd=d,
                   check=True, capture_output=True)
    fmu = d / "chain.fmu"
    if len(sys.argv) > 3:
        # Kept for the Rust side, which steps the same container with no Python in between.
        shutil.copy(fmu, sys.argv[3])
    # fmpy's schema check rejects the container's description; it loads and runs regardless.
    s, _ = open_slave(fmu, "chain", validate=False)
    return step_alone(s, steps)


def fmpy_call_floor(fmus, steps):
    """One fmpy doStep on one trivial FMU: the Python-side cost inside the container figure."""
    s, _ = open_slave(fmus / "mt_gain.fmu", "floor")
    return step_alone(s, steps)


def main():
    fmus = pathlib.Path(sys.argv[1])
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 20000
    result = {}
    with tempfile.TemporaryDirectory() as tmp:
        d = pathlib.Path(tmp)
        for name, fid in CHAIN:
            shutil.copy(fmus / f"{fid}.fmu", d / f"{name}.fmu")
        (d / "SystemStructure.ssd").write_text(ssd({n: f"{n}.fmu" for n, _ in CHAIN}))
        for key, f in [("fmpy_loop_ns", lambda: fmpy_loop(fmus, steps)),
                       ("fmpy_one_dostep_ns", lambda: fmpy_call_floor(fmus, steps)),
                       ("fmucontainer_ns", lambda: container(d / "c", fmus, steps))]:
            try:
                if key == "fmucontainer_ns":
                    (d / "c").mkdir()
                result[key] = f()
            except Exception as e:  # a peer that cannot run here is reported, not fatal
                result[key.replace("_ns", "_error")] = str(e)[:300]
    # libcosim last: it pins this process to one core.
    with tempfile.TemporaryDirectory() as tmp:
        d = pathlib.Path(tmp)
        for name, fid in CHAIN:
            shutil.copy(fmus / f"{fid}.fmu", d / f"{name}.fmu")
        (d / "SystemStructure.ssd").write_text(ssd({n: f"{n}.fmu" for n, _ in CHAIN}))
        try:
            result["libcosim_1core_ns"] = libcosim(d, steps)
        except Exception as e:
            result["libcosim_error"] = str(e)[:300]
    print(json.dumps(result))


if __name__ == "__main__":
    main()
