//! A performance's bench outlines sampled along its span: quick upper bounds on how well it
//! can be placed in a hall. A sampled outline is one the dragon takes, so the box of the
//! samples lies inside the true footprint and the least sampled distance to an obstacle is at
//! least the true least distance. A placement whose sampled margin is negative does not fit,
//! and only the others need the certified searches of [`placed_gaps`](super::hall_placement::placed_gaps).
//!
//! The samples' corners are kept as their convex hull as well: the largest value of
//! `direction · corner` over them is the hull's, so the box of the performance turned by any
//! angle costs a pass over a few hundred vertices, not over every sample.

use glam::DVec2;

use crate::chain::{Formation, Motion};
use crate::geometry::Rect;
use crate::solve::footprint::{FOOTPRINT_STEP_M, Footprint, FootprintError};
use crate::solve::hall_placement::{HallPlacement, tilted};
use crate::solve::venue::Obstacle;

/// The bench outlines of a performance at every [`FOOTPRINT_STEP_M`] of head travel, in the
/// route's frame, and the convex hull of their corners.
#[derive(Clone, Debug)]
pub struct SampledOutlines {
    outlines: Vec<Rect>,
    hull: Vec<DVec2>,
}

impl SampledOutlines {
    /// Sample `motion` with the head between route σ `s0` and `s1`.
    pub fn new(motion: &Motion, s0: f64, s1: f64) -> Result<Self, FootprintError> {
        let n = ((s1 - s0) / FOOTPRINT_STEP_M).ceil().max(1.0) as usize;
        let mut f = Formation::new(&motion.dragon);
        let mut outlines = Vec::with_capacity((n + 1) * motion.dragon.benches());
        for k in 0..=n {
            let sigma = s0 + (s1 - s0) * k as f64 / n as f64;
            f.place(&motion.route, &motion.dragon, sigma)?;
            outlines.extend((0..motion.dragon.benches()).map(|b| f.outline(&motion.dragon, b)));
        }
        let corners: Vec<DVec2> = outlines.iter().flat_map(|r| r.corners()).collect();
        Ok(Self {
            hull: convex_hull(corners),
            outlines,
        })
    }

    /// The least sampled signed distance to `obstacle` of the hall placed by `placement`.
    pub fn least_distance_m(&self, obstacle: &Obstacle, placement: &HallPlacement) -> f64 {
        let o = placement.obstacle_in_motion_frame(obstacle);
        let t = placement.tilt_rad;
        self.outlines
            .iter()
            .map(|r| {
                if t == 0.0 {
                    o.signed_distance_m(r)
                } else {
                    let turned = Rect {
                        centre: tilted(r.centre, t),
                        axis: tilted(r.axis, t),
                        ..*r
                    };
                    o.signed_distance_m(&turned)
                }
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The box of the sampled corners with the route turned counterclockwise by
    /// `rotation_rad` about its origin: inside the true footprint of the turned route.
    pub fn box_turned(&self, rotation_rad: f64) -> Footprint {
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        for &p in &self.hull {
            let q = tilted(p, rotation_rad);
            lo = lo.min(q);
            hi = hi.max(q);
        }
        Footprint {
            min_x_m: lo.x,
            max_x_m: hi.x,
            min_y_m: lo.y,
            max_y_m: hi.y,
        }
    }
}

/// The vertices of the convex hull of `points`, counterclockwise (Andrew's monotone chain);
/// collinear points are dropped.
fn convex_hull(mut points: Vec<DVec2>) -> Vec<DVec2> {
    points.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let mut hull: Vec<DVec2> = Vec::with_capacity(2 * points.len());
    for pass in 0..2 {
        let start = hull.len();
        let ordered: Box<dyn Iterator<Item = &DVec2>> = if pass == 0 {
            Box::new(points.iter())
        } else {
            Box::new(points.iter().rev())
        };
        for &p in ordered {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        // The chain's last point is the other chain's first.
        hull.pop();
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hull_of_a_square_and_its_inside_is_its_corners() {
        let mut pts = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(0.0, 2.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.5, 1.5),
        ];
        pts.extend(pts.clone());
        let hull = convex_hull(pts);
        assert_eq!(hull.len(), 4, "{hull:?}");
        for c in [
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(0.0, 2.0),
        ] {
            assert!(hull.contains(&c), "{hull:?}");
        }
        // Counterclockwise: every turn is to the left.
        for k in 0..4 {
            let (a, b, c) = (hull[k], hull[(k + 1) % 4], hull[(k + 2) % 4]);
            assert!((b - a).perp_dot(c - b) > 0.0);
        }
    }
}
