//! The tracker against what a stepper can and cannot do: exact following within the limits,
//! the limits and the lag beyond them, and every kind of bad input.

use knotpath_profiles::{Limits, Polynomial, Profile, State, Trajectory, Trapezoidal};
use knotpath_tracking::{
    Direction, Limit, StepperMotor, TrackingError, TrackingSettings, joint_limits, table_iv, track,
};

/// The bound every test of "within half a step" uses: half a step, with 1e-9 of it for
/// rounding.
fn half_step(resolution: f64) -> f64 {
    0.5 * resolution * (1.0 + 1e-9)
}

/// The PUMA joint-1 motor: Table IV behind 62.6111:1.
fn joint1() -> StepperMotor {
    table_iv::thesis_motors()[0]
}

/// A move within the limits is followed on the nearest step at every step time: the shaft
/// sequence is the profile's own, rounded (computed here from the profile, not the tracker),
/// and the pulse trains are its differences.
#[test]
fn a_feasible_cubic_is_tracked_on_the_nearest_step() {
    let motor = joint1();
    // 0.1 rad in 2 s: peak 0.15 rad/s² (limit 0.278) and 0.075 rad/s (limit 5.0).
    let q = Polynomial::rest_to_rest_cubic(0.0, 2.0, 0.3, 0.4).expect("cubic");
    let tracking = track(&[q], &[motor], &TrackingSettings::default()).expect("tracks");
    let joint = &tracking.joints[0];
    let r = motor.resolution();
    assert_eq!(tracking.step_period, 5e-5);
    assert_eq!(tracking.step_times, 40_001);
    assert_eq!(joint.desired.len(), 40_001);
    assert!(joint.report.limit.is_none());
    assert_eq!(joint.report.lagging_until, None);
    assert!(joint.report.max_error <= half_step(r));
    let mut expected_pulses = Vec::new();
    let mut previous: Option<i64> = None;
    for k in 0..tracking.step_times {
        let t = tracking.time(k);
        let nearest = (q.position(t) / r).round() as i64;
        assert_eq!(joint.desired[k], q.position(t));
        assert!(
            (joint.commanded[k] - q.position(t)).abs() <= half_step(r),
            "t = {t}"
        );
        assert_eq!(joint.commanded[k], nearest as f64 * r, "t = {t}");
        if let Some(p) = previous
            && p != nearest
        {
            expected_pulses.push((tracking.time(k - 1), nearest - p));
        }
        previous = Some(nearest);
    }
    let pulses: Vec<(f64, i64)> = joint
        .pulses
        .iter()
        .map(|p| {
            let sign = if p.direction == Direction::Forward {
                1
            } else {
                -1
            };
            (p.time, sign * i64::from(p.count))
        })
        .collect();
    assert_eq!(pulses, expected_pulses);
    // 0.1 rad is 398.6 steps: from round(0.3/r) to round(0.4/r), all forward.
    let steps = (0.4 / r).round() - (0.3 / r).round();
    assert_eq!(joint.report.steps as f64, steps);
    assert_eq!(joint.report.reversals, 0);
}

/// A trapezoid exactly at the motor's joint-side acceleration and speed limits is still
/// followed within half a step (the step generator's rounding slack).
#[test]
fn a_trapezoid_at_the_limits_is_followed() {
    let motor = table_iv::motor()
        .with_gear_ratio(10.0)
        .expect("gear")
        .with_max_acceleration(2000.0)
        .expect("acceleration");
    // Joint side: 200 rad/s² and 31.4 rad/s; a 2 rad move reaches 20 rad/s, below the top.
    let limits = Limits {
        velocity: motor.joint_max_speed(),
        acceleration: motor.joint_max_acceleration(),
    };
    // The time-optimal move: accelerates at exactly the limit (2 rad: it peaks at 20 rad/s).
    let q = Trapezoidal::time_optimal(0.0, 0.0, 2.0, limits).expect("trapezoid");
    let tracking = track(&[&q], &[motor], &TrackingSettings::default()).expect("tracks");
    let joint = &tracking.joints[0];
    assert!(joint.report.limit.is_none(), "{}", joint.report);
    assert!(joint.report.max_error <= half_step(motor.resolution()));
    assert!(joint.report.peak_step_rate <= motor.max_step_rate());
}

