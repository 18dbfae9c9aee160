//! The route designer's endpoints over HTTP: `POST /api/route` answers the route itself
//! (length, segments, joins, the path sampled by curvature, its box) with `perform`'s length
//! and segments, and bad input is 400 naming its key; `POST /api/floor-plan` answers the
//! floor plan as a PDF, and bad input is 400 naming its key.

mod support;

use dragon_serve::Limits;
use serde_json::{Value, json};
use support::client::Client;
use support::serve;

/// The designer tests' figure-eight (`support/figure-eight.toml`), its `[route]` table as JSON.
fn figure_eight() -> Value {
    let text = include_str!("support/figure-eight.toml");
    let table: toml::Table = toml::from_str(text).expect("the figure-eight parses");
    serde_json::to_value(&table["route"]).expect("a TOML table is JSON")
}

#[test]
fn the_route_is_answered_with_perform_s_length_segments_and_a_path_through_its_joins() {
    let running = serve(Limits::default());
    let mut c = Client::new(running.local_addr());
    let r = c
        .post_json(
            "/api/route",
            &json!({ "config": { "dragon": { "benches": 30 } }, "route": figure_eight() }),
        )
        .unwrap();
    assert_eq!(r.status, 200);
    assert_eq!(r.header("content-type"), Some("application/json"));
    let route = r.json();
    let perform = c
        .post_json(
            "/api/perform",
            &json!({ "config": { "dragon": { "benches": 30 }, "route": figure_eight() } }),
        )
        .unwrap()
        .json();
    assert_eq!(route["length_m"], perform["length_m"]);
    let expected = 32.0 + 2.0 * 8.0 * 1.5 * std::f64::consts::PI;
    assert!((route["length_m"].as_f64().unwrap() - expected).abs() < 1e-9);
    let segments = route["segments"].as_array().unwrap();
    assert_eq!(segments.len(), 4);
    for (s, p) in segments.iter().zip(perform["segments"].as_array().unwrap()) {
        for key in ["kind", "length_m", "start", "end"] {
            assert_eq!(s[key], p[key], "{key}");
        }
    }
    // The figure closes where it began, and each join is a sample of the path (to the
    // micrometre the path is written to).
    let (xs, ys) = (
        route["path"]["x_m"].as_array().unwrap(),
        route["path"]["y_m"].as_array().unwrap(),
    );
    assert_eq!(xs.len(), ys.len());
    let end = &segments[3]["end"];
    assert!(
        end["x_m"]
            .as_f64()
            .unwrap()
            .hypot(end["y_m"].as_f64().unwrap())
            < 1e-9
    );
    for j in route["joins"].as_array().unwrap() {
        let (x, y) = (
            j["position"]["x_m"].as_f64().unwrap(),
            j["position"]["y_m"].as_f64().unwrap(),
        );
        let nearest = xs
            .iter()
            .zip(ys)
            .map(|(a, b)| (a.as_f64().unwrap() - x).hypot(b.as_f64().unwrap() - y))
            .fold(f64::INFINITY, f64::min);
        assert!(nearest < 1e-6, "join {j} is {nearest} m from the path");
    }
    let b = &route["box"];
    let (min_x, max_x) = (
        b["min_x_m"].as_f64().unwrap(),
        b["max_x_m"].as_f64().unwrap(),
    );
    for x in xs {
        let x = x.as_f64().unwrap();
        assert!(min_x <= x && x <= max_x);
    }
    // Without a `route` the route in force is the configuration's, here the contest's.
    let contest = c.post_json("/api/route", &json!({})).unwrap().json();
    let kinds: Vec<&str> = contest["segments"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["kind"].as_str().unwrap())
        .collect();
    assert_eq!(kinds, ["spiral_in", "s_turn", "spiral_out"]);
}

