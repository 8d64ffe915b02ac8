//! Criterion benches of the Cartesian approximation: the whole thesis cycloid case (the
//! thesis's midpoint procedure, and the default with the dense check), its stages, and the
//! evaluations the algorithm repeats.
//!
//! `cargo bench -p knotpath-cartesian`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use knotpath_cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_SEGMENTATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath_cartesian::{
    CartesianPath, KnotCheck, KnotSearch, Settings, ThesisCycloid, approximate, min_polygon_sides,
    segment_by_curvature,
};

fn whole(c: &mut Criterion) {
    let arm = thesis_arm();
    let path = ThesisCycloid::thesis();
    let mut g = c.benchmark_group("thesis cycloid, whole approximation");
    let default = thesis_settings();
    for (name, check, search, samples) in [
        (
            "the thesis's procedure (midpoint check; 7 dense samples reported)",
            KnotCheck::Midpoint,
            KnotSearch::Bisection,
            default.dense_samples,
        ),
        (
            "the thesis's procedure, 1 dense sample reported",
            KnotCheck::Midpoint,
            KnotSearch::Bisection,
            1,
        ),
        (
            "dense check (the default settings, the thesis's segmentation)",
            KnotCheck::Dense,
            KnotSearch::Bisection,
            default.dense_samples,
        ),
        (
            "dense check, scaled search",
            KnotCheck::Dense,
            KnotSearch::Scaled,
            default.dense_samples,
        ),
        (
            "dense check, 15 samples",
            KnotCheck::Dense,
            KnotSearch::Bisection,
            15,
        ),
    ] {
        let settings = Settings {
            check,
            search,
            dense_samples: samples,
            ..default
        };
        g.bench_function(name, |b| {
            b.iter(|| {
                approximate(
                    black_box(&arm),
                    THESIS_CONFIGURATION,
                    black_box(&path),
                    &THESIS_TOLERANCES,
                    &settings,
                )
            })
        });
    }
    g.finish();
}

fn stages(c: &mut Criterion) {
    let path = ThesisCycloid::thesis();
    let arm = thesis_arm();
    let mut g = c.benchmark_group("thesis cycloid, stages");
    g.bench_function("segmentation (section 3.2)", |b| {
        b.iter(|| segment_by_curvature(black_box(&path), Some(THESIS_SEGMENTATION.curvature), 2))
    });
    g.bench_function("N* (eq 17)", |b| {
        b.iter(|| min_polygon_sides(black_box(THESIS_SEGMENTATION.polygon_area)))
    });
    g.bench_function("path pose", |b| {
        b.iter(|| black_box(&path).pose(black_box(0.37)))
    });
    g.bench_function("curvature (eq 16)", |b| {
        b.iter(|| black_box(&path).curvature(black_box(0.37)))
    });
    let pose = path.pose(0.37);
    g.bench_function("inverse kinematics of a knot", |b| {
        b.iter(|| {
            knotpath_kinematics::Arm::inverse(
                black_box(&arm),
                black_box(&pose),
                THESIS_CONFIGURATION,
            )
        })
    });
    g.finish();
}

criterion_group!(benches, whole, stages);
criterion_main!(benches);
