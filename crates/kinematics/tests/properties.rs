//! Property tests (proptest) of the round trips: forward then inverse in the same
//! configuration returns the target, for every arm, and the two PUMA models agree under the
//! documented joint mapping. The seeded sweeps of 10,000 cases live in the arms' own test
//! files; these let proptest hunt for a counterexample and shrink it.

mod common;

use std::f64::consts::PI;

use common::{joints_distance, pose_error};
use knotpath_kinematics::mapping::{thesis_dimensions, thesis_to_dh};
use knotpath_kinematics::{Arm, Planar2R, Puma560, Puma560Dh, Puma560DhDimensions, Sir1};
use proptest::prelude::*;

fn angle() -> impl Strategy<Value = f64> {
    -PI..PI
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2_000))]

    #[test]
    fn puma_dh_round_trip(q in proptest::array::uniform6(angle())) {
        let arm = Puma560Dh::new(Puma560DhDimensions::CLASSIC).unwrap();
        let pose = arm.forward(&q);
        let back = arm.inverse(&pose, arm.configuration(&q)).unwrap();
        let (dp, dr) = pose_error(&arm.forward(&back), &pose);
        prop_assert!(dp <= 1e-9 && dr <= 1e-9, "{dp:e} m {dr:e} rad");
        prop_assert_eq!(arm.configuration(&back), arm.configuration(&q));
    }

    #[test]
    fn puma_thesis_round_trip(q in proptest::array::uniform6(angle())) {
        let arm = Puma560::new(knotpath_kinematics::Puma560Dimensions::standard()).unwrap();
        let pose = arm.forward(&q);
        let back = arm.inverse(&pose, arm.configuration(&q)).unwrap();
        let (dp, dr) = pose_error(&arm.forward(&back), &pose);
        prop_assert!(dp <= 1e-9 && dr <= 1e-9, "{dp:e} m {dr:e} rad");
        prop_assert_eq!(arm.configuration(&back), arm.configuration(&q));
    }

    #[test]
    fn puma_models_agree(q in proptest::array::uniform6(angle())) {
        let dh = Puma560Dh::new(Puma560DhDimensions::CLASSIC).unwrap();
        let thesis = Puma560::new(thesis_dimensions(&Puma560DhDimensions::CLASSIC)).unwrap();
        let (dp, dr) = pose_error(&thesis.forward(&q), &dh.forward(&thesis_to_dh(&q)));
        prop_assert!(dp <= 1e-12 && dr <= 1e-12, "{dp:e} m {dr:e} rad");
    }

    #[test]
    fn sir1_round_trip(q in proptest::array::uniform3(angle())) {
        let arm = Sir1::paper();
        let tip = arm.forward(&q);
        let back = arm.inverse(&tip, arm.configuration(&q)).unwrap();
        prop_assert!((arm.forward(&back) - tip).norm() <= 1e-9);
        prop_assert!(joints_distance(&back, &q) < 1e-9);
    }

    #[test]
    fn planar_round_trip(q in proptest::array::uniform2(angle()), l1 in 0.1..2.0f64, l2 in 0.1..2.0f64) {
        let arm = Planar2R::new(l1, l2).unwrap();
        let tip = arm.forward(&q);
        let back = arm.inverse(&tip, arm.configuration(&q)).unwrap();
        prop_assert!((arm.forward(&back) - tip).norm() <= 1e-9);
    }
}
