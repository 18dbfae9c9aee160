//! Question 3: the smallest coil pitch at which the head reaches the turnaround circle before
//! any two benches touch.

use std::fmt::Write as _;

use dragon_core::ContactOptions;
use dragon_core::InputError;
use dragon_core::solve::min_pitch::{
    MinPitch, PitchEval, PitchProblem, SearchOptions, evaluate_pitch, feasible_intervals,
    min_pitch_with, pitch_grid,
};
use dragon_io::Config;
use rayon::prelude::*;
use serde::{Deserialize, Serialize, Serializer};

use crate::problem::{Problem, ProblemKind};
use crate::question::{Progress, Question, Quiet};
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
                evaluate_pitches(&problem, ps, None, &Quiet)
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

/// Most pitches one scan evaluates: about ten minutes on two cores.
pub const MAX_SCAN_PITCHES: f64 = 1e5;

/// Certification tolerance of the smallest separation in scans, in metres.
pub const SCAN_MIN_TOL_M: f64 = 1e-6;

/// The pitches of a scan: every pitch `from_m`, `from_m + step_m`, … up to `to_m`, in
/// metres. The API's `scan` object; `dragon min-pitch --scan FROM:TO:STEP` on the command
/// line.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScanRange {
    /// The first pitch.
    pub from_m: f64,
    /// The last pitch asked for (the last one scanned is at most this).
    pub to_m: f64,
    /// The step between pitches.
    pub step_m: f64,
}

impl ScanRange {
    /// The range of a JSON object `{ "from_m", "to_m", "step_m" }`; `key` names it in
    /// messages (`scan`).
    pub fn from_json(value: &serde_json::Value, key: &str) -> Result<Self, Problem> {
        serde_json::from_value(value.clone()).map_err(|e| {
            Problem::bad_input(
                key,
                format!("must be {{ \"from_m\", \"to_m\", \"step_m\" }} in metres: {e}"),
            )
        })
    }

    /// Why the range cannot be scanned, or `None`: it needs 0 < from ≤ to, a positive
    /// step, and at most [`MAX_SCAN_PITCHES`] pitches.
    pub fn fault(&self) -> Option<String> {
        let Self {
            from_m,
            to_m,
            step_m,
        } = *self;
        if ![from_m, to_m, step_m].iter().all(|v| v.is_finite()) {
            return Some("not finite".into());
        }
        if step_m.is_nan() || step_m <= 0.0 || to_m < from_m || from_m <= 0.0 {
            return Some("needs 0 < FROM ≤ TO and STEP > 0".into());
        }
        if (to_m - from_m) / step_m > MAX_SCAN_PITCHES {
            return Some(format!(
                "{} pitches; at most {} are scanned (about 6 ms each)",
                dragon_io::limits::short(((to_m - from_m) / step_m).floor() + 1.0),
                MAX_SCAN_PITCHES
            ));
        }
        None
    }

    /// The pitches scanned.
    pub fn pitches(&self) -> Vec<f64> {
        pitch_grid(self.from_m, self.to_m, self.step_m)
    }
}

/// Question 3 over a range of pitches: whether each one lets the head reach the turnaround
/// circle with no contact, evaluated in parallel, and the runs of feasible pitches.
#[derive(Clone, Debug)]
pub struct PitchScanQuestion {
    /// The pitches.
    pub range: ScanRange,
    /// Also find each pitch's smallest separation on the way in, to [`SCAN_MIN_TOL_M`].
    pub separations: bool,
    /// What names the range in messages: `--scan` on the command line, `scan` in the API.
    pub key: String,
}

/// The scan's answer: every pitch evaluated and the feasible runs.
#[derive(Clone, Debug)]
pub struct PitchScanAnswer {
    /// The problem scanned.
    pub problem: PitchProblem,
    /// The pitches.
    pub range: ScanRange,
    /// Each pitch's evaluation, in order.
    pub evals: Vec<PitchEval>,
    /// The maximal runs of feasible pitches, `(first, last)`.
    pub intervals: Vec<(f64, f64)>,
}

impl Question for PitchScanQuestion {
    type Answer = PitchScanAnswer;
    const NAME: &'static str = "min-pitch";

    fn steps(&self) -> Option<(u64, &'static str)> {
        Some((self.range.pitches().len() as u64, "pitches"))
    }

    fn solve(&self, config: &Config, progress: &dyn Progress) -> Result<PitchScanAnswer, Problem> {
        let problem = pitch_problem(config)?;
        if let Some(why) = self.range.fault() {
            let r = self.range;
            return Err(Problem::bad_input(
                self.key.clone(),
                format!(
                    "{why}, got from {} m to {} m every {} m",
                    r.from_m, r.to_m, r.step_m
                ),
            ));
        }
        let grid = self.range.pitches();
        config.check_search_work(&grid, &self.key)?;
        let with_min = self.separations.then_some(SCAN_MIN_TOL_M);
        let evals = evaluate_pitches(&problem, &grid, with_min, progress)
            .into_iter()
            .collect::<Result<Vec<_>, _>>()?;
        let intervals = feasible_intervals(&evals);
        Ok(PitchScanAnswer {
            problem,
            range: self.range,
            evals,
            intervals,
        })
    }
}

