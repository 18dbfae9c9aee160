//! The explorer's JSON API against the real `dragon serve` on a free port: every endpoint,
//! the question documents equal to the CLI's `--json` (without `files`) for the contest
//! configuration and a changed one, bad input with the CLI's one-line message, requests over
//! the limits, many clients at once, the port already in use, and Ctrl-C.

mod serve_support;

use std::process::Command;

use serde_json::{Value, json};
use serve_support::Served;
use serve_support::client::Client;

/// `dragon <args> --json` in a temporary directory, with `files` removed.
fn cli_json(args: &[&str], config_toml: &str) -> Value {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("config.toml");
    std::fs::write(&config, config_toml).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .args(args)
        .arg("--json")
        .arg("--config")
        .arg(&config)
        .arg("--out")
        .arg(dir.path().join("out"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut v: Value = serde_json::from_slice(&out.stdout).unwrap();
    v.as_object_mut().unwrap().remove("files");
    v
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn documents_equal_the_cli_json_for_the_contest_and_a_changed_configuration() {
    let served = Served::start(&[]);
    let mut api = Client::new(served.address);
    let changed_toml =
        "[dragon]\nbenches = 120\n[coil]\npitch_m = 0.6\n[turn]\nratio = 1.5\nradius_m = 4.2\n";
    let changed = json!({ "dragon": { "benches": 120 }, "coil": { "pitch_m": 0.6 },
                          "turn": { "ratio": 1.5, "radius_m": 4.2 } });
    for (toml, config) in [("", Value::Null), (changed_toml, changed)] {
        for endpoint in ["collide", "min-pitch", "turn", "max-speed", "perform"] {
            let want = cli_json(&[endpoint], toml);
            let r = api
                .post_json(&format!("/api/{endpoint}"), &json!({ "config": config }))
                .unwrap();
            assert_eq!(
                r.status,
                200,
                "{endpoint}: {}",
                String::from_utf8_lossy(&r.body)
            );
            assert_eq!(r.json(), want, "/api/{endpoint} with {config}");
        }
    }
    // A route from the project's examples, as the page sends it (the tables as JSON).
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../routes/figure-eight.toml"
    ))
    .unwrap();
    let tables = api
        .post_json("/api/parse-toml", &json!({ "toml": text }))
        .unwrap()
        .json()["config"]
        .clone();
    let r = api
        .post_json("/api/perform", &json!({ "config": tables }))
        .unwrap();
    assert_eq!(r.json(), cli_json(&["perform"], &text));
    let t = api.post_json("/api/collide", &json!({})).unwrap().json();
    assert!(close(t["time_s"].as_f64().unwrap(), 412.473838, 5e-7));
    assert_eq!(t["benches"], json!([1, 9]));
}

#[test]
fn formation_frames_hold_every_handle_the_closest_pair_and_contacts() {
    let served = Served::start(&[]);
    let mut api = Client::new(served.address);
    let r = api
        .post_json(
            "/api/formation",
            &json!({ "motion": "coil", "times_s": [0.0, 60.0, 300.0, 420.0] }),
        )
        .unwrap();
    assert_eq!(r.status, 200);
    assert_eq!(r.header("content-type"), Some("application/json"));
    let v = r.json();
    let frames = v["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 4);
    for f in frames {
        for key in ["x_m", "y_m", "speed_m_s"] {
            assert_eq!(f[key].as_array().unwrap().len(), 224, "{key}");
        }
        let [a, b] = [&f["closest"]["benches"][0], &f["closest"]["benches"][1]];
        let (a, b) = (a.as_u64().unwrap(), b.as_u64().unwrap());
        assert!(a >= 1 && a + 1 < b && b <= 223);
        assert!(f["closest"]["separation_m"].is_f64());
    }
    let at = |f: &Value, h: usize| {
        (
            f["x_m"][h].as_f64().unwrap(),
            f["y_m"][h].as_f64().unwrap(),
            f["speed_m_s"][h].as_f64().unwrap(),
        )
    };
    // Published values of question 1.
    let (x, y, v0) = at(&frames[0], 0);
    assert!(close(x, 8.8, 5e-7) && close(y, 0.0, 5e-7) && close(v0, 1.0, 1e-12));
    let (x, y, v) = at(&frames[1], 1);
    assert!(close(x, 7.456758, 5e-7) && close(y, -3.440399, 5e-7) && close(v, 0.999961, 5e-7));
    let (x, y, v) = at(&frames[2], 223);
    assert!(close(x, 1.785033, 5e-7) && close(y, 9.301164, 5e-7) && close(v, 0.996478, 5e-7));
    // Before T nothing touches; after it benches overlap, and the closest pair is one of them.
    assert_eq!(frames[2]["contacts"], json!([]));
    assert!(frames[2]["closest"]["separation_m"].as_f64().unwrap() > 0.0);
    let contacts = frames[3]["contacts"].as_array().unwrap();
    assert!(!contacts.is_empty());
    assert!(
        contacts
            .iter()
            .all(|c| c["separation_m"].as_f64().unwrap() < 0.0)
    );
    assert!(frames[3]["closest"]["separation_m"].as_f64().unwrap() < 0.0);

    // The route of question 4: the head at the turn's entry at t = 0.
    let r = api
        .post_json(
            "/api/formation",
            &json!({ "motion": "route", "times_s": [0.0, -100.0] }),
        )
        .unwrap()
        .json();
    let (x, y, _) = at(&r["frames"][0], 0);
    assert!(close(x, -2.711856, 5e-7) && close(y, -3.591078, 5e-7));
    let (x, y, v) = at(&r["frames"][1], 1);
    assert!(close(x, 6.209273, 5e-7) && close(y, 6.108521, 5e-7) && close(v, 0.999904, 5e-7));
}

#[test]
fn motion_first_contact_workbook_toml_and_the_page() {
    let served = Served::start(&[]);
    let mut api = Client::new(served.address);
    let m = api
        .post_json("/api/motion", &json!({ "motion": "route" }))
        .unwrap()
        .json();
    let span = (
        m["span_s"][0].as_f64().unwrap(),
        m["span_s"][1].as_f64().unwrap(),
    );
    assert!(span.0 < -100.0 && span.1 > 100.0, "{span:?}");
    assert_eq!(m["names"][0], json!("龙头"));
    assert_eq!(m["names"][8], json!("第8节龙身"));
    assert_eq!(m["handle_names"][223], json!("龙尾（后）"));
    assert!(m["route"]["x_m"].as_array().unwrap().len() > 100);
    let c = api
        .post_json("/api/first-contact", &json!({ "motion": "coil" }))
        .unwrap()
        .json();
    assert!(close(
        c["first_contact"]["time_s"].as_f64().unwrap(),
        412.473838,
        5e-7
    ));
    assert_eq!(c["first_contact"]["benches"], json!([1, 9]));
    let none = api
        .post_json("/api/first-contact", &json!({ "motion": "route" }))
        .unwrap()
        .json();
    assert_eq!(none["first_contact"], Value::Null);

    for name in ["result1", "result2", "result4"] {
        let r = api
            .post_json("/api/workbook", &json!({ "name": name }))
            .unwrap();
        assert_eq!(r.status, 200, "{name}");
        assert!(r.body.starts_with(b"PK"), "{name} is an xlsx (zip) file");
    }

    let t = api
        .post_json(
            "/api/parse-toml",
            &json!({ "toml": "[coil]\npitch_m = 0.6\n" }),
        )
        .unwrap();
    assert_eq!(
        t.json(),
        json!({ "config": { "coil": { "pitch_m": 0.6 } } })
    );
    let t = api
        .post_json(
            "/api/parse-toml",
            &json!({ "toml": "[coil]\npitch = 0.6\n" }),
        )
        .unwrap();
    assert_eq!(t.status, 400);
    assert!(
        t.json()["error"]
            .as_str()
            .unwrap()
            .contains("coil.pitch: unknown key of [coil]; did you mean `pitch_m`?")
    );

    let page = api.request("GET", "/", None).unwrap();
    assert_eq!(page.status, 200);
    assert!(
        page.header("content-type")
            .unwrap()
            .starts_with("text/html")
    );
    // The page, its style sheet and every ES module it loads.
    let modules = dragon_serve::assets::MODULES.map(|(path, _)| path);
    for asset in ["/", "/app.css"].into_iter().chain(modules) {
        let answer = api.request("GET", asset, None).unwrap();
        assert_eq!(answer.status, 200, "{asset}");
        let text = String::from_utf8(answer.body).unwrap();
        for external in ["src=\"http", "href=\"http", "url(http", "//cdn", "https://"] {
            assert!(
                !text.contains(external),
                "{asset} refers outside: {external}"
            );
        }
    }
    assert_eq!(
        api.request("GET", "/../Cargo.toml", None).unwrap().status,
        404
    );
    assert_eq!(api.request("GET", "/etc/passwd", None).unwrap().status, 404);
}

#[test]
fn bad_input_and_unreasonable_requests_get_clear_4xx() {
    let served = Served::start(&[]);
    let mut api = Client::new(served.address);
    let post = |api: &mut Client, path: &str, body: &Value| {
        let r = api.post_json(path, body).unwrap();
        (
            r.status,
            r.json()["error"].as_str().unwrap_or("").to_string(),
        )
    };
    // The same line as the CLI prints for the same configuration.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    std::fs::write(&file, "[coil]\npitch_m = -1.0\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .args(["collide", "--config"])
        .arg(&file)
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let cli_line = String::from_utf8_lossy(&out.stderr).trim().to_string();
    let (status, error) = post(
        &mut api,
        "/api/collide",
        &json!({ "config": { "coil": { "pitch_m": -1.0 } } }),
    );
    assert_eq!(status, 400);
    assert_eq!(format!("dragon: {error}"), cli_line);
    let (status, error) = post(
        &mut api,
        "/api/formation",
        &json!({ "config": { "coil": { "pitch_m": -1.0 } }, "times_s": [0] }),
    );
    assert_eq!(
        (status, error.as_str()),
        (
            400,
            "coil.pitch_m: must be a finite positive number, got -1"
        )
    );

    for (body, status, start) in [
        (
            json!({ "config": { "coil": { "pitch": 1 } }, "times_s": [0] }),
            400,
            "coil.pitch:",
        ),
        (
            json!({ "motion": "spiral", "times_s": [0] }),
            400,
            "motion:",
        ),
        (json!({ "times_s": 3 }), 400, "times_s:"),
        (json!({ "times_s": [0, "x"] }), 400, "times_s[1]:"),
        (json!({ "times_s": [1e9] }), 400, "times_s[0]:"),
        (
            json!({ "config": { "dragon": { "benches": 20000 } }, "times_s": [0] }),
            400, // the configuration's own limit, the CLI's message
            "dragon.benches:",
        ),
        (json!({ "times_s": vec![0.0; 100_001] }), 422, "times_s:"),
        (json!({ "times_s": vec![0.0; 20_000] }), 422, "times_s:"),
    ] {
        let (s, e) = post(&mut api, "/api/formation", &body);
        assert_eq!(s, status, "{e}");
        assert!(e.starts_with(start), "{e:?} should start with {start:?}");
    }
    let huge = vec![b' '; 5 << 20];
    let r = api.request("POST", "/api/formation", Some(&huge)).unwrap();
    assert_eq!(r.status, 413);
    let r = api
        .request("POST", "/api/formation", Some(b"{not json"))
        .unwrap();
    assert_eq!(r.status, 400);
    assert!(
        r.json()["error"]
            .as_str()
            .unwrap()
            .starts_with("request body:")
    );
    assert_eq!(
        api.request("POST", "/api/nothing", Some(b"{}"))
            .unwrap()
            .status,
        404
    );
    assert_eq!(
        api.request("GET", "/api/formation", None).unwrap().status,
        405
    );
    // A page elsewhere whose name resolves to 127.0.0.1 (DNS rebinding) is refused.
    {
        use std::io::{Read, Write};
        let mut raw = std::net::TcpStream::connect(served.address).unwrap();
        raw.write_all(b"GET / HTTP/1.1\r\nHost: rebind.example:8080\r\nConnection: close\r\n\r\n")
            .unwrap();
        let mut text = String::new();
        raw.read_to_string(&mut text).unwrap();
        assert!(text.starts_with("HTTP/1.1 403"), "{text}");
    }
    // Still serving after all that.
    let r = api
        .post_json("/api/formation", &json!({ "times_s": [1.0] }))
        .unwrap();
    assert_eq!(r.status, 200);
}

#[test]
fn many_clients_at_once_port_in_use_and_ctrl_c() {
    let served = Served::start(&[]);
    let address = served.address;
    let threads: Vec<_> = (0..8)
        .map(|k| {
            std::thread::spawn(move || {
                let mut api = Client::new(address);
                for i in 0..25 {
                    let t = (k * 25 + i) as f64;
                    let r = api
                        .post_json("/api/formation", &json!({ "times_s": [t] }))
                        .unwrap();
                    assert_eq!(r.status, 200);
                    assert_eq!(r.json()["frames"][0]["time_s"], json!(t));
                }
            })
        })
        .collect();
    for t in threads {
        t.join().unwrap();
    }
    // Slow answers do not hold up formations: six minimum-pitch searches (distinct, so not
    // cached) keep the slow threads busy while a formation is answered.
    let slow: Vec<_> = (0..6)
        .map(|k| {
            std::thread::spawn(move || {
                let mut api = Client::new(address);
                let config = json!({ "dragon": { "benches": 100 + k } });
                let r = api
                    .post_json("/api/min-pitch", &json!({ "config": config }))
                    .unwrap();
                assert_eq!(r.status, 200);
                std::time::Instant::now()
            })
        })
        .collect();
    std::thread::sleep(std::time::Duration::from_millis(100));
    let mut api = Client::new(address);
    let r = api
        .post_json("/api/formation", &json!({ "times_s": [5.0] }))
        .unwrap();
    assert_eq!(r.status, 200);
    let formation_done = std::time::Instant::now();
    let last_slow = slow.into_iter().map(|t| t.join().unwrap()).max().unwrap();
    assert!(
        formation_done < last_slow,
        "the formation waited for the slow answers"
    );

    let out = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .args(["serve", "--port", &address.port().to_string()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("already in use"), "{stderr}");
    let status = served.interrupt();
    assert!(status.success(), "{status}");
}

/// `scan` asks question 3 over a range of pitches, as `dragon min-pitch --scan` does; a bad
/// range names `scan`.
#[test]
fn min_pitch_scans_a_range_of_pitches() {
    let served = Served::start(&[]);
    let mut api = Client::new(served.address);
    let scan = json!({ "scan": { "from_m": 0.4, "to_m": 0.5, "step_m": 0.05 } });
    let r = api.post_json("/api/min-pitch", &scan).unwrap();
    assert_eq!(r.status, 200);
    let v = r.json();
    assert_eq!(v["question"], 3);
    assert_eq!(v["intervals_m"], json!([[0.5, 0.5]]));
    let feasible: Vec<_> = v["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["feasible"].clone())
        .collect();
    assert_eq!(feasible, [json!(false), json!(false), json!(true)]);
    let bad = json!({ "scan": { "from_m": 0.5, "to_m": 0.4, "step_m": 0.05 } });
    let r = api.post_json("/api/min-pitch", &bad).unwrap();
    assert_eq!(r.status, 400);
    assert_eq!(r.json()["key"], "scan");
}

#[test]
fn fit_answers_the_cli_document_and_the_fitted_route_as_toml() {
    let served = Served::start(&[]);
    let mut api = Client::new(served.address);
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../routes/hall.toml"
    ))
    .unwrap();
    let tables = api
        .post_json("/api/parse-toml", &json!({ "toml": text }))
        .unwrap()
        .json()["config"]
        .clone();
    // The route in force, scaled to the hall: the CLI's document, and its fit.toml.
    let r = api
        .post_json("/api/fit", &json!({ "config": tables }))
        .unwrap();
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let mut doc = r.json();
    let toml = doc.as_object_mut().unwrap().remove("toml").unwrap();
    assert_eq!(doc, cli_json(&["fit"], &text));
    assert_eq!(doc["fits"], true);
    let toml = toml.as_str().unwrap();
    assert!(
        toml.contains("[venue]") && toml.contains("[[route.segment]]"),
        "{toml}"
    );
    // The fitted route is performed, as the CLI performs fit.toml, with the fit's margin.
    let fitted = api
        .post_json("/api/parse-toml", &json!({ "toml": toml }))
        .unwrap()
        .json()["config"]
        .clone();
    let p = api
        .post_json("/api/perform", &json!({ "config": fitted }))
        .unwrap()
        .json();
    assert_eq!(p["venue"]["margin_m"], doc["margin_m"], "{}", p["venue"]);
    // A figure for fewer benches, the route and the count given apart from the config.
    let mut hall_only = tables.clone();
    hall_only.as_object_mut().unwrap().remove("route");
    let r = api
        .post_json(
            "/api/fit",
            &json!({ "config": hall_only, "figure": "serpentine", "lanes": 4, "benches": 30 }),
        )
        .unwrap();
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let v = r.json();
    assert_eq!(
        (v["fits"].clone(), v["benches"].clone()),
        (json!(true), json!(30))
    );
    assert_eq!(v["figure"], "serpentine of 4 lanes");
    // Turned to any angle: the CLI's `--rotate` document.
    let gym = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../routes/gym.toml"
    ))
    .unwrap();
    let gym_tables = api
        .post_json("/api/parse-toml", &json!({ "toml": gym }))
        .unwrap()
        .json()["config"]
        .clone();
    let r = api
        .post_json(
            "/api/fit",
            &json!({ "config": gym_tables, "figure": "serpentine", "lanes": 2, "rotate": true }),
        )
        .unwrap();
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let mut turned = r.json();
    turned.as_object_mut().unwrap().remove("toml");
    assert_eq!(
        turned,
        cli_json(
            &["fit", "--figure", "serpentine", "--lanes", "2", "--rotate"],
            &gym
        )
    );
    assert_ne!(turned["rotation_deg"].as_f64().unwrap() % 90.0, 0.0);
    // Bad input names its key; too many benches is refused before any work.
    for (body, status, key) in [
        (
            json!({ "config": hall_only, "figure": "square" }),
            400,
            "figure",
        ),
        (
            json!({ "config": hall_only, "figure": "serpentine", "lanes": 99 }),
            400,
            "lanes",
        ),
        (
            json!({ "config": hall_only, "figure": "circle", "benches": "all" }),
            400,
            "benches",
        ),
        (json!({ "config": {}, "figure": "circle" }), 400, "venue"),
        (json!({ "config": hall_only }), 400, "figure"),
        (
            json!({ "config": hall_only, "figure": "circle", "rotate": "yes" }),
            400,
            "rotate",
        ),
        (
            json!({ "config": hall_only, "figure": "circle", "benches": 5000 }),
            422,
            "dragon.benches",
        ),
    ] {
        let r = api.post_json("/api/fit", &body).unwrap();
        assert_eq!(
            r.status,
            status,
            "{body}: {}",
            String::from_utf8_lossy(&r.body)
        );
        assert_eq!(r.json()["key"], key, "{body}");
    }
}
