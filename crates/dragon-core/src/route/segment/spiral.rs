//! A piece of an Archimedean spiral as a route segment: coiling in or out, about any centre,
//! turned and possibly reflected, so that it may turn either way.
//!
//! The segment is the spiral r = bθ of [`Spiral`] in its own frame (θ ≥ 0, counterclockwise
//! as θ grows), placed in the plane by a [`Placement`]: a rotation, or a rotation and a
//! reflection, then a translation. In its own frame a coil-in runs clockwise (θ falls) and a
//! coil-out counterclockwise; a reflection swaps the sense. Its natural parameter is θ, so
//! the chain solver never inverts the arc length except for the head.
//!
//! The chord solver is Newton on the polar chord equation when the anchor lies on the same
//! spiral, verified by a turning test, and a conservative march otherwise.

use std::f64::consts::FRAC_PI_2;

use glam::{DMat2, DVec2};

use super::{Anchor, Framed, Reach, SegmentChord, SegmentCurvature, SegmentCurve};
use crate::geometry::Spiral;

/// Conservative march steps before [`MARCH_MIN_STEP`] applies.
const MARCH_FREE_STEPS: usize = 64;

/// Smallest march step after [`MARCH_FREE_STEPS`], as a fraction of the chord, in arc.
const MARCH_MIN_STEP: f64 = 1e-4;

/// Residual target for chord solves on spirals, as |distance² − L²| relative to L².
const CHORD_REL_TOL: f64 = 1e-15;

/// An orthogonal map of the plane followed by a translation: where a shape's own frame lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// Rotation (determinant +1) or rotation with reflection (−1).
    pub linear: DMat2,
    /// Image of the frame's origin.
    pub offset_m: DVec2,
}

impl Placement {
    /// The identity: the shape's frame is the plane's.
    pub const IDENTITY: Placement = Placement {
        linear: DMat2::IDENTITY,
        offset_m: DVec2::ZERO,
    };

    /// Point reflection through the origin.
    pub const POINT_REFLECTION: Placement = Placement {
        linear: DMat2::from_cols(DVec2::new(-1.0, 0.0), DVec2::new(0.0, -1.0)),
        offset_m: DVec2::ZERO,
    };

    /// Rotation by `angle_rad`, reflected first (across the frame's x axis) if `reflect`,
    /// then moved to `offset_m`.
    pub fn new(angle_rad: f64, reflect: bool, offset_m: DVec2) -> Self {
        let (s, c) = angle_rad.sin_cos();
        let rotation = DMat2::from_cols(DVec2::new(c, s), DVec2::new(-s, c));
        let linear = if reflect {
            rotation * DMat2::from_cols(DVec2::X, DVec2::NEG_Y)
        } else {
            rotation
        };
        Self { linear, offset_m }
    }

    /// This placement after `self`: `outer ∘ self`.
    pub fn then(&self, outer: &Placement) -> Placement {
        Placement {
            linear: outer.linear * self.linear,
            offset_m: outer.point(self.offset_m),
        }
    }

    /// Whether the map reverses orientation.
    #[inline]
    pub fn reflects(&self) -> bool {
        self.linear.determinant() < 0.0
    }

    /// Image of a point.
    #[inline]
    pub fn point(&self, p: DVec2) -> DVec2 {
        self.linear * p + self.offset_m
    }

    /// Image of a direction.
    #[inline]
    pub fn vector(&self, v: DVec2) -> DVec2 {
        self.linear * v
    }
}

/// A piece of a placed Archimedean spiral, from θ = `theta_start_rad` to `theta_end_rad`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpiralSegment {
    /// The spiral in its own frame.
    pub spiral: Spiral,
    /// Where that frame lies.
    pub placement: Placement,
    /// Whether travel runs inwards (θ falls) rather than outwards.
    pub inward: bool,
    /// θ at the segment's start.
    pub theta_start_rad: f64,
    /// θ at the segment's end.
    pub theta_end_rad: f64,
}

impl SpiralSegment {
    /// The spiral's centre in the plane.
    pub fn centre(&self) -> DVec2 {
        self.placement.offset_m
    }

    /// Radius (distance from the centre) at θ.
    pub fn radius_m(&self, theta_rad: f64) -> f64 {
        self.spiral.radius_m(theta_rad)
    }

    /// θ limit of a backward search from `theta_from`, as a distance in θ.
    fn back_limit(&self, theta_from: f64, reach: Reach) -> f64 {
        match (self.inward, reach) {
            (true, Reach::LeadIn) => f64::INFINITY,
            (true, Reach::ToStart) => self.theta_start_rad - theta_from,
            (false, Reach::LeadIn) => theta_from,
            (false, Reach::ToStart) => theta_from - self.theta_start_rad,
        }
    }

