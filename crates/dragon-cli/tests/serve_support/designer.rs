//! What the route designer's browser tests share: the real `dragon serve` with chromium on
//! its page (failing under `CI=true` when either is missing, skipped otherwise), an HTTP
//! client of the same server, the figure-eight they build on, and the waits for the page
//! to show the current route's performance.

use std::time::Duration;

use serde_json::{Value, json};

use super::Served;
use super::client::Client;
use super::webdriver::{Browser, browser_or_skip};

/// The figure-eight of the designer tests, the one the serve crate's API tests use too.
pub const FIGURE_EIGHT_TOML: &str =
    include_str!("../../../dragon-serve/tests/support/figure-eight.toml");

/// The page of a served `dragon serve`, open in chromium.
pub struct DesignerPage {
    /// The browser on the page.
    pub b: Browser,
    /// A client of the same server, for the answers the page must agree with.
    pub api: Client,
    served: Served,
}

impl DesignerPage {
    /// The page at 1400 × 1000, or `None` when the test is skipped (no browser, not CI).
    pub fn open(test: &str) -> Option<DesignerPage> {
        Self::open_sized(test, 1400, 1000)
    }

    /// The page at `width` × `height` (below 500 px wide, as a phone's viewport: see
    /// [`Browser::phone_viewport`]), its first formation drawn; the answers of questions
    /// 2-5 are not asked again, so that their searches do not hold the server's slow slots
    /// while the performance checks wait.
    pub fn open_sized(test: &str, width: u32, height: u32) -> Option<DesignerPage> {
        let (chromium, driver) = browser_or_skip(test)?;
        let served = Served::start(&[]);
        let api = Client::new(served.address);
        let mut b = Browser::start(&chromium, &driver, width, height);
        if width < 500 {
            b.phone_viewport(width, height);
        }
        open_page(&mut b, &served.url);
        // The window's width is the page's (its height holds the browser's own bars too).
        let inner = b.execute("return window.innerWidth;", json!([]));
        assert_eq!(inner, json!(width), "the page's viewport");
        Some(DesignerPage { b, api, served })
    }

    /// The server's page URL.
    pub fn url(&self) -> String {
        self.served.url.clone()
    }

    /// Paste a route file into the page's route box and apply it; returns the performance
    /// the page then shows for it.
    pub fn load_route_toml(&mut self, toml: &str) -> Value {
        self.b.execute(
            "document.getElementById('route-toml').value = arguments[0];
             document.getElementById('route-apply').click();",
            json!([toml]),
        );
        self.b.wait_for(
            "const s = explorer.state; return s.designed && s.previewRoute === JSON.stringify(explorer.designer.table()) && s.frame;",
            Duration::from_secs(60),
        );
        wait_for_current_perform(&mut self.b)
    }

    /// The figure-eight, loaded; returns the performance the page shows for it.
    pub fn load_figure_eight(&mut self) -> Value {
        self.load_route_toml(FIGURE_EIGHT_TOML)
    }

    /// Close the browser and stop the server, which must exit cleanly.
    pub fn close(self) {
        drop(self.b);
        let status = self.served.interrupt();
        assert!(status.success(), "dragon serve exited with {status}");
    }
}

/// Open the page and wait until its first formation is drawn, with the answers of questions
/// 2-5 no longer asked on changes.
pub fn open_page(b: &mut Browser, url: &str) {
    b.goto(url);
    b.wait_for(
        "return window.explorer && explorer.state.frame && explorer.state.info",
        Duration::from_secs(30),
    );
    b.execute(
        "document.getElementById('auto-answers').checked = false;",
        json!([]),
    );
}

/// Replace an input's text by typing: select all, then the new text.
pub fn retype(b: &mut Browser, css: &str, text: &str) {
    let el = b.find(css);
    b.click(&el);
    b.send_keys(&el, &format!("\u{E009}a\u{E009}{text}"));
}

