"""uuvtrack from Python: trajectory-tracking control of underwater vehicles under disturbances
(FDO-NTSMC vs NTSMC vs BSMC, in the vehicle's DOF set: the paper's five, or all six), computed
by the same C++ library as the CLI.

Whole runs::

    import uuvtrack
    result = uuvtrack.run("scenarios/paper/condition1.yaml")   # or YAML text, or a dict
    result["fdo-ntsmc"].metrics["IAE"]; result["fdo-ntsmc"].eta_e  # numpy (n, N), N = 5 here
    result.to_folder("out/c1")                                   # as `uuvtrack run --out`
    tables = uuvtrack.paper(out="out/paper")                     # as `uuvtrack paper --out`

The pieces: ``VehicleModel``, ``FiniteTimeDisturbanceObserver``, ``tracking_error`` (and
``tracking_error_reference``, ``reference_sample``), the controllers ``FdoNtsmc``, ``Ntsmc``,
``Bsmc`` (or ``Controller(type, ...)``) with ``step()`` (``step_reference()`` for a geometric
reference such as a ``Trajectory``: helix, waypoints, ...), and ``load_scenario``. Vectors
have the length N of the vehicle's DOF set (its ``dofs``: 5 for the paper's vehicle, 6 for
a 6-DOF one). Errors: ``InputError`` (a ValueError) for bad input; a diverged run is a
result with ``status == "diverged"``, and ``raise_if_diverged()`` raises ``DivergedError``.

Studies (Monte Carlo draws and grids, docs/studies.md)::

    s = uuvtrack.study("studies/paper-robustness.yaml", runs=20, jobs=2)
    s.table, s.summary, s.to_folder("out/robustness"), s.to_pandas()

Tuning (NLopt, as ``uuvtrack tune``)::

    t = uuvtrack.tune("scenarios/paper/condition1.yaml", "bsmc", objective="ITAE", budget=40)
    t.best_gains, t.best_objective, t.snippet, t.to_folder("out/tune-bsmc")

Figures and reports of output folders: ``uuvtrack.plots``, ``uuvtrack.report``,
``uuvtrack.render`` (they need no C++ extension).

``uuvtrack.__version__`` is the library's version (CMake's ``project()`` version, as
``uuvtrack --version`` prints it). ``import uuvtrack`` itself imports nothing: the extension (``uuvtrack._uuvtrack``) and
numpy load on first use of a name above. See README.md, section "Python".
"""
import importlib as _importlib
import os as _os

# The names core.py provides; each is loaded on first access (PEP 562).
_CORE_NAMES = (
    "run", "paper", "load_scenario", "RunSet", "RunResult", "PaperResults", "DivergedError",
    "InputError", "Scenario", "VehicleModel", "FiniteTimeDisturbanceObserver", "TrackingError",
    "Trajectory",
    "tracking_error", "tracking_error_reference", "reference_sample", "Controller", "FdoNtsmc", "Ntsmc", "Bsmc", "make_controller",
    "controller_types", "version", "git_commit", "DOFS", "ALL_DOFS",
)
# The names studies.py provides (uuvtrack.study(...)), loaded the same way.
_STUDY_NAMES = ("study", "StudyResult")
# The names tuning.py provides (uuvtrack.tune(...)).
_TUNING_NAMES = ("tune", "Tuned")
__all__ = list(_CORE_NAMES) + list(_STUDY_NAMES) + list(_TUNING_NAMES)

_EXTENSION_HELP = (
    "uuvtrack's C++ extension (uuvtrack._uuvtrack) is not built or not found. Build it with\n"
    "  cmake -S . -B build && cmake --build build -j2\n"
    "and import the package from the build folder: PYTHONPATH=build/python /usr/bin/python3,\n"
    "or point UUVTRACK_EXTENSION_DIR at the folder that holds _uuvtrack*.so "
    "(README.md, section \"Python\").")


def _extension_dirs():
    """Folders searched for the extension besides the package's own: $UUVTRACK_EXTENSION_DIR,
    and, when this package is the source tree's python/uuvtrack, <repo>/build/python/uuvtrack."""
    dirs = []
    env = _os.environ.get("UUVTRACK_EXTENSION_DIR")
    if env:
        dirs.append(_os.path.abspath(env))
    python_dir = _os.path.dirname(_os.path.dirname(_os.path.realpath(__file__)))
    if _os.path.isfile(_os.path.join(python_dir, "CMakeLists.txt")):  # python/uuvtrack in a checkout
        build = _os.path.join(_os.path.dirname(python_dir), "build", "python", "uuvtrack")
        if _os.path.isdir(build):
            dirs.append(build)
    return dirs


def _load_extension():
    """The C++ extension module, or ImportError saying how to build it."""
    for d in _extension_dirs():
        if d not in __path__:
            __path__.append(d)  # submodule search: finds _uuvtrack*.so there
    try:
        _uuvtrack = _importlib.import_module("uuvtrack._uuvtrack")
    except ModuleNotFoundError as e:  # (an extension that is found but fails to load says why)
        if e.name != "uuvtrack._uuvtrack":
            raise
        raise ModuleNotFoundError(f"{_EXTENSION_HELP}\n(searched: {', '.join(__path__)})",
                                  name="uuvtrack._uuvtrack") from e
    return _uuvtrack


def __getattr__(name):
    if name == "__version__":  # the library's, i.e. CMake's project() version, e.g. "0.3.0"
        return _load_extension().version()
    if name in _CORE_NAMES:
        from uuvtrack import core
        return getattr(core, name)
    if name in _STUDY_NAMES:
        from uuvtrack import studies
        return getattr(studies, name)
    if name in _TUNING_NAMES:
        from uuvtrack import tuning
        return getattr(tuning, name)
    raise AttributeError(f"module 'uuvtrack' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_CORE_NAMES) | set(_STUDY_NAMES) | set(_TUNING_NAMES))
