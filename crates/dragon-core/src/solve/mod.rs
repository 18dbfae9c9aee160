//! The drivers of the five questions, each built from the core's parts.

pub mod coil;
pub mod footprint;
pub mod max_speed;
pub mod min_pitch;
pub mod perform;
pub mod tempo;
pub mod terminate;
pub mod turnaround;
