//! `knotpath plan` with several jobs: each planned and written on its own, in parallel
//! (rayon's pool: one thread per core unless `RAYON_NUM_THREADS` says otherwise), its
//! outcome printed in the order the jobs were given.
//!
//! Each job goes to `<out>/<job name>` (`out` by default [`DEFAULT_OUT_ROOT`]), all or none
//! of its files, exactly as `knotpath plan` writes it alone. Jobs that would share a
//! directory are refused before anything is planned. A job's failure is its own: the others
//! are planned and written all the same, and the exit code is the highest of the jobs'.
//! No progress is drawn.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::mpsc;

use rayon::prelude::*;

use crate::command::{DEFAULT_OUT_ROOT, load, plan_into, print};
use crate::error::CliError;
use crate::request::Request;

/// Plans the job files `paths` into `<out>/<job name>` each, in parallel; prints each job's
/// report to `stdout`, or its error to `stderr`, in the order of `paths`, each as soon as it
/// and those before it are done. Returns the highest of the jobs' exit codes, or 2 (and
/// plans nothing) when two jobs would write into the same directory.
pub(crate) fn plan_jobs(
    paths: &[PathBuf],
    out: Option<&Path>,
    stdout: &mut dyn Write,
    stderr: &mut dyn Write,
) -> u8 {
    let root = out.unwrap_or(Path::new(DEFAULT_OUT_ROOT));
    let jobs: Vec<Result<(Request, PathBuf), CliError>> = paths
        .par_iter()
        .map(|path| {
            let request = load(path)?;
            let dir = root.join(&request.name);
            Ok((request, dir))
        })
        .collect();
    if let Err(e) = distinct(paths, &jobs) {
        return print(Err(e), stdout, stderr);
    }
    // Made here, not by each job's staging: a failed job then never removes it from under
    // the others. Removed again (what of it was made) if it is left empty.
    let made: Vec<&Path> = root
        .ancestors()
        .take_while(|dir| !dir.as_os_str().is_empty() && !dir.exists())
        .collect();
    let _ = std::fs::create_dir_all(root);
    let (done, outcomes) = mpsc::channel();
    let worst = std::thread::scope(|scope| {
        scope.spawn(move || {
            jobs.into_par_iter().zip(paths).enumerate().for_each_with(
                done,
                |done, (i, (job, path))| {
                    let outcome =
                        job.and_then(|(request, dir)| plan_into(request, path, &dir, false));
                    // The receiver outlives every job.
                    let _ = done.send((i, outcome));
                },
            );
        });
        in_order(outcomes, stdout, stderr)
    });
    for dir in made {
        let _ = std::fs::remove_dir(dir);
    }
    worst
}

/// Prints the outcomes in the order of their indices as they come; returns the highest
/// exit code.
fn in_order(
    outcomes: mpsc::Receiver<(usize, Result<String, CliError>)>,
    stdout: &mut dyn Write,
    stderr: &mut dyn Write,
) -> u8 {
    let (mut waiting, mut next, mut worst) = (BTreeMap::new(), 0, 0);
    for (i, outcome) in outcomes {
        waiting.insert(i, outcome);
        while let Some(outcome) = waiting.remove(&next) {
            worst = worst.max(print(outcome, stdout, stderr));
            next += 1;
        }
    }
    worst
}

/// Refuses two jobs with one output directory, naming the first two.
fn distinct(
    paths: &[PathBuf],
    jobs: &[Result<(Request, PathBuf), CliError>],
) -> Result<(), CliError> {
    let mut seen: BTreeMap<&Path, &Path> = BTreeMap::new();
    for (path, job) in paths.iter().zip(jobs) {
        let Ok((_, dir)) = job else { continue };
        if let Some(first) = seen.insert(dir, path) {
            return Err(CliError::SameOutput {
                first: first.to_path_buf(),
                second: path.clone(),
                dir: dir.clone(),
            });
        }
    }
    Ok(())
}
