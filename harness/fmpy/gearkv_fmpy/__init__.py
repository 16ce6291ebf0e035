"""GearMesh.fmu from Python: the gearkv harness's jobs (simulate, Kv, Kv sweep) with fmpy, and the
Drivetrain.fmu + GearMesh.fmu system in libcosim.

The scripts read the same case TOML files as gearkv (tomllib) and take the FMU start values the
case resolves to from ``gearkv params --json``, so that the Rust and the Python side run exactly
the same parameters. Parameter names and units are those of the FMUs (SI).
"""

__version__ = "0.1.0"
