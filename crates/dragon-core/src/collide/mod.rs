//! Collision between bench outlines, in three steps that each have a file: the narrow phase
//! on two oriented rectangles (separating-axis gap, exact signed distance and the deciding
//! feature), the broad phase (which pairs count, and sweep-and-prune on their bounds), and the
//! closest pair of non-neighbouring benches of a whole formation.
//!
//! Neighbouring benches (|i − j| ≤ 1) share a handle and never count. A separation is
//! positive for a gap and negative when the outlines overlap ([`narrow`'s convention], as in
//! parry), so the solvers have a continuous function whose roots are contacts.
//!
//! The module is public as a namespace for the distance functions; the crate root re-exports
//! the types most callers need ([`Collider`], [`PairFilter`], [`Separation`], [`BroadPhase`]).
//!
//! [`narrow`'s convention]: sat_gap_m

mod broad;
mod closest;
mod narrow;

pub(crate) use broad::half_extents;
pub use broad::{BroadPhase, PairFilter};
pub use closest::{Collider, PairSeparation};
pub(crate) use narrow::cross_axis_gap_m;
pub use narrow::{
    Corner, Feature, Separation, Side, sat_axis_gaps_m, sat_gap_m, separation, signed_distance_m,
};
