//! The spline stage: joint 1's knots of the thesis's cycloid case joined by each method
//! (Procedures 1 and 2 at rest at both ends, as in the thesis's Figures 8 and 9, and the
//! least-jerk reference), with each spline's exact peaks, continuity and tracking error.
//!
//! `cargo run --release -p knotpath --example splines`

use knotpath::cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath::cartesian::{ThesisCycloid, approximate};
use knotpath::pipeline::SplineChoice;
use knotpath::splines::EndState;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let knots = approximate(
        &thesis_arm(),
        THESIS_CONFIGURATION,
        &ThesisCycloid::thesis(),
        &THESIS_TOLERANCES,
        &thesis_settings(),
    )?;
    let (times, q1) = (knots.times(), knots.joint(0));
    println!(
        "joint 1 over {} knots, {:.4} to {:.4} rad",
        times.len(),
        q1[0],
        q1[q1.len() - 1]
    );
    for choice in [
        SplineChoice::Procedure1,
        SplineChoice::Procedure2,
        SplineChoice::Reference,
    ] {
        let spline = choice.fit(&times, &q1, EndState::REST, EndState::REST)?;
        let (v, a, c) = (spline.peak(1), spline.peak(2), spline.continuity());
        println!(
            "{choice:?}: {} pieces; peak |q'| {:.4} rad/s at {:.4} s, |q''| {:.4} rad/s^2 at {:.4} s; \
             largest jump of q'' {:.1e}, of q''' {:.3e}; tracking error {:.4e} rad^2 s",
            spline.piece_count(),
            v.value.abs(),
            v.time,
            a.value.abs(),
            a.time,
            c.acceleration.value.abs(),
            c.jerk.value.abs(),
            spline.chord_deviation().total
        );
    }
    Ok(())
}
