//! End to end: broken and inconsistent jobs. Each must fail with its exit code and a message
//! naming the field (and, for syntax and type errors, the line and column), and leave no
//! output behind.

mod common;

use common::knotpath_in;

/// A valid job (Example 363's line) that the cases below break one way each.
const LINE: &str = common::EXAMPLE_363_LINE;

/// A valid joint-space job on the PUMA 560.
const JOINTS: &str = r#"[arm]
model = "puma560"

[path]
kind = "joints"
times = [0.0, 1.0, 2.0]
waypoints = [[0, 0, 0, 0, 0, 0], [0.1, 0.1, 0.1, 0.1, 0.1, 0.1], [0.2, 0, 0, 0, 0, 0]]
law = { kind = "cycloid" }
"#;

/// A valid Cartesian job on the PUMA 560 (the thesis's case).
const CYCLOID: &str = r#"[arm]
model = "puma560"
one_turn_limits = true
configuration = { k = [-1, 1, -1] }

[path]
kind = "thesis-cycloid"

[tolerances]
position = 1e-5
"#;

/// A valid avoidance job (the paper's Example 1).
const AVOID: &str = r#"[arm]
model = "sir1"
d1 = 1.0
a2 = 3.0
a3 = 2.0

[path]
kind = "avoid"
start = [0.0, 3.0, 1.0]
goal = [0.0, -3.0, 1.0]

[obstacle]
distance = 4.0
radius = 2.0
"#;

struct Outcome {
    code: Option<i32>,
    stderr: String,
    check_code: Option<i32>,
}

/// Writes `job` to a fresh directory, runs `plan` into `out` there, and checks that nothing
/// but the job file is left (no output directory, no temporary).
fn fails(job: &str) -> Outcome {
    let dir = tempfile::tempdir().expect("temporary directory");
    std::fs::write(dir.path().join("job.toml"), job).expect("job written");
    let run = knotpath_in(dir.path(), &["plan", "job.toml", "--out", "out"]);
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .expect("directory")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert_eq!(left, ["job.toml"], "outputs left behind: {}", run.stderr);
    assert!(run.stdout.is_empty(), "{}", run.stdout);
    let check = knotpath_in(dir.path(), &["check", "job.toml"]);
    Outcome {
        code: run.code,
        stderr: run.stderr,
        check_code: check.code,
    }
}

/// Asserts a refusal of the job (exit 3, from `check` as well) whose message holds every
/// fragment.
fn invalid(job: &str, fragments: &[&str]) {
    let out = fails(job);
    assert_eq!(out.code, Some(3), "{}", out.stderr);
    assert_eq!(out.check_code, Some(3), "check: {}", out.stderr);
    assert!(
        out.stderr.starts_with("error: job.toml: "),
        "{}",
        out.stderr
    );
    for f in fragments {
        assert!(out.stderr.contains(f), "{f:?} not in {}", out.stderr);
    }
}

fn replace(job: &str, from: &str, to: &str) -> String {
    assert!(job.contains(from), "{from:?}");
    job.replacen(from, to, 1)
}

#[test]
fn the_base_jobs_are_valid() {
    for job in [LINE, JOINTS, AVOID, CYCLOID] {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("job.toml"), job).unwrap();
        let run = knotpath_in(dir.path(), &["plan", "job.toml", "--out", "out"]);
        assert_eq!(run.code, Some(0), "{}", run.stderr);
        assert!(dir.path().join("out/trajectory.json").is_file());
    }
}

#[test]
fn syntax_errors_give_line_and_column() {
    invalid(
        &replace(LINE, "[path]", "[path"),
        &["TOML syntax error at line 6, column 6"],
    );
    invalid(
        &replace(LINE, "lengths = [0.25, 0.25]", "lengths = [0.25, 0.25"),
        &["TOML syntax error at line 4, column 1", "missing comma"],
    );
    invalid(
        &replace(LINE, "position = 5e-4", "position = 5e-4\nposition = 1e-3"),
        &["TOML syntax error at line 14, column 1", "duplicate key"],
    );
}

