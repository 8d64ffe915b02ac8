//! The exports: the joint trajectory sampled at the output rate and streamed to CSV and to
//! JSON shaped like a ROS `trajectory_msgs/JointTrajectory`, the knot table (CSV), and the
//! staging that puts them all in place or none.

use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use knotpath::kinematics::JointLimits;
use knotpath::profiles::{Profile, SampleGrid, State};
use serde::Serialize;

use crate::plan::{KnotRow, PathCheck};

/// The trajectory's file names in the output directory.
pub const TRAJECTORY_CSV: &str = "trajectory.csv";
/// The ROS-shaped JSON trajectory.
pub const TRAJECTORY_JSON: &str = "trajectory.json";
/// The knot table.
pub const KNOTS_CSV: &str = "knots.csv";
/// The report, as printed.
pub const REPORT_TXT: &str = "report.txt";

/// A ROS 2 `builtin_interfaces/Duration`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Duration {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds, 0 to 999 999 999.
    pub nanosec: u32,
}

impl Duration {
    /// The duration nearest `seconds` (clamped to 0 and to `i32::MAX` s), to the nanosecond.
    #[must_use]
    pub fn from_seconds(seconds: f64) -> Self {
        let nanoseconds = (seconds.max(0.0) * 1e9)
            .round()
            .min(f64::from(i32::MAX) * 1e9);
        // Exact conversions: 0 ≤ nanoseconds ≤ 2^31 · 1e9 < 2^63.
        let total = nanoseconds as u64;
        Self {
            sec: i32::try_from(total / 1_000_000_000).unwrap_or(i32::MAX),
            nanosec: u32::try_from(total % 1_000_000_000).unwrap_or(0),
        }
    }
}

/// A `std_msgs/Header`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Header {
    /// Zero: the trajectory starts when it is sent.
    pub stamp: Duration,
    /// The frame of the joints' parent (empty: the robot's base).
    pub frame_id: String,
}

/// A `trajectory_msgs/JointTrajectoryPoint`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointTrajectoryPoint<'a> {
    /// Joint angles, rad.
    pub positions: &'a [f64],
    /// Joint rates, rad/s.
    pub velocities: &'a [f64],
    /// Joint accelerations, rad/s².
    pub accelerations: &'a [f64],
    /// Empty: no efforts are planned.
    pub effort: &'a [f64],
    /// Time from the trajectory's start.
    pub time_from_start: Duration,
}

/// What is sampled and against which limits.
pub struct Trajectory<'a> {
    /// The joints' names.
    pub names: &'a [String],
    /// One profile per joint.
    pub profiles: &'a knotpath::profiles::Trajectory,
    /// The arm's joint limits, one per joint.
    pub limits: &'a [JointLimits],
    /// The arm's velocity limits, rad/s, one per joint (infinite: none).
    pub velocity_limits: &'a [f64],
    /// The arm's acceleration limits, rad/s², one per joint (infinite: none).
    pub acceleration_limits: &'a [f64],
    /// For a Cartesian path with enforced tolerances: every sample's forward kinematics
    /// against the path.
    pub path_check: Option<&'a PathCheck>,
    /// The instants sampled: from the first to the last at the output rate.
    pub grid: SampleGrid,
}

/// One joint over the samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointRange {
    /// Smallest angle, rad.
    pub lowest: f64,
    /// Largest angle, rad.
    pub highest: f64,
    /// Largest |q̇|, rad/s.
    pub max_velocity: f64,
    /// Largest |q̈|, rad/s².
    pub max_acceleration: f64,
}

/// What the samples held.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleSummary {
    /// Number of samples.
    pub samples: usize,
    /// The first and last instants, s.
    pub span: (f64, f64),
    /// Per joint.
    pub joints: Vec<JointRange>,
}

pub use crate::outcome::{DEVIATION_SLACK, LIMIT_SLACK, RATE_SLACK};

