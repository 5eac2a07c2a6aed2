"""StudyResult.to_folder() under careless input (issue 20): a user's folder or another
command's output is refused with InputError and left as it was; an earlier study's folder is
replaced as a whole (nothing of the old study stays beside the new one)."""
from pathlib import Path

import pytest

uuvtrack = pytest.importorskip("uuvtrack")
try:
    uuvtrack.study  # needs the C++ extension
except ImportError as missing:  # pragma: no cover - depends on the build
    pytest.skip(f"no extension: {missing}", allow_module_level=True)

ROOT = Path(__file__).resolve().parents[2]
STUDY = ROOT / "studies" / "paper-robustness.yaml"


@pytest.fixture(scope="module")
def result():
    return uuvtrack.study(STUDY, runs=2, set=["simulation.horizon=0.3"], bootstrap=200)


def test_a_users_folder_is_refused_and_left_as_it_was(result, tmp_path):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "runs.csv").write_text("my data\n")
    (mine / "notes.txt").write_text("notes\n")
    with pytest.raises(uuvtrack.InputError, match="not a study's folder"):
        result.to_folder(mine)
    assert (mine / "runs.csv").read_text() == "my data\n"
    assert sorted(p.name for p in mine.iterdir()) == ["notes.txt", "runs.csv"]


def test_another_commands_folder_is_refused(result, tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    (run / ".uuvtrack-output").write_text("A uuvtrack run folder (docs/output-format.md).\n")
    (run / "metrics.json").write_text("{}\n")
    with pytest.raises(uuvtrack.InputError, match="not a study's folder"):
        result.to_folder(run)
    assert sorted(p.name for p in run.iterdir()) == [".uuvtrack-output", "metrics.json"]


def test_an_earlier_study_is_replaced_as_a_whole(result, tmp_path):
    out = result.to_folder(tmp_path / "s")
    assert (out / "runs.csv").read_bytes() == (result.folder / "runs.csv").read_bytes()
    (out / "stale.txt").write_text("from the earlier study\n")
    result.to_folder(out)
    assert not (out / "stale.txt").exists()
    assert (out / "summary.json").read_bytes() == (result.folder / "summary.json").read_bytes()
    assert [p.name for p in tmp_path.iterdir()] == ["s"]  # no staging folder left


def test_tune_refuses_non_finite_penalty_weights():
    scenario = ROOT / "scenarios" / "paper" / "condition1.yaml"
    # The bindings refuse negative weights themselves (ValueError); inf passed them and gave a
    # divergence score where nothing diverged.
    with pytest.raises(uuvtrack.InputError, match="chattering=inf"):
        uuvtrack.tune(scenario, "bsmc", chattering=float("inf"), budget=2)
    with pytest.raises((uuvtrack.InputError, ValueError)):
        uuvtrack.tune(scenario, "bsmc", effort=float("nan"), budget=2)
