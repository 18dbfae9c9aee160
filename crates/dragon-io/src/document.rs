//! The answer documents: one JSON document per question, built in one place so that the
//! command line's `--json`, the live explorer's API and the Python package say exactly the
//! same thing for the same configuration.
//!
//! Each question has a builder from its solver's result (`*_json`, used by the command line,
//! which adds the `files` it wrote) and a function that solves the question from a
//! [`Config`] and returns the document.

use dragon_core::ContactOptions;
use dragon_core::DescribedSegment;
use dragon_core::solve::footprint::Side;
use dragon_core::solve::max_speed::{MaxSpeed, max_head_speed};
use dragon_core::solve::min_pitch::{
    MinPitch, PitchEval, PitchProblem, SearchOptions, evaluate_pitch, min_pitch_with,
};
use dragon_core::solve::perform::{PerformError, PerformReport, Performance};
use dragon_core::solve::terminate::{Outcome, termination};
use dragon_core::solve::turnaround::{
    Obstacle, RATIO_TABLE, RatioStudy, ShortestTurn, Turnaround, first_jump,
};
use dragon_core::{DVec2, Dragon, InputError, SegmentCurve, StateTable, TurnGeometry};
use rayon::prelude::*;
use serde_json::{Value, json};

use crate::config::{Config, ConfigError};

/// Radius ratios of the max-speed document's table of how the limit moves with k.
pub const SPEED_RATIOS: [f64; 3] = [1.0, 2.0, 3.0];

/// Why a document could not be made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DocumentError {
    /// Bad input: the configuration is invalid or the geometry impossible.
    Input(String),
    /// Anything else.
    Failure(String),
}

