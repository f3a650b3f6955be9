//! Where a study's time goes (`bench study`): thread CPU time per phase of
//! the runs (setting up the FMUs, the initial-speed solve's pre-impact
//! runs, the approach to the barrier, the crash while the rails are
//! loaded, the rest of the run until the car is at rest), and per phase the
//! wall time inside the plant's fmi2DoStep, the controllers' and the
//! exchange of the coupling. Off unless `start` was called: then every
//! communication step reads the clock six times, so a profiled study is a
//! few percent slower than an unprofiled one (bench reports both).

use crate::master::{Error, System};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// Phases of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Instantiating, parameterizing and initializing the FMUs.
    Setup = 0,
    /// The solver's pre-impact runs (barrier far away).
    Solve = 1,
    /// From t = 0 to first contact with the barrier in place.
    Approach = 2,
    /// From first contact until no rail carries force.
    Crash = 3,
    /// From then until the car is at rest (or the end).
    PostCrash = 4,
}

pub const PHASES: [&str; 5] = ["setup", "solve", "approach", "crash", "post-crash"];

/// Sums over the runs measured, per phase: thread CPU [ns], communication
/// steps, and wall time [ns] in the plant's doStep, the controllers'
/// doSteps, the exchange, and in total.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Totals {
    pub cpu: [u64; 5],
    pub steps: [u64; 5],
    pub plant: [u64; 5],
    pub controllers: [u64; 5],
    pub coupling: [u64; 5],
    pub wall: [u64; 5],
}

impl Totals {
    fn add(&mut self, o: &Totals) {
        for i in 0..5 {
            self.cpu[i] += o.cpu[i];
            self.steps[i] += o.steps[i];
            self.plant[i] += o.plant[i];
            self.controllers[i] += o.controllers[i];
            self.coupling[i] += o.coupling[i];
            self.wall[i] += o.wall[i];
        }
    }

    /// `part` (wall ns of phase i) as CPU seconds: its share of the phase's
    /// wall time times the phase's CPU time.
    pub fn as_cpu_s(&self, part: &[u64; 5], phases: &[Phase]) -> f64 {
        phases
            .iter()
            .map(|&p| {
                let i = p as usize;
                if self.wall[i] == 0 {
                    0.0
                } else {
                    part[i] as f64 / self.wall[i] as f64 * self.cpu[i] as f64 * 1e-9
                }
            })
            .sum()
    }
}

static ON: AtomicBool = AtomicBool::new(false);
static TOTALS: Mutex<Totals> = Mutex::new(Totals {
    cpu: [0; 5],
    steps: [0; 5],
    plant: [0; 5],
    controllers: [0; 5],
    coupling: [0; 5],
    wall: [0; 5],
});

/// Start measuring (the sums start at 0).
pub fn start() {
    *TOTALS.lock().expect("profile lock") = Totals::default();
    ON.store(true, Ordering::SeqCst);
}

/// Stop measuring; the sums since `start`.
pub fn stop() -> Totals {
    ON.store(false, Ordering::SeqCst);
    *TOTALS.lock().expect("profile lock")
}

fn thread_cpu_ns() -> u64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid timespec pointer and a clock every Linux has.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

/// Measures one stretch of a run on the current thread; adds to the sums
/// when dropped. `None` (nothing measured, plain steps) when profiling is
/// off.
pub struct Meter {
    phase: Phase,
    cpu_mark: u64,
    wall_mark: Instant,
    plant_slot: Option<usize>,
    slave_ns: Vec<u64>,
    local: Totals,
}

impl Meter {
    pub fn new(phase: Phase) -> Option<Meter> {
        if !ON.load(Ordering::Relaxed) {
            return None;
        }
        Some(Meter {
            phase,
            cpu_mark: thread_cpu_ns(),
            wall_mark: Instant::now(),
            plant_slot: None,
            slave_ns: Vec::new(),
            local: Totals::default(),
        })
    }

    /// Charge the time since the last mark to the current phase and go on
    /// in `phase`.
    pub fn switch(&mut self, phase: Phase) {
        let (cpu, wall) = (thread_cpu_ns(), Instant::now());
        let i = self.phase as usize;
        self.local.cpu[i] += cpu - self.cpu_mark;
        self.local.wall[i] += (wall - self.wall_mark).as_nanos() as u64;
        self.cpu_mark = cpu;
        self.wall_mark = wall;
        self.phase = phase;
    }

    /// The phase being measured.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    fn step_timed(&mut self, sys: &mut System, t: f64, h: f64) -> Result<(), Error> {
        if self.slave_ns.is_empty() {
            let names = sys.slave_names();
            self.plant_slot = names.iter().position(|n| *n == super::signals::PLANT);
            self.slave_ns = vec![0; names.len()];
        }
        let i = self.phase as usize;
        self.slave_ns.fill(0);
        let mut exchange = 0;
        sys.step_timed(t, h, &mut exchange, &mut self.slave_ns)?;
        let plant = self.plant_slot.map_or(0, |k| self.slave_ns[k]);
        self.local.coupling[i] += exchange;
        self.local.plant[i] += plant;
        self.local.controllers[i] += self.slave_ns.iter().sum::<u64>() - plant;
        self.local.steps[i] += 1;
        Ok(())
    }
}

impl Drop for Meter {
    fn drop(&mut self) {
        self.switch(self.phase);
        if let Ok(mut t) = TOTALS.lock() {
            t.add(&self.local);
        }
    }
}

/// One communication step of `sys`, measured when `meter` is on.
pub fn step(meter: &mut Option<Meter>, sys: &mut System, t: f64, h: f64) -> Result<(), Error> {
    match meter {
        Some(m) => m.step_timed(sys, t, h),
        None => sys.step(t, h),
    }
}
