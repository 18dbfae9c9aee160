//! The footprint of a performance is the true box of every bench outline: each side
//! agrees to 1e-6 m with a brute force over the span (every corner every few milliseconds, then the
//! highest of them refined by golden section), and the corner and moment it names attain it,
//! on the parade, the figure-eight and the contest route.

use std::path::Path;

use dragon_core::Formation;
use dragon_core::roots::golden_max;
use dragon_core::solve::footprint::{Side, footprint};
use dragon_io::Config;

/// The footprint of `config`'s performance against a brute force: every corner every `dt`
/// seconds, then the eight highest local maxima of each side refined by golden section.
fn agrees_with_a_dense_brute_force(config: &Config, dt: f64) {
    let p = config.performance().expect("the route performs");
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
    let steps = ((t1 - t0) / dt).ceil() as usize;
    let times: Vec<f64> = (0..=steps).map(|k| (t0 + k as f64 * dt).min(t1)).collect();
    let mut samples = [const { Vec::new() }; 4];
    for &t in &times {
        for (values, side) in samples.iter_mut().zip(Side::ALL) {
            values.push(extreme_at(side, t).0);
        }
    }
    for (i, side) in Side::ALL.into_iter().enumerate() {
        let v = &samples[i];
        let mut peaks: Vec<usize> = (0..v.len())
            .filter(|&k| (k == 0 || v[k] >= v[k - 1]) && (k + 1 == v.len() || v[k] >= v[k + 1]))
            .collect();
        peaks.sort_by(|&a, &b| v[b].total_cmp(&v[a]));
        let (mut brute_value, mut t) = (f64::NEG_INFINITY, t0);
        for &k in peaks.iter().take(8) {
            let (lo, hi) = ((times[k] - dt).max(t0), (times[k] + dt).min(t1));
            let (at, refined) = golden_max(|t| extreme_at(side, t).0, lo, hi, 1e-10);
            if refined.max(v[k]) > brute_value {
                (brute_value, t) = (refined.max(v[k]), at);
            }
        }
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

#[test]
fn parade_footprint_agrees_with_a_dense_brute_force_to_a_micrometre() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes/parade.toml");
    let config = Config::load(&path).expect("routes/parade.toml loads");
    agrees_with_a_dense_brute_force(&config, 0.001);
}

/// Arcs joined to lines, each join a jump in every corner's curvature behind the handle
/// crossing it.
#[test]
fn figure_eight_footprint_agrees_with_a_dense_brute_force_to_a_micrometre() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../routes/figure-eight.toml");
    let config = Config::load(&path).expect("routes/figure-eight.toml loads");
    agrees_with_a_dense_brute_force(&config, 0.002);
}

/// The contest route: spirals in and out, the S-turn's two arcs, 224 handles.
#[test]
fn contest_footprint_agrees_with_a_dense_brute_force_to_a_micrometre() {
    agrees_with_a_dense_brute_force(&Config::default(), 0.01);
}