impl std::fmt::Display for DocumentError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Input(m) | Self::Failure(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for DocumentError {}

impl From<InputError> for DocumentError {
    fn from(e: InputError) -> Self {
        Self::Input(crate::keys::input_message(&e))
    }
}

impl From<ConfigError> for DocumentError {
    fn from(e: ConfigError) -> Self {
        Self::Input(e.to_string())
    }
}

/// A point as `{ "x_m", "y_m" }`.
pub fn point_json(p: DVec2) -> Value {
    json!({ "x_m": p.x, "y_m": p.y })
}

/// Question 2's document from its outcome.
pub fn collide_json(dragon: &Dragon, outcome: &Outcome) -> Value {
    match outcome {
        Outcome::Contact(t) => {
            let h = t.formation.handles()[0].position;
            let (a, b) = t.contact.benches;
            let f = t.contact.feature;
            let (corner_of, side_of) = if f.side_of_first { (b, a) } else { (a, b) };
            json!({
                "question": 2,
                "terminates": true,
                "time_s": t.contact.time_s,
                "benches": [a + 1, b + 1],
                "names": [dragon.bench_name(a), dragon.bench_name(b)],
                "corner": { "bench": corner_of + 1, "corner": f.corner.name() },
                "side": { "bench": side_of + 1, "side": f.side.name() },
                "separation_m": t.contact.separation_m,
                "steps": t.contact.steps,
                "head": { "x_m": h.x, "y_m": h.y, "theta_rad": t.head_theta_rad, "r_m": t.head_radius_m },
            })
        }
        Outcome::ReachesCentre { time_s } => json!({
            "question": 2,
            "terminates": false,
            "time_s": Value::Null,
            "benches": Value::Null,
            "reaches_centre_s": time_s,
        }),
    }
}

/// Question 2: the termination time and the first contact.
pub fn collide(config: &Config) -> Result<Value, DocumentError> {
    let setup = config.coil_in()?;
    let outcome = termination(&setup, &ContactOptions::default())?;
    Ok(collide_json(&setup.dragon, &outcome))
}

/// The question-3 problem of a configuration: its dragon, start and head speed, and the
/// turnaround circle `turn.radius_m`.
pub fn pitch_problem(config: &Config) -> Result<PitchProblem, ConfigError> {
    Ok(PitchProblem {
        coil: config.coil_in()?,
        radius_m: config.turn.radius_m,
    })
}

/// Evaluate `pitches` in parallel; `with_min` also finds each smallest separation to that
/// tolerance.
pub fn evaluate_pitches(
    problem: &PitchProblem,
    pitches: &[f64],
    with_min: Option<f64>,
) -> Vec<Result<PitchEval, InputError>> {
    let opts = ContactOptions::default();
    pitches
        .par_iter()
        .map(|&p| evaluate_pitch(problem, p, with_min, &opts))
        .collect()
}

/// Question 3 solved, its scan batches evaluated in parallel.
pub fn solve_min_pitch(problem: &PitchProblem) -> Result<MinPitch, InputError> {
    let mut opts = SearchOptions::default_for(problem);
    opts.batch = 2 * rayon::current_num_threads().max(1);
    min_pitch_with(problem, &opts, |ps| evaluate_pitches(problem, ps, None))
}

/// Question 3's document from its answer.
pub fn min_pitch_json(problem: &PitchProblem, r: &MinPitch) -> Value {
    let (a, b) = r.limiting.benches;
    let d = problem.coil.dragon;
    json!({
        "question": 3,
        "radius_m": problem.radius_m,
        "pitch_m": r.pitch_m,
        "head_r_m": r.head_radius_m,
        "benches": [a + 1, b + 1],
        "names": [d.bench_name(a), d.bench_name(b)],
        "time_s": r.limiting.time_s,
        "separation_m": r.limiting.separation.distance_m,
        "worst_overlap_m": r.worst_overlap_m,
        "below_pitch_m": r.below_pitch_m,
        "overlap_below_m": r.overlap_below_m,
        "bracket_m": [r.bracket_m.0, r.bracket_m.1],
        "evaluations": r.evaluations,
    })
}

/// Question 3: the minimum pitch for the turnaround circle.
pub fn min_pitch(config: &Config) -> Result<Value, DocumentError> {
    let problem = pitch_problem(config)?;
    let r = solve_min_pitch(&problem)?;
    Ok(min_pitch_json(&problem, &r))
}

fn obstacle_json(o: &Obstacle) -> Value {
    match o {
        Obstacle::Contact {
            contact,
            head_sigma_m,
        } => json!({
            "kind": "contact",
            "time_s": contact.time_s,
            "head_sigma_m": head_sigma_m,
            "benches": [contact.benches.0 + 1, contact.benches.1 + 1],
            "description": o.to_string(),
        }),
        Obstacle::Jump(j) => json!({
            "kind": "jump",
            "bench": j.bench + 1,
            "spacing_m": j.spacing_m,
            "front_sigma_m": j.front_sigma_m,
            "margin_m": j.margin_m,
            "grip": j.grip,
            "description": o.to_string(),
        }),
    }
}

/// The `shortest` object of the turn and max-speed documents.
pub fn shortest_json(s: &ShortestTurn) -> Value {
    json!({
        "radius_m": s.radius_m,
        "length_m": s.geometry.length_m(),
        "saving_m": s.saving_m,
        "radii_m": s.geometry.radii_m,
        "blocked_radius_m": s.blocked_radius_m,
        "obstacle": obstacle_json(&s.obstacle),
        "contact_checks": s.contact_checks,
    })
}

/// What question 4 computed, for its document.
pub struct TurnAnswer<'a> {
    /// The setting.
    pub setup: &'a Turnaround,
    /// The turn.
    pub geometry: &'a TurnGeometry,
    /// The state table.
    pub table: &'a StateTable,
    /// Columns of the summary.
    pub columns: &'a [usize],
    /// Lengths over the radius ratio.
    pub study: &'a RatioStudy,
    /// The shortest passable turn, if asked for.
    pub shortest: Option<&'a ShortestTurn>,
    /// The shortest passable turn with equal arcs, if asked for.
    pub shortest_equal_arcs: Option<&'a ShortestTurn>,
    /// Where the chain cannot follow the turn, described.
    pub jump: Option<&'a str>,
}

