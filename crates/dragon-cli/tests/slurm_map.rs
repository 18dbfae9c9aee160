//! `dragon map` as a Slurm job array, on a real one-node cluster.
//!
//! `scripts/slurm-local.sh` starts munged, slurmctld and slurmd for this host; the array
//! script docs/maps.md shows (`examples/slurm/map.sbatch`, the same file) runs as a 4-task array
//! over a 40-point map. One task is cancelled with `scancel` while it runs, so it writes only
//! the points it finished; `--merge` then refuses the incomplete set. The task is submitted
//! again on its own, resumes from its partial file and computes only the missing points, and
//! the merged `map.csv` is the unsharded run's byte for byte.
//!
//! The cluster test needs the Debian packages `slurm-wlm` and `munge` and root (the daemons
//! run as root, munged as the munge user). It is `#[ignore]`d so that `cargo test --workspace`
//! does not start daemons; `.ci/run` installs the packages and runs it with `--ignored`, and
//! there it fails, never skips, when Slurm is missing or does not come up.

mod common;

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Output, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use serde_json::Value;

/// The map: 20 turn radii × 2 widths of the minimum pitch, slow enough per point (about a
/// fifth of a second on one core) that a task is still running half a second after it starts.
const MAP: [&str; 6] = [
    "--x",
    "turn.radius_m=4.5:6.4:0.1",
    "--y",
    "dragon.width_m=0.25:0.3:0.05",
    "--z",
    "min-pitch.pitch_m",
];
const POINTS: usize = 40;
const TASKS: usize = 4;
/// Any single wait on the scheduler.
const WAIT: Duration = Duration::from_secs(600);

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The shell block of `text` that follows `marker`.
fn sh_block_after<'a>(text: &'a str, marker: &str) -> Option<&'a str> {
    let after = &text[text.find(marker)?..];
    let start = after.find("```sh\n")? + "```sh\n".len();
    let len = after[start..].find("```")?;
    Some(&after[start..start + len])
}

#[test]
fn the_maps_page_shows_the_array_script_that_the_cluster_test_runs() {
    let script = std::fs::read_to_string(repo().join("examples/slurm/map.sbatch")).unwrap();
    let page = std::fs::read_to_string(repo().join("docs/maps.md")).unwrap();
    let shown = sh_block_after(&page, "examples/slurm/map.sbatch")
        .expect("docs/maps.md shows examples/slurm/map.sbatch in a ```sh block after its name");
    assert_eq!(
        shown, script,
        "docs/maps.md's copy of examples/slurm/map.sbatch differs from the file"
    );
}

/// A one-node cluster that lives as long as this value: dropping it closes the script's
/// stdin, and the script stops the daemons.
struct Cluster {
    child: Child,
    stdin: Option<ChildStdin>,
    conf: PathBuf,
    dir: PathBuf,
}

