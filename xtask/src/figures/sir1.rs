//! The SIR-1 paper's Figures 4 to 7 (seed 002): Examples 1 and 2, the path without the
//! obstacle (the straight joint path) and the planned path around it.

use knotpath::avoidance::{
    Adjustment, AvoidancePlan, Obstacle, Settings, paper, plan_points, pose_clearance,
};
use knotpath::kinematics::Sir1;
use knotpath::splines::ViaPointTrajectory;
use nalgebra::Point3;
use plotters::prelude::{RGBColor, SeriesLabelPosition};

use super::Result;
use super::plot::{Figure, GREY, Kind, PALETTE, Panel, Series, circle, convex_hull, sample};

/// Samples of the dense tip paths and joint curves.
const SAMPLES: usize = 1000;
/// Instants at which the arm is drawn (intervals of the motion).
const ARM_INSTANTS: usize = 4;
/// The colour of the arm at its least clearance.
const WORST: RGBColor = RGBColor(200, 30, 30);
/// The projections: title, and the two coordinates (0 = X, 1 = Y, 2 = Z) drawn.
const VIEWS: [(&str, usize, usize); 3] = [
    ("top view (X–Y)", 0, 1),
    ("side view (X–Z)", 0, 2),
    ("front view (Y–Z)", 1, 2),
];
/// Axis descriptions of the coordinates.
const AXES: [&str; 3] = ["X (m)", "Y (m)", "Z (m)"];