/// The paper's summary handles at the chosen columns of a table: for each, its states
/// (`time_s`, `x_m`, `y_m`, `speed_m_s`).
pub fn summary_json(table: &StateTable, dragon: &Dragon, columns: &[usize]) -> Value {
    dragon
        .summary_handles()
        .iter()
        .map(|&h| {
            let states: Vec<Value> = columns
                .iter()
                .map(|&c| {
                    let p = table.position(c, h);
                    json!({ "time_s": table.times_s[c], "x_m": p.x, "y_m": p.y,
                            "speed_m_s": table.speed_m_s(c, h) })
                })
                .collect();
            json!({ "handle": h, "name": dragon.handle_name(h), "states": states })
        })
        .collect()
}

/// Question 4's document.
pub fn turn_json(r: &TurnAnswer<'_>) -> Value {
    let g = r.geometry;
    let dragon = r.setup.dragon;
    let ratio_table: Vec<Value> = r
        .study
        .rows
        .iter()
        .map(|row| {
            json!({
                "ratio": row.ratio,
                "radii_m": row.geometry.radii_m,
                "angle_rad": row.geometry.angles_rad[0],
                "length_m": row.geometry.length_m(),
            })
        })
        .collect();
    let summary = summary_json(r.table, &dragon, r.columns);
    json!({
        "question": 4,
        "length_m": g.length_m(),
        "radii_m": g.radii_m,
        "angle_rad": g.angles_rad[0],
        "angles_rad": g.angles_rad,
        "entry": point_json(g.entry),
        "exit": point_json(g.exit),
        "centres": [point_json(g.centres[0]), point_json(g.centres[1])],
        "junction": point_json(g.junction),
        "theta_entry_rad": g.theta_entry_rad,
        "ratio_table": ratio_table,
        "length_independent_of_ratio": r.study.length_is_independent_of_ratio(),
        "conclusion": r.study.conclusion(),
        "shortest": r.shortest.map(shortest_json),
        "chain_jump": r.jump,
        "shortest_equal_arcs": r.shortest_equal_arcs.map(shortest_json),
        "summary": summary,
    })
}

/// Indices of `count` evenly spread columns of a table of `n` columns, ends included.
pub fn spread_columns(n: usize, count: usize) -> Vec<usize> {
    if n == 0 {
        return Vec::new();
    }
    let count = count.min(n).max(1);
    if count == 1 {
        return vec![0];
    }
    let mut v: Vec<usize> = (0..count)
        .map(|k| (k * (n - 1) + (count - 1) / 2) / (count - 1))
        .collect();
    v.dedup();
    v
}

/// Question 4: the turnaround, its ratio study and the summary of its table.
pub fn turn(config: &Config) -> Result<Value, DocumentError> {
    let setup = config.turnaround()?;
    let geometry = setup.geometry()?;
    let t = &config.turn;
    let table = dragon_core::solve::turnaround::turn_table(&setup, t.from_s, t.to_s, t.step_s)?;
    let study = RatioStudy::compute(&setup, &RATIO_TABLE)?;
    let columns = spread_columns(table.times_s.len(), 5);
    let jump = first_jump(&setup)?.map(|j| Obstacle::Jump(j).to_string());
    Ok(turn_json(&TurnAnswer {
        setup: &setup,
        geometry: &geometry,
        table: &table,
        columns: &columns,
        study: &study,
        shortest: None,
        shortest_equal_arcs: None,
        jump: jump.as_deref(),
    }))
}

/// One row of the max-speed table over k: the answer, or why there is none.
pub type SpeedRatioRow = (f64, Result<MaxSpeed, String>);

