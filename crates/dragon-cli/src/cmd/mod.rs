//! One module per subcommand.

pub mod coil;
pub mod solve;
