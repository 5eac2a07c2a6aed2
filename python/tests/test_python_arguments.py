"""uuvtrack.study() and uuvtrack.tune() check every argument as the CLI checks its flag (the
same limits), with an InputError naming the argument, the value and what was expected; numpy
numbers are numbers; a str is not taken for a list. study() reports progress as runs finish."""
from pathlib import Path

import numpy as np
import pytest

from bindings_support import extension

extension()
import uuvtrack  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
STUDY = ROOT / "studies" / "paper-robustness.yaml"
CONDITION1 = ROOT / "scenarios" / "paper" / "condition1.yaml"
SHORT = ["simulation.horizon=0.05"]


@pytest.mark.parametrize("argument, value, expected", [
    ("runs", 0, "from 1 to 1000000"),
    ("runs", -5, "from 1 to 1000000"),
    ("runs", 2.5, "a whole number"),
    ("runs", True, "a whole number"),
    ("jobs", 0, "from 1 to 1024"),
    ("jobs", -1, "from 1 to 1024"),
    ("jobs", 1025, "from 1 to 1024"),
    ("bootstrap", 0, "from 200 to 1000000"),
    ("bootstrap", 199, "from 200 to 1000000"),
    ("keep_logs", -1, "from 0 to 1000"),
    ("seed", -1, "from 0"),
    ("resume", "yes", "True or False"),
    ("set", "simulation.horizon=0.05", "a list of strings"),
    ("controllers", "bsmc", "a list of strings"),
    ("controllers", ["bsmc", 3], "got a int in it"),
    ("progress", "yes", "a callable"),
])
def test_a_bad_study_argument_is_named(argument, value, expected, tmp_path):
    out = tmp_path / "out"
    with pytest.raises(uuvtrack.InputError) as error:
        uuvtrack.study(STUDY, **{"runs": 1, "set": SHORT, "out": out, argument: value})
    message = str(error.value)
    assert f"study({argument}={value!r})" in message
    assert expected in message
    assert not out.exists()  # refused before anything was written


def test_numpy_numbers_are_numbers():
    result = uuvtrack.study(STUDY, runs=np.int64(2), jobs=np.int32(2), seed=np.uint64(3),
                            set=np.array(SHORT), bootstrap=np.int64(200), progress=False)
    assert len(result.table) == 6


@pytest.mark.parametrize("argument, value, expected", [
    ("budget", 1, "from 2 to 1000000"),
    ("budget", 2.5, "from 2 to 1000000"),
    ("effort", float("nan"), "a finite number >= 0"),
    ("chattering", float("inf"), "a finite number >= 0"),
    ("chattering", -1, "a finite number >= 0"),
    ("seed", -1, "from 0 to 4294967295"),
    ("weights", "11111", "a list of numbers"),
    ("per_dof", "no", "True or False"),
])
def test_a_bad_tune_argument_is_named(argument, value, expected):
    with pytest.raises(uuvtrack.InputError) as error:
        uuvtrack.tune(CONDITION1, "bsmc", **{"budget": 2, argument: value})
    assert f"tune({argument}={value!r})" in str(error.value)
    assert expected in str(error.value)


def test_a_non_finite_weight_is_named_by_its_position():
    with pytest.raises(uuvtrack.InputError, match=r"tune\(weights\[3\]=nan\)"):
        uuvtrack.tune(CONDITION1, "bsmc", budget=2, weights=[1, 1, 1, float("nan"), 1])


def test_progress_is_reported_on_the_calling_thread():
    import threading
    calls = []
    uuvtrack.study(STUDY, runs=5, set=SHORT, bootstrap=200, jobs=2,
                   progress=lambda done, total, elapsed: calls.append(
                       (done, total, elapsed, threading.get_ident())))
    assert calls, "no progress reported"
    assert calls[-1][:2] == (5, 5)
    assert all(total == 5 and 1 <= done <= 5 for done, total, _, _ in calls)
    assert [c[0] for c in calls] == sorted({c[0] for c in calls})  # increasing, each once
    assert {c[3] for c in calls} == {threading.get_ident()}


def test_an_error_in_the_progress_callback_stops_the_study(tmp_path):
    def fails(done, total, elapsed):
        raise RuntimeError("my progress bar broke")

    with pytest.raises(RuntimeError, match="my progress bar broke"):
        uuvtrack.study(STUDY, runs=50, set=SHORT, bootstrap=200, out=tmp_path / "s",
                       progress=fails)
    # The rows written so far stay, to resume.
    assert (tmp_path / "s" / "runs.csv").is_file()
