//! The venue check's margin against a brute-force reference written apart from it: the
//! motion sampled every millimetre of head travel, each bench outline's distance to each wall
//! and obstacle computed from its corners by plain segment geometry, and every sampled local
//! least refined by ternary search. On generated routes, dragons and halls (fixed seeds), the
//! two agree to 1e-6 m and the check is never above any sample.

use dragon_core::solve::footprint::footprint;
use dragon_core::solve::perform::Performance;
use dragon_core::solve::venue::{Against, Obstacle, Venue, venue_check};
use dragon_core::{DVec2, Dragon, Formation, Motion, RouteDescription, SegmentShape, TurnSense};

/// A small deterministic generator (xorshift64*), so that every run draws the same cases.
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn within(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next() >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn pick(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Distance from `p` to the segment from `a` to `b`.
fn segment_distance(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
    p.distance(a + t * ab)
}

/// Whether `p` is inside the convex polygon `poly` (counterclockwise or clockwise).
fn inside(p: DVec2, poly: &[DVec2; 4]) -> bool {
    let s: Vec<f64> = (0..4)
        .map(|i| (poly[(i + 1) % 4] - poly[i]).perp_dot(p - poly[i]))
        .collect();
    s.iter().all(|&v| v >= 0.0) || s.iter().all(|&v| v <= 0.0)
}

/// Signed distance of point `p` to the convex quadrilateral `poly`.
fn point_to_polygon(p: DVec2, poly: &[DVec2; 4]) -> f64 {
    let d = (0..4)
        .map(|i| segment_distance(p, poly[i], poly[(i + 1) % 4]))
        .fold(f64::INFINITY, f64::min);
    if inside(p, poly) { -d } else { d }
}

/// Signed distance of two convex quadrilaterals: the least vertex-to-edge distance when
/// apart; when they overlap, minus the shortest push along an edge normal that parts them.
fn polygon_to_polygon(a: &[DVec2; 4], b: &[DVec2; 4]) -> f64 {
    let mut overlap = f64::INFINITY;
    for poly in [a, b] {
        for i in 0..4 {
            let n = (poly[(i + 1) % 4] - poly[i]).perp().normalize();
            let (lo_a, hi_a) = span(a, n);
            let (lo_b, hi_b) = span(b, n);
            // The shortest push along n that parts them.
            overlap = overlap.min((hi_a - lo_b).min(hi_b - lo_a));
        }
    }
    if overlap > 0.0 {
        return -overlap;
    }
    let mut d = f64::INFINITY;
    for (p, q) in [(a, b), (b, a)] {
        for &v in p {
            for i in 0..4 {
                d = d.min(segment_distance(v, q[i], q[(i + 1) % 4]));
            }
        }
    }
    d
}

fn span(poly: &[DVec2; 4], n: DVec2) -> (f64, f64) {
    poly.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(n.dot(*p)), hi.max(n.dot(*p)))
        })
}

/// The least distance from any bench to `what` with the head at σ, by the reference geometry.
fn reference_distance(
    f: &mut Formation,
    motion: &Motion,
    venue: &Venue,
    what: Against,
    sigma: f64,
) -> f64 {
    f.place(&motion.route, &motion.dragon, sigma).unwrap();
    (0..motion.dragon.benches())
        .map(|k| {
            let c = f.outline(&motion.dragon, k).corners();
            match what {
                Against::Wall(w) => c
                    .iter()
                    .map(|p| match w.name() {
                        "west" => p.x,
                        "east" => venue.width_m - p.x,
                        "south" => p.y,
                        _ => venue.depth_m - p.y,
                    })
                    .fold(f64::INFINITY, f64::min),
                Against::Obstacle(i) => match venue.obstacles[i] {
                    Obstacle::Circle { centre_m, radius_m } => {
                        point_to_polygon(centre_m, &c) - radius_m
                    }
                    Obstacle::Rect {
                        corner_m,
                        width_m,
                        depth_m,
                    } => {
                        let o = [
                            corner_m,
                            corner_m + DVec2::new(width_m, 0.0),
                            corner_m + DVec2::new(width_m, depth_m),
                            corner_m + DVec2::new(0.0, depth_m),
                        ];
                        polygon_to_polygon(&c, &o)
                    }
                },
            }
        })
        .fold(f64::INFINITY, f64::min)
}

/// The reference's least distance over [s0, s1]: samples every `step_m`, each sampled local
/// least refined by ternary search between its neighbours. Also the least sample.
fn reference_least(
    motion: &Motion,
    venue: &Venue,
    what: Against,
    s0: f64,
    s1: f64,
    step_m: f64,
) -> (f64, f64) {
    let mut f = Formation::new(&motion.dragon);
    let n = ((s1 - s0) / step_m).ceil() as usize;
    let sigma = |i: usize| (s0 + step_m * i as f64).min(s1);
    let samples: Vec<f64> = (0..=n)
        .map(|i| reference_distance(&mut f, motion, venue, what, sigma(i)))
        .collect();
    let least_sample = samples.iter().copied().fold(f64::INFINITY, f64::min);
    let mut best = least_sample;
    for i in 0..=n {
        let left = if i > 0 { samples[i - 1] } else { f64::INFINITY };
        let right = if i < n { samples[i + 1] } else { f64::INFINITY };
        // Only the leasts that could come within a millimetre of the best are refined.
        if samples[i] > left || samples[i] > right || samples[i] > least_sample + 1e-3 {
            continue;
        }
        let (mut lo, mut hi) = (sigma(i.saturating_sub(1)), sigma((i + 1).min(n)));
        for _ in 0..80 {
            let a = lo + (hi - lo) / 3.0;
            let b = hi - (hi - lo) / 3.0;
            let (da, db) = (
                reference_distance(&mut f, motion, venue, what, a),
                reference_distance(&mut f, motion, venue, what, b),
            );
            if da < db {
                hi = b;
            } else {
                lo = a;
            }
            best = best.min(da).min(db);
        }
    }
    (best, least_sample)
}

