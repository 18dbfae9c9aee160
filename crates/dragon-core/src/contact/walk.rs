//! The conservative-advancement walk: from one snapshot, a step proposed from the pairs'
//! budgets, taken only when the certificate of its two ends (the `certify` module) proves
//! that no pair reached the level inside it (halved and tried again if not), until a pair
//! comes within a tolerance of the level, crosses it, or the interval ends. The rates only
//! propose; the certificate decides. The walk keeps two snapshots, the present (`now`) and
//! the step being tried (`next`).
//!
//! # Proposals
//!
//! A pair's budget from its rate bound is safe but pessimistic: near a contact the head
//! closes on the other bench at a tenth of the bound, so steps sized by the bound shave a
//! tenth off the gap each time. Steps are proposed instead from each gap's exact rate of
//! change at `now` ([`NearPair::predicted_s`]), never below a tenth of its bound, times a
//! stride that learns how much of the proposal the certificate lately allowed: cut to four
//! fifths by a step's first refusal and halved by each later one, grown by a twentieth on a
//! first-time success, up to twice the prediction. Near a
//! contact each step then takes nine tenths of the remaining gap.
//!
//! # Focused stretches
//!
//! Late in a coil the step is limited by a few pairs near the head while every other pair has
//! seconds of budget. The walk then places only the first K benches (those the limiting pairs
//! need) until the untracked pairs' budgets from the last full snapshot run out. At the end of
//! such a stretch, or at a contact found inside it, a full snapshot and the certificate from
//! the stretch's start to its end check the untracked pairs; if they fail, the stretch is
//! undone and tried again half as long.
//!
//! # Skipped pairs
//!
//! [`ContactSearch::min_separation`] searches a pair's valley directly and then leaves that
//! pair out of the walk over the span it searched ([`Skip`]). Steps land where a skipped pair
//! rejoins, and a focused stretch ends there, so that it rejoins at a full snapshot.

use crate::chain::Motion;

use super::certify::{Certifier, Verdict};
use super::snapshot::{Coverage, NearPair, Snapshot};
use super::{ContactError, ContactOptions, ContactSearch};

/// The most a proposal may exceed the pairs' predicted budgets ([`Walk::budget`]): where the
/// certificate keeps allowing every step, the proposals grow up to this share.
const STRIDE_MAX: f64 = 2.0;

/// A focused stretch of the walk: until `end_s`, no pair outside the first `benches` benches
/// can reach `level_m` (their budgets at `start_s` say so), so only those benches are placed.
#[derive(Clone, Copy, Debug)]
struct Focus {
    benches: usize,
    start_s: f64,
    end_s: f64,
    level_m: f64,
}

/// A pair left out of the walk until `until_s`, because its valley there was searched
/// directly (see [`ContactSearch::min_separation`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Skip {
    pub(super) i: u32,
    pub(super) j: u32,
    pub(super) until_s: f64,
}

/// How a walk ended.
#[derive(Clone, Copy, Debug)]
pub(super) enum Stop {
    /// The pair stands within `touch_m` of the level at the walk's time.
    Touch(NearPair),
    /// The pair's separation went below the level between the two times.
    Crossed(NearPair, f64, f64),
    /// The end of the interval was reached.
    End,
}

/// Which of the walk's two snapshots a new one goes into. A focused snapshot tracks the pairs
/// of the other one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Slot {
    /// The walk's present: the start of a walk, or a full check that replaces it.
    Now,
    /// The end of the step being tried.
    Next,
}

/// The state of a walk: its two snapshots, the last full snapshot before a focused stretch,
/// the stretch itself, the skipped pairs and the steps taken.
#[derive(Clone, Debug)]
pub(super) struct Walk {
    now: Snapshot,
    next: Snapshot,
    /// The full snapshot a focused stretch started from, to check it against or to go back to.
    base: Snapshot,
    focus: Option<Focus>,
    /// No focused stretch may be longer than this (halved each time one is undone).
    focus_limit_s: f64,
    /// Scratch for [`Walk::try_focus`]: the smallest budget by larger bench.
    by_bench: Vec<f64>,
    skips: Vec<Skip>,
    steps: usize,
    /// Certifies each step before it is taken.
    certifier: Certifier,
    /// The share of the proposed step tried first (see [`ContactSearch::step`]).
    stride: f64,
}

