//! One module per subcommand.

pub mod animate;
pub mod coil;
pub mod collide;
pub mod figure_data;
pub mod fit;
pub mod floor_plan;
pub mod map;
pub mod max_speed;
pub mod min_pitch;
pub mod perform;
pub mod plot;
pub mod serve;
pub mod solve;
pub mod tempo;
pub mod turn;
