//! `dragon`: the command line of bench-dragon. A thin shell: it parses arguments, loads the
//! configuration, calls the library and prints. docs/cli.md has every subcommand.

mod cmd;
mod common;
mod flags;

use clap::{Parser, Subcommand};

use common::{FlagContext as _, Problem};
use flags::{AllQuestionsSet, CoilSet, EverySet, FitSet, PitchSet, RouteSet, TurnSet};

/// Exact motion of a bench dragon (板凳龙): positions, speeds, collisions, turnaround.
#[derive(Parser, Debug)]
#[command(
    name = "dragon",
    version,
    about,
    propagate_version = true,
    after_help = "Start with `dragon solve`: every question, its files and a summary in results/.\nFlags follow the command (`dragon coil --pitch 0.5`); `dragon <COMMAND> --help` lists them."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Question 1: positions and speeds along the coil-in spiral (result1.xlsx).
    #[command(after_help = "Example:\n  dragon coil --csv --out results")]
    Coil {
        #[command(flatten)]
        args: cmd::coil::CoilArgs,
        #[command(flatten)]
        flags: CoilSet,
    },
    /// Question 2: the termination time and the state at it (result2.xlsx).
    #[command(after_help = "Example:\n  dragon collide --trace results/separation.csv")]
    Collide {
        #[command(flatten)]
        args: cmd::collide::CollideArgs,
        #[command(flatten)]
        flags: CoilSet,
    },
    /// Question 3: the minimum pitch for the turnaround circle; --scan for a range.
    #[command(after_help = "Example:\n  dragon min-pitch --scan 0.44:0.46:0.001")]
    MinPitch {
        #[command(flatten)]
        args: cmd::min_pitch::MinPitchArgs,
        #[command(flatten)]
        flags: PitchSet,
    },
    /// Question 4: the S-curve turnaround and its state table (result4.xlsx).
    #[command(after_help = "Example:\n  dragon turn --shortest --ratio 1")]
    Turn {
        #[command(flatten)]
        args: cmd::turn::TurnArgs,
        #[command(flatten)]
        flags: TurnSet,
    },
    /// Question 5: the largest head speed under the handle-speed limit.
    #[command(after_help = "Example:\n  dragon max-speed --min-head-speed 1.0")]
    MaxSpeed {
        #[command(flatten)]
        args: cmd::max_speed::MaxSpeedArgs,
        #[command(flatten)]
        flags: RouteSet,
    },
    /// Every question, with one summary.md.
    #[command(after_help = "Example:\n  dragon solve --out results")]
    Solve {
        #[command(flatten)]
        args: cmd::solve::SolveArgs,
        #[command(flatten)]
        flags: AllQuestionsSet,
    },
    /// The paper's figures, SVG and PNG, in `<out>/figures/`.
    #[command(
        about = "The paper's figures, SVG and PNG, in <out>/figures/",
        after_help = "Example:\n  dragon plot --lang zh"
    )]
    Plot {
        #[command(flatten)]
        args: cmd::plot::PlotArgs,
        #[command(flatten)]
        flags: AllQuestionsSet,
    },
    /// The whole performance as an animated GIF and a self-contained HTML page.
    #[command(after_help = "Example:\n  dragon animate --route routes/parade.toml --speedup 20")]
    Animate {
        #[command(flatten)]
        args: cmd::animate::AnimateArgs,
        #[command(flatten)]
        flags: RouteSet,
    },
    /// The whole performance on any route (--route FILE): contacts, chain jumps, speeds, footprint.
    #[command(after_help = "Example:\n  dragon perform --config routes/figure-eight.toml --table")]
    Perform {
        #[command(flatten)]
        args: cmd::perform::PerformArgs,
        #[command(flatten)]
        flags: RouteSet,
    },
    /// The fastest head-speed schedule along the route under handle speed and acceleration
    /// limits: tempo.csv, tempo.xlsx, tempo.svg, tempo.png; with --sections, the fastest of
    /// a few constant speeds, and tempo.mid and tempo.wav.
    #[command(
        after_help = "Example:\n  dragon tempo --max-accel 0.5\n  dragon tempo --route routes/parade.toml --max-accel inf\n  dragon tempo --sections 5"
    )]
    Tempo {
        #[command(flatten)]
        args: cmd::tempo::TempoArgs,
        #[command(flatten)]
        flags: RouteSet,
    },
    /// Any answer over one or two configuration keys, in parallel: map.csv, map.svg, map.png.
    #[command(
        after_help = "Example:\n  dragon map --x turn.radius_m=2.8:4.5:0.05 --y turn.ratio=1:3:0.1 --z max-speed.head_speed_m_s"
    )]
    Map {
        #[command(flatten)]
        args: cmd::map::MapArgs,
        #[command(flatten)]
        flags: EverySet,
    },
    /// The route marked out on the ground: floor-plan.svg/.pdf, stakes.csv, cues.csv.
    #[command(after_help = "Example:\n  dragon floor-plan --route routes/parade.toml --paper a3")]
    FloorPlan {
        #[command(flatten)]
        args: cmd::floor_plan::FloorPlanArgs,
        #[command(flatten)]
        flags: RouteSet,
    },
    /// The largest size of a figure that fits the `[venue]` hall, and where it stands:
    /// fit.toml, fit.csv, fit.svg, fit.png.
    #[command(
        after_help = "Example:\n  dragon fit --figure eight --config hall.toml --benches 40\n  dragon fit --route routes/hall.toml --benches max"
    )]
    Fit {
        #[command(flatten)]
        args: cmd::fit::FitArgs,
        #[command(flatten)]
        flags: FitSet,
    },
    /// Shell completions for dragon, on stdout.
    #[command(after_help = "Example:\n  dragon completions bash > /etc/bash_completion.d/dragon")]
    Completions {
        /// The shell.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Manual pages (roff): dragon(1), or one subcommand's, on stdout; or all of them into a directory.
    #[command(after_help = "Example:\n  dragon man --dir man1 && man ./man1/dragon-coil.1")]
    Man {
        /// The subcommand whose page to print (dragon-coil(1) for `coil`); dragon(1) without one.
        #[arg(value_name = "COMMAND")]
        command: Option<String>,
        /// Write every page (dragon.1, dragon-coil.1, …) into DIR instead, and list them.
        #[arg(long, value_name = "DIR", conflicts_with = "command")]
        dir: Option<std::path::PathBuf>,
    },
    /// The live explorer: a page and a JSON API on http://127.0.0.1:8080/.
    #[command(after_help = "Example:\n  dragon serve --port 8080 --open")]
    Serve {
        #[command(flatten)]
        args: cmd::serve::ServeArgs,
        #[command(flatten)]
        flags: EverySet,
    },
}

