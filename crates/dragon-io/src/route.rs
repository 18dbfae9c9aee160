//! The `[route]` table of the configuration: a route description in TOML, and the dragon's
//! performance on it. Only this module knows the route's keys; the core's errors name a
//! segment and a field, and are mapped here to `route.segment[N].field` (N from 1, as
//! `clock_segment` counts).

use dragon_core::DVec2;
use dragon_core::solve::perform::Performance;
use dragon_core::{RouteDescription, RouteError, SegmentShape, TurnSense};
use serde::{Deserialize, Serialize};

use crate::config::{Config, ConfigError};

/// The `[route]` table.
#[derive(Clone, Debug, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct RouteConfig {
    /// A name for people (titles of plans and figures).
    pub name: Option<String>,
    /// Constant speed of the head's front handle.
    pub head_speed_m_s: f64,
    /// The head's start, when segment 1 is not a spiral.
    pub start: [f64; 2],
    /// Direction of travel at the start, in degrees, when segment 1 is not a spiral.
    pub heading_deg: f64,
    /// t = 0 when the head reaches the start of this segment (1-based).
    pub clock_segment: i64,
    /// The limit for the maximum head speed.
    pub max_handle_speed_m_s: f64,
    /// Start of the span analysed and tabulated.
    pub from_s: Option<f64>,
    /// End of the span.
    pub to_s: Option<f64>,
    /// Table step.
    pub step_s: f64,
    /// The segments in travel order.
    pub segment: Vec<SegmentConfig>,
}

impl Default for RouteConfig {
    fn default() -> Self {
        Self {
            name: None,
            head_speed_m_s: 1.0,
            start: [0.0, 0.0],
            heading_deg: 0.0,
            clock_segment: 1,
            max_handle_speed_m_s: 2.0,
            from_s: None,
            to_s: None,
            step_s: 1.0,
            segment: Vec::new(),
        }
    }
}

/// One `[[route.segment]]`: `kind` and the keys of that kind.
#[derive(Clone, Debug, Default, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentConfig {
    /// `spiral_in`, `s_turn`, `spiral_out`, `line` or `arc`.
    pub kind: String,
    /// Spiral pitch (`spiral_in`).
    pub pitch_m: Option<f64>,
    /// Start radius (`spiral_in`).
    pub from_r_m: Option<f64>,
    /// End radius (`spiral_in`, `spiral_out`).
    pub to_r_m: Option<f64>,
    /// `left` or `right` (`spiral_in`, `arc`).
    pub turn: Option<String>,
    /// Centre (`spiral_in`, first segment only).
    pub centre: Option<[f64; 2]>,
    /// Polar angle of the start about the centre (`spiral_in`, first segment only).
    pub start_deg: Option<f64>,
    /// First arc radius over second (`s_turn`).
    pub ratio: Option<f64>,
    /// Length (`line`).
    pub length_m: Option<f64>,
    /// Radius (`arc`).
    pub radius_m: Option<f64>,
    /// Angle turned, degrees (`arc`).
    pub angle_deg: Option<f64>,
}

fn key_error(n: usize, field: &str, reason: impl Into<String>) -> ConfigError {
    ConfigError::Value {
        key: format!("route.segment[{n}].{field}"),
        reason: reason.into(),
    }
}

fn route_error(e: RouteError) -> ConfigError {
    match e.segment {
        Some(k) => key_error(k + 1, e.field, e.reason),
        None => ConfigError::Value {
            key: format!("route.{}", e.field),
            reason: e.reason,
        },
    }
}

