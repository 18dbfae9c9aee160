//! `dragon turn`: question 4, the S-curve turnaround, its state table from `turn.from_s` to
//! `turn.to_s`, the ratio table that answers "can the arcs be changed to shorten the turn?",
//! and with `--shortest` the shortest passable turn.

use clap::Args;
use dragon_answers::{Question, Quiet, TurnAnswer, TurnQuestion, document};
use dragon_core::TurnGeometry;
use dragon_core::solve::turnaround::{RatioStudy, ShortestTurn, Turnaround};
use serde_json::json;

use crate::common::{
    Context, Part, Problem, print_json, prose_markdown, render_rows, summary_table,
};

/// Flags of `dragon turn`.
#[derive(Args, Clone, Debug, Default)]
pub struct TurnArgs {
    /// Also find the shortest passable turn: tangent points moved in to a smaller circle.
    #[arg(long)]
    pub shortest: bool,
    /// First time of the table in seconds (turn.from_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub from: Option<f64>,
    /// Last time of the table in seconds (turn.to_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub to: Option<f64>,
    /// Step of the table in seconds (turn.step_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub step: Option<f64>,
}

/// The turnaround setting of the configuration.
pub fn setup(ctx: &Context) -> Result<Turnaround, Problem> {
    Ok(ctx.config.turnaround()?)
}

/// Compute question 4 and write result4.xlsx; the answer and the files written.
pub fn compute(
    args: &TurnArgs,
    ctx: &Context,
) -> Result<(TurnAnswer, Vec<std::path::PathBuf>), Problem> {
    ctx.config.check_table_memory("turn.step_s")?;
    if args.shortest {
        ctx.config.check_shortest_work()?;
    }
    let question = TurnQuestion {
        shortest: args.shortest,
    };
    let answer = question.solve(&ctx.config, &Quiet)?;
    let bytes = dragon_io::xlsx::state_table_workbook(&answer.table, &answer.setup.dragon)
        .map_err(|e| Problem::failure(e.to_string()))?;
    let path = ctx.out_path("result4.xlsx");
    ctx.write(&path, &bytes)?;
    if let Some(j) = &answer.jump {
        crate::common::emit_err(&format!(
            "dragon: warning: the chain cannot follow this turn continuously, so speeds in the table are unbounded near that moment: {j}"
        ));
    }
    Ok((answer, vec![path]))
}

fn geometry_rows(g: &TurnGeometry) -> Vec<Vec<String>> {
    let f = |v: f64| format!("{v:.6}");
    let p = |v: dragon_core::DVec2| format!("({:.6}, {:.6})", v.x, v.y);
    vec![
        vec!["quantity".into(), "value".into()],
        vec!["tangent-point circle radius (m)".into(), f(g.radius_m)],
        vec!["entry point (m)".into(), p(g.entry)],
        vec!["exit point (m)".into(), p(g.exit)],
        vec!["arc 1 centre (m)".into(), p(g.centres[0])],
        vec!["arc 2 centre (m)".into(), p(g.centres[1])],
        vec![
            "arc radii (m)".into(),
            format!("{} / {}", f(g.radii_m[0]), f(g.radii_m[1])),
        ],
        vec![
            "turning angle of each arc (rad)".into(),
            format!("{} / {}", f(g.angles_rad[0]), f(g.angles_rad[1])),
        ],
        vec!["junction (m)".into(), p(g.junction)],
        vec!["length of the turn (m)".into(), f(g.length_m())],
    ]
}

fn ratio_rows(study: &RatioStudy) -> Vec<Vec<String>> {
    let mut rows = vec![vec![
        "k = r1/r2".to_string(),
        "r1 (m)".into(),
        "r2 (m)".into(),
        "angle (rad)".into(),
        "length (m)".into(),
    ]];
    for r in &study.rows {
        let g = &r.geometry;
        rows.push(vec![
            format!("{}", r.ratio),
            format!("{:.6}", g.radii_m[0]),
            format!("{:.6}", g.radii_m[1]),
            format!("{:.6}", g.angles_rad[0]),
            format!("{:.6}", g.length_m()),
        ]);
    }
    rows
}

