"""uuvtrack.tune(): the CLI's tuner from Python. It improves on the defaults on a small budget,
is deterministic by seed, writes the CLI's files, and refuses bad arguments."""

import numpy as np
import pytest

import bindings_support
import uuvtrack  # noqa: E402


@pytest.fixture(scope="module")
def short_condition1():
    return uuvtrack.load_scenario(bindings_support.paper_dict(1, horizon=3.0))


@pytest.fixture(scope="module")
def tuned_bsmc(short_condition1):
    return uuvtrack.tune(short_condition1, "bsmc", objective="ITAE", budget=8, seed=3)


def test_tune_improves_on_the_defaults_within_its_budget(tuned_bsmc):
    t = tuned_bsmc
    assert t.controller == "bsmc" and t.type == "bsmc"
    assert len(t.history) == 8
    assert t.history[0]["stage"] == "start"
    assert t.history[0]["objective"] == t.start_objective
    assert t.best_objective < t.start_objective
    assert t.best_objective == min(h["objective"] for h in t.history)
    assert set(t.best_gains) == {"c1", "c2", "eps", "phi"}
    assert any(not np.array_equal(t.best_gains[k], t.start_gains[k]) for k in t.best_gains)
    assert "controllers:\n  bsmc:\n    type: bsmc\n" in t.snippet


def test_tune_is_deterministic_by_seed(short_condition1, tuned_bsmc):
    again = uuvtrack.tune(short_condition1, "bsmc", objective="ITAE", budget=8, seed=3)
    assert [h["objective"] for h in again.history] == [h["objective"] for h in tuned_bsmc.history]
    other = uuvtrack.tune(short_condition1, "bsmc", objective="ITAE", budget=8, seed=4)
    assert [h["values"] for h in other.history] != [h["values"] for h in tuned_bsmc.history]


def test_tune_writes_the_clis_files(tuned_bsmc, tmp_path):
    out = tuned_bsmc.to_folder(tmp_path / "tune")
    names = sorted(p.name for p in out.iterdir())
    assert names == [".uuvtrack-output", "history.csv", "report.md", "tuned.yaml"]
    assert (out / "history.csv").read_text().count("\n") == 9  # header + 8 simulations
    assert "GN_ISRES" in (out / "report.md").read_text()


def test_tune_refuses_bad_arguments(short_condition1):
    with pytest.raises(ValueError, match="no such controller"):
        uuvtrack.tune(short_condition1, "pid", budget=4)
    with pytest.raises(ValueError, match="weights: expected 5 numbers"):
        uuvtrack.tune(short_condition1, "bsmc", weights=[1, 1], budget=4)
    with pytest.raises(ValueError, match=r"tune\(budget=1\): expected a number of simulations from 2"):
        uuvtrack.tune(short_condition1, "bsmc", budget=1)
    with pytest.raises(ValueError, match="ITAEX|objective|metric"):
        uuvtrack.tune(short_condition1, "bsmc", objective="ITAEX", budget=4)


def test_tune_horizon_replaces_the_scenarios_as_the_clis_option_does(short_condition1, tuned_bsmc):
    # horizon=1.5 on the 3 s scenario tunes exactly as the scenario written with 1.5 s does.
    shorter = uuvtrack.tune(short_condition1, "bsmc", objective="ITAE", budget=4, seed=3,
                            horizon=1.5)
    written = uuvtrack.tune(uuvtrack.load_scenario(bindings_support.paper_dict(1, horizon=1.5)),
                            "bsmc", objective="ITAE", budget=4, seed=3)
    assert [h["objective"] for h in shorter.history] == [h["objective"] for h in written.history]
    assert shorter.start_objective < tuned_bsmc.start_objective  # ITAE over half the time
    assert short_condition1.horizon_s == 3.0  # the scenario itself is unchanged
    for bad in (0, -1.0, float("nan"), "5", True):
        with pytest.raises(ValueError, match=r"tune\(horizon="):
            uuvtrack.tune(short_condition1, "bsmc", budget=4, horizon=bad)
