//! The segmentation values derived from the path ([`Segmentation`]'s defaults) make the
//! approximation scale-free: the same line and corner paths, with the 2R arm and the position
//! tolerance scaled alike from millimetres to ten metres, give the same segments, lines and
//! knots, the same joint angles and the same deviation relative to the tolerance; and the
//! tolerance holds at every scale.

use knotpath_cartesian::{
    Approximation, CartesianPath, CornerPath, LinePath, Segmentation, SegmentationTolerances,
    Settings, Tolerances, approximate, path_length, segment_by_curvature,
};
use knotpath_kinematics::{Elbow, Planar2R};
use knotpath_profiles::Polynomial;
use knotpath_testkit::close;
use nalgebra::{Isometry3, Point3, UnitQuaternion};

/// The scales tried: millimetres, metres, ten metres.
const SCALES: [f64; 3] = [1e-3, 1.0, 10.0];

/// Example 362's corner path ((1, 0) → (1, 1) → (0, 1) at t = 0, 1, 2 s, a parabolic corner
/// 0.1 s either side of (1, 1)), scaled by `s`, its times by `time_scale`.
fn corner(s: f64, time_scale: f64) -> CornerPath {
    let points = [
        Point3::new(s, 0.0, 0.0),
        Point3::new(s, s, 0.0),
        Point3::new(0.0, s, 0.0),
    ];
    let times = [0.0, time_scale, 2.0 * time_scale];
    CornerPath::new(
        &points,
        &times,
        0.1 * time_scale,
        UnitQuaternion::identity(),
    )
    .expect("valid")
}

/// A line across the 2R's workspace (0.3, 0.1) → (0.1, 0.35), rest to rest in 2 s, scaled by
/// `s`.
fn line(s: f64) -> LinePath<Polynomial> {
    let law = Polynomial::rest_to_rest_cubic(0.0, 2.0, 0.0, 1.0).expect("valid");
    LinePath::new(
        Isometry3::translation(0.3 * s, 0.1 * s, 0.0),
        Isometry3::translation(0.1 * s, 0.35 * s, 0.0),
        law,
    )
    .expect("valid")
}

/// What must not depend on the scale: the segment and line counts and ends, the knot times,
/// the joint angles at the knots, and the deviations relative to the tolerance.
#[derive(Debug)]
struct Shape {
    segments: Vec<(f64, f64)>,
    lines: Vec<(f64, f64)>,
    knots: Vec<f64>,
    joints: Vec<[f64; 2]>,
    midpoint: f64,
    dense: f64,
}

fn shape(plan: &Approximation<[f64; 2]>, tolerance: f64) -> Shape {
    let r = &plan.report;
    Shape {
        segments: r.segments.iter().map(|s| (s.start, s.end)).collect(),
        lines: r.lines.iter().map(|l| (l.start, l.end)).collect(),
        knots: plan.times(),
        joints: plan.knots.iter().map(|k| k.joints).collect(),
        midpoint: r.midpoint.position / tolerance,
        dense: r.dense.position / tolerance,
    }
}

/// Plans `path(s)` on the 2R with links `links`·s and position tolerance `tolerance`·s at
/// every scale, with the derived segmentation, checks that the tolerance holds and that the
/// shape is the same at every scale; returns the shapes.
fn at_every_scale<P: CartesianPath>(
    path: impl Fn(f64) -> P,
    links: (f64, f64),
    elbow: Elbow,
    tolerance: f64,
) -> Vec<Shape> {
    let shapes: Vec<Shape> = SCALES
        .iter()
        .map(|&s| {
            let arm = Planar2R::new(links.0 * s, links.1 * s).expect("valid");
            let tolerances = Tolerances::new(tolerance * s, 1.0);
            let plan = approximate(&arm, elbow, &path(s), &tolerances, &Settings::default())
                .expect("reachable");
            let r = &plan.report;
            assert!(r.unmet.is_empty(), "scale {s}: {:?}", r.unmet);
            assert!(r.dense.position <= tolerances.position, "scale {s}: {r:?}");
            assert!(r.midpoint.position <= tolerances.position);
            shape(&plan, tolerances.position)
        })
        .collect();
    let unit = &shapes[1];
    for (s, other) in SCALES.iter().zip(&shapes) {
        assert_eq!(other.segments.len(), unit.segments.len(), "scale {s}");
        assert_eq!(other.lines.len(), unit.lines.len(), "scale {s}");
        assert_eq!(other.knots.len(), unit.knots.len(), "scale {s}");
        for (a, b) in other.segments.iter().zip(&unit.segments) {
            assert_eq!(a, b, "scale {s}");
        }
        for (a, b) in other.lines.iter().zip(&unit.lines) {
            close(a.1, b.1, 1e-12);
        }
        for (a, b) in other.knots.iter().zip(&unit.knots) {
            close(*a, *b, 1e-12);
        }
        for (a, b) in other.joints.iter().zip(&unit.joints) {
            close(a[0], b[0], 1e-9);
            close(a[1], b[1], 1e-9);
        }
        close(other.midpoint, unit.midpoint, 1e-6);
        close(other.dense, unit.dense, 1e-6);
    }
    shapes
}

