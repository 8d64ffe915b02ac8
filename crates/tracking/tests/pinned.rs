//! The tracker's outputs pinned bit for bit: every pulse (time, direction, count), the
//! recorded positions and every report number, for the thesis case and a spread of other
//! cases (other motors, several pulses per step time, a moving start, look-ahead settings,
//! positions recorded or not). A faster tracker must give the same results, not results
//! equal "beyond rounding".
//!
//! The expected digests, tests/data/pinned.txt, were written by this test
//! (`KNOTPATH_PIN_UPDATE=1 cargo test -p knotpath-tracking --test pinned`) from the tracker as
//! it was before its speed-up of issue 23; a plain run compares against them.

mod common;

use knotpath_profiles::Polynomial;
use knotpath_splines::{EndState, QuarticSpline};
use knotpath_tracking::{
    Direction, MotorStart, StepperMotor, Tracking, TrackingSettings, table_iv, track,
};
use std::fmt::Write;

/// FNV-1a, 64 bits: a digest with no dependency.
struct Digest(u64);

impl Digest {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }

    fn bytes(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }

    fn f64(&mut self, x: f64) {
        self.bytes(&x.to_bits().to_le_bytes());
    }
}

/// One line per joint: the pulse count and digest, the positions' digest and the report
/// (Debug prints every f64 to the shortest string that reads back to it: full precision).
fn describe(name: &str, tracking: &Tracking) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{name}: {} step times, start {:?}, period {:?}",
        tracking.step_times, tracking.start_time, tracking.step_period
    );
    for (j, joint) in tracking.joints.iter().enumerate() {
        let mut pulses = Digest::new();
        for p in &joint.pulses {
            pulses.f64(p.time);
            pulses.bytes(&[u8::from(p.direction == Direction::Forward)]);
            pulses.bytes(&p.count.to_le_bytes());
        }
        let mut positions = Digest::new();
        for (d, c) in joint.desired.iter().zip(&joint.commanded) {
            positions.f64(*d);
            positions.f64(*c);
        }
        let _ = writeln!(
            out,
            "  joint {j}: {} pulses {:016x}; {} positions {:016x}; {:?}",
            joint.pulses.len(),
            pulses.0,
            joint.desired.len(),
            positions.0,
            joint.report
        );
    }
    out
}

/// Six Procedure 1 splines over [0, 1] s like the bench's: A·(1 − cos πt) with a peak
/// acceleration of `fraction` of each motor's limit.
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

fn all_cases() -> String {
    let (_, thesis) = common::thesis_trajectory();
    let motors = table_iv::thesis_motors();
    let default = TrackingSettings::default();
    let mut out = String::new();
    let mut case = |name: &str, tracking: Tracking| out.push_str(&describe(name, &tracking));
    let run = |profiles: &[QuarticSpline], motors: &[StepperMotor], s: TrackingSettings| {
        track(profiles, motors, &s).expect("tracks")
    };
    case("thesis", run(&thesis, &motors, default));
    case(
        "thesis, reports only",
        run(
            &thesis,
            &motors,
            TrackingSettings {
                record_positions: false,
                ..default
            },
        ),
    );
    for look_ahead in [None, Some(0.0), Some(0.003), Some(0.05)] {
        case(
            &format!("thesis, 0.5 s settle, look-ahead {look_ahead:?}"),
            run(
                &thesis,
                &motors,
                TrackingSettings {
                    settle_time: 0.5,
                    look_ahead,
                    ..default
                },
            ),
        );
    }
    case(
        "thesis, moving start, reports only",
        run(
            &thesis,
            &motors,
            TrackingSettings {
                start: MotorStart::Moving,
                record_positions: false,
                ..default
            },
        ),
    );
    case(
        "thesis, direct drives",
        run(&thesis, &[table_iv::motor(); 6], default),
    );
    // 200 µs step times: up to 4 pulses per step time.
    case(
        "thesis, direct drives, 200 us",
        run(
            &thesis,
            &[table_iv::motor(); 6],
            TrackingSettings {
                step_period: Some(2e-4),
                settle_time: 0.2,
                ..default
            },
        ),
    );
    let fast = StepperMotor::new(200, 400.0, 5000.0, 50_000.0, 3.0).expect("motor");
    case(
        "thesis, fast geared motors, 120 us, moving",
        run(
            &thesis,
            &[fast; 6],
            TrackingSettings {
                step_period: Some(1.2e-4),
                start: MotorStart::Moving,
                ..default
            },
        ),
    );
    case(
        "bench splines within",
        run(&six_splines(0.4), &motors, default),
    );
    case(
        "bench splines beyond, settle 0.3 s",
        run(
            &six_splines(4.0),
            &motors,
            TrackingSettings {
                settle_time: 0.3,
                ..default
            },
        ),
    );
    case(
        "bench splines beyond, moving, look-ahead 0.01",
        run(
            &six_splines(4.0),
            &motors,
            TrackingSettings {
                start: MotorStart::Moving,
                look_ahead: Some(0.01),
                record_positions: false,
                ..default
            },
        ),
    );
    let cubics: Vec<Polynomial> = (0..6)
        .map(|j| {
            Polynomial::rest_to_rest_cubic(0.1, 1.1, -0.3, 0.05 * f64::from(j + 1) - 0.3)
                .expect("cubic")
        })
        .collect();
    case("cubics", track(&cubics, &motors, &default).expect("tracks"));
    out
}

#[test]
fn outputs_are_pinned() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/pinned.txt");
    let got = all_cases();
    if std::env::var_os("KNOTPATH_PIN_UPDATE").is_some() {
        std::fs::write(path, &got).expect("writes the pinned outputs");
        return;
    }
    let want = std::fs::read_to_string(path).expect("reads the pinned outputs");
    for (g, w) in got.lines().zip(want.lines()) {
        assert_eq!(g, w);
    }
    assert_eq!(got.lines().count(), want.lines().count());
}
