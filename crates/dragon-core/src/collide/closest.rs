//! The closest pair of a whole formation: the outlines loaded once into a reusable
//! [`Collider`], the broad phase to find candidate pairs, and the narrow phase on each.

use glam::DVec2;

use super::broad::{BroadPhase, PairFilter};
use super::narrow::{Separation, cross_axis_gap_m, euclidean_gap_m, sat_gap_m, separation};
use crate::chain::{Dragon, Formation};
use crate::geometry::Rect;

/// The closest pair of a formation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairSeparation {
    /// The two benches, 0-based, `benches.0 < benches.1`.
    pub benches: (usize, usize),
    /// Their separation; `feature.side_of_first` refers to `benches.0`.
    pub separation: Separation,
}

/// Reusable storage for formation-wide collision queries.
#[derive(Clone, Debug, Default)]
pub struct Collider {
    rects: Vec<Rect>,
    broad: BroadPhase,
    /// Broad-phase margin to start the next query with: a little over the last answer, since
    /// successive formations are usually close to each other.
    margin_hint_m: f64,
}

impl Collider {
    /// Empty storage; it grows on first use and is then reused without allocating.
    pub fn new() -> Self {
        Self::default()
    }

    /// The outlines of the last formation passed in.
    pub fn rects(&self) -> &[Rect] {
        &self.rects
    }

    /// Load the outlines of every bench of `formation`.
    pub fn load(&mut self, dragon: &Dragon, formation: &Formation) {
        self.rects.clear();
        self.rects
            .extend((0..dragon.benches()).map(|b| formation.outline(dragon, b)));
    }

    /// The pair of accepted, non-neighbouring benches with the smallest signed distance, or
    /// `None` when no pair is accepted.
    ///
    /// The broad phase starts with a margin a little over the last answer (one board width at
    /// first) and widens it until the best pair found is closer than the margin, so that no
    /// pair left out can be closer.
    pub fn closest_pair(
        &mut self,
        dragon: &Dragon,
        formation: &Formation,
        filter: PairFilter,
    ) -> Option<PairSeparation> {
        self.load(dragon, formation);
        let start = if self.margin_hint_m > 0.0 {
            self.margin_hint_m
        } else {
            dragon.width_m()
        };
        let found = self.closest_loaded(start, filter);
        if let Some(p) = &found {
            self.margin_hint_m = 2.0 * p.separation.distance_m.max(0.0) + 0.01;
        }
        found
    }

    /// The closest accepted pair of `formation` if it is closer than `limit_m`, else `None`:
    /// the same pair and separation as [`Collider::closest_pair`] gives when that one is
    /// closer than `limit_m`, from one broad-phase round with `limit_m` as its margin. A
    /// search for the smallest separation over many formations asks each one only this, with
    /// the smallest separation so far as the limit, and most pairs never reach the narrow
    /// phase.
    pub fn closest_below(
        &mut self,
        dragon: &Dragon,
        formation: &Formation,
        limit_m: f64,
        filter: PairFilter,
    ) -> Option<PairSeparation> {
        self.load(dragon, formation);
        match self.best_within(limit_m, filter) {
            Some((d, i, j)) if d < limit_m => Some(self.pair(i, j)),
            _ => None,
        }
    }

    /// [`Collider::closest_pair`] on the outlines already loaded.
    pub fn closest_loaded(
        &mut self,
        start_margin_m: f64,
        filter: PairFilter,
    ) -> Option<PairSeparation> {
        let mut margin = start_margin_m.max(1e-3);
        loop {
            let best = self.best_within(margin, filter);
            match best {
                Some((d, i, j)) if d < margin => return Some(self.pair(i, j)),
                _ => {}
            }
            let span = self.span_m();
            if margin > 2.0 * span + 1.0 {
                // Every pair was a candidate: `best` is the answer, or nothing is accepted.
                return best.map(|(_, i, j)| self.pair(i, j));
            }
            margin *= 4.0;
        }
    }

    /// One broad-phase round with `margin`: the accepted pair with the smallest gap below
    /// the margin, with that gap, or `None` when no pair is that close.
    fn best_within(&mut self, margin: f64, filter: PairFilter) -> Option<(f64, usize, usize)> {
        let mut best: Option<(f64, usize, usize)> = None;
        let rects = &self.rects;
        self.broad.for_each_pair(rects, margin, filter, |i, j| {
            let (a, b) = (&rects[i], &rects[j]);
            // A pair at or beyond the margin cannot be the answer of this round (if the
            // best is beyond it too, the next round widens the margin), nor one at or
            // beyond the best so far. Any axis gap is a lower bound of the distance: one
            // cross-axis gap (benches on neighbouring turns lie side by side) often
            // settles it before the full test and the exact distance.
            let bound = best.map_or(margin, |b| b.0.min(margin));
            if cross_axis_gap_m(a, b).max(cross_axis_gap_m(b, a)) >= bound {
                return;
            }
            let sat = sat_gap_m(a, b);
            if sat < bound {
                let d = if sat <= 0.0 {
                    sat
                } else {
                    euclidean_gap_m(a, b)
                };
                if d < bound {
                    best = Some((d, i, j));
                }
            }
        });
        best
    }

    /// The separation of loaded outlines `i` and `j`.
    fn pair(&self, i: usize, j: usize) -> PairSeparation {
        PairSeparation {
            benches: (i, j),
            separation: separation(&self.rects[i], &self.rects[j]),
        }
    }

    /// The diagonal of the bounding box of every loaded outline.
    fn span_m(&self) -> f64 {
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        for r in &self.rects {
            let e = r.circumradius_m();
            lo = lo.min(r.centre - e);
            hi = hi.max(r.centre + e);
        }
        (hi - lo).length()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collide::signed_distance_m;
    use crate::testutil::assert_close;

    #[test]
    fn closest_pair_is_the_same_with_a_warm_collider() {
        // A collider last used on a near-contact formation must still find a distant answer.
        let m = crate::CoilIn::CONTEST.motion();
        let d = m.dragon;
        let mut warm = Collider::new();
        let tight = m.formation_at(412.4).unwrap();
        let loose = m.formation_at(0.0).unwrap();
        warm.closest_pair(&d, &tight, PairFilter::All).unwrap();
        let a = warm.closest_pair(&d, &loose, PairFilter::All).unwrap();
        let b = Collider::new()
            .closest_pair(&d, &loose, PairFilter::All)
            .unwrap();
        assert_eq!(a.benches, b.benches);
        assert_close(a.separation.distance_m, b.separation.distance_m, 1e-15);
        // And against all pairs directly.
        let rects: Vec<Rect> = (0..d.benches()).map(|k| loose.outline(&d, k)).collect();
        let mut best = f64::INFINITY;
        for i in 0..rects.len() {
            for j in i + 2..rects.len() {
                best = best.min(signed_distance_m(&rects[i], &rects[j]));
            }
        }
        assert_close(a.separation.distance_m, best, 1e-15);
    }
}
