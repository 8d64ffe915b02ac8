//! The thesis's case (section 4.3): the PUMA 560, righty / elbow up / flip, follows the
//! cycloid of section 4.3.1. Prints the report and the knot table.
//!
//! `cargo run --release -p knotpath-cartesian --example thesis_cycloid`

use knotpath_cartesian::{
    KnotCheck, KnotSearch, Settings, THESIS_CONFIGURATION, THESIS_TOLERANCES, ThesisCycloid,
    approximate, thesis_arm,
};

fn main() -> Result<(), knotpath_cartesian::CartesianError> {
    let path = ThesisCycloid::thesis();
    for (check, search) in [
        (KnotCheck::Midpoint, KnotSearch::Bisection),
        (KnotCheck::Dense, KnotSearch::Bisection),
        (KnotCheck::Dense, KnotSearch::Scaled),
    ] {
        let settings = Settings {
            check,
            search,
            ..Settings::default()
        };
        let plan = approximate(
            &thesis_arm(),
            THESIS_CONFIGURATION,
            &path,
            &THESIS_TOLERANCES,
            &settings,
        )?;
        let r = &plan.report;
        println!("check {check:?}, search {search:?}");
        println!(
            "  segments {:?}",
            r.segments
                .iter()
                .map(|s| (s.start, s.end))
                .collect::<Vec<_>>()
        );
        println!("  N* {} theta* {:.6}", r.sides, r.target_angle);
        println!("  lines {} (capped {})", r.lines.len(), r.capped_lines());
        for l in &r.lines {
            println!(
                "    {:.6}..{:.6} angle {:.6} it {}",
                l.start, l.end, l.angle, l.iterations
            );
        }
        println!(
            "  knots: midpoint procedure {}, final {}",
            r.midpoint_knots, r.knots
        );
        println!(
            "  midpoint deviation {:.3e} m {:.3e} rad; dense {:.3e} m at t={:.5}, {:.3e} rad at t={:.5}",
            r.midpoint.position,
            r.midpoint.orientation,
            r.dense.position,
            r.dense.position_time,
            r.dense.orientation,
            r.dense.orientation_time
        );
        println!("  unmet {:?}", r.unmet);
        let q1 = plan.joint(0);
        let (lo, hi) = q1
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &q| (a.min(q), b.max(q)));
        println!("  joint 1 range {lo:.4} .. {hi:.4}");
        let n = knotpath_cartesian::uniform_intervals_for(
            &thesis_arm(),
            THESIS_CONFIGURATION,
            &path,
            r.dense.deviation(),
            settings.dense_samples,
            1000,
        )?;
        println!(
            "  uniform intervals for the same dense deviation: {n:?} (adaptive {})",
            r.knots - 1
        );
    }
    Ok(())
}
