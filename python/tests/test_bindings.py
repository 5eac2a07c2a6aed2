"""uuvtrack.run() and uuvtrack.paper() against the CLI, the scenario forms they accept,
their result objects, and how bad input and divergence are reported."""
import json
import os
import subprocess

import numpy as np
import pytest

import bindings_support
from bindings_support import CONDITION1, REPO

bindings_support.extension()
import uuvtrack  # noqa: E402

CONTROLLERS = ["fdo-ntsmc", "ntsmc", "bsmc"]
RELATIVE_CONDITION1 = "scenarios/paper/condition1.yaml"


def cli(*args, cwd=REPO):
    """Runs the CLI; returns the finished process."""
    return subprocess.run([str(bindings_support.cli()), *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=600, check=False)


def without_wall_time(controllers):
    return {name: {k: v for k, v in c.items() if k != "wall_time_s"} for name, c in controllers.items()}


@pytest.fixture(scope="module")
def cli_condition1(tmp_path_factory):
    """`uuvtrack run scenarios/paper/condition1.yaml --out DIR --no-plots`, run in the repo."""
    out = tmp_path_factory.mktemp("cli") / "condition1"
    done = cli("run", RELATIVE_CONDITION1, "--out", out, "--no-plots")
    assert done.returncode == 0, done.stderr
    return out


@pytest.fixture(scope="module")
def py_condition1():
    """uuvtrack.run() of the same file, by the same relative path."""
    cwd = os.getcwd()
    os.chdir(REPO)
    try:
        return uuvtrack.run(RELATIVE_CONDITION1)
    finally:
        os.chdir(cwd)


# ---- the same numbers as the CLI ---------------------------------------------------------

def test_run_gives_the_cli_metrics_exactly(cli_condition1, py_condition1):
    expected = json.loads((cli_condition1 / "metrics.json").read_text())
    assert list(py_condition1) == CONTROLLERS
    assert without_wall_time(py_condition1.metrics["controllers"]) == without_wall_time(expected["controllers"])
    for name in CONTROLLERS:
        ours = py_condition1[name].metrics
        for metric in ("IAE", "ITAE", "ISE", "RMS_error", "control_effort", "tau_total_variation"):
            assert ours[metric] == expected["controllers"][name][metric], (name, metric)
    assert py_condition1.metrics["scenario"] == expected["scenario"]
    assert {k: v for k, v in py_condition1.metrics.items() if k not in ("created_utc", "controllers")} == \
           {k: v for k, v in expected.items() if k not in ("created_utc", "controllers")}


def test_to_folder_writes_the_cli_files(cli_condition1, py_condition1, tmp_path):
    out = py_condition1.to_folder(tmp_path / "py")
    assert out == tmp_path / "py"
    names = sorted(p.name for p in cli_condition1.iterdir())
    assert sorted(p.name for p in out.iterdir()) == names
    for name in names:
        if name == "metrics.json":
            continue  # created_utc and wall times differ
        assert (out / name).read_bytes() == (cli_condition1 / name).read_bytes(), name
    ours = json.loads((out / "metrics.json").read_text())
    theirs = json.loads((cli_condition1 / "metrics.json").read_text())
    assert without_wall_time(ours["controllers"]) == without_wall_time(theirs["controllers"])


def test_result_arrays_are_the_csv_columns(cli_condition1, py_condition1):
    r = py_condition1["fdo-ntsmc"]
    path = cli_condition1 / "fdo-ntsmc.csv"
    comments = sum(1 for line in path.read_text().splitlines() if line.startswith("#"))
    csv = np.genfromtxt(path, delimiter=",", names=True, skip_header=comments)
    n = len(csv["t"])
    assert r.t.shape == (n,) and r.t.dtype == np.float64
    for name in ("eta", "eta_d", "nu", "nu_d", "eta_e", "omega_e", "tau", "tau_cmd", "delta", "z1", "s"):
        a = getattr(r, name)
        assert a.shape == (n, 5) and a.dtype == np.float64, name
    np.testing.assert_array_equal(r.t, csv["t"])
    np.testing.assert_array_equal(r.eta[:, 3], csv["theta"])
    np.testing.assert_array_equal(r.tau_cmd[:, 4], csv["tau_cmd_psi"])
    np.testing.assert_array_equal(r.z1[:, 0], csv["z1_x"])
    assert np.isnan(py_condition1["bsmc"].z1).all()
    assert r.t[-1] == 60.0


def test_result_fields(py_condition1):
    r = py_condition1["bsmc"]
    assert (r.status, r.ok, r.diverged_at_s, r.divergence_cause) == ("ok", True, None, None)
    assert r.wall_time_s > 0 and r.wall_time_s == r.metrics["wall_time_s"]
    assert r.controller == "bsmc" and r.scenario.name == "condition1"
    assert r.raise_if_diverged() is r and py_condition1.raise_if_diverged() is py_condition1
    assert py_condition1.ok and py_condition1.diverged == []
    assert py_condition1.wall_time_s == pytest.approx(sum(x.wall_time_s for x in py_condition1.values()))
    assert set(r.arrays()) == set(uuvtrack.core.LOG_ARRAYS)
    with pytest.raises(KeyError, match="no such controller"):
        py_condition1["fdo"]


def test_repr_is_a_short_metrics_table(py_condition1):
    text = repr(py_condition1)
    assert "condition1" in text and text.count("\n") == 3
    for name in CONTROLLERS:
        assert name in text
    iae = py_condition1["fdo-ntsmc"].metrics["IAE"]
    assert f"{iae[0]:.4f}" in text and "ITAE" in text
    assert "fdo-ntsmc" in repr(py_condition1["fdo-ntsmc"])


def test_paper_gives_the_cli_tables_and_folder(tmp_path):
    done = cli("paper", "--out", tmp_path / "cli", "--no-plots")
    assert done.returncode in (0, 3), done.stderr  # 3: a run diverged (NTSMC, condition 2)
    results = uuvtrack.paper(out=tmp_path / "py")
    diverged = [f"{rs.scenario.file}: controller '{name}' diverged" for rs in results.conditions
                for name in rs.diverged]
    assert [line.split(" at t = ")[0] for line in done.stderr.splitlines()] == diverged
    assert (tmp_path / "py" / "tables.csv").read_text() == (tmp_path / "cli" / "tables.csv").read_text()
    assert (tmp_path / "py" / "tables.md").read_text() == (tmp_path / "cli" / "tables.md").read_text()
    assert results.csv == (tmp_path / "cli" / "tables.csv").read_text()
    for n in (1, 2, 3):
        cli_dir, py_dir = tmp_path / "cli" / f"condition{n}", tmp_path / "py" / f"condition{n}"
        assert sorted(p.name for p in py_dir.iterdir()) == sorted(p.name for p in cli_dir.iterdir())
        assert (py_dir / "fdo-ntsmc.csv").read_bytes() == (cli_dir / "fdo-ntsmc.csv").read_bytes()
    ours, paper = results[1, "IAE", "x", "fdo-ntsmc"]
    assert paper == 0.4627
    assert ours == results.conditions[0]["fdo-ntsmc"].metrics["IAE"][0]
    assert len(results) == 3 * 2 * 5 * 3 == len(results.rows)
    row = results.rows[0]
    assert set(row) == {"table", "condition", "metric", "dof", "controller", "ours", "paper", "status"}
    assert isinstance(row["table"], int) and isinstance(row["ours"], float)
    assert "table 3" in repr(results)


def test_paper_without_out_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    results = uuvtrack.paper()
    assert list(tmp_path.iterdir()) == []
    assert [rs.scenario.name for rs in results.conditions] == ["condition1", "condition2", "condition3"]


# ---- scenario forms ----------------------------------------------------------------------

def test_path_yaml_text_and_dict_give_the_same_run(tmp_path, monkeypatch):
    short = bindings_support.paper_dict(1, horizon=2.0)
    yaml = pytest.importorskip("yaml")
    monkeypatch.chdir(REPO)  # relative vehicle paths of text and dicts resolve against cwd
    text = CONDITION1.read_text().replace("vehicle: ../../vehicles/paper-auv.yaml",
                                          "vehicle: vehicles/paper-auv.yaml")
    text = text.replace("horizon: 60 ", "horizon: 2 ")
    file = tmp_path / "short.yaml"
    file.write_text(CONDITION1.read_text().replace("horizon: 60 ", "horizon: 2 ").replace(
        "../../vehicles/paper-auv.yaml", str(REPO / "vehicles" / "paper-auv.yaml")))
    as_dict_with_vehicle_path = dict(yaml.safe_load(text))
    runs = {
        "path": uuvtrack.run(file),                    # os.PathLike
        "str path": uuvtrack.run(str(file)),
        "text": uuvtrack.run(text),
        "dict": uuvtrack.run(short),                   # vehicle as a dict of parameters
        "dict, vehicle path": uuvtrack.run(as_dict_with_vehicle_path),
        "Scenario": uuvtrack.run(uuvtrack.load_scenario(file)),
    }
    reference = without_wall_time(runs["path"].metrics["controllers"])
    for form, r in runs.items():
        assert without_wall_time(r.metrics["controllers"]) == reference, form
    assert runs["text"].scenario.file == "<string>"
    assert runs["dict"].scenario.file == "<dict>"
    assert runs["path"].scenario.file == str(file)


def test_dict_accepts_numpy_values():
    scenario = bindings_support.paper_dict(1, horizon=1.0)
    scenario["initial"]["eta"] = np.array(scenario["initial"]["eta"], dtype=float)
    scenario["simulation"]["log_decimation"] = np.int64(100)
    s = uuvtrack.load_scenario(scenario)
    np.testing.assert_array_equal(s.eta0, [15, 7.2, 2.7, 0, 0])
    assert s.log_decimation == 100


def test_controllers_argument_selects_and_orders():
    scenario = bindings_support.paper_dict(1, horizon=1.0)
    assert list(uuvtrack.run(scenario, controllers="bsmc")) == ["bsmc"]
    assert list(uuvtrack.run(scenario, controllers=["ntsmc", "fdo-ntsmc"])) == ["ntsmc", "fdo-ntsmc"]
    with pytest.raises(ValueError, match=r"'pid': no such controller in <dict>: expected one of: "
                                         r"fdo-ntsmc, ntsmc, bsmc"):
        uuvtrack.run(scenario, controllers=["pid"])


def test_single_controller_folder(tmp_path):
    r = uuvtrack.run(bindings_support.paper_dict(1, horizon=1.0))["ntsmc"]
    r.to_folder(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == [".uuvtrack-output", "metrics.json", "metrics.md", "ntsmc.csv", "scenario.yaml"]
    assert list(json.loads((tmp_path / "metrics.json").read_text())["controllers"]) == ["ntsmc"]


# ---- errors ------------------------------------------------------------------------------

def cli_error(scenario_file, tmp_path):
    """The message the CLI prints for a bad scenario (after 'error: ')."""
    done = cli("run", scenario_file, "--out", tmp_path / "out", "--no-plots")
    assert done.returncode == 2
    line = done.stderr.strip()
    assert line.startswith("error: "), done.stderr
    return line[len("error: "):]


def test_bad_scenario_file_is_a_value_error_with_the_cli_message(tmp_path):
    bad = tmp_path / "typo.yaml"
    bad.write_text(CONDITION1.read_text().replace("simulation:", "simulaton:").replace(
        "../../vehicles/paper-auv.yaml", str(REPO / "vehicles" / "paper-auv.yaml")))
    with pytest.raises(ValueError) as raised:
        uuvtrack.run(bad)
    assert isinstance(raised.value, uuvtrack.InputError)
    assert str(raised.value) == cli_error(bad, tmp_path)
    assert "unknown key 'simulaton'" in str(raised.value)


def test_bad_gain_value_message_matches_the_cli(tmp_path):
    bad = tmp_path / "gain.yaml"
    bad.write_text(CONDITION1.read_text().replace("c1: 1,", "c1: -1,").replace(
        "../../vehicles/paper-auv.yaml", str(REPO / "vehicles" / "paper-auv.yaml")))
    with pytest.raises(uuvtrack.InputError) as raised:
        uuvtrack.load_scenario(str(bad))
    assert str(raised.value) == cli_error(bad, tmp_path)
    assert "controllers.bsmc.bsmc.c1" in str(raised.value)


def test_dict_with_a_typo_is_rejected_like_the_file(tmp_path):
    scenario = bindings_support.paper_dict(1)
    scenario["simulaton"] = scenario.pop("simulation")
    with pytest.raises(ValueError) as from_dict:
        uuvtrack.run(scenario)
    bad = tmp_path / "typo.yaml"
    bad.write_text(CONDITION1.read_text().replace("simulation:", "simulaton:"))
    with pytest.raises(ValueError) as from_file:
        uuvtrack.run(bad)
    message = str(from_dict.value)
    assert message.startswith("<dict>:") and "unknown key 'simulaton'" in message
    # The same line for the typo. (The copy in tmp_path also names a vehicle path that does not
    # resolve there: a second mistake, reported on a line of its own.)
    def typo_line(text):
        return next(line for line in text.splitlines() if "unknown key" in line)
    assert typo_line(message).split("unknown key", 1)[1] == \
        typo_line(str(from_file.value)).split("unknown key", 1)[1]


def test_dict_typo_in_a_nested_key_and_in_the_vehicle():
    scenario = bindings_support.paper_dict(1)
    scenario["controllers"]["fdo-ntsmc"]["fdo"]["betta1"] = 2
    with pytest.raises(ValueError, match=r"unknown key 'controllers.fdo-ntsmc.fdo.betta1'"):
        uuvtrack.load_scenario(scenario)
    scenario = bindings_support.paper_dict(1)
    scenario["vehicle"]["mass"] = 1
    with pytest.raises(ValueError, match=r"unknown key 'mass'"):
        uuvtrack.load_scenario(scenario)


def test_missing_file_and_wrong_type():
    with pytest.raises(ValueError, match="no-such-file.yaml: cannot read the scenario file: no such file"):
        uuvtrack.run("no-such-file.yaml")
    with pytest.raises(ValueError, match="YAML syntax error|expected a YAML map"):
        uuvtrack.run("name: [unclosed\n")
    with pytest.raises(TypeError, match="scenario: expected a path, YAML text, a dict"):
        uuvtrack.run(42)
    with pytest.raises(TypeError, match="cannot express a set"):
        uuvtrack.run({"name": {1, 2}})


def test_divergence_is_a_status_not_an_exception(tmp_path):
    scenario = bindings_support.paper_dict(1, horizon=3.0)
    scenario["disturbance"] = {"delta": [0, 0, 0, 50, 0]}      # rad/s^2 in pitch
    scenario["actuator"] = {"tau_max": [1, 1, 1, 0.1, 0.1]}     # too weak to resist it
    result = uuvtrack.run(scenario, controllers="bsmc")
    r = result["bsmc"]
    assert r.status == "diverged" and not r.ok and result.diverged == ["bsmc"]
    assert 0 < r.diverged_at_s < 3.0
    assert "89 deg" in r.divergence_cause
    assert r.metrics["status"] == "diverged" and r.metrics["diverged_at_s"] == r.diverged_at_s
    assert "diverged" in repr(r)
    with pytest.raises(uuvtrack.DivergedError, match=r"<dict>: controller 'bsmc' diverged at t = ") as raised:
        result.raise_if_diverged()
    assert raised.value.result is r and raised.value.cause == r.divergence_cause
    assert isinstance(raised.value, RuntimeError)
    result.to_folder(tmp_path)  # what it computed is still written
    assert json.loads((tmp_path / "metrics.json").read_text())["controllers"]["bsmc"]["status"] == "diverged"


def test_to_folder_onto_a_file_is_an_input_error(tmp_path, py_condition1):
    # As `uuvtrack run --out FILE` (exit 2): the folder asked for cannot be one.
    (tmp_path / "file").write_text("")
    with pytest.raises(ValueError, match="exists and is not a directory"):
        py_condition1["bsmc"].to_folder(tmp_path / "file")
    with pytest.raises(ValueError, match="exists and is not a directory"):
        uuvtrack.paper(out=tmp_path / "file")


# ---- documentation -----------------------------------------------------------------------

def test_every_public_name_has_a_docstring():
    for name in uuvtrack.__all__:
        obj = getattr(uuvtrack, name)
        if name in ("DOFS", "ALL_DOFS"):
            continue
        assert (obj.__doc__ or "").strip(), name
        if isinstance(obj, type):
            for attr, member in vars(obj).items():
                if attr.startswith("_") or not callable(getattr(member, "__get__", None)):
                    continue
                assert (getattr(member, "__doc__", None) or "").strip(), f"{name}.{attr}"
    assert "run" in dir(uuvtrack)
    with pytest.raises(AttributeError):
        uuvtrack.no_such_name  # noqa: B018


def test_version_matches_the_cli():
    done = cli("--version")
    assert done.stdout.strip().startswith(f"uuvtrack {uuvtrack.version()}")
    assert uuvtrack.controller_types() == CONTROLLERS + [
        "pid", "computed-torque", "ismc", "super-twisting", "adrc"]


def test_import_and_plots_work_without_the_extension(tmp_path):
    """A package copy with no extension anywhere: import and the plotting modules work,
    run() says how to build the extension."""
    package = tmp_path / "uuvtrack"
    package.mkdir()
    for source in (REPO / "python" / "uuvtrack").glob("*.py"):
        (package / source.name).write_text(source.read_text())
    env = {k: v for k, v in os.environ.items() if k != "UUVTRACK_EXTENSION_DIR"}
    env["PYTHONPATH"] = str(tmp_path)
    import sys
    done = subprocess.run([sys.executable, "-m", "uuvtrack.plots", "--help"], env=env, cwd=tmp_path,
                          capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 0, done.stderr
    code = ("import uuvtrack\n"
            "try:\n    uuvtrack.run('x.yaml')\n"
            "except ModuleNotFoundError as e:\n    print('missing:', e)\n")
    done = subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path,
                          capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 0, done.stderr
    assert "missing: uuvtrack's C++ extension" in done.stdout and "cmake --build" in done.stdout


def test_quickstart_example_writes_its_figure(tmp_path):
    pytest.importorskip("matplotlib")
    import sys
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path),
               UUVTRACK_EXTENSION_DIR=os.path.dirname(bindings_support.extension().__file__))
    done = subprocess.run([sys.executable, str(REPO / "examples" / "python_quickstart.py"), str(tmp_path / "q.png")],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "q.png").stat().st_size > 10000
    assert "fdo-ntsmc" in done.stdout and "IAE" in done.stdout
