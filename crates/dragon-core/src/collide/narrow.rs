//! The narrow phase: the gap between two bench outlines (oriented rectangles) by the
//! separating-axis theorem, their exact signed distance, and the feature that decides it.
//!
//! Sign convention, as in parry: a separation is **positive for a gap and negative when
//! penetrating**, so the solvers have a continuous function whose roots are contacts.
//!
//! - [`sat_gap_m`] is the largest gap over the four face normals. When the rectangles
//!   overlap it is exactly minus the penetration depth (for convex polygons the shortest
//!   way out is along a face normal). When they are apart it is a *lower bound* of the
//!   Euclidean distance: it misses the corner-to-corner diagonal. A lower bound is what
//!   conservative advancement needs (the contact search), and it costs a few nanoseconds.
//! - [`signed_distance_m`] is the exact signed distance: the Euclidean gap when apart, the
//!   SAT value when overlapping. The two have the same sign everywhere and agree at and
//!   below zero, so a root of one is a root of the other.
//! - [`separation`] also reports the feature: which rectangle's edge carries the deciding
//!   axis, which side of it, and which corner of the other rectangle is nearest that side.

use glam::DVec2;

use crate::geometry::Rect;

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
pub(crate) fn euclidean_gap_m(a: &Rect, b: &Rect) -> f64 {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::{assert_close, rect};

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
}
