"""Runs a gearkv system plan with fmpy: every component an FMU (GearMesh.fmu, Element.fmu),
stepped by the master algorithm of gearkv's engine (harness/engine/src/master.rs), so that
Python and gearkv give the same result. The plan (``gearkv params --json``, key
``fmu_plan``) carries the components with their start values, the connections and the step;
no physics and no start logic live here.

Master algorithm, as the engine's: components step one after another in plan order over each
communication step [t, t + h]. Each input gets its value at t and a rate: from a component
that has already stepped, the value at t and the secant to t + h; from one that has not, its
value at t and, as rate, the output declared as its derivative (φ → ω) or the backward
difference over the last step. A component whose outputs depend directly on its inputs is read
right after its inputs are set.
"""
from __future__ import annotations

import math
import shutil
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


class PlanError(Exception):
    """A plan that cannot run; the message names the component and the variable."""


def _feedthrough(fmu_path: Path) -> bool:
    """Whether an output depends directly on an input (ModelStructure dependencies not empty,
    or not declared)."""
    with zipfile.ZipFile(fmu_path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    outputs = root.find("ModelStructure/Outputs")
    if outputs is None:
        return False
    for u in outputs.findall("Unknown"):
        deps = u.get("dependencies")
        if deps is None or deps.strip():
            return True
    return False


@dataclass
class _Var:
    name: str
    vr: int
    causality: str
    type: str
    derivative: int | None = None


@dataclass
class _Link:
    src: int
    src_pos: int
    rate_pos: int | None


@dataclass
class _Slot:
    read: list[int] = field(default_factory=list)
    at: dict[int, int] = field(default_factory=dict)
    cur: list[float] = field(default_factory=list)
    prev: list[float] = field(default_factory=list)
    links: list[_Link] = field(default_factory=list)
    in_idx: list[int] = field(default_factory=list)

    def read_pos(self, var: int) -> int:
        if var not in self.at:
            self.read.append(var)
            self.cur.append(0.0)
            self.prev.append(0.0)
            self.at[var] = len(self.read) - 1
        return self.at[var]


class _Component:
    """One FMU instance, in initialization mode until `initialize`."""

    def __init__(self, name: str, fmu_path: Path, start: Mapping[str, Any],
                 rates: Sequence[Sequence[str]], t0: float):
        md = read_model_description(str(fmu_path))
        if md.fmiVersion != "2.0":
            raise PlanError(
                f"component {name}: {fmu_path} is an FMI {md.fmiVersion} FMU; gearkv_fmpy runs "
                "FMI 2.0 FMUs (GearMesh.fmu). Run GearMesh3.fmu with gearkv (--fmu takes "
                "either) or fmpy.simulate_fmu")
        self.name = name
        self.vars: list[_Var] = [
            _Var(v.name, v.valueReference, v.causality, "Integer" if v.type == "Enumeration" else v.type)
            for v in md.modelVariables
            if v.causality in ("input", "output", "parameter") and v.type != "String"
        ]
        index = {v.name: i for i, v in enumerate(self.vars)}
        for of, rate in rates:
            if of in index and rate in index:
                self.vars[index[of]].derivative = index[rate]
        self.interpolate = bool(md.coSimulation.canInterpolateInputs)
        self.feedthrough = _feedthrough(fmu_path)
        self.unzipdir = extract(str(fmu_path))
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.initialized = False
        self.fmu.setupExperiment(startTime=t0)
        self.fmu.enterInitializationMode()
        for key, value in start.items():
            if key not in index:
                raise PlanError(f"{name}.{key}: no such variable for a start value")
            v = self.vars[index[key]]
            if v.type == "Real":
                self.fmu.setReal([v.vr], [float(value)])
            elif v.type == "Integer":
                self.fmu.setInteger([v.vr], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.vr], [bool(value)])

    def index(self, name: str) -> int | None:
        return next((i for i, v in enumerate(self.vars) if v.name == name), None)

    def set_inputs(self, idx: Sequence[int], value: Sequence[float], rate: Sequence[float]) -> None:
        if not idx:
            return
        vrs = [self.vars[i].vr for i in idx]
        self.fmu.setReal(vrs, list(value))
        if self.interpolate:
            self.fmu.setRealInputDerivatives(vrs, [1] * len(vrs), list(rate))

    def get_outputs(self, idx: Sequence[int]) -> list[float]:
        out = [0.0] * len(idx)
        groups: dict[str, list[tuple[int, int]]] = {"Real": [], "Integer": [], "Boolean": []}
        for k, i in enumerate(idx):
            groups[self.vars[i].type].append((k, self.vars[i].vr))
        for ty, getter in (("Real", self.fmu.getReal), ("Integer", self.fmu.getInteger),
                           ("Boolean", self.fmu.getBoolean)):
            if groups[ty]:
                values = getter([vr for _, vr in groups[ty]])
                for (k, _), x in zip(groups[ty], values):
                    out[k] = float(x)
        return out

    def close(self) -> None:
        """Terminates (if initialized) and frees the instance; a cleanup never masks the error
        that led to it."""
        try:
            if self.initialized:
                self.fmu.terminate()
        except Exception:  # noqa: BLE001 - the instance may be in its error state
            pass
        finally:
            try:
                self.fmu.freeInstance()
            except Exception:  # noqa: BLE001
                pass
            shutil.rmtree(self.unzipdir, ignore_errors=True)


