//! Design maps: one answer of the solvers over a grid of one or two configuration keys.
//!
//! This module holds everything of `dragon map` that is not the command line: numeric
//! configuration keys addressed by their dotted names (`turn.radius_m`,
//! `route.segment[2].radius_m`), the answer kinds (`max-speed.head_speed_m_s`, …) and how one
//! point is evaluated, and the axes `KEY=FROM:TO:STEP` and the grid they span. The map's files
//! are in [`crate::map_file`]. A point never stops a map: an invalid configuration, a question
//! without an answer and a solver failure are each a [`Status`] with its reason.

use dragon_core::solve::terminate::Outcome as Termination;
use dragon_io::Config;

use crate::max_speed::MaxSpeedQuestion;
use crate::min_pitch::MinPitchQuestion;
use crate::perform::PerformQuestion;
use crate::turn::{shortest_turn_of, turn_geometry};
use crate::{Collide, Problem, ProblemKind, Question, Quiet};

/// Why a key, an axis or a map file is unusable: one line naming what and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SweepError(pub String);

impl std::fmt::Display for SweepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SweepError {}

fn err<T>(message: impl Into<String>) -> Result<T, SweepError> {
    Err(SweepError(message.into()))
}

/// The configuration as a tree of JSON values, with the contest route written out when `key`
/// is a `route.*` key and there is no `[route]` table, so the key has something to change.
fn tree_for(config: &Config, key: &str) -> serde_json::Value {
    let mut c = config.clone();
    if key.split('.').next() == Some("route") && c.route.is_none() {
        c.route = Some(c.route_config());
    }
    serde_json::to_value(&c).expect("a configuration is plain data")
}

/// The JSON pointer of a dotted key (`route.segment[2].radius_m` → `/route/segment/1/radius_m`),
/// or why it names nothing.
fn pointer_of(tree: &serde_json::Value, key: &str) -> Result<String, SweepError> {
    let mut pointer = String::new();
    let mut at = tree;
    for part in key.split('.') {
        let (name, index) = match part.split_once('[') {
            Some((name, rest)) => {
                let n = rest
                    .strip_suffix(']')
                    .and_then(|n| n.parse::<usize>().ok())
                    .ok_or_else(|| SweepError(format!("{key}: unknown configuration key")))?;
                (name, Some(n))
            }
            None => (part, None),
        };
        at = at
            .get(name)
            .ok_or_else(|| SweepError(format!("{key}: unknown configuration key")))?;
        pointer.push('/');
        pointer.push_str(name);
        if let Some(n) = index {
            let count = at.as_array().map_or(0, Vec::len);
            at = n.checked_sub(1).and_then(|i| at.get(i)).ok_or_else(|| {
                SweepError(format!(
                    "{key}: the route has {count} segments, numbered from 1"
                ))
            })?;
            pointer.push_str(&format!("/{}", n - 1));
        }
    }
    match at {
        serde_json::Value::Number(_) | serde_json::Value::Null => Ok(pointer),
        _ => err(format!("{key}: is not a numeric configuration key")),
    }
}

/// Set the numeric configuration key `key` (dotted, as in the TOML file) to `value`.
///
/// The key is found in the configuration's own serialised form, the same tree a TOML file
/// is read into, so every numeric key of every table can be set and no table of keys is kept
/// beside the configuration. A `route.*` key on a configuration without a `[route]` table
/// first writes out the contest route it stands for. Whole-number keys (`dragon.benches`)
/// refuse fractions. The value is not range-checked here: [`Config::validate`] does that,
/// naming the key.
pub fn set_key(config: &mut Config, key: &str, value: f64) -> Result<(), SweepError> {
    if !value.is_finite() {
        return err(format!("{key}: must be a finite number, got {value}"));
    }
    let mut tree = tree_for(config, key);
    let pointer = pointer_of(&tree, key)?;
    let slot = tree
        .pointer_mut(&pointer)
        .expect("the pointer was just found");
    *slot = if slot.is_i64() || slot.is_u64() {
        if value.fract() != 0.0 || value.abs() > 1e15 {
            return err(format!("{key}: must be a whole number, got {value}"));
        }
        serde_json::Value::from(value as i64)
    } else {
        serde_json::Value::from(value)
    };
    *config = serde_json::from_value(tree)
        .map_err(|_| SweepError(format!("{key}: is not a numeric configuration key")))?;
    Ok(())
}

