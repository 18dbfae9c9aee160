//! `dragon tempo`: the fastest head-speed schedule along the route in force that keeps every
//! handle's speed and rate of change of speed within the `[tempo]` limits, against the best
//! constant speed of question 5.

use dragon_answers::TempoQuestion;

use clap::Args;
use dragon_core::solve::perform::Performance;
use dragon_core::solve::tempo::TempoPlan;
use dragon_plot::{DEFAULT_PNG_SCALE, Lang, TempoFigure, TempoProfile, Theme};

use crate::common::{Context, Problem};

/// Flags of `dragon tempo`.
#[derive(Args, Clone, Debug, Default)]
pub struct TempoArgs {
    /// Largest rate of change of any handle's speed, m/s² (tempo.max_handle_accel_m_s2;
    /// `inf` for no limit).
    #[arg(long, value_name = "M/S2", allow_negative_numbers = true)]
    pub max_accel: Option<f64>,
    /// Largest speed of any handle, m/s (tempo.max_handle_speed_m_s).
    #[arg(long, value_name = "M/S", allow_negative_numbers = true)]
    pub max_handle_speed: Option<f64>,
    /// Cap on the head's own speed, m/s (tempo.max_head_speed_m_s).
    #[arg(long, value_name = "M/S", allow_negative_numbers = true)]
    pub max_head_speed: Option<f64>,
    /// Start and end at full speed instead of at rest (tempo.from_rest = false).
    #[arg(long)]
    pub flying: bool,
    /// Largest distance between the plan's stations, m (tempo.station_step_m).
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub station_step: Option<f64>,
    /// Plan the fastest schedule of at most K constant head speeds instead, or with `auto`
    /// the fewest within 2 % of the exact plan (tempo.sections); also writes tempo.mid and
    /// tempo.wav.
    #[arg(long, value_name = "K|auto", allow_negative_numbers = true)]
    pub sections: Option<dragon_io::tempo::Sections>,
    /// Skip tempo.xlsx (the whole-second table), which takes most of the writing time.
    #[arg(long)]
    pub no_table: bool,
}

/// The flags write the keys of `[tempo]`.
impl crate::flags::FlagGroup for TempoArgs {
    fn apply(&self, to: &mut crate::flags::Settings) {
        to.put(
            self.max_accel,
            "--max-accel",
            "tempo.max_handle_accel_m_s2",
            |c| &mut c.tempo.max_handle_accel_m_s2,
        );
        to.put(
            self.max_handle_speed.map(Some),
            "--max-handle-speed",
            "tempo.max_handle_speed_m_s",
            |c| &mut c.tempo.max_handle_speed_m_s,
        );
        to.put(
            self.max_head_speed.map(Some),
            "--max-head-speed",
            "tempo.max_head_speed_m_s",
            |c| &mut c.tempo.max_head_speed_m_s,
        );
        to.put(
            self.flying.then_some(false),
            "--flying",
            "tempo.from_rest",
            |c| &mut c.tempo.from_rest,
        );
        to.put(
            self.sections.map(Some),
            "--sections",
            "tempo.sections",
            |c| &mut c.tempo.sections,
        );
        to.put(
            self.station_step,
            "--station-step",
            "tempo.station_step_m",
            |c| &mut c.tempo.station_step_m,
        );
    }
}

/// The figure's data: the plan thinned to about 4,000 points, keeping each one's largest
/// envelope dip.
pub fn figure_profile(p: &Performance, plan: &TempoPlan, accel: f64) -> TempoProfile {
    let s0 = plan.span_m.0;
    let every = (plan.stations.len() / 4000).max(1);
    let mut profile = TempoProfile {
        station_m: Vec::new(),
        head_speed_m_s: Vec::new(),
        envelope_m_s: Vec::new(),
        time_s: Vec::new(),
        constant_m_s: plan.constant_head_speed_m_s,
        joins_m: (1..p.route.segments().len())
            .map(|k| p.route.segment_start_m(k) - s0)
            .filter(|&j| j > 0.0 && j < plan.span_m.1 - s0)
            .collect(),
        segment_names: Vec::new(),
        accel_bands_m: Vec::new(),
        contest_route: false,
        times: (plan.time_s, plan.constant_time_s, plan.envelope_time_s),
        max_handle_accel_m_s2: accel,
        exact: None,
    };
    for chunk in plan.stations.chunks(every) {
        let low = chunk
            .iter()
            .min_by(|a, b| a.envelope_m_s.total_cmp(&b.envelope_m_s))
            .expect("chunks are not empty");
        let first = &chunk[0];
        profile.station_m.push(first.station_m - s0);
        profile.head_speed_m_s.push(first.head_speed_m_s);
        profile.envelope_m_s.push(low.envelope_m_s);
        profile.time_s.push(first.time_s);
    }
    let last = plan.stations.last().expect("a plan has stations");
    profile.station_m.push(last.station_m - s0);
    profile.head_speed_m_s.push(last.head_speed_m_s);
    profile.envelope_m_s.push(last.envelope_m_s);
    profile.time_s.push(last.time_s);
    profile
}

