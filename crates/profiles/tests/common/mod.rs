//! Helpers shared by the integration tests.
#![allow(dead_code, unused_imports)]

use knotpath_profiles::Profile;
pub use knotpath_testkit::{close, fmt, grid};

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
