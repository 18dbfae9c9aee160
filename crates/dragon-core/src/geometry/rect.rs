//! An oriented rectangle in the plane: a bench outline in world coordinates.

use glam::DVec2;

/// An oriented rectangle: centre, unit axis along its length, and half extents.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// Centre of the rectangle.
    pub centre: DVec2,
    /// Unit vector along the length (from the rear handle towards the front handle).
    pub axis: DVec2,
    /// Half of the length, along `axis`.
    pub half_length_m: f64,
    /// Half of the width, across `axis`.
    pub half_width_m: f64,
}

impl Rect {
    /// The four corners, counterclockwise, starting front-left (front = +axis, left = +axis⊥).
    pub fn corners(&self) -> [DVec2; 4] {
        let a = self.axis * self.half_length_m;
        let n = self.axis.perp() * self.half_width_m;
        [
            self.centre + a + n,
            self.centre - a + n,
            self.centre - a - n,
            self.centre + a - n,
        ]
    }

    /// Radius of the circle around the centre that holds the rectangle.
    pub fn circumradius_m(&self) -> f64 {
        self.half_length_m.hypot(self.half_width_m)
    }
}
