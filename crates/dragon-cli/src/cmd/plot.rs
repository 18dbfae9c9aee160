//! `dragon plot`: the paper's figures, as SVG and PNG in `<out>/figures/`. Each figure is
//! filled from the core's results; the drawing is dragon-plot's.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use dragon_answers::turn::shortest_turn_of;
use dragon_answers::{Collide, MaxSpeedQuestion, Question, Quiet, TurnChoice};
use dragon_core::solve::turnaround::ShortestTurn;
use dragon_core::{StateTable, coil_table, time_grid};
use dragon_plot::figures::turn::TurnShape;
use dragon_plot::{
    ContactFigure, DEFAULT_PNG_SCALE, Figure, FormationFigure, Lang, PitchScan, PitchScanFigure,
    PlotError, RatioFigure, RatioProfile, SeparationFigure, SpeedFigure, Theme, TurnFigure,
    snapshots, write_figure,
};
use rayon::prelude::*;
use serde_json::json;

use super::figure_data::{
    ContactData, RatioData, SPEED_STEP_S, contact_data, pitch_scan, ratio_data, turn_motion,
};
use crate::common::{Context, Part, Problem, print_json};
use dragon_answers::ProblemKind;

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

/// A drawing failure: bad input where the figure's own settings are to blame.
pub fn plot_problem(e: PlotError) -> Problem {
    match e {
        PlotError::BadInput(_) => Problem::bad_input_unkeyed(e.to_string()),
        _ => Problem::failure(e.to_string()),
    }
}

/// The slot of one result computed inside a `rayon::scope`.
type Slot<T> = Option<Result<T, Problem>>;

/// Take a slot's result; every slot is filled when its scope ends.
fn take<T>(slot: Slot<T>) -> Result<T, Problem> {
    slot.unwrap_or_else(|| Err(Problem::failure("a figure's data was not computed")))
}

/// The figures drawn, and why the others could not be.
#[derive(Debug, Default)]
pub struct Drawn {
    /// Each figure's SVG and PNG.
    pub files: Vec<PathBuf>,
    /// For each figure left out, which one and why.
    pub skipped: Vec<String>,
}

/// A figure's data, or why this configuration has none: an input error (a question without
/// an answer for this dragon) leaves the figure out, said in `skipped`, and the other figures
/// are still drawn; any other failure stops.
fn or_skip<T>(
    figure: &str,
    data: Result<T, Problem>,
    skipped: &mut Vec<String>,
) -> Result<Option<T>, Problem> {
    match data {
        Ok(v) => Ok(Some(v)),
        Err(p) if p.kind != ProblemKind::Failure => {
            skipped.push(format!("{figure}: {p}"));
            Ok(None)
        }
        Err(e) => Err(e),
    }
}

