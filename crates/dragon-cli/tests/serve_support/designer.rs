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

    /// The page at `width` × `height`, its first formation drawn; the answers of questions
    /// 2-5 are not asked again, so that their searches do not hold the server's slow slots
    /// while the performance checks wait.
    pub fn open_sized(test: &str, width: u32, height: u32) -> Option<DesignerPage> {
        let (chromium, driver) = browser_or_skip(test)?;
        let served = Served::start(&[]);
        let api = Client::new(served.address);
        let mut b = Browser::start(&chromium, &driver, width, height);
        open_page(&mut b, &served.url);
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
