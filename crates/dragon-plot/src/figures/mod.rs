//! The figures of the paper, one file per figure, and the drawing pieces they share: charts
//! with equal axis scales for plans of the dragon, value charts, bench outlines, legends.

pub mod contact;
pub mod fit;
pub mod formation;
pub mod map;
pub mod pitch_scan;
pub mod ratio;
pub mod separation;
pub mod speed;
pub mod tempo;
pub mod turn;

use dragon_core::Rect;
use glam::DVec2;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::colour::{self, Rgb};
use crate::error::{PlotError, Result, draw_err};
use crate::geometry::{Bounds, clip_polygon, clip_polyline};
use crate::render::{Area, PanelMap, Theme};

/// A chart over two f64 axes on the SVG backend.
pub type Chart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Room for tick labels and axis descriptions, in SVG units.
#[derive(Clone, Copy, Debug)]
pub struct Margins {
    /// Outer margin on every side.
    pub outer: u32,
    /// Height of the x label area.
    pub x_labels: u32,
    /// Width of the y label area.
    pub y_labels: u32,
}

impl Margins {
    /// Margins for a plan view with metre ticks.
    pub const PLAN: Margins = Margins {
        outer: 12,
        x_labels: 52,
        y_labels: 62,
    };
}

fn builder<'a, 'b>(area: &'a Area<'b>, m: Margins) -> ChartBuilder<'a, 'b, SVGBackend<'b>> {
    let mut b = ChartBuilder::on(area);
    b.margin(m.outer)
        .margin_right(m.outer + 10)
        .x_label_area_size(m.x_labels)
        .y_label_area_size(m.y_labels);
    b
}

/// A chart over `view` with equal scales on both axes: `view` is grown to the plotting
/// area's shape. Returns the chart, its world-to-SVG map and the view actually shown.
pub fn plan_chart<'a, 'b>(
    area: &'a Area<'b>,
    view: Bounds,
    margins: Margins,
    name: &str,
) -> Result<(Chart<'a, 'b>, PanelMap, Bounds)> {
    if view.is_empty() || !view.size().is_finite() {
        return Err(PlotError::BadInput(format!("nothing to show in {name}")));
    }
    // Build once to learn the plotting area's shape (building draws nothing), then again.
    let probe = builder(area, margins)
        .build_cartesian_2d(0.0..1.0, 0.0..1.0)
        .map_err(draw_err)?;
    let (w, h) = probe.plotting_area().dim_in_pixel();
    let view = view.with_aspect(w.max(1) as f64 / h.max(1) as f64);
    let chart = builder(area, margins)
        .build_cartesian_2d(view.min.x..view.max.x, view.min.y..view.max.y)
        .map_err(draw_err)?;
    let map = panel_map(&chart, name, view);
    Ok((chart, map, view))
}

/// A chart over the given ranges.
pub fn value_chart<'a, 'b>(
    area: &'a Area<'b>,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    margins: Margins,
) -> Result<Chart<'a, 'b>> {
    if !(x.start < x.end && y.start < y.end) {
        return Err(PlotError::BadInput(format!(
            "empty axis range x {x:?}, y {y:?}"
        )));
    }
    builder(area, margins)
        .build_cartesian_2d(x, y)
        .map_err(draw_err)
}

/// The world-to-SVG map of a chart, from the corners of its view.
pub fn panel_map(chart: &Chart<'_, '_>, name: &str, view: Bounds) -> PanelMap {
    let (x0, y0) = chart.backend_coord(&(view.min.x, view.min.y));
    let (x1, y1) = chart.backend_coord(&(view.max.x, view.max.y));
    let size = view.size();
    let scale = DVec2::new((x1 - x0) as f64 / size.x, (y1 - y0) as f64 / size.y);
    let origin = DVec2::new(x0 as f64, y0 as f64) - scale * view.min;
    PanelMap {
        name: name.to_string(),
        origin,
        scale,
    }
}

/// Decimals that tell apart ticks over a range of `span`.
pub fn decimals(span: f64) -> usize {
    if !(span.is_finite() && span > 0.0) {
        return 2;
    }
    let step = span / 8.0;
    (-step.log10().floor()).clamp(0.0, 8.0) as usize
}

