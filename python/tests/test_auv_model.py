"""uuvtrack.VehicleModel on a torpedo AUV (vehicles/remus100.yaml): nu_dot(eta, nu, u_actual,
V_c, beta_c) and actuator_rates(u_actual, u_command) against PythonVehicleSimulator's own
remus100.dynamics() (tests/data/pvs_remus100.json, see tests/data/README.md), the same
fixtures the C++ tests read (tests/model/auv_plant_test.cpp), and the argument checks."""
import json

import numpy as np
import pytest

import bindings_support
from bindings_support import BLUEROV2, REPO

bindings_support.extension()
import uuvtrack  # noqa: E402

FIXTURE = json.loads((REPO / "tests" / "data" / "pvs_remus100.json").read_text())
REMUS = REPO / "vehicles" / "remus100.yaml"
# Relative to the largest entry of the expected vector, as the C++ tests hold it (the issue
# asks 1e-9).
REL = 1e-12


def assert_close(actual, expected):
    expected = np.asarray(expected, dtype=float)
    assert isinstance(actual, np.ndarray) and actual.shape == expected.shape
    scale = np.max(np.abs(expected)) or 1.0
    assert np.max(np.abs(actual - expected)) <= REL * scale, (actual, expected)


@pytest.mark.parametrize("section", ["dynamics", "hull_only"])
def test_nu_dot_matches_pvs(section):
    model = uuvtrack.VehicleModel(REMUS)
    cases = FIXTURE[section]["cases"]
    assert len(cases) >= 40
    for c in cases:
        got = model.nu_dot(c["eta"], c["nu"], c["u_actual"], V_c=c["V_c"], beta_c=c["beta_c"])
        assert_close(got, c["nu_dot"])
        # u_actual by name gives the same bits.
        again = model.nu_dot(c["eta"], c["nu"], u_actual=c["u_actual"], V_c=c["V_c"],
                             beta_c=c["beta_c"])
        assert np.array_equal(got, again)


def test_actuator_rates_match_pvs():
    model = uuvtrack.VehicleModel(REMUS)
    for c in FIXTURE["dynamics"]["cases"]:
        assert_close(model.actuator_rates(c["u_actual"], c["u_control"]), c["u_actual_dot"])


def test_a_current_changes_nu_dot_and_zero_current_is_the_default():
    model = uuvtrack.VehicleModel(REMUS)
    eta, nu, u = [0, 0, 10, 0, 0, 0], [1.5, 0, 0, 0, 0, 0], [0, 0, 1000]
    calm = model.nu_dot(eta, nu, u)
    assert np.array_equal(calm, model.nu_dot(eta, nu, u, V_c=0.0, beta_c=1.0))
    # A current along the heading lowers the speed through the water: less drag, more surge
    # acceleration.
    assert model.nu_dot(eta, nu, u, V_c=0.5, beta_c=0.0)[0] > calm[0]


def test_actuator_rates_follow_the_lag():
    model = uuvtrack.VehicleModel(REMUS)
    # At rest, a 1000 rpm command: 1000 rpm / T_n (1 s); a deflection past the limit stops
    # at it: 15 deg / T_delta (0.1 s).
    rates = model.actuator_rates([0, 0, 0], [1.0, 0, 1000])
    assert rates[2] == pytest.approx(1000.0)
    assert rates[0] == pytest.approx(np.radians(15) / 0.1)
    assert rates[1] == 0


def test_bad_arguments_are_value_errors():
    model = uuvtrack.VehicleModel(REMUS)
    with pytest.raises(ValueError, match=r"u_actual: expected shape \(3,\)"):
        model.nu_dot([0] * 6, [0] * 6, [0, 0])
    with pytest.raises(ValueError, match="delta"):
        model.nu_dot([0] * 6, [0] * 6, [0, 0, 0], [0] * 6)
    with pytest.raises(ValueError, match="V_c"):
        model.nu_dot([0] * 6, [0] * 6, [0, 0, 0], V_c=float("nan"))
    with pytest.raises(ValueError, match="no hull"):
        uuvtrack.VehicleModel(BLUEROV2).actuator_rates([0], [0])


def test_a_force_vehicle_keeps_its_nu_dot_and_takes_a_current():
    model = uuvtrack.VehicleModel(BLUEROV2)
    eta, nu, tau = [0] * 6, [0.5, 0, 0, 0, 0, 0], [10, 0, 0, 0, 0, 0]
    calm = model.nu_dot(eta, nu, tau)
    assert np.array_equal(calm, model.nu_dot(eta, nu, tau, None))
    # Moving with a current at the vehicle's own speed: no drag.
    drifting = model.nu_dot(eta, nu, tau, V_c=0.5, beta_c=0.0)
    assert drifting[0] > calm[0]


def test_hull_fins_and_propeller_are_the_vehicle_files():
    # Read back through the tables beside the structs (kTorpedoHullFields, kFinFields,
    # kPropellerFields): every key the file gives, with its value as the loader derives it.
    model = uuvtrack.VehicleModel(REMUS)
    hull = model.hull
    assert hull["length"] == 1.6 and hull["diameter"] == 0.19
    assert hull["zero_munk_terms"] is True and hull["cross_flow_strips"] == 20
    np.testing.assert_array_equal(hull["r_G"], [0, 0, 0.02])
    fins = model.fins
    assert [f["name"] for f in fins] == ["rudder", "stern_plane"]
    assert fins[1]["lift_slope"] == 0.7
    assert fins[0]["max_deflection"] == pytest.approx(np.radians(15), rel=1e-15)
    np.testing.assert_array_equal(fins[0]["axis"], [0, 0, -1])
    propeller = model.propeller
    assert propeller["kt_slope"] == pytest.approx((0.1798 - 0.4566) / 0.6632, rel=1e-15)
    assert propeller["max_rpm"] == 1525 and propeller["wake_fraction"] == 0.056
    units = uuvtrack.VehicleModel.auv_units()
    assert list(units["hull"]) == list(hull) and units["hull"]["T_yaw"] == "s"
    assert list(units["fin"]) == list(fins[0]) and units["fin"]["area"] == "m²"
    assert list(units["propeller"]) == list(propeller) and units["propeller"]["max_rpm"] == "rpm"
    # A vehicle without a hull has none of them.
    rov = uuvtrack.VehicleModel(BLUEROV2)
    assert rov.hull is None and rov.fins == [] and rov.propeller is None
