//! A built-in figure that comes in through the venue's door: the figure led by a straight
//! lead-in that starts in the middle of the doorway and runs along the door wall's inward
//! normal, the whole turned so that the lead-in's heading (the figure's start heading) is
//! that normal, with `route.start_at = "entrance"`: the dragon lines up outside on the
//! lead-in's line and walks in. The figure ends `"on-route"`, inside the hall.
//!
//! The door fixes the turn and the start, so what is left to place is how far from the door
//! the figure begins (the lead-in's length) and which way it turns (the figure or its mirror
//! image, every turn the other way). The lead-in centres the figure's centre line between
//! the door's wall and the opposite wall (no shorter than nothing), and both mirror images
//! are performed in full and checked against the hall with its door open, so the margin of
//! the one kept is the venue check's own.

use dragon_core::solve::hall_placement::HallPlacement;
use dragon_core::solve::venue::Venue;
use dragon_core::{DVec2, SegmentShape, TurnSense};
use dragon_io::route::{Placement, RouteConfig, table_of};

use crate::problem::Problem;

/// Lead-ins shorter than this, metres, are left out: the figure starts in the doorway.
pub const LEAST_LEAD_IN_M: f64 = 1e-3;

/// The door of a hall as a fit sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Door {
    /// The middle of the doorway, on its wall.
    pub centre_m: DVec2,
    /// The wall's inward normal: the lead-in's heading.
    pub inward: DVec2,
    /// The hall's extent along `inward`, from the door's wall to the opposite one.
    pub depth_m: f64,
    /// The wall's direction, from the corner where the wall's coordinate is 0.
    pub along: DVec2,
    /// The door's middle along the wall, from that corner.
    pub along_m: f64,
    /// The wall's length.
    pub wall_m: f64,
}

impl Door {
    /// The door of `venue`, if it has an entrance.
    pub fn of(venue: &Venue) -> Option<Self> {
        let e = venue.entrance?;
        let (w, d) = (venue.width_m, venue.depth_m);
        let c = e.centre_m;
        let near = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + w.max(d));
        let (inward, depth_m, along, along_m, wall_m) = if near(c.y, 0.0) {
            (DVec2::Y, d, DVec2::X, c.x, w)
        } else if near(c.y, d) {
            (DVec2::NEG_Y, d, DVec2::X, c.x, w)
        } else if near(c.x, 0.0) {
            (DVec2::X, w, DVec2::Y, c.y, d)
        } else {
            (DVec2::NEG_X, w, DVec2::Y, c.y, d)
        };
        Some(Self {
            centre_m: c,
            inward,
            depth_m,
            along,
            along_m,
            wall_m,
        })
    }
}

/// A figure's route through `door`: the unit figure `unit` (starting at its origin, as
/// [`Family::unit_route`](super::Family::unit_route) gives it) at `scale`, mirrored or not.
#[derive(Clone, Debug)]
pub struct DoorRoute {
    /// The route at scale 1, the lead-in first, in the figure's own frame.
    pub unit: RouteConfig,
    /// Where it stands: the start in the doorway, the start heading along the inward normal.
    pub placement: HallPlacement,
    /// The lead-in's length in the hall, metres (0 when left out).
    pub lead_in_m: f64,
    /// Whether every turn of the figure is the other way.
    pub mirrored: bool,
}

/// The box of `unit`'s centre line about its start, sampled at 1/4,000 of its length: along
/// its start heading (`u`) and to the left of it (`v`), as `(u_min, u_max, v_min, v_max)`.
pub fn start_frame_box(unit: &RouteConfig) -> Result<[f64; 4], Problem> {
    let route = unit
        .description()?
        .build()
        .map_err(|e| Problem::bad_input(format!("route.{}", e.field), e.reason))?;
    let (a, b) = (route.sigma_start_m(), route.sigma_end_m());
    let start = route.point(route.locate(a).expect("the route's start"));
    let back = DVec2::from_angle(-unit.heading_deg.to_radians());
    let mut out = [
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];
    for k in 0..=4000 {
        let s = a + (b - a) * f64::from(k) / 4000.0;
        if let Some(at) = route.locate(s) {
            let p = back.rotate(route.point(at) - start);
            out = [
                out[0].min(p.x),
                out[1].max(p.x),
                out[2].min(p.y),
                out[3].max(p.y),
            ];
        }
    }
    Ok(out)
}

/// `shape` with every turn the other way.
fn mirror(shape: &SegmentShape) -> SegmentShape {
    let flip = |t: TurnSense| match t {
        TurnSense::Left => TurnSense::Right,
        TurnSense::Right => TurnSense::Left,
    };
    let mut s = *shape;
    match &mut s {
        SegmentShape::Arc { turn, .. } | SegmentShape::SpiralIn { turn, .. } => *turn = flip(*turn),
        _ => {}
    }
    s
}

impl Door {
    /// The route of the unit figure `unit` (whose centre-line box about its start is
    /// `frame`, from [`start_frame_box`]) at `scale`, through this door.
    pub fn route(
        &self,
        unit: &RouteConfig,
        frame: [f64; 4],
        scale: f64,
        mirrored: bool,
    ) -> Result<DoorRoute, Problem> {
        let d = unit.description()?;
        // The lead-in centres the figure's centre line between the door's wall and the
        // opposite one.
        let centred = 0.5 * (self.depth_m - scale * (frame[0] + frame[1]));
        let lead_in_m = if centred >= LEAST_LEAD_IN_M {
            centred
        } else {
            0.0
        };
        let mut segment = Vec::with_capacity(d.segments.len() + 1);
        if lead_in_m > 0.0 {
            segment.push(table_of(&SegmentShape::Line {
                length_m: lead_in_m / scale,
            }));
        }
        segment.extend(d.segments.iter().map(|s| {
            if mirrored {
                table_of(&mirror(s))
            } else {
                table_of(s)
            }
        }));
        let turn_rad = self.inward.to_angle() - unit.heading_deg.to_radians();
        // Turned about the route's origin, then shifted to take the start to the door.
        let turned = HallPlacement::turned(turn_rad, DVec2::ZERO);
        let placement = HallPlacement {
            offset_m: self.centre_m - turned.to_hall(scale * placement_start(unit)),
            ..turned
        };
        Ok(DoorRoute {
            unit: RouteConfig {
                start_at: Placement::Entrance,
                end_at: Placement::OnRoute,
                segment,
                ..unit.clone()
            },
            placement,
            lead_in_m,
            mirrored,
        })
    }
}

/// The start of a unit route.
fn placement_start(unit: &RouteConfig) -> DVec2 {
    DVec2::from(unit.start)
}
