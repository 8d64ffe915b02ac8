//! Speed of the avoidance crate: the paper's two examples planned, the dense certified check
//! of a plan, and one pose's clearances.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use knotpath_avoidance::{Settings, paper, plan_points, pose_clearance, verify};

fn benches(c: &mut Criterion) {
    let arm = paper::arm();
    let Ok(obstacle) = paper::obstacle() else {
        return;
    };
    let settings = Settings::default();
    for (name, example) in [
        ("example 1", paper::EXAMPLE_1),
        ("example 2", paper::EXAMPLE_2),
    ] {
        let (p0, pf) = paper::end_points(example);
        c.bench_function(&format!("plan {name}"), |b| {
            b.iter(|| plan_points(&arm, &obstacle, black_box(&p0), black_box(&pf), &settings));
        });
        if let Ok(found) = plan_points(&arm, &obstacle, &p0, &pf, &settings) {
            c.bench_function(&format!("verify {name}, 2000 samples"), |b| {
                b.iter(|| verify(&arm, &obstacle, black_box(&found.trajectory), 2000));
            });
        }
    }
    let q = [0.1, 0.4, -0.8];
    c.bench_function("pose clearance (3 links, sphere and cube)", |b| {
        b.iter(|| pose_clearance(&arm, &obstacle, black_box(&q)));
    });
}

criterion_group!(avoidance, benches);
criterion_main!(avoidance);
