#!/usr/bin/env python3
"""Writes tests/data/pvs_remus100.json: input/output pairs of PythonVehicleSimulator's (PVS)
REMUS 100 model and hull functions, by running PVS unmodified (never imported by the project).

Usage: /usr/bin/python3 tests/data/make_pvs_remus100.py PVS_SRC_DIR > tests/data/pvs_remus100.json
with PVS_SRC_DIR the `src` folder of a checkout of
https://github.com/cybergalactic/PythonVehicleSimulator at commit
c717e073d7a839dcb5956cf20c595132f1fa249a. See tests/data/README.md.
"""
import json
import math
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
from python_vehicle_simulator.lib import gnc  # noqa: E402
from python_vehicle_simulator.vehicles.remus100 import remus100  # noqa: E402

rng = np.random.default_rng(20261220)
H = 2.0 ** 40  # sampleTime: nu + H nu_dot, exact in the scaling, so nu_dot = (out - nu) / H
D2R = math.pi / 180


def floats(a):
    return [float(x) for x in np.asarray(a, float).ravel()]


def hoerner_cases():
    ratios = [0.0, 0.0109, 0.2, 0.4933, 0.5, 0.5585, 1.0, 3.0, 4.0031, 5.0]
    ratios += floats(rng.uniform(0.0, 4.5, 10))
    return [{"B": 2.0 * r, "T": 1.0, "CY_2D": float(gnc.Hoerner(2.0 * r, 1.0))} for r in ratios]


def cross_flow_cases():
    out = []
    for _ in range(20):
        L, B, T = rng.uniform(0.5, 3.0), rng.uniform(0.05, 0.5), rng.uniform(0.05, 0.5)
        nu_r = rng.uniform(-1.5, 1.5, 6)
        out.append({"L": L, "B": B, "T": T, "nu_r": floats(nu_r),
                    "tau": floats(gnc.crossFlowDrag(L, B, T, nu_r.copy()))})
    return out


def lift_drag_cases():
    out = []
    for k in range(20):
        b, S, CD_0 = rng.uniform(0.1, 0.5), rng.uniform(0.1, 0.6), rng.uniform(0.02, 0.3)
        alpha = float(rng.uniform(-math.pi, math.pi)) if k % 2 else float(rng.uniform(-0.3, 0.3))
        U_r = float(rng.uniform(0.0, 2.5))
        out.append({"b": b, "S": S, "CD_0": CD_0, "alpha": alpha, "U_r": U_r,
                    "tau": floats(gnc.forceLiftDrag(b, S, CD_0, alpha, U_r))})
    return out


def state():
    eta = np.concatenate([rng.uniform(-50, 50, 2), rng.uniform(0, 30, 1),
                          rng.uniform(-0.5, 0.5, 2), rng.uniform(-math.pi, math.pi, 1)])
    direction = rng.normal(size=3)
    direction /= np.linalg.norm(direction)
    direction[0] = abs(direction[0]) if rng.uniform() < 0.8 else direction[0]
    speed = rng.uniform(0.0, 2.5)
    nu = np.concatenate([speed * direction, rng.uniform(-0.3, 0.3, 3)])
    return eta, nu


def dynamics_cases(n, with_actuators):
    out = []
    for k in range(n):
        eta, nu = state()
        V_c = 0.0 if k % 4 == 0 else float(rng.uniform(0.0, 0.5))
        beta_c_deg = float(rng.uniform(-180, 180))
        auv = remus100("depthHeadingAutopilot", 10, 0, 1000, V_c, beta_c_deg)
        if with_actuators:
            dmax = 15 * D2R
            n_rpm = float(rng.uniform(0, 1525)) if k % 5 else float(rng.uniform(-300, 0))
            u_actual = np.array([rng.uniform(-dmax, dmax), rng.uniform(-dmax, dmax), n_rpm])
            u_control = np.array([rng.uniform(-dmax, dmax), rng.uniform(-dmax, dmax),
                                  rng.uniform(0, 1525)])
        else:
            u_actual = np.zeros(3)
            u_control = np.zeros(3)
        nu_next, u_next = auv.dynamics(eta.copy(), nu.copy(), u_actual.copy(), u_control.copy(), H)
        out.append({"eta": floats(eta), "nu": floats(nu), "u_actual": floats(u_actual),
                    "u_control": floats(u_control), "V_c": V_c, "beta_c": float(auv.beta_c),
                    "nu_dot": floats((nu_next - nu) / H),
                    "u_actual_dot": floats((u_next - u_actual) / H)})
    return out


