//! `dragon turn`: question 4, the S-curve turnaround, its state table from `turn.from_s` to
//! `turn.to_s`, the ratio table that answers "can the arcs be changed to shorten the turn?",
//! and with `--shortest` the shortest passable turn.

use clap::Args;
use dragon_answers::{TurnAnswer, TurnQuestion};
use dragon_core::solve::turnaround::{ShortestTurn, Turnaround};

use crate::common::{Context, Part, Problem};

/// Flags of `dragon turn`.
#[derive(Args, Clone, Debug, Default)]
pub struct TurnArgs {
    /// Also find the shortest passable turn: tangent points moved in to a smaller circle.
    #[arg(long)]
    pub shortest: bool,
    /// First time of the table in seconds (turn.from_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub from: Option<f64>,
    /// Last time of the table in seconds (turn.to_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub to: Option<f64>,
    /// Step of the table in seconds (turn.step_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub step: Option<f64>,
}

/// The turnaround setting of the configuration.
pub fn setup(ctx: &Context) -> Result<Turnaround, Problem> {
    Ok(ctx.config.turnaround()?)
}

/// Compute question 4 and write result4.xlsx; the answer and the files written.
pub fn compute(
    args: &TurnArgs,
    ctx: &Context,
) -> Result<(TurnAnswer, Vec<std::path::PathBuf>), Problem> {
    // The workbook takes far more memory than the table itself.
    ctx.config.check_turn_table_memory()?;
    let question = TurnQuestion {
        shortest: args.shortest,
    };
    let answer = crate::common::ask(&question, &ctx.config)?;
    let bytes = answer.workbook()?;
    let path = ctx.out_path("result4.xlsx");
    ctx.write(&path, &bytes)?;
    if let Some(j) = &answer.jump {
        crate::common::emit_err(&format!(
            "dragon: warning: the chain cannot follow this turn continuously, so speeds in the table are unbounded near that moment: {j}"
        ));
    }
    Ok((answer, vec![path]))
}

/// Run `dragon turn`.
pub fn run(args: &TurnArgs, ctx: Context) -> Result<(), Problem> {
    let (r, files) = compute(args, &ctx)?;
    crate::common::tell(&ctx, &r, &files)
}

/// Question 4's part of `dragon solve` (with the shortest turn).
pub fn part(ctx: &Context) -> Result<(Part, Option<ShortestTurn>), Problem> {
    let args = TurnArgs {
        shortest: true,
        ..TurnArgs::default()
    };
    let (r, files) = compute(&args, ctx)?;
    Ok((Part::of(&r, files), r.shortest))
}

impl crate::flags::FlagGroup for TurnArgs {
    fn apply(&self, to: &mut crate::flags::Settings) {
        to.put(self.from, "--from", "turn.from_s", |c| &mut c.turn.from_s);
        to.put(self.to, "--to", "turn.to_s", |c| &mut c.turn.to_s);
        to.put(self.step, "--step", "turn.step_s", |c| &mut c.turn.step_s);
    }
}