/// A tick label with `decimals` places, never "-0.00".
pub fn tick(v: f64, decimals: usize) -> String {
    let text = format!("{v:.decimals$}");
    if text.starts_with('-') && text[1..].chars().all(|c| c == '0' || c == '.') {
        text[1..].to_string()
    } else {
        text
    }
}

/// Draw the axes with light grid lines, tick labels and unit-carrying descriptions.
pub fn axes(
    chart: &mut Chart<'_, '_>,
    theme: &Theme,
    x_desc: &str,
    y_desc: &str,
    x_decimals: usize,
    y_decimals: usize,
) -> Result<()> {
    let fx = move |v: &f64| tick(*v, x_decimals);
    let fy = move |v: &f64| tick(*v, y_decimals);
    // As many x ticks as fit side by side (a label is its digits, the sign and point, and a
    // gap), at most 8, so a narrow panel's labels never run into each other.
    let width_px = chart.plotting_area().dim_in_pixel().0 as f64;
    let label_px = (x_decimals + 3) as f64 * 9.0 + 24.0;
    let x_ticks = ((width_px / label_px).floor() as usize).clamp(2, 8);
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_labels(x_ticks)
        .y_labels(8)
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .label_style(theme.tick())
        .axis_desc_style(theme.axis())
        .bold_line_style(colour::GRID.plotters())
        .light_line_style(TRANSPARENT)
        .axis_style(colour::INK.plotters())
        .draw()
        .map_err(draw_err)
}

/// Fill and outline a bench rectangle, clipped to `view`.
pub fn bench(
    chart: &mut Chart<'_, '_>,
    rect: &Rect,
    fill: Rgb,
    edge: Rgb,
    edge_width: u32,
    view: &Bounds,
) -> Result<()> {
    polygon(chart, &rect.corners(), fill, Some((edge, edge_width)), view)
}

/// Fill a polygon and optionally outline it, clipped to `view`.
pub fn polygon(
    chart: &mut Chart<'_, '_>,
    points: &[DVec2],
    fill: Rgb,
    edge: Option<(Rgb, u32)>,
    view: &Bounds,
) -> Result<()> {
    let clipped = clip_polygon(points, view);
    if clipped.len() < 3 {
        return Ok(());
    }
    let pts: Vec<(f64, f64)> = clipped.iter().map(|p| (p.x, p.y)).collect();
    chart
        .draw_series(std::iter::once(Polygon::new(
            pts.clone(),
            fill.plotters().filled(),
        )))
        .map_err(draw_err)?;
    if let Some((edge, width)) = edge {
        let mut closed = pts;
        closed.push(closed[0]);
        chart
            .draw_series(std::iter::once(PathElement::new(
                closed,
                edge.plotters().stroke_width(width),
            )))
            .map_err(draw_err)?;
    }
    Ok(())
}

/// The dashes and gaps of a dashed line `width` units wide, in SVG units: the same for
/// [`polyline`] and [`fine_polyline`], so both kinds of curve look alike.
fn dash_pattern(width: u32) -> (u32, u32) {
    (4 * width + 4, 3 * width + 3)
}

/// Stroke a polyline clipped to `view`, solid or dashed.
pub fn polyline(
    chart: &mut Chart<'_, '_>,
    points: &[DVec2],
    colour: Rgb,
    width: u32,
    dashed: bool,
    view: &Bounds,
) -> Result<()> {
    for run in clip_polyline(points, view) {
        let pts: Vec<(f64, f64)> = run.iter().map(|p| (p.x, p.y)).collect();
        let style = colour.plotters().stroke_width(width);
        if dashed {
            let (on, off) = dash_pattern(width);
            chart
                .draw_series(std::iter::once(plotters::element::DashedPathElement::new(
                    pts, on as i32, off as i32, style,
                )))
                .map_err(draw_err)?;
        } else {
            chart
                .draw_series(std::iter::once(PathElement::new(pts, style)))
                .map_err(draw_err)?;
        }
    }
    Ok(())
}

