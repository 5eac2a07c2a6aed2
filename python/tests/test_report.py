"""report.html: self-contained, diverged banner, every metric, escaped data, paper tables."""
import html
import json
import math
import os
import re
from html.parser import HTMLParser

import pytest

import synthetic_output
from uuvtrack import output_folder, paper_tables, report


class Tags(HTMLParser):
    """Every start tag of a document with its attributes, and the text."""

    def __init__(self, text: str):
        super().__init__()
        self.tags, self.text = [], []
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))

    def handle_data(self, data):
        self.text.append(data)

    def find(self, tag: str) -> list:
        return [attrs for name, attrs in self.tags if name == tag]

    def has_class(self, tag: str, css_class: str) -> list:
        return [a for a in self.find(tag) if css_class in (a.get("class") or "").split()]


def all_reports(run_folders, paper_root) -> list:
    """Every report.html of the fixtures."""
    folders = list(run_folders) + output_folder.run_folders(paper_root) + [paper_root]
    return [f / report.REPORT_FILE for f in dict.fromkeys(folders)]


def test_reports_load_nothing_from_outside(run_folders, paper_root):
    for path in all_reports(run_folders, paper_root):
        text = path.read_text()
        parsed = Tags(text)
        assert not re.search(r"""(src|href)\s*=\s*["']?\s*(https?:)?//""", text), path
        assert not parsed.find("script") and not parsed.find("link"), path
        images = parsed.find("img")
        assert images, f"{path}: no figures"
        assert all(img["src"].startswith("data:image/png;base64,") for img in images)
        for link in parsed.find("a"):
            href = link["href"]
            assert href.startswith("#") or (path.parent / href).is_file(), (path, href)


def test_every_figure_is_embedded_with_the_paper_number(paper_root):
    for number, folder in enumerate(output_folder.run_folders(paper_root)):
        parsed = Tags((folder / report.REPORT_FILE).read_text())
        assert len(parsed.find("img")) == 8  # the paper's seven and the top view
        first = {0: 2, 1: 9, 2: 16}[number]
        text = "".join(parsed.text)
        for figure in range(first, first + 7):
            assert f"Fig. {figure}:" in text
    summary = Tags((paper_root / report.REPORT_FILE).read_text())
    assert len(summary.find("img")) == 8 * len(output_folder.run_folders(paper_root))


def test_only_the_papers_own_captions_are_quoted(paper_root):
    """The paper captions Figs. 2, 8, 9, 11, 14, 15, 16 and 22 only: those captions are
    quoted, the others are marked as ours."""
    captioned = {2, 8, 9, 11, 14, 15, 16, 22}
    for folder in output_folder.run_folders(paper_root):
        text = html.unescape(re.sub("<[^>]+>", "", (folder / report.REPORT_FILE).read_text()))
        quoted = {int(n) for n in re.findall(r"Paper: “Fig\. (\d+) ", text)}
        ours = {int(n) for n in re.findall(r"no caption under its Fig\. (\d+); this caption is "
                                            r"uuvtrack's", text)}
        numbers = set(range(min(quoted | ours), min(quoted | ours) + 7))
        assert quoted == numbers & captioned and ours == numbers - captioned, folder


def test_a_version_0_1_figures_json_quotes_only_captioned_figures(tmp_path):
    """figures.json of version 0.1 gave a paper_caption for every figure."""
    folder = tmp_path / "condition1"
    synthetic_output.write_run_folder(folder, "condition1", horizon=5.0, decimation=100)
    entries = [{"name": f"fig-{n}", "files": {}, "title": "T", "description": "D",
                "paper_figure": n, "paper_caption": f"Fig. {n} Something under condition 1"}
               for n in (2, 3)]
    (folder / "figures.json").write_text(json.dumps({"condition": 1, "figures": entries}))
    text = html.unescape(report.figures_html(folder))
    assert "Paper: “Fig. 2 Something" in text and "Fig. 3 Something" not in text
    assert "no caption under its Fig. 3" in text


def test_angle_cells_show_degrees_and_compare_in_degrees(tmp_path):
    """Ours 0.0280 rad = 1.604 deg against the paper's 1.5932: close, not a 98 % miss."""
    path = tmp_path / "tables.csv"
    path.write_text("table,condition,metric,dof,controller,ours,paper,status\n"
                    "1,condition1,IAE,theta,fdo-ntsmc,0.028,1.5932,ok\n"
                    "1,condition1,IAE,x,fdo-ntsmc,0.4,0.4627,ok\n")
    values = paper_tables.read_tables(path)[("1", "condition1")][("IAE", "fdo-ntsmc")]
    theta, x = values["theta"], values["x"]
    assert theta.angle and not x.angle
    assert theta.relative_difference == pytest.approx(0.028 * 180 / math.pi / 1.5932 - 1, rel=1e-12)
    assert theta.verdict == "close" and x.verdict == "differs"
    text = html.unescape(paper_tables.tables_html(path))
    assert "0.0280 rad (1.6043°)" in text and "+0.7 % (in deg)" in text
    assert "0.4000" in text and "0.4000 rad" not in text


