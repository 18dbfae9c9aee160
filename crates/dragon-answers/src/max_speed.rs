//! Question 5: the largest constant head speed on the turnaround route at which no handle
//! goes faster than `turn.max_handle_speed_m_s`, with how that limit moves with the arcs'
//! radius ratio, on the configured turn or on the shortest passable one.

use dragon_core::solve::max_speed::{MaxSpeed, max_head_speed, shortest_turn_for_speed};
use dragon_core::solve::perform::{Performance, SpeedLimit, SpeedPeak, speed_limit};
use dragon_core::solve::turnaround::{ShortestOptions, ShortestTurn, Turnaround, shortest_turn};
use dragon_io::Config;
use serde::{Serialize, Serializer};

use crate::perform::perform_problem;
use crate::problem::{Problem, ProblemKind};
use crate::question::{Progress, Question};
use crate::report::{Form, Report};
use crate::tables::{prose_markdown, render_rows};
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
            config.check_shortest_work()?;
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

fn ratio_table(rows: &[SpeedRatioRow]) -> Vec<Vec<String>> {
    let mut out = vec![vec![
        "k = r1/r2".to_string(),
        "max ratio".into(),
        "v_max (m/s)".into(),
        "at t (s)".into(),
    ]];
    for (k, r) in rows {
        out.push(match r {
            Ok(m) => vec![
                format!("{k}"),
                format!("{:.9}", m.max_ratio),
                format!("{:.9}", m.head_speed_m_s),
                format!("{:.6}", m.time_s),
            ],
            Err(_) => vec![format!("{k}"), "unbounded*".into(), "—".into(), "—".into()],
        });
    }
    out
}

fn ratio_notes(rows: &[SpeedRatioRow]) -> String {
    rows.iter()
        .filter_map(|(k, r)| r.as_ref().err().map(|why| format!("* k = {k}: {why}\n")))
        .collect()
}

fn answer_text(r: &MaxSpeedAnswer) -> String {
    let m = &r.answer;
    let d = &r.setup.dragon;
    let note = match &r.shortest {
        Some(s) if s.radius_m == r.setup.radius_m => format!(
            "Note: this is the shortest passable turn (tangent points on r = {:.7} m). It sits at the fold, where the rear handle of a bench loses its grip on the tighter arc, so the speed ratio there grows without bound and v_max tends to 0. Ask instead for the shortest turn that still allows a useful speed: --min-head-speed V.\n\n",
            r.setup.radius_m
        ),
        Some(_) => format!(
            "The shortest turn that allows this head speed: tangent points on r = {:.7} m.\n\n",
            r.setup.radius_m
        ),
        None => String::new(),
    };
    note + &format!(
        "v_max = {:.9} m/s (limit {} m/s): the largest speed ratio is {:.9}, reached by handle {} \
         ({}, {}) at t = {:.6} s on the question-4 clock at 1 m/s\n\
         searched head positions {:.3}..{:.3} m of route (the dragon's passage through the turn), \
         scan step {:.4} m, Lipschitz bound {:.3} per m, {} formations\n",
        m.head_speed_m_s,
        m.limit_m_s,
        m.max_ratio,
        m.handle,
        d.handle_name_en(m.handle),
        d.handle_name(m.handle),
        m.time_s,
        m.range_sigma_m.0,
        m.range_sigma_m.1,
        m.scan_step_m,
        m.lipschitz_per_m,
        m.evaluations
    )
}

impl Report for MaxSpeedAnswer {
    fn title(&self) -> String {
        "Question 5: maximum head speed".into()
    }

    fn headline(&self) -> String {
        format!(
            "v_max = {:.9} m/s (handle {})",
            self.answer.head_speed_m_s, self.answer.handle
        )
    }

