//! The real `dragon` binary in a temporary directory: question 1 output, JSON on stdout,
//! and bad input refused with exit code 2, one line naming the key, and no file left behind.

mod common;
use common::dragon;

use std::path::Path;

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = walk(dir)
        .into_iter()
        .map(|p| p.strip_prefix(dir).unwrap().display().to_string())
        .collect();
    v.sort();
    v
}

fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(walk(&path));
        } else {
            out.push(path);
        }
    }
    out
}

#[test]
fn coil_writes_result1_and_prints_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["coil", "--csv"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    // The published head position at 60 s and tail rear at 300 s appear in the table.
    assert!(
        stdout.contains("5.799209") && stdout.contains("-5.771092"),
        "{stdout}"
    );
    assert!(stdout.contains("9.301164"), "{stdout}");
    assert_eq!(
        files_in(dir.path()),
        [
            "results/result1.xlsx",
            "results/result1_positions.csv",
            "results/result1_speeds.csv"
        ]
    );
    let csv = std::fs::read_to_string(dir.path().join("results/result1_speeds.csv")).unwrap();
    assert!(
        csv.lines()
            .nth(2)
            .unwrap()
            .starts_with("第1节龙身  (m/s),0.999971")
    );
}

#[test]
fn coil_json_is_one_document() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["coil", "--json", "--out", "o"]);
    assert!(out.status.success());
    let v: serde_json::Value =
        serde_json::from_slice(&out.stdout).expect("stdout is exactly one JSON document");
    assert_eq!(v["handles"], 224);
    assert_eq!(
        v["summary"][0]["states"][1]["x_m"]
            .as_f64()
            .map(|x| (x * 1e6).round() / 1e6),
        Some(5.799209)
    );
    assert!(dir.path().join("o/result1.xlsx").exists());
}

#[test]
fn flags_and_config_select_another_dragon() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("small.toml"),
        "[dragon]\nbenches = 10\n[coil]\nduration_s = 20\nstep_s = 0.5\n",
    )
    .unwrap();
    let out = dragon(
        dir.path(),
        &["coil", "--config", "small.toml", "--pitch", "0.7", "--json"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["handles"], 11);
    assert_eq!(v["times"], 41);
}

#[test]
fn bad_input_exits_2_with_one_line_and_no_file() {
    let cases: &[(&str, &[&str], &str)] = &[
        (
            "[coil]\npitch = 0.5\n",
            &[],
            "coil.pitch: unknown key of [coil]; did you mean `pitch_m`?",
        ),
        ("[coil]\npitch_m = -0.5\n", &[], "coil.pitch_m"),
        ("[coil]\npitch_m = nan\n", &[], "coil.pitch_m"),
        ("[coil]\nhead_speed_m_s = inf\n", &[], "coil.head_speed_m_s"),
        ("[dragon]\nbenches = 1\n", &[], "dragon.benches"),
        (
            "[dragon]\nhole_offset_m = 1.5\n",
            &[],
            "dragon.hole_offset_m",
        ),
        ("[dragon]\nwidth_m = 0\n", &[], "dragon.width_m"),
        ("[coil]\nstart_turn = 1\n", &[], "coil.duration_s"),
        ("[coil]\nstep_s = 0\n", &[], "coil.step_s"),
        ("[coil\n", &[], "line 1"),
        ("", &["--pitch", "NaN"], "coil.pitch_m"),
        ("", &["--benches", "0"], "dragon.benches"),
    ];
    for (toml, extra, needle) in cases {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("c.toml"), toml).unwrap();
        let mut args = vec!["coil", "--config", "c.toml"];
        args.extend_from_slice(extra);
        let out = dragon(dir.path(), &args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{toml:?} {extra:?}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "one line: {stderr}");
        assert!(
            stderr.starts_with("dragon: ") && stderr.contains(needle),
            "{toml:?}: {stderr}"
        );
        assert!(!stderr.contains("panicked"));
        assert_eq!(
            files_in(dir.path()),
            ["c.toml"],
            "{toml:?} left files behind"
        );
    }
}

#[test]
fn missing_config_file_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["coil", "--config", "nope.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("nope.toml"));
    assert!(files_in(dir.path()).is_empty());
}

#[test]
fn solve_writes_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["solve"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let md = std::fs::read_to_string(dir.path().join("results/summary.md")).unwrap();
    assert!(md.contains("Question 1") && md.contains("5.799209"));
}

#[test]
fn an_unknown_flag_gets_a_suggestion_on_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["coil", "--pich", "0.5"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("'--pitch'"), "{err}");
}

#[test]
fn completions_without_a_shell_name_the_argument_and_its_values() {
    let dir = tempfile::tempdir().unwrap();
    let out = dragon(dir.path(), &["completions"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("<SHELL>"), "{err}");
    assert!(err.contains("bash") && err.contains("zsh"), "{err}");
}

#[test]
fn every_manual_page_that_dragon_1_names_exists() {
    let dir = tempfile::tempdir().unwrap();
    let pages = dir.path().join("man1");
    let out = dragon(dir.path(), &["man", "--dir", pages.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let top = std::fs::read_to_string(pages.join("dragon.1")).unwrap();
    // dragon(1) lists its subcommands as "dragon-coil(1)" and so on.
    let named: Vec<&str> = top
        .split("dragon\\-")
        .skip(1)
        .filter_map(|rest| rest.split_once("(1)").map(|(name, _)| name))
        .filter(|name| {
            name.chars()
                .all(|c| c.is_ascii_lowercase() || c == '\\' || c == '-')
        })
        .collect();
    assert!(named.len() >= 10, "{named:?}");
    for name in named {
        let name = name.replace("\\-", "-");
        let page = pages.join(format!("dragon-{name}.1"));
        let text = std::fs::read_to_string(&page)
            .unwrap_or_else(|_| panic!("dragon(1) names dragon-{name}(1), which is not written"));
        assert!(
            text.starts_with(".ie") || text.contains(".TH"),
            "{}",
            page.display()
        );
    }
    let listed = String::from_utf8_lossy(&out.stdout);
    assert!(
        listed.lines().any(|l| l.ends_with("dragon-coil.1")),
        "{listed}"
    );
    // One page on stdout.
    let coil = dragon(dir.path(), &["man", "coil"]);
    assert!(coil.status.success());
    assert!(String::from_utf8_lossy(&coil.stdout).contains(".TH dragon-coil 1"));
    let bad = dragon(dir.path(), &["man", "coils"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn completions_and_the_manual_page_are_generated() {
    let dir = tempfile::tempdir().unwrap();
    for (args, needle) in [
        (&["completions", "bash"][..], "perform"),
        (&["completions", "zsh"][..], "min-pitch"),
        (&["man"][..], ".TH"),
    ] {
        let out = dragon(dir.path(), args);
        assert!(out.status.success(), "{args:?}");
        assert!(
            String::from_utf8_lossy(&out.stdout).contains(needle),
            "{args:?}"
        );
    }
}
