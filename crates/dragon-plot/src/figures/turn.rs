//! Figure: the turnaround geometry. Both spirals, the turnaround circle, the arcs of the
//! S-curve with their centres and tangent points, and the shortest passable turn.

use dragon_core::Arc;
use glam::DVec2;
use plotters::style::text_anchor::{HPos, VPos};

use super::{Chart, Margins, Swatch, axes, dot, frame, label, legend, plan_chart, polyline};
use crate::colour::{self, Rgb};
use crate::error::{PlotError, Result};
use crate::geometry::Bounds;
use crate::render::{Area, Figure, Layout, Theme};

/// Name of the plan panel in the figure's [`Layout`].
pub const PANEL: &str = "turn";

/// A turn: its arcs, in route order, and the circle its tangent points lie on.
#[derive(Clone, Debug, PartialEq)]
pub struct TurnShape {
    /// The arcs, in route order.
    pub arcs: Vec<Arc>,
    /// Radius of the circle through the entry and exit points.
    pub circle_radius_m: f64,
}

impl TurnShape {
    /// Total length of the arcs.
    pub fn length_m(&self) -> f64 {
        self.arcs.iter().map(Arc::length_m).sum()
    }

    fn points(&self) -> Vec<DVec2> {
        let mut v = Vec::new();
        for a in &self.arcs {
            let n = ((a.sweep_rad.abs() / 0.02).ceil() as usize).max(8);
            v.extend((0..=n).map(|k| a.point(a.length_m() * k as f64 / n as f64)));
        }
        v
    }
}

/// The turnaround figure.
#[derive(Clone, Debug)]
pub struct TurnFigure {
    /// File stem, e.g. `q4-turn`.
    pub stem: String,
    /// Pitch of the coil-in spiral (the coil-out spiral is its point reflection).
    pub pitch_m: f64,
    /// The turn of question 4.
    pub turn: TurnShape,
    /// The shortest passable turn (no contact, no jump of the chain), if known.
    pub shortest: Option<TurnShape>,
}

fn spiral_points(b: f64, theta0: f64, theta1: f64, sign: f64) -> Vec<DVec2> {
    let n = (((theta1 - theta0) / 0.02).ceil() as usize).max(2);
    (0..=n)
        .map(|k| {
            let t = theta0 + (theta1 - theta0) * k as f64 / n as f64;
            sign * b * t * DVec2::new(t.cos(), t.sin())
        })
        .collect()
}

fn circle_points(r: f64) -> Vec<DVec2> {
    (0..=360)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 360.0;
            r * DVec2::new(a.cos(), a.sin())
        })
        .collect()
}

/// A label beside `p`, pushed away from `away` so it does not sit on the drawing.
fn label_away(
    chart: &mut Chart<'_, '_>,
    theme: &Theme,
    text: &str,
    p: DVec2,
    away: DVec2,
) -> Result<()> {
    let d = (p - away).try_normalize().unwrap_or(DVec2::X);
    let offset = ((14.0 * d.x) as i32, (-14.0 * d.y) as i32);
    let h = if d.x >= 0.0 { HPos::Left } else { HPos::Right };
    let v = if d.y >= 0.0 { VPos::Bottom } else { VPos::Top };
    label(chart, theme, text, p, offset, (h, v))
}

