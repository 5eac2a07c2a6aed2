"""How much the Python layer costs: uuvtrack.run() against the CLI on the same scenario,
and one controller step() called from Python.

    PYTHONPATH=build/python /usr/bin/python3 python/bench_python.py [--repeat 7] [--steps 100000]

Prints (all wall-clock, best and median of --repeat):
- the CLI: `uuvtrack run SCENARIO --out TMP --no-plots` as a subprocess (process start,
  loading, the three runs, writing the folder), nothing subtracted;
- uuvtrack.run(SCENARIO) in this process, and run() + to_folder() (the CLI's work);
- a fresh `python3 -c "import uuvtrack; uuvtrack.run(...).to_folder(...)"` process, the
  like-for-like of the CLI process;
- the sum of the results' wall_time_s (the simulations alone, timed inside C++);
- one FdoNtsmc.step() from Python (timeit over --steps calls), and the C++ simulator's
  cost per control period (wall_time_s / control steps) to compare it with.
The CLI is $UUVTRACK_CLI, else the `uuvtrack` program of the build folder the extension
was loaded from.
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np

import uuvtrack

REPO = Path(__file__).resolve().parents[1]


def cli_path():
    env = os.environ.get("UUVTRACK_CLI")
    if env:
        return Path(env)
    return Path(uuvtrack._load_extension().__file__).resolve().parents[2] / "uuvtrack"


def line(label, best_median, reference=None):
    best, median = best_median
    text = f"  {label:<52} best {best * 1e3:8.1f} ms   median {median * 1e3:8.1f} ms"
    if reference is not None:
        text += f"   ({(best / reference[0] - 1) * 100:+.1f}% vs the CLI)"
    print(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default=str(REPO / "scenarios" / "paper" / "condition1.yaml"))
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--steps", type=int, default=100_000, help="step() calls to time")
    args = parser.parse_args()

    cli = cli_path()
    if not cli.is_file():
        sys.exit(f"bench_python: no CLI at {cli} (build it, or set UUVTRACK_CLI)")
    ext = uuvtrack._load_extension()
    print(f"uuvtrack {uuvtrack.version()} (git {uuvtrack.git_commit() or 'unknown'}), "
          f"extension {ext.__file__}\nCLI {cli}\nscenario {args.scenario}, {args.repeat} repeats, "
          f"{os.cpu_count()} CPUs, Python {sys.version.split()[0]} ({sys.executable})")

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        uuvtrack.run(args.scenario)  # warm the page cache and the allocator

        print(f"\nWhole run (all controllers of {Path(args.scenario).name}), measured in interleaved rounds:")
        results = []
        code = f"import uuvtrack; uuvtrack.run({args.scenario!r}).to_folder({str(out / 'proc')!r})"
        cases = {
            "CLI process: uuvtrack run --no-plots": lambda: subprocess.run(
                [str(cli), "run", args.scenario, "--out", str(out / "cli"), "--no-plots"],
                check=True, stdout=subprocess.DEVNULL),
            "uuvtrack.run()": lambda: results.append(uuvtrack.run(args.scenario)),
            "uuvtrack.run() + to_folder()": lambda: uuvtrack.run(args.scenario).to_folder(out / "py"),
            "python3 process: import, run(), to_folder()": lambda: subprocess.run(
                [sys.executable, "-c", code], check=True),
        }
        times = {label: [] for label in cases}
        for _ in range(args.repeat):  # one of each per round, so load from elsewhere hits all alike
            for label, fn in cases.items():
                start = time.perf_counter()
                fn()
                times[label].append(time.perf_counter() - start)
        summary = {label: (min(t), statistics.median(t)) for label, t in times.items()}
        cli_times = summary["CLI process: uuvtrack run --no-plots"]
        for label, best_median in summary.items():
            line(label, best_median, None if best_median is cli_times else cli_times)
        sims = [sum(r.wall_time_s for r in rs.values()) for rs in results]
        line("sum of wall_time_s (the simulations, in C++)", (min(sims), statistics.median(sims)), cli_times)
        per_controller = {name: min(rs[name].wall_time_s for rs in results) for name in results[0]}
        print("  wall_time_s per controller (best): " +
              ", ".join(f"{n} {t * 1e3:.1f} ms" for n, t in per_controller.items()))

    scenario = uuvtrack.load_scenario(args.scenario)
    controller = scenario.controller("fdo-ntsmc")
    inputs = (0.0, scenario.eta0, scenario.nu0, scenario.eta_d0, scenario.nu_d0, scenario.tau_d(0.0))
    lists = tuple(x.tolist() if isinstance(x, np.ndarray) else x for x in inputs)
    model = scenario.vehicle
    eta, nu, tau = scenario.eta0, scenario.nu0, np.ones(5)

    print(f"\nOne call from Python (timeit, {args.steps} calls, best of 3):")
    per_call = {}
    for label, stmt in [
        ("FdoNtsmc.step(t, eta, nu, eta_d, nu_d, tau_d), numpy (5,)", lambda: controller.step(*inputs)),
        ("FdoNtsmc.step(...), Python lists", lambda: controller.step(*lists)),
        ("Bsmc.step(...), numpy", (lambda c: lambda: c.step(*inputs))(scenario.controller("bsmc"))),
        ("VehicleModel.nu_dot(eta, nu, tau)", lambda: model.nu_dot(eta, nu, tau)),
        ("Scenario.delta(t)", lambda: scenario.delta(1.0)),
    ]:
        best = min(timeit.repeat(stmt, number=args.steps, repeat=3)) / args.steps
        per_call[label] = best
        print(f"  {label:<62} {best * 1e6:6.2f} us")
    sim_period = per_controller["fdo-ntsmc"] / scenario.control_steps
    print(f"  C++ simulator, one whole control period of FDO-NTSMC (control + RK4 of plant and "
          f"reference): {sim_period * 1e6:.2f} us")

    print("\nTargets: run() within 10% of the CLI; step() a few microseconds.")


if __name__ == "__main__":
    main()
