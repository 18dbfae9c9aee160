//! Questions 4 and 5 speed: the 201-second turnaround table, the shortest passable turn
//! search and the maximum head speed.

use criterion::{Criterion, criterion_group, criterion_main};
use dragon_core::solve::max_speed::max_head_speed;
use dragon_core::solve::turnaround::{ShortestOptions, Turnaround, shortest_turn, turn_table};
use std::hint::black_box;
use std::time::Duration;

fn turnaround(c: &mut Criterion) {
    let setup = Turnaround::CONTEST;
    c.bench_function("q4_table_201x224", |b| {
        b.iter(|| turn_table(black_box(&setup), -100.0, 100.0, 1.0).unwrap())
    });
    c.bench_function("q5_max_head_speed", |b| {
        b.iter(|| max_head_speed(black_box(&setup), 2.0).unwrap())
    });
    let mut slow = c.benchmark_group("slow");
    slow.sample_size(10)
        .measurement_time(Duration::from_secs(20));
    slow.bench_function("q4_shortest_turn", |b| {
        b.iter(|| shortest_turn(black_box(&setup), &ShortestOptions::default()).unwrap())
    });
    slow.finish();
}

criterion_group!(benches, turnaround);
criterion_main!(benches);
