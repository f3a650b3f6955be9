"""Headless Chromium driven through the DevTools protocol over a pipe
(--remote-debugging-pipe: file descriptors 3 and 4, JSON messages ended by
NUL), with nothing but the standard library. Used by
tests/python/test_html_page.py and scripts/svg_frame.py.
"""

from __future__ import annotations

import fcntl
import json
import os
import select
import shutil
import subprocess
import time
from collections.abc import Iterator
from typing import Any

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
            # its own process group: the renderer and helper processes end
            # with it (see close)
            start_new_session=True,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        for fd in (to_child, from_child, *high):
            os.close(fd)
        self._buf = b""
        self._id = 0
        self.events: list[dict[str, Any]] = []
        self.session: str | None = None

    def _read(self, timeout: float) -> None:
        """Append what the browser wrote within `timeout` seconds."""
        ready, _, _ = select.select([self._recv], [], [], timeout)
        if not ready:
            return
        chunk = os.read(self._recv, 1 << 20)
        if not chunk:
            raise RuntimeError("chromium closed the DevTools pipe")
        self._buf += chunk

    def _messages(self, timeout: float) -> Iterator[dict[str, Any]]:
        """Messages as they arrive, until `timeout` seconds have passed."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            while b"\0" in self._buf:
                raw, self._buf = self._buf.split(b"\0", 1)
                message: dict[str, Any] = json.loads(raw)
                yield message
            self._read(max(0.0, min(0.2, end - time.monotonic())))

    def call(self, method: str, params: dict[str, Any] | None = None, timeout: float = 60.0,
             session: bool = True) -> dict[str, Any]:
        """Send a command and return its result; events are kept."""
        self._id += 1
        msg: dict[str, Any] = {"id": self._id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        os.write(self._send, json.dumps(msg).encode() + b"\0")
        for m in self._messages(timeout):
            if m.get("id") == self._id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                result: dict[str, Any] = m["result"]
                return result
            self.events.append(m)
        raise TimeoutError(f"{method}: no answer in {timeout} s")

    def wait_event(self, method: str, timeout: float = 60.0) -> dict[str, Any]:
        """The first event `method` seen or arriving within `timeout` seconds."""
        for e in self.events:
            if e.get("method") == method:
                return e
        for m in self._messages(timeout):
            self.events.append(m)
            if m.get("method") == method:
                return m
        raise TimeoutError(f"no {method} in {timeout} s")

    def settle(self, seconds: float) -> None:
        """Collect events for `seconds`."""
        for m in self._messages(seconds):
            self.events.append(m)

    def open(self, url: str) -> None:
        """A new tab, attached, with the event domains on, showing `url` loaded."""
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
        """End the browser started by this object and its helper processes.

        Asked to close first; the helpers (renderer, zygote, crash handler)
        still writing into the profile would otherwise make its removal
        fail. Then the process group this object started is ended.
        """
        try:
            self.call("Browser.close", session=False, timeout=10.0)
        except (RuntimeError, TimeoutError, OSError):
            pass
        try:
            self.proc.wait(timeout=10.0)
        except subprocess.TimeoutExpired:
            pass
        try:
            os.killpg(self.proc.pid, 9)
        except ProcessLookupError:
            pass
        self.proc.wait()
        time.sleep(0.2)
        os.close(self._send)
        os.close(self._recv)


def problems(events: list[dict[str, Any]]) -> list[str]:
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


