//! Multi-joint trajectories (any intervals, or one common interval), sequences of profiles
//! end to end, and the rest-to-rest laws as one type.

mod common;

use std::f64::consts::PI;

use common::close;
use knotpath_profiles::{
    Endpoint, Harmonic, Limits, Polynomial, Profile, ProfileError, RestToRest, RestToRestLaw,
    SampleGrid, Sequence, State, Trajectory, Trapezoidal,
};

#[test]
fn every_joint_arrives_together_under_its_own_limits() {
    let q0 = [0.0, 1.0, -0.5];
    let qf = [2.0, 0.5, -0.5];
    let limits = [
        Limits {
            velocity: 1.0,
            acceleration: 2.0,
        },
        Limits {
            velocity: 0.1,
            acceleration: 1.0,
        },
        Limits {
            velocity: 1.0,
            acceleration: 1.0,
        },
    ];
    let sync = Trajectory::time_optimal(0.5, &q0, &qf, &limits).unwrap();
    // Joint 0 alone: 2/1 + 1/2 = 2.5 s; joint 1 alone: 0.5/0.1 + 0.1/1 = 5.1 s: the pace.
    close(sync.end_time(), 5.6, 1e-14);
    let end = sync.positions(5.6);
    for (got, want) in end.iter().zip(qf) {
        close(*got, want, 1e-12);
    }
    for (joint, p) in sync.joints().iter().zip(&limits) {
        assert!(joint.cruise_velocity().abs() <= p.velocity * (1.0 + 1e-12));
        assert!(joint.blend_acceleration().abs() <= p.acceleration * (1.0 + 1e-12));
    }
    // Velocities and accelerations vectors, and the allocation-free form.
    let mut buffer = [State::default(); 3];
    sync.state_into(3.0, &mut buffer).unwrap();
    for (i, s) in buffer.iter().enumerate() {
        assert_eq!(s.velocity, sync.velocities(3.0)[i]);
        assert_eq!(s.acceleration, sync.accelerations(3.0)[i]);
    }
    assert_eq!(
        sync.state_into(3.0, &mut buffer[..2]),
        Err(ProfileError::LengthMismatch {
            what: "joint state buffer",
            expected: 3,
            given: 2
        })
    );
}

#[test]
fn no_motion_is_a_zero_duration_move() {
    let limits = [Limits {
        velocity: 1.0,
        acceleration: 1.0,
    }; 2];
    let sync = Trajectory::time_optimal(1.0, &[0.3, 0.4], &[0.3, 0.4], &limits).unwrap();
    assert_eq!(sync.end_time(), 1.0);
    assert_eq!(sync.positions(2.0).as_slice(), &[0.3, 0.4]);
}

#[test]
fn rest_to_rest_polynomials_for_all_joints() {
    let sync = Trajectory::rest_to_rest_quintic(0.0, 2.0, &[0.0, 1.0], &[1.0, -1.0]).unwrap();
    assert_eq!(sync.len(), 2);
    let mid = sync.positions(1.0);
    close(mid[0], 0.5, 1e-14);
    close(mid[1], 0.0, 1e-14);
    // Both stop at tf with zero velocity and acceleration.
    assert!(sync.velocities(2.0).iter().all(|v| v.abs() < 1e-14));
    assert!(sync.accelerations(2.0).iter().all(|a| a.abs() < 1e-13));
    let cubic = Trajectory::rest_to_rest_cubic(0.0, 2.0, &[0.0], &[1.0]).unwrap();
    close(cubic.velocities(1.0)[0], 0.75, 1e-14);
}

