"""Parameter sweeps of the coupled crash co-simulation, on all local cores or a Dask cluster.

Every point of a sweep is one full run of the study (the case's FMUs in a
Jacobi loop, the initial speed solved for the nominal impact speed at
t = 1.5 s, run until the car is at rest) with some FMU parameters changed,
by one of two engines with the same metrics: `rust` (default), the
project's master in the study binary's batch mode (`study --batch`,
crates/vdcs-tools/src/study/batch.rs), one process kept per worker; or `fmpy`, fmpy's
FMU2Slave in Python (vdcs_crash.fmpy_master). Either runs our FMI 2.0 FMUs or, with
fmi=3 (`--fmi 3`), the FMI 3.0 ones of fmus/fmi3/ (`study --batch --fmi 3`, fmpy's
FMU3Slave), to the same table bit for bit. Points come from a grid, a Latin hypercube
sample, or any list of dicts:

    {"scenario": "offset", "case": "under_pitch", "speed_kmh": 70.0,
     "CrashPlant.mu_o": 0.8, "ActiveSuspension.force_max": 6000.0,
     "rail_scale": 1.2, "under_pitch_target_deg": 3.0}

Keys: `scenario`, `case`, `speed_kmh`; `Component.variable` for any
parameter of an FMU (Component = CrashPlant, AbsController or
ActiveSuspension, or the study's names plant, abs, suspension), except the
ones the study sets itself (scenario, v0, d0, mode, impact_speed); and two
conveniences that map onto real FMU parameters:

- `rail_scale`: multiplies the stiffness of every stage of the upper and
  lower rail curves (CrashPlant.rail_upper_k*, rail_lower_k*) -- the whole
  force-deformation curve scales by it, the stage breakpoints stay;
- `under_pitch_target_deg`: a fixed under-pitch target, degrees nose up:
  ActiveSuspension.target_pitch = -x deg, target_pitch_gain = 0,
  target_pitch_gain_high = 0 and approach_time_gain = 0 (no speed
  schedule, no knee, no approach phase) and target_pitch_min lowered to
  -x deg if x is beyond it.

An explicit `Component.variable` wins over a convenience key that sets the
same variable. Parameters of an FMU the case does not use are recorded but
have no effect (e.g. ActiveSuspension.* in the `abs` case).

Points that differ only in parameters that act after first contact (the rails' force-deformation
curves: rail_scale, rail_upper_*, rail_lower_*; the others the model declares, `after_contact` of
`study --describe-json`) share one initial-speed solve, and the cluster or pool runs their crash
runs once the solve is done; every crash run still checks its impact speed and time as the study
does.

Local runs use every core (a process pool, one engine per process); given a
Dask scheduler address the points run on that cluster's workers: this
package, with the study's rules inside (study_rules.json), is uploaded to
them as a zip, the .fmu files and the Rust engine's binary are
scattered to them once as bytes (each worker process
writes them into its own temp dir, by digest, and starts its engine there).
Nothing relies on the repository being present on the workers, but they
need fmpy (and numpy) installed. `vdcs-sweep optimize` (`vdcs-optimize`, vdcs_crash.optimize)
tunes parameters with Optuna on the same engines and clusters.

The results file (CSV) gets one row per point as soon as it is done: the
point's key (hash of its parameters and the run settings), its parameters,
the study's metrics, the solved initial conditions, and an `error` column
(empty, or why the point failed -- the other points go on). Rerunning the
same command skips the keys already in the file, so an interrupted sweep
resumes where it stopped. At the end the file is rewritten in the points'
order (one row per point) and, when pyarrow is installed, also written as
Parquet beside it.

    vdcs-sweep --out sweep.csv --scenarios full,offset --cases under_pitch \\
        --speeds 70 --grid under_pitch_target_deg=0,1,2,3,4 --grid rail_scale=0.8,1,1.25
    vdcs-sweep --out lhs.csv --cases abs --lhs speed_kmh=25:85 \\
        --lhs CrashPlant.mu_o=0.5:1.0 --samples 40 --seed 1
    vdcs-sweep ... --scheduler tcp://10.0.0.5:8786

Python:

    from vdcs_crash import sweep as vs
    pts = vs.grid({"scenario": ["full"], "case": ["under_pitch"], "speed_kmh": [70],
                   "rail_scale": [0.8, 1.0, 1.25]})
    rows = vs.run_sweep(pts, "fmus", "sweep.csv")            # all local cores
    rows = vs.run_sweep(pts, "fmus", "sweep.csv", scheduler="tcp://host:8786")

(`vdcs_crash.api` gives the same as pandas DataFrames.) The modules, one concern each: `points`
(points, keys, settings, from a point to FMU parameters), `engines` (the Rust and fmpy engines),
`workers` (what a worker process keeps), `run` (in this process, a process pool, Dask),
`table` (the results file), `progress`, `cli` (the command line).
"""

from .engines import (
                      DEFAULT_ENGINE,
                      ENGINES,
                      Controller,
                      EngineError,
                      FmpyEngine,
                      RustEngine,
                      engine_bin,
                      evaluate,
                      make_engine,
                      solve_point,
)
from .points import (
                      CASE,
                      COMPONENTS,
                      CONVENIENCE,
                      DEFAULT_POINT,
                      POINT_TIMEOUT,
                      RAIL_SCALE,
                      SCENARIO,
                      SPEED,
                      UNDER_PITCH_TARGET,
                      WALL,
                      Described,
                      check_point,
                      check_settings,
                      grid,
                      latin_hypercube,
                      normalise,
                      overrides,
                      point_key,
                      run_settings,
                      solve_key,
)
from .run import Job, default_workers, prepare, run_sweep
from .table import (
                      ERROR,
                      INFO_COLUMNS,
                      KEY,
                      RESULT_COLUMNS,
                      Table,
                      TableError,
                      check_parquet_path,
                      check_table_path,
                      columns,
                      parquet_path,
                      read_table,
                      write_parquet,
)
from .workers import bundle, fmus_digest

__all__ = ["CASE", "COMPONENTS", "CONVENIENCE", "DEFAULT_ENGINE", "DEFAULT_POINT", "ENGINES", "ERROR",
           "INFO_COLUMNS", "KEY", "POINT_TIMEOUT", "RAIL_SCALE", "RESULT_COLUMNS", "SCENARIO", "SPEED",
           "UNDER_PITCH_TARGET", "WALL", "Controller", "Described", "EngineError", "FmpyEngine", "Job",
           "RustEngine", "Table", "TableError", "bundle", "check_parquet_path", "check_point", "check_settings",
           "check_table_path", "columns", "default_workers", "engine_bin", "evaluate", "fmus_digest", "grid",
           "latin_hypercube", "make_engine", "normalise", "overrides", "parquet_path", "point_key", "prepare",
           "read_table", "run_settings", "run_sweep", "solve_key", "solve_point", "write_parquet"]