/// The value of the numeric key `key`, `None` when an optional key is unset.
pub fn get_key(config: &Config, key: &str) -> Result<Option<f64>, SweepError> {
    let tree = tree_for(config, key);
    let pointer = pointer_of(&tree, key)?;
    Ok(tree.pointer(&pointer).and_then(serde_json::Value::as_f64))
}

/// What became of one point of a map.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Status {
    /// The answer was found.
    Ok,
    /// The configuration is valid but the question has no answer there (the chain cannot
    /// follow the turn, the head reaches the centre first, no contact).
    NoAnswer,
    /// The configuration at this point is invalid.
    Invalid,
    /// The solver failed.
    Failed,
}

impl Status {
    /// Every status, in the order of [`Status::name`]'s table.
    pub const ALL: [Status; 4] = [Self::Ok, Self::NoAnswer, Self::Invalid, Self::Failed];

    /// The name in the CSV and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Self::Ok => "ok",
            Self::NoAnswer => "no-answer",
            Self::Invalid => "invalid",
            Self::Failed => "failed",
        }
    }

    /// The status of a name.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }
}

/// The outcome of one point: its answer or why there is none.
#[derive(Clone, Debug, PartialEq)]
pub struct PointOutcome {
    /// The answer, with [`Status::Ok`].
    pub value: Option<f64>,
    /// What happened.
    pub status: Status,
    /// Why there is no answer; empty with [`Status::Ok`].
    pub reason: String,
}

impl PointOutcome {
    /// An answer.
    pub fn ok(value: f64) -> Self {
        Self {
            value: Some(value),
            status: Status::Ok,
            reason: String::new(),
        }
    }

    /// No answer, with a status and the reason.
    pub fn none(status: Status, reason: impl std::fmt::Display) -> Self {
        Self {
            value: None,
            status,
            reason: reason.to_string().replace(['\n', '\r'], " "),
        }
    }
}

/// One number a map can show: a field of a solver's answer document.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Answer {
    /// Question 2's termination time, `dragon collide`'s `time_s`.
    CollideTime,
    /// Question 3's minimum pitch, `dragon min-pitch`'s `pitch_m`.
    MinPitch,
    /// Question 4's length of the S-curve, `dragon turn`'s `length_m`.
    TurnLength,
    /// The radius of the shortest passable turn, `dragon turn --shortest`'s `shortest.radius_m`.
    ShortestRadius,
    /// Question 5's maximum head speed, `dragon max-speed`'s `head_speed_m_s`.
    MaxSpeed,
    /// The route's head-speed limit, `dragon perform`'s `head_speed_limit_m_s`.
    PerformSpeedLimit,
    /// The route's first contact, `dragon perform`'s `first_contact.time_s`.
    PerformFirstContact,
}

impl Answer {
    /// Every answer kind.
    pub const ALL: [Answer; 7] = [
        Self::CollideTime,
        Self::MinPitch,
        Self::TurnLength,
        Self::ShortestRadius,
        Self::MaxSpeed,
        Self::PerformSpeedLimit,
        Self::PerformFirstContact,
    ];

