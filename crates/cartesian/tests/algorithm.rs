//! The thesis's chapter 3 steps one by one: N* of eq (17), the segmentation of section 3.2
//! and the line search of section 3.3 with the corrected iteration of section 4.4.
//!
//! "mpmath" values come from an independent Python computation at 40 digits.
// Reference values are quoted with every digit the independent computation gave.
#![allow(clippy::excessive_precision)]

use std::f64::consts::{PI, TAU};

use knotpath_cartesian::{
    CartesianError, CartesianPath, KnotCheck, LinePath, ParametricPath, PathState, Segmentation,
    SegmentationTolerances, Settings, ThesisCycloid, Tolerances, approximate, min_polygon_sides,
    polygon_area_error, segment_by_curvature,
};
use knotpath_kinematics::{Elbow, Planar2R};
use knotpath_profiles::Polynomial;
use knotpath_testkit::close;
use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};

#[test]
fn polygon_sides_for_several_tolerances() {
    // mpmath: the smallest N ≥ 3 with N sin(2π/N) ≥ 2π(1 − E).
    let table = [
        (0.6, 3),
        (0.58, 4),
        (0.5, 4),
        (0.1, 8),
        (0.05, 12),
        (0.01, 26),
        (0.001, 82),
        (1e-4, 257),
        (1e-6, 2566),
        (1e-9, 81116),
    ];
    for (eps, n) in table {
        assert_eq!(min_polygon_sides(eps).expect("in (0, 1)"), n, "eps = {eps}");
    }
    // mpmath: the area error on both sides of the boundary.
    close(polygon_area_error(26), 0.0097049558021799805301, 1e-15);
    close(polygon_area_error(25), 0.010494379018691597267, 1e-15);
    close(
        polygon_area_error(81116) / 9.9998948440323090645e-10,
        1.0,
        1e-13,
    );
    close(
        polygon_area_error(81115) / 1.0000141406480222874e-9,
        1.0,
        1e-13,
    );
    close(polygon_area_error(3), 0.58650332843365596287, 1e-15);
}

#[test]
fn polygon_sides_reject_bad_tolerances() {
    for eps in [0.0, -0.1, 1.0, 2.0] {
        let err = min_polygon_sides(eps).expect_err("outside (0, 1)");
        assert!(matches!(err, CartesianError::OutOfRange { value, .. } if value == eps));
    }
    assert!(matches!(
        min_polygon_sides(f64::NAN),
        Err(CartesianError::NonFinite { .. })
    ));
    assert!(matches!(
        min_polygon_sides(1e-25),
        Err(CartesianError::TooManySides { .. })
    ));
}

#[test]
fn segmentation_of_the_thesis_cycloid() {
    let path = ThesisCycloid::thesis();
    // An independent implementation of section 3.2 (mpmath, exact step arithmetic) gives
    // these segments for ε1 = 50 m⁻¹. With df = 2 the backward search of the first segment
    // reaches T0 (κ falls from 7959 to 345 m⁻¹ in the first quarter): the thesis's fix keeps
    // the original Tf = 0.505 rather than running before the start.
    let expected: [(u32, &[(f64, f64)]); 4] = [
        (2, &[(0.01, 0.505), (0.505, 1.0)]),
        (3, &[(0.01, 0.34), (0.34, 1.0)]),
        (
            4,
            &[
                (0.01, 0.2575),
                (0.2575, 0.319375),
                (0.319375, 0.690625),
                (0.690625, 0.938125),
                (0.938125, 1.0),
            ],
        ),
        (
            6,
            &[
                (0.01, 0.175),
                (0.175, 0.34),
                (0.34, 0.725),
                (0.725, 0.7525),
                (0.7525, 0.78),
                (0.78, 0.8075),
                (0.8075, 0.9725),
                (0.9725, 1.0),
            ],
        ),
    ];
    for (df, segments) in expected {
        let found = segment_by_curvature(&path, Some(50.0), df).expect("off the cusps");
        assert_eq!(found.len(), segments.len(), "df = {df}: {found:?}");
        for (s, &(a, b)) in found.iter().zip(segments) {
            close(s.start, a, 1e-14);
            close(s.end, b, 1e-14);
            close(s.curvature, path.closed_form_curvature(s.start), 1e-12);
        }
        // The segments tile the path.
        assert_eq!(found[0].start, 0.01);
        assert_eq!(found[found.len() - 1].end, 1.0);
        for w in found.windows(2) {
            assert_eq!(w[0].end, w[1].start);
        }
    }
}

#[test]
fn segmentation_of_constant_curvature_is_one_segment() {
    let path = circle(0.2, 1.0);
    let segments = segment_by_curvature(&path, Some(1e-9), 4).expect("moving");
    assert_eq!(segments.len(), 1);
    close(segments[0].curvature, 5.0, 1e-14);
    // Bad tolerances and divisors are errors, not clamped.
    assert!(matches!(
        segment_by_curvature(&path, Some(0.0), 2),
        Err(CartesianError::NotPositive { value, .. }) if value == 0.0
    ));
    assert!(matches!(
        segment_by_curvature(&path, Some(1.0), 1),
        Err(CartesianError::OutOfRange { value, .. }) if value == 1.0
    ));
    // A stationary point inside the path is an error naming its time.
    let start_at_cusp = ThesisCycloid::with_scale(1e-3, 0.0, 1.0).expect("valid");
    let err = segment_by_curvature(&start_at_cusp, Some(50.0), 2).expect_err("cusp at t = 0");
    assert!(matches!(err, CartesianError::Stationary { time, .. } if time == 0.0));
}

