//! The staging of the output files: written under temporary names and put in place
//! together, or none.

use std::fs::{self, File};
use std::io::{self, BufWriter};
use std::path::{Path, PathBuf};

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
    #![allow(clippy::unwrap_used)] // helpers of tests

    use std::io::Write;

    use super::*;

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
}
