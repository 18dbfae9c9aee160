//! A route described as a list of segment shapes in travel order, and its construction.
//!
//! Each segment starts where the one before it ends, with the same heading, so a built route
//! is continuous in position and tangent by construction. A coil-in spiral that is not the
//! first segment takes its centre from the heading; an S-turn joins the end of the coil-in
//! spiral before it to that end's point reflection through the spiral's centre (two tangent
//! arcs, [`TurnGeometry`]); a coil-out spiral after an S-turn is the reflection of that
//! coil-in spiral.
//!
//! Errors name the segment (0-based) and the field at fault ([`RouteError`]); front ends map
//! them to their own keys.

use std::f64::consts::TAU;

use glam::DVec2;

use crate::error::Role;
use crate::geometry::{Arc, Spiral};
use crate::route::{
    ArcSegment, LineSegment, Placement, Route, Segment, SegmentCurve, SpiralSegment, TurnGeometry,
};

/// Which way a segment turns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
pub enum TurnSense {
    /// Counterclockwise.
    Left,
    /// Clockwise.
    Right,
}

/// The shape of one segment. With the `serde` feature it is read from a table whose `kind`
/// names the variant (`spiral_in`, `s_turn`, `spiral_out`, `line`, `arc`), the other keys
/// being the variant's fields; a key of another kind is refused.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)
)]
pub enum SegmentShape {
    /// An Archimedean spiral r = pitch·φ/2π about its centre, coiling inwards from radius
    /// `from_r_m` to `to_r_m`.
    SpiralIn {
        /// Distance between turns.
        pitch_m: f64,
        /// Radius where the segment starts.
        from_r_m: f64,
        /// Radius where it ends, 0 ≤ `to_r_m` < `from_r_m`.
        to_r_m: f64,
        /// Sense of travel around the centre.
        #[cfg_attr(feature = "serde", serde(default = "TurnSense::right"))]
        turn: TurnSense,
        /// The centre (first segment only; later spirals take it from the heading).
        #[cfg_attr(
            feature = "serde",
            serde(rename = "centre", default, skip_serializing_if = "Option::is_none")
        )]
        centre_m: Option<DVec2>,
        /// Polar angle of the start point about the centre, in degrees (first segment only).
        #[cfg_attr(
            feature = "serde",
            serde(default, skip_serializing_if = "Option::is_none")
        )]
        start_deg: Option<f64>,
    },
    /// Two tangent arcs from the end of the coil-in spiral before it to the point reflection
    /// of that end through the spiral's centre.
    STurn {
        /// First arc's radius over the second's.
        #[cfg_attr(feature = "serde", serde(default = "default_s_turn_ratio"))]
        ratio: f64,
    },
    /// The point reflection of the coil-in spiral before the S-turn before it, coiling out
    /// to radius `to_r_m`.
    SpiralOut {
        /// Radius where it ends.
        to_r_m: f64,
    },
    /// A straight line.
    Line {
        /// Its length.
        length_m: f64,
    },
    /// A circular arc.
    Arc {
        /// Its radius.
        radius_m: f64,
        /// How far it turns, in degrees (> 0; 360 is a full circle).
        angle_deg: f64,
        /// Which way.
        #[cfg_attr(feature = "serde", serde(default = "TurnSense::left"))]
        turn: TurnSense,
    },
    /// A straight line under a name of its own, built only for the tests: it checks that a
    /// new kind is read by the description's parser and needs only its arms in this file.
    #[cfg(test)]
    Probe {
        /// Its length.
        length_m: f64,
    },
}

impl TurnSense {
    /// Counterclockwise, the default of an arc.
    pub fn left() -> Self {
        Self::Left
    }

    /// Clockwise, the default of a coil-in spiral.
    pub fn right() -> Self {
        Self::Right
    }
}

/// The radius ratio of an S-turn that does not give one, the contest's.
#[cfg(feature = "serde")]
fn default_s_turn_ratio() -> f64 {
    2.0
}

