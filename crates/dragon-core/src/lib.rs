//! Exact kinematics of the bench dragon (板凳龙): the route its handles ride, the chain of
//! rigid benches placed along it, and the solvers of the contest's questions.
//!
//! The crate does no I/O. Positions are in metres, times in seconds, angles in radians, with
//! the spiral centre at the origin.

pub mod arc;
pub mod cancel;
pub mod chain;
pub mod collide;
pub mod contact;
pub mod contact_windows;
pub mod dragon;
pub mod error;
pub mod jump;
pub mod ratio_slope;
pub mod rect;
pub mod roots;
pub mod route;
pub mod route_description;
pub mod segment;
pub mod solve;
pub mod spiral;
pub mod stations;
pub mod table;
pub mod turn;

#[cfg(test)]
pub(crate) mod testutil;

pub use arc::Arc;
pub use cancel::{Cancel, Cancelled};
pub use chain::{Formation, Handle, Motion, PlaceError};
pub use collide::{Collider, PairFilter, Separation};
pub use contact::{Contact, ContactOptions, ContactSearch, first_contact};
pub use dragon::{Dragon, DragonError};
pub use error::{InputError, Quantity};
pub use glam::DVec2;
pub use rect::Rect;
pub use route::{Route, RoutePoint};
pub use segment::{Segment, SegmentChord, SegmentCurvature, SegmentCurve};
pub use solve::coil::{CoilIn, coil_table};
pub use spiral::Spiral;
pub use table::{StateTable, time_grid};
pub use turn::TurnGeometry;