#[test]
fn the_derived_values_scale_with_the_path_and_ignore_its_timing() {
    let unit = Segmentation::default()
        .resolve(&corner(1.0, 1.0))
        .expect("valid");
    // ε1 = 0.4 / L; the corner path is a little shorter than its two unit legs.
    let length = path_length(&corner(1.0, 1.0)).expect("finite");
    assert!(length > 1.9 && length < 2.0, "{length}");
    close(unit.curvature, Segmentation::CURVATURE_TURN / length, 1e-15);
    assert_eq!(unit.polygon_area, Segmentation::POLYGON_AREA);
    close(
        unit.angle,
        std::f64::consts::PI / 26.0 * Segmentation::ANGLE_RATIO,
        1e-15,
    );
    for s in SCALES {
        for time_scale in [0.5, 1.0, 3.0] {
            let derived = Segmentation::default()
                .resolve(&corner(s, time_scale))
                .expect("valid");
            close(derived.curvature * s, unit.curvature, 1e-12);
            assert_eq!(derived.polygon_area, unit.polygon_area);
            assert_eq!(derived.angle, unit.angle);
        }
    }
    // The segmentation alone, derived in `segment_by_curvature` too.
    let segments = |s: f64| segment_by_curvature(&corner(s, 1.0), None, 2).expect("moving");
    for s in SCALES {
        assert_eq!(segments(s), segments(1.0), "scale {s}");
    }
}

#[test]
fn given_values_override_the_derived_ones() {
    let path = corner(1.0, 1.0);
    let given = Segmentation {
        curvature: Some(50.0),
        polygon_area: None,
        angle: Some(0.02),
    }
    .resolve(&path)
    .expect("valid");
    assert_eq!(
        given,
        SegmentationTolerances {
            curvature: 50.0,
            polygon_area: Segmentation::POLYGON_AREA,
            angle: 0.02,
        }
    );
    // A given area tolerance sets θ* and so the derived band.
    let coarse = Segmentation {
        polygon_area: Some(0.1),
        ..Segmentation::default()
    }
    .resolve(&path)
    .expect("valid");
    close(coarse.angle, std::f64::consts::PI / 8.0 / 12.0, 1e-15);
    // Bad given values are errors naming the value.
    for bad in [
        Segmentation {
            curvature: Some(0.0),
            ..Segmentation::default()
        },
        Segmentation {
            polygon_area: Some(1.0),
            ..Segmentation::default()
        },
        Segmentation {
            angle: Some(f64::NAN),
            ..Segmentation::default()
        },
    ] {
        assert!(bad.resolve(&path).is_err(), "{bad:?}");
        let settings = Settings {
            segmentation: bad,
            ..Settings::default()
        };
        assert!(settings.check().is_err(), "{bad:?}");
    }
    // The report says what was used.
    let arm = Planar2R::new(1.0, 1.0).expect("valid");
    let plan = approximate(
        &arm,
        Elbow::Down,
        &path,
        &Tolerances::new(1e-3, 1.0),
        &Settings::default(),
    )
    .expect("reachable");
    assert_eq!(
        plan.report.segmentation,
        Some(Segmentation::default().resolve(&path).expect("valid"))
    );
}

