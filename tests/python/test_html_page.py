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
import fcntl
import json
import os
import pathlib
import select
import shutil
import subprocess
import tempfile
import time

import pytest

from conftest import ROOT

FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-extensions",
    "--remote-debugging-pipe",
]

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


def chromium() -> str | None:
    """The browser executable, or None."""
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


class Browser:
    """Headless Chromium with the DevTools protocol on file descriptors 3/4."""

    def __init__(self, exe: str, profile: str) -> None:
        to_child, self._send = os.pipe()
        self._recv, from_child = os.pipe()
        # out of the way of 3 and 4 before they are placed there
        high = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (to_child, from_child)]

        def place() -> None:
            os.dup2(high[0], 3)
            os.dup2(high[1], 4)

        self.proc = subprocess.Popen(
            [exe, *FLAGS, f"--user-data-dir={profile}", "about:blank"],
            preexec_fn=place,
            close_fds=False,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        for fd in (to_child, from_child, *high):
            os.close(fd)
        self._buf = b""
        self._id = 0
        self.events: list[dict] = []
        self.session: str | None = None

    def _read(self, timeout: float) -> None:
        ready, _, _ = select.select([self._recv], [], [], timeout)
        if not ready:
            return
        chunk = os.read(self._recv, 1 << 20)
        if not chunk:
            raise RuntimeError("chromium closed the DevTools pipe")
        self._buf += chunk

    def _messages(self, timeout: float):
        """Messages as they arrive, until `timeout` seconds have passed."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            while b"\0" in self._buf:
                raw, self._buf = self._buf.split(b"\0", 1)
                yield json.loads(raw)
            self._read(max(0.0, min(0.2, end - time.monotonic())))

    def call(self, method: str, params: dict | None = None, timeout: float = 60.0, session: bool = True) -> dict:
        """Send a command and return its result; events are kept."""
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        os.write(self._send, json.dumps(msg).encode() + b"\0")
        for m in self._messages(timeout):
            if m.get("id") == self._id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m["result"]
            self.events.append(m)
        raise TimeoutError(f"{method}: no answer in {timeout} s")

    def wait_event(self, method: str, timeout: float = 60.0) -> dict:
        for e in self.events:
            if e.get("method") == method:
                return e
        for m in self._messages(timeout):
            self.events.append(m)
            if m.get("method") == method:
                return m
        raise TimeoutError(f"no {method} in {timeout} s")

    def settle(self, seconds: float) -> None:
        for m in self._messages(seconds):
            self.events.append(m)

    def open(self, url: str) -> None:
        target = self.call("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        self.session = self.call(
            "Target.attachToTarget", {"targetId": target, "flatten": True}, session=False
        )["sessionId"]
        for domain in ("Runtime", "Log", "Page", "Network"):
            self.call(f"{domain}.enable")
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": 1100, "height": 1400, "deviceScaleFactor": 1, "mobile": False})
        self.events.clear()
        self.call("Page.navigate", {"url": url})
        self.wait_event("Page.loadEventFired")

    def close(self) -> None:
        self.proc.kill()
        self.proc.wait()
        os.close(self._send)
        os.close(self._recv)


def problems(events: list[dict]) -> list[str]:
    """Console errors, uncaught exceptions and failed requests."""
    out = []
    for e in events:
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            out.append("console: " + " ".join(str(a.get("value", a.get("description"))) for a in p["args"]))
        elif m == "Runtime.exceptionThrown":
            out.append("exception: " + p["exceptionDetails"].get("text", ""))
        elif m == "Log.entryAdded" and p["entry"]["level"] == "error":
            out.append(f"log: {p['entry']['text']} {p['entry'].get('url', '')}")
        elif m == "Network.loadingFailed":
            out.append(f"request failed: {p.get('errorText')}")
    return out


def inspect(page: pathlib.Path, screenshot: pathlib.Path | None = None) -> tuple[list[str], list[str], int]:
    """(images that did not load, page problems, images checked)."""
    exe = chromium()
    if exe is None:
        if os.environ.get("VDCS_REQUIRE_CHROMIUM"):
            pytest.fail("chromium is required (VDCS_REQUIRE_CHROMIUM) but not installed")
        pytest.skip("chromium not installed (apt-get install chromium)")
    with tempfile.TemporaryDirectory(prefix="vdcs-chromium-") as profile:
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


def test_every_image_and_animation_of_the_page_loads(fmus_dir, study_bin):
    out = ROOT / "target" / "html-report"
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([study_bin, "--fmus", fmus_dir, "--out", str(out / "results"), "--threads", "1", "--no-ssp"],
                   check=True, stdout=subprocess.DEVNULL)
    page = out / "results" / "index.html"
    shot = out / "screenshot.png"
    broken, found, n = inspect(page, shot)
    assert not broken, f"did not load: {broken}"
    assert not found, found
    runs = len(list((out / "results" / "animations").glob("*.svg")))
    figures = len(list((out / "results" / "figures").glob("*.png")))
    assert runs == 40 and n == runs + figures, (n, runs, figures)
    assert shot.stat().st_size > 10_000
    print(f"screenshot: {shot}")
