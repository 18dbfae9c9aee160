//! The design-map figure of `dragon map`: one answer over one or two configuration keys.
//!
//! Over two keys it is a heatmap: one cell per grid point, coloured by viridis on a colour bar
//! at the right, contour lines at the colour bar's ticks where a 2 × 2 block of points all have
//! an answer (marching squares on the grid), points without an answer hatched grey, and the
//! contest point ringed so that the pixel at its centre keeps its cell's colour. Over one key it
//! is a line plot with the points marked, the points without an answer shaded and hatched, and
//! the contest value marked by a vertical line. A map with more points than the figure has
//! room for (a million-point sweep) is drawn in blocks of neighbouring points, so that its
//! drawing stays a few thousand elements. The layout's panels `map` (axis units) and
//! `colour bar` (x across the bar from 0 to 1, y the answer) let tests and callers find any value
//! in the image.

use glam::DVec2;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use crate::colour::{self, Rgb};
use crate::error::{PlotError, Result, draw_err};
use crate::figures::{
    Chart, Margins, Swatch, axes, decimals, frame, label, legend, padded_range, panel_map,
    polyline, tick, value_chart,
};
use crate::geometry::Bounds;
use crate::render::{Area, Figure, Layout, Theme};

/// Cells without an answer.
const NO_ANSWER_FILL: Rgb = Rgb(232, 232, 232);
/// Their hatching.
const HATCH: Rgb = Rgb(150, 150, 150);
/// Contour lines.
const CONTOUR: Rgb = Rgb(255, 255, 255);
/// Strips of the colour bar.
const BAR_STRIPS: usize = 256;
/// At most this many cells are drawn across; a finer map is drawn in blocks of its points.
const MAX_CELLS_X: usize = 900;
/// At most this many cells are drawn down.
const MAX_CELLS_Y: usize = 650;
/// Over one key, every point is marked with a dot only up to this many points.
const MAX_DOTS: usize = 300;

/// One answer over a grid of one or two keys.
#[derive(Clone, Debug, PartialEq)]
pub struct MapData {
    /// Figure title.
    pub title: String,
    /// Description of the x axis, with its unit or key.
    pub x_label: String,
    /// Description of the y axis; `None` for a map over one key.
    pub y_label: Option<String>,
    /// Description of the answer, with its unit.
    pub z_label: String,
    /// The x values, increasing.
    pub xs: Vec<f64>,
    /// The y values, increasing; empty for a map over one key.
    pub ys: Vec<f64>,
    /// The answer at `(xs[ix], ys[iy])` at index `iy · xs.len() + ix`; `None` when there is none.
    pub values: Vec<Option<f64>>,
    /// The contest configuration's point, `(x, y)` (`y` unused over one key), if on the map.
    pub contest: Option<DVec2>,
}

impl MapData {
    fn ny(&self) -> usize {
        self.ys.len().max(1)
    }

    fn check(&self) -> Result<()> {
        let n = self.xs.len() * self.ny();
        if self.xs.is_empty() || self.values.len() != n {
            return Err(PlotError::BadInput(format!(
                "map: {} values for a {}×{} grid",
                self.values.len(),
                self.xs.len(),
                self.ny()
            )));
        }
        Ok(())
    }

