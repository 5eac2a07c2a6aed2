"""The files render writes: every figure as a valid PNG and SVG, figures.json with the
paper's figure numbers, report.html, nothing half-written left behind."""
import json
import xml.etree.ElementTree as ET

import pytest
from matplotlib import image

from uuvtrack import paper_figures, plots, report

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
SVG_ROOT = "{http://www.w3.org/2000/svg}svg"


def expected_files() -> list:
    """File names every rendered run folder holds."""
    names = [f"{spec.name}.{fmt}" for spec in paper_figures.FIGURES for fmt in plots.DEFAULT_FORMATS]
    return names + [plots.CATALOG_FILE, report.REPORT_FILE]


def test_every_expected_file_exists(run_folders):
    for folder in run_folders:
        missing = [name for name in expected_files() if not (folder / name).is_file()]
        assert not missing, f"{folder}: missing {missing}"


def test_pngs_are_valid_images(run_folders):
    for folder in run_folders:
        for spec in paper_figures.FIGURES:
            path = folder / f"{spec.name}.png"
            assert path.read_bytes()[:8] == PNG_SIGNATURE, path
            pixels = image.imread(path)
            height, width = pixels.shape[:2]
            assert width >= 600 and height >= 400, (path, width, height)
            assert pixels.std() > 0.01, f"{path} is blank"


def test_svgs_are_valid_svg_documents(run_folders):
    for folder in run_folders:
        for spec in paper_figures.FIGURES:
            root = ET.parse(folder / f"{spec.name}.svg").getroot()
            assert root.tag == SVG_ROOT


def test_catalog_lists_every_figure_with_its_files(run_folders):
    for folder in run_folders:
        catalog = json.loads((folder / plots.CATALOG_FILE).read_text())
        assert [e["name"] for e in catalog["figures"]] == (
            [s.name for s in paper_figures.FIGURES] + ["fig-top-view"])
        for entry in catalog["figures"]:
            for name in entry["files"].values():
                assert (folder / name).is_file()


@pytest.mark.parametrize("condition, first", [(1, 2), (2, 9), (3, 16)])
def test_catalog_numbers_figures_as_the_paper(paper_root, condition, first):
    catalog = json.loads((paper_root / f"condition{condition}" / plots.CATALOG_FILE).read_text())
    assert catalog["condition"] == condition
    numbers = [e["paper_figure"] for e in catalog["figures"]]
    assert numbers == list(range(first, first + 7)) + [None]  # the top view is not the paper's
    assert catalog["figures"][0]["paper_caption"] == (
        f"Fig. {first} Tracking trajectory under condition {condition}")
    assert catalog["figures"][6]["paper_caption"].startswith(
        f"Fig. {first + 6} Underwater disturbance and observed values")
    # The paper prints captions under these figures only; the others' captions are ours.
    captioned = {2: "Tracking trajectory", 8: "Underwater disturbance and observed values",
                 9: "Tracking trajectory", 11: "Pose tracking errors",
                 14: "Velocity tracking errors", 15: "Underwater disturbance and observed values",
                 16: "Tracking trajectory", 22: "Underwater disturbance and observed values"}
    for entry in catalog["figures"]:
        number = entry["paper_figure"]
        if number in captioned:
            assert entry["caption_by"] == "paper"
            assert entry["paper_caption"] == f"Fig. {number} {captioned[number]} under condition {condition}"
        else:
            assert entry["caption_by"] == "uuvtrack" and entry["paper_caption"] is None, number


def test_run_outside_the_paper_has_no_paper_numbers(tmp_path):
    catalog = plots.catalog(tmp_path / "my-run", {"name": "my-scenario"})
    assert catalog["condition"] is None
    assert all(e["paper_figure"] is None for e in catalog["figures"])
    assert all(e["paper_caption"] is None and e["caption_by"] == "uuvtrack" for e in catalog["figures"])


def test_paper_folder_has_its_summary_report(paper_root):
    assert (paper_root / report.REPORT_FILE).is_file()


def test_no_temporary_files_left(run_root, paper_root):
    for root in (run_root, paper_root):
        leftovers = [p for p in root.rglob("*.tmp")]
        assert not leftovers
