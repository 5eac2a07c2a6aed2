"""Whole runs and the paper's tables from Python, and the C++ pieces re-exported.

Everything here is computed by the C++ library (``uuvtrack._uuvtrack``), the same code the
CLI runs, so ``run()`` gives the CLI's numbers exactly. Import it as ``uuvtrack``: the
package loads this module on first use of one of its names.
"""
import csv
import io
import json
import os
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from uuvtrack import _load_extension
from uuvtrack.atomic import write_bytes
from uuvtrack.dependencies import optional_import

_ext = _load_extension()

InputError = _ext.InputError
Scenario = _ext.Scenario
VehicleModel = _ext.VehicleModel
FiniteTimeDisturbanceObserver = _ext.FiniteTimeDisturbanceObserver
TrackingError = _ext.TrackingError
Trajectory = _ext.Trajectory
tracking_error = _ext.tracking_error
tracking_error_reference = _ext.tracking_error_reference
reference_sample = _ext.reference_sample
Controller = _ext.Controller
FdoNtsmc = _ext.FdoNtsmc
Ntsmc = _ext.Ntsmc
Bsmc = _ext.Bsmc
controller_types = _ext.controller_types
version = _ext.version
git_commit = _ext.git_commit

#: The paper's vehicle's DOFs: the order of every vector of a 5-DOF vehicle and of the paper's
#: tables. A vehicle's own DOF set is its ``dofs`` (VehicleModel, Scenario, RunResult).
DOFS = ("x", "y", "z", "theta", "psi")
#: All six DOFs in Fossen's order: a 6-DOF vehicle's ``dofs``.
ALL_DOFS = ("x", "y", "z", "phi", "theta", "psi")

#: The time series of a run, as RunResult attributes: name -> what it is. n samples, N the
#: size of the run's DOF set (columns in the order of RunResult.dofs).
LOG_ARRAYS = {
    "t": "time, s, (n,)",
    "eta": "actual pose (columns: dofs), m and rad, (n, N)",
    "eta_d": "desired pose, (n, N)",
    "nu": "actual body velocity (columns: velocity_dofs), m/s and rad/s, (n, N)",
    "nu_d": "desired body velocity, (n, N)",
    "eta_e": "pose error eta - eta_d (angles wrapped to (-pi, pi]), (n, N)",
    "omega_e": "inertial velocity error J(eta) nu - eta_d_dot (Eq. 12), (n, N)",
    "tau": "force applied to the plant (after the actuator limit), N and N m, (n, N)",
    "tau_cmd": "force the controller asked for (before the limit), (n, N)",
    "delta": "true disturbance (inertial acceleration), m/s^2 and rad/s^2, (n, N)",
    "delta_true": "the observer's truth: the true inertial acceleration less what the "
                  "controller's model predicts from the state and the applied force (delta "
                  "itself in the paper's conditions), (n, N)",
    "z1": "the FDO's estimate of delta_true (nan without an FDO), (n, N)",
    "s": "sliding variable (NTSMC) or backstepping z2 (BSMC), (n, N)",
}

#: The real plant's time series, as its CSV has them (None when the scenario has no such part):
#: name -> what it is. Their CSV columns are f_NAME (thruster_names), res_DOF, vc_n vc_e vc_d,
#: DOF_m and VEL_m (docs/output-format.md).
PLANT_ARRAYS = {
    "f": "thruster forces over the next plant step, N, (n, thrusters) (columns: thruster_names)",
    "residual": "the allocation's residual tau_req - B f_cmd, N and N m, (n, N) (thrusters only)",
    "v_c": "the current's velocity, NED, m/s, (n, 3) (columns: n, e, d)",
    "eta_m": "measured pose, what the controller saw, m and rad, (n, N) (a pose sensor)",
    "nu_m": "measured body velocity, m/s and rad/s, (n, N) (a velocity sensor)",
}