/// Why a trajectory could not be exported.
#[derive(Debug)]
pub enum StreamError {
    /// Writing a file failed.
    Io {
        /// Which file.
        file: &'static str,
        /// The error.
        source: io::Error,
    },
    /// A sample is NaN or infinite.
    NotFinite {
        /// Joint, from 0.
        joint: usize,
        /// Time, s.
        time: f64,
    },
    /// A sample is outside the joint's limits.
    OutOfLimits {
        /// Joint, from 0.
        joint: usize,
        /// Time, s.
        time: f64,
        /// The angle, rad.
        value: f64,
        /// The limits.
        limits: JointLimits,
    },
    /// A sample's velocity or acceleration is beyond the joint's limit.
    RateLimit {
        /// Joint, from 0.
        joint: usize,
        /// Time, s.
        time: f64,
        /// "velocity" or "acceleration".
        quantity: &'static str,
        /// The value, rad/s or rad/s².
        value: f64,
        /// The limit.
        limit: f64,
    },
    /// A sample's forward kinematics leaves the path by more than the tolerance.
    OffPath {
        /// Time, s.
        time: f64,
        /// Its deviation: position (m), orientation (rad).
        deviation: knotpath::cartesian::Deviation,
        /// The tolerances.
        tolerance: knotpath::cartesian::Deviation,
    },
}

impl std::fmt::Display for StreamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Io { file, source } => write!(f, "{file}: {source}"),
            Self::NotFinite { joint, time } => write!(
                f,
                "joint {}'s trajectory is not finite at t = {time} s",
                joint + 1
            ),
            Self::OutOfLimits {
                joint,
                time,
                value,
                limits,
            } => write!(
                f,
                "joint {} reaches {value} rad at t = {time} s, outside its limits [{}, {}] rad",
                joint + 1,
                limits.lower,
                limits.upper
            ),
            Self::RateLimit {
                joint,
                time,
                quantity,
                value,
                limit,
            } => write!(
                f,
                "joint {}'s {quantity} is {value} at t = {time} s, beyond its limit of {limit} ({})",
                joint + 1,
                if *quantity == "velocity" {
                    "rad/s"
                } else {
                    "rad/s^2"
                }
            ),
            Self::OffPath {
                time,
                deviation,
                tolerance,
            } => {
                write!(
                    f,
                    "the sample at t = {time} s leaves the path by {:e} m (tolerance {:e} m)",
                    deviation.position, tolerance.position
                )?;
                if tolerance.orientation.is_finite() {
                    write!(
                        f,
                        " and {:e} rad (tolerance {:e} rad)",
                        deviation.orientation, tolerance.orientation
                    )?;
                }
                Ok(())
            }
        }
    }
}

