//! The serde forms (with the `serde` feature): a motor is read through its checked
//! constructor, in the job file's spelling with the gear ratio defaulting to 1; the settings
//! round-trip and take their defaults.
#![cfg(feature = "serde")]

use knotpath_testkit::round_trip;
use knotpath_tracking::{MotorParameters, MotorStart, StepperMotor, TrackingSettings, table_iv};

#[test]
fn motors_round_trip() {
    for motor in table_iv::thesis_motors() {
        assert_eq!(round_trip(&motor), motor);
    }
    assert_eq!(round_trip(&table_iv::motor()), table_iv::motor());
    let parameters = table_iv::thesis_motors()[2].parameters();
    assert_eq!(round_trip(&parameters), parameters);
}

#[test]
fn a_motor_is_read_in_the_job_file_spelling_and_checked() {
    let motor: StepperMotor = serde_json::from_str(
        r#"{"steps_per_revolution": 400, "max_speed": 314.0, "max_acceleration": 17.4,
            "max_pulse_rate": 20000}"#,
    )
    .expect("valid");
    assert_eq!(motor.gear_ratio(), 1.0);
    assert_eq!(
        motor,
        StepperMotor::new(400, 314.0, 17.4, 20_000.0, 1.0).expect("valid")
    );
    let geared: StepperMotor = serde_json::from_str(
        r#"{"steps_per_revolution": 400, "max_speed": 314.0, "max_acceleration": 17.4,
            "max_pulse_rate": 20000, "gear_ratio": 62.6111}"#,
    )
    .expect("valid");
    assert_eq!(geared.gear_ratio(), 62.6111);
    // The checked constructor refuses what `new` refuses, and says why.
    for (text, what) in [
        (
            r#"{"steps_per_revolution": 0, "max_speed": 1, "max_acceleration": 1, "max_pulse_rate": 1}"#,
            "steps per revolution",
        ),
        (
            r#"{"steps_per_revolution": 400, "max_speed": -1, "max_acceleration": 1, "max_pulse_rate": 1}"#,
            "maximum speed",
        ),
        (
            r#"{"steps_per_revolution": 400, "max_speed": 1, "max_acceleration": 1, "max_pulse_rate": 1, "gear_ratio": 0}"#,
            "gear ratio",
        ),
    ] {
        let e = serde_json::from_str::<StepperMotor>(text).expect_err(text);
        assert!(e.to_string().contains(what), "{e}");
    }
    // Unknown or missing fields.
    assert!(
        serde_json::from_str::<StepperMotor>(
            r#"{"steps_per_revolution": 400, "max_speed": 1, "max_acceleration": 1, "max_pulse_rate": 1, "gear": 2}"#
        )
        .is_err()
    );
    assert!(serde_json::from_str::<MotorParameters>(r#"{"steps_per_revolution": 400}"#).is_err());
}

#[test]
fn settings_round_trip_and_take_their_defaults() {
    assert_eq!(
        round_trip(&TrackingSettings::default()),
        TrackingSettings::default()
    );
    let odd = TrackingSettings {
        step_period: Some(1e-4 / 3.0),
        settle_time: 0.25,
        record_positions: false,
        start: MotorStart::Moving,
        look_ahead: Some(0.25),
    };
    assert_eq!(round_trip(&odd), odd);
    let partial: TrackingSettings =
        serde_json::from_str(r#"{"settle_time": 0.5, "start": "at-rest"}"#).expect("valid");
    assert_eq!(partial.look_ahead, None);
    assert_eq!(
        partial,
        TrackingSettings {
            settle_time: 0.5,
            ..TrackingSettings::default()
        }
    );
    assert!(serde_json::from_str::<TrackingSettings>(r#"{"period": 1e-4}"#).is_err());
}
