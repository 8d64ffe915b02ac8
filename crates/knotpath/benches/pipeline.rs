//! Speed of the facade's pipeline: the thesis's case planned (knots, six splines, their
//! report) with each spline method, with and without the Table IV motors, and the slides'
//! Example 363; and one spline's exact peak and continuity.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use knotpath::cartesian::ThesisCycloid;
use knotpath::cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath::kinematics::Elbow;
use knotpath::pipeline::{EndStates, OutputChecks, Pipeline, SplineChoice};
use knotpath::slides;
use knotpath::timing::TimingOptions;
use knotpath::tracking::TrackingSettings;
use knotpath::tracking::table_iv::thesis_motors;

fn benches(c: &mut Criterion) {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    for checks in [OutputChecks::Enforce, OutputChecks::Report] {
        for choice in [
            SplineChoice::Procedure1,
            SplineChoice::Procedure2,
            SplineChoice::Reference,
        ] {
            let request = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
                .settings(thesis_settings())
                .spline(choice)
                .end_states(EndStates::Path)
                .checks(checks);
            // Procedure 2 with enforced checks fails (joint 1's acceleration past its limit):
            // the time measured is that of finding so.
            c.bench_function(&format!("thesis case, {choice:?}, {checks:?}"), |b| {
                b.iter(|| black_box(&request).plan());
            });
        }
    }
    // Where the time goes: the same request with the dense check at its enforced minimum
    // of 16 instants per interval instead of 64 (a different result, for comparison only).
    let sparse = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
        .settings(thesis_settings())
        .spline(SplineChoice::Reference)
        .end_states(EndStates::Path)
        .check_samples(knotpath::pipeline::MIN_ENFORCED_CHECK_SAMPLES);
    c.bench_function("thesis case, Reference, Enforce, 16 check samples", |b| {
        b.iter(|| black_box(&sparse).plan());
    });
    let timed = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
        .settings(thesis_settings())
        .time_scaling(TimingOptions::default());
    c.bench_function(
        "thesis case, Reference, Enforce, time-scaled (arm limits)",
        |b| {
            b.iter(|| black_box(&timed).plan());
        },
    );
    let tracked = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
        .settings(thesis_settings())
        .spline(SplineChoice::Procedure1)
        .end_states(EndStates::Rest)
        .checks(OutputChecks::Report)
        .motors(&thesis_motors(), TrackingSettings::default());
    c.bench_function("thesis case, Procedure1 at rest, Report, six motors", |b| {
        b.iter(|| black_box(&tracked).plan());
    });
    if let Ok((arm, path)) = slides::example_363() {
        for (choice, checks) in [
            (SplineChoice::Reference, OutputChecks::Enforce),
            (SplineChoice::Procedure1, OutputChecks::Report),
        ] {
            let request = Pipeline::new(&arm, Elbow::Down, &path, slides::EXAMPLE_363_TOLERANCES)
                .settings(slides::example_363_settings())
                .spline(choice)
                .checks(checks);
            c.bench_function(&format!("example 363, {choice:?}, {checks:?}"), |b| {
                b.iter(|| black_box(&request).plan());
            });
        }
    }
    if let Ok(plan) = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
        .settings(thesis_settings())
        .spline(SplineChoice::Procedure1)
        .checks(OutputChecks::Report)
        .plan()
    {
        let spline = &plan.splines[0];
        c.bench_function("peak acceleration of a 32-piece quartic", |b| {
            b.iter(|| black_box(spline).peak(2));
        });
        c.bench_function("continuity of a 32-piece quartic", |b| {
            b.iter(|| black_box(spline).continuity());
        });
    }
}

criterion_group!(pipeline, benches);
criterion_main!(pipeline);