impl Figure for TurnFigure {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        (1000, 1060)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let r = self.turn.circle_radius_m;
        if self.turn.arcs.is_empty() || !(r > 0.0 && self.pitch_m > 0.0) {
            return Err(PlotError::BadInput(
                "a turn needs arcs, a circle and a pitch".into(),
            ));
        }
        let title = match theme.lang {
            crate::Lang::En => format!(
                "Turnaround: S-curve of length {:.6} m",
                self.turn.length_m()
            ),
            crate::Lang::Zh => format!("调头路径：S 形曲线长 {:.6} m", self.turn.length_m()),
        };
        let (body, legend_area) = frame(root, theme, &title, 96)?;
        let b = self.pitch_m / std::f64::consts::TAU;
        let reach = r + 2.2 * self.pitch_m;
        let view = Bounds::around(DVec2::ZERO, DVec2::splat(reach));
        let (mut chart, map, shown) = plan_chart(&body, view, Margins::PLAN, PANEL)?;
        axes(&mut chart, theme, "x (m)", "y (m)", 0, 0)?;
        let theta_in = r / b;
        let theta_out = (reach * 1.5) / b;
        let (c_in, c_out) = (colour::series(0), colour::series(2));
        // The spirals inside the circle are not ridden: draw them faint and dashed.
        polyline(
            &mut chart,
            &spiral_points(b, 0.0, theta_in, 1.0),
            Rgb(170, 195, 225),
            1,
            true,
            &shown,
        )?;
        polyline(
            &mut chart,
            &spiral_points(b, 0.0, theta_in, -1.0),
            Rgb(175, 220, 175),
            1,
            true,
            &shown,
        )?;
        polyline(
            &mut chart,
            &spiral_points(b, theta_in, theta_out, 1.0),
            c_in,
            2,
            false,
            &shown,
        )?;
        polyline(
            &mut chart,
            &spiral_points(b, theta_in, theta_out, -1.0),
            c_out,
            2,
            false,
            &shown,
        )?;
        polyline(&mut chart, &circle_points(r), colour::INK, 1, true, &shown)?;
        let arc_colours = [colour::series(1), colour::series(4), colour::series(5)];
        if let Some(s) = &self.shortest {
            polyline(
                &mut chart,
                &circle_points(s.circle_radius_m),
                colour::MARK,
                1,
                true,
                &shown,
            )?;
            polyline(&mut chart, &s.points(), colour::MARK, 3, true, &shown)?;
        }
        for (k, arc) in self.turn.arcs.iter().enumerate() {
            let c = arc_colours[k % arc_colours.len()];
            let pts = TurnShape {
                arcs: vec![*arc],
                circle_radius_m: r,
            }
            .points();
            polyline(&mut chart, &pts, c, 4, false, &shown)?;
            // Radii to both ends.
            for end in [arc.point(0.0), arc.point(arc.length_m())] {
                polyline(&mut chart, &[arc.centre, end], c, 1, true, &shown)?;
            }
        }
        // Points and their labels.
        let arcs = &self.turn.arcs;
        let first = arcs[0];
        let last = arcs[arcs.len() - 1];
        let entry = first.point(0.0);
        let exit = last.point(last.length_m());
        for (k, arc) in arcs.iter().enumerate() {
            dot(&mut chart, arc.centre, 5, colour::INK, &shown)?;
            let name = format!("C{}  (r = {:.3} m)", k + 1, arc.radius_m);
            // Away from the middle of its own arc, where the arc leaves room.
            let middle = arc.point(0.5 * arc.length_m());
            label_away(&mut chart, theme, &name, arc.centre, middle)?;
            if k + 1 < arcs.len() {
                let j = arc.point(arc.length_m());
                dot(&mut chart, j, 5, colour::BACKGROUND, &shown)?;
            }
        }
        dot(&mut chart, entry, 6, c_in, &shown)?;
        dot(&mut chart, exit, 6, c_out, &shown)?;
        label_away(
            &mut chart,
            theme,
            theme.pick("A (entry)", "A（进入）"),
            entry,
            DVec2::ZERO,
        )?;
        label_away(
            &mut chart,
            theme,
            theme.pick("B (exit)", "B（离开）"),
            exit,
            DVec2::ZERO,
        )?;
        let mut entries = vec![
            (
                Swatch::Line(c_in, 3, false),
                theme.pick("coil-in spiral", "盘入螺线").to_string(),
            ),
            (
                Swatch::Line(c_out, 3, false),
                theme.pick("coil-out spiral", "盘出螺线").to_string(),
            ),
            (
                Swatch::Line(colour::INK, 2, true),
                match theme.lang {
                    crate::Lang::En => format!("turnaround circle r = {r} m"),
                    crate::Lang::Zh => format!("调头空间 r = {r} m"),
                },
            ),
        ];
        for k in 0..arcs.len() {
            entries.push((
                Swatch::Line(arc_colours[k % arc_colours.len()], 4, false),
                match theme.lang {
                    crate::Lang::En => format!("arc {}", k + 1),
                    crate::Lang::Zh => format!("第{}段圆弧", k + 1),
                },
            ));
        }
        if arcs.len() > 1 {
            entries.push((
                Swatch::Dot(colour::BACKGROUND),
                theme
                    .pick("where the arcs meet", "两圆弧的切点")
                    .to_string(),
            ));
        }
        if let Some(s) = &self.shortest {
            entries.push((
                Swatch::Line(colour::MARK, 3, true),
                match theme.lang {
                    crate::Lang::En => format!(
                        "shortest passable turn: {:.6} m, circle r = {:.4} m",
                        s.length_m(),
                        s.circle_radius_m
                    ),
                    crate::Lang::Zh => format!(
                        "最短可通过调头：{:.6} m，圆 r = {:.4} m",
                        s.length_m(),
                        s.circle_radius_m
                    ),
                },
            ));
        }
        legend(&legend_area, theme, &entries)?;
        Ok(Layout { panels: vec![map] })
    }
}
