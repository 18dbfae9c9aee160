//! First contact along a motion, and the smallest separation over a time interval, by
//! conservative advancement: a walk in time whose every step is provably too short for any
//! pair of benches to close the gap it had at the step's start.
//!
//! The search is split by idea:
//!
//! - `bounds`: how fast a bench's points, a pair's distance and each of its separating-axis
//!   gaps change at one moment: the rates the walk proposes its steps from;
//! - `certify`: the proof that a step is safe, from the formations at its two ends (the
//!   argument the search rests on, derived in that module's doc);
//! - `snapshot`: one moment of the walk, with the benches placed, the near pairs and their
//!   budgets;
//! - `walk`: the conservative-advancement walk, its focused stretches and skipped pairs;
//! - `refine`: from a stop of the walk to the contact time, or to the bottom of a valley.
//!
//! # The step and why it is safe
//!
//! At time t each near pair has a separating-axis gap g above the level L that counts as
//! contact (L = 0 for touching), and a rate ρ at which that gap is falling at t
//! ([`closing_rate_bound`], or the bound of the one separating axis whose gap gives the
//! longest budget). The walk *proposes* the step min (g − L)/(κρ) over the near pairs, with the
//! far horizon for the others and a cap. Rates at one moment say nothing certain about the
//! rest of the step (the head may enter a circle in the middle of it), so a proposal is only a
//! guess. The step is taken only once the formation at its end has been placed and the
//! certificate holds: every handle's route station moves forwards between the two ends (the
//! route bends gently enough under every bench for that), which bounds how far every bench can
//! move and turn anywhere inside the step, and with it every pair's separating-axis gaps from
//! below. A step the certificate refuses is halved and tried again. So no window, however
//! short, can be stepped over, on any route, and nothing rests on rates at the step's ends.
//!
//! A focused stretch places only the first few benches for a while: each of its steps is
//! certified for the pairs among them, and the stretch as a whole, from its first formation to
//! its last, for every other pair; if that fails it is undone and tried half as long.
//!
//! # On any route
//!
//! The certificate needs only the route's largest curvature and total turning over each
//! bench's stretch ([`Bend`](crate::Bend)), and the exact formations at the step's two ends.
//! Where a bench spans a stretch tighter than half its spacing and turning by a right angle or
//! more, it cannot show that the bench's handles move forwards, and the search stops with
//! [`ContactError::Unfollowable`]; that happens only beside a chain jump
//! ([`Jump`](crate::Jump)), a rear handle that leaps to another part of the route, which route
//! analyses find first, searching contacts only up to it (`solve::perform`).

mod bounds;
mod certify;
mod curvature_bound;
mod refine;
mod snapshot;
mod station_rates;
mod walk;
mod windows;

pub use bounds::{BenchMotion, closing_rate_bound};
pub use refine::{VALLEY_SPAN_S, VALLEY_TRIGGER_M};
pub use windows::{ContactWindow, MAX_WINDOWS, MERGE_GAP_S, contact_windows};

use crate::cancel::{Cancel, Cancelled};
use crate::chain::{Dragon, Formation, Motion, PlaceError};
use crate::collide::{Feature, PairFilter, Separation};

use snapshot::{Coverage, Sampler};
use walk::{Slot, Stop, Walk};

/// How a contact search walks and what counts as a contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactOptions {
    /// Signed separation that counts as contact: 0 for touching; −d to look for overlaps
    /// deeper than d.
    pub level_m: f64,
    /// Accuracy of the reported contact time.
    pub time_tol_s: f64,
    /// A gap this close to the level ends the walk and starts the refinement.
    pub touch_m: f64,
    /// Broad-phase margin m: the growth of the slower benches' bounds is m/2; it sets the far
    /// horizon (see the module doc).
    pub margin_m: f64,
    /// Factor by which rates may grow within one step before it is shortened.
    pub safety: f64,
    /// Longest step.
    pub max_step_s: f64,
    /// Which pairs count.
    pub pairs: PairFilter,
    /// Give up after this many steps (a guard against endless grazes).
    pub max_steps: usize,
    /// Stop when this says so (by default the token of [`Cancel::current`], which never
    /// cancels unless a caller installed one).
    pub cancel: Cancel,
}

