//! The sectioned plan: the fastest schedule of at most K constant head speeds, joined by
//! time-optimal ramps under the same handle limits, which a drummer can play as K steady
//! tempi.
//!
//! # The family of schedules
//!
//! The span is cut at bounds b₀ < b₁ < … < b_K into stretches, and stretch k is given one head
//! speed vₖ, at most the constant-speed ceiling w(σ) (see `ceiling`) everywhere on it: held
//! there, every handle keeps both limits, rᵢvₖ ≤ V and |r′ᵢ|vₖ² ≤ A. The schedule is then the
//! reachability plan of the exact planner under the stepped cap x ≤ vₖ² on stretch k (see
//! `head_steps`), from rest to rest: where the cap steps up the head speeds up at once, at the
//! largest rate the handles allow, and where it steps down the head brakes just early enough
//! to pass the bound at the lower speed. So every ramp lies in the faster of its two stretches,
//! at speeds below that stretch's own, and it is time-optimal: the planner's forward pass takes
//! the largest admissible acceleration and its backward pass brakes at the last moment. Below
//! wₖ² every handle's rate at α = 0 is inside ±A, so a ramp always exists and is monotone.
//!
//! # Choosing the bounds and speeds
//!
//! The bounds are chosen among the stations of a lattice [`BOUND_STEP_M`] apart, and each
//! stretch's speed is its ceiling, the least w over it (the model time below only falls as a
//! speed rises). A dynamic programme over the lattice finds, for every
//! K ≤ [`MAX_SECTIONS`] at once, the bounds minimising the model time
//!
//!   Σₖ ∫ over stretch k of dσ / min(vₖ, √(2A·(σ − s₀)), √(2A·(s₁ − σ))),
//!
//! over n lattice cells. Each run of cells of one ceiling is one cell of the programme (a
//! bound inside a run can always move into the slower stretch at no loss; see [`Choices`]),
//! and the start of each last stretch is found by branch and bound over runs of starts, with
//! a bound that never passes over a start that could win, so the programme gives the plain
//! O(K·n²) programme's choice, bit for bit, in a small share of its time. The model leaves out the ramps between stretches and charges the ramps from
//! and to rest at A, the most any handle lets the head accelerate (the head is handle 0,
//! r₀ = 1, r′₀ = 0): every schedule of the family takes at least its model time, so the model
//! is a lower bound, and it adds up stretch by stretch, as the programme needs.
//!
//! # How far from optimal
//!
//! Let T be the time of the chosen bounds as planned, M their model time and T* the fastest
//! schedule of the family with at most K stretches and bounds anywhere. Moving each of T*'s
//! bounds to the next lattice station into its faster stretch keeps every speed under its
//! ceiling (the slower stretch grows by ground on which the faster speed was already allowed)
//! and costs at most `BOUND_STEP_M`·(1/v_slow − 1/v_fast) per bound, so
//!
//!   M − (K − 1)·`BOUND_STEP_M`·(1/w_min − 1/w_max) ≤ T* ≤ T,
//!
//! the left side being [`SectionedPlan::lower_bound_s`]: the rounded bounds are among the
//! programme's choices, and their model time, with each speed raised to its stretch's ceiling,
//! is at most T*'s model time plus the rounding's cost. The gap T − lower bound, which the plan
//! reports, is the ramps between stretches plus the lattice; on the contest route it is under
//! 1 % of T (see docs/tempo.md). Two limits of the claim: w is sampled at the
//! exact plan's stations (cut at every kink and corner, 2 cm apart or finer where a limit
//! binds), so a stretch's speed may exceed the true least ceiling between two stations by the
//! sampling error, in which case the planner, which checks both limits between its stations,
//! dips below it there; and the family puts each ramp inside the faster stretch, so a schedule
//! that starts a ramp while w is still below the next speed is not in it.

use super::ceiling::Ceiling;
use super::grid::BuiltGrid;
use super::head_steps::HeadSteps;
use super::range_min::RangeMin;
use super::{Binding, Stepped, TempoError, TempoLimits, TempoPlan, bad_limit, plan_stepped};
use crate::error::Role;
use crate::solve::perform::Performance;

