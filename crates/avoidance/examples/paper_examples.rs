//! The paper's Examples 1 and 2: the straight path's clearance, the plan's via points and
//! its certified clearance, in each mode.

use knotpath_avoidance::{Mode, ModeChoice, Settings, paper, plan_points};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arm = paper::arm();
    let obstacle = paper::obstacle()?;
    for (name, example) in [
        ("Example 1", paper::EXAMPLE_1),
        ("Example 2", paper::EXAMPLE_2),
    ] {
        let (p0, pf) = paper::end_points(example);
        for mode in [
            ModeChoice::Auto,
            ModeChoice::Only(Mode::Around),
            ModeChoice::Only(Mode::Over),
        ] {
            let settings = Settings {
                mode,
                ..Settings::default()
            };
            println!("{name}, {mode:?}");
            match plan_points(&arm, &obstacle, &p0, &pf, &settings) {
                Ok(plan) => {
                    println!(
                        "  mode {:?}, configurations {:?}, refinements {}, via points {}",
                        plan.mode,
                        plan.configurations,
                        plan.refinements,
                        plan.via_points.len()
                    );
                    println!("  straight: {}", plan.straight);
                    println!("  planned:  {}", plan.verification);
                    for v in &plan.via_points {
                        println!(
                            "    t {:.4}  q {:?} {:?}",
                            v.time,
                            v.joints.map(|a| (a.to_degrees() * 1e3).round() / 1e3),
                            v.adjustment
                        );
                    }
                }
                Err(e) => println!("  error: {e}"),
            }
        }
    }
    Ok(())
}
