"""The pieces bound one by one: the vehicle model's invariants, the observer, the
controller objects, tracking_error, and the argument checks every call makes."""
import math

import numpy as np
import pytest

import bindings_support
from bindings_support import PAPER_VEHICLE, REPO

bindings_support.extension()
import uuvtrack  # noqa: E402

RNG = np.random.default_rng(4)


def random_states(n=20):
    """Poses (|theta| < 80 deg) and velocities of both signs."""
    for _ in range(n):
        eta = RNG.uniform(-3, 3, 5)
        eta[3] = RNG.uniform(-1.4, 1.4)
        eta[4] = RNG.uniform(-math.pi, math.pi)
        yield eta, RNG.uniform(-2, 2, 5)


@pytest.fixture(scope="module")
def model():
    return uuvtrack.VehicleModel()


# ---- VehicleModel ------------------------------------------------------------------------

def assert_same_parameters(a, b):
    """Two parameters dicts hold the same keys and values (arrays compared exactly)."""
    assert list(a) == list(b)
    for key in a:
        if isinstance(a[key], np.ndarray):
            np.testing.assert_array_equal(a[key], b[key], err_msg=key)
        else:
            assert a[key] == b[key], key


def test_paper_vehicle_is_the_built_in_file(model):
    from_file = uuvtrack.VehicleModel(PAPER_VEHICLE)
    assert_same_parameters(model.parameters, from_file.parameters)
    assert model.name == "paper-auv" and "Do & Pan" in model.source
    yaml = pytest.importorskip("yaml")
    as_dict = uuvtrack.VehicleModel(yaml.safe_load(PAPER_VEHICLE.read_text()))
    assert_same_parameters(as_dict.parameters, model.parameters)
    assert "paper-auv" in repr(model)
    assert model.dofs == ["x", "y", "z", "theta", "psi"]
    assert model.velocity_dofs == ["u", "v", "w", "q", "r"]
    assert model.force_dofs == ["X", "Y", "Z", "M", "N"]


def test_parameters_are_the_file_in_fossens_matrices(model):
    yaml = pytest.importorskip("yaml")
    file = yaml.safe_load(PAPER_VEHICLE.read_text())
    p = model.parameters
    assert set(p) == {"name", "source", "dofs", "m", "W", "B", "r_G", "r_B", "I_o", "M_A", "D_L",
                      "D_quadratic"}
    assert (p["m"], p["W"], p["B"], p["dofs"]) == (185.0, 1813.0, 1813.0, model.dofs)
    np.testing.assert_array_equal(p["r_G"], [0, 0, 0])
    np.testing.assert_array_equal(p["r_B"], [0, 0, file["z_B"]])
    np.testing.assert_array_equal(p["I_o"], np.diag([0, file["I_y"], file["I_z"]]))
    # Fossen's matrices are the negated derivatives; roll (index 3) is not in the file: 0.
    per_dof = lambda keys: [0 if k is None else -file[k] for k in keys]  # noqa: E731
    np.testing.assert_array_equal(p["M_A"], np.diag(per_dof(
        ["X_udot", "Y_vdot", "Z_wdot", None, "M_qdot", "N_rdot"])))
    np.testing.assert_array_equal(p["D_L"], np.diag(per_dof(["X_u", "Y_v", "Z_w", None, "M_q", "N_r"])))
    np.testing.assert_array_equal(p["D_quadratic"], per_dof(["X_uu", "Y_vv", "Z_ww", None, "M_qq", "N_rr"]))
    assert p["M_A"].shape == p["D_L"].shape == (6, 6) and p["I_o"].shape == (3, 3)


def test_the_reports_parameter_units_are_the_librarys(model):
    # The report (python/uuvtrack/report.py) runs without the extension, so it keeps its own
    # copy of the units; it must be kVehicleFields' (include/uuvtrack/model/vehicle_model.h),
    # one unit for each parameter VehicleModel.parameters gives.
    from uuvtrack import report
    units = uuvtrack.VehicleModel.parameter_units()
    assert report.PARAMETER_UNITS == units
    assert list(units) == [k for k in model.parameters if k not in ("name", "source", "dofs")]


