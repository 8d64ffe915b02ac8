//! Plans one of the benchmarked pipeline cases N times, for instruction counts that do not
//! depend on the machine's load (docs/pipeline.md §7):
//!
//! ```text
//! cargo build --release -p knotpath --example plan_cost
//! valgrind --tool=callgrind target/release/examples/plan_cost thesis-p1 10
//! ```
//!
//! Cases: `thesis-p1` (Procedure 1, path end states, enforced), `thesis-reference` (the same
//! with the reference spline), `thesis-timed` (the reference time-scaled to the arm's limits),
//! `thesis-motors` (Procedure 1 enforced, the six Table IV motors) and `example-363` (the
//! slides' 2R line, reference, enforced). The count over N plans, less that over one, divided
//! by N − 1, is one plan's.

use std::process::ExitCode;

use knotpath::cartesian::ThesisCycloid;
use knotpath::cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath::kinematics::Elbow;
use knotpath::pipeline::{EndStates, Pipeline, SplineChoice};
use knotpath::slides;
use knotpath::timing::TimingOptions;
use knotpath::tracking::TrackingSettings;
use knotpath::tracking::table_iv::thesis_motors;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let (Some(case), Some(Ok(n))) = (args.get(1), args.get(2).map(|n| n.parse::<usize>())) else {
        eprintln!("usage: plan_cost <case> <plans>");
        return ExitCode::from(2);
    };
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let thesis = |choice| {
        Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
            .settings(thesis_settings())
            .spline(choice)
            .end_states(EndStates::Path)
    };
    let result = match case.as_str() {
        "thesis-p1" => repeat(n, || thesis(SplineChoice::Procedure1).plan().map(drop)),
        "thesis-reference" => repeat(n, || thesis(SplineChoice::Reference).plan().map(drop)),
        "thesis-timed" => {
            let request = thesis(SplineChoice::Reference).time_scaling(TimingOptions::default());
            repeat(n, || request.plan().map(drop))
        }
        "thesis-motors" => {
            let request = thesis(SplineChoice::Procedure1)
                .motors(&thesis_motors(), TrackingSettings::default());
            repeat(n, || request.plan().map(drop))
        }
        "example-363" => match slides::example_363() {
            Ok((arm, path)) => {
                let request =
                    Pipeline::new(&arm, Elbow::Down, &path, slides::EXAMPLE_363_TOLERANCES)
                        .settings(slides::example_363_settings())
                        .spline(SplineChoice::Reference);
                repeat(n, || request.plan().map(drop))
            }
            Err(e) => Err(e.into()),
        },
        other => {
            eprintln!("unknown case {other}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::FAILURE
        }
    }
}

/// Runs `plan` `n` times; the first error ends it.
fn repeat(
    n: usize,
    mut plan: impl FnMut() -> Result<(), knotpath::pipeline::PipelineError>,
) -> Result<(), Box<dyn std::error::Error>> {
    for _ in 0..n {
        std::hint::black_box(plan())?;
    }
    Ok(())
}