fn line(length_m: f64) -> SegmentShape {
    SegmentShape::Line { length_m }
}

fn arc(radius_m: f64, angle_deg: f64, left: bool) -> SegmentShape {
    SegmentShape::Arc {
        radius_m,
        angle_deg,
        turn: if left {
            TurnSense::Left
        } else {
            TurnSense::Right
        },
    }
}

/// One generated case: a route of lines and arcs placed in a hall, a dragon of 2 to 25
/// benches, and one to three pillars and stages near the route.
fn generated(draw: &mut Draw) -> Option<(Motion, Venue, f64, f64)> {
    let mut segments = vec![line(draw.within(1.0, 6.0))];
    for _ in 0..1 + draw.pick(3) {
        segments.push(arc(
            draw.within(2.0, 6.0),
            draw.within(30.0, 300.0),
            draw.pick(2) == 0,
        ));
        segments.push(line(draw.within(0.5, 6.0)));
    }
    let desc = RouteDescription {
        start_m: DVec2::new(draw.within(8.0, 12.0), draw.within(8.0, 12.0)),
        heading_deg: draw.within(0.0, 360.0),
        segments,
    };
    let route = desc.build().ok()?;
    let dragon = Dragon::new(2 + draw.pick(24), 3.41, 2.20, 0.30, 0.275).ok()?;
    let p = Performance {
        route,
        dragon,
        head_speed_m_s: 1.0,
        clock_segment: 0,
        max_handle_speed_m_s: 2.0,
        span_s: None,
    };
    let motion = p.motion();
    let (t0, t1) = p.span_s().ok()?;
    let (s0, s1) = (motion.head_sigma_m(t0), motion.head_sigma_m(t1));
    let mut obstacles = Vec::new();
    for _ in 0..1 + draw.pick(3) {
        // Near some point the head passes, so that the least distance is small.
        let sigma = draw
            .within(s0, s1)
            .clamp(motion.route.sigma_start_m(), motion.route.sigma_end_m());
        let at = motion.route.point(motion.route.locate(sigma)?);
        let off = DVec2::new(draw.within(-2.0, 2.0), draw.within(-2.0, 2.0));
        obstacles.push(if draw.pick(2) == 0 {
            Obstacle::Circle {
                centre_m: at + off,
                radius_m: draw.within(0.1, 0.8),
            }
        } else {
            Obstacle::Rect {
                corner_m: at + off,
                width_m: draw.within(0.2, 3.0),
                depth_m: draw.within(0.2, 3.0),
            }
        });
    }
    let venue = Venue {
        width_m: 24.0,
        depth_m: 20.0,
        clearance_m: draw.within(0.0, 1.5),
        obstacles,
        entrance: None,
        door_open: false,
    };
    Some((motion, venue, s0, s1))
}

#[test]
fn the_margin_agrees_with_a_dense_brute_force_check_to_a_micrometre() {
    let mut draw = Draw(0x0ba1_1200_fee1_600d);
    let (mut checked, mut apart, mut into) = (0, 0, 0);
    for index in 0..12 {
        let Some((motion, venue, s0, s1)) = generated(&mut draw) else {
            continue;
        };
        let found = footprint(&motion, s0, s1).unwrap();
        let check = venue_check(&motion, s0, s1, &venue, &found).unwrap();
        for gap in &check.gaps {
            if matches!(gap.against, Against::Obstacle(_)) {
                if gap.distance_m > 0.0 {
                    apart += 1;
                } else {
                    into += 1;
                }
            }
            let (reference, least_sample) =
                reference_least(&motion, &venue, gap.against, s0, s1, 1e-3);
            assert!(
                gap.distance_m <= least_sample + 1e-6,
                "case {index}, {}: {} above a sample {least_sample}",
                gap.against,
                gap.distance_m
            );
            assert!(
                (gap.distance_m - reference).abs() <= 1e-6,
                "case {index}, {}: check {} reference {reference}",
                gap.against,
                gap.distance_m
            );
        }
        let least = check
            .gaps
            .iter()
            .map(|g| g.distance_m)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(check.margin_m, least - venue.clearance_m);
        checked += 1;
    }
    assert!(checked >= 8, "only {checked} cases could be built");
    // Both kinds of least distance are held: a gap, and a bench running into an obstacle.
    eprintln!("{checked} cases: {apart} obstacles kept apart, {into} run into");
    assert!(apart >= 3 && into >= 3, "{apart} apart, {into} into");
}
