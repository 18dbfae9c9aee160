//! The animated performance: the dragon sampled once at every frame time, then written as an
//! animated GIF ([`write_gif`]) and as one self-contained HTML page ([`write_html`]).
//!
//! Benches are coloured by speed: a bench's speed is the mean of its two handles' speeds
//! (they differ by well under a percent on a bench), on the [`SpeedScale`] about the head
//! speed. Benches in contact are drawn red.

mod animated_gif;
mod caption;
mod frame;
mod frame_diff;
mod html;
mod speed_scale;
mod view;

use dragon_core::{Dragon, Flatness, Formation, Motion, PlaceError, StateTable};
use glam::DVec2;

use crate::error::{PlotError, Result};
use crate::geometry::Bounds;
use crate::lang::Lang;

pub use self::animated_gif::{GifFrames, GifOptions, gif_bytes, gif_pixel, write_gif};
pub use self::html::{DRAW_JS, HtmlOptions, html_page, write_html};
pub use self::speed_scale::{KNEE_REL, SpeedScale, Tick, percent};
pub use self::view::View;

/// A progress callback: `(frames done, frames in all)`. Called from worker threads.
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// A progress callback that does nothing.
pub fn no_progress(_done: usize, _total: usize) {}

/// The frames of an animation: a performance sampled at every frame time.
#[derive(Clone, Debug)]
pub struct Animation {
    /// The dragon.
    pub dragon: Dragon,
    /// Every handle at every frame time; speeds in m/s.
    pub table: StateTable,
    /// Per frame, the pairs of benches (0-based) whose outlines overlap or touch.
    pub contacts: Vec<Vec<(usize, usize)>>,
    /// The route the handles ride over the whole performance, as a polyline.
    pub path: Vec<DVec2>,
    /// The turnaround circle's radius, drawn dashed around the centre, if any.
    pub circle_radius_m: Option<f64>,
    /// Title in English and in Chinese.
    pub title: (String, String),
}

impl Animation {
    /// Sample `motion` at `times_s`. `contacts` says, for a formation, which pairs of benches
    /// are in contact (the core's collision engine).
    pub fn sample(
        motion: &Motion,
        times_s: &[f64],
        mut contacts: impl FnMut(&Formation) -> Vec<(usize, usize)>,
    ) -> Result<Self, PlaceError> {
        let table = StateTable::compute(motion, times_s)?;
        let mut formation = Formation::new(&motion.dragon);
        let mut pairs = Vec::with_capacity(times_s.len());
        let (mut rear, mut front) = (f64::INFINITY, f64::NEG_INFINITY);
        for &t in times_s {
            motion.place(&mut formation, t)?;
            pairs.push(contacts(&formation));
            let tail = formation.handles()[motion.dragon.benches()].at;
            rear = rear.min(motion.route.sigma_m(tail));
            front = front.max(formation.head_sigma_m());
        }
        let path = motion
            .route
            .polyline(rear - 5.0, front + 5.0, &Flatness::DEFAULT);
        Ok(Self {
            dragon: motion.dragon,
            table,
            contacts: pairs,
            path,
            circle_radius_m: None,
            title: (
                "Bench dragon performance".to_string(),
                "板凳龙舞龙表演".to_string(),
            ),
        })
    }

    /// Number of frames.
    pub fn frames(&self) -> usize {
        self.table.times_s.len()
    }

    /// The title in `lang`.
    pub fn title(&self, lang: Lang) -> &str {
        lang.pick(&self.title.0, &self.title.1)
    }

