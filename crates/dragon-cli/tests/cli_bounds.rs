//! Every input bounded: each case below once hung, ate memory, crashed, wrote a file on bad
//! input, printed NaN or named the wrong key. Each run has a time limit, so a hang fails the
//! test instead of stalling the suite.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Run `dragon` in `dir` with a time limit; (exit code, stdout, stderr).
fn run_limited(dir: &Path, args: &[&str], limit: Duration) -> (Option<i32>, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .current_dir(dir)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("dragon runs");
    let start = Instant::now();
    loop {
        if let Some(_status) = child.try_wait().unwrap() {
            let out = child.wait_with_output().unwrap();
            return (
                out.status.code(),
                String::from_utf8_lossy(&out.stdout).into_owned(),
                String::from_utf8_lossy(&out.stderr).into_owned(),
            );
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("dragon {args:?} ran past {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The run is refused: exit 2, one line on stderr naming `key`, and nothing in `res/`.
fn refused(args: &[&str], key: &str) {
    let dir = tempfile::tempdir().unwrap();
    let mut all = args.to_vec();
    all.extend(["--out", "res"]);
    let (code, _, err) = run_limited(dir.path(), &all, Duration::from_secs(20));
    assert_eq!(code, Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(key), "{args:?} should name {key}: {err}");
    assert!(err.len() < 300, "{args:?}: message too long: {err}");
    assert!(!dir.path().join("res").exists(), "{args:?} wrote files");
}

#[test]
fn a_device_as_configuration_is_refused_not_read_forever() {
    refused(&["coil", "--config", "/dev/zero"], "/dev/zero");
    refused(&["coil", "--config", "/dev/urandom"], "/dev/urandom");
}

#[test]
fn huge_dragons_are_refused_before_any_work() {
    refused(&["coil", "--benches", "100000"], "dragon.benches");
    refused(&["collide", "--benches", "100000"], "dragon.benches");
}

#[test]
fn a_huge_turnaround_radius_is_refused() {
    refused(&["turn", "--radius", "1e6"], "turn.radius_m");
    refused(&["max-speed", "--radius", "1e6"], "turn.radius_m");
}

#[test]
fn trace_steps_are_checked_before_anything_is_written() {
    refused(
        &["collide", "--trace", "t.csv", "--trace-step", "1e-9"],
        "--trace-step",
    );
    refused(
        &["collide", "--trace", "t.csv", "--trace-step", "0"],
        "--trace-step",
    );
    refused(
        &["collide", "--trace", "t.csv", "--trace-step", "nan"],
        "--trace-step",
    );
}

#[test]
fn tables_beyond_excel_are_refused_before_computing() {
    refused(&["coil", "--step", "0.01"], "coil.step_s");
    refused(
        &["turn", "--from=-1e5", "--to", "1e5", "--step", "0.5"],
        "turn.step_s",
    );
}

#[test]
fn scans_and_animations_that_would_take_hours_are_refused() {
    refused(&["min-pitch", "--scan", "0.3:0.6:1e-7"], "--scan");
    refused(
        &["animate", "--from", "0", "--to", "1e5", "--speedup", "1"],
        "animate.speedup",
    );
}

#[test]
fn absurd_values_are_refused_not_computed_into_nan() {
    refused(&["coil", "--pitch", "1e300"], "coil.pitch_m");
    refused(&["turn", "--head-speed", "1e300"], "turn.head_speed_m_s");
    refused(&["turn", "--ratio", "1e300"], "turn.ratio");
    refused(&["collide", "--head-speed", "1e-9"], "coil.head_speed_m_s");
    refused(&["collide", "--head-speed", "1e9"], "coil.head_speed_m_s");
}

#[test]
fn messages_name_the_right_key_and_stay_short() {
    let dir = tempfile::tempdir().unwrap();
    for (body, key) in [
        ("[animate]\nfps = 1e-310\n", "animate.fps"),
        ("[dragon]\nhead_length_m = 1e300\n", "dragon.head_length_m"),
        ("[coil]\npitch_m = \"0.55\"\n", "coil.pitch_m"),
        ("[[coil]]\npitch_m = 0.5\n", "coil"),
    ] {
        let path = dir.path().join("c.toml");
        std::fs::write(&path, body).unwrap();
        refused(&["animate", "--config", path.to_str().unwrap()], key);
    }
    refused(&["turn", "--radius", "1e300"], "turn.radius_m");
}

#[test]
fn an_output_path_that_is_a_file_is_named() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("afile"), b"x").unwrap();
    let (code, _, err) = run_limited(
        dir.path(),
        &["coil", "--out", "afile"],
        Duration::from_secs(20),
    );
    assert_eq!(code, Some(2));
    assert!(err.contains("--out: afile is a file"), "{err}");
}

#[test]
fn a_full_device_is_a_clean_failure_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .current_dir(dir.path())
        .args(["coil", "--json", "--out", "res"])
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("standard output"));
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .current_dir(dir.path())
        .args(["coil", "--pitch", "-1"])
        .stderr(full)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "no panic when stderr is full");
}

