//! `dragon perform` and `--route`: the example routes, the JSON contract, and bad route
//! descriptions refused with the key named and no file written.

mod common;

use common::dragon;

fn routes_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes")
}

#[test]
fn perform_json_carries_every_contract_field() {
    let dir = tempfile::tempdir().unwrap();
    let route = routes_dir().join("contest.toml");
    let out = dragon(
        dir.path(),
        &["perform", "--json", "--route", route.to_str().unwrap()],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "length_m",
        "segments",
        "time_s",
        "first_contact",
        "contacts",
        "chain_jump",
        "max_ratio",
        "max_ratio_time_s",
        "max_ratio_handle",
        "head_speed_limit_m_s",
        "footprint",
    ] {
        assert!(doc.get(key).is_some(), "missing {key}");
    }
    let v = doc["head_speed_limit_m_s"].as_f64().unwrap();
    assert_eq!(format!("{v:.6}"), "1.246266");
    assert_eq!(doc["segments"].as_array().unwrap().len(), 3);
    assert_eq!(doc["segments"][1]["kind"], "s_turn");
    assert_eq!(doc["segments"][1]["parts"].as_array().unwrap().len(), 2);
    assert!(doc["first_contact"].is_null());
    for key in ["min_x_m", "max_x_m", "min_y_m", "max_y_m"] {
        assert!(doc["footprint"][key].is_f64());
    }
}

#[test]
fn every_example_route_performs() {
    let dir = tempfile::tempdir().unwrap();
    for name in [
        "contest",
        "figure-eight",
        "parade",
        "double-spiral",
        "u-turn",
    ] {
        let route = routes_dir().join(format!("{name}.toml"));
        let out = dragon(
            dir.path(),
            &["perform", "--json", "--config", route.to_str().unwrap()],
        );
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert!(
            doc["contacts"].as_array().unwrap().is_empty(),
            "{name} collides"
        );
    }
}

#[test]
fn the_contest_dragon_collides_on_the_parade() {
    let dir = tempfile::tempdir().unwrap();
    let route = routes_dir().join("parade.toml");
    let out = dragon(
        dir.path(),
        &[
            "perform",
            "--json",
            "--config",
            route.to_str().unwrap(),
            "--benches",
            "223",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["first_contact"]["benches"][0], 1);
}

#[test]
fn perform_table_writes_the_result1_layout() {
    let dir = tempfile::tempdir().unwrap();
    let route = dir.path().join("short.toml");
    std::fs::write(
        &route,
        "[route]\nstart = [0.0, 0.0]\nfrom_s = 0.0\nto_s = 5.0\n[[route.segment]]\nkind = \"line\"\nlength_m = 30.0\n",
    )
    .unwrap();
    let out = dragon(
        dir.path(),
        &[
            "perform",
            "--table",
            "--route",
            route.to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(dir.path().join("res/perform.xlsx").exists());
}

#[test]
fn bad_route_descriptions_name_the_key_and_write_nothing() {
    for (body, key) in [
        (
            "[[route.segment]]\nkind = \"zigzag\"\n",
            "route.segment[1].kind",
        ),
        (
            "[[route.segment]]\nkind = \"s_turn\"\n",
            "route.segment[1].kind",
        ),
        (
            "[[route.segment]]\nkind = \"line\"\nlength_m = 3.0\n[[route.segment]]\nkind = \"line\"\nlength_m = 0.0\n",
            "route.segment[2].length_m",
        ),
        (
            "[[route.segment]]\nkind = \"line\"\nlength_m = -1.0\n",
            "route.segment[1].length_m",
        ),
        (
            "[[route.segment]]\nkind = \"spiral_in\"\npitch_m = 1.0\nfrom_r_m = 3.0\nto_r_m = 5.0\n",
            "route.segment[1].to_r_m",
        ),
        (
            "[[route.segment]]\nkind = \"arc\"\nradius_m = nan\nangle_deg = 90.0\n",
            "route.segment[1].radius_m",
        ),
        (
            "[[route.segment]]\nkind = \"line\"\nlength_m = 3.0\nradius_m = 2.0\n",
            "route.segment[1].radius_m",
        ),
        (
            "[[route.segment]]\nkind = \"line\"\nlength_m = 3.0\n[[route.segment]]\nkind = \"spiral_out\"\nto_r_m = 3.0\n",
            "route.segment[2].kind",
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("route.toml");
        std::fs::write(&path, format!("[route]\n{body}")).unwrap();
        let out = dragon(
            dir.path(),
            &[
                "perform",
                "--table",
                "--route",
                path.to_str().unwrap(),
                "--out",
                "res",
            ],
        );
        assert_eq!(out.status.code(), Some(2), "{body}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(key), "{body}: {err}");
        assert!(
            !dir.path().join("res").exists(),
            "a file was written for {body}"
        );
    }
}

#[test]
fn perform_on_a_tighter_contest_turn_agrees_with_max_speed_and_finishes() {
    // Once, golden-section searches far from σ = 0 never ended (their 1e-13 m tolerance is
    // finer than the arguments' last place there); this turn sits 497 m along the route.
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["perform", "--json", "--radius", "4.3"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let out = dragon(dir.path(), &["max-speed", "--json", "--radius", "4.3"]);
    let q5: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let (a, b) = (
        doc["head_speed_limit_m_s"].as_f64().unwrap(),
        q5["head_speed_m_s"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 1e-8 * b, "{a} vs {b}");
}

#[test]
fn a_perform_table_too_wide_for_a_sheet_is_refused_with_the_step_named() {
    let dir = tempfile::tempdir().unwrap();
    let route = routes_dir().join("contest.toml");
    let out = dragon(
        dir.path(),
        &[
            "perform",
            "--table",
            "--route",
            route.to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    // The contest route's 1377 s span at the 1 s step fits; at 0.01 s it would not.
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let fine = dir.path().join("fine.toml");
    let text = std::fs::read_to_string(&route)
        .unwrap()
        .replace("[route]\n", "[route]\nstep_s = 0.01\n");
    std::fs::write(&fine, text).unwrap();
    let out = dragon(
        dir.path(),
        &[
            "perform",
            "--table",
            "--route",
            fine.to_str().unwrap(),
            "--out",
            "res2",
        ],
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("route.step_s"));
    assert!(!dir.path().join("res2").exists());
}