/// Samples the trajectory at its instants and writes each sample at once, as a CSV row and
/// a JSON point; refuses a sample that is not finite, outside the joint limits (by more
/// than [`LIMIT_SLACK`]), beyond a velocity or acceleration limit, or (with a path check)
/// off the path by more than the tolerances. `tick` is
/// called once per sample (for progress). Nothing is held but one sample.
///
/// The CSV: `time`, then `<joint>_q`, `<joint>_qdot`, `<joint>_qddot` for each joint (s, rad,
/// rad/s, rad/s²), numbers in their shortest round-trip form. The JSON: a ROS
/// `JointTrajectory`, `time_from_start` from the first instant.
///
/// # Errors
/// [`StreamError`].
pub fn stream_trajectory(
    trajectory: &Trajectory<'_>,
    csv: &mut impl Write,
    json: &mut impl Write,
    mut tick: impl FnMut(),
) -> Result<SampleSummary, StreamError> {
    use std::fmt::Write as _;
    let to_csv = |source| StreamError::Io {
        file: TRAJECTORY_CSV,
        source,
    };
    let to_json = |source| StreamError::Io {
        file: TRAJECTORY_JSON,
        source,
    };
    let joints = trajectory.profiles.len();
    let grid = &trajectory.grid;
    let count = grid.count();
    // Each row and point is formatted into a reused buffer (which cannot fail), then written.
    let mut row = String::from("time");
    for name in trajectory.names {
        let _ = write!(row, ",{name}_q,{name}_qdot,{name}_qddot");
    }
    row.push('\n');
    csv.write_all(row.as_bytes()).map_err(to_csv)?;
    let mut point = Vec::new();
    point.extend_from_slice(b"{\n  \"header\": ");
    let header = Header {
        stamp: Duration { sec: 0, nanosec: 0 },
        frame_id: String::new(),
    };
    serde_json::to_writer(&mut point, &header).map_err(|e| to_json(e.into()))?;
    point.extend_from_slice(b",\n  \"joint_names\": ");
    serde_json::to_writer(&mut point, trajectory.names).map_err(|e| to_json(e.into()))?;
    point.extend_from_slice(b",\n  \"points\": [");
    json.write_all(&point).map_err(to_json)?;

    let mut ranges = vec![
        JointRange {
            lowest: f64::INFINITY,
            highest: f64::NEG_INFINITY,
            max_velocity: 0.0,
            max_acceleration: 0.0,
        };
        joints
    ];
    let (mut positions, mut velocities, mut accelerations) =
        (vec![0.0; joints], vec![0.0; joints], vec![0.0; joints]);
    for (k, t) in grid.instants().enumerate() {
        row.clear();
        let _ = write!(row, "{t}");
        for (j, profile) in trajectory.profiles.iter().enumerate() {
            let State {
                position,
                velocity,
                acceleration,
                ..
            } = profile.state(t);
            if !(position.is_finite() && velocity.is_finite() && acceleration.is_finite()) {
                return Err(StreamError::NotFinite { joint: j, time: t });
            }
            if let Some(limits) = trajectory.limits.get(j)
                && !(limits.lower - LIMIT_SLACK..=limits.upper + LIMIT_SLACK).contains(&position)
            {
                return Err(StreamError::OutOfLimits {
                    joint: j,
                    time: t,
                    value: position,
                    limits: *limits,
                });
            }
            for (quantity, value, limits) in [
                ("velocity", velocity, trajectory.velocity_limits),
                ("acceleration", acceleration, trajectory.acceleration_limits),
            ] {
                if let Some(&limit) = limits.get(j)
                    && knotpath::kinematics::exceeds(value.abs(), limit * (1.0 + RATE_SLACK))
                {
                    return Err(StreamError::RateLimit {
                        joint: j,
                        time: t,
                        quantity,
                        value,
                        limit,
                    });
                }
            }
            let _ = write!(row, ",{position},{velocity},{acceleration}");
            positions[j] = position;
            velocities[j] = velocity;
            accelerations[j] = acceleration;
            let r = &mut ranges[j];
            r.lowest = r.lowest.min(position);
            r.highest = r.highest.max(position);
            r.max_velocity = r.max_velocity.max(velocity.abs());
            r.max_acceleration = r.max_acceleration.max(acceleration.abs());
        }
        if let Some(check) = trajectory.path_check {
            let deviation = check.deviation(t, &positions);
            let tolerance = check.tolerance;
            let slack = 1.0 + DEVIATION_SLACK;
            if !(deviation.position <= tolerance.position * slack
                && deviation.orientation <= tolerance.orientation * slack)
            {
                return Err(StreamError::OffPath {
                    time: t,
                    deviation,
                    tolerance,
                });
            }
        }
        row.push('\n');
        csv.write_all(row.as_bytes()).map_err(to_csv)?;
        point.clear();
        point.extend_from_slice(if k == 0 { b"\n    " } else { b",\n    " });
        let sample = JointTrajectoryPoint {
            positions: &positions,
            velocities: &velocities,
            accelerations: &accelerations,
            effort: &[],
            time_from_start: Duration::from_seconds(t - grid.start()),
        };
        serde_json::to_writer(&mut point, &sample).map_err(|e| to_json(e.into()))?;
        json.write_all(&point).map_err(to_json)?;
        tick();
    }
    json.write_all(b"\n  ]\n}\n").map_err(to_json)?;
    Ok(SampleSummary {
        samples: count,
        span: (grid.start(), grid.end()),
        joints: ranges,
    })
}

