"""Studies from Python: ``uuvtrack.study(...)``, computed by the C++ library exactly as
``uuvtrack study`` computes them (docs/studies.md).

    import uuvtrack
    s = uuvtrack.study("studies/paper-robustness.yaml", runs=20, jobs=2,
                       set=["simulation.horizon=20"])
    s.table["ITAE_x"][s.table["controller"] == "fdo-ntsmc"]   # numpy structured array
    s.summary["grid_points"][0]["comparisons"]                 # summary.json as a dict
    s.to_folder("out/robustness")                              # runs.csv, summary.*, ...
    s.to_pandas()                                              # when pandas is present

The study runs in C++ on ``jobs`` threads with the GIL released; Ctrl-C stops it (the runs in
progress finish) and raises KeyboardInterrupt.
"""
import csv
import json
import os
import shutil
import sys
import tempfile
import time
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from uuvtrack import _load_extension, arguments
from uuvtrack.dependencies import optional_import

_ext = _load_extension()

# A study folder's marker (output_folder.h: kOutputMarker, kStudyMarkerText) and lock file.
_MARKER = ".uuvtrack-output"
_STUDY_MARKER_TEXT = "A uuvtrack study folder (docs/studies.md).\n"
_LOCK = ".uuvtrack-lock"


def _is_study_folder(path: Path) -> bool:
    """Whether the folder's marker says it is a study's (not a symlink, not another kind)."""
    marker = Path(path) / _MARKER
    if marker.is_symlink() or not marker.is_file():
        return False
    return marker.read_bytes()[:256] == _STUDY_MARKER_TEXT.encode()


# Columns of runs.csv that are not floating-point numbers.
_INTEGER_COLUMNS = ("index", "grid_point")
_TEXT_COLUMNS = ("controller", "status")


class StudyResult:
    """A finished study: ``table`` (runs.csv as a numpy structured array, one record per run
    index and controller, NaN where a metric does not apply), ``summary`` (summary.json),
    ``study`` (study.json: the study as resolved), ``counts`` (rows written, skipped,
    diverged, wall time) and the folder it lives in (``folder``)."""

    def __init__(self, folder: Path, counts: dict, temporary=None):
        self.folder = Path(folder)
        self.counts = counts
        self._temporary = temporary  # keeps a temporary folder alive as long as the result
        self.study = json.loads((self.folder / "study.json").read_text())
        self.summary = json.loads((self.folder / "summary.json").read_text())
        self.table = read_runs_csv(self.folder / "runs.csv")

    def to_pandas(self):
        """The table as a pandas DataFrame (ImportError naming python3-pandas when pandas is
        missing)."""
        pandas = optional_import("pandas", "StudyResult.to_pandas()")
        return pandas.DataFrame.from_records(self.table)

    def to_folder(self, path) -> Path:
        """Copy the study's files (as `uuvtrack study --out` writes them) to ``path``: a new
        folder, an empty one or an earlier study's folder, which is then replaced as a whole
        (the copy is made beside it and swapped in). Any other folder (a user's files, the
        output of `uuvtrack run`) raises InputError and is left as it was."""
        path = Path(path)
        if path.exists() or path.is_symlink():
            if path.resolve() == self.folder.resolve():
                return path
            if not path.is_dir():
                raise _ext.InputError(f"to_folder {path}: exists and is not a directory")
            if any(path.iterdir()) and not _is_study_folder(path):
                raise _ext.InputError(
                    f"to_folder {path}: exists, is not empty and is not a study's folder (its "
                    f"{_MARKER} file is missing or names another kind): refusing to replace it; "
                    "expected a new folder, an empty one or an earlier study's")
        path.parent.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.uuvtrack-staging-"))
        try:
            for item in self.folder.iterdir():
                if item.name == _LOCK:
                    continue
                if item.is_dir() and not item.is_symlink():
                    shutil.copytree(item, staging / item.name, symlinks=True)
                elif item.is_file() and not item.is_symlink():
                    shutil.copy2(item, staging / item.name)
            os.chmod(staging, 0o755)  # mkdtemp gives 0700
            if path.is_dir():
                old = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.uuvtrack-old-"))
                os.rename(path, old / "folder")
                os.rename(staging, path)
                shutil.rmtree(old, ignore_errors=True)
            else:
                os.rename(staging, path)
        except BaseException:
            shutil.rmtree(staging, ignore_errors=True)
            raise
        return path

    def __repr__(self):
        return (f"StudyResult({self.study['study_file']!r}, {len(self.table)} rows, "
                f"controllers {self.study['controllers']})")


