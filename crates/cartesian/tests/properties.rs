//! Property tests: on random smooth paths within reach every reported deviation is within
//! the bounds, and the reported dense deviation is the true maximum at its samples (checked
//! here with the arm's tip written out independently).

mod common;

use std::f64::consts::{PI, TAU};

use knotpath_cartesian::{
    CartesianError, KnotCheck, KnotSearch, LinePath, ParametricPath, Segmentation,
    SegmentationTolerances, Settings, Tolerances, approximate,
};
use knotpath_kinematics::Planar2R;
use knotpath_kinematics::{Elbow, Puma560, Puma560Dimensions};
use knotpath_profiles::Polynomial;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use proptest::prelude::*;

/// [`Settings::default`] with the segmentation ε1 = `curvature`, E = 0.01, ε2 = 0.01 rad.
fn segmented(curvature: f64) -> Settings {
    Settings {
        segmentation: Segmentation::given(SegmentationTolerances {
            curvature,
            polygon_area: 0.01,
            angle: 0.01,
        }),
        ..Settings::default()
    }
}

const L1: f64 = 0.3;
const L2: f64 = 0.2;

/// Joints of a random smooth motion: q(t) = a + b t + c sin(w t + phase), per joint.
#[derive(Debug, Clone, Copy)]
struct Motion {
    a: [f64; 2],
    b: [f64; 2],
    c: [f64; 2],
    w: [f64; 2],
    phase: [f64; 2],
}

impl Motion {
    fn joints(&self, t: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
        let mut q = [0.0; 2];
        let mut dq = [0.0; 2];
        let mut ddq = [0.0; 2];
        for j in 0..2 {
            let (s, c) = (self.w[j] * t + self.phase[j]).sin_cos();
            q[j] = self.a[j] + self.b[j] * t + self.c[j] * s;
            dq[j] = self.b[j] + self.c[j] * self.w[j] * c;
            ddq[j] = -self.c[j] * self.w[j] * self.w[j] * s;
        }
        (q, dq, ddq)
    }
}

/// The tip of the 2R, written out (not the crate's forward kinematics).
fn tip(q: [f64; 2]) -> (f64, f64) {
    (
        L1 * q[0].cos() + L2 * (q[0] + q[1]).cos(),
        L1 * q[0].sin() + L2 * (q[0] + q[1]).sin(),
    )
}

fn path_of(m: Motion) -> impl knotpath_cartesian::CartesianPath {
    ParametricPath::new(
        0.0,
        1.0,
        move |t: f64| {
            let (q, dq, ddq) = m.joints(t);
            common::planar_tip_state(L1, L2, q, dq, ddq)
        },
        |_| UnitQuaternion::identity(),
    )
    .expect("valid")
}

