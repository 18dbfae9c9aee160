//! Collision between bench outlines: the separating-axis test on two oriented rectangles
//! (the narrow phase), sweep-and-prune on sorted bounds (the broad phase), and one call that
//! gives a whole formation's closest pair of non-neighbouring benches.
//!
//! Sign convention, as in parry: a separation is **positive for a gap and negative when
//! penetrating**, so the solvers have a continuous function whose roots are contacts.
//!
//! - [`sat_gap_m`] is the largest gap over the four face normals. When the rectangles
//!   overlap it is exactly minus the penetration depth (for convex polygons the shortest
//!   way out is along a face normal). When they are apart it is a *lower bound* of the
//!   Euclidean distance: it misses the corner-to-corner diagonal. A lower bound is what
//!   conservative advancement needs ([`crate::contact`]), and it costs a few nanoseconds.
//! - [`signed_distance_m`] is the exact signed distance: the Euclidean gap when apart, the
//!   SAT value when overlapping. The two have the same sign everywhere and agree at and
//!   below zero, so a root of one is a root of the other.
//! - [`separation`] also reports the feature: which rectangle's edge carries the deciding
//!   axis, which side of it, and which corner of the other rectangle is nearest that side.
//!
//! Neighbouring benches (|i − j| ≤ 1) share a handle and never count.

use glam::DVec2;

use crate::chain::Formation;
use crate::dragon::Dragon;
use crate::rect::Rect;

/// A side of a bench outline, seen in its direction of travel (front = towards its front
/// handle, left = the axis turned counterclockwise).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The front end.
    Front,
    /// The rear end.
    Rear,
    /// The left long side.
    Left,
    /// The right long side.
    Right,
}

impl Side {
    /// Lower-case English name.
    pub fn name(self) -> &'static str {
        match self {
            Side::Front => "front",
            Side::Rear => "rear",
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// A corner of a bench outline, in the order of [`Rect::corners`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Corner {
    /// Front end, left side.
    FrontLeft,
    /// Rear end, left side.
    RearLeft,
    /// Rear end, right side.
    RearRight,
    /// Front end, right side.
    FrontRight,
}

impl Corner {
    /// The corner with the given signs along the axis (+ = front) and across it (+ = left).
    #[inline]
    fn from_signs(along: f64, across: f64) -> Corner {
        match (along >= 0.0, across >= 0.0) {
            (true, true) => Corner::FrontLeft,
            (false, true) => Corner::RearLeft,
            (false, false) => Corner::RearRight,
            (true, false) => Corner::FrontRight,
        }
    }

    /// Index into [`Rect::corners`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// Lower-case English name, e.g. "front-left".
    pub fn name(self) -> &'static str {
        match self {
            Corner::FrontLeft => "front-left",
            Corner::RearLeft => "rear-left",
            Corner::RearRight => "rear-right",
            Corner::FrontRight => "front-right",
        }
    }
}

/// Which feature decides a separation: a corner of one rectangle against a side of the other.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Feature {
    /// True when the side belongs to the first rectangle (and the corner to the second).
    pub side_of_first: bool,
    /// The side carrying the separating (or least-penetrating) axis.
    pub side: Side,
    /// The other rectangle's corner nearest that side.
    pub corner: Corner,
}

/// The signed separation of two rectangles and the feature that decides it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Separation {
    /// Exact signed distance: the gap when apart, minus the penetration depth when overlapping.
    pub distance_m: f64,
    /// The separating-axis value ([`sat_gap_m`]): ≤ `distance_m`, equal to it when ≤ 0.
    pub sat_gap_m: f64,
    /// The deciding corner and side.
    pub feature: Feature,
}

/// Half the extent of `r` projected on the unit direction `u`.
#[inline]
fn projected_radius(r: &Rect, u: DVec2) -> f64 {
    r.half_length_m * r.axis.dot(u).abs() + r.half_width_m * r.axis.perp().dot(u).abs()
}

/// The separating-axis gap: the largest gap between the projections of `a` and `b` over the
/// four face normals. Positive: apart, and a lower bound of their distance. Non-positive:
/// overlapping, and exactly minus the penetration depth.
#[inline]
pub fn sat_gap_m(a: &Rect, b: &Rect) -> f64 {
    let [g1, g2, g3, g4] = sat_axis_gaps_m(a, b);
    g1.max(g2).max(g3.max(g4))
}

/// The gap between the projections of `a` and `b` on each of the four axes, in the order
/// `a.axis`, `a.axis⊥`, `b.axis`, `b.axis⊥`. Their largest is [`sat_gap_m`].
#[inline]
pub fn sat_axis_gaps_m(a: &Rect, b: &Rect) -> [f64; 4] {
    let d = b.centre - a.centre;
    let (an, bn) = (a.axis.perp(), b.axis.perp());
    // Projections of the other rectangle's axes on each axis, shared between the tests.
    let (aa_ba, aa_bn) = (a.axis.dot(b.axis).abs(), a.axis.dot(bn).abs());
    let (an_ba, an_bn) = (an.dot(b.axis).abs(), an.dot(bn).abs());
    [
        d.dot(a.axis).abs() - a.half_length_m - b.half_length_m * aa_ba - b.half_width_m * aa_bn,
        d.dot(an).abs() - a.half_width_m - b.half_length_m * an_ba - b.half_width_m * an_bn,
        d.dot(b.axis).abs() - b.half_length_m - a.half_length_m * aa_ba - a.half_width_m * an_ba,
        d.dot(bn).abs() - b.half_width_m - a.half_length_m * aa_bn - a.half_width_m * an_bn,
    ]
}