impl SegmentShape {
    /// The kind's name in the route description.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Self::SpiralIn { .. } => "spiral_in",
            Self::STurn { .. } => "s_turn",
            Self::SpiralOut { .. } => "spiral_out",
            Self::Line { .. } => "line",
            Self::Arc { .. } => "arc",
            #[cfg(test)]
            Self::Probe { .. } => "probe",
        }
    }

    /// The same shape with every length times `factor` (angles, senses and ratios kept): the
    /// route it describes is the original scaled about the origin, when its start and a first
    /// spiral's centre are scaled alike.
    pub fn scaled(&self, factor: f64) -> Self {
        let mut s = *self;
        match &mut s {
            Self::SpiralIn {
                pitch_m,
                from_r_m,
                to_r_m,
                centre_m,
                ..
            } => {
                *pitch_m *= factor;
                *from_r_m *= factor;
                *to_r_m *= factor;
                if let Some(c) = centre_m {
                    *c *= factor;
                }
            }
            Self::STurn { .. } => {}
            Self::SpiralOut { to_r_m } => *to_r_m *= factor,
            Self::Line { length_m } => *length_m *= factor,
            Self::Arc { radius_m, .. } => *radius_m *= factor,
            #[cfg(test)]
            Self::Probe { length_m } => *length_m *= factor,
        }
        s
    }

    /// The kind's lengths, by field name, for a reader that bounds every length it is given.
    pub fn lengths_m(&self) -> Vec<(&'static str, f64)> {
        match *self {
            Self::SpiralIn {
                pitch_m,
                from_r_m,
                to_r_m,
                ..
            } => vec![
                ("pitch_m", pitch_m),
                ("from_r_m", from_r_m),
                ("to_r_m", to_r_m),
            ],
            Self::STurn { .. } => Vec::new(),
            Self::SpiralOut { to_r_m } => vec![("to_r_m", to_r_m)],
            Self::Line { length_m } => vec![("length_m", length_m)],
            Self::Arc { radius_m, .. } => vec![("radius_m", radius_m)],
            #[cfg(test)]
            Self::Probe { length_m } => vec![("length_m", length_m)],
        }
    }
}

/// A route description: where it starts and its segments.
#[derive(Clone, Debug, PartialEq)]
pub struct RouteDescription {
    /// The head's start, when the first segment is not a spiral.
    pub start_m: DVec2,
    /// Direction of travel at the start, in degrees counterclockwise from +x, when the first
    /// segment is not a spiral.
    pub heading_deg: f64,
    /// The segments in travel order.
    pub segments: Vec<SegmentShape>,
}

/// A segment of a description and the route segments it became.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DescribedSegment {
    /// Its kind in the description.
    pub kind: &'static str,
    /// The first route segment it became.
    pub first: usize,
    /// How many (two for an S-turn, one otherwise).
    pub count: usize,
}

/// Why a route description cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub struct RouteError {
    /// The segment at fault (0-based), or `None` for the route as a whole.
    pub segment: Option<usize>,
    /// The field at fault, as named in the description (`radius_m`, `kind`, ...).
    pub field: &'static str,
    /// Why.
    pub reason: String,
}

impl RouteError {
    fn at(segment: usize, field: &'static str, reason: impl Into<String>) -> Self {
        Self {
            segment: Some(segment),
            field,
            reason: reason.into(),
        }
    }
}

impl std::fmt::Display for RouteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.segment {
            Some(k) => write!(f, "segment {} {}: {}", k + 1, self.field, self.reason),
            None => write!(f, "{}: {}", self.field, self.reason),
        }
    }
}

impl std::error::Error for RouteError {}

fn positive(k: usize, field: &'static str, v: f64) -> Result<f64, RouteError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(RouteError::at(
            k,
            field,
            format!("must be a finite positive number, got {v}"),
        ))
    }
}

/// The segments built so far and where the route stands.
struct Builder {
    segments: Vec<Segment>,
    end_m: DVec2,
    heading: DVec2,
    /// The last coil-in spiral, for an S-turn right after it.
    last_spiral_in: Option<SpiralSegment>,
    /// The coil-in spiral an S-turn just joined to its reflection, for a coil-out after it.
    turned_spiral: Option<SpiralSegment>,
}

