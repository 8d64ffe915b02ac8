//! Knot points (the thesis's section 3.4 and the dense check) on the thesis's cycloid case,
//! the slides' Example 363, the 2R, the SIR-1 and the DH PUMA; the case where the midpoint
//! test alone underestimates the deviation; errors along a path.
// Reference values are quoted with every digit the independent computation gave.
#![allow(clippy::excessive_precision)]

mod common;

use std::f64::consts::PI;

use knotpath_cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath_cartesian::{
    Approximation, CartesianError, CartesianPath, CornerPath, GraphCurve, KnotCheck, KnotSearch,
    LinePath, ParametricPath, PathState, Segmentation, SegmentationTolerances, Settings,
    ThesisCycloid, Tolerances, affine, approximate, dense_deviation, knots_on_lines,
    uniform_intervals_for,
};
use knotpath_kinematics::{
    Arm, Elbow, Facing, Planar2R, Puma560Configuration, Puma560Dh, Sir1, Sir1Configuration,
};
use knotpath_profiles::Polynomial;
use knotpath_testkit::{close, fmt};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

/// The thesis case's settings with another knot check.
fn thesis_check(check: KnotCheck) -> Settings {
    Settings {
        check,
        ..thesis_settings()
    }
}

/// [`Settings::default`] with another knot check (for [`knots_on_lines`], which does not
/// segment).
fn with_check(check: KnotCheck) -> Settings {
    Settings {
        check,
        ..Settings::default()
    }
}

/// The segmentation of the cases on the 2R, the SIR-1 and the DH PUMA here (Example 363's):
/// ε1 = 1 m⁻¹, E = 0.01, ε2 = 0.01 rad.
const SLIDES_SEGMENTATION: SegmentationTolerances = SegmentationTolerances {
    curvature: 1.0,
    polygon_area: 0.01,
    angle: 0.01,
};

/// [`Settings::default`] with [`SLIDES_SEGMENTATION`].
fn slides_settings() -> Settings {
    Settings {
        segmentation: Segmentation::given(SLIDES_SEGMENTATION),
        ..Settings::default()
    }
}

/// Every knot lies on the path: the arm's forward kinematics of its joints is its pose, and
/// its pose is the path's at its time.
fn assert_knots_on_path<A: Arm, P: CartesianPath>(
    arm: &A,
    path: &P,
    plan: &Approximation<A::Joints>,
    reached: impl Fn(&A::Target) -> (Vector3<f64>, Option<UnitQuaternion<f64>>),
) {
    for w in plan.knots.windows(2) {
        assert!(w[1].time > w[0].time);
    }
    for k in &plan.knots {
        let pose = path.pose(k.time);
        assert_eq!(k.pose, pose);
        let (p, r) = reached(&arm.forward(&k.joints));
        assert!(
            (p - pose.translation.vector).norm() < 1e-12,
            "t = {}",
            k.time
        );
        if let Some(r) = r {
            assert!(r.angle_to(&pose.rotation) < 1e-12, "t = {}", k.time);
        }
    }
}

fn full_pose(p: &Isometry3<f64>) -> (Vector3<f64>, Option<UnitQuaternion<f64>>) {
    (p.translation.vector, Some(p.rotation))
}

fn knot_table<J: AsRef<[f64]>>(plan: &Approximation<J>, scale: f64) -> String {
    let mut out = String::new();
    for k in &plan.knots {
        let p = k.pose.translation.vector / scale;
        let joints: Vec<String> = k.joints.as_ref().iter().map(|q| fmt(*q)).collect();
        out.push_str(&format!(
            "t {}  p ({}, {}, {})  q [{}]\n",
            fmt(k.time),
            fmt(p.x),
            fmt(p.y),
            fmt(p.z),
            joints.join(", ")
        ));
    }
    out
}

