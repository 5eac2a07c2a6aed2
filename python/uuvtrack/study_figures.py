"""Figures and report.html of a study folder (``uuvtrack study --out DIR``).

    python3 -m uuvtrack.study_figures DIR [--formats png,svg]

Reads DIR/runs.csv, DIR/study.json and DIR/summary.json (docs/studies.md) and draws, over the
runs that did not diverge (every grid point together):

- ``fig-study-box-ITAE`` and ``fig-study-box-IAE``: one panel per DOF, one box per controller
  (median, quartiles, whiskers at 1.5 IQR, outliers as points; log scale when all positive);
- ``fig-study-ecdf-ITAE``: one panel per DOF, the empirical CDF of ITAE per controller;
- ``fig-study-sensitivity``: one panel per varied key, each run's ITAE summed over the DOFs
  against the key's value, one colour per controller (the sum mixes m s^2 and rad s^2: it
  ranks runs, it is not a physical quantity);
- ``fig-study-paired`` (two or more controllers): per pair, the median paired difference and
  its 95 % CI (summary.json's finished runs) of the headline sums and IAE per DOF, as a
  percentage of the second controller's median; beside it, apart, the runs where only one or
  both diverged.

Then ``report.html``: the figures and the summary's IAE/ITAE tables and paired comparisons.
``make_figures(folder)`` returns the matplotlib Figures for inspection.
"""
import argparse
import csv
import io
import json
import math
import sys
import time
from pathlib import Path

from uuvtrack.dependencies import exit_for_missing_dependency

try:
    import numpy as np
    from matplotlib import rc_context
    from matplotlib.ticker import MaxNLocator

    from uuvtrack import atomic, html_parts, plots, style
    from uuvtrack.html_parts import esc
except ImportError as missing:
    if __name__ == "__main__":
        exit_for_missing_dependency("uuvtrack.study_figures", missing)
    raise

UNITS = {"ITAE": ("m s^2", "rad s^2"), "IAE": ("m s", "rad s")}
REPORT = "report.html"


def is_study_folder(folder: Path) -> bool:
    """Whether ``folder`` holds a study's output (study.json and runs.csv)."""
    folder = Path(folder)
    return (folder / "study.json").is_file() and (folder / "runs.csv").is_file()


class StudyRuns:
    """runs.csv as columns: ``self.text[column]`` (strings) and ``number(column)`` (floats,
    NaN where empty), plus the study's controllers, varied keys and DOFs."""

    def __init__(self, folder: Path):
        folder = Path(folder)
        if not is_study_folder(folder):
            raise ValueError(f"{folder}: not a study folder (expected study.json and runs.csv)")
        self.folder = folder
        self.study = json.loads(atomic.read_text(folder / "study.json"))
        with atomic.open_in_folder(folder / "runs.csv", newline="") as f:
            rows = list(csv.reader(f))
        if not rows:
            raise ValueError(f"{folder / 'runs.csv'}: empty")
        self.columns = rows[0]
        self.text = {c: [r[i] for r in rows[1:]] for i, c in enumerate(self.columns)}
        self.keys = [v["key"] for v in self.study["vary"]]
        present = set(self.text["controller"])
        self.controllers = [c for c in self.study["controllers"] if c in present]
        self.dofs = [c[len("ITAE_"):] for c in self.columns if c.startswith("ITAE_")]

    def number(self, column: str) -> np.ndarray:
        return np.array([float(v) if v else math.nan for v in self.text[column]])

    def mask(self, controller: str) -> np.ndarray:
        """Rows of ``controller`` that did not diverge."""
        return np.array([c == controller and s == "ok"
                         for c, s in zip(self.text["controller"], self.text["status"])])


def _panels(count: int, size=(10.0, 3.4)):
    ncols = min(count, 5)
    nrows = math.ceil(count / ncols)
    figure = plots._new_figure((size[0], size[1] * nrows))
    axes = [figure.add_subplot(nrows, ncols, i + 1) for i in range(count)]
    return figure, axes