    fn report(&self, form: Form) -> String {
        match form {
            Form::Text => {
                let s = &self.setup;
                format!(
                    "Question 5: turn on r = {} m, pitch {} m, ratio {}\n\n{}\nHow the limit moves with the arc-radius ratio:\n\n{}{}",
                    s.radius_m,
                    s.pitch_m,
                    s.ratio,
                    answer_text(self),
                    render_rows(&ratio_table(&self.ratios), form),
                    ratio_notes(&self.ratios)
                )
            }
            Form::Markdown => {
                let mut markdown = prose_markdown(&answer_text(self));
                markdown.push_str(&render_rows(&ratio_table(&self.ratios), form));
                // A blank line ends the table, which would otherwise take the notes in as rows.
                markdown.push('\n');
                markdown.push_str(&prose_markdown(&ratio_notes(&self.ratios)));
                markdown
            }
        }
    }
}

/// Question 5 on the `[route]` in force instead of the turnaround: the largest constant head
/// speed over `perform`'s span at which no handle goes faster than the route's limit.
#[derive(Clone, Copy, Debug, Default)]
pub struct RouteMaxSpeedQuestion {
    /// The handle-speed limit in m/s, instead of `route.max_handle_speed_m_s`.
    pub limit_m_s: Option<f64>,
}

/// Question 5's answer on a route.
#[derive(Clone, Debug)]
pub struct RouteMaxSpeed {
    /// The performance, with the limit in force.
    pub performance: Performance,
    /// The largest speed ratio over the span.
    pub peak: SpeedPeak,
    /// The limit over the peak ratio.
    pub head_speed_m_s: f64,
}

impl Question for RouteMaxSpeedQuestion {
    type Answer = RouteMaxSpeed;
    const NAME: &'static str = "max-speed";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<RouteMaxSpeed, Problem> {
        let mut performance = config.performance()?;
        if let Some(v) = self.limit_m_s {
            if !(v.is_finite() && v > 0.0) {
                return Err(Problem::bad_input(
                    "--limit",
                    format!("must be a finite positive speed, got {v}"),
                ));
            }
            performance.max_handle_speed_m_s = v;
        }
        match speed_limit(&performance).map_err(perform_problem)? {
            SpeedLimit::Bounded {
                peak,
                head_speed_m_s,
            } => Ok(RouteMaxSpeed {
                performance,
                peak,
                head_speed_m_s,
            }),
            SpeedLimit::Unbounded(j) => Err(Problem::bad_input(
                "route",
                format!(
                    "the chain cannot follow this route continuously (handle {} at t = {:.6} s), so handle speeds are unbounded and no head speed keeps them under the limit",
                    j.handle, j.time_s
                ),
            )),
        }
    }
}

#[derive(Serialize)]
struct RouteMaxSpeedDocument {
    head_speed_m_s: f64,
    max_ratio: f64,
    time_s: f64,
    handle: usize,
    handle_name: String,
    limit_m_s: f64,
    route: bool,
    chain_jump: (),
}

impl Serialize for RouteMaxSpeed {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let p = &self.performance;
        RouteMaxSpeedDocument {
            head_speed_m_s: self.head_speed_m_s,
            max_ratio: self.peak.ratio,
            time_s: self.peak.time_s,
            handle: self.peak.handle,
            handle_name: p.dragon.handle_name(self.peak.handle),
            limit_m_s: p.max_handle_speed_m_s,
            route: true,
            chain_jump: (),
        }
        .serialize(s)
    }
}

impl Report for RouteMaxSpeed {
    fn title(&self) -> String {
        "Maximum head speed on the route".into()
    }

    fn headline(&self) -> String {
        format!(
            "v_max = {:.9} m/s (handle {})",
            self.head_speed_m_s, self.peak.handle
        )
    }

    fn report(&self, _: Form) -> String {
        let p = &self.performance;
        let d = &p.dragon;
        let peak = &self.peak;
        format!(
            "v_max = {:.9} m/s (limit {} m/s) on the route: the largest speed ratio is {:.9}, reached by handle {} ({}, {}) at t = {:.6} s on the route's clock at 1 m/s\n",
            self.head_speed_m_s,
            p.max_handle_speed_m_s,
            peak.ratio,
            peak.handle,
            d.handle_name_en(peak.handle),
            d.handle_name(peak.handle),
            peak.time_s * p.head_speed_m_s,
        )
    }
}