/// The most sections a plan may have, and the most `auto` tries.
pub const MAX_SECTIONS: usize = 12;

/// `auto` takes the fewest sections whose plan is within this share of the exact plan's time.
pub const AUTO_WITHIN: f64 = 0.02;

/// The spacing of the lattice of candidate bounds, m of head travel.
pub const BOUND_STEP_M: f64 = 0.25;

/// How many sections to plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SectionCount {
    /// At most this many.
    AtMost(usize),
    /// The fewest (at most [`MAX_SECTIONS`]) within [`AUTO_WITHIN`] of the exact plan.
    Auto,
}

/// One section of a sectioned plan: a stretch of the route and the head speed held on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    /// Where the stretch starts and ends, head stations (route σ), m.
    pub from_station_m: f64,
    /// See `from_station_m`.
    pub to_station_m: f64,
    /// When the head passes them, s from the span's start.
    pub from_s: f64,
    /// See `from_s`.
    pub to_s: f64,
    /// The head speed held, m/s.
    pub head_speed_m_s: f64,
    /// When the head holds it, s (the ramps into and out of a faster section lie inside it);
    /// `None` if the section is too short to reach it.
    pub steady_s: Option<(f64, f64)>,
    /// What limits the speed: the handle at its speed or acceleration limit held at this
    /// speed, or the head's own cap.
    pub binding: Binding,
    /// Where that limit binds, head station, m.
    pub binding_station_m: f64,
}

/// A sectioned plan and what it is measured against.
#[derive(Clone, Debug, PartialEq)]
pub struct SectionedPlan {
    /// The sections, in route order.
    pub sections: Vec<Section>,
    /// The schedule they make, ramps and all: the plan to perform.
    pub plan: TempoPlan,
    /// The model time of the chosen bounds (see the module doc), s.
    pub model_time_s: f64,
    /// No schedule of at most this many sections of the family is faster, s.
    pub lower_bound_s: f64,
}

impl SectionedPlan {
    /// The planned duration, s.
    pub fn time_s(&self) -> f64 {
        self.plan.time_s
    }
}

/// The head speed `v` m/s as beats per minute of a carrier stepping `stride_m` a beat.
pub fn beats_per_minute(head_speed_m_s: f64, stride_m: f64) -> f64 {
    60.0 * head_speed_m_s / stride_m
}

/// Check the drum's settings: a positive finite stride and at least one beat a bar.
pub fn check_beats(stride_m: f64, beats_per_bar: u32) -> Result<(), TempoError> {
    if !(stride_m.is_finite() && stride_m > 0.0) {
        return Err(bad_limit(
            Role::Stride,
            format!("must be a positive number of metres, got {stride_m}"),
        ));
    }
    if beats_per_bar == 0 {
        return Err(bad_limit(
            Role::BeatsPerBar,
            "must be at least 1, got 0".into(),
        ));
    }
    Ok(())
}

/// The bounds of the best choice of at most `k` stretches on a lattice, by dynamic
/// programming, for every k up to a most: model times and bounds (cell indices).
///
/// A bound is only ever worth placing where the ceiling changes: inside a run of cells of one
/// ceiling, moving a bound one cell into the slower stretch keeps both speeds (the faster
/// stretch's least ceiling is no lower, the slower one loses a cell) and runs that cell
/// faster, and a bound between equal speeds can go. So each run of equal ceilings is one cell
/// of the programme, with the same least model time for at most k stretches; on a coil, where
/// the handles' speed limit sets the ceiling, a run is hundreds of cells.
struct Choices {
    /// `model[k - 1]`: the least model time with exactly k stretches over the runs (∞ where
    /// fewer runs).
    model: Vec<f64>,
    /// `from[k - 1][j]`: where the last of k stretches ending at run bound j starts.
    from: Vec<Vec<usize>>,
    /// Each run bound's lattice bound.
    cell_of: Vec<usize>,
}

