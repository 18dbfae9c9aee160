//! libFuzzer target: any bytes as a configuration file or a route file (`--config`,
//! `--route`); the checks are in the body shared with the stable property test.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../body/config_and_route.rs"]
mod body;

fuzz_target!(|data: &[u8]| body::check(data));
