"""What a run with an estimator or waves writes beside its CSV: NAME.measurements.csv (every
aiding measurement with its arrival time and the gate's decision, its counts those of
metrics.json), RunResult.measurements(), and the figure of the realised wave spectrum beside
the target one (its Welch estimate checked on a known sea). The CLI tests need the CLI built
(or UUVTRACK_CLI), the RunResult one the extension."""
import csv
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from uuvtrack import output_folder, plant_figures, plots

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("UUVTRACK_CLI", str(ROOT / "build" / "uuvtrack"))
HELIX_NAV = ROOT / "scenarios" / "bluerov2" / "helix-nav.yaml"
WAVES = ROOT / "scenarios" / "bluerov2" / "station-keeping-waves.yaml"
needs_cli = pytest.mark.skipif(not os.access(CLI, os.X_OK),
                               reason=f"no CLI at {CLI} (set UUVTRACK_CLI)")


def run_cli(scenario, out, *extra):
    subprocess.run([CLI, "run", str(scenario), "--out", str(out), "--no-plots", *extra],
                   check=True, capture_output=True, text=True)
    return json.loads((out / "metrics.json").read_text())


@pytest.fixture(scope="module")
def helix_nav(tmp_path_factory):
    out = tmp_path_factory.mktemp("nav") / "run"
    return out, run_cli(HELIX_NAV, out, "--controller", "fdo-ntsmc")


@needs_cli
def test_every_measurement_is_logged_with_its_arrival_time_and_decision(helix_nav):
    out, metrics = helix_nav
    entry = metrics["controllers"]["fdo-ntsmc"]
    assert entry["measurements_csv"] == "fdo-ntsmc.measurements.csv"
    m = output_folder.read_measurements(out / entry["measurements_csv"])
    assert len(m["t_arrival"]) > 0
    # Arrival order, never before validity; the USBL's 0.5 s latency shows.
    assert np.all(np.diff(m["t_arrival"]) >= 0)
    assert np.all(m["t_arrival"] >= m["t_valid"] - 1e-9)
    usbl = m["sensor"] == "usbl"
    np.testing.assert_allclose(m["t_arrival"][usbl] - m["t_valid"][usbl], 0.5, atol=1e-6)
    # The counts per sensor and decision are metrics.json's.
    for sensor, stats in entry["estimation"]["sensors"].items():
        mine = m["sensor"] == sensor
        assert mine.sum() == stats["received"], sensor
        assert (mine & (m["decision"] == "rejected")).sum() == stats["rejected"], sensor
        assert (mine & (m["decision"] == "too_late")).sum() == stats["too_late"], sensor
    # A DVL has three components, a depth sensor one; the gate rejected what the NIS says.
    assert np.isfinite(m["y"][m["sensor"] == "dvl"]).all()
    depth = m["sensor"] == "depth"
    assert np.isnan(m["y"][depth][:, 1:]).all() and np.isfinite(m["y"][depth][:, 0]).all()
    accepted = m["decision"] == "accepted"
    assert np.isfinite(m["nis"][accepted]).all()
    # Outliers (3 % of USBL fixes, 20 m) are what the gate rejects.
    assert (m["outlier"] & usbl).sum() >= 1
    assert (m["decision"][m["outlier"]] == "rejected").all()


@needs_cli
def test_a_run_without_an_estimator_writes_no_measurements(tmp_path):
    out = tmp_path / "run"
    metrics = run_cli(WAVES, out, "--controller", "ntsmc", "--set", "simulation.horizon=2")
    assert "measurements_csv" not in metrics["controllers"]["ntsmc"]
    assert not list(out.glob("*.measurements.csv"))


def test_a_malformed_measurements_file_is_named():
    with pytest.raises(output_folder.OutputFolderError, match="m.csv: expected the header"):
        output_folder.parse_measurements("t,x\n1,2\n", "m.csv")
    header = ",".join(output_folder.MEASUREMENT_COLUMNS)
    with pytest.raises(output_folder.OutputFolderError, match="row 1 has 3 values"):
        output_folder.parse_measurements(f"{header}\n1,2,dvl\n", "m.csv")


def test_the_realised_spectrum_of_a_known_sea_has_its_variance_and_peak():
    # Two components, 0.3 m at 1 rad/s and 0.1 m at 2.5 rad/s, 30 minutes at 20 Hz:
    # m0 = (0.3^2 + 0.1^2) / 2, the largest density at 1 rad/s.
    t = np.arange(0, 1800, 0.05)
    x = 0.3 * np.cos(1.0 * t + 0.4) + 0.1 * np.cos(2.5 * t + 1.1)
    omega, S = plant_figures.realised_spectrum(t, x)
    m0 = np.sum(0.5 * (S[1:] + S[:-1]) * np.diff(omega))
    assert m0 == pytest.approx((0.09 + 0.01) / 2, rel=0.02)
    assert omega[np.argmax(S)] == pytest.approx(1.0, abs=0.02)


