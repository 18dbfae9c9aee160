//! `dragon perform`: the whole performance on any route (`--route FILE`, or the contest route
//! of question 4): the segment table, every contact window, where the chain cannot follow,
//! the largest handle speed ratio and the head speed it allows, and the footprint.

use std::fmt::Write as _;

use clap::Args;
use dragon_answers::perform::perform_problem;
use dragon_answers::{PerformAnswer, PerformQuestion, Question, document};
use dragon_core::solve::perform::{PerformReport, Performance};
use dragon_core::{SegmentCurve, StateTable, time_grid};
use serde_json::json;

use crate::common::{Context, Problem, Progress, emit, print_json, render_rows};

/// Flags of `dragon perform`.
#[derive(Args, Clone, Debug, Default)]
pub struct PerformArgs {
    /// Write perform.xlsx: every handle every route.step_s over the span (result1 layout).
    #[arg(long)]
    pub table: bool,
    /// Also write the table as CSV (perform_positions.csv, perform_speeds.csv).
    #[arg(long)]
    pub csv: bool,
}

/// The performance on the route in force, its stages counted off on stderr.
pub fn analyse(ctx: &Context) -> Result<PerformAnswer, Problem> {
    let question = PerformQuestion;
    let (len, what) = question.steps().unwrap_or((0, "stages"));
    let progress = Progress::new(len, what);
    let answer = question.solve(&ctx.config, &progress);
    progress.finish();
    answer
}

/// A point to 6 decimals, with no negative zero.
fn point_text(p: dragon_core::DVec2) -> String {
    let c = |v: f64| if v.abs() < 5e-7 { 0.0 } else { v };
    format!("({:.6}, {:.6})", c(p.x), c(p.y))
}

fn report(ctx: &Context, p: &Performance, r: &PerformReport) -> String {
    let mut out = String::new();
    let name = ctx
        .config
        .route_config()
        .name
        .unwrap_or_else(|| "route".into());
    let _ = writeln!(
        out,
        "Performance on {name}: {} benches, head speed {} m/s, route length {:.6} m\n",
        p.dragon.benches(),
        p.head_speed_m_s,
        p.route.length_m()
    );
    let mut rows = vec![vec![
        "segment".to_string(),
        "kind".into(),
        "length (m)".into(),
        "start (m)".into(),
        "end (m)".into(),
    ]];
    for (k, seg) in p.route.segments().iter().enumerate() {
        let (a, b) = (seg.point(seg.start_param()), seg.point(seg.end_param()));
        rows.push(vec![
            format!("{}", k + 1),
            seg.kind_name().into(),
            format!("{:.6}", seg.length_m()),
            point_text(a),
            point_text(b),
        ]);
    }
    out.push_str(&render_rows(&rows, false));
    let d = &p.dragon;
    let motion = p.motion();
    let rule = if p.span_s.is_some() {
        "route.from_s to route.to_s"
    } else if (motion.head_sigma_m(r.span_s.1) - p.route.sigma_end_m()).abs() < 1e-9 {
        "head at the route's start until it reaches the end: the lead-out cannot hold the whole dragon beyond it"
    } else {
        "head at the route's start until the tail's rear handle reaches the end"
    };
    let _ = writeln!(
        out,
        "\nSpan: t = {:.6} s to {:.6} s ({rule})",
        r.span_s.0, r.span_s.1
    );
    match &r.chain_jump {
        Some(j) => {
            let _ = writeln!(
                out,
                "Chain jump at t = {:.6} s: handle {} ({}) cannot follow the route continuously; contacts and speeds are analysed up to then.",
                j.time_s,
                j.handle,
                d.handle_name(j.handle)
            );
        }
        None => {
            let _ = writeln!(
                out,
                "The chain follows the route continuously over the whole span."
            );
        }
    }
    if r.windows.is_empty() {
        let _ = writeln!(out, "No contact: no two non-neighbouring benches touch.");
    } else {
        let _ = writeln!(out, "Contact windows ({}):", r.windows.len());
        for w in &r.windows {
            let (a, b) = w.contact.benches;
            let _ = writeln!(
                out,
                "  {:.9} s to {:.9} s{}: bench {} ({}) and bench {} ({})",
                w.contact.time_s,
                w.to_s,
                if w.open_at_end {
                    " (still open at the span's end)"
                } else {
                    ""
                },
                a + 1,
                d.bench_name(a),
                b + 1,
                d.bench_name(b)
            );
        }
    }
    if let (Some(s), Some(v)) = (r.speed_peak, r.head_speed_limit_m_s) {
        let _ = writeln!(
            out,
            "Largest speed ratio {:.9} (handle {}, {}) at t = {:.6} s: head speed limit {:.9} m/s for handles at {} m/s",
            s.ratio,
            s.handle,
            d.handle_name(s.handle),
            s.time_s,
            v,
            p.max_handle_speed_m_s
        );
    }
    let f = r.footprint;
    let (w, h) = f.size_m();
    let _ = writeln!(
        out,
        "Footprint: x {:.3} to {:.3} m, y {:.3} to {:.3} m ({w:.3} m × {h:.3} m)",
        f.min_x_m, f.max_x_m, f.min_y_m, f.max_y_m
    );
    out
}

/// Run `dragon perform`.
pub fn run(args: &PerformArgs, ctx: Context) -> Result<(), Problem> {
    let p = ctx.config.performance()?;
    let step = ctx.config.route_config().step_s;
    // Refuse a table that cannot be written before any long work.
    let table_times = if args.table || args.csv {
        let (from, to) = p.span_s().map_err(perform_problem)?;
        dragon_io::config::table_columns(
            "route.step_s",
            from,
            to,
            step,
            p.dragon.handles() as f64,
        )?;
        Some(time_grid(from, to, step))
    } else {
        None
    };
    let answer = analyse(&ctx)?;
    let r = &answer.report;
    let mut files = Vec::new();
    if let Some(times) = table_times {
        let table = StateTable::compute(&p.motion(), &times)
            .map_err(|e| Problem::bad_input("route", format!("{e}")))?;
        if args.table {
            let bytes = dragon_io::xlsx::state_table_workbook(&table, &p.dragon)
                .map_err(|e| Problem::failure(e.to_string()))?;
            let path = ctx.out_path("perform.xlsx");
            ctx.write(&path, &bytes)?;
            files.push(path);
        }
        if args.csv {
            for (name, text) in [
                (
                    "perform_positions.csv",
                    dragon_io::csv::positions_csv(&table, &p.dragon),
                ),
                (
                    "perform_speeds.csv",
                    dragon_io::csv::speeds_csv(&table, &p.dragon),
                ),
            ] {
                let path = ctx.out_path(name);
                ctx.write(&path, text.as_bytes())?;
                files.push(path);
            }
        }
    }
    if ctx.json {
        let mut doc = document(&answer)?;
        doc["files"] = json!(files);
        return print_json(&doc);
    }
    let mut text = report(&ctx, &p, r);
    for f in &files {
        let _ = write!(text, "\nwrote {}\n", f.display());
    }
    emit(&text);
    Ok(())
}
