//! The real `dragon` binary writes the figures and the animation; the HTML page opens in
//! headless Chromium and shows the dragon where the chain solver puts it.

mod common;
use common::dragon;

use std::time::Duration;

use dragon_core::{Dragon, Motion, TurnGeometry};

// The explorer's WebDriver client, shared with its browser test, over the serve crate's test
// HTTP client.
#[allow(dead_code)]
#[path = "../../dragon-serve/tests/support/client.rs"]
mod client;
#[allow(dead_code)]
#[path = "serve_support/webdriver.rs"]
mod webdriver;
use webdriver::{Browser, browser_or_skip, decode_png};

/// An RGBA screenshot.
struct Shot {
    width: u32,
    height: u32,
    rgba: Vec<u8>,
}

impl Shot {
    fn rgb(&self, x: i64, y: i64) -> Option<[u8; 3]> {
        if x < 0 || y < 0 || x >= self.width as i64 || y >= self.height as i64 {
            return None;
        }
        let i = (y as usize * self.width as usize + x as usize) * 4;
        Some([self.rgba[i], self.rgba[i + 1], self.rgba[i + 2]])
    }

    /// Whether a pixel within `r` of (x, y) is clearly not the white background.
    fn inked_near(&self, x: f64, y: f64, r: i64) -> bool {
        let (cx, cy) = (x.round() as i64, y.round() as i64);
        (-r..=r).any(|dy| {
            (-r..=r).any(|dx| {
                self.rgb(cx + dx, cy + dy)
                    .is_some_and(|c| c.iter().any(|&v| v < 200))
            })
        })
    }
}

#[test]
fn plot_writes_every_figure_as_valid_svg_and_png() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["plot", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    let files: Vec<String> = doc["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap().to_string())
        .collect();
    for stem in [
        "q1-formation",
        "q1-speed",
        "q2-contact",
        "q2-separation",
        "q3-pitch-scan",
        "q4-turn",
        "q4-speed",
        "q5-ratio",
    ] {
        for ext in ["svg", "png"] {
            let path = dir.path().join(format!("results/figures/{stem}.{ext}"));
            assert!(path.exists(), "{}", path.display());
            assert!(files.iter().any(|f| f.ends_with(&format!("{stem}.{ext}"))));
        }
        let (width, height, _) = decode_png(
            &std::fs::read(dir.path().join(format!("results/figures/{stem}.png"))).unwrap(),
        );
        assert!(width > 500 && height > 500);
        let svg = std::fs::read_to_string(dir.path().join(format!("results/figures/{stem}.svg")))
            .unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{stem}"
        );
    }
}

#[test]
fn unknown_language_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["plot", "--lang", "fr"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("fr"), "{err}");
    assert!(!dir.path().join("results").exists());
}

#[test]
fn animation_html_shows_the_dragon_in_headless_chromium() {
    let dir = tempfile::tempdir().unwrap();
    let (w, h) = (480u32, 480u32);
    let (from, to) = (-30.0, 30.0);
    let out = dragon(
        dir.path(),
        &[
            "animate",
            "--from",
            "-30",
            "--to",
            "30",
            "--fps",
            "5",
            "--speedup",
            "10",
            "--frame-width",
            &w.to_string(),
            "--frame-height",
            &h.to_string(),
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let gif = std::fs::read(dir.path().join("results/performance.gif")).unwrap();
    let mut decoder = gif::DecodeOptions::new()
        .read_info(gif.as_slice())
        .expect("GIF");
    let mut frames = 0;
    while decoder.read_next_frame().expect("frame").is_some() {
        frames += 1;
    }
    assert_eq!(frames, 31);
    let html_path = dir.path().join("results/performance.html");
    let page = std::fs::read_to_string(&html_path).unwrap();
    assert!(!page.contains("http://") && !page.contains("https://"));

    let Some((chromium, driver)) =
        browser_or_skip("animation_html_shows_the_dragon_in_headless_chromium")
    else {
        return;
    };
    // A window barely taller than the canvas wants: the canvas must still fit below the
    // controls once their texts have filled in.
    let mut b = Browser::start(&chromium, &driver, w, h + 200);
    b.goto(&format!("file://{}#paused", html_path.display()));
    // The page records where its script laid the canvas out and fitted the world into it;
    // read it once the texts above the canvas have filled in and the page refitted.
    let layout = "const c = document.getElementById('canvas'); \
                  return c && c.dataset.view ? JSON.parse(c.dataset.view) : null;";
    b.wait_for(layout, Duration::from_secs(30));
    std::thread::sleep(Duration::from_millis(500));
    let view = b.execute(layout, serde_json::json!([]));
    let num = |k: &str| view[k].as_f64().unwrap_or_else(|| panic!("{k} in {view}"));
    let (cw, ch, ox, oy, s) = (num("w"), num("h"), num("ox"), num("oy"), num("s"));
    let page_width = b.execute(
        "return document.documentElement.clientWidth;",
        serde_json::json!([]),
    );
    assert_eq!(
        Some(cw),
        page_width.as_f64(),
        "the canvas spans the page: {view}"
    );
    let inner = b
        .execute("return window.innerHeight;", serde_json::json!([]))
        .as_f64()
        .unwrap();
    assert!(
        num("top") + ch <= inner + 0.5,
        "the canvas fits in the window: {view}, window height {inner}"
    );
    let canvas = b.find("#canvas");
    let (width, height, rgba) = decode_png(&b.element_screenshot(&canvas));
    assert_eq!(
        (width as f64, height as f64),
        (cw.round(), ch.round()),
        "{view}"
    );
    let img = Shot {
        width,
        height,
        rgba,
    };

    // Where the page says it draws, checked against the core's positions.
    let motion = Motion {
        route: TurnGeometry::contest().route(),
        dragon: Dragon::CONTEST,
        head_sigma_at_zero_m: 0.0,
        head_speed_m_s: 1.0,
    };
    let f = motion.formation_at(from).unwrap();
    let mut inked = 0;
    let benches: Vec<usize> = (0..motion.dragon.benches()).step_by(10).collect();
    for &b in &benches {
        let c = f.outline(&motion.dragon, b).centre;
        if img.inked_near(ox + s * c.x, oy - s * c.y, 1) {
            inked += 1;
        }
    }
    assert_eq!(inked, benches.len(), "benches missing from the screenshot");
    // And the page is not simply dark everywhere: the corners of the canvas are background.
    let (r, b) = (width as i64, height as i64);
    for (x, y) in [(2, 2), (r - 3, 2), (2, b - 3), (r - 3, b - 3)] {
        assert_eq!(img.rgb(x, y), Some([255, 255, 255]), "corner ({x}, {y})");
    }
    let _ = to;
}
