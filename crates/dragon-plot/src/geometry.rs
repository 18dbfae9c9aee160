//! Plane geometry for drawing: view bounds, clipping to a view, and where two bench outlines
//! come closest. The route itself is sampled by the core ([`dragon_core::Route::polyline`]),
//! to a [`Flatness`](dragon_core::Flatness) chosen for each drawing's scale.

use dragon_core::{Formation, Rect};
use glam::DVec2;

/// An axis-aligned box in world coordinates (metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Lower-left corner.
    pub min: DVec2,
    /// Upper-right corner.
    pub max: DVec2,
}

impl Bounds {
    /// The empty box, which any point enlarges.
    pub const EMPTY: Bounds = Bounds {
        min: DVec2::splat(f64::INFINITY),
        max: DVec2::splat(f64::NEG_INFINITY),
    };

    /// The box centred on `centre` with half-size `half`.
    pub fn around(centre: DVec2, half: DVec2) -> Self {
        Self {
            min: centre - half,
            max: centre + half,
        }
    }

    /// Grow to hold `p`.
    pub fn include(&mut self, p: DVec2) {
        self.min = self.min.min(p);
        self.max = self.max.max(p);
    }

    /// The box holding every point.
    pub fn of_points(points: impl IntoIterator<Item = DVec2>) -> Self {
        let mut b = Self::EMPTY;
        for p in points {
            b.include(p);
        }
        b
    }

    /// The box holding every bench outline of a formation.
    pub fn of_formation(formation: &Formation, dragon: &dragon_core::Dragon) -> Self {
        let mut b = Self::EMPTY;
        for bench in 0..dragon.benches() {
            for c in formation.outline(dragon, bench).corners() {
                b.include(c);
            }
        }
        b
    }

    /// Whether the box holds at least one point.
    pub fn is_empty(&self) -> bool {
        !(self.min.x <= self.max.x && self.min.y <= self.max.y)
    }

