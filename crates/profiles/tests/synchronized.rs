//! Multi-joint moves over one common interval.

mod common;

use common::close;
use knotpath_profiles::{
    Harmonic, Limits, Polynomial, Profile, ProfileError, State, Synchronized, Trapezoidal,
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
    let sync = Synchronized::time_optimal(0.5, &q0, &qf, &limits).unwrap();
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
    let sync = Synchronized::time_optimal(1.0, &[0.3, 0.4], &[0.3, 0.4], &limits).unwrap();
    assert_eq!(sync.end_time(), 1.0);
    assert_eq!(sync.positions(2.0).as_slice(), &[0.3, 0.4]);
}

#[test]
fn rest_to_rest_polynomials_for_all_joints() {
    let sync = Synchronized::quintic(0.0, 2.0, &[0.0, 1.0], &[1.0, -1.0]).unwrap();
    assert_eq!(sync.len(), 2);
    let mid = sync.positions(1.0);
    close(mid[0], 0.5, 1e-14);
    close(mid[1], 0.0, 1e-14);
    // Both stop at tf with zero velocity and acceleration.
    assert!(sync.velocities(2.0).iter().all(|v| v.abs() < 1e-14));
    assert!(sync.accelerations(2.0).iter().all(|a| a.abs() < 1e-13));
    let cubic = Synchronized::cubic(0.0, 2.0, &[0.0], &[1.0]).unwrap();
    close(cubic.velocities(1.0)[0], 0.75, 1e-14);
}

#[test]
fn profiles_of_different_kinds_join_when_their_intervals_agree() {
    let joints: Vec<Box<dyn Profile>> = vec![
        Box::new(Polynomial::cubic(0.0, 1.0, 0.0, 1.0, 0.0, 0.0).unwrap()),
        Box::new(Harmonic::rest_to_rest(0.0, 1.0, 0.0, 1.0).unwrap()),
    ];
    let sync = Synchronized::new(joints).unwrap();
    close(sync.positions(0.5)[1], 0.5, 1e-14);

    let mismatched = vec![
        Polynomial::cubic(0.0, 1.0, 0.0, 1.0, 0.0, 0.0).unwrap(),
        Polynomial::cubic(0.0, 1.5, 0.0, 1.0, 0.0, 0.0).unwrap(),
    ];
    assert_eq!(
        Synchronized::new(mismatched),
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
        Synchronized::cubic(0.0, 1.0, &[0.0, 1.0], &[1.0]),
        Err(ProfileError::LengthMismatch {
            expected: 2,
            given: 1,
            ..
        })
    ));
    assert!(matches!(
        Synchronized::<Trapezoidal>::new(vec![]),
        Err(ProfileError::TooFew { .. })
    ));
    assert!(matches!(
        Synchronized::time_optimal(0.0, &[0.0], &[1.0], &[]),
        Err(ProfileError::LengthMismatch {
            what: "joint limits",
            ..
        })
    ));
}
