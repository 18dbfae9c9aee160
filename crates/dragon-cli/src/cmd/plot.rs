//! `dragon plot`: the paper's figures, as SVG and PNG in `<out>/figures/`. Each figure is
//! filled from the core's results; the drawing is dragon-plot's.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use dragon_core::collide::PairFilter;
use dragon_core::contact::{ContactOptions, separation_trace};
use dragon_core::solve::max_speed::{max_head_speed, ratio_profile};
use dragon_core::solve::min_pitch::{PitchProblem, SearchOptions, min_pitch, pitch_grid};
use dragon_core::solve::terminate::{Outcome, termination};
use dragon_core::solve::turnaround::{ShortestOptions, shortest_turn};
use dragon_core::{Motion, StateTable, TurnGeometry, coil_table, time_grid};
use dragon_plot::figures::turn::TurnShape;
use dragon_plot::{
    ContactFigure, DEFAULT_PNG_SCALE, Figure, FormationFigure, Lang, PitchScan, PitchScanFigure,
    PlotError, RatioFigure, RatioProfile, SeparationFigure, SeparationTrace, SpeedFigure, Theme,
    TurnFigure, snapshots, write_figure,
};
use rayon::prelude::*;
use serde_json::json;

use crate::common::{CliError, Context, Part, print_json};

/// Flags of `dragon plot`.
#[derive(Args, Clone, Debug, Default)]
pub struct PlotArgs {
    /// Label language: `en` (default) or `zh` (needs the fonts-wqy-microhei package).
    #[arg(long, value_name = "en|zh", default_value = "en", value_parser = parse_lang)]
    pub lang: Lang,
}

/// Parse `--lang`.
pub fn parse_lang(s: &str) -> Result<Lang, String> {
    s.parse()
}

impl From<PlotError> for CliError {
    fn from(e: PlotError) -> Self {
        match e {
            PlotError::BadInput(_) => Self::Input(e.to_string()),
            _ => Self::Failure(e.to_string()),
        }
    }
}

/// Sampling steps of the figures' curves, in seconds: fine enough that the speed jumps of the
/// turn (a bench crossing a join, every 1.65 s) are resolved rather than aliased.
const SPEED_STEP_S: f64 = 0.05;
/// Number of samples of the separation trace up to T.
const TRACE_SAMPLES: usize = 4000;

/// The question-4 motion on its clock: the head enters the turn at t = 0.
fn turn_motion(ctx: &Context) -> Result<(Motion, TurnGeometry), CliError> {
    let setup = crate::cmd::turn::setup(ctx)?;
    Ok((setup.motion()?, setup.geometry()?))
}

/// The separation trace up to `t_end_s`, with the windows where the sampled separation is
/// not positive.
fn trace(motion: &Motion, t_end_s: f64) -> Result<SeparationTrace, CliError> {
    let mut times = time_grid(0.0, t_end_s, t_end_s / TRACE_SAMPLES as f64);
    if times.last().is_none_or(|&t| t < t_end_s) {
        times.push(t_end_s);
    }
    let points = separation_trace(motion, &times, PairFilter::All)
        .map_err(|e| CliError::Input(format!("coil.start_turn: {e}")))?;
    Ok(SeparationTrace::from_points(&points, t_end_s))
}

/// The question-3 scan reaches this far on each side of the minimum pitch.
const SCAN_HALF_WIDTH_M: f64 = 0.1;
/// Spacing of the scanned pitches.
const CURVE_STEP_M: f64 = 0.0025;
/// Samples of the separation along one pitch's way in to the circle, each a full
/// closest-pair query.
const SCAN_SAMPLES: usize = 300;

