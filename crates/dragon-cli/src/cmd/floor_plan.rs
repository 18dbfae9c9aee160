//! `dragon floor-plan`: the route in force marked out on the ground for a team: the sheet
//! (`floor-plan.svg`, `floor-plan.pdf`), the stake list (`stakes.csv`) and the cue sheet
//! (`cues.csv`, also printed). Everything is computed and drawn before the first file is
//! written, so bad input leaves no file.

use clap::Args;
use dragon_answers::TempoQuestion;
use dragon_floor::{FloorPlan, Paper, PlanOptions};
use dragon_io::limits::{MAX_LENGTH_M, short};
use dragon_plot::{Lang, Theme};
use serde_json::json;

use crate::cmd::perform::analyse;
use crate::cmd::plot::parse_lang;
use crate::cmd::plot::plot_problem;
use crate::common::{Context, Problem, emit, emit_err, print_json};

/// Flags of `dragon floor-plan`.
#[derive(Args, Clone, Debug)]
pub struct FloorPlanArgs {
    /// A stake every this many metres along the route.
    #[arg(
        long,
        default_value_t = 1.0,
        allow_negative_numbers = true,
        value_name = "M"
    )]
    pub station_m: f64,
    /// Label every this many stations.
    #[arg(long, default_value_t = 5, value_name = "N")]
    pub label_every: usize,
    /// Margin around the footprint (every bench while it is on the marked route), in metres.
    #[arg(
        long,
        default_value_t = 1.0,
        allow_negative_numbers = true,
        value_name = "M"
    )]
    pub clearance_m: f64,
    /// Sheet: a4, a3, a2 or a1, landscape.
    #[arg(long, value_name = "a4|a3|a2|a1", default_value = "a3", value_parser = parse_paper)]
    pub paper: Paper,
    /// Label language: `en` (default) or `zh` (needs the fonts-wqy-microhei package).
    #[arg(long, value_name = "en|zh", default_value = "en", value_parser = parse_lang)]
    pub lang: Lang,
    /// Also write floor-plan.png, the sheet rasterised at this many pixels per millimetre.
    #[arg(long, value_name = "PX/MM")]
    pub png: Option<f32>,
    /// Exit with code 1 (after writing the plan) when the dragon touches itself or its chain
    /// cannot follow the route; without it such a plan is written, marked, and exits 0.
    #[arg(long)]
    pub strict: bool,
    /// Time the cue sheet (cues.csv and the printed cues) by the tempo plan of `[tempo]`
    /// instead of the constant head speed, with a cue at each change of tempo.
    #[arg(long)]
    pub tempo: bool,
}

/// Parse `--paper`.
fn parse_paper(s: &str) -> Result<Paper, String> {
    Paper::parse(s).ok_or_else(|| format!("unknown paper `{s}`; use a4, a3, a2 or a1"))
}

