//! The built-in figures that `dragon fit` sizes to a hall. Each is a route description at a
//! unit size, one length of 1 m, and a figure of any size is that route scaled: a circle by
//! its radius, an eight by its loops' radius, a serpentine by its lanes' length, the coil and
//! the double spiral by their pitch. Every figure starts and ends with the whole dragon on the
//! route (`"on-route"`), so that it is performed inside the hall; brought in through the door
//! ([`door`](super::door)), it starts `"entrance"` instead.

use dragon_core::{SegmentShape, TurnSense};
use dragon_io::route::{Placement, RouteConfig};
use serde::Serialize;

use crate::problem::Problem;

/// A built-in figure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case", tag = "figure")]
pub enum Family {
    /// One full circle.
    Circle,
    /// Two loops of equal radius whose centres are two radii from the crossing, joined by
    /// two straights that cross at 60°.
    Eight,
    /// `lanes` parallel straights a third of their length apart, joined by half circles.
    Serpentine {
        /// How many straights.
        lanes: u32,
    },
    /// The contest's route of question 4 scaled: a coil in from five pitches out, the S-turn
    /// (radius ratio 2) in a turnaround circle of 4.5/1.7 pitches, and the coil out.
    Coil,
    /// The double spiral of `routes/double-spiral.toml` scaled: a coil in and out, a straight,
    /// and a second coil in the other sense.
    DoubleSpiral,
}

/// The names `--figure` takes.
pub const FAMILY_NAMES: &str = "circle, eight, serpentine, coil, double-spiral";

/// The most lanes of a serpentine.
pub const MAX_LANES: u32 = 20;

impl Family {
    /// The figure named `name` (`serpentine` with `lanes` straights).
    pub fn parse(name: &str, lanes: u32) -> Result<Self, Problem> {
        if !(1..=MAX_LANES).contains(&lanes) {
            return Err(Problem::bad_input(
                "--lanes",
                format!("{lanes} lanes; a serpentine has 1 to {MAX_LANES}"),
            ));
        }
        Ok(match name {
            "circle" => Self::Circle,
            "eight" | "figure-eight" => Self::Eight,
            "serpentine" => Self::Serpentine { lanes },
            "coil" => Self::Coil,
            "double-spiral" => Self::DoubleSpiral,
            other => {
                return Err(Problem::bad_input(
                    "--figure",
                    format!("unknown figure {other:?}; the figures are {FAMILY_NAMES}"),
                ));
            }
        })
    }

    /// Its name in a sentence ("figure-eight", "serpentine of 3 lanes").
    pub fn title(&self) -> String {
        match self {
            Self::Circle => "circle".into(),
            Self::Eight => "figure-eight".into(),
            Self::Serpentine { lanes } => format!("serpentine of {lanes} lanes"),
            Self::Coil => "coil".into(),
            Self::DoubleSpiral => "double spiral".into(),
        }
    }

    /// The length that sizes it.
    pub fn sized_by(&self) -> &'static str {
        match self {
            Self::Circle => "radius",
            Self::Eight => "loop radius",
            Self::Serpentine { .. } => "lane length",
            Self::Coil | Self::DoubleSpiral => "pitch",
        }
    }

    /// The figure with its sizing length 1 m, starting at the origin.
    pub fn unit_route(&self) -> RouteConfig {
        use SegmentShape as S;
        let line = |length_m| S::Line { length_m };
        let arc = |radius_m, angle_deg, turn| S::Arc {
            radius_m,
            angle_deg,
            turn,
        };
        let spiral = |from_r_m, to_r_m, turn| S::SpiralIn {
            pitch_m: 1.0,
            from_r_m,
            to_r_m,
            turn,
            centre_m: None,
            start_deg: None,
        };
        let (heading_deg, segments) = match *self {
            Self::Circle => (0.0, vec![arc(1.0, 360.0, TurnSense::Left)]),
            Self::Eight => {
                // Tangents from the crossing to a loop two radii away leave at 30°, and are
                // √3 radii long; each loop turns 180° + 2 × 30°.
                let a = 3f64.sqrt();
                (
                    30.0,
                    vec![
                        line(a),
                        arc(1.0, 240.0, TurnSense::Right),
                        line(2.0 * a),
                        arc(1.0, 240.0, TurnSense::Left),
                        line(a),
                    ],
                )
            }
            Self::Serpentine { lanes } => {
                let mut s = vec![line(1.0)];
                for k in 1..lanes {
                    let turn = if k % 2 == 1 {
                        TurnSense::Left
                    } else {
                        TurnSense::Right
                    };
                    s.push(arc(1.0 / 6.0, 180.0, turn));
                    s.push(line(1.0));
                }
                (0.0, s)
            }
            Self::Coil => (
                0.0,
                vec![
                    spiral(5.0, 4.5 / 1.7, TurnSense::Right),
                    S::STurn { ratio: 2.0 },
                    S::SpiralOut { to_r_m: 5.0 },
                ],
            ),
            Self::DoubleSpiral => (
                0.0,
                vec![
                    spiral(12.0 / 1.7, 4.5 / 1.7, TurnSense::Right),
                    S::STurn { ratio: 1.5 },
                    S::SpiralOut { to_r_m: 12.0 / 1.7 },
                    line(12.0 / 1.7),
                    spiral(10.0 / 1.7, 4.5 / 1.7, TurnSense::Left),
                ],
            ),
        };
        RouteConfig {
            name: Some(self.title()),
            heading_deg,
            start_at: Placement::OnRoute,
            end_at: Placement::OnRoute,
            segment: segments.iter().map(dragon_io::route::table_of).collect(),
            ..RouteConfig::default()
        }
    }

    /// Every figure, a serpentine with `lanes` lanes.
    pub fn all(lanes: u32) -> [Self; 5] {
        [
            Self::Circle,
            Self::Eight,
            Self::Serpentine { lanes },
            Self::Coil,
            Self::DoubleSpiral,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dragon_core::DVec2;

    #[test]
    fn every_figure_is_a_route_and_the_eight_closes_at_its_crossing() {
        for f in Family::all(3) {
            let route = f.unit_route().description().unwrap().build().unwrap();
            assert!(route.length_m() > 1.0, "{f:?}");
            if f == Family::Eight {
                let end = route.point(route.locate(route.sigma_end_m()).unwrap());
                assert!(end.distance(DVec2::ZERO) < 1e-12, "{end}");
            }
        }
        assert!(Family::parse("square", 3).unwrap_err().is_bad_input());
        assert!(Family::parse("serpentine", 0).unwrap_err().is_bad_input());
    }
}
