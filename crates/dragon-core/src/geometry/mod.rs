//! Plane curves and shapes with closed forms, before any of them becomes a route: the
//! Archimedean spiral r = bθ ([`Spiral`]), a circular arc ([`Arc`]) and an oriented rectangle,
//! the outline of a bench ([`Rect`]). Each knows its own points, tangents and arc length;
//! what a route needs on top (chords, curvature, travel order) is in the route's segments.

mod arc;
mod rect;
mod spiral;

pub use arc::Arc;
pub use rect::Rect;
pub use spiral::Spiral;

use glam::DVec2;

/// The signed angle from `a` to `b`, counterclockwise positive, in (−π, π]: atan2 of their
/// cross and dot products, accurate to rounding at every angle. (An arccosine of the dot
/// product, as `DVec2::angle_to` takes, loses everything below about 1.5e-8 rad, where the
/// dot product rounds to 1: too coarse for the certificate's angles over short steps.)
#[inline]
pub fn signed_angle_rad(a: DVec2, b: DVec2) -> f64 {
    a.perp_dot(b).atan2(a.dot(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_angles_keep_their_digits() {
        for &angle in &[1e-12, 3e-9, 1e-4, 0.5, 2.0, -1e-10, -3.0] {
            let a = DVec2::new(0.3, -0.8).normalize();
            let b = DVec2::from_angle(angle).rotate(a);
            let got = signed_angle_rad(a, b);
            assert!(
                (got - angle).abs() <= 1e-15 * angle.abs() + 1e-16,
                "{angle}: {got}"
            );
        }
    }
}
