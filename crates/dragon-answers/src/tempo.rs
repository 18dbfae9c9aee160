//! The tempo plan: the fastest head-speed schedule along the route in force that keeps every
//! handle's speed and rate of change of speed within the `[tempo]` limits; with
//! `tempo.sections`, the fastest of a few constant speeds, told in beats.

use dragon_core::solve::perform::{PerformError, Performance};
use dragon_core::solve::tempo::{
    Section, TempoError, TempoLimits, TempoPlan, check_beats, plan_sections, plan_tempo,
};
use dragon_core::{Cancel, ContactOptions, ContactWindow, contact_windows};
use dragon_io::Config;
use dragon_io::beats::Drum;
use serde::{Serialize, Serializer};
use std::fmt::Write as _;

use crate::perform::{JumpDocument, WindowDocument, perform_problem};
use crate::problem::Problem;
use crate::question::{Progress, Question};
use crate::report::{Form, Report};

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
    /// The plan to perform: the sectioned plan when sections are asked, the exact one
    /// otherwise.
    pub plan: TempoPlan,
    /// The sections, when asked, and the exact plan beside them.
    pub sectioned: Option<Sectioning>,
    /// The drum: the carrier's step and the beats in a bar.
    pub drum: Drum,
    /// Every contact window over the span, as `dragon perform` reports them: the plan times
    /// the route whether or not benches touch on it.
    pub windows: Vec<ContactWindow>,
    /// Whether the route in force is the contest route (no `[route]`), whose best constant
    /// speed is question 5's.
    pub contest_route: bool,
    /// A name for each route segment, from the description: `segment 2 · arc r 15 m`.
    pub segment_names: Vec<String>,
    /// The performance over the planned span checked against the configuration's
    /// `[venue]`, when it has one: `perform`'s check, on its clock (the constant head
    /// speed's); the hall is the same whatever the tempo.
    pub venue: Option<crate::venue::VenueAnswer>,
}

/// A name for each route segment of the route in force, by the described segment it came
/// from (an S-turn's two arcs are its first and second arc).
fn segment_names(config: &Config) -> Result<Vec<String>, Problem> {
    use dragon_core::SegmentShape as S;
    let shapes = config.route_config().description()?.segments;
    let described = config.described_segments()?;
    let mut names = Vec::new();
    for (k, (d, shape)) in described.iter().zip(&shapes).enumerate() {
        let what = match shape {
            S::SpiralIn { pitch_m, .. } => format!("spiral in, pitch {pitch_m} m"),
            S::STurn { .. } => "S-turn".to_string(),
            S::SpiralOut { .. } => "spiral out".to_string(),
            S::Line { length_m } => format!("line {length_m} m"),
            S::Arc {
                radius_m,
                angle_deg,
                ..
            } => format!("arc r {radius_m} m, {angle_deg}°"),
        };
        for part in 0..d.count {
            let arc = match (d.count, part) {
                (1, _) => String::new(),
                (_, 0) => " (first arc)".to_string(),
                _ => " (second arc)".to_string(),
            };
            names.push(format!("segment {} · {what}{arc}", k + 1));
        }
    }
    Ok(names)
}

/// The sections of a sectioned plan and what they are measured against.
#[derive(Clone, Debug)]
pub struct Sectioning {
    /// The sections, in route order.
    pub sections: Vec<Section>,
    /// The exact plan (today's `dragon tempo`).
    pub exact: TempoPlan,
    /// No schedule of at most this many sections of the planner's family is faster, s.
    pub lower_bound_s: f64,
}

impl TempoAnswer {
    /// The exact plan's duration, s, whether or not sections are asked.
    pub fn exact_time_s(&self) -> f64 {
        self.sectioned
            .as_ref()
            .map_or(self.plan.time_s, |s| s.exact.time_s)
    }

    /// The one-line warning of a plan for a route on which benches touch, or `None`.
    pub fn hazard_line(&self) -> Option<String> {
        if self.windows.is_empty() {
            return None;
        }
        let parts: Vec<String> = self
            .windows
            .iter()
            .map(|w| {
                format!(
                    "benches {} and {} touch from t = {:.3} s to {:.3} s",
                    w.contact.benches.0 + 1,
                    w.contact.benches.1 + 1,
                    w.contact.time_s,
                    w.to_s
                )
            })
            .collect();
        Some(format!(
            "this route cannot be performed as planned: {} (at the route's constant head speed); the plan times it all the same",
            parts.join("; ")
        ))
    }
}

