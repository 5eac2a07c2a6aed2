"""The commands as the C++ CLI and a person call them: exit status, stdout summary, and
one clear stderr line on failure (no traceback), also when matplotlib is missing."""
import os
import re
import subprocess
import sys

import pytest

import synthetic_output
import uuvtrack
from uuvtrack import report

# The folder holding the uuvtrack package the tests import, for the subprocesses too.
PYTHON_DIR = os.path.dirname(os.path.dirname(os.path.abspath(uuvtrack.__file__)))
SUMMARY = re.compile(r"^figures: [\d, ]+ in (\d+) folders?, reports: (\d+), [\d.]+ s$")
INSTALL_HINT = "apt-get install python3-matplotlib"

# Runs a module as `python3 -m` would, with every import of matplotlib failing as if it
# were not installed.
WITHOUT_MATPLOTLIB = """
import runpy, sys

class NoMatplotlib:
    def find_spec(self, name, path=None, target=None):
        if name == "matplotlib" or name.startswith(("matplotlib.", "mpl_toolkits")):
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
        return None

sys.meta_path.insert(0, NoMatplotlib())
module = sys.argv[1]
sys.argv = [module] + sys.argv[2:]
runpy.run_module(module, run_name="__main__", alter_sys=True)
"""


def run(*args: str) -> subprocess.CompletedProcess:
    """``python3 ARGS`` with uuvtrack importable; returns the finished process."""
    env = dict(os.environ, PYTHONPATH=PYTHON_DIR)
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, env=env,
                          timeout=300, check=False)


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    """A short synthetic run folder (5 s, 50 rows per controller)."""
    folder = tmp_path_factory.mktemp("cli") / "run"
    synthetic_output.write_run_folder(folder, "short", horizon=5.0, decimation=100)
    return folder


def test_render_prints_one_summary_line(small_run):
    done = run("-m", "uuvtrack.render", str(small_run))
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert len(lines) == 1 and SUMMARY.match(lines[0]), done.stdout
    assert SUMMARY.match(lines[0]).groups() == ("1", "1")
    assert (small_run / report.REPORT_FILE).is_file()


def test_render_paper_folder_counts_every_report(tmp_path):
    synthetic_output.write_paper_folder(tmp_path / "paper", rows_per_second=2)
    done = run("-m", "uuvtrack.render", str(tmp_path / "paper"), "--formats", "png")
    assert done.returncode == 0, done.stderr
    assert SUMMARY.match(done.stdout.strip()).groups() == ("3", "4")
    assert not list((tmp_path / "paper").rglob("*.svg"))


@pytest.mark.parametrize("module", ["uuvtrack.render", "uuvtrack.plots", "uuvtrack.report"])
def test_not_an_output_folder_is_one_clear_error(module, tmp_path):
    done = run("-m", module, str(tmp_path))
    assert done.returncode != 0
    assert "Traceback" not in done.stderr
    assert done.stderr.strip().count("\n") == 0
    assert "metrics.json" in done.stderr and module in done.stderr


def test_unknown_format_is_one_clear_error(small_run):
    done = run("-m", "uuvtrack.plots", str(small_run), "--formats", "png,gif")
    assert done.returncode != 0 and "gif" in done.stderr and "Traceback" not in done.stderr


@pytest.mark.parametrize("module", ["uuvtrack.plots", "uuvtrack.render"])
def test_without_matplotlib_says_how_to_install_it(module, small_run):
    done = run("-c", WITHOUT_MATPLOTLIB, module, str(small_run))
    assert done.returncode != 0
    assert "Traceback" not in done.stderr
    assert INSTALL_HINT in done.stderr
    assert done.stderr.strip().count("\n") == 0, done.stderr


def test_report_needs_no_matplotlib(small_run):
    done = run("-c", WITHOUT_MATPLOTLIB, "uuvtrack.report", str(small_run))
    assert done.returncode == 0, done.stderr
    assert "reports: 1 written" in done.stdout