def box(runs: StudyRuns, metric: str):
    """Box plots of ``metric`` per DOF and controller."""
    styles = style.styles_for(runs.controllers)
    figure, axes = _panels(len(runs.dofs))
    for k, (ax, dof) in enumerate(zip(axes, runs.dofs)):
        values = runs.number(f"{metric}_{dof}")
        data = [values[runs.mask(c)] for c in runs.controllers]
        data = [d[np.isfinite(d)] for d in data]
        parts = ax.boxplot(data, widths=0.6, patch_artist=True,
                           flierprops={"markersize": 2.5, "alpha": 0.6})
        for patch, name in zip(parts["boxes"], runs.controllers):
            patch.set_facecolor(styles[name].color)
            patch.set_alpha(0.45)
            patch.set_gid(f"box-{name}")
        ax.set_xticks(range(1, len(runs.controllers) + 1))
        ax.set_xticklabels([styles[c].label for c in runs.controllers], rotation=30, fontsize=8)
        unit = UNITS.get(metric, ("", ""))[1 if dof in ("phi", "theta", "psi") else 0]
        ax.set_title(f"{metric} {dof}")
        if all(d.size and d.min() > 0 for d in data):
            ax.set_yscale("log")  # controllers can differ by orders of magnitude
        if unit:
            ax.set_ylabel(unit)
    figure.suptitle(f"{metric} over {len(set(runs.text['index']))} runs (runs that did not "
                    "diverge)")
    figure.tight_layout()
    return figure


def ecdf(runs: StudyRuns, metric: str = "ITAE"):
    """Empirical CDF of ``metric`` per DOF, one line per controller."""
    styles = style.styles_for(runs.controllers)
    figure, axes = _panels(len(runs.dofs))
    for ax, dof in zip(axes, runs.dofs):
        values = runs.number(f"{metric}_{dof}")
        for name in runs.controllers:
            x = np.sort(values[runs.mask(name) & np.isfinite(values)])
            if x.size == 0:
                continue
            y = np.arange(1, x.size + 1) / x.size
            ax.step(x, y, where="post", label=styles[name].label, gid=f"ecdf-{name}",
                    **styles[name].plot_kwargs())
        ax.set_title(f"{metric} {dof}")
        ax.set_ylim(0, 1.02)
        ax.set_xscale("log")
    axes[0].set_ylabel("share of runs")
    axes[0].legend(loc="lower right", fontsize=7)
    figure.suptitle(f"Empirical CDF of {metric} (log scale)")
    figure.tight_layout()
    return figure


def sensitivity(runs: StudyRuns, metric: str = "ITAE"):
    """Each varied key's value against ``metric`` summed over the DOFs, per controller."""
    styles = style.styles_for(runs.controllers)
    keys = runs.keys or ["index"]
    figure, axes = _panels(len(keys), size=(12.0, 2.6))
    total = sum(np.nan_to_num(runs.number(f"{metric}_{d}")) for d in runs.dofs)
    for ax, key in zip(axes, keys):
        x = runs.number(key)
        for name in runs.controllers:
            m = runs.mask(name)
            ax.scatter(x[m], total[m], s=4, alpha=0.6, color=styles[name].color,
                       label=styles[name].label, gid=f"sensitivity-{name}")
        ax.set_title(key, fontsize=7)
        ax.set_yscale("log")
        ax.tick_params(labelsize=6)
    axes[0].set_ylabel(f"{metric} summed over DOFs", fontsize=7)
    axes[0].legend(fontsize=6, markerscale=2)
    figure.suptitle(f"Sensitivity: {metric} (summed over the DOFs) against each varied value")
    figure.tight_layout()
    return figure


# The paired figure's rows: the headline sums, then IAE per DOF.
PAIRED_METRICS = [("IAE_sum", "position"), ("IAE_sum", "attitude")]


