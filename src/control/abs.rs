//! Anti-lock braking: bang-bang slip control of each wheel.
//!
//! The controller sees only what a real ABS ECU measures: the four wheel
//! speeds and a vehicle speed reference. It estimates each wheel's slip
//! `lambda = (v - omega rw) / v` and switches the brake torque command between
//! three phases: *apply* (build up toward the axle's maximum torque) while the
//! slip is below the desired band, *release* (toward zero) above it, *hold*
//! inside it. The ECU samples at its own `sample_period` (docs/controllers.md:
//! why not at the master's step) and writes its decision
//! `computation_delay` later; the brake itself is a first-order lag,
//! integrated exactly between those instants.
//!
//! A pure threshold switch only reacts once the slip has already left the
//! band, and with a 10 ms brake lag the slip then overshoots by several
//! hundredths. The switch therefore acts on the slip *predicted* one lead
//! time ahead from the sampled slip and its finite-difference rate, which is
//! what the wheel-acceleration thresholds of production ABS achieve: the
//! torque starts to change before the band edge is reached.
//!
//! Near standstill the slip is meaningless (0/0): below `min_speed` the
//! controller stops switching and holds `standstill_torque`; it resumes slip
//! control only above `STANDSTILL_EXIT_FACTOR * min_speed`, so a speed that
//! hovers around `min_speed` (a car coming to rest or reversing after the
//! crash) cannot make it chatter. Speeds of either sign are handled: the
//! formula is the same when the car rolls backward (v < 0, omega < 0).

use super::lag_step;
use super::sampling::{Sampled, Schedule};
use crate::real;
use crate::spec::{self, ParamError, ParamSpec};
use serde::{Deserialize, Serialize};

/// The vehicle leaves the standstill hold only above this multiple of
/// `min_speed` (hysteresis against chatter).
pub const STANDSTILL_EXIT_FACTOR: f64 = 1.5;

/// Design parameters of the ABS (defaults: docs/controllers.md).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AbsParams {
    /// Lower edge of the desired slip band.
    pub slip_low: f64,
    /// Upper edge of the desired slip band.
    pub slip_high: f64,
    /// Rolling radius used to turn wheel spin into wheel-centre speed, m.
    pub wheel_radius: f64,
    /// Maximum brake torque of one front wheel, N m.
    pub max_torque_front: f64,
    /// Maximum brake torque of one rear wheel, N m.
    pub max_torque_rear: f64,
    /// Time constant of the brake's first-order lag, s (0 = ideal brake).
    pub torque_time_constant: f64,
    /// Look-ahead of the slip prediction used for switching, s (0 = switch on
    /// the measured slip).
    pub slip_lead_time: f64,
    /// The ABS brakes from this time on (t = 0 is the VDCS trigger), s.
    pub activation_time: f64,
    /// Below this |vehicle speed| the slip is not controlled, m/s.
    pub min_speed: f64,
    /// Brake torque per wheel held below `min_speed` (clipped to the axle's
    /// maximum), N m.
    pub standstill_torque: f64,
    /// The ECU's sampling period, s (independent of the communication step).
    pub sample_period: f64,
    /// From a sample to its command reaching the brakes, s (0 ..
    /// `sample_period`).
    pub computation_delay: f64,
}

impl Default for AbsParams {
    fn default() -> Self {
        AbsParams {
            slip_low: 0.18,
            slip_high: 0.30,
            wheel_radius: 0.3,
            max_torque_front: 2500.0,
            max_torque_rear: 1100.0,
            torque_time_constant: 0.01,
            slip_lead_time: 0.01,
            activation_time: 0.0,
            min_speed: 1.0,
            standstill_torque: 300.0,
            sample_period: 1e-3,
            computation_delay: 0.0,
        }
    }
}

