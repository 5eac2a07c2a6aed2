"""Synthetic uuvtrack output folders, laid out exactly as docs/output-format.md says.

The numbers only look like a tracking run (decaying errors, a helix to follow, the paper's
disturbance with step windows, an FDO estimate that lags the truth); they test the Python
tools, not the controllers. Runs are in the paper's five DOF, or in any DOF set (``dofs=``,
e.g. SIX_DOF): the columns and metrics.json ``dofs`` follow it.

    python3 python/tests/synthetic_output.py DIR [--paper | --six-dof]   # writes one for a look
"""
import argparse
import json
from pathlib import Path

import numpy as np

POSE = ["x", "y", "z", "theta", "psi"]
SIX_DOF = ["x", "y", "z", "phi", "theta", "psi"]
VELOCITY_OF = {"x": "u", "y": "v", "z": "w", "phi": "p", "theta": "q", "psi": "r"}
VELOCITY = [VELOCITY_OF[d] for d in POSE]
CONTROLLERS = ("fdo-ntsmc", "ntsmc", "bsmc")
# Per DOF (the paper's values; roll as pitch): the disturbance's amplitude, frequency (x pi) and
# phase (pi / n), tau_d, the actuator limit, the desired pose, the initial pose, the ripple.
DELTA = {"x": "0.3*cos(0.2*pi*t - pi/3)", "y": "0.4*cos(0.4*pi*t - pi/4)",
         "z": "0.6*cos(0.6*pi*t - pi/6)", "phi": "0.2*cos(0.2*pi*t - pi/2)",
         "theta": "0.2*cos(0.2*pi*t - pi/2)", "psi": "0.3*cos(0.4*pi*t - pi/3)"}
DELTA_PARAMETERS = {"x": (0.3, 0.2, 3), "y": (0.4, 0.4, 4), "z": (0.6, 0.6, 6),
                    "phi": (0.2, 0.2, 2), "theta": (0.2, 0.2, 2), "psi": (0.3, 0.4, 3)}
TAU_D = {"x": "50", "y": "30*cos^2(0.1*pi*t)", "z": "20*cos^2(0.1*pi*t)",
         "phi": "0", "theta": "-12*cos^2(0.1*pi*t)", "psi": "12*cos^2(0.1*pi*t)"}
LIMITS = {"x": 250, "y": 250, "z": 250, "phi": 50, "theta": 50, "psi": 50}
DESIRED = {"x": lambda t: 1.5 * t, "y": lambda t: 10 * np.sin(0.1 * t),
           "z": lambda t: 0.3 * t + 2 * np.sin(0.05 * t), "phi": lambda t: 0.05 * np.sin(0.3 * t),
           "theta": lambda t: 0.1 * np.sin(0.2 * t), "psi": lambda t: 0.1 * t}
START = {"x": 15, "y": 7.2, "z": 2.7, "phi": 0.1, "theta": 0, "psi": 0}
RIPPLE_RATE = {"x": 1, "y": 1.3, "z": 1.7, "phi": 0.7, "theta": 0.9, "psi": 1.1}
TAU_LIMITS = [LIMITS[d] for d in POSE]
STEP = {"start_s": 30.0, "end_s": 40.0, "value": [5, 5, 5, 5, 5]}


def gains(dofs) -> dict:
    """Each controller's gains for a DOF set, as metrics.json lists them."""
    n = len(dofs)
    return {
        "fdo-ntsmc": {"q": 7, "p": 5, "k": 2, "alpha": 0.7, "kappa": [3.6] * n,
                      "beta1": 2.2, "beta2": 2.6, "beta3": 0.8, "L": [30] * n},
        "ntsmc": {"q": 7, "p": 5, "k": 2, "alpha": 0.7, "kappa": [3.6] * n},
        "bsmc": {"c1": [2] * n, "c2": [4] * n, "eta": [0.5] * n},
    }
# How badly each controller tracks (error ripple amplitude) and how fast errors decay (1/s).
RIPPLE = {"fdo-ntsmc": 0.002, "ntsmc": 0.05, "bsmc": 0.02}
DECAY = {"fdo-ntsmc": 1.2, "ntsmc": 0.4, "bsmc": 0.8}
# As metrics.json's metric_units gives them (src/simulation/metrics.cpp, per_dof_metrics).
METRIC_UNITS = {"IAE": ["m s", "rad s"], "ITAE": ["m s²", "rad s²"], "ISE": ["m² s", "rad² s"],
                "RMS_error": ["m", "rad"], "max_abs_error_after_settling": ["m", "rad"],
                "control_effort": ["N s", "N m s"], "tau_total_variation": ["N", "N m"],
                "max_abs_tau": ["N", "N m"], "fraction_at_limit": ["1", "1"],
                "fdo_rms_error": ["m/s²", "rad/s²"]}
METRICS = ["IAE", "ITAE", "ISE", "RMS_error", "max_abs_error_after_settling",
           "control_effort", "tau_total_variation", "max_abs_tau", "fraction_at_limit"]


def column_names(dofs=POSE) -> list:
    """Every CSV column of docs/output-format.md for a DOF set, in its order."""
    velocity = [VELOCITY_OF[d] for d in dofs]
    names = ["t"] + list(dofs) + [f"{c}_d" for c in dofs] + velocity + [f"{c}_d" for c in velocity]
    for prefix in ("e", "we", "tau", "tau_cmd", "delta", "z1", "s"):
        names += [f"{prefix}_{c}" for c in dofs]
    return names


