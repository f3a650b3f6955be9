"""The study's results/index.html in a real headless browser.

Runs the study, opens index.html from the file system in Debian's
Chromium (driven through the DevTools protocol over a pipe, so nothing
but the standard library is needed), opens every collapsed section, and
fails if an image or animation does not load, a request fails or the
console shows an error. The screenshots (the first screen, and the whole
page at half size) are written to target/html-report/screenshot.png and
page.png for whoever changes the page to look at.

Without Chromium the test is skipped, unless VDCS_REQUIRE_CHROMIUM is set
(.ci/run sets it and installs chromium).
"""

from __future__ import annotations

import base64
import os
import pathlib
import shutil
import subprocess
import tempfile

import pytest

from vdcs_crash.testing.checkout import ROOT
from vdcs_crash.testing.headless_chromium import Browser, chromium, problems

# Loads the images of the sections open as the page opens (lazy ones too).
LOAD_SHOWN = """
(async () => {
  const shown = [...document.images].filter(i => i.offsetParent !== null);
  shown.forEach(i => { i.loading = 'eager'; });
  await Promise.all(shown.map(i => i.complete ? null :
    new Promise(done => { i.addEventListener('load', done); i.addEventListener('error', done); })));
  return shown.length;
})()
"""

# Opens every <details> and animation panel, makes the lazy images eager, and loads every
# image's file once more on its own: the result lists what did not load.
CHECK_IMAGES = """
(async () => {
  document.querySelectorAll('details').forEach(d => { d.open = true; });
  document.querySelectorAll('.panels figure').forEach(f => { f.style.display = 'block'; });
  const imgs = [...document.images];
  imgs.forEach(i => { i.loading = 'eager'; });
  const fresh = src => new Promise(done => {
    const im = new Image();
    im.onload = () => done(im.naturalWidth > 0);
    im.onerror = () => done(false);
    im.src = src;
  });
  const out = [];
  for (const i of imgs) {
    out.push({src: i.getAttribute('src'), ok: await fresh(i.src)});
  }
  await Promise.all(imgs.map(i => i.complete ? null :
    new Promise(done => { i.addEventListener('load', done); i.addEventListener('error', done); })));
  return out.map((o, k) => ({...o, ok: o.ok && imgs[k].complete && imgs[k].naturalWidth > 0}));
})()
"""


def inspect(page: pathlib.Path, screenshot: pathlib.Path | None = None) -> tuple[list[str], list[str], int]:
    """(images that did not load, page problems, images checked)."""
    exe = chromium()
    if exe is None:
        if os.environ.get("VDCS_REQUIRE_CHROMIUM"):
            pytest.fail("chromium is required (VDCS_REQUIRE_CHROMIUM) but not installed")
        pytest.skip("chromium not installed (apt-get install chromium)")
    with tempfile.TemporaryDirectory(prefix="vdcs-chromium-", ignore_cleanup_errors=True) as profile:
        b = Browser(exe, profile)
        try:
            b.open(page.resolve().as_uri())
            # let the open animations run a little before the picture
            b.settle(1.5)
            if screenshot is not None:
                # the first screen as it opens, and the whole page at half size
                shot = b.call("Page.captureScreenshot", {"format": "png"})
                screenshot.write_bytes(base64.b64decode(shot["data"]))
                b.call("Runtime.evaluate", {"expression": LOAD_SHOWN, "awaitPromise": True})
                size = b.call("Page.getLayoutMetrics")["cssContentSize"]
                clip = {"x": 0, "y": 0, "width": size["width"], "height": size["height"], "scale": 0.5}
                shot = b.call("Page.captureScreenshot", {"format": "png", "clip": clip, "captureBeyondViewport": True})
                screenshot.with_name("page.png").write_bytes(base64.b64decode(shot["data"]))
            r = b.call("Runtime.evaluate", {"expression": CHECK_IMAGES, "awaitPromise": True, "returnByValue": True})
            if "exceptionDetails" in r:
                raise RuntimeError(f"the image check failed: {r['exceptionDetails']}")
            images = r["result"]["value"]
            b.settle(0.5)
            return [i["src"] for i in images if not i["ok"]], problems(b.events), len(images)
        finally:
            b.close()