    /// The map drawn in blocks of neighbouring points when it has more points across than
    /// `max_x` or down than `max_y`: finer cells than pixels would only multiply the drawing's
    /// elements. A block sits at the mean of its points' keys and shows the mean of their
    /// answers; it has no answer only where none of its points has one. `None` when the map
    /// is coarse enough as it is.
    fn in_blocks(&self, max_x: usize, max_y: usize) -> Option<MapData> {
        let (nx, ny) = (self.xs.len(), self.ny());
        let (bx, by) = (nx.div_ceil(max_x.max(1)), ny.div_ceil(max_y.max(1)));
        if bx <= 1 && by <= 1 {
            return None;
        }
        let mean_of = |values: &[f64], width: usize| -> Vec<f64> {
            values
                .chunks(width)
                .map(|c| c.iter().sum::<f64>() / c.len() as f64)
                .collect()
        };
        let xs = mean_of(&self.xs, bx);
        let ys = if self.ys.is_empty() {
            Vec::new()
        } else {
            mean_of(&self.ys, by)
        };
        let (cx, cy) = (xs.len(), ys.len().max(1));
        let mut sums = vec![(0.0_f64, 0_usize); cx * cy];
        for (k, v) in self.values.iter().enumerate() {
            if let Some(v) = v {
                let (ix, iy) = (k % nx, k / nx);
                let cell = &mut sums[(iy / by) * cx + ix / bx];
                cell.0 += v;
                cell.1 += 1;
            }
        }
        Some(MapData {
            xs,
            ys,
            values: sums
                .into_iter()
                .map(|(sum, n)| (n > 0).then(|| sum / n as f64))
                .collect(),
            ..self.clone()
        })
    }

    /// The range of the answers, never empty.
    pub fn value_range(&self) -> (f64, f64) {
        let (lo, hi) = self
            .values
            .iter()
            .flatten()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        if !(lo.is_finite() && hi.is_finite()) {
            return (0.0, 1.0);
        }
        // Tick labels carry at most nine decimals, so a spread below 1e-7 (an answer constant
        // up to rounding) would be labelled with one number at every tick: such a range is
        // drawn around its middle instead.
        if hi - lo >= 1e-7 {
            (lo, hi)
        } else {
            let mid = 0.5 * (lo + hi);
            let pad = (mid.abs() * 0.01).max(1e-6);
            (mid - pad, mid + pad)
        }
    }
}

/// The edges of the cells around `values`: midpoints, and half a step beyond the ends.
fn cell_edges(values: &[f64]) -> Vec<f64> {
    if values.len() == 1 {
        let half = (values[0].abs() * 0.05).max(0.5);
        return vec![values[0] - half, values[0] + half];
    }
    let n = values.len();
    let mut e = Vec::with_capacity(n + 1);
    e.push(values[0] - 0.5 * (values[1] - values[0]));
    for w in values.windows(2) {
        e.push(0.5 * (w[0] + w[1]));
    }
    e.push(values[n - 1] + 0.5 * (values[n - 1] - values[n - 2]));
    e
}

/// About `count` round values inside `[lo, hi]`.
fn nice_ticks(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let raw = (hi - lo) / count.max(1) as f64;
    if !(raw.is_finite() && raw > 0.0) {
        return vec![lo];
    }
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// The design-map figure.
#[derive(Clone, Debug)]
pub struct MapFigure<'a> {
    /// File stem, `map` for `dragon map`.
    pub stem: String,
    /// What to draw.
    pub map: &'a MapData,
}

/// Hatch the rectangle `cell` with diagonal lines `spacing` apart (in x units).
fn hatch(chart: &mut Chart<'_, '_>, cell: &Bounds, spacing: DVec2) -> Result<()> {
    let size = cell.size();
    let n = (size.x / spacing.x).ceil() as i64 + (size.y / spacing.y).ceil() as i64;
    for k in -n..=n {
        // Lines x − x0 = (y − y0)·(spacing.x / spacing.y) + k·spacing.x, clipped to the cell.
        let slope = spacing.x / spacing.y;
        let a = DVec2::new(cell.min.x + k as f64 * spacing.x, cell.min.y);
        let b = DVec2::new(a.x + slope * size.y, cell.max.y);
        polyline(chart, &[a, b], HATCH, 1, false, cell)?;
    }
    Ok(())
}

