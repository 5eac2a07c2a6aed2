"""Synthetic uuvtrack output folders, laid out exactly as docs/output-format.md says.

The numbers only look like a tracking run (decaying errors, a helix to follow, the paper's
disturbance with step windows, an FDO estimate that lags the truth); they test the Python
tools, not the controllers.

    python3 python/tests/synthetic_output.py DIR [--paper]   # writes one for a look
"""
import argparse
import json
from pathlib import Path

import numpy as np

POSE = ["x", "y", "z", "theta", "psi"]
VELOCITY = ["u", "v", "w", "q", "r"]
CONTROLLERS = ("fdo-ntsmc", "ntsmc", "bsmc")
DELTA = ["0.3*cos(0.2*pi*t - pi/3)", "0.4*cos(0.4*pi*t - pi/4)", "0.6*cos(0.6*pi*t - pi/6)",
         "0.2*cos(0.2*pi*t - pi/2)", "0.3*cos(0.4*pi*t - pi/3)"]
TAU_D = ["50", "30*cos^2(0.1*pi*t)", "20*cos^2(0.1*pi*t)", "-12*cos^2(0.1*pi*t)",
         "12*cos^2(0.1*pi*t)"]
TAU_LIMITS = [250, 250, 250, 50, 50]
STEP = {"start_s": 30.0, "end_s": 40.0, "value": [5, 5, 5, 5, 5]}
GAINS = {
    "fdo-ntsmc": {"q": 7, "p": 5, "k": 2, "alpha": 0.7, "kappa": [3.6] * 5,
                  "beta1": 2.2, "beta2": 2.6, "beta3": 0.8, "L": [30] * 5},
    "ntsmc": {"q": 7, "p": 5, "k": 2, "alpha": 0.7, "kappa": [3.6] * 5},
    "bsmc": {"c1": [2] * 5, "c2": [4] * 5, "eta": [0.5] * 5},
}
# How badly each controller tracks (error ripple amplitude) and how fast errors decay (1/s).
RIPPLE = {"fdo-ntsmc": 0.002, "ntsmc": 0.05, "bsmc": 0.02}
DECAY = {"fdo-ntsmc": 1.2, "ntsmc": 0.4, "bsmc": 0.8}
METRICS = ["IAE", "ITAE", "ISE", "RMS_error", "max_abs_error_after_settling",
           "control_effort", "tau_total_variation", "max_abs_tau", "fraction_at_limit"]


def column_names() -> list:
    """Every CSV column of docs/output-format.md, in its order."""
    names = ["t"] + POSE + [f"{c}_d" for c in POSE] + VELOCITY + [f"{c}_d" for c in VELOCITY]
    for prefix in ("e", "we", "tau", "tau_cmd", "delta", "z1", "s"):
        names += [f"{prefix}_{c}" for c in POSE]
    return names


def _disturbance(t: np.ndarray, steps: list) -> np.ndarray:
    """The paper's delta(t) (rows = DOF) plus the step windows."""
    w = np.pi * np.array([0.2, 0.4, 0.6, 0.2, 0.4])[:, None]
    phase = np.pi / np.array([3, 4, 6, 2, 3])[:, None]
    amplitude = np.array([0.3, 0.4, 0.6, 0.2, 0.3])[:, None]
    delta = amplitude * np.cos(w * t - phase)
    for step in steps:
        inside = (t >= step["start_s"]) & (t < step["end_s"])
        delta[:, inside] += np.array(step["value"], dtype=float)[:, None]
    return delta


