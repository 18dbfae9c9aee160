//! `dragon max-speed`: question 5, the largest head speed on the turnaround route for which
//! no handle moves faster than the limit.

use std::path::PathBuf;

use clap::Args;
use dragon_answers::perform::perform_problem;
use dragon_answers::{MaxSpeedAnswer, MaxSpeedQuestion, Question, Quiet, TurnChoice, document};
use dragon_core::solve::max_speed::{MaxSpeed, ratio_profile};
use dragon_core::solve::perform::SpeedLimit;
use serde_json::json;

use crate::common::{Context, Part, Problem, emit, print_json, prose_markdown, render_rows};

/// Step of the `--profile` CSV, in seconds at 1 m/s.
pub const PROFILE_STEP_S: f64 = 0.05;

/// Flags of `dragon max-speed`.
#[derive(Args, Clone, Debug, Default)]
pub struct MaxSpeedArgs {
    /// Handle-speed limit in m/s (turn.max_handle_speed_m_s).
    #[arg(long, allow_negative_numbers = true, value_name = "M/S")]
    pub limit: Option<f64>,
    /// Write the largest speed ratio against time (at 1 m/s) as CSV.
    #[arg(long, value_name = "FILE")]
    pub profile: Option<PathBuf>,
    /// Use the shortest passable turn instead of the configured one (it sits where the chain
    /// folds, so its v_max tends to 0; see --min-head-speed).
    #[arg(long)]
    pub shortest: bool,
    /// Find the shortest turn (tangent points moved in) whose v_max is at least this speed.
    #[arg(long, value_name = "M/S", allow_negative_numbers = true)]
    pub min_head_speed: Option<f64>,
}

/// One row of the table over k: the answer, or why there is none.
pub type RatioRow = dragon_answers::max_speed::SpeedRatioRow;

/// Compute question 5 and write the `--profile` CSV; the answer and the files written.
pub fn compute(
    args: &MaxSpeedArgs,
    ctx: &Context,
) -> Result<(MaxSpeedAnswer, Vec<PathBuf>), Problem> {
    let turn = match (args.min_head_speed, args.shortest) {
        (Some(v), _) => TurnChoice::ShortestAllowing(v),
        (None, true) => TurnChoice::Shortest,
        (None, false) => TurnChoice::Configured,
    };
    if let Some(path) = &args.profile {
        crate::common::check_output_file("--profile", path)?;
    }
    if turn != TurnChoice::Configured {
        ctx.config.check_shortest_work()?;
    }
    let question = MaxSpeedQuestion {
        turn,
        ..MaxSpeedQuestion::default()
    };
    let answer = question.solve(&ctx.config, &Quiet)?;
    let mut files = Vec::new();
    if let Some(path) = &args.profile {
        let mut csv = String::from("time_s,max_ratio,handle\n");
        for p in ratio_profile(&answer.setup, PROFILE_STEP_S)? {
            csv.push_str(&format!("{:.6},{:.12},{}\n", p.time_s, p.ratio, p.handle));
        }
        ctx.write(path, csv.as_bytes())?;
        files.push(path.clone());
    }
    Ok((answer, files))
}

fn ratio_table(rows: &[RatioRow]) -> Vec<Vec<String>> {
    let mut out = vec![vec![
        "k = r1/r2".to_string(),
        "max ratio".into(),
        "v_max (m/s)".into(),
        "at t (s)".into(),
    ]];
    for (k, r) in rows {
        out.push(match r {
            Ok(m) => vec![
                format!("{k}"),
                format!("{:.9}", m.max_ratio),
                format!("{:.9}", m.head_speed_m_s),
                format!("{:.6}", m.time_s),
            ],
            Err(_) => vec![format!("{k}"), "unbounded*".into(), "—".into(), "—".into()],
        });
    }
    out
}

fn ratio_notes(rows: &[RatioRow]) -> String {
    rows.iter()
        .filter_map(|(k, r)| r.as_ref().err().map(|why| format!("* k = {k}: {why}\n")))
        .collect()
}

fn answer_text(r: &MaxSpeedAnswer) -> String {
    let m = &r.answer;
    let d = &r.setup.dragon;
    let note = match &r.shortest {
        Some(s) if s.radius_m == r.setup.radius_m => format!(
            "Note: this is the shortest passable turn (tangent points on r = {:.7} m). It sits at the fold, where the rear handle of a bench loses its grip on the tighter arc, so the speed ratio there grows without bound and v_max tends to 0. Ask instead for the shortest turn that still allows a useful speed: --min-head-speed V.\n\n",
            r.setup.radius_m
        ),
        Some(_) => format!(
            "The shortest turn that allows this head speed: tangent points on r = {:.7} m.\n\n",
            r.setup.radius_m
        ),
        None => String::new(),
    };
    note + &format!(
        "v_max = {:.9} m/s (limit {} m/s): the largest speed ratio is {:.9}, reached by handle {} \
         ({}, {}) at t = {:.6} s on the question-4 clock at 1 m/s\n\
         searched head positions {:.3}..{:.3} m of route (the dragon's passage through the turn), \
         scan step {:.4} m, Lipschitz bound {:.3} per m, {} formations\n",
        m.head_speed_m_s,
        m.limit_m_s,
        m.max_ratio,
        m.handle,
        d.handle_name_en(m.handle),
        d.handle_name(m.handle),
        m.time_s,
        m.range_sigma_m.0,
        m.range_sigma_m.1,
        m.scan_step_m,
        m.lipschitz_per_m,
        m.evaluations
    )
}