impl Walk {
    /// An empty walk.
    pub(super) fn new() -> Self {
        Self {
            now: Snapshot::default(),
            next: Snapshot::default(),
            base: Snapshot::default(),
            focus: None,
            focus_limit_s: f64::INFINITY,
            by_bench: Vec::new(),
            skips: Vec::new(),
            steps: 0,
            certifier: Certifier::default(),
            stride: 1.0,
        }
    }

    /// The walk's present.
    pub(super) fn now(&self) -> &Snapshot {
        &self.now
    }

    /// Steps taken by the last walk.
    pub(super) fn steps(&self) -> usize {
        self.steps
    }

    /// The snapshot `slot` names, to be filled, with the pairs of the other one (those a
    /// focused snapshot tracks) and the skipped pairs.
    pub(super) fn slot(&mut self, slot: Slot) -> (&mut Snapshot, &[NearPair], &[Skip]) {
        match slot {
            Slot::Now => (&mut self.now, &self.next.pairs, &self.skips),
            Slot::Next => (&mut self.next, &self.now.pairs, &self.skips),
        }
    }

    /// Until when pair `p` was last left out of the walk, if it was.
    pub(super) fn skipped_until(&self, p: &NearPair) -> Option<f64> {
        self.skips
            .iter()
            .find(|k| (k.i, k.j) == (p.i, p.j))
            .map(|k| k.until_s)
    }

    /// Let every pair back into the walk.
    pub(super) fn clear_skips(&mut self) {
        self.skips.clear();
    }

    /// Leave pair `p` out of the walk from `from_s` until `until_s`, forgetting skips that
    /// ended by `from_s`.
    pub(super) fn skip(&mut self, p: &NearPair, from_s: f64, until_s: f64) {
        self.skips
            .retain(|k| k.until_s > from_s && (k.i, k.j) != (p.i, p.j));
        self.skips.push(Skip {
            i: p.i,
            j: p.j,
            until_s,
        });
    }

    /// How long after `now` no pair but `p` can reach `level_m`: the end of the focused
    /// stretch (or the far horizon) and every other near pair's budget.
    pub(super) fn others_safe_s(&self, p: &NearPair, level_m: f64, safety: f64) -> f64 {
        let t = self.now.time_s;
        let mut other = match self.focus {
            Some(f) => f.end_s - t,
            None => self.now.far_s,
        };
        for q in &self.now.pairs {
            if (q.i, q.j) != (p.i, p.j) {
                other = other.min((q.gap_m - level_m) / (safety * q.rate));
            }
        }
        other
    }

    /// The step to propose from `now`: the pairs' predicted budgets and the far horizon, cut
    /// (or stretched) to the share of them the certificate lately allowed, so that a refused
    /// step is rarely placed twice; never past the end of a focused stretch or a skipped
    /// pair's return.
    fn budget(&self, opts: &ContactOptions) -> f64 {
        let mut dt = opts.max_step_s.min(self.now.min_budget_s);
        if self.focus.is_none() {
            dt = dt.min(self.now.far_s);
        }
        dt *= self.stride;
        if let Some(f) = self.focus {
            dt = dt.min(f.end_s - self.now.time_s);
        }
        // Land where a skipped pair rejoins the walk.
        for s in &self.skips {
            if s.until_s > self.now.time_s {
                dt = dt.min(s.until_s - self.now.time_s);
            }
        }
        dt.max(0.0)
    }

    /// Whether the step from `now` to `next` is certified: no pair it covers can have reached
    /// `level_m` inside it (see the `certify` module). A focused step covers the pairs among
    /// its first benches; the rest are certified over the whole stretch when it ends.
    fn certify_step(&mut self, motion: &Motion, level_m: f64, opts: &ContactOptions) -> Verdict {
        let time_s = self.now.time_s;
        let skips = &self.skips;
        let skipped = move |i: usize, j: usize| {
            skips
                .iter()
                .any(|k| time_s < k.until_s && (k.i as usize, k.j as usize) == (i, j))
        };
        let benches = match self.focus {
            Some(f) => f.benches,
            None => self.now.rects.len().min(self.next.rects.len()),
        };
        self.certifier.check(
            motion,
            self.now.step_end(),
            self.next.step_end(),
            benches,
            level_m,
            opts.pairs,
            |i, j| !skipped(i, j),
        )
    }

