//! The clamped least-jerk quintic reference: the worked example against sympy's exact
//! solution of the C⁴ conditions (a different formulation from the crate's energy
//! minimization), C⁴ continuity on uneven knots, and reproduction of a global quintic.

mod common;

use common::*;
use knotpath_profiles::{Boundary, Polynomial, Profile};
use knotpath_splines::{EndState, QuinticSpline, SplineError};

#[test]
fn worked_example_matches_the_exact_c4_solution() {
    let q = QuinticSpline::clamped(&TIMES, &VALUES, START, END).unwrap();
    // Ascending coefficients per piece, exact rationals from sympy (interpolation, C1..C4
    // continuity and the four end conditions solved as one linear system).
    let exact: [[f64; 6]; 4] = [
        [
            0.0,
            0.0,
            0.0,
            53863.0 / 9688.0,
            -1020835.0 / 155008.0,
            314035.0 / 155008.0,
        ],
        [
            1.0,
            72259.0 / 155008.0,
            -99809.0 / 38752.0,
            -40591.0 / 77504.0,
            137335.0 / 38752.0,
            -218685.0 / 155008.0,
        ],
        [
            0.5,
            599.0 / 692.0,
            337.0 / 112.0,
            -631.0 / 1384.0,
            -3145.0 / 896.0,
            246685.0 / 155008.0,
        ],
        [
            2.0,
            -87939.0 / 155008.0,
            -135817.0 / 38752.0,
            109919.0 / 77504.0,
            172335.0 / 38752.0,
            -432979.0 / 155008.0,
        ],
    ];
    for (piece, row) in q.piecewise().coefficients().iter().zip(exact) {
        for (x, y) in piece.iter().zip(row) {
            close(*x, y, 1e-12);
        }
    }
}

#[test]
fn is_c4_interpolates_and_meets_the_end_states_on_uneven_knots() {
    let t = [0.0, 0.05, 0.3, 0.35, 0.9, 1.0, 1.6, 2.0];
    let y = [0.1, 0.2, -0.4, -0.3, 0.5, 0.45, 0.0, 0.2];
    let (s, e) = (EndState::new(0.5, -2.0), EndState::new(-1.0, 3.0));
    let q = QuinticSpline::clamped(&t, &y, s, e).unwrap();
    assert_continuous(q.piecewise(), 4, 1e-9);
    assert_interpolates(&q, &t, &y, 1e-12);
    assert_end_states(q.piecewise(), s, e, 1e-9);
}

#[test]
fn reproduces_a_global_quintic() {
    // The least-jerk interpolant is unique, and a single quintic is C⁴ everywhere, so knots
    // taken from one with its end states must give it back.
    let coefficients = [1.0, 2.0, -1.0, 0.5, -0.3, 0.1];
    let p = Polynomial::from_coefficients(0.0, 3.0, &coefficients).unwrap();
    let t = [0.0, 0.4, 0.5, 1.3, 2.0, 2.2, 3.0];
    let y: Vec<f64> = t.iter().map(|&t| p.position(t)).collect();
    let at = |t: f64| EndState::new(p.velocity(t), p.acceleration(t));
    let q = QuinticSpline::clamped(&t, &y, at(0.0), at(3.0)).unwrap();
    for x in grid(0.0, 3.0, 300) {
        close(q.position(x), p.position(x), 1e-11);
        close(q.jerk(x), p.jerk(x), 1e-9);
    }
}

#[test]
fn two_knots_give_the_quintic_of_the_profiles_crate() {
    let q = QuinticSpline::clamped(
        &[1.0, 2.5],
        &[0.3, -0.4],
        EndState::new(0.2, 1.0),
        EndState::new(-0.1, 0.5),
    )
    .unwrap();
    let (start, end) = (Boundary::new(0.3, 0.2, 1.0), Boundary::new(-0.4, -0.1, 0.5));
    let p = Polynomial::quintic(1.0, 2.5, start, end).unwrap();
    for x in grid(1.0, 2.5, 60) {
        close(q.position(x), p.position(x), 1e-13);
        close(q.acceleration(x), p.acceleration(x), 1e-12);
    }
}

#[test]
fn chord_deviation_agrees_with_simpson() {
    let q = QuinticSpline::clamped(&TIMES, &VALUES, START, END).unwrap();
    let exact = q.chord_deviation();
    let simpson = simpson_chord_deviation(&q, &TIMES, &VALUES, 2000);
    for (x, y) in exact.per_interval.iter().zip(&simpson) {
        assert!((x - y).abs() <= 1e-10 * y.abs().max(1e-12), "{x} vs {y}");
    }
}

/// Intervals so uneven (1e-70 s beside 1 s) that the system's entries overflow: the solve
/// refuses the pivot and says so, rather than returning NaN coefficients.
#[test]
fn an_overflowing_system_is_singular() {
    let result = QuinticSpline::clamped(&[0.0, 1e-70, 1.0], &[0.0, 1.0, 0.0], START, END);
    assert!(
        matches!(
            &result,
            Err(SplineError::Singular { method: "QuinticSpline::clamped", reason })
                if reason.contains("knot 1")
        ),
        "{result:?}"
    );
}

#[test]
fn bad_input() {
    assert_eq!(
        QuinticSpline::clamped(&[0.0], &[0.0], START, END),
        Err(SplineError::TooFewKnots {
            method: "QuinticSpline::clamped",
            needed: 2,
            given: 1
        })
    );
    assert!(matches!(
        QuinticSpline::clamped(&[0.0, 1.0, 0.5], &[0.0; 3], START, END),
        Err(SplineError::UnorderedTimes { index: 2, .. })
    ));
    assert!(matches!(
        QuinticSpline::clamped(&[0.0, 1.0], &[0.0, 1.0], EndState::new(f64::NAN, 0.0), END),
        Err(SplineError::NonFinite {
            name: "start.velocity",
            ..
        })
    ));
}