/// Writes the knot table as CSV: `index`, `time`, the tip position `x`, `y`, `z` (m), its
/// orientation as a unit quaternion `qw`, `qx`, `qy`, `qz`, the joints (rad) under their
/// names and, for via points, what the planner did there (`note`).
///
/// # Errors
/// The writer's.
pub fn write_knots(out: &mut impl Write, names: &[String], knots: &[KnotRow]) -> io::Result<()> {
    let notes = knots.iter().any(|k| k.note.is_some());
    write!(out, "index,time,x,y,z,qw,qx,qy,qz")?;
    for name in names {
        write!(out, ",{name}")?;
    }
    if notes {
        write!(out, ",note")?;
    }
    writeln!(out)?;
    for (i, k) in knots.iter().enumerate() {
        let q = k.rotation.quaternion();
        write!(
            out,
            "{i},{},{},{},{},{},{},{},{}",
            k.time, k.position.x, k.position.y, k.position.z, q.w, q.i, q.j, q.k
        )?;
        for v in &k.joints {
            write!(out, ",{v}")?;
        }
        if notes {
            write!(out, ",{}", k.note.as_deref().unwrap_or(""))?;
        }
        writeln!(out)?;
    }
    Ok(())
}

/// Output files written under temporary names and put in place together by
/// [`commit`](Self::commit); dropped without a commit, everything it made is removed.
///
/// - A directory that does not exist is built whole under a hidden name beside it
///   (`.knotpath-tmp.<pid>.<name>`), then renamed into place: one step. Parent directories
///   it had to make are removed again if the commit does not happen.
/// - Into an existing directory, each file is written as `.knotpath-tmp.<pid>.<file>`. At the
///   commit every file it replaces is first set aside (`.knotpath-old.<pid>.<file>`), and if
///   any rename fails the set-aside files are put back. The directory is locked meanwhile
///   (an advisory `flock` on the directory itself, released by the system when the process
///   ends, however it ends), so a second `knotpath` cannot write into it at the same time.
/// - What a `knotpath` that was killed left (its pid no longer running, as `/proc` tells) is
///   cleared by the next one that writes there: its temporaries removed, its set-aside files
///   put back where their file is missing (a rollback it did not finish), else removed.
///   Only names of that exact form are touched.
#[derive(Debug)]
pub struct Staging {
    dir: PathBuf,
    place: Place,
    /// (final name, temporary path) of each file created.
    files: Vec<(String, PathBuf)>,
    /// Directories made for the output's parent, deepest first.
    made_parents: Vec<PathBuf>,
    committed: bool,
}

#[derive(Debug)]
enum Place {
    /// Into a new directory, built at this temporary path.
    New(PathBuf),
    /// Into an existing directory, holding its lock until the staging is dropped.
    Existing { _lock: DirectoryLock },
}

/// The hidden prefix of temporaries.
const TEMPORARY: &str = ".knotpath-tmp.";
/// The hidden prefix of replaced files set aside during a commit.
const SET_ASIDE: &str = ".knotpath-old.";

type WriteResult<T> = Result<T, (PathBuf, io::Error)>;

/// `.<prefix><pid>.<name>`.
fn hidden(prefix: &str, name: &str) -> String {
    format!("{prefix}{}.{name}", std::process::id())
}

