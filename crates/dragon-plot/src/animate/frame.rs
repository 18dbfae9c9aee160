//! One animation frame as pixels, drawn with tiny-skia, and the fixed 256-colour palette every
//! frame is mapped to.
//!
//! The palette holds every colour the frames draw with exactly (background, ink, route, the
//! 32 speed levels, the contact red) plus blends and a colour cube for anti-aliased edges and
//! text. A 64×64×64 lookup table maps any pixel to its nearest palette entry in one load, so
//! mapping a frame costs about as much as copying it.

use ab_glyph::FontRef;
use glam::DVec2;
use rayon::prelude::*;
use resvg::tiny_skia::{
    Color, FillRule, Paint, PathBuilder, Pixmap, Rect as SkRect, Stroke, StrokeDash, Transform,
};

use super::Animation;
use super::caption::{Anchor, Caption};
use super::speed_scale::SpeedScale;
use super::view::View;
use crate::colour::{self, Rgb, SPEED_LEVELS};
use crate::error::{PlotError, Result};
use crate::lang::Lang;

/// A palette of at most 256 colours and the lookup table into it.
pub(crate) struct Palette {
    colours: Vec<Rgb>,
    lut: Vec<u8>,
}

#[inline]
fn cell(r: u8, g: u8, b: u8) -> usize {
    ((r as usize >> 2) << 12) | ((g as usize >> 2) << 6) | (b as usize >> 2)
}

impl Palette {
    /// The palette for frames drawn with `levels` as the speed colours.
    pub(crate) fn new(levels: &[Rgb; SPEED_LEVELS]) -> Self {
        let keys: Vec<Rgb> = [colour::BACKGROUND, colour::INK, colour::PATH, colour::MARK]
            .into_iter()
            .chain(levels.iter().copied())
            .chain(levels.iter().map(|&c| c.mix(colour::INK, 0.5)))
            .chain(std::iter::once(colour::MARK.mix(colour::INK, 0.5)))
            .collect();
        let mut colours = keys.clone();
        colours.extend((1..16).map(|k| colour::INK.mix(colour::BACKGROUND, k as f64 / 16.0)));
        colours.extend(levels.iter().map(|&c| c.mix(colour::BACKGROUND, 0.5)));
        colours.push(colour::MARK.mix(colour::BACKGROUND, 0.5));
        for r in 0..5u8 {
            for g in 0..5u8 {
                for b in 0..5u8 {
                    colours.push(Rgb(r * 63, g * 63, b * 63));
                }
            }
        }
        colours.truncate(256);
        let mut lut = vec![0u8; 1 << 18];
        lut.par_chunks_mut(1 << 12)
            .enumerate()
            .for_each(|(r6, chunk)| {
                for (gb, slot) in chunk.iter_mut().enumerate() {
                    let (g6, b6) = (gb >> 6, gb & 63);
                    let c = [
                        (r6 * 4 + 2) as i32,
                        (g6 * 4 + 2) as i32,
                        (b6 * 4 + 2) as i32,
                    ];
                    let mut best = (i32::MAX, 0usize);
                    for (i, p) in colours.iter().enumerate() {
                        let d = [c[0] - p.0 as i32, c[1] - p.1 as i32, c[2] - p.2 as i32];
                        let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
                        if d2 < best.0 {
                            best = (d2, i);
                        }
                    }
                    *slot = best.1 as u8;
                }
            });
        // Colours drawn on purpose map to themselves, whatever is nearest to their cell centre.
        for (i, k) in keys.iter().enumerate() {
            lut[cell(k.0, k.1, k.2)] = i as u8;
        }
        Self { colours, lut }
    }

    /// The palette as `r, g, b, …` bytes, padded to a power of two for the GIF, with room
    /// for the [`spare`](Self::spare) index.
    pub(crate) fn bytes(&self) -> Vec<u8> {
        let n = (self.colours.len() + 1).min(256).next_power_of_two().max(2);
        let mut v: Vec<u8> = self.colours.iter().flat_map(|c| [c.0, c.1, c.2]).collect();
        v.resize(3 * n, 0);
        v
    }

