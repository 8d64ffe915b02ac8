//! Via-point cubics (SIR-1 paper, section 5): each segment against the profiles crate's cubic
//! (a second implementation of the same formula), the velocity heuristic by hand, and the
//! multi-joint trajectory.

mod common;

use common::*;
use knotpath_profiles::{Endpoint, Polynomial, Profile};
use knotpath_splines::{CubicSpline, SplineError, ViaPointTrajectory, heuristic_velocities};

const T: [f64; 5] = [0.0, 0.7, 1.5, 2.1, 3.0];
const Y: [f64; 5] = [0.2, 0.9, 0.4, 0.6, 1.3];
const V: [f64; 5] = [0.0, 0.3, -0.5, 0.8, 0.1];

#[test]
fn every_segment_is_the_papers_cubic() {
    let q = CubicSpline::with_velocities(&T, &Y, &V).unwrap();
    for i in 0..4 {
        let (start, end) = (Endpoint::new(Y[i], V[i]), Endpoint::new(Y[i + 1], V[i + 1]));
        let reference = Polynomial::cubic(T[i], T[i + 1], start, end).unwrap();
        // The end of a segment belongs to the next one, where the acceleration jumps.
        for &t in &grid(T[i], T[i + 1], 50)[..50] {
            let (a, b) = (q.state(t), reference.state(t));
            close(a.position, b.position, 1e-13);
            close(a.velocity, b.velocity, 1e-12);
            close(a.acceleration, b.acceleration, 1e-11);
        }
    }
    assert_continuous(q.piecewise(), 1, 1e-12);
    assert_interpolates(&q, &T, &Y, 1e-14);
    for (&t, &v) in T.iter().zip(&V) {
        close(q.velocity(t), v, 1e-12);
    }
}

#[test]
fn heuristic_velocities_by_hand() {
    // Slopes 2, −0.5, 2: the sign changes at both interior knots, so both are zero.
    let v = heuristic_velocities(&[0.0, 1.0, 3.0, 4.0], &[0.0, 2.0, 1.0, 3.0], 0.1, -0.2).unwrap();
    assert_eq!(v, [0.1, 0.0, 0.0, -0.2]);
    // Slopes 1, 2, 0.5: means 1.5 and 1.25.
    let v = heuristic_velocities(&[0.0, 1.0, 2.0, 4.0], &[0.0, 1.0, 3.0, 4.0], 0.0, 0.0).unwrap();
    assert_eq!(v, [0.0, 1.5, 1.25, 0.0]);
    // A flat chord: zero.
    let v = heuristic_velocities(&[0.0, 1.0, 2.0], &[1.0, 1.0, 2.0], 0.0, 0.0).unwrap();
    assert_eq!(v, [0.0, 0.0, 0.0]);
}

#[test]
fn trajectory_joins_all_joints_with_common_times() {
    let waypoints = [
        [0.0, 1.0, -0.5],
        [0.4, 1.2, -0.1],
        [0.9, 0.8, 0.3],
        [1.0, 0.5, 0.2],
    ];
    let times = [0.0, 1.0, 2.5, 3.0];
    let path = ViaPointTrajectory::with_heuristic(&times, &waypoints).unwrap();
    assert_eq!(path.joint_count(), 3);
    assert_eq!(path.times(), &times);
    assert_eq!((path.start_time(), path.end_time()), (0.0, 3.0));
    let mut q = [0.0; 3];
    for (t, w) in times.iter().zip(&waypoints) {
        path.positions_into(*t, &mut q);
        for (a, b) in q.iter().zip(w) {
            close(*a, *b, 1e-14);
        }
    }
    // Each joint is the single-joint spline of its column.
    for j in 0..3 {
        let column: Vec<f64> = waypoints.iter().map(|w| w[j]).collect();
        let alone = CubicSpline::with_heuristic(&times, &column, 0.0, 0.0).unwrap();
        assert_eq!(&path.joints()[j], &alone);
    }
    let mut states = [knotpath_profiles::State::default(); 3];
    path.states_into(3.0, &mut states);
    assert!(states.iter().all(|s| s.velocity.abs() < 1e-14));

    let velocities = [[0.0; 3], [0.1, 0.2, 0.3], [0.0, -0.4, 0.2], [0.0; 3]];
    let given = ViaPointTrajectory::with_velocities(&times, &waypoints, &velocities).unwrap();
    close(given.joints()[2].velocity(1.0), 0.3, 1e-13);

    // The trajectory it holds: the same joints over the knot times, the waypoints at the
    // knots, at rest past the end.
    let trajectory = path.clone().into_trajectory();
    assert_eq!(trajectory.joints(), path.joints());
    assert_eq!((trajectory.start_time(), trajectory.end_time()), (0.0, 3.0));
    trajectory.positions_into(2.5, &mut q).unwrap();
    assert_eq!(q, waypoints[2]);
    trajectory.state_into(7.0, &mut states).unwrap();
    for (s, w) in states.iter().zip(waypoints[3]) {
        close(s.position, w, 1e-14);
        assert!(s.velocity.abs() < 1e-14);
    }
    assert!(trajectory.positions_into(0.0, &mut [0.0; 2]).is_err());
}

#[test]
fn bad_input_names_index_and_value() {
    assert_eq!(
        CubicSpline::with_velocities(&[0.0], &[0.0], &[0.0]),
        Err(SplineError::TooFewKnots {
            method: "CubicSpline",
            needed: 2,
            given: 1
        })
    );
    assert_eq!(
        CubicSpline::with_velocities(&[0.0, 1.0], &[0.0, 1.0], &[0.0]),
        Err(SplineError::LengthMismatch {
            name: "velocities",
            expected: 2,
            given: 1
        })
    );
    assert!(matches!(
        CubicSpline::with_velocities(&[0.0, 1.0], &[0.0, 1.0], &[0.0, f64::NAN]),
        Err(SplineError::NonFiniteKnot {
            name: "velocities",
            index: 1,
            ..
        })
    ));
    assert!(matches!(
        CubicSpline::with_heuristic(&[0.0, 1.0], &[0.0, 1.0], f64::INFINITY, 0.0),
        Err(SplineError::NonFinite {
            name: "start_velocity",
            ..
        })
    ));
    let ragged: [&[f64]; 3] = [&[0.0, 1.0], &[0.5, 1.0], &[1.0]];
    assert_eq!(
        ViaPointTrajectory::with_heuristic(&[0.0, 1.0, 2.0], &ragged),
        Err(SplineError::JointCountMismatch {
            index: 2,
            expected: 2,
            given: 1
        })
    );
    let empty: [&[f64]; 2] = [&[], &[]];
    assert_eq!(
        ViaPointTrajectory::with_heuristic(&[0.0, 1.0], &empty),
        Err(SplineError::NoJoints)
    );
    assert_eq!(
        ViaPointTrajectory::with_heuristic(&[0.0, 1.0, 2.0], &[[0.0], [1.0]]),
        Err(SplineError::LengthMismatch {
            name: "waypoints",
            expected: 3,
            given: 2
        })
    );
    assert_eq!(
        ViaPointTrajectory::with_heuristic(&[0.0, 0.0], &[[0.0], [1.0]]),
        Err(SplineError::UnorderedTimes {
            index: 1,
            previous: 0.0,
            value: 0.0
        })
    );
}