fn report_text<J>(plan: &Approximation<J>) -> String {
    let r = &plan.report;
    let mut out = format!(
        "N* {}  theta* {}\nsegments {}\n",
        r.sides,
        fmt(r.target_angle),
        r.segments.len()
    );
    for s in &r.segments {
        out.push_str(&format!(
            "  {} .. {}  kappa {}\n",
            fmt(s.start),
            fmt(s.end),
            fmt(s.curvature)
        ));
    }
    out.push_str(&format!(
        "lines {} (capped {})\n",
        r.lines.len(),
        r.capped_lines()
    ));
    for l in &r.lines {
        out.push_str(&format!(
            "  {} .. {}  theta {}  iterations {}\n",
            fmt(l.start),
            fmt(l.end),
            fmt(l.angle),
            l.iterations
        ));
    }
    out.push_str(&format!(
        "knots {} (midpoint procedure {})\nmidpoint deviation {} m, {} rad\ndense deviation {} m at t {}, {} rad at t {} ({} samples)\nunmet {:?}\n",
        r.knots,
        r.midpoint_knots,
        fmt(r.midpoint.position),
        fmt(r.midpoint.orientation),
        fmt(r.dense.position),
        fmt(r.dense.position_time),
        fmt(r.dense.orientation),
        fmt(r.dense.orientation_time),
        r.dense.samples,
        r.unmet
    ));
    out
}

#[test]
fn thesis_cycloid_knot_table() {
    let arm = thesis_arm();
    let path = ThesisCycloid::thesis();
    let t = THESIS_TOLERANCES;
    // The thesis's own procedure: midpoint test, bisection.
    let plan = approximate(
        &arm,
        THESIS_CONFIGURATION,
        &path,
        &t,
        &thesis_check(KnotCheck::Midpoint),
    )
    .expect("the thesis case is reachable");
    assert_knots_on_path(&arm, &path, &plan, full_pose);
    let r = &plan.report;
    assert_eq!(r.sides, 26);
    assert!(r.midpoint.position <= t.position && r.midpoint.orientation <= t.orientation);
    assert!(r.unmet.is_empty());
    assert_eq!(plan.knots[0].time, 0.01);
    assert_eq!(plan.knots[plan.knots.len() - 1].time, 1.0);
    for k in &plan.knots {
        // Table III's configuration, held along the path.
        assert_eq!(arm.configuration(&k.joints), THESIS_CONFIGURATION);
        // Figure 8: joint 1 between −3.06 and −2.92 rad.
        assert!((-3.06..=-2.92).contains(&k.joints[0]), "{:?}", k.joints);
    }
    // The joint-1 span of the reconstruction: −3.0069 to −2.9629 rad.
    let q1 = plan.joint(0);
    close(q1[0], -3.006_906_603_064_851_7, 1e-12);
    insta::assert_snapshot!(
        "thesis_cycloid_knot_table",
        format!(
            "positions in mm, joints in rad\n{}\n{}",
            knot_table(&plan, 1e-3),
            report_text(&plan)
        )
    );
}

#[test]
fn thesis_cycloid_dense_check_meets_the_bounds() {
    let arm = thesis_arm();
    let path = ThesisCycloid::thesis();
    let t = THESIS_TOLERANCES;
    for search in [KnotSearch::Bisection, KnotSearch::Scaled] {
        let settings = Settings {
            search,
            ..thesis_settings()
        };
        let plan =
            approximate(&arm, THESIS_CONFIGURATION, &path, &t, &settings).expect("reachable");
        assert_knots_on_path(&arm, &path, &plan, full_pose);
        let r = &plan.report;
        assert!(r.unmet.is_empty());
        assert!(r.dense.position <= t.position, "{search:?}: {:?}", r.dense);
        assert!(r.dense.orientation <= t.orientation);
        // An independent re-measure at 101 instants per interval: the bound holds there too,
        // to within 1 % (the check samples 7 instants per interval).
        let fine = dense_deviation(&arm, &path, &plan.knots, 101).expect("samples");
        assert!(fine.position <= 1.01 * t.position, "{fine:?}");
        assert!(fine.orientation <= 1.01 * t.orientation);
    }
}

