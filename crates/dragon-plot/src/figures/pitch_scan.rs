//! Figure: the question-3 pitch scan. For each pitch, the limiting (smallest) separation met
//! while the head coils in to the turnaround circle; feasible pitches shaded, the minimum
//! feasible pitch marked.

use glam::DVec2;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::{Margins, Swatch, axes, band, check_series, decimals, dot_value, frame, label};
use super::{legend, padded_range, value_chart};
use crate::colour;
use crate::error::{Result, draw_err};
use crate::render::{Area, Figure, Layout, Theme};

/// The scan of question 3.
#[derive(Clone, Debug, PartialEq)]
pub struct PitchScan {
    /// Pitches scanned, increasing, in metres.
    pub pitches_m: Vec<f64>,
    /// The limiting (smallest) separation on the way in at each pitch, in metres (negative:
    /// the benches overlap). It may come from samples in time; the shading and the minimum
    /// pitch should be exact.
    pub limiting_sep_m: Vec<f64>,
    /// Intervals of pitch with no overlap found all the way to the circle.
    pub feasible_m: Vec<(f64, f64)>,
    /// The minimum feasible pitch.
    pub min_pitch_m: f64,
}

/// The pitch-scan figure.
#[derive(Clone, Debug)]
pub struct PitchScanFigure<'a> {
    /// File stem, e.g. `q3-pitch-scan`.
    pub stem: String,
    /// The scan.
    pub scan: &'a PitchScan,
}

impl Figure for PitchScanFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        (1200, 680)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let s = self.scan;
        check_series("pitch scan", &s.pitches_m, &s.limiting_sep_m)?;
        let title = theme.pick(
            "Limiting separation on the way to the turnaround circle",
            "盘入至调头空间边界过程中的最小间距",
        );
        let (body, legend_area) = frame(root, theme, title, 50)?;
        let (lo, hi) = padded_range(
            s.limiting_sep_m.iter().copied().chain(std::iter::once(0.0)),
            0.06,
            1e-3,
        );
        let (p0, p1) = (s.pitches_m[0], s.pitches_m[s.pitches_m.len() - 1]);
        let (p0, p1) = if p1 > p0 {
            (p0, p1)
        } else {
            (p0 - 0.01, p0 + 0.01)
        };
        let y_dec = decimals(hi - lo);
        let margins = Margins {
            outer: 16,
            x_labels: 56,
            y_labels: 40 + 11 * (y_dec as u32 + 2),
        };
        let mut chart = value_chart(&body, p0..p1, lo..hi, margins)?;
        for &(a, b) in &s.feasible_m {
            band(&mut chart, a, b, colour::FEASIBLE_SHADE)?;
        }
        axes(
            &mut chart,
            theme,
            theme.pick("pitch p (m)", "螺距 p (m)"),
            theme.pick("limiting separation (m)", "最小间距 (m)"),
            decimals(p1 - p0) + 1,
            y_dec,
        )?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(p0, 0.0), (p1, 0.0)],
                colour::INK.plotters().stroke_width(1),
            )))
            .map_err(draw_err)?;
        chart
            .draw_series(LineSeries::new(
                s.pitches_m
                    .iter()
                    .copied()
                    .zip(s.limiting_sep_m.iter().copied()),
                colour::series(0).plotters().stroke_width(2),
            ))
            .map_err(draw_err)?;
        let p = s.min_pitch_m;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(p, lo), (p, hi)],
                colour::MARK.plotters().stroke_width(2),
            )))
            .map_err(draw_err)?;
        dot_value(&mut chart, DVec2::new(p, 0.0), 6, colour::MARK)?;
        // Put the label on the side of the line with more room.
        let right = p < 0.5 * (p0 + p1);
        label(
            &mut chart,
            theme,
            &format!("{} = {p:.6} m", theme.pick("minimum pitch", "最小螺距")),
            DVec2::new(p, hi),
            (if right { 10 } else { -10 }, 10),
            (if right { HPos::Left } else { HPos::Right }, VPos::Top),
        )?;
        let entries = [
            (
                Swatch::Line(colour::series(0), 3, false),
                theme.pick("limiting separation", "最小间距").to_string(),
            ),
            (
                Swatch::Fill(colour::FEASIBLE_SHADE, colour::FEASIBLE_SHADE),
                theme
                    .pick("pitches with no overlap found", "未发现重叠的螺距")
                    .to_string(),
            ),
            (
                Swatch::Line(colour::MARK, 3, false),
                theme.pick("minimum pitch", "最小螺距").to_string(),
            ),
        ];
        legend(&legend_area, theme, &entries)?;
        Ok(Layout::default())
    }
}
