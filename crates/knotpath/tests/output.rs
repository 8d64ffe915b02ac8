//! The pipeline's promise about what it hands the robot: with its checks enforced (the
//! default), either an error, or splines whose every sample, at instants unrelated to the
//! knots, is within the tolerances of the path (by forward kinematics written in this test)
//! and inside the arm's position, velocity and acceleration limits. Random lines, corner
//! paths and graph curves on the classic DH PUMA 560 and the planar 2R, every spline method.
//! Also: the quartic methods' knots graded out of the recursion's unstable band, the
//! tolerance that cannot be met, and the path through a singularity.

mod common;

use knotpath::cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath::cartesian::{
    CartesianPath, CornerPath, GraphCurve, LinePath, ThesisCycloid, Tolerances,
};
use knotpath::kinematics::{Arm, Elbow, Planar2R, Puma560Dh, Singularity};
use knotpath::pipeline::{
    EndStates, GRADING_RATIO, OutputChecks, Pipeline, PipelineError, PlannedPath, Quantity,
    RefinementLimit, SplineChoice,
};
use knotpath::profiles::{Polynomial, Profile, Trapezoidal};
use knotpath::splines::POSITION_GROWTH_RATIO_THRESHOLD;
use nalgebra::{Isometry3, Matrix3, Point3, UnitQuaternion, Vector3};
use proptest::prelude::*;

const METHODS: [SplineChoice; 3] = [
    SplineChoice::Procedure1,
    SplineChoice::Procedure2,
    SplineChoice::Reference,
];

/// Instants at which the test samples the splines: 1,009 (a prime, so no instant but the ends
/// falls on a knot by construction), shifted by a fraction of a step, and both ends.
fn instants(t0: f64, tf: f64, shift: f64) -> Vec<f64> {
    let n = 1009;
    let mut out: Vec<f64> = (0..n)
        .map(|k| t0 + (tf - t0) * (k as f64 + shift) / n as f64)
        .collect();
    out.push(t0);
    out.push(tf);
    out
}

/// The classic PUMA 560's tool pose by the testkit's DH product (not the library's code).
fn puma_forward(q: &[f64; 6]) -> (Vector3<f64>, Matrix3<f64>) {
    let m = knotpath_testkit::dh_forward(&knotpath_testkit::PUMA560_DH, q);
    (
        Vector3::new(m[0][3], m[1][3], m[2][3]),
        Matrix3::from_fn(|i, j| m[i][j]),
    )
}

/// The rotation angle between a rotation matrix and a unit quaternion (the testkit's).
fn angle_between(r: &Matrix3<f64>, q: &UnitQuaternion<f64>) -> f64 {
    let rows = |m: &Matrix3<f64>| std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    knotpath_testkit::rotation_angle(&rows(r), &rows(q.to_rotation_matrix().matrix()))
}

/// What the test found at its own instants: the largest deviations and whether every sample
/// kept the limits.
struct Sampled {
    position: f64,
    orientation: f64,
}

/// Samples `plan`'s splines at the test's instants, checks every sample against `arm`'s
/// joint, velocity and acceleration limits (asserting), and returns the largest deviation of
/// `tip(q)` (position, orientation) from the path.
fn sample<A, P>(
    arm: &A,
    path: &P,
    plan: &PlannedPath<A::Joints>,
    shift: f64,
    tip: impl Fn(&A::Joints) -> (Vector3<f64>, Option<Matrix3<f64>>),
) -> Result<Sampled, TestCaseError>
where
    A: Arm,
    P: CartesianPath + ?Sized,
{
    let (t0, tf) = (path.start_time(), path.end_time());
    let mut worst = Sampled {
        position: 0.0,
        orientation: 0.0,
    };
    for t in instants(t0, tf, shift) {
        let mut q = A::Joints::default();
        for (j, (slot, spline)) in q.as_mut().iter_mut().zip(&plan.splines).enumerate() {
            let s = spline.state(t);
            *slot = s.position;
            let l = arm.limits()[j];
            prop_assert!(
                s.position >= l.lower - 1e-9 && s.position <= l.upper + 1e-9,
                "joint {j} at {t}: {} outside [{}, {}]",
                s.position,
                l.lower,
                l.upper
            );
            if let Some(&v) = arm.velocity_limits().get(j) {
                prop_assert!(
                    s.velocity.abs() <= v,
                    "joint {j} at {t}: {} rad/s",
                    s.velocity
                );
            }
            if let Some(&a) = arm.acceleration_limits().get(j) {
                prop_assert!(
                    s.acceleration.abs() <= a,
                    "joint {j} at {t}: {} rad/s^2",
                    s.acceleration
                );
            }
        }
        let (p, r) = tip(&q);
        let pose = path.pose(t);
        worst.position = worst.position.max((p - pose.translation.vector).norm());
        if let Some(r) = r {
            worst.orientation = worst.orientation.max(angle_between(&r, &pose.rotation));
        }
    }
    Ok(worst)
}

