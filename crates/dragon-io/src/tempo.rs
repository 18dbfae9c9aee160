//! The `[tempo]` table and the tempo plan's files: the limits `dragon tempo` plans under, the
//! sections and the drum, `tempo.csv`, and the whole-second table of the planned performance.

use dragon_core::solve::perform::Performance;
use dragon_core::solve::tempo::{SectionCount, TempoLimits, TempoPlan};
use dragon_core::{Formation, StateTable};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The `[tempo]` table.
#[derive(Clone, Debug, Deserialize, PartialEq, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct TempoConfig {
    /// The handle-speed limit; `route.max_handle_speed_m_s` when absent.
    pub max_handle_speed_m_s: Option<f64>,
    /// The largest rate of change of any handle's speed.
    pub max_handle_accel_m_s2: f64,
    /// An optional cap on the head's own speed.
    pub max_head_speed_m_s: Option<f64>,
    /// Start and end the span at rest.
    pub from_rest: bool,
    /// The largest distance between the plan's stations, in metres of head travel.
    pub station_step_m: f64,
    /// How many constant head speeds the plan to perform may have; absent: the exact plan.
    pub sections: Option<Sections>,
    /// The head carrier's step, m: a head speed v is 60·v / stride beats per minute.
    pub stride_m: f64,
    /// The beats in one bar of the drum.
    pub beats_per_bar: u32,
}

/// `tempo.sections`: a whole number of sections, or `"auto"`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sections {
    /// At most this many.
    AtMost(u64),
    /// The fewest within 2 % of the exact plan's time (at most 12).
    Auto,
}

impl Sections {
    /// The core's count; a count too large for the machine is kept too large.
    pub fn count(self) -> SectionCount {
        match self {
            Self::AtMost(k) => SectionCount::AtMost(usize::try_from(k).unwrap_or(usize::MAX)),
            Self::Auto => SectionCount::Auto,
        }
    }
}

impl std::str::FromStr for Sections {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        if s == "auto" {
            return Ok(Self::Auto);
        }
        s.parse::<u64>()
            .map(Self::AtMost)
            .map_err(|_| format!("expected a whole number of sections or \"auto\", got \"{s}\""))
    }
}

impl std::fmt::Display for Sections {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::AtMost(k) => write!(f, "{k}"),
            Self::Auto => f.write_str("auto"),
        }
    }
}

impl Serialize for Sections {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Self::AtMost(k) => s.serialize_u64(*k),
            Self::Auto => s.serialize_str("auto"),
        }
    }
}

impl<'de> Deserialize<'de> for Sections {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = Sections;

            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a whole number of sections or \"auto\"")
            }

            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Sections, E> {
                Ok(Sections::AtMost(v))
            }

            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Sections, E> {
                u64::try_from(v)
                    .map(Sections::AtMost)
                    .map_err(|_| E::custom(format!("expected at least 1 section, got {v}")))
            }

            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Sections, E> {
                v.parse().map_err(E::custom)
            }
        }
        d.deserialize_any(Visitor)
    }
}

impl Default for TempoConfig {
    fn default() -> Self {
        Self {
            max_handle_speed_m_s: None,
            max_handle_accel_m_s2: 0.5,
            max_head_speed_m_s: None,
            from_rest: true,
            station_step_m: dragon_core::solve::tempo::STATION_STEP_M,
            sections: None,
            stride_m: 0.7,
            beats_per_bar: 4,
        }
    }
}

impl TempoConfig {
    /// The limits of `[tempo]`, with `route_max_handle_speed_m_s`, the handle limit of the
    /// route in force, by default.
    pub fn limits(&self, route_max_handle_speed_m_s: f64) -> TempoLimits {
        TempoLimits {
            max_handle_speed_m_s: self
                .max_handle_speed_m_s
                .unwrap_or(route_max_handle_speed_m_s),
            max_handle_accel_m_s2: self.max_handle_accel_m_s2,
            max_head_speed_m_s: self.max_head_speed_m_s,
            from_rest: self.from_rest,
        }
    }
}

/// `tempo.csv`: one row per station, every number the shortest decimal that reads back as
/// the same f64, and no station twice (the cuts graded towards a rest end can meet one).
pub fn tempo_csv(plan: &TempoPlan) -> String {
    let mut out = String::with_capacity(plan.stations.len() * 80);
    out.push_str("station_m,time_s,head_speed_m_s,binding,handle\n");
    let mut last = None;
    for s in &plan.stations {
        use std::fmt::Write as _;
        if last == Some(s.station_m) {
            continue;
        }
        last = Some(s.station_m);
        let _ = writeln!(
            out,
            "{},{},{},{},{}",
            s.station_m,
            s.time_s,
            s.head_speed_m_s,
            s.binding.limit_name(),
            s.binding.handle()
        );
    }
    out
}

/// Every handle's position and speed at every whole second of the planned performance,
/// t = 0 at the span's start: the rows of `tempo.xlsx`.
pub fn tempo_table(p: &Performance, plan: &TempoPlan) -> Result<StateTable, String> {
    let seconds = plan.time_s.floor() as usize;
    let times: Vec<f64> = (0..=seconds).map(|t| t as f64).collect();
    let mut formation = Formation::new(&p.dragon);
    let handles = p.dragon.handles();
    let mut positions = Vec::with_capacity(times.len() * handles);
    let mut speeds = Vec::with_capacity(times.len() * handles);
    for &t in &times {
        let (station, v, _) = plan.at_time(t);
        formation
            .place(&p.route, &p.dragon, station)
            .map_err(|e| e.to_string())?;
        for h in formation.handles() {
            positions.push(h.position);
            speeds.push(h.speed_ratio.abs() * v);
        }
    }
    Ok(StateTable {
        times_s: times,
        handles,
        positions,
        speeds_m_s: speeds,
    })
}
