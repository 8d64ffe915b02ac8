//! Edge cases a review found: huge positions, rounding at large offsets, mixed motors, motors
//! in motion, degenerate motor figures, very long periods, far time origins, the pulse cap's
//! rounding, and the report's first step time.

use knotpath_profiles::{Endpoint, Polynomial, Profile, State};
use knotpath_tracking::{
    MotorStart, StepperMotor, TrackingError, TrackingSettings, choose_step, table_iv, track,
};

/// A joint that holds `position` rad over [start, start + 1].
struct Hold {
    start: f64,
    position: f64,
}

impl Profile for Hold {
    fn start_time(&self) -> f64 {
        self.start
    }
    fn end_time(&self) -> f64 {
        self.start + 1.0
    }
    fn state(&self, _t: f64) -> State {
        State {
            position: self.position,
            ..State::default()
        }
    }
}

#[test]
fn positions_beyond_exact_steps_are_refused_and_the_choice_saturates() {
    let motor = table_iv::motor();
    let far = Hold {
        start: 0.0,
        position: 1.000_000_1 * 2f64.powi(63) * motor.resolution(),
    };
    let e = track(&[far], &[motor], &TrackingSettings::default()).expect_err("out of range");
    assert!(
        matches!(e, TrackingError::OutOfRange { joint: 0, .. }),
        "{e}"
    );
    assert_eq!(choose_step(i64::MAX, 1e30, 5), i64::MAX);
    assert_eq!(choose_step(i64::MIN, -1e30, 5), i64::MIN);
    assert_eq!(choose_step(0, 1e200, 5), 5);
    assert_eq!(choose_step(0, -1e150, 5), -5);
}

/// At 1e6 rad a step-time's rounding slack exceeds a·Δt; it must not add up to an unreported
/// acceleration. A move at 5× the acceleration limit is reported, and the windowed shaft rate
/// keeps the bound.
#[test]
fn rounding_slack_does_not_hide_an_acceleration_far_from_zero() {
    let motor = table_iv::thesis_motors()[0];
    let h = 5.0 * motor.joint_max_acceleration() / 6.0; // cubic: peak 6h/T² = 5 a
    let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 1e6, 1e6 + h).expect("cubic");
    let tracking = track(&[q], &[motor], &TrackingSettings::default()).expect("tracks");
    let joint = &tracking.joints[0];
    assert!(joint.report.limit.is_some(), "{}", joint.report);
    let (dt, r, window) = (tracking.step_period, motor.resolution(), 2000);
    let span = window as f64 * dt;
    let rates: Vec<f64> = joint
        .commanded
        .windows(window + 1)
        .step_by(window)
        .map(|w| (w[window] - w[0]) / r / span)
        .collect();
    let allowed = motor.max_step_acceleration() * span + 2.0 / span;
    for pair in rates.windows(2) {
        assert!((pair[1] - pair[0]).abs() <= allowed, "{pair:?} > {allowed}");
    }
}

/// Motors of different pulse rates on the default period (the slowest motor's): the faster
/// one can carry one pulse per step time only, and its report says so.
#[test]
fn a_common_period_caps_the_faster_motor_and_the_report_says_so() {
    let fast = table_iv::motor();
    let slow = StepperMotor::new(400, 50.0 * std::f64::consts::TAU, 1e4, 15_000.0, 1.0)
        .expect("a 15 kHz motor");
    let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).expect("cubic");
    let tracking = track(&[q, q], &[fast, slow], &TrackingSettings::default()).expect("tracks");
    assert!((tracking.step_period - 1.0 / 15_000.0).abs() < 1e-18);
    for joint in &tracking.joints {
        assert!((joint.report.step_rate_limit - 15_000.0).abs() < 1e-9);
        assert!(joint.report.peak_step_rate <= joint.report.step_rate_limit);
    }
    assert_eq!(fast.pulses_per_step_time(tracking.step_period), 1);
    assert!((fast.max_step_rate_at(tracking.step_period) - 15_000.0).abs() < 1e-9);
    assert_eq!(fast.max_step_rate_at(5e-5), 20_000.0);
}

