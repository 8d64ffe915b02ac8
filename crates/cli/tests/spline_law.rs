//! End to end: the `spline` law of joint waypoints (`path.law.kind = "spline"`). Its exported
//! samples pass through the waypoints at their knot times and meet the boundary they were
//! asked for; chord-length knots are where their distances put them; and its fields are
//! refused, by name, where they do not belong.

mod common;

use common::{csv, knotpath_in};

/// A 2R (no rate limits) through four waypoints at times on the 100 Hz sample grid.
const SPLINE: &str = r#"[arm]
model = "planar-2r"
lengths = [0.25, 0.25]

[path]
kind = "joints"
times = [0.0, 0.5, 1.25, 2.0]
waypoints = [[0.0, 0.5], [0.3, 0.2], [0.1, -0.4], [0.6, -0.1]]
law = { kind = "spline" }
"#;

const WAYPOINTS: [[f64; 2]; 4] = [[0.0, 0.5], [0.3, 0.2], [0.1, -0.4], [0.6, -0.1]];

fn replace(job: &str, from: &str, to: &str) -> String {
    assert!(job.contains(from), "{from:?}");
    job.replacen(from, to, 1)
}

fn with_law(law: &str) -> String {
    replace(SPLINE, "law = { kind = \"spline\" }", law)
}

/// Plans `job` and returns the rows of `trajectory.csv` and of `knots.csv`.
fn plan(job: &str) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let dir = tempfile::tempdir().expect("temporary directory");
    std::fs::write(dir.path().join("job.toml"), job).expect("job written");
    let run = knotpath_in(dir.path(), &["plan", "job.toml", "--out", "out"]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let read = |file: &str| std::fs::read_to_string(dir.path().join("out").join(file)).expect(file);
    (csv(&read("trajectory.csv")).1, csv(&read("knots.csv")).1)
}

/// Asserts the job is refused (exit 3, by `check` and `plan`) with every fragment in the
/// message.
fn invalid(job: &str, fragments: &[&str]) {
    let dir = tempfile::tempdir().expect("temporary directory");
    std::fs::write(dir.path().join("job.toml"), job).expect("job written");
    for args in [
        &["check", "job.toml"][..],
        &["plan", "job.toml", "--out", "out"],
    ] {
        let run = knotpath_in(dir.path(), args);
        assert_eq!(run.code, Some(3), "{}: {}", args[0], run.stderr);
        assert!(
            run.stderr.starts_with("error: job.toml: "),
            "{}",
            run.stderr
        );
        for f in fragments {
            assert!(run.stderr.contains(f), "{f:?} not in {}", run.stderr);
        }
    }
    assert!(!dir.path().join("out").exists(), "nothing written");
}

/// The exported row at time `t` (a sample lands within 1e-12 s of it).
fn row_at(rows: &[Vec<f64>], t: f64) -> &[f64] {
    rows.iter()
        .find(|r| (r[0] - t).abs() <= 1e-12)
        .unwrap_or_else(|| panic!("no sample at t = {t}"))
}

/// Asserts the samples at `times` hold the waypoints, to 1e-12 rad.
#[track_caller]
fn assert_through_waypoints(rows: &[Vec<f64>], times: &[f64]) {
    for (t, w) in times.iter().zip(WAYPOINTS) {
        let row = row_at(rows, *t);
        for (j, q) in w.iter().enumerate() {
            let actual = row[1 + 3 * j];
            assert!(
                (actual - q).abs() <= 1e-12,
                "joint {} at {t}: {actual} vs {q}",
                j + 1
            );
        }
    }
}

