//! Speed of many jobs at once: 16 requests of the thesis's case as the shipped job plans it
//! (Procedure 1, the path's own end states, enforced checks, the Table IV motors), planned
//! one after another (`many/serial`) and by the facade's `plan_many` (`many/plan_many`,
//! rayon's pool: one thread per core unless `RAYON_NUM_THREADS` says otherwise); and the
//! command's own work on 16 thesis jobs in memory, one after another and across the cores.

#![allow(clippy::unwrap_used)] // helpers of a bench

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use knotpath::cartesian::ThesisCycloid;
use knotpath::cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath::pipeline::{EndStates, Pipeline, SplineChoice, plan_many};
use knotpath::tracking::TrackingSettings;
use knotpath::tracking::table_iv::thesis_motors;
use knotpath_cli::examples::find;
use knotpath_cli::render_text;
use rayon::prelude::*;

/// The requests planned at once.
const JOBS: usize = 16;

fn benches(c: &mut Criterion) {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let motors = thesis_motors();
    let request = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
        .settings(thesis_settings())
        .spline(SplineChoice::Procedure1)
        .end_states(EndStates::Path)
        .motors(&motors, TrackingSettings::default());
    let requests = vec![request; JOBS];
    println!(
        "many: {JOBS} thesis requests, {} threads",
        rayon::current_num_threads()
    );
    let mut group = c.benchmark_group("many");
    group.sample_size(10);
    group.bench_function("serial", |b| {
        b.iter(|| {
            black_box(&requests)
                .iter()
                .map(Pipeline::plan)
                .collect::<Vec<_>>()
        });
    });
    group.bench_function("plan_many", |b| {
        b.iter(|| plan_many(black_box(&requests)));
    });
    let job = find("thesis-cycloid").unwrap();
    let jobs = vec![job.text; JOBS];
    let path = Path::new(job.path);
    group.bench_function("jobs serial", |b| {
        b.iter(|| {
            black_box(&jobs)
                .iter()
                .map(|text| render_text(text, path).map(|r| r.samples))
                .collect::<Vec<_>>()
        });
    });
    group.bench_function("jobs parallel", |b| {
        b.iter(|| {
            black_box(&jobs)
                .par_iter()
                .map(|text| render_text(text, path).map(|r| r.samples))
                .collect::<Vec<_>>()
        });
    });
    group.finish();
}

criterion_group!(many, benches);
criterion_main!(many);