#[test]
fn unknown_fields_are_named_where_they_are() {
    invalid(
        &replace(LINE, "elbow = \"down\"", "elbow = \"down\"\nelbw = \"up\""),
        &[
            "invalid field `arm.elbw` at line 5, column 1",
            "unknown field `elbw`",
        ],
    );
    invalid(
        &replace(LINE, "duration = 10.0", "duration = 10.0, durtion = 2.0"),
        &[
            "invalid field `path.law.durtion` at line 10, column 42",
            "unknown field `durtion`",
        ],
    );
    invalid(
        &format!("nme = \"x\"\n{LINE}"),
        &["invalid field `nme` at line 1, column 1", "`arm`, `path`"],
    );
    invalid(
        &replace(
            LINE,
            "position = 5e-4",
            "position = 5e-4\nposition_tolerance = 1.0",
        ),
        &["invalid field `tolerances.position_tolerance` at line 14"],
    );
}

#[test]
fn wrong_types_are_named_where_they_are() {
    invalid(
        &replace(LINE, "lengths = [0.25, 0.25]", "lengths = \"long\""),
        &[
            "invalid field `arm.lengths` at line 3, column 11",
            "invalid type: string \"long\"",
        ],
    );
    invalid(
        &replace(
            LINE,
            "[-0.028188, 0.37782549744, 0.0]",
            "[-0.028188, \"y\", 0.0]",
        ),
        &["invalid field `path.end.position[1]` at line 9, column 32"],
    );
    invalid(
        &replace(LINE, "elbow = \"down\"", "elbow = \"sideways\""),
        &[
            "invalid field `arm.elbow` at line 4",
            "unknown variant `sideways`",
        ],
    );
    invalid(
        &replace(LINE, "model = \"planar-2r\"", "model = 2"),
        &[
            "invalid field `arm.model` at line 2, column 9",
            "expected a string",
        ],
    );
}

#[test]
fn missing_values_are_named() {
    invalid(
        &replace(LINE, "lengths = [0.25, 0.25]\n", ""),
        &["invalid field `arm.lengths`", "missing field `lengths`"],
    );
    invalid(
        &replace(LINE, "[tolerances]\nposition = 5e-4\n", ""),
        &["invalid field `tolerances`", "needs [tolerances]"],
    );
    invalid(
        &replace(LINE, ", duration = 10.0", ""),
        &["invalid field `path.law.duration`", "missing"],
    );
    invalid(
        &replace(LINE, "model = \"planar-2r\"\n", ""),
        &["invalid field `arm.model`", "missing field `model`"],
    );
    invalid(
        &LINE[LINE.find("[path]").unwrap()..],
        &["missing table `[arm]`"],
    );
    invalid(
        &replace(AVOID, "[obstacle]\ndistance = 4.0\nradius = 2.0\n", ""),
        &["invalid field `obstacle`", "missing"],
    );
}

#[test]
fn tolerances_must_be_positive() {
    for value in ["0", "0.0", "-1e-3", "nan", "inf"] {
        invalid(
            &replace(LINE, "position = 5e-4", &format!("position = {value}")),
            &[
                "invalid field `tolerances.position`",
                "must be a finite number above 0",
            ],
        );
    }
    invalid(
        &replace(
            CYCLOID,
            "position = 1e-5",
            "position = 1e-5\norientation = -1.0",
        ),
        &["invalid field `tolerances.orientation`", "got -1"],
    );
    // The 2R reaches positions only: an orientation tolerance or pose means nothing.
    invalid(
        &replace(
            LINE,
            "position = 5e-4",
            "position = 5e-4\norientation = 1e-3",
        ),
        &[
            "invalid field `tolerances.orientation`",
            "reaches positions only",
        ],
    );
    invalid(
        &replace(
            LINE,
            "[-0.028188, 0.37782549744, 0.0] }",
            "[-0.028188, 0.37782549744, 0.0], rpy = [0.0, 1.5, 0.0] }",
        ),
        &["invalid field `path.end.rpy`", "reaches positions only"],
    );
    invalid(
        &replace(
            LINE,
            "position = 5e-4",
            "position = 5e-4\npolygon_area = 1.5",
        ),
        &[
            "invalid field `tolerances.polygon_area`",
            "below 1, got 1.5",
        ],
    );
}

