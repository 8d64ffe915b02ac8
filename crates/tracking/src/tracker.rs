//! [`track`]: every joint of a trajectory through its stepper motor, on common step times.

use knotpath_profiles::{Limits, Profile};

use crate::error::{TrackingError, non_negative, positive};
use crate::motor::StepperMotor;
use crate::report::{Direction, JointReport, JointTrack, LimitReport, Pulse, Tracking, step_time};
use crate::step::{Ahead, Horizon, Limit, Ramp, choose_step};

/// The most step times [`track`] accepts, summed over the joints: 5·10⁷, six joints for 416 s
/// at 20 kHz. It bounds the memory (at most 32 bytes per joint and step time: the recorded
/// positions and a pulse train).
pub const MAX_STEP_TIMES: u64 = 50_000_000;

/// 2⁵³: the largest position, in steps, that f64 counts exactly.
const EXACT_STEPS: f64 = 9_007_199_254_740_992.0;

/// How a motor is moving at the first step time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum MotorStart {
    /// At rest (the default): a motor before its move. A profile that starts moving then
    /// shows as an acceleration limit at the start.
    #[default]
    AtRest,
    /// At the profile's velocity at the first step time (within the top rate): for a
    /// trajectory picked up in motion.
    Moving,
}

/// Step times sampled per call of [`Profile::sample_positions`] (a stack buffer).
const BLOCK: usize = 256;

/// How to track.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(default, deny_unknown_fields)
)]
pub struct TrackingSettings {
    /// The time between step times, s. `None` (the default) takes the time the slowest motor
    /// needs for one step at its fastest step rate: the thesis's "time it takes for the shaft
    /// to move through a step", 50 µs for the Table IV motor. A period must give every motor
    /// room for at least one pulse.
    pub step_period: Option<f64>,
    /// Extra time after the last profile ends, s, for a motor that lags to catch up (0 by
    /// default).
    pub settle_time: f64,
    /// Whether to keep the desired and commanded positions of every step time (on by default;
    /// the pulse trains and reports are always kept).
    pub record_positions: bool,
    /// How the motors are moving at the first step time (at rest by default). Each starts on
    /// the step nearest its profile's start.
    pub start: MotorStart,
    /// The longest look-ahead of the step generator, s: how far past the next step time it
    /// may read the profile to brake in time (when a limit binds, or when the reading proves
    /// the profile beyond the acceleration limit ahead). `None` (the default) sets no cap: the
    /// look-ahead always covers the motor's braking time from its current rate, |v|/a, so a
    /// target that comes to rest is not overshot (docs/tracking.md, section 2). A profile
    /// within the limits is followed exactly as without it.
    /// `Some(h)` caps it at h (rounded down to whole step times); beyond the cap a motor
    /// faster than a·h can overshoot by up to (|v| − a·h)²/(2a). `Some(0.0)` (or any h below
    /// one step period) turns the look-ahead off: the catch-up law alone, which overshoots a
    /// target that brakes harder than a/2 while the motor lags.
    pub look_ahead: Option<f64>,
}

impl Default for TrackingSettings {
    fn default() -> Self {
        Self {
            step_period: None,
            settle_time: 0.0,
            record_positions: true,
            start: MotorStart::AtRest,
            look_ahead: None,
        }
    }
}

