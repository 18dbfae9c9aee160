//! Figure: the question-5 profile. The largest handle-to-head speed ratio over all handles as
//! the head travels the route, with its maximum marked and the turn shaded.

use glam::DVec2;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::{Margins, Swatch, axes, band, check_series, decimals, dot_value, frame, label};
use super::{legend, padded_range, value_chart};
use crate::colour;
use crate::error::{Result, draw_err};
use crate::render::{Area, Figure, Layout, Theme};

/// The ratio profile of question 5.
#[derive(Clone, Debug, PartialEq)]
pub struct RatioProfile {
    /// Head times on the question-4 clock at 1 m/s, increasing, in seconds.
    pub times_s: Vec<f64>,
    /// The largest handle speed divided by the head speed at each time.
    pub max_ratio: Vec<f64>,
    /// When the maximum occurs.
    pub peak_time_s: f64,
    /// The maximum ratio.
    pub peak_ratio: f64,
    /// The handle that reaches it (0-based).
    pub peak_handle: usize,
    /// The turn's time interval, shaded.
    pub turn_s: Option<(f64, f64)>,
    /// The handle-speed limit and the resulting maximum head speed, in m/s.
    pub limit: Option<(f64, f64)>,
}

/// The ratio-profile figure.
#[derive(Clone, Debug)]
pub struct RatioFigure<'a> {
    /// File stem, e.g. `q5-ratio`.
    pub stem: String,
    /// The dragon (for the handle name).
    pub dragon: &'a dragon_core::Dragon,
    /// The profile.
    pub profile: &'a RatioProfile,
}

impl Figure for RatioFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        (1200, 680)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let p = self.profile;
        check_series("ratio profile", &p.times_s, &p.max_ratio)?;
        let title = match (theme.lang, p.limit) {
            (crate::Lang::En, Some((limit, v))) => format!(
                "Largest handle speed per unit head speed (limit {limit} m/s: head at most {v:.6} m/s)"
            ),
            (crate::Lang::Zh, Some((limit, v))) => {
                format!("把手速度与龙头速度之比的最大值（限速 {limit} m/s：龙头至多 {v:.6} m/s）")
            }
            (crate::Lang::En, None) => "Largest handle speed per unit head speed".to_string(),
            (crate::Lang::Zh, None) => "把手速度与龙头速度之比的最大值".to_string(),
        };
        let (body, legend_area) = frame(root, theme, &title, 50)?;
        let (lo, hi) = padded_range(
            p.max_ratio
                .iter()
                .copied()
                .chain(std::iter::once(p.peak_ratio)),
            0.08,
            1e-3,
        );
        let (t0, t1) = (p.times_s[0], p.times_s[p.times_s.len() - 1]);
        let y_dec = decimals(hi - lo);
        let margins = Margins {
            outer: 16,
            x_labels: 56,
            y_labels: 40 + 11 * (y_dec as u32 + 2),
        };
        let mut chart = value_chart(&body, t0..t1, lo..hi, margins)?;
        if let Some((a, b)) = p.turn_s {
            band(&mut chart, a, b, colour::TURN_SHADE)?;
        }
        axes(
            &mut chart,
            theme,
            theme.pick("head time t at 1 m/s (s)", "龙头速度 1 m/s 时的时间 t (s)"),
            theme.pick(
                "max handle speed / head speed (–)",
                "最大把手速度 / 龙头速度 (–)",
            ),
            decimals(t1 - t0),
            y_dec,
        )?;
        chart
            .draw_series(LineSeries::new(
                p.times_s.iter().copied().zip(p.max_ratio.iter().copied()),
                colour::series(0).plotters().stroke_width(2),
            ))
            .map_err(draw_err)?;
        let peak = DVec2::new(p.peak_time_s, p.peak_ratio);
        dot_value(&mut chart, peak, 6, colour::MARK)?;
        let right = p.peak_time_s < 0.5 * (t0 + t1);
        let text = format!(
            "{} {:.6} {} t = {:.3} s ({})",
            theme.pick("max", "最大值"),
            p.peak_ratio,
            theme.pick("at", "于"),
            p.peak_time_s,
            theme.lang.handle_name(self.dragon, p.peak_handle)
        );
        label(
            &mut chart,
            theme,
            &text,
            peak,
            (if right { 12 } else { -12 }, -4),
            (if right { HPos::Left } else { HPos::Right }, VPos::Bottom),
        )?;
        let mut entries = vec![
            (
                Swatch::Line(colour::series(0), 3, false),
                theme
                    .pick("largest ratio over all handles", "所有把手中的最大速度比")
                    .to_string(),
            ),
            (
                Swatch::Dot(colour::MARK),
                theme.pick("maximum", "最大值").to_string(),
            ),
        ];
        if p.turn_s.is_some() {
            entries.push((
                Swatch::Fill(colour::TURN_SHADE, colour::TURN_SHADE),
                theme
                    .pick("head on the turn", "龙头在调头曲线上")
                    .to_string(),
            ));
        }
        legend(&legend_area, theme, &entries)?;
        Ok(Layout::default())
    }
}
