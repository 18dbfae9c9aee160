//! The drivers of the five questions, each built from the core's parts.

pub mod coil;
pub mod terminate;
