//! The TOML configuration of interface.md: every key optional, contest values by default,
//! unknown keys rejected, every value validated with the key named in the error.

use dragon_core::solve::turnaround::Turnaround;
use dragon_core::{CoilIn, Dragon};

use dragon_core::solve::perform::Performance;
use dragon_core::solve::tempo::TempoLimits;
use dragon_core::solve::venue::Venue;
use dragon_core::{SegmentShape, TurnSense};

use crate::error::{self, bad, finite, positive, within};
pub use crate::error::{ConfigError, Wanted};
pub use crate::limits::table_columns;
use crate::limits::{
    self, HEAD_SPEED_RANGE_M_S, MAX_BENCHES, MAX_CONFIG_BYTES, MAX_FRAME_PX, MAX_LENGTH_M,
    MAX_START_TURN, MIN_ARC_FRACTION_OF_BENCH, MIN_FRAME_PX, RATIO_RANGE, short,
};
use crate::route::{Placement, RouteConfig, table_of};
use serde::{Deserialize, Serialize};

/// The `[dragon]` table.
#[derive(Clone, Debug, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct DragonConfig {
    /// Head + body sections + tail.
    pub benches: i64,
    /// Board length of the head.
    pub head_length_m: f64,
    /// Board length of every body bench and the tail.
    pub body_length_m: f64,
    /// Board width.
    pub width_m: f64,
    /// Hole centre to the nearest board end.
    pub hole_offset_m: f64,
}

impl Default for DragonConfig {
    fn default() -> Self {
        let d = Dragon::CONTEST;
        Self {
            benches: d.benches() as i64,
            head_length_m: d.head_length_m(),
            body_length_m: d.body_length_m(),
            width_m: d.width_m(),
            hole_offset_m: d.hole_offset_m(),
        }
    }
}

/// The `[coil]` table (questions 1–3).
#[derive(Clone, Debug, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct CoilConfig {
    /// Spiral pitch.
    pub pitch_m: f64,
    /// The head starts at θ = 2π·start_turn.
    pub start_turn: f64,
    /// Head speed.
    pub head_speed_m_s: f64,
    /// Last time of the question-1 table.
    pub duration_s: f64,
    /// Step of the question-1 table.
    pub step_s: f64,
}

impl Default for CoilConfig {
    fn default() -> Self {
        Self {
            pitch_m: 0.55,
            start_turn: 16.0,
            head_speed_m_s: 1.0,
            duration_s: 300.0,
            step_s: 1.0,
        }
    }
}

/// The `[turn]` table (questions 3–5).
#[derive(Clone, Debug, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct TurnConfig {
    /// Radius of the turnaround circle.
    pub radius_m: f64,
    /// Spiral pitch of the question-4 route.
    pub pitch_m: f64,
    /// Radius of the first arc over the radius of the second.
    pub ratio: f64,
    /// Head speed.
    pub head_speed_m_s: f64,
    /// First time of the question-4 table.
    pub from_s: f64,
    /// Last time of the question-4 table.
    pub to_s: f64,
    /// Step of the question-4 table.
    pub step_s: f64,
    /// Question-5 limit on every handle's speed.
    pub max_handle_speed_m_s: f64,
}

impl Default for TurnConfig {
    fn default() -> Self {
        Self {
            radius_m: 4.5,
            pitch_m: 1.7,
            ratio: 2.0,
            head_speed_m_s: 1.0,
            from_s: -100.0,
            to_s: 100.0,
            step_s: 1.0,
            max_handle_speed_m_s: 2.0,
        }
    }
}

/// The `[animate]` table: how `dragon animate` samples and draws the performance.
#[derive(Clone, Debug, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct AnimateConfig {
    /// Frames per second of playback.
    pub fps: f64,
    /// Seconds of performance shown per second of playback.
    pub speedup: f64,
    /// Frame width in pixels (GIF frames and the HTML canvas).
    pub width_px: i64,
    /// Frame height in pixels.
    pub height_px: i64,
    /// First moment shown, on the question-4 clock; `turn.from_s` when absent.
    pub from_s: Option<f64>,
    /// Last moment shown; `turn.to_s` when absent.
    pub to_s: Option<f64>,
}

