"""The console entry points: `vdcs-sweep`, `vdcs-optimize`, `vdcs-fmpy-study`.

Each prints a missing extra, a missing FMU folder or study binary as one line (exit status 2:
what to install or give), not a traceback. `vdcs-sweep optimize ...` is `vdcs-optimize ...`.
`--engine-bin PATH` also names the binary the study's rules are read from (vdcs_crash.rules,
when the modules load): it is taken from the command line before anything else.
"""

from __future__ import annotations

import os
import sys
from typing import Callable, Sequence

from . import extras, locate


def _engine_bin_first(args: list[str]) -> None:
    """`--engine-bin PATH` (or `--engine-bin=PATH`) as VDCS_STUDY_BIN of this process, so that the
    study's rules come from that binary too."""
    for i, a in enumerate(args):
        if a == "--engine-bin" and i + 1 < len(args):
            os.environ[locate.STUDY_BIN_ENV] = args[i + 1]
        elif a.startswith("--engine-bin="):
            os.environ[locate.STUDY_BIN_ENV] = a.split("=", 1)[1]


def _guarded(main: Callable[[list[str]], int], argv: Sequence[str] | None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    _engine_bin_first(args)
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

    def main(a: list[str]) -> int:
        from .sweep import cli
        code: int = cli.main(a)
        return code
    return _guarded(main, args)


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
