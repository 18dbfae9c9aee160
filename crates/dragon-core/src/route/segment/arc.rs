//! A circular arc as a route segment, turning left or right by any angle (a full circle or
//! more), parameterised by arc length from its start.
//!
//! The chord query is closed-form: the points of the circle at distance L from an anchor are
//! the intersections of two circles, and the first one behind is the nearer of the two going
//! back. Before its start (the route's lead-in) the arc keeps its circle, so positions wrap.

use std::f64::consts::TAU;

use glam::DVec2;

use super::{Anchor, Framed, Reach, SegmentChord, SegmentCurvature, SegmentCurve};
use crate::geometry::Arc;

/// A circular arc of a route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArcSegment {
    /// The arc, travelled from its start.
    pub arc: Arc,
}

impl SegmentCurve for ArcSegment {
    #[inline]
    fn start_param(&self) -> f64 {
        0.0
    }
    #[inline]
    fn end_param(&self) -> f64 {
        self.arc.length_m()
    }
    #[inline]
    fn frame(&self, param: f64) -> Framed {
        let (position, tangent) = self.arc.point_and_tangent(param);
        Framed {
            param,
            position,
            tangent,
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

impl SegmentCurvature for ArcSegment {
    fn curvature_per_m(&self, _param: f64) -> f64 {
        self.arc.curvature_per_m()
    }
}

impl SegmentChord for ArcSegment {
    fn chord_behind(
        &self,
        anchor_m: DVec2,
        _anchor: Anchor,
        chord_m: f64,
        from: f64,
        _hint: Option<f64>,
        reach: Reach,
    ) -> Option<Framed> {
        let arc = &self.arc;
        let points = arc.circle_points_at(anchor_m, chord_m)?;
        let circle = TAU * arc.radius_m;
        // Allow a rounding hair at either end so a root sitting on a join is not lost.
        let tol = 1e-12 * (1.0 + from.abs().max(arc.length_m()));
        let mut best: Option<f64> = None;
        for q in points {
            // The copy of this circle point that lies at or just behind `from`.
            let on_circle = arc.position_of(q);
            let laps = ((from + tol - on_circle) / circle).floor();
            let s = on_circle + laps * circle;
            let allowed = match reach {
                Reach::ToStart => s >= -tol,
                Reach::LeadIn => true,
            };
            if allowed && best.is_none_or(|b| s > b) {
                best = Some(s);
            }
        }
        let s = best?.min(from);
        let s = if reach == Reach::ToStart {
            s.max(0.0)
        } else {
            s
        };
        Some(self.frame(s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::Segment;
    use crate::route::segment::checks::check_first_behind;

    #[test]
    fn chord_root_is_the_first_behind_on_arcs() {
        for (radius, sweep) in [(3.0, 2.5), (1.2, -5.0), (10.0, 0.3), (2.0, -TAU)] {
            let seg = Segment::Arc(ArcSegment {
                arc: Arc {
                    centre: DVec2::new(1.0, -2.0),
                    radius_m: radius,
                    start_angle_rad: 0.4,
                    sweep_rad: sweep,
                },
            });
            let len = seg.length_m();
            for f in [0.0, 0.2, 0.5, 1.0, 1.3] {
                for chord in [0.5, 1.65, 2.86] {
                    check_first_behind(&seg, f * len, chord, Reach::LeadIn);
                    if f <= 1.0 {
                        check_first_behind(&seg, f * len, chord, Reach::ToStart);
                    }
                }
            }
        }
    }

    #[test]
    fn a_chord_longer_than_the_diameter_has_no_root() {
        let seg = ArcSegment {
            arc: Arc {
                centre: DVec2::ZERO,
                radius_m: 1.0,
                start_angle_rad: 0.0,
                sweep_rad: 3.0,
            },
        };
        let anchor = seg.point(2.0);
        let found = seg.chord_behind(
            anchor,
            Anchor::OnSegment(None),
            2.5,
            2.0,
            None,
            Reach::LeadIn,
        );
        assert!(found.is_none());
    }
}
