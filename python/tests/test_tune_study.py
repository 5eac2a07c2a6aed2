"""`uuvtrack tune --study`: the held-out split and its scores recomputed with numpy from the
files it writes. The held-out runs are the study's runs N .. N+M-1, disjoint from the training
runs 0 .. N-1; each aggregate (mean, numpy's "linear" 90th percentile, max) of held-out.csv is
the score the report and the console give; the held-out default objectives are the ITAE sums
of `uuvtrack study`'s runs.csv rows of those indices."""
import csv
import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("UUVTRACK_CLI", str(ROOT / "build" / "uuvtrack"))
SCENARIO = ROOT / "scenarios" / "paper" / "condition1.yaml"
TRAIN, TEST = 3, 7


@pytest.fixture(scope="module")
def study_file(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("tune-study")
    study = tmp / "study.yaml"
    study.write_text(
        f"scenario: {SCENARIO}\ncontrollers: [bsmc, ntsmc]\nruns: 12\nseed: 4\nvary:\n"
        '  - {key: "disturbance.delta[0].cos.phi", uniform: [-pi, pi]}\n'
        "  - {key: vehicle.m, uniform: [0.7, 1.3], relative: true}\n")
    return study


def tune(study_file, aggregate, out):
    r = subprocess.run([CLI, "tune", "--study", str(study_file), "--controller", "ntsmc",
                        "--train", str(TRAIN), "--test", str(TEST), "--horizon", "1",
                        "--budget", "5", "--aggregate", aggregate, "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with open(out / "held-out.csv") as f:
        rows = list(csv.DictReader(f))
    return r, rows


@pytest.mark.parametrize("aggregate,numpy_of", [
    ("mean", np.mean), ("p90", lambda v: np.percentile(v, 90)), ("max", np.max)])
def test_the_held_out_score_is_the_aggregate_of_the_held_out_runs(study_file, tmp_path, aggregate,
                                                                  numpy_of):
    r, rows = tune(study_file, aggregate, tmp_path / aggregate)
    assert [int(row["run"]) for row in rows] == list(range(TRAIN, TRAIN + TEST))
    default = np.array([float(row["default_objective"]) for row in rows])
    tuned = np.array([float(row["tuned_objective"]) for row in rows])
    m = re.search(r"held-out draws, runs (\d+)-(\d+):\s+default (\S+) -> tuned (\S+)", r.stdout)
    assert m, r.stdout
    assert (int(m.group(1)), int(m.group(2))) == (TRAIN, TRAIN + TEST - 1)
    assert float(m.group(3)) == pytest.approx(numpy_of(default), rel=1e-5)
    assert float(m.group(4)) == pytest.approx(numpy_of(tuned), rel=1e-5)
    report = (tmp_path / aggregate / "report.md").read_text()
    assert f"**{aggregate} over the draws of ITAE**" in report
    assert f"| **held out** | {TRAIN}-{TRAIN + TEST - 1} | **{float(m.group(3)):.6g}** |" in report


def test_the_held_out_default_scores_are_the_studys_own_runs(study_file, tmp_path):
    _, rows = tune(study_file, "mean", tmp_path / "tune")
    r = subprocess.run([CLI, "study", str(study_file), "--out", str(tmp_path / "study"),
                        "--set", "simulation.horizon=1", "--no-plots", "--bootstrap", "200"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "study" / "runs.csv") as f:
        runs = {int(row["index"]): row for row in csv.DictReader(f) if row["controller"] == "ntsmc"}
    for row in rows:
        study_row = runs[int(row["run"])]
        itae = sum(float(study_row[f"ITAE_{d}"]) for d in ("x", "y", "z", "theta", "psi"))
        assert float(row["default_objective"]) == pytest.approx(itae, rel=1e-8)
    # The training runs are none of these.
    assert not {int(row["run"]) for row in rows} & set(range(TRAIN))
