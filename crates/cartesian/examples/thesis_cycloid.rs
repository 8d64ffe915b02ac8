//! The thesis's case (section 4.3): the PUMA 560, righty / elbow up / flip, follows the
//! cycloid of section 4.3.1. Prints joint 1's range along the path for several readings of
//! the cycloid's unit (against Figure 8), the report of the thesis's procedure and of the
//! default (dense check), and the knot table.
//!
//! `cargo run --release -p knotpath-cartesian --example thesis_cycloid`

use knotpath_cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath_cartesian::{CartesianPath, KnotCheck, Settings, ThesisCycloid, approximate};

fn main() -> Result<(), knotpath_cartesian::CartesianError> {
    let path = ThesisCycloid::thesis();
    let arm = thesis_arm();
    println!(
        "joint 1 along the path, inverse kinematics every 1 ms (Figure 8: -3.06 .. -2.92 rad)"
    );
    for scale in [1e-3, 5e-3, 1e-2, 2e-2] {
        let cycloid = ThesisCycloid::with_scale(scale, 0.01, 1.0)?;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..=990 {
            let t = 0.01 + 0.001 * f64::from(k);
            let q = knotpath_kinematics::Arm::inverse(&arm, &cycloid.pose(t), THESIS_CONFIGURATION)
                .map_err(|source| knotpath_cartesian::CartesianError::Kinematics {
                    time: t,
                    source,
                })?;
            lo = lo.min(q[0]);
            hi = hi.max(q[0]);
        }
        println!("  {:4.0} mm per unit: {lo:.4} .. {hi:.4} rad", scale * 1e3);
    }
    for check in [KnotCheck::Midpoint, KnotCheck::Dense] {
        let settings = Settings {
            check,
            ..thesis_settings()
        };
        let plan = approximate(
            &arm,
            THESIS_CONFIGURATION,
            &path,
            &THESIS_TOLERANCES,
            &settings,
        )?;
        let r = &plan.report;
        println!("{check:?} check");
        println!("  N* = {}, θ* = {:.6} rad", r.sides, r.target_angle);
        for s in &r.segments {
            println!(
                "  segment {:.6} .. {:.6} s, κ(start) = {:.1} 1/m",
                s.start, s.end, s.curvature
            );
        }
        println!(
            "  {} line segments ({} capped)",
            r.lines.len(),
            r.capped_lines()
        );
        println!(
            "  knots: {} from the midpoint procedure, {} in the end",
            r.midpoint_knots, r.knots
        );
        println!(
            "  midpoint deviation {:.3e} m, {:.3e} rad",
            r.midpoint.position, r.midpoint.orientation
        );
        println!(
            "  dense deviation    {:.3e} m at t = {:.5} s, {:.3e} rad at t = {:.5} s",
            r.dense.position, r.dense.position_time, r.dense.orientation, r.dense.orientation_time
        );
        if check == KnotCheck::Dense {
            println!("  knot table (t s; position mm; joints rad):");
            for k in &plan.knots {
                let p = k.pose.translation.vector * 1e3;
                let q: Vec<String> = k.joints.iter().map(|q| format!("{q:8.5}")).collect();
                println!(
                    "    {:.6}  ({:.4}, {:.4}, {:.4})  [{}]",
                    k.time,
                    p.x,
                    p.y,
                    p.z,
                    q.join(" ")
                );
            }
        }
    }
    Ok(())
}