/// Marching squares over the grid of point values at `level`: the segments, in axis units.
fn contour_segments(m: &MapData, level: f64) -> Vec<[DVec2; 2]> {
    let nx = m.xs.len();
    let mut out = Vec::new();
    for iy in 0..m.ys.len().saturating_sub(1) {
        for ix in 0..nx.saturating_sub(1) {
            let at = |dx: usize, dy: usize| m.values[(iy + dy) * nx + ix + dx];
            let (Some(v00), Some(v10), Some(v11), Some(v01)) =
                (at(0, 0), at(1, 0), at(1, 1), at(0, 1))
            else {
                continue;
            };
            let p = |dx: usize, dy: usize| DVec2::new(m.xs[ix + dx], m.ys[iy + dy]);
            // Corners counterclockwise; a crossing on each edge whose ends straddle the level.
            let corners = [
                (p(0, 0), v00),
                (p(1, 0), v10),
                (p(1, 1), v11),
                (p(0, 1), v01),
            ];
            let mut hits = Vec::with_capacity(4);
            for k in 0..4 {
                let (a, va) = corners[k];
                let (b, vb) = corners[(k + 1) % 4];
                if (va < level) != (vb < level) {
                    let t = (level - va) / (vb - va);
                    hits.push(a + (b - a) * t);
                }
            }
            match hits.len() {
                2 => out.push([hits[0], hits[1]]),
                4 => {
                    // A saddle: pair the crossings by the centre's side.
                    let centre = 0.25 * (v00 + v10 + v11 + v01);
                    if (centre < level) == (v00 < level) {
                        out.push([hits[0], hits[3]]);
                        out.push([hits[1], hits[2]]);
                    } else {
                        out.push([hits[0], hits[1]]);
                        out.push([hits[2], hits[3]]);
                    }
                }
                _ => {}
            }
        }
    }
    out
}

/// The legend entry of the hatched points.
fn no_answer_entry(theme: &Theme) -> (Swatch, String) {
    let text = theme.pick("no answer or failed (hatched)", "无解或失败（斜线）");
    (Swatch::Fill(NO_ANSWER_FILL, HATCH), text.to_string())
}

/// A value chart over `view` with its axes drawn, its margins, and the spacing of hatch lines
/// in axis units (about 9 SVG units apart, at 45° on screen).
fn axis_chart<'a, 'b>(
    area: &'a Area<'b>,
    theme: &Theme,
    view: &Bounds,
    x_label: &str,
    y_label: &str,
) -> Result<(Chart<'a, 'b>, Margins, DVec2)> {
    let size = view.size();
    let y_dec = decimals(size.y) + 1;
    let margins = Margins {
        outer: 16,
        x_labels: 56,
        y_labels: 44 + 11 * (y_dec as u32 + 2),
    };
    let mut chart = value_chart(
        area,
        view.min.x..view.max.x,
        view.min.y..view.max.y,
        margins,
    )?;
    axes(
        &mut chart,
        theme,
        x_label,
        y_label,
        decimals(size.x) + 1,
        y_dec,
    )?;
    let (pw, ph) = chart.plotting_area().dim_in_pixel();
    let spacing = DVec2::new(
        9.0 * size.x / pw.max(1) as f64,
        9.0 * size.y / ph.max(1) as f64,
    );
    Ok((chart, margins, spacing))
}

