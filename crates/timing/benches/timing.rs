//! The time scaling's cost on the toppra reference problem (tests/data/toppra_reference.txt):
//! 6 joints through 10 random waypoints by the not-a-knot spline, at 100 and 1000 grid points,
//! the plain TOPP-RA law and the checked, refined one (the default); and the facade's thesis
//! case (tests/data/thesis_knots.txt): six quintic splines through 33 knots within the arm's
//! limits, its knots on the grid, at the default options (what `Pipeline::time_scaling` does).

#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use knotpath_profiles::{Limits, Trajectory};
use knotpath_splines::{CubicBoundary, InterpolatingCubic};
use knotpath_timing::{TimingOptions, time_optimal, time_optimal_with};

#[path = "../tests/common/thesis.rs"]
mod thesis;

fn reference() -> (Trajectory<InterpolatingCubic>, Vec<Limits>) {
    let text = include_str!("../tests/data/toppra_reference.txt");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .take(10)
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect();
    let times: Vec<f64> = (0..10).map(|i| f64::from(i) / 9.0).collect();
    let path = InterpolatingCubic::trajectory(&times, &rows, CubicBoundary::NotAKnot).unwrap();
    let limits = [3.0, 3.0, 3.0, 6.0, 6.0, 6.0]
        .iter()
        .zip([10.0, 10.0, 10.0, 20.0, 20.0, 20.0])
        .map(|(&velocity, acceleration)| Limits {
            velocity,
            acceleration,
        })
        .collect();
    (path, limits)
}

fn bench(c: &mut Criterion) {
    let (path, limits, knots) = thesis::thesis();
    let options = TimingOptions::default();
    c.bench_function("thesis case, quintic, default options", |b| {
        b.iter(|| time_optimal_with(&path, &limits, &knots, &[], &options).unwrap());
    });
    let (path, limits) = reference();
    for points in [100, 1000] {
        let plain = TimingOptions {
            grid_points: points,
            check_samples: 0,
            ..TimingOptions::default()
        };
        c.bench_function(&format!("toppra case, {points} points, plain"), |b| {
            b.iter(|| time_optimal(&path, &limits, &plain).unwrap());
        });
        let checked = TimingOptions {
            grid_points: points,
            ..TimingOptions::default()
        };
        c.bench_function(&format!("toppra case, {points} points, checked"), |b| {
            b.iter(|| time_optimal(&path, &limits, &checked).unwrap());
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
