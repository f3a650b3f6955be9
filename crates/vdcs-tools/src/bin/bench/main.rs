//! Benchmarks of the FMUs and the study (docs/performance.md).
//!
//! `cargo run --release --bin bench -- [--quick] [WHAT...]` prints one
//! line per figure. `--quick` runs every benchmark with few repetitions
//! (CI: checks they work; no figure is asserted). WHAT: `plant`, `layer`,
//! `coupled`, `study`, `memory`, `scan` (default: all but `scan`).
//!
//! Every function here fails with a `String`: a benchmark that cannot run
//! prints why after "bench: " and exits 1, and nothing else is done with
//! the error (the library's typed errors become that line as they display).
mod fmi3;

use std::path::PathBuf;
use std::time::{Duration, Instant};
use vdcs_tools::master::{Causality, Fmu, Slave};
use vdcs_tools::study::cases::{Case, Scenario};
use vdcs_tools::study::run::{self, FmuSet, RunSpec, Settings};
use vdcs_tools::study::Job;

fn main() {
    if let Err(e) = real_main() {
        eprintln!("bench: {e}");
        std::process::exit(1);
    }
}

struct Cfg {
    quick: bool,
    fmus: PathBuf,
}

fn real_main() -> Result<(), String> {
    let mut what = Vec::new();
    let mut cfg = Cfg {
        quick: false,
        fmus: PathBuf::from("fmus"),
    };
    let mut args = std::env::args().skip(1);
    let mut scan_args = Vec::new();
    while let Some(a) = args.next() {
        match a.as_str() {
            "--quick" => cfg.quick = true,
            "--fmus" => cfg.fmus = PathBuf::from(args.next().ok_or("--fmus needs a folder")?),
            "--help" | "-h" => {
                println!("usage: bench [--quick] [--fmus DIR] [plant|layer|coupled|study|memory|scan CASE KMH FROM TO N]");
                return Ok(());
            }
            "scan" => {
                what.push(a);
                scan_args.extend(args.by_ref());
            }
            _ => what.push(a),
        }
    }
    if what.is_empty() {
        what = ["plant", "layer", "coupled", "study", "memory"]
            .map(String::from)
            .to_vec();
    }
    let fmus = FmuSet::load(&cfg.fmus)
        .map_err(|e| format!("{e} (pack them first: cargo run --release --bin package)"))?;
    println!("machine: {}", machine());
    for w in &what {
        match w.as_str() {
            "scan" => scan(&fmus, &scan_args)?,
            "plant" => {
                bench_plant(&fmus, &cfg)?;
                bench_controllers(&fmus, &cfg)?;
            }
            "layer" => bench_layer(&fmus, &cfg)?,
            "coupled" => bench_coupled(&fmus, &cfg)?,
            "study" => bench_study(&fmus, &cfg)?,
            "memory" => bench_memory(&fmus, &cfg)?,
            other => return Err(format!("unknown benchmark {other:?}")),
        }
    }
    Ok(())
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!("{cpu}, {cores} cores")
}

/// v(1.5 s; v0) over a range of v0: `scan CASE KMH FROM TO N` (v0 in m/s).
fn scan(fmus: &FmuSet, a: &[String]) -> Result<(), String> {
    let case = Case::parse(a.first().map_or("abs", |s| s)).map_err(|e| e.to_string())?;
    let num = |i: usize, d: f64| {
        a.get(i)
            .map_or(Ok(d), |s| s.parse::<f64>().map_err(|e| e.to_string()))
    };
    let kmh = num(1, 70.0)?;
    let from = num(2, 33.87)?;
    let to = num(3, 33.89)?;
    let n = num(4, 201.0)? as usize;
    let settings = Settings::default();
    let spec = RunSpec::new(fmus, Job::new(Scenario::Full, case, kmh), &settings);
    println!("# v0_m_s,speed_at_1.5s_m_s");
    for i in 0..n {
        let v0 = from + (to - from) * i as f64 / (n.max(2) - 1) as f64;
        let p = run::pre_impact(&spec, v0).map_err(|e| e.to_string())?;
        println!("{v0:.7},{:.9}", p.speed);
    }
    Ok(())
}

/// CPU time of this thread: the machine is shared, and time the thread
/// spends preempted is not the FMU's cost.
fn cpu_now() -> Duration {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid timespec pointer and a clock every Linux has.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32)
}

