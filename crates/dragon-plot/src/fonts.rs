//! The label fonts: found on disk, loaded once per process, and handed both to plotters
//! (which measures text while laying out a figure) and to resvg (which draws it into the PNG).
//!
//! plotters keeps registered fonts for the life of the process and wants `'static` bytes, so
//! each font file is read once and kept.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use resvg::usvg::fontdb;

use crate::error::{PlotError, Result};
use crate::lang::Lang;

/// Fonts loaded so far, by path, so each is read and registered once per process.
static LOADED: Mutex<Vec<(PathBuf, &'static Font)>> = Mutex::new(Vec::new());

/// DejaVu Sans (Bitstream Vera licence, see fonts/DejaVuSans-LICENSE.txt), for English labels on
/// machines without fonts-dejavu-core.
static BUNDLED_SANS: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");
const BUNDLED_SANS_NAME: &str = "<bundled DejaVuSans.ttf>";

/// A label font, loaded and registered.
#[derive(Debug)]
pub struct Font {
    /// The family name, as written into SVG `font-family`.
    pub family: String,
    /// The font file's bytes (a TrueType font or collection; its first face is used).
    pub data: &'static [u8],
    /// The font as resvg sees it.
    pub(crate) db: Arc<fontdb::Database>,
}

impl Font {
    /// Where the font for `lang` is expected (Debian's fonts-dejavu-core, fonts-wqy-microhei).
    pub fn default_path(lang: Lang) -> &'static Path {
        Path::new(match lang {
            Lang::En => "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
            Lang::Zh => "/usr/share/fonts/truetype/wqy/wqy-microhei.ttc",
        })
    }

    /// The Debian package that provides the default font of `lang`.
    pub fn package(lang: Lang) -> &'static str {
        match lang {
            Lang::En => "fonts-dejavu-core",
            Lang::Zh => "fonts-wqy-microhei",
        }
    }

    /// The font for `lang` from its default place. English labels fall back to the DejaVu Sans
    /// shipped inside the binary (fonts/DejaVuSans.ttf, with its licence beside it), so figures
    /// need no system font; Chinese labels need the system's WenQuanYi Micro Hei.
    pub fn for_lang(lang: Lang) -> Result<&'static Font> {
        let path = Self::default_path(lang);
        if lang == Lang::En && !path.exists() {
            return Self::register(Path::new(BUNDLED_SANS_NAME), BUNDLED_SANS.to_vec());
        }
        Self::load(lang, path)
    }

    /// The font at `path`, for labels in `lang`; a missing file is [`PlotError::FontMissing`].
    ///
    /// Each file is read once per process; later calls return the same font.
    pub fn load(lang: Lang, path: &Path) -> Result<&'static Font> {
        let loaded = LOADED.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, font)) = loaded.iter().find(|(p, _)| p == path) {
            return Ok(font);
        }
        let bytes = std::fs::read(path).map_err(|_| PlotError::FontMissing {
            lang,
            path: path.to_path_buf(),
            package: Self::package(lang),
        })?;
        drop(loaded);
        Self::register(path, bytes)
    }

    /// Register font bytes under `path` (its name in the cache), once per process.
    fn register(path: &Path, bytes: Vec<u8>) -> Result<&'static Font> {
        let mut loaded = LOADED.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, font)) = loaded.iter().find(|(p, _)| p == path) {
            return Ok(font);
        }
        let invalid = || PlotError::FontInvalid {
            path: path.to_path_buf(),
        };
        let mut db = fontdb::Database::new();
        db.load_font_data(bytes.clone());
        let family = db
            .faces()
            .next()
            .and_then(|face| face.families.first())
            .map(|(name, _)| name.clone())
            .ok_or_else(invalid)?;
        db.set_sans_serif_family(family.clone());
        let data: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font(&family, plotters::style::FontStyle::Normal, data)
            .map_err(|_| invalid())?;
        let font: &'static Font = Box::leak(Box::new(Font {
            family,
            data,
            db: Arc::new(db),
        }));
        loaded.push((path.to_path_buf(), font));
        Ok(font)
    }

    /// The font as ab_glyph sees it, for drawing animation captions.
    pub(crate) fn glyphs(&self) -> Result<ab_glyph::FontRef<'static>> {
        ab_glyph::FontRef::try_from_slice(self.data)
            .map_err(|e| PlotError::Draw(format!("font {}: {e}", self.family)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_font_names_the_package() {
        let err = Font::load(Lang::Zh, Path::new("/nonexistent/wqy.ttc")).unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("fonts-wqy-microhei"), "{msg}");
        assert!(msg.contains("/nonexistent/wqy.ttc"), "{msg}");
    }

    #[test]
    fn bundled_font_registers() {
        let f = Font::register(Path::new(BUNDLED_SANS_NAME), BUNDLED_SANS.to_vec()).unwrap();
        assert_eq!(f.family, "DejaVu Sans");
    }

    #[test]
    fn english_font_loads_once() {
        let a = Font::for_lang(Lang::En).unwrap();
        let b = Font::for_lang(Lang::En).unwrap();
        assert!(std::ptr::eq(a, b));
        assert_eq!(a.family, "DejaVu Sans");
    }
}
