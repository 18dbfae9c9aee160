//! Figure: the question-3 pitch scan. For each scanned pitch, the smallest separation of two
//! non-neighbouring benches met at sampled moments while the head coils in to the turnaround
//! circle; feasible pitches shaded; the exact minimum pitch marked; a zoom on the threshold.
//!
//! The curve and the answer come from different computations, and the figure says so on its
//! face. The curve samples time, so a brief overlap can fall between two samples: it is an
//! upper bound of the true smallest separation and may rise through zero a little below the
//! true threshold. The minimum pitch is the core solver's exact first-contact search, and it
//! is the answer; the shaded band starts there, not where the samples say.

use glam::DVec2;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::{Chart, Margins, Swatch, axes, band, check_series, decimals, dot_value, frame, label};
use super::{legend, padded_range, paragraph, value_chart};
use crate::colour::{self, Rgb};
use crate::error::{Result, draw_err};
use crate::render::{Area, Figure, Layout, Theme};

/// The scan of question 3, as the answers layer finds it.
pub use dragon_answers::figure_data::PitchScan;

/// The median spacing of the scanned pitches.
fn step_m(scan: &PitchScan) -> f64 {
    let mut d: Vec<f64> = scan.pitches_m.windows(2).map(|w| w[1] - w[0]).collect();
    if d.is_empty() {
        return 0.0;
    }
    d.sort_by(f64::total_cmp);
    d[d.len() / 2]
}

/// The pitch-scan figure.
#[derive(Clone, Debug)]
pub struct PitchScanFigure<'a> {
    /// File stem, e.g. `q3-pitch-scan`.
    pub stem: String,
    /// The scan.
    pub scan: &'a PitchScan,
}

/// Colour of the sampled zero crossing.
const SAMPLED: Rgb = Rgb(255, 255, 255);

impl PitchScanFigure<'_> {
    /// The caption under the legend: what the y axis is, why the band and the exact minimum
    /// can differ, and which one is the answer.
    pub fn caption(&self, theme: &Theme) -> String {
        let p = self.scan.min_pitch_m;
        let (n, r) = (self.scan.samples_per_pitch, self.scan.circle_radius_m);
        match theme.lang {
            crate::Lang::En => format!(
                "y axis: at each scanned pitch, the smallest separation between two \
                 non-neighbouring benches (m; negative = overlap depth) over {n} moments \
                 sampled evenly in time while the head coils in to the turnaround circle \
                 (r = {r} m). Samples can miss a \
                 brief overlap, so the curve is an upper bound of the true smallest separation \
                 and may rise through 0 below the true threshold. The answer is the exact \
                 minimum pitch p* = {p:.7} m (red line), found by the core solver's \
                 first-contact search, not by these samples; the green band is the pitches \
                 p ≥ p* at which no sample overlaps."
            ),
            crate::Lang::Zh => format!(
                "纵轴：对每个扫描的螺距，龙头盘入至调头空间边界（r = {r} m）的过程中，在按时间均匀选取的 {n} 个采样时刻上两条不相邻\
                 板凳之间的最小间距（m，负值为重叠深度）。采样可能漏掉短暂的重叠，所以曲线是真实\
                 最小间距的上界，它穿过 0 的位置可能低于真实的阈值。答案是核心求解器以精确的首次\
                 碰撞搜索得到的最小螺距 p* = {p:.7} m（红线），而不是这些采样；绿色区域为 \
                 p ≥ p* 且没有采样重叠的螺距。"
            ),
        }
    }

    /// Draw the curve, the band, the zero line and the minimum over `x` on `area`.
    fn panel<'a, 'b>(
        &self,
        area: &'a Area<'b>,
        theme: &Theme,
        x: (f64, f64),
        dots: bool,
    ) -> Result<Chart<'a, 'b>> {
        let s = self.scan;
        let inside = |p: f64| p >= x.0 && p <= x.1;
        let shown = s
            .pitches_m
            .iter()
            .zip(&s.limiting_sep_m)
            .filter(|(p, _)| inside(**p))
            .map(|(_, v)| *v);
        let (lo, hi) = padded_range(shown.chain(std::iter::once(0.0)), 0.08, 1e-4);
        let y_dec = decimals(hi - lo);
        let x_dec = decimals(x.1 - x.0) + 1;
        let margins = Margins {
            outer: 16,
            x_labels: 56,
            y_labels: 44 + 11 * (y_dec as u32 + 2),
        };
        let mut chart = value_chart(area, x.0..x.1, lo..hi, margins)?;
        for &(a, b) in &s.feasible_m {
            band(&mut chart, a, b, colour::FEASIBLE_SHADE)?;
        }
        axes(
            &mut chart,
            theme,
            theme.pick("pitch p (m)", "螺距 p (m)"),
            theme.pick(
                "smallest sampled separation on the way in (m)",
                "盘入过程中采样所得最小间距 (m)",
            ),
            x_dec,
            y_dec,
        )?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(x.0, 0.0), (x.1, 0.0)],
                colour::INK.plotters().stroke_width(1),
            )))
            .map_err(draw_err)?;
        let curve: Vec<(f64, f64)> = s
            .pitches_m
            .iter()
            .copied()
            .zip(s.limiting_sep_m.iter().copied())
            .collect();
        chart
            .draw_series(LineSeries::new(
                clip_x(&curve, x),
                colour::series(0).plotters().stroke_width(2),
            ))
            .map_err(draw_err)?;
        if dots {
            chart
                .draw_series(
                    curve.iter().filter(|(p, _)| inside(*p)).map(|&(p, v)| {
                        Circle::new((p, v), 3, colour::series(0).plotters().filled())
                    }),
                )
                .map_err(draw_err)?;
        }
        let p = s.min_pitch_m;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(p, lo), (p, hi)],
                colour::MARK.plotters().stroke_width(2),
            )))
            .map_err(draw_err)?;
        dot_value(&mut chart, DVec2::new(p, 0.0), 6, colour::MARK)?;
        // On top and smaller, so it shows even where it falls on the exact minimum.
        if let Some(q) = s.sampled_threshold_m() {
            dot_value(&mut chart, DVec2::new(q, 0.0), 3, SAMPLED)?;
        }
        Ok(chart)
    }
}

