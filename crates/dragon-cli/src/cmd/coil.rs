//! `dragon coil`: question 1, every handle's position and speed along the coil-in spiral.

use std::path::PathBuf;

use clap::Args;
use dragon_answers::{CoilAnswer, CoilQuestion};

use crate::common::{Context, Part, Problem};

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

/// Solve question 1 and write its files; the answer and the files written.
pub fn compute(args: &CoilArgs, ctx: &Context) -> Result<(CoilAnswer, Vec<PathBuf>), Problem> {
    // The question refuses a table whose workbook would not fit in memory.
    let answer = crate::common::ask(&CoilQuestion, &ctx.config)?;
    let (table, dragon) = (&answer.table, answer.dragon());
    let bytes = answer.workbook()?;
    let mut files = vec![ctx.out_path("result1.xlsx")];
    ctx.write(&files[0], &bytes)?;
    if args.csv {
        for (name, text) in [
            (
                "result1_positions.csv",
                dragon_io::csv::positions_csv(table, dragon),
            ),
            (
                "result1_speeds.csv",
                dragon_io::csv::speeds_csv(table, dragon),
            ),
        ] {
            let path = ctx.out_path(name);
            ctx.write(&path, text.as_bytes())?;
            files.push(path);
        }
    }
    Ok((answer, files))
}

/// Run `dragon coil`.
pub fn run(args: &CoilArgs, ctx: Context) -> Result<(), Problem> {
    let (answer, files) = compute(args, &ctx)?;
    crate::common::tell(&ctx, &answer, &files)
}

/// Question 1's part of `dragon solve`.
pub fn part(ctx: &Context) -> Result<Part, Problem> {
    let (answer, files) = compute(&CoilArgs::default(), ctx)?;
    Ok(Part::of(&answer, files))
}

impl crate::flags::FlagGroup for CoilArgs {
    fn apply(&self, to: &mut crate::flags::Settings) {
        to.put(self.duration, "--duration", "coil.duration_s", |c| {
            &mut c.coil.duration_s
        });
        to.put(self.step, "--step", "coil.step_s", |c| &mut c.coil.step_s);
    }
}
