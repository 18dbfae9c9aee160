//! A route: the planar path the handles ride, as a sequence of segments parameterised by a
//! single arc length σ (metres) that grows in the direction of motion.
//!
//! Each segment keeps its own natural parameter (θ on a spiral, arc length on an arc), so
//! that handle placement never has to invert the spiral's arc length except for the head.
//! A [`RoutePoint`] names a segment and that natural parameter. The chord query
//! [`Route::chord_behind`] walks backwards segment by segment, so a follower may lie on an
//! earlier segment than its predecessor.

use std::f64::consts::FRAC_PI_2;

use glam::DVec2;

use crate::arc::Arc;
use crate::spiral::Spiral;

/// Residual target for chord solves on spirals, as |distance² − L²| relative to L².
const CHORD_REL_TOL: f64 = 1e-15;

/// A spiral piece of a route: the part of a (possibly mirrored) spiral with θ ≥ `theta_join_rad`.
///
/// The join end (θ = `theta_join_rad`) is where the piece meets the rest of the route. A coil-in
/// piece runs towards the join (σ grows as θ falls) and ends there; a coil-out piece starts at
/// the join and runs outwards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpiralPiece {
    /// The spiral.
    pub spiral: Spiral,
    /// Point reflection through the centre (the coil-out spiral of the turnaround).
    pub mirrored: bool,
    /// Whether motion runs inwards (coil in) rather than outwards (coil out).
    pub inward: bool,
    /// Polar angle of the join end.
    pub theta_join_rad: f64,
}

impl SpiralPiece {
    #[inline]
    fn sign(&self) -> f64 {
        if self.mirrored { -1.0 } else { 1.0 }
    }

    /// Point at θ.
    #[inline]
    pub fn point(&self, theta_rad: f64) -> DVec2 {
        self.sign() * self.spiral.point(theta_rad)
    }

    /// Point and unit tangent in the direction of motion at θ, sharing one sine and cosine.
    #[inline]
    pub fn point_and_tangent(&self, theta_rad: f64) -> (DVec2, DVec2) {
        let (p, dp) = self.spiral.point_and_derivative(theta_rad);
        let t = self.sign() * dp.normalize();
        (self.sign() * p, if self.inward { -t } else { t })
    }

    /// Unit tangent in the direction of motion at θ.
    #[inline]
    pub fn tangent(&self, theta_rad: f64) -> DVec2 {
        let d = self.sign() * self.spiral.derivative(theta_rad).normalize();
        if self.inward { -d } else { d }
    }

    /// Arc length from the join to θ (non-negative).
    #[inline]
    pub fn distance_from_join_m(&self, theta_rad: f64) -> f64 {
        self.spiral.arc_length_m(theta_rad) - self.spiral.arc_length_m(self.theta_join_rad)
    }

    /// Walk backwards (against the motion) from θ = `theta_from` and return the first θ whose
    /// point lies at distance `chord_m` from `anchor`. `anchor` must be closer than `chord_m`
    /// to the point at `theta_from`. `hint` is a guess of |Δθ| (e.g. the previous bench's).
    ///
    /// Fast path: Newton from the hint. Its root is accepted only when the tangent turns by
    /// less than π/2 between `theta_from` and the root: then every tangent lies within π/2 of
    /// the chord's direction, the chord grows strictly along the way, and the root is the first.
    /// Otherwise (and without a hint) the root is reached by conservative marching, which
    /// cannot pass it: the chord changes no faster than the arc, so a point with chord c is at
    /// least L − c of arc from the root.
    fn chord_behind(
        &self,
        anchor: DVec2,
        anchor_sin_cos: Option<(f64, f64)>,
        chord_m: f64,
        theta_from: f64,
        hint: Option<f64>,
    ) -> Option<Framed> {
        // Backwards is outwards on a coil-in piece, inwards (to the join) on a coil-out piece.
        let limit = if self.inward {
            f64::INFINITY
        } else {
            theta_from - self.theta_join_rad
        };
        // Any guess will do for the fast path, since its root is verified; the arc-length
        // estimate L / |dP/dθ| serves when the caller has none.
        let guess = hint.unwrap_or_else(|| {
            chord_m / (self.spiral.b() * (1.0 + theta_from * theta_from).sqrt())
        });
        if guess.is_finite() && guess > 0.0 && guess < limit {
            // The anchor on this very spiral: solve in polar form, with sines of small angles only.
            if let Some(root) =
                anchor_sin_cos.and_then(|sc| self.polar_root(theta_from, sc, chord_m, guess, limit))
            {
                return Some(root);
            }
            if let Some(root) = self.newton_root(anchor, chord_m, theta_from, 0.0, guess, limit) {
                // Tangent angle on r = bθ is θ + atan θ, so the turning is at most 2·Δθ.
                if 2.0 * (root.param - theta_from).abs() < FRAC_PI_2 {
                    return Some(root);
                }
            }
        }
        let lo = self.march(anchor, chord_m, theta_from, limit)?;
        self.newton_root(anchor, chord_m, theta_from, lo, lo, limit)
    }