/// Tracks every joint's profile with its motor, on the step times
/// tₖ = t₀ + k·Δt, k = 0, 1, …, from the earliest profile start to the latest end (plus the
/// settle time).
///
/// Each motor starts on the step nearest its profile's start, at rest or moving
/// ([`TrackingSettings::start`]). At each step time the tracker reads the shaft, takes the
/// profile's position at the next step time and chooses, by [`choose_step`], among n pulses
/// one way, n the other way and no step (the thesis's section 4.2). The target of that choice
/// is the profile's position whenever the motor's step generator can reach it within the
/// pulse-rate and acceleration limits. Otherwise the generator changes its rate as far towards
/// the profile as the limits allow, with a catch-up law that brakes in time for a target that
/// holds its speed and a look-ahead ([`TrackingSettings::look_ahead`]) that brakes in time for
/// one that comes to rest, and the report names the limit and where it bound (see
/// [`crate::step`]).
///
/// **Within the limits**, |q̇| ≤ [`JointReport::step_rate_limit`](crate::JointReport) ·
/// resolution and |q̈| ≤ [`StepperMotor::joint_max_acceleration`], and starting at the
/// profile's own speed, the shaft is within half a step of the profile at every step time.
/// Rounding is allowed for up to 8 ε of the position per step time: a profile whose
/// evaluation error is larger (a polynomial with huge cancelling coefficients) may show a
/// spurious acceleration limit at the limit's edge.
///
/// Profiles hold their end state outside their own time span, so joints with different spans
/// share the step times.
///
/// # Errors
/// - [`TrackingError::NoJoints`], [`TrackingError::LengthMismatch`]: not one motor per profile;
/// - [`TrackingError::NotPositive`], [`TrackingError::NonFinite`], [`TrackingError::Negative`]:
///   a bad step period, settle time or look-ahead;
/// - [`TrackingError::StepPeriodTooShort`]: a period shorter than a motor's pulse interval;
/// - [`TrackingError::EmptySpan`], [`TrackingError::TooManySteps`]: nothing, or too much, to
///   track;
/// - [`TrackingError::ImpreciseTimes`]: step times so far from zero that f64 cannot space
///   them evenly;
/// - [`TrackingError::NonFiniteProfile`], [`TrackingError::OutOfRange`]: a profile gave a
///   NaN or infinite value, or a position beyond 2⁵³ steps.
///
/// A profile the motor cannot follow is not an error.
///
/// # Example
/// ```
/// use knotpath_profiles::Polynomial;
/// use knotpath_tracking::{TrackingSettings, track};
/// // Joint 1 of the PUMA 560 turns 0.1 rad in 2 s behind the Table IV motor.
/// let q = Polynomial::rest_to_rest_cubic(0.0, 2.0, 0.0, 0.1)?;
/// let motor = knotpath_tracking::table_iv::motor().with_gear_ratio(62.6111)?;
/// let tracking = track(&[q], &[motor], &TrackingSettings::default())?;
/// let report = &tracking.joints[0].report;
/// assert!(report.max_error <= 0.5 * report.resolution * (1.0 + 1e-9));
/// assert!(report.limit.is_none());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn track<P: Profile>(
    profiles: &[P],
    motors: &[StepperMotor],
    settings: &TrackingSettings,
) -> Result<Tracking, TrackingError> {
    if profiles.is_empty() && motors.is_empty() {
        return Err(TrackingError::NoJoints);
    }
    if profiles.len() != motors.len() {
        return Err(TrackingError::LengthMismatch {
            profiles: profiles.len(),
            motors: motors.len(),
        });
    }
    let (grid, max_pulses) = step_times_for(profiles, motors, settings)?;
    let joints = profiles
        .iter()
        .zip(motors)
        .zip(max_pulses)
        .enumerate()
        .map(|(joint, ((profile, motor), max_pulses))| {
            track_joint(joint, profile, motor, max_pulses, &grid, settings)
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Tracking {
        start_time: grid.start,
        step_period: grid.period,
        step_times: grid.count,
        joints,
    })
}

/// Checks that [`track`] can take `motors` (one per joint, in joint order) with `settings`
/// over the span [`start`, `end`] of the profiles: every check of its input but the profiles
/// themselves (the step period against each motor's pulse rate, the settle time, the number
/// of step times, their spacing in f64). For a caller that validates a request before it has
/// the profiles.
///
/// # Errors
/// As [`track`], for everything but the profiles' values.
///
/// ```
/// use knotpath_tracking::table_iv::thesis_motors;
/// use knotpath_tracking::{TrackingError, TrackingSettings, check_settings};
/// let too_short = TrackingSettings { step_period: Some(1e-6), ..TrackingSettings::default() };
/// let e = check_settings(&thesis_motors(), &too_short, 0.0, 1.0).unwrap_err();
/// assert!(matches!(e, TrackingError::StepPeriodTooShort { .. }));
/// assert!(check_settings(&thesis_motors(), &TrackingSettings::default(), 0.0, 1.0).is_ok());
/// ```
pub fn check_settings(
    motors: &[StepperMotor],
    settings: &TrackingSettings,
    start: f64,
    end: f64,
) -> Result<(), TrackingError> {
    if motors.is_empty() {
        return Err(TrackingError::NoJoints);
    }
    for time in [start, end] {
        if !time.is_finite() {
            return Err(TrackingError::NonFinite {
                what: "tracked span end (s)",
                value: time,
            });
        }
    }
    grid_for(motors, settings, start, end).map(|_| ())
}

/// The common step times of `profiles` and each motor's pulses per step time, from the
/// settings; every check of [`track`]'s input but the profiles' values.
fn step_times_for<P: Profile>(
    profiles: &[P],
    motors: &[StepperMotor],
    settings: &TrackingSettings,
) -> Result<(Grid, Vec<u32>), TrackingError> {
    let mut start = f64::INFINITY;
    let mut end = f64::NEG_INFINITY;
    for (joint, profile) in profiles.iter().enumerate() {
        for time in [profile.start_time(), profile.end_time()] {
            if !time.is_finite() {
                return Err(TrackingError::NonFiniteProfile {
                    joint,
                    time,
                    value: time,
                });
            }
        }
        start = start.min(profile.start_time());
        end = end.max(profile.end_time());
    }
    grid_for(motors, settings, start, end)
}

/// Each joint's velocity and acceleration limits under `motors` (one per joint, in joint
/// order) tracked with `settings`, for a time-scaling stage to time a trajectory by: per joint
/// [`StepperMotor::joint_limits_at`] the step period [`track`] will use (the settings' period,
/// or by default the slowest motor's shortest step). The velocity limit is the top step rate
/// *at that period* times the resolution, rad/s (the pulses one step time can carry, which for
/// a faster motor on a slower motor's period is less than its own top rate); the acceleration
/// limit is the motor's acceleration at the joint, rad/s².
///
/// They are exactly the bounds of [`track`]'s guarantee: a trajectory within them, starting at
/// its own speed (at rest, or [`MotorStart::Moving`]), is followed within half a step at every
/// step time with no limit reported, and the look-ahead never acts.
///
/// # Margin
/// The tracker tests each step time's rate against the top rate, and its change against
/// a·Δt, with a rounding slack of 8ε of the positions (in steps) per step time: evaluation
/// errors of about 4ε|q| per position. A trajectory exactly on these limits whose positions
/// round no more than that passes: a time-optimal trapezoid does, on all six Table IV joints
/// (tested). But the change of rate is a second difference of positions, a·Δt² = 2.8e-6 steps
/// for Table IV, so an extra ulp of a position |q| steps from zero weighs
/// 4ε·|q|/(a·Δt²) of the acceleration limit (1.3e-6 at 4 000 steps). A time law that rounds a
/// little more than a trapezoid, sitting on the limit, can therefore show a spurious
/// acceleration limit at the limit's edge. Of 960 rest-to-rest cubics and quintics exactly at
/// the Table IV limits 13 quintics did, at the peak of their deceleration; 6 did at 1 − 1e-7
/// of the limits, and none at 1 − 1e-6 (which is tested). Beyond the slack nothing is
/// forgiven: a trapezoid 1e-6 above either limit is reported (tested), and so, here, is one
/// 1e-9 above.
///
/// So scale these limits by (1 − δ) before timing: δ = 1e-6 for joints within about 10⁴ steps
/// of zero (it costs a millionth of the move's time), more for positions farther out (in
/// proportion), and at least the tolerance η to which the time scaling meets its limits (a
/// numerical integration, a bisection).
///
/// # Errors
/// [`TrackingError::NoJoints`] for no motors; [`TrackingError::NotPositive`] or
/// [`TrackingError::NonFinite`] for a bad step period; [`TrackingError::StepPeriodTooShort`]
/// for a period shorter than a motor's pulse interval.
///
/// ```
/// use knotpath_profiles::{Profile, Trapezoidal};
/// use knotpath_tracking::table_iv::thesis_motors;
/// use knotpath_tracking::{TrackingSettings, joint_limits, track};
/// let motors = thesis_motors();
/// let settings = TrackingSettings::default();
/// let limits = joint_limits(&motors, &settings)?;
/// // Joint 3's fastest 0.2 rad move under its motor: accelerates, and brakes, at the limit.
/// let q = Trapezoidal::time_optimal(0.0, 0.0, 0.2, limits[2])?;
/// let tracking = track(&[q], &motors[2..3], &settings)?;
/// let report = &tracking.joints[0].report;
/// assert!(report.limit.is_none());
/// assert!(report.max_error <= 0.5 * report.resolution * (1.0 + 1e-9));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn joint_limits(
    motors: &[StepperMotor],
    settings: &TrackingSettings,
) -> Result<Vec<Limits>, TrackingError> {
    if motors.is_empty() {
        return Err(TrackingError::NoJoints);
    }
    let period = step_period(motors, settings)?;
    pulses_per_step_time(motors, period)?;
    Ok(motors.iter().map(|m| m.joint_limits_at(period)).collect())
}

