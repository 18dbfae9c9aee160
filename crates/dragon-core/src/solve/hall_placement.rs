//! Where a performance stands in its hall: the route turned about its origin by a whole number
//! of quarter turns, then shifted. Under such a placement the footprint's box is still a box
//! and each of its sides is an old side moved (swapped and negated coordinates are exact in
//! floating point), so the walls' gaps of every placement come from one footprint search; an
//! obstacle is taken back into the route's frame instead, where the motion was worked out. A
//! placement therefore costs the obstacles' branch and bound only, and contacts, chain jumps
//! and speeds, which a rigid motion of the route does not change, are not searched again.

use glam::DVec2;

use crate::chain::{Formation, Motion};
use crate::geometry::Rect;
use crate::solve::footprint::{
    FOOTPRINT_STEP_M, FootprintError, FootprintFound, FootprintSide, Side,
};
use crate::solve::venue::{Obstacle, Venue, VenueGap, venue_gaps};

/// A route placed in the hall: hall point = turn(route point) + `offset_m`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HallPlacement {
    /// Counterclockwise quarter turns about the route's origin, 0 to 3.
    pub quarter_turns: u8,
    /// The shift after the turn.
    pub offset_m: DVec2,
}

fn turn(p: DVec2, quarter_turns: u8) -> DVec2 {
    match quarter_turns % 4 {
        0 => p,
        1 => DVec2::new(-p.y, p.x),
        2 => -p,
        _ => DVec2::new(p.y, -p.x),
    }
}

/// The largest value of `direction · corner` over the box's side facing `direction`, a unit
/// axis: the side's value, negated for a smallest side.
fn support_m(side: &FootprintSide) -> f64 {
    match side.side {
        Side::MinX | Side::MinY => -side.value_m,
        Side::MaxX | Side::MaxY => side.value_m,
    }
}

impl HallPlacement {
    /// The route's frame as the hall's.
    pub const IDENTITY: Self = Self {
        quarter_turns: 0,
        offset_m: DVec2::ZERO,
    };

    /// The turn in degrees, counterclockwise.
    pub fn rotation_deg(&self) -> f64 {
        90.0 * f64::from(self.quarter_turns % 4)
    }

    /// A route point in hall coordinates.
    pub fn to_hall(&self, route_m: DVec2) -> DVec2 {
        turn(route_m, self.quarter_turns) + self.offset_m
    }

    /// A hall point in route coordinates.
    pub fn to_route(&self, hall_m: DVec2) -> DVec2 {
        turn(hall_m - self.offset_m, 4 - self.quarter_turns % 4)
    }

    /// The footprint `found` in the route's frame, as it lies in the hall.
    pub fn footprint_in_hall(&self, found: &FootprintFound) -> FootprintFound {
        let sides = Side::ALL.map(|side| {
            let d = side.direction();
            // The hall side facing d is the route side facing turn⁻¹(d).
            let back = turn(d, 4 - self.quarter_turns % 4);
            let old = found
                .sides
                .iter()
                .find(|s| s.side.direction() == back)
                .expect("a quarter turn maps the four axes onto each other");
            let support = support_m(old) + d.dot(self.offset_m);
            let value_m = match side {
                Side::MinX | Side::MinY => -support,
                Side::MaxX | Side::MaxY => support,
            };
            FootprintSide {
                side,
                value_m,
                ..*old
            }
        });
        let b = &found.footprint;
        let a = self.to_hall(DVec2::new(b.min_x_m, b.min_y_m));
        let c = self.to_hall(DVec2::new(b.max_x_m, b.max_y_m));
        FootprintFound {
            footprint: crate::solve::footprint::Footprint {
                min_x_m: a.x.min(c.x),
                max_x_m: a.x.max(c.x),
                min_y_m: a.y.min(c.y),
                max_y_m: a.y.max(c.y),
            },
            sides,
        }
    }

