"""GearMesh.fmu under libcosim (the Open Simulation Platform's master), via libcosimpy 0.0.6."""
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from gm import copy_with_patched_xml

DRIVER = Path(__file__).with_name("cosim_run.py")


def cosim(fmu, stop, step, tau1, tau2, tmp, *extra):
    # libcosim unpacks into $TMPDIR/libcosim_*/<GUID>: keep that inside the test's scratch dir
    env = dict(os.environ, TMPDIR=str(tmp))
    p = subprocess.run([sys.executable, str(DRIVER), str(fmu), repr(stop), repr(step),
                        repr(tau1), repr(tau2), *extra], capture_output=True, text=True, env=env, timeout=600)
    line = next((l for l in p.stdout.splitlines() if l.startswith("COSIM_JSON ")), None)
    return p, (json.loads(line[len("COSIM_JSON "):]) if line else None)


@pytest.mark.parametrize("from_rest", [False, True], ids=["default_start", "from_rest"])
def test_libcosim_balanced_torques(model, workdir, from_rest):
    if from_rest and "start_in_equilibrium" not in model.vars:
        pytest.skip("no start_in_equilibrium parameter: the default start is from rest")
    stop, h = model.experiment()
    tau1, tau2 = model.balanced_torques()
    p, out = cosim(model.path, stop, h, tau1, tau2, workdir, *(["--from-rest"] if from_rest else []))
    assert p.returncode == 0, f"libcosim driver exit {p.returncode}\nstdout:\n{p.stdout}\nstderr:\n{p.stderr}"
    assert out is not None, p.stdout + p.stderr
    for k, v in out.items():
        if k not in ("force_series", "time_end_ns"):
            assert v is not None and math.isfinite(v), f"{k} = {v}"
    assert out["contact_state"] in (-1, 0, 1)
    assert out["status_time_ns"] >= round(stop * 1e9) - round(h * 1e9)
    f = np.array(out["force_series"])
    assert len(f) > 10 and np.all(np.isfinite(f))
    if from_rest:
        assert np.ptp(f[: len(f) // 2]) > 0, "from rest the mesh force should show a transient"
    mean, expected = float(np.mean(f[len(f) // 2:])), tau1 / model.start("rb1")
    print(f"libcosim: {len(f)} samples, mean mesh force {mean:.6g} N, expected {expected:.6g} N")
    assert mean == pytest.approx(expected, rel=0.05)


def test_libcosim_wrong_guid_does_not_pass(fmu_path, model, workdir):
    """A GUID mismatch must stop the run (libcosim may crash doing so, hence the subprocess)."""
    bad = copy_with_patched_xml(fmu_path, workdir / "bad.fmu",
                                lambda x: x.replace(model.guid, "{00000000-0000-0000-0000-0000000000bb}"))
    _, h = model.experiment()
    p, out = cosim(bad, 20 * h, h, 0.0, 0.0, workdir)
    assert p.returncode != 0 and out is None, "libcosim ran an FMU whose GUID does not match"