/// The step period of `settings`, or by default the slowest motor's shortest step.
fn step_period(motors: &[StepperMotor], settings: &TrackingSettings) -> Result<f64, TrackingError> {
    match settings.step_period {
        Some(p) => positive("step period (s)", p),
        None => positive(
            "default step period (s)",
            motors
                .iter()
                .map(|m| 1.0 / m.max_step_rate())
                .fold(0.0, f64::max),
        ),
    }
}

/// Each motor's pulses per step time of `period` s: at least one, or the error naming the
/// first motor that has none.
fn pulses_per_step_time(motors: &[StepperMotor], period: f64) -> Result<Vec<u32>, TrackingError> {
    motors
        .iter()
        .enumerate()
        .map(|(joint, motor)| match motor.pulses_per_step_time(period) {
            0 => Err(TrackingError::StepPeriodTooShort {
                period,
                minimum: 1.0 / motor.max_pulse_rate(),
                joint,
            }),
            room => Ok(room),
        })
        .collect()
}

/// The step times over [`start`, `end`] plus the settle time, and each motor's pulses per
/// step time.
fn grid_for(
    motors: &[StepperMotor],
    settings: &TrackingSettings,
    start: f64,
    end: f64,
) -> Result<(Grid, Vec<u32>), TrackingError> {
    let period = step_period(motors, settings)?;
    let settle = non_negative("settle time (s)", settings.settle_time)?;
    if let Some(look_ahead) = settings.look_ahead {
        non_negative("look-ahead (s)", look_ahead)?;
    }
    let max_pulses = pulses_per_step_time(motors, period)?;
    let span = end + settle - start;
    if span.is_nan() || span <= 0.0 {
        return Err(TrackingError::EmptySpan { span });
    }
    // Intervals, at least one; the 1e-9 keeps a span that is a whole number of periods from
    // gaining one.
    let intervals = (span / period - 1e-9).ceil().max(1.0);
    let step_times = (intervals + 1.0) * motors.len() as f64;
    if step_times > MAX_STEP_TIMES as f64 {
        return Err(TrackingError::TooManySteps {
            span,
            period,
            joints: motors.len(),
            step_times,
            limit: MAX_STEP_TIMES,
        });
    }
    let latest = start.abs().max((start + intervals * period).abs());
    if latest * f64::EPSILON > 1e-6 * period {
        return Err(TrackingError::ImpreciseTimes {
            time: latest,
            period,
        });
    }
    let grid = Grid {
        start,
        period,
        count: intervals as usize + 1,
    };
    Ok((grid, max_pulses))
}

