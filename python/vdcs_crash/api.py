"""The notebook API: one case, a sweep, an optimization, a study's results -- as dicts and
pandas DataFrames.

    import vdcs_crash as vc
    row = vc.run_case("full", "abs", 55.0, {"CrashPlant.mu_o": 0.8})
    df = vc.run_sweep(vc.grid({"case": ["under_pitch"], "speed_kmh": [55, 70],
                               "rail_scale": [0.9, 1.1]}), "sweep.csv")
    best = vc.run_optimization({"ActiveSuspension.target_pitch_gain": (0.0, 0.01)}, "max_pitch_deg",
                       storage="opt.db", trials=10)
    study = vc.load_study("results")          # study.csv, runs.csv of `study --out results`

The FMUs and the study binary are found as on the command lines (vdcs_crash.locate): the
`fmus` and `engine_bin` arguments, else VDCS_FMUS and VDCS_STUDY_BIN, else the checkout the
package was installed from. `fmi=3` runs the FMI 3.0 FMUs (the same models, the same metrics
bit for bit): the `fmi3/` subfolder of that FMU folder unless `fmus` names one. Parameter
names and values are those of the sweeps (docs/sweeps.md): `Component.variable`,
`rail_scale`, `under_pitch_target_deg`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Mapping, Sequence

from . import extras, locate

if TYPE_CHECKING:
    import pandas as pd

Point = Mapping[str, Any]


def grid(axes: Mapping[str, Sequence[Any]], base: Point | None = None) -> list[dict[str, Any]]:
    """The points of a grid: the Cartesian product of `axes` {name: [values]} (first axis
    slowest) on top of `base`; scenario, case and speed_kmh default to full, under_pitch, 70."""
    from .sweep import points
    out: list[dict[str, Any]] = points.grid({k: list(v) for k, v in axes.items()}, dict(base or {}))
    return out


def run_case(scenario: str = "full", case: str = "abs", speed_kmh: float = 70.0,
             params: Point | None = None, *, fmus: str | None = None, engine: str = "rust",
             engine_bin: str | None = None, step: float | None = None, fmi: int = 2) -> dict[str, Any]:
    """One run of the study: `case` in `scenario` at the nominal impact speed `speed_kmh`, with
    `params` changed, on the `engine` ("rust": the study binary; "fmpy": fmpy in this process),
    through FMI `fmi` (2 or 3). Returns the sweep table's row: the parameters, the metrics of
    study.csv, v0, d0, the impact time and speed. Raises RuntimeError with the engine's reason
    when the run fails."""
    from . import fmpy_master as fs
    from .sweep import engines, points
    point = points.normalise(dict(params or {}, scenario=scenario, case=case, speed_kmh=speed_kmh))
    fmi = fs.fmi_version(fmi)
    folder = locate.fmus_dir(fmus, fmi)
    binary = engines.engine_bin(engine_bin) if engine == "rust" else None  # said before any work
    fs.check_fmi(fs.study_fmus(folder), fmi)
    described = points.Described(folder)
    points.check_point(described, point)
    settings = points.run_settings() if step is None else points.run_settings(step)
    points.check_settings(settings, folder)
    engine_ = engines.make_engine(engine, folder, None, binary, fmi)
    try:
        row: dict[str, Any] = engines.evaluate(engine_, point, points.overrides(described, point), settings)
    finally:
        engine_.close()
    if row["error"]:
        raise RuntimeError(row["error"])
    return row


def _frame(rows: Sequence[Mapping[str, Any]], columns: Sequence[str] | None = None) -> pd.DataFrame:
    import pandas
    frame: pd.DataFrame = pandas.DataFrame(list(rows), columns=list(columns) if columns else None)
    return frame


def run_sweep(points: Sequence[Point], out: str, *, fmus: str | None = None, engine: str = "rust",
              engine_bin: str | None = None, workers: int | None = None, scheduler: Any = None,
              progress: bool = True, fmi: int = 2) -> pd.DataFrame:
    """Run the `points` (e.g. from `grid`) into the results table `out` (CSV, resumable: the
    points already there are not run again) and return the table as a DataFrame, one row per
    point in the points' order. workers: local processes (default all cores, 1 = this process);
    scheduler: a Dask scheduler address or distributed.Client (the [dask] extra); fmi: 2 or 3,
    the FMI version of our FMUs the engine runs."""
    from . import fmpy_master as fs
    from .sweep import run, table
    fmi = fs.fmi_version(fmi)
    rows = run.run_sweep(list(points), locate.fmus_dir(fmus, fmi), out, workers=workers, scheduler=scheduler,
                         progress=progress, engine=engine, binary=engine_bin, fmi=fmi)
    header, _ = table.read_table(out)
    return _frame(rows, header)


def load_sweep(path: str) -> pd.DataFrame:
    """A results table of `run_sweep` or `vdcs-sweep` (its CSV) as a DataFrame, typed as the sweep
    types it (numbers as floats, came_to_rest as bool)."""
    from .sweep import table
    header, rows = table.read_table(path)
    if header is None:
        raise FileNotFoundError("%s: no such results table" % path)
    return _frame(rows, header)


@dataclass
class StudyResults:
    """The tables of a study's results folder (`study --out FOLDER`)."""

    #: study.csv: one row per scenario, case and speed, the metrics of the paper's tables.
    study: pd.DataFrame
    #: runs.csv: one row per run, its initial conditions, impact and solver evaluations.
    runs: pd.DataFrame


