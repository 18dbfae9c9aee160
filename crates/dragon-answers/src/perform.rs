//! The whole performance on any route: every contact window, where the chain cannot follow,
//! the largest handle-speed ratio and the head speed it allows, and the footprint.

use std::fmt::Write as _;

use dragon_core::DescribedSegment;
use dragon_core::solve::footprint::{Footprint, Side};
use dragon_core::solve::perform::{ChainJump, PerformError, PerformReport, Performance, perform};
use dragon_core::{ContactWindow, Jump, Route, SegmentCurvature, SegmentCurve};
use dragon_io::Config;
use dragon_io::route::Placement;
use serde::{Serialize, Serializer};

use crate::point::PointM;
use crate::problem::Problem;
use crate::question::{Progress, Question};
use crate::report::{Form, Report};
use crate::tables::render_rows;

/// The performance on the route in force.
#[derive(Clone, Copy, Debug, Default)]
pub struct PerformQuestion;

/// The performance's answer: the setting, the analysis, and how the description grouped the
/// route's segments (an S-turn is one described segment of two arcs).
#[derive(Clone, Debug)]
pub struct PerformAnswer {
    /// The dragon on its route.
    pub performance: Performance,
    /// What the analysis found.
    pub report: PerformReport,
    /// The segments as the description has them; empty lists every route segment.
    pub described: Vec<DescribedSegment>,
    /// The route's `name`, or "route".
    pub name: String,
    /// The check against the configuration's `[venue]`, when it has one.
    pub venue: Option<crate::venue::VenueAnswer>,
    /// How the span was chosen when `route.start_at` or `route.end_at` chose it, for the
    /// report; `None` for the default or `route.from_s`/`route.to_s`.
    pub span_rule: Option<&'static str>,
}

/// A performance failure: a span or placement problem is bad input naming the route.
pub fn perform_problem(e: PerformError) -> Problem {
    match e {
        PerformError::Span(why) => Problem::bad_input("route.to_s", why),
        PerformError::Place(p) => Problem::bad_input(
            "route",
            format!("the dragon cannot stand on this route: {p}"),
        ),
        PerformError::Contact(c) => Problem::failure(c.to_string()),
        stopped @ PerformError::Stopped(_) => Problem::failure(stopped.to_string()),
    }
}

impl Question for PerformQuestion {
    type Answer = PerformAnswer;
    const NAME: &'static str = "perform";

    fn steps(&self) -> Option<(u64, &'static str)> {
        Some((4, "stages (chain jumps, contacts, speeds, footprint)"))
    }

    fn solve(&self, config: &Config, progress: &dyn Progress) -> Result<PerformAnswer, Problem> {
        let performance = config.performance()?;
        let described = config.described_segments()?;
        let report = perform(&performance, &mut |_, _| progress.step()).map_err(perform_problem)?;
        let venue = config
            .venue()?
            .map(|v| crate::venue::VenueAnswer::new(&performance, &report, v))
            .transpose()?;
        let r = config.route_config();
        let span_rule = match (r.from_s.or(r.to_s), r.start_at, r.end_at) {
            (Some(_), _, _) | (None, Placement::LineUp, Placement::LineUp) => None,
            (None, Placement::OnRoute, Placement::OnRoute) => Some(
                "whole dragon on the route: tail's rear handle at its start until the head reaches its end",
            ),
            (None, Placement::OnRoute, Placement::LineUp) => Some(
                "whole dragon on the route at the start, until the tail's rear handle reaches the end",
            ),
            (None, Placement::LineUp, Placement::OnRoute) => {
                Some("head at the route's start until it reaches the end")
            }
            (None, Placement::Entrance, Placement::OnRoute) => {
                Some("in through the door: head at the route's start until it reaches the end")
            }
            (None, Placement::OnRoute, Placement::Entrance) => Some(
                "whole dragon on the route at the start, until the tail's rear handle has left through the door",
            ),
            (
                None,
                Placement::Entrance | Placement::LineUp,
                Placement::Entrance | Placement::LineUp,
            ) => Some(
                "in through the door or out through it: head at the route's start until the tail's rear handle reaches the end",
            ),
        };
        Ok(PerformAnswer {
            performance,
            report,
            described,
            name: r.name.unwrap_or_else(|| "route".into()),
            venue,
            span_rule,
        })
    }
}

