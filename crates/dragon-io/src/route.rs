//! The `[route]` table of the configuration: a route description in TOML, and the dragon's
//! performance on it. Only this module knows the route's keys; the core's errors name a
//! segment and a field, and are mapped here to `route.segment[N].field` (N from 1, as
//! `clock_segment` counts).

use dragon_core::DVec2;
use dragon_core::solve::perform::{Performance, head_sigma_with_handle_at};
use dragon_core::{Dragon, RouteDescription, RouteError, SegmentShape};
use serde::{Deserialize, Serialize};

use crate::error::{ConfigError, Wanted};
use crate::limits::{
    CONTEST_TRAVEL_M, HEAD_SPEED_RANGE_M_S, MAX_COORDINATE_M, MAX_LENGTH_M, MAX_PERFORM_HANDLE_M,
    MAX_SEGMENTS, MIN_ARC_FRACTION_OF_BENCH, RATIO_RANGE, short, short_count,
};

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
    /// Where the dragon stands when the span starts.
    #[serde(skip_serializing_if = "Placement::is_line_up")]
    pub start_at: Placement,
    /// Where it stands when the span ends.
    #[serde(skip_serializing_if = "Placement::is_line_up")]
    pub end_at: Placement,
    /// The segments in travel order.
    pub segment: Vec<SegmentTable>,
}

/// Where the dragon stands at one end of the span.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Placement {
    /// Lined up on the straight behind the route's start (at the start) or beyond its end
    /// (at the end): the span runs from the head at the start until the tail's rear handle
    /// reaches the end.
    #[default]
    LineUp,
    /// Wholly on the route: the span starts with the tail's rear handle at the route's start
    /// and ends with the head at its end.
    OnRoute,
    /// Through the venue's door: lined up outside the hall on the straight behind the route's
    /// start (or beyond its end), which must lie in the door and lead across its wall; the
    /// door's wall is open across the doorway while the dragon passes through it.
    Entrance,
}

impl Placement {
    /// Whether it is the default, [`Placement::LineUp`].
    pub fn is_line_up(&self) -> bool {
        *self == Self::LineUp
    }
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
            start_at: Placement::LineUp,
            end_at: Placement::LineUp,
            segment: Vec::new(),
        }
    }
}

/// One `[[route.segment]]` as written: a table whose `kind` names a [`SegmentShape`] variant
/// and whose other keys are that variant's fields. It is read into the shape when the route
/// is described, so a fault is named `route.segment[N].field`; the kinds and their keys are
/// declared once, by the shape's own deserialisation.
pub type SegmentTable = toml::Table;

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

/// The key of a segment table whose value cannot be what its kind takes: a number where a
/// number is wanted, `left`/`right` for `turn`, a point `[x, y]` for `centre`.
fn misfit_key(table: &SegmentTable) -> Option<String> {
    use toml::Value as V;
    table
        .iter()
        .find(|(key, value)| match key.as_str() {
            "kind" | "turn" => !matches!(value, V::String(_)),
            "centre" => !matches!(value, V::Array(a) if a.len() == 2
                && a.iter().all(|x| matches!(x, V::Float(_) | V::Integer(_)))),
            _ => !matches!(value, V::Float(_) | V::Integer(_)),
        })
        .map(|(key, _)| key.clone())
}

/// `an arc segment`, `a line segment`, `an s_turn segment`: the kind with its article.
fn a_segment_of(kind: &str) -> String {
    let article = if kind.starts_with(['a', 'e', 'i', 'o', 'u']) || kind.starts_with("s_") {
        "an"
    } else {
        "a"
    };
    format!("{article} {kind} segment")
}