/// What [`every_method`] found: the methods that planned (each checked), and the
/// reference's refusal where it refused.
struct MethodOutcomes {
    methods: Vec<SplineChoice>,
    reference_refusal: Option<PipelineError>,
}

/// Plans `path` with every method and checks each success at the test's instants.
fn every_method<A, P>(
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    tolerances: Tolerances,
    shift: f64,
    tip: impl Fn(&A::Joints) -> (Vector3<f64>, Option<Matrix3<f64>>) + Copy,
) -> Result<MethodOutcomes, TestCaseError>
where
    A: Arm,
    A::Target: knotpath::cartesian::TaskTarget,
    P: CartesianPath + ?Sized,
{
    let mut planned = MethodOutcomes {
        methods: Vec::new(),
        reference_refusal: None,
    };
    for method in METHODS {
        let plan = match Pipeline::new(arm, configuration, path, tolerances)
            .settings(thesis_settings())
            .spline(method)
            .plan()
        {
            Ok(plan) => plan,
            // An error is an answer, provided it says why; these are the pipeline's refusals
            // of a job it cannot meet.
            Err(
                e @ (PipelineError::ToleranceNotMet { .. }
                | PipelineError::LimitExceeded { .. }
                | PipelineError::NearSingularity { .. }
                | PipelineError::Cartesian(_)
                | PipelineError::EndState { .. }),
            ) => {
                prop_assert!(!e.to_string().is_empty());
                if method == SplineChoice::Reference {
                    planned.reference_refusal = Some(e);
                }
                continue;
            }
            Err(e) => return Err(TestCaseError::fail(format!("{method:?}: {e}"))),
        };
        planned.methods.push(method);
        let worst = sample(arm, path, &plan, shift, tip)?;
        // The forward kinematics of this test and the library's differ by rounding only.
        let slack = 1.0 + 1e-9;
        prop_assert!(
            worst.position <= tolerances.position * slack,
            "{method:?}: {:e} m against {:e} m\n{}",
            worst.position,
            tolerances.position,
            plan.report
        );
        prop_assert!(
            worst.orientation <= tolerances.orientation * slack,
            "{method:?}: {:e} rad against {:e} rad\n{}",
            worst.orientation,
            tolerances.orientation,
            plan.report
        );
        if method != SplineChoice::Reference {
            // The knots are graded: the recursion never steps by a ratio in the unstable band.
            let s = plan.report.stability.expect("a quartic");
            prop_assert!(!s.flagged(), "{s:?}");
            prop_assert!(s.max_ratio <= GRADING_RATIO * (1.0 + 1e-9), "{s:?}");
        }
    }
    Ok(planned)
}

fn tolerances(position: f64, orientation: f64) -> Tolerances {
    Tolerances::new(position, orientation)
}

fn planar_tip(q: &[f64; 2]) -> (Vector3<f64>, Option<Matrix3<f64>>) {
    let l = 0.25;
    (
        Vector3::new(
            l * q[0].cos() + l * (q[0] + q[1]).cos(),
            l * q[0].sin() + l * (q[0] + q[1]).sin(),
            0.0,
        ),
        None,
    )
}