fn run(cli: Cli) -> Result<(), Problem> {
    match &cli.command {
        Command::Coil { args, flags } => cmd::coil::run(args, flags.context(args)?),
        Command::Collide { args, flags } => cmd::collide::run(args, flags.context(&())?),
        Command::MinPitch { args, flags } => cmd::min_pitch::run(args, flags.context(&())?),
        Command::Turn { args, flags } => cmd::turn::run(args, flags.context(args)?),
        Command::MaxSpeed { args, flags } => cmd::max_speed::run(args, flags.context(args)?),
        Command::Solve { args, flags } => cmd::solve::run(args, flags.context(&())?),
        Command::Plot { args, flags } => cmd::plot::run(args, flags.context(&())?),
        Command::Animate { args, flags } => cmd::animate::run(args, flags.context(args)?),
        Command::Perform { args, flags } => cmd::perform::run(args, flags.context(&())?),
        Command::Tempo { args, flags } => cmd::tempo::run(args, flags.context(args)?),
        Command::Map { args, flags } => cmd::map::run(args, flags),
        Command::FloorPlan { args, flags } => cmd::floor_plan::run(args, flags.context(args)?),
        Command::Fit { args, flags } => cmd::fit::run(args, flags.context(args)?),
        Command::Completions { shell } => {
            use clap::CommandFactory as _;
            let mut out = Vec::new();
            clap_complete::generate(*shell, &mut Cli::command(), "dragon", &mut out);
            common::emit(&String::from_utf8_lossy(&out));
            Ok(())
        }
        Command::Man { command, dir } => man_pages(command.as_deref(), dir.as_deref()),
        Command::Serve { args, flags } => {
            let ctx = flags.context_for(flags::MotionKeys::Coil, &())?;
            cmd::serve::run(args, ctx, &flags::sources_of(flags))
        }
    }
}

