"""A CrashPlant started late runs as one started at 0 (fmpy's own loop)."""
from __future__ import annotations

import pytest
from fmpy import simulate_fmu


def test_a_start_at_1e9_s_crashes_as_a_start_at_0(fmus_dir: str) -> None:
    """The plant integrates on the time since its start: at 1e9 s the run
    once ended in "more than 2000000 internal steps" before the barrier."""
    v0 = 40 / 3.6
    out = []
    for t0 in (0.0, 1e9):
        r = simulate_fmu(f"{fmus_dir}/CrashPlant.fmu", start_time=t0, stop_time=t0 + 3.0, output_interval=1e-3,
                         start_values={"v0": v0, "d0": 1.5 * v0}, output=["max_crush", "max_pitch", "impact_time"])
        out.append((r["max_crush"][-1], r["max_pitch"][-1], r["impact_time"][-1] - t0))
    (c0, p0, i0), (c1, p1, i1) = out
    assert c0 > 0.3
    # fmpy's step sizes are differences of absolute times, which at 1e9 s
    # carry 1e-7 s of rounding; the maxima move by parts in 1e9
    assert c1 == pytest.approx(c0, rel=1e-6) and p1 == pytest.approx(p0, rel=1e-6)
    assert i1 == pytest.approx(i0, abs=1e-6)