class DivergedError(RuntimeError):
    """A run diverged (non-finite state, or pitch reaching the J singularity at 89 deg).

    Raised only on request, by ``RunResult.raise_if_diverged()`` or
    ``RunSet.raise_if_diverged()``: ``run()`` itself returns diverged runs as results with
    ``status == "diverged"`` (and what they computed up to then). Attributes: ``result``
    (the RunResult), ``controller``, ``diverged_at_s``, ``cause``.
    """

    def __init__(self, result):
        self.result = result
        self.controller = result.controller
        self.diverged_at_s = result.diverged_at_s
        self.cause = result.divergence_cause
        super().__init__(f"{result.scenario.file}: controller '{result.controller}' diverged at "
                         f"t = {result.diverged_at_s:.3f} s: {result.divergence_cause}")


# ---- scenarios ---------------------------------------------------------------------------

def _json_default(value):
    """json.dumps hook: numpy arrays and scalars, paths."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    raise TypeError(f"scenario dict: cannot express a {type(value).__name__} in a scenario: {value!r}")


def load_scenario(scenario):
    """A validated ``Scenario`` from a path, YAML text, a dict, or a Scenario (returned as is).

    - A path (str or os.PathLike) to a scenario file: its ``vehicle:`` path is relative to the
      file's folder, as with ``uuvtrack run``.
    - YAML text: a str that is not an existing path and contains a newline or ':'. Relative
      vehicle paths resolve against the current directory; outputs name it '<string>'.
    - A dict with the keys of a scenario file (name, vehicle, simulation, initial, reference,
      disturbance, actuator, controllers). It is converted to JSON (which is YAML) and loaded
      like text, so it is validated exactly as a file: a typo'd key is an InputError.
      ``vehicle`` may be a path (relative to the current directory) or a dict of the vehicle's
      parameters; numpy arrays and numbers are accepted as values. Outputs name it '<dict>'.

    Raises InputError (a ValueError) with the CLI's message for bad content, TypeError for
    something that is none of the above.
    """
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, Mapping):
        _ext.check_string_keys(scenario, "<dict>")  # json.dumps would turn 1 into "1"
        text = json.dumps(scenario, indent=2, default=_json_default)
        return Scenario.from_text(text, "<dict>", os.getcwd())
    if isinstance(scenario, str) and not os.path.exists(scenario) and ("\n" in scenario or ":" in scenario):
        return Scenario.from_text(scenario, "<string>", os.getcwd())
    if isinstance(scenario, (str, os.PathLike)):
        return Scenario.from_file(os.fspath(scenario))
    raise TypeError("scenario: expected a path, YAML text, a dict or a uuvtrack.Scenario, got "
                    f"{type(scenario).__name__}")


def make_controller(type, model=None, control_period=1e-3, **gains):  # noqa: A002 (the library's word)
    """A controller object by type name ('fdo-ntsmc', 'ntsmc', 'bsmc'): the same as
    ``Controller(type, model, control_period, **gains)``; see FdoNtsmc, Ntsmc, Bsmc."""
    return Controller(type, model, control_period, **gains)


# ---- results -----------------------------------------------------------------------------

def _vector_text(values):
    return " ".join("nan" if v is None else f"{v:.4f}" for v in values)


def _log_property(name, doc):
    def get(self):
        return self._arrays()[name]
    get.__name__ = name
    return property(get, doc=f"{doc} (numpy float64; one row per logged sample).")


def _plant_property(name, doc):
    def get(self):
        return self._arrays().get(name)
    get.__name__ = name
    return property(get, doc=f"{doc} (numpy float64; one row per logged sample; None when the "
                             "scenario has no such part).")


class RunResult:
    """One controller's run of a scenario.

    Time series (numpy float64, one row per logged sample: every ``log_decimation`` control
    periods and at the final time): ``t`` (n,), and (n, N) ``eta``, ``eta_d``, ``nu``,
    ``nu_d``, ``eta_e``, ``omega_e``, ``tau``, ``tau_cmd``, ``delta``, ``z1``, ``s``
    (docs/output-format.md describes each), N the size of the vehicle's DOF set: their
    columns are ``dofs`` (pose names, e.g. x y z theta psi) and, for ``nu`` and ``nu_d``,
    ``velocity_dofs`` (u v w q r).

    ``metrics``: this controller's entry of metrics.json as a dict (IAE, ITAE, ISE, RMS_error,
    ..., fdo_rms_error, status, wall_time_s), the CLI's keys and values exactly; metrics are
    computed at the full plant rate, not from the logged samples.

    With a real plant, as its CSV has them (else None): ``f`` (n, thrusters) thruster forces
    (columns ``thruster_names``), ``residual`` (n, N), ``v_c`` (n, 3) the current, ``eta_m`` and
    ``nu_m`` (n, N) the measured pose and velocity (PLANT_ARRAYS). ``columns``: the CSV's
    column names; ``arrays()``, ``to_pandas()`` and ``to_mat(path)`` give all of them.

    ``status`` ("ok" or "diverged"), ``diverged_at_s`` and ``divergence_cause`` (None when
    ok), ``wall_time_s``, ``scenario`` (the Scenario it ran), ``dofs`` and ``velocity_dofs``.
    """

    def __init__(self, data, scenario, metrics):
        self._data = data
        self._log = None
        self.scenario = scenario
        self.controller = data.controller
        self.status = data.status
        self.diverged_at_s = data.diverged_at_s
        self.divergence_cause = data.divergence_cause
        self.wall_time_s = data.wall_time_s
        self.dofs = list(data.dofs)
        self.velocity_dofs = list(data.velocity_dofs)
        self.thruster_names = list(data.thruster_names)
        self.metrics = metrics

    def _arrays(self):
        if self._log is None:
            self._log = self._data.log()
        return self._log

    @property
    def ok(self):
        """True when the run reached the horizon."""
        return self.status == "ok"

    def arrays(self):
        """All time series as a dict name -> numpy array (the same arrays as the attributes):
        t, the LOG_ARRAYS blocks and those of PLANT_ARRAYS the run's CSV has. Together they hold
        every column of the CSV (``columns`` names them)."""
        return dict(self._arrays())

    @property
    def columns(self):
        """The names of the run's CSV columns, in order (t, x, y, ..., f_NAME, vc_n, x_m, ...)."""
        return list(self._data.table()[0])

    def to_pandas(self):
        """The run's CSV as a pandas DataFrame: one row per logged sample, its columns named as
        the CSV's (``columns``), float64; the same values as ``pandas.read_csv(NAME.csv,
        comment="#", float_precision="round_trip")`` of its folder. ImportError naming
        python3-pandas when pandas is missing."""
        pandas = optional_import("pandas", "RunResult.to_pandas()")
        names, values = self._data.table()
        return pandas.DataFrame(values, columns=list(names))

    def to_mat(self, path):
        """Writes a MATLAB .mat file (scipy.io.savemat, format 5) holding every array of
        ``arrays()`` under its name (t as a column), and ``dofs``, ``velocity_dofs``,
        ``thruster_names``, ``columns`` (cell arrays of text), ``controller``, ``status``.
        Written whole (a temporary file, then renamed). Returns the path as a Path.
        ImportError naming python3-scipy when scipy is missing."""
        savemat = optional_import("scipy.io", "RunResult.to_mat()").savemat
        data = {name: (a.reshape(-1, 1) if a.ndim == 1 else a) for name, a in self._arrays().items()}
        for name in ("dofs", "velocity_dofs", "thruster_names", "columns"):
            data[name] = np.array(getattr(self, name), dtype=object)
        data["controller"] = self.controller
        data["status"] = self.status
        path = Path(path)
        buffer = io.BytesIO()
        savemat(buffer, data, do_compression=True)
        write_bytes(path, buffer.getvalue())
        return path

    def measurements(self):
        """With an estimator, every aiding measurement of the run in arrival order, as its
        NAME.measurements.csv has them (uuvtrack.output_folder.parse_measurements: t_arrival,
        t_valid, sensor, decision, y, innovation, nis, outlier); None without an estimator."""
        text = self._data.measurements_csv()
        if text is None:
            return None
        from uuvtrack.output_folder import parse_measurements
        return parse_measurements(text, f"{self.controller}.measurements.csv")

    def raise_if_diverged(self):
        """Raises DivergedError if this run diverged; returns self otherwise."""
        if not self.ok:
            raise DivergedError(self)
        return self

    def to_folder(self, path):
        """Writes an output folder with this controller only (as ``uuvtrack run --controller
        NAME --out path --no-plots``): NAME.csv, metrics.json, metrics.md, scenario.yaml.
        Returns the folder as a Path. OSError when it cannot be written."""
        with _staged(path) as staging:
            _ext.write_run_folder(staging, self.scenario, [self._data])
        return Path(path)

    def __repr__(self):
        status = self.status if self.ok else f"diverged at {self.diverged_at_s:.3f} s"
        return (f"<RunResult '{self.controller}' {status}: IAE [{_vector_text(self.metrics['IAE'])}]"
                f" ITAE [{_vector_text(self.metrics['ITAE'])}]>")


