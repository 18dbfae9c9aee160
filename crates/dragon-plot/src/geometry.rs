//! Plane geometry for drawing: view bounds, the route sampled as a polyline, clipping to a
//! view, and where two bench outlines come closest.
//!
//! The polyline is sampled by curvature, not by a fixed step: a chord of arc length h over a
//! curve whose curvature stays below κ turns the tangent by at most κh and strays from the
//! curve by at most its sagitta, κh²/8. So each step is the longest h that keeps both under
//! the [`Flatness`] asked for. Tight spiral turns get short chords, the wide outer coils and
//! straight lines long ones, and every route join is a sample, so no chord cuts a corner of
//! the curvature. Plotters rounds SVG coordinates to whole units, which is one more reason to
//! prefer a few exact chords to many tiny ones: tiny chords turn that rounding into a jagged
//! line.

use dragon_core::{Formation, Rect, Route};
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

/// How closely a polyline follows the curve it samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flatness {
    /// Largest turn of the tangent over one chord, in radians.
    pub max_turn_rad: f64,
    /// Largest distance of the curve from a chord (the sagitta), in metres.
    pub max_deviation_m: f64,
    /// Longest chord, in metres, so that even straight stretches are clipped and dashed
    /// from several points.
    pub max_step_m: f64,
    /// Shortest chord the turn bound may ask for, in metres: below it the deviation bound
    /// alone decides. On a drawing whose vertices are rounded to whole device units, chords
    /// of a few units turn that rounding into visible corners, so fewer, longer chords within
    /// the deviation bound look smoother.
    pub min_turn_step_m: f64,
}

impl Flatness {
    /// The default of [`route_polyline`]: 3° and 1 mm per chord, chords up to 1 m. One
    /// millimetre is a fifth of an SVG unit in the most zoomed-in figure panel.
    pub const DEFAULT: Flatness = Flatness {
        max_turn_rad: 3.0 * std::f64::consts::PI / 180.0,
        max_deviation_m: 1e-3,
        max_step_m: 1.0,
        min_turn_step_m: 0.0,
    };

    /// The default flatness on a drawing of `px_per_m` device units per metre, with chords
    /// deviating at most `tolerance_px` device units from the curve and the turn bound
    /// relaxed for chords shorter than `min_chord_px` units.
    pub fn for_scale(px_per_m: f64, tolerance_px: f64, min_chord_px: f64) -> Flatness {
        let scale = px_per_m.abs();
        if !(scale.is_finite() && scale > 0.0 && tolerance_px > 0.0) {
            return Self::DEFAULT;
        }
        Flatness {
            max_deviation_m: tolerance_px / scale,
            min_turn_step_m: (min_chord_px / scale).max(0.0),
            ..Self::DEFAULT
        }
    }

    /// The longest chord over a stretch whose |curvature| stays below `curvature_per_m`.
    fn step_m(&self, curvature_per_m: f64) -> f64 {
        let k = curvature_per_m.abs();
        if k < 1e-12 {
            return self.max_step_m;
        }
        let turn = (self.max_turn_rad / k).max(self.min_turn_step_m);
        (8.0 * self.max_deviation_m / k)
            .sqrt()
            .min(turn)
            .min(self.max_step_m)
            .max(MIN_STEP_M)
    }
}

/// Shortest chord the sampler takes, in metres: a floor against a curvature singularity.
const MIN_STEP_M: f64 = 1e-6;

/// The route between route arc lengths `from_sigma_m` and `to_sigma_m` as a polyline within
/// [`Flatness::DEFAULT`].
pub fn route_polyline(route: &Route, from_sigma_m: f64, to_sigma_m: f64) -> Vec<DVec2> {
    route_polyline_within(route, from_sigma_m, to_sigma_m, &Flatness::DEFAULT)
}

/// The route between route arc lengths `from_sigma_m` and `to_sigma_m` as a polyline whose
/// chords each turn and deviate from the route no more than `flatness` allows.
///
/// Parts of the interval off the route (past a spiral's centre) are left out.
pub fn route_polyline_within(
    route: &Route,
    from_sigma_m: f64,
    to_sigma_m: f64,
    flatness: &Flatness,
) -> Vec<DVec2> {
    route_samples(route, from_sigma_m, to_sigma_m, flatness)
        .into_iter()
        .map(|(_, p)| p)
        .collect()
}

