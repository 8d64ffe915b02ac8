//! Speed of the command's work on each shipped job, in memory: parse, check, plan, sample at
//! the job's rate and stream the CSV, JSON, knot table and report to sinks (no file is
//! written).

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use knotpath_cli::examples::SHIPPED;
use knotpath_cli::render_text;

fn benches(c: &mut Criterion) {
    for job in &SHIPPED {
        let path = Path::new(job.path);
        c.bench_function(&format!("job {}", job.name), |b| {
            b.iter(|| render_text(black_box(job.text), path));
        });
    }
}

criterion_group!(jobs, benches);
criterion_main!(jobs);
