//! The broad phase: which pairs of benches count ([`PairFilter`]; neighbours, which share a
//! handle, never do), and sweep-and-prune over their axis-aligned bounds ([`BroadPhase`]),
//! which leaves out every pair too far apart to matter before the narrow phase runs.

use glam::DVec2;

use crate::geometry::Rect;

/// Which pairs of benches count, beyond the rule that neighbours never do.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PairFilter {
    /// Every pair of non-neighbouring benches.
    #[default]
    All,
    /// Only pairs with at least one bench (0-based) in `from..to`.
    Involving {
        /// First bench of the range.
        from: usize,
        /// One past the last bench of the range.
        to: usize,
    },
    /// Only pairs with both benches (0-based) in `from..to`.
    Within {
        /// First bench of the range.
        from: usize,
        /// One past the last bench of the range.
        to: usize,
    },
}

impl PairFilter {
    /// Whether benches `i < j` (0-based) count.
    #[inline]
    pub fn accepts(&self, i: usize, j: usize) -> bool {
        if j <= i + 1 {
            return false;
        }
        match *self {
            PairFilter::All => true,
            PairFilter::Involving { from, to } => {
                (from..to).contains(&i) || (from..to).contains(&j)
            }
            PairFilter::Within { from, to } => (from..to).contains(&i) && (from..to).contains(&j),
        }
    }
}

/// Sweep-and-prune over axis-aligned bounds, with reusable storage.
///
/// The sort order is kept between calls: a formation changes little from one call to the
/// next, so the insertion sort that restores it is close to linear. Pairs come in sweep order
/// (by the first bench's place in the left-edge order, then the second's), which callers that
/// keep the first of equally close pairs rely on.
#[derive(Clone, Debug, Default)]
pub struct BroadPhase {
    order: Vec<u32>,
    lo: Vec<DVec2>,
    hi: Vec<DVec2>,
    /// The bounds in sweep order, one array per side, for the inner loop.
    lo_x: Vec<f64>,
    hi_x: Vec<f64>,
    lo_y: Vec<f64>,
    hi_y: Vec<f64>,
    /// Sweep positions of the candidates of one bench, gathered before any is judged.
    candidates: Vec<u32>,
}

impl BroadPhase {
    /// An empty broad phase; storage grows on first use.
    pub fn new() -> Self {
        Self::default()
    }

    /// Call `f(i, j)` (i < j) for every accepted pair whose bounds, each grown by
    /// `margin_m / 2`, overlap. Any pair left out is more than `margin_m` apart.
    pub fn for_each_pair(
        &mut self,
        rects: &[Rect],
        margin_m: f64,
        filter: PairFilter,
        f: impl FnMut(usize, usize),
    ) {
        self.sweep(rects, |_| 0.5 * margin_m, filter, f);
    }

    /// Call `f(i, j)` (i < j) for every accepted pair whose bounds overlap once the bounds of
    /// rectangle k are grown by `grow_m[k]` on every side. Any pair (i, j) left out is more
    /// than `grow_m[i] + grow_m[j]` apart.
    pub fn for_each_pair_grown(
        &mut self,
        rects: &[Rect],
        grow_m: &[f64],
        filter: PairFilter,
        f: impl FnMut(usize, usize),
    ) {
        self.sweep(rects, |k| grow_m[k], filter, f);
    }

    fn sweep(
        &mut self,
        rects: &[Rect],
        grow: impl Fn(usize) -> f64,
        filter: PairFilter,
        f: impl FnMut(usize, usize),
    ) {
        self.for_each_pair_in_boxes(
            rects.len(),
            |k| {
                let r = &rects[k];
                let ext = half_extents(r) + grow(k);
                (r.centre - ext, r.centre + ext)
            },
            filter,
            f,
        );
    }

    /// Call `f(i, j)` (i < j) for every accepted pair of the first `n` items whose boxes
    /// `bounds(k)` = (lower corner, upper corner) overlap.
    pub fn for_each_pair_in_boxes(
        &mut self,
        n: usize,
        bounds: impl Fn(usize) -> (DVec2, DVec2),
        filter: PairFilter,
        mut f: impl FnMut(usize, usize),
    ) {
        if self.order.len() != n {
            self.order = (0..n as u32).collect();
        }
        self.lo.resize(n, DVec2::ZERO);
        self.hi.resize(n, DVec2::ZERO);
        for k in 0..n {
            (self.lo[k], self.hi[k]) = bounds(k);
        }
        // Insertion sort of the persistent order by lower x bound.
        let lo = &self.lo;
        for k in 1..n {
            let item = self.order[k];
            let key = lo[item as usize].x;
            let mut m = k;
            while m > 0 && lo[self.order[m - 1] as usize].x > key {
                self.order[m] = self.order[m - 1];
                m -= 1;
            }
            self.order[m] = item;
        }
        let (lo, hi) = (&self.lo, &self.hi);
        for side in [
            &mut self.lo_x,
            &mut self.hi_x,
            &mut self.lo_y,
            &mut self.hi_y,
        ] {
            side.clear();
        }
        for &i in &self.order {
            let (l, h) = (lo[i as usize], hi[i as usize]);
            self.lo_x.push(l.x);
            self.hi_x.push(h.x);
            self.lo_y.push(l.y);
            self.hi_y.push(h.y);
        }
        self.candidates.resize(n, 0);
        let (lo_x, hi_x, lo_y, hi_y) = (
            &self.lo_x[..n],
            &self.hi_x[..n],
            &self.lo_y[..n],
            &self.hi_y[..n],
        );
        let candidates = &mut self.candidates[..n];
        for k in 0..n {
            let (right, bottom, top) = (hi_x[k], lo_y[k], hi_y[k]);
            // Every later bound that starts left of this one's right edge overlaps it in x (the
            // order is by left edge); of those, the ones overlapping in y are gathered without
            // a branch on each, since which they are is hard to predict.
            let mut found = 0;
            for m in k + 1..n {
                if lo_x[m] > right {
                    break;
                }
                candidates[found] = m as u32;
                found += usize::from((lo_y[m] <= top) & (hi_y[m] >= bottom));
            }
            let i = self.order[k] as usize;
            for &m in &candidates[..found] {
                let j = self.order[m as usize] as usize;
                let (a, b) = if i < j { (i, j) } else { (j, i) };
                if filter.accepts(a, b) {
                    f(a, b);
                }
            }
        }
    }
}

