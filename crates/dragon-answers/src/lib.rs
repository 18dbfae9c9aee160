//! The answers layer of bench-dragon: one type per question, solved from a configuration in
//! exactly one place, with an answer that serialises to the question's JSON document and one
//! error, [`Problem`], for every front end.
//!
//! The command line, the live explorer's API, the Python package and the design-map sweep
//! all ask through [`Question`]; they differ only in how they show the answer and the
//! problem (text or JSON, an exit code, an HTTP status, an exception).
//!
//! ```
//! use dragon_answers::{Collide, Question, Quiet, document};
//! use dragon_io::Config;
//!
//! let answer = Collide.solve(&Config::default(), &Quiet).unwrap();
//! assert_eq!(format!("{:.6}", answer.time_s().unwrap()), "412.473838");
//! let doc = document(&answer).unwrap();
//! assert_eq!(doc["benches"], serde_json::json!([1, 9]));
//! ```

mod catalogue;
pub mod coil;
pub mod collide;
pub mod explorer;
pub mod figure_data;
pub mod fit;
pub mod formation;
pub mod map_file;
pub mod max_speed;
pub mod min_pitch;
pub mod perform;
mod point;
mod problem;
mod question;
pub mod report;
pub mod route_preview;
pub mod state_tables;
pub mod summary;
pub mod sweep;
pub mod tables;
pub mod tempo;
pub mod turn;
pub mod venue;

pub use catalogue::Asked;
pub use coil::{CoilAnswer, CoilQuestion};
pub use collide::{Collide, Collision};
pub use explorer::{FirstContact, FirstContactQuestion, MotionInfo, MotionInfoQuestion};
pub use fit::{FitAnswer, FitFor, FitQuestion};
pub use max_speed::{
    MaxSpeedAnswer, MaxSpeedQuestion, RouteMaxSpeed, RouteMaxSpeedQuestion, TurnChoice,
};
pub use min_pitch::{
    MinPitchQuestion, MinimumPitch, PitchScanAnswer, PitchScanQuestion, ScanRange,
};
pub use perform::{PerformAnswer, PerformQuestion};
pub use point::PointM;
pub use problem::{Problem, ProblemKind};
pub use question::{Progress, Question, Quiet, answer_document, document};
pub use report::{Form, Report};
pub use route_preview::{RoutePreview, RoutePreviewQuestion};
pub use state_tables::{RouteTable, RouteTableQuestion};
pub use tempo::{TempoAnswer, TempoQuestion};
pub use turn::{TurnAnswer, TurnQuestion};
pub use venue::{VenueAnswer, VenueQuestion};
