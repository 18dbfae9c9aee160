//! `dragon collide`: question 2, the termination time T (the first contact of two
//! non-neighbouring benches on the coil-in) and every handle's state at T.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use dragon_answers::{Collide, Collision};
use dragon_core::collide::PairFilter;
use dragon_core::separation_trace;
use dragon_core::solve::terminate::Outcome;
use dragon_core::time_grid;

use crate::common::{Context, Part, Problem};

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

/// Compute question 2 and write its files.
pub fn compute(args: &CollideArgs, ctx: &Context) -> Result<(Collision, Vec<PathBuf>), Problem> {
    let setup = ctx.config.coil_in()?;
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
    let answer = crate::common::ask(&Collide, &ctx.config)?;
    let outcome = &answer.outcome;
    let mut files = Vec::new();
    if let Some(bytes) = answer.workbook() {
        let bytes = bytes?;
        let path = ctx.out_path("result2.xlsx");
        ctx.write(&path, &bytes)?;
        files.push(path);
    }
    let end_s = match outcome {
        Outcome::Contact(t) => t.contact.time_s,
        Outcome::ReachesCentre { time_s, .. } => *time_s,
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
    Ok((answer, files))
}

/// Run `dragon collide`.
pub fn run(args: &CollideArgs, ctx: Context) -> Result<(), Problem> {
    let (answer, files) = compute(args, &ctx)?;
    crate::common::tell(&ctx, &answer, &files)
}

/// Question 2's part of `dragon solve`.
pub fn part(ctx: &Context) -> Result<(Part, Outcome), Problem> {
    let (answer, files) = compute(&CollideArgs::default(), ctx)?;
    Ok((Part::of(&answer, files), answer.outcome))
}
