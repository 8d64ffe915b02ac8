//! `knotpath plan` with several jobs: each written as it is alone, reports in the order
//! given, the worst exit code, one directory per job.

mod common;

use std::fs;
use std::path::Path;

use common::{EXAMPLE_363_LINE, knotpath_in, repo_path};
use knotpath_cli::OUTPUT_FILES;

/// The shipped jobs planned together in these tests: a Cartesian path with motors, joint
/// waypoints, obstacle avoidance, a line.
const JOBS: [&str; 4] = [
    "thesis-cycloid",
    "quintic-move",
    "sir1-example-1",
    "example-363-line",
];

fn shipped(name: &str) -> String {
    repo_path(&format!("examples/jobs/{name}.toml"))
        .to_str()
        .expect("utf-8 path")
        .to_owned()
}

/// Every output file of `name` under `a` and `b`, byte for byte.
fn same_files(a: &Path, b: &Path, name: &str) {
    for file in OUTPUT_FILES {
        let (x, y) = (a.join(name).join(file), b.join(name).join(file));
        let (x, y) = (
            fs::read(&x).unwrap_or_else(|e| panic!("{}: {e}", x.display())),
            fs::read(&y).unwrap_or_else(|e| panic!("{}: {e}", y.display())),
        );
        assert!(x == y, "{name}/{file} differs");
    }
}

#[test]
fn several_jobs_write_what_each_writes_alone_and_report_in_order() {
    let (alone, together) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let mut printed = String::new();
    for name in JOBS {
        let run = knotpath_in(
            alone.path(),
            &["plan", &shipped(name), "--out", &format!("out/{name}")],
        );
        assert_eq!(run.code, Some(0), "{name}: {}", run.stderr);
        printed.push_str(&run.stdout);
    }
    let mut args = vec!["plan".to_owned()];
    args.extend(JOBS.map(shipped));
    args.extend(["--out".to_owned(), "out".to_owned()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let run = knotpath_in(together.path(), &args);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(run.stderr.is_empty(), "{}", run.stderr);
    // What each prints alone, in the order given.
    assert_eq!(run.stdout, printed);
    for name in JOBS {
        same_files(
            &alone.path().join("out"),
            &together.path().join("out"),
            name,
        );
    }
    // Without --out: knotpath-out/<job name>, as for one job.
    let run = knotpath_in(together.path(), &args[..args.len() - 2]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    for name in JOBS {
        same_files(
            &alone.path().join("out"),
            &together.path().join("knotpath-out"),
            name,
        );
    }
}

#[test]
fn a_failed_job_is_its_own_and_the_exit_code_is_the_worst() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("good.toml"), EXAMPLE_363_LINE).unwrap();
    fs::write(
        dir.path().join("bad.toml"),
        "[arm]\nmodel = \"no-such-arm\"\n",
    )
    .unwrap();
    // Planned, but its directory is a file: nothing can be written (exit code 5).
    fs::write(dir.path().join("blocked.toml"), EXAMPLE_363_LINE).unwrap();
    fs::create_dir(dir.path().join("out")).unwrap();
    fs::write(dir.path().join("out/blocked"), "keep").unwrap();
    let run = knotpath_in(
        dir.path(),
        &[
            "plan",
            "blocked.toml",
            "bad.toml",
            "good.toml",
            "--out",
            "out",
        ],
    );
    assert_eq!(run.code, Some(5), "{}", run.stderr);
    let errors: Vec<&str> = run.stderr.lines().collect();
    assert_eq!(errors.len(), 2, "{}", run.stderr);
    assert!(
        errors[0].starts_with("error: cannot write out/blocked"),
        "{}",
        errors[0]
    );
    assert!(errors[1].starts_with("error: bad.toml: "), "{}", errors[1]);
    assert!(run.stdout.starts_with("job good: "), "{}", run.stdout);
    assert_eq!(
        fs::read_to_string(dir.path().join("out/blocked")).unwrap(),
        "keep"
    );
    for file in OUTPUT_FILES {
        assert!(dir.path().join("out/good").join(file).is_file(), "{file}");
    }
    assert_eq!(fs::read_dir(dir.path().join("out")).unwrap().count(), 2);
    // Only the invalid one left: 3, and a new root it made is gone again.
    let run = knotpath_in(
        dir.path(),
        &["plan", "bad.toml", "bad.toml", "--out", "new/root"],
    );
    assert_eq!(run.code, Some(3), "{}", run.stderr);
    assert_eq!(run.stderr.lines().count(), 2, "{}", run.stderr);
    assert!(!dir.path().join("new").exists());
}

#[test]
fn two_jobs_into_one_directory_are_refused_before_anything_is_planned() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("a.toml"), EXAMPLE_363_LINE).unwrap();
    fs::write(
        dir.path().join("b.toml"),
        format!("name = \"a\"\n{EXAMPLE_363_LINE}"),
    )
    .unwrap();
    let run = knotpath_in(dir.path(), &["plan", "a.toml", "b.toml"]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(
        run.stderr
            .contains("a.toml and b.toml would both write into knotpath-out/a"),
        "{}",
        run.stderr
    );
    assert!(run.stdout.is_empty());
    assert!(!dir.path().join("knotpath-out").exists());
    let run = knotpath_in(dir.path(), &["plan", "a.toml", "a.toml"]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
}
