//! The floor plan as a question of the answers layer: the route in force marked out on the
//! ground, asked once for every front end. `dragon floor-plan` and `POST /api/floor-plan` both
//! ask [`FloorPlanQuestion`]; its answer holds the plan, the cue rows (on the tempo plan's clock
//! when asked), its JSON document and its printed report, and draws the sheet.

use dragon_answers::{
    Form, PerformQuestion, Problem, Progress, Question, Quiet, Report, TempoQuestion,
};
use dragon_core::solve::tempo::{MAX_SECTIONS, TempoPlan};
use dragon_io::Config;
use dragon_plot::{Lang, Theme};
use serde::Serialize;

use crate::paper::Paper;
use crate::plan::{FloorPlan, PlanError, PlanOptions};
use crate::tables::{CueRow, cue_rows, cue_table_of};
use crate::tempo_cues::{TEMPO_CLOCK_EN, TempoClock};

/// The floor plan of the route in force, with the choices of the sheet.
#[derive(Clone, Debug, PartialEq)]
pub struct FloorPlanQuestion {
    /// A stake every this many metres along the route.
    pub station_m: f64,
    /// Label every this many stations.
    pub label_every: usize,
    /// The margin around the footprint.
    pub clearance_m: f64,
    /// The sheet.
    pub paper: Paper,
    /// Time the cues by the tempo plan of `[tempo]` instead of the constant head speed.
    pub tempo: bool,
}

impl Default for FloorPlanQuestion {
    fn default() -> Self {
        let options = PlanOptions::default();
        Self {
            station_m: options.station_m,
            label_every: options.label_every,
            clearance_m: options.clearance_m,
            paper: options.paper,
            tempo: false,
        }
    }
}

/// The floor plan, and its cues on the clock they are read by.
#[derive(Clone, Debug)]
pub struct FloorPlanAnswer {
    /// Everything the sheet, the stake list and the cue sheet show.
    pub plan: FloorPlan,
    /// The tempo plan the cues follow, when asked.
    pub tempo: Option<TempoPlan>,
    /// Its clock (t from the head's first step), sections, drum and drum cues, when asked:
    /// the sheet, the cue sheet and the warnings all read the time by it.
    pub clock: Option<TempoClock>,
    /// The cue sheet's rows, in time order.
    pub cue_rows: Vec<CueRow>,
    /// The performance checked against the configuration's `[venue]`, when it has one.
    pub venue: Option<dragon_answers::VenueAnswer>,
}

/// The sheet drawn: its SVG, its PDF, and the theme it was drawn with (for a raster).
pub struct Sheet {
    /// The sheet as SVG.
    pub svg: String,
    /// The sheet as a one-page PDF.
    pub pdf: Vec<u8>,
    /// Its labels' language and font.
    pub theme: Theme,
}

/// A plan's refusal: bad input naming the flag or key.
fn plan_problem(e: PlanError) -> Problem {
    Problem::bad_input(e.key, e.reason)
}

impl FloorPlanQuestion {
    /// The plan's options for `config`, checked before any work.
    fn options(&self, config: &Config) -> Result<PlanOptions, Problem> {
        let options = PlanOptions {
            station_m: self.station_m,
            label_every: self.label_every,
            clearance_m: self.clearance_m,
            paper: self.paper,
            route_name: config.route_config().name.unwrap_or_else(|| "route".into()),
            generated: crate::today_utc(),
        };
        options.check().map_err(plan_problem)?;
        Ok(options)
    }
}

impl Question for FloorPlanQuestion {
    type Answer = FloorPlanAnswer;
    const NAME: &'static str = "floor-plan";

    fn steps(&self) -> Option<(u64, &'static str)> {
        PerformQuestion.steps()
    }

    fn solve(&self, config: &Config, progress: &dyn Progress) -> Result<FloorPlanAnswer, Problem> {
        let options = self.options(config)?;
        // The tempo's sections are checked before the long work, as the plan's options are.
        if self.tempo
            && let Some(dragon_io::tempo::Sections::AtMost(k)) = config.tempo.sections
            && !(1..=MAX_SECTIONS as u64).contains(&k)
        {
            return Err(Problem::bad_input(
                "tempo.sections",
                format!("must be a whole number from 1 to {MAX_SECTIONS} or \"auto\", got {k}"),
            ));
        }
        let performed = PerformQuestion.solve(config, progress)?;
        let plan = FloorPlan::in_venue(
            &performed.performance,
            &performed.report,
            options,
            performed.venue.as_ref().map(|v| (&v.venue, &v.check)),
        )
        .map_err(plan_problem)?;
        let motion = performed.performance.motion();
        let clock = if self.tempo {
            let t = TempoQuestion.solve(config, &Quiet)?;
            let sections = t.sectioned.map(|s| s.sections).unwrap_or_default();
            Some(TempoClock::new(
                &motion,
                t.plan,
                sections,
                t.drum,
                &plan.stakes,
            ))
        } else {
            None
        };
        // With a tempo plan every cue is moved onto its clock (t = 0 at the head's first
        // step, the span's start).
        let cue_rows = match &clock {
            Some(c) => crate::on_tempo(cue_rows(&plan), &motion, c),
            None => cue_rows(&plan),
        };
        Ok(FloorPlanAnswer {
            plan,
            tempo: clock.as_ref().map(|c| c.plan.clone()),
            clock,
            cue_rows,
            venue: performed.venue,
        })
    }
}

