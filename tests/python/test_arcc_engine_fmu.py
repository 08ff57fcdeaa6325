"""The arcc_engine FMU in fmpy: it gives what the core gives (through the `arcc engine`
calculator, the same core without FMI; to the last bit from a cold start, to 1e-8 simulated
from its start values), drops in for rocket_engine by name, and refuses an input outside its
range with a message."""
import json

import fmpy
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import fmu_path
from master_support import run_arcc


def core(mach, altitude_m, throttle=1.0, of=6.0):
    p = run_arcc("engine", "--mach", mach, "--altitude-m", altitude_m, "--throttle", throttle,
                 "--of", of, "--json")
    return json.loads(p.stdout)


@pytest.mark.parametrize("mach,altitude_m", [(0.0, 0.0), (3.0, 17700.0), (6.0, 27000.0)])
def test_prop_fmu_matches_the_core(mach, altitude_m):
    c = core(mach, altitude_m)
    inputs = np.array([(0.0, mach, c["inputs"]["ambient_pressure_pa"],
                        c["inputs"]["ambient_temperature_k"], 1.0)],
                      dtype=[("time", float), ("mach", float), ("ambient_pressure_pa", float),
                             ("ambient_temperature_k", float), ("throttle", float)])
    r = fmpy.simulate_fmu(str(fmu_path("arcc_engine")), stop_time=0.2, step_size=0.1, input=inputs,
                          output=["thrust_axial_n", "air_flow_kg_s", "specific_impulse_s",
                                  "operating_phase", "station_5_pressure_pa"])
    phases = {"Ejector": 0, "Ram": 1, "Scram": 2, "Rocket": 3}
    assert (r["operating_phase"] == phases[c["operating_phase"]]).all()
    # 1e-8: the same code; the FMU evaluates several times during initialization, so its
    # equilibrium warm starts differ from the calculator's cold ones (the Newton tolerance of
    # thermo is 1e-10 relative), and the burner's adaptive march (1e-7 per step on integrals
    # of about 1 % of the exit's impulse and flow) may take other steps from inputs that
    # differ at that level: 1.2e-9 measured at M 3.
    for name in ["thrust_axial_n", "air_flow_kg_s", "specific_impulse_s"]:
        np.testing.assert_allclose(r[name][-1], c[name], rtol=1e-8, err_msg=name)


# The FMU's station outputs and the calculator's station table (stations 1, 2 rocket exit,
# 3 air, 4, 5 and e of its eight rows).
STATIONS = {"1": 0, "2": 2, "3": 3, "4": 5, "5": 6, "e": 7}


@pytest.mark.parametrize("mach,altitude_m,throttle,of",
                         [(0.0, 0.0, 1.0, 6.0), (0.8, 2000.0, 0.6, 5.0), (3.0, 17700.0, 1.0, 6.0),
                          (6.0, 27000.0, 0.8, 5.0), (10.0, 34000.0, 1.0, 6.0)])
def test_prop_fmu_matches_the_core_exactly_from_a_cold_start(mach, altitude_m, throttle, of):
    """Inputs set in initialization mode: the FMU's first evaluation, at fmi2ExitInitialization-
    Mode, starts cold as the calculator's does, so the two are the same computation: 1e-12
    relative (measured: equal to the last bit; JSON carries doubles exactly)."""
    c = core(mach, altitude_m, throttle, of)
    path = str(fmu_path("arcc_engine"))
    md = read_model_description(path)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="cold")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        x = c["inputs"]
        names = ["mach", "ambient_pressure_pa", "ambient_temperature_k", "alpha_rad", "throttle",
                 "mixture_ratio", "duct_equivalence_ratio"]
        fmu.setReal([vrs[n] for n in names], [x[n] for n in names])
        fmu.exitInitializationMode()
        pairs = [(n, c[n]) for n in ["thrust_axial_n", "thrust_normal_n", "thrust_moment_nm",
                                     "propellant_flow_kg_s", "lox_flow_kg_s", "lh2_flow_kg_s",
                                     "air_flow_kg_s", "specific_impulse_s", "thrust_augmentation",
                                     "chamber_pressure_pa", "nozzle_exit_mach"]]
        for st, row in STATIONS.items():
            s = c["stations"][row]
            pairs += [(f"station_{st}_pressure_pa", s["p_pa"]),
                      (f"station_{st}_temperature_k", s["t_k"]), (f"station_{st}_mach", s["mach"])]
        got = fmu.getReal([vrs[n] for n, _ in pairs])
        worst = 0.0
        for (name, want), value in zip(pairs, got):
            worst = max(worst, abs(value - want) / max(abs(want), 1e-300))
            assert value == pytest.approx(want, rel=1e-12, abs=1e-300), name
        phases = {"Ejector": 0, "Ram": 1, "Scram": 2, "Rocket": 3}
        assert fmu.getInteger([vrs["operating_phase"]])[0] == phases[c["operating_phase"]]
        print(f"M {mach}: largest relative difference {worst:.1e} over {len(pairs)} outputs")
    finally:
        fmu.terminate()
        fmu.freeInstance()


