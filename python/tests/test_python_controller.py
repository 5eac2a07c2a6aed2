"""Controllers written in Python, run by uuvtrack.run(scenario, controllers={"name": obj})
and uuvtrack.study(..., controllers={"name": obj}):
the same law as a built-in controller gives the built-in controller's numbers, the results
are written like the built-in ones, and a bad controller is a clear error."""

import json
from pathlib import Path

import threading

import numpy as np
import pytest

import bindings_support
import uuvtrack  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


class Wrapped:
    """A built-in C++ controller driven through the Python-controller interface: the law of
    the built-in, so run() must give its numbers."""

    def __init__(self, controller):
        self.controller = controller
        self.calls = {"reset": 0, "compute": 0, "applied": 0}

    def reset(self):
        self.calls["reset"] += 1
        self.controller.reset()

    def compute(self, error):
        self.calls["compute"] += 1
        return self.controller.compute_reference(error.t, error.eta, error.nu, error.eta_d,
                                                 error.eta_d_dot, error.eta_d_ddot)

    def applied(self, error, tau, dt):
        self.calls["applied"] += 1
        assert dt > 0
        self.controller.applied(tau)


class ProportionalDerivative:
    """tau = M (-Kp eta_e - Kd omega_e) in the body frame, only compute(): no reset, no applied."""

    def compute(self, error):
        return error.model.M @ (np.linalg.solve(error.model.J(error.eta),
                                                -1.0 * error.eta_e - 2.0 * error.omega_e))


@pytest.fixture(scope="module")
def short_condition1():
    return uuvtrack.load_scenario(bindings_support.paper_dict(1, horizon=4.0))


@pytest.mark.parametrize("name", ["fdo-ntsmc", "bsmc"])
def test_a_built_in_law_through_python_gives_the_built_in_numbers(short_condition1, name):
    built_in = uuvtrack.run(short_condition1, name)[name]
    wrapped = Wrapped(short_condition1.controller(name))
    mine = uuvtrack.run(short_condition1, {"mine": wrapped})["mine"]
    assert mine.status == "ok"
    steps = round(4.0 / 0.001)
    assert wrapped.calls == {"reset": 1, "compute": steps, "applied": steps}
    for metric in ("IAE", "ITAE", "ISE", "control_effort", "tau_total_variation"):
        np.testing.assert_allclose(mine.metrics[metric], built_in.metrics[metric],
                                   rtol=1e-12, atol=0, err_msg=metric)
    np.testing.assert_allclose(mine.eta, built_in.eta, rtol=0, atol=1e-12)


def test_python_and_built_in_controllers_run_side_by_side_and_are_written(short_condition1,
                                                                           tmp_path):
    runs = uuvtrack.run(short_condition1, {"bsmc": None, "pd": ProportionalDerivative()})
    assert list(runs) == ["bsmc", "pd"]
    assert runs["pd"].status == "ok"
    assert float(np.sum(runs["pd"].metrics["IAE"])) > 0
    runs.to_folder(tmp_path / "out")
    metrics = json.loads((tmp_path / "out" / "metrics.json").read_text())
    assert metrics["scenario"]["controllers"]["pd"]["type"] == "python"
    assert "ProportionalDerivative" in metrics["scenario"]["controllers"]["pd"]["model"]
    assert (tmp_path / "out" / "pd.csv").read_text().count("\n") > 100


def test_a_bad_python_controller_is_a_clear_error(short_condition1):
    with pytest.raises(TypeError, match=r"controllers\['x'\]: expected an object with compute"):
        uuvtrack.run(short_condition1, {"x": object()})
    with pytest.raises(ValueError, match="has a controller of that name already"):
        uuvtrack.run(short_condition1, {"bsmc": ProportionalDerivative()})
    with pytest.raises(ValueError, match="controller name"):
        uuvtrack.run(short_condition1, {"bad name": ProportionalDerivative()})

    class WrongLength:
        def compute(self, error):
            return [1.0, 2.0]

    with pytest.raises(ValueError, match=r"controller 'w': compute\(error\)'s result"):
        uuvtrack.run(short_condition1, {"w": WrongLength()})

    class Raises:
        def compute(self, error):
            raise RuntimeError("my controller failed")

    with pytest.raises(RuntimeError, match="my controller failed"):
        uuvtrack.run(short_condition1, {"r": Raises()})


def test_a_python_controller_in_a_study_gives_the_built_in_rows():
    condition1 = ROOT / "scenarios/paper/condition1.yaml"
    study = {"scenario": str(condition1), "controllers": ["bsmc"], "runs": 3, "seed": 2,
             "vary": [{"key": "disturbance.delta[0].cos.phi", "uniform": [-3, 3]},
                      {"key": "vehicle.m", "uniform": [0.8, 1.2], "relative": True}]}
    # The law of the study's bsmc, with the base vehicle as its model as the built-in has
    # when the plant varies.
    wrapped = Wrapped(uuvtrack.load_scenario(condition1).controller("bsmc"))
    result = uuvtrack.study(study, set=["simulation.horizon=1"], bootstrap=200,
                            controllers={"bsmc": None, "mine": wrapped})
    table = result.table
    mine, built_in = table[table["controller"] == "mine"], table[table["controller"] == "bsmc"]
    assert list(mine["index"]) == list(built_in["index"]) == [0, 1, 2]
    assert len(set(mine["vehicle.m"])) == 3  # the plant did vary
    for column in ("IAE_x", "ITAE_z", "ISE_psi", "control_effort_theta"):
        np.testing.assert_allclose(mine[column], built_in[column], rtol=1e-12, atol=0,
                                   err_msg=column)
    assert wrapped.calls["reset"] == 3
    assert "mine" in result.summary["grid_points"][0]["controllers"]
    # jobs=2: the C++ controllers on two workers, the Python one on this thread; the same rows.
    threads = set()

    class OnWhichThread(Wrapped):
        def compute(self, error):
            threads.add(threading.get_ident())
            return super().compute(error)

    on_threads = OnWhichThread(uuvtrack.load_scenario(condition1).controller("bsmc"))
    two = uuvtrack.study(study, set=["simulation.horizon=1"], bootstrap=200, jobs=2,
                         controllers={"bsmc": None, "mine": on_threads})
    assert threads == {threading.get_ident()}
    assert repr(two.table.tolist()) == repr(table.tolist())  # (nan == nan as text)
    with pytest.raises(ValueError, match="has a controller of that name already"):
        uuvtrack.study(study, controllers={"bsmc": wrapped})