    /// The name on the command line and in the CSV: subcommand, then field.
    pub fn name(self) -> &'static str {
        match self {
            Self::CollideTime => "collide.time_s",
            Self::MinPitch => "min-pitch.pitch_m",
            Self::TurnLength => "turn.length_m",
            Self::ShortestRadius => "turn.shortest_radius_m",
            Self::MaxSpeed => "max-speed.head_speed_m_s",
            Self::PerformSpeedLimit => "perform.head_speed_limit_m_s",
            Self::PerformFirstContact => "perform.first_contact_s",
        }
    }

    /// A label with its unit, for figures.
    pub fn label(self) -> &'static str {
        match self {
            Self::CollideTime => "termination time (s)",
            Self::MinPitch => "minimum pitch (m)",
            Self::TurnLength => "length of the turn (m)",
            Self::ShortestRadius => "shortest passable turn radius (m)",
            Self::MaxSpeed => "maximum head speed (m/s)",
            Self::PerformSpeedLimit => "head-speed limit on the route (m/s)",
            Self::PerformFirstContact => "first contact on the route (s)",
        }
    }

    /// The answer kind of a name, or an error listing the names.
    pub fn parse(name: &str) -> Result<Self, SweepError> {
        Self::ALL
            .into_iter()
            .find(|a| a.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|a| a.name()).collect();
                SweepError(format!(
                    "--z: unknown answer {name:?}; one of {}",
                    names.join(", ")
                ))
            })
    }

    /// Solve this answer's question for `config`. The configuration is validated first
    /// ([`Status::Invalid`] on failure); an input error of the solver after that means the
    /// question has no answer there ([`Status::NoAnswer`]), given by its reason alone: the
    /// key the solver names (`turn.ratio: ...`) would read as if the point's value were bad.
    pub fn evaluate(self, config: &Config) -> PointOutcome {
        use PointOutcome as P;
        if let Err(e) = config.validate() {
            return P::none(Status::Invalid, e);
        }
        // A problem of the solver after validation: bad input still marks the point invalid,
        // no answer is given by its reason alone, a failure marks the point failed.
        let problem = |p: Problem| match p.kind {
            ProblemKind::BadInput => P::none(Status::Invalid, p),
            ProblemKind::NoAnswer => P::none(Status::NoAnswer, p.reason),
            ProblemKind::Failure => P::none(Status::Failed, p.reason),
        };
        let none = |why: &dyn std::fmt::Display| P::none(Status::NoAnswer, why);
        // The turn's solvers find fault only with what validation let through: that is a
        // point without an answer, not a bad value.
        let turn_problem = |p: Problem| match p.kind {
            ProblemKind::Failure => P::none(Status::Failed, p.reason),
            _ => P::none(Status::NoAnswer, p.reason),
        };
        match self {
            Self::CollideTime => match Collide.solve(config, &Quiet) {
                Ok(c) => match c.outcome {
                    Termination::Contact(t) => P::ok(t.contact.time_s),
                    Termination::ReachesCentre { time_s, .. } => none(&format_args!(
                        "the head reaches the centre at t = {time_s:.3} s before any contact"
                    )),
                },
                Err(p) => problem(p),
            },
            Self::MinPitch => {
                // One pitch at a time: the map runs its points in parallel already, and the
                // search walks fewer pitches with batches of one.
                match (MinPitchQuestion { parallel: false }).solve(config, &Quiet) {
                    Ok(m) => P::ok(m.result.pitch_m),
                    Err(p) => problem(p),
                }
            }
            Self::TurnLength => match turn_geometry(config) {
                Ok((_, g)) => P::ok(g.length_m()),
                Err(p) => turn_problem(p),
            },
            Self::ShortestRadius => match shortest_turn_of(config) {
                Ok(s) => P::ok(s.radius_m),
                Err(p) => turn_problem(p),
            },
            Self::MaxSpeed => {
                let q = MaxSpeedQuestion {
                    ratio_table: false,
                    ..MaxSpeedQuestion::default()
                };
                match q.solve(config, &Quiet) {
                    Ok(m) => P::ok(m.answer.head_speed_m_s),
                    Err(p) => turn_problem(p),
                }
            }
            Self::PerformSpeedLimit | Self::PerformFirstContact => {
                let report = match PerformQuestion.solve(config, &Quiet) {
                    Ok(a) => a.report,
                    Err(p) => return problem(p),
                };
                if self == Self::PerformSpeedLimit {
                    match report.head_speed_limit_m_s {
                        Some(v) => P::ok(v),
                        None => none(&"no handle-speed peak over the span"),
                    }
                } else {
                    match report.first_contact() {
                        Some(c) => P::ok(c.time_s),
                        None => none(&"no two benches touch over the span"),
                    }
                }
            }
        }
    }
}