    /// From a full snapshot `now` whose smallest budget is `dt`: start a focused stretch if the
    /// pairs among the first few benches limit the step far more than everything else.
    fn try_focus(&mut self, level_m: f64, dt: f64, t1_s: f64, opts: &ContactOptions) {
        const GAIN: f64 = 2.0;
        let n = self.now.rects.len();
        let k = opts.safety;
        let far = self.now.far_s;
        let cap = far.min(self.focus_limit_s).min(opts.max_step_s * 64.0);
        if cap < GAIN * dt || n < 8 {
            return;
        }
        self.by_bench.clear();
        self.by_bench.resize(n + 1, f64::INFINITY);
        for p in &self.now.pairs {
            let b = (p.gap_m - level_m) / (k * p.rate);
            let slot = &mut self.by_bench[p.j as usize];
            *slot = slot.min(b);
        }
        // Suffix minima: by_bench[j] = smallest budget of any pair whose larger bench is ≥ j.
        for j in (0..n).rev() {
            self.by_bench[j] = self.by_bench[j].min(self.by_bench[j + 1]);
        }
        let Some(benches) = (2..=n / 2).find(|&b| self.by_bench[b] >= GAIN * dt) else {
            return;
        };
        let mut end_s = (self.now.time_s + cap.min(self.by_bench[benches])).min(t1_s);
        for s in &self.skips {
            if s.until_s > self.now.time_s {
                // A skipped pair must rejoin at a full snapshot.
                end_s = end_s.min(s.until_s);
            }
        }
        self.base.clone_from(&self.now);
        self.now.pairs.retain(|p| (p.j as usize) < benches);
        let now = &mut self.now;
        now.limiting = now
            .pairs
            .iter()
            .copied()
            .min_by(|a, b| a.sat_m.total_cmp(&b.sat_m));
        now.min_budget_s = now
            .pairs
            .iter()
            .map(|p| p.predicted_s)
            .fold(f64::INFINITY, f64::min);
        self.focus = Some(Focus {
            benches,
            start_s: self.now.time_s,
            end_s,
            level_m,
        });
    }

    /// At the end of a focused stretch (or at a contact inside it), with a full snapshot in
    /// the slot `check`: is the stretch certified for every pair it did not track, those
    /// with a bench beyond its first ones?
    fn focus_held(
        &mut self,
        motion: &Motion,
        f: &Focus,
        check: Slot,
        opts: &ContactOptions,
    ) -> bool {
        let check = match check {
            Slot::Now => &self.now,
            Slot::Next => &self.next,
        };
        if check.time_s <= f.start_s {
            return true;
        }
        let skips = &self.skips;
        let start_s = f.start_s;
        let verdict = self.certifier.check(
            motion,
            self.base.step_end(),
            check.step_end(),
            self.base.rects.len(),
            f.level_m,
            opts.pairs,
            |i, j| {
                j >= f.benches
                    && !skips
                        .iter()
                        .any(|k| start_s < k.until_s && (k.i as usize, k.j as usize) == (i, j))
            },
        );
        verdict == Verdict::Safe
    }

    /// Undo a focused stretch whose assumptions failed and forbid one as long again.
    fn abandon_focus(&mut self, f: &Focus) {
        self.now.clone_from(&self.base);
        self.focus = None;
        self.focus_limit_s = 0.5 * (f.end_s - f.start_s);
    }

    /// Make the step's end the walk's present; if it ends a focused stretch, keep the stretch
    /// or undo it.
    fn land(&mut self, motion: &Motion, opts: &ContactOptions) {
        let landed_full = self.next.is_full();
        std::mem::swap(&mut self.now, &mut self.next);
        if let Some(f) = self.focus
            && landed_full
        {
            if self.focus_held(motion, &f, Slot::Now, opts) {
                self.focus = None;
                // Grow the stretches again gently: one too long is undone, at the cost of
                // every step it took.
                self.focus_limit_s = 2.0 * (f.end_s - f.start_s);
            } else {
                self.abandon_focus(&f);
            }
        }
    }
}