/// CPU time per communication step in the three phases of a run.
#[derive(Default, Clone, Copy)]
struct PhaseTimes {
    time: [Duration; 3],
    steps: [u64; 3],
}

impl PhaseTimes {
    fn us_per_step(&self, i: usize) -> f64 {
        self.time[i].as_secs_f64() * 1e6 / self.steps[i].max(1) as f64
    }
    fn total(&self) -> Duration {
        self.time.iter().sum()
    }
}

/// Phase of a step from the plant's state at its start: before the first
/// contact; crash while the rails decelerate the car (> 0.1 g; free
/// rolling has no other deceleration); after.
fn phase_of(impact_time: f64, decel_g: f64) -> usize {
    if impact_time < 0.0 {
        0
    } else if decel_g.abs() > 0.1 {
        1
    } else {
        2
    }
}

/// The plant benchmark's run: 70 km/h free rolling, impact at 1.5 s, to 3.5 s.
const V0: f64 = 70.0 / 3.6;
const T_END: f64 = 3.5;

fn err(e: vdcs_tools::master::Error) -> String {
    e.to_string()
}

/// The plant's Real inputs, and the Real outputs some controller reads.
fn plant_io(fmus: &FmuSet) -> (Vec<u32>, Vec<u32>) {
    let real = |v: &&vdcs_tools::master::ScalarVariable, causality: Causality| {
        v.causality == causality && v.kind == vdcs_tools::master::VarKind::Real
    };
    let info = &fmus.plant.info;
    let inputs = info
        .variables
        .iter()
        .filter(|v| real(v, Causality::Input))
        .map(|v| v.value_reference)
        .collect();
    let outputs = info
        .variables
        .iter()
        .filter(|v| real(v, Causality::Output))
        .filter(|v| {
            [&fmus.abs, &fmus.suspension].iter().any(|c| {
                c.info
                    .variable(&v.name)
                    .is_some_and(|w| w.causality == Causality::Input)
            })
        })
        .map(|v| v.value_reference)
        .collect();
    (inputs, outputs)
}

/// An initialized plant instance of the benchmark's run.
fn plant_slave(fmus: &FmuSet, scenario: i32) -> Result<Slave, String> {
    let mut s = Slave::instantiate(&fmus.plant, "plant", false).map_err(err)?;
    s.set_by_name("scenario", scenario as f64).map_err(err)?;
    s.set_by_name("v0", V0).map_err(err)?;
    s.set_by_name("d0", 1.5 * V0).map_err(err)?;
    s.setup_experiment(0.0, None).map_err(err)?;
    s.enter_initialization_mode().map_err(err)?;
    s.exit_initialization_mode().map_err(err)?;
    Ok(s)
}

/// The benchmark's run as physics parameters (the direct path).
fn plant_params(scenario: i32) -> vdcs_crash::physics::params::VehicleParams {
    use vdcs_crash::physics::params;
    params::VehicleParams {
        v0: V0,
        d0: 1.5 * V0,
        scenario: if scenario == 0 {
            params::Scenario::Full
        } else {
            params::Scenario::Offset
        },
        ..Default::default()
    }
}

/// Plant through the C ABI: per step set the 8 coupled inputs, doStep, get
/// the outputs the controllers read. Phase by the plant's impact_time and
/// decel_g outputs before the step.
fn plant_abi(fmus: &FmuSet, scenario: i32, h: f64, reps: usize) -> Result<PhaseTimes, String> {
    let e = err;
    let info = &fmus.plant.info;
    let vr = |n: &str| {
        info.variable(n)
            .map(|v| v.value_reference)
            .ok_or(format!("no {n}"))
    };
    let (inputs, outputs) = plant_io(fmus);
    let (v_decel, v_impact) = (vr("decel_g")?, vr("impact_time")?);
    let mut times = PhaseTimes::default();
    let n = run::steps_to(T_END, h);
    for _ in 0..reps {
        let mut s = plant_slave(fmus, scenario)?;
        let u = vec![0.0; inputs.len()];
        let mut y = vec![0.0; outputs.len()];
        let mut flags = [0.0; 2];
        for k in 0..n {
            s.get_real(&[v_impact, v_decel], &mut flags).map_err(e)?;
            let phase = phase_of(flags[0], flags[1]);
            let t0 = cpu_now();
            s.set_real(&inputs, &u).map_err(e)?;
            s.do_step(k as f64 * h, h).map_err(e)?;
            s.get_real(&outputs, &mut y).map_err(e)?;
            times.time[phase] += cpu_now() - t0;
            times.steps[phase] += 1;
        }
        s.terminate().map_err(e)?;
    }
    Ok(times)
}

