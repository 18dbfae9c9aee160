//! `dragon floor-plan`: the route in force marked out on the ground for a team: the sheet
//! (`floor-plan.svg`, `floor-plan.pdf`), the stake list (`stakes.csv`) and the cue sheet
//! (`cues.csv`, also printed). Everything is computed and drawn before the first file is
//! written, so bad input leaves no file.

use clap::Args;
use dragon_answers::{Form, Report, document};
use dragon_floor::{FloorPlanAnswer, FloorPlanQuestion, Paper};
use dragon_plot::Lang;

use crate::cmd::plot::parse_lang;
use crate::cmd::plot::plot_problem;
use crate::common::{Context, Problem, ask, emit, emit_err, print_json};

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
    /// Time the sheet and the cue sheet (cues.csv and the printed cues) by the tempo plan of
    /// `[tempo]` instead of the constant head speed, t from the head's first step, with each
    /// cue's bar and tempo and a cue at each change of tempo.
    #[arg(long)]
    pub tempo: bool,
    /// With --tempo, plan at most K constant head speeds, or with `auto` the fewest within
    /// 2 % of the exact plan (tempo.sections); each section's start is a drum cue.
    #[arg(
        long,
        value_name = "K|auto",
        allow_negative_numbers = true,
        requires = "tempo"
    )]
    pub sections: Option<dragon_io::tempo::Sections>,
}

/// `--sections` writes `tempo.sections`.
impl crate::flags::FlagGroup for FloorPlanArgs {
    fn apply(&self, to: &mut crate::flags::Settings) {
        to.put(
            self.sections.map(Some),
            "--sections",
            "tempo.sections",
            |c| &mut c.tempo.sections,
        );
    }
}

/// Parse `--paper`.
fn parse_paper(s: &str) -> Result<Paper, String> {
    Paper::parse(s).ok_or_else(|| format!("unknown paper `{s}`; use a4, a3, a2 or a1"))
}

/// Run `dragon floor-plan`.
pub fn run(args: &FloorPlanArgs, ctx: Context) -> Result<(), Problem> {
    // The raster's resolution is checked with the plan's own choices, before the analysis.
    if let Some(v) = args.png
        && !(v.is_finite() && v > 0.0 && v <= 40.0)
    {
        return Err(Problem::bad_input(
            "--png",
            format!("must be between 0 and 40 pixels per millimetre, got {v}"),
        ));
    }
    let question = FloorPlanQuestion {
        station_m: args.station_m,
        label_every: args.label_every,
        clearance_m: args.clearance_m,
        paper: args.paper,
        tempo: args.tempo,
    };
    let answer = ask(&question, &ctx.config)?;
    let sheet = answer.sheet(args.lang)?;
    let png = match args.png {
        // usvg sees the sheet in CSS pixels, 96 to the inch.
        Some(px_per_mm) => Some(
            dragon_plot::render::rasterise(&sheet.svg, &sheet.theme, px_per_mm * 25.4 / 96.0)
                .map_err(plot_problem)?,
        ),
        None => None,
    };
    let (stakes, cues) = (answer.stakes_csv(), answer.cues_csv());
    let mut outputs: Vec<(&str, &[u8])> = vec![
        ("floor-plan.svg", sheet.svg.as_bytes()),
        ("floor-plan.pdf", sheet.pdf.as_slice()),
        ("stakes.csv", stakes.as_bytes()),
        ("cues.csv", cues.as_bytes()),
    ];
    if let Some(png) = &png {
        outputs.push(("floor-plan.png", png.as_slice()));
    }
    let mut files = Vec::new();
    for (name, bytes) in outputs {
        let path = ctx.out_path(name);
        ctx.write(&path, bytes)?;
        files.push(path);
    }
    if let Some(line) = answer.hazard_line() {
        emit_err(&format!("dragon: warning: {line}"));
    }
    if let Some(line) = answer.venue.as_ref().and_then(|v| v.warning()) {
        emit_err(&format!("dragon: warning: {line}"));
    }
    if ctx.json {
        let mut doc = document(&answer)?;
        doc["files"] = serde_json::json!(files);
        print_json(&doc)?;
    } else {
        let mut text = answer.report(Form::Text);
        for f in &files {
            text.push_str(&format!("wrote {}\n", f.display()));
        }
        emit(&text);
    }
    strict(args, &answer)
}

/// With `--strict`, a plan with contacts or a jump fails (exit code 1) once it is written.
fn strict(args: &FloorPlanArgs, answer: &FloorPlanAnswer) -> Result<(), Problem> {
    if args.strict && answer.plan.has_hazards() {
        // The plan is whole and wanted: the failure is the route's, not the writing's, so
        // the files are kept rather than removed as a failed run's are.
        dragon_io::atomic::keep_finished();
        return Err(Problem::failure(format!(
            "--strict: {} on this route",
            answer.hazard_count()
        )));
    }
    Ok(())
}
