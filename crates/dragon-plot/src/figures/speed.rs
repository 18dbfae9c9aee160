//! Figure: the speeds of chosen handles against time, from a state table.

use dragon_core::{Dragon, StateTable};
use plotters::prelude::*;

use super::{Margins, Swatch, axes, band, decimals, frame, legend, padded_range, value_chart};
use crate::colour;
use crate::error::{PlotError, Result, draw_err};
use crate::render::{Area, Figure, Layout, Theme};

/// Speed against time for chosen handles.
#[derive(Clone, Debug)]
pub struct SpeedFigure<'a> {
    /// File stem, e.g. `q1-speed`.
    pub stem: String,
    /// Title in English and in Chinese.
    pub title: (String, String),
    /// The table the speeds come from.
    pub table: &'a StateTable,
    /// The dragon (for handle names).
    pub dragon: &'a Dragon,
    /// The handles to draw (0-based), e.g. [`Dragon::summary_handles`].
    pub handles: &'a [usize],
    /// An interval of time to shade, with its label in English and Chinese (e.g. the turn).
    pub shade: Option<(f64, f64, String, String)>,
}

impl Figure for SpeedFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        (1200, 720)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let t = &self.table;
        if t.times_s.len() < 2 || self.handles.is_empty() {
            return Err(PlotError::BadInput(
                "a speed figure needs two times and one handle".into(),
            ));
        }
        if let Some(&h) = self.handles.iter().find(|&&h| h >= t.handles) {
            return Err(PlotError::BadInput(format!(
                "handle {h} is not in the table of {} handles",
                t.handles
            )));
        }
        let title = theme.pick(&self.title.0, &self.title.1).to_string();
        let (body, legend_area) = frame(root, theme, &title, 80)?;
        let speeds = || {
            self.handles
                .iter()
                .flat_map(|&h| (0..t.times_s.len()).map(move |i| t.speed_m_s(i, h)))
        };
        let (lo, hi) = padded_range(speeds(), 0.08, 1e-4);
        let (t0, t1) = (t.times_s[0], t.times_s[t.times_s.len() - 1]);
        let y_dec = decimals(hi - lo);
        let margins = Margins {
            outer: 16,
            x_labels: 56,
            y_labels: 40 + 11 * (y_dec as u32 + 2),
        };
        let mut chart = value_chart(&body, t0..t1, lo..hi, margins)?;
        if let Some((a, b, _, _)) = &self.shade {
            band(&mut chart, *a, *b, colour::TURN_SHADE)?;
        }
        axes(
            &mut chart,
            theme,
            theme.pick("time t (s)", "时间 t (s)"),
            theme.pick("speed (m/s)", "速度 (m/s)"),
            decimals(t1 - t0),
            y_dec,
        )?;
        let mut entries = Vec::new();
        for (k, &h) in self.handles.iter().enumerate() {
            let c = colour::series(k);
            chart
                .draw_series(LineSeries::new(
                    (0..t.times_s.len()).map(|i| (t.times_s[i], t.speed_m_s(i, h))),
                    c.plotters().stroke_width(2),
                ))
                .map_err(draw_err)?;
            entries.push((
                Swatch::Line(c, 3, false),
                theme.lang.handle_name(self.dragon, h),
            ));
        }
        if let Some((_, _, en, zh)) = &self.shade {
            entries.push((
                Swatch::Fill(colour::TURN_SHADE, colour::TURN_SHADE),
                theme.pick(en, zh).to_string(),
            ));
        }
        legend(&legend_area, theme, &entries)?;
        Ok(Layout::default())
    }
}
