//! One moment of the walk. A snapshot places the benches (all of them, or the first few in a
//! focused stretch), records each outline and its rigid motion, the point-speed bounds and
//! broad-phase growths that keep the far pairs safe, and the near pairs: for each, the gap its
//! budget rests on and how fast that gap can fall. The smallest budget bounds the next step.
//!
//! Taking a snapshot is four named steps: place the benches ([`Sampler::place`]), record
//! their outlines and motions ([`Snapshot::record_benches`]), bound their speeds and grow
//! their broad-phase bounds ([`Snapshot::grow_bounds`]), and keep the near pairs among the
//! candidates ([`Snapshot::sift_pairs`]).

use crate::chain::{Dragon, Formation, Handle, Motion, PlaceError};
use crate::collide::{BroadPhase, Separation, cross_axis_gap_m, sat_axis_gaps_m, separation};
use crate::geometry::Rect;
use crate::route::Route;

/// The least share of a gap's rate bound its predicted rate may fall to (see
/// [`NearPair::predicted_s`]).
const PREDICTED_SHARE: f64 = 0.1;

use super::ContactOptions;
use super::ContactSearch;
use super::bounds::{
    BenchMotion, axis_gap_rates, axis_rate_bounds, closing_rate_bound, common_frame_bounds,
};
use super::certify::{HandleStates, NearList, StepEnd};
use super::walk::{Skip, Slot};

/// A pair of benches close enough to limit the walk's step.
#[derive(Clone, Copy, Debug)]
pub(super) struct NearPair {
    pub(super) i: u32,
    pub(super) j: u32,
    /// The separating-axis gap.
    pub(super) sat_m: f64,
    /// The gap the budget rests on: that of one separating axis, or `sat_m` for the distance
    /// bound.
    pub(super) gap_m: f64,
    /// How fast `gap_m` can fall.
    pub(super) rate: f64,
    /// How long the pair's gaps are predicted to stay above the level, from their exact
    /// rates of change (at least the budget the bound `rate` gives): what steps are
    /// proposed from, never what certifies them.
    pub(super) predicted_s: f64,
}

/// Which benches a snapshot places and which pairs it looks at.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) enum Coverage {
    /// Every bench, and every pair the broad phase finds near (less the skipped ones).
    #[default]
    Full,
    /// Only the first `benches` benches of a focused stretch, and only the pairs tracked from
    /// the walk's other snapshot.
    Focused {
        /// How many benches are placed.
        benches: usize,
    },
}

/// Everything known about one moment of the walk.
#[derive(Clone, Debug, Default)]
pub(super) struct Snapshot {
    pub(super) time_s: f64,
    /// What was placed and searched: everything, or a focused stretch's first benches.
    pub(super) coverage: Coverage,
    pub(super) rects: Vec<Rect>,
    pub(super) motions: Vec<BenchMotion>,
    /// Each placed handle as the step certificate reads it.
    pub(super) handles: HandleStates,
    /// Point-speed bounds in the fitted common frame (see [`common_frame_bounds`]).
    pub(super) speed_bounds: Vec<f64>,
    pub(super) pairs: Vec<NearPair>,
    /// The reference speed bound: benches slower than this get half the margin of growth in
    /// the broad phase, faster ones proportionally more.
    pub(super) p_ref: f64,
    /// No pair the broad phase left out can reach the level sooner than this (at rates up to
    /// the safety factor times the speed bounds).
    pub(super) far_s: f64,
    /// Broad-phase growth of each bench's bounds.
    pub(super) grow_m: Vec<f64>,
    /// The pair with the smallest separating-axis gap.
    pub(super) limiting: Option<NearPair>,
    /// The smallest budget of any pair, at the level the snapshot was taken for.
    pub(super) min_budget_s: f64,
}

impl Snapshot {
    /// The near pair with the smallest gap.
    pub(super) fn limiting(&self) -> Option<NearPair> {
        self.limiting
    }

    /// Whether every bench was placed and the broad phase run.
    pub(super) fn is_full(&self) -> bool {
        self.coverage == Coverage::Full
    }