    /// An index that no drawn colour maps to, for the GIF's transparent pixels; `None` when
    /// the palette is full.
    pub(crate) fn spare(&self) -> Option<u8> {
        u8::try_from(self.colours.len()).ok()
    }

    /// Palette index of an opaque pixel.
    #[inline]
    pub(crate) fn index(&self, r: u8, g: u8, b: u8) -> u8 {
        self.lut[cell(r, g, b)]
    }

    /// The colour at `index`.
    #[cfg(test)]
    pub(crate) fn colour(&self, index: u8) -> Rgb {
        self.colours[index as usize]
    }

    /// Map an opaque RGBA pixmap to palette indices.
    pub(crate) fn map(&self, pixmap: &Pixmap) -> Vec<u8> {
        pixmap
            .data()
            .chunks_exact(4)
            .map(|p| self.index(p[0], p[1], p[2]))
            .collect()
    }
}

fn paint(c: Rgb) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c.0, c.1, c.2, 255);
    p.anti_alias = true;
    p
}

/// Renders the frames of one performance at one size.
pub(crate) struct FrameRenderer<'a> {
    perf: &'a Animation,
    font: FontRef<'static>,
    lang: Lang,
    background: Pixmap,
    pub(crate) view: View,
    levels: [Rgb; SPEED_LEVELS],
    scale: SpeedScale,
    text_px: f32,
    top_px: f32,
}

impl<'a> FrameRenderer<'a> {
    /// Lay out frames of `width × height` pixels and draw their common background.
    pub(crate) fn new(
        perf: &'a Animation,
        width: u32,
        height: u32,
        font: FontRef<'static>,
        lang: Lang,
    ) -> Result<Self> {
        perf.validate()?;
        if !(160..=4096).contains(&width) || !(160..=4096).contains(&height) {
            return Err(PlotError::BadInput(format!(
                "frames of {width}×{height} pixels: each side must be 160 to 4096"
            )));
        }
        let text_px = (width.min(height) as f32 / 36.0).clamp(11.0, 22.0);
        let top_px = (text_px * 2.2).round();
        let bottom_px = (text_px * 2.6).round();
        let margin = 6.0;
        let view = View::fit(
            &perf.bounds(),
            DVec2::new(margin, top_px as f64),
            DVec2::new(width as f64 - margin, height as f64 - bottom_px as f64),
        );
        let mut r = Self {
            perf,
            font,
            lang,
            background: Pixmap::new(width, height)
                .ok_or_else(|| PlotError::BadInput("cannot allocate a frame".into()))?,
            view,
            levels: colour::speed_levels(),
            scale: perf.speed_scale(),
            text_px,
            top_px,
        };
        r.background = r.draw_background(width, height, bottom_px)?;
        Ok(r)
    }