def autopilot_runs(runs, steps):
    """depthHeadingAutopilot over `steps` calls at random states: its outputs depend on its own
    states (reference models, integrals) and each call's eta, nu."""
    out = []
    for _ in range(runs):
        z_ref, psi_ref_deg = float(rng.uniform(0, 100)), float(rng.uniform(-180, 180))
        n_ref, h = float(rng.uniform(0, 1525)), float(rng.choice([0.02, 0.05, 0.1]))
        auv = remus100("depthHeadingAutopilot", z_ref, psi_ref_deg, n_ref, 0, 0)
        calls = []
        for _ in range(steps):
            eta, nu = state()
            u = auv.depthHeadingAutopilot(eta.copy(), nu.copy(), h)
            calls.append({"eta": floats(eta), "nu": floats(nu), "u_control": floats(u)})
        out.append({"z_ref": z_ref, "psi_ref_deg": psi_ref_deg, "n_ref": n_ref,
                    "sampleTime": h, "calls": calls})
    return out


doc = {
    "_meta": {
        "description": "Input/output pairs produced by running Fossen's PythonVehicleSimulator "
                       "(PVS) unmodified, by tests/data/make_pvs_remus100.py. Data only.",
        "source_repo": "https://github.com/cybergalactic/PythonVehicleSimulator",
        "source_commit": "c717e073d7a839dcb5956cf20c595132f1fa249a",
        "python": sys.version.split()[0],
        "numpy": np.__version__,
        "rng": "numpy.random.default_rng(20261220), draws in the order the sections appear",
        "units": "SI; angles in rad; propeller speed in rpm; eta = [x y z phi theta psi], "
                 "nu = [u v w p q r]; u_actual, u_control = [delta_r, delta_s, n]",
        "nu_dot": "remus100.dynamics(eta, nu, u_actual, u_control, sampleTime = 2^40) returns "
                  "nu + 2^40 nu_dot and u_actual + 2^40 u_actual_dot; nu_dot = (that - nu) / "
                  "2^40 (exact scaling; about 1e-16 relative error from the one rounding)",
        "floats": "Python float repr (round-trips exactly)",
    },
    "Hoerner": {"function": "gnc.Hoerner(B, T)", "cases": hoerner_cases()},
    "crossFlowDrag": {"function": "gnc.crossFlowDrag(L, B, T, nu_r)", "cases": cross_flow_cases()},
    "forceLiftDrag": {"function": "gnc.forceLiftDrag(b, S, CD_0, alpha, U_r)",
                      "cases": lift_drag_cases()},
    "hull_only": {"function": "remus100('depthHeadingAutopilot', 10, 0, 1000, V_c, beta_c_deg)"
                              ".dynamics with u_actual = u_control = 0 (hull, restoring, current)",
                  "cases": dynamics_cases(40, False)},
    "dynamics": {"function": "remus100('depthHeadingAutopilot', 10, 0, 1000, V_c, beta_c_deg)"
                             ".dynamics (fins, propeller, actuator rates)",
                 "cases": dynamics_cases(60, True)},
}
doc["depthHeadingAutopilot"] = {
    "function": "remus100('depthHeadingAutopilot', z_ref, psi_ref_deg, n_ref, 0, 0)"
                ".depthHeadingAutopilot(eta, nu, sampleTime), called in sequence on one object",
    "cases": autopilot_runs(6, 50)}
json.dump(doc, sys.stdout, indent=1)
sys.stdout.write("\n")