impl FloorPlanAnswer {
    /// Draw the sheet with labels in `lang`.
    pub fn sheet(&self, lang: Lang) -> Result<Sheet, Problem> {
        let theme = Theme::new(lang).map_err(|e| Problem::failure(e.to_string()))?;
        let svg = crate::sheet_svg_on(&self.plan, self.clock.as_ref(), lang, theme.font);
        let pdf = crate::svg_to_pdf(&svg, &theme.font.family, theme.font.data)
            .map_err(|e| Problem::failure(e.to_string()))?;
        Ok(Sheet { svg, pdf, theme })
    }

    /// The stake list, `stakes.csv`.
    pub fn stakes_csv(&self) -> String {
        crate::stakes_csv(&self.plan)
    }

    /// The cue sheet, `cues.csv`.
    pub fn cues_csv(&self) -> String {
        crate::cues_csv_of(&self.cue_rows)
    }

    /// The one-line warning of a plan with contact windows or a chain jump, or `None`.
    pub fn hazard_line(&self) -> Option<String> {
        let plan = &self.plan;
        if !plan.has_hazards() {
            return None;
        }
        // On a tempo plan the times are read by its clock, as on the sheet.
        let time = |t: f64| self.clock.as_ref().map_or(t, |c| c.at(t).0);
        let mut parts = Vec::new();
        for m in &plan.contacts {
            parts.push(format!(
                "benches {} and {} touch from t = {:.3} s to {:.3} s at stations {:.1} m and {:.1} m",
                m.benches.0 + 1,
                m.benches.1 + 1,
                time(m.from_s),
                time(m.to_s),
                m.stations_m.0,
                m.stations_m.1
            ));
        }
        for m in &plan.jumps {
            parts.push(format!(
                "handle {} cannot follow the route from t = {:.3} s at station {:.1} m",
                m.handle,
                time(m.time_s),
                m.station_m
            ));
        }
        let clock = if self.clock.is_some() {
            format!(" ({TEMPO_CLOCK_EN}, at the planned tempo)")
        } else {
            String::new()
        };
        Some(format!(
            "this figure cannot be performed as planned: {}{clock}; the sheet marks it in red",
            parts.join("; ")
        ))
    }

    /// How many contact windows and chain jumps, in words ("1 contact window and 0 chain
    /// jumps").
    pub fn hazard_count(&self) -> String {
        let (c, j) = (self.plan.contacts.len(), self.plan.jumps.len());
        format!(
            "{c} contact window{} and {j} chain jump{}",
            if c == 1 { "" } else { "s" },
            if j == 1 { "" } else { "s" }
        )
    }
}

impl Report for FloorPlanAnswer {
    fn title(&self) -> String {
        format!("Floor plan of {}", self.plan.options.route_name)
    }

    fn headline(&self) -> String {
        let plan = &self.plan;
        let (fw, fh) = plan.footprint.size_m();
        let (cw, ch) = plan.cleared().size_m();
        format!(
            "Floor plan of {} for {} benches: scale {} on {} landscape, footprint on the route {:.2} m × {:.2} m ({:.2} m × {:.2} m with {} m clearance), {} stakes, duration {:.3} s",
            plan.options.route_name,
            plan.dragon.benches(),
            plan.scale_text(),
            plan.options.paper.name(),
            fw,
            fh,
            cw,
            ch,
            plan.options.clearance_m,
            plan.stakes.len(),
            self.clock
                .as_ref()
                .map_or(plan.duration_s(), |c| c.plan.time_s)
        )
    }

    /// The headline, the warning of a plan that cannot be performed, and the cue table. Both
    /// forms are the same plain text; the floor plan has no section in `summary.md`.
    fn report(&self, _form: Form) -> String {
        let mut text = format!("{}\n\n", self.headline());
        if self.plan.has_hazards() {
            text.push_str(&format!(
                "NOT PERFORMABLE AS PLANNED: {}, marked in red on the sheet (dragon floor-plan --json lists them)\n\n",
                self.hazard_count()
            ));
        }
        if let Some(v) = &self.venue {
            text.push_str(&v.lines());
            text.push('\n');
        }
        if let Some(c) = &self.clock {
            let t = &c.plan;
            text.push_str(&format!(
                "Cues at the planned tempo ({TEMPO_CLOCK_EN}; bar of {} beats, {} m a beat): {:.3} s from rest to rest (one constant speed takes {:.3} s)\n",
                c.drum.beats_per_bar, c.drum.stride_m, t.time_s, t.constant_time_s
            ));
        }
        text.push_str(&cue_table_of(&self.plan, &self.cue_rows));
        text
    }
}

#[derive(Serialize)]
struct PointDocument {
    x_m: f64,
    y_m: f64,
}

impl From<dragon_core::DVec2> for PointDocument {
    fn from(p: dragon_core::DVec2) -> Self {
        Self { x_m: p.x, y_m: p.y }
    }
}

