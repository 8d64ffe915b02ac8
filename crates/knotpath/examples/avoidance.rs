//! The obstacle-avoidance stage: the SIR-1 paper's Examples 1 and 2 around the sphere that
//! encloses the cube, the straight joint path against the planned one.
//!
//! `cargo run --release -p knotpath --example avoidance`

use knotpath::avoidance::{Settings, paper, plan_points};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (arm, obstacle) = (paper::arm(), paper::obstacle()?);
    for (name, example) in [
        ("Example 1", paper::EXAMPLE_1),
        ("Example 2", paper::EXAMPLE_2),
    ] {
        let (p0, pf) = paper::end_points(example);
        let plan = plan_points(&arm, &obstacle, &p0, &pf, &Settings::default())?;
        println!(
            "{name}: mode {:?}, {} via points",
            plan.mode,
            plan.via_points.len()
        );
        println!("  straight path: {}", plan.straight);
        println!("  planned path:  {}", plan.verification);
    }
    Ok(())
}