impl Default for ContactOptions {
    fn default() -> Self {
        Self {
            level_m: 0.0,
            time_tol_s: 1e-9,
            touch_m: 1e-11,
            margin_m: 0.6,
            safety: 1.1,
            max_step_s: 2.0,
            pairs: PairFilter::All,
            max_steps: 5_000_000,
            cancel: Cancel::current(),
        }
    }
}

/// Why a contact search stopped without an answer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactError {
    /// The motion cannot be placed at this time.
    Place(PlaceError),
    /// The step limit was reached at this time.
    StepLimit {
        /// Where the walk was.
        time_s: f64,
    },
    /// The search was stopped by its [`Cancel`] token at this time.
    Cancelled {
        /// Where the walk was.
        time_s: f64,
    },
    /// From this time on a bench spans a stretch of route too tight (radius of curvature
    /// below half its spacing, turning by a right angle or more) for the search to prove
    /// that its handles keep moving forwards; this happens next to a chain jump.
    Unfollowable {
        /// How far the walk certified the motion: within the time tolerance of the moment
        /// the bench began to span that stretch.
        time_s: f64,
        /// The bench, 0-based.
        bench: usize,
    },
}

impl From<PlaceError> for ContactError {
    fn from(e: PlaceError) -> Self {
        Self::Place(e)
    }
}

impl std::fmt::Display for ContactError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Place(e) => e.fmt(f),
            Self::StepLimit { time_s } => {
                write!(
                    f,
                    "the contact search reached its step limit at t = {time_s} s"
                )
            }
            Self::Cancelled { time_s } => {
                write!(
                    f,
                    "the contact search was stopped at t = {time_s} s: {Cancelled}"
                )
            }
            Self::Unfollowable { time_s, bench } => write!(
                f,
                "from t = {time_s:.6} s bench {} spans a stretch of route tighter than half \
                 its spacing, where the contact search cannot certify its motion",
                bench + 1
            ),
        }
    }
}

impl std::error::Error for ContactError {}

/// The first contact found along a motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// When the separation of the pair first reaches the level.
    pub time_s: f64,
    /// The two benches, 0-based, `benches.0 < benches.1`.
    pub benches: (usize, usize),
    /// The touching corner and side; `feature.side_of_first` refers to `benches.0`.
    pub feature: Feature,
    /// The pair's signed distance at `time_s` (the level, to within the time tolerance).
    pub separation_m: f64,
    /// Conservative-advancement steps taken.
    pub steps: usize,
    /// Formations placed in all: steps, retried steps and refinement.
    pub placements: usize,
}

/// The smallest separation over an interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extreme {
    /// When it occurs.
    pub time_s: f64,
    /// The pair, 0-based, `benches.0 < benches.1`.
    pub benches: (usize, usize),
    /// Their separation there (`distance_m` is the exact signed distance).
    pub separation: Separation,
    /// A certified lower bound: no accepted pair comes closer than this anywhere in the
    /// interval (the walk's tolerance below the best value it saw).
    pub lower_bound_m: f64,
    /// Steps taken.
    pub steps: usize,
    /// Formations placed in all: steps, retried steps and refinement.
    pub placements: usize,
}

/// One sample of a formation's smallest separation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TracePoint {
    /// Time.
    pub time_s: f64,
    /// The closest pair's signed distance.
    pub separation_m: f64,
    /// The closest pair, 0-based.
    pub benches: (usize, usize),
}

/// Reusable storage for contact searches: a formation, snapshots and the broad phase.
/// After the first search on a dragon of a given size, searches allocate nothing per step.
#[derive(Clone, Debug)]
pub struct ContactSearch {
    /// Places benches and takes snapshots.
    sampler: Sampler,
    /// The walk's snapshots, focused stretch and skipped pairs.
    walk: Walk,
}

impl ContactSearch {
    /// Storage for motions of `dragon`.
    pub fn new(dragon: &Dragon) -> Self {
        Self {
            sampler: Sampler::new(dragon),
            walk: Walk::new(),
        }
    }

