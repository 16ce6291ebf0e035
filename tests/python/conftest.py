"""Fixtures: the FMU under test comes from $GEARMESH_FMU (set by tests/run)."""
import os
import shutil
import tempfile
from pathlib import Path

import pytest

from gm import Model

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def fmu_path():
    env = os.environ.get("GEARMESH_FMU")
    if env:
        p = Path(env)
        if not p.is_file():
            pytest.fail(f"GEARMESH_FMU={env} does not exist")
        return str(p)
    # tests/run always sets GEARMESH_FMU and GEARMESH_REQUIRE_FMU=1: never skip there.
    if os.environ.get("GEARMESH_REQUIRE_FMU") == "1":
        pytest.fail("GEARMESH_FMU is not set")
    fallback = REPO / "target" / "fmu" / "GearMesh.fmu"
    if fallback.is_file():
        return str(fallback)
    pytest.skip("no FMU: set GEARMESH_FMU or run tests/run")


@pytest.fixture(scope="session")
def model(fmu_path):
    return Model(fmu_path)


@pytest.fixture
def workdir():
    """A scratch directory removed after the test, whatever the outcome."""
    d = tempfile.mkdtemp(prefix="gearmesh-py-")
    yield Path(d)
    shutil.rmtree(d, ignore_errors=True)
