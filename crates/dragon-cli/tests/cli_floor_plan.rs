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

/// The sheet with its generation date blanked, as the stored sheet has it.
fn undated(svg: &str) -> String {
    match svg.find("generated ") {
        Some(k) => {
            let at = k + "generated ".len();
            format!("{}YYYY-MM-DD{}", &svg[..at], &svg[at + 10..])
        }
        None => svg.to_string(),
    }
}

#[test]
fn without_tempo_the_sheet_is_unchanged() {
    let dir = tempfile::tempdir().unwrap();
    let route = routes_dir().join("parade.toml");
    let out = dragon(
        dir.path(),
        &[
            "floor-plan",
            "--paper",
            "a4",
            "--route",
            route.to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    assert_eq!(out.status.code(), Some(0));
    let svg = std::fs::read_to_string(dir.path().join("res/floor-plan.svg")).unwrap();
    let stored = include_str!("data/parade-a4-floor-plan.svg");
    assert!(undated(&svg) == stored, "the sheet without --tempo changed");
    let cues = std::fs::read_to_string(dir.path().join("res/cues.csv")).unwrap();
    let mut lines = cues.lines();
    assert_eq!(
        lines.next(),
        Some("time_s,event,handle,handle_name,station_m,x_m,y_m,speed_m_s,bar,bpm")
    );
    // Without a tempo plan the bar and the tempo are empty.
    assert!(lines.all(|l| l.ends_with(",,")), "{cues}");
    // Every row has the header's ten fields, a comma inside a quoted event included.
    for line in cues.lines() {
        assert_eq!(csv_fields(line), 10, "{line}");
    }
    assert!(
        cues.contains("\"end of the performance, duration"),
        "{cues}"
    );
}

/// The number of fields of one CSV line (RFC 4180 quoting, no line breaks inside).
fn csv_fields(line: &str) -> usize {
    let (mut fields, mut quoted) = (1, false);
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => fields += 1,
            _ => {}
        }
    }
    fields
}

#[test]
fn with_tempo_and_sections_the_sheet_and_the_cues_are_in_beats() {
    let dir = tempfile::tempdir().unwrap();
    let route = routes_dir().join("parade.toml");
    let route = route.to_str().unwrap();
    let tempo = dragon(
        dir.path(),
        &[
            "tempo",
            "--json",
            "--no-table",
            "--sections",
            "3",
            "--route",
            route,
            "--out",
            "tempo",
        ],
    );
    let plan = json_of(&tempo);
    let out = dragon(
        dir.path(),
        &[
            "floor-plan",
            "--tempo",
            "--sections",
            "3",
            "--paper",
            "a4",
            "--route",
            route,
            "--out",
            "res",
        ],
    );
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("t from the head's first step"), "{stdout}");
    let stride = plan["drum"]["stride_m"].as_f64().unwrap();
    let per_bar = plan["drum"]["beats_per_bar"].as_f64().unwrap();
    let span0 = plan["span_m"][0].as_f64().unwrap();
    let sections = plan["sections"].as_array().unwrap();
    assert_eq!(sections.len(), 3, "{plan}");
    let bpm_of = |v: f64| 60.0 * v / stride;

    let cues = std::fs::read_to_string(dir.path().join("res/cues.csv")).unwrap();
    let mut lines = cues.lines();
    let header = lines.next().unwrap();
    assert!(header.ends_with(",bar,bpm"), "{header}");
    let rows: Vec<(f64, String, u64, f64)> = lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let n = f.len();
            (
                f[0].parse().unwrap(),
                f[1].to_string(),
                f[n - 2].parse().unwrap(),
                f[n - 1].parse().unwrap(),
            )
        })
        .collect();
    let mut last_bar = 1;
    for (t, event, bar, bpm) in &rows {
        // The section in force: the last one begun by then.
        let k = sections
            .iter()
            .filter(|s| s["from_s"].as_f64().unwrap() <= t + 1e-9)
            .count()
            .max(1);
        let v = sections[k - 1]["head_speed_m_s"].as_f64().unwrap();
        assert!((bpm - bpm_of(v)).abs() < 1e-9, "{event} at {t}: {bpm}");
        assert!(
            *bar >= last_bar,
            "{event} at {t}: bar {bar} after {last_bar}"
        );
        last_bar = *bar;
    }
    assert!(last_bar > 1);
    let svg = std::fs::read_to_string(dir.path().join("res/floor-plan.svg")).unwrap();
    assert!(svg.contains("t from the head's first step"));
    let planned = format!(
        "Duration {:.1} s at the tempo plan",
        plan["time_s"].as_f64().unwrap()
    );
    assert!(svg.contains(&planned), "{planned}");
    for s in sections {
        let (from_s, v) = (
            s["from_s"].as_f64().unwrap(),
            s["head_speed_m_s"].as_f64().unwrap(),
        );
        let cue = format!("drum to {:.0} BPM at stake ", bpm_of(v));
        let row = rows
            .iter()
            .find(|r| r.1.starts_with(&cue) && (r.0 - from_s).abs() < 1e-9)
            .unwrap_or_else(|| panic!("no `{cue}` at {from_s} s in {cues}"));
        let beats = ((s["from_station_m"].as_f64().unwrap() - span0) / stride).floor();
        assert_eq!(row.2, (beats / per_bar).floor() as u64 + 1);
        assert!(svg.contains(&cue), "{cue}");
        assert!(stdout.contains(&cue), "{cue}");
    }
}

#[test]
fn floor_plan_sections_zero_exits_2_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(
        dir.path(),
        &["floor-plan", "--tempo", "--sections", "0", "--out", "res"],
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("tempo.sections"), "{err}");
    assert!(!dir.path().join("res").exists());
}

#[test]
fn with_tempo_the_warnings_read_the_same_clock_as_the_cues() {
    let dir = tempfile::tempdir().unwrap();
    let route = routes_dir().join("parade.toml");
    let out = dragon(
        dir.path(),
        &[
            "floor-plan",
            "--tempo",
            "--sections",
            "2",
            "--benches",
            "223",
            "--route",
            route.to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(0), "{err}");
    let warning = err
        .lines()
        .find(|l| l.starts_with("dragon: warning: this figure cannot be performed"))
        .unwrap_or_else(|| panic!("no warning: {err}"));
    assert!(
        warning.contains("t from the head's first step"),
        "{warning}"
    );
    let cues = std::fs::read_to_string(dir.path().join("res/cues.csv")).unwrap();
    let opens: f64 = cues
        .lines()
        .find(|l| l.contains("contact X1 opens"))
        .and_then(|l| l.split(',').next())
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        warning.contains(&format!("touch from t = {opens:.3} s")),
        "{warning} vs {opens}"
    );
    let svg = std::fs::read_to_string(dir.path().join("res/floor-plan.svg")).unwrap();
    assert!(svg.contains(&format!("{opens:.1}")), "the banner's time");
}
