//! `dragon map`, run as the real binary: its points agree with the single-question commands,
//! shards merge into the unsharded map, bad axes and answers are one-line input errors, the
//! heatmap's colours follow its colour bar, and an interrupted map resumes.

mod common;
use common::dragon;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

use serde_json::Value;

fn json_of(out: &std::process::Output) -> Value {
    assert!(
        out.status.success(),
        "dragon failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document")
}

fn sorted_lines(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).expect("CSV written");
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    lines.sort();
    lines
}

#[test]
fn one_axis_map_along_the_ratio_matches_max_speed_at_each_value() {
    let dir = tempfile::tempdir().unwrap();
    let doc = json_of(&dragon(
        dir.path(),
        &[
            "map",
            "--x",
            "turn.ratio=1:3:0.5",
            "--z",
            "max-speed.head_speed_m_s",
            "--json",
        ],
    ));
    let points = doc["points"].as_array().unwrap();
    assert_eq!(points.len(), 5);
    let mut answered = 0;
    for p in points {
        let k = p["x"].as_f64().unwrap().to_string();
        let out = dragon(dir.path(), &["max-speed", "--ratio", &k, "--json"]);
        match p["status"].as_str().unwrap() {
            "ok" => {
                answered += 1;
                let single = json_of(&out);
                assert_eq!(
                    p["value"].as_f64(),
                    single["head_speed_m_s"].as_f64(),
                    "k = {k}"
                );
            }
            "no-answer" => {
                // The single question refuses the same point with the same reason, which the
                // map gives without the key ("turn.ratio: ..." would read as a bad value).
                assert_eq!(out.status.code(), Some(2), "k = {k}");
                assert!(!p["reason"].as_str().unwrap().starts_with("turn."), "{p}");
                let err = String::from_utf8_lossy(&out.stderr);
                assert!(
                    err.contains(p["reason"].as_str().unwrap()),
                    "k = {k}: {err}"
                );
            }
            other => panic!("k = {k}: status {other}"),
        }
    }
    assert!(answered >= 3, "the contest ratio 2 and below have answers");
    for f in ["map.csv", "map.svg", "map.png"] {
        assert!(dir.path().join("results").join(f).is_file(), "{f}");
    }
}

#[test]
fn sharded_and_merged_is_the_unsharded_map_and_resume_reuses_points() {
    let dir = tempfile::tempdir().unwrap();
    let axes = [
        "--x",
        "turn.radius_m=4:4.5:0.25",
        "--y",
        "turn.ratio=1:2.5:0.5",
        "--z",
        "max-speed.head_speed_m_s",
    ];
    let run = |extra: &[&str]| {
        let mut args = vec!["map"];
        args.extend_from_slice(&axes);
        args.extend_from_slice(extra);
        json_of(&dragon(
            dir.path(),
            &[args.as_slice(), &["--json"]].concat(),
        ))
    };
    let whole = run(&["--out", "whole"]);
    assert_eq!(whole["points"].as_array().unwrap().len(), 12);
    let mut shards = Vec::new();
    for k in 1..=3 {
        let shard = format!("{k}/3");
        let doc = run(&["--shard", &shard, "--out", "shards"]);
        assert_eq!(doc["points"].as_array().unwrap().len(), 4);
        shards.push(format!("shards/map-{k}-of-3.csv"));
    }
    let mut merge = vec!["map", "--out", "merged", "--json", "--merge"];
    merge.extend(shards.iter().map(String::as_str));
    json_of(&dragon(dir.path(), &merge));
    let csv = |d: &str| dir.path().join(d).join("map.csv");
    assert_eq!(sorted_lines(&csv("merged")), sorted_lines(&csv("whole")));
    assert!(dir.path().join("merged/map.png").is_file());

    // A merge with a shard left out names what is missing.
    let out = dragon(
        dir.path(),
        &["map", "--merge", &shards[0], &shards[1], "--out", "partial"],
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("4 of 12 points are missing") && err.lines().count() == 1,
        "{err}"
    );

    // Resuming from one shard computes only the other points, and gives the same map.
    let resumed = run(&["--resume", &shards[0], "--out", "resumed"]);
    assert_eq!(resumed["resumed"], 4);
    assert_eq!(resumed["computed"], 8);
    assert_eq!(sorted_lines(&csv("resumed")), sorted_lines(&csv("whole")));
}