/// A planning failure, naming the key where the input is to blame; the chain failing to
/// follow names the route.
pub fn tempo_problem(e: TempoError) -> Problem {
    match e {
        TempoError::Limit(e) => e.into(),
        TempoError::ChainJump(_) => Problem::bad_input("route", e.to_string()),
        TempoError::Perform(p) => perform_problem(p),
    }
}

impl TempoQuestion {
    /// The exact plan, or with `sections` the sectioned one beside the exact plan.
    fn plan(
        &self,
        performance: &Performance,
        limits: &TempoLimits,
        station_step_m: f64,
        sections: Option<dragon_io::tempo::Sections>,
    ) -> Result<(TempoPlan, Option<Sectioning>), Problem> {
        match sections {
            None => Ok((
                plan_tempo(performance, limits, station_step_m).map_err(tempo_problem)?,
                None,
            )),
            Some(count) => {
                let (exact, s) = plan_sections(performance, limits, station_step_m, count.count())
                    .map_err(tempo_problem)?;
                let sectioning = Sectioning {
                    sections: s.sections,
                    exact,
                    lower_bound_s: s.lower_bound_s,
                };
                Ok((s.plan, Some(sectioning)))
            }
        }
    }
}

impl Question for TempoQuestion {
    type Answer = TempoAnswer;
    const NAME: &'static str = "tempo";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<TempoAnswer, Problem> {
        let performance = config.performance()?;
        let limits = config.tempo_limits();
        let t = &config.tempo;
        check_beats(t.stride_m, t.beats_per_bar).map_err(tempo_problem)?;
        let drum = Drum {
            stride_m: t.stride_m,
            beats_per_bar: t.beats_per_bar,
        };
        // The contact search needs no plan: it runs on a thread of its own beside the
        // planner's, which keeps both cores busy to the end. The plan's errors come first, as
        // if it had run first. The request's cancel token lives on this thread, so the
        // search's thread installs it too.
        let cancel = Cancel::current();
        let (planned, windows) = std::thread::scope(|scope| {
            let performance = &performance;
            let windows = scope.spawn(move || {
                cancel.run(|| {
                    // The plan exists only where the chain follows the whole span (a chain
                    // jump is refused by the planner), so these are the windows `dragon
                    // perform` finds: the same search over the same span.
                    let (t0, t1) = performance.span_s().map_err(perform_problem)?;
                    contact_windows(&performance.motion(), t0, t1, &ContactOptions::default())
                        .map_err(|e| perform_problem(PerformError::Contact(e)))
                })
            });
            let planned = self.plan(performance, &limits, t.station_step_m, t.sections);
            let windows = windows.join().expect("the contact search panicked");
            (planned, windows)
        });
        let (plan, sectioned) = planned?;
        let windows = windows?;
        let venue = config
            .venue()?
            .map(|v| crate::venue::VenueAnswer::over_span(&performance, v))
            .transpose()?;
        Ok(TempoAnswer {
            venue,
            contest_route: config.route.is_none(),
            segment_names: segment_names(config)?,
            performance,
            limits,
            plan,
            sectioned,
            drum,
            windows,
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
struct DrumDocument {
    stride_m: f64,
    beats_per_bar: u32,
}

#[derive(Serialize)]
struct SectionDocument {
    from_station_m: f64,
    to_station_m: f64,
    from_s: f64,
    to_s: f64,
    /// When the head holds the speed; null for a section too short to reach it.
    steady_from_s: Option<f64>,
    steady_to_s: Option<f64>,
    head_speed_m_s: f64,
    beats_per_minute: f64,
    binding: BindingDocument,
    binding_station_m: f64,
}

#[derive(Serialize)]
struct StationDocument {
    station_m: f64,
    time_s: f64,
    head_speed_m_s: f64,
    binding: BindingDocument,
}

#[derive(Serialize)]
struct TempoDocument<'a> {
    time_s: f64,
    exact_time_s: f64,
    /// Null unless sections are asked.
    sections: Option<Vec<SectionDocument>>,
    sections_lower_bound_s: Option<f64>,
    drum: DrumDocument,
    constant: ConstantDocument,
    envelope_time_s: f64,
    saving: f64,
    span_m: (f64, f64),
    limits: LimitsDocument,
    stations: usize,
    kink_stations: usize,
    profile: Vec<StationDocument>,
    contacts: Vec<WindowDocument>,
    /// Always null: a route the chain cannot follow has no plan.
    chain_jump: Option<JumpDocument>,
    #[serde(skip_serializing_if = "Option::is_none")]
    venue: Option<&'a crate::venue::VenueAnswer>,
}

impl Serialize for TempoAnswer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let plan = &self.plan;
        let l = &self.limits;
        let drum = self.drum;
        TempoDocument {
            time_s: plan.time_s,
            exact_time_s: self.exact_time_s(),
            sections: self.sectioned.as_ref().map(|s| {
                s.sections
                    .iter()
                    .map(|c| SectionDocument {
                        from_station_m: c.from_station_m,
                        to_station_m: c.to_station_m,
                        from_s: c.from_s,
                        to_s: c.to_s,
                        steady_from_s: c.steady_s.map(|s| s.0),
                        steady_to_s: c.steady_s.map(|s| s.1),
                        head_speed_m_s: c.head_speed_m_s,
                        beats_per_minute: drum.bpm(c.head_speed_m_s),
                        binding: BindingDocument {
                            limit: c.binding.limit_name(),
                            handle: c.binding.handle(),
                        },
                        binding_station_m: c.binding_station_m,
                    })
                    .collect()
            }),
            sections_lower_bound_s: self.sectioned.as_ref().map(|s| s.lower_bound_s),
            drum: DrumDocument {
                stride_m: drum.stride_m,
                beats_per_bar: drum.beats_per_bar,
            },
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
            contacts: self.windows.iter().map(Into::into).collect(),
            chain_jump: None,
            venue: self.venue.as_ref(),
        }
        .serialize(s)
    }
}

