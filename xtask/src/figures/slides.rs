//! The slides' figures (seed 000, *Robotics 13: Path Planning*): Example 358's harmonic path
//! (slide 13.15), Example 360's 2R tip path, Example 362's corner and Example 363's 2R line.

use knotpath::cartesian::CartesianPath;
use knotpath::kinematics::{Elbow, Planar2R};
use knotpath::pipeline::{OutputChecks, Pipeline, SplineChoice};
use knotpath::profiles::Profile;
use knotpath::slides::{
    DEG, EXAMPLE_362_HALF_WIDTH, EXAMPLE_363_TOLERANCES, example_358, example_360, example_362,
    example_363, example_363_settings,
};
use plotters::prelude::SeriesLabelPosition;

use super::Result;
use super::plot::{Figure, GREY, Kind, PALETTE, Panel, Series, sample};

/// Dense samples per curve.
const SAMPLES: usize = 1000;

/// Every slides figure.
pub fn figures() -> Result<Vec<Figure>> {
    let mut figures = vec![harmonic()?, example_360_tip()?, example_362_corner()?];
    figures.extend(example_363_figures()?);
    Ok(figures)
}

/// Slide 13.15: Example 358's harmonic path, its velocity and acceleration, in degrees.
pub fn harmonic() -> Result<Figure> {
    let q = example_358()?;
    let (t0, t1) = (q.start_time(), q.end_time());
    let states = sample(t0, t1, SAMPLES, |t| (t, q.state(t)));
    let curve = |f: fn(&knotpath::profiles::State) -> f64| -> Vec<(f64, f64)> {
        states.iter().map(|(t, s)| (*t, f(s) / DEG)).collect()
    };
    let panel = |title: &str, y: &str, points, colour| {
        Panel::new(title, "t (s)", y).with(Series::line("", points, colour))
    };
    Ok(Figure::grid(
        "slides_13_15_harmonic.svg",
        "Slide 13.15: the harmonic path of Example 358, 10° to 45° in 1 s",
        (900, 1050),
        (3, 1),
        vec![
            panel(
                "position q(t)",
                "q (deg)",
                curve(|s| s.position),
                PALETTE[0],
            ),
            panel(
                "velocity q′(t)",
                "q′ (deg/s)",
                curve(|s| s.velocity),
                PALETTE[1],
            ),
            panel(
                "acceleration q″(t)",
                "q″ (deg/s²)",
                curve(|s| s.acceleration),
                PALETTE[2],
            ),
        ],
    ))
}

/// The polyline base → elbow → tip of a 2R at `q`.
fn arm_2r(arm: &Planar2R, q: &[f64; 2]) -> Vec<(f64, f64)> {
    let (elbow, tip) = (arm.elbow(q), arm.tip(q));
    vec![(0.0, 0.0), (elbow.x, elbow.y), (tip.x, tip.y)]
}

/// The grey drawings of a 2R at each of `poses`, the first labelled `label`.
fn arm_drawings(arm: &Planar2R, poses: &[[f64; 2]], label: &str) -> Vec<Series> {
    poses
        .iter()
        .enumerate()
        .flat_map(|(i, q)| {
            let links = arm_2r(arm, q);
            let joints = links[..2].to_vec();
            [
                Series::line(if i == 0 { label } else { "" }, links, GREY).opacity(0.7),
                Series::points("", joints, GREY).kind(Kind::Points(3)),
            ]
        })
        .collect()
}

/// Example 360: the 2R's tip path from the cubic θ1 and the quintic θ2.
fn example_360_tip() -> Result<Figure> {
    let (arm, theta1, theta2) = example_360()?;
    let (t0, t1) = (theta1.start_time(), theta1.end_time());
    let q = |t: f64| [theta1.position(t), theta2.position(t)];
    let tip = |t: f64| {
        let p = arm.tip(&q(t));
        (p.x, p.y)
    };
    let poses: Vec<[f64; 2]> = sample(t0, t1, 4, q);
    let panel = Panel::new(
        "Example 360: the 2R tip path from the joint paths (unit links)",
        "X (m)",
        "Y (m)",
    )
    .with_all(arm_drawings(&arm, &poses, "arm at t = 0, 0.25, …, 1 s"))
    .with(Series::line("tip path", sample(t0, t1, SAMPLES, tip), PALETTE[0]).width(3))
    .with(Series::points("start (t = 0)", vec![tip(t0)], PALETTE[2]).kind(Kind::Points(6)))
    .with(Series::points("end (t = 1 s)", vec![tip(t1)], PALETTE[1]).kind(Kind::Points(6)))
    .equal_aspect()
    .legend(SeriesLabelPosition::UpperLeft);
    Ok(Figure::single("slides_example_360_2r_tip.svg", panel).sized((800, 720)))
}

