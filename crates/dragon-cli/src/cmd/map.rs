//! `dragon map`: one answer of the solvers over a grid of one or two configuration keys, in
//! parallel, into `map.csv` (with its `map.json` sidecar), `map.svg` and `map.png`.
//!
//! The grid, the keys and the answers live in `dragon_answers::sweep`, the two files in
//! `dragon_answers::map_file`, the figure in `dragon_plot::figures::map`. This module runs the
//! points with rayon behind a progress bar, stops cleanly on Ctrl-C or SIGTERM (the finished
//! points are written, `--resume` continues), splits a map into interleaved shards
//! (`--shard K/N`) and joins them again (`--merge`).

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use clap::Args;
use dragon_answers::map_file::{self, MapFile, MapRun, first_difference, sidecar_path};
use dragon_answers::sweep::{Answer, Axis, MapRow, MapSpec, PointOutcome, Status, get_key};
use dragon_io::Config;
use dragon_io::limits::{POINT_TIMEOUT_RANGE_S, short};
use dragon_plot::{DEFAULT_PNG_SCALE, Lang, MapData, MapFigure, Theme, write_figure};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use serde_json::{Value, json};

use crate::cmd::plot::plot_problem;
use crate::common::{Context, FlagContext as _, Problem, emit, print_json};
use crate::flags::{EverySet, MotionKeys};

/// Flags of `dragon map`.
#[derive(Args, Clone, Debug, Default)]
pub struct MapArgs {
    /// First axis: any numeric configuration key and its values, e.g. turn.ratio=1:3:0.25.
    #[arg(long, value_name = "KEY=FROM:TO:STEP", allow_hyphen_values = true)]
    pub x: Option<String>,
    /// Second axis, for a heatmap.
    #[arg(long, value_name = "KEY=FROM:TO:STEP", allow_hyphen_values = true)]
    pub y: Option<String>,
    /// The answer: collide.time_s, min-pitch.pitch_m, turn.length_m, turn.shortest_radius_m,
    /// max-speed.head_speed_m_s, perform.head_speed_limit_m_s or perform.first_contact_s.
    #[arg(long, value_name = "ANSWER")]
    pub z: Option<String>,
    /// Compute only the K-th of N interleaved parts into `<out>/map-K-of-N.csv`.
    #[arg(
        long,
        value_name = "K/N",
        help = "Compute only the K-th of N interleaved parts (1 ≤ K ≤ N) into <out>/map-K-of-N.csv"
    )]
    pub shard: Option<String>,
    /// Join the CSVs of shards (or of any parts of one map) into map.csv and its figures.
    #[arg(long, value_name = "FILE", num_args = 1.., conflicts_with_all = ["x", "y", "z", "shard", "resume"])]
    pub merge: Vec<PathBuf>,
    /// Keep the points already in this map CSV (written by an earlier, perhaps interrupted,
    /// run of the same map) and compute only the others.
    #[arg(long, value_name = "FILE")]
    pub resume: Option<PathBuf>,
    /// Give up on a point after this many seconds and record it as failed. The solvers cannot
    /// be interrupted, so the abandoned point keeps a core busy until the map ends.
    #[arg(long, value_name = "S")]
    pub point_timeout: Option<f64>,
}

/// Parse `K/N`.
fn parse_shard(text: &str) -> Result<(usize, usize), Problem> {
    let bad = || {
        Problem::bad_input(
            "--shard",
            format!("expected K/N with 1 ≤ K ≤ N, got {text:?}"),
        )
    };
    let (k, n) = text.split_once('/').ok_or_else(bad)?;
    let (k, n): (usize, usize) = (
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if k == 0 || k > n {
        return Err(bad());
    }
    Ok((k, n))
}

/// Read a map file given by `flag` (`--merge`, `--resume`).
fn read_map(flag: &str, path: &std::path::Path) -> Result<MapFile, Problem> {
    crate::common::check_input_file(flag, path)?;
    Ok(map_file::read_map(path)?)
}

/// CPU time of this process so far (every thread, user and system), seconds; 0 where the
/// system cannot say.
fn cpu_time_s() -> f64 {
    use nix::sys::resource::{UsageWho, getrusage};
    getrusage(UsageWho::RUSAGE_SELF).map_or(0.0, |u| {
        let s = |t: nix::sys::time::TimeVal| t.tv_sec() as f64 + t.tv_usec() as f64 * 1e-6;
        s(u.user_time()) + s(u.system_time())
    })
}

/// The configuration as the sidecar records it.
fn configuration_json(config: &Config) -> Value {
    serde_json::to_value(config).unwrap_or(Value::Null)
}

/// Refuse a part whose sidecar records another configuration than `want`.
fn same_configuration(
    flag: &str,
    file: &MapFile,
    path: &std::path::Path,
    want: &Value,
) -> Result<(), Problem> {
    let Some(side) = &file.sidecar else {
        return Ok(());
    };
    match first_difference(&side.configuration, want) {
        None => Ok(()),
        Some(key) => Err(Problem::bad_input_unkeyed(format!(
            "{flag}: {} was computed with another configuration (first difference: {key})",
            path.display()
        ))),
    }
}

/// CPU time recorded for the rows of a file read back.
fn recorded_cpu_s(file: &MapFile) -> f64 {
    file.sidecar
        .as_ref()
        .map_or(0.0, |s| s.run.total_cpu_time_s)
}

fn progress(len: usize) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(len as u64), ProgressDrawTarget::stderr());
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} points, {elapsed} elapsed, ETA {eta}")
    {
        bar.set_style(style);
    }
    bar
}

