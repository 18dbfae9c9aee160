//! `dragon max-speed`: question 5, the largest head speed on the turnaround route for which
//! no handle moves faster than the limit.

use std::path::PathBuf;

use clap::Args;
use dragon_answers::{
    Form, MaxSpeedAnswer, MaxSpeedQuestion, Report, RouteMaxSpeedQuestion, TurnChoice, document,
};
use dragon_core::solve::max_speed::{MaxSpeed, ratio_profile};

use crate::common::{Context, Part, Problem, emit, print_json};

/// Step of the `--profile` CSV, in seconds at 1 m/s.
pub const PROFILE_STEP_S: f64 = 0.05;

/// Flags of `dragon max-speed`.
#[derive(Args, Clone, Debug, Default)]
pub struct MaxSpeedArgs {
    /// Handle-speed limit in m/s (turn.max_handle_speed_m_s).
    #[arg(long, allow_negative_numbers = true, value_name = "M/S")]
    pub limit: Option<f64>,
    /// Write the largest speed ratio against time (at 1 m/s) as CSV.
    #[arg(long, value_name = "FILE")]
    pub profile: Option<PathBuf>,
    /// Use the shortest passable turn instead of the configured one (it sits where the chain
    /// folds, so its v_max tends to 0; see --min-head-speed).
    #[arg(long)]
    pub shortest: bool,
    /// Find the shortest turn (tangent points moved in) whose v_max is at least this speed.
    #[arg(long, value_name = "M/S", allow_negative_numbers = true)]
    pub min_head_speed: Option<f64>,
}

/// Compute question 5 and write the `--profile` CSV; the answer and the files written.
pub fn compute(
    args: &MaxSpeedArgs,
    ctx: &Context,
) -> Result<(MaxSpeedAnswer, Vec<PathBuf>), Problem> {
    let turn = match (args.min_head_speed, args.shortest) {
        (Some(v), _) => TurnChoice::ShortestAllowing(v),
        (None, true) => TurnChoice::Shortest,
        (None, false) => TurnChoice::Configured,
    };
    if let Some(path) = &args.profile {
        crate::common::check_output_file("--profile", path)?;
    }
    let question = MaxSpeedQuestion {
        turn,
        ..MaxSpeedQuestion::default()
    };
    let answer = crate::common::ask(&question, &ctx.config)?;
    let mut files = Vec::new();
    if let Some(path) = &args.profile {
        let mut csv = String::from("time_s,max_ratio,handle\n");
        for p in ratio_profile(&answer.setup, PROFILE_STEP_S)? {
            csv.push_str(&format!("{:.6},{:.12},{}\n", p.time_s, p.ratio, p.handle));
        }
        ctx.write(path, csv.as_bytes())?;
        files.push(path.clone());
    }
    Ok((answer, files))
}

/// Run `dragon max-speed`: on the `[route]` in force (a `--route FILE` or a `[route]` table),
/// or on the turnaround.
pub fn run(args: &MaxSpeedArgs, ctx: Context) -> Result<(), Problem> {
    if ctx.config.route.is_some() {
        let question = RouteMaxSpeedQuestion {
            limit_m_s: args.limit,
        };
        let answer = crate::common::ask(&question, &ctx.config)?;
        if ctx.json {
            return print_json(&document(&answer)?);
        }
        emit(&answer.report(Form::Text));
        return Ok(());
    }
    let (r, files) = compute(args, &ctx)?;
    crate::common::tell(&ctx, &r, &files)
}

/// Question 5's part of `dragon solve`.
pub fn part(ctx: &Context) -> Result<(Part, MaxSpeed), Problem> {
    let (r, files) = compute(&MaxSpeedArgs::default(), ctx)?;
    Ok((Part::of(&r, files), r.answer))
}

impl crate::flags::FlagGroup for MaxSpeedArgs {
    fn apply(&self, to: &mut crate::flags::Settings) {
        // On a [route] the limit is the route's, checked where it is used.
        if to.config.route.is_none() {
            to.put(self.limit, "--limit", "turn.max_handle_speed_m_s", |c| {
                &mut c.turn.max_handle_speed_m_s
            });
        }
    }
}
