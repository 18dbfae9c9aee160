//! The TOML configuration of interface.md: every key optional, contest values by default,
//! unknown keys rejected, every value validated with the key named in the error.

use dragon_core::solve::turnaround::Turnaround;
use dragon_core::{CoilIn, Dragon, InputError};

use crate::limits::{
    HEAD_SPEED_RANGE_M_S, MAX_BENCHES, MAX_CONFIG_BYTES, MAX_FRAME_PX, MAX_FRAMES, MAX_LENGTH_M,
    MAX_PASSAGE_HANDLE_M, MAX_SEARCH_HANDLE_M, MAX_SEARCH_TRAVEL_M, MAX_START_TURN,
    MAX_TABLE_BYTES, MAX_TABLE_CELLS, MIN_FRAME_PX, RATIO_RANGE, SEARCH_PITCHES,
    TABLE_BYTES_PER_CELL, XLSX_MAX_COLUMNS, short, short_count,
};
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
    pub route: Option<crate::route::RouteConfig>,
    /// The tempo plan's limits (`dragon tempo`).
    pub tempo: crate::tempo::TempoConfig,
    /// The hall the dragon performs in, if given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub venue: Option<crate::venue::VenueConfig>,
}

/// Why a configuration could not be used.
#[derive(Debug)]
pub enum ConfigError {
    /// The file could not be read.
    Read(String, std::io::Error),
    /// The TOML is malformed or has unknown keys or wrong types.
    Parse(String),
    /// A value is out of range.
    Invalid(InputError),
    /// A value is unusable, with its key (e.g. `coil.pitch_m`, `route.segment[2].radius_m`).
    Value {
        /// The key.
        key: String,
        /// Why.
        reason: String,
    },
    /// A value of the wrong type: what the key takes and what it holds, so that each front
    /// end can word them itself (TOML's words here, Python's in the Python package).
    WrongType {
        /// The key (`coil.pitch_m`, `route.segment[2].length_m`, or a table's name).
        key: String,
        /// What the key takes.
        wants: Wanted,
        /// What it holds: a TOML kind ("a float", "a date-time"), or the value as written.
        holds: String,
        /// Where in the source, if known (`config.toml line 3`).
        at: Option<String>,
    },
}

/// What a key takes, for a [`ConfigError::WrongType`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Wanted {
    /// A table, written `[key]`.
    Table,
    /// An array of tables, written `[[key]]`.
    ArrayOfTables,
    /// A number.
    Number,
    /// A whole number.
    Integer,
    /// A whole number, 0 or more.
    Count,
    /// `true` or `false`.
    Boolean,
    /// A string.
    Text,
    /// An array of this many numbers.
    Numbers(usize),
    /// An array.
    Array,
    /// Anything else, in the reader's own words.
    Other(String),
}

impl Wanted {
    /// What serde says it expected (`f64`, `i64`, `a sequence`, `struct CoilConfig`).
    pub fn from_serde(expected: &str) -> Self {
        let expected = expected.trim();
        match expected {
            "f64" | "f32" => Self::Number,
            "i8" | "i16" | "i32" | "i64" | "isize" => Self::Integer,
            "u8" | "u16" | "u32" | "u64" | "usize" => Self::Count,
            "a boolean" | "bool" => Self::Boolean,
            "a string" | "a borrowed string" => Self::Text,
            "a sequence" => Self::Array,
            _ if expected.starts_with("struct ") || expected.ends_with("map") => Self::Table,
            _ => match expected
                .strip_prefix("an array of length ")
                .and_then(|n| n.parse().ok())
            {
                Some(n) => Self::Numbers(n),
                None => Self::Other(expected.to_string()),
            },
        }
    }

    /// In TOML's words, for `key` (`a table [coil]`, `an integer`).
    pub fn in_toml_words(&self, key: &str) -> String {
        match self {
            Self::Table => format!("a table [{key}]"),
            Self::ArrayOfTables => format!("an array of tables [[{key}]]"),
            Self::Number => "a number".into(),
            Self::Integer => "an integer".into(),
            Self::Count => "an integer, 0 or more".into(),
            Self::Boolean => "a boolean".into(),
            Self::Text => "a string".into(),
            Self::Numbers(n) => format!("an array of {n} numbers"),
            Self::Array => "an array".into(),
            Self::Other(words) => words.clone(),
        }
    }
}

