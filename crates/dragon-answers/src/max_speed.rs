//! Question 5: the largest constant head speed on the turnaround route at which no handle
//! goes faster than `turn.max_handle_speed_m_s`, with how that limit moves with the arcs'
//! radius ratio, on the configured turn or on the shortest passable one.

use dragon_core::solve::max_speed::{MaxSpeed, max_head_speed, shortest_turn_for_speed};
use dragon_core::solve::turnaround::{ShortestOptions, ShortestTurn, Turnaround, shortest_turn};
use dragon_io::Config;
use serde::{Serialize, Serializer};

use crate::problem::{Problem, ProblemKind};
use crate::question::{Progress, Question};
use crate::turn::ShortestDocument;

/// Radius ratios of the table of how the limit moves with k.
pub const SPEED_RATIOS: [f64; 3] = [1.0, 2.0, 3.0];

/// Which turn question 5 is asked on.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum TurnChoice {
    /// The configured turn.
    #[default]
    Configured,
    /// The shortest passable turn.
    Shortest,
    /// The shortest turn that still allows this head speed (m/s).
    ShortestAllowing(f64),
}

/// Question 5.
#[derive(Clone, Copy, Debug)]
pub struct MaxSpeedQuestion {
    /// The turn it is asked on.
    pub turn: TurnChoice,
    /// Also answer at each radius ratio of [`SPEED_RATIOS`].
    pub ratio_table: bool,
}

impl Default for MaxSpeedQuestion {
    fn default() -> Self {
        Self {
            turn: TurnChoice::Configured,
            ratio_table: true,
        }
    }
}

/// One row of the table over k: the answer, or why there is none.
pub type SpeedRatioRow = (f64, Result<MaxSpeed, String>);

/// Question 5's answer.
#[derive(Clone, Debug)]
pub struct MaxSpeedAnswer {
    /// The turnaround the speed holds on (the shortest one when asked for).
    pub setup: Turnaround,
    /// The answer on it.
    pub answer: MaxSpeed,
    /// The answers over [`SPEED_RATIOS`] at the same radius.
    pub ratios: Vec<SpeedRatioRow>,
    /// The shortest passable turn, when it was searched.
    pub shortest: Option<ShortestTurn>,
}

impl Question for MaxSpeedQuestion {
    type Answer = MaxSpeedAnswer;
    const NAME: &'static str = "max-speed";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<MaxSpeedAnswer, Problem> {
        let limit = config.turn.max_handle_speed_m_s;
        let mut setup = config.turnaround()?;
        let mut shortest = None;
        if self.turn != TurnChoice::Configured {
            let s = shortest_turn(&setup, &ShortestOptions::default())?;
            match self.turn {
                TurnChoice::ShortestAllowing(v) => {
                    if !(v.is_finite() && v > 0.0) {
                        return Err(Problem::bad_input(
                            "--min-head-speed",
                            format!("must be a finite positive speed, got {v}"),
                        ));
                    }
                    match shortest_turn_for_speed(&setup, limit, v, s.radius_m)? {
                        Some((radius, _)) => setup = setup.with_radius(radius),
                        None => {
                            return Err(Problem::bad_input(
                                "--min-head-speed",
                                format!(
                                    "even the configured turn (r = {} m) allows less than {v} m/s",
                                    setup.radius_m
                                ),
                            )
                            .with_kind(ProblemKind::NoAnswer));
                        }
                    }
                }
                _ => setup = setup.with_radius(s.radius_m),
            }
            shortest = Some(s);
        }
        let answer = max_head_speed(&setup, limit)?;
        let ratios = if self.ratio_table {
            speed_ratio_rows(&setup, &answer, limit)
        } else {
            Vec::new()
        };
        Ok(MaxSpeedAnswer {
            setup,
            answer,
            ratios,
            shortest,
        })
    }
}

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

#[derive(Serialize)]
#[serde(untagged)]
enum RatioRowDocument<'a> {
    Answer {
        ratio: f64,
        head_speed_m_s: f64,
        max_ratio: f64,
        time_s: f64,
        handle: usize,
    },
    None {
        ratio: f64,
        head_speed_m_s: (),
        reason: &'a str,
    },
}

#[derive(Serialize)]
struct MaxSpeedDocument<'a> {
    question: u8,
    head_speed_m_s: f64,
    max_ratio: f64,
    time_s: f64,
    handle: usize,
    handle_name: String,
    limit_m_s: f64,
    radius_m: f64,
    ratio: f64,
    range_sigma_m: (f64, f64),
    evaluations: usize,
    ratio_table: Vec<RatioRowDocument<'a>>,
    shortest: Option<ShortestDocument>,
}

impl Serialize for MaxSpeedAnswer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let m = &self.answer;
        MaxSpeedDocument {
            question: 5,
            head_speed_m_s: m.head_speed_m_s,
            max_ratio: m.max_ratio,
            time_s: m.time_s,
            handle: m.handle,
            handle_name: self.setup.dragon.handle_name(m.handle),
            limit_m_s: m.limit_m_s,
            radius_m: self.setup.radius_m,
            ratio: self.setup.ratio,
            range_sigma_m: m.range_sigma_m,
            evaluations: m.evaluations,
            ratio_table: self
                .ratios
                .iter()
                .map(|(k, r)| match r {
                    Ok(a) => RatioRowDocument::Answer {
                        ratio: *k,
                        head_speed_m_s: a.head_speed_m_s,
                        max_ratio: a.max_ratio,
                        time_s: a.time_s,
                        handle: a.handle,
                    },
                    Err(why) => RatioRowDocument::None {
                        ratio: *k,
                        head_speed_m_s: (),
                        reason: why,
                    },
                })
                .collect(),
            shortest: self.shortest.as_ref().map(Into::into),
        }
        .serialize(s)
    }
}