impl Staging {
    /// Prepares to write `files` (their names) into `dir`.
    ///
    /// # Errors
    /// The path and the I/O error: `dir` is a file, ends in `.` or `..` while it does not
    /// exist, cannot be made, holds a directory where an output file goes, or another
    /// `knotpath` is writing into it.
    pub fn begin(dir: &Path, files: &[&str]) -> WriteResult<Self> {
        let parent = match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let stem = dir.file_name().map(|n| n.to_string_lossy().into_owned());
        if let Some(stem) = &stem {
            clear_stale(&parent, |name| name == stem, false);
        }
        if dir.exists() {
            if !dir.is_dir() {
                return Err((
                    dir.to_path_buf(),
                    io::Error::new(
                        io::ErrorKind::AlreadyExists,
                        "exists and is not a directory",
                    ),
                ));
            }
            let lock = DirectoryLock::take(dir)?;
            clear_stale(dir, |name| files.contains(&name), true);
            for name in files {
                let target = dir.join(name);
                if target.exists() && !target.is_file() {
                    return Err((
                        target,
                        io::Error::new(
                            io::ErrorKind::AlreadyExists,
                            "exists and is not a file: it is not replaced",
                        ),
                    ));
                }
            }
            return Ok(Self {
                dir: dir.to_path_buf(),
                place: Place::Existing { _lock: lock },
                files: Vec::new(),
                made_parents: Vec::new(),
                committed: false,
            });
        }
        let Some(stem) = stem else {
            return Err((
                dir.to_path_buf(),
                io::Error::new(
                    io::ErrorKind::InvalidInput,
                    "a new output directory must end in a name (not `.` or `..`)",
                ),
            ));
        };
        let mut made_parents = Vec::new();
        let mut missing = parent.as_path();
        while !missing.exists() {
            made_parents.push(missing.to_path_buf());
            match missing.parent() {
                Some(p) if !p.as_os_str().is_empty() => missing = p,
                _ => break,
            }
        }
        let staging = Self {
            dir: dir.to_path_buf(),
            place: Place::New(parent.join(hidden(TEMPORARY, &stem))),
            files: Vec::new(),
            made_parents,
            committed: false,
        };
        fs::create_dir_all(&parent).map_err(|e| (parent.clone(), e))?;
        if let Place::New(temporary) = &staging.place {
            fs::create_dir(temporary).map_err(|e| (temporary.clone(), e))?;
        }
        Ok(staging)
    }

    /// A new output file `name`, buffered.
    ///
    /// # Errors
    /// The path and the I/O error.
    pub fn create(&mut self, name: &str) -> WriteResult<BufWriter<File>> {
        let path = match &self.place {
            Place::New(temporary) => temporary.join(name),
            Place::Existing { .. } => self.dir.join(hidden(TEMPORARY, name)),
        };
        let file = File::create(&path).map_err(|e| (path.clone(), e))?;
        self.files.push((name.to_owned(), path));
        Ok(BufWriter::new(file))
    }

    /// Puts every file in place, or none.
    ///
    /// # Errors
    /// The path and the I/O error; what was there before is left as it was.
    pub fn commit(mut self) -> WriteResult<()> {
        match &self.place {
            Place::New(temporary) => {
                fs::rename(temporary, &self.dir).map_err(|e| (self.dir.clone(), e))?;
            }
            Place::Existing { .. } => {
                // (target, set-aside copy of what it replaced, if any) of each file moved in.
                let mut moved: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
                let mut outcome = Ok(());
                for (name, temporary) in &self.files {
                    let target = self.dir.join(name);
                    let aside = self.dir.join(hidden(SET_ASIDE, name));
                    let had = target.exists();
                    if had && let Err(e) = fs::rename(&target, &aside) {
                        outcome = Err((target, e));
                        break;
                    }
                    if let Err(e) = fs::rename(temporary, &target) {
                        if had {
                            let _ = fs::rename(&aside, &target);
                        }
                        outcome = Err((target, e));
                        break;
                    }
                    moved.push((target, had.then_some(aside)));
                }
                if let Err(e) = outcome {
                    for (target, aside) in moved.iter().rev() {
                        let _ = fs::remove_file(target);
                        if let Some(aside) = aside {
                            let _ = fs::rename(aside, target);
                        }
                    }
                    return Err(e);
                }
                for aside in moved.iter().filter_map(|(_, a)| a.as_ref()) {
                    let _ = fs::remove_file(aside);
                }
            }
        }
        self.committed = true;
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if self.committed {
            return;
        }
        match &self.place {
            Place::New(temporary) => {
                let _ = fs::remove_dir_all(temporary);
                for dir in &self.made_parents {
                    let _ = fs::remove_dir(dir);
                }
            }
            Place::Existing { .. } => {
                for (_, temporary) in &self.files {
                    let _ = fs::remove_file(temporary);
                }
            }
        }
    }
}

