//! Question 3: the smallest coil pitch at which the head reaches the turnaround circle before
//! any two benches touch.

use std::fmt::Write as _;

use dragon_core::ContactOptions;
use dragon_core::InputError;
use dragon_core::solve::min_pitch::{
    MinPitch, PitchEval, PitchProblem, SearchOptions, evaluate_pitch, min_pitch_with,
};
use dragon_io::Config;
use rayon::prelude::*;
use serde::{Serialize, Serializer};

use crate::problem::{Problem, ProblemKind};
use crate::question::{Progress, Question};
use crate::report::{Form, Report};
use crate::tables::prose_markdown;

/// Question 3. `parallel` evaluates each batch of the scan side by side; a map, which runs
/// its points in parallel already, walks one pitch at a time.
#[derive(Clone, Copy, Debug)]
pub struct MinPitchQuestion {
    /// Evaluate the scan's pitches in parallel batches.
    pub parallel: bool,
}

impl Default for MinPitchQuestion {
    fn default() -> Self {
        Self { parallel: true }
    }
}

/// The question-3 problem of a configuration: its coil-in and the turnaround circle
/// `turn.radius_m`.
pub fn pitch_problem(config: &Config) -> Result<PitchProblem, Problem> {
    Ok(PitchProblem {
        coil: config.coil_in()?,
        radius_m: config.turn.radius_m,
    })
}

/// Evaluate `pitches` in parallel, telling `progress` of each; `with_min` also finds each
/// smallest separation to that tolerance.
pub fn evaluate_pitches(
    problem: &PitchProblem,
    pitches: &[f64],
    with_min: Option<f64>,
    progress: &dyn Progress,
) -> Vec<Result<PitchEval, InputError>> {
    let opts = ContactOptions::default();
    pitches
        .par_iter()
        .map(|&p| {
            let r = evaluate_pitch(problem, p, with_min, &opts);
            progress.step();
            r
        })
        .collect()
}

/// Question 3's answer: the minimum pitch for the configuration's turnaround circle.
#[derive(Clone, Debug)]
pub struct MinimumPitch {
    /// The problem solved.
    pub problem: PitchProblem,
    /// The search's result.
    pub result: MinPitch,
}

impl Question for MinPitchQuestion {
    type Answer = MinimumPitch;
    const NAME: &'static str = "min-pitch";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<MinimumPitch, Problem> {
        let problem = pitch_problem(config)?;
        let mut opts = SearchOptions::default_for(&problem);
        // The scan stops at the first feasible pitch; its whole grid bounds the work.
        let grid: Vec<f64> = (0..)
            .map(|i| opts.from_m + i as f64 * opts.step_m)
            .take_while(|&p| p <= opts.to_m)
            .collect();
        config.check_search_work(&grid, "dragon.width_m")?;
        let found = if self.parallel {
            opts.batch = 2 * rayon::current_num_threads().max(1);
            min_pitch_with(&problem, &opts, |ps| {
                evaluate_pitches(&problem, ps, None, &crate::question::Quiet)
            })
        } else {
            let contact = ContactOptions::default();
            min_pitch_with(&problem, &opts, |ps| {
                ps.iter()
                    .map(|&p| evaluate_pitch(&problem, p, None, &contact))
                    .collect()
            })
        };
        // The configuration was valid: a search that finds no pitch is no answer.
        let result = found.map_err(|e| Problem::from(e).with_kind(ProblemKind::NoAnswer))?;
        Ok(MinimumPitch { problem, result })
    }
}

#[derive(Serialize)]
struct MinPitchDocument {
    question: u8,
    radius_m: f64,
    pitch_m: f64,
    head_r_m: f64,
    benches: [usize; 2],
    names: [String; 2],
    time_s: f64,
    separation_m: f64,
    worst_overlap_m: f64,
    below_pitch_m: f64,
    overlap_below_m: f64,
    bracket_m: (f64, f64),
    evaluations: usize,
}

impl Serialize for MinimumPitch {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let r = &self.result;
        let (a, b) = r.limiting.benches;
        let d = self.problem.coil.dragon;
        MinPitchDocument {
            question: 3,
            radius_m: self.problem.radius_m,
            pitch_m: r.pitch_m,
            head_r_m: r.head_radius_m,
            benches: [a + 1, b + 1],
            names: [d.bench_name(a), d.bench_name(b)],
            time_s: r.limiting.time_s,
            separation_m: r.limiting.separation.distance_m,
            worst_overlap_m: r.worst_overlap_m,
            below_pitch_m: r.below_pitch_m,
            overlap_below_m: r.overlap_below_m,
            bracket_m: r.bracket_m,
            evaluations: r.evaluations,
        }
        .serialize(s)
    }
}
fn answer_text(problem: &PitchProblem, r: &MinPitch) -> String {
    let (a, b) = r.limiting.benches;
    let d = problem.coil.dragon;
    let f = r.limiting.separation.feature;
    let (corner_of, side_of) = if f.side_of_first { (b, a) } else { (a, b) };
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Minimum pitch for the turnaround circle r = {} m: {:.10} m",
        problem.radius_m, r.pitch_m
    );
    let _ = writeln!(
        out,
        "Limiting contact: bench {} ({}) and bench {} ({}), the {} corner of bench {} grazing the {} side of bench {},",
        a + 1,
        d.bench_name(a),
        b + 1,
        d.bench_name(b),
        f.corner.name(),
        corner_of + 1,
        f.side.name(),
        side_of + 1
    );
    let _ = writeln!(
        out,
        "  at t = {:.6} s with the head at r = {:.6} m ({:.1} cm outside the circle).",
        r.limiting.time_s,
        r.head_radius_m,
        (r.head_radius_m - problem.radius_m) * 100.0
    );
    let _ = writeln!(out, "Evidence that it is exact:");
    let _ = writeln!(
        out,
        "  closest approach on the way at {:.10} m: {:+.3e} m",
        r.pitch_m, r.limiting.separation.distance_m
    );
    let _ = writeln!(
        out,
        "  worst overlap on the way at {:.10} m: {:.3e} m (≤ 1e-9 m)",
        r.pitch_m, r.worst_overlap_m
    );
    let _ = writeln!(
        out,
        "  overlap at {:.10} m (1e-7 m below): {:.3e} m",
        r.below_pitch_m, r.overlap_below_m
    );
    let _ = writeln!(
        out,
        "  scan bracket [{:.6}, {:.6}] m, {} pitches decided by full walks",
        r.bracket_m.0, r.bracket_m.1, r.evaluations
    );
    out
}

impl Report for MinimumPitch {
    fn title(&self) -> String {
        "Question 3: minimum pitch".into()
    }

    fn headline(&self) -> String {
        let r = &self.result;
        format!(
            "p = {:.10} m (benches {} and {})",
            r.pitch_m,
            r.limiting.benches.0 + 1,
            r.limiting.benches.1 + 1
        )
    }

    fn report(&self, form: Form) -> String {
        let text = answer_text(&self.problem, &self.result);
        match form {
            Form::Text => text,
            Form::Markdown => prose_markdown(&text),
        }
    }
}