/// Stroke a polyline clipped to `view` with sub-unit precision, solid or dashed, at the
/// point of the drawing order where it is called.
///
/// Plotters rounds every vertex to a whole SVG unit, which turns a finely sampled curve
/// into visible corners. So the curve goes into the SVG as a placeholder text carrying
/// its exact path (SVG units through `map`), which [`crate::render::render`] replaces by a
/// `<path>`; the placeholder keeps the curve's place among the other elements.
#[allow(clippy::too_many_arguments)]
pub fn fine_polyline(
    chart: &mut Chart<'_, '_>,
    theme: &Theme,
    map: &PanelMap,
    points: &[DVec2],
    colour: Rgb,
    width: u32,
    dashed: bool,
    view: &Bounds,
) -> Result<()> {
    use std::fmt::Write as _;
    for run in clip_polyline(points, view) {
        let mut d = String::new();
        for (k, p) in run.iter().enumerate() {
            let q = map.to_svg(*p);
            let _ = write!(d, "{}{:.2} {:.2}", if k == 0 { "M" } else { "L" }, q.x, q.y);
        }
        let dash = if dashed {
            let (on, off) = dash_pattern(width);
            format!("{on} {off}")
        } else {
            String::new()
        };
        let text = crate::render::fine_path_placeholder(&colour.hex(), width, &dash, &d);
        let at = (view.min.x, view.min.y);
        chart
            .draw_series(std::iter::once(Text::new(text, at, theme.tick())))
            .map_err(draw_err)?;
    }
    Ok(())
}

/// A filled dot of `radius` SVG units at `p`, if inside `view`.
pub fn dot(
    chart: &mut Chart<'_, '_>,
    p: DVec2,
    radius: u32,
    fill: Rgb,
    view: &Bounds,
) -> Result<()> {
    if !view.contains(p) {
        return Ok(());
    }
    chart
        .draw_series(std::iter::once(Circle::new(
            (p.x, p.y),
            radius,
            fill.plotters().filled(),
        )))
        .map_err(draw_err)?;
    chart
        .draw_series(std::iter::once(Circle::new(
            (p.x, p.y),
            radius,
            colour::INK.plotters().stroke_width(1),
        )))
        .map_err(draw_err)?;
    Ok(())
}

/// A filled dot of `radius` SVG units at `p` on a value chart.
pub fn dot_value(chart: &mut Chart<'_, '_>, p: DVec2, radius: u32, fill: Rgb) -> Result<()> {
    let x = chart.x_range();
    let y = chart.y_range();
    let view = Bounds {
        min: DVec2::new(x.start, y.start),
        max: DVec2::new(x.end, y.end),
    };
    dot(chart, p, radius, fill, &view)
}

/// A text label at world point `p`, shifted by `offset` SVG units, anchored at `anchor`.
pub fn label(
    chart: &mut Chart<'_, '_>,
    theme: &Theme,
    text: &str,
    p: DVec2,
    offset: (i32, i32),
    anchor: (HPos, VPos),
) -> Result<()> {
    let style = theme.tick().pos(Pos::new(anchor.0, anchor.1));
    chart
        .draw_series(std::iter::once(
            EmptyElement::at((p.x, p.y)) + Text::new(text.to_string(), offset, style),
        ))
        .map_err(draw_err)?;
    Ok(())
}

/// A vertical band from `x0` to `x1` over the whole y range of a value chart.
pub fn band(chart: &mut Chart<'_, '_>, x0: f64, x1: f64, fill: Rgb) -> Result<()> {
    let y = chart.y_range();
    let x = chart.x_range();
    let (a, b) = (x0.max(x.start), x1.min(x.end));
    if a >= b {
        return Ok(());
    }
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(a, y.start), (b, y.end)],
            fill.plotters().filled(),
        )))
        .map_err(draw_err)?;
    Ok(())
}

/// How a legend entry is drawn.
#[derive(Clone, Copy, Debug)]
pub enum Swatch {
    /// A filled box with an outline.
    Fill(Rgb, Rgb),
    /// A line of the given width; dashed or solid.
    Line(Rgb, u32, bool),
    /// A dot.
    Dot(Rgb),
}