def read_runs_csv(path) -> np.ndarray:
    """runs.csv as a structured array: index and grid_point int64, controller and status
    text, every other column float64 (empty fields NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]

    def kind(name):
        if name in _INTEGER_COLUMNS:
            return np.int64
        if name in _TEXT_COLUMNS:
            width = max([len(r[header.index(name)]) for r in body] + [1])
            return f"U{width}"
        return np.float64

    dtype = np.dtype([(name, kind(name)) for name in header])
    records = []
    for r in body:
        records.append(tuple(
            int(v) if dtype[i] == np.int64 else
            (v if dtype[i].kind == "U" else (float(v) if v else np.nan))
            for i, v in enumerate(r)))
    return np.array(records, dtype=dtype)


def _study_text(study_or_dict):
    """(text, origin, base_dir) of a study given as a path, YAML text or a dict."""
    if isinstance(study_or_dict, Mapping):
        return json.dumps(dict(study_or_dict)), "<dict>", Path.cwd()
    if isinstance(study_or_dict, os.PathLike) or (
            isinstance(study_or_dict, str) and "\n" not in study_or_dict
            and study_or_dict.strip().endswith((".yaml", ".yml", ".json"))):
        path = Path(study_or_dict)
        try:
            text = path.read_text()
        except OSError as error:
            raise _ext.InputError(f"{path}: cannot read the study file: {error.strerror}") from None
        return text, str(path), path.parent
    if isinstance(study_or_dict, str):
        return study_or_dict, "<string>", Path.cwd()
    raise TypeError("study(): expected a study file path, YAML text or a dict, got "
                    f"{type(study_or_dict).__name__}")


def _terminal_progress():
    """The CLI's progress line on stderr when it is a terminal (else None): runs done, rate,
    ETA, at most five times a second."""
    if not (hasattr(sys.stderr, "isatty") and sys.stderr.isatty()):
        return None
    last = [0.0]

    def show(done, total, elapsed_s):
        now = time.monotonic()
        if done < total and now - last[0] < 0.2:
            return
        last[0] = now
        rate = done / elapsed_s if elapsed_s > 0 else 0.0
        eta = (total - done) / rate if rate > 0 else 0.0
        percent = 100.0 * done / total if total else 100.0
        end = "\n" if done == total else ""
        sys.stderr.write(f"\r\x1b[Kstudy: {done}/{total} runs ({percent:.0f} %), {rate:.1f} runs/s, "
                         f"ETA {eta:.0f} s{end}")
        sys.stderr.flush()
    return show


def study(study_or_dict, runs=None, seed=None, jobs=1, controllers=None, set=None, out=None,
          bootstrap=1000, resume=False, keep_logs=0, progress=None) -> StudyResult:
    """Run a study (a file path, YAML text or a dict; its ``scenario:`` path is relative to the
    file, or to the working folder for text and dicts) and return a StudyResult.

    ``runs``, ``seed``, ``controllers`` (a list of names) and ``set`` (a list of
    "KEY=VALUE") override the study as on the command line; ``jobs`` threads share the runs
    (the results do not depend on it). ``out``: the output folder (default a temporary one,
    removed with the result; ``to_folder()`` copies it). ``bootstrap`` resamples and
    ``keep_logs`` as the CLI's --bootstrap and --keep-logs.

    Every argument is checked as its CLI flag is, with the same limits (runs >= 1, jobs 1 to
    1024, bootstrap 200 to 10^6, keep_logs 0 to 1000, seed >= 0; a list where the CLI repeats a
    flag: a str alone is refused, not read letter by letter); numpy integers are accepted. Bad
    input raises InputError naming the argument, the value and what was expected.

    ``progress``: None shows the CLI's progress line on stderr when it is a terminal; False
    shows nothing; a callable is called as ``progress(done, total, elapsed_s)`` (run indices
    done and to do in this call, seconds since the start) on the calling thread as runs
    finish, and once at the end. An exception it raises stops the study as Ctrl-C does.

    ``controllers`` may also be a dict ``{name: None or controller}``: None entries select the
    study's controllers (no None entry: all of them), and an object with ``compute(error) ->
    tau`` (see ``uuvtrack.run``) is a Python controller run in every run after them, with the
    base scenario's vehicle as its model; it is reset() before each run. The C++ controllers
    run on ``jobs`` worker threads and the Python ones on the calling thread, one run after
    another; the rows are those of any ``jobs``."""
    if progress is None:
        progress = _terminal_progress()
    elif progress is False:
        progress = None
    elif not callable(progress):
        raise _ext.InputError(f"study(progress={progress!r}): expected None, False or a callable "
                              "progress(done, total, elapsed_s)")
    custom = []
    if isinstance(controllers, Mapping):
        custom = [(name, c) for name, c in controllers.items() if c is not None]
        controllers = [name for name, c in controllers.items() if c is None]
    checked = arguments.study_arguments(runs, seed, jobs, controllers, set, bootstrap, resume,
                                        keep_logs)
    text, origin, base_dir = _study_text(study_or_dict)
    temporary = None
    if out is None:
        temporary = tempfile.TemporaryDirectory(prefix="uuvtrack-study-")
        out = Path(temporary.name) / "study"
    counts = _ext.run_study(text, origin, Path(base_dir), Path(out), runs=checked["runs"] or 0,
                            seed=checked["seed"], jobs=checked["jobs"],
                            controllers=[str(c) for c in checked["controllers"] or []],
                            sets=[str(a) for a in checked["sets"]],
                            resamples=checked["bootstrap"], resume=checked["resume"],
                            keep_logs=checked["keep_logs"], custom=custom, progress=progress)
    return StudyResult(out, counts, temporary)