def _series(name: str, t: np.ndarray, steps: list, limits, fdo: bool, rng) -> dict:
    """All columns of one controller as arrays (rows = DOF for the 5-vectors)."""
    eta_d = np.array([1.5 * t, 10 * np.sin(0.1 * t), 0.3 * t + 2 * np.sin(0.05 * t),
                      0.1 * np.sin(0.2 * t), 0.1 * t])
    eta0_error = np.array([15, 7.2, 2.7, 0, 0])[:, None] - eta_d[:, :1]
    ripple = RIPPLE[name] * np.sin(np.outer([1, 1.3, 1.7, 0.9, 1.1], t))
    error = eta0_error * np.exp(-DECAY[name] * t) + ripple
    for step in steps if not fdo else []:
        pushed = np.clip(t - step["start_s"], 0, None) * (t < step["end_s"] + 5)
        error += 0.05 * pushed[None, :]
    nu_d = np.gradient(eta_d, t, axis=1)
    nu = nu_d + np.gradient(error, t, axis=1)
    delta = _disturbance(t, steps)
    tau_cmd = 40 * nu + 5 * delta + rng.normal(0, 2 if name == "bsmc" else 0.2, nu.shape)
    tau = tau_cmd if limits is None else np.clip(tau_cmd, -np.array(limits)[:, None],
                                                 np.array(limits)[:, None])
    z1 = delta + 0.05 * np.exp(-t) if fdo else np.full_like(delta, np.nan)
    return {"t": t, "eta": eta_d + error, "eta_d": eta_d, "nu": nu, "nu_d": nu_d, "e": error,
            "we": np.gradient(error, t, axis=1), "tau": tau, "tau_cmd": tau_cmd,
            "delta": delta, "z1": z1, "s": error + 0.1 * np.gradient(error, t, axis=1)}


def _table(series: dict) -> np.ndarray:
    """The series as CSV rows in column_names() order."""
    blocks = [series["t"][None, :], series["eta"], series["eta_d"], series["nu"], series["nu_d"]]
    blocks += [series[k] for k in ("e", "we", "tau", "tau_cmd", "delta", "z1", "s")]
    return np.vstack(blocks).T


def _metrics(series: dict, limits, fdo: bool, settling: float) -> dict:
    """The per-DOF metrics of docs/output-format.md, computed from the logged samples."""
    t, e, tau = series["t"], np.abs(series["e"]), series["tau"]
    after = t >= settling
    at_limit = (np.zeros(5) if limits is None else
                np.mean(np.abs(tau) >= np.array(limits)[:, None] * 0.999, axis=1))
    values = {
        "IAE": np.trapz(e, t), "ITAE": np.trapz(t * e, t), "ISE": np.trapz(e ** 2, t),
        "RMS_error": np.sqrt(np.mean(e ** 2, axis=1)),
        "max_abs_error_after_settling": e[:, after].max(axis=1) if after.any() else
        np.full(5, np.nan),
        "control_effort": np.trapz(np.abs(tau), t),
        "tau_total_variation": np.abs(np.diff(tau, axis=1)).sum(axis=1),
        "max_abs_tau": np.abs(tau).max(axis=1), "fraction_at_limit": at_limit,
    }
    out = {key: [float(v) for v in values[key]] for key in METRICS}
    out["fdo_rms_error"] = ([float(v) for v in np.sqrt(np.mean(
        (series["z1"] - series["delta"]) ** 2, axis=1))] if fdo else None)
    return out


