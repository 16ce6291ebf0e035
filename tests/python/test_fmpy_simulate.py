"""fmpy's high-level simulate_fmu with constant torque inputs."""
import numpy as np
import pytest
from fmpy import simulate_fmu

from gm import OUTPUTS, REAL_OUTPUTS


def constant_input(stop, tau1, tau2):
    sig = np.array([(0.0, tau1, tau2), (stop, tau1, tau2)],
                   dtype=[("time", np.float64), ("tau1", np.float64), ("tau2", np.float64)])
    return sig


def simulate(model, tau1, tau2, stop=None, interval=None, start_values=None, extra=()):
    s, i = model.experiment()
    stop = stop or s
    interval = interval or i
    res = simulate_fmu(model.path, fmi_type="CoSimulation", stop_time=stop,
                       output_interval=interval, input=constant_input(stop, tau1, tau2),
                       start_values=start_values or {}, output=list(OUTPUTS) + list(extra))
    return res


def test_outputs_finite(model):
    tau1, tau2 = model.balanced_torques()
    res = simulate(model, 0.7 * tau1, 0.3 * tau2)
    assert len(res) > 10
    for n in REAL_OUTPUTS:
        assert np.all(np.isfinite(res[n])), f"{n} not finite: {res[n][~np.isfinite(res[n])][:5]}"
    assert set(np.unique(res["contact_state"])) <= {-1, 0, 1}
    # max/min over each step bracket the force at the step's end
    f, fmax, fmin = res["mesh_force"], res["mesh_force_max"], res["mesh_force_min"]
    tol = 1e-9 * max(1.0, np.max(np.abs(f)))
    assert np.all(fmin <= fmax + tol)
    assert np.all(fmin - tol <= f) and np.all(f <= fmax + tol), "mesh_force outside [min, max]"


@pytest.mark.parametrize("from_rest", [False, True], ids=["default_start", "from_rest"])
def test_balanced_torques_mean_force(model, from_rest):
    """With tau2 = tau1*rb2/rb1 the mesh carries tau1/rb1 on average. From rest (no
    equilibrium start) the teeth first close the backlash and the transient must die away."""
    starts = {}
    if from_rest:
        if "start_in_equilibrium" not in model.vars:
            pytest.skip("no start_in_equilibrium parameter: the default start is from rest")
        starts = {"start_in_equilibrium": False}
    tau1, tau2 = model.balanced_torques()
    res = simulate(model, tau1, tau2, start_values=starts)
    if from_rest:
        assert res["mesh_force"][0] == 0.0, "from rest inside the backlash the force starts at 0"
    f = res["mesh_force"]
    half = f[len(f) // 2:]
    expected = tau1 / model.start("rb1")
    mean = float(np.mean(half))
    print(f"tau1={tau1:.6g} N.m tau2={tau2:.6g} N.m expected {expected:.6g} N, mean {mean:.6g} N, "
          f"range [{half.min():.6g}, {half.max():.6g}] over {len(half)} samples")
    assert mean == pytest.approx(expected, rel=0.05)
    if "mesh_force_mean" in model.vars:  # per-step time average: tighter
        fm = simulate(model, tau1, tau2, start_values=starts, extra=["mesh_force_mean"])["mesh_force_mean"]
        m2 = float(np.mean(fm[len(fm) // 2:]))
        print(f"mean of mesh_force_mean {m2:.6g} N")
        assert m2 == pytest.approx(expected, rel=0.02)
    # drive flank in contact once settled
    cs = res["contact_state"][len(f) // 2:]
    assert np.mean(cs == 1) > 0.9, f"contact_state values {np.unique(cs, return_counts=True)}"
    assert np.all(res["mesh_stiffness"][len(f) // 2:] > 0)


def test_start_values_applied(model):
    w1 = 3.0
    _, interval = model.experiment()
    res = simulate(model, 0.0, 0.0, stop=20 * interval, interval=interval,
                   start_values={"w1_start": w1, "phi1_start": 0.25})
    assert res["w1"][0] == pytest.approx(w1, rel=1e-9)
    assert res["phi1"][0] == pytest.approx(0.25, rel=1e-9)
    for n in REAL_OUTPUTS:
        assert np.all(np.isfinite(res[n])), n


def test_zero_torque_at_rest_stays_at_rest(model):
    _, interval = model.experiment()
    res = simulate(model, 0.0, 0.0, stop=50 * interval, interval=interval,
                   start_values={"te_cos[1]": 0.0})
    assert np.all(res["mesh_force"] == 0.0)
    assert np.all(np.abs(res["w1"]) < 1e-9) and np.all(np.abs(res["w2"]) < 1e-9)