/// Whole-run thread CPU time of the plant through the C ABI with one clock
/// read per run (the per-step reads of `plant_abi` cost a system call each,
/// about as much as the layer, and are the same in both paths; this removes
/// them from the ratio): per step the same set / doStep / get as
/// `plant_abi`, nothing else.
fn plant_abi_whole(fmus: &FmuSet, scenario: i32, h: f64) -> Result<Duration, String> {
    let e = err;
    let (inputs, outputs) = plant_io(fmus);
    let n = run::steps_to(T_END, h);
    let mut s = plant_slave(fmus, scenario)?;
    let u = vec![0.0; inputs.len()];
    let mut y = vec![0.0; outputs.len()];
    let t0 = cpu_now();
    for k in 0..n {
        s.set_real(&inputs, &u).map_err(e)?;
        s.do_step(k as f64 * h, h).map_err(e)?;
        s.get_real(&outputs, &mut y).map_err(e)?;
    }
    let t = cpu_now() - t0;
    std::hint::black_box(&y);
    s.terminate().map_err(e)?;
    Ok(t)
}

/// `plant_abi_whole` with fmi2DoStep alone per step (no set, no get): how
/// much of the layer's cost is the step's own path (the instance's checks,
/// the model's input read and the output publish) rather than the values'
/// traffic.
fn plant_abi_step_only(fmus: &FmuSet, scenario: i32, h: f64) -> Result<Duration, String> {
    let mut s = plant_slave(fmus, scenario)?;
    let n = run::steps_to(T_END, h);
    let t0 = cpu_now();
    for k in 0..n {
        s.do_step(k as f64 * h, h).map_err(err)?;
    }
    let t = cpu_now() - t0;
    s.terminate().map_err(err)?;
    Ok(t)
}

/// `plant_abi_whole` through the FMI 3.0 FMU of the plant (fmus/fmi3/):
/// the same library, the same per-step set / doStep / get, fmi3 functions.
fn plant3_abi_whole(
    fmus: &FmuSet,
    p3: &fmi3::Plant3,
    scenario: i32,
    h: f64,
) -> Result<Duration, String> {
    use fmi2_export::description::VarType;
    let (inputs, outputs) = plant_io(fmus);
    let info = &fmus.plant.info;
    let vr = |n: &str| {
        info.variable(n)
            .map(|v| v.value_reference)
            .ok_or(format!("no {n}"))
    };
    let scenario_vr =
        fmi2_export::description::xml3::value_reference(VarType::Integer, vr("scenario")?);
    let n = run::steps_to(T_END, h);
    // Float64 value references are the FMI 2.0 Real ones.
    let s = p3.instance(
        &[(vr("v0")?, V0), (vr("d0")?, 1.5 * V0)],
        &[(scenario_vr, scenario)],
    )?;
    let u = vec![0.0; inputs.len()];
    let mut y = vec![0.0; outputs.len()];
    let t0 = cpu_now();
    for k in 0..n {
        s.set(&inputs, &u)?;
        s.step(k as f64 * h, h)?;
        s.get(&outputs, &mut y)?;
    }
    let t = cpu_now() - t0;
    std::hint::black_box(&y);
    Ok(t)
}

/// The plant's FMI 3.0 FMU beside `fmus.plant` (DIR/fmi3/CrashPlant.fmu).
fn load_plant3(fmus: &FmuSet) -> Result<fmi3::Plant3, String> {
    let src = &fmus.plant.source;
    let name = src.file_name().ok_or("no FMU file name")?;
    let fmu = src
        .parent()
        .unwrap_or(std::path::Path::new("."))
        .join("fmi3")
        .join(name);
    if !fmu.is_file() {
        return Err(format!(
            "{} not found: `cargo run --release --bin package` writes the FMI 3.0 FMUs",
            fmu.display()
        ));
    }
    let dir = std::env::temp_dir().join(format!("vdcs-bench-fmi3-{}", std::process::id()));
    let plant = fmi3::Plant3::load(&fmu, &dir);
    // The library stays mapped once loaded: nothing is left in the temp dir.
    let _ = std::fs::remove_dir_all(&dir);
    plant
}

