//! Question 1 invariants over the whole table, and a property test over random dragons,
//! pitches and start turns: chords exact, followers behind their predecessors, speeds equal
//! to finite differences of positions.

use dragon_core::{CoilIn, Dragon, Formation, coil_table};
use proptest::prelude::*;

#[test]
fn chord_residual_is_below_a_picometre_at_every_second() {
    let setup = CoilIn::CONTEST;
    let table = coil_table(&setup, 300.0, 1.0).unwrap();
    let mut worst = 0.0f64;
    for t in 0..table.times_s.len() {
        for bench in 0..setup.dragon.benches() {
            let chord = (table.position(t, bench) - table.position(t, bench + 1)).length();
            worst = worst.max((chord - setup.dragon.spacing_m(bench)).abs());
        }
    }
    assert!(worst <= 1e-12, "worst chord residual {worst:e} m");
}

#[test]
fn speeds_equal_central_differences_of_positions() {
    let setup = CoilIn::CONTEST;
    let motion = setup.motion();
    let (mut a, mut b, mut c) = (
        Formation::new(&setup.dragon),
        Formation::new(&setup.dragon),
        Formation::new(&setup.dragon),
    );
    let h = 1e-4;
    for t in (0..=300).step_by(10).map(f64::from) {
        motion.place(&mut a, t - h).unwrap();
        motion.place(&mut b, t + h).unwrap();
        motion.place(&mut c, t).unwrap();
        for i in 0..setup.dragon.handles() {
            let fd = (b.handles()[i].position - a.handles()[i].position).length() / (2.0 * h);
            let speed = c.handles()[i].speed_ratio * motion.head_speed_m_s;
            assert!(
                (fd - speed).abs() < 1e-6,
                "t = {t}, handle {i}: {fd} vs {speed}"
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn random_dragons_place_exactly(
        benches in 2usize..80,
        head in 1.0f64..5.0,
        body in 0.8f64..3.0,
        offset_frac in 0.02f64..0.3,
        pitch in 0.3f64..2.5,
        start_turn in 3.0f64..30.0,
        time_frac in 0.0f64..0.9,
        speed in 0.2f64..3.0,
    ) {
        let offset = offset_frac * head.min(body);
        let dragon = Dragon::new(benches, head, body, 0.3, offset).unwrap();
        let setup = CoilIn { dragon, pitch_m: pitch, start_turn, head_speed_m_s: speed };
        let motion = setup.motion();
        let t = time_frac * setup.time_to_centre_s();
        let f = motion.formation_at(t).unwrap();
        let hs = f.handles();
        for bench in 0..benches {
            let chord = (hs[bench].position - hs[bench + 1].position).length();
            prop_assert!((chord - dragon.spacing_m(bench)).abs() <= 1e-12 * (1.0 + chord));
            let (s0, s1) = (motion.route.sigma_m(hs[bench].at), motion.route.sigma_m(hs[bench + 1].at));
            // Behind, and the *nearest* such point: every route point in between is closer.
            prop_assert!(s1 < s0);
            for k in 1..64 {
                let sigma = s1 + (s0 - s1) * f64::from(k) / 64.0;
                let q = motion.route.point(motion.route.locate(sigma).unwrap());
                prop_assert!((q - hs[bench].position).length() < dragon.spacing_m(bench));
            }
            // The rear handle moves the way its front does wherever the bench follows its
            // stretch (κL < 2, or a turn below a right angle: the contact certificate's
            // condition). Near the centre a long bench may span a tighter stretch, where its
            // rear handle stops or backs up: the chain jumps there, and every handle behind
            // it moves the other way.
            let bend = motion.route.bend(s1, s0);
            if bend.max_curvature_per_m * dragon.spacing_m(bench) < 2.0
                || bend.turning_rad < std::f64::consts::FRAC_PI_2
            {
                prop_assert!(hs[bench + 1].speed_ratio * hs[bench].speed_ratio > 0.0);
            }
        }
    }
}
