"""A torpedo AUV's figures (uuvtrack.path_figures) on a folder the CLI writes from
scenarios/remus100/survey.yaml shortened to 350 s (one waypoint switch), and their absence on
runs without the columns. Pure Python: the CLI must be built (or UUVTRACK_CLI set), else the
CLI-based tests are skipped."""
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from matplotlib.patches import Circle

from uuvtrack import output_folder, path_figures, plots

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("UUVTRACK_CLI", str(ROOT / "build" / "uuvtrack"))
SURVEY = ROOT / "scenarios" / "remus100" / "survey.yaml"
needs_cli = pytest.mark.skipif(not os.access(CLI, os.X_OK),
                               reason=f"no CLI at {CLI} (set UUVTRACK_CLI)")


def test_available_follows_the_columns():
    base = ["t", "x", "y", "z", "theta", "z_d", "theta_d", "delta_x", "delta_psi"]
    assert path_figures.available(base) == []
    auv = base + ["delta_r", "delta_s", "n", "delta_r_cmd", "delta_s_cmd", "n_cmd"]
    assert path_figures.available(auv) == ["fig-auv-depth", "fig-fins-rpm"]
    assert path_figures.available(auv + ["cross_track", "vertical_track", "leg"]) == \
        path_figures.NAMES
    # The disturbance's delta_x has no command: not an actuator.
    assert path_figures.actuator_columns(auv) == ["delta_r", "delta_s", "n"]


@pytest.fixture(scope="module")
def survey_folder(tmp_path_factory) -> Path:
    """The survey over 350 s, run by the CLI (no figures)."""
    if not os.access(CLI, os.X_OK):
        pytest.skip(f"no CLI at {CLI} (set UUVTRACK_CLI)")
    out = tmp_path_factory.mktemp("survey") / "out"
    subprocess.run([CLI, "run", str(SURVEY), "--out", str(out), "--no-plots",
                    "--set", "simulation.horizon=350"],
                   check=True, capture_output=True, timeout=300, cwd=ROOT)
    return out


def _lines(axes, prefix):
    return [l for l in axes.get_lines() if (l.get_gid() or "").startswith(prefix)]


@needs_cli
def test_metrics_json_names_the_path_and_the_actuators_limits(survey_folder):
    scenario = output_folder.load_metrics(survey_folder)["scenario"]
    reference = scenario["reference"]
    assert reference["kind"] == "path"
    assert reference["waypoints"][:2] == [[0, 0, 20], [500, 0, 20]]
    assert reference["acceptance_radius_m"] == 30
    assert reference["guidance"] == {"kind": "alos", "lookahead_m": 20, "gain": 0.001}
    actuators = scenario["vehicle"]["actuators"]
    assert [a["column"] for a in actuators] == ["delta_r", "delta_s", "n"]
    assert actuators[0]["max"] == pytest.approx(np.radians(15))
    assert actuators[2]["max"] == 1525


@needs_cli
def test_the_path_figures_draw_the_runs_data(survey_folder):
    figures = plots.make_figures(survey_folder)
    assert list(figures)[-4:] == path_figures.NAMES
    metrics = output_folder.load_metrics(survey_folder)
    run = output_folder.load_runs(survey_folder, metrics)[0]
    waypoints = np.array(metrics["scenario"]["reference"]["waypoints"])

    top = figures["fig-path-top-view"].axes[0]
    track, = _lines(top, "track:")
    np.testing.assert_array_equal(track.get_xdata(), run.column("y"))
    np.testing.assert_array_equal(track.get_ydata(), run.column("x"))
    legs, = _lines(top, "legs")
    np.testing.assert_array_equal(legs.get_xdata(), waypoints[:, 1])
    np.testing.assert_array_equal(legs.get_ydata(), waypoints[:, 0])
    circles = [p for p in top.patches if isinstance(p, Circle)]
    assert len(circles) == len(waypoints) - 1
    assert {c.get_radius() for c in circles} == {30.0}
    np.testing.assert_array_equal([c.center for c in circles], waypoints[1:, [1, 0]])
    # The frame holds the path and its circles.
    assert top.get_xlim()[0] <= -30 and top.get_xlim()[1] >= 230
    assert top.get_ylim()[0] <= -30 and top.get_ylim()[1] >= 530

    errors = figures["fig-path-errors"].axes
    for axes, column in zip(errors, ("cross_track", "vertical_track")):
        line, = _lines(axes, "controller:")
        np.testing.assert_array_equal(line.get_ydata(), run.column(column))
    switches = [l.get_xdata()[0] for l in _lines(errors[0], "leg-switch")]
    assert len(switches) == 1 and 250 < switches[0] < 350  # onto the first crossing

    depth = figures["fig-auv-depth"].axes
    np.testing.assert_array_equal(_lines(depth[0], "controller:")[0].get_ydata(), run.column("z"))
    np.testing.assert_array_equal(_lines(depth[0], "desired")[0].get_ydata(), run.column("z_d"))
    assert depth[0].yaxis_inverted()

    fins = figures["fig-fins-rpm"].axes
    assert len(fins) == 3
    for axes, column in zip(fins, ("delta_r", "delta_s", "n")):
        scale = 1.0 if column == "n" else 180 / np.pi
        state, = _lines(axes, "controller:")
        command, = _lines(axes, "command:")
        np.testing.assert_allclose(state.get_ydata(), run.column(column) * scale, rtol=1e-12)
        np.testing.assert_allclose(command.get_ydata(), run.column(f"{column}_cmd") * scale,
                                   rtol=1e-12)
        limits = sorted(l.get_ydata()[0] for l in _lines(axes, "limit"))
        assert limits == ([1525.0] if column == "n" else pytest.approx([-15.0, 15.0]))


@needs_cli
def test_the_path_figures_are_saved_and_listed(survey_folder):
    plots.render(survey_folder, ("png",), jobs=1)
    catalog = json.loads((survey_folder / "figures.json").read_text(encoding="utf-8"))
    listed = [entry["name"] for entry in catalog["figures"]]
    assert listed[-4:] == path_figures.NAMES
    for name in path_figures.NAMES:
        assert (survey_folder / f"{name}.png").stat().st_size > 10_000


def test_a_run_without_the_columns_gets_none_of_them():
    # The paper's and BlueROV2's CSVs have delta_<dof> (the disturbance) and no commands.
    columns = ["t", "x", "y", "z", "psi", "x_d", "z_d", "delta_x", "delta_z", "tau_cmd_x",
               "f_t1", "vc_n", "vc_e", "vc_d"]
    assert plots._column_figures(columns) == ["fig-thruster-forces", "fig-current"]
