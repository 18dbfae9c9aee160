//! The question-1 workbook (result1.xlsx: 301 times × 224 handles, two sheets), built in
//! memory: the part of `dragon coil` that is not the table itself.
//!
//! `result1_workbook` is the package writer in use, at the level in use, on as many threads as
//! rayon has; `result1_workbook_level{3,6}` the same at other deflate levels;
//! `result1_workbook_one_thread` the same in a one-thread pool, so the gain of the pieces
//! deflated side by side can be read off; `result1_rust_xlsxwriter` the same workbook built
//! through rust_xlsxwriter as this crate did before (its packager deflates each sheet in one
//! stream), the reference the package writer is measured against.

use criterion::{Criterion, criterion_group, criterion_main};
use dragon_core::{CoilIn, Dragon, StateTable, coil_table};
use dragon_io::labels::{position_labels, round6, speed_labels, time_header};
use rust_xlsxwriter::{Format, Workbook, Worksheet};
use std::hint::black_box;

/// The workbook as rust_xlsxwriter builds it: both sheets filled side by side, one column
/// format per column, deflate level 1.
fn through_rust_xlsxwriter(table: &StateTable, dragon: &Dragon) -> Vec<u8> {
    let headers: Vec<String> = table.times_s.iter().map(|&t| time_header(t)).collect();
    let sheet = |name: &str, labels: &[String], value: &dyn Fn(usize, usize) -> f64| {
        let mut sheet = Worksheet::new();
        sheet.set_name(name).unwrap();
        sheet.set_column_width(0, 16).unwrap();
        let fmt = Format::new().set_num_format("0.000000");
        for (j, h) in headers.iter().enumerate() {
            sheet.write_string(0, 1 + j as u16, h).unwrap();
            sheet.set_column_format(1 + j as u16, &fmt).unwrap();
        }
        for (i, label) in labels.iter().enumerate() {
            sheet.write_string(1 + i as u32, 0, label).unwrap();
            for t in 0..headers.len() {
                sheet
                    .write_number(1 + i as u32, 1 + t as u16, round6(value(i, t)))
                    .unwrap();
            }
        }
        sheet
    };
    let (positions, speeds) = rayon::join(
        || {
            sheet("位置", &position_labels(dragon), &|row, t| {
                let p = table.position(t, row / 2);
                if row % 2 == 0 { p.x } else { p.y }
            })
        },
        || {
            sheet("速度", &speed_labels(dragon), &|row, t| {
                table.speed_m_s(t, row)
            })
        },
    );
    let mut workbook = Workbook::new();
    workbook.set_zip_compression_level(1);
    workbook.push_worksheet(positions);
    workbook.push_worksheet(speeds);
    workbook.save_to_buffer().unwrap()
}

fn result_one(c: &mut Criterion) {
    let setup = CoilIn::CONTEST;
    let table = coil_table(&setup, 300.0, 1.0).unwrap();
    c.bench_function("result1_workbook", |b| {
        b.iter(|| dragon_io::xlsx::state_table_workbook(black_box(&table), &setup.dragon).unwrap())
    });
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    c.bench_function("result1_workbook_one_thread", |b| {
        b.iter(|| {
            one_thread.install(|| {
                dragon_io::xlsx::state_table_workbook(black_box(&table), &setup.dragon).unwrap()
            })
        })
    });
    // The deflate level is the largest lever on this workbook's size; 1 is the one in use.
    for level in [3, 6] {
        c.bench_function(&format!("result1_workbook_level{level}"), |b| {
            b.iter(|| {
                dragon_io::xlsx::state_table_workbook_at(black_box(&table), &setup.dragon, level)
                    .unwrap()
            })
        });
    }
    c.bench_function("result1_rust_xlsxwriter", |b| {
        b.iter(|| through_rust_xlsxwriter(black_box(&table), &setup.dragon))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = result_one
}
criterion_main!(benches);
