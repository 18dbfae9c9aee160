//! The route itself, for a live preview while it is being designed: its length, each
//! described segment's start and end, the joins between them, the path sampled by curvature
//! (the core's one sampler, [`Route::polyline`]) and the box the path fills. No dragon is
//! placed and no motion solved, so the answer takes about a millisecond: it can follow every
//! keystroke of an editor, while the performance (`perform`) is asked for apart.
//!
//! With a `[venue]` the answer also carries `venue`, the answers layer's venue check of the
//! performance ([`crate::VenueAnswer::over_span`], `perform`'s own `venue`): that one places
//! the dragon over the whole span, and takes as long as the footprint does.

use dragon_core::{DescribedSegment, Flatness, Route, SegmentCurve};
use dragon_io::Config;
use serde::Serialize;

use crate::point::PointM;
use crate::problem::Problem;
use crate::question::{Progress, Question};

/// The route in force, as a preview: sampled to `flatness`.
#[derive(Clone, Copy, Debug)]
pub struct RoutePreviewQuestion {
    /// How closely the path follows the route.
    pub flatness: Flatness,
}

impl Default for RoutePreviewQuestion {
    /// A screen's flatness: chords within 5 mm of the route, under a pixel on any screen
    /// that shows a whole route of a few metres or more, and turning at most 6°, so that the
    /// deviation rather than the turn sets the step on tight spirals (it halves the samples,
    /// and the time, of the contest route's).
    fn default() -> Self {
        Self {
            flatness: Flatness {
                max_deviation_m: 5e-3,
                max_turn_rad: 6f64.to_radians(),
                ..Flatness::DEFAULT
            },
        }
    }
}

/// One described segment of the route: an S-turn is one, of two arcs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SegmentPreview {
    /// Its kind as the description names it (`line`, `arc`, `spiral_in`, `s_turn`, ...).
    pub kind: &'static str,
    /// Its length along the route.
    pub length_m: f64,
    /// Where it starts.
    pub start: PointM,
    /// Where it ends.
    pub end: PointM,
    /// Route arc length σ at its start, from the route's start.
    pub start_sigma_m: f64,
    /// σ at its end.
    pub end_sigma_m: f64,
}

/// Where one described segment meets the next.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Join {
    /// σ of the join, from the route's start.
    pub sigma_m: f64,
    /// The join's position.
    pub position: PointM,
    /// The direction of travel there, degrees counterclockwise from +x.
    pub heading_deg: f64,
}

/// The path as two coordinate lists.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct PathPreview {
    /// x of each sample, metres.
    pub x_m: Vec<f64>,
    /// y of each sample, metres.
    pub y_m: Vec<f64>,
}

/// The box a path fills.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BoxM {
    /// Smallest x.
    pub min_x_m: f64,
    /// Largest x.
    pub max_x_m: f64,
    /// Smallest y.
    pub min_y_m: f64,
    /// Largest y.
    pub max_y_m: f64,
}

/// The preview's answer, its own document.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RoutePreview {
    /// The route's length from its start to its end: `perform`'s `length_m`.
    pub length_m: f64,
    /// The described segments in travel order.
    pub segments: Vec<SegmentPreview>,
    /// The joins between them, one fewer than the segments.
    pub joins: Vec<Join>,
    /// The route from its start to its end, sampled by curvature; every join is a sample.
    /// Coordinates are rounded to the micrometre.
    pub path: PathPreview,
    /// The box of the path (the route's own box to the flatness asked for).
    #[serde(rename = "box")]
    pub bounds: BoxM,
    /// The performance checked against the configuration's `[venue]`, when it has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub venue: Option<crate::venue::VenueAnswer>,
}

impl Question for RoutePreviewQuestion {
    type Answer = RoutePreview;
    const NAME: &'static str = "route";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<RoutePreview, Problem> {
        // The whole `[route]` table is checked (speed, clock segment, span), not only its
        // segments, so that the preview refuses what `perform` would.
        let performance = config.performance()?;
        let described = config.described_segments()?;
        let mut answer = preview(&performance.route, &described, &self.flatness);
        answer.venue = config
            .venue()?
            .map(|v| crate::venue::VenueAnswer::over_span(&performance, v))
            .transpose()?;
        Ok(answer)
    }
}

