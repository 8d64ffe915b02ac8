//! The exports: the joint trajectory sampled at the output rate (CSV, and JSON shaped like a
//! ROS `trajectory_msgs/JointTrajectory`), the knot table (CSV), and writing them all or none.

use std::fmt::Write as _;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use knotpath::profiles::{Profile, State};
use serde::Serialize;

use crate::build::MAX_SAMPLES;
use crate::plan::KnotRow;

/// The trajectory's file names in the output directory.
pub const TRAJECTORY_CSV: &str = "trajectory.csv";
/// The ROS-shaped JSON trajectory.
pub const TRAJECTORY_JSON: &str = "trajectory.json";
/// The knot table.
pub const KNOTS_CSV: &str = "knots.csv";
/// The report, as printed.
pub const REPORT_TXT: &str = "report.txt";

/// The trajectory at the output instants.
#[derive(Debug, Clone, PartialEq)]
pub struct Samples {
    /// The instants, s (path time).
    pub times: Vec<f64>,
    /// `states[k][j]`: joint j at instant k.
    pub states: Vec<Vec<State>>,
}

/// How many instants [`instants`] gives over [`t0`, `tf`] at `rate` (saturating at
/// `usize::MAX` for an absurd span).
#[must_use]
pub fn sample_count(t0: f64, tf: f64, rate: f64) -> usize {
    let whole = ((tf - t0) * rate).floor();
    if !(whole.is_finite() && whole >= 0.0) {
        return usize::MAX;
    }
    if whole >= MAX_SAMPLES as f64 {
        return usize::MAX;
    }
    let steps = whole as usize;
    let last = t0 + steps as f64 / rate;
    if tf - last <= 1e-6 / rate {
        steps + 1
    } else {
        steps + 2
    }
}

/// The instants t0 + k/rate up to tf, and tf itself (the last regular instant is taken as
/// tf when it falls within a millionth of a period of it).
///
/// # Errors
/// The number of instants if it would exceed [`MAX_SAMPLES`] (jobs are refused before
/// this, by `build`).
pub fn instants(t0: f64, tf: f64, rate: f64) -> Result<Vec<f64>, usize> {
    let count = sample_count(t0, tf, rate);
    if count > MAX_SAMPLES {
        return Err(count);
    }
    let mut times: Vec<f64> = (0..count)
        .map(|k| {
            let k = k as f64;
            t0 + k / rate
        })
        .collect();
    if let Some(last) = times.last_mut() {
        *last = tf;
    }
    Ok(times)
}

/// Samples every profile at `times`; `tick` is called once per instant (for progress).
#[must_use]
pub fn sample(profiles: &[Box<dyn Profile>], times: &[f64], mut tick: impl FnMut()) -> Samples {
    let states = times
        .iter()
        .map(|&t| {
            tick();
            profiles.iter().map(|p| p.state(t)).collect()
        })
        .collect();
    Samples {
        times: times.to_vec(),
        states,
    }
}

/// The trajectory as CSV: `time`, then `<joint>_q`, `<joint>_qdot`, `<joint>_qddot` for each
/// joint (s, rad, rad/s, rad/s²). Numbers are written in full (shortest round-trip form).
#[must_use]
pub fn trajectory_csv(names: &[String], samples: &Samples) -> String {
    let mut out = String::from("time");
    for name in names {
        let _ = write!(out, ",{name}_q,{name}_qdot,{name}_qddot");
    }
    out.push('\n');
    for (t, states) in samples.times.iter().zip(&samples.states) {
        let _ = write!(out, "{t}");
        for s in states {
            let _ = write!(out, ",{},{},{}", s.position, s.velocity, s.acceleration);
        }
        out.push('\n');
    }
    out
}

/// A ROS 2 `builtin_interfaces/Duration`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Duration {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds, 0 to 999 999 999.
    pub nanosec: u32,
}

