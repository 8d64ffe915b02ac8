//! Criterion benches of the hot paths: building a quintic and evaluating a law.
//!
//! `cargo bench -p knotpath-profiles`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use knotpath_profiles::{
    Boundary, Condition, Endpoint, Harmonic, Limits, Polynomial, Profile, Trapezoidal,
};

fn build(c: &mut Criterion) {
    let mut g = c.benchmark_group("build");
    g.bench_function("quintic", |b| {
        b.iter(|| {
            Polynomial::quintic(
                black_box(0.0),
                black_box(1.0),
                black_box(Boundary::new(0.1, 0.0, 0.0)),
                black_box(Boundary::new(0.9, 0.2, -0.1)),
            )
        })
    });
    g.bench_function("quintic at t0 = 1000", |b| {
        b.iter(|| {
            Polynomial::quintic(
                black_box(1000.0),
                black_box(1001.0),
                black_box(Boundary::new(0.1, 0.0, 0.0)),
                black_box(Boundary::new(0.9, 0.2, -0.1)),
            )
        })
    });
    g.bench_function("cubic", |b| {
        b.iter(|| {
            Polynomial::cubic(
                black_box(0.0),
                black_box(1.0),
                black_box(Endpoint::new(0.1, 0.0)),
                black_box(Endpoint::new(0.9, 0.2)),
            )
        })
    });
    let conditions = [
        Condition::position(0.0, 0.1),
        Condition::velocity(0.0, 0.0),
        Condition::acceleration(0.0, 0.0),
        Condition::position(1.0, 0.9),
        Condition::velocity(1.0, 0.2),
        Condition::acceleration(1.0, -0.1),
    ];
    g.bench_function("quintic from conditions (faer)", |b| {
        b.iter(|| Polynomial::from_conditions(black_box(&conditions)))
    });
    let limits = Limits {
        velocity: 1.0,
        acceleration: 2.0,
    };
    g.bench_function("trapezoidal time-optimal", |b| {
        b.iter(|| Trapezoidal::time_optimal(black_box(0.0), black_box(0.0), black_box(3.0), limits))
    });
    g.finish();
}

fn evaluate(c: &mut Criterion) {
    let mut g = c.benchmark_group("evaluate");
    let quintic = Polynomial::quintic(
        0.0,
        1.0,
        Boundary::new(0.1, 0.0, 0.0),
        Boundary::new(0.9, 0.2, -0.1),
    )
    .expect("valid quintic");
    g.bench_function("quintic position+velocity+acceleration", |b| {
        b.iter(|| {
            let s = quintic.state(black_box(0.37));
            (s.position, s.velocity, s.acceleration)
        })
    });
    g.bench_function("quintic position", |b| {
        b.iter(|| quintic.position(black_box(0.37)))
    });
    let harmonic = Harmonic::rest_to_rest(0.0, 1.0, 0.1, 0.9).expect("valid harmonic");
    g.bench_function("harmonic state", |b| {
        b.iter(|| harmonic.state(black_box(0.37)))
    });
    let trapezoid = Trapezoidal::with_blend(0.0, 1.0, 0.1, 0.9, 0.2).expect("valid trapezoid");
    g.bench_function("trapezoidal state", |b| {
        b.iter(|| trapezoid.state(black_box(0.37)))
    });
    g.finish();
}

criterion_group!(benches, build, evaluate);
criterion_main!(benches);
