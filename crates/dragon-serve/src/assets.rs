//! The page, compiled into the binary: HTML, CSS and JavaScript with no external reference,
//! so the explorer works with no network at all. Nothing else is ever served.

/// One embedded file.
#[derive(Clone, Copy, Debug)]
pub struct Asset {
    /// Its `Content-Type`.
    pub content_type: &'static str,
    /// Its text.
    pub body: &'static str,
}

/// The page.
pub const INDEX_HTML: &str = include_str!("page/index.html");
/// Its style sheet.
pub const APP_CSS: &str = include_str!("page/app.css");
/// Its script.
pub const APP_JS: &str = include_str!("page/app.js");

/// The asset served at `path`, if there is one.
pub fn find(path: &str) -> Option<Asset> {
    let (content_type, body) = match path {
        "/" | "/index.html" => ("text/html; charset=utf-8", INDEX_HTML),
        "/app.css" => ("text/css; charset=utf-8", APP_CSS),
        "/app.js" => ("text/javascript; charset=utf-8", APP_JS),
        "/favicon.ico" => ("image/svg+xml", FAVICON),
        _ => return None,
    };
    Some(Asset { content_type, body })
}

const FAVICON: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 16 16"><circle cx="8" cy="8" r="7" fill="#c0392b"/></svg>"##;