fn motion() -> impl Strategy<Value = Motion> {
    // θ2 stays in [0.3, 2.8] (one elbow branch, away from the singularities 0 and π); θ1
    // stays inside (−π, π) so the one-turn limits never force a wrap.
    (
        -1.0..1.0_f64,
        -1.0..1.0_f64,
        0.9..2.2_f64,
        -0.5..0.5_f64,
        0.0..0.3_f64,
        0.0..0.3_f64,
        1.0..9.0_f64,
        1.0..9.0_f64,
        0.0..TAU,
        0.0..TAU,
    )
        .prop_map(|(a0, b0, a1, b1, c0, c1, w0, w1, p0, p1)| Motion {
            a: [a0, a1],
            b: [b0, b1],
            c: [c0, c1],
            w: [w0, w1],
            phase: [p0, p1],
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn dense_check_meets_the_bound_and_reports_honestly(
        m in motion(),
        tolerance in 1e-4..1e-2_f64,
        scaled in any::<bool>(),
    ) {
        let arm = Planar2R::new(L1, L2).expect("valid");
        let path = path_of(m);
        let tolerances = Tolerances::new(tolerance, 1.0);
        let settings = Settings {
            search: if scaled { KnotSearch::Scaled } else { KnotSearch::Bisection },
            ..segmented(5.0)
        };
        let plan = match approximate(&arm, Elbow::Down, &path, &tolerances, &settings) {
            Ok(plan) => plan,
            // A curvature undefined where the random motion stops is a valid answer.
            Err(CartesianError::Stationary { .. }) => return Ok(()),
            Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
        };
        let r = &plan.report;
        prop_assert!(r.unmet.is_empty(), "{:?}", r.unmet);
        prop_assert!(r.dense.position <= tolerance);
        prop_assert!(r.midpoint.position <= tolerance);
        // The same samples measured here: the report's maximum is the true one.
        let mut worst: f64 = 0.0;
        let mut fine: f64 = 0.0;
        for w in plan.knots.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            for (count, worst) in [(7, &mut worst), (100, &mut fine)] {
                for k in 1..=count {
                    let lambda = f64::from(k) / f64::from(count + 1);
                    let t = a.time + lambda * (b.time - a.time);
                    let q = [
                        a.joints[0] + lambda * (b.joints[0] - a.joints[0]),
                        a.joints[1] + lambda * (b.joints[1] - a.joints[1]),
                    ];
                    let (x, y) = tip(q);
                    let (p, _, _) = m.joints(t);
                    let (px, py) = tip(p);
                    *worst = worst.max((x - px).hypot(y - py));
                }
            }
        }
        prop_assert!((worst - r.dense.position).abs() <= 1e-12 * worst.max(1e-3), "{worst} vs {}", r.dense.position);
        // Between the samples the deviation cannot hide much: 101 instants per interval
        // find at most 5 % more.
        prop_assert!(fine <= 1.05 * tolerance, "{fine} against the bound {tolerance}");
    }

    #[test]
    fn midpoint_check_meets_the_bound_at_midpoints(m in motion(), tolerance in 1e-4..1e-2_f64) {
        let arm = Planar2R::new(L1, L2).expect("valid");
        let path = path_of(m);
        let tolerances = Tolerances::new(tolerance, 1.0);
        let settings = Settings { check: KnotCheck::Midpoint, ..segmented(5.0) };
        if let Ok(plan) = approximate(&arm, Elbow::Down, &path, &tolerances, &settings) {
            prop_assert!(plan.report.unmet.is_empty());
            prop_assert!(plan.report.midpoint.position <= tolerance);
            // The dense figure is never below the midpoint figure it contains (15 samples
            // include the midpoint).
            prop_assert!(plan.report.dense.position >= plan.report.midpoint.position);
        }
    }

    #[test]
    fn puma_lines_are_within_the_bounds_or_an_error(
        q in prop::array::uniform6(-1.0..1.0_f64),
        dp in prop::array::uniform3(-0.15..0.15_f64),
        dr in prop::array::uniform3(-0.4..0.4_f64),
    ) {
        // A line from a random reachable pose; it may leave the workspace or cross a
        // singularity, which must be an error, never a plan outside the bounds.
        let arm = Puma560::new(Puma560Dimensions::standard()).expect("valid");
        let q0 = [q[0], q[1] - 0.5, q[2] * 2.0, q[3] * PI, 0.3 + 0.5 * q[4].abs(), q[5] * PI];
        let start = arm.forward(&q0);
        let end = Isometry3::from_parts(
            Translation3::from(start.translation.vector + Vector3::from(dp)),
            start.rotation * UnitQuaternion::from_euler_angles(dr[0], dr[1], dr[2]),
        );
        let law = Polynomial::rest_to_rest_quintic(0.0, 1.0, 0.0, 1.0).expect("valid");
        let line = LinePath::new(start, end, law).expect("valid");
        let tolerances = Tolerances::new(1e-4, 1e-3);
        match approximate(&arm, arm.configuration(&q0), &line, &tolerances, &segmented(1.0)) {
            Ok(plan) => {
                if plan.report.unmet.is_empty() {
                    prop_assert!(plan.report.dense.position <= 1e-4);
                    prop_assert!(plan.report.dense.orientation <= 1e-3);
                }
                for k in &plan.knots {
                    let reached = arm.forward(&k.joints);
                    prop_assert!((reached.translation.vector - k.pose.translation.vector).norm() < 1e-9);
                }
            }
            Err(CartesianError::Kinematics { time, .. } | CartesianError::JointJump { start: time, .. }) => {
                prop_assert!((0.0..=1.0).contains(&time));
            }
            Err(CartesianError::TooManyKnots { .. } | CartesianError::KnotCapReached { .. }) => {}
            Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
        }
    }
}
