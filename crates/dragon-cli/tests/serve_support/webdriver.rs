//! A WebDriver client for chromedriver over its HTTP API, enough for the explorer's browser
//! test: a session in headless chromium, navigation, scripts, elements, pointer actions and
//! screenshots. Everything stays on 127.0.0.1.

use std::net::{SocketAddr, TcpListener};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use super::client::Client;
use serde_json::{Value, json};

/// The key WebDriver uses for element references.
const ELEMENT: &str = "element-6066-11e4-a52e-4f735466cecf";

/// chromedriver and chromium, if both are installed.
pub fn find_browser() -> Option<(String, String)> {
    let on_path = |names: &[&str]| {
        names.iter().find_map(|n| {
            Command::new("sh")
                .args(["-c", &format!("command -v {n}")])
                .output()
                .ok()
                .filter(|o| o.status.success())
                .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        })
    };
    let chromium = on_path(&["chromium", "chromium-browser"])?;
    let driver = on_path(&["chromedriver"])?;
    Some((chromium, driver))
}

/// chromedriver and chromium for the test `test`, or `None` once the skip is said on the
/// terminal. The line is written to the process's stderr itself, which libtest does not
/// capture (it captures only `print!` and `eprint!`), so a plain `cargo test` shows it beside
/// the test's "ok". Under `CI=true` a missing browser fails the test instead.
pub fn browser_or_skip(test: &str) -> Option<(String, String)> {
    use std::io::Write;
    let found = find_browser();
    if found.is_none() {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "{test}: chromium and chromedriver are required under CI (apt-get install chromium chromium-driver)"
        );
        let _ = writeln!(
            std::io::stderr().lock(),
            "SKIPPED {test}: chromium or chromedriver is not installed (apt-get install chromium chromium-driver)"
        );
    }
    found
}

/// A chromedriver process and one browser session; both end on drop.
pub struct Browser {
    driver: Child,
    client: Client,
    session: String,
    _profile: tempfile::TempDir,
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free port")
}

impl Browser {
    /// Start chromedriver and a headless chromium window of `width` × `height` CSS pixels.
    pub fn start(chromium: &str, chromedriver: &str, width: u32, height: u32) -> Browser {
        Browser::start_with_env(chromium, chromedriver, width, height, &[])
    }

