"""Hostile and careless input from Python (issue 8, class 7): Ctrl-C stops a run within a
second and writes nothing half-done; dict keys that are not strings are refused saying so and
where; a list of strings is refused exactly as a numpy string array is; to_folder() writes a
folder whole."""
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

import bindings_support
import uuvtrack

BUILD_PYTHON = Path(uuvtrack.__file__).resolve().parent.parent


def test_ctrl_c_during_run_returns_within_a_second(tmp_path):
    # A 3000 s horizon: several seconds of simulation, of which Ctrl-C is sent after 0.5 s.
    script = textwrap.dedent(f"""
        import signal, sys
        # Ctrl-C raises KeyboardInterrupt even where SIGINT came in ignored (a background job)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        sys.path[:0] = {[str(BUILD_PYTHON), str(Path(__file__).parent)]!r}
        import bindings_support, uuvtrack
        scenario = bindings_support.paper_dict(1, horizon=3000.0)
        s = uuvtrack.load_scenario(scenario)
        print("started", flush=True)
        try:
            uuvtrack.run(s, "bsmc").to_folder({str(tmp_path / "out")!r})
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(5)
        print("finished", flush=True)
    """)
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "started"
    time.sleep(0.5)
    child.send_signal(signal.SIGINT)
    sent = time.monotonic()
    out, _ = child.communicate(timeout=30)
    elapsed = time.monotonic() - sent
    assert child.returncode == 5, out
    assert out.strip() == "interrupted"
    assert elapsed < 1.0, f"took {elapsed:.2f} s after Ctrl-C"
    assert not (tmp_path / "out").exists()
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("key, where", [((1, 2), "simulation"), (1, "simulation"),
                                        (2.5, "(top level)"), (None, "initial")])
def test_dict_keys_must_be_strings(key, where):
    scenario = bindings_support.paper_dict(1, horizon=1.0)
    target = scenario if where == "(top level)" else scenario[where]
    target[key] = 1
    with pytest.raises(uuvtrack.InputError) as error:
        uuvtrack.run(scenario)
    assert str(error.value) == f"<dict>: key {key!r} under '{where}': keys must be strings"


def test_vehicle_dict_keys_must_be_strings():
    vehicle = bindings_support.paper_dict(1)["vehicle"]
    vehicle[3] = 1.0
    with pytest.raises(uuvtrack.InputError, match=r"<dict>: key 3 under '\(top level\)': keys must be strings"):
        uuvtrack.VehicleModel(vehicle)


def test_a_list_of_strings_is_refused_as_a_string_array_is():
    messages = []
    for value in (["3.6"] * 5, np.array(["3.6"] * 5), ("1", "2", "3", "4", "5"), [1, 2, "3", 4, 5]):
        with pytest.raises(ValueError, match=r"kappa: expected numbers, got strings") as error:
            uuvtrack.FdoNtsmc(kappa=value)
        messages.append(str(error.value))
    assert len(messages) == 4
    # Numbers in any of these forms are fine, and the same.
    for value in ([3.6] * 5, np.full(5, 3.6), (3.6,) * 5):
        assert np.array_equal(uuvtrack.FdoNtsmc(kappa=value).gains["kappa"], np.full(5, 3.6))


def test_to_folder_replaces_an_earlier_folder_whole_and_refuses_a_foreign_one(tmp_path):
    runs = uuvtrack.run(bindings_support.paper_dict(1, horizon=1.0))
    runs.to_folder(tmp_path / "out")
    assert (tmp_path / "out" / "fdo-ntsmc.csv").is_file()
    runs["bsmc"].to_folder(tmp_path / "out")
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        ".uuvtrack-output", "bsmc.csv", "metrics.json", "metrics.md", "scenario.yaml"]
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("precious")
    with pytest.raises(uuvtrack.InputError, match="is not a uuvtrack output folder"):
        runs.to_folder(tmp_path / "mine")
    assert (tmp_path / "mine" / "notes.txt").read_text() == "precious"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine", "out"]


def test_a_metrics_json_naming_a_file_outside_its_folder_is_refused(tmp_path):
    from uuvtrack import output_folder
    uuvtrack.run(bindings_support.paper_dict(1, horizon=1.0), "bsmc").to_folder(tmp_path / "out")
    metrics = output_folder.load_metrics(tmp_path / "out")
    for bad in ("../bsmc.csv", "/etc/passwd", ".hidden.csv"):
        metrics["controllers"]["bsmc"]["csv"] = bad
        with pytest.raises(output_folder.OutputFolderError, match="is not the name of a file in the folder"):
            output_folder.load_runs(tmp_path / "out", metrics)


def _tree(folder):
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(Path(folder).rglob("*"))
            if p.is_file()}


def test_cli_figures_are_drawn_into_the_staging_folder_and_sigterm_while_drawing_keeps_the_old(tmp_path):
    pytest.importorskip("matplotlib")
    cli = bindings_support.cli()
    yaml = pytest.importorskip("yaml")
    scenario = bindings_support.paper_dict(1, horizon=5.0)
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(scenario))
    (tmp_path / "o").mkdir()
    out = tmp_path / "o" / "out"
    first = subprocess.run([cli, "run", path, "--out", out, "--controller", "bsmc"],
                           capture_output=True, text=True, timeout=120)
    assert first.returncode == 0, first.stderr
    assert (out / "report.html").is_file() and (out / "fig-pose.png").is_file()
    old = _tree(out)
    # The second run's simulation takes a fraction of a second, its figures several seconds.
    child = subprocess.Popen([cli, "run", path, "--out", out], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)
    child.send_signal(signal.SIGTERM)
    _, err = child.communicate(timeout=30)
    assert child.returncode == 143, err
    assert _tree(out) == old
    assert os.listdir(tmp_path / "o") == ["out"]
