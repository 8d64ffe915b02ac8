//! Speed of the export: the thesis job's trajectory sampled at 10⁶ instants, every sample
//! checked (limits, rates, the path by forward kinematics) and streamed as CSV and JSON,
//! in bytes (of both files) per second: into sinks that count the bytes (`export/sink`),
//! and into real files in a temporary directory (`export/files`), by the wall clock; and
//! into the sinks by the CPU time of all the process's threads (`export-cpu/sink`), which
//! other work on a shared machine does not inflate. The export runs on rayon's pool:
//! `RAYON_NUM_THREADS=1` measures it on one thread.

#![allow(clippy::unwrap_used)] // helpers of a bench

use std::hint::black_box;
use std::io::{self, BufWriter, Write};

use criterion::measurement::{Measurement, ValueFormatter};
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main};
use knotpath::profiles::SampleGrid;
use knotpath_cli::build::build;
use knotpath_cli::examples::find;
use knotpath_cli::export::{Trajectory, stream_trajectory};
use knotpath_cli::parse_job;
use knotpath_cli::plan::{JobPlan, plan};

/// The samples streamed.
const SAMPLES: usize = 1_000_000;

/// A writer that counts the bytes it is given and keeps none.
#[derive(Default)]
struct Counter(u64);

impl Write for Counter {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.0 += buf.len() as u64;
        Ok(buf.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

/// The thesis job planned, its names and limits.
struct Planned {
    planned: JobPlan,
    names: Vec<String>,
    limits: Vec<knotpath::kinematics::JointLimits>,
    velocity: Vec<f64>,
    acceleration: Vec<f64>,
}

impl Planned {
    fn thesis() -> Self {
        let job = parse_job(find("thesis-cycloid").unwrap().text).unwrap();
        let request = build(&job, "thesis-cycloid").unwrap();
        let names = request.joint_names.clone();
        let limits = request.arm.limits();
        let (velocity, acceleration) = (
            request.arm.velocity_limits(),
            request.arm.acceleration_limits(),
        );
        let planned = plan(request).unwrap();
        Self {
            planned,
            names,
            limits,
            velocity,
            acceleration,
        }
    }

    /// The trajectory over its interval at the rate that gives [`SAMPLES`] instants.
    fn trajectory(&self) -> Trajectory<'_> {
        let (t0, tf) = self.planned.interval();
        let grid = SampleGrid::new(t0, tf, (SAMPLES - 1) as f64 / (tf - t0)).unwrap();
        assert_eq!(grid.count(), SAMPLES);
        Trajectory {
            names: &self.names,
            profiles: &self.planned.profiles,
            limits: &self.limits,
            velocity_limits: &self.velocity,
            acceleration_limits: &self.acceleration,
            path_check: self.planned.path_check.as_ref(),
            grid,
        }
    }
}

/// The CPU time of the process's threads (the bench's and rayon's, which live as long as
/// the process), from `/proc/self/task/*/schedstat` (Linux), ns.
struct CpuTime;

impl CpuTime {
    fn now() -> u64 {
        let Ok(tasks) = std::fs::read_dir("/proc/self/task") else {
            return 0;
        };
        tasks
            .flatten()
            .filter_map(|task| std::fs::read_to_string(task.path().join("schedstat")).ok())
            .filter_map(|s| s.split_whitespace().next()?.parse::<u64>().ok())
            .sum()
    }
}

impl Measurement for CpuTime {
    type Intermediate = u64;
    type Value = u64;

    fn start(&self) -> u64 {
        Self::now()
    }
    fn end(&self, start: u64) -> u64 {
        Self::now().saturating_sub(start)
    }
    fn add(&self, a: &u64, b: &u64) -> u64 {
        a + b
    }
    fn zero(&self) -> u64 {
        0
    }
    fn to_f64(&self, value: &u64) -> f64 {
        *value as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        &CpuFormatter
    }
}

/// Nanoseconds of CPU time as seconds, bytes per CPU second as MB/s.
struct CpuFormatter;

impl ValueFormatter for CpuFormatter {
    fn scale_values(&self, _typical: f64, values: &mut [f64]) -> &'static str {
        values.iter_mut().for_each(|v| *v *= 1e-9);
        "s (CPU)"
    }
    fn scale_throughputs(
        &self,
        _typical: f64,
        throughput: &Throughput,
        values: &mut [f64],
    ) -> &'static str {
        let bytes = match *throughput {
            Throughput::Bytes(n) | Throughput::BytesDecimal(n) => n as f64,
            _ => return "?",
        };
        values
            .iter_mut()
            .for_each(|v| *v = bytes / (*v * 1e-9) / 1e6);
        "MB/s (CPU)"
    }
    fn scale_for_machines(&self, _values: &mut [f64]) -> &'static str {
        "ns"
    }
}

/// `export/sink` (or `export-cpu/sink`): the trajectory into byte-counting sinks.
fn sink<M: Measurement>(group: &mut BenchmarkGroup<'_, M>, trajectory: &Trajectory<'_>) {
    group.bench_function("sink", |b| {
        b.iter(|| {
            let (mut csv, mut json) = (Counter::default(), Counter::default());
            stream_trajectory(black_box(trajectory), &mut csv, &mut json, || {}).unwrap();
            black_box((csv.0, json.0))
        });
    });
}

fn benches(c: &mut Criterion) {
    let planned = Planned::thesis();
    let trajectory = planned.trajectory();
    let (mut csv, mut json) = (Counter::default(), Counter::default());
    stream_trajectory(&trajectory, &mut csv, &mut json, || {}).unwrap();
    let bytes = csv.0 + json.0;
    println!(
        "export: {SAMPLES} samples, {} B of CSV and {} B of JSON",
        csv.0, json.0
    );
    let mut cpu = Criterion::default()
        .with_measurement(CpuTime)
        .configure_from_args();
    let mut group = cpu.benchmark_group("export-cpu");
    group.sample_size(10);
    group.throughput(Throughput::BytesDecimal(bytes));
    sink(&mut group, &trajectory);
    group.finish();
    let mut group = c.benchmark_group("export");
    group.sample_size(10);
    group.throughput(Throughput::BytesDecimal(bytes));
    sink(&mut group, &trajectory);
    let dir = tempfile::tempdir().unwrap();
    group.bench_function("files", |b| {
        b.iter(|| {
            // As the command writes them: a buffered file each, flushed at the end.
            let open =
                |name: &str| BufWriter::new(std::fs::File::create(dir.path().join(name)).unwrap());
            let (mut csv, mut json) = (open("trajectory.csv"), open("trajectory.json"));
            stream_trajectory(black_box(&trajectory), &mut csv, &mut json, || {}).unwrap();
            csv.flush().unwrap();
            json.flush().unwrap();
        });
    });
    group.finish();
}

criterion_group!(export, benches);
criterion_main!(export);