impl Default for AnimateConfig {
    fn default() -> Self {
        Self {
            fps: 20.0,
            speedup: 10.0,
            width_px: 640,
            height_px: 640,
            from_s: None,
            to_s: None,
        }
    }
}

/// The whole configuration file.
#[derive(Clone, Debug, Default, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    /// The dragon.
    pub dragon: DragonConfig,
    /// Questions 1–3.
    pub coil: CoilConfig,
    /// Questions 3–5.
    pub turn: TurnConfig,
    /// The animation.
    pub animate: AnimateConfig,
    /// The route of `dragon perform` and friends; the contest route of question 4 if absent.
    pub route: Option<RouteConfig>,
    /// The tempo plan's limits (`dragon tempo`).
    pub tempo: crate::tempo::TempoConfig,
    /// The hall the dragon performs in, if given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub venue: Option<crate::venue::VenueConfig>,
}

/// A positive length up to [`MAX_LENGTH_M`].
fn length(key: &'static str, v: f64) -> Result<f64, ConfigError> {
    positive(key, v)?;
    within(key, v, (0.0, MAX_LENGTH_M), "m")
}

impl Config {
    /// Parse TOML text. `origin` names the source in messages; a fault of a route key
    /// (`route.segment[2].radius`) is cited with its line of `text`.
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, ConfigError> {
        Self::parse(text, origin).map_err(|e| error::cite_route_line(e, text, origin))
    }

    /// Parse TOML text that no one wrote as such (laid-over tables, a JSON object): its
    /// route keys are not cited by line, which would be of this text.
    pub fn from_written_toml(text: &str, origin: &str) -> Result<Self, ConfigError> {
        Self::parse(text, origin)
    }

    fn parse(text: &str, origin: &str) -> Result<Self, ConfigError> {
        let tables: toml::Table =
            toml::from_str(text).map_err(|e| toml_error(origin, text, None, &e))?;
        crate::shape::check_tables(&tables)?;
        let config: Config =
            toml::from_str(text).map_err(|e| toml_error(origin, text, Some(&tables), &e))?;
        config.validate()?;
        config.venue()?;
        if config.route.is_some() {
            config.performance()?;
        }
        Ok(config)
    }

    /// Read and parse a TOML file of at most [`MAX_CONFIG_BYTES`]. Anything but a regular file
    /// (a pipe, a device such as `/dev/zero`) is refused unread.
    pub fn load(path: &std::path::Path) -> Result<Self, ConfigError> {
        let (text, origin) = Self::read_text(path)?;
        Self::from_toml(&text, &origin)
    }

    /// The text of a configuration file of at most [`MAX_CONFIG_BYTES`], and the name it is
    /// cited by in messages (its path as given).
    pub fn read_text(path: &std::path::Path) -> Result<(String, String), ConfigError> {
        use crate::read::ReadError;
        let origin = path.display().to_string();
        let text = crate::read::read_text_capped(path, MAX_CONFIG_BYTES).map_err(|e| match e {
            ReadError::Io(e) => ConfigError::Read(origin.clone(), e),
            ReadError::TooLarge(_) => ConfigError::Parse(format!(
                "{origin}: {e}; a configuration is a short TOML file"
            )),
            ReadError::NotText => {
                ConfigError::Parse(format!("{origin}: not UTF-8 text, so not a TOML file"))
            }
            ReadError::NotRegular(kind) => ConfigError::Parse(format!(
                "{origin} is {kind}, not a regular file; a configuration is a TOML file"
            )),
        })?;
        Ok((text, origin))
    }

