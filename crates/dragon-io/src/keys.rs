//! The configuration key of each quantity the core can find fault with: the one place where
//! the core's [`Quantity`] meets the TOML file's names.

use dragon_core::{InputError, Quantity};

/// The configuration key that sets `q`, or for a quantity no key sets (an internal search
/// option), the name of what the search was doing.
pub fn config_key(q: Quantity) -> &'static str {
    match q {
        Quantity::CoilPitch => "coil.pitch_m",
        Quantity::StartTurn => "coil.start_turn",
        Quantity::CoilHeadSpeed => "coil.head_speed_m_s",
        Quantity::CoilDuration => "coil.duration_s",
        Quantity::CoilStep => "coil.step_s",
        Quantity::TurnPitch => "turn.pitch_m",
        Quantity::TurnRadius => "turn.radius_m",
        Quantity::TurnRatio => "turn.ratio",
        Quantity::TurnHeadSpeed => "turn.head_speed_m_s",
        Quantity::TurnTableFrom => "turn.from_s",
        Quantity::TurnTableTo => "turn.to_s",
        Quantity::TurnTableStep => "turn.step_s",
        Quantity::HandleSpeedLimit => "turn.max_handle_speed_m_s",
        Quantity::PitchSearchFrom | Quantity::PitchSearchTo | Quantity::PitchSearchStep => {
            "min-pitch search"
        }
        Quantity::SpeedScanStep | Quantity::SpeedProfileStep => "max-speed scan",
        Quantity::ShortestScanStep
        | Quantity::ShortestTolerance
        | Quantity::ShortestLowestFraction => "shortest-turn search",
    }
}

/// The one-line message for a core input error: the key, then why.
pub fn input_message(e: &InputError) -> String {
    format!("{}: {}", config_key(e.quantity), e.reason)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn core_errors_read_with_their_configuration_key() {
        let e = InputError::new(Quantity::TurnRadius, "too small");
        assert_eq!(input_message(&e), "turn.radius_m: too small");
    }
}