/// ∫ max(1/v, 1/√(2·A·u)) du over [u1, u2]: the least time to cover distances u1 to u2 from a
/// rest end, capped at `v`, with the head's acceleration at most A = `accel`.
fn from_rest_time(u1: f64, u2: f64, v: f64, accel: f64) -> f64 {
    if u2 <= u1 {
        return 0.0;
    }
    let ramp_m = v * v / (2.0 * accel);
    let mut t = 0.0;
    if u1 < ramp_m {
        t += (2.0 * u2.min(ramp_m) / accel).sqrt() - (2.0 * u1 / accel).sqrt();
    }
    if u2 > ramp_m {
        t += (u2 - u1.max(ramp_m)) / v;
    }
    t
}

/// The model time of a stretch from `a` to `b` at `v` m/s on a span `span_m` started and
/// ended at rest (when `from_rest`) with the head's acceleration at most `accel`: the time
/// at min(v, √(2A·(σ − s₀)), √(2A·(s₁ − σ))), which no schedule capped at v beats.
fn stretch_time(a: f64, b: f64, v: f64, span_m: (f64, f64), accel: f64, from_rest: bool) -> f64 {
    if !from_rest || !accel.is_finite() {
        return (b - a) / v;
    }
    let (s0, s1) = span_m;
    let mid = 0.5 * (s0 + s1);
    // Before the middle the start's ramp is the lower, after it the end's.
    let left = from_rest_time(a - s0, b.min(mid) - s0, v, accel);
    let right = from_rest_time(s1 - b, s1 - a.max(mid), v, accel);
    left + right
}

impl Choices {
    /// The choices on `ceiling` for every k ≤ `most`, with rest ramps at `accel` where
    /// `from_rest`.
    fn of(ceiling: &Ceiling, most: usize, accel: f64, from_rest: bool) -> Self {
        let cells = ceiling.cells();
        let cell_of: Vec<usize> = (0..=cells)
            .filter(|&c| c == 0 || c == cells || ceiling.speed_m_s[c - 1] != ceiling.speed_m_s[c])
            .collect();
        let n = cell_of.len() - 1;
        let b: &Vec<f64> = &cell_of.iter().map(|&c| ceiling.bounds_m[c]).collect();
        let w: &Vec<f64> = &cell_of[..n].iter().map(|&c| ceiling.speed_m_s[c]).collect();
        let span_m = (b[0], b[n]);
        // best[j]: the least time over cells 0..j with the stretches so far.
        let mut best = vec![f64::INFINITY; n + 1];
        best[0] = 0.0;
        let mut model = Vec::with_capacity(most);
        let mut from = Vec::with_capacity(most);
        // ahead[j]: the least ceiling over cells 0..j, the speed of one stretch to bound j.
        let mut ahead = vec![f64::INFINITY; n + 1];
        for c in 0..n {
            ahead[c + 1] = ahead[c].min(w[c]);
        }
        let ceilings = RangeMin::new(w);
        // s/m at the fastest ceiling.
        let pace = 1.0 / w.iter().copied().fold(0.0, f64::max);
        for level in 0..most {
            let mut next = vec![f64::INFINITY; n + 1];
            let mut start = vec![0; n + 1];
            // What a start i saves by starting at b[i] rather than at the span's start, at
            // the fastest ceiling: see `last_stretch`.
            let ahead_of: Vec<f64> = best.iter().zip(b).map(|(t, x)| t - x * pace).collect();
            let times = RangeMin::new(&ahead_of);
            // The runs of starts still to search, one buffer for every bound.
            let mut pending = Vec::new();
            for j in 1..=n {
                (next[j], start[j]) = if level == 0 {
                    // One stretch starts at the span's start, at its least ceiling.
                    let v = ahead[j];
                    if v > 0.0 {
                        (stretch_time(b[0], b[j], v, span_m, accel, from_rest), 0)
                    } else {
                        (f64::INFINITY, 0)
                    }
                } else {
                    let stretch =
                        |i: usize, v: f64| stretch_time(b[i], b[j], v, span_m, accel, from_rest);
                    let runs = Runs {
                        best: &best,
                        w,
                        b,
                        pace,
                        ceilings: &ceilings,
                        times: &times,
                    };
                    runs.last_stretch(j, start[j - 1], &mut pending, stretch)
                };
            }
            model.push(next[n]);
            from.push(start);
            best = next;
        }
        Self {
            model,
            from,
            cell_of,
        }
    }

