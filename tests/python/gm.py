"""Shared helpers for the GearMesh Python tests (model description look-ups, physics estimates)."""
import math
import shutil
import zipfile
from pathlib import Path

from fmpy import read_model_description

INPUTS = ("tau1", "tau2")
REAL_OUTPUTS = ("phi1", "w1", "phi2", "w2", "mesh_force", "dte", "mesh_stiffness",
                "mesh_force_max", "mesh_force_min")
INT_OUTPUTS = ("contact_state",)
OUTPUTS = REAL_OUTPUTS + INT_OUTPUTS
REAL_PARAMETERS = ("J1", "J2", "rb1", "rb2", "k_mean", "backlash_half", "damping_ratio",
                   "te_cos[1]", "phi1_start", "w1_start")
INT_PARAMETERS = ("z1", "z2")


class Model:
    """The parts of modelDescription.xml the tests use."""

    def __init__(self, fmu_path):
        self.path = str(fmu_path)
        self.md = read_model_description(self.path)
        self.vars = {v.name: v for v in self.md.modelVariables}

    @property
    def guid(self):
        return self.md.guid

    @property
    def model_identifier(self):
        return self.md.coSimulation.modelIdentifier

    def vr(self, name):
        return self.vars[name].valueReference

    def start(self, name):
        """Start value as float (ints too); KeyError if the variable or its start is missing."""
        v = self.vars[name]
        if v.start is None:
            raise KeyError(f"{name} has no start value")
        return float(v.start)

    def timing(self):
        """Mesh natural period T_n and amplitude decay time of the torsional mode, from start values."""
        j1, j2 = self.start("J1"), self.start("J2")
        rb1, rb2 = self.start("rb1"), self.start("rb2")
        k = self.start("k_mean")
        zeta = self.start("damping_ratio")
        m_eq = 1.0 / (rb1 ** 2 / j1 + rb2 ** 2 / j2)
        wn = math.sqrt(k / m_eq)
        decay = 1.0 / (zeta * wn) if zeta > 0 else math.inf
        return 2 * math.pi / wn, decay

    def experiment(self):
        """(stop_time, output_interval) long enough for the transient to die away."""
        tn, decay = self.timing()
        de = self.md.defaultExperiment
        step = de.stepSize if de is not None and de.stepSize else None
        interval = float(step) if step else tn / 10
        # at least 400 mesh periods and 15 decay times (amplitude e^-15), at least 500 steps
        stop = max(400 * tn, 15 * decay if math.isfinite(decay) else 0.0, 500 * interval)
        return stop, interval

    def balanced_torques(self, static_deflection=1e-5):
        """tau1 for a given static mesh deflection, and tau2 = tau1*rb2/rb1."""
        rb1, rb2 = self.start("rb1"), self.start("rb2")
        tau1 = rb1 * self.start("k_mean") * static_deflection
        return tau1, tau1 * rb2 / rb1


def copy_with_patched_xml(src, dst, patch):
    """Copy an FMU, applying patch(str) -> str to its modelDescription.xml."""
    dst = Path(dst)
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                new = patch(data.decode("utf-8"))
                assert new != data.decode("utf-8"), "patch changed nothing"
                data = new.encode("utf-8")
            zout.writestr(item, data)
    return dst


def which_in_venv(tool):
    """A console script of the running interpreter's environment, else from PATH."""
    import sys
    cand = Path(sys.executable).parent / tool
    return str(cand) if cand.exists() else shutil.which(tool)
