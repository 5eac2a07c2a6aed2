"""One self-contained HTML report per output folder.

    python3 -m uuvtrack.report DIR

A run folder gets ``DIR/report.html``: warning banner for diverged controllers, the
scenario, every metric of every controller (per DOF of the run's DOF set, metrics.json
``dofs``), the figures (embedded PNGs named in figures.json, drawn by ``uuvtrack.plots``)
with the paper's figure numbers (its caption quoted where the paper prints one; ours marked
as ours where it does not), and metadata.
A paper folder gets one per condition*/ folder plus ``DIR/report.html`` with Tables 1-3
beside the paper's (from tables.csv) and every condition's figures.

The files load nothing: images are data: URIs, the style is inline, there are no scripts.
Needs numpy (through output_folder) but not matplotlib.
"""
import argparse
import json
import os
import platform
import sys
from pathlib import Path

from uuvtrack.dependencies import exit_for_missing_dependency

try:
    from uuvtrack import atomic, output_folder, paper_figures, paper_tables
    from uuvtrack.html_parts import (PLACEHOLDER, Html, cell, esc, format_number, page,
                                     png_data_uri, table)
except ImportError as missing:
    if __name__ == "__main__":
        exit_for_missing_dependency("uuvtrack.report", missing)
    raise

REPORT_FILE = "report.html"
UNNAMED = "unnamed"
PARAMETERS_PER_ROW = 4
CATALOG_FILE = "figures.json"  # written by uuvtrack.plots

DOF_LABELS = {"x": "x", "y": "y", "z": "z", "phi": "φ", "theta": "θ", "psi": "ψ"}
ANGLES = ("phi", "theta", "psi")
RUN_KEYS = {"status", "diverged_at_s", "divergence_cause", "csv", "measurements_csv",
            "wall_time_s"}
SCENARIO_FIELDS = [  # (key, label, unit)
    ("name", "name", ""), ("description", "description", ""), ("file", "scenario file", ""),
    ("horizon_s", "horizon", "s"), ("plant_step_s", "plant step", "s"),
    ("control_period_s", "control period", "s"), ("log_decimation", "log decimation", ""),
    ("settling_time_s", "settling time (for max error after settling)", "s"),
]
VECTOR_FIELDS = [("eta0", "η(0) initial pose"), ("nu0", "ν(0) initial velocity"),
                 ("eta_d0", "η_d(0) desired pose"), ("nu_d0", "ν_d(0) desired velocity")]
SHOWN_SCENARIO_KEYS = ({k for k, _, _ in SCENARIO_FIELDS} | {k for k, _ in VECTOR_FIELDS}
                       | {"vehicle", "tau_d", "delta", "step_disturbances", "tau_limits",
                          "controllers", "dofs", "reference", "plant"})
# Units of the vehicle parameters metrics.json lists (scenario.vehicle.parameters): a copy of
# kVehicleFields' (include/uuvtrack/model/vehicle_model.h), for a report drawn without the
# extension; python/tests/test_pieces.py checks that the two agree.
PARAMETER_UNITS = {"m": "kg", "W": "N", "B": "N", "r_G": "m", "r_B": "m", "I_o": "kg m²",
                   "M_A": "kg, kg m, kg m²", "D_L": "N s/m, N s, N m s/rad",
                   "D_quadratic": "N s²/m², N m s²/rad²"}
VELOCITY_LABELS = ["u", "v", "w", "p", "q", "r"]  # the rows and columns of a 6x6 parameter
RUN_KEYS = RUN_KEYS | {"thrusters"}  # shown by plant_html
PLANT_EFFECTS = [  # (key of scenario.plant.effects, label)
    ("thrusters", "thrusters (allocation, limits, dynamics)"), ("tau_max", "τ_max box"),
    ("actuator_delay", "actuator delay"), ("current", "ocean current"),
    ("pose_noise", "pose noise or bias"), ("velocity_noise", "velocity noise or bias"),
    ("sample_and_hold", "sample-and-hold"), ("measurement_delay", "measurement delay")]
THRUSTER_METRICS = [  # (key, label, unit)
    ("thrust_effort", "thrust effort ∫Σ|f_i| dt", "N s"),
    ("fraction_saturated", "share of periods with a thruster at a limit", "1"),
    ("fraction_infeasible", "share of infeasible commands", "1"),
    ("max_residual_norm", "largest allocation residual |τ_req − B f|", "N, N m")]


