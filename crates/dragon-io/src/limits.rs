//! The documented limits on input: what a configuration may ask for before any work starts.
//! Each comes from what can be written (Excel's sheet size) or from what finishes in
//! reasonable time on a small machine; past a limit the input is refused with the key, the
//! limit and the estimate, never run for minutes or hours. The checks of the work and memory
//! budgets (a table's size, an animation's frames, a contact search's and a shortest-turn
//! search's work) are here beside their limits.

use dragon_core::CoilIn;
use dragon_core::solve::turnaround::Turnaround;

use crate::error::{ConfigError, bad, finite};
pub use crate::numbers::{readable_numbers, round_trip, short, short_count};

/// Largest configuration file read, in bytes.
pub const MAX_CONFIG_BYTES: u64 = 1 << 20;

/// Largest map CSV read back by `--resume` and `--merge`, in bytes: a million points (the
/// most a map has) at 256 bytes a row.
pub const MAX_MAP_CSV_BYTES: u64 = 256 << 20;

/// Largest map sidecar (`map.json`) read back, in bytes: the map's description, its
/// configuration and its runs.
pub const MAX_MAP_SIDECAR_BYTES: u64 = 16 << 20;

/// Most benches in a dragon.
pub const MAX_BENCHES: i64 = 10_000;

/// Columns of an Excel sheet (A holds the labels, so a table has one fewer time).
pub const XLSX_MAX_COLUMNS: f64 = 16_384.0;

/// Rows of an Excel sheet.
pub const XLSX_MAX_ROWS: f64 = 1_048_576.0;

/// Most cells (positions and speeds) one result workbook may hold.
pub const MAX_TABLE_CELLS: f64 = 2e7;

/// Memory a result table needs per cell while it is computed and written (the state table,
/// the workbook's cell store, the CSV twin), in bytes. Measured as peak resident memory over
/// cells of `dragon coil --step 0.46` (2026-12-21): 171 with 3,000 benches (1.0 GB for
/// 5.9e6 cells), 178 with 1,000.
pub const TABLE_BYTES_PER_CELL: f64 = 175.0;

/// Most memory a result table may need, in bytes.
pub const MAX_TABLE_BYTES: f64 = 1024.0 * 1024.0 * 1024.0;

/// Most points of a separation trace or a pitch scan.
pub const MAX_SAMPLES: f64 = 1e6;

/// Most frames of an animation (about half a minute of drawing on two cores).
pub const MAX_FRAMES: f64 = 5_000.0;

/// Smallest and largest side of an animation frame, in pixels: the frame's title, clock and
/// scale bar need 160.
pub const MIN_FRAME_PX: i64 = 160;

/// Largest side of an animation frame, in pixels.
pub const MAX_FRAME_PX: i64 = 4096;

/// Largest pitch, turnaround radius and board length, in metres: beyond a stadium, where
/// the solvers' work grows with the size.
pub const MAX_LENGTH_M: f64 = 1_000.0;

/// Most segments of a route (a route is a plan people walk, not a trace).
pub const MAX_SEGMENTS: usize = 1_000;

/// Farthest a route's start or spiral centre may lie from the origin, in metres. Positions
/// are f64: at 10 km one unit in the last place is 2e-12 m, the size of the solvers' own
/// tolerances (1e-12 m on a handle's place), and far beyond it answers drift. Measured at the
/// limit (2026-12-21): the parade route started at [1e4, 1e4] gives the head-speed limit of
/// the origin's to 2e-13 relative. A route far away is described relative to a nearby origin.
pub const MAX_COORDINATE_M: f64 = 1e4;

/// The smallest arc a dragon can follow, as a fraction of its shortest handle spacing: a
/// bench spans a far smaller arc as a chord across a point, so the route is refused as one
/// the chain cannot follow.
pub const MIN_ARC_FRACTION_OF_BENCH: f64 = 0.01;

/// Slowest and fastest head speed, m/s.
pub const HEAD_SPEED_RANGE_M_S: (f64, f64) = (1e-3, 1e3);

/// Most turns of spiral between the head's start and the centre.
pub const MAX_START_TURN: f64 = 1e4;

/// Smallest and largest arc radius ratio.
pub const RATIO_RANGE: (f64, f64) = (1e-3, 1e3);

/// Shortest and longest `--point-timeout` of a map, in seconds (a millisecond to a week):
/// beyond a week no clock deadline can be kept, and a deadline past the clock's range would
/// not be a deadline at all.
pub const POINT_TIMEOUT_RANGE_S: (f64, f64) = (1e-3, 604_800.0);

/// Most work (head travel × handles, [`dragon_core::solve::work`]) of one analysis of a
/// route: perform, floor plan, speed limit on a route, tempo, animation. Measured on this
/// code (2026-12-21, load average 10 on two cores, `dragon perform`): the contest route,
/// about 3.1e5 handle-metres, 2.3 s of CPU; with 1,000 benches, 2.7e6, 18 s: about 1.4e5
/// handle-metres a CPU second, so this is about two minutes.
pub const MAX_PERFORM_HANDLE_M: f64 = 1.5e7;

