//! The three spline methods on the same jobs, with the checks enforced: which hold the
//! tolerance, with how many knots, and how much acceleration each adds to what the path itself
//! needs (the ratio of the spline's largest |q̈| to the path's own, at the same instants,
//! worst joint). The table of docs/pipeline.md §4.
//!
//! `cargo run --release -p knotpath --example spline_methods`

use std::time::Instant;

use knotpath::cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath::cartesian::{
    CartesianPath, CornerPath, LinePath, Settings, ThesisCycloid, Tolerances,
};
use knotpath::kinematics::{Arm, Puma560Configuration, Puma560Dh};
use knotpath::pipeline::{Pipeline, PipelineError, SplineChoice};
use knotpath::profiles::{Polynomial, Trapezoidal};
use knotpath::slides;
use nalgebra::{Isometry3, Point3};

/// The tolerances of a job that states only its position (and orientation) tolerance (its
/// segmentation is the thesis's, `thesis_settings()`, as the job file's defaults).
fn tolerances(position: f64, orientation: f64) -> Tolerances {
    Tolerances::new(position, orientation)
}

/// One job's row for one method.
fn row<A, P>(
    job: &str,
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    (tolerances, settings): (Tolerances, Settings),
    method: SplineChoice,
) where
    A: Arm,
    A::Target: knotpath::cartesian::TaskTarget,
    P: CartesianPath + ?Sized,
{
    let started = Instant::now();
    let planned = Pipeline::new(arm, configuration, path, tolerances)
        .settings(settings)
        .spline(method)
        .plan();
    let elapsed = started.elapsed().as_secs_f64() * 1e3;
    match planned {
        Ok(plan) => {
            let r = &plan.report;
            let ratio = r
                .joints
                .iter()
                .map(|j| j.acceleration_ratio)
                .fold(0.0, f64::max);
            let relative = (r.spline_bound.position / r.tolerance.position).max(if r.oriented {
                r.spline_bound.orientation / r.tolerance.orientation
            } else {
                0.0
            });
            println!(
                "| {job} | {method:?} | holds | {} ({} rounds) | {relative:.3e} | {ratio:.3} | {elapsed:.2} |",
                r.knots, r.refinement_rounds
            );
        }
        Err(e) => {
            let why = match &e {
                PipelineError::LimitExceeded { .. } => "limit exceeded",
                PipelineError::ToleranceNotMet { .. } => "tolerance not met",
                _ => "error",
            };
            println!("| {job} | {method:?} | {why}: {e} | | | | {elapsed:.2} |");
        }
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("| job | method | outcome | knots | bound / tolerance | spline q'' / path q'' | ms |");
    println!("|---|---|---|---|---|---|---|");
    let methods = [
        SplineChoice::Procedure1,
        SplineChoice::Procedure2,
        SplineChoice::Reference,
    ];

    // The thesis's cycloid (the shipped thesis job, path end states).
    let (thesis, cycloid) = (thesis_arm(), ThesisCycloid::thesis());
    for m in methods {
        row(
            "thesis cycloid",
            &thesis,
            THESIS_CONFIGURATION,
            &cycloid,
            (THESIS_TOLERANCES, thesis_settings()),
            m,
        );
    }

    // The slides' Example 363 (the shipped job).
    let (planar, line363) = slides::example_363()?;
    for m in methods {
        let elbow = knotpath::kinematics::Elbow::Down;
        row(
            "Example 363 line",
            &planar,
            elbow,
            &line363,
            (
                slides::EXAMPLE_363_TOLERANCES,
                slides::example_363_settings(),
            ),
            m,
        );
    }

    // The classic DH PUMA between two poses reached at known joints.
    let puma = Puma560Dh::classic();
    let qa = [0.2, 0.6, -2.2, 0.3, 0.8, -0.1];
    let qb = [0.7, 0.3, -1.9, 0.9, 1.1, 0.4];
    let (a, b) = (puma.forward(&qa), puma.forward(&qb));
    let configuration: Puma560Configuration = puma.configuration(&qa);
    let quintic = Polynomial::rest_to_rest_quintic(0.0, 6.0, 0.0, 1.0)?;
    let line = LinePath::new(a, b, quintic)?;
    for m in methods {
        row(
            "PUMA line, quintic 6 s, 1e-5 m",
            &puma,
            configuration,
            &line,
            (tolerances(1e-5, 1e-3), thesis_settings()),
            m,
        );
    }
    let trapezoid = Trapezoidal::with_blend(0.0, 6.0, 0.0, 1.0, 1.5)?;
    let line = LinePath::new(a, b, trapezoid)?;
    for m in methods {
        row(
            "PUMA line, trapezoidal 6 s, 2e-6 m",
            &puma,
            configuration,
            &line,
            (tolerances(2e-6, 1e-3), thesis_settings()),
            m,
        );
    }
    // Four points with parabolic corners, constant orientation.
    let rotation = a.rotation;
    let p = |q: &[f64; 6]| Point3::from(puma.forward(q).translation.vector);
    let points = [
        p(&qa),
        p(&[0.35, 0.5, -2.1, 0.3, 0.8, -0.1]),
        p(&[0.5, 0.45, -2.0, 0.3, 0.8, -0.1]),
        p(&[0.6, 0.35, -1.9, 0.3, 0.8, -0.1]),
    ];
    let corners = CornerPath::new(&points, &[0.0, 2.0, 4.0, 6.0], 0.5, rotation)?;
    let start_pose = Isometry3::from_parts(points[0].coords.into(), rotation);
    let corner_configuration = puma
        .inverse_all(&start_pose)
        .detailed()
        .find(|s| s.within_limits)
        .map_or(configuration, |s| s.configuration);
    for m in methods {
        row(
            "PUMA corners 6 s, 1e-5 m",
            &puma,
            corner_configuration,
            &corners,
            (tolerances(1e-5, 1e-3), thesis_settings()),
            m,
        );
    }
    Ok(())
}