/// A circle of radius r about (0.25, 0.1, 0) offset by `offset` along x, one turn in 2π s
/// (within the reach of a 2R of links 0.25 for r ≤ 0.12, never around its base).
fn circle(radius: f64, offset: f64) -> impl CartesianPath {
    ParametricPath::new(
        0.0,
        TAU,
        move |t: f64| {
            let (s, c) = t.sin_cos();
            PathState {
                position: Point3::new(0.25 + offset + radius * c, 0.1 + radius * s, 0.0),
                velocity: Vector3::new(-radius * s, radius * c, 0.0),
                acceleration: Vector3::new(-radius * c, -radius * s, 0.0),
            }
        },
        |_| UnitQuaternion::identity(),
    )
    .expect("valid")
}

/// Loose position and orientation tolerances: the line search alone is under test.
const LOOSE: Tolerances = Tolerances::new(1.0, 1.0);

/// [`Settings::default`] with ε1 = 1 m⁻¹, area tolerance `eps` and angle band `angle`.
fn segmented(eps: f64, angle: f64) -> Settings {
    segmented_by(1.0, eps, angle)
}

/// [`Settings::default`] with the segmentation (ε1, E, ε2) given.
fn segmented_by(curvature: f64, polygon_area: f64, angle: f64) -> Settings {
    Settings {
        segmentation: Segmentation::given(SegmentationTolerances {
            curvature,
            polygon_area,
            angle,
        }),
        ..Settings::default()
    }
}

#[test]
fn line_search_on_a_circle_gives_the_regular_polygon() {
    // On a circle the tangent–chord angle is half the arc: θ = (Tf − T0)/2 here. Every line
    // but the last is accepted inside the band θ* ± ε2, so the polygon has about N* sides.
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let path = circle(0.1, 0.0);
    for (eps, band) in [(0.01, 0.01), (0.001, 0.002), (0.05, 0.02)] {
        let plan = approximate(&arm, Elbow::Down, &path, &LOOSE, &segmented(eps, band))
            .expect("reachable");
        let r = &plan.report;
        let target = PI / min_polygon_sides(eps).expect("valid") as f64;
        close(r.target_angle, target, 1e-15);
        let (last, inner) = r.lines.split_last().expect("lines");
        for line in inner {
            close(line.angle, (line.end - line.start) / 2.0, 1e-12);
            assert!((line.angle - target).abs() < band, "{line:?}");
            assert!(!line.capped);
        }
        assert!(last.angle < target + band);
        let sides = r.lines.len() as f64;
        assert!(
            (TAU / (2.0 * (target + band))).floor() <= sides
                && sides <= (TAU / (2.0 * (target - band))).ceil() + 1.0,
            "{sides} lines for θ* = {target}"
        );
    }
}

#[test]
fn line_search_terminates_and_reports_its_cap() {
    // A band far below what the forward/back steps can hit: every line runs into the cap and
    // keeps the longest chord below θ*.
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let path = circle(0.1, 0.0);
    let settings = Settings {
        max_line_iterations: 12,
        ..segmented(0.01, 1e-12)
    };
    let plan = approximate(&arm, Elbow::Down, &path, &LOOSE, &settings).expect("terminates");
    let r = &plan.report;
    assert!(r.capped_lines() > 0);
    let target = r.target_angle;
    for line in r.lines.iter().filter(|l| l.capped) {
        assert_eq!(line.iterations, 12);
        assert!(line.angle < target, "{line:?}");
    }
    // The lines still tile the path.
    assert_eq!(r.lines[0].start, 0.0);
    assert_eq!(r.lines[r.lines.len() - 1].end, TAU);
    for w in r.lines.windows(2) {
        assert_eq!(w[0].end, w[1].start);
    }
}

#[test]
fn a_straight_line_is_one_line_segment() {
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let law = Polynomial::rest_to_rest_cubic(0.0, 2.0, 0.0, 1.0).expect("valid");
    let path = LinePath::new(
        Isometry3::translation(0.3, 0.1, 0.0),
        Isometry3::translation(0.1, 0.35, 0.0),
        law,
    )
    .expect("valid");
    let settings = Settings {
        check: KnotCheck::Midpoint,
        ..segmented(0.01, 0.01)
    };
    let plan = approximate(&arm, Elbow::Down, &path, &LOOSE, &settings).expect("reachable");
    assert_eq!(plan.report.segments.len(), 1);
    assert_eq!(plan.report.lines.len(), 1);
    assert_eq!(plan.report.lines[0].angle, 0.0);
}