/// Most work of the contact searches of questions 2 and 3 (one collide, or every pitch of a
/// pitch search or scan, each walked from the start to the centre). Measured on this code
/// (2026-12-21, load average 10 on two cores): a scan of 11 feasible pitches of the contest
/// dragon, 1e6 handle-metres, took 0.32 s of CPU; with 1,001 handles, 4.5e6, 3.5 s. At the
/// densest, about 1e6 handle-metres a CPU second: this is two minutes on two cores.
pub const MAX_SEARCH_HANDLE_M: f64 = 2e8;

/// Longest way in of one contact search, in metres of head travel: the walk takes about three
/// steps a metre on a dense coil (measured: 5 million steps, its step limit, at 1.7e6 m on
/// the 1,000-turn spiral), so this stays well inside the step limit.
pub const MAX_SEARCH_TRAVEL_M: f64 = 5e5;

/// Most work of one passage of the shortest-turn search (`turn --shortest`, `max-speed
/// --shortest`), which runs a few dozen. Measured (2026-12-21, load average 10):
/// `turn --shortest` with 500 benches, 4.1e5 handle-metres a passage, took 3.6 s of CPU; this
/// is about two minutes.
pub const MAX_PASSAGE_HANDLE_M: f64 = 1.4e7;

/// Handle-metres of a contact search (questions 2 and 3) a CPU second, for telling a long run
/// how long it will take: the slower of the two measurements above (1,001 handles, 4.5e6 in
/// 3.5 s).
pub const SEARCH_HANDLE_M_PER_CPU_S: f64 = 1.3e6;

/// Handle-metres of a route's analysis (perform, the speed scans) a CPU second, from the
/// measurements of [`MAX_PERFORM_HANDLE_M`].
pub const PERFORM_HANDLE_M_PER_CPU_S: f64 = 1.4e5;

/// CPU seconds of a whole shortest-turn search per handle-metre of one passage, from the
/// measurement of [`MAX_PASSAGE_HANDLE_M`] (3.6 s for 4.1e5).
pub const SHORTEST_CPU_S_PER_PASSAGE_HANDLE_M: f64 = 3.6 / 4.1e5;

/// Pitches of the default question-3 search's grid (from one board width to four, in
/// thirtieths of it), for telling whether a scan's size is what makes it large.
pub const SEARCH_PITCHES: f64 = 90.0;

/// The head's travel over the contest route's default span, for telling which factor makes
/// an analysis too large: the way or the dragon.
pub const CONTEST_TRAVEL_M: f64 = 600.0;

/// The columns of a table from `from` to `to` every `step`, refused past what a result
/// workbook can hold: Excel's columns, and [`MAX_TABLE_CELLS`] cells for `handles` handles.
pub fn table_columns(
    key: &'static str,
    from: f64,
    to: f64,
    step: f64,
    handles: f64,
) -> Result<f64, ConfigError> {
    let columns = ((to - from) / step).floor() + 1.0;
    if columns + 1.0 > XLSX_MAX_COLUMNS {
        return Err(bad(
            key,
            format!(
                "gives {} table columns; a result sheet holds at most {} (raise the step or shorten the range)",
                short(columns),
                XLSX_MAX_COLUMNS - 1.0
            ),
        ));
    }
    let cells = columns * handles * 3.0;
    if cells > MAX_TABLE_CELLS {
        return Err(bad(
            key,
            format!(
                "gives {} cells for {} handles; at most {} are written (raise the step)",
                short(cells),
                handles,
                short(MAX_TABLE_CELLS)
            ),
        ));
    }
    Ok(columns)
}

/// Bytes in a mebibyte, for messages.
const MIB: f64 = 1024.0 * 1024.0;

/// The workbook of `handles` handles from `from_s` to `to_s` every `step_s` (x, y and speed
/// for each), within [`MAX_TABLE_BYTES`] of memory or refused naming `step_key`.
pub fn check_workbook_memory(
    step_key: &'static str,
    from_s: f64,
    to_s: f64,
    step_s: f64,
    handles: f64,
) -> Result<(), ConfigError> {
    let cells = (((to_s - from_s) / step_s).floor() + 1.0) * handles * 3.0;
    let bytes = cells * TABLE_BYTES_PER_CELL;
    if bytes > MAX_TABLE_BYTES {
        return Err(bad(
            step_key,
            format!(
                "gives {} cells for {} handles, about {} MiB of memory to build the workbook; at most {} MiB (raise the step)",
                short(cells),
                handles,
                (bytes / MIB).ceil(),
                MAX_TABLE_BYTES / MIB
            ),
        ));
    }
    Ok(())
}

