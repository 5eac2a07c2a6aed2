"""Read an output folder of the uuvtrack CLI (see docs/output-format.md).

A *run folder* holds ``metrics.json`` and one CSV per controller; a *paper folder* holds
``condition*/`` run folders plus ``tables.csv``.
"""
import json
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from uuvtrack import atomic

METRICS_FILE = "metrics.json"
TABLES_FILE = "tables.csv"
CONDITION_FOLDER = re.compile(r"condition(\d+)$")
#: The paper's DOF set, for a metrics.json without ``dofs`` (written before version 0.2).
PAPER_DOFS = ["x", "y", "z", "theta", "psi"]
#: Fossen's six DOFs (pose names), in his order.
ALL_DOFS = ["x", "y", "z", "phi", "theta", "psi"]


class OutputFolderError(ValueError):
    """The folder does not follow docs/output-format.md; the message says what is wrong."""


@dataclass(frozen=True)
class ControllerRun:
    """One controller of a run: its entry in metrics.json and its CSV columns by name."""

    name: str
    metrics: dict
    columns: dict

    @property
    def diverged(self) -> bool:
        """True when the CLI reported the run as diverged."""
        return self.metrics.get("status") == "diverged"

    def column(self, name: str) -> np.ndarray:
        """The column ``name``; raises OutputFolderError naming the CSV when it is absent."""
        try:
            return self.columns[name]
        except KeyError:
            raise OutputFolderError(
                f"{self.metrics.get('csv', self.name)}: no column {name!r}") from None


def condition_folders(folder: Path) -> list:
    """The ``condition<N>/`` subfolders holding a metrics.json, ordered by N."""
    found = []
    for sub in Path(folder).iterdir():
        match = CONDITION_FOLDER.match(sub.name)
        if match and sub.is_symlink():
            atomic.check_folder(sub)  # a planted link: its figures would be written elsewhere
        if match and (sub / METRICS_FILE).is_file():
            found.append((int(match.group(1)), sub))
    return [sub for _, sub in sorted(found)]


def is_paper_folder(folder: Path) -> bool:
    """True for the output of ``uuvtrack paper`` (condition*/ subfolders)."""
    return bool(condition_folders(folder))


def run_folders(folder: Path) -> list:
    """Every run folder in ``folder``: its condition*/ subfolders, or the folder itself."""
    folder = Path(folder)
    if not folder.is_dir():
        raise OutputFolderError(f"{folder}: not a folder")
    conditions = condition_folders(folder)
    if conditions:
        return conditions
    if (folder / METRICS_FILE).is_file():
        return [folder]
    raise OutputFolderError(
        f"{folder}: neither {METRICS_FILE} nor condition*/{METRICS_FILE} found; "
        "is this an output folder of `uuvtrack run` or `uuvtrack paper`?")


def load_metrics(folder: Path) -> dict:
    """The parsed metrics.json of a run folder."""
    path = Path(folder) / METRICS_FILE
    try:
        with atomic.open_in_folder(path, encoding="utf-8") as f:
            metrics = json.load(f)
    except json.JSONDecodeError as exc:
        raise OutputFolderError(f"{path}: not valid JSON: {exc}") from None
    for key in ("scenario", "controllers"):
        if not isinstance(metrics.get(key), dict):
            raise OutputFolderError(f"{path}: no {key!r} object")
    return metrics


def dof_names(metrics: dict) -> list:
    """The pose names of a run's DOF set, from its metrics.json ``dofs`` (the order of every
    per-DOF list and CSV column group); the paper's five when it has none."""
    dofs = metrics.get("dofs")
    if dofs is None:
        return list(PAPER_DOFS)
    if (not isinstance(dofs, list) or not dofs or len(set(dofs)) != len(dofs)
            or any(d not in ALL_DOFS for d in dofs)):
        raise OutputFolderError(f"{METRICS_FILE}: 'dofs' is {dofs!r}: expected a list of DOF "
                                f"names out of {', '.join(ALL_DOFS)}")
    return list(dofs)