#[test]
fn profiles_of_different_kinds_join_when_their_intervals_agree() {
    let joints: Vec<Box<dyn Profile>> = vec![
        Box::new(Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).unwrap()),
        Box::new(Harmonic::rest_to_rest(0.0, 1.0, 0.0, 1.0).unwrap()),
    ];
    let sync = Trajectory::synchronized(joints).unwrap();
    close(sync.positions(0.5)[1], 0.5, 1e-14);

    let mismatched = vec![
        Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).unwrap(),
        Polynomial::rest_to_rest_cubic(0.0, 1.5, 0.0, 1.0).unwrap(),
    ];
    assert_eq!(
        Trajectory::synchronized(mismatched),
        Err(ProfileError::IntervalMismatch {
            joint: 1,
            t0: 0.0,
            tf: 1.5,
            common_t0: 0.0,
            common_tf: 1.0
        })
    );
}

#[test]
fn bad_joint_vectors() {
    assert!(matches!(
        Trajectory::rest_to_rest_cubic(0.0, 1.0, &[0.0, 1.0], &[1.0]),
        Err(ProfileError::LengthMismatch {
            expected: 2,
            given: 1,
            ..
        })
    ));
    assert!(matches!(
        Trajectory::<Trapezoidal>::synchronized(vec![]),
        Err(ProfileError::TooFew { .. })
    ));
    assert!(matches!(
        Trajectory::time_optimal(0.0, &[0.0], &[1.0], &[]),
        Err(ProfileError::LengthMismatch {
            what: "joint limits",
            ..
        })
    ));
}

/// Joint 1: rest-to-rest cubic 0 → 1 over [0, 1], q = 3s² − 2s³ with s = t.
/// Joint 2: rest-to-rest cubic 2 → 0 over [0.5, 2], q = 2 − 2(3s² − 2s³) with s = (t − 0.5)/1.5.
fn staggered() -> Trajectory<Polynomial> {
    Trajectory::new(vec![
        Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).expect("valid"),
        Polynomial::rest_to_rest_cubic(0.5, 2.0, 2.0, 0.0).expect("valid"),
    ])
    .expect("two joints")
}

#[test]
fn joints_of_different_intervals_hold_their_ends_on_the_common_clock() {
    let trajectory = staggered();
    assert_eq!(trajectory.start_time(), 0.0);
    assert_eq!(trajectory.end_time(), 2.0);
    assert_eq!(trajectory.duration(), 2.0);
    let mut q = [0.0; 2];
    // t = 1/4: joint 1 at 3/16 − 2/64 = 5/32; joint 2 has not started and holds 2.
    trajectory.positions_into(0.25, &mut q).unwrap();
    close(q[0], 5.0 / 32.0, 1e-15);
    assert_eq!(q[1], 2.0);
    // t = 3/2: joint 1 has arrived and holds 1; joint 2 at s = 2/3: 2 − 2 · 20/27 = 14/27.
    trajectory.positions_into(1.5, &mut q).unwrap();
    assert_eq!(q[0], 1.0);
    close(q[1], 14.0 / 27.0, 1e-15);
    // A held state is the state at the joint's start, not the law continued: at rest, with
    // the cubic's start acceleration 2 · 3Δ/T² = 6 · (−2)/1.5² = −16/3.
    let mut s = [State::default(); 2];
    trajectory.state_into(0.25, &mut s).unwrap();
    assert_eq!(s[1], trajectory[1].state(0.5));
    assert_eq!(s[1].velocity, 0.0);
    close(s[1].acceleration, -16.0 / 3.0, 1e-15);
    // Joint 1's velocity 6s − 6s² at 1/4: 9/8.
    close(s[0].velocity, 9.0 / 8.0, 1e-15);
    assert_eq!(
        trajectory.positions_into(0.25, &mut [0.0; 3]),
        Err(ProfileError::LengthMismatch {
            what: "joint position buffer",
            expected: 2,
            given: 3
        })
    );
}

