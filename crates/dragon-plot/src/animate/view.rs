//! The map from world metres to animation pixels, shared by the GIF and the HTML page so
//! both place the dragon identically.

use glam::DVec2;

use crate::geometry::Bounds;

/// `pixel = origin + scale · (x, −y)`: equal scales, y up in the world, down on screen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Pixel position of the world origin.
    pub origin: DVec2,
    /// Pixels per metre.
    pub scale: f64,
}

impl View {
    /// The largest view that shows `world` inside the pixel box from `min` to `max`, centred.
    pub fn fit(world: &Bounds, min: DVec2, max: DVec2) -> Self {
        let size = world.size().max(DVec2::splat(1e-9));
        let room = (max - min).max(DVec2::ONE);
        let scale = (room.x / size.x).min(room.y / size.y);
        let centre_px = 0.5 * (min + max);
        let c = world.centre();
        Self {
            origin: DVec2::new(centre_px.x - scale * c.x, centre_px.y + scale * c.y),
            scale,
        }
    }

    /// Pixel position of world point `p`.
    #[inline]
    pub fn to_px(&self, p: DVec2) -> DVec2 {
        DVec2::new(
            self.origin.x + self.scale * p.x,
            self.origin.y - self.scale * p.y,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_centres_and_keeps_aspect() {
        let world = Bounds {
            min: DVec2::new(-2.0, -1.0),
            max: DVec2::new(2.0, 1.0),
        };
        let v = View::fit(&world, DVec2::ZERO, DVec2::new(100.0, 100.0));
        assert!((v.scale - 25.0).abs() < 1e-12);
        assert_eq!(v.to_px(DVec2::ZERO), DVec2::new(50.0, 50.0));
        assert_eq!(v.to_px(DVec2::new(2.0, 1.0)), DVec2::new(100.0, 25.0));
    }
}
