//! Knot counts of the adaptive approximation against uniform sampling at the same measured
//! maximum deviation (dense, 7 samples per interval), for the thesis cycloid on the PUMA 560
//! and for two lines joined by a short corner transition on the 2R; and, for the cycloid, the
//! spread of the per-interval deviation of uniform knots and the fewest intervals any
//! placement would need, Σ √(dᵢ/d_max) (the deviation of an interval grows as its square).
//!
//! `cargo run --release -p knotpath-cartesian --example against_uniform`

use knotpath_cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_SEGMENTATION, THESIS_TOLERANCES, thesis_arm,
};
use knotpath_cartesian::{
    CartesianError, CartesianPath, CornerPath, KnotSearch, Segmentation, SegmentationTolerances,
    Settings, TaskTarget, ThesisCycloid, Tolerances, approximate, dense_deviation,
    uniform_intervals_for, uniform_knots,
};
use knotpath_kinematics::{Arm, Elbow, Planar2R};
use nalgebra::{Point3, UnitQuaternion};

fn compare<A, P>(
    name: &str,
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    (tolerances, segmentation): (&Tolerances, SegmentationTolerances),
) -> Result<(), CartesianError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath,
{
    for search in [KnotSearch::Bisection, KnotSearch::Scaled] {
        let settings = Settings {
            search,
            segmentation: Segmentation::given(segmentation),
            ..Settings::default()
        };
        let plan = approximate(arm, configuration, path, tolerances, &settings)?;
        let adaptive = plan.knots.len() - 1;
        let bound = plan.report.dense.deviation();
        let uniform = uniform_intervals_for(
            arm,
            configuration,
            path,
            bound,
            settings.dense_samples,
            5000,
        )?;
        match uniform {
            Some(n) => println!(
                "{name}, {search:?}: {adaptive} adaptive intervals, {n} uniform ({:.2}) for {:.3e} m",
                adaptive as f64 / n as f64,
                bound.position
            ),
            None => {
                println!("{name}, {search:?}: {adaptive} adaptive; uniform needs more than 5000")
            }
        }
    }
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    compare(
        "thesis cycloid",
        &thesis_arm(),
        THESIS_CONFIGURATION,
        &ThesisCycloid::thesis(),
        (&THESIS_TOLERANCES, THESIS_SEGMENTATION),
    )?;
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    for n in [33, 66, 132] {
        let knots = uniform_knots(&arm, THESIS_CONFIGURATION, &path, n)?;
        let mut d = Vec::with_capacity(n);
        for w in knots.windows(2) {
            d.push(dense_deviation(&arm, &path, w, 15)?.position);
        }
        let (lo, hi) = d
            .iter()
            .fold((f64::INFINITY, 0.0_f64), |(a, b), &x| (a.min(x), b.max(x)));
        let fewest: f64 = d.iter().map(|x| (x / hi).sqrt()).sum();
        println!(
            "thesis cycloid, {n} uniform intervals: per-interval deviation {lo:.2e} .. {hi:.2e} m (15 samples); \
             any placement needs >= {fewest:.1} intervals ({:.2} of uniform)",
            fewest / n as f64
        );
    }
    let points = [
        Point3::new(0.35, -0.1, 0.0),
        Point3::new(0.35, 0.2, 0.0),
        Point3::new(0.05, 0.3, 0.0),
    ];
    let corner = CornerPath::new(&points, &[0.0, 1.0, 2.0], 0.02, UnitQuaternion::identity())?;
    let tolerances = Tolerances::new(1e-4, 1.0);
    let segmentation = SegmentationTolerances {
        curvature: 1.0,
        polygon_area: 0.01,
        angle: 0.01,
    };
    let arm = Planar2R::new(0.25, 0.25)?;
    compare(
        "2R corner path",
        &arm,
        Elbow::Down,
        &corner,
        (&tolerances, segmentation),
    )?;
    Ok(())
}
