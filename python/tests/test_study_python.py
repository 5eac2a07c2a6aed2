"""uuvtrack.study(): the per-run table, the summary, to_folder(); the same rows as the CLI
and whatever the jobs; bad input is InputError; Ctrl-C stops it with KeyboardInterrupt."""
import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

uuvtrack = pytest.importorskip("uuvtrack")
try:
    uuvtrack.study  # needs the C++ extension
except ImportError as missing:  # pragma: no cover - depends on the build
    pytest.skip(f"no extension: {missing}", allow_module_level=True)

ROOT = Path(__file__).resolve().parents[2]
STUDY = ROOT / "studies" / "paper-robustness.yaml"
CLI = os.environ.get("UUVTRACK_CLI", str(ROOT / "build" / "uuvtrack"))
SHORT = ["simulation.horizon=0.5"]


@pytest.fixture(scope="module")
def small():
    return uuvtrack.study(STUDY, runs=4, set=SHORT, bootstrap=200)


def test_table_and_summary(small):
    table = small.table
    assert len(table) == 12  # 4 runs x 3 controllers
    assert table.dtype["index"] == np.int64
    assert table.dtype["ITAE_theta"] == np.float64
    assert set(table["controller"]) == {"fdo-ntsmc", "ntsmc", "bsmc"}
    assert (table["status"] == "ok").all()
    # Sorted by run index, then controller name.
    assert list(table["index"]) == [0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3]
    # Relative variation: within +-20 % of the base mass, the same for every controller.
    m = table["vehicle.m"]
    assert ((m >= 0.8 * 185) & (m <= 1.2 * 185)).all()
    assert len(set(m[table["index"] == 2])) == 1
    # fdo_rms_error only for the controller with an observer.
    has_fdo = ~np.isnan(table["fdo_rms_error_x"])
    assert set(table["controller"][has_fdo]) == {"fdo-ntsmc"}
    summary = small.summary
    assert summary["rows"] == 12 and summary["complete"]
    fdo = table[table["controller"] == "fdo-ntsmc"]["ITAE_x"]
    stats = summary["grid_points"][0]["controllers"]["fdo-ntsmc"]["metrics"]["ITAE"]["x"]
    assert stats["mean"] == pytest.approx(fdo.mean(), rel=1e-12)
    assert stats["std"] == pytest.approx(fdo.std(ddof=1), rel=1e-9)
    assert stats["p95"] == pytest.approx(np.percentile(fdo, 95), rel=1e-12)
    assert small.study["runs"] == 4


def test_same_rows_as_the_cli_and_with_two_jobs(small, tmp_path):
    two = uuvtrack.study(STUDY, runs=4, set=SHORT, bootstrap=200, jobs=2)
    folder = two.to_folder(tmp_path / "py")
    assert (folder / "runs.csv").read_bytes() == (small.folder / "runs.csv").read_bytes()
    assert (folder / "summary.json").read_bytes() == (small.folder / "summary.json").read_bytes()
    if not os.access(CLI, os.X_OK):
        pytest.skip(f"no CLI at {CLI}")
    done = subprocess.run([CLI, "study", str(STUDY), "--out", str(tmp_path / "cli"), "--runs",
                           "4", "--set", SHORT[0], "--bootstrap", "200", "--no-plots"],
                          capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "cli" / "runs.csv").read_bytes() == (folder / "runs.csv").read_bytes()


def test_dict_study_and_bad_input(tmp_path):
    s = uuvtrack.study({"scenario": str(ROOT / "scenarios/paper/condition1.yaml"),
                        "controllers": ["bsmc"], "runs": 2, "seed": 7,
                        "vary": [{"key": "controllers.bsmc.bsmc.c1", "values": [1, 2]}]},
                       set=SHORT, bootstrap=200)
    assert len(s.table) == 4
    assert list(s.table["controllers.bsmc.bsmc.c1"]) == [1.0, 1.0, 2.0, 2.0]
    assert list(s.table["grid_point"]) == [0, 0, 1, 1]
    with pytest.raises(uuvtrack.InputError, match="vehicle.mass"):
        uuvtrack.study({"scenario": str(ROOT / "scenarios/paper/condition1.yaml"),
                        "vary": [{"key": "vehicle.mass", "values": [1]}]})
    with pytest.raises(uuvtrack.InputError, match="no such file|cannot read"):
        uuvtrack.study(tmp_path / "missing.yaml")


def test_ctrl_c_stops_the_study(tmp_path):
    # Python's Ctrl-C handler even where the runner started with SIGINT ignored (a background
    # job of a shell without job control: Python then installs none, and no Ctrl-C arrives)
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
        started = time.perf_counter()
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            uuvtrack.study(STUDY, runs=2000, set=["simulation.horizon=5"], out=tmp_path / "cut")
        timer.cancel()
        assert time.perf_counter() - started < 30
        # The rows written so far stay, and the study can be resumed (here: a few more rows).
        lines = (tmp_path / "cut" / "runs.csv").read_text().splitlines()
        assert 1 <= len(lines) < 6001
    finally:
        signal.signal(signal.SIGINT, previous)