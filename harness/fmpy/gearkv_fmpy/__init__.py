"""GearMesh from Python: the gearkv harness's jobs (simulate, Kv, Kv sweep) with fmpy, and the
system files in libcosim.

A case's system plan of FMUs (GearMesh.fmu, Element.fmu) comes from ``gearkv params --json``
and runs in :mod:`gearkv_fmpy.plan` with gearkv's master algorithm, so that the Rust and the
Python side run exactly the same system. Parameter names and units are those of the FMUs (SI).
"""

__version__ = "0.1.0"


def fmu_path(model: str = "gearmesh"):
    """The path of GearMesh.fmu (model "gearmesh") or Element.fmu ("element"), written by the
    installed gearkv, for fmpy or any other FMI tool (``$GEARMESH_FMU`` / ``$ELEMENT_FMU``
    take precedence)."""
    from .fmus import element_fmu, gearmesh_fmu
    if model not in ("gearmesh", "element"):
        raise ValueError(f"model {model!r}: expected 'gearmesh' or 'element'")
    return gearmesh_fmu() if model == "gearmesh" else element_fmu()