/// The samples of [`route_polyline_within`] with their route arc lengths σ.
fn route_samples(
    route: &Route,
    from_sigma_m: f64,
    to_sigma_m: f64,
    flatness: &Flatness,
) -> Vec<(f64, DVec2)> {
    let mut samples = Vec::new();
    if !(from_sigma_m.is_finite() && to_sigma_m.is_finite()) || to_sigma_m <= from_sigma_m {
        return samples;
    }
    // A coil-in spiral ends at its centre: the route reaches no further.
    let (mut from, mut to) = (from_sigma_m, to_sigma_m);
    if route.locate(from).is_none() {
        from = from.max(route.sigma_start_m());
    }
    if route.locate(to).is_none() {
        to = to.min(route.sigma_end_m());
    }
    if to.partial_cmp(&from) != Some(std::cmp::Ordering::Greater) {
        return samples;
    }
    // Curvature jumps at the joins, so each segment is sampled on its own, join to join.
    let last = route.segments().len() - 1;
    let mut cuts = vec![from];
    cuts.extend(
        (0..last)
            .map(|k| route.segment_end_m(k))
            .filter(|&s| s > from && s < to),
    );
    cuts.push(to);
    for piece in cuts.windows(2) {
        sample_piece(route, piece[0], piece[1], flatness, &mut samples);
    }
    samples
}

