//! Routes of any shape: closed forms on lines and circles, speeds against finite differences
//! across joins, and contact windows on a figure-eight whose dragon meets itself.

use dragon_core::ContactOptions;
use dragon_core::contact_windows;
use dragon_core::solve::perform::{Performance, perform};
use dragon_core::{Collider, DVec2, Dragon, Motion, PairFilter, Route};
use dragon_core::{RouteDescription, SegmentShape, TurnSense};

fn route(start: DVec2, heading_deg: f64, segments: Vec<SegmentShape>) -> Route {
    RouteDescription {
        start_m: start,
        heading_deg,
        segments,
    }
    .build()
    .unwrap()
}

fn motion(route: Route, dragon: Dragon) -> Motion {
    Motion {
        route,
        dragon,
        head_sigma_at_zero_m: 0.0,
        head_speed_m_s: 1.0,
    }
}

#[test]
fn on_a_line_every_handle_is_on_the_line_at_the_head_speed() {
    let dragon = Dragon::new(40, 3.41, 2.2, 0.3, 0.275).unwrap();
    let r = route(
        DVec2::new(1.0, -2.0),
        37.0,
        vec![SegmentShape::Line { length_m: 50.0 }],
    );
    let m = motion(r, dragon);
    let dir = DVec2::from_angle(37f64.to_radians());
    let f = m.formation_at(20.0).unwrap();
    let mut along = 20.0;
    for (i, h) in f.handles().iter().enumerate() {
        let off = (h.position - DVec2::new(1.0, -2.0)).perp_dot(dir);
        assert!(off.abs() < 1e-12, "handle {i} is {off} m off the line");
        assert!((h.speed_ratio - 1.0).abs() < 1e-12);
        let s = (h.position - DVec2::new(1.0, -2.0)).dot(dir);
        assert!(
            (s - along).abs() < 1e-9,
            "handle {i} at {s}, expected {along}"
        );
        if i < dragon.benches() {
            along -= dragon.spacing_m(i);
        }
    }
}

#[test]
fn on_a_full_circle_the_handles_form_a_regular_polygon_at_the_head_speed() {
    let radius = 20.0;
    let dragon = Dragon::new(30, 3.41, 2.2, 0.3, 0.275).unwrap();
    let r = route(
        DVec2::ZERO,
        90.0,
        vec![SegmentShape::Arc {
            radius_m: radius,
            angle_deg: 720.0,
            turn: TurnSense::Left,
        }],
    );
    let centre = DVec2::new(-radius, 0.0);
    let m = motion(r, dragon);
    let f = m.formation_at(100.0).unwrap();
    for (i, w) in f.handles().windows(2).enumerate() {
        assert!(((w[0].position - centre).length() - radius).abs() < 1e-12);
        let chord = (w[0].position - w[1].position).length();
        assert!((chord - dragon.spacing_m(i)).abs() < 1e-12);
        // Equal chords subtend equal angles: 2R sin(φ/2) = L.
        let phi = (w[0].position - centre)
            .angle_to(w[1].position - centre)
            .abs();
        let expected = 2.0 * (dragon.spacing_m(i) / (2.0 * radius)).asin();
        assert!(
            (phi - expected).abs() < 1e-12,
            "bench {i}: {phi} vs {expected}"
        );
        assert!((w[1].speed_ratio - 1.0).abs() < 1e-12);
    }
}