/// Check an animation's range and its frame count at `fps` frames per second and `speedup`
/// (past [`MAX_FRAMES`] it is refused), naming the `[animate]` key; the number of frames.
pub fn check_animation(
    fps: f64,
    speedup: f64,
    from_s: f64,
    to_s: f64,
) -> Result<usize, ConfigError> {
    finite("animate.from_s", from_s)?;
    finite("animate.to_s", to_s)?;
    if to_s <= from_s {
        return Err(bad(
            "animate.to_s",
            format!(
                "must be after animate.from_s ({} ≤ {})",
                short(to_s),
                short(from_s)
            ),
        ));
    }
    let frames = (to_s - from_s) * fps / speedup;
    if frames > MAX_FRAMES {
        return Err(bad(
            "animate.speedup",
            format!(
                "{} s at {} frames per second and speedup {} gives {} frames; at most {} are drawn (raise animate.speedup or lower animate.fps)",
                short(to_s - from_s),
                short(fps),
                short(speedup),
                short(frames.ceil()),
                MAX_FRAMES
            ),
        ));
    }
    Ok(frames.ceil() as usize + 1)
}

/// Refuse contact searches along the coil-in `coil` at each of `pitches` (one for question 2,
/// a pitch search's grid or a scan for question 3) whose estimated work passes
/// [`MAX_SEARCH_HANDLE_M`], naming the key that makes it large: the dragon, the way in
/// (start turn or pitch), or `pitches_key`, the flag or key that chose the pitches.
pub fn check_search_work(
    coil: &CoilIn,
    pitches: &[f64],
    pitches_key: &str,
) -> Result<(), ConfigError> {
    let works: Vec<_> = pitches
        .iter()
        .map(|&pitch_m| CoilIn { pitch_m, ..*coil }.work_estimate())
        .collect();
    let contest = CoilIn::CONTEST.work_estimate();
    if let Some(w) = works.iter().find(|w| w.head_travel_m > MAX_SEARCH_TRAVEL_M) {
        // The way is π·pitch·N²: name the factor that is further from the contest's.
        let turns = (coil.start_turn / CoilIn::CONTEST.start_turn).powi(2);
        let key = if turns * contest.head_travel_m >= w.head_travel_m / turns {
            "coil.start_turn"
        } else if pitches.len() == 1 {
            "coil.pitch_m"
        } else {
            pitches_key
        };
        return Err(bad(
            key,
            format!(
                "the head's way in is {} m, longer than the {} m a contact search walks",
                short_count(w.head_travel_m),
                short_count(MAX_SEARCH_TRAVEL_M)
            ),
        ));
    }
    let total: f64 = works.iter().map(|w| w.handle_m()).sum();
    if total <= MAX_SEARCH_HANDLE_M {
        return Ok(());
    }
    let travel_m = works.iter().map(|w| w.head_travel_m).sum::<f64>() / works.len() as f64;
    let factors = [
        (
            coil.dragon.handles() as f64 / contest.handles as f64,
            "dragon.benches",
        ),
        (
            (coil.start_turn / CoilIn::CONTEST.start_turn).powi(2),
            "coil.start_turn",
        ),
        (
            travel_m / contest.head_travel_m / (coil.start_turn / 16.0).powi(2),
            if pitches.len() == 1 {
                "coil.pitch_m"
            } else {
                pitches_key
            },
        ),
        (pitches.len() as f64 / SEARCH_PITCHES, pitches_key),
    ];
    let key = factors
        .iter()
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map_or(pitches_key, |f| f.1);
    Err(bad(
        key,
        format!(
            "the contact search needs about {} handle-metres ({} pitch{} × {} m of head travel × {} handles); at most {} are computed",
            short_count(total),
            pitches.len(),
            if pitches.len() == 1 { "" } else { "es" },
            short_count(travel_m),
            coil.dragon.handles(),
            short_count(MAX_SEARCH_HANDLE_M)
        ),
    ))
}

/// Refuse a shortest-turn search of `turnaround` whose passages are estimated past
/// [`MAX_PASSAGE_HANDLE_M`]: the passage grows with the dragon, so the key is
/// `dragon.benches`.
pub fn check_shortest_work(turnaround: &Turnaround) -> Result<(), ConfigError> {
    let work = turnaround
        .passage_work_estimate()
        .map_err(ConfigError::Invalid)?;
    if work.handle_m() <= MAX_PASSAGE_HANDLE_M {
        return Ok(());
    }
    Err(bad(
        "dragon.benches",
        format!(
            "the shortest-turn search needs about {} handle-metres a passage ({} m of head travel × {} handles); at most {} are computed",
            short_count(work.handle_m()),
            short_count(work.head_travel_m),
            work.handles,
            short_count(MAX_PASSAGE_HANDLE_M)
        ),
    ))
}
