//! Property tests on random knots: every method interpolates, is continuous to its order,
//! meets its end states, and samples the same with the cursor as with binary search.

mod common;

use common::*;
use knotpath_profiles::Profile;
use knotpath_splines::{
    CubicBoundary, CubicSpline, EndState, InterpolatingCubic, POSITION_GROWTH_RATIO_THRESHOLD,
    QuarticSpline, QuinticSpline, VELOCITY_GROWTH_RATIO_THRESHOLD,
};
use proptest::prelude::*;

/// Knot times from intervals in [0.2, 1] s (ratios up to 5, on both sides of 1.5616 and of
/// 7/3) and values in [−3, 3] rad, 3 to 24 knots.
fn knots() -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    (3usize..=24).prop_flat_map(|n| {
        (
            proptest::collection::vec(0.2f64..1.0, n - 1),
            proptest::collection::vec(-3.0f64..3.0, n),
            -5.0f64..5.0,
        )
            .prop_map(|(intervals, values, t0)| {
                let mut times = vec![t0];
                for h in intervals {
                    let last = times[times.len() - 1];
                    times.push(last + h);
                }
                (times, values)
            })
    })
}

fn end_state() -> impl Strategy<Value = EndState> {
    (-2.0f64..2.0, -4.0f64..4.0).prop_map(|(v, a)| EndState::new(v, a))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn quartics_are_c2_interpolate_and_meet_the_end_states(
        (t, y) in knots(), start in end_state(), second in end_state(), end in end_state()
    ) {
        let splines = [
            QuarticSpline::procedure1(&t, &y, start, end).expect("valid knots"),
            QuarticSpline::procedure2(&t, &y, start, end).expect("valid knots"),
            QuarticSpline::chang(&t, &y, start, second, end).expect("valid knots"),
        ];
        for q in &splines {
            assert_continuous(q.piecewise(), 2, 1e-9);
            assert_interpolates(q, &t, &y, 1e-9);
            assert_end_states(q.piecewise(), start, end, 1e-9);
            let s = q.stability();
            prop_assert_eq!(s.flagged(), s.max_ratio > POSITION_GROWTH_RATIO_THRESHOLD);
            prop_assert_eq!(
                s.velocity.exceeds_threshold,
                s.max_ratio > VELOCITY_GROWTH_RATIO_THRESHOLD
            );
            // Velocity flagged implies position flagged: 1.5616 < 7/3.
            prop_assert!(!s.velocity.exceeds_threshold || s.flagged());
            prop_assert!(q.chord_deviation().total >= 0.0);
        }
    }

    #[test]
    fn quintic_reference_is_c4_and_meets_the_end_states(
        (t, y) in knots(), start in end_state(), end in end_state()
    ) {
        let q = QuinticSpline::clamped(&t, &y, start, end).expect("valid knots");
        assert_continuous(q.piecewise(), 4, 1e-9);
        assert_interpolates(&q, &t, &y, 1e-9);
        assert_end_states(q.piecewise(), start, end, 1e-9);
    }

    #[test]
    fn cubics_are_c1_and_interpolate((t, y) in knots(), v0 in -2.0f64..2.0, vf in -2.0f64..2.0) {
        let q = CubicSpline::with_heuristic(&t, &y, v0, vf).expect("valid knots");
        assert_continuous(q.piecewise(), 1, 1e-9);
        assert_interpolates(&q, &t, &y, 1e-12);
        close(q.velocity(t[0]), v0, 1e-12);
        close(q.velocity(t[t.len() - 1]), vf, 1e-12);
    }

    #[test]
    fn interpolating_cubics_are_c2_interpolate_and_meet_their_boundary(
        (t, y) in knots(), v0 in -2.0f64..2.0, vf in -2.0f64..2.0
    ) {
        let n = t.len();
        for boundary in [
            CubicBoundary::NotAKnot,
            CubicBoundary::Natural,
            CubicBoundary::Clamped { start: v0, end: vf },
        ] {
            let q = InterpolatingCubic::new(&t, &y, boundary).expect("valid knots");
            let p = q.piecewise();
            assert_interpolates(&q, &t, &y, 1e-12);
            // C²: no jump of q, q′, q″ at any knot, relative to each one's scale.
            let jumps = p.continuity();
            for (k, jump) in [jumps.position, jumps.velocity, jumps.acceleration]
                .iter()
                .enumerate()
            {
                prop_assert!(
                    jump.value.abs() <= 1e-12 * derivative_scale(p, k),
                    "{boundary:?}: derivative {k} jumps by {} at t = {}", jump.value, jump.time
                );
            }
            let (t0, tf) = (t[0], t[n - 1]);
            match boundary {
                CubicBoundary::NotAKnot => {
                    // No jerk jump at the second and second-last knots (n ≥ 4; three knots
                    // are one parabola, jerk zero).
                    let jerk_scale = derivative_scale(p, 3);
                    for i in [1, n - 2] {
                        let jump = q.jerk(t[i]) - q.jerk(0.5 * (t[i - 1] + t[i]));
                        prop_assert!(
                            jump.abs() <= 1e-12 * jerk_scale,
                            "jerk jumps by {jump} at knot {i} (scale {jerk_scale})"
                        );
                    }
                }
                CubicBoundary::Natural => {
                    let scale = derivative_scale(p, 2);
                    prop_assert!(q.acceleration(t0).abs() <= 1e-12 * scale);
                    prop_assert!(q.acceleration(tf).abs() <= 1e-12 * scale);
                }
                CubicBoundary::Clamped { start, end } => {
                    let scale = derivative_scale(p, 1);
                    prop_assert!((q.velocity(t0) - start).abs() <= 1e-12 * scale);
                    prop_assert!((q.velocity(tf) - end).abs() <= 1e-12 * scale);
                }
            }
        }
    }

    #[test]
    fn cursor_samples_like_binary_search((t, y) in knots(), seed in any::<u64>()) {
        let q = QuarticSpline::procedure1(&t, &y, EndState::REST, EndState::REST).expect("valid knots");
        let (t0, tf) = (t[0], t[t.len() - 1]);
        let mut rng = Lcg::new(seed);
        let mut cursor = q.cursor();
        let mut x = t0 - 0.1;
        for _ in 0..200 {
            // Mostly forward, sometimes back.
            x += rng.uniform(-0.05, 0.2) * (tf - t0) / 10.0;
            prop_assert_eq!(cursor.state(x), q.state(x));
            prop_assert_eq!(cursor.position(x), q.state(x).position);
        }
    }
}
