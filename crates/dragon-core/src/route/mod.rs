//! A route: the planar path the handles ride, as an ordered list of [`Segment`]s on one arc
//! length σ (metres) that grows in the direction of travel. Here too: the kinds of segment
//! (`segment/`), a route described as a list of shapes and built ([`RouteDescription`]), the
//! S-turn of question 4 ([`TurnGeometry`]), and the route sampled as a polyline
//! ([`Route::polyline`]).
//!
//! Each segment keeps its own natural parameter (θ on a spiral, arc length on arcs and lines),
//! so handle placement never has to invert the spiral's arc length except for the head. A
//! [`RoutePoint`] names a segment and that parameter. Before its first segment's start the
//! route continues that segment backwards (the lead-in: a spiral keeps coiling, a line runs
//! straight back, an arc keeps its circle), and after the last segment's end it continues
//! that one forwards (the lead-out), so a whole dragon always has somewhere to stand.
//!
//! The chord query [`Route::chord_behind`] walks backwards segment by segment, so a follower
//! may lie on an earlier segment than its predecessor; each segment solves its own part
//! ([`SegmentChord`]), in closed form on arcs and lines.

use glam::DVec2;

use crate::geometry::{Arc, Spiral};

mod bend;
mod description;
mod polyline;
mod s_turn;
pub(crate) mod segment;

pub use bend::Bend;
pub use description::{DescribedSegment, RouteDescription, RouteError, SegmentShape, TurnSense};
pub use polyline::Flatness;
pub use s_turn::TurnGeometry;
pub use segment::{
    Anchor, ArcSegment, Framed, LineSegment, Placement, Reach, Segment, SegmentChord,
    SegmentCurvature, SegmentCurve, SpiralSegment,
};

/// A place on a route: a segment index and that segment's natural parameter
/// (θ in radians on a spiral, arc length in metres from the start on arcs and lines).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoutePoint {
    /// Index of the segment in [`Route::segments`].
    pub segment: usize,
    /// Natural parameter on that segment.
    pub param: f64,
}

/// A route made of consecutive segments along one arc-length axis σ.
#[derive(Clone, Debug, PartialEq)]
pub struct Route {
    segments: Vec<Segment>,
    /// σ at each segment's start, then σ at the last one's end.
    joins_m: Vec<f64>,
}

impl Route {
    /// A route of `segments` in travel order, σ = `start_sigma_m` at the first one's start.
    ///
    /// The caller is responsible for continuity at the joins (the route description builds
    /// routes that are continuous by construction). `None` without segments.
    pub fn from_segments(segments: Vec<Segment>, start_sigma_m: f64) -> Option<Self> {
        if segments.is_empty() {
            return None;
        }
        let mut joins_m = Vec::with_capacity(segments.len() + 1);
        let mut sigma = start_sigma_m;
        joins_m.push(sigma);
        for s in &segments {
            sigma += s.length_m();
            joins_m.push(sigma);
        }
        Some(Self { segments, joins_m })
    }

    /// The coil-in spiral alone, all the way to the centre. σ = 0 at the centre and σ < 0 before.
    pub fn coil_in(spiral: Spiral) -> Self {
        Self {
            segments: vec![Segment::Spiral(SpiralSegment {
                spiral,
                placement: Placement::IDENTITY,
                inward: true,
                theta_start_rad: f64::INFINITY,
                theta_end_rad: 0.0,
            })],
            joins_m: vec![f64::NEG_INFINITY, 0.0],
        }
    }

    /// Coil in along `spiral` to θ = `theta_entry_rad` (σ = 0 there), follow the arcs, then
    /// coil out along the mirrored spiral from θ = `theta_entry_rad` without end.
    ///
    /// The caller is responsible for tangency at the joins; see `TurnGeometry`.
    pub fn with_turn(spiral: Spiral, theta_entry_rad: f64, arcs: &[Arc]) -> Self {
        let mut segments = vec![Segment::Spiral(SpiralSegment {
            spiral,
            placement: Placement::IDENTITY,
            inward: true,
            theta_start_rad: f64::INFINITY,
            theta_end_rad: theta_entry_rad,
        })];
        let mut joins_m = vec![f64::NEG_INFINITY, 0.0];
        let mut sigma = 0.0;
        for arc in arcs {
            sigma += arc.length_m();
            segments.push(Segment::Arc(ArcSegment { arc: *arc }));
            joins_m.push(sigma);
        }
        segments.push(Segment::Spiral(SpiralSegment {
            spiral,
            placement: Placement::POINT_REFLECTION,
            inward: false,
            theta_start_rad: theta_entry_rad,
            theta_end_rad: f64::INFINITY,
        }));
        joins_m.push(f64::INFINITY);
        Self { segments, joins_m }
    }

    /// The segments in route order.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// σ at the start of segment `index` (−∞ for an unbounded coil-in).
    pub fn segment_start_m(&self, index: usize) -> f64 {
        self.joins_m[index]
    }

    /// σ at the end of segment `index` (+∞ for an unbounded coil-out).
    pub fn segment_end_m(&self, index: usize) -> f64 {
        self.joins_m[index + 1]
    }

    /// σ at the route's start (its first segment's start).
    pub fn sigma_start_m(&self) -> f64 {
        self.joins_m[0]
    }

    /// σ at the route's end (its last segment's end; the lead-out goes on beyond, except on
    /// [`Route::coil_in`], which ends at the centre).
    pub fn sigma_end_m(&self) -> f64 {
        self.joins_m[self.segments.len()]
    }

    /// Length from the route's start to its end.
    pub fn length_m(&self) -> f64 {
        self.sigma_end_m() - self.sigma_start_m()
    }

