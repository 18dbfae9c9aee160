//! What every subcommand shares: where the configuration comes from, the loaded configuration,
//! the error type with its exit code, atomic output, and the paper-style summary tables.

use std::path::{Path, PathBuf};

use dragon_core::Dragon;
use dragon_io::Config;
use dragon_io::layers::Layers;

use crate::flags::{FlagGroup, FlagSet, MotionKeys, Settings, Sources, sources_of};

pub use dragon_answers::Problem;
use dragon_answers::{Form, ProblemKind, Question, Report};

/// The process exit code of a problem: 2 for bad input and for a question with no answer
/// (the input asked for something that does not exist), 1 for anything else.
pub fn exit_code(problem: &Problem) -> i32 {
    match problem.kind {
        ProblemKind::BadInput | ProblemKind::NoAnswer => 2,
        ProblemKind::Failure => 1,
    }
}

/// Reading what the file flags name.
impl Sources {
    /// The tables of `--config` with every table of `--route` laid over them.
    pub fn layers(&self) -> Result<Layers, Problem> {
        if let Some(path) = &self.config {
            check_input_file("--config", path)?;
        }
        if let Some(path) = &self.route {
            check_input_file("--route", path)?;
        }
        Ok(Layers::load(self.config.as_deref(), self.route.as_deref())?)
    }
}

/// Refuse an input file flag whose path names anything but a regular file (after symbolic
/// links), before the file is opened: a pipe with no writer would block the open for ever, a
/// device never ends. A path that names nothing is left to the reader, which says so.
pub fn check_input_file(flag: &str, path: &Path) -> Result<(), Problem> {
    match std::fs::metadata(path) {
        Ok(meta) if !meta.is_file() => Err(Problem::bad_input(
            flag,
            format!(
                "{} is {}, not a regular file; name a file to read",
                path.display(),
                dragon_io::atomic::kind_of(&meta.file_type())
            ),
        )),
        _ => Ok(()),
    }
}

/// The configuration and output settings of one run.
#[derive(Clone, Debug)]
pub struct Context {
    /// The validated configuration, flags applied.
    pub config: Config,
    /// `--json` was given.
    pub json: bool,
    /// Output directory.
    pub out_dir: PathBuf,
}

impl Context {
    /// Read the configuration of `sources`, let `flags` write into it (`--pitch` and
    /// `--head-speed` in the section `motion`), and validate it once.
    pub fn build(
        sources: &Sources,
        motion: MotionKeys,
        flags: impl FnOnce(&mut Settings),
    ) -> Result<Self, Problem> {
        let layers = sources.layers()?;
        let mut settings = Settings {
            config: layers.config()?,
            motion,
            written: Vec::new(),
        };
        flags(&mut settings);
        settings.config.validate()?;
        check_output_dir("--out", &sources.out)?;
        if let Some(line) = taken_line(sources, &layers, &settings.written) {
            *route_note() = Some(line);
        }
        Ok(Self {
            config: settings.config,
            json: sources.json,
            out_dir: sources.out.clone(),
        })
    }
}

/// The run's context built from a subcommand's flags: [`Context::build`] from the sources of a
/// [`FlagSet`], with its groups' keys and the subcommand's own written in.
pub trait FlagContext: FlagSet + Sized {
    /// The run's context: the configuration read, these flags and the subcommand's own
    /// (`own`) written into it, then validated once.
    fn context(&self, own: &dyn FlagGroup) -> Result<Context, Problem> {
        self.context_for(Self::MOTION, own)
    }

    /// [`Self::context`] with `--pitch` and `--head-speed` in the section `motion` (a map
    /// asks the question of its answer kind).
    fn context_for(&self, motion: MotionKeys, own: &dyn FlagGroup) -> Result<Context, Problem> {
        Context::build(&sources_of(self), motion, |settings| {
            self.apply(settings);
            own.apply(settings);
        })
    }
}

impl<T: FlagSet> FlagContext for T {}

/// The line naming what `--route FILE` gave, held until the input is accepted: a run refused
/// later (a route the chain cannot follow, a table too large) says only why, on one line.
static ROUTE_NOTE: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

fn route_note() -> std::sync::MutexGuard<'static, Option<String>> {
    ROUTE_NOTE
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// The input is accepted (the run succeeded, or the server listens): say on stderr what
/// `--route FILE` gave, once.
pub fn tell_what_the_route_gave() {
    if let Some(line) = route_note().take() {
        emit_err(&line);
    }
}