#[derive(Serialize)]
struct SegmentDocument {
    kind: &'static str,
    length_m: f64,
    start: PointM,
    end: PointM,
    start_sigma_m: f64,
    centre: Option<PointM>,
    #[serde(skip_serializing_if = "Option::is_none")]
    parts: Option<Vec<SegmentDocument>>,
}

fn segment_document(route: &Route, k: usize) -> SegmentDocument {
    let seg = &route.segments()[k];
    SegmentDocument {
        kind: seg.kind_name(),
        length_m: seg.length_m(),
        start: seg.point(seg.start_param()).into(),
        end: seg.point(seg.end_param()).into(),
        start_sigma_m: route.segment_start_m(k),
        centre: seg.centre().map(Into::into),
        parts: None,
    }
}

fn described_document(route: &Route, d: &DescribedSegment) -> SegmentDocument {
    let mut doc = segment_document(route, d.first);
    if d.count > 1 {
        let parts = d.first..d.first + d.count;
        let last = route.segments()[d.first + d.count - 1];
        doc.kind = d.kind;
        doc.length_m = parts.clone().map(|k| route.segments()[k].length_m()).sum();
        doc.end = last.point(last.end_param()).into();
        doc.centre = None;
        doc.parts = Some(parts.map(|k| segment_document(route, k)).collect());
    }
    doc
}

/// A contact window: from when to when, the pair (1-based) that touches when it opens, and
/// whether it is still open at the span's end.
#[derive(Serialize)]
pub(crate) struct WindowDocument {
    from_s: f64,
    to_s: f64,
    benches: [usize; 2],
    open_at_end: bool,
}

impl From<&ContactWindow> for WindowDocument {
    fn from(w: &ContactWindow) -> Self {
        Self {
            from_s: w.contact.time_s,
            to_s: w.to_s,
            benches: [w.contact.benches.0 + 1, w.contact.benches.1 + 1],
            open_at_end: w.open_at_end,
        }
    }
}

/// The pairs of benches (0-based) in contact at `time_s`: those of the windows that hold it.
/// A frame is in contact exactly when its time lies in a reported window.
pub fn contacts_at(windows: &[ContactWindow], time_s: f64) -> Vec<(usize, usize)> {
    windows
        .iter()
        .filter(|w| w.contact.time_s <= time_s && time_s <= w.to_s)
        .map(|w| w.contact.benches)
        .collect()
}

#[derive(Serialize)]
struct ContactDocument {
    time_s: f64,
    benches: [usize; 2],
}

/// Where the chain cannot follow: when, the handle that would leap (0-based), the bench whose
/// rear handle it is (1-based), and the segment to blame as `route.segment[N]` numbers it
/// (1-based) with its radius when it is an arc.
#[derive(Serialize)]
pub(crate) struct JumpDocument {
    time_s: f64,
    handle: usize,
    bench: usize,
    segment: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    radius_m: Option<f64>,
}

impl JumpDocument {
    pub(crate) fn new(route: &Route, described: &[DescribedSegment], j: &ChainJump) -> Self {
        let k = jump_segment(route, &j.jump);
        let segment = if described.is_empty() {
            k + 1
        } else {
            described
                .iter()
                .position(|d| (d.first..d.first + d.count).contains(&k))
                .map_or(k + 1, |i| i + 1)
        };
        Self {
            time_s: j.time_s,
            handle: j.handle,
            bench: j.jump.bench + 1,
            segment,
            radius_m: route.segments()[k].circle().map(|a| a.radius_m),
        }
    }
}

/// The route segment (0-based) a chain jump comes from: a jump needs a segment tighter than
/// the bench, within reach behind its front handle (the core's scan looks up to four spacings
/// past a tight segment's end), so the tightest segment there; the front handle's own
/// segment if none curves at all.
pub(crate) fn jump_segment(route: &Route, j: &Jump) -> usize {
    let (front, reach) = (j.front_sigma_m, 4.0 * j.spacing_m);
    let radius = |k: usize| {
        let seg = &route.segments()[k];
        let curvature = seg
            .curvature_per_m(seg.start_param())
            .abs()
            .max(seg.curvature_per_m(seg.end_param()).abs());
        if curvature > 0.0 {
            1.0 / curvature
        } else {
            f64::INFINITY
        }
    };
    let tightest = (0..route.segments().len())
        .filter(|&k| route.segment_start_m(k) <= front && route.segment_end_m(k) + reach >= front)
        .map(|k| (k, radius(k)))
        .filter(|&(_, r)| r.is_finite())
        .min_by(|a, b| a.1.total_cmp(&b.1).then(b.0.cmp(&a.0)));
    match tightest {
        Some((k, _)) => k,
        None => route.locate(front).map_or(0, |at| at.segment),
    }
}

