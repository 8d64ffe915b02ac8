//! The thesis's case time-scaled to its own Table IV motors (behind the PUMA's gears) and
//! tracked: within one step at every step time, no limit hit; and the Cartesian tolerance
//! still met by the time-scaled trajectory, at the same path parameter.

use knotpath::cartesian::thesis::{
    THESIS_CONFIGURATION, THESIS_TOLERANCES, thesis_arm, thesis_settings,
};
use knotpath::cartesian::{CartesianPath, ThesisCycloid};
use knotpath::kinematics::Arm;
use knotpath::pipeline::{LimitSource, Pipeline, motor_rate_limits};
use knotpath::profiles::State;
use knotpath::timing::TimingOptions;
use knotpath::tracking::TrackingSettings;
use knotpath::tracking::table_iv::thesis_motors;

#[test]
fn the_thesis_case_time_scaled_to_its_motors_is_tracked_within_a_step() {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let motors = thesis_motors();
    let settings = TrackingSettings::default();
    let plan = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
        .settings(thesis_settings())
        .motors(&motors, settings)
        .time_scaling(TimingOptions::default())
        .plan()
        .unwrap();
    let timed = plan.timed.as_ref().unwrap();
    let summary = plan.report.timing.as_ref().unwrap();
    eprintln!("{summary}");
    assert!(summary.sources.iter().all(|s| *s == LimitSource::Motors));
    // The limits hold on the trajectory itself, at a rate unrelated to the grid.
    let limits = motor_rate_limits(&motors, &settings).unwrap();
    let trajectory = &timed.trajectory;
    let mut states = vec![State::default(); 6];
    let n = 100_003;
    let (mut v, mut a) = (0.0_f64, 0.0_f64);
    for k in 0..=n {
        let t = trajectory.start_time() + trajectory.duration() * k as f64 / n as f64;
        trajectory.state_into(t, &mut states).unwrap();
        for (q, l) in states.iter().zip(&limits) {
            v = v.max(q.velocity.abs() / l.velocity);
            a = a.max(q.acceleration.abs() / l.acceleration);
        }
    }
    assert!(v <= 1.0 + 1e-6 && a <= 1.0 + 1e-6, "{v} {a}");
    // Tracked within one step at every step time, no limit hit.
    let tracking = plan.tracking.as_ref().unwrap();
    for (j, joint) in tracking.joints.iter().enumerate() {
        let r = &joint.report;
        eprintln!("joint {}: {r}", j + 1);
        assert!(r.limit.is_none(), "joint {}: {r}", j + 1);
        assert!(r.max_error <= r.resolution, "joint {}: {r}", j + 1);
    }
    // The geometry is the splines': the scaled trajectory at t is the splines at τ(t), so
    // the tool's deviation from the path at the same path time is the splines'.
    let mut worst = 0.0_f64;
    for k in 0..=997 {
        let t = trajectory.start_time() + trajectory.duration() * k as f64 / 997.0;
        let tau = timed.scaling.path_time(t);
        let mut q = [0.0; 6];
        trajectory.positions_into(t, &mut q).unwrap();
        let mut on_spline = [0.0; 6];
        plan.splines.positions_into(tau, &mut on_spline).unwrap();
        assert_eq!(q, on_spline);
        let pose = arm.tool_pose(&q);
        let want = path.pose(tau);
        worst = worst.max((pose.translation.vector - want.translation.vector).norm());
    }
    assert!(worst <= THESIS_TOLERANCES.position, "{worst}");
    eprintln!(
        "time-scaled to the Table IV motors: {} s against the thesis's 0.99 s",
        summary.duration
    );
}

/// A tool speed limit: half the tool's peak speed on the thesis case's own timing. The
/// time-scaled tool (the forward kinematics of the exported trajectory, differenced in time)
/// stays within it, and reaches it.
#[test]
fn a_tool_speed_limit_holds_on_the_time_scaled_tool() {
    let (arm, path) = (thesis_arm(), ThesisCycloid::thesis());
    let tool = |q: &[f64; 6]| arm.tool_pose(q).translation.vector;
    let speed_of = |positions: &dyn Fn(f64, &mut [f64; 6]), t0: f64, t1: f64| {
        let n = 20_011;
        let h = (t1 - t0) / n as f64;
        let (mut q0, mut q1) = ([0.0; 6], [0.0; 6]);
        let mut peak = 0.0_f64;
        for k in 0..n {
            positions(t0 + k as f64 * h, &mut q0);
            positions(t0 + (k + 1) as f64 * h, &mut q1);
            peak = peak.max((tool(&q1) - tool(&q0)).norm() / h);
        }
        peak
    };
    let own = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
        .settings(thesis_settings())
        .plan()
        .unwrap();
    let splines = &own.splines;
    let own_peak = speed_of(
        &|t, q| splines.positions_into(t, q).unwrap(),
        splines.start_time(),
        splines.end_time(),
    );
    let limit = 0.5 * own_peak;
    let plan = Pipeline::new(&arm, THESIS_CONFIGURATION, &path, THESIS_TOLERANCES)
        .settings(thesis_settings())
        .time_scaling(TimingOptions::default())
        .tool_speed_limit(limit)
        .plan()
        .unwrap();
    let timed = &plan.timed.as_ref().unwrap().trajectory;
    let peak = speed_of(
        &|t, q| timed.positions_into(t, q).unwrap(),
        timed.start_time(),
        timed.end_time(),
    );
    eprintln!(
        "tool speed: own timing {own_peak:.6e} m/s, limit {limit:.6e}, time-scaled {peak:.6e} m/s in {} s",
        timed.duration()
    );
    assert!(peak <= limit * (1.0 + 1e-4), "{peak} > {limit}");
    assert!(peak >= limit * 0.999, "{peak} well below {limit}");
    let summary = plan.report.timing.as_ref().unwrap();
    assert_eq!(summary.sources, vec![LimitSource::Arm; 6]);
}
