"""The real plant's figures (uuvtrack.plant_figures) and report section, on a folder written by
the CLI from scenarios/bluerov2/helix-real-plant.yaml (shortened), and their absence on a folder
without a plant. Pure Python: no C++ extension is imported; the CLI must be built (or
UUVTRACK_CLI set), else the CLI-based tests are skipped."""
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from uuvtrack import output_folder, plant_figures, plots, report

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("UUVTRACK_CLI", str(ROOT / "build" / "uuvtrack"))
SCENARIO = ROOT / "scenarios" / "bluerov2" / "helix-real-plant.yaml"
# The real-plant helix has thrusters, a current and sensors, and no waves.
CALM_SEA_NAMES = [n for n in plant_figures.NAMES if n != "fig-wave-spectrum"]
needs_cli = pytest.mark.skipif(not os.access(CLI, os.X_OK),
                               reason=f"no CLI at {CLI} (set UUVTRACK_CLI)")


def test_available_follows_the_columns():
    base = ["t", "x", "y", "z", "psi"]
    assert plant_figures.available(base) == []
    assert plant_figures.available(base + ["f_t1", "f_t2"]) == ["fig-thruster-forces"]
    assert plant_figures.available(base + ["vc_n", "vc_e"]) == []  # all three needed
    assert plant_figures.available(base + ["vc_n", "vc_e", "vc_d"]) == ["fig-current"]
    assert plant_figures.available(base + ["x_m", "psi_m"]) == ["fig-measured-pose"]
    assert plant_figures.measured_columns(["psi_m", "x_m", "u_m"]) == ["x", "psi"]
    assert plant_figures.available(base + ["wave_elevation"]) == ["fig-wave-spectrum"]
    assert plant_figures.available(base + ["f_1", "vc_n", "vc_e", "vc_d", "z_m",
                                           "wave_elevation"]) == plant_figures.NAMES


def test_a_measured_angle_is_drawn_on_the_true_angles_branch():
    true = np.array([3.0, 3.2, 9.5, -7.0])
    measured = np.array([3.01, 3.19 - 2 * np.pi, 9.5 - 4 * np.pi + 0.02, -7.0 + 2 * np.pi])
    near = plant_figures._near(true, measured, angle=True)
    np.testing.assert_allclose(near, [3.01, 3.19, 9.52, -7.0], atol=1e-12)
    np.testing.assert_array_equal(plant_figures._near(true, measured, angle=False), measured)


@pytest.fixture(scope="module")
def plant_folder(tmp_path_factory) -> Path:
    """The helix-real-plant scenario over 4 s, run by the CLI (no figures)."""
    if not os.access(CLI, os.X_OK):
        pytest.skip(f"no CLI at {CLI} (set UUVTRACK_CLI)")
    work = tmp_path_factory.mktemp("plant")
    text = SCENARIO.read_text(encoding="utf-8")
    text = text.replace("horizon: 120 ", "horizon: 4 ").replace(
        "vehicle: ../../vehicles/", f"vehicle: {ROOT}/vehicles/")
    assert "horizon: 4 " in text
    scenario = work / "scenario.yaml"
    scenario.write_text(text, encoding="utf-8")
    out = work / "out"
    subprocess.run([CLI, "run", str(scenario), "--out", str(out), "--no-plots"], check=True,
                   capture_output=True, timeout=300)
    return out


@needs_cli
def test_the_plant_figures_are_drawn_when_the_columns_are_there(plant_folder):
    figures = plots.make_figures(plant_folder)
    assert list(figures)[-3:] == CALM_SEA_NAMES
    metrics = output_folder.load_metrics(plant_folder)
    runs = {r.name: r for r in output_folder.load_runs(plant_folder, metrics)}
    limits = [(t["f_min"], t["f_max"]) for t in metrics["scenario"]["plant"]["thrusters"]]

    forces = figures["fig-thruster-forces"]
    panels = [a for a in forces.axes if a.get_lines()]
    assert len(panels) == 8
    for i, axes in enumerate(panels):
        controllers = [l for l in axes.get_lines() if (l.get_gid() or "").startswith("controller:")]
        assert len(controllers) == 3
        for line in controllers:
            name = line.get_gid().split(":", 1)[1]
            np.testing.assert_array_equal(line.get_ydata(), runs[name].column(f"f_t{i + 1}"))
            assert line.get_drawstyle() == "steps-post"
        levels = sorted(l.get_ydata()[0] for l in axes.get_lines() if l.get_gid() == "limit")
        assert levels == sorted(limits[i])

    current = figures["fig-current"]
    by_gid = {l.get_gid(): l for a in current.axes for l in a.get_lines()}
    reference = max(runs.values(), key=lambda r: len(r.column("t")))
    for column in ("vc_n", "vc_e", "vc_d"):
        np.testing.assert_array_equal(by_gid[f"current:{column}"].get_ydata(),
                                      reference.column(column))
    speed = np.sqrt(sum(reference.column(c) ** 2 for c in ("vc_n", "vc_e", "vc_d")))
    np.testing.assert_allclose(by_gid["current:speed"].get_ydata(), speed)
    assert 0.1 < speed.mean() < 0.3  # the scenario's 0.2 m/s mean

    measured = figures["fig-measured-pose"]
    panels = [a for a in measured.axes if a.get_lines()]
    assert len(panels) == 6  # x y z phi theta psi
    start, end = plant_figures.zoom_window(plots.load_run(plant_folder))
    for axes in panels:
        gids = [l.get_gid() for l in axes.get_lines()]
        assert sorted(g.split(":")[0] for g in gids) == ["measured"] * 3 + ["true"] * 3
        assert axes.get_xlim() == (start, end)
        for line in axes.get_lines():
            t = np.asarray(line.get_xdata())
            assert t.min() >= start and t.max() <= end
    # The measurement differs from the truth (noise, hold, delay): not the same line twice.
    x_panel = panels[0]
    lines = {l.get_gid(): np.asarray(l.get_ydata()) for l in x_panel.get_lines()}
    assert not np.array_equal(lines["measured:fdo-ntsmc"], lines["true:fdo-ntsmc"])


@needs_cli
def test_the_catalog_and_the_report_show_them(plant_folder):
    plots.write_catalog(plant_folder, formats=("png",))
    catalog = json.loads((plant_folder / "figures.json").read_text())
    names = [f["name"] for f in catalog["figures"]]
    assert names[-3:] == CALM_SEA_NAMES
    assert all(f["paper_figure"] is None for f in catalog["figures"][-3:])
    html = report.run_report(plant_folder)
    assert 'id="plant"' in html
    for name in CALM_SEA_NAMES:
        assert f'id="{name}"' in html
    assert "thrust effort" in html


def test_no_plant_no_plant_figures(run_root):
    # The synthetic paper-style folder of conftest.py: none of the real plant's columns.
    for folder in output_folder.run_folders(run_root):
        metrics = output_folder.load_metrics(folder)
        assert plant_figures.folder_figures(folder, metrics) == []
        catalog = json.loads((folder / "figures.json").read_text())
        assert not set(plant_figures.NAMES) & {f["name"] for f in catalog["figures"]}
        assert report.plant_html(metrics) == ""