impl Duration {
    /// The duration nearest `seconds` (≥ 0), to the nanosecond.
    #[must_use]
    pub fn from_seconds(seconds: f64) -> Self {
        let total = (seconds.max(0.0) * 1e9)
            .round()
            .min(f64::from(i32::MAX) * 1e9) as u64;
        let sec = (total / 1_000_000_000) as i32;
        let nanosec = (total % 1_000_000_000) as u32;
        Self { sec, nanosec }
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
pub struct JointTrajectoryPoint {
    /// Joint angles, rad.
    pub positions: Vec<f64>,
    /// Joint rates, rad/s.
    pub velocities: Vec<f64>,
    /// Joint accelerations, rad/s².
    pub accelerations: Vec<f64>,
    /// Empty: no efforts are planned.
    pub effort: Vec<f64>,
    /// Time from the trajectory's start.
    pub time_from_start: Duration,
}

/// A `trajectory_msgs/JointTrajectory`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointTrajectory {
    /// The header.
    pub header: Header,
    /// The joints, in the order of every point's vectors.
    pub joint_names: Vec<String>,
    /// The points.
    pub points: Vec<JointTrajectoryPoint>,
}

/// The trajectory as a ROS `JointTrajectory`, `time_from_start` measured from the first
/// instant.
#[must_use]
pub fn joint_trajectory(names: &[String], samples: &Samples) -> JointTrajectory {
    let t0 = samples.times.first().copied().unwrap_or(0.0);
    JointTrajectory {
        header: Header {
            stamp: Duration { sec: 0, nanosec: 0 },
            frame_id: String::new(),
        },
        joint_names: names.to_vec(),
        points: samples
            .times
            .iter()
            .zip(&samples.states)
            .map(|(&t, states)| JointTrajectoryPoint {
                positions: states.iter().map(|s| s.position).collect(),
                velocities: states.iter().map(|s| s.velocity).collect(),
                accelerations: states.iter().map(|s| s.acceleration).collect(),
                effort: Vec::new(),
                time_from_start: Duration::from_seconds(t - t0),
            })
            .collect(),
    }
}

/// The knot table as CSV: `index`, `time`, the tip position `x`, `y`, `z` (m), its
/// orientation as a unit quaternion `qw`, `qx`, `qy`, `qz`, the joints (rad) and, for via
/// points, what the planner did there (`note`).
#[must_use]
pub fn knots_csv(names: &[String], knots: &[KnotRow]) -> String {
    let notes = knots.iter().any(|k| k.note.is_some());
    let mut out = String::from("index,time,x,y,z,qw,qx,qy,qz");
    for name in names {
        let _ = write!(out, ",{name}");
    }
    if notes {
        out.push_str(",note");
    }
    out.push('\n');
    for (i, k) in knots.iter().enumerate() {
        let q = k.rotation.quaternion();
        let _ = write!(
            out,
            "{i},{},{},{},{},{},{},{},{}",
            k.time, k.position.x, k.position.y, k.position.z, q.w, q.i, q.j, q.k
        );
        for v in &k.joints {
            let _ = write!(out, ",{v}");
        }
        if notes {
            let _ = write!(out, ",{}", k.note.as_deref().unwrap_or(""));
        }
        out.push('\n');
    }
    out
}

/// Writes `files` (name, contents) into `dir`, all or none: each is written to a temporary
/// file first; only when every one is written are they renamed into place. A directory that
/// does not exist is made whole beside its final place and renamed into it.
///
/// # Errors
/// The path and the I/O error; temporary files are removed.
pub fn write_all(dir: &Path, files: &[(&str, &[u8])]) -> Result<(), (PathBuf, io::Error)> {
    let pid = std::process::id();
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
        let temporary: Vec<PathBuf> = files
            .iter()
            .map(|(name, _)| dir.join(format!(".{name}.{pid}.tmp")))
            .collect();
        let written = files
            .iter()
            .zip(&temporary)
            .try_for_each(|((_, bytes), path)| {
                fs::write(path, bytes).map_err(|e| (path.clone(), e))
            });
        if let Err(e) = written {
            remove_quietly(&temporary);
            return Err(e);
        }
        for ((name, _), path) in files.iter().zip(&temporary) {
            let target = dir.join(name);
            if let Err(e) = fs::rename(path, &target) {
                remove_quietly(&temporary);
                return Err((target, e));
            }
        }
        Ok(())
    } else {
        let parent = match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        fs::create_dir_all(&parent).map_err(|e| (parent.clone(), e))?;
        let stem = dir
            .file_name()
            .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
        let staging = parent.join(format!(".{stem}.{pid}.tmp"));
        let result = (|| {
            fs::create_dir(&staging).map_err(|e| (staging.clone(), e))?;
            for (name, bytes) in files {
                let path = staging.join(name);
                fs::write(&path, bytes).map_err(|e| (path, e))?;
            }
            fs::rename(&staging, dir).map_err(|e| (dir.to_path_buf(), e))
        })();
        if result.is_err() {
            let _ = fs::remove_dir_all(&staging);
        }
        result
    }
}

fn remove_quietly(paths: &[PathBuf]) {
    for p in paths {
        let _ = fs::remove_file(p);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn instants_end_on_the_end() {
        assert_eq!(
            instants(0.0, 1.0, 4.0).unwrap(),
            vec![0.0, 0.25, 0.5, 0.75, 1.0]
        );
        assert_eq!(
            instants(0.0, 0.9, 4.0).unwrap(),
            vec![0.0, 0.25, 0.5, 0.75, 0.9]
        );
        // 0.01 + 99 × 0.01 rounds just off 1.0: the last instant is the end itself.
        let t = instants(0.01, 1.0, 100.0).unwrap();
        assert_eq!(t.len(), 100);
        assert_eq!(t[99], 1.0);
        assert!(instants(0.0, 1e9, 1e3).is_err());
    }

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

    #[test]
    fn all_or_nothing_into_a_new_directory() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("a/b");
        write_all(&dir, &[("x.csv", b"1"), ("y.csv", b"2")]).unwrap();
        assert_eq!(fs::read(dir.join("y.csv")).unwrap(), b"2");
        // Into the existing directory again: replaced, no temporary left.
        write_all(&dir, &[("x.csv", b"3")]).unwrap();
        assert_eq!(fs::read(dir.join("x.csv")).unwrap(), b"3");
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 2);
        // A file where the directory should be: refused, nothing written.
        let file = root.path().join("f");
        fs::write(&file, b"").unwrap();
        assert!(write_all(&file, &[("x.csv", b"1")]).is_err());
    }
}
