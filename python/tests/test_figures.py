"""The matplotlib Figures: a panel per DOF of the run's DOF set, one line per controller
(plus desired), units, legend, the same look for a controller everywhere; in the paper's five
DOF and in six."""
import json

import numpy as np
import pytest

import synthetic_output
from uuvtrack import output_folder, paper_figures, plots

TRANSLATIONAL_AND_ROTATIONAL_UNITS = {  # the unit of each figure's panels: x y z / angles
    "fig-pose": ("m", "rad"),
    "fig-pose-errors": ("m", "rad"),
    "fig-control-inputs": ("N", "N m"),
    "fig-velocities": ("m/s", "rad/s"),
    "fig-velocity-errors": ("m/s", "rad/s"),
    "fig-disturbance-observer": ("m/s²", "rad/s²"),
}
WITH_DESIRED = {"fig-pose", "fig-velocities"}


@pytest.fixture(scope="module")
def six_dof_folder(tmp_path_factory):
    """A synthetic 6-DOF run folder (x y z phi theta psi), not rendered."""
    folder = tmp_path_factory.mktemp("six") / "run6"
    synthetic_output.write_run_folder(folder, "run6", horizon=20.0, decimation=50,
                                      dofs=synthetic_output.SIX_DOF)
    return folder


@pytest.fixture(scope="module")
def drawn(run_folders, six_dof_folder) -> list:
    """[(metrics, {name: Figure})] for every run folder and the 6-DOF one."""
    return [(output_folder.load_metrics(f), plots.make_figures(f))
            for f in list(run_folders) + [six_dof_folder]]


def expected_units(name: str, dofs: list) -> list:
    translational, rotational = TRANSLATIONAL_AND_ROTATIONAL_UNITS[name]
    return [rotational if d in ("phi", "theta", "psi") else translational for d in dofs]


def gids(axes, prefix: str) -> list:
    """gid of every line of ``axes`` whose gid starts with ``prefix``."""
    return [line.get_gid() for line in axes.get_lines()
            if (line.get_gid() or "").startswith(prefix)]


def dash_pattern(line) -> tuple:
    """The line's dash pattern as drawn (get_linestyle() says only "--" for any dashes)."""
    offset, dashes = line._unscaled_dash_pattern
    return (offset, None if dashes is None else tuple(dashes))


def controllers_with_observer(metrics, folder) -> set:
    """Controllers whose CSV has a finite z1 somewhere."""
    runs = output_folder.load_runs(folder, metrics)
    return {r.name for r in runs if any(np.isfinite(r.column(f"z1_{d}")).any()
                                        for d in output_folder.dof_names(metrics))}


def test_every_paper_figure_is_drawn(drawn):
    for _, figures in drawn:
        # The paper's, then the top view (every run here moves in x and y).
        assert list(figures) == [spec.name for spec in paper_figures.FIGURES] + ["fig-top-view"]


@pytest.mark.parametrize("name", sorted(TRANSLATIONAL_AND_ROTATIONAL_UNITS))
def test_a_panel_per_dof_with_units_and_a_line_per_controller(drawn, name):
    for metrics, figures in drawn:
        figure = figures[name]
        dofs = output_folder.dof_names(metrics)
        controllers = sorted(f"controller:{c}" for c in metrics["controllers"])
        assert len(figure.axes) == len(dofs)
        for axes, unit in zip(figure.axes, expected_units(name, dofs)):
            assert axes.get_xlabel() == "t (s)"
            assert axes.get_ylabel().endswith(f"({unit})"), axes.get_ylabel()
            if name == "fig-disturbance-observer":
                continue  # only controllers with an FDO; see the test below
            assert sorted(gids(axes, "controller:")) == controllers
            assert len(gids(axes, "desired")) == (1 if name in WITH_DESIRED else 0)