#[test]
fn a_bad_route_is_400_naming_the_segment_s_field() {
    let running = serve(Limits::default());
    let mut c = Client::new(running.local_addr());
    let mut route = figure_eight();
    route["segment"][1]["radius_m"] = json!(-8.0);
    let r = c
        .post_json("/api/route", &json!({ "route": route }))
        .unwrap();
    assert_eq!(r.status, 400);
    let body = r.json();
    assert_eq!(body["key"], json!("route.segment[2].radius_m"));
    assert!(
        body["error"]
            .as_str()
            .unwrap()
            .starts_with("route.segment[2].radius_m: "),
        "{body}"
    );
    let mut route = figure_eight();
    route["segment"][0]["length_m"] = json!("ten");
    let r = c
        .post_json("/api/route", &json!({ "route": route }))
        .unwrap();
    assert_eq!(r.status, 400);
    assert_eq!(r.json()["key"], json!("route.segment[1].length_m"));
    let r = c
        .post_json("/api/route", &json!({ "route": [1, 2] }))
        .unwrap();
    assert_eq!(r.status, 400);
    assert_eq!(r.json()["key"], json!("route"));
    let r = c
        .post_json("/api/route", &json!({ "route": { "head_speed_m_s": 0, "segment": [{ "kind": "line", "length_m": 5 }] } }))
        .unwrap();
    assert_eq!(r.status, 400);
    assert_eq!(r.json()["key"], json!("route.head_speed_m_s"));
}

#[test]
fn the_floor_plan_is_a_pdf_and_bad_input_is_400_naming_its_key() {
    let running = serve(Limits::default());
    let mut c = Client::new(running.local_addr());
    let config = json!({ "dragon": { "benches": 20 }, "route": figure_eight() });
    let r = c
        .post_json("/api/floor-plan", &json!({ "config": config }))
        .unwrap();
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    assert_eq!(r.header("content-type"), Some("application/pdf"));
    assert!(
        r.body.starts_with(b"%PDF-"),
        "{:?}",
        &r.body[..16.min(r.body.len())]
    );
    assert!(r.body.len() > 10_000, "{} bytes", r.body.len());
    let r = c
        .post_json(
            "/api/floor-plan",
            &json!({ "config": config, "paper": "a0" }),
        )
        .unwrap();
    assert_eq!(r.status, 400);
    assert_eq!(r.json()["key"], json!("paper"));
    let mut bad = config.clone();
    bad["route"]["segment"][2]["length_m"] = json!(0);
    let r = c
        .post_json("/api/floor-plan", &json!({ "config": bad }))
        .unwrap();
    assert_eq!(r.status, 400);
    assert_eq!(r.json()["key"], json!("route.segment[3].length_m"));
}

/// A route of `n` segments: lines and arcs of alternating sense, a slalom.
fn slalom(n: usize) -> Value {
    let segment: Vec<Value> = (0..n)
        .map(|k| match k % 3 {
            0 => json!({ "kind": "line", "length_m": 4.0 + (k % 5) as f64 }),
            1 => json!({ "kind": "arc", "radius_m": 6.0, "angle_deg": 120.0, "turn": "left" }),
            _ => json!({ "kind": "arc", "radius_m": 6.0, "angle_deg": 120.0, "turn": "right" }),
        })
        .collect();
    json!({ "segment": segment })
}

/// The latency of `POST /api/route` through a real server on loopback, one request at a
/// time over one kept-alive connection: p50 and p99 of 2,000 requests after 200 to warm up.
#[test]
#[ignore = "a measurement; run by hand with --release --ignored --nocapture"]
fn route_preview_latency_percentiles() {
    let running = serve(Limits::default());
    let mut c = Client::new(running.local_addr());
    for (name, body) in [
        ("contest route", json!({})),
        ("50-segment slalom", json!({ "route": slalom(50) })),
    ] {
        let mut times = Vec::new();
        let mut samples = 0;
        for k in 0..2200 {
            let start = std::time::Instant::now();
            let r = c.post_json("/api/route", &body).unwrap();
            let elapsed = start.elapsed();
            assert_eq!(r.status, 200);
            samples = r.json()["path"]["x_m"].as_array().unwrap().len();
            if k >= 200 {
                times.push(elapsed.as_secs_f64() * 1e3);
            }
        }
        times.sort_by(f64::total_cmp);
        let p = |q: f64| times[((times.len() as f64 * q) as usize).min(times.len() - 1)];
        eprintln!(
            "/api/route, {name} ({samples} path samples): p50 {:.3} ms, p99 {:.3} ms, max {:.3} ms over {} requests",
            p(0.5),
            p(0.99),
            times[times.len() - 1],
            times.len()
        );
    }
}
