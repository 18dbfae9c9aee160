//! The explorer in a real browser: Debian's chromium driven through chromedriver. The page
//! must draw the head where the API puts it, show the new termination time when the pitch
//! field changes, follow the scrubber, show the server's message next to a bad field, and
//! download a configuration that `dragon --config` accepts, and write the closest pair's
//! separation beside the benches, never on them. On a phone's width with no CJK system font
//! the page must still fit, keep that label inside the canvas and load its embedded CJK font.
//! The route designer: a figure-eight built by clicking and typing must show `dragon
//! perform`'s length and contact windows (on the scrubber, to the pixel) and download a
//! `route.toml` that performs the same; a bad value marks its own card and leaves the last
//! valid path drawn; a reload with the URL fragment restores the route and the time; 20
//! changes in a second end showing the last route's answer; playing at the tempo plan's tempo
//! follows the plan's clock; a chain jump is marked on the scrubber at its time and at the
//! handle's place; the page says when the footprint with its clearance does not fit the hall;
//! a route file's `[venue]` is drawn: its walls, obstacles and door where the view puts them;
//! and `perform.json` and the floor-plan PDF downloaded are the API's answers; "fit to the
//! hall" loads the route fitted to the `[venue]` into the designer and says its margin.
//! At a desk's window (1400 × 900) and a phone's viewport (390 × 844) alike: the legend's
//! tick labels never overlap, whatever the scale; the status line and its contact text lie
//! off the canvas and + and - share a row; the segment numbers never overlap, fitted or
//! zoomed out; the status lines separate their parts; the tempo line says "longer" for a
//! plan longer than the constant speed's and "shorter" for a shorter one; and a card emptied
//! or holding a half-typed or out-of-range value asks the server nothing, is marked, and
//! leaves the last valid path drawn; and a tempo plan of 3 sections played shows the time
//! /api/tempo gives it, the current section's BPM with the bar and beat, and schedules a drum
//! click on every beat, 60 / BPM apart on the audio clock (to 1 ms) at 1×, accented every
//! `beats_per_bar` (and, with `DRAGON_SCREENSHOTS=docs`, writes docs/designer-desktop.png and
//! docs/designer-phone.png).
//! Under `CI=true` a missing chromium or chromedriver fails the tests instead of skipping them.

mod serve_support;

use std::time::Duration;

use serde_json::{Value, json};
use serve_support::Served;
use serve_support::client::Client;
use serve_support::designer::{
    DesignerPage, FIGURE_EIGHT_TOML, Rect, SIZES, api_log, first_overlap, log_api_requests,
    next_frames, open_page, rects, retype, wait_for_current_perform,
};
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
    b.phone_viewport(390, 844);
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
    assert_eq!(widths["inner"], json!(390), "{widths}");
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

// ---- the route designer ---------------------------------------------------------------------