impl Answer {
    /// About how many CPU seconds this answer takes for `config`, from the solvers' work
    /// estimates ([`dragon_core::solve::work`]) and the rates measured for the limits of
    /// [`dragon_io::limits`]; `None` where the configuration does not give one (it is
    /// invalid). A guide to within a few times, not a promise.
    pub fn cpu_estimate_s(self, config: &Config) -> Option<f64> {
        use dragon_io::limits::{
            PERFORM_HANDLE_M_PER_CPU_S, SEARCH_HANDLE_M_PER_CPU_S, SEARCH_PITCHES,
            SHORTEST_CPU_S_PER_PASSAGE_HANDLE_M,
        };
        let coil = || config.coil_in().ok().map(|c| c.work_estimate().handle_m());
        let passage = || {
            let t = config.turnaround().ok()?;
            t.passage_work_estimate().ok().map(|w| w.handle_m())
        };
        match self {
            Self::CollideTime => Some(coil()? / SEARCH_HANDLE_M_PER_CPU_S),
            // A search over the pitch grid: a third of its pitches walked, as measured.
            Self::MinPitch => Some(coil()? * SEARCH_PITCHES / 3.0 / SEARCH_HANDLE_M_PER_CPU_S),
            Self::TurnLength => config.turnaround().ok().map(|_| 0.0),
            Self::ShortestRadius => Some(passage()? * SHORTEST_CPU_S_PER_PASSAGE_HANDLE_M),
            Self::MaxSpeed => Some(passage()? / PERFORM_HANDLE_M_PER_CPU_S),
            Self::PerformSpeedLimit | Self::PerformFirstContact => {
                let work = config.performance().ok()?.work_estimate().ok()?;
                Some(work.handle_m() / PERFORM_HANDLE_M_PER_CPU_S)
            }
        }
    }
}

/// One axis of a map: `KEY=FROM:TO:STEP`, every value FROM, FROM + STEP, … up to TO.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The configuration key.
    pub key: String,
    /// First value.
    pub from: f64,
    /// Last value asked for (the last grid value is at most this).
    pub to: f64,
    /// Step.
    pub step: f64,
    /// The grid values, rounded to the decimals of FROM and STEP so that they print exactly.
    pub values: Vec<f64>,
}

/// Points of a map whose work is estimated one by one; a larger map is sampled.
pub const ESTIMATE_SAMPLES: usize = 2_000;

/// At most this many points in a map.
pub const MAX_POINTS: usize = 1_000_000;

fn decimals_of(text: &str) -> usize {
    let mantissa = text.split(['e', 'E']).next().unwrap_or("");
    let exponent: i64 = text
        .split_once(['e', 'E'])
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    let frac = mantissa.split_once('.').map_or(0, |(_, f)| f.len()) as i64;
    (frac - exponent).clamp(0, 15) as usize
}

impl Axis {
    /// Parse `KEY=FROM:TO:STEP`; `flag` (`--x`) names the flag in errors. The key must be a
    /// numeric configuration key and every value must be settable on it.
    pub fn parse(flag: &str, text: &str) -> Result<Self, SweepError> {
        let bad = |why: String| SweepError(format!("{flag}: {why}"));
        let (key, range) = text
            .split_once('=')
            .ok_or_else(|| bad(format!("expected KEY=FROM:TO:STEP, got {text:?}")))?;
        let key = key.trim();
        let mut probe = Config::default();
        set_key(&mut probe, key, 1.0).map_err(|e| bad(e.0))?;
        let parts: Vec<&str> = range.split(':').map(str::trim).collect();
        if parts.len() != 3 {
            return Err(bad(format!("{key}: expected FROM:TO:STEP, got {range:?}")));
        }
        let mut v = [0.0_f64; 3];
        for (slot, p) in v.iter_mut().zip(&parts) {
            *slot = p
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad(format!("{key}: {p:?} is not a finite number")))?;
        }
        let [from, to, step] = v;
        if step <= 0.0 {
            return Err(bad(format!(
                "{key}: empty range, STEP must be > 0, got {step}"
            )));
        }
        if to < from {
            return Err(bad(format!(
                "{key}: empty range, TO ({to}) is below FROM ({from})"
            )));
        }
        let count = ((to - from) / step * (1.0 + 1e-12) + 1e-9).floor() + 1.0;
        if count > MAX_POINTS as f64 {
            return Err(bad(format!(
                "{key}: {count} values, more than {MAX_POINTS}"
            )));
        }
        let dec = decimals_of(parts[0]).max(decimals_of(parts[2]));
        let values: Vec<f64> = (0..count as usize)
            .map(|i| {
                let x = from + i as f64 * step;
                format!("{x:.dec$}").parse().unwrap_or(x)
            })
            .collect();
        for &x in &values {
            set_key(&mut probe, key, x).map_err(|e| bad(e.0))?;
        }
        Ok(Self {
            key: key.to_string(),
            from,
            to,
            step,
            values,
        })
    }

    /// `KEY=FROM:TO:STEP` with the numbers written shortest.
    pub fn spec(&self) -> String {
        format!("{}={}:{}:{}", self.key, self.from, self.to, self.step)
    }
}

