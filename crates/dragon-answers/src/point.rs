//! A point of the plane as the documents write it, `{ "x_m": …, "y_m": … }`.

use dragon_core::DVec2;
use serde::Serialize;

/// A point in metres.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PointM {
    /// x, metres.
    pub x_m: f64,
    /// y, metres.
    pub y_m: f64,
}

impl From<DVec2> for PointM {
    fn from(p: DVec2) -> Self {
        Self { x_m: p.x, y_m: p.y }
    }
}
