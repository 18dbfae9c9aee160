//! Figure: the termination moment. The whole dragon with the two touching benches
//! highlighted, beside a zoom on the contact.

use dragon_core::{Dragon, Flatness, Formation, Route};
use glam::DVec2;
use plotters::prelude::*;

use super::{Margins, Swatch, axes, bench, dot, frame, legend, plan_chart, polygon, polyline};
use crate::colour::{self, Rgb};
use crate::error::{PlotError, Result, draw_err};
use crate::geometry::{Bounds, contact_point};
use crate::render::{Area, Figure, Layout, Theme};

/// Name of the whole-dragon panel in the figure's [`Layout`].
pub const MAIN_PANEL: &str = "dragon";
/// Name of the zoom panel in the figure's [`Layout`].
pub const ZOOM_PANEL: &str = "zoom";

/// The formation at a contact and the pair in contact.
#[derive(Clone, Debug)]
pub struct ContactFigure<'a> {
    /// File stem, e.g. `q2-contact`.
    pub stem: String,
    /// The route, drawn under the benches.
    pub route: &'a Route,
    /// The dragon.
    pub dragon: &'a Dragon,
    /// Every handle at the contact.
    pub formation: &'a Formation,
    /// The two benches in contact (0-based, any order).
    pub benches: (usize, usize),
    /// The moment of contact, in seconds.
    pub time_s: f64,
    /// Half the side of the zoomed square, in metres.
    pub zoom_half_m: f64,
}

impl ContactFigure<'_> {
    /// Where the two outlines touch.
    pub fn contact_point(&self) -> DVec2 {
        let (a, b) = self.benches;
        contact_point(
            &self.formation.outline(self.dragon, a),
            &self.formation.outline(self.dragon, b),
        )
    }

    fn colour_of(&self, b: usize) -> Option<Rgb> {
        if b == self.benches.0 {
            Some(colour::CONTACT_A)
        } else if b == self.benches.1 {
            Some(colour::CONTACT_B)
        } else {
            None
        }
    }

    fn draw_panel(
        &self,
        area: &Area<'_>,
        theme: &Theme,
        view: Bounds,
        name: &str,
        path: &[DVec2],
        zoom: Option<Bounds>,
    ) -> Result<crate::render::PanelMap> {
        let (mut chart, map, shown) = plan_chart(area, view, Margins::PLAN, name)?;
        let dec = if shown.size().x < 8.0 { 1 } else { 0 };
        axes(&mut chart, theme, "x (m)", "y (m)", dec, dec)?;
        polyline(&mut chart, path, colour::PATH, 1, false, &shown)?;
        let edge_w = if zoom.is_some() { 1 } else { 2 };
        for b in (0..self.dragon.benches()).rev() {
            if self.colour_of(b).is_some() {
                continue;
            }
            let fill = if b == 0 {
                colour::HEAD_FILL
            } else {
                colour::CONTEXT_FILL
            };
            let edge = if b == 0 {
                colour::HEAD_EDGE
            } else {
                colour::BODY_EDGE
            };
            let rect = self.formation.outline(self.dragon, b);
            bench(&mut chart, &rect, fill, edge, 1, &shown)?;
        }
        for b in [self.benches.0, self.benches.1] {
            let c = self.colour_of(b).unwrap_or(colour::INK);
            let rect = self.formation.outline(self.dragon, b);
            bench(&mut chart, &rect, c, colour::INK, edge_w, &shown)?;
        }
        let p = self.contact_point();
        if let Some(z) = zoom {
            let corners = [
                z.min,
                DVec2::new(z.max.x, z.min.y),
                z.max,
                DVec2::new(z.min.x, z.max.y),
                z.min,
            ];
            polyline(&mut chart, &corners, colour::INK, 2, false, &shown)?;
        } else {
            // The contact point as a ring, so the touching corner stays visible.
            chart
                .draw_series(std::iter::once(Circle::new(
                    (p.x, p.y),
                    9,
                    colour::MARK.plotters().stroke_width(2),
                )))
                .map_err(draw_err)?;
            dot(&mut chart, p, 3, colour::MARK, &shown)?;
            // The handles, which are the hinges.
            for h in self.formation.handles() {
                if shown.contains(h.position) {
                    polygon(
                        &mut chart,
                        &circle(h.position, 0.0275),
                        colour::INK,
                        None,
                        &shown,
                    )?;
                }
            }
        }
        Ok(map)
    }
}

/// A polygon approximating a circle (a handle hole).
fn circle(c: DVec2, r: f64) -> Vec<DVec2> {
    (0..16)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 16.0;
            c + r * DVec2::new(a.cos(), a.sin())
        })
        .collect()
}

impl Figure for ContactFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        (1400, 820)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let (a, b) = self.benches;
        let n = self.dragon.benches();
        if a >= n || b >= n || a == b {
            return Err(PlotError::BadInput(format!(
                "benches {a} and {b} are not two benches of a dragon of {n}"
            )));
        }
        if !(self.zoom_half_m.is_finite() && self.zoom_half_m > 0.0) {
            return Err(PlotError::BadInput(
                "the zoom must be a positive size".into(),
            ));
        }
        let (na, nb) = (
            theme.lang.bench_name(self.dragon, a),
            theme.lang.bench_name(self.dragon, b),
        );
        let title = match theme.lang {
            crate::Lang::En => format!(
                "First contact at T = {:.6} s: {na} touches {nb}",
                self.time_s
            ),
            crate::Lang::Zh => format!("首次碰撞 T = {:.6} s：{na}与{nb}相碰", self.time_s),
        };
        let (body, legend_area) = frame(root, theme, &title, 50)?;
        let (w, _) = body.dim_in_pixel();
        let (left, right) = body.split_horizontally(w / 2);
        let left = left
            .titled(theme.pick("whole dragon", "整条板凳龙"), theme.caption())
            .map_err(draw_err)?;
        let right = right
            .titled(
                theme.pick("zoom on the contact", "碰撞处放大"),
                theme.caption(),
            )
            .map_err(draw_err)?;
        let whole = Bounds::of_formation(self.formation, self.dragon).padded(0.5);
        let p = self.contact_point();
        let zoom = Bounds::around(p, DVec2::splat(self.zoom_half_m));
        let sigma_tail = self
            .route
            .sigma_m(self.formation.handles()[self.dragon.benches()].at);
        let end = if self.route.sigma_end_m().is_finite() {
            self.route.sigma_end_m()
        } else {
            self.formation.head_sigma_m() + 60.0
        };
        let path = self
            .route
            .polyline(sigma_tail - 20.0, end, &Flatness::DEFAULT);
        let main = self.draw_panel(&left, theme, whole, MAIN_PANEL, &path, Some(zoom))?;
        let zoomed = self.draw_panel(&right, theme, zoom, ZOOM_PANEL, &path, None)?;
        let entries = [
            (Swatch::Fill(colour::CONTACT_A, colour::INK), na),
            (Swatch::Fill(colour::CONTACT_B, colour::INK), nb),
            (
                Swatch::Dot(colour::MARK),
                theme.pick("contact point", "碰撞点").to_string(),
            ),
            (
                Swatch::Fill(colour::CONTEXT_FILL, colour::BODY_EDGE),
                theme.pick("other benches", "其他板凳").to_string(),
            ),
            (
                Swatch::Dot(colour::INK),
                theme
                    .pick("handles (to scale)", "把手（按实际尺寸）")
                    .to_string(),
            ),
        ];
        legend(&legend_area, theme, &entries)?;
        Ok(Layout {
            panels: vec![main, zoomed],
        })
    }
}