#[test]
fn unreachable_paths_are_refused_before_planning() {
    // Beyond the 0.5 m reach of the 2R.
    invalid(
        &replace(LINE, "[-0.028188, 0.37782549744, 0.0]", "[0.6, 0.0, 0.0]"),
        &[
            "invalid field `path`",
            "cannot reach the path at t = ",
            "position (",
        ],
    );
    // Off the planar arm's plane.
    invalid(
        &replace(
            LINE,
            "[-0.028188, 0.37782549744, 0.0]",
            "[-0.028188, 0.37782549744, 0.1]",
        ),
        &["invalid field `path`", "z = "],
    );
    // An avoidance goal out of the SIR-1's reach (5 m from the shoulder at most).
    invalid(
        &replace(AVOID, "goal = [0.0, -3.0, 1.0]", "goal = [0.0, -9.0, 1.0]"),
        &["invalid field `path.goal`", "cannot reach (0, -9, 1)"],
    );
}

#[test]
fn inconsistent_jobs_are_refused() {
    invalid(
        &replace(LINE, "model = \"planar-2r\"", "model = \"planar-3r\""),
        &[
            "invalid field `arm.model` at line 2, column 9",
            "unknown model `planar-3r`",
            "`sir1`",
        ],
    );
    invalid(
        &replace(LINE, "kind = \"line\"", "kind = \"spiral\""),
        &[
            "invalid field `path.kind` at line 7",
            "unknown kind `spiral`",
        ],
    );
    invalid(
        &replace(LINE, "kind = \"cubic\"", "kind = \"via-cubic\""),
        &[
            "invalid field `path.law.kind`",
            "via-cubic joins joint waypoints",
        ],
    );
    invalid(
        &replace(LINE, "kind = \"cubic\"", "kind = \"trapezoidal\""),
        &["invalid field `path.law.blend`", "missing"],
    );
    invalid(
        &replace(
            LINE,
            "kind = \"cubic\"",
            "kind = \"trapezoidal\", blend = 0.7",
        ),
        &["invalid field `path.law.blend`", "(0, 0.5], got 0.7"],
    );
    invalid(
        &replace(LINE, "duration = 10.0", "duration = -10.0"),
        &["invalid field `path.law.duration`", "got -10"],
    );
    invalid(
        &format!("{LINE}\n[obstacle]\ndistance = 4.0\nradius = 2.0\n"),
        &["invalid field `obstacle`", "only an `avoid` path"],
    );
    invalid(
        &format!("{LINE}\n[tracking]\npreset = \"thesis\"\n"),
        &["invalid field `tracking.preset`", "the arm has 2"],
    );
    invalid(
        &format!("{LINE}\n[tracking]\n"),
        &["invalid field `tracking`", "not both or neither"],
    );
    invalid(
        &format!("{LINE}\n[output]\njoint_names = [\"a\"]\n"),
        &[
            "invalid field `output.joint_names`",
            "1 names given, the arm has 2",
        ],
    );
    invalid(
        &format!("{LINE}\n[output]\nrate = 0\n"),
        &[
            "invalid field `output.rate`",
            "above 0 and at most 1000000 Hz, got 0",
        ],
    );
    invalid(
        &format!("{LINE}\n[output]\nrate = 1e9\n"),
        &[
            "invalid field `output.rate`",
            "at most 1000000 Hz, got 1000000000",
        ],
    );
    invalid(
        &format!("{LINE}\n[output]\nrate = 2e5\n"),
        &[
            "invalid field `output.rate`",
            "2000001 samples, more than 1000000",
        ],
    );
    invalid(
        &replace(CYCLOID, "k = [-1, 1, -1]", "k = [-1, 2, 1]"),
        &[
            "invalid field `arm.configuration.k`",
            "must be +1 or -1, got 2",
        ],
    );
    invalid(
        &replace(JOINTS, "[0.1, 0.1, 0.1, 0.1, 0.1, 0.1]", "[0.1, 0.1]"),
        &[
            "invalid field `path.waypoints[1]`",
            "2 angles given, the arm has 6 joints",
        ],
    );
    invalid(
        &replace(JOINTS, "times = [0.0, 1.0, 2.0]", "times = [0.0, 2.0, 1.0]"),
        &["invalid field `path.times[2]`", "times must increase"],
    );
    invalid(
        &replace(JOINTS, "times = [0.0, 1.0, 2.0]", "times = [0.0, 2.0]"),
        &["invalid field `path.waypoints`", "3 waypoints for 2 times"],
    );
    invalid(
        &replace(JOINTS, "[0.2, 0, 0, 0, 0, 0]", "[0.2, 0, 0, 0, 0, 7.0]"),
        &["invalid field `path.waypoints[2]`", "joint 6"],
    );
    invalid(
        &replace(
            JOINTS,
            "law = { kind = \"cycloid\" }",
            "law = { kind = \"cycloid\", duration = 2.0 }",
        ),
        &["invalid field `path.law.duration`", "path.times"],
    );
    invalid(
        &format!("{JOINTS}\n[tolerances]\nposition = 1e-3\n"),
        &["invalid field `tolerances`", "no Cartesian stage"],
    );
    invalid(
        &replace(
            AVOID,
            "model = \"sir1\"\nd1 = 1.0\na2 = 3.0\na3 = 2.0",
            "model = \"planar-2r\"\nlengths = [3.0, 2.0]",
        ),
        &["invalid field `path.kind`", "SIR-1 arm only"],
    );
    invalid(
        &replace(AVOID, "radius = 2.0", "radius = 2.0\nedge = 1.0"),
        &["invalid field `obstacle`", "not a mix"],
    );
}

