//! The thesis's figures (seed 001): Figures 8 and 9 (joint 1's spline from Procedures 1 and
//! 2), the cycloid test path in Cartesian space and the deviation along it.

use knotpath::cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath::cartesian::{CartesianPath, ThesisCycloid};
use knotpath::kinematics::Puma560;
use knotpath::pipeline::{EndStates, OutputChecks, Pipeline, PlannedPath, SplineChoice};
use knotpath::profiles::Profile;
use plotters::prelude::SeriesLabelPosition;

use super::Result;
use super::plot::{Figure, GREY, Kind, PALETTE, Panel, Series, sample};

/// Samples of the dense curves of Figures 8 and 9.
const SPLINE_SAMPLES: usize = 2000;
/// Samples of the deviation curves.
const DEVIATION_SAMPLES: usize = 20_000;
/// Where zero deviations are clamped for the log scale, m.
const LOG_FLOOR: f64 = 1e-10;
/// Millimetres per metre.
const MM: f64 = 1e3;

/// Every thesis figure (the two plans are computed once).
pub fn figures() -> Result<Vec<Figure>> {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let plan = |choice| {
        // The thesis's own knots and splines, reported (not refined or graded).
        Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
            .settings(thesis_settings())
            .spline(choice)
            .end_states(EndStates::Rest)
            .checks(OutputChecks::Report)
            .plan()
    };
    let first = plan(SplineChoice::Procedure1)?;
    let second = plan(SplineChoice::Procedure2)?;
    Ok(vec![
        figure_8(&first),
        figure_9(&first, &second),
        cartesian(&arm, &path, &first),
        deviation(&arm, &path, &first),
    ])
}

/// Joint 1's spline of `plan`, densely, as (t s, q1 rad).
fn joint_1(plan: &PlannedPath<[f64; 6]>) -> Vec<(f64, f64)> {
    let spline = &plan.splines[0];
    sample(
        spline.start_time(),
        spline.end_time(),
        SPLINE_SAMPLES,
        |t| (t, spline.position(t)),
    )
}

/// Joint 1's knots of `plan`, as (t s, q1 rad).
fn joint_1_knots(plan: &PlannedPath<[f64; 6]>) -> Vec<(f64, f64)> {
    plan.times().into_iter().zip(plan.joint(0)).collect()
}

/// The panel shared by Figures 8 and 9.
fn joint_1_panel(title: &str, plan: &PlannedPath<[f64; 6]>, name: &str) -> Panel {
    Panel::new(title, "t (s)", "q1 (rad)")
        .with(Series::line(name, joint_1(plan), PALETTE[0]))
        .with(Series::points(
            &format!("knots ({})", plan.knots.len()),
            joint_1_knots(plan),
            PALETTE[1],
        ))
        .legend(SeriesLabelPosition::UpperLeft)
}

/// Figure 8: Procedure 1.
fn figure_8(plan: &PlannedPath<[f64; 6]>) -> Figure {
    Figure::single(
        "thesis_figure_8_procedure1.svg",
        joint_1_panel(
            "Thesis Figure 8: joint 1, spline obtained from Procedure 1",
            plan,
            "Procedure 1 spline q1(t)",
        ),
    )
}

/// Figure 9: Procedure 2, its pseudo knots, and Procedure 1 for comparison.
fn figure_9(first: &PlannedPath<[f64; 6]>, second: &PlannedPath<[f64; 6]>) -> Figure {
    let knots = second.times();
    let spline = &second.splines[0];
    let pseudo: Vec<(f64, f64)> = spline
        .times()
        .iter()
        .filter(|&&t| {
            knots
                .iter()
                .all(|&k| (k - t).abs() > 1e-12 * (1.0 + k.abs()))
        })
        .map(|&t| (t, spline.position(t)))
        .collect();
    let panel = Panel::new(
        "Thesis Figure 9: joint 1, spline obtained from Procedure 2",
        "t (s)",
        "q1 (rad)",
    )
    .with(
        Series::line("Procedure 1 (Figure 8)", joint_1(first), GREY)
            .kind(Kind::Dashed)
            .opacity(0.8),
    )
    .with(Series::line(
        "Procedure 2 spline q1(t)",
        joint_1(second),
        PALETTE[0],
    ))
    .with(Series::points(
        &format!("knots ({})", second.knots.len()),
        joint_1_knots(second),
        PALETTE[1],
    ))
    .with(
        Series::points(
            &format!("pseudo knots ({})", pseudo.len()),
            pseudo,
            PALETTE[2],
        )
        .kind(Kind::Rings(7)),
    )
    .legend(SeriesLabelPosition::UpperLeft);
    Figure::single("thesis_figure_9_procedure2.svg", panel)
}