/// The direct counterpart of `plant_abi_whole`.
fn plant_direct_whole(scenario: i32, h: f64) -> Result<Duration, String> {
    use vdcs_crash::physics::{plant::Plant, vehicle::Inputs};
    let n = run::steps_to(T_END, h);
    let mut plant = Plant::new(plant_params(scenario), 0.0)?;
    let t0 = cpu_now();
    for _ in 0..n {
        plant.step(Inputs::default(), h).map_err(|e| e.reason)?;
        std::hint::black_box(plant.outputs());
    }
    Ok(cpu_now() - t0)
}

/// The same run calling the physics directly.
fn plant_direct(scenario: i32, h: f64, reps: usize) -> Result<PhaseTimes, String> {
    use vdcs_crash::physics::{plant::Plant, vehicle::Inputs};
    let mut times = PhaseTimes::default();
    let n = run::steps_to(T_END, h);
    for _ in 0..reps {
        let mut plant = Plant::new(plant_params(scenario), 0.0)?;
        for _ in 0..n {
            let o = plant.outputs();
            let phase = phase_of(o.max.impact_time, o.decel_g);
            let t0 = cpu_now();
            plant.step(Inputs::default(), h).map_err(|e| e.reason)?;
            std::hint::black_box(plant.outputs());
            times.time[phase] += cpu_now() - t0;
            times.steps[phase] += 1;
        }
    }
    Ok(times)
}

fn scenario_name(s: i32) -> &'static str {
    if s == 0 {
        "full"
    } else {
        "offset"
    }
}

/// Cost per communication step of the plant through the C ABI.
fn bench_plant(fmus: &FmuSet, cfg: &Cfg) -> Result<(), String> {
    println!("== plant through the C ABI: set 8 inputs + fmi2DoStep + get the coupled outputs, mean thread CPU time per communication step");
    println!("   (70 km/h free rolling, impact at 1.5 s, run to {T_END} s; us per step)");
    for scenario in [0, 1] {
        for h in [1e-4, 1e-3, 1e-2] {
            let reps = if cfg.quick {
                1
            } else if h < 1e-3 {
                3
            } else {
                20
            };
            let t = plant_abi(fmus, scenario, h, reps)?;
            println!(
                "plant {:<6} h = {h:<6} pre-crash {:8.2} us  crash {:8.2} us  post-crash {:8.2} us  ({} / {} / {} steps per run)",
                scenario_name(scenario),
                t.us_per_step(0),
                t.us_per_step(1),
                t.us_per_step(2),
                t.steps[0] / reps as u64,
                t.steps[1] / reps as u64,
                t.steps[2] / reps as u64
            );
        }
    }
    Ok(())
}

/// Median and quartiles of per-round ratios: how far one figure of
/// `bench layer` can be trusted on a machine that others share (the
/// fastest-of-all ratio above takes each path's luckiest round).
fn spread(ratios: &mut [f64]) -> String {
    ratios.sort_by(f64::total_cmp);
    let at = |q: f64| ratios[((ratios.len() - 1) as f64 * q).round() as usize];
    format!(
        "median {:.3} (quartiles {:.3}-{:.3}, {} rounds)",
        at(0.5),
        at(0.25),
        at(0.75),
        ratios.len()
    )
}

/// Thread CPU time per call of `f`, called `n` times in a row: the cost
/// of a call with everything it touches in the cache.
fn ns_per_call(n: u32, mut f: impl FnMut() -> Result<(), String>) -> Result<f64, String> {
    let t0 = cpu_now();
    for _ in 0..n {
        f()?;
    }
    Ok((cpu_now() - t0).as_secs_f64() * 1e9 / f64::from(n))
}

