"""Figures of a torpedo AUV's run (docs/auv.md), drawn when its CSVs have the columns:

- ``fig-path-top-view``: the path seen from above (north up, east right, equal scales): its
  legs and numbered waypoints, the circle of acceptance around every waypoint the vehicle
  switches at, and every controller's track (columns ``cross_track``: a path run);
- ``fig-path-errors``: the cross-track error y_e and the vertical-track error z - z_path over
  time, the leg switches marked (a path run);
- ``fig-auv-depth``: the depth z against its reference z_d, and the pitch theta against the
  depth loop's theta_d (a torpedo AUV: columns ``n`` and ``n_cmd``);
- ``fig-fins-rpm``: every fin's deflection (deg) and the propeller's rpm, each against its
  command and its limits (the rpm's upper one only) (a torpedo AUV).

The waypoints, the acceptance radius and the actuators' limits come from metrics.json
(``scenario.reference`` and ``scenario.vehicle.actuators``, docs/output-format.md); a folder
without them gets the tracks and time series only. ``uuvtrack.plots`` draws these after the
real plant's figures and lists them in figures.json.
"""
import numpy as np
from matplotlib.patches import Circle

from uuvtrack import paper_figures, plant_figures, plots, style

WAYPOINT_COLOR = "#444444"
CIRCLE_COLOR = "#888888"
SWITCH_COLOR = "#bbbbbb"

FIGURES = [
    paper_figures.FigureSpec(
        "fig-path-top-view", "Path following, top view",
        "The path's legs and numbered waypoints, the circle of acceptance (radius R) around "
        "every waypoint the guidance switches at, and each controller's track, seen from "
        "above: x (north) up, y (east) to the right, on equal scales. The view frames the "
        "path and the tracks until the last waypoint is reached; the last leg's extension "
        "followed after it runs out of the frame.", ""),
    paper_figures.FigureSpec(
        "fig-path-errors", "Cross-track and vertical-track errors",
        "The cross-track error y_e (m, > 0 right of the path looking along it) and the "
        "vertical-track error z - z_path (m, > 0 below the path) over time; the thin grey "
        "lines mark the switches to the next leg.", ""),
    paper_figures.FigureSpec(
        "fig-auv-depth", "Depth and pitch",
        "The depth z (m, down) against its reference z_d (the path's depth, or the "
        "setpoint's), and the pitch theta against the depth loop's pitch reference theta_d "
        "(rad; with several controllers, each one's own, dotted in its colour).", ""),
    paper_figures.FigureSpec(
        "fig-fins-rpm", "Fins and propeller",
        "Every fin's deflection (deg) and the propeller's speed (rpm), each against its "
        "command (thin steps) and its limits (dashed grey; the rpm's upper one).", ""),
]
NAMES = [spec.name for spec in FIGURES]
PATH_COLUMNS = {"x", "y", "cross_track", "vertical_track", "leg"}


def actuator_columns(columns) -> list:
    """The actuators' state columns, in the CSV's order: every ``delta_<fin>`` and ``n`` that
    has its command ``<column>_cmd`` beside it (the disturbance's delta_x ... have none)."""
    columns = list(columns)
    present = set(columns)
    return [c for c in columns if (c == "n" or c.startswith("delta_")) and f"{c}_cmd" in present]


def available(columns) -> list:
    """The names of the AUV figures a CSV with these columns can give."""
    columns = set(columns)
    names = []
    if PATH_COLUMNS <= columns:
        names += ["fig-path-top-view", "fig-path-errors"]
    if {"n", "n_cmd"} <= columns:
        if {"z", "z_d", "theta", "theta_d"} <= columns:
            names.append("fig-auv-depth")
        names.append("fig-fins-rpm")
    return names


def path_of(run) -> dict:
    """metrics.json's ``scenario.reference`` when it is a path, else {}."""
    reference = run.scenario.get("reference") or {}
    return reference if reference.get("kind") == "path" else {}


def _start_marker(axes, east, north, look, gid) -> None:
    start = plots._first_finite(east, north)
    if start is not None:
        axes.plot([start[0]], [start[1]], marker="o", markersize=6, linestyle="none",
                  color=look.color, markerfacecolor="white", markeredgewidth=1.5, gid=gid)


def completion_time(run, controller) -> float:
    """When the controller's run reached the last waypoint (metrics.json
    ``controllers.NAME.auv.path.time_to_complete_s``), else its last sample's time."""
    path = (controller.metrics.get("auv") or {}).get("path") or {}
    done = path.get("time_to_complete_s")
    t = controller.column("t")
    return float(done) if done is not None else (float(t[-1]) if t.size else 0.0)


