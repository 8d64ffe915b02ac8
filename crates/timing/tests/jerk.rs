//! The jerk report and the smoothing that bounds it, checked on the trajectory itself.

#![allow(clippy::unwrap_used)] // helpers of tests: a failure is the test failing

mod common;

use common::worst_ratios;
use knotpath_profiles::{Profile, Trajectory};
use knotpath_timing::{TimingOptions, time_optimal};

use common::{TWO_LIMITS as LIMITS, two_warped as path};

/// The largest |Δq̈/Δt| of each joint over steps of `h` across the whole motion: a jerk
/// measured from the accelerations alone.
fn measured_jerk<P: Profile>(moving: &Trajectory<P>, h: f64) -> Vec<f64> {
    let mut peak = vec![0.0_f64; moving.len()];
    let mut t = moving.start_time();
    while t + h <= moving.end_time() {
        for (j, p) in moving.iter().enumerate() {
            let jerk = (p.acceleration(t + h) - p.acceleration(t)) / h;
            peak[j] = peak[j].max(jerk.abs());
        }
        t += h;
    }
    peak
}

#[test]
fn the_plain_law_reports_its_acceleration_steps() {
    let scaling = time_optimal(&path(), &LIMITS, &TimingOptions::default()).unwrap();
    let jerk = &scaling.report().jerk;
    assert!(jerk.smoothing.is_none());
    // Bang-bang: somewhere the acceleration jumps by a good part of its range.
    assert!(jerk.acceleration_steps[0] > 0.5, "{jerk:?}");
    let moving = scaling.apply(path()).unwrap();
    let h = 1e-4;
    let measured = measured_jerk(&moving, h);
    // A step of Δq̈ over one difference reads as Δq̈/h.
    assert!(
        measured[0] > 0.5 * jerk.acceleration_steps[0] / h / 2.0,
        "{measured:?}"
    );
}

#[test]
fn a_jerk_limit_is_met_on_the_trajectory_within_the_limits() {
    let plain = time_optimal(&path(), &LIMITS, &TimingOptions::default()).unwrap();
    let limits_j = vec![20.0, 40.0];
    let o = TimingOptions {
        jerk_limits: Some(limits_j.clone()),
        ..TimingOptions::default()
    };
    let smooth = time_optimal(&path(), &LIMITS, &o).unwrap();
    let report = smooth.report();
    let smoothing = report.jerk.smoothing.unwrap();
    eprintln!(
        "plain {} s, smoothed {} s (window {} s, stretch {}), peak jerk {:?}",
        plain.duration(),
        smooth.duration(),
        smoothing.window,
        smoothing.stretch,
        report.jerk.peak
    );
    assert!(smooth.duration() > plain.duration());
    assert_eq!(report.optimal_duration, plain.duration());
    let moving = smooth.apply(path()).unwrap();
    let measured = measured_jerk(&moving, 1e-4);
    for (m, l) in measured.iter().zip(&limits_j) {
        assert!(*m <= l * (1.0 + 1e-3), "{measured:?}");
    }
    let (v, a) = worst_ratios(&moving, &LIMITS, 100_000);
    assert!(v <= 1.0 + 1e-6 && a <= 1.0 + 1e-6, "{v} {a}");
    // Still from rest to rest, and the whole path.
    let start = moving[0].state(moving.start_time());
    let end = moving[1].state(moving.end_time());
    assert_eq!((start.velocity, start.acceleration), (0.0, 0.0));
    assert!(end.velocity.abs() < 1e-12);
    assert!((moving[1].position(moving.end_time()) + 1.0).abs() < 1e-12);
}