#[derive(Serialize)]
struct SideDocument {
    side: Side,
    value_m: f64,
    time_s: f64,
    bench: usize,
    corner: usize,
    within_m: f64,
}

#[derive(Serialize)]
struct PerformDocument<'a> {
    length_m: f64,
    segments: Vec<SegmentDocument>,
    time_s: (f64, f64),
    head_speed_m_s: f64,
    benches: usize,
    first_contact: Option<ContactDocument>,
    contacts: Vec<WindowDocument>,
    contacts_to_s: f64,
    chain_jump: Option<JumpDocument>,
    max_ratio: Option<f64>,
    max_ratio_time_s: Option<f64>,
    max_ratio_handle: Option<usize>,
    max_handle_speed_m_s: f64,
    head_speed_limit_m_s: Option<f64>,
    footprint: Footprint,
    footprint_sides: Vec<SideDocument>,
    #[serde(skip_serializing_if = "Option::is_none")]
    venue: Option<&'a crate::venue::VenueAnswer>,
}

impl Serialize for PerformAnswer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let p = &self.performance;
        let r = &self.report;
        let route = &p.route;
        let segments = if self.described.is_empty() {
            (0..route.segments().len())
                .map(|k| segment_document(route, k))
                .collect()
        } else {
            self.described
                .iter()
                .map(|d| described_document(route, d))
                .collect()
        };
        let motion = p.motion();
        PerformDocument {
            length_m: route.length_m(),
            segments,
            time_s: r.span_s,
            head_speed_m_s: p.head_speed_m_s,
            benches: p.dragon.benches(),
            first_contact: r.first_contact().map(|c| ContactDocument {
                time_s: c.time_s,
                benches: [c.benches.0 + 1, c.benches.1 + 1],
            }),
            contacts: r.windows.iter().map(Into::into).collect(),
            contacts_to_s: r.contacts_to_s,
            chain_jump: r
                .chain_jump
                .map(|j| JumpDocument::new(route, &self.described, &j)),
            max_ratio: r.speed_peak.map(|s| s.ratio),
            max_ratio_time_s: r.speed_peak.map(|s| s.time_s),
            max_ratio_handle: r.speed_peak.map(|s| s.handle),
            max_handle_speed_m_s: p.max_handle_speed_m_s,
            head_speed_limit_m_s: r.head_speed_limit_m_s,
            footprint: r.footprint,
            footprint_sides: r
                .footprint_sides
                .iter()
                .map(|side| SideDocument {
                    side: side.side,
                    value_m: side.value_m,
                    time_s: motion.time_at_sigma_s(side.head_sigma_m),
                    bench: side.bench + 1,
                    corner: side.corner,
                    within_m: side.overshoot_m,
                })
                .collect(),
            venue: self.venue.as_ref(),
        }
        .serialize(s)
    }
}
/// A point to 6 decimals, with no negative zero.
fn point_text(p: dragon_core::DVec2) -> String {
    let c = |v: f64| if v.abs() < 5e-7 { 0.0 } else { v };
    format!("({:.6}, {:.6})", c(p.x), c(p.y))
}

