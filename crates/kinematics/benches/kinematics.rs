//! Criterion benches of the kinematics hot paths: PUMA 560 forward kinematics, the inverse in
//! one configuration, and all eight solutions, for both models; the SIR-1 and 2R inverses; the
//! OPW arms and the PUMA 560 side by side with rs-opw-kinematics; and the C library's sin_cos and atan2 for
//! comparison.
//!
//! `cargo bench -p knotpath-kinematics` (`-- opw` for the OPW group alone, `-- rs-opw` for
//! the PUMA 560 beside rs-opw-kinematics)

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use knotpath_kinematics::{
    Arm, Elbow, OpwPreset, Planar2R, Puma560, Puma560Dh, Sir1, Sir1Configuration,
};
use nalgebra::{Point2, Point3};
use rs_opw_kinematics::glam::{DQuat, DVec3};
use rs_opw_kinematics::kinematic_traits::Kinematics;
use rs_opw_kinematics::kinematics_impl::OPWKinematics;
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;
use rs_opw_kinematics::pose::Pose;

const Q: [f64; 6] = [0.3, 0.9, -2.1, 0.4, 0.7, -0.2];

fn puma_dh(c: &mut Criterion) {
    let arm = Puma560Dh::classic();
    let pose = arm.forward(&Q);
    let config = arm.configuration(&Q);
    let mut g = c.benchmark_group("puma560 dh");
    g.bench_function("forward", |b| b.iter(|| arm.forward(black_box(&Q))));
    g.bench_function("inverse, one configuration", |b| {
        b.iter(|| arm.inverse(black_box(&pose), black_box(config)))
    });
    g.bench_function("inverse, all eight", |b| {
        b.iter(|| arm.inverse_all(black_box(&pose)))
    });
    g.finish();
}

fn puma_thesis(c: &mut Criterion) {
    let arm = Puma560::standard();
    let q = [1.2, 0.4, 0.8, 0.4, 0.7, -0.2];
    let pose = arm.forward(&q);
    let config = arm.configuration(&q);
    let mut g = c.benchmark_group("puma560 thesis");
    g.bench_function("forward", |b| b.iter(|| arm.forward(black_box(&q))));
    g.bench_function("direct (vector and configuration)", |b| {
        b.iter(|| arm.direct(black_box(&q)))
    });
    g.bench_function("inverse, one configuration", |b| {
        b.iter(|| arm.inverse(black_box(&pose), black_box(config)))
    });
    g.bench_function("inverse, all eight", |b| {
        b.iter(|| arm.inverse_all(black_box(&pose)))
    });
    g.finish();
}

fn small_arms(c: &mut Criterion) {
    let sir1 = Sir1::paper();
    let p = Point3::new(3.0, 0.5, -1.0);
    let planar = Planar2R::new(0.25, 0.25).expect("valid lengths");
    let t = Point2::new(0.3, 0.2);
    let mut g = c.benchmark_group("small arms");
    g.bench_function("sir1 inverse", |b| {
        b.iter(|| sir1.inverse(black_box(&p), Sir1Configuration::default()))
    });
    g.bench_function("2r inverse", |b| {
        b.iter(|| planar.inverse(black_box(&t), Elbow::Up))
    });
    g.finish();
}

/// The OPW arm (ABB IRB 2400/10) and rs-opw-kinematics on the same parameter set and the same
/// pose, in one run: all solutions of the inverse, and forward kinematics.
fn opw(c: &mut Criterion) {
    let preset = OpwPreset::AbbIrb2400_10;
    let arm = preset.arm();
    let p = preset.parameters();
    let reference = OPWKinematics::new(Parameters {
        a1: p.a1,
        a2: p.a2,
        b: p.b,
        c1: p.c1,
        c2: p.c2,
        c3: p.c3,
        c4: p.c4,
        offsets: p.offsets,
        sign_corrections: p.sign_corrections,
        dof: 6,
    });
    let q = [0.3, 0.4, -0.2, 0.5, 0.8, -0.3];
    let pose = arm.forward(&q);
    let (t, r) = (pose.translation.vector, pose.rotation);
    let rs_pose = Pose::from_parts(
        DVec3::new(t.x, t.y, t.z),
        DQuat::from_xyzw(r.i, r.j, r.k, r.w),
    );
    assert_eq!(
        arm.inverse_all(&pose).len(),
        reference.inverse(&rs_pose).len()
    );
    let mut g = c.benchmark_group("opw");
    g.bench_function("knotpath inverse_all", |b| {
        b.iter(|| arm.inverse_all(black_box(&pose)))
    });
    g.bench_function("rs-opw inverse", |b| {
        b.iter(|| reference.inverse(black_box(&rs_pose)))
    });
    g.bench_function("knotpath inverse, one configuration", |b| {
        let config = arm.configuration(&q);
        b.iter(|| arm.inverse(black_box(&pose), black_box(config)))
    });
    g.bench_function("knotpath forward", |b| {
        b.iter(|| arm.forward(black_box(&q)))
    });
    g.bench_function("rs-opw forward", |b| {
        b.iter(|| reference.forward(black_box(&q)))
    });
    g.finish();
}

