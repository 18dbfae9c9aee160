//! The live explorer of bench-dragon (`dragon serve`): one embedded page and a JSON API over
//! HTTP, so that a browser can change the dragon, the coil or the turn and watch the whole
//! formation recomputed at every frame.
//!
//! The crate is a thin HTTP shell over `dragon-core` and `dragon-io`, on axum, hyper and
//! tokio. [`Server`] binds a listener and serves connections ([`server`], bounded by
//! [`connections`]); [`service`] checks each request's `Host` and reads its body within
//! [`Limits`], and computes its answer in its [`endpoint`]'s class ([`shed`], with slow
//! answers under a deadline and computed once for identical requests, [`flight`]); [`api`]
//! turns a request into its answer and [`formation`] computes the live view's and [`fit`] the fit of a figure to the hall; [`assets`]
//! holds the page (HTML, CSS and JavaScript compiled into the binary, no network needed).
//! The server writes no files and serves no path but its own assets.

pub mod api;
pub mod assets;
pub mod connections;
pub mod endpoint;
pub mod error;
pub mod fit;
pub mod flight;
pub mod floor_plan;
pub mod formation;
pub mod host;
pub mod json;
pub mod limits;
pub mod server;
pub mod service;
pub mod shed;

pub use endpoint::Endpoint;
pub use error::ApiError;
pub use limits::Limits;
pub use server::{Running, ServeError, Server};