#[test]
fn thesis_cycloid_knots_against_uniform_sampling() {
    // The knot count of the adaptive method against uniform sampling at the same measured
    // maximum deviation. On this path uniform sampling is nearly the best placement: the
    // cycloid is a uniform circular motion plus a uniform translation, and the per-interval
    // deviation of uniform knots varies only by 9 to 1 (docs/cartesian.md). The adaptive
    // method uses fewer knots, not half.
    let arm = thesis_arm();
    let path = ThesisCycloid::thesis();
    let settings = thesis_settings();
    let plan = approximate(
        &arm,
        THESIS_CONFIGURATION,
        &path,
        &THESIS_TOLERANCES,
        &settings,
    )
    .expect("reachable");
    let intervals = plan.knots.len() - 1;
    let uniform = uniform_intervals_for(
        &arm,
        THESIS_CONFIGURATION,
        &path,
        plan.report.dense.deviation(),
        settings.dense_samples,
        200,
    )
    .expect("reachable")
    .expect("found below 200");
    assert!(
        intervals <= uniform,
        "{intervals} adaptive, {uniform} uniform"
    );
    insta::assert_snapshot!(
        "thesis_cycloid_against_uniform",
        format!("adaptive intervals {intervals}\nuniform intervals {uniform}\n")
    );
}

/// Example 363 with the X law its stated conditions give (docs/errata.md).
fn example_363() -> impl CartesianPath {
    let x = Polynomial::rest_to_rest_cubic(0.0, 10.0, 0.41122, -2.8188e-2).expect("valid");
    GraphCurve::planar(x, affine(-0.25988, 0.3705), UnitQuaternion::identity()).expect("valid")
}

const EXAMPLE_363_TOLERANCES: Tolerances = Tolerances::new(5e-4, 1.0);

#[test]
fn example_363_first_midpoint_deviation() {
    // The first midpoint test of the line: the joint midpoint of the two ends against the path
    // at t = 5. mpmath: 0.079931991030058025804 m, so the line is cut.
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let path = example_363();
    let loose = Tolerances {
        position: 0.1,
        ..EXAMPLE_363_TOLERANCES
    };
    let plan = knots_on_lines(
        &arm,
        Elbow::Down,
        &path,
        &[10.0],
        &loose,
        &with_check(KnotCheck::Midpoint),
    )
    .expect("reachable");
    assert_eq!(plan.knots.len(), 2);
    close(
        plan.report.midpoint.position,
        0.079931991030058025804,
        1e-12,
    );
    assert_eq!(plan.report.midpoint.position_time, 5.0);
}

/// The 2R's tip for joints q (written out here, not the crate's).
fn tip(q: [f64; 2]) -> (f64, f64) {
    let (l1, l2) = (0.25, 0.25);
    (
        l1 * q[0].cos() + l2 * (q[0] + q[1]).cos(),
        l1 * q[0].sin() + l2 * (q[0] + q[1]).sin(),
    )
}

/// The path the 2R's tip draws when its joints move as q(t) = qa + t(qb − qa) + A sin(2πt)
/// (1, −1): it meets the joint-space line at t = 0, ½, 1, and leaves it in between.
fn wiggle(amplitude: f64) -> impl CartesianPath {
    let (qa, qb) = ([0.2, 1.2], [0.9, 0.8]);
    ParametricPath::new(
        0.0,
        1.0,
        move |t: f64| {
            let w = 2.0 * PI;
            let (s, c) = (w * t).sin_cos();
            let q = [
                qa[0] + t * (qb[0] - qa[0]) + amplitude * s,
                qa[1] + t * (qb[1] - qa[1]) - amplitude * s,
            ];
            let dq = [
                qb[0] - qa[0] + amplitude * w * c,
                qb[1] - qa[1] - amplitude * w * c,
            ];
            let ddq = [-amplitude * w * w * s, amplitude * w * w * s];
            common::planar_tip_state(0.25, 0.25, q, dq, ddq)
        },
        |_| UnitQuaternion::identity(),
    )
    .expect("valid")
}