    #[inline]
    fn dir(&self) -> f64 {
        if self.inward { 1.0 } else { -1.0 }
    }

    /// θ, sin θ and cos θ at offset δ behind `theta_from`.
    #[inline]
    fn sample(&self, theta_from: f64, delta: f64) -> Sample {
        let theta = theta_from + self.dir() * delta;
        let (sin, cos) = theta.sin_cos();
        Sample { theta, sin, cos }
    }

    /// Point and dP/dθ (in the spiral's own sense, before mirroring) of a sample.
    #[inline]
    fn point_and_derivative(&self, q: Sample) -> (DVec2, DVec2) {
        let b = self.spiral.b();
        let sign = self.sign();
        (
            sign * b * q.theta * DVec2::new(q.cos, q.sin),
            sign * b * DVec2::new(q.cos - q.theta * q.sin, q.sin + q.theta * q.cos),
        )
    }

    /// The root at θ = `q.theta + ε` for a tiny ε, with its point and tangent, from the sine
    /// and cosine already known at `q` (angle addition to second order: the error is O(ε³)).
    #[inline]
    fn framed_near(&self, q: Sample, epsilon: f64) -> Framed {
        let (e2, theta) = (0.5 * epsilon * epsilon, q.theta + epsilon);
        let near = Sample {
            theta,
            sin: q.sin + q.cos * epsilon - q.sin * e2,
            cos: q.cos - q.sin * epsilon - q.cos * e2,
        };
        let (position, dp) = self.point_and_derivative(near);
        let t = dp.normalize();
        Framed {
            param: theta,
            position,
            tangent: if self.inward { -t } else { t },
            sin_cos: Some((near.sin, near.cos)),
        }
    }

    /// Fast path for an anchor on this spiral at θ₁ = `theta_from` (with its sine and cosine):
    /// Newton on the polar chord equation in Δ = |θ₂ − θ₁|,
    /// (L/b)² = Δ² + 4θ₁θ₂ sin²(Δ/2), written so that nothing cancels. The root is accepted only
    /// under the turning test of [`SpiralPiece::chord_behind`]; `None` leaves it to the general path.
    fn polar_root(
        &self,
        theta_from: f64,
        (sin1, cos1): (f64, f64),
        chord_m: f64,
        guess: f64,
        limit: f64,
    ) -> Option<Framed> {
        let dir = self.dir();
        let b = self.spiral.b();
        let target = (chord_m / b) * (chord_m / b);
        let t1 = theta_from;
        let mut delta = guess;
        for _ in 0..30 {
            if !(delta > 0.0 && delta < limit && 2.0 * delta < FRAC_PI_2) {
                return None;
            }
            let t2 = t1 + dir * delta;
            let (sh, ch) = small_sin_cos(0.5 * delta);
            let f = delta * delta + 4.0 * t1 * t2 * sh * sh - target;
            let df = 2.0 * delta + 4.0 * t1 * dir * sh * sh + 4.0 * t1 * t2 * sh * ch;
            if df.is_nan() || df <= 0.0 {
                return None;
            }
            let step = f / df;
            // Newton converges quadratically: a last step under 1e-7 m of arc leaves an error
            // under 1e-14 m (see `newton_root`), so take it without another evaluation.
            if (step * b) * (step * b) * (1.0 + t2 * t2) < 1e-14 {
                let final_delta = delta - step;
                if !(final_delta > 0.0 && 2.0 * final_delta < FRAC_PI_2) {
                    return None;
                }
                // sin and cos of Δ by the double angle, then of Δ − step to second order.
                let (sd, cd) = (2.0 * sh * ch, 1.0 - 2.0 * sh * sh);
                let (e, e2) = (-step, 0.5 * step * step);
                let (sd, cd) = (sd + cd * e - sd * e2, cd - sd * e - cd * e2);
                // θ₂ = θ₁ + dir·Δ by angle addition.
                let sin2 = sin1 * cd + dir * cos1 * sd;
                let cos2 = cos1 * cd - dir * sin1 * sd;
                let q = Sample {
                    theta: t1 + dir * final_delta,
                    sin: sin2,
                    cos: cos2,
                };
                return Some(self.framed_near(q, 0.0));
            }
            delta -= step;
        }
        None
    }