/// Append samples of one segment's stretch from σ = `a_m` to `b_m` (both ends included; `a_m`
/// left out if it is already the last sample).
fn sample_piece(
    route: &Route,
    a_m: f64,
    b_m: f64,
    flatness: &Flatness,
    out: &mut Vec<(f64, DVec2)>,
) {
    let Some(mut at) = route.locate(a_m) else {
        return;
    };
    if out.last().is_none_or(|&(s, _)| s < a_m) {
        out.push((a_m, route.point(at)));
    }
    let curvature = |sigma: f64| {
        route
            .locate(sigma)
            .map(|p| (p, route.curvature_per_m(p).abs()))
    };
    let mut sigma = a_m;
    while sigma < b_m {
        // The curvature bound must hold over the whole step, not only at its start: grow it
        // to the largest curvature seen at the step's middle and end and shorten the step
        // until it holds (on spirals, arcs and lines the curvature is monotone along a
        // segment, so the ends of a step bound it).
        let mut k = route.curvature_per_m(at).abs();
        let mut next = None;
        for _ in 0..16 {
            let h = flatness.step_m(k);
            // No sliver of a chord at the end: land on it when less than a step is left.
            let s = if b_m - (sigma + h) < MIN_STEP_M {
                b_m
            } else {
                sigma + h
            };
            let (Some((end, k_end)), Some((_, k_mid))) =
                (curvature(s), curvature(0.5 * (sigma + s)))
            else {
                return;
            };
            next = Some((s, end));
            let k_max = k_end.max(k_mid);
            if k_max <= k * (1.0 + 1e-9) || h <= MIN_STEP_M {
                break;
            }
            k = k_max;
        }
        let Some((s, p)) = next else { return };
        out.push((s, route.point(p)));
        sigma = s;
        at = p;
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
    use dragon_core::Spiral;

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
    fn route_polyline_stays_on_the_spiral() {
        let spiral = Spiral::new(0.55);
        let route = Route::coil_in(spiral);
        let pts = route_polyline(&route, -200.0, 0.0);
        assert!(pts.len() > 100);
        for w in pts.windows(2) {
            assert!((w[1] - w[0]).length() <= Flatness::DEFAULT.max_step_m + 1e-9);
        }
        // Every sample lies on r = bθ for some θ ≡ atan2(y, x) (mod 2π).
        for p in &pts {
            let r = p.length();
            let turns = (r / spiral.b() - p.y.atan2(p.x).rem_euclid(std::f64::consts::TAU))
                / std::f64::consts::TAU;
            assert!((turns - turns.round()).abs() < 1e-6, "{p}");
        }
        assert!(pts.last().unwrap().length() < 1e-9);
    }

    /// Distance from `p` to the segment a–b.
    fn distance_to_chord(p: DVec2, a: DVec2, b: DVec2) -> f64 {
        let d = b - a;
        let t = if d.length_squared() > 0.0 {
            ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p - (a + t * d)).length()
    }

    /// Check every chord of a sampled stretch against the true route between its ends:
    /// the route never strays further than the tolerance from the chord (its sagitta) and
    /// its tangent turns no more than allowed. Returns the number of chords.
    fn check_flatness(route: &Route, from_m: f64, to_m: f64, flatness: &Flatness) -> usize {
        let samples = route_samples(route, from_m, to_m, flatness);
        assert!(samples.len() >= 2);
        for w in samples.windows(2) {
            let ((s0, a), (s1, b)) = (w[0], w[1]);
            assert!(s1 > s0);
            assert!(s1 - s0 <= flatness.max_step_m + 1e-12);
            let t0 = route.tangent(route.locate(s0).unwrap());
            let mut worst_m: f64 = 0.0;
            let mut turn_rad: f64 = 0.0;
            for k in 1..64 {
                let at = route.locate(s0 + (s1 - s0) * k as f64 / 64.0).unwrap();
                worst_m = worst_m.max(distance_to_chord(route.point(at), a, b));
                turn_rad = turn_rad.max(t0.angle_to(route.tangent(at)).abs());
            }
            assert!(
                worst_m <= flatness.max_deviation_m * (1.0 + 1e-6),
                "chord {s0}..{s1} m strays {worst_m} m from the route"
            );
            assert!(
                turn_rad <= flatness.max_turn_rad * (1.0 + 1e-6)
                    || s1 - s0 <= flatness.min_turn_step_m * (1.0 + 1e-9),
                "chord {s0}..{s1} m turns {turn_rad} rad"
            );
        }
        samples.len() - 1
    }

    #[test]
    fn sagitta_stays_under_the_tolerance_on_a_tight_spiral() {
        // The contest coil near its centre, where the curvature grows to 2/b = 23 per metre.
        let route = Route::coil_in(Spiral::new(0.55));
        check_flatness(&route, -60.0, 0.0, &Flatness::DEFAULT);
        // A coarse tolerance in device units: 0.25 px at 40 px/m is 6.25 mm, and the turn
        // bound gives way below chords of 10 px.
        let coarse = Flatness::for_scale(40.0, 0.25, 10.0);
        assert!((coarse.max_deviation_m - 0.00625).abs() < 1e-15);
        assert!((coarse.min_turn_step_m - 0.25).abs() < 1e-15);
        let chords = check_flatness(&route, -60.0, 0.0, &coarse);
        // And the coarse bound really is used: fewer chords than the fine one needs.
        assert!(chords < check_flatness(&route, -60.0, 0.0, &Flatness::DEFAULT));
    }

    #[test]
    fn sagitta_stays_under_the_tolerance_across_the_turn() {
        let g = dragon_core::TurnGeometry::contest();
        let route = g.route();
        let flatness = Flatness::for_scale(55.0, 0.1, 0.0);
        check_flatness(&route, -40.0, g.length_m() + 40.0, &flatness);
        // Both joins of the arcs are samples.
        let sigmas: Vec<f64> = route_samples(&route, -40.0, g.length_m() + 40.0, &flatness)
            .iter()
            .map(|&(s, _)| s)
            .collect();
        for k in 0..route.segments().len() - 1 {
            let join = route.segment_end_m(k);
            assert!(sigmas.contains(&join), "join at {join} m is not sampled");
        }
    }

    #[test]
    fn chords_grow_where_the_curve_straightens() {
        let route = Route::coil_in(Spiral::new(0.55));
        let samples = route_samples(&route, -300.0, 0.0, &Flatness::DEFAULT);
        let chords: Vec<f64> = samples.windows(2).map(|w| w[1].0 - w[0].0).collect();
        let outer = chords[..10].iter().copied().fold(0.0, f64::max);
        let inner = chords[chords.len() - 10..]
            .iter()
            .copied()
            .fold(0.0, f64::max);
        // Far out (r ≈ 9 m) chords are tens of centimetres; at the centre a few centimetres.
        assert!(outer > 0.2 && outer > 5.0 * inner, "{outer} m vs {inner} m");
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