#[test]
fn a_spline_passes_every_waypoint_at_its_time_and_meets_its_boundary() {
    let times = [0.0, 0.5, 1.25, 2.0];
    for law in [
        "law = { kind = \"spline\" }",
        "law = { kind = \"spline\", boundary = \"not-a-knot\", knots = \"times\" }",
        "law = { kind = \"spline\", boundary = \"natural\" }",
        "law = { kind = \"spline\", boundary = \"clamped\" }",
        "law = { kind = \"spline\", boundary = \"clamped\", start_velocity = [0.4, -0.2], end_velocity = [0.0, 1.5] }",
    ] {
        let (rows, knots) = plan(&with_law(law));
        assert_eq!(rows.len(), 201, "{law}");
        assert_through_waypoints(&rows, &times);
        let knot_times: Vec<f64> = knots.iter().map(|k| k[1]).collect();
        assert_eq!(knot_times, times);
        // Joint 2 does not stop at the interior waypoint it passes going down (a
        // rest-to-rest law would).
        assert!(row_at(&rows, 0.5)[5] < -0.1, "{law}");
        let (first, last) = (&rows[0], &rows[rows.len() - 1]);
        assert_eq!(last[0], 2.0);
        let ends = |column: usize| [first[column], last[column]];
        if law.contains("natural") {
            for j in 0..2 {
                for a in ends(3 + 3 * j) {
                    assert!(a.abs() <= 1e-12, "{law}: joint {} ends with q̈ {a}", j + 1);
                }
            }
        }
        if law.contains("clamped") {
            let (start, end) = if law.contains("start_velocity") {
                ([0.4, -0.2], [0.0, 1.5])
            } else {
                ([0.0; 2], [0.0; 2])
            };
            for j in 0..2 {
                let [v0, vf] = ends(2 + 3 * j);
                assert!(
                    (v0 - start[j]).abs() <= 1e-12,
                    "{law}: joint {} v0 {v0}",
                    j + 1
                );
                assert!(
                    (vf - end[j]).abs() <= 1e-12,
                    "{law}: joint {} vf {vf}",
                    j + 1
                );
            }
        }
    }
}

#[test]
fn not_a_knot_on_three_waypoints_is_their_parabola() {
    // Joint 1 through (0, 0), (1, 1), (2, 0): q = 2t − t², q̈ = −2 throughout.
    let job = replace(
        &replace(
            SPLINE,
            "times = [0.0, 0.5, 1.25, 2.0]",
            "times = [0.0, 1.0, 2.0]",
        ),
        "waypoints = [[0.0, 0.5], [0.3, 0.2], [0.1, -0.4], [0.6, -0.1]]",
        "waypoints = [[0.0, 0.0], [1.0, 0.5], [0.0, 1.0]]",
    );
    let (rows, _) = plan(&job);
    for row in &rows {
        let t = row[0];
        assert!((row[1] - (2.0 * t - t * t)).abs() <= 1e-14, "q at {t}");
        assert!((row[2] - (2.0 - 2.0 * t)).abs() <= 1e-14, "q̇ at {t}");
        assert!((row[3] + 2.0).abs() <= 1e-14, "q̈ at {t}");
        // Joint 2 moves on a line: 0.5 rad/s, no acceleration.
        assert!((row[4] - 0.5 * t).abs() <= 1e-14 && row[6].abs() <= 1e-14);
    }
}

#[test]
fn chord_length_knots_are_spaced_by_joint_space_distance() {
    // Steps of √(0.3² + 0.3²), √(0.2² + 0.6²) and √(0.5² + 0.3²) rad from the waypoints;
    // the knots split [0, 2] s in proportion to their cumulative sums.
    let steps: Vec<f64> = WAYPOINTS
        .windows(2)
        .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
        .collect();
    let total: f64 = steps.iter().sum();
    let expected = [
        0.0,
        2.0 * steps[0] / total,
        2.0 * (steps[0] + steps[1]) / total,
        2.0,
    ];
    let job = replace(
        &with_law("law = { kind = \"spline\", boundary = \"natural\", knots = \"chord-length\" }"),
        "times = [0.0, 0.5, 1.25, 2.0]",
        "times = [0.0, 2.0]",
    );
    let (rows, knots) = plan(&job);
    assert_eq!(knots.len(), 4);
    for (knot, t) in knots.iter().zip(expected) {
        assert!((knot[1] - t).abs() <= 1e-15, "{} vs {t}", knot[1]);
    }
    // The sample nearest each knot time, carried to it by its Taylor polynomial of second
    // order, holds the waypoint: the remainder is |q⃛| dt³/6 with |q⃛| well below 600 rad/s³.
    for (t, w) in expected.iter().zip(WAYPOINTS) {
        let row = rows
            .iter()
            .min_by(|a, b| (a[0] - t).abs().total_cmp(&(b[0] - t).abs()))
            .expect("samples");
        let dt = (row[0] - t).abs();
        assert!(dt <= 0.005, "the 100 Hz grid has a sample within 5 ms");
        for (j, q) in w.iter().enumerate() {
            let [q0, v, a] = [1, 2, 3].map(|k| row[k + 3 * j]);
            let h = t - row[0];
            let predicted = q0 + v * h + 0.5 * a * h * h;
            assert!(
                (predicted - q).abs() <= 100.0 * dt.powi(3) + 1e-12,
                "joint {} near {t}: {predicted} vs {q}",
                j + 1
            );
        }
    }
}