for _name, _doc in LOG_ARRAYS.items():
    setattr(RunResult, _name, _log_property(_name, _doc))
for _name, _doc in PLANT_ARRAYS.items():
    setattr(RunResult, _name, _plant_property(_name, _doc))
del _name, _doc


class RunSet(Mapping):
    """The runs of one scenario: a mapping controller name -> RunResult, in the scenario's
    order (or the order asked for).

    ``metrics``: the whole metrics.json document as a dict (uuvtrack_version, git_commit,
    created_utc, scenario, dofs, controllers); ``scenario``: the Scenario; ``dofs``: the pose
    names of its DOF set (the order of every per-DOF metric); ``to_folder(path)`` writes what
    ``uuvtrack run --out path --no-plots`` writes.
    """

    def __init__(self, scenario, runs):
        self.scenario = scenario
        self._runs_data = list(runs)
        self.metrics = json.loads(_ext.metrics_json(scenario, self._runs_data))
        self.dofs = list(self.metrics["dofs"])
        self._runs = {d.controller: RunResult(d, scenario, self.metrics["controllers"][d.controller])
                      for d in self._runs_data}

    def __getitem__(self, name):
        try:
            return self._runs[name]
        except KeyError:
            raise KeyError(f"{name!r}: no such controller in this run: expected one of: "
                           f"{', '.join(self._runs)}") from None

    def __iter__(self):
        return iter(self._runs)

    def __len__(self):
        return len(self._runs)

    @property
    def diverged(self):
        """The names of the controllers whose run diverged."""
        return [name for name, r in self._runs.items() if not r.ok]

    @property
    def ok(self):
        """True when no run diverged."""
        return not self.diverged

    @property
    def wall_time_s(self):
        """The runs' total wall time, s (the sum of each result's wall_time_s)."""
        return sum(r.wall_time_s for r in self._runs.values())

    def raise_if_diverged(self):
        """Raises DivergedError for the first diverged run; returns self otherwise."""
        for r in self._runs.values():
            r.raise_if_diverged()
        return self

    def to_folder(self, path):
        """Writes the output folder of ``uuvtrack run SCENARIO --out path --no-plots``: one
        CSV per controller, metrics.json, metrics.md, scenario.yaml (docs/output-format.md).
        Creates the folder if needed; returns it as a Path. OSError when it cannot be written.
        The folder is replaced as a whole (written beside it, then swapped in), and only when it
        is missing, empty or an earlier uuvtrack output (InputError otherwise)."""
        with _staged(path) as staging:
            _ext.write_run_folder(staging, self.scenario, self._runs_data)
        return Path(path)

    def __repr__(self):
        s = self.scenario
        lines = [f"<RunSet '{s.name}' ({s.file}), T = {s.horizon_s:g} s, {len(self)} controller(s); "
                 f"IAE and ITAE per DOF {', '.join(self.dofs)}:"]
        width = max([10] + [len(name) for name in self._runs])
        for name, r in self._runs.items():
            status = "ok" if r.ok else "DIVERGED"
            lines.append(f"  {name:<{width}} {status:<8} IAE [{_vector_text(r.metrics['IAE'])}]  "
                         f"ITAE [{_vector_text(r.metrics['ITAE'])}]")
        return "\n".join(lines) + ">"