def test_diverged_banner_iff_a_controller_diverged(run_folders):
    for folder in run_folders:
        metrics = output_folder.load_metrics(folder)
        diverged = {n: e for n, e in metrics["controllers"].items() if e["status"] == "diverged"}
        parsed = Tags((folder / report.REPORT_FILE).read_text())
        banners = parsed.has_class("div", "banner")
        assert len(banners) == (1 if diverged else 0)
        text = html.unescape((folder / report.REPORT_FILE).read_text())
        for name, entry in diverged.items():
            assert f"{name} diverged at t = {entry['diverged_at_s']:.4g} s" in re.sub(
                "<[^>]+>", "", text)
            assert entry["divergence_cause"] in text


def test_synthetic_run_covers_a_diverged_controller(run_folders):
    if os.environ.get("UUVTRACK_RUN_DIR"):
        pytest.skip("a real folder need not have a diverged run")
    entries = output_folder.load_metrics(run_folders[0])["controllers"].values()
    assert any(e["status"] == "diverged" for e in entries)


def test_every_metric_of_every_controller_is_listed(run_folders):
    for folder in run_folders:
        metrics = output_folder.load_metrics(folder)
        parsed = Tags((folder / report.REPORT_FILE).read_text())
        rows = "".join(parsed.text)
        units = report.metric_units(metrics)
        assert "IAE" in units and "fraction_at_limit" in units, units
        for key, (translational, rotational) in units.items():
            assert rows.count(key) >= len(metrics["controllers"]), key
            assert translational in rows and rotational in rows, (key, translational, rotational)


def test_scenario_is_shown(run_folders):
    for folder in run_folders:
        scenario = output_folder.load_metrics(folder)["scenario"]
        text = html.unescape((folder / report.REPORT_FILE).read_text())
        for expression in scenario["tau_d"] + scenario["delta"]:
            assert expression in text
        for name in scenario["controllers"]:
            assert name in text
        assert scenario["vehicle"]["name"] in text


def test_data_strings_are_escaped(tmp_path):
    nasty = '<script>alert("x")</script> & <img src=http://example.com/x.png>'
    folder = tmp_path / "nasty"
    synthetic_output.write_run_folder(folder, "nasty", horizon=5.0, decimation=100,
                                      description=nasty, divergence_cause=nasty)
    text = report.run_report(folder)
    assert "<script" not in text and "<img src=http" not in text
    assert html.escape(nasty, quote=True) in text


def test_paper_tables_show_ours_beside_the_paper(paper_root):
    tables = paper_tables.read_tables(paper_root / output_folder.TABLES_FILE)
    parsed = Tags((paper_root / report.REPORT_FILE).read_text())
    cells = parsed.find("td")
    values = [v for rows in tables.values() for dofs in rows.values() for v in dofs.values()]
    assert len(parsed.has_class("td", "missing")) == sum(v.verdict == "missing" for v in values)
    assert len(parsed.has_class("td", "differs")) == sum(v.verdict == "differs" for v in values)
    assert len(cells) == sum(2 + 2 * len(dofs) for rows in tables.values() for dofs in rows.values())
    text = "".join(parsed.text)
    for table, condition in tables:
        where = f"condition {condition}" if condition.isdigit() else condition
        assert f"Table {table} ({where})" in text


def test_synthetic_paper_marks_diverged_values_missing(paper_root):
    tables = paper_tables.read_tables(paper_root / output_folder.TABLES_FILE)
    values = [v for rows in tables.values() for dofs in rows.values() for v in dofs.values()]
    if not any(math.isnan(v.ours) for v in values):
        pytest.skip("no diverged value in this tables.csv")
    assert Tags((paper_root / report.REPORT_FILE).read_text()).has_class("td", "missing")


def test_status_of_a_diverged_run_is_shown_in_the_table(tmp_path):
    path = tmp_path / "tables.csv"
    path.write_text("table,condition,metric,dof,controller,ours,paper,status\n"
                    "2,condition2,IAE,x,ntsmc,nan,5.9162,diverged at 33.748 s\n"
                    "2,condition2,IAE,x,bsmc,1.0,1.1,ok\n")
    text = paper_tables.tables_html(path)
    assert "Table 2 (condition2)" in text
    assert text.count("diverged at 33.748 s") == 1 and text.count("n/a") == 0


@pytest.mark.parametrize("ours, paper, verdict", [
    (1.05, 1.0, "close"), (0.91, 1.0, "close"), (1.2, 1.0, "differs"), (0.5, 1.0, "differs"),
    (math.nan, 1.0, "missing"), (1.0, math.nan, "missing"), (0.1, 0.0, "differs"),
])
def test_value_verdict(ours, paper, verdict):
    assert paper_tables.Value(ours, paper).verdict == verdict


def test_tables_csv_without_a_column_is_rejected(tmp_path):
    path = tmp_path / "tables.csv"
    path.write_text("table,condition,metric,dof,controller,ours\n1,1,IAE,x,bsmc,1\n")
    with pytest.raises(output_folder.OutputFolderError, match="paper"):
        paper_tables.read_tables(path)


def test_report_without_figures_says_how_to_draw_them(tmp_path):
    folder = tmp_path / "bare"
    synthetic_output.write_run_folder(folder, "bare", horizon=5.0, decimation=100)
    text = report.run_report(folder)
    assert "python3 -m uuvtrack.render" in text and "<img" not in text