/// Before a map that will take more than a few seconds starts, say on stderr about how long,
/// from the solvers' work estimates on the threads there are, each point at most its
/// `--point-timeout`.
fn say_how_long(spec: &MapSpec, base: &Config, todo: &[usize], budget: Option<Duration>) {
    let cap_s = budget.map(|b| b.as_secs_f64());
    let threads = rayon::current_num_threads().max(1);
    let wall_s = spec.cpu_estimate_s(base, todo, cap_s) / threads as f64;
    if wall_s < 5.0 {
        return;
    }
    let took = match wall_s {
        s if s < 90.0 => format!("{s:.0} s"),
        s if s < 5400.0 => format!("{:.0} min", s / 60.0),
        s => format!("{:.1} h", s / 3600.0),
    };
    let hint = match cap_s {
        Some(s) => format!("each point given up on after {} s", short(s)),
        None => "--point-timeout S gives up on a point after S seconds".to_string(),
    };
    crate::common::emit_err(&format!(
        "dragon map: {} points, about {took} on {threads} thread{} by the solvers' work estimates (a guide to within a few times); {hint}",
        todo.len(),
        if threads == 1 { "" } else { "s" }
    ));
}

/// Evaluate one point; a panic in a solver is a failed point, not a crash.
fn evaluate(spec: &MapSpec, base: &Config, index: usize) -> MapRow {
    let run = std::panic::AssertUnwindSafe(|| spec.evaluate(base, index));
    std::panic::catch_unwind(run).unwrap_or_else(|_| {
        let (x, y) = spec.point(index);
        MapRow {
            index,
            x,
            y,
            outcome: PointOutcome::none(Status::Failed, "the solver panicked"),
        }
    })
}

/// Evaluate one point on a thread of its own, waiting at most `budget`.
fn evaluate_within(spec: &MapSpec, base: &Config, index: usize, budget: Duration) -> MapRow {
    let (tx, rx) = std::sync::mpsc::channel();
    let (spec_owned, base_owned) = (spec.clone(), base.clone());
    // The same budget stops the solver's searches, so a point given up on does not go on
    // computing on its thread.
    let cancel = dragon_core::Cancel::after(budget);
    let spawned = std::thread::Builder::new().spawn(move || {
        let _ = tx.send(cancel.run(|| evaluate(&spec_owned, &base_owned, index)));
    });
    let (x, y) = spec.point(index);
    let failed = |reason: String| MapRow {
        index,
        x,
        y,
        outcome: PointOutcome::none(Status::Failed, reason),
    };
    match spawned {
        Ok(_) => rx.recv_timeout(budget).unwrap_or_else(|_| {
            failed(format!(
                "no answer within --point-timeout {} s",
                budget.as_secs_f64()
            ))
        }),
        Err(e) => failed(format!("cannot start a thread: {e}")),
    }
}

