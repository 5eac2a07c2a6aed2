"""The arguments of uuvtrack.study() and uuvtrack.tune(), checked as the CLI checks its flags:
the same limits (the C++ library's, ``_uuvtrack.STUDY_LIMITS``), and an InputError that names
the argument, the value and what was expected. numpy scalars count as numbers; a bool is not a
number, and a str is not a list of names (it would be iterated letter by letter)."""
import math
import numbers
import operator

from uuvtrack import _load_extension

_ext = _load_extension()
LIMITS = _ext.STUDY_LIMITS


def _fail(function, name, value, expected):
    raise _ext.InputError(f"{function}({name}={value!r}): expected {expected}")


def whole(function, name, value, low, high=None, expected=None):
    """``value`` as an int in [low, high] (a Python or numpy integer, or a float that is one)."""
    what = expected or (f"a whole number from {low} to {high}" if high is not None
                        else f"a whole number >= {low}")
    if isinstance(value, bool):
        _fail(function, name, value, what)
    try:
        number = operator.index(value)
    except TypeError:
        if isinstance(value, numbers.Real) and math.isfinite(value) and float(value).is_integer():
            number = int(value)
        else:
            _fail(function, name, value, what)
    if number < low or (high is not None and number > high):
        _fail(function, name, value, what)
    return number


def optional_whole(function, name, value, low, high=None, expected=None):
    """None, or whole()."""
    return None if value is None else whole(function, name, value, low, high, expected)


def weight(function, name, value):
    """A finite number >= 0 (a penalty weight)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value) \
            or value < 0:
        _fail(function, name, value, "a finite number >= 0")
    return float(value)


def flag(function, name, value):
    """True or False (numpy's bool too); 'yes' or 1 is refused."""
    if value is True or value is False or type(value).__name__ == "bool_":
        return bool(value)
    _fail(function, name, value, "True or False")


def names(function, name, value, example):
    """None, or a list (tuple, ...) of str; a str alone is refused, not iterated."""
    if value is None:
        return []
    if isinstance(value, (str, bytes)):
        _fail(function, name, value, f"a list of strings, e.g. [{example!r}]")
    try:
        items = list(value)
    except TypeError:
        _fail(function, name, value, f"a list of strings, e.g. [{example!r}]")
    for item in items:
        if not isinstance(item, str):
            _fail(function, name, value, f"a list of strings, e.g. [{example!r}]; got a "
                                         f"{type(item).__name__} in it")
    return items


def study_arguments(runs, seed, jobs, controllers, sets, bootstrap, resume, keep_logs):
    """The checked arguments of study() (controllers as a list of names, or a mapping)."""
    f = "study"
    checked = {
        "runs": optional_whole(f, "runs", runs, 1, LIMITS["runs_max"]),
        "seed": optional_whole(f, "seed", seed, 0, 2**64 - 1),
        "jobs": whole(f, "jobs", jobs, 1, LIMITS["jobs"],
                      f"a number of threads from 1 to {LIMITS['jobs']}"),
        "sets": names(f, "set", sets, "simulation.horizon=20"),
        "bootstrap": whole(f, "bootstrap", bootstrap, LIMITS["bootstrap_min"],
                           LIMITS["bootstrap_max"],
                           f"a number of resamples from {LIMITS['bootstrap_min']} to "
                           f"{LIMITS['bootstrap_max']}"),
        "resume": flag(f, "resume", resume),
        "keep_logs": whole(f, "keep_logs", keep_logs, 0, LIMITS["keep_logs_max"],
                           f"a number of runs from 0 to {LIMITS['keep_logs_max']}"),
    }
    if controllers is not None and not hasattr(controllers, "items"):
        controllers = names(f, "controllers", controllers, "fdo-ntsmc")
    checked["controllers"] = controllers
    return checked


def tune_arguments(objective, weights, effort, chattering, budget, seed, per_dof, horizon=None):
    """The checked arguments of tune() (weights as a list of floats or None)."""
    f = "tune"
    if horizon is not None and (isinstance(horizon, bool) or not isinstance(horizon, numbers.Real)
                                or not math.isfinite(horizon) or horizon <= 0):
        _fail(f, "horizon", horizon, "None or a positive time in s")
    if not isinstance(objective, str):
        _fail(f, "objective", objective, "'IAE', 'ITAE' or 'ISE'")
    if weights is not None:
        if isinstance(weights, (str, bytes)) or not hasattr(weights, "__iter__"):
            _fail(f, "weights", weights, "a list of numbers >= 0, one per DOF")
        weights = [weight(f, f"weights[{k}]", w) for k, w in enumerate(weights)]
    return {
        "objective": objective,
        "weights": weights,
        "effort": weight(f, "effort", effort),
        "chattering": weight(f, "chattering", chattering),
        "budget": whole(f, "budget", budget, 2, LIMITS["tune_budget_max"],
                        f"a number of simulations from 2 to {LIMITS['tune_budget_max']}"),
        "seed": whole(f, "seed", seed, 0, 2**32 - 1),
        "per_dof": flag(f, "per_dof", per_dof),
        "horizon": None if horizon is None else float(horizon),
    }
