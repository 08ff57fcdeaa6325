"""The ARCC ascent (examples/master_ascent) stepped by an independent master: an fmpy
FMU2Slave loop, Gauss-Seidel in the order `arcc check` prints, written here from the .ssd and
the .ssv alone, against our master's CSV over the first 300 s (runway, ejector, ram, scram).

Both masters call the same binaries; the ARCC engine carries warm starts from call to call,
so the loop makes the same calls in the same order as ours (docs/master.md, "Algorithm"):

- initialization: setup, the parameters, initialization mode; every component's outputs in
  Gauss-Seidel order, then its inputs and outputs in that order; the feedthrough propagation;
  exit; every component's outputs; the propagation again;
- each step from t_k = k h to t_k+1, of length t_k+1 - t_k, in Gauss-Seidel order: set the inputs, doStep, get the outputs; then the
  propagation of the feedthrough components that the sweep left stale (an input from a
  component later in the order).
"""
import re
import xml.etree.ElementTree as ET

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.util import read_csv

from conftest import ROOT
from master_support import bound_parameters, run_arcc

SSD = ROOT / "examples" / "master_ascent" / "SystemStructure.ssd"
H = 0.02
STOP = 300.0
NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}


class Slave:
    """One FMU stepped by hand, with its linked inputs and all its outputs by type."""

    def __init__(self, name, path):
        md = read_model_description(str(path))
        self.name = name
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.outputs = {t: [v for v in md.modelVariables if v.causality == "output" and v.type == t]
                        for t in ("Real", "Integer", "Boolean")}
        self.inputs = []  # (variable, source component, source name), in connection order
        self.values = {}

    def set(self, var, value):
        vr = [var.valueReference]
        if var.type == "Real":
            self.fmu.setReal(vr, [value])
        elif var.type == "Integer":
            self.fmu.setInteger(vr, [int(round(value))])
        else:
            self.fmu.setBoolean(vr, [value != 0.0])

    def set_inputs(self, slaves):
        # Reals in one call, then Integers, then Booleans, as our master does.
        for t in ("Real", "Integer", "Boolean"):
            ins = [(v, s, o) for v, s, o in self.inputs if v.type == t]
            if not ins:
                continue
            vrs = [v.valueReference for v, _, _ in ins]
            vals = [slaves[s].values[o] for _, s, o in ins]
            if t == "Real":
                self.fmu.setReal(vrs, vals)
            elif t == "Integer":
                self.fmu.setInteger(vrs, [int(round(x)) for x in vals])
            else:
                self.fmu.setBoolean(vrs, [x != 0.0 for x in vals])

    def get_outputs(self):
        for t, get in (("Real", self.fmu.getReal), ("Integer", self.fmu.getInteger),
                       ("Boolean", self.fmu.getBoolean)):
            vs = self.outputs[t]
            if vs:
                for v, x in zip(vs, get([v.valueReference for v in vs])):
                    self.values[v.name] = float(x)


def check_orders():
    """The Gauss-Seidel and propagation orders `arcc check` prints."""
    p = run_arcc("check", SSD)
    out = p.stdout + p.stderr
    gs = re.search(r"Gauss-Seidel order: (.*)", out).group(1).split(" -> ")
    prop = re.search(r"propagation order: (.*)", out).group(1).split(" -> ")
    return [s.strip() for s in gs], [s.strip() for s in prop]


def independent_run():
    tree = ET.parse(SSD)
    comps = {}
    for c in tree.iter(f"{{{NS['ssd']}}}Component"):
        comps[c.get("name")] = Slave(c.get("name"), (SSD.parent / c.get("source")).resolve())
    for c in tree.iter(f"{{{NS['ssd']}}}Connection"):
        dst = comps[c.get("endElement")]
        dst.inputs.append((dst.vars[c.get("endConnector")], c.get("startElement"), c.get("startConnector")))
    params = bound_parameters(SSD)
    gs, prop = check_orders()
    position = {c: k for k, c in enumerate(gs)}
    # Stale after a sweep: a feedthrough component fed by one stepped after it.
    stale = [c for c in prop if any(position[s] > position[c] for _, s, _ in comps[c].inputs)]
    order = list(comps)  # the .ssd's order, as the master's component indices
    for s in comps.values():
        s.fmu.setupExperiment(startTime=0.0, stopTime=4000.0)
    for name, value in params.items():
        comp, var = name.split(".", 1)
        comps[comp].set(comps[comp].vars[var], value)
    for s in comps.values():
        s.fmu.enterInitializationMode()

    def propagate(which):
        for c in which:
            comps[c].set_inputs(comps)
            comps[c].get_outputs()

    for c in gs:
        comps[c].get_outputs()
    propagate(gs)
    propagate(prop)
    for s in comps.values():
        s.fmu.exitInitializationMode()
    for c in order:
        comps[c].get_outputs()
    propagate(prop)
    rows = {}

    def record(t):
        rows.setdefault("time", []).append(t)
        for s in comps.values():
            for k, v in s.values.items():
                rows.setdefault(f"{s.name}.{k}", []).append(v)

    record(0.0)
    n = int(round(STOP / H))
    for k in range(n):
        # The communication points are k H, the step their difference (as in our master).
        t, t_next = k * H, (STOP if k + 1 == n else (k + 1) * H)
        for c in gs:
            comps[c].set_inputs(comps)
            comps[c].fmu.doStep(t, t_next - t)
            comps[c].get_outputs()
        propagate(stale)
        record(t_next)
    for s in comps.values():
        s.fmu.terminate()
        s.fmu.freeInstance()
    return {k: np.array(v) for k, v in rows.items()}, gs


def test_val_arcc_ascent_matches_independent_fmpy_loop(tmp_path):
    out = tmp_path / "ours.csv"
    run_arcc("run", SSD, "--stop-time", STOP, "--out", out)
    ours = read_csv(out)
    ref, gs = independent_run()
    assert gs == ["vehicle_dynamics", "guidance", "aerodynamics", "engine"]
    assert len(ours) == len(ref["time"]) == int(round(STOP / H)) + 1
    worst = (0.0, "")
    for name in ours.dtype.names:
        a, b = ours[name], ref[name]
        scale = max(np.max(np.abs(b)), 1.0)
        err = np.max(np.abs(a - b) / np.maximum(np.abs(b), scale * 1e-3))
        worst = max(worst, (err, name))
        # 1e-9 relative (the figure), with a floor at 1e-3 of the column's scale for
        # values passing through zero (a flight-path angle, a moment).
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12 * scale, err_msg=name)
    print(f"worst relative difference {worst[0]:.2e} in {worst[1]}")
    # Not a comparison of constants: the flight passes the ejector, ram and scram phases.
    phases = set(np.unique(ours["engine.operating_phase"]))
    assert {0, 1, 2} <= phases, phases
    assert ours["vehicle_dynamics.mach"][-1] > 8.0
