//! Places N formations of the contest dragon along the question-1 coil, for instruction
//! counting under `valgrind --tool=callgrind` (load-independent, unlike wall time).

use dragon_core::{CoilIn, Formation};

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let setup = CoilIn::CONTEST;
    let motion = setup.motion();
    let mut f = Formation::new(&setup.dragon);
    let mut acc = 0.0;
    for k in 0..n {
        motion.place(&mut f, 300.0 * k as f64 / n as f64).unwrap();
        acc += f.handles()[223].position.x;
    }
    println!("{acc}");
}
