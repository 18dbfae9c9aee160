//! Turning a figure into files: plotters lays it out as SVG, resvg rasterises that SVG into
//! the PNG, so the two files always show the same picture. Files are written atomically.

use std::path::{Path, PathBuf};

use glam::DVec2;
use plotters::coord::Shift;
use plotters::prelude::*;
use resvg::{tiny_skia, usvg};

use crate::error::{PlotError, Result, draw_err};
use crate::fonts::Font;
use crate::lang::Lang;

/// A drawing area of the SVG backend: what every figure draws into.
pub type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// Default PNG resolution: two pixels per SVG unit, for print.
pub const DEFAULT_PNG_SCALE: f32 = 2.0;

/// How figures are labelled: the language and its font.
#[derive(Clone, Copy, Debug)]
pub struct Theme {
    /// Label language.
    pub lang: Lang,
    /// The font of every label.
    pub font: &'static Font,
}

impl Theme {
    /// The theme for `lang` with its default font; fails clearly if the font is missing.
    pub fn new(lang: Lang) -> Result<Self> {
        Ok(Self {
            lang,
            font: Font::for_lang(lang)?,
        })
    }

    /// Text of `size` SVG units in `colour`.
    pub fn text(&self, size: f64) -> TextStyle<'static> {
        let family: &'static str = &self.font.family;
        TextStyle::from((family, size)).color(&BLACK)
    }

    /// A figure title.
    pub fn title(&self) -> TextStyle<'static> {
        self.text(26.0)
    }

    /// A panel caption or a legend entry.
    pub fn caption(&self) -> TextStyle<'static> {
        self.text(20.0)
    }

    /// An axis description.
    pub fn axis(&self) -> TextStyle<'static> {
        self.text(19.0)
    }

    /// Tick labels and annotations.
    pub fn tick(&self) -> TextStyle<'static> {
        self.text(16.0)
    }

    /// The label in the theme's language.
    pub fn pick<'a>(&self, en: &'a str, zh: &'a str) -> &'a str {
        self.lang.pick(en, zh)
    }
}

/// The map from world coordinates (metres, or the plotted units) to SVG units in one panel:
/// `px = origin + scale · p` per axis (the y scale is negative: SVG y grows downwards).
#[derive(Clone, Debug, PartialEq)]
pub struct PanelMap {
    /// What the panel shows, e.g. "t = 60 s" or "zoom".
    pub name: String,
    /// SVG position of the world origin.
    pub origin: DVec2,
    /// SVG units per world unit, per axis.
    pub scale: DVec2,
}

impl PanelMap {
    /// SVG position of world point `p`.
    pub fn to_svg(&self, p: DVec2) -> DVec2 {
        self.origin + self.scale * p
    }
}

/// Where a figure put its panels, so callers (and tests) can find world points in the image.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Layout {
    /// Panels in drawing order.
    pub panels: Vec<PanelMap>,
}

impl Layout {
    /// The panel named `name`.
    pub fn panel(&self, name: &str) -> Option<&PanelMap> {
        self.panels.iter().find(|p| p.name == name)
    }
}

/// A figure: plain data that knows how to draw itself.
pub trait Figure {
    /// The file stem, e.g. `q1-formation`.
    fn stem(&self) -> String;
    /// Width and height in SVG units.
    fn size(&self) -> (u32, u32);
    /// Draw onto `root` (already filled with the background).
    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout>;
}

/// A figure as SVG text and PNG bytes.
#[derive(Clone, Debug)]
pub struct Rendered {
    /// The SVG document.
    pub svg: String,
    /// The PNG file's bytes.
    pub png: Vec<u8>,
    /// PNG pixels per SVG unit.
    pub png_scale: f32,
    /// Where the panels are, in SVG units.
    pub layout: Layout,
}

/// Draw `figure` into SVG and rasterise it into PNG at `png_scale` pixels per SVG unit.
pub fn render(figure: &dyn Figure, theme: &Theme, png_scale: f32) -> Result<Rendered> {
    let (w, h) = figure.size();
    let mut svg = String::new();
    let layout = {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&crate::colour::BACKGROUND.plotters())
            .map_err(draw_err)?;
        let layout = figure.draw(&root, theme)?;
        root.present().map_err(draw_err)?;
        layout
    };
    let svg = expand_fine_paths(&svg);
    let png = rasterise(&svg, theme, png_scale)?;
    Ok(Rendered {
        svg,
        png,
        png_scale,
        layout,
    })
}

/// Opens and separates the fields of a placeholder text of
/// [`crate::figures::fine_polyline`] (a private-use character, never in a label).
const FINE_PATH_MARK: char = '\u{e000}';

/// The text that stands in for a path with sub-unit vertices until [`expand_fine_paths`]:
/// stroke colour, width, dash pattern (empty: solid) and path data, in SVG units.
pub(crate) fn fine_path_placeholder(stroke: &str, width: u32, dash: &str, d: &str) -> String {
    let m = FINE_PATH_MARK;
    format!("{m}{stroke}{m}{width}{m}{dash}{m}{d}")
}

