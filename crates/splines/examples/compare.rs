//! Compares Procedures 1 and 2, Chang's method and the least-jerk quintic reference on the same
//! knots: tracking error against the chords, peak |acceleration| and |jerk|, and the stability
//! report (the largest ratio, marked where it passes a threshold, and the amplification in the
//! position and the velocity sense). Prints the Markdown tables of docs/splines.md.
//!
//! `cargo run -p knotpath-splines --example compare`

use std::f64::consts::TAU;

use knotpath_profiles::Profile;
use knotpath_splines::{EndState, QuarticSpline, QuinticSpline, SplineError};

/// One knot set of the comparison.
struct Case {
    name: &'static str,
    times: Vec<f64>,
    values: Vec<f64>,
    start: EndState,
    end: EndState,
}

fn cases() -> Vec<Case> {
    // A joint-1-like motion of the thesis's cycloid case (Figure 8 spans about −2.92 to
    // −3.06 rad): a cycloidal law between those values, knots denser where it bends.
    let law = |t: f64| {
        let theta = TAU * t;
        -2.92 - 0.14 * (theta - theta.sin()) / TAU
    };
    let thesis_times = vec![0.01, 0.1, 0.2, 0.3, 0.42, 0.55, 0.68, 0.8, 0.9, 1.0];
    let uneven_times = vec![0.0, 0.05, 0.1, 0.4, 0.45, 0.5, 0.9, 0.95, 1.0];
    let smooth = |t: f64| (2.0 * t).sin() + 0.3 * (5.0 * t).cos();
    let many: Vec<f64> = (0..100)
        .map(|i| {
            let i = i as f64;
            0.01 * i + 0.002 * (0.7 * i).sin()
        })
        .collect();
    vec![
        Case {
            name: "worked example (t = 0…4, y = 0 1 0.5 2 1, end v = 0.5, a = −1)",
            times: vec![0.0, 1.0, 2.0, 3.0, 4.0],
            values: vec![0.0, 1.0, 0.5, 2.0, 1.0],
            start: EndState::REST,
            end: EndState::new(0.5, -1.0),
        },
        Case {
            name: "cycloid-like joint 1, 10 knots on [0.01, 1] s, rest to rest",
            values: thesis_times.iter().map(|&t| law(t)).collect(),
            times: thesis_times,
            start: EndState::REST,
            end: EndState::REST,
        },
        Case {
            name: "intervals of 0.05 s and 0.3–0.4 s (ratios up to 8), sin 2t + 0.3 cos 5t",
            values: uneven_times.iter().map(|&t| smooth(t)).collect(),
            times: uneven_times,
            start: EndState::new(2.0, -7.5),
            end: EndState::new(-0.1, -8.0),
        },
        Case {
            name: "100 knots of the bench",
            values: many
                .iter()
                .map(|t| -2.92 - 0.14 * t + 0.05 * (6.0 * t).sin())
                .collect(),
            times: many,
            start: EndState::REST,
            end: EndState::new(-0.1, 0.2),
        },
    ]
}

/// Largest |acceleration| and |jerk| over 20,000 samples.
fn peaks(p: &impl Profile) -> (f64, f64) {
    let (t0, tf) = (p.start_time(), p.end_time());
    (0..=20_000)
        .map(|k| p.state(t0 + (tf - t0) * k as f64 / 20_000.0))
        .fold((0.0, 0.0), |(a, j), s| {
            (f64::max(a, s.acceleration.abs()), f64::max(j, s.jerk.abs()))
        })
}

fn main() -> Result<(), SplineError> {
    for case in cases() {
        let (t, y, s, e) = (&case.times, &case.values, case.start, case.end);
        println!("#### {}\n", case.name);
        println!(
            "| method | tracking error | peak \\|q̈\\| | peak \\|q⃛\\| | max ratio | amplification, position | amplification, velocity |"
        );
        println!("|---|---|---|---|---|---|---|");
        // Chang's method needs the state at the second knot: its own d* with no acceleration.
        let second = EndState::new(QuarticSpline::chang_second_velocity(t, y, 0.0)?, 0.0);
        let quartics = [
            ("Procedure 1", QuarticSpline::procedure1(t, y, s, e)?),
            ("Procedure 2", QuarticSpline::procedure2(t, y, s, e)?),
            (
                "Chang (d* at knot 1, c = 0)",
                QuarticSpline::chang(t, y, s, second, e)?,
            ),
        ];
        for (name, q) in &quartics {
            let (acc, jerk) = peaks(q);
            let st = q.stability();
            // Over 7/3 passes both thresholds; over 1.5616 only the position sense's (the flag).
            let mark = if st.velocity.exceeds_threshold {
                " (> 7/3)"
            } else if st.flagged() {
                " (> 1.56)"
            } else {
                ""
            };
            println!(
                "| {name} | {:.4e} | {acc:.4} | {jerk:.4} | {:.2}{mark} | {:.3e} | {:.3e} |",
                q.chord_deviation().total,
                st.max_ratio,
                st.position.amplification,
                st.velocity.amplification
            );
        }
        let reference = QuinticSpline::clamped(t, y, s, e)?;
        let (acc, jerk) = peaks(&reference);
        println!(
            "| quintic reference (least jerk, C⁴) | {:.4e} | {acc:.4} | {jerk:.4} | – | – | – |\n",
            reference.chord_deviation().total
        );
    }
    Ok(())
}