/// An exclusive advisory lock on a directory, held while the value lives (and released by
/// the system if the process dies).
#[derive(Debug)]
struct DirectoryLock {
    _file: File,
}

impl DirectoryLock {
    fn take(dir: &Path) -> WriteResult<Self> {
        let file = lock_handle(dir).map_err(|e| (dir.to_path_buf(), e))?;
        match file.try_lock() {
            Ok(()) => Ok(Self { _file: file }),
            Err(fs::TryLockError::WouldBlock) => Err((
                dir.to_path_buf(),
                io::Error::new(
                    io::ErrorKind::WouldBlock,
                    "another knotpath is writing into this directory",
                ),
            )),
            Err(fs::TryLockError::Error(e)) => Err((dir.to_path_buf(), e)),
        }
    }
}

/// What is locked: the directory itself where it can be opened (Unix), else a lock file in
/// it, `.knotpath.lock`, which is left in place (removing a lock file races with its next
/// taker).
fn lock_handle(dir: &Path) -> io::Result<File> {
    #[cfg(unix)]
    {
        File::open(dir)
    }
    #[cfg(not(unix))]
    {
        fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(dir.join(".knotpath.lock"))
    }
}

/// Whether process `pid` runs (where `/proc` tells; elsewhere assumed running, so that
/// nothing is cleared).
fn running(pid: u32) -> bool {
    let proc = Path::new("/proc");
    !proc.is_dir() || proc.join(pid.to_string()).exists()
}

