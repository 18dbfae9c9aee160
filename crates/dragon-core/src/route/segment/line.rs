//! A straight line as a route segment, parameterised by arc length from its start.
//!
//! The chord query is closed-form: the points of a line at distance L from an anchor are the
//! roots of a quadratic, and the first one behind is the larger root not ahead of the query.
//! Before its start (the route's lead-in) and after its end (the lead-out) the line runs on.

use glam::DVec2;

use super::{Anchor, Framed, Reach, SegmentChord, SegmentCurvature, SegmentCurve};

/// A straight segment of a route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineSegment {
    /// Where it starts.
    pub start_m: DVec2,
    /// Unit direction of travel.
    pub direction: DVec2,
    /// Its length.
    pub length_m: f64,
}

impl SegmentCurve for LineSegment {
    #[inline]
    fn start_param(&self) -> f64 {
        0.0
    }
    #[inline]
    fn end_param(&self) -> f64 {
        self.length_m
    }
    #[inline]
    fn frame(&self, param: f64) -> Framed {
        Framed {
            param,
            position: self.start_m + param * self.direction,
            tangent: self.direction,
            sin_cos: None,
        }
    }
    #[inline]
    fn arclen_between_m(&self, from: f64, to: f64) -> f64 {
        to - from
    }
    #[inline]
    fn param_after(&self, from: f64, s_m: f64) -> Option<f64> {
        Some(from + s_m)
    }
}

impl SegmentCurvature for LineSegment {
    fn curvature_per_m(&self, _param: f64) -> f64 {
        0.0
    }
}

impl SegmentChord for LineSegment {
    fn chord_behind(
        &self,
        anchor_m: DVec2,
        _anchor: Anchor,
        chord_m: f64,
        from: f64,
        _hint: Option<f64>,
        reach: Reach,
    ) -> Option<Framed> {
        // |A + s d − P|² = L²: s² − 2ms + c = 0 with m = d·(P − A), c = |P − A|² − L².
        let w = anchor_m - self.start_m;
        let m = self.direction.dot(w);
        let off = self.direction.perp_dot(w);
        // m² − c = L² − off², written without cancellation of the along-line part.
        let disc = chord_m * chord_m - off * off;
        if disc < 0.0 {
            return None;
        }
        let root = disc.sqrt();
        // The anchor is closer than L to the point at `from`, so `from` lies between the two
        // roots; the one behind is m − √.
        let s = m - root;
        let tol = 1e-12 * (1.0 + from.abs());
        if s > from + tol || (reach == Reach::ToStart && s < -tol) {
            return None;
        }
        let s = if reach == Reach::ToStart {
            s.max(0.0)
        } else {
            s
        };
        Some(self.frame(s.min(from)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::Segment;
    use crate::route::segment::checks::check_first_behind;

    #[test]
    fn chord_root_is_the_first_behind_on_lines() {
        let seg = Segment::Line(LineSegment {
            start_m: DVec2::new(2.0, 1.0),
            direction: DVec2::new(0.6, -0.8),
            length_m: 7.0,
        });
        for from in [0.3, 1.0, 3.5, 7.0, 9.0] {
            for chord in [0.5, 1.65, 2.86] {
                check_first_behind(&seg, from, chord, Reach::LeadIn);
                if from <= 7.0 {
                    check_first_behind(&seg, from, chord, Reach::ToStart);
                }
            }
        }
    }

    #[test]
    fn an_anchor_off_the_line_finds_the_point_behind() {
        let seg = LineSegment {
            start_m: DVec2::ZERO,
            direction: DVec2::X,
            length_m: 10.0,
        };
        let anchor = DVec2::new(10.5, 0.5);
        let f = seg
            .chord_behind(anchor, Anchor::Elsewhere, 2.0, 10.0, None, Reach::ToStart)
            .unwrap();
        assert!(((f.position - anchor).length() - 2.0).abs() < 1e-12);
        assert!(f.param < 10.0);
    }
}
