//! The Archimedean spiral r = bθ with b = pitch / 2π, its closed-form arc length and the
//! Newton inverse of that arc length.
//!
//! The spiral is described in its own polar angle θ ≥ 0. A *mirrored* spiral is the point
//! reflection through the centre, which is the coil-out path of the turnaround.

use glam::DVec2;

/// An Archimedean spiral r = bθ centred on the origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spiral {
    /// Distance between successive turns, in metres.
    pub pitch_m: f64,
}

impl Spiral {
    /// A spiral of the given pitch (metres between turns).
    pub fn new(pitch_m: f64) -> Self {
        Self { pitch_m }
    }

    /// The constant b of r = bθ, in metres per radian.
    #[inline]
    pub fn b(&self) -> f64 {
        self.pitch_m / std::f64::consts::TAU
    }

    /// Radius at polar angle θ.
    #[inline]
    pub fn radius_m(&self, theta_rad: f64) -> f64 {
        self.b() * theta_rad
    }

    /// Polar angle at which the spiral reaches radius r.
    #[inline]
    pub fn theta_at_radius(&self, radius_m: f64) -> f64 {
        radius_m / self.b()
    }

    /// Point of the spiral at polar angle θ.
    #[inline]
    pub fn point(&self, theta_rad: f64) -> DVec2 {
        let (s, c) = theta_rad.sin_cos();
        self.b() * theta_rad * DVec2::new(c, s)
    }

    /// dP/dθ, pointing towards growing θ (outwards). Its length is b√(1+θ²).
    #[inline]
    pub fn derivative(&self, theta_rad: f64) -> DVec2 {
        let (s, c) = theta_rad.sin_cos();
        self.b() * DVec2::new(c - theta_rad * s, s + theta_rad * c)
    }

    /// The point and dP/dθ at θ together, sharing one sine and cosine.
    #[inline]
    pub fn point_and_derivative(&self, theta_rad: f64) -> (DVec2, DVec2) {
        let (s, c) = theta_rad.sin_cos();
        let b = self.b();
        (
            b * theta_rad * DVec2::new(c, s),
            b * DVec2::new(c - theta_rad * s, s + theta_rad * c),
        )
    }

    /// Arc length from the centre (θ = 0) to θ: (b/2)(θ√(1+θ²) + asinh θ).
    #[inline]
    pub fn arc_length_m(&self, theta_rad: f64) -> f64 {
        let t = theta_rad;
        0.5 * self.b() * (t * (1.0 + t * t).sqrt() + t.asinh())
    }

    /// The θ ≥ 0 whose arc length from the centre is `arc_m` (Newton on the closed form).
    ///
    /// Returns `None` for a negative or non-finite length.
    pub fn theta_at_arc_length(&self, arc_m: f64) -> Option<f64> {
        if !arc_m.is_finite() || arc_m < 0.0 {
            return None;
        }
        if arc_m == 0.0 {
            return Some(0.0);
        }
        let b = self.b();
        // s ≈ bθ²/2 for large θ and s ≈ bθ for small θ; take the smaller θ of the two so that
        // Newton (s is convex in θ) approaches from below and never overshoots below zero.
        let mut theta = (2.0 * arc_m / b).sqrt().min(arc_m / b);
        for _ in 0..60 {
            let f = self.arc_length_m(theta) - arc_m;
            let step = f / (b * (1.0 + theta * theta).sqrt());
            theta -= step;
            if step.abs() <= 4.0 * f64::EPSILON * theta.max(1.0) {
                break;
            }
        }
        Some(theta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::assert_close;

    #[test]
    fn start_point_of_the_contest_is_on_the_positive_x_axis() {
        let s = Spiral::new(0.55);
        let p = s.point(32.0 * std::f64::consts::PI);
        assert_close(p.x, 8.8, 1e-12);
        assert_close(p.y, 0.0, 1e-12);
    }

    #[test]
    fn arc_length_inverse_round_trips() {
        let s = Spiral::new(0.55);
        for &theta in &[1e-6, 0.01, 0.5, 3.0, 40.0, 100.5, 1000.0] {
            let back = s.theta_at_arc_length(s.arc_length_m(theta)).unwrap();
            assert_close(back, theta, 1e-12 * theta.max(1.0));
        }
    }

    #[test]
    fn arc_length_derivative_matches_speed() {
        let s = Spiral::new(1.7);
        let theta = 12.3;
        let h = 1e-6;
        let fd = (s.arc_length_m(theta + h) - s.arc_length_m(theta - h)) / (2.0 * h);
        assert_close(fd, s.derivative(theta).length(), 1e-8);
    }

    #[test]
    fn negative_length_has_no_angle() {
        assert!(Spiral::new(1.0).theta_at_arc_length(-1.0).is_none());
        assert!(Spiral::new(1.0).theta_at_arc_length(f64::NAN).is_none());
    }
}
