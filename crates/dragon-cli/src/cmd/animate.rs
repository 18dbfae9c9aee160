//! `dragon animate`: the whole performance (coil in, turn, coil out) as an animated GIF and
//! as one self-contained HTML page. Benches are drawn in contact exactly in the contact
//! windows of the performance (the answer of `dragon perform`), so the GIF shows the contacts
//! the performance reports.

use std::path::PathBuf;

use clap::Args;
use dragon_answers::PerformQuestion;
use dragon_answers::perform::contacts_at;
use dragon_core::{Formation, time_grid};
use dragon_plot::animate::{Animation, GifOptions, HtmlOptions};
use dragon_plot::{Lang, write_gif, write_html};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;

use crate::cmd::plot::parse_lang;
use crate::cmd::plot::plot_problem;
use crate::common::{Context, Problem, emit, print_json};

/// Flags of `dragon animate`.
#[derive(Args, Clone, Debug)]
pub struct AnimateArgs {
    /// Label language: `en` (default) or `zh` (needs the fonts-wqy-microhei package).
    #[arg(long, value_name = "en|zh", default_value = "en", value_parser = parse_lang)]
    pub lang: Lang,
    /// Frames per second of playback (animate.fps).
    #[arg(long, value_name = "1/S", allow_negative_numbers = true)]
    pub fps: Option<f64>,
    /// Seconds of performance shown per second of playback (animate.speedup).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub speedup: Option<f64>,
    /// Frame width in pixels, GIF frames and the HTML canvas (animate.width_px).
    #[arg(long, value_name = "PX", allow_negative_numbers = true)]
    pub frame_width: Option<i64>,
    /// Frame height in pixels (animate.height_px).
    #[arg(long, value_name = "PX", allow_negative_numbers = true)]
    pub frame_height: Option<i64>,
    /// First moment shown, on the question-4 clock (animate.from_s, else turn.from_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub from: Option<f64>,
    /// Last moment shown (animate.to_s, else turn.to_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub to: Option<f64>,
}

fn input(key: &str, reason: String) -> Problem {
    Problem::bad_input_unkeyed(format!("{key}: {reason}"))
}

/// Sample the performance and write `performance.gif` and `performance.html`.
pub fn compute(args: &AnimateArgs, ctx: &Context) -> Result<Vec<PathBuf>, Problem> {
    let config = &ctx.config;
    // On a [route] the default range is the route's span; otherwise the question-4 table's.
    let route = match &config.route {
        Some(_) => Some(config.performance()?),
        None => None,
    };
    let (from, to) = match &route {
        Some(p) if config.animate.from_s.is_none() || config.animate.to_s.is_none() => {
            let span = p
                .span_s()
                .map_err(dragon_answers::perform::perform_problem)?;
            (
                config.animate.from_s.unwrap_or(span.0),
                config.animate.to_s.unwrap_or(span.1),
            )
        }
        _ => config.animation_range_s(),
    };
    config.check_animation(from, to)?;
    let a = &config.animate;
    let (fps, width_px, height_px) = (a.fps, a.width_px as u32, a.height_px as u32);
    let t = &config.turn;
    let times = time_grid(from, to, a.speedup / fps);
    let motion = match &route {
        Some(p) => p.motion(),
        None => crate::cmd::turn::setup(ctx)?.motion()?,
    };
    // A frame's contacts are the performance's: the pairs of the contact windows that
    // `dragon perform` reports around the frame's time, none outside them.
    let performed = crate::common::ask(&PerformQuestion, config)?;
    let mut perf = Animation::sample(&motion, &times, |_: &Formation| Vec::new())
        .map_err(|e| input("turn.from_s", e.to_string()))?;
    perf.contacts = times
        .iter()
        .map(|&t| contacts_at(&performed.report.windows, t))
        .collect();
    if route.is_none() {
        perf.circle_radius_m = Some(t.radius_m);
        perf.title = (
            "Bench dragon: coil in, turn around, coil out".into(),
            "板凳龙：盘入、调头、盘出".into(),
        );
    } else {
        let name = config.route_config().name.unwrap_or_else(|| "route".into());
        perf.title = (format!("Bench dragon: {name}"), format!("板凳龙：{name}"));
    }
    let gif_path = ctx.out_path("performance.gif");
    let html_path = ctx.out_path("performance.html");
    let bar = ProgressBar::new(times.len() as u64).with_style(
        ProgressStyle::with_template("{msg} {bar:40} {pos}/{len} frames")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_message("GIF");
    let progress = |done: usize, _total: usize| bar.set_position(done as u64);
    let gif = GifOptions {
        width_px,
        height_px,
        fps,
        lang: args.lang,
    };
    write_gif(&perf, &gif, &gif_path, &progress).map_err(plot_problem)?;
    bar.finish_and_clear();
    let html = HtmlOptions {
        width_px,
        height_px,
        fps,
        lang: args.lang,
    };
    write_html(&perf, &html, &html_path).map_err(plot_problem)?;
    Ok(vec![gif_path, html_path])
}

/// Run `dragon animate`.
pub fn run(args: &AnimateArgs, ctx: Context) -> Result<(), Problem> {
    let files = compute(args, &ctx)?;
    if ctx.json {
        let a = &ctx.config.animate;
        let fps = args.fps.unwrap_or(a.fps);
        let speedup = args.speedup.unwrap_or(a.speedup);
        let benches = ctx.config.dragon.benches;
        return print_json(
            &json!({ "files": files, "fps": fps, "speedup": speedup, "benches": benches }),
        );
    }
    for f in &files {
        emit(&format!("wrote {}\n", f.display()));
    }
    Ok(())
}

impl crate::flags::FlagGroup for AnimateArgs {
    fn apply(&self, to: &mut crate::flags::Settings) {
        to.put(self.fps, "--fps", "animate.fps", |c| &mut c.animate.fps);
        to.put(self.speedup, "--speedup", "animate.speedup", |c| {
            &mut c.animate.speedup
        });
        to.put(self.frame_width, "--frame-width", "animate.width_px", |c| {
            &mut c.animate.width_px
        });
        to.put(
            self.frame_height,
            "--frame-height",
            "animate.height_px",
            |c| &mut c.animate.height_px,
        );
        to.put(self.from.map(Some), "--from", "animate.from_s", |c| {
            &mut c.animate.from_s
        });
        to.put(self.to.map(Some), "--to", "animate.to_s", |c| {
            &mut c.animate.to_s
        });
    }
}
