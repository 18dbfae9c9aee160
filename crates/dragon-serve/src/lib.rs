//! The live explorer of bench-dragon (`dragon serve`): one embedded page and a JSON API over
//! HTTP, so that a browser can change the dragon, the coil or the turn and watch the whole
//! formation recomputed at every frame.
//!
//! The crate is a thin HTTP shell over `dragon-core` and `dragon-io`: [`Server`] binds a
//! listener and serves requests from a small pool of worker threads, [`api`] maps each
//! request to a computation and a JSON answer, [`assets`] holds the page (HTML, CSS and
//! JavaScript compiled into the binary, no network needed). The server writes no files and
//! serves no path but its own assets.

pub mod api;
pub mod assets;
pub mod client;
pub mod formation;
pub mod server;

pub use api::{ApiError, Limits};
pub use server::{Running, ServeError, Server};