    /// Conservative march from δ = 0 to just short of the first root (within 1e-9·L of chord),
    /// or `None` if the piece ends first. Each step covers at most L − c of arc.
    fn march(&self, anchor: DVec2, chord_m: f64, theta_from: f64, limit: f64) -> Option<f64> {
        let dir = self.dir();
        let b = self.spiral.b();
        let mut delta = 0.0;
        for _ in 0..100_000 {
            let theta = theta_from + dir * delta;
            let c = (self.point(theta) - anchor).length();
            let gap = chord_m - c;
            if gap <= 1e-9 * chord_m {
                return Some(delta);
            }
            // The spiral's speed |dP/dθ| = b√(1+θ²) is largest at the outer end of the step.
            let speed_max = if self.inward {
                let theta_far = theta + gap / (b * (1.0 + theta * theta).sqrt());
                b * (1.0 + theta_far * theta_far).sqrt()
            } else {
                b * (1.0 + theta * theta).sqrt()
            };
            delta += gap / speed_max;
            if delta >= limit {
                return None;
            }
        }
        None
    }

    /// Newton on the residual D² − L² in the offset δ behind `theta_from`, from `start`,
    /// safeguarded by the bracket [`lo`, hi] where the residual is negative at `lo`; `hi` is
    /// found by capped steps if not known.
    fn newton_root(
        &self,
        anchor: DVec2,
        chord_m: f64,
        theta_from: f64,
        lo: f64,
        start: f64,
        limit: f64,
    ) -> Option<Framed> {
        let l2 = chord_m * chord_m;
        let tol = CHORD_REL_TOL * l2;
        let dir = self.dir();
        let residual = |q: Sample| {
            let (p, dp) = self.point_and_derivative(q);
            let d = p - anchor;
            (d.length_squared() - l2, 2.0 * dir * d.dot(dp), dp.length())
        };
        let (mut lo, mut hi) = (lo, f64::INFINITY);
        let mut delta = start;
        for _ in 0..200 {
            if delta >= limit {
                let (f_end, _, _) = residual(self.sample(theta_from, limit));
                if f_end < 0.0 {
                    return None;
                }
                hi = hi.min(limit);
                delta = 0.5 * (lo + hi);
            }
            let q = self.sample(theta_from, delta);
            let (f, df, speed) = residual(q);
            if f.abs() <= tol {
                return Some(self.framed_near(q, 0.0));
            }
            if f < 0.0 {
                lo = delta;
            } else {
                hi = delta;
            }
            let newton = delta - f / df;
            let newton_ok = df > 0.0 && newton > lo && newton < hi;
            // Newton converges quadratically: after a step of Δs metres of arc the error is
            // about Δs²/(2L cos α). Below 1e-7 m of arc that is under 1e-14 m, so take the
            // step without another evaluation.
            if newton_ok && (newton - delta).abs() * speed < 1e-7 {
                return Some(self.framed_near(q, dir * (newton - delta)));
            }
            // Half a chord of arc: Newton may not leap further than that before a bracket exists.
            let cap = 0.5 * chord_m / speed;
            let next = if newton_ok && (hi.is_finite() || newton <= lo + cap) {
                newton
            } else if hi.is_finite() {
                0.5 * (lo + hi)
            } else {
                lo + cap
            };
            if (next - delta).abs() <= 2.0 * f64::EPSILON * q.theta.abs().max(1.0) {
                return Some(self.framed_near(q, dir * (next - delta)));
            }
            delta = next;
        }
        Some(self.framed_near(self.sample(theta_from, delta), 0.0))
    }
}

