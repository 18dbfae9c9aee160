//! Measurements of the explorer in headless chromium, not run by default (`--ignored`):
//! the screenshots of README.md and docs/cli.md and the page's frame rate while it plays the contest dragon.
//!
//! ```sh
//! cargo test --release -p dragon-cli --test serve_measure -- --ignored --nocapture
//! ```

mod serve_support;

use std::time::Duration;

use serde_json::json;
use serve_support::Served;
use serve_support::designer::wait_for_current_perform;
use serve_support::webdriver::{Browser, find_browser};

fn open(width: u32, height: u32) -> Option<(Served, Browser)> {
    let Some((chromium, driver)) = find_browser() else {
        eprintln!("SKIPPED: chromium or chromedriver is not installed");
        return None;
    };
    let served = Served::start(&[]);
    let mut b = Browser::start(&chromium, &driver, width, height);
    b.goto(&served.url);
    b.wait_for(
        "return window.explorer && explorer.state.frame",
        Duration::from_secs(30),
    );
    Some((served, b))
}

#[test]
#[ignore = "writes docs/explorer.png; run by hand"]
fn explorer_screenshot() {
    let Some((_served, mut b)) = open(1440, 900) else {
        return;
    };
    b.wait_for(
        "return document.getElementById('ans-collide').textContent.includes('T =') && document.getElementById('ans-max-speed').textContent.includes('v =') && document.getElementById('ans-turn').textContent.includes('L =') && explorer.state.firstContact;",
        Duration::from_secs(120),
    );
    b.execute(
        "explorer.setTime(412.4738); const v = explorer.state.view; v.scale *= 2.2; v.cx = 0.5; v.cy = 0.5;",
        json!([]),
    );
    b.wait_for(
        "return Math.abs(explorer.state.frame.time_s - 412.4738) < 1e-9;",
        Duration::from_secs(10),
    );
    let canvas = b.find("#view");
    let (_, _, w, h) = b.rect(&canvas);
    // Hover over the head so the tooltip shows.
    let head = b.execute(
        "const f = explorer.state.frame; return explorer.worldToScreen((f.x_m[0] + f.x_m[1]) / 2, (f.y_m[0] + f.y_m[1]) / 2);",
        json!([]),
    );
    let (hx, hy) = (head[0].as_f64().unwrap(), head[1].as_f64().unwrap());
    let origin = json!({ "element-6066-11e4-a52e-4f735466cecf": canvas });
    b.command(
        "POST",
        "/actions",
        Some(json!({ "actions": [{
            "type": "pointer", "id": "mouse", "parameters": { "pointerType": "mouse" },
            "actions": [{ "type": "pointerMove", "duration": 0, "origin": origin,
                          "x": (hx - w / 2.0) as i64 - 20, "y": (hy - h / 2.0) as i64 },
                        { "type": "pointerMove", "duration": 200, "origin": origin,
                          "x": (hx - w / 2.0) as i64, "y": (hy - h / 2.0) as i64 }],
        }]})),
    );
    std::thread::sleep(Duration::from_millis(300));
    let png = b.screenshot();
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/explorer.png");
    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
    std::fs::write(&out, png).unwrap();
    eprintln!("wrote {}", out.display());
}

#[test]
#[ignore = "a measurement; run by hand"]
fn explorer_fps_while_playing() {
    let Some((_served, mut b)) = open(1280, 800) else {
        return;
    };
    b.script_timeout(30_000);
    b.execute(
        "document.getElementById('auto-answers').checked = false; explorer.setPlaying(true);",
        json!([]),
    );
    let cpu0 = b.cpu_seconds();
    let r = b.execute_async(
        "const done = arguments[0]; explorer.measureFps(5000).then(done);",
        json!([]),
    );
    let cpu_s = b.cpu_seconds() - cpu0;
    eprintln!("page while playing the contest coil at 10x for 5 s: {r}");
    eprintln!(
        "chromium used {cpu_s:.2} s of CPU, {:.1} ms per animation frame; load average {}",
        1e3 * cpu_s / (r["fps"].as_f64().unwrap() * r["seconds"].as_f64().unwrap()).max(1.0),
        std::fs::read_to_string("/proc/loadavg")
            .unwrap_or_default()
            .trim()
    );
    assert!(r["fps"].as_f64().unwrap() > 0.0);
}

