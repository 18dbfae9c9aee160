//! The animated GIF: frames rendered and LZW-compressed in parallel, in bounded batches,
//! then written in order with one global palette. Every frame after the first is stored as
//! its difference from the one before ([`frame_diff`](super::frame_diff)), so what did not
//! change (the route, the circle, the still parts of the dragon) is not stored again.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

use super::frame::{FrameRenderer, Palette};
use super::frame_diff::patch;
use super::{Animation, Progress};
use crate::colour;
use crate::error::{PlotError, Result, draw_err};
use crate::fonts::Font;
use crate::lang::Lang;
use crate::render::write_atomic;

/// How the GIF looks and plays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GifOptions {
    /// Frame width in pixels.
    pub width_px: u32,
    /// Frame height in pixels.
    pub height_px: u32,
    /// Frames per second of playback.
    pub fps: f64,
    /// Label language.
    pub lang: Lang,
}

impl Default for GifOptions {
    fn default() -> Self {
        Self {
            width_px: 640,
            height_px: 640,
            fps: 20.0,
            lang: Lang::En,
        }
    }
}

/// Frames rendered and compressed together, bounding memory to a few dozen frames.
const BATCH: usize = 48;

/// Delay of frame `k` in centiseconds, so that frame k starts at round(100 k / fps) and the
/// animation keeps time even when 100 / fps is not whole.
fn delay_cs(k: usize, fps: f64) -> u16 {
    let at = |k: usize| (100.0 * k as f64 / fps).round();
    (at(k + 1) - at(k)).clamp(1.0, 65535.0) as u16
}

/// The frames of a GIF, drawn one at a time: for encoding, checks and timing.
pub struct GifFrames<'a> {
    renderer: FrameRenderer<'a>,
    palette: Palette,
}

impl<'a> GifFrames<'a> {
    /// Lay out the frames of `perf` (draws the common background, builds the palette).
    pub fn new(perf: &'a Animation, options: &GifOptions) -> Result<Self> {
        let font = Font::for_lang(options.lang)?.glyphs()?;
        Ok(Self {
            renderer: FrameRenderer::new(
                perf,
                options.width_px,
                options.height_px,
                font,
                options.lang,
            )?,
            palette: Palette::new(&colour::speed_levels()),
        })
    }

    /// Frame `k` as RGBA bytes, before the palette.
    pub fn rgba(&self, k: usize) -> Vec<u8> {
        self.renderer.render(k).take()
    }

    /// Frame `k` as palette indices.
    pub fn indexed(&self, k: usize) -> Vec<u8> {
        self.palette.map(&self.renderer.render(k))
    }

    /// The pixel position of world point `p` in every frame.
    pub fn pixel(&self, p: glam::DVec2) -> glam::DVec2 {
        self.renderer.view.to_px(p)
    }
}

/// Encode the whole animation as GIF bytes.
pub fn gif_bytes(
    perf: &Animation,
    options: &GifOptions,
    progress: Progress<'_>,
) -> Result<Vec<u8>> {
    if !(options.fps.is_finite() && options.fps > 0.0 && options.fps <= 100.0) {
        return Err(PlotError::BadInput(format!(
            "{} frames per second: a GIF plays 0 to 100",
            options.fps
        )));
    }
    let frames = GifFrames::new(perf, options)?;
    let (renderer, palette) = (&frames.renderer, &frames.palette);
    let (w, h) = (options.width_px as u16, options.height_px as u16);
    let mut out = Vec::new();
    {
        let mut encoder = gif::Encoder::new(&mut out, w, h, &palette.bytes()).map_err(draw_err)?;
        encoder
            .set_repeat(gif::Repeat::Infinite)
            .map_err(draw_err)?;
        let total = perf.frames();
        let done = AtomicUsize::new(0);
        let transparent = palette.spare();
        // The frame before each batch's first, which that frame is a difference from.
        let mut before: Option<Vec<u8>> = None;
        for start in (0..total).step_by(BATCH) {
            let end = (start + BATCH).min(total);
            let indexed: Vec<Vec<u8>> = (start..end)
                .into_par_iter()
                .map(|k| palette.map(&renderer.render(k)))
                .collect();
            let frames: Vec<gif::Frame<'static>> = (0..indexed.len())
                .into_par_iter()
                .map(|i| {
                    let k = start + i;
                    let prev = if i == 0 {
                        before.as_ref()
                    } else {
                        Some(&indexed[i - 1])
                    };
                    let mut frame = match prev {
                        None => gif::Frame::from_indexed_pixels(w, h, indexed[i].clone(), None),
                        Some(prev) => {
                            let p = patch(prev, &indexed[i], w, h, transparent);
                            let mut f = gif::Frame::from_indexed_pixels(
                                p.width,
                                p.height,
                                p.pixels,
                                transparent,
                            );
                            (f.left, f.top) = (p.left, p.top);
                            f
                        }
                    };
                    // Each frame is drawn over the last, so unchanged pixels can stay.
                    frame.dispose = gif::DisposalMethod::Keep;
                    frame.delay = delay_cs(k, options.fps);
                    frame.make_lzw_pre_encoded();
                    progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
                    frame
                })
                .collect();
            for frame in &frames {
                encoder
                    .write_lzw_pre_encoded_frame(frame)
                    .map_err(draw_err)?;
            }
            before = indexed.into_iter().last();
        }
        encoder.into_inner().map_err(draw_err)?;
    }
    Ok(out)
}

/// Write the animation to `path` as a GIF (atomically).
pub fn write_gif(
    perf: &Animation,
    options: &GifOptions,
    path: &Path,
    progress: Progress<'_>,
) -> Result<()> {
    let bytes = gif_bytes(perf, options, progress)?;
    write_atomic(path, &bytes)
}

/// The pixel position of world point `p` in the GIF's frames, for checks.
pub fn gif_pixel(perf: &Animation, options: &GifOptions, p: glam::DVec2) -> Result<glam::DVec2> {
    Ok(GifFrames::new(perf, options)?.pixel(p))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_keep_time() {
        let total: u32 = (0..30).map(|k| delay_cs(k, 30.0) as u32).sum();
        assert_eq!(total, 100);
        assert_eq!(delay_cs(0, 20.0), 5);
    }
}