    /// Walk backwards (against the motion) from θ = `theta_from` and return the first θ whose
    /// point lies at distance `chord_m` from `anchor`, within `limit` of θ.
    ///
    /// Fast path, for an anchor on this spiral at `theta_from`: Newton from the hint. Its root
    /// is accepted only when the tangent turns by less than π/2 between `theta_from` and the
    /// root: then every tangent lies within π/2 of the chord's direction, the chord grows
    /// strictly along the way, and the root is the first. Otherwise (an anchor elsewhere,
    /// or no hint) the root is reached by conservative marching, which cannot pass it: the
    /// chord changes no faster than the arc, so a point with chord c is at least L − c of arc
    /// from the root.
    fn solve_chord(
        &self,
        anchor: DVec2,
        on_segment: Option<Option<(f64, f64)>>,
        chord_m: f64,
        theta_from: f64,
        hint: Option<f64>,
        limit: f64,
    ) -> Option<Framed> {
        // Any guess will do for the fast path, since its root is verified; the arc-length
        // estimate L / |dP/dθ| serves when the caller has none.
        let guess = hint.unwrap_or_else(|| {
            chord_m / (self.spiral.b() * (1.0 + theta_from * theta_from).sqrt())
        });
        if guess.is_finite() && guess > 0.0 && guess < limit {
            // Polar form, with sines of small angles only, for an anchor on this spiral.
            if let Some(root) = on_segment
                .flatten()
                .and_then(|sc| self.polar_root(theta_from, sc, chord_m, guess, limit))
            {
                return Some(root);
            }
            if let Some(root) = self.newton_root(
                anchor,
                chord_m,
                theta_from,
                (0.0, f64::INFINITY),
                guess,
                limit,
            ) {
                // Tangent angle on r = bθ is θ + atan θ, so the turning is at most 2·Δθ.
                if 2.0 * (root.param - theta_from).abs() < FRAC_PI_2 {
                    return Some(root);
                }
            }
        }
        let (lo, hi) = self.march(anchor, chord_m, theta_from, limit)?;
        self.newton_root(
            anchor,
            chord_m,
            theta_from,
            (lo, hi.unwrap_or(f64::INFINITY)),
            lo,
            limit,
        )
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
        let (p, dp) = (
            b * q.theta * DVec2::new(q.cos, q.sin),
            b * DVec2::new(q.cos - q.theta * q.sin, q.sin + q.theta * q.cos),
        );
        (self.placement.point(p), self.placement.vector(dp))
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

    /// March from δ = 0 towards the first root: `(lo, hi)` with the chord below L at `lo`
    /// (within 1e-9·L of it) and, if the march stepped over the root, at or above L at `hi`;
    /// `None` if the segment ends first.
    ///
    /// Each step covers at most L − c of arc, which no root can hide in (the chord changes no
    /// faster than the arc). Where the chord grows slowly (it meets the tangent at nearly a
    /// right angle, near a fold) such steps shrink geometrically, so after [`MARCH_FREE_STEPS`]
    /// a step is at least [`MARCH_MIN_STEP`]·L of arc: a root is then bracketed rather than
    /// approached, and only two roots closer together than that step (a graze of the chord
    /// circle) could be passed.
    fn march(
        &self,
        anchor: DVec2,
        chord_m: f64,
        theta_from: f64,
        limit: f64,
    ) -> Option<(f64, Option<f64>)> {
        let dir = self.dir();
        let b = self.spiral.b();
        let mut delta = 0.0;
        let mut before = 0.0;
        for step in 0..100_000 {
            let theta = theta_from + dir * delta;
            let c = (self.frame(theta).position - anchor).length();
            let gap = chord_m - c;
            if gap < 0.0 {
                return Some((before, Some(delta)));
            }
            if gap <= 1e-9 * chord_m {
                return Some((delta, None));
            }
            // The spiral's speed |dP/dθ| = b√(1+θ²) is largest at the outer end of the step.
            let speed_max = if self.inward {
                let theta_far = theta + gap / (b * (1.0 + theta * theta).sqrt());
                b * (1.0 + theta_far * theta_far).sqrt()
            } else {
                b * (1.0 + theta * theta).sqrt()
            };
            let arc = if step < MARCH_FREE_STEPS {
                gap
            } else {
                gap.max(MARCH_MIN_STEP * chord_m)
            };
            before = delta;
            delta += arc / speed_max;
            if delta >= limit {
                // The segment's end may still lie past the root.
                let end = theta_from + dir * limit;
                let c = (self.frame(end).position - anchor).length();
                return (c >= chord_m).then_some((before, Some(limit)));
            }
        }
        None
    }

    /// Newton on the residual D² − L² in the offset δ behind `theta_from`, from `start`,
    /// safeguarded by the bracket [`lo`, `hi`] where the residual is negative at `lo`; an
    /// infinite `hi` is found by capped steps.
    fn newton_root(
        &self,
        anchor: DVec2,
        chord_m: f64,
        theta_from: f64,
        (lo, hi): (f64, f64),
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
        let (mut lo, mut hi) = (lo, hi);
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

impl SegmentCurve for SpiralSegment {
    #[inline]
    fn start_param(&self) -> f64 {
        self.theta_start_rad
    }
    #[inline]
    fn end_param(&self) -> f64 {
        self.theta_end_rad
    }
    #[inline]
    fn frame(&self, param: f64) -> Framed {
        let (sin, cos) = param.sin_cos();
        self.framed_near(
            Sample {
                theta: param,
                sin,
                cos,
            },
            0.0,
        )
    }
    fn arclen_between_m(&self, from: f64, to: f64) -> f64 {
        let d = self.spiral.arc_length_m(to) - self.spiral.arc_length_m(from);
        if self.inward { -d } else { d }
    }
    fn param_after(&self, from: f64, s_m: f64) -> Option<f64> {
        let dir = if self.inward { -1.0 } else { 1.0 };
        self.spiral
            .theta_at_arc_length(self.spiral.arc_length_m(from) + dir * s_m)
    }
}

impl SegmentCurvature for SpiralSegment {
    fn curvature_per_m(&self, param: f64) -> f64 {
        let t = param;
        // u·√u is u^1.5 without the cost of a general power.
        let u = 1.0 + t * t;
        let k = (2.0 + t * t) / (self.spiral.b() * (u * u.sqrt()));
        // In its own frame a coil-in turns clockwise and a coil-out counterclockwise.
        let k = if self.inward { -k } else { k };
        if self.placement.reflects() { -k } else { k }
    }
}

impl SegmentChord for SpiralSegment {
    #[inline]
    fn chord_behind(
        &self,
        anchor_m: DVec2,
        anchor: Anchor,
        chord_m: f64,
        from: f64,
        hint: Option<f64>,
        reach: Reach,
    ) -> Option<Framed> {
        let limit = self.back_limit(from, reach);
        let on_segment = match anchor {
            Anchor::OnSegment(sc) => Some(sc),
            Anchor::Elsewhere => None,
        };
        self.solve_chord(anchor_m, on_segment, chord_m, from, hint, limit)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::Segment;
    use crate::route::segment::checks::check_first_behind;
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

    fn segment(
        pitch_m: f64,
        inward: bool,
        placement: Placement,
        from_r: f64,
        to_r: f64,
    ) -> Segment {
        let spiral = Spiral::new(pitch_m);
        Segment::Spiral(SpiralSegment {
            spiral,
            placement,
            inward,
            theta_start_rad: spiral.theta_at_radius(from_r),
            theta_end_rad: spiral.theta_at_radius(to_r),
        })
    }

    #[test]
    fn chord_root_is_the_first_behind_on_placed_spirals() {
        let placements = [
            Placement::IDENTITY,
            Placement::POINT_REFLECTION,
            Placement::new(0.7, true, DVec2::new(3.0, -2.0)),
            Placement::new(-2.1, false, DVec2::new(-1.0, 5.0)),
        ];
        for placement in placements {
            for (pitch, inward, from_r, to_r) in [
                (0.55, true, 9.0, 2.0),
                (1.7, false, 4.5, 12.0),
                (0.3, true, 3.0, 0.5),
            ] {
                let seg = segment(pitch, inward, placement, from_r, to_r);
                for f in [0.1, 0.4, 0.7, 1.0] {
                    let from = seg.start_param() + f * (seg.end_param() - seg.start_param());
                    for chord in [0.5, 1.65, 2.86] {
                        check_first_behind(&seg, from, chord, Reach::ToStart);
                        check_first_behind(&seg, from, chord, Reach::LeadIn);
                    }
                }
            }
        }
    }

    #[test]
    fn tangent_and_curvature_match_finite_differences() {
        let seg = segment(
            1.3,
            false,
            Placement::new(1.0, true, DVec2::new(2.0, 1.0)),
            2.0,
            8.0,
        );
        let u = seg.param_after(seg.start_param(), 7.0).unwrap();
        let h = 1e-5;
        let a = seg.param_after(u, -h).unwrap();
        let b = seg.param_after(u, h).unwrap();
        let fd = (seg.point(b) - seg.point(a)) / (2.0 * h);
        let t = seg.tangent(u);
        assert_close(fd.x, t.x, 1e-8);
        assert_close(fd.y, t.y, 1e-8);
        let turn = seg.tangent(a).perp_dot(seg.tangent(b)) / (2.0 * h);
        assert_close(turn, seg.curvature_per_m(u), 1e-6);
    }
}
