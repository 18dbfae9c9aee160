//! How much a stretch of route bends: its largest curvature and its total turning. These
//! bound how a chain of rigid benches can follow the stretch (see the contact certificate,
//! which uses them to show that every handle moves forwards along the route).

use super::segment::{Segment, SegmentCurve};
use super::{Route, RoutePoint};

/// The bending of a stretch of route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bend {
    /// The largest |curvature| anywhere on the stretch, 1/m.
    pub max_curvature_per_m: f64,
    /// The total turning of the tangent along the stretch, ∫|κ| ds, in radians.
    pub turning_rad: f64,
    /// The largest |dκ/ds| inside any one segment of the stretch, 1/m².
    pub max_curvature_rate_per_m2: f64,
    /// Whether the stretch lies on one segment (or its continuation), so that its
    /// curvature is continuous, without the jumps of a join.
    pub one_segment: bool,
}

impl Bend {
    /// No bend at all: a straight stretch, or none.
    pub const STRAIGHT: Self = Self {
        max_curvature_per_m: 0.0,
        turning_rad: 0.0,
        max_curvature_rate_per_m2: 0.0,
        one_segment: true,
    };

    /// What nothing is known of (a stretch the route does not reach).
    pub const UNKNOWN: Self = Self {
        max_curvature_per_m: f64::INFINITY,
        turning_rad: f64::INFINITY,
        max_curvature_rate_per_m2: f64::INFINITY,
        one_segment: false,
    };

    fn and(self, other: Self) -> Self {
        Self {
            max_curvature_per_m: self.max_curvature_per_m.max(other.max_curvature_per_m),
            turning_rad: self.turning_rad + other.turning_rad,
            max_curvature_rate_per_m2: self
                .max_curvature_rate_per_m2
                .max(other.max_curvature_rate_per_m2),
            one_segment: false,
        }
    }
}

impl Segment {
    /// The bend between natural parameters `a` and `b` (either order), on the segment or on
    /// its continuation beyond either end.
    pub fn bend(&self, a: f64, b: f64) -> Bend {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        match self {
            Segment::Line(_) => Bend::STRAIGHT,
            Segment::Arc(s) => {
                let k = s.arc.curvature_per_m().abs();
                Bend {
                    max_curvature_per_m: k,
                    turning_rad: k * (hi - lo),
                    max_curvature_rate_per_m2: 0.0,
                    one_segment: true,
                }
            }
            Segment::Spiral(s) => {
                // |κ(θ)| = (2 + θ²) / (b (1 + θ²)^{3/2}) falls as θ grows, so the largest is at
                // the smaller θ; the tangent's direction is θ + atan θ plus a constant.
                let (lo, hi) = (lo.max(0.0), hi.max(0.0));
                let u = 1.0 + lo * lo;
                let b = s.spiral.b();
                let k = (2.0 + lo * lo) / (b * u * u.sqrt());
                // |dκ/ds| = θ(4 + θ²) / (b²(1 + θ²)³): below 1.1/b² for every θ ≥ 0, and
                // falling for θ ≥ 1.
                let rate = if lo >= 1.0 {
                    lo * (4.0 + lo * lo) / (b * b * u * u * u)
                } else {
                    1.1 / (b * b)
                };
                Bend {
                    max_curvature_per_m: k,
                    turning_rad: (hi - lo) + (hi.atan() - lo.atan()),
                    max_curvature_rate_per_m2: rate,
                    one_segment: true,
                }
            }
        }
    }
}

impl Route {
    /// The bend of the route between σ `from_m` and `to_m` (either order), lead-in and
    /// lead-out included; [`Bend::UNKNOWN`] where the route does not reach.
    pub fn bend(&self, from_m: f64, to_m: f64) -> Bend {
        let (lo, hi) = if from_m <= to_m {
            (from_m, to_m)
        } else {
            (to_m, from_m)
        };
        let (Some(a), Some(b)) = (self.locate(lo), self.locate(hi)) else {
            return Bend::UNKNOWN;
        };
        self.bend_between(a, b)
    }