/// The figure's data from a complete set of rows.
fn figure_data(spec: &MapSpec, rows: &[MapRow]) -> MapData {
    let mut values = vec![None; spec.len()];
    for r in rows {
        values[r.index] = r.outcome.value;
    }
    let contest_of = |axis: &Axis| get_key(&Config::default(), &axis.key).ok().flatten();
    let contest = match (&spec.y, contest_of(&spec.x)) {
        (None, Some(x)) => Some(dragon_core::DVec2::new(x, 0.0)),
        (Some(ya), Some(x)) => contest_of(ya).map(|y| dragon_core::DVec2::new(x, y)),
        _ => None,
    };
    let title = match &spec.y {
        Some(y) => format!("{} over {} × {}", spec.answer.name(), spec.x.key, y.key),
        None => format!("{} over {}", spec.answer.name(), spec.x.key),
    };
    MapData {
        title,
        x_label: dragon_io::keys::axis_label(&spec.x.key),
        y_label: spec.y.as_ref().map(|y| dragon_io::keys::axis_label(&y.key)),
        z_label: spec.answer.label().to_string(),
        xs: spec.x.values.clone(),
        ys: spec.y.as_ref().map_or_else(Vec::new, |y| y.values.clone()),
        values,
        contest,
    }
}

/// What a run produced, for the summary and the JSON.
struct Report {
    spec: MapSpec,
    rows: Vec<MapRow>,
    computed: usize,
    resumed: usize,
    elapsed_s: f64,
    /// The configuration the points start from.
    configuration: Value,
    /// CPU time recorded by the files whose rows this run took over.
    prior_cpu_s: f64,
    shard: Option<(usize, usize)>,
    files: Vec<PathBuf>,
    figure: Option<Value>,
}

fn report_json(r: &Report) -> Value {
    let report = map_file::MapReport {
        spec: &r.spec,
        rows: &r.rows,
        computed: r.computed,
        resumed: r.resumed,
        elapsed_s: r.elapsed_s,
        threads: rayon::current_num_threads(),
        shard: r.shard,
        files: &r.files,
        figure: r.figure.as_ref(),
    };
    // Numbers, strings and lists: the document always has a JSON form.
    serde_json::to_value(report).unwrap_or(Value::Null)
}

fn report_text(r: &Report) -> String {
    let s = &r.spec;
    let mut out = match &s.y {
        Some(y) => format!(
            "Map of {} over {} ({} values) × {} ({} values)",
            s.answer.name(),
            s.x.key,
            s.nx(),
            y.key,
            s.ny()
        ),
        None => format!(
            "Map of {} over {} ({} values)",
            s.answer.name(),
            s.x.key,
            s.nx()
        ),
    };
    if let Some((k, n)) = r.shard {
        out.push_str(&format!(", shard {k} of {n}"));
    }
    out.push_str(&format!(": {} points\n", r.rows.len()));
    let c = map_file::counts(&r.rows);
    let parts: Vec<String> = c
        .iter()
        .filter(|(_, n)| **n > 0)
        .map(|(s, n)| format!("{s} {n}"))
        .collect();
    out.push_str(&format!("  {}\n", parts.join(", ")));
    let values: Vec<f64> = r.rows.iter().filter_map(|p| p.outcome.value).collect();
    if let (Some(lo), Some(hi)) = (
        values.iter().copied().reduce(f64::min),
        values.iter().copied().reduce(f64::max),
    ) {
        out.push_str(&format!("  {} from {lo:.6} to {hi:.6}\n", s.answer.label()));
    }
    if let Some(p) = r.rows.iter().find(|p| p.outcome.status != Status::Ok) {
        let at = match p.y {
            Some(y) => format!(
                "{} = {}, {} = {y}",
                s.x.key,
                p.x,
                s.y.as_ref().map_or("", |a| &a.key)
            ),
            None => format!("{} = {}", s.x.key, p.x),
        };
        out.push_str(&format!(
            "  first without an answer, {at}: {}\n",
            p.outcome.reason
        ));
    }
    out.push_str(&format!(
        "Computed {} points in {:.2} s ({:.2} points/s on {} threads), {} kept from --resume\n",
        r.computed,
        r.elapsed_s,
        r.computed as f64 / r.elapsed_s.max(1e-9),
        rayon::current_num_threads(),
        r.resumed
    ));
    for f in &r.files {
        out.push_str(&format!("wrote {}\n", f.display()));
    }
    out
}

