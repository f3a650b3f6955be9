//! The ECU's own clock: a controller samples its inputs and decides at
//! `origin + k * period`, whatever communication step the master uses.
//!
//! A co-simulation master holds every input over a communication step and
//! reads every output at its end. A controller that decides once per
//! `fmi2DoStep` therefore has a loop (rate estimates, switching instants,
//! limit-cycle period) that changes with the master's step, and so do the
//! results. An ECU does not know the master: it samples at its fixed period
//! and writes its command a fixed computation delay later. `Schedule` walks
//! the events inside one `[t, t + h)`: the samples that fall inside it (a
//! sample at `t + h` belongs to the next step, whose inputs are those at
//! `t + h`), the commands that become due, and the actuator time between
//! them. The outputs are refreshed on the same clock: at every sample instant
//! (also one that ends a step), before anything else happens at it, the
//! output becomes the actuator state then, and it is held in between. For
//! every step that divides the period the samples then see the same plant
//! states and the plant sees the same piecewise-constant inputs, changing at
//! the same instants: the master's step drops out of the loop.

use crate::spec::ParamError;
use serde::{Deserialize, Serialize};

/// Instants closer than this fraction of the period are the same instant
/// (communication points are `k h` and samples `k period`, both computed by
/// multiplication, so they agree to rounding).
const SAME_INSTANT: f64 = 1e-9;

/// Most samples one communication step may run (1000 s at 1 ms): a longer
/// step is rejected by `check_step` instead of computing for minutes.
pub const MAX_SAMPLES_PER_STEP: f64 = 1e6;

/// What a sampled controller does at its events (see `Schedule::run`).
pub trait Sampled {
    /// The decision of one sample, written to the actuators when due.
    type Command: Copy;
    /// Advance the actuators over `dt` > 0 with the command in force.
    fn advance(&mut self, dt: f64);
    /// The ECU's sample at `time`: read the (held) inputs and decide.
    fn sample(&mut self, time: f64) -> Self::Command;
    /// The command becomes the one in force.
    fn apply(&mut self, command: Self::Command);
    /// The outputs become the actuator state now (a sample instant).
    fn refresh(&mut self);
}

/// The sample clock and the command on its way to the actuators.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Schedule<C> {
    period: f64,
    delay: f64,
    /// Time of sample 0 (the first step's start); `None` before the first step.
    origin: Option<f64>,
    /// Index of the next sample not yet taken.
    next: u64,
    /// Where the actuators are in time.
    time: f64,
    /// A decided command and the instant it is written.
    pending: Option<(f64, C)>,
}

impl<C: Copy> Schedule<C> {
    /// A clock of `period` > 0 whose commands are written `delay` after
    /// their sample, 0 <= `delay` <= `period` (so at most one is pending).
    pub fn new(period: f64, delay: f64) -> Result<Self, ParamError> {
        if !(period.is_finite() && period > 0.0) {
            return Err(ParamError::Rule(format!(
                "sample_period must be > 0 (got {period})"
            )));
        }
        if !(delay.is_finite() && (0.0..=period).contains(&delay)) {
            return Err(ParamError::Rule(format!(
                "computation_delay must be in [0, sample_period = {period}] (got {delay})"
            )));
        }
        Ok(Schedule {
            period,
            delay,
            origin: None,
            next: 0,
            time: 0.0,
            pending: None,
        })
    }

    pub fn period(&self) -> f64 {
        self.period
    }

    /// Reject a communication step that would run more than
    /// `MAX_SAMPLES_PER_STEP` samples. The reason is a message: the
    /// controllers' FMUs fail the step with it (`StepOutcome::Error`).
    pub fn check_step(&self, h: f64) -> Result<(), String> {
        if h / self.period > MAX_SAMPLES_PER_STEP {
            return Err(format!(
                "communication step {h} s would run more than {MAX_SAMPLES_PER_STEP:e} samples of sample_period = {} s",
                self.period
            ));
        }
        Ok(())
    }

    fn sample_time(&self, origin: f64) -> f64 {
        origin + self.next as f64 * self.period
    }

    /// A step that does not start where the last one ended (a master that
    /// restarts or jumps): the clock continues on its grid from the first
    /// sample at or after `time`, and the actuators are taken to be at `time`.
    fn resync(&mut self, origin: f64, time: f64) {
        let k = ((time - origin) / self.period - SAME_INSTANT)
            .ceil()
            .max(0.0);
        self.next = k as u64;
        self.time = time;
    }