def _disturbance(t: np.ndarray, steps: list, dofs=POSE) -> np.ndarray:
    """The paper's delta(t) (rows = DOF) plus the step windows."""
    amplitude, w, phase = (np.array([DELTA_PARAMETERS[d][i] for d in dofs])[:, None]
                           for i in range(3))
    delta = amplitude * np.cos(np.pi * w * t - np.pi / phase)
    for step in steps:
        inside = (t >= step["start_s"]) & (t < step["end_s"])
        delta[:, inside] += np.array(step["value"], dtype=float)[:, None]
    return delta


def _series(name: str, t: np.ndarray, steps: list, limits, fdo: bool, rng, dofs=POSE) -> dict:
    """All columns of one controller as arrays (rows = DOF for the vectors)."""
    eta_d = np.array([DESIRED[d](t) for d in dofs])
    eta0_error = np.array([START[d] for d in dofs], dtype=float)[:, None] - eta_d[:, :1]
    ripple = RIPPLE[name] * np.sin(np.outer([RIPPLE_RATE[d] for d in dofs], t))
    error = eta0_error * np.exp(-DECAY[name] * t) + ripple
    for step in steps if not fdo else []:
        pushed = np.clip(t - step["start_s"], 0, None) * (t < step["end_s"] + 5)
        error += 0.05 * pushed[None, :]
    nu_d = np.gradient(eta_d, t, axis=1)
    nu = nu_d + np.gradient(error, t, axis=1)
    delta = _disturbance(t, steps, dofs)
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
    n = len(e)
    at_limit = (np.zeros(n) if limits is None else
                np.mean(np.abs(tau) >= np.array(limits)[:, None] * 0.999, axis=1))
    values = {
        "IAE": np.trapz(e, t), "ITAE": np.trapz(t * e, t), "ISE": np.trapz(e ** 2, t),
        "RMS_error": np.sqrt(np.mean(e ** 2, axis=1)),
        "max_abs_error_after_settling": e[:, after].max(axis=1) if after.any() else
        np.full(n, np.nan),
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
                     controllers=CONTROLLERS, dofs=POSE) -> dict:
    """Write one run folder (CSVs, metrics.json, metrics.md, scenario.yaml) of a vehicle
    moving in ``dofs``; returns the metrics. ``diverged`` names the controller whose run
    stops at 70 % of the horizon."""
    dofs = list(dofs)
    n = len(dofs)
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    plant_step = 0.001
    dt = plant_step * decimation
    steps = [dict(STEP, value=[5] * n)] if step else []
    tau_limits = [LIMITS[d] for d in dofs] if limits else None
    rng = np.random.default_rng(7)
    scenario = {
        "name": name, "description": description, "file": f"scenarios/paper/{name}.yaml",
        "vehicle": {"name": "synthetic UUV", "file": "vehicles/synthetic.yaml",
                    "parameters": {"m": 185.0, "Iyy": 67.0, "Izz": 67.0, "Xu": -70.0}},
        "horizon_s": horizon, "plant_step_s": plant_step, "control_period_s": plant_step,
        "log_decimation": decimation, "settling_time_s": 10.0,
        "dofs": dofs,
        "eta0": [START[d] for d in dofs], "nu0": [0] * n, "eta_d0": [0] * n, "nu_d0": [0] * n,
        "reference": {"kind": "tau_d (Eq. 11)", "model": "synthetic UUV",
                      "model_file": "vehicles/synthetic.yaml"},
        "tau_d": [TAU_D[d] for d in dofs], "delta": [DELTA[d] for d in dofs],
        "step_disturbances": steps, "tau_limits": tau_limits,
        "controllers": {c: {"type": c if c in CONTROLLERS else "ntsmc",
                            "model": "the plant's vehicle",
                            "gains": gains(dofs).get(c, {"k": 1})} for c in controllers},
    }
    entries = {}
    for controller in controllers:
        end = horizon * 0.7 if controller == diverged else horizon
        t = np.round(np.arange(0.0, end + dt / 2, dt), 10)
        fdo = controller in fdo_controllers
        series = _series(controller if controller in RIPPLE else "ntsmc", t, steps,
                         tau_limits, fdo, rng, dofs)
        if controller == diverged:
            series["eta"][dofs.index("theta") if "theta" in dofs else -1] += np.exp(t - end) * 1.5
        status = "diverged" if controller == diverged else "ok"
        header = [f"# uuvtrack 0.1.0 (synthetic), scenario {scenario['file']}",
                  f"# controller {controller}, status {status}",
                  "# units: t s; x y z m; phi theta psi rad; u v w m/s; p q r rad/s; tau N, N m"]
        np.savetxt(folder / f"{controller}.csv", _table(series), fmt="%.17g", delimiter=",",
                   header="\n".join(header) + "\n" + ",".join(column_names(dofs)), comments="")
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
               "dofs": dofs, "controllers": entries, "metric_units": METRIC_UNITS}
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
                    # the paper's angle values are (apparently) in deg, ours in rad
                    unit = 180 / np.pi if dof in ("theta", "psi") else 1.0
                    paper = round(entry[metric][i] * unit * rng.uniform(0.7, 1.3), 4)
                    rows.append(f"{n},{n},{metric},{dof},{controller},{ours:.17g},{paper}")
    (folder / "tables.csv").write_text("\n".join(rows) + "\n")
    (folder / "tables.md").write_text("# Tables 1-3 (synthetic)\n")


def main() -> None:
    """Command line: write a synthetic folder to look at."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("dir", type=Path)
    parser.add_argument("--paper", action="store_true", help="a `uuvtrack paper` folder")
    parser.add_argument("--six-dof", action="store_true", help="a run in x y z phi theta psi")
    args = parser.parse_args()
    if args.paper:
        write_paper_folder(args.dir)
    else:
        write_run_folder(args.dir, dofs=SIX_DOF if args.six_dof else POSE)


if __name__ == "__main__":
    main()
