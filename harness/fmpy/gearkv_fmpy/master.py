"""GearMesh.fmu stepped against the Python drivetrain through fmpy's FMU2Slave, with the
coupling scheme of gearkv's master (harness/src/master.rs):

at t_n the drivetrain gives the torques tau1, tau2 and their rates from the motions at t_n; the
FMU steps over [t_n, t_n + h] with the torques ramped by those rates
(fmi2SetRealInputDerivatives, when the FMU can interpolate inputs); then the drivetrain
integrates over the same interval with the pinion and gear motions interpolated linearly
between the FMU's outputs at t_n and t_n + h.
"""
import math
import shutil

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from .drivetrain import Drivetrain, GearSide, State

#: Largest omega_c*h accepted for an explicit shaft coupling (as gearkv).
MAX_COUPLING_PRODUCT = 0.3

REAL_OUTPUTS = ("phi1", "w1", "phi2", "w2", "mesh_force", "mesh_force_max", "mesh_force_min",
                "mesh_force_mean", "dte", "dte_max", "dte_min", "time_separated",
                "time_back_contact", "mesh_stiffness")
SAMPLE_KEYS = ("t",) + REAL_OUTPUTS + ("contact_state", "tau1", "tau2")


class CouplingError(Exception):
    pass


def shaft_rates(train, j1, j2):
    """(name, omega_c) of each shaft with the inertias on its two sides, rad/s."""
    rates = []
    if train.kind == "constant_torque":
        return rates
    jm = 1.0 / train.jm if train.kind == "pi_motor" else 0.0
    rates.append(("input_shaft", math.sqrt(train.input_shaft.stiffness_nm_per_rad * (1.0 / j1 + jm))))
    if train.output_shaft is not None:
        rates.append(("output_shaft", math.sqrt(train.output_shaft.stiffness_nm_per_rad
                                                * (1.0 / j2 + 1.0 / train.load_inertia))))
    return rates


def set_start_values(fmu, md_vars, values):
    """Sets {name: value} on an FMU2Slave by type (bool before int: bool is an int in Python)."""
    reals, ints, bools = [], [], []
    for name, v in values.items():
        if name not in md_vars:
            raise KeyError(f"{name}: the FMU has no such variable")
        vr = md_vars[name].valueReference
        if isinstance(v, bool):
            bools.append((vr, v))
        elif isinstance(v, int):
            ints.append((vr, v))
        else:
            reals.append((vr, float(v)))
    if reals:
        fmu.setReal([vr for vr, _ in reals], [v for _, v in reals])
    if ints:
        fmu.setInteger([vr for vr, _ in ints], [v for _, v in ints])
    if bools:
        fmu.setBoolean([vr for vr, _ in bools], [v for _, v in bools])


class Cosim:
    """A running co-simulation of GearMesh.fmu and the Python drivetrain."""

    def __init__(self, fmu_path, case, h=None, instance_name="gearkv-fmpy"):
        n = case.nominal
        self.h = float(h if h is not None else case.simulation["communication_step_s"])
        self.drivetrain = Drivetrain(case.drivetrain)
        for name, rate in shaft_rates(self.drivetrain, n["j1_kg_m2"], n["j2_kg_m2"]):
            if rate * self.h > MAX_COUPLING_PRODUCT:
                raise CouplingError(
                    f"communication step {self.h} s is too long for the {name} (coupling frequency "
                    f"{rate:.0f} rad/s): the explicit coupling needs a step <= {MAX_COUPLING_PRODUCT / rate:.3e} s")
        self.md = read_model_description(fmu_path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.interpolate = bool(self.md.coSimulation.canInterpolateInputs)
        self.unzipdir = extract(fmu_path)
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=instance_name)
        self.fmu.instantiate()
        try:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
            # The case's parameters and the start gearkv's master uses (phi1_start, w1_start,
            # start_in_equilibrium and the initial torques are in the resolved values).
            set_start_values(self.fmu, self.vars, case.gearmesh)
            self.fmu.exitInitializationMode()
        except Exception:
            self.close()
            raise
        ratio = n["z2"] / n["z1"]
        if case.start == "at_speed":
            self.state = self.drivetrain.steady_start(n["w1_rad_s"], ratio, n["pinion_torque_nm"], n["gear_torque_nm"])
        else:
            self.state = State()
        self.vr_tau = [self.vars["tau1"].valueReference, self.vars["tau2"].valueReference]
        self.vr_out = [self.vars[v].valueReference for v in REAL_OUTPUTS]
        self.vr_contact = [self.vars["contact_state"].valueReference]
        self.t = 0.0
        self.accel = (0.0, 0.0)
        self.gear = self._read()[0]

    def _read(self):
        b = self.fmu.getReal(self.vr_out)
        c = self.fmu.getInteger(self.vr_contact)[0]
        sample = dict(zip(REAL_OUTPUTS, b))
        sample["t"] = self.t
        sample["contact_state"] = c
        return GearSide(b[0], b[1], b[2], b[3]), sample

    def step(self):
        """One communication step; returns the sample at its end (torques: at its start)."""
        t, h, dt = self.t, self.h, self.drivetrain
        tau1, tau2 = dt.torques(t, self.state, self.gear)
        self.fmu.setReal(self.vr_tau, [tau1, tau2])
        if self.interpolate:
            r1, r2 = dt.torque_rates(t, self.state, self.gear, *self.accel)
            self.fmu.setRealInputDerivatives(self.vr_tau, [1, 1], [r1, r2])
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        self.t = t + h
        g1, sample = self._read()
        g0 = self.gear

        def lerp(tt):
            f = (tt - t) / h
            return GearSide(g0.phi1 + (g1.phi1 - g0.phi1) * f, g0.w1 + (g1.w1 - g0.w1) * f,
                            g0.phi2 + (g1.phi2 - g0.phi2) * f, g0.w2 + (g1.w2 - g0.w2) * f)

        self.state = dt.advance(t, h, self.state, lerp, 1)
        self.accel = ((g1.w1 - g0.w1) / h, (g1.w2 - g0.w2) / h)
        self.gear = g1
        sample["tau1"], sample["tau2"] = tau1, tau2
        return sample

    def close(self):
        if getattr(self, "fmu", None) is not None:
            try:
                self.fmu.terminate()
            except Exception:
                pass
            self.fmu.freeInstance()
            self.fmu = None
        if getattr(self, "unzipdir", None):
            shutil.rmtree(self.unzipdir, ignore_errors=True)
            self.unzipdir = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