    /// An obstacle of the hall in the route's frame.
    pub fn obstacle_in_route(&self, obstacle: &Obstacle) -> Obstacle {
        match *obstacle {
            Obstacle::Circle { centre_m, radius_m } => Obstacle::Circle {
                centre_m: self.to_route(centre_m),
                radius_m,
            },
            Obstacle::Rect {
                corner_m,
                width_m,
                depth_m,
            } => {
                let a = self.to_route(corner_m);
                let b = self.to_route(corner_m + DVec2::new(width_m, depth_m));
                let lo = a.min(b);
                let hi = a.max(b);
                Obstacle::Rect {
                    corner_m: lo,
                    width_m: hi.x - lo.x,
                    depth_m: hi.y - lo.y,
                }
            }
        }
    }
}

/// The gaps of [`venue_gaps`] for the performance `motion` (its footprint `found`, both in the
/// route's frame) placed in `venue` by `placement`: walls and obstacles in the same order,
/// the same distances as the check of the moved route would find, up to the rounding of the
/// move; an obstacle's search stops at `floor_m` as [`venue_gaps`] says.
pub fn placed_gaps(
    motion: &Motion,
    s0: f64,
    s1: f64,
    venue: &Venue,
    found: &FootprintFound,
    placement: &HallPlacement,
    floor_m: f64,
) -> Result<Vec<VenueGap>, FootprintError> {
    let in_hall = placement.footprint_in_hall(found);
    // Walls are read from the moved footprint against the hall; obstacles are moved back to
    // the motion's frame. The two halves of `framed` are each in one frame.
    let framed = Venue {
        obstacles: venue
            .obstacles
            .iter()
            .map(|o| placement.obstacle_in_route(o))
            .collect(),
        ..venue.clone()
    };
    venue_gaps(motion, s0, s1, &framed, &in_hall, floor_m)
}

/// The bench outlines of a performance at every [`FOOTPRINT_STEP_M`] of head travel, in the
/// route's frame: a quick upper bound on the least distance to an obstacle in any placement.
/// A sampled distance is one the dragon attains, so the true least distance is at most it; a
/// placement whose sampled margin is negative does not fit, and only the others need the
/// certified search of [`placed_gaps`].
#[derive(Clone, Debug)]
pub struct SampledOutlines {
    outlines: Vec<Rect>,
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
        Ok(Self { outlines })
    }

    /// The least sampled signed distance to `obstacle` of the hall placed by `placement`.
    pub fn least_distance_m(&self, obstacle: &Obstacle, placement: &HallPlacement) -> f64 {
        let o = placement.obstacle_in_route(obstacle);
        self.outlines
            .iter()
            .map(|r| o.signed_distance_m(r))
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_goes_to_the_hall_and_back_exactly() {
        for q in 0..4 {
            let p = HallPlacement {
                quarter_turns: q,
                offset_m: DVec2::new(3.25, -1.5),
            };
            let r = DVec2::new(0.75, 2.5);
            assert_eq!(p.to_route(p.to_hall(r)), r);
        }
        let quarter = HallPlacement {
            quarter_turns: 1,
            offset_m: DVec2::ZERO,
        };
        assert_eq!(quarter.to_hall(DVec2::X), DVec2::Y);
    }

    #[test]
    fn an_obstacle_rectangle_stays_a_rectangle_of_the_same_area() {
        let p = HallPlacement {
            quarter_turns: 1,
            offset_m: DVec2::new(10.0, 0.0),
        };
        let o = Obstacle::Rect {
            corner_m: DVec2::new(11.0, 2.0),
            width_m: 4.0,
            depth_m: 1.0,
        };
        let Obstacle::Rect {
            corner_m,
            width_m,
            depth_m,
        } = p.obstacle_in_route(&o)
        else {
            panic!("a rectangle")
        };
        assert_eq!((width_m, depth_m), (1.0, 4.0));
        // The hall corner (11, 2) is route (2, -1); (15, 3) is route (3, -5).
        assert_eq!(corner_m, DVec2::new(2.0, -5.0));
    }
}
