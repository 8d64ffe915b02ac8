//! Harmonic, cycloid and trapezoidal laws: their forms, their coefficients, their limits.

mod common;

use std::f64::consts::{PI, TAU};

use common::close;
use knotpath_profiles::{Cycloid, Harmonic, Limits, Profile, ProfileError, Trapezoidal};

#[test]
fn harmonic_general_form_evaluates_as_written() {
    let (a0, a1, a2, a3) = (0.5, -1.25, 2.0, 0.75);
    let q = Harmonic::new(3.0, 7.0, a0, a1, a2, a3).unwrap();
    for i in 0..=10 {
        let t = 3.0 + 0.4 * i as f64;
        let (s, c) = (a2 * t).sin_cos();
        close(q.position(t), a0 + a1 * c + a3 * s, 1e-13);
        close(q.velocity(t), a2 * (-a1 * s + a3 * c), 1e-13);
        close(q.acceleration(t), -a2 * a2 * (a1 * c + a3 * s), 1e-13);
        close(q.jerk(t), a2 * a2 * a2 * (a1 * s - a3 * c), 1e-13);
    }
    assert_eq!(q.coefficients(), [a0, a1, a2, a3]);
}

#[test]
fn rest_to_rest_harmonic_has_the_slides_coefficients_at_a_late_start() {
    // Starting at t0 = 3: q = ½(qf + q0) − ½(qf − q0) cos(π (t − 3)/2).
    let (t0, tf, q0, qf) = (3.0, 5.0, 0.2, 1.0);
    let q = Harmonic::rest_to_rest(t0, tf, q0, qf).unwrap();
    let [a0, a1, a2, a3] = q.coefficients();
    for i in 0..=8 {
        let t = t0 + 0.25 * i as f64;
        let expected = 0.6 - 0.4 * (PI * (t - t0) / 2.0).cos();
        close(q.position(t), expected, 1e-13);
        // The absolute-time coefficients describe the same law.
        close(
            a0 + a1 * (a2 * t).cos() + a3 * (a2 * t).sin(),
            expected,
            1e-12,
        );
    }
    close(q.acceleration(t0), PI * PI * 0.8 / (2.0 * 4.0), 1e-13);
}

#[test]
fn cycloid_general_form_and_rest_to_rest_form() {
    let (a0, a1, a2, a3) = (0.1, 0.3, 0.2, 4.0);
    let q = Cycloid::new(1.0, 2.0, a0, a1, a2, a3).unwrap();
    for i in 0..=10 {
        let t = 1.0 + 0.1 * i as f64;
        close(q.position(t), a0 + a1 * t - a2 * (a3 * t).sin(), 1e-13);
        close(q.velocity(t), a1 - a2 * a3 * (a3 * t).cos(), 1e-13);
    }

    let (t0, tf, q0, qf) = (10.0, 12.0, -1.0, 2.0);
    let r = Cycloid::rest_to_rest(t0, tf, q0, qf).unwrap();
    let [b0, b1, b2, b3, b4] = r.coefficients();
    for i in 0..=8 {
        let t = t0 + 0.25 * i as f64;
        let u = (t - t0) / 2.0;
        let expected = q0 + 3.0 * (u - (TAU * u).sin() / TAU);
        close(r.position(t), expected, 1e-13);
        close(b0 + b1 * t - b2 * (b3 * t + b4).sin(), expected, 1e-12);
    }
    // Peak velocity 2Δ/T at mid-time, peak acceleration 2πΔ/T² at a quarter.
    close(r.velocity(11.0), 3.0, 1e-13);
    close(r.acceleration(10.5), TAU * 3.0 / 4.0, 1e-13);
}

#[test]
fn trapezoid_from_a_blend_time() {
    // 0 → 3 in 4 s with 1 s blends: cruise 3/(4 − 1) = 1, acceleration 1.
    let q = Trapezoidal::with_blend(0.0, 4.0, 0.0, 3.0, 1.0).unwrap();
    close(q.cruise_velocity(), 1.0, 1e-15);
    close(q.blend_acceleration(), 1.0, 1e-15);
    close(q.position(0.5), 0.125, 1e-15);
    close(q.position(2.0), 1.5, 1e-15);
    close(q.position(3.5), 3.0 - 0.125, 1e-15);
    close(q.acceleration(3.5), -1.0, 1e-15);
    close(q.velocity(2.5), 1.0, 1e-15);
    assert_eq!(q.jerk(0.5), 0.0);
    // Downward moves mirror.
    let down = Trapezoidal::with_blend(0.0, 4.0, 3.0, 0.0, 1.0).unwrap();
    close(down.position(0.5), 3.0 - 0.125, 1e-15);
}