    /// Run the events of `[start, start + h)` on `sys`: the actuators advance
    /// between them; at a sample instant the outputs are refreshed first,
    /// then a command due then is written (the decision of the previous
    /// period), then the sample decides; a command due exactly at `end` is
    /// written in this step, and the outputs are refreshed at `end` if it is
    /// a sample instant (the next step's sample would refresh them to the
    /// same values before deciding).
    pub fn run<S: Sampled<Command = C>>(&mut self, sys: &mut S, start: f64, h: f64) {
        let origin = *self.origin.get_or_insert(start);
        let eps = SAME_INSTANT * self.period;
        if (start - self.time).abs() > eps {
            self.resync(origin, start);
        }
        // Positions inside the step, snapped to its ends: the actuators then
        // advance by exactly `h` when the only sample is at the start (the
        // same arithmetic whether the step is one period or a fraction).
        let rel = |t: f64| {
            let r = t - start;
            if r.abs() <= eps {
                0.0
            } else if (r - h).abs() <= eps {
                h
            } else {
                r
            }
        };
        let mut pos = 0.0;
        // Far from t = 0 the grid's instants may not be representable one
        // period apart; the count bounds the loop whatever the times.
        let most = (h / self.period).ceil().min(MAX_SAMPLES_PER_STEP) as u64 + 1;
        let mut taken = 0;
        loop {
            if taken > most {
                break;
            }
            let sample = Some(self.sample_time(origin)).filter(|&t| rel(t) < h);
            let command = self.pending.filter(|&(t, _)| rel(t) <= h);
            let at = match (sample, command) {
                (None, None) => break,
                (Some(s), Some((c, _))) => rel(s).min(rel(c)),
                (Some(s), None) => rel(s),
                (None, Some((c, _))) => rel(c),
            };
            pos = Self::advance_to(sys, pos, at);
            let at_sample = sample.is_some_and(|s| rel(s) <= at);
            if at_sample {
                sys.refresh();
            }
            if let Some((_, cmd)) = command.filter(|&(c, _)| rel(c) <= at) {
                sys.apply(cmd);
                self.pending = None;
            }
            if let Some(s) = sample.filter(|_| at_sample) {
                self.next += 1;
                taken += 1;
                let cmd = sys.sample(s);
                if self.delay <= eps {
                    sys.apply(cmd);
                } else {
                    self.pending = Some((s + self.delay, cmd));
                }
            }
        }
        Self::advance_to(sys, pos, h);
        self.time = start + h;
        if rel(self.sample_time(origin)) == h {
            sys.refresh();
        }
    }