    /// The first time in `[t0, t1]` at which an accepted pair's separation reaches
    /// `opts.level_m`, or `None` if none does.
    pub fn first_contact(
        &mut self,
        motion: &Motion,
        t0_s: f64,
        t1_s: f64,
        opts: &ContactOptions,
    ) -> Result<Option<Contact>, ContactError> {
        let level = opts.level_m;
        self.sampler.placements = 0;
        self.walk.clear_skips();
        let stop = self.advance(motion, t0_s, t1_s, level, opts.touch_m, opts)?;
        let (p, lo, hi) = match stop {
            Stop::End => return Ok(None),
            Stop::Crossed(p, lo, hi) => (p, lo, hi),
            Stop::Touch(p) => {
                let t = self.walk.now().time_s;
                if p.sat_m <= level {
                    // Already at or past the level where the walk stands (e.g. at t0).
                    return Ok(Some(self.contact_at(motion, p, t)?));
                }
                match self.probe_crossing(motion, p, opts)? {
                    Some((lo, hi)) => (p, lo, hi),
                    // A graze within touch_m that does not cross: a touch at t.
                    None => return Ok(Some(self.contact_at(motion, p, t)?)),
                }
            }
        };
        let root = self.crossing_time(motion, p, lo, hi, opts);
        Ok(Some(self.contact_at(motion, p, root)?))
    }

    /// The smallest signed separation of any accepted pair over `[t0, t1]`.
    ///
    /// Alternates two moves. A walk at the level `best − tol_m` stops where some pair comes
    /// within [`VALLEY_TRIGGER_M`] of the best value found so far; golden-section search on that pair's exact signed
    /// distance over the next [`VALLEY_SPAN_S`] then finds the bottom of its valley (or the
    /// lowest point of the span, if it keeps falling), which becomes the new best. The walk
    /// resumes from there with that pair left out for the span it was searched over. So every
    /// moment is certified to stay above `best − tol_m` ([`Extreme::lower_bound_m`]), and the
    /// reported minimum is the exact bottom of the deepest valley, to the time tolerance.
    ///
    /// `None` if no accepted pair ever came within the broad-phase margin.
    pub fn min_separation(
        &mut self,
        motion: &Motion,
        t0_s: f64,
        t1_s: f64,
        tol_m: f64,
        opts: &ContactOptions,
    ) -> Result<Option<Extreme>, ContactError> {
        let tol_m = tol_m.max(1e-12);
        self.sampler.placements = 0;
        self.walk.clear_skips();
        let mut steps = 0usize;
        // Start from the closest pair at t0.
        self.snapshot(motion, t0_s, opts.margin_m, opts, Coverage::Full, Slot::Now)?;
        let Some(first) = self.walk.now().limiting() else {
            return Ok(None);
        };
        let mut best = self.valley(motion, first, t0_s, t1_s, opts.time_tol_s)?;
        let mut from = t0_s;
        // Each valley costs placements like a step, so it counts against the step limit.
        let mut valleys = 0usize;
        loop {
            let level = best.separation.distance_m - tol_m;
            let stop = self.advance(motion, from, t1_s, level, tol_m + VALLEY_TRIGGER_M, opts)?;
            steps += self.walk.steps();
            let (p, stop_s) = match stop {
                Stop::End => break,
                Stop::Touch(p) => (p, self.walk.now().time_s),
                Stop::Crossed(p, lo, _) => (p, lo),
            };
            // A pair that rejoins at the end of its skip and is found below the level there
            // is reported from the start of that step, inside the span its last valley
            // already covered: starting again there would search the same span and stop on
            // the same pair forever. (The SAT gap the walk compares can sit below a positive
            // level while the exact distance does not, so such a stop need not be a real
            // valley.)
            let at = self
                .walk
                .skipped_until(&p)
                .map_or(stop_s, |s| s.max(stop_s));
            let v = self.valley(motion, p, at, t1_s, opts.time_tol_s)?;
            if v.separation.distance_m < best.separation.distance_m {
                best = v;
            }
            // A stop at the end has an empty valley span, so its skip never takes effect
            // (skips hold while t < until): resuming would stop on the same pair again
            // forever. The end itself is the valley's bottom, so the interval is done.
            if at >= t1_s {
                break;
            }
            valleys += 1;
            if steps + valleys >= opts.max_steps {
                return Err(ContactError::StepLimit { time_s: at });
            }
            if opts.cancel.is_cancelled() {
                return Err(ContactError::Cancelled { time_s: at });
            }
            from = at;
        }
        self.walk.clear_skips();
        Ok(Some(Extreme {
            lower_bound_m: best.separation.distance_m - tol_m,
            steps,
            placements: self.sampler.placements,
            ..best
        }))
    }
}

