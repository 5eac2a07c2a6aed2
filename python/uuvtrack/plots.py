"""Figures of a uuvtrack output folder, one set per run folder, as PNG, SVG and PDF.

    python3 -m uuvtrack.plots DIR [--formats png,svg,pdf] [--labels NAME=LABEL,...]

DIR is a run folder (metrics.json + CSVs) or a ``paper`` folder (condition*/ subfolders,
each drawn). Every figure compares all controllers of the run (and the desired trajectory
where there is one), one panel per DOF of the run's DOF set (metrics.json ``dofs``: the
paper's five x y z theta psi, or all six); each folder also gets ``figures.json``, which
names the paper's figure number of every file. ``make_figures(folder)`` returns the
matplotlib Figures for inspection. Legends name each controller by its type's display name
(metrics.json ``display_name``: FDO-NTSMC, PID, Computed torque, ...) or by its own name when
it differs from its type; ``labels`` ({name: label}) replaces any of them.

No pyplot: Figures are built directly on an Agg canvas, so importing this module changes no
global matplotlib state and opens no window.
"""
import argparse
import functools
import io
import json
import multiprocessing
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from uuvtrack.dependencies import exit_for_missing_dependency

try:
    import numpy as np
    from matplotlib import rc_context
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    from uuvtrack import atomic, output_folder, paper_figures, style
except ImportError as missing:
    if __name__ == "__main__":
        exit_for_missing_dependency("uuvtrack.plots", missing)
    raise

FORMATS = ("png", "svg", "pdf")  # what can be drawn
DEFAULT_FORMATS = ("png", "svg")
CATALOG_FILE = "figures.json"
PNG_DPI = 110

# Same bytes for the same data: fixed SVG ids, no dates, DejaVu fonts drawn as paths.
RC = {
    "svg.hashsalt": "uuvtrack",
    "svg.fonttype": "path",
    "font.size": 9,
    "axes.grid": True,
    "grid.color": "#dddddd",
    "grid.linewidth": 0.6,
    "axes.titlesize": 10,
    "legend.fontsize": 9,
    "path.simplify": True,
}
METADATA = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None},
            "pdf": {"CreationDate": None, "Creator": None, "Producer": None}}

#: Fossen's six DOFs: pose name -> body-velocity name, and the TeX symbol of each pose name.
VELOCITY_OF = {"x": "u", "y": "v", "z": "w", "phi": "p", "theta": "q", "psi": "r"}
POSE_SYMBOLS = {"x": "x", "y": "y", "z": "z", "phi": r"\phi", "theta": r"\theta",
                "psi": r"\psi"}
ANGLES = ("phi", "theta", "psi")
PAPER_DOFS = output_folder.PAPER_DOFS
#: Units of a quantity per kind of DOF: (translational, rotational).
UNITS = {"pose": ("m", "rad"), "rate": ("m/s", "rad/s"), "force": ("N", "N m"),
         "acceleration": ("m/s²", "rad/s²")}
TIME_LABEL = "t (s)"
LEGEND_ROW = 0.45  # height of a legend row below an even number of panels, in panel rows


def units(kind: str, dofs) -> list:
    """The unit of a ``kind`` (a key of UNITS) for every DOF of ``dofs``."""
    translational, rotational = UNITS[kind]
    return [rotational if d in ANGLES else translational for d in dofs]


def velocity_names(dofs) -> list:
    """The body-velocity names of pose names: x y z phi theta psi -> u v w p q r."""
    return [VELOCITY_OF.get(d, d) for d in dofs]


def symbols(dofs) -> list:
    """The TeX symbols of pose names (x, \\theta, ...); unknown names as they are."""
    return [POSE_SYMBOLS.get(d, d) for d in dofs]