/// The joint vector of every spline of `plan` at `t`.
fn joints_at(plan: &PlannedPath<[f64; 6]>, t: f64) -> [f64; 6] {
    std::array::from_fn(|j| plan.splines[j].position(t))
}

/// The cycloid in the base X–Y plane, mm, with the knots and the splines' forward kinematics.
fn cartesian(arm: &Puma560, path: &ThesisCycloid, plan: &PlannedPath<[f64; 6]>) -> Figure {
    let (t0, t1) = (path.start_time(), path.end_time());
    let xy = |p: nalgebra::Point3<f64>| (MM * p.x, MM * p.y);
    let fk = sample(t0, t1, SPLINE_SAMPLES, |t| {
        let v = arm.forward(&joints_at(plan, t)).translation.vector;
        (MM * v.x, MM * v.y)
    });
    let z = MM * path.position(t0).z;
    let panel = Panel::new(
        &format!("The thesis cycloid (plane Z = {z:.0} mm) and the PUMA 560 along it"),
        "X (mm)",
        "Y (mm)",
    )
    .with(
        Series::line(
            "path P(t), t in [0.01, 1] s",
            sample(t0, t1, SPLINE_SAMPLES, |t| xy(path.position(t))),
            PALETTE[0],
        )
        .width(3),
    )
    .with(
        Series::line(
            "forward kinematics of the Procedure 1 splines",
            fk,
            PALETTE[1],
        )
        .kind(Kind::Dashed),
    )
    .with(Series::points(
        &format!("knots ({})", plan.knots.len()),
        plan.knots
            .iter()
            .map(|k| {
                let v = k.pose.translation.vector;
                (MM * v.x, MM * v.y)
            })
            .collect(),
        PALETTE[2],
    ))
    .equal_aspect()
    .legend(SeriesLabelPosition::LowerMiddle);
    Figure::single("thesis_cycloid_path.svg", panel).sized((1100, 560))
}

/// The largest y of `points`, in µm (the points are deviations in m).
fn peak(points: &[(f64, f64)]) -> f64 {
    1e6 * points.iter().map(|p| p.1).fold(0.0, f64::max)
}

/// The position deviation of the joint-space lines between knots and of the splines.
fn deviation(arm: &Puma560, path: &ThesisCycloid, plan: &PlannedPath<[f64; 6]>) -> Figure {
    let (t0, t1) = (path.start_time(), path.end_time());
    let off = |q: &[f64; 6], t: f64| {
        let d = (arm.forward(q).translation.vector - path.pose(t).translation.vector).norm();
        d.max(LOG_FLOOR)
    };
    let times = plan.times();
    let line_joints = |t: f64| -> [f64; 6] {
        let k = times.partition_point(|&k| k <= t).clamp(1, times.len() - 1) - 1;
        let (a, b) = (&plan.knots[k], &plan.knots[k + 1]);
        let s = ((t - a.time) / (b.time - a.time)).clamp(0.0, 1.0);
        std::array::from_fn(|j| a.joints[j] + s * (b.joints[j] - a.joints[j]))
    };
    let lines = sample(t0, t1, DEVIATION_SAMPLES, |t| (t, off(&line_joints(t), t)));
    let splines = sample(t0, t1, DEVIATION_SAMPLES, |t| {
        (t, off(&joints_at(plan, t), t))
    });
    let tolerance = THESIS_TOLERANCES.position;
    let panel = Panel::new(
        "Thesis cycloid: position deviation from the path at equal times",
        "t (s)",
        "deviation (m)",
    )
    .with(
        Series::line(
            &format!(
                "joint-space lines between knots (max {:.2} µm)",
                peak(&lines)
            ),
            lines,
            PALETTE[0],
        )
        .width(1),
    )
    .with(
        Series::line(
            &format!("Procedure 1 splines (max {:.2} µm)", peak(&splines)),
            splines,
            PALETTE[1],
        )
        .width(1),
    )
    .with(
        Series::line(
            &format!("tolerance {tolerance:.0e} m"),
            vec![(t0, tolerance), (t1, tolerance)],
            plotters::style::BLACK,
        )
        .kind(Kind::Dashed),
    )
    .with(
        Series::points(
            "knot times",
            times.iter().map(|&t| (t, 2.0 * tolerance)).collect(),
            GREY,
        )
        .kind(Kind::Crosses(3)),
    )
    .log_y()
    .y_range(LOG_FLOOR, 1e-4)
    .legend(SeriesLabelPosition::LowerRight);
    Figure::single("thesis_deviation.svg", panel).sized((1100, 600))
}
