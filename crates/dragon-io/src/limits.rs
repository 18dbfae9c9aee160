//! The documented limits on input: what a configuration may ask for before any work starts.
//! Each comes from what can be written (Excel's sheet size) or from what finishes in
//! reasonable time on a small machine; past a limit the input is refused with the key, the
//! limit and the estimate, never run for minutes or hours.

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

/// A count for a message, two significant figures past ten million (`2.3e10`).
pub fn short_count(v: f64) -> String {
    if v.is_finite() && v.abs() >= 1e7 {
        format!("{v:.1e}")
    } else {
        format!("{v:.0}")
    }
}

/// A number for a message: short, whatever its size (no 300-digit echoes), and rounded where
/// it was computed. A value as written (`1000.0000001`, `0.55`) is given as it reads back;
/// one whose shortest exact form needs more than 12 significant digits is a computed one
/// (`1.6500000000000001`, `0.30000000000000004`), and the reader needs 6 of them.
pub fn short(v: f64) -> String {
    let v = if significant_digits(v) > 12 {
        format!("{v:.5e}").parse().unwrap_or(v)
    } else {
        v
    };
    if v != 0.0 && v.is_finite() && !(1e-4..1e7).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A number as a file writes it (`map.csv`, `stakes.csv`): the shortest text that reads back
/// as the same value, with an exponent from 1e16 up and under 1e-5 (`1e308`, `2.5e-7`, as
/// JSON writes them), never a run of hundreds of digits.
pub fn round_trip(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-5..1e16).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// How many significant digits the shortest exact form of `v` has (0 for 0 and non-finite).
fn significant_digits(v: f64) -> usize {
    if v == 0.0 || !v.is_finite() {
        return 0;
    }
    let text = format!("{:e}", v.abs());
    let mantissa = text.split('e').next().unwrap_or("");
    mantissa.chars().filter(char::is_ascii_digit).count()
}

/// `text` with every number longer than 17 characters (`1000…000` as Rust writes 1e300,
/// `0.000…0001`) written short, as [`short`] does: the last guard of a one-line message,
/// whichever layer wrote the number.
pub fn readable_numbers(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(start) = rest.find(|c: char| c.is_ascii_digit()) {
        let (before, from) = rest.split_at(start);
        out.push_str(before);
        let len = from
            .find(|c: char| !(c.is_ascii_digit() || c == '.'))
            .unwrap_or(from.len());
        let token = from[..len].trim_end_matches('.');
        match token.parse::<f64>() {
            Ok(v) if token.len() > 17 && v.is_finite() => out.push_str(&short(v)),
            Ok(_) if token.len() > 17 => out.push_str(&beyond_floats(token)),
            _ => out.push_str(token),
        }
        rest = &from[token.len()..];
    }
    out.push_str(rest);
    out
}

/// A run of digits too large for any float, written short from its digits: `1e400`,
/// `2.5e312`.
fn beyond_floats(token: &str) -> String {
    let whole = token
        .split('.')
        .next()
        .unwrap_or(token)
        .trim_start_matches('0');
    let exponent = whole.len().saturating_sub(1);
    let lead = whole.get(..1).unwrap_or("0");
    let rest = whole.get(1..4).unwrap_or("").trim_end_matches('0');
    if rest.is_empty() {
        format!("{lead}e{exponent}")
    } else {
        format!("{lead}.{rest}e{exponent}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_numbers_in_messages_are_written_short() {
        let huge = format!("{}", 1e300);
        assert!(huge.len() > 300);
        assert_eq!(
            readable_numbers(&format!("turn.to_s: got {huge} and -{huge}.")),
            "turn.to_s: got 1e300 and -1e300."
        );
        let tiny = format!("{}", 1e-300);
        assert_eq!(readable_numbers(&format!("x = {tiny} m")), "x = 1e-300 m");
        let beyond = format!("1{}", "0".repeat(400));
        assert_eq!(readable_numbers(&format!("got {beyond}")), "got 1e400");
        let beyond = format!("25{}", "0".repeat(311));
        assert_eq!(readable_numbers(&format!("got {beyond}.")), "got 2.5e312.");
        let kept = "segment[2] at 0.55 m, 16 turns, 2026-12-21, 3.141592653589793";
        assert_eq!(readable_numbers(kept), kept);
    }

    #[test]
    fn huge_and_tiny_numbers_stay_short() {
        assert_eq!(short(1e300), "1e300");
        assert_eq!(short(0.55), "0.55");
        assert_eq!(short(-2.5e-9), "-2.5e-9");
        assert_eq!(short(f64::NAN), "NaN");
    }

    #[test]
    fn computed_values_in_messages_are_rounded_and_typed_ones_kept() {
        assert_eq!(short(1.65 + 1e-16), "1.65");
        assert_eq!(short(0.1 + 0.2), "0.3");
        assert_eq!(short(2.0 / 3.0), "0.666667");
        assert_eq!(short(1e300 / 3.0), "3.33333e299");
        assert_eq!(short(1000.0000001), "1000.0000001");
        assert_eq!(short(0.123456789012), "0.123456789012");
    }

    #[test]
    fn numbers_in_files_read_back_exactly_in_few_characters() {
        for v in [
            1e308,
            -1e308,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            1.6500000000000001,
            0.1,
            2.5e-7,
            123456789.125,
            1e15,
            0.0,
            -0.0,
        ] {
            let text = round_trip(v);
            assert_eq!(
                text.parse::<f64>().unwrap().to_bits(),
                v.to_bits(),
                "{text}"
            );
            assert!(text.len() <= 24, "{text}");
        }
        assert_eq!(round_trip(1e308), "1e308");
        assert_eq!(round_trip(4.25), "4.25");
        assert_eq!(round_trip(3.0), "3");
        assert_eq!(round_trip(1e-7), "1e-7");
    }
}
