//! Question 3: the smallest spiral pitch for which the head can coil in from its start
//! (θ₀ = 2π·start_turn) until its front handle reaches the turnaround circle r = R, with no
//! two non-neighbouring benches touching at any moment on the way.
//!
//! # Feasibility of one pitch
//!
//! A pitch is feasible when [`ContactSearch::first_contact`] finds no contact over the whole
//! interval from t = 0 to the moment the head reaches the circle. The walk is conservative
//! advancement, so a contact window that opens and closes again before the head arrives (just
//! below the answer the overlap happens while the head is still about 7 cm outside the
//! circle) is found; the end state alone would say "feasible".
//!
//! # The search, without assuming monotonicity
//!
//! Feasibility need not be monotone in the pitch: the interval ends when the head reaches the
//! circle, at a phase of the near-contact oscillation that moves with the pitch, so a window
//! can fall inside the interval at one pitch and outside at a slightly larger one. The search
//! therefore never bisects on the feasibility flag.
//!
//! 1. **Bracket by a scan.** Pitches `from, from + step, …, to` are evaluated in batches (the
//!    caller may evaluate a batch in parallel) until one is feasible. The bracket is that
//!    lowest feasible grid pitch and the infeasible grid pitch before it.
//! 2. **Follow the limiting overlap as a continuous function.** The first contact at the
//!    infeasible end of the bracket names an overlap (its time and pair). Its depth as a
//!    function of the pitch, g(p) = the smallest signed distance of that
//!    pair from [`VALLEY_BEFORE_S`] before to [`VALLEY_AFTER_S`] after that time (clipped to
//!    the interval; a first contact is a crossing on the way down, so the bottom of its valley
//!    lies after it, and moves later as the pitch grows), is continuous
//!    and cheap (a golden-section search on two benches). g < 0 at the infeasible end, and
//!    g > 0 at the feasible end, where nothing touches.
//! 3. **Take the leftmost zero.** g is sampled on a grid of [`VALLEY_GRID`] cells across the
//!    bracket; the first cell where it turns non-negative holds the leftmost zero the grid can
//!    see, and [`brent_root`] pins it to 1e-13 m. Every pitch left of that cell has this
//!    overlap (g < 0 at every grid point, and g is a smooth function of the pitch), so none is
//!    feasible.
//! 4. **Verify.** A certified walk at p̂ ([`ContactSearch::min_separation`]) must find no
//!    other pair or time below −1e-9 m; if it does, that overlap becomes the limiting one and
//!    steps 2–3 repeat above p̂. At p̂ − 1e-7 m the limiting pair's own valley is the witness
//!    of the overlap that exists just below.
//!
//! The argument's limit is the first scan: a feasible island narrower than its step, lying
//! below the reported bracket, would not be seen. `--scan` in the CLI
//! probes any range as finely as wanted.

use crate::contact::{Contact, ContactError, ContactOptions, ContactSearch, Extreme};
use crate::error::{InputError, Quantity, Role, Subject, positive};
use crate::roots::brent_root;
use crate::solve::coil::CoilIn;

/// How far before its seed time the limiting overlap's valley is searched, across pitches.
pub const VALLEY_BEFORE_S: f64 = 0.5;

/// How far after its seed time the limiting overlap's valley is searched.
pub const VALLEY_AFTER_S: f64 = 2.0;

/// Cells of the grid on which the limiting overlap's depth is sampled inside the bracket.
pub const VALLEY_GRID: usize = 32;

/// The question: a coil-in setting (its pitch is ignored) and the turnaround radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PitchProblem {
    /// Dragon, start turn and head speed; `pitch_m` is the variable.
    pub coil: CoilIn,
    /// Radius of the turnaround circle the head must reach.
    pub radius_m: f64,
}

impl PitchProblem {
    /// The contest question: the contest dragon from the 16th turn, circle of radius 4.5 m.
    pub const CONTEST: PitchProblem = PitchProblem {
        coil: CoilIn::CONTEST,
        radius_m: 4.5,
    };

    /// The coil-in setting at pitch `pitch_m`.
    pub fn at(&self, pitch_m: f64) -> CoilIn {
        CoilIn {
            pitch_m,
            ..self.coil
        }
    }

