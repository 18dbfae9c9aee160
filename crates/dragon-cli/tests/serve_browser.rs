//! The explorer in a real browser: Debian's chromium driven through chromedriver. The page
//! must draw the head where the API puts it, show the new termination time when the pitch
//! field changes, follow the scrubber, show the server's message next to a bad field, and
//! download a configuration that `dragon --config` accepts. Under `CI=true` a missing
//! chromium or chromedriver fails the test instead of skipping it.

mod serve_support;

use std::time::Duration;

use dragon_serve::client::Client;
use serde_json::{Value, json};
use serve_support::Served;
use serve_support::webdriver::{Browser, decode_png, find_browser};

fn browser_or_skip() -> Option<(String, String)> {
    match find_browser() {
        Some(found) => Some(found),
        None => {
            assert!(
                std::env::var("CI").as_deref() != Ok("true"),
                "chromium and chromedriver are required under CI (apt-get install chromium chromium-driver)"
            );
            eprintln!(
                "SKIPPED: chromium or chromedriver is not installed (apt-get install chromium chromium-driver)"
            );
            None
        }
    }
}

fn is_head_green(px: &[u8]) -> bool {
    px[1] > 150 && px[0] < 70 && px[2] < 110
}

#[test]
fn explorer_page_draws_follows_and_answers_in_chromium() {
    let Some((chromium, driver)) = browser_or_skip() else {
        return;
    };
    let served = Served::start(&[]);
    let mut api = Client::new(served.address);
    let mut b = Browser::start(&chromium, &driver, 1280, 860);
    b.goto(&served.url);
    b.wait_for(
        "return window.explorer && explorer.state.frame && explorer.state.frame.time_s === 0",
        Duration::from_secs(30),
    );
    // Let a few animation frames draw the formation that arrived.
    b.execute_async(
        "const done = arguments[0]; requestAnimationFrame(() => requestAnimationFrame(() => done(true)));",
        json!([]),
    );

    // 1. The head is drawn where the API says.
    let frame = api
        .post_json(
            "/api/formation",
            &json!({ "motion": "coil", "times_s": [0.0] }),
        )
        .unwrap()
        .json();
    let f = &frame["frames"][0];
    let hx = 0.5 * (f["x_m"][0].as_f64().unwrap() + f["x_m"][1].as_f64().unwrap());
    let hy = 0.5 * (f["y_m"][0].as_f64().unwrap() + f["y_m"][1].as_f64().unwrap());
    let view = b.execute("return explorer.view();", json!([]));
    let g = |k: &str| view[k].as_f64().unwrap();
    let (px, py) = (
        g("w") / 2.0 + (hx - g("cx")) * g("scale"),
        g("h") / 2.0 - (hy - g("cy")) * g("scale"),
    );
    let canvas = b.find("#view");
    let (w, h, rgba) = decode_png(&b.element_screenshot(&canvas));
    assert_eq!((w as f64, h as f64), (g("w").round(), g("h").round()));
    let at = |x: i64, y: i64| {
        let i = ((y as usize) * w as usize + x as usize) * 4;
        &rgba[i..i + 4]
    };
    assert!(
        is_head_green(at(px.round() as i64, py.round() as i64)),
        "no head at ({px:.1}, {py:.1}): {:?}",
        at(px.round() as i64, py.round() as i64)
    );
    // The green pixels around it are centred on it.
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0.0);
    for y in (py as i64 - 80).max(0)..(py as i64 + 80).min(h as i64) {
        for x in (px as i64 - 80).max(0)..(px as i64 + 80).min(w as i64) {
            if is_head_green(at(x, y)) {
                sx += x as f64;
                sy += y as f64;
                n += 1.0;
            }
        }
    }
    assert!(n > 50.0, "only {n} head pixels");
    let (cx, cy) = (sx / n + 0.5, sy / n + 0.5);
    assert!(
        (cx - px).hypot(cy - py) < 3.0,
        "head drawn at ({cx:.1}, {cy:.1}), the API puts it at ({px:.1}, {py:.1})"
    );

    // 2. A new pitch gives a new termination time in the answers panel.
    let expected = api
        .post_json(
            "/api/collide",
            &json!({ "config": { "coil": { "pitch_m": 0.6 } } }),
        )
        .unwrap()
        .json();
    let t = expected["time_s"].as_f64().expect("pitch 0.6 terminates");
    let contest_t = 412.473838;
    assert!((t - contest_t).abs() > 1.0);
    let pitch = b.find(r#"input[data-key="coil.pitch_m"]"#);
    b.clear(&pitch);
    b.send_keys(&pitch, "0.6");
    let shown = b.wait_for(
        &format!(
            "const t = document.getElementById('ans-collide').textContent; return t.includes('T = {t:.6} s') && t;"
        ),
        Duration::from_secs(60),
    );
    assert!(shown.as_str().unwrap().contains("benches"), "{shown}");

    // 3. Dragging the scrubber moves the time label and the formation.
    let scrubber = b.find("#scrubber");
    let (_, _, sw, _) = b.rect(&scrubber);
    let span = b.execute("return explorer.state.info.span_s;", json!([]));
    let (from, to) = (span[0].as_f64().unwrap(), span[1].as_f64().unwrap());
    let value0 = b.execute(
        "return Number(document.getElementById('scrubber').value);",
        json!([]),
    );
    let x0 = -(sw / 2.0) as i64
        + 8
        + ((value0.as_f64().unwrap() - from) / (to - from) * (sw - 16.0)) as i64;
    let x1 = (sw / 4.0) as i64;
    b.drag(&scrubber, (x0, 0), (x1, 0));
    let fraction = (x1 as f64 + sw / 2.0 - 8.0) / (sw - 16.0);
    let expected_t = from + fraction * (to - from);
    let label_el = b.find("#time-label");
    let label = b.text(&label_el);
    let shown_t: f64 = label
        .trim_start_matches("t = ")
        .trim_end_matches(" s")
        .parse()
        .unwrap_or_else(|_| panic!("time label {label:?}"));
    assert!(
        (shown_t - expected_t).abs() < 0.03 * (to - from),
        "label {label:?}, expected about {expected_t:.2} s"
    );
    let value = b.execute(
        "return Number(document.getElementById('scrubber').value);",
        json!([]),
    );
    assert_eq!(format!("t = {:.2} s", value.as_f64().unwrap()), label);
    b.wait_for(
        "return explorer.state.frame && Math.abs(explorer.state.frame.time_s - explorer.state.time_s) < 1e-9;",
        Duration::from_secs(10),
    );

    // 4. Hover names the bench under the pointer; dragging pans, the wheel zooms.
    let head = b.execute(
        "const f = explorer.state.frame; return explorer.worldToScreen((f.x_m[0] + f.x_m[1]) / 2, (f.y_m[0] + f.y_m[1]) / 2);",
        json!([]),
    );
    let (cw, ch) = (g("w"), g("h"));
    let (hx, hy) = (
        head[0].as_f64().unwrap() - cw / 2.0,
        head[1].as_f64().unwrap() - ch / 2.0,
    );
    let origin = json!({ "element-6066-11e4-a52e-4f735466cecf": canvas });
    b.command(
        "POST",
        "/actions",
        Some(json!({ "actions": [{
            "type": "pointer", "id": "mouse", "parameters": { "pointerType": "mouse" },
            "actions": [
                { "type": "pointerMove", "duration": 0, "origin": origin, "x": hx as i64 - 10, "y": hy as i64 },
                { "type": "pointerMove", "duration": 100, "origin": origin, "x": hx as i64, "y": hy as i64 },
            ],
        }]})),
    );
    let tip = b.wait_for(
        "const t = document.getElementById('tooltip'); return !t.hidden && t.textContent;",
        Duration::from_secs(10),
    );
    assert!(tip.as_str().unwrap().starts_with("bench 1: 龙头"), "{tip}");
    let before = b.execute("return explorer.view();", json!([]));
    b.drag(&canvas, (-200, 100), (-100, 100));
    let after = b.execute("return explorer.view();", json!([]));
    let moved_m = before["cx"].as_f64().unwrap() - after["cx"].as_f64().unwrap();
    let expected_m = 100.0 / before["scale"].as_f64().unwrap();
    assert!(
        (moved_m - expected_m).abs() < 0.05 * expected_m,
        "panned {moved_m} m, expected {expected_m} m"
    );
    b.command(
        "POST",
        "/actions",
        Some(json!({ "actions": [{
            "type": "wheel", "id": "wheel",
            "actions": [{ "type": "scroll", "origin": origin, "x": 0, "y": 0, "deltaX": 0, "deltaY": -300 }],
        }]})),
    );
    let zoomed = b.execute("return explorer.view();", json!([]));
    assert!(zoomed["scale"].as_f64().unwrap() > 1.2 * after["scale"].as_f64().unwrap());

    // 5. The configuration downloads as TOML that `dragon --config` accepts unchanged.
    let toml = b.execute("return explorer.configToml();", json!([]));
    let config = dragon_io::Config::from_toml(toml.as_str().unwrap(), "download")
        .unwrap_or_else(|e| panic!("{e}\n{toml}"));
    assert_eq!(config.coil.pitch_m, 0.6);
    assert_eq!(config.dragon.benches, 223);

    // 6. A bad value: the server's message next to the field, the drawing unchanged.
    b.clear(&pitch);
    b.send_keys(&pitch, "-1");
    let msg = b.wait_for(
        r#"return document.querySelector('[data-msg="coil.pitch_m"]').textContent;"#,
        Duration::from_secs(10),
    );
    assert_eq!(
        msg,
        Value::from("coil.pitch_m: must be a finite positive number, got -1")
    );
    drop(b);
    let status = served.interrupt();
    assert!(status.success(), "dragon serve exited with {status}");
}
