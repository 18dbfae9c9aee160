//! The explorer in a real browser: Debian's chromium driven through chromedriver. The page
//! must draw the head where the API puts it, show the new termination time when the pitch
//! field changes, follow the scrubber, show the server's message next to a bad field, and
//! download a configuration that `dragon --config` accepts, and write the closest pair's
//! separation beside the benches, never on them. On a phone's width with no CJK system font
//! the page must still fit, keep that label inside the canvas and load its embedded CJK font.
//! Under `CI=true` a missing chromium or chromedriver fails the tests instead of skipping them.

mod serve_support;

use std::time::Duration;

use serde_json::{Value, json};
use serve_support::Served;
use serve_support::client::Client;
use serve_support::webdriver::{Browser, browser_or_skip, decode_png};

fn is_head_green(px: &[u8]) -> bool {
    px[1] > 150 && px[0] < 70 && px[2] < 110
}

#[test]
fn explorer_page_draws_follows_and_answers_in_chromium() {
    let Some((chromium, driver)) =
        browser_or_skip("explorer_page_draws_follows_and_answers_in_chromium")
    else {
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

    // The separation's label is off the benches and inside the canvas.
    assert_closest_label_clear(&mut b);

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

/// The closest pair's label box, as the page last drew it, lies inside the canvas and meets
/// no bench outline. Checked here on a 1 px grid of the box's points against each bench's
/// screen outline, independently of the page's own separating-axis test.
fn assert_closest_label_clear(b: &mut Browser) {
    let found = b.execute(
        r#"
        const box = explorer.closestLabel();
        if (!box) return { error: "no label drawn" };
        const f = explorer.state.frame, d = explorer.state.info.dragon;
        const { w, h } = explorer.view();
        const quads = [];
        for (let k = 0; k + 1 < f.x_m.length; k++) {
          let ax = f.x_m[k] - f.x_m[k + 1], ay = f.y_m[k] - f.y_m[k + 1];
          const len = Math.hypot(ax, ay); ax /= len; ay /= len;
          const o = d.hole_offset_m, hw = d.width_m / 2, nx = -ay, ny = ax;
          const F = [f.x_m[k] + ax * o, f.y_m[k] + ay * o], R = [f.x_m[k + 1] - ax * o, f.y_m[k + 1] - ay * o];
          quads.push([[F[0] + nx * hw, F[1] + ny * hw], [R[0] + nx * hw, R[1] + ny * hw],
                      [R[0] - nx * hw, R[1] - ny * hw], [F[0] - nx * hw, F[1] - ny * hw]]
                     .map(([x, y]) => explorer.worldToScreen(x, y)));
        }
        const inside = (q, x, y) => {
          let sign = 0;
          for (let i = 0; i < 4; i++) {
            const [x0, y0] = q[i], [x1, y1] = q[(i + 1) % 4];
            const c = Math.sign((x1 - x0) * (y - y0) - (y1 - y0) * (x - x0));
            if (c !== 0 && sign !== 0 && c !== sign) return false;
            if (c !== 0) sign = c;
          }
          return true;
        };
        let hits = 0;
        for (let y = box.y; y <= box.y + box.h; y += 1)
          for (let x = box.x; x <= box.x + box.w; x += 1)
            for (const q of quads) if (inside(q, x, y)) { hits++; break; }
        return { box, w, h, hits };
        "#,
        json!([]),
    );
    assert!(found.get("error").is_none(), "{found}");
    let g = |k: &str| found["box"][k].as_f64().unwrap();
    let (w, h) = (found["w"].as_f64().unwrap(), found["h"].as_f64().unwrap());
    assert!(
        g("x") >= 0.0 && g("y") >= 0.0 && g("x") + g("w") <= w && g("y") + g("h") <= h,
        "label {} outside the {w} × {h} canvas",
        found["box"]
    );
    assert_eq!(
        found["hits"].as_u64(),
        Some(0),
        "label {} lies on benches",
        found["box"]
    );
}

#[test]
fn explorer_on_a_phone_without_a_cjk_font_fits_and_draws_its_own_cjk_glyphs() {
    let Some((chromium, driver)) =
        browser_or_skip("explorer_on_a_phone_without_a_cjk_font_fits_and_draws_its_own_cjk_glyphs")
    else {
        return;
    };
    let fonts = tempfile::tempdir().expect("a fontconfig directory");
    let conf = serve_support::latin_only_fontconfig(fonts.path());
    let served = Served::start(&[]);
    let mut b = Browser::start_with_env(
        &chromium,
        &driver,
        390,
        844,
        &[("FONTCONFIG_FILE", conf.to_str().unwrap())],
    );
    b.goto(&served.url);
    b.wait_for(
        "return window.explorer && explorer.state.frame && explorer.state.frame.time_s === 0",
        Duration::from_secs(30),
    );
    b.execute_async(
        "const done = arguments[0]; requestAnimationFrame(() => requestAnimationFrame(() => done(true)));",
        json!([]),
    );

    // Nothing wider than the phone: no sideways scrolling, every control within the width.
    let widths = b.execute(
        r#"const wide = [...document.querySelectorAll('#toolbar > *, #panel, #canvas-wrap, #legend, #status-line')]
             .filter((e) => e.getBoundingClientRect().right > window.innerWidth + 0.5).map((e) => e.id || e.tagName);
           return { scroll: document.documentElement.scrollWidth, inner: window.innerWidth, wide };"#,
        json!([]),
    );
    assert!(
        widths["scroll"].as_f64() <= widths["inner"].as_f64(),
        "{widths}"
    );
    assert_eq!(widths["wide"], json!([]), "{widths}");
    assert_closest_label_clear(&mut b);

    // The title's and bench names' characters come from the embedded subset, which loads.
    let faces = b.execute_async(
        r#"const done = arguments[0];
           document.fonts.load('18px "WenQuanYi Micro Hei subset"', '板凳龙 龙头 第1节龙身 龙尾（后）')
             .then((fs) => done(fs.map((f) => [f.family, f.status])), (e) => done(String(e)));"#,
        json!([]),
    );
    assert_eq!(
        faces,
        json!([["WenQuanYi Micro Hei subset", "loaded"]]),
        "{faces}"
    );
    // Its glyphs are full-width ideographs: three of them span about three ems, where a
    // missing glyph's box would be about half as wide.
    let em_widths = b.execute(
        r#"const c = document.createElement('canvas').getContext('2d');
           c.font = '100px "WenQuanYi Micro Hei subset"';
           return c.measureText('板凳龙').width;"#,
        json!([]),
    );
    let width = em_widths.as_f64().unwrap();
    assert!(
        (280.0..=320.0).contains(&width),
        "板凳龙 is {width} px wide at 100 px"
    );
    drop(b);
    let status = served.interrupt();
    assert!(status.success(), "dragon serve exited with {status}");
}