def test_six_dof_panels_follow_the_dof_order(drawn):
    metrics, figures = drawn[-1]
    assert metrics["dofs"] == ["x", "y", "z", "phi", "theta", "psi"]
    labels = [axes.get_ylabel() for axes in figures["fig-pose"].axes]
    assert labels == ["$x$ (m)", "$y$ (m)", "$z$ (m)", r"$\phi$ (rad)", r"$\theta$ (rad)",
                      r"$\psi$ (rad)"]
    labels = [axes.get_ylabel() for axes in figures["fig-velocities"].axes]
    assert labels == ["$u$ (m/s)", "$v$ (m/s)", "$w$ (m/s)", "$p$ (rad/s)", "$q$ (rad/s)",
                      "$r$ (rad/s)"]
    # the legend sits below the six panels, clear of them
    figure = figures["fig-pose"]
    legend = figure.legends[0].get_window_extent(figure.canvas.get_renderer())
    lowest = min(axes.get_position().y0 for axes in figure.axes) * figure.bbox.height
    assert legend.y1 < lowest


def test_a_run_without_dofs_in_metrics_json_is_the_papers(tmp_path):
    folder = tmp_path / "old"
    synthetic_output.write_run_folder(folder, "old", horizon=5.0, decimation=100)
    path = folder / output_folder.METRICS_FILE
    metrics = json.loads(path.read_text())
    del metrics["dofs"]
    path.write_text(json.dumps(metrics))
    assert len(plots.make_figures(folder, ["fig-pose"])["fig-pose"].axes) == 5
    metrics["dofs"] = ["x", "roll"]
    path.write_text(json.dumps(metrics))
    with pytest.raises(output_folder.OutputFolderError, match="'dofs'"):
        plots.make_figures(folder, ["fig-pose"])


def test_disturbance_figure_shows_truth_and_each_fdo_estimate(drawn, run_folders, six_dof_folder):
    for (metrics, figures), folder in zip(drawn, list(run_folders) + [six_dof_folder]):
        observers = sorted(f"controller:{c}" for c in controllers_with_observer(metrics, folder))
        windows = len(metrics["scenario"].get("step_disturbances") or [])
        for axes in figures["fig-disturbance-observer"].axes:
            assert len(gids(axes, "delta")) == 1
            assert sorted(gids(axes, "controller:")) == observers
            shaded = [p for p in axes.patches if p.get_label() == "step disturbance"]
            assert len(shaded) == windows


def test_synthetic_disturbance_figure_leaves_out_controllers_without_fdo(drawn, run_folders):
    metrics, figures = drawn[0]
    if "fdo-ntsmc" not in metrics["controllers"]:
        pytest.skip("no fdo-ntsmc in this folder")
    observers = controllers_with_observer(metrics, run_folders[0])
    assert "fdo-ntsmc" in observers and observers != set(metrics["controllers"])
    lines = gids(figures["fig-disturbance-observer"].axes[0], "controller:")
    assert "controller:fdo-ntsmc" in lines and len(lines) == len(observers)


def test_control_inputs_show_limits_when_set(drawn):
    for metrics, figures in drawn:
        limits = metrics["scenario"].get("tau_limits")
        for i, axes in enumerate(figures["fig-control-inputs"].axes):
            lines = [line for line in axes.get_lines() if line.get_gid() == "limit"]
            expected = [] if limits is None else [limits[i], -limits[i]]
            assert sorted(line.get_ydata()[0] for line in lines) == sorted(expected)
            assert all(line.get_linestyle() == "--" for line in lines)


def test_trajectory_3d_depth_downwards_with_start_points(drawn):
    for metrics, figures in drawn:
        figure = figures["fig-trajectory-3d"]
        assert len(figure.axes) == 1
        axes = figure.axes[0]
        assert axes.name == "3d"
        low, high = axes.get_zlim()
        assert low > high, "z axis must be inverted (depth grows downwards)"
        assert sorted(gids(axes, "controller:")) == sorted(
            f"controller:{c}" for c in metrics["controllers"])
        assert gids(axes, "desired") == ["desired"]
        assert len(gids(axes, "start:")) == len(metrics["controllers"]) + 1
        assert "(m)" in axes.get_xlabel() and "(m)" in axes.get_zlabel()


def test_one_legend_per_figure_naming_every_controller(drawn):
    for metrics, figures in drawn:
        for figure in figures.values():
            assert len(figure.legends) == 1
            assert all(axes.get_legend() is None for axes in figure.axes)
        texts = [t.get_text() for t in figures["fig-pose"].legends[0].get_texts()]
        for name in metrics["controllers"]:
            assert any(plots.style.styles_for([name])[name].label in t for t in texts)
        assert "desired" in texts


