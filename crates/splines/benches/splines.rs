//! Criterion benches of the splines: building through 100 knots (Procedures 1 and 2, Chang's
//! method, the quintic reference, the via-point cubics, the interpolating C² cubic), the
//! interpolating cubic through 10 and 1000 knots, and evaluating a sample, with the cursor
//! (monotone times) and by binary search (random times); building through 33 knots (every
//! method), and on those 32 pieces the exact peaks and ranges of a quartic and of the quintic,
//! `continuity()` and `chord_deviation()`.
//!
//! `cargo bench -p knotpath-splines`

use std::hint::black_box;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use knotpath_profiles::Profile;
use knotpath_splines::{
    CubicBoundary, CubicSpline, EndState, InterpolatingCubic, QuarticSpline, QuinticSpline,
};

/// 100 knots at slightly uneven times, values of a smooth joint motion.
fn knots() -> (Vec<f64>, Vec<f64>) {
    knots_of(100)
}

/// `n` knots 0.01 s apart on average, slightly uneven, values of a smooth joint motion.
fn knots_of(n: usize) -> (Vec<f64>, Vec<f64>) {
    let times: Vec<f64> = (0..n)
        .map(|i| {
            let i = i as f64;
            0.01 * i + 0.002 * (0.7 * i).sin()
        })
        .collect();
    let values = times
        .iter()
        .map(|t| -2.92 - 0.14 * t + 0.05 * (6.0 * t).sin())
        .collect();
    (times, values)
}

const START: EndState = EndState::REST;
const END: EndState = EndState {
    velocity: -0.1,
    acceleration: 0.2,
};

fn build(c: &mut Criterion) {
    let (t, y) = knots();
    let mut g = c.benchmark_group("build through 100 knots");
    g.bench_function("procedure 1", |b| {
        b.iter(|| QuarticSpline::procedure1(black_box(&t), black_box(&y), START, END))
    });
    g.bench_function("procedure 2", |b| {
        b.iter(|| QuarticSpline::procedure2(black_box(&t), black_box(&y), START, END))
    });
    g.bench_function("chang", |b| {
        b.iter(|| QuarticSpline::chang(black_box(&t), black_box(&y), START, START, END))
    });
    g.bench_function("quintic reference (block Cholesky)", |b| {
        b.iter(|| QuinticSpline::clamped(black_box(&t), black_box(&y), START, END))
    });
    g.bench_function("via-point cubics (heuristic velocities)", |b| {
        b.iter(|| CubicSpline::with_heuristic(black_box(&t), black_box(&y), 0.0, 0.0))
    });
    g.bench_function("interpolating cubic (not-a-knot, Thomas sweep)", |b| {
        b.iter(|| InterpolatingCubic::new(black_box(&t), black_box(&y), CubicBoundary::NotAKnot))
    });
    g.finish();
}

fn build_interpolating(c: &mut Criterion) {
    let mut g = c.benchmark_group("interpolating cubic");
    for n in [10, 1000] {
        let (t, y) = knots_of(n);
        for (name, boundary) in [
            ("not-a-knot", CubicBoundary::NotAKnot),
            ("natural", CubicBoundary::Natural),
            (
                "clamped",
                CubicBoundary::Clamped {
                    start: 0.0,
                    end: -0.1,
                },
            ),
        ] {
            g.bench_function(format!("{n} knots, {name}"), |b| {
                b.iter(|| InterpolatingCubic::new(black_box(&t), black_box(&y), boundary))
            });
        }
    }
    g.finish();
}