impl Cluster {
    fn start(dir: &Path) -> Self {
        let mut child = Command::new(repo().join("scripts/slurm-local.sh"))
            .arg(dir)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("scripts/slurm-local.sh starts");
        let stdout = child.stdout.take().unwrap();
        let stderr = child.stderr.take().unwrap();
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if let Some(conf) = line.strip_prefix("ready SLURM_CONF=") {
                    let _ = tx.send(PathBuf::from(conf));
                }
            }
        });
        let errors = std::thread::spawn(move || {
            let mut text = String::new();
            for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                text.push_str(&line);
                text.push('\n');
            }
            text
        });
        match rx.recv_timeout(Duration::from_secs(90)) {
            Ok(conf) => Self {
                stdin: child.stdin.take(),
                child,
                conf,
                dir: dir.to_path_buf(),
            },
            Err(_) => {
                let _ = child.kill();
                let _ = child.wait();
                panic!(
                    "the Slurm cluster did not come up (install slurm-wlm and munge, run as \
                     root):\n{}",
                    errors.join().unwrap_or_default()
                );
            }
        }
    }

    /// A Slurm client command with this cluster's configuration and `dragon` on the PATH.
    fn command(&self, program: &str) -> Command {
        let bin = Path::new(env!("CARGO_BIN_EXE_dragon")).parent().unwrap();
        let path = format!(
            "{}:{}",
            bin.display(),
            std::env::var("PATH").unwrap_or_default()
        );
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf).env("PATH", path);
        c
    }

    fn run(&self, program: &str, args: &[&str]) -> String {
        let out = self.command(program).args(args).output().unwrap();
        assert!(
            out.status.success(),
            "{program} {args:?}: {}\n{}",
            String::from_utf8_lossy(&out.stderr),
            self.logs()
        );
        String::from_utf8_lossy(&out.stdout).trim().to_string()
    }

    /// The states of the job's tasks, by task id; empty once none is left in the queue.
    fn tasks(&self, job: &str) -> Vec<(String, String)> {
        self.run(
            "squeue",
            &["--noheader", "--array", "--jobs", job, "--format=%i %T"],
        )
        .lines()
        .filter_map(|l| l.split_once(' '))
        .map(|(id, state)| (id.to_string(), state.to_string()))
        .collect()
    }

    /// Wait until `done` holds for the job's tasks, at most [`WAIT`].
    fn wait_for(&self, job: &str, what: &str, done: impl Fn(&[(String, String)]) -> bool) {
        let start = Instant::now();
        loop {
            let tasks = self.tasks(job);
            if done(&tasks) {
                return;
            }
            assert!(
                start.elapsed() < WAIT,
                "job {job}: no {what} after {WAIT:?} ({tasks:?})\n{}",
                self.logs()
            );
            std::thread::sleep(Duration::from_millis(200));
        }
    }

    /// The daemons' logs, for a failure message.
    fn logs(&self) -> String {
        let mut text = String::new();
        for name in ["slurmctld.log", "slurmd.log"] {
            let log = std::fs::read_to_string(self.dir.join("log").join(name)).unwrap_or_default();
            let tail: Vec<&str> = log.lines().rev().take(30).collect();
            text.push_str(&format!("----- {name}\n"));
            for l in tail.into_iter().rev() {
                text.push_str(l);
                text.push('\n');
            }
        }
        text
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        drop(self.stdin.take());
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(60) {
            if let Ok(Some(_)) = self.child.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn dragon_ok(dir: &Path, args: &[&str]) -> Output {
    let out = common::dragon(dir, args);
    assert!(
        out.status.success(),
        "dragon {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn rows(csv: &Path) -> usize {
    std::fs::read_to_string(csv).unwrap().lines().count() - 1
}

fn sidecar(csv: &Path) -> Value {
    let text = std::fs::read_to_string(csv.with_extension("json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

#[test]
#[ignore = "starts a Slurm cluster; .ci/run runs it with --ignored"]
fn a_slurm_array_of_the_docs_script_merges_into_the_unsharded_map_and_a_cancelled_task_resumes() {
    let tmp = tempfile::tempdir().unwrap();
    let work = tmp.path().join("work");
    std::fs::create_dir_all(&work).unwrap();

    let start = Instant::now();
    let whole = [&["map"], &MAP[..], &["--out", "whole"]].concat();
    dragon_ok(&work, &whole);
    let single_s = start.elapsed().as_secs_f64();

    let cluster = Cluster::start(&tmp.path().join("cluster"));
    let script = repo().join("examples/slurm/map.sbatch");
    let script = script.to_str().unwrap();
    let chdir = format!("--chdir={}", work.display());
    let array = format!("--array=1-{TASKS}");
    let start = Instant::now();
    let job = cluster.run(
        "sbatch",
        &[&["--parsable", &array, &chdir, script], &MAP[..]].concat(),
    );

    // Cancel task 2 half a second after it starts: it finishes the points it has begun and
    // writes them (SIGTERM stops a map as Ctrl-C does). Its 10 points take about 2 s when two
    // tasks share the two cores, so half a second leaves most of them undone.
    let victim = format!("{job}_2");
    cluster.wait_for(&job, "running task 2", |t| {
        t.iter().any(|(id, s)| *id == victim && s == "RUNNING")
    });
    std::thread::sleep(Duration::from_millis(500));
    cluster.run("scancel", &[&victim]);
    cluster.wait_for(&job, "end of the array", <[_]>::is_empty);
    let array_s = start.elapsed().as_secs_f64();

    let shard = |k: usize| work.join(format!("shards/map-{k}-of-{TASKS}.csv"));
    for k in [1, 3, 4] {
        assert_eq!(rows(&shard(k)), POINTS / TASKS, "shard {k}");
    }
    let part = shard(2);
    assert!(
        part.is_file(),
        "the cancelled task wrote no partial shard; its output:\n{}",
        std::fs::read_to_string(work.join(format!("slurm-{job}_2.out"))).unwrap_or_default()
    );
    let kept = rows(&part);
    assert!(
        kept < POINTS / TASKS,
        "task 2 finished all its {kept} points before it was cancelled"
    );
    let parts: Vec<String> = (1..=TASKS)
        .map(|k| shard(k).display().to_string())
        .collect();
    let merge = |out: &str| {
        let mut args = vec!["map", "--out", out, "--merge"];
        args.extend(parts.iter().map(String::as_str));
        common::dragon(&work, &args)
    };
    let refused = merge("incomplete");
    assert_eq!(refused.status.code(), Some(2));
    let err = String::from_utf8_lossy(&refused.stderr);
    let missing = format!("{} of {POINTS} points are missing", POINTS / TASKS - kept);
    assert!(err.contains(&missing), "{err}");

    // Task 2 again, alone: the script resumes from its partial file.
    let again = cluster.run(
        "sbatch",
        &[
            &[
                "--parsable",
                "--wait",
                "--array=2",
                "--export=ALL,SHARDS=4",
                &chdir,
                script,
            ],
            &MAP[..],
        ]
        .concat(),
    );
    let run = &sidecar(&part)["run"];
    assert_eq!(run["resumed"], kept, "job {again}: {run}");
    assert_eq!(run["computed"], POINTS / TASKS - kept, "job {again}: {run}");
    assert_eq!(rows(&part), POINTS / TASKS);

    let merged = merge("merged");
    assert!(
        merged.status.success(),
        "{}",
        String::from_utf8_lossy(&merged.stderr)
    );
    let merged_csv = std::fs::read(work.join("merged/map.csv")).unwrap();
    let whole_csv = std::fs::read(work.join("whole/map.csv")).unwrap();
    assert!(
        merged_csv == whole_csv,
        "the merged map.csv differs from the unsharded one"
    );
    let side = sidecar(&work.join("merged/map.csv"));
    assert_eq!(side["rows"], POINTS);
    assert_eq!(
        side["configuration"],
        sidecar(&work.join("whole/map.csv"))["configuration"]
    );
    eprintln!(
        "slurm_map: unsharded {single_s:.1} s; the array with one task cancelled {array_s:.1} s \
         wall; merged CPU {} s",
        side["run"]["total_cpu_time_s"]
    );
}