#[test]
fn no_subcommand_is_a_short_usage_line() {
    let dir = tempfile::tempdir().unwrap();
    let (code, _, err) = run_limited(dir.path(), &[], Duration::from_secs(10));
    assert_eq!(code, Some(2));
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("coil") && err.contains("perform"), "{err}");
}

#[test]
fn leftovers_of_a_killed_run_are_cleaned_by_the_next() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("res")).unwrap();
    let stale = dir.path().join("res/.result1.xlsx.4294967.tmp");
    std::fs::write(&stale, b"half a workbook").unwrap();
    let (code, _, err) = run_limited(
        dir.path(),
        &["coil", "--out", "res"],
        Duration::from_secs(30),
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(!stale.exists());
    assert!(dir.path().join("res/result1.xlsx").exists());
}

#[test]
fn solve_with_a_dragon_that_never_touches_itself_reports_the_question_without_an_answer() {
    let dir = tempfile::tempdir().unwrap();
    let (code, out, err) = run_limited(
        dir.path(),
        &["solve", "--benches", "2", "--out", "res"],
        Duration::from_secs(120),
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("no answer"), "{out}");
    assert!(!err.contains("min_pitch.from_m"), "{err}");
    assert!(dir.path().join("res/summary.md").exists());
    // The figures of the answers it has are still drawn; the pitch scan is not.
    assert!(dir.path().join("res/figures/q4-turn.png").exists(), "{err}");
    assert!(
        dir.path().join("res/figures/q5-ratio.png").exists(),
        "{err}"
    );
    assert!(!dir.path().join("res/figures/q3-pitch-scan.png").exists());
    assert!(err.contains("not drawn: q3-pitch-scan"), "{err}");
}

#[test]
fn plot_leaves_out_only_the_figures_whose_question_has_no_answer() {
    // At a 0.3 m pitch the dragon's benches already touch at the start and the head reaches
    // the centre before 300 s: no coil or contact figures, but the turn and the pitch scan
    // (which do not depend on that pitch) are still drawn.
    let dir = tempfile::tempdir().unwrap();
    let (code, _, err) = run_limited(
        dir.path(),
        &["plot", "--pitch", "0.3", "--out", "res"],
        Duration::from_secs(120),
    );
    assert_eq!(code, Some(0), "{err}");
    for missing in ["q1-formation", "q1-speed", "q2-contact"] {
        assert!(err.contains(&format!("not drawn: {missing}")), "{err}");
        assert!(
            !dir.path()
                .join(format!("res/figures/{missing}.png"))
                .exists()
        );
    }
    for drawn in ["q3-pitch-scan", "q4-turn", "q4-speed", "q5-ratio"] {
        assert!(
            dir.path().join(format!("res/figures/{drawn}.png")).exists(),
            "{err}"
        );
    }
}

#[test]
fn min_pitch_for_other_circles_widths_and_short_dragons_returns_with_its_evidence() {
    // Each once looped forever in the walk for the smallest separation: the first two on a
    // pair standing near its best at the very end of the way in, the short dragon on a pair
    // rejoining the walk where its skip ended.
    let dir = tempfile::tempdir().unwrap();
    for case in [
        &["--radius", "4", "--width", "0.35"][..],
        &["--radius", "3.5", "--width", "0.3"][..],
        &["--benches", "20"][..],
    ] {
        let mut args = vec!["min-pitch", "--json"];
        args.extend(case);
        let (code, out, err) = run_limited(dir.path(), &args, Duration::from_secs(60));
        assert_eq!(code, Some(0), "{case:?}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON document");
        let num = |key: &str| v[key].as_f64().unwrap_or_else(|| panic!("{case:?}: {key}"));
        let (lo_m, hi_m) = (v["bracket_m"][0].as_f64(), v["bracket_m"][1].as_f64());
        let pitch_m = num("pitch_m");
        assert!(
            lo_m < Some(pitch_m) && Some(pitch_m) <= hi_m,
            "{case:?}: {pitch_m} outside the bracket"
        );
        assert!(num("separation_m") >= 0.0, "{case:?}: {out}");
        assert!(num("worst_overlap_m") <= 1e-9, "{case:?}: {out}");
        assert!(num("overlap_below_m") > 0.0, "{case:?}: {out}");
    }
}