#[test]
#[ignore = "writes target/explorer-route.png; run by hand"]
fn explorer_route_screenshot() {
    let Some((_served, mut b)) = open(1280, 800) else {
        return;
    };
    b.execute("explorer.loadExample('file:figure-eight.toml');", json!([]));
    b.wait_for(
        "return explorer.state.info && explorer.state.info.benches === 50 && explorer.state.frame && explorer.state.frame.x_m.length === 51;",
        Duration::from_secs(30),
    );
    b.execute("explorer.setTime(60);", json!([]));
    b.wait_for(
        "return explorer.state.frame.time_s === 60 && document.getElementById('ans-max-speed').textContent.includes('v =');",
        Duration::from_secs(60),
    );
    let out =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/explorer-route.png");
    std::fs::write(&out, b.screenshot()).unwrap();
    eprintln!("wrote {}", out.display());
}

#[test]
#[ignore = "writes target/explorer-phone.png; run by hand"]
fn explorer_phone_screenshot() {
    let Some((_served, mut b)) = open(390, 800) else {
        return;
    };
    std::thread::sleep(Duration::from_millis(500));
    let out =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/explorer-phone.png");
    std::fs::write(&out, b.screenshot()).unwrap();
    eprintln!("wrote {}", out.display());
}

#[test]
#[ignore = "writes docs/explorer-no-cjk-font.png; run by hand"]
fn explorer_without_a_cjk_font_screenshot() {
    let Some((chromium, driver)) = find_browser() else {
        eprintln!("SKIPPED: chromium or chromedriver is not installed");
        return;
    };
    let fonts = tempfile::tempdir().unwrap();
    let conf = serve_support::latin_only_fontconfig(fonts.path());
    let served = Served::start(&[]);
    let mut b = Browser::start_with_env(
        &chromium,
        &driver,
        1280,
        800,
        &[("FONTCONFIG_FILE", conf.to_str().unwrap())],
    );
    b.goto(&served.url);
    b.wait_for(
        "return window.explorer && explorer.state.frame && document.getElementById('ans-collide').textContent.includes('T =');",
        Duration::from_secs(120),
    );
    // The pointer on the head, so that the tooltip shows its name, 龙头.
    let canvas = b.find("#view");
    let (_, _, w, h) = b.rect(&canvas);
    let head = b.execute(
        "const f = explorer.state.frame; return explorer.worldToScreen((f.x_m[0] + f.x_m[1]) / 2, (f.y_m[0] + f.y_m[1]) / 2);",
        json!([]),
    );
    let (hx, hy) = (head[0].as_f64().unwrap(), head[1].as_f64().unwrap());
    let origin = json!({ "element-6066-11e4-a52e-4f735466cecf": canvas });
    b.command(
        "POST",
        "/actions",
        Some(json!({ "actions": [{
            "type": "pointer", "id": "mouse", "parameters": { "pointerType": "mouse" },
            "actions": [{ "type": "pointerMove", "duration": 0, "origin": origin,
                          "x": (hx - w / 2.0) as i64 - 20, "y": (hy - h / 2.0) as i64 },
                        { "type": "pointerMove", "duration": 200, "origin": origin,
                          "x": (hx - w / 2.0) as i64, "y": (hy - h / 2.0) as i64 }],
        }]})),
    );
    std::thread::sleep(Duration::from_millis(300));
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../docs/explorer-no-cjk-font.png");
    std::fs::write(&out, b.screenshot()).unwrap();
    eprintln!("wrote {}", out.display());
}

/// The page's built-in figure-eight, loaded from its examples menu.
fn designer_with_figure_eight(b: &mut Browser) {
    b.execute("explorer.loadExample('built-in:figure-eight');", json!([]));
    wait_for_current_perform(b);
}

#[test]
#[ignore = "writes docs/designer.png; run by hand"]
fn designer_screenshot() {
    let Some((_served, mut b)) = open(1440, 1000) else {
        return;
    };
    designer_with_figure_eight(&mut b);
    b.execute(
        "const w = document.getElementById('venue-width'), d = document.getElementById('venue-depth');
         w.value = '60'; d.value = '45'; w.dispatchEvent(new Event('input')); d.dispatchEvent(new Event('input'));
         const p = explorer.state.perform.value; explorer.setTime(p.contacts.length ? p.contacts[0].from_s + 0.5 : p.time_s[0] + 60);
         document.getElementById('fit').click();
         for (const d of document.querySelectorAll('#panel > details, #config-form > details')) d.open = d.id === 'designer-box';
         document.getElementById('designer-box').scrollIntoView();",
        json!([]),
    );
    b.wait_for(
        "const s = explorer.state; return s.frame && Math.abs(s.frame.time_s - s.time_s) < 1e-9;",
        Duration::from_secs(10),
    );
    std::thread::sleep(Duration::from_millis(500));
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/designer.png");
    std::fs::write(&out, b.screenshot()).unwrap();
    eprintln!("wrote {}", out.display());
}

