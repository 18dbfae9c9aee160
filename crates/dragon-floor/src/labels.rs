//! Text on the sheet: how wide a label is in the sheet's font, the box it covers, and a
//! placer that keeps every label inside its region and clear of the labels already placed.
//!
//! Widths are the sum of the glyphs' advances (no kerning, which only narrows), and a box
//! spans from 0.8 em above the baseline to 0.25 em below it, more than any Latin or CJK glyph
//! of the fonts used reaches; so boxes that do not meet here do not meet when rendered.

use ab_glyph::{Font as _, FontRef};
use dragon_core::DVec2;

/// Clear space kept between two labels, in sheet millimetres.
pub const GAP_MM: f64 = 0.3;

/// An axis-aligned box on the sheet, in millimetres (y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextBox {
    /// Top-left corner.
    pub lo: DVec2,
    /// Bottom-right corner.
    pub hi: DVec2,
}

impl TextBox {
    /// Whether the two boxes, each grown by half of `gap_mm`, overlap.
    pub fn meets(&self, other: &TextBox, gap_mm: f64) -> bool {
        self.lo.x < other.hi.x + gap_mm
            && other.lo.x < self.hi.x + gap_mm
            && self.lo.y < other.hi.y + gap_mm
            && other.lo.y < self.hi.y + gap_mm
    }

    /// Whether `inner` lies wholly inside this box.
    pub fn holds(&self, inner: &TextBox) -> bool {
        inner.lo.x >= self.lo.x
            && inner.lo.y >= self.lo.y
            && inner.hi.x <= self.hi.x
            && inner.hi.y <= self.hi.y
    }
}

/// How text is anchored at its position, as SVG's `text-anchor`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// The position is the text's left end.
    Start,
    /// The position is its middle.
    Middle,
    /// The position is its right end.
    End,
}

impl Anchor {
    /// The SVG keyword.
    pub fn svg(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

/// Text widths in the sheet's font.
pub struct Metrics {
    font: Option<FontRef<'static>>,
}

impl Metrics {
    /// The metrics of the font file `data`; a file that cannot be read falls back to one em
    /// per character, wider than any glyph.
    pub fn new(data: &'static [u8]) -> Self {
        Self {
            font: FontRef::try_from_slice(data).ok(),
        }
    }

    /// The width of `text` at `size_mm`, in millimetres.
    pub fn width_mm(&self, text: &str, size_mm: f64) -> f64 {
        let Some(font) = &self.font else {
            return text.chars().count() as f64 * size_mm;
        };
        let em = f64::from(font.units_per_em().unwrap_or(1000.0));
        let units: f64 = text
            .chars()
            .map(|c| f64::from(font.h_advance_unscaled(font.glyph_id(c))))
            .sum();
        // A bold face, where one is drawn, is a few per cent wider than the regular one
        // measured here.
        1.06 * units / em * size_mm
    }

    /// The box `text` covers at `at` (its baseline), anchored so, at `size_mm`.
    pub fn text_box(&self, at: DVec2, size_mm: f64, anchor: Anchor, text: &str) -> TextBox {
        let w = self.width_mm(text, size_mm);
        let left = match anchor {
            Anchor::Start => at.x,
            Anchor::Middle => at.x - 0.5 * w,
            Anchor::End => at.x - w,
        };
        TextBox {
            lo: DVec2::new(left, at.y - 0.8 * size_mm),
            hi: DVec2::new(left + w, at.y + 0.25 * size_mm),
        }
    }
}

/// The labels placed so far.
#[derive(Default)]
pub struct Placer {
    placed: Vec<TextBox>,
}

impl Placer {
    /// Whether `b` lies inside `region` and clear of every label placed.
    pub fn fits(&self, region: &TextBox, b: &TextBox) -> bool {
        region.holds(b) && !self.placed.iter().any(|p| p.meets(b, GAP_MM))
    }

    /// Record `b` as taken.
    pub fn take(&mut self, b: TextBox) {
        self.placed.push(b);
    }

    /// Every box taken, in order.
    pub fn boxes(&self) -> &[TextBox] {
        &self.placed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tb(x0: f64, y0: f64, x1: f64, y1: f64) -> TextBox {
        TextBox {
            lo: DVec2::new(x0, y0),
            hi: DVec2::new(x1, y1),
        }
    }

    #[test]
    fn boxes_meet_within_the_gap_and_not_beyond() {
        let a = tb(0.0, 0.0, 10.0, 3.0);
        assert!(a.meets(&tb(10.1, 0.0, 12.0, 3.0), GAP_MM));
        assert!(!a.meets(&tb(10.5, 0.0, 12.0, 3.0), GAP_MM));
        assert!(tb(0.0, 0.0, 20.0, 20.0).holds(&a));
        assert!(!tb(1.0, 0.0, 20.0, 20.0).holds(&a));
    }

    #[test]
    fn a_label_is_refused_where_another_is_and_taken_elsewhere() {
        let region = tb(0.0, 0.0, 100.0, 100.0);
        let m = Metrics { font: None };
        let mut placer = Placer::default();
        let first = m.text_box(DVec2::new(10.0, 10.0), 2.0, Anchor::Start, "J1");
        assert_eq!(first, tb(10.0, 8.4, 14.0, 10.5));
        assert!(placer.fits(&region, &first));
        placer.take(first);
        let same = m.text_box(DVec2::new(12.0, 10.0), 2.0, Anchor::Middle, "J2");
        assert!(!placer.fits(&region, &same));
        let below = m.text_box(DVec2::new(10.0, 14.0), 2.0, Anchor::Start, "J2");
        assert!(placer.fits(&region, &below));
        let outside = m.text_box(DVec2::new(99.0, 50.0), 2.0, Anchor::Start, "J3");
        assert!(!placer.fits(&region, &outside));
    }
}
