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

/// A configuration key in words with its unit, for the axis of a figure
/// (`turn.radius_m` → "turnaround radius (m)"); an unknown key is returned as it is.
pub fn axis_label(key: &str) -> String {
    let words = match key {
        "dragon.benches" => "number of benches",
        "dragon.head_length_m" => "head bench length (m)",
        "dragon.body_length_m" => "body bench length (m)",
        "dragon.width_m" => "bench width (m)",
        "dragon.hole_offset_m" => "handle hole to board end (m)",
        "coil.pitch_m" => "spiral pitch (m)",
        "coil.start_turn" => "starting turn of the head",
        "coil.head_speed_m_s" => "head speed (m/s)",
        "coil.duration_s" => "table duration (s)",
        "coil.step_s" => "table step (s)",
        "turn.radius_m" => "turnaround radius (m)",
        "turn.pitch_m" => "spiral pitch of the turn route (m)",
        "turn.ratio" => "arc radius ratio r₁/r₂",
        "turn.head_speed_m_s" => "head speed (m/s)",
        "turn.from_s" => "table start (s)",
        "turn.to_s" => "table end (s)",
        "turn.step_s" => "table step (s)",
        "turn.max_handle_speed_m_s" => "handle speed limit (m/s)",
        _ => return key.to_string(),
    };
    words.to_string()
}

/// The one-line message for a core input error: the key, then why.
pub fn input_message(e: &InputError) -> String {
    format!("{}: {}", config_key(e.quantity), e.reason)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_labels_are_words_with_units() {
        assert_eq!(axis_label("turn.radius_m"), "turnaround radius (m)");
        assert_eq!(axis_label("dragon.width_m"), "bench width (m)");
        assert_eq!(
            axis_label("route.segment[1].length_m"),
            "route.segment[1].length_m"
        );
    }

    #[test]
    fn core_errors_read_with_their_configuration_key() {
        let e = InputError::new(Quantity::TurnRadius, "too small");
        assert_eq!(input_message(&e), "turn.radius_m: too small");
    }
}
