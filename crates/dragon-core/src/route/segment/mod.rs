//! The kinds of segment a route is made of, and what each must give the chain solver.
//!
//! Each capability is one small trait, in the manner of a parametric-curve library:
//! [`SegmentCurve`] (position and tangent in the segment's natural parameter, arc length and
//! its inverse), [`SegmentCurvature`] and [`SegmentChord`] (the first point behind a given
//! point at a given chord, within the segment). [`Segment`] forwards each of them to its kind
//! in one `match`, so a new kind is one file and one arm per trait.
//!
//! The natural parameter is what makes each kind cheap: the polar angle θ on a spiral (no
//! inverse of the spiral's arc length is needed to place a follower), the arc length on arcs
//! and lines. It need not grow in the direction of travel (θ falls on a coil-in spiral); the
//! route's arc length σ always does.

use glam::DVec2;

mod arc;
mod line;
mod spiral;

pub use arc::ArcSegment;
pub use line::LineSegment;
pub use spiral::{Placement, SpiralSegment};

/// A place found on a segment, with its position and unit tangent (direction of travel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framed {
    /// The segment's natural parameter.
    pub param: f64,
    /// Position.
    pub position: DVec2,
    /// Unit tangent in the direction of travel.
    pub tangent: DVec2,
    /// (sin θ, cos θ) of the parameter on a spiral, so the next chord query on the same
    /// spiral needs no sine of a large angle; `None` elsewhere.
    pub sin_cos: Option<(f64, f64)>,
}

/// How far back a chord query may search within a segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reach {
    /// Down to the segment's start.
    ToStart,
    /// Beyond the start as well: the route's lead-in, the first segment continued backwards.
    LeadIn,
}

/// Where the anchor of a chord query lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Anchor {
    /// On this segment, at the query's starting parameter (with its sine and cosine on a
    /// spiral, when known).
    OnSegment(Option<(f64, f64)>),
    /// Elsewhere: on a later segment, closer than the chord to the query's starting point.
    Elsewhere,
}

/// Position and direction along a segment, in its natural parameter.
pub trait SegmentCurve {
    /// Natural parameter at the segment's start.
    fn start_param(&self) -> f64;
    /// Natural parameter at the segment's end.
    fn end_param(&self) -> f64;
    /// Position and unit tangent (direction of travel) at `param`.
    fn frame(&self, param: f64) -> Framed;
    /// Arc length travelled from `from` to `to` (negative if `to` lies behind `from`).
    fn arclen_between_m(&self, from: f64, to: f64) -> f64;
    /// The parameter `s_m` of arc length after `from` (before it if negative), or `None`
    /// where the segment's continuation does not reach (past a spiral's centre).
    fn param_after(&self, from: f64, s_m: f64) -> Option<f64>;

    /// Length from start to end.
    fn length_m(&self) -> f64 {
        self.arclen_between_m(self.start_param(), self.end_param())
    }
    /// Position at `param`.
    fn point(&self, param: f64) -> DVec2 {
        self.frame(param).position
    }
    /// Unit tangent in the direction of travel at `param`.
    fn tangent(&self, param: f64) -> DVec2 {
        self.frame(param).tangent
    }
    /// Position at arc length `s_m` from the start.
    fn point_at_arclen(&self, s_m: f64) -> Option<DVec2> {
        self.param_after(self.start_param(), s_m)
            .map(|u| self.point(u))
    }
}

/// Signed curvature along a segment.
pub trait SegmentCurvature {
    /// Curvature in 1/m at `param`, positive where the route turns left.
    fn curvature_per_m(&self, param: f64) -> f64;
}

/// The chain solver's query on one segment.
pub trait SegmentChord {
    /// The first place behind `from` (against the travel) whose point lies at distance
    /// `chord_m` from `anchor`, searching back to the start (or beyond with
    /// [`Reach::LeadIn`]), or `None` if the segment has none.
    ///
    /// `anchor` must be closer than `chord_m` to the point at `from`. `hint` is a guess of the
    /// parameter step (the previous bench's), which a spiral uses to start Newton close to
    /// the root; a root from a guess is always verified to be the first.
    fn chord_behind(
        &self,
        anchor_m: DVec2,
        anchor: Anchor,
        chord_m: f64,
        from: f64,
        hint: Option<f64>,
        reach: Reach,
    ) -> Option<Framed>;
}

/// One segment of a route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Segment {
    /// A piece of an Archimedean spiral.
    Spiral(SpiralSegment),
    /// A circular arc.
    Arc(ArcSegment),
    /// A straight line.
    Line(LineSegment),
}