/// The parts of the layer's cost per step, each called in a tight loop (a
/// lower bound: in a run the model's step evicts what they touch): the
/// inputs' fmi2SetReal, the coupled outputs' fmi2GetReal, and the table's
/// writer (the model's `write_outputs` less the `Plant::outputs` the
/// direct path computes too).
fn layer_parts(fmus: &FmuSet, cfg: &Cfg) -> Result<(), String> {
    use fmi2_export::fmi2::{Model, NoLog, Values};
    use vdcs_crash::models::plant::CrashPlant;
    let n = if cfg.quick { 10_000 } else { 1_000_000 };
    let (inputs, outputs) = plant_io(fmus);
    let mut s = plant_slave(fmus, 0)?;
    let u = vec![0.0; inputs.len()];
    let mut y = vec![0.0; outputs.len()];
    s.do_step(0.0, 1e-3).map_err(err)?;
    let set = ns_per_call(n, || s.set_real(&inputs, &u).map_err(err))?;
    let get = ns_per_call(n, || s.get_real(&outputs, &mut y).map_err(err))?;
    let mut values = Values::from_start(CrashPlant::description());
    let model = CrashPlant::initialize(&values, 0.0, &mut NoLog).map_err(|e| e.to_string())?;
    let write = ns_per_call(n, || {
        model.write_outputs(std::hint::black_box(&mut values));
        Ok(())
    })?;
    let plant = vdcs_crash::physics::plant::Plant::new(plant_params(0), 0.0)?;
    let outputs_only = ns_per_call(n, || {
        std::hint::black_box(plant.outputs());
        Ok(())
    })?;
    println!(
        "layer parts, each in a tight loop: fmi2SetReal of {} inputs {set:.1} ns, fmi2GetReal of {} outputs {get:.1} ns, \
         the table's writer {:.1} ns (write_outputs {write:.1} ns less Plant::outputs {outputs_only:.1} ns)",
        inputs.len(),
        outputs.len(),
        write - outputs_only
    );
    Ok(())
}

/// The FMI layer's overhead: the plant run through the C ABI vs calling
/// the physics directly, interleaved so both see the same machine load.
fn bench_layer(fmus: &FmuSet, cfg: &Cfg) -> Result<(), String> {
    println!(
        "== FMI layer overhead: the plant run through the C ABI (FMI 2.0, and FMI 3.0 from fmus/fmi3/) / direct Rust calls (h = 1 ms)"
    );
    let rounds = if cfg.quick { 1 } else { 30 };
    let plant3 = load_plant3(fmus)?;
    for scenario in [0, 1] {
        // Fastest of several rounds for each: the least disturbed by other
        // processes on the machine.
        let (mut abi, mut direct) = (PhaseTimes::default(), PhaseTimes::default());
        let faster = |best: &mut PhaseTimes, t: PhaseTimes| {
            if best.steps[0] == 0 {
                *best = t;
            } else {
                for i in 0..3 {
                    best.time[i] = best.time[i].min(t.time[i]);
                }
            }
        };
        let (mut abi_whole, mut direct_whole) = (Duration::MAX, Duration::MAX);
        let (mut abi3_whole, mut step_only) = (Duration::MAX, Duration::MAX);
        let mut paired = Vec::new();
        for _ in 0..rounds {
            faster(&mut abi, plant_abi(fmus, scenario, 1e-3, 1)?);
            faster(&mut direct, plant_direct(scenario, 1e-3, 1)?);
            let a = plant_abi_whole(fmus, scenario, 1e-3)?;
            abi_whole = abi_whole.min(a);
            abi3_whole = abi3_whole.min(plant3_abi_whole(fmus, &plant3, scenario, 1e-3)?);
            step_only = step_only.min(plant_abi_step_only(fmus, scenario, 1e-3)?);
            let d = plant_direct_whole(scenario, 1e-3)?;
            direct_whole = direct_whole.min(d);
            paired.push(a.as_secs_f64() / d.as_secs_f64());
        }
        let ratio = |i: usize| abi.us_per_step(i) / direct.us_per_step(i);
        println!(
            "layer {:<6} C ABI {:7.2} us/step, direct {:7.2} us/step, ratio {:.3} (pre-crash {:.3}, crash {:.3}, post-crash {:.3})",
            scenario_name(scenario),
            abi.total().as_secs_f64() * 1e6 / abi.steps.iter().sum::<u64>() as f64,
            direct.total().as_secs_f64() * 1e6 / direct.steps.iter().sum::<u64>() as f64,
            abi.total().as_secs_f64() / direct.total().as_secs_f64(),
            ratio(0),
            ratio(1),
            ratio(2)
        );
        let steps = run::steps_to(T_END, 1e-3) as f64;
        println!(
            "layer {:<6} whole run, one clock read: C ABI {:7.2} us/step, direct {:7.2} us/step, ratio {:.3}",
            scenario_name(scenario),
            abi_whole.as_secs_f64() * 1e6 / steps,
            direct_whole.as_secs_f64() * 1e6 / steps,
            abi_whole.as_secs_f64() / direct_whole.as_secs_f64()
        );
        println!(
            "layer {:<6} whole run, one clock read: the ratio of each round's pair, {}",
            scenario_name(scenario),
            spread(&mut paired)
        );
        println!(
            "layer {:<6} whole run, one clock read: fmi2DoStep alone (no set, no get) {:7.2} us/step, ratio {:.3}",
            scenario_name(scenario),
            step_only.as_secs_f64() * 1e6 / steps,
            step_only.as_secs_f64() / direct_whole.as_secs_f64()
        );
        println!(
            "layer {:<6} whole run, one clock read: FMI 3.0 C ABI {:7.2} us/step, direct {:7.2} us/step, ratio {:.3} (FMI 3.0 / FMI 2.0 {:.3})",
            scenario_name(scenario),
            abi3_whole.as_secs_f64() * 1e6 / steps,
            direct_whole.as_secs_f64() * 1e6 / steps,
            abi3_whole.as_secs_f64() / direct_whole.as_secs_f64(),
            abi3_whole.as_secs_f64() / abi_whole.as_secs_f64()
        );
    }
    layer_parts(fmus, cfg)
}