def test_the_checker_sees_a_broken_image_and_a_console_error(tmp_path):
    """The test below can fail: a missing file and a console error are caught."""
    (tmp_path / "ok.svg").write_text('<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"/>')
    page = tmp_path / "index.html"
    page.write_text('<!DOCTYPE html><html><body><img src="ok.svg"><details><summary>x</summary>'
                    '<img src="missing.png" loading="lazy"></details>'
                    '<script>console.error("boom")</script></body></html>')
    broken, found, n = inspect(page)
    assert n == 2
    assert broken == ["missing.png"]
    assert any("boom" in p for p in found), found


@pytest.fixture(scope="module")
def study_page(fmus_dir: str, study_bin: str) -> pathlib.Path:
    """A default study's results folder under target/html-report (run once for this module)."""
    out = ROOT / "target" / "html-report"
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([study_bin, "--fmus", fmus_dir, "--out", str(out / "results"), "--threads", "1", "--no-ssp"],
                   check=True, stdout=subprocess.DEVNULL)
    return out / "results"


def test_every_image_and_animation_of_the_page_loads(study_page: pathlib.Path) -> None:
    out = study_page.parent
    page = study_page / "index.html"
    shot = out / "screenshot.png"
    broken, found, n = inspect(page, shot)
    assert not broken, f"did not load: {broken}"
    assert not found, found
    runs = len(list((study_page / "animations").glob("*.svg")))
    figures = len(list((study_page / "figures").glob("*.png")))
    assert runs == 40 and n == runs + figures, (n, runs, figures)
    assert shot.stat().st_size > 10_000
    print(f"screenshot: {shot}")


# The page's headings, and the tables of model / paper cells that need a
# horizontal scroll bar, in a window 1400 px wide.
LAYOUT = """
(() => {
  const headings = [...document.querySelectorAll('h1, h2, h3')].map(h => h.textContent);
  const wide = [...document.querySelectorAll('table')]
    .filter(t => t.querySelector('td.in, td.out, td.ref, td.free'))
    .filter(t => t.scrollWidth > t.clientWidth + 1)
    .map(t => (t.previousElementSibling || {}).textContent + ': ' + t.scrollWidth + ' > ' + t.clientWidth);
  const first = document.querySelector('h2').textContent;
  return {headings, wide, first};
})()
"""


def normalized(text: str) -> str:
    """A heading's text without markdown marks, case and runs of whitespace."""
    return " ".join(text.replace("`", "").lower().split())


def report_headings(report: pathlib.Path) -> list[str]:
    """Every section heading (#, ##, ###) of report.md."""
    return [normalized(line.lstrip("#")) for line in report.read_text().splitlines()
            if line.startswith("#") and line.lstrip("#").startswith(" ")]


def test_the_page_has_every_section_of_report_md_and_fits_1400_px(study_page: pathlib.Path) -> None:
    """The page shows the whole study: each heading of report.md is a heading of index.html,
    the page opens on the summary, and the model-against-paper tables need no scroll bar at 1400 px."""
    exe = chromium()
    if exe is None:
        if os.environ.get("VDCS_REQUIRE_CHROMIUM"):
            pytest.fail("chromium is required (VDCS_REQUIRE_CHROMIUM) but not installed")
        pytest.skip("chromium not installed (apt-get install chromium)")
    wanted = report_headings(study_page / "report.md")
    assert "reduction by abs + under-pitch against free rolling (full frontal)" in wanted
    assert "offset frontal impact, every case" in wanted
    with tempfile.TemporaryDirectory(prefix="vdcs-chromium-", ignore_cleanup_errors=True) as profile:
        b = Browser(exe, profile)
        try:
            b.open((study_page / "index.html").resolve().as_uri())
            b.call("Emulation.setDeviceMetricsOverride",
                   {"width": 1400, "height": 1000, "deviceScaleFactor": 1, "mobile": False})
            b.settle(0.5)
            r = b.call("Runtime.evaluate", {"expression": LAYOUT, "returnByValue": True})["result"]["value"]
        finally:
            b.close()
    shown = {normalized(h) for h in r["headings"]}
    missing = [h for h in wanted if h not in shown]
    assert not missing, f"sections of report.md missing from index.html: {missing}"
    assert normalized(r["first"]) == "summary", r["first"]
    assert not r["wide"], f"tables wider than a 1400 px window: {r['wide']}"
    html = (study_page / "index.html").read_text()
    assert "maximum pitch acceleration within 10 %" in html, "the controlled pitch-acceleration check"