/// A 400-bench dragon on a 1 km route: out 400 m, a U-turn of 20 m radius, back 400 m, a
/// quarter turn and 137.2 m on (1,000.0 m in all, to 0.1 m).
const KILOMETRE_ROUTE: &str = r#"[dragon]
benches = 400

[route]
head_speed_m_s = 1.0

[[route.segment]]
kind = "line"
length_m = 400

[[route.segment]]
kind = "arc"
radius_m = 20
angle_deg = 180
turn = "left"

[[route.segment]]
kind = "line"
length_m = 400

[[route.segment]]
kind = "arc"
radius_m = 20
angle_deg = 90
turn = "right"

[[route.segment]]
kind = "line"
length_m = 105.8
"#;

#[test]
#[ignore = "a measurement; run by hand"]
fn designer_fps_playing_400_benches_on_a_kilometre() {
    let Some((_served, mut b)) = open(1280, 800) else {
        return;
    };
    b.script_timeout(60_000);
    b.execute(
        "document.getElementById('auto-answers').checked = false;
         document.getElementById('route-toml').value = arguments[0];
         document.getElementById('route-apply').click();",
        json!([KILOMETRE_ROUTE]),
    );
    let length = b.wait_for(
        "const s = explorer.state; return s.info && s.info.benches === 400 && s.frame && s.frame.x_m.length === 401 && s.preview && s.preview.length_m;",
        Duration::from_secs(120),
    );
    eprintln!("route length {length} m");
    b.execute("explorer.setPlaying(true);", json!([]));
    let cpu0 = b.cpu_seconds();
    let r = b.execute_async(
        "const done = arguments[0]; explorer.measureFps(5000).then(done);",
        json!([]),
    );
    let cpu_s = b.cpu_seconds() - cpu0;
    eprintln!("page while playing 400 benches on a 1 km route at 10x for 5 s: {r}");
    let fps = r["fps"].as_f64().unwrap();
    let frames = fps * r["seconds"].as_f64().unwrap();
    // The browser's CPU per frame says what the frame rate would be on a free machine.
    eprintln!(
        "chromium (all its processes) used {cpu_s:.2} s of CPU: {:.1} ms per animation frame, {:.0} % of one core",
        1e3 * cpu_s / frames.max(1.0),
        100.0 * cpu_s / r["seconds"].as_f64().unwrap()
    );
    eprintln!(
        "load average {}",
        std::fs::read_to_string("/proc/loadavg")
            .unwrap_or_default()
            .trim()
    );
    eprintln!(
        "target: at least 50 frames per second; {}",
        if fps >= 50.0 { "met" } else { "missed" }
    );
    assert!(fps > 0.0);
}

#[test]
#[ignore = "a measurement; run by hand"]
fn designer_keystroke_to_redraw_and_to_perform() {
    let Some((_served, mut b)) = open(1440, 1000) else {
        return;
    };
    b.script_timeout(120_000);
    b.execute(
        "document.getElementById('auto-answers').checked = false; explorer.loadExample('built-in:contest');",
        json!([]),
    );
    b.wait_for(
        "const s = explorer.state; return s.perform && s.perform.route === JSON.stringify(s.config.route);",
        Duration::from_secs(120),
    );
    // Each round types one keystroke into the S-turn's ratio and waits for both answers.
    let r = b.execute_async(
        r#"const done = arguments[0];
           const input = document.getElementById('seg-2-ratio');
           const values = ['2.1', '1.9', '2.2', '1.8', '2.0', '2.3', '1.7', '2.05', '1.95', '2.15'];
           const redraw = [], perform = [];
           let k = 0;
           function round() {
             if (k === values.length) { done({ redraw, perform }); return; }
             const s = explorer.state;
             const v0 = s.previewVersion, p0 = s.performVersion;
             input.value = values[k++];
             const t0 = performance.now();
             input.dispatchEvent(new Event('input', { bubbles: true }));
             (function wait() {
               if (s.previewVersion > v0 && s.timings.previewShownAt > t0 && !redraw[k - 1]) redraw[k - 1] = s.timings.previewShownAt - t0;
               if (s.performVersion > p0 && s.perform.route === JSON.stringify(s.config.route) && s.config.route.segment[1].ratio === Number(values[k - 1])) {
                 perform[k - 1] = s.timings.performShownAt - t0;
                 setTimeout(round, 200);
               } else requestAnimationFrame(wait);
             })();
           }
           round();"#,
        json!([]),
    );
    eprintln!("contest route, keystroke to redraw (ms): {}", r["redraw"]);
    eprintln!(
        "contest route, keystroke to perform shown (ms): {}",
        r["perform"]
    );
}