# --- sections of a run report -----------------------------------------------------------

def diverged_banner(items: list) -> str:
    """The warning banner for [(where, controller name, metrics entry)] of diverged runs;
    empty when there are none."""
    if not items:
        return ""
    lines = []
    for where, name, entry in items:
        at = entry.get("diverged_at_s")
        when = f" at t = {format_number(at)} s" if at is not None else ""
        cause = entry.get("divergence_cause") or "cause not reported"
        prefix = f"{where}: " if where else ""
        lines.append(f"<li>{esc(prefix)}<b>{esc(name)}</b> diverged{esc(when)}: "
                     f"{esc(cause)}</li>")
    return ('<div class="banner" role="alert"><strong>⚠ Diverged run(s)</strong> — their '
            f"metrics and curves stop at the divergence.<ul>{''.join(lines)}</ul></div>")


def diverged_runs(metrics: dict, where: str = "") -> list:
    """[(where, controller, entry)] for every diverged controller of one run."""
    return [(where, name, entry) for name, entry in metrics["controllers"].items()
            if entry.get("status") == "diverged"]


def _dof_header(dofs: list) -> list:
    return [DOF_LABELS.get(d, d) for d in dofs]


def _vector_row(label: str, values, dofs: list) -> list:
    """A table row: label, then one value per DOF (or one dash for null)."""
    if values is None:
        return [label] + [None] * len(dofs)
    return [label] + list(values)


def _flatten(mapping: dict, prefix: str = "") -> list:
    """[(dotted key, value)] of a nested dict (gains, vehicle parameters)."""
    items = []
    for key, value in mapping.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            items += _flatten(value, f"{name}.")
        else:
            items.append((name, value))
    return items


def _is_matrix(value) -> bool:
    """True for a list of equally long lists (a matrix parameter such as M_A)."""
    return (isinstance(value, list) and bool(value) and all(isinstance(r, list) for r in value)
            and len({len(r) for r in value}) == 1)


def _gain_text(value) -> str:
    """A gain as text; a per-DOF list of equal values as that one value."""
    if isinstance(value, list) and value and all(v == value[0] for v in value):
        value = value[0]
    return format_number(value)


