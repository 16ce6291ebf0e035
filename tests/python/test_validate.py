"""Static checks of the FMU archive and its modelDescription.xml by two independent checkers."""
import re
import subprocess
import zipfile

from gm import INPUTS, INT_OUTPUTS, INT_PARAMETERS, REAL_OUTPUTS, REAL_PARAMETERS, which_in_venv


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout + p.stderr


def test_fmpy_validate(fmu_path):
    rc, out = run([which_in_venv("fmpy"), "validate", fmu_path])
    print(out)
    assert rc == 0, f"fmpy validate found {rc} problem(s):\n{out}"


def test_fmutool_check(fmu_path):
    rc, out = run([which_in_venv("fmutool"), "-input", fmu_path, "-check"])
    print(out)
    errors = [line for line in out.splitlines() if re.match(r"\s*(ERROR|CRITICAL)\b", line)]
    assert rc == 0 and not errors, f"fmutool -check (exit {rc}):\n" + "\n".join(errors or [out])
    assert "compliant with FMI-2.0" in out, out


def test_archive_layout(fmu_path, model):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
    so = f"binaries/linux64/{model.model_identifier}.so"
    assert "modelDescription.xml" in names
    assert so in names, f"{so} missing; archive has {sorted(names)}"


def test_interface(model):
    """The variable names, types and causalities the tests (and users) rely on."""
    md = model.md
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None, "no <CoSimulation> element"
    assert md.coSimulation.canGetAndSetFMUstate, "canGetAndSetFMUstate must be true"
    problems = []

    def expect(name, type_, causality):
        v = model.vars.get(name)
        if v is None:
            problems.append(f"missing variable {name}")
        elif (v.type, v.causality) != (type_, causality):
            problems.append(f"{name}: {v.type}/{v.causality}, expected {type_}/{causality}")

    for n in INPUTS:
        expect(n, "Real", "input")
    for n in REAL_OUTPUTS:
        expect(n, "Real", "output")
    for n in INT_OUTPUTS:
        expect(n, "Integer", "output")
    for n in REAL_PARAMETERS:
        expect(n, "Real", "parameter")
    for n in INT_PARAMETERS:
        expect(n, "Integer", "parameter")
    assert not problems, "\n".join(problems)
    for n in ("J1", "J2", "rb1", "rb2", "k_mean"):
        assert model.start(n) > 0, f"{n} start must be > 0"
    assert md.variableNamingConvention == "structured", "te_cos[1] needs structured naming"
