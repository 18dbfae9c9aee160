//! `dragon animate`: the whole performance (coil in, turn, coil out) as an animated GIF and
//! as one self-contained HTML page.

use std::path::PathBuf;

use clap::Args;
use dragon_core::collide::{Collider, PairFilter};
use dragon_core::{Formation, Motion, TurnGeometry, time_grid};
use dragon_plot::animate::{GifOptions, HtmlOptions, Performance};
use dragon_plot::{Lang, write_gif, write_html};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;

use crate::cmd::plot::parse_lang;
use crate::common::{CliError, Context, print_json};

/// Flags of `dragon animate`.
#[derive(Args, Clone, Debug)]
pub struct AnimateArgs {
    /// Label language: `en` (default) or `zh` (needs the fonts-wqy-microhei package).
    #[arg(long, value_name = "LANG", default_value = "en", value_parser = parse_lang)]
    pub lang: Lang,
    /// Frames per second of playback.
    #[arg(long, default_value_t = 20.0, allow_negative_numbers = true)]
    pub fps: f64,
    /// Seconds of performance shown per second of playback.
    #[arg(long, default_value_t = 10.0, allow_negative_numbers = true)]
    pub speedup: f64,
    /// Frame width in pixels (GIF frames and the HTML canvas).
    #[arg(long, default_value_t = 640, value_name = "PX")]
    pub frame_width: u32,
    /// Frame height in pixels.
    #[arg(long, default_value_t = 640, value_name = "PX")]
    pub frame_height: u32,
    /// First moment shown, on the question-4 clock (default turn.from_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub from: Option<f64>,
    /// Last moment shown (default turn.to_s).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub to: Option<f64>,
}

fn input(key: &str, reason: String) -> CliError {
    CliError::Input(format!("{key}: {reason}"))
}

/// Sample the performance and write `performance.gif` and `performance.html`.
pub fn compute(args: &AnimateArgs, ctx: &Context) -> Result<Vec<PathBuf>, CliError> {
    let t = &ctx.config.turn;
    let from = args.from.unwrap_or(t.from_s);
    let to = args.to.unwrap_or(t.to_s);
    if !(from.is_finite() && to.is_finite() && to > from) {
        return Err(input(
            "--to",
            format!("must be after --from ({to} ≤ {from})"),
        ));
    }
    if !(args.fps.is_finite() && args.fps > 0.0 && args.fps <= 100.0) {
        return Err(input(
            "--fps",
            format!("must be in (0, 100], got {}", args.fps),
        ));
    }
    if !(args.speedup.is_finite() && args.speedup > 0.0) {
        return Err(input(
            "--speedup",
            format!("must be positive, got {}", args.speedup),
        ));
    }
    let times = time_grid(from, to, args.speedup / args.fps);
    if times.len() > 20_000 {
        return Err(input(
            "--fps",
            format!(
                "{} frames are too many: lower --fps or raise --speedup",
                times.len()
            ),
        ));
    }
    let geometry = TurnGeometry::new(t.pitch_m, t.radius_m, t.ratio)?;
    let motion = Motion {
        route: geometry.route(),
        dragon: ctx.dragon()?,
        head_sigma_at_zero_m: 0.0,
        head_speed_m_s: t.head_speed_m_s,
    };
    let mut collider = Collider::new();
    let contacts = |f: &Formation| match collider.closest_pair(&motion.dragon, f, PairFilter::All) {
        Some(p) if p.separation.distance_m <= 0.0 => vec![p.benches],
        _ => Vec::new(),
    };
    let mut perf = Performance::sample(&motion, &times, contacts)
        .map_err(|e| input("turn.from_s", e.to_string()))?;
    perf.circle_radius_m = Some(t.radius_m);
    perf.title = (
        "Bench dragon: coil in, turn around, coil out".into(),
        "板凳龙：盘入、调头、盘出".into(),
    );
    let gif_path = ctx.out_path("performance.gif");
    let html_path = ctx.out_path("performance.html");
    let bar = ProgressBar::new(times.len() as u64).with_style(
        ProgressStyle::with_template("{msg} {bar:40} {pos}/{len} frames")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_message("GIF");
    let progress = |done: usize, _total: usize| bar.set_position(done as u64);
    let gif = GifOptions {
        width_px: args.frame_width,
        height_px: args.frame_height,
        fps: args.fps,
        lang: args.lang,
    };
    write_gif(&perf, &gif, &gif_path, &progress)?;
    bar.finish_and_clear();
    let html = HtmlOptions {
        width_px: args.frame_width,
        height_px: args.frame_height,
        fps: args.fps,
        lang: args.lang,
    };
    write_html(&perf, &html, &html_path)?;
    Ok(vec![gif_path, html_path])
}

/// Run `dragon animate`.
pub fn run(args: &AnimateArgs, ctx: Context) -> Result<(), CliError> {
    let files = compute(args, &ctx)?;
    if ctx.json {
        return print_json(&json!({ "files": files, "fps": args.fps, "speedup": args.speedup }));
    }
    for f in &files {
        println!("wrote {}", f.display());
    }
    Ok(())
}