/// The stderr line naming what `--route FILE` gave (`dragon: from routes/parade.toml:
/// dragon.benches = 50, [route] (5 segments)`), a key a flag overrides marked so; `None`
/// without `--route`.
fn taken_line(
    sources: &Sources,
    layers: &Layers,
    written: &[(&'static str, &'static str)],
) -> Option<String> {
    let path = sources.route.as_ref()?;
    let named: Vec<String> = layers
        .taken
        .iter()
        .map(|t| match written.iter().find(|(key, _)| *key == t.key) {
            Some((_, flag)) => format!("{t} (overridden by {flag})"),
            None => t.to_string(),
        })
        .collect();
    Some(format!(
        "dragon: from {}: {}",
        path.display(),
        named.join(", ")
    ))
}

impl Context {
    /// The dragon of the configuration.
    pub fn dragon(&self) -> Result<Dragon, Problem> {
        Ok(self.config.dragon()?)
    }

    /// Path of a result file in the output directory.
    pub fn out_path(&self, name: &str) -> PathBuf {
        self.out_dir.join(name)
    }

    /// Write a result file atomically.
    pub fn write(&self, path: &Path, bytes: &[u8]) -> Result<(), Problem> {
        dragon_io::write_atomic(path, bytes)
            .map_err(|e| Problem::failure(format!("cannot write {}: {e}", path.display())))
    }
}

/// Refuse an output directory flag whose path cannot become a directory: it names a file
/// (or a pipe, a device), a symbolic link to nothing, or lies under a file. Checked before any
/// work, so that such a path is bad input (exit 2) and not a failure to create it after the
/// work is done. Anything the walk cannot tell (a directory it may not read) is left to the
/// writer.
pub fn check_output_dir(flag: &str, path: &Path) -> Result<(), Problem> {
    const MUST: &str = "name a directory or a path where one can be made";
    let shown = |p: &Path| {
        if p.as_os_str().is_empty() {
            ".".to_string()
        } else {
            p.display().to_string()
        }
    };
    for at in path.ancestors() {
        let probe = if at.as_os_str().is_empty() {
            Path::new(".")
        } else {
            at
        };
        let what = match std::fs::metadata(probe) {
            Ok(meta) if meta.is_dir() => return Ok(()),
            Ok(meta) if meta.is_file() => "a file",
            Ok(meta) => dragon_io::atomic::kind_of(&meta.file_type()),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                if std::fs::symlink_metadata(probe).is_ok() {
                    "a symbolic link to nothing"
                } else {
                    continue;
                }
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotADirectory => continue,
            Err(_) => return Ok(()),
        };
        let reason = if at == path {
            format!("{} is {what}, not a directory; {MUST}", shown(path))
        } else {
            format!(
                "{} lies under {}, which is {what}, not a directory; {MUST}",
                shown(path),
                shown(at)
            )
        };
        return Err(Problem::bad_input(flag, reason));
    }
    Ok(())
}

/// Refuse an output file flag whose path names anything but a regular file or nothing yet:
/// the file is replaced by a rename, which would put a CSV in place of a device, a directory
/// or the link `/dev/stdout`.
pub fn check_output_file(flag: &str, path: &Path) -> Result<(), Problem> {
    match std::fs::symlink_metadata(path) {
        Ok(meta) if meta.file_type().is_file() => Ok(()),
        Ok(meta) => Err(Problem::bad_input(
            flag,
            format!(
                "{} is {}, not a regular file; name a new file or a regular one to replace",
                path.display(),
                dragon_io::atomic::kind_of(&meta.file_type())
            ),
        )),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(Problem::bad_input(
            flag,
            format!("cannot use {}: {e}", path.display()),
        )),
    }
}

/// Progress of long work on stderr. On a terminal: a spinner with the steps done and the
/// time so far. Otherwise (a log, a pipe): a line at each tenth of the steps once a second has
/// passed, and a line every [`HEARTBEAT`] while nothing else was said, so that a long run is
/// never silent. No time left is promised: the steps of a question (its stages, the pitches of
/// a scan) differ in cost by orders of magnitude, so a count of them cannot foretell the rest.
pub struct Progress {
    bar: Option<indicatif::ProgressBar>,
    state: std::sync::Arc<ProgressState>,
    ticker: Option<std::thread::JoinHandle<()>>,
}

/// Set while questions run side by side (`dragon solve`): no spinner is drawn on a terminal.
static SIDE_BY_SIDE: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// The questions from now on run side by side, and the caller says what runs: no question
/// draws its own spinner on a terminal (a log still hears each one's heartbeat).
pub fn questions_side_by_side() {
    SIDE_BY_SIDE.store(true, std::sync::atomic::Ordering::Relaxed);
}

/// A log hears from a long run at least this often, unless `DRAGON_PROGRESS_EVERY_S` says
/// otherwise (a positive number of seconds).
const HEARTBEAT: std::time::Duration = std::time::Duration::from_secs(10);

fn heartbeat_period() -> std::time::Duration {
    std::env::var("DRAGON_PROGRESS_EVERY_S")
        .ok()
        .and_then(|v| v.trim().parse::<f64>().ok())
        .filter(|s| s.is_finite() && *s > 0.0)
        .and_then(|s| std::time::Duration::try_from_secs_f64(s).ok())
        .unwrap_or(HEARTBEAT)
}