/// sin x and cos x for |x| ≤ π/8, the half-angles the polar chord solver meets, by their
/// Taylor series to x¹⁷ and x¹⁶: the first omitted terms are below 1e-21, so the result is as
/// exact as the library's, without its argument reduction.
#[inline]
fn small_sin_cos(x: f64) -> (f64, f64) {
    debug_assert!(x.abs() <= std::f64::consts::FRAC_PI_8 + 1e-12);
    let x2 = x * x;
    // In x², coefficients (−1)ᵏ/(2k+1)! and (−1)ᵏ/(2k)!.
    let sin_series = [
        1.0,
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
        -1.0 / 1_307_674_368_000.0,
        1.0 / 355_687_428_096_000.0,
    ];
    let cos_series = [
        1.0,
        -1.0 / 2.0,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40_320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
        -1.0 / 87_178_291_200.0,
        1.0 / 20_922_789_888_000.0,
    ];
    // Estrin's scheme: a shallower chain of dependent multiply-adds than Horner's, which
    // matters because every handle's solve waits on its predecessor's.
    let (x4, x8) = (x2 * x2, x2 * x2 * x2 * x2);
    let x16 = x8 * x8;
    let estrin = |c: &[f64; 9]| {
        let p01 = c[0] + c[1] * x2;
        let p23 = c[2] + c[3] * x2;
        let p45 = c[4] + c[5] * x2;
        let p67 = c[6] + c[7] * x2;
        (p01 + p23 * x4) + (p45 + p67 * x4) * x8 + c[8] * x16
    };
    (x * estrin(&sin_series), estrin(&cos_series))
}

/// θ with its sine and cosine.
#[derive(Clone, Copy, Debug)]
struct Sample {
    theta: f64,
    sin: f64,
    cos: f64,
}

/// A place found by a chord query, with its position and unit tangent (direction of motion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framed {
    /// The segment's natural parameter.
    pub param: f64,
    /// Position.
    pub position: DVec2,
    /// Unit tangent in the direction of motion.
    pub tangent: DVec2,
    /// (sin θ, cos θ) of the parameter on a spiral piece, so the next chord query on the same
    /// spiral needs no sine of a large angle; `None` on arcs.
    pub sin_cos: Option<(f64, f64)>,
}

/// An arc piece of a route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArcPiece {
    /// The arc, traversed from its start in the direction of motion.
    pub arc: Arc,
}

/// One segment of a route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Segment {
    /// A piece of an Archimedean spiral.
    Spiral(SpiralPiece),
    /// A circular arc.
    Arc(ArcPiece),
}

/// A place on a route: a segment index and that segment's natural parameter
/// (θ in radians on a spiral, arc length in metres from the arc's start on an arc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoutePoint {
    /// Index of the segment in [`Route::segments`].
    pub segment: usize,
    /// Natural parameter on that segment.
    pub param: f64,
}

/// A segment placed on the route's σ axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlacedSegment {
    /// The geometry.
    pub segment: Segment,
    /// σ at the segment's start (−∞ for a coil-in spiral).
    pub sigma_start_m: f64,
    /// σ at the segment's end (+∞ for a coil-out spiral).
    pub sigma_end_m: f64,
}

/// A route made of consecutive segments along one arc-length axis σ.
#[derive(Clone, Debug, PartialEq)]
pub struct Route {
    segments: Vec<PlacedSegment>,
}

impl Route {
    /// The coil-in spiral alone, all the way to the centre. σ = 0 at the centre and σ < 0 before.
    pub fn coil_in(spiral: Spiral) -> Self {
        Self {
            segments: vec![PlacedSegment {
                segment: Segment::Spiral(SpiralPiece {
                    spiral,
                    mirrored: false,
                    inward: true,
                    theta_join_rad: 0.0,
                }),
                sigma_start_m: f64::NEG_INFINITY,
                sigma_end_m: 0.0,
            }],
        }
    }

    /// Coil in along `spiral` to θ = `theta_entry_rad` (σ = 0 there), follow the arcs, then
    /// coil out along the mirrored spiral from θ = `theta_entry_rad`.
    ///
    /// The caller is responsible for tangency at the joins; see `TurnGeometry`.
    pub fn with_turn(spiral: Spiral, theta_entry_rad: f64, arcs: &[Arc]) -> Self {
        let mut segments = vec![PlacedSegment {
            segment: Segment::Spiral(SpiralPiece {
                spiral,
                mirrored: false,
                inward: true,
                theta_join_rad: theta_entry_rad,
            }),
            sigma_start_m: f64::NEG_INFINITY,
            sigma_end_m: 0.0,
        }];
        let mut sigma = 0.0;
        for arc in arcs {
            let end = sigma + arc.length_m();
            segments.push(PlacedSegment {
                segment: Segment::Arc(ArcPiece { arc: *arc }),
                sigma_start_m: sigma,
                sigma_end_m: end,
            });
            sigma = end;
        }
        segments.push(PlacedSegment {
            segment: Segment::Spiral(SpiralPiece {
                spiral,
                mirrored: true,
                inward: false,
                theta_join_rad: theta_entry_rad,
            }),
            sigma_start_m: sigma,
            sigma_end_m: f64::INFINITY,
        });
        Self { segments }
    }

