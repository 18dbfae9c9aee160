//! The `[tempo]` table and the tempo plan's files: the limits `dragon tempo` plans under,
//! `tempo.csv`, and the whole-second table of the planned performance.

use dragon_core::solve::perform::Performance;
use dragon_core::solve::tempo::{TempoLimits, TempoPlan};
use dragon_core::{Formation, StateTable};
use serde::{Deserialize, Serialize};

use crate::config::Config;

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
}

impl Default for TempoConfig {
    fn default() -> Self {
        Self {
            max_handle_speed_m_s: None,
            max_handle_accel_m_s2: 0.5,
            max_head_speed_m_s: None,
            from_rest: true,
            station_step_m: dragon_core::solve::tempo::STATION_STEP_M,
        }
    }
}

impl Config {
    /// The limits of `[tempo]`, with the handle limit of the route in force by default.
    pub fn tempo_limits(&self) -> TempoLimits {
        let t = &self.tempo;
        TempoLimits {
            max_handle_speed_m_s: t
                .max_handle_speed_m_s
                .unwrap_or(self.route_config().max_handle_speed_m_s),
            max_handle_accel_m_s2: t.max_handle_accel_m_s2,
            max_head_speed_m_s: t.max_head_speed_m_s,
            from_rest: t.from_rest,
        }
    }
}

/// `tempo.csv`: one row per station.
pub fn tempo_csv(plan: &TempoPlan) -> String {
    let mut out = String::with_capacity(plan.stations.len() * 64);
    out.push_str("station_m,time_s,head_speed_m_s,binding,handle\n");
    for s in &plan.stations {
        use std::fmt::Write as _;
        let _ = writeln!(
            out,
            "{:.6},{:.6},{:.9},{},{}",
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
