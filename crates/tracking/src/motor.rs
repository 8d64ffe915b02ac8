//! [`StepperMotor`]: the motor that drives one joint, through its gear.

use std::f64::consts::TAU;

use knotpath_profiles::Limits;

use crate::error::{TrackingError, positive};

/// A motor's data-sheet figures as plain data, unchecked: what [`StepperMotor::new`] takes,
/// in SI units at the motor shaft. The serde form of a [`StepperMotor`] (with the `serde`
/// feature), in the job file's spelling; `gear_ratio` may be left out (1, a direct drive).
///
/// ```
/// use knotpath_tracking::{MotorParameters, StepperMotor};
/// let parameters = MotorParameters {
///     steps_per_revolution: 200,
///     max_speed: 100.0,
///     max_acceleration: 50.0,
///     max_pulse_rate: 10_000.0,
///     gear_ratio: 1.0,
/// };
/// let motor = StepperMotor::try_from(parameters)?;
/// assert_eq!(motor.parameters(), parameters);
/// assert!(StepperMotor::try_from(MotorParameters { gear_ratio: 0.0, ..parameters }).is_err());
/// # Ok::<(), knotpath_tracking::TrackingError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct MotorParameters {
    /// Full steps (or microsteps) per motor turn.
    pub steps_per_revolution: u32,
    /// Top shaft speed, rad/s.
    pub max_speed: f64,
    /// The largest change of shaft speed, rad/s².
    pub max_acceleration: f64,
    /// The fastest pulse train the driver accepts, Hz.
    pub max_pulse_rate: f64,
    /// Motor turns per joint turn (1 for a direct drive, the serde default).
    #[cfg_attr(feature = "serde", serde(default = "direct_drive"))]
    pub gear_ratio: f64,
}

/// The gear ratio of a direct drive: the serde default of [`MotorParameters::gear_ratio`].
#[cfg(feature = "serde")]
fn direct_drive() -> f64 {
    1.0
}

impl TryFrom<MotorParameters> for StepperMotor {
    type Error = TrackingError;

    /// [`StepperMotor::from_parameters`].
    fn try_from(parameters: MotorParameters) -> Result<Self, TrackingError> {
        Self::from_parameters(parameters)
    }
}

impl From<StepperMotor> for MotorParameters {
    /// [`StepperMotor::parameters`].
    fn from(motor: StepperMotor) -> Self {
        motor.parameters()
    }
}

/// A stepper motor and the gear between it and its joint.
///
/// Everything is stored in SI units at the **motor shaft**: the motor turns `gear_ratio` times
/// for one turn of the joint, so one step moves the joint by
/// 2π / (`steps_per_revolution` · `gear_ratio`) rad (the [`resolution`](Self::resolution)).
/// The limits act on the step generator: it never issues pulses faster than
/// [`max_step_rate`](Self::max_step_rate) (the lower of the pulse-rate limit and the top speed)
/// and never changes its rate faster than [`max_step_acceleration`](Self::max_step_acceleration).
///
/// With the `serde` feature a motor is read and written as its [`MotorParameters`], and a
/// motor read is checked by [`StepperMotor::new`] like any other.
///
/// ```
/// use knotpath_tracking::table_iv;
/// // Table IV of the thesis, behind the PUMA 560's joint-1 gear (62.6:1).
/// let motor = table_iv::motor().with_gear_ratio(62.6111)?;
/// assert_eq!(motor.max_step_rate(), 20_000.0); // 50 rev/s · 400 steps = 20 kHz
/// assert!((motor.resolution() - 2.509e-4).abs() < 1e-7); // rad of joint per step
/// # Ok::<(), knotpath_tracking::TrackingError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "MotorParameters", into = "MotorParameters")
)]
pub struct StepperMotor {
    steps_per_revolution: u32,
    max_speed: f64,
    max_acceleration: f64,
    max_pulse_rate: f64,
    gear_ratio: f64,
}

