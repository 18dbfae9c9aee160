//! Where a performance stands in its hall: the route turned about its origin by a tilt, then
//! by a whole number of quarter turns, then shifted. The tilt is zero unless rotations are
//! searched continuously. Under a quarter turn and a shift the footprint's box is still a box
//! and each of its sides is an old side moved (swapped and negated coordinates are exact in
//! floating point), so the walls' gaps of every such placement come from one footprint search
//! of the tilted route's motion; an obstacle is taken back into that motion's frame instead,
//! where an obstacle with sides along the walls keeps them. A placement therefore costs the
//! obstacles' branch and bound only (and a tilt one footprint search), and contacts, chain
//! jumps and speeds, which a rigid motion of the route does not change, are not searched again.

use glam::DVec2;

use crate::chain::Motion;
use crate::solve::footprint::{Footprint, FootprintError, FootprintFound, FootprintSide, Side};
use crate::solve::venue::{Obstacle, Venue, VenueGap, venue_gaps};

/// A route placed in the hall: hall point = turn(tilt(route point)) + `offset_m`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HallPlacement {
    /// Counterclockwise turn about the route's origin before the quarter turns, radians, in
    /// [0, π/2); zero keeps every coordinate exact.
    pub tilt_rad: f64,
    /// Counterclockwise quarter turns about the route's origin, 0 to 3.
    pub quarter_turns: u8,
    /// The shift after the turn.
    pub offset_m: DVec2,
}