#[test]
fn spline_fields_are_refused_where_they_do_not_belong() {
    invalid(
        &with_law("law = { kind = \"spline\", boundary = \"periodic\" }"),
        &[
            "invalid field `path.law.boundary` at line 9",
            "unknown variant `periodic`",
        ],
    );
    invalid(
        &with_law("law = { kind = \"spline\", knots = \"arc\" }"),
        &["invalid field `path.law.knots`", "unknown variant `arc`"],
    );
    invalid(
        &with_law("law = { kind = \"cycloid\", boundary = \"natural\" }"),
        &[
            "invalid field `path.law.boundary`",
            "only a spline law (kind = \"spline\") has a `boundary`",
        ],
    );
    invalid(
        &with_law("law = { kind = \"via-cubic\", knots = \"chord-length\" }"),
        &["invalid field `path.law.knots`", "only a spline law"],
    );
    invalid(
        &with_law("law = { kind = \"quintic\", start_velocity = [0.0, 0.0] }"),
        &[
            "invalid field `path.law.start_velocity`",
            "only a spline law",
        ],
    );
    invalid(
        &with_law("law = { kind = \"spline\", start_velocity = [0.0, 0.0] }"),
        &[
            "invalid field `path.law.start_velocity`",
            "only a clamped spline (boundary = \"clamped\") has end velocities",
        ],
    );
    invalid(
        &with_law("law = { kind = \"spline\", boundary = \"natural\", end_velocity = [0.0, 0.0] }"),
        &[
            "invalid field `path.law.end_velocity`",
            "only a clamped spline",
        ],
    );
    invalid(
        &with_law("law = { kind = \"spline\", boundary = \"clamped\", start_velocity = [0.1] }"),
        &[
            "invalid field `path.law.start_velocity`",
            "1 velocities given, the arm has 2 joints",
        ],
    );
    invalid(
        &with_law(
            "law = { kind = \"spline\", boundary = \"clamped\", end_velocity = [0.0, 0.1, 0.2] }",
        ),
        &[
            "invalid field `path.law.end_velocity`",
            "3 velocities given, the arm has 2 joints",
        ],
    );
    invalid(
        &with_law("law = { kind = \"spline\", boundary = \"clamped\", end_velocity = [0.0, nan] }"),
        &[
            "invalid field `path.law.end_velocity[1]`",
            "must be a finite number, got NaN",
        ],
    );
    invalid(
        &with_law("law = { kind = \"spline\", blend = 0.2 }"),
        &["invalid field `path.law.blend`", "only a trapezoidal law"],
    );
    invalid(
        &with_law("law = { kind = \"spline\", duration = 2.0 }"),
        &["invalid field `path.law.duration`", "from `path.times`"],
    );
    // Chord-length knots take the start and end times only, and waypoints that move.
    invalid(
        &with_law("law = { kind = \"spline\", knots = \"chord-length\" }"),
        &[
            "invalid field `path.times`",
            "give the start and end times only, [t0, t_last], got 4 times",
        ],
    );
    invalid(
        &replace(
            &replace(
                &with_law("law = { kind = \"spline\", knots = \"chord-length\" }"),
                "times = [0.0, 0.5, 1.25, 2.0]",
                "times = [0.0, 2.0]",
            ),
            "[0.1, -0.4]",
            "[0.3, 0.2]",
        ),
        &[
            "invalid field `path.waypoints[2]`",
            "the same angles as waypoint 1",
        ],
    );
    // A line is no waypoint path.
    let line = common::EXAMPLE_363_LINE.replace("kind = \"cubic\"", "kind = \"spline\"");
    invalid(
        &line,
        &[
            "invalid field `path.law.kind`",
            "spline joins joint waypoints",
        ],
    );
    invalid(
        &replace(
            &line,
            "kind = \"spline\"",
            "kind = \"cubic\", boundary = \"natural\"",
        ),
        &["invalid field `path.law.boundary`", "only a spline law"],
    );
}