/// Clears in `dir` the temporaries (and, with `set_aside`, the set-aside files) of killed
/// writers whose final name `ours` selects: temporaries removed; a set-aside file put back
/// where its file is missing, else removed.
fn clear_stale(dir: &Path, ours: impl Fn(&str) -> bool, set_aside: bool) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let entry_name = entry.file_name().to_string_lossy().into_owned();
        let (prefix, is_aside) = if entry_name.starts_with(TEMPORARY) {
            (TEMPORARY, false)
        } else if set_aside && entry_name.starts_with(SET_ASIDE) {
            (SET_ASIDE, true)
        } else {
            continue;
        };
        let Some((pid, name)) = entry_name[prefix.len()..].split_once('.') else {
            continue;
        };
        let Ok(pid) = pid.parse::<u32>() else {
            continue;
        };
        if !ours(name) || pid == std::process::id() || running(pid) {
            continue;
        }
        let path = entry.path();
        if is_aside {
            let target = dir.join(name);
            if !target.exists() {
                let _ = fs::rename(&path, &target);
                continue;
            }
        }
        let _ = if path.is_dir() {
            fs::remove_dir_all(&path)
        } else {
            fs::remove_file(&path)
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_split_seconds_and_nanoseconds() {
        assert_eq!(
            Duration::from_seconds(1.25),
            Duration {
                sec: 1,
                nanosec: 250_000_000
            }
        );
        assert_eq!(
            Duration::from_seconds(0.99),
            Duration {
                sec: 0,
                nanosec: 990_000_000
            }
        );
        assert_eq!(
            Duration::from_seconds(-1.0),
            Duration { sec: 0, nanosec: 0 }
        );
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut n: Vec<_> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        n.sort();
        n
    }

    fn stage(dir: &Path, files: &[(&str, &[u8])]) -> WriteResult<Staging> {
        let names: Vec<&str> = files.iter().map(|(n, _)| *n).collect();
        let mut staging = Staging::begin(dir, &names)?;
        for (name, bytes) in files {
            let mut w = staging.create(name)?;
            w.write_all(bytes).unwrap();
            w.flush().unwrap();
        }
        Ok(staging)
    }

    #[test]
    fn a_new_directory_appears_whole_or_not_at_all() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("a/b/out");
        // Dropped without a commit: nothing, not even the parents it made.
        drop(stage(&dir, &[("x.csv", b"1")]).unwrap());
        assert!(names(root.path()).is_empty());
        stage(&dir, &[("x.csv", b"1"), ("y.csv", b"2")])
            .unwrap()
            .commit()
            .unwrap();
        assert_eq!(names(&dir), ["x.csv", "y.csv"]);
        assert_eq!(names(&root.path().join("a/b")), ["out"]);
    }

    #[test]
    fn an_existing_directory_gets_every_file_or_keeps_the_old_ones() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("out");
        stage(&dir, &[("x.csv", b"old x"), ("y.csv", b"old y")])
            .unwrap()
            .commit()
            .unwrap();
        // The second file's rename fails (its temporary is gone): the first is put back.
        let staging = stage(&dir, &[("x.csv", b"new x"), ("y.csv", b"new y")]).unwrap();
        fs::remove_file(dir.join(hidden(TEMPORARY, "y.csv"))).unwrap();
        assert!(staging.commit().is_err());
        assert_eq!(fs::read(dir.join("x.csv")).unwrap(), b"old x");
        assert_eq!(fs::read(dir.join("y.csv")).unwrap(), b"old y");
        assert_eq!(names(&dir), ["x.csv", "y.csv"]);
        // Replaced when it can be.
        stage(&dir, &[("x.csv", b"new x"), ("y.csv", b"new y")])
            .unwrap()
            .commit()
            .unwrap();
        assert_eq!(fs::read(dir.join("y.csv")).unwrap(), b"new y");
        assert_eq!(names(&dir), ["x.csv", "y.csv"]);
        // A directory where an output goes is refused before anything is written.
        fs::remove_file(dir.join("y.csv")).unwrap();
        fs::create_dir(dir.join("y.csv")).unwrap();
        assert!(Staging::begin(&dir, &["x.csv", "y.csv"]).is_err());
        assert_eq!(fs::read(dir.join("x.csv")).unwrap(), b"new x");
        assert_eq!(names(&dir), ["x.csv", "y.csv"]);
    }

    #[test]
    fn one_writer_at_a_time_and_stale_leftovers_go() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("out");
        fs::create_dir(&dir).unwrap();
        let first = Staging::begin(&dir, &["x.csv"]).unwrap();
        assert!(
            Staging::begin(&dir, &["x.csv"]).is_err(),
            "the lock is held"
        );
        drop(first);
        // A killed writer (pid 0 is never a user process in /proc) left a temporary and a
        // set-aside copy whose file it had not put back; a user's look-alike files stay.
        fs::write(dir.join(".knotpath-tmp.0.x.csv"), "partial").unwrap();
        fs::write(dir.join(".knotpath-old.0.y.csv"), "old y").unwrap();
        fs::write(dir.join(".y.csv.0.old"), "user's").unwrap();
        fs::write(dir.join(".knotpath-tmp.0.mine"), "user's").unwrap();
        fs::write(root.path().join(".knotpath-tmp.0.out"), "").unwrap();
        stage(&dir, &[("x.csv", b"1"), ("y.csv", b"2")])
            .unwrap()
            .commit()
            .unwrap();
        assert_eq!(
            names(&dir),
            [".knotpath-tmp.0.mine", ".y.csv.0.old", "x.csv", "y.csv"]
        );
        assert_eq!(names(root.path()), ["out"]);
        // The set-aside y.csv was put back first, then replaced by the commit.
        assert_eq!(fs::read(dir.join("y.csv")).unwrap(), b"2");
        fs::write(dir.join(".knotpath-old.0.z.csv"), "old z").unwrap();
        stage(&dir, &[("z.csv", b"")]).unwrap();
        assert_eq!(
            fs::read(dir.join("z.csv")).unwrap(),
            b"old z",
            "a rollback finished"
        );
    }

    #[test]
    fn a_file_where_the_directory_should_be_is_refused() {
        let root = tempfile::tempdir().unwrap();
        let file = root.path().join("f");
        fs::write(&file, b"").unwrap();
        assert!(Staging::begin(&file, &["x.csv"]).is_err());
        assert!(Staging::begin(&root.path().join("new/.."), &["x.csv"]).is_err());
        assert_eq!(names(root.path()), ["f"]);
    }

    /// A 2R tip on a circle arc, checked against the arc's chord: refused at half the arc's
    /// sagitta (naming the time and both figures), passed at twice it; a rate past its limit
    /// is refused naming the joint.
    #[test]
    fn samples_are_checked_against_the_path_and_the_rates() {
        use knotpath::cartesian::{Deviation, LinePath};
        use knotpath::kinematics::{Elbow, Planar2R};
        use knotpath::profiles::Polynomial;
        use nalgebra::Isometry3;

        let arm = Planar2R::new(0.25, 0.25).unwrap();
        // The tip at joints (q1, q2) = (θ(t), 1.2): a circle arc of radius r around the base.
        let r = (2.0 * 0.0625 * (1.0 + 1.2f64.cos())).sqrt();
        let theta = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 0.2).unwrap();
        let q1: Box<dyn Profile + Send + Sync> = Box::new(theta);
        let q2: Box<dyn Profile + Send + Sync> =
            Box::new(Polynomial::rest_to_rest_cubic(0.0, 1.0, 1.2, 1.2).unwrap());
        let profiles = knotpath::profiles::Trajectory::new(vec![q1, q2]).unwrap();
        // The arc's chord, at the same law: the arc leaves it by its sagitta r (1 − cos 0.1)
        // in the middle (and by less than 2 % of that more anywhere else).
        let tip = |q: f64| {
            let p = arm.tip(&[q, 1.2]);
            Isometry3::translation(p.x, p.y, 0.0)
        };
        let chord = LinePath::new(tip(0.0), tip(0.2), theta).unwrap();
        let sag = r * (1.0 - 0.1f64.cos());
        let run = |tolerance: f64, velocity: f64| {
            let check = PathCheck {
                path: Box::new(chord.clone()),
                arm: std::sync::Arc::clone(
                    crate::arm::BuiltArm::new(crate::job::ArmModel::Planar2R, arm, Elbow::Down)
                        .object(),
                ),
                tolerance: Deviation {
                    position: tolerance,
                    orientation: f64::INFINITY,
                },
                time_map: None,
            };
            let names = ["a".to_owned(), "b".to_owned()];
            let limits = [knotpath::kinematics::JointLimits::FULL_TURN; 2];
            let trajectory = Trajectory {
                names: &names,
                profiles: &profiles,
                limits: &limits,
                velocity_limits: &[velocity, f64::INFINITY],
                acceleration_limits: &[],
                path_check: Some(&check),
                grid: SampleGrid::new(0.0, 1.0, 100.0).unwrap(),
            };
            stream_trajectory(&trajectory, &mut io::sink(), &mut io::sink(), || {})
        };
        match run(0.5 * sag, 1.0) {
            Err(StreamError::OffPath {
                time, deviation, ..
            }) => {
                assert!(time > 0.0 && time < 1.0, "{time}");
                assert!(deviation.position > 0.5 * sag, "{deviation:?}");
            }
            other => panic!("{other:?}"),
        }
        let e = run(0.5 * sag, 1.0).unwrap_err().to_string();
        assert!(
            e.contains("leaves the path by") && e.contains("tolerance"),
            "{e}"
        );
        assert!(run(2.0 * sag, 1.0).is_ok());
        // θ′ peaks at 1.5 × 0.2 = 0.3 rad/s at t = ½.
        match run(2.0 * sag, 0.25) {
            Err(StreamError::RateLimit {
                joint: 0,
                quantity: "velocity",
                value,
                limit,
                ..
            }) => assert!(value > 0.25 && limit == 0.25),
            other => panic!("{other:?}"),
        }
    }
}
