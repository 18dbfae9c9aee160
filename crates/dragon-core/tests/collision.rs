//! The separating-axis engine against parry2d-f64 as an oracle, on random rectangle pairs:
//! the same overlap verdict, a consistent sign, the exact distance when apart and the exact
//! penetration depth when overlapping.

use dragon_core::DVec2;
use dragon_core::Rect;
use dragon_core::collide::{sat_gap_m, separation, signed_distance_m};
use parry2d_f64::math::{Pose, Vector};
use parry2d_f64::query;
use parry2d_f64::shape::Cuboid;
use proptest::prelude::*;

fn rect(x: f64, y: f64, angle: f64, hl: f64, hw: f64) -> Rect {
    let (s, c) = angle.sin_cos();
    Rect {
        centre: DVec2::new(x, y),
        axis: DVec2::new(c, s),
        half_length_m: hl,
        half_width_m: hw,
    }
}

fn parry_signed(a: (f64, f64, f64, f64, f64), b: (f64, f64, f64, f64, f64)) -> (bool, f64) {
    let ca = Cuboid::new(Vector::new(a.3, a.4));
    let cb = Cuboid::new(Vector::new(b.3, b.4));
    let pa = Pose::new(Vector::new(a.0, a.1), a.2);
    let pb = Pose::new(Vector::new(b.0, b.1), b.2);
    let hit = query::intersection_test(&pa, &ca, &pb, &cb)
        .expect("supported")
        .intersecting;
    let contact = query::contact(&pa, &ca, &pb, &cb, 10.0).expect("supported");
    (hit, contact.map_or(f64::INFINITY, |c| c.dist))
}

fn shape() -> impl Strategy<Value = (f64, f64, f64, f64, f64)> {
    (
        -3.0..3.0f64,
        -3.0..3.0f64,
        -std::f64::consts::PI..std::f64::consts::PI,
        0.05..2.0f64,
        0.05..0.6f64,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    #[test]
    fn sat_agrees_with_parry(a in shape(), b in shape()) {
        let (ra, rb) = (rect(a.0, a.1, a.2, a.3, a.4), rect(b.0, b.1, b.2, b.3, b.4));
        let (hit, dist) = parry_signed(a, b);
        let sat = sat_gap_m(&ra, &rb);
        let exact = signed_distance_m(&ra, &rb);
        // Away from grazing contact, the verdicts agree exactly.
        if dist.abs() > 1e-9 {
            prop_assert_eq!(hit, sat < 0.0, "parry {} sat {}", dist, sat);
            prop_assert_eq!(dist < 0.0, exact < 0.0);
        }
        // The signed distance is parry's: gap when apart, minus penetration depth when not.
        prop_assert!((exact - dist).abs() < 1e-9, "exact {} parry {}", exact, dist);
        // SAT is a lower bound when apart and exact when overlapping.
        prop_assert!(sat <= exact + 1e-12);
        if exact <= 0.0 {
            prop_assert!((sat - exact).abs() < 1e-12);
        }
        // The feature's corner lies on the reported side of the other rectangle's edge line.
        let s = separation(&ra, &rb);
        prop_assert!((s.distance_m - exact).abs() < 1e-12);
        let (owner, other) = if s.feature.side_of_first { (&ra, &rb) } else { (&rb, &ra) };
        let corner = other.corners()[s.feature.corner.index()];
        let local = corner - owner.centre;
        let (u, half) = match s.feature.side {
            dragon_core::collide::Side::Front => (owner.axis, owner.half_length_m),
            dragon_core::collide::Side::Rear => (-owner.axis, owner.half_length_m),
            dragon_core::collide::Side::Left => (owner.axis.perp(), owner.half_width_m),
            dragon_core::collide::Side::Right => (-owner.axis.perp(), owner.half_width_m),
        };
        prop_assert!((local.dot(u) - half - s.sat_gap_m).abs() < 1e-9);
    }
}