#[test]
fn a_corner_path_is_approximated_alike_from_millimetres_to_ten_metres() {
    // Example 362's corner on unit links, 1 mm of tolerance per metre of path.
    let shapes = at_every_scale(|s| corner(s, 1.0), (1.0, 1.0), Elbow::Down, 1e-3);
    let unit = &shapes[1];
    // The corner is its own segment: the lines are cut at its curvature.
    assert!(unit.segments.len() >= 2, "{unit:?}");
    assert!(unit.dense <= 1.0 && unit.dense > 0.1, "{unit:?}");
}

#[test]
fn a_line_is_approximated_alike_from_millimetres_to_ten_metres() {
    let shapes = at_every_scale(line, (0.25, 0.25), Elbow::Down, 1e-4);
    let unit = &shapes[1];
    assert_eq!(unit.segments.len(), 1);
    assert_eq!(unit.lines.len(), 1);
    assert!(unit.knots.len() > 2, "{unit:?}");
}

#[test]
fn a_fixed_curvature_tolerance_is_not_scale_free() {
    // The thesis case's ε1 = 50 m⁻¹ given at every scale: the corner's curvature (about 8 m⁻¹
    // on the unit path) is above it in millimetres and below it at ten metres, so the
    // segmentation changes with the unit of length, which the derived value does not.
    let segments = |s: f64| {
        segment_by_curvature(&corner(s, 1.0), Some(50.0), 2)
            .expect("moving")
            .len()
    };
    assert_ne!(segments(1e-3), segments(10.0));
}

/// The thesis's case with the derived segmentation instead of its stated values (ε1 = 50 m⁻¹,
/// E = 0.01, ε2 = 0.01 rad, chosen for its 8 mm arch): the derived ε1 = 0.4 / L and
/// ε2 = θ*/12 = π/(26·12) come out at 50.01 m⁻¹ and 0.01007 rad, and the plan is the thesis
/// values' own: the same segments, lines, knot times and joint angles (docs/cartesian.md and
/// docs/cli.md state this).
#[test]
fn the_thesis_case_derives_its_own_values() {
    use knotpath_cartesian::ThesisCycloid;
    use knotpath_cartesian::thesis::{
        THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
    };
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let derived = approximate(
        &arm,
        THESIS_CONFIGURATION,
        &path,
        &THESIS_TOLERANCES,
        &Settings::default(),
    )
    .expect("derived");
    let stated = approximate(
        &arm,
        THESIS_CONFIGURATION,
        &path,
        &THESIS_TOLERANCES,
        &thesis_settings(),
    )
    .expect("stated");
    let values = derived.report.segmentation.expect("segmented");
    // L by the test's own sum of chords, 10,000 steps (the library takes 256).
    let (t0, tf) = (path.start_time(), path.end_time());
    let length: f64 = (0..10_000)
        .map(|k| {
            let t = |i: usize| t0 + (tf - t0) * i as f64 / 10_000.0;
            (path.position(t(k + 1)) - path.position(t(k))).norm()
        })
        .sum();
    close(values.curvature, 0.4 / length, 1e-4 * values.curvature);
    assert!(
        (values.curvature - 50.0).abs() < 0.05,
        "{}",
        values.curvature
    );
    close(values.polygon_area, 0.01, 1e-15);
    close(values.angle, std::f64::consts::PI / 26.0 / 12.0, 1e-15);
    let r = (&derived.report, &stated.report);
    assert_eq!(r.0.segments.len(), 2);
    assert_eq!(r.0.lines.len(), 13);
    assert_eq!(derived.knots.len(), 33);
    let ends = |s: &[knotpath_cartesian::PathSegment]| -> Vec<(f64, f64)> {
        s.iter().map(|s| (s.start, s.end)).collect()
    };
    assert_eq!(ends(&r.0.segments), ends(&r.1.segments));
    let lines = |l: &[knotpath_cartesian::LineSegment]| -> Vec<(f64, f64)> {
        l.iter().map(|l| (l.start, l.end)).collect()
    };
    assert_eq!(lines(&r.0.lines), lines(&r.1.lines));
    assert_eq!(derived.times(), stated.times());
    for (a, b) in derived.knots.iter().zip(&stated.knots) {
        assert_eq!(a.joints, b.joints);
    }
}