def read_csv(path: Path) -> dict:
    """Columns of a uuvtrack CSV by header name: ``# `` comment lines, one header, numbers.

    ``inf`` values (a diverged run) are read as ``nan`` so that plots leave a gap.
    """
    with atomic.open_in_folder(path, encoding="utf-8") as f:
        line = f.readline()
        while line.startswith("#"):
            line = f.readline()
        if not line.strip():
            raise OutputFolderError(f"{path}: no header row")
        names = [name.strip() for name in line.strip().split(",")]
        values = np.loadtxt(f, delimiter=",", ndmin=2) if _has_data(f) else np.empty((0, len(names)))
    if values.shape[1] != len(names):
        raise OutputFolderError(f"{path}: {values.shape[1]} values per row, {len(names)} names")
    values[~np.isfinite(values)] = np.nan
    return {name: values[:, i] for i, name in enumerate(names)}


#: NAME.measurements.csv's columns (a run with an estimator; docs/output-format.md).
MEASUREMENT_COLUMNS = ["t_arrival", "t_valid", "sensor", "decision", "y1", "y2", "y3",
                       "inn1", "inn2", "inn3", "nis", "outlier"]


def parse_measurements(text: str, source: str = "measurements") -> dict:
    """The aiding measurements of a run, from the text of its NAME.measurements.csv: a dict of
    numpy arrays, one row per measurement in arrival order: ``t_arrival``, ``t_valid`` (n,)
    s; ``sensor`` and ``decision`` (n,) text (dvl, depth, compass, usbl; accepted, rejected,
    too_late); ``y`` and ``innovation`` (n, 3) (nan past a sensor's components); ``nis``
    (n,); ``outlier`` (n,) bool. OutputFolderError naming ``source`` when it is malformed."""
    rows = [line for line in text.splitlines() if line and not line.startswith("#")]
    if not rows or rows[0].split(",") != MEASUREMENT_COLUMNS:
        raise OutputFolderError(f"{source}: expected the header {','.join(MEASUREMENT_COLUMNS)}")
    fields = [row.split(",") for row in rows[1:]]
    for i, f in enumerate(fields):
        if len(f) != len(MEASUREMENT_COLUMNS):
            raise OutputFolderError(f"{source}: row {i + 1} has {len(f)} values, expected "
                                    f"{len(MEASUREMENT_COLUMNS)}")
    try:
        numbers = np.array([[float(v) for k, v in enumerate(f) if k not in (2, 3)]
                            for f in fields], dtype=float).reshape(len(fields), 10)
    except ValueError as e:
        raise OutputFolderError(f"{source}: {e}") from None
    return {"t_arrival": numbers[:, 0], "t_valid": numbers[:, 1],
            "sensor": np.array([f[2] for f in fields], dtype=str),
            "decision": np.array([f[3] for f in fields], dtype=str),
            "y": numbers[:, 2:5], "innovation": numbers[:, 5:8], "nis": numbers[:, 8],
            "outlier": numbers[:, 9] != 0}


def read_measurements(path: Path) -> dict:
    """parse_measurements() of the file ``path`` (a run folder's NAME.measurements.csv)."""
    with atomic.open_in_folder(path, encoding="utf-8") as f:
        return parse_measurements(f.read(), str(path))


def _has_data(f) -> bool:
    """True when the open file has something left after the current position."""
    position = f.tell()
    rest = f.read(1)
    f.seek(position)
    return bool(rest.strip())


def load_runs(folder: Path, metrics: dict) -> list:
    """A ControllerRun for every controller in metrics.json, in its order, CSVs read."""
    runs = []
    for name, entry in metrics["controllers"].items():
        csv = entry.get("csv")
        if not csv:
            raise OutputFolderError(f"{Path(folder) / METRICS_FILE}: controller {name!r} names no csv")
        if Path(csv).name != csv or csv.startswith("."):
            # Every file of a run folder is in it: a metrics.json naming "../x.csv" is not ours.
            raise OutputFolderError(f"{Path(folder) / METRICS_FILE}: controller {name!r}: csv "
                                    f"{csv!r} is not the name of a file in the folder")
        runs.append(ControllerRun(name, entry, read_csv(Path(folder) / csv)))
    return runs
