//! Question 1 speed: the whole table (301 × 224 positions and speeds) and one formation.

use criterion::{Criterion, criterion_group, criterion_main};
use dragon_core::{CoilIn, Formation, coil_table};
use std::hint::black_box;

fn question_one(c: &mut Criterion) {
    let setup = CoilIn::CONTEST;
    c.bench_function("q1_table_301x224", |b| {
        b.iter(|| coil_table(black_box(&setup), 300.0, 1.0).unwrap())
    });

    let motion = setup.motion();
    let mut formation = Formation::new(&setup.dragon);
    let mut t = 0.0;
    c.bench_function("formation_224", |b| {
        b.iter(|| {
            // Walk through the table's range so the cost is an average over the coil.
            t = if t >= 300.0 { 0.0 } else { t + 0.7 };
            motion.place(&mut formation, black_box(t)).unwrap();
            black_box(formation.handles()[223].position)
        })
    });
}

criterion_group!(benches, question_one);
criterion_main!(benches);