/// A route file in `dir` with these segments (TOML `[[route.segment]]` bodies) and route
/// keys; its path.
fn route_file(dir: &Path, route_keys: &str, segments: &[&str]) -> String {
    let mut text = format!("[route]\n{route_keys}\n");
    for s in segments {
        text.push_str(&format!("[[route.segment]]\n{s}\n"));
    }
    static COUNT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = COUNT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path = dir.join(format!("route-{n}.toml"));
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

const LINE_10: &str = "kind = \"line\"\nlength_m = 10.0";

#[test]
fn an_arc_far_smaller_than_a_bench_is_a_route_the_chain_cannot_follow() {
    let dir = tempfile::tempdir().unwrap();
    let tiny = "kind = \"arc\"\nradius_m = 1e-12\nangle_deg = 180.0";
    let route = route_file(dir.path(), "", &[LINE_10, tiny, LINE_10]);
    for cmd in ["perform", "floor-plan", "max-speed", "tempo", "animate"] {
        refused(&[cmd, "--route", &route], "route.segment[2].radius_m");
    }
}

#[test]
fn routes_too_long_to_analyse_are_refused_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let cases: Vec<(String, &str)> = vec![
        (
            route_file(d, "", &["kind = \"line\"\nlength_m = 1e6"]),
            "route.segment[1].length_m",
        ),
        (
            route_file(d, "", &["kind = \"line\"\nlength_m = 1e12"]),
            "route.segment[1].length_m",
        ),
        (
            route_file(
                d,
                "",
                &[LINE_10, "kind = \"arc\"\nradius_m = 1e6\nangle_deg = 90.0"],
            ),
            "route.segment[2].radius_m",
        ),
        (
            route_file(
                d,
                "",
                &["kind = \"spiral_in\"\npitch_m = 1.7\nfrom_r_m = 1e6\nto_r_m = 4.5"],
            ),
            "route.segment[1].from_r_m",
        ),
        (
            route_file(
                d,
                "",
                &[
                    "kind = \"spiral_in\"\npitch_m = 1.7\nfrom_r_m = 17.0\nto_r_m = 4.5",
                    "kind = \"s_turn\"",
                    "kind = \"spiral_out\"\nto_r_m = 1e6",
                ],
            ),
            "route.segment[3].to_r_m",
        ),
        (
            route_file(d, "to_s = 1e5", &[LINE_10, LINE_10, LINE_10]),
            "route.to_s",
        ),
        (
            route_file(d, "from_s = -1e308", &[LINE_10, LINE_10, LINE_10, LINE_10]),
            "route.from_s",
        ),
        (
            route_file(d, "head_speed_m_s = 1e-300", &[LINE_10]),
            "route.head_speed_m_s",
        ),
        (
            route_file(
                d,
                "",
                &["kind = \"arc\"\nradius_m = 5.0\nangle_deg = 10.0"; 1001],
            ),
            "route.segment",
        ),
    ];
    for (route, key) in &cases {
        refused(&["perform", "--route", route], key);
    }
    let (route, key) = &cases[0];
    refused(&["max-speed", "--route", route], key);
    refused(&["floor-plan", "--route", route], key);
}

#[test]
fn route_values_beyond_the_documented_limits_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let spiral = "kind = \"spiral_in\"\npitch_m = 1.7\nfrom_r_m = 17.0\nto_r_m = 4.5";
    for ratio in ["1e-9", "1e6"] {
        let route = route_file(
            d,
            "",
            &[spiral, &format!("kind = \"s_turn\"\nratio = {ratio}")],
        );
        refused(&["perform", "--route", &route], "route.segment[2].ratio");
    }
    let far = format!("{spiral}\ncentre = [1e300, -1e300]");
    refused(
        &["perform", "--route", &route_file(d, "", &[&far])],
        "route.segment[1].centre",
    );
    let three = format!("{spiral}\ncentre = [1, 2, 3]");
    refused(
        &["perform", "--route", &route_file(d, "", &[&three, LINE_10])],
        "route.segment[1].centre",
    );
    refused(
        &[
            "perform",
            "--route",
            &route_file(d, "start = [1e15, 1e15]", &[LINE_10, LINE_10]),
        ],
        "route.start",
    );
    refused(
        &[
            "perform",
            "--route",
            &route_file(d, "head_speed_m_s = 1e-308", &[LINE_10, LINE_10, LINE_10]),
        ],
        "route.head_speed_m_s",
    );
}