/// The answers over [`SPEED_RATIOS`] at the setting's radius, reusing `answer` at its own ratio.
pub fn speed_ratio_rows(
    setup: &Turnaround,
    answer: &MaxSpeed,
    limit_m_s: f64,
) -> Vec<SpeedRatioRow> {
    SPEED_RATIOS
        .iter()
        .map(|&k| {
            let r = if k == setup.ratio {
                Ok(*answer)
            } else {
                max_head_speed(&setup.with_ratio(k), limit_m_s).map_err(|e| e.reason)
            };
            (k, r)
        })
        .collect()
}

/// Question 5's document. `shortest` is the shortest turn's object when it was searched.
pub fn max_speed_json(
    setup: &Turnaround,
    m: &MaxSpeed,
    ratios: &[SpeedRatioRow],
    shortest: Option<Value>,
) -> Value {
    let table: Vec<Value> = ratios
        .iter()
        .map(|(k, res)| match res {
            Ok(a) => json!({ "ratio": k, "head_speed_m_s": a.head_speed_m_s,
                             "max_ratio": a.max_ratio, "time_s": a.time_s, "handle": a.handle }),
            Err(why) => json!({ "ratio": k, "head_speed_m_s": null, "reason": why }),
        })
        .collect();
    json!({
        "question": 5,
        "head_speed_m_s": m.head_speed_m_s,
        "max_ratio": m.max_ratio,
        "time_s": m.time_s,
        "handle": m.handle,
        "handle_name": setup.dragon.handle_name(m.handle),
        "limit_m_s": m.limit_m_s,
        "radius_m": setup.radius_m,
        "ratio": setup.ratio,
        "range_sigma_m": [m.range_sigma_m.0, m.range_sigma_m.1],
        "evaluations": m.evaluations,
        "ratio_table": table,
        "shortest": shortest,
    })
}

/// Question 5: the largest head speed under `turn.max_handle_speed_m_s`.
pub fn max_speed(config: &Config) -> Result<Value, DocumentError> {
    let setup = config.turnaround()?;
    let limit = config.turn.max_handle_speed_m_s;
    let answer = max_head_speed(&setup, limit)?;
    let ratios = speed_ratio_rows(&setup, &answer, limit);
    Ok(max_speed_json(&setup, &answer, &ratios, None))
}

/// `dragon perform`'s document. `described` groups the route's segments as the description
/// has them (an S-turn is one segment of two arcs); without it every route segment is listed.
pub fn perform_json(p: &Performance, r: &PerformReport, described: &[DescribedSegment]) -> Value {
    let route = &p.route;
    let part = |k: usize| {
        let seg = &route.segments()[k];
        json!({
            "kind": seg.kind_name(),
            "length_m": seg.length_m(),
            "start": point_json(seg.point(seg.start_param())),
            "end": point_json(seg.point(seg.end_param())),
            "start_sigma_m": route.segment_start_m(k),
            "centre": seg.centre().map(point_json),
        })
    };
    let segments: Vec<Value> = if described.is_empty() {
        (0..route.segments().len()).map(part).collect()
    } else {
        described
            .iter()
            .map(|d| {
                let mut doc = part(d.first);
                if d.count > 1 {
                    let last = route.segments()[d.first + d.count - 1];
                    let length: f64 = (d.first..d.first + d.count)
                        .map(|k| route.segments()[k].length_m())
                        .sum();
                    doc["kind"] = json!(d.kind);
                    doc["length_m"] = json!(length);
                    doc["end"] = point_json(last.point(last.end_param()));
                    doc["centre"] = Value::Null;
                    doc["parts"] = (d.first..d.first + d.count).map(part).collect();
                }
                doc
            })
            .collect()
    };
    let contacts: Vec<Value> = r
        .windows
        .iter()
        .map(|w| {
            json!({
                "from_s": w.contact.time_s,
                "to_s": w.to_s,
                "benches": [w.contact.benches.0 + 1, w.contact.benches.1 + 1],
                "open_at_end": w.open_at_end,
            })
        })
        .collect();
    let f = r.footprint;
    json!({
        "length_m": route.length_m(),
        "segments": segments,
        "time_s": [r.span_s.0, r.span_s.1],
        "head_speed_m_s": p.head_speed_m_s,
        "benches": p.dragon.benches(),
        "first_contact": r.first_contact().map(|c| json!({
            "time_s": c.time_s,
            "benches": [c.benches.0 + 1, c.benches.1 + 1],
        })),
        "contacts": contacts,
        "chain_jump": r.chain_jump.map(|j| json!({ "time_s": j.time_s, "handle": j.handle })),
        "max_ratio": r.speed_peak.map(|s| s.ratio),
        "max_ratio_time_s": r.speed_peak.map(|s| s.time_s),
        "max_ratio_handle": r.speed_peak.map(|s| s.handle),
        "max_handle_speed_m_s": p.max_handle_speed_m_s,
        "head_speed_limit_m_s": r.head_speed_limit_m_s,
        "footprint": {
            "min_x_m": f.min_x_m, "max_x_m": f.max_x_m,
            "min_y_m": f.min_y_m, "max_y_m": f.max_y_m,
        },
        "footprint_sides": footprint_sides(p, r),
    })
}

