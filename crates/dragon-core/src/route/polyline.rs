//! The route sampled as a polyline, by curvature rather than by a fixed step, to a
//! flatness tolerance: the one route sampler of the figures, the explorer and the floor plan.
//!
//! A chord of arc length h over a curve whose curvature stays below κ turns the tangent by at
//! most κh and strays from the curve by at most its sagitta, κh²/8. So each step is the
//! longest h that keeps both under the [`Flatness`] asked for. Tight spiral turns get short
//! chords, the wide outer coils and straight lines long ones, and every route join is a
//! sample, so no chord cuts a corner of the curvature. A drawing that rounds its coordinates
//! to whole device units is one more reason to prefer a few exact chords to many tiny ones:
//! tiny chords turn that rounding into a jagged line.

use std::cmp::Ordering;

use glam::DVec2;

use crate::route::{Route, Segment, SegmentCurvature, SegmentCurve};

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
    /// The default of the figures: 3° and 1 mm per chord, chords up to 1 m. One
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

/// How much shorter than allowed a step may be: the sampler takes the first step it finds
/// between (1 − slack) and 1 times the longest chord the flatness allows.
const STEP_SLACK: f64 = 0.02;

impl Route {
    /// The route between route arc lengths `from_sigma_m` and `to_sigma_m` as a polyline
    /// whose chords each turn and deviate from the route no more than `flatness` allows.
    ///
    /// Parts of the interval off the route (past a spiral's centre) are left out.
    ///
    /// ```
    /// use dragon_core::{Flatness, Route, Spiral};
    ///
    /// // The last 50 m of the contest coil, to its centre: every chord within 1 mm.
    /// let route = Route::coil_in(Spiral::new(0.55));
    /// let path = route.polyline(-50.0, 0.0, &Flatness::DEFAULT);
    /// assert!(path.len() > 50 && path.last().unwrap().length() < 1e-9);
    /// ```
    pub fn polyline(&self, from_sigma_m: f64, to_sigma_m: f64, flatness: &Flatness) -> Vec<DVec2> {
        self.polyline_samples(from_sigma_m, to_sigma_m, flatness)
            .into_iter()
            .map(|(_, p)| p)
            .collect()
    }

