//! Figure: the smallest separation between non-neighbouring benches against time, up to the
//! termination moment T, with the windows of contact shaded.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::{Margins, Swatch, axes, band, decimals, frame, legend, padded_range, value_chart};
use super::{check_series, label};
use crate::colour;
use crate::error::{Result, draw_err};
use crate::render::{Area, Figure, Layout, Theme};

/// The minimum separation over all non-neighbouring pairs, sampled in time.
#[derive(Clone, Debug, PartialEq)]
pub struct SeparationTrace {
    /// Sample times, increasing, in seconds.
    pub times_s: Vec<f64>,
    /// Signed minimum separation at each time (negative: overlap depth), in metres.
    pub min_sep_m: Vec<f64>,
    /// Intervals of time during which two benches overlap.
    pub contact_windows_s: Vec<(f64, f64)>,
    /// The termination moment T.
    pub contact_time_s: f64,
}

impl SeparationTrace {
    /// A trace from samples of the closest pair's signed distance, ending at the termination
    /// moment `contact_time_s`. Each run of samples with no positive separation becomes a
    /// contact window, from its first such sample to the next positive one.
    pub fn from_points(points: &[dragon_core::TracePoint], contact_time_s: f64) -> Self {
        let mut windows = Vec::new();
        let mut open: Option<f64> = None;
        for p in points {
            match (p.separation_m <= 0.0, open) {
                (true, None) => open = Some(p.time_s),
                (false, Some(a)) => {
                    windows.push((a, p.time_s));
                    open = None;
                }
                _ => {}
            }
        }
        Self {
            times_s: points.iter().map(|p| p.time_s).collect(),
            min_sep_m: points.iter().map(|p| p.separation_m).collect(),
            contact_windows_s: windows,
            contact_time_s,
        }
    }
}

/// The separation figure.
#[derive(Clone, Debug)]
pub struct SeparationFigure<'a> {
    /// File stem, e.g. `q2-separation`.
    pub stem: String,
    /// The trace.
    pub trace: &'a SeparationTrace,
}

impl SeparationFigure<'_> {
    /// The trace over `[t0, t1]`, scaled to the samples in it.
    fn panel(
        &self,
        area: &Area<'_>,
        theme: &Theme,
        t0: f64,
        t1: f64,
        caption: Option<&str>,
    ) -> Result<()> {
        let tr = self.trace;
        let area = match caption {
            Some(c) => area.titled(c, theme.caption()).map_err(draw_err)?,
            None => area.clone(),
        };
        let inside = || {
            tr.times_s
                .iter()
                .zip(&tr.min_sep_m)
                .filter(move |(t, _)| **t >= t0 && **t <= t1)
                .map(|(_, s)| *s)
        };
        let (lo, hi) = padded_range(inside().chain(std::iter::once(0.0)), 0.06, 1e-3);
        let y_dec = decimals(hi - lo);
        let margins = Margins {
            outer: 12,
            x_labels: 52,
            y_labels: 40 + 11 * (y_dec as u32 + 2),
        };
        let mut chart = value_chart(&area, t0..t1, lo..hi, margins)?;
        for &(a, b) in &tr.contact_windows_s {
            band(&mut chart, a, b, colour::CONTACT_SHADE)?;
        }
        axes(
            &mut chart,
            theme,
            theme.pick("time t (s)", "时间 t (s)"),
            theme.pick("min. separation (m)", "最小间距 (m)"),
            decimals(t1 - t0),
            y_dec,
        )?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(t0, 0.0), (t1, 0.0)],
                colour::INK.plotters().stroke_width(1),
            )))
            .map_err(draw_err)?;
        chart
            .draw_series(LineSeries::new(
                tr.times_s
                    .iter()
                    .copied()
                    .zip(tr.min_sep_m.iter().copied())
                    .filter(|(t, _)| *t >= t0 && *t <= t1),
                colour::series(0).plotters().stroke_width(2),
            ))
            .map_err(draw_err)?;
        let t = tr.contact_time_s;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(t, lo), (t, hi)],
                colour::MARK.plotters().stroke_width(2),
            )))
            .map_err(draw_err)?;
        label(
            &mut chart,
            theme,
            &format!("T = {t:.6} s"),
            glam::DVec2::new(t, hi),
            (-8, 10),
            (HPos::Right, VPos::Top),
        )?;
        Ok(())
    }
}

impl Figure for SeparationFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        (1200, 900)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let tr = self.trace;
        check_series("separation trace", &tr.times_s, &tr.min_sep_m)?;
        if !tr.contact_time_s.is_finite() {
            return Err(crate::PlotError::BadInput(
                "the termination time is not finite".into(),
            ));
        }
        let title = theme.pick(
            "Smallest gap between non-neighbouring benches",
            "不相邻板凳之间的最小间距",
        );
        let (body, legend_area) = frame(root, theme, title, 50)?;
        let (_, h) = body.dim_in_pixel();
        let (top, bottom) = body.split_vertically(h * 56 / 100);
        let t_first = tr.times_s[0];
        let t_end = tr.times_s[tr.times_s.len() - 1].max(tr.contact_time_s);
        let span = t_end - t_first;
        self.panel(&top, theme, t_first, t_end + 0.02 * span, None)?;
        // The approach to T, where the near misses are.
        let w = (0.06 * span).max(2.0).min(span.max(1e-3));
        let (a, b) = (tr.contact_time_s - w, tr.contact_time_s + 0.05 * w);
        let caption = match theme.lang {
            crate::Lang::En => format!("close-up of the last {w:.1} s before T"),
            crate::Lang::Zh => format!("T 之前最后 {w:.1} s 的放大"),
        };
        self.panel(&bottom, theme, a.max(t_first), b, Some(&caption))?;
        let mut entries = vec![
            (
                Swatch::Line(colour::series(0), 3, false),
                theme.pick("minimum separation", "最小间距").to_string(),
            ),
            (
                Swatch::Line(colour::MARK, 3, false),
                theme.pick("termination T", "终止时刻 T").to_string(),
            ),
        ];
        if !tr.contact_windows_s.is_empty() {
            entries.push((
                Swatch::Fill(colour::CONTACT_SHADE, colour::CONTACT_SHADE),
                theme.pick("benches overlap", "板凳重叠").to_string(),
            ));
        }
        legend(&legend_area, theme, &entries)?;
        Ok(Layout::default())
    }
}
