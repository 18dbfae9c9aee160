//! `dragon min-pitch`: question 3, the smallest pitch for which the head coils in to the
//! turnaround circle with no contact, with the evidence that it is exact; and `--scan`, the
//! feasibility of a whole range of pitches, evaluated in parallel.

use clap::Args;
use dragon_answers::min_pitch::pitch_problem;
use dragon_answers::{
    Form, MinPitchQuestion, MinimumPitch, PitchScanQuestion, Report, ScanRange, document,
};
use dragon_core::solve::min_pitch::{MinPitch, PitchProblem};

use crate::common::{Context, Part, Problem, emit, print_json};

/// Flags of `dragon min-pitch`.
#[derive(Args, Clone, Debug, Default)]
pub struct MinPitchArgs {
    /// Evaluate a range of pitches in parallel into `<out>/min_pitch_scan.csv`.
    #[arg(
        long,
        value_name = "FROM:TO:STEP",
        help = "Evaluate every pitch FROM, FROM+STEP, … TO (metres) in parallel, print the feasible \
                intervals and write them with every point to <out>/min_pitch_scan.csv"
    )]
    pub scan: Option<String>,
    /// With --scan, also find each pitch's smallest separation on the way in (slower).
    #[arg(long)]
    pub separations: bool,
}

/// The problem from the configuration: dragon, start turn, head speed, turnaround radius.
fn problem(ctx: &Context) -> Result<PitchProblem, Problem> {
    pitch_problem(&ctx.config)
}

/// Parse FROM:TO:STEP into the range the answers layer scans, checked as it checks one.
fn parse_scan(text: &str) -> Result<ScanRange, Problem> {
    let bad = |why: &str| Problem::bad_input("--scan", format!("{why}, got {text:?}"));
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("expected FROM:TO:STEP"));
    }
    let mut v = [0.0_f64; 3];
    for (slot, p) in v.iter_mut().zip(&parts) {
        *slot = p.trim().parse().map_err(|_| bad("not a number"))?;
        if !slot.is_finite() {
            return Err(bad("not finite"));
        }
    }
    let [from_m, to_m, step_m] = v;
    let range = ScanRange {
        from_m,
        to_m,
        step_m,
    };
    match range.fault() {
        Some(why) => Err(bad(&why)),
        None => Ok(range),
    }
}

/// The minimum pitch, its batches evaluated in parallel.
pub fn solve(ctx: &Context) -> Result<MinimumPitch, Problem> {
    crate::common::ask(&MinPitchQuestion::default(), &ctx.config)
}

fn run_scan(spec: &str, args: &MinPitchArgs, ctx: &Context) -> Result<(), Problem> {
    // The configuration's faults first, then the flag's, as always.
    problem(ctx)?;
    let question = PitchScanQuestion {
        range: parse_scan(spec)?,
        separations: args.separations,
        key: "--scan".into(),
    };
    let answer = crate::common::ask(&question, &ctx.config)?;
    let path = ctx.out_path("min_pitch_scan.csv");
    ctx.write(&path, answer.csv().as_bytes())?;
    crate::common::tell(ctx, &answer, &[path])
}

/// Run `dragon min-pitch`.
pub fn run(args: &MinPitchArgs, ctx: Context) -> Result<(), Problem> {
    if let Some(spec) = &args.scan {
        return run_scan(spec, args, &ctx);
    }
    let answer = solve(&ctx)?;
    if ctx.json {
        return print_json(&document(&answer)?);
    }
    emit(&answer.report(Form::Text));
    Ok(())
}

/// Question 3's part of `dragon solve`.
pub fn part(ctx: &Context) -> Result<(Part, MinPitch), Problem> {
    let answer = solve(ctx)?;
    Ok((Part::of(&answer, Vec::new()), answer.result))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scan_spec_is_parsed_and_checked() {
        assert_eq!(
            parse_scan("0.4:0.5:0.01").unwrap(),
            ScanRange {
                from_m: 0.4,
                to_m: 0.5,
                step_m: 0.01
            }
        );
        assert!(parse_scan("0.4:0.5").is_err());
        assert!(parse_scan("0.5:0.4:0.01").is_err());
        assert!(parse_scan("0.4:0.5:0").is_err());
        assert!(parse_scan("a:0.5:0.1").is_err());
    }
}
