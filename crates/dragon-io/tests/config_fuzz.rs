//! Fuzz-style property test of the configuration loader: random documents built from the real
//! keys with hostile values (NaN, infinities, negatives, zero, huge, tiny, wrong types). None
//! may panic, every rejection must name its key, and every accepted configuration must run a
//! bounded solve (a formation of each motion) without panicking.

use dragon_io::Config;
use proptest::prelude::*;

const KEYS: &[(&str, &str)] = &[
    ("dragon", "benches"),
    ("dragon", "head_length_m"),
    ("dragon", "body_length_m"),
    ("dragon", "width_m"),
    ("dragon", "hole_offset_m"),
    ("coil", "pitch_m"),
    ("coil", "start_turn"),
    ("coil", "head_speed_m_s"),
    ("coil", "duration_s"),
    ("coil", "step_s"),
    ("turn", "radius_m"),
    ("turn", "pitch_m"),
    ("turn", "ratio"),
    ("turn", "head_speed_m_s"),
    ("turn", "from_s"),
    ("turn", "to_s"),
    ("turn", "step_s"),
    ("turn", "max_handle_speed_m_s"),
    ("animate", "fps"),
    ("animate", "speedup"),
    ("animate", "width_px"),
    ("animate", "height_px"),
    ("animate", "from_s"),
    ("animate", "to_s"),
];

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("0".to_string()),
        Just("0.0".to_string()),
        Just("-1.5".to_string()),
        Just("1e300".to_string()),
        Just("1e-310".to_string()),
        Just("\"0.55\"".to_string()),
        Just("true".to_string()),
        Just("[1.0, 2.0]".to_string()),
        Just("1979-05-27".to_string()),
        Just("{ a = 1 }".to_string()),
        (-1e4f64..1e4).prop_map(|v| format!("{v:?}")),
        (0.01f64..20.0).prop_map(|v| format!("{v:?}")),
        (-5i64..400).prop_map(|v| v.to_string()),
    ]
}

fn document() -> impl Strategy<Value = String> {
    prop::collection::vec((0..KEYS.len(), value()), 0..6).prop_map(|entries| {
        let mut text = String::new();
        for (k, v) in entries {
            let (table, key) = KEYS[k];
            text.push_str(&format!("[{table}]\n{key} = {v}\n"));
        }
        text
    })
}

fn names_a_key(message: &str) -> bool {
    let first = message.split(':').next().unwrap_or("");
    KEYS.iter()
        .any(|(t, k)| first == format!("{t}.{k}") || first == *t)
        || first.starts_with("route")
        || first.starts_with("dragon")
        || message.starts_with("fuzz line")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    #[test]
    fn hostile_documents_never_panic_and_name_their_key(text in document()) {
        match Config::from_toml(&text, "fuzz") {
            Err(e) => {
                let message = e.to_string();
                prop_assert!(names_a_key(&message), "{text}\n=> {message}");
                prop_assert!(!message.contains('\n'), "{message}");
                prop_assert!(message.len() < 400, "{message}");
            }
            Ok(config) => {
                // A bounded solve: one formation of each motion, and the turn's geometry.
                if let Ok(coil) = config.coil_in() {
                    let _ = coil.motion().formation_at(0.0);
                }
                if let Ok(motion) = config.turnaround().and_then(|t| {
                    t.motion().map_err(dragon_io::ConfigError::Invalid)
                }) {
                    let _ = motion.formation_at(0.0);
                }
            }
        }
    }
}