impl Report for TempoAnswer {
    fn title(&self) -> String {
        "The tempo plan".into()
    }

    fn headline(&self) -> String {
        let plan = &self.plan;
        format!(
            "planned time {:.3} s against {:.3} s at the best constant speed ({:.1} % saved)",
            plan.time_s,
            plan.constant_time_s,
            100.0 * plan.saving()
        )
    }

    fn report(&self, form: Form) -> String {
        let (plan, limits) = (&self.plan, &self.limits);
        let accel = if limits.max_handle_accel_m_s2.is_finite() {
            format!("{} m/s²", limits.max_handle_accel_m_s2)
        } else {
            "unlimited".into()
        };
        let setting = format!(
            "{} benches, handles at most {} m/s, handle acceleration {accel}{}{}",
            self.performance.dragon.benches(),
            limits.max_handle_speed_m_s,
            limits
                .max_head_speed_m_s
                .map_or(String::new(), |h| format!(", head at most {h} m/s")),
            if limits.from_rest {
                ", from rest to rest"
            } else {
                ""
            }
        );
        let span = format!(
            "head stations {:.3} m to {:.3} m ({:.3} m)",
            plan.span_m.0,
            plan.span_m.1,
            plan.span_m.1 - plan.span_m.0
        );
        let mut rows = vec![
            ("Planned time", format!("{:.6} s", plan.time_s)),
            (
                "Constant speed",
                format!(
                    "{:.6} s at {:.9} m/s",
                    plan.constant_time_s, plan.constant_head_speed_m_s
                ),
            ),
            (
                "Unlimited accel.",
                format!("{:.6} s (the speed envelope)", plan.envelope_time_s),
            ),
            (
                "Saving",
                format!("{:.3} % of the constant-speed time", 100.0 * plan.saving()),
            ),
        ];
        if let Some(s) = &self.sectioned {
            rows.insert(
                1,
                (
                    "Exact plan",
                    format!(
                        "{:.6} s ({} sections take {:.3} % longer; none takes less than {:.3} s)",
                        s.exact.time_s,
                        s.sections.len(),
                        100.0 * (plan.time_s / s.exact.time_s - 1.0),
                        s.lower_bound_s
                    ),
                ),
            );
        }
        let sections: Vec<String> = self
            .sectioned
            .iter()
            .flat_map(|s| s.sections.iter())
            .enumerate()
            .map(|(k, c)| {
                format!(
                    "{}. stations {:.2}–{:.2} m, t = {:.2}–{:.2} s: {:.4} m/s, {:.1} BPM ({} of handle {})",
                    k + 1,
                    c.from_station_m,
                    c.to_station_m,
                    c.from_s,
                    c.to_s,
                    c.head_speed_m_s,
                    self.drum.bpm(c.head_speed_m_s),
                    c.binding.limit_name(),
                    c.binding.handle()
                )
            })
            .collect();
        let stations = format!(
            "{} ({} where a handle crosses a join)",
            plan.stations.len(),
            plan.kink_stations
        );
        let mut out = String::new();
        match form {
            Form::Text => {
                let _ = writeln!(out, "Tempo plan: {setting}\n");
                let _ = writeln!(out, "Span: {span}");
                for (name, value) in rows {
                    let _ = writeln!(out, "{:<21}{value}", format!("{name}:"));
                }
                let _ = writeln!(out, "Stations: {stations}");
                if !sections.is_empty() {
                    let _ = writeln!(
                        out,
                        "\nSections (t from the head's first step; {} m a step):",
                        self.drum.stride_m
                    );
                    for line in &sections {
                        let _ = writeln!(out, "  {line}");
                    }
                }
            }
            Form::Markdown => {
                let _ = writeln!(out, "{setting}; span: {span}.\n");
                let _ = writeln!(out, "| | |\n|---|---|");
                for (name, value) in rows {
                    let _ = writeln!(out, "| {name} | {value} |");
                }
                let _ = writeln!(out, "| Stations | {stations} |");
                if !sections.is_empty() {
                    let _ = writeln!(
                        out,
                        "\nSections (t from the head's first step; {} m a step):\n",
                        self.drum.stride_m
                    );
                    for line in &sections {
                        let _ = writeln!(out, "- {line}");
                    }
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::question::Quiet;

    /// A short straight parade, quick to plan.
    fn answer() -> TempoAnswer {
        let config = Config::from_toml(
            r#"
            [dragon]
            benches = 10
            [route]
            [[route.segment]]
            kind = "line"
            length_m = 60.0
            "#,
            "test",
        )
        .unwrap();
        TempoQuestion.solve(&config, &Quiet).unwrap()
    }

    #[test]
    fn a_cancelled_request_stops_the_contact_search_beside_the_plan() {
        // Two laps of a 3 m circle: a walk of many steps, which checks its token as it goes.
        let config = Config::from_toml(
            r#"
            [dragon]
            benches = 12
            [route]
            [[route.segment]]
            kind = "line"
            length_m = 5.0
            [[route.segment]]
            kind = "arc"
            radius_m = 3.0
            angle_deg = 720.0
            turn = "left"
            [[route.segment]]
            kind = "line"
            length_m = 20.0
            "#,
            "test",
        )
        .unwrap();
        assert!(TempoQuestion.solve(&config, &Quiet).is_ok());
        let expired = Cancel::at(std::time::Instant::now());
        let cancelled = expired.run(|| TempoQuestion.solve(&config, &Quiet));
        assert!(cancelled.is_err(), "the search ran past its deadline");
    }

    #[test]
    fn the_report_gives_the_times_and_the_saving() {
        let a = answer();
        let text = a.report(Form::Text);
        assert!(
            text.starts_with("Tempo plan: 10 benches, handles at most 2 m/s, handle acceleration 0.5 m/s², from rest to rest\n\nSpan: head stations "),
            "{text}"
        );
        let planned = format!("Planned time:        {:.6} s\n", a.plan.time_s);
        assert!(text.contains(&planned), "{text}");
        assert!(text.contains(&format!(
            "Saving:              {:.3} % of the constant-speed time\n",
            100.0 * a.plan.saving()
        )));
        assert!(text.ends_with(&format!(
            "Stations: {} ({} where a handle crosses a join)\n",
            a.plan.stations.len(),
            a.plan.kink_stations
        )));
        let markdown = a.report(Form::Markdown);
        assert!(markdown.contains(&format!("| Planned time | {:.6} s |", a.plan.time_s)));
        assert!(
            a.headline()
                .starts_with(&format!("planned time {:.3} s", a.plan.time_s))
        );
    }
}