    /// The lattice bounds of the best choice of exactly `k` stretches, first to last.
    fn bounds(&self, k: usize) -> Vec<usize> {
        let mut j = self.cell_of.len() - 1;
        let mut out = vec![self.cell_of[j]];
        for level in (0..k).rev() {
            j = self.from[level][j];
            out.push(self.cell_of[j]);
        }
        out.reverse();
        out
    }
}

/// What the branch and bound of [`Runs::last_stretch`] reads: the last level's times `best`
/// at each bound `b`, the ceilings `w`, the pace 1/max w, and the least of the ceilings and of
/// `best[i] − pace·b[i]` over any run of starts `i`.
struct Runs<'a> {
    best: &'a [f64],
    w: &'a [f64],
    b: &'a [f64],
    pace: f64,
    ceilings: &'a RangeMin,
    times: &'a RangeMin,
}

impl Runs<'_> {
    /// The least time to bound `j` with one more stretch after the last level, and where that
    /// stretch starts (the latest start of the least time), by branch and bound over runs of
    /// starts. A start `i` in `lo..=hi` takes `best[i] + S(i..j, vᵢ)`, and the stretch from
    /// `i` covers `b[hi] − b[i]` more than the one from `hi` at a speed no higher than that
    /// one's nor than the fastest ceiling, so it takes at least
    ///
    /// ```text
    /// (best[i] − pace·b[i]) + pace·b[hi] + S(hi..j, v_hi),
    /// ```
    ///
    /// whose least over the run bounds them all. `hint`, the start that served the bound
    /// before, is tried first. `stretch(i, v)` is the model time of the stretch from i to j
    /// at v; `runs` is storage for the runs still to search.
    fn last_stretch(
        &self,
        j: usize,
        hint: usize,
        runs: &mut Vec<(usize, usize)>,
        stretch: impl Fn(usize, f64) -> f64,
    ) -> (f64, usize) {
        /// Runs this short are scanned start by start.
        const SCAN: usize = 16;
        let (best, w) = (self.best, self.w);
        let better =
            |t: f64, i: usize, found: (f64, usize)| t < found.0 || (t == found.0 && i > found.1);
        let mut found = (f64::INFINITY, 0);
        if hint < j && best[hint].is_finite() {
            let v = self.ceilings.least(hint, j);
            if v > 0.0 {
                found = (best[hint] + stretch(hint, v), hint);
            }
        }
        runs.clear();
        runs.push((0, j - 1));
        while let Some((lo, hi)) = runs.pop() {
            let v_hi = self.ceilings.least(hi, j);
            if v_hi.is_nan() || v_hi <= 0.0 {
                // Every start up to hi has a cell it cannot cross.
                continue;
            }
            // The margin covers rounding, so no start that could win is passed over.
            let lower = self.times.least(lo, hi + 1) + self.pace * self.b[hi] + stretch(hi, v_hi);
            if lower > found.0 * (1.0 + 1e-9) {
                continue;
            }
            if hi - lo < SCAN {
                let mut v = v_hi;
                for i in (lo..=hi).rev() {
                    v = v.min(w[i]);
                    if v.is_nan() || v <= 0.0 {
                        break;
                    }
                    if best[i].is_finite() {
                        let t = best[i] + stretch(i, v);
                        if better(t, i, found) {
                            found = (t, i);
                        }
                    }
                }
            } else {
                let mid = lo + (hi - lo) / 2;
                // The later starts first.
                runs.push((lo, mid));
                runs.push((mid + 1, hi));
            }
        }
        found
    }
}

