"""report.html in a real browser (headless Debian Chromium, network off): every image
decodes, nothing is logged to the console, and a screenshot is kept as a test artefact.

The probe is a copy of the report with a small script that writes, on load, the decoded
size of every image and every error event into the DOM, which ``--dump-dom`` prints. The
copy's Content-Security-Policy only gains ``script-src 'unsafe-inline'`` for the probe, so
anything the report tried to load from elsewhere would still be blocked and logged.

Screenshots go to $UUVTRACK_ARTIFACTS_DIR, else build/test-artifacts/ in the repository.
"""
import html
import json
import os
import re
import subprocess
from pathlib import Path

import pytest
from matplotlib import image

from uuvtrack import html_parts, report

CHROMIUM = Path("/usr/bin/chromium")
pytestmark = pytest.mark.skipif(
    not CHROMIUM.exists(),
    reason="no /usr/bin/chromium: `apt-get install -y chromium` for the browser test")

REPO = Path(__file__).resolve().parents[2]
ARTIFACTS = Path(os.environ.get("UUVTRACK_ARTIFACTS_DIR", REPO / "build" / "test-artifacts"))
TIMEOUT_S = 120
PROBE_ID = "uuvtrack-probe"
PROBE = """<script>
(function () {
  var errors = [];
  window.addEventListener('error', function (e) {
    errors.push(String(e.message || (e.target && (e.target.src || e.target.href)) || 'error'));
  }, true);
  window.addEventListener('load', function () {
    var images = Array.prototype.map.call(document.images, function (img) {
      return {alt: img.alt, complete: img.complete, width: img.naturalWidth,
              height: img.naturalHeight};
    });
    var pre = document.createElement('pre');
    pre.id = '%s';
    pre.textContent = JSON.stringify({images: images, errors: errors});
    document.body.appendChild(pre);
  });
})();
</script>""" % PROBE_ID


def chromium(profile: Path, *args: str) -> subprocess.CompletedProcess:
    """Run headless Chromium with networking disabled; returns the finished process."""
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={profile}", "--proxy-server=127.0.0.1:9",
             "--host-resolver-rules=MAP * ~NOTFOUND", "--hide-scrollbars"]
    return subprocess.run([str(CHROMIUM), *flags, *args], capture_output=True, text=True,
                          timeout=TIMEOUT_S, check=False)


def probe(report_path: Path, tmp_path: Path) -> tuple:
    """(probe result, console lines) of the report loaded in Chromium."""
    text = report_path.read_text(encoding="utf-8")
    policy = html_parts.CONTENT_SECURITY_POLICY
    assert policy in text
    text = text.replace(policy, policy + "; script-src 'unsafe-inline'", 1)
    text = text.replace("<head>\n", "<head>\n" + PROBE + "\n", 1)
    copy = report_path.with_name("probe-" + report_path.name)  # same folder: same links
    copy.write_text(text, encoding="utf-8")
    try:
        done = chromium(tmp_path / "profile", "--enable-logging=stderr", "--v=0",
                        "--virtual-time-budget=5000", "--dump-dom", copy.as_uri())
    finally:
        copy.unlink()
    match = re.search(rf'<pre id="{PROBE_ID}">(.*?)</pre>', done.stdout, re.S)
    assert match, f"probe did not run (exit {done.returncode}): {done.stderr[-2000:]}"
    console = [line for line in done.stderr.splitlines() if ":CONSOLE" in line]
    return json.loads(html.unescape(match.group(1))), console


def reports(run_folders, paper_root) -> list:
    """The reports to load: each run folder's and the paper summary."""
    return [f / report.REPORT_FILE for f in run_folders] + [paper_root / report.REPORT_FILE]


def test_every_image_decodes_and_the_console_stays_quiet(run_folders, paper_root, tmp_path):
    for path in reports(run_folders, paper_root):
        result, console = probe(path, tmp_path)
        assert result["images"], f"{path}: no images"
        broken = [i for i in result["images"] if not i["complete"] or i["width"] == 0]
        assert not broken, f"{path}: images that did not decode: {broken}"
        assert not result["errors"], f"{path}: {result['errors']}"
        assert not console, f"{path}: console messages: {console}"


def test_probe_notices_a_broken_image(run_folders, tmp_path):
    folder = tmp_path / "broken"
    folder.mkdir()
    path = folder / report.REPORT_FILE
    good = (run_folders[0] / report.REPORT_FILE).read_text(encoding="utf-8")
    path.write_text(good.replace("</body>", '<img src="data:image/png;base64,AAAA"></body>'),
                    encoding="utf-8")
    result, _ = probe(path, tmp_path)
    assert [i for i in result["images"] if i["width"] == 0]


def test_screenshot(run_folders, paper_root, tmp_path, capsys):
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    shots = {"report-run.png": run_folders[0] / report.REPORT_FILE,
             "report-paper.png": paper_root / report.REPORT_FILE}
    for name, path in shots.items():
        target = ARTIFACTS / name
        if target.exists():
            target.unlink()
        done = chromium(tmp_path / "profile", "--window-size=1280,4000",
                        f"--screenshot={target}", path.as_uri())
        assert target.is_file(), f"no screenshot (exit {done.returncode}): {done.stderr[-2000:]}"
        pixels = image.imread(target)
        assert pixels.shape[:2] == (4000, 1280)
        assert pixels.std() > 0.05, "screenshot is blank"
        with capsys.disabled():
            print(f"\nscreenshot of {path}: {target}")



def test_the_helix_report_shows_its_true_start_in_the_browser(tmp_path):
    """A geometric reference's report, as Chromium shows it: the start is the helix's own
    (eta_d(0) = [2, 0, 5, 0, 0, pi/2]), not the Eq. 11 reference's tau_d, and its images decode."""
    cli = os.environ.get("UUVTRACK_CLI", str(REPO / "build" / "uuvtrack"))
    if not os.access(cli, os.X_OK):
        pytest.skip(f"no CLI at {cli} (set UUVTRACK_CLI)")
    out = tmp_path / "helix"
    done = subprocess.run([cli, "run", str(REPO / "scenarios" / "bluerov2" / "helix.yaml"),
                           "--out", str(out), "--controller", "fdo-ntsmc",
                           "--set", "simulation.horizon=2", "--set", "simulation.settling_time=1"],
                          capture_output=True, text=True, timeout=300, check=False,
                          env=dict(os.environ, UUVTRACK_PYTHON="/usr/bin/python3"))
    assert done.returncode == 0, done.stderr
    page = out / report.REPORT_FILE
    result, console = probe(page, tmp_path)
    assert result["images"] and not result["errors"] and not console, (result, console)
    shown = chromium(tmp_path / "profile", "--virtual-time-budget=5000", "--dump-dom",
                     page.as_uri()).stdout
    text = html.unescape(re.sub(r"<[^>]+>", " ", shown))
    assert "the reference's start" in text
    assert "1.571" in text  # pi/2, the helix's start heading
    assert "τ_d(t)" not in text  # tau_d belongs to the Eq. 11 reference only