/// Each side of the footprint with the corner and the moment that attain it.
fn footprint_sides(p: &Performance, r: &PerformReport) -> Vec<Value> {
    let motion = p.motion();
    r.footprint_sides
        .iter()
        .map(|s| {
            let side = match s.side {
                Side::MinX => "min_x",
                Side::MaxX => "max_x",
                Side::MinY => "min_y",
                Side::MaxY => "max_y",
            };
            json!({
                "side": side,
                "value_m": s.value_m,
                "time_s": motion.time_at_sigma_s(s.head_sigma_m),
                "bench": s.bench + 1,
                "corner": s.corner,
                "within_m": s.overshoot_m,
            })
        })
        .collect()
}

/// Map a performance failure: a span or placement problem is bad input naming the route.
pub fn perform_error(e: PerformError) -> DocumentError {
    match e {
        PerformError::Span(why) => DocumentError::Input(format!("route.to_s: {why}")),
        PerformError::Place(p) => {
            DocumentError::Input(format!("route: the dragon cannot stand on this route: {p}"))
        }
        PerformError::Contact(c) => DocumentError::Failure(c.to_string()),
    }
}

/// The whole performance on the route in force.
pub fn perform(config: &Config) -> Result<Value, DocumentError> {
    let p = config.performance()?;
    let described = config.described_segments()?;
    let r = dragon_core::solve::perform::perform(&p, &mut |_, _| {}).map_err(perform_error)?;
    Ok(perform_json(&p, &r, &described))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_columns_hit_the_paper_times() {
        assert_eq!(spread_columns(301, 6), vec![0, 60, 120, 180, 240, 300]);
        assert_eq!(spread_columns(201, 5), vec![0, 50, 100, 150, 200]);
        assert_eq!(spread_columns(3, 6), vec![0, 1, 2]);
        assert_eq!(spread_columns(1, 6), vec![0]);
    }

    #[test]
    fn collide_document_has_the_published_answer() {
        let doc = collide(&Config::default()).unwrap();
        assert_eq!(doc["benches"], json!([1, 9]));
        let t = doc["time_s"].as_f64().unwrap();
        assert_eq!(format!("{t:.6}"), "412.473838");
    }

    #[test]
    fn bad_input_is_an_input_error() {
        let mut c = Config::default();
        c.turn.ratio = -1.0;
        match turn(&c) {
            Err(DocumentError::Input(m)) => assert!(m.starts_with("turn.ratio"), "{m}"),
            other => panic!("{other:?}"),
        }
    }
}