/// Example 362: the two lines with the parabolic corner between t = 0.9 and 1.1 s, whole
/// and magnified at the corner.
fn example_362_corner() -> Result<Figure> {
    let path = example_362()?;
    let xy = |t: f64| {
        let p = path.position(t);
        (p.x, p.y)
    };
    let corner = 1.0;
    let ends = [
        corner - EXAMPLE_362_HALF_WIDTH,
        corner + EXAMPLE_362_HALF_WIDTH,
    ];
    let series = [
        Series::line(
            "the lines (1, 0) → (1, 1) → (0, 1)",
            vec![(1.0, 0.0), (1.0, 1.0), (0.0, 1.0)],
            GREY,
        )
        .kind(Kind::Dashed),
        Series::line(
            "path r(t), t in [0, 2] s",
            sample(path.start_time(), path.end_time(), SAMPLES, xy),
            PALETTE[0],
        )
        .width(3),
        Series::points(
            "transition ends, t = 0.9 s and 1.1 s",
            ends.iter().map(|&t| xy(t)).collect(),
            PALETTE[1],
        )
        .kind(Kind::Points(5)),
        Series::points(
            "control points r0, r1, r2 (t = 0, 1, 2 s)",
            vec![xy(0.0), (1.0, 1.0), xy(2.0)],
            PALETTE[2],
        )
        .kind(Kind::Rings(6)),
    ];
    let whole = Panel::new("the whole path", "X (m)", "Y (m)")
        .with_all(series.clone())
        .equal_aspect()
        .legend(SeriesLabelPosition::LowerLeft);
    let zoom = Panel::new("the corner, magnified", "X (m)", "Y (m)")
        .with_all(series)
        .x_range(0.85, 1.03)
        .y_range(0.85, 1.03)
        .no_legend();
    Ok(Figure::grid(
        "slides_example_362_corner.svg",
        "Example 362: two lines with a parabolic corner transition",
        (1300, 700),
        (1, 2),
        vec![whole, zoom],
    ))
}

/// Example 363: the 2R tip on its line with the pipeline's knots, and the joint angles.
fn example_363_figures() -> Result<[Figure; 2]> {
    let (arm, path) = example_363()?;
    // Procedure 1 on the Cartesian stage's knots, as the worked-example suite plans it.
    let plan = Pipeline::new(&arm, Elbow::Down, &path, EXAMPLE_363_TOLERANCES)
        .settings(example_363_settings())
        .spline(SplineChoice::Procedure1)
        .checks(OutputChecks::Report)
        .plan()?;
    let (t0, t1) = (path.start_time(), path.end_time());
    let xy = |t: f64| {
        let p = path.position(t);
        (p.x, p.y)
    };
    let knots: Vec<[f64; 2]> = plan.knots.iter().map(|k| k.joints).collect();
    let knot_tips: Vec<(f64, f64)> = knots
        .iter()
        .map(|q| {
            let p = arm.tip(q);
            (p.x, p.y)
        })
        .collect();
    let fk: Vec<(f64, f64)> = sample(t0, t1, SAMPLES, |t| {
        let p = arm.tip(&[plan.splines[0].position(t), plan.splines[1].position(t)]);
        (p.x, p.y)
    });
    let line = Panel::new(
        &format!(
            "Example 363: the 2R tip along Y = −0.25988 X + 0.3705, {} knots",
            knots.len()
        ),
        "X (m)",
        "Y (m)",
    )
    .with_all(arm_drawings(
        &arm,
        &sample(t0, t1, 5, |t| {
            [plan.splines[0].position(t), plan.splines[1].position(t)]
        }),
        "arm at t = 0, 2, …, 10 s",
    ))
    .with(Series::line("tip path (10 s)", sample(t0, t1, SAMPLES, xy), PALETTE[0]).width(3))
    .with(Series::line("tip of the joint splines", fk, PALETTE[1]).kind(Kind::Dashed))
    .with(Series::points("knots", knot_tips, PALETTE[1]).kind(Kind::Points(4)))
    .with(Series::points("base", vec![(0.0, 0.0)], plotters::style::BLACK).kind(Kind::Points(5)))
    .equal_aspect()
    .legend(SeriesLabelPosition::LowerRight);

    let times = plan.times();
    let joints = Panel::new(
        "Example 363: the joint angles of the 2R (Procedure 1 splines, elbow down)",
        "t (s)",
        "joint angle (rad)",
    )
    .with_all((0..2).flat_map(|j| {
        let spline = &plan.splines[j];
        let name = ["θ1", "θ2"][j];
        [
            Series::line(
                name,
                sample(t0, t1, SAMPLES, |t| (t, spline.position(t))),
                PALETTE[j],
            ),
            Series::points(
                &format!("{name} knots"),
                times.iter().copied().zip(plan.joint(j)).collect(),
                PALETTE[j],
            ),
        ]
    }))
    .legend(SeriesLabelPosition::LowerRight);
    Ok([
        Figure::single("slides_example_363_line.svg", line).sized((900, 760)),
        Figure::single("slides_example_363_joints.svg", joints),
    ])
}