/// One example: its number, its figures' files, and its plan.
struct Example {
    /// 1 or 2.
    number: usize,
    /// The files of the figure without and with the obstacle.
    files: [&'static str; 2],
    /// The paper's figure numbers, without and with.
    figures: [usize; 2],
    /// The plan (holding both paths).
    plan: AvoidancePlan,
    /// Where the legends of the joint and the clearance panels go (clear of this example's
    /// curves).
    legends: [SeriesLabelPosition; 2],
}

/// Every SIR-1 figure.
pub fn figures() -> Result<Vec<Figure>> {
    let (arm, obstacle) = (paper::arm(), paper::obstacle()?);
    let settings = Settings::default();
    let mut figures = Vec::with_capacity(4);
    for (number, example, files, numbers, legends) in [
        (
            1,
            paper::EXAMPLE_1,
            [
                "sir1_figure_4_path1_straight.svg",
                "sir1_figure_5_path1_planned.svg",
            ],
            [4, 5],
            [
                SeriesLabelPosition::UpperRight,
                SeriesLabelPosition::UpperMiddle,
            ],
        ),
        (
            2,
            paper::EXAMPLE_2,
            [
                "sir1_figure_6_path2_straight.svg",
                "sir1_figure_7_path2_planned.svg",
            ],
            [6, 7],
            [
                SeriesLabelPosition::LowerMiddle,
                SeriesLabelPosition::LowerRight,
            ],
        ),
    ] {
        let (p0, pf) = paper::end_points(example);
        let example = Example {
            number,
            files,
            figures: numbers,
            plan: plan_points(&arm, &obstacle, &p0, &pf, &settings)?,
            legends,
        };
        figures.push(figure(&arm, &obstacle, &example, false));
        figures.push(figure(&arm, &obstacle, &example, true));
    }
    Ok(figures)
}

/// The joints of `trajectory` at `t`.
fn joints(trajectory: &ViaPointTrajectory, t: f64) -> [f64; 3] {
    let mut q = [0.0; 3];
    trajectory.positions_into(t, &mut q);
    q
}

/// `p` projected on coordinates `a` and `b`.
fn project(p: &Point3<f64>, a: usize, b: usize) -> (f64, f64) {
    (p[a], p[b])
}

/// The arm's links (base, shoulder, elbow, tip) at `q`, projected.
fn arm_polyline(arm: &Sir1, q: &[f64; 3], a: usize, b: usize) -> Vec<(f64, f64)> {
    let j = arm.joint_positions(q);
    [j.base, j.shoulder, j.elbow, j.tip]
        .iter()
        .map(|p| project(p, a, b))
        .collect()
}

/// The obstacle's sphere outline and the cube's projected outline.
fn obstacle_series(obstacle: &Obstacle, a: usize, b: usize, opacity: f64) -> [Series; 2] {
    let sphere = obstacle.sphere();
    let corners: Vec<(f64, f64)> = obstacle
        .cube()
        .corners()
        .iter()
        .map(|p| project(p, a, b))
        .collect();
    [
        Series::line(
            &format!("sphere (R = {} m)", sphere.radius),
            circle(project(&sphere.centre, a, b), sphere.radius),
            PALETTE[3],
        )
        .opacity(opacity),
        Series::line("cube (outline)", convex_hull(&corners), PALETTE[4]).opacity(opacity),
    ]
}

/// One figure: three projections, the joint angles, the clearances and the key, of the
/// straight path (`planned` false) or of the planned path.
fn figure(arm: &Sir1, obstacle: &Obstacle, example: &Example, planned: bool) -> Figure {
    let plan = &example.plan;
    let (shown, verification) = if planned {
        (&plan.trajectory, &plan.verification)
    } else {
        (&plan.straight_path, &plan.straight)
    };
    let (t0, t1) = (shown.start_time(), shown.end_time());
    let (link, worst) = verification.min_sphere();
    let tips: Vec<Point3<f64>> = sample(t0, t1, SAMPLES, |t| arm.tip(&joints(shown, t)));
    let straight_tips: Vec<Point3<f64>> = sample(t0, t1, SAMPLES, |t| {
        arm.tip(&joints(&plan.straight_path, t))
    });
    let adjusted: Vec<Point3<f64>> = plan
        .via_points
        .iter()
        .filter(|v| v.adjustment != Adjustment::Kept)
        .map(|v| arm.tip(&v.joints))
        .collect();
    let instants = sample(t0, t1, ARM_INSTANTS, |t| joints(shown, t));
    let obstacle_opacity = if planned { 0.9 } else { 0.45 };
    let tip_colour = if planned { PALETTE[2] } else { PALETTE[0] };

    let view = |&(title, a, b): &(&str, usize, usize)| -> Panel {
        let mut series: Vec<Series> = obstacle_series(obstacle, a, b, obstacle_opacity).into();
        series.extend(instants.iter().enumerate().map(|(i, q)| {
            Series::line(
                if i == 0 {
                    "arm at t = 0, 0.25, …, 1 s"
                } else {
                    ""
                },
                arm_polyline(arm, q, a, b),
                GREY,
            )
            .opacity(0.6)
        }));
        series.push(
            Series::line(
                &format!(
                    "arm at its least clearance, {:+.3} m (link {link}, t = {:.3} s)",
                    worst.value, worst.time
                ),
                arm_polyline(arm, &joints(shown, worst.time), a, b),
                WORST,
            )
            .opacity(0.8),
        );
        if planned {
            series.push(
                Series::line(
                    "tip, straight joint path (without the obstacle)",
                    straight_tips.iter().map(|p| project(p, a, b)).collect(),
                    PALETTE[0],
                )
                .kind(Kind::Dashed)
                .opacity(0.6),
            );
        }
        series.push(
            Series::line(
                if planned {
                    "tip, planned path"
                } else {
                    "tip, straight joint path"
                },
                tips.iter().map(|p| project(p, a, b)).collect(),
                tip_colour,
            )
            .width(3),
        );
        if planned {
            series.push(
                Series::points(
                    "tip at the adjusted via points",
                    adjusted.iter().map(|p| project(p, a, b)).collect(),
                    PALETTE[2],
                )
                .kind(Kind::Rings(4)),
            );
        }
        series.push(
            Series::points(
                "start and goal",
                [tips[0], tips[tips.len() - 1]]
                    .iter()
                    .map(|p| project(p, a, b))
                    .collect(),
                plotters::style::BLACK,
            )
            .kind(Kind::Points(5)),
        );
        Panel::new(title, AXES[a], AXES[b])
            .with_all(series)
            .equal_aspect()
            .no_legend()
    };
    let mut panels: Vec<Panel> = VIEWS.iter().map(view).collect();
    let key = Panel::key("key (the three views)", &panels[0].series);
    let [joint_legend, clearance_legend] = example.legends.clone();
    panels.push(joint_panel(plan, planned).legend(joint_legend));
    panels.push(clearance_panel(arm, obstacle, plan, planned).legend(clearance_legend));
    panels.push(key);

    let number = example.figures[usize::from(planned)];
    let title = format!(
        "SIR-1 paper, Figure {number}: Path {} {} obstacle{}",
        example.number,
        if planned { "with" } else { "without" },
        match (planned, plan.mode) {
            (true, Some(mode)) => format!(" (mode {mode})"),
            (true, None) => " (the straight path was clear)".to_owned(),
            (false, _) => " (the straight joint path)".to_owned(),
        }
    );
    Figure::grid(
        example.files[usize::from(planned)],
        &title,
        (1650, 1100),
        (2, 3),
        panels,
    )
}

/// The joint angles against time: the path shown, and (for the planned path) the straight
/// one dashed.
fn joint_panel(plan: &AvoidancePlan, planned: bool) -> Panel {
    let names = ["θ1", "θ2", "θ3"];
    let curve = |trajectory: &ViaPointTrajectory, j: usize| {
        sample(
            trajectory.start_time(),
            trajectory.end_time(),
            SAMPLES,
            |t| (t, joints(trajectory, t)[j]),
        )
    };
    let mut panel = Panel::new("joint angles", "t (s)", "joint angle (rad)");
    for (j, name) in names.iter().enumerate() {
        if planned {
            panel = panel
                .with(Series::line(
                    &format!("{name} planned"),
                    curve(&plan.trajectory, j),
                    PALETTE[j],
                ))
                .with(
                    Series::line(
                        &format!("{name} straight"),
                        curve(&plan.straight_path, j),
                        PALETTE[j],
                    )
                    .kind(Kind::Dashed)
                    .opacity(0.6),
                );
        } else {
            panel = panel.with(Series::line(
                name,
                curve(&plan.straight_path, j),
                PALETTE[j],
            ));
        }
    }
    panel
}

/// The least clearance of the links to the sphere and to the cube (from the library's
/// `pose_clearance`) against time, with zero marked: the path shown and, for the planned
/// path, the straight one dashed.
fn clearance_panel(arm: &Sir1, obstacle: &Obstacle, plan: &AvoidancePlan, planned: bool) -> Panel {
    let least = |trajectory: &ViaPointTrajectory, cube: bool| {
        sample(
            trajectory.start_time(),
            trajectory.end_time(),
            SAMPLES,
            |t| {
                let c = pose_clearance(arm, obstacle, &joints(trajectory, t));
                let values = if cube { c.cube } else { c.sphere };
                (t, values.iter().copied().fold(f64::INFINITY, f64::min))
            },
        )
    };
    let (t0, t1) = (
        plan.straight_path.start_time(),
        plan.straight_path.end_time(),
    );
    let mut panel = Panel::new("least link clearance", "t (s)", "clearance (m)").with(
        Series::line(
            "zero (contact)",
            vec![(t0, 0.0), (t1, 0.0)],
            plotters::style::BLACK,
        )
        .width(1),
    );
    let mut add = |trajectory: &ViaPointTrajectory, name: &str, dashed: bool| {
        for (cube, colour) in [(false, PALETTE[3]), (true, PALETTE[4])] {
            let what = if cube { "cube" } else { "sphere" };
            let series = Series::line(
                &format!("{name}: to the {what}"),
                least(trajectory, cube),
                colour,
            );
            panel.series.push(if dashed {
                series.kind(Kind::Dashed).opacity(0.7)
            } else {
                series
            });
        }
    };
    if planned {
        add(&plan.trajectory, "planned", false);
    }
    add(&plan.straight_path, "straight", planned);
    panel
}