    /// The bend from place `a` to the later place `b`.
    pub fn bend_between(&self, a: RoutePoint, b: RoutePoint) -> Bend {
        let segments = self.segments();
        if a.segment == b.segment {
            return segments[a.segment].bend(a.param, b.param);
        }
        let mut bend = Bend::STRAIGHT;
        for (index, s) in segments
            .iter()
            .enumerate()
            .take(b.segment + 1)
            .skip(a.segment)
        {
            let from = if index == a.segment {
                a.param
            } else {
                s.start_param()
            };
            let to = if index == b.segment {
                b.param
            } else {
                s.end_param()
            };
            bend = bend.and(s.bend(from, to));
        }
        bend
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RouteDescription;
    use crate::route::{SegmentCurvature, SegmentShape, TurnSense};
    use glam::DVec2;

    /// The bend by dense sampling: the largest |κ| seen and the sum of tangent turns.
    fn sampled(route: &Route, from: f64, to: f64) -> Bend {
        let n = 20_000;
        let mut bend = Bend::STRAIGHT;
        let first = route.locate(from).unwrap();
        let mut last = route.tangent(first);
        let mut last_k = (
            first.segment,
            route.segments()[first.segment].curvature_per_m(first.param),
        );
        let step_m = (to - from) / n as f64;
        for k in 0..=n {
            let at = route
                .locate(from + (to - from) * k as f64 / n as f64)
                .unwrap();
            let t = route.tangent(at);
            bend.max_curvature_per_m = bend
                .max_curvature_per_m
                .max(route.segments()[at.segment].curvature_per_m(at.param).abs());
            bend.turning_rad += last.perp_dot(t).atan2(last.dot(t)).abs();
            last = t;
            let kappa = route.segments()[at.segment].curvature_per_m(at.param);
            if k > 0 && at.segment == last_k.0 {
                bend.max_curvature_rate_per_m2 = bend
                    .max_curvature_rate_per_m2
                    .max((kappa - last_k.1).abs() / step_m.abs());
            } else if k > 0 {
                bend.one_segment = false;
            }
            last_k = (at.segment, kappa);
        }
        bend
    }

    #[test]
    fn bend_matches_dense_sampling_on_every_kind() {
        let circle = RouteDescription {
            start_m: DVec2::new(0.0, -5.0),
            heading_deg: 90.0,
            segments: vec![
                SegmentShape::Line { length_m: 5.0 },
                SegmentShape::Arc {
                    radius_m: 5.0,
                    angle_deg: 360.0,
                    turn: TurnSense::Left,
                },
                SegmentShape::Line { length_m: 40.0 },
            ],
        }
        .build()
        .unwrap();
        let contest = RouteDescription::contest().build().unwrap();
        for (route, from, to) in [
            (&circle, -3.0, 60.0),
            (&circle, 6.0, 7.5),
            (&contest, -30.0, 10.0),
            (&contest, 0.5, 40.0),
            (&contest, -200.0, -150.0),
        ] {
            let exact = route.bend(from, to);
            let seen = sampled(route, from, to);
            assert!(exact.max_curvature_per_m >= seen.max_curvature_per_m - 1e-12);
            assert!(exact.max_curvature_per_m <= seen.max_curvature_per_m * 1.01 + 1e-12);
            assert!((exact.turning_rad - seen.turning_rad).abs() < 1e-6 * (1.0 + seen.turning_rad));
            assert!(
                exact.max_curvature_rate_per_m2
                    >= seen.max_curvature_rate_per_m2 * (1.0 - 1e-6) - 1e-12,
                "{from}..{to}: {exact:?} against {seen:?}"
            );
            assert!(!exact.one_segment || seen.one_segment, "{from}..{to}");
            assert_eq!(route.bend(to, from), exact);
        }
    }
}
