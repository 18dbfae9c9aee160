//! The body of the configuration and route loader's fuzz target, shared by the libFuzzer
//! target (fuzz/fuzz_targets/config_and_route.rs, nightly) and the property test that CI runs
//! on stable (crates/dragon-io/tests/config_and_route_fuzz.rs).
//!
//! Whatever the bytes: the loader never panics; a refusal is one line, short, with no
//! 300-digit number, naming a key, a file line or the source; an accepted configuration
//! describes a route that builds and a performance whose work is within the documented limit,
//! so that every accepted input has a bounded run.

use dragon_io::layers::Layers;
use dragon_io::limits::MAX_PERFORM_HANDLE_M;
use dragon_io::{Config, ConfigError};

/// Check one input; panics on a property that fails.
pub fn check(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Config::from_toml(text, "fuzz") {
        Err(e) => check_message(text, &e),
        Ok(config) => check_accepted(&config),
    }
    // As a route file laid over the contest configuration.
    if let Ok(tables) = text.parse::<toml::Table>() {
        let mut layers = Layers::default();
        layers.lay_over(tables);
        match layers.config() {
            Err(e) => check_message(text, &e),
            Ok(config) => check_accepted(&config),
        }
    }
}

fn check_message(text: &str, e: &ConfigError) {
    let message = e.to_string();
    assert!(!message.contains('\n'), "{text:?}\n=> {message}");
    assert!(message.len() < 400, "{text:?}\n=> {message}");
    let longest_digits = message
        .split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0);
    assert!(longest_digits <= 17, "{text:?}\n=> {message}");
    let first = message.split(':').next().unwrap_or("");
    let named = first.contains('.')
        || first.starts_with("fuzz")
        || first.starts_with("the configuration")
        || ["dragon", "coil", "turn", "animate", "route", "tempo"].contains(&first);
    assert!(named, "{text:?}\n=> {message}");
}

fn check_accepted(config: &Config) {
    config
        .validate()
        .expect("an accepted configuration validates again");
    if config.route.is_some() {
        let p = config.performance().expect("an accepted route performs");
        let work = p.work_estimate().expect("its span is known");
        assert!(work.handle_m() <= MAX_PERFORM_HANDLE_M, "{work:?}");
        config
            .described_segments()
            .expect("an accepted route is described");
    }
}
