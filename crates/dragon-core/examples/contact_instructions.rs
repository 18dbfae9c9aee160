//! Runs the question-2 first contact (`contact`), N closest-pair queries on one formation
//! (`pair N`), every contact window of the contest route's whole passage (`windows`), or
//! question 3's first contact on the way in at one pitch (`pitch P`) for the contest dragon, for instruction counting under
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
    if what == "pitch" {
        let pitch_m: f64 = std::env::args()
            .nth(2)
            .and_then(|s| s.parse().ok())
            .unwrap_or(0.45);
        let problem = dragon_core::solve::min_pitch::PitchProblem {
            coil: setup,
            radius_m: 4.5,
        };
        let e = dragon_core::solve::min_pitch::evaluate_pitch(
            &problem,
            pitch_m,
            None,
            &ContactOptions::default(),
        )
        .expect("walk");
        println!("{:?}", e.contact);
        return;
    }
    if what == "windows" {
        let (route, firsts) = dragon_core::RouteDescription::contest()
            .build_indexed()
            .expect("the contest route");
        let p = dragon_core::solve::perform::Performance {
            route,
            dragon: setup.dragon,
            head_speed_m_s: 1.0,
            clock_segment: firsts[1],
            max_handle_speed_m_s: 2.0,
            span_s: None,
        };
        let (t0, t1) = p.span_s().expect("a span");
        let windows = dragon_core::contact_windows(&p.motion(), t0, t1, &ContactOptions::default())
            .expect("walk");
        println!("{} windows over [{t0}, {t1}]: {windows:?}", windows.len());
    } else if what == "pair" {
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
        // `contact [T0 [T1]]`: the walk over [T0, T1], by default the whole way in.
        let t0: f64 = std::env::args()
            .nth(2)
            .and_then(|s| s.parse().ok())
            .unwrap_or(0.0);
        let t1: f64 = std::env::args()
            .nth(3)
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| setup.time_to_centre_s());
        let mut search = ContactSearch::new(&setup.dragon);
        let found = search
            .first_contact(&motion, t0, t1, &ContactOptions::default())
            .expect("walk");
        println!("{found:?}");
    }
}