def scenario_html(scenario: dict, dofs: list) -> str:
    """The scenario as run: settings, vehicle, initial state, disturbances, step windows,
    actuator limits, gains of every controller, and any further keys."""
    parts = ["<h2 id=\"scenario\">Scenario</h2>"]
    rows = []
    for key, label, unit in SCENARIO_FIELDS:
        if key in scenario:
            rows.append([label, scenario[key], unit])
    if scenario.get("horizon_s") and scenario.get("plant_step_s"):
        rows.append(["plant steps", round(scenario["horizon_s"] / scenario["plant_step_s"]), ""])
    parts.append(table(["setting", "value", "unit"], rows))

    vehicle = scenario.get("vehicle") or {}
    parts.append(f"<h3>Vehicle: {esc(vehicle.get('name', UNNAMED))}</h3>")
    if vehicle.get("file"):
        parts.append(f"<p>from <code>{esc(vehicle['file'])}</code></p>")
    for key, value in vehicle.items():
        if key not in ("name", "file", "parameters"):
            parts.append(f"<p><b>{esc(key)}</b>: {esc(format_number(value))}</p>")
    parameters = _flatten(vehicle.get("parameters") or {})
    matrices = [(k, v) for k, v in parameters if _is_matrix(v)]
    parameters = [(k if k not in PARAMETER_UNITS else f"{k} ({PARAMETER_UNITS[k]})", v)
                  for k, v in parameters if not _is_matrix(v)]
    if parameters:
        per_row = PARAMETERS_PER_ROW
        rows = [sum((list(p) for p in parameters[i:i + per_row]), [])
                for i in range(0, len(parameters), per_row)]
        rows[-1] += [""] * (2 * per_row - len(rows[-1]))
        parts.append(table(["parameter", "value"] * min(per_row, len(parameters)), rows))
    for key, rows in matrices:
        unit = f" ({PARAMETER_UNITS[key]})" if key in PARAMETER_UNITS else ""
        labels = VELOCITY_LABELS if len(rows) == 6 else ["x", "y", "z"] if len(rows) == 3 else \
            [str(i) for i in range(len(rows))]
        parts.append(f"<p><b>{esc(key)}</b>{esc(unit)}</p>")
        parts.append(table([""] + labels, [[label] + list(row) for label, row in zip(labels, rows)]))

    reference = scenario.get("reference") or {}
    parts.append("<h3>Initial state</h3>")
    geometric = bool(reference) and not _is_eq11(reference)
    parts.append(table([""] + _dof_header(dofs),
                       [_vector_row(label + (" (the reference's start)"
                                             if geometric and key in ("eta_d0", "nu_d0") else ""),
                                    scenario.get(key), dofs)
                        for key, label in VECTOR_FIELDS if key in scenario]))

    if reference:
        kind = reference.get("kind", PLACEHOLDER)
        details = [reference.get("description")] + (
            [f"model {reference['model']}"] if reference.get("model") else []) + (
            [f"from {reference['model_file']}"] if reference.get("model_file") else [])
        parts.append(f"<p><b>Reference</b>: {esc(kind)}"
                     f"{esc(' — ' + ', '.join(d for d in details if d)) if any(details) else ''}"
                     "</p>")
    # tau_d drives the paper's Eq. 11 reference only; a geometric reference has none (older
    # folders list it empty).
    tau_d = scenario.get("tau_d") if _is_eq11(reference) else None
    parts.append("<h3>Disturbances and desired-trajectory force</h3>" if tau_d
                 else "<h3>Disturbances</h3>")
    expressions = []
    for i, dof in enumerate(dofs):
        delta = (scenario.get("delta") or [None] * len(dofs))[i]
        row = [DOF_LABELS.get(dof, dof)]
        if tau_d:
            row.append(Html(cell(tau_d[i] if i < len(tau_d) else None, "expr")))
        expressions.append(row + [Html(cell(delta, "expr"))])
    parts.append(table(["DOF"] + (["τ_d(t) (desired trajectory)"] if tau_d else [])
                       + ["δ(t) (disturbance)"], expressions))

    steps = scenario.get("step_disturbances") or []
    parts.append("<h3>Step disturbances</h3>")
    if steps:
        parts.append(table(["start (s)", "end (s)"] + _dof_header(dofs),
                           [[s.get("start_s"), s.get("end_s")] + list(s.get("value") or [])
                            for s in steps]))
    else:
        parts.append("<p>none</p>")

    parts.append("<h3>Actuator limits |τ| ≤</h3>")
    limits = scenario.get("tau_limits")
    if limits is None:
        parts.append("<p>none (unlimited)</p>")
    else:
        parts.append(table(_dof_header(dofs), [list(limits)]))

    parts.append("<h3>Controller gains</h3>\n<p class=\"muted\">One value stands for the "
                 "same value on every DOF.</p>")
    gains = [[name, (entry or {}).get("type", PLACEHOLDER),
              (entry or {}).get("model", "the plant's vehicle"),
              "; ".join(f"{key} = {_gain_text(value)}" for key, value
                        in _flatten((entry or {}).get("gains") or {})) or PLACEHOLDER]
             for name, entry in (scenario.get("controllers") or {}).items()]
    parts.append(table(["controller", "type", "its own model", "gains"], gains))

    others = [(k, v) for k, v in scenario.items() if k not in SHOWN_SCENARIO_KEYS]
    if others:
        parts.append("<h3>Further scenario settings</h3>")
        parts.append(table(["key", "value"],
                           [[k, json.dumps(v) if isinstance(v, (dict, list)) else v]
                            for k, v in others]))
    return "\n".join(parts)


