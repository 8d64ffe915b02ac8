//! Bad input and infeasible problems: a typed error naming the value.

#![allow(clippy::unwrap_used)] // helpers of tests: a failure is the test failing

mod common;

use common::Warped;
use knotpath_profiles::{Limits, Polynomial, Trajectory};
use knotpath_timing::{TimingError, TimingOptions, time_optimal};

fn line() -> Trajectory<Polynomial> {
    Trajectory::new(vec![
        Polynomial::from_coefficients(0.0, 1.0, &[0.0, 1.0]).unwrap(),
        Polynomial::from_coefficients(0.0, 1.0, &[0.0, -2.0]).unwrap(),
    ])
    .unwrap()
}

const OK: Limits = Limits {
    velocity: 1.0,
    acceleration: 1.0,
};

#[test]
fn limits_must_be_positive_and_finite_one_per_joint() {
    for (bad, what) in [
        (0.0, "velocity"),
        (-1.0, "velocity"),
        (f64::NAN, "velocity"),
        (f64::INFINITY, "velocity"),
    ] {
        let limits = [
            OK,
            Limits {
                velocity: bad,
                acceleration: 1.0,
            },
        ];
        let e = time_optimal(&line(), &limits, &TimingOptions::default()).unwrap_err();
        assert!(
            matches!(e, TimingError::BadLimit { joint: 1, what: w, value } if w == what && (value.is_nan() || value == bad)),
            "{e:?}"
        );
        assert!(e.to_string().contains("joint 2's velocity limit"), "{e}");
    }
    let limits = [
        OK,
        Limits {
            velocity: 1.0,
            acceleration: -3.0,
        },
    ];
    let e = time_optimal(&line(), &limits, &TimingOptions::default()).unwrap_err();
    assert_eq!(
        e,
        TimingError::BadLimit {
            joint: 1,
            what: "acceleration",
            value: -3.0
        }
    );
    let e = time_optimal(&line(), &[OK], &TimingOptions::default()).unwrap_err();
    assert!(matches!(
        e,
        TimingError::LengthMismatch {
            given: 1,
            joints: 2,
            ..
        }
    ));
}

#[test]
fn options_are_checked() {
    let limits = [OK; 2];
    for points in [0, 1, knotpath_timing::MAX_GRID_POINTS + 1] {
        let o = TimingOptions {
            grid_points: points,
            ..TimingOptions::default()
        };
        let e = time_optimal(&line(), &limits, &o).unwrap_err();
        assert!(matches!(e, TimingError::GridPoints { points: p, .. } if p == points));
    }
    let o = TimingOptions {
        check_samples: knotpath_timing::MAX_CHECK_SAMPLES + 1,
        ..TimingOptions::default()
    };
    assert!(matches!(
        time_optimal(&line(), &limits, &o).unwrap_err(),
        TimingError::CheckSamples { .. }
    ));
    let o = TimingOptions {
        start_rate: -0.5,
        ..TimingOptions::default()
    };
    assert_eq!(
        time_optimal(&line(), &limits, &o).unwrap_err(),
        TimingError::Negative {
            what: "the start rate",
            value: -0.5
        }
    );
    let o = TimingOptions {
        end_rate: f64::INFINITY,
        ..TimingOptions::default()
    };
    assert!(matches!(
        time_optimal(&line(), &limits, &o).unwrap_err(),
        TimingError::NonFinite { .. }
    ));
    let o = TimingOptions {
        jerk_limits: Some(vec![1.0, 0.0]),
        ..TimingOptions::default()
    };
    assert!(matches!(
        time_optimal(&line(), &limits, &o).unwrap_err(),
        TimingError::BadLimit {
            joint: 1,
            what: "jerk",
            ..
        }
    ));
    let o = TimingOptions {
        jerk_limits: Some(vec![1.0, 1.0]),
        start_rate: 0.1,
        ..TimingOptions::default()
    };
    assert!(matches!(
        time_optimal(&line(), &limits, &o).unwrap_err(),
        TimingError::SmoothingNeedsRest { .. }
    ));
}