#[test]
fn solvers_estimate_their_work_and_refuse_what_would_take_hours() {
    refused(&["perform", "--benches", "10000"], "dragon.benches");
    refused(&["min-pitch", "--benches", "10000"], "dragon.benches");
    refused(&["min-pitch", "--scan", "0.44:1000:0.01"], "--scan");
    refused(&["collide", "--start-turn", "1000"], "coil.start_turn");
    refused(
        &["turn", "--shortest", "--benches", "10000"],
        "dragon.benches",
    );
    // A turn far smaller than a bench: once answered 503 by the explorer after 60 s.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.toml");
    std::fs::write(
        &path,
        "[turn]
pitch_m = 0.01
radius_m = 0.01
ratio = 0.001
from_s = 0.0
to_s = 0.0
",
    )
    .unwrap();
    refused(
        &["turn", "--config", path.to_str().unwrap()],
        "turn.radius_m",
    );
}

#[test]
fn a_huge_table_is_refused_by_the_memory_it_needs() {
    refused(
        &["coil", "--benches", "10000", "--step", "0.46"],
        "coil.step_s",
    );
}

#[test]
fn floor_plan_clearances_beyond_a_stadium_are_refused() {
    for c in ["1e6", "1e9", "1e20"] {
        refused(&["floor-plan", "--clearance-m", c], "--clearance-m");
    }
}

#[test]
fn map_flags_out_of_range_are_refused_not_a_panic() {
    refused(
        &[
            "map",
            "--x",
            "turn.radius_m=4:4.5:0.5",
            "--z",
            "turn.length_m",
            "--point-timeout",
            "1e300",
        ],
        "--point-timeout",
    );
}

#[test]
fn a_map_of_a_hundred_thousand_points_draws_a_figure_of_bounded_size() {
    // 90,000 of these dragons are refused (too many benches); each refusal was once a hatched
    // cell of its own, and the figure ran out of memory.
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "map",
        "--x",
        "dragon.benches=2:100000:1",
        "--z",
        "turn.length_m",
        "--out",
        "res",
    ];
    let (code, _, err) = run_limited(dir.path(), &args, Duration::from_secs(240));
    assert_eq!(code, Some(0), "{err}");
    for figure in ["map.svg", "map.png"] {
        let bytes = std::fs::metadata(dir.path().join("res").join(figure))
            .unwrap_or_else(|e| panic!("{figure}: {e}"))
            .len();
        assert!(bytes < 4 << 20, "{figure} is {bytes} bytes");
    }
}

#[test]
fn long_work_in_a_log_says_how_far_it_is_and_promises_no_time_left() {
    // A log hears from a run every 10 s; here every 10 ms, so that a run of a fifth of a
    // second (these two, in the test build) shows it.
    let dir = tempfile::tempdir().unwrap();
    let route = concat!(env!("CARGO_MANIFEST_DIR"), "/../../routes/parade.toml");
    for args in [
        &["perform", "--route", route, "--out", "res"][..],
        &["min-pitch", "--out", "res"][..],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_dragon"))
            .current_dir(dir.path())
            .args(args)
            .env("DRAGON_PROGRESS_EVERY_S", "0.01")
            .stderr(Stdio::piped())
            .stdout(Stdio::null())
            .output()
            .unwrap();
        assert!(out.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        let name = args[0];
        assert!(
            err.lines()
                .any(|l| l.starts_with(&format!("dragon: {name}: ")) && l.ends_with("s so far")),
            "{args:?}: {err}"
        );
        assert!(!err.contains("left"), "{args:?}: {err}");
    }
}

#[test]
fn map_files_are_read_with_a_size_cap_and_finite_values_only() {
    refused(&["map", "--merge", "/dev/zero"], "/dev/zero");
    refused(
        &[
            "map",
            "--x",
            "turn.radius_m=4:4.5:0.5",
            "--z",
            "turn.length_m",
            "--resume",
            "/dev/zero",
        ],
        "/dev/zero",
    );
    // A map's own file, one value edited to NaN.
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "map",
        "--x",
        "turn.radius_m=4:4.5:0.5",
        "--z",
        "turn.length_m",
        "--out",
        "res",
    ];
    let (code, _, err) = run_limited(dir.path(), &args, Duration::from_secs(60));
    assert_eq!(code, Some(0), "{err}");
    let csv = dir.path().join("res/map.csv");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let row = lines
        .iter()
        .position(|l| l.ends_with(",ok,"))
        .expect("an ok row");
    let mut fields: Vec<String> = lines[row].split(',').map(str::to_string).collect();
    fields[1] = "NaN".into();
    lines[row] = fields.join(",");
    std::fs::write(&csv, lines.join("\n") + "\n").unwrap();
    let csv = csv.to_str().unwrap().to_string();
    for extra in [
        vec!["--merge", csv.as_str()],
        vec![
            "--x",
            "turn.radius_m=4:4.5:0.5",
            "--z",
            "turn.length_m",
            "--resume",
            csv.as_str(),
        ],
    ] {
        let mut all = vec!["map"];
        all.extend(extra);
        all.extend(["--out", "again"]);
        let (code, _, err) = run_limited(dir.path(), &all, Duration::from_secs(60));
        assert_eq!(code, Some(2), "{all:?}: {err}");
        assert!(err.contains("not a finite number"), "{err}");
    }
}