def test_prop_empty_tanks_give_nothing():
    r = fmpy.simulate_fmu(str(fmu_path("arcc_engine")), stop_time=0.2, step_size=0.1,
                          start_values={"throttle": 1.0, "propellant_exhausted": True},
                          output=["thrust_axial_n", "propellant_flow_kg_s"])
    assert (r["thrust_axial_n"] == 0.0).all() and (r["propellant_flow_kg_s"] == 0.0).all()


def test_prop_every_rocket_engine_variable_exists_with_the_same_causality():
    ours = {v.name: v for v in fmpy.read_model_description(str(fmu_path("arcc_engine"))).modelVariables}
    for v in fmpy.read_model_description(str(fmu_path("rocket_engine"))).modelVariables:
        if v.causality == "parameter":
            continue
        assert v.name in ours, v.name
        assert (ours[v.name].causality, ours[v.name].type, ours[v.name].unit) == (v.causality, v.type, v.unit), v.name


def test_prop_an_input_out_of_range_is_refused_with_its_name():
    messages = []

    def logger(_env, _name, _status, _category, message):
        messages.append(message.decode() if isinstance(message, bytes) else str(message))

    with pytest.raises(Exception):
        fmpy.simulate_fmu(str(fmu_path("arcc_engine")), stop_time=0.2, step_size=0.1,
                          start_values={"mixture_ratio": 9.5}, logger=logger)
    assert any("mixture_ratio" in m for m in messages), messages


def test_prop_drops_into_the_ascent_system_by_its_source_alone(tmp_path):
    """The ascent's system with `source=` changed from rocket_engine to arcc_engine passes
    `arcc check` (types, causality, units) and flies its first 20 s from the runway."""
    from conftest import ROOT
    src = ROOT / "examples" / "rocket_ascent"
    ssd = (src / "SystemStructure.ssd").read_text()
    assert "rocket_engine.fmu" in ssd
    fmu_dir = (ROOT / "target" / "fmu").as_posix()
    ssd = ssd.replace("../../target/fmu", fmu_dir).replace("rocket_engine.fmu", "arcc_engine.fmu")
    (tmp_path / "SystemStructure.ssd").write_text(ssd)
    for ssv in src.glob("*.ssv"):  # the component-level parameter sets
        (tmp_path / ssv.name).write_text(ssv.read_text())
    run_arcc("check", tmp_path / "SystemStructure.ssd")
    out = tmp_path / "r.csv"
    run_arcc("run", tmp_path / "SystemStructure.ssd", "--stop-time", "20", "--out", out,
             "--output-interval", "1")
    from fmpy.util import read_csv
    r = read_csv(out)
    assert r["engine.thrust_axial_n"][-1] > 1e6
    assert r["engine.air_flow_kg_s"][-1] > 0.0  # the ejector breathes on the runway
    assert r["vehicle_dynamics.speed_m_s"][-1] > r["vehicle_dynamics.speed_m_s"][0]