def paired_rows(summary: dict, group: dict, a: str, b: str) -> list:
    """The paired figure's data of pair (a, b) in one grid point of summary.json: per metric
    and DOF (PAIRED_METRICS, then IAE per DOF), the finished runs' median difference a - b and
    its 95 % CI as a percentage of b's median (None where b's median is 0 or missing), and
    the all-runs comparison's divergence counts (of that metric's runs)."""
    rows = []
    wanted = PAIRED_METRICS + [("IAE", d) for d in group["controllers"][b]["metrics"].get("IAE",
                                                                                          {})]
    by_key = {(c["metric"], c["dof"]): c for c in group["comparisons"]
              if c["a"] == a and c["b"] == b}
    for metric, dof in wanted:
        c = by_key.get((metric, dof))
        if c is None:
            continue
        base = group["controllers"][b]["metrics"].get(metric, {}).get(dof, {}).get("median")
        done = c["finished_runs"]
        scale = 100.0 / base if base else None
        median = done["median_difference"]
        ci = done["median_difference_ci95"]
        rows.append({
            "metric": metric, "dof": dof, "n": done["n"],
            "median_pct": median * scale if scale and median is not None else None,
            "ci_pct": [v * scale for v in ci] if scale and None not in ci else None,
            "a_only_diverged": c["all_runs"]["a_only_diverged"],
            "b_only_diverged": c["all_runs"]["b_only_diverged"],
            "both_diverged": c["all_runs"]["both_diverged"],
        })
    return rows


def paired(runs: StudyRuns):
    """Per pair of controllers (one row of panels), the paired differences over the runs both
    finished: the median of a - b with its bootstrap 95 % CI, as a percentage of b's median, per
    headline sum and IAE per DOF; beside them, apart, the runs where only a, only b or both
    diverged. One marker per grid point. None for a study of one controller."""
    summary = json.loads(atomic.read_text(runs.folder / "summary.json"))
    groups = summary["grid_points"]
    pairs = []
    for group in groups:
        for p in group["divergence_pairs"]:
            if (p["a"], p["b"]) not in pairs:
                pairs.append((p["a"], p["b"]))
    if not pairs:
        return None
    styles = style.styles_for(runs.controllers)
    figure = plots._new_figure((10.0, 0.6 + 2.6 * len(pairs)))
    grid = figure.add_gridspec(len(pairs), 2, width_ratios=[3, 1])
    markers = "osD^v<>ph*"
    for k, (a, b) in enumerate(pairs):
        left = figure.add_subplot(grid[k, 0])
        right = figure.add_subplot(grid[k, 1])
        labels = []
        for g, group in enumerate(groups):
            if a not in group["controllers"] or b not in group["controllers"]:
                continue
            rows = paired_rows(summary, group, a, b)
            labels = labels or [f"{r['metric']} {r['dof']}" for r in rows]
            offset = (g - (len(groups) - 1) / 2) * min(0.6 / len(groups), 0.2)
            y = np.arange(len(rows)) + offset
            shown = [i for i, r in enumerate(rows) if r["median_pct"] is not None]
            median = np.array([rows[i]["median_pct"] for i in shown])
            have_ci = [i for i in shown if rows[i]["ci_pct"] is not None]
            lo = np.array([rows[i]["median_pct"] - rows[i]["ci_pct"][0] for i in have_ci])
            hi = np.array([rows[i]["ci_pct"][1] - rows[i]["median_pct"] for i in have_ci])
            label = (f"grid point {group['grid_point']}" if len(groups) > 1 else
                     f"n = {rows[0]['n'] if rows else 0} runs both finished")
            left.errorbar([rows[i]["median_pct"] for i in have_ci], y[have_ci],
                          xerr=[lo, hi] if have_ci else None, fmt="none",
                          ecolor="#555555", elinewidth=1.2, capsize=3, gid=f"paired-ci-{a}-{b}")
            left.plot(median, y[shown], linestyle="none", marker=markers[g % len(markers)],
                      color=styles[a].color, label=label, gid=f"paired-median-{a}-{b}")
            counts = next(p for p in group["divergence_pairs"] if (p["a"], p["b"]) == (a, b))
            heights = [counts["a_only_diverged"], counts["b_only_diverged"],
                       counts["both_diverged"]]
            width = 0.8 / len(groups)
            x = np.arange(3) + (g - (len(groups) - 1) / 2) * width
            right.bar(x, heights, width=width,
                      color=[styles[a].color, styles[b].color, "#999999"],
                      gid=f"paired-diverged-{a}-{b}")
            for xi, h in zip(x, heights):
                right.annotate(str(h), (xi, h), ha="center", va="bottom", fontsize=7)
        left.axvline(0, color="black", linewidth=0.8)
        left.set_yticks(range(len(labels)))
        left.set_yticklabels(labels, fontsize=8)
        left.invert_yaxis()
        left.set_xlabel(f"median of {styles[a].label} - {styles[b].label}, % of "
                        f"{styles[b].label}'s median (< 0: {styles[a].label} lower)", fontsize=8)
        left.set_title(f"{styles[a].label} vs {styles[b].label}: paired differences, runs both "
                       "finished (95 % CI)", fontsize=9)
        left.legend(fontsize=7, loc="best")
        right.set_xticks(range(3))
        right.set_xticklabels([f"only {styles[a].label}", f"only {styles[b].label}", "both"],
                              fontsize=7, rotation=20)
        right.set_title("runs diverged (apart)", fontsize=9)
        right.set_ylabel("runs", fontsize=8)
        top = max([1] + [bar.get_height() for bar in right.patches])
        right.set_ylim(0, 1.2 * top)
        right.yaxis.set_major_locator(MaxNLocator(integer=True))
    figure.suptitle("Paired differences per pair (from summary.json)")
    figure.tight_layout()
    return figure