fn evaluate(c: &mut Criterion) {
    let (t, y) = knots();
    let Ok(spline) = QuarticSpline::procedure1(&t, &y, START, END) else {
        panic!("the bench knots are valid");
    };
    let (t0, tf) = (spline.start_time(), spline.end_time());
    // 1,000 samples per iteration, so the figures below are per 1,000 samples.
    let monotone: Vec<f64> = (0..1000)
        .map(|k| t0 + (tf - t0) * k as f64 / 999.0)
        .collect();
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let random: Vec<f64> = (0..1000)
        .map(|_| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            t0 + (tf - t0) * (state >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect();
    let mut g = c.benchmark_group("quartic, 1000 samples");
    g.bench_function("cursor, increasing times", |b| {
        b.iter_batched(
            || spline.cursor(),
            |mut cursor| {
                let mut sum = 0.0;
                for &t in &monotone {
                    sum += cursor.state(black_box(t)).acceleration;
                }
                sum
            },
            BatchSize::SmallInput,
        )
    });
    g.bench_function("binary search, random times", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &t in &random {
                sum += spline.state(black_box(t)).acceleration;
            }
            sum
        })
    });
    g.bench_function("binary search, increasing times", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &t in &monotone {
                sum += spline.state(black_box(t)).acceleration;
            }
            sum
        })
    });
    g.finish();
}

/// Building through 33 knots (32 pieces): every method.
fn build_33(c: &mut Criterion) {
    let (t, y) = knots_of(33);
    let mut g = c.benchmark_group("build through 33 knots");
    g.bench_function("procedure 1", |b| {
        b.iter(|| QuarticSpline::procedure1(black_box(&t), black_box(&y), START, END))
    });
    g.bench_function("procedure 2", |b| {
        b.iter(|| QuarticSpline::procedure2(black_box(&t), black_box(&y), START, END))
    });
    g.bench_function("chang", |b| {
        b.iter(|| QuarticSpline::chang(black_box(&t), black_box(&y), START, START, END))
    });
    g.bench_function("reference quintic", |b| {
        b.iter(|| QuinticSpline::clamped(black_box(&t), black_box(&y), START, END))
    });
    g.bench_function("via-point cubics (heuristic velocities)", |b| {
        b.iter(|| CubicSpline::with_heuristic(black_box(&t), black_box(&y), 0.0, 0.0))
    });
    g.bench_function("interpolating cubic (not-a-knot)", |b| {
        b.iter(|| InterpolatingCubic::new(black_box(&t), black_box(&y), CubicBoundary::NotAKnot))
    });
    g.finish();
}

/// Exact peaks and ranges, breakpoint jumps and chord deviation of the 32-piece quartic
/// (Procedure 1) and quintic reference through 33 knots.
fn extrema(c: &mut Criterion) {
    let (t, y) = knots_of(33);
    let (Ok(quartic), Ok(quintic)) = (
        QuarticSpline::procedure1(&t, &y, START, END),
        QuinticSpline::clamped(&t, &y, START, END),
    ) else {
        panic!("the bench knots are valid");
    };
    let mut g = c.benchmark_group("32-piece quartic");
    let pieces = quartic.piecewise();
    for d in 0..3 {
        g.bench_function(format!("peak({d})"), |b| {
            b.iter(|| black_box(pieces).peak(black_box(d)))
        });
    }
    g.bench_function("range(2)", |b| {
        b.iter(|| black_box(pieces).range(black_box(2)))
    });
    g.bench_function("continuity()", |b| {
        b.iter(|| black_box(pieces).continuity())
    });
    g.bench_function("chord_deviation()", |b| {
        b.iter(|| black_box(&quartic).chord_deviation())
    });
    g.finish();
    let mut g = c.benchmark_group("32-piece quintic");
    let pieces = quintic.piecewise();
    for d in 0..3 {
        g.bench_function(format!("peak({d})"), |b| {
            b.iter(|| black_box(pieces).peak(black_box(d)))
        });
    }
    g.bench_function("range(2)", |b| {
        b.iter(|| black_box(pieces).range(black_box(2)))
    });
    g.bench_function("continuity()", |b| {
        b.iter(|| black_box(pieces).continuity())
    });
    g.bench_function("chord_deviation()", |b| {
        b.iter(|| black_box(&quintic).chord_deviation())
    });
    g.finish();
}

criterion_group!(
    benches,
    build,
    build_interpolating,
    evaluate,
    build_33,
    extrema
);
criterion_main!(benches);