/// What a map computes: one answer over one or two axes.
#[derive(Clone, Debug, PartialEq)]
pub struct MapSpec {
    /// The first axis.
    pub x: Axis,
    /// The second axis, if any.
    pub y: Option<Axis>,
    /// The answer.
    pub answer: Answer,
}

/// One point of a map and its outcome.
#[derive(Clone, Debug, PartialEq)]
pub struct MapRow {
    /// Index in the grid, `iy · nx + ix`.
    pub index: usize,
    /// The x value.
    pub x: f64,
    /// The y value, on a 2-D map.
    pub y: Option<f64>,
    /// The outcome.
    pub outcome: PointOutcome,
}

impl MapSpec {
    /// A spec; the two axes must be different keys.
    pub fn new(x: Axis, y: Option<Axis>, answer: Answer) -> Result<Self, SweepError> {
        if let Some(y) = &y {
            if y.key == x.key {
                return err(format!("--y: {} is already the x axis", y.key));
            }
            let n = x.values.len() as f64 * y.values.len() as f64;
            if n > MAX_POINTS as f64 {
                return err(format!("--y: {n} points, more than {MAX_POINTS}"));
            }
        }
        Ok(Self { x, y, answer })
    }

    /// Number of x values.
    pub fn nx(&self) -> usize {
        self.x.values.len()
    }

    /// Number of y values (1 on a 1-D map).
    pub fn ny(&self) -> usize {
        self.y.as_ref().map_or(1, |y| y.values.len())
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.nx() * self.ny()
    }

    /// A map always has a point.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The axis values of point `index`.
    pub fn point(&self, index: usize) -> (f64, Option<f64>) {
        let (ix, iy) = (index % self.nx(), index / self.nx());
        (self.x.values[ix], self.y.as_ref().map(|y| y.values[iy]))
    }

    /// The configuration at point `index`: `base` with the axis keys set.
    pub fn config_at(&self, base: &Config, index: usize) -> Result<Config, SweepError> {
        let (x, y) = self.point(index);
        let mut c = base.clone();
        // Route keys last: a `route.*` key writes out the contest route from the turn keys.
        let mut keys = vec![(self.x.key.as_str(), x)];
        if let (Some(axis), Some(y)) = (&self.y, y) {
            keys.push((axis.key.as_str(), y));
        }
        keys.sort_by_key(|(k, _)| k.starts_with("route."));
        for (k, v) in keys {
            set_key(&mut c, k, v)?;
        }
        Ok(c)
    }

    /// About how many CPU seconds the points `indices` take on `base` ([`Answer::cpu_estimate_s`]),
    /// each at most `cap_s` (a point given up on after that long): at most
    /// [`ESTIMATE_SAMPLES`] of them, evenly spread, are estimated and the sum scaled to all.
    /// Points without an estimate (invalid ones) count as free.
    pub fn cpu_estimate_s(&self, base: &Config, indices: &[usize], cap_s: Option<f64>) -> f64 {
        if indices.is_empty() {
            return 0.0;
        }
        let every = indices.len().div_ceil(ESTIMATE_SAMPLES);
        let sampled: Vec<usize> = indices.iter().copied().step_by(every).collect();
        let sum: f64 = sampled
            .iter()
            .filter_map(|&i| {
                let c = self.config_at(base, i).ok()?;
                c.validate().ok()?;
                let s = self.answer.cpu_estimate_s(&c)?;
                Some(cap_s.map_or(s, |cap| s.min(cap)))
            })
            .sum();
        sum * indices.len() as f64 / sampled.len() as f64
    }

