//! What the tracker gives back: the pulse trains, the positions and a report per joint.

use std::fmt;

use crate::step::Limit;

/// The sense of a pulse train: towards increasing or decreasing joint angle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Direction {
    /// Towards increasing joint angle.
    Forward,
    /// Towards decreasing joint angle.
    Reverse,
}

/// The pulses issued at one step time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pulse {
    /// The step time at which the pulses are issued, s. They move the shaft to its position
    /// at the next step time.
    pub time: f64,
    /// Their sense.
    pub direction: Direction,
    /// How many (at least 1; at most the motor's maximum pulse rate · the step period).
    pub count: u32,
}

/// Where the motor's limits kept a joint from following its profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitReport {
    /// The limit that bound first.
    pub first: Limit,
    /// The first step time at which a limit bound, s.
    pub first_time: f64,
    /// The last step time at which a limit bound, s.
    pub last_time: f64,
    /// Step times at which the pulse-rate (top-speed) limit bound.
    pub rate_steps: usize,
    /// Step times at which the acceleration limit bound.
    pub acceleration_steps: usize,
}

/// How well one joint followed its profile. Errors are desired − commanded joint angle, rad,
/// at the step times.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointReport {
    /// One step at the joint, rad (half of it is the best any stepper can promise).
    pub resolution: f64,
    /// The largest |error|, rad.
    pub max_error: f64,
    /// Where it occurred, s.
    pub max_error_time: f64,
    /// Root mean square of the error over the step times, rad.
    pub rms_error: f64,
    /// The error at the profile's end time (the first step time at or after it), rad: the lag
    /// the motor still has when the motion should be over.
    pub end_error: f64,
    /// The error at the last step time (after the settle time), rad.
    pub final_error: f64,
    /// The last step time at which |error| exceeded half a step (plus rounding), if any: until
    /// then the motor lagged.
    pub lagging_until: Option<f64>,
    /// Pulses issued in all.
    pub steps: u64,
    /// Changes of direction between consecutive pulse trains.
    pub reversals: u64,
    /// The highest step rate of the step generator, steps/s (never above
    /// [`step_rate_limit`](Self::step_rate_limit)).
    pub peak_step_rate: f64,
    /// The top step rate at this step period, steps/s: the motor's
    /// [`max_step_rate_at`](crate::StepperMotor::max_step_rate_at) the period. "Within the
    /// limits" means |q̇| ≤ this · resolution and |q̈| ≤ the motor's joint-side acceleration.
    pub step_rate_limit: f64,
    /// Where a limit bound, or `None` if the joint followed its profile exactly.
    pub limit: Option<LimitReport>,
}

impl JointReport {
    /// Whether the motor's limits bound at any step time.
    #[must_use]
    pub fn limit_hit(&self) -> bool {
        self.limit.is_some()
    }
}

impl fmt::Display for JointReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "step {:.4e} rad; max error {:.4e} rad at {:.5} s; rms {:.4e} rad; end {:.4e} rad; {} steps, {} reversals, peak {:.1} steps/s",
            self.resolution,
            self.max_error,
            self.max_error_time,
            self.rms_error,
            self.end_error,
            self.steps,
            self.reversals,
            self.peak_step_rate
        )?;
        match self.limit {
            None => write!(f, "; no limit bound"),
            Some(l) => write!(
                f,
                "; {:?} limit first at {:.5} s, last at {:.5} s ({} rate, {} acceleration step times)",
                l.first, l.first_time, l.last_time, l.rate_steps, l.acceleration_steps
            ),
        }
    }
}

/// One joint's result.
#[derive(Debug, Clone, PartialEq)]
pub struct JointTrack {
    /// The pulse trains, in time order; step times without a pulse are left out.
    pub pulses: Vec<Pulse>,
    /// The profile's position at every step time, rad (empty unless positions are recorded).
    pub desired: Vec<f64>,
    /// The shaft's position at every step time, as a joint angle, rad (empty unless positions
    /// are recorded).
    pub commanded: Vec<f64>,
    /// The report.
    pub report: JointReport,
}

/// The result of tracking every joint on common step times tₖ = start + k·period.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracking {
    /// t₀ of the step times, s: the earliest start of the profiles.
    pub start_time: f64,
    /// The step period, s.
    pub step_period: f64,
    /// The number of step times (k = 0, …, count − 1).
    pub step_times: usize,
    /// The joints, in the order of the profiles.
    pub joints: Vec<JointTrack>,
}

impl Tracking {
    /// The k-th step time, s.
    #[must_use]
    pub fn time(&self, k: usize) -> f64 {
        step_time(self.start_time, self.step_period, k)
    }

    /// The reports, one per joint.
    pub fn reports(&self) -> impl Iterator<Item = &JointReport> {
        self.joints.iter().map(|j| &j.report)
    }
}

/// tₖ = start + k·period, the one formula for step times.
#[inline]
pub(crate) fn step_time(start: f64, period: f64, k: usize) -> f64 {
    start + k as f64 * period
}