    /// Check that the parts agree with one another.
    pub fn validate(&self) -> Result<()> {
        let n = self.frames();
        if n == 0 {
            return Err(PlotError::BadInput("the animation has no frames".into()));
        }
        if self.table.handles != self.dragon.handles() {
            return Err(PlotError::BadInput(format!(
                "the table has {} handles, the dragon {}",
                self.table.handles,
                self.dragon.handles()
            )));
        }
        if self.contacts.len() != n {
            return Err(PlotError::BadInput(format!(
                "{} frames but contacts for {}",
                n,
                self.contacts.len()
            )));
        }
        let benches = self.dragon.benches();
        if let Some(&(a, b)) = self
            .contacts
            .iter()
            .flatten()
            .find(|&&(a, b)| a >= benches || b >= benches)
        {
            return Err(PlotError::BadInput(format!(
                "contact ({a}, {b}) names a bench beyond the {benches} of the dragon"
            )));
        }
        if self.table.positions.iter().any(|p| !p.is_finite())
            || self.table.speeds_m_s.iter().any(|v| !v.is_finite())
        {
            return Err(PlotError::BadInput(
                "a position or speed is not finite".into(),
            ));
        }
        Ok(())
    }

    /// Position of `handle` at `frame`.
    #[inline]
    pub fn position(&self, frame: usize, handle: usize) -> DVec2 {
        self.table.position(frame, handle)
    }

    /// Speed of bench `bench` at `frame`: the mean of its two handles' speeds.
    #[inline]
    pub fn bench_speed_m_s(&self, frame: usize, bench: usize) -> f64 {
        0.5 * (self.table.speed_m_s(frame, bench) + self.table.speed_m_s(frame, bench + 1))
    }

    /// The outline of `bench` at `frame`.
    #[inline]
    pub fn outline(&self, frame: usize, bench: usize) -> dragon_core::Rect {
        self.dragon.outline(
            bench,
            self.position(frame, bench),
            self.position(frame, bench + 1),
        )
    }

    /// Smallest and largest bench speed over the whole performance; the colour scale.
    pub fn speed_range_m_s(&self) -> (f64, f64) {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for f in 0..self.frames() {
            for b in 0..self.dragon.benches() {
                let v = self.bench_speed_m_s(f, b);
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        // A flat scale (all benches equally fast) still needs a span to map colours.
        if hi - lo < 1e-3 {
            (lo - 5e-4, hi + 5e-4)
        } else {
            (lo, hi)
        }
    }

    /// The head's speed in m/s: the median over the frames of the front handle's speed (it
    /// is constant in every performance the core produces).
    pub fn head_speed_m_s(&self) -> f64 {
        let h = self.dragon.handles();
        let mut v: Vec<f64> = (0..self.frames())
            .map(|f| self.table.speeds_m_s[f * h])
            .collect();
        if v.is_empty() {
            return f64::NAN;
        }
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    }

    /// The colour scale of the bench speeds over the whole performance, about the head speed.
    /// A performance whose head stands still falls back to a scale about the mean speed.
    pub fn speed_scale(&self) -> SpeedScale {
        let speeds = (0..self.frames())
            .flat_map(|f| (0..self.dragon.benches()).map(move |b| self.bench_speed_m_s(f, b)));
        let head = self.head_speed_m_s();
        SpeedScale::new(head, speeds).unwrap_or_else(|| {
            let (lo, hi) = self.speed_range_m_s();
            SpeedScale {
                head_speed_m_s: 0.5 * (lo + hi),
                slowest_m_s: lo,
                fastest_m_s: hi,
                knee_rel: KNEE_REL,
            }
        })
    }

    /// What every frame must show: all benches at all frames, and the circle.
    pub fn bounds(&self) -> Bounds {
        let mut b = Bounds::of_points(self.table.positions.iter().copied());
        if let Some(r) = self.circle_radius_m {
            b.include(DVec2::splat(r));
            b.include(DVec2::splat(-r));
        }
        let reach = self.dragon.head_length_m().max(self.dragon.body_length_m());
        b.padded(0.5 * reach)
    }

    /// Where benches `a` and `b` touch at `frame`.
    pub fn contact_point(&self, frame: usize, a: usize, b: usize) -> DVec2 {
        crate::geometry::contact_point(&self.outline(frame, a), &self.outline(frame, b))
    }
}