/// The part of the polyline `curve` over `x`, cut where it leaves (plotters does not clip
/// a line series to its chart).
fn clip_x(curve: &[(f64, f64)], x: (f64, f64)) -> Vec<(f64, f64)> {
    let at =
        |a: (f64, f64), b: (f64, f64), xc: f64| (xc, a.1 + (b.1 - a.1) * (xc - a.0) / (b.0 - a.0));
    let mut out = Vec::new();
    for w in curve.windows(2) {
        let (a, b) = (w[0], w[1]);
        if b.0 < x.0 || a.0 > x.1 || b.0 <= a.0 {
            continue;
        }
        let start = if a.0 < x.0 { at(a, b, x.0) } else { a };
        let end = if b.0 > x.1 { at(a, b, x.1) } else { b };
        if out.last() != Some(&start) {
            out.push(start);
        }
        out.push(end);
    }
    out
}

impl Figure for PitchScanFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        (1300, 860)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let s = self.scan;
        check_series("pitch scan", &s.pitches_m, &s.limiting_sep_m)?;
        let title = theme.pick(
            "Question 3: smallest separation on the way in to the turnaround circle, by pitch",
            "问题 3：各螺距下盘入至调头空间边界过程中的最小间距",
        );
        let (body, bottom) = frame(root, theme, title, 200)?;
        let (legend_area, caption_area) = bottom.split_vertically(72);
        let (w, _) = body.dim_in_pixel();
        let (left, right) = body.split_horizontally(w * 62 / 100);
        // Room on the right for half of the zoom's last tick label, which is centred on the
        // panel's edge.
        let right = right.margin(0, 0, 0, 28);
        let (p0, p1) = (s.pitches_m[0], s.pitches_m[s.pitches_m.len() - 1]);
        let (p0, p1) = if p1 > p0 {
            (p0, p1)
        } else {
            (p0 - 0.01, p0 + 0.01)
        };
        let p = s.min_pitch_m;
        let mut whole = self.panel(&left, theme, (p0, p1), false)?;
        // Put the label on the side of the line with more room.
        let on_right = p < 0.5 * (p0 + p1);
        let y_top = whole.y_range().end;
        label(
            &mut whole,
            theme,
            &format!("p* = {p:.7} m"),
            DVec2::new(p, y_top),
            (if on_right { 10 } else { -10 }, 10),
            (if on_right { HPos::Left } else { HPos::Right }, VPos::Top),
        )?;
        // The zoom: a few scan steps either side of the minimum, every scanned pitch a dot,
        // so the gap between the sampled crossing and the exact minimum can be read.
        let half = (5.0 * step_m(s)).max(2e-3);
        let zoom_x = ((p - half).max(p0), (p + half).min(p1));
        let zoom_x = if zoom_x.1 > zoom_x.0 {
            zoom_x
        } else {
            (p - half, p + half)
        };
        let zoom_area = right
            .titled(
                theme.pick("near p*: every scanned pitch", "p* 附近：每个扫描螺距"),
                theme.caption(),
            )
            .map_err(draw_err)?;
        let mut zoom = self.panel(&zoom_area, theme, zoom_x, true)?;
        if let Some(q) = s.sampled_threshold_m() {
            let below_mm = 1e3 * (p - q);
            let text = match theme.lang {
                crate::Lang::En => {
                    format!("samples cross 0 at ≈ {q:.6} m, {below_mm:.3} mm below p*")
                }
                crate::Lang::Zh => format!("采样曲线过零 ≈ {q:.6} m，比 p* 低 {below_mm:.3} mm"),
            };
            let y = zoom.y_range();
            label(
                &mut zoom,
                theme,
                &text,
                DVec2::new(zoom_x.0, y.start),
                (8, -8),
                (HPos::Left, VPos::Bottom),
            )?;
        }
        let mut entries = vec![
            (
                Swatch::Line(colour::series(0), 3, false),
                theme
                    .pick(
                        "smallest sampled separation (upper bound)",
                        "采样所得最小间距（上界）",
                    )
                    .to_string(),
            ),
            (
                Swatch::Fill(colour::FEASIBLE_SHADE, colour::FEASIBLE_SHADE),
                theme
                    .pick("p ≥ p* and no sampled overlap", "p ≥ p* 且采样无重叠")
                    .to_string(),
            ),
            (
                Swatch::Line(colour::MARK, 3, false),
                match theme.lang {
                    crate::Lang::En => format!("exact minimum pitch p* = {p:.7} m: the answer"),
                    crate::Lang::Zh => format!("精确最小螺距 p* = {p:.7} m：答案"),
                },
            ),
        ];
        if s.sampled_threshold_m().is_some() {
            entries.push((
                Swatch::Dot(SAMPLED),
                theme
                    .pick("where the samples cross 0", "采样曲线过零处")
                    .to_string(),
            ));
        }
        legend(&legend_area, theme, &entries)?;
        paragraph(&caption_area, theme, &self.caption(theme), 17.0, 24)?;
        Ok(Layout::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scan(seps: &[f64]) -> PitchScan {
        PitchScan {
            pitches_m: (0..seps.len()).map(|k| 0.44 + 0.0025 * k as f64).collect(),
            limiting_sep_m: seps.to_vec(),
            feasible_m: vec![(0.4503, 0.46)],
            min_pitch_m: 0.4503,
            samples_per_pitch: 200,
            circle_radius_m: 4.5,
        }
    }

    #[test]
    fn sampled_threshold_interpolates_the_crossing_nearest_the_minimum() {
        // Crossings at 0.44125 (far) and 0.44875 (near 0.4503), between grid points.
        let s = scan(&[-0.01, 0.01, -0.02, -0.01, 0.01, 0.02]);
        let q = s.sampled_threshold_m().unwrap();
        assert!((q - 0.44875).abs() < 1e-12, "{q}");
        assert_eq!(scan(&[-0.01, -0.02]).sampled_threshold_m(), None);
        assert!((step_m(&scan(&[0.1, 0.2, 0.3])) - 0.0025).abs() < 1e-12);
    }

    #[test]
    fn the_zoomed_curve_ends_on_the_panel_edges() {
        let curve = [(0.0, 0.0), (1.0, 1.0), (2.0, 0.0), (3.0, 3.0)];
        assert_eq!(
            clip_x(&curve, (0.5, 2.5)),
            [(0.5, 0.5), (1.0, 1.0), (2.0, 0.0), (2.5, 1.5)]
        );
        assert!(clip_x(&curve, (4.0, 5.0)).is_empty());
    }
}