#[test]
fn planning_failures_exit_4_and_write_nothing() {
    // Valid, but the knot cap cannot meet a 1 nm tolerance.
    let capped = replace(LINE, "position = 5e-4", "position = 1e-9\nmax_knots = 3");
    let out = fails(&capped);
    assert_eq!(out.code, Some(4), "{}", out.stderr);
    assert_eq!(out.check_code, Some(0), "check does not plan");
    assert!(out.stderr.contains("the pipeline failed"), "{}", out.stderr);
    assert!(out.stderr.contains("more than 3 knots"), "{}", out.stderr);
    // Where it stood, on the 10 s line.
    assert!(
        out.stderr.contains("the knots had reached t = "),
        "{}",
        out.stderr
    );
    assert!(
        out.stderr.contains("of a path ending at t = 10 s"),
        "{}",
        out.stderr
    );

    // The tip starts inside the sphere: every configuration's arm cuts it.
    let blocked = replace(AVOID, "start = [0.0, 3.0, 1.0]", "start = [3.0, 0.0, 0.5]");
    let out = fails(&blocked);
    assert_eq!(out.code, Some(4), "{}", out.stderr);
    assert!(
        out.stderr.contains("obstacle avoidance failed"),
        "{}",
        out.stderr
    );
}

#[test]
fn unreadable_jobs_exit_3() {
    let dir = tempfile::tempdir().unwrap();
    let run = knotpath_in(dir.path(), &["plan", "missing.toml"]);
    assert_eq!(run.code, Some(3));
    assert!(
        run.stderr.contains("missing.toml: cannot read the job"),
        "{}",
        run.stderr
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn outputs_that_cannot_be_written_exit_5_and_leave_things_as_they_were() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("job.toml"), LINE).unwrap();
    // The output "directory" is a file.
    std::fs::write(dir.path().join("out"), "keep").unwrap();
    let run = knotpath_in(dir.path(), &["plan", "job.toml", "--out", "out"]);
    assert_eq!(run.code, Some(5), "{}", run.stderr);
    assert!(run.stderr.contains("cannot write"), "{}", run.stderr);
    assert_eq!(
        std::fs::read_to_string(dir.path().join("out")).unwrap(),
        "keep"
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

#[test]
fn a_failed_plan_leaves_an_earlier_output_untouched() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("job.toml"), LINE).unwrap();
    let first = knotpath_in(dir.path(), &["plan", "job.toml", "--out", "out"]);
    assert_eq!(first.code, Some(0), "{}", first.stderr);
    let before = std::fs::read(dir.path().join("out/trajectory.csv")).unwrap();
    let capped = replace(LINE, "position = 5e-4", "position = 1e-9\nmax_knots = 3");
    std::fs::write(dir.path().join("job.toml"), capped).unwrap();
    let second = knotpath_in(dir.path(), &["plan", "job.toml", "--out", "out"]);
    assert_eq!(second.code, Some(4));
    assert_eq!(
        std::fs::read(dir.path().join("out/trajectory.csv")).unwrap(),
        before
    );
    assert_eq!(
        std::fs::read_dir(dir.path().join("out")).unwrap().count(),
        4
    );
}

/// A corner path (the slides' Example 362) for a 2R arm with unit links.
const CORNERS: &str = r#"[arm]
model = "planar-2r"
lengths = [1.0, 1.0]
elbow = "up"

