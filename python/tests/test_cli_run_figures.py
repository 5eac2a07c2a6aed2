"""`uuvtrack run` draws figures and report.html when Debian's python3 has matplotlib, and
still succeeds, saying once how to get them, when it has not."""
import os
import stat
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("UUVTRACK_CLI", str(ROOT / "build" / "uuvtrack"))

pytestmark = pytest.mark.skipif(not os.access(CLI, os.X_OK), reason=f"no CLI at {CLI} (set UUVTRACK_CLI)")


def short_scenario(tmp_path: Path) -> Path:
    """Condition 1 for 3 s (settling time 1 s), its vehicle by absolute path."""
    text = (ROOT / "scenarios/paper/condition1.yaml").read_text()
    text = text.replace("horizon: 60", "horizon: 3").replace("settling_time: 10", "settling_time: 1")
    text = text.replace("../../vehicles/paper-auv.yaml", str(ROOT / "vehicles/paper-auv.yaml"))
    path = tmp_path / "short.yaml"
    path.write_text(text)
    return path


def python_without_matplotlib(tmp_path: Path) -> Path:
    """A python3 wrapper for which `import matplotlib` fails, as on a machine without it."""
    hidden = tmp_path / "hide" / "matplotlib"
    hidden.mkdir(parents=True)
    (hidden / "__init__.py").write_text('raise ImportError("matplotlib is hidden for this test")\n')
    wrapper = tmp_path / "python3"
    wrapper.write_text(f'#!/bin/sh\nPYTHONPATH={hidden.parent}${{PYTHONPATH:+:$PYTHONPATH}} exec /usr/bin/python3 "$@"\n')
    wrapper.chmod(wrapper.stat().st_mode | stat.S_IEXEC)
    return wrapper


def run_cli(args, **env):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=300, check=False,
                          env=dict(os.environ, **env))


def test_without_matplotlib_the_run_succeeds_and_says_once_how_to_get_figures(tmp_path):
    out = tmp_path / "out"
    r = run_cli(["run", str(short_scenario(tmp_path)), "--out", str(out)],
                UUVTRACK_PYTHON=str(python_without_matplotlib(tmp_path)))
    assert r.returncode == 0, r.stderr
    for name in ("fdo-ntsmc.csv", "ntsmc.csv", "bsmc.csv", "metrics.json", "metrics.md"):
        assert (out / name).is_file(), name
    assert not (out / "report.html").exists()
    assert r.stderr.count("figures and report.html skipped") == 1, r.stderr
    assert "apt-get install python3-numpy python3-matplotlib" in r.stderr
    assert "uuvtrack.render" in r.stderr  # the command that draws them later


def test_with_matplotlib_the_run_leaves_figures_and_a_report(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "out"
    r = run_cli(["run", str(short_scenario(tmp_path)), "--out", str(out)])
    assert r.returncode == 0, r.stderr
    assert (out / "report.html").is_file()
    assert (out / "fig-pose-errors.png").is_file() and (out / "fig-pose-errors.svg").is_file()
    # The console counts the figures written (the paper's seven and the top view here).
    pngs = len(list(out.glob("fig-*.png")))
    assert pngs == 8 and f"figures: {pngs} in 1 folder," in r.stdout, r.stdout


def test_no_plots_draws_nothing(tmp_path):
    out = tmp_path / "out"
    r = run_cli(["run", str(short_scenario(tmp_path)), "--out", str(out), "--no-plots"])
    assert r.returncode == 0, r.stderr
    assert (out / "metrics.json").is_file()
    assert not list(out.glob("fig-*")) and not (out / "report.html").exists()
    assert "skipped" not in r.stderr
