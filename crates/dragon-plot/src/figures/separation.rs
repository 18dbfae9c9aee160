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

/// The separation figure.
#[derive(Clone, Debug)]
pub struct SeparationFigure<'a> {
    /// File stem, e.g. `q2-separation`.
    pub stem: String,
    /// The trace.
    pub trace: &'a SeparationTrace,
}

impl Figure for SeparationFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        (1200, 680)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let tr = self.trace;
        check_series("separation trace", &tr.times_s, &tr.min_sep_m)?;
        let title = theme.pick(
            "Smallest gap between non-neighbouring benches",
            "不相邻板凳之间的最小间距",
        );
        let (body, legend_area) = frame(root, theme, title, 50)?;
        let (lo, hi) = padded_range(
            tr.min_sep_m.iter().copied().chain(std::iter::once(0.0)),
            0.06,
            1e-3,
        );
        let t0 = tr.times_s[0];
        let t1 = tr.times_s[tr.times_s.len() - 1].max(tr.contact_time_s);
        let t1 = t1 + 0.02 * (t1 - t0);
        let y_dec = decimals(hi - lo);
        let margins = Margins {
            outer: 16,
            x_labels: 56,
            y_labels: 40 + 11 * (y_dec as u32 + 2),
        };
        let mut chart = value_chart(&body, t0..t1, lo..hi, margins)?;
        for &(a, b) in &tr.contact_windows_s {
            band(&mut chart, a, b, colour::CONTACT_SHADE)?;
        }
        axes(
            &mut chart,
            theme,
            theme.pick("time t (s)", "时间 t (s)"),
            theme.pick("minimum separation (m)", "最小间距 (m)"),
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
                tr.times_s.iter().copied().zip(tr.min_sep_m.iter().copied()),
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
        let entries = [
            (
                Swatch::Line(colour::series(0), 3, false),
                theme.pick("minimum separation", "最小间距").to_string(),
            ),
            (
                Swatch::Fill(colour::CONTACT_SHADE, colour::CONTACT_SHADE),
                theme.pick("benches overlap", "板凳重叠").to_string(),
            ),
            (
                Swatch::Line(colour::MARK, 3, false),
                theme.pick("termination T", "终止时刻 T").to_string(),
            ),
        ];
        legend(&legend_area, theme, &entries)?;
        Ok(Layout::default())
    }
}