fn report(
    name: &str,
    p: &Performance,
    r: &PerformReport,
    venue: Option<&crate::venue::VenueAnswer>,
    span_rule: Option<&'static str>,
) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Performance on {name}: {} benches, head speed {} m/s, route length {:.6} m\n",
        p.dragon.benches(),
        p.head_speed_m_s,
        p.route.length_m()
    );
    let mut rows = vec![vec![
        "segment".to_string(),
        "kind".into(),
        "length (m)".into(),
        "start (m)".into(),
        "end (m)".into(),
    ]];
    for (k, seg) in p.route.segments().iter().enumerate() {
        let (a, b) = (seg.point(seg.start_param()), seg.point(seg.end_param()));
        rows.push(vec![
            format!("{}", k + 1),
            seg.kind_name().into(),
            format!("{:.6}", seg.length_m()),
            point_text(a),
            point_text(b),
        ]);
    }
    out.push_str(&render_rows(&rows, Form::Text));
    let d = &p.dragon;
    let motion = p.motion();
    let rule = if let Some(rule) = span_rule {
        rule
    } else if p.span_s.is_some() {
        "route.from_s to route.to_s"
    } else if (motion.head_sigma_m(r.span_s.1) - p.route.sigma_end_m()).abs() < 1e-9 {
        "head at the route's start until it reaches the end: the lead-out cannot hold the whole dragon beyond it"
    } else {
        "head at the route's start until the tail's rear handle reaches the end"
    };
    let _ = writeln!(
        out,
        "\nSpan: t = {:.6} s to {:.6} s ({rule})",
        r.span_s.0, r.span_s.1
    );
    match &r.chain_jump {
        Some(j) => {
            let _ = writeln!(
                out,
                "Chain jump at t = {:.6} s: handle {} ({}) cannot follow the route continuously; contacts and speeds are analysed up to then.",
                j.time_s,
                j.handle,
                d.handle_name(j.handle)
            );
        }
        None => {
            let _ = writeln!(
                out,
                "The chain follows the route continuously over the whole span."
            );
        }
    }
    if r.windows.is_empty() {
        let _ = writeln!(
            out,
            "No contact from t = {:.6} s to {:.6} s: no two non-neighbouring benches touch.",
            r.span_s.0, r.contacts_to_s
        );
    } else {
        let _ = writeln!(out, "Contact windows ({}):", r.windows.len());
        for w in &r.windows {
            let (a, b) = w.contact.benches;
            let _ = writeln!(
                out,
                "  {:.9} s to {:.9} s{}: bench {} ({}) and bench {} ({})",
                w.contact.time_s,
                w.to_s,
                if w.open_at_end {
                    " (still open at the span's end)"
                } else {
                    ""
                },
                a + 1,
                d.bench_name(a),
                b + 1,
                d.bench_name(b)
            );
        }
    }
    if let (Some(s), Some(v)) = (r.speed_peak, r.head_speed_limit_m_s) {
        let _ = writeln!(
            out,
            "Largest speed ratio {:.9} (handle {}, {}) at t = {:.6} s: head speed limit {:.9} m/s for handles at {} m/s",
            s.ratio,
            s.handle,
            d.handle_name(s.handle),
            s.time_s,
            v,
            p.max_handle_speed_m_s
        );
    }
    let f = r.footprint;
    let (w, h) = f.size_m();
    let _ = writeln!(
        out,
        "Footprint: x {:.3} to {:.3} m, y {:.3} to {:.3} m ({w:.3} m × {h:.3} m)",
        f.min_x_m, f.max_x_m, f.min_y_m, f.max_y_m
    );
    if let Some(v) = venue {
        out.push_str(&v.lines());
    }
    out
}

impl Report for PerformAnswer {
    fn title(&self) -> String {
        format!("Performance on {}", self.name)
    }

    fn headline(&self) -> String {
        let r = &self.report;
        format!(
            "{} contact windows, {}",
            r.windows.len(),
            r.head_speed_limit_m_s.map_or_else(
                || "no head speed limit".to_string(),
                |v| format!("head speed limit {v:.9} m/s")
            )
        )
    }

    fn report(&self, _: Form) -> String {
        report(
            &self.name,
            &self.performance,
            &self.report,
            self.venue.as_ref(),
            self.span_rule,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::question::{Quiet, document};

    #[test]
    fn a_chain_jump_names_its_segment_radius_and_bench() {
        let config = Config::from_toml(
            r#"
            [dragon]
            benches = 20
            [route]
            [[route.segment]]
            kind = "line"
            length_m = 40
            [[route.segment]]
            kind = "arc"
            radius_m = 0.2
            angle_deg = 180
            turn = "left"
            [[route.segment]]
            kind = "line"
            length_m = 40
            "#,
            "test",
        )
        .unwrap();
        let doc = document(&PerformQuestion.solve(&config, &Quiet).unwrap()).unwrap();
        let jump = &doc["chain_jump"];
        assert_eq!(jump["segment"], 2, "{jump}");
        assert_eq!(jump["radius_m"], 0.2, "{jump}");
        let handle = jump["handle"].as_u64().unwrap();
        assert_eq!(jump["bench"].as_u64().unwrap(), handle, "{jump}");
    }
}