/// A whole coupled run (plant + ABS + active suspension, under-pitch) per
/// scenario at 70 km/h, from the trigger until at rest: real-time factor
/// of the crash run alone, and the cost of solving its initial speed.
fn bench_coupled(fmus: &FmuSet, cfg: &Cfg) -> Result<(), String> {
    println!("== coupled run (plant + ABS + active suspension, under-pitch, 70 km/h) through the project's master");
    let settings = Settings::default();
    let reps = if cfg.quick { 1 } else { 5 };
    for scenario in Scenario::ALL {
        let t0 = Instant::now();
        let spec = RunSpec::new(fmus, Job::new(scenario, Case::UnderPitch, 70.0), &settings);
        let sol = run::solve_case(&spec).map_err(|e| e.to_string())?;
        let solve = t0.elapsed();
        let mut best = Duration::MAX;
        let mut simulated = 0.0;
        for _ in 0..reps {
            let t0 = Instant::now();
            let r = run::crash_run(&spec, sol).map_err(|e| e.to_string())?;
            best = best.min(t0.elapsed());
            simulated = r.end_time;
        }
        println!(
            "coupled {:<6} crash run {simulated:.3} s simulated in {:.1} ms: real-time factor {:.0}; solve (v0, d0) {:.1} ms in {} co-simulations",
            scenario.name(),
            best.as_secs_f64() * 1e3,
            simulated / best.as_secs_f64(),
            solve.as_secs_f64() * 1e3,
            sol.evaluations
        );
    }
    Ok(())
}

