"""A study folder's figures and report: one box and one ECDF per controller and DOF, one
sensitivity panel per varied key, the report with the summary's numbers; `uuvtrack study`
draws them unless --no-plots. The folder is made by the C++ CLI (4 runs of 1 s)."""
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from uuvtrack import render, study_figures

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("UUVTRACK_CLI", str(ROOT / "build" / "uuvtrack"))

pytestmark = pytest.mark.skipif(not os.access(CLI, os.X_OK),
                                reason=f"no CLI at {CLI} (set UUVTRACK_CLI)")


def run_study(out: Path, *more):
    return subprocess.run([CLI, "study", str(ROOT / "studies/paper-robustness.yaml"), "--out",
                           str(out), "--runs", "4", "--set", "simulation.horizon=1",
                           "--bootstrap", "200", *more],
                          capture_output=True, text=True, timeout=300, check=False,
                          env=dict(os.environ, UUVTRACK_PYTHON="/usr/bin/python3"))


@pytest.fixture(scope="module")
def study_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("study") / "robust"
    done = run_study(out, "--no-plots")
    assert done.returncode == 0, done.stderr
    assert not (out / "report.html").exists()  # --no-plots
    return out


def test_figures_show_every_controller_dof_and_key(study_dir):
    runs = study_figures.StudyRuns(study_dir)
    assert runs.controllers == ["fdo-ntsmc", "ntsmc", "bsmc"]
    assert runs.dofs == ["x", "y", "z", "theta", "psi"]
    assert len(runs.keys) == 23
    figures = study_figures.make_figures(study_dir)
    assert set(figures) == set(study_figures.FIGURES)
    box = figures["fig-study-box-ITAE"]
    assert len(box.axes) == 5
    for ax in box.axes:
        gids = [p.get_gid() for p in ax.patches]
        assert gids == ["box-fdo-ntsmc", "box-ntsmc", "box-bsmc"]
    ecdf = figures["fig-study-ecdf-ITAE"]
    for ax, dof in zip(ecdf.axes, runs.dofs):
        lines = {line.get_gid(): line for line in ax.get_lines()}
        assert set(lines) == {"ecdf-fdo-ntsmc", "ecdf-ntsmc", "ecdf-bsmc"}
        # An ECDF ends at 1 and its steps are the sorted values of the column.
        x, y = lines["ecdf-ntsmc"].get_data()
        expected = np.sort(runs.number(f"ITAE_{dof}")[runs.mask("ntsmc")])
        np.testing.assert_array_equal(x, expected)
        assert y[-1] == 1.0
    sensitivity = figures["fig-study-sensitivity"]
    assert [ax.get_title() for ax in sensitivity.axes] == runs.keys
    points = sensitivity.axes[5].collections[0].get_offsets()  # vehicle.m, fdo-ntsmc
    np.testing.assert_array_equal(np.asarray(points)[:, 0],
                                  runs.number("vehicle.m")[runs.mask("fdo-ntsmc")])


def test_report_holds_the_figures_and_summary(study_dir):
    # uuvtrack.render (what the CLI calls) hands a study folder to study_figures.
    folders, reports = render.render(study_dir, formats=("png",))
    assert folders == []
    assert reports == [study_dir / "report.html"]
    html = (study_dir / "report.html").read_text()
    summary = json.loads((study_dir / "summary.json").read_text())
    assert html.count("data:image/png;base64,") == len(study_figures.FIGURES)
    assert "fdo-ntsmc vs ntsmc" in html
    mean = summary["grid_points"][0]["controllers"]["bsmc"]["metrics"]["ITAE"]["psi"]["mean"]
    assert f"{mean:.4g}" in html
    # the controllers keep the base model while the plant varies: no "no model mismatch" banner
    assert "no model mismatch" not in html
    assert json.loads((study_dir / "study.json").read_text())["controller_model_applied"]
    for name in study_figures.FIGURES:
        assert (study_dir / f"{name}.png").stat().st_size > 1000


def test_cli_draws_unless_no_plots(tmp_path):
    done = run_study(tmp_path / "drawn")
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "drawn" / "report.html").is_file()
    assert (tmp_path / "drawn" / "fig-study-ecdf-ITAE.svg").is_file()


def test_paired_figure_shows_each_pairs_differences_and_divergences(study_dir):
    """fig-study-paired: per pair a row of two panels; the markers are summary.json's median
    differences (finished runs) in % of B's median, the error bars their CIs, the bars the
    divergence counts."""
    summary = json.loads((study_dir / "summary.json").read_text())
    group = summary["grid_points"][0]
    figure = study_figures.make_figures(study_dir)["fig-study-paired"]
    pairs = [(p["a"], p["b"]) for p in group["divergence_pairs"]]
    assert pairs == [("fdo-ntsmc", "ntsmc"), ("fdo-ntsmc", "bsmc"), ("ntsmc", "bsmc")]
    assert len(figure.axes) == 2 * len(pairs)
    for k, (a, b) in enumerate(pairs):
        left, right = figure.axes[2 * k], figure.axes[2 * k + 1]
        labels = [t.get_text() for t in left.get_yticklabels()]
        assert labels[:2] == ["IAE_sum position", "IAE_sum attitude"]
        assert labels[2:] == [f"IAE {d}" for d in ("x", "y", "z", "theta", "psi")]
        comparisons = {(c["metric"], c["dof"]): c for c in group["comparisons"]
                       if (c["a"], c["b"]) == (a, b)}
        expected, lows, highs = [], [], []
        for label in labels:
            metric, dof = label.split()
            done = comparisons[(metric, dof)]["finished_runs"]
            base = group["controllers"][b]["metrics"][metric][dof]["median"]
            expected.append(100 * done["median_difference"] / base)
            lows.append(100 * done["median_difference_ci95"][0] / base)
            highs.append(100 * done["median_difference_ci95"][1] / base)
        medians = next(line for line in left.get_lines()
                       if line.get_gid() == f"paired-median-{a}-{b}")
        np.testing.assert_allclose(medians.get_xdata(), expected, rtol=1e-12)
        # The error bars' segments span each CI.
        bars = next(c for c in left.collections if c.get_gid() == f"paired-ci-{a}-{b}")
        spans = np.array([[seg[0][0], seg[1][0]] for seg in bars.get_segments()])
        np.testing.assert_allclose(spans[:, 0], lows, rtol=1e-9)
        np.testing.assert_allclose(spans[:, 1], highs, rtol=1e-9)
        pair = next(p for p in group["divergence_pairs"] if (p["a"], p["b"]) == (a, b))
        heights = [patch.get_height() for patch in right.patches]
        assert heights == [pair["a_only_diverged"], pair["b_only_diverged"],
                           pair["both_diverged"]]


def test_paired_figure_in_every_format_asked_and_none_for_one_controller(tmp_path):
    out = tmp_path / "one"
    done = run_study(out, "--controller", "ntsmc", "--formats", "png,pdf")
    assert done.returncode == 0, done.stderr
    assert (out / "fig-study-box-ITAE.pdf").is_file()
    assert not list(out.glob("fig-study-paired.*"))  # no pair
    two = tmp_path / "two"
    done = run_study(two, "--controller", "ntsmc", "--controller", "bsmc", "--formats", "png,pdf")
    assert done.returncode == 0, done.stderr
    assert (two / "fig-study-paired.pdf").is_file() and (two / "fig-study-paired.png").is_file()
    assert not (two / "fig-study-paired.svg").exists()  # --formats respected