/// The shape of segment `n` (from 1), or the key at fault and why, in the route's words.
fn shape_of(n: usize, table: &SegmentTable) -> Result<SegmentShape, ConfigError> {
    let kind = table.get("kind").and_then(toml::Value::as_str);
    serde_path_to_error::deserialize(toml::Value::Table(table.clone())).map_err(|e| {
        let message = e.inner().to_string();
        let quoted = |m: &str| m.split('`').nth(1).unwrap_or_default().to_string();
        let kind_name = kind.unwrap_or("segment");
        // The tag's variant reads its fields from a buffer, so a path names the field only
        // sometimes; otherwise the misfit value does.
        let field = match e.path().to_string() {
            path if path != "." => path,
            _ => misfit_key(table).unwrap_or_else(|| "kind".into()),
        };
        let shown = |key: &str| table.get(key).map_or_else(String::new, ToString::to_string);
        if message.starts_with("missing field `kind`") {
            key_error(n, "kind", format!("a segment needs a kind: {KINDS}"))
        } else if message.starts_with("unknown variant") && kind == Some(&*quoted(&message)) {
            key_error(
                n,
                "kind",
                format!("unknown kind {:?}; expected {KINDS}", quoted(&message)),
            )
        } else if message.starts_with("missing field") {
            key_error(
                n,
                &quoted(&message),
                format!("{} needs it", a_segment_of(kind_name)),
            )
        } else if let Some((typed, known)) = crate::suggest::from_serde_message(&message) {
            key_error(
                n,
                typed,
                crate::suggest::unknown_key(typed, &known, &a_segment_of(kind_name)),
            )
        } else if field == "turn" || message.starts_with("unknown variant") {
            key_error(
                n,
                "turn",
                format!("must be \"left\" or \"right\", got {}", shown("turn")),
            )
        } else if field == "kind" {
            key_error(
                n,
                "kind",
                format!("must be one of {KINDS}, got {}", shown("kind")),
            )
        } else if field == "centre" {
            key_error(
                n,
                "centre",
                format!("must be a point [x, y] in metres, got {}", shown("centre")),
            )
        } else {
            ConfigError::WrongType {
                key: format!("route.segment[{n}].{field}"),
                wants: Wanted::Number,
                holds: shown(&field),
                at: None,
            }
        }
    })
}

/// A segment shape as the table a description writes.
pub fn table_of(shape: &SegmentShape) -> SegmentTable {
    match toml::Value::try_from(shape) {
        Ok(toml::Value::Table(table)) => table,
        _ => unreachable!("a segment shape serialises to a table"),
    }
}

/// A size past what the solvers finish in reasonable time: a length of more than
/// [`MAX_LENGTH_M`], a ratio outside [`RATIO_RANGE`], a centre farther than
/// [`MAX_COORDINATE_M`]. The core checks signs and finiteness with its own words.
fn limit_shape(n: usize, shape: &SegmentShape) -> Result<(), ConfigError> {
    let at_most = |field: &str, v: f64| {
        if v > MAX_LENGTH_M {
            Err(key_error(
                n,
                field,
                format!(
                    "must be at most {} m, got {}",
                    short(MAX_LENGTH_M),
                    short(v)
                ),
            ))
        } else {
            Ok(())
        }
    };
    for (field, v) in shape.lengths_m() {
        at_most(field, v)?;
    }
    if let SegmentShape::SpiralIn {
        centre_m: Some(c), ..
    } = *shape
    {
        near_origin(&format!("route.segment[{n}].centre"), c)?;
    }
    if let SegmentShape::STurn { ratio } = *shape {
        let (lo, hi) = RATIO_RANGE;
        if !(lo..=hi).contains(&ratio) && !ratio.is_nan() && ratio > 0.0 {
            return Err(key_error(
                n,
                "ratio",
                format!(
                    "must be between {} and {}, as turn.ratio, got {}",
                    short(lo),
                    short(hi),
                    short(ratio)
                ),
            ));
        }
    }
    Ok(())
}

/// A point of the route within [`MAX_COORDINATE_M`] of the origin, where f64 positions hold
/// the precision the answers need.
fn near_origin(key: &str, p: DVec2) -> Result<(), ConfigError> {
    if p.is_finite() && p.abs().max_element() > MAX_COORDINATE_M {
        return Err(ConfigError::Value {
            key: key.into(),
            reason: format!(
                "[{}, {}] is farther than {} m from the origin, past the precision of the answers; place the route near the origin",
                short(p.x),
                short(p.y),
                short(MAX_COORDINATE_M)
            ),
        });
    }
    Ok(())
}

