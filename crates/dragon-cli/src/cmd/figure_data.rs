//! The data the answers' figures draw, computed from each question's answer: the separation
//! trace up to the termination, the pitch scan around the exact minimum pitch, and the speed
//! ratio along the turn. `dragon solve` computes each as soon as its answer is found;
//! `dragon plot` computes the answers first.

use dragon_core::collide::PairFilter;
use dragon_core::solve::max_speed::{MaxSpeed, ProfilePoint, ratio_profile};
use dragon_core::solve::min_pitch::{PitchProblem, SearchOptions, pitch_grid};
use dragon_core::solve::terminate::{Outcome, Termination};
use dragon_core::{Motion, TurnGeometry, time_grid};
use dragon_core::{min_sampled_separation, separation_trace};
use dragon_plot::{PitchScan, SeparationTrace};
use rayon::prelude::*;

use crate::common::{Context, Problem};

/// Sampling steps of the figures' curves, in seconds: fine enough that the speed jumps of the
/// turn (a bench crossing a join, every 1.65 s) are resolved rather than aliased.
pub const SPEED_STEP_S: f64 = 0.05;
/// Number of samples of the separation trace up to T.
const TRACE_SAMPLES: usize = 4000;

/// The question-4 motion on its clock: the head enters the turn at t = 0.
pub fn turn_motion(ctx: &Context) -> Result<(Motion, TurnGeometry), Problem> {
    let setup = crate::cmd::turn::setup(ctx)?;
    Ok((setup.motion()?, setup.geometry()?))
}

/// The separation trace up to `t_end_s`, with the windows where the sampled separation is
/// not positive.
fn trace(motion: &Motion, t_end_s: f64) -> Result<SeparationTrace, Problem> {
    let mut times = time_grid(0.0, t_end_s, t_end_s / TRACE_SAMPLES as f64);
    if times.last().is_none_or(|&t| t < t_end_s) {
        times.push(t_end_s);
    }
    // In chunks side by side; each chunk carries its own formation and broad phase.
    let chunks: Vec<Vec<_>> = times
        .par_chunks(TRACE_SAMPLES / 8)
        .map(|chunk| separation_trace(motion, chunk, PairFilter::All))
        .collect::<Result<_, _>>()
        .map_err(|e| Problem::bad_input("coil.start_turn", format!("{e}")))?;
    let points: Vec<_> = chunks.into_iter().flatten().collect();
    Ok(SeparationTrace::from_points(&points, t_end_s))
}

/// The question-3 scan reaches this far on each side of the minimum pitch.
const SCAN_HALF_WIDTH_M: f64 = 0.1;
/// Spacing of the scanned pitches.
const CURVE_STEP_M: f64 = 0.004;
/// Samples of the separation along one pitch's way in to the circle, each a full
/// closest-pair query.
const SCAN_SAMPLES: usize = 200;

/// The question-3 scan around the exact minimum pitch `min_pitch_m`, for the figure: at each
/// pitch the smallest separation on the way in, sampled in time (an upper bound of the true
/// minimum; an exact verdict costs up to a second a pitch), shaded where no sample overlaps.
/// The minimum pitch itself is the core solver's exact answer, and the shaded run above it
/// starts there.
pub fn pitch_scan(ctx: &Context, min_pitch_m: f64) -> Result<PitchScan, Problem> {
    let problem = PitchProblem {
        coil: ctx.config.coil_in()?,
        radius_m: ctx.config.turn.radius_m,
    };
    let opts = SearchOptions::default_for(&problem);
    let from = (min_pitch_m - SCAN_HALF_WIDTH_M).max(opts.from_m);
    let to = min_pitch_m + SCAN_HALF_WIDTH_M;
    let pitches = pitch_grid(from, to, CURVE_STEP_M);
    let curve: Vec<f64> = pitches
        .par_iter()
        .map(|&p| {
            let t_end = problem.arrival_time_s(p);
            let times = time_grid(0.0, t_end, t_end / SCAN_SAMPLES as f64);
            min_sampled_separation(&problem.at(p).motion(), &times, PairFilter::All)
                .map_err(|e| Problem::bad_input("coil.pitch_m", format!("{e}")))
        })
        .collect::<Result<_, _>>()?;
    let mut feasible: Vec<(f64, f64)> = Vec::new();
    let mut run: Option<(f64, f64)> = None;
    for (&p, &sep) in pitches.iter().zip(&curve) {
        // Below the exact minimum nothing is feasible, whatever the samples say.
        let free = sep > 0.0 && p >= min_pitch_m;
        run = match (free, run) {
            (true, None) => Some((p, p)),
            (true, Some((a, _))) => Some((a, p)),
            (false, Some(r)) => {
                feasible.push(r);
                None
            }
            (false, None) => None,
        };
    }
    feasible.extend(run);
    if let Some(first) = feasible.first_mut()
        && first.0 - min_pitch_m < CURVE_STEP_M
    {
        first.0 = min_pitch_m;
    }
    Ok(PitchScan {
        pitches_m: pitches,
        limiting_sep_m: curve,
        feasible_m: feasible,
        min_pitch_m,
        // The grid runs from the start to the arrival, both included.
        samples_per_pitch: SCAN_SAMPLES + 1,
        circle_radius_m: problem.radius_m,
    })
}

/// Question 2 as the figures draw it: the termination with the separation trace up to it,
/// or `None` when the head reaches the centre first.
pub type ContactData = Option<(Box<Termination>, SeparationTrace)>;

/// The figures' data for question 2's `outcome`.
pub fn contact_data(ctx: &Context, outcome: Outcome) -> Result<ContactData, Problem> {
    match outcome {
        Outcome::Contact(t) => {
            let trace = trace(&ctx.config.coil_in()?.motion(), t.contact.time_s)?;
            Ok(Some((t, trace)))
        }
        Outcome::ReachesCentre { time_s } => {
            crate::common::emit_err(&format!(
                "dragon: no contact before the head reaches the centre at {time_s:.3} s: \
                 no contact figures"
            ));
            Ok(None)
        }
    }
}

/// Question 5 as the figures draw it: the answer and the speed ratio along the turn, on the
/// 1 m/s clock where time equals the head's route position.
pub type RatioData = (MaxSpeed, Vec<ProfilePoint>);

/// The figures' data for question 5's answer `fastest`.
pub fn ratio_data(ctx: &Context, fastest: MaxSpeed) -> Result<RatioData, Problem> {
    let setup = crate::cmd::turn::setup(ctx)?;
    Ok((fastest, ratio_profile(&setup, SPEED_STEP_S)?))
}