/// The gap between the projections of `a` and `b` on `a`'s cross axis: one of the four
/// separating-axis gaps, so a lower bound of their distance, at a third of the cost of all four.
#[inline]
pub(crate) fn cross_axis_gap_m(a: &Rect, b: &Rect) -> f64 {
    let n = a.axis.perp();
    (b.centre - a.centre).dot(n).abs()
        - a.half_width_m
        - b.half_length_m * b.axis.dot(n).abs()
        - b.half_width_m * b.axis.dot(a.axis).abs()
}

/// Distance from point `p` to the (filled) rectangle `r`; zero inside.
#[inline]
fn point_distance_m(r: &Rect, p: DVec2) -> f64 {
    let l = p - r.centre;
    let u = (l.dot(r.axis).abs() - r.half_length_m).max(0.0);
    let v = (l.dot(r.axis.perp()).abs() - r.half_width_m).max(0.0);
    u.hypot(v)
}

/// Exact signed distance between two rectangles: the Euclidean gap when they are apart,
/// minus the penetration depth when they overlap.
#[inline]
pub fn signed_distance_m(a: &Rect, b: &Rect) -> f64 {
    let sat = sat_gap_m(a, b);
    if sat <= 0.0 {
        return sat;
    }
    euclidean_gap_m(a, b)
}

/// Euclidean distance of two disjoint rectangles: in the plane the closest pair of two convex
/// polygons always has a vertex of one of them.
#[inline]
fn euclidean_gap_m(a: &Rect, b: &Rect) -> f64 {
    let mut best = f64::INFINITY;
    for c in a.corners() {
        best = best.min(point_distance_m(b, c));
    }
    for c in b.corners() {
        best = best.min(point_distance_m(a, c));
    }
    best
}

