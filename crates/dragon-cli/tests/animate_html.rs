//! The real `dragon` binary writes the figures and the animation; the HTML page opens in
//! headless Chromium and shows the dragon where the chain solver puts it.

mod common;
use common::dragon;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use dragon_core::{Dragon, Motion, TurnGeometry};

struct Png {
    width: u32,
    height: u32,
    channels: usize,
    data: Vec<u8>,
}

fn decode_png(bytes: &[u8]) -> Png {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().expect("PNG header");
    let mut data = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut data).expect("PNG data");
    data.truncate(info.buffer_size());
    Png {
        width: info.width,
        height: info.height,
        channels: info.color_type.samples(),
        data,
    }
}

impl Png {
    fn rgb(&self, x: i64, y: i64) -> Option<[u8; 3]> {
        if x < 0 || y < 0 || x >= self.width as i64 || y >= self.height as i64 {
            return None;
        }
        let i = (y as usize * self.width as usize + x as usize) * self.channels;
        Some([self.data[i], self.data[i + 1], self.data[i + 2]])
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

fn find_chromium() -> Option<&'static str> {
    ["chromium", "chromium-browser", "google-chrome"]
        .into_iter()
        .find(|name| {
            Command::new(name)
                .arg("--version")
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .status()
                .is_ok_and(|s| s.success())
        })
}

/// Run a command, killing it if it takes longer than `limit`.
fn run_with_timeout(mut cmd: Command, limit: Duration) -> bool {
    let mut child = cmd
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn");
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("wait") {
            return status.success();
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return false;
        }
        std::thread::sleep(Duration::from_millis(100));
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
        let png = decode_png(
            &std::fs::read(dir.path().join(format!("results/figures/{stem}.png"))).unwrap(),
        );
        assert!(png.width > 500 && png.height > 500);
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

    let Some(chromium) = find_chromium() else {
        // A skip must not pass for a run of the test where the tools should be there.
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "chromium is required under CI (apt-get install chromium)"
        );
        eprintln!(
            "SKIPPED: chromium is not installed (apt-get install chromium); the HTML was not opened"
        );
        return;
    };
    let profile = tempfile::tempdir().unwrap();
    let shot = dir.path().join("shot.png");
    let mut cmd = Command::new(chromium);
    cmd.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        "--disable-component-update",
        "--no-first-run",
        "--hide-scrollbars",
        "--force-device-scale-factor=1",
    ])
    .arg(format!("--user-data-dir={}", profile.path().display()))
    .arg(format!("--screenshot={}", shot.display()))
    .arg(format!("--window-size={w},{}", h + 200))
    .arg(format!("file://{}#paused", html_path.display()));
    assert!(
        run_with_timeout(cmd, Duration::from_secs(90)),
        "chromium failed"
    );
    let img = decode_png(&std::fs::read(&shot).expect("screenshot written"));
    assert!(img.width >= w && img.height >= h);

    // Where the page says it draws: its embedded view, checked against the core's positions.
    let start = page
        .find("<script id=\"data\" type=\"application/json\">")
        .unwrap();
    let rest = &page[start..];
    let json = &rest[rest.find('>').unwrap() + 1..rest.find("</script>").unwrap()];
    let data: serde_json::Value = serde_json::from_str(json).unwrap();
    let (ox, oy, s) = (
        data["view"]["ox"].as_f64().unwrap(),
        data["view"]["oy"].as_f64().unwrap(),
        data["view"]["s"].as_f64().unwrap(),
    );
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
    for (x, y) in [
        (2, 2),
        (w as i64 - 3, 2),
        (2, h as i64 - 3),
        (w as i64 - 3, h as i64 - 3),
    ] {
        assert_eq!(img.rgb(x, y), Some([255, 255, 255]), "corner ({x}, {y})");
    }
    let _ = to;
}
