//! The Cartesian stage: the slides' Example 363 (a 2R tip along a line) approximated by knot
//! points within 0.5 mm, and the knot table with the stage's report.
//!
//! `cargo run -p knotpath --example knots`

use knotpath::cartesian::approximate;
use knotpath::kinematics::Elbow;
use knotpath::slides::{self, EXAMPLE_363_TOLERANCES};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (arm, path) = slides::example_363()?;
    let plan = approximate(
        &arm,
        Elbow::Down,
        &path,
        &EXAMPLE_363_TOLERANCES,
        &slides::example_363_settings(),
    )?;
    println!(
        "Example 363: {} knots within {} m",
        plan.knots.len(),
        EXAMPLE_363_TOLERANCES.position
    );
    println!("     t (s)      X (m)      Y (m)   θ1 (rad)   θ2 (rad)");
    for k in &plan.knots {
        let p = k.pose.translation.vector;
        println!(
            "{:10.5} {:10.6} {:10.6} {:10.6} {:10.6}",
            k.time, p.x, p.y, k.joints[0], k.joints[1]
        );
    }
    let r = &plan.report;
    println!(
        "midpoint deviation {:.3e} m; dense deviation {:.3e} m at {:.4} s over {} samples",
        r.midpoint.position, r.dense.position, r.dense.position_time, r.dense.samples
    );
    Ok(())
}