def test_M_is_diagonal_and_positive(model):
    M = model.M
    assert M.shape == (5, 5) and M.dtype == np.float64
    np.testing.assert_array_equal(M, np.diag(np.diag(M)))
    assert (np.diag(M) > 0).all() and model.is_diagonal
    yaml = pytest.importorskip("yaml")
    p = yaml.safe_load(PAPER_VEHICLE.read_text())
    np.testing.assert_array_equal(np.diag(M), [p["m"] - p["X_udot"], p["m"] - p["Y_vdot"], p["m"] - p["Z_wdot"],
                                               p["I_y"] - p["M_qdot"], p["I_z"] - p["N_rdot"]])
    np.testing.assert_array_equal(model.M_diagonal, np.diag(M))
    np.testing.assert_allclose(model.M_inv @ M, np.eye(5), atol=1e-15)
    np.testing.assert_array_equal(model.M_RB, np.diag([p["m"]] * 3 + [p["I_y"], p["I_z"]]))


def test_C_is_skew_symmetric_and_does_no_work(model):
    for _, nu in random_states():
        C = model.C(nu)
        np.testing.assert_array_equal(C, -C.T)
        assert abs(nu @ C @ nu) < 1e-9


def test_D_is_positive_definite(model):
    for _, nu in random_states():
        D = model.D(nu)
        np.testing.assert_array_equal(D, np.diag(np.diag(D)))
        assert (np.linalg.eigvalsh(0.5 * (D + D.T)) > 0).all()
        assert nu @ D @ nu > 0  # damping never adds energy


def test_J_inverse_and_derivative(model):
    for eta, nu in random_states():
        J = model.J(eta)
        np.testing.assert_allclose(model.J_inv(eta) @ J, np.eye(5), atol=1e-12)
        np.testing.assert_allclose(J @ model.J_inv(eta), np.eye(5), atol=1e-12)
        eta_dot = J @ nu
        h = 1e-6
        numeric = (model.J(eta + h * eta_dot) - model.J(eta - h * eta_dot)) / (2 * h)
        np.testing.assert_allclose(model.J_dot(eta, eta_dot), numeric, atol=1e-6)
        np.testing.assert_allclose(model.eta_dot(eta, nu), eta_dot, rtol=1e-13, atol=1e-13)


