//! The tempo plan (budgets: the contest route at the default grid in 1 s, a 400-bench parade
//! of 1 km in 5 s, on 2 cores), and the sectioned plans beside it (budget: at most 30 % more
//! than the exact plan alone).

use criterion::{Criterion, criterion_group, criterion_main};
use dragon_core::solve::tempo::{
    STATION_STEP_M, SectionCount, TempoLimits, plan_sections, plan_tempo,
};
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
    // The exact plan and the sectioned one together, as `dragon tempo --sections` plans them.
    for (name, count) in [
        ("contest route, 5 sections", SectionCount::AtMost(5)),
        ("contest route, auto sections", SectionCount::Auto),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                plan_sections(&contest, &TempoLimits::default(), STATION_STEP_M, count).unwrap()
            })
        });
    }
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
