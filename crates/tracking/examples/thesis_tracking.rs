//! The thesis's case end to end: the cycloid's knots (knotpath-cartesian), a Procedure 1
//! spline per joint (knotpath-splines), tracked by the Table IV motor behind each PUMA 560
//! gear. Prints each motor's joint-side limits, each joint's report, and the peak joint speed
//! and acceleration of the splines against those limits: without a settle time, with 0.5 s
//! of it, and with 0.5 s and the look-ahead off (the overshoot it prevents).
//!
//! `cargo run --release -p knotpath-tracking --example thesis_tracking`

#[path = "../tests/common/mod.rs"]
mod common;

use knotpath_profiles::Profile;
use knotpath_tracking::{TrackingSettings, table_iv, track};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (plan, splines) = common::thesis_trajectory();
    let motors = table_iv::thesis_motors();
    for (settle, look_ahead) in [(0.0, None), (0.5, None), (0.5, Some(0.0))] {
        let settings = TrackingSettings {
            settle_time: settle,
            look_ahead,
            ..TrackingSettings::default()
        };
        let tracking = track(&splines, &motors, &settings)?;
        println!(
            "{} knots; {} step times of {:.1} µs from {} s; settle time {settle} s; look-ahead {}",
            plan.knots.len(),
            tracking.step_times,
            tracking.step_period * 1e6,
            tracking.start_time,
            if look_ahead == Some(0.0) { "off" } else { "on" }
        );
        for (j, ((joint, motor), spline)) in tracking
            .joints
            .iter()
            .zip(&motors)
            .zip(&splines)
            .enumerate()
        {
            let (mut v, mut a, mut at) = (0.0_f64, 0.0_f64, 0.0);
            for k in 0..=9900 {
                let t = 0.01 + 1e-4 * f64::from(k);
                let s = spline.state(t);
                v = v.max(s.velocity.abs());
                if s.acceleration.abs() > a {
                    a = s.acceleration.abs();
                    at = t;
                }
            }
            println!(
                "joint {}: gear {:.4}; spline peak |q'| {v:.4e} rad/s (motor {:.4e}), |q''| {a:.4e} rad/s² at {at:.4} s (motor {:.4e})",
                j + 1,
                motor.gear_ratio(),
                motor.joint_max_speed(),
                motor.joint_max_acceleration()
            );
            println!("  {}", joint.report);
            println!(
                "  end error {:.4e} rad, final {:.4e} rad, lagging until {:?}",
                joint.report.end_error, joint.report.final_error, joint.report.lagging_until
            );
        }
    }
    Ok(())
}
