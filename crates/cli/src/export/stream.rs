//! The trajectory streamed to CSV and JSON, every sample checked first; the knot table.

use std::io::{self, Write};
use std::ops::Range;

use knotpath::profiles::{Profile, State};
use rayon::prelude::*;

use super::text::{Numbers, plain_from_json, push_integer};
use super::{
    DEVIATION_SLACK, Duration, Header, JointRange, LIMIT_SLACK, RATE_SLACK, SampleSummary,
    StreamError, TRAJECTORY_CSV, TRAJECTORY_JSON, Trajectory,
};
use crate::plan::KnotRow;

/// Samples per block: the trajectory is sampled, checked and printed a block at a time,
/// the blocks shared out over the threads.
pub const BLOCK: usize = 64;

/// Blocks printed at once per thread before they are written (in order).
pub const BLOCKS_PER_THREAD: usize = 2;

/// Samples the trajectory at its instants, checks each sample and writes it as a CSV row
/// and a JSON point; refuses a sample that is not finite, outside the joint limits (by more
/// than [`LIMIT_SLACK`]), beyond a velocity or acceleration limit, or (with a path check)
/// off the path by more than the tolerances. `tick` is called once per sample (for
/// progress).
///
/// The samples are taken in blocks of [`BLOCK`], sampled, checked and printed in parallel
/// (rayon's pool), [`BLOCKS_PER_THREAD`] blocks per thread at a time, and written in order:
/// nothing is held but those blocks' text, however long the trajectory. The first sample
/// refused is the one a sample-by-sample pass refuses, and the writers get nothing from it
/// on; the text is the same on any number of threads.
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
    csv.write_all(&csv_header(trajectory)).map_err(to_csv)?;
    json.write_all(&json_header(trajectory)?).map_err(to_json)?;
    let grid = &trajectory.grid;
    let count = grid.count();
    let blocks = count.div_ceil(BLOCK);
    let window = BLOCKS_PER_THREAD * rayon::current_num_threads().max(1);
    let mut ranges = vec![JointRange::EMPTY; trajectory.profiles.len()];
    for first in (0..blocks).step_by(window) {
        let printed: Vec<Result<Block, StreamError>> = (first..blocks.min(first + window))
            .into_par_iter()
            .map(|b| Block::print(trajectory, b * BLOCK..count.min((b + 1) * BLOCK)))
            .collect();
        for block in printed {
            let block = block?;
            csv.write_all(&block.csv).map_err(to_csv)?;
            json.write_all(&block.json).map_err(to_json)?;
            for (range, of_block) in ranges.iter_mut().zip(&block.ranges) {
                range.include(of_block);
            }
            (0..block.samples).for_each(|_| tick());
        }
    }
    json.write_all(b"\n  ]\n}\n").map_err(to_json)?;
    Ok(SampleSummary {
        samples: count,
        span: (grid.start(), grid.end()),
        joints: ranges,
    })
}

impl JointRange {
    /// The range of no sample.
    const EMPTY: Self = Self {
        lowest: f64::INFINITY,
        highest: f64::NEG_INFINITY,
        max_velocity: 0.0,
        max_acceleration: 0.0,
    };

    /// Widened to hold `other`'s samples too.
    #[inline]
    fn include(&mut self, other: &Self) {
        self.lowest = self.lowest.min(other.lowest);
        self.highest = self.highest.max(other.highest);
        self.max_velocity = self.max_velocity.max(other.max_velocity);
        self.max_acceleration = self.max_acceleration.max(other.max_acceleration);
    }

    /// Widened to hold `state`.
    #[inline]
    fn sample(&mut self, state: &State) {
        self.include(&Self {
            lowest: state.position,
            highest: state.position,
            max_velocity: state.velocity.abs(),
            max_acceleration: state.acceleration.abs(),
        });
    }
}

/// The CSV's header row.
fn csv_header(trajectory: &Trajectory<'_>) -> Vec<u8> {
    let mut text = b"time".to_vec();
    for name in trajectory.names {
        for column in ["_q", "_qdot", "_qddot"] {
            text.push(b',');
            text.extend_from_slice(name.as_bytes());
            text.extend_from_slice(column.as_bytes());
        }
    }
    text.push(b'\n');
    text
}

/// The JSON up to its first point.
fn json_header(trajectory: &Trajectory<'_>) -> Result<Vec<u8>, StreamError> {
    let header = Header {
        stamp: Duration { sec: 0, nanosec: 0 },
        frame_id: String::new(),
    };
    let mut text = b"{\n  \"header\": ".to_vec();
    serde_json::to_writer(&mut text, &header).map_err(|e| to_json(e.into()))?;
    text.extend_from_slice(b",\n  \"joint_names\": ");
    serde_json::to_writer(&mut text, trajectory.names).map_err(|e| to_json(e.into()))?;
    text.extend_from_slice(b",\n  \"points\": [");
    Ok(text)
}

/// A block of samples, checked and printed.
struct Block {
    samples: usize,
    csv: Vec<u8>,
    json: Vec<u8>,
    ranges: Vec<JointRange>,
}

