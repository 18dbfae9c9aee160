//! The fuzz target of the configuration and route loader (fuzz/, run by `cargo fuzz` on a
//! nightly compiler) as a property test on stable: the same body, fed random bytes and
//! random documents built from the real tables, keys and segment kinds with hostile values.

#[path = "../../../fuzz/body/config_and_route.rs"]
mod body;

use proptest::prelude::*;

const SEGMENT_KEYS: &[&str] = &[
    "kind",
    "pitch_m",
    "from_r_m",
    "to_r_m",
    "turn",
    "centre",
    "start_deg",
    "ratio",
    "length_m",
    "radius_m",
    "angle_deg",
];

const ROUTE_KEYS: &[&str] = &[
    "head_speed_m_s",
    "start",
    "heading_deg",
    "clock_segment",
    "max_handle_speed_m_s",
    "from_s",
    "to_s",
    "step_s",
];

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-1e308".to_string()),
        Just("0".to_string()),
        Just("1e-12".to_string()),
        Just("1e300".to_string()),
        Just("1e6".to_string()),
        Just("\"line\"".to_string()),
        Just("\"arc\"".to_string()),
        Just("\"spiral_in\"".to_string()),
        Just("\"s_turn\"".to_string()),
        Just("\"spiral_out\"".to_string()),
        Just("\"left\"".to_string()),
        Just("[1.0, 2.0]".to_string()),
        Just("[1e300, -1e300]".to_string()),
        Just("[1, 2, 3]".to_string()),
        Just("1979-05-27".to_string()),
        Just("true".to_string()),
        Just("[]".to_string()),
        (0.01f64..50.0).prop_map(|v| format!("{v:?}")),
        (-5i64..400).prop_map(|v| v.to_string()),
    ]
}

fn document() -> impl Strategy<Value = String> {
    let segment = prop::collection::vec((0..SEGMENT_KEYS.len(), value()), 0..5);
    (
        prop::collection::vec((0..ROUTE_KEYS.len(), value()), 0..3),
        prop::collection::vec(segment, 0..4),
        prop::option::of(value()),
    )
        .prop_map(|(route, segments, benches)| {
            let mut text = String::new();
            if let Some(b) = benches {
                text.push_str(&format!("[dragon]\nbenches = {b}\n"));
            }
            text.push_str("[route]\n");
            for (k, v) in route {
                text.push_str(&format!("{} = {v}\n", ROUTE_KEYS[k]));
            }
            for seg in segments {
                text.push_str("[[route.segment]]\n");
                let mut seen = std::collections::HashSet::new();
                for (k, v) in seg {
                    if seen.insert(k) {
                        text.push_str(&format!("{} = {v}\n", SEGMENT_KEYS[k]));
                    }
                }
            }
            text
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn any_bytes(data in prop::collection::vec(any::<u8>(), 0..512)) {
        body::check(&data);
    }

    #[test]
    fn route_documents(text in document()) {
        body::check(text.as_bytes());
    }
}

#[test]
fn the_cases_once_found_by_hand() {
    for text in [
        "[[dragon]]\nbenches = 3\n",
        "coil = []\n",
        "[coil]\npitch_m = 1979-05-27\n",
        "[route]\n[[route.segment]]\nkind = \"line\"\nlength_m = 10.0\n[[route.segment]]\nkind = \"arc\"\nradius_m = 1e-12\nangle_deg = 180.0\n[[route.segment]]\nkind = \"line\"\nlength_m = 10.0\n",
        "[route]\nstart = [1e15, 1e15]\n[[route.segment]]\nkind = \"line\"\nlength_m = 10.0\n",
        "[route]\nhead_speed_m_s = 1e-308\n[[route.segment]]\nkind = \"line\"\nlength_m = 10.0\n",
    ] {
        body::check(text.as_bytes());
    }
}
