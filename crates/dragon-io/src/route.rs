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
    pub segment: Vec<SegmentTable>,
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

/// One `[[route.segment]]` as written: a table whose `kind` names a [`SegmentShape`] variant
/// and whose other keys are that variant's fields. It is read into the shape when the route
/// is described, so a fault is named `route.segment[N].field`; the kinds and their keys are
/// declared once, by the shape's own deserialisation.
pub type SegmentTable = serde_json::Map<String, serde_json::Value>;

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

/// The segment kinds, as a description names them.
const KINDS: &str = "spiral_in, s_turn, spiral_out, line or arc";

/// The shape of segment `n` (from 1), or the key at fault and why, in the route's words.
fn shape_of(n: usize, table: &SegmentTable) -> Result<SegmentShape, ConfigError> {
    let value = serde_json::Value::Object(table.clone());
    let kind = table.get("kind").and_then(serde_json::Value::as_str);
    serde_path_to_error::deserialize(&value).map_err(|e| {
        let field = e.path().to_string();
        let message = e.inner().to_string();
        let quoted = |m: &str| m.split('`').nth(1).unwrap_or_default().to_string();
        let kind_name = kind.unwrap_or("segment");
        if message.starts_with("missing field `kind`") {
            key_error(n, "kind", format!("a segment needs a kind: {KINDS}"))
        } else if message.starts_with("unknown variant") && kind.is_some() && field == "." {
            key_error(
                n,
                "kind",
                format!("unknown kind {:?}; expected {KINDS}", quoted(&message)),
            )
        } else if message.starts_with("missing field") {
            key_error(
                n,
                &quoted(&message),
                format!("a {kind_name} segment needs it"),
            )
        } else if message.starts_with("unknown field") {
            key_error(
                n,
                &quoted(&message),
                format!("is not a key of a {kind_name} segment"),
            )
        } else if field == "turn" {
            let got = table
                .get("turn")
                .map_or_else(String::new, |v| v.to_string());
            key_error(
                n,
                "turn",
                format!("must be \"left\" or \"right\", got {got}"),
            )
        } else if field == "kind" || field == "." {
            key_error(n, "kind", format!("must be one of {KINDS}"))
        } else {
            let got = table
                .get(&field)
                .map_or_else(String::new, |v| v.to_string());
            let wanted = if field == "centre" {
                "a point [x, y] in metres"
            } else {
                "a number"
            };
            key_error(n, &field, format!("must be {wanted}, got {got}"))
        }
    })
}

/// A segment shape as the table a description writes.
fn table_of(shape: &SegmentShape) -> SegmentTable {
    match serde_json::to_value(shape) {
        Ok(serde_json::Value::Object(table)) => table,
        _ => unreachable!("a segment shape serialises to a table"),
    }
}

impl RouteConfig {
    /// The route description.
    pub fn description(&self) -> Result<RouteDescription, ConfigError> {
        let segments = self
            .segment
            .iter()
            .enumerate()
            .map(|(k, s)| shape_of(k + 1, s))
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
        RouteConfig {
            name: Some("contest route of question 4".into()),
            head_speed_m_s: t.head_speed_m_s,
            clock_segment: 2,
            max_handle_speed_m_s: t.max_handle_speed_m_s,
            step_s: t.step_s,
            segment: [
                SegmentShape::SpiralIn {
                    pitch_m: t.pitch_m,
                    from_r_m: far,
                    to_r_m: t.radius_m,
                    turn: TurnSense::Right,
                    centre_m: None,
                    start_deg: None,
                },
                SegmentShape::STurn { ratio: t.ratio },
                SegmentShape::SpiralOut { to_r_m: far },
            ]
            .iter()
            .map(table_of)
            .collect(),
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
