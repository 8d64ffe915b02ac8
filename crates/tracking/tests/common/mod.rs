//! The thesis's joint trajectory, shared by the tests, the bench and the example: the
//! cycloid's knots (knotpath-cartesian, the thesis case's settings) and a Procedure 1 spline
//! per joint at rest at both ends (knotpath-splines), the thesis's practice.

use knotpath_cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath_cartesian::{Approximation, ThesisCycloid, approximate};
use knotpath_splines::{EndState, QuarticSpline};

/// The knots of the thesis's case and the six joint splines through them.
pub fn thesis_trajectory() -> (Approximation<[f64; 6]>, Vec<QuarticSpline>) {
    let plan = approximate(
        &thesis_arm(),
        THESIS_CONFIGURATION,
        &ThesisCycloid::thesis(),
        &THESIS_TOLERANCES,
        &thesis_settings(),
    )
    .expect("the thesis case plans");
    let times = plan.times();
    let splines = (0..6)
        .map(|j| {
            QuarticSpline::procedure1(&times, &plan.joint(j), EndState::REST, EndState::REST)
                .expect("the knot times increase")
        })
        .collect();
    (plan, splines)
}