impl std::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Whatever wrote a number into the message (TOML's echo of a value, a core reason),
        // no 300-digit number reaches the line.
        let line = match self {
            Self::Read(path, e) => format!("cannot read configuration {path}: {e}"),
            Self::Parse(msg) => msg.clone(),
            Self::Invalid(e) => crate::keys::input_message(e),
            Self::Value { .. } | Self::WrongType { .. } => {
                let (key, reason) = self.keyed().unwrap_or_default();
                format!("{key}: {reason}")
            }
        };
        f.write_str(&crate::limits::readable_numbers(&line))
    }
}

impl ConfigError {
    /// The key at fault and why, for an error that names one.
    pub fn keyed(&self) -> Option<(String, String)> {
        match self {
            Self::Value { key, reason } => Some((key.clone(), reason.clone())),
            Self::WrongType {
                key,
                wants,
                holds,
                at,
            } => {
                let at = at.as_ref().map_or(String::new(), |a| format!(" ({a})"));
                let reason = format!("must be {}, got {holds}{at}", wants.in_toml_words(key));
                Some((key.clone(), reason))
            }
            Self::Read(..) | Self::Parse(_) | Self::Invalid(_) => None,
        }
    }
}

impl std::error::Error for ConfigError {}

impl From<InputError> for ConfigError {
    fn from(e: InputError) -> Self {
        Self::Invalid(e)
    }
}

/// A bad value of configuration key `key`.
fn bad(key: &str, reason: impl Into<String>) -> ConfigError {
    ConfigError::Value {
        key: key.into(),
        reason: reason.into(),
    }
}

fn finite(key: &'static str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(bad(
            key,
            format!("must be a finite number, got {}", short(v)),
        ))
    }
}

fn positive(key: &'static str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bad(
            key,
            format!("must be a finite positive number, got {}", short(v)),
        ))
    }
}

/// A finite value in `[lo, hi]`.
fn within(key: &'static str, v: f64, (lo, hi): (f64, f64), unit: &str) -> Result<f64, ConfigError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        Err(bad(
            key,
            format!(
                "must be between {} and {} {unit}, got {}",
                short(lo),
                short(hi),
                short(v)
            ),
        ))
    }
}

/// A positive length up to [`MAX_LENGTH_M`].
fn length(key: &'static str, v: f64) -> Result<f64, ConfigError> {
    positive(key, v)?;
    within(key, v, (0.0, MAX_LENGTH_M), "m")
}

/// The columns of a table from `from` to `to` every `step`, refused past what a result
/// workbook can hold: Excel's columns, and [`MAX_TABLE_CELLS`] cells for `handles` handles.
pub fn table_columns(
    key: &'static str,
    from: f64,
    to: f64,
    step: f64,
    handles: f64,
) -> Result<f64, ConfigError> {
    let columns = ((to - from) / step).floor() + 1.0;
    if columns + 1.0 > XLSX_MAX_COLUMNS {
        return Err(bad(
            key,
            format!(
                "gives {} table columns; a result sheet holds at most {} (raise the step or shorten the range)",
                short(columns),
                XLSX_MAX_COLUMNS - 1.0
            ),
        ));
    }
    let cells = columns * handles * 3.0;
    if cells > MAX_TABLE_CELLS {
        return Err(bad(
            key,
            format!(
                "gives {} cells for {} handles; at most {} are written (raise the step)",
                short(cells),
                handles,
                short(MAX_TABLE_CELLS)
            ),
        ));
    }
    Ok(columns)
}

/// Bytes in a mebibyte, for messages.
const MIB: f64 = 1024.0 * 1024.0;