/// `dragon perform --route FILE --json` on this route file's text, without its `files`.
fn perform_cli(route_toml: &str) -> Value {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("route.toml");
    std::fs::write(&path, route_toml).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_dragon"))
        .args(["perform", "--json", "--route", path.to_str().unwrap()])
        .current_dir(dir.path())
        .output()
        .expect("dragon perform runs");
    assert!(
        out.status.success(),
        "dragon perform --route: {}\n{route_toml}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    doc.as_object_mut().unwrap().remove("files");
    doc
}

/// Every number of a document as an f64, so that 16 and 16.0 compare equal.
fn as_floats(v: &Value) -> Value {
    match v {
        Value::Number(n) => json!(n.as_f64().unwrap()),
        Value::Array(a) => Value::Array(a.iter().map(as_floats).collect()),
        Value::Object(o) => {
            Value::Object(o.iter().map(|(k, v)| (k.clone(), as_floats(v))).collect())
        }
        other => other.clone(),
    }
}

#[test]
fn designer_builds_a_figure_eight_by_clicking_and_typing_and_matches_perform() {
    let Some(mut page) = DesignerPage::open(
        "designer_builds_a_figure_eight_by_clicking_and_typing_and_matches_perform",
    ) else {
        return;
    };
    let b = &mut page.b;

    // Clear the starting route's cards, then build the figure by hand.
    while b.execute(
        "return document.querySelectorAll('.seg-card').length;",
        json!([]),
    ) != json!(0)
    {
        let remove = b.find(r#".seg-card[data-index="0"] button[data-act="remove"]"#);
        b.click(&remove);
    }
    retype(b, "#route-heading_deg", "45");
    retype(b, "#route-clock_segment", "1");
    for (k, kind, values) in [
        (1, "line", vec![("length_m", "16")]),
        (2, "arc", vec![("radius_m", "8"), ("angle_deg", "270")]),
        (3, "line", vec![("length_m", "16")]),
        (4, "arc", vec![("radius_m", "8"), ("angle_deg", "270")]),
    ] {
        let add = b.find(&format!(r#"button[data-add="{kind}"]"#));
        b.click(&add);
        for (field, text) in values {
            retype(b, &format!("#seg-{k}-{field}"), text);
        }
    }
    let right = b.find(r##"#seg-4-turn option[value="right"]"##);
    b.click(&right);
    let table = b.execute("return explorer.designer.table();", json!([]));
    assert_eq!(table["segment"].as_array().unwrap().len(), 4, "{table}");
    assert_eq!(table["segment"][3]["turn"], json!("right"), "{table}");

    let expected = perform_cli(FIGURE_EIGHT_TOML);
    let shown = wait_for_current_perform(b);

    // The length label is perform's length_m.
    let label_el = b.find("#route-length");
    let label = b.text(&label_el);
    let length: f64 = label
        .trim_start_matches("length ")
        .split(" m")
        .next()
        .unwrap()
        .parse()
        .unwrap_or_else(|_| panic!("length label {label:?}"));
    let want = expected["length_m"].as_f64().unwrap();
    assert!(
        (length - want).abs() <= 1e-9,
        "label {label:?}, perform {want}"
    );
    assert_eq!(shown["length_m"], expected["length_m"]);
    assert_eq!(shown["contacts"], expected["contacts"]);

    // The contact windows on the scrubber start and end at perform's times, to the pixel.
    let windows = expected["contacts"].as_array().unwrap();
    assert!(
        !windows.is_empty(),
        "the 223-bench dragon meets itself on this figure"
    );
    let span = b.execute("return explorer.state.info.span_s;", json!([]));
    for k in 0..2 {
        assert!((span[k].as_f64().unwrap() - expected["time_s"][k].as_f64().unwrap()).abs() < 1e-9);
    }
    let (from, to) = (
        expected["time_s"][0].as_f64().unwrap(),
        expected["time_s"][1].as_f64().unwrap(),
    );
    let scrubber = b.find("#scrubber");
    let (sx, _, sw, _) = b.rect(&scrubber);
    let at = |t: f64| sx + 8.0 + (t - from) / (to - from) * (sw - 16.0);
    let drawn = b.execute(
        "return [...document.querySelectorAll('.contact-span')].map((e) => { const r = e.getBoundingClientRect(); return [r.left, r.right]; });",
        json!([]),
    );
    let drawn = drawn.as_array().unwrap();
    assert_eq!(drawn.len(), windows.len());
    for (w, d) in windows.iter().zip(drawn) {
        let (a, z) = (
            at(w["from_s"].as_f64().unwrap()),
            at(w["to_s"].as_f64().unwrap()).max(at(w["from_s"].as_f64().unwrap()) + 1.0),
        );
        let (left, right) = (d[0].as_f64().unwrap(), d[1].as_f64().unwrap());
        assert!(
            (left - a).abs() <= 1.0 && (right - z).abs() <= 1.0,
            "window {w}: drawn {left}..{right}, expected {a}..{z}"
        );
    }

    // The downloaded route.toml gives the same perform document through the CLI.
    let button = b.find("#dl-route");
    b.click(&button);
    let file = b.wait_for(
        "const d = explorer.downloads.filter((d) => d.name === 'route.toml'); return d.length && d[d.length - 1].text;",
        Duration::from_secs(10),
    );
    let downloaded = perform_cli(file.as_str().unwrap());
    assert_eq!(
        downloaded,
        expected,
        "route.toml:\n{}",
        file.as_str().unwrap()
    );
    // The page's own answer is the same document (its numbers read back through JavaScript,
    // where 16 and 16.0 are one number).
    let mut answer = shown.clone();
    answer.as_object_mut().unwrap().remove("files");
    assert_eq!(as_floats(&answer), as_floats(&expected));
    page.close();
}

#[test]
fn designer_marks_a_bad_value_on_its_card_and_keeps_the_last_valid_path() {
    let Some(mut page) =
        DesignerPage::open("designer_marks_a_bad_value_on_its_card_and_keeps_the_last_valid_path")
    else {
        return;
    };
    page.load_figure_eight();
    let (b, api) = (&mut page.b, &mut page.api);
    let valid = b.wait_for(
        "const s = explorer.state; return s.drawnPreview && s.drawnPreview.segments.length === 4 && s.drawnPreview;",
        Duration::from_secs(30),
    );
    retype(b, "#seg-2-radius_m", "-3");
    let msg = b.wait_for(
        r#"const m = document.querySelector('.seg-card[data-index="1"] [data-msg="route.segment[2]"]'); return m && m.textContent;"#,
        Duration::from_secs(10),
    );
    let route = b.execute("return explorer.designer.table();", json!([]));
    let refused = api
        .post_json("/api/route", &json!({ "route": route }))
        .unwrap();
    assert_eq!(refused.status, 400);
    let refused = refused.json();
    assert_eq!(msg, refused["error"]);
    assert_eq!(refused["key"], json!("route.segment[2].radius_m"));
    let marks = b.execute(
        r#"return [...document.querySelectorAll('.seg-card.invalid')].map((c) => c.dataset.index)
             .concat([...document.querySelectorAll('.seg-card input.invalid')].map((i) => i.id));"#,
        json!([]),
    );
    assert_eq!(marks, json!(["1", "seg-2-radius_m"]));
    // Let a few frames draw: the path drawn is still the last valid one.
    b.execute_async(
        "const done = arguments[0]; requestAnimationFrame(() => requestAnimationFrame(() => done(true)));",
        json!([]),
    );
    let drawn = b.execute("return explorer.state.drawnPreview;", json!([]));
    assert_eq!(drawn, valid);
    // Fixing the value clears the mark and draws the new route.
    retype(b, "#seg-2-radius_m", "6");
    b.wait_for(
        "return !document.querySelector('.seg-card.invalid') && Math.abs(explorer.state.drawnPreview.segments[1].length_m - 6 * 1.5 * Math.PI) < 1e-9;",
        Duration::from_secs(10),
    );
    page.close();
}

#[test]
fn designer_reload_with_the_url_fragment_restores_the_route_and_the_time() {
    let Some(mut page) =
        DesignerPage::open("designer_reload_with_the_url_fragment_restores_the_route_and_the_time")
    else {
        return;
    };
    let b = &mut page.b;
    b.execute("explorer.loadExample('built-in:circle-parade');", json!([]));
    wait_for_current_perform(b);
    retype(b, "#seg-2-radius_m", "18.5");
    wait_for_current_perform(b);
    b.execute("explorer.setTime(42.5);", json!([]));
    let url = b.wait_for(
        "return explorer.state.frame.time_s === 42.5 && location.hash.length > 10 && location.href;",
        Duration::from_secs(10),
    );
    // The fragment follows within a fraction of a second.
    std::thread::sleep(Duration::from_millis(800));
    let url = b
        .execute("return location.href;", json!([]))
        .as_str()
        .map(String::from)
        .unwrap_or_else(|| url.to_string());
    let before = b.execute("return explorer.designer.table();", json!([]));
    b.goto("about:blank");
    open_page(b, &url);
    let after = b.wait_for(
        "const s = explorer.state; return s.frame.time_s === 42.5 && s.motion === 'route' && explorer.designer.table();",
        Duration::from_secs(30),
    );
    assert_eq!(after, before);
    assert_eq!(after["segment"][1]["radius_m"], json!(18.5));
    let time_label = b.find("#time-label");
    assert_eq!(b.text(&time_label), "t = 42.50 s");
    page.close();
}

#[test]
fn designer_typing_fast_ends_showing_the_last_route_s_answer() {
    let Some(mut page) =
        DesignerPage::open("designer_typing_fast_ends_showing_the_last_route_s_answer")
    else {
        return;
    };
    page.load_figure_eight();
    let (b, api) = (&mut page.b, &mut page.api);
    // 20 changes in one second, each an input event on the first card's length, 50 ms apart
    // (typed through WebDriver they would take longer than a second on a loaded machine).
    let typed = b.execute_async(
        r#"const done = arguments[0];
           const input = document.getElementById('seg-1-length_m');
           const t0 = performance.now();
           let k = 0;
           const timer = setInterval(() => {
             input.value = String(10 + k);
             input.dispatchEvent(new Event('input', { bubbles: true }));
             if (++k === 20) { clearInterval(timer); done(performance.now() - t0); }
           }, 50);"#,
        json!([]),
    );
    eprintln!("20 changes in {typed} ms");
    let last = b.execute("return explorer.designer.table();", json!([]));
    assert_eq!(last["segment"][0]["length_m"], json!(29));
    let shown = wait_for_current_perform(b);
    let expected = api
        .post_json("/api/perform", &json!({ "config": { "route": last } }))
        .unwrap()
        .json();
    assert_eq!(shown["length_m"], expected["length_m"]);
    assert_eq!(shown["contacts"], expected["contacts"]);
    // Nothing older arrives afterwards.
    std::thread::sleep(Duration::from_secs(2));
    let still = b.execute(
        "return [document.getElementById('perform-summary').dataset.route === JSON.stringify(explorer.designer.table()), explorer.state.perform.value.length_m, explorer.state.preview.length_m];",
        json!([]),
    );
    assert_eq!(still[0], json!(true));
    assert_eq!(still[1], expected["length_m"]);
    assert_eq!(still[2], expected["length_m"]);
    page.close();
}

/// The linear interpolation of `ys` over the increasing `xs` at `x`, clamped at the ends:
/// how the page reads the tempo plan between its stations.
fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len();
    if x <= xs[0] {
        return ys[0];
    }
    if x >= xs[n - 1] {
        return ys[n - 1];
    }
    let hi = xs.partition_point(|&v| v <= x);
    let lo = hi - 1;
    let f = (x - xs[lo]) / (xs[hi] - xs[lo]);
    ys[lo] + f * (ys[hi] - ys[lo])
}

#[test]
fn designer_plays_at_the_tempo_plan_s_tempo() {
    let Some(mut page) = DesignerPage::open("designer_plays_at_the_tempo_plan_s_tempo") else {
        return;
    };
    page.load_route_toml(&format!("[dragon]\nbenches = 40\n\n{FIGURE_EIGHT_TOML}"));
    let (b, api) = (&mut page.b, &mut page.api);
    let config = b.execute("return explorer.state.config;", json!([]));
    let plan = api
        .post_json("/api/tempo", &json!({ "config": config }))
        .unwrap()
        .json();
    let tick = b.find("#tempo-play");
    b.click(&tick);
    let msg = b.wait_for(
        "return explorer.state.tempo && document.getElementById('tempo-msg').textContent;",
        Duration::from_secs(120),
    );
    let msg = msg.as_str().unwrap();
    assert!(
        msg.starts_with(&format!(
            "tempo plan: {:.1} s instead of {:.1} s",
            plan["time_s"].as_f64().unwrap(),
            plan["constant"]["time_s"].as_f64().unwrap()
        )),
        "{msg}"
    );
    b.execute(
        "explorer.setTime(explorer.state.info.span_s[0]); explorer.setPlaying(true);",
        json!([]),
    );
    b.wait_for(
        "return explorer.state.planTime_s > 2 && explorer.state.planTime_s;",
        Duration::from_secs(60),
    );
    let r = b.execute(
        "explorer.setPlaying(false); const s = explorer.state;
         return { plan_s: s.planTime_s, time_s: s.time_s, from_s: s.info.span_s[0], v: s.info.head_speed_m_s,
                  label: document.getElementById('tempo-label').textContent };",
        json!([]),
    );
    // The clock played is the plan's: the head is where the plan has it at the plan's time,
    // placed on the constant-speed clock the formations are computed on.
    let profile = plan["profile"].as_array().unwrap();
    let column = |key: &str| -> Vec<f64> {
        profile
            .iter()
            .map(|row| row[key].as_f64().unwrap())
            .collect()
    };
    let (times, stations, speeds) = (
        column("time_s"),
        column("station_m"),
        column("head_speed_m_s"),
    );
    let plan_s = r["plan_s"].as_f64().unwrap();
    let station = interpolate(&times, &stations, plan_s);
    let want_s = r["from_s"].as_f64().unwrap()
        + (station - plan["span_m"][0].as_f64().unwrap()) / r["v"].as_f64().unwrap();
    let time_s = r["time_s"].as_f64().unwrap();
    assert!(
        (time_s - want_s).abs() <= 1e-9 * want_s.abs().max(1.0),
        "played to t = {time_s} s at plan time {plan_s} s; the plan puts the head there at t = {want_s} s"
    );
    assert_eq!(
        r["label"],
        json!(format!(
            "plan t = {plan_s:.2} s, head {:.3} m/s",
            interpolate(&times, &speeds, plan_s)
        ))
    );
    // Paused, the formation drawn is the one at the time the clock stopped at.
    b.wait_for(
        "const s = explorer.state; return s.frame && s.frame.time_s === s.time_s;",
        Duration::from_secs(10),
    );
    page.close();
}

/// A hairpin the chain cannot follow: 40 m, a half turn of 0.2 m radius, 40 m back.
const HAIRPIN_TOML: &str = r#"[dragon]
benches = 20

[route]

[[route.segment]]
kind = "line"
length_m = 40

[[route.segment]]
kind = "arc"
radius_m = 0.2
angle_deg = 180
turn = "left"

[[route.segment]]
kind = "line"
length_m = 40
"#;

#[test]
fn designer_marks_the_chain_jump_on_the_scrubber_and_the_handle_on_the_route() {
    let Some(mut page) = DesignerPage::open(
        "designer_marks_the_chain_jump_on_the_scrubber_and_the_handle_on_the_route",
    ) else {
        return;
    };
    let shown = page.load_route_toml(HAIRPIN_TOML);
    let (b, api) = (&mut page.b, &mut page.api);
    let config = b.execute("return explorer.state.config;", json!([]));
    let expected = api
        .post_json("/api/perform", &json!({ "config": config }))
        .unwrap()
        .json();
    let jump = &expected["chain_jump"];
    assert!(jump.is_object(), "{expected}");
    assert_eq!(shown["chain_jump"], *jump);
    let (jump_s, handle) = (
        jump["time_s"].as_f64().unwrap(),
        jump["handle"].as_u64().unwrap() as usize,
    );
    let summary = b.find("#perform-summary");
    let text = b.text(&summary);
    assert!(
        text.contains(&format!(
            "the chain cannot follow at t = {jump_s:.3} s (handle {handle})"
        )),
        "{text}"
    );
    // The mark stands on the scrubber at the jump's time, to the pixel.
    let (from, to) = (
        expected["time_s"][0].as_f64().unwrap(),
        expected["time_s"][1].as_f64().unwrap(),
    );
    let scrubber = b.find("#scrubber");
    let (sx, _, sw, _) = b.rect(&scrubber);
    let mark = b.find(".jump-mark");
    let (mx, _, mw, _) = b.rect(&mark);
    let want = sx + 8.0 + (jump_s - from) / (to - from) * (sw - 16.0);
    assert!(
        (mx + mw / 2.0 - want).abs() <= 1.0,
        "mark centred at {} px, the jump at {want} px",
        mx + mw / 2.0
    );
    // Clicking it shows the dragon a moment before the jump, with the handle marked where
    // the formation puts it then.
    b.click(&mark);
    let before_s = jump_s - 0.05;
    let point = b.wait_for(
        &format!(
            "const s = explorer.state; return s.frame && s.frame.time_s === {before_s:?} && s.jumpPoint;"
        ),
        Duration::from_secs(20),
    );
    let formation = api
        .post_json(
            "/api/formation",
            &json!({ "config": config, "motion": "route", "times_s": [before_s] }),
        )
        .unwrap()
        .json();
    let frame = &formation["frames"][0];
    assert_eq!(
        as_floats(&point),
        as_floats(&json!([frame["x_m"][handle], frame["y_m"][handle]]))
    );
    page.close();
}

#[test]
fn designer_says_when_the_footprint_with_its_clearance_does_not_fit_the_hall() {
    let Some(mut page) = DesignerPage::open(
        "designer_says_when_the_footprint_with_its_clearance_does_not_fit_the_hall",
    ) else {
        return;
    };
    let shown = page.load_figure_eight();
    let b = &mut page.b;
    let f = &shown["footprint"];
    let width = f["max_x_m"].as_f64().unwrap() - f["min_x_m"].as_f64().unwrap();
    let depth = f["max_y_m"].as_f64().unwrap() - f["min_y_m"].as_f64().unwrap();
    // A hall half a metre wider and deeper than the footprint: it fits with no clearance,
    // not with a metre's all round.
    let (hall_w, hall_d) = ((width + 0.5).round(), (depth + 0.5).round());
    let set = |b: &mut Browser, id: &str, value: f64| {
        b.execute(
            "const e = document.getElementById(arguments[0]); e.value = String(arguments[1]); e.dispatchEvent(new Event('input'));",
            json!([id, value]),
        );
    };
    set(b, "venue-width", hall_w);
    set(b, "venue-depth", hall_d);
    set(b, "venue-clearance", 1.0);
    let msg = b.find("#venue-msg");
    let text = b.text(&msg);
    assert_eq!(
        text,
        format!(
            "does not fit: the footprint with 1 m clearance is {:.2} × {:.2} m, the hall {hall_w} × {hall_d} m",
            width + 2.0,
            depth + 2.0
        )
    );
    set(b, "venue-clearance", 0.0);
    let text = b.text(&msg);
    assert_eq!(
        text,
        format!(
            "fits: the footprint with 0 m clearance is {width:.2} × {depth:.2} m in the {hall_w} × {hall_d} m hall"
        )
    );
    page.close();
}

/// The hall of `docs/venue.md`: 24 m × 18 m, a pillar, a stage along the north wall and a door
/// in the south wall.
const HALL_TOML: &str = include_str!("../../../routes/hall.toml");

#[test]
fn designer_draws_the_venue_s_walls_obstacles_and_door() {
    let Some(mut page) = DesignerPage::open("designer_draws_the_venue_s_walls_obstacles_and_door")
    else {
        return;
    };
    let shown = page.load_route_toml(HALL_TOML);
    let b = &mut page.b;
    assert_eq!(
        b.execute("return explorer.state.config.venue.width_m;", json!([]))
            .as_f64(),
        Some(24.0)
    );
    next_frames(b);
    let hall = b.execute("return explorer.hall();", json!([]));
    assert!(hall.is_object(), "no hall drawn: {hall}");
    let to_screen = |b: &mut Browser, x: f64, y: f64| -> (f64, f64) {
        let p = b.execute(
            "return explorer.worldToScreen(arguments[0], arguments[1]);",
            json!([x, y]),
        );
        (p[0].as_f64().unwrap(), p[1].as_f64().unwrap())
    };
    let scale = b
        .execute("return explorer.view().scale;", json!([]))
        .as_f64()
        .unwrap();
    let near = |a: f64, b: f64| (a - b).abs() < 1e-6;
    let g = |v: &Value, k: &str| v[k].as_f64().unwrap();
    // The walls, the pillar, the stage and the door where the view puts the hall's own
    // coordinates.
    let (wx, wy) = to_screen(b, 0.0, 18.0);
    let walls = &hall["walls"];
    assert!(
        near(g(walls, "x"), wx)
            && near(g(walls, "y"), wy)
            && near(g(walls, "w"), 24.0 * scale)
            && near(g(walls, "h"), 18.0 * scale),
        "walls {walls}, the view puts (0, 18) at ({wx}, {wy}), {scale} px/m"
    );
    let obstacles = hall["obstacles"].as_array().unwrap();
    assert_eq!(obstacles.len(), 2, "{hall}");
    let (px, py) = to_screen(b, 12.0, 4.5);
    let pillar = &obstacles[0];
    assert_eq!(pillar["kind"], "circle");
    assert!(
        near(g(pillar, "x"), px) && near(g(pillar, "y"), py) && near(g(pillar, "r"), 0.3 * scale),
        "pillar {pillar}"
    );
    let stage = &obstacles[1];
    assert_eq!(stage["kind"], "rect");
    assert!(
        near(g(stage, "x"), wx)
            && near(g(stage, "y"), wy)
            && near(g(stage, "w"), 24.0 * scale)
            && near(g(stage, "h"), 2.0 * scale),
        "stage {stage}"
    );
    let door = &hall["entrance"];
    let ((ax, ay), (bx, by)) = (to_screen(b, 10.5, 0.0), to_screen(b, 13.5, 0.0));
    assert!(
        near(g(door, "x0"), ax)
            && near(g(door, "y0"), ay)
            && near(g(door, "x1"), bx)
            && near(g(door, "y1"), by),
        "door {door}"
    );
    // The pixels there: the obstacles' grey, the door's amber, the walls' near-black, the
    // floor's cream inside the walls and white outside them.
    let canvas = b.find("#view");
    let (w, h, rgba) = decode_png(&b.element_screenshot(&canvas));
    let at = |x: f64, y: f64| -> [u8; 3] {
        let (x, y) = (x.floor() as usize, y.floor() as usize);
        assert!(
            x < w as usize && y < h as usize,
            "({x}, {y}) off the {w} × {h} canvas"
        );
        let i = (y * w as usize + x) * 4;
        [rgba[i], rgba[i + 1], rgba[i + 2]]
    };
    let is = |px: [u8; 3], rgb: [u8; 3]| px.iter().zip(rgb).all(|(&a, b)| a.abs_diff(b) <= 8);
    const OBSTACLE: [u8; 3] = [0xa0, 0xae, 0xc0];
    const DOOR: [u8; 3] = [0xd6, 0x9e, 0x2e];
    const FLOOR: [u8; 3] = [0xf7, 0xf5, 0xef];
    const WHITE: [u8; 3] = [0xff, 0xff, 0xff];
    let pillar_px = at(px, py);
    assert!(
        is(pillar_px, OBSTACLE),
        "the pillar's middle is {pillar_px:?}"
    );
    let (sx, sy) = to_screen(b, 18.0, 17.0);
    assert!(is(at(sx, sy), OBSTACLE), "the stage is {:?}", at(sx, sy));
    let (dx, dy) = to_screen(b, 12.0, 0.0);
    assert!(
        is(at(dx, dy), DOOR),
        "the door's middle is {:?}",
        at(dx, dy)
    );
    // Along the west, east and south walls (a segment number may lie over one spot).
    let mut dark = Vec::new();
    for (x, y) in [
        (0.0, 3.0),
        (0.0, 9.0),
        (0.0, 13.0),
        (24.0, 3.0),
        (24.0, 9.0),
        (24.0, 13.0),
        (4.0, 0.0),
        (20.0, 0.0),
    ] {
        let (ex, ey) = to_screen(b, x, y);
        let wall = at(ex, ey);
        dark.push((x, y, wall, wall.iter().all(|&c| c < 60)));
    }
    assert!(
        dark.iter().filter(|d| d.3).count() >= dark.len() - 1,
        "the walls are not drawn: {dark:?}"
    );
    let (fx, fy) = to_screen(b, 22.6, 1.6);
    assert!(is(at(fx, fy), FLOOR), "the floor is {:?}", at(fx, fy));
    let (ox, oy) = to_screen(b, -0.6, 9.0);
    assert!(
        is(at(ox, oy), WHITE),
        "outside the walls is {:?}",
        at(ox, oy)
    );
    // The performance of the route is the one the page checks, with its hall.
    assert!(shown["footprint"].is_object(), "{shown}");
    page.close();
}

#[test]
fn designer_fits_the_route_to_the_hall_and_loads_the_fitted_route() {
    let Some(mut page) =
        DesignerPage::open("designer_fits_the_route_to_the_hall_and_loads_the_fitted_route")
    else {
        return;
    };
    // No hall, no button.
    let hidden = "return document.getElementById('fit-hall-row').hidden;";
    assert_eq!(page.b.execute(hidden, json!([])), json!(true));
    page.load_route_toml(HALL_TOML);
    let b = &mut page.b;
    b.wait_for(
        "return !document.getElementById('fit-hall-row').hidden;",
        Duration::from_secs(30),
    );
    let before = b.execute("return explorer.designer.table();", json!([]));
    let button = b.find("#fit-hall");
    b.click(&button);
    b.wait_for(
        "const m = document.getElementById('fit-hall-msg'); return m.classList.contains('ok') || (m.textContent && !m.classList.contains('note'));",
        Duration::from_secs(180),
    );
    let doc = b.execute("return explorer.hallFit();", json!([]));
    assert_eq!(doc["fits"], true, "{doc}");
    let msg = b.find("#fit-hall-msg");
    let text = b.text(&msg);
    let margin = doc["margin_m"].as_f64().unwrap();
    assert!(
        text.starts_with("fitted to the 24 × 18 m hall: scale ")
            && text.ends_with(&format!("margin {margin:.3} m")),
        "{text}"
    );
    // The fitted route is the designer's now: its lanes scaled, it starts where the fit
    // placed it, and the page performs it with the fit's margin in the hall.
    let shown = wait_for_current_perform(b);
    let after = b.execute("return explorer.designer.table();", json!([]));
    let scale = doc["scale"].as_f64().unwrap();
    let lane = |r: &Value| r["segment"][0]["length_m"].as_f64().unwrap();
    assert!(
        (lane(&after) - scale * lane(&before)).abs() < 1e-9,
        "{before} → {after}"
    );
    assert_ne!(after["start"], before["start"]);
    assert_eq!(
        b.execute("return explorer.state.config.venue.width_m;", json!([]))
            .as_f64(),
        Some(24.0)
    );
    let performed = shown["venue"]["margin_m"].as_f64().unwrap_or(f64::NAN);
    assert!(
        (performed - margin).abs() < 1e-9,
        "the page performs the fitted route with margin {performed}, the fit said {margin}: {}",
        shown["venue"]
    );
    page.close();
}

#[test]
fn designer_downloads_perform_json_and_the_floor_plan_pdf_of_the_route_shown() {
    let Some(mut page) = DesignerPage::open(
        "designer_downloads_perform_json_and_the_floor_plan_pdf_of_the_route_shown",
    ) else {
        return;
    };
    let shown = page.load_figure_eight();
    let (b, api) = (&mut page.b, &mut page.api);
    let config = b.execute("return explorer.state.config;", json!([]));
    // perform.json is the performance shown, which is the API's for the route.
    let button = b.find("#dl-perform");
    b.click(&button);
    let text = b.wait_for(
        "const d = explorer.downloads.filter((d) => d.name === 'perform.json'); return d.length && d[d.length - 1].text;",
        Duration::from_secs(10),
    );
    let file: Value = serde_json::from_str(text.as_str().unwrap()).unwrap();
    assert_eq!(file, shown);
    let expected = api
        .post_json("/api/perform", &json!({ "config": config }))
        .unwrap()
        .json();
    assert_eq!(as_floats(&file), as_floats(&expected));
    // The floor plan is the PDF the API draws for the same configuration, byte for byte.
    let button = b.find("#dl-floor-plan");
    b.click(&button);
    b.script_timeout(90_000);
    let base64 = b.execute_async(
        "const done = arguments[0];
         (function poll() {
           const d = explorer.downloads.filter((d) => d.name === 'floor-plan.pdf');
           if (!d.length) { setTimeout(poll, 100); return; }
           const reader = new FileReader();
           reader.onload = () => done(reader.result.split(',')[1]);
           reader.readAsDataURL(d[d.length - 1].blob);
         })();",
        json!([]),
    );
    let pdf = serve_support::webdriver::base64_decode(base64.as_str().unwrap());
    assert!(pdf.starts_with(b"%PDF-"), "{:?}", &pdf[..pdf.len().min(16)]);
    let want = api
        .post_json("/api/floor-plan", &json!({ "config": config }))
        .unwrap();
    assert_eq!(want.status, 200);
    assert!(
        pdf == want.body,
        "the page's floor-plan.pdf ({} bytes) is not the API's ({} bytes)",
        pdf.len(),
        want.body.len()
    );
    page.close();
}

// ---- the designer at a desk's size and at a phone's -----------------------------------------

/// Legend scales to force, as (head speed, the formation's speeds): the one a user saw
/// ("0.99850.9992": a small spread below the head, a large one above), the mirror of it, a
/// scale all on one side of the head, a spread of 1e-6 with eight-decimal labels, and more
/// (each spread above the 1e-6 of the head speed under which the page draws no scale).
const LEGEND_SCALES: [(f64, &[f64]); 7] = [
    (1.0, &[0.9985, 1.015]),
    (1.2, &[1.1985, 1.2001]),
    (0.8, &[0.79999, 1.3]),
    (1.5, &[0.6, 1.5]),
    (0.3, &[0.2999996, 0.3000005]),
    (0.5, &[0.05, 0.5001]),
    (2.0, &[1.9999, 2.0, 2.0002]),
];

#[test]
fn designer_legend_ticks_never_overlap_at_a_desk_or_on_a_phone() {
    for (w, h) in SIZES {
        let Some(mut page) = DesignerPage::open_sized(
            "designer_legend_ticks_never_overlap_at_a_desk_or_on_a_phone",
            w,
            h,
        ) else {
            return;
        };
        let b = &mut page.b;
        next_frames(b);
        let ticks = rects(b, "#legend-ticks span");
        assert!(ticks.len() >= 2, "{w}×{h}: ticks {ticks:?}");
        assert_eq!(first_overlap(&ticks), None, "{w}×{h}: the page's own scale");
        // The same module instance as the page's (one per URL), so its scale is the page's.
        for (v, speeds) in LEGEND_SCALES {
            b.execute_async(
                "const done = arguments[arguments.length - 1];
                 import('/colours.js').then((m) => { m.updateScale(arguments[0], arguments[1]); done(true); });",
                json!([v, speeds]),
            );
            let mut ticks = rects(b, "#legend-ticks span");
            let what = format!("{w}×{h}, head {v} m/s, speeds {speeds:?}");
            assert!(ticks.len() >= 2, "{what}: ticks {ticks:?}");
            assert_eq!(first_overlap(&ticks), None, "{what}: ticks overlap");
            // The ticks stay inside the legend's box, and the outer two state the scale's
            // ends: at or beyond the slowest and the fastest speed.
            let legend = rects(b, "#legend")[0].1;
            for (text, r) in &ticks {
                assert!(
                    r.left >= legend.left - 0.5 && r.right <= legend.right + 0.5,
                    "{what}: tick {text:?} {r:?} outside the legend {legend:?}"
                );
            }
            ticks.sort_by(|a, b| a.1.left.total_cmp(&b.1.left));
            let value = |t: &str| -> f64 {
                t.parse()
                    .unwrap_or_else(|_| panic!("{what}: tick {t:?} is not a number"))
            };
            let (lo, hi) = (value(&ticks[0].0), value(&ticks[ticks.len() - 1].0));
            let (slow, fast) = (
                speeds.iter().copied().fold(v, f64::min),
                speeds.iter().copied().fold(v, f64::max),
            );
            assert!(
                lo <= slow + 1e-12 && hi >= fast - 1e-12,
                "{what}: ticks {ticks:?}"
            );
            let values: Vec<f64> = ticks.iter().map(|(t, _)| value(t)).collect();
            assert!(
                values.windows(2).all(|p| p[0] < p[1]),
                "{what}: ticks not increasing left to right: {values:?}"
            );
        }
        page.close();
    }
}

/// The time in the middle of the first contact window of the performance shown.
fn in_first_contact(shown: &Value) -> f64 {
    let c = &shown["contacts"][0];
    0.5 * (c["from_s"].as_f64().unwrap() + c["to_s"].as_f64().unwrap())
}

#[test]
fn designer_contact_text_stays_off_the_canvas_and_zoom_buttons_share_a_row_at_a_desk_or_on_a_phone()
{
    for (w, h) in SIZES {
        let Some(mut page) = DesignerPage::open_sized(
            "designer_contact_text_stays_off_the_canvas_and_zoom_buttons_share_a_row_at_a_desk_or_on_a_phone",
            w,
            h,
        ) else {
            return;
        };
        let shown = page.load_figure_eight();
        let b = &mut page.b;
        b.execute(
            "explorer.setTime(arguments[0]);",
            json!([in_first_contact(&shown)]),
        );
        b.wait_for(
            "return document.getElementById('contact-label').textContent.startsWith('CONTACT');",
            Duration::from_secs(20),
        );
        next_frames(b);
        let check = |b: &mut Browser, what: &str| {
            let inner = b
                .execute("return window.innerWidth;", json!([]))
                .as_f64()
                .unwrap();
            // + and - on one row, whatever the toolbar's wrapping.
            let tops = b.execute(
                "return ['zoom-in', 'zoom-out'].map((id) => { const e = document.getElementById(id);
                   return [e.offsetTop, e.getBoundingClientRect().top]; });",
                json!([]),
            );
            assert_eq!(
                tops[0], tops[1],
                "{w}×{h} {what}: + and - on different rows"
            );
            let canvas = rects(b, "#view")[0].1;
            assert!(
                canvas.height() >= 200.0 && canvas.width() >= inner - 400.0,
                "{w}×{h} {what}: the canvas is only {canvas:?}"
            );
            for css in ["#status-line", "#contact-label", "#closest-label"] {
                let (text, r) = rects(b, css)[0].clone();
                assert!(r.height() > 0.0, "{w}×{h} {what}: {css} not shown");
                assert!(
                    !r.meets(&canvas),
                    "{w}×{h} {what}: {css} {r:?} covers the canvas {canvas:?}: {text:?}"
                );
                assert!(
                    r.left >= 0.0 && r.right <= inner + 0.5,
                    "{w}×{h} {what}: {css} {r:?} outside the {inner} px window"
                );
            }
        };
        check(b, "with the contact of the figure-eight");
        // The longest the contact text gets: three pairs named and a count of the rest.
        b.execute(
            "document.getElementById('contact-label').textContent =
               'CONTACT: 1 (龙头) × 132 (第131节龙身), 2 (第1节龙身) × 133 (第132节龙身), 3 (第2节龙身) × 134 (第133节龙身) and 9 more';",
            json!([]),
        );
        next_frames(b);
        check(b, "with three pairs in contact and more");
        page.close();
    }
}

/// The figure-eight with its second line cut to 0.3 m: the starts of segments 3 and 4 lie
/// a few pixels apart on the screen, next to the crossing of the two lines.
const SHORT_SEGMENT_TOML: &str = r#"[route]
heading_deg = 45

[[route.segment]]
kind = "line"
length_m = 16

[[route.segment]]
kind = "arc"
radius_m = 8
angle_deg = 270
turn = "left"

[[route.segment]]
kind = "line"
length_m = 0.3

[[route.segment]]
kind = "arc"
radius_m = 8
angle_deg = 270
turn = "right"
"#;

/// The segment numbers' boxes as the page last drew them on the canvas (page pixels).
fn segment_labels(b: &mut Browser) -> Vec<(String, Rect)> {
    let v = b.execute("return explorer.segmentLabels();", json!([]));
    let c = rects(b, "#view")[0].1;
    v.as_array()
        .unwrap_or_else(|| panic!("no segment labels: {v}"))
        .iter()
        .map(|l| {
            let r = Rect::of(l);
            (
                l["text"].as_str().unwrap().to_string(),
                Rect {
                    left: r.left + c.left,
                    top: r.top + c.top,
                    right: r.right + c.left,
                    bottom: r.bottom + c.top,
                },
            )
        })
        .collect()
}

#[test]
fn designer_segment_numbers_never_overlap_at_a_desk_or_on_a_phone() {
    for (w, h) in SIZES {
        let Some(mut page) = DesignerPage::open_sized(
            "designer_segment_numbers_never_overlap_at_a_desk_or_on_a_phone",
            w,
            h,
        ) else {
            return;
        };
        for (name, toml) in [
            ("figure-eight", FIGURE_EIGHT_TOML),
            ("short segment", SHORT_SEGMENT_TOML),
        ] {
            page.load_route_toml(toml);
            let b = &mut page.b;
            let fitted = b.execute("return explorer.state.view.scale;", json!([]));
            let fitted = fitted.as_f64().unwrap();
            // Fitted, then zoomed out until the whole figure is a few dozen pixels across.
            for scale in [fitted, fitted / 4.0, 1.5, 0.6] {
                b.execute("explorer.state.view.scale = arguments[0];", json!([scale]));
                next_frames(b);
                let labels = segment_labels(b);
                let what = format!("{w}×{h}, {name} at {scale:.2} px/m");
                // The case is a real one: numbers written just off each segment's start, as
                // the page once drew them, would overlap here.
                let at_starts = b.execute(
                    "const g = document.createElement('canvas').getContext('2d');
                     g.font = '11px DejaVu Sans, sans-serif';
                     return explorer.state.preview.segments.map((s, k) => {
                       const [x, y] = explorer.worldToScreen(s.start.x_m, s.start.y_m);
                       return { text: String(k + 1), x: x + 6, y: y - 15, w: g.measureText(String(k + 1)).width, h: 13 };
                     });",
                    json!([]),
                );
                let at_starts: Vec<(String, Rect)> = at_starts
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|l| (l["text"].as_str().unwrap().to_string(), Rect::of(l)))
                    .collect();
                if name == "short segment" {
                    assert!(
                        first_overlap(&at_starts).is_some(),
                        "{what}: numbers at the starts would not overlap: {at_starts:?}"
                    );
                }
                let texts: Vec<&str> = labels.iter().map(|(t, _)| t.as_str()).collect();
                assert_eq!(texts, ["1", "2", "3", "4"], "{what}: {labels:?}");
                assert_eq!(
                    first_overlap(&labels),
                    None,
                    "{what}: segment numbers overlap"
                );
                let canvas = rects(b, "#view")[0].1;
                for (t, r) in &labels {
                    assert!(
                        r.left >= canvas.left
                            && r.right <= canvas.right
                            && r.top >= canvas.top
                            && r.bottom <= canvas.bottom,
                        "{what}: segment {t} at {r:?} outside the canvas {canvas:?}"
                    );
                }
            }
            b.execute("document.getElementById('fit').click();", json!([]));
        }
        page.close();
    }
}

#[test]
fn designer_status_lines_separate_their_parts_at_a_desk_or_on_a_phone() {
    for (w, h) in SIZES {
        let Some(mut page) = DesignerPage::open_sized(
            "designer_status_lines_separate_their_parts_at_a_desk_or_on_a_phone",
            w,
            h,
        ) else {
            return;
        };
        let shown = page.load_figure_eight();
        let b = &mut page.b;
        // The route's line: its length and segments, then the head-speed limit.
        let state = b.find(".route-state");
        let text = b.text(&state);
        let want = format!(
            "length {:.9} m, 4 segments · head-speed limit {:.4} m/s",
            shown["length_m"].as_f64().unwrap(),
            shown["head_speed_limit_m_s"].as_f64().unwrap()
        );
        assert_eq!(text, want, "{w}×{h}");
        // Under the canvas: the closest pair, then the contact.
        b.execute(
            "explorer.setTime(arguments[0]);",
            json!([in_first_contact(&shown)]),
        );
        b.wait_for(
            "return document.getElementById('contact-label').textContent.startsWith('CONTACT');",
            Duration::from_secs(20),
        );
        let status = b.find("#status-line");
        let text = b.text(&status).replace('\n', " ");
        let (closest, contact) = text
            .split_once(" · ")
            .unwrap_or_else(|| panic!("{w}×{h}: no separator in the status line {text:?}"));
        assert!(
            closest.starts_with("closest pair: benches ") && closest.ends_with(" m"),
            "{w}×{h}: {text:?}"
        );
        assert!(
            contact.starts_with("CONTACT: 1 (龙头) × "),
            "{w}×{h}: {text:?}"
        );
        // Out of contact, no separator dangles at the end.
        b.execute("explorer.setTime(0);", json!([]));
        b.wait_for(
            "return explorer.state.frame.time_s === 0 && document.getElementById('contact-label').textContent === '';",
            Duration::from_secs(20),
        );
        let text = b.text(&status);
        assert!(
            text.starts_with("closest pair: ") && text.ends_with(" m"),
            "{w}×{h}: {text:?}"
        );
        page.close();
    }
}

/// The hairpin of the tempo checks: long straights, where the plan runs faster than the
/// constant speed the tight half turn allows, so the plan is shorter.
const STRAIGHTS_TOML: &str = r#"[dragon]
benches = 12

[route]

[[route.segment]]
kind = "line"
length_m = 120

[[route.segment]]
kind = "arc"
radius_m = 3
angle_deg = 180
turn = "left"

[[route.segment]]
kind = "line"
length_m = 120
"#;

#[test]
fn designer_tempo_line_says_longer_or_shorter_at_a_desk_or_on_a_phone() {
    for (w, h) in SIZES {
        let Some(mut page) = DesignerPage::open_sized(
            "designer_tempo_line_says_longer_or_shorter_at_a_desk_or_on_a_phone",
            w,
            h,
        ) else {
            return;
        };
        let mut seen = Vec::new();
        // A 40-bench dragon on the figure-eight: starting and stopping at rest costs more
        // than the plan gains, so the plan is longer; the straights make it shorter.
        for toml in [
            format!("[dragon]\nbenches = 40\n\n{FIGURE_EIGHT_TOML}"),
            STRAIGHTS_TOML.to_string(),
        ] {
            page.load_route_toml(&toml);
            let (b, api) = (&mut page.b, &mut page.api);
            let config = b.execute("return explorer.state.config;", json!([]));
            let plan = api
                .post_json("/api/tempo", &json!({ "config": config }))
                .unwrap()
                .json();
            let saving = plan["saving"].as_f64().unwrap();
            let tick = b.find("#tempo-play");
            b.click(&tick);
            let msg = b.wait_for(
                "return explorer.state.tempo && document.getElementById('tempo-msg').textContent;",
                Duration::from_secs(120),
            );
            let msg = msg.as_str().unwrap().to_string();
            let percent = format!("{:.1}", (100.0 * saving).abs());
            let want = if saving < 0.0 {
                format!("({percent} % longer)")
            } else {
                format!("({percent} % shorter)")
            };
            assert!(
                msg.ends_with(&want),
                "{w}×{h}: saving {saving}, said {msg:?}"
            );
            assert!(!msg.contains("-"), "{w}×{h}: {msg:?}");
            seen.push(saving < 0.0);
            // Off again, for the next route.
            b.click(&tick);
            b.wait_for(
                "return !explorer.state.tempo && document.getElementById('tempo-msg').textContent === '';",
                Duration::from_secs(10),
            );
        }
        assert_eq!(seen, [true, false], "one longer plan, one shorter");
        page.close();
    }
}

#[test]
fn designer_an_emptied_card_asks_the_server_nothing_and_keeps_the_path_at_a_desk_or_on_a_phone() {
    for (w, h) in SIZES {
        let Some(mut page) = DesignerPage::open_sized(
            "designer_an_emptied_card_asks_the_server_nothing_and_keeps_the_path_at_a_desk_or_on_a_phone",
            w,
            h,
        ) else {
            return;
        };
        page.load_figure_eight();
        let b = &mut page.b;
        let valid = b.wait_for(
            "const s = explorer.state; return s.drawnPreview && s.drawnPreview.segments.length === 4 && s.drawnPreview;",
            Duration::from_secs(30),
        );
        log_api_requests(b);
        // Emptied to retype it, then half-typed values: none is sent.
        let field = b.find("#seg-1-length_m");
        for (keys, why) in [
            ("\u{E009}a\u{E009}\u{E003}", "empty"),
            ("-", "not a number yet"),
            ("2", "negative"),
            ("\u{E009}a\u{E009}0", "zero"),
            ("", "over the limit, pasted"),
            ("\u{E009}a\u{E009}\u{E003}", "empty again"),
        ] {
            if keys.is_empty() {
                // Typed, 5000 would pass through 5, 50 and 500, which are fine: pasted whole.
                b.execute(
                    "const e = document.getElementById('seg-1-length_m'); e.value = '5000';
                     e.dispatchEvent(new Event('input', { bubbles: true }));",
                    json!([]),
                );
            } else {
                b.click(&field);
                b.send_keys(&field, keys);
            }
            // Longer than the page waits before it asks for the formation (250 ms).
            std::thread::sleep(Duration::from_millis(600));
            next_frames(b);
            let what = format!(
                "{w}×{h}, {why} ({:?})",
                b.execute(
                    "return document.getElementById('seg-1-length_m').value;",
                    json!([])
                )
            );
            let log = api_log(b);
            assert!(log.is_empty(), "{what}: the page asked {log:?}");
            let card = b.execute(
                r#"const c = document.querySelector('.seg-card[data-index="0"]');
                   const m = c.querySelector('[data-msg="route.segment[1]"]'), r = m.getBoundingClientRect();
                   return { invalid: c.classList.contains('invalid'),
                            input: document.getElementById('seg-1-length_m').classList.contains('invalid'),
                            msg: m.textContent, shown: r.width > 0 && r.height > 0 };"#,
                json!([]),
            );
            assert_eq!(card["invalid"], json!(true), "{what}: {card}");
            assert_eq!(card["input"], json!(true), "{what}: {card}");
            assert_eq!(card["shown"], json!(true), "{what}: {card}");
            let msg = card["msg"].as_str().unwrap();
            assert!(
                msg.starts_with("route.segment[1].length_m: "),
                "{what}: {msg:?}"
            );
            let drawn = b.execute("return explorer.state.drawnPreview;", json!([]));
            assert_eq!(
                drawn, valid,
                "{what}: the path drawn is no longer the last valid one"
            );
            let length = b.find("#route-length");
            let label = b.text(&length);
            assert!(label.ends_with("(last valid route)"), "{what}: {label:?}");
        }
        // The other cards' fields while this one is empty: still nothing sent.
        retype(b, "#seg-2-radius_m", "7");
        std::thread::sleep(Duration::from_millis(600));
        assert_eq!(
            api_log(b),
            [],
            "{w}×{h}: an edit elsewhere while a card is empty"
        );
        // A valid value again: the route is asked for, the mark goes and the new path is drawn.
        retype(b, "#seg-1-length_m", "12");
        b.wait_for(
            "const s = explorer.state; return !document.querySelector('.seg-card.invalid')
               && s.drawnPreview && Math.abs(s.drawnPreview.segments[0].length_m - 12) < 1e-9
               && Math.abs(s.drawnPreview.segments[1].length_m - 7 * 1.5 * Math.PI) < 1e-9;",
            Duration::from_secs(20),
        );
        wait_for_current_perform(b);
        let log = api_log(b);
        assert!(log.iter().any(|(e, _)| e == "route"), "{w}×{h}: {log:?}");
        assert!(
            log.iter().all(|(_, s)| s.is_none_or(|s| s < 400)),
            "{w}×{h}: refused requests {log:?}"
        );
        // A route-level field half typed ("-" on the way to -45) is refused too, rather than
        // read as empty (the default heading).
        log_api_requests(b);
        retype(b, "#route-heading_deg", "-");
        std::thread::sleep(Duration::from_millis(600));
        assert_eq!(api_log(b), [], "{w}×{h}: a half-typed heading");
        let msg = b.execute(
            r#"return document.querySelector('[data-msg="route.level"]').textContent;"#,
            json!([]),
        );
        assert_eq!(msg, json!("route.heading_deg: must be a number"), "{w}×{h}");
        page.close();
    }
}

/// The straights of [`STRAIGHTS_TOML`] with a drum of three beats to the bar.
fn straights_in_three() -> String {
    format!("{STRAIGHTS_TOML}\n[tempo]\nbeats_per_bar = 3\n")
}

/// Where `DRAGON_SCREENSHOTS=docs` asks for the designer's screenshots to be written: the
/// repository's docs/ (CI leaves it unset, so the repository is never rewritten there).
fn screenshot_dir() -> Option<std::path::PathBuf> {
    (std::env::var("DRAGON_SCREENSHOTS").as_deref() == Ok("docs"))
        .then(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs"))
}

#[test]
fn designer_plays_a_sectioned_tempo_with_a_drum_click_at_a_desk_or_on_a_phone() {
    for (w, h) in SIZES {
        let Some(mut page) = DesignerPage::open_sized(
            "designer_plays_a_sectioned_tempo_with_a_drum_click_at_a_desk_or_on_a_phone",
            w,
            h,
        ) else {
            return;
        };
        page.load_route_toml(&straights_in_three());
        let (b, api) = (&mut page.b, &mut page.api);
        let config = b.execute("return explorer.state.config;", json!([]));
        assert_eq!(config["tempo"]["beats_per_bar"], json!(3), "{w}×{h}");
        let plan = api
            .post_json("/api/tempo", &json!({ "config": config, "sections": 3 }))
            .unwrap()
            .json();
        let sections = plan["sections"].as_array().expect("sections").clone();
        // The plan chosen on the page, then played at its tempo.
        b.execute(
            "const s = document.getElementById('tempo-sections'); s.value = '3'; s.dispatchEvent(new Event('change'));
             const r = document.getElementById('rate'); r.value = '1'; r.dispatchEvent(new Event('change'));",
            json!([]),
        );
        let tick = b.find("#tempo-play");
        b.click(&tick);
        let msg = b.wait_for(
            "return explorer.state.tempo && explorer.state.tempo.sections && document.getElementById('tempo-msg').textContent;",
            Duration::from_secs(120),
        );
        let msg = msg.as_str().unwrap().to_string();
        let time_s = plan["time_s"].as_f64().unwrap();
        let exact_s = plan["exact_time_s"].as_f64().unwrap();
        let n = sections.len();
        assert!(
            msg.starts_with(&format!(
                "tempo plan in {n} section{}: {time_s:.3} s (the exact plan {exact_s:.3} s) instead of ",
                if n > 1 { "s" } else { "" }
            )),
            "{w}×{h}: /api/tempo says {time_s} s in {n} sections (exact {exact_s} s); the page: {msg:?}"
        );
        let shown = b.execute("return explorer.state.tempo.duration_s;", json!([]));
        assert_eq!(shown.as_f64(), Some(time_s), "{w}×{h}");

        // Played from the middle of the longest steady stretch at 1×.
        let f = |c: &Value, k: &str| c[k].as_f64().unwrap();
        let (k, steady) = sections
            .iter()
            .enumerate()
            .filter(|(_, c)| !c["steady_from_s"].is_null())
            .max_by(|(_, a), (_, b)| {
                let len = |c: &Value| f(c, "steady_to_s") - f(c, "steady_from_s");
                len(a).total_cmp(&len(b))
            })
            .expect("a section that holds its speed");
        let (from, to) = (f(steady, "steady_from_s"), f(steady, "steady_to_s"));
        let bpm = f(steady, "beats_per_minute");
        let beat_s = 60.0 / bpm;
        assert!(
            to - from > 12.0 * beat_s,
            "{w}×{h}: a steady stretch of {from}–{to} s"
        );
        let start = from + 0.25 * (to - from);
        b.execute(
            "explorer.setPlanTime(arguments[0]); explorer.setPlaying(true);",
            json!([start]),
        );
        // Clicks heard (those scheduled ahead are dropped by the pause).
        let heard = |n: usize| {
            format!(
                "return explorer.clickLog().filter((c) => c.audio_s < explorer.audioTime()).length >= {n};"
            )
        };
        b.wait_for(&heard(8), Duration::from_secs(30));
        let r = b.execute(
            "explorer.setPlaying(false); const s = explorer.state;
             return { plan_s: s.planTime_s, label: document.getElementById('beat-label').textContent,
                      audio: explorer.audioState(), clicks: explorer.clickLog() };",
            json!([]),
        );
        assert_eq!(r["audio"], json!("running"), "{w}×{h}: the AudioContext");
        // The labels wrap within the toolbar: nothing is wider than the window.
        let widths = b.execute(
            "return [document.documentElement.scrollWidth, window.innerWidth, document.getElementById('beat-label').getBoundingClientRect().right];",
            json!([]),
        );
        let widths: Vec<f64> = widths
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        assert!(
            widths[0] <= widths[1] && widths[2] <= widths[1],
            "{w}×{h}: page {} px wide, beat label ends at {} px, window {} px",
            widths[0],
            widths[2],
            widths[1]
        );
        // The label: the section played and its BPM, the bar and the beat the head has come to.
        let plan_s = r["plan_s"].as_f64().unwrap();
        assert!(
            from <= plan_s && plan_s <= to,
            "{w}×{h}: played to {plan_s} s"
        );
        let profile = plan["profile"].as_array().unwrap();
        let column = |key: &str| -> Vec<f64> {
            profile
                .iter()
                .map(|row| row[key].as_f64().unwrap())
                .collect()
        };
        let station = interpolate(&column("time_s"), &column("station_m"), plan_s);
        let stride = plan["drum"]["stride_m"].as_f64().unwrap();
        assert_eq!(plan["drum"]["beats_per_bar"], json!(3));
        let beat = ((station - plan["span_m"][0].as_f64().unwrap()) / stride).floor() as u64;
        assert_eq!(
            r["label"],
            json!(format!(
                "section {}/{n}: {bpm:.1} BPM · bar {}, beat {}",
                k + 1,
                beat / 3 + 1,
                beat % 3 + 1
            )),
            "{w}×{h}: at plan time {plan_s} s"
        );
        // The clicks: one a beat, 60 / BPM apart on the audio clock at 1×, the first of each
        // bar of three accented.
        let clicks = r["clicks"].as_array().unwrap();
        assert!(clicks.len() >= 8, "{w}×{h}: {clicks:?}");
        for c in clicks {
            let n = c["beat"].as_u64().unwrap();
            assert_eq!(c["accent"], json!(n % 3 == 0), "{w}×{h}: {c}");
            assert_eq!(c["bar"], json!(n / 3 + 1), "{w}×{h}: {c}");
            assert_eq!(c["rate"].as_f64(), Some(1.0), "{w}×{h}: {c}");
            assert_eq!(c["bpm"].as_f64(), Some(bpm), "{w}×{h}: {c}");
            assert_eq!(
                c["late_s"].as_f64(),
                Some(0.0),
                "{w}×{h}: scheduled ahead, no click sounds late: {c}"
            );
        }
        for pair in clicks.windows(2) {
            assert_eq!(
                pair[1]["beat"].as_u64(),
                pair[0]["beat"].as_u64().map(|n| n + 1),
                "{w}×{h}: every beat clicks once: {pair:?}"
            );
            let gap = f(&pair[1], "audio_s") - f(&pair[0], "audio_s");
            assert!(
                (gap - beat_s).abs() < 1e-3,
                "{w}×{h}: clicks {gap} s apart, 60 / {bpm} BPM = {beat_s} s"
            );
        }
        let accents = clicks.iter().filter(|c| c["accent"] == json!(true)).count();
        assert!(
            accents >= 2,
            "{w}×{h}: {accents} accents in {} clicks",
            clicks.len()
        );

        // Muted, the drum still keeps the beat; its clicks are silenced.
        let mute = b.find("#tempo-mute");
        b.click(&mute);
        let before = clicks.len();
        b.execute("explorer.setPlaying(true);", json!([]));
        b.wait_for(&heard(before + 2), Duration::from_secs(30));
        let later = b.execute(
            "explorer.setPlaying(false); return explorer.clickLog().slice(arguments[0]);",
            json!([before]),
        );
        for c in later.as_array().unwrap() {
            assert_eq!(c["muted"], json!(true), "{w}×{h}: {c}");
        }
        b.click(&mute);

        // At 2× the clicks come twice as fast.
        let before = b
            .execute("return explorer.clickLog().length;", json!([]))
            .as_u64()
            .unwrap() as usize;
        b.execute(
            "const r = document.getElementById('rate'); r.value = '2'; r.dispatchEvent(new Event('change'));
             explorer.setPlaying(true);",
            json!([]),
        );
        b.wait_for(&heard(before + 6), Duration::from_secs(30));
        let fast = b.execute(
            "explorer.setPlaying(false); return explorer.clickLog().slice(arguments[0]);",
            json!([before]),
        );
        let fast = fast.as_array().unwrap();
        for pair in fast.windows(2) {
            assert_eq!(pair[0]["rate"].as_f64(), Some(2.0), "{w}×{h}: {pair:?}");
            assert_eq!(
                pair[1]["beat"].as_u64(),
                pair[0]["beat"].as_u64().map(|n| n + 1),
                "{w}×{h}: {pair:?}"
            );
            let gap = f(&pair[1], "audio_s") - f(&pair[0], "audio_s");
            assert!(
                (gap - beat_s / 2.0).abs() < 1e-3,
                "{w}×{h}: at 2× clicks {gap} s apart, want {} s",
                beat_s / 2.0
            );
        }

        if let Some(dir) = screenshot_dir() {
            b.execute(
                "for (const d of document.querySelectorAll('#panel > details, #config-form > details')) d.open = d.id === 'designer-box';
                 document.getElementById('fit').click();
                 if (arguments[0]) document.getElementById('tempo-play').scrollIntoView({ block: 'center' });
                 else document.getElementById('designer-box').scrollIntoView();",
                json!([w < 500]),
            );
            b.wait_for(
                "const s = explorer.state; return s.frame && Math.abs(s.frame.time_s - s.time_s) < 1e-9;",
                Duration::from_secs(10),
            );
            std::thread::sleep(Duration::from_millis(500));
            let name = if w < 500 {
                "designer-phone.png"
            } else {
                "designer-desktop.png"
            };
            let out = dir.join(name);
            std::fs::write(&out, b.screenshot()).unwrap();
            eprintln!("wrote {}", out.display());
        }
        page.close();
    }
}
