"""A new user's first hour with the CLI: baselines added from the command line
(`--controller TYPE`, `NAME=TYPE`, `all`, `--set controllers.NAME={...}`), a geometric
reference's true start in metrics.json and report.html, the error norms, and
`uuvtrack plot` redrawing a run's figures (PDF, other labels) without simulating."""
import json
import math
import subprocess

import pytest

from bindings_support import REPO, cli

HELIX = REPO / "scenarios" / "bluerov2" / "helix.yaml"
SHORT = ["--set", "simulation.horizon=2", "--set", "simulation.settling_time=1"]


def run(*args, check=True):
    done = subprocess.run([str(cli()), *map(str, args)], capture_output=True, text=True,
                          timeout=600, check=False)
    if check:
        assert done.returncode == 0, done.stderr
    return done


def metrics(folder):
    return json.loads((folder / "metrics.json").read_text())


def test_a_type_the_scenario_lacks_is_added_at_its_defaults(tmp_path):
    out = tmp_path / "out"
    run("run", HELIX, "--out", out, "--no-plots", "--controller", "pid", *SHORT)
    m = metrics(out)
    assert list(m["controllers"]) == ["fdo-ntsmc", "ntsmc", "bsmc", "pid"]
    pid = m["scenario"]["controllers"]["pid"]
    assert pid["type"] == "pid" and pid["display_name"] == "PID"
    assert pid["gains_are_defaults"] is True and pid["defaults_by"] == "uuvtrack"
    assert pid["gains"]["pid"]["kp"] == [3.0] * 6  # the documented default, on the six DOF
    fdo = m["scenario"]["controllers"]["fdo-ntsmc"]
    assert fdo["display_name"] == "FDO-NTSMC" and fdo["defaults_by"] == "paper"
    assert fdo["gains_are_defaults"] is False  # the helix's own gains
    assert (out / "pid.csv").is_file()


def test_selected_and_named_controllers(tmp_path):
    out = tmp_path / "out"
    run("run", HELIX, "--out", out, "--no-plots", "--controller", "fdo-ntsmc",
        "--controller", "slow=pid", *SHORT)
    m = metrics(out)
    assert list(m["controllers"]) == ["fdo-ntsmc", "slow"]
    assert m["scenario"]["controllers"]["slow"]["type"] == "pid"


def test_all_runs_every_registered_type(tmp_path):
    out = tmp_path / "out"
    run("run", HELIX, "--out", out, "--no-plots", "--controller", "all", *SHORT)
    types = [e["type"] for e in metrics(out)["scenario"]["controllers"].values()]
    assert types == ["fdo-ntsmc", "ntsmc", "bsmc", "pid", "computed-torque", "ismc",
                     "super-twisting", "adrc"]
    assert len(metrics(out)["controllers"]) == 8


def test_set_creates_a_controller_entry(tmp_path):
    out = tmp_path / "out"
    run("run", HELIX, "--out", out, "--no-plots", "--set", "controllers.ismc={}",
        "--set", "controllers.pd={type: computed-torque, computed-torque: {kp: 2}}", *SHORT)
    entries = metrics(out)["scenario"]["controllers"]
    assert entries["ismc"]["type"] == "ismc" and entries["ismc"]["gains_are_defaults"]
    assert entries["pd"]["gains"]["computed-torque"]["kp"] == [2.0] * 6


def test_an_unknown_controller_names_the_types(tmp_path):
    done = run("run", HELIX, "--out", tmp_path / "out", "--controller", "pdi", check=False)
    assert done.returncode == 2
    assert "--controller 'pdi'" in done.stderr and "computed-torque" in done.stderr
    again = run("run", HELIX, "--out", tmp_path / "out", "--controller", "bsmc=pid",
                check=False)
    assert again.returncode == 2 and "already has a controller named 'bsmc'" in again.stderr


def test_a_geometric_reference_reports_its_own_start(tmp_path):
    out = tmp_path / "out"
    run("run", HELIX, "--out", out, "--controller", "fdo-ntsmc", *SHORT)
    scenario = metrics(out)["scenario"]
    assert scenario["eta_d0"] == pytest.approx([2, 0, 5, 0, 0, math.pi / 2], abs=1e-12)
    assert scenario["tau_d"] is None
    html = (out / "report.html").read_text()
    assert "the reference&#x27;s start" in html or "the reference's start" in html
    assert "1.571" in html  # pi/2, the helix's start heading
    assert "τ_d(t)" not in html  # tau_d belongs to the Eq. 11 reference only


def test_the_error_norms_are_reported(tmp_path):
    out = tmp_path / "out"
    done = run("run", HELIX, "--out", out, "--no-plots", "--controller", "fdo-ntsmc", *SHORT)
    entry = metrics(out)["controllers"]["fdo-ntsmc"]
    iae = entry["IAE"]
    # A norm lies between the largest component and the sum of the components.
    assert max(iae[:3]) <= entry["IAE_position_norm"] <= sum(iae[:3])
    assert max(iae[3:]) <= entry["IAE_attitude_norm"] <= sum(iae[3:])
    assert "IAE |p-p_d|" in done.stdout
    assert "## Error norms" in (out / "metrics.md").read_text()


def test_plot_redraws_a_run_with_pdf_and_other_labels(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "out"
    run("run", HELIX, "--out", out, "--no-plots", "--controller", "pid", *SHORT)
    before = (out / "pid.csv").read_bytes()
    done = run("plot", out, "--formats", "pdf,svg", "--labels", "fdo-ntsmc=FDO-NTSMC (ours)")
    assert (out / "pid.csv").read_bytes() == before  # nothing simulated again
    pdfs = sorted(p.name for p in out.glob("fig-*.pdf"))
    assert "fig-top-view.pdf" in pdfs and "fig-trajectory-3d.pdf" in pdfs
    assert all((out / name).read_bytes().startswith(b"%PDF") for name in pdfs)
    assert f"figures: {len(pdfs)} in 1 folder" in done.stdout
    legend = (out / "fig-pose-errors.svg").read_text()
    assert "FDO-NTSMC (ours)" in legend and "PID" in legend and "bluerov2-helix" not in legend
    assert 'fig-pose.pdf">PDF</a>' in (out / "report.html").read_text()


def test_plot_refuses_what_is_not_an_output_folder(tmp_path):
    done = run("plot", tmp_path, check=False)
    assert done.returncode == 2 and "not an output folder" in done.stderr
    out = tmp_path / "out"
    run("run", HELIX, "--out", out, "--no-plots", "--controller", "fdo-ntsmc", *SHORT)
    bad = run("plot", out, "--labels", "nope=X", check=False)
    assert bad.returncode != 0 and "no controller 'nope'" in bad.stderr


def test_validate_reads_scenario_study_and_vehicle_files_and_says_which():
    study = REPO / "studies" / "paper-robustness.yaml"
    vehicle = REPO / "vehicles" / "bluerov2-heavy.yaml"
    done = run("validate", HELIX, study, vehicle)
    lines = done.stdout.splitlines()
    assert lines[0].startswith(f"{HELIX}: ok (scenario file:"), lines
    assert lines[1].startswith(f"{study}: ok (study file: scenario "), lines
    assert lines[2].startswith(f"{vehicle}: ok (vehicle file: 'bluerov2-heavy'"), lines