    /// Check every value, naming the key at fault, before any work starts.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let dragon = self.dragon()?;
        let handles = dragon.handles() as f64;
        let c = &self.coil;
        length("coil.pitch_m", c.pitch_m)?;
        positive("coil.start_turn", c.start_turn)?;
        within(
            "coil.start_turn",
            c.start_turn,
            (0.0, MAX_START_TURN),
            "turns",
        )?;
        within(
            "coil.head_speed_m_s",
            c.head_speed_m_s,
            HEAD_SPEED_RANGE_M_S,
            "m/s",
        )?;
        if !(c.duration_s.is_finite() && c.duration_s >= 0.0) {
            return Err(bad(
                "coil.duration_s",
                format!(
                    "must be a finite non-negative time, got {}",
                    short(c.duration_s)
                ),
            ));
        }
        positive("coil.step_s", c.step_s)?;
        table_columns("coil.step_s", 0.0, c.duration_s, c.step_s, handles)?;
        let t = &self.turn;
        length("turn.radius_m", t.radius_m)?;
        length("turn.pitch_m", t.pitch_m)?;
        within("turn.ratio", t.ratio, RATIO_RANGE, "")?;
        within(
            "turn.head_speed_m_s",
            t.head_speed_m_s,
            HEAD_SPEED_RANGE_M_S,
            "m/s",
        )?;
        finite("turn.from_s", t.from_s)?;
        finite("turn.to_s", t.to_s)?;
        if t.to_s < t.from_s {
            return Err(bad(
                "turn.to_s",
                format!(
                    "must not be before turn.from_s ({} < {})",
                    short(t.to_s),
                    short(t.from_s)
                ),
            ));
        }
        positive("turn.step_s", t.step_s)?;
        table_columns("turn.step_s", t.from_s, t.to_s, t.step_s, handles)?;
        within(
            "turn.max_handle_speed_m_s",
            t.max_handle_speed_m_s,
            HEAD_SPEED_RANGE_M_S,
            "m/s",
        )?;
        let a = &self.animate;
        within("animate.fps", a.fps, (0.1, 100.0), "frames per second")?;
        within("animate.speedup", a.speedup, (1e-3, 1e4), "")?;
        for (key, px) in [
            ("animate.width_px", a.width_px),
            ("animate.height_px", a.height_px),
        ] {
            // The frame needs room for its title, clock and scale bar: the drawing's own
            // range, checked here so the key is named.
            if !(MIN_FRAME_PX..=MAX_FRAME_PX).contains(&px) {
                return Err(bad(
                    key,
                    format!("must be between {MIN_FRAME_PX} and {MAX_FRAME_PX} pixels, got {px}"),
                ));
            }
        }
        for (key, v) in [("animate.from_s", a.from_s), ("animate.to_s", a.to_s)] {
            if let Some(v) = v {
                finite(key, v)?;
            }
        }
        if let (Some(from), Some(to)) = (a.from_s, a.to_s)
            && to <= from
        {
            return Err(bad(
                "animate.to_s",
                format!(
                    "must be after animate.from_s ({} ≤ {})",
                    short(to),
                    short(from)
                ),
            ));
        }
        Ok(())
    }

    /// Refuse a question-1 table (`result1.xlsx`) whose workbook would need more than
    /// [`MAX_TABLE_BYTES`](crate::limits::MAX_TABLE_BYTES) of memory to build, naming `coil.step_s`. Checked by the commands
    /// that write one; the others never build it.
    pub fn check_coil_table_memory(&self) -> Result<(), ConfigError> {
        let c = &self.coil;
        self.check_workbook_memory("coil.step_s", 0.0, c.duration_s, c.step_s)
    }

    /// Refuse a question-4 table (`result4.xlsx`) that would need more than
    /// [`MAX_TABLE_BYTES`](crate::limits::MAX_TABLE_BYTES) to build, naming `turn.step_s`.
    pub fn check_turn_table_memory(&self) -> Result<(), ConfigError> {
        let t = &self.turn;
        self.check_workbook_memory("turn.step_s", t.from_s, t.to_s, t.step_s)
    }

    /// The workbook of every handle from `from_s` to `to_s` every `step_s`, within the memory
    /// cap or refused naming `step_key`.
    fn check_workbook_memory(
        &self,
        step_key: &'static str,
        from_s: f64,
        to_s: f64,
        step_s: f64,
    ) -> Result<(), ConfigError> {
        let handles = self.dragon()?.handles() as f64;
        limits::check_workbook_memory(step_key, from_s, to_s, step_s, handles)
    }

    /// Check the animation's range and frame count (only `dragon animate` needs them).
    pub fn check_animation(&self, from_s: f64, to_s: f64) -> Result<usize, ConfigError> {
        limits::check_animation(self.animate.fps, self.animate.speedup, from_s, to_s)
    }

    /// The animated time range: `[animate]` from_s/to_s, else the question-4 table's.
    pub fn animation_range_s(&self) -> (f64, f64) {
        (
            self.animate.from_s.unwrap_or(self.turn.from_s),
            self.animate.to_s.unwrap_or(self.turn.to_s),
        )
    }

    /// The dragon described by `[dragon]`.
    pub fn dragon(&self) -> Result<Dragon, ConfigError> {
        let d = &self.dragon;
        if d.benches < 2 {
            return Err(bad(
                "dragon.benches",
                format!("a dragon needs at least 2 benches, got {}", d.benches),
            ));
        }
        if d.benches > MAX_BENCHES {
            return Err(bad(
                "dragon.benches",
                format!(
                    "at most {MAX_BENCHES} benches are supported, got {}",
                    d.benches
                ),
            ));
        }
        for (key, v) in [
            ("dragon.head_length_m", d.head_length_m),
            ("dragon.body_length_m", d.body_length_m),
            ("dragon.width_m", d.width_m),
            ("dragon.hole_offset_m", d.hole_offset_m),
        ] {
            length(key, v)?;
        }
        if 2.0 * d.hole_offset_m >= d.head_length_m.min(d.body_length_m) {
            return Err(bad(
                "dragon.hole_offset_m",
                format!(
                    "must be under half of the shortest board ({} m), got {}",
                    0.5 * d.head_length_m.min(d.body_length_m),
                    d.hole_offset_m
                ),
            ));
        }
        Dragon::new(
            d.benches as usize,
            d.head_length_m,
            d.body_length_m,
            d.width_m,
            d.hole_offset_m,
        )
        .map_err(|e| bad("dragon", e.to_string()))
    }

    /// The coil-in setting of questions 1–3.
    pub fn coil_in(&self) -> Result<CoilIn, ConfigError> {
        let setup = CoilIn {
            dragon: self.dragon()?,
            pitch_m: self.coil.pitch_m,
            start_turn: self.coil.start_turn,
            head_speed_m_s: self.coil.head_speed_m_s,
        };
        setup.validate()?;
        Ok(setup)
    }

    /// Refuse contact searches along the coil-in at each of `pitches` whose estimated work
    /// passes [`MAX_SEARCH_HANDLE_M`](limits::MAX_SEARCH_HANDLE_M), naming the key that makes
    /// it large ([`limits::check_search_work`]).
    pub fn check_search_work(&self, pitches: &[f64], pitches_key: &str) -> Result<(), ConfigError> {
        limits::check_search_work(&self.coil_in()?, pitches, pitches_key)
    }

    /// Refuse a shortest-turn search whose passages are estimated past
    /// [`MAX_PASSAGE_HANDLE_M`](limits::MAX_PASSAGE_HANDLE_M).
    pub fn check_shortest_work(&self) -> Result<(), ConfigError> {
        limits::check_shortest_work(&self.turnaround()?)
    }

    /// The turnaround setting of questions 4–5.
    pub fn turnaround(&self) -> Result<Turnaround, ConfigError> {
        let t = &self.turn;
        let setup = Turnaround {
            dragon: self.dragon()?,
            pitch_m: t.pitch_m,
            radius_m: t.radius_m,
            ratio: t.ratio,
            head_speed_m_s: t.head_speed_m_s,
        };
        setup.validate()?;
        // As on any route: an arc of the turn far smaller than a bench is a turn the chain
        // cannot follow, refused before the searches shrink their steps without end.
        let dragon = setup.dragon;
        let spacing_m = dragon.spacing_m(0).min(dragon.spacing_m(1));
        let smallest_m = MIN_ARC_FRACTION_OF_BENCH * spacing_m;
        let geometry = setup.geometry()?;
        let radius_m = geometry
            .arcs()
            .iter()
            .map(|a| a.radius_m)
            .fold(f64::INFINITY, f64::min);
        if radius_m < smallest_m {
            let key = if t.radius_m < spacing_m {
                "turn.radius_m"
            } else {
                "turn.ratio"
            };
            return Err(bad(
                key,
                format!(
                    "gives an arc of radius {} m, far smaller than a bench ({} m between handles): the chain cannot follow it; an arc needs a radius of at least {} m",
                    short(radius_m),
                    short(spacing_m),
                    short(smallest_m)
                ),
            ));
        }
        Ok(setup)
    }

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
        self.route_config().described_segments()
    }

    /// The dragon performing the route in force, every key checked.
    pub fn performance(&self) -> Result<Performance, ConfigError> {
        let r = self.route_config();
        r.performance(self.dragon()?, self.route.is_none())
    }

    /// The limits of `[tempo]`, with the handle limit of the route in force by default.
    pub fn tempo_limits(&self) -> TempoLimits {
        self.tempo.limits(self.route_config().max_handle_speed_m_s)
    }

    /// The hall of `[venue]`, if the configuration has one, every key checked.
    pub fn venue(&self) -> Result<Option<Venue>, ConfigError> {
        let Some(v) = &self.venue else {
            let r = self.route_config();
            for (key, at) in [("route.start_at", r.start_at), ("route.end_at", r.end_at)] {
                if at == Placement::Entrance {
                    return Err(bad(
                        key,
                        "\"entrance\" comes in through the venue's door: give a [venue] with an entrance",
                    ));
                }
            }
            return Ok(None);
        };
        let longest = self.dragon.head_length_m.max(self.dragon.body_length_m);
        let mut venue = v.venue(longest)?;
        let r = self.route_config();
        if r.start_at == Placement::Entrance || r.end_at == Placement::Entrance {
            crate::entrance::check_door(&r, &venue, self.dragon.width_m)?;
            venue.door_open = true;
        }
        Ok(Some(venue))
    }

    /// A configuration from a JSON object with the TOML file's tables and keys (the explorer's
    /// requests, the Python package's dicts). It is read through the TOML loader, so it is
    /// checked by the same code and fails with the same messages.
    pub fn from_json(value: &serde_json::Value) -> Result<Self, ConfigError> {
        if value.is_null() {
            return Ok(Self::default());
        }
        if !value.is_object() {
            return Err(ConfigError::Parse(
                "config: must be an object of tables (dragon, coil, turn, ...)".into(),
            ));
        }
        let text = toml::to_string(value).map_err(|e| {
            ConfigError::Parse(format!(
                "config: {}",
                e.to_string().trim().replace('\n', " ")
            ))
        })?;
        Self::from_written_toml(&text, "config")
    }
}