#[test]
fn speeds_match_finite_differences_on_every_kind_and_across_joins() {
    let r = route(
        DVec2::new(3.0, 1.0),
        10.0,
        vec![
            SegmentShape::Line { length_m: 8.0 },
            SegmentShape::Arc {
                radius_m: 4.0,
                angle_deg: 120.0,
                turn: TurnSense::Right,
            },
            SegmentShape::SpiralIn {
                pitch_m: 1.7,
                from_r_m: 9.0,
                to_r_m: 4.5,
                turn: TurnSense::Left,
                centre_m: None,
                start_deg: None,
            },
            SegmentShape::STurn { ratio: 2.0 },
            SegmentShape::SpiralOut { to_r_m: 9.0 },
            SegmentShape::Line { length_m: 10.0 },
        ],
    );
    let m = motion(r, Dragon::new(30, 3.41, 2.2, 0.3, 0.275).unwrap());
    let h = 1e-6;
    let end = m.route.sigma_end_m();
    let mut t = 0.0;
    while t < end {
        let (a, b, c) = (
            m.formation_at(t - h).unwrap(),
            m.formation_at(t + h).unwrap(),
            m.formation_at(t).unwrap(),
        );
        for i in 0..m.dragon.handles() {
            let fd = (b.handles()[i].position - a.handles()[i].position) / (2.0 * h);
            let v = c.handles()[i].velocity(1.0);
            assert!((fd - v).length() < 1e-5, "t = {t}, handle {i}: {fd} vs {v}");
        }
        for (i, w) in c.handles().windows(2).enumerate() {
            let chord = (w[0].position - w[1].position).length();
            assert!((chord - m.dragon.spacing_m(i)).abs() <= 1e-12);
        }
        t += 0.37;
    }
}

/// Two tangent circles of 6 m (38 m round each) and a 60-bench dragon (99 m): the head comes
/// back to the crossing while the body still runs through it.
fn figure_eight() -> Performance {
    let r = route(
        DVec2::new(-20.0, 0.0),
        0.0,
        vec![
            SegmentShape::Line { length_m: 20.0 },
            SegmentShape::Arc {
                radius_m: 6.0,
                angle_deg: 360.0,
                turn: TurnSense::Left,
            },
            SegmentShape::Arc {
                radius_m: 6.0,
                angle_deg: 360.0,
                turn: TurnSense::Right,
            },
            SegmentShape::Line { length_m: 20.0 },
        ],
    );
    Performance {
        route: r,
        dragon: Dragon::new(60, 3.41, 2.2, 0.3, 0.275).unwrap(),
        head_speed_m_s: 1.0,
        clock_segment: 0,
        max_handle_speed_m_s: 2.0,
        span_s: None,
    }
}

#[test]
fn figure_eight_contact_windows_have_the_right_signs() {
    let p = figure_eight();
    let m = p.motion();
    let (t0, t1) = p.span_s().unwrap();
    let windows = contact_windows(&m, t0, t1, &ContactOptions::default()).unwrap();
    assert!(
        !windows.is_empty(),
        "the dragon must meet itself at the crossing"
    );
    let mut collider = Collider::new();
    let mut sep = |t: f64| {
        let f = m.formation_at(t).unwrap();
        collider
            .closest_pair(&m.dragon, &f, PairFilter::All)
            .unwrap()
            .separation
            .distance_m
    };
    // The head can reach the crossing only after a full lap.
    assert!(windows[0].contact.time_s > 20.0 + 2.0 * std::f64::consts::PI * 6.0 - 10.0);
    let mut before = t0;
    for w in &windows {
        let open = w.contact.time_s;
        assert!(sep(open - 1e-6) >= 0.0, "apart just before {open}");
        assert!(sep(open + 1e-6) < 0.0, "overlapping just after {open}");
        // Between windows every sample is apart.
        let mut t = before + 0.05;
        while t < open - 0.05 {
            assert!(sep(t) >= 0.0, "overlap at {t}, outside every window");
            t += 0.05;
        }
        if !w.open_at_end {
            assert!(
                sep(w.to_s - 1e-6) < 0.0,
                "overlapping just before {}",
                w.to_s
            );
            assert!(sep(w.to_s + 1e-6) >= 0.0, "apart just after {}", w.to_s);
            let mut t = open + 0.05;
            while t < w.to_s - 0.05 {
                assert!(sep(t) < 0.0, "gap at {t} inside a window");
                t += 0.25;
            }
        }
        before = w.to_s;
    }
}

#[test]
fn perform_on_the_contest_route_gives_question_five() {
    let description = RouteDescription::contest();
    let (r, firsts) = description.build_indexed().unwrap();
    let p = Performance {
        route: r,
        dragon: Dragon::CONTEST,
        head_speed_m_s: 1.0,
        clock_segment: firsts[1],
        max_handle_speed_m_s: 2.0,
        span_s: None,
    };
    let report = perform(&p, &mut |_, _| {}).unwrap();
    assert!(report.windows.is_empty());
    assert!(report.chain_jump.is_none());
    let v = report.head_speed_limit_m_s.unwrap();
    assert_eq!(format!("{v:.6}"), "1.246266");
    assert_eq!(report.speed_peak.unwrap().handle, 3);
}

