//! Configuration and result writers.
