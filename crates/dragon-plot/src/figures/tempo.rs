//! Figure: the tempo plan. The head's planned speed against its station, under the speed
//! envelope that the handle-speed limit alone allows, beside the best constant speed, with the
//! route's joins marked and the planned time along the top.

use glam::DVec2;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::{
    Chart, Margins, Swatch, axes, band, check_series, decimals, frame, label, legend, value_chart,
};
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
    /// The name of the segment that starts at each join (`joins_m`'s order), and first the
    /// name of the segment the span starts on; empty for no names.
    pub segment_names: Vec<String>,
    /// Stretches of the exact plan where the handle-acceleration limit holds it below the
    /// speed envelope, m from the span's start.
    pub accel_bands_m: Vec<(f64, f64)>,
    /// Whether the route is the contest route, whose best constant speed is question 5.
    pub contest_route: bool,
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
    /// Each section's stretch (m from the span's start) and the head speed it holds, m/s.
    pub steps: Vec<(f64, f64, f64)>,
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
                "Tempo in {} section{}: {planned:.1} s against {:.1} s exact and {constant:.1} s at one speed (handle acceleration {accel})",
                e.sections,
                if e.sections == 1 { "" } else { "s" },
                e.time_s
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
        // The legend's rows: three when the sectioned plan's entries join the others.
        let legend_h = if p.exact.is_some() { 96 } else { 66 };
        let (body, legend_area) = frame(root, theme, &title, legend_h)?;
        // Room above the chart for the time axis: its ticks and labels stand outside the
        // plotting area, clear of the curves.
        let (_, body) = body.split_vertically(TIME_AXIS_PX);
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
        // Where the acceleration limit binds: shaded under everything else.
        for &(a, b) in &p.accel_bands_m {
            band(&mut chart, a, b, ACCEL_SHADE)?;
        }
        let band_label = theme.pick("acceleration limit binds", "加速度限制起作用");
        if let Some(&(a, b)) = p
            .accel_bands_m
            .iter()
            .max_by(|x, y| (x.1 - x.0).total_cmp(&(y.1 - y.0)))
        {
            // Centred over the band, but kept inside the plotting area.
            let (w, _) = body
                .estimate_text_size(band_label, &theme.tick())
                .map_err(draw_err)?;
            let half = w as i32 / 2 + 4;
            let centre = chart.backend_coord(&(0.5 * (a + b), y1)).0;
            let (left, right) = (
                chart.backend_coord(&(x0, y1)).0,
                chart.backend_coord(&(x1, y1)).0,
            );
            let shift = centre.clamp(left + half, (right - half).max(left + half)) - centre;
            label(
                &mut chart,
                theme,
                band_label,
                DVec2::new(0.5 * (a + b), y1),
                (shift, 6),
                (HPos::Center, VPos::Top),
            )?;
        }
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
                envelope_colour().plotters().stroke_width(6),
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
                    colour::series(3).plotters().stroke_width(3),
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
        // The sections as steps: each one's speed across its stretch, over the exact plan.
        if let Some(e) = &p.exact {
            let steps: Vec<(f64, f64)> = e
                .steps
                .iter()
                .flat_map(|&(a, b, v)| [(a, v), (b, v)])
                .collect();
            if !steps.is_empty() {
                chart
                    .draw_series(LineSeries::new(
                        steps,
                        colour::INK.plotters().stroke_width(1),
                    ))
                    .map_err(draw_err)?;
            }
        }
        // The segments' names, each beside the join it starts at, in rows so none overlap.
        segment_names(&mut chart, &body, theme, p, x0)?;
        time_axis(&mut chart, &body, theme, p, planned, y1)?;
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
                Swatch::Line(envelope_colour(), 6, false),
                theme
                    .pick(
                        "speed envelope V / max ratio (unlimited acceleration)",
                        "速度上限包络 V / 最大速度比（加速度不限）",
                    )
                    .to_string(),
            ),
            (
                Swatch::Line(colour::series(1), 3, true),
                if p.contest_route {
                    theme.pick("best constant speed (question 5)", "最佳匀速（问题 5）")
                } else {
                    theme.pick("best constant speed", "最佳匀速")
                }
                .to_string(),
            ),
            (
                Swatch::Line(colour::PATH, 1, true),
                theme.pick("segment joins", "路线分段处").to_string(),
            ),
        ];
        if !p.accel_bands_m.is_empty() {
            entries.push((
                Swatch::Fill(ACCEL_SHADE, ACCEL_SHADE),
                theme
                    .pick(
                        "handle acceleration limit binds (below the envelope)",
                        "把手加速度限制起作用（低于包络）",
                    )
                    .to_string(),
            ));
        }
        if let Some(e) = &p.exact
            && !e.steps.is_empty()
        {
            entries.insert(
                1,
                (
                    Swatch::Line(colour::INK, 1, false),
                    theme.pick("section speeds", "各段速度").to_string(),
                ),
            );
        }
        if p.exact.is_some() {
            entries.insert(
                1,
                (
                    Swatch::Line(colour::series(3), 3, false),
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

/// The envelope's colour: light, and drawn wide beneath the plans, so that it shows where
/// they run along it.
fn envelope_colour() -> colour::Rgb {
    colour::series(2).mix(colour::BACKGROUND, 0.45)
}

/// Height of the strip above the chart that holds the time axis, SVG units.
const TIME_AXIS_PX: u32 = 30;

/// The shade of the stretches where the acceleration limit binds.
const ACCEL_SHADE: colour::Rgb = colour::Rgb(255, 228, 196);

/// The planned time along the top, outside the plotting area: a tick every round number of
/// seconds pointing up, its label above it; a label that would run into the one before is
/// left out (the head is slow there, so the seconds crowd), its tick kept.
fn time_axis(
    chart: &mut Chart<'_, '_>,
    area: &Area<'_>,
    theme: &Theme,
    p: &TempoProfile,
    planned: f64,
    y1: f64,
) -> Result<()> {
    let step = nice_step(planned / 8.0);
    let style = theme.tick();
    let mut last_right = i32::MIN;
    let mut k = 0;
    loop {
        let t = k as f64 * step;
        if t > planned + 1e-9 {
            break;
        }
        k += 1;
        let i = p.time_s.partition_point(|&x| x < t).min(p.time_s.len() - 1);
        let s = p.station_m[i];
        chart
            .draw_series(std::iter::once(
                EmptyElement::at((s, y1))
                    + PathElement::new(vec![(0, 0), (0, -6)], colour::INK.plotters()),
            ))
            .map_err(draw_err)?;
        let text = format!("{t:.0} s");
        let (w, _) = area.estimate_text_size(&text, &style).map_err(draw_err)?;
        let x = chart.backend_coord(&(s, y1)).0;
        let (left, right) = (x - w as i32 / 2, x + w as i32 / 2);
        if left < last_right + 8 {
            continue;
        }
        last_right = right;
        label(
            chart,
            theme,
            &text,
            DVec2::new(s, y1),
            (0, -8),
            (HPos::Center, VPos::Bottom),
        )?;
    }
    Ok(())
}

/// The segments' names near the foot of the chart, each just right of the join where its
/// segment starts (the first at the span's start), in the lowest row where it clears the
/// names before it.
fn segment_names(
    chart: &mut Chart<'_, '_>,
    area: &Area<'_>,
    theme: &Theme,
    p: &TempoProfile,
    x0: f64,
) -> Result<()> {
    if p.segment_names.is_empty() {
        return Ok(());
    }
    let style = theme.tick();
    let starts = std::iter::once(x0).chain(p.joins_m.iter().copied());
    let mut rows: Vec<i32> = Vec::new();
    for (s, name) in starts.zip(&p.segment_names) {
        let (w, h) = area.estimate_text_size(name, &style).map_err(draw_err)?;
        let x = chart.backend_coord(&(s, 0.0)).0 + 4;
        let row = match rows.iter().position(|&r| r + 8 <= x) {
            Some(r) => r,
            None => {
                rows.push(i32::MIN);
                rows.len() - 1
            }
        };
        rows[row] = x + w as i32;
        label(
            chart,
            theme,
            name,
            DVec2::new(s, 0.0),
            (4, -6 - row as i32 * (h as i32 + 4)),
            (HPos::Left, VPos::Bottom),
        )?;
    }
    Ok(())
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
