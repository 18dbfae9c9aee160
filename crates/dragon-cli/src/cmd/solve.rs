//! `dragon solve`: every question with the configuration's values, their files, and one
//! `summary.md` with the paper tables and how long each part took.

use std::time::Instant;

use clap::Args;
use serde_json::json;

use crate::common::{CliError, Context, Part, emit, print_json};

/// Flags of `dragon solve`.
#[derive(Args, Clone, Debug, Default)]
pub struct SolveArgs {
    /// Print the whole summary.md, not only the answers.
    #[arg(long)]
    pub verbose: bool,
}

type PartFn = fn(&Context) -> Result<Part, CliError>;

/// The parts in order: one per implemented question.
fn parts() -> Vec<(&'static str, PartFn)> {
    vec![
        ("coil", super::coil::part),
        ("collide", super::collide::part),
        ("min-pitch", super::min_pitch::part),
        ("turn", super::turn::part),
        ("max-speed", super::max_speed::part),
        ("plot", super::plot::part),
    ]
}

/// Run `dragon solve`.
pub fn run(args: &SolveArgs, ctx: Context) -> Result<(), CliError> {
    let started = Instant::now();
    let mut done = Vec::new();
    for (name, part) in parts() {
        crate::common::emit_err(&format!("solving {name} …"));
        let t = Instant::now();
        // The configuration was checked before any part ran, so a part refusing its input
        // means its question has no answer for this dragon (a 2-bench dragon never touches
        // itself, so it has no minimum pitch): say so and go on with the others.
        let p = match part(&ctx) {
            Ok(p) => p,
            Err(CliError::Input(why)) => Part {
                title: format!("{name}: no answer"),
                markdown: format!("No answer: {why}\n"),
                headline: format!("no answer ({why})"),
                files: Vec::new(),
            },
            Err(e) => return Err(e),
        };
        done.push((name, p, t.elapsed()));
    }
    let total = started.elapsed();
    let mut md = String::from("# bench-dragon: results\n\n");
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