#[test]
fn midpoint_test_alone_underestimates_and_dense_check_reports_it() {
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let path = wiggle(0.05);
    let tolerances = Tolerances {
        position: 1e-3,
        ..EXAMPLE_363_TOLERANCES
    };
    let midpoint = knots_on_lines(
        &arm,
        Elbow::Down,
        &path,
        &[1.0],
        &tolerances,
        &with_check(KnotCheck::Midpoint),
    )
    .expect("reachable");
    // The midpoint test passes at once: the path meets the joint line at t = ½.
    assert_eq!(midpoint.knots.len(), 2);
    assert!(midpoint.report.midpoint.position < 1e-15);
    // The dense measure sees the real deviation: here computed independently at the same
    // 7 interior instants k/8, with the tip written out above.
    let (qa, qb) = ([0.2, 1.2], [0.9, 0.8]);
    let mut worst: f64 = 0.0;
    for k in 1..8 {
        let t = f64::from(k) / 8.0;
        let line = tip([qa[0] + t * (qb[0] - qa[0]), qa[1] + t * (qb[1] - qa[1])]);
        let s = 0.05 * (2.0 * PI * t).sin();
        let true_tip = tip([
            qa[0] + t * (qb[0] - qa[0]) + s,
            qa[1] + t * (qb[1] - qa[1]) - s,
        ]);
        worst = worst.max((line.0 - true_tip.0).hypot(line.1 - true_tip.1));
    }
    assert!(worst > 10.0 * tolerances.position);
    close(midpoint.report.dense.position, worst, 1e-12);
    assert_eq!(midpoint.report.dense.samples, 7);
    // The dense check refines until the bound holds.
    let dense = knots_on_lines(
        &arm,
        Elbow::Down,
        &path,
        &[1.0],
        &tolerances,
        &with_check(KnotCheck::Dense),
    )
    .expect("reachable");
    assert!(dense.knots.len() > 2);
    assert!(dense.report.dense.position <= tolerances.position);
    assert_eq!(dense.report.midpoint_knots, 2);
}

#[test]
fn sir1_and_dh_puma_follow_lines_within_the_bounds() {
    // SIR-1 (a point target): a straight line between two reachable points.
    let sir1 = Sir1::paper();
    let law = Polynomial::rest_to_rest_cubic(0.0, 2.0, 0.0, 1.0).expect("valid");
    let line = LinePath::new(
        Isometry3::translation(2.0, 2.0, 1.5),
        Isometry3::translation(-1.0, 3.0, 0.5),
        law,
    )
    .expect("valid");
    let tolerances = Tolerances::new(1e-3, 1e-3);
    let configuration = Sir1Configuration::new(Facing::Front, Elbow::Up);
    let plan = approximate(&sir1, configuration, &line, &tolerances, &slides_settings())
        .expect("reachable");
    assert_knots_on_path(&sir1, &line, &plan, |p| (p.coords, None));
    assert!(plan.report.dense.position <= 1e-3);
    assert!(plan.knots.len() > 2);
    // The DH PUMA (a full pose): a line that also turns.
    let puma = Puma560Dh::classic();
    let q0 = [0.3, -0.6, 0.4, 0.2, 0.8, -0.3];
    let start = puma.forward(&q0);
    let end = Isometry3::from_parts(
        Translation3::from(start.translation.vector + Vector3::new(-0.1, 0.15, 0.05)),
        start.rotation * UnitQuaternion::from_euler_angles(0.2, -0.1, 0.3),
    );
    let line = LinePath::new(start, end, law).expect("valid");
    let configuration: Puma560Configuration = puma.configuration(&q0);
    let plan = approximate(&puma, configuration, &line, &tolerances, &slides_settings())
        .expect("reachable");
    assert_knots_on_path(&puma, &line, &plan, full_pose);
    assert!(plan.report.dense.position <= 1e-3 && plan.report.dense.orientation <= 1e-3);
    for (a, b) in plan.knots[0].joints.iter().zip(&q0) {
        close(*a, *b, 1e-12);
    }
}

