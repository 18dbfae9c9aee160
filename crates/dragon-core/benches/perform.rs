//! Routes of any shape: the whole contest passage with every contact window and the speed
//! maximum, a 400-bench dragon on a 1 km parade, and the smallest separation over the whole
//! question-4 passage.

use criterion::{Criterion, criterion_group, criterion_main};
use dragon_core::solve::perform::{Performance, perform};
use dragon_core::solve::turnaround::Turnaround;
use dragon_core::{ContactOptions, min_separation};
use dragon_core::{DVec2, Dragon};
use dragon_core::{RouteDescription, SegmentShape, TurnSense};
use std::hint::black_box;
use std::time::Duration;

fn contest() -> Performance {
    let (route, firsts) = RouteDescription::contest().build_indexed().unwrap();
    Performance {
        route,
        dragon: Dragon::CONTEST,
        head_speed_m_s: 1.0,
        clock_segment: firsts[1],
        max_handle_speed_m_s: 2.0,
        span_s: None,
    }
}

/// A kilometre of streets: five blocks of 190 m joined by 90° corners of 8 m, alternately
/// left and right, then a 180° turn of 10 m.
fn parade_1km() -> Performance {
    let mut segments = Vec::new();
    for k in 0..5 {
        segments.push(SegmentShape::Line { length_m: 190.0 });
        segments.push(SegmentShape::Arc {
            radius_m: 8.0,
            angle_deg: 90.0,
            turn: if k % 2 == 0 {
                TurnSense::Left
            } else {
                TurnSense::Right
            },
        });
    }
    segments.push(SegmentShape::Arc {
        radius_m: 10.0,
        angle_deg: 180.0,
        turn: TurnSense::Left,
    });
    let route = RouteDescription {
        start_m: DVec2::ZERO,
        heading_deg: 0.0,
        segments,
    }
    .build()
    .unwrap();
    Performance {
        route,
        dragon: Dragon::new(400, 3.41, 2.2, 0.3, 0.275).unwrap(),
        head_speed_m_s: 1.0,
        clock_segment: 0,
        max_handle_speed_m_s: 2.0,
        span_s: None,
    }
}

fn routes(c: &mut Criterion) {
    let mut slow = c.benchmark_group("perform");
    slow.sample_size(10)
        .measurement_time(Duration::from_secs(15));
    let p = contest();
    slow.bench_function("contest_route_whole_passage", |b| {
        b.iter(|| perform(black_box(&p), &mut |_, _| {}).unwrap())
    });
    let parade = parade_1km();
    assert!(parade.route.length_m() > 1000.0);
    slow.bench_function("parade_1km_400_benches", |b| {
        b.iter(|| perform(black_box(&parade), &mut |_, _| {}).unwrap())
    });
    let setup = Turnaround::CONTEST;
    let motion = setup.motion().unwrap();
    let (from, to) = setup.passage_sigma_m().unwrap();
    slow.bench_function("q4_passage_min_separation", |b| {
        b.iter(|| {
            min_separation(
                black_box(&motion),
                from,
                to,
                1e-6,
                &ContactOptions::default(),
            )
            .unwrap()
        })
    });
    slow.finish();
}

criterion_group!(benches, routes);
criterion_main!(benches);
