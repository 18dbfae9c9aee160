//! `POST /api/route` with a `[venue]` in its configuration carries `venue`, the document
//! `dragon perform --json` carries for the same file; without one it has none, and a bad venue
//! is answered 400 naming its key. Every request is bounded by the client's read timeout, so
//! a hang fails the test instead of stalling the suite.

mod serve_support;

use std::process::Command;
use std::time::Duration;

use serde_json::{Value, json};
use serve_support::Served;
use serve_support::client::Client;

const HALL: &str = include_str!("../../../routes/hall.toml");

/// `dragon perform --json` on `toml`.
fn perform_json(toml: &str) -> Value {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("hall.toml");
    std::fs::write(&config, toml).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .args(["perform", "--json", "--config"])
        .arg(&config)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn client(served: &Served) -> Client {
    Client::new(served.address).with_timeout(Duration::from_secs(90))
}

/// The configuration of `toml` as the API takes it, read by the server itself.
fn config_of(api: &mut Client, toml: &str) -> Value {
    let r = api
        .post_json("/api/parse-toml", &json!({ "toml": toml }))
        .unwrap();
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    r.json()["config"].clone()
}

#[test]
fn the_route_preview_carries_the_venue_perform_finds() {
    let served = Served::start(&[]);
    let mut api = client(&served);
    let config = config_of(&mut api, HALL);
    assert!(config["venue"].is_object(), "{config}");
    let r = api
        .post_json("/api/route", &json!({ "config": config }))
        .unwrap();
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let preview = r.json();
    let want = perform_json(HALL);
    assert_eq!(preview["venue"], want["venue"], "{}", preview["venue"]);
    assert_eq!(preview["venue"]["fits"], true);
    assert_eq!(preview["venue"]["worst"]["against"], "obstacle[2]");
    assert_eq!(preview["length_m"], want["length_m"]);

    // A `route` given apart replaces the configuration's `[route]`; the venue stays.
    let route = config["route"].clone();
    let mut no_route = config.clone();
    no_route.as_object_mut().unwrap().remove("route");
    let r = api
        .post_json("/api/route", &json!({ "config": no_route, "route": route }))
        .unwrap();
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    assert_eq!(r.json()["venue"], want["venue"]);

    // Without a [venue] there is none.
    let mut bare = config.clone();
    bare.as_object_mut().unwrap().remove("venue");
    let r = api
        .post_json("/api/route", &json!({ "config": bare }))
        .unwrap();
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    assert!(r.json().get("venue").is_none());

    // A bad venue is bad input naming its key.
    let mut small = config.clone();
    small["venue"]["width_m"] = json!(2.0);
    let r = api
        .post_json("/api/route", &json!({ "config": small }))
        .unwrap();
    assert_eq!(r.status, 400, "{}", String::from_utf8_lossy(&r.body));
    let error = r.json();
    assert_eq!(error["key"], "venue.width_m", "{error}");
    assert!(
        error["error"]
            .as_str()
            .unwrap()
            .starts_with("venue.width_m: the hall is smaller than a bench"),
        "{error}"
    );
}