/// The question-3 scan around the minimum pitch, for the figure: at each pitch the smallest
/// separation on the way in, sampled in time (an upper bound of the true minimum; an exact
/// verdict costs up to a second a pitch), shaded where no sample overlaps. The minimum pitch
/// itself is the core solver's exact answer, and the shaded run above it starts there.
fn pitch_scan(ctx: &Context) -> Result<PitchScan, CliError> {
    let problem = PitchProblem {
        coil: ctx.config.coil_in()?,
        radius_m: ctx.config.turn.radius_m,
    };
    let opts = SearchOptions::default_for(&problem);
    let found = min_pitch(&problem, &opts)?;
    let from = (found.pitch_m - SCAN_HALF_WIDTH_M).max(opts.from_m);
    let to = found.pitch_m + SCAN_HALF_WIDTH_M;
    let pitches = pitch_grid(from, to, CURVE_STEP_M);
    let curve: Vec<f64> = pitches
        .par_iter()
        .map(|&p| {
            let t_end = problem.arrival_time_s(p);
            let times = time_grid(0.0, t_end, t_end / SCAN_SAMPLES as f64);
            Ok::<_, CliError>(
                separation_trace(&problem.at(p).motion(), &times, PairFilter::All)
                    .map_err(|e| CliError::Input(format!("coil.pitch_m: {e}")))?
                    .iter()
                    .map(|q| q.separation_m)
                    .fold(f64::INFINITY, f64::min),
            )
        })
        .collect::<Result<_, _>>()?;
    let mut feasible: Vec<(f64, f64)> = Vec::new();
    let mut run: Option<(f64, f64)> = None;
    for (&p, &sep) in pitches.iter().zip(&curve) {
        // Below the exact minimum nothing is feasible, whatever the samples say.
        let free = sep > 0.0 && p >= found.pitch_m;
        run = match (free, run) {
            (true, None) => Some((p, p)),
            (true, Some((a, _))) => Some((a, p)),
            (false, Some(r)) => {
                feasible.push(r);
                None
            }
            (false, None) => None,
        };
    }
    feasible.extend(run);
    if let Some(first) = feasible.first_mut()
        && first.0 - found.pitch_m < CURVE_STEP_M
    {
        first.0 = found.pitch_m;
    }
    Ok(PitchScan {
        pitches_m: pitches,
        limiting_sep_m: curve,
        feasible_m: feasible,
        min_pitch_m: found.pitch_m,
    })
}

