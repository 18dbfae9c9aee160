//! Captions on animation frames: glyph coverage from ab_glyph blended into the pixmap.

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};
use resvg::tiny_skia::Pixmap;

use crate::colour::Rgb;

/// Where a caption is anchored horizontally.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Anchor {
    /// `x` is the left end.
    Left,
    /// `x` is the right end.
    Right,
}

/// A caption style: font, size and colour.
#[derive(Clone, Copy)]
pub(crate) struct Caption<'f> {
    /// The font.
    pub font: &'f FontRef<'static>,
    /// Size in pixels.
    pub size_px: f32,
    /// Colour.
    pub colour: Rgb,
}

impl Caption<'_> {
    /// Width in pixels of `text`.
    pub(crate) fn width_px(&self, text: &str) -> f32 {
        let f = self.font.as_scaled(PxScale::from(self.size_px));
        let mut w = 0.0;
        let mut prev = None;
        for c in text.chars() {
            let id = f.glyph_id(c);
            if let Some(p) = prev {
                w += f.kern(p, id);
            }
            w += f.h_advance(id);
            prev = Some(id);
        }
        w
    }

    /// Draw `text` with its baseline at `baseline_y`, anchored at `x`. The pixmap must be
    /// opaque: coverage is blended straight into its colour channels.
    pub(crate) fn draw(
        &self,
        pixmap: &mut Pixmap,
        text: &str,
        x: f32,
        baseline_y: f32,
        anchor: Anchor,
    ) {
        let scale = PxScale::from(self.size_px);
        let f = self.font.as_scaled(scale);
        let mut pen = match anchor {
            Anchor::Left => x,
            Anchor::Right => x - self.width_px(text),
        };
        let (pw, ph) = (pixmap.width() as i64, pixmap.height() as i64);
        let colour = self.colour;
        let data = pixmap.data_mut();
        let mut prev = None;
        for c in text.chars() {
            let id = f.glyph_id(c);
            if let Some(p) = prev {
                pen += f.kern(p, id);
            }
            let glyph = id.with_scale_and_position(scale, point(pen, baseline_y));
            pen += f.h_advance(id);
            prev = Some(id);
            let Some(outlined) = self.font.outline_glyph(glyph) else {
                continue;
            };
            let bounds = outlined.px_bounds();
            outlined.draw(|gx, gy, coverage| {
                let px = bounds.min.x as i64 + gx as i64;
                let py = bounds.min.y as i64 + gy as i64;
                if px < 0 || py < 0 || px >= pw || py >= ph {
                    return;
                }
                let i = 4 * (py * pw + px) as usize;
                let a = coverage.clamp(0.0, 1.0);
                for (k, v) in [colour.0, colour.1, colour.2].into_iter().enumerate() {
                    let old = data[i + k] as f32;
                    data[i + k] = (old + (v as f32 - old) * a).round() as u8;
                }
            });
        }
    }
}