/// The first contact of `motion` in `[t0_s, t1_s]` (see the module doc), or `None`.
pub fn first_contact(
    motion: &Motion,
    t0_s: f64,
    t1_s: f64,
    opts: &ContactOptions,
) -> Result<Option<Contact>, ContactError> {
    ContactSearch::new(&motion.dragon).first_contact(motion, t0_s, t1_s, opts)
}

/// The smallest separation of `motion` over `[t0_s, t1_s]`, certified to within `tol_m`
/// and refined at its minima (see [`ContactSearch::min_separation`]).
pub fn min_separation(
    motion: &Motion,
    t0_s: f64,
    t1_s: f64,
    tol_m: f64,
    opts: &ContactOptions,
) -> Result<Option<Extreme>, ContactError> {
    ContactSearch::new(&motion.dragon).min_separation(motion, t0_s, t1_s, tol_m, opts)
}

/// The closest pair's signed distance at each of `times_s`, for plotting contact windows.
pub fn separation_trace(
    motion: &Motion,
    times_s: &[f64],
    pairs: PairFilter,
) -> Result<Vec<TracePoint>, PlaceError> {
    let mut formation = Formation::new(&motion.dragon);
    let mut collider = crate::collide::Collider::new();
    let mut out = Vec::with_capacity(times_s.len());
    for &t in times_s {
        motion.place(&mut formation, t)?;
        if let Some(p) = collider.closest_pair(&motion.dragon, &formation, pairs) {
            out.push(TracePoint {
                time_s: t,
                separation_m: p.separation.distance_m,
                benches: p.benches,
            });
        }
    }
    Ok(out)
}

