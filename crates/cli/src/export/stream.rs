//! The trajectory streamed to CSV and JSON, every sample checked first; the knot table.

use std::io::{self, Write};

use knotpath::profiles::{Profile, State};

use super::text::{Numbers, plain_from_json, push_integer};
use super::{
    DEVIATION_SLACK, Duration, Header, JointRange, LIMIT_SLACK, RATE_SLACK, SampleSummary,
    StreamError, TRAJECTORY_CSV, TRAJECTORY_JSON, Trajectory,
};
use crate::plan::KnotRow;

/// The text of each file is gathered into a buffer and handed to its writer in pieces of
/// about this size (bytes).
pub const CHUNK: usize = 64 * 1024;

/// Samples the trajectory at its instants, checks each sample and writes it as a CSV row
/// and a JSON point; refuses a sample that is not finite, outside the joint limits (by more
/// than [`LIMIT_SLACK`]), beyond a velocity or acceleration limit, or (with a path check)
/// off the path by more than the tolerances. `tick` is called once per sample (for
/// progress). Nothing is held but one sample and, per file, the text not yet written (up to
/// [`CHUNK`] bytes and a row): the writers get the text in pieces of that size, and after a
/// refusal get nothing more.
///
/// The CSV: `time`, then `<joint>_q`, `<joint>_qdot`, `<joint>_qddot` for each joint (s, rad,
/// rad/s, rad/s²). The JSON: a ROS `JointTrajectory` ([`JointTrajectoryPoint`] for each
/// sample, its `time_from_start` from the first instant). Numbers in their shortest
/// round-trip form, laid out in the CSV as Rust's `{}` prints them (`1`, `0.0000001`) and
/// in the JSON as serde_json does (`1.0`, `1e-7`).
///
/// [`JointTrajectoryPoint`]: super::JointTrajectoryPoint
///
/// # Errors
/// [`StreamError`].
pub fn stream_trajectory(
    trajectory: &Trajectory<'_>,
    csv: &mut impl Write,
    json: &mut impl Write,
    mut tick: impl FnMut(),
) -> Result<SampleSummary, StreamError> {
    let mut out = Out::new(csv, json);
    out.header(trajectory)?;
    let joints = trajectory.profiles.len();
    let grid = &trajectory.grid;
    let mut ranges = vec![
        JointRange {
            lowest: f64::INFINITY,
            highest: f64::NEG_INFINITY,
            max_velocity: 0.0,
            max_acceleration: 0.0,
        };
        joints
    ];
    let (mut states, mut positions) = (vec![State::default(); joints], vec![0.0; joints]);
    for (k, t) in grid.instants().enumerate() {
        for (j, ((profile, state), range)) in trajectory
            .profiles
            .iter()
            .zip(&mut states)
            .zip(&mut ranges)
            .enumerate()
        {
            *state = profile.state(t);
            check(trajectory, j, t, state)?;
            positions[j] = state.position;
            range.lowest = range.lowest.min(state.position);
            range.highest = range.highest.max(state.position);
            range.max_velocity = range.max_velocity.max(state.velocity.abs());
            range.max_acceleration = range.max_acceleration.max(state.acceleration.abs());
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
        out.sample(k == 0, t, Duration::from_seconds(t - grid.start()), &states)?;
        tick();
    }
    out.finish()?;
    Ok(SampleSummary {
        samples: grid.count(),
        span: (grid.start(), grid.end()),
        joints: ranges,
    })
}

/// Joint `j`'s state at `t` against its limits.
#[inline]
fn check(trajectory: &Trajectory<'_>, j: usize, t: f64, state: &State) -> Result<(), StreamError> {
    let State {
        position,
        velocity,
        acceleration,
        ..
    } = *state;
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
    Ok(())
}

/// The two files' writers and the text gathered for each.
struct Out<'w, C, J> {
    csv: &'w mut C,
    json: &'w mut J,
    csv_text: Vec<u8>,
    json_text: Vec<u8>,
    /// Where each number of the point being written is in `json_text`: joint j's position,
    /// velocity, acceleration at 3j, 3j + 1, 3j + 2.
    spans: Vec<(usize, usize)>,
    numbers: Numbers,
}

impl<'w, C: Write, J: Write> Out<'w, C, J> {
    fn new(csv: &'w mut C, json: &'w mut J) -> Self {
        Self {
            csv,
            json,
            csv_text: Vec::with_capacity(2 * CHUNK),
            json_text: Vec::with_capacity(2 * CHUNK),
            spans: Vec::new(),
            numbers: Numbers::default(),
        }
    }