/// Draw `figures` side by side into `<out>/figures/`: each one's SVG and PNG.
fn draw(
    figures: &[Box<dyn Figure + Sync + '_>],
    args: &PlotArgs,
    ctx: &Context,
    skipped: Vec<String>,
) -> Result<Drawn, Problem> {
    let theme = Theme::new(args.lang).map_err(plot_problem)?;
    let dir = ctx.out_path("figures");
    let written: Vec<_> = figures
        .par_iter()
        .map(|f| write_figure(f.as_ref(), &theme, &dir, DEFAULT_PNG_SCALE))
        .collect::<Result<_, _>>()
        .map_err(plot_problem)?;
    Ok(Drawn {
        files: written.into_iter().flat_map(|w| [w.svg, w.png]).collect(),
        skipped,
    })
}

/// The figures of the motion itself, which need no question answered: the coil's formations
/// and the handles' speeds while coiling in and through the turn.
pub fn motion_figures(args: &PlotArgs, ctx: &Context) -> Result<Drawn, Problem> {
    let dragon = ctx.dragon()?;
    let handles = dragon.summary_handles();
    let coil = ctx.config.coil_in()?;
    let q1 = coil.motion();
    let duration = ctx.config.coil.duration_s;
    let tc = &ctx.config.turn;
    let (snaps, (q1_table, q4)) = rayon::join(
        || {
            let times = time_grid(0.0, duration, (duration / 5.0).max(1e-9));
            snapshots(&q1, &times)
                .map_err(|e| Problem::bad_input("coil.duration_s", format!("{e}")))
        },
        || {
            rayon::join(
                || {
                    Ok(coil_table(
                        &coil,
                        duration,
                        ctx.config.coil.step_s.min(1.0),
                    )?)
                },
                || {
                    let (q4, geometry) = turn_motion(&ctx.config)?;
                    let table =
                        StateTable::compute(&q4, &time_grid(tc.from_s, tc.to_s, SPEED_STEP_S))
                            .map_err(|e| Problem::bad_input("turn.from_s", format!("{e}")))?;
                    Ok((table, geometry.length_m() / tc.head_speed_m_s))
                },
            )
        },
    );
    let mut skipped = Vec::new();
    let snaps = or_skip("q1-formation", snaps, &mut skipped)?;
    let q1_table = or_skip("q1-speed", q1_table, &mut skipped)?;
    let q4 = or_skip("q4-speed", q4, &mut skipped)?;
    let mut figures: Vec<Box<dyn Figure + Sync>> = Vec::new();
    if let Some(snaps) = &snaps {
        figures.push(Box::new(FormationFigure {
            stem: "q1-formation".into(),
            route: &q1.route,
            dragon: &dragon,
            snapshots: snaps,
            columns: snaps.len().min(3),
        }));
    }
    if let Some(table) = &q1_table {
        figures.push(Box::new(SpeedFigure {
            stem: "q1-speed".into(),
            title: (
                "Question 1: handle speeds while coiling in".into(),
                "问题 1：盘入过程中把手的速度".into(),
            ),
            table,
            dragon: &dragon,
            handles: &handles,
            shade: None,
            stacked: false,
        }));
    }
    if let Some((table, turn_time_s)) = &q4 {
        figures.push(Box::new(SpeedFigure {
            stem: "q4-speed".into(),
            title: (
                "Question 4: handle speeds through the turnaround".into(),
                "问题 4：调头前后把手的速度".into(),
            ),
            table,
            dragon: &dragon,
            handles: &handles,
            shade: Some((
                0.0,
                *turn_time_s,
                "head on the S-curve".into(),
                "龙头在 S 形曲线上".into(),
            )),
            stacked: true,
        }));
    }
    draw(&figures, args, ctx, skipped)
}

/// Question 2's data for its figures, from its answer.
pub fn contact_of(ctx: &Context) -> Result<ContactData, Problem> {
    Collide
        .solve(&ctx.config, &Quiet)
        .and_then(|answer| contact_data(ctx, answer.outcome))
}

/// Question 3's scan for its figure, around the minimum pitch found from the configuration.
pub fn scan_of(ctx: &Context) -> Result<PitchScan, Problem> {
    crate::cmd::min_pitch::solve(ctx).and_then(|found| pitch_scan(ctx, found.result.pitch_m))
}

/// Question 4's shortest passable turn for the turn figure, from the answers layer; the
/// figure is still drawn without it, with a line on stderr saying why.
pub fn shortest_of(ctx: &Context) -> Option<ShortestTurn> {
    shortest_turn_of(&ctx.config)
        .map_err(|e| {
            crate::common::emit_err(&format!("dragon: no shortest turn in the turn figure: {e}"))
        })
        .ok()
}

/// Question 5's data for its figure, from its answer on the configured turn.
pub fn ratio_of(ctx: &Context) -> Result<RatioData, Problem> {
    let question = MaxSpeedQuestion {
        turn: TurnChoice::Configured,
        ratio_table: false,
    };
    question
        .solve(&ctx.config, &Quiet)
        .and_then(|answer| ratio_data(ctx, answer.answer))
}

/// Question 2's figures: the first contact, and the separation up to it.
pub fn contact_figures(
    args: &PlotArgs,
    ctx: &Context,
    data: Result<ContactData, Problem>,
) -> Result<Drawn, Problem> {
    let mut skipped = Vec::new();
    let contact = or_skip("q2-contact and q2-separation", data, &mut skipped)?.flatten();
    let dragon = ctx.dragon()?;
    let q1 = ctx.config.coil_in()?.motion();
    let mut figures: Vec<Box<dyn Figure + Sync>> = Vec::new();
    if let Some((t, trace)) = &contact {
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
    draw(&figures, args, ctx, skipped)
}

/// Question 3's figure: the pitch scan around the minimum pitch.
pub fn scan_figure(
    args: &PlotArgs,
    ctx: &Context,
    scan: Result<PitchScan, Problem>,
) -> Result<Drawn, Problem> {
    let mut skipped = Vec::new();
    let scan = or_skip("q3-pitch-scan", scan, &mut skipped)?;
    let mut figures: Vec<Box<dyn Figure + Sync>> = Vec::new();
    if let Some(scan) = &scan {
        figures.push(Box::new(PitchScanFigure {
            stem: "q3-pitch-scan".into(),
            scan,
        }));
    }
    draw(&figures, args, ctx, skipped)
}

/// Question 4's figure: the configured turn, with the `shortest` passable one if known.
pub fn turn_figure(
    args: &PlotArgs,
    ctx: &Context,
    shortest: Option<&ShortestTurn>,
) -> Result<Drawn, Problem> {
    let tc = &ctx.config.turn;
    let setup = crate::cmd::turn::setup(ctx)?;
    let mut skipped = Vec::new();
    let geometry = or_skip(
        "q4-turn",
        setup.geometry().map_err(Problem::from),
        &mut skipped,
    )?;
    let mut figures: Vec<Box<dyn Figure + Sync>> = Vec::new();
    if let Some(g) = &geometry {
        figures.push(Box::new(TurnFigure {
            stem: "q4-turn".into(),
            pitch_m: tc.pitch_m,
            turn: TurnShape {
                arcs: g.arcs().to_vec(),
                circle_radius_m: tc.radius_m,
            },
            shortest: shortest.map(|s| TurnShape {
                arcs: s.geometry.arcs().to_vec(),
                circle_radius_m: s.radius_m,
            }),
        }));
    }
    draw(&figures, args, ctx, skipped)
}

/// Question 5's figure: the speed ratio through the turn. A turn with no geometry has no
/// figure here; the turn figure says why.
pub fn ratio_figure(
    args: &PlotArgs,
    ctx: &Context,
    data: Result<RatioData, Problem>,
) -> Result<Drawn, Problem> {
    let dragon = ctx.dragon()?;
    let tc = &ctx.config.turn;
    let geometry = crate::cmd::turn::setup(ctx)?.geometry().ok();
    let mut skipped = Vec::new();
    let ratio = or_skip("q5-ratio", data, &mut skipped)?;
    let profile = ratio
        .zip(geometry.as_ref())
        .map(|((fastest, profile), g)| RatioProfile {
            times_s: profile.iter().map(|p| p.time_s).collect(),
            max_ratio: profile.iter().map(|p| p.ratio).collect(),
            peak_time_s: fastest.time_s,
            peak_ratio: fastest.max_ratio,
            peak_handle: fastest.handle,
            turn_s: Some((0.0, g.length_m())),
            limit: Some((tc.max_handle_speed_m_s, fastest.head_speed_m_s)),
        });
    let mut figures: Vec<Box<dyn Figure + Sync>> = Vec::new();
    if let Some(profile) = &profile {
        figures.push(Box::new(RatioFigure {
            stem: "q5-ratio".into(),
            dragon: &dragon,
            profile,
        }));
    }
    draw(&figures, args, ctx, skipped)
}

/// The answers' figures, each drawn by itself: the files in the order turn, speed ratio,
/// pitch scan, contact; the figures left out in question order.
#[derive(Debug, Default)]
pub struct AnswerFigures {
    /// Question 2's.
    pub contact: Option<Result<Drawn, Problem>>,
    /// Question 3's.
    pub scan: Option<Result<Drawn, Problem>>,
    /// Question 4's.
    pub turn: Option<Result<Drawn, Problem>>,
    /// Question 5's.
    pub ratio: Option<Result<Drawn, Problem>>,
}

impl AnswerFigures {
    /// All of them in one list.
    pub fn collect(self) -> Result<Drawn, Problem> {
        let [contact, scan, turn, ratio] =
            [self.contact, self.scan, self.turn, self.ratio].map(take);
        let (contact, scan, turn, ratio) = (contact?, scan?, turn?, ratio?);
        let mut drawn = Drawn::default();
        for d in [&turn, &ratio, &scan, &contact] {
            drawn.files.extend(d.files.iter().cloned());
        }
        for d in [contact, scan, turn, ratio] {
            drawn.skipped.extend(d.skipped);
        }
        Ok(drawn)
    }
}

/// The figures of the answers: the first contact and the separation up to it, the pitch
/// scan, the turn with the shortest passable one, and the speed ratio through the turn. Each
/// answer is found and drawn side by side with the others.
pub fn answer_figures(args: &PlotArgs, ctx: &Context) -> Result<Drawn, Problem> {
    let mut drawn = AnswerFigures::default();
    let AnswerFigures {
        contact,
        scan,
        turn,
        ratio,
    } = &mut drawn;
    rayon::scope(|s| {
        s.spawn(|_| *contact = Some(contact_figures(args, ctx, contact_of(ctx))));
        s.spawn(|_| *scan = Some(scan_figure(args, ctx, scan_of(ctx))));
        s.spawn(|_| *turn = Some(turn_figure(args, ctx, shortest_of(ctx).as_ref())));
        s.spawn(|_| *ratio = Some(ratio_figure(args, ctx, ratio_of(ctx))));
    });
    drawn.collect()
}

/// Write every figure the configuration allows into `<out>/figures/`, both kinds side by
/// side.
pub fn compute(args: &PlotArgs, ctx: &Context) -> Result<Drawn, Problem> {
    let (motion, answers) = rayon::join(|| motion_figures(args, ctx), || answer_figures(args, ctx));
    let (mut drawn, answers) = (motion?, answers?);
    drawn.files.extend(answers.files);
    drawn.skipped.extend(answers.skipped);
    Ok(drawn)
}

/// Run `dragon plot`. Figures whose question has no answer for this dragon are left out
/// with a line each on stderr; if none can be drawn, the first reason is the error.
pub fn run(args: &PlotArgs, ctx: Context) -> Result<(), Problem> {
    let started = Instant::now();
    crate::common::questions_side_by_side();
    let drawn = compute(args, &ctx)?;
    if drawn.files.is_empty()
        && let Some(why) = drawn.skipped.first()
    {
        return Err(Problem::bad_input_unkeyed(format!(
            "no figure can be drawn: {why}"
        )));
    }
    for why in &drawn.skipped {
        crate::common::emit_err(&format!("dragon: not drawn: {why}"));
    }
    let files = drawn.files;
    let ms = started.elapsed().as_secs_f64() * 1e3;
    if ctx.json {
        return print_json(
            &json!({ "lang": args.lang.code(), "files": files, "skipped": drawn.skipped, "time_ms": ms }),
        );
    }
    for f in &files {
        crate::common::emit(&(format!("wrote {}", f.display()) + "\n"));
    }
    crate::common::emit(&(format!("{} figures in {ms:.0} ms", files.len() / 2) + "\n"));
    Ok(())
}

/// The figures' part of `dragon solve`: `motion` and `answers` already drawn (beside the
/// questions). Figures left out are listed.
pub fn part(motion: Drawn, answers: Drawn) -> Result<Part, Problem> {
    let files: Vec<PathBuf> = motion.files.into_iter().chain(answers.files).collect();
    let skipped: Vec<String> = motion.skipped.into_iter().chain(answers.skipped).collect();
    for why in &skipped {
        crate::common::emit_err(&format!("dragon: not drawn: {why}"));
    }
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
    for why in &skipped {
        markdown.push_str(&format!("Not drawn: {why}\n\n"));
    }
    let headline = match skipped.len() {
        0 => format!("{} files", files.len()),
        n => format!("{} files; {n} figure(s) not drawn (see above)", files.len()),
    };
    Ok(Part {
        title: "Figures".into(),
        markdown,
        headline,
        files,
    })
}