/// Every parameter of `AbsParams`, one line each: FMU name, unit,
/// description, range and field (src/spec.rs). The AbsController rows
/// (src/models/abs.rs), `validate()`'s finiteness and range checks and
/// `AbsParams::set`/`get` come from here; the order is the FMU's value
/// reference order (append only: a new parameter is a line at the end).
pub static SPECS: &[ParamSpec<AbsParams>] = &[
    real!(AbsParams.slip_low, "slip_low", "1", "Lower edge of the desired slip band: below it the brake torque builds up").range(0.0, 1.0),
    real!(AbsParams.slip_high, "slip_high", "1", "Upper edge of the desired slip band: above it the brake torque is released").range(0.0, 1.0),
    real!(AbsParams.wheel_radius, "wheel_radius", "m", "Rolling radius used to estimate the slip from the wheel spin").min(0.0),
    real!(AbsParams.max_torque_front, "max_torque_front", "N.m", "Maximum brake torque of one front wheel").min(0.0),
    real!(AbsParams.max_torque_rear, "max_torque_rear", "N.m", "Maximum brake torque of one rear wheel").min(0.0),
    real!(AbsParams.torque_time_constant, "torque_time_constant", "s", "Time constant of the brake's first-order lag (0 = ideal brake)").min(0.0),
    real!(AbsParams.slip_lead_time, "slip_lead_time", "s", "Look-ahead of the slip prediction the switching acts on (0 = switch on the measured slip)").min(0.0),
    real!(AbsParams.activation_time, "activation_time", "s", "Time from which the ABS brakes (t = 0 is the VDCS trigger, 1.5 s before the nominal impact)"),
    real!(AbsParams.min_speed, "min_speed", "m/s", "Below this |vehicle_speed| the slip is not controlled and standstill_torque is held (left again above 1.5 x min_speed)").min(0.0),
    real!(AbsParams.standstill_torque, "standstill_torque", "N.m", "Brake torque per wheel held near standstill (clipped to the axle maximum)").min(0.0),
    // appended later (after the FMU's outputs of the first version)
    real!(AbsParams.sample_period, "sample_period", "s", "The ECU's sampling period, independent of the communication step: a step of any length runs the samples that fall inside it (inputs held over the step)").min(0.0),
    real!(AbsParams.computation_delay, "computation_delay", "s", "From a sample to its command reaching the brakes (0 .. sample_period)").min(0.0),
];

impl AbsParams {
    /// Reject parameter sets the controller cannot work with.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.cross_checks().map_err(ParamError::Rule)?;
        Schedule::<[Phase; 4]>::new(self.sample_period, self.computation_delay)?;
        // every spec's range (the rules already hold what they cover; a
        // new spec line is checked here without code)
        spec::check_all(SPECS, self)
    }

    /// The rules between parameters, in a fixed order (the sampling
    /// schedule's, with its own error, after them in `validate`).
    fn cross_checks(&self) -> Result<(), String> {
        if !spec::all_finite(SPECS, self) {
            return Err("ABS parameters must be finite".into());
        }
        if !(0.0 < self.slip_low && self.slip_low < self.slip_high && self.slip_high < 1.0) {
            return Err(format!(
                "the slip band needs 0 < slip_low < slip_high < 1 (got {} .. {})",
                self.slip_low, self.slip_high
            ));
        }
        if self.wheel_radius <= 0.0 {
            return Err("wheel_radius must be > 0".into());
        }
        if self.max_torque_front < 0.0 || self.max_torque_rear < 0.0 || self.standstill_torque < 0.0
        {
            return Err("brake torques must be >= 0".into());
        }
        if self.torque_time_constant < 0.0 || self.slip_lead_time < 0.0 {
            return Err("torque_time_constant and slip_lead_time must be >= 0".into());
        }
        if self.min_speed <= 0.0 {
            return Err("min_speed must be > 0 (it guards the slip division)".into());
        }
        Ok(())
    }

    /// Set the parameter with FMU name `name` (a line of `SPECS`).
    pub fn set(&mut self, name: &str, x: f64) -> Result<(), ParamError> {
        spec::set(SPECS, self, name, x)
    }

    /// The value of the parameter with FMU name `name` (a line of `SPECS`).
    pub fn get(&self, name: &str) -> Result<f64, ParamError> {
        spec::get(SPECS, self, name)
    }

    /// Maximum torque of corner `k` (0, 1 front; 2, 3 rear).
    pub fn max_torque(&self, k: usize) -> f64 {
        if k < 2 {
            self.max_torque_front
        } else {
            self.max_torque_rear
        }
    }
}

