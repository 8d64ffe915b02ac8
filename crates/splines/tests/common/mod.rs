//! Helpers shared by the splines integration tests.
#![allow(dead_code, unused_imports)]

use knotpath_profiles::{Profile, evaluate_power_series};
use knotpath_splines::{EndState, PiecewisePolynomial};

pub use knotpath_testkit::{Lcg, close, fmt, grid};

/// The worked example's knots (docs/splines.md): exact rationals, so that sympy's exact answers
/// can be compared to the last digit.
pub const TIMES: [f64; 5] = [0.0, 1.0, 2.0, 3.0, 4.0];
/// Knot values of the worked example.
pub const VALUES: [f64; 5] = [0.0, 1.0, 0.5, 2.0, 1.0];
/// Start state of the worked example: at rest.
pub const START: EndState = EndState::REST;
/// End state of the worked example.
pub const END: EndState = EndState {
    velocity: 0.5,
    acceleration: -1.0,
};

/// The k-th derivative (k ≤ 4) of a piece at local time s.
pub fn derivative<const K: usize>(piece: &[f64; K], s: f64, k: usize) -> f64 {
    if k < 4 {
        return evaluate_power_series(piece, s)[k];
    }
    // Fourth derivative: Σ m(m−1)(m−2)(m−3) c_m s^(m−4).
    (4..K)
        .map(|m| {
            let falling = (m * (m - 1) * (m - 2) * (m - 3)) as f64;
            falling * piece[m] * s.powi(m as i32 - 4)
        })
        .sum()
}

/// The largest magnitude of derivative `k` at any breakpoint (either side), at least 1: the
/// scale against which the checks below are relative.
pub fn derivative_scale<const K: usize>(p: &PiecewisePolynomial<K>, k: usize) -> f64 {
    let t = p.times();
    p.coefficients()
        .iter()
        .enumerate()
        .flat_map(|(i, c)| {
            [
                derivative(c, 0.0, k).abs(),
                derivative(c, t[i + 1] - t[i], k).abs(),
            ]
        })
        .fold(1.0, f64::max)
}

/// Asserts derivatives 0 ..= `orders` agree across every interior breakpoint, relative to
/// `tol` times [`derivative_scale`].
#[track_caller]
pub fn assert_continuous<const K: usize>(p: &PiecewisePolynomial<K>, orders: usize, tol: f64) {
    let t = p.times();
    let c = p.coefficients();
    for k in 0..=orders {
        let scale = derivative_scale(p, k);
        for i in 1..c.len() {
            let left = derivative(&c[i - 1], t[i] - t[i - 1], k);
            let right = derivative(&c[i], 0.0, k);
            assert!(
                (left - right).abs() <= tol * scale,
                "derivative {k} jumps at t = {}: {left} vs {right} (scale {scale})",
                t[i]
            );
        }
    }
}

/// Asserts the profile passes through every knot to `tol` (relative to max(1, |y|)).
#[track_caller]
pub fn assert_interpolates(p: &impl Profile, times: &[f64], values: &[f64], tol: f64) {
    for (&t, &y) in times.iter().zip(values) {
        close(p.position(t), y, tol);
    }
}

/// Asserts the velocity and acceleration at both ends to `tol` times [`derivative_scale`]: a
/// method whose pieces reach large derivatives (Procedure 2's pseudo pieces on uneven knots)
/// carries rounding of that size into its end state.
#[track_caller]
pub fn assert_end_states<const K: usize>(
    p: &PiecewisePolynomial<K>,
    start: EndState,
    end: EndState,
    tol: f64,
) {
    let (t0, tf) = (p.start_time(), p.end_time());
    for (k, [at_start, at_end]) in [
        (1, [start.velocity, end.velocity]),
        (2, [start.acceleration, end.acceleration]),
    ] {
        let bound = tol * derivative_scale(p, k);
        let value = |t: f64| {
            if k == 1 {
                p.velocity(t)
            } else {
                p.acceleration(t)
            }
        };
        for (t, expected) in [(t0, at_start), (tf, at_end)] {
            let actual = value(t);
            assert!(
                (actual - expected).abs() <= bound,
                "derivative {k} at t = {t}: {actual} vs {expected} (bound {bound:e})"
            );
        }
    }
}

/// Asserts a piece's coefficients (ascending) against the thesis's [a, b, c, d, e].
#[track_caller]
pub fn assert_piece(actual: &[f64; 5], abcde: [f64; 5], tol: f64) {
    let [a, b, c, d, e] = abcde;
    for (x, y) in actual.iter().zip([e, d, c, b, a]) {
        close(*x, y, tol);
    }
}

/// ∫ (p − chord)² over each knot interval by composite Simpson with `panels` panels per
/// interval: a second method for the exact tracking error.
pub fn simpson_chord_deviation(
    p: &impl Profile,
    times: &[f64],
    values: &[f64],
    panels: usize,
) -> Vec<f64> {
    times
        .windows(2)
        .zip(values.windows(2))
        .map(|(t, y)| {
            let f = |x: f64| {
                let chord = y[0] + (y[1] - y[0]) * (x - t[0]) / (t[1] - t[0]);
                (p.position(x) - chord).powi(2)
            };
            let h = (t[1] - t[0]) / panels as f64;
            let mut sum = f(t[0]) + f(t[1]);
            for k in 1..panels {
                let weight = if k % 2 == 1 { 4.0 } else { 2.0 };
                sum += weight * f(t[0] + k as f64 * h);
            }
            sum * h / 3.0
        })
        .collect()
}