    /// The smallest box holding both.
    pub fn union(&self, other: &Bounds) -> Bounds {
        Bounds {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// Width and height.
    pub fn size(&self) -> DVec2 {
        self.max - self.min
    }

    /// Centre.
    pub fn centre(&self) -> DVec2 {
        0.5 * (self.min + self.max)
    }

    /// Grown by `margin_m` on every side.
    pub fn padded(&self, margin_m: f64) -> Bounds {
        Bounds {
            min: self.min - DVec2::splat(margin_m),
            max: self.max + DVec2::splat(margin_m),
        }
    }

    /// Grown about its centre (never shrunk) so that width / height = `aspect`.
    pub fn with_aspect(&self, aspect: f64) -> Bounds {
        let size = self.size().max(DVec2::splat(1e-9));
        let half = if size.x / size.y < aspect {
            DVec2::new(0.5 * size.y * aspect, 0.5 * size.y)
        } else {
            DVec2::new(0.5 * size.x, 0.5 * size.x / aspect)
        };
        Bounds::around(self.centre(), half)
    }

    /// Whether `p` is inside (boundary included).
    pub fn contains(&self, p: DVec2) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }
}

/// The part of polygon `points` inside `view` (Sutherland–Hodgman clipping).
pub fn clip_polygon(points: &[DVec2], view: &Bounds) -> Vec<DVec2> {
    let mut poly = points.to_vec();
    // Each edge of the view as (axis, bound, keep-if-greater).
    let edges = [
        (0, view.min.x, true),
        (0, view.max.x, false),
        (1, view.min.y, true),
        (1, view.max.y, false),
    ];
    for (axis, bound, greater) in edges {
        if poly.is_empty() {
            break;
        }
        let inside = |p: DVec2| {
            let v = if axis == 0 { p.x } else { p.y };
            if greater { v >= bound } else { v <= bound }
        };
        let cross = |a: DVec2, b: DVec2| {
            let (va, vb) = if axis == 0 { (a.x, b.x) } else { (a.y, b.y) };
            a + (b - a) * ((bound - va) / (vb - va))
        };
        let mut out = Vec::with_capacity(poly.len() + 2);
        for i in 0..poly.len() {
            let a = poly[i];
            let b = poly[(i + 1) % poly.len()];
            match (inside(a), inside(b)) {
                (true, true) => out.push(b),
                (true, false) => out.push(cross(a, b)),
                (false, true) => {
                    out.push(cross(a, b));
                    out.push(b);
                }
                (false, false) => {}
            }
        }
        poly = out;
    }
    poly
}

/// The parts of polyline `points` inside `view`, as separate runs (Liang–Barsky per segment).
pub fn clip_polyline(points: &[DVec2], view: &Bounds) -> Vec<Vec<DVec2>> {
    let mut runs: Vec<Vec<DVec2>> = Vec::new();
    let mut current: Vec<DVec2> = Vec::new();
    for w in points.windows(2) {
        match clip_segment(w[0], w[1], view) {
            Some((a, b)) => {
                if current
                    .last()
                    .is_none_or(|&last| (last - a).length() > 1e-12)
                {
                    if current.len() > 1 {
                        runs.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(a);
                }
                current.push(b);
            }
            None => {
                if current.len() > 1 {
                    runs.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() > 1 {
        runs.push(current);
    }
    runs
}

/// The part of segment a–b inside `view`.
fn clip_segment(a: DVec2, b: DVec2, view: &Bounds) -> Option<(DVec2, DVec2)> {
    let d = b - a;
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-d.x, a.x - view.min.x),
        (d.x, view.max.x - a.x),
        (-d.y, a.y - view.min.y),
        (d.y, view.max.y - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then(|| (a + d * t0, a + d * t1))
}

/// The point of `rect` closest to `p` (p itself if inside).
fn closest_on_rect(rect: &Rect, p: DVec2) -> DVec2 {
    let d = p - rect.centre;
    let along = d
        .dot(rect.axis)
        .clamp(-rect.half_length_m, rect.half_length_m);
    let across = d
        .dot(rect.axis.perp())
        .clamp(-rect.half_width_m, rect.half_width_m);
    rect.centre + along * rect.axis + across * rect.axis.perp()
}

/// Where two bench outlines meet or come closest: the midpoint between the corner of one that
/// is nearest the other and that nearest point. For touching or overlapping rectangles this
/// is the contact corner.
pub fn contact_point(a: &Rect, b: &Rect) -> DVec2 {
    let mut best = (f64::INFINITY, a.centre);
    for (from, to) in [(a, b), (b, a)] {
        for c in from.corners() {
            let q = closest_on_rect(to, c);
            let d = (q - c).length();
            if d < best.0 {
                best = (d, 0.5 * (c + q));
            }
        }
    }
    best.1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aspect_grows_the_short_side() {
        let b = Bounds {
            min: DVec2::new(0.0, 0.0),
            max: DVec2::new(4.0, 1.0),
        };
        let s = b.with_aspect(2.0).size();
        assert!((s.x - 4.0).abs() < 1e-12 && (s.y - 2.0).abs() < 1e-12);
        let s = b.with_aspect(8.0).size();
        assert!((s.x - 8.0).abs() < 1e-12 && (s.y - 1.0).abs() < 1e-12);
    }

    #[test]
    fn clipping_keeps_what_is_inside() {
        let view = Bounds {
            min: DVec2::ZERO,
            max: DVec2::ONE,
        };
        let square = [
            DVec2::new(0.5, 0.5),
            DVec2::new(1.5, 0.5),
            DVec2::new(1.5, 1.5),
            DVec2::new(0.5, 1.5),
        ];
        let clipped = clip_polygon(&square, &view);
        let area: f64 = (0..clipped.len())
            .map(|i| clipped[i].perp_dot(clipped[(i + 1) % clipped.len()]))
            .sum::<f64>()
            * 0.5;
        assert!((area - 0.25).abs() < 1e-12);
        let runs = clip_polyline(
            &[
                DVec2::new(-1.0, 0.5),
                DVec2::new(2.0, 0.5),
                DVec2::new(2.0, 2.0),
                DVec2::new(0.5, 0.8),
            ],
            &view,
        );
        assert_eq!(runs.len(), 2);
        assert!((runs[0][0] - DVec2::new(0.0, 0.5)).length() < 1e-12);
    }

    #[test]
    fn contact_point_is_the_touching_corner() {
        let a = Rect {
            centre: DVec2::ZERO,
            axis: DVec2::X,
            half_length_m: 1.0,
            half_width_m: 0.15,
        };
        // b's corner touches a's top edge at x = 0.3.
        let axis = DVec2::new(1.0, 1.0).normalize();
        let corner = DVec2::new(0.3, 0.15);
        let b = Rect {
            centre: corner + axis * 1.0 + axis.perp() * 0.15,
            axis,
            half_length_m: 1.0,
            half_width_m: 0.15,
        };
        let p = contact_point(&a, &b);
        assert!((p - corner).length() < 1e-9, "{p}");
    }
}