/// The stretches of `exact` (m from its span's start) where the handle-acceleration limit
/// holds it, runs of stations whose binding is `handle_accel`; runs closer than a metre are
/// one, and runs shorter than a tenth of a metre are left out.
fn accel_bands(exact: &TempoPlan) -> Vec<(f64, f64)> {
    let s0 = exact.span_m.0;
    let mut bands: Vec<(f64, f64)> = Vec::new();
    let mut run: Option<(f64, f64)> = None;
    for st in &exact.stations {
        let accel = matches!(
            st.binding,
            dragon_core::solve::tempo::Binding::HandleAccel { .. }
        );
        let s = st.station_m - s0;
        run = match (run, accel) {
            (Some((a, _)), true) => Some((a, s)),
            (None, true) => Some((s, s)),
            (Some(r), false) => {
                bands.push(r);
                None
            }
            (None, false) => None,
        };
    }
    bands.extend(run);
    let mut merged: Vec<(f64, f64)> = Vec::new();
    for b in bands {
        match merged.last_mut() {
            Some(last) if b.0 - last.1 < 1.0 => last.1 = b.1,
            _ => merged.push(b),
        }
    }
    merged.retain(|b| b.1 - b.0 >= 0.1);
    merged
}

/// The exact plan beside a sectioned one: the least and the largest head speed of each run of
/// about 1/2,000 of its stations, in station order, so that its ripples draw as a band.
fn exact_profile(
    exact: &TempoPlan,
    sections: &[dragon_core::solve::tempo::Section],
) -> dragon_plot::ExactProfile {
    let s0 = exact.span_m.0;
    let every = (exact.stations.len() / 2000).max(1);
    let mut out = dragon_plot::ExactProfile {
        station_m: Vec::new(),
        head_speed_m_s: Vec::new(),
        time_s: exact.time_s,
        sections: sections.len(),
        steps: sections
            .iter()
            .map(|c| (c.from_station_m - s0, c.to_station_m - s0, c.head_speed_m_s))
            .collect(),
    };
    for chunk in exact.stations.chunks(every) {
        let by_speed = |a: &&dragon_core::solve::tempo::TempoStation,
                        b: &&dragon_core::solve::tempo::TempoStation| {
            a.head_speed_m_s.total_cmp(&b.head_speed_m_s)
        };
        let lo = chunk.iter().min_by(by_speed).expect("chunks are not empty");
        let hi = chunk.iter().max_by(by_speed).expect("chunks are not empty");
        let (a, b) = if lo.station_m <= hi.station_m {
            (lo, hi)
        } else {
            (hi, lo)
        };
        for st in [a, b] {
            out.station_m.push(st.station_m - s0);
            out.head_speed_m_s.push(st.head_speed_m_s);
        }
    }
    out
}

/// Run `dragon tempo`.
pub fn run(args: &TempoArgs, ctx: Context) -> Result<(), Problem> {
    let answer = crate::common::ask(&TempoQuestion, &ctx.config)?;
    let (p, plan, limits) = (&answer.performance, &answer.plan, &answer.limits);
    // The drum's files are made before any file is written, so that neither can fail
    // half-way through the outputs.
    let drum = match answer.sectioned {
        Some(_) => Some((
            dragon_io::beats::tempo_midi(plan, answer.drum).map_err(Problem::failure)?,
            dragon_io::beats::click_wav(plan, answer.drum).map_err(Problem::failure)?,
        )),
        None => None,
    };
    let mut files = Vec::new();
    let csv = ctx.out_path("tempo.csv");
    ctx.write(&csv, dragon_io::tempo::tempo_csv(plan).as_bytes())?;
    files.push(csv);
    if !args.no_table {
        let table = dragon_io::tempo::tempo_table(p, plan).map_err(Problem::failure)?;
        let bytes = dragon_io::xlsx::state_table_workbook(&table, &p.dragon)
            .map_err(|e| Problem::failure(e.to_string()))?;
        let path = ctx.out_path("tempo.xlsx");
        ctx.write(&path, &bytes)?;
        files.push(path);
    }
    let theme = Theme::new(Lang::En).map_err(|e| Problem::failure(e.to_string()))?;
    let mut profile = figure_profile(p, plan, limits.max_handle_accel_m_s2);
    profile.exact = answer
        .sectioned
        .as_ref()
        .map(|s| exact_profile(&s.exact, &s.sections));
    let exact = answer.sectioned.as_ref().map_or(plan, |s| &s.exact);
    profile.accel_bands_m = accel_bands(exact);
    profile.contest_route = answer.contest_route;
    // The names of the segments the span starts on and of those starting at its joins.
    let s0 = plan.span_m.0;
    let segments = p.route.segments().len();
    let first = (0..segments)
        .rev()
        .find(|&k| p.route.segment_start_m(k) <= s0)
        .unwrap_or(0);
    profile.segment_names = std::iter::once(first)
        .chain((1..segments).filter(|&k| {
            let j = p.route.segment_start_m(k) - s0;
            j > 0.0 && j < plan.span_m.1 - s0
        }))
        .filter_map(|k| answer.segment_names.get(k).cloned())
        .collect();
    if profile.segment_names.len() != profile.joins_m.len() + 1 {
        profile.segment_names.clear();
    }
    let figure = TempoFigure {
        stem: "tempo".into(),
        profile: &profile,
    };
    let written = dragon_plot::write_figure(&figure, &theme, &ctx.out_dir, DEFAULT_PNG_SCALE)
        .map_err(|e| Problem::failure(e.to_string()))?;
    files.push(written.svg);
    files.push(written.png);
    if let Some((midi, wav)) = &drum {
        for (name, bytes) in [("tempo.mid", midi), ("tempo.wav", wav)] {
            let path = ctx.out_path(name);
            ctx.write(&path, bytes)?;
            files.push(path);
        }
    }
    if let Some(line) = answer.hazard_line() {
        crate::common::emit_err(&format!("dragon: warning: {line}"));
    }
    if let Some(line) = answer.venue.as_ref().and_then(|v| v.warning()) {
        crate::common::emit_err(&format!("dragon: warning: {line}"));
    }
    crate::common::tell(&ctx, &answer, &files)
}