fn shortest_text(s: &ShortestTurn, base: &TurnGeometry) -> String {
    format!(
        "Shortest passable turn (same tangencies, ratio {}): tangent points on r = {:.7} m\n  \
         length {:.6} m, {:.6} m ({:.2}%) shorter than the {:.6} m turn; radii {:.6} / {:.6} m\n  \
         at r = {:.7} m: {}\n",
        s.geometry.ratio,
        s.radius_m,
        s.geometry.length_m(),
        s.saving_m,
        100.0 * s.saving_m / base.length_m(),
        base.length_m(),
        s.geometry.radii_m[0],
        s.geometry.radii_m[1],
        s.blocked_radius_m,
        s.obstacle
    )
}

/// Run `dragon turn`.
pub fn run(args: &TurnArgs, ctx: Context) -> Result<(), Problem> {
    let (r, files) = compute(args, &ctx)?;
    let dragon = r.setup.dragon;
    let handles = dragon.summary_handles();
    let g = &r.geometry;
    if ctx.json {
        let mut doc = document(&r)?;
        doc["files"] = json!(files);
        return print_json(&doc);
    }
    crate::common::emit(
        &(format!(
            "Question 4: turnaround on r = {} m, pitch {} m, ratio {}, head speed {} m/s (t = 0 at the start of the turn)\n",
            g.radius_m, g.spiral.pitch_m, g.ratio, r.setup.head_speed_m_s
        ) + "\n"),
    );
    crate::common::emit(&render_rows(&geometry_rows(g), false));
    crate::common::emit("\nCan the arcs be changed to shorten the turn?\n\n");
    crate::common::emit(&render_rows(&ratio_rows(&r.study), false));
    crate::common::emit(&(format!("{}\n", r.study.conclusion()) + "\n"));
    if let Some(s) = &r.shortest {
        crate::common::emit(&(shortest_text(s, g) + "\n"));
    }
    if let Some(s) = &r.shortest_equal_arcs {
        crate::common::emit(
            &(format!("With equal arcs (k = 1) instead:\n{}", shortest_text(s, g)) + "\n"),
        );
    }
    crate::common::emit(&summary_table(
        &r.table, &dragon, &r.columns, &handles, false,
    ));
    for f in &files {
        crate::common::emit(&(format!("\nwrote {}", f.display()) + "\n"));
    }
    Ok(())
}

/// Question 4's part of `dragon solve` (with the shortest turn).
pub fn part(ctx: &Context) -> Result<(Part, Option<ShortestTurn>), Problem> {
    let args = TurnArgs {
        shortest: true,
        ..TurnArgs::default()
    };
    let (r, files) = compute(&args, ctx)?;
    let dragon = r.setup.dragon;
    let mut markdown = render_rows(&geometry_rows(&r.geometry), true);
    markdown.push('\n');
    markdown.push_str(&render_rows(&ratio_rows(&r.study), true));
    markdown.push_str(&format!("\n{}\n\n", r.study.conclusion()));
    if let Some(s) = &r.shortest {
        markdown.push_str(&prose_markdown(&shortest_text(s, &r.geometry)));
        markdown.push('\n');
    }
    if let Some(s) = &r.shortest_equal_arcs {
        markdown.push_str("With equal arcs (k = 1) instead:\n\n");
        markdown.push_str(&prose_markdown(&shortest_text(s, &r.geometry)));
        markdown.push('\n');
    }
    markdown.push_str(&summary_table(
        &r.table,
        &dragon,
        &r.columns,
        &dragon.summary_handles(),
        true,
    ));
    let part = Part {
        title: "Question 4: turnaround".into(),
        markdown,
        headline: format!(
            "turn length {:.6} m, radii {:.6} / {:.6} m{}",
            r.geometry.length_m(),
            r.geometry.radii_m[0],
            r.geometry.radii_m[1],
            r.shortest.as_ref().map_or(String::new(), |s| format!(
                "; shortest passable r = {:.7} m",
                s.radius_m
            ))
        ),
        files,
    };
    Ok((part, r.shortest))
}

impl crate::flags::FlagGroup for TurnArgs {
    fn apply(&self, to: &mut crate::flags::Settings) {
        to.put(self.from, "--from", "turn.from_s", |c| &mut c.turn.from_s);
        to.put(self.to, "--to", "turn.to_s", |c| &mut c.turn.to_s);
        to.put(self.step, "--step", "turn.step_s", |c| &mut c.turn.step_s);
    }
}
