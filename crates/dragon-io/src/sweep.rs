//! Design maps: one answer of the solvers over a grid of one or two configuration keys.
//!
//! This module holds everything of `dragon map` that is not the command line: numeric
//! configuration keys addressed by their dotted names (`turn.radius_m`,
//! `route.segment[2].radius_m`), the answer kinds (`max-speed.head_speed_m_s`, …) and how one
//! point is evaluated, and the axes `KEY=FROM:TO:STEP` and the grid they span. The map's files
//! are in [`crate::map_file`]. A point never stops a map: an invalid configuration, a question
//! without an answer and a solver failure are each a [`Status`] with its reason.

use dragon_core::ContactOptions;
use dragon_core::solve::max_speed::max_head_speed;
use dragon_core::solve::min_pitch::{SearchOptions, evaluate_pitch, min_pitch_with};
use dragon_core::solve::perform::PerformError;
use dragon_core::solve::terminate::{Outcome as Termination, termination};
use dragon_core::solve::turnaround::{ShortestOptions, shortest_turn};

use crate::config::Config;
use crate::document::pitch_problem;
use crate::keys::input_message;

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

/// A numeric value inside a [`Config`], found by its key.
enum Slot<'a> {
    Real(&'a mut f64),
    Optional(&'a mut Option<f64>),
    Whole(&'a mut i64),
}

/// Keys of a table that hold text or lists: named so the error says "not numeric".
const TEXT_KEYS: [&str; 6] = [
    "route.name",
    "route.start",
    "route.segment",
    "kind",
    "turn",
    "centre",
];

fn slot<'a>(config: &'a mut Config, key: &str) -> Result<Slot<'a>, SweepError> {
    let not_numeric = || err(format!("{key}: is not a numeric configuration key"));
    let unknown = || err(format!("{key}: unknown configuration key"));
    let (table, field) = key.split_once('.').unwrap_or((key, ""));
    if table == "route" && config.route.is_none() {
        config.route = Some(config.route_config());
    }
    Ok(match (table, field) {
        ("dragon", "benches") => Slot::Whole(&mut config.dragon.benches),
        ("dragon", "head_length_m") => Slot::Real(&mut config.dragon.head_length_m),
        ("dragon", "body_length_m") => Slot::Real(&mut config.dragon.body_length_m),
        ("dragon", "width_m") => Slot::Real(&mut config.dragon.width_m),
        ("dragon", "hole_offset_m") => Slot::Real(&mut config.dragon.hole_offset_m),
        ("coil", "pitch_m") => Slot::Real(&mut config.coil.pitch_m),
        ("coil", "start_turn") => Slot::Real(&mut config.coil.start_turn),
        ("coil", "head_speed_m_s") => Slot::Real(&mut config.coil.head_speed_m_s),
        ("coil", "duration_s") => Slot::Real(&mut config.coil.duration_s),
        ("coil", "step_s") => Slot::Real(&mut config.coil.step_s),
        ("turn", "radius_m") => Slot::Real(&mut config.turn.radius_m),
        ("turn", "pitch_m") => Slot::Real(&mut config.turn.pitch_m),
        ("turn", "ratio") => Slot::Real(&mut config.turn.ratio),
        ("turn", "head_speed_m_s") => Slot::Real(&mut config.turn.head_speed_m_s),
        ("turn", "from_s") => Slot::Real(&mut config.turn.from_s),
        ("turn", "to_s") => Slot::Real(&mut config.turn.to_s),
        ("turn", "step_s") => Slot::Real(&mut config.turn.step_s),
        ("turn", "max_handle_speed_m_s") => Slot::Real(&mut config.turn.max_handle_speed_m_s),
        ("animate", "fps") => Slot::Real(&mut config.animate.fps),
        ("animate", "speedup") => Slot::Real(&mut config.animate.speedup),
        ("animate", "width_px") => Slot::Whole(&mut config.animate.width_px),
        ("animate", "height_px") => Slot::Whole(&mut config.animate.height_px),
        ("animate", "from_s") => Slot::Optional(&mut config.animate.from_s),
        ("animate", "to_s") => Slot::Optional(&mut config.animate.to_s),
        ("route", _) => {
            let route = config
                .route
                .as_mut()
                .expect("the route was filled in above");
            match field {
                "head_speed_m_s" => Slot::Real(&mut route.head_speed_m_s),
                "heading_deg" => Slot::Real(&mut route.heading_deg),
                "clock_segment" => Slot::Whole(&mut route.clock_segment),
                "max_handle_speed_m_s" => Slot::Real(&mut route.max_handle_speed_m_s),
                "from_s" => Slot::Optional(&mut route.from_s),
                "to_s" => Slot::Optional(&mut route.to_s),
                "step_s" => Slot::Real(&mut route.step_s),
                _ if TEXT_KEYS.contains(&key) => return not_numeric(),
                _ => {
                    let Some((n, seg_field)) = segment_key(field) else {
                        return unknown();
                    };
                    let count = route.segment.len();
                    let Some(seg) = n.checked_sub(1).and_then(|i| route.segment.get_mut(i)) else {
                        return err(format!(
                            "{key}: the route has {count} segments, numbered from 1"
                        ));
                    };
                    match seg_field {
                        "pitch_m" => Slot::Optional(&mut seg.pitch_m),
                        "from_r_m" => Slot::Optional(&mut seg.from_r_m),
                        "to_r_m" => Slot::Optional(&mut seg.to_r_m),
                        "start_deg" => Slot::Optional(&mut seg.start_deg),
                        "ratio" => Slot::Optional(&mut seg.ratio),
                        "length_m" => Slot::Optional(&mut seg.length_m),
                        "radius_m" => Slot::Optional(&mut seg.radius_m),
                        "angle_deg" => Slot::Optional(&mut seg.angle_deg),
                        f if TEXT_KEYS.contains(&f) => return not_numeric(),
                        _ => return unknown(),
                    }
                }
            }
        }
        _ => return unknown(),
    })
}