impl Block {
    /// Samples `indices` of the grid: each sample checked, then printed.
    fn print(trajectory: &Trajectory<'_>, indices: Range<usize>) -> Result<Self, StreamError> {
        let joints = trajectory.profiles.len();
        // A row of 17 characters a number; a point of 18 and its keys.
        let mut block = Self {
            samples: indices.len(),
            csv: Vec::with_capacity(indices.len() * (18 * 3 * joints + 20)),
            json: Vec::with_capacity(indices.len() * (19 * 3 * joints + 120)),
            ranges: vec![JointRange::EMPTY; joints],
        };
        let (mut states, mut positions) = (vec![State::default(); joints], vec![0.0; joints]);
        let mut spans = vec![(0, 0); 3 * joints];
        let mut numbers = Numbers::default();
        let grid = &trajectory.grid;
        for k in indices {
            let t = grid.instant(k);
            for (j, ((profile, state), range)) in trajectory
                .profiles
                .iter()
                .zip(&mut states)
                .zip(&mut block.ranges)
                .enumerate()
            {
                *state = profile.state(t);
                check(trajectory, j, t, state)?;
                positions[j] = state.position;
                range.sample(state);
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
            let from_start = Duration::from_seconds(t - grid.start());
            print_point(
                &mut numbers,
                k == 0,
                from_start,
                &states,
                &mut spans,
                &mut block.json,
            );
            print_row(
                &mut numbers,
                t,
                &states,
                &spans,
                &block.json,
                &mut block.csv,
            );
        }
        Ok(block)
    }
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

/// A sample's JSON point (after a comma but for the `first`), each number printed once;
/// `spans` gets where each is in `json`: joint j's position, velocity and acceleration at
/// 3j, 3j + 1 and 3j + 2.
#[inline]
fn print_point(
    numbers: &mut Numbers,
    first: bool,
    from_start: Duration,
    states: &[State],
    spans: &mut [(usize, usize)],
    json: &mut Vec<u8>,
) {
    if !first {
        json.push(b',');
    }
    // Literal keys, one number printer per quantity: a copy of known length each.
    json.extend_from_slice(b"\n    {\"positions\":[");
    print_numbers(numbers, states, 0, |s| s.position, spans, json);
    json.extend_from_slice(b"],\"velocities\":[");
    print_numbers(numbers, states, 1, |s| s.velocity, spans, json);
    json.extend_from_slice(b"],\"accelerations\":[");
    print_numbers(numbers, states, 2, |s| s.acceleration, spans, json);
    json.extend_from_slice(b"],\"effort\":[],\"time_from_start\":{\"sec\":");
    push_integer(from_start.sec, json);
    json.extend_from_slice(b",\"nanosec\":");
    push_integer(from_start.nanosec, json);
    json.extend_from_slice(b"}}");
}

/// One quantity of every joint, comma-separated, into `json`; `spans[3j + quantity]` gets
/// where joint j's is.
#[inline]
fn print_numbers(
    numbers: &mut Numbers,
    states: &[State],
    quantity: usize,
    value: impl Fn(&State) -> f64,
    spans: &mut [(usize, usize)],
    json: &mut Vec<u8>,
) {
    for (j, s) in states.iter().enumerate() {
        if j > 0 {
            json.push(b',');
        }
        let from = json.len();
        numbers.json(value(s), json);
        spans[3 * j + quantity] = (from, json.len());
    }
}

/// A sample's CSV row, its numbers' digits taken from the JSON point just printed.
#[inline]
fn print_row(
    numbers: &mut Numbers,
    t: f64,
    states: &[State],
    spans: &[(usize, usize)],
    json: &[u8],
    csv: &mut Vec<u8>,
) {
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
            // 1,000 samples: eight blocks, printed on several threads.
            grid: SampleGrid::new(0.0, 1.0, 999.0).unwrap(),
        };
        let (mut csv, mut json) = (Vec::new(), Vec::new());
        let mut ticks = 0;
        let summary = stream_trajectory(&trajectory, &mut csv, &mut json, || ticks += 1).unwrap();
        assert_eq!((summary.samples, ticks), (1000, 1000));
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

    /// The sample refused is the first past a limit, in whichever block it falls, and
    /// nothing from it on is written.
    #[test]
    fn the_first_bad_sample_is_refused() {
        use knotpath::profiles::Polynomial;

        let joints: Vec<Box<dyn Profile + Send + Sync>> = vec![Box::new(
            Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).unwrap(),
        )];
        let profiles = knotpath::profiles::Trajectory::new(joints).unwrap();
        let names = ["a".to_owned()];
        // The cubic's velocity 6t(1 − t) passes 1.4 first at t = (1 − √(1 − 4·1.4/6))/2.
        let grid = SampleGrid::new(0.0, 1.0, 2000.0).unwrap();
        let first = grid
            .instants()
            .position(|t| profiles[0].state(t).velocity > 1.4)
            .unwrap();
        assert!(first > 2 * BLOCK, "{first}");
        let trajectory = Trajectory {
            names: &names,
            profiles: &profiles,
            limits: &[],
            velocity_limits: &[1.4],
            acceleration_limits: &[],
            path_check: None,
            grid,
        };
        let (mut csv, mut json) = (Vec::new(), Vec::new());
        match stream_trajectory(&trajectory, &mut csv, &mut json, || {}) {
            Err(StreamError::RateLimit { joint: 0, time, .. }) => {
                assert_eq!(time, grid.instant(first));
            }
            other => panic!("{other:?}"),
        }
        let rows = String::from_utf8(csv).unwrap().lines().count() - 1;
        assert!(
            rows <= first,
            "{rows} rows written, the first refused is {first}"
        );
    }
}