def run(scenario, controllers=None):
    """Runs a scenario's controllers, as ``uuvtrack run`` does, and returns a RunSet.

    scenario: a path, YAML text, a dict or a Scenario (see load_scenario()).
    controllers: None for all of the scenario's controllers, a name, a list of names (run
    in that order; an unknown name is a ValueError listing the known ones), or a dict
    ``{name: controller}`` mixing the scenario's controllers (value None) with controllers of
    your own written in Python, e.g. ``{"fdo-ntsmc": None, "mine": MyController()}``.

    A Python controller is any object with ``compute(error) -> tau``: ``error`` is a
    TrackingError of the scenario's vehicle (the controller's nominal model: eta_e, omega_e,
    Theta_e, J, M, the reference) and ``tau`` N numbers (N, N m). It may have ``reset()``,
    called once before the run, and ``applied(error, tau, dt)``, called after each
    compute() with the force actually applied (after the actuator limits) and the control
    period dt in s. It gets the same metrics, CSV, figures and report as a built-in
    controller; its name must be a new identifier. The scenario's controllers run first, in
    the dict's order, then the Python ones.

    The C++ controllers run with the GIL released; a Python controller takes it at each
    call. A diverged run is not an exception: its result has ``status == "diverged"``; call
    ``raise_if_diverged()`` to turn that into DivergedError. Bad input raises InputError (a
    ValueError) with the CLI's message; an exception in a Python controller propagates.
    """
    s = load_scenario(scenario)
    if isinstance(controllers, str):
        return RunSet(s, s.simulate([controllers]))
    if isinstance(controllers, Mapping):
        names = [name for name, c in controllers.items() if c is None]
        custom = [(name, c) for name, c in controllers.items() if c is not None]
        return RunSet(s, s.simulate(names, custom))
    if controllers is not None:
        controllers = list(controllers)
    return RunSet(s, s.simulate(controllers))


