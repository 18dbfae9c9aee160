//! The files a run reads and the directory it writes into: an input that is not a regular file
//! (a pipe with no writer, a device, a directory) is refused before it is opened, an `--out`
//! that cannot become a directory is bad input, and a run that fails part of the way through
//! keeps nothing it wrote. Every run has a time limit, so a hang fails the test.

mod common;

use std::path::{Path, PathBuf};
use std::time::Duration;

use common::dragon_limited;

/// (exit code, stdout, stderr) of `dragon args` in `dir`, killed after 30 s.
fn run(dir: &Path, args: &[&str]) -> (Option<i32>, String, String) {
    let out = dragon_limited(dir, args, Duration::from_secs(30))
        .unwrap_or_else(|e| panic!("dragon {args:?}: {e}"));
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The run is bad input: exit 2, one stderr line with every one of `words`, and nothing
/// written into `res/`.
fn refused(dir: &Path, args: &[&str], words: &[&str]) -> String {
    let mut all = args.to_vec();
    if !all.contains(&"--out") {
        all.extend(["--out", "res"]);
    }
    let (code, _, err) = run(dir, &all);
    assert_eq!(code, Some(2), "{all:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{all:?}: {err}");
    for w in words {
        assert!(err.contains(w), "{all:?} should say {w:?}: {err}");
    }
    assert!(!dir.join("res").exists(), "{all:?} wrote files");
    err
}

/// A FIFO at `dir/name` that nobody writes to; its path.
fn fifo(dir: &Path, name: &str) -> String {
    let path = dir.join(name);
    let made = std::process::Command::new("mkfifo")
        .arg(&path)
        .status()
        .expect("mkfifo runs");
    assert!(made.success());
    path.to_str().unwrap().to_string()
}

#[test]
fn a_pipe_without_a_writer_is_refused_for_every_file_read_not_waited_on() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let pipe = fifo(d, "input.toml");
    let words = ["input.toml is a pipe, not a regular file"];
    refused(d, &["coil", "--config", &pipe], &["--config: ", words[0]]);
    refused(d, &["serve", "--config", &pipe], &["--config: ", words[0]]);
    for cmd in ["perform", "tempo", "animate", "floor-plan", "max-speed"] {
        refused(d, &[cmd, "--route", &pipe], &["--route: ", words[0]]);
    }
    refused(d, &["serve", "--route", &pipe], &["--route: ", words[0]]);
    refused(d, &["map", "--merge", &pipe], &["--merge: ", words[0]]);
    let map = [
        "map",
        "--x",
        "turn.radius_m=4:4.5:0.5",
        "--z",
        "turn.length_m",
        "--resume",
        &pipe,
    ];
    refused(d, &map, &["--resume: ", words[0]]);
    // A symbolic link to the pipe is the pipe.
    let link = d.join("link.toml");
    std::os::unix::fs::symlink(&pipe, &link).unwrap();
    refused(
        d,
        &["coil", "--config", link.to_str().unwrap()],
        &["--config: ", "link.toml is a pipe"],
    );
}

#[test]
fn a_device_or_a_directory_as_input_is_refused_unread() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    refused(
        d,
        &["coil", "--config", "/dev/zero"],
        &["--config: /dev/zero is a device, not a regular file"],
    );
    std::fs::create_dir(d.join("routes")).unwrap();
    refused(
        d,
        &["perform", "--route", "routes"],
        &["--route: routes is a directory, not a regular file"],
    );
    refused(
        d,
        &["map", "--merge", "/dev/null"],
        &["--merge: /dev/null is a device"],
    );
}

#[test]
fn an_out_that_cannot_become_a_directory_is_bad_input_saying_what_it_is() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::os::unix::fs::symlink("nowhere", d.join("dangling")).unwrap();
    std::fs::write(d.join("notadir.txt"), b"notes").unwrap();
    let must = "name a directory or a path where one can be made";
    for cmd in ["coil", "tempo", "perform", "solve"] {
        refused(
            d,
            &[cmd, "--out", "dangling"],
            &[
                "--out: dangling is a symbolic link to nothing, not a directory",
                must,
            ],
        );
        refused(
            d,
            &[cmd, "--out", "notadir.txt/sub"],
            &[
                "--out: notadir.txt/sub lies under notadir.txt, which is a file, not a directory",
                must,
            ],
        );
    }
    refused(
        d,
        &["coil", "--out", "dangling/deeper/still"],
        &["lies under dangling, which is a symbolic link to nothing"],
    );
    refused(
        d,
        &["coil", "--out", "/dev/null/x"],
        &["--out: /dev/null/x lies under /dev/null, which is a device"],
    );
    // Nothing was made where the link points, and the file is as it was.
    assert!(!d.join("nowhere").exists());
    assert_eq!(std::fs::read(d.join("notadir.txt")).unwrap(), b"notes");
    // A link to a directory, and a new path under one, are fine.
    std::fs::create_dir(d.join("real")).unwrap();
    std::os::unix::fs::symlink("real", d.join("to-real")).unwrap();
    for out in ["to-real", "real/new/deeper"] {
        let (code, _, err) = run(d, &["coil", "--out", out]);
        assert_eq!(code, Some(0), "{out}: {err}");
        assert!(d.join(out).join("result1.xlsx").is_file(), "{out}");
    }
}

