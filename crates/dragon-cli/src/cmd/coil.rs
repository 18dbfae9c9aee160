//! `dragon coil`: question 1, every handle's position and speed along the coil-in spiral.

use clap::Args;
use dragon_core::{StateTable, coil_table};
use serde_json::json;

use crate::common::{Context, Part, Problem, emit, print_json, spread_columns, summary_table};

/// Flags of `dragon coil`.
#[derive(Args, Clone, Debug, Default)]
pub struct CoilArgs {
    /// Also write the tables as CSV (result1_positions.csv, result1_speeds.csv).
    #[arg(long)]
    pub csv: bool,
    /// Last time of the table in seconds (coil.duration_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub duration: Option<f64>,
    /// Step of the table in seconds (coil.step_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub step: Option<f64>,
}

/// The computed question-1 table and the files it went to.
pub struct CoilResult {
    /// The table.
    pub table: StateTable,
    /// Columns of the summary.
    pub columns: Vec<usize>,
    /// Files written.
    pub files: Vec<std::path::PathBuf>,
}

/// Compute question 1 and write its files.
pub fn compute(args: &CoilArgs, ctx: &Context) -> Result<CoilResult, Problem> {
    let setup = ctx.config.coil_in()?;
    ctx.config.check_table_memory("coil.step_s")?;
    let table = coil_table(&setup, ctx.config.coil.duration_s, ctx.config.coil.step_s)?;
    let dragon = setup.dragon;
    let bytes = dragon_io::xlsx::state_table_workbook(&table, &dragon)
        .map_err(|e| Problem::failure(e.to_string()))?;
    let mut files = vec![ctx.out_path("result1.xlsx")];
    ctx.write(&files[0], &bytes)?;
    if args.csv {
        for (name, text) in [
            (
                "result1_positions.csv",
                dragon_io::csv::positions_csv(&table, &dragon),
            ),
            (
                "result1_speeds.csv",
                dragon_io::csv::speeds_csv(&table, &dragon),
            ),
        ] {
            let path = ctx.out_path(name);
            ctx.write(&path, text.as_bytes())?;
            files.push(path);
        }
    }
    let columns = spread_columns(table.times_s.len(), 6);
    Ok(CoilResult {
        table,
        columns,
        files,
    })
}

/// Run `dragon coil`.
pub fn run(args: &CoilArgs, ctx: Context) -> Result<(), Problem> {
    let result = compute(args, &ctx)?;
    let dragon = ctx.dragon()?;
    let handles = dragon.summary_handles();
    if ctx.json {
        let rows = dragon_answers::turn::summary(&result.table, &dragon, &result.columns);
        return print_json(&json!({
            "question": 1,
            "times": result.table.times_s.len(),
            "handles": dragon.handles(),
            "summary": rows,
            "files": result.files,
        }));
    }
    let mut text = format!(
        "Question 1: {} handles at {} times, pitch {} m, head speed {} m/s\n\n",
        dragon.handles(),
        result.table.times_s.len(),
        ctx.config.coil.pitch_m,
        ctx.config.coil.head_speed_m_s
    );
    text.push_str(&summary_table(
        &result.table,
        &dragon,
        &result.columns,
        &handles,
        false,
    ));
    for f in &result.files {
        text.push_str(&format!("\nwrote {}\n", f.display()));
    }
    emit(&text);
    Ok(())
}

/// Question 1's part of `dragon solve`.
pub fn part(ctx: &Context) -> Result<Part, Problem> {
    let result = compute(&CoilArgs::default(), ctx)?;
    let dragon = ctx.dragon()?;
    let markdown = summary_table(
        &result.table,
        &dragon,
        &result.columns,
        &dragon.summary_handles(),
        true,
    );
    Ok(Part {
        title: "Question 1: coiling in".into(),
        markdown,
        headline: format!(
            "{} handles at {} times",
            dragon.handles(),
            result.table.times_s.len()
        ),
        files: result.files,
    })
}

impl crate::flags::FlagGroup for CoilArgs {
    fn apply(&self, to: &mut crate::flags::Settings) {
        to.put(self.duration, "--duration", "coil.duration_s", |c| {
            &mut c.coil.duration_s
        });
        to.put(self.step, "--step", "coil.step_s", |c| &mut c.coil.step_s);
    }
}
