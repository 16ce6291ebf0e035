"""The dynamic factor Kv, defined as gearkv defines it (harness/src/kv.rs):

Kv = maximum mesh force / static mesh force (T1/rb1) over a steady-state window of whole pinion
revolutions (rounded up to whole hunting-tooth periods, z2/gcd(z1, z2) revolutions), the peaks between communication points taken from the FMU's per-step
mesh_force_max/mesh_force_min. Steady state: two consecutive windows agree in peak, minimum
and mean force (relative to the static force) and in pinion speed within the case's tolerance.
"""
import math


class Acc:
    """Statistics of one window."""

    def __init__(self, start):
        self.start = start
        self.n = 0
        self.max = -math.inf
        self.min = math.inf
        self.force_sum = 0.0
        self.dte_max = -math.inf
        self.dte_min = math.inf
        self.out = 0.0
        self.back = 0.0
        self.w_sum = 0.0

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

    def finish(self, end):
        span = end - self.start
        n = max(self.n, 1)
        return {"start_s": self.start, "end_s": end, "max_force_n": self.max, "min_force_n": self.min,
                "mean_force_n": self.force_sum / n, "dte_max_m": self.dte_max, "dte_min_m": self.dte_min,
                "contact_loss_fraction": self.out / span, "back_contact_fraction": self.back / span,
                "mean_w1_rad_s": self.w_sum / n}


def agree(a, b, f0, tol):
    f0 = abs(f0)
    return (abs(a["max_force_n"] - b["max_force_n"]) <= tol * f0
            and abs(a["min_force_n"] - b["min_force_n"]) <= tol * f0
            and abs(a["mean_force_n"] - b["mean_force_n"]) <= tol * f0
            and abs(a["mean_w1_rad_s"] - b["mean_w1_rad_s"]) <= tol * max(abs(a["mean_w1_rad_s"]), 1e-9))


def result(window, nominal, steady, simulated):
    f0 = nominal["static_force_n"]
    return {"kv": window["max_force_n"] / f0, "speed_rpm": nominal["speed_rpm"], "static_force_n": f0,
            "max_force_n": window["max_force_n"], "min_force_n": window["min_force_n"],
            "mean_force_n": window["mean_force_n"],
            "contact_loss_fraction": window["contact_loss_fraction"],
            "back_contact_fraction": window["back_contact_fraction"],
            "dte_amplitude_m": 0.5 * (window["dte_max_m"] - window["dte_min_m"]),
            "mesh_frequency_hz": nominal["mesh_frequency_hz"],
            "natural_frequency_hz": nominal["natural_frequency_hz"],
            "speed_ratio_n": nominal["speed_ratio_n"], "steady": steady,
            "window_start_s": window["start_s"], "window_s": window["end_s"] - window["start_s"],
            "simulated_s": simulated}


def hunting_revolutions(z1, z2):
    """Pinion revolutions until the same teeth meet again, z2/gcd(z1, z2)."""
    return z2 // max(math.gcd(z1, z2), 1)


def window_revolutions(requested, z1, z2):
    """At least `requested` revolutions, rounded up to whole hunting-tooth periods (as gearkv),
    so that consecutive windows of a periodic response see the same excitation."""
    period = max(hunting_revolutions(z1, z2), 1)
    return max(-(-requested // period), 1) * period


def window_steps(nominal, simulation, h):
    revolution = 2 * math.pi / nominal["w1_rad_s"]
    revolutions = window_revolutions(simulation["window_revolutions"], nominal["z1"], nominal["z2"])
    return max(1, round(revolutions * revolution / h))


def measure(step, t0, h, simulation, nominal, on_window=None):
    """Calls `step()` (returning a sample dict) until steady or max_time_s and returns the Kv of
    the last window, as gearkv's kv::measure."""
    steps = window_steps(nominal, simulation, h)
    tol = simulation["steady_tolerance"]
    t = t0
    while t < t0 + simulation.get("min_time_s", 0.0):
        t = step()["t"]
    previous = None
    while True:
        acc = Acc(t)
        for _ in range(steps):
            s = step()
            acc.add(s)
            t = s["t"]
        w = acc.finish(t)
        if on_window:
            on_window(w)
        speed_ok = abs(w["mean_w1_rad_s"] - nominal["w1_rad_s"]) <= tol * nominal["w1_rad_s"]
        steady = speed_ok and previous is not None and agree(previous, w, nominal["static_force_n"], tol)
        if steady or t - t0 >= simulation["max_time_s"]:
            return result(w, nominal, steady, t - t0)
        previous = w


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