#[test]
fn corner_path_needs_far_fewer_knots_than_uniform_sampling() {
    // Where the path's difficulty is uneven, adaptivity pays: two lines with a short corner
    // transition on the 2R.
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let points = [
        Point3::new(0.35, -0.1, 0.0),
        Point3::new(0.35, 0.2, 0.0),
        Point3::new(0.05, 0.3, 0.0),
    ];
    let path = CornerPath::new(&points, &[0.0, 1.0, 2.0], 0.02, UnitQuaternion::identity())
        .expect("valid");
    let tolerances = Tolerances::new(1e-4, 1.0);
    let settings = slides_settings();
    let plan = approximate(&arm, Elbow::Down, &path, &tolerances, &settings).expect("reachable");
    assert!(plan.report.dense.position <= tolerances.position);
    let intervals = plan.knots.len() - 1;
    let uniform = uniform_intervals_for(
        &arm,
        Elbow::Down,
        &path,
        plan.report.dense.deviation(),
        settings.dense_samples,
        2000,
    )
    .expect("reachable")
    .expect("found");
    assert!(
        2 * intervals <= uniform,
        "{intervals} adaptive, {uniform} uniform"
    );
    insta::assert_snapshot!(
        "corner_path_against_uniform",
        format!("adaptive intervals {intervals}\nuniform intervals {uniform}\n")
    );
}

#[test]
fn errors_along_a_path_name_their_time() {
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let law = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).expect("valid");
    // Out of reach from t = 0.5 on: reach 0.5, the line runs from 0.3 to 0.7 from the base.
    let out = LinePath::new(
        Isometry3::translation(0.3, 0.0, 0.0),
        Isometry3::translation(0.7, 0.0, 0.0),
        law,
    )
    .expect("valid");
    let err = approximate(
        &arm,
        Elbow::Down,
        &out,
        &EXAMPLE_363_TOLERANCES,
        &slides_settings(),
    )
    .expect_err("unreachable");
    assert!(
        matches!(err, CartesianError::Kinematics { time, .. } if time == 1.0),
        "{err}"
    );
    assert!(err.to_string().contains("t = 1"));
    // Off the plane of a planar arm.
    let high = LinePath::new(
        Isometry3::translation(0.3, 0.0, 0.1),
        Isometry3::translation(0.3, 0.1, 0.1),
        law,
    )
    .expect("valid");
    let err = approximate(
        &arm,
        Elbow::Down,
        &high,
        &EXAMPLE_363_TOLERANCES,
        &slides_settings(),
    )
    .expect_err("off the plane");
    assert!(matches!(err, CartesianError::OffPlane { time, z } if time == 0.0 && z == 0.1));
    // Around the base with joints limited to one turn: joint 1 would jump the long way round.
    let around = ParametricPath::new(
        0.0,
        2.0 * PI,
        |t: f64| {
            let (s, c) = t.sin_cos();
            PathState {
                position: Point3::new(0.3 * c, 0.3 * s, 0.0),
                velocity: Vector3::new(-0.3 * s, 0.3 * c, 0.0),
                acceleration: Vector3::new(-0.3 * c, -0.3 * s, 0.0),
            }
        },
        |_| UnitQuaternion::identity(),
    )
    .expect("valid");
    let err = approximate(
        &arm,
        Elbow::Down,
        &around,
        &EXAMPLE_363_TOLERANCES,
        &slides_settings(),
    )
    .expect_err("joint 1 wraps");
    assert!(
        matches!(err, CartesianError::JointJump { joint: 0, .. }),
        "{err}"
    );
    // Line ends that do not finish the path.
    let err = knots_on_lines(
        &arm,
        Elbow::Down,
        &example_363(),
        &[5.0],
        &EXAMPLE_363_TOLERANCES,
        &slides_settings(),
    )
    .expect_err("short");
    assert!(matches!(err, CartesianError::OutOfRange { value, .. } if value == 5.0));
    let err = knots_on_lines(
        &arm,
        Elbow::Down,
        &example_363(),
        &[],
        &EXAMPLE_363_TOLERANCES,
        &slides_settings(),
    )
    .expect_err("empty");
    assert!(matches!(err, CartesianError::OutOfRange { .. }));
}

#[test]
fn dense_deviation_needs_a_sample() {
    let arm = thesis_arm();
    let path = ThesisCycloid::thesis();
    let plan = approximate(
        &arm,
        THESIS_CONFIGURATION,
        &path,
        &THESIS_TOLERANCES,
        &thesis_settings(),
    )
    .expect("reachable");
    assert!(matches!(
        dense_deviation(&arm, &path, &plan.knots, 0),
        Err(CartesianError::TooFew { given: 0, .. })
    ));
    // The same samples as the report's give the report's figure.
    let again = dense_deviation(&arm, &path, &plan.knots, 7).expect("samples");
    assert_eq!(again.position, plan.report.dense.position);
    assert_eq!(again.samples, plan.report.dense.samples);
}

