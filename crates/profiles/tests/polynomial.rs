//! Polynomial laws: closed forms against a second method, late start times, bad input.

mod common;

use common::close;
use knotpath_profiles::{
    Boundary, CONDITION_LIMIT, Condition, Endpoint, MAX_DEGREE, Polynomial, Profile, ProfileError,
};

/// The slides' general-t0 cubic coefficients (slides 13.03–13.04, rewritten from the garbled
/// text and checked with sympy; a0 carries a leading minus the extraction nearly lost).
fn slides_cubic(t0: f64, tf: f64, q0: f64, qf: f64, v0: f64, vf: f64) -> [f64; 4] {
    let h3 = (tf - t0).powi(3);
    let h2 = (tf - t0).powi(2);
    [
        -(qf * t0 * t0 * (t0 - 3.0 * tf) + q0 * tf * tf * (3.0 * t0 - tf)) / h3
            - t0 * tf * (v0 * tf + vf * t0) / h2,
        6.0 * t0 * tf * (q0 - qf) / h3
            + (v0 * tf * (tf * tf + t0 * tf - 2.0 * t0 * t0)
                + vf * t0 * (2.0 * tf * tf - t0 * t0 - t0 * tf))
                / h3,
        -(q0 * (3.0 * t0 + 3.0 * tf) + qf * (-3.0 * t0 - 3.0 * tf)) / h3
            - (vf * (t0 * tf - 2.0 * t0 * t0 + tf * tf) + v0 * (2.0 * tf * tf - t0 * t0 - t0 * tf))
                / h3,
        (2.0 * q0 - 2.0 * qf + (v0 + vf) * (tf - t0)) / h3,
    ]
}

#[test]
fn cubic_absolute_coefficients_match_the_slides_general_formula() {
    let (t0, tf, q0, qf, v0, vf) = (1.5, 4.0, -0.3, 1.2, 0.4, -0.7);
    let q = Polynomial::cubic(t0, tf, Endpoint::new(q0, v0), Endpoint::new(qf, vf)).unwrap();
    for (a, b) in q
        .coefficients()
        .iter()
        .zip(slides_cubic(t0, tf, q0, qf, v0, vf))
    {
        close(*a, b, 1e-12);
    }
}

#[test]
fn closed_forms_agree_with_the_general_solver() {
    let (t0, tf) = (0.3, 2.1);
    let cubic =
        Polynomial::cubic(t0, tf, Endpoint::new(1.0, 0.5), Endpoint::new(-2.0, 0.25)).unwrap();
    let solved = Polynomial::from_conditions(&[
        Condition::position(t0, 1.0),
        Condition::velocity(t0, 0.5),
        Condition::position(tf, -2.0),
        Condition::velocity(tf, 0.25),
    ])
    .unwrap();
    for (a, b) in cubic
        .local_coefficients()
        .iter()
        .zip(solved.local_coefficients())
    {
        close(*a, b, 1e-12);
    }

    let quintic = Polynomial::quintic(
        t0,
        tf,
        Boundary::new(1.0, 0.5, -3.0),
        Boundary::new(-2.0, 0.25, 4.0),
    )
    .unwrap();
    let solved = Polynomial::from_conditions(&[
        Condition::position(t0, 1.0),
        Condition::velocity(t0, 0.5),
        Condition::acceleration(t0, -3.0),
        Condition::position(tf, -2.0),
        Condition::velocity(tf, 0.25),
        Condition::acceleration(tf, 4.0),
    ])
    .unwrap();
    for (a, b) in quintic
        .local_coefficients()
        .iter()
        .zip(solved.local_coefficients())
    {
        close(*a, b, 1e-11);
    }
}