/// The motors as limits: each Table IV joint's velocity limit is 20 000 steps/s of
/// 2π/(400 · gear) rad and its acceleration limit 999 deg/s² / gear (computed here from the
/// table). A time-optimal trapezoid exactly at them, with a cruise at the top speed and
/// without, is followed within half a step with no limit reported on every joint, and so is
/// a coordinated move timed by them; 1e-6 beyond either limit is reported.
#[test]
fn a_trajectory_timed_to_the_motor_limits_is_followed() {
    let motors = table_iv::thesis_motors();
    let settings = TrackingSettings {
        record_positions: false,
        ..TrackingSettings::default()
    };
    let limits = joint_limits(&motors, &settings).expect("limits");
    for (limit, gear) in limits.iter().zip(table_iv::PUMA560_GEAR_RATIOS) {
        let velocity = 20_000.0 * std::f64::consts::TAU / (400.0 * gear);
        let acceleration = 999.0_f64.to_radians() / gear;
        assert!((limit.velocity - velocity).abs() <= 1e-12 * velocity);
        assert!((limit.acceleration - acceleration).abs() <= 1e-12 * acceleration);
    }
    // Per joint: (velocity factor, acceleration factor, move in units of v²/a), and whether a
    // limit must be reported. 1.5 v²/a cruises at the top speed, 0.5 v²/a does not reach it.
    for (fv, fa, moves, reported) in [
        (1.0, 1.0, 1.5, false),
        (1.0, 1.0, 0.5, false),
        (1.0 + 1e-6, 1.0, 1.5, true),
        (1.0, 1.0 + 1e-6, 0.5, true),
    ] {
        let profiles: Vec<Trapezoidal> = limits
            .iter()
            .map(|l| {
                let scaled = Limits {
                    velocity: l.velocity * fv,
                    acceleration: l.acceleration * fa,
                };
                let distance = moves * l.velocity * l.velocity / l.acceleration;
                Trapezoidal::time_optimal(0.0, 0.0, distance, scaled).expect("trapezoid")
            })
            .collect();
        let tracking = track(&profiles, &motors, &settings).expect("tracks");
        for (j, joint) in tracking.joints.iter().enumerate() {
            let report = &joint.report;
            assert_eq!(
                report.limit.is_some(),
                reported,
                "joint {}: {report}",
                j + 1
            );
            if !reported {
                assert!(report.max_error <= half_step(report.resolution), "{report}");
                assert!(report.final_error.abs() <= half_step(report.resolution));
            }
        }
    }
    let goals = [0.1, -0.2, 0.3, -0.4, 0.5, -0.6];
    let timed = Trajectory::time_optimal(0.0, &[0.0; 6], &goals, &limits).expect("timed");
    let tracking = track(timed.joints(), &motors, &settings).expect("tracks");
    for report in tracking.reports() {
        assert!(report.limit.is_none(), "{report}");
        assert!(report.max_error <= half_step(report.resolution), "{report}");
    }
    // A faster motor on a slower one's period is limited to that period's pulses.
    let slow = StepperMotor::new(400, 50.0 * std::f64::consts::TAU, 17.4, 15_000.0, 1.0)
        .expect("a 15 kHz motor");
    let mixed = joint_limits(&[table_iv::motor(), slow], &settings).expect("limits");
    let step = std::f64::consts::TAU / 400.0;
    assert!((mixed[0].velocity - 15_000.0 * step).abs() < 1e-9);
    assert_eq!(mixed[0].velocity, mixed[1].velocity);
    assert_eq!(joint_limits(&[], &settings), Err(TrackingError::NoJoints));
    let too_short = TrackingSettings {
        step_period: Some(1e-5),
        ..settings
    };
    assert!(matches!(
        joint_limits(&motors, &too_short),
        Err(TrackingError::StepPeriodTooShort { joint: 0, .. })
    ));
}