/// The full 40-run study through the master (no files written): wall and
/// CPU time on 1 and all threads, solver co-simulations per case, then one
/// profiled run on 1 thread for where the time goes (`study::profile`) and
/// the limit: the plant's own doStep time for the steps of the crash runs.
fn bench_study(fmus: &FmuSet, cfg: &Cfg) -> Result<(), String> {
    println!("== the study's 40 runs (solve + crash run each) through the project's master, no output files");
    let settings = Settings::default();
    let mut jobs = Vec::new();
    for scenario in Scenario::ALL {
        for case in Case::ALL {
            for speed_kmh in vdcs_tools::study::SPEEDS_KMH {
                jobs.push(vdcs_tools::study::Job {
                    scenario,
                    case,
                    speed_kmh,
                });
            }
        }
    }
    if cfg.quick {
        jobs.retain(|j| j.speed_kmh == 70.0 && j.scenario == Scenario::Full);
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut threads = vec![1];
    if cores > 1 {
        threads.push(cores);
    }
    let mut cpu_1 = 0.0;
    for t in threads {
        let (t0, c0) = (Instant::now(), process_cpu_s());
        let r = vdcs_tools::study::run_jobs(fmus, &jobs, &settings, t, &|_| {});
        let (wall, cpu) = (t0.elapsed(), process_cpu_s() - c0);
        if t == 1 {
            cpu_1 = cpu;
        }
        let failed = r.iter().filter(|r| r.is_err()).count();
        let per_case: Vec<String> = Case::ALL
            .iter()
            .map(|c| {
                let n: usize = r
                    .iter()
                    .filter_map(|r| r.as_ref().ok())
                    .filter(|r| r.case == *c)
                    .map(|r| r.solution.evaluations)
                    .sum();
                format!("{} {n}", c.name())
            })
            .collect();
        let evaluations: usize = r
            .iter()
            .filter_map(|r| r.as_ref().ok())
            .map(|r| r.solution.evaluations)
            .sum();
        println!(
            "study {} runs on {t} thread(s): {:.2} s wall, {cpu:.2} s CPU ({failed} failed, {evaluations} solver co-simulations: {})",
            jobs.len(),
            wall.as_secs_f64(),
            per_case.join(", ")
        );
    }
    study_breakdown(fmus, &jobs, &settings, cpu_1)
}

/// One profiled run of the study's jobs on 1 thread: CPU time per phase and
/// per component, and the ratio of the unprofiled study (`cpu`) to the
/// limit.
fn study_breakdown(
    fmus: &FmuSet,
    jobs: &[Job],
    settings: &Settings,
    cpu: f64,
) -> Result<(), String> {
    use vdcs_tools::study::profile::{self, Phase, PHASES};
    profile::start();
    let r = vdcs_tools::study::run_jobs(fmus, jobs, settings, 1, &|_| {});
    let t = profile::stop();
    if let Some(Err(e)) = r.iter().find(|r| r.is_err()) {
        return Err(e.to_string());
    }
    let phases: Vec<String> = PHASES
        .iter()
        .enumerate()
        .map(|(i, name)| {
            format!(
                "{name} {:.3} s ({} steps)",
                t.cpu[i] as f64 * 1e-9,
                t.steps[i]
            )
        })
        .collect();
    let total: f64 = t.cpu.iter().sum::<u64>() as f64 * 1e-9;
    println!(
        "study phases (profiled, 1 thread, thread CPU): {}; total {total:.3} s",
        phases.join(", ")
    );
    let all = [
        Phase::Setup,
        Phase::Solve,
        Phase::Approach,
        Phase::Crash,
        Phase::PostCrash,
    ];
    let plant = t.as_cpu_s(&t.plant, &all);
    let controllers = t.as_cpu_s(&t.controllers, &all);
    let coupling = t.as_cpu_s(&t.coupling, &all);
    println!(
        "study components (CPU s by wall-time share): plant doStep {plant:.3}, controllers' doStep {controllers:.3}, coupling exchange {coupling:.3}, master (setup, recording, rules, solver) {:.3}",
        total - plant - controllers - coupling
    );
    let needed = [Phase::Approach, Phase::Crash, Phase::PostCrash];
    let limit = t.as_cpu_s(&t.plant, &needed);
    let steps: u64 = needed.iter().map(|&p| t.steps[p as usize]).sum();
    println!(
        "study limit (the plant's doStep over the {steps} steps of the crash runs, approach included): {limit:.3} s; study {cpu:.2} s CPU (unprofiled, 1 thread) / limit = {:.2}",
        cpu / limit
    );
    Ok(())
}

/// CPU time of this process (all threads), user + system [s].
fn process_cpu_s() -> f64 {
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: a valid rusage pointer.
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) };
    let tv = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    tv(u.ru_utime) + tv(u.ru_stime)
}

/// Bytes the process has allocated with malloc (the FMUs' Rust code
/// allocates through it too), from glibc's mallinfo2.
fn heap_bytes() -> f64 {
    // SAFETY: mallinfo2 only reads the allocator's statistics.
    let m = unsafe { libc::mallinfo2() };
    (m.uordblks + m.hblkhd) as f64
}