[path]
kind = "corners"
points = [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]]
times = [0.0, 1.0, 2.0]
half_width = 0.1

[tolerances]
position = 1e-3
"#;

#[test]
fn arrays_must_have_their_length() {
    invalid(
        &replace(
            LINE,
            "lengths = [0.25, 0.25]",
            "lengths = [0.25, 0.25, 1.0]",
        ),
        &[
            "invalid field `arm.lengths` at line 3, column 11",
            "invalid length 3, expected an array of 2 values",
        ],
    );
    invalid(
        &replace(
            LINE,
            "[-0.028188, 0.37782549744, 0.0]",
            "[-0.028188, 0.37782549744, 0.0, 5.0]",
        ),
        &["invalid field `path.end.position`", "invalid length 4"],
    );
    invalid(
        &replace(CYCLOID, "k = [-1, 1, -1]", "k = [-1, 1, -1, 7]"),
        &["invalid field `arm.configuration.k`", "invalid length 4"],
    );
}

#[test]
fn configurations_are_required_where_used_and_refused_where_not() {
    invalid(
        &replace(LINE, "elbow = \"down\"\n", ""),
        &["invalid field `arm.elbow`", "missing: a Cartesian path"],
    );
    invalid(
        &replace(
            JOINTS,
            "model = \"puma560\"",
            "model = \"puma560\"\nconfiguration = { k = [1, 1, 1] }",
        ),
        &["invalid field `arm.configuration`", "not used"],
    );
    invalid(
        &replace(
            AVOID,
            "a3 = 2.0",
            "a3 = 2.0\nconfiguration = { facing = \"front\", elbow = \"up\" }",
        ),
        &["invalid field `arm.configuration`", "not used"],
    );
}

#[test]
fn values_are_refused_by_their_own_field() {
    invalid(
        &replace(
            JOINTS,
            "times = [0.0, 1.0, 2.0]",
            "times = [0.0, 1e-140, 2.0]",
        ),
        &["invalid field `path.times[1]`", "at least 0.000001 s"],
    );
    invalid(
        &replace(LINE, "duration = 10.0", "duration = 1e308"),
        &[
            "invalid field `path.law.duration`",
            "from 0.000001 to 1000000 s",
        ],
    );
    invalid(
        &replace(CORNERS, "half_width = 0.1", "half_width = 0.0"),
        &["invalid field `path.half_width`", "above 0"],
    );
    invalid(
        &replace(CORNERS, "[1.0, 1.0, 0.0], [0.0", "[1.0, 1.0, inf], [0.0"),
        &["invalid field `path.points[1][2]`", "got inf"],
    );
    invalid(
        &replace(AVOID, "d1 = 1.0", "d1 = -1.0"),
        &["invalid field `arm.d1`", "got -1"],
    );
    invalid(
        &replace(AVOID, "radius = 2.0", "radius = 0.0"),
        &["invalid field `obstacle.radius`", "got 0"],
    );
    invalid(
        &replace(AVOID, "distance = 4.0", "distance = 1e308"),
        &["invalid field `obstacle.distance`", "at most 1000000 m"],
    );
    invalid(
        &replace(AVOID, "distance = 4.0", "distance = 1.5"),
        &["invalid field `obstacle`", "reaches the arm's base axis"],
    );
    invalid(
        &replace(
            AVOID,
            "goal = [0.0, -3.0, 1.0]",
            "goal = [0.0, -3.0, 1.0]\nsamples = 1000000",
        ),
        &["invalid field `path.samples`", "from 2 to 16384"],
    );
    invalid(
        &format!("{CYCLOID}\n[tracking]\npreset = \"thesis\"\nstep_period = 1e-6\n"),
        &[
            "invalid field `tracking.step_period`",
            "shorter than joint 1's shortest pulse",
        ],
    );
    invalid(
        &format!("{CYCLOID}\n[tracking]\npreset = \"thesis\"\nlook_ahead = -0.1\n"),
        &[
            "invalid field `tracking.look_ahead`",
            "must be a time from 0",
        ],
    );
    invalid(
        &format!("{CYCLOID}\n[tracking]\npreset = \"thesis\"\nsettle_time = 1e5\n"),
        &[
            "invalid field `tracking`",
            "step times, more than the limit",
        ],
    );
    invalid(
        &format!("{LINE}\n[output]\njoint_names = [\"time\", \"elbow\"]\n"),
        &[
            "invalid field `output.joint_names[0]`",
            "a column of the knot table",
        ],
    );
    invalid(
        &format!("name = \"{}\"\n{LINE}", "a".repeat(65)),
        &["invalid field `name`", "1 to 64 letters"],
    );
}

