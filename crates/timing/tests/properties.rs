//! Properties over random paths and limits: the time-scaled trajectory is the path at the
//! path's own time, from its start to its end, within the limits at a rate unrelated to the
//! grid, and never faster than the straight line's closed form when the path is a line.

#![allow(clippy::unwrap_used)] // helpers of tests: a failure is the test failing

mod common;

use common::{trapezoid_duration, worst_ratios};
use knotpath_profiles::{Limits, Polynomial, Profile, Trajectory};
use knotpath_timing::{TimingOptions, time_optimal};
use proptest::prelude::*;

/// A joint path: a cubic in τ ∈ [0, 1] from q0 with the given coefficients, monotone where
/// |c1| dominates (so that it does not rest in the middle).
fn cubic(q0: f64, c1: f64, c2: f64, c3: f64) -> Polynomial {
    Polynomial::from_coefficients(0.0, 1.0, &[q0, c1, c2, c3]).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn the_scaled_path_holds_its_limits_and_its_geometry(
        q0 in -1.0..1.0_f64,
        c1 in 0.5..2.0_f64,
        c2 in -0.2..0.2_f64,
        c3 in -0.1..0.1_f64,
        d1 in 0.5..2.0_f64,
        v in 0.2..3.0_f64,
        a in 0.2..5.0_f64,
        points in 50..400_usize,
    ) {
        let path = Trajectory::new(vec![cubic(q0, c1, c2, c3), cubic(0.0, -d1, c3, c2)]).unwrap();
        let limits = [Limits { velocity: v, acceleration: a }, Limits { velocity: 1.5 * v, acceleration: 0.7 * a }];
        let options = TimingOptions { grid_points: points, ..TimingOptions::default() };
        let scaling = time_optimal(&path, &limits, &options).unwrap();
        let moving = scaling.apply(path.clone()).unwrap();
        let (vr, ar) = worst_ratios(&moving, &limits, 20_000);
        prop_assert!(vr <= 1.0 + 1e-4 && ar <= 1.0 + 1e-4, "{} {}", vr, ar);
        for j in 0..2 {
            prop_assert_eq!(moving[j].position(moving.start_time()), path[j].position(0.0));
            prop_assert_eq!(moving[j].position(moving.end_time()), path[j].position(1.0));
            prop_assert!(moving[j].velocity(moving.end_time()).abs() < 1e-9);
        }
        for k in 0..50 {
            let t = scaling.duration() * (k as f64 + 0.5) / 50.0;
            let tau = scaling.path_time(t);
            prop_assert!((0.0..=1.0).contains(&tau));
            prop_assert_eq!(moving[0].position(t), path[0].position(tau));
        }
    }

    #[test]
    fn a_line_is_never_faster_than_its_trapezoid(
        d in 0.1..3.0_f64,
        v in 0.2..3.0_f64,
        a in 0.2..5.0_f64,
        points in 20..2000_usize,
    ) {
        let path = Trajectory::new(vec![cubic(0.0, d, 0.0, 0.0)]).unwrap();
        let limits = [Limits { velocity: v, acceleration: a }];
        let options = TimingOptions { grid_points: points, ..TimingOptions::default() };
        let duration = time_optimal(&path, &limits, &options).unwrap().duration();
        let best = trapezoid_duration(d, v, a);
        prop_assert!(duration >= best * (1.0 - 1e-9), "{} < {}", duration, best);
        // At the grid's first order: within a few stages' worth of the optimum.
        prop_assert!(duration <= best * (1.0 + 4.0 / points as f64), "{} vs {}", duration, best);
    }
}