FIGURES = {
    "fig-study-box-ITAE": lambda r: box(r, "ITAE"),
    "fig-study-box-IAE": lambda r: box(r, "IAE"),
    "fig-study-ecdf-ITAE": lambda r: ecdf(r, "ITAE"),
    "fig-study-sensitivity": lambda r: sensitivity(r, "ITAE"),
    "fig-study-paired": paired,
}


def make_figures(folder: Path) -> dict:
    """Every study figure of ``folder`` that applies (no paired one for one controller), by
    file stem."""
    runs = StudyRuns(folder)
    with rc_context(plots.RC):
        figures = {name: build(runs) for name, build in FIGURES.items()}
    return {name: f for name, f in figures.items() if f is not None}


def _p(p) -> str:
    return f"{p:.3g}" if p is not None else "—"


def _summary_tables(summary: dict) -> str:
    parts = []
    for group in summary["grid_points"]:
        if len(summary["grid_points"]) > 1 or group["grid_values"]:
            values = ", ".join(f"{k} = {v}" for k, v in group["grid_values"].items())
            parts.append(f"<h2>Grid point {group['grid_point']}: {esc(values)}</h2>")
        for metric in ("IAE_sum", "ITAE", "IAE"):
            rows = []
            for name, c in group["controllers"].items():
                for dof, s in c["metrics"].get(metric, {}).items():
                    ci = s["mean_ci95"]
                    rows.append([name, dof, s["n"], s["mean"],
                                 f"[{html_parts.format_number(ci[0])}, "
                                 f"{html_parts.format_number(ci[1])}]",
                                 s["median"], s["p5"], s["p95"], c["divergence_rate"]])
            parts.append(f"<h3>{metric}</h3>")
            parts.append(html_parts.table(
                ["controller", "DOF", "n", "mean", "95 % CI of mean", "median", "p5", "p95",
                 "divergence rate"], rows))
        rows = []
        for c in group["comparisons"]:
            if c["metric"] not in ("IAE_sum", "ITAE", "IAE"):
                continue
            every, done = c["all_runs"], c["finished_runs"]
            ci = done["median_difference_ci95"]
            rows.append([f"{c['a']} vs {c['b']}", c["metric"], c["dof"], every["n"],
                         every["win_rate_a"], _p(every["wilcoxon_p"]), _p(every["p_holm"]),
                         done["n"], done["median_difference"],
                         f"[{html_parts.format_number(ci[0])}, "
                         f"{html_parts.format_number(ci[1])}]",
                         _p(done["wilcoxon_p"]), _p(done["p_holm"])])
        parts.append("<h3>Paired comparisons (same draws; win rate: share of runs where the "
                     "first is lower; all runs: a divergence is worse than any value; "
                     "finished: the runs both finished)</h3>")
        parts.append(html_parts.table(
            ["pair", "metric", "DOF", "all runs: n", "win rate", "Wilcoxon p", "p Holm",
             "finished: n", "median difference (a - b)", "95 % CI", "Wilcoxon p", "p Holm"],
            rows))
        if group.get("warnings"):
            parts.append("<h3>Warnings</h3><ul>" + "".join(
                f"<li>{esc(w)}</li>" for w in group["warnings"]) + "</ul>")
    return "\n".join(parts)


