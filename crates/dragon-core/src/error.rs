//! The error for input that makes a question meaningless: which quantity of the problem is at
//! fault and why. The core knows quantities, not files: each front end names them in its own
//! terms (dragon-io maps them to configuration keys).

/// What an input quantity belongs to: the problem, geometry or search that reads it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Subject {
    /// The coil-in of questions 1–3 (its spiral, start and table).
    CoilIn,
    /// The turnaround route of questions 4–5 (its head speed, table and limits).
    Turnaround,
    /// The S-turn of two arcs inside a spiral's turnaround circle, in a turnaround or on a
    /// route.
    STurn,
    /// The minimum-pitch search of question 3.
    PitchSearch,
    /// The speed-ratio scan of question 5.
    SpeedScan,
    /// The shortest-turn search of question 4.
    ShortestTurn,
    /// The tempo plan (its limits and station grid).
    Tempo,
}

/// What an input quantity is to its [`Subject`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Role {
    /// A spiral's pitch.
    Pitch,
    /// The turn of the spiral the head starts on (θ₀ = 2π·N).
    StartTurn,
    /// The head's speed.
    HeadSpeed,
    /// A table's or a range's first time or value.
    From,
    /// A table's or a range's last time or value.
    To,
    /// A table's time step, or a scan's step.
    Step,
    /// The turnaround circle's radius.
    Radius,
    /// The first arc's radius over the second's.
    Ratio,
    /// The limit on every handle's speed.
    HandleSpeedLimit,
    /// The limit on every handle's rate of change of speed.
    HandleAccelLimit,
    /// The cap on the head's own speed.
    HeadSpeedLimit,
    /// The largest distance between a plan's stations.
    StationStep,
    /// The most constant head speeds a sectioned plan may have.
    Sections,
    /// The head carrier's step, which turns a head speed into beats per minute.
    Stride,
    /// The beats in one bar of the drum.
    BeatsPerBar,
    /// The step of a speed-ratio profile.
    ProfileStep,
    /// A search's tolerance.
    Tolerance,
    /// The lowest radius a search tries, as a fraction of the configured one.
    LowestFraction,
}

/// A quantity of a problem that input can get wrong: a role within a subject (the coil-in's
/// pitch, the S-turn's ratio). The core names quantities by what they are to the problem; each
/// front end maps them to its own words (dragon-io to configuration keys, a route to a
/// segment's field).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Quantity {
    /// What it belongs to.
    pub subject: Subject,
    /// What it is there.
    pub role: Role,
}

impl Quantity {
    /// The quantity playing `role` in `subject`.
    pub const fn new(subject: Subject, role: Role) -> Self {
        Self { subject, role }
    }

    /// What it is, in words ("coil-in pitch", "S-turn ratio").
    pub fn describe(&self) -> String {
        let subject = match self.subject {
            Subject::CoilIn => "coil-in",
            Subject::Turnaround => "turnaround",
            Subject::STurn => "S-turn",
            Subject::PitchSearch => "minimum-pitch search",
            Subject::SpeedScan => "speed scan",
            Subject::ShortestTurn => "shortest-turn search",
            Subject::Tempo => "tempo plan",
        };
        let role = match self.role {
            Role::Pitch => "pitch",
            Role::StartTurn => "start turn",
            Role::HeadSpeed => "head speed",
            Role::From => "start",
            Role::To => "end",
            Role::Step => "step",
            Role::Radius => "radius",
            Role::Ratio => "arc radius ratio",
            Role::HandleSpeedLimit => "handle speed limit",
            Role::HandleAccelLimit => "handle acceleration limit",
            Role::HeadSpeedLimit => "head speed limit",
            Role::StationStep => "station step",
            Role::Sections => "sections",
            Role::Stride => "stride",
            Role::BeatsPerBar => "beats per bar",
            Role::ProfileStep => "profile step",
            Role::Tolerance => "tolerance",
            Role::LowestFraction => "lowest radius",
        };
        format!("{subject} {role}")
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