impl StepperMotor {
    /// A motor from its data sheet, in SI units at the motor shaft.
    ///
    /// - `steps_per_revolution`: full steps (or microsteps) per motor turn;
    /// - `max_speed`: top shaft speed, rad/s;
    /// - `max_acceleration`: the largest change of shaft speed, rad/s²;
    /// - `max_pulse_rate`: the fastest pulse train the driver accepts, Hz;
    /// - `gear_ratio`: motor turns per joint turn (1 for a direct drive).
    ///
    /// # Errors
    /// [`TrackingError::NotPositive`] for zero steps or a zero or negative rate, speed,
    /// acceleration or gear ratio; [`TrackingError::NonFinite`] for NaN or infinite values.
    pub fn new(
        steps_per_revolution: u32,
        max_speed: f64,
        max_acceleration: f64,
        max_pulse_rate: f64,
        gear_ratio: f64,
    ) -> Result<Self, TrackingError> {
        if steps_per_revolution == 0 {
            return Err(TrackingError::NotPositive {
                what: "steps per revolution",
                value: 0.0,
            });
        }
        Self {
            steps_per_revolution,
            max_speed: positive("maximum speed (rad/s)", max_speed)?,
            max_acceleration: positive("maximum acceleration (rad/s²)", max_acceleration)?,
            max_pulse_rate: positive("maximum pulse rate (Hz)", max_pulse_rate)?,
            gear_ratio: positive("gear ratio", gear_ratio)?,
        }
        .checked()
    }

    /// A motor from its [`MotorParameters`], checked as by [`new`](Self::new).
    ///
    /// # Errors
    /// As [`new`](Self::new).
    pub fn from_parameters(parameters: MotorParameters) -> Result<Self, TrackingError> {
        let MotorParameters {
            steps_per_revolution,
            max_speed,
            max_acceleration,
            max_pulse_rate,
            gear_ratio,
        } = parameters;
        Self::new(
            steps_per_revolution,
            max_speed,
            max_acceleration,
            max_pulse_rate,
            gear_ratio,
        )
    }

    /// A motor from parameters the caller knows to pass [`new`](Self::new)'s checks
    /// (constants of the crate's own).
    pub(crate) const fn trusted(parameters: MotorParameters) -> Self {
        Self {
            steps_per_revolution: parameters.steps_per_revolution,
            max_speed: parameters.max_speed,
            max_acceleration: parameters.max_acceleration,
            max_pulse_rate: parameters.max_pulse_rate,
            gear_ratio: parameters.gear_ratio,
        }
    }

    /// The figures it was built from.
    #[must_use]
    pub fn parameters(&self) -> MotorParameters {
        MotorParameters {
            steps_per_revolution: self.steps_per_revolution,
            max_speed: self.max_speed,
            max_acceleration: self.max_acceleration,
            max_pulse_rate: self.max_pulse_rate,
            gear_ratio: self.gear_ratio,
        }
    }

    /// The same motor behind another gear (motor turns per joint turn).
    ///
    /// # Errors
    /// [`TrackingError::NotPositive`] or [`TrackingError::NonFinite`] for a ratio that is not
    /// a positive number.
    pub fn with_gear_ratio(self, gear_ratio: f64) -> Result<Self, TrackingError> {
        Self {
            gear_ratio: positive("gear ratio", gear_ratio)?,
            ..self
        }
        .checked()
    }

    /// Refuses figures that are each positive but together leave the tracker nothing finite to
    /// work with: a resolution, steps per radian, step rate or step acceleration that is zero
    /// (underflow), infinite (overflow) or subnormal.
    fn checked(self) -> Result<Self, TrackingError> {
        for (what, value) in [
            ("resolution (rad per step)", self.resolution()),
            ("steps per radian", 1.0 / self.resolution()),
            ("maximum step rate (steps/s)", self.max_step_rate()),
            ("1 / maximum step rate (s)", 1.0 / self.max_step_rate()),
            (
                "maximum step acceleration (steps/s²)",
                self.max_step_acceleration(),
            ),
        ] {
            if !value.is_normal() {
                return Err(TrackingError::Degenerate { what, value });
            }
        }
        Ok(self)
    }

    /// The same motor behind a gear ratio the caller knows to be positive and finite.
    pub(crate) const fn geared(self, gear_ratio: f64) -> Self {
        Self { gear_ratio, ..self }
    }

    /// The same motor with another acceleration limit, rad/s² at the motor shaft.
    ///
    /// # Errors
    /// [`TrackingError::NotPositive`] or [`TrackingError::NonFinite`] for a limit that is not
    /// a positive number.
    pub fn with_max_acceleration(self, max_acceleration: f64) -> Result<Self, TrackingError> {
        Self {
            max_acceleration: positive("maximum acceleration (rad/s²)", max_acceleration)?,
            ..self
        }
        .checked()
    }

    /// Steps per motor revolution.
    #[must_use]
    pub fn steps_per_revolution(&self) -> u32 {
        self.steps_per_revolution
    }