impl Builder {
    fn push(&mut self, segment: Segment) {
        let f = segment.frame(segment.end_param());
        self.end_m = f.position;
        self.heading = f.tangent;
        self.segments.push(segment);
    }
}

impl RouteDescription {
    /// The contest route of question 4: pitch 1.7 m from radius 17 m on the +x axis, the
    /// S-turn on the 4.5 m circle with ratio 2, and the coil-out to 17 m.
    pub fn contest() -> Self {
        Self {
            start_m: DVec2::ZERO,
            heading_deg: 0.0,
            segments: vec![
                SegmentShape::SpiralIn {
                    pitch_m: 1.7,
                    from_r_m: 17.0,
                    to_r_m: 4.5,
                    turn: TurnSense::Right,
                    centre_m: None,
                    start_deg: None,
                },
                SegmentShape::STurn { ratio: 2.0 },
                SegmentShape::SpiralOut { to_r_m: 17.0 },
            ],
        }
    }

    /// Build the route, σ = 0 at its start.
    pub fn build(&self) -> Result<Route, RouteError> {
        self.build_indexed().map(|(route, _)| route)
    }

    /// Build the route, and give for each described segment the index of the first route
    /// segment it became (an S-turn becomes two arcs).
    pub fn build_indexed(&self) -> Result<(Route, Vec<usize>), RouteError> {
        self.build_described()
            .map(|(route, d)| (route, d.iter().map(|s| s.first).collect()))
    }

