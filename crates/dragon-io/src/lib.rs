//! Input and output of bench-dragon: the TOML configuration, the official xlsx result files,
//! their CSV twins, and atomic file writes. The numbers all come from `dragon-core`.

pub mod atomic;
pub mod beats;
pub mod config;
pub mod csv;
pub mod entrance;
pub mod error;
pub mod keys;
pub mod labels;
pub mod layers;
pub mod limits;
pub mod numbers;
pub mod package;
pub mod read;
pub mod route;
pub mod route_placement;
pub mod shape;
pub mod suggest;
pub mod tempo;
pub mod venue;
pub mod xlsx;

pub use atomic::write_atomic;
pub use config::Config;
pub use error::{ConfigError, Wanted};
pub use read::{ReadError, read_text_capped};