/// Run `dragon floor-plan`.
pub fn run(args: &FloorPlanArgs, ctx: Context) -> Result<(), Problem> {
    if !(args.station_m.is_finite() && args.station_m > 0.0) {
        return Err(Problem::bad_input(
            "--station-m",
            format!("must be a finite positive number, got {}", args.station_m),
        ));
    }
    let p = ctx.config.performance()?;
    let theme = Theme::new(args.lang).map_err(plot_problem)?;
    let options = PlanOptions {
        station_m: args.station_m,
        label_every: args.label_every,
        clearance_m: args.clearance_m,
        paper: args.paper,
        route_name: ctx
            .config
            .route_config()
            .name
            .unwrap_or_else(|| "route".into()),
        generated: dragon_floor::today_utc(),
    };
    // Check the cheap choices before the analysis.
    // The plan draws a 1 m grid over the cleared plaza, so the clearance is bounded like any
    // other length of the problem.
    if !(options.clearance_m.is_finite() && (0.0..=MAX_LENGTH_M).contains(&options.clearance_m)) {
        return Err(Problem::bad_input(
            "--clearance-m",
            format!(
                "must be between 0 and {} m, got {}",
                short(MAX_LENGTH_M),
                short(options.clearance_m)
            ),
        ));
    }
    let report = analyse(&ctx)?.report;
    let plan = FloorPlan::new(&p, &report, options)
        .map_err(|e| Problem::bad_input_unkeyed(e.to_string()))?;
    let svg = dragon_floor::sheet_svg(&plan, args.lang, theme.font);
    let pdf = dragon_floor::svg_to_pdf(&svg, &theme.font.family, theme.font.data)
        .map_err(|e| Problem::failure(e.to_string()))?;
    let stakes = dragon_floor::stakes_csv(&plan);
    // With --tempo every cue is moved onto the plan's clock (t = 0 at the span's start).
    let tempo = if args.tempo {
        Some(crate::common::ask(&TempoQuestion, &ctx.config)?.plan)
    } else {
        None
    };
    let cue_rows = match &tempo {
        Some(t) => dragon_floor::on_tempo(dragon_floor::cue_rows(&plan), &p.motion(), t),
        None => dragon_floor::cue_rows(&plan),
    };
    let cues = dragon_floor::cues_csv_of(&cue_rows);
    let png = match args.png {
        Some(px_per_mm) if px_per_mm.is_finite() && px_per_mm > 0.0 && px_per_mm <= 40.0 => {
            // usvg sees the sheet in CSS pixels, 96 to the inch.
            Some(
                dragon_plot::render::rasterise(&svg, &theme, px_per_mm * 25.4 / 96.0)
                    .map_err(plot_problem)?,
            )
        }
        Some(v) => {
            return Err(Problem::bad_input(
                "--png",
                format!("must be between 0 and 40 pixels per millimetre, got {v}"),
            ));
        }
        None => None,
    };
    let mut files = Vec::new();
    let mut outputs: Vec<(&str, &[u8])> = vec![
        ("floor-plan.svg", svg.as_bytes()),
        ("floor-plan.pdf", pdf.as_slice()),
        ("stakes.csv", stakes.as_bytes()),
        ("cues.csv", cues.as_bytes()),
    ];
    if let Some(png) = &png {
        outputs.push(("floor-plan.png", png.as_slice()));
    }
    for (name, bytes) in outputs {
        let path = ctx.out_path(name);
        ctx.write(&path, bytes)?;
        files.push(path);
    }
    let f = plan.footprint;
    let c = plan.cleared();
    let whole = plan.span_footprint;
    let (run_up, run_out) = plan.lead_lengths_m();
    let (w_mm, h_mm) = plan.options.paper.size_mm();
    if let Some(line) = hazard_line(&plan) {
        emit_err(&line);
    }
    let contacts: Vec<serde_json::Value> = plan
        .contacts
        .iter()
        .map(|m| {
            json!({
                "from_s": m.from_s,
                "to_s": m.to_s,
                "benches": [m.benches.0 + 1, m.benches.1 + 1],
                "open_at_end": m.open_at_end,
                "stations_m": [m.stations_m.0, m.stations_m.1],
                "position": { "x_m": m.position_m.x, "y_m": m.position_m.y },
            })
        })
        .collect();
    let jumps: Vec<serde_json::Value> = plan
        .jumps
        .iter()
        .map(|m| {
            json!({
                "time_s": m.time_s,
                "handle": m.handle,
                "station_m": m.station_m,
                "position": { "x_m": m.position_m.x, "y_m": m.position_m.y },
            })
        })
        .collect();
    if ctx.json {
        print_json(&json!({
            "scale": plan.scale_text(),
            "scale_denominator": plan.map.scale,
            "paper": { "name": plan.options.paper.name(), "width_mm": w_mm, "height_mm": h_mm, "orientation": "landscape" },
            "footprint": {
                "min_x_m": f.min_x_m, "max_x_m": f.max_x_m, "min_y_m": f.min_y_m, "max_y_m": f.max_y_m,
                "width_m": f.size_m().0, "height_m": f.size_m().1,
                "clearance_m": plan.options.clearance_m,
                "cleared_width_m": c.size_m().0, "cleared_height_m": c.size_m().1,
                "counts": "every bench while both its handles are on the route between its start and end",
            },
            "span_footprint": {
                "min_x_m": whole.min_x_m, "max_x_m": whole.max_x_m,
                "min_y_m": whole.min_y_m, "max_y_m": whole.max_y_m,
            },
            "run_up_m": run_up,
            "run_out_m": run_out,
            "benches": plan.dragon.benches(),
            "contacts": contacts,
            "jumps": jumps,
            "stakes": plan.stakes.len(),
            "station_m": plan.options.station_m,
            "length_m": plan.route.length_m(),
            "duration_s": plan.duration_s(),
            "time_s": [plan.span_s.0, plan.span_s.1],
            "cues": plan.cues.len(),
            "tempo": tempo.as_ref().map(|t| json!({
                "time_s": t.time_s,
                "constant": { "head_speed_m_s": t.constant_head_speed_m_s, "time_s": t.constant_time_s },
                "cue_rows": cue_rows.len(),
            })),
            "files": files,
        }))?;
        return strict(args, &plan);
    }
    let (fw, fh) = f.size_m();
    let mut text = format!(
        "Floor plan of {} for {} benches: scale {} on {} landscape, footprint on the route {:.2} m × {:.2} m ({:.2} m × {:.2} m with {} m clearance), {} stakes, duration {:.3} s\n\n",
        plan.options.route_name,
        plan.dragon.benches(),
        plan.scale_text(),
        plan.options.paper.name(),
        fw,
        fh,
        c.size_m().0,
        c.size_m().1,
        plan.options.clearance_m,
        plan.stakes.len(),
        plan.duration_s()
    );
    if plan.has_hazards() {
        text.push_str(&format!(
            "NOT PERFORMABLE AS PLANNED: {} contact window{} and {} chain jump{}, marked in red on the sheet (dragon floor-plan --json lists them)\n\n",
            plan.contacts.len(),
            if plan.contacts.len() == 1 { "" } else { "s" },
            plan.jumps.len(),
            if plan.jumps.len() == 1 { "" } else { "s" }
        ));
    }
    if let Some(t) = &tempo {
        text.push_str(&format!(
            "Cues at the planned tempo: {:.3} s from rest to rest (one constant speed takes {:.3} s)\n",
            t.time_s, t.constant_time_s
        ));
    }
    text.push_str(&dragon_floor::cue_table_of(&plan, &cue_rows));
    for f in &files {
        text.push_str(&format!("wrote {}\n", f.display()));
    }
    emit(&text);
    strict(args, &plan)
}

