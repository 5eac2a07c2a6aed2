"""Fixtures: a rendered output folder to test, synthetic unless UUVTRACK_RUN_DIR is set.

UUVTRACK_RUN_DIR=/path/to/a/real/output/folder (of `uuvtrack run` or `uuvtrack paper`)
runs the same tests on a copy of it; the tests read what to expect from its metrics.json.
"""
import os
import shutil
from pathlib import Path

import pytest

import synthetic_output
from uuvtrack import output_folder, render

REAL_RUN_DIR = os.environ.get("UUVTRACK_RUN_DIR")


def _copy_of_real(tmp_path_factory) -> Path:
    """A copy of UUVTRACK_RUN_DIR (the tests write figures and reports into it)."""
    source = Path(REAL_RUN_DIR)
    if not source.is_dir():
        pytest.fail(f"UUVTRACK_RUN_DIR={REAL_RUN_DIR} is not a folder")
    target = tmp_path_factory.mktemp("real") / source.name
    shutil.copytree(source, target)
    return target


@pytest.fixture(scope="session")
def run_root(tmp_path_factory) -> Path:
    """A rendered output folder: the synthetic run (3 controllers, z1 only for
    fdo-ntsmc, bsmc diverged, a step window, actuator limits) or a copy of the real one."""
    if REAL_RUN_DIR:
        root = _copy_of_real(tmp_path_factory)
    else:
        root = tmp_path_factory.mktemp("synthetic") / "run"
        synthetic_output.write_run_folder(root, "condition2", decimation=20)
    render.render(root)
    return root


@pytest.fixture(scope="session")
def run_folders(run_root) -> list:
    """Every run folder of ``run_root`` (itself, or its condition*/ folders)."""
    return output_folder.run_folders(run_root)


@pytest.fixture(scope="session")
def paper_root(tmp_path_factory, run_root) -> Path:
    """A rendered paper folder: the real one if UUVTRACK_RUN_DIR is one, else synthetic
    (condition3 with BSMC diverged and nan in tables.csv)."""
    if output_folder.is_paper_folder(run_root):
        return run_root
    root = tmp_path_factory.mktemp("synthetic") / "paper"
    synthetic_output.write_paper_folder(root)
    render.render(root)
    return root


def pytest_report_header(config):
    """Say which folder the tests run on."""
    return f"uuvtrack output folder: {REAL_RUN_DIR or 'synthetic (UUVTRACK_RUN_DIR unset)'}"
