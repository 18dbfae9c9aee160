//! libFuzzer target: any bytes as a small route, a dragon, a head speed and a start, whose
//! contact windows must agree with the brute-force reference; the checks are in the body
//! shared with the stable property test.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../body/contact_truth.rs"]
mod body;

fuzz_target!(|data: &[u8]| body::check(data));