impl Config {
    /// Parse TOML text. `origin` names the source in messages; a fault of a route key
    /// (`route.segment[2].radius`) is cited with its line of `text`.
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, ConfigError> {
        Self::parse(text, origin).map_err(|e| cite_route_line(e, text, origin))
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
    /// [`MAX_TABLE_BYTES`] of memory to build, naming `coil.step_s`. Checked by the commands
    /// that write one; the others never build it.
    pub fn check_coil_table_memory(&self) -> Result<(), ConfigError> {
        let c = &self.coil;
        self.check_workbook_memory("coil.step_s", 0.0, c.duration_s, c.step_s)
    }

    /// Refuse a question-4 table (`result4.xlsx`) that would need more than
    /// [`MAX_TABLE_BYTES`] to build, naming `turn.step_s`.
    pub fn check_turn_table_memory(&self) -> Result<(), ConfigError> {
        let t = &self.turn;
        self.check_workbook_memory("turn.step_s", t.from_s, t.to_s, t.step_s)
    }

    /// The workbook of every handle from `from_s` to `to_s` every `step_s` (x, y and speed for
    /// each), within the memory cap or refused naming `step_key`.
    fn check_workbook_memory(
        &self,
        step_key: &'static str,
        from_s: f64,
        to_s: f64,
        step_s: f64,
    ) -> Result<(), ConfigError> {
        let handles = self.dragon()?.handles() as f64;
        let cells = (((to_s - from_s) / step_s).floor() + 1.0) * handles * 3.0;
        let bytes = cells * TABLE_BYTES_PER_CELL;
        if bytes > MAX_TABLE_BYTES {
            return Err(bad(
                step_key,
                format!(
                    "gives {} cells for {} handles, about {} MiB of memory to build the workbook; at most {} MiB (raise the step)",
                    short(cells),
                    handles,
                    (bytes / MIB).ceil(),
                    MAX_TABLE_BYTES / MIB
                ),
            ));
        }
        Ok(())
    }

    /// Check the animation's range and frame count (only `dragon animate` needs them).
    pub fn check_animation(&self, from_s: f64, to_s: f64) -> Result<usize, ConfigError> {
        let a = &self.animate;
        finite("animate.from_s", from_s)?;
        finite("animate.to_s", to_s)?;
        if to_s <= from_s {
            return Err(bad(
                "animate.to_s",
                format!(
                    "must be after animate.from_s ({} ≤ {})",
                    short(to_s),
                    short(from_s)
                ),
            ));
        }
        let frames = (to_s - from_s) * a.fps / a.speedup;
        if frames > MAX_FRAMES {
            return Err(bad(
                "animate.speedup",
                format!(
                    "{} s at {} frames per second and speedup {} gives {} frames; at most {} are drawn (raise animate.speedup or lower animate.fps)",
                    short(to_s - from_s),
                    short(a.fps),
                    short(a.speedup),
                    short(frames.ceil()),
                    MAX_FRAMES
                ),
            ));
        }
        Ok(frames.ceil() as usize + 1)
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

    /// Refuse contact searches along the coil-in at each of `pitches` (one for question 2,
    /// a pitch search's grid or a scan for question 3) whose estimated work passes
    /// [`MAX_SEARCH_HANDLE_M`], naming the key that makes it large: the dragon, the way in
    /// (start turn or pitch), or `pitches_key`, the flag or key that chose the pitches.
    pub fn check_search_work(&self, pitches: &[f64], pitches_key: &str) -> Result<(), ConfigError> {
        let coil = self.coil_in()?;
        let works: Vec<_> = pitches
            .iter()
            .map(|&pitch_m| CoilIn { pitch_m, ..coil }.work_estimate())
            .collect();
        let contest = CoilIn::CONTEST.work_estimate();
        if let Some(w) = works.iter().find(|w| w.head_travel_m > MAX_SEARCH_TRAVEL_M) {
            // The way is π·pitch·N²: name the factor that is further from the contest's.
            let turns = (coil.start_turn / CoilIn::CONTEST.start_turn).powi(2);
            let key = if turns * contest.head_travel_m >= w.head_travel_m / turns {
                "coil.start_turn"
            } else if pitches.len() == 1 {
                "coil.pitch_m"
            } else {
                pitches_key
            };
            return Err(bad(
                key,
                format!(
                    "the head's way in is {} m, longer than the {} m a contact search walks",
                    short_count(w.head_travel_m),
                    short_count(MAX_SEARCH_TRAVEL_M)
                ),
            ));
        }
        let total: f64 = works.iter().map(|w| w.handle_m()).sum();
        if total <= MAX_SEARCH_HANDLE_M {
            return Ok(());
        }
        let travel_m = works.iter().map(|w| w.head_travel_m).sum::<f64>() / works.len() as f64;
        let factors = [
            (
                coil.dragon.handles() as f64 / contest.handles as f64,
                "dragon.benches",
            ),
            (
                (coil.start_turn / CoilIn::CONTEST.start_turn).powi(2),
                "coil.start_turn",
            ),
            (
                travel_m / contest.head_travel_m / (coil.start_turn / 16.0).powi(2),
                if pitches.len() == 1 {
                    "coil.pitch_m"
                } else {
                    pitches_key
                },
            ),
            (pitches.len() as f64 / SEARCH_PITCHES, pitches_key),
        ];
        let key = factors
            .iter()
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map_or(pitches_key, |f| f.1);
        Err(bad(
            key,
            format!(
                "the contact search needs about {} handle-metres ({} pitch{} × {} m of head travel × {} handles); at most {} are computed",
                short_count(total),
                pitches.len(),
                if pitches.len() == 1 { "" } else { "es" },
                short_count(travel_m),
                coil.dragon.handles(),
                short_count(MAX_SEARCH_HANDLE_M)
            ),
        ))
    }

    /// Refuse a shortest-turn search whose passages are estimated past
    /// [`MAX_PASSAGE_HANDLE_M`]: the passage grows with the dragon, so the key is
    /// `dragon.benches`.
    pub fn check_shortest_work(&self) -> Result<(), ConfigError> {
        let work = self
            .turnaround()?
            .passage_work_estimate()
            .map_err(ConfigError::Invalid)?;
        if work.handle_m() <= MAX_PASSAGE_HANDLE_M {
            return Ok(());
        }
        Err(bad(
            "dragon.benches",
            format!(
                "the shortest-turn search needs about {} handle-metres a passage ({} m of head travel × {} handles); at most {} are computed",
                short_count(work.handle_m()),
                short_count(work.head_travel_m),
                work.handles,
                short_count(MAX_PASSAGE_HANDLE_M)
            ),
        ))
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
        let smallest_m = crate::limits::MIN_ARC_FRACTION_OF_BENCH * spacing_m;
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
        let table = match key_at(text, at) {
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
    let Some(key) = key_at(text, at).filter(|key| !message.contains(key)) else {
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

/// A fault of a key of `[route]` (a segment's, found after the tables were read) with the
/// line of `text` that holds it: the key's own line, or for a key the segment lacks its
/// `[[route.segment]]` line.
fn cite_route_line(e: ConfigError, text: &str, origin: &str) -> ConfigError {
    let line_of = |key: &str| {
        let (table, _) = key.rsplit_once('.')?;
        line_of_key(text, key).or_else(|| line_of_key(text, table))
    };
    match e {
        ConfigError::Value { key, reason } if key.starts_with("route.") => {
            let cited = reason.contains(&format!("{origin} line "));
            match line_of(&key).filter(|_| !cited) {
                Some(line) => ConfigError::Value {
                    reason: format!("{reason} ({origin} line {line})"),
                    key,
                },
                None => ConfigError::Value { key, reason },
            }
        }
        ConfigError::WrongType {
            key,
            wants,
            holds,
            at: None,
        } if key.starts_with("route.") => ConfigError::WrongType {
            at: line_of(&key).map(|line| format!("{origin} line {line}")),
            key,
            wants,
            holds,
        },
        other => other,
    }
}

/// The line (from 1) of a TOML text where the dotted `key` (`route.segment[2].radius_m`) is
/// written, or where the table `key` (`route.segment[2]`) opens; the inverse of [`key_at`].
fn line_of_key(text: &str, key: &str) -> Option<usize> {
    let mut table = String::new();
    let mut counts: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if let Some(name) = line.strip_prefix("[[").and_then(|l| l.split("]]").next()) {
            let name = name.trim().to_string();
            let n = counts.entry(name.clone()).or_insert(0);
            *n += 1;
            table = format!("{name}[{n}]");
            if table == key {
                return Some(i + 1);
            }
            continue;
        }
        if let Some(name) = line.strip_prefix('[').and_then(|l| l.split(']').next()) {
            table = name.trim().to_string();
            if table == key {
                return Some(i + 1);
            }
            continue;
        }
        let Some((name, _)) = line.split_once('=') else {
            continue;
        };
        let name = name.trim().trim_matches('"');
        let dotted = if table.is_empty() {
            name.to_string()
        } else {
            format!("{table}.{name}")
        };
        if dotted == key {
            return Some(i + 1);
        }
    }
    None
}

/// The dotted key whose line holds byte `at` of a TOML text: the table header above it (an
/// array of tables counted from 1) and the key on that line.
fn key_at(text: &str, at: usize) -> Option<String> {
    let mut table = String::new();
    let mut counts: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    let mut offset = 0;
    for raw in text.split_inclusive('\n') {
        let end = offset + raw.len();
        let line = raw.trim();
        if let Some(name) = line.strip_prefix("[[").and_then(|l| l.split("]]").next()) {
            let name = name.trim().to_string();
            let n = counts.entry(name.clone()).or_insert(0);
            *n += 1;
            table = format!("{name}[{n}]");
        } else if let Some(name) = line.strip_prefix('[').and_then(|l| l.split(']').next()) {
            table = name.trim().to_string();
        }
        if at < end || end == text.len() {
            let key = line.split('=').next()?.trim();
            if line.starts_with('[') || !line.contains('=') || key.is_empty() {
                return (!table.is_empty()).then_some(table);
            }
            return Some(if table.is_empty() {
                key.to_string()
            } else {
                format!("{table}.{key}")
            });
        }
        offset = end;
    }
    None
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
