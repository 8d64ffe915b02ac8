//! The whole pipeline on the thesis's case: the PUMA 560 along the cycloid (knotpath-cartesian's
//! reconstruction), knots within the thesis's tolerances, a spline per joint by each method,
//! and the splines tracked by the Table IV motors behind the PUMA's gears.
//!
//! The thesis's own runs (Procedures 1 and 2 at rest) are reported only: their splines leave
//! the orientation tolerance near the ends, and at rest they need accelerations far beyond the
//! arm's. The other runs have their checks enforced (the default); Procedure 2 with the path's
//! end states then fails, saying why.
//!
//! `cargo run --release -p knotpath --example pipeline`

use knotpath::cartesian::ThesisCycloid;
use knotpath::cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath::pipeline::{EndStates, OutputChecks, Pipeline, SplineChoice};
use knotpath::tracking::TrackingSettings;
use knotpath::tracking::table_iv::thesis_motors;

fn main() {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let motors = thesis_motors();
    for (spline, ends, checks) in [
        (
            SplineChoice::Procedure1,
            EndStates::Rest,
            OutputChecks::Report,
        ),
        (
            SplineChoice::Procedure2,
            EndStates::Rest,
            OutputChecks::Report,
        ),
        (
            SplineChoice::Procedure1,
            EndStates::Path,
            OutputChecks::Report,
        ),
        (
            SplineChoice::Procedure1,
            EndStates::Path,
            OutputChecks::Enforce,
        ),
        (
            SplineChoice::Procedure2,
            EndStates::Path,
            OutputChecks::Enforce,
        ),
        (
            SplineChoice::Reference,
            EndStates::Path,
            OutputChecks::Enforce,
        ),
    ] {
        let plan = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
            .settings(thesis_settings())
            .spline(spline)
            .end_states(ends.clone())
            .checks(checks)
            .motors(&motors, TrackingSettings::default())
            .plan();
        println!("== {spline:?}, end states {ends:?}, checks {checks:?}");
        match plan {
            Ok(plan) => println!("{}", plan.report),
            Err(e) => println!("refused: {e}\n"),
        }
    }
}
