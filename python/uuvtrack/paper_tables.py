"""Tables 1-3 of the paper beside ours, from a paper folder's tables.csv.

tables.csv has one row per value: ``table,condition,metric,dof,controller,ours,paper``;
``ours`` is empty or ``nan`` where our run diverged, ``paper`` empty where the paper gives
no value; an optional ``status`` column (``ok``, or e.g. ``diverged at 33.7 s``) is shown
where it is not ``ok``. Each of our values shows its relative difference to the paper's
below it; a difference over TOLERANCE is marked.

Angles (theta, psi): ours are in rad, and the paper does not say in which unit its angle rows
are; where its numbers match ours at all they match our values in degrees (tables.md says
the same). An angle cell therefore shows ours in rad with the value in deg beside it, and
its difference is taken in deg, not between rad and (probably) deg.
"""
import csv
import math
from dataclasses import dataclass
from pathlib import Path

from uuvtrack import atomic
from uuvtrack.html_parts import Html, cell, esc, format_number
from uuvtrack.output_folder import OutputFolderError

COLUMNS = ("table", "condition", "metric", "dof", "controller", "ours", "paper")
TOLERANCE = 0.10
DIGITS = 4  # the paper prints four decimals
CONTROLLER_LABELS = {"fdo-ntsmc": "FDO-NTSMC", "ntsmc": "NTSMC", "bsmc": "BSMC"}
DOF_LABELS = {"x": "x_e", "y": "y_e", "z": "z_e", "phi": "φ_e", "theta": "θ_e", "psi": "ψ_e"}
ANGLES = ("phi", "theta", "psi")
DEGREES_PER_RADIAN = 180.0 / math.pi


@dataclass(frozen=True)
class Value:
    """One value of a table: ours (NaN when missing) beside the paper's (NaN when missing),
    the status of our run, and whether it is an angle's (ours in rad, compared in deg)."""

    ours: float
    paper: float
    status: str = "ok"
    angle: bool = False

    @property
    def compared(self) -> float:
        """Ours as compared with the paper's: in deg for an angle, else as it is."""
        return self.ours * DEGREES_PER_RADIAN if self.angle else self.ours

    @property
    def relative_difference(self) -> float:
        """(ours - paper) / |paper| (ours in deg for an angle); NaN when either is missing or
        the paper's is 0."""
        if math.isnan(self.ours) or math.isnan(self.paper) or self.paper == 0:
            return math.nan
        return (self.compared - self.paper) / abs(self.paper)

    @property
    def verdict(self) -> str:
        """``missing`` (no value of ours or the paper's), ``close`` (within TOLERANCE) or
        ``differs``; used as the CSS class of the cell."""
        difference = self.relative_difference
        if math.isnan(difference):
            return "missing" if math.isnan(self.ours) or math.isnan(self.paper) else "differs"
        return "close" if abs(difference) <= TOLERANCE else "differs"


def _number(text: str) -> float:
    """A tables.csv number; empty means missing (NaN)."""
    text = (text or "").strip()
    return math.nan if text == "" else float(text)


def read_tables(path: Path) -> dict:
    """{(table, condition): {(metric, controller): {dof: Value}}}, all in file order."""
    tables = {}
    with atomic.open_in_folder(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise OutputFolderError(f"{path}: missing column(s) {', '.join(missing)}")
        for line, row in enumerate(reader, start=2):
            try:
                value = Value(_number(row["ours"]), _number(row["paper"]),
                              (row.get("status") or "ok").strip() or "ok",
                              row["dof"].strip() in ANGLES)
            except ValueError:
                raise OutputFolderError(f"{path}:{line}: not a number in {row}") from None
            key = (row["table"], row["condition"])
            rows = tables.setdefault(key, {})
            rows.setdefault((row["metric"], row["controller"]), {})[row["dof"]] = value
    return tables


def _difference_text(value: Value) -> str:
    """The cell text of a relative difference: ``+12.3 %``, with ``≠`` when it differs;
    the run's status instead when it is not ok and there is no difference."""
    difference = value.relative_difference
    if math.isnan(difference):
        return "n/a" if value.status == "ok" else value.status
    marker = " ≠" if value.verdict == "differs" else ""
    unit = " (in deg)" if value.angle else ""
    return f"{difference * 100:+.1f} %{unit}{marker}"


def _ours_cell(value: Value) -> str:
    """Our value (an angle's in rad, and in deg beside it) with the relative difference
    below it; CSS class = the verdict."""
    text = format_number(value.ours, DIGITS)
    if value.angle and not math.isnan(value.ours):
        text += f" rad ({format_number(value.compared, DIGITS)}°)"
    return (f'<td class="num {value.verdict}">{esc(text)}'
            f'<span class="delta">{esc(_difference_text(value))}</span></td>')


def table_html(table: str, condition: str, rows: dict) -> str:
    """One comparison table: rows (metric, controller), per DOF ours (with the difference)
    beside the paper's."""
    dofs = []
    for values in rows.values():
        dofs += [d for d in values if d not in dofs]
    title = f"Table {table}" if table.strip().isdigit() else table
    where = f"condition {condition}" if condition.strip().isdigit() else condition
    head_top = ('<tr><th rowspan="2">metric</th><th rowspan="2">controller</th>'
                + "".join(f'<th colspan="2">{esc(DOF_LABELS.get(d, d))}</th>' for d in dofs)
                + "</tr>")
    head_sub = "<tr>" + "<th>ours (Δ)</th><th>paper</th>" * len(dofs) + "</tr>"
    body = []
    for (metric, controller), values in rows.items():
        cells = [cell(metric), cell(CONTROLLER_LABELS.get(controller, controller), "name")]
        for dof in dofs:
            value = values.get(dof, Value(math.nan, math.nan))
            cells += [_ours_cell(value), cell(format_number(value.paper, DIGITS), "num")]
        body.append("<tr>" + "".join(cells) + "</tr>")
    return (f"<h3>{esc(title)} ({esc(where)})</h3>\n"
            f'<div class="wide"><table class="compare"><thead>{head_top}{head_sub}</thead>'
            f"<tbody>{''.join(body)}</tbody></table></div>")


def tables_html(path: Path) -> Html:
    """Every table of tables.csv, with a note on how differences are marked."""
    tables = read_tables(path)
    note = (f"<p>Under each of our values: Δ = (ours − paper) / |paper|. Cells marked ≠ "
            f"(bold, amber) differ by more than {TOLERANCE:.0%}; green ones are within it; "
            "grey ones have no value to compare (nan: our run diverged).</p>"
            "<p>Angles (θ, ψ): ours are in rad, with the value in deg beside it. The paper does "
            "not give the unit of its angle columns; where its values agree with ours at all "
            "they agree in deg, so Δ of an angle compares our value in deg with the paper's.</p>")
    return Html(note + "\n".join(table_html(t, c, rows) for (t, c), rows in tables.items()))