#[test]
fn huge_requests_are_errors_not_panics() {
    let arm = thesis_arm();
    let path = ThesisCycloid::thesis();
    for n in [usize::MAX, 1 << 60] {
        assert!(matches!(
            knotpath_cartesian::uniform_knots(&arm, THESIS_CONFIGURATION, &path, n),
            Err(CartesianError::TooManyKnots { .. })
        ));
    }
    let plan = approximate(
        &arm,
        THESIS_CONFIGURATION,
        &path,
        &THESIS_TOLERANCES,
        &thesis_settings(),
    )
    .expect("reachable");
    assert!(matches!(
        dense_deviation(&arm, &path, &plan.knots, usize::MAX),
        Err(CartesianError::OutOfRange { .. })
    ));
    let settings = Settings {
        dense_samples: usize::MAX,
        ..thesis_settings()
    };
    assert!(matches!(
        approximate(
            &arm,
            THESIS_CONFIGURATION,
            &path,
            &THESIS_TOLERANCES,
            &settings
        ),
        Err(CartesianError::OutOfRange {
            name: "dense_samples",
            ..
        })
    ));
}

#[test]
fn a_path_not_finite_between_knots_is_never_reported_within_bounds() {
    // The path is NaN on (0.3, 0.45), wider than any sample spacing: the samples see it.
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let path = ParametricPath::new(
        0.0,
        1.0,
        |t: f64| {
            let x = if t > 0.3 && t < 0.45 {
                f64::NAN
            } else {
                0.3 - 0.1 * t
            };
            PathState {
                position: Point3::new(x, 0.1, 0.0),
                velocity: Vector3::new(-0.1, 0.0, 0.0),
                acceleration: Vector3::zeros(),
            }
        },
        |_| UnitQuaternion::identity(),
    )
    .expect("valid");
    for check in [KnotCheck::Midpoint, KnotCheck::Dense] {
        match knots_on_lines(
            &arm,
            Elbow::Down,
            &path,
            &[1.0],
            &EXAMPLE_363_TOLERANCES,
            &with_check(check),
        ) {
            Ok(plan) => assert!(
                plan.report.dense.position.is_nan() || !plan.report.unmet.is_empty(),
                "{check:?}: {:?}",
                plan.report
            ),
            Err(e) => assert!(matches!(e, CartesianError::Kinematics { .. }), "{e}"),
        }
    }
}

#[test]
fn knot_cap_is_an_error() {
    let arm = thesis_arm();
    let path = ThesisCycloid::thesis();
    let capped = |max_knots| {
        let settings = Settings {
            max_knots,
            ..thesis_settings()
        };
        approximate(
            &arm,
            THESIS_CONFIGURATION,
            &path,
            &THESIS_TOLERANCES,
            &settings,
        )
        .expect_err("the thesis's case needs 33 knots")
    };
    // Each cap says how far the knots came; the knot stage's (past the lines, 13 of them)
    // also says where, and by how much, the tolerances were still missed.
    for (max, measured) in [(10, false), (30, true)] {
        let e = capped(max);
        let CartesianError::KnotCapReached {
            max: cap,
            reached,
            end,
            excess,
        } = e
        else {
            panic!("{e}");
        };
        assert_eq!(cap, max);
        assert_eq!(end, path.end_time());
        assert!(reached >= path.start_time() && reached < end, "{e}");
        assert_eq!(excess.is_some(), measured, "{e}");
        if let Some(excess) = excess {
            assert!(excess.time > path.start_time() && excess.time < end, "{e}");
            assert!(
                excess.deviation.position > THESIS_TOLERANCES.position
                    || excess.deviation.orientation > THESIS_TOLERANCES.orientation,
                "{e}"
            );
            assert!(e.to_string().contains("still missed the path by"), "{e}");
        }
        assert!(
            e.to_string().contains(&format!("more than {max} knots")),
            "{e}"
        );
    }
}
