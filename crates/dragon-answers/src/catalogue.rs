//! The questions that have a JSON document, by name: how the server's `/api/<name>` and
//! Python's functions find the one solver of each.

use dragon_io::Config;
use serde_json::Value;

use crate::problem::Problem;
use crate::question::{Question, answer_document};
use crate::{
    CoilQuestion, Collide, MaxSpeedQuestion, MinPitchQuestion, PerformQuestion,
    RouteMaxSpeedQuestion, TempoQuestion, TurnQuestion,
};

/// A question with a document, as the API and Python name it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Asked {
    /// Question 1.
    Coil,
    /// Question 2.
    Collide,
    /// Question 3.
    MinPitch,
    /// Question 4.
    Turn,
    /// Question 5.
    MaxSpeed,
    /// The performance on the route in force.
    Perform,
    /// The tempo plan on the route in force.
    Tempo,
}

impl Asked {
    /// Every question with a document.
    pub const ALL: [Self; 7] = [
        Self::Coil,
        Self::Collide,
        Self::MinPitch,
        Self::Turn,
        Self::MaxSpeed,
        Self::Perform,
        Self::Tempo,
    ];

    /// Its name: the subcommand and the API endpoint.
    pub fn name(self) -> &'static str {
        match self {
            Self::Coil => CoilQuestion::NAME,
            Self::Collide => Collide::NAME,
            Self::MinPitch => MinPitchQuestion::NAME,
            Self::Turn => TurnQuestion::NAME,
            Self::MaxSpeed => MaxSpeedQuestion::NAME,
            Self::Perform => PerformQuestion::NAME,
            Self::Tempo => TempoQuestion::NAME,
        }
    }

    /// The question of a name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|q| q.name() == name)
    }

    /// Its document for `config` with the defaults of its options: what
    /// `dragon <name> --json` prints, without `files`.
    pub fn document(self, config: &Config) -> Result<Value, Problem> {
        match self {
            Self::Coil => answer_document(&CoilQuestion, config),
            Self::Collide => answer_document(&Collide, config),
            Self::MinPitch => answer_document(&MinPitchQuestion::default(), config),
            Self::Turn => answer_document(&TurnQuestion::default(), config),
            // On a `[route]` question 5 is asked of the route, as `dragon max-speed` asks it.
            Self::MaxSpeed if config.route.is_some() => {
                answer_document(&RouteMaxSpeedQuestion::default(), config)
            }
            Self::MaxSpeed => answer_document(&MaxSpeedQuestion::default(), config),
            Self::Perform => answer_document(&PerformQuestion, config),
            Self::Tempo => answer_document(&TempoQuestion, config),
        }
    }
}