    /// The CSV's header row; the JSON up to its first point.
    fn header(&mut self, trajectory: &Trajectory<'_>) -> Result<(), StreamError> {
        self.csv_text.extend_from_slice(b"time");
        for name in trajectory.names {
            for column in ["_q", "_qdot", "_qddot"] {
                self.csv_text.push(b',');
                self.csv_text.extend_from_slice(name.as_bytes());
                self.csv_text.extend_from_slice(column.as_bytes());
            }
        }
        self.csv_text.push(b'\n');
        let header = Header {
            stamp: Duration { sec: 0, nanosec: 0 },
            frame_id: String::new(),
        };
        let json = &mut self.json_text;
        json.extend_from_slice(b"{\n  \"header\": ");
        serde_json::to_writer(&mut *json, &header).map_err(|e| to_json(e.into()))?;
        json.extend_from_slice(b",\n  \"joint_names\": ");
        serde_json::to_writer(&mut *json, trajectory.names).map_err(|e| to_json(e.into()))?;
        json.extend_from_slice(b",\n  \"points\": [");
        Ok(())
    }

    /// One sample: its JSON point (after a comma but for the `first`), each number printed
    /// once, then its CSV row from the point's numbers.
    #[inline]
    fn sample(
        &mut self,
        first: bool,
        t: f64,
        from_start: Duration,
        states: &[State],
    ) -> Result<(), StreamError> {
        let Self {
            csv_text: csv,
            json_text: json,
            spans,
            numbers,
            ..
        } = self;
        spans.clear();
        spans.resize(3 * states.len(), (0, 0));
        json.extend_from_slice(if first { b"\n    {" } else { b",\n    {" });
        for (quantity, key) in [
            b"\"positions\":[".as_slice(),
            b"],\"velocities\":[",
            b"],\"accelerations\":[",
        ]
        .into_iter()
        .enumerate()
        {
            json.extend_from_slice(key);
            for (j, s) in states.iter().enumerate() {
                if j > 0 {
                    json.push(b',');
                }
                let value = [s.position, s.velocity, s.acceleration][quantity];
                let from = json.len();
                numbers.json(value, json);
                spans[3 * j + quantity] = (from, json.len());
            }
        }
        json.extend_from_slice(b"],\"effort\":[],\"time_from_start\":{\"sec\":");
        push_integer(from_start.sec, json);
        json.extend_from_slice(b",\"nanosec\":");
        push_integer(from_start.nanosec, json);
        json.extend_from_slice(b"}}");
        numbers.plain(t, csv);
        for (j, s) in states.iter().enumerate() {
            for (quantity, value) in [s.position, s.velocity, s.acceleration]
                .into_iter()
                .enumerate()
            {
                let (from, to) = spans[3 * j + quantity];
                csv.push(b',');
                plain_from_json(value, &json[from..to], csv);
            }
        }
        csv.push(b'\n');
        if csv.len() >= CHUNK {
            self.csv.write_all(csv).map_err(to_csv)?;
            csv.clear();
        }
        if json.len() >= CHUNK {
            self.json.write_all(json).map_err(to_json)?;
            json.clear();
        }
        Ok(())
    }

    /// The JSON's end, and everything not yet written.
    fn finish(mut self) -> Result<(), StreamError> {
        self.json_text.extend_from_slice(b"\n  ]\n}\n");
        self.csv.write_all(&self.csv_text).map_err(to_csv)?;
        self.json.write_all(&self.json_text).map_err(to_json)
    }
}

fn to_csv(source: io::Error) -> StreamError {
    StreamError::Io {
        file: TRAJECTORY_CSV,
        source,
    }
}

fn to_json(source: io::Error) -> StreamError {
    StreamError::Io {
        file: TRAJECTORY_JSON,
        source,
    }
}

/// Writes the knot table as CSV: `index`, `time`, the tip position `x`, `y`, `z` (m), its
/// orientation as a unit quaternion `qw`, `qx`, `qy`, `qz`, the joints (rad) under their
/// names and, for via points, what the planner did there (`note`). Numbers as in the
/// trajectory's CSV.
///
/// # Errors
/// The writer's.
pub fn write_knots(out: &mut impl Write, names: &[String], knots: &[KnotRow]) -> io::Result<()> {
    let notes = knots.iter().any(|k| k.note.is_some());
    let mut text = Vec::with_capacity(256 * (knots.len() + 1));
    text.extend_from_slice(b"index,time,x,y,z,qw,qx,qy,qz");
    for name in names {
        text.push(b',');
        text.extend_from_slice(name.as_bytes());
    }
    if notes {
        text.extend_from_slice(b",note");
    }
    text.push(b'\n');
    let mut numbers = Numbers::default();
    for (i, k) in knots.iter().enumerate() {
        push_integer(i, &mut text);
        let q = k.rotation.quaternion();
        let pose = [
            k.time,
            k.position.x,
            k.position.y,
            k.position.z,
            q.w,
            q.i,
            q.j,
            q.k,
        ];
        for &v in pose.iter().chain(&k.joints) {
            text.push(b',');
            push_number(&mut numbers, v, &mut text);
        }
        if notes {
            text.push(b',');
            text.extend_from_slice(k.note.as_deref().unwrap_or("").as_bytes());
        }
        text.push(b'\n');
    }
    out.write_all(&text)
}

