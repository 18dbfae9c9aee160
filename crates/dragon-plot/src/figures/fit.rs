//! Figure: a fit to the hall. The margin to the walls and obstacles of every trial of
//! `dragon fit` against its size, each marked by what it found (fits, collides, its chain
//! jumps, does not keep the clearance), with the zero line and the size chosen.

use glam::DVec2;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::value_chart;
use super::{Margins, Swatch, axes, decimals, dot_value, frame, label, legend, padded_range};
use crate::colour::{self, Rgb};
use crate::error::{Result, draw_err};
use crate::render::{Area, Figure, Layout, Theme};

/// What a trial found, for its mark.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitMark {
    /// Inside the hall with its clearance, no contact, no jump.
    Fits,
    /// Benches touch.
    Collides,
    /// The chain cannot follow.
    Jumps,
    /// It keeps no clearance (or leaves the hall).
    Outside,
}

impl FitMark {
    fn colour(self) -> Rgb {
        match self {
            Self::Fits => colour::series(2),
            Self::Collides => colour::CONTACT_A,
            Self::Jumps => colour::CONTACT_B,
            Self::Outside => colour::PATH,
        }
    }
}

/// The trials of a fit.
#[derive(Clone, Debug, PartialEq)]
pub struct FitTrials {
    /// The figure's name.
    pub figure: String,
    /// What the size is ("loop radius (m)", "scale (–)").
    pub size_label: String,
    /// Each trial: size, margin, what it found.
    pub trials: Vec<(f64, f64, FitMark)>,
    /// The size chosen and its margin, if any fits.
    pub chosen: Option<(f64, f64)>,
}

/// The fit figure.
#[derive(Clone, Debug)]
pub struct FitFigure<'a> {
    /// File stem, `fit`.
    pub stem: String,
    /// The trials.
    pub data: &'a FitTrials,
}

impl Figure for FitFigure<'_> {
    fn stem(&self) -> String {
        self.stem.clone()
    }

    fn size(&self) -> (u32, u32) {
        (1200, 680)
    }

    fn draw(&self, root: &Area<'_>, theme: &Theme) -> Result<Layout> {
        let d = self.data;
        if d.trials.is_empty() {
            return Err(crate::PlotError::BadInput(
                "fit: no trial has a margin".into(),
            ));
        }
        let title = match d.chosen {
            Some((s, m)) => format!(
                "{}: margin to the hall against size (chosen {s:.3}, margin {m:.3} m)",
                d.figure
            ),
            None => format!(
                "{}: margin to the hall against size (nothing fits)",
                d.figure
            ),
        };
        let (body, legend_area) = frame(root, theme, &title, 50)?;
        let (x0, x1) = padded_range(d.trials.iter().map(|t| t.0), 0.04, 1e-3);
        let (y0, y1) = padded_range(
            d.trials.iter().map(|t| t.1).chain(std::iter::once(0.0)),
            0.08,
            1e-3,
        );
        let y_dec = decimals(y1 - y0);
        let margins = Margins {
            outer: 16,
            x_labels: 56,
            y_labels: 40 + 11 * (y_dec as u32 + 2),
        };
        let mut chart = value_chart(&body, x0..x1, y0..y1, margins)?;
        axes(
            &mut chart,
            theme,
            &d.size_label,
            theme.pick(
                "margin: least distance to walls and obstacles less the clearance (m)",
                "余量：与墙和障碍物的最小距离减去净空 (m)",
            ),
            decimals(x1 - x0),
            y_dec,
        )?;
        chart
            .draw_series(LineSeries::new(
                [(x0, 0.0), (x1, 0.0)],
                colour::INK.plotters().stroke_width(1),
            ))
            .map_err(draw_err)?;
        for &(s, m, mark) in &d.trials {
            dot_value(&mut chart, DVec2::new(s, m), 4, mark.colour())?;
        }
        if let Some((s, m)) = d.chosen {
            let p = DVec2::new(s, m);
            dot_value(&mut chart, p, 7, colour::MARK)?;
            let right = s < 0.5 * (x0 + x1);
            label(
                &mut chart,
                theme,
                &format!("{} {s:.3}", theme.pick("chosen", "选定")),
                p,
                (if right { 12 } else { -12 }, -6),
                (if right { HPos::Left } else { HPos::Right }, VPos::Bottom),
            )?;
        }
        let entries = [
            (FitMark::Fits, theme.pick("fits", "可容纳")),
            (FitMark::Collides, theme.pick("benches touch", "板凳相碰")),
            (
                FitMark::Jumps,
                theme.pick("chain cannot follow", "龙身无法跟随"),
            ),
            (
                FitMark::Outside,
                theme.pick("too close to a wall or obstacle", "离墙或障碍物太近"),
            ),
        ]
        .map(|(m, text)| (Swatch::Dot(m.colour()), text.to_string()));
        let mut entries = entries.to_vec();
        if d.chosen.is_some() {
            entries.push((
                Swatch::Dot(colour::MARK),
                theme.pick("chosen", "选定").into(),
            ));
        }
        legend(&legend_area, theme, &entries)?;
        Ok(Layout::default())
    }
}