/// `p` turned counterclockwise by `tilt_rad` about the origin; exactly `p` for no tilt.
pub fn tilted(p: DVec2, tilt_rad: f64) -> DVec2 {
    if tilt_rad == 0.0 {
        p
    } else {
        DVec2::from_angle(tilt_rad).rotate(p)
    }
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
        tilt_rad: 0.0,
        quarter_turns: 0,
        offset_m: DVec2::ZERO,
    };

    /// The placement at `rotation_rad` (counterclockwise, any angle) shifted by `offset_m`:
    /// the whole quarter turns in it, and the rest as the tilt.
    pub fn turned(rotation_rad: f64, offset_m: DVec2) -> Self {
        let quarter = std::f64::consts::FRAC_PI_2;
        let turns = (rotation_rad / quarter).floor();
        let tilt_rad = (rotation_rad - turns * quarter).clamp(0.0, quarter);
        // Rounding may leave the tilt a whole quarter: that is the next quarter turn.
        let (tilt_rad, turns) = if tilt_rad >= quarter {
            (0.0, turns + 1.0)
        } else {
            (tilt_rad, turns)
        };
        Self {
            tilt_rad,
            quarter_turns: turns.rem_euclid(4.0) as u8,
            offset_m,
        }
    }

    /// The turn in degrees, counterclockwise.
    pub fn rotation_deg(&self) -> f64 {
        let quarters = 90.0 * f64::from(self.quarter_turns % 4);
        if self.tilt_rad == 0.0 {
            quarters
        } else {
            quarters + self.tilt_rad.to_degrees()
        }
    }

    /// The tilt alone: the frame of the tilted route's motion, whose footprint
    /// [`Self::footprint_in_hall`] moves.
    pub fn tilt(&self) -> Self {
        Self {
            tilt_rad: self.tilt_rad,
            ..Self::IDENTITY
        }
    }

    /// A route point in hall coordinates.
    pub fn to_hall(&self, route_m: DVec2) -> DVec2 {
        self.tilted_to_hall(tilted(route_m, self.tilt_rad))
    }

    /// A hall point in route coordinates.
    pub fn to_route(&self, hall_m: DVec2) -> DVec2 {
        tilted(self.hall_to_tilted(hall_m), -self.tilt_rad)
    }

    /// A point of the tilted route's frame in hall coordinates: the quarter turns and shift.
    fn tilted_to_hall(&self, p: DVec2) -> DVec2 {
        turn(p, self.quarter_turns) + self.offset_m
    }

    /// A hall point in the tilted route's frame.
    fn hall_to_tilted(&self, hall_m: DVec2) -> DVec2 {
        turn(hall_m - self.offset_m, 4 - self.quarter_turns % 4)
    }

    /// The box `b` of the tilted route's frame as it lies in the hall.
    pub fn box_in_hall(&self, b: &Footprint) -> Footprint {
        let a = self.tilted_to_hall(DVec2::new(b.min_x_m, b.min_y_m));
        let c = self.tilted_to_hall(DVec2::new(b.max_x_m, b.max_y_m));
        Footprint {
            min_x_m: a.x.min(c.x),
            max_x_m: a.x.max(c.x),
            min_y_m: a.y.min(c.y),
            max_y_m: a.y.max(c.y),
        }
    }

    /// The footprint `found` of the tilted route's motion (the route's own when the tilt is
    /// zero), as it lies in the hall.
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
        FootprintFound {
            footprint: self.box_in_hall(&found.footprint),
            sides,
        }
    }

    /// An obstacle of the hall in the tilted route's frame (the route's own when the tilt is
    /// zero), where its sides still lie along the axes.
    pub fn obstacle_in_motion_frame(&self, obstacle: &Obstacle) -> Obstacle {
        match *obstacle {
            Obstacle::Circle { centre_m, radius_m } => Obstacle::Circle {
                centre_m: self.hall_to_tilted(centre_m),
                radius_m,
            },
            Obstacle::Rect {
                corner_m,
                width_m,
                depth_m,
            } => {
                let a = self.hall_to_tilted(corner_m);
                let b = self.hall_to_tilted(corner_m + DVec2::new(width_m, depth_m));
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
/// frame of the route turned by `placement`'s tilt, the route's own when it is zero) placed in `venue` by `placement`: walls and obstacles in the same order,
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
            .map(|o| placement.obstacle_in_motion_frame(o))
            .collect(),
        ..venue.clone()
    };
    venue_gaps(motion, s0, s1, &framed, &in_hall, floor_m)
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
                ..HallPlacement::IDENTITY
            };
            let r = DVec2::new(0.75, 2.5);
            assert_eq!(p.to_route(p.to_hall(r)), r);
        }
        let quarter = HallPlacement {
            quarter_turns: 1,
            ..HallPlacement::IDENTITY
        };
        assert_eq!(quarter.to_hall(DVec2::X), DVec2::Y);
    }

    #[test]
    fn an_obstacle_rectangle_stays_a_rectangle_of_the_same_area() {
        let p = HallPlacement {
            quarter_turns: 1,
            offset_m: DVec2::new(10.0, 0.0),
            ..HallPlacement::IDENTITY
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
        } = p.obstacle_in_motion_frame(&o)
        else {
            panic!("a rectangle")
        };
        assert_eq!((width_m, depth_m), (1.0, 4.0));
        // The hall corner (11, 2) is route (2, -1); (15, 3) is route (3, -5).
        assert_eq!(corner_m, DVec2::new(2.0, -5.0));
    }

    #[test]
    fn a_rotation_splits_into_quarter_turns_and_a_tilt_and_goes_back() {
        for deg in [0.0, 30.0, 90.0, 135.5, 270.0, 359.0, -45.0] {
            let rad = f64::to_radians(deg);
            let p = HallPlacement::turned(rad, DVec2::new(1.0, 2.0));
            assert!(p.tilt_rad >= 0.0 && p.tilt_rad < std::f64::consts::FRAC_PI_2);
            let want = DVec2::from_angle(rad).rotate(DVec2::new(0.5, -3.0)) + DVec2::new(1.0, 2.0);
            let got = p.to_hall(DVec2::new(0.5, -3.0));
            assert!((want - got).length() < 1e-12, "{deg}: {want} {got}");
            let back = p.to_route(got);
            assert!(
                (back - DVec2::new(0.5, -3.0)).length() < 1e-12,
                "{deg}: {back}"
            );
        }
        // Whole quarter turns have no tilt, so their coordinates stay exact.
        let q = HallPlacement::turned(std::f64::consts::PI, DVec2::ZERO);
        assert_eq!((q.quarter_turns, q.tilt_rad), (2, 0.0));
        assert_eq!(q.rotation_deg(), 180.0);
    }
}
