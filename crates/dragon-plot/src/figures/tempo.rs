//! Figure: the tempo plan. The head's planned speed against its station, under the speed
//! envelope that the handle-speed limit alone allows, beside the best constant speed, with the
//! route's joins marked and the planned time along the top.

use glam::DVec2;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::{Margins, Swatch, axes, check_series, decimals, frame, label, legend, value_chart};
use crate::colour;
use crate::error::{Result, draw_err};
use crate::render::{Area, Figure, Layout, Theme};

/// What the tempo figure shows: plain data from the plan.
#[derive(Clone, Debug, PartialEq)]
pub struct TempoProfile {
    /// Head stations, increasing, in metres from the span's start.
    pub station_m: Vec<f64>,
    /// Planned head speed at each station, m/s.
    pub head_speed_m_s: Vec<f64>,
    /// The envelope min(V / max rᵢ, head cap) at each station, m/s.
    pub envelope_m_s: Vec<f64>,
    /// Planned time at each station, s.
    pub time_s: Vec<f64>,
    /// The best constant head speed, m/s.
    pub constant_m_s: f64,
    /// Stations of the route's joins within the span, m from the span's start.
    pub joins_m: Vec<f64>,
    /// The planned, constant-speed and envelope durations, s.
    pub times: (f64, f64, f64),
    /// The acceleration limit, m/s² (infinite for none).
    pub max_handle_accel_m_s2: f64,
    /// With a sectioned plan, the exact plan drawn beside it.
    pub exact: Option<ExactProfile>,
}

/// The exact plan, drawn beside a sectioned one.
#[derive(Clone, Debug, PartialEq)]
pub struct ExactProfile {
    /// Head stations, increasing, in metres from the span's start.
    pub station_m: Vec<f64>,
    /// The exact plan's head speed at each station, m/s.
    pub head_speed_m_s: Vec<f64>,
    /// Its duration, s.
    pub time_s: f64,
    /// How many sections the sectioned plan has.
    pub sections: usize,
}

/// The tempo figure.
#[derive(Clone, Debug)]
pub struct TempoFigure<'a> {
    /// File stem, e.g. `tempo`.
    pub stem: String,
    /// The data.
    pub profile: &'a TempoProfile,
}

