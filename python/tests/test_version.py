"""One version, from one place: the project() line of CMakeLists.txt is what `--version`,
Python's ``uuvtrack.__version__``, metrics.json and report.html say."""
import json
import re
import subprocess

import uuvtrack
from bindings_support import REPO, cli
from test_cli_run_figures import short_scenario


def cmake_project_version() -> str:
    """The VERSION of CMakeLists.txt's project() call."""
    text = (REPO / "CMakeLists.txt").read_text()
    match = re.search(r"^project\(uuvtrack VERSION (\d+\.\d+\.\d+)", text, re.M)
    assert match, "CMakeLists.txt has no project(uuvtrack VERSION x.y.z ...)"
    return match.group(1)


def test_every_stamp_is_the_cmake_project_version(tmp_path):
    version = cmake_project_version()
    assert uuvtrack.__version__ == version
    done = subprocess.run([str(cli()), "--version"], capture_output=True, text=True, check=True)
    assert done.stdout.startswith(f"uuvtrack {version} ")
    out = tmp_path / "out"
    subprocess.run([str(cli()), "run", str(short_scenario(tmp_path)), "--out", str(out),
                    "--controller", "fdo-ntsmc"], capture_output=True, text=True, check=True)
    assert json.loads((out / "metrics.json").read_text())["uuvtrack_version"] == version
    assert f"<dt>uuvtrack_version</dt><dd>{version}</dd>" in (out / "report.html").read_text()