/// Every file under `dir`, recursively, and every directory.
fn entries_under(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                found.extend(entries_under(&p));
            }
            found.push(p);
        }
    }
    found
}

/// How a run met a write that failed: its exit code, its stderr, and every path it left in
/// its output directory's filesystem.
struct Failed {
    code: Option<i32>,
    err: String,
    left: Vec<String>,
}

/// `dragon args` (which name `--out res`) in a directory of its own on a 200 KiB tmpfs,
/// mounted in a private mount namespace (`unshare -rm`, no privilege needed where user
/// namespaces are allowed); `None` where one cannot be mounted.
fn on_a_full_disk(args: &[&str]) -> Option<Failed> {
    let mount = tempfile::tempdir().unwrap();
    let script = r#"mount -t tmpfs -o size=200k tmpfs "$1" || exit 97
cd "$1" || exit 97
dragon="$2"; shift 2
"$dragon" "$@" >/dev/null
echo "exit $?"
find . -mindepth 1"#;
    let out = std::process::Command::new("unshare")
        .args(["-rm", "sh", "-c", script, "sh"])
        .arg(mount.path())
        .arg(env!("CARGO_BIN_EXE_dragon"))
        .args(args)
        .output()
        .ok()?;
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let mut lines = stdout.lines();
    let code = lines.next()?.strip_prefix("exit ")?.parse().ok();
    Some(Failed {
        code,
        err: String::from_utf8_lossy(&out.stderr).into_owned(),
        left: lines.map(str::to_string).collect(),
    })
}

/// `dragon args` (which name `--out res`) in a fresh directory where no file may grow past
/// 200 KiB (`ulimit -f`, with SIGXFSZ ignored, so a write past it fails with EFBIG): a write
/// failure that needs no privilege.
fn with_files_capped(args: &[&str]) -> Failed {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new("sh")
        .args(["-c", r#"trap '' XFSZ; ulimit -f 400; exec "$@""#, "sh"])
        .arg(env!("CARGO_BIN_EXE_dragon"))
        .args(args)
        .current_dir(dir.path())
        .output()
        .unwrap();
    Failed {
        code: out.status.code(),
        err: String::from_utf8_lossy(&out.stderr).into_owned(),
        left: entries_under(dir.path())
            .iter()
            .map(|p| p.display().to_string())
            .collect(),
    }
}

/// The run failed (exit 1) on a write, said so and how many of its files it removed on the
/// same line, and left nothing behind.
fn keeps_nothing(run: &Failed, args: &[&str], why: &str) {
    let Failed { code, err, left } = run;
    assert_eq!(*code, Some(1), "{args:?}: {err}");
    let line = err
        .lines()
        .find(|l| l.starts_with("dragon: cannot write "))
        .unwrap_or_else(|| panic!("{args:?}: no failed write named: {err}"));
    assert!(line.contains(why), "{args:?}: {line}");
    assert!(
        line.contains("this run wrote"),
        "{args:?}: the line says what was removed: {line}"
    );
    assert!(left.is_empty(), "{args:?} left behind: {left:?}");
}

#[test]
fn a_run_that_fails_on_a_full_disk_keeps_nothing_it_wrote() {
    let solve = ["solve", "--out", "res"];
    let plot = ["plot", "--out", "res"];
    for args in [&solve[..], &plot[..]] {
        match on_a_full_disk(args) {
            Some(run) => keeps_nothing(&run, args, "No space left on device"),
            None => eprintln!("no tmpfs can be mounted here; the capped file size stands in"),
        }
    }
    // The same failure without a mount, wherever the test runs.
    for args in [&solve[..], &plot[..]] {
        keeps_nothing(&with_files_capped(args), args, "File too large");
    }
}