/// One joint that goes out and comes back: q(s) = sin(πs), whose rate vanishes at s = 1/2
/// (a cusp of the path in joint space).
#[test]
fn a_path_that_stands_still_in_the_middle_is_refused() {
    let out_and_back = Trajectory::new(vec![
        Polynomial::from_coefficients(0.0, 1.0, &[0.0, 4.0, -4.0]).unwrap(),
    ])
    .unwrap();
    let e = time_optimal(&out_and_back, &[OK], &TimingOptions::default()).unwrap_err();
    let TimingError::PathRests { s, speed, .. } = e else {
        panic!("{e:?}")
    };
    assert!((s - 0.5).abs() < 1e-9, "{s}");
    assert!(speed < 1e-9, "{speed}");
    // Two joints at rest together at s = 0.3, between grid points.
    let rest = |c: f64| {
        // q = c·(s − 0.3)³ + 0: q′ = 3c(s − 0.3)², zero at 0.3 only.
        Polynomial::from_coefficients(0.0, 1.0, &[-0.027 * c, 0.27 * c, -0.9 * c, c]).unwrap()
    };
    let both = Trajectory::new(vec![rest(1.0), rest(-2.0)]).unwrap();
    let o = TimingOptions {
        grid_points: 100,
        ..TimingOptions::default()
    };
    let e = time_optimal(&both, &[OK; 2], &o).unwrap_err();
    let TimingError::PathRests { s, .. } = e else {
        panic!("{e:?}")
    };
    assert!((s - 0.3).abs() < 1e-4, "{s}");
    assert!(e.to_string().contains("stands still"), "{e}");
    // A path that never moves.
    let still = Trajectory::new(vec![
        Polynomial::from_coefficients(0.0, 1.0, &[1.0]).unwrap(),
    ])
    .unwrap();
    assert!(matches!(
        time_optimal(&still, &[OK], &TimingOptions::default()).unwrap_err(),
        TimingError::PathRests { .. }
    ));
    // Rest at the ends is no rest in the middle.
    let ends = Trajectory::new(vec![
        Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).unwrap(),
    ])
    .unwrap();
    assert!(time_optimal(&ends, &[OK], &TimingOptions::default()).is_ok());
}

#[test]
fn a_start_faster_than_the_limits_allow_is_refused_with_the_largest_that_is_not() {
    let path = Trajectory::new(vec![Warped {
        q0: 0.0,
        d: 1.0,
        c: 0.0,
    }])
    .unwrap();
    // The line allows at most 1 rad/s: a pace of 1 of a path that moves 1 rad per unit of
    // its clock. From 0.9 it can still stop within 1 rad at 1 rad/s²; from 1.5 never.
    let o = TimingOptions {
        start_rate: 1.5,
        ..TimingOptions::default()
    };
    let e = time_optimal(&path, &[OK], &o).unwrap_err();
    let TimingError::InfeasibleStart { rate, max, .. } = e else {
        panic!("{e:?}")
    };
    assert_eq!(rate, 1.5);
    assert!((max - 1.0).abs() < 1e-9, "{max}");
    let o = TimingOptions {
        start_rate: 0.9,
        ..TimingOptions::default()
    };
    assert!(time_optimal(&path, &[OK], &o).is_ok());
    // Too fast to stop: 1 rad/s needs 0.5 rad to stop at 1 rad/s²; at 0.2 rad/s² it needs 2.5.
    let weak = Limits {
        velocity: 1.0,
        acceleration: 0.2,
    };
    let o = TimingOptions {
        start_rate: 1.0,
        ..TimingOptions::default()
    };
    let e = time_optimal(&path, &[weak], &o).unwrap_err();
    let TimingError::InfeasibleStart { max, .. } = e else {
        panic!("{e:?}")
    };
    // The most from which 1 rad stops at 0.2 rad/s²: √(2·0.2·1).
    assert!((max - (0.4_f64).sqrt()).abs() < 1e-9, "{max}");
    let o = TimingOptions {
        end_rate: 1.2,
        ..TimingOptions::default()
    };
    assert!(matches!(
        time_optimal(&path, &[OK], &o).unwrap_err(),
        TimingError::InfeasibleEnd { .. }
    ));
}

/// A profile of fixed span whose values may be NaN.
#[derive(Debug, Clone)]
struct Odd {
    end: f64,
    value: f64,
}

impl knotpath_profiles::Profile for Odd {
    fn start_time(&self) -> f64 {
        1.0
    }
    fn end_time(&self) -> f64 {
        self.end
    }
    fn state(&self, t: f64) -> knotpath_profiles::State {
        knotpath_profiles::State {
            position: self.value * t,
            velocity: self.value,
            acceleration: 0.0,
            jerk: 0.0,
        }
    }
}

#[test]
fn a_path_of_no_span_or_not_finite_is_refused() {
    let point = Trajectory::new(vec![Odd {
        end: 1.0,
        value: 1.0,
    }])
    .unwrap();
    assert_eq!(
        time_optimal(&point, &[OK], &TimingOptions::default()).unwrap_err(),
        TimingError::EmptyPath {
            start: 1.0,
            end: 1.0
        }
    );
    let nan = Trajectory::new(vec![Odd {
        end: 2.0,
        value: f64::NAN,
    }])
    .unwrap();
    assert!(matches!(
        time_optimal(&nan, &[OK], &TimingOptions::default()).unwrap_err(),
        TimingError::NonFinitePath { joint: 0, .. }
    ));
}