def plant_html(metrics: dict) -> str:
    """The real plant (docs/plant.md): which effects the run had, their parameters, and what
    the thrusters did; empty for a run folder without a plant section."""
    plant = (metrics.get("scenario") or {}).get("plant")
    if not plant:
        return ""
    effects = plant.get("effects") or {}
    parts = ['<h2 id="plant">Real plant</h2>',
             "<p>Effects between the controller and the vehicle (see docs/plant.md); metrics "
             "are taken on the true state.</p>",
             table(["effect", "present"],
                   [[label, "yes" if effects.get(key) else "no"] for key, label in PLANT_EFFECTS]
                   + [["seed", plant.get("seed")], ["actuator delay (s)",
                                                    plant.get("actuator_delay_s")]])]
    current = plant.get("current")
    if current:
        parts.append("<h3>Ocean current</h3>")
        parts.append(table(["key", "value"],
                           [[k, json.dumps(v) if isinstance(v, (dict, list)) else v]
                            for k, v in current.items()]))
    sensors = plant.get("sensors") or {}
    channels = [(name, c) for name, c in sensors.items() if c]
    if channels:
        parts.append("<h3>Sensors</h3>")
        parts.append(table(["channel", "σ per DOF", "bias per DOF", "period (s)", "delay (s)"],
                           [[name, json.dumps(c.get("sigma")), json.dumps(c.get("bias")),
                             c.get("period_s"), c.get("delay_s")] for name, c in channels]))
    thrusters = plant.get("thrusters")
    if thrusters:
        parts.append(f"<h3>Thrusters ({len(thrusters)})</h3>")
        parts.append(table(["name", "r (m)", "direction", "f_min (N)", "f_max (N)",
                            "time constant (s)", "rate limit (N/s)"],
                           [[t.get("name"), json.dumps(t.get("r")), json.dumps(t.get("direction")),
                             t.get("f_min"), t.get("f_max"), t.get("time_constant"),
                             t.get("rate_limit")] for t in thrusters]))
        names = [t.get("name") for t in thrusters]
        rows = []
        for controller, entry in metrics.get("controllers", {}).items():
            values = entry.get("thrusters") or {}
            rows += [[controller, label, unit, values.get(key)]
                     for key, label, unit in THRUSTER_METRICS]
            forces = values.get("max_abs_force") or []
            rows.append([controller, "max |f_i| (" + ", ".join(map(str, names)) + ")", "N",
                         ", ".join(format_number(f) for f in forces)])
        parts.append(table(["controller", "thruster metric", "unit", "value"], rows))
    return "\n".join(parts)


def metric_units(metrics: dict) -> dict:
    """Each per-DOF metric's (translational, rotational) unit, as metrics.json gives them (the
    C++ side describes the metrics once); empty for a folder written before 0.3."""
    return {key: tuple(units) for key, units in metrics.get("metric_units", {}).items()}


def metric_keys(metrics: dict, dofs: list) -> list:
    """The per-DOF metrics to show: the documented ones in their order, then any other
    key holding one value per DOF."""
    controllers = metrics["controllers"]
    keys = list(metric_units(metrics))
    for entry in controllers.values():
        for key, value in entry.items():
            if (key not in keys and key not in RUN_KEYS and isinstance(value, list)
                    and len(value) == len(dofs)):
                keys.append(key)
    return keys


def _metric_unit(units_by_metric: dict, key: str) -> str:
    """``m s / rad s``: the unit of a metric for translational / rotational DOF."""
    units = units_by_metric.get(key)
    return "" if units is None else units[0] if units[0] == units[1] else " / ".join(units)


def _is_scalar(value) -> bool:
    """True for a number, a string or null (a value for one table cell)."""
    return value is None or isinstance(value, (int, float, str))


def _units_note(dofs: list) -> str:
    """``translational DOF (x, y, z) / rotational DOF (θ, ψ)`` for the DOFs of a run."""
    translational = [DOF_LABELS.get(d, d) for d in dofs if d not in ANGLES]
    rotational = [DOF_LABELS.get(d, d) for d in dofs if d in ANGLES]
    kinds = [f"{kind} DOF ({', '.join(names)})" for kind, names
             in (("translational", translational), ("rotational", rotational)) if names]
    return " / ".join(kinds)


def metrics_html(metrics: dict) -> str:
    """Status of every controller, then every per-DOF metric of every controller."""
    dofs = output_folder.dof_names(metrics)
    controllers = metrics["controllers"]
    units = metric_units(metrics)
    extra = [key for key in dict.fromkeys(k for e in controllers.values() for k in e)
             if key not in RUN_KEYS and key not in units and all(_is_scalar(e.get(key)) for e in controllers.values())]
    status_rows = [[name, entry.get("status", "?"), entry.get("diverged_at_s"),
                    entry.get("divergence_cause"), entry.get("wall_time_s"), entry.get("csv")]
                   + [entry.get(key) for key in extra]
                   for name, entry in controllers.items()]
    parts = ['<h2 id="metrics">Metrics</h2>',
             "<p>Computed by the simulator at the full plant rate (not from the CSV). "
             f"Units: {esc(_units_note(dofs))}.</p>",
             table(["controller", "status", "diverged at (s)", "cause", "wall time (s)", "CSV"]
                   + extra, status_rows,
                   ["diverged" if e.get("status") == "diverged" else ""
                    for e in controllers.values()])]
    rows, classes = [], []
    for key in metric_keys(metrics, dofs):
        for name, entry in controllers.items():
            values = entry.get(key)
            rows.append([key, _metric_unit(units, key), name]
                        + (list(values) if isinstance(values, list) else [values] * len(dofs)))
            classes.append("diverged" if entry.get("status") == "diverged" else "")
    parts.append(table(["metric", "unit", "controller"] + _dof_header(dofs), rows, classes))
    return "\n".join(parts)