/// What the controller is doing with one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    /// Not activated (or disabled): torque released.
    Off,
    /// Slip (predicted) below the band: build up torque.
    Apply,
    /// Slip inside the band: keep the torque.
    Hold,
    /// Slip (predicted) above the band: release torque.
    Release,
    /// Vehicle (nearly) at rest: hold the standstill torque.
    Standstill,
}

impl Phase {
    /// Integer code for an FMU output.
    pub fn code(self) -> i32 {
        match self {
            Phase::Off => 0,
            Phase::Apply => 1,
            Phase::Hold => 2,
            Phase::Release => 3,
            Phase::Standstill => 4,
        }
    }
}

/// Measurements the ECU reads at a sampling instant.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AbsInputs {
    /// Vehicle speed reference, m/s (forward positive).
    pub vehicle_speed: f64,
    /// Wheel spin, rad/s, corners fR, fL, rR, rL.
    pub wheel_speed: [f64; 4],
    /// External enable (e.g. from the driver-assistance system).
    pub enable: bool,
}

/// State of one wheel's channel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WheelChannel {
    /// Brake torque now applied (the lagged actuator state), N m, >= 0.
    pub torque: f64,
    /// Brake torque reported to the plant: `torque` at the last sample
    /// instant (the ECU's clock, `sampling`), N m.
    pub output: f64,
    /// Torque the brake is heading to (the command in force), N m.
    pub target: f64,
    /// Last estimated slip (0 when not estimated).
    pub slip: f64,
    /// Whether `slip` is a valid previous sample for the rate estimate.
    pub slip_valid: bool,
    pub phase: Phase,
}

/// The ABS controller state (serialized by the FMI layer).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Abs {
    pub params: AbsParams,
    pub wheels: [WheelChannel; 4],
    /// Vehicle-level standstill latch (with hysteresis).
    pub standstill: bool,
    pub schedule: Schedule<[Phase; 4]>,
}

impl Abs {
    pub fn new(params: AbsParams) -> Result<Self, ParamError> {
        params.validate()?;
        let wheel = WheelChannel {
            torque: 0.0,
            output: 0.0,
            target: 0.0,
            slip: 0.0,
            slip_valid: false,
            phase: Phase::Off,
        };
        Ok(Abs {
            params,
            wheels: [wheel; 4],
            standstill: false,
            schedule: Schedule::new(params.sample_period, params.computation_delay)?,
        })
    }

    /// Brake torques for the plant (the brakes' state at the last sample
    /// instant), N m, corners fR, fL, rR, rL.
    pub fn torques(&self) -> [f64; 4] {
        self.wheels.map(|w| w.output)
    }

    /// Last slip estimates.
    pub fn slips(&self) -> [f64; 4] {
        self.wheels.map(|w| w.slip)
    }

    /// Hold the inputs over `[time, time + h)`: the ECU samples that fall
    /// inside decide each wheel's phase, the brakes advance between them.
    pub fn step(&mut self, time: f64, h: f64, inputs: &AbsInputs) {
        let mut schedule = self.schedule;
        schedule.run(&mut Ecu { abs: self, inputs }, time, h);
        self.schedule = schedule;
    }

