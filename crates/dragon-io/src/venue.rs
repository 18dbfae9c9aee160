//! The `[venue]` table of the configuration: the hall the dragon performs in, a rectangle with
//! its origin at one corner and the route in its coordinates, the clearance kept from its
//! walls and obstacles, the obstacles (pillars as circles, a stage or seating as rectangles)
//! and an optional door on a wall. Every value is checked here, naming its key
//! (`venue.obstacles[2].radius_m`), before the core's [`Venue`] is built.

use dragon_core::DVec2;
use dragon_core::solve::venue::{Entrance, Obstacle, Venue, Wall};
use serde::{Deserialize, Serialize};

use crate::error::{ConfigError, bad, finite};
use crate::limits::{MAX_LENGTH_M, short};

/// Obstacles a venue may list.
pub const MAX_OBSTACLES: usize = 100;

/// The `[venue]` table.
#[derive(Clone, Debug, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields)]
pub struct VenueConfig {
    /// Extent of the hall along x, from the origin corner.
    pub width_m: f64,
    /// Extent along y.
    pub depth_m: f64,
    /// The least distance kept from walls and obstacles.
    #[serde(default = "default_clearance_m")]
    pub clearance_m: f64,
    /// Pillars and stages.
    #[serde(default)]
    pub obstacles: Vec<ObstacleConfig>,
    /// A door on a wall.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub entrance: Option<EntranceConfig>,
}

fn default_clearance_m() -> f64 {
    1.0
}

/// One obstacle as written: a circle `{x_m, y_m, radius_m}` (x, y its centre) or a rectangle
/// `{x_m, y_m, width_m, depth_m}` (x, y its corner of smallest coordinates).
#[derive(Clone, Debug, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleConfig {
    /// Centre (circle) or smallest-x corner (rectangle), x.
    pub x_m: f64,
    /// Centre (circle) or smallest-y corner (rectangle), y.
    pub y_m: f64,
    /// A circle's radius.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    /// A rectangle's extent along x.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width_m: Option<f64>,
    /// A rectangle's extent along y.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub depth_m: Option<f64>,
}

/// The door as written: its middle on a wall and its width along the wall.
#[derive(Clone, Debug, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields)]
pub struct EntranceConfig {
    /// The door's middle, x.
    pub x_m: f64,
    /// The door's middle, y.
    pub y_m: f64,
    /// Its width along the wall.
    pub width_m: f64,
}

/// A finite positive length of at most [`MAX_LENGTH_M`].
fn length(key: &str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() && v > 0.0 && v <= MAX_LENGTH_M {
        Ok(v)
    } else {
        Err(bad(
            key,
            format!(
                "must be a positive length of at most {} m, got {}",
                short(MAX_LENGTH_M),
                short(v)
            ),
        ))
    }
}

impl VenueConfig {
    /// The hall, every key checked; `longest_board_m` is the dragon's longest board, which
    /// each side of the hall must hold.
    pub fn venue(&self, longest_board_m: f64) -> Result<Venue, ConfigError> {
        let width_m = length("venue.width_m", self.width_m)?;
        let depth_m = length("venue.depth_m", self.depth_m)?;
        for (key, side) in [("venue.width_m", width_m), ("venue.depth_m", depth_m)] {
            if side < longest_board_m {
                return Err(bad(
                    key,
                    format!(
                        "the hall is smaller than a bench: {} m is shorter than the longest board ({} m)",
                        short(side),
                        short(longest_board_m)
                    ),
                ));
            }
        }
        let clearance_m = self.clearance_m;
        if !(clearance_m.is_finite() && clearance_m >= 0.0) {
            return Err(bad(
                "venue.clearance_m",
                format!(
                    "must be a finite length, 0 or more, got {}",
                    short(clearance_m)
                ),
            ));
        }
        if 2.0 * clearance_m >= width_m.min(depth_m) {
            return Err(bad(
                "venue.clearance_m",
                format!(
                    "leaves no floor: twice {} m is at least the hall's shorter side ({} m)",
                    short(clearance_m),
                    short(width_m.min(depth_m))
                ),
            ));
        }
        if self.obstacles.len() > MAX_OBSTACLES {
            return Err(bad(
                "venue.obstacles",
                format!(
                    "{} obstacles; a venue lists at most {MAX_OBSTACLES}",
                    self.obstacles.len()
                ),
            ));
        }
        let obstacles = self
            .obstacles
            .iter()
            .enumerate()
            .map(|(k, o)| o.obstacle(k + 1, width_m, depth_m))
            .collect::<Result<Vec<_>, _>>()?;
        let entrance = self
            .entrance
            .as_ref()
            .map(|e| e.entrance(width_m, depth_m))
            .transpose()?;
        Ok(Venue {
            width_m,
            depth_m,
            clearance_m,
            obstacles,
            entrance,
            door_open: false,
        })
    }
}