/// The smallest of the closest-pair separations at `times_s`: the minimum of
/// [`separation_trace`]'s values, to the bit (infinite when no pair is accepted), at a
/// fraction of its cost. The latest time goes first, where a coiling dragon is tightest; every
/// later formation is only asked for a pair closer than the smallest separation so far
/// ([`Collider::closest_below`](crate::Collider::closest_below)), which leaves most
/// pairs out in the broad phase.
pub fn min_sampled_separation(
    motion: &Motion,
    times_s: &[f64],
    pairs: PairFilter,
) -> Result<f64, PlaceError> {
    let mut formation = Formation::new(&motion.dragon);
    let mut collider = crate::collide::Collider::new();
    let mut smallest = f64::INFINITY;
    for &t in times_s.iter().rev() {
        motion.place(&mut formation, t)?;
        // The limit sits a nanometre above the smallest so far: the broad phase's gaps and
        // the separation's distance are computed apart and may differ in the last bits.
        let closer = if smallest.is_finite() {
            collider.closest_below(&motion.dragon, &formation, smallest + 1e-9, pairs)
        } else {
            collider.closest_pair(&motion.dragon, &formation, pairs)
        };
        if let Some(p) = closer {
            smallest = smallest.min(p.separation.distance_m);
        }
    }
    Ok(smallest)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::coil::CoilIn;

    /// The question-4 route with a tight turn (tangent points on r = 2.5 m), where the tighter
    /// S-curve makes benches meet. Its second arc is tighter than half the head bench's
    /// spacing.
    fn tight_turn() -> Motion {
        let geometry = crate::TurnGeometry::new(1.7, 2.5, 2.0).unwrap();
        Motion {
            route: geometry.route(),
            dragon: crate::Dragon::CONTEST,
            head_sigma_at_zero_m: 0.0,
            head_speed_m_s: 1.0,
        }
    }

    /// How far the search certifies `m` from t = −20 s: up to where the head bench spans a
    /// stretch too tight to follow, which it says.
    fn certified_to(m: &Motion, opts: &ContactOptions) -> f64 {
        match first_contact(m, -20.0, 60.0, opts) {
            Err(ContactError::Unfollowable { time_s, bench: 0 }) => time_s,
            other => panic!("the head bench cannot be certified on the tight arc: {other:?}"),
        }
    }

    #[test]
    fn first_contact_works_on_a_turnaround_route() {
        // Any motion will do: here the tight turn.
        let m = tight_turn();
        let opts = ContactOptions::default();
        let to = certified_to(&m, &opts);
        assert!(to > 0.0, "the head enters the turn at t = 0");
        let found = first_contact(&m, -20.0, to, &opts).unwrap();
        let times: Vec<f64> = (0..)
            .map(|k| -20.0 + k as f64 * 0.01)
            .take_while(|&t| t <= to)
            .collect();
        let trace = separation_trace(&m, &times, PairFilter::All).unwrap();
        match found {
            Some(c) => {
                assert!(
                    trace
                        .iter()
                        .filter(|p| p.time_s < c.time_s)
                        .all(|p| p.separation_m >= 0.0)
                );
                let f = m.formation_at(c.time_s + 1e-4).unwrap();
                let d = &m.dragon;
                let (i, j) = c.benches;
                assert!(
                    crate::collide::signed_distance_m(&f.outline(d, i), &f.outline(d, j)) < 0.0
                );
            }
            None => assert!(trace.iter().all(|p| p.separation_m >= 0.0)),
        }
    }

    #[test]
    fn an_unfollowable_stretch_is_met_where_it_begins_whatever_the_steps() {
        // The search certifies the motion up to the moment the head bench begins to span the
        // second arc of r = 2.5 m, tighter than half its spacing: to the time tolerance, and
        // alike for steps of any length.
        let m = tight_turn();
        let reached = |max_step_s: f64| {
            let opts = ContactOptions {
                max_step_s,
                ..ContactOptions::default()
            };
            certified_to(&m, &opts)
        };
        let (long, short) = (reached(2.0), reached(0.05));
        assert!((long - short).abs() < 1e-8, "{long} against {short}");
    }

    #[test]
    fn min_separation_agrees_with_dense_sampling() {
        // Over a stretch with near-contact valleys, the refined minimum is no larger than any
        // directly sampled separation and lies above the certified bound.
        let m = CoilIn::CONTEST.motion();
        let opts = ContactOptions::default();
        let e = min_separation(&m, 395.0, 405.0, 1e-4, &opts)
            .unwrap()
            .unwrap();
        let times: Vec<f64> = (0..=2000).map(|k| 395.0 + k as f64 * 0.005).collect();
        let trace = separation_trace(&m, &times, PairFilter::All).unwrap();
        let sampled = trace
            .iter()
            .map(|p| p.separation_m)
            .fold(f64::INFINITY, f64::min);
        assert!(e.separation.distance_m <= sampled + 1e-12);
        assert!(e.separation.distance_m >= e.lower_bound_m);
        assert!(sampled - e.separation.distance_m < 1e-4);
    }

    #[test]
    fn sampled_minimum_is_the_traces_minimum_to_the_bit() {
        // Loose, touching and overlapping coils (pitches around the minimum pitch of a tight
        // circle), a short dragon, and a filter: the pruned minimum is the trace's minimum.
        let short = Dragon::new(20, 3.41, 2.20, 0.30, 0.275).unwrap();
        for (dragon, pitch_m, to_s) in [
            (Dragon::CONTEST, 0.55, 420.0),
            (Dragon::CONTEST, 0.40, 300.0),
            (Dragon::CONTEST, 0.36, 250.0),
            (short, 0.30, 60.0),
        ] {
            let m = CoilIn {
                dragon,
                pitch_m,
                ..CoilIn::CONTEST
            }
            .motion();
            let times: Vec<f64> = (0..=300).map(|k| k as f64 * to_s / 300.0).collect();
            for pairs in [PairFilter::All, PairFilter::Involving { from: 0, to: 3 }] {
                let trace = separation_trace(&m, &times, pairs).unwrap();
                let traced = trace
                    .iter()
                    .map(|p| p.separation_m)
                    .fold(f64::INFINITY, f64::min);
                let pruned = min_sampled_separation(&m, &times, pairs).unwrap();
                assert_eq!(
                    pruned.to_bits(),
                    traced.to_bits(),
                    "pitch {pitch_m} {pairs:?}"
                );
            }
        }
        // Two benches have no pair that counts.
        let pair = CoilIn {
            dragon: Dragon::new(2, 3.41, 2.20, 0.30, 0.275).unwrap(),
            ..CoilIn::CONTEST
        }
        .motion();
        assert_eq!(
            min_sampled_separation(&pair, &[0.0, 1.0], PairFilter::All).unwrap(),
            f64::INFINITY
        );
    }

    #[test]
    fn min_separation_ending_at_a_valley_bottom_finishes() {
        // The interval ends where a pair is at its closest, so the walk stops on that pair at
        // the very end. That once searched an empty valley there and stopped on it again,
        // forever; the low step limit turns such a regression into an error, not a hang.
        let m = CoilIn::CONTEST.motion();
        let opts = ContactOptions {
            max_steps: 100_000,
            ..ContactOptions::default()
        };
        let whole = min_separation(&m, 395.0, 405.0, 1e-4, &opts)
            .unwrap()
            .unwrap();
        let to_bottom = min_separation(&m, 395.0, whole.time_s, 1e-4, &opts)
            .unwrap()
            .unwrap();
        assert!(to_bottom.separation.distance_m >= whole.separation.distance_m - 1e-12);
        assert!(to_bottom.separation.distance_m - whole.separation.distance_m < 1e-4);
    }

    #[test]
    fn min_separation_of_a_short_dragon_with_nothing_near_finishes() {
        // Twenty benches span less than a turn at the start, so the closest pairs are benches
        // two apart, about a metre away, corner to corner, where the SAT gap the walk compares
        // sits below the exact distance the level comes from. Such a pair, rejoining the walk
        // at the end of its skip, was once searched again from the start of that step, forever.
        let coil = CoilIn {
            dragon: Dragon::new(20, 3.41, 2.20, 0.30, 0.275).unwrap(),
            ..CoilIn::CONTEST
        };
        let m = coil.motion();
        let opts = ContactOptions {
            max_steps: 100_000,
            ..ContactOptions::default()
        };
        let e = min_separation(&m, 0.0, 10.0, 1e-4, &opts).unwrap().unwrap();
        let times: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
        let trace = separation_trace(&m, &times, PairFilter::All).unwrap();
        let sampled = trace
            .iter()
            .map(|p| p.separation_m)
            .fold(f64::INFINITY, f64::min);
        assert!(e.separation.distance_m <= sampled + 1e-12);
        assert!(sampled - e.separation.distance_m < 1e-4);
    }

    #[test]
    fn question_four_passage_minimum_is_positive_and_under_every_sample() {
        // The whole question-4 passage (once a search that never finished): the contest turn
        // is passable, so its smallest separation is positive, no sampled moment is closer,
        // and a dense sample comes close to it.
        let setup = crate::solve::turnaround::Turnaround::CONTEST;
        let m = setup.motion().unwrap();
        let (from, to) = setup.passage_sigma_m().unwrap();
        let e = min_separation(&m, from, to, 1e-6, &ContactOptions::default())
            .unwrap()
            .unwrap();
        assert!(e.separation.distance_m > 0.0, "{e:?}");
        let times = crate::time_grid(from, to, 0.05);
        let sampled = separation_trace(&m, &times, PairFilter::All)
            .unwrap()
            .iter()
            .map(|p| p.separation_m)
            .fold(f64::INFINITY, f64::min);
        assert!(
            e.separation.distance_m <= sampled + 1e-12,
            "{e:?} {sampled}"
        );
        assert!(sampled - e.separation.distance_m < 5e-3, "{e:?} {sampled}");
    }

    #[test]
    fn no_contact_early_on_the_contest_coil() {
        let m = CoilIn::CONTEST.motion();
        let c = first_contact(&m, 0.0, 100.0, &ContactOptions::default()).unwrap();
        assert!(c.is_none());
    }
}