impl Figure for TempoFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        (1200, 680)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let p = self.profile;
        check_series("tempo plan", &p.station_m, &p.head_speed_m_s)?;
        check_series("speed envelope", &p.station_m, &p.envelope_m_s)?;
        let (planned, constant, envelope) = p.times;
        let accel = if p.max_handle_accel_m_s2.is_finite() {
            format!("{} m/s²", p.max_handle_accel_m_s2)
        } else {
            theme.pick("unlimited", "不限").to_string()
        };
        let title = match (theme.lang, &p.exact) {
            (crate::Lang::En, Some(e)) => format!(
                "Tempo in {} sections: {planned:.1} s against {:.1} s exact and {constant:.1} s at one speed (handle acceleration {accel})",
                e.sections, e.time_s
            ),
            (crate::Lang::Zh, Some(e)) => format!(
                "分 {} 段的变速方案：{planned:.1} s，精确方案 {:.1} s，匀速 {constant:.1} s（把手加速度 {accel}）",
                e.sections, e.time_s
            ),
            (crate::Lang::En, None) => format!(
                "Tempo plan: {planned:.1} s against {constant:.1} s at one speed (handle acceleration {accel}; envelope {envelope:.1} s)"
            ),
            (crate::Lang::Zh, None) => format!(
                "变速方案：{planned:.1} s，匀速 {constant:.1} s（把手加速度 {accel}；速度上限包络 {envelope:.1} s）"
            ),
        };
        let (body, legend_area) = frame(root, theme, &title, 50)?;
        let (x0, x1) = (p.station_m[0], p.station_m[p.station_m.len() - 1]);
        let top = p
            .envelope_m_s
            .iter()
            .chain(&p.head_speed_m_s)
            .copied()
            .fold(p.constant_m_s, f64::max);
        let y1 = top * 1.12;
        let margins = Margins {
            outer: 16,
            x_labels: 56,
            y_labels: 70,
        };
        let mut chart = value_chart(&body, x0..x1, 0.0..y1, margins)?;
        axes(
            &mut chart,
            theme,
            theme.pick("head station along the route (m)", "龙头沿路线的里程 (m)"),
            theme.pick("head speed (m/s)", "龙头速度 (m/s)"),
            decimals(x1 - x0),
            2,
        )?;
        let dashed = |c: colour::Rgb| c.plotters().stroke_width(1);
        for &j in &p.joins_m {
            chart
                .draw_series(DashedLineSeries::new(
                    [(j, 0.0), (j, y1)],
                    6,
                    4,
                    dashed(colour::PATH),
                ))
                .map_err(draw_err)?;
        }
        chart
            .draw_series(LineSeries::new(
                p.station_m
                    .iter()
                    .copied()
                    .zip(p.envelope_m_s.iter().copied()),
                colour::series(2).plotters().stroke_width(1),
            ))
            .map_err(draw_err)?;
        chart
            .draw_series(DashedLineSeries::new(
                [(x0, p.constant_m_s), (x1, p.constant_m_s)],
                10,
                6,
                colour::series(1).plotters().stroke_width(2),
            ))
            .map_err(draw_err)?;
        if let Some(e) = &p.exact {
            check_series("exact tempo plan", &e.station_m, &e.head_speed_m_s)?;
            chart
                .draw_series(LineSeries::new(
                    e.station_m
                        .iter()
                        .copied()
                        .zip(e.head_speed_m_s.iter().copied()),
                    colour::series(3).plotters().stroke_width(1),
                ))
                .map_err(draw_err)?;
        }
        chart
            .draw_series(LineSeries::new(
                p.station_m
                    .iter()
                    .copied()
                    .zip(p.head_speed_m_s.iter().copied()),
                colour::series(0).plotters().stroke_width(2),
            ))
            .map_err(draw_err)?;
        // The time axis along the top: a tick every round number of seconds.
        let step = nice_step(planned / 8.0);
        let mut t = 0.0;
        while t <= planned {
            let k = p.time_s.partition_point(|&x| x < t).min(p.time_s.len() - 1);
            let s = p.station_m[k];
            chart
                .draw_series(std::iter::once(PathElement::new(
                    [(s, y1), (s, y1 * 0.985)],
                    colour::INK.plotters().stroke_width(1),
                )))
                .map_err(draw_err)?;
            label(
                &mut chart,
                theme,
                &format!("{t:.0} s"),
                DVec2::new(s, y1),
                (0, 4),
                (HPos::Center, VPos::Top),
            )?;
            t += step;
        }
        let mut entries = vec![
            (
                Swatch::Line(colour::series(0), 3, false),
                match &p.exact {
                    Some(_) => theme.pick("sectioned plan's head speed", "分段方案的龙头速度"),
                    None => theme.pick("planned head speed", "方案的龙头速度"),
                }
                .to_string(),
            ),
            (
                Swatch::Line(colour::series(2), 2, false),
                theme
                    .pick(
                        "speed envelope V / max ratio (unlimited acceleration)",
                        "速度上限包络 V / 最大速度比（加速度不限）",
                    )
                    .to_string(),
            ),
            (
                Swatch::Line(colour::series(1), 3, true),
                theme
                    .pick("best constant speed (question 5)", "最佳匀速（问题 5）")
                    .to_string(),
            ),
            (
                Swatch::Line(colour::PATH, 1, true),
                theme.pick("segment joins", "路线分段处").to_string(),
            ),
        ];
        if p.exact.is_some() {
            entries.insert(
                1,
                (
                    Swatch::Line(colour::series(3), 2, false),
                    theme
                        .pick("exact plan's head speed", "精确方案的龙头速度")
                        .to_string(),
                ),
            );
        }
        legend(&legend_area, theme, &entries)?;
        Ok(Layout::default())
    }
}

/// 1, 2 or 5 times a power of ten, at least `raw`.
fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_round() {
        assert_eq!(nice_step(0.7), 1.0);
        assert_eq!(nice_step(130.0), 200.0);
        assert_eq!(nice_step(40.0), 50.0);
    }
}
