//! The official result workbooks: result1/result4 (sheets 位置 and 速度, one column per time)
//! and result2 (Sheet1, one row per handle). Values are rounded to 6 decimals before writing.

use dragon_core::{DVec2, Dragon, StateTable};
use rust_xlsxwriter::{Format, Workbook, XlsxError};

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

/// The result1 / result4 workbook for a state table, as bytes.
pub fn state_table_workbook(table: &StateTable, dragon: &Dragon) -> Result<Vec<u8>, XlsxError> {
    all_finite(
        table
            .positions
            .iter()
            .flat_map(|p| [p.x, p.y])
            .chain(table.speeds_m_s.iter().copied()),
    )?;
    let mut workbook = Workbook::new();
    let fmt = number_format();
    let headers: Vec<String> = table.times_s.iter().map(|&t| time_header(t)).collect();

    let sheet = workbook.add_worksheet().set_name("位置")?;
    sheet.set_column_width(0, 16)?;
    for (j, h) in headers.iter().enumerate() {
        sheet.write_string(0, 1 + j as u16, h)?;
    }
    for (i, label) in position_labels(dragon).iter().enumerate() {
        sheet.write_string(1 + i as u32, 0, label)?;
    }
    // One column format instead of a format per cell: the cells adopt it, and no format is
    // hashed for each of the 135,000 numbers.
    for t in 0..table.times_s.len() {
        sheet.set_column_format(1 + t as u16, &fmt)?;
    }
    for t in 0..table.times_s.len() {
        let col = 1 + t as u16;
        for h in 0..table.handles {
            let p = table.position(t, h);
            let row = 1 + 2 * h as u32;
            sheet.write_number(row, col, round6(p.x))?;
            sheet.write_number(row + 1, col, round6(p.y))?;
        }
    }

    let sheet = workbook.add_worksheet().set_name("速度")?;
    sheet.set_column_width(0, 16)?;
    for (j, h) in headers.iter().enumerate() {
        sheet.write_string(0, 1 + j as u16, h)?;
    }
    for (i, label) in speed_labels(dragon).iter().enumerate() {
        sheet.write_string(1 + i as u32, 0, label)?;
    }
    for t in 0..table.times_s.len() {
        sheet.set_column_format(1 + t as u16, &fmt)?;
    }
    for t in 0..table.times_s.len() {
        for h in 0..table.handles {
            sheet.write_number(1 + h as u32, 1 + t as u16, round6(table.speed_m_s(t, h)))?;
        }
    }
    workbook.save_to_buffer()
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