def write_run_folder(folder: Path, name: str = "condition2", *, step: bool = True,
                     limits: bool = True, diverged: "str | None" = "bsmc",
                     fdo_controllers=("fdo-ntsmc",), horizon: float = 60.0,
                     decimation: int = 10, description: str = "synthetic test run",
                     divergence_cause: str = "|theta| reached 89 deg",
                     controllers=CONTROLLERS) -> dict:
    """Write one run folder (CSVs, metrics.json, metrics.md, scenario.yaml); returns the
    metrics. ``diverged`` names the controller whose run stops at 70 % of the horizon."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    plant_step = 0.001
    dt = plant_step * decimation
    steps = [STEP] if step else []
    tau_limits = TAU_LIMITS if limits else None
    rng = np.random.default_rng(7)
    scenario = {
        "name": name, "description": description, "file": f"scenarios/paper/{name}.yaml",
        "vehicle": {"name": "synthetic UUV", "file": "vehicles/synthetic.yaml",
                    "parameters": {"m": 185.0, "Iyy": 67.0, "Izz": 67.0, "Xu": -70.0}},
        "horizon_s": horizon, "plant_step_s": plant_step, "control_period_s": plant_step,
        "log_decimation": decimation, "settling_time_s": 10.0,
        "eta0": [15, 7.2, 2.7, 0, 0], "nu0": [0] * 5, "eta_d0": [0] * 5, "nu_d0": [0] * 5,
        "tau_d": TAU_D, "delta": DELTA, "step_disturbances": steps, "tau_limits": tau_limits,
        "controllers": {c: {"gains": GAINS.get(c, {"k": 1})} for c in controllers},
    }
    entries = {}
    for controller in controllers:
        end = horizon * 0.7 if controller == diverged else horizon
        t = np.round(np.arange(0.0, end + dt / 2, dt), 10)
        fdo = controller in fdo_controllers
        series = _series(controller if controller in RIPPLE else "ntsmc", t, steps,
                         tau_limits, fdo, rng)
        if controller == diverged:
            series["eta"][3] += np.exp(t - end) * 1.5
        status = "diverged" if controller == diverged else "ok"
        header = [f"# uuvtrack 0.1.0 (synthetic), scenario {scenario['file']}",
                  f"# controller {controller}, status {status}",
                  "# units: t s; x y z m; theta psi rad; u v w m/s; q r rad/s; tau N, N m"]
        np.savetxt(folder / f"{controller}.csv", _table(series), fmt="%.17g", delimiter=",",
                   header="\n".join(header) + "\n" + ",".join(column_names()), comments="")
        entries[controller] = {
            "status": status,
            "diverged_at_s": end if status == "diverged" else None,
            "divergence_cause": divergence_cause if status == "diverged" else None,
            "csv": f"{controller}.csv",
            **_metrics(series, tau_limits, fdo, scenario["settling_time_s"]),
            "wall_time_s": 0.031,
        }
    metrics = {"uuvtrack_version": "0.1.0", "git_commit": "abc1234",
               "created_utc": "2026-12-14T01:02:03Z", "scenario": scenario,
               "dofs": POSE, "controllers": entries}
    (folder / "metrics.json").write_text(json.dumps(metrics, indent=2) + "\n")
    (folder / "metrics.md").write_text(f"# {name}\n\n(synthetic)\n")
    (folder / "scenario.yaml").write_text(f"name: {name}\n")
    return metrics


def write_paper_folder(folder: Path, rows_per_second: int = 10) -> None:
    """Write a ``uuvtrack paper`` folder: condition1 (delta only), condition2 (+ step),
    condition3 (+ actuator limits, BSMC diverged), tables.md and tables.csv."""
    folder = Path(folder)
    conditions = {1: dict(step=False, limits=False, diverged=None),
                  2: dict(step=True, limits=False, diverged=None),
                  3: dict(step=False, limits=True, diverged="bsmc")}
    rows = ["table,condition,metric,dof,controller,ours,paper"]
    rng = np.random.default_rng(3)
    for n, options in conditions.items():
        metrics = write_run_folder(folder / f"condition{n}", f"condition{n}",
                                   decimation=1000 // rows_per_second, **options)
        for metric in ("IAE", "ITAE"):
            for i, dof in enumerate(POSE):
                for controller, entry in metrics["controllers"].items():
                    ours = entry[metric][i] if entry["status"] == "ok" else float("nan")
                    paper = round(entry[metric][i] * rng.uniform(0.7, 1.3), 4)
                    rows.append(f"{n},{n},{metric},{dof},{controller},{ours:.17g},{paper}")
    (folder / "tables.csv").write_text("\n".join(rows) + "\n")
    (folder / "tables.md").write_text("# Tables 1-3 (synthetic)\n")


def main() -> None:
    """Command line: write a synthetic folder to look at."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("dir", type=Path)
    parser.add_argument("--paper", action="store_true", help="a `uuvtrack paper` folder")
    args = parser.parse_args()
    if args.paper:
        write_paper_folder(args.dir)
    else:
        write_run_folder(args.dir)


if __name__ == "__main__":
    main()