/// A profile picked up in motion: at rest the motor must first accelerate (a limit at the
/// start); started at the profile's velocity it follows within half a step.
#[test]
fn a_moving_start_follows_a_profile_that_starts_moving() {
    let motor = table_iv::thesis_motors()[0];
    let q = Polynomial::cubic(0.0, 1.0, Endpoint::new(0.0, 0.5), Endpoint::new(0.5, 0.5))
        .expect("0.5 rad/s throughout");
    let at_rest = track(&[q], &[motor], &TrackingSettings::default()).expect("tracks");
    let limit = at_rest.joints[0]
        .report
        .limit
        .expect("it must accelerate first");
    assert_eq!(limit.first_time, 0.0);
    let moving = TrackingSettings {
        start: MotorStart::Moving,
        ..TrackingSettings::default()
    };
    let tracking = track(&[q], &[motor], &moving).expect("tracks");
    let report = &tracking.joints[0].report;
    assert!(report.limit.is_none(), "{report}");
    assert!(report.max_error <= 0.5 * motor.resolution() * (1.0 + 1e-9));
}

#[test]
fn degenerate_motor_figures_are_refused() {
    let e = StepperMotor::new(400, 1e-320, 1.0, 2e4, 1.0).expect_err("subnormal step rate");
    assert!(matches!(e, TrackingError::Degenerate { .. }), "{e}");
    let e = table_iv::motor()
        .with_gear_ratio(1e308)
        .expect_err("resolution underflows");
    assert!(
        matches!(
            e,
            TrackingError::Degenerate {
                what: "resolution (rad per step)",
                ..
            }
        ),
        "{e}"
    );
    let e = StepperMotor::new(u32::MAX, 1.0, 1e300, 2e4, 1.0).expect_err("infinite acceleration");
    assert!(matches!(e, TrackingError::Degenerate { .. }), "{e}");
}

/// A period longer than the whole move still takes the move's end as a second step time.
#[test]
fn a_period_longer_than_the_span_still_reaches_the_end() {
    let motor = table_iv::motor()
        .with_max_acceleration(1e12)
        .expect("acceleration");
    let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 0.5).expect("cubic");
    let settings = TrackingSettings {
        step_period: Some(2e9),
        ..TrackingSettings::default()
    };
    let tracking = track(&[q], &[motor], &settings).expect("tracks");
    assert_eq!(tracking.step_times, 2);
    let report = &tracking.joints[0].report;
    assert!(report.steps > 0, "{report}");
    assert!(report.end_error.abs() <= 0.5 * motor.resolution() * (1.0 + 1e-9));
}

#[test]
fn far_time_origins_are_refused() {
    let motor = table_iv::thesis_motors()[0];
    let q = Polynomial::rest_to_rest_cubic(1e9, 1e9 + 1.0, 0.0, 0.01).expect("cubic");
    let e = track(&[q], &[motor], &TrackingSettings::default()).expect_err("imprecise");
    assert!(matches!(e, TrackingError::ImpreciseTimes { .. }), "{e}");
    // A day from the origin is fine at 50 µs.
    let q = Polynomial::rest_to_rest_cubic(86_400.0, 86_401.0, 0.0, 0.01).expect("cubic");
    let tracking = track(&[q], &[motor], &TrackingSettings::default()).expect("tracks");
    assert!(tracking.joints[0].report.limit.is_none());
}

#[test]
fn the_pulse_cap_rounds_relative_to_the_period() {
    let motor = table_iv::motor();
    assert_eq!(motor.pulses_per_step_time((3.0 - 5e-10) / 20_000.0), 2);
    assert_eq!(motor.pulses_per_step_time(3.0 / 20_000.0), 3);
    assert_eq!(motor.pulses_per_step_time(1.0 / 20_000.0), 1);
    assert_eq!(motor.pulses_per_step_time(1e-3), 20);
    assert_eq!(motor.pulses_per_step_time(1e-5), 0);
}

#[test]
fn a_joint_that_never_errs_reports_its_first_step_time() {
    let motor = table_iv::thesis_motors()[0];
    let still = Hold {
        start: 5.0,
        position: 0.0,
    };
    let tracking = track(&[still], &[motor], &TrackingSettings::default()).expect("tracks");
    let report = &tracking.joints[0].report;
    assert_eq!(report.max_error, 0.0);
    assert_eq!(report.max_error_time, 5.0);
    assert_eq!(report.steps, 0);
}