def figures_html(folder: Path, link_prefix: str = "") -> str:
    """The figures listed in figures.json, PNGs embedded, captions with the paper's figure
    numbers, links to the SVGs (relative, prefixed by ``link_prefix``)."""
    catalog_path = Path(folder) / CATALOG_FILE
    if not catalog_path.is_file():
        return ("<p class=\"muted\">No figures yet: run <code>python3 -m uuvtrack.render "
                f"{esc(folder)}</code>.</p>")
    catalog = json.loads(atomic.read_text(catalog_path))
    parts = []
    for entry in catalog.get("figures", []):
        files = entry.get("files", {})
        png = Path(folder) / files.get("png", "")
        number = entry.get("paper_figure")
        heading = f"Fig. {number}: " if number is not None else ""
        caption = (f"<b>{esc(heading + entry.get('title', entry.get('name', '')))}</b>. "
                   f"{esc(entry.get('description', ''))}")
        # Quote the paper only where it prints a caption (figures.json of version 0.1 has no
        # caption_by and a made-up paper_caption for every figure).
        by = entry.get("caption_by") or (
            "paper" if number in paper_figures.PAPER_CAPTIONED else "uuvtrack")
        if by == "paper" and entry.get("paper_caption"):
            caption += f" <span class=\"muted\">Paper: “{esc(entry['paper_caption'])}”.</span>"
        elif number is not None:
            caption += (f" <span class=\"muted ours\">The paper prints no caption under its "
                        f"Fig. {esc(number)}; this caption is uuvtrack's.</span>")
        for fmt in ("svg", "pdf"):  # links to the vector files that were made
            if fmt in files and (Path(folder) / files[fmt]).is_file():
                caption += f' <a href="{esc(link_prefix + files[fmt])}">{fmt.upper()}</a>'
        if "png" in files and png.is_file():
            image = (f'<img src="{png_data_uri(atomic.read_bytes(png))}" '
                     f'alt="{esc(entry.get("title", ""))}">')
        else:
            image = f"<p class=\"muted\">missing: {esc(files.get('png', entry.get('name')))}</p>"
        parts.append(f"<figure id=\"{esc(entry.get('name', ''))}\">{image}"
                     f"<figcaption>{caption}</figcaption></figure>")
    return "\n".join(parts)


def machine_info() -> dict:
    """The machine writing the report, as Python sees it."""
    cpu = platform.processor()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            names = [line.split(":", 1)[1].strip() for line in f if line.startswith("model name")]
        cpu = names[0] if names else cpu
    except OSError:
        pass
    return {"platform": platform.platform(), "machine": platform.machine(),
            "cpu": cpu or "unknown", "cpu_count": os.cpu_count(),
            "python": platform.python_version()}


def _is_eq11(reference: dict) -> bool:
    """True for the paper's Eq. 11 reference (a model driven by tau_d); a folder without a
    ``reference`` entry (version 0.1) has only that one."""
    return not reference or str(reference.get("kind", "")).startswith("tau_d")


def metadata_html(metrics: dict) -> str:
    """Version, commit, creation time, wall time of every controller, and the machine."""
    items = [("uuvtrack_version", metrics.get("uuvtrack_version")),
             ("git_commit", metrics.get("git_commit")),
             ("created_utc", metrics.get("created_utc"))]
    items += [(f"wall_time_s ({name})", entry.get("wall_time_s"))
              for name, entry in metrics.get("controllers", {}).items()]
    items += [(f"report machine: {key}", value) for key, value in machine_info().items()]
    rows = "".join(f"<dt>{esc(k)}</dt><dd>{esc(format_number(v))}</dd>" for k, v in items)
    return f'<h2 id="metadata">Metadata</h2>\n<dl class="meta">{rows}</dl>'