#[test]
fn trapezoid_time_optimal_trapezoidal_and_triangular() {
    let limits = Limits {
        velocity: 1.0,
        acceleration: 2.0,
    };
    // 3 rad >= v²/a = 0.5: T = 3/1 + 1/2 = 3.5, blend 0.5.
    let long = Trapezoidal::time_optimal(1.0, 0.0, 3.0, limits).unwrap();
    close(long.end_time(), 4.5, 1e-15);
    close(long.blend_time(), 0.5, 1e-15);
    // 0.125 rad < 0.5: triangular, tb = √(0.125/2) = 0.25, peak velocity 0.5.
    let short = Trapezoidal::time_optimal(0.0, 0.0, -0.125, limits).unwrap();
    close(short.duration(), 0.5, 1e-15);
    close(short.velocity(0.25), -0.5, 1e-15);
    close(short.position(0.5), -0.125, 1e-15);
    // A zero move takes no time and holds still.
    let none = Trapezoidal::time_optimal(2.0, 1.0, 1.0, limits).unwrap();
    assert_eq!(none.duration(), 0.0);
    assert_eq!(none.position(5.0), 1.0);
    assert_eq!(none.velocity(2.0), 0.0);
}

#[test]
fn trapezoid_with_limits_accelerates_least() {
    let limits = Limits {
        velocity: 2.0,
        acceleration: 10.0,
    };
    // 1 rad in 1 s: T/2 = 0.5, T − Δ/v = 0.5: triangular, acceleration 4Δ/T² = 4.
    let q = Trapezoidal::with_limits(0.0, 1.0, 0.0, 1.0, limits).unwrap();
    close(q.blend_time(), 0.5, 1e-15);
    close(q.blend_acceleration(), 4.0, 1e-15);
    // 1.5 rad in 1 s: tb = 1 − 1.5/2 = 0.25, cruise 2, acceleration 8.
    let q = Trapezoidal::with_limits(0.0, 1.0, 0.0, 1.5, limits).unwrap();
    close(q.blend_time(), 0.25, 1e-15);
    close(q.cruise_velocity(), 2.0, 1e-15);
    close(q.blend_acceleration(), 8.0, 1e-15);
}

#[test]
fn infeasible_limits_name_the_smallest_feasible_value() {
    // 3 rad in 1 s needs more than 3 rad/s.
    assert_eq!(
        Trapezoidal::with_limits(
            0.0,
            1.0,
            0.0,
            3.0,
            Limits {
                velocity: 2.0,
                acceleration: 100.0
            }
        ),
        Err(ProfileError::LimitInfeasible {
            name: "velocity",
            limit: 2.0,
            minimum: 3.0
        })
    );
    // 1 rad in 1 s at most 2 rad/s needs at least 4 rad/s².
    let err = Trapezoidal::with_limits(
        0.0,
        1.0,
        0.0,
        1.0,
        Limits {
            velocity: 2.0,
            acceleration: 3.0,
        },
    )
    .unwrap_err();
    assert_eq!(
        err,
        ProfileError::LimitInfeasible {
            name: "acceleration",
            limit: 3.0,
            minimum: 4.0
        }
    );
    assert_eq!(
        err.to_string(),
        "acceleration limit 3 is infeasible for this motion; the smallest feasible value is 4"
    );
    // With a tight velocity limit the blends shorten and need more: 1.5 rad in 1 s under
    // 2 rad/s needs 8 rad/s².
    assert!(matches!(
        Trapezoidal::with_limits(
            0.0,
            1.0,
            0.0,
            1.5,
            Limits {
                velocity: 2.0,
                acceleration: 7.9
            }
        ),
        Err(ProfileError::LimitInfeasible { name: "acceleration", minimum, .. }) if (minimum - 8.0).abs() < 1e-12
    ));
}

#[test]
fn trapezoid_bad_input() {
    assert_eq!(
        Trapezoidal::with_blend(0.0, 2.0, 0.0, 1.0, 1.5),
        Err(ProfileError::BlendTooLong {
            blend: 1.5,
            max: 1.0
        })
    );
    assert_eq!(
        Trapezoidal::with_blend(0.0, 2.0, 0.0, 1.0, 0.0),
        Err(ProfileError::NotPositive {
            name: "blend time",
            value: 0.0
        })
    );
    assert_eq!(
        Trapezoidal::time_optimal(
            0.0,
            0.0,
            1.0,
            Limits {
                velocity: -1.0,
                acceleration: 1.0
            }
        ),
        Err(ProfileError::NotPositive {
            name: "velocity limit",
            value: -1.0
        })
    );
    assert!(matches!(
        Trapezoidal::time_optimal(
            0.0,
            0.0,
            1.0,
            Limits {
                velocity: 1.0,
                acceleration: f64::NAN
            }
        ),
        Err(ProfileError::NonFinite {
            name: "acceleration limit",
            ..
        })
    ));
}

#[test]
fn harmonic_and_cycloid_bad_input() {
    assert_eq!(
        Harmonic::rest_to_rest(1.0, 0.0, 0.0, 1.0),
        Err(ProfileError::EmptyInterval { t0: 1.0, tf: 0.0 })
    );
    assert!(matches!(
        Cycloid::new(0.0, 1.0, 0.0, 0.0, f64::INFINITY, 1.0),
        Err(ProfileError::NonFinite { name: "a2", .. })
    ));
    assert!(matches!(
        Harmonic::new(0.0, 1.0, 0.0, f64::NAN, 1.0, 1.0),
        Err(ProfileError::NonFinite { name: "a1", .. })
    ));
}
