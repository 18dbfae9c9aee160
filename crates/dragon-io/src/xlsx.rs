//! The official result workbooks: result1/result4 (sheets 位置 and 速度, one column per time)
//! and result2 (Sheet1, one row per handle). Values are rounded to 6 decimals before writing.
//! The large state tables go through this crate's own package writer ([`crate::package`]),
//! which deflates their sheets in pieces side by side; the small result2 through
//! rust_xlsxwriter.

use dragon_core::{DVec2, Dragon, StateTable};
use rust_xlsxwriter::{Format, Workbook, XlsxError};

use crate::package::{TableSheet, table_workbook};

use crate::labels::{
    SNAPSHOT_HEADERS, position_labels, round6, snapshot_labels, speed_labels, time_header,
};

fn number_format() -> Format {
    Format::new().set_num_format("0.000000")
}

/// Refuse a table with a value that is not a finite number: it would be written as text
/// ("NAN") where a number belongs.
fn all_finite(values: impl IntoIterator<Item = f64>) -> Result<(), XlsxError> {
    match values.into_iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(XlsxError::ParameterError(format!(
            "value {k} of the table is not a finite number; the input is outside what can be computed"
        ))),
    }
}

/// The deflate level of the result1 / result4 workbooks (1 fastest … 9 smallest).
pub const STATE_TABLE_ZIP_LEVEL: u8 = 1;

/// The result1 / result4 workbook for a state table, as bytes.
pub fn state_table_workbook(table: &StateTable, dragon: &Dragon) -> Result<Vec<u8>, XlsxError> {
    state_table_workbook_at(table, dragon, STATE_TABLE_ZIP_LEVEL)
}

/// [`state_table_workbook`] with another deflate level (1 to 9), for measuring the trade.
pub fn state_table_workbook_at(
    table: &StateTable,
    dragon: &Dragon,
    zip_level: u8,
) -> Result<Vec<u8>, XlsxError> {
    all_finite(
        table
            .positions
            .iter()
            .flat_map(|p| [p.x, p.y])
            .chain(table.speeds_m_s.iter().copied()),
    )?;
    let headers: Vec<String> = table.times_s.iter().map(|&t| time_header(t)).collect();
    let (position_rows, speed_rows) = (position_labels(dragon), speed_labels(dragon));
    let position = |row: usize, t: usize| {
        let p = table.position(t, row / 2);
        if row.is_multiple_of(2) { p.x } else { p.y }
    };
    let speed = |row: usize, t: usize| table.speed_m_s(t, row);
    // Level 1 takes half the time of the default level 6 for a file 1.5 times as large
    // (docs/performance.md has the measurements); the package writer deflates the sheets'
    // pieces side by side.
    table_workbook(
        &[
            TableSheet {
                name: "位置",
                label_width_chars: 16.0,
                headers: &headers,
                labels: &position_rows,
                value: &position,
            },
            TableSheet {
                name: "速度",
                label_width_chars: 16.0,
                headers: &headers,
                labels: &speed_rows,
                value: &speed,
            },
        ],
        zip_level,
    )
}

/// The result2 workbook: every handle's position and speed at one moment, as bytes.
pub fn snapshot_workbook(
    dragon: &Dragon,
    positions: &[DVec2],
    speeds_m_s: &[f64],
) -> Result<Vec<u8>, XlsxError> {
    all_finite(
        positions
            .iter()
            .flat_map(|p| [p.x, p.y])
            .chain(speeds_m_s.iter().copied()),
    )?;
    let mut workbook = Workbook::new();
    let fmt = number_format();
    let sheet = workbook.add_worksheet().set_name("Sheet1")?;
    sheet.set_column_width(0, 12)?;
    for (j, h) in SNAPSHOT_HEADERS.iter().enumerate() {
        sheet.write_string(0, 1 + j as u16, *h)?;
    }
    for (i, label) in snapshot_labels(dragon).iter().enumerate() {
        let row = 1 + i as u32;
        sheet.write_string(row, 0, label)?;
        sheet.write_number_with_format(row, 1, round6(positions[i].x), &fmt)?;
        sheet.write_number_with_format(row, 2, round6(positions[i].y), &fmt)?;
        sheet.write_number_with_format(row, 3, round6(speeds_m_s[i]), &fmt)?;
    }
    workbook.save_to_buffer()
}