/// The exact plan of `p` under `limits`, and its sectioned plan with `count` sections.
pub fn plan_sections(
    p: &Performance,
    limits: &TempoLimits,
    station_step_m: f64,
    count: SectionCount,
) -> Result<(TempoPlan, SectionedPlan), TempoError> {
    if let SectionCount::AtMost(k) = count
        && !(1..=MAX_SECTIONS).contains(&k)
    {
        return Err(bad_limit(
            Role::Sections,
            format!("must be a whole number from 1 to {MAX_SECTIONS} or \"auto\", got {k}"),
        ));
    }
    let (exact, intervals, built) = plan_stepped(p, limits, station_step_m, None, true)?;
    let built = built.expect("the exact plan keeps its grid when asked");
    let ceiling = Ceiling::of(&intervals, exact.span_m, BOUND_STEP_M);
    drop(intervals);
    let most = match count {
        SectionCount::AtMost(k) => k,
        SectionCount::Auto => MAX_SECTIONS,
    };
    let accel = limits.max_handle_accel_m_s2;
    let choices = Choices::of(&ceiling, most, accel, limits.from_rest);
    let (w_min, w_max) = ceiling
        .speed_m_s
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(lo, hi), &w| {
            (lo.min(w), hi.max(w))
        });
    let lattice = 1.0 / w_min - 1.0 / w_max;
    // The least model time with at most k stretches, and the k that reaches it.
    let at_most = |k: usize| {
        (1..=k.min(choices.model.len()))
            .map(|j| (choices.model[j - 1], j))
            .fold((f64::INFINITY, 1), |a, b| if b.0 < a.0 { b } else { a })
    };
    let planned = |k: usize| -> Result<SectionedPlan, TempoError> {
        let (model, exactly) = at_most(k);
        let cells = choices.bounds(exactly);
        let lower = model - (k - 1) as f64 * BOUND_STEP_M * lattice;
        sectioned(
            p,
            limits,
            station_step_m,
            &exact,
            &built,
            &ceiling,
            &cells,
            model,
            lower,
        )
    };
    let chosen = match count {
        SectionCount::AtMost(k) => planned(k)?,
        SectionCount::Auto => {
            let goal = exact.time_s * (1.0 + AUTO_WITHIN);
            let mut found = None;
            let mut tried = 0;
            for k in 1..=MAX_SECTIONS {
                // A k whose lower bound misses the goal cannot meet it, and a k whose best
                // choice has no more stretches than the last one tried is that one.
                let (model, exactly) = at_most(k);
                let lower = model - (k - 1) as f64 * BOUND_STEP_M * lattice;
                if k < MAX_SECTIONS && (lower > goal || exactly == tried) {
                    continue;
                }
                tried = exactly;
                let plan = planned(k)?;
                let done = plan.time_s() <= goal || k == MAX_SECTIONS;
                found = Some(plan);
                if done {
                    break;
                }
            }
            found.expect("the last k is always planned")
        }
    };
    Ok((exact, chosen))
}

/// The sectioned plan with stretches between the lattice's `cells` bounds.
#[allow(clippy::too_many_arguments)]
fn sectioned(
    p: &Performance,
    limits: &TempoLimits,
    station_step_m: f64,
    exact: &TempoPlan,
    built: &BuiltGrid,
    ceiling: &Ceiling,
    cells: &[usize],
    model_time_s: f64,
    lower_bound_s: f64,
) -> Result<SectionedPlan, TempoError> {
    let bounds_m: Vec<f64> = cells.iter().map(|&c| ceiling.bounds_m[c]).collect();
    let least: Vec<(f64, usize)> = cells
        .windows(2)
        .map(|w| ceiling.least(w[0], w[1]))
        .collect();
    let steps = HeadSteps::new(bounds_m.clone(), least.iter().map(|l| l.0).collect());
    let (mut plan, _, _) = plan_stepped(
        p,
        limits,
        station_step_m,
        Some(Stepped {
            steps: &steps,
            constant_head_speed_m_s: exact.constant_head_speed_m_s,
            built,
        }),
        false,
    )?;
    // Its own intervals' envelope has the steps in it: the route's is the exact plan's.
    plan.envelope_time_s = exact.envelope_time_s;
    let sections = bounds_m
        .windows(2)
        .zip(&least)
        .map(|(b, &(v, cell))| {
            let (from_s, _) = plan.at_station(b[0]);
            let (to_s, _) = plan.at_station(b[1]);
            let (binding, binding_station_m) = ceiling.binding[cell];
            Section {
                from_station_m: b[0],
                to_station_m: b[1],
                from_s,
                to_s,
                head_speed_m_s: v,
                steady_s: steady(&plan, b[0], b[1], v),
                binding,
                binding_station_m,
            }
        })
        .collect();
    Ok(SectionedPlan {
        sections,
        plan,
        model_time_s,
        lower_bound_s,
    })
}