/// The signed separation of `a` and `b`, with the deciding feature.
pub fn separation(a: &Rect, b: &Rect) -> Separation {
    let d = b.centre - a.centre;
    // Candidate axes: (gap, side owner is a, axis index 0 = along, 1 = across).
    let mut best = (f64::NEG_INFINITY, true, 0usize);
    for (owner, this, other, dir) in [(true, a, b, d), (false, b, a, -d)] {
        for (k, (u, half)) in [
            (this.axis, this.half_length_m),
            (this.axis.perp(), this.half_width_m),
        ]
        .into_iter()
        .enumerate()
        {
            let gap = dir.dot(u).abs() - half - projected_radius(other, u);
            if gap > best.0 {
                best = (gap, owner, k);
            }
        }
    }
    let (sat, side_of_first, k) = best;
    let (this, other, dir) = if side_of_first { (a, b, d) } else { (b, a, -d) };
    let u = if k == 0 { this.axis } else { this.axis.perp() };
    let s = dir.dot(u).signum();
    let side = match (k, s >= 0.0) {
        (0, true) => Side::Front,
        (0, false) => Side::Rear,
        (_, true) => Side::Left,
        (_, false) => Side::Right,
    };
    // The other rectangle's corner that reaches furthest towards `this` along ∓u.
    let toward = -s * u;
    let corner = Corner::from_signs(other.axis.dot(toward), other.axis.perp().dot(toward));
    let distance_m = if sat <= 0.0 {
        sat
    } else {
        euclidean_gap_m(a, b)
    };
    Separation {
        distance_m,
        sat_gap_m: sat,
        feature: Feature {
            side_of_first,
            side,
            corner,
        },
    }
}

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
/// next, so the insertion sort that restores it is close to linear.
#[derive(Clone, Debug, Default)]
pub struct BroadPhase {
    order: Vec<u32>,
    lo: Vec<DVec2>,
    hi: Vec<DVec2>,
    /// The bounds in sweep order, laid out flat for the inner loop: [lo x, hi x, lo y, hi y].
    sorted: Vec<[f64; 4]>,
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
        mut f: impl FnMut(usize, usize),
    ) {
        let n = rects.len();
        if self.order.len() != n {
            self.order = (0..n as u32).collect();
        }
        self.lo.resize(n, DVec2::ZERO);
        self.hi.resize(n, DVec2::ZERO);
        for (k, r) in rects.iter().enumerate() {
            let (ax, ay) = (r.axis.x.abs(), r.axis.y.abs());
            let ext = DVec2::new(
                r.half_length_m * ax + r.half_width_m * ay,
                r.half_length_m * ay + r.half_width_m * ax,
            ) + grow(k);
            self.lo[k] = r.centre - ext;
            self.hi[k] = r.centre + ext;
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
        self.sorted.clear();
        self.sorted.extend(self.order.iter().map(|&i| {
            let (l, h) = (self.lo[i as usize], self.hi[i as usize]);
            [l.x, h.x, l.y, h.y]
        }));
        for k in 0..n {
            let bi = self.sorted[k];
            let i = self.order[k] as usize;
            for (m, bj) in self.sorted[k + 1..].iter().enumerate() {
                if bj[0] > bi[1] {
                    break;
                }
                if bj[2] > bi[3] || bj[3] < bi[2] {
                    continue;
                }
                let j = self.order[k + 1 + m] as usize;
                let (a, b) = if i < j { (i, j) } else { (j, i) };
                if filter.accepts(a, b) {
                    f(a, b);
                }
            }
        }
    }
}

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

    /// [`Collider::closest_pair`] on the outlines already loaded.
    pub fn closest_loaded(
        &mut self,
        start_margin_m: f64,
        filter: PairFilter,
    ) -> Option<PairSeparation> {
        let mut margin = start_margin_m.max(1e-3);
        loop {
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
                if cross_axis_gap_m(a, b) >= bound || cross_axis_gap_m(b, a) >= bound {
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
            match best {
                Some((d, i, j)) if d < margin => {
                    return Some(PairSeparation {
                        benches: (i, j),
                        separation: separation(&self.rects[i], &self.rects[j]),
                    });
                }
                _ => {}
            }
            let span = self.span_m();
            if margin > 2.0 * span + 1.0 {
                // Every pair was a candidate: `best` is the answer, or nothing is accepted.
                return best.map(|(_, i, j)| PairSeparation {
                    benches: (i, j),
                    separation: separation(&self.rects[i], &self.rects[j]),
                });
            }
            margin *= 4.0;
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
    use crate::testutil::assert_close;

    fn rect(cx: f64, cy: f64, angle: f64, hl: f64, hw: f64) -> Rect {
        let (s, c) = f64::sin_cos(angle);
        Rect {
            centre: DVec2::new(cx, cy),
            axis: DVec2::new(c, s),
            half_length_m: hl,
            half_width_m: hw,
        }
    }

    #[test]
    fn aligned_gap_and_penetration_are_exact() {
        let a = rect(0.0, 0.0, 0.0, 1.0, 0.15);
        let b = rect(0.0, 0.5, 0.0, 1.0, 0.15);
        assert_close(sat_gap_m(&a, &b), 0.2, 1e-15);
        assert_close(signed_distance_m(&a, &b), 0.2, 1e-15);
        let c = rect(0.5, 0.25, 0.0, 1.0, 0.15);
        assert_close(sat_gap_m(&a, &c), -0.05, 1e-15);
        let s = separation(&a, &c);
        assert_close(s.distance_m, -0.05, 1e-15);
        assert_eq!(s.feature.side, Side::Left);
        assert!(s.feature.side_of_first);
    }

    #[test]
    fn diagonal_gap_is_euclidean_and_sat_is_below_it() {
        // Corner to corner along the diagonal: SAT sees 0.1 on each axis, the truth is 0.1√2.
        let a = rect(0.0, 0.0, 0.0, 0.5, 0.5);
        let b = rect(1.1, 1.1, 0.0, 0.5, 0.5);
        assert_close(sat_gap_m(&a, &b), 0.1, 1e-15);
        assert_close(signed_distance_m(&a, &b), 0.1 * 2f64.sqrt(), 1e-15);
    }

    #[test]
    fn feature_names_the_corner_that_reaches_the_side() {
        // b is tilted above a; its lowest corner pokes into a's left side.
        let a = rect(0.0, 0.0, 0.0, 2.0, 0.15);
        let b = rect(0.0, 1.0, 1.2, 1.0, 0.15);
        let s = separation(&a, &b);
        assert!(s.distance_m < 0.0);
        let cs = b.corners();
        let lowest = (0..4)
            .min_by(|&i, &j| cs[i].y.partial_cmp(&cs[j].y).unwrap())
            .unwrap();
        assert!(s.feature.side_of_first);
        assert_eq!(s.feature.side, Side::Left);
        assert_eq!(s.feature.corner.index(), lowest);
        assert_close(s.distance_m, -(0.15 - cs[lowest].y), 1e-12);
    }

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

    #[test]
    fn cross_axis_gap_is_one_of_the_sat_gaps() {
        // It is the second SAT gap, so never above the separation it helps to rule out.
        for k in 0..50 {
            let a = rect(0.0, 0.0, k as f64 * 0.37, 1.1, 0.15);
            let b = rect(
                ((k * 7) % 11) as f64 * 0.3 - 1.5,
                ((k * 5) % 13) as f64 * 0.2 - 1.2,
                k as f64 * 1.3,
                1.7,
                0.15,
            );
            assert_close(cross_axis_gap_m(&a, &b), sat_axis_gaps_m(&a, &b)[1], 1e-14);
            assert_close(cross_axis_gap_m(&b, &a), sat_axis_gaps_m(&a, &b)[3], 1e-14);
            assert!(cross_axis_gap_m(&a, &b) <= signed_distance_m(&a, &b) + 1e-14);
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