@dataclass(frozen=True)
class Run:
    """What every figure builder needs: the scenario, the controllers and their looks."""

    scenario: dict
    controllers: list
    styles: dict
    dofs: tuple = tuple(PAPER_DOFS)

    @property
    def velocities(self) -> list:
        """The body-velocity names of the run's DOFs (the CSV's u v w ... columns)."""
        return velocity_names(self.dofs)

    @property
    def reference(self):
        """The controller with the most samples: its desired trajectory and true disturbance
        (the same for every controller) cover the longest time."""
        return max(self.controllers, key=lambda run: len(run.column("t")))

    @property
    def step_windows(self) -> list:
        """(start, end) of every step disturbance, in s."""
        return [(w["start_s"], w["end_s"]) for w in self.scenario.get("step_disturbances") or []]

    def label(self, controller) -> str:
        """Legend label of a controller, saying when and that it diverged."""
        text = self.styles[controller.name].label
        if controller.diverged:
            at = controller.metrics.get("diverged_at_s")
            text += " (diverged)" if at is None else f" (diverged at {at:.3g} s)"
        return text


def legend_labels(scenario: dict, names, labels=None) -> dict:
    """{controller name: legend label}: ``labels`` where given, else the type's display name
    (metrics.json) for a controller named by its type, else the controller's own name."""
    entries = scenario.get("controllers") or {}
    shown = {}
    for name in names:
        entry = entries.get(name) or {}
        display = entry.get("display_name")
        shown[name] = (labels or {}).get(name) or (
            display if display and entry.get("type", name) == name else
            style.KNOWN[name].label if name in style.KNOWN else name)
    return shown


def load_run(folder: Path, labels=None) -> Run:
    """metrics.json and every CSV of one run folder; the DOFs are metrics.json's ``dofs``
    (the paper's five when it has none); ``labels`` ({name: label}) rename controllers in
    the legends."""
    metrics = output_folder.load_metrics(folder)
    controllers = output_folder.load_runs(folder, metrics)
    names = [c.name for c in controllers]
    return Run(metrics["scenario"], controllers,
               style.styles_for(names, legend_labels(metrics["scenario"], names, labels)),
               tuple(output_folder.dof_names(metrics)))


def check_labels(folder: Path, labels) -> None:
    """ValueError when ``labels`` names a controller that no run folder of ``folder`` has."""
    if not labels:
        return
    known = set()
    for run_folder in output_folder.run_folders(folder):
        known |= set(output_folder.load_metrics(run_folder)["controllers"])
    unknown = sorted(set(labels) - known)
    if unknown:
        raise ValueError(f"--labels: no controller {', '.join(map(repr, unknown))} in {folder}; "
                         f"it has: {', '.join(sorted(known))}")


def make_figures(folder: Path, names=None, labels=None) -> dict:
    """The figures ``names`` (default: all) of one run folder, by file stem
    (e.g. ``fig-trajectory-3d``), in the paper's order."""
    from uuvtrack import plant_figures  # it builds on this module's helpers

    run = load_run(folder, labels)
    plant = _column_figures(plant_figures.run_columns(run))
    with rc_context(RC):
        return {name: _builder(name)(run) for name in _figure_names(plant, run.dofs)
                if names is None or name in names}


def figure_names(folder: Path) -> list:
    """The file stems of every figure a run folder gets, in order."""
    return _figure_names(_plant_figures_of(folder), _dofs_of(folder))


def save_figures(figures: dict, folder: Path, formats=DEFAULT_FORMATS) -> list:
    """Write every figure as ``folder/NAME.FORMAT`` (atomically); returns the paths."""
    written = []
    with rc_context(RC):
        for name, figure in figures.items():
            for fmt in formats:
                buffer = io.BytesIO()
                # Cropped to what is drawn: no blank band under a legend, in any format (a
                # 3D axis's z label is not counted by matplotlib unless named).
                z_labels = [a.zaxis.label for a in figure.axes if hasattr(a, "zaxis")]
                counted = figure.get_default_bbox_extra_artists() + z_labels
                figure.savefig(buffer, format=fmt, dpi=PNG_DPI, metadata=METADATA[fmt],
                               bbox_inches="tight", pad_inches=0.08,
                               bbox_extra_artists=counted)
                path = Path(folder) / f"{name}.{fmt}"
                atomic.write_bytes(path, buffer.getvalue())
                written.append(path)
    return written