/// Beyond the acceleration limit: the report names the limit and the lag, the shaft's
/// rate never passes the maximum, and, seen over 0.1 s windows, the shaft's rate changes no
/// faster than the acceleration limit allows (plus one step of quantisation per window).
#[test]
fn beyond_the_acceleration_limit_the_motor_lags_and_says_so() {
    let motor = table_iv::thesis_motors()[1]; // joint 2: 0.162 rad/s²
    let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 0.5).expect("cubic"); // 3 rad/s²
    let settings = TrackingSettings {
        settle_time: 3.0,
        ..TrackingSettings::default()
    };
    let tracking = track(&[q], &[motor], &settings).expect("tracks");
    let joint = &tracking.joints[0];
    let report = &joint.report;
    let limit = report.limit.expect("a limit bound");
    assert_eq!(limit.first, Limit::Acceleration);
    assert!(limit.first_time < 0.01, "{}", report);
    assert!(limit.acceleration_steps > 10_000);
    assert!(report.max_error > 0.1, "{}", report);
    assert!(
        report.end_error > 0.1,
        "the motor is far behind at the end: {report}"
    );
    assert!(report.lagging_until.is_some());
    // One pulse per 50 µs step time at most.
    let dt = tracking.step_period;
    for p in &joint.pulses {
        assert!(f64::from(p.count) / dt <= motor.max_pulse_rate() * (1.0 + 1e-12));
    }
    assert!(report.peak_step_rate <= motor.max_step_rate());
    // Windowed rates of the shaft, steps/s.
    let r = motor.resolution();
    let window = 2000; // 0.1 s
    let rates: Vec<f64> = joint
        .commanded
        .windows(window + 1)
        .step_by(window)
        .map(|w| (w[window] - w[0]) / r / (window as f64 * dt))
        .collect();
    let a = motor.max_step_acceleration();
    let allowed = a * window as f64 * dt + 2.0 / (window as f64 * dt);
    for pair in rates.windows(2) {
        assert!((pair[1] - pair[0]).abs() <= allowed, "{pair:?} > {allowed}");
    }
}

/// A move that is too fast for the top speed: the rate limit binds and no step time carries
/// more pulses than the pulse rate allows.
#[test]
fn beyond_the_top_speed_the_rate_limit_binds() {
    // A motor with ample acceleration, so that speed is what binds: 1e6 rad/s² at the shaft.
    let motor = table_iv::motor()
        .with_max_acceleration(1e6)
        .expect("acceleration");
    // 2π·50 = 314 rad/s top; this cubic peaks at 1.5·100/0.2 = 750 rad/s.
    let q = Polynomial::rest_to_rest_cubic(0.0, 0.2, 0.0, 100.0).expect("cubic");
    let settings = TrackingSettings {
        settle_time: 1.0,
        ..TrackingSettings::default()
    };
    let tracking = track(&[q], &[motor], &settings).expect("tracks");
    let joint = &tracking.joints[0];
    let limit = joint.report.limit.expect("a limit bound");
    assert!(limit.rate_steps > 1000, "{}", joint.report);
    assert!(joint.pulses.iter().all(|p| p.count == 1));
    assert_eq!(joint.report.peak_step_rate, motor.max_step_rate());
    // Never two pulses closer than 1/20 kHz: consecutive pulse times differ by a step time.
    for w in joint.pulses.windows(2) {
        assert!(w[1].time - w[0].time >= tracking.step_period * (1.0 - 1e-9));
    }
    // It gets there: 100 rad is 6366.2 steps; after the settle time it sits on the nearest.
    assert!(joint.report.final_error.abs() <= half_step(motor.resolution()));
}