/// The reference follows the path's own joint motion, so it plans unless the path itself
/// needs more than the arm's rate limits (random corner paths at a constant orientation
/// can swing the wrist hard). Where it refuses, the refusal must be a rate limit the path's
/// joint motion passes at the time named, by this test's own differentiation: second-order
/// differences (one-sided at the ends) with a step of 1 ms of the inverse kinematics, whose
/// every solution is checked against the testkit's forward kinematics to 1e-9.
fn reference_plans_within_the_paths_needs<P: CartesianPath + ?Sized>(
    arm: &Puma560Dh,
    configuration: knotpath::kinematics::Puma560Configuration,
    path: &P,
    planned: &MethodOutcomes,
) -> Result<(), TestCaseError> {
    let Some(refusal) = &planned.reference_refusal else {
        prop_assert!(planned.methods.contains(&SplineChoice::Reference));
        return Ok(());
    };
    let PipelineError::LimitExceeded {
        joint,
        quantity,
        limit,
        path: Some(peak),
        ..
    } = refusal
    else {
        return Err(TestCaseError::fail(format!("the reference: {refusal}")));
    };
    let joint_at = |t: f64| -> Result<f64, TestCaseError> {
        let pose = path.pose(t);
        let q = arm
            .inverse(&pose, configuration)
            .map_err(|e| TestCaseError::fail(format!("at {t}: {e}")))?;
        let (p, r) = puma_forward(&q);
        prop_assert!((p - pose.translation.vector).norm() < 1e-9);
        prop_assert!(angle_between(&r, &pose.rotation) < 1e-9);
        Ok(q[*joint])
    };
    let (h, t) = (1e-3, peak.time);
    let (t0, tf) = (path.start_time(), path.end_time());
    // Samples at t + k·side·h: central where the path allows, else one-sided inwards.
    let needs = if t - h >= t0 && t + h <= tf {
        let (a, b, c) = (joint_at(t - h)?, joint_at(t)?, joint_at(t + h)?);
        match quantity {
            Quantity::Velocity => (c - a) / (2.0 * h),
            _ => (a - 2.0 * b + c) / (h * h),
        }
    } else {
        let side = if t - h < t0 { 1.0 } else { -1.0 };
        let f: Vec<f64> = (0..4)
            .map(|k| joint_at(t + side * h * k as f64))
            .collect::<Result<_, _>>()?;
        match quantity {
            Quantity::Velocity => side * (-3.0 * f[0] + 4.0 * f[1] - f[2]) / (2.0 * h),
            _ => (2.0 * f[0] - 5.0 * f[1] + 4.0 * f[2] - f[3]) / (h * h),
        }
    };
    prop_assert!(
        matches!(quantity, Quantity::Velocity | Quantity::Acceleration),
        "{refusal}"
    );
    // The differences' truncation error at this step is far below the relative slack.
    prop_assert!(
        needs.abs() > limit * (1.0 - 1e-4),
        "the reference refused ({refusal}) but the path needs {needs} there"
    );
    Ok(())
}

/// Plans a path of the 2R by every method, checking each success; the reference follows
/// the path's own joint motion, so it plans whenever the path does not leave the reach (the
/// 2R has no rate limits).
fn planar_plans<P: CartesianPath + ?Sized>(
    arm: &Planar2R,
    elbow: Elbow,
    path: &P,
    position_tolerance: f64,
    shift: f64,
) -> Result<(), TestCaseError> {
    let tolerances = tolerances(position_tolerance, 1.0);
    let planned = every_method(arm, elbow, path, tolerances, shift, planar_tip)?;
    prop_assert!(
        planned.methods.contains(&SplineChoice::Reference),
        "{:?}",
        planned.reference_refusal
    );
    Ok(())
}

fn puma_tip(q: &[f64; 6]) -> (Vector3<f64>, Option<Matrix3<f64>>) {
    let (p, r) = puma_forward(q);
    (p, Some(r))
}

/// A rest-to-rest law on [0, duration] from 0 to 1: cubic, quintic or trapezoidal.
fn law(kind: usize, duration: f64) -> Box<dyn Profile> {
    match kind {
        0 => Box::new(Polynomial::rest_to_rest_cubic(0.0, duration, 0.0, 1.0).expect("valid")),
        1 => Box::new(Polynomial::rest_to_rest_quintic(0.0, duration, 0.0, 1.0).expect("valid")),
        _ => Box::new(
            Trapezoidal::with_blend(0.0, duration, 0.0, 1.0, 0.3 * duration).expect("valid"),
        ),
    }
}