#[test]
fn bad_tolerances_and_settings_are_errors() {
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let path = circle(0.1, 0.0);
    let good = segmented(0.01, 0.01);
    let cases = [
        (Tolerances::new(0.0, 1.0), good),
        (Tolerances::new(1.0, -1.0), good),
        (LOOSE, segmented_by(f64::NAN, 0.01, 0.01)),
        (LOOSE, segmented_by(1.0, 1.5, 0.01)),
        (LOOSE, segmented_by(1.0, 0.01, f64::INFINITY)),
    ];
    for (t, s) in cases {
        assert!(
            approximate(&arm, Elbow::Down, &path, &t, &s).is_err(),
            "{t:?} {s:?}"
        );
    }
    let s = Settings { divisor: 1, ..good };
    assert!(matches!(
        approximate(&arm, Elbow::Down, &path, &LOOSE, &s),
        Err(CartesianError::OutOfRange {
            name: "divisor df",
            ..
        })
    ));
}

/// y = 0.2 − 4(x − 0.2)², a strongly curved arc in reach of the 2R.
fn arc(x: f64) -> [f64; 3] {
    let d = x - 0.2;
    [0.2 - 4.0 * d * d, -8.0 * d, -8.0]
}

#[test]
fn line_search_works_from_a_quintic_rest() {
    // A quintic rest-to-rest law has Ẋ = Ẍ = 0 at its start: the tangent comes from the chord
    // just after it, so the angle criterion still runs and cuts the arc.
    let arm = Planar2R::new(0.25, 0.25).expect("valid");
    let law = Polynomial::rest_to_rest_quintic(0.0, 1.0, 0.05, 0.35).expect("valid");
    let path = knotpath_cartesian::GraphCurve::planar(law, arc, UnitQuaternion::identity())
        .expect("valid");
    let u = path.tangent(0.0).expect("moves off");
    let along = Vector3::new(1.0, 1.2, 0.0).normalize(); // r′ = (1, −8(x − 0.2)) at x = 0.05
    assert!((u.into_inner() - along).norm() < 1e-5, "{u:?}");
    let tolerances = Tolerances::new(1e-4, 1.0);
    let plan = approximate(
        &arm,
        Elbow::Up,
        &path,
        &tolerances,
        &segmented_by(100.0, 0.01, 0.01),
    )
    .expect("reachable");
    let r = &plan.report;
    assert!(r.lines.len() > 3, "{:?}", r.lines);
    let (_, inner) = r.lines.split_last().expect("lines");
    for line in inner {
        assert!(
            (line.angle - r.target_angle).abs() < 0.01 && !line.capped,
            "{line:?}"
        );
    }
}

/// A short rest-to-rest cycloid law on a 2R line (30 ms, 50 ms). At the rest the law's
/// acceleration vanishes too, and its velocity is a rounding residue (1.8e-15 m/s, pointing
/// backwards): the tangent was taken from it, every chord looked too long, the line search
/// stepped back to the time resolution, where chords are exactly zero and counted as a return
/// to the start, and pushed millions of lines of 1e-15 s (a hang with unbounded memory). Now
/// the residue is a stop (the tangent is the direction of departure), a zero chord whose
/// midpoint has not moved either is too short, and lines beyond the knot cap are an error.
#[test]
fn a_chord_below_rounding_at_a_rest_is_too_short_not_a_return() {
    for duration in [0.03, 0.05] {
        let law =
            knotpath_profiles::Cycloid::rest_to_rest(0.0, duration, 0.35, 0.0).expect("valid law");
        let path = knotpath_cartesian::GraphCurve::planar(
            law,
            knotpath_cartesian::affine(0.5, 0.1),
            UnitQuaternion::identity(),
        )
        .expect("valid path");
        let arm = Planar2R::new(0.25, 0.25).expect("valid");
        let tolerances = Tolerances::new(5e-4, 1.0);
        let plan = approximate(
            &arm,
            Elbow::Down,
            &path,
            &tolerances,
            &segmented(0.01, 0.01),
        )
        .expect("reachable");
        // A straight line: one line segment, knots from the arm's nonlinearity only.
        assert_eq!(plan.report.lines.len(), 1, "T = {duration}");
        assert!(plan.report.dense.position <= tolerances.position);
    }
}

#[test]
fn the_tangent_at_a_cycloid_rest_is_the_direction_of_departure() {
    let law = knotpath_profiles::Cycloid::rest_to_rest(0.0, 0.03, 0.35, 0.0).expect("valid law");
    let path = knotpath_cartesian::GraphCurve::planar(
        law,
        knotpath_cartesian::affine(0.5, 0.1),
        UnitQuaternion::identity(),
    )
    .expect("valid path");
    // X falls from 0.35 to 0 along Y = 0.5 X + 0.1: departure along −(1, 0.5)/√1.25, and the
    // arrival at t = 0.03 comes from the same direction.
    let along = -Vector3::new(1.0, 0.5, 0.0).normalize();
    for t in [0.0, 0.03] {
        let u = path.tangent(t).expect("a direction");
        assert!((u.into_inner() - along).norm() < 1e-9, "t = {t}: {u:?}");
    }
}