/// A far target (a 1 ms move of D = 100 steps) is reached no sooner than the time-optimal
/// rest-to-rest time 2·√(D/a), and when the step generator's braking curve says, without
/// overshooting. The curve: accelerate at a until v = √(a·lag), which happens at
/// t₁ = √(2D/(3a)) with lag 2D/3; then brake at a/2 along v = √(a·lag), so
/// √lag = √(2D/3) − √a·(t − t₁)/2, which reaches half a step at
/// t₁ + 2(√(2D/3) − √(1/2))/√a.
#[test]
fn a_lagging_motor_catches_up_without_overshoot() {
    let motor = joint1();
    let r = motor.resolution();
    let distance = 100.0; // steps
    let q = Polynomial::rest_to_rest_quintic(0.0, 1e-3, 0.0, distance * r).expect("quintic");
    let settings = TrackingSettings {
        settle_time: 2.0,
        ..TrackingSettings::default()
    };
    let tracking = track(&[q], &[motor], &settings).expect("tracks");
    let joint = &tracking.joints[0];
    let a = motor.max_step_acceleration();
    let arrival = joint
        .commanded
        .iter()
        .position(|&c| (c / r - distance).abs() <= 0.5 + 1e-9)
        .map(|k| tracking.time(k))
        .expect("arrives");
    let optimal = 2.0 * (distance / a).sqrt();
    let braking_curve = (2.0 * distance / (3.0 * a)).sqrt()
        + 2.0 * ((2.0 * distance / 3.0).sqrt() - 0.5_f64.sqrt()) / a.sqrt();
    assert!(arrival >= optimal, "{arrival} < {optimal}");
    // Within 2 ms: the 1 ms the profile itself takes, and a step time or two.
    assert!(
        (arrival - braking_curve).abs() <= 2e-3,
        "{arrival} vs {braking_curve}"
    );
    let most = joint
        .commanded
        .iter()
        .fold(f64::NEG_INFINITY, |m, &c| m.max(c / r));
    assert!(most <= distance + 0.5 + 1e-9, "overshoot to {most}");
    assert_eq!(joint.report.reversals, 0);
    let until = joint.report.lagging_until.expect("it lagged");
    assert!(until < arrival + 1e-9);
}

/// A motor that lags a target which then brakes at 4a (harder than the a/2 the catch-up law
/// assumes) to rest: with the look-ahead (the default) it brakes in time and never passes the
/// rest by more than the step nearest it; with the look-ahead off (the catch-up law alone,
/// the tracker before it had one) it overshoots by tens of steps and comes back; with a cap
/// shorter than its braking time it overshoots by no more than the speed beyond a·cap can
/// carry, (v − a·H)²/(2a).
#[test]
fn a_lagging_motor_brakes_in_time_for_a_target_that_stops_hard() {
    let motor = joint1();
    let (r, a) = (motor.resolution(), motor.max_step_acceleration());
    let distance = 0.1; // rad, 398.6 steps
    // 0.1 rad/s (398.6 steps/s) reached and shed at 4 × the motor's acceleration.
    let limits = Limits {
        velocity: 0.1,
        acceleration: 4.0 * motor.joint_max_acceleration(),
    };
    let q = Trapezoidal::time_optimal(0.0, 0.0, distance, limits).expect("trapezoid");
    let run = |look_ahead| {
        let settings = TrackingSettings {
            settle_time: 2.0,
            look_ahead,
            ..TrackingSettings::default()
        };
        let tracking = track(&[&q], &[motor], &settings).expect("tracks");
        let joint = tracking.joints.into_iter().next().expect("one joint");
        let most = joint
            .commanded
            .iter()
            .fold(f64::NEG_INFINITY, |m, &c| m.max(c));
        ((most - distance) / r, joint.report)
    };
    let (overshoot, report) = run(None);
    assert!(report.limit.is_some(), "{report}");
    assert!(
        overshoot <= 1.0,
        "{overshoot} steps beyond the rest: {report}"
    );
    assert_eq!(report.reversals, 0, "{report}");
    assert!(report.final_error.abs() <= half_step(r), "{report}");
    let (before, off) = run(Some(0.0));
    assert!(before > 40.0, "{before} steps without the look-ahead");
    assert_eq!(off.reversals, 1, "{off}");
    assert!(off.final_error.abs() <= half_step(r), "{off}");
    // Capped at 0.1 s, below the 0.36 s the motor needs to brake from its peak rate.
    let (capped, report) = run(Some(0.1));
    let bound = (report.peak_step_rate - a * 0.1).powi(2) / (2.0 * a);
    assert!(capped > 1.0 && capped <= bound + 1.0, "{capped} vs {bound}");
}