/// Write map.csv and its map.json and, for a whole map, map.svg and map.png.
fn write_outputs(ctx: &Context, r: &mut Report) -> Result<(), Problem> {
    let name = match r.shard {
        Some((k, n)) => format!("map-{k}-of-{n}.csv"),
        None => "map.csv".into(),
    };
    let path = ctx.out_path(&name);
    let cpu_s = cpu_time_s();
    let run = MapRun {
        command: std::env::args().collect(),
        version: env!("CARGO_PKG_VERSION").to_string(),
        computed: r.computed,
        resumed: r.resumed,
        elapsed_s: r.elapsed_s,
        cpu_time_s: cpu_s,
        total_cpu_time_s: cpu_s + r.prior_cpu_s,
    };
    let sidecar = r
        .spec
        .sidecar(&name, &r.rows, r.shard, r.configuration.clone(), run);
    let sidecar_json = serde_json::to_string_pretty(&sidecar)
        .map_err(|e| Problem::failure(format!("cannot write the map's sidecar: {e}")))?;
    ctx.write(&path, r.spec.csv(&r.rows).as_bytes())?;
    let json_path = sidecar_path(&path);
    ctx.write(
        &json_path,
        format!(
            "{sidecar_json}
"
        )
        .as_bytes(),
    )?;
    r.files.push(path);
    r.files.push(json_path);
    if r.shard.is_none() && r.rows.len() == r.spec.len() {
        let data = figure_data(&r.spec, &r.rows);
        let theme = Theme::new(Lang::En).map_err(plot_problem)?;
        let figure = MapFigure {
            stem: "map".into(),
            map: &data,
        };
        let w =
            write_figure(&figure, &theme, &ctx.out_dir, DEFAULT_PNG_SCALE).map_err(plot_problem)?;
        let panels: Vec<Value> = w
            .layout
            .panels
            .iter()
            .map(|p| {
                json!({ "name": p.name, "origin": [p.origin.x, p.origin.y],
                        "scale": [p.scale.x, p.scale.y] })
            })
            .collect();
        r.figure = Some(json!({ "png_scale": w.png_scale, "panels": panels }));
        r.files.push(w.svg);
        r.files.push(w.png);
    }
    Ok(())
}

fn finish(ctx: &Context, mut r: Report) -> Result<(), Problem> {
    write_outputs(ctx, &mut r)?;
    if ctx.json {
        print_json(&report_json(&r))
    } else {
        emit(&report_text(&r));
        Ok(())
    }
}

fn merge(files: &[PathBuf], ctx: &Context) -> Result<(), Problem> {
    let start = Instant::now();
    let mut spec: Option<MapSpec> = None;
    let mut configuration: Option<Value> = None;
    let mut prior_cpu_s = 0.0;
    let mut by_index: BTreeMap<usize, MapRow> = BTreeMap::new();
    for f in files {
        let file = read_map("--merge", f)?;
        if let Some(first) = spec.as_ref().filter(|first| **first != file.spec) {
            return Err(Problem::bad_input(
                "--merge",
                format!(
                    "{} is another map ({}), not {}",
                    f.display(),
                    file.spec.description(),
                    first.description()
                ),
            ));
        }
        match &configuration {
            Some(want) => same_configuration("--merge", &file, f, want)?,
            None => configuration = file.sidecar.as_ref().map(|s| s.configuration.clone()),
        }
        prior_cpu_s += recorded_cpu_s(&file);
        spec = Some(file.spec);
        for r in file.rows {
            by_index.entry(r.index).or_insert(r);
        }
    }
    let spec = spec.ok_or_else(|| Problem::bad_input("--merge", "no files"))?;
    if by_index.len() < spec.len() {
        let first = (0..spec.len())
            .find(|i| !by_index.contains_key(i))
            .unwrap_or(0);
        let (x, y) = spec.point(first);
        let at = match y {
            Some(y) => format!(
                "{} = {x}, {} = {y}",
                spec.x.key,
                spec.y.as_ref().map_or("", |a| &a.key)
            ),
            None => format!("{} = {x}", spec.x.key),
        };
        return Err(Problem::bad_input(
            "--merge",
            format!(
                "{} of {} points are missing (the first at {at}); is a shard left out?",
                spec.len() - by_index.len(),
                spec.len()
            ),
        ));
    }
    let rows: Vec<MapRow> = by_index.into_values().collect();
    let resumed = rows.len();
    finish(
        ctx,
        Report {
            spec,
            rows,
            computed: 0,
            resumed,
            elapsed_s: start.elapsed().as_secs_f64(),
            // Parts of the earlier layout carry no configuration: the merge's own stands in.
            configuration: configuration.unwrap_or_else(|| configuration_json(&ctx.config)),
            prior_cpu_s,
            shard: None,
            files: Vec::new(),
            figure: None,
        },
    )
}