    /// This moment as the step certificate reads it, for the first `benches` benches.
    pub(super) fn step_end(&self) -> StepEnd<'_> {
        self.handles.step_end(
            self.time_s,
            &self.rects,
            self.is_full().then_some(NearList {
                pairs: &self.pairs,
                grow_m: &self.grow_m,
            }),
        )
    }

    /// Step 2: the route station and tangent of each of `handles`, and the outline and rigid
    /// motion of each bench between consecutive ones (at least one).
    fn record_benches(
        &mut self,
        route: &Route,
        dragon: &Dragon,
        handles: &[Handle],
        head_speed_m_s: f64,
    ) {
        self.rects.clear();
        self.motions.clear();
        self.handles.record(route, dragon, handles);
        for bench in 0..handles.len() - 1 {
            let r = dragon.outline(bench, handles[bench].position, handles[bench + 1].position);
            self.rects.push(r);
            self.motions.push(BenchMotion::of(
                &handles[bench],
                &handles[bench + 1],
                &r,
                head_speed_m_s,
            ));
        }
    }

    /// Step 3: the speed bounds in the common frame, the reference bound P_ref, the far
    /// horizon and each bench's broad-phase growth (see the `bounds` module doc).
    fn grow_bounds(&mut self, level_m: f64, opts: &ContactOptions, scratch: &mut Vec<f64>) {
        common_frame_bounds(&self.motions, &mut self.speed_bounds);
        let p_ref = reference_speed_bound(&self.speed_bounds, scratch);
        let k = opts.safety;
        self.p_ref = p_ref;
        self.far_s = opts.margin_m / (2.0 * k * p_ref);
        self.grow_m.clear();
        let (far_s, lift) = (self.far_s, 0.5 * level_m.max(0.0));
        self.grow_m.extend(
            self.speed_bounds
                .iter()
                .map(|&p| k * far_s * p.max(p_ref) + lift),
        );
    }

    /// Step 4: keep the near pairs among the candidates (those the broad phase finds, for a
    /// full snapshot; the `tracked` pairs, for a focused one), leaving out the `skips`, and
    /// note the limiting pair and the smallest budget.
    fn sift_pairs(
        &mut self,
        tracked: &[NearPair],
        skips: &[Skip],
        broad: &mut BroadPhase,
        level_m: f64,
        opts: &ContactOptions,
    ) {
        let time_s = self.time_s;
        let skipped = |i: usize, j: usize| {
            skips
                .iter()
                .any(|k| time_s < k.until_s && (k.i as usize, k.j as usize) == (i, j))
        };
        let mut pairs = std::mem::take(&mut self.pairs);
        pairs.clear();
        let mut sieve = Sieve::new(self, &mut pairs, level_m, opts);
        match self.coverage {
            Coverage::Full => {
                broad.for_each_pair_grown(&self.rects, &self.grow_m, opts.pairs, |i, j| {
                    if !skipped(i, j) {
                        sieve.offer(i, j)
                    }
                });
            }
            Coverage::Focused { .. } => {
                for p in tracked {
                    if !skipped(p.i as usize, p.j as usize) {
                        sieve.offer(p.i as usize, p.j as usize);
                    }
                }
            }
        }
        (self.limiting, self.min_budget_s) = (sieve.limiting, sieve.min_budget_s);
        self.pairs = pairs;
    }
}

/// The 80th percentile of the speed bounds (at least 1e-12), which sets the far-pair horizon;
/// the few faster benches get a wider broad-phase growth instead of shortening every step.
fn reference_speed_bound(speed_bounds: &[f64], scratch: &mut Vec<f64>) -> f64 {
    scratch.clear();
    scratch.extend_from_slice(speed_bounds);
    let nth = (scratch.len() * 4 / 5).min(scratch.len().saturating_sub(1));
    if scratch.is_empty() {
        1e-12
    } else {
        *scratch.select_nth_unstable_by(nth, f64::total_cmp).1
    }
    .max(1e-12)
}

/// Judges the candidate pairs of one snapshot: drops those as safe as the far pairs, keeps the
/// rest with the gap and rate bound that give each the longest budget.
struct Sieve<'a> {
    rects: &'a [Rect],
    motions: &'a [BenchMotion],
    speed_bounds: &'a [f64],
    /// The broad-phase growths, for a full snapshot; a focused one keeps every tracked pair.
    grow_m: Option<&'a [f64]>,
    level_m: f64,
    /// The longest possible step, times the safety factor.
    horizon_s: f64,
    inv_k: f64,
    pairs: &'a mut Vec<NearPair>,
    limiting: Option<NearPair>,
    min_budget_s: f64,
}