/// When the plan holds `v` between stations `from_m` and `to_m`: from its first station there
/// at `v` (to 1e-9) to its last.
fn steady(plan: &TempoPlan, from_m: f64, to_m: f64, v: f64) -> Option<(f64, f64)> {
    let held = |s: &&super::TempoStation| {
        s.station_m >= from_m && s.station_m <= to_m && s.head_speed_m_s >= v * (1.0 - 1e-9)
    };
    let first = plan.stations.iter().find(held)?;
    let last = plan.stations.iter().rev().find(held)?;
    Some((first.time_s, last.time_s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::{Formation, ratio_slopes};
    use crate::error::Subject;
    use crate::solve::tempo::STATION_STEP_M;
    use crate::solve::tempo::tests::{bend, limits, straight};

    /// The least constant-speed ceiling over `p`'s span by a direct search: every handle's
    /// exact ratio and slope on a 1 mm grid.
    fn direct_ceiling(p: &Performance, span: (f64, f64), v: f64, a: f64) -> f64 {
        let mut f = Formation::new(&p.dragon);
        let mut slopes = vec![0.0; p.dragon.handles()];
        let n = ((span.1 - span.0) / 0.001).ceil() as usize;
        let mut least = f64::INFINITY;
        for k in 0..=n {
            let station = span.0 + (span.1 - span.0) * k as f64 / n as f64;
            f.place(&p.route, &p.dragon, station).expect("placed");
            ratio_slopes(&p.route, f.handles(), None, &mut slopes);
            for (h, s) in f.handles().iter().zip(&slopes) {
                least = least.min(v / h.speed_ratio.abs());
                if s.abs() > 0.0 {
                    least = least.min((a / s.abs()).sqrt());
                }
            }
        }
        least
    }

    /// One section is the best constant speed that honours both limits, as a direct search
    /// finds it, reached from rest and left to rest at the head's limit.
    #[test]
    fn one_section_is_the_best_constant_speed() {
        let p = bend();
        let l = limits(2.0, 0.5);
        let (exact, one) =
            plan_sections(&p, &l, STATION_STEP_M, SectionCount::AtMost(1)).expect("a plan");
        assert_eq!(one.sections.len(), 1);
        let v = one.sections[0].head_speed_m_s;
        let direct = direct_ceiling(&p, exact.span_m, 2.0, 0.5);
        eprintln!("one section {v} m/s, direct search {direct} m/s");
        assert!((v - direct).abs() <= 1e-6 * direct, "{v} against {direct}");
        // The route starts and ends on straights, where the head's own limit sets the ramps.
        let len = exact.span_m.1 - exact.span_m.0;
        let trapezoid = len / v + v / 0.5;
        assert!(
            (one.time_s() - trapezoid).abs() <= 1e-4 * trapezoid,
            "{} s against {trapezoid} s",
            one.time_s()
        );
        assert!(one.lower_bound_s <= one.time_s());
    }

    /// More sections never take longer, and none is faster than the exact plan.
    #[test]
    fn more_sections_are_never_slower_nor_faster_than_exact() {
        let p = bend();
        let l = limits(2.0, 0.5);
        let mut last = f64::INFINITY;
        for k in 1..=4 {
            let (exact, s) =
                plan_sections(&p, &l, STATION_STEP_M, SectionCount::AtMost(k)).expect("a plan");
            eprintln!(
                "{k} sections: {} s (model {} s, bound {} s), exact {} s",
                s.time_s(),
                s.model_time_s,
                s.lower_bound_s,
                exact.time_s
            );
            assert!(s.sections.len() <= k);
            assert!(s.time_s() >= exact.time_s * (1.0 - 1e-9));
            assert!(
                s.time_s() <= last * (1.0 + 1e-9),
                "{k}: {} s after {last} s",
                s.time_s()
            );
            assert!(s.lower_bound_s <= s.time_s() * (1.0 + 1e-9));
            last = s.time_s();
            // The sections tile the span and the plan holds each one's speed somewhere.
            assert_eq!(s.sections[0].from_station_m, exact.span_m.0);
            assert_eq!(
                s.sections.last().expect("a section").to_station_m,
                exact.span_m.1
            );
            for w in s.sections.windows(2) {
                assert_eq!(w[0].to_station_m, w[1].from_station_m);
            }
        }
    }

    /// On a straight every station allows V: one section, held between two ramps at A.
    #[test]
    fn a_straight_needs_one_section() {
        let p = straight();
        let (_, s) =
            plan_sections(&p, &limits(2.0, 0.5), 0.05, SectionCount::Auto).expect("a plan");
        assert_eq!(s.sections.len(), 1);
        assert!((s.sections[0].head_speed_m_s - 2.0).abs() < 1e-12);
        assert_eq!(s.sections[0].binding.limit_name(), "handle_speed");
        let (from, to) = s.sections[0].steady_s.expect("held");
        eprintln!("steady from {from} s to {to} s of {} s", s.time_s());
        // The first and last stations at full speed, 2.5 cm (12.5 ms) from the ramps' ends.
        assert!((from - 4.0).abs() < 0.02 && (to - (s.time_s() - 4.0)).abs() < 0.02);
    }

    #[test]
    fn bad_counts_and_strides_name_their_quantity() {
        let role = |e: TempoError| match e {
            TempoError::Limit(e) => {
                assert_eq!(e.quantity.subject, Subject::Tempo);
                e.quantity.role
            }
            other => panic!("{other:?}"),
        };
        for k in [0, MAX_SECTIONS + 1] {
            let e = plan_sections(
                &straight(),
                &limits(2.0, 0.5),
                0.05,
                SectionCount::AtMost(k),
            )
            .expect_err("refused");
            assert_eq!(role(e), Role::Sections);
        }
        for stride in [0.0, -0.7, f64::NAN, f64::INFINITY] {
            assert_eq!(
                role(check_beats(stride, 4).expect_err("refused")),
                Role::Stride
            );
        }
        assert_eq!(
            role(check_beats(0.7, 0).expect_err("refused")),
            Role::BeatsPerBar
        );
        assert!(check_beats(0.7, 4).is_ok());
    }

    #[test]
    fn a_model_stretch_is_a_trapezoid_or_a_triangle() {
        let close = |a: f64, b: f64| assert!((a - b).abs() < 1e-12, "{a} against {b}");
        let span = (0.0, 10.0);
        // Cruise, ramps at 0.5 m/s² to 2 m/s over 4 m, or a triangle on a short span.
        close(stretch_time(0.0, 10.0, 2.0, span, 0.5, false), 5.0);
        close(stretch_time(0.0, 10.0, 2.0, span, 0.5, true), 9.0);
        close(stretch_time(0.0, 2.0, 2.0, (0.0, 2.0), 0.5, true), 4.0);
        close(stretch_time(0.0, 10.0, 2.0, span, f64::INFINITY, true), 5.0);
        // Cut anywhere, the pieces add up to the whole.
        for cut in [0.5, 3.0, 4.0, 5.0, 7.25, 9.9] {
            close(
                stretch_time(0.0, cut, 2.0, span, 0.5, true)
                    + stretch_time(cut, 10.0, 2.0, span, 0.5, true),
                9.0,
            );
        }
        close(stretch_time(4.0, 6.0, 2.0, span, 0.5, true), 1.0);
    }

    /// The programme's model times against every choice of bounds, on small ceilings with
    /// dips, plateaus, a zero and both rest models: its pruning and its threads pass over no
    /// better choice.
    #[test]
    fn the_programme_finds_the_best_bounds_of_every_count() {
        let mut next = crate::testutil::uniform(0x9e37_79b9_7f4a_7c15_u64);
        for case in 0..300 {
            let n = 3 + case % 12;
            let mut bounds_m = vec![0.0];
            for _ in 0..n {
                let last = *bounds_m.last().unwrap();
                bounds_m.push(last + 0.25 + 3.0 * next());
            }
            let speed_m_s: Vec<f64> = (0..n)
                .map(|_| match (next() * 4.0) as u32 {
                    0 => 0.4,
                    1 => 2.0,
                    _ => 0.3 + 1.7 * next(),
                })
                .collect();
            let ceiling = Ceiling {
                binding: vec![(Binding::HeadSpeed, 0.0); n],
                bounds_m,
                speed_m_s,
            };
            let (accel, from_rest) = if case % 2 == 0 {
                (0.5, true)
            } else {
                (0.5, false)
            };
            let most = 5.min(n);
            let choices = Choices::of(&ceiling, most, accel, from_rest);
            let b = &ceiling.bounds_m;
            let span = (b[0], b[n]);
            // Every set of k − 1 inner bounds among the n − 1 cell bounds; the programme
            // answers for at most k stretches (each run of equal ceilings is one of its
            // cells), and its bounds give its time.
            let mut at_most = f64::INFINITY;
            for k in 1..=most {
                for mask in 0u32..(1 << (n - 1)) {
                    if mask.count_ones() as usize != k - 1 {
                        continue;
                    }
                    let mut cuts = vec![0];
                    cuts.extend((1..n).filter(|c| mask & (1 << (c - 1)) != 0));
                    cuts.push(n);
                    let t: f64 = cuts
                        .windows(2)
                        .map(|w| {
                            let v = ceiling.least(w[0], w[1]).0;
                            stretch_time(b[w[0]], b[w[1]], v, span, accel, from_rest)
                        })
                        .sum();
                    at_most = at_most.min(t);
                }
                let (found, exactly) = (1..=k)
                    .map(|j| (choices.model[j - 1], j))
                    .fold((f64::INFINITY, 1), |a, b| if b.0 < a.0 { b } else { a });
                assert!(
                    (found - at_most).abs() <= 1e-12 * at_most,
                    "case {case}, {k} stretches: {found} against {at_most}"
                );
                let cells = choices.bounds(exactly);
                let t: f64 = cells
                    .windows(2)
                    .map(|w| {
                        let v = ceiling.least(w[0], w[1]).0;
                        stretch_time(b[w[0]], b[w[1]], v, span, accel, from_rest)
                    })
                    .sum();
                assert!(
                    (t - found).abs() <= 1e-12 * found,
                    "case {case}, {k}: {t} against {found}"
                );
            }
        }
    }

    /// On long ceilings without plateaus, the branch and bound gives the model times and the
    /// last stretch's start of the plain programme over every start.
    #[test]
    fn the_branch_and_bound_is_the_plain_programme() {
        let mut next = crate::testutil::uniform(0x2545_f491_4f6c_dd1d_u64);
        for (n, from_rest) in [(700, true), (1100, false)] {
            let bounds_m: Vec<f64> = (0..=n).map(|c| 0.25 * c as f64).collect();
            // A slow coil-like drift with sharp dips.
            let speed_m_s: Vec<f64> = (0..n)
                .map(|c| {
                    if next() < 0.01 {
                        0.4 + next()
                    } else {
                        2.0 - 0.5 * c as f64 / n as f64
                    }
                })
                .collect();
            let ceiling = Ceiling {
                binding: vec![(Binding::HeadSpeed, 0.0); n],
                bounds_m,
                speed_m_s,
            };
            let most = 6;
            let choices = Choices::of(&ceiling, most, 0.5, from_rest);
            let (b, w) = (&ceiling.bounds_m, &ceiling.speed_m_s);
            let span = (b[0], b[n]);
            let mut best = vec![f64::INFINITY; n + 1];
            best[0] = 0.0;
            for level in 0..most {
                let mut plain = vec![f64::INFINITY; n + 1];
                let mut from = vec![0; n + 1];
                for j in 1..=n {
                    let mut v = f64::INFINITY;
                    for i in (0..j).rev() {
                        v = v.min(w[i]);
                        let t = best[i] + stretch_time(b[i], b[j], v, span, 0.5, from_rest);
                        if t < plain[j] {
                            (plain[j], from[j]) = (t, i);
                        }
                    }
                }
                assert_eq!(choices.model[level], plain[n], "{n} cells, level {level}");
                assert_eq!(choices.from[level][n], from[n], "{n} cells, level {level}");
                best = plain;
            }
        }
    }
}
