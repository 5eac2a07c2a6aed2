"""Gain tuning from Python: uuvtrack.tune(), the engine of ``uuvtrack tune`` (NLopt: GN_ISRES,
then LN_BOBYQA within each gain's registered bounds; docs/controllers.md, "Tuning")."""

from pathlib import Path

from uuvtrack import _load_extension, arguments
from uuvtrack.core import _staged, load_scenario

_ext = _load_extension()


class Tuned:
    """What ``uuvtrack.tune`` found for one controller.

    ``controller`` (its name) and ``type``; ``start_gains`` and ``best_gains`` (name -> (N,)
    array); ``start_objective`` and ``best_objective`` (lower is better; ``best`` is never
    worse than ``start``: without an improvement the scenario's gains are kept);
    ``parameters`` (the searched gains, e.g. ``"ntsmc.kappa"`` or ``"ntsmc.kappa[x]"``);
    ``history`` (one dict per simulation: index, stage, objective, diverged, values);
    ``methods`` (global, local); ``snippet`` (the best gains as a scenario's ``controllers:``
    entry, YAML); ``report`` (markdown). ``to_folder(path)`` writes tuned.yaml, history.csv
    and report.md, as ``uuvtrack tune --out path`` does.
    """

    def __init__(self, result):
        self._result = result
        for key in ("controller", "type", "start_gains", "best_gains", "start_objective",
                    "best_objective", "parameters", "history", "methods", "snippet", "report"):
            setattr(self, key, result[key])

    def to_folder(self, path):
        """Writes tuned.yaml, history.csv and report.md into a staging folder and swaps it in
        for ``path`` (an existing folder must be uuvtrack's). Returns the folder as a Path."""
        with _staged(path) as staging:
            (Path(staging) / ".uuvtrack-output").write_text(
                "A uuvtrack tune folder (docs/controllers.md).\n")
            (Path(staging) / "tuned.yaml").write_text(self.snippet)
            (Path(staging) / "history.csv").write_text(self._result["history_csv"])
            (Path(staging) / "report.md").write_text(self.report)
        return Path(path)

    def __repr__(self):
        return (f"<Tuned '{self.controller}' ({self.type}): objective {self.start_objective:.6g}"
                f" -> {self.best_objective:.6g} in {len(self.history)} simulations>")


def tune(scenario, controller, objective="ITAE", weights=None, effort=0.0, chattering=0.0,
         budget=100, seed=1, per_dof=False, horizon=None):
    """Tunes the gains of the scenario's controller named ``controller`` for a tracking
    objective, as ``uuvtrack tune`` does, and returns a Tuned.

    objective: "IAE", "ITAE" or "ISE", summed over the DOFs with ``weights`` (one per DOF of
    the vehicle's set; default all 1), plus ``effort`` times the control effort and
    ``chattering`` times the total variation of tau. budget: simulations in all (the
    scenario's own gains are the first). Deterministic by ``seed``. A run that diverges is a
    penalised evaluation, not an error. Integer gains (NTSMC's p and q) are fixed.
    horizon: None (the scenario's) or a time in s that replaces the scenario's horizon for the
    tuning, as the CLI's ``--horizon`` does (``--set simulation.horizon=...``: the scenario's
    own checks of a horizon apply, and the result's runs have it too).

    The GIL is released while it runs; Ctrl-C stops it between simulations
    (KeyboardInterrupt). Every argument is checked as its CLI flag is (budget 2 to 10^6,
    finite weights and penalties >= 0, seed >= 0, a list of weights, not a str); bad ones raise
    InputError (a ValueError) naming the argument, the value and what was expected.
    """
    if not isinstance(controller, str):
        raise _ext.InputError(f"tune(controller={controller!r}): expected the name of one of the "
                              "scenario's controllers (a str)")
    checked = arguments.tune_arguments(objective, weights, effort, chattering, budget, seed,
                                       per_dof, horizon)
    s = load_scenario(scenario)
    result = _ext.tune(s, controller, **checked)
    return Tuned(result)