# ---- the paper ---------------------------------------------------------------------------

class PaperResults(Mapping):
    """The paper's Tables 1-3, ours beside the paper's: a mapping
    ``(table, metric, dof, controller) -> (ours, paper)``, e.g.
    ``results[1, "IAE", "x", "fdo-ntsmc"]``; ``ours`` is nan when that run diverged.

    Also: ``rows`` (tables.csv as a list of dicts: table, condition, metric, dof, controller,
    ours, paper, status), ``conditions`` (the three RunSets), ``csv`` and ``markdown`` (the
    texts of tables.csv and tables.md), ``to_folder(path)``.
    """

    def __init__(self, conditions):
        self.conditions = list(conditions)
        runs = [rs._runs_data for rs in self.conditions]
        self.csv = _ext.tables_csv(runs)
        self.markdown = _ext.tables_markdown(runs)
        self.rows = []
        for row in csv.DictReader(io.StringIO(self.csv)):
            row["table"] = int(row["table"])
            row["ours"] = float(row["ours"])
            row["paper"] = float(row["paper"])
            self.rows.append(row)
        self._values = {(r["table"], r["metric"], r["dof"], r["controller"]): (r["ours"], r["paper"])
                        for r in self.rows}

    def __getitem__(self, key):
        return self._values[key]

    def __iter__(self):
        return iter(self._values)

    def __len__(self):
        return len(self._values)

    def to_folder(self, path):
        """Writes what ``uuvtrack paper --out path --no-plots`` writes: condition1/ ..
        condition3/ (each as RunSet.to_folder) and tables.csv, tables.md. Returns the Path."""
        out = Path(path)
        with _staged(out) as staging:
            for i, rs in enumerate(self.conditions, start=1):
                _ext.write_run_folder(os.fspath(Path(staging) / f"condition{i}"), rs.scenario,
                                      rs._runs_data)
            _ext.write_file_atomic(os.fspath(Path(staging) / "tables.csv"), self.csv)
            _ext.write_file_atomic(os.fspath(Path(staging) / "tables.md"), self.markdown)
        return out

    def __repr__(self):
        lines = ["<PaperResults: Tables 1-3, ours / paper, per DOF " + ", ".join(DOFS) + ":"]
        for table in sorted({k[0] for k in self._values}):
            for metric in ("IAE", "ITAE"):
                for controller in sorted({k[3] for k in self._values}):
                    pairs = [self._values.get((table, metric, dof, controller)) for dof in DOFS]
                    if None in pairs:
                        continue
                    cells = " ".join(f"{o:.4g}/{p:.4g}" for o, p in pairs)
                    lines.append(f"  table {table} {metric:<4} {controller:<10} {cells}")
        return "\n".join(lines) + ">"


