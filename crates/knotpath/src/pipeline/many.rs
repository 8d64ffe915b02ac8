//! [`plan_many`]: independent planning requests at once, across the cores with the
//! `parallel` feature.

use knotpath_cartesian::{CartesianPath, TaskTarget};
use knotpath_kinematics::Arm;

use super::{Pipeline, PipelineError, PlannedPath};

/// Plans every request of `requests` and returns the results in the same order: what
/// [`Pipeline::plan`] gives for each, identical to planning them one after the other (each
/// plan depends on its request alone).
///
/// With the `parallel` feature the requests are shared out over rayon's thread pool (its
/// global pool: `RAYON_NUM_THREADS` threads, by default one per core; a call from inside a
/// [`rayon::ThreadPool::install`] uses that pool); without it they are planned in turn on
/// the calling thread. A request's failure is its own result and does not stop the others.
///
/// The requests must be [`Sync`] and their plans [`Send`] with or without the feature, so
/// that turning it on never breaks a caller. For paths of several types, plan a slice of
/// `Pipeline<'_, A, dyn CartesianPath + Sync>`.
///
/// ```
/// use knotpath::cartesian::{GraphCurve, Tolerances, affine};
/// use knotpath::kinematics::{Elbow, Planar2R};
/// use knotpath::pipeline::{Pipeline, plan_many};
/// use knotpath::profiles::Polynomial;
/// use nalgebra::UnitQuaternion;
///
/// let arm = Planar2R::new(0.25, 0.25)?;
/// // Three lines of the slides' Example 363 kind, to three goals.
/// let mut paths = Vec::new();
/// for goal in [-0.028188, 0.0, 0.05] {
///     let x = Polynomial::rest_to_rest_cubic(0.0, 10.0, 0.41122, goal)?;
///     paths.push(GraphCurve::planar(x, affine(-0.25988, 0.3705), UnitQuaternion::identity())?);
/// }
/// let requests: Vec<_> = paths
///     .iter()
///     .map(|path| Pipeline::new(&arm, Elbow::Down, path, Tolerances::new(5e-4, 1.0)))
///     .collect();
/// let plans = plan_many(&requests);
/// assert_eq!(plans.len(), 3);
/// for (request, plan) in requests.iter().zip(&plans) {
///     // The same plan, in the same place, as planned alone.
///     let alone = request.plan()?;
///     assert_eq!(plan.as_ref().expect("a plan").times(), alone.times());
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[must_use]
pub fn plan_many<'a, A, P>(
    requests: &[Pipeline<'a, A, P>],
) -> Vec<Result<PlannedPath<A::Joints>, PipelineError>>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
    Pipeline<'a, A, P>: Sync,
    PlannedPath<A::Joints>: Send,
{
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        requests.par_iter().map(Pipeline::plan).collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        requests.iter().map(Pipeline::plan).collect()
    }
}

#[cfg(test)]
mod tests {
    use knotpath_cartesian::{GraphCurve, Tolerances, affine};
    use knotpath_kinematics::{Elbow, Planar2R};
    use knotpath_profiles::Polynomial;
    use nalgebra::UnitQuaternion;

    use super::*;

    /// Plans of several lengths and a refused request among them come back in their places,
    /// each as planned alone.
    #[test]
    fn results_come_back_in_order_as_planned_alone() {
        let arm = Planar2R::new(0.25, 0.25).unwrap();
        let paths: Vec<_> = [0.3, -0.028188, 0.1, 0.2, -0.1, 0.0]
            .iter()
            .map(|&to| {
                let x = Polynomial::rest_to_rest_cubic(0.0, 10.0, 0.41122, to).unwrap();
                GraphCurve::planar(x, affine(-0.25988, 0.3705), UnitQuaternion::identity()).unwrap()
            })
            .collect();
        let requests: Vec<_> = paths
            .iter()
            .enumerate()
            .map(|(i, path)| {
                let request = Pipeline::new(&arm, Elbow::Down, path, Tolerances::new(5e-4, 1.0));
                // One refused at once: too few check samples.
                if i == 2 {
                    request.check_samples(0)
                } else {
                    request
                }
            })
            .collect();
        let plans = plan_many(&requests);
        assert_eq!(plans.len(), requests.len());
        for (i, (request, plan)) in requests.iter().zip(&plans).enumerate() {
            match (plan, request.plan()) {
                (Ok(plan), Ok(alone)) => {
                    assert_eq!(plan.times(), alone.times(), "{i}");
                    assert_eq!(plan.report, alone.report, "{i}");
                }
                (Err(e), Err(alone)) => {
                    assert_eq!(i, 2);
                    assert_eq!(e.to_string(), alone.to_string());
                }
                _ => panic!("request {i}: planned alone and together differ"),
            }
        }
        assert!(plan_many(&requests[..0]).is_empty());
    }
}
