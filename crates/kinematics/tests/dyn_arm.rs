//! Every arm as a `dyn DynArm`: the tool pose of a joint slice is the arm's own forward
//! kinematics (the PUMA's flange pose, the SIR-1's tip frame, the 2R's tip in z = 0 turned by
//! θ1 + θ2, each computed here from its formula), and a slice of the wrong length or an angle
//! outside the limits is an error naming it.

use knotpath_kinematics::{
    DynArm, KinematicsError, Planar2R, Puma560, Puma560Dh, Sir1, joint_vector,
};
use nalgebra::Vector3;

#[test]
fn one_tool_pose_for_every_arm() {
    let planar = Planar2R::new(0.7, 0.4).expect("arm");
    let arms: Vec<(Box<dyn DynArm>, Vec<f64>)> = vec![
        (Box::new(planar), vec![0.3, -1.1]),
        (Box::new(Sir1::paper()), vec![0.2, 0.5, -0.9]),
        (
            Box::new(Puma560Dh::classic()),
            vec![0.3, 0.9, -2.1, 0.4, 0.7, -0.2],
        ),
        (
            Box::new(Puma560::standard()),
            vec![0.3, 0.9, -2.1, 0.4, 0.7, -0.2],
        ),
    ];
    // The 2R by its formula: (l1 c1 + l2 c12, l1 s1 + l2 s12, 0), turned by q1 + q2 about z.
    let (q1, q2) = (0.3_f64, -1.1_f64);
    let pose = arms[0].0.tool_pose_of(&arms[0].1).expect("pose");
    let expected = Vector3::new(
        0.7 * q1.cos() + 0.4 * (q1 + q2).cos(),
        0.7 * q1.sin() + 0.4 * (q1 + q2).sin(),
        0.0,
    );
    assert!((pose.translation.vector - expected).norm() < 1e-15);
    let x = pose.rotation * Vector3::x();
    assert!((x - Vector3::new((q1 + q2).cos(), (q1 + q2).sin(), 0.0)).norm() < 1e-15);
    // The SIR-1: its tip frame's x along the forearm, from the tip back to the elbow.
    let sir1 = Sir1::paper();
    let q = [0.2, 0.5, -0.9];
    let frame = arms[1].0.tool_pose_of(&q).expect("pose");
    let joints = sir1.joint_positions(&q);
    let forearm = (joints.tip - joints.elbow).normalize();
    assert!((frame.rotation * Vector3::x() - forearm).norm() < 1e-14);
    assert!((frame.translation.vector - joints.tip.coords).norm() < 1e-15);
    // The PUMAs: the flange pose, as their own forward kinematics.
    let q6 = [0.3, 0.9, -2.1, 0.4, 0.7, -0.2];
    let dh = Puma560Dh::classic().forward(&q6);
    assert_eq!(arms[2].0.tool_pose_of(&q6).expect("pose"), dh);
    let thesis = Puma560::standard().forward(&q6);
    assert_eq!(arms[3].0.tool_pose_of(&q6).expect("pose"), thesis);

    for (arm, q) in &arms {
        assert_eq!(arm.joint_count(), q.len());
        assert_eq!(arm.joint_limits().len(), q.len());
        assert!(arm.check_joint_values(q).is_ok());
        let short = &q[..q.len() - 1];
        assert_eq!(
            arm.tool_pose_of(short),
            Err(KinematicsError::JointCount {
                expected: q.len(),
                given: q.len() - 1
            })
        );
        assert!(arm.singularity_margins_of(short).is_err());
        let mut far = q.clone();
        far[0] = 1e3;
        assert!(matches!(
            arm.check_joint_values(&far),
            Err(KinematicsError::OutOfLimits { joint: 0, .. })
        ));
    }
    assert!(arms[2].0.orients_tool() && arms[3].0.orients_tool());
    assert!(!arms[0].0.orients_tool() && !arms[1].0.orients_tool());
    assert!(joint_vector::<Planar2R>(&[1.0, 2.0, 3.0]).is_err());
}