/// `dragon max-speed` on the `[route]` in force (a `--route FILE` or a `[route]` table).
fn run_on_route(args: &MaxSpeedArgs, ctx: &Context) -> Result<(), Problem> {
    let mut p = ctx.config.performance()?;
    if let Some(v) = args.limit {
        if !(v.is_finite() && v > 0.0) {
            return Err(Problem::bad_input(
                "--limit",
                format!("must be a finite positive speed, got {v}"),
            ));
        }
        p.max_handle_speed_m_s = v;
    }
    let answer = dragon_core::solve::perform::speed_limit(&p).map_err(perform_problem)?;
    let d = &p.dragon;
    match answer {
        SpeedLimit::Bounded {
            peak,
            head_speed_m_s,
        } => {
            if ctx.json {
                return print_json(&json!({
                    "head_speed_m_s": head_speed_m_s,
                    "max_ratio": peak.ratio,
                    "time_s": peak.time_s,
                    "handle": peak.handle,
                    "handle_name": d.handle_name(peak.handle),
                    "limit_m_s": p.max_handle_speed_m_s,
                    "route": true,
                    "chain_jump": null,
                }));
            }
            emit(&format!(
                "v_max = {head_speed_m_s:.9} m/s (limit {} m/s) on the route: the largest speed ratio is {:.9}, reached by handle {} ({}, {}) at t = {:.6} s on the route's clock at {} m/s\n",
                p.max_handle_speed_m_s,
                peak.ratio,
                peak.handle,
                d.handle_name_en(peak.handle),
                d.handle_name(peak.handle),
                peak.time_s * p.head_speed_m_s,
                1.0
            ));
            Ok(())
        }
        SpeedLimit::Unbounded(j) => Err(Problem::bad_input(
            "route",
            format!(
                "the chain cannot follow this route continuously (handle {} at t = {:.6} s), so handle speeds are unbounded and no head speed keeps them under the limit",
                j.handle, j.time_s
            ),
        )),
    }
}

/// Run `dragon max-speed`.
pub fn run(args: &MaxSpeedArgs, ctx: Context) -> Result<(), Problem> {
    if ctx.config.route.is_some() {
        return run_on_route(args, &ctx);
    }
    let (r, files) = compute(args, &ctx)?;
    if ctx.json {
        let mut doc = document(&r)?;
        doc["files"] = json!(files);
        return print_json(&doc);
    }
    crate::common::emit(
        &(format!(
            "Question 5: turn on r = {} m, pitch {} m, ratio {}\n",
            r.setup.radius_m, r.setup.pitch_m, r.setup.ratio
        ) + "\n"),
    );
    crate::common::emit(&answer_text(&r));
    crate::common::emit("\nHow the limit moves with the arc-radius ratio:\n\n");
    crate::common::emit(&render_rows(&ratio_table(&r.ratios), false));
    crate::common::emit(&ratio_notes(&r.ratios));
    for f in &files {
        crate::common::emit(&(format!("\nwrote {}", f.display()) + "\n"));
    }
    Ok(())
}

/// Question 5's part of `dragon solve`.
pub fn part(ctx: &Context) -> Result<(Part, MaxSpeed), Problem> {
    let (r, files) = compute(&MaxSpeedArgs::default(), ctx)?;
    let mut markdown = prose_markdown(&answer_text(&r));
    markdown.push_str(&render_rows(&ratio_table(&r.ratios), true));
    // A blank line ends the table, which would otherwise take the notes in as rows.
    markdown.push('\n');
    markdown.push_str(&prose_markdown(&ratio_notes(&r.ratios)));
    let part = Part {
        title: "Question 5: maximum head speed".into(),
        markdown,
        headline: format!(
            "v_max = {:.9} m/s (handle {})",
            r.answer.head_speed_m_s, r.answer.handle
        ),
        files,
    };
    Ok((part, r.answer))
}

impl crate::flags::FlagGroup for MaxSpeedArgs {
    fn apply(&self, to: &mut crate::flags::Settings) {
        // On a [route] the limit is the route's, checked where it is used.
        if to.config.route.is_none() {
            to.put(self.limit, "--limit", "turn.max_handle_speed_m_s", |c| {
                &mut c.turn.max_handle_speed_m_s
            });
        }
    }
}