/// Wait until the page shows the performance of the route the designer holds now.
pub fn wait_for_current_perform(b: &mut Browser) -> Value {
    let deadline = std::time::Instant::now() + Duration::from_secs(180);
    loop {
        let v = b.execute(
            "const s = explorer.state; const p = document.getElementById('perform-summary');
             return s.perform && p.dataset.route === JSON.stringify(explorer.designer.table())
               && s.perform.route === JSON.stringify(s.config.route) && s.perform.value;",
            json!([]),
        );
        if v.is_object() {
            return v;
        }
        if std::time::Instant::now() > deadline {
            let why = b.execute(
                "const s = explorer.state; return { summary: document.getElementById('perform-summary').textContent,
                   route: JSON.stringify(explorer.designer.table()), config: JSON.stringify(s.config.route),
                   perform: s.perform && s.perform.route, error: s.performError, preview: s.previewRoute, msg: document.getElementById('global-msg').textContent };",
                json!([]),
            );
            panic!("no performance shown for the current route: {why:#}");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// The window sizes every layout check of the designer runs at: a desk's screen and a phone's.
pub const SIZES: [(u32, u32); 2] = [(1400, 900), (390, 844)];

/// An element's box on the page, in CSS pixels (its `getBoundingClientRect()`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub left: f64,
    pub top: f64,
    pub right: f64,
    pub bottom: f64,
}

impl Rect {
    /// A box from the JSON object `{ left, top, right, bottom }` (or `{ x, y, w, h }`).
    pub fn of(v: &Value) -> Rect {
        let g = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("no {k} in {v}"));
        if v.get("left").is_some() {
            Rect {
                left: g("left"),
                top: g("top"),
                right: g("right"),
                bottom: g("bottom"),
            }
        } else {
            Rect {
                left: g("x"),
                top: g("y"),
                right: g("x") + g("w"),
                bottom: g("y") + g("h"),
            }
        }
    }

    /// Whether the two boxes share any area (touching edges do not count).
    pub fn meets(&self, other: &Rect) -> bool {
        const EPS: f64 = 0.01;
        self.left < other.right - EPS
            && other.left < self.right - EPS
            && self.top < other.bottom - EPS
            && other.top < self.bottom - EPS
    }

    pub fn width(&self) -> f64 {
        self.right - self.left
    }

    pub fn height(&self) -> f64 {
        self.bottom - self.top
    }
}

/// The boxes of every element matching `css`, with their text, in document order.
pub fn rects(b: &mut Browser, css: &str) -> Vec<(String, Rect)> {
    let v = b.execute(
        "return [...document.querySelectorAll(arguments[0])].map((e) => {
           const r = e.getBoundingClientRect();
           return { text: e.textContent, left: r.left, top: r.top, right: r.right, bottom: r.bottom };
         });",
        json!([css]),
    );
    v.as_array()
        .unwrap()
        .iter()
        .map(|r| (r["text"].as_str().unwrap_or("").to_string(), Rect::of(r)))
        .collect()
}

/// The first pair of boxes that meet, if any.
pub fn first_overlap(boxes: &[(String, Rect)]) -> Option<(String, String)> {
    for (i, (ta, a)) in boxes.iter().enumerate() {
        for (tb, bb) in &boxes[i + 1..] {
            if a.meets(bb) {
                return Some((format!("{ta:?} {a:?}"), format!("{tb:?} {bb:?}")));
            }
        }
    }
    None
}

/// Let two animation frames pass, so that what changed is drawn.
pub fn next_frames(b: &mut Browser) {
    b.execute_async(
        "const done = arguments[0]; requestAnimationFrame(() => requestAnimationFrame(() => done(true)));",
        json!([]),
    );
}

/// Count the page's requests from now on: every `fetch` of `/api/...` is recorded in
/// `window.apiLog` as `{ endpoint, status }` (status `null` until its answer is in).
pub fn log_api_requests(b: &mut Browser) {
    b.execute(
        "window.apiLog = [];
         if (!window.fetch.logged) {
           const plain = window.fetch;
           window.fetch = function (url, options) {
             const entry = { endpoint: String(url).replace(/^.*\\/api\\//, ''), status: null };
             if (String(url).includes('/api/')) window.apiLog.push(entry);
             return plain.call(this, url, options).then((r) => { entry.status = r.status; return r; });
           };
           window.fetch.logged = true;
         }",
        json!([]),
    );
}

/// The requests logged since [`log_api_requests`].
pub fn api_log(b: &mut Browser) -> Vec<(String, Option<u64>)> {
    let v = b.execute("return window.apiLog;", json!([]));
    v.as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["endpoint"].as_str().unwrap_or("").to_string(),
                e["status"].as_u64(),
            )
        })
        .collect()
}
