//! `dragon tempo` and `dragon floor-plan --tempo` as a user runs them: the JSON fields of the
//! contract, the files, the workbook's layout, bad input (exit 2, the key named, no file),
//! and the cue sheet on the planned clock.

mod common;

use std::path::Path;

use common::dragon;

/// A small figure that plans in well under a second: a street, a U-turn and back.
const FIGURE: &str = include_str!("../../../routes/u-turn.toml");

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

#[test]
fn tempo_json_has_the_contract_fields_and_writes_its_files() {
    let dir = tempfile::tempdir().unwrap();
    let config = write(dir.path(), "figure.toml", FIGURE);
    let out = dragon(
        dir.path(),
        &["tempo", "--config", &config, "--json", "--out", "out"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let time = doc["time_s"].as_f64().unwrap();
    let constant = doc["constant"]["time_s"].as_f64().unwrap();
    let envelope = doc["envelope_time_s"].as_f64().unwrap();
    assert!(envelope <= time, "{envelope} s against {time} s");
    assert!(doc["constant"]["head_speed_m_s"].as_f64().unwrap() > 0.0);
    let saving = doc["saving"].as_f64().unwrap();
    assert!((saving - (1.0 - time / constant)).abs() < 1e-12);
    let profile = doc["profile"].as_array().unwrap();
    assert!(profile.len() > 10);
    for p in profile {
        for key in ["station_m", "time_s", "head_speed_m_s"] {
            assert!(p[key].is_number(), "{p}");
        }
        let limit = p["binding"]["limit"].as_str().unwrap();
        assert!(
            ["handle_speed", "handle_accel", "head_speed", "rest"].contains(&limit),
            "{limit}"
        );
        assert!(p["binding"]["handle"].is_u64());
    }
    assert_eq!(profile.last().unwrap()["time_s"].as_f64().unwrap(), time);
    // The constant speed is perform's head speed limit over the same span.
    let out = dragon(dir.path(), &["perform", "--config", &config, "--json"]);
    let perform: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        perform["head_speed_limit_m_s"].as_f64().unwrap(),
        doc["constant"]["head_speed_m_s"].as_f64().unwrap()
    );
    for name in ["tempo.csv", "tempo.xlsx", "tempo.svg", "tempo.png"] {
        assert!(dir.path().join("out").join(name).is_file(), "{name}");
    }
    let csv = std::fs::read_to_string(dir.path().join("out/tempo.csv")).unwrap();
    assert_eq!(csv.lines().count(), profile.len() + 1);
    // The workbook lists every handle at every whole second of the plan.
    use calamine::{Reader, Xlsx, open_workbook};
    let mut book: Xlsx<_> = open_workbook(dir.path().join("out/tempo.xlsx")).unwrap();
    let sheets = book.sheet_names();
    let first = book.worksheet_range(&sheets[0]).unwrap();
    assert_eq!(first.get_size().1, 1 + time.floor() as usize + 1);
    // The route is free of contact: the windows perform reports, none, and no warning.
    assert_eq!(doc["contacts"], perform["contacts"]);
    assert_eq!(doc["contacts"], serde_json::json!([]));
    assert!(doc["chain_jump"].is_null());
}

/// A route on which benches touch is planned all the same: its contact windows are perform's,
/// and one warning line says so, with exit 0.
#[test]
fn tempo_on_a_colliding_route_lists_perform_s_contacts_and_warns() {
    let dir = tempfile::tempdir().unwrap();
    // The head runs a full circle and meets the body still coming in over the join.
    let lasso = r#"
[dragon]
benches = 30
[route]
start = [0.0, -5.0]
heading_deg = 90.0
from_s = 20.0
[[route.segment]]
kind = "line"
length_m = 5.0
[[route.segment]]
kind = "arc"
radius_m = 5.0
angle_deg = 360.0
turn = "left"
[[route.segment]]
kind = "line"
length_m = 40.0
"#;
    let config = write(dir.path(), "lasso.toml", lasso);
    let args = ["--config", &config, "--json"];
    let out = dragon(
        dir.path(),
        &[&["tempo", "--no-table", "--out", "out"][..], &args[..]].concat(),
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let perform = dragon(dir.path(), &[&["perform"][..], &args[..]].concat());
    let perform: serde_json::Value = serde_json::from_slice(&perform.stdout).unwrap();
    assert_eq!(doc["contacts"], perform["contacts"]);
    let windows = doc["contacts"].as_array().unwrap();
    assert!(!windows.is_empty(), "{}", doc["contacts"]);
    let warnings: Vec<_> = stderr
        .lines()
        .filter(|l| l.starts_with("dragon: warning: "))
        .collect();
    assert_eq!(warnings.len(), 1, "{stderr}");
    assert!(warnings[0].contains("touch"), "{}", warnings[0]);
}

#[test]
fn bad_tempo_input_exits_2_naming_the_key_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let config = write(dir.path(), "figure.toml", FIGURE);
    let jump = write(
        dir.path(),
        "jump.toml",
        &FIGURE.replace("radius_m = 6.0", "radius_m = 0.5"),
    );
    let cases: [(&[&str], &str); 7] = [
        (&["--max-accel", "0"], "tempo.max_handle_accel_m_s2"),
        (&["--max-accel", "-1"], "tempo.max_handle_accel_m_s2"),
        (&["--max-accel", "NaN"], "tempo.max_handle_accel_m_s2"),
        (&["--max-handle-speed", "NaN"], "tempo.max_handle_speed_m_s"),
        (&["--max-head-speed", "NaN"], "tempo.max_head_speed_m_s"),
        (&["--max-head-speed", "2.5"], "tempo.max_head_speed_m_s"),
        (&["--station-step", "0"], "tempo.station_step_m"),
    ];
    for (flags, key) in cases {
        let mut args = vec!["tempo", "--config", &config, "--out", "bad"];
        args.extend_from_slice(flags);
        let out = dragon(dir.path(), &args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{flags:?}: {err}");
        assert!(err.contains(key), "{flags:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(!dir.path().join("bad").exists(), "{flags:?} wrote files");
    }
    let out = dragon(dir.path(), &["tempo", "--config", &jump, "--out", "bad"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("route") && err.contains("cannot follow"),
        "{err}"
    );
    assert!(!dir.path().join("bad").exists());
}

#[test]
fn floor_plan_cues_follow_the_tempo_plan() {
    let dir = tempfile::tempdir().unwrap();
    let config = write(dir.path(), "figure.toml", FIGURE);
    let out = dragon(
        dir.path(),
        &["tempo", "--config", &config, "--json", "--no-table"],
    );
    let tempo: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let out = dragon(
        dir.path(),
        &[
            "floor-plan",
            "--config",
            &config,
            "--tempo",
            "--out",
            "plan",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("Cues at the planned tempo"), "{stdout}");
    let cues = std::fs::read_to_string(dir.path().join("plan/cues.csv")).unwrap();
    assert!(
        cues.contains("head slows to") || cues.contains("head speeds up to"),
        "{cues}"
    );
    let last = cues.lines().last().unwrap();
    let end: f64 = last.split(',').next().unwrap().parse().unwrap();
    assert!(
        (end - tempo["time_s"].as_f64().unwrap()).abs() < 1e-6,
        "{last} against {}",
        tempo["time_s"]
    );
    // Times increase down the sheet.
    let times: Vec<f64> = cues
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert!(times.windows(2).all(|w| w[0] <= w[1] + 1e-9), "{times:?}");
}

#[test]
fn tempo_lists_its_files_one_a_line_without_blank_lines_between() {
    let dir = tempfile::tempdir().unwrap();
    let config = write(dir.path(), "figure.toml", FIGURE);
    let out = dragon(
        dir.path(),
        &["tempo", "--config", &config, "--no-table", "--out", "out"],
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    let lines: Vec<&str> = text.lines().collect();
    let first = lines
        .iter()
        .position(|l| l.starts_with("wrote "))
        .unwrap_or_else(|| panic!("no file named: {text}"));
    let wrote: Vec<&str> = lines[first..].to_vec();
    assert_eq!(wrote.len(), 3, "tempo.csv, tempo.svg, tempo.png: {text}");
    assert!(
        wrote.iter().all(|l| l.starts_with("wrote ")),
        "nothing between the files: {text:?}"
    );
    assert!(first > 1 && lines[first - 1].is_empty(), "{text:?}");
    assert!(
        !lines[first - 2].is_empty(),
        "one blank line, not two: {text:?}"
    );
}

/// Sections, the stride and the bar, set wrong in the file or on the command line: exit 2,
/// one line naming the key, no file.
#[test]
fn bad_sections_and_drum_exit_2_naming_the_key_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let with = |name: &str, table: &str| {
        write(
            dir.path(),
            name,
            &FIGURE.replace("[tempo]\n", &format!("[tempo]\n{table}\n")),
        )
    };
    let cases = [
        (with("zero.toml", "sections = 0"), "tempo.sections"),
        (with("many.toml", "sections = 13"), "tempo.sections"),
        (with("word.toml", "sections = \"many\""), "tempo.sections"),
        (with("negative.toml", "sections = -2"), "tempo.sections"),
        (
            with("stride.toml", "sections = 2\nstride_m = 0.0"),
            "tempo.stride_m",
        ),
        (with("back.toml", "stride_m = -0.7"), "tempo.stride_m"),
        (
            with("nan.toml", "sections = 2\nstride_m = nan"),
            "tempo.stride_m",
        ),
        (
            with("bar.toml", "sections = 2\nbeats_per_bar = 0"),
            "tempo.beats_per_bar",
        ),
    ];
    for (config, key) in &cases {
        let out = dragon(dir.path(), &["tempo", "--config", config, "--out", "bad"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{config}: {err}");
        assert!(err.contains(key), "{config}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(!dir.path().join("bad").exists(), "{config} wrote files");
    }
    let config = write(dir.path(), "figure.toml", FIGURE);
    for flag in ["0", "auto2", "-1"] {
        let out = dragon(
            dir.path(),
            &[
                "tempo",
                "--config",
                &config,
                "--out",
                "bad",
                "--sections",
                flag,
            ],
        );
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "--sections {flag}: {err}");
        assert!(err.contains("sections"), "--sections {flag}: {err}");
        assert!(!dir.path().join("bad").exists());
    }
}

/// `--sections` gives the sections in the JSON beside the exact plan, and writes the drum's
/// files; the CSV follows the sectioned plan.
#[test]
fn sections_are_in_the_json_and_the_drum_files_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let config = write(dir.path(), "figure.toml", FIGURE);
    let out = dragon(
        dir.path(),
        &[
            "tempo",
            "--config",
            &config,
            "--json",
            "--out",
            "out",
            "--sections",
            "3",
            "--no-table",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let time = doc["time_s"].as_f64().unwrap();
    let exact = doc["exact_time_s"].as_f64().unwrap();
    assert!(exact <= time, "{exact} s against {time} s");
    assert!(doc["sections_lower_bound_s"].as_f64().unwrap() <= time);
    assert_eq!(doc["drum"]["stride_m"].as_f64(), Some(0.7));
    let sections = doc["sections"].as_array().unwrap();
    assert!(!sections.is_empty() && sections.len() <= 3);
    for s in sections {
        for key in [
            "from_station_m",
            "to_station_m",
            "from_s",
            "to_s",
            "head_speed_m_s",
            "beats_per_minute",
        ] {
            assert!(s[key].is_number(), "{key}: {s}");
        }
        let bpm = 60.0 * s["head_speed_m_s"].as_f64().unwrap() / 0.7;
        assert!((s["beats_per_minute"].as_f64().unwrap() - bpm).abs() < 1e-9);
        assert!(s["binding"]["limit"].is_string() && s["binding"]["handle"].is_u64());
    }
    assert_eq!(sections.last().unwrap()["to_s"].as_f64().unwrap(), time);
    for name in [
        "tempo.csv",
        "tempo.svg",
        "tempo.png",
        "tempo.mid",
        "tempo.wav",
    ] {
        assert!(dir.path().join("out").join(name).is_file(), "{name}");
    }
    // The CSV is the sectioned plan at full precision: its last row is the plan's end.
    let csv = std::fs::read_to_string(dir.path().join("out/tempo.csv")).unwrap();
    let last = csv.lines().last().unwrap();
    let t: f64 = last.split(',').nth(1).unwrap().parse().unwrap();
    assert_eq!(t, time);
    // The figure draws the sections over the exact plan and the envelope, names the
    // segments at their joins, and, off the contest route, leaves question 5 out.
    let svg = std::fs::read_to_string(dir.path().join("out/tempo.svg")).unwrap();
    for text in [
        "section speeds",
        "exact plan&apos;s head speed",
        "speed envelope V / max ratio",
        "segment 1 · line 20 m",
        "segment 2 · arc r 6 m, 180°",
        "segment 3 · line 20 m",
        "best constant speed",
    ] {
        let plain = text.replace("&apos;", "'");
        assert!(svg.contains(text) || svg.contains(&plain), "{text}");
    }
    assert!(!svg.contains("question 5"));
    // Without sections there are none, and the exact plan is the plan.
    let out = dragon(
        dir.path(),
        &[
            "tempo",
            "--config",
            &config,
            "--json",
            "--out",
            "plain",
            "--no-table",
        ],
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(doc["sections"].is_null());
    assert_eq!(doc["exact_time_s"], doc["time_s"]);
    assert!(!dir.path().join("plain/tempo.mid").exists());
}
