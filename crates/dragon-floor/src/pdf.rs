//! The sheet as PDF: the same SVG, converted by svg2pdf, at 96 SVG pixels to the inch so the
//! page is the paper's true size and the scale holds on the printout. Text stays text, in
//! the label font, embedded as a subset (so `--lang zh` prints its Chinese labels).

use svg2pdf::usvg;

/// Why the PDF could not be made.
#[derive(Debug)]
pub struct PdfError(pub String);

impl std::fmt::Display for PdfError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "cannot make the PDF: {}", self.0)
    }
}

impl std::error::Error for PdfError {}

/// Convert `svg` to a one-page PDF, its text in the font `family` whose file is `font_data`.
pub fn svg_to_pdf(svg: &str, family: &str, font_data: &[u8]) -> Result<Vec<u8>, PdfError> {
    let mut options = usvg::Options {
        font_family: family.to_string(),
        ..usvg::Options::default()
    };
    {
        let db = options.fontdb_mut();
        db.load_font_data(font_data.to_vec());
        db.set_sans_serif_family(family);
    }
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| PdfError(e.to_string()))?;
    let page = svg2pdf::PageOptions { dpi: 96.0 };
    svg2pdf::to_pdf(&tree, svg2pdf::ConversionOptions::default(), page)
        .map_err(|e| PdfError(format!("{e:?}")))
}