def _split(path: str) -> tuple[str, str]:
    c, _, v = path.partition(".")
    if not c or not v:
        raise PlanError(f"{path!r} is not of the form component.variable")
    return c, v


class System:
    """A running plan. `fmus` maps an FMU model identifier (a plan component's ``model``) to
    the .fmu file. Use as a context manager, or call `close`."""

    def __init__(self, plan: Mapping[str, Any], fmus: Mapping[str, Path]):
        self.plan = plan
        self.h = float(plan["step_s"])
        self.t = 0.0
        self.stepped = False
        self.comps: list[_Component] = []
        try:
            self._build(fmus)
        except BaseException:
            self.close()
            raise

    def _build(self, fmus: Mapping[str, Path]) -> None:
        plan = self.plan
        for c in plan["components"]:
            kind = c["kind"]
            if kind.get("type") != "fmu":
                raise PlanError(f"component {c['name']} is an in-process {kind.get('type')}: "
                                "run the plan of FMUs (gearkv params --json, key fmu_plan)")
            model = kind["model"]
            if model not in fmus:
                raise PlanError(f"component {c['name']}: no FMU for model {model!r} (supplied: {', '.join(fmus)})")
            self.comps.append(_Component(c["name"], Path(fmus[model]), c.get("start", {}),
                                         kind.get("rates", []), self.t))
        names = [c["name"] for c in plan["components"]]
        self.slots = [_Slot() for _ in self.comps]
        errors = []
        for conn in plan["connections"]:
            (sc, sv), (dc, dv) = _split(conn["from"]), _split(conn["to"])
            if sc not in names or dc not in names:
                errors.append(f"{conn['from']} -> {conn['to']}: no such component")
                continue
            si, di = names.index(sc), names.index(dc)
            src_var, dst_var = self.comps[si].index(sv), self.comps[di].index(dv)
            if src_var is None or dst_var is None:
                errors.append(f"{conn['from']} -> {conn['to']}: no such variable")
                continue
            derivative = self.comps[si].vars[src_var].derivative
            src_pos = self.slots[si].read_pos(src_var)
            rate_pos = self.slots[si].read_pos(derivative) if derivative is not None else None
            self.slots[di].links.append(_Link(si, src_pos, rate_pos))
            self.slots[di].in_idx.append(dst_var)
        if errors:
            raise PlanError("the system plan is not valid:\n  - " + "\n  - ".join(errors))
        initialized = [False] * len(self.comps)
        for pass_feedthrough in (False, True):
            for ci, comp in enumerate(self.comps):
                if comp.feedthrough != pass_feedthrough:
                    continue
                s = self.slots[ci]
                if pass_feedthrough:
                    pairs = [(i, self.slots[l.src].cur[l.src_pos])
                             for l, i in zip(s.links, s.in_idx) if initialized[l.src]]
                    if pairs:
                        comp.set_inputs([i for i, _ in pairs], [v for _, v in pairs], [0.0] * len(pairs))
                comp.fmu.exitInitializationMode()
                comp.initialized = True
                self._read(ci)
                initialized[ci] = True
        for s in self.slots:
            s.prev = list(s.cur)

    def _read(self, ci: int) -> None:
        s = self.slots[ci]
        if s.read:
            s.cur = self.comps[ci].get_outputs(s.read)

    def handle(self, path: str) -> tuple[int, int]:
        """A handle to output `path` ("component.variable"), read every step from now on."""
        c, v = _split(path)
        names = [x["name"] for x in self.plan["components"]]
        if c not in names:
            raise PlanError(f"{path}: no component {c!r}")
        ci = names.index(c)
        vi = self.comps[ci].index(v)
        if vi is None or self.comps[ci].vars[vi].causality != "output":
            raise PlanError(f"{path}: component {c} has no output {v!r}")
        s = self.slots[ci]
        known = vi in s.at
        pos = s.read_pos(vi)
        if not known:
            x = self.comps[ci].get_outputs([vi])[0]
            s.cur[pos] = x
            s.prev[pos] = x
        return ci, pos

    def value(self, handle: tuple[int, int]) -> float:
        ci, pos = handle
        return self.slots[ci].cur[pos]

    def step(self) -> None:
        """One communication step."""
        t, h = self.t, self.h
        for ci, comp in enumerate(self.comps):
            s = self.slots[ci]
            value, rate = [], []
            for link in s.links:
                src = self.slots[link.src]
                if link.src < ci:
                    v0 = src.prev[link.src_pos]
                    value.append(v0)
                    rate.append((src.cur[link.src_pos] - v0) / h)
                else:
                    v = src.cur[link.src_pos]
                    if link.rate_pos is not None:
                        r = src.cur[link.rate_pos]
                    elif self.stepped:
                        r = (v - src.prev[link.src_pos]) / h
                    else:
                        r = 0.0
                    value.append(v)
                    rate.append(r)
            comp.set_inputs(s.in_idx, value, rate)
            if comp.feedthrough:
                self._read(ci)
            s.prev = list(s.cur)
            comp.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            self._read(ci)
        self.t = t + h
        self.stepped = True

    def close(self) -> None:
        for c in self.comps:
            c.close()
        self.comps = []

    def __enter__(self) -> "System":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


