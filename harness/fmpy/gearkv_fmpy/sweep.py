"""`kv` and `sweep`: Kv at one speed, and Kv against pinion speed: the case's plan of FMUs
(GearMesh.fmu and Element.fmu, from ``gearkv params``) run by gearkv_fmpy.plan, gearkv's
master algorithm and Kv meter."""
import csv
import sys
import time

from . import case as cases
from .fmus import element_fmu
from .plan import System, run_to_steady

CSV_COLUMNS = ("speed_rpm", "kv", "max_force_n", "min_force_n", "mean_force_n", "static_force_n",
               "contact_loss_fraction", "back_contact_fraction", "dte_amplitude_m", "speed_ratio_n",
               "steady", "simulated_s")


def kv_all(fmu_path, case, element_path=None):
    """The Kv result dict of every mesh of a resolved case (`fmu_path` runs every GearMesh)."""
    fmus = {"GearMesh": fmu_path, "Element": element_path or element_fmu()}
    with System(case.resolved["fmu_plan"], fmus) as sys:
        return run_to_steady(sys, case.simulation)


def kv_at(fmu_path, case, element_path=None):
    """The Kv result dict of a resolved case's first mesh."""
    return kv_all(fmu_path, case, element_path)[0]


def parse_speeds(text):
    """`a:b:n` (n speeds from a to b, r/min) or a comma-separated list."""
    try:
        if ":" in text:
            a, b, n = text.split(":")
            a, b, n = float(a), float(b), int(n)
            if n < 1:
                raise ValueError
            return [a] if n == 1 else [a + (b - a) * i / (n - 1) for i in range(n)]
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise ValueError(f"--speeds {text!r}: expected START:END:COUNT or a comma-separated list of r/min") from None


def sweep(fmu_path, case_path, speeds, overrides=(), progress=sys.stderr):
    """Kv at each speed (r/min), printing progress lines; returns the result dicts."""
    rows = []
    t0 = time.monotonic()
    for i, rpm in enumerate(speeds, 1):
        if not rpm > 0:
            raise ValueError(f"speed {rpm} r/min: must be > 0")
        c = cases.load(case_path, speed_rpm=rpm, overrides=overrides)
        t = time.monotonic()
        r = kv_at(fmu_path, c)
        rows.append(r)
        if progress is not None:
            done = time.monotonic() - t0
            eta = done / i * (len(speeds) - i)
            flag = "" if r["steady"] else "  (NOT steady)"
            print(f"[{i}/{len(speeds)}] {rpm:9.1f} r/min  Kv {r['kv']:.4f}  "
                  f"({time.monotonic() - t:.1f} s, about {eta:.0f} s left){flag}", file=progress, flush=True)
    return rows


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)