    /// Advance the actuators from position `pos` to `at` in the step.
    fn advance_to<S: Sampled<Command = C>>(sys: &mut S, pos: f64, at: f64) -> f64 {
        if at > pos {
            sys.advance(at - pos);
        }
        pos.max(at)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Records the events it sees; the actuator is an integrator of the
    /// command (so its state is the time-integral of what was in force).
    #[derive(Default)]
    struct Probe {
        samples: Vec<f64>,
        applied: Vec<f64>,
        command: f64,
        state: f64,
        advanced: f64,
        clock: f64,
        output: f64,
        refreshed: Vec<f64>,
    }

    impl Sampled for Probe {
        type Command = f64;
        fn advance(&mut self, dt: f64) {
            self.state += self.command * dt;
            self.advanced += dt;
            self.clock += dt;
        }
        fn sample(&mut self, time: f64) -> f64 {
            self.samples.push(time);
            time
        }
        fn apply(&mut self, c: f64) {
            self.applied.push(self.clock);
            self.command = c;
        }
        fn refresh(&mut self) {
            self.output = self.state;
            self.refreshed.push(self.clock);
        }
    }

    fn drive(period: f64, delay: f64, h: f64, until: f64) -> Probe {
        drive_seen(period, delay, h, until).0
    }

    /// Also returns the output at every communication point.
    fn drive_seen(period: f64, delay: f64, h: f64, until: f64) -> (Probe, Vec<f64>) {
        let mut s = Schedule::new(period, delay).unwrap();
        let mut p = Probe::default();
        let mut seen = vec![p.output];
        let n = (until / h).round() as u64;
        for k in 0..n {
            let t = k as f64 * h;
            s.run(&mut p, t, h);
            seen.push(p.output);
        }
        (p, seen)
    }

    #[test]
    fn the_plant_sees_the_same_inputs_for_steps_that_divide_the_period() {
        // What a master holds over each of its steps, on a 1/8 ms grid: the
        // output at the step's start. Identical for 1, 1/2, 1/4 ms steps,
        // with and without a computation delay.
        let fine = |h: f64, seen: &[f64]| -> Vec<f64> {
            let per = (h / 1.25e-4).round() as usize;
            seen[..seen.len() - 1]
                .iter()
                .flat_map(|&y| std::iter::repeat_n(y, per))
                .collect()
        };
        for delay in [0.0, 1e-3] {
            let (_, seen) = drive_seen(1e-3, delay, 1e-3, 1e-2);
            let reference = fine(1e-3, &seen);
            assert!(reference.iter().any(|&y| y != 0.0));
            for h in [5e-4, 2.5e-4] {
                let (_, seen) = drive_seen(1e-3, delay, h, 1e-2);
                let got = fine(h, &seen);
                assert_eq!(got.len(), reference.len());
                for (a, b) in got.iter().zip(&reference) {
                    assert!((a - b).abs() < 1e-15, "delay {delay}, h {h}: {a} vs {b}");
                }
            }
        }
        // The outputs change only at sample instants.
        let (p, _) = drive_seen(1e-3, 0.0, 2.5e-4, 5e-3);
        for t in p.refreshed {
            let k = t / 1e-3;
            assert!((k - k.round()).abs() < 1e-9, "refreshed at {t}");
        }
    }

    #[test]
    fn samples_on_the_own_grid_whatever_the_step() {
        // 10 ms of a 1 ms clock: samples 0 .. 9 ms for steps that divide the
        // period, and for steps that do not (0.3 ms, 2.5 ms).
        for h in [1e-3, 5e-4, 2.5e-4, 3e-4, 2.5e-3, 1e-2] {
            let until = if h == 3e-4 { 9.9e-3 } else { 1e-2 };
            let p = drive(1e-3, 0.0, h, until);
            let expect: Vec<f64> = (0..10).map(|k| k as f64 * 1e-3).collect();
            assert_eq!(p.samples.len(), 10, "h {h}: {:?}", p.samples);
            for (a, b) in p.samples.iter().zip(&expect) {
                assert!((a - b).abs() < 1e-15, "h {h}: {a} vs {b}");
            }
            assert!((p.advanced - until).abs() < 1e-12, "h {h}");
        }
    }

    #[test]
    fn commands_start_at_the_same_instants_for_steps_that_divide_the_period() {
        // The integrator's state at the end is the exact integral of the
        // commands in force: with command = sample time and a delay d, it is
        // sum_k k T * (T) shifted by d; the same for every dividing step.
        for delay in [0.0, 5e-4, 1e-3] {
            let reference = drive(1e-3, delay, 1e-3, 1e-2);
            for h in [5e-4, 2.5e-4, 1.25e-4] {
                let p = drive(1e-3, delay, h, 1e-2);
                assert!(
                    (p.state - reference.state).abs() < 1e-15,
                    "delay {delay}, h {h}: {} vs {}",
                    p.state,
                    reference.state
                );
                assert_eq!(p.applied.len(), reference.applied.len());
            }
            // by hand: commands k T (k = 0 .. 9) in force from k T + d to
            // (k + 1) T + d, the last one cut at 10 T
            let t = 1e-3;
            let by_hand: f64 = (0..10)
                .map(|k| k as f64 * t * ((k as f64 + 1.0) * t + delay).min(10.0 * t))
                .sum::<f64>()
                - (0..10)
                    .map(|k| k as f64 * t * (k as f64 * t + delay))
                    .sum::<f64>();
            assert!(
                (reference.state - by_hand).abs() < 1e-15,
                "delay {delay}: {} vs {by_hand}",
                reference.state
            );
        }
    }

    #[test]
    fn a_command_due_at_the_end_of_a_step_is_in_its_output() {
        // Delay of one period: the command of sample 0 is written at 1 ms,
        // the end of the first 1 ms step.
        let mut s = Schedule::new(1e-3, 1e-3).unwrap();
        let mut p = Probe::default();
        s.run(&mut p, 0.0, 1e-3);
        assert_eq!(p.applied.len(), 1);
        assert!((p.applied[0] - 1e-3).abs() < 1e-15);
    }

    #[test]
    fn a_jump_in_time_resyncs_on_the_grid() {
        let mut s = Schedule::new(1e-3, 0.0).unwrap();
        let mut p = Probe::default();
        s.run(&mut p, 0.0, 1e-3);
        // The master restarts at 5.5 ms: the next sample is 6 ms, not the
        // missed 1 .. 5 ms ones.
        s.run(&mut p, 5.5e-3, 1e-3);
        assert_eq!(p.samples.len(), 2);
        assert!((p.samples[1] - 6e-3).abs() < 1e-15);
        // Backward (a master that repeats a step): again on the grid.
        s.run(&mut p, 6e-3, 1e-3);
        assert!((p.samples[2] - 6e-3).abs() < 1e-15);
    }

    #[test]
    fn huge_steps_and_times_end() {
        let mut s = Schedule::new(1e-3, 0.0).unwrap();
        assert!(s.check_step(10.0).is_ok());
        assert!(s.check_step(1e30).is_err());
        let mut p = Probe::default();
        // Far out in time the next sample instant rounds to the same
        // number: the step still ends, with at most h / period + 2 samples.
        s.run(&mut p, 1e20, 1e-3);
        s.run(&mut p, 1e20, 10.0);
        assert!(p.samples.len() <= 3 + 10_002, "{}", p.samples.len());
    }

    #[test]
    fn rejects_bad_periods_and_delays() {
        assert!(Schedule::<f64>::new(0.0, 0.0).is_err());
        assert!(Schedule::<f64>::new(f64::NAN, 0.0).is_err());
        assert!(Schedule::<f64>::new(1e-3, 2e-3).is_err());
        assert!(Schedule::<f64>::new(1e-3, -1e-4).is_err());
    }
}