#[test]
fn sampling_at_a_rate_fills_the_callers_buffer_at_every_instant() {
    let trajectory = staggered();
    let grid = trajectory.sample_grid(4.0).unwrap();
    assert_eq!(grid, SampleGrid::new(0.0, 2.0, 4.0).unwrap());
    assert_eq!(grid.count(), 9);
    let mut states = [State::default(); 2];
    let mut times = Vec::new();
    for k in 0..grid.count() {
        let t = trajectory.sample_into(&grid, k, &mut states).unwrap();
        times.push(t);
        for (state, joint) in states.iter().zip(&trajectory) {
            assert_eq!(*state, joint.state(t));
        }
    }
    assert_eq!(times, [0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0]);
    // The last sample is the end: both joints at their goals.
    assert_eq!((states[0].position, states[1].position), (1.0, 0.0));
    assert!(matches!(
        trajectory.sample_into(&grid, 0, &mut []),
        Err(ProfileError::LengthMismatch { expected: 2, .. })
    ));
    assert!(matches!(
        trajectory.sample_grid(f64::NAN),
        Err(ProfileError::NonFinite { .. })
    ));
}

#[test]
fn a_trajectory_boxes_indexes_and_iterates_its_joints() {
    let typed = staggered();
    let boxed: Trajectory = typed.clone().into_boxed();
    assert_eq!(boxed.len(), 2);
    assert_eq!(
        (boxed.start_time(), boxed.end_time()),
        (typed.start_time(), typed.end_time())
    );
    for t in [-1.0, 0.3, 0.9, 1.7, 5.0] {
        for j in 0..2 {
            assert_eq!(boxed[j].state(t), typed[j].state(t));
        }
    }
    assert_eq!(typed.iter().count(), 2);
    assert_eq!(typed.clone().into_iter().count(), 2);
    assert_eq!(typed.clone().into_joints(), typed.joints());
    assert!(!typed.is_empty());
    assert!(matches!(
        Trajectory::<Polynomial>::new(vec![]),
        Err(ProfileError::TooFew {
            needed: 1,
            given: 0,
            ..
        })
    ));
}

fn law(kind: RestToRest, (t0, tf): (f64, f64), (q0, qf): (f64, f64)) -> RestToRestLaw {
    RestToRestLaw::new(kind, t0, tf, q0, qf).expect("valid law")
}

#[test]
fn stops_hold_each_waypoint_and_rest_there() {
    let a = law(RestToRest::Quintic, (0.0, 1.0), (0.0, 1.0));
    let b = law(RestToRest::Cubic, (1.0, 3.0), (1.0, -1.0));
    let stops = Sequence::new(vec![a, b]).unwrap();
    // Quintic midpoint is exactly half way; the cubic's midpoint likewise.
    assert_eq!(stops.position(0.5), 0.5);
    assert!((stops.position(2.0) - 0.0).abs() < 1e-15);
    for t in [0.0, 1.0, 3.0] {
        assert!(stops.velocity(t).abs() < 1e-15, "velocity at {t}");
    }
    assert_eq!(stops.position(-1.0), 0.0);
    assert_eq!(stops.position(4.0), -1.0);
    assert_eq!((stops.start_time(), stops.end_time()), (0.0, 3.0));
    assert_eq!(stops.len(), 2);
}

#[test]
fn at_a_joint_between_segments_the_later_one_holds() {
    // The first ends moving at 4 (from 0 at rest to 2 in 1 s), the second starts at rest.
    let moving = Polynomial::cubic(0.0, 1.0, Endpoint::rest(0.0), Endpoint::new(2.0, 4.0)).unwrap();
    let resting = Polynomial::rest_to_rest_cubic(1.0, 2.0, 2.0, 3.0).unwrap();
    // The first is q = 2t² exactly: c2 = (3·2 − 4)/1 = 2, c3 = (−4 + 4)/1 = 0.
    assert_eq!(moving.coefficients(), &[0.0, 0.0, 2.0, 0.0]);
    let sequence = Sequence::new(vec![moving, resting]).unwrap();
    close(sequence.velocity(1.0 - 1e-9), 4.0 * (1.0 - 1e-9), 1e-15);
    assert_eq!(sequence.velocity(1.0), 0.0);
    assert_eq!(sequence.position(1.0), 2.0);
    assert_eq!(sequence.state(0.5).position, 0.5);
    assert!(sequence.position(f64::NAN).is_nan());
    // Before the start: the first segment's start, at rest with acceleration 2 c2 = 4.
    assert_eq!(
        sequence.state(-3.0),
        State {
            position: 0.0,
            velocity: 0.0,
            acceleration: 4.0,
            jerk: 0.0
        }
    );
}