/// Tracks one joint (`joint` its index, for errors) over the whole grid: joint by joint, the
/// tracker's state stays in registers. The profile is sampled a block of step times at a time,
/// straight into the recorded positions (or into a stack buffer when they are not kept); the
/// shaft's angles of a block go to a stack buffer, from which the errors are tallied and the
/// commanded positions copied once the block is stepped.
fn track_joint<P: Profile>(
    joint: usize,
    profile: &P,
    motor: &StepperMotor,
    max_pulses: u32,
    grid: &Grid,
    settings: &TrackingSettings,
) -> Result<JointTrack, TrackingError> {
    let mut times = [0.0; BLOCK];
    let mut buffer = [0.0; BLOCK];
    let mut angles = [0.0; BLOCK];
    let initial_rate = match settings.start {
        MotorStart::AtRest => 0.0,
        MotorStart::Moving => {
            let velocity = profile.velocity(grid.start);
            if !velocity.is_finite() {
                return Err(TrackingError::NonFiniteProfile {
                    joint,
                    time: grid.start,
                    value: velocity,
                });
            }
            velocity / motor.resolution()
        }
    };
    let mut tracker = JointTracker::new(
        motor,
        max_pulses,
        initial_rate,
        grid.index_at_or_after(profile.end_time()),
        grid,
    );
    let mut ahead = LookAhead::new(profile, motor, grid, settings.look_ahead);
    let farthest = EXACT_STEPS * motor.resolution();
    let record = settings.record_positions;
    let mut desired = if record {
        vec![0.0; grid.count]
    } else {
        Vec::new()
    };
    let mut commanded = Vec::with_capacity(if record { grid.count } else { 0 });
    let mut block_start = 0;
    while block_start < grid.count {
        let len = BLOCK.min(grid.count - block_start);
        let times = &mut times[..len];
        for (i, t) in times.iter_mut().enumerate() {
            *t = step_time(grid.start, grid.period, block_start + i);
        }
        let positions = if record {
            &mut desired[block_start..block_start + len]
        } else {
            &mut buffer[..len]
        };
        profile.sample_positions(times, positions);
        check_samples(joint, motor, times, positions, farthest)?;
        let angles = &mut angles[..len];
        tracker.block(block_start, times, positions, angles, &mut ahead);
        if record {
            commanded.extend_from_slice(angles);
        }
        block_start += len;
    }
    Ok(tracker.finish(grid, desired, commanded))
}

