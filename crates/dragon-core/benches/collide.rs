//! Collision benchmarks: one formation's broad plus narrow phase, the question-2 first
//! contact, and the question-3 minimum-pitch search, all for the contest dragon.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dragon_core::collide::{Collider, PairFilter};
use dragon_core::solve::min_pitch::{PitchProblem, SearchOptions, min_pitch};
use dragon_core::{CoilIn, Formation, separation_trace, time_grid};
use dragon_core::{ContactOptions, ContactSearch};

fn broad_and_narrow(c: &mut Criterion) {
    let setup = CoilIn::CONTEST;
    let motion = setup.motion();
    let dragon = setup.dragon;
    let formation = motion.formation_at(400.0).expect("placeable");
    let mut collider = Collider::new();
    c.bench_function("closest pair of one formation (223 benches)", |b| {
        b.iter(|| black_box(collider.closest_pair(&dragon, black_box(&formation), PairFilter::All)))
    });
    let mut f = Formation::new(&dragon);
    c.bench_function("place one formation (224 handles)", |b| {
        b.iter(|| black_box(motion.place(&mut f, black_box(400.0))))
    });
}

fn closest_pairs_along_the_coil(c: &mut Criterion) {
    // A formation that changes from one query to the next, as in a separation trace: the
    // branch predictor cannot learn which bounds overlap, as it does for one formation asked
    // again and again.
    let setup = CoilIn::CONTEST;
    let motion = setup.motion();
    let times = time_grid(0.0, 412.0, 412.0 / 400.0);
    let mut g = c.benchmark_group("question 2");
    g.sample_size(20);
    g.bench_function("closest pairs of 401 formations along the coil", |b| {
        b.iter(|| {
            black_box(separation_trace(
                &motion,
                black_box(&times),
                PairFilter::All,
            ))
        })
    });
    g.finish();
}

fn first_contact(c: &mut Criterion) {
    let setup = CoilIn::CONTEST;
    let motion = setup.motion();
    let t_centre = setup.time_to_centre_s();
    let opts = ContactOptions::default();
    let mut search = ContactSearch::new(&setup.dragon);
    let found = search
        .first_contact(&motion, 0.0, t_centre, &opts)
        .expect("walk");
    eprintln!("first contact: {found:?}");
    assert!(found.is_some());
    let mut g = c.benchmark_group("question 2");
    g.sample_size(20);
    g.bench_function("first_contact, contest coil", |b| {
        b.iter(|| black_box(search.first_contact(&motion, 0.0, t_centre, &opts)))
    });
    g.finish();
}

fn min_pitch_search(c: &mut Criterion) {
    let problem = PitchProblem::CONTEST;
    let opts = SearchOptions::default_for(&problem);
    let mut g = c.benchmark_group("question 3");
    g.sample_size(10);
    g.bench_function("min_pitch, contest search (one core)", |b| {
        b.iter(|| black_box(min_pitch(&problem, &opts)))
    });
    g.finish();
}

criterion_group!(
    benches,
    broad_and_narrow,
    closest_pairs_along_the_coil,
    first_contact,
    min_pitch_search
);
criterion_main!(benches);
