//! One module per subcommand.

pub mod coil;
pub mod max_speed;
pub mod solve;
pub mod turn;