/// A joint vector near the classic PUMA's working pose, where the whole neighbourhood is
/// reachable in one configuration and far from the singularities.
fn puma_joints(offsets: [f64; 6]) -> [f64; 6] {
    let base = [0.3, 0.5, -2.1, 0.4, 0.9, -0.2];
    std::array::from_fn(|i| base[i] + offsets[i])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Lines on the 2R between random points of its annulus, a random law and tolerance.
    #[test]
    fn planar_lines_hold_the_tolerance(
        r0 in 0.15f64..0.45, a0 in 0.2f64..1.3, r1 in 0.15f64..0.45, a1 in 1.6f64..2.9,
        kind in 0usize..3, duration in 2.0f64..8.0, tolerance in -4.0f64..-2.5,
        shift in 0.0f64..1.0,
    ) {
        let arm = Planar2R::new(0.25, 0.25).expect("valid");
        let at = |r: f64, a: f64| Isometry3::translation(r * a.cos(), r * a.sin(), 0.0);
        let path = LinePath::new(at(r0, a0), at(r1, a1), law(kind, duration)).expect("valid");
        planar_plans(&arm, Elbow::Down, &path, 10f64.powf(tolerance), shift)?;
    }

    /// Graph curves Y = c0 + c1 X + c2 X² on the 2R, X by a random law.
    #[test]
    fn planar_curves_hold_the_tolerance(
        c2 in -2.0f64..2.0, duration in 2.0f64..8.0,
        tolerance in -4.0f64..-2.5, shift in 0.0f64..1.0,
    ) {
        let arm = Planar2R::new(0.25, 0.25).expect("valid");
        // From X = 0.3 to −0.1 around the curve through (0.1, 0.3) with slope −0.4.
        let x = Polynomial::rest_to_rest_cubic(0.0, duration, 0.3, -0.1).expect("valid");
        let f = move |x: f64| {
            let u = x - 0.1;
            [0.3 - 0.4 * u + c2 * u * u, -0.4 + 2.0 * c2 * u, 2.0 * c2]
        };
        let path = GraphCurve::planar(x, f, UnitQuaternion::identity()).expect("valid");
        planar_plans(&arm, Elbow::Up, &path, 10f64.powf(tolerance), shift)?;
    }

    /// Lines of the classic PUMA 560 between two poses near its working pose, orientation
    /// slerped, a random law and tolerances; its published velocity and acceleration limits.
    #[test]
    fn puma_lines_hold_the_tolerance_and_the_limits(
        da in prop::array::uniform6(-0.3f64..0.3), db in prop::array::uniform6(-0.3f64..0.3),
        kind in 0usize..3, duration in 4.0f64..10.0, tolerance in -4.5f64..-3.5,
        shift in 0.0f64..1.0,
    ) {
        let arm = Puma560Dh::classic();
        let (qa, qb) = (puma_joints(da), puma_joints(db));
        let configuration = arm.configuration(&qa);
        prop_assume!(arm.configuration(&qb) == configuration);
        let path = LinePath::new(arm.forward(&qa), arm.forward(&qb), law(kind, duration))
            .expect("valid");
        let planned = every_method(
            &arm, configuration, &path, tolerances(10f64.powf(tolerance), 1e-3), shift, puma_tip,
        )?;
        reference_plans_within_the_paths_needs(&arm, configuration, &path, &planned)?;
    }

    /// Corner paths of the classic PUMA 560 through four points it reaches near its working
    /// pose (each at joints near it), at a constant orientation.
    #[test]
    fn puma_corners_hold_the_tolerance_and_the_limits(
        offsets in prop::array::uniform4(prop::array::uniform6(-0.2f64..0.2)),
        spacing in 2.0f64..4.0, tolerance in -4.5f64..-3.5, shift in 0.0f64..1.0,
    ) {
        puma_corners(&offsets, spacing, 10f64.powf(tolerance), shift)?;
    }
}