    /// The place at route arc length σ (on the lead-in or lead-out beyond the ends), or `None`
    /// where the route does not reach (past a spiral's centre) or σ is not finite.
    pub fn locate(&self, sigma_m: f64) -> Option<RoutePoint> {
        if !sigma_m.is_finite() {
            return None;
        }
        let last = self.segments.len() - 1;
        // The first segment whose end is not before σ (the joins increase): a binary search,
        // so a route of many segments costs no more per place than a short one.
        let index = self.joins_m[1..=last].partition_point(|&end| end < sigma_m);
        let segment = &self.segments[index];
        // Measure from the segment's finite end: the first segment's lead-in may be unbounded.
        let param = if index == 0 {
            segment.param_after(segment.end_param(), sigma_m - self.segment_end_m(0))?
        } else {
            segment.param_after(segment.start_param(), sigma_m - self.segment_start_m(index))?
        };
        Some(RoutePoint {
            segment: index,
            param,
        })
    }

    /// Route arc length σ of a place.
    pub fn sigma_m(&self, at: RoutePoint) -> f64 {
        let segment = &self.segments[at.segment];
        if at.segment == 0 {
            self.segment_end_m(0) - segment.arclen_between_m(at.param, segment.end_param())
        } else {
            self.segment_start_m(at.segment)
                + segment.arclen_between_m(segment.start_param(), at.param)
        }
    }

    /// Position of a place.
    #[inline]
    pub fn point(&self, at: RoutePoint) -> DVec2 {
        self.segments[at.segment].point(at.param)
    }

    /// Unit tangent in the direction of travel at a place.
    #[inline]
    pub fn tangent(&self, at: RoutePoint) -> DVec2 {
        self.segments[at.segment].tangent(at.param)
    }

    /// Position and unit tangent (direction of travel) of a place, computed together.
    #[inline]
    pub fn point_and_tangent(&self, at: RoutePoint) -> (DVec2, DVec2) {
        let f = self.frame(at);
        (f.position, f.tangent)
    }

    /// Position, unit tangent and (on spirals) the sine and cosine of θ at a place.
    #[inline]
    pub fn frame(&self, at: RoutePoint) -> Framed {
        self.segments[at.segment].frame(at.param)
    }

    /// Signed curvature (1/m, positive turning left) at a place.
    pub fn curvature_per_m(&self, at: RoutePoint) -> f64 {
        self.segments[at.segment].curvature_per_m(at.param)
    }

    /// The first place behind `from` (against the travel) at straight-line distance `chord_m`
    /// from `anchor`, which must be the point at `from`. `hint` is a guess of the natural
    /// parameter's step, used on spirals to start Newton close to the root.
    ///
    /// Returns `None` if the route has no such place behind (it ran out of route).
    pub fn chord_behind(
        &self,
        from: RoutePoint,
        anchor: DVec2,
        chord_m: f64,
        hint: Option<f64>,
    ) -> Option<RoutePoint> {
        let anchor = Framed {
            param: from.param,
            position: anchor,
            tangent: DVec2::ZERO,
            sin_cos: None,
        };
        self.chord_behind_framed(from, &anchor, chord_m, hint)
            .map(|(at, _)| at)
    }

    /// [`Route::chord_behind`], also giving the place's position and unit tangent, which the
    /// solver has at hand anyway.
    ///
    /// `anchor` is the place at `from`, as [`Route::frame`] or an earlier query gives it.
    #[inline]
    pub fn chord_behind_framed(
        &self,
        from: RoutePoint,
        anchor: &Framed,
        chord_m: f64,
        hint: Option<f64>,
    ) -> Option<(RoutePoint, Framed)> {
        let mut index = from.segment;
        let mut param = from.param;
        let mut hint = hint;
        let mut on = Anchor::OnSegment(anchor.sin_cos);
        loop {
            let reach = if index == 0 {
                Reach::LeadIn
            } else {
                Reach::ToStart
            };
            let segment = &self.segments[index];
            if let Some(found) =
                segment.chord_behind(anchor.position, on, chord_m, param, hint, reach)
            {
                let at = RoutePoint {
                    segment: index,
                    param: found.param,
                };
                return Some((at, found));
            }
            if index == 0 {
                return None;
            }
            // Continue on the previous segment from its end (the join with this one).
            index -= 1;
            hint = None;
            on = Anchor::Elsewhere;
            param = self.segments[index].end_param();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::assert_close;

    #[test]
    fn locate_and_sigma_round_trip_on_the_coil_in_spiral() {
        let route = Route::coil_in(Spiral::new(0.55));
        for sigma in [-400.0, -10.0, -0.5] {
            let at = route.locate(sigma).unwrap();
            assert_close(route.sigma_m(at), sigma, 1e-10);
        }
        assert!(route.locate(0.1).is_none());
    }

    #[test]
    fn coil_in_tangent_points_along_growing_sigma() {
        let route = Route::coil_in(Spiral::new(0.55));
        let h = 1e-6;
        let a = route.point(route.locate(-100.0 - h).unwrap());
        let b = route.point(route.locate(-100.0 + h).unwrap());
        let t = route.tangent(route.locate(-100.0).unwrap());
        let fd = (b - a) / (2.0 * h);
        assert_close(fd.x, t.x, 1e-6);
        assert_close(fd.y, t.y, 1e-6);
    }

    #[test]
    fn chord_behind_on_spiral_is_exact_and_behind() {
        let route = Route::coil_in(Spiral::new(0.55));
        let from = route.locate(-300.0).unwrap();
        let anchor = route.point(from);
        let back = route.chord_behind(from, anchor, 1.65, None).unwrap();
        assert!((route.point(back) - anchor).length() - 1.65 < 1e-13);
        assert!(route.sigma_m(back) < -300.0);
        assert!(route.sigma_m(back) > -300.0 - 1.7);
    }
}