    /// Top shaft speed, rad/s.
    #[must_use]
    pub fn max_speed(&self) -> f64 {
        self.max_speed
    }

    /// Largest change of shaft speed, rad/s².
    #[must_use]
    pub fn max_acceleration(&self) -> f64 {
        self.max_acceleration
    }

    /// Fastest pulse train the driver accepts, Hz.
    #[must_use]
    pub fn max_pulse_rate(&self) -> f64 {
        self.max_pulse_rate
    }

    /// Motor turns per joint turn.
    #[must_use]
    pub fn gear_ratio(&self) -> f64 {
        self.gear_ratio
    }

    /// One step at the motor shaft, rad.
    #[must_use]
    pub fn step_angle(&self) -> f64 {
        TAU / f64::from(self.steps_per_revolution)
    }

    /// One step at the joint, rad: 2π / (steps per revolution · gear ratio).
    #[must_use]
    pub fn resolution(&self) -> f64 {
        self.step_angle() / self.gear_ratio
    }

    /// The fastest step rate, steps/s: the lower of the maximum pulse rate and the top speed.
    #[must_use]
    pub fn max_step_rate(&self) -> f64 {
        self.max_pulse_rate.min(self.max_speed / self.step_angle())
    }

    /// The fastest step rate at step times `period` apart, steps/s: the lower of
    /// [`max_step_rate`](Self::max_step_rate) and the whole pulses one step time can carry
    /// (⌊maximum pulse rate · period⌋) per period. Equal to `max_step_rate` when the period is
    /// a whole number of pulse intervals (the default period is one).
    #[must_use]
    pub fn max_step_rate_at(&self, period: f64) -> f64 {
        self.max_step_rate()
            .min(f64::from(self.pulses_per_step_time(period)) / period)
    }

    /// The whole pulses one step time of `period` s can carry without passing the maximum
    /// pulse rate: ⌊rate · period⌋, with 8 ε of relative room for the rounding of a period
    /// computed as 1 / rate.
    #[must_use]
    pub fn pulses_per_step_time(&self, period: f64) -> u32 {
        let room = (self.max_pulse_rate * period * (1.0 + 8.0 * f64::EPSILON)).floor();
        if room >= f64::from(u32::MAX) {
            u32::MAX
        } else if room >= 0.0 {
            room as u32
        } else {
            0
        }
    }

    /// The largest change of step rate, steps/s².
    #[must_use]
    pub fn max_step_acceleration(&self) -> f64 {
        self.max_acceleration / self.step_angle()
    }

    /// The fastest the joint can turn, rad/s ([`max_step_rate`](Self::max_step_rate) ·
    /// [`resolution`](Self::resolution)).
    #[must_use]
    pub fn joint_max_speed(&self) -> f64 {
        self.max_step_rate() * self.resolution()
    }

    /// The largest joint acceleration, rad/s² (the shaft's limit divided by the gear ratio).
    #[must_use]
    pub fn joint_max_acceleration(&self) -> f64 {
        self.max_acceleration / self.gear_ratio
    }

    /// The joint's velocity and acceleration limits at step times `period` s apart: the
    /// top step rate at that period ([`max_step_rate_at`](Self::max_step_rate_at)) times the
    /// [`resolution`](Self::resolution), rad/s, and
    /// [`joint_max_acceleration`](Self::joint_max_acceleration), rad/s². These are the bounds
    /// of the tracker's guarantee: a profile within them, starting at its own speed, is
    /// followed within half a step at every step time, with no limit reported.
    ///
    /// Unchecked, as `max_step_rate_at`: a period shorter than one pulse interval gives a
    /// velocity limit of 0 (and [`track`](crate::track) refuses such a period).
    /// [`joint_limits`](crate::joint_limits) resolves and checks the period as `track` does,
    /// for every joint at once; see it for the margin to leave.
    ///
    /// ```
    /// use knotpath_tracking::table_iv;
    /// let limits = table_iv::thesis_motors()[0].joint_limits_at(5e-5);
    /// // 20 000 steps/s of 2π/(400 · 62.6111) rad; 999 deg/s² / 62.6111.
    /// assert!((limits.velocity - 5.0176).abs() < 1e-4);
    /// assert!((limits.acceleration - 0.27848).abs() < 1e-5);
    /// ```
    #[must_use]
    pub fn joint_limits_at(&self, period: f64) -> Limits {
        Limits {
            velocity: self.max_step_rate_at(period) * self.resolution(),
            acceleration: self.joint_max_acceleration(),
        }
    }
}
