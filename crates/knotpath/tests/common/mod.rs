//! Helpers shared by the facade's worked-example suite.
#![allow(dead_code, unused_imports)]

use std::f64::consts::PI;

use knotpath::cartesian::Knot;
use knotpath::cartesian::{CartesianPath, GraphCurve, affine};
use knotpath::nalgebra::UnitQuaternion;
use knotpath::profiles::{Endpoint, Polynomial, Profile};
pub use knotpath_testkit::{close, fmt, grid};

/// Degrees per radian, for showing laws built in radians in the slides' degrees.
pub const TO_DEG: f64 = 180.0 / PI;

/// A table of t, q, q', q'', q''' at the given times, each derivative multiplied by `unit`.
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

/// The slides' absolute-time coefficients a0, a1, … in `unit`.
pub fn coefficients_in(p: &Polynomial, unit: f64) -> String {
    let list: Vec<String> = p.coefficients().iter().map(|a| fmt(a * unit)).collect();
    format!("a = [{}]\n", list.join(", "))
}

/// One line per knot: its time, the path's position (divided by `scale`) and the joints.
pub fn knots<J: AsRef<[f64]>>(knots: &[Knot<J>], scale: f64) -> String {
    let mut out = String::new();
    for k in knots {
        let p = k.pose.translation.vector / scale;
        let q: Vec<String> = k.joints.as_ref().iter().map(|q| fmt(*q)).collect();
        out += &format!(
            "{} | {}, {}, {} | {}\n",
            fmt(k.time),
            fmt(p.x),
            fmt(p.y),
            fmt(p.z),
            q.join(", ")
        );
    }
    out
}

/// A pipeline report for a snapshot: every figure through [`fmt`] (12 significant digits,
/// rounding residue below 1e-10 shown as 0), so that only real changes show.
pub fn report(r: &knotpath::pipeline::PipelineReport) -> String {
    let dev = |name: &str, d: &knotpath::cartesian::DeviationReport| {
        format!(
            "{name}: {} m at {} s, {} rad at {} s ({} samples)\n",
            fmt(d.position),
            fmt(d.position_time),
            fmt(d.orientation),
            fmt(d.orientation_time),
            d.samples
        )
    };
    let mut out = format!(
        "{:?}: {} segments, {} lines, {} knots ({} added), {} intervals not met\n",
        r.spline, r.segments, r.lines, r.knots, r.added_knots, r.unmet
    );
    out += &dev("knot midpoints", &r.midpoint_deviation);
    out += &dev("joint-space lines", &r.line_deviation);
    out += &dev("splines", &r.spline_deviation);
    out += &format!(
        "splines between the samples: <= {} m, <= {} rad ({} instants per interval)\n",
        fmt(r.spline_bound.position),
        fmt(r.spline_bound.orientation),
        r.check_samples
    );
    if let Some(s) = &r.stability {
        out += &format!(
            "recursion: max ratio {} at piece {}; position growth {} amplification {} flagged {}; velocity growth {} amplification {} over threshold {}\n",
            fmt(s.max_ratio),
            s.max_ratio_piece,
            fmt(s.position.factor),
            fmt(s.position.amplification),
            s.flagged(),
            fmt(s.velocity.factor),
            fmt(s.velocity.amplification),
            s.velocity.exceeds_threshold
        );
    }
    if let Some(s) = &r.nearest_singularity {
        out += &format!(
            "nearest singularity: {} margin {} at {} s\n",
            s.singularity.name(),
            fmt(s.margin),
            fmt(s.time)
        );
    }
    for (j, s) in r.joints.iter().enumerate() {
        out += &format!(
            "joint {}: ends ({}, {}) -> ({}, {}); peak q' {} at {}, q'' {} at {}; jumps {} {} {} {}; error {}\n",
            j + 1,
            fmt(s.start.velocity),
            fmt(s.start.acceleration),
            fmt(s.end.velocity),
            fmt(s.end.acceleration),
            fmt(s.peak_velocity.value),
            fmt(s.peak_velocity.time),
            fmt(s.peak_acceleration.value),
            fmt(s.peak_acceleration.time),
            fmt(s.continuity.position.value),
            fmt(s.continuity.velocity.value),
            fmt(s.continuity.acceleration.value),
            fmt(s.continuity.jerk.value),
            fmt(s.spline_error)
        );
        out += &format!(
            "  path: peak q' {} at {}, q'' {} at {}; spline q'' at the same instants {}, ratio {}\n",
            fmt(s.path_peak_velocity.value),
            fmt(s.path_peak_velocity.time),
            fmt(s.path_peak_acceleration.value),
            fmt(s.path_peak_acceleration.time),
            fmt(s.sampled_peak_acceleration.value),
            fmt(s.acceleration_ratio)
        );
        if let Some(m) = &s.motor {
            out += &format!(
                "  motor: step {} rad, max error {} rad at {} s, rms {} rad, end {} rad, {} steps, {} reversals, peak {} steps/s, limit {:?}\n",
                fmt(m.resolution),
                fmt(m.max_error),
                fmt(m.max_error_time),
                fmt(m.rms_error),
                fmt(m.end_error),
                m.steps,
                m.reversals,
                fmt(m.peak_step_rate),
                m.limit.map(|l| (
                    l.first,
                    fmt(l.first_time),
                    fmt(l.last_time),
                    l.rate_steps,
                    l.acceleration_steps
                ))
            );
        }
    }
    out
}

/// A 2R line whose X law leaves and arrives moving: X from 0.35 to 0.0 m in 2 s with end
/// velocities −0.3 and −0.1 m/s, on Y = 0.5 X + 0.1 (0.445 m and 0.1 m from the base).
pub fn moving_line() -> impl CartesianPath + Clone {
    let x = Polynomial::cubic(
        0.0,
        2.0,
        Endpoint::new(0.35, -0.3),
        Endpoint::new(0.0, -0.1),
    )
    .expect("valid law");
    GraphCurve::planar(x, affine(0.5, 0.1), UnitQuaternion::identity()).expect("valid path")
}