impl<'a> Sieve<'a> {
    fn new(
        snap: &'a Snapshot,
        pairs: &'a mut Vec<NearPair>,
        level_m: f64,
        opts: &ContactOptions,
    ) -> Self {
        Self {
            rects: &snap.rects,
            motions: &snap.motions,
            speed_bounds: &snap.speed_bounds,
            grow_m: match snap.coverage {
                Coverage::Full => Some(&snap.grow_m),
                Coverage::Focused { .. } => None,
            },
            level_m,
            // A pair whose gap lasts longer than the longest possible step even at the crude
            // rate P_i + P_j cannot limit the step: skip its exact rate.
            horizon_s: opts.safety * snap.far_s.min(opts.max_step_s),
            inv_k: 1.0 / opts.safety,
            pairs,
            limiting: None,
            min_budget_s: f64::INFINITY,
        }
    }

    /// Keep benches `i < j` if they are near, and note whether they limit the step.
    #[inline]
    fn offer(&mut self, i: usize, j: usize) {
        let (ra, rb) = (&self.rects[i], &self.rects[j]);
        // A pair whose gap already exceeds the two growths is as safe as one the broad
        // phase left out (the far bound covers it); one cross-axis gap, far cheaper than
        // the full test, usually shows it for benches on the next turn but one.
        let far_m = match self.grow_m {
            Some(grow) => grow[i] + grow[j],
            None => f64::INFINITY,
        };
        // Both gaps are computed and compared once: which pairs pass is hard to predict.
        if cross_axis_gap_m(ra, rb).max(cross_axis_gap_m(rb, ra)) > far_m {
            return;
        }
        let gaps = sat_axis_gaps_m(ra, rb);
        let sat_m = gaps[0].max(gaps[1]).max(gaps[2].max(gaps[3]));
        if sat_m > far_m {
            return;
        }
        let (gap_m, rate, axes) = self.longest_budget(i, j, sat_m, &gaps);
        let level_m = self.level_m;
        let rate = rate.max(1e-12);
        let mut predicted_s = (gap_m - level_m) * self.inv_k / rate;
        if let Some(axes) = axes {
            let exact = axis_gap_rates(
                &self.motions[i],
                &self.rects[i],
                &self.motions[j],
                &self.rects[j],
            );
            for k in 0..4 {
                // A gap closing far slower than its bound is predicted from its own rate,
                // though never from less than a share of the bound: it may yet speed up.
                let r = (-exact[k]).max(PREDICTED_SHARE * axes[k]).max(1e-12);
                predicted_s = predicted_s.max((gaps[k] - level_m) * self.inv_k / r);
            }
        }
        let p = NearPair {
            i: i as u32,
            j: j as u32,
            sat_m,
            gap_m,
            rate,
            predicted_s,
        };
        self.min_budget_s = self.min_budget_s.min(predicted_s);
        if self.limiting.is_none_or(|q| sat_m < q.sat_m) {
            self.limiting = Some(p);
        }
        self.pairs.push(p);
    }

    /// The gap and rate that give the pair `i`, `j` (with separating-axis gap `sat_m`
    /// and axis gaps `gaps`) its longest budget: the crude rate P_i + P_j when even that
    /// outlasts the longest step, else the best of the distance bound and the four axes.
    #[inline]
    fn longest_budget(
        &self,
        i: usize,
        j: usize,
        sat_m: f64,
        gaps: &[f64; 4],
    ) -> (f64, f64, Option<[f64; 4]>) {
        let (level_m, horizon) = (self.level_m, self.horizon_s);
        let crude = self.speed_bounds[i] + self.speed_bounds[j];
        let (mut gap_m, mut rate) = (sat_m, crude);
        if sat_m - level_m < crude * horizon {
            // Could limit the step: take the bound that gives the longest budget.
            let (ma, mb) = (&self.motions[i], &self.motions[j]);
            let d = closing_rate_bound(ma, mb);
            if d < rate {
                rate = d;
            }
            // The axis bounds only lengthen budgets, so they are not needed when the
            // distance bound already gives more than the longest possible step.
            let axes = if sat_m - level_m < rate * horizon {
                axis_rate_bounds(ma, &self.rects[i], mb, &self.rects[j])
            } else {
                [f64::INFINITY; 4]
            };
            for k in 0..4 {
                if (gaps[k] - level_m) * rate > (gap_m - level_m) * axes[k] {
                    (gap_m, rate) = (gaps[k], axes[k]);
                }
            }
            if axes[0].is_finite() {
                return (gap_m, rate, Some(axes));
            }
        }
        (gap_m, rate, None)
    }
}