/// `dragon man`: dragon(1) or one subcommand's page on stdout, or every page into `dir`. The
/// pages name each other (dragon(1) lists dragon-coil(1) and the rest), so all are made.
fn man_pages(command: Option<&str>, dir: Option<&std::path::Path>) -> Result<(), Problem> {
    use clap::CommandFactory as _;
    let failure = |e: std::io::Error| Problem::failure(e.to_string());
    // Built, so that subcommands carry their display names (dragon-coil) into their pages.
    let mut cli = Cli::command().disable_help_subcommand(true);
    cli.build();
    if let Some(dir) = dir {
        std::fs::create_dir_all(dir)
            .map_err(|e| Problem::failure(format!("cannot create {}: {e}", dir.display())))?;
        clap_mangen::generate_to(cli.clone(), dir).map_err(failure)?;
        let mut pages: Vec<String> = std::iter::once(cli.clone())
            .chain(cli.get_subcommands().cloned())
            .map(|c| {
                dir.join(clap_mangen::Man::new(c).get_filename())
                    .display()
                    .to_string()
            })
            .collect();
        pages.sort();
        common::emit(&format!("{}\n", pages.join("\n")));
        return Ok(());
    }
    let page = match command {
        None => cli,
        Some(name) => cli.find_subcommand(name).cloned().ok_or_else(|| {
            let names: Vec<&str> = cli.get_subcommands().map(|c| c.get_name()).collect();
            Problem::bad_input(
                "man",
                format!("no subcommand {name:?}; one of {}", names.join(", ")),
            )
        })?,
    };
    let mut out = Vec::new();
    clap_mangen::Man::new(page)
        .render(&mut out)
        .map_err(failure)?;
    common::emit(&String::from_utf8_lossy(&out));
    Ok(())
}

fn main() {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    // Through the one stdout writer, so that a full disk or /dev/full is a
                    // failure, not a silent exit 0.
                    common::emit(&e.render().to_string());
                    if let Some(why) = common::STDOUT_FAILURE.get() {
                        common::emit_err(&format!(
                            "dragon: cannot write to standard output: {why}"
                        ));
                        std::process::exit(1);
                    }
                    std::process::exit(0);
                }
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    use clap::CommandFactory as _;
                    let names: Vec<String> = Cli::command()
                        .get_subcommands()
                        .map(|c| c.get_name().to_string())
                        .filter(|n| n != "help")
                        .collect();
                    crate::common::emit_err(&format!(
                        "dragon: no subcommand given; one of {} (dragon --help tells more)",
                        names.join(", ")
                    ));
                    std::process::exit(2);
                }
                _ => {}
            }
            // One line, like every other bad input: clap's first line names the flag and why.
            let text = e.render().to_string();
            let mut first = text
                .lines()
                .next()
                .unwrap_or("invalid arguments")
                .to_string();
            // A missing argument is named on clap's next lines ("  <SHELL>"): keep it, with
            // the values it takes.
            if e.kind() == ErrorKind::MissingRequiredArgument {
                let missing: Vec<&str> = text
                    .lines()
                    .skip(1)
                    .map(str::trim)
                    .take_while(|l| !l.is_empty())
                    .collect();
                first = format!("{} {}", first.trim_end(), missing.join(", "));
                if let Some(values) = possible_values(&missing) {
                    first.push_str(&format!(" (one of {values})"));
                }
            }
            // clap's suggestion ("tip: a similar argument exists: ...") on the same line.
            let tip = text
                .lines()
                .find_map(|l| l.trim().strip_prefix("tip: "))
                .map_or(String::new(), |t| format!("; {t}"));
            // The subcommand's own help lists only its flags, so point there when it is known.
            use clap::CommandFactory as _;
            let sub = std::env::args()
                .nth(1)
                .filter(|a| Cli::command().find_subcommand(a).is_some())
                .map_or(String::new(), |a| format!(" {a}"));
            crate::common::emit_err(&format!(
                "dragon: {}{tip} (dragon{sub} --help lists the flags)",
                first.trim_start_matches("error: ")
            ));
            std::process::exit(2);
        }
    };
    common::catch_interrupts();
    if let Err(e) = run(cli) {
        // A run that fails keeps nothing it wrote, as an interrupted one: its files and the
        // directories made for them go, and the same line says how many.
        let removed = dragon_io::atomic::remove_this_run();
        let removed = match removed {
            0 => String::new(),
            1 => "; the 1 file this run wrote is removed".to_string(),
            n => format!("; the {n} files this run wrote are removed"),
        };
        crate::common::emit_err(&format!("dragon: {e}{removed}"));
        std::process::exit(common::exit_code(&e));
    }
    common::tell_what_the_route_gave();
    if let Some(why) = common::STDOUT_FAILURE.get() {
        crate::common::emit_err(&format!("dragon: cannot write to standard output: {why}"));
        std::process::exit(1);
    }
}

