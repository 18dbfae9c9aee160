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
    /// One strip per handle, each on its own speed scale, instead of one shared chart: for
    /// curves that lie on top of one another.
    pub stacked: bool,
}

impl SpeedFigure<'_> {
    fn series(&self, h: usize) -> impl Iterator<Item = (f64, f64)> + '_ {
        let t = self.table;
        (0..t.times_s.len()).map(move |i| (t.times_s[i], t.speed_m_s(i, h)))
    }

    fn time_range(&self) -> (f64, f64) {
        let t = &self.table.times_s;
        (t[0], t[t.len() - 1])
    }

    /// Every handle on one chart.
    fn draw_shared(&self, body: &Area<'_>, theme: &Theme) -> Result<()> {
        let (lo, hi) = padded_range(
            self.handles
                .iter()
                .flat_map(|&h| self.series(h).map(|p| p.1)),
            0.08,
            1e-4,
        );
        let (t0, t1) = self.time_range();
        let y_dec = decimals(hi - lo);
        let margins = Margins {
            outer: 16,
            x_labels: 56,
            y_labels: 40 + 11 * (y_dec as u32 + 2),
        };
        let mut chart = value_chart(body, t0..t1, lo..hi, margins)?;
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
        for (k, &h) in self.handles.iter().enumerate() {
            chart
                .draw_series(LineSeries::new(
                    self.series(h),
                    colour::series(k).plotters().stroke_width(2),
                ))
                .map_err(draw_err)?;
        }
        Ok(())
    }

    /// One strip per handle, sharing the time axis.
    fn draw_stacked(&self, body: &Area<'_>, theme: &Theme) -> Result<()> {
        let n = self.handles.len();
        let (_, h_px) = body.dim_in_pixel();
        let x_axis_px = 56;
        let strip = (h_px.saturating_sub(x_axis_px)) / n as u32;
        let (t0, t1) = self.time_range();
        let mut rest = body.clone();
        for (k, &h) in self.handles.iter().enumerate() {
            let last = k + 1 == n;
            let (area, below) = if last {
                (rest.clone(), rest.clone())
            } else {
                rest.split_vertically(strip)
            };
            rest = below;
            let (lo, hi) = padded_range(self.series(h).map(|p| p.1), 0.1, 0.1);
            let y_dec = decimals(hi - lo).max(2);
            let margins = Margins {
                outer: 6,
                x_labels: if last { x_axis_px } else { 4 },
                y_labels: 120,
            };
            let mut chart = value_chart(&area, t0..t1, lo..hi, margins)?;
            if let Some((a, b, _, _)) = &self.shade {
                band(&mut chart, *a, *b, colour::TURN_SHADE)?;
            }
            let fy = move |v: &f64| super::tick(*v, y_dec);
            // Every strip keeps the vertical grid; only the bottom one labels it.
            let fx = move |v: &f64| {
                if last {
                    super::tick(*v, decimals(t1 - t0))
                } else {
                    String::new()
                }
            };
            let name = theme.lang.handle_name(self.dragon, h);
            let mut mesh = chart.configure_mesh();
            mesh.y_desc(format!("{name} (m/s)"))
                .y_labels(4)
                .x_labels(10)
                .x_label_formatter(&fx)
                .y_label_formatter(&fy)
                .label_style(theme.tick())
                .axis_desc_style(theme.tick())
                .bold_line_style(colour::GRID.plotters())
                .light_line_style(TRANSPARENT)
                .axis_style(colour::INK.plotters());
            if last {
                mesh.x_desc(theme.pick("time t (s)", "时间 t (s)"));
            }
            mesh.draw().map_err(draw_err)?;
            chart
                .draw_series(LineSeries::new(
                    self.series(h),
                    colour::series(k).plotters().stroke_width(2),
                ))
                .map_err(draw_err)?;
        }
        Ok(())
    }
}

impl Figure for SpeedFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        if self.stacked {
            (1200, 170 + 140 * self.handles.len() as u32)
        } else {
            (1200, 720)
        }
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
        let legend_h = if self.stacked { 50 } else { 80 };
        let (body, legend_area) = frame(root, theme, &title, legend_h)?;
        if self.stacked {
            self.draw_stacked(&body, theme)?;
        } else {
            self.draw_shared(&body, theme)?;
        }
        let mut entries = Vec::new();
        if !self.stacked {
            for (k, &h) in self.handles.iter().enumerate() {
                entries.push((
                    Swatch::Line(colour::series(k), 3, false),
                    theme.lang.handle_name(self.dragon, h),
                ));
            }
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