struct ProgressState {
    /// Who is working: the command (`perform`).
    who: &'static str,
    /// The steps' name (`pitches`); empty when the work is not counted in steps.
    what: &'static str,
    len: u64,
    done: std::sync::atomic::AtomicU64,
    started: std::time::Instant,
    /// When a line was last written, in milliseconds from `started`.
    said_ms: std::sync::atomic::AtomicU64,
    /// Set when the work is over; the ticker waits on `wake`.
    over: std::sync::Mutex<bool>,
    wake: std::sync::Condvar,
}

impl ProgressState {
    fn line(&self, done: u64) -> String {
        let elapsed = self.started.elapsed().as_secs_f64();
        let counted = if self.len == 0 && self.what.is_empty() {
            "working".to_string()
        } else if self.len == 0 {
            // Counted, with no total known beforehand (the trials of a fit).
            format!("{done} {} done", self.what)
        } else {
            format!("{done}/{} {} done", self.len, self.what)
        };
        format!("dragon: {}: {counted}, {elapsed:.0} s so far", self.who)
    }

    fn say(&self, done: u64) {
        let ms = self.started.elapsed().as_millis() as u64;
        self.said_ms.store(ms, std::sync::atomic::Ordering::Relaxed);
        emit_err(&self.line(done));
    }
}

impl dragon_answers::Progress for Progress {
    fn step(&self) {
        self.inc();
    }
}

impl Progress {
    /// Progress of `who`'s work over `len` steps called `what`; `len` 0 for work that is not
    /// counted in steps, or, with a `what`, counted with no total known beforehand.
    pub fn new(who: &'static str, len: u64, what: &'static str) -> Self {
        use std::io::IsTerminal as _;
        let state = std::sync::Arc::new(ProgressState {
            who,
            what,
            len,
            done: std::sync::atomic::AtomicU64::new(0),
            started: std::time::Instant::now(),
            said_ms: std::sync::atomic::AtomicU64::new(0),
            over: std::sync::Mutex::new(false),
            wake: std::sync::Condvar::new(),
        });
        if std::io::stderr().is_terminal() {
            // Several questions side by side would draw their spinners over one another.
            if SIDE_BY_SIDE.load(std::sync::atomic::Ordering::Relaxed) {
                return Self {
                    bar: None,
                    state,
                    ticker: None,
                };
            }
            let template = if len == 0 && what.is_empty() {
                "{spinner} {prefix}: working, {elapsed}"
            } else if len == 0 {
                "{spinner} {prefix}: {pos} {msg} done, {elapsed}"
            } else {
                "{spinner} {prefix}: {pos}/{len} {msg} done, {elapsed}"
            };
            let mut bar = indicatif::ProgressBar::new(len)
                .with_prefix(who)
                .with_message(what);
            if let Ok(style) = indicatif::ProgressStyle::with_template(template) {
                bar = bar.with_style(style);
            }
            bar.enable_steady_tick(std::time::Duration::from_millis(200));
            return Self {
                bar: Some(bar),
                state,
                ticker: None,
            };
        }
        let ticker = {
            let state = std::sync::Arc::clone(&state);
            std::thread::Builder::new()
                .name("progress".into())
                .spawn(move || heartbeat(&state))
                .ok()
        };
        Self {
            bar: None,
            state,
            ticker,
        }
    }

    /// One more step done (from any thread).
    pub fn inc(&self) {
        let state = &self.state;
        let done = state
            .done
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed)
            + 1;
        if let Some(bar) = &self.bar {
            bar.inc(1);
            return;
        }
        let tenth = (state.len / 10).max(1);
        // Quick runs stay quiet; anything past a second says how far it is.
        if done.is_multiple_of(tenth) && done < state.len && state.started.elapsed().as_secs() >= 1
        {
            state.say(done);
        }
    }

    /// Done: clear the bar, stop the heartbeat.
    pub fn finish(mut self) {
        self.stop();
    }

    fn stop(&mut self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
        if let Ok(mut over) = self.state.over.lock() {
            *over = true;
        }
        self.state.wake.notify_all();
        if let Some(ticker) = self.ticker.take() {
            let _ = ticker.join();
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.stop();
    }
}

/// Say where the work is whenever the heartbeat's period has passed with nothing said.
fn heartbeat(state: &ProgressState) {
    let period = heartbeat_period();
    let Ok(mut over) = state.over.lock() else {
        return;
    };
    while !*over {
        let since_ms = (state.started.elapsed().as_millis() as u64)
            .saturating_sub(state.said_ms.load(std::sync::atomic::Ordering::Relaxed));
        let wait = period.saturating_sub(std::time::Duration::from_millis(since_ms));
        if wait.is_zero() {
            state.say(state.done.load(std::sync::atomic::Ordering::Relaxed));
            continue;
        }
        over = match state.wake.wait_timeout(over, wait) {
            Ok((guard, _)) => guard,
            Err(_) => return,
        };
    }
}

