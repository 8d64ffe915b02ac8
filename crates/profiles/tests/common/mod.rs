//! Helpers shared by the integration tests.
#![allow(dead_code)]

use knotpath_profiles::Profile;

/// Formats a value for a snapshot: 12 significant digits (at most 12 decimals), so that
/// rounding in the last bits of a result never changes a snapshot, and values below 1e-10 in
/// magnitude (rounding residue of quantities that are zero, such as an end velocity summed
/// from terms of order 1e3) shown as 0.
pub fn fmt(v: f64) -> String {
    if v.abs() < 1e-10 {
        return format!("{:.12}", 0.0);
    }
    let decimals = (11 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
    format!("{v:.decimals$}")
}

/// A table of t, q, q', q'', q''' at the given times, each derivative multiplied by `unit`
/// (for example 180/π to show a law built in radians in the slides' degrees).
pub fn table(p: &impl Profile, times: &[f64], unit: f64) -> String {
    let mut out = String::from("t | q | q' | q'' | q'''\n");
    for &t in times {
        let s = p.state(t);
        out += &format!(
            "{} | {} | {} | {} | {}\n",
            fmt(t),
            fmt(s.position * unit),
            fmt(s.velocity * unit),
            fmt(s.acceleration * unit),
            fmt(s.jerk * unit)
        );
    }
    out
}

/// `|actual − expected| <= tol · max(1, |expected|)`, with a message naming both.
#[track_caller]
pub fn close(actual: f64, expected: f64, tol: f64) {
    let bound = tol * expected.abs().max(1.0);
    assert!(
        (actual - expected).abs() <= bound,
        "{actual} differs from {expected} by {:e} (bound {bound:e})",
        (actual - expected).abs()
    );
}

/// Evenly spaced times t0, t0 + T/n, …, tf.
pub fn grid(t0: f64, tf: f64, n: usize) -> Vec<f64> {
    (0..=n)
        .map(|i| t0 + (tf - t0) * i as f64 / n as f64)
        .collect()
}