    /// One sample: update the standstill latch, estimate the slips and pick
    /// each wheel's phase.
    fn sample(&mut self, time: f64, inputs: &AbsInputs) -> [Phase; 4] {
        let p = self.params;
        let v = if inputs.vehicle_speed.is_finite() {
            inputs.vehicle_speed
        } else {
            0.0
        };
        let speed = v.abs();
        if self.standstill {
            if speed > STANDSTILL_EXIT_FACTOR * p.min_speed {
                self.standstill = false;
            }
        } else if speed < p.min_speed {
            self.standstill = true;
        }
        let active = inputs.enable && time >= p.activation_time - 1e-12;
        let standstill = self.standstill;
        for (k, w) in self.wheels.iter_mut().enumerate() {
            w.phase = if !active || standstill {
                w.slip_valid = false;
                w.slip = 0.0;
                if active {
                    Phase::Standstill
                } else {
                    Phase::Off
                }
            } else {
                let omega = if inputs.wheel_speed[k].is_finite() {
                    inputs.wheel_speed[k]
                } else {
                    0.0
                };
                w.switch(&p, v, omega)
            };
        }
        self.wheels.map(|w| w.phase)
    }

    /// The command of a sample reaches the brakes: each wheel's target.
    fn apply(&mut self, phases: [Phase; 4]) {
        let p = self.params;
        for (k, (w, phase)) in self.wheels.iter_mut().zip(phases).enumerate() {
            let t_max = p.max_torque(k);
            w.target = match phase {
                Phase::Off | Phase::Release => 0.0,
                Phase::Apply => t_max,
                Phase::Hold => w.torque,
                Phase::Standstill => p.standstill_torque.min(t_max),
            };
        }
    }

    fn advance(&mut self, dt: f64) {
        let p = self.params;
        for (k, w) in self.wheels.iter_mut().enumerate() {
            // The lag output is a convex combination of the old torque and a
            // target in [0, t_max]; the clamp only removes rounding.
            w.torque = lag_step(w.torque, w.target, p.torque_time_constant, dt)
                .clamp(0.0, p.max_torque(k));
        }
    }
}

impl WheelChannel {
    /// Slip control of one wheel at a sample (|v| >= min_speed > 0): the
    /// phase from the slip predicted `slip_lead_time` ahead with the rate
    /// over the last sample period.
    fn switch(&mut self, p: &AbsParams, v: f64, omega: f64) -> Phase {
        let slip = (v - omega * p.wheel_radius) / v;
        let rate = if self.slip_valid {
            (slip - self.slip) / p.sample_period
        } else {
            0.0
        };
        self.slip = slip;
        self.slip_valid = true;
        let predicted = slip + rate * p.slip_lead_time;
        if predicted < p.slip_low {
            Phase::Apply
        } else if predicted > p.slip_high {
            Phase::Release
        } else {
            Phase::Hold
        }
    }
}

/// The ABS with the inputs held over one communication step.
struct Ecu<'a> {
    abs: &'a mut Abs,
    inputs: &'a AbsInputs,
}

