//! Runs the question-2 first contact (`contact`) or N closest-pair queries on one formation
//! (`pair N`) for the contest dragon, for instruction counting under
//! `valgrind --tool=callgrind` (load-independent, unlike wall time).

use dragon_core::CoilIn;
use dragon_core::collide::{Collider, PairFilter};
use dragon_core::{ContactOptions, ContactSearch};

fn main() {
    let mut args = std::env::args().skip(1);
    let what = args.next().unwrap_or_else(|| "contact".to_string());
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(1);
    let setup = CoilIn::CONTEST;
    let motion = setup.motion();
    if what == "pair" {
        let formation = motion.formation_at(400.0).expect("placeable");
        let mut collider = Collider::new();
        let mut acc = 0.0;
        for _ in 0..n {
            let p = collider
                .closest_pair(&setup.dragon, &formation, PairFilter::All)
                .expect("a pair");
            acc += p.separation.distance_m;
        }
        println!("{acc}");
    } else {
        let mut search = ContactSearch::new(&setup.dragon);
        let found = search
            .first_contact(
                &motion,
                0.0,
                setup.time_to_centre_s(),
                &ContactOptions::default(),
            )
            .expect("walk");
        println!("{found:?}");
    }
}
