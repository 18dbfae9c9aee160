//! `dragon fit` as a team leader meets it: a figure sized to the hall, with fit.toml that
//! `perform` performs inside the hall, fit.csv listing every trial and a figure; an honest
//! answer when nothing fits; and each bad input exits 2 naming its key.

mod common;

use std::path::Path;

use common::dragon;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

fn hall(benches: usize, width_m: f64, depth_m: f64) -> String {
    format!(
        "[dragon]\nbenches = {benches}\n\n[venue]\nwidth_m = {width_m}\ndepth_m = {depth_m}\nclearance_m = 1.0\n"
    )
}

fn json(dir: &Path, args: &[&str]) -> serde_json::Value {
    let out = dragon(dir, args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn a_fitted_serpentine_is_performed_inside_the_hall_from_fit_toml() {
    let dir = tempfile::tempdir().unwrap();
    let config = write(dir.path(), "hall.toml", &hall(12, 20.0, 14.0));
    let doc = json(
        dir.path(),
        &[
            "fit",
            "--figure",
            "serpentine",
            "--config",
            &config,
            "--json",
        ],
    );
    assert_eq!(doc["fits"], true, "{doc}");
    assert_eq!(doc["benches"], 12);
    assert_eq!(doc["sized_by"], "lane length");
    let margin = doc["margin_m"].as_f64().unwrap();
    assert!(margin >= 0.0, "{doc}");
    for key in ["scale", "rotation_deg", "length_m", "head_speed_limit_m_s"] {
        assert!(doc[key].is_number(), "{key}: {doc}");
    }
    assert_eq!(doc["offset"].as_array().unwrap().len(), 2);
    let files: Vec<&str> = doc["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    for name in ["fit.toml", "fit.csv", "fit.svg", "fit.png"] {
        assert!(files.iter().any(|f| f.ends_with(name)), "{name}: {files:?}");
    }
    // fit.toml performs as fitted: inside the hall, no contact, the same margin.
    let perform = json(
        dir.path(),
        &["perform", "--config", "results/fit.toml", "--json"],
    );
    assert_eq!(perform["contacts"], serde_json::json!([]), "{perform}");
    assert_eq!(perform["venue"]["fits"], true);
    assert_eq!(perform["venue"]["margin_m"], doc["margin_m"]);
    // fit.csv: a header and one row per trial, every row with the header's fields.
    let csv = std::fs::read_to_string(dir.path().join("results/fit.csv")).unwrap();
    let mut rows = csv.lines();
    let fields = rows.next().unwrap().split(',').count();
    let mut n = 0;
    for row in rows {
        // No free-text field of a fitting figure's trials holds a quote or a comma here
        // except the quoted `cannot` reasons.
        if !row.contains('"') {
            assert_eq!(row.split(',').count(), fields, "{row}");
        }
        n += 1;
    }
    assert_eq!(n, doc["trials"].as_u64().unwrap() as usize);
    assert!(csv.contains("\nfinal,12,"), "{csv}");
}

#[test]
fn when_nothing_fits_the_answer_says_what_does() {
    let dir = tempfile::tempdir().unwrap();
    let config = write(dir.path(), "hall.toml", &hall(12, 16.0, 12.0));
    let out = dragon(
        dir.path(),
        &["fit", "--figure", "eight", "--config", &config],
    );
    let err = String::from_utf8_lossy(&out.stderr);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(
        text.contains("no figure-eight of 12 benches fits 16 × 12 m with 1 m clearance; the most that fits is "),
        "{text}"
    );
    assert!(
        err.contains("dragon: no figure-eight of 12 benches fits"),
        "{err}"
    );
    assert!(!dir.path().join("results/fit.toml").exists());
    // The count it names fits.
    let most: usize = text
        .split("the most that fits is ")
        .nth(1)
        .and_then(|t| t.split(' ').next())
        .and_then(|n| n.parse().ok())
        .expect("a count");
    let doc = json(
        dir.path(),
        &[
            "fit",
            "--figure",
            "eight",
            "--config",
            &config,
            "--benches",
            &most.to_string(),
            "--json",
            "--out",
            "fewer",
        ],
    );
    assert_eq!(doc["fits"], true, "{doc}");
}

#[test]
fn each_bad_input_exits_2_naming_its_key() {
    let dir = tempfile::tempdir().unwrap();
    let config = write(dir.path(), "hall.toml", &hall(12, 20.0, 14.0));
    let nan = write(
        dir.path(),
        "nan.toml",
        &hall(12, 20.0, 14.0).replace("width_m = 20", "width_m = nan"),
    );
    let none = write(dir.path(), "none.toml", "[dragon]\nbenches = 12\n");
    let door = write(
        dir.path(),
        "door.toml",
        &format!(
            "{}entrance = {{ x_m = 2.0, y_m = 0.0, width_m = 2.5 }}\n\
             [route]\n[[route.segment]]\nkind = \"line\"\nlength_m = 40.0\n",
            hall(12, 20.0, 14.0)
        ),
    );
    for (args, key) in [
        (vec!["fit", "--figure", "eight", "--config", &none], "venue"),
        (
            vec!["fit", "--figure", "square", "--config", &config],
            "--figure",
        ),
        (
            vec![
                "fit",
                "--figure",
                "serpentine",
                "--lanes",
                "0",
                "--config",
                &config,
            ],
            "--lanes",
        ),
        (
            vec![
                "fit",
                "--figure",
                "eight",
                "--benches",
                "-3",
                "--config",
                &config,
            ],
            "dragon.benches",
        ),
        (
            vec!["fit", "--figure", "eight", "--config", &nan],
            "venue.width_m",
        ),
        (vec!["fit", "--config", &config], "--figure"),
        (
            vec!["fit", "--figure", "eight", "--benches", "many"],
            "--benches",
        ),
        (
            vec![
                "fit",
                "--figure",
                "eight",
                "--entrance",
                "--config",
                &config,
            ],
            "venue.entrance",
        ),
        (
            vec![
                "fit",
                "--figure",
                "eight",
                "--entrance",
                "--rotate",
                "--config",
                &door,
            ],
            "--rotate",
        ),
        (
            vec!["fit", "--entrance", "--route", &door, "--config", &door],
            "--entrance",
        ),
    ] {
        let out = dragon(dir.path(), &args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(key), "{args:?}: {err}");
        assert!(!dir.path().join("results/fit.csv").exists(), "{args:?}");
    }
}