/// `v` as Rust's `{}` prints it, `NaN` and `inf` included (a knot table is not checked).
fn push_number(numbers: &mut Numbers, v: f64, out: &mut Vec<u8>) {
    if v.is_finite() {
        numbers.plain(v, out);
    } else {
        out.extend_from_slice(format!("{v}").as_bytes());
    }
}

#[cfg(test)]
mod tests {
    use knotpath::profiles::SampleGrid;

    use super::*;
    use crate::plan::PathCheck;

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

    /// The text is what `{}` (the CSV) and serde_json (the JSON) print for each sample, byte
    /// for byte, with numbers of every form (integers, exponents, ties).
    #[test]
    fn the_text_is_that_of_format_and_serde_json() {
        use knotpath::profiles::Polynomial;

        // 1 + 2⁻¹⁷ (a tie), 1e-7-sized and 1e20-sized numbers among the samples.
        let joints: Vec<Box<dyn Profile + Send + Sync>> = vec![
            Box::new(Polynomial::rest_to_rest_cubic(0.0, 1.0, 1.0 + 2f64.powi(-17), 2.0).unwrap()),
            Box::new(Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 3e-7).unwrap()),
            Box::new(Polynomial::rest_to_rest_quintic(0.0, 1.0, 0.0, 1e20).unwrap()),
        ];
        let profiles = knotpath::profiles::Trajectory::new(joints).unwrap();
        let names = ["a".to_owned(), "b".to_owned(), "c".to_owned()];
        let trajectory = Trajectory {
            names: &names,
            profiles: &profiles,
            limits: &[],
            velocity_limits: &[],
            acceleration_limits: &[],
            path_check: None,
            grid: SampleGrid::new(0.0, 1.0, 7.0).unwrap(),
        };
        let (mut csv, mut json) = (Vec::new(), Vec::new());
        let summary = stream_trajectory(&trajectory, &mut csv, &mut json, || {}).unwrap();
        assert_eq!(summary.samples, 8);
        let mut expected_csv =
            "time,a_q,a_qdot,a_qddot,b_q,b_qdot,b_qddot,c_q,c_qdot,c_qddot\n".to_owned();
        let mut expected_json = "{\n  \"header\": {\"stamp\":{\"sec\":0,\"nanosec\":0},\"frame_id\":\"\"},\n  \"joint_names\": [\"a\",\"b\",\"c\"],\n  \"points\": [".to_owned();
        for (k, t) in trajectory.grid.instants().enumerate() {
            let states: Vec<State> = profiles.iter().map(|p| p.state(t)).collect();
            expected_csv.push_str(&format!("{t}"));
            for s in &states {
                expected_csv.push_str(&format!(
                    ",{},{},{}",
                    s.position, s.velocity, s.acceleration
                ));
            }
            expected_csv.push('\n');
            let pick = |f: fn(&State) -> f64| states.iter().map(f).collect::<Vec<_>>();
            let (q, qd, qdd) = (
                pick(|s| s.position),
                pick(|s| s.velocity),
                pick(|s| s.acceleration),
            );
            let point = super::super::JointTrajectoryPoint {
                positions: &q,
                velocities: &qd,
                accelerations: &qdd,
                effort: &[],
                time_from_start: Duration::from_seconds(t),
            };
            expected_json.push_str(if k == 0 { "\n    " } else { ",\n    " });
            expected_json.push_str(&serde_json::to_string(&point).unwrap());
        }
        expected_json.push_str("\n  ]\n}\n");
        assert_eq!(String::from_utf8(csv).unwrap(), expected_csv);
        assert_eq!(String::from_utf8(json).unwrap(), expected_json);
        assert!(
            expected_csv.contains("1.0000076293945313")
                && expected_json.contains("1.0000076293945312")
        );
        assert!(expected_json.contains("e+20") && expected_json.contains("e-7"));
        assert!(
            expected_csv.contains(",100000000000000000000,")
                && expected_csv.contains(",0.0000003,")
        );
    }
}