impl RouteConfig {
    /// The route description, every segment within the documented limits.
    pub fn description(&self) -> Result<RouteDescription, ConfigError> {
        if self.segment.len() > MAX_SEGMENTS {
            return Err(ConfigError::Value {
                key: "route.segment".into(),
                reason: format!(
                    "{} segments; a route has at most {MAX_SEGMENTS}",
                    self.segment.len()
                ),
            });
        }
        near_origin("route.start", DVec2::from(self.start))?;
        let segments = self
            .segment
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let shape = shape_of(k + 1, s)?;
                limit_shape(k + 1, &shape)?;
                Ok(shape)
            })
            .collect::<Result<Vec<_>, ConfigError>>()?;
        Ok(RouteDescription {
            start_m: DVec2::from(self.start),
            heading_deg: self.heading_deg,
            segments,
        })
    }

    /// The segments of this route as described, with the route segments each became.
    pub(crate) fn described_segments(
        &self,
    ) -> Result<Vec<dragon_core::DescribedSegment>, ConfigError> {
        let (_, described) = self.description()?.build_described().map_err(route_error)?;
        Ok(described)
    }

    /// `dragon` performing this route, every key checked. `from_turn`: the route is the
    /// contest route built from `[turn]`, whose segments' keys are the turn keys they came from.
    pub(crate) fn performance(
        &self,
        dragon: Dragon,
        from_turn: bool,
    ) -> Result<Performance, ConfigError> {
        let r = self;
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
        ] {
            let (lo, hi) = HEAD_SPEED_RANGE_M_S;
            if !(v.is_finite() && (lo..=hi).contains(&v)) {
                return Err(bad(
                    key,
                    format!(
                        "must be between {} and {} m/s, got {}",
                        short(lo),
                        short(hi),
                        short(v)
                    ),
                ));
            }
        }
        if !(r.step_s.is_finite() && r.step_s > 0.0) {
            return Err(bad(
                "step_s",
                format!("must be a finite positive number, got {}", short(r.step_s)),
            ));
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
                return Err(bad(key, format!("must be a finite time, got {}", short(v))));
            }
        }
        let (route, described) = r.description()?.build_described().map_err(route_error)?;
        followable(&route, &described, &dragon, from_turn)?;
        let firsts: Vec<usize> = described.iter().map(|d| d.first).collect();
        let mut p = Performance {
            route,
            dragon,
            head_speed_m_s: r.head_speed_m_s,
            clock_segment: firsts[(r.clock_segment - 1) as usize],
            max_handle_speed_m_s: r.max_handle_speed_m_s,
            span_s: None,
        };
        let on_route = r.start_at == Placement::OnRoute || r.end_at == Placement::OnRoute;
        if r.from_s.is_some() || r.to_s.is_some() || on_route {
            let (mut from, mut to) = p.span_s().map_err(|e| bad("to_s", e.to_string()))?;
            let motion = p.motion();
            if r.start_at == Placement::OnRoute {
                let tail = p.dragon.handles() - 1;
                let head = head_sigma_with_handle_at(
                    &p.route,
                    &p.dragon,
                    tail,
                    p.route.sigma_start_m(),
                )
                .ok_or_else(|| {
                    bad(
                        "start_at",
                        "the whole dragon cannot stand on this route: it is shorter than the dragon".into(),
                    )
                })?;
                from = motion.time_at_sigma_s(head);
            }
            if r.end_at == Placement::OnRoute {
                to = motion.time_at_sigma_s(p.route.sigma_end_m());
            }
            if on_route && r.from_s.is_none() && r.to_s.is_none() && to <= from {
                return Err(bad(
                    "start_at",
                    format!(
                        "\"on-route\" needs a route longer than the dragon: the tail reaches the route's start at t = {}, the head its end at t = {}",
                        short(from),
                        short(to)
                    ),
                ));
            }
            let span = (r.from_s.unwrap_or(from), r.to_s.unwrap_or(to));
            if span.1 <= span.0 {
                return Err(bad(
                    "to_s",
                    format!(
                        "must be after route.from_s ({}), got {}",
                        short(span.0),
                        short(span.1)
                    ),
                ));
            }
            p.span_s = Some(span);
        }
        self.performance_work(&p, &described, from_turn)?;
        Ok(p)
    }

    /// Refuse a performance whose analysis is estimated past [`MAX_PERFORM_HANDLE_M`], naming the
    /// key that makes it so large: the dragon's size, or the longest segment, or the span.
    fn performance_work(
        &self,
        p: &Performance,
        described: &[dragon_core::DescribedSegment],
        from_turn: bool,
    ) -> Result<(), ConfigError> {
        let work = p.work_estimate().map_err(|e| ConfigError::Value {
            key: "route".into(),
            reason: e.to_string(),
        })?;
        if work.handle_m() <= MAX_PERFORM_HANDLE_M {
            return Ok(());
        }
        let r = self;
        let handles = p.dragon.handles() as f64;
        // Which factor is past its share: the dragon (against the contest's 224 handles) or
        // the way the head travels (against the contest route's length).
        let contest_handles = dragon_core::Dragon::CONTEST.handles() as f64;
        let key = if handles / contest_handles > work.head_travel_m / CONTEST_TRAVEL_M {
            "dragon.benches".to_string()
        } else if r.from_s.is_some() || r.to_s.is_some() {
            if r.to_s.is_some() {
                "route.to_s"
            } else {
                "route.from_s"
            }
            .to_string()
        } else {
            let longest = described
                .iter()
                .enumerate()
                .map(|(k, d)| {
                    let len: f64 = (d.first..d.first + d.count)
                        .map(|i| p.route.segment_end_m(i) - p.route.segment_start_m(i))
                        .sum();
                    (k, d.kind, len)
                })
                .max_by(|a, b| a.2.total_cmp(&b.2));
            match longest {
                Some((k, kind, _)) => segment_key(
                    from_turn,
                    k + 1,
                    match kind {
                        "line" => "length_m",
                        "arc" => "radius_m",
                        "s_turn" => "ratio",
                        "spiral_out" => "to_r_m",
                        _ => "from_r_m",
                    },
                ),
                None => "route".to_string(),
            }
        };
        Err(ConfigError::Value {
            key,
            reason: format!(
                "the analysis needs about {} handle-metres ({} m of head travel × {} handles); at most {} are computed",
                short_count(work.handle_m()),
                short_count(work.head_travel_m),
                handles,
                short_count(MAX_PERFORM_HANDLE_M)
            ),
        })
    }
}