/// toml's messages span several lines with a source excerpt; keep one line, and name the
/// key at fault when the error points at one (`coil.pitch_m`, `route.segment[2].radius_m`).
/// A type fault at a key whose value the parsed `tables` hold is a
/// [`ConfigError::WrongType`], with the value's kind in TOML's words.
fn toml_error(
    origin: &str,
    text: &str,
    tables: Option<&toml::Table>,
    e: &toml::de::Error,
) -> ConfigError {
    let message = e.message().trim().replace('\n', " ");
    let Some(span) = e.span() else {
        return ConfigError::Parse(format!("{origin}: {message}"));
    };
    let at = span.start.min(text.len());
    let line = 1 + text[..at].matches('\n').count();
    if let Some((typed, known)) = crate::suggest::from_serde_message(&message) {
        // The key as written, with the table it is in: `coil.pitch`, or `coill` at the top.
        // The error points at the key's line (`coil.pitch`) or at its table's header.
        let table = match error::key_at(text, at) {
            Some(k) if k == typed => None,
            Some(k) => Some(match k.strip_suffix(&format!(".{typed}")) {
                Some(t) => t.to_string(),
                None => k,
            }),
            None => None,
        };
        let (key, of) = match table {
            Some(t) => (format!("{t}.{typed}"), format!("[{t}]")),
            None => (typed.to_string(), "the configuration".to_string()),
        };
        let reason = crate::suggest::unknown_key(typed, &known, &of);
        return ConfigError::Parse(format!("{key}: {reason} ({origin} line {line})"));
    }
    let Some(key) = error::key_at(text, at).filter(|key| !message.contains(key)) else {
        return ConfigError::Parse(format!("{origin} line {line}: {message}"));
    };
    let value = tables.and_then(|t| crate::shape::value_at(t, &key));
    let expected = message
        .strip_prefix("invalid type: ")
        .and_then(|rest| rest.split_once(", expected "));
    match (value, expected) {
        (Some(value), Some((_, expected))) => ConfigError::WrongType {
            key,
            wants: Wanted::from_serde(expected),
            holds: crate::shape::toml_kind(value).to_string(),
            at: Some(format!("{origin} line {line}")),
        },
        _ => ConfigError::Parse(format!("{key}: {message} ({origin} line {line})")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_file_gives_contest_values() {
        let c = Config::from_toml("", "test").unwrap();
        assert_eq!(c, Config::default());
        assert_eq!(c.dragon().unwrap(), Dragon::CONTEST);
    }

    #[test]
    fn json_config_is_checked_like_toml() {
        let c = Config::from_json(&serde_json::json!({ "coil": { "pitch_m": 0.6 } })).unwrap();
        assert_eq!(c.coil.pitch_m, 0.6);
        assert_eq!(
            Config::from_json(&serde_json::Value::Null).unwrap(),
            Config::default()
        );
        let e = Config::from_json(&serde_json::json!({ "coil": { "pitch_m": -1.0 } }))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("coil.pitch_m"), "{e}");
        let e = Config::from_json(&serde_json::json!({ "coil": { "pitch": 1.0 } }))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("coil.pitch: unknown key of [coil]; did you mean `pitch_m`?"),
            "{e}"
        );
    }

    #[test]
    fn type_errors_name_their_key() {
        let e = Config::from_toml("[coil]\npitch_m = \"0.55\"\n", "test")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("coil.pitch_m: "), "{e}");
        let text = "[route]\n[[route.segment]]\nkind = \"line\"\nlength_m = 1.0\n[[route.segment]]\nkind = \"arc\"\nradius_m = \"big\"\n";
        let e = Config::from_toml(text, "test").unwrap_err().to_string();
        assert!(e.starts_with("route.segment[2].radius_m: "), "{e}");
        let e = Config::from_json(&serde_json::json!({ "turn": { "ratio": "two" } }))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("turn.ratio: "), "{e}");
    }

    #[test]
    fn unknown_key_is_named_with_the_key_meant_and_its_line() {
        let e = Config::from_toml("[coil]\npitch = 0.5\n", "c.toml")
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "coil.pitch: unknown key of [coil]; did you mean `pitch_m`? (c.toml line 2)"
        );
        let e = Config::from_toml(
            "[dragon]\nbenches = 50\n\n[coill]\npitch_m = 0.5\n",
            "c.toml",
        )
        .unwrap_err()
        .to_string();
        assert_eq!(
            e,
            "coill: unknown key of the configuration; did you mean `coil`? (c.toml line 4)"
        );
        let e = Config::from_toml("[turn]\ncolour = 1\n", "c.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("turn.colour: unknown key of [turn], which takes `radius_m`"),
            "{e}"
        );
        // A route segment's typo the same way, with its file and line.
        let text = "[route]\n[[route.segment]]\nkind = \"line\"\nlength_m = 1.0\n\n\
                    [[route.segment]]\nkind = \"arc\"\nradius = 5.0\nangle_deg = 90.0\n";
        let e = Config::from_toml(text, "r.toml").unwrap_err().to_string();
        assert_eq!(
            e,
            "route.segment[2].radius: unknown key of an arc segment; did you mean `radius_m`? \
             (r.toml line 8)"
        );
        // A key the segment lacks is cited at the segment's header.
        let text = "[route]\n[[route.segment]]\nkind = \"line\"\n";
        let e = Config::from_toml(text, "r.toml").unwrap_err().to_string();
        assert_eq!(
            e,
            "route.segment[1].length_m: a line segment needs it (r.toml line 2)"
        );
    }

    #[test]
    fn bad_values_name_their_key() {
        for (text, key) in [
            ("[coil]\npitch_m = -1.0", "coil.pitch_m"),
            ("[coil]\npitch_m = nan", "coil.pitch_m"),
            ("[dragon]\nbenches = 1", "dragon.benches"),
            ("[dragon]\nhole_offset_m = 2.0", "dragon.hole_offset_m"),
            ("[turn]\nratio = 0.0", "turn.ratio"),
            ("[turn]\nfrom_s = 10.0\nto_s = 0.0", "turn.to_s"),
            ("[animate]\nfps = 0.0", "animate.fps"),
            ("[animate]\nwidth_px = 10", "animate.width_px"),
            ("[animate]\nfrom_s = 5.0\nto_s = 1.0", "animate.to_s"),
        ] {
            let e = Config::from_toml(text, "test").unwrap_err().to_string();
            assert!(e.starts_with(key), "{text}: {e}");
        }
    }
}
