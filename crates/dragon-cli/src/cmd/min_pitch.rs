//! `dragon min-pitch`: question 3, the smallest pitch for which the head coils in to the
//! turnaround circle with no contact, with the evidence that it is exact; and `--scan`, the
//! feasibility of a whole range of pitches, evaluated in parallel.

use std::fmt::Write as _;

use clap::Args;
use dragon_answers::min_pitch::{evaluate_pitches, pitch_problem};
use dragon_answers::{Form, MinPitchQuestion, MinimumPitch, Report, document};
use dragon_core::solve::min_pitch::{MinPitch, PitchProblem, feasible_intervals, pitch_grid};
use serde_json::json;

use crate::common::{Context, Part, Problem, Progress, emit, print_json};

/// Most pitches one scan evaluates: about ten minutes on two cores.
pub const MAX_SCAN_PITCHES: f64 = 1e5;

/// Certification tolerance of the smallest separation in scans, in metres.
const SCAN_MIN_TOL_M: f64 = 1e-6;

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

/// Parse FROM:TO:STEP.
fn parse_scan(text: &str) -> Result<(f64, f64, f64), Problem> {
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
    let [from, to, step] = v;
    if step.is_nan() || step <= 0.0 || to < from || from <= 0.0 {
        return Err(bad("needs 0 < FROM ≤ TO and STEP > 0"));
    }
    if (to - from) / step > MAX_SCAN_PITCHES {
        return Err(bad(&format!(
            "{} pitches; at most {} are scanned (about 6 ms each)",
            dragon_io::limits::short(((to - from) / step).floor() + 1.0),
            MAX_SCAN_PITCHES
        )));
    }
    Ok((from, to, step))
}

/// The minimum pitch, its batches evaluated in parallel.
pub fn solve(ctx: &Context) -> Result<MinimumPitch, Problem> {
    crate::common::ask(&MinPitchQuestion::default(), &ctx.config)
}

fn run_scan(spec: &str, args: &MinPitchArgs, ctx: &Context) -> Result<(), Problem> {
    let problem = problem(ctx)?;
    let (from, to, step) = parse_scan(spec)?;
    let grid = pitch_grid(from, to, step);
    ctx.config.check_search_work(&grid, "--scan")?;
    let bar = Progress::new("min-pitch", grid.len() as u64, "pitches");
    let with_min = args.separations.then_some(SCAN_MIN_TOL_M);
    let evals = evaluate_pitches(&problem, &grid, with_min, &bar);
    bar.finish();
    let evals = evals.into_iter().collect::<Result<Vec<_>, _>>()?;
    let intervals = feasible_intervals(&evals);
    let mut csv = String::from(
        "pitch_m,feasible,contact_time_s,bench_a,bench_b,min_separation_m,min_time_s\n",
    );
    for e in &evals {
        let (ct, a, b) = e
            .contact
            .map_or((String::new(), String::new(), String::new()), |c| {
                (
                    format!("{:.9}", c.time_s),
                    (c.benches.0 + 1).to_string(),
                    (c.benches.1 + 1).to_string(),
                )
            });
        let (ms, mt) = e
            .min_separation
            .map_or((String::new(), String::new()), |m| {
                (
                    format!("{:.12}", m.separation.distance_m),
                    format!("{:.9}", m.time_s),
                )
            });
        let _ = writeln!(
            csv,
            "{:.9},{},{ct},{a},{b},{ms},{mt}",
            e.pitch_m,
            e.feasible()
        );
    }
    csv.push_str("\n# feasible intervals (first,last feasible pitch of each run)\n");
    for (a, b) in &intervals {
        let _ = writeln!(csv, "# {a:.9},{b:.9}");
    }
    let path = ctx.out_path("min_pitch_scan.csv");
    ctx.write(&path, csv.as_bytes())?;
    if ctx.json {
        let points: Vec<_> = evals
            .iter()
            .map(|e| {
                json!({
                    "pitch_m": e.pitch_m,
                    "feasible": e.feasible(),
                    "contact_time_s": e.contact.map(|c| c.time_s),
                    "benches": e.contact.map(|c| [c.benches.0 + 1, c.benches.1 + 1]),
                    "min_separation_m": e.min_separation.map(|m| m.separation.distance_m),
                })
            })
            .collect();
        let iv: Vec<_> = intervals.iter().map(|(a, b)| json!([a, b])).collect();
        return print_json(&json!({
            "question": 3,
            "radius_m": problem.radius_m,
            "intervals_m": iv,
            "points": points,
            "files": [path],
        }));
    }
    let mut text = format!(
        "Scanned {} pitches from {from} to {to} m (step {step} m), circle r = {} m.\n",
        evals.len(),
        problem.radius_m
    );
    if intervals.is_empty() {
        text.push_str("No scanned pitch is feasible.\n");
    } else {
        text.push_str("Feasible intervals (first and last feasible grid pitch):\n");
        for (a, b) in &intervals {
            let _ = writeln!(text, "  {a:.6} … {b:.6} m");
        }
    }
    let _ = write!(text, "\nwrote {}\n", path.display());
    emit(&text);
    Ok(())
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
        assert_eq!(parse_scan("0.4:0.5:0.01").unwrap(), (0.4, 0.5, 0.01));
        assert!(parse_scan("0.4:0.5").is_err());
        assert!(parse_scan("0.5:0.4:0.01").is_err());
        assert!(parse_scan("0.4:0.5:0").is_err());
        assert!(parse_scan("a:0.5:0.1").is_err());
    }
}
