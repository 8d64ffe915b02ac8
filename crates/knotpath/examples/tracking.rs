//! The tracking stage: the slides' Example 363 joint path (Procedure 1 splines through its
//! knots) followed by two Table IV stepper motors, first driving the joints directly, then
//! behind the PUMA 560's gears, where their acceleration no longer suffices.
//!
//! `cargo run --release -p knotpath --example tracking`

use knotpath::kinematics::Elbow;
use knotpath::pipeline::Pipeline;
use knotpath::slides::{self, EXAMPLE_363_TOLERANCES};
use knotpath::tracking::table_iv::thesis_motors;
use knotpath::tracking::{StepperMotor, TrackingSettings, track};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (arm, path) = slides::example_363()?;
    let plan = Pipeline::new(&arm, Elbow::Down, &path, EXAMPLE_363_TOLERANCES)
        .settings(slides::example_363_settings())
        .plan()?;
    let geared: Vec<StepperMotor> = thesis_motors()[..2].to_vec();
    let direct = geared
        .iter()
        .map(|m| m.with_gear_ratio(1.0))
        .collect::<Result<Vec<_>, _>>()?;
    for (name, motors) in [
        ("direct drive", &direct),
        ("behind the PUMA gears", &geared),
    ] {
        let tracking = track(plan.splines.joints(), motors, &TrackingSettings::default())?;
        println!(
            "{name}: {} step times of {:.0} us",
            tracking.step_times,
            tracking.step_period * 1e6
        );
        for (j, joint) in tracking.joints.iter().enumerate() {
            println!("  joint {}: {}", j + 1, joint.report);
        }
    }
    Ok(())
}
