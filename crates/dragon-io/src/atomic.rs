//! Atomic file output: write beside the target, then rename, so no reader ever sees half a
//! file and a failed run leaves nothing behind.
//!
//! The temporaries being written are known to the process, so that an interrupt (Ctrl-C,
//! SIGTERM) or a failure (a full disk) can remove them, and with them the files this run
//! finished and the directories it made for them, before it exits: a run that does not finish
//! leaves neither a temporary nor a partial set of results. Temporaries of a writer killed
//! without warning (`kill -9`) are swept by the next write to the same directory.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Files of this process: the temporaries being written, the results finished, and the
/// directories made to hold them.
struct Files {
    pending: Vec<PathBuf>,
    finished: Vec<PathBuf>,
    made_dirs: Vec<PathBuf>,
    /// Set by [`keep_finished`]: what is written from then on is kept too.
    keep: bool,
}

static FILES: Mutex<Files> = Mutex::new(Files {
    pending: Vec::new(),
    finished: Vec::new(),
    made_dirs: Vec::new(),
    keep: false,
});

fn files() -> std::sync::MutexGuard<'static, Files> {
    // A writer that panicked leaves the lists as they were: still the right lists.
    FILES
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// The kind of a file that is not a regular one, in words (`a directory`, `a device`).
pub fn kind_of(kind: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if kind.is_char_device() || kind.is_block_device() {
            return "a device";
        }
        if kind.is_fifo() {
            return "a pipe";
        }
        if kind.is_socket() {
            return "a socket";
        }
    }
    if kind.is_dir() {
        "a directory"
    } else if kind.is_symlink() {
        "a symbolic link"
    } else if kind.is_file() {
        "a regular file"
    } else {
        "not a regular file"
    }
}

/// Write `bytes` to `path` atomically, creating the parent directory if needed. A path that
/// names anything but a regular file (a device, a directory, a symbolic link such as
/// `/dev/stdout`) is refused, since the rename would replace it.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    if let Ok(meta) = std::fs::symlink_metadata(path)
        && !meta.file_type().is_file()
    {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!(
                "{} is {}, not a regular file",
                path.display(),
                kind_of(&meta.file_type())
            ),
        ));
    }
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let missing: Vec<PathBuf> = dir
        .ancestors()
        .take_while(|d| !d.as_os_str().is_empty() && std::fs::symlink_metadata(d).is_err())
        .map(Path::to_path_buf)
        .collect();
    // Noted before they are made, so that any made by a creation that then fails go too.
    {
        let mut files = files();
        if !files.keep {
            for d in missing {
                if !files.made_dirs.contains(&d) {
                    files.made_dirs.push(d);
                }
            }
        }
    }
    std::fs::create_dir_all(dir)?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    remove_stale_temporaries(dir, &name);
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    files().pending.push(tmp.clone());
    let result = (|| {
        let mut file = std::fs::File::create(&tmp)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    let mut files = files();
    files.pending.retain(|p| *p != tmp);
    if result.is_ok() && !files.keep {
        files.finished.push(path.to_path_buf());
    }
    result
}

/// On an interrupt or a failure: remove every temporary being written, every file this run
/// finished, and then the directories it made for them (each only if it is empty); the
/// number of finished files removed. Later writes of this process are not stopped, so the
/// caller exits right after.
pub fn remove_this_run() -> usize {
    let mut files = files();
    for tmp in files.pending.drain(..) {
        let _ = std::fs::remove_file(tmp);
    }
    let removed = files
        .finished
        .drain(..)
        .filter(|p| std::fs::remove_file(p).is_ok())
        .count();
    // The deepest first, so that a directory made inside another one made goes before it.
    let mut dirs: Vec<PathBuf> = files.made_dirs.drain(..).collect();
    dirs.sort_by_key(|d| std::cmp::Reverse(d.components().count()));
    for d in dirs {
        let _ = std::fs::remove_dir(d);
    }
    removed
}

/// Keep the files this run finished and will finish, and the directories made for them, even
/// if an interrupt or a failure comes later: for a run whose results are each whole on their
/// own, such as a map's checkpoints. Temporaries are still removed.
pub fn keep_finished() {
    let mut files = files();
    files.keep = true;
    files.finished.clear();
    files.made_dirs.clear();
}

/// Remove `.NAME.PID.tmp` (and the older `.NAME.tmp-PID`) files left by writers that were
/// killed before they could clean up (a process that no longer exists). Best effort: a file
/// that cannot be removed stays.
fn remove_stale_temporaries(dir: &Path, name: &str) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let prefix = format!(".{name}.");
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(rest) = file.to_str().and_then(|f| f.strip_prefix(&prefix)) else {
            continue;
        };
        let Some(pid) = rest
            .strip_suffix(".tmp")
            .or_else(|| rest.strip_prefix("tmp-"))
            .and_then(|p| p.parse::<u32>().ok())
        else {
            continue;
        };
        if pid != std::process::id() && !process_exists(pid) {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// Whether process `pid` is alive (on Linux; elsewhere assume it is, and leave its file).
fn process_exists(pid: u32) -> bool {
    let proc = Path::new("/proc");
    !proc.is_dir() || proc.join(pid.to_string()).exists()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_and_replaces_without_leftovers() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sub").join("a.txt");
        write_atomic(&path, b"one").unwrap();
        write_atomic(&path, b"two").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"two");
        assert_eq!(
            std::fs::read_dir(path.parent().unwrap()).unwrap().count(),
            1
        );
    }

    #[test]
    fn leftovers_of_a_killed_writer_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        // No process has pid 4294967; a killed writer's file looks like this.
        let stale = dir.path().join(".r.xlsx.4294967.tmp");
        let older = dir.path().join(".r.xlsx.tmp-4294967");
        std::fs::write(&stale, b"half").unwrap();
        std::fs::write(&older, b"half").unwrap();
        write_atomic(&dir.path().join("r.xlsx"), b"whole").unwrap();
        assert!(!stale.exists() && !older.exists());
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn anything_but_a_regular_file_is_not_replaced() {
        let dir = tempfile::tempdir().unwrap();
        let e = write_atomic(dir.path(), b"x").unwrap_err();
        assert!(e.to_string().contains("a directory"), "{e}");
        #[cfg(unix)]
        {
            let e = write_atomic(Path::new("/dev/null"), b"x").unwrap_err();
            assert!(e.to_string().contains("a device"), "{e}");
            let link = dir.path().join("link");
            std::os::unix::fs::symlink("/dev/null", &link).unwrap();
            let e = write_atomic(&link, b"x").unwrap_err();
            assert!(e.to_string().contains("a symbolic link"), "{e}");
        }
    }
}