/// Memory per instance (resident set growth over many initialized
/// instances) and the size of a serialized FMU state.
fn bench_memory(fmus: &FmuSet, cfg: &Cfg) -> Result<(), String> {
    println!("== memory per instance (heap growth over N initialized instances, the master's Slave included) and serialized state size");
    let e = |e: vdcs_tools::master::Error| e.to_string();
    let n = if cfg.quick { 20 } else { 500 };
    for (name, fmu) in [
        ("CrashPlant", &fmus.plant),
        ("AbsController", &fmus.abs),
        ("ActiveSuspension", &fmus.suspension),
    ] {
        let before = heap_bytes();
        let mut all = Vec::with_capacity(n);
        for _ in 0..n {
            let mut s = Slave::instantiate(fmu, name, false).map_err(e)?;
            s.setup_experiment(0.0, None).map_err(e)?;
            s.enter_initialization_mode().map_err(e)?;
            s.exit_initialization_mode().map_err(e)?;
            all.push(s);
        }
        let after = heap_bytes();
        // A state after some stepping (the plant's event log and maxima in use).
        let s = &mut all[0];
        for k in 0..100 {
            s.do_step(k as f64 * 1e-3, 1e-3).map_err(e)?;
        }
        let size = s.serialized_state_size().map_err(e)?;
        println!(
            "memory {name:<17} {:6.1} KiB per instance, serialized state {size} bytes",
            (after - before) / n as f64 / 1024.0
        );
    }
    Ok(())
}

/// The controllers through the C ABI: set inputs + fmi2DoStep + get
/// outputs, with inputs that keep them working (ABS wheels slipping, a
/// pitched body for the suspension).
fn bench_controllers(fmus: &FmuSet, cfg: &Cfg) -> Result<(), String> {
    println!("== controllers through the C ABI: set inputs + fmi2DoStep + get outputs, thread CPU time per step");
    let e = |e: vdcs_tools::master::Error| e.to_string();
    let n = if cfg.quick { 200 } else { 20_000 };
    type Case<'a> = (&'a str, &'a std::sync::Arc<Fmu>, Vec<(&'a str, f64)>);
    let cases: [Case; 3] = [
        ("AbsController", &fmus.abs, vec![]),
        (
            "ActiveSuspension anti-pitch",
            &fmus.suspension,
            vec![("mode", 1.0)],
        ),
        (
            "ActiveSuspension under-pitch",
            &fmus.suspension,
            vec![("mode", 2.0), ("impact_speed", 70.0 / 3.6)],
        ),
    ];
    for (label, fmu, params) in cases {
        let info = &fmu.info;
        let real = |c: Causality| -> Vec<(String, u32)> {
            info.variables
                .iter()
                .filter(|v| v.causality == c && v.kind == vdcs_tools::master::VarKind::Real)
                .map(|v| (v.name.clone(), v.value_reference))
                .collect()
        };
        let inputs = real(Causality::Input);
        let outputs: Vec<u32> = real(Causality::Output).iter().map(|(_, r)| *r).collect();
        // Vehicle at 20 m/s, wheels at 20 % slip (inside the ABS band's
        // reach, it cycles), body pitched 1 deg nose down at 5 deg/s.
        let value = |name: &str| match name {
            "vehicle_speed" => 20.0,
            n if n.starts_with("wheel_speed") => 0.8 * 20.0 / 0.3,
            "pitch" => 1f64.to_radians(),
            "pitch_rate" => 5f64.to_radians(),
            _ => 0.0,
        };
        let vrs: Vec<u32> = inputs.iter().map(|(_, r)| *r).collect();
        let mut u: Vec<f64> = inputs.iter().map(|(n, _)| value(n)).collect();
        let mut y = vec![0.0; outputs.len()];
        let mut s = Slave::instantiate(fmu, "bench", false).map_err(e)?;
        for (n, v) in &params {
            s.set_by_name(n, *v).map_err(e)?;
        }
        s.setup_experiment(0.0, None).map_err(e)?;
        s.enter_initialization_mode().map_err(e)?;
        s.exit_initialization_mode().map_err(e)?;
        let h = 1e-3;
        let t0 = cpu_now();
        for k in 0..n {
            // A slowly varying slip and pitch: the controllers switch.
            let wobble = (k as f64 * 0.05).sin();
            for (x, (name, _)) in u.iter_mut().zip(&inputs) {
                *x = value(name) * (1.0 + 0.1 * wobble);
            }
            s.set_real(&vrs, &u).map_err(e)?;
            s.do_step(k as f64 * h, h).map_err(e)?;
            s.get_real(&outputs, &mut y).map_err(e)?;
        }
        let us = (cpu_now() - t0).as_secs_f64() * 1e6 / n as f64;
        println!(
            "controller {label:<29} {us:7.2} us per step ({} inputs, {} outputs)",
            vrs.len(),
            outputs.len()
        );
        s.terminate().map_err(e)?;
    }
    Ok(())
}
