//! Placing a formation must not allocate: allocation-counter's counting allocator watches
//! `Formation::place` on the coil-in spiral and on the turnaround route.

use dragon_core::{Arc, CoilIn, DVec2, Dragon, Formation, Route, Spiral};

#[test]
fn placing_formations_allocates_nothing() {
    // The counter is live: building a formation does allocate.
    let counted = allocation_counter::measure(|| drop(Formation::new(&Dragon::CONTEST)));
    assert!(counted.count_total >= 1);

    let setup = CoilIn::CONTEST;
    let motion = setup.motion();
    let mut f = Formation::new(&setup.dragon);
    motion.place(&mut f, 0.0).unwrap();
    let info = allocation_counter::measure(|| {
        for k in 0..300 {
            motion.place(&mut f, f64::from(k)).unwrap();
        }
    });
    assert_eq!(info.count_total, 0, "coil-in placement allocated");

    // A route with arcs (any tangency will do for this check).
    let spiral = Spiral::new(1.7);
    let theta = 4.5 / spiral.b();
    let arc = Arc {
        centre: DVec2::ZERO,
        radius_m: 3.0,
        start_angle_rad: 0.0,
        sweep_rad: 2.0,
    };
    let route = Route::with_turn(spiral, theta, &[arc]);
    let dragon = Dragon::CONTEST;
    let mut f = Formation::new(&dragon);
    f.place(&route, &dragon, -50.0).unwrap();
    let info = allocation_counter::measure(|| {
        for k in 0..100 {
            let _ = f.place(&route, &dragon, -50.0 + 0.5 * f64::from(k));
        }
    });
    assert_eq!(info.count_total, 0, "turn-route placement allocated");
}