/// A longer step period carries several pulses per step time; within the limits the shaft is
/// still on the nearest step at every step time.
#[test]
fn a_one_millisecond_loop_issues_several_pulses_per_step_time() {
    let motor = table_iv::motor()
        .with_max_acceleration(1e5)
        .expect("acceleration");
    // Up to 20 pulses per 1 ms; this move peaks at 1.5·20/1 = 30 rad/s, 1910 steps/s.
    let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 20.0).expect("cubic");
    let settings = TrackingSettings {
        step_period: Some(1e-3),
        ..TrackingSettings::default()
    };
    let tracking = track(&[&q], &[motor], &settings).expect("tracks");
    let joint = &tracking.joints[0];
    assert!(joint.report.limit.is_none(), "{}", joint.report);
    assert!(joint.pulses.iter().any(|p| p.count > 1));
    assert!(joint.pulses.iter().all(|p| p.count <= 20));
    assert!(joint.report.max_error <= half_step(motor.resolution()));
    let r = motor.resolution();
    for (k, &c) in joint.commanded.iter().enumerate() {
        assert_eq!(c, (q.position(tracking.time(k)) / r).round() * r);
    }
}

/// Joints with different spans share the step times; each profile holds its end state, so a
/// joint that starts later issues no pulse before its start.
#[test]
fn joints_of_different_spans_and_kinds_share_the_step_times() {
    let [m1, m2, ..] = table_iv::thesis_motors();
    let early = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 0.02).expect("cubic");
    let late = Polynomial::rest_to_rest_quintic(0.5, 2.0, 0.1, 0.12).expect("quintic");
    let profiles: [&dyn Profile; 2] = [&early, &late];
    let settings = TrackingSettings {
        record_positions: false,
        ..TrackingSettings::default()
    };
    let tracking = track(&profiles, &[m1, m2], &settings).expect("tracks");
    assert_eq!(tracking.start_time, 0.0);
    assert_eq!(tracking.step_times, 40_001);
    let [a, b] = &tracking.joints[..] else {
        panic!("two joints");
    };
    assert!(a.desired.is_empty() && a.commanded.is_empty());
    assert!(b.pulses.first().expect("joint 2 moves").time >= 0.5);
    assert!(a.pulses.last().expect("joint 1 moves").time <= 1.0);
    for j in [a, b] {
        assert!(j.report.limit.is_none(), "{}", j.report);
    }
    // The same report with positions recorded.
    let recorded = track(&profiles, &[m1, m2], &TrackingSettings::default()).expect("tracks");
    assert_eq!(recorded.joints[1].report, b.report);
    assert_eq!(recorded.joints[1].pulses, b.pulses);
}

/// A profile of no duration, for the empty-span error.
struct Still(f64);

impl Profile for Still {
    fn start_time(&self) -> f64 {
        self.0
    }
    fn end_time(&self) -> f64 {
        self.0
    }
    fn state(&self, _t: f64) -> State {
        State::default()
    }
}

/// A profile that breaks down at t >= 0.5.
struct Broken;

impl Profile for Broken {
    fn start_time(&self) -> f64 {
        0.0
    }
    fn end_time(&self) -> f64 {
        1.0
    }
    fn state(&self, t: f64) -> State {
        State {
            position: if t >= 0.5 { f64::NAN } else { t },
            ..State::default()
        }
    }
}

