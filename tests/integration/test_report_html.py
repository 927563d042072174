"""Integration test of the validation report: ``python -m validation --out DIR`` with the real
``tables`` part (and the real FMU build), then the page is opened.

Acceptance (issue 5, part 5): "The report opens in a browser with every figure present (a test
renders it headless or checks every referenced file exists and is a valid PNG)". Both are done:

* every ``src``/``href`` of ``index.html`` that is a file exists; every ``<img>`` is a PNG (the
  8-byte signature of the PNG specification, section 5.2) that Pillow opens and verifies;
* if ``chromium`` is installed, it renders the page headless (``--dump-dom``) with a probe script
  that counts images the browser could not decode, and takes a screenshot. CI does not need
  chromium: the test is skipped with the reason when it is absent.

The references compared in the page are those of ``validation.tables`` (paper Tables 1-2 and the
text numbers); this test checks the page against ``results.json``, not the physics.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess

import pytest
from PIL import Image

from validation import __main__ as cli
from validation import fmu_step, report
from validation.results import read_results

# Chromium's name on Debian ("apt-get install -y chromium") and elsewhere.
CHROMIUM = next((shutil.which(name) for name in ("chromium", "chromium-browser", "google-chrome")
                 if shutil.which(name)), None)

PROBE_SCRIPT = """<script>
window.addEventListener("load", () => {
  const broken = [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).length;
  document.body.setAttribute("data-images", String(document.images.length));
  document.body.setAttribute("data-broken-images", String(broken));
});
</script>"""


@pytest.fixture(scope="module")
def tables_report(tmp_path_factory):
    """The report of a full run (FMU build + the real ``tables`` part)."""
    out_dir = tmp_path_factory.mktemp("report")
    saved = dict(cli.PART_TARGETS)
    cli.PART_TARGETS.clear()
    cli.PART_TARGETS["tables"] = saved["tables"]
    try:
        code = cli.main(["--out", str(out_dir)])
    finally:
        cli.PART_TARGETS.clear()
        cli.PART_TARGETS.update(saved)
    return code, out_dir


def test_run_succeeds_and_builds_the_fmu(tables_report):
    code, out_dir = tables_report
    assert code == 0
    assert fmu_step.fmu_path(out_dir).is_file()
    outcomes = {o.name: o.status for o in report.read_part_outcomes(out_dir)}
    assert outcomes == {"fmu": "ran", "tables": "ran"}


def test_results_json_has_the_schema(tables_report):
    _, out_dir = tables_report
    data = json.loads((out_dir / "results.json").read_text(encoding="utf-8"))
    assert data["checks"], "no checks"
    for record in data["checks"]:
        assert {"id", "value", "reference", "unit", "tolerance", "source", "status"} <= set(record)


def test_every_referenced_file_exists_and_every_image_is_a_valid_png(tables_report):
    _, out_dir = tables_report
    page = (out_dir / report.REPORT_FILE).read_text(encoding="utf-8")
    targets = report.referenced_files(page)
    images = re.findall(r'<img src="([^"]+)"', page)
    assert len(images) >= 4, "the tables part draws four figures (validation/figures_tables.py)"
    for target in targets:
        assert (out_dir / target).is_file(), f"{target} is referenced by index.html but missing"
    for image in images:
        path = out_dir / image
        assert path.read_bytes()[:8] == report.PNG_SIGNATURE, image
        with Image.open(path) as opened:
            opened.verify()
        with Image.open(path) as opened:
            assert opened.format == "PNG" and min(opened.size) > 100, image


def test_page_counts_match_results_json(tables_report):
    _, out_dir = tables_report
    records = read_results(out_dir)
    counts = report.count_outcomes(records)
    page = (out_dir / report.REPORT_FILE).read_text(encoding="utf-8")
    assert f"<th>checks</th><td>{counts['total']}</td>" in page
    assert f'<th>passed</th><td class="pass">{counts[report.OUTCOME_PASS]}</td>' in page
    for record in records:  # each check appears as a row with its id and its source
        assert f"<code>{record['id']}</code>" in page
        assert report.html.escape(record["source"]) in page


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (apt-get install -y chromium); "
                                             "the file and PNG checks above still run")
def test_page_renders_headless_with_every_image_decoded(tables_report, tmp_path):
    _, out_dir = tables_report
    page = (out_dir / report.REPORT_FILE).read_text(encoding="utf-8")
    probe = out_dir / "probe_for_test.html"  # same folder, so the relative figure paths resolve
    probe.write_text(page.replace("</body>", PROBE_SCRIPT + "</body>"), encoding="utf-8")
    common = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
              "--virtual-time-budget=5000"]
    try:
        dom = subprocess.run(common + ["--dump-dom", probe.as_uri()], capture_output=True, text=True,
                             timeout=60).stdout
        shot = tmp_path / "screenshot.png"
        subprocess.run(common + ["--window-size=1400,2000", f"--screenshot={shot}", probe.as_uri()],
                       capture_output=True, text=True, timeout=60)
    finally:
        probe.unlink()
    images = re.search(r'data-images="(\d+)"', dom)
    broken = re.search(r'data-broken-images="(\d+)"', dom)
    assert images and broken, "the probe script did not run: chromium did not render the page"
    assert int(images.group(1)) == len(re.findall(r"<img ", page))
    assert broken.group(1) == "0", f"{broken.group(1)} image(s) could not be decoded by chromium"
    with Image.open(shot) as opened:
        extrema = opened.convert("L").getextrema()
    assert extrema[0] < extrema[1], "the screenshot is blank"
