//! The toppra reference problem (tests/data/toppra_reference.txt, made by the script beside
//! it): 6 joints through 10 random waypoints by the not-a-knot cubic spline.

use knotpath_profiles::{Limits, Trajectory};
use knotpath_splines::{CubicBoundary, InterpolatingCubic};

/// One case of the file: scheme, grid points, toppra's duration, its path speeds (100 points).
#[derive(Debug, Clone)]
pub struct Case {
    pub scheme: String,
    pub points: usize,
    pub duration: f64,
    pub sd: Option<Vec<f64>>,
}

/// The path, the limits and toppra's cases.
pub fn reference() -> (Trajectory<InterpolatingCubic>, Vec<Limits>, Vec<Case>) {
    let text = include_str!("../data/toppra_reference.txt");
    let mut lines = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let numbers = |l: &str| -> Vec<f64> {
        l.split_whitespace()
            .skip(1)
            .map(|x| x.parse().expect("a number"))
            .collect()
    };
    let head: Vec<usize> = lines
        .next()
        .expect("waypoints line")
        .split_whitespace()
        .skip(1)
        .map(|x| x.parse().expect("a count"))
        .collect();
    let waypoints: Vec<Vec<f64>> = (0..head[0])
        .map(|_| {
            lines
                .next()
                .expect("a waypoint")
                .split_whitespace()
                .map(|x| x.parse().expect("a number"))
                .collect()
        })
        .collect();
    let (mut velocity, mut acceleration) = (Vec::new(), Vec::new());
    let mut cases: Vec<Case> = Vec::new();
    for line in lines {
        let key = line.split_whitespace().next().unwrap_or("");
        match key {
            "velocity_limits" => velocity = numbers(line),
            "acceleration_limits" => acceleration = numbers(line),
            "case" => {
                let field = |name: &str| -> String {
                    line.split_whitespace()
                        .find_map(|t| t.strip_prefix(&format!("{name}=")))
                        .expect("a field")
                        .to_owned()
                };
                cases.push(Case {
                    scheme: field("scheme"),
                    points: field("points").parse().expect("points"),
                    duration: field("duration_sd").parse().expect("duration"),
                    sd: None,
                });
            }
            "sd" => {
                if let Some(last) = cases.last_mut() {
                    last.sd = Some(numbers(line));
                }
            }
            _ => {}
        }
    }
    let times: Vec<f64> = (0..waypoints.len())
        .map(|i| i as f64 / (waypoints.len() - 1) as f64)
        .collect();
    let path = InterpolatingCubic::trajectory(&times, &waypoints, CubicBoundary::NotAKnot)
        .expect("the reference spline");
    let limits = velocity
        .iter()
        .zip(&acceleration)
        .map(|(&velocity, &acceleration)| Limits {
            velocity,
            acceleration,
        })
        .collect();
    (path, limits, cases)
}