#[test]
fn paths_that_stop_where_they_must_move_are_refused_by_check() {
    // The cycloid's cusp at t = 0: its curvature is undefined where the segmentation starts.
    invalid(
        &replace(
            CYCLOID,
            "kind = \"thesis-cycloid\"",
            "kind = \"thesis-cycloid\"\nstart_time = 0.0",
        ),
        &["invalid field `path`", "stationary at t = 0"],
    );
}

#[test]
fn trajectories_are_checked_against_the_joint_limits() {
    // Via-point cubics overshoot between close waypoints: joint 5 of the PUMA 560 passes its
    // 100° limit though every waypoint is inside it.
    // (The arm's rate limits lifted: with the PUMA's own, `check` refuses these cubics for
    // their acceleration first.)
    let job = replace(
        &replace(
            &replace(
                JOINTS,
                "times = [0.0, 1.0, 2.0]\nwaypoints = [[0, 0, 0, 0, 0, 0], [0.1, 0.1, 0.1, 0.1, 0.1, 0.1], [0.2, 0, 0, 0, 0, 0]]",
                "times = [0.0, 0.1, 2.0]\nwaypoints = [[0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 1.5, 0], [0, 0, 0, 0, 1.7, 0]]",
            ),
            "kind = \"cycloid\"",
            "kind = \"via-cubic\"",
        ),
        "model = \"puma560\"",
        "model = \"puma560\"\nvelocity_limits = [inf, inf, inf, inf, inf, inf]\nacceleration_limits = [inf, inf, inf, inf, inf, inf]",
    );
    let out = fails(&job);
    assert_eq!(out.code, Some(4), "{}", out.stderr);
    assert_eq!(out.check_code, Some(0), "check does not plan");
    assert!(out.stderr.contains("joint 5 reaches"), "{}", out.stderr);
    assert!(out.stderr.contains("outside its limits"), "{}", out.stderr);
}

#[test]
fn a_job_file_whose_name_makes_no_job_name_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("...toml"), LINE).unwrap();
    let run = knotpath_in(dir.path(), &["plan", "...toml"]);
    assert_eq!(run.code, Some(3), "{}", run.stderr);
    assert!(
        run.stderr.contains("invalid field `name`: missing"),
        "{}",
        run.stderr
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn an_output_directory_must_end_in_a_name() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("job.toml"), LINE).unwrap();
    let run = knotpath_in(dir.path(), &["plan", "job.toml", "--out", "a/b/.."]);
    assert_eq!(run.code, Some(5), "{}", run.stderr);
    assert!(run.stderr.contains("must end in a name"), "{}", run.stderr);
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, ["job.toml"]);
}

#[test]
fn a_law_ending_on_a_joint_limit_plans() {
    // π on a one-turn joint: the quintic ends within rounding of the limit, not past it (in
    // 6 s: its peak acceleration 5.77 π / 36 = 0.50 rad/s² is within joint 1's 0.785).
    let job = r#"[arm]
model = "puma560"
one_turn_limits = true

[path]
kind = "joints"
times = [0.0, 6.0]
waypoints = [[0, 0, 0, 0, 0, 0], [3.141592653589793, 0, 0, 0, 0, 0]]
law = { kind = "quintic" }
"#;
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("job.toml"), job).unwrap();
    let run = knotpath_in(dir.path(), &["plan", "job.toml", "--out", "out"]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
}

#[test]
fn a_path_through_a_hole_between_the_reach_instants_is_refused_by_check() {
    // The 2R with l2 just short of l1 has a hole of radius 1 mm at its base. The line passes
    // 0.5 mm from the base, through the hole, between two of the 257 instants at which the
    // reach is tried; the path's joint motion, differentiated at 1,025 instants with its
    // singularity margins refined between them, finds it, so `check` refuses the job and
    // `plan` never starts.
    let job = r#"[arm]
model = "planar-2r"
lengths = [1.0, 0.999]
elbow = "up"

[path]
kind = "line"
start = { position = [-0.32, 0.0005, 0.0] }
end = { position = [0.7, 0.0005, 0.0] }
law = { kind = "cubic", duration = 1.0 }

[tolerances]
position = 1e-4
"#;
    let out = fails(job);
    assert_eq!(out.check_code, Some(3), "{}", out.stderr);
    assert_eq!(out.code, Some(3), "{}", out.stderr);
    assert!(
        out.stderr.contains("invalid field `path`"),
        "{}",
        out.stderr
    );
    assert!(out.stderr.contains("inner reach"), "{}", out.stderr);
}