    /// The smallest pitch at which the head starts outside the circle.
    pub fn lowest_pitch_m(&self) -> f64 {
        self.radius_m / self.coil.start_turn
    }

    /// Check the setting and that `pitch_m` starts the head outside the circle.
    pub fn validate(&self, pitch_m: f64) -> Result<(), InputError> {
        positive(
            Quantity::new(Subject::Turnaround, Role::Radius),
            self.radius_m,
        )?;
        self.at(pitch_m).validate()?;
        if pitch_m * self.coil.start_turn <= self.radius_m {
            return Err(InputError::new(
                Quantity::new(Subject::CoilIn, Role::StartTurn),
                format!(
                    "at pitch {pitch_m} m the head starts at r = {:.4} m, inside the turnaround circle of radius {} m",
                    pitch_m * self.coil.start_turn,
                    self.radius_m
                ),
            ));
        }
        Ok(())
    }

    /// When the head's front handle reaches the circle, at pitch `pitch_m`.
    pub fn arrival_time_s(&self, pitch_m: f64) -> f64 {
        let setup = self.at(pitch_m);
        let spiral = setup.spiral();
        let theta_end = spiral.theta_at_radius(self.radius_m);
        (spiral.arc_length_m(setup.start_theta_rad()) - spiral.arc_length_m(theta_end))
            / setup.head_speed_m_s
    }
}

/// The verdict on one pitch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PitchEval {
    /// The pitch.
    pub pitch_m: f64,
    /// When the head reaches the circle.
    pub arrival_time_s: f64,
    /// The first contact on the way, if any: then the pitch is infeasible.
    pub contact: Option<Contact>,
    /// The smallest separation on the way, when asked for.
    pub min_separation: Option<Extreme>,
}

impl PitchEval {
    /// Whether the head reaches the circle with no contact.
    pub fn feasible(&self) -> bool {
        self.contact.is_none()
    }
}

fn contact_error(e: ContactError) -> InputError {
    InputError::new(Quantity::new(Subject::CoilIn, Role::Pitch), e.to_string())
}

/// Evaluate one pitch: its first contact on the way in, and, if `with_min`, the smallest
/// separation on the way (certified to `min_tol_m`).
pub fn evaluate_pitch(
    problem: &PitchProblem,
    pitch_m: f64,
    with_min: Option<f64>,
    opts: &ContactOptions,
) -> Result<PitchEval, InputError> {
    problem.validate(pitch_m)?;
    let motion = problem.at(pitch_m).motion();
    let t_end = problem.arrival_time_s(pitch_m);
    let mut search = ContactSearch::new(&motion.dragon);
    let contact = search
        .first_contact(&motion, 0.0, t_end, opts)
        .map_err(contact_error)?;
    let min_separation = match with_min {
        Some(tol) => search
            .min_separation(&motion, 0.0, t_end, tol, opts)
            .map_err(contact_error)?,
        None => None,
    };
    Ok(PitchEval {
        pitch_m,
        arrival_time_s: t_end,
        contact,
        min_separation,
    })
}

/// The pitches `from, from + step, …` up to `to` (within a rounding hair).
pub fn pitch_grid(from_m: f64, to_m: f64, step_m: f64) -> Vec<f64> {
    let count = ((to_m - from_m) / step_m + 1e-9).floor().max(0.0) as usize + 1;
    (0..count).map(|k| from_m + k as f64 * step_m).collect()
}

/// The maximal runs of consecutive feasible pitches of a scan, as `(first, last)` pairs.
pub fn feasible_intervals(evals: &[PitchEval]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut run: Option<(f64, f64)> = None;
    for e in evals {
        match (e.feasible(), run) {
            (true, None) => run = Some((e.pitch_m, e.pitch_m)),
            (true, Some((a, _))) => run = Some((a, e.pitch_m)),
            (false, Some(r)) => {
                out.push(r);
                run = None;
            }
            (false, None) => {}
        }
    }
    out.extend(run);
    out
}

