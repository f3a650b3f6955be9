"""One frame of an animated SVG (the study's animations/*.svg) as a PNG.

    python scripts/svg_frame.py results/animations/full_under_pitch_70kmh.svg \
        --at 2.88 --out frame.png

`--at` is the playback time in seconds: the study's animations play the
1.48 s before the crash window in real time, then the window (impact - 20 ms
to impact + 300 ms) 20 times slower, so impact + t ms is at
1.48 + 0.02 * 20 + t / 1000 * 20 s (impact + 50 ms: 2.88 s).
Needs Chromium (apt-get install chromium).
"""

from __future__ import annotations

import argparse
import base64
import pathlib
import sys
import tempfile

from vdcs_crash.testing.headless_chromium import Browser, chromium

FREEZE = """
(() => {
  const svg = document.documentElement;
  svg.pauseAnimations();
  svg.setCurrentTime(%f);
  const r = svg.getBoundingClientRect();
  return [r.width, r.height];
})()
"""


def frame(svg: pathlib.Path, at: float, out: pathlib.Path, scale: float) -> None:
    """Write the frame at playback time `at` [s] of `svg` to `out`."""
    exe = chromium()
    if exe is None:
        sys.exit("svg_frame: chromium not installed (apt-get install chromium)")
    with tempfile.TemporaryDirectory(prefix="vdcs-frame-", ignore_cleanup_errors=True) as profile:
        b = Browser(exe, profile)
        try:
            b.open(svg.resolve().as_uri())
            r = b.call("Runtime.evaluate", {"expression": FREEZE % at, "returnByValue": True})
            width, height = r["result"]["value"]
            clip = {"x": 0, "y": 0, "width": width, "height": height, "scale": scale}
            shot = b.call("Page.captureScreenshot", {"format": "png", "clip": clip})
            out.write_bytes(base64.b64decode(shot["data"]))
        finally:
            b.close()


def main() -> None:
    """Command line."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("svg", type=pathlib.Path)
    ap.add_argument("--at", type=float, required=True, help="playback time [s]")
    ap.add_argument("--out", type=pathlib.Path, required=True)
    ap.add_argument("--scale", type=float, default=1.0)
    a = ap.parse_args()
    if not a.svg.is_file():
        sys.exit(f"svg_frame: {a.svg}: no such file")
    frame(a.svg, a.at, a.out, a.scale)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
