//! The real `dragon` binary on questions 4 and 5: result4.xlsx against the template and the
//! library, the JSON fields of interface.md, the profile CSV, and bad input refused.

mod common;
use common::dragon;

use std::path::{Path, PathBuf};

use calamine::{Data, Reader, Xlsx, open_workbook};
use dragon_core::solve::turnaround::{Turnaround, turn_table};

fn round6(v: f64) -> f64 {
    (v * 1e6).round() / 1e6
}

fn sheets(path: &Path) -> Vec<(String, calamine::Range<Data>)> {
    let mut wb: Xlsx<_> = open_workbook(path).expect("workbook opens");
    let names = wb.sheet_names().to_vec();
    names
        .into_iter()
        .map(|n| (n.clone(), wb.worksheet_range(&n).expect("sheet reads")))
        .collect()
}

fn strings(r: &calamine::Range<Data>) -> Vec<((u32, u32), String)> {
    let (r0, c0) = r.start().unwrap_or((0, 0));
    r.cells()
        .filter_map(|(i, j, d)| match d {
            Data::String(s) => Some(((i as u32 + r0, j as u32 + c0), s.clone())),
            _ => None,
        })
        .collect()
}

#[test]
fn turn_writes_result4_like_the_template_with_the_library_values() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["turn"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    for published in [
        "13.621245",
        "3.005418",
        "1.502709",
        "-2.711856",
        "7.778034",
        "0.999904",
    ] {
        assert!(stdout.contains(published), "{published} missing:\n{stdout}");
    }
    let produced = sheets(&dir.path().join("results/result4.xlsx"));
    let template = sheets(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../dragon-io/tests/templates/result4.xlsx"),
    );
    let names =
        |s: &[(String, calamine::Range<Data>)]| s.iter().map(|x| x.0.clone()).collect::<Vec<_>>();
    assert_eq!(names(&template), names(&produced));
    for ((name, t), (_, p)) in template.iter().zip(&produced) {
        assert_eq!(strings(t), strings(p), "labels of {name}");
        assert!(matches!(p.get_value((0, 0)), None | Some(Data::Empty)));
    }
    let table = turn_table(&Turnaround::CONTEST, -100.0, 100.0, 1.0).unwrap();
    let num = |r: &calamine::Range<Data>, row: u32, col: u32| match r.get_value((row, col)) {
        Some(Data::Float(v)) => *v,
        other => panic!("no number at ({row}, {col}): {other:?}"),
    };
    let (pos, speed) = (&produced[0].1, &produced[1].1);
    for t in (0..table.times_s.len()).step_by(7) {
        for h in (0..table.handles).step_by(5) {
            let p = table.position(t, h);
            assert_eq!(num(pos, 1 + 2 * h as u32, 1 + t as u32), round6(p.x));
            assert_eq!(num(pos, 2 + 2 * h as u32, 1 + t as u32), round6(p.y));
            assert_eq!(
                num(speed, 1 + h as u32, 1 + t as u32),
                round6(table.speed_m_s(t, h))
            );
        }
    }
}

#[test]
fn turn_json_carries_the_interface_fields() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["turn", "--json", "--shortest"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    assert_eq!(round6(v["length_m"].as_f64().unwrap()), 13.621245);
    assert_eq!(round6(v["radii_m"][0].as_f64().unwrap()), 3.005418);
    assert_eq!(round6(v["radii_m"][1].as_f64().unwrap()), 1.502709);
    assert!(v["angle_rad"].as_f64().unwrap() > 3.0);
    assert_eq!(round6(v["entry"]["x_m"].as_f64().unwrap()), -2.711856);
    assert_eq!(round6(v["entry"]["y_m"].as_f64().unwrap()), -3.591078);
    let s = &v["shortest"];
    assert!(s["radius_m"].as_f64().unwrap() < 4.5);
    assert!(s["saving_m"].as_f64().unwrap() > 0.0);
    assert!(s["obstacle"]["kind"].is_string());
}

#[test]
fn a_turn_too_tight_names_the_bench_and_the_segment_that_jump() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["turn", "--radius", "1.5", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    let j = &v["chain_jump"];
    // The 1.65 m body benches cannot follow the second arc, whose diameter is below that.
    assert_eq!(j["bench"], 2, "{j}");
    assert_eq!(j["segment"], 3, "{j}");
    assert_eq!(j["segment_name"], "second arc", "{j}");
    let r2 = v["radii_m"][1].as_f64().unwrap();
    assert_eq!(j["radius_m"].as_f64().unwrap(), r2);
    assert!(2.0 * r2 < j["spacing_m"].as_f64().unwrap(), "{j}");
    assert!(j["description"].as_str().unwrap().contains("bench 2"));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(&format!(
            "(route segment 3, the second arc of radius {r2:.3} m)"
        )),
        "{stderr}"
    );
    // A turn the chain follows has none.
    let out = dragon(dir.path(), &["turn", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    assert!(v["chain_jump"].is_null());
}

#[test]
fn max_speed_json_and_profile() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["max-speed", "--json", "--profile", "q5.csv"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    let vmax = v["head_speed_m_s"].as_f64().unwrap();
    assert_eq!(round6(vmax), 1.246266);
    assert!((v["max_ratio"].as_f64().unwrap() * vmax - 2.0).abs() < 1e-12);
    assert!(v["handle"].as_u64().unwrap() < 224);
    assert!(v["time_s"].as_f64().unwrap() > 0.0);
    let csv = std::fs::read_to_string(dir.path().join("q5.csv")).unwrap();
    assert!(csv.starts_with("time_s,max_ratio,handle\n"));
    let top = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    assert!(top <= v["max_ratio"].as_f64().unwrap() + 1e-12 && top > 1.6);
    // A lower limit scales the answer.
    let out = dragon(dir.path(), &["max-speed", "--json", "--limit", "1.0"]);
    let w: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((w["head_speed_m_s"].as_f64().unwrap() - 0.5 * vmax).abs() < 1e-12);
}

#[test]
fn bad_turn_input_exits_2_with_one_line_and_no_file() {
    for args in [
        &["turn", "--radius", "-1"][..],
        &["turn", "--ratio", "0"],
        &["turn", "--from", "10", "--to", "0"],
        &["max-speed", "--limit", "0"],
        &["max-speed", "--ratio", "3"],
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = dragon(dir.path(), args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains("turn."), "{args:?}: {err}");
        assert!(
            std::fs::read_dir(dir.path()).unwrap().next().is_none(),
            "{args:?} left a file"
        );
    }
}

#[test]
fn min_head_speed_finds_a_turn_at_least_that_fast_and_shorter_than_the_configured_one() {
    let dir = tempfile::tempdir().unwrap();
    let out = common::dragon(
        dir.path(),
        &["max-speed", "--json", "--min-head-speed", "1.0"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let v = doc["head_speed_m_s"].as_f64().unwrap();
    let r = doc["radius_m"].as_f64().unwrap();
    assert!(v >= 1.0, "{v}");
    assert!(
        r < 4.5 && r > doc["shortest"]["radius_m"].as_f64().unwrap(),
        "{r}"
    );
}
