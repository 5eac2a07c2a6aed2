"""Figures of the real plant (docs/plant.md), drawn when a run's CSVs have its columns:

- ``fig-thruster-forces``: every thruster's force f_<name> against its limits (the vehicle's
  f_min, f_max from metrics.json), one panel per thruster, one line per controller;
- ``fig-current``: the ocean current's NED velocity vc_n, vc_e, vc_d and its speed (the same for
  every controller: the current does not depend on the vehicle);
- ``fig-wave-spectrum``: the wave elevation's spectrum as realised above the vehicle (Welch's
  periodogram of wave_elevation) beside the target S(omega) metrics.json gives
  (scenario.plant.waves.target_spectrum), with Hs = 4 sqrt(m0) of each (docs/waves.md);
- ``fig-measured-pose``: what the controller measured (x_m ... psi_m, sample-and-hold, delay,
  noise) against the true pose, one panel per DOF, one pair of lines per controller.

``uuvtrack.plots`` draws these after the paper's figures and lists them in figures.json, so
the report shows them. Columns and units: docs/output-format.md, "Real-plant columns".
"""
from pathlib import Path

import numpy as np

from uuvtrack import atomic, paper_figures, plots, style

CURRENT_COLOR = "#2b5d8a"
POSE_UNITS = {"x": "m", "y": "m", "z": "m", "phi": "rad", "theta": "rad", "psi": "rad"}
POSE_SYMBOLS = {"x": "x", "y": "y", "z": "z", "phi": r"\phi", "theta": r"\theta",
                "psi": r"\psi"}

FIGURES = [
    paper_figures.FigureSpec(
        "fig-thruster-forces", "Thruster forces",
        "Force of every thruster (N) against its limits f_min and f_max (dashed grey), one "
        "panel per thruster; the plant receives B f.", ""),
    paper_figures.FigureSpec(
        "fig-current", "Ocean current",
        "The current's velocity in NED (north, east, down) and its speed, m/s; it enters the "
        "dynamics through the velocity relative to the water.", ""),
    paper_figures.FigureSpec(
        "fig-wave-spectrum", "Wave spectrum: realised and target",
        "The spectrum of the sea surface elevation above the vehicle over the run (Welch's "
        "periodogram, Hann windows of a quarter of the record, half overlapping) beside the "
        "scenario's target spectrum, m² s against rad/s; the legend gives each one's "
        "significant height Hs = 4 √m0.", ""),
    paper_figures.FigureSpec(
        "fig-measured-pose", "Measured and true pose",
        "The pose the controller measured (thin steps: noise, sample-and-hold and delay) "
        "against the true pose (thick), per DOF and controller, over two seconds from the "
        "middle of the run.", ""),
]
NAMES = [spec.name for spec in FIGURES]


def thruster_columns(columns) -> list:
    """The f_* columns, in the CSV's order (the vehicle file's)."""
    return [c for c in columns if c.startswith("f_")]


def measured_columns(columns) -> list:
    """The pose DOFs with a measured column <dof>_m, in Fossen's order."""
    return [d for d in POSE_UNITS if f"{d}_m" in columns]


def available(columns) -> list:
    """The names of the plant figures a CSV with these columns can give."""
    columns = set(columns)
    names = []
    if thruster_columns(columns):
        names.append("fig-thruster-forces")
    if {"vc_n", "vc_e", "vc_d"} <= columns:
        names.append("fig-current")
    if "wave_elevation" in columns:
        names.append("fig-wave-spectrum")
    if measured_columns(columns):
        names.append("fig-measured-pose")
    return names


def run_columns(run) -> list:
    """The columns every controller's CSV of the run has."""
    sets = [set(c.columns) for c in run.controllers]
    if not sets:
        return []
    first = list(run.controllers[0].columns)
    return [c for c in first if all(c in s for s in sets)]