/// A corner path of the classic PUMA 560 through the four points it reaches at joints near
/// its working pose offset by `offsets`, `spacing` s apart, corners cut over a quarter of
/// it, at the orientation of the first: planned and checked by every method; the
/// reference's refusal, if any, confirmed by the path's own needs. Returns what planned.
fn puma_corners(
    offsets: &[[f64; 6]; 4],
    spacing: f64,
    position_tolerance: f64,
    shift: f64,
) -> Result<MethodOutcomes, TestCaseError> {
    let arm = Puma560Dh::classic();
    let q0 = puma_joints(offsets[0]);
    let start = arm.forward(&q0);
    let points: Vec<Point3<f64>> = offsets
        .iter()
        .map(|o| Point3::from(arm.forward(&puma_joints(*o)).translation.vector))
        .collect();
    let times: Vec<f64> = (0..points.len()).map(|k| spacing * k as f64).collect();
    let path = CornerPath::new(&points, &times, 0.25 * spacing, start.rotation).expect("valid");
    let configuration = arm.configuration(&q0);
    let planned = every_method(
        &arm,
        configuration,
        &path,
        tolerances(position_tolerance, 1e-3),
        shift,
        puma_tip,
    )?;
    reference_plans_within_the_paths_needs(&arm, configuration, &path, &planned)?;
    Ok(planned)
}

/// The case CI's random corner paths found (stop 27, shrunk): held at the first point's
/// orientation, the last line takes the wrist to within sin θ5 = 0.16 of its singularity,
/// where joint 4 needs about 5.9 rad/s² against its limit of 1.22. Every method refuses,
/// the reference naming the path's own need (confirmed by the test's differentiation).
#[test]
fn a_corner_path_that_needs_more_than_the_limits_is_refused() {
    let offsets = [
        [
            0.0,
            -0.1977228743470778,
            -0.10589784571621913,
            0.0,
            -0.1227505540305819,
            0.0,
        ],
        [0.0; 6],
        [0.0, -0.09572696576067807, 0.0, 0.0, 0.0, 0.0],
        [
            -0.18182073236179536,
            0.1412749856010427,
            0.1612167330718307,
            0.0,
            0.0,
            0.0,
        ],
    ];
    let planned = puma_corners(&offsets, 2.0, 10f64.powf(-3.5), 0.0).expect("checked");
    assert!(planned.methods.is_empty(), "{:?}", planned.methods);
    match planned.reference_refusal {
        Some(PipelineError::LimitExceeded {
            joint: 3,
            quantity: Quantity::Acceleration,
            path: Some(peak),
            ..
        }) => assert!(peak.value.abs() > 5.0, "{peak:?}"),
        other => panic!("{other:?}"),
    }
}

/// The thesis's case: the Cartesian stage's knots have a ratio of 2.17 (flagged: an error's
/// effect on the position grows there), graded for Procedure 1 to at most 1.5 (not flagged),
/// and the splines then hold the tolerances the rest end states reported as broken.
#[test]
fn the_thesis_knots_are_graded_out_of_the_unstable_band() {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let plan = |checks| {
        Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
            .settings(thesis_settings())
            .spline(SplineChoice::Procedure1)
            .checks(checks)
            .plan()
            .expect("plans")
    };
    let reported = plan(OutputChecks::Report);
    let s = reported.report.stability.expect("a quartic");
    assert!(
        s.flagged() && s.max_ratio > POSITION_GROWTH_RATIO_THRESHOLD,
        "{s:?}"
    );
    assert!(!reported.report.graded);
    let enforced = plan(OutputChecks::Enforce);
    let r = &enforced.report;
    let s = r.stability.expect("a quartic");
    assert!(
        !s.flagged() && s.max_ratio <= GRADING_RATIO * (1.0 + 1e-12),
        "{s:?}"
    );
    assert!(r.graded && r.knots > reported.report.knots);
    assert!(r.spline_bound.position <= THESIS_TOLERANCES.position);
    assert!(r.spline_bound.orientation <= THESIS_TOLERANCES.orientation);
    // Every knot is on the path, reached by the thesis's arm in Table III's configuration.
    for k in &enforced.knots {
        let reached = arm.forward(&k.joints);
        let pose = path.pose(k.time);
        assert!((reached.translation.vector - pose.translation.vector).norm() < 1e-12);
        assert!(reached.rotation.angle_to(&pose.rotation) < 1e-12);
        assert_eq!(arm.configuration(&k.joints), THESIS_CONFIGURATION);
    }
}