# ---- the Kv meter per mesh (harness/src/analysis/kv_meter.rs) ----

#: The outputs of a GearMesh component that a Kv meter reads.
METERED = ("mesh_force_max", "mesh_force_min", "mesh_force_mean", "dte_max", "dte_min",
           "time_separated", "time_back_contact", "w1")


def hunting_revolutions(z1: int, z2: int) -> int:
    """Pinion revolutions until the same teeth meet again, z2/gcd(z1, z2)."""
    return z2 // max(math.gcd(z1, z2), 1)


def window_revolutions(requested: int, z1: int, z2: int) -> int:
    """At least `requested` revolutions, rounded up to whole hunting-tooth periods."""
    period = max(hunting_revolutions(z1, z2), 1)
    return max(-(-requested // period), 1) * period


class _Acc:
    def __init__(self, start: float):
        self.start, self.n = start, 0
        self.max, self.min, self.force_sum = -math.inf, math.inf, 0.0
        self.dte_max, self.dte_min = -math.inf, math.inf
        self.out = self.back = self.w_sum = 0.0

    def finish(self, end: float) -> dict[str, float]:
        span, n = end - self.start, max(self.n, 1)
        return {"start_s": self.start, "end_s": end, "max_force_n": self.max, "min_force_n": self.min,
                "mean_force_n": self.force_sum / n, "dte_max_m": self.dte_max, "dte_min_m": self.dte_min,
                "contact_loss_fraction": self.out / span, "back_contact_fraction": self.back / span,
                "mean_w1_rad_s": self.w_sum / n}


class KvMeter:
    """The Kv meter of one mesh of the plan (an entry of its ``meshes``)."""

    def __init__(self, sys: System, mesh: Mapping[str, Any], rule: Mapping[str, Any]):
        self.mesh = dict(mesh)
        self.handles = [sys.handle(f"{mesh['component']}.{v}") for v in METERED]
        revolution = 2 * math.pi / abs(mesh["w1_rad_s"])
        revs = window_revolutions(rule["window_revolutions"], mesh["z1"], mesh["z2"])
        # Rust's f64::round (half away from zero), not Python's round-half-even.
        self.steps_per_window = max(1, math.floor(revs * revolution / sys.h + 0.5))
        self.tolerance = rule["steady_tolerance"]
        # The earliest start of a window that may be steady: gearkv's settling time after now.
        self.settled_s = sys.t + rule.get("settle_s", 0.0) - 0.5 * sys.h
        self.restart(sys.t)

    def restart(self, t: float) -> None:
        self.acc = _Acc(t)
        self.last: dict[str, float] | None = None
        self.current: dict[str, float] | None = None
        self.steady = False

    def observe(self, sys: System) -> None:
        v = [sys.value(h) for h in self.handles]
        a = self.acc
        a.n += 1
        a.max = max(a.max, v[0])
        a.min = min(a.min, v[1])
        a.force_sum += v[2]
        a.dte_max = max(a.dte_max, v[3])
        a.dte_min = min(a.dte_min, v[4])
        a.out += v[5] + v[6]
        a.back += v[6]
        a.w_sum += v[7]
        if a.n >= self.steps_per_window:
            w = a.finish(sys.t)
            self.last, self.current = self.current, w
            self.steady = w["start_s"] >= self.settled_s and self._agrees()
            self.acc = _Acc(sys.t)

    def _agrees(self) -> bool:
        a, b = self.last, self.current
        if a is None or b is None:
            return False
        f0, tol, w0 = abs(self.mesh["static_force_n"]), self.tolerance, self.mesh["w1_rad_s"]
        return (abs(b["mean_w1_rad_s"] - w0) <= tol * abs(w0)
                and abs(a["max_force_n"] - b["max_force_n"]) <= tol * f0
                and abs(a["min_force_n"] - b["min_force_n"]) <= tol * f0
                and abs(a["mean_force_n"] - b["mean_force_n"]) <= tol * f0
                and abs(a["mean_w1_rad_s"] - b["mean_w1_rad_s"]) <= tol * max(abs(a["mean_w1_rad_s"]), 1e-9))

    def result(self, simulated: float) -> dict[str, Any]:
        w, m = self.current, self.mesh
        assert w is not None
        f0 = m["static_force_n"]
        kv, loss, flank = on_loaded_flank(w, f0)
        return {"mesh": m["component"], "kv": kv, "loaded_flank": flank,
                "speed_rpm": m["w1_rad_s"] * 60.0 / (2.0 * math.pi), "static_force_n": f0,
                "max_force_n": w["max_force_n"], "min_force_n": w["min_force_n"],
                "mean_force_n": w["mean_force_n"], "contact_loss_fraction": loss,
                "back_contact_fraction": w["back_contact_fraction"],
                "dte_amplitude_m": 0.5 * (w["dte_max_m"] - w["dte_min_m"]),
                "mesh_frequency_hz": m["mesh_frequency_hz"], "natural_frequency_hz": m["natural_frequency_hz"],
                "speed_ratio_n": m["mesh_frequency_hz"] / m["natural_frequency_hz"], "steady": self.steady,
                "window_start_s": w["start_s"], "window_s": w["end_s"] - w["start_s"],
                "simulated_s": simulated}


def on_loaded_flank(w: Mapping[str, Any], f0: float) -> tuple[float, float, str]:
    """Kv on the loaded flank (max |F| over |F static|, f0 signed), the fraction of the window
    out of contact on it, and which flank it is: gearkv's ``Window::on_loaded_flank``."""
    if f0 < 0.0:
        return w["min_force_n"] / f0, max(0.0, 1.0 - w["back_contact_fraction"]), "back"
    return w["max_force_n"] / f0, w["contact_loss_fraction"], "drive"


def run_to_steady(sys: System, rule: Mapping[str, Any],
                  on_step: Callable[[System], None] | None = None) -> list[dict[str, Any]]:
    """Steps `sys` until every metered mesh is steady (or max_time_s) and returns each mesh's
    Kv result, as gearkv's `run_to_steady`."""
    meters = [KvMeter(sys, m, rule) for m in sys.plan["meshes"]]
    t0 = sys.t
    while sys.t < t0 + rule.get("min_time_s", 0.0) - 0.5 * sys.h:
        sys.step()
        if on_step:
            on_step(sys)
    for m in meters:
        m.restart(sys.t)
    while True:
        sys.step()
        if on_step:
            on_step(sys)
        for m in meters:
            m.observe(sys)
        all_steady = all(m.steady for m in meters)
        have_all = all(m.current is not None for m in meters)
        if (all_steady or sys.t - t0 >= rule["max_time_s"]) and have_all:
            return [m.result(sys.t - t0) for m in meters]