/// Draw legend entries centred in rows across `area`; returns nothing but fails on a drawing
/// error. Entries wrap to a new row when the area is too narrow.
pub fn legend(area: &Area<'_>, theme: &Theme, entries: &[(Swatch, String)]) -> Result<()> {
    let style = theme.caption();
    let (w, h) = area.dim_in_pixel();
    let swatch_w = 30;
    let gap = 28;
    let row_h = 30;
    let widths: Vec<i32> = entries
        .iter()
        .map(|(_, text)| {
            area.estimate_text_size(text, &style)
                .map(|(tw, _)| swatch_w + 8 + tw as i32)
                .map_err(draw_err)
        })
        .collect::<Result<_>>()?;
    // Greedy rows.
    let mut rows: Vec<Vec<usize>> = vec![Vec::new()];
    let mut used = 0;
    for (i, &ew) in widths.iter().enumerate() {
        let last = rows.last_mut().expect("rows has one row");
        if !last.is_empty() && used + gap + ew > w as i32 - 20 {
            rows.push(vec![i]);
            used = ew;
        } else {
            used += if last.is_empty() { ew } else { gap + ew };
            last.push(i);
        }
    }
    let top = (h as i32 - row_h * rows.len() as i32) / 2;
    for (r, row) in rows.iter().enumerate() {
        let total: i32 = row.iter().map(|&i| widths[i]).sum::<i32>() + gap * (row.len() as i32 - 1);
        let mut x = (w as i32 - total) / 2;
        let y = top + r as i32 * row_h + row_h / 2;
        for &i in row {
            let (swatch, text) = &entries[i];
            match *swatch {
                Swatch::Fill(fill, edge) => {
                    area.draw(&Rectangle::new(
                        [(x, y - 8), (x + swatch_w, y + 8)],
                        fill.plotters().filled(),
                    ))
                    .map_err(draw_err)?;
                    area.draw(&Rectangle::new(
                        [(x, y - 8), (x + swatch_w, y + 8)],
                        edge.plotters().stroke_width(2),
                    ))
                    .map_err(draw_err)?;
                }
                Swatch::Line(c, width, dashed) => {
                    let style = c.plotters().stroke_width(width);
                    if dashed {
                        for k in 0..3 {
                            let x0 = x + k * 11;
                            area.draw(&PathElement::new(vec![(x0, y), (x0 + 7, y)], style))
                                .map_err(draw_err)?;
                        }
                    } else {
                        area.draw(&PathElement::new(vec![(x, y), (x + swatch_w, y)], style))
                            .map_err(draw_err)?;
                    }
                }
                Swatch::Dot(c) => {
                    area.draw(&Circle::new(
                        (x + swatch_w / 2, y),
                        6,
                        c.plotters().filled(),
                    ))
                    .map_err(draw_err)?;
                    area.draw(&Circle::new(
                        (x + swatch_w / 2, y),
                        6,
                        colour::INK.plotters().stroke_width(1),
                    ))
                    .map_err(draw_err)?;
                }
            }
            area.draw(&Text::new(
                text.clone(),
                (x + swatch_w + 8, y),
                style.pos(Pos::new(HPos::Left, VPos::Center)),
            ))
            .map_err(draw_err)?;
            x += widths[i] + gap;
        }
    }
    Ok(())
}

/// Words of `text` for line breaking, each with whether a space comes before it. A run of
/// Latin letters, digits and signs is one word; every CJK character is a word of its own
/// (Chinese breaks between any two characters).
fn words(text: &str) -> Vec<(String, bool)> {
    let is_cjk =
        |c: char| ('\u{2e80}'..='\u{9fff}').contains(&c) || ('\u{ff00}'..='\u{ffef}').contains(&c);
    // Closing punctuation stays with the character before it.
    let is_closing = |c: char| matches!(c, '，' | '。' | '、' | '；' | '：' | '）' | '！' | '？');
    let mut out: Vec<(String, bool)> = Vec::new();
    // Whether the last word may still grow, whether it ends in a CJK character, and whether
    // whitespace came since it.
    let (mut open, mut last_cjk, mut space) = (false, false, false);
    for c in text.chars() {
        if c.is_whitespace() {
            open = false;
            space = true;
            continue;
        }
        let cjk = is_cjk(c);
        let joins = open && (is_closing(c) || (!cjk && !last_cjk));
        match out.last_mut() {
            Some((word, _)) if joins => word.push(c),
            _ => {
                out.push((c.to_string(), space));
                space = false;
            }
        }
        open = true;
        last_cjk = cjk;
    }
    out
}