impl ContactSearch {
    /// Take one validated step of at most `dt` from `now` into `next`, landing exactly on
    /// `t1_s` when it reaches it; returns its length. A step that reaches the end of a focused
    /// stretch lands on it with a full snapshot.
    fn step(
        &mut self,
        motion: &Motion,
        level_m: f64,
        mut dt: f64,
        t1_s: f64,
        opts: &ContactOptions,
    ) -> Result<f64, ContactError> {
        let t = self.walk.now.time_s;
        let mut first = true;
        loop {
            let mut target = if t + dt >= t1_s { t1_s } else { t + dt };
            let coverage = match self.walk.focus {
                Some(f) if target >= f.end_s => {
                    target = f.end_s;
                    Coverage::Full
                }
                Some(f) => Coverage::Focused { benches: f.benches },
                None => Coverage::Full,
            };
            self.snapshot(motion, target, level_m, opts, coverage, Slot::Next)?;
            let taken = target - t;
            match self.walk.certify_step(motion, level_m, opts) {
                Verdict::Safe => {
                    if first {
                        self.walk.stride = (1.05 * self.walk.stride).min(STRIDE_MAX);
                    }
                    return Ok(taken);
                }
                // Shorter steps close in on the moment a bench begins to span a stretch too
                // tight to follow, so the span certified ends there, to the time tolerance,
                // wherever the steps happened to fall.
                Verdict::Unfollowable { bench }
                    if taken <= opts.time_tol_s.max(1e-15 * t.abs().max(1.0)) =>
                {
                    return Err(ContactError::Unfollowable { time_s: t, bench });
                }
                Verdict::TooLong if taken <= 1e-15 * t.abs().max(1.0) => {
                    return Err(ContactError::StepLimit { time_s: t });
                }
                Verdict::TooLong | Verdict::Unfollowable { .. } => {
                    // The first refusal of a step trims it (the certificate's limit is
                    // usually near); later ones halve it, to reach a far smaller limit fast.
                    let cut = if first { 0.8 } else { 0.5 };
                    dt = cut * taken;
                    self.walk.stride = (cut * self.walk.stride).max(1e-6);
                    first = false;
                }
            }
        }
    }

    /// Conservative advancement over `[t0, t1]` until a pair's gap comes within `touch_m` of
    /// `level` (or crosses it).
    pub(super) fn advance(
        &mut self,
        motion: &Motion,
        t0_s: f64,
        t1_s: f64,
        level: f64,
        touch_m: f64,
        opts: &ContactOptions,
    ) -> Result<Stop, ContactError> {
        self.walk.steps = 0;
        self.walk.focus = None;
        self.walk.focus_limit_s = f64::INFINITY;
        self.walk.stride = 1.0;
        self.snapshot(motion, t0_s, level, opts, Coverage::Full, Slot::Now)?;
        loop {
            let t = self.walk.now.time_s;
            let limiting = self.walk.now.limiting();
            let mut stop = None;
            if let Some(p) = limiting
                && p.sat_m - level <= touch_m
            {
                stop = Some(Stop::Touch(p));
            }
            if stop.is_none() && t >= t1_s && self.walk.focus.is_none() {
                return Ok(Stop::End);
            }
            if let Some(s) = stop {
                if let Some(f) = self.walk.focus {
                    // Check the untracked pairs at this moment before trusting the contact.
                    self.snapshot(motion, t, f.level_m, opts, Coverage::Full, Slot::Next)?;
                    if !self.walk.focus_held(motion, &f, Slot::Next, opts) {
                        self.walk.abandon_focus(&f);
                        continue;
                    }
                }
                return Ok(s);
            }
            if self.walk.steps >= opts.max_steps {
                return Err(ContactError::StepLimit { time_s: t });
            }
            if self.walk.steps % 64 == 63 && opts.cancel.is_cancelled() {
                return Err(ContactError::Cancelled { time_s: t });
            }
            let mut dt = self.walk.budget(opts).min(t1_s - t);
            if self.walk.focus.is_none() && dt < t1_s - t {
                self.walk.try_focus(level, dt, t1_s, opts);
                dt = self.walk.budget(opts).min(t1_s - t);
            }
            let dt = self.step(motion, level, dt, t1_s, opts)?;
            self.walk.steps += 1;
            if let Some(p) = self.walk.next.limiting()
                && p.sat_m < level
            {
                // The bound was beaten (only by rounding): the crossing lies in this step.
                let stop = Stop::Crossed(p, t, t + dt);
                if let Some(f) = self.walk.focus {
                    let held = if self.walk.next.is_full() {
                        self.walk.focus_held(motion, &f, Slot::Next, opts)
                    } else {
                        self.snapshot(motion, t + dt, f.level_m, opts, Coverage::Full, Slot::Now)?;
                        self.walk.focus_held(motion, &f, Slot::Now, opts)
                    };
                    if !held {
                        self.walk.abandon_focus(&f);
                        continue;
                    }
                }
                return Ok(stop);
            }
            self.walk.land(motion, opts);
            if dt == 0.0 {
                return Err(ContactError::StepLimit { time_s: t });
            }
        }
    }
}
