"""A symlink planted in an output folder is never followed by the Python renderer: not a
figure or report it would write through (fdo-ntsmc.png -> ../victim), not a file it reads
(a CSV, runs.csv), not a condition folder (condition1 -> elsewhere). Each is an error naming
it, and the target is left as it was."""
import os
import shutil

import pytest

import synthetic_output
from uuvtrack import plots, render


@pytest.fixture
def run_folder(tmp_path):
    folder = tmp_path / "run"
    synthetic_output.write_run_folder(folder, "condition2", decimation=40)
    return folder


def test_a_figure_planted_as_a_symlink_is_not_written_through(run_folder, tmp_path, capsys):
    victim = tmp_path / "victim.png"
    victim.write_bytes(b"mine")
    name = plots.figure_names(run_folder)[-1] + ".png"
    (run_folder / name).symlink_to(victim)
    assert render.main([str(run_folder), "--formats", "png", "--jobs", "1"]) == 1
    assert f"{name}: a symbolic link" in capsys.readouterr().err
    assert victim.read_bytes() == b"mine"
    assert (run_folder / name).is_symlink()  # neither followed nor replaced


def test_a_report_planted_as_a_symlink_is_not_written_through(run_folder, tmp_path):
    victim = tmp_path / "victim.html"
    victim.write_text("mine")
    (run_folder / "report.html").symlink_to(victim)
    with pytest.raises(OSError, match="report.html: a symbolic link"):
        render.render(run_folder, ("png",), jobs=1)
    assert victim.read_text() == "mine"


def test_a_csv_planted_as_a_symlink_is_not_read(run_folder, tmp_path):
    csv = sorted(run_folder.glob("*.csv"))[0]
    outside = tmp_path / "outside.csv"
    shutil.move(csv, outside)
    csv.symlink_to(outside)
    with pytest.raises(OSError, match=f"{csv.name}: a symbolic link"):
        render.render(run_folder, ("png",), jobs=1)


def test_a_condition_folder_planted_as_a_symlink_is_not_followed(tmp_path):
    paper = tmp_path / "paper"
    synthetic_output.write_paper_folder(paper)
    elsewhere = tmp_path / "elsewhere"
    shutil.move(paper / "condition1", elsewhere)
    (paper / "condition1").symlink_to(elsewhere, target_is_directory=True)
    before = sorted(os.listdir(elsewhere))
    with pytest.raises(OSError, match="condition1: a symbolic link"):
        render.render(paper, ("png",), jobs=1)
    assert sorted(os.listdir(elsewhere)) == before  # nothing drawn there
