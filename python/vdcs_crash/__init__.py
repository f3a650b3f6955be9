"""vdcs_crash: the Python side of the VDCS crash co-simulation (Elkady & Elmarakbi 2012).

The notebook API (`vdcs_crash.api`, re-exported here): `run_case`, `grid`, `run_sweep`,
`load_sweep`, `run_optimization`, `load_study`. The modules, one concern each:

- `rules`: the study's rules, read from `study --describe-json`;
- `fmpy_master`: the study's master in Python with fmpy (the oracle of the Rust master);
- `sweep`: points, engines, executors (process pool, Dask), the results table, `vdcs-sweep`;
- `optimize`: Optuna on the sweeps, `vdcs-optimize`;
- `figures`: matplotlib figures;
- `testing`: helpers of the test suite;
- `locate`: where the FMUs and the study binary are; `extras`: the optional dependencies.

Command lines: `vdcs-sweep`, `vdcs-optimize`, `vdcs-fmpy-study` (vdcs_crash.cli).
"""

from .api import StudyResults, grid, load_study, load_sweep, run_case, run_optimization, run_sweep

__version__ = "0.1.0"

__all__ = ["StudyResults", "grid", "load_study", "load_sweep", "run_case", "run_optimization", "run_sweep"]
