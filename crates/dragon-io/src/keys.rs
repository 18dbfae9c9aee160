//! The configuration key of each quantity the core can find fault with: the one place where
//! the core's [`Quantity`] meets the TOML file's names.

use dragon_core::{InputError, Quantity, Role, Subject};

/// The configuration key that sets `q`, or for a quantity no key sets (an internal search
/// option), the name of what the search was doing. The S-turn's quantities are the turnaround's
/// keys here; on a route they are its segment's fields, which the route's reader names.
pub fn config_key(q: Quantity) -> &'static str {
    use Role as R;
    use Subject as S;
    match (q.subject, q.role) {
        (S::CoilIn, R::Pitch) => "coil.pitch_m",
        (S::CoilIn, R::StartTurn) => "coil.start_turn",
        (S::CoilIn, R::HeadSpeed) => "coil.head_speed_m_s",
        (S::CoilIn, R::To) => "coil.duration_s",
        (S::CoilIn, R::Step) => "coil.step_s",
        (S::Turnaround | S::STurn, R::Pitch) => "turn.pitch_m",
        (S::Turnaround | S::STurn, R::Radius) => "turn.radius_m",
        (S::Turnaround | S::STurn, R::Ratio) => "turn.ratio",
        (S::Turnaround, R::HeadSpeed) => "turn.head_speed_m_s",
        (S::Turnaround, R::From) => "turn.from_s",
        (S::Turnaround, R::To) => "turn.to_s",
        (S::Turnaround, R::Step) => "turn.step_s",
        (S::Turnaround, R::HandleSpeedLimit) => "turn.max_handle_speed_m_s",
        (S::PitchSearch, _) => "min-pitch search",
        (S::SpeedScan, _) => "max-speed scan",
        (S::ShortestTurn, _) => "shortest-turn search",
        (S::Tempo, R::HandleSpeedLimit) => "tempo.max_handle_speed_m_s",
        (S::Tempo, R::HandleAccelLimit) => "tempo.max_handle_accel_m_s2",
        (S::Tempo, R::HeadSpeedLimit) => "tempo.max_head_speed_m_s",
        (S::Tempo, R::StationStep) => "tempo.station_step_m",
        (S::Tempo, R::Sections) => "tempo.sections",
        (S::Tempo, R::Stride) => "tempo.stride_m",
        (S::Tempo, R::BeatsPerBar) => "tempo.beats_per_bar",
        // A role the core never gives these subjects: the table that configures them.
        (S::CoilIn, _) => "coil",
        (S::Turnaround | S::STurn, _) => "turn",
        (S::Tempo, _) => "tempo",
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
    fn an_s_turn_s_quantities_are_the_turnaround_s_keys() {
        for (role, key) in [
            (Role::Pitch, "turn.pitch_m"),
            (Role::Radius, "turn.radius_m"),
            (Role::Ratio, "turn.ratio"),
        ] {
            assert_eq!(config_key(Quantity::new(Subject::STurn, role)), key);
            assert_eq!(config_key(Quantity::new(Subject::Turnaround, role)), key);
        }
        assert_eq!(
            config_key(Quantity::new(Subject::CoilIn, Role::To)),
            "coil.duration_s"
        );
    }

    #[test]
    fn the_tempo_plan_s_quantities_are_its_table_s_keys() {
        for (role, key) in [
            (Role::HandleSpeedLimit, "tempo.max_handle_speed_m_s"),
            (Role::HandleAccelLimit, "tempo.max_handle_accel_m_s2"),
            (Role::HeadSpeedLimit, "tempo.max_head_speed_m_s"),
            (Role::StationStep, "tempo.station_step_m"),
            (Role::Sections, "tempo.sections"),
            (Role::Stride, "tempo.stride_m"),
            (Role::BeatsPerBar, "tempo.beats_per_bar"),
        ] {
            assert_eq!(config_key(Quantity::new(Subject::Tempo, role)), key);
        }
    }

    #[test]
    fn core_errors_read_with_their_configuration_key() {
        let e = InputError::new(
            Quantity::new(Subject::Turnaround, Role::Radius),
            "too small",
        );
        assert_eq!(input_message(&e), "turn.radius_m: too small");
    }
}