    /// Evaluate point `index` on `base`.
    pub fn evaluate(&self, base: &Config, index: usize) -> MapRow {
        let (x, y) = self.point(index);
        let outcome = match self.config_at(base, index) {
            Ok(c) => self.answer.evaluate(&c),
            Err(e) => PointOutcome::none(Status::Invalid, e),
        };
        MapRow {
            index,
            x,
            y,
            outcome,
        }
    }
}

/// A map's own fault (an axis, a key, a file to merge): bad input, shown whole. Its message
/// already leads with the flag or key it is about; no configuration key is set apart.
impl From<SweepError> for Problem {
    fn from(e: SweepError) -> Self {
        Problem::bad_input_unkeyed(e.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_set_and_read_back() {
        let mut c = Config::default();
        set_key(&mut c, "turn.ratio", 1.5).unwrap();
        set_key(&mut c, "dragon.benches", 50.0).unwrap();
        assert_eq!(c.turn.ratio, 1.5);
        assert_eq!(c.dragon.benches, 50);
        assert_eq!(get_key(&c, "dragon.width_m").unwrap(), Some(0.3));
        set_key(&mut c, "route.segment[2].ratio", 3.0).unwrap();
        assert_eq!(
            c.route.as_ref().unwrap().segment[1]["ratio"].as_float(),
            Some(3.0)
        );
    }

    #[test]
    fn bad_keys_say_why() {
        let mut c = Config::default();
        let e = set_key(&mut c, "turn.radius", 1.0).unwrap_err().0;
        assert_eq!(e, "turn.radius: unknown configuration key");
        let e = set_key(&mut c, "route.segment[1].turn", 1.0).unwrap_err().0;
        assert!(e.contains("not a numeric"), "{e}");
        let e = set_key(&mut c, "dragon.benches", 2.5).unwrap_err().0;
        assert!(e.contains("whole number"), "{e}");
        let e = set_key(&mut c, "route.segment[9].ratio", 1.0)
            .unwrap_err()
            .0;
        assert!(e.contains("3 segments"), "{e}");
    }

    #[test]
    fn estimates_grow_with_the_dragon_and_sample_large_maps() {
        let spec = MapSpec::new(
            Axis::parse("--x", "dragon.benches=2:10000:1").unwrap(),
            None,
            Answer::CollideTime,
        )
        .unwrap();
        let base = Config::default();
        let all: Vec<usize> = (0..spec.len()).collect();
        let whole = spec.cpu_estimate_s(&base, &all, None);
        let first = spec.cpu_estimate_s(&base, &all[..100], None);
        let last = spec.cpu_estimate_s(&base, &all[all.len() - 100..], None);
        assert!(last > 100.0 * first, "{first} s against {last} s");
        // Work grows with the handles, so the whole map is about half its largest points'.
        let mean_of_last = last / 100.0;
        let expected = mean_of_last * all.len() as f64 / 2.0;
        assert!(
            (whole / expected - 1.0).abs() < 0.05,
            "{whole} s against {expected} s"
        );
        // One contest collide: about 442 m of way in for 224 handles.
        let one = Answer::CollideTime.cpu_estimate_s(&base).unwrap();
        assert!((0.01..1.0).contains(&one), "{one} s");
        assert_eq!(Answer::TurnLength.cpu_estimate_s(&base), Some(0.0));
        // A timeout caps each point.
        let capped = spec.cpu_estimate_s(&base, &all, Some(1e-3));
        assert!(capped <= all.len() as f64 * 1e-3 * 1.001, "{capped}");
    }

    #[test]
    fn axis_values_print_exactly() {
        let a = Axis::parse("--x", "turn.ratio=1:2:0.1").unwrap();
        assert_eq!(a.values.len(), 11);
        assert_eq!(a.values[3].to_string(), "1.3");
        assert_eq!(a.values[10], 2.0);
        assert!(Axis::parse("--x", "turn.ratio=2:1:0.1").is_err());
        assert!(Axis::parse("--x", "turn.ratio=1:2:0").is_err());
        assert!(Axis::parse("--x", "dragon.benches=10:20:0.5").is_err());
    }
}
