"""Run GearMesh.fmu in libcosim (libcosimpy) and print the results as JSON.

Run as a subprocess: libcosimpy segfaults when the FMU fails to load.
usage: cosim_run.py FMU STOP_S STEP_S TAU1 TAU2 [--from-rest]
"""
import json
import sys

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave


def main():
    fmu, stop, step, tau1, tau2 = sys.argv[1], *map(float, sys.argv[2:6])
    log_output_level(CosimLogLevel.WARNING)
    step_ns = max(1, round(step * 1e9))
    n_steps = int(round(stop * 1e9)) // step_ns
    ex = CosimExecution.from_step_size(step_size=step_ns)
    idx = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="gear"))
    if idx < 0:
        sys.exit("add_local_slave failed")
    refs = {v.name.decode(): (v.reference, v.type) for v in ex.slave_variables(idx)}
    ok = ex.real_initial_value(idx, refs["tau1"][0], tau1)
    ok &= ex.real_initial_value(idx, refs["tau2"][0], tau2)
    if "--from-rest" in sys.argv[6:]:
        ok &= ex.boolean_initial_value(idx, refs["start_in_equilibrium"][0], False)
    if not ok:
        sys.exit("setting initial values failed")

    last = CosimObserver.create_last_value()
    series = CosimObserver.create_time_series(buffer_size=n_steps + 10)
    ex.add_observer(last)
    ex.add_observer(series)
    series.start_time_series(idx, refs["mesh_force"][0], CosimVariableType.REAL)
    if not ex.simulate_until(target_time=n_steps * step_ns):
        sys.exit("simulate_until failed")

    reals = ["phi1", "w1", "phi2", "w2", "mesh_force", "dte", "mesh_stiffness",
             "mesh_force_max", "mesh_force_min"]
    out = dict(zip(reals, last.last_real_values(idx, [refs[n][0] for n in reals])))
    out["contact_state"] = last.last_integer_values(idx, [refs["contact_state"][0]])[0]
    times, _, force = series.time_series_real_samples(idx, refs["mesh_force"][0], from_step=0,
                                                      sample_count=n_steps + 5)
    out["force_series"] = list(force)
    out["time_end_ns"] = times[-1] if times else None
    out["status_time_ns"] = ex.status().current_time
    print("COSIM_JSON " + json.dumps(out))


if __name__ == "__main__":
    main()
