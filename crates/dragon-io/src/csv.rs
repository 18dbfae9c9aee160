//! CSV versions of the result tables, laid out like the workbooks (first row the headers,
//! first column the labels), values rounded to 6 decimals; and the quoting of a text field,
//! which every CSV the toolkit writes shares.

use std::fmt::Write;

use dragon_core::{Dragon, StateTable};

use crate::labels::{position_labels, round6, speed_labels, time_header};

/// A text field as CSV writes it (RFC 4180): quoted, with its quotes doubled, when it holds
/// a comma, a quote or a line break; as it is otherwise.
pub fn csv_field(text: &str) -> std::borrow::Cow<'_, str> {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\"")).into()
    } else {
        text.into()
    }
}

fn header_row(table: &StateTable) -> String {
    let mut s = String::new();
    for &t in &table.times_s {
        s.push(',');
        s.push_str(&time_header(t));
    }
    s.push('\n');
    s
}

/// The 位置 table as CSV.
pub fn positions_csv(table: &StateTable, dragon: &Dragon) -> String {
    let mut s = header_row(table);
    for (i, label) in position_labels(dragon).iter().enumerate() {
        let (h, is_y) = (i / 2, i % 2 == 1);
        s.push_str(label);
        for t in 0..table.times_s.len() {
            let p = table.position(t, h);
            let _ = write!(s, ",{:.6}", round6(if is_y { p.y } else { p.x }));
        }
        s.push('\n');
    }
    s
}

/// The 速度 table as CSV.
pub fn speeds_csv(table: &StateTable, dragon: &Dragon) -> String {
    let mut s = header_row(table);
    for (h, label) in speed_labels(dragon).iter().enumerate() {
        s.push_str(label);
        for t in 0..table.times_s.len() {
            let _ = write!(s, ",{:.6}", round6(table.speed_m_s(t, h)));
        }
        s.push('\n');
    }
    s
}
