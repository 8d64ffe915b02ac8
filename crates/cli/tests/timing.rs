//! End to end: `[timing] mode = "optimal"`. Joint waypoints joined by the C² spline are
//! time-scaled within the PUMA 560's velocity and acceleration limits: the duration line says
//! how long, the exported samples reach a limit and stay within it, the waypoints are still
//! passed in order; a law that stops at each waypoint is refused by name; the fields are
//! checked.

mod common;

use common::{csv, knotpath_in};

const JOB: &str = r#"[arm]
model = "puma560"

[path]
kind = "joints"
times = [0.0, 1.5, 3.5, 5.0]
waypoints = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.3, -0.2, 0.25, 0.2, -0.3, 0.35],
    [0.5, -0.15, 0.5, 0.1, -0.45, 0.6],
    [0.6, 0.0, 0.4, 0.3, -0.4, 0.5],
]
law = { kind = "spline" }

[timing]
mode = "optimal"

[output]
rate = 1000.0
"#;

/// The PUMA 560's velocity limits (Lin, Chang and Luh 1983, as knotpath-kinematics states
/// them), deg/s.
const VELOCITY_DEG: [f64; 6] = [100.0, 95.0, 100.0, 150.0, 130.0, 110.0];

/// Its acceleration limits, deg/s², from the same table.
const ACCELERATION_DEG: [f64; 6] = [45.0, 40.0, 75.0, 70.0, 90.0, 80.0];

fn run(job: &str, args: &[&str]) -> (Option<i32>, String, String, tempfile::TempDir) {
    let dir = tempfile::tempdir().expect("temporary directory");
    std::fs::write(dir.path().join("job.toml"), job).expect("job written");
    let out = knotpath_in(dir.path(), args);
    (out.code, out.stdout, out.stderr, dir)
}

#[test]
fn joint_waypoints_are_time_scaled_within_the_arms_limits() {
    let (code, _, stderr, dir) = run(JOB, &["plan", "job.toml", "--out", "out"]);
    assert_eq!(code, Some(0), "{stderr}");
    let read = |file: &str| std::fs::read_to_string(dir.path().join("out").join(file)).expect(file);
    let report = read("report.txt");
    let duration: f64 = common::duration_of(&report);
    assert!(report.contains("time scaling: "), "{report}");
    // Faster than the waypoints' own 5 s: the limits allow it.
    assert!(duration < 5.0, "{duration}");
    let (_, rows) = csv(&read("trajectory.csv"));
    let last = &rows[rows.len() - 1];
    assert!((last[0] - duration).abs() < 1e-9, "{}", last[0]);
    // Every sample within the limits, and one at a limit: time-optimal (the export samples at
    // 1 kHz, not at the grid; the law keeps 10⁻⁴ of each limit unused).
    let (mut velocity, mut acceleration) = (0.0_f64, 0.0_f64);
    for row in &rows {
        for j in 0..6 {
            velocity = velocity.max(row[2 + 3 * j].abs() / VELOCITY_DEG[j].to_radians());
            acceleration =
                acceleration.max(row[3 + 3 * j].abs() / ACCELERATION_DEG[j].to_radians());
        }
    }
    assert!(
        velocity <= 1.0 && acceleration <= 1.0,
        "{velocity} {acceleration}"
    );
    assert!(
        velocity.max(acceleration) > 0.999,
        "{velocity} {acceleration}"
    );
    // The end is the last waypoint.
    for (j, want) in [0.6, 0.0, 0.4, 0.3, -0.4, 0.5].iter().enumerate() {
        assert!(
            (last[1 + 3 * j] - want).abs() < 1e-12,
            "joint {j}: {}",
            last[1 + 3 * j]
        );
    }
}

#[test]
fn a_law_that_stops_at_the_waypoints_cannot_be_time_scaled() {
    let job = JOB.replace("law = { kind = \"spline\" }", "law = { kind = \"cubic\" }");
    let (code, _, stderr, _dir) = run(&job, &["plan", "job.toml", "--out", "out"]);
    assert_ne!(code, Some(0));
    assert!(stderr.contains("timing"), "{stderr}");
    assert!(stderr.contains("stands still"), "{stderr}");
}

#[test]
fn timing_fields_are_checked() {
    for (from, to, fragment) in [
        ("mode = \"optimal\"", "mode = \"fast\"", "timing"),
        (
            "mode = \"optimal\"",
            "mode = \"keep\"\ngrid_points = 100",
            "timing.grid_points",
        ),
        (
            "mode = \"optimal\"",
            "mode = \"optimal\"\ngrid_points = 1",
            "timing.grid_points",
        ),
        (
            "mode = \"optimal\"",
            "mode = \"optimal\"\njerk_limits = [1.0]",
            "timing.jerk_limits",
        ),
        (
            "mode = \"optimal\"",
            "mode = \"optimal\"\ntool_speed = -1.0",
            "timing.tool_speed",
        ),
        // Joint waypoints have no Cartesian path whose tool speed is limited.
        (
            "mode = \"optimal\"",
            "mode = \"optimal\"\ntool_speed = 0.1",
            "only a Cartesian path",
        ),
    ] {
        let job = JOB.replace(from, to);
        let (code, _, stderr, _dir) = run(&job, &["check", "job.toml"]);
        assert_eq!(code, Some(3), "{to}: {stderr}");
        assert!(stderr.contains(fragment), "{fragment}: {stderr}");
    }
}

/// The shipped time-scaled thesis job with a tool speed limit below the tool's peak: the
/// motion takes longer, and the report still ends with the duration.
#[test]
fn a_tool_speed_limit_slows_a_cartesian_path() {
    let shipped = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/jobs/thesis-cycloid-timed.toml"),
    )
    .expect("the shipped job");
    let duration = |job: &str| -> f64 {
        let (code, _, stderr, dir) = run(job, &["plan", "job.toml", "--out", "out"]);
        assert_eq!(code, Some(0), "{stderr}");
        let report = std::fs::read_to_string(dir.path().join("out/report.txt")).expect("report");
        common::duration_of(&report)
    };
    let free = duration(&shipped);
    let slow = duration(&shipped.replace(
        "mode = \"optimal\"",
        "mode = \"optimal\"\ntool_speed = 0.001",
    ));
    assert!(slow > free * 1.5, "{slow} vs {free}");
}
