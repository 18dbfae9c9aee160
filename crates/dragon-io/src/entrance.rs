//! A dragon that comes in or goes out through the venue's door (`route.start_at` or
//! `route.end_at = "entrance"`): the route's end there must lie in the doorway, the dragon no
//! wider than the door, and the route must cross the door's wall into the hall (at the start)
//! or out of it (at the end), so that the straight the dragon lines up on runs out through the
//! door.

use dragon_core::DVec2;
use dragon_core::solve::venue::Venue;

use crate::error::{ConfigError, bad};
use crate::limits::short;
use crate::route::{Placement, RouteConfig};

/// How far from the door's wall a route's end may lie and still be in the doorway, metres.
const ON_THE_WALL_M: f64 = 1e-6;

fn point(p: DVec2) -> String {
    format!("({}, {})", short(p.x), short(p.y))
}

/// Refuse a route whose `"entrance"` end does not pass through the door of `venue`.
pub fn check_door(r: &RouteConfig, venue: &Venue, dragon_width_m: f64) -> Result<(), ConfigError> {
    let uses = [
        ("route.start_at", r.start_at, true),
        ("route.end_at", r.end_at, false),
    ];
    for (key, at, at_start) in uses {
        if at != Placement::Entrance {
            continue;
        }
        let Some(door) = venue.entrance else {
            return Err(bad(
                key,
                "\"entrance\" comes in through the venue's door: give venue.entrance",
            ));
        };
        let route = r.description()?.build().map_err(|e| ConfigError::Value {
            key: format!("route.{}", e.field),
            reason: e.reason,
        })?;
        let sigma = if at_start {
            route.sigma_start_m()
        } else {
            route.sigma_end_m()
        };
        let Some(here) = route.locate(sigma) else {
            return Err(bad(key, "the route has no end to stand at"));
        };
        let (p, tangent) = route.point_and_tangent(here);
        // The door's wall: its inward normal and its direction along it.
        let (inward, along) = if door.centre_m.y.abs() <= ON_THE_WALL_M {
            (DVec2::Y, DVec2::X)
        } else if (door.centre_m.y - venue.depth_m).abs() <= ON_THE_WALL_M {
            (DVec2::NEG_Y, DVec2::X)
        } else if door.centre_m.x.abs() <= ON_THE_WALL_M {
            (DVec2::X, DVec2::Y)
        } else {
            (DVec2::NEG_X, DVec2::Y)
        };
        let off = p - door.centre_m;
        let end = if at_start { "starts" } else { "ends" };
        if off.dot(inward).abs() > ON_THE_WALL_M
            || off.dot(along).abs() + 0.5 * dragon_width_m > 0.5 * door.width_m
        {
            return Err(bad(
                key,
                format!(
                    "\"entrance\" needs the route to {} in the doorway, within {} m of the door's middle {} along its wall; it {end} at {}",
                    if at_start { "start" } else { "end" },
                    short(0.5 * (door.width_m - dragon_width_m).max(0.0)),
                    point(door.centre_m),
                    point(p)
                ),
            ));
        }
        let across = tangent.dot(inward) * if at_start { 1.0 } else { -1.0 };
        if across <= 0.0 {
            return Err(bad(
                key,
                format!(
                    "\"entrance\" needs the route to cross the door's wall {} the hall; at {} it runs along or back across it",
                    if at_start { "into" } else { "out of" },
                    point(p)
                ),
            ));
        }
    }
    Ok(())
}
