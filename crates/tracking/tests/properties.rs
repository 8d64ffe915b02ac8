//! Property tests on random cubic and quintic moves of the PUMA joints: within the limits the
//! shaft is on the nearest step at every step time; beyond them the limits hold and are
//! reported, and the shaft never passes the move's rest by more than a step.

use knotpath_profiles::{Polynomial, Profile};
use knotpath_tracking::{StepperMotor, TrackingSettings, table_iv, track};
use proptest::prelude::*;

/// A rest-to-rest cubic or quintic over [t0, t0 + T] whose peak acceleration and speed are
/// `fraction` of the motor's joint-side limits (signed: the direction of the move).
/// Peaks per unit move h: cubic 6h/T² and 1.5h/T, quintic (10/√3)h/T² and 1.875h/T.
fn scaled_move(
    motor: &StepperMotor,
    quintic: bool,
    t0: f64,
    duration: f64,
    q0: f64,
    fraction: f64,
) -> Polynomial {
    let (peak_acceleration, peak_speed) = if quintic {
        (10.0 / 3.0_f64.sqrt(), 1.875)
    } else {
        (6.0, 1.5)
    };
    let h = fraction
        * (motor.joint_max_acceleration() * duration * duration / peak_acceleration)
            .min(motor.joint_max_speed() * duration / peak_speed);
    let tf = t0 + duration;
    if quintic {
        Polynomial::rest_to_rest_quintic(t0, tf, q0, q0 + h)
    } else {
        Polynomial::rest_to_rest_cubic(t0, tf, q0, q0 + h)
    }
    .expect("a valid move")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn feasible_moves_stay_within_half_a_step(
        joint in 0usize..6,
        quintic in any::<bool>(),
        t0 in -1.0f64..1.0,
        duration in 0.2f64..2.0,
        q0 in -3.0f64..3.0,
        fraction in -0.95f64..0.95,
    ) {
        let motor = table_iv::thesis_motors()[joint];
        let q = scaled_move(&motor, quintic, t0, duration, q0, fraction);
        let tracking = track(&[&q], &[motor], &TrackingSettings::default()).expect("tracks");
        let track = &tracking.joints[0];
        let r = motor.resolution();
        let half = 0.5 * r * (1.0 + 1e-9);
        prop_assert!(track.report.limit.is_none(), "{}", track.report);
        for (k, (&d, &c)) in track.desired.iter().zip(&track.commanded).enumerate() {
            let t = tracking.time(k);
            prop_assert_eq!(d, q.position(t));
            prop_assert!((d - c).abs() <= half, "t = {}: {} vs {}", t, d, c);
        }
        prop_assert!(track.pulses.iter().all(|p| p.count == 1));
        // A monotone move: every pulse the same way, as many as the nearest steps differ.
        let first = (q0 / r).round();
        let last = track.commanded[track.commanded.len() - 1] / r;
        prop_assert_eq!(track.report.reversals, 0);
        prop_assert!((track.report.steps as f64 - (last - first).abs()).abs() < 1e-6);
        prop_assert!((last - q.position(q.end_time()) / r).abs() <= 0.5 + 1e-9);
    }

    #[test]
    fn infeasible_moves_keep_the_limits_and_report_them(
        joint in 0usize..6,
        quintic in any::<bool>(),
        duration in 0.2f64..1.0,
        q0 in -3.0f64..3.0,
        fraction in 2.0f64..50.0,
        reverse in any::<bool>(),
    ) {
        let motor = table_iv::thesis_motors()[joint];
        let signed = if reverse { -fraction } else { fraction };
        let q = scaled_move(&motor, quintic, 0.0, duration, q0, signed);
        let settings = TrackingSettings { settle_time: 0.5, ..TrackingSettings::default() };
        let tracking = track(&[&q], &[motor], &settings).expect("tracks");
        let track = &tracking.joints[0];
        let report = &track.report;
        prop_assert!(report.limit.is_some(), "{}", report);
        prop_assert!(report.max_error > 0.5 * report.resolution);
        prop_assert!(report.peak_step_rate <= motor.max_step_rate());
        prop_assert!(track.pulses.iter().all(|p| p.count == 1));
        // Over 0.05 s windows the shaft's rate changes by at most a·window plus the
        // quantisation of two window ends (one step each).
        let dt = tracking.step_period;
        let window = 1000;
        let span = window as f64 * dt;
        let rates: Vec<f64> = track
            .commanded
            .windows(window + 1)
            .step_by(window)
            .map(|w| (w[window] - w[0]) / report.resolution / span)
            .collect();
        let allowed = motor.max_step_acceleration() * span + 2.0 / span;
        for pair in rates.windows(2) {
            prop_assert!((pair[1] - pair[0]).abs() <= allowed, "{:?} > {}", pair, allowed);
        }
        // The look-ahead: a monotone move is never passed, at any step time, by more than
        // one step beyond its rest (docs/tracking.md, section 2).
        let rest = q.position(q.end_time());
        let sense = if reverse { -1.0 } else { 1.0 };
        for (k, &c) in track.commanded.iter().enumerate() {
            prop_assert!(
                sense * (c - rest) <= report.resolution * (1.0 + 1e-9),
                "t = {}: {} steps beyond the rest",
                tracking.time(k),
                sense * (c - rest) / report.resolution
            );
        }
    }
}

/// The margin `joint_limits` asks for: rest-to-rest cubics and quintics (Horner-evaluated,
/// rounding a little more than a trapezoid) on the six PUMA motors (960 moves) at (1 − 1e-6) of the limits
/// are followed with no limit reported. Exactly at the limits some quintics show a spurious
/// acceleration limit at the peak of their deceleration (printed, not asserted: it is
/// rounding).
#[test]
fn a_margin_of_a_millionth_absorbs_the_rounding_at_the_limits() {
    let mut spurious = [0, 0];
    for (slot, fraction) in [(0, 1.0), (1, 1.0 - 1e-6)] {
        for joint in 0..6 {
            let motor = table_iv::thesis_motors()[joint];
            for i in 0..40 {
                let duration = 0.2 + 0.045 * f64::from(i);
                let q0 = -1.0 + 0.3 * f64::from(i) / 7.0;
                for quintic in [false, true] {
                    for sign in [1.0, -1.0] {
                        let q = scaled_move(&motor, quintic, 0.1, duration, q0, sign * fraction);
                        let tracking =
                            track(&[&q], &[motor], &TrackingSettings::default()).expect("tracks");
                        if tracking.joints[0].report.limit.is_some() {
                            spurious[slot] += 1;
                        }
                    }
                }
            }
        }
    }
    println!(
        "of 960 moves, {} at the limits and {} at 1 - 1e-6 showed a limit",
        spurious[0], spurious[1]
    );
    assert_eq!(spurious[1], 0);
}