/// Checks a block of the profile's samples: finite and within 2⁵³ steps (`farthest` rad).
/// One branch-free pass; the error names the first bad sample.
fn check_samples(
    joint: usize,
    motor: &StepperMotor,
    times: &[f64],
    positions: &[f64],
    farthest: f64,
) -> Result<(), TrackingError> {
    // False for a NaN, and for an infinity (farthest is finite).
    let within = |p: &f64| p.abs() <= farthest;
    if positions.iter().fold(true, |all, p| all & within(p)) {
        return Ok(());
    }
    let i = positions.iter().position(|p| !within(p)).unwrap_or(0);
    let (time, position) = (times[i], positions[i]);
    Err(if position.is_finite() {
        TrackingError::OutOfRange {
            joint,
            time,
            position,
            steps: position / motor.resolution(),
        }
    } else {
        TrackingError::NonFiniteProfile {
            joint,
            time,
            value: position,
        }
    })
}

/// The most step times by which the look-ahead's reading may lie past the end of the motor's
/// braking, so that one evaluation of the profile serves at least half as many step times.
/// Less where the motor brakes hard (see [`LookAhead::new`]) or the cap is short (an eighth
/// of it).
const LOOK_AHEAD_SLACK: f64 = 128.0;

/// One joint's look-ahead: reads the profile at one step time ahead and keeps that reading
/// while it still lies past the end of the motor's braking, never past the last step time
/// (what the profile does after the tracked span is none of the tracking's business). A
/// reading that is not finite, or beyond 2⁵³ steps, turns the look-ahead off until the next
/// reading: the profile's own sampling reports such values when the step times reach them.
///
/// A reading `slack` step times past the braking end stays past it for at least slack / 2
/// step times: from one step time to the next the braking end moves on by at most two step
/// times (one for the step time, at most one for the braking, as the speed changes by at most
/// a·Δt). So the test at each step time is one integer comparison.
struct LookAhead<'a, P> {
    profile: &'a P,
    start: f64,
    period: f64,
    per_radian: f64,
    /// 1 / (a·Δt): step times of braking per step/s of speed.
    per_change: f64,
    /// Whether to look ahead at all.
    on: bool,
    /// The longest look-ahead, step times (infinite: no cap).
    cap: f64,
    slack: f64,
    /// The last step time: the look-ahead reads no further.
    last: usize,
    /// The step time read last.
    index: usize,
    /// The last `next` for which that reading still serves.
    valid_until: usize,
    /// The profile there, steps (NaN if unusable, or without look-ahead).
    position: f64,
}

