//! The Table IV motor behind each PUMA 560 gear, as joint limits for a time-scaling stage:
//! the velocity and acceleration bounds under which the tracker follows a trajectory within
//! half a step at every step time (`joint_limits`, at the default step period).
//!
//! `cargo run -p knotpath-tracking --example joint_limits`

use knotpath_tracking::{TrackingSettings, joint_limits, table_iv};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let motors = table_iv::thesis_motors();
    let limits = joint_limits(&motors, &TrackingSettings::default())?;
    println!(
        "| joint | gear | step (rad) | velocity limit (rad/s) | acceleration limit (rad/s²) |"
    );
    println!("|---|---|---|---|---|");
    for (j, (motor, limit)) in motors.iter().zip(&limits).enumerate() {
        println!(
            "| {} | {} | {:.4e} | {:.4} | {:.4} |",
            j + 1,
            motor.gear_ratio(),
            motor.resolution(),
            limit.velocity,
            limit.acceleration
        );
    }
    Ok(())
}
