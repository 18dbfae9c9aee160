//! The footprint of `routes/parade.toml` is the true box of every bench outline: each side
//! agrees to 1e-6 m with a brute force over the span (every corner every 0.001 s, then the
//! best of them refined by golden section), and the corner and moment it names attain it.

use std::path::Path;

use dragon_core::Formation;
use dragon_core::roots::golden_max;
use dragon_core::solve::footprint::{Side, footprint};
use dragon_io::Config;

#[test]
fn parade_footprint_agrees_with_a_dense_brute_force_to_a_micrometre() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes/parade.toml");
    let config = Config::load(&path).expect("routes/parade.toml loads");
    let p = config.performance().expect("the parade performs");
    let motion = p.motion();
    let (t0, t1) = p.span_s().unwrap();
    let (s0, s1) = (motion.head_sigma_m(t0), motion.head_sigma_m(t1));
    let found = footprint(&motion, s0, s1).unwrap();

    let dragon = &motion.dragon;
    let mut f = Formation::new(dragon);
    // The largest value of `side`'s outward coordinate over every corner, at time t, and
    // the bench and corner attaining it.
    let mut extreme_at = |side: Side, t: f64| {
        f.place(&motion.route, dragon, motion.head_sigma_m(t).clamp(s0, s1))
            .unwrap();
        let d = side.direction();
        let mut best = (f64::NEG_INFINITY, 0, 0);
        for bench in 0..dragon.benches() {
            for (corner, c) in f.outline(dragon, bench).corners().iter().enumerate() {
                if d.dot(*c) > best.0 {
                    best = (d.dot(*c), bench, corner);
                }
            }
        }
        best
    };
    let dt = 0.001;
    let steps = ((t1 - t0) / dt).ceil() as usize;
    let mut brute = [(f64::NEG_INFINITY, 0.0); 4];
    for k in 0..=steps {
        let t = (t0 + k as f64 * dt).min(t1);
        for (slot, side) in brute.iter_mut().zip(Side::ALL) {
            let v = extreme_at(side, t).0;
            if v > slot.0 {
                *slot = (v, t);
            }
        }
    }
    for (i, side) in Side::ALL.into_iter().enumerate() {
        let (_, t) = brute[i];
        let (lo, hi) = ((t - dt).max(t0), (t + dt).min(t1));
        let (_, refined) = golden_max(|t| extreme_at(side, t).0, lo, hi, 1e-10);
        let brute_value = refined.max(brute[i].0);
        let s = found.sides[i];
        let sign = side.direction().x + side.direction().y;
        let value = sign * s.value_m;
        assert!(
            (value - brute_value).abs() <= 1e-6,
            "{side:?}: footprint {} m, brute force {} m (at t = {t} s)",
            s.value_m,
            sign * brute_value
        );
        assert!(s.overshoot_m <= 1e-6, "{side:?}: {s:?}");
        // The corner it names reaches that value at that moment.
        let mut g = Formation::new(dragon);
        g.place(&motion.route, dragon, s.head_sigma_m).unwrap();
        let c = g.outline(dragon, s.bench).corners()[s.corner];
        assert!((side.direction().dot(c) - value).abs() < 1e-12, "{side:?}");
    }
    let box_sides = [
        found.footprint.min_x_m,
        found.footprint.max_x_m,
        found.footprint.min_y_m,
        found.footprint.max_y_m,
    ];
    for (i, s) in found.sides.iter().enumerate() {
        assert_eq!(box_sides[i], s.value_m, "{:?}", s.side);
    }
}