#[test]
fn a_circle_too_tight_for_the_head_bench_is_a_chain_jump() {
    let r = route(
        DVec2::ZERO,
        0.0,
        vec![
            SegmentShape::Line { length_m: 10.0 },
            SegmentShape::Arc {
                radius_m: 1.2,
                angle_deg: 180.0,
                turn: TurnSense::Left,
            },
            SegmentShape::Line { length_m: 10.0 },
        ],
    );
    let p = Performance {
        route: r,
        dragon: Dragon::new(10, 3.41, 2.2, 0.3, 0.275).unwrap(),
        head_speed_m_s: 1.0,
        clock_segment: 0,
        max_handle_speed_m_s: 2.0,
        span_s: None,
    };
    let report = perform(&p, &mut |_, _| {}).unwrap();
    let jump = report
        .chain_jump
        .expect("a 2.86 m bench cannot follow a 2.4 m circle");
    assert_eq!(jump.handle, 1);
    assert!(report.head_speed_limit_m_s.is_none());
}

mod random_routes {
    use super::*;
    use proptest::prelude::*;

    fn shape() -> impl Strategy<Value = Vec<SegmentShape>> {
        let line = (2.0f64..20.0).prop_map(|length_m| vec![SegmentShape::Line { length_m }]);
        let arc = (2.0f64..15.0, 20.0f64..400.0, any::<bool>()).prop_map(|(r, a, left)| {
            vec![SegmentShape::Arc {
                radius_m: r,
                angle_deg: a,
                turn: if left {
                    TurnSense::Left
                } else {
                    TurnSense::Right
                },
            }]
        });
        let coil = (
            0.6f64..2.0,
            7.0f64..12.0,
            3.0f64..5.0,
            0.5f64..3.0,
            any::<bool>(),
        )
            .prop_map(|(pitch_m, from_r_m, to_r_m, ratio, left)| {
                vec![
                    SegmentShape::SpiralIn {
                        pitch_m,
                        from_r_m,
                        to_r_m,
                        turn: if left {
                            TurnSense::Left
                        } else {
                            TurnSense::Right
                        },
                        centre_m: None,
                        start_deg: None,
                    },
                    SegmentShape::STurn { ratio },
                    SegmentShape::SpiralOut { to_r_m: from_r_m },
                ]
            });
        prop::collection::vec(prop_oneof![line, arc, coil], 1..4)
            .prop_map(|parts| parts.into_iter().flatten().collect())
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

        /// Every follower on a random route is at its spacing to 1e-12 m and is the first
        /// point behind: a dense walk back along the route from each handle stays closer than
        /// the spacing until the follower.
        #[test]
        fn followers_are_exact_and_first_on_random_routes(
            segments in shape(),
            heading in 0.0f64..360.0,
            at in 0.0f64..1.0,
        ) {
            let r = route(DVec2::new(1.0, -1.0), heading, segments);
            let dragon = Dragon::new(12, 3.41, 2.2, 0.3, 0.275).unwrap();
            let m = motion(r, dragon);
            let head = at * m.route.length_m();
            let f = m.formation_at(head).unwrap();
            for (i, w) in f.handles().windows(2).enumerate() {
                let spacing = dragon.spacing_m(i);
                let chord = (w[0].position - w[1].position).length();
                prop_assert!((chord - spacing).abs() <= 1e-12, "bench {i}: chord {chord}");
                let (front, rear) = (m.route.sigma_m(w[0].at), m.route.sigma_m(w[1].at));
                prop_assert!(rear < front);
                let n = 400;
                for k in 1..n {
                    let s = front - (front - rear) * k as f64 / n as f64;
                    let p = m.route.point(m.route.locate(s).unwrap());
                    prop_assert!(
                        (p - w[0].position).length() < spacing + 1e-12,
                        "bench {i}: a point at σ = {s} is already {} m away",
                        (p - w[0].position).length()
                    );
                }
            }
        }
    }
}
