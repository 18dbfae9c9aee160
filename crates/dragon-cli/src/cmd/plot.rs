//! `dragon plot`: the paper's figures, as SVG and PNG in `<out>/figures/`. Each figure is
//! filled from the core's results; the drawing is dragon-plot's.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use dragon_core::collide::PairFilter;
use dragon_core::contact::{ContactOptions, separation_trace};
use dragon_core::solve::terminate::{Outcome, termination};
use dragon_core::{Motion, StateTable, TurnGeometry, coil_table, time_grid};
use dragon_plot::figures::turn::TurnShape;
use dragon_plot::{
    ContactFigure, DEFAULT_PNG_SCALE, Figure, FormationFigure, Lang, PlotError, SeparationFigure,
    SeparationTrace, SpeedFigure, Theme, TurnFigure, snapshots, write_figure,
};
use rayon::prelude::*;
use serde_json::json;

use crate::common::{CliError, Context, Part, print_json};

/// Flags of `dragon plot`.
#[derive(Args, Clone, Debug, Default)]
pub struct PlotArgs {
    /// Label language: `en` (default) or `zh` (needs the fonts-wqy-microhei package).
    #[arg(long, value_name = "LANG", default_value = "en", value_parser = parse_lang)]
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
    let t = &ctx.config.turn;
    let geometry = TurnGeometry::new(t.pitch_m, t.radius_m, t.ratio)?;
    let motion = Motion {
        route: geometry.route(),
        dragon: ctx.dragon()?,
        head_sigma_at_zero_m: 0.0,
        head_speed_m_s: t.head_speed_m_s,
    };
    Ok((motion, geometry))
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
    let mut windows = Vec::new();
    let mut open: Option<f64> = None;
    for p in &points {
        match (p.separation_m <= 0.0, open) {
            (true, None) => open = Some(p.time_s),
            (false, Some(a)) => {
                windows.push((a, p.time_s));
                open = None;
            }
            _ => {}
        }
    }
    Ok(SeparationTrace {
        times_s: points.iter().map(|p| p.time_s).collect(),
        min_sep_m: points.iter().map(|p| p.separation_m).collect(),
        contact_windows_s: windows,
        contact_time_s: t_end_s,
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
            eprintln!(
                "dragon: no contact before the head reaches the centre at {time_s:.3} s: \
                 no contact figures"
            );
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
            shortest: None,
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
        println!("wrote {}", f.display());
    }
    println!("{} figures in {ms:.0} ms", files.len() / 2);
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
        files,
    })
}
