//! `dragon solve`: every question with the configuration's values, their files, and one
//! `summary.md` with the paper tables and how long each part took.

use std::time::{Duration, Instant};

use clap::Args;
use serde_json::json;

use super::figure_data;
use super::plot::PlotArgs;
use crate::common::{Context, Part, Problem, emit, print_json};
use dragon_answers::ProblemKind;

/// Flags of `dragon solve`.
#[derive(Args, Clone, Debug, Default)]
pub struct SolveArgs {
    /// Print the whole summary.md, not only the answers.
    #[arg(long)]
    pub verbose: bool,
}

/// One finished part: its name, its section and how long it took.
type Done = (&'static str, Part, Duration);

/// Run one question's part, timed. A part refusing its input means its question has no
/// answer for this dragon (a 2-bench dragon never touches itself, so it has no minimum
/// pitch): that is reported in its section and the others still run. The configuration was
/// checked before any part ran.
fn settle<T>(
    name: &'static str,
    part: impl FnOnce() -> Result<(Part, T), Problem>,
) -> Result<(Done, Option<T>), Problem> {
    let started = Instant::now();
    let (part, found) = match part() {
        Ok((p, found)) => (p, Some(found)),
        Err(p) if p.kind != ProblemKind::Failure => {
            let why = p.to_string();
            (
                Part {
                    title: format!("{name}: no answer"),
                    markdown: format!("No answer: {why}\n"),
                    headline: why.clone(),
                    files: Vec::new(),
                },
                None,
            )
        }
        Err(e) => return Err(e),
    };
    Ok(((name, part, started.elapsed()), found))
}

/// Every question side by side, each answer's figures drawn as soon as it is found.
fn solve_all(ctx: &Context) -> Result<Vec<Done>, Problem> {
    use super::plot::{self, AnswerFigures};
    let (mut q1, mut q2, mut q3, mut q4, mut q5) = (None, None, None, None, None);
    let mut motion_figures = None;
    let mut answer_figures = AnswerFigures::default();
    let AnswerFigures {
        contact,
        scan,
        turn,
        ratio,
    } = &mut answer_figures;
    let args = PlotArgs::default();
    let figures_started = Instant::now();
    // Each question's figures follow from its answer alone, so each is drawn right after it,
    // beside the questions still running. A question with no answer leaves its figure data to
    // fail again, and be reported, with its figures; one that failed outright has none drawn.
    // The scope starts its tasks first in, first out: the long chains that run on one thread
    // go first (the turn search, then the minimum pitch with its scan, and the coil's
    // formations figure), so that the end is left to work that splits across both cores (the
    // separation trace and its figures).
    rayon::scope_fifo(|s| {
        s.spawn_fifo(|_| {
            let done = settle("turn", || super::turn::part(ctx));
            if let Ok((_, found)) = &done {
                let shortest = match found {
                    Some(Some(found)) => Some(found.clone()),
                    _ => plot::shortest_of(ctx),
                };
                *turn = Some(plot::turn_figure(&args, ctx, shortest.as_ref()));
            }
            q4 = Some(done);
        });
        s.spawn_fifo(|_| {
            let done = settle("min-pitch", || super::min_pitch::part(ctx));
            if let Ok((_, found)) = &done {
                let data = match found {
                    Some(found) => figure_data::pitch_scan(ctx, found.pitch_m),
                    None => plot::scan_of(ctx),
                };
                *scan = Some(plot::scan_figure(&args, ctx, data));
            }
            q3 = Some(done);
        });
        s.spawn_fifo(|_| {
            motion_figures = Some(plot::motion_figures(&args, ctx));
        });
        s.spawn_fifo(|_| {
            let done = settle("max-speed", || super::max_speed::part(ctx));
            if let Ok((_, found)) = &done {
                let data = match found {
                    Some(fastest) => figure_data::ratio_data(ctx, *fastest),
                    None => plot::ratio_of(ctx),
                };
                *ratio = Some(plot::ratio_figure(&args, ctx, data));
            }
            q5 = Some(done);
        });
        s.spawn_fifo(|_| q1 = Some(settle("coil", || Ok((super::coil::part(ctx)?, ())))));
        s.spawn_fifo(|_| {
            let done = settle("collide", || super::collide::part(ctx));
            if let Ok((_, found)) = &done {
                let data = match found {
                    Some(outcome) => figure_data::contact_data(ctx, outcome.clone()),
                    None => plot::contact_of(ctx),
                };
                *contact = Some(plot::contact_figures(&args, ctx, data));
            }
            q2 = Some(done);
        });
    });
    let missing = || Problem::failure("a question was not run");
    let (d1, _) = q1.ok_or_else(missing)??;
    let (d2, _) = q2.ok_or_else(missing)??;
    let (d3, _) = q3.ok_or_else(missing)??;
    let (d4, _) = q4.ok_or_else(missing)??;
    let (d5, _) = q5.ok_or_else(missing)??;
    // The figures' time counts from the start: they were drawn beside the questions.
    let (mut figures, _) = settle("plot", || {
        let motion = motion_figures.ok_or_else(missing)??;
        Ok((plot::part(motion, answer_figures.collect()?)?, ()))
    })?;
    figures.2 = figures_started.elapsed();
    Ok(vec![d1, d2, d3, d4, d5, figures])
}

/// Run `dragon solve`.
pub fn run(args: &SolveArgs, ctx: Context) -> Result<(), Problem> {
    let started = Instant::now();
    crate::common::emit_err("solving the five questions …");
    crate::common::questions_side_by_side();
    let done = solve_all(&ctx)?;
    let total = started.elapsed();
    let mut md = String::from("# bench-dragon: results\n\n");
    md.push_str("The questions run side by side, so their times overlap; the figures follow.\n\n");
    md.push_str("| part | time (ms) | files |\n|---|---|---|\n");
    for (name, p, dt) in &done {
        let files: Vec<String> = p
            .files
            .iter()
            .map(|f| format!("`{}`", f.display()))
            .collect();
        md.push_str(&format!(
            "| {name} | {:.1} | {} |\n",
            dt.as_secs_f64() * 1e3,
            files.join(", ")
        ));
    }
    md.push_str(&format!(
        "| total | {:.1} | |\n\n",
        total.as_secs_f64() * 1e3
    ));
    for (_, p, _) in &done {
        md.push_str(&format!("## {}\n\n{}\n", p.title, p.markdown));
    }
    let summary = ctx.out_path("summary.md");
    ctx.write(&summary, md.as_bytes())?;
    if ctx.json {
        let parts: Vec<_> = done
            .iter()
            .map(|(name, p, dt)| json!({ "part": name, "title": p.title, "time_ms": dt.as_secs_f64() * 1e3, "files": p.files }))
            .collect();
        return print_json(
            &json!({ "parts": parts, "summary": summary, "time_ms": total.as_secs_f64() * 1e3 }),
        );
    }
    if args.verbose {
        emit(&md);
    } else {
        let mut text = String::new();
        for (_, p, dt) in &done {
            text.push_str(&format!(
                "{}: {} ({:.0} ms)\n",
                p.title,
                p.headline,
                dt.as_secs_f64() * 1e3
            ));
        }
        text.push_str(&format!(
            "\nAll files are in {} ({:.1} s in all); {} has every table; --verbose prints it.\n",
            ctx.out_dir.display(),
            total.as_secs_f64(),
            summary.display()
        ));
        emit(&text);
        return Ok(());
    }
    emit(&format!("wrote {}\n", summary.display()));
    Ok(())
}
