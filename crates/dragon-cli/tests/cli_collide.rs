//! The real `dragon` binary in a temporary directory for questions 2 and 3: the termination
//! time, result2.xlsx against the official template, the trace, the minimum pitch with its
//! evidence, the scan, and bad input refused with exit code 2 and no file left behind.

mod common;
use common::dragon;

use std::path::Path;
use std::process::Output;

use calamine::{Data, Reader, Xlsx, open_workbook};

fn json_of(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document on stdout")
}

fn cells(path: &Path) -> Vec<Vec<Data>> {
    let mut wb: Xlsx<_> = open_workbook(path).expect("readable workbook");
    let range = wb.worksheet_range("Sheet1").expect("Sheet1");
    range.rows().map(|r| r.to_vec()).collect()
}

#[test]
fn collide_reports_t_the_pair_and_writes_result2_like_the_template() {
    let dir = tempfile::tempdir().unwrap();
    let v = json_of(&dragon(
        dir.path(),
        &["collide", "--json", "--trace", "trace.csv"],
    ));
    let t = v["time_s"].as_f64().unwrap();
    assert_eq!(format!("{t:.6}"), "412.473838");
    assert_eq!(v["benches"], serde_json::json!([1, 9]));
    let head = &v["head"];
    assert_eq!(format!("{:.6}", head["x_m"].as_f64().unwrap()), "1.209931");
    assert_eq!(format!("{:.6}", head["y_m"].as_f64().unwrap()), "1.942784");
    assert!(head["theta_rad"].as_f64().unwrap() > 0.0 && head["r_m"].as_f64().unwrap() > 0.0);
    // result2.xlsx: labels identical to the template cell for cell, values rounded to 6.
    let ours = cells(&dir.path().join("results/result2.xlsx"));
    let template = cells(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../dragon-io/tests/templates/result2.xlsx"),
    );
    assert_eq!(ours.len(), template.len());
    for (r, (a, b)) in ours.iter().zip(&template).enumerate() {
        for (c, (x, y)) in a.iter().zip(b).enumerate() {
            if r == 0 || c == 0 {
                assert_eq!(x.to_string(), y.to_string(), "label at row {r} col {c}");
            }
        }
    }
    assert_eq!(ours[2][3].to_string(), "0.991551");
    // The trace ends at T with separations that never go below zero before it.
    let trace = std::fs::read_to_string(dir.path().join("trace.csv")).unwrap();
    let rows: Vec<Vec<f64>> = trace
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(rows.len() > 8000);
    assert!(rows.iter().all(|r| r[1] >= 0.0));
}

#[test]
fn collide_says_so_when_nothing_touches() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(
        dir.path(),
        &[
            "collide",
            "--benches",
            "3",
            "--pitch",
            "1.7",
            "--start-turn",
            "3",
        ],
    );
    assert!(out.status.success());
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(stdout.contains("No contact"), "{stdout}");
    assert!(!dir.path().join("results/result2.xlsx").exists());
}

#[test]
fn min_pitch_reports_the_answer_with_its_evidence() {
    let dir = tempfile::tempdir().unwrap();
    let v = json_of(&dragon(dir.path(), &["min-pitch", "--json"]));
    let p = v["pitch_m"].as_f64().unwrap();
    assert!((0.450336..=0.450340).contains(&p), "{p}");
    assert_eq!(v["benches"][0], 1);
    assert!(v["head_r_m"].as_f64().unwrap() > 4.5);
    assert!(v["worst_overlap_m"].as_f64().unwrap() <= 1e-9);
    assert!(v["overlap_below_m"].as_f64().unwrap() > 0.0);
}

#[test]
fn min_pitch_scan_prints_intervals_and_writes_csv() {
    let dir = tempfile::tempdir().unwrap();
    let v = json_of(&dragon(
        dir.path(),
        &["min-pitch", "--scan", "0.44:0.47:0.01", "--json"],
    ));
    let iv = v["intervals_m"].as_array().unwrap();
    assert_eq!(iv.len(), 1);
    assert!((iv[0][0].as_f64().unwrap() - 0.46).abs() < 1e-9);
    let csv = std::fs::read_to_string(dir.path().join("results/min_pitch_scan.csv")).unwrap();
    assert!(csv.starts_with("pitch_m,feasible"));
}

#[test]
fn bad_min_pitch_input_exits_2_and_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    for args in [
        &["min-pitch", "--scan", "0.5:0.4:0.01"][..],
        &["min-pitch", "--radius", "-1"][..],
        &["collide", "--width", "0"][..],
    ] {
        let out = dragon(dir.path(), args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.lines().count(), 1, "{err}");
    }
    assert!(!dir.path().join("results").exists());
}
