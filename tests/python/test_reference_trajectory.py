"""fmpy against GearMesh's reference trajectory (fmu/GearMesh_ref.csv, written and checked by
tests/tests/reference_trajectory.rs through this workspace's importer): the FMU alone over its
default experiment with its shipped start values, as the Modelica Reference FMUs are checked."""
import pathlib

import numpy as np
from fmpy import simulate_fmu

FMU_DIR = pathlib.Path(__file__).resolve().parents[2] / "fmu"
REFERENCE = FMU_DIR / "GearMesh_ref.csv"
INPUTS = FMU_DIR / "GearMesh_in.csv"
# Of each column's largest magnitude: another libm may round a last bit differently.
RELATIVE = 1e-9


def test_fmpy_reproduces_the_reference_trajectory(fmu_path):
    ref = np.genfromtxt(REFERENCE, delimiter=",", names=True, deletechars="")
    inputs = np.genfromtxt(INPUTS, delimiter=",", names=True)
    names = list(ref.dtype.names)
    step = float(ref["time"][1] - ref["time"][0])
    res = simulate_fmu(str(fmu_path), fmi_type="CoSimulation", stop_time=float(ref["time"][-1]),
                       output_interval=step, input=inputs, output=names[1:])
    assert len(res) == len(ref), f"{len(res)} communication points, reference {len(ref)}"
    np.testing.assert_allclose(res["time"], ref["time"], rtol=0, atol=1e-12)
    off = []
    for n in names[1:]:
        scale = max(float(np.max(np.abs(ref[n]))), 1e-300)
        worst = float(np.max(np.abs(res[n] - ref[n])))
        if worst > RELATIVE * scale:
            off.append(f"{n}: worst difference {worst:.3e} of {scale:.3e}")
    assert not off, "\n".join(off)
