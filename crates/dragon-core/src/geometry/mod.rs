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
