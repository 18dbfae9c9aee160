//! A circular arc, traversed at unit speed from its start, turning left (counterclockwise)
//! or right (clockwise).
//!
//! The chord query is closed-form: the points of the arc at distance L from an anchor are
//! the intersections of two circles.

use glam::DVec2;

/// A circular arc given by centre, radius, start angle and signed sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arc {
    /// Centre of the circle.
    pub centre: DVec2,
    /// Radius in metres.
    pub radius_m: f64,
    /// Polar angle of the start point around the centre.
    pub start_angle_rad: f64,
    /// Signed angle swept: positive turns counterclockwise, negative clockwise.
    pub sweep_rad: f64,
}

impl Arc {
    /// Length of the arc in metres.
    #[inline]
    pub fn length_m(&self) -> f64 {
        self.radius_m * self.sweep_rad.abs()
    }

    #[inline]
    fn turn_sign(&self) -> f64 {
        if self.sweep_rad >= 0.0 { 1.0 } else { -1.0 }
    }

    /// Polar angle around the centre after travelling `s_m` along the arc.
    #[inline]
    pub fn angle_at(&self, s_m: f64) -> f64 {
        self.start_angle_rad + self.turn_sign() * s_m / self.radius_m
    }

    /// Point after travelling `s_m` from the start.
    #[inline]
    pub fn point(&self, s_m: f64) -> DVec2 {
        let (sn, cs) = self.angle_at(s_m).sin_cos();
        self.centre + self.radius_m * DVec2::new(cs, sn)
    }

    /// Unit tangent in the direction of travel after `s_m`.
    #[inline]
    pub fn tangent(&self, s_m: f64) -> DVec2 {
        let (sn, cs) = self.angle_at(s_m).sin_cos();
        self.turn_sign() * DVec2::new(-sn, cs)
    }

    /// Point and unit tangent after `s_m`, sharing one sine and cosine.
    #[inline]
    pub fn point_and_tangent(&self, s_m: f64) -> (DVec2, DVec2) {
        let (sn, cs) = self.angle_at(s_m).sin_cos();
        let radial = DVec2::new(cs, sn);
        (
            self.centre + self.radius_m * radial,
            self.turn_sign() * radial.perp(),
        )
    }

    /// Curvature (1/m), signed positive for a left turn.
    #[inline]
    pub fn curvature_per_m(&self) -> f64 {
        self.turn_sign() / self.radius_m
    }

    /// The largest arc position s in `[0, s_max_m]` whose point lies at distance `chord_m`
    /// from `anchor`, i.e. the first such point met when walking backwards from `s_max_m`.
    pub fn chord_behind(&self, anchor: DVec2, chord_m: f64, s_max_m: f64) -> Option<f64> {
        let to_anchor = anchor - self.centre;
        let d = to_anchor.length();
        let r = self.radius_m;
        if d == 0.0 || d > r + chord_m || d < (r - chord_m).abs() {
            return None;
        }
        let u = to_anchor / d;
        let a = (d * d + r * r - chord_m * chord_m) / (2.0 * d);
        let h = (r * r - a * a).max(0.0).sqrt();
        let base = self.centre + a * u;
        let perp = u.perp();
        let s_max = s_max_m.min(self.length_m());
        // Allow a rounding hair at either end so a root sitting on a join is not lost.
        let tol = 1e-12 * (1.0 + self.length_m());
        let mut best: Option<f64> = None;
        for q in [base + h * perp, base - h * perp] {
            let s = self.position_of(q);
            let s = if s > self.length_m() + tol && s > std::f64::consts::TAU * r - tol {
                0.0 // just before the start, wrapped around
            } else {
                s
            };
            if s <= s_max + tol && best.is_none_or(|b| s > b) {
                best = Some(s.min(s_max));
            }
        }
        best
    }

    /// Arc position (in `[0, 2πR)`) of the point of the circle in the direction of `q`.
    fn position_of(&self, q: DVec2) -> f64 {
        let v = q - self.centre;
        let angle = v.y.atan2(v.x);
        let delta =
            (self.turn_sign() * (angle - self.start_angle_rad)).rem_euclid(std::f64::consts::TAU);
        delta * self.radius_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::assert_close;

    fn quarter(sweep: f64) -> Arc {
        Arc {
            centre: DVec2::new(1.0, 2.0),
            radius_m: 3.0,
            start_angle_rad: 0.3,
            sweep_rad: sweep,
        }
    }

    #[test]
    fn tangent_is_derivative_of_point() {
        for sweep in [2.0, -2.0] {
            let a = quarter(sweep);
            let h = 1e-6;
            let fd = (a.point(1.0 + h) - a.point(1.0 - h)) / (2.0 * h);
            assert_close(fd.x, a.tangent(1.0).x, 1e-8);
            assert_close(fd.y, a.tangent(1.0).y, 1e-8);
        }
    }

    #[test]
    fn chord_behind_finds_the_nearest_point_back() {
        for sweep in [2.5, -2.5] {
            let a = quarter(sweep);
            let s_anchor = 6.0;
            let anchor = a.point(s_anchor);
            let s = a.chord_behind(anchor, 2.0, s_anchor).unwrap();
            assert!(s < s_anchor);
            assert_close((a.point(s) - anchor).length(), 2.0, 1e-13);
            // The nearest root behind is at arc distance 2R asin(L/2R).
            assert_close(s_anchor - s, 2.0 * 3.0 * (1.0f64 / 3.0).asin(), 1e-12);
        }
    }

    #[test]
    fn chord_longer_than_the_arc_reach_has_no_point() {
        let a = quarter(0.2);
        assert!(a.chord_behind(a.point(0.6), 2.0, 0.6).is_none());
    }
}