def load_study(folder: str) -> StudyResults:
    """study.csv and runs.csv of a study's results folder as DataFrames."""
    import pandas
    paths = [os.path.join(folder, name) for name in ("study.csv", "runs.csv")]
    for p in paths:
        locate.require_file(p, "the study's table")
    return StudyResults(study=pandas.read_csv(paths[0]), runs=pandas.read_csv(paths[1]))


def run_optimization(space: Mapping[str, tuple[float, float]], objective: str, *, storage: str,
             out: str | None = None, scenarios: Sequence[str] = ("full",), cases: Sequence[str] = ("under_pitch",),
             speeds: Sequence[float] = (70.0,), constraints: Sequence[str] = (), aggregate: str = "mean",
             trials: int = 20, fixed: Point | None = None, seed: int = 0, fmus: str | None = None,
             engine: str = "rust", engine_bin: str | None = None, workers: int | None = None,
             progress: bool = True, fmi: int = 2) -> dict[str, Any]:
    """Tune the parameters of `space` {name: (low, high)} with Optuna (the [optimize] extra) to
    minimise `objective` (an expression of a point's metrics, as `vdcs-optimize --objective`)
    subject to `constraints` (each <= 0), over scenarios x cases x speeds, until `storage`
    (a SQLite file; resumable) holds `trials` complete trials. Returns the best feasible trial:
    {"trial", "objective", "params", "constraints"}; raises RuntimeError when none is feasible.
    fmi: 2 or 3, the FMI version of our FMUs the trials run."""
    extras.need("optuna", "optimize", "optimize")
    from . import fmpy_master as fs
    from . import optimize as opt
    from .sweep import run
    problem = opt.Problem(list(scenarios), list(cases), [float(s) for s in speeds],
                          [(n, float(lo), float(hi), False) for n, (lo, hi) in space.items()], objective,
                          tuple(constraints), aggregate, dict(fixed or {}))
    fmi = fs.fmi_version(fmi)
    folder = locate.fmus_dir(fmus, fmi)
    fs.check_fmi(fs.study_fmus(folder), fmi)  # before the storage is opened
    study = opt.open_study(storage, "vdcs", seed)
    table = out or os.path.splitext(storage)[0] + ".csv"
    batch = workers or run.default_workers()
    best = opt.run_trials(study, problem, folder, table, trials, batch,
                          {"engine": engine, "binary": engine_bin, "workers": workers, "fmi": fmi}, progress=progress)
    if best is None:
        raise RuntimeError("no feasible trial in %s" % storage)
    return {"trial": best.number, "objective": best.value, "params": dict(best.params),
            "constraints": best.user_attrs.get("constraints")}