/// `text` broken into lines no wider than `width` in `style`, as the area measures them.
pub fn wrap(area: &Area<'_>, style: &TextStyle<'_>, text: &str, width: u32) -> Result<Vec<String>> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for (word, space) in words(text) {
        let candidate = if line.is_empty() {
            word.clone()
        } else if space {
            format!("{line} {word}")
        } else {
            format!("{line}{word}")
        };
        let (w, _) = area
            .estimate_text_size(&candidate, style)
            .map_err(draw_err)?;
        if w > width && !line.is_empty() {
            lines.push(std::mem::replace(&mut line, word));
        } else {
            line = candidate;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    Ok(lines)
}

/// A caption paragraph: `text` wrapped to the width of `area` less `margin` on each side,
/// drawn from its top-left corner in the caption style at `size` SVG units.
pub fn paragraph(area: &Area<'_>, theme: &Theme, text: &str, size: f64, margin: u32) -> Result<()> {
    let style = theme.text(size);
    let (w, _) = area.dim_in_pixel();
    let line_h = (size * 1.35).round() as i32;
    for (k, line) in wrap(area, &style, text, w.saturating_sub(2 * margin))?
        .into_iter()
        .enumerate()
    {
        area.draw(&Text::new(
            line,
            (margin as i32, k as i32 * line_h),
            style.pos(Pos::new(HPos::Left, VPos::Top)),
        ))
        .map_err(draw_err)?;
    }
    Ok(())
}

/// Split off a title strip and a legend strip of `legend_h` from `root`, draw the title, and
/// return (body, legend area).
pub fn frame<'b>(
    root: &Area<'b>,
    theme: &Theme,
    title: &str,
    legend_h: u32,
) -> Result<(Area<'b>, Area<'b>)> {
    let titled = root.titled(title, theme.title()).map_err(draw_err)?;
    let (_, h) = titled.dim_in_pixel();
    let (body, legend) = titled.split_vertically(h.saturating_sub(legend_h));
    Ok((body, legend))
}

/// Check that a series is non-empty, of one length, and finite.
pub fn check_series(what: &str, xs: &[f64], ys: &[f64]) -> Result<()> {
    if xs.is_empty() {
        return Err(PlotError::BadInput(format!("{what}: no samples")));
    }
    if xs.len() != ys.len() {
        return Err(PlotError::BadInput(format!(
            "{what}: {} abscissae but {} values",
            xs.len(),
            ys.len()
        )));
    }
    if xs.iter().chain(ys).any(|v| !v.is_finite()) {
        return Err(PlotError::BadInput(format!(
            "{what}: a value is not finite"
        )));
    }
    Ok(())
}

/// The range of `values` grown by `pad` of its span on each side (at least `min_span`).
pub fn padded_range(values: impl Iterator<Item = f64>, pad: f64, min_span: f64) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let span = (hi - lo).max(min_span);
    let mid = 0.5 * (lo + hi);
    (mid - span * (0.5 + pad), mid + span * (0.5 + pad))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimals_follow_the_span() {
        assert_eq!(decimals(300.0), 0);
        assert_eq!(decimals(0.004), 4);
        assert_eq!(decimals(1.0), 1);
    }

    #[test]
    fn ticks_have_no_negative_zero() {
        assert_eq!(tick(-0.0001, 2), "0.00");
        assert_eq!(tick(-0.01, 2), "-0.01");
        assert_eq!(tick(3.0, 0), "3");
    }

    #[test]
    fn words_break_latin_at_spaces_and_chinese_between_characters() {
        let w = |t: &str| -> Vec<String> { words(t).into_iter().map(|(w, _)| w).collect() };
        assert_eq!(
            w("p* = 0.45 m, the answer"),
            ["p*", "=", "0.45", "m,", "the", "answer"]
        );
        assert_eq!(
            w("最小螺距，p* = 0.45 m"),
            ["最", "小", "螺", "距，", "p*", "=", "0.45", "m"]
        );
        let spaced: Vec<bool> = words("纵轴 p*").into_iter().map(|(_, s)| s).collect();
        assert_eq!(spaced, [false, false, true]);
    }

    #[test]
    fn padded_range_never_collapses() {
        let (a, b) = padded_range([1.0, 1.0].into_iter(), 0.05, 0.01);
        assert!(a < 1.0 && b > 1.0);
    }
}