#[test]
fn a_late_start_time_costs_no_accuracy() {
    let (start, end) = (Boundary::new(0.1, 0.2, 0.5), Boundary::new(0.9, -0.1, 0.3));
    let early = Polynomial::quintic(0.0, 1.0, start, end).unwrap();
    let late = Polynomial::quintic(1000.0, 1001.0, start, end).unwrap();
    let solved = Polynomial::from_conditions(&[
        Condition::position(1000.0, 0.1),
        Condition::velocity(1000.0, 0.2),
        Condition::acceleration(1000.0, 0.5),
        Condition::position(1001.0, 0.9),
        Condition::velocity(1001.0, -0.1),
        Condition::acceleration(1001.0, 0.3),
    ])
    .unwrap();
    for i in 0..=64 {
        let s = i as f64 / 64.0;
        let (a, b, c) = (
            early.state(s),
            late.state(1000.0 + s),
            solved.state(1000.0 + s),
        );
        for (x, y) in [
            (a.position, b.position),
            (a.velocity, b.velocity),
            (a.acceleration, b.acceleration),
            (a.jerk, b.jerk),
            (a.position, c.position),
            (a.velocity, c.velocity),
            (a.acceleration, c.acceleration),
        ] {
            // 1000 + s carries an absolute rounding of 1.1e-13 in s itself.
            close(y, x, 1e-11);
        }
    }
    // The end conditions hold at t0 = 1000.
    close(late.position(1000.0), 0.1, 1e-15);
    close(late.position(1001.0), 0.9, 1e-12);
    close(late.acceleration(1001.0), 0.3, 1e-10);
}

#[test]
fn the_end_state_is_held_outside_the_interval() {
    let q = Polynomial::cubic(1.0, 2.0, Endpoint::rest(0.0), Endpoint::new(1.0, 2.0)).unwrap();
    assert_eq!(q.state(0.0), q.state(1.0));
    assert_eq!(q.state(5.0), q.state(2.0));
    // Ends moving: the held velocity is the end velocity.
    close(q.velocity(5.0), 2.0, 1e-15);
    assert!(q.position(f64::NAN).is_nan());
}

#[test]
fn positions_at_a_series_of_points_interpolate() {
    // 8 samples of sin on [0, 3]: degree 7.
    let conditions: Vec<Condition> = (0..8)
        .map(|i| {
            let t = 3.0 * i as f64 / 7.0;
            Condition::position(t, t.sin())
        })
        .collect();
    let q = Polynomial::from_conditions(&conditions).unwrap();
    assert_eq!(q.degree(), 7);
    for c in &conditions {
        close(q.position(c.time), c.value, 1e-13);
    }
    // Interpolation error of sin at degree 7 on [0, 3]: |f^(8)| h^8 / 8! bound ≈ 0.16.
    assert!((q.position(1.3) - 1.3f64.sin()).abs() < 1e-3);
}

#[test]
fn a_mixed_set_with_jerk_conditions() {
    // Position, velocity, acceleration and jerk at both ends: degree 7.
    let conditions = [
        Condition::position(0.0, 0.0),
        Condition::velocity(0.0, 0.0),
        Condition::acceleration(0.0, 0.0),
        Condition::jerk(0.0, 0.0),
        Condition::position(2.0, 1.0),
        Condition::velocity(2.0, 0.0),
        Condition::acceleration(2.0, 0.0),
        Condition::jerk(2.0, 0.0),
    ];
    let q = Polynomial::from_conditions(&conditions).unwrap();
    // The septic smoothstep: q = 35u⁴ − 84u⁵ + 70u⁶ − 20u⁷, u = t/2.
    for (c, expected) in q.local_coefficients().iter().zip([
        0.0,
        0.0,
        0.0,
        0.0,
        35.0 / 16.0,
        -84.0 / 32.0,
        70.0 / 64.0,
        -20.0 / 128.0,
    ]) {
        close(*c, expected, 1e-12);
    }
}

#[test]
fn the_highest_degree_is_accepted_and_met() {
    let conditions: Vec<Condition> = (0..=MAX_DEGREE)
        .map(|i| {
            let t = i as f64 / MAX_DEGREE as f64;
            Condition::position(t, (2.0 * t).exp())
        })
        .collect();
    let q = Polynomial::from_conditions(&conditions).unwrap();
    for c in &conditions {
        close(q.position(c.time), c.value, 1e-10);
    }
}

