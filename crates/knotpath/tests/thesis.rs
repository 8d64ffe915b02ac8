//! The thesis's worked case (seed 001, section 4.3): the PUMA 560 along the cycloid, the knots
//! within the thesis's tolerances, joint 1's spline by Procedures 1 and 2 at rest at both ends
//! (the thesis's practice, its Figures 8 and 9), the deviation of the splines from the path,
//! and the splines tracked by the Table IV motors behind the PUMA's gears, all through the
//! facade's pipeline. The case's missing constants are reconstructed in
//! `knotpath::cartesian::thesis` (docs/cartesian.md, docs/errata.md).

mod common;

use common::{fmt, knots, report};
use knotpath::cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath::cartesian::{CartesianPath, ThesisCycloid};
use knotpath::pipeline::{
    EndStates, JointSpline, OutputChecks, Pipeline, PlannedPath, SplineChoice,
};
use knotpath::profiles::Profile;
use knotpath::tracking::TrackingSettings;
use knotpath::tracking::table_iv::thesis_motors;

fn thesis_plan(spline: SplineChoice) -> PlannedPath<[f64; 6]> {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    // The thesis's own results: its knots, reported (enforced, the rest end states would need
    // accelerations far beyond the arm's limits, and Procedure 1's knots would be graded).
    Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
        .settings(thesis_settings())
        .spline(spline)
        .end_states(EndStates::Rest)
        .checks(OutputChecks::Report)
        .motors(&thesis_motors(), TrackingSettings::default())
        .plan()
        .expect("the thesis case plans")
}

/// Joint 1's pieces: breakpoint and ascending local coefficients.
fn coefficients(spline: &JointSpline) -> String {
    let mut out = String::from("t_i | c0, c1, c2, c3, c4 (s = t - t_i)\n");
    for i in 0..spline.piece_count() {
        let c: Vec<String> = spline
            .coefficients(i)
            .expect("a piece")
            .iter()
            .map(|c| fmt(*c))
            .collect();
        out += &format!("{} | {}\n", fmt(spline.times()[i]), c.join(", "));
    }
    out
}

#[test]
fn thesis_cycloid_pipeline() {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let first = thesis_plan(SplineChoice::Procedure1);
    let second = thesis_plan(SplineChoice::Procedure2);
    let motors = thesis_motors();
    for plan in [&first, &second] {
        let r = &plan.report;
        // The Cartesian stage's guarantee.
        assert!(r.unmet == 0 && r.line_deviation.deviation().within(1e-5, 1e-3));
        for k in &plan.knots {
            // Every knot on the path, in Table III's configuration, joint 1 inside Figure 8's
            // range −3.06 to −2.92 rad.
            let reached = arm.forward(&k.joints);
            let pose = path.pose(k.time);
            assert!((reached.translation.vector - pose.translation.vector).norm() < 1e-12);
            assert!(reached.rotation.angle_to(&pose.rotation) < 1e-12);
            assert_eq!(arm.configuration(&k.joints), THESIS_CONFIGURATION);
            assert!((-3.06..=-2.92).contains(&k.joints[0]));
        }
        let times = plan.times();
        for (j, spline) in plan.splines.iter().enumerate() {
            // Interpolates, rests at both ends, C² at every breakpoint.
            for (t, q) in times.iter().zip(plan.joint(j)) {
                assert!((spline.position(*t) - q).abs() < 1e-12, "joint {j} at {t}");
            }
            for t in [times[0], times[times.len() - 1]] {
                let s = spline.state(t);
                assert!(
                    s.velocity.abs() < 1e-9 && s.acceleration.abs() < 1e-7,
                    "{s:?}"
                );
            }
            let c = spline.continuity();
            assert!(c.velocity.value.abs() < 1e-12 && c.acceleration.value.abs() < 1e-9);
            // The motor never steps faster than its pulse rate allows.
            let m = r.joints[j].motor.expect("motors given");
            assert!(m.peak_step_rate <= motors[j].max_step_rate() * (1.0 + 1e-12));
        }
        // The splines pass through the knots, so their deviation is measured between them.
        assert!(r.spline_deviation.position > 0.0);
    }
    // Procedure 2's two pseudo knots sit at the middles of the last two knot intervals.
    let t = first.times();
    let n = t.len() - 1;
    let breaks = second.splines[0].times();
    assert_eq!(breaks.len(), t.len() + 2);
    assert_eq!(breaks[n - 1], 0.5 * (t[n - 2] + t[n - 1]));
    assert_eq!(breaks[n + 1], 0.5 * (t[n - 1] + t[n]));

    let mut out = String::from("knots: t (s) | x, y, z (mm) | θ1 … θ6 (rad)\n");
    out += &knots(&first.knots, 1e-3);
    out += "\njoint 1, Procedure 1 (Figure 8)\n";
    out += &coefficients(&first.splines[0]);
    out += "\njoint 1, Procedure 2 (Figure 9)\n";
    out += &coefficients(&second.splines[0]);
    for plan in [&first, &second] {
        out += "\n";
        out += &report(&plan.report);
    }
    insta::assert_snapshot!(out);
}

/// The thesis's splines start and end at rest, but its cycloid's tool turns at both ends:
/// near the ends the rest splines turn the tool up to 7e-3 rad away from the path (seven times the
/// 1e-3 rad tolerance). Started and ended in the path's own joint motion they stay within
/// 1e-4 rad, and the least-jerk reference follows the path to 1e-8 m (docs/errata.md).
#[test]
fn rest_end_states_leave_the_tolerance_on_a_moving_path() {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    // The tool turns at π/4 rad/s all along (r_φ = π/2 − πt/4), ends included.
    for (t, h) in [(path.start_time(), 1e-4), (path.end_time(), -1e-4)] {
        let rate = path.orientation(t).angle_to(&path.orientation(t + h)) / h.abs();
        assert!(
            (rate - std::f64::consts::FRAC_PI_4).abs() < 1e-3,
            "{rate} rad/s at {t}"
        );
    }
    let plan = |spline, ends| {
        Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
            .settings(thesis_settings())
            .spline(spline)
            .end_states(ends)
            .checks(OutputChecks::Report)
            .plan()
            .expect("the thesis case plans")
            .report
            .spline_deviation
    };
    let rest = plan(SplineChoice::Procedure1, EndStates::Rest);
    assert!(
        rest.orientation > 5.0 * THESIS_TOLERANCES.orientation,
        "{rest:?}"
    );
    let moving = plan(SplineChoice::Procedure1, EndStates::Path);
    assert!(
        moving.orientation < 0.1 * THESIS_TOLERANCES.orientation,
        "{moving:?}"
    );
    let reference = plan(SplineChoice::Reference, EndStates::Path);
    assert!(
        reference.position < 1e-8 && reference.orientation < 1e-8,
        "{reference:?}"
    );
}
