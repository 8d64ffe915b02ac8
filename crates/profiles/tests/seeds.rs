//! The worked examples of the slides (seed 000) that are time laws, each computed from its
//! **stated** conditions. Laws are built in SI units (rad); the degrees the slides state them
//! in are converted at the edge, going in and coming out.
//!
//! Expected values in the assertions were derived by hand and checked with sympy (see
//! docs/errata.md), never taken from the code under test; the snapshots record the full table.

mod common;

use std::f64::consts::PI;

use common::{close, fmt, grid, table};
use knotpath_profiles::{Harmonic, Polynomial, Profile};

const DEG: f64 = PI / 180.0;
const TO_DEG: f64 = 180.0 / PI;

fn coefficients_in(p: &Polynomial, unit: f64) -> String {
    let list: Vec<String> = p.coefficients().iter().map(|a| fmt(a * unit)).collect();
    format!("a = [{}]\n", list.join(", "))
}

/// Example 348: rest-to-rest cubic, q(0) = 10°, q(1) = 45°, q'(0) = q'(1) = 0.
/// Printed answer a = [10, 0, 105, −70]: correct.
#[test]
fn example_348_rest_to_rest_cubic() {
    let q = Polynomial::cubic(0.0, 1.0, 10.0 * DEG, 45.0 * DEG, 0.0, 0.0).unwrap();
    for (a, expected) in q.coefficients().iter().zip([10.0, 0.0, 105.0, -70.0]) {
        close(a * TO_DEG, expected, 1e-12);
    }
    insta::assert_snapshot!(coefficients_in(&q, TO_DEG) + &table(&q, &grid(0.0, 1.0, 4), TO_DEG));
}

/// Example 349: θ(0) = 10°, θ'(0) = 12°/s, θ(2) = 45°, θ'(2) = 0.
/// The slides print a = [10, 12, 81/2, −29/2], which gives θ(2) = 80°: wrong (it is the
/// answer for θ(2) = 80°). The stated conditions give a = [10, 12, 57/4, −23/4].
#[test]
fn example_349_to_rest_cubic() {
    let q = Polynomial::cubic(0.0, 2.0, 10.0 * DEG, 45.0 * DEG, 12.0 * DEG, 0.0).unwrap();
    for (a, expected) in q
        .coefficients()
        .iter()
        .zip([10.0, 12.0, 57.0 / 4.0, -23.0 / 4.0])
    {
        close(a * TO_DEG, expected, 1e-12);
    }
    close(q.position(2.0) * TO_DEG, 45.0, 1e-12);
    assert!(q.velocity(2.0).abs() < 1e-12);
    // The printed law misses the stated end position.
    let printed = Polynomial::from_coefficients(0.0, 2.0, &[10.0, 12.0, 40.5, -14.5]).unwrap();
    close(printed.position(2.0), 80.0, 1e-12);
    insta::assert_snapshot!(coefficients_in(&q, TO_DEG) + &table(&q, &grid(0.0, 2.0, 4), TO_DEG));
}

/// Example 352: rest-to-rest quintic 10° → 45° in 1 s with zero end accelerations.
/// Printed answer a = [10, 0, 0, 350, −525, 210]: correct.
#[test]
fn example_352_rest_to_rest_quintic() {
    let q = Polynomial::quintic(0.0, 1.0, 10.0 * DEG, 45.0 * DEG, 0.0, 0.0, 0.0, 0.0).unwrap();
    for (a, expected) in q
        .coefficients()
        .iter()
        .zip([10.0, 0.0, 0.0, 350.0, -525.0, 210.0])
    {
        close(a * TO_DEG, expected, 1e-12);
    }
    insta::assert_snapshot!(coefficients_in(&q, TO_DEG) + &table(&q, &grid(0.0, 1.0, 4), TO_DEG));
}

/// Example 358 and its plot (slide 13.15): rest-to-rest harmonic, t0 = 0, tf = 1,
/// q0 = 10°, qf = 45°: q(t) = 27.5 − 17.5 cos(π t) degrees. Printed formula: correct.
#[test]
fn example_358_rest_to_rest_harmonic() {
    let q = Harmonic::rest_to_rest(0.0, 1.0, 10.0 * DEG, 45.0 * DEG).unwrap();
    for t in grid(0.0, 1.0, 8) {
        let s = q.state(t);
        close(s.position * TO_DEG, 27.5 - 17.5 * (PI * t).cos(), 1e-12);
        close(s.velocity * TO_DEG, 17.5 * PI * (PI * t).sin(), 1e-12);
        close(
            s.acceleration * TO_DEG,
            17.5 * PI * PI * (PI * t).cos(),
            1e-12,
        );
    }
    insta::assert_snapshot!(table(&q, &grid(0.0, 1.0, 4), TO_DEG));
}

/// Example 363: the rest-to-rest cubic for X from X_P1 = 0.41122 to X_P2 = −2.8188e−2 in 10 s.
/// The slides print X = 0.41122 − 0.01149096 t² + 0.000766064 t³, which ends at +0.028188:
/// the sign of X_P2 was dropped. The stated points give a2 = 3ΔX/100 = −0.01318224,
/// a3 = −2ΔX/1000 = 0.000878816.
#[test]
fn example_363_line_time_law() {
    let (x1, x2) = (0.41122, -2.8188e-2);
    let x = Polynomial::cubic(0.0, 10.0, x1, x2, 0.0, 0.0).unwrap();
    for (a, expected) in x
        .coefficients()
        .iter()
        .zip([0.41122, 0.0, -0.01318224, 0.000878816])
    {
        close(*a, expected, 1e-12);
    }
    let printed =
        Polynomial::from_coefficients(0.0, 10.0, &[0.41122, 0.0, -0.01149096, 0.000766064])
            .unwrap();
    close(printed.position(10.0), 0.028188, 1e-12);
    insta::assert_snapshot!(coefficients_in(&x, 1.0) + &table(&x, &grid(0.0, 10.0, 4), 1.0));
}

/// Example 364: rest-to-rest cubic for the rotation angle, 0 to π in 10 s:
/// α = 3π/100 t² − π/500 t³ (rad). Printed: correct.
#[test]
fn example_364_rotation_angle() {
    let alpha = Polynomial::cubic(0.0, 10.0, 0.0, PI, 0.0, 0.0).unwrap();
    for (a, expected) in alpha
        .coefficients()
        .iter()
        .zip([0.0, 0.0, 3.0 * PI / 100.0, -PI / 500.0])
    {
        close(*a, expected, 1e-12);
    }
    insta::assert_snapshot!(
        coefficients_in(&alpha, 1.0) + &table(&alpha, &grid(0.0, 10.0, 4), 1.0)
    );
}

/// Example 366: rest-to-rest cubic X from 1 to −1 in 1 s: X = 1 − 6t² + 4t³. Printed: correct.
#[test]
fn example_366_line_time_law() {
    let x = Polynomial::cubic(0.0, 1.0, 1.0, -1.0, 0.0, 0.0).unwrap();
    for (a, expected) in x.coefficients().iter().zip([1.0, 0.0, -6.0, 4.0]) {
        close(*a, expected, 1e-12);
    }
    insta::assert_snapshot!(coefficients_in(&x, 1.0) + &table(&x, &grid(0.0, 1.0, 4), 1.0));
}
