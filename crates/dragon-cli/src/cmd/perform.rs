//! `dragon perform`: the whole performance on any route (`--route FILE`, or the contest route
//! of question 4): the segment table, every contact window, where the chain cannot follow,
//! the largest handle speed ratio and the head speed it allows, and the footprint.

use clap::Args;
use dragon_answers::state_tables::{route_state_table, route_table_times};
use dragon_answers::{PerformAnswer, PerformQuestion};

use crate::common::{Context, Problem};

/// Flags of `dragon perform`.
#[derive(Args, Clone, Debug, Default)]
pub struct PerformArgs {
    /// Write perform.xlsx: every handle every route.step_s over the span (result1 layout).
    #[arg(long)]
    pub table: bool,
    /// Also write the table as CSV (perform_positions.csv, perform_speeds.csv).
    #[arg(long)]
    pub csv: bool,
}

/// The performance on the route in force, its stages counted off on stderr.
pub fn analyse(ctx: &Context) -> Result<PerformAnswer, Problem> {
    crate::common::ask(&PerformQuestion, &ctx.config)
}

/// Run `dragon perform`.
pub fn run(args: &PerformArgs, ctx: Context) -> Result<(), Problem> {
    // Refuse a table that cannot be written before any long work.
    let table_times = if args.table || args.csv {
        Some(route_table_times(&ctx.config)?)
    } else {
        None
    };
    let answer = analyse(&ctx)?;
    let mut files = Vec::new();
    if let Some((p, times)) = table_times {
        let table = route_state_table(&p, &times)?;
        if args.table {
            let bytes = dragon_io::xlsx::state_table_workbook(&table, &p.dragon)
                .map_err(|e| Problem::failure(e.to_string()))?;
            let path = ctx.out_path("perform.xlsx");
            ctx.write(&path, &bytes)?;
            files.push(path);
        }
        if args.csv {
            for (name, text) in [
                (
                    "perform_positions.csv",
                    dragon_io::csv::positions_csv(&table, &p.dragon),
                ),
                (
                    "perform_speeds.csv",
                    dragon_io::csv::speeds_csv(&table, &p.dragon),
                ),
            ] {
                let path = ctx.out_path(name);
                ctx.write(&path, text.as_bytes())?;
                files.push(path);
            }
        }
    }
    if let Some(line) = answer.venue.as_ref().and_then(|v| v.warning()) {
        crate::common::emit_err(&format!("dragon: warning: {line}"));
    }
    crate::common::tell(&ctx, &answer, &files)
}
