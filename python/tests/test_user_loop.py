"""A closed loop written in Python from the exposed pieces (vehicle model, controller
objects, the scenario's signals) reproduces the library's own run.

The loop is src/simulation/simulation.cpp's, step for step: at each control instant the controller
computes tau from the measured state and the reference (and its observer is told what was
applied), the actuator limit clips it; plant and reference are integrated with RK4 in numpy
over the control period with tau held, delta(t) and tau_d(t) evaluated at every RK stage;
the pose error (angles wrapped) is integrated with the trapezoidal rule at every plant step
(src/simulation/metrics.cpp). In the paper's 5 DOF and in 6 DOF (BlueROV2 Heavy), where the controller's
own model may differ from the plant.
"""
import numpy as np
import pytest

import bindings_support

bindings_support.extension()
import uuvtrack  # noqa: E402

HORIZON = 10.0  # s: long enough for the FDO's transient and the reaching phase


def rk4_step(f, t, x, h):
    """include/uuvtrack/core/rk4.h, operation for operation."""
    k1 = f(t, x)
    k2 = f(t + 0.5 * h, x + 0.5 * h * k1)
    k3 = f(t + 0.5 * h, x + 0.5 * h * k2)
    k4 = f(t + h, x + h * k3)
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def pose_error(eta, eta_d, dofs):
    """eta - eta_d with the angles wrapped to (-pi, pi] (they are small here: no wrap)."""
    e = eta - eta_d
    for i, dof in enumerate(dofs):
        if dof in ("phi", "theta", "psi"):
            e[i] = np.remainder(e[i] + np.pi, 2 * np.pi) - np.pi
    return e


def python_run(scenario, controller_name):
    """The closed loop in Python; returns (IAE, ITAE, final eta, final eta_d)."""
    plant, reference = scenario.vehicle, scenario.reference_vehicle
    controller = scenario.controller(controller_name)
    period, h = scenario.control_period_s, scenario.plant_step_s
    substeps, steps = scenario.substeps, scenario.control_steps
    n = len(scenario.dofs)
    zero = np.zeros(n)
    limit = scenario.tau_max
    applied = None if limit is None else (lambda tau: np.clip(tau, -limit, limit))

    def vehicle_rhs(model, x, tau, delta):
        eta, nu = x[:n], x[n:]
        return np.concatenate((model.J(eta) @ nu, model.nu_dot(eta, nu, tau, delta)))

    x = np.concatenate((scenario.eta0, scenario.nu0))
    x_d = np.concatenate((scenario.eta_d0, scenario.nu_d0))
    iae, itae = np.zeros(n), np.zeros(n)
    t_prev, e_prev = 0.0, np.abs(pose_error(x[:n], x_d[:n], scenario.dofs))
    for k in range(steps):
        t = k * period
        tau = controller.step(t, x[:n], x[n:], x_d[:n], x_d[n:], scenario.tau_d(t), applied)
        if applied is not None:
            tau = applied(tau)
        for j in range(substeps):
            tj = t + j * h
            x = rk4_step(lambda ts, s: vehicle_rhs(plant, s, tau, scenario.delta(ts)), tj, x, h)
            x_d = rk4_step(lambda ts, s: vehicle_rhs(reference, s, scenario.tau_d(ts), zero), tj,
                           x_d, h)
            t_next = (k + 1) * period if j + 1 == substeps else tj + h
            e = np.abs(pose_error(x[:n], x_d[:n], scenario.dofs))
            dt = t_next - t_prev
            iae += 0.5 * dt * (e_prev + e)
            itae += 0.5 * dt * (t_prev * e_prev + t_next * e)
            t_prev, e_prev = t_next, e
    return iae, itae, x[:n], x_d[:n]


@pytest.fixture(scope="module")
def short_condition1():
    """Condition 1 with a 10 s horizon, as a dict; loaded once, and run by the library."""
    scenario = uuvtrack.load_scenario(bindings_support.paper_dict(1, horizon=HORIZON))
    return scenario, uuvtrack.run(scenario)


@pytest.mark.parametrize("controller", ["fdo-ntsmc", "ntsmc", "bsmc"])
def test_python_loop_reproduces_the_library_run(short_condition1, controller):
    scenario, library = short_condition1
    assert scenario.horizon_s == HORIZON and scenario.control_steps == 10000
    iae, itae, eta_end, eta_d_end = python_run(scenario, controller)
    ours = library[controller]
    np.testing.assert_allclose(iae, ours.metrics["IAE"], rtol=1e-6, atol=0)
    np.testing.assert_allclose(itae, ours.metrics["ITAE"], rtol=1e-6, atol=0)
    np.testing.assert_allclose(eta_end, ours.eta[-1], rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(eta_d_end, ours.eta_d[-1], rtol=1e-9, atol=1e-12)


SIX_DOF_HORIZON = 3.0  # s


@pytest.fixture(scope="module")
def short_bluerov2(tmp_path_factory):
    """The 6-DOF fixture scenario (BlueROV2 Heavy, actuator limits, a controller with a scaled
    model), 3 s, loaded once and run by the library."""
    path = bindings_support.write_bluerov2_files(tmp_path_factory.mktemp("bluerov2"),
                                                 SIX_DOF_HORIZON)
    scenario = uuvtrack.load_scenario(path)
    return scenario, uuvtrack.run(scenario)


@pytest.mark.parametrize("controller", ["fdo-ntsmc", "fdo-ntsmc-scaled", "ntsmc", "bsmc"])
def test_python_loop_reproduces_the_library_run_in_6_dof(short_bluerov2, controller):
    scenario, library = short_bluerov2
    assert len(scenario.dofs) == 6 and scenario.tau_max is not None
    iae, itae, eta_end, eta_d_end = python_run(scenario, controller)
    ours = library[controller]
    np.testing.assert_allclose(iae, ours.metrics["IAE"], rtol=1e-6, atol=0)
    np.testing.assert_allclose(itae, ours.metrics["ITAE"], rtol=1e-6, atol=0)
    np.testing.assert_allclose(eta_end, ours.eta[-1], rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(eta_d_end, ours.eta_d[-1], rtol=1e-9, atol=1e-12)
