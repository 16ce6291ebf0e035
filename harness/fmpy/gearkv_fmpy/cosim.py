"""A case's system plan of FMUs (written by ``gearkv system``: GearMesh.fmu per mesh,
Element.fmu per motor, shaft, inertia) in libcosim, the Open Simulation Platform's
co-simulation master, through libcosimpy; and its Kv.

libcosimpy crashes the interpreter when an FMU fails to load: run this module as a subprocess
(``python -m gearkv_fmpy.cosim ssp|osp PATH ...``), which prints one line ``COSIM_JSON {...}``.
"""
import argparse
import json
import math
import sys

#: Outputs of the mesh component observed every step (what the Kv needs, the motion, and the
#: torques of its port shafts).
GEARMESH_SERIES = ("phi1", "w1", "phi2", "w2", "mesh_force", "mesh_force_max", "mesh_force_min",
                   "mesh_force_mean", "dte_max", "dte_min", "time_separated", "time_back_contact",
                   "shaft1_torque", "shaft2_torque")


def run_libcosim(kind, path, stop_s, step_s=None, mesh="mesh"):
    """Runs the system file `path` (kind "ssp": a .ssp archive or its folder; "osp": an
    OspSystemStructure.xml) to `stop_s` and returns {"t": [...], "<mesh>.<var>": [...],
    "step_s": h}. `step_s` overrides an SSP's step (s)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    if kind == "ssp":
        ex = (CosimExecution.from_ssp_file(str(path)) if step_s is None
              else CosimExecution.from_ssp_file(str(path), step_size=round(step_s * 1e9)))
    elif kind == "osp":
        ex = CosimExecution.from_osp_config_file(str(path))
    else:
        raise ValueError(f"kind = {kind!r}: expected ssp or osp")
    if step_s is None:
        step_s = _step_of(kind, path)
    idx = {name: ex.slave_index_from_instance_name(name) for name in (mesh,)}
    for name, i in idx.items():
        if i < 0:
            raise RuntimeError(f"the system has no component {name!r}")
    refs = {name: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for name, i in idx.items()}
    n = int(round(stop_s / step_s))
    series = CosimObserver.create_time_series(buffer_size=n + 16)
    ex.add_observer(series)
    observed = [(mesh, v) for v in GEARMESH_SERIES]
    for comp, v in observed:
        series.start_time_series(idx[comp], refs[comp][v], CosimVariableType.REAL)
    if not ex.simulate_until(target_time=round(n * step_s * 1e9)):
        raise RuntimeError("libcosim: simulate_until failed")
    out = {"step_s": step_s, "status_time_s": ex.status().current_time * 1e-9}
    for comp, v in observed:
        _, steps, values = series.time_series_real_samples(idx[comp], refs[comp][v], from_step=0, sample_count=n + 8)
        out[f"{comp}.{v}"] = list(values)
        out.setdefault("t", [s * step_s for s in steps])
    return out


def _step_of(kind, path):
    """The fixed step a system file declares, s."""
    import re
    import zipfile
    from pathlib import Path
    p = Path(path)
    if kind == "osp":
        text = p.read_text()
        pattern = r"<BaseStepSize>\s*([^<\s]+)\s*</BaseStepSize>"
    else:
        if p.is_dir():
            text = (p / "SystemStructure.ssd").read_text()
        else:
            with zipfile.ZipFile(p) as z:
                text = z.read("SystemStructure.ssd").decode()
        pattern = r'baseStepSize="([^"]+)"'
    m = re.search(pattern, text)
    if m is None:
        raise ValueError(f"{path}: no fixed step in the system file")
    return float(m.group(1))


def samples_of(run, component="mesh"):
    """Per-step sample dicts of a run's mesh outputs, skipping the initial sample."""
    keys = [k for k in run if k.startswith(component + ".")]
    n = min(len(run["t"]), *(len(run[k]) for k in keys))
    out = []
    for i in range(n):
        if run["t"][i] <= 0.0:
            continue
        s = {k.split(".", 1)[1]: run[k][i] for k in keys}
        s["t"] = run["t"][i]
        out.append(s)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m gearkv_fmpy.cosim", description=__doc__)
    ap.add_argument("kind", choices=["ssp", "osp"])
    ap.add_argument("path")
    ap.add_argument("--stop", type=float, required=True, help="stop time, s")
    ap.add_argument("--step", type=float, help="fixed step, s (SSP only) [default: the file's]")
    a = ap.parse_args(argv)
    run = run_libcosim(a.kind, a.path, a.stop, a.step)
    finite = all(math.isfinite(x) for k, v in run.items() if isinstance(v, list) for x in v)
    print("COSIM_JSON " + json.dumps(dict(run, finite=finite)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