#[test]
fn more_values_are_refused_by_their_own_field() {
    invalid(
        &replace(LINE, "duration = 10.0", "duration = 10.0, start_time = 1e9"),
        &["invalid field `path.law.start_time`", "at most 1000000 s"],
    );
    invalid(
        &replace(CORNERS, "times = [0.0, 1.0, 2.0]", "times = [0.0, 1.0]"),
        &["invalid field `path.times`", "2 times for 3 points"],
    );
    invalid(
        &format!(
            "{LINE}\n[[tracking.motor]]\nsteps_per_revolution = 400\nmax_speed = 314.0\nmax_acceleration = 17.0\nmax_pulse_rate = 20000.0\ngear_ratio = 0.0\n\n[[tracking.motor]]\nsteps_per_revolution = 0\nmax_speed = 314.0\nmax_acceleration = 17.0\nmax_pulse_rate = 20000.0\n"
        ),
        &["invalid field `tracking.motor[0].gear_ratio`", "got 0"],
    );
}

/// `configuration = "run"` (the usual toolbox's letters: righty, elbow up, its `n`, which is
/// knotpath's flip) is the thesis's k = [−1, 1, −1]: `check` says the same of both; a code
/// that is not one is refused at the field, naming it.
#[test]
fn a_puma_configuration_may_be_the_toolbox_letters() {
    let check = |job: &str| {
        let dir = tempfile::tempdir().expect("temporary directory");
        std::fs::write(dir.path().join("job.toml"), job).expect("job written");
        knotpath_in(dir.path(), &["check", "job.toml"])
    };
    let by_k = check(CYCLOID);
    let by_code = check(&replace(
        CYCLOID,
        "configuration = { k = [-1, 1, -1] }",
        "configuration = \"run\"",
    ));
    assert_eq!(by_k.code, Some(0), "{}", by_k.stderr);
    assert_eq!(by_code.code, Some(0), "{}", by_code.stderr);
    assert_eq!(by_code.stdout, by_k.stdout);
    assert!(by_k.stdout.contains("ok: job"), "{}", by_k.stdout);
    invalid(
        &replace(
            CYCLOID,
            "configuration = { k = [-1, 1, -1] }",
            "configuration = \"rux\"",
        ),
        &[
            "invalid field `arm.configuration`",
            "\"rux\"",
            "l or r (shoulder), u or d (elbow), n or f (wrist)",
        ],
    );
}

/// `[spline] ends` read as the library's `EndStates`: given end states for every joint plan
/// like `"rest"` when they are zero, and a count that is not the arm's is refused at the field.
#[test]
fn given_end_states_are_one_per_joint() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let rest = format!("{LINE}\n[spline]\nends = \"rest\"\n");
    let zero = "{ start = { velocity = 0.0, acceleration = 0.0 }, end = { velocity = 0.0, acceleration = 0.0 } }";
    let given = format!("{LINE}\n[spline]\nends = {{ given = [{zero}, {zero}] }}\n");
    let mut reports = Vec::new();
    for (name, job) in [("rest", &rest), ("given", &given)] {
        std::fs::write(dir.path().join(format!("{name}.toml")), job).expect("job written");
        let out = format!("{name}-out");
        let run = knotpath_in(
            dir.path(),
            &["plan", &format!("{name}.toml"), "--out", &out],
        );
        assert_eq!(run.code, Some(0), "{name}: {}", run.stderr);
        reports.push(
            std::fs::read_to_string(dir.path().join(out).join("trajectory.csv")).expect("csv"),
        );
    }
    assert_eq!(reports[0], reports[1]);
    invalid(
        &format!("{LINE}\n[spline]\nends = {{ given = [{zero}] }}\n"),
        &[
            "invalid field `spline.ends.given`",
            "1 end states given, the arm has 2 joints",
        ],
    );
}
