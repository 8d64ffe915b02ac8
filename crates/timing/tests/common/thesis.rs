//! The facade's thesis case (tests/data/thesis_knots.txt): six quintic reference splines
//! through its 33 knots, the arm's limits less the facade's margin, the knots as breakpoints.

use knotpath_profiles::{Limits, Trajectory};
use knotpath_splines::{EndState, QuinticSpline};

/// The thesis case: the path, each joint's limits and the path's breakpoints.
#[must_use]
pub fn thesis() -> (Trajectory<QuinticSpline>, Vec<Limits>, Vec<f64>) {
    let text = include_str!("../data/thesis_knots.txt");
    let numbers = |rest: &str| -> Vec<f64> {
        rest.split_whitespace()
            .map(|x| x.parse().expect("a number"))
            .collect()
    };
    let (mut limits, mut ends, mut times, mut rows) = (vec![], vec![], vec![], vec![]);
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let (key, rest) = line.split_once(' ').expect("a keyed line");
        let values = numbers(rest);
        match key {
            "limit" => limits.push(Limits {
                velocity: values[0],
                acceleration: values[1],
            }),
            "ends" => ends.push((
                EndState::new(values[1], values[2]),
                EndState::new(values[3], values[4]),
            )),
            "knot" => {
                times.push(values[0]);
                rows.push(values[1..].to_vec());
            }
            other => panic!("unknown line {other}"),
        }
    }
    let joints = ends
        .iter()
        .enumerate()
        .map(|(j, &(start, end))| {
            let values: Vec<f64> = rows.iter().map(|r| r[j]).collect();
            QuinticSpline::clamped(&times, &values, start, end).expect("the thesis spline")
        })
        .collect();
    let path = Trajectory::new(joints).expect("six joints on one clock");
    (path, limits, times)
}
