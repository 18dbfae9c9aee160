//! A circular arc, traversed at unit speed from its start, turning left (counterclockwise)
//! or right (clockwise).
//!
//! The points of its circle at distance L from an anchor are the intersections of two
//! circles, in closed form; the route segment (`segment::arc`) picks the first one behind.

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

    /// The two points of the arc's circle at distance `chord_m` from `anchor` (the
    /// intersections of two circles), or `None` if the circles do not meet.
    pub fn circle_points_at(&self, anchor: DVec2, chord_m: f64) -> Option<[DVec2; 2]> {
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
        Some([base + h * perp, base - h * perp])
    }

    /// Arc position (in `[0, 2πR)`) of the point of the circle in the direction of `q`.
    pub fn position_of(&self, q: DVec2) -> f64 {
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
    fn circle_points_lie_on_the_circle_at_the_chord() {
        let a = quarter(2.5);
        let anchor = a.point(6.0);
        for q in a.circle_points_at(anchor, 2.0).unwrap() {
            assert_close((q - a.centre).length(), 3.0, 1e-13);
            assert_close((q - anchor).length(), 2.0, 1e-13);
        }
        assert!(a.circle_points_at(anchor, 7.0).is_none());
    }
}
