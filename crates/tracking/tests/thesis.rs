//! The thesis's own joint trajectory: the cycloid's knots (knotpath-cartesian), a Procedure 1
//! spline per joint at rest at both ends (knotpath-splines), tracked by the Table IV motor
//! (a) behind the PUMA 560's gears, the crate's default, and (b) driving each joint directly,
//! as the thesis's text can also be read.

mod common;

use knotpath_profiles::Profile;
use knotpath_splines::QuarticSpline;
use knotpath_tracking::{StepperMotor, Tracking, TrackingSettings, table_iv, track};
use std::fmt::Write;

fn thesis_splines() -> Vec<QuarticSpline> {
    common::thesis_trajectory().1
}

/// Peak |q'| and |q''| of a spline over the step times (from the spline, not the tracker).
fn peaks(spline: &QuarticSpline, tracking: &Tracking) -> (f64, f64) {
    (0..tracking.step_times).fold((0.0, 0.0), |(v, a), k| {
        let s = spline.state(tracking.time(k));
        (v.max(s.velocity.abs()), a.max(s.acceleration.abs()))
    })
}

fn table(splines: &[QuarticSpline], motors: &[StepperMotor], tracking: &Tracking) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} step times of {:.1} us from {} s",
        tracking.step_times,
        tracking.step_period * 1e6,
        tracking.start_time
    );
    for (j, ((joint, motor), spline)) in tracking.joints.iter().zip(motors).zip(splines).enumerate()
    {
        let (v, a) = peaks(spline, tracking);
        let r = &joint.report;
        let _ = writeln!(out, "joint {}: gear {}", j + 1, motor.gear_ratio());
        let _ = writeln!(
            out,
            "  spline peaks |q'| {v:.4e} rad/s (motor {:.4e}), |q''| {a:.4e} rad/s^2 (motor {:.4e})",
            motor.joint_max_speed(),
            motor.joint_max_acceleration()
        );
        let _ = writeln!(
            out,
            "  step {:.6e} rad; max error {:.6e} rad at {:.5} s; rms {:.6e} rad",
            r.resolution, r.max_error, r.max_error_time, r.rms_error
        );
        let _ = writeln!(
            out,
            "  end error {:.6e} rad; {} steps, {} reversals, peak {:.2} steps/s; lagging until {:?}",
            r.end_error,
            r.steps,
            r.reversals,
            r.peak_step_rate,
            r.lagging_until.map(|t| format!("{t:.5}"))
        );
        let _ = match r.limit {
            None => writeln!(out, "  no limit bound"),
            Some(l) => writeln!(
                out,
                "  {:?} limit first at {:.5} s, last at {:.5} s: {} rate, {} acceleration step times",
                l.first, l.first_time, l.last_time, l.rate_steps, l.acceleration_steps
            ),
        };
    }
    out
}

/// Behind the PUMA gears the Table IV acceleration (999 deg/s² at the shaft) allows
/// 0.16 to 0.33 rad/s² at the joints, and the Procedure 1 splines ask for more on every joint,
/// so every motor lags; the pulse rate never passes 20 kHz.
#[test]
fn thesis_joints_behind_the_puma_gears() {
    let splines = thesis_splines();
    let motors = table_iv::thesis_motors();
    let tracking = track(&splines, &motors, &TrackingSettings::default()).expect("tracks");
    assert_eq!(tracking.step_times, 19_801); // 0.99 s at 50 µs
    for (joint, (track, spline)) in tracking.joints.iter().zip(&splines).enumerate() {
        let (_, a) = peaks(spline, &tracking);
        let motor = &motors[joint];
        assert!(a > motor.joint_max_acceleration());
        assert!(track.report.limit.is_some(), "joint {}", joint + 1);
        assert!(track.report.peak_step_rate <= motor.max_step_rate());
        assert!(track.pulses.iter().all(|p| p.count == 1));
    }
    insta::assert_snapshot!(table(&splines, &motors, &tracking));
}

/// Driving each joint directly (gear 1) the motor allows 17.4 rad/s², which joints 1 to 3
/// stay within: they are followed on the nearest step (0.9°) throughout.
#[test]
fn thesis_joints_on_direct_drives() {
    let splines = thesis_splines();
    let motors = [table_iv::motor(); 6];
    let tracking = track(&splines, &motors, &TrackingSettings::default()).expect("tracks");
    for joint in 0..3 {
        let track = &tracking.joints[joint];
        let half = 0.5 * track.report.resolution * (1.0 + 1e-9);
        assert!(track.report.limit.is_none(), "joint {}", joint + 1);
        for (d, c) in track.desired.iter().zip(&track.commanded) {
            assert!((d - c).abs() <= half);
        }
    }
    insta::assert_snapshot!(table(&splines, &motors, &tracking));
}