def _figure_names(plant_names=(), dofs=PAPER_DOFS) -> list:
    """The paper's figures, the top view (when the run moves in x and y), then the real
    plant's that a folder has (``plant_names``)."""
    views = [spec.name for spec in VIEW_FIGURES] if {"x", "y"} <= set(dofs) else []
    return [spec.name for spec in paper_figures.FIGURES] + views + list(plant_names)


def _dofs_of(folder: Path) -> list:
    """The DOF names of a run folder (the paper's five when it cannot be read)."""
    try:
        return output_folder.dof_names(output_folder.load_metrics(folder))
    except (OSError, ValueError):
        return list(PAPER_DOFS)


def _builder(name: str):
    """The function that draws figure ``name`` (a paper, view or plant figure)."""
    if name in BUILDERS:
        return BUILDERS[name]
    return _column_module(name).BUILDERS[name]


def _column_modules() -> tuple:
    """The modules of the figures a run gets when its CSVs have their columns: the real
    plant's (thrusters, current, waves, sensors), then a torpedo AUV's (path, depth, fins)."""
    from uuvtrack import path_figures, plant_figures
    return plant_figures, path_figures


def _column_figures(columns) -> list:
    """The names of the column-driven figures that CSVs with ``columns`` give, in order."""
    return [name for module in _column_modules() for name in module.available(columns)]


def _column_module(name: str):
    """The module that draws the column-driven figure ``name``."""
    return next(module for module in _column_modules() if name in module.BUILDERS)


def _plant_figures_of(folder: Path) -> list:
    """The real plant's and a torpedo AUV's figures the CSVs of ``folder`` have columns for."""
    from uuvtrack import plant_figures
    try:
        columns = plant_figures.folder_columns(folder, output_folder.load_metrics(folder))
    except (OSError, ValueError):  # no (readable) run folder there: the paper's figures only
        return []
    return _column_figures(columns)


def catalog(folder: Path, scenario: dict, formats=DEFAULT_FORMATS) -> dict:
    """The content of figures.json: every figure's files, title, caption, paper figure, the
    paper's caption where the paper prints one (``caption_by`` "paper"), else null
    (``caption_by`` "uuvtrack": the title and description are ours); the real plant's
    figures after the paper's, when the CSVs have their columns."""
    condition = paper_figures.condition_of(folder, scenario)
    entries = []
    specs = list(paper_figures.FIGURES)
    specs += [spec for spec in VIEW_FIGURES if spec.name in figure_names(folder)]
    specs += [next(spec for spec in _column_module(name).FIGURES if spec.name == name)
              for name in _plant_figures_of(folder)]
    for spec in specs:
        number = spec.paper_figure(condition) if spec in paper_figures.FIGURES else None
        # The paper prints a caption under some of its figures only: those are quoted, and
        # of the others the report says that the caption (title, description) is ours.
        quoted = paper_figures.paper_caption(number, spec, condition)
        entries.append({
            "name": spec.name,
            "files": {fmt: f"{spec.name}.{fmt}" for fmt in formats},
            "title": spec.title,
            "description": spec.description,
            "paper_figure": number,
            "paper_caption": quoted,
            "caption_by": "paper" if quoted else "uuvtrack",
        })
    return {"condition": condition, "figures": entries}


def write_catalog(folder: Path, formats=DEFAULT_FORMATS) -> Path:
    """Write figures.json of one run folder; returns its path."""
    scenario = output_folder.load_metrics(folder)["scenario"]
    path = Path(folder) / CATALOG_FILE
    atomic.write_text(path, json.dumps(catalog(folder, scenario, formats), indent=2) + "\n")
    return path


