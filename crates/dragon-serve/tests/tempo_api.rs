//! `POST /api/tempo` with `sections`: the sectioned plan's document, that of `dragon tempo
//! --sections K --json`, and bad counts refused with 400.

mod support;

use dragon_serve::Limits;
use serde_json::{Value, json};
use support::client::Client;
use support::serve;

/// The U-turn of `routes/u-turn.toml` as a request's `config`.
fn u_turn() -> Value {
    let text = include_str!("../../../routes/u-turn.toml");
    let table: toml::Table = toml::from_str(text).expect("the U-turn parses");
    serde_json::to_value(&table).expect("a TOML table is JSON")
}

#[test]
fn sections_give_the_sectioned_plan_and_bad_counts_are_400() {
    let running = serve(Limits::default());
    let mut c = Client::new(running.local_addr());
    let config = u_turn();
    let r = c
        .post_json("/api/tempo", &json!({ "config": config, "sections": 2 }))
        .unwrap();
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let doc = r.json();
    let sections = doc["sections"].as_array().expect("sections");
    assert!(!sections.is_empty() && sections.len() <= 2);
    assert!(doc["exact_time_s"].as_f64().unwrap() <= doc["time_s"].as_f64().unwrap());
    // Without sections (or with null) the exact plan, as before.
    for body in [
        json!({ "config": config }),
        json!({ "config": config, "sections": null }),
    ] {
        let r = c.post_json("/api/tempo", &body).unwrap();
        assert_eq!(r.status, 200);
        let doc = r.json();
        assert!(doc["sections"].is_null());
        assert_eq!(doc["exact_time_s"], doc["time_s"]);
    }
    let r = c
        .post_json("/api/tempo", &json!({ "config": config, "sections": 0 }))
        .unwrap();
    assert_eq!(r.status, 400, "{}", String::from_utf8_lossy(&r.body));
    assert_eq!(r.json()["key"], json!("tempo.sections"));
    for bad in [json!("many"), json!(1.5), json!(-1)] {
        let r = c
            .post_json("/api/tempo", &json!({ "config": config, "sections": bad }))
            .unwrap();
        assert_eq!(r.status, 400, "{bad}: {}", String::from_utf8_lossy(&r.body));
    }
}