/// Where and how to search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SearchOptions {
    /// Lowest pitch scanned.
    pub from_m: f64,
    /// Highest pitch scanned.
    pub to_m: f64,
    /// Spacing of the first scan.
    pub step_m: f64,
    /// Pitches evaluated per batch (the caller may run a batch in parallel).
    pub batch: usize,
    /// The contact search.
    pub contact: ContactOptions,
}

impl SearchOptions {
    /// The default search for `problem`: from the board width (adjacent turns closer than a
    /// board is wide overlap) or the lowest pitch that starts outside the circle, to four
    /// board widths, in steps of a thirtieth of the board width.
    pub fn default_for(problem: &PitchProblem) -> Self {
        let w = problem.coil.dragon.width_m();
        let from = w.max(problem.lowest_pitch_m() * 1.000_001);
        Self {
            from_m: from,
            to_m: from.max(4.0 * w),
            step_m: w / 30.0,
            batch: 1,
            contact: ContactOptions::default(),
        }
    }
}

/// The answer to question 3, with its evidence.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinPitch {
    /// The minimum pitch.
    pub pitch_m: f64,
    /// The limiting contact at that pitch: the grazing pair, its time and separation (≈ 0).
    pub limiting: Extreme,
    /// The head's distance from the centre at the limiting contact.
    pub head_radius_m: f64,
    /// The deepest overlap anywhere on the way at `pitch_m`, from an independent certified walk
    /// (0 when nothing overlaps).
    pub worst_overlap_m: f64,
    /// The pitch probed just below the answer (`pitch_m − 1e-7`).
    pub below_pitch_m: f64,
    /// The limiting pair's overlap at `below_pitch_m` (positive: an overlap exists there).
    pub overlap_below_m: f64,
    /// The final bracket from the scans: (infeasible, feasible).
    pub bracket_m: (f64, f64),
    /// Pitches whose feasibility was decided by a full walk.
    pub evaluations: usize,
}

/// Why there is no contact-limited minimum when the lowest pitch scanned, `lowest_m`, is
/// already free of contact all the way in: the pitch is bounded by the start (below it the
/// head would start inside the circle), by the board width (adjacent turns cannot be closer
/// than a board is wide), or only by where the scan began.
fn feasible_from_the_start(problem: &PitchProblem, lowest_m: f64) -> InputError {
    let start_limit_m = problem.lowest_pitch_m();
    let width_m = problem.coil.dragon.width_m();
    if lowest_m <= start_limit_m * 1.000_01 {
        InputError::new(
            Quantity::new(Subject::CoilIn, Role::StartTurn),
            format!(
                "no contact limits the pitch: at {lowest_m:.6} m, the least pitch at which the \
                 head starts outside the turnaround circle (r = {} m), it already coils in to \
                 the circle without contact; start further out to look for a smaller pitch",
                problem.radius_m
            ),
        )
    } else if lowest_m <= width_m * (1.0 + 1e-9) {
        InputError::new(
            Quantity::new(Subject::PitchSearch, Role::From),
            format!(
                "no contact limits the pitch: at {lowest_m} m, the board width (adjacent turns \
                 can be no closer), the dragon already coils in to the circle without touching \
                 itself"
            ),
        )
    } else {
        InputError::new(
            Quantity::new(Subject::PitchSearch, Role::From),
            format!("the lowest pitch scanned, {lowest_m} m, is already feasible; scan lower"),
        )
    }
}

/// The minimum pitch for `problem`, evaluating batches sequentially.
pub fn min_pitch(problem: &PitchProblem, opts: &SearchOptions) -> Result<MinPitch, InputError> {
    min_pitch_with(problem, opts, |pitches| {
        pitches
            .iter()
            .map(|&p| evaluate_pitch(problem, p, None, &opts.contact))
            .collect()
    })
}

