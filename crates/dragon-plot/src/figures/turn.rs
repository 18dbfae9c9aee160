//! Figure: the turnaround geometry. Both spirals, the turnaround circle, the arcs of the
//! S-curve with their centres and tangent points, and the shortest passable turn.
//!
//! Every curve is sampled by [`Route::polyline`] at the panel's own scale, so chords
//! stray from the true curve by at most [`TOLERANCE_PX`] SVG units and turn by at most 3°
//! (or are at most [`MIN_CHORD_PX`] long), and is written with sub-unit vertices: the
//! spirals stay smooth from the tight centre to the wide outer coils.

use dragon_core::{Arc, ArcSegment, Flatness, Route, Segment, Spiral};
use glam::DVec2;
use plotters::style::text_anchor::{HPos, VPos};

use super::{Chart, Margins, Swatch, axes, dot, fine_polyline, frame, label, legend, plan_chart};
use crate::colour::{self, Rgb};
use crate::error::{PlotError, Result};
use crate::geometry::Bounds;
use crate::render::{Area, Figure, Layout, Theme};

/// The coil-in and coil-out spirals inside the circle, which the dragon does not ride: faint
/// versions of their series colours, drawn dashed.
const FAINT_IN: Rgb = Rgb(170, 195, 225);
const FAINT_OUT: Rgb = Rgb(175, 220, 175);

/// Name of the plan panel in the figure's [`Layout`].
pub const PANEL: &str = "turn";

/// Largest distance of a drawn curve from the true one, in SVG units (a PNG pixel at the
/// default scale is half a unit). The curves are written with sub-unit vertices
/// ([`fine_polyline`]), so the bound is what the reader sees.
pub const TOLERANCE_PX: f64 = 0.1;
/// Chords shorter than this many SVG units are not asked for by the turn bound alone: at the
/// spiral centre they would be far below what a reader can see.
pub const MIN_CHORD_PX: f64 = 2.0;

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

    /// The arcs as one polyline within `flatness`.
    fn polyline(&self, flatness: &Flatness) -> Vec<DVec2> {
        let segments = self
            .arcs
            .iter()
            .map(|&arc| Segment::Arc(ArcSegment { arc }))
            .collect();
        Route::from_segments(segments, 0.0)
            .map(|route| route.polyline(0.0, route.sigma_end_m(), flatness))
            .unwrap_or_default()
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

/// The coil-in spiral of pitch `pitch_m` between polar angles `theta0_rad` < `theta1_rad`,
/// or its point reflection (the coil-out spiral) when `mirrored`.
fn spiral_polyline(
    pitch_m: f64,
    theta0_rad: f64,
    theta1_rad: f64,
    mirrored: bool,
    flatness: &Flatness,
) -> Vec<DVec2> {
    let spiral = Spiral::new(pitch_m);
    // On the coil-in route σ = −s(θ): zero at the centre, negative outside.
    let route = Route::coil_in(spiral);
    let points = route.polyline(
        -spiral.arc_length_m(theta1_rad),
        -spiral.arc_length_m(theta0_rad),
        flatness,
    );
    if mirrored {
        points.into_iter().map(|p| -p).collect()
    } else {
        points
    }
}

/// The circle of `radius_m` about the spiral centre.
fn circle_polyline(radius_m: f64, flatness: &Flatness) -> Vec<DVec2> {
    TurnShape {
        arcs: vec![Arc {
            centre: DVec2::ZERO,
            radius_m,
            start_angle_rad: 0.0,
            sweep_rad: std::f64::consts::TAU,
        }],
        circle_radius_m: radius_m,
    }
    .polyline(flatness)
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
        let flatness = Flatness::for_scale(map.scale.x, TOLERANCE_PX, MIN_CHORD_PX);
        let theta_in = r / b;
        let theta_out = (reach * 1.5) / b;
        let (c_in, c_out) = (colour::series(0), colour::series(2));
        // The spirals inside the circle are not ridden: draw them faint and dashed. Each row:
        // the angles, coil-out (mirrored) or not, colour, width, dashed.
        let spirals = [
            (0.0, theta_in, false, FAINT_IN, 1, true),
            (0.0, theta_in, true, FAINT_OUT, 1, true),
            (theta_in, theta_out, false, c_in, 2, false),
            (theta_in, theta_out, true, c_out, 2, false),
        ];
        for (from, to, out, ink, width, dashed) in spirals {
            fine_polyline(
                &mut chart,
                theme,
                &map,
                &spiral_polyline(self.pitch_m, from, to, out, &flatness),
                ink,
                width,
                dashed,
                &shown,
            )?;
        }
        fine_polyline(
            &mut chart,
            theme,
            &map,
            &circle_polyline(r, &flatness),
            colour::INK,
            1,
            true,
            &shown,
        )?;
        let arc_colours = [colour::series(1), colour::series(4), colour::series(5)];
        if let Some(s) = &self.shortest {
            fine_polyline(
                &mut chart,
                theme,
                &map,
                &circle_polyline(s.circle_radius_m, &flatness),
                colour::MARK,
                1,
                true,
                &shown,
            )?;
            fine_polyline(
                &mut chart,
                theme,
                &map,
                &s.polyline(&flatness),
                colour::MARK,
                3,
                true,
                &shown,
            )?;
        }
        for (k, arc) in self.turn.arcs.iter().enumerate() {
            let c = arc_colours[k % arc_colours.len()];
            let pts = TurnShape {
                arcs: vec![*arc],
                circle_radius_m: r,
            }
            .polyline(&flatness);
            fine_polyline(&mut chart, theme, &map, &pts, c, 4, false, &shown)?;
            // Radii to both ends.
            for end in [arc.point(0.0), arc.point(arc.length_m())] {
                fine_polyline(
                    &mut chart,
                    theme,
                    &map,
                    &[arc.centre, end],
                    c,
                    1,
                    true,
                    &shown,
                )?;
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
                Swatch::Line(FAINT_IN, 2, true),
                theme
                    .pick(
                        "coil-in spiral inside the circle, not ridden",
                        "调头空间内未经过的盘入螺线",
                    )
                    .to_string(),
            ),
            (
                Swatch::Line(FAINT_OUT, 2, true),
                theme
                    .pick(
                        "coil-out spiral inside the circle, not ridden",
                        "调头空间内未经过的盘出螺线",
                    )
                    .to_string(),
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