/// The preview of `route`, whose described segments are `described` (empty: one each).
pub fn preview(route: &Route, described: &[DescribedSegment], flatness: &Flatness) -> RoutePreview {
    let origin = route.sigma_start_m();
    let groups: Vec<(usize, usize, &'static str)> = if described.is_empty() {
        (0..route.segments().len())
            .map(|k| (k, 1, route.segments()[k].kind_name()))
            .collect()
    } else {
        described
            .iter()
            .map(|d| (d.first, d.count, d.kind))
            .collect()
    };
    let segments: Vec<SegmentPreview> = groups
        .iter()
        .map(|&(first, count, kind)| {
            let (a, b) = (
                &route.segments()[first],
                &route.segments()[first + count - 1],
            );
            let (from, to) = (
                route.segment_start_m(first),
                route.segment_end_m(first + count - 1),
            );
            SegmentPreview {
                kind,
                length_m: to - from,
                start: a.point(a.start_param()).into(),
                end: b.point(b.end_param()).into(),
                start_sigma_m: from - origin,
                end_sigma_m: to - origin,
            }
        })
        .collect();
    let joins = groups
        .iter()
        .skip(1)
        .map(|&(first, _, _)| {
            let s = &route.segments()[first];
            let frame = s.frame(s.start_param());
            Join {
                sigma_m: route.segment_start_m(first) - origin,
                position: frame.position.into(),
                heading_deg: frame.tangent.y.atan2(frame.tangent.x).to_degrees(),
            }
        })
        .collect();
    let mut path = PathPreview::default();
    let mut bounds = BoxM {
        min_x_m: f64::INFINITY,
        max_x_m: f64::NEG_INFINITY,
        min_y_m: f64::INFINITY,
        max_y_m: f64::NEG_INFINITY,
    };
    // To the micrometre, far below any screen's pixel: the text of a sample is half as long.
    let micrometre = |v: f64| (v * 1e6).round() / 1e6;
    for p in route.polyline(route.sigma_start_m(), route.sigma_end_m(), flatness) {
        let p = dragon_core::DVec2::new(micrometre(p.x), micrometre(p.y));
        path.x_m.push(p.x);
        path.y_m.push(p.y);
        bounds.min_x_m = bounds.min_x_m.min(p.x);
        bounds.max_x_m = bounds.max_x_m.max(p.x);
        bounds.min_y_m = bounds.min_y_m.min(p.y);
        bounds.max_y_m = bounds.max_y_m.max(p.y);
    }
    RoutePreview {
        length_m: route.length_m(),
        segments,
        joins,
        path,
        bounds,
        venue: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{PerformQuestion, Quiet, document};

    fn figure_eight() -> Config {
        Config::from_toml(
            r#"
[route]
[[route.segment]]
kind = "line"
length_m = 10.0
[[route.segment]]
kind = "arc"
radius_m = 5.0
angle_deg = 270.0
turn = "left"
[[route.segment]]
kind = "line"
length_m = 20.0
[[route.segment]]
kind = "arc"
radius_m = 5.0
angle_deg = 270.0
turn = "right"
"#,
            "figure-eight",
        )
        .unwrap()
    }

    #[test]
    fn the_preview_has_perform_s_length_and_segments_and_its_path_ends_at_the_route_s_ends() {
        let config = figure_eight();
        let p = RoutePreviewQuestion::default()
            .solve(&config, &Quiet)
            .unwrap();
        let perform = document(&PerformQuestion.solve(&config, &Quiet).unwrap()).unwrap();
        assert_eq!(p.length_m, perform["length_m"].as_f64().unwrap());
        assert_eq!(p.segments.len(), 4);
        for (s, d) in p
            .segments
            .iter()
            .zip(perform["segments"].as_array().unwrap())
        {
            assert_eq!(s.kind, d["kind"]);
            assert_eq!(s.length_m, d["length_m"].as_f64().unwrap());
            assert_eq!(s.start.x_m, d["start"]["x_m"].as_f64().unwrap());
            assert_eq!(s.end.y_m, d["end"]["y_m"].as_f64().unwrap());
        }
        assert_eq!(p.joins.len(), 3);
        assert!((p.joins[0].sigma_m - 10.0).abs() < 1e-12);
        assert!((p.joins[0].position.x_m - 10.0).abs() < 1e-12);
        let n = p.path.x_m.len();
        assert!(n > 50, "{n} samples");
        assert!(p.path.x_m[0].abs() < 1e-12 && p.path.y_m[0].abs() < 1e-12);
        let end = p.segments[3].end;
        assert!((p.path.x_m[n - 1] - end.x_m).abs() < 1e-9);
        assert!((p.path.y_m[n - 1] - end.y_m).abs() < 1e-9);
        // The first arc's circle (centre (10, 5)) reaches y = 10 m; the second's, after the
        // 20 m line down from (5, 5), centre (0, -15), reaches y = -20 m and x = -5 m. The
        // path's chords stay within 5 mm of the circles.
        assert!((p.bounds.max_y_m - 10.0).abs() < 5e-3, "{:?}", p.bounds);
        assert!((p.bounds.min_y_m + 20.0).abs() < 5e-3, "{:?}", p.bounds);
        assert!((p.bounds.min_x_m + 5.0).abs() < 5e-3, "{:?}", p.bounds);
    }

    #[test]
    fn the_contest_s_turn_is_one_segment_and_a_bad_field_names_its_key() {
        let p = RoutePreviewQuestion::default()
            .solve(&Config::default(), &Quiet)
            .unwrap();
        let kinds: Vec<_> = p.segments.iter().map(|s| s.kind).collect();
        assert_eq!(kinds, ["spiral_in", "s_turn", "spiral_out"]);
        let mut config = figure_eight();
        config.route.as_mut().unwrap().segment[1].insert("radius_m".into(), (-1.0).into());
        let e = RoutePreviewQuestion::default()
            .solve(&config, &Quiet)
            .unwrap_err();
        assert_eq!(e.key.as_deref(), Some("route.segment[2].radius_m"));
    }
}