impl Segment {
    /// The name of the kind, as in the route description.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Self::Spiral(s) if s.inward => "spiral_in",
            Self::Spiral(_) => "spiral_out",
            Self::Arc(_) => "arc",
            Self::Line(_) => "line",
        }
    }

    /// Whether this is a spiral (whose chord queries profit from a step hint).
    pub fn is_spiral(&self) -> bool {
        matches!(self, Self::Spiral(_))
    }

    /// The circle of constant curvature the segment runs along, if it has one: where the
    /// rear handle of a bench whose front is across the circle can be pulled over to the far
    /// side (a chain jump). A spiral's curvature changes along it, so it has none.
    pub fn circle(&self) -> Option<&crate::Arc> {
        match self {
            Self::Arc(a) => Some(&a.arc),
            Self::Spiral(_) | Self::Line(_) => None,
        }
    }

    /// The centre of an arc or spiral, for people setting it out on the ground.
    pub fn centre(&self) -> Option<DVec2> {
        match self {
            Self::Spiral(s) => Some(s.centre()),
            Self::Arc(a) => Some(a.arc.centre),
            Self::Line(_) => None,
        }
    }
}

impl SegmentCurve for Segment {
    #[inline]
    fn start_param(&self) -> f64 {
        match self {
            Self::Spiral(s) => s.start_param(),
            Self::Arc(a) => a.start_param(),
            Self::Line(l) => l.start_param(),
        }
    }
    #[inline]
    fn end_param(&self) -> f64 {
        match self {
            Self::Spiral(s) => s.end_param(),
            Self::Arc(a) => a.end_param(),
            Self::Line(l) => l.end_param(),
        }
    }
    #[inline]
    fn frame(&self, param: f64) -> Framed {
        match self {
            Self::Spiral(s) => s.frame(param),
            Self::Arc(a) => a.frame(param),
            Self::Line(l) => l.frame(param),
        }
    }
    #[inline]
    fn arclen_between_m(&self, from: f64, to: f64) -> f64 {
        match self {
            Self::Spiral(s) => s.arclen_between_m(from, to),
            Self::Arc(a) => a.arclen_between_m(from, to),
            Self::Line(l) => l.arclen_between_m(from, to),
        }
    }
    #[inline]
    fn param_after(&self, from: f64, s_m: f64) -> Option<f64> {
        match self {
            Self::Spiral(s) => s.param_after(from, s_m),
            Self::Arc(a) => a.param_after(from, s_m),
            Self::Line(l) => l.param_after(from, s_m),
        }
    }
}

impl SegmentCurvature for Segment {
    fn curvature_per_m(&self, param: f64) -> f64 {
        match self {
            Self::Spiral(s) => s.curvature_per_m(param),
            Self::Arc(a) => a.curvature_per_m(param),
            Self::Line(l) => l.curvature_per_m(param),
        }
    }
}

impl SegmentChord for Segment {
    #[inline]
    fn chord_behind(
        &self,
        anchor_m: DVec2,
        anchor: Anchor,
        chord_m: f64,
        from: f64,
        hint: Option<f64>,
        reach: Reach,
    ) -> Option<Framed> {
        match self {
            Self::Spiral(s) => s.chord_behind(anchor_m, anchor, chord_m, from, hint, reach),
            Self::Arc(a) => a.chord_behind(anchor_m, anchor, chord_m, from, hint, reach),
            Self::Line(l) => l.chord_behind(anchor_m, anchor, chord_m, from, hint, reach),
        }
    }
}

#[cfg(test)]
pub(crate) mod checks {
    //! Checks every kind must pass: the chord residual, and that the root is the first point
    //! behind (a dense walk back from the query finds no earlier crossing of the chord).

    use super::*;

    /// Check the query from `from` with chord `chord_m` against a dense backward walk.
    pub fn check_first_behind(seg: &Segment, from: f64, chord_m: f64, reach: Reach) {
        let anchor = seg.point(from);
        let found = seg.chord_behind(anchor, Anchor::OnSegment(None), chord_m, from, None, reach);
        // Dense walk back in arc length.
        let step = chord_m * 1e-3;
        let limit = match reach {
            Reach::ToStart => seg.arclen_between_m(seg.start_param(), from),
            Reach::LeadIn => 4.0 * chord_m + seg.arclen_between_m(seg.start_param(), from).abs(),
        };
        let mut s = 0.0;
        let mut walk_root = None;
        while s <= limit {
            let Some(u) = seg.param_after(from, -s) else {
                break;
            };
            if (seg.point(u) - anchor).length() >= chord_m {
                walk_root = Some(s);
                break;
            }
            s += step;
        }
        match (found, walk_root) {
            (Some(f), Some(w)) => {
                let residual = ((f.position - anchor).length() - chord_m).abs();
                assert!(residual <= 1e-12, "chord residual {residual}");
                let back = -seg.arclen_between_m(from, f.param);
                assert!(
                    back <= w + 1e-9 && back >= w - step - 1e-9,
                    "root {back} m back, dense walk crosses at {w} m"
                );
                let t = seg.tangent(f.param);
                assert!((f.tangent - t).length() < 1e-12);
            }
            (None, None) => {}
            (f, w) => panic!("solver {f:?}, dense walk {w:?}"),
        }
    }
}