/// The PUMA 560 (classic DH model) and rs-opw-kinematics given the same arm as OPW
/// parameters, on the same 64 poses (random joints within ±π, ±2 on the shoulder and elbow),
/// all solutions of each, in one run. The parameters were found by matching the two forward
/// kinematics (a₂ = −a3, b = d3, c1 = d1, c2 = a2, c3 = d4, c4 = d6; offsets π, π/2, −π/2,
/// 0, 0, π); the bench checks that they agree before it measures.
fn puma_against_rs_opw(c: &mut Criterion) {
    use std::f64::consts::{FRAC_PI_2, PI};
    let arm = Puma560Dh::classic();
    let d = *arm.dimensions();
    let reference = OPWKinematics::new(Parameters {
        a1: 0.0,
        a2: -d.a3,
        b: d.d3,
        c1: d.d1,
        c2: d.a2,
        c3: d.d4,
        c4: d.d6,
        offsets: [PI, FRAC_PI_2, -FRAC_PI_2, 0.0, 0.0, PI],
        sign_corrections: [1; 6],
        dof: 6,
    });
    let mut rng = knotpath_testkit::Lcg::new(23);
    let joints: Vec<[f64; 6]> = (0..64)
        .map(|_| {
            [
                rng.uniform(-PI, PI),
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
                rng.uniform(-PI, PI),
                rng.uniform(-PI, PI),
                rng.uniform(-PI, PI),
            ]
        })
        .collect();
    let poses: Vec<_> = joints.iter().map(|q| arm.forward(q)).collect();
    let rs_poses: Vec<Pose> = poses
        .iter()
        .map(|pose| {
            let (t, r) = (pose.translation.vector, pose.rotation);
            Pose::from_parts(
                DVec3::new(t.x, t.y, t.z),
                DQuat::from_xyzw(r.i, r.j, r.k, r.w),
            )
        })
        .collect();
    for (q, rs_pose) in joints.iter().zip(&rs_poses) {
        let r = reference.forward(q);
        let p = arm.forward(q).translation.vector;
        assert!(
            (r.translation - DVec3::new(p.x, p.y, p.z)).length() < 1e-12
                && r.rotation.dot(rs_pose.rotation).abs() > 1.0 - 1e-12,
            "the OPW parameters describe the same arm"
        );
    }
    let mut g = c.benchmark_group("puma560 against rs-opw, 64 poses");
    g.bench_function("knotpath Puma560Dh inverse_all", |b| {
        b.iter(|| {
            black_box(&poses)
                .iter()
                .map(|p| arm.inverse_all(p).len())
                .sum::<usize>()
        })
    });
    g.bench_function("rs-opw inverse", |b| {
        b.iter(|| {
            black_box(&rs_poses)
                .iter()
                .map(|p| reference.inverse(p).len())
                .sum::<usize>()
        })
    });
    g.finish();
}

/// What the C library's trigonometry costs per call: why the crate evaluates its own kernels
/// (six of each per PUMA call would take most of the forward and inverse budgets).
fn library_trigonometry(c: &mut Criterion) {
    let mut g = c.benchmark_group("library");
    g.bench_function("f64::sin_cos", |b| b.iter(|| black_box(0.7f64).sin_cos()));
    g.bench_function("f64::atan2", |b| {
        b.iter(|| black_box(0.7f64).atan2(black_box(-0.3)))
    });
    g.finish();
}

criterion_group!(
    benches,
    puma_dh,
    puma_thesis,
    small_arms,
    opw,
    puma_against_rs_opw,
    library_trigonometry
);
criterion_main!(benches);
