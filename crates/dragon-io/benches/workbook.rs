//! The question-1 workbook (result1.xlsx: 301 times × 224 handles, two sheets), built in
//! memory: the part of `dragon coil` that is not the table itself.

use criterion::{Criterion, criterion_group, criterion_main};
use dragon_core::{CoilIn, coil_table};
use std::hint::black_box;

fn result_one(c: &mut Criterion) {
    let setup = CoilIn::CONTEST;
    let table = coil_table(&setup, 300.0, 1.0).unwrap();
    c.bench_function("result1_workbook", |b| {
        b.iter(|| dragon_io::xlsx::state_table_workbook(black_box(&table), &setup.dragon).unwrap())
    });
    // The deflate level is the largest lever on this workbook's time; 1 is the one in use.
    for level in [3, 6] {
        c.bench_function(&format!("result1_workbook_level{level}"), |b| {
            b.iter(|| {
                dragon_io::xlsx::state_table_workbook_at(black_box(&table), &setup.dragon, level)
                    .unwrap()
            })
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = result_one
}
criterion_main!(benches);