/// The stderr warning of a plan with contact windows or a chain jump, or `None`.
fn hazard_line(plan: &FloorPlan) -> Option<String> {
    if !plan.has_hazards() {
        return None;
    }
    let mut parts = Vec::new();
    for m in &plan.contacts {
        parts.push(format!(
            "benches {} and {} touch from t = {:.3} s to {:.3} s at stations {:.1} m and {:.1} m",
            m.benches.0 + 1,
            m.benches.1 + 1,
            m.from_s,
            m.to_s,
            m.stations_m.0,
            m.stations_m.1
        ));
    }
    for m in &plan.jumps {
        parts.push(format!(
            "handle {} cannot follow the route from t = {:.3} s at station {:.1} m",
            m.handle, m.time_s, m.station_m
        ));
    }
    Some(format!(
        "dragon: warning: this figure cannot be performed as planned: {}; the sheet marks it in red",
        parts.join("; ")
    ))
}

/// With `--strict`, a plan with contacts or a jump fails (exit code 1) once it is written.
fn strict(args: &FloorPlanArgs, plan: &FloorPlan) -> Result<(), Problem> {
    if args.strict && plan.has_hazards() {
        return Err(Problem::failure(format!(
            "--strict: {} contact window{} and {} chain jump{} on this route",
            plan.contacts.len(),
            if plan.contacts.len() == 1 { "" } else { "s" },
            plan.jumps.len(),
            if plan.jumps.len() == 1 { "" } else { "s" }
        )));
    }
    Ok(())
}
