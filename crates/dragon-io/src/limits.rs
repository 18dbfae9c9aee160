//! The documented limits on input: what a configuration may ask for before any work starts.
//! Each comes from what can be written (Excel's sheet size) or from what finishes in
//! reasonable time on a small machine; past a limit the input is refused with the key, the
//! limit and the estimate, never run for minutes or hours.

/// Largest configuration file read, in bytes.
pub const MAX_CONFIG_BYTES: u64 = 1 << 20;

/// Most benches in a dragon.
pub const MAX_BENCHES: i64 = 10_000;

/// Columns of an Excel sheet (A holds the labels, so a table has one fewer time).
pub const XLSX_MAX_COLUMNS: f64 = 16_384.0;

/// Rows of an Excel sheet.
pub const XLSX_MAX_ROWS: f64 = 1_048_576.0;

/// Most cells (positions and speeds) one result workbook may hold.
pub const MAX_TABLE_CELLS: f64 = 2e7;

/// Most points of a separation trace or a pitch scan.
pub const MAX_SAMPLES: f64 = 1e6;

/// Most frames of an animation (about half a minute of drawing on two cores).
pub const MAX_FRAMES: f64 = 5_000.0;

/// Largest pitch, turnaround radius and board length, in metres: beyond a stadium, where
/// the solvers' work grows with the size.
pub const MAX_LENGTH_M: f64 = 1_000.0;

/// Slowest and fastest head speed, m/s.
pub const HEAD_SPEED_RANGE_M_S: (f64, f64) = (1e-3, 1e3);

/// Most turns of spiral between the head's start and the centre.
pub const MAX_START_TURN: f64 = 1e4;

/// Smallest and largest arc radius ratio.
pub const RATIO_RANGE: (f64, f64) = (1e-3, 1e3);

/// A number for a message: short, whatever its size (no 300-digit echoes).
pub fn short(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e7).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_and_tiny_numbers_stay_short() {
        assert_eq!(short(1e300), "1e300");
        assert_eq!(short(0.55), "0.55");
        assert_eq!(short(-2.5e-9), "-2.5e-9");
        assert_eq!(short(f64::NAN), "NaN");
    }
}