    /// Build the route, and say which route segments each described segment became.
    pub fn build_described(&self) -> Result<(Route, Vec<DescribedSegment>), RouteError> {
        if self.segments.is_empty() {
            return Err(RouteError {
                segment: None,
                field: "segment",
                reason: "a route needs at least one segment".into(),
            });
        }
        if !(self.start_m.is_finite()) {
            return Err(RouteError {
                segment: None,
                field: "start",
                reason: "must be two finite coordinates".into(),
            });
        }
        if !self.heading_deg.is_finite() {
            return Err(RouteError {
                segment: None,
                field: "heading_deg",
                reason: format!("must be a finite angle, got {}", self.heading_deg),
            });
        }
        let mut b = Builder {
            segments: Vec::with_capacity(self.segments.len()),
            end_m: self.start_m,
            heading: DVec2::from_angle(self.heading_deg.to_radians()),
            last_spiral_in: None,
            turned_spiral: None,
        };
        let mut firsts = Vec::with_capacity(self.segments.len());
        for (k, shape) in self.segments.iter().enumerate() {
            firsts.push(b.segments.len());
            let turned = b.turned_spiral.take();
            let before_spiral_in = b.last_spiral_in.take();
            match *shape {
                SegmentShape::SpiralIn {
                    pitch_m,
                    from_r_m,
                    to_r_m,
                    turn,
                    centre_m,
                    start_deg,
                } => {
                    let s = spiral_in(k, &b, pitch_m, from_r_m, to_r_m, turn, centre_m, start_deg)?;
                    b.push(Segment::Spiral(s));
                    b.last_spiral_in = Some(s);
                }
                SegmentShape::STurn { ratio } => {
                    let Some(spiral) = before_spiral_in else {
                        return Err(RouteError::at(
                            k,
                            "kind",
                            "an s_turn must follow a spiral_in",
                        ));
                    };
                    positive(k, "ratio", ratio)?;
                    let radius = spiral.radius_m(spiral.theta_end_rad);
                    if radius <= 0.0 {
                        return Err(RouteError::at(
                            k,
                            "kind",
                            "the spiral_in before it must end at a radius above 0 (to_r_m)",
                        ));
                    }
                    // Only the ratio is this segment's own; a pitch or radius fault is the
                    // spiral's before it.
                    let g = TurnGeometry::new(spiral.spiral.pitch_m, radius, ratio).map_err(
                        |e| match e.quantity.role {
                            Role::Ratio => RouteError::at(k, "ratio", e.reason),
                            _ => RouteError::at(
                                k,
                                "kind",
                                format!(
                                    "no S-turn fits the end of the spiral_in before it: {}",
                                    e.reason
                                ),
                            ),
                        },
                    )?;
                    for arc in g.arcs() {
                        b.push(Segment::Arc(ArcSegment {
                            arc: place_arc(&arc, &spiral.placement),
                        }));
                    }
                    b.turned_spiral = Some(spiral);
                }
                SegmentShape::SpiralOut { to_r_m } => {
                    let Some(spiral) = turned else {
                        return Err(RouteError::at(
                            k,
                            "kind",
                            "a spiral_out must follow an s_turn",
                        ));
                    };
                    let theta_to = spiral
                        .spiral
                        .theta_at_radius(positive(k, "to_r_m", to_r_m)?);
                    if theta_to <= spiral.theta_end_rad {
                        return Err(RouteError::at(
                            k,
                            "to_r_m",
                            format!(
                                "must be above the turn's radius ({} m), got {to_r_m}",
                                spiral.radius_m(spiral.theta_end_rad)
                            ),
                        ));
                    }
                    b.push(Segment::Spiral(SpiralSegment {
                        spiral: spiral.spiral,
                        placement: Placement::POINT_REFLECTION.then(&spiral.placement),
                        inward: false,
                        theta_start_rad: spiral.theta_end_rad,
                        theta_end_rad: theta_to,
                    }));
                }
                #[cfg(test)]
                SegmentShape::Probe { length_m } => {
                    positive(k, "length_m", length_m)?;
                    b.push(Segment::Line(LineSegment {
                        start_m: b.end_m,
                        direction: b.heading,
                        length_m,
                    }));
                }
                SegmentShape::Line { length_m } => {
                    positive(k, "length_m", length_m)?;
                    b.push(Segment::Line(LineSegment {
                        start_m: b.end_m,
                        direction: b.heading,
                        length_m,
                    }));
                }
                SegmentShape::Arc {
                    radius_m,
                    angle_deg,
                    turn,
                } => {
                    positive(k, "radius_m", radius_m)?;
                    positive(k, "angle_deg", angle_deg)?;
                    if angle_deg > 3600.0 {
                        return Err(RouteError::at(
                            k,
                            "angle_deg",
                            format!("at most 3600 (ten full circles), got {angle_deg}"),
                        ));
                    }
                    let sign = match turn {
                        TurnSense::Left => 1.0,
                        TurnSense::Right => -1.0,
                    };
                    let centre = b.end_m + sign * radius_m * b.heading.perp();
                    b.push(Segment::Arc(ArcSegment {
                        arc: Arc {
                            centre,
                            radius_m,
                            start_angle_rad: (b.end_m - centre).to_angle(),
                            sweep_rad: sign * angle_deg.to_radians(),
                        },
                    }));
                }
            }
        }
        let total = b.segments.len();
        let route = Route::from_segments(b.segments, 0.0).ok_or(RouteError {
            segment: None,
            field: "segment",
            reason: "a route needs at least one segment".into(),
        })?;
        let described = self
            .segments
            .iter()
            .zip(&firsts)
            .enumerate()
            .map(|(k, (shape, &first))| DescribedSegment {
                kind: shape.kind_name(),
                first,
                count: firsts.get(k + 1).copied().unwrap_or(total) - first,
            })
            .collect();
        Ok((route, described))
    }
}

/// An arc of a spiral's own frame, placed in the plane with the spiral.
fn place_arc(arc: &Arc, placement: &Placement) -> Arc {
    let start = DVec2::from_angle(arc.start_angle_rad);
    let reflect = if placement.reflects() { -1.0 } else { 1.0 };
    Arc {
        centre: placement.point(arc.centre),
        radius_m: arc.radius_m,
        start_angle_rad: placement.vector(start).to_angle(),
        sweep_rad: reflect * arc.sweep_rad,
    }
}