#[test]
fn segments_must_follow_each_other_exactly() {
    let one = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).unwrap();
    let two = Polynomial::rest_to_rest_cubic(1.0, 1.5, 1.0, 0.0).unwrap();
    let gap = Polynomial::rest_to_rest_cubic(1.5, 2.0, 1.0, 0.0).unwrap();
    assert_eq!(
        Sequence::new(vec![one, two, one]),
        Err(ProfileError::NotConsecutive {
            index: 2,
            start: 0.0,
            previous_end: 1.5
        })
    );
    assert_eq!(
        Sequence::new(vec![one, gap]).unwrap_err().to_string(),
        "segments[1] starts at 1.5, not where segments[0] ends (1)"
    );
    assert!(matches!(
        Sequence::<Polynomial>::new(vec![]),
        Err(ProfileError::TooFew { given: 0, .. })
    ));
}

#[test]
fn trapezoidal_blend_is_a_fraction_of_the_duration() {
    let law = law(
        RestToRest::Trapezoidal {
            blend_fraction: 0.25,
        },
        (0.0, 2.0),
        (0.0, 1.0),
    );
    // Blend 0.5 s of 2 s: cruise velocity 1 / (2 − 0.5).
    assert!((law.velocity(1.0) - 1.0 / 1.5).abs() < 1e-15);
}

/// Each kind from 0 to 1 over [1, 3]: half way at the middle, at rest at both ends, and its
/// textbook peak velocity there (Δ = 1, T = 2): cubic 3Δ/2T, quintic 15Δ/8T, harmonic
/// πΔ/2T, cycloid 2Δ/T, trapezoidal with blend T/4: Δ/(T − T/4).
#[test]
fn every_kind_is_the_textbook_rest_to_rest_law() {
    for (kind, peak) in [
        (RestToRest::Cubic, 0.75),
        (RestToRest::Quintic, 0.9375),
        (RestToRest::Harmonic, PI / 4.0),
        (RestToRest::Cycloid, 1.0),
        (
            RestToRest::Trapezoidal {
                blend_fraction: 0.25,
            },
            1.0 / 1.5,
        ),
    ] {
        let q = kind.law(1.0, 3.0, 0.0, 1.0).unwrap();
        assert_eq!((q.start_time(), q.end_time()), (1.0, 3.0));
        close(q.position(2.0), 0.5, 1e-15);
        close(q.velocity(2.0), peak, 1e-14);
        for t in [1.0, 3.0] {
            assert!(q.velocity(t).abs() < 1e-15, "{kind:?} at {t}");
        }
        close(q.position(3.0), 1.0, 1e-15);
        assert_eq!(q.position(2.0), q.state(2.0).position);
    }
}

#[test]
fn bad_rest_to_rest_laws_name_the_value() {
    assert_eq!(
        RestToRest::Cubic.law(1.0, 1.0, 0.0, 1.0),
        Err(ProfileError::EmptyInterval { t0: 1.0, tf: 1.0 })
    );
    assert_eq!(
        RestToRest::Trapezoidal {
            blend_fraction: 0.75
        }
        .law(0.0, 2.0, 0.0, 1.0),
        Err(ProfileError::BlendTooLong {
            blend: 1.5,
            max: 1.0
        })
    );
    assert!(matches!(
        RestToRest::Trapezoidal {
            blend_fraction: 0.0
        }
        .law(0.0, 2.0, 0.0, 1.0),
        Err(ProfileError::NotPositive { .. })
    ));
    assert!(matches!(
        RestToRest::Harmonic.law(0.0, 1.0, f64::NAN, 1.0),
        Err(ProfileError::NonFinite { name: "q0", .. })
    ));
}
