"""Cases: the TOML file (read with tomllib) and the FMU start values it resolves to.

The stiffness and TE harmonics are derived from the gear geometry by the Rust side
(gear-engineering), so the start values come from ``gearkv params --case FILE --json``; this
module finds and runs gearkv, and checks that the TOML and the resolved values agree.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tomllib
from dataclasses import dataclass, field
from pathlib import Path


def _checkout() -> Path | None:
    """The GearMesh checkout this package sits in, if it runs from one (not when installed)."""
    root = Path(__file__).resolve().parents[3]
    return root if (root / "Cargo.toml").is_file() and (root / "harness" / "cases").is_dir() else None


#: The checkout (None for an installed package).
REPO = _checkout()
#: The rated case file in the checkout; without one, gearkv's built-in copy of it is used.
DEFAULT_CASE = REPO / "harness" / "cases" / "aviation_no3_rated.toml" if REPO else None


class CaseError(Exception):
    """A case that cannot be read or resolved; the message names the file and the key."""


#: The shipped cases (harness/cases, inside the package when installed from the wheel).
CASES = Path(__file__).resolve().parent / "cases"


def shipped_case(name: str) -> Path:
    """The shipped case `name` (with or without .toml), e.g. "two_stage_demo"."""
    p = CASES / (name if name.endswith(".toml") else f"{name}.toml")
    if not p.is_file():
        have = sorted(c.stem for c in CASES.glob("*.toml"))
        raise CaseError(f"no shipped case {name!r}: the shipped cases are {', '.join(have)}")
    return p


def gearkv_command() -> list[str]:
    """The command that runs gearkv: $GEARKV, the checkout's target/release/gearkv, gearkv on
    PATH, or cargo in the checkout."""
    env = os.environ.get("GEARKV")
    if env:
        return [env]
    if REPO is not None:
        built = REPO / "target" / "release" / "gearkv"
        if built.is_file() and os.access(built, os.X_OK):
            return [str(built)]
    # Installed with the gearmesh wheel: gearkv sits beside this interpreter.
    beside = Path(sys.executable).parent / "gearkv"
    if beside.is_file() and os.access(beside, os.X_OK):
        return [str(beside)]
    on_path = shutil.which("gearkv")
    if on_path:
        return [on_path]
    if REPO is None:
        raise CaseError("gearkv is not on PATH: install it (cargo install --path harness in a "
                        "GearMesh checkout) or set GEARKV to its path")
    return ["cargo", "run", "--quiet", "--release", "-p", "gearkv", "--manifest-path",
            str(REPO / "Cargo.toml"), "--"]


def run_gearkv(args, timeout=600):
    """Runs gearkv with `args` and returns its stdout; raises CaseError with its stderr."""
    cmd = gearkv_command() + [str(a) for a in args]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except FileNotFoundError as e:
        raise CaseError(f"cannot run gearkv ({cmd[0]}): {e}; build it with "
                        "`cargo build --release -p gearkv` or set GEARKV") from e
    if p.returncode != 0:
        raise CaseError(f"{' '.join(cmd)} failed (exit {p.returncode}):\n{p.stderr.strip()}")
    return p.stdout


def read_toml(path):
    """The case file as a dict (tomllib)."""
    path = Path(path)
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except FileNotFoundError as e:
        raise CaseError(f"{path}: no such case file") from e
    except tomllib.TOMLDecodeError as e:
        raise CaseError(f"{path}: {e}") from e


@dataclass
class Case:
    """A case resolved at one pinion speed."""
    path: Path | None
    toml: dict
    resolved: dict
    overrides: list = field(default_factory=list)

    @property
    def name(self):
        return self.resolved["case"]

    @property
    def gearmesh(self):
        """GearMesh.fmu start values {name: value} (float Real, int Integer, bool Boolean)."""
        return self.resolved["gearmesh"]

    @property
    def fmu_plan(self):
        """The system plan with every component an FMU (gearkv's engine runs the same)."""
        return self.resolved["fmu_plan"]

    @property
    def nominal(self):
        return self.resolved["nominal"]

    @property
    def simulation(self):
        """The case's ``[simulation]`` and ``settle_s``, gearkv's settling time of the plan's
        train (``gearkv::analysis::kv_meter::settling``; None there is an undamped slow mode)."""
        settle = self.resolved.get("settling", {}).get("time_s", 0.0)
        return {**self.resolved["simulation"], "settle_s": math.inf if settle is None else settle}

    @property
    def start(self):
        return self.resolved["start"]

    @property
    def speed_rpm(self):
        return self.nominal["speed_rpm"]


def load(path=None, speed_rpm=None, overrides=()):
    """Reads the case TOML at `path` (default: the rated aviation case, gearkv's built-in copy
    when no checkout is at hand; a bare name that is no file, such as "two_stage_demo", is a
    shipped case) and resolves it at `speed_rpm` (default: its operating speed) through
    ``gearkv params``."""
    if path is None and DEFAULT_CASE is not None:
        path = DEFAULT_CASE
    args = ["params", "--json"]
    if path is not None:
        path = Path(path)
        if not path.exists() and path.parent == Path(".") and (CASES / f"{path.stem}.toml").is_file():
            path = shipped_case(path.stem)
        toml = read_toml(path)
        args += ["--case", path]
    else:
        toml = {}
    if speed_rpm is not None:
        if not (isinstance(speed_rpm, (int, float)) and math.isfinite(speed_rpm) and speed_rpm > 0):
            raise CaseError(f"speed = {speed_rpm!r} r/min: must be a number > 0")
        args += ["--speed", repr(float(speed_rpm))]
    for o in overrides:
        args += ["--set", o]
    resolved = json.loads(run_gearkv(args))
    case = Case(path=path, toml=toml, resolved=resolved, overrides=list(overrides))
    check_consistent(case)
    return case


def check_consistent(case):
    """The TOML as tomllib reads it and gearkv's resolution must describe the same case."""
    t, r = case.toml, case.resolved
    if not t:
        return  # gearkv's built-in case: nothing else to compare with
    problems = []
    if t.get("case", {}).get("name") != r["case"]:
        problems.append(f"case.name {t.get('case', {}).get('name')!r} vs {r['case']!r}")
    overridden = {o.split("=", 1)[0].strip() for o in case.overrides}
    for key, value in t.get("simulation", {}).items():
        if f"simulation.{key}" not in overridden and key in r["simulation"] and r["simulation"][key] != value:
            problems.append(f"simulation.{key} = {value!r} in the file, {r['simulation'][key]!r} resolved")
    if "pair" in t and "pair.z1" not in overridden and t["pair"].get("z1") != case.gearmesh.get("z1"):
        problems.append(f"pair.z1 = {t['pair'].get('z1')} vs GearMesh z1 = {case.gearmesh.get('z1')}")
    if problems:
        raise CaseError(f"{case.path}: the TOML and gearkv's resolution disagree: " + "; ".join(problems))
