"""GearMesh from Python: the gearkv harness's jobs (simulate, Kv, Kv sweep) with fmpy, and the
system files in libcosim.

A case's system plan of FMUs (GearMesh.fmu, Element.fmu) comes from ``gearkv params --json``
and runs in :mod:`gearkv_fmpy.plan` with gearkv's master algorithm, so that the Rust and the
Python side run exactly the same system. Parameter names and units are those of the FMUs (SI).
"""

__version__ = "0.1.0"


def fmu_path(model: str = "gearmesh"):
    """The path of GearMesh.fmu (model "gearmesh", FMI 2.0), GearMesh3.fmu ("gearmesh3", the
    same model as FMI 3.0) or Element.fmu ("element"), written by the installed gearkv, for
    fmpy or any other FMI tool (``$GEARMESH_FMU`` / ``$GEARMESH3_FMU`` / ``$ELEMENT_FMU``
    take precedence)."""
    from .fmus import element_fmu, gearmesh3_fmu, gearmesh_fmu
    finders = {"gearmesh": gearmesh_fmu, "gearmesh3": gearmesh3_fmu, "element": element_fmu}
    if model not in finders:
        raise ValueError(f"model {model!r}: expected 'gearmesh', 'gearmesh3' or 'element'")
    return finders[model]()
