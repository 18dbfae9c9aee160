//! Figure: the formation on its route at several moments, as small multiples on one scale.
//! Every bench is its true rectangle; the head is red with its front handle marked.

use dragon_core::{Dragon, Flatness, Formation, Motion, PlaceError, Route};
use glam::DVec2;

use super::{Margins, Swatch, axes, bench, dot, frame, legend, plan_chart, polyline};
use crate::colour;
use crate::error::{PlotError, Result, draw_err};
use crate::geometry::Bounds;
use crate::render::{Area, Figure, Layout, Theme};

/// A formation at one moment.
#[derive(Clone, Debug)]
pub struct Snapshot {
    /// The moment, in seconds.
    pub time_s: f64,
    /// Every handle at that moment.
    pub formation: Formation,
}

/// Place `motion` at each of `times_s`.
pub fn snapshots(motion: &Motion, times_s: &[f64]) -> Result<Vec<Snapshot>, PlaceError> {
    times_s
        .iter()
        .map(|&t| {
            Ok(Snapshot {
                time_s: t,
                formation: motion.formation_at(t)?,
            })
        })
        .collect()
}

/// The name of the panel showing time `time_s` in the figure's [`Layout`].
pub fn panel_name(time_s: f64) -> String {
    format!("t = {} s", fmt_time(time_s))
}

fn fmt_time(t: f64) -> String {
    if (t - t.round()).abs() < 1e-9 {
        format!("{}", t.round())
    } else {
        format!("{t:.2}")
    }
}

/// Small multiples of the formation on its route.
#[derive(Clone, Debug)]
pub struct FormationFigure<'a> {
    /// File stem, e.g. `q1-formation`.
    pub stem: String,
    /// The route the handles ride, drawn under the benches.
    pub route: &'a Route,
    /// The dragon.
    pub dragon: &'a Dragon,
    /// The moments to show, one panel each.
    pub snapshots: &'a [Snapshot],
    /// Panels per row.
    pub columns: usize,
}

impl FormationFigure<'_> {
    fn rows(&self) -> usize {
        self.snapshots.len().div_ceil(self.columns.max(1))
    }

    /// One view for every panel: all benches at every moment, padded.
    fn view(&self) -> Bounds {
        let b = self
            .snapshots
            .iter()
            .map(|s| Bounds::of_formation(&s.formation, self.dragon))
            .fold(Bounds::EMPTY, |a, b| a.union(&b));
        b.padded(0.5)
    }

    /// The stretch of route to draw: from a little behind the rearmost tail to the route's
    /// end if it is finite (the spiral centre), else a little beyond the foremost head.
    fn route_points(&self) -> Vec<DVec2> {
        let sigma = |f: &Formation, h: usize| self.route.sigma_m(f.handles()[h].at);
        let tail = self
            .snapshots
            .iter()
            .map(|s| sigma(&s.formation, self.dragon.benches()))
            .fold(f64::INFINITY, f64::min);
        let head = self
            .snapshots
            .iter()
            .map(|s| s.formation.head_sigma_m())
            .fold(f64::NEG_INFINITY, f64::max);
        let end = if self.route.sigma_end_m().is_finite() {
            self.route.sigma_end_m()
        } else {
            head + 60.0
        };
        self.route.polyline(tail - 20.0, end, &Flatness::DEFAULT)
    }
}

impl Figure for FormationFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        let cols = self.columns.clamp(1, self.snapshots.len().max(1)) as u32;
        (cols * 500 + 20, self.rows() as u32 * 510 + 110)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        if self.snapshots.is_empty() {
            return Err(PlotError::BadInput("no formation to draw".into()));
        }
        let title = theme.pick(
            "Formation on the route: every bench to scale",
            "各时刻板凳龙在螺线上的位置（板凳按实际尺寸绘制）",
        );
        let (body, legend_area) = frame(root, theme, title, 44)?;
        let cols = self.columns.clamp(1, self.snapshots.len());
        let cells = body.split_evenly((self.rows(), cols));
        let view = self.view();
        let path = self.route_points();
        let mut layout = Layout::default();
        for (snap, cell) in self.snapshots.iter().zip(&cells) {
            let name = panel_name(snap.time_s);
            let caption = match theme.lang {
                crate::Lang::En => name.clone(),
                crate::Lang::Zh => format!("t = {} 秒", fmt_time(snap.time_s)),
            };
            let cell = cell.titled(&caption, theme.caption()).map_err(draw_err)?;
            let (mut chart, map, shown) = plan_chart(&cell, view, Margins::PLAN, &name)?;
            axes(&mut chart, theme, "x (m)", "y (m)", 0, 0)?;
            polyline(&mut chart, &path, colour::PATH, 1, false, &shown)?;
            for b in (1..self.dragon.benches()).rev() {
                let rect = snap.formation.outline(self.dragon, b);
                bench(
                    &mut chart,
                    &rect,
                    colour::BODY_FILL,
                    colour::BODY_EDGE,
                    1,
                    &shown,
                )?;
            }
            let head = snap.formation.outline(self.dragon, 0);
            bench(
                &mut chart,
                &head,
                colour::HEAD_FILL,
                colour::HEAD_EDGE,
                1,
                &shown,
            )?;
            dot(
                &mut chart,
                snap.formation.handles()[0].position,
                4,
                colour::HEAD_FILL,
                &shown,
            )?;
            layout.panels.push(map);
        }
        let entries = [
            (
                Swatch::Fill(colour::HEAD_FILL, colour::HEAD_EDGE),
                theme.pick("head (bench 1)", "龙头").to_string(),
            ),
            (
                Swatch::Dot(colour::HEAD_FILL),
                theme.pick("head front handle", "龙头前把手").to_string(),
            ),
            (
                Swatch::Fill(colour::BODY_FILL, colour::BODY_EDGE),
                theme
                    .pick("body and tail benches", "龙身与龙尾")
                    .to_string(),
            ),
            (
                Swatch::Line(colour::PATH, 2, false),
                theme
                    .pick("route of the handles", "把手所在的螺线")
                    .to_string(),
            ),
        ];
        legend(&legend_area, theme, &entries)?;
        Ok(layout)
    }
}