#[allow(clippy::too_many_arguments)]
fn spiral_in(
    k: usize,
    b: &Builder,
    pitch_m: f64,
    from_r_m: f64,
    to_r_m: f64,
    turn: TurnSense,
    centre_m: Option<DVec2>,
    start_deg: Option<f64>,
) -> Result<SpiralSegment, RouteError> {
    positive(k, "pitch_m", pitch_m)?;
    positive(k, "from_r_m", from_r_m)?;
    if !(to_r_m.is_finite() && to_r_m >= 0.0) {
        return Err(RouteError::at(
            k,
            "to_r_m",
            format!("must be a finite radius ≥ 0, got {to_r_m}"),
        ));
    }
    if to_r_m >= from_r_m {
        return Err(RouteError::at(
            k,
            "to_r_m",
            format!("must be below from_r_m ({from_r_m} m), got {to_r_m}"),
        ));
    }
    let spiral = Spiral::new(pitch_m);
    let (theta_start, theta_end) = (
        spiral.theta_at_radius(from_r_m),
        spiral.theta_at_radius(to_r_m),
    );
    if theta_start > 1e7 {
        return Err(RouteError::at(
            k,
            "from_r_m",
            format!(
                "gives {:.0} turns of spiral; at most 1e6 are supported",
                theta_start / TAU
            ),
        ));
    }
    // In its own frame a coil-in runs clockwise; a reflection makes it counterclockwise.
    let reflect = turn == TurnSense::Left;
    let placement = if k == 0 {
        let centre = centre_m.unwrap_or(DVec2::ZERO);
        if !centre.is_finite() {
            return Err(RouteError::at(
                k,
                "centre",
                "must be two finite coordinates",
            ));
        }
        let start = start_deg.unwrap_or(0.0);
        if !start.is_finite() {
            return Err(RouteError::at(
                k,
                "start_deg",
                format!("must be a finite angle, got {start}"),
            ));
        }
        // The start point's polar angle in the spiral's frame is θ_start (−θ_start reflected).
        let angle = if reflect {
            start.to_radians() + theta_start
        } else {
            start.to_radians() - theta_start
        };
        Placement::new(angle.rem_euclid(TAU), reflect, centre)
    } else {
        if centre_m.is_some() {
            return Err(RouteError::at(
                k,
                "centre",
                "only the first segment takes a centre; later spirals take theirs from the heading",
            ));
        }
        if start_deg.is_some() {
            return Err(RouteError::at(
                k,
                "start_deg",
                "only the first segment takes a start angle",
            ));
        }
        // Turn the spiral's own start tangent onto the heading, then move its start point
        // onto the route's end.
        let local_tangent = -spiral.derivative(theta_start).normalize();
        let seen = if reflect {
            DVec2::new(local_tangent.x, -local_tangent.y)
        } else {
            local_tangent
        };
        let angle = b.heading.to_angle() - seen.to_angle();
        let linear_only = Placement::new(angle, reflect, DVec2::ZERO);
        let offset = b.end_m - linear_only.point(spiral.point(theta_start));
        Placement {
            offset_m: offset,
            ..linear_only
        }
    };
    Ok(SpiralSegment {
        spiral,
        placement,
        inward: true,
        theta_start_rad: theta_start,
        theta_end_rad: theta_end,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::RoutePoint;

    fn assert_smooth(route: &Route) {
        let segs = route.segments();
        for i in 0..segs.len() - 1 {
            let end = RoutePoint {
                segment: i,
                param: segs[i].end_param(),
            };
            let start = RoutePoint {
                segment: i + 1,
                param: segs[i + 1].start_param(),
            };
            let dp = (route.point(end) - route.point(start)).length();
            let dt = (route.tangent(end) - route.tangent(start)).length();
            assert!(dp <= 1e-9, "position jump {dp} at join {i}");
            assert!(dt <= 1e-9, "tangent jump {dt} at join {i}");
        }
    }

    /// The test-only `probe` kind is read by the description's parser (the serde derive that
    /// the route table reads through) and built, with no arm for it outside this file: a
    /// match over kinds anywhere else in the crate would not build.
    #[cfg(feature = "serde")]
    #[test]
    fn a_new_kind_is_read_and_built_from_its_arms_alone() {
        let read: Vec<SegmentShape> = serde_json::from_str(
            r#"[{"kind": "line", "length_m": 2.0},
                {"kind": "probe", "length_m": 3.5},
                {"kind": "arc", "radius_m": 4.0, "angle_deg": 90.0}]"#,
        )
        .unwrap();
        assert_eq!(read[1], SegmentShape::Probe { length_m: 3.5 });
        assert_eq!(read[1].kind_name(), "probe");
        assert_eq!(read[1].lengths_m(), vec![("length_m", 3.5)]);
        let route = RouteDescription {
            start_m: DVec2::ZERO,
            heading_deg: 0.0,
            segments: read,
        }
        .build()
        .unwrap();
        assert_eq!(route.segments().len(), 3);
        assert!((route.segment_start_m(2) - route.segment_start_m(1) - 3.5).abs() < 1e-12);
        assert_smooth(&route);
        let e = serde_json::from_str::<SegmentShape>(r#"{"kind": "probe", "length_m": "far"}"#);
        assert!(e.is_err());
    }

    #[test]
    fn contest_description_gives_the_contest_route() {
        let built = RouteDescription::contest().build().unwrap();
        let reference = TurnGeometry::contest().route();
        assert_eq!(built.segments().len(), 4);
        assert_smooth(&built);
        let turn_start = built.segment_start_m(1);
        for sigma in [-50.0, -3.0, 0.0, 2.0, 9.0, 13.0, 40.0] {
            let a = built.point(built.locate(turn_start + sigma).unwrap());
            let b = reference.point(reference.locate(sigma).unwrap());
            assert!((a - b).length() < 1e-12, "{sigma}: {a} vs {b}");
        }
    }

    #[test]
    fn every_kind_joins_smoothly() {
        let description = RouteDescription {
            start_m: DVec2::new(1.0, 2.0),
            heading_deg: 30.0,
            segments: vec![
                SegmentShape::Line { length_m: 5.0 },
                SegmentShape::Arc {
                    radius_m: 3.0,
                    angle_deg: 90.0,
                    turn: TurnSense::Left,
                },
                SegmentShape::SpiralIn {
                    pitch_m: 1.2,
                    from_r_m: 8.0,
                    to_r_m: 3.0,
                    turn: TurnSense::Left,
                    centre_m: None,
                    start_deg: None,
                },
                SegmentShape::STurn { ratio: 1.5 },
                SegmentShape::SpiralOut { to_r_m: 7.0 },
                SegmentShape::Arc {
                    radius_m: 2.0,
                    angle_deg: 400.0,
                    turn: TurnSense::Right,
                },
                SegmentShape::SpiralIn {
                    pitch_m: 0.9,
                    from_r_m: 6.0,
                    to_r_m: 0.0,
                    turn: TurnSense::Right,
                    centre_m: None,
                    start_deg: None,
                },
            ],
        };
        let route = description.build().unwrap();
        assert_smooth(&route);
        assert!((route.length_m() - route.sigma_end_m()).abs() < 1e-12);
    }

    #[test]
    fn bad_descriptions_name_the_segment_and_field() {
        let bad = |segments: Vec<SegmentShape>| {
            RouteDescription {
                start_m: DVec2::ZERO,
                heading_deg: 0.0,
                segments,
            }
            .build()
            .unwrap_err()
        };
        let e = bad(vec![SegmentShape::STurn { ratio: 2.0 }]);
        assert_eq!((e.segment, e.field), (Some(0), "kind"));
        let e = bad(vec![
            SegmentShape::Line { length_m: 1.0 },
            SegmentShape::Line { length_m: 0.0 },
        ]);
        assert_eq!((e.segment, e.field), (Some(1), "length_m"));
        let e = bad(vec![SegmentShape::SpiralIn {
            pitch_m: 1.0,
            from_r_m: 3.0,
            to_r_m: 4.0,
            turn: TurnSense::Right,
            centre_m: None,
            start_deg: None,
        }]);
        assert_eq!((e.segment, e.field), (Some(0), "to_r_m"));
        let e = bad(vec![SegmentShape::Arc {
            radius_m: f64::NAN,
            angle_deg: 90.0,
            turn: TurnSense::Left,
        }]);
        assert_eq!((e.segment, e.field), (Some(0), "radius_m"));
        let e = bad(vec![
            SegmentShape::Line { length_m: 1.0 },
            SegmentShape::SpiralOut { to_r_m: 3.0 },
        ]);
        assert_eq!((e.segment, e.field), (Some(1), "kind"));
    }
}