impl SegmentConfig {
    /// The keys given, by name.
    fn given(&self) -> [(&'static str, bool); 10] {
        [
            ("pitch_m", self.pitch_m.is_some()),
            ("from_r_m", self.from_r_m.is_some()),
            ("to_r_m", self.to_r_m.is_some()),
            ("turn", self.turn.is_some()),
            ("centre", self.centre.is_some()),
            ("start_deg", self.start_deg.is_some()),
            ("ratio", self.ratio.is_some()),
            ("length_m", self.length_m.is_some()),
            ("radius_m", self.radius_m.is_some()),
            ("angle_deg", self.angle_deg.is_some()),
        ]
    }

    /// The shape, checking that the kind is known, its required keys are there and no key of
    /// another kind is.
    fn shape(&self, n: usize) -> Result<SegmentShape, ConfigError> {
        let (allowed, required): (&[&str], &[&str]) = match self.kind.as_str() {
            "spiral_in" => (
                &[
                    "pitch_m",
                    "from_r_m",
                    "to_r_m",
                    "turn",
                    "centre",
                    "start_deg",
                ],
                &["pitch_m", "from_r_m", "to_r_m"],
            ),
            "s_turn" => (&["ratio"], &[]),
            "spiral_out" => (&["to_r_m"], &["to_r_m"]),
            "line" => (&["length_m"], &["length_m"]),
            "arc" => (
                &["radius_m", "angle_deg", "turn"],
                &["radius_m", "angle_deg"],
            ),
            other => {
                return Err(key_error(
                    n,
                    "kind",
                    format!(
                        "unknown kind {other:?}; expected spiral_in, s_turn, spiral_out, line or arc"
                    ),
                ));
            }
        };
        for (key, present) in self.given() {
            if present && !allowed.contains(&key) {
                return Err(key_error(
                    n,
                    key,
                    format!("is not a key of a {} segment", self.kind),
                ));
            }
        }
        for key in required {
            if !self.given().iter().any(|(k, p)| k == key && *p) {
                return Err(key_error(
                    n,
                    key,
                    format!("a {} segment needs it", self.kind),
                ));
            }
        }
        let turn = |default: TurnSense| -> Result<TurnSense, ConfigError> {
            match self.turn.as_deref() {
                None => Ok(default),
                Some("left") => Ok(TurnSense::Left),
                Some("right") => Ok(TurnSense::Right),
                Some(other) => Err(key_error(
                    n,
                    "turn",
                    format!("must be \"left\" or \"right\", got {other:?}"),
                )),
            }
        };
        let v = |x: Option<f64>| x.unwrap_or(f64::NAN);
        Ok(match self.kind.as_str() {
            "spiral_in" => SegmentShape::SpiralIn {
                pitch_m: v(self.pitch_m),
                from_r_m: v(self.from_r_m),
                to_r_m: v(self.to_r_m),
                turn: turn(TurnSense::Right)?,
                centre_m: self.centre.map(DVec2::from),
                start_deg: self.start_deg,
            },
            "s_turn" => SegmentShape::STurn {
                ratio: self.ratio.unwrap_or(2.0),
            },
            "spiral_out" => SegmentShape::SpiralOut {
                to_r_m: v(self.to_r_m),
            },
            "line" => SegmentShape::Line {
                length_m: v(self.length_m),
            },
            _ => SegmentShape::Arc {
                radius_m: v(self.radius_m),
                angle_deg: v(self.angle_deg),
                turn: turn(TurnSense::Left)?,
            },
        })
    }
}

impl RouteConfig {
    /// The route description.
    pub fn description(&self) -> Result<RouteDescription, ConfigError> {
        let segments = self
            .segment
            .iter()
            .enumerate()
            .map(|(k, s)| s.shape(k + 1))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(RouteDescription {
            start_m: DVec2::from(self.start),
            heading_deg: self.heading_deg,
            segments,
        })
    }
}

impl Config {
    /// The route table in force: the configured `[route]`, or the contest route of question 4
    /// built from `[turn]` (its pitch, radius, ratio, head speed and limit; 10 turns out).
    pub fn route_config(&self) -> RouteConfig {
        if let Some(r) = &self.route {
            return r.clone();
        }
        let t = &self.turn;
        let far = 10.0 * t.pitch_m;
        let seg = |kind: &str| SegmentConfig {
            kind: kind.into(),
            ..SegmentConfig::default()
        };
        RouteConfig {
            name: Some("contest route of question 4".into()),
            head_speed_m_s: t.head_speed_m_s,
            clock_segment: 2,
            max_handle_speed_m_s: t.max_handle_speed_m_s,
            step_s: t.step_s,
            segment: vec![
                SegmentConfig {
                    pitch_m: Some(t.pitch_m),
                    from_r_m: Some(far),
                    to_r_m: Some(t.radius_m),
                    turn: Some("right".into()),
                    ..seg("spiral_in")
                },
                SegmentConfig {
                    ratio: Some(t.ratio),
                    ..seg("s_turn")
                },
                SegmentConfig {
                    to_r_m: Some(far),
                    ..seg("spiral_out")
                },
            ],
            ..RouteConfig::default()
        }
    }

    /// The segments of the route in force as described, with the route segments each became.
    pub fn described_segments(&self) -> Result<Vec<dragon_core::DescribedSegment>, ConfigError> {
        let (_, described) = self
            .route_config()
            .description()?
            .build_described()
            .map_err(route_error)?;
        Ok(described)
    }

    /// The dragon performing the route in force, every key checked.
    pub fn performance(&self) -> Result<Performance, ConfigError> {
        let r = self.route_config();
        let dragon = self.dragon()?;
        let bad = |key: &str, reason: String| ConfigError::Value {
            key: format!("route.{key}"),
            reason,
        };
        if r.segment.is_empty() {
            return Err(bad(
                "segment",
                "a route needs at least one [[route.segment]]".into(),
            ));
        }
        for (key, v) in [
            ("head_speed_m_s", r.head_speed_m_s),
            ("max_handle_speed_m_s", r.max_handle_speed_m_s),
            ("step_s", r.step_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(
                    key,
                    format!("must be a finite positive number, got {v}"),
                ));
            }
        }
        if !(1..=r.segment.len() as i64).contains(&r.clock_segment) {
            return Err(bad(
                "clock_segment",
                format!(
                    "must be a segment number from 1 to {}, got {}",
                    r.segment.len(),
                    r.clock_segment
                ),
            ));
        }
        for (key, v) in [("from_s", r.from_s), ("to_s", r.to_s)] {
            if let Some(v) = v
                && !v.is_finite()
            {
                return Err(bad(key, format!("must be a finite time, got {v}")));
            }
        }
        let (route, firsts) = r.description()?.build_indexed().map_err(route_error)?;
        let mut p = Performance {
            route,
            dragon,
            head_speed_m_s: r.head_speed_m_s,
            clock_segment: firsts[(r.clock_segment - 1) as usize],
            max_handle_speed_m_s: r.max_handle_speed_m_s,
            span_s: None,
        };
        if r.from_s.is_some() || r.to_s.is_some() {
            let (from, to) = p.span_s().map_err(|e| bad("to_s", e.to_string()))?;
            let span = (r.from_s.unwrap_or(from), r.to_s.unwrap_or(to));
            if span.1 <= span.0 {
                return Err(bad(
                    "to_s",
                    format!("must be after route.from_s ({}), got {}", span.0, span.1),
                ));
            }
            p.span_s = Some(span);
        }
        Ok(p)
    }
}
