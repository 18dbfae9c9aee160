//! The tempo plan: the fastest head-speed schedule along the route in force that keeps every
//! handle's speed and rate of change of speed within the `[tempo]` limits.

use dragon_core::solve::perform::Performance;
use dragon_core::solve::tempo::{TempoError, TempoLimits, TempoPlan, plan_tempo};
use dragon_io::Config;
use serde::{Serialize, Serializer};

use crate::perform::perform_problem;
use crate::problem::Problem;
use crate::question::{Progress, Question};

/// The tempo plan on the route in force.
#[derive(Clone, Copy, Debug, Default)]
pub struct TempoQuestion;

/// The tempo plan's answer.
#[derive(Clone, Debug)]
pub struct TempoAnswer {
    /// The dragon on its route.
    pub performance: Performance,
    /// The limits planned under.
    pub limits: TempoLimits,
    /// The plan.
    pub plan: TempoPlan,
}

/// A planning failure, naming the key where the input is to blame; the chain failing to
/// follow names the route.
pub fn tempo_problem(e: TempoError) -> Problem {
    match e {
        TempoError::Limit { key, reason } => Problem::bad_input(key, reason),
        TempoError::ChainJump(_) => Problem::bad_input("route", e.to_string()),
        TempoError::Perform(p) => perform_problem(p),
    }
}

impl Question for TempoQuestion {
    type Answer = TempoAnswer;
    const NAME: &'static str = "tempo";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<TempoAnswer, Problem> {
        let performance = config.performance()?;
        let limits = config.tempo_limits();
        let plan = plan_tempo(&performance, &limits, config.tempo.station_step_m)
            .map_err(tempo_problem)?;
        Ok(TempoAnswer {
            performance,
            limits,
            plan,
        })
    }
}

#[derive(Serialize)]
struct ConstantDocument {
    head_speed_m_s: f64,
    time_s: f64,
}

#[derive(Serialize)]
struct LimitsDocument {
    max_handle_speed_m_s: f64,
    /// Null when unlimited.
    max_handle_accel_m_s2: Option<f64>,
    max_head_speed_m_s: Option<f64>,
    from_rest: bool,
}

#[derive(Serialize)]
struct BindingDocument {
    limit: &'static str,
    handle: usize,
}

#[derive(Serialize)]
struct StationDocument {
    station_m: f64,
    time_s: f64,
    head_speed_m_s: f64,
    binding: BindingDocument,
}

#[derive(Serialize)]
struct TempoDocument {
    time_s: f64,
    constant: ConstantDocument,
    envelope_time_s: f64,
    saving: f64,
    span_m: (f64, f64),
    limits: LimitsDocument,
    stations: usize,
    kink_stations: usize,
    profile: Vec<StationDocument>,
}

impl Serialize for TempoAnswer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let plan = &self.plan;
        let l = &self.limits;
        TempoDocument {
            time_s: plan.time_s,
            constant: ConstantDocument {
                head_speed_m_s: plan.constant_head_speed_m_s,
                time_s: plan.constant_time_s,
            },
            envelope_time_s: plan.envelope_time_s,
            saving: plan.saving(),
            span_m: plan.span_m,
            limits: LimitsDocument {
                max_handle_speed_m_s: l.max_handle_speed_m_s,
                max_handle_accel_m_s2: l
                    .max_handle_accel_m_s2
                    .is_finite()
                    .then_some(l.max_handle_accel_m_s2),
                max_head_speed_m_s: l.max_head_speed_m_s,
                from_rest: l.from_rest,
            },
            stations: plan.stations.len(),
            kink_stations: plan.kink_stations,
            profile: plan
                .stations
                .iter()
                .map(|st| StationDocument {
                    station_m: st.station_m,
                    time_s: st.time_s,
                    head_speed_m_s: st.head_speed_m_s,
                    binding: BindingDocument {
                        limit: st.binding.limit_name(),
                        handle: st.binding.handle(),
                    },
                })
                .collect(),
        }
        .serialize(s)
    }
}
