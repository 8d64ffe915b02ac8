//! The thesis's own joint trajectory: the cycloid's knots (knotpath-cartesian), a Procedure 1
//! spline per joint at rest at both ends (knotpath-splines), tracked by the Table IV motor
//! (a) behind the PUMA 560's gears, the crate's default, and (b) driving each joint directly,
//! as the thesis's text can also be read.

mod common;

use knotpath_profiles::Profile;
use knotpath_splines::QuarticSpline;
use knotpath_tracking::{Direction, StepperMotor, Tracking, TrackingSettings, table_iv, track};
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

/// How far joint `j`'s shaft passes its spline's final position after the spline stops, in
/// steps (negative: it stays short), and whether every pulse after the stop goes one way, the
/// way to that position (no reversal once the spline is still).
fn beyond_the_rest(splines: &[QuarticSpline], tracking: &Tracking, j: usize) -> (f64, bool) {
    let (spline, joint) = (&splines[j], &tracking.joints[j]);
    let r = joint.report.resolution;
    let end = spline.end_time();
    let rest = spline.position(end);
    let k_end = (0..tracking.step_times)
        .find(|&k| tracking.time(k) >= end - 1e-9)
        .expect("the step times reach the end");
    // The side the shaft is on when the spline stops (on the nearest step: either side).
    let gap = rest - joint.commanded[k_end];
    let approach = if gap.abs() <= 0.5 * r * (1.0 + 1e-9) {
        0.0
    } else {
        gap.signum()
    };
    let beyond = joint.commanded[k_end..]
        .iter()
        .map(|&c| {
            if approach == 0.0 {
                (c - rest).abs() / r
            } else {
                approach * (c - rest) / r
            }
        })
        .fold(f64::NEG_INFINITY, f64::max);
    let mut after = joint.pulses.iter().filter(|p| p.time >= end - 1e-9);
    let one_way = match after.next() {
        None => true,
        Some(first) => {
            let way = if approach == 0.0 {
                first.direction
            } else if approach > 0.0 {
                Direction::Forward
            } else {
                Direction::Reverse
            };
            first.direction == way && after.all(|p| p.direction == way)
        }
    };
    (beyond, one_way)
}

/// Section 5's case with a 0.5 s settle time: without the look-ahead joint 1 (412 steps/s
/// when its spline stops) overshoots to 1.8e-2 rad at 1.33 s and comes back (one reversal).
/// With it no joint's shaft passes its spline's final position by more than a step, and none
/// reverses, during the motion or after.
#[test]
fn thesis_joints_settle_without_overshoot() {
    let splines = thesis_splines();
    let motors = table_iv::thesis_motors();
    let settling = |look_ahead| TrackingSettings {
        settle_time: 0.5,
        look_ahead,
        ..TrackingSettings::default()
    };
    let off = track(&splines, &motors, &settling(Some(0.0))).expect("tracks");
    let (before, one_way) = beyond_the_rest(&splines, &off, 0);
    let r = motors[0].resolution();
    assert!(
        before * r > 1.7e-2,
        "joint 1 without look-ahead: {}",
        before * r
    );
    assert!(!one_way);
    assert_eq!(off.joints[0].report.reversals, 1);
    let tracking = track(&splines, &motors, &settling(None)).expect("tracks");
    assert_eq!(tracking.step_times, 29_801);
    let mut summary = String::new();
    for j in 0..6 {
        let (beyond, one_way) = beyond_the_rest(&splines, &tracking, j);
        let (was, _) = beyond_the_rest(&splines, &off, j);
        let report = &tracking.joints[j].report;
        assert!(beyond <= 1.0, "joint {}: {beyond} steps beyond", j + 1);
        assert!(
            one_way,
            "joint {}: a reversal after the spline stops",
            j + 1
        );
        assert_eq!(report.reversals, 0, "joint {}: {report}", j + 1);
        let _ = writeln!(
            summary,
            "joint {}: beyond the rest {beyond:.2} steps (without look-ahead {was:.2}); final error {:.3e} rad",
            j + 1,
            report.final_error
        );
    }
    insta::assert_snapshot!(format!("{summary}{}", table(&splines, &motors, &tracking)));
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
