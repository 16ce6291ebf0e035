"""GearMesh.fmu under ecos (ecospy 0.7.2). Needs Debian's libtbb12; skipped with a reason without it."""
import csv
import importlib.util
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest


def ecos_binaries():
    spec = importlib.util.find_spec("ecospy")
    if spec is None:
        pytest.skip("ecospy is not installed")
    bins = Path(list(spec.submodule_search_locations)[0]) / "binaries"
    ldd = subprocess.run(["ldd", str(bins / "libecosc.so")], capture_output=True, text=True)
    missing = [l.strip() for l in ldd.stdout.splitlines() if "not found" in l]
    if missing:
        reason = f"ecospy's native library lacks {missing} (install Debian libtbb12)"
        print(reason)
        pytest.skip(reason)
    return bins


def run(cmd, cwd):
    env = dict(os.environ, TMPDIR=str(cwd))
    return subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, env=env, timeout=600)


def test_ecos_python_api_balanced_torques(model, workdir):
    ecos_binaries()
    stop, h = model.experiment()
    tau1, tau2 = model.balanced_torques()
    p = run([sys.executable, str(Path(__file__).with_name("ecos_run.py")), model.path,
             repr(stop), repr(h), repr(tau1), repr(tau2)], workdir)
    assert p.returncode == 0, f"ecos driver exit {p.returncode}\n{p.stdout}\n{p.stderr}"
    line = next(l for l in p.stdout.splitlines() if l.startswith("ECOS_JSON "))
    out = json.loads(line[len("ECOS_JSON "):])
    f = np.array(out.pop("force_series"))
    assert all(math.isfinite(v) for v in out.values()), out
    assert np.all(np.isfinite(f))
    mean, expected = float(np.mean(f[len(f) // 2:])), tau1 / model.start("rb1")
    print(f"ecos: {len(f)} steps, mean mesh force {mean:.6g} N, expected {expected:.6g} N")
    assert mean == pytest.approx(expected, rel=0.05)


def test_ecos_cli(model, workdir):
    bins = ecos_binaries()
    exe = bins / "ecos"
    if not os.access(exe, os.X_OK):
        os.chmod(exe, 0o755)
    _, h = model.experiment()
    p = run([str(exe), "simulate", "--path", model.path, "--stepSize", repr(h),
             "--stopTime", repr(100 * h)], workdir)  # ecos crashes with fewer than 10 steps
    assert p.returncode == 0, f"ecos simulate exit {p.returncode}\n{p.stdout}\n{p.stderr}"
    csvs = list(workdir.glob("*.csv"))
    assert csvs, f"no CSV written:\n{p.stdout}"
    with open(csvs[0]) as fh:
        rows = list(csv.reader(fh, skipinitialspace=True))
    header, data = rows[0], rows[1:]
    assert len(data) >= 100
    cols = [i for i, name in enumerate(header) if "mesh_force" in name or name.endswith("::w1[REAL]")]
    assert cols, header
    assert all(math.isfinite(float(r[i])) for r in data for i in cols)
