//! Knots at uniform times, and the dense deviation of any knot table: the baseline the
//! adaptive approximation is measured against.

use knotpath_kinematics::Arm;

use crate::error::{CartesianError, interval};
use crate::knots::{DeviationReport, Knot, Problem};
use crate::options::{MAX_DENSE_SAMPLES, MAX_KNOTS};
use crate::path::CartesianPath;
use crate::target::{Deviation, TaskTarget};

fn problem<'a, A: Arm, P: ?Sized>(
    arm: &'a A,
    configuration: A::Configuration,
    path: &'a P,
) -> Problem<'a, A, P> {
    Problem {
        arm,
        configuration,
        path,
        position: f64::INFINITY,
        orientation: f64::INFINITY,
    }
}

/// `intervals` + 1 knots at uniform times over the path, in `configuration`.
///
/// # Errors
/// Zero intervals or [`MAX_KNOTS`] or more, an empty path interval, or a knot the arm cannot
/// reach (naming its time).
pub fn uniform_knots<A, P>(
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    intervals: usize,
) -> Result<Vec<Knot<A::Joints>>, CartesianError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
{
    if intervals == 0 {
        return Err(CartesianError::TooFew {
            name: "uniform intervals",
            needed: 1,
            given: 0,
        });
    }
    if intervals >= MAX_KNOTS {
        return Err(CartesianError::TooManyKnots { max: MAX_KNOTS });
    }
    let (t0, tf) = (path.start_time(), path.end_time());
    interval("path", t0, tf)?;
    let p = problem(arm, configuration, path);
    let mut knots: Vec<Knot<A::Joints>> = Vec::with_capacity(intervals + 1);
    for i in 0..=intervals {
        let t = if i == intervals {
            tf
        } else {
            t0 + (tf - t0) * i as f64 / intervals as f64
        };
        let near = knots.last().map(|k| k.joints);
        knots.push(p.knot(t, near.as_ref())?);
    }
    Ok(knots)
}

/// The largest deviation of the joint-space lines between `knots` from `path`, sampled at
/// `samples` interior instants k/(samples + 1) of every interval.
///
/// # Errors
/// Zero samples.
pub fn dense_deviation<A, P>(
    arm: &A,
    path: &P,
    knots: &[Knot<A::Joints>],
    samples: usize,
) -> Result<DeviationReport, CartesianError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
{
    if samples == 0 {
        return Err(CartesianError::TooFew {
            name: "dense samples",
            needed: 1,
            given: 0,
        });
    }
    if samples > MAX_DENSE_SAMPLES {
        return Err(CartesianError::OutOfRange {
            name: "dense samples",
            requirement: "at most MAX_DENSE_SAMPLES (1e6)",
            value: samples as f64,
        });
    }
    Ok(problem(arm, A::Configuration::default(), path)
        .measure(knots, samples)
        .dense)
}

/// The fewest uniform intervals (up to `max_intervals`) whose dense deviation is within
/// `bound` in both position and orientation, found by trying 1, 2, 3, … in turn; `None` if
/// even `max_intervals` do not suffice.
///
/// # Errors
/// As [`uniform_knots`] and [`dense_deviation`].
pub fn uniform_intervals_for<A, P>(
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    bound: Deviation,
    samples: usize,
    max_intervals: usize,
) -> Result<Option<usize>, CartesianError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
{
    for n in 1..=max_intervals {
        let knots = uniform_knots(arm, configuration, path, n)?;
        let d = dense_deviation(arm, path, &knots, samples)?.deviation();
        if d.within(bound.position, bound.orientation) {
            return Ok(Some(n));
        }
    }
    Ok(None)
}