impl<'a, P: Profile> LookAhead<'a, P> {
    /// The look-ahead of `profile` driven by `motor` on `grid`, capped at `look_ahead` s.
    ///
    /// The slack s (how far past the braking end the reading may lie) is also at most
    /// 1/(Δt·√a) − 5 step times. A motor that follows its profile reads it at most s + 5 step
    /// times after the end of the profile's own braking (two for rounding, three for the
    /// motor's speed, within 2.5·a·Δt of the profile's), where the profile's braking-and-return
    /// curve lies within a·((s + 5)·Δt)²/2 ≤ ½ step of its stopping point: that, and the
    /// ground of one step time, is the blind spot of the test of a profile that cannot stop in
    /// time (`profile_can_reach` in [`crate::step`]).
    fn new(profile: &'a P, motor: &StepperMotor, grid: &Grid, look_ahead: Option<f64>) -> Self {
        let acceleration = motor.max_step_acceleration();
        let braking = (1.0 / (grid.period * acceleration.sqrt())).floor() - 5.0;
        let (cap, slack) = match look_ahead {
            // Past every braking time: the rate never exceeds the top rate.
            None => (f64::INFINITY, braking.clamp(1.0, LOOK_AHEAD_SLACK)),
            Some(h) => {
                // Whole step times; h was checked finite and >= 0.
                let cap = (h / grid.period).floor();
                let slack = braking.min((cap / 8.0).floor());
                (cap, slack.clamp(1.0, LOOK_AHEAD_SLACK))
            }
        };
        Self {
            profile,
            start: grid.start,
            period: grid.period,
            per_radian: 1.0 / motor.resolution(),
            per_change: 1.0 / (acceleration * grid.period),
            on: cap >= 1.0,
            cap,
            slack,
            last: grid.count - 1,
            index: 0,
            valid_until: 0,
            position: f64::NAN,
        }
    }

    /// Reads the profile past the braking end from `speed` after step time `next`.
    #[cold]
    #[inline(never)]
    fn read(&mut self, next: usize, speed: f64) {
        if !self.on {
            self.index = self.last;
            self.valid_until = usize::MAX;
            return;
        }
        // The step times of braking from `speed` (one more, for their rounding), within the
        // cap; the float-to-integer casts saturate.
        let braking = (speed * self.per_change + 1.0).min(self.cap);
        let needed = next.saturating_add(braking.ceil() as usize);
        if needed >= self.last {
            self.index = self.last;
            self.valid_until = usize::MAX;
        } else {
            self.index = needed.saturating_add(self.slack as usize).min(self.last);
            self.valid_until = if self.index == self.last {
                usize::MAX
            } else {
                next + (self.index - needed) / 2
            };
        }
        let steps = self
            .profile
            .position(step_time(self.start, self.period, self.index))
            * self.per_radian;
        self.position = if steps.abs() <= EXACT_STEPS {
            steps
        } else {
            f64::NAN
        };
    }
}

impl<P: Profile> Ahead for LookAhead<'_, P> {
    #[inline]
    fn horizon(&mut self, next: usize, speed: f64) -> Horizon {
        if next > self.valid_until {
            self.read(next, speed);
        }
        Horizon {
            position: self.position,
            // At most 2⁵³ step times (MAX_STEP_TIMES), so exact; the signed cast is one
            // instruction where the unsigned one is several.
            steps: self.index.wrapping_sub(next) as i64 as f64,
            at_end: self.index == self.last,
        }
    }
}

/// The common step times.
struct Grid {
    start: f64,
    period: f64,
    count: usize,
}

impl Grid {
    /// The first step index whose time is at or after `t` (the last index if none is).
    fn index_at_or_after(&self, t: f64) -> usize {
        let k = ((t - self.start) / self.period - 1e-9).ceil().max(0.0);
        (k as usize).min(self.count - 1)
    }
}