def write_report(folder: Path, pngs: dict) -> Path:
    """report.html of a study folder, embedding the PNGs ``{name: bytes}``."""
    folder = Path(folder)
    study = json.loads(atomic.read_text(folder / "study.json"))
    summary = json.loads(atomic.read_text(folder / "summary.json"))
    body = [f"<h1>Study: {esc(Path(study['study_file']).name)}</h1>",
            f"<p class=\"lead\">{esc(study['scenario_file'])}; {study['run_count']} runs "
            f"({study['grid_points']} grid point(s) x {study['runs']} draws), seed "
            f"{study['seed']}; {summary['rows']} of {summary['rows_expected']} rows.</p>"]
    if study.get("plant_only_variation") and not study.get("controller_model_applied"):
        body.append("<p class=\"banner\">vehicle.* keys vary, but the controllers had no model "
                    "of their own in this build: they saw the varied plant (no model "
                    "mismatch).</p>")
    for name, data in pngs.items():
        body.append(f"<figure><img alt=\"{esc(name)}\" src=\"{html_parts.png_data_uri(data)}\">"
                    f"<figcaption>{esc(name)}</figcaption></figure>")
    body.append(_summary_tables(summary))
    path = folder / REPORT
    atomic.write_text(path, html_parts.page("uuvtrack study", "\n".join(body)))
    return path


def render(folder: Path, formats=plots.DEFAULT_FORMATS) -> list:
    """Draw and save the figures (PNG always, for the report) and report.html; returns the
    paths written."""
    folder = Path(folder)
    formats = tuple(dict.fromkeys(("png",) + tuple(formats)))
    figures = make_figures(folder)
    written = plots.save_figures(figures, folder, formats)
    pngs = {name: atomic.read_bytes(folder / f"{name}.png") for name in figures}
    written.append(write_report(folder, pngs))
    return written


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m uuvtrack.study_figures",
                                     description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=Path, help="output folder of `uuvtrack study`")
    parser.add_argument("--formats", default=",".join(plots.DEFAULT_FORMATS))
    args = parser.parse_args(argv)
    started = time.perf_counter()
    try:
        written = render(args.dir, plots.parse_formats(args.formats))
    except (OSError, ValueError, KeyError) as error:
        print(f"uuvtrack.study_figures: error: {error}", file=sys.stderr)
        return 1
    drawn = sum(1 for path in written if Path(path).suffix == ".png")
    print(f"study figures: {drawn}, report: 1 ({len(written)} files), "
          f"{time.perf_counter() - started:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
