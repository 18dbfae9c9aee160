//! `--route FILE` runs the dragon its file describes: every table of FILE is laid over the
//! configuration (`[route]` replaces, the others merge key by key), stderr names what it gave,
//! a flag still wins over both, and the explorer starts from the same tables. Checked on
//! every example in `routes/` and on every `--help` example that names one.

mod common;
mod serve_support;

use std::path::{Path, PathBuf};

use common::dragon;
use serde_json::json;
use serve_support::Served;
use serve_support::client::Client;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The example route files, by name.
fn route_files() -> Vec<PathBuf> {
    let mut found: Vec<PathBuf> = std::fs::read_dir(repo().join("routes"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    found.sort();
    assert!(found.len() >= 4, "{found:?}");
    found
}

/// The benches the file describes: its `dragon.benches`, else the contest's 223.
fn benches_of(path: &Path) -> i64 {
    dragon_io::Config::load(path).unwrap().dragon.benches
}

/// The JSON document of a successful run, and its stderr.
fn run_json(dir: &Path, args: &[&str]) -> (serde_json::Value, String) {
    let out = dragon(dir, args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
    (serde_json::from_slice(&out.stdout).unwrap(), err)
}

#[test]
fn each_example_route_runs_the_dragon_its_file_describes() {
    for path in route_files() {
        let dir = tempfile::tempdir().unwrap();
        let file = path.to_str().unwrap();
        let (doc, err) = run_json(dir.path(), &["perform", "--json", "--route", file]);
        assert_eq!(doc["benches"], json!(benches_of(&path)), "{file}");
        let line = err
            .lines()
            .find(|l| l.starts_with(&format!("dragon: from {file}: ")))
            .unwrap_or_else(|| panic!("{file}: no line naming what it gave: {err}"));
        let text = std::fs::read_to_string(&path).unwrap();
        if text.contains("[dragon]") {
            assert!(
                line.contains(&format!("dragon.benches = {}", benches_of(&path))),
                "{line}"
            );
        }
        assert!(line.contains("[route] ("), "{line}");
    }
}

#[test]
fn every_help_example_that_names_a_route_file_runs_that_files_dragon() {
    let dir = tempfile::tempdir().unwrap();
    let help = String::from_utf8(dragon(dir.path(), &["--help"]).stdout).unwrap();
    let subcommands: Vec<String> = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next().map(str::to_owned))
        .filter(|s| s != "help")
        .collect();
    assert!(subcommands.len() > 10, "{subcommands:?}");
    let mut checked = 0;
    for sub in &subcommands {
        let help = String::from_utf8(dragon(dir.path(), &[sub, "--help"]).stdout).unwrap();
        let Some(example) = help
            .lines()
            .skip_while(|l| l.trim() != "Example:")
            .nth(1)
            .map(str::trim)
        else {
            continue;
        };
        let args: Vec<&str> = example.split_whitespace().skip(1).collect();
        let Some(file) = args.iter().find(|a| a.starts_with("routes/")) else {
            continue;
        };
        let run = tempfile::tempdir().unwrap();
        std::fs::create_dir(run.path().join("routes")).unwrap();
        for path in route_files() {
            std::fs::copy(
                &path,
                run.path().join("routes").join(path.file_name().unwrap()),
            )
            .unwrap();
        }
        let mut all = args.clone();
        all.extend(["--json", "--out", "res"]);
        let (doc, err) = run_json(run.path(), &all);
        let expected = benches_of(&repo().join(file));
        assert_eq!(doc["benches"], json!(expected), "`{example}`: {err}");
        checked += 1;
    }
    assert!(
        checked >= 2,
        "only {checked} --help examples name a route file"
    );
}

#[test]
fn a_flag_wins_over_the_route_file_and_the_file_over_the_configuration() {
    let dir = tempfile::tempdir().unwrap();
    let route = repo().join("routes/figure-eight.toml");
    let file = route.to_str().unwrap();
    let (doc, err) = run_json(
        dir.path(),
        &["perform", "--json", "--route", file, "--benches", "40"],
    );
    assert_eq!(doc["benches"], 40);
    assert!(
        err.contains("dragon.benches = 50 (overridden by --benches)"),
        "{err}"
    );
    // The configuration's other keys stay, its [route] is replaced, its benches give way.
    let config = dir.path().join("team.toml");
    std::fs::write(
        &config,
        "[dragon]\nbenches = 120\nwidth_m = 0.25\n[route]\nhead_speed_m_s = 3.0\n\
         [[route.segment]]\nkind = \"line\"\nlength_m = 5.0\n",
    )
    .unwrap();
    let (doc, _) = run_json(
        dir.path(),
        &[
            "perform",
            "--json",
            "--config",
            "team.toml",
            "--route",
            file,
        ],
    );
    assert_eq!(doc["benches"], 50);
    assert_eq!(doc["head_speed_m_s"], 1.0, "the file's route, whole");
    assert_eq!(doc["segments"].as_array().unwrap().len(), 4);
    // Without --route nothing is named.
    let (_, err) = run_json(dir.path(), &["perform", "--json", "--config", file]);
    assert!(!err.contains("dragon: from"), "{err}");
}

#[test]
fn the_explorer_starts_from_every_table_of_its_route_file() {
    let route = repo().join("routes/parade.toml");
    let served = Served::start(&["--route", route.to_str().unwrap()]);
    let mut api = Client::new(served.address);
    let r = api.post_json("/api/initial-config", &json!({})).unwrap();
    assert_eq!(r.status, 200);
    let config = &r.json()["config"];
    assert_eq!(config["dragon"]["benches"], 50, "{config}");
    assert_eq!(config["route"]["segment"].as_array().unwrap().len(), 5);
}

/// A route file `name` in `dir` with these `[[route.segment]]` bodies; its path.
fn route_with(dir: &Path, name: &str, segments: &[&str]) -> String {
    let mut text = String::from("[route]\n");
    for s in segments {
        text.push_str(&format!("[[route.segment]]\n{s}\n"));
    }
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

const LINE: &str = "kind = \"line\"\nlength_m = 10.0";

#[test]
fn input_refused_after_the_route_file_was_read_is_one_line_without_the_note() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let tight = route_with(
        d,
        "tight.toml",
        &[
            LINE,
            "kind = \"arc\"\nradius_m = 0.5\nangle_deg = 180.0",
            LINE,
        ],
    );
    // A table of 79,832 columns, past what a sheet holds.
    std::fs::write(
        d.join("table.toml"),
        "[route]\nstep_s = 0.005\n[[route.segment]]\nkind = \"line\"\nlength_m = 30.0\n",
    )
    .unwrap();
    for args in [
        vec!["max-speed", "--route", &tight],
        vec!["perform", "--route", "table.toml", "--table"],
    ] {
        let mut all = args.clone();
        all.extend(["--out", "res"]);
        let out = dragon(d, &all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(!err.contains("dragon: from "), "{args:?}: {err}");
    }
    // Accepted input still hears what the file gave, once.
    let one = route_with(d, "one.toml", &["kind = \"line\"\nlength_m = 30.0"]);
    let out = dragon(d, &["perform", "--route", &one, "--out", "res"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let notes = err
        .lines()
        .filter(|l| l.starts_with("dragon: from "))
        .count();
    assert_eq!(notes, 1, "{err}");
}

#[test]
fn a_typo_in_a_route_or_a_configuration_names_file_line_and_the_key_meant() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let route = route_with(
        d,
        "typo.toml",
        &[LINE, "kind = \"arc\"\nradius = 5.0\nangle_deg = 90.0"],
    );
    let out = dragon(d, &["perform", "--route", &route, "--out", "res"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(
        err.trim_end(),
        format!(
            "dragon: route.segment[2].radius: unknown key of an arc segment; did you mean `radius_m`? ({route} line 7)"
        )
    );
    std::fs::write(d.join("c.toml"), "[coil]\npitch = 0.5\n").unwrap();
    let out = dragon(d, &["coil", "--config", "c.toml", "--out", "res"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(
        err.trim_end(),
        "dragon: coil.pitch: unknown key of [coil]; did you mean `pitch_m`? (c.toml line 2)"
    );
    assert!(!d.join("res").exists());
}
