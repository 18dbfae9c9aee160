//! Helpers shared by the integration tests: run the real `dragon` binary in a directory.

use std::path::Path;
use std::process::{Command, Output};

/// Run `dragon` with `args` in `dir` and collect its output.
pub fn dragon(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dragon"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("dragon runs")
}