    /// The segments in route order.
    pub fn segments(&self) -> &[PlacedSegment] {
        &self.segments
    }

    /// Largest σ the route reaches (0 at the centre for [`Route::coil_in`], +∞ with a turn).
    pub fn sigma_end_m(&self) -> f64 {
        self.segments.last().map_or(0.0, |s| s.sigma_end_m)
    }

    /// The place at route arc length σ, or `None` beyond the route's end.
    pub fn locate(&self, sigma_m: f64) -> Option<RoutePoint> {
        if !sigma_m.is_finite() || sigma_m > self.sigma_end_m() {
            return None;
        }
        let index = self
            .segments
            .iter()
            .position(|s| sigma_m <= s.sigma_end_m)
            .unwrap_or(self.segments.len() - 1);
        let placed = &self.segments[index];
        let param = match placed.segment {
            Segment::Spiral(p) => {
                let join_arc = p.spiral.arc_length_m(p.theta_join_rad);
                let from_join = if p.inward {
                    placed.sigma_end_m - sigma_m
                } else {
                    sigma_m - placed.sigma_start_m
                };
                p.spiral
                    .theta_at_arc_length(join_arc + from_join.max(0.0))?
            }
            Segment::Arc(_) => (sigma_m - placed.sigma_start_m).max(0.0),
        };
        Some(RoutePoint {
            segment: index,
            param,
        })
    }

    /// Route arc length σ of a place.
    pub fn sigma_m(&self, at: RoutePoint) -> f64 {
        let placed = &self.segments[at.segment];
        match placed.segment {
            Segment::Spiral(p) => {
                let from_join = p.distance_from_join_m(at.param);
                if p.inward {
                    placed.sigma_end_m - from_join
                } else {
                    placed.sigma_start_m + from_join
                }
            }
            Segment::Arc(_) => placed.sigma_start_m + at.param,
        }
    }

    /// Position of a place.
    #[inline]
    pub fn point(&self, at: RoutePoint) -> DVec2 {
        match self.segments[at.segment].segment {
            Segment::Spiral(p) => p.point(at.param),
            Segment::Arc(a) => a.arc.point(at.param),
        }
    }

    /// Unit tangent in the direction of motion at a place.
    #[inline]
    pub fn tangent(&self, at: RoutePoint) -> DVec2 {
        match self.segments[at.segment].segment {
            Segment::Spiral(p) => p.tangent(at.param),
            Segment::Arc(a) => a.arc.tangent(at.param),
        }
    }

    /// Position and unit tangent (direction of motion) of a place, computed together.
    #[inline]
    pub fn point_and_tangent(&self, at: RoutePoint) -> (DVec2, DVec2) {
        match self.segments[at.segment].segment {
            Segment::Spiral(p) => p.point_and_tangent(at.param),
            Segment::Arc(a) => a.arc.point_and_tangent(at.param),
        }
    }

    /// Position, unit tangent and (on spirals) the sine and cosine of θ at a place.
    pub fn frame(&self, at: RoutePoint) -> Framed {
        let (position, tangent) = self.point_and_tangent(at);
        let sin_cos = match self.segments[at.segment].segment {
            Segment::Spiral(_) => Some(at.param.sin_cos()),
            Segment::Arc(_) => None,
        };
        Framed {
            param: at.param,
            position,
            tangent,
            sin_cos,
        }
    }

    /// Signed curvature (1/m, positive turning left) at a place.
    pub fn curvature_per_m(&self, at: RoutePoint) -> f64 {
        match self.segments[at.segment].segment {
            Segment::Spiral(p) => {
                let t = at.param;
                let k = (2.0 + t * t) / (p.spiral.b() * (1.0 + t * t).powf(1.5));
                // Inward motion on the unmirrored spiral turns clockwise; reflection keeps the sense.
                if p.inward { -k } else { k }
            }
            Segment::Arc(a) => a.arc.curvature_per_m(),
        }
    }