#[test]
fn bad_motors_are_refused_with_the_value() {
    assert!(matches!(
        StepperMotor::new(0, 1.0, 1.0, 1.0, 1.0),
        Err(TrackingError::NotPositive {
            what: "steps per revolution",
            ..
        })
    ));
    for (args, what) in [
        ((0.0, 1.0, 1.0, 1.0), "maximum speed (rad/s)"),
        ((1.0, -2.0, 1.0, 1.0), "maximum acceleration (rad/s²)"),
        ((1.0, 1.0, 0.0, 1.0), "maximum pulse rate (Hz)"),
        ((1.0, 1.0, 1.0, -62.0), "gear ratio"),
    ] {
        let e = StepperMotor::new(200, args.0, args.1, args.2, args.3).expect_err(what);
        assert!(
            matches!(e, TrackingError::NotPositive { what: w, .. } if w == what),
            "{e}"
        );
    }
    let e = StepperMotor::new(200, f64::NAN, 1.0, 1.0, 1.0).expect_err("NaN");
    assert!(matches!(e, TrackingError::NonFinite { .. }), "{e}");
    assert!(table_iv::motor().with_gear_ratio(f64::INFINITY).is_err());
    assert!(table_iv::motor().with_max_acceleration(0.0).is_err());
    let e = table_iv::motor()
        .with_gear_ratio(-1.0)
        .expect_err("negative");
    assert_eq!(e.to_string(), "gear ratio must be positive, got -1");
}

#[test]
fn bad_settings_and_profiles_are_refused() {
    let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 0.01).expect("cubic");
    let m = joint1();
    let with = |step_period, settle_time| TrackingSettings {
        step_period,
        settle_time,
        ..TrackingSettings::default()
    };
    let none: [Polynomial; 0] = [];
    assert_eq!(
        track(&none, &[], &TrackingSettings::default()),
        Err(TrackingError::NoJoints)
    );
    assert_eq!(
        track(&[q], &[m, m], &TrackingSettings::default()),
        Err(TrackingError::LengthMismatch {
            profiles: 1,
            motors: 2
        })
    );
    for period in [0.0, -1e-3] {
        assert!(matches!(
            track(&[q], &[m], &with(Some(period), 0.0)),
            Err(TrackingError::NotPositive {
                what: "step period (s)",
                ..
            })
        ));
    }
    assert!(matches!(
        track(&[q], &[m], &with(Some(f64::NAN), 0.0)),
        Err(TrackingError::NonFinite { .. })
    ));
    // 10 µs is shorter than 1 / 20 kHz.
    let e = track(&[q], &[m], &with(Some(1e-5), 0.0)).expect_err("too short");
    assert_eq!(
        e,
        TrackingError::StepPeriodTooShort {
            period: 1e-5,
            minimum: 5e-5,
            joint: 0
        }
    );
    for (look_ahead, negative) in [(-0.1, true), (f64::NAN, false), (f64::INFINITY, false)] {
        let settings = TrackingSettings {
            look_ahead: Some(look_ahead),
            ..TrackingSettings::default()
        };
        let e = track(&[q], &[m], &settings).expect_err("a bad look-ahead");
        if negative {
            assert_eq!(
                e,
                TrackingError::Negative {
                    what: "look-ahead (s)",
                    value: -0.1
                }
            );
        } else {
            assert!(
                matches!(
                    e,
                    TrackingError::NonFinite {
                        what: "look-ahead (s)",
                        ..
                    }
                ),
                "{e}"
            );
        }
    }
    assert!(matches!(
        track(&[q], &[m], &with(None, -0.5)),
        Err(TrackingError::Negative {
            what: "settle time (s)",
            value: -0.5
        })
    ));
    assert_eq!(
        track(&[Still(2.0)], &[m], &TrackingSettings::default()),
        Err(TrackingError::EmptySpan { span: 0.0 })
    );
    // ... but a settle time gives a still joint something to hold.
    assert!(track(&[Still(2.0)], &[m], &with(None, 0.01)).is_ok());
    assert!(matches!(
        track(&[Still(f64::NAN)], &[m], &TrackingSettings::default()),
        Err(TrackingError::NonFiniteProfile { joint: 0, .. })
    ));
    let e = track(&[Broken], &[m], &TrackingSettings::default()).expect_err("NaN position");
    assert!(
        matches!(e, TrackingError::NonFiniteProfile { joint: 0, time, .. } if (time - 0.5).abs() < 1e-9),
        "{e}"
    );
    let e = track(&[q], &[m], &with(None, 1e5)).expect_err("too long");
    assert!(matches!(e, TrackingError::TooManySteps { .. }), "{e}");
}