    fn draw_background(&self, width: u32, height: u32, bottom_px: f32) -> Result<Pixmap> {
        let mut pm = Pixmap::new(width, height)
            .ok_or_else(|| PlotError::BadInput("cannot allocate a frame".into()))?;
        pm.fill(Color::WHITE);
        let to = |p: DVec2| {
            let q = self.view.to_px(p);
            (q.x as f32, q.y as f32)
        };
        // The route.
        let mut pb = PathBuilder::new();
        for (i, &p) in self.perf.path.iter().enumerate() {
            let (x, y) = to(p);
            if i == 0 {
                pb.move_to(x, y)
            } else {
                pb.line_to(x, y)
            }
        }
        if let Some(path) = pb.finish() {
            let stroke = Stroke {
                width: 1.2,
                ..Stroke::default()
            };
            pm.stroke_path(
                &path,
                &paint(colour::PATH),
                &stroke,
                Transform::identity(),
                None,
            );
        }
        // The turnaround circle, dashed.
        if let Some(r) = self.perf.circle_radius_m {
            let (cx, cy) = to(DVec2::ZERO);
            if let Some(path) = PathBuilder::from_circle(cx, cy, (r * self.view.scale) as f32) {
                let stroke = Stroke {
                    width: 1.2,
                    dash: StrokeDash::new(vec![6.0, 5.0], 0.0),
                    ..Stroke::default()
                };
                pm.stroke_path(
                    &path,
                    &paint(colour::INK),
                    &stroke,
                    Transform::identity(),
                    None,
                );
            }
        }
        // Title.
        let t = self.text_px;
        let big = Caption {
            font: &self.font,
            size_px: t,
            colour: colour::INK,
        };
        big.draw(
            &mut pm,
            self.perf.title(self.lang),
            8.0,
            self.top_px * 0.68,
            Anchor::Left,
        );
        // Colour bar: "speed (m/s)  lo [bar] hi    ■ contact", with the head speed ticked on
        // the bar (the ramp is logarithmic about it; the HTML page's legend explains it).
        let y_mid = height as f32 - bottom_px * 0.5;
        let small = Caption {
            size_px: t * 0.85,
            ..big
        };
        let label = self.lang.pick("speed (m/s)", "速度 (m/s)");
        let lo = format!("{:.4}", self.scale.slowest_m_s);
        let hi = format!("{:.4}", self.scale.fastest_m_s);
        let contact = self.lang.pick("contact", "碰撞");
        let baseline = y_mid + small.size_px * 0.35;
        let mut x = 8.0;
        small.draw(&mut pm, label, x, baseline, Anchor::Left);
        x += small.width_px(label) + 10.0;
        small.draw(&mut pm, &lo, x, baseline, Anchor::Left);
        x += small.width_px(&lo) + 6.0;
        let swatch = small.size_px;
        let right_room =
            small.width_px(&hi) + 6.0 + 24.0 + swatch * 1.2 + small.width_px(contact) + 8.0;
        let bar_w = (width as f32 - x - right_room - 8.0).max(40.0);
        let bar_h = swatch * 0.9;
        for k in 0..SPEED_LEVELS {
            let x0 = x + bar_w * k as f32 / SPEED_LEVELS as f32;
            let x1 = x + bar_w * (k + 1) as f32 / SPEED_LEVELS as f32;
            if let Some(rect) = SkRect::from_ltrb(
                x0.floor(),
                y_mid - 0.5 * bar_h,
                x1.ceil(),
                y_mid + 0.5 * bar_h,
            ) {
                let mut p = paint(self.levels[k]);
                p.anti_alias = false;
                pm.fill_rect(rect, &p, Transform::identity(), None);
            }
        }
        let head_x = x + bar_w * self.scale.position(self.scale.head_speed_m_s) as f32;
        if let Some(rect) = SkRect::from_xywh(
            head_x.round() - 1.0,
            y_mid - 0.5 * bar_h - 3.0,
            2.0,
            bar_h + 6.0,
        ) {
            let mut p = paint(colour::INK);
            p.anti_alias = false;
            pm.fill_rect(rect, &p, Transform::identity(), None);
        }
        x += bar_w + 6.0;
        small.draw(&mut pm, &hi, x, baseline, Anchor::Left);
        x += small.width_px(&hi) + 24.0;
        if let Some(rect) = SkRect::from_xywh(x, y_mid - 0.5 * bar_h, swatch, bar_h) {
            let mut p = paint(colour::MARK);
            p.anti_alias = false;
            pm.fill_rect(rect, &p, Transform::identity(), None);
        }
        x += swatch * 1.2;
        small.draw(&mut pm, contact, x, baseline, Anchor::Left);
        Ok(pm)
    }

    fn add_rect(&self, pb: &mut PathBuilder, frame: usize, bench: usize) {
        let corners = self.perf.outline(frame, bench).corners();
        for (i, c) in corners.iter().enumerate() {
            let q = self.view.to_px(*c);
            if i == 0 {
                pb.move_to(q.x as f32, q.y as f32);
            } else {
                pb.line_to(q.x as f32, q.y as f32);
            }
        }
        pb.close();
    }

    fn rect_path(&self, frame: usize, bench: usize) -> Option<resvg::tiny_skia::Path> {
        let mut pb = PathBuilder::new();
        self.add_rect(&mut pb, frame, bench);
        pb.finish()
    }