/// The values a missing positional argument such as `<SHELL>` takes, for the message: looked
/// up by its value name in the subcommand that was given.
fn possible_values(missing: &[&str]) -> Option<String> {
    use clap::CommandFactory as _;
    let [name] = missing else { return None };
    let name = name.strip_prefix('<')?.strip_suffix('>')?;
    let sub = std::env::args().nth(1)?;
    let cli = Cli::command();
    let arg = cli.find_subcommand(&sub)?.get_positionals().find(|a| {
        a.get_value_names()
            .is_some_and(|v| v.iter().any(|v| v == name))
    })?;
    let values: Vec<String> = arg
        .get_possible_values()
        .iter()
        .map(|v| v.get_name().to_string())
        .collect();
    (!values.is_empty()).then(|| values.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory as _;

    fn long_flags(sub: &str) -> Vec<String> {
        let cli = Cli::command();
        let cmd = cli.find_subcommand(sub).expect("subcommand");
        cmd.get_arguments()
            .filter_map(|a| a.get_long().map(str::to_owned))
            .collect()
    }

    #[test]
    fn every_subcommand_shows_an_example() {
        for sub in Cli::command().get_subcommands() {
            let help = sub
                .get_after_help()
                .map(|h| h.to_string())
                .unwrap_or_default();
            assert!(
                help.starts_with("Example:\n  dragon "),
                "{} has no example: {help:?}",
                sub.get_name()
            );
        }
    }

    #[test]
    fn value_names_say_units_or_forms_from_one_vocabulary() {
        let known = [
            "M",
            "S",
            "N",
            "M/S",
            "M/S2",
            "PX",
            "K",
            "1/S",
            "PX/MM",
            "FILE",
            "DIR",
            "HOST",
            "PORT",
            "ANSWER",
            "K/N",
            "KEY=FROM:TO:STEP",
            "FROM:TO:STEP",
            "en|zh",
            "a4|a3|a2|a1",
            "K|auto",
            "N|max",
            "circle|eight|serpentine|coil|double-spiral",
        ];
        for sub in Cli::command().get_subcommands() {
            let takes_value =
                |a: &&clap::Arg| a.get_long().is_some() && a.get_action().takes_values();
            for arg in sub.get_arguments().filter(takes_value) {
                for name in arg.get_value_names().unwrap_or_default() {
                    assert!(
                        known.contains(&name.as_str()),
                        "dragon {} --{} <{name}>",
                        sub.get_name(),
                        arg.get_long().unwrap_or_default()
                    );
                }
            }
        }
    }

    #[test]
    fn each_subcommand_takes_only_the_flags_that_apply() {
        let coil = long_flags("coil");
        for f in [
            "config",
            "json",
            "out",
            "benches",
            "width",
            "pitch",
            "start-turn",
        ] {
            assert!(coil.iter().any(|g| g == f), "coil lacks --{f}");
        }
        for f in ["route", "ratio", "radius"] {
            assert!(!coil.iter().any(|g| g == f), "coil lists --{f}");
        }
        let turn = long_flags("turn");
        assert!(turn.iter().any(|g| g == "ratio"));
        assert!(!turn.iter().any(|g| g == "start-turn" || g == "route"));
        for sub in [
            "perform",
            "animate",
            "max-speed",
            "floor-plan",
            "serve",
            "tempo",
        ] {
            assert!(
                long_flags(sub).iter().any(|g| g == "route"),
                "{sub} lacks --route"
            );
        }
        assert!(
            long_flags("completions")
                .iter()
                .all(|g| g == "help" || g == "version")
        );
        Cli::command().debug_assert();
    }
}