def render(folder: Path, formats=DEFAULT_FORMATS, jobs=None, labels=None) -> list:
    """Draw and save every figure, and figures.json, of every run folder in ``folder``
    (a run or a paper folder), with ``jobs`` processes (default: one per CPU), the legends
    renamed by ``labels`` ({controller name: label}); returns the run folders drawn."""
    folders = output_folder.run_folders(folder)
    check_labels(folder, labels)
    frozen = tuple(sorted((labels or {}).items()))
    tasks = [(run_folder, name, formats, frozen) for run_folder in folders
             for name in figure_names(run_folder)]
    jobs = min(jobs or os.cpu_count() or 1, len(tasks))
    if jobs == 1:
        for run_folder in folders:
            save_figures(make_figures(run_folder, labels=labels), run_folder, formats)
    else:
        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(jobs, mp_context=context) as pool:
            list(pool.map(_draw_task, tasks))
    for run_folder in folders:
        write_catalog(run_folder, formats)
    return folders


@functools.lru_cache(maxsize=4)
def _cached_run(folder: Path, labels: tuple) -> Run:
    """load_run, once per folder in a worker process."""
    return load_run(folder, dict(labels))


def _draw_task(task) -> None:
    """Worker: draw and save one figure of one run folder."""
    folder, name, formats, labels = task
    with rc_context(RC):
        figure = _builder(name)(_cached_run(folder, labels))
    save_figures({name: figure}, folder, formats)


# --- figure builders ------------------------------------------------------------------

def trajectory_3d(run: Run) -> Figure:
    """Paper Figs. 2/9/16: the 3D paths, z drawn downwards (depth); z = 0 for a vehicle that
    does not move in heave."""
    figure = _new_figure((8, 6))
    axes = figure.add_subplot(projection="3d")
    reference = run.reference

    def depth(controller, column):
        has_z = "z" in run.dofs
        return controller.column(column) if has_z else np.zeros_like(controller.column("t"))

    paths = [(c.column("x"), c.column("y"), depth(c, "z"), run.styles[c.name], run.label(c),
              f"controller:{c.name}") for c in run.controllers]
    desired = style.KNOWN[style.DESIRED]
    paths.append((reference.column("x_d"), reference.column("y_d"), depth(reference, "z_d"),
                  desired, desired.label, style.DESIRED))
    for x, y, z, look, label, gid in paths:
        axes.plot(x, y, z, label=label, gid=gid, **look.plot_kwargs())
        start = _first_finite(x, y, z)
        if start is not None:
            axes.plot(*([v] for v in start), marker="s" if gid == style.DESIRED else "o",
                      markersize=6, linestyle="none", color=look.color,
                      markerfacecolor="white", markeredgewidth=1.5, gid=f"start:{gid}")
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    axes.set_zlabel("z (m), depth")
    # One metre is one metre along every axis: a depth wobble looks as large as it is.
    axes.set_aspect("equal")
    axes.invert_zaxis()
    axes.set_title(_title(run, "Tracking trajectory"))
    # Below the figure (saving crops to what is drawn), where no projected tick can reach.
    _figure_legend(figure, [axes], extra=_start_markers(), loc="upper center", ncol=3,
                   anchor=(0.5, 0.02))
    figure.subplots_adjust(left=0.02, right=0.98, top=0.95, bottom=0.04)
    return figure


def top_view(run: Run) -> Figure:
    """The paths seen from above (x north, y east, equal scale): every controller's and the
    desired one, with the start points."""
    figure = _new_figure((6.5, 6.2))
    axes = figure.add_subplot()
    reference = run.reference
    desired = style.KNOWN[style.DESIRED]
    paths = [(c.column("y"), c.column("x"), run.styles[c.name], run.label(c),
              f"controller:{c.name}") for c in run.controllers]
    paths.append((reference.column("y_d"), reference.column("x_d"), desired, desired.label,
                  style.DESIRED))
    for east, north, look, label, gid in paths:
        axes.plot(east, north, label=label, gid=gid, **look.plot_kwargs())
        start = _first_finite(east, north)
        if start is not None:
            axes.plot(*([v] for v in start), marker="s" if gid == style.DESIRED else "o",
                      markersize=6, linestyle="none", color=look.color,
                      markerfacecolor="white", markeredgewidth=1.5, gid=f"start:{gid}")
    axes.set_xlabel("y (m), east")
    axes.set_ylabel("x (m), north")
    axes.set_aspect("equal", adjustable="datalim")
    axes.set_title(_title(run, "Tracking trajectory, top view"))
    _figure_legend(figure, [axes], extra=_start_markers(), loc="upper center", ncol=2,
                   anchor=(0.5, 0.0))
    figure.subplots_adjust(left=0.12, right=0.97, top=0.95, bottom=0.09)
    return figure


