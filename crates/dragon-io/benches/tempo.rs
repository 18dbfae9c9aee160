//! The tempo plan (budgets: the contest route at the default grid in 1 s, a 400-bench parade
//! of 1 km in 5 s, on 2 cores).

use criterion::{Criterion, criterion_group, criterion_main};
use dragon_core::solve::tempo::{STATION_STEP_M, TempoLimits, plan_tempo};
use dragon_io::config::Config;

/// 400 benches along a kilometre of streets: 300 m, a 90° corner of 12 m, 350 m, another
/// corner, 300 m.
const PARADE_400: &str = include_str!("parade-400.toml");

fn tempo(c: &mut Criterion) {
    let mut group = c.benchmark_group("tempo");
    group.sample_size(10);
    let contest = Config::default().performance().unwrap();
    group.bench_function("contest route, default grid", |b| {
        b.iter(|| plan_tempo(&contest, &TempoLimits::default(), STATION_STEP_M).unwrap())
    });
    let parade = Config::from_toml(PARADE_400, "parade")
        .unwrap()
        .performance()
        .unwrap();
    group.bench_function("400 benches, 1 km parade, default grid", |b| {
        b.iter(|| plan_tempo(&parade, &TempoLimits::default(), STATION_STEP_M).unwrap())
    });
    group.finish();
}

criterion_group!(benches, tempo);
criterion_main!(benches);
