"""fmpy's low-level FMU2Slave: instances, FMU state, GUID check, inexact step sizes."""
import math

import numpy as np
import pytest
from fmpy import extract
from fmpy.fmi2 import FMU2Slave
from fmpy.model_description import read_model_description

from gm import Model, REAL_OUTPUTS, copy_with_patched_xml


@pytest.fixture
def unzipped(fmu_path, workdir):
    return extract(fmu_path, unzipdir=str(workdir / "unzipped"))


def new_slave(model, unzipdir, name, tau=(0.0, 0.0), starts=None):
    s = FMU2Slave(guid=model.guid, unzipDirectory=unzipdir,
                  modelIdentifier=model.model_identifier, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    for k, v in (starts or {}).items():
        s.setReal([model.vr(k)], [v])
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.setReal([model.vr("tau1"), model.vr("tau2")], list(tau))
    return s


def read(model, s):
    vals = s.getReal([model.vr(n) for n in REAL_OUTPUTS])
    cs = s.getInteger([model.vr("contact_state")])
    return tuple(vals) + tuple(cs)


def close(s):
    s.terminate()
    s.freeInstance()


def test_two_instances_independent(model, unzipped):
    stop, h = model.experiment()
    n = 200
    tau1, tau2 = model.balanced_torques()
    cfg_a = dict(tau=(tau1, tau2))
    cfg_b = dict(tau=(0.5 * tau1, 0.0), starts={"w1_start": 2.0})

    def alone(name, cfg):
        s = new_slave(model, unzipped, name, **cfg)
        out = []
        for i in range(n):
            s.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
            out.append(read(model, s))
        close(s)
        return out

    ref_a, ref_b = alone("ref_a", cfg_a), alone("ref_b", cfg_b)
    a = new_slave(model, unzipped, "a", **cfg_a)
    b = new_slave(model, unzipped, "b", **cfg_b)
    got_a, got_b = [], []
    for i in range(n):  # interleaved in one process
        a.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
        b.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
        got_a.append(read(model, a))
        got_b.append(read(model, b))
    close(a)
    close(b)
    assert ref_a != ref_b, "the two configurations should differ"
    assert got_a == ref_a, "instance a changed by instance b"
    assert got_b == ref_b, "instance b changed by instance a"


def test_fmu_state_round_trip(model, unzipped):
    _, h = model.experiment()
    tau1, tau2 = model.balanced_torques()
    s = new_slave(model, unzipped, "state", tau=(tau1, 0.8 * tau2))
    t = 0.0
    for _ in range(50):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    state = s.getFMUstate()
    t_saved, first = t, []
    for _ in range(20):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        first.append(read(model, s))
    s.setFMUstate(state)
    t, again = t_saved, []
    for _ in range(20):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        again.append(read(model, s))
    s.freeFMUstate(state)
    close(s)
    assert first[0] != first[-1], "outputs did not evolve"
    assert again == first, "setFMUstate did not restore the state"


def test_serialized_fmu_state_round_trip(model, unzipped):
    if not model.md.coSimulation.canSerializeFMUstate:
        pytest.skip("canSerializeFMUstate is false")
    _, h = model.experiment()
    tau1, tau2 = model.balanced_torques()
    s = new_slave(model, unzipped, "ser", tau=(tau1, 0.9 * tau2))
    for i in range(30):
        s.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    s.freeFMUstate(state)
    ref = []
    for i in range(30, 45):
        s.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
        ref.append(read(model, s))
    close(s)
    # restore the bytes into a fresh instance
    s2 = new_slave(model, unzipped, "ser2")
    state2 = s2.deSerializeFMUstate(blob)
    s2.setFMUstate(state2)
    s2.freeFMUstate(state2)
    s2.setReal([model.vr("tau1"), model.vr("tau2")], [tau1, 0.9 * tau2])
    got = []
    for i in range(30, 45):
        s2.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
        got.append(read(model, s2))
    close(s2)
    assert got == ref, "deserialized state does not reproduce the steps"


def test_wrong_guid_fails_to_instantiate(fmu_path, model, workdir):
    bad = copy_with_patched_xml(fmu_path, workdir / "bad.fmu",
                                lambda x: x.replace(model.guid, "{00000000-0000-0000-0000-000000000000}"))
    md = read_model_description(str(bad))
    assert md.guid != model.guid
    unz = extract(str(bad), unzipdir=str(workdir / "bad"))
    s = FMU2Slave(guid=md.guid, unzipDirectory=unz,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
    with pytest.raises(Exception, match="(?i)instantiate"):
        s.instantiate()


def test_inexact_and_variable_step_sizes(model, unzipped):
    """Importers send e.g. 0.0099999999999999985 for 0.01; the step size may change."""
    _, h = model.experiment()
    tau1, tau2 = model.balanced_torques()
    s = new_slave(model, unzipped, "steps", tau=(tau1, tau2))
    t = 0.0
    for i in range(300):
        step = h * (1 - 1e-15) if i % 3 == 0 else (h * 0.37 if i % 3 == 1 else h * 1.9)
        s.doStep(currentCommunicationPoint=t, communicationStepSize=step)  # raises on error
        t += step
        assert all(math.isfinite(v) for v in read(model, s))
    close(s)


def test_error_is_logged_with_instance_name_and_environment(model, unzipped):
    """An invalid value reference is an error, logged through the importer's logger with the
    instance name given at instantiation and componentEnvironment passed back unchanged."""
    from ctypes import byref, c_void_p
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy

    got = []

    def logger(env, instance, status, category, message):
        got.append((env, instance.decode(), status, category.decode(), message.decode()))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    cb.componentEnvironment = c_void_p(0x5EA1)
    addLoggerProxy(byref(cb))  # formats the variadic message before it reaches Python

    s = FMU2Slave(guid=model.guid, unzipDirectory=unzipped,
                  modelIdentifier=model.model_identifier, instanceName="gear_log")
    s.instantiate(callbacks=cb, loggingOn=True)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    bad_vr = max(v.valueReference for v in model.md.modelVariables) + 1000
    with pytest.raises(Exception):
        s.getReal([bad_vr])
    close(s)
    errors = [g for g in got if g[2] >= 3]  # fmi2Error, fmi2Fatal
    assert errors, f"no error was logged; messages: {got}"
    env, inst, _, _, msg = errors[0]
    assert inst == "gear_log", f"logged with instance name {inst!r}"
    assert env == 0x5EA1, f"componentEnvironment came back as {env!r}"
    assert msg.strip(), "empty log message"


@pytest.mark.parametrize("form", ["uri", "uri_slash", "four_slashes", "missing_folder"])
def test_resource_location_forms(model, unzipped, form):
    """Importers pass the resources location in several spellings; all must instantiate."""
    from ctypes import byref
    from pathlib import Path
    from fmpy.fmi2 import defaultCallbacks, fmi2CoSimulation

    res = Path(unzipped, "resources").resolve()
    loc = {"uri": res.as_uri(), "uri_slash": res.as_uri() + "/",
           "four_slashes": "file:///" + str(res),
           "missing_folder": (res.parent / "no_such_resources").as_uri()}[form]
    s = FMU2Slave(guid=model.guid, unzipDirectory=unzipped,
                  modelIdentifier=model.model_identifier, instanceName=f"res_{form}")
    s.callbacks = defaultCallbacks
    s.component = s.fmi2Instantiate(s.instanceName.encode(), fmi2CoSimulation, model.guid.encode(),
                                    loc.encode(), byref(s.callbacks), False, False)
    assert s.component, f"fmi2Instantiate returned NULL for fmuResourceLocation={loc}"
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    _, h = model.experiment()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)
    close(s)
