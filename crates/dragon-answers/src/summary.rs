//! The paper's summary of a state table: the head, body handles 1, 51, 101, 151 and 201 and
//! the tail's rear handle, each at a few evenly spread times, as JSON rows and as a table.

use dragon_core::{Dragon, StateTable};
use serde::Serialize;

use crate::report::Form;
use crate::tables::render_rows;

/// Indices of `count` evenly spread columns of a table of `n` columns, ends included.
pub fn spread_columns(n: usize, count: usize) -> Vec<usize> {
    if n == 0 {
        return Vec::new();
    }
    let count = count.min(n).max(1);
    if count == 1 {
        return vec![0];
    }
    let mut v: Vec<usize> = (0..count)
        .map(|k| (k * (n - 1) + (count - 1) / 2) / (count - 1))
        .collect();
    v.dedup();
    v
}

#[derive(Serialize)]
struct HandleState {
    time_s: f64,
    x_m: f64,
    y_m: f64,
    speed_m_s: f64,
}

/// One summary handle (head, body handles 1, 51, 101, 151, 201, the tail's rear) over the
/// summary columns.
#[derive(Serialize)]
pub struct SummaryHandle {
    handle: usize,
    name: String,
    states: Vec<HandleState>,
}

/// The paper's summary handles at the chosen columns of a table.
pub fn summary(table: &StateTable, dragon: &Dragon, columns: &[usize]) -> Vec<SummaryHandle> {
    dragon
        .summary_handles()
        .iter()
        .map(|&h| SummaryHandle {
            handle: h,
            name: dragon.handle_name(h),
            states: columns
                .iter()
                .map(|&c| {
                    let p = table.position(c, h);
                    HandleState {
                        time_s: table.times_s[c],
                        x_m: p.x,
                        y_m: p.y,
                        speed_m_s: table.speed_m_s(c, h),
                    }
                })
                .collect(),
        })
        .collect()
}

/// The paper's summary table: for each chosen handle, x, y and speed at the chosen columns.
pub fn summary_table(
    table: &StateTable,
    dragon: &Dragon,
    columns: &[usize],
    handles: &[usize],
    form: Form,
) -> String {
    let mut head = vec!["handle".to_string(), String::new()];
    head.extend(
        columns
            .iter()
            .map(|&c| dragon_io::labels::time_header(table.times_s[c])),
    );
    let mut rows = vec![head];
    for &h in handles {
        let name = format!("{} ({})", dragon.handle_name_en(h), dragon.handle_name(h));
        for (what, unit) in [("x", "m"), ("y", "m"), ("speed", "m/s")] {
            let mut row = vec![
                if what == "x" {
                    name.clone()
                } else {
                    String::new()
                },
                format!("{what} ({unit})"),
            ];
            for &c in columns {
                let v = match what {
                    "x" => table.position(c, h).x,
                    "y" => table.position(c, h).y,
                    _ => table.speed_m_s(c, h),
                };
                row.push(format!("{:.6}", dragon_io::labels::round6(v)));
            }
            rows.push(row);
        }
    }
    render_rows(&rows, form)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_columns_hit_the_paper_times() {
        assert_eq!(spread_columns(301, 6), vec![0, 60, 120, 180, 240, 300]);
        assert_eq!(spread_columns(201, 5), vec![0, 50, 100, 150, 200]);
        assert_eq!(spread_columns(3, 6), vec![0, 1, 2]);
        assert_eq!(spread_columns(1, 6), vec![0]);
    }
}