/// Reusable storage for placing a motion's benches: the whole formation, or the first few
/// handles, the broad phase, and scratch space; and the count of formations placed.
#[derive(Clone, Debug)]
pub(super) struct Sampler {
    formation: Formation,
    prefix: Formation,
    broad: BroadPhase,
    scratch: Vec<f64>,
    /// Formations placed since the count was last reset: snapshots, retried steps and the
    /// single-pair separations of the refinement.
    pub(super) placements: usize,
}

impl Sampler {
    /// Storage for motions of `dragon`.
    pub(super) fn new(dragon: &Dragon) -> Self {
        Self {
            formation: Formation::new(dragon),
            prefix: Formation::new(dragon),
            broad: BroadPhase::new(),
            scratch: Vec::new(),
            placements: 0,
        }
    }

    /// Step 1: handles `0..=benches` at `time_s`, from the whole formation when every bench
    /// is wanted, else by [`place_prefix`].
    fn place(
        &mut self,
        motion: &Motion,
        time_s: f64,
        benches: usize,
    ) -> Result<&[Handle], PlaceError> {
        self.placements += 1;
        if benches == motion.dragon.benches() {
            motion.place(&mut self.formation, time_s)?;
            Ok(self.formation.handles())
        } else {
            place_prefix(motion, time_s, benches, &mut self.prefix)
        }
    }

    /// Exact separation of benches `i < j` at `time_s`, placing only the benches needed.
    pub(super) fn pair_separation(
        &mut self,
        motion: &Motion,
        i: usize,
        j: usize,
        time_s: f64,
    ) -> Result<Separation, PlaceError> {
        self.placements += 1;
        let h = place_prefix(motion, time_s, j + 1, &mut self.prefix)?;
        let d = &motion.dragon;
        Ok(separation(
            &d.outline(i, h[i].position, h[i + 1].position),
            &d.outline(j, h[j].position, h[j + 1].position),
        ))
    }
}

impl ContactSearch {
    /// Fill the walk's snapshot `slot` at `time_s`, for separations to stay above `level_m`,
    /// covering what `coverage` says.
    pub(super) fn snapshot(
        &mut self,
        motion: &Motion,
        time_s: f64,
        level_m: f64,
        opts: &ContactOptions,
        coverage: Coverage,
        slot: Slot,
    ) -> Result<(), PlaceError> {
        let benches = match coverage {
            Coverage::Full => motion.dragon.benches(),
            Coverage::Focused { benches } => benches,
        };
        let handles = self.sampler.place(motion, time_s, benches)?;
        let (snap, tracked, skips) = self.walk.slot(slot);
        snap.time_s = time_s;
        snap.coverage = coverage;
        snap.record_benches(
            &motion.route,
            &motion.dragon,
            &handles[..=benches],
            motion.head_speed_m_s,
        );
        snap.grow_bounds(level_m, opts, &mut self.sampler.scratch);
        snap.sift_pairs(tracked, skips, &mut self.sampler.broad, level_m, opts);
        Ok(())
    }
}

/// Place handles `0..=benches` of `motion` at `time_s` into `formation`, by the one chain
/// step ([`Formation::place_prefix`]), for the focused stretches of the walk and the
/// single-pair separations that only need the first few benches.
fn place_prefix<'f>(
    motion: &Motion,
    time_s: f64,
    benches: usize,
    formation: &'f mut Formation,
) -> Result<&'f [Handle], PlaceError> {
    formation.place_prefix(
        &motion.route,
        &motion.dragon,
        motion.head_sigma_m(time_s),
        benches,
    )?;
    Ok(&formation.handles()[..=benches])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::coil::CoilIn;
    use crate::testutil::assert_close;

    #[test]
    fn prefix_placement_matches_the_formation() {
        let m = CoilIn::CONTEST.motion();
        let f = m.formation_at(333.3).unwrap();
        let mut storage = Formation::new(&m.dragon);
        let prefix = place_prefix(&m, 333.3, 30, &mut storage).unwrap();
        assert_eq!(prefix.len(), 31);
        for (a, b) in prefix.iter().zip(f.handles()) {
            assert_close(a.position.x, b.position.x, 1e-12);
            assert_close(a.position.y, b.position.y, 1e-12);
            assert_close(a.speed_ratio, b.speed_ratio, 1e-12);
        }
    }
}
