//! `dragon collide`: question 2, the termination time T (the first contact of two
//! non-neighbouring benches on the coil-in) and every handle's state at T.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use dragon_answers::{Collide, Collision, Question, Quiet, document};
use dragon_core::collide::PairFilter;
use dragon_core::separation_trace;
use dragon_core::solve::terminate::{Outcome, Termination};
use dragon_core::{Dragon, StateTable, time_grid};
use serde_json::{Value, json};

use crate::common::{Context, Part, Problem, emit, print_json, summary_table};

/// Flags of `dragon collide`.
#[derive(Args, Clone, Debug, Default)]
pub struct CollideArgs {
    /// Write the smallest separation against time, up to T, as CSV.
    #[arg(long, value_name = "FILE")]
    pub trace: Option<PathBuf>,
    /// Time step of the trace in seconds.
    #[arg(long, default_value_t = 0.05, value_name = "S")]
    pub trace_step: f64,
}

/// What `dragon collide` computed.
pub struct CollideResult {
    /// Question 2's answer.
    pub answer: Collision,
    /// The state table at T (one row), if the coil terminates.
    pub table: Option<StateTable>,
    /// Files written.
    pub files: Vec<PathBuf>,
}

/// Name of bench `b` (0-based) for people: number (1-based) and official name.
fn bench_label(dragon: &Dragon, b: usize) -> String {
    format!("bench {} ({})", b + 1, dragon.bench_name(b))
}

/// How the contact looks: whose corner against whose side.
fn feature_text(dragon: &Dragon, t: &Termination) -> String {
    let (a, b) = t.contact.benches;
    let f = t.contact.feature;
    let (corner_of, side_of) = if f.side_of_first { (b, a) } else { (a, b) };
    format!(
        "the {} corner of {} against the {} side of {}",
        f.corner.name(),
        bench_label(dragon, corner_of),
        f.side.name(),
        bench_label(dragon, side_of)
    )
}

/// Compute question 2 and write its files.
pub fn compute(args: &CollideArgs, ctx: &Context) -> Result<CollideResult, Problem> {
    let setup = ctx.config.coil_in()?;
    ctx.config
        .check_search_work(&[setup.pitch_m], "coil.pitch_m")?;
    let dragon = setup.dragon;
    if let Some(path) = &args.trace {
        crate::common::check_output_file("--trace", path)?;
    }
    // The trace's size is known before any work: at most the time to the centre over the step.
    if args.trace.is_some() {
        let step = args.trace_step;
        if !(step.is_finite() && step > 0.0) {
            return Err(Problem::bad_input(
                "--trace-step",
                format!(
                    "must be a finite positive time, got {}",
                    dragon_io::limits::short(step)
                ),
            ));
        }
        let points = setup.time_to_centre_s() / step;
        if points > dragon_io::limits::MAX_SAMPLES {
            return Err(Problem::bad_input(
                "--trace-step",
                format!(
                    "up to {} trace points to the centre; at most {} are written (raise the step)",
                    dragon_io::limits::short(points.ceil()),
                    dragon_io::limits::short(dragon_io::limits::MAX_SAMPLES)
                ),
            ));
        }
    }
    let answer = Collide.solve(&ctx.config, &Quiet)?;
    let outcome = &answer.outcome;
    let mut files = Vec::new();
    let mut table = None;
    let end_s = match outcome {
        Outcome::Contact(t) => {
            let motion = setup.motion();
            let row = StateTable::compute(&motion, &[t.contact.time_s])
                .map_err(|e| Problem::failure(e.to_string()))?;
            let bytes =
                dragon_io::xlsx::snapshot_workbook(&dragon, &row.positions, &row.speeds_m_s)
                    .map_err(|e| Problem::failure(e.to_string()))?;
            let path = ctx.out_path("result2.xlsx");
            ctx.write(&path, &bytes)?;
            files.push(path);
            table = Some(row);
            t.contact.time_s
        }
        Outcome::ReachesCentre { time_s } => *time_s,
    };
    if let Some(path) = &args.trace {
        let times = time_grid(0.0, end_s, args.trace_step);
        let trace = separation_trace(&setup.motion(), &times, PairFilter::All)
            .map_err(|e| Problem::failure(e.to_string()))?;
        let mut csv = String::from("time_s,separation_m,bench_a,bench_b\n");
        for p in &trace {
            let _ = writeln!(
                csv,
                "{:.6},{:.9},{},{}",
                p.time_s,
                p.separation_m,
                p.benches.0 + 1,
                p.benches.1 + 1
            );
        }
        ctx.write(path, csv.as_bytes())?;
        files.push(path.clone());
    }
    Ok(CollideResult {
        answer,
        table,
        files,
    })
}

/// The JSON document of `dragon collide`: the shared document and the files written.
fn to_json(r: &CollideResult) -> Result<Value, Problem> {
    let mut doc = document(&r.answer)?;
    doc["files"] = json!(r.files);
    Ok(doc)
}

/// The human-readable report.
fn report(dragon: &Dragon, r: &CollideResult, markdown: bool) -> String {
    let mut out = String::new();
    match &r.answer.outcome {
        Outcome::Contact(t) => {
            let (a, b) = t.contact.benches;
            let h = t.formation.handles()[0].position;
            // Markdown joins consecutive lines into one paragraph: keep the sentences apart.
            let end = if markdown { "\n\n" } else { "\n" };
            let _ = write!(out, "Termination time T = {:.6} s{end}", t.contact.time_s);
            let _ = write!(
                out,
                "First contact: {} and {}: {}.{end}",
                bench_label(dragon, a),
                bench_label(dragon, b),
                feature_text(dragon, t)
            );
            let _ = writeln!(
                out,
                "Head at ({:.6}, {:.6}) m, θ = {:.6} rad, r = {:.6} m ({} conservative-advancement steps).\n",
                h.x, h.y, t.head_theta_rad, t.head_radius_m, t.contact.steps
            );
            if let Some(table) = &r.table {
                out.push_str(&summary_table(
                    table,
                    dragon,
                    &[0],
                    &dragon.summary_handles(),
                    markdown,
                ));
            }
        }
        Outcome::ReachesCentre { time_s } => {
            let _ = writeln!(
                out,
                "No contact: the head reaches the spiral centre at t = {time_s:.6} s with no two non-neighbouring benches touching."
            );
        }
    }
    out
}

/// Run `dragon collide`.
pub fn run(args: &CollideArgs, ctx: Context) -> Result<(), Problem> {
    let result = compute(args, &ctx)?;
    let dragon = ctx.dragon()?;
    if ctx.json {
        return print_json(&to_json(&result)?);
    }
    let mut text = report(&dragon, &result, false);
    for f in &result.files {
        let _ = write!(text, "\nwrote {}\n", f.display());
    }
    emit(&text);
    Ok(())
}

/// Question 2's part of `dragon solve`.
pub fn part(ctx: &Context) -> Result<(Part, Outcome), Problem> {
    let result = compute(&CollideArgs::default(), ctx)?;
    let dragon = ctx.dragon()?;
    let part = Part {
        title: "Question 2: termination".into(),
        markdown: report(&dragon, &result, true),
        headline: match &result.answer.outcome {
            Outcome::Contact(t) => format!(
                "T = {:.6} s, benches {} and {}",
                t.contact.time_s,
                t.contact.benches.0 + 1,
                t.contact.benches.1 + 1
            ),
            Outcome::ReachesCentre { time_s } => {
                format!("no contact; the head reaches the centre at {time_s:.6} s")
            }
        },
        files: result.files,
    };
    Ok((part, result.answer.outcome))
}