def run_report(folder: Path) -> str:
    """The HTML report of one run folder."""
    metrics = output_folder.load_metrics(folder)
    scenario = metrics["scenario"]
    name = scenario.get("name") or Path(folder).name
    dofs = output_folder.dof_names(metrics)
    body = [f"<h1>uuvtrack report: {esc(name)}</h1>",
            f"<p class=\"lead\">{esc(scenario.get('description', ''))}</p>",
            diverged_banner(diverged_runs(metrics)),
            '<nav><a href="#scenario">Scenario</a><a href="#metrics">Metrics</a>'
            '<a href="#figures">Figures</a><a href="#metadata">Metadata</a></nav>',
            scenario_html(scenario, dofs),
            plant_html(metrics),
            metrics_html(metrics),
            '<h2 id="figures">Figures</h2>', figures_html(folder),
            metadata_html(metrics)]
    return page(f"uuvtrack report: {name}", "\n".join(body))


# --- the paper folder's summary report --------------------------------------------------

def paper_report(folder: Path) -> str:
    """The HTML report of a paper folder: Tables 1-3 against the paper, then each
    condition (status, link to its own report, figures)."""
    conditions = output_folder.condition_folders(folder)
    all_metrics = [output_folder.load_metrics(c) for c in conditions]
    diverged = [item for c, m in zip(conditions, all_metrics)
                for item in diverged_runs(m, c.name)]
    tables = Path(folder) / output_folder.TABLES_FILE
    body = ["<h1>uuvtrack: reproduction of the paper</h1>",
            "<p class=\"lead\">FDO-NTSMC vs NTSMC vs BSMC: Tables 1-3 and Figs. 2-22 for "
            f"{esc(', '.join(c.name for c in conditions))}.</p>",
            diverged_banner(diverged),
            '<nav><a href="#tables">Tables</a>'
            + "".join(f'<a href="#{esc(c.name)}">{esc(c.name)}</a>' for c in conditions)
            + '<a href="#metadata">Metadata</a></nav>',
            '<h2 id="tables">Tables 1-3: ours beside the paper\'s</h2>',
            paper_tables.tables_html(tables) if tables.is_file() else
            f"<p class=\"muted\">no {esc(output_folder.TABLES_FILE)} in this folder</p>"]
    for condition, metrics in zip(conditions, all_metrics):
        scenario = metrics["scenario"]
        status = ", ".join(f"{name}: {entry.get('status', '?')}"
                           for name, entry in metrics["controllers"].items())
        body += [f'<h2 id="{esc(condition.name)}">{esc(condition.name)}: '
                 f"{esc(scenario.get('description', ''))}</h2>",
                 f'<p>Full report: <a href="{esc(condition.name)}/{REPORT_FILE}">'
                 f"{esc(condition.name)}/{REPORT_FILE}</a> (scenario, all metrics). "
                 f"Status: {esc(status)}.</p>",
                 figures_html(condition, f"{condition.name}/")]
    body.append(metadata_html(all_metrics[0]))
    return page("uuvtrack: reproduction of the paper", "\n".join(body))


def write_reports(folder: Path) -> list:
    """Write report.html of every run folder in ``folder`` and, for a paper folder, its
    summary report; returns the files written."""
    folder = Path(folder)
    written = []
    for run_folder in output_folder.run_folders(folder):
        path = run_folder / REPORT_FILE
        atomic.write_text(path, run_report(run_folder))
        written.append(path)
    if output_folder.is_paper_folder(folder):
        path = folder / REPORT_FILE
        atomic.write_text(path, paper_report(folder))
        written.append(path)
    return written


def main(argv=None) -> int:
    """Command line: write the report(s) of DIR."""
    parser = argparse.ArgumentParser(prog="python3 -m uuvtrack.report", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=Path, help="output folder of `uuvtrack run` or `paper`")
    args = parser.parse_args(argv)
    try:
        written = write_reports(args.dir)
    except (OSError, ValueError) as error:
        print(f"uuvtrack.report: error: {error}", file=sys.stderr)
        return 1
    print(f"reports: {len(written)} written ({', '.join(str(p) for p in written)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