/// `segment[N].field` → (N, field).
fn segment_key(field: &str) -> Option<(usize, &str)> {
    let rest = field.strip_prefix("segment[")?;
    let (n, rest) = rest.split_once(']')?;
    let f = rest.strip_prefix('.')?;
    Some((n.parse().ok()?, f))
}

/// Set the numeric configuration key `key` (dotted, as in the TOML file) to `value`.
///
/// A `route.*` key on a configuration without a `[route]` table first writes out the contest
/// route it stands for, so the key has something to change. Whole-number keys
/// (`dragon.benches`) refuse fractions. The value is not range-checked here:
/// [`Config::validate`] does that, naming the key.
pub fn set_key(config: &mut Config, key: &str, value: f64) -> Result<(), SweepError> {
    if !value.is_finite() {
        return err(format!("{key}: must be a finite number, got {value}"));
    }
    match slot(config, key)? {
        Slot::Real(v) => *v = value,
        Slot::Optional(v) => *v = Some(value),
        Slot::Whole(v) => {
            if value.fract() != 0.0 || value.abs() > 1e15 {
                return err(format!("{key}: must be a whole number, got {value}"));
            }
            *v = value as i64;
        }
    }
    Ok(())
}

/// The value of the numeric key `key`, `None` when an optional key is unset.
pub fn get_key(config: &Config, key: &str) -> Result<Option<f64>, SweepError> {
    let mut c = config.clone();
    Ok(match slot(&mut c, key)? {
        Slot::Real(v) => Some(*v),
        Slot::Optional(v) => *v,
        Slot::Whole(v) => Some(*v as f64),
    })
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
        let invalid = |e: &dyn std::fmt::Display| P::none(Status::Invalid, e);
        let none = |e: &dyn std::fmt::Display| P::none(Status::NoAnswer, e);
        if let Err(e) = config.validate() {
            return invalid(&e);
        }
        match self {
            Self::CollideTime => {
                let setup = match config.coil_in() {
                    Ok(s) => s,
                    Err(e) => return invalid(&e),
                };
                match termination(&setup, &ContactOptions::default()) {
                    Ok(Termination::Contact(t)) => P::ok(t.contact.time_s),
                    Ok(Termination::ReachesCentre { time_s }) => none(&format_args!(
                        "the head reaches the centre at t = {time_s:.3} s before any contact"
                    )),
                    Err(e) => invalid(&input_message(&e)),
                }
            }
            Self::MinPitch => {
                let problem = match pitch_problem(config) {
                    Ok(p) => p,
                    Err(e) => return invalid(&e),
                };
                // One pitch at a time: the map runs its points in parallel already, and the
                // search walks fewer pitches with batches of one.
                let opts = SearchOptions::default_for(&problem);
                let contact = ContactOptions::default();
                let found = min_pitch_with(&problem, &opts, |pitches| {
                    pitches
                        .iter()
                        .map(|&p| evaluate_pitch(&problem, p, None, &contact))
                        .collect()
                });
                match found {
                    Ok(r) => P::ok(r.pitch_m),
                    Err(e) => none(&e.reason),
                }
            }
            Self::TurnLength | Self::ShortestRadius | Self::MaxSpeed => {
                let setup = match config.turnaround() {
                    Ok(s) => s,
                    Err(e) => return invalid(&e),
                };
                let answer = match self {
                    Self::TurnLength => setup.geometry().map(|g| g.length_m()),
                    Self::ShortestRadius => {
                        shortest_turn(&setup, &ShortestOptions::default()).map(|s| s.radius_m)
                    }
                    _ => max_head_speed(&setup, config.turn.max_handle_speed_m_s)
                        .map(|m| m.head_speed_m_s),
                };
                match answer {
                    Ok(v) => P::ok(v),
                    Err(e) => none(&e.reason),
                }
            }
            Self::PerformSpeedLimit | Self::PerformFirstContact => {
                let p = match config.performance() {
                    Ok(p) => p,
                    Err(e) => return invalid(&e),
                };
                let report = match dragon_core::solve::perform::perform(&p, &mut |_, _| {}) {
                    Ok(r) => r,
                    Err(PerformError::Contact(e)) => return P::none(Status::Failed, e),
                    Err(e) => return invalid(&e),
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
        assert_eq!(c.route.as_ref().unwrap().segment[1].ratio, Some(3.0));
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