#[test]
fn bad_axes_and_answers_exit_2_with_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&[&str], &str); 9] = [
        (
            &["--x", "route.segment[1].turn=1:2:1", "--z", "turn.length_m"],
            "not a numeric configuration key",
        ),
        (
            &["--x", "route.name=1:2:1", "--z", "turn.length_m"],
            "not a numeric configuration key",
        ),
        (
            &["--x", "turn.radius=1:2:1", "--z", "turn.length_m"],
            "turn.radius: unknown configuration key",
        ),
        (
            &["--x", "turn.ratio=1:3:0.5", "--z", "turn.speed"],
            "unknown answer",
        ),
        (
            &["--x", "turn.ratio=3:1:0.5", "--z", "turn.length_m"],
            "empty range",
        ),
        (
            &["--x", "turn.ratio=1:3:0", "--z", "turn.length_m"],
            "empty range",
        ),
        (
            &["--x", "turn.ratio=1:3", "--z", "turn.length_m"],
            "FROM:TO:STEP",
        ),
        (
            &["--x", "dragon.benches=10:20:0.5", "--z", "turn.length_m"],
            "whole number",
        ),
        (
            &[
                "--x",
                "turn.ratio=1:3:0.5",
                "--y",
                "turn.ratio=1:2:0.5",
                "--z",
                "turn.length_m",
            ],
            "already the x axis",
        ),
    ];
    for (args, want) in cases {
        let out = dragon(dir.path(), &[&["map"], args].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(!dir.path().join("results").exists(), "{args:?} wrote files");
    }
}

fn decode_png(bytes: &[u8]) -> (u32, Vec<u8>, usize) {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().expect("PNG header");
    let mut data = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut data).expect("PNG data");
    data.truncate(info.buffer_size());
    (info.width, data, info.color_type.samples())
}