impl Sampled for Ecu<'_> {
    type Command = [Phase; 4];
    fn advance(&mut self, dt: f64) {
        self.abs.advance(dt);
    }
    fn sample(&mut self, time: f64) -> [Phase; 4] {
        self.abs.sample(time, self.inputs)
    }
    fn apply(&mut self, phases: [Phase; 4]) {
        self.abs.apply(phases);
    }
    fn refresh(&mut self) {
        for w in &mut self.abs.wheels {
            w.output = w.torque;
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Self-contained quarter-car test rig: one wheel with the Ting & Lin
    /// mu-slip curve, a quarter of a 1200 kg car, I_w = 1 kg m^2, rw = 0.3 m.
    /// Integrated with 10 us explicit steps inside each communication step
    /// (brake torque held, as a co-simulation master would).
    pub struct QuarterCar {
        pub v: f64,
        pub omega: f64,
        pub x: f64,
        pub mass: f64,
        pub inertia: f64,
        pub radius: f64,
        pub mu_o: f64,
        pub lambda_o: f64,
    }

    impl QuarterCar {
        pub fn new(v: f64) -> Self {
            QuarterCar {
                v,
                omega: v / 0.3,
                x: 0.0,
                mass: 300.0,
                inertia: 1.0,
                radius: 0.3,
                mu_o: 1.0,
                lambda_o: 0.22,
            }
        }
        pub fn slip(&self) -> f64 {
            let vv = self.v.max(0.1);
            ((vv - self.omega * self.radius) / vv).clamp(-1.0, 1.0)
        }
        fn mu(&self, l: f64) -> f64 {
            2.0 * self.mu_o * self.lambda_o * l / (self.lambda_o * self.lambda_o + l * l)
        }
        /// Advance by `h` with brake torque `tb`; returns the slip extremes
        /// seen inside the step.
        pub fn advance(&mut self, tb: f64, h: f64) -> (f64, f64) {
            let n = (h / 1e-5).round().max(1.0) as usize;
            let dt = h / n as f64;
            let fz = self.mass * 9.81;
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for _ in 0..n {
                let l = self.slip();
                lo = lo.min(l);
                hi = hi.max(l);
                let fb = self.mu(l) * fz;
                let tyre = fb * self.radius;
                let mut omega = self.omega;
                if omega > 0.0 {
                    omega += dt * (tyre - tb) / self.inertia;
                    if omega < 0.0 {
                        omega = 0.0; // the brake locks the wheel
                    }
                } else if tyre.abs() > tb {
                    omega += dt * (tyre - tb * tyre.signum()) / self.inertia;
                }
                self.omega = omega;
                self.v -= dt * fb / self.mass;
                self.x += dt * self.v;
            }
            (lo, hi)
        }
    }

    fn inputs(v: f64, omega: f64) -> AbsInputs {
        AbsInputs {
            vehicle_speed: v,
            wheel_speed: [omega; 4],
            enable: true,
        }
    }

    /// Run the ABS (front channel) on the rig from `v0` until |v| < `v_end`;
    /// returns (slip extremes after the first cycle, distance, number of
    /// completed release phases).
    fn run_abs(params: AbsParams, v0: f64, v_end: f64, h: f64) -> (f64, f64, f64, usize) {
        run_abs_on(params, QuarterCar::new(v0), v_end, h, Coupling::SameStep)
    }

    /// How the rig feeds the ABS's torque to the wheel.
    #[derive(Clone, Copy, PartialEq)]
    enum Coupling {
        /// The torque after the ABS's step, over that step: the control law
        /// without the master's one-step delay.
        SameStep,
        /// The torque of the step's start, as the study's Jacobi master does.
        Jacobi,
    }

    fn run_abs_on(
        params: AbsParams,
        mut car: QuarterCar,
        v_end: f64,
        h: f64,
        coupling: Coupling,
    ) -> (f64, f64, f64, usize) {
        let mut abs = Abs::new(params).unwrap();
        let mut t = 0.0;
        let mut cycles = 0; // completed release phases
        let mut last = Phase::Off;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        while car.v > v_end && t < 10.0 {
            let start = abs.torques()[0];
            abs.step(t, h, &inputs(car.v, car.omega));
            let tb = match coupling {
                Coupling::SameStep => abs.torques()[0],
                Coupling::Jacobi => start,
            };
            let ph = abs.wheels[0].phase;
            if last == Phase::Release && ph != Phase::Release {
                cycles += 1;
            }
            last = ph;
            let (l, u) = car.advance(tb, h);
            // The first cycle is the initial build-up, overshoot and release;
            // from the second apply on the slip must stay in the band.
            if cycles >= 1 {
                lo = lo.min(l);
                hi = hi.max(u);
            }
            t += h;
        }
        (lo, hi, car.x, cycles)
    }

    #[test]
    fn slip_stays_in_band_after_first_cycle() {
        // The control law at its designed 1 ms and at 2 ms sampling.
        for period in [1e-3, 2e-3] {
            let p = AbsParams {
                sample_period: period,
                ..AbsParams::default()
            };
            // Stop before the standstill hold takes over (2 x min_speed).
            let (lo, hi, _, cycles) = run_abs(p, 25.0, 2.0 * p.min_speed, period);
            // It must really cycle (a wheel left alone in the band would
            // pass trivially).
            assert!(cycles >= 3, "period {period}: only {cycles} ABS cycles");
            assert!(
                lo >= p.slip_low && hi <= p.slip_high,
                "period {period}: slip left the band: {lo} .. {hi} ({cycles} cycles)"
            );
        }
    }

    #[test]
    fn slip_stays_in_band_under_a_jacobi_master_at_steps_dividing_the_period() {
        // The master's one-step delay on top (dry road; on the wet one the
        // default lead is too short for it: docs/controllers.md).
        let p = AbsParams::default();
        for h in [1e-3, 5e-4, 2.5e-4] {
            let car = QuarterCar::new(25.0);
            let (lo, hi, _, cycles) = run_abs_on(p, car, 2.0 * p.min_speed, h, Coupling::Jacobi);
            assert!(cycles >= 3, "h {h}: only {cycles} ABS cycles");
            assert!(
                lo >= p.slip_low && hi <= p.slip_high,
                "h {h}: slip left the band: {lo} .. {hi} ({cycles} cycles)"
            );
        }
    }

    #[test]
    fn the_wheel_sees_the_same_torques_for_steps_that_divide_the_period() {
        // The ECU samples on its own 1 ms clock and refreshes its outputs
        // there: the rig's trajectory is the same for 1, 1/2 and 1/4 ms
        // communication steps (up to the rig's own integration, whose 10 us
        // steps divide all three).
        let p = AbsParams::default();
        let run = |h: f64| {
            let mut car = QuarterCar::new(25.0);
            let mut abs = Abs::new(p).unwrap();
            let n = (0.5 / h).round() as usize;
            for i in 0..n {
                let tb = abs.torques()[0];
                abs.step(i as f64 * h, h, &inputs(car.v, car.omega));
                car.advance(tb, h);
            }
            (car.v, car.omega, car.x)
        };
        let reference = run(1e-3);
        for h in [5e-4, 2.5e-4] {
            let (v, omega, x) = run(h);
            assert!(
                (v - reference.0).abs() < 1e-9
                    && (omega - reference.1).abs() < 1e-8
                    && (x - reference.2).abs() < 1e-9,
                "h {h}: {:?} vs {reference:?}",
                (v, omega, x)
            );
        }
    }

    #[test]
    fn slip_band_on_a_wet_road() {
        // Same controller, half the friction (mu_o 0.5): the band is a
        // property of the controller, not of the road it was tuned on.
        let p = AbsParams::default();
        let car = QuarterCar {
            mu_o: 0.5,
            ..QuarterCar::new(25.0)
        };
        let (lo, hi, _, cycles) = run_abs_on(p, car, 2.0 * p.min_speed, 1e-3, Coupling::SameStep);
        assert!(cycles >= 3, "only {cycles} ABS cycles");
        assert!(
            lo >= p.slip_low && hi <= p.slip_high,
            "slip left the band: {lo} .. {hi} ({cycles} cycles)"
        );
    }

    #[test]
    fn shorter_stop_than_locked_wheels() {
        let p = AbsParams::default();
        let (_, _, x_abs, _) = run_abs(p, 25.0, 1.0, 1e-3);
        let mut car = QuarterCar::new(25.0);
        while car.v > 1.0 {
            car.advance(p.max_torque_front, 1e-3);
        }
        assert!(car.omega == 0.0, "the reference run must lock the wheel");
        assert!(x_abs < car.x, "ABS {x_abs} m, locked {} m", car.x);
    }

    #[test]
    fn torque_never_negative_nor_over_limit() {
        let p = AbsParams::default();
        let mut abs = Abs::new(p).unwrap();
        // Adversarial inputs: wheels spinning backward, wildly, NaN, speed
        // crossing zero both ways.
        let mut t = 0.0;
        for i in 0..5000 {
            let v = 20.0 * (i as f64 * 0.013).sin();
            let w = [
                v / 0.3 * (1.0 - 0.5 * (i as f64 * 0.7).sin()),
                -80.0 * (i as f64 * 0.31).cos(),
                if i % 97 == 0 { f64::NAN } else { 0.0 },
                1e6,
            ];
            abs.step(
                t,
                1e-3,
                &AbsInputs {
                    vehicle_speed: v,
                    wheel_speed: w,
                    enable: i % 1000 < 900,
                },
            );
            for (k, tq) in abs.torques().iter().enumerate() {
                assert!(*tq >= 0.0 && *tq <= p.max_torque(k), "corner {k}: {tq}");
                assert!(tq.is_finite());
            }
            t += 1e-3;
        }
    }

    #[test]
    fn off_before_activation_and_when_disabled() {
        let p = AbsParams {
            activation_time: 0.5,
            ..AbsParams::default()
        };
        let mut abs = Abs::new(p).unwrap();
        abs.step(0.2, 1e-3, &inputs(20.0, 20.0 / 0.3));
        assert_eq!(abs.wheels[0].phase, Phase::Off);
        assert_eq!(abs.torques(), [0.0; 4]);
        abs.step(0.5, 1e-3, &inputs(20.0, 20.0 / 0.3));
        assert_eq!(abs.wheels[0].phase, Phase::Apply);
        assert!(abs.torques()[0] > 0.0);
        let mut off = inputs(20.0, 20.0 / 0.3);
        off.enable = false;
        for _ in 0..100 {
            abs.step(0.6, 1e-3, &off);
        }
        assert!(abs.torques()[0] < 1e-3 * p.max_torque_front);
    }

    #[test]
    fn no_chatter_at_standstill() {
        let p = AbsParams::default();
        let mut abs = Abs::new(p).unwrap();
        // Speed dithering around min_speed, locked wheels: once in the
        // standstill hold the phase must not change while |v| stays below
        // the exit threshold.
        abs.step(0.0, 1e-3, &inputs(0.9 * p.min_speed, 0.0));
        assert!(abs.standstill);
        for i in 0..2000 {
            let v = p.min_speed
                * (1.0 + 0.4 * (i as f64 * 0.5).sin())
                * if i > 1000 { -1.0 } else { 1.0 };
            abs.step(1e-3 * i as f64, 1e-3, &inputs(v, 0.0));
            assert_eq!(abs.wheels[0].phase, Phase::Standstill);
        }
        let held = abs.torques();
        assert!((held[0] - p.standstill_torque).abs() < 1e-6);
        assert!((held[2] - p.standstill_torque.min(p.max_torque_rear)).abs() < 1e-6);
        // Exact zero speed: no NaN.
        abs.step(3.0, 1e-3, &inputs(0.0, 0.0));
        assert!(abs.torques().iter().all(|x| x.is_finite()));
        // Reversing faster than the exit threshold resumes slip control with
        // the slip of a backward-rolling wheel (v < 0, omega < 0).
        let v = -3.0 * p.min_speed;
        abs.step(3.1, 1e-3, &inputs(v, 0.9 * v / p.wheel_radius));
        assert!(!abs.standstill);
        assert!((abs.slips()[0] - 0.1).abs() < 1e-12);
        assert_eq!(abs.wheels[0].phase, Phase::Apply);
    }

    #[test]
    fn rejects_bad_parameters() {
        assert!(Abs::new(AbsParams {
            slip_low: 0.3,
            slip_high: 0.2,
            ..AbsParams::default()
        })
        .is_err());
        assert!(Abs::new(AbsParams {
            min_speed: 0.0,
            ..AbsParams::default()
        })
        .is_err());
        assert!(Abs::new(AbsParams {
            max_torque_rear: -1.0,
            ..AbsParams::default()
        })
        .is_err());
        assert!(Abs::new(AbsParams {
            wheel_radius: f64::NAN,
            ..AbsParams::default()
        })
        .is_err());
    }
}
