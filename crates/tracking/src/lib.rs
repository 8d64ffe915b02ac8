//! Stepper-motor tracking of joint trajectories.
//!
//! Section 4.2 of Srinivasan's thesis (after Lianos, Kiritsis and Aspragathos) drives each
//! joint of the PUMA 560 by a stepper motor that follows the joint's spline: at every step
//! time it reads the shaft, takes the spline's position at the next step time, and chooses
//! among "n pulses one way", "n pulses the other way" and "no step" the option with the least
//! squared distance. This crate implements that choice ([`choose_step`]) for every joint of a
//! trajectory at once ([`track`]), with any [`Profile`](knotpath_profiles::Profile) per joint
//! (a spline of `knotpath-splines`, a polynomial, a trapezoid, …), inside the motor's
//! pulse-rate and acceleration limits ([`StepperMotor`]). The thesis's motor (its Table IV,
//! [`table_iv::motor`]) and the PUMA 560's gears ([`table_iv::thesis_motors`]) are in
//! [`table_iv`].
//!
//! The result ([`Tracking`]) holds per joint the pulse trains (time, direction, count), the
//! desired and commanded positions at every step time, and a [`JointReport`]: maximum and RMS
//! error, steps, reversals, and whether and where a limit bound. A profile faster than the
//! motor is not an error; the report shows the lag.
//!
//! # Example
//! ```
//! use knotpath_profiles::{Polynomial, Profile};
//! use knotpath_tracking::table_iv::thesis_motors;
//! use knotpath_tracking::{TrackingSettings, track};
//! // Two PUMA joints: joint 1 turns slowly, joint 2 faster than its motor allows (Table IV
//! // motors behind the PUMA gears: joint 1 accelerates at most 0.28 rad/s², joint 2 0.16).
//! let slow = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 0.02)?; // peak 0.12 rad/s²
//! let fast = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 0.5)?;
//! let [m1, m2, ..] = thesis_motors();
//! let tracking = track(&[slow, fast], &[m1, m2], &TrackingSettings::default())?;
//! let [j1, j2] = &tracking.joints[..] else { unreachable!() };
//! assert!(j1.report.limit.is_none()); // within half a step all along
//! assert!(j1.report.max_error <= 0.5 * j1.report.resolution * (1.0 + 1e-9));
//! assert!(j2.report.limit.is_some()); // the acceleration limit bound: the motor lags
//! println!("joint 2: {}", j2.report);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Units
//! Joint angles in rad, times in s; motor figures at the motor shaft in rad/s and rad/s²
//! ([`table_iv::motor`] converts Table IV's rev/s and deg/s² once). Inside the step
//! loop positions are counted in steps.

mod error;
mod motor;
mod report;
pub mod step;
pub mod table_iv;
mod tracker;

pub use error::TrackingError;
pub use motor::{MotorParameters, StepperMotor};
pub use report::{Direction, JointReport, JointTrack, LimitReport, Pulse, Tracking};
pub use step::{Limit, choose_step};
pub use tracker::{
    MAX_STEP_TIMES, MotorStart, TrackingSettings, check_settings, joint_limits, track,
};