    /// The colour of `bench` at `frame` (speed level, or red in contact).
    pub(crate) fn bench_colour(&self, frame: usize, bench: usize, in_contact: bool) -> Rgb {
        if in_contact {
            colour::MARK
        } else {
            let v = self.perf.bench_speed_m_s(frame, bench);
            self.levels[self.scale.level(v)]
        }
    }

    /// Draw frame `frame`.
    pub(crate) fn render(&self, frame: usize) -> Pixmap {
        let mut pm = self.background.clone();
        let contacts = &self.perf.contacts[frame];
        let in_contact = |b: usize| contacts.iter().any(|&(x, y)| x == b || y == b);
        let id = Transform::identity();
        // Each bench filled, then edged in a darker shade of its fill, so that neighbours
        // stay apart. Both shades are exact palette colours.
        // Benches of one colour go into one path, filled and edged in one call each: far
        // cheaper than one call per bench, and the overlapping ends of neighbours show both
        // outlines, as stacked boards do.
        let edge = Stroke {
            width: 0.8,
            ..Stroke::default()
        };
        let mut groups: Vec<(Rgb, PathBuilder)> = Vec::new();
        for bench in 0..self.perf.dragon.benches() {
            let c = self.bench_colour(frame, bench, in_contact(bench));
            let k = match groups.iter().position(|(g, _)| *g == c) {
                Some(k) => k,
                None => {
                    groups.push((c, PathBuilder::new()));
                    groups.len() - 1
                }
            };
            self.add_rect(&mut groups[k].1, frame, bench);
        }
        for (c, pb) in groups {
            if let Some(path) = pb.finish() {
                pm.fill_path(&path, &paint(c), FillRule::Winding, id, None);
                pm.stroke_path(&path, &paint(c.mix(colour::INK, 0.5)), &edge, id, None);
            }
        }
        let outline = Stroke {
            width: 2.0,
            ..Stroke::default()
        };
        if let Some(path) = self.rect_path(frame, 0) {
            pm.stroke_path(&path, &paint(colour::INK), &outline, id, None);
        }
        let head = self.view.to_px(self.perf.position(frame, 0));
        if let Some(dot) = PathBuilder::from_circle(head.x as f32, head.y as f32, 3.5) {
            pm.fill_path(&dot, &paint(colour::INK), FillRule::Winding, id, None);
        }
        for &(a, b) in contacts {
            for bench in [a, b] {
                if let Some(path) = self.rect_path(frame, bench) {
                    pm.stroke_path(&path, &paint(colour::INK), &outline, id, None);
                }
            }
            let p = self.view.to_px(self.perf.contact_point(frame, a, b));
            if let Some(ring) = PathBuilder::from_circle(p.x as f32, p.y as f32, 9.0) {
                pm.stroke_path(&ring, &paint(colour::MARK), &outline, id, None);
            }
        }
        let t = self.perf.table.times_s[frame];
        let text = format!("t = {t:.1} s");
        let right = pm.width() as f32 - 8.0;
        Caption {
            font: &self.font,
            size_px: self.text_px,
            colour: colour::INK,
        }
        .draw(&mut pm, &text, right, self.top_px * 0.68, Anchor::Right);
        pm
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_colours_map_to_themselves() {
        let levels = colour::speed_levels();
        let p = Palette::new(&levels);
        assert!(p.colours.len() <= 256);
        for c in [colour::BACKGROUND, colour::INK, colour::PATH, colour::MARK]
            .into_iter()
            .chain(levels)
            .chain(levels.map(|c| c.mix(colour::INK, 0.5)))
        {
            assert_eq!(p.colour(p.index(c.0, c.1, c.2)), c);
        }
        assert_eq!(p.bytes().len(), 3 * 256);
    }

    #[test]
    fn blends_map_near() {
        let p = Palette::new(&colour::speed_levels());
        for c in [Rgb(120, 130, 140), Rgb(250, 10, 10), Rgb(3, 200, 90)] {
            let q = p.colour(p.index(c.0, c.1, c.2));
            let d = (c.0 as i32 - q.0 as i32).abs()
                + (c.1 as i32 - q.1 as i32).abs()
                + (c.2 as i32 - q.2 as i32).abs();
            assert!(d < 90, "{c:?} -> {q:?}");
        }
    }
}
