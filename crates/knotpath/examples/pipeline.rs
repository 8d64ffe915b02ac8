//! The whole pipeline on the thesis's case: the PUMA 560 along the cycloid (knotpath-cartesian's
//! reconstruction), knots within the thesis's tolerances, a spline per joint by each method,
//! and the splines tracked by the Table IV motors behind the PUMA's gears.
//!
//! `cargo run --release -p knotpath --example pipeline`

use knotpath::cartesian::{THESIS_CONFIGURATION, THESIS_TOLERANCES, ThesisCycloid, thesis_arm};
use knotpath::pipeline::{EndStates, Pipeline, PipelineError, SplineChoice};
use knotpath::tracking::{TrackingSettings, thesis_motors};

fn main() -> Result<(), PipelineError> {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let motors = thesis_motors();
    for (spline, ends) in [
        (SplineChoice::Procedure1, EndStates::Rest),
        (SplineChoice::Procedure2, EndStates::Rest),
        (SplineChoice::Procedure1, EndStates::Path),
        (SplineChoice::Reference, EndStates::Path),
    ] {
        let plan = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
            .spline(spline)
            .end_states(ends.clone())
            .motors(&motors, TrackingSettings::default())
            .plan()?;
        println!("== {spline:?}, end states {ends:?}");
        println!("{}", plan.report);
    }
    Ok(())
}