/// The key of described segment `n` (from 1) and field: the route's own, or, on the contest
/// route built from `[turn]` (`from_turn`), the turn key it came from.
fn segment_key(from_turn: bool, n: usize, field: &str) -> String {
    match (from_turn, n, field) {
        (true, 1, "pitch_m") => "turn.pitch_m".into(),
        (true, 1, "to_r_m") => "turn.radius_m".into(),
        (true, 2, "ratio") => "turn.ratio".into(),
        _ => format!("route.segment[{n}].{field}"),
    }
}

/// Refuse a route with an arc far smaller than a bench ([`MIN_ARC_FRACTION_OF_BENCH`] of
/// the shortest handle spacing): the chain cannot follow it, and the searches for where
/// it jumps would shrink their steps without end.
fn followable(
    route: &dragon_core::Route,
    described: &[dragon_core::DescribedSegment],
    dragon: &Dragon,
    from_turn: bool,
) -> Result<(), ConfigError> {
    let spacing_m = dragon.spacing_m(0).min(dragon.spacing_m(1));
    let smallest_m = MIN_ARC_FRACTION_OF_BENCH * spacing_m;
    for (k, d) in described.iter().enumerate() {
        let arcs = route.segments()[d.first..d.first + d.count]
            .iter()
            .filter_map(|s| match s {
                dragon_core::Segment::Arc(a) => Some(a.arc.radius_m),
                _ => None,
            });
        if let Some(radius_m) = arcs.reduce(f64::min)
            && radius_m < smallest_m
        {
            let field = if d.kind == "s_turn" {
                "ratio"
            } else {
                "radius_m"
            };
            return Err(ConfigError::Value {
                key: segment_key(from_turn, k + 1, field),
                reason: format!(
                    "gives an arc of radius {} m, far smaller than a bench ({} m between handles): the chain cannot follow it; an arc needs a radius of at least {} m",
                    short(radius_m),
                    short(spacing_m),
                    short(smallest_m)
                ),
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use dragon_core::TurnSense;

    /// One shape of every kind the description declares.
    fn every_kind() -> Vec<SegmentShape> {
        vec![
            SegmentShape::SpiralIn {
                pitch_m: 1.7,
                from_r_m: 9.0,
                to_r_m: 4.5,
                turn: TurnSense::Left,
                centre_m: Some(DVec2::new(1.0, -2.0)),
                start_deg: Some(30.0),
            },
            SegmentShape::STurn { ratio: 1.5 },
            SegmentShape::SpiralOut { to_r_m: 8.0 },
            SegmentShape::Line { length_m: 3.0 },
            SegmentShape::Arc {
                radius_m: 2.0,
                angle_deg: 90.0,
                turn: TurnSense::Right,
            },
        ]
    }

    #[test]
    fn every_kind_reads_back_from_the_table_it_writes() {
        for (k, shape) in every_kind().iter().enumerate() {
            let table = table_of(shape);
            assert_eq!(table["kind"].as_str(), Some(shape.kind_name()));
            assert_eq!(shape_of(k + 1, &table).unwrap(), *shape);
        }
    }

    #[test]
    fn faults_name_the_segment_and_its_key() {
        let cases = [
            (
                "kind = \"zigzag\"",
                "route.segment[3].kind",
                "unknown kind \"zigzag\"",
            ),
            ("length_m = 1.0", "route.segment[3].kind", "needs a kind"),
            (
                "kind = \"line\"",
                "route.segment[3].length_m",
                "a line segment needs it",
            ),
            (
                "kind = \"line\"\nlength_m = 1.0\nradius_m = 2.0",
                "route.segment[3].radius_m",
                "unknown key of a line segment, which takes `length_m`",
            ),
            (
                "kind = \"arc\"\nradius = 2.0\nangle_deg = 90.0",
                "route.segment[3].radius",
                "unknown key of an arc segment; did you mean `radius_m`?",
            ),
            (
                "kind = \"s_turn\"\nratio_m = 2.0",
                "route.segment[3].ratio_m",
                "unknown key of an s_turn segment; did you mean `ratio`?",
            ),
            (
                "kind = \"arc\"\nradius_m = \"big\"\nangle_deg = 90.0",
                "route.segment[3].radius_m",
                "must be a number, got \"big\"",
            ),
            (
                "kind = \"arc\"\nradius_m = 2.0\nangle_deg = 90.0\nturn = \"up\"",
                "route.segment[3].turn",
                "must be \"left\" or \"right\", got \"up\"",
            ),
            (
                "kind = \"spiral_in\"\npitch_m = 1.0\nfrom_r_m = 5.0\nto_r_m = 3.0\ncentre = [1.0, 2.0, 3.0]",
                "route.segment[3].centre",
                "must be a point [x, y]",
            ),
        ];
        for (text, key, why) in cases {
            let table: SegmentTable = toml::from_str(text).unwrap();
            match shape_of(3, &table) {
                Err(e @ (ConfigError::Value { .. } | ConfigError::WrongType { .. })) => {
                    let line = e.to_string();
                    assert!(line.starts_with(&format!("{key}: ")), "{text}: {line}");
                    assert!(line.contains(why), "{text}: {line}");
                }
                other => panic!("{text}: {other:?}"),
            }
        }
    }
}
