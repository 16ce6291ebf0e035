"""GearMesh3.fmu, the FMI 3.0 co-simulation FMU of the same model: the checkers accept it,
fmpy runs it (simulate_fmu and FMU3Slave), and it steps exactly as GearMesh.fmu does."""
import os
import subprocess

import numpy as np
import pytest
from fmpy import extract, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from gm import Model, which_in_venv

START = {"tau1": 10.0, "tau2": 13.0, "w1_start": 100.0, "backlash_half": 1e-5}
COMPARED = ("w1", "mesh_force", "dte", "mesh_force_max", "mesh_force_min", "te")


@pytest.fixture(scope="session")
def fmu3_path():
    p = os.environ.get("GEARMESH3_FMU")
    if p and os.path.isfile(p):
        return p
    if os.environ.get("GEARMESH_REQUIRE_FMU") == "1":
        pytest.fail("GEARMESH3_FMU is not set (tests/run sets it)")
    pytest.skip("no GearMesh3.fmu: set GEARMESH3_FMU or run tests/run")


@pytest.fixture(scope="session")
def model3(fmu3_path):
    return Model(fmu3_path)


def test_checkers_accept_it(fmu3_path):
    for cmd in ([which_in_venv("fmpy"), "validate", fmu3_path],
                [which_in_venv("fmutool"), "-input", fmu3_path, "-check"]):
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=300, check=False)
        out = p.stdout + p.stderr
        assert p.returncode == 0, out
    assert "compliant with FMI-3.0" in out, out
    assert "No semantic error" in out, out


def test_interface(model3, model):
    md = model3.md
    assert md.fmiVersion == "3.0"
    assert md.guid == model.md.guid, "one table, one token for both FMUs"
    assert md.coSimulation.modelIdentifier == model.md.coSimulation.modelIdentifier
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    v = model3.vars
    assert v["time"].causality == "independent"
    for array, size in (("k_cos", "k_harmonics"), ("te_sin", "te_harmonics"),
                        ("pitch_dev", "pitch_teeth")):
        assert v[size].type == "UInt64" and v[size].causality == "structuralParameter"
        assert v[array].dimensions[0].variable.name == size
        assert v[array].shape == (int(v[size].start),)
    assert v["z1"].type == "Int32" and v["mesh_force"].type == "Float64"
    # The FMI 2.0 FMU's scalar elements are the FMI 3.0 arrays' elements.
    assert len(v["k_cos"].start.split()) == sum(1 for n in model.vars if n.startswith("k_cos["))


def test_simulate_fmu_matches_fmi2(fmu_path, fmu3_path):
    k_cos = [0.0] * 32
    k_cos[0] = 1e7
    k_sin = [0.0] * 32
    k_sin[1] = 2e6
    r2 = simulate_fmu(fmu_path, stop_time=0.01, output_interval=1e-4,
                      start_values=dict(START, **{"k_harmonics": 2, "k_cos[1]": 1e7,
                                                  "k_sin[2]": 2e6}))
    r3 = simulate_fmu(fmu3_path, stop_time=0.01, output_interval=1e-4,
                      start_values=dict(START, k_cos=k_cos, k_sin=k_sin))
    assert len(r2) == len(r3) == 101
    for n in COMPARED:
        np.testing.assert_array_equal(r3[n], r2[n], err_msg=n)
    assert r3["mesh_force"][-1] > 100.0


def test_fmu3slave_with_structural_parameters(fmu_path, fmu3_path, model, model3, workdir):
    """The low-level API: Configuration Mode to shrink the arrays, whole-array sets, steps,
    FMU state serialization; against FMU2Slave with the same parameters."""
    d3 = extract(fmu3_path, unzipdir=str(workdir / "u3"))
    d2 = extract(fmu_path, unzipdir=str(workdir / "u2"))
    vr3 = {n: x.valueReference for n, x in model3.vars.items()}
    s3 = FMU3Slave(guid=model3.guid, unzipDirectory=d3,
                   modelIdentifier=model3.md.coSimulation.modelIdentifier, instanceName="m3")
    s3.instantiate()
    s3.enterConfigurationMode()
    s3.setUInt64([vr3["k_harmonics"]], [2])
    s3.exitConfigurationMode()
    s3.setFloat64([vr3[k] for k in START], list(START.values()))
    s3.setFloat64([vr3["k_cos"], vr3["k_sin"]], [1e7, 0.0, 0.0, 2e6])
    s3.enterInitializationMode(startTime=0.0)
    s3.exitInitializationMode()

    s2 = FMU2Slave(guid=model.guid, unzipDirectory=d2,
                   modelIdentifier=model.model_identifier, instanceName="m2")
    s2.instantiate()
    s2.setupExperiment(startTime=0.0)
    s2.setReal([model.vr(k) for k in START], list(START.values()))
    s2.setInteger([model.vr("k_harmonics")], [2])
    s2.setReal([model.vr("k_cos[1]"), model.vr("k_sin[2]")], [1e7, 2e6])
    s2.enterInitializationMode()
    s2.exitInitializationMode()

    out3 = [vr3[n] for n in COMPARED]
    out2 = [model.vr(n) for n in COMPARED]
    h, t = 1e-4, 0.0
    saved = None
    for k in range(50):
        s2.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        s3.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        assert s3.getFloat64(out3) == s2.getReal(out2), f"step {k}"
        if k == 24:
            saved = s3.serializeFMUState(s3.getFMUState())
            at = s3.getFloat64(out3)
    assert s3.getFloat64([vr3["k_cos"]], nValues=2) == [1e7, 0.0]
    s3.setFMUState(s3.deserializeFMUState(saved))
    assert s3.getFloat64(out3) == at
    for s in (s2, s3):
        s.terminate()
        s.freeInstance()