#[derive(Serialize)]
struct PaperDocument {
    name: &'static str,
    width_mm: f64,
    height_mm: f64,
    orientation: &'static str,
}

#[derive(Serialize)]
struct FootprintDocument {
    min_x_m: f64,
    max_x_m: f64,
    min_y_m: f64,
    max_y_m: f64,
    width_m: f64,
    height_m: f64,
    clearance_m: f64,
    cleared_width_m: f64,
    cleared_height_m: f64,
    counts: &'static str,
}

#[derive(Serialize)]
struct BoxDocument {
    min_x_m: f64,
    max_x_m: f64,
    min_y_m: f64,
    max_y_m: f64,
}

#[derive(Serialize)]
struct ContactDocument {
    from_s: f64,
    to_s: f64,
    benches: [usize; 2],
    open_at_end: bool,
    stations_m: [f64; 2],
    position: PointDocument,
}

#[derive(Serialize)]
struct JumpDocument {
    time_s: f64,
    handle: usize,
    station_m: f64,
    position: PointDocument,
}

#[derive(Serialize)]
struct ConstantDocument {
    head_speed_m_s: f64,
    time_s: f64,
}

#[derive(Serialize)]
struct TempoDocument {
    time_s: f64,
    constant: ConstantDocument,
    cue_rows: usize,
    clock: &'static str,
    sections: usize,
    stride_m: f64,
    beats_per_bar: u32,
    bars: u64,
}

/// The JSON document of `dragon floor-plan --json` (the front end adds `files`).
#[derive(Serialize)]
struct FloorPlanDocument<'a> {
    scale: String,
    scale_denominator: u32,
    paper: PaperDocument,
    footprint: FootprintDocument,
    span_footprint: BoxDocument,
    run_up_m: f64,
    run_out_m: f64,
    benches: usize,
    contacts: Vec<ContactDocument>,
    jumps: Vec<JumpDocument>,
    stakes: usize,
    station_m: f64,
    length_m: f64,
    duration_s: f64,
    time_s: [f64; 2],
    cues: usize,
    tempo: Option<TempoDocument>,
    #[serde(skip_serializing_if = "Option::is_none")]
    venue: Option<&'a dragon_answers::VenueAnswer>,
}

impl Serialize for FloorPlanAnswer {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let plan = &self.plan;
        let (f, c, whole) = (plan.footprint, plan.cleared(), plan.span_footprint);
        let (run_up_m, run_out_m) = plan.lead_lengths_m();
        let (width_mm, height_mm) = plan.options.paper.size_mm();
        FloorPlanDocument {
            scale: plan.scale_text(),
            scale_denominator: plan.map.scale,
            paper: PaperDocument {
                name: plan.options.paper.name(),
                width_mm,
                height_mm,
                orientation: "landscape",
            },
            footprint: FootprintDocument {
                min_x_m: f.min_x_m,
                max_x_m: f.max_x_m,
                min_y_m: f.min_y_m,
                max_y_m: f.max_y_m,
                width_m: f.size_m().0,
                height_m: f.size_m().1,
                clearance_m: plan.options.clearance_m,
                cleared_width_m: c.size_m().0,
                cleared_height_m: c.size_m().1,
                counts: "every bench while both its handles are on the route between its start and end",
            },
            span_footprint: BoxDocument {
                min_x_m: whole.min_x_m,
                max_x_m: whole.max_x_m,
                min_y_m: whole.min_y_m,
                max_y_m: whole.max_y_m,
            },
            run_up_m,
            run_out_m,
            benches: plan.dragon.benches(),
            contacts: plan
                .contacts
                .iter()
                .map(|m| ContactDocument {
                    from_s: m.from_s,
                    to_s: m.to_s,
                    benches: [m.benches.0 + 1, m.benches.1 + 1],
                    open_at_end: m.open_at_end,
                    stations_m: [m.stations_m.0, m.stations_m.1],
                    position: m.position_m.into(),
                })
                .collect(),
            jumps: plan
                .jumps
                .iter()
                .map(|m| JumpDocument {
                    time_s: m.time_s,
                    handle: m.handle,
                    station_m: m.station_m,
                    position: m.position_m.into(),
                })
                .collect(),
            stakes: plan.stakes.len(),
            station_m: plan.options.station_m,
            length_m: plan.route.length_m(),
            duration_s: plan.duration_s(),
            time_s: [plan.span_s.0, plan.span_s.1],
            cues: plan.cues.len(),
            tempo: self.clock.as_ref().map(|c| TempoDocument {
                time_s: c.plan.time_s,
                constant: ConstantDocument {
                    head_speed_m_s: c.plan.constant_head_speed_m_s,
                    time_s: c.plan.constant_time_s,
                },
                cue_rows: self.cue_rows.len(),
                clock: TEMPO_CLOCK_EN,
                sections: c.sections.len(),
                stride_m: c.drum.stride_m,
                beats_per_bar: c.drum.beats_per_bar,
                bars: c.last_bar(),
            }),
            venue: self.venue.as_ref(),
        }
        .serialize(serializer)
    }
}