/// Half the width and height of a rectangle's axis-aligned bounds.
#[inline]
pub(crate) fn half_extents(r: &Rect) -> DVec2 {
    let (ax, ay) = (r.axis.x.abs(), r.axis.y.abs());
    DVec2::new(
        r.half_length_m * ax + r.half_width_m * ay,
        r.half_length_m * ay + r.half_width_m * ax,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collide::signed_distance_m;
    use crate::testutil::rect;

    #[test]
    fn filter_excludes_neighbours_and_applies_ranges() {
        assert!(!PairFilter::All.accepts(3, 4));
        assert!(PairFilter::All.accepts(3, 5));
        let f = PairFilter::Involving { from: 0, to: 1 };
        assert!(f.accepts(0, 9) && !f.accepts(2, 9));
        let w = PairFilter::Within { from: 2, to: 10 };
        assert!(w.accepts(2, 9) && !w.accepts(2, 10));
    }
    #[test]
    fn pairs_come_in_sweep_order_whatever_the_bounds() {
        // Callers keep the first of equally close pairs, so the order is part of the result:
        // by the first bench's place in the left-edge order, then the second's.
        let mut broad = BroadPhase::new();
        for shift in [0.0, 0.01, 0.03] {
            let rects: Vec<Rect> = (0..60)
                .map(|k| {
                    // A coil of about four benches a turn, drawn out sideways.
                    let a = k as f64 * 1.5;
                    let r = 0.6 + 0.02 * k as f64;
                    let x = r * a.cos() + shift * k as f64;
                    rect(x, r * a.sin(), a + 1.3, 0.4, 0.06)
                })
                .collect();
            let mut found = Vec::new();
            broad.for_each_pair(&rects, 0.1, PairFilter::All, |i, j| found.push((i, j)));
            // The reference: every pair of overlapping grown bounds, in that order.
            let bounds: Vec<[f64; 4]> = rects
                .iter()
                .map(|r| {
                    let (ax, ay) = (r.axis.x.abs(), r.axis.y.abs());
                    let ex = r.half_length_m * ax + r.half_width_m * ay + 0.05;
                    let ey = r.half_length_m * ay + r.half_width_m * ax + 0.05;
                    [
                        r.centre.x - ex,
                        r.centre.x + ex,
                        r.centre.y - ey,
                        r.centre.y + ey,
                    ]
                })
                .collect();
            let mut by_left: Vec<usize> = (0..rects.len()).collect();
            by_left.sort_by(|&a, &b| bounds[a][0].total_cmp(&bounds[b][0]));
            let mut expected = Vec::new();
            for (k, &i) in by_left.iter().enumerate() {
                for &j in &by_left[k + 1..] {
                    let (bi, bj) = (bounds[i], bounds[j]);
                    let overlap = bj[0] <= bi[1] && bj[2] <= bi[3] && bj[3] >= bi[2];
                    let (a, b) = (i.min(j), i.max(j));
                    if overlap && PairFilter::All.accepts(a, b) {
                        expected.push((a, b));
                    }
                }
            }
            assert!(expected.len() > 40, "{} pairs", expected.len());
            assert_eq!(found, expected);
        }
    }
    #[test]
    fn broad_phase_finds_every_close_pair() {
        // A row of small squares with irregular gaps; compare with all pairs.
        let rects: Vec<Rect> = (0..40)
            .map(|k| {
                let x = k as f64 * 0.37 + ((k * 7919) % 13) as f64 * 0.05;
                let y = ((k * 104_729) % 17) as f64 * 0.11;
                rect(x, y, k as f64 * 0.7, 0.3, 0.1)
            })
            .collect();
        let margin = 0.2;
        let mut found = Vec::new();
        BroadPhase::new().for_each_pair(&rects, margin, PairFilter::All, |i, j| found.push((i, j)));
        for i in 0..rects.len() {
            for j in i + 2..rects.len() {
                if signed_distance_m(&rects[i], &rects[j]) <= margin {
                    assert!(found.contains(&(i, j)), "missed {i} {j}");
                }
            }
        }
    }
}