/// Ask `question` of `config` with its progress on stderr: its steps if it counts them,
/// otherwise a heartbeat while it works.
pub fn ask<Q: Question>(question: &Q, config: &dragon_io::Config) -> Result<Q::Answer, Problem> {
    let (len, what) = question.steps().unwrap_or((0, ""));
    let progress = Progress::new(Q::NAME, len, what);
    let answer = question.solve(config, &progress);
    progress.finish();
    answer
}

/// Set by an interrupt in a command that stops by itself ([`stop_gracefully`]).
static STOP_ASKED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Whether the running command stops by itself on an interrupt.
static GRACEFUL: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Handle Ctrl-C and SIGTERM for the whole process: a command that asked to stop by itself
/// ([`stop_gracefully`]) is told so; any other run removes its temporaries and the files it
/// finished (an interrupted run leaves no partial set of results) and exits with 130.
pub fn catch_interrupts() {
    use std::sync::atomic::Ordering;
    let installed = ctrlc::set_handler(|| {
        if GRACEFUL.load(Ordering::SeqCst) {
            STOP_ASKED.store(true, Ordering::SeqCst);
            return;
        }
        let removed = dragon_io::atomic::remove_this_run();
        emit_err(&format!(
            "dragon: interrupted; no temporary left, {removed} finished file{} of this run removed",
            if removed == 1 { "" } else { "s" }
        ));
        std::process::exit(130);
    });
    if let Err(e) = installed {
        emit_err(&format!("dragon: warning: cannot handle interrupts: {e}"));
    }
}

/// This command stops by itself on an interrupt (a map writes what it has, the server
/// closes): the flag it polls, set by Ctrl-C or SIGTERM.
pub fn stop_gracefully() -> &'static std::sync::atomic::AtomicBool {
    GRACEFUL.store(true, std::sync::atomic::Ordering::SeqCst);
    dragon_io::atomic::keep_finished();
    &STOP_ASKED
}

/// Write `text` to stdout; a reader that went away (a closed pipe) is not an error.
pub fn emit(text: &str) {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(text.as_bytes()).and_then(|()| out.flush())
        && e.kind() != std::io::ErrorKind::BrokenPipe
    {
        let _ = STDOUT_FAILURE.set(e.to_string());
    }
}

/// The first failure to write stdout (other than a reader going away), reported by `main`
/// as exit code 1 once the command is done.
pub static STDOUT_FAILURE: std::sync::OnceLock<String> = std::sync::OnceLock::new();

/// Write a line to stderr; if stderr itself cannot be written there is nobody to tell.
pub fn emit_err(text: &str) {
    use std::io::Write as _;
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{text}");
}

/// Print a JSON document on stdout.
pub fn print_json(value: &serde_json::Value) -> Result<(), Problem> {
    let text = serde_json::to_string_pretty(value).map_err(|e| Problem::failure(e.to_string()))?;
    emit(&text);
    emit("\n");
    Ok(())
}

/// Tell an answer and the files written for it: its JSON document with `files` under
/// `--json`, else its text report and a "wrote" line per file.
pub fn tell<A: serde::Serialize + Report>(
    ctx: &Context,
    answer: &A,
    files: &[PathBuf],
) -> Result<(), Problem> {
    if ctx.json {
        let mut doc = dragon_answers::document(answer)?;
        doc["files"] = serde_json::json!(files);
        return print_json(&doc);
    }
    emit(&with_files(answer.report(Form::Text), files));
    Ok(())
}

/// A report followed by the files it wrote, one "wrote" line each: a blank line after the
/// report, none between the files.
pub fn with_files(mut text: String, files: &[PathBuf]) -> String {
    if !files.is_empty() {
        text.push('\n');
    }
    for f in files {
        text.push_str(&format!("wrote {}\n", f.display()));
    }
    text
}

/// One question's share of `dragon solve`: its Markdown section and the files it wrote.
#[derive(Clone, Debug, Default)]
pub struct Part {
    /// Section title.
    pub title: String,
    /// Markdown body.
    pub markdown: String,
    /// Files written.
    pub files: Vec<PathBuf>,
    /// The answer in one line, for the compact summary.
    pub headline: String,
}

impl Part {
    /// The part of an answer: its title, headline and Markdown report.
    pub fn of(answer: &impl Report, files: Vec<PathBuf>) -> Self {
        Self {
            title: answer.title(),
            markdown: answer.report(Form::Markdown),
            headline: answer.headline(),
            files,
        }
    }
}