class _staged:
    """``with _staged(path) as staging:`` writes an output folder whole: into a staging folder
    beside ``path`` (its path is ``staging``), swapped in when the block ends without an
    exception, removed otherwise (KeyboardInterrupt included). InputError for a ``path`` that
    is not missing, empty or an earlier uuvtrack output; OSError when it cannot be written."""

    def __init__(self, path):
        self._folder = _ext.StagedFolder(os.fspath(path))

    def __enter__(self):
        return os.fspath(self._folder.path)

    def __exit__(self, kind, value, traceback):
        if kind is None:
            self._folder.commit()
        else:
            self._folder.discard()
        return False


def _output_dir(path):
    """The output folder, created and checked writable before anything runs (the library's
    check, the CLI's for --out); InputError naming it otherwise."""
    out = Path(path)
    _ext.prepare_output_dir(os.fspath(out))
    return out


def paper(out=None, scenarios=None):
    """Reproduces the paper, as ``uuvtrack paper`` does: runs conditions 1-3 with all three
    controllers and returns PaperResults (Tables 1-3, ours beside the paper's).

    out: when given, also writes ``uuvtrack paper --out out --no-plots``'s folder:
    condition1/ .. condition3/ and tables.csv, tables.md (no figures; draw them with
    ``python3 -m uuvtrack.render out``). The folder is checked writable before the runs.
    scenarios: a folder with condition1.yaml .. condition3.yaml to use instead of the
    built-in ones (the CLI's --scenarios).
    """
    if out is not None:
        _output_dir(out)
    conditions = []
    for n in (1, 2, 3):
        s = Scenario.paper(n) if scenarios is None else Scenario.from_file(
            os.fspath(Path(scenarios) / f"condition{n}.yaml"))
        conditions.append(RunSet(s, s.simulate(None)))
    results = PaperResults(conditions)
    if out is not None:
        results.to_folder(out)
    return results


__all__ = ["run", "paper", "load_scenario", "make_controller", "RunSet", "RunResult",
           "PaperResults", "DivergedError", "InputError", "Scenario", "VehicleModel",
           "FiniteTimeDisturbanceObserver", "TrackingError", "Trajectory", "tracking_error",
           "tracking_error_reference", "reference_sample", "Controller", "FdoNtsmc", "Ntsmc",
           "Bsmc", "controller_types", "version", "git_commit", "DOFS", "ALL_DOFS", "LOG_ARRAYS"]
