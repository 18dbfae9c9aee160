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
    // The route reaches 17 m from the centre on both sides; the run-up coiling on beyond
    // 17 m is not counted (with it the box was 44.80 m wide).
    let width = doc["footprint"]["width_m"].as_f64().unwrap();
    assert!(width > 34.0 && width < 40.0, "{width}");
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

#[test]
fn a_plan_whose_dragon_touches_itself_says_so_everywhere_and_strict_fails() {
    let dir = tempfile::tempdir().unwrap();
    let route = routes_dir().join("parade.toml");
    let route = route.to_str().unwrap();
    // The parade's streets are too tight for the 223-bench contest dragon.
    let args = ["floor-plan", "--json", "--route", route, "--benches", "223"];
    let mut first_run = args.to_vec();
    first_run.extend(["--out", "res"]);
    let out = dragon(dir.path(), &first_run);
    let err = String::from_utf8_lossy(&out.stderr);
    let doc = json_of(&out);
    let contacts = doc["contacts"].as_array().unwrap();
    assert!(!contacts.is_empty(), "{doc}");
    let first = &contacts[0];
    for key in ["from_s", "to_s", "benches", "stations_m"] {
        assert!(first.get(key).is_some(), "contacts lack {key}: {first}");
    }
    assert!(doc["jumps"].is_array());
    let warning = err
        .lines()
        .find(|l| l.starts_with("dragon: warning: this figure cannot be performed"))
        .unwrap_or_else(|| panic!("no warning on stderr: {err}"));
    let (a, b) = (first["benches"][0].clone(), first["benches"][1].clone());
    assert!(
        warning.contains(&format!("benches {a} and {b} touch")),
        "{warning}"
    );
    let svg = std::fs::read_to_string(dir.path().join("res/floor-plan.svg")).unwrap();
    assert!(svg.contains("NOT PERFORMABLE AS DRAWN"));

    let mut strict = args.to_vec();
    strict.extend(["--strict", "--out", "strict"]);
    let out = dragon(dir.path(), &strict);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.lines()
            .last()
            .unwrap()
            .starts_with("dragon: --strict: "),
        "{err}"
    );
    assert!(
        dir.path().join("strict/floor-plan.pdf").exists(),
        "the plan is still written"
    );
}

#[test]
fn a_plan_without_contacts_has_empty_lists_no_warning_and_passes_strict() {
    let dir = tempfile::tempdir().unwrap();
    let route = routes_dir().join("parade.toml");
    let out = dragon(
        dir.path(),
        &[
            "floor-plan",
            "--json",
            "--strict",
            "--route",
            route.to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    let doc = json_of(&out);
    assert_eq!(doc["benches"], 50);
    assert_eq!(doc["contacts"], serde_json::json!([]));
    assert_eq!(doc["jumps"], serde_json::json!([]));
    assert!(!err.contains("warning"), "{err}");
    // What the plan counts is the marked route: inside the whole span's box, and smaller
    // than it by the 84 m the 50 benches stand on behind the start.
    let (f, whole) = (&doc["footprint"], &doc["span_footprint"]);
    for (key, inside) in [
        ("min_x_m", true),
        ("min_y_m", true),
        ("max_x_m", false),
        ("max_y_m", false),
    ] {
        let (a, b) = (f[key].as_f64().unwrap(), whole[key].as_f64().unwrap());
        assert!(if inside { a >= b } else { a <= b }, "{key}: {a} vs {b}");
    }
    assert!(whole["min_x_m"].as_f64().unwrap() < f["min_x_m"].as_f64().unwrap() - 80.0);
    assert!(doc["run_up_m"].as_f64().unwrap() > 80.0);
}