def view_limits(run, waypoints, radius: float):
    """((east min, max), (north min, max)) of the top view: the waypoints and their circles
    and every track up to the path's end, with a margin; the leg's extension a vehicle follows
    after the last waypoint is left outside. (None, None) when there is nothing to frame."""
    east, north = [], []
    if len(waypoints):
        east += [waypoints[:, 1].min() - radius, waypoints[:, 1].max() + radius]
        north += [waypoints[:, 0].min() - radius, waypoints[:, 0].max() + radius]
    for controller in run.controllers:
        until = controller.column("t") <= completion_time(run, controller)
        e, n = controller.column("y")[until], controller.column("x")[until]
        keep = np.isfinite(e) & np.isfinite(n)
        if keep.any():
            east += [e[keep].min(), e[keep].max()]
            north += [n[keep].min(), n[keep].max()]
    if not east:
        return None, None
    margin = 0.05 * max(max(east) - min(east), max(north) - min(north), 1.0)
    return ((min(east) - margin, max(east) + margin),
            (min(north) - margin, max(north) + margin))


def path_top_view(run):
    """The legs, waypoints and circles of acceptance, and every controller's track."""
    figure = plots._new_figure((6.5, 6.2))
    axes = figure.add_subplot()
    path = path_of(run)
    waypoints = np.asarray(path.get("waypoints") or np.empty((0, 3)), dtype=float)
    radius = path.get("acceptance_radius_m")
    if len(waypoints):
        legs = style.KNOWN[style.DESIRED]
        axes.plot(waypoints[:, 1], waypoints[:, 0], label="path (legs)", gid="legs", zorder=2,
                  **legs.plot_kwargs())
        axes.plot(waypoints[:, 1], waypoints[:, 0], marker="s", markersize=5,
                  linestyle="none", color=WAYPOINT_COLOR, label="waypoints", gid="waypoints",
                  zorder=4)
        for i, (north, east, _) in enumerate(waypoints):
            axes.annotate(str(i), (east, north), xytext=(5, 5), textcoords="offset points",
                          fontsize=8, color=WAYPOINT_COLOR)
    if len(waypoints) and radius:
        switching = path.get("switching", "circle")
        label = (f"circle of acceptance, R = {radius:g} m" if switching == "circle" else
                 f"switching distance R = {radius:g} m (along track)")
        for i, (north, east, _) in enumerate(waypoints[1:], start=1):
            axes.add_patch(Circle((east, north), radius, fill=False, edgecolor=CIRCLE_COLOR,
                                  linestyle=(0, (4, 2)), linewidth=0.9, gid=f"acceptance:{i}",
                                  label=label if i == 1 else None))
    for controller in run.controllers:
        look = run.styles[controller.name]
        east, north = controller.column("y"), controller.column("x")
        axes.plot(east, north, label=run.label(controller), gid=f"track:{controller.name}",
                  zorder=3, **look.plot_kwargs())
        _start_marker(axes, east, north, look, f"start:{controller.name}")
    axes.set_xlabel("y (m), east")
    axes.set_ylabel("x (m), north")
    east_range, north_range = view_limits(run, waypoints, radius or 0.0)
    if east_range is not None:
        axes.set_xlim(*east_range)
        axes.set_ylim(*north_range)
    axes.set_aspect("equal", adjustable="datalim")
    axes.set_title(plots._title(run, "Path following, top view"))
    start = [plots.Line2D([], [], marker="o", linestyle="none", color="#444444",
                          markerfacecolor="white", label="start")]
    plots._figure_legend(figure, [axes], extra=start, loc="upper center", ncol=2,
                         anchor=(0.5, 0.0))
    figure.subplots_adjust(left=0.12, right=0.97, top=0.95, bottom=0.09)
    return figure


def leg_switches(controller) -> np.ndarray:
    """The times (s) at which the active leg changes in a controller's CSV."""
    leg = controller.column("leg")
    changed = np.flatnonzero(np.diff(leg) != 0) + 1
    return controller.column("t")[changed]


def _stacked(count: int, what: str, run, height=2.4):
    """A figure with ``count`` panels in one column, sharing the time axis."""
    figure = plots._new_figure((9, height * count + 1.2))
    total = height * count + 1.2
    grid = figure.add_gridspec(count, 1, left=0.09, right=0.98, top=1 - 0.45 / total,
                               bottom=1.1 / total, hspace=0.35)
    panels = [figure.add_subplot(grid[i, 0]) for i in range(count)]
    for axes in panels[1:]:
        axes.sharex(panels[0])
    figure.suptitle(plots._title(run, what))
    return figure, panels


