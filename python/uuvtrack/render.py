"""Figures and report(s) of an output folder in one command; the C++ CLI calls this.

    python3 -m uuvtrack.render DIR [--formats png,svg,pdf] [--labels NAME=LABEL ...] [--jobs N]

Draws every figure (``uuvtrack.plots``), then writes report.html (``uuvtrack.report``) in
every run folder and, for a paper folder, the summary report. A study's folder gets its own
figures and report (``uuvtrack.study_figures``). Only the folder's files are read: nothing is
simulated, so this redraws a run's figures with other formats or legend labels. Prints one
line such as ``figures: 10 in 1 folder, reports: 1, 5.2 s``; exits 0 on success, 1 with a
one-line message on stderr otherwise (e.g. matplotlib missing, not an output folder).
"""
import argparse
import sys
import time
from pathlib import Path

from uuvtrack.dependencies import exit_for_missing_dependency

try:
    from uuvtrack import plots, report, study_figures
except ImportError as missing:
    if __name__ == "__main__":
        exit_for_missing_dependency("uuvtrack.render", missing)
    raise


def render(folder: Path, formats=plots.DEFAULT_FORMATS, jobs=None, labels=None) -> tuple:
    """Figures, then reports, of ``folder``; returns (run folders drawn, reports written).
    The report embeds the PNGs, so PNG is always drawn. ``labels``: {controller: legend
    label}."""
    formats = tuple(dict.fromkeys(("png",) + tuple(formats)))
    if study_figures.is_study_folder(folder):  # a study's folder: its own figures and report
        return [], [p for p in study_figures.render(folder, formats) if p.suffix == ".html"]
    folders = plots.render(folder, formats, jobs, labels)
    return folders, report.write_reports(folder)


def parse_labels(items) -> dict:
    """["fdo-ntsmc=FDO-NTSMC (ours)", ...] -> {"fdo-ntsmc": "FDO-NTSMC (ours)"}; ValueError
    for an item without NAME=LABEL."""
    labels = {}
    for item in items or []:
        name, eq, label = item.partition("=")
        if not eq or not name.strip() or not label.strip():
            raise ValueError(f"--labels {item!r}: expected NAME=LABEL, e.g. "
                             "fdo-ntsmc='FDO-NTSMC (ours)'")
        labels[name.strip()] = label.strip()
    return labels


def figures_line(folders) -> str:
    """``figures: 10 in 1 folder`` or ``figures: 10, 10, 9 in 3 folders`` (what was drawn)."""
    counts = [len(plots.figure_names(f)) for f in folders]
    shown = str(counts[0]) if len(set(counts)) == 1 else ", ".join(map(str, counts))
    return f"figures: {shown} in {len(folders)} folder{'s' if len(folders) != 1 else ''}"


def main(argv=None) -> int:
    """Command line: render DIR, print the one-line summary."""
    parser = argparse.ArgumentParser(prog="python3 -m uuvtrack.render", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=Path, help="output folder of `uuvtrack run`, `paper` or `study`")
    parser.add_argument("--formats", default=",".join(plots.DEFAULT_FORMATS),
                        help="figure formats besides png: png, svg, pdf (default: png,svg)")
    parser.add_argument("--labels", nargs="+", metavar="NAME=LABEL",
                        help="legend label of a controller, e.g. fdo-ntsmc='FDO-NTSMC (ours)'")
    parser.add_argument("--jobs", type=int, default=None,
                        help="processes drawing figures (default: one per CPU)")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    try:
        folders, reports = render(args.dir, plots.parse_formats(args.formats), args.jobs,
                                  parse_labels(args.labels))
    except (OSError, ValueError) as error:
        print(f"uuvtrack.render: error: {error}", file=sys.stderr)
        return 1
    if study_figures.is_study_folder(args.dir):
        print(f"study figures: {len(study_figures.FIGURES)}, reports: {len(reports)}, "
              f"{time.perf_counter() - started:.1f} s")
        return 0
    print(f"{figures_line(folders)}, reports: {len(reports)}, "
          f"{time.perf_counter() - started:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
