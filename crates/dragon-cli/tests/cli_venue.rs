//! `[venue]` as a user meets it: `perform`, `floor-plan` and `tempo` carry the same `venue`
//! document, a dragon that leaves the hall is warned of (on stderr and on the floor-plan
//! sheet), `start_at`/`end_at = "on-route"` keep it inside, the sheet draws the walls, the
//! door, each obstacle and the least gap, and each bad venue exits 2 with one line naming its
//! key and writes nothing.

mod common;

use std::path::Path;

use common::dragon;

const HALL: &str = include_str!("../../../routes/hall.toml");

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

fn json(dir: &Path, args: &[&str]) -> (serde_json::Value, String) {
    let out = dragon(dir, args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
    (serde_json::from_slice(&out.stdout).unwrap(), err)
}

#[test]
fn the_hall_fits_on_route_and_perform_and_floor_plan_agree() {
    let dir = tempfile::tempdir().unwrap();
    let hall = write(dir.path(), "hall.toml", HALL);
    let (perform, err) = json(dir.path(), &["perform", "--json", "--config", &hall]);
    let venue = &perform["venue"];
    assert_eq!(venue["fits"], true, "{venue}");
    assert!(!err.contains("does not fit"), "{err}");
    let margin = venue["margin_m"].as_f64().unwrap();
    assert!(margin > 0.0, "{venue}");
    assert_eq!(perform["contacts"], serde_json::json!([]));
    let (plan, _) = json(
        dir.path(),
        &["floor-plan", "--json", "--config", &hall, "--out", "plan"],
    );
    assert_eq!(plan["venue"], *venue);
}

#[test]
fn lined_up_behind_the_start_the_dragon_leaves_the_hall_and_is_warned_of() {
    let dir = tempfile::tempdir().unwrap();
    let lined_up = HALL
        .replace("start_at = \"on-route\"", "")
        .replace("end_at = \"on-route\"", "");
    let hall = write(dir.path(), "hall.toml", &lined_up);
    let (doc, err) = json(dir.path(), &["perform", "--json", "--config", &hall]);
    let venue = &doc["venue"];
    assert_eq!(venue["fits"], false, "{venue}");
    assert_eq!(venue["worst"]["against"], "wall:west", "{venue}");
    // The lined-up dragon reaches some 60 m past the west wall.
    assert!(venue["margin_m"].as_f64().unwrap() < -50.0, "{venue}");
    assert!(
        err.contains("dragon: warning: the dragon does not fit the 24 m × 18 m hall"),
        "{err}"
    );
    let touches = venue["touches"].as_array().unwrap();
    assert!(
        touches.iter().any(|t| t["against"] == "wall:west"),
        "{venue}"
    );
}

#[test]
fn each_bad_venue_exits_2_naming_its_key_and_writes_nothing() {
    let cases = [
        (
            "width_m = 24.0",
            "width_m = 3.0",
            "venue.width_m: the hall is smaller than a bench",
        ),
        (
            "{ x_m = 12.0, y_m = 4.5, radius_m = 0.3 }",
            "{ x_m = 30.0, y_m = 4.5, radius_m = 0.3 }",
            "venue.obstacles[1]: lies outside the 24 m × 18 m hall",
        ),
        (
            "entrance = { x_m = 12.0, y_m = 0.0, width_m = 3.0 }",
            "entrance = { x_m = 12.0, y_m = 5.0, width_m = 3.0 }",
            "venue.entrance: must lie on a wall",
        ),
        (
            "depth_m = 18.0",
            "depth_m = nan",
            "venue.depth_m: must be a positive length",
        ),
        (
            "radius_m = 0.3",
            "radius_m = inf",
            "venue.obstacles[1].radius_m: must be a positive length",
        ),
        (
            "clearance_m = 1.0",
            "clearance_m = -1.0",
            "venue.clearance_m: must be a finite length",
        ),
    ];
    for (from, to, message) in cases {
        let dir = tempfile::tempdir().unwrap();
        assert!(HALL.contains(from), "{from}");
        let hall = write(dir.path(), "hall.toml", &HALL.replacen(from, to, 1));
        for cmd in ["perform", "floor-plan", "tempo"] {
            let out = dragon(dir.path(), &[cmd, "--config", &hall, "--out", "out"]);
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{cmd} {to}: {err}");
            assert_eq!(err.lines().count(), 1, "{cmd} {to}: {err}");
            assert!(
                err.starts_with(&format!("dragon: {message}")),
                "{cmd} {to}: {err}"
            );
            assert!(!dir.path().join("out").exists(), "{cmd} {to}: wrote out/");
        }
    }
}

fn lined_up() -> String {
    HALL.replace("start_at = \"on-route\"", "")
        .replace("end_at = \"on-route\"", "")
}

#[test]
fn tempo_carries_the_same_venue_as_perform_and_warns_when_it_does_not_fit() {
    let dir = tempfile::tempdir().unwrap();
    let hall = write(dir.path(), "hall.toml", HALL);
    let (perform, _) = json(dir.path(), &["perform", "--json", "--config", &hall]);
    let (tempo, err) = json(
        dir.path(),
        &[
            "tempo",
            "--json",
            "--no-table",
            "--config",
            &hall,
            "--out",
            "t",
        ],
    );
    assert_eq!(tempo["venue"], perform["venue"], "{}", tempo["venue"]);
    assert_eq!(tempo["venue"]["fits"], true);
    assert!(!err.contains("does not fit"), "{err}");
    let outside = write(dir.path(), "lined-up.toml", &lined_up());
    let (tempo, err) = json(
        dir.path(),
        &[
            "tempo",
            "--json",
            "--no-table",
            "--config",
            &outside,
            "--out",
            "u",
        ],
    );
    assert_eq!(tempo["venue"]["fits"], false, "{}", tempo["venue"]);
    assert!(
        err.contains("dragon: warning: the dragon does not fit the 24 m × 18 m hall"),
        "{err}"
    );
    // Without a [venue] the document has no `venue`.
    let (before, rest) = HALL.split_once("[venue]").unwrap();
    let (_, after) = rest.split_once("[route]").unwrap();
    let bare = write(dir.path(), "bare.toml", &format!("{before}[route]{after}"));
    let (tempo, _) = json(
        dir.path(),
        &[
            "tempo",
            "--json",
            "--no-table",
            "--config",
            &bare,
            "--out",
            "v",
        ],
    );
    assert!(tempo.get("venue").is_none(), "{}", tempo["venue"]);
}

/// The floor plan's sheet of `config`, written to `out/`.
fn sheet(dir: &Path, config: &str, out: &str) -> (serde_json::Value, String) {
    let (doc, _) = json(
        dir,
        &["floor-plan", "--json", "--config", config, "--out", out],
    );
    let svg = std::fs::read_to_string(dir.join(out).join("floor-plan.svg")).unwrap();
    (doc, svg)
}

#[test]
fn the_sheet_draws_the_walls_the_door_each_obstacle_and_the_least_gap() {
    let dir = tempfile::tempdir().unwrap();
    let hall = write(dir.path(), "hall.toml", HALL);
    let (doc, svg) = sheet(dir.path(), &hall, "plan");
    for wall in ["west", "east", "south", "north"] {
        assert!(
            svg.contains(&format!(r#"<g id="wall-{wall}" class="venue-wall">"#)),
            "no wall-{wall}"
        );
    }
    assert!(svg.contains(r#"id="entrance" class="venue-entrance""#));
    // The pillar is a circle, the stage a rectangle.
    assert!(svg.contains(r#"<circle id="obstacle-1" class="venue-obstacle""#));
    assert!(svg.contains(r#"<rect "#) && svg.contains(r#"id="obstacle-2" class="venue-obstacle""#));
    assert!(!svg.contains(r#"id="obstacle-3""#));
    assert!(svg.contains(r#"id="venue-margin""#));
    assert!(
        svg.contains("margin 0.242 m, bench 4 against obstacle[2]"),
        "the least gap's label is not on the sheet"
    );
    assert!(
        !svg.contains("venue-warning"),
        "a hall that fits is warned of"
    );
    assert!(!svg.contains("DOES NOT FIT THE HALL"));
    // The grid holds the whole hall: from the origin to (24, 18).
    assert_eq!(doc["venue"]["fits"], true);
    assert!(svg.contains(">24</text>") && svg.contains(">18</text>"));
    assert!(dir.path().join("plan/floor-plan.pdf").exists());
}

#[test]
fn a_dragon_that_does_not_fit_is_warned_of_on_the_sheet() {
    let dir = tempfile::tempdir().unwrap();
    let outside = write(dir.path(), "lined-up.toml", &lined_up());
    let (doc, svg) = sheet(dir.path(), &outside, "plan");
    assert_eq!(doc["venue"]["fits"], false);
    assert!(svg.contains(r#"id="venue-warning""#), "no venue warning");
    assert!(svg.contains("DOES NOT FIT THE HALL (24.00 m × 18.00 m, 1.00 m clearance)"));
    let margin = doc["venue"]["margin_m"].as_f64().unwrap();
    let line = format!("margin {:.3} m, bench 1 against wall:west", margin).replace('-', "−");
    assert!(svg.contains(&line), "{line} is not on the sheet");
    // The corner that leaves the hall is on the run-out, past the plan's grid.
    assert!(svg.contains(&format!("{line} (beyond the plan)")));
    // The banner is the contacts' red banner.
    assert!(svg.contains(r##"fill="#d00000""##));
}

/// A 12-bench dragon that comes in through the south door of a 24 m × 18 m hall.
const DOOR: &str = r#"[dragon]
benches = 12

[venue]
width_m = 24.0
depth_m = 18.0
clearance_m = 1.0
entrance = { x_m = 12.0, y_m = 0.0, width_m = 3.0 }

[route]
start = [12.0, 0.0]
heading_deg = 90.0
start_at = "entrance"
end_at = "on-route"

[[route.segment]]
kind = "line"
length_m = 8.0

[[route.segment]]
kind = "arc"
radius_m = 4.0
angle_deg = 270.0
turn = "left"

[[route.segment]]
kind = "line"
length_m = 6.0
"#;

#[test]
fn through_the_door_the_line_up_outside_is_not_held_to_the_door_s_wall() {
    let dir = tempfile::tempdir().unwrap();
    let door = write(dir.path(), "door.toml", DOOR);
    let (doc, err) = json(dir.path(), &["perform", "--json", "--config", &door]);
    let venue = &doc["venue"];
    assert_eq!(venue["fits"], true, "{venue} {err}");
    // The closest is a bench in the doorway, 1.5 − 0.15 m from either jamb.
    assert_eq!(venue["worst"]["against"], "wall:south", "{venue}");
    let least = venue["worst"]["distance_m"].as_f64().unwrap();
    assert!((least - 1.35).abs() < 1e-6, "{venue}");
    // The span is the line-up's: the head starts in the door, the tail outside.
    assert!(
        doc["footprint"]["min_y_m"].as_f64().unwrap() < -15.0,
        "{doc}"
    );
    // Lined up without the door, the same dragon stands through the south wall.
    let walled = write(
        dir.path(),
        "walled.toml",
        &DOOR.replace("start_at = \"entrance\"", "start_at = \"line-up\""),
    );
    let (doc, _) = json(dir.path(), &["perform", "--json", "--config", &walled]);
    assert_eq!(doc["venue"]["fits"], false);
    assert!(doc["venue"]["margin_m"].as_f64().unwrap() < -15.0);
}

#[test]
fn an_entrance_the_route_does_not_pass_through_exits_2_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    for (text, key, why) in [
        (
            DOOR.replace("entrance = { x_m = 12.0, y_m = 0.0, width_m = 3.0 }\n", ""),
            "route.start_at",
            "venue.entrance",
        ),
        (
            DOOR.replace("start = [12.0, 0.0]", "start = [10.0, 0.0]"),
            "route.start_at",
            "in the doorway",
        ),
        (
            DOOR.replace("heading_deg = 90.0", "heading_deg = 0.0"),
            "route.start_at",
            "cross the door's wall into the hall",
        ),
        (
            DOOR.replace("end_at = \"on-route\"", "end_at = \"entrance\""),
            "route.end_at",
            "in the doorway",
        ),
        (
            DOOR[DOOR.find("[route]").unwrap()..].to_string(),
            "route.start_at",
            "[venue]",
        ),
    ] {
        let path = write(dir.path(), "bad.toml", &text);
        let out = dragon(dir.path(), &["perform", "--config", &path]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{key} {why}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(key) && err.contains(why), "{key} {why}: {err}");
    }
}