def _grid(count: int, what: str, run):
    """A figure with ``count`` panels on two columns, sharing the time axis, and a legend
    row below. Returns (figure, panels)."""
    rows = (count + 1) // 2
    figure = plots._new_figure((10, 1.9 * rows + 1.4))
    grid = figure.add_gridspec(rows, 2, left=0.08, right=0.98, top=1 - 0.5 / (1.9 * rows + 1.4),
                               bottom=1.25 / (1.9 * rows + 1.4), hspace=0.55, wspace=0.22)
    panels = [figure.add_subplot(grid[i // 2, i % 2]) for i in range(count)]
    for axes in panels[1:]:
        axes.sharex(panels[0])
    figure.suptitle(plots._title(run, what))
    return figure, panels


def _legend_below(figure, panels) -> None:
    plots._figure_legend(figure, panels, loc="lower center", ncol=4)


def _limits(run) -> dict:
    """{thruster name: (f_min, f_max)} from the scenario's plant section."""
    thrusters = ((run.scenario.get("plant") or {}).get("thrusters")) or []
    return {t.get("name"): (t.get("f_min"), t.get("f_max")) for t in thrusters}


def thruster_forces(run):
    """Every thruster's force against its limits."""
    columns = thruster_columns(run_columns(run))
    figure, panels = _grid(len(columns), "Thruster forces", run)
    limits = _limits(run)
    for i, (axes, column) in enumerate(zip(panels, columns)):
        name = column[2:]
        plots._plot_controllers(axes, run, [c.column(column) for c in run.controllers],
                                steps=True)
        bounds = limits.get(name) or limits.get(f"T{i + 1}")
        if bounds is not None:
            for value in bounds:
                if value is not None and np.isfinite(value):
                    axes.axhline(value, label=style.LIMIT.label, gid="limit",
                                 **style.LIMIT.plot_kwargs())
        plots._decorate(axes, run, f"$f_{{{name}}}$", "N")
    _legend_below(figure, panels)
    return figure


def current(run):
    """The current's NED velocity and speed (from the longest run: the same for all)."""
    reference = run.reference
    t = reference.column("t")
    series = [("vc_n", "$v_{c,N}$"), ("vc_e", "$v_{c,E}$"), ("vc_d", "$v_{c,D}$")]
    figure, panels = _grid(4, "Ocean current", run)
    look = {"color": CURRENT_COLOR, "linestyle": "-", "linewidth": 1.2}
    for axes, (column, symbol) in zip(panels, series):
        axes.plot(t, reference.column(column), label="current", gid=f"current:{column}",
                  **look)
        plots._decorate(axes, run, symbol, "m/s")
    speed = np.sqrt(sum(reference.column(c) ** 2 for c, _ in series))
    panels[3].plot(t, speed, label="current", gid="current:speed", **look)
    plots._decorate(panels[3], run, "$V_c$", "m/s")
    _legend_below(figure, panels)
    return figure


def realised_spectrum(t, elevation, segments: int = 4):
    """(omega rad/s, S m^2 s): Welch's estimate of the one-sided spectrum of a record sampled
    at a constant step (the CSV's rows): Hann windows of len/segments samples, half
    overlapping, S(omega) = S(f) / (2 pi). Empty arrays for fewer than 16 samples."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(elevation, dtype=float)
    keep = np.isfinite(x)
    t, x = t[keep], x[keep]
    if len(x) < 16:
        return np.empty(0), np.empty(0)
    dt = float(np.median(np.diff(t)))
    n = max(16, len(x) // segments)
    window = np.hanning(n)
    scale = 1.0 / (np.sum(window ** 2) / dt)  # one-sided density in m^2 / Hz, before the 2
    starts = range(0, len(x) - n + 1, n // 2)
    power = np.mean([np.abs(np.fft.rfft((x[i:i + n] - np.mean(x[i:i + n])) * window)) ** 2
                     for i in starts], axis=0) * scale
    power[1:-1] *= 2  # one-sided
    f = np.fft.rfftfreq(n, dt)
    return 2 * np.pi * f[1:], power[1:] / (2 * np.pi)


def _significant_height(omega, density) -> float:
    """4 sqrt(m0), m0 the trapezoidal integral of S over omega."""
    if len(omega) < 2:
        return float("nan")
    return 4.0 * float(np.sqrt(np.sum(0.5 * (density[1:] + density[:-1]) * np.diff(omega))))


def wave_spectrum(run):
    """The realised spectrum of wave_elevation (the longest run's) beside the target."""
    reference = run.reference
    omega, density = realised_spectrum(reference.column("t"), reference.column("wave_elevation"))
    waves = ((run.scenario.get("plant") or {}).get("waves")) or {}
    target = waves.get("target_spectrum") or {}
    figure = plots._new_figure((7.5, 4.6))
    axes = figure.add_subplot(1, 1, 1)
    band = waves.get("band") or [None, None]
    if omega.size:
        shown = omega <= (band[1] * 1.3 if band[1] else omega.max())
        axes.plot(omega[shown], density[shown], color=CURRENT_COLOR, linewidth=1.2,
                  gid="realised", label=f"realised above the vehicle "
                  f"(Hs {_significant_height(omega, density):.3g} m)")
    if target.get("omega") and target.get("S"):
        w, S = np.asarray(target["omega"], float), np.asarray(target["S"], float)
        name = waves.get("spectrum", "target")
        axes.plot(w, S, color="black", linestyle="--", linewidth=1.4, gid="target",
                  label=f"target {name} (Hs {_significant_height(w, S):.3g} m in the band; "
                  f"Hs {waves.get('Hs', float('nan')):.3g} m stated)")
    axes.set_xlabel(r"$\omega$ (rad/s)")
    axes.set_ylabel(r"$S(\omega)$ (m$^2$ s)")
    axes.set_xlim(left=0)
    axes.set_ylim(bottom=0)
    axes.grid(True, alpha=0.3)
    axes.legend(loc="upper right", fontsize="small")
    figure.suptitle(plots._title(run, "Wave spectrum: realised and target"))
    return figure


ZOOM_S = 2.0  # s: the window of fig-measured-pose, where samples and delays can be seen


def zoom_window(run) -> tuple:
    """(start, end) of the measured-pose window: ZOOM_S seconds from the middle of the run."""
    t = run.reference.column("t")
    end = float(t[-1]) if t.size else 0.0
    start = max(0.0, min(end / 2, end - ZOOM_S))
    return start, min(end, start + ZOOM_S)


def _near(true, measured, angle: bool):
    """The measurement drawn next to the truth: an angle's measurement (wrapped to
    (-pi, pi]) is moved by whole turns to the true angle's (unwrapped) branch."""
    if not angle:
        return measured
    return true + np.angle(np.exp(1j * (measured - true)))


def measured_pose(run):
    """Measured against true pose, per DOF present, in a ZOOM_S window."""
    dofs = measured_columns(run_columns(run))
    start, end = zoom_window(run)
    figure, panels = _grid(len(dofs), f"Measured and true pose, {start:g} to {end:g} s", run)
    for axes, dof in zip(panels, dofs):
        for controller in run.controllers:
            look = run.styles[controller.name]
            kwargs = look.plot_kwargs()
            t = controller.column("t")
            inside = (t >= start) & (t <= end)
            true = controller.column(dof)[inside]
            measured = _near(true, controller.column(f"{dof}_m")[inside],
                             POSE_UNITS[dof] == "rad")
            axes.plot(t[inside], true, label=f"{run.label(controller)} true",
                      gid=f"true:{controller.name}", zorder=3, **kwargs)
            thin = dict(kwargs, linewidth=0.9, alpha=0.8, linestyle="-")
            axes.plot(t[inside], measured, label=f"{run.label(controller)} measured",
                      gid=f"measured:{controller.name}", drawstyle="steps-post", zorder=2,
                      **thin)
        plots._decorate(axes, run, f"${POSE_SYMBOLS[dof]}$", POSE_UNITS[dof])
        axes.set_xlim(start, end)
    _legend_below(figure, panels)
    return figure


BUILDERS = {
    "fig-thruster-forces": thruster_forces,
    "fig-current": current,
    "fig-wave-spectrum": wave_spectrum,
    "fig-measured-pose": measured_pose,
}


def spec(name: str):
    """The FigureSpec of a plant figure."""
    return FIGURES[NAMES.index(name)]


def csv_header(path) -> list:
    """The column names of a uuvtrack CSV (after its ``#`` lines), without reading its rows."""
    with atomic.open_in_folder(path, encoding="utf-8") as f:
        line = f.readline()
        while line.startswith("#"):
            line = f.readline()
    return [name.strip() for name in line.strip().split(",") if name.strip()]


def folder_columns(folder, metrics: dict) -> list:
    """The columns every CSV of one run folder has, in the first CSV's order."""
    headers = [csv_header(Path(folder) / entry["csv"])
               for entry in metrics.get("controllers", {}).values() if entry.get("csv")]
    if not headers:
        return []
    common = set.intersection(*map(set, headers))
    return [c for c in headers[0] if c in common]


def folder_figures(folder, metrics: dict) -> list:
    """The plant figures the CSVs of one run folder can give (every CSV must have the
    columns), in FIGURES' order."""
    return available(folder_columns(folder, metrics))