/// The thesis's splines at rest, with a knot cap too low to refine the ends: the error names
/// the worst time (at an end, where the rest splines leave the moving path) and the excess.
#[test]
fn a_tolerance_that_cannot_be_met_is_refused_with_where_and_by_how_much() {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let capped = knotpath::cartesian::Settings {
        max_knots: 40,
        ..thesis_settings()
    };
    let e = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
        .end_states(EndStates::Rest)
        .settings(capped)
        .plan()
        .expect_err("the rest ends need more knots");
    let PipelineError::ToleranceNotMet {
        time,
        deviation,
        tolerance,
        limit,
        ..
    } = e
    else {
        panic!("{e}");
    };
    assert_eq!(limit, RefinementLimit::Knots { max: 40 });
    assert!(!(0.1..=0.9).contains(&time), "{time}");
    assert!(
        deviation.orientation > tolerance.orientation,
        "{deviation:?}"
    );
    let message = e.to_string();
    assert!(message.contains("by "), "{message}");
    assert!(message.contains("more than 40 knots"), "{message}");
}

/// A PUMA line whose constant orientation puts the wrist axes in line at its middle: refused
/// as passing through the wrist singularity, with the joint rates it would need.
#[test]
fn a_line_through_the_wrist_singularity_is_refused() {
    let arm = Puma560Dh::classic();
    // θ5 = 0 at the middle; the ends differ in θ1 only, so the line (at the middle pose's
    // orientation) runs through the singular pose.
    let singular = [0.3, 0.5, -2.1, 0.4, 0.0, -0.2];
    let middle = arm.forward(&singular);
    let along = Vector3::new(-middle.translation.y, middle.translation.x, 0.0).normalize() * 0.05;
    let at = |s: f64| {
        Isometry3::from_parts(
            (middle.translation.vector + s * along).into(),
            middle.rotation,
        )
    };
    let law = Polynomial::rest_to_rest_cubic(0.0, 4.0, 0.0, 1.0).expect("valid");
    let path = LinePath::new(at(-1.0), at(1.0), law).expect("valid");
    let configuration = arm
        .inverse_all(&at(-1.0))
        .detailed()
        .find(|s| s.within_limits)
        .expect("reachable")
        .configuration;
    let e = Pipeline::new(&arm, configuration, &path, tolerances(1e-4, 1e-3))
        .settings(thesis_settings())
        .plan()
        .expect_err("through the wrist singularity");
    match &e {
        PipelineError::NearSingularity { pass, rates } => {
            assert_eq!(pass.singularity, Singularity::Wrist, "{e}");
            assert!(pass.margin < 1e-3 && (pass.time - 2.0).abs() < 0.05, "{e}");
            assert_eq!(rates.len(), 6);
        }
        // Or the knots already jump at the flip of θ4 and θ6 there.
        PipelineError::Cartesian(knotpath::cartesian::CartesianError::JointJump { .. }) => {}
        other => panic!("{other}"),
    }
}

/// A 2R line that leaves and arrives moving, planned with the joints at rest at both ends:
/// the first splines leave the path near the ends; the refinement adds knots there until
/// they hold the tolerance, which this test checks at its own instants.
#[test]
fn splines_that_leave_the_tolerance_are_refined_until_they_hold_it() {
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let path = common::moving_line();
    let tolerance = tolerances(1e-4, 1.0);
    for method in METHODS {
        let request = Pipeline::new(&arm, Elbow::Down, &path, tolerance)
            .settings(thesis_settings())
            .spline(method)
            .end_states(EndStates::Rest);
        let reported = request
            .clone()
            .checks(OutputChecks::Report)
            .plan()
            .expect("plans");
        assert!(
            reported.report.spline_bound.position > tolerance.position,
            "{method:?}: {}",
            reported.report
        );
        let plan = request.plan().expect("refined");
        let r = &plan.report;
        assert!(
            r.refinement_rounds > 0 && r.knots > reported.report.knots,
            "{r}"
        );
        assert!(r.spline_bound.position <= tolerance.position, "{r}");
        for shift in [0.13, 0.71] {
            let worst = sample(&arm, &path, &plan, shift, planar_tip).expect("within limits");
            assert!(
                worst.position <= tolerance.position * (1.0 + 1e-9),
                "{method:?}: {:e}",
                worst.position
            );
        }
    }
}