/// The running statistics of one joint's errors and pulses.
struct Tally {
    max_error: f64,
    max_error_time: f64,
    sum_squares: f64,
    end_error: f64,
    final_error: f64,
    lagging_until: Option<f64>,
    steps: u64,
    reversals: u64,
    last_direction: Option<Direction>,
    peak_step_rate: f64,
    /// The first limit that bound, and when.
    first_limit: Option<(Limit, f64)>,
    /// The last step time at which a limit bound.
    last_limit_time: f64,
    rate_steps: usize,
    acceleration_steps: usize,
}

impl Tally {
    /// Nothing counted yet; `start` is the first step time.
    fn new(start: f64) -> Self {
        Self {
            max_error: 0.0,
            max_error_time: start,
            sum_squares: 0.0,
            end_error: 0.0,
            final_error: 0.0,
            lagging_until: None,
            steps: 0,
            reversals: 0,
            last_direction: None,
            peak_step_rate: 0.0,
            first_limit: None,
            last_limit_time: start,
            rate_steps: 0,
            acceleration_steps: 0,
        }
    }

    /// Counts the errors `positions` − `angles` of a block of step times at `times`, the
    /// first of them step time `first`; `end_index` is the profile's end, `half_step`
    /// (rad) half a step with room for rounding. In step-time order, so the sum of squares
    /// is the same as counted one by one.
    fn errors(
        &mut self,
        first: usize,
        times: &[f64],
        positions: &[f64],
        angles: &[f64],
        end_index: usize,
        half_step: f64,
    ) {
        let (mut max, mut max_at) = (self.max_error, usize::MAX);
        let mut lagging = usize::MAX;
        let mut sum = self.sum_squares;
        for (i, (&position, &angle)) in positions.iter().zip(angles).enumerate() {
            let error = position - angle;
            let size = error.abs();
            if size > max {
                max = size;
                max_at = i;
            }
            if size > half_step + 4.0 * f64::EPSILON * position.abs() {
                lagging = i;
            }
            sum += error * error;
        }
        self.sum_squares = sum;
        if max_at != usize::MAX {
            self.max_error = max;
            self.max_error_time = times[max_at];
        }
        if lagging != usize::MAX {
            self.lagging_until = Some(times[lagging]);
        }
        if let Some(last) = positions.len().checked_sub(1) {
            self.final_error = positions[last] - angles[last];
        }
        if let Some(i) = end_index
            .checked_sub(first)
            .filter(|&i| i < positions.len())
        {
            self.end_error = positions[i] - angles[i];
        }
    }

    /// Counts a pulse train.
    #[inline]
    fn pulses(&mut self, direction: Direction, count: u32) {
        self.steps += u64::from(count);
        if self.last_direction.is_some_and(|d| d != direction) {
            self.reversals += 1;
        }
        self.last_direction = Some(direction);
    }

    /// Counts a limit that bound at step time `time`.
    #[inline]
    fn limit(&mut self, time: f64, limit: Limit) {
        if self.first_limit.is_none() {
            self.first_limit = Some((limit, time));
        }
        self.last_limit_time = time;
        match limit {
            Limit::Rate => self.rate_steps += 1,
            Limit::Acceleration => self.acceleration_steps += 1,
        }
    }

    /// Where the limits bound, if they did.
    fn limit_report(&self) -> Option<LimitReport> {
        self.first_limit.map(|(first, first_time)| LimitReport {
            first,
            first_time,
            last_time: self.last_limit_time,
            rate_steps: self.rate_steps,
            acceleration_steps: self.acceleration_steps,
        })
    }
}

/// One joint's tracking state: its motor's step generator, the shaft and what is counted.
struct JointTracker {
    resolution: f64,
    per_radian: f64,
    /// Half a step, rad, with room for rounding.
    half_step: f64,
    max_pulses: u32,
    end_index: usize,
    ramp: Ramp,
    /// The top step rate at this period, steps/s.
    step_rate_limit: f64,
    shaft: i64,
    /// The profile at the last step time, steps.
    previous: f64,
    /// The last step time stepped, s.
    last_time: f64,
    pulses: Vec<Pulse>,
    tally: Tally,
}