#[test]
fn output_files_must_be_regular_files_or_new() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("adir")).unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink("/dev/null", dir.path().join("alink")).unwrap();
    let adir = dir.path().join("adir");
    let alink = dir.path().join("alink");
    for target in [
        "/dev/full",
        "/dev/null",
        adir.to_str().unwrap(),
        alink.to_str().unwrap(),
    ] {
        refused(&["collide", "--trace", target], "--trace");
        refused(&["max-speed", "--profile", target], "--profile");
    }
    assert!(
        std::fs::symlink_metadata(dir.path().join("alink"))
            .unwrap()
            .file_type()
            .is_symlink()
    );
}

#[test]
fn help_on_a_full_device_is_a_failure() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .arg("--help")
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("standard output"));
}

#[test]
fn configuration_types_are_named_in_toml_words() {
    let dir = tempfile::tempdir().unwrap();
    for (body, key, word, not) in [
        (
            "[coil]\npitch_m = 1979-05-27\n",
            "coil.pitch_m",
            "date-time",
            "map",
        ),
        (
            "[[dragon]]\nbenches = 3\n",
            "dragon",
            "array of tables",
            "i64",
        ),
        ("coil = []\n", "coil", "an array", "sequence"),
    ] {
        let path = dir.path().join("c.toml");
        std::fs::write(&path, body).unwrap();
        let (code, _, err) = run_limited(
            dir.path(),
            &["coil", "--config", path.to_str().unwrap()],
            Duration::from_secs(20),
        );
        assert_eq!(code, Some(2), "{body}: {err}");
        assert!(err.contains(key) && err.contains(word), "{body}: {err}");
        assert!(!err.contains(not), "{body}: {err}");
    }
}

#[test]
fn animation_frames_too_small_to_draw_name_their_key() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.toml");
    std::fs::write(&path, "[animate]\nwidth_px = 100\n").unwrap();
    refused(
        &["animate", "--config", path.to_str().unwrap()],
        "animate.width_px",
    );
}

#[test]
fn numbers_in_messages_stay_readable() {
    let dir = tempfile::tempdir().unwrap();
    let route = route_file(
        dir.path(),
        "",
        &["kind = \"line\"\nlength_m = 1e300", LINE_10],
    );
    let (code, _, err) = run_limited(
        dir.path(),
        &["perform", "--route", &route],
        Duration::from_secs(20),
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("1e300"), "{err}");
    let digits = err
        .split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0);
    assert!(digits <= 17, "{err}");
}

/// Every file under `dir`, recursively.
fn files_under(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut found = Vec::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                found.extend(files_under(&p));
            } else {
                found.push(p);
            }
        }
    }
    found
}

#[test]
fn an_interrupted_solve_leaves_no_temporary_and_no_partial_set_of_results() {
    let dir = tempfile::tempdir().unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .current_dir(dir.path())
        .args(["solve", "--out", "res"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until the run has finished a file of its own, then stop it as a service manager
    // would.
    let start = Instant::now();
    while files_under(&dir.path().join("res")).is_empty() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "solve ended before a file"
        );
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "no file written"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    let status = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    let left = files_under(&dir.path().join("res"));
    assert!(left.is_empty(), "left behind: {left:?}");
}
