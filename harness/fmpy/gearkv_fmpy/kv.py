"""Kv of a finished run's series (a co-simulation tool's output), defined as gearkv defines it
(harness/src/analysis/kv_meter.rs); a running plan is metered by gearkv_fmpy.plan.KvMeter:

Kv = maximum mesh force / static mesh force (T1/rb1) over a steady-state window of whole pinion
revolutions (rounded up to whole hunting-tooth periods, z2/gcd(z1, z2) revolutions), the peaks between communication points taken from the FMU's per-step
mesh_force_max/mesh_force_min. Steady state: two consecutive windows agree in peak, minimum
and mean force (relative to the static force) and in pinion speed within the case's tolerance.
"""
import math

from .plan import _Acc, hunting_revolutions, on_loaded_flank, window_revolutions  # noqa: F401


class Acc(_Acc):
    """Statistics of one window, from sample dicts (a finished run's series)."""

    def add(self, s):
        self.n += 1
        self.max = max(self.max, s["mesh_force_max"])
        self.min = min(self.min, s["mesh_force_min"])
        self.force_sum += s["mesh_force_mean"]
        self.dte_max = max(self.dte_max, s["dte_max"])
        self.dte_min = min(self.dte_min, s["dte_min"])
        self.out += s["time_separated"] + s["time_back_contact"]
        self.back += s["time_back_contact"]
        self.w_sum += s["w1"]


def agree(a, b, f0, tol):
    f0 = abs(f0)
    return (abs(a["max_force_n"] - b["max_force_n"]) <= tol * f0
            and abs(a["min_force_n"] - b["min_force_n"]) <= tol * f0
            and abs(a["mean_force_n"] - b["mean_force_n"]) <= tol * f0
            and abs(a["mean_w1_rad_s"] - b["mean_w1_rad_s"]) <= tol * max(abs(a["mean_w1_rad_s"]), 1e-9))


def result(window, nominal, steady, simulated):
    f0 = nominal["static_force_n"]
    kv, loss, flank = on_loaded_flank(window, f0)
    return {"kv": kv, "loaded_flank": flank, "speed_rpm": nominal["speed_rpm"], "static_force_n": f0,
            "max_force_n": window["max_force_n"], "min_force_n": window["min_force_n"],
            "mean_force_n": window["mean_force_n"],
            "contact_loss_fraction": loss,
            "back_contact_fraction": window["back_contact_fraction"],
            "dte_amplitude_m": 0.5 * (window["dte_max_m"] - window["dte_min_m"]),
            "mesh_frequency_hz": nominal["mesh_frequency_hz"],
            "natural_frequency_hz": nominal["natural_frequency_hz"],
            "speed_ratio_n": nominal["speed_ratio_n"], "steady": steady,
            "window_start_s": window["start_s"], "window_s": window["end_s"] - window["start_s"],
            "simulated_s": simulated}


def window_steps(nominal, simulation, h):
    revolution = 2 * math.pi / nominal["w1_rad_s"]
    revolutions = window_revolutions(simulation["window_revolutions"], nominal["z1"], nominal["z2"])
    return max(1, round(revolutions * revolution / h))


def kv_of_series(samples, nominal, simulation, h):
    """Kv of a finished run (a list of sample dicts, e.g. from a co-simulation tool): the last
    window of whole revolutions, and whether it agrees with the one before."""
    steps = window_steps(nominal, simulation, h)
    if len(samples) < 2 * steps:
        raise ValueError(f"{len(samples)} samples: a Kv needs two windows of {steps} steps")
    windows = []
    for k in (2, 1):
        chunk = samples[len(samples) - k * steps: len(samples) - (k - 1) * steps]
        acc = Acc(chunk[0]["t"] - h)
        for s in chunk:
            acc.add(s)
        windows.append(acc.finish(chunk[-1]["t"]))
    prev, last = windows
    tol = simulation["steady_tolerance"]
    speed_ok = abs(last["mean_w1_rad_s"] - nominal["w1_rad_s"]) <= tol * nominal["w1_rad_s"]
    steady = speed_ok and agree(prev, last, nominal["static_force_n"], tol)
    return result(last, nominal, steady, samples[-1]["t"])