/// Run `dragon map`.
pub fn run(args: &MapArgs, flags: &EverySet) -> Result<(), Problem> {
    if !args.merge.is_empty() {
        return merge(&args.merge, &flags.context(&())?);
    }
    let x = args.x.as_deref().ok_or_else(|| {
        Problem::bad_input("--x", "required (KEY=FROM:TO:STEP), or --merge FILE...")
    })?;
    let z = args
        .z
        .as_deref()
        .ok_or_else(|| Problem::bad_input("--z", "required, the answer to map"))?;
    let answer = Answer::parse(z)?;
    let x = Axis::parse("--x", x)?;
    let y = args
        .y
        .as_deref()
        .map(|y| Axis::parse("--y", y))
        .transpose()?;
    let spec = MapSpec::new(x, y, answer)?;
    let shard = args.shard.as_deref().map(parse_shard).transpose()?;
    let budget = match args.point_timeout {
        Some(s) if (POINT_TIMEOUT_RANGE_S.0..=POINT_TIMEOUT_RANGE_S.1).contains(&s) => {
            Some(Duration::from_secs_f64(s))
        }
        Some(s) => {
            let (lo, hi) = POINT_TIMEOUT_RANGE_S;
            return Err(Problem::bad_input(
                "--point-timeout",
                format!(
                    "must be between {} and {} seconds, got {}",
                    short(lo),
                    short(hi),
                    short(s)
                ),
            ));
        }
        None => None,
    };
    // `--pitch` and `--head-speed` mean the coil's for questions 2-3, the turn's otherwise.
    let motion = match answer {
        Answer::CollideTime | Answer::MinPitch => MotionKeys::Coil,
        _ => MotionKeys::Turn,
    };
    let ctx = flags.context_for(motion, &())?;
    let configuration = configuration_json(&ctx.config);
    let mut done: BTreeMap<usize, MapRow> = BTreeMap::new();
    let mut prior_cpu_s = 0.0;
    if let Some(path) = &args.resume {
        let file = read_map("--resume", path)?;
        if file.spec != spec {
            return Err(Problem::bad_input(
                "--resume",
                format!(
                    "{} is another map ({})",
                    path.display(),
                    file.spec.description()
                ),
            ));
        }
        same_configuration("--resume", &file, path, &configuration)?;
        prior_cpu_s = recorded_cpu_s(&file);
        for r in file.rows {
            if r.outcome.status != Status::Failed {
                done.insert(r.index, r);
            }
        }
    }
    let mine = |i: &usize| shard.is_none_or(|(k, n)| i % n == k - 1);
    done.retain(|i, _| mine(i));
    let resumed = done.len();
    let todo: Vec<usize> = (0..spec.len())
        .filter(|i| mine(i) && !done.contains_key(i))
        .collect();
    say_how_long(&spec, &ctx.config, &todo, budget);
    // An interrupt stops the map after the points in flight; what is done is written.
    let stop = crate::common::stop_gracefully();
    let bar = progress(todo.len());
    let start = Instant::now();
    let base = &ctx.config;
    let new: Vec<MapRow> = todo
        .par_iter()
        .filter_map(|&i| {
            if stop.load(Ordering::SeqCst) {
                return None;
            }
            let row = match budget {
                Some(b) => evaluate_within(&spec, base, i, b),
                None => evaluate(&spec, base, i),
            };
            bar.inc(1);
            Some(row)
        })
        .collect();
    bar.finish_and_clear();
    let elapsed_s = start.elapsed().as_secs_f64();
    let computed = new.len();
    let interrupted = computed < todo.len();
    for r in new {
        done.insert(r.index, r);
    }
    let rows: Vec<MapRow> = done.into_values().collect();
    let mut report = Report {
        spec,
        rows,
        computed,
        resumed,
        elapsed_s,
        configuration,
        prior_cpu_s,
        shard,
        files: Vec::new(),
        figure: None,
    };
    if interrupted {
        write_outputs(&ctx, &mut report)?;
        let file = report.files.first().cloned().unwrap_or_default();
        return Err(Problem::failure(format!(
            "interrupted: {} of {} points written to {}; add --resume {} to continue",
            report.rows.len(),
            todo.len() + resumed,
            file.display(),
            file.display()
        )));
    }
    finish(&ctx, report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shard_needs_k_within_n() {
        assert_eq!(parse_shard("2/3").unwrap(), (2, 3));
        assert!(parse_shard("0/3").is_err());
        assert!(parse_shard("4/3").is_err());
        assert!(parse_shard("x").is_err());
    }
}
