//! The thesis's stepper motor (its Table IV, section 4.3.3) and the PUMA 560's gears: the one
//! place these figures live.
//!
//! | Table IV | value |
//! |---|---|
//! | steps per revolution | 400 |
//! | speed | 50 rev/s |
//! | acceleration range | 0 to 999 deg/s² |
//! | maximum pulse rate | 20 kHz |
//!
//! The speed and the pulse rate agree: 50 rev/s · 400 steps = 20 000 steps/s. The table gives
//! an acceleration *range* (a setting of the driver); the default motor takes its top, 999
//! deg/s², at the motor shaft.
//!
//! The thesis names no gear. A stepper on the joint itself would move the PUMA's joints 0.9°
//! per step (6 mm at the 0.4 m reach of the thesis's path, against a 10 µm path tolerance), so
//! the default keeps the PUMA 560's own transmission: the gear ratios of Armstrong, Khatib and
//! Burdick (1986), as the Robotics Toolbox carries them (their signs, which give the motor's
//! sense of rotation, dropped). Behind them a step moves joint 1 by 0.0144° (0.25 mrad).
//!
//! ```
//! use knotpath_tracking::table_iv;
//! let motor = table_iv::motor();
//! assert_eq!(motor.steps_per_revolution(), table_iv::STEPS_PER_REVOLUTION);
//! assert_eq!(table_iv::thesis_motors()[0].gear_ratio(), table_iv::PUMA560_GEAR_RATIOS[0]);
//! ```

use std::f64::consts::TAU;

use crate::motor::{MotorParameters, StepperMotor};

/// Table IV: steps per motor revolution.
pub const STEPS_PER_REVOLUTION: u32 = 400;

/// Table IV: motor speed, rev/s.
pub const SPEED_REV_PER_S: f64 = 50.0;

/// Table IV: the top of the acceleration range, deg/s² at the motor shaft.
pub const ACCELERATION_DEG_PER_S2: f64 = 999.0;

/// Table IV: maximum pulse rate, Hz.
pub const MAX_PULSE_RATE_HZ: f64 = 20_000.0;

/// The PUMA 560's gear ratios, motor turns per joint turn, joints 1 to 6 (Armstrong, Khatib
/// and Burdick 1986).
pub const PUMA560_GEAR_RATIOS: [f64; 6] = [62.6111, 107.815, 53.7063, 76.0364, 71.923, 76.686];

/// The motor of Table IV, driving its joint directly (gear ratio 1), in SI units at the
/// shaft: 400 steps per revolution, 50 rev/s, 999 deg/s² (the top of its acceleration range),
/// 20 kHz.
#[must_use]
pub fn motor() -> StepperMotor {
    // Positive constants whose resolution, rates and accelerations are normal numbers, so
    // they need no check.
    StepperMotor::trusted(MotorParameters {
        steps_per_revolution: STEPS_PER_REVOLUTION,
        max_speed: SPEED_REV_PER_S * TAU,
        max_acceleration: ACCELERATION_DEG_PER_S2.to_radians(),
        max_pulse_rate: MAX_PULSE_RATE_HZ,
        gear_ratio: 1.0,
    })
}

/// The six motors of the thesis's simulation: the Table IV [`motor`] behind each of the PUMA
/// 560's gears ([`PUMA560_GEAR_RATIOS`]).
#[must_use]
pub fn thesis_motors() -> [StepperMotor; 6] {
    // The ratios are positive constants, so they need no check.
    PUMA560_GEAR_RATIOS.map(|gear_ratio| motor().geared(gear_ratio))
}