/// Replace every placeholder text of a fine path in `svg` by its `<path>` element.
fn expand_fine_paths(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len());
    let mut rest = svg;
    while let Some(at) = rest.find(FINE_PATH_MARK) {
        let (Some(start), Some(len)) = (rest[..at].rfind("<text"), rest[at..].find("</text>"))
        else {
            break;
        };
        // Plotters puts the text on a line of its own: trim the line breaks.
        let body = rest[at + FINE_PATH_MARK.len_utf8()..at + len].trim_end();
        out.push_str(&rest[..start]);
        if let [stroke, width, dash, d] = body.split(FINE_PATH_MARK).collect::<Vec<_>>()[..] {
            let dash = if dash.is_empty() {
                String::new()
            } else {
                format!(" stroke-dasharray=\"{dash}\"")
            };
            out.push_str(&format!(
                "<path fill=\"none\" stroke=\"{stroke}\" stroke-width=\"{width}\" \
                 stroke-linejoin=\"round\"{dash} d=\"{d}\"/>"
            ));
        }
        rest = &rest[at + len + "</text>".len()..];
    }
    out.push_str(rest);
    out
}

/// Rasterise an SVG document with the theme's font into PNG bytes.
pub fn rasterise(svg: &str, theme: &Theme, scale: f32) -> Result<Vec<u8>> {
    let options = usvg::Options {
        font_family: theme.font.family.clone(),
        fontdb: theme.font.db.clone(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).map_err(draw_err)?;
    let size = tree.size();
    let (w, h) = (
        (size.width() * scale).ceil() as u32,
        (size.height() * scale).ceil() as u32,
    );
    let mut pixmap = tiny_skia::Pixmap::new(w, h)
        .ok_or_else(|| PlotError::BadInput(format!("a {w}×{h} image is too large")))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    encode_opaque_png(&pixmap)
}

/// Encode a pixmap as an RGB PNG with png's fast compression. The pixmap was filled white
/// before drawing, so every pixel is opaque (premultiplied equals straight colour) and the
/// alpha channel carries nothing; flat colours on white compress well at the fast level, in
/// a fraction of the default level's time.
fn encode_opaque_png(pixmap: &tiny_skia::Pixmap) -> Result<Vec<u8>> {
    let rgb: Vec<u8> = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, pixmap.width(), pixmap.height());
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    let mut writer = encoder.write_header().map_err(draw_err)?;
    writer.write_image_data(&rgb).map_err(draw_err)?;
    writer.finish().map_err(draw_err)?;
    Ok(out)
}

/// The files written for one figure.
#[derive(Clone, Debug)]
pub struct Written {
    /// The SVG file.
    pub svg: PathBuf,
    /// The PNG file.
    pub png: PathBuf,
    /// Where the panels are, in SVG units.
    pub layout: Layout,
    /// PNG pixels per SVG unit.
    pub png_scale: f32,
}

/// Render `figure` and write `<dir>/<stem>.svg` and `<dir>/<stem>.png`.
pub fn write_figure(
    figure: &dyn Figure,
    theme: &Theme,
    dir: &Path,
    png_scale: f32,
) -> Result<Written> {
    let rendered = render(figure, theme, png_scale)?;
    let stem = figure.stem();
    let svg = dir.join(format!("{stem}.svg"));
    let png = dir.join(format!("{stem}.png"));
    write_atomic(&svg, rendered.svg.as_bytes())?;
    write_atomic(&png, &rendered.png)?;
    Ok(Written {
        svg,
        png,
        layout: rendered.layout,
        png_scale,
    })
}

/// Write `bytes` to `path` through a temporary file in the same directory and a rename, so
/// that no half-written file is ever left at `path`: the program's one atomic writer, whose
/// temporaries an interrupt removes and a later run sweeps.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    dragon_io::write_atomic(path, bytes).map_err(|source| PlotError::Io {
        path: path.to_path_buf(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fine_path_placeholders_become_paths_in_place() {
        let text = fine_path_placeholder("#1f77b4", 2, "12 9", "M1.25 2.50L3.75 4.00");
        let svg =
            format!("<svg>\n<circle/>\n<text x=\"1\" y=\"2\">\n{text}\n</text>\n<rect/>\n</svg>");
        let out = expand_fine_paths(&svg);
        assert_eq!(
            out,
            "<svg>\n<circle/>\n<path fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\" \
             stroke-linejoin=\"round\" stroke-dasharray=\"12 9\" d=\"M1.25 2.50L3.75 4.00\"/>\n\
             <rect/>\n</svg>"
        );
        // Ordinary text is left alone.
        let plain = "<svg><text x=\"1\">p* = 0.45 m</text></svg>";
        assert_eq!(expand_fine_paths(plain), plain);
    }
}