impl PitchScanAnswer {
    /// `min_pitch_scan.csv`: one row per pitch, then the feasible intervals as comments.
    pub fn csv(&self) -> String {
        let mut csv = String::from(
            "pitch_m,feasible,contact_time_s,bench_a,bench_b,min_separation_m,min_time_s\n",
        );
        for e in &self.evals {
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
        for (a, b) in &self.intervals {
            let _ = writeln!(csv, "# {a:.9},{b:.9}");
        }
        csv
    }

    /// The scan for people: how many pitches, over what, and the feasible intervals.
    fn text(&self) -> String {
        let r = self.range;
        let mut text = format!(
            "Scanned {} pitches from {} to {} m (step {} m), circle r = {} m.\n",
            self.evals.len(),
            r.from_m,
            r.to_m,
            r.step_m,
            self.problem.radius_m
        );
        if self.intervals.is_empty() {
            text.push_str("No scanned pitch is feasible.\n");
        } else {
            text.push_str("Feasible intervals (first and last feasible grid pitch):\n");
            for (a, b) in &self.intervals {
                let _ = writeln!(text, "  {a:.6} … {b:.6} m");
            }
        }
        text
    }
}

impl Report for PitchScanAnswer {
    fn title(&self) -> String {
        "Question 3: pitch scan".into()
    }

    fn headline(&self) -> String {
        format!(
            "{} pitches scanned, {} feasible interval(s)",
            self.evals.len(),
            self.intervals.len()
        )
    }

    fn report(&self, form: Form) -> String {
        match form {
            Form::Text => self.text(),
            Form::Markdown => prose_markdown(&self.text()),
        }
    }
}

#[derive(Serialize)]
struct ScanPointDocument {
    pitch_m: f64,
    feasible: bool,
    contact_time_s: Option<f64>,
    benches: Option<[usize; 2]>,
    min_separation_m: Option<f64>,
}

#[derive(Serialize)]
struct PitchScanDocument {
    question: u8,
    radius_m: f64,
    intervals_m: Vec<(f64, f64)>,
    points: Vec<ScanPointDocument>,
}

/// `{ "question": 3, "radius_m", "intervals_m": [[first, last]], "points": [{ "pitch_m",
/// "feasible", "contact_time_s", "benches", "min_separation_m" }] }`.
impl Serialize for PitchScanAnswer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        PitchScanDocument {
            question: 3,
            radius_m: self.problem.radius_m,
            intervals_m: self.intervals.clone(),
            points: self
                .evals
                .iter()
                .map(|e| ScanPointDocument {
                    pitch_m: e.pitch_m,
                    feasible: e.feasible(),
                    contact_time_s: e.contact.map(|c| c.time_s),
                    benches: e.contact.map(|c| [c.benches.0 + 1, c.benches.1 + 1]),
                    min_separation_m: e.min_separation.map(|m| m.separation.distance_m),
                })
                .collect(),
        }
        .serialize(s)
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
    // A graze is a minimum of the distance, flat to second order: its time is fixed only to
    // about 1e-7 s by the distance's own resolution, so five decimals.
    let _ = writeln!(
        out,
        "  at t = {:.5} s with the head at r = {:.6} m ({:.1} cm outside the circle).",
        r.limiting.time_s,
        r.head_radius_m,
        (r.head_radius_m - problem.radius_m) * 100.0
    );
    let _ = writeln!(out, "Evidence that it is exact:");
    // The closest approach at the threshold is certified to 1e-10 m (and the pitch pinned to
    // 1e-13 m), so one below that is zero to the answer's resolution; its digits would differ
    // from build to build.
    let closest_m = r.limiting.separation.distance_m;
    let closest = if closest_m.abs() < 1e-10 {
        "0 to within 1e-10 m".to_string()
    } else {
        format!("{closest_m:+.3e} m")
    };
    let _ = writeln!(
        out,
        "  closest approach on the way at {:.10} m: {closest}",
        r.pitch_m
    );
    // The deepest overlap is certified to the same 1e-10 m.
    let worst = if r.worst_overlap_m < 1e-10 {
        "0 to within 1e-10 m".to_string()
    } else {
        format!("{:.3e} m", r.worst_overlap_m)
    };
    let _ = writeln!(
        out,
        "  worst overlap on the way at {:.10} m: {worst} (≤ 1e-9 m)",
        r.pitch_m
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::question::document;

    fn scan(from_m: f64, to_m: f64, step_m: f64) -> PitchScanQuestion {
        PitchScanQuestion {
            range: ScanRange {
                from_m,
                to_m,
                step_m,
            },
            separations: false,
            key: "scan".into(),
        }
    }

    #[test]
    fn a_scan_brackets_the_contest_minimum_pitch() {
        let answer = scan(0.4, 0.5, 0.05)
            .solve(&Config::default(), &Quiet)
            .unwrap();
        let doc = document(&answer).unwrap();
        let feasible: Vec<bool> = doc["points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["feasible"].as_bool().unwrap())
            .collect();
        // The minimum pitch is 0.4503 m.
        assert_eq!(feasible, [false, false, true]);
        assert_eq!(doc["intervals_m"], serde_json::json!([[0.5, 0.5]]));
        assert_eq!(doc["points"][0]["benches"].as_array().unwrap().len(), 2);
        assert!(answer.csv().ends_with("# 0.500000000,0.500000000\n"));
    }

    #[test]
    fn a_bad_range_names_its_key() {
        for q in [
            scan(0.5, 0.4, 0.01),
            scan(0.4, 0.5, 0.0),
            scan(0.1, 1e4, 1e-3),
        ] {
            let e = q.solve(&Config::default(), &Quiet).unwrap_err();
            assert_eq!(e.key.as_deref(), Some("scan"), "{e}");
            assert!(e.is_bad_input());
        }
        let e = ScanRange::from_json(&serde_json::json!({ "from_m": 0.4 }), "scan").unwrap_err();
        assert_eq!(e.key.as_deref(), Some("scan"), "{e}");
    }
}