@needs_cli
def test_the_wave_spectrum_figure_draws_the_realised_beside_the_target(tmp_path):
    out = tmp_path / "run"
    metrics = run_cli(WAVES, out, "--controller", "ntsmc", "--set", "simulation.horizon=60")
    target = metrics["scenario"]["plant"]["waves"]["target_spectrum"]
    assert len(target["omega"]) == len(target["S"]) == 101
    # The target's m0 over its band is Hs^2 / 16 (Hs 0.5 m) within 2 %.
    m0 = np.sum(0.5 * (np.array(target["S"][1:]) + target["S"][:-1]) * np.diff(target["omega"]))
    assert m0 == pytest.approx(0.5 ** 2 / 16, rel=0.02)
    assert "fig-wave-spectrum" in plant_figures.folder_figures(out, metrics)
    figure = plots.make_figures(out, names=["fig-wave-spectrum"])["fig-wave-spectrum"]
    gids = {line.get_gid() for line in figure.axes[0].get_lines()}
    assert {"realised", "target"} <= gids


@needs_cli
def test_run_result_measurements_are_the_files(helix_nav):
    from bindings_support import extension
    extension()
    import uuvtrack
    out, _ = helix_nav
    mine = uuvtrack.run(HELIX_NAV, ["fdo-ntsmc"])["fdo-ntsmc"].measurements()
    theirs = output_folder.read_measurements(out / "fdo-ntsmc.measurements.csv")
    assert set(mine) == set(theirs)
    for name in mine:
        np.testing.assert_array_equal(mine[name], theirs[name])


@needs_cli
def test_a_study_varies_sensor_and_wave_keys(tmp_path):
    # The shipped study's keys, on a short horizon: a calmer sea tracks better, and DVL
    # bottom-lock losses change the navigation (so each key reached the run).
    study = tmp_path / "nav-study.yaml"
    study.write_text(
        f"scenario: {ROOT / 'scenarios' / 'bluerov2' / 'station-keeping-nav-waves.yaml'}\n"
        "controllers: [pid]\nruns: 1\nseed: 1\nvary:\n"
        "  - {key: environment.waves.jonswap.Hs, values: [0.1, 1.0]}\n"
        "  - {key: sensors.dvl.dropout_rate, values: [0, 2]}\n")
    out = tmp_path / "out"
    subprocess.run([CLI, "study", str(study), "--out", str(out), "--set",
                    "simulation.horizon=20"], check=True, capture_output=True, text=True)
    with open(out / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    names = list(rows[0])
    hs = next(n for n in names if "Hs" in n)
    dropout = next(n for n in names if "dropout_rate" in n)
    rms_z = next(n for n in names if n.startswith("RMS_error") and n.endswith("z"))
    assert sorted({float(r[hs]) for r in rows}) == [0.1, 1.0]
    assert sorted({float(r[dropout]) for r in rows}) == [0.0, 2.0]
    at = {(float(r[hs]), float(r[dropout])): float(r[rms_z]) for r in rows}
    assert at[(1.0, 0.0)] > 1.5 * at[(0.1, 0.0)]  # the rougher sea
    assert at[(0.1, 2.0)] != at[(0.1, 0.0)]        # the DVL's losses reached the run


@needs_cli
def test_the_aiding_biases_chosen_are_states_and_reported(tmp_path):
    # helix-nav-biased.yaml estimates the DVL, depth and compass biases (20 error states);
    # the same file with aiding_biases=[] estimates none (15) and metrics.json has no
    # aiding_biases. 40 s: the DVL bias is then within 3 sigma and 1 cm/s of the truth.
    biased = ROOT / "scenarios" / "bluerov2" / "helix-nav-biased.yaml"
    short = ("--controller", "fdo-ntsmc", "--set", "simulation.horizon=40")
    states = run_cli(biased, tmp_path / "states", *short)["controllers"]["fdo-ntsmc"]
    e = states["estimation"]
    assert e["nees_dimension"] == 20
    assert set(e["aiding_biases"]) == {"dvl", "depth", "compass"}
    dvl = e["aiding_biases"]["dvl"]
    assert len(dvl["estimate"]) == 3
    error = np.abs(np.array(dvl["estimate"]) - np.array(dvl["truth"]))
    assert np.all(error < 3 * np.array(dvl["sigma"]))
    assert np.all(error < 0.01)
    none = run_cli(biased, tmp_path / "none", *short,
                   "--set", "estimator.eskf.aiding_biases=[]")["controllers"]["fdo-ntsmc"]
    assert none["estimation"]["nees_dimension"] == 15
    assert "aiding_biases" not in none["estimation"]
    assert none["estimation"]["mean_nees"] > e["mean_nees"]