/// The minimum pitch for `problem`; `evaluate` decides a batch of pitches (e.g. in parallel
/// with [`evaluate_pitch`]) and returns them in order.
pub fn min_pitch_with(
    problem: &PitchProblem,
    opts: &SearchOptions,
    mut evaluate: impl FnMut(&[f64]) -> Vec<Result<PitchEval, InputError>>,
) -> Result<MinPitch, InputError> {
    positive(Quantity::new(Subject::PitchSearch, Role::Step), opts.step_m)?;
    problem.validate(opts.from_m)?;
    if opts.to_m.is_nan() || opts.to_m < opts.from_m {
        return Err(InputError::new(
            Quantity::new(Subject::PitchSearch, Role::To),
            format!("must be at least the lowest pitch {}", opts.from_m),
        ));
    }
    let mut evaluations = 0usize;
    // 1. Bracket by a scan, batch by batch, stopping at the first feasible pitch.
    let grid = pitch_grid(opts.from_m, opts.to_m, opts.step_m);
    let mut bracket = None;
    let mut last_infeasible: Option<PitchEval> = None;
    'scan: for chunk in grid.chunks(opts.batch.max(1)) {
        opts.contact.cancel.check().map_err(|e| {
            InputError::new(
                Quantity::new(Subject::PitchSearch, Role::Step),
                e.to_string(),
            )
        })?;
        let evals = evaluate(chunk);
        evaluations += evals.len();
        for e in evals {
            let e = e?;
            if e.feasible() {
                match last_infeasible {
                    Some(lo) => bracket = Some((lo, e.pitch_m)),
                    None => return Err(feasible_from_the_start(problem, e.pitch_m)),
                }
                break 'scan;
            }
            last_infeasible = Some(e);
        }
    }
    let Some((lo_eval, hi)) = bracket else {
        return Err(InputError::new(
            Quantity::new(Subject::PitchSearch, Role::To),
            format!("no pitch up to {} m is feasible", opts.to_m),
        ));
    };
    // 3 and 4. Pin the zero of the limiting overlap; verify; repeat if another overlap shows.
    let copts = &opts.contact;
    let lo = lo_eval.pitch_m;
    let bracket_m = (lo, hi);
    // The first contact at the infeasible end seeds the limiting overlap; if another overlap
    // turns out deeper, the verification below finds it and the search moves on to it.
    let Some(first) = lo_eval.contact else {
        return Err(InputError::new(
            Quantity::new(Subject::CoilIn, Role::Pitch),
            format!("no contact found at pitch {lo} m"),
        ));
    };
    let mut valley = Extreme {
        time_s: first.time_s,
        benches: first.benches,
        separation: crate::collide::Separation {
            distance_m: first.separation_m,
            sat_gap_m: first.separation_m,
            feature: first.feature,
        },
        lower_bound_m: f64::NEG_INFINITY,
        steps: first.steps,
        placements: first.placements,
    };
    let mut lo_p = lo;
    for _ in 0..8 {
        let g = |p: f64| valley_depth(problem, p, &valley, copts).unwrap_or(f64::NAN);
        // The leftmost sign change of g on a fine grid of the bracket, then Brent inside it.
        let h = (hi - lo_p) / VALLEY_GRID as f64;
        let mut cell = None;
        let mut prev = (lo_p, g(lo_p));
        for k in 1..=VALLEY_GRID {
            let p = if k == VALLEY_GRID {
                hi
            } else {
                lo_p + k as f64 * h
            };
            let gp = g(p);
            if gp >= 0.0 && prev.1 < 0.0 {
                cell = Some((prev.0, p));
                break;
            }
            prev = (p, gp);
        }
        let (a, b) = cell.ok_or_else(|| {
            InputError::new(
                Quantity::new(Subject::CoilIn, Role::Pitch),
                format!("the limiting overlap does not close between {lo_p} and {hi} m"),
            )
        })?;
        let root = brent_root(g, a, b, 1e-13).ok_or_else(|| {
            InputError::new(
                Quantity::new(Subject::CoilIn, Role::Pitch),
                format!("the limiting overlap does not close between {a} and {b} m"),
            )
        })?;
        // Land on the feasible side of the zero, within the root tolerance.
        let pitch = if g(root) < 0.0 { root + 1e-12 } else { root };
        let check = deepest(problem, pitch, 1e-10, copts)?;
        match check {
            Some(e) if e.separation.distance_m < -1e-9 => {
                // Another overlap survives at this pitch: it limits instead.
                valley = e;
                lo_p = pitch;
            }
            _ => {
                let limiting = refine_valley(problem, pitch, &valley, copts)?;
                let head_radius_m = problem
                    .at(pitch)
                    .motion()
                    .formation_at(limiting.time_s)
                    .map_err(|e| {
                        InputError::new(Quantity::new(Subject::CoilIn, Role::Pitch), e.to_string())
                    })?
                    .handles()[0]
                    .position
                    .length();
                let worst_overlap_m = check.map_or(0.0, |e| (-e.separation.distance_m).max(0.0));
                let below_pitch_m = pitch - 1e-7;
                // One witness suffices: the limiting pair overlaps just below.
                let overlap_below_m = -valley_depth(problem, below_pitch_m, &valley, copts)?;
                return Ok(MinPitch {
                    pitch_m: pitch,
                    limiting,
                    head_radius_m,
                    worst_overlap_m,
                    below_pitch_m,
                    overlap_below_m,
                    bracket_m,
                    evaluations,
                });
            }
        }
    }
    Err(InputError::new(
        Quantity::new(Subject::CoilIn, Role::Pitch),
        "the limiting overlap kept changing; no minimum pitch could be pinned down",
    ))
}

