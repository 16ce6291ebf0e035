"""Finding (or packaging) the FMUs the scripts run."""
import os
import tempfile
from pathlib import Path

from .case import REPO, CaseError, run_gearkv


def gearmesh_fmu(explicit=None):
    """`explicit`, else $GEARMESH_FMU, else the FMU built into gearkv, written to
    target/fmu/GearMesh.fmu."""
    return _fmu(explicit, "GEARMESH_FMU", "GearMesh", "gearmesh")


def gearmesh3_fmu(explicit=None):
    """`explicit`, else $GEARMESH3_FMU, else the FMI 3.0 FMU built into gearkv, written to
    target/fmu/GearMesh3.fmu."""
    return _fmu(explicit, "GEARMESH3_FMU", "GearMesh3", "gearmesh3")


def element_fmu(explicit=None):
    """`explicit`, else $ELEMENT_FMU, else the FMU built into gearkv, written to
    target/fmu/Element.fmu."""
    return _fmu(explicit, "ELEMENT_FMU", "Element", "element")


def _fmu(explicit, env, identifier, model):
    for candidate in (explicit, os.environ.get(env)):
        if candidate:
            p = Path(candidate)
            if not p.is_file():
                raise CaseError(f"{p}: no such FMU file")
            return p
    if REPO is not None:
        default = REPO / "target" / "fmu" / f"{identifier}.fmu"
    else:
        default = Path(tempfile.gettempdir()) / f"gearkv_fmpy-{os.getuid()}" / f"{identifier}.fmu"
    # Always the gearkv binary's own FMU (written atomically), never a stale file.
    run_gearkv(["fmu", "--model", model, "--out", default])
    return default