impl MapFigure<'_> {
    fn colour(&self, v: f64, lo: f64, hi: f64) -> Rgb {
        colour::viridis((v - lo) / (hi - lo))
    }

    fn heatmap(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let m = self.map;
        let (body, legend_area) = frame(root, theme, &m.title, 44)?;
        let (w, _) = body.dim_in_pixel();
        let (main, bar_area) = body.split_horizontally(w.saturating_sub(170));
        let xe = cell_edges(&m.xs);
        let ye = cell_edges(&m.ys);
        let (x0, x1) = (xe[0], xe[xe.len() - 1]);
        let (y0, y1) = (ye[0], ye[ye.len() - 1]);
        let view = Bounds {
            min: DVec2::new(x0, y0),
            max: DVec2::new(x1, y1),
        };
        let y_label = m.y_label.as_deref().unwrap_or("");
        let (mut chart, margins, spacing) = axis_chart(&main, theme, &view, &m.x_label, y_label)?;
        let (lo, hi) = m.value_range();
        let nx = m.xs.len();
        // The hatched background shows through wherever a point has no answer, in one piece.
        let answered = m.values.iter().flatten().count();
        if answered < m.values.len() {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x0, y0), (x1, y1)],
                    NO_ANSWER_FILL.plotters().filled(),
                )))
                .map_err(draw_err)?;
            hatch(&mut chart, &view, spacing)?;
        }
        for (k, v) in m.values.iter().enumerate() {
            let (ix, iy) = (k % nx, k / nx);
            let Some(v) = v else { continue };
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(xe[ix], ye[iy]), (xe[ix + 1], ye[iy + 1])],
                    self.colour(*v, lo, hi).plotters().filled(),
                )))
                .map_err(draw_err)?;
        }
        let ticks = nice_ticks(lo, hi, 6);
        // Contours read well on a mostly answered grid; on a ragged one they are fragments.
        let contours = m.xs.len() >= 3 && m.ys.len() >= 3 && 4 * answered >= 3 * m.values.len();
        if contours {
            for &level in &ticks {
                for [a, b] in contour_segments(m, level) {
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![(a.x, a.y), (b.x, b.y)],
                            CONTOUR.plotters().stroke_width(1),
                        )))
                        .map_err(draw_err)?;
                }
            }
        }
        let mut layout = Layout::default();
        layout.panels.push(panel_map(&chart, "map", view));
        if let Some(c) = m.contest.filter(|c| view.contains(*c)) {
            for (colour, width, radius) in [(colour::BACKGROUND, 4, 11), (colour::INK, 2, 11)] {
                chart
                    .draw_series(std::iter::once(Circle::new(
                        (c.x, c.y),
                        radius,
                        colour.plotters().stroke_width(width),
                    )))
                    .map_err(draw_err)?;
            }
            let right = c.x < 0.5 * (x0 + x1);
            label(
                &mut chart,
                theme,
                theme.pick("contest", "赛题"),
                c,
                (if right { 15 } else { -15 }, -15),
                (if right { HPos::Left } else { HPos::Right }, VPos::Bottom),
            )?;
        }
        layout
            .panels
            .push(self.colour_bar(&bar_area, theme, lo, hi, &ticks, margins)?);
        let mut entries = Vec::new();
        if answered < m.values.len() {
            entries.push(no_answer_entry(theme));
        }
        if m.contest.is_some() {
            entries.push((
                Swatch::Dot(colour::BACKGROUND),
                theme.pick("contest configuration", "赛题参数").to_string(),
            ));
        }
        if contours {
            entries.push((
                Swatch::Line(Rgb(150, 150, 150), 2, false),
                theme
                    .pick(
                        "contours (white) at the colour bar's ticks",
                        "等值线（白色，色标刻度）",
                    )
                    .to_string(),
            ));
        }
        legend(&legend_area, theme, &entries)?;
        Ok(layout)
    }

    fn colour_bar(
        &self,
        area: &Area<'_>,
        theme: &Theme,
        lo: f64,
        hi: f64,
        ticks: &[f64],
        main: Margins,
    ) -> Result<crate::render::PanelMap> {
        let dec = decimals(hi - lo) + 1;
        let mut chart = ChartBuilder::on(area)
            .margin(main.outer)
            .margin_left(8)
            .margin_right(8)
            .x_label_area_size(main.x_labels)
            .set_label_area_size(LabelAreaPosition::Right, 40 + 10 * (dec as u32 + 2))
            .build_cartesian_2d(0.0..1.0, lo..hi)
            .map_err(draw_err)?;
        let step = (hi - lo) / BAR_STRIPS as f64;
        chart
            .draw_series((0..BAR_STRIPS).map(|k| {
                let a = lo + k as f64 * step;
                let c = self.colour(a + 0.5 * step, lo, hi);
                Rectangle::new([(0.0, a), (1.0, a + step)], c.plotters().filled())
            }))
            .map_err(draw_err)?;
        let ticks = ticks.to_vec();
        let fy = move |v: &f64| tick(*v, dec);
        chart
            .configure_mesh()
            .disable_x_mesh()
            .disable_y_mesh()
            .disable_x_axis()
            .y_labels(ticks.len().max(2))
            .y_label_formatter(&fy)
            .y_desc(&self.map.z_label)
            .label_style(theme.tick())
            .axis_desc_style(theme.axis())
            .axis_style(colour::INK.plotters())
            .draw()
            .map_err(draw_err)?;
        let view = Bounds {
            min: DVec2::new(0.0, lo),
            max: DVec2::new(1.0, hi),
        };
        Ok(panel_map(&chart, "colour bar", view))
    }

    fn line_plot(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let m = self.map;
        let (body, legend_area) = frame(root, theme, &m.title, 44)?;
        let xe = cell_edges(&m.xs);
        let (x0, x1) = if m.xs.len() > 1 {
            (m.xs[0], m.xs[m.xs.len() - 1])
        } else {
            (xe[0], xe[1])
        };
        let (vlo, vhi) = m.value_range();
        let (lo, hi) = padded_range([vlo, vhi].into_iter(), 0.08, 1e-9);
        let view = Bounds {
            min: DVec2::new(x0, lo),
            max: DVec2::new(x1, hi),
        };
        let (mut chart, _, spacing) = axis_chart(&body, theme, &view, &m.x_label, &m.z_label)?;
        let mut any_none = false;
        // Each run of points without an answer is one shaded, hatched stretch.
        let mut ix = 0;
        while ix < m.values.len() {
            if m.values[ix].is_some() {
                ix += 1;
                continue;
            }
            let first = ix;
            while ix < m.values.len() && m.values[ix].is_none() {
                ix += 1;
            }
            {
                any_none = true;
                let cell = Bounds {
                    min: DVec2::new(xe[first].max(x0), lo),
                    max: DVec2::new(xe[ix].min(x1), hi),
                };
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(cell.min.x, lo), (cell.max.x, hi)],
                        NO_ANSWER_FILL.plotters().filled(),
                    )))
                    .map_err(draw_err)?;
                hatch(&mut chart, &cell, spacing)?;
            }
        }
        // Runs of consecutive answers as lines, every answer as a dot.
        let mut run: Vec<DVec2> = Vec::new();
        let line = colour::series(0);
        for (ix, v) in m.values.iter().enumerate() {
            match v {
                Some(v) => run.push(DVec2::new(m.xs[ix], *v)),
                None => {
                    polyline(&mut chart, &run, line, 2, false, &view)?;
                    run.clear();
                }
            }
        }
        polyline(&mut chart, &run, line, 2, false, &view)?;
        if m.values.len() <= MAX_DOTS {
            chart
                .draw_series(m.values.iter().zip(&m.xs).filter_map(|(v, &x)| {
                    v.map(|v| Circle::new((x, v), 3, line.plotters().filled()))
                }))
                .map_err(draw_err)?;
        }
        if let Some(c) = m.contest.filter(|c| c.x >= x0 && c.x <= x1) {
            crate::figures::polyline(
                &mut chart,
                &[DVec2::new(c.x, lo), DVec2::new(c.x, hi)],
                colour::MARK,
                2,
                true,
                &view,
            )?;
            label(
                &mut chart,
                theme,
                theme.pick("contest", "赛题"),
                DVec2::new(c.x, hi),
                (8, 8),
                (HPos::Left, VPos::Top),
            )?;
        }
        let mut entries = vec![(Swatch::Line(line, 3, false), m.z_label.clone())];
        if any_none {
            entries.push(no_answer_entry(theme));
        }
        if m.contest.is_some() {
            entries.push((
                Swatch::Line(colour::MARK, 3, true),
                theme.pick("contest configuration", "赛题参数").to_string(),
            ));
        }
        legend(&legend_area, theme, &entries)?;
        Ok(Layout {
            panels: vec![panel_map(&chart, "map", view)],
        })
    }
}

