//! The page, compiled into the binary: HTML, CSS, JavaScript and one font with no external
//! reference, so the explorer works with no network at all. Nothing else is ever served.
//!
//! The font is a subset of WenQuanYi Micro Hei (Apache-2.0, licence in
//! `page/fonts/LICENSE-wqy-microhei.txt`) with only the CJK characters the page can show,
//! made by `scripts/subset-font.sh`: without it a machine with no CJK font draws the title
//! and every bench name as empty boxes.

/// One embedded file.
#[derive(Clone, Copy, Debug)]
pub struct Asset {
    /// Its `Content-Type`.
    pub content_type: &'static str,
    /// Its bytes.
    pub body: &'static [u8],
}

/// The page.
pub const INDEX_HTML: &str = include_str!("page/index.html");
/// Its style sheet.
pub const APP_CSS: &str = include_str!("page/app.css");
/// Its main script, an ES module that imports the others.
pub const APP_JS: &str = include_str!("page/app.js");
/// The page's ES modules by their path, the main one first: the drawing module is the one
/// `dragon animate`'s page inlines, so the drawing code exists once.
pub const MODULES: [(&str, &str); 23] = [
    ("/app.js", APP_JS),
    ("/form.js", include_str!("page/form.js")),
    ("/view.js", include_str!("page/view.js")),
    ("/pointer.js", include_str!("page/pointer.js")),
    ("/scene.js", include_str!("page/scene.js")),
    ("/frames.js", include_str!("page/frames.js")),
    ("/clock.js", include_str!("page/clock.js")),
    ("/tempo.js", include_str!("page/tempo.js")),
    ("/perform.js", include_str!("page/perform.js")),
    ("/venue.js", include_str!("page/venue.js")),
    ("/hall_fit.js", include_str!("page/hall_fit.js")),
    ("/answers.js", include_str!("page/answers.js")),
    ("/downloads.js", include_str!("page/downloads.js")),
    ("/share.js", include_str!("page/share.js")),
    ("/api.js", include_str!("page/api.js")),
    ("/draw.js", dragon_plot::animate::DRAW_JS),
    ("/colours.js", include_str!("page/colours.js")),
    ("/label.js", include_str!("page/label.js")),
    ("/designer.js", include_str!("page/designer.js")),
    ("/examples.js", include_str!("page/examples.js")),
    ("/toml.js", include_str!("page/toml.js")),
    ("/ahead.js", include_str!("page/ahead.js")),
    ("/drum.js", include_str!("page/drum.js")),
];
/// The CJK subset font, WOFF2.
pub const CJK_FONT_WOFF2: &[u8] = include_bytes!("page/fonts/wqy-microhei-subset.woff2");
/// The characters the font holds, one a line, as `scripts/subset-font.sh` gathered them.
pub const CJK_FONT_CHARS: &str = include_str!("page/fonts/cjk-subset.txt");

/// The asset served at `path`, if there is one.
pub fn find(path: &str) -> Option<Asset> {
    let (content_type, body) = match path {
        "/" | "/index.html" => ("text/html; charset=utf-8", INDEX_HTML.as_bytes()),
        "/app.css" => ("text/css; charset=utf-8", APP_CSS.as_bytes()),
        path if path.ends_with(".js") => {
            let (_, text) = MODULES.iter().find(|(p, _)| *p == path)?;
            ("text/javascript; charset=utf-8", text.as_bytes())
        }
        "/cjk.woff2" => ("font/woff2", CJK_FONT_WOFF2),
        "/favicon.ico" => ("image/svg+xml", FAVICON.as_bytes()),
        _ => return None,
    };
    Some(Asset { content_type, body })
}

const FAVICON: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 16 16"><circle cx="8" cy="8" r="7" fill="#c0392b"/></svg>"##;

#[cfg(test)]
mod tests {
    use super::*;

    /// The characters the subset font must hold: ideographs, CJK punctuation and full-width
    /// forms, which DejaVu Sans lacks.
    fn is_cjk(c: char) -> bool {
        matches!(c as u32, 0x2E80..=0x9FFF | 0xF900..=0xFAFF | 0xFF00..=0xFFEF)
    }

    #[test]
    fn the_subset_font_holds_every_cjk_character_the_page_and_the_bench_names_use() {
        let held: Vec<char> = CJK_FONT_CHARS
            .lines()
            .filter_map(|l| l.chars().next())
            .collect();
        let mut shown = String::new();
        shown.push_str(INDEX_HTML);
        shown.push_str(APP_CSS);
        for (_, text) in MODULES {
            shown.push_str(text);
        }
        // Every naming case: the head, body benches, the tail and the tail's rear handle.
        let dragon = dragon_io::Config::default()
            .dragon()
            .expect("contest dragon");
        for h in 0..dragon.handles() {
            shown.push_str(&dragon.handle_name(h));
        }
        for b in 0..dragon.benches() {
            shown.push_str(&dragon.bench_name(b));
        }
        let missing: String = shown
            .chars()
            .filter(|&c| is_cjk(c) && !held.contains(&c))
            .collect();
        assert!(
            missing.is_empty(),
            "run scripts/subset-font.sh: the embedded font lacks {missing:?}"
        );
        let unused: String = held.iter().filter(|&&c| !shown.contains(c)).collect();
        assert!(
            unused.is_empty(),
            "run scripts/subset-font.sh: the embedded font holds {unused:?}, which nothing shows"
        );
    }

    #[test]
    fn every_module_the_page_imports_is_served() {
        for (path, text) in MODULES {
            for line in text.lines().filter(|l| l.starts_with("import ")) {
                let from = line.split('"').nth(1).expect("a quoted module path");
                let served = find(from.trim_start_matches('.'))
                    .unwrap_or_else(|| panic!("{path} imports {from}, not served"));
                assert_eq!(served.content_type, "text/javascript; charset=utf-8");
            }
        }
        assert!(INDEX_HTML.contains(r#"<script type="module" src="/app.js">"#));
    }

    #[test]
    fn the_font_is_served_as_woff2() {
        let font = find("/cjk.woff2").expect("served");
        assert_eq!(font.content_type, "font/woff2");
        assert_eq!(&font.body[..4], b"wOF2");
        assert!(font.body.len() < 20_000, "{} bytes", font.body.len());
    }
}