impl ObstacleConfig {
    /// Obstacle `n` (from 1) of a `width_m` × `depth_m` hall.
    fn obstacle(&self, n: usize, width_m: f64, depth_m: f64) -> Result<Obstacle, ConfigError> {
        let key = |field: &str| format!("venue.obstacles[{n}].{field}");
        let x = finite(&key("x_m"), self.x_m)?;
        let y = finite(&key("y_m"), self.y_m)?;
        let o = match (self.radius_m, self.width_m, self.depth_m) {
            (Some(r), None, None) => Obstacle::Circle {
                centre_m: DVec2::new(x, y),
                radius_m: length(&key("radius_m"), r)?,
            },
            (None, Some(w), Some(d)) => Obstacle::Rect {
                corner_m: DVec2::new(x, y),
                width_m: length(&key("width_m"), w)?,
                depth_m: length(&key("depth_m"), d)?,
            },
            _ => {
                return Err(bad(
                    format!("venue.obstacles[{n}]"),
                    "must be a circle {x_m, y_m, radius_m} or a rectangle {x_m, y_m, width_m, depth_m}",
                ));
            }
        };
        if !o.inside(width_m, depth_m) {
            return Err(bad(
                format!("venue.obstacles[{n}]"),
                format!(
                    "lies outside the {} m × {} m hall",
                    short(width_m),
                    short(depth_m)
                ),
            ));
        }
        Ok(o)
    }
}

impl EntranceConfig {
    /// The door of a `width_m` × `depth_m` hall: its middle on a wall, wholly within it.
    fn entrance(&self, width_m: f64, depth_m: f64) -> Result<Entrance, ConfigError> {
        let x = finite("venue.entrance.x_m", self.x_m)?;
        let y = finite("venue.entrance.y_m", self.y_m)?;
        let door = length("venue.entrance.width_m", self.width_m)?;
        let centre_m = DVec2::new(x, y);
        let Some(wall) = Wall::at(centre_m, width_m, depth_m) else {
            return Err(bad(
                "venue.entrance",
                format!(
                    "must lie on a wall (x_m = 0 or {}, or y_m = 0 or {}), got ({}, {})",
                    short(width_m),
                    short(depth_m),
                    short(x),
                    short(y)
                ),
            ));
        };
        let (along, wall_m) = match wall {
            Wall::South | Wall::North => (x, width_m),
            Wall::West | Wall::East => (y, depth_m),
        };
        if along - 0.5 * door < 0.0 || along + 0.5 * door > wall_m {
            return Err(bad(
                "venue.entrance.width_m",
                format!(
                    "a door {} m wide at {} m runs past the end of the {} wall",
                    short(door),
                    short(along),
                    wall.name()
                ),
            ));
        }
        Ok(Entrance {
            centre_m,
            width_m: door,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::Config;

    fn message(toml: &str) -> String {
        Config::from_toml(toml, "hall.toml")
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn a_hall_with_a_pillar_a_stage_and_a_door_is_read() {
        let c = Config::from_toml(
            "[venue]\nwidth_m = 24.0\ndepth_m = 18.0\nobstacles = [\n  { x_m = 8.0, y_m = 6.0, radius_m = 0.4 },\n  { x_m = 0.0, y_m = 15.0, width_m = 24.0, depth_m = 3.0 },\n]\nentrance = { x_m = 12.0, y_m = 0.0, width_m = 3.0 }\n",
            "hall.toml",
        )
        .unwrap();
        let v = c.venue().unwrap().unwrap();
        assert_eq!(v.clearance_m, 1.0);
        assert_eq!(v.obstacles.len(), 2);
        assert!(v.entrance.is_some());
    }

    #[test]
    fn each_bad_venue_names_its_key() {
        assert!(
            message("[venue]\nwidth_m = 2.0\ndepth_m = 18.0\n").starts_with(
                "venue.width_m: the hall is smaller than a bench: 2 m is shorter than the longest board (3.41 m)"
            ),
            "{}",
            message("[venue]\nwidth_m = 2.0\ndepth_m = 18.0\n")
        );
        let outside = message(
            "[venue]\nwidth_m = 24.0\ndepth_m = 18.0\nobstacles = [{ x_m = 30.0, y_m = 6.0, radius_m = 0.4 }]\n",
        );
        assert!(
            outside.starts_with("venue.obstacles[1]: lies outside the 24 m × 18 m hall"),
            "{outside}"
        );
        let door = message(
            "[venue]\nwidth_m = 24.0\ndepth_m = 18.0\nentrance = { x_m = 12.0, y_m = 1.0, width_m = 3.0 }\n",
        );
        assert!(
            door.starts_with("venue.entrance: must lie on a wall"),
            "{door}"
        );
        let nan = message("[venue]\nwidth_m = nan\ndepth_m = 18.0\n");
        assert!(
            nan.starts_with("venue.width_m: must be a positive length"),
            "{nan}"
        );
        let both = message(
            "[venue]\nwidth_m = 24.0\ndepth_m = 18.0\nobstacles = [{ x_m = 3.0, y_m = 6.0, radius_m = 0.4, width_m = 1.0 }]\n",
        );
        assert!(
            both.starts_with("venue.obstacles[1]: must be a circle"),
            "{both}"
        );
    }
}
