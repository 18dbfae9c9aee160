//! Helpers shared by the integration tests: run the real `dragon` binary in a directory.

// Each test binary compiles this module and uses only some of its helpers.
#![allow(dead_code)]

use std::io::Read;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Run `dragon` with `args` in `dir` and collect its output.
pub fn dragon(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dragon"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("dragon runs")
}

/// Run `dragon` with `args` in `dir`, killing it after `limit`: its output, or `Err` saying
/// that it was killed, so a hang fails the test instead of stalling the suite.
pub fn dragon_limited<S: AsRef<str>>(
    dir: &Path,
    args: &[S],
    limit: Duration,
) -> Result<Output, String> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .current_dir(dir)
        .args(args.iter().map(AsRef::as_ref))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start dragon: {e}"))?;
    // Both pipes are drained on their own threads: a child blocked on a full pipe would
    // otherwise look like a hang to the loop below.
    let drain = |mut pipe: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            let _ = pipe.read_to_end(&mut bytes);
            bytes
        })
    };
    let stdout = drain(Box::new(child.stdout.take().expect("piped stdout")));
    let stderr = drain(Box::new(child.stderr.take().expect("piped stderr")));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().map_err(|e| e.to_string())? {
            break status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("killed after {limit:?}"));
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Ok(Output {
        status,
        stdout: stdout.join().expect("stdout reader"),
        stderr: stderr.join().expect("stderr reader"),
    })
}