def test_diverged_controller_is_labelled_as_such(drawn):
    for metrics, figures in drawn:
        texts = [t.get_text() for t in figures["fig-pose-errors"].legends[0].get_texts()]
        for name, entry in metrics["controllers"].items():
            label = plots.style.styles_for([name])[name].label
            [text] = [t for t in texts if t.startswith(label + " ") or t == label]
            assert ("diverged" in text) == (entry["status"] == "diverged")


def test_controller_keeps_its_colour_and_line_style_everywhere(drawn):
    for _, figures in drawn:
        looks = {}
        for figure in figures.values():
            for axes in figure.axes:
                for line in axes.get_lines():
                    gid = line.get_gid() or ""
                    if gid.startswith("controller:") or gid == "desired":
                        look = (line.get_color(), dash_pattern(line))
                        assert looks.setdefault(gid, look) == look, gid
        styles = [look[1] for look in looks.values()]
        assert len(set(styles)) == len(styles), "line styles must differ (black and white)"


def test_saved_figures_are_byte_identical_for_the_same_data(run_folders, tmp_path):
    figure = {"fig-pose": plots.make_figures(run_folders[0], ["fig-pose"])["fig-pose"]}
    first, second = tmp_path / "a", tmp_path / "b"
    first.mkdir()
    second.mkdir()
    plots.save_figures(figure, first)
    again = {"fig-pose": plots.make_figures(run_folders[0], ["fig-pose"])["fig-pose"]}
    plots.save_figures(again, second)
    for fmt in plots.DEFAULT_FORMATS:
        assert (first / f"fig-pose.{fmt}").read_bytes() == (second / f"fig-pose.{fmt}").read_bytes()


def test_known_controllers_have_fixed_looks_and_unknown_ones_new_looks():
    styles = plots.style.styles_for(["bsmc", "mine", "fdo-ntsmc", "other"])
    assert styles["bsmc"] == plots.style.KNOWN["bsmc"]
    assert styles["fdo-ntsmc"] == plots.style.KNOWN["fdo-ntsmc"]
    colors = {s.color for s in styles.values()} | {plots.style.KNOWN["desired"].color}
    assert len(colors) == 5


def test_parse_formats_rejects_unknown_formats():
    assert plots.parse_formats("svg, PNG") == ("svg", "png")
    with pytest.raises(ValueError, match="jpg"):
        plots.parse_formats("png,jpg")



def test_disturbance_figure_draws_the_observers_truth_where_the_csv_has_it(tmp_path):
    # A run whose fdo-ntsmc CSV has delta_true_* (a current, waves or a model other than the
    # plant): the truth line is delta_true, not the scenario's delta.
    folder = tmp_path / "truth"
    metrics = synthetic_output.write_run_folder(folder, "truth", horizon=10.0, decimation=50)
    csv = folder / metrics["controllers"]["fdo-ntsmc"]["csv"]
    lines = csv.read_text().splitlines()
    comments = [line for line in lines if line.startswith("#")]
    header, *rows = [line for line in lines if not line.startswith("#")]
    names = header.split(",")
    dofs = output_folder.dof_names(metrics)
    table = np.array([[float(v) for v in row.split(",")] for row in rows])
    truth = np.column_stack([0.5 + 2 * table[:, names.index(f"delta_{d}")] for d in dofs])
    names += [f"delta_true_{d}" for d in dofs]
    table = np.hstack([table, truth])
    csv.write_text("\n".join(comments + [",".join(names)] +
                             [",".join(repr(v) for v in row) for row in table]) + "\n")
    figure = plots.make_figures(folder, ["fig-disturbance-observer"])["fig-disturbance-observer"]
    for i, axes in enumerate(figure.axes[:len(dofs)]):
        (line,) = [l for l in axes.get_lines() if l.get_gid() == "delta"]
        np.testing.assert_array_equal(line.get_ydata(), truth[:, i])
        assert "true" in line.get_label()
