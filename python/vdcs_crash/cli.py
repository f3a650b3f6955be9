"""The console entry points: `vdcs-sweep`, `vdcs-optimize`, `vdcs-fmpy-study`.

Each prints a missing extra, a missing FMU folder or study binary as one line (exit status 2:
what to install or give), not a traceback. `vdcs-sweep optimize ...` is `vdcs-optimize ...`.
"""

from __future__ import annotations

import sys
from typing import Callable, Sequence

from . import extras, locate


def _guarded(main: Callable[[list[str]], int], argv: Sequence[str] | None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    try:
        return main(args)
    except (extras.MissingExtra, locate.NotFound) as e:
        print(e, file=sys.stderr)
        return 2


def sweep(argv: Sequence[str] | None = None) -> int:
    """`vdcs-sweep`: a parameter sweep (vdcs_crash.sweep.cli); `vdcs-sweep optimize` optimizes."""
    args = list(sys.argv[1:] if argv is None else argv)
    if args[:1] == ["optimize"]:
        return optimize(args[1:])
    from .sweep import cli
    return _guarded(cli.main, args)


def optimize(argv: Sequence[str] | None = None) -> int:
    """`vdcs-optimize`: Optuna over sweeps (vdcs_crash.optimize)."""
    def main(args: list[str]) -> int:
        from .optimize import main as optimize_main
        code: int = optimize_main(args)
        return code
    return _guarded(main, argv)


def fmpy_study(argv: Sequence[str] | None = None) -> int:
    """`vdcs-fmpy-study`: one run of the study with fmpy (vdcs_crash.fmpy_master)."""
    def main(args: list[str]) -> int:
        from .fmpy_master import main as fmpy_main
        code: int = fmpy_main(args)
        return code
    return _guarded(main, argv)
