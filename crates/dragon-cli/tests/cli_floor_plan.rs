//! `dragon floor-plan`: the four files and the JSON contract on the contest route and an
//! example route, and bad input refused with one line, exit code 2 and no file.

mod common;

use common::dragon;

fn routes_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes")
}

/// The JSON document of a successful run.
fn json_of(out: &std::process::Output) -> serde_json::Value {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn floor_plan_writes_its_four_files_and_the_json_contract() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["floor-plan", "--json", "--out", "res"]);
    let doc = json_of(&out);
    assert_eq!(doc["scale"], "1:200");
    assert_eq!(doc["paper"]["name"], "A3");
    assert!(doc["stakes"].as_u64().unwrap() > 1000);
    assert!(doc["footprint"]["width_m"].as_f64().unwrap() > 40.0);
    for name in ["floor-plan.svg", "floor-plan.pdf", "stakes.csv", "cues.csv"] {
        assert!(dir.path().join("res").join(name).exists(), "{name}");
    }
    assert_eq!(doc["files"].as_array().unwrap().len(), 4);
}

#[test]
fn floor_plan_draws_an_example_route_on_a4() {
    let dir = tempfile::tempdir().unwrap();
    let route = routes_dir().join("parade.toml");
    let out = dragon(
        dir.path(),
        &[
            "floor-plan",
            "--json",
            "--paper",
            "a4",
            "--route",
            route.to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    let doc = json_of(&out);
    assert_eq!(doc["paper"]["name"], "A4");
}

#[test]
fn bad_floor_plan_input_exits_2_with_one_line_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let bad_route = dir.path().join("route.toml");
    std::fs::write(
        &bad_route,
        "[route]\n[[route.segment]]\nkind = \"s_turn\"\n",
    )
    .unwrap();
    for (args, key) in [
        (vec!["--station-m", "0"], "--station-m"),
        (vec!["--station-m", "nan"], "--station-m"),
        (vec!["--paper", "a5"], "--paper"),
        (vec!["--clearance-m", "-1"], "--clearance-m"),
        (
            vec!["--route", bad_route.to_str().unwrap()],
            "route.segment[1].kind",
        ),
    ] {
        let mut all = vec!["floor-plan", "--out", "res"];
        all.extend(&args);
        let out = dragon(dir.path(), &all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(key), "{args:?}: {err}");
        assert!(!dir.path().join("res").exists(), "{args:?} wrote a file");
    }
}