    /// The samples of [`Route::polyline`] with their route arc lengths σ.
    pub fn polyline_samples(
        &self,
        from_sigma_m: f64,
        to_sigma_m: f64,
        flatness: &Flatness,
    ) -> Vec<(f64, DVec2)> {
        let route = self;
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
        if to.partial_cmp(&from) != Some(Ordering::Greater) {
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
}

/// The natural parameter of segment `index` at route arc length σ (measured, as
/// [`Route::locate`] does, from the segment's finite end), or `None` off the route.
fn param_on(route: &Route, index: usize, sigma_m: f64) -> Option<f64> {
    let segment = &route.segments()[index];
    if index == 0 {
        segment.param_after(segment.end_param(), sigma_m - route.segment_end_m(0))
    } else {
        segment.param_after(
            segment.start_param(),
            sigma_m - route.segment_start_m(index),
        )
    }
}

/// Append samples of one segment's stretch from σ = `a_m` to `b_m` (both ends included; `a_m`
/// left out if it is already the last sample).
///
/// The steps are taken in the segment's own parameter and measured with its closed-form arc
/// length, so that no sample needs the inverse of the arc length (on a spiral a Newton
/// solve): each step's parameter comes from the metres per unit of parameter of the step
/// before, corrected until the step's true arc length is at most the step allowed.
fn sample_piece(
    route: &Route,
    a_m: f64,
    b_m: f64,
    flatness: &Flatness,
    out: &mut Vec<(f64, DVec2)>,
) {
    let Some(index) = route.locate(0.5 * (a_m + b_m)).map(|at| at.segment) else {
        return;
    };
    let segment = &route.segments()[index];
    let (Some(p_a), Some(p_b)) = (param_on(route, index, a_m), param_on(route, index, b_m)) else {
        return;
    };
    if out.last().is_none_or(|&(s, _)| s < a_m) {
        out.push((a_m, segment.point(p_a)));
    }
    if p_a == p_b {
        out.push((b_m, segment.point(p_b)));
        return;
    }
    let dir = (p_b - p_a).signum();
    let curvature = |param: f64| segment.curvature_per_m(param).abs();
    // Metres of route per unit of parameter, first on average over the stretch.
    let mut rate = (b_m - a_m) / (p_b - p_a).abs();
    let (mut sigma, mut p) = (a_m, p_a);
    while sigma < b_m {
        // The curvature bound must hold over the whole step, not only at its start: grow it
        // to the largest curvature seen at the step's middle and end and shorten the step
        // until it holds (on spirals, arcs and lines the curvature is monotone along a
        // segment, so the ends of a step bound it).
        let mut k = curvature(p);
        let mut next = (b_m, p_b);
        for _ in 0..16 {
            let h = flatness.step_m(k);
            next = step_of(segment, (sigma, p), (b_m, p_b), dir, h, &mut rate);
            let (s, q) = next;
            let k_max = curvature(q).max(curvature(0.5 * (p + q)));
            if k_max <= k * (1.0 + 1e-9) || s - sigma <= MIN_STEP_M {
                break;
            }
            k = k_max;
        }
        let (s, q) = next;
        if s.partial_cmp(&sigma) != Some(Ordering::Greater) {
            return;
        }
        out.push((s, segment.point(q)));
        sigma = s;
        p = q;
    }
}

/// One step of at most `h_m` metres from (σ, parameter) `from` towards the stretch's end
/// `to`: its σ and parameter. `rate_m` (metres per unit of parameter) is the guess it starts
/// from and is left at the step's own.
fn step_of(
    segment: &Segment,
    from: (f64, f64),
    to: (f64, f64),
    dir: f64,
    h_m: f64,
    rate_m: &mut f64,
) -> (f64, f64) {
    let ((sigma, p), (b_m, p_b)) = (from, to);
    // No sliver of a chord at the end: land on it when less than a step is left.
    if b_m - (sigma + h_m) < MIN_STEP_M {
        return to;
    }
    let mut dq = h_m * (1.0 - 0.5 * STEP_SLACK) / *rate_m;
    let mut best = None;
    for attempt in 0..64 {
        let q = p + dir * dq;
        if dir * (q - p_b) >= 0.0 {
            dq = (p_b - p).abs() * 0.5;
            continue;
        }
        let len = segment.arclen_between_m(p, q);
        if len.partial_cmp(&0.0) != Some(Ordering::Greater) {
            break;
        }
        *rate_m = len / dq;
        if len <= h_m {
            best = Some((sigma + len, q));
            // Within 2 % of the step allowed: long enough (a few more samples cost less
            // than more arc lengths).
            if len >= h_m * (1.0 - STEP_SLACK) {
                break;
            }
        }
        if best.is_some() && attempt >= 8 {
            break;
        }
        // Aim at the middle of the slack so that the next try lands in it; should the
        // guesses not settle, halve until one is short enough.
        dq = if attempt < 8 {
            h_m * (1.0 - 0.5 * STEP_SLACK) / *rate_m
        } else {
            0.5 * dq
        };
    }
    match best {
        Some((s, q)) if b_m - s >= MIN_STEP_M => (s, q),
        Some(_) => to,
        // The parameter does not advance (a degenerate segment): finish the stretch.
        None => to,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Spiral;

    #[test]
    fn route_polyline_stays_on_the_spiral() {
        let spiral = Spiral::new(0.55);
        let route = Route::coil_in(spiral);
        let pts = route.polyline(-200.0, 0.0, &Flatness::DEFAULT);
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
        let samples = route.polyline_samples(from_m, to_m, flatness);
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
                turn_rad =
                    turn_rad.max(crate::geometry::signed_angle_rad(t0, route.tangent(at)).abs());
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
        let g = crate::TurnGeometry::contest();
        let route = g.route();
        let flatness = Flatness::for_scale(55.0, 0.1, 0.0);
        check_flatness(&route, -40.0, g.length_m() + 40.0, &flatness);
        // Both joins of the arcs are samples.
        let sigmas: Vec<f64> = route
            .polyline_samples(-40.0, g.length_m() + 40.0, &flatness)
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
        let samples = route.polyline_samples(-300.0, 0.0, &Flatness::DEFAULT);
        let chords: Vec<f64> = samples.windows(2).map(|w| w[1].0 - w[0].0).collect();
        let outer = chords[..10].iter().copied().fold(0.0, f64::max);
        let inner = chords[chords.len() - 10..]
            .iter()
            .copied()
            .fold(0.0, f64::max);
        // Far out (r ≈ 9 m) chords are tens of centimetres; at the centre a few centimetres.
        assert!(outer > 0.2 && outer > 5.0 * inner, "{outer} m vs {inner} m");
    }
}
