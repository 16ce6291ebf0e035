"""Run GearMesh.fmu in ecos (ecospy) with constant torques; print the results as JSON.

Run as a subprocess (a native crash must not take pytest down).
usage: ecos_run.py FMU STOP_S STEP_S TAU1 TAU2
"""
import json
import sys

from ecospy import EcosSimulation, EcosSimulationStructure


def main():
    fmu, stop, step, tau1, tau2 = sys.argv[1], *map(float, sys.argv[2:6])
    n_steps = int(round(stop / step))
    ss = EcosSimulationStructure()
    ss.add_model("gear", fmu)
    force = []
    with EcosSimulation(structure=ss, step_size=step) as sim:
        sim.init()
        sim.set_real("gear::tau1", tau1)
        sim.set_real("gear::tau2", tau2)
        for _ in range(n_steps):
            sim.step()
            force.append(sim.get_real("gear::mesh_force"))
        out = {n: sim.get_real(f"gear::{n}") for n in
               ("phi1", "w1", "phi2", "w2", "mesh_force", "dte", "mesh_stiffness",
                "mesh_force_max", "mesh_force_min")}
        out["contact_state"] = sim.get_integer("gear::contact_state")
        out["time"] = sim.get_time()
        sim.terminate()
    out["force_series"] = force
    print("ECOS_JSON " + json.dumps(out))


if __name__ == "__main__":
    main()