def _start_markers() -> list:
    """The legend entry that explains the start markers."""
    return [Line2D([], [], marker="o", linestyle="none", color="#444444",
                   markerfacecolor="white", label="start (○ vehicle, □ desired)")]


def pose(run: Run) -> Figure:
    """Paper Figs. 3/10/17: every pose component against the desired one."""
    return _time_panels(run, "Pose tracking", list(run.dofs), symbols(run.dofs),
                        units("pose", run.dofs), desired=[f"{c}_d" for c in run.dofs])


def pose_errors(run: Run) -> Figure:
    """Paper Figs. 4/11/18: pose tracking errors e = eta - eta_d."""
    return _time_panels(run, "Pose tracking errors", [f"e_{c}" for c in run.dofs],
                        [f"e_{{{s}}}" for s in symbols(run.dofs)], units("pose", run.dofs))


def control_inputs(run: Run) -> Figure:
    """Paper Figs. 5/12/19: applied control force, with the actuator limits if any."""
    return _time_panels(run, "Control inputs", [f"tau_{c}" for c in run.dofs],
                        [rf"\tau_{{{s}}}" for s in symbols(run.dofs)], units("force", run.dofs),
                        steps=True, limits=run.scenario.get("tau_limits"))


def velocities(run: Run) -> Figure:
    """Paper Figs. 6/13/20: body velocity against the desired body velocity."""
    return _time_panels(run, "Velocity tracking", run.velocities, run.velocities,
                        units("rate", run.dofs), desired=[f"{c}_d" for c in run.velocities])


def velocity_errors(run: Run) -> Figure:
    """Paper Figs. 7/14/21: body velocity error nu - nu_d."""
    figure, panels = _dof_panels(run, "Velocity tracking errors")
    rates = units("rate", run.dofs)
    for i, (axes, component) in enumerate(zip(panels, run.velocities)):
        _plot_controllers(axes, run, [c.column(component) - c.column(f"{component}_d")
                                      for c in run.controllers])
        _decorate(axes, run, f"${component} - {component}_d$", rates[i])
    _figure_legend(figure, panels)
    return figure


def _observer_truths(run: Run, observers: list) -> list:
    """(controller, its column prefix, label) of each truth line: the observer's truth
    delta_true of each observer whose CSV has it (a current, waves or a model that is not the
    plant), else the scenario's delta once (the paper's conditions, where the two agree)."""
    computed = [c for c in observers if f"delta_true_{run.dofs[0]}" in c.columns]
    if not computed:
        return [(run.reference, "delta_", r"true disturbance $\delta$")]
    if len(computed) == 1:
        return [(computed[0], "delta_true_", r"observer's truth $\delta_{true}$")]
    return [(c, "delta_true_", rf"observer's truth $\delta_{{true}}$ ({run.label(c)})")
            for c in computed]


def disturbance_observer(run: Run) -> Figure:
    """Paper Figs. 8/15/22: the disturbance the observer should see (delta_true, or delta in
    the paper's conditions) and the FDO's estimate z1."""
    figure, panels = _dof_panels(run, "Disturbance and FDO estimate")
    observers = [c for c in run.controllers
                 if any(np.isfinite(c.column(f"z1_{d}")).any() for d in run.dofs)]
    truth = style.KNOWN[style.DESIRED]
    accelerations, names = units("acceleration", run.dofs), symbols(run.dofs)
    truths = _observer_truths(run, observers)
    for i, (axes, dof) in enumerate(zip(panels, run.dofs)):
        for controller in observers:
            look = run.styles[controller.name]
            axes.plot(controller.column("t"), controller.column(f"z1_{dof}"),
                      label=f"{run.label(controller)} estimate $z_1$",
                      gid=f"controller:{controller.name}", **look.plot_kwargs())
        for controller, prefix, label in truths:
            axes.plot(controller.column("t"), controller.column(f"{prefix}{dof}"),
                      label=label, gid="delta", zorder=3, **truth.plot_kwargs())
        _decorate(axes, run, rf"$\delta_{{{names[i]}}}$", accelerations[i])
    _figure_legend(figure, panels)
    return figure