def test_kinetics_and_Theta_follow_eqs_5_and_13(model):
    M = model.M
    for eta, nu in random_states():
        tau, delta = RNG.uniform(-100, 100, 5), RNG.uniform(-1, 1, 5)
        J, J_inv = model.J(eta), model.J_inv(eta)
        f = (model.C(nu) + model.D(nu)) @ nu + model.g(eta)
        np.testing.assert_allclose(model.coriolis_damping_force(nu), (model.C(nu) + model.D(nu)) @ nu, atol=1e-9)
        expected = np.linalg.solve(M, tau + M @ J_inv @ delta - f)
        np.testing.assert_allclose(model.nu_dot(eta, nu, tau, delta), expected, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(model.dynamics(eta, nu, tau, delta), expected, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(model.nu_dot(eta, nu, tau), np.linalg.solve(M, tau - f), rtol=1e-12, atol=1e-12)
        theta = -J @ np.linalg.solve(M, f) + model.J_dot(eta, J @ nu) @ nu
        np.testing.assert_allclose(model.Theta(eta, nu), theta, rtol=1e-12, atol=1e-12)


def test_g_is_the_restoring_force(model):
    z_B, B = -0.05, 1813.0  # vehicles/paper-auv.yaml; W = B
    g = model.g([0, 0, 0, 0.3, 0])
    np.testing.assert_allclose(g, [0, 0, 0, -z_B * B * math.sin(0.3), 0], atol=1e-12)


# ---- tracking_error ----------------------------------------------------------------------

def test_tracking_error_is_eqs_12_to_15(model):
    eta, nu = np.array([1, 2, 3, 0.1, 0.2]), np.array([0.5, 0.1, -0.1, 0.02, 0.05])
    eta_d, nu_d = np.array([1.1, 1.9, 3.2, 0.05, 0.25]), np.array([0.4, 0, 0, 0.01, 0.1])
    tau_d = np.array([50, 30, 20, -12, 12.0])
    e = uuvtrack.tracking_error(model, eta, nu, eta_d, nu_d, tau_d)
    np.testing.assert_allclose(e.eta_e, eta - eta_d)
    np.testing.assert_allclose(e.omega_e, model.J(eta) @ nu - model.J(eta_d) @ nu_d, atol=1e-15)
    theta_e = -model.J(eta_d) @ np.linalg.solve(model.M, tau_d) + model.Theta(eta, nu) - model.Theta(eta_d, nu_d)
    np.testing.assert_allclose(e.Theta_e, theta_e, rtol=1e-12, atol=1e-12)
    tau = np.array([10, -5, 3, 1, -2.0])
    np.testing.assert_allclose(e.acceleration_of(tau), model.J(eta) @ np.linalg.solve(model.M, tau), atol=1e-15)
    np.testing.assert_allclose(e.force_for(e.acceleration_of(tau)), tau, rtol=1e-12)
    delta = np.full(5, 0.1)
    np.testing.assert_allclose(e.omega_e_dot(tau, delta), e.acceleration_of(tau) + delta + e.Theta_e)
    assert set(e.as_dict()) == {"eta", "eta_e", "omega_e", "Theta_e"}
    assert e.dofs == model.dofs and e.t == 0.0 and e.model.name == model.name
    np.testing.assert_array_equal(e.eta, eta)
    np.testing.assert_array_equal(e.nu, nu)
    np.testing.assert_array_equal(e.eta_d, eta_d)
    np.testing.assert_allclose(e.eta_d_dot, model.J(eta_d) @ nu_d, atol=1e-15)
    np.testing.assert_allclose(e.eta_d_ddot, model.J(eta_d) @ np.linalg.solve(model.M, tau_d)
                               + model.Theta(eta_d, nu_d), rtol=1e-12, atol=1e-12)
    assert uuvtrack.tracking_error(model, eta, nu, eta_d, nu_d, tau_d, t=2.5).t == 2.5


def test_geometric_reference_error_and_the_eq_11_sample(model):
    eta, nu = np.array([1, 2, 3, 0.1, 0.2]), np.array([0.5, 0.1, -0.1, 0.02, 0.05])
    eta_d, eta_d_dot, eta_d_ddot = np.array([1.2, 2, 2.9, 0, 0.3]), np.full(5, 0.1), np.full(5, -0.02)
    e = uuvtrack.tracking_error_reference(model, eta, nu, eta_d, eta_d_dot, eta_d_ddot, t=1.0)
    np.testing.assert_allclose(e.omega_e, model.J(eta) @ nu - eta_d_dot, atol=1e-15)
    np.testing.assert_allclose(e.Theta_e, model.Theta(eta, nu) - eta_d_ddot, rtol=1e-13, atol=1e-15)
    # the Eq. 11 error is the geometric one of the sample the model gives
    nu_d, tau_d = np.array([0.4, 0, 0, 0.01, 0.1]), np.array([50, 30, 20, -12, 12.0])
    r = uuvtrack.reference_sample(model, eta_d, nu_d, tau_d)
    a = uuvtrack.tracking_error(model, eta, nu, eta_d, nu_d, tau_d)
    b = uuvtrack.tracking_error_reference(model, eta, nu, r["eta_d"], r["eta_d_dot"], r["eta_d_ddot"])
    for name in ("eta_e", "omega_e", "Theta_e"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))


def test_heading_error_is_wrapped_across_pi(model):
    """+3.1 rad against -3.13 rad (= 3.153 rad) is 0.053 rad behind, not 6.23 ahead."""
    eta, eta_d = np.array([0, 0, 0, 0, 3.1]), np.array([0, 0, 0, 0, -3.13])
    e = uuvtrack.tracking_error_reference(model, eta, np.zeros(5), eta_d, np.zeros(5), np.zeros(5))
    assert e.eta_e[4] == pytest.approx(3.1 + 3.13 - 2 * math.pi, abs=1e-12)
    tau = uuvtrack.Ntsmc(model).step_reference(0.0, eta, np.zeros(5), eta_d, np.zeros(5), np.zeros(5))
    assert 0 < tau[4] < 100  # turns on, the short way, gently


def test_tracking_error_keeps_its_model_alive():
    import gc
    model = uuvtrack.VehicleModel()
    e = uuvtrack.tracking_error(model, np.zeros(5), np.zeros(5), np.zeros(5), np.zeros(5), np.ones(5))
    expected = e.acceleration_of(np.ones(5))
    del model
    gc.collect()
    np.testing.assert_array_equal(e.acceleration_of(np.ones(5)), expected)
    assert e.model.name == "paper-auv"


# ---- the observer ------------------------------------------------------------------------

def test_fdo_estimates_a_disturbance_in_finite_time():
    """omega_e_dot = u + delta(t) with a known input u: z1 converges to delta."""
    fdo = uuvtrack.FiniteTimeDisturbanceObserver()
    np.testing.assert_array_equal(fdo.gains["L"], np.full(5, 30.0))
    dt, omega = 1e-3, np.zeros(5)
    fdo.reset(omega)
    np.testing.assert_array_equal(fdo.z1, np.zeros(5))
    delta = lambda t: np.array([0.3, -0.4, 0.6, 0.2, -0.3]) * np.cos(0.2 * math.pi * t)  # noqa: E731
    for k in range(10000):
        t = k * dt
        u = np.full(5, 0.1) * math.sin(t)
        fdo.update(omega, u, dt)
        omega = omega + dt * (u + delta(t))
    assert np.abs(fdo.z1 - delta(10.0)).max() < 0.02
    assert np.abs(fdo.z0 - omega).max() < 1e-3
    fdo.reset(np.ones(5))
    np.testing.assert_array_equal(fdo.z0, np.ones(5))
    np.testing.assert_array_equal(fdo.z2, np.zeros(5))


def test_fdo_gain_forms():
    fdo = uuvtrack.FiniteTimeDisturbanceObserver(beta1=[1, 2, 3, 4, 5], L=np.float32(10))
    np.testing.assert_array_equal(fdo.gains["beta1"], [1, 2, 3, 4, 5])
    np.testing.assert_array_equal(fdo.gains["L"], np.full(5, 10.0))
    with pytest.raises(ValueError, match=r"FiniteTimeDisturbanceObserver\(\): key 'fdo\.beta2': value '-1\.0': expected a positive gain"):
        uuvtrack.FiniteTimeDisturbanceObserver(beta2=-1)
    with pytest.raises(ValueError, match=r"dt: expected a positive number"):
        uuvtrack.FiniteTimeDisturbanceObserver().update(np.zeros(5), np.zeros(5), 0.0)


def test_fdo_dof_sets():
    assert uuvtrack.FiniteTimeDisturbanceObserver().dofs == ["x", "y", "z", "theta", "psi"]
    six = ["x", "y", "z", "phi", "theta", "psi"]
    fdo = uuvtrack.FiniteTimeDisturbanceObserver(beta1=[1, 2, 3, 4, 5, 6], dofs=six)
    assert fdo.dofs == six and fdo.gains["beta1"].tolist() == [1, 2, 3, 4, 5, 6]
    fdo.reset(np.arange(6.0))
    np.testing.assert_array_equal(fdo.z0, np.arange(6.0))
    fdo.update(np.zeros(6), np.ones(6), 1e-3)
    assert fdo.z1.shape == (6,)
    with pytest.raises(ValueError, match=r"^omega_e: expected shape \(6,\) \(x, y, z, phi, theta, psi\), got \(5,\)$"):
        fdo.reset(np.zeros(5))
    assert uuvtrack.FiniteTimeDisturbanceObserver(dofs=["x", "y", "psi"]).z1.shape == (3,)
    assert uuvtrack.FiniteTimeDisturbanceObserver(dofs=uuvtrack.VehicleModel()).dofs[3] == "theta"
    with pytest.raises(ValueError, match=r"beta1.*expected a list of 3 gains \(x, y, psi\)"):
        uuvtrack.FiniteTimeDisturbanceObserver(beta1=[1, 2], dofs=["x", "y", "psi"])
    for bad in (["x", "psi", "y"], ["x", "x"], ["roll"], [], "x"):
        with pytest.raises(ValueError, match=r"dofs: expected None, a VehicleModel or a list of DOF names"):
            uuvtrack.FiniteTimeDisturbanceObserver(dofs=bad)


# ---- controllers -------------------------------------------------------------------------

def some_inputs(scenario, t=0.0):
    return (t, scenario.eta0, scenario.nu0, scenario.eta_d0, scenario.nu_d0, scenario.tau_d(t))


@pytest.fixture(scope="module")
def condition1():
    return uuvtrack.Scenario.paper(1)


def test_scenario_controllers_have_its_gains(condition1):
    c = condition1.controller("fdo-ntsmc")
    assert isinstance(c, uuvtrack.FdoNtsmc) and isinstance(c, uuvtrack.Controller)
    assert (c.type, c.name, c.control_period) == ("fdo-ntsmc", "fdo-ntsmc", 1e-3)
    assert set(c.gains) == {"p", "q", "k", "alpha", "kappa", "beta1", "beta2", "beta3", "L"}
    np.testing.assert_array_equal(c.gains["kappa"], np.full(5, 3.6))
    assert isinstance(condition1.controller("ntsmc"), uuvtrack.Ntsmc)
    assert isinstance(condition1.controller("bsmc"), uuvtrack.Bsmc)
    assert_same_parameters(c.model.parameters, condition1.vehicle.parameters)
    assert c.model_description == "the plant's vehicle" and c.dofs == condition1.dofs
    assert c.reference_model.name == condition1.reference_vehicle.name == "paper-auv"
    with pytest.raises(ValueError, match="'pid': no such controller"):
        condition1.controller("pid")


def test_the_ways_to_make_a_controller_agree(condition1):
    args = some_inputs(condition1)
    ways = [condition1.controller("fdo-ntsmc"), uuvtrack.FdoNtsmc(), uuvtrack.FdoNtsmc(condition1.vehicle, 1e-3),
            uuvtrack.Controller("fdo-ntsmc", kappa=3.6), uuvtrack.make_controller("fdo-ntsmc", L=[30] * 5)]
    taus = [c.step(*args) for c in ways]
    for tau in taus[1:]:
        np.testing.assert_array_equal(tau, taus[0])
    other = uuvtrack.FdoNtsmc(kappa=[1, 2, 3, 4, 5])
    assert not np.array_equal(other.step(*args), taus[0])


def test_step_is_compute_then_applied_and_reset_restarts(condition1):
    a, b = condition1.controller("fdo-ntsmc"), condition1.controller("fdo-ntsmc")
    limit = np.array([250, 250, 250, 50, 50.0])
    first = []
    for k in range(50):
        args = some_inputs(condition1, k * 1e-3)
        tau_a = a.step(*args, tau_applied=lambda tau: np.clip(tau, -limit, limit))
        tau_b = b.compute(*args)
        b.applied(np.clip(tau_b, -limit, limit))
        np.testing.assert_array_equal(tau_a, tau_b)
        np.testing.assert_array_equal(a.z1, b.z1)
        first.append(tau_a)
    assert a.t == pytest.approx(49e-3)
    assert not np.array_equal(a.z1, np.zeros(5))  # the observer has moved
    a.reset()
    np.testing.assert_array_equal(a.step(*some_inputs(condition1)), first[0])


def test_tau_applied_changes_what_the_observer_sees(condition1):
    a, b = condition1.controller("fdo-ntsmc"), condition1.controller("fdo-ntsmc")
    for k in range(3):
        args = some_inputs(condition1, k * 1e-3)
        a.step(*args)
        b.step(*args, tau_applied=np.zeros(5))
    assert not np.array_equal(a.z1, b.z1)


def test_compute_and_applied_must_alternate(condition1):
    c = condition1.controller("bsmc")
    with pytest.raises(RuntimeError, match=r"applied\(\) needs a compute\(\)"):
        c.applied()
    c.compute(*some_inputs(condition1))
    with pytest.raises(RuntimeError, match=r"compute\(\) called twice"):
        c.compute(*some_inputs(condition1))
    c.applied()


def test_controller_state_accessors(condition1):
    c = condition1.controller("ntsmc")
    assert c.z1 is None and c.last_error is None
    c.step(*some_inputs(condition1))
    e = c.last_error
    np.testing.assert_array_equal(e.eta_e, condition1.eta0 - condition1.eta_d0)
    k, r = 2.0, 7 / 5
    sig = lambda x, a: np.abs(x) ** a * np.sign(x)  # noqa: E731
    np.testing.assert_allclose(c.s, e.eta_e + k * sig(e.omega_e, r), rtol=1e-14)
    f = condition1.controller("fdo-ntsmc")
    np.testing.assert_array_equal(f.z1, np.zeros(5))
    assert "fdo-ntsmc" in repr(f)


def test_bad_gains():
    with pytest.raises(ValueError, match=r"FdoNtsmc\(\): key 'ntsmc\.p': value '4\.0': expected an odd positive integer"):
        uuvtrack.FdoNtsmc(p=4)
    with pytest.raises(ValueError, match=r"key 'ntsmc\.q': value '11\.0': expected q/p in \(1, 2\) \(got q/p = 11/5 = 2\.2 for x\)"):
        uuvtrack.Ntsmc(q=11)
    with pytest.raises(ValueError, match=r"key 'ntsmc\.alpha\[3\]': value '1\.5': expected a number in \(0, 1\)"):
        uuvtrack.Ntsmc(alpha=[0.7, 0.7, 0.7, 1.5, 0.7])
    with pytest.raises(ValueError, match=r"key 'ntsmc\.kappa': value a list \[1\.0, 2\.0, 3\.0\]: expected a list of 5 .*\(x, y, z, theta, psi\)"):
        uuvtrack.Ntsmc(kappa=[1, 2, 3])
    with pytest.raises(ValueError, match=r"key 'bsmc\.eps': value 'NaN': expected a finite number"):
        uuvtrack.Bsmc(eps=float("nan"))
    with pytest.raises(ValueError, match=r"unknown gain 'beta1' for a bsmc controller: expected one of: c1, c2, eps, phi"):
        uuvtrack.Controller("bsmc", beta1=2)
    with pytest.raises(ValueError, match=r"Controller\('lqr'\): key 'type': unknown controller 'lqr': expected one of: fdo-ntsmc, ntsmc, bsmc, pid, computed-torque, ismc, super-twisting, adrc"):
        uuvtrack.Controller("lqr")
    with pytest.raises(ValueError, match=r"control_period: expected a positive number"):
        uuvtrack.Bsmc(control_period=-1e-3)
    with pytest.raises(ValueError, match=r"model: expected a uuvtrack.VehicleModel or None, got str"):
        uuvtrack.Bsmc("paper-auv")
    with pytest.raises(TypeError):
        uuvtrack.FdoNtsmc(None, 1e-3, 5)  # gains are keyword-only


# ---- argument checks ---------------------------------------------------------------------

@pytest.mark.parametrize("bad, message", [
    (np.zeros(4), r"eta: expected shape \(5,\) \(x, y, z, theta, psi\), got \(4,\)"),
    (np.zeros((5, 1)), r"eta: expected shape \(5,\) \(x, y, z, theta, psi\), got \(5, 1\)"),
    (3.0, r"eta: expected shape \(5,\) \(x, y, z, theta, psi\), got \(\)"),
    ([1, 2, 3, 4, float("nan")], r"eta: non-finite value nan at index 4"),
    (np.array([0, 0, 0, np.inf, 0]), r"eta: non-finite value inf at index 3"),
    (np.array(list("abcde")), r"eta: expected numbers, got strings \(ndarray of <U1\)"),
    (np.zeros(5, dtype=complex), r"eta: expected real numbers, got a complex array"),
    ("12345", r"eta: expected numbers, got str"),
    (None, r"eta: expected numbers, got NoneType"),
    ([1, 2, "x", 4, 5], r"eta: expected numbers, got strings \(list of <U21\)"),  # as the array
    (["1", "2", "3", "4", "5"], r"eta: expected numbers, got strings \(list of <U1\)"),
    (np.array([1, None, 3, 4, 5], dtype=object), r"eta: expected an array of numbers, got dtype object"),
])
def test_bad_vectors_are_value_errors_naming_the_argument(bad, message, model, condition1):
    with pytest.raises(ValueError, match=message):
        model.g(bad)
    with pytest.raises(ValueError, match=message):
        uuvtrack.tracking_error(model, bad, np.zeros(5), np.zeros(5), np.zeros(5), np.zeros(5))
    c = condition1.controller("fdo-ntsmc")
    with pytest.raises(ValueError, match=message):
        c.step(0.0, bad, condition1.nu0, condition1.eta_d0, condition1.nu_d0, condition1.tau_d(0))
    c.step(*some_inputs(condition1))  # still usable: the bad call changed nothing


def test_each_argument_is_named(model, condition1):
    good = dict(t=0.0, eta=condition1.eta0, nu=condition1.nu0, eta_d=condition1.eta_d0,
                nu_d=condition1.nu_d0, tau_d=condition1.tau_d(0))
    c = condition1.controller("bsmc")
    for name in ("eta", "nu", "eta_d", "nu_d", "tau_d"):
        with pytest.raises(ValueError, match=rf"^{name}: expected shape \(5,\) \(x, y, z, theta, psi\), got \(4,\)$"):
            c.step(**dict(good, **{name: np.zeros(4)}))
    with pytest.raises(ValueError, match=r"^t: expected a finite number"):
        c.step(**dict(good, t=float("nan")))
    with pytest.raises(ValueError, match=r"^tau_applied: expected shape \(5,\) \(x, y, z, theta, psi\), got \(2,\)$"):
        c.step(**good, tau_applied=[1, 2])
    c.step(**good)  # the failed step was completed with the computed tau
    with pytest.raises(ValueError, match=r"^delta: expected shape"):
        model.nu_dot(np.zeros(5), np.zeros(5), np.zeros(5), np.zeros(3))
    with pytest.raises(ValueError, match=r"^eta_dot: expected shape"):
        model.J_dot(np.zeros(5), [1, 2])


def test_inputs_of_other_dtypes_and_layouts_are_accepted(model):
    base = model.Theta(np.array([1, 2, 3, 0.1, 0.2]), np.array([0.5, 0.1, 0.2, 0.01, 0.03]))
    strided = np.zeros(10)
    strided[::2] = [1, 2, 3, 0.1, 0.2]
    for eta in ([1, 2, 3, 0.1, 0.2], (1, 2, 3, 0.1, 0.2), strided[::2]):
        np.testing.assert_array_equal(model.Theta(eta, [0.5, 0.1, 0.2, 0.01, 0.03]), base)
    assert model.g(np.arange(5)).dtype == np.float64  # integers are converted
    np.testing.assert_array_equal(model.g(np.arange(5, dtype=np.int32)), model.g(np.arange(5.0)))
    np.testing.assert_array_equal(model.g(np.arange(5, dtype=np.float32)), model.g(np.arange(5.0)))


def test_scenario_signals_and_fields(condition1):
    s = condition1
    np.testing.assert_allclose(s.tau_d(0.0), [50, 30, 20, -12, 12])
    phase = np.array([-1 / 3, -1 / 4, -1 / 6, -1 / 2, -1 / 3]) * math.pi
    amplitude = np.array([0.3, 0.4, 0.6, 0.2, 0.3])
    w = np.array([0.2, 0.4, 0.6, 0.2, 0.4]) * math.pi
    np.testing.assert_allclose(s.delta(1.7), amplitude * np.cos(w * 1.7 + phase), rtol=1e-14)
    assert (s.horizon_s, s.plant_step_s, s.control_period_s, s.substeps, s.control_steps) == (60, 1e-3, 1e-3, 1, 60000)
    assert s.tau_max is None and uuvtrack.Scenario.paper(3).tau_max.tolist() == [250, 250, 250, 50, 50]
    assert s.controller_names == ["fdo-ntsmc", "ntsmc", "bsmc"]
    assert s.file == "scenarios/paper/condition1.yaml" and s.vehicle_file == "vehicles/paper-auv.yaml"
    assert s.source_text == (REPO / "scenarios" / "paper" / "condition1.yaml").read_text()
    with pytest.raises(ValueError, match="no built-in scenario for paper condition 4"):
        uuvtrack.Scenario.paper(4)
