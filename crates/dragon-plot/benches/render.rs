//! Rendering speed: every figure of the paper (budget 3 s for all), and a 600-frame GIF of the
//! performance (budget 10 s).

use criterion::{Criterion, criterion_group, criterion_main};
use dragon_core::{CoilIn, Dragon, Motion, StateTable, TurnGeometry, coil_table, time_grid};
use dragon_plot::animate::{Animation, GifFrames, GifOptions, gif_bytes};
use dragon_plot::{
    ContactFigure, DEFAULT_PNG_SCALE, Figure, FormationFigure, Lang, SpeedFigure, Theme,
    TurnFigure, TurnShape, render, snapshots,
};

fn turn_motion() -> Motion {
    Motion {
        route: TurnGeometry::contest().route(),
        dragon: Dragon::CONTEST,
        head_sigma_at_zero_m: 0.0,
        head_speed_m_s: 1.0,
    }
}

fn figures(c: &mut Criterion) {
    let theme = Theme::new(Lang::En).expect("DejaVu Sans");
    let dragon = Dragon::CONTEST;
    let q1 = CoilIn::CONTEST.motion();
    let snaps = snapshots(&q1, &time_grid(0.0, 300.0, 60.0)).unwrap();
    let q1_table = coil_table(&CoilIn::CONTEST, 300.0, 1.0).unwrap();
    let q4 = turn_motion();
    let q4_table = StateTable::compute(&q4, &time_grid(-100.0, 100.0, 0.05)).unwrap();
    let handles = dragon.summary_handles();
    let at_t = q1.formation_at(412.473838).unwrap();
    let g = TurnGeometry::contest();
    let figs: Vec<Box<dyn Figure>> = vec![
        Box::new(FormationFigure {
            stem: "formation".into(),
            route: &q1.route,
            dragon: &dragon,
            snapshots: &snaps,
            columns: 3,
        }),
        Box::new(SpeedFigure {
            stem: "q1-speed".into(),
            title: ("q1".into(), "q1".into()),
            table: &q1_table,
            dragon: &dragon,
            handles: &handles,
            shade: None,
            stacked: false,
        }),
        Box::new(SpeedFigure {
            stem: "q4-speed".into(),
            title: ("q4".into(), "q4".into()),
            table: &q4_table,
            dragon: &dragon,
            handles: &handles,
            shade: Some((0.0, g.length_m(), "turn".into(), "turn".into())),
            stacked: true,
        }),
        Box::new(ContactFigure {
            stem: "contact".into(),
            route: &q1.route,
            dragon: &dragon,
            formation: &at_t,
            benches: (0, 8),
            time_s: 412.473838,
            zoom_half_m: 1.2,
        }),
        Box::new(TurnFigure {
            stem: "turn".into(),
            pitch_m: 1.7,
            turn: TurnShape {
                arcs: g.arcs().to_vec(),
                circle_radius_m: 4.5,
            },
            shortest: None,
        }),
    ];
    let mut group = c.benchmark_group("figures");
    group.sample_size(10);
    for f in &figs {
        group.bench_function(f.stem(), |b| {
            b.iter(|| render(f.as_ref(), &theme, DEFAULT_PNG_SCALE).unwrap())
        });
    }
    group.finish();
}

fn gif(c: &mut Criterion) {
    let m = turn_motion();
    let times = time_grid(-100.0, 100.0, 200.0 / 599.0);
    assert_eq!(times.len(), 600);
    let perf = Animation::sample(&m, &times, |_| Vec::new()).unwrap();
    let options = GifOptions::default();
    let mut group = c.benchmark_group("animation");
    group.sample_size(10);
    group.bench_function("600-frame GIF 640x640", |b| {
        b.iter(|| gif_bytes(&perf, &options, &|_, _| {}).unwrap())
    });
    let frames = GifFrames::new(&perf, &options).unwrap();
    group.bench_function("600 frames drawn (RGBA), one thread", |b| {
        b.iter(|| (0..600).map(|k| frames.rgba(k).len()).sum::<usize>())
    });
    group.bench_function(
        "600 frames drawn and mapped to the palette, one thread",
        |b| b.iter(|| (0..600).map(|k| frames.indexed(k).len()).sum::<usize>()),
    );
    let pixels = frames.indexed(300);
    group.bench_function("LZW of one frame", |b| {
        b.iter(|| {
            let mut f = gif::Frame::from_indexed_pixels(640, 640, pixels.clone(), None);
            f.make_lzw_pre_encoded();
            f.buffer.len()
        })
    });
    group.bench_function("sample 600 frames", |b| {
        b.iter(|| Animation::sample(&m, &times, |_| Vec::new()).unwrap())
    });
    group.finish();
}

criterion_group!(benches, figures, gif);
criterion_main!(benches);