#: Figures beside the paper's, drawn when the run moves in x and y.
VIEW_FIGURES = [paper_figures.FigureSpec(
    "fig-top-view", "Tracking trajectory, top view",
    "The paths seen from above, x (north) up and y (east) to the right, on equal scales; "
    "markers show the start points.", "")]

BUILDERS = {
    "fig-trajectory-3d": trajectory_3d,
    "fig-top-view": top_view,
    "fig-pose": pose,
    "fig-pose-errors": pose_errors,
    "fig-control-inputs": control_inputs,
    "fig-velocities": velocities,
    "fig-velocity-errors": velocity_errors,
    "fig-disturbance-observer": disturbance_observer,
}


# --- layout helpers -------------------------------------------------------------------

def _new_figure(size) -> Figure:
    """An empty Figure on an Agg canvas."""
    figure = Figure(figsize=size)
    FigureCanvasAgg(figure)
    return figure


def _title(run: Run, what: str) -> str:
    """Figure title: what it shows (the scenario is named in the report and file path)."""
    return what


def _dof_panels(run: Run, what: str):
    """A Figure with one panel per DOF of the run, in its order, on a grid of two columns
    with a free cell after the last panel for the legend (five DOFs: a 3x2 grid, the sixth
    cell the legend's; six: a 3x2 grid of panels above a low legend row). Returns
    (figure, [Axes])."""
    n = len(run.dofs)
    rows = n // 2 + 1
    ratios = [1.0] * (rows - 1) + [1.0 if n % 2 else LEGEND_ROW]
    height = 8 * sum(ratios) / 3  # a panel row as high as in the paper's five-DOF figures
    scale = 8 / height  # the same margins in inches at any height
    figure = _new_figure((10, height))
    grid = figure.add_gridspec(rows, 2, left=0.08, right=0.98, top=1 - 0.08 * scale,
                               bottom=0.07 * scale, hspace=0.45, wspace=0.22,
                               height_ratios=ratios)
    panels = [figure.add_subplot(grid[i // 2, i % 2]) for i in range(n)]
    for axes in panels[1:]:
        axes.sharex(panels[0])
    figure.suptitle(_title(run, what))
    return figure, panels


def _legend_cell(panels):
    """The grid cell after the last panel (to the row's end): where the legend goes."""
    n = len(panels)
    grid = panels[0].get_gridspec()
    return grid[n // 2, n % 2:]


def _time_panels(run: Run, what: str, columns, symbols, units, desired=None,
                 steps=False, limits=None) -> Figure:
    """One panel per DOF of ``columns`` against time, one line per controller, plus the
    desired ``desired`` columns (from the reference controller) and dashed lines at
    +-``limits`` when given; ``steps`` draws values held until the next sample."""
    figure, panels = _dof_panels(run, what)
    reference = run.reference
    wanted = style.KNOWN[style.DESIRED]
    for i, axes in enumerate(panels):
        _plot_controllers(axes, run, [c.column(columns[i]) for c in run.controllers], steps)
        if desired is not None:
            axes.plot(reference.column("t"), reference.column(desired[i]), label=wanted.label,
                      gid=style.DESIRED, zorder=3, **wanted.plot_kwargs())
        if limits is not None and limits[i] is not None and np.isfinite(limits[i]):
            for value in (limits[i], -limits[i]):
                axes.axhline(value, label=style.LIMIT.label, gid="limit",
                             **style.LIMIT.plot_kwargs())
        _decorate(axes, run, f"${symbols[i]}$", units[i])
    _figure_legend(figure, panels)
    return figure


def _plot_controllers(axes, run: Run, series: list, steps=False) -> None:
    """Every controller's time series (``series``, in run order) in its fixed style. The
    roughest curve lies lowest, so a chattering one cannot hide the smooth ones."""
    roughness = [np.nansum(np.abs(np.diff(values))) for values in series]
    layer = {i: rank for rank, i in enumerate(np.argsort(roughness, kind="stable")[::-1])}
    for i, (controller, values) in enumerate(zip(run.controllers, series)):
        axes.plot(controller.column("t"), values, label=run.label(controller),
                  gid=f"controller:{controller.name}", zorder=2 + 0.1 * layer[i],
                  drawstyle="steps-post" if steps else "default",
                  **run.styles[controller.name].plot_kwargs())


def _decorate(axes, run: Run, symbol: str, unit: str) -> None:
    """Axis labels with units, time range of the scenario, shaded step windows."""
    axes.set_xlabel(TIME_LABEL)
    axes.set_ylabel(f"{symbol} ({unit})")
    for start, end in run.step_windows:
        axes.axvspan(start, end, color=style.STEP_WINDOW_COLOR, alpha=0.35, linewidth=0,
                     zorder=0, label="step disturbance")
    horizon = run.scenario.get("horizon_s")
    if horizon:
        axes.set_xlim(0, horizon)


def _figure_legend(figure: Figure, panels, extra=(), loc=None, ncol=1, anchor=None) -> None:
    """One legend for the whole figure: every distinct label of the panels, in order, in
    the free cell after the last panel (or at ``loc``, of the point ``anchor`` in figure
    coordinates when given)."""
    handles, labels = [], []
    for axes in panels:
        for handle, label in zip(*axes.get_legend_handles_labels()):
            if label not in labels:
                handles.append(handle)
                labels.append(label)
    handles += list(extra)
    labels += [h.get_label() for h in extra]
    if loc is None:
        cell = _legend_cell(panels).get_position(figure)
        wide = len(panels) % 2 == 0  # a whole row below the panels: the labels side by side
        # A row below the panels: the legend at its top, right under the panels (the figure
        # is cropped below it when saved); the free sixth cell: the legend in its middle.
        figure.legend(handles, labels, loc="upper center" if wide else "center",
                      bbox_to_anchor=cell.bounds, bbox_transform=figure.transFigure,
                      frameon=False, handlelength=3.5, ncol=min(len(labels), 3) if wide else 1)
    else:
        placed = {} if anchor is None else {"bbox_to_anchor": anchor,
                                            "bbox_transform": figure.transFigure}
        figure.legend(handles, labels, loc=loc, ncol=ncol, frameon=False, handlelength=3.5,
                      **placed)


def _first_finite(*series):
    """The first sample at which every series is finite, as a tuple, or None."""
    finite = np.all([np.isfinite(s) for s in series], axis=0)
    indices = np.flatnonzero(finite)
    return None if indices.size == 0 else tuple(s[indices[0]] for s in series)


# --- command line ---------------------------------------------------------------------

def parse_formats(text: str) -> tuple:
    """``png,svg`` -> ("png", "svg"); raises ValueError for an unknown format."""
    formats = tuple(f.strip().lower() for f in text.split(",") if f.strip())
    unknown = [f for f in formats if f not in FORMATS]
    if unknown or not formats:
        raise ValueError(f"unknown figure format(s) {unknown or text!r}; choose from "
                         f"{', '.join(FORMATS)}")
    return formats


def main(argv=None) -> int:
    """Command line: draw the figures of DIR, print a one-line summary."""
    parser = argparse.ArgumentParser(prog="python3 -m uuvtrack.plots", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=Path, help="output folder of `uuvtrack run` or `paper`")
    parser.add_argument("--formats", default=",".join(DEFAULT_FORMATS),
                        help="comma-separated figure formats: png, svg, pdf (default: png,svg)")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    try:
        folders = render(args.dir, parse_formats(args.formats))
    except (OSError, ValueError) as error:
        print(f"uuvtrack.plots: error: {error}", file=sys.stderr)
        return 1
    print(f"figures: {sum(len(figure_names(f)) for f in folders)} in {len(folders)} "
          f"folder(s), {time.perf_counter() - started:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