impl Figure for MapFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        if self.map.ys.is_empty() {
            (1100, 680)
        } else {
            (1100, 800)
        }
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        self.map.check()?;
        let blocks = self.map.in_blocks(MAX_CELLS_X, MAX_CELLS_Y);
        let figure = MapFigure {
            stem: String::new(),
            map: blocks.as_ref().unwrap_or(self.map),
        };
        if figure.map.ys.is_empty() {
            figure.line_plot(root, theme)
        } else {
            figure.heatmap(root, theme)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_edges_are_midpoints() {
        assert_eq!(cell_edges(&[1.0, 2.0, 4.0]), vec![0.5, 1.5, 3.0, 5.0]);
    }

    fn grid(nx: usize, ny: usize, value: impl Fn(usize, usize) -> Option<f64>) -> MapData {
        MapData {
            title: String::new(),
            x_label: String::new(),
            y_label: (ny > 0).then(String::new),
            z_label: String::new(),
            xs: (0..nx).map(|i| i as f64).collect(),
            ys: (0..ny).map(|i| i as f64).collect(),
            values: (0..nx * ny.max(1)).map(|k| value(k % nx, k / nx)).collect(),
            contest: None,
        }
    }

    #[test]
    fn a_map_finer_than_its_pixels_is_drawn_in_blocks_of_means() {
        assert!(grid(900, 0, |_, _| Some(1.0)).in_blocks(900, 650).is_none());
        // 1,000 points over one key: blocks of two, at the mean key, with the mean answer.
        let line = grid(1000, 0, |i, _| (i < 990).then_some(i as f64));
        let b = line.in_blocks(900, 650).unwrap();
        assert_eq!(b.xs.len(), 500);
        assert_eq!((b.xs[0], b.values[0]), (0.5, Some(0.5)));
        assert_eq!(b.values[494], Some(988.5));
        assert_eq!(
            b.values[495], None,
            "a block with no answered point has no answer"
        );
        // 2,000 × 700: blocks of 3 × 2 (the last column of blocks holds two points).
        let heat = grid(2000, 700, |i, j| {
            (j >= 2 || i % 2 == 0).then_some((i + j) as f64)
        });
        let b = heat.in_blocks(900, 650).unwrap();
        assert_eq!((b.xs.len(), b.ys.len()), (667, 350));
        assert_eq!(b.values.len(), 667 * 350);
        // Block (0, 0): points (0..3, 0..2) with (1, 0) and (1, 1) unanswered.
        assert_eq!(b.values[0], Some((0.0 + 2.0 + 1.0 + 3.0) / 4.0));
        assert_eq!(b.xs[666], 1998.5);
    }

    #[test]
    fn an_answer_constant_up_to_rounding_gets_distinct_tick_labels() {
        // A map whose answer is one number to 1e-12, as a min-pitch map over a key that
        // does not matter is.
        let m = grid(5, 0, |i, _| Some(13.621244907 + i as f64 * 3e-13));
        let (lo, hi) = m.value_range();
        assert!(lo < 13.621244907 && hi > 13.621244908, "{lo} {hi}");
        let (lo, hi) = padded_range([lo, hi].into_iter(), 0.08, 1e-9);
        let places = decimals(hi - lo) + 1;
        let labels: Vec<String> = nice_ticks(lo, hi, 6)
            .iter()
            .map(|&v| tick(v, places))
            .collect();
        assert!(labels.len() >= 2, "{labels:?}");
        assert!(labels.windows(2).all(|w| w[0] != w[1]), "{labels:?}");
        // A real spread is kept as it is.
        let spread = grid(3, 0, |i, _| Some(1.0 + i as f64 * 1e-6));
        assert_eq!(spread.value_range(), (1.0, 1.0 + 2e-6));
    }

    #[test]
    fn nice_ticks_are_round() {
        assert_eq!(nice_ticks(0.03, 0.97, 4), vec![0.25, 0.5, 0.75]);
    }

    #[test]
    fn contours_cross_between_points() {
        let m = MapData {
            title: String::new(),
            x_label: String::new(),
            y_label: Some(String::new()),
            z_label: String::new(),
            xs: vec![0.0, 1.0],
            ys: vec![0.0, 1.0],
            values: vec![Some(0.0), Some(1.0), Some(0.0), Some(1.0)],
            contest: None,
        };
        let s = contour_segments(&m, 0.5);
        assert_eq!(s.len(), 1);
        assert!((s[0][0].x - 0.5).abs() < 1e-12 && (s[0][1].x - 0.5).abs() < 1e-12);
    }
}