    /// The first place behind `from` (against the motion) at straight-line distance `chord_m`
    /// from `anchor`, which must be the point at `from`. `hint` is a guess of the natural
    /// parameter's step, used on spirals to start Newton close to the root.
    ///
    /// Returns `None` if the route has no such place behind (it ran out of route).
    pub fn chord_behind(
        &self,
        from: RoutePoint,
        anchor: DVec2,
        chord_m: f64,
        hint: Option<f64>,
    ) -> Option<RoutePoint> {
        let anchor = Framed {
            param: from.param,
            position: anchor,
            tangent: DVec2::ZERO,
            sin_cos: None,
        };
        self.chord_behind_framed(from, &anchor, chord_m, hint)
            .map(|(at, _)| at)
    }

    /// [`Route::chord_behind`], also giving the place's position and unit tangent, which the
    /// solver has at hand anyway.
    ///
    /// `anchor` is the place at `from`, as [`Route::frame`] or an earlier query gives it.
    pub fn chord_behind_framed(
        &self,
        from: RoutePoint,
        anchor: &Framed,
        chord_m: f64,
        hint: Option<f64>,
    ) -> Option<(RoutePoint, Framed)> {
        let mut index = from.segment;
        let mut param = from.param;
        let mut hint = hint;
        let mut anchor_sin_cos = anchor.sin_cos;
        let anchor = anchor.position;
        loop {
            let found = match self.segments[index].segment {
                Segment::Spiral(p) => p.chord_behind(anchor, anchor_sin_cos, chord_m, param, hint),
                Segment::Arc(a) => a.arc.chord_behind(anchor, chord_m, param).map(|s| {
                    let (position, tangent) = a.arc.point_and_tangent(s);
                    Framed {
                        param: s,
                        position,
                        tangent,
                        sin_cos: None,
                    }
                }),
            };
            if let Some(found) = found {
                return Some((
                    RoutePoint {
                        segment: index,
                        param: found.param,
                    },
                    found,
                ));
            }
            if index == 0 {
                return None;
            }
            // Continue on the previous segment from its far end (the join with this one).
            index -= 1;
            hint = None;
            anchor_sin_cos = None;
            param = match self.segments[index].segment {
                Segment::Spiral(p) => p.theta_join_rad,
                Segment::Arc(a) => a.arc.length_m(),
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::assert_close;

    #[test]
    fn small_sin_cos_matches_the_library() {
        for k in -400..=400 {
            let x = std::f64::consts::FRAC_PI_8 * f64::from(k) / 400.0;
            let (s, c) = small_sin_cos(x);
            assert_close(s, x.sin(), 2e-16);
            assert_close(c, x.cos(), 2e-16);
        }
    }

    #[test]
    fn locate_and_sigma_round_trip_on_the_coil_in_spiral() {
        let route = Route::coil_in(Spiral::new(0.55));
        for sigma in [-400.0, -10.0, -0.5] {
            let at = route.locate(sigma).unwrap();
            assert_close(route.sigma_m(at), sigma, 1e-10);
        }
        assert!(route.locate(0.1).is_none());
    }

    #[test]
    fn coil_in_tangent_points_along_growing_sigma() {
        let route = Route::coil_in(Spiral::new(0.55));
        let h = 1e-6;
        let a = route.point(route.locate(-100.0 - h).unwrap());
        let b = route.point(route.locate(-100.0 + h).unwrap());
        let t = route.tangent(route.locate(-100.0).unwrap());
        let fd = (b - a) / (2.0 * h);
        assert_close(fd.x, t.x, 1e-6);
        assert_close(fd.y, t.y, 1e-6);
    }

    #[test]
    fn chord_behind_on_spiral_is_exact_and_behind() {
        let route = Route::coil_in(Spiral::new(0.55));
        let from = route.locate(-300.0).unwrap();
        let anchor = route.point(from);
        let back = route.chord_behind(from, anchor, 1.65, None).unwrap();
        assert!((route.point(back) - anchor).length() - 1.65 < 1e-13);
        assert!(route.sigma_m(back) < -300.0);
        assert!(route.sigma_m(back) > -300.0 - 1.7);
    }
}