#[test]
fn bad_input_is_an_error_naming_the_value() {
    assert_eq!(
        Polynomial::rest_to_rest_cubic(1.0, 1.0, 0.0, 1.0),
        Err(ProfileError::EmptyInterval { t0: 1.0, tf: 1.0 })
    );
    assert_eq!(
        Polynomial::rest_to_rest_cubic(2.0, 1.0, 0.0, 1.0),
        Err(ProfileError::EmptyInterval { t0: 2.0, tf: 1.0 })
    );
    assert!(matches!(
        Polynomial::quintic(
            0.0,
            1.0,
            Boundary::new(0.0, 0.0, f64::NAN),
            Boundary::rest(1.0)
        ),
        Err(ProfileError::NonFinite { name: "a0", .. })
    ));
    assert!(matches!(
        Polynomial::rest_to_rest_cubic(0.0, f64::INFINITY, 0.0, 1.0),
        Err(ProfileError::NonFinite { name: "tf", .. })
    ));
    assert_eq!(
        Polynomial::from_conditions(&[Condition::position(0.0, 1.0)]),
        Err(ProfileError::ConditionCount {
            given: 1,
            min: 2,
            max: MAX_DEGREE + 1
        })
    );
    let many: Vec<_> = (0..=MAX_DEGREE + 1)
        .map(|i| Condition::position(i as f64, 0.0))
        .collect();
    assert!(matches!(
        Polynomial::from_conditions(&many),
        Err(ProfileError::ConditionCount { given, .. }) if given == MAX_DEGREE + 2
    ));
    assert_eq!(
        Polynomial::from_conditions(&[
            Condition::position(0.0, 0.0),
            Condition::position(1.0, 1.0),
            Condition::position(0.0, 2.0),
        ]),
        Err(ProfileError::RepeatedCondition {
            first: 0,
            second: 2,
            derivative: 0,
            time: 0.0
        })
    );
    assert_eq!(
        Polynomial::from_conditions(&[
            Condition::position(1.0, 0.0),
            Condition::velocity(1.0, 1.0)
        ]),
        Err(ProfileError::EmptyInterval { t0: 1.0, tf: 1.0 })
    );
    assert!(matches!(
        Polynomial::from_conditions(&[
            Condition::position(0.0, 0.0),
            Condition::new(f64::NAN, 0, 1.0)
        ]),
        Err(ProfileError::NonFinite {
            name: "condition time",
            ..
        })
    ));
    // T³ underflows: an error, not infinite coefficients.
    assert!(matches!(
        Polynomial::rest_to_rest_cubic(0.0, 1e-120, 0.0, 1.0),
        Err(ProfileError::NonFinite { .. })
    ));
    let message = Polynomial::rest_to_rest_cubic(2.0, 1.0, 0.0, 1.0)
        .unwrap_err()
        .to_string();
    assert_eq!(message, "end time tf = 1 must be after start time t0 = 2");
}

#[test]
fn conditions_that_do_not_determine_a_polynomial_are_refused() {
    // Degree 1 cannot carry a second derivative.
    let too_high = Polynomial::from_conditions(&[
        Condition::position(0.0, 0.0),
        Condition::acceleration(1.0, 3.0),
    ]);
    assert!(
        matches!(too_high, Err(ProfileError::IllConditioned { .. })),
        "{too_high:?}"
    );
    // A singular Birkhoff pattern: p(0), p'(1/2), p(1) for a quadratic (p' at the midpoint
    // is fixed by the two positions).
    let birkhoff = Polynomial::from_conditions(&[
        Condition::position(0.0, 0.0),
        Condition::velocity(0.5, 1.0),
        Condition::position(1.0, 0.0),
    ]);
    assert!(
        matches!(birkhoff, Err(ProfileError::IllConditioned { .. })),
        "{birkhoff:?}"
    );
    // Two positions 1e-15 apart in a span of 1: ill-conditioned, not garbage.
    let close_pair = Polynomial::from_conditions(&[
        Condition::position(0.0, 0.0),
        Condition::position(1e-15, 1.0),
        Condition::position(1.0, 0.0),
    ]);
    match close_pair {
        Err(ProfileError::IllConditioned {
            condition_number,
            limit,
        }) => {
            assert_eq!(limit, CONDITION_LIMIT);
            assert!(condition_number > CONDITION_LIMIT);
        }
        other => panic!("expected IllConditioned, got {other:?}"),
    }
}