impl JointTracker {
    /// `initial_rate` in steps/s (clamped to the top rate).
    fn new(
        motor: &StepperMotor,
        max_pulses: u32,
        initial_rate: f64,
        end_index: usize,
        grid: &Grid,
    ) -> Self {
        let resolution = motor.resolution();
        let max_rate = motor.max_step_rate_at(grid.period);
        let mut ramp = Ramp::at_rest(0.0, max_rate, motor.max_step_acceleration(), grid.period);
        ramp.rate = initial_rate.clamp(-max_rate, max_rate);
        Self {
            resolution,
            per_radian: 1.0 / resolution,
            half_step: 0.5 * resolution * (1.0 + 1e-9),
            max_pulses,
            end_index,
            ramp,
            step_rate_limit: max_rate,
            shaft: 0,
            previous: 0.0,
            last_time: grid.start,
            pulses: Vec::new(),
            tally: Tally::new(grid.start),
        }
    }

    /// The step times `first`, `first` + 1, … at `times`, where the profile is at
    /// `positions` rad (finite): moves the shaft, writes its angles (rad) to `angles` and
    /// counts them. The state lives in locals over the block (the loop's registers).
    fn block(
        &mut self,
        first: usize,
        times: &[f64],
        positions: &[f64],
        angles: &mut [f64],
        ahead: &mut impl Ahead,
    ) {
        let (per_radian, resolution, max_pulses) =
            (self.per_radian, self.resolution, self.max_pulses);
        let mut ramp = self.ramp;
        let (mut shaft, mut previous) = (self.shaft, self.previous);
        let mut peak = self.tally.peak_step_rate;
        // The step time before the one stepped: when its pulses are issued.
        let mut before = self.last_time;
        let len = times.len().min(positions.len()).min(angles.len());
        let (times, positions, angles) = (&times[..len], &positions[..len], &mut angles[..len]);
        let mut from = 0;
        if first == 0 && len > 0 {
            // At rest on the nearest step.
            let target = positions[0] * per_radian;
            ramp.position = target;
            shaft = target.round() as i64;
            previous = target;
            angles[0] = shaft as f64 * resolution;
            before = times[0];
            from = 1;
        }
        // Indices below the common length: no bounds checks, and no iterator state.
        for i in from..len {
            let target = positions[i] * per_radian;
            if let Some(limit) = ramp.advance(previous, target, first + i, ahead) {
                self.tally.limit(before, limit);
            }
            let next = choose_step(shaft, ramp.position, max_pulses);
            if next != shaft {
                self.pulse(before, shaft, next);
                shaft = next;
            }
            let rate = ramp.rate.abs();
            if rate > peak {
                peak = rate;
            }
            previous = target;
            angles[i] = shaft as f64 * resolution;
            before = times[i];
        }
        self.ramp = ramp;
        (self.shaft, self.previous) = (shaft, previous);
        self.tally.peak_step_rate = peak;
        self.last_time = before;
        self.tally.errors(
            first,
            times,
            positions,
            angles,
            self.end_index,
            self.half_step,
        );
    }

    /// The pulses at step time `time` that move the shaft from `shaft` to `next` steps.
    #[cold]
    #[inline(never)]
    fn pulse(&mut self, time: f64, shaft: i64, next: i64) {
        let direction = if next > shaft {
            Direction::Forward
        } else {
            Direction::Reverse
        };
        let count = next.abs_diff(shaft) as u32;
        self.pulses.push(Pulse {
            time,
            direction,
            count,
        });
        self.tally.pulses(direction, count);
    }

    /// The result over the grid, with the recorded positions (empty if none were).
    fn finish(self, grid: &Grid, desired: Vec<f64>, commanded: Vec<f64>) -> JointTrack {
        let tally = self.tally;
        JointTrack {
            pulses: self.pulses,
            desired,
            commanded,
            report: JointReport {
                resolution: self.resolution,
                max_error: tally.max_error,
                max_error_time: tally.max_error_time,
                rms_error: (tally.sum_squares / grid.count as f64).sqrt(),
                end_error: tally.end_error,
                final_error: tally.final_error,
                lagging_until: tally.lagging_until,
                steps: tally.steps,
                reversals: tally.reversals,
                peak_step_rate: tally.peak_step_rate,
                step_rate_limit: self.step_rate_limit,
                limit: tally.limit_report(),
            },
        }
    }
}