#[test]
fn the_contest_points_pixel_has_its_answers_colour_on_the_colour_bar() {
    let dir = tempfile::tempdir().unwrap();
    let doc = json_of(&dragon(
        dir.path(),
        &[
            "map",
            "--x",
            "turn.radius_m=3.5:5.5:0.5",
            "--y",
            "dragon.width_m=0.25:0.35:0.05",
            "--z",
            "turn.length_m",
            "--json",
        ],
    ));
    let contest = doc["points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["x"] == 4.5 && p["y"] == 0.3)
        .expect("the contest point is on the grid");
    let value = contest["value"].as_f64().unwrap();
    let figure = &doc["figure"];
    let scale = figure["png_scale"].as_f64().unwrap();
    let panel = |name: &str| {
        let p = figure["panels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["name"] == name)
            .unwrap_or_else(|| panic!("panel {name}"))
            .clone();
        move |x: f64, y: f64| {
            let f = |k: usize, v: f64| {
                (p["origin"][k].as_f64().unwrap() + p["scale"][k].as_f64().unwrap() * v) * scale
            };
            (f(0, x).round() as usize, f(1, y).round() as usize)
        }
    };
    let png = std::fs::read(dir.path().join("results/map.png")).unwrap();
    let (width, data, channels) = decode_png(&png);
    let rgb = |(x, y): (usize, usize)| {
        let i = (y * width as usize + x) * channels;
        [data[i], data[i + 1], data[i + 2]]
    };
    let at_contest = rgb(panel("map")(4.5, 0.3));
    let on_bar = rgb(panel("colour bar")(0.5, value));
    let close = |a: [u8; 3], b: [u8; 3]| (0..3).all(|k| a[k].abs_diff(b[k]) <= 6);
    assert!(
        close(at_contest, on_bar),
        "contest pixel {at_contest:?}, colour bar at {value} m: {on_bar:?}"
    );
    // And the check can fail: the far end of the scale is another colour.
    let lowest = doc["points"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|p| p["value"].as_f64())
        .fold(f64::INFINITY, f64::min);
    assert!(!close(at_contest, rgb(panel("colour bar")(0.5, lowest))));
}

#[test]
fn ctrl_c_keeps_the_finished_points_and_resume_completes_the_map() {
    let dir = tempfile::tempdir().unwrap();
    let axes = [
        "map",
        "--x",
        "turn.ratio=1:3:0.125",
        "--z",
        "turn.shortest_radius_m",
    ];
    let child = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .current_dir(dir.path())
        .args(axes)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    let csv = dir.path().join("results/map.csv");
    if out.status.success() {
        // The map finished before the signal: nothing to resume, but a whole map.
        assert_eq!(sorted_lines(&csv).len(), 17 + 1);
        return;
    }
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("interrupted") && err.contains("--resume"),
        "{err}"
    );
    let kept = sorted_lines(&csv).len() - 1;
    assert!(kept < 17, "{kept} points kept");
    let doc = json_of(&dragon(
        dir.path(),
        &[&axes[..], &["--resume", "results/map.csv", "--json"]].concat(),
    ));
    assert_eq!(doc["resumed"], kept);
    assert_eq!(doc["points"].as_array().unwrap().len(), 17);
}

#[test]
fn parts_of_another_configuration_are_refused_by_merge_and_resume() {
    let dir = tempfile::tempdir().unwrap();
    let axes = ["map", "--x", "turn.ratio=1:2:0.5", "--z", "turn.length_m"];
    let run = |extra: &[&str]| dragon(dir.path(), &[&axes[..], extra].concat());
    assert!(run(&["--shard", "1/2", "--out", "a"]).status.success());
    assert!(
        run(&["--shard", "2/2", "--width", "0.31", "--out", "b"])
            .status
            .success()
    );
    let side: Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("b/map-2-of-2.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(side["configuration"]["dragon"]["width_m"], 0.31);
    assert_eq!(side["shard"], serde_json::json!([2, 2]));
    let out = dragon(
        dir.path(),
        &[
            "map",
            "--merge",
            "a/map-1-of-2.csv",
            "b/map-2-of-2.csv",
            "--out",
            "m",
        ],
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("another configuration (first difference: dragon.width_m)")
            && err.lines().count() == 1,
        "{err}"
    );
    assert!(!dir.path().join("m").exists());
    let out = run(&["--resume", "b/map-2-of-2.csv", "--out", "r"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--resume: b/map-2-of-2.csv was computed with another configuration"),
        "{err}"
    );
}

#[test]
fn numbers_in_map_csv_are_written_short_whatever_their_size() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let args = [
        "map",
        "--x",
        "turn.radius_m=4:4.5:0.5",
        "--z",
        "turn.length_m",
        "--out",
        "part",
    ];
    let out = dragon(d, &args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(d.join("part/map.csv")).unwrap();
    let edited: String = csv
        .lines()
        .map(|l| match l.strip_prefix("4,") {
            Some(rest) => format!("4,1e308,{}\n", rest.split_once(',').unwrap().1),
            None => format!("{l}\n"),
        })
        .collect();
    assert_ne!(edited, csv);
    std::fs::write(d.join("part/map.csv"), edited).unwrap();
    let out = dragon(d, &["map", "--merge", "part/map.csv", "--out", "joined"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let joined = std::fs::read_to_string(d.join("joined/map.csv")).unwrap();
    assert!(joined.contains("\n4,1e308,ok,"), "{joined}");
    let longest = joined.split([',', '\n']).map(str::len).max().unwrap();
    assert!(longest <= 24, "a field of {longest} characters: {joined}");
}

#[test]
fn a_long_map_says_how_long_it_will_take_before_it_starts() {
    use std::io::{BufRead, BufReader};
    let dir = tempfile::tempdir().unwrap();
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_dragon"))
        .current_dir(dir.path())
        .args([
            "map",
            "--x",
            "dragon.benches=2:10000:1",
            "--z",
            "collide.time_s",
        ])
        .args(["--out", "res"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stderr.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    let _ = child.kill();
    let _ = child.wait();
    assert!(
        first.starts_with("dragon map: 9999 points, about ") && first.contains(" h on "),
        "{first}"
    );
    assert!(first.contains("--point-timeout"), "{first}");
}