/// Write every figure the configuration allows into `<out>/figures/`.
pub fn compute(args: &PlotArgs, ctx: &Context) -> Result<Vec<PathBuf>, CliError> {
    let theme = Theme::new(args.lang)?;
    let dir = ctx.out_path("figures");
    let dragon = ctx.dragon()?;
    let handles = dragon.summary_handles();
    // Question 1.
    let coil = ctx.config.coil_in()?;
    let q1 = coil.motion();
    let duration = ctx.config.coil.duration_s;
    let snap_times = time_grid(0.0, duration, (duration / 5.0).max(1e-9));
    let snaps = snapshots(&q1, &snap_times)
        .map_err(|e| CliError::Input(format!("coil.duration_s: {e}")))?;
    let q1_table = coil_table(&coil, duration, ctx.config.coil.step_s.min(1.0))?;
    // Question 2.
    let ended = match termination(&coil, &ContactOptions::default())? {
        Outcome::Contact(t) => Some(t),
        Outcome::ReachesCentre { time_s } => {
            crate::common::emit_err(&format!(
                "dragon: no contact before the head reaches the centre at {time_s:.3} s: \
                 no contact figures"
            ));
            None
        }
    };
    let separation = ended
        .as_ref()
        .map(|t| trace(&q1, t.contact.time_s))
        .transpose()?;
    // Question 4.
    let (q4, geometry) = turn_motion(ctx)?;
    let tc = &ctx.config.turn;
    let q4_table = StateTable::compute(&q4, &time_grid(tc.from_s, tc.to_s, SPEED_STEP_S))
        .map_err(|e| CliError::Input(format!("turn.from_s: {e}")))?;
    let turn_time_s = geometry.length_m() / tc.head_speed_m_s;
    let setup = crate::cmd::turn::setup(ctx)?;
    // The slow solvers side by side: the pitch scan, and the shortest passable turn.
    let (scan, shortest) = rayon::join(
        || pitch_scan(ctx),
        || shortest_turn(&setup, &ShortestOptions::default()),
    );
    let scan = scan?;
    let shortest = shortest
        .map_err(|e| {
            crate::common::emit_err(&format!("dragon: no shortest turn in the turn figure: {e}"))
        })
        .ok();
    // Question 5, on the 1 m/s clock where time equals the head's route position.
    let fastest = max_head_speed(&setup, tc.max_handle_speed_m_s)?;
    let profile = ratio_profile(&setup, SPEED_STEP_S)?;
    let ratio = RatioProfile {
        times_s: profile.iter().map(|p| p.time_s).collect(),
        max_ratio: profile.iter().map(|p| p.ratio).collect(),
        peak_time_s: fastest.time_s,
        peak_ratio: fastest.max_ratio,
        peak_handle: fastest.handle,
        turn_s: Some((0.0, geometry.length_m())),
        limit: Some((tc.max_handle_speed_m_s, fastest.head_speed_m_s)),
    };

    let mut figures: Vec<Box<dyn Figure + Sync>> = vec![
        Box::new(FormationFigure {
            stem: "q1-formation".into(),
            route: &q1.route,
            dragon: &dragon,
            snapshots: &snaps,
            columns: snaps.len().min(3),
        }),
        Box::new(SpeedFigure {
            stem: "q1-speed".into(),
            title: (
                "Question 1: handle speeds while coiling in".into(),
                "问题 1：盘入过程中把手的速度".into(),
            ),
            table: &q1_table,
            dragon: &dragon,
            handles: &handles,
            shade: None,
            stacked: false,
        }),
        Box::new(SpeedFigure {
            stem: "q4-speed".into(),
            title: (
                "Question 4: handle speeds through the turnaround".into(),
                "问题 4：调头前后把手的速度".into(),
            ),
            table: &q4_table,
            dragon: &dragon,
            handles: &handles,
            shade: Some((
                0.0,
                turn_time_s,
                "head on the S-curve".into(),
                "龙头在 S 形曲线上".into(),
            )),
            stacked: true,
        }),
        Box::new(TurnFigure {
            stem: "q4-turn".into(),
            pitch_m: tc.pitch_m,
            turn: TurnShape {
                arcs: geometry.arcs().to_vec(),
                circle_radius_m: tc.radius_m,
            },
            shortest: shortest.as_ref().map(|s| TurnShape {
                arcs: s.geometry.arcs().to_vec(),
                circle_radius_m: s.radius_m,
            }),
        }),
        Box::new(PitchScanFigure {
            stem: "q3-pitch-scan".into(),
            scan: &scan,
        }),
        Box::new(RatioFigure {
            stem: "q5-ratio".into(),
            dragon: &dragon,
            profile: &ratio,
        }),
    ];
    if let (Some(t), Some(trace)) = (&ended, &separation) {
        figures.push(Box::new(ContactFigure {
            stem: "q2-contact".into(),
            route: &q1.route,
            dragon: &dragon,
            formation: &t.formation,
            benches: t.contact.benches,
            time_s: t.contact.time_s,
            zoom_half_m: 1.2,
        }));
        figures.push(Box::new(SeparationFigure {
            stem: "q2-separation".into(),
            trace,
        }));
    }
    let written: Vec<_> = figures
        .par_iter()
        .map(|f| write_figure(f.as_ref(), &theme, &dir, DEFAULT_PNG_SCALE))
        .collect::<Result<_, _>>()?;
    Ok(written.into_iter().flat_map(|w| [w.svg, w.png]).collect())
}

/// Run `dragon plot`.
pub fn run(args: &PlotArgs, ctx: Context) -> Result<(), CliError> {
    let started = Instant::now();
    let files = compute(args, &ctx)?;
    let ms = started.elapsed().as_secs_f64() * 1e3;
    if ctx.json {
        return print_json(&json!({ "lang": args.lang.code(), "files": files, "time_ms": ms }));
    }
    for f in &files {
        crate::common::emit(&(format!("wrote {}", f.display()) + "\n"));
    }
    crate::common::emit(&(format!("{} figures in {ms:.0} ms", files.len() / 2) + "\n"));
    Ok(())
}

/// The figures' part of `dragon solve`.
pub fn part(ctx: &Context) -> Result<Part, CliError> {
    let files = compute(&PlotArgs::default(), ctx)?;
    let mut markdown = String::new();
    for f in files
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "png"))
    {
        let name = f
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        markdown.push_str(&format!("![{name}](figures/{name})\n\n"));
    }
    Ok(Part {
        title: "Figures".into(),
        markdown,
        headline: format!("{} files", files.len()),
        files,
    })
}
