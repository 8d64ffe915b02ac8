//! Tracking a 1 s, 6-joint trajectory at the full pulse rate (20 kHz step times, 20 001 per
//! joint), the target being <= 3 ms; and the thesis's own joint trajectory, without and
//! with a settle time.
#![allow(missing_docs)]

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use knotpath_profiles::Polynomial;
use knotpath_splines::{EndState, QuarticSpline};
use knotpath_tracking::{TrackingSettings, table_iv, track};
use std::hint::black_box;

/// Six Procedure 1 splines over [0, 1] s through 11 knots each, samples of
/// A·(1 − cos πt): with `fraction` = 0.4 each joint's peak acceleration A·π² is 0.4 of its
/// motor's limit (followed exactly), with 4 it is four times the limit (the motors lag).
fn six_splines(fraction: f64) -> Vec<QuarticSpline> {
    let times: Vec<f64> = (0..=10).map(|k| f64::from(k) * 0.1).collect();
    table_iv::thesis_motors()
        .iter()
        .map(|motor| {
            let pi = std::f64::consts::PI;
            let amplitude = fraction * motor.joint_max_acceleration() / (pi * pi);
            let values: Vec<f64> = times
                .iter()
                .map(|&t| amplitude * (1.0 - (pi * t).cos()))
                .collect();
            QuarticSpline::procedure1(&times, &values, EndState::REST, EndState::REST)
                .expect("valid knots")
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let motors = table_iv::thesis_motors();
    let recorded = TrackingSettings::default();
    let reports_only = TrackingSettings {
        record_positions: false,
        ..TrackingSettings::default()
    };
    let within = six_splines(0.4);
    let beyond = six_splines(4.0);
    c.bench_function(
        "six splines within limits, 1 s at 20 kHz, positions recorded",
        |b| b.iter(|| track(black_box(&within), &motors, &recorded).expect("tracks")),
    );
    c.bench_function(
        "six splines within limits, 1 s at 20 kHz, reports only",
        |b| b.iter(|| track(black_box(&within), &motors, &reports_only).expect("tracks")),
    );
    c.bench_function(
        "six splines beyond limits, 1 s at 20 kHz, positions recorded",
        |b| b.iter(|| track(black_box(&beyond), &motors, &recorded).expect("tracks")),
    );
    let cubics: Vec<Polynomial> = (0..6)
        .map(|j| {
            Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 0.02 * f64::from(j + 1)).expect("cubic")
        })
        .collect();
    c.bench_function("six cubics, 1 s at 20 kHz, reports only", |b| {
        b.iter(|| track(black_box(&cubics), &motors, &reports_only).expect("tracks"))
    });
    let (_, thesis) = common::thesis_trajectory();
    c.bench_function("thesis joints (Procedure 1), 0.99 s at 20 kHz", |b| {
        b.iter(|| track(black_box(&thesis), &motors, &recorded).expect("tracks"))
    });
    // With a settle time: the motors brake for their splines' rests (the look-ahead at work).
    let settling = TrackingSettings {
        settle_time: 0.5,
        ..TrackingSettings::default()
    };
    c.bench_function(
        "thesis joints (Procedure 1), 0.99 s + 0.5 s settle at 20 kHz",
        |b| b.iter(|| track(black_box(&thesis), &motors, &settling).expect("tracks")),
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
