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