    /// As [`Browser::start`], with `env` set for chromedriver and the chromium it starts
    /// (`FONTCONFIG_FILE`, say, to hide fonts).
    pub fn start_with_env(
        chromium: &str,
        chromedriver: &str,
        width: u32,
        height: u32,
        env: &[(&str, &str)],
    ) -> Browser {
        let port = free_port();
        let driver = Command::new(chromedriver)
            .envs(env.iter().copied())
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("chromedriver starts");
        let address: SocketAddr = format!("127.0.0.1:{port}").parse().expect("address");
        let mut client = Client::new(address);
        let deadline = Instant::now() + Duration::from_secs(20);
        loop {
            if let Ok(r) = client.request("GET", "/status", None)
                && r.json()["value"]["ready"] == json!(true)
            {
                break;
            }
            assert!(
                Instant::now() < deadline,
                "chromedriver did not become ready"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        let profile = tempfile::tempdir().expect("a profile directory");
        let args = vec![
            "--headless".to_string(),
            "--no-sandbox".into(),
            "--disable-gpu".into(),
            "--disable-quic".into(),
            "--no-first-run".into(),
            "--disable-background-networking".into(),
            "--disable-component-update".into(),
            "--disable-sync".into(),
            "--disable-dev-shm-usage".into(),
            "--force-device-scale-factor=1".into(),
            // The tempo plan's drum: an AudioContext runs (its clock advances) without a
            // click on the page first.
            "--autoplay-policy=no-user-gesture-required".into(),
            format!("--window-size={width},{height}"),
            format!("--user-data-dir={}", profile.path().display()),
        ];
        let caps = json!({ "capabilities": { "alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": { "binary": chromium, "args": args },
        }}});
        let r = client
            .post_json("/session", &caps)
            .expect("chromedriver answers");
        let session = r.json()["value"]["sessionId"]
            .as_str()
            .unwrap_or_else(|| panic!("no session: {}", String::from_utf8_lossy(&r.body)))
            .to_string();
        Browser {
            driver,
            client,
            session,
            _profile: profile,
        }
    }

    /// CPU time (user + system, in seconds) spent so far by chromedriver and every process
    /// below it (the browser, its renderers, its GPU process), read from Linux's /proc: a
    /// measure of the page's work that the machine's load does not inflate. 0 without /proc.
    pub fn cpu_seconds(&self) -> f64 {
        let mut pending = vec![self.driver.id()];
        let mut ticks = 0u64;
        while let Some(pid) = pending.pop() {
            if let Ok(stat) = std::fs::read_to_string(format!("/proc/{pid}/stat")) {
                // The fields after the command name, which may itself hold spaces.
                let fields: Vec<&str> = stat
                    .rsplit_once(')')
                    .map_or("", |(_, rest)| rest)
                    .split_whitespace()
                    .collect();
                // utime and stime, the 14th and 15th fields of the line.
                for k in [11, 12] {
                    ticks += fields
                        .get(k)
                        .and_then(|f| f.parse::<u64>().ok())
                        .unwrap_or(0);
                }
            }
            if let Ok(tasks) = std::fs::read_dir(format!("/proc/{pid}/task")) {
                for task in tasks.flatten() {
                    let children =
                        std::fs::read_to_string(task.path().join("children")).unwrap_or_default();
                    pending.extend(
                        children
                            .split_whitespace()
                            .filter_map(|c| c.parse::<u32>().ok()),
                    );
                }
            }
        }
        // /proc counts in USER_HZ, 100 per second on Linux.
        ticks as f64 / 100.0
    }

    /// One WebDriver command; its `value`, or a panic with the driver's message.
    pub fn command(&mut self, method: &str, path: &str, body: Option<Value>) -> Value {
        let path = format!("/session/{}{path}", self.session);
        let body = body.map(|b| b.to_string());
        let r = self
            .client
            .request(method, &path, body.as_deref().map(str::as_bytes))
            .expect("chromedriver answers");
        let v = r.json();
        assert!(
            r.status == 200,
            "{method} {path}: {} {}",
            r.status,
            String::from_utf8_lossy(&r.body)
        );
        v["value"].clone()
    }

    /// Lay pages out in a viewport of exactly `width` × `height` CSS pixels at one device
    /// pixel per CSS pixel, as a phone's screen (overlay scrollbars, the viewport meta tag
    /// obeyed): headless chromium keeps its windows at least 500 px wide, so a narrower
    /// `--window-size` alone does not give a phone's width. Chromium's DevTools command
    /// `Emulation.setDeviceMetricsOverride`, through chromedriver; it lasts for the session.
    pub fn phone_viewport(&mut self, width: u32, height: u32) {
        self.command(
            "POST",
            "/goog/cdp/execute",
            Some(json!({
                "cmd": "Emulation.setDeviceMetricsOverride",
                "params": { "width": width, "height": height, "deviceScaleFactor": 1, "mobile": true },
            })),
        );
    }

    /// Load a page.
    pub fn goto(&mut self, url: &str) {
        self.command("POST", "/url", Some(json!({ "url": url })));
    }

    /// Run a script (its `return` value).
    pub fn execute(&mut self, script: &str, args: Value) -> Value {
        self.command(
            "POST",
            "/execute/sync",
            Some(json!({ "script": script, "args": args })),
        )
    }

    /// Run an asynchronous script: it calls `arguments[arguments.length - 1]` with its result.
    pub fn execute_async(&mut self, script: &str, args: Value) -> Value {
        self.command(
            "POST",
            "/execute/async",
            Some(json!({ "script": script, "args": args })),
        )
    }

    /// Set the script timeout.
    pub fn script_timeout(&mut self, ms: u64) {
        self.command("POST", "/timeouts", Some(json!({ "script": ms })));
    }

    /// Poll `script` until it returns something truthy, at most `timeout`.
    pub fn wait_for(&mut self, script: &str, timeout: Duration) -> Value {
        let deadline = Instant::now() + timeout;
        loop {
            let v = self.execute(script, json!([]));
            if !(v.is_null() || v == json!(false) || v == json!("")) {
                return v;
            }
            assert!(Instant::now() < deadline, "timed out waiting for: {script}");
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// The element matching a CSS selector.
    pub fn find(&mut self, css: &str) -> String {
        let v = self.command(
            "POST",
            "/element",
            Some(json!({ "using": "css selector", "value": css })),
        );
        v[ELEMENT]
            .as_str()
            .expect("an element reference")
            .to_string()
    }

    /// Click an element.
    pub fn click(&mut self, element: &str) {
        self.command(
            "POST",
            &format!("/element/{element}/click"),
            Some(json!({})),
        );
    }

    /// Clear an input.
    pub fn clear(&mut self, element: &str) {
        self.command(
            "POST",
            &format!("/element/{element}/clear"),
            Some(json!({})),
        );
    }

    /// Type into an element.
    pub fn send_keys(&mut self, element: &str, text: &str) {
        self.command(
            "POST",
            &format!("/element/{element}/value"),
            Some(json!({ "text": text })),
        );
    }

    /// An element's visible text.
    pub fn text(&mut self, element: &str) -> String {
        self.command("GET", &format!("/element/{element}/text"), None)
            .as_str()
            .unwrap_or("")
            .to_string()
    }

    /// An element's rectangle (x, y, width, height) in CSS pixels.
    pub fn rect(&mut self, element: &str) -> (f64, f64, f64, f64) {
        let v = self.command("GET", &format!("/element/{element}/rect"), None);
        let f = |k: &str| v[k].as_f64().unwrap_or(f64::NAN);
        (f("x"), f("y"), f("width"), f("height"))
    }

    /// Press the mouse at (x0, y0) relative to the element's centre, move to (x1, y1) in
    /// steps, release.
    pub fn drag(&mut self, element: &str, from: (i64, i64), to: (i64, i64)) {
        let origin = json!({ ELEMENT: element });
        let mut actions = vec![
            json!({ "type": "pointerMove", "duration": 0, "origin": origin, "x": from.0, "y": from.1 }),
            json!({ "type": "pointerDown", "button": 0 }),
        ];
        for k in 1..=5 {
            let x = from.0 + (to.0 - from.0) * k / 5;
            let y = from.1 + (to.1 - from.1) * k / 5;
            actions.push(
                json!({ "type": "pointerMove", "duration": 50, "origin": origin, "x": x, "y": y }),
            );
        }
        actions.push(json!({ "type": "pointerUp", "button": 0 }));
        self.command(
            "POST",
            "/actions",
            Some(json!({ "actions": [{
                "type": "pointer", "id": "mouse", "parameters": { "pointerType": "mouse" },
                "actions": actions,
            }]})),
        );
        self.command("DELETE", "/actions", None);
    }

    /// A PNG screenshot of an element.
    pub fn element_screenshot(&mut self, element: &str) -> Vec<u8> {
        let v = self.command("GET", &format!("/element/{element}/screenshot"), None);
        base64_decode(v.as_str().expect("base64 PNG"))
    }

    /// A PNG screenshot of the window.
    pub fn screenshot(&mut self) -> Vec<u8> {
        let v = self.command("GET", "/screenshot", None);
        base64_decode(v.as_str().expect("base64 PNG"))
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        let path = format!("/session/{}", self.session);
        let _ = self.client.request("DELETE", &path, None);
        let _ = self.driver.kill();
        let _ = self.driver.wait();
    }
}

/// Standard base64 (with padding, whitespace ignored).
pub fn base64_decode(text: &str) -> Vec<u8> {
    let value = |c: u8| -> Option<u32> {
        Some(match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            _ => return None,
        } as u32)
    };
    let mut out = Vec::with_capacity(text.len() * 3 / 4);
    let (mut acc, mut bits) = (0u32, 0);
    for c in text.bytes() {
        let Some(v) = value(c) else { continue };
        acc = (acc << 6) | v;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    out
}

/// An RGB image decoded from PNG bytes: (width, height, RGBA rows).
pub fn decode_png(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND);
    let mut reader = decoder.read_info().expect("a PNG");
    let mut buf = vec![0; reader.output_buffer_size().expect("a size")];
    let info = reader.next_frame(&mut buf).expect("a frame");
    let channels = info.color_type.samples();
    let mut rgba = Vec::with_capacity((info.width * info.height * 4) as usize);
    for px in buf[..info.buffer_size()].chunks(channels) {
        match channels {
            4 => rgba.extend_from_slice(px),
            3 => rgba.extend_from_slice(&[px[0], px[1], px[2], 255]),
            _ => rgba.extend_from_slice(&[px[0], px[0], px[0], 255]),
        }
    }
    (info.width, info.height, rgba)
}