/// The smallest separation on the way in at `pitch_m`, certified to `tol_m`.
fn deepest(
    problem: &PitchProblem,
    pitch_m: f64,
    tol_m: f64,
    opts: &ContactOptions,
) -> Result<Option<Extreme>, InputError> {
    problem.validate(pitch_m)?;
    let motion = problem.at(pitch_m).motion();
    ContactSearch::new(&motion.dragon)
        .min_separation(&motion, 0.0, problem.arrival_time_s(pitch_m), tol_m, opts)
        .map_err(contact_error)
}

/// The window in which `valley` is followed at `pitch_m`, clipped to the way in.
fn window(problem: &PitchProblem, pitch_m: f64, valley: &Extreme) -> (f64, f64) {
    let t_end = problem.arrival_time_s(pitch_m);
    (
        (valley.time_s - VALLEY_BEFORE_S).max(0.0),
        (valley.time_s + VALLEY_AFTER_S).min(t_end),
    )
}

/// g(p): the smallest signed distance of the valley's pair near its time, at pitch `pitch_m`.
fn valley_depth(
    problem: &PitchProblem,
    pitch_m: f64,
    valley: &Extreme,
    opts: &ContactOptions,
) -> Result<f64, InputError> {
    Ok(refine_valley(problem, pitch_m, valley, opts)?
        .separation
        .distance_m)
}

/// The valley's pair at its deepest near its time, at pitch `pitch_m`.
fn refine_valley(
    problem: &PitchProblem,
    pitch_m: f64,
    valley: &Extreme,
    opts: &ContactOptions,
) -> Result<Extreme, InputError> {
    let motion = problem.at(pitch_m).motion();
    let (lo, hi) = window(problem, pitch_m, valley);
    ContactSearch::new(&motion.dragon)
        .pair_valley(&motion, valley.benches, lo, hi, opts.time_tol_s)
        .map_err(|e| InputError::new(Quantity::new(Subject::CoilIn, Role::Pitch), e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intervals_group_feasible_runs() {
        let mk = |p: f64, ok: bool| PitchEval {
            pitch_m: p,
            arrival_time_s: 0.0,
            contact: (!ok).then_some(Contact {
                time_s: 0.0,
                benches: (0, 2),
                feature: crate::collide::Feature {
                    side_of_first: true,
                    side: crate::collide::Side::Left,
                    corner: crate::collide::Corner::FrontLeft,
                },
                separation_m: 0.0,
                steps: 0,
                placements: 0,
            }),
            min_separation: None,
        };
        let evals = [
            mk(0.1, false),
            mk(0.2, true),
            mk(0.3, true),
            mk(0.4, false),
            mk(0.5, true),
        ];
        assert_eq!(feasible_intervals(&evals), vec![(0.2, 0.3), (0.5, 0.5)]);
    }

    #[test]
    fn a_pitch_that_starts_inside_the_circle_is_refused() {
        let err = evaluate_pitch(
            &PitchProblem::CONTEST,
            0.2,
            None,
            &ContactOptions::default(),
        )
        .unwrap_err();
        assert_eq!(
            err.quantity,
            Quantity::new(Subject::CoilIn, Role::StartTurn)
        );
    }
}
