//! The error for input that makes a question meaningless: which quantity of the problem is at
//! fault and why. The core knows quantities, not files: each front end names them in its own
//! terms (dragon-io maps them to configuration keys).

/// A quantity of a problem that input can get wrong.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// Pitch of the coil-in spiral of questions 1–3.
    CoilPitch,
    /// Turn of the spiral the head starts on (θ₀ = 2π·N).
    StartTurn,
    /// Head speed on the coil.
    CoilHeadSpeed,
    /// Last time of the question-1 table.
    CoilDuration,
    /// Step of the question-1 table.
    CoilStep,
    /// Pitch of the question-4 spiral.
    TurnPitch,
    /// Radius of the turnaround circle.
    TurnRadius,
    /// First arc radius over the second.
    TurnRatio,
    /// Head speed on the turnaround route.
    TurnHeadSpeed,
    /// First time of the question-4 table.
    TurnTableFrom,
    /// Last time of the question-4 table.
    TurnTableTo,
    /// Step of the question-4 table.
    TurnTableStep,
    /// The limit on every handle's speed.
    HandleSpeedLimit,
    /// Lowest pitch of the question-3 search's scan.
    PitchSearchFrom,
    /// Highest pitch of the question-3 search's scan.
    PitchSearchTo,
    /// Step of the question-3 search's scan.
    PitchSearchStep,
    /// Scan step of the speed-ratio search.
    SpeedScanStep,
    /// Step of the speed-ratio profile.
    SpeedProfileStep,
    /// Scan step of the shortest-turn search.
    ShortestScanStep,
    /// Radius tolerance of the shortest-turn search.
    ShortestTolerance,
    /// Lowest radius fraction of the shortest-turn search.
    ShortestLowestFraction,
}

impl Quantity {
    /// What it is, in words.
    pub fn describe(&self) -> &'static str {
        match self {
            Self::CoilPitch => "coil pitch",
            Self::StartTurn => "start turn",
            Self::CoilHeadSpeed => "coil head speed",
            Self::CoilDuration => "coil table duration",
            Self::CoilStep => "coil table step",
            Self::TurnPitch => "turnaround pitch",
            Self::TurnRadius => "turnaround radius",
            Self::TurnRatio => "arc radius ratio",
            Self::TurnHeadSpeed => "turnaround head speed",
            Self::TurnTableFrom => "turn table start",
            Self::TurnTableTo => "turn table end",
            Self::TurnTableStep => "turn table step",
            Self::HandleSpeedLimit => "handle speed limit",
            Self::PitchSearchFrom => "minimum-pitch search",
            Self::PitchSearchTo => "minimum-pitch search range",
            Self::PitchSearchStep => "minimum-pitch search step",
            Self::SpeedScanStep => "speed scan step",
            Self::SpeedProfileStep => "speed profile step",
            Self::ShortestScanStep => "shortest-turn scan step",
            Self::ShortestTolerance => "shortest-turn tolerance",
            Self::ShortestLowestFraction => "shortest-turn lowest radius",
        }
    }
}

/// Input that cannot be used: the quantity at fault and why.
#[derive(Clone, Debug, PartialEq)]
pub struct InputError {
    /// The quantity at fault.
    pub quantity: Quantity,
    /// Why the value is unusable.
    pub reason: String,
}

impl InputError {
    /// An error for `quantity` with the given reason.
    pub fn new(quantity: Quantity, reason: impl Into<String>) -> Self {
        Self {
            quantity,
            reason: reason.into(),
        }
    }
}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.quantity.describe(), self.reason)
    }
}

impl std::error::Error for InputError {}

/// Check that `value` is finite and positive, naming `quantity` otherwise.
pub fn positive(quantity: Quantity, value: f64) -> Result<f64, InputError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(InputError::new(
            quantity,
            format!("must be a finite positive number, got {value}"),
        ))
    }
}