def path_errors(run):
    """y_e and z - z_path over time, the reference controller's leg switches marked."""
    figure, panels = _stacked(2, "Cross-track and vertical-track errors", run)
    for axes, column, symbol in zip(panels, ("cross_track", "vertical_track"),
                                    ("y_e", "z - z_{path}")):
        for t in leg_switches(run.reference):
            axes.axvline(t, color=SWITCH_COLOR, linewidth=0.8, zorder=1, gid="leg-switch",
                         label="next leg")
        axes.axhline(0.0, color="#000000", linewidth=0.6, zorder=1)
        plots._plot_controllers(axes, run, [c.column(column) for c in run.controllers])
        plots._decorate(axes, run, f"${symbol}$", "m")
    plant_figures._legend_below(figure, panels)
    return figure


def depth(run):
    """z against z_d (depth drawn down), theta against theta_d."""
    figure, panels = _stacked(2, "Depth and pitch", run)
    wanted = style.KNOWN[style.DESIRED]
    reference = run.reference
    for axes, column in zip(panels, ("z", "theta")):
        plots._plot_controllers(axes, run, [c.column(column) for c in run.controllers])
    # The path's depth is every controller's; theta_d is each one's own depth loop's.
    panels[0].plot(reference.column("t"), reference.column("z_d"), label=wanted.label,
                   gid=style.DESIRED, zorder=3, **wanted.plot_kwargs())
    if len(run.controllers) == 1:
        panels[1].plot(reference.column("t"), reference.column("theta_d"), label=wanted.label,
                       gid=style.DESIRED, zorder=3, **wanted.plot_kwargs())
    else:
        for controller in run.controllers:
            thin = dict(run.styles[controller.name].plot_kwargs(), linewidth=0.9,
                        linestyle=(0, (1.5, 1.5)))
            panels[1].plot(controller.column("t"), controller.column("theta_d"),
                           label=rf"{run.label(controller)} $\theta_d$",
                           gid=f"desired:{controller.name}", zorder=3, **thin)
    plots._decorate(panels[0], run, "$z$", "m, depth")
    plots._decorate(panels[1], run, r"$\theta$", "rad")
    panels[0].invert_yaxis()  # depth down, as the vehicle sees it
    plant_figures._legend_below(figure, panels)
    return figure


def _limits(run) -> dict:
    """{column: (max, unit)} of every actuator metrics.json names."""
    actuators = (run.scenario.get("vehicle") or {}).get("actuators") or []
    return {a.get("column"): (a.get("max"), a.get("unit")) for a in actuators}


def _shown(column: str, values):
    """A fin's radians as degrees; the rpm as it is."""
    return values if column == "n" else np.degrees(values)


def _symbol(column: str) -> str:
    if column == "n":
        return "$n$"
    fin = column[len("delta_"):]
    return rf"$\delta_{{{fin}}}$" if len(fin) == 1 else rf"$\delta_{{\mathrm{{{fin}}}}}$"


def fins_rpm(run):
    """Each actuator's state against its command and limits, one panel per actuator."""
    columns = actuator_columns(plant_figures.run_columns(run))
    figure, panels = _stacked(len(columns), "Fins and propeller", run, height=2.0)
    limits = _limits(run)
    for axes, column in zip(panels, columns):
        plots._plot_controllers(axes, run, [_shown(column, c.column(column))
                                            for c in run.controllers])
        for controller in run.controllers:
            look = run.styles[controller.name]
            thin = dict(look.plot_kwargs(), linewidth=0.8, linestyle="-")
            axes.plot(controller.column("t"), _shown(column, controller.column(f"{column}_cmd")),
                      label=f"{run.label(controller)} command", drawstyle="steps-post",
                      gid=f"command:{controller.name}", alpha=0.5, zorder=1.5, **thin)
        bound, _ = limits.get(column, (None, None))
        if bound is not None and np.isfinite(bound):
            bound = float(_shown(column, np.asarray(bound)))
            # The rpm's lower limit (reversing) would squash the forward range: not drawn.
            for value in ((bound,) if column == "n" else (bound, -bound)):
                axes.axhline(value, label=style.LIMIT.label, gid="limit",
                             **style.LIMIT.plot_kwargs())
        plots._decorate(axes, run, _symbol(column), "rpm" if column == "n" else "deg")
    plant_figures._legend_below(figure, panels)
    return figure


BUILDERS = {
    "fig-path-top-view": path_top_view,
    "fig-path-errors": path_errors,
    "fig-auv-depth": depth,
    "fig-fins-rpm": fins_rpm,
}
