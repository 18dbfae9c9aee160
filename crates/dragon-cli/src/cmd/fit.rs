//! `dragon fit`: the largest size of a figure (built in, or the route in force) that the
//! dragon performs inside the configuration's `[venue]` with its clearance, no contact and no
//! chain jump, and where it stands; or with `--benches max` the most benches for the route as
//! given. Writes fit.toml, fit.csv and fit.svg/.png (margin against size).

use clap::Args;
use dragon_answers::fit::files::{fit_csv, fit_toml};
use dragon_answers::fit::{FAMILY_NAMES, Family};
use dragon_answers::{FitAnswer, FitFor, FitQuestion};
use dragon_plot::{DEFAULT_PNG_SCALE, FitFigure, FitMark, FitTrials, Lang, Theme};

use crate::common::{Context, Problem};

/// `--benches`: a number, or `max`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BenchesFlag {
    /// This many benches (dragon.benches).
    Count(i64),
    /// The most that fit.
    Max,
}

impl std::str::FromStr for BenchesFlag {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        if s == "max" {
            return Ok(Self::Max);
        }
        s.parse::<i64>()
            .map(Self::Count)
            .map_err(|_| format!("{s:?} is neither a number of benches nor `max`"))
    }
}

/// Flags of `dragon fit`.
#[derive(Args, Clone, Debug, Default)]
pub struct FitArgs {
    /// A built-in figure to size (circle, eight, serpentine, coil, double-spiral); without
    /// one, the route in force (--route FILE) is scaled.
    #[arg(long, value_name = "circle|eight|serpentine|coil|double-spiral")]
    pub figure: Option<String>,
    /// The serpentine's lanes.
    #[arg(long, value_name = "N", default_value_t = 3)]
    pub lanes: u32,
    /// Benches of the dragon (dragon.benches), or `max` for the most that fit the route as
    /// given.
    #[arg(long, value_name = "N|max", allow_negative_numbers = true)]
    pub benches: Option<BenchesFlag>,
    /// Search the rotation continuously, not in quarter turns only.
    #[arg(long)]
    pub rotate: bool,
    /// Bring a built-in figure in through the venue's entrance: a straight lead-in from the
    /// doorway, the figure turned to it, `route.start_at = "entrance"`.
    #[arg(long)]
    pub entrance: bool,
}

impl crate::flags::FlagGroup for FitArgs {
    fn apply(&self, to: &mut crate::flags::Settings) {
        if let Some(BenchesFlag::Count(n)) = self.benches {
            to.put(Some(n), "--benches", "dragon.benches", |c| {
                &mut c.dragon.benches
            });
        }
    }
}

fn mark(t: &dragon_answers::fit::Trial) -> FitMark {
    if t.fits {
        FitMark::Fits
    } else if t.chain_jump.is_some() {
        FitMark::Jumps
    } else if t.contacts > 0 {
        FitMark::Collides
    } else {
        FitMark::Outside
    }
}

/// The figure's data: every trial with a margin, at the size searched (benches for
/// `--benches max`).
fn figure_data(answer: &FitAnswer) -> FitTrials {
    let by_benches = answer.wanted == FitFor::MostBenches;
    let x = |t: &dragon_answers::fit::Trial| {
        if by_benches {
            t.benches as f64
        } else {
            t.scale
        }
    };
    let wanted_stage = |t: &&dragon_answers::fit::Trial| {
        if by_benches {
            t.stage == "benches"
        } else {
            t.stage == "scan" || t.stage == "refine"
        }
    };
    FitTrials {
        figure: answer.figure.clone(),
        size_label: if by_benches {
            "benches".into()
        } else {
            match answer.sized_by {
                Some(by) => format!("{by} (m)"),
                None => "scale of the route (–)".into(),
            }
        },
        trials: answer
            .trials
            .iter()
            .filter(wanted_stage)
            .filter_map(|t| t.margin_m.map(|m| (x(t), m, mark(t))))
            .collect(),
        chosen: answer.fitted.as_ref().map(|f| {
            let at = if by_benches {
                f.benches as f64
            } else {
                f.scale
            };
            (at, f.margin_m())
        }),
    }
}

/// Run `dragon fit`.
pub fn run(args: &FitArgs, ctx: Context) -> Result<(), Problem> {
    let figure = args
        .figure
        .as_deref()
        .map(|name| Family::parse(name, args.lanes))
        .transpose()?;
    if args.figure.is_none() && ctx.config.route.is_none() {
        return Err(Problem::bad_input(
            "--figure",
            format!("fit needs a figure ({FAMILY_NAMES}) or a route file (--route FILE)"),
        ));
    }
    if figure.is_some() && args.benches == Some(BenchesFlag::Max) {
        return Err(Problem::bad_input(
            "--benches",
            "`max` finds the most benches for a route as given (--route FILE); a figure has no given size, so give it a number of benches",
        ));
    }
    let question = FitQuestion {
        figure,
        wanted: if args.benches == Some(BenchesFlag::Max) {
            FitFor::MostBenches
        } else {
            FitFor::Scale
        },
        rotate: args.rotate,
        through_door: args.entrance,
    };
    let answer = crate::common::ask(&question, &ctx.config)?;
    let mut files = Vec::new();
    if let Some(f) = &answer.fitted {
        let path = ctx.out_path("fit.toml");
        ctx.write(&path, fit_toml(&answer, f)?.as_bytes())?;
        files.push(path);
    }
    let path = ctx.out_path("fit.csv");
    ctx.write(&path, fit_csv(&answer).as_bytes())?;
    files.push(path);
    let data = figure_data(&answer);
    if !data.trials.is_empty() {
        let theme = Theme::new(Lang::En).map_err(|e| Problem::failure(e.to_string()))?;
        let figure = FitFigure {
            stem: "fit".into(),
            data: &data,
        };
        let written = dragon_plot::write_figure(&figure, &theme, &ctx.out_dir, DEFAULT_PNG_SCALE)
            .map_err(|e| Problem::failure(e.to_string()))?;
        files.push(written.svg);
        files.push(written.png);
    }
    if answer.fitted.is_none() {
        crate::common::emit_err(&format!("dragon: {}", answer.sentence()));
    }
    crate::common::tell(&ctx, &answer, &files)
}
