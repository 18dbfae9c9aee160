//! The turnaround route tested hard across its joins: chords, "first point behind", speeds
//! against finite differences and the question-4 table.

use dragon_core::solve::turnaround::{Turnaround, first_jump, turn_table};
use dragon_core::{Dragon, Formation, Route, TurnGeometry};

fn point_at(route: &Route, sigma_m: f64) -> dragon_core::DVec2 {
    route.point(route.locate(sigma_m).expect("on the route"))
}

/// Head positions that put the head, or some handle, on or next to each join.
fn join_heavy_head_sigmas(setup: &Turnaround) -> Vec<f64> {
    let g = setup.geometry().unwrap();
    let [l1, l2] = g.arc_lengths_m();
    let joins = [0.0, l1, l1 + l2];
    let motion = setup.motion().unwrap();
    let mut out = Vec::new();
    for &j in &joins {
        for d in [-1e-9, 0.0, 1e-9, 1e-3, 0.3, 1.4] {
            out.push(j + d);
            out.push(j - d);
        }
    }
    // Head positions at which handle 1, 2, 5, 40 sits exactly on a join (found by bisection
    // on the handle's own σ, which grows with the head's).
    let mut f = Formation::new(&setup.dragon);
    for handle in [1usize, 2, 5, 40] {
        for &j in &joins {
            let (mut lo, mut hi) = (j, j + 3.0 * handle as f64 + 10.0);
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                f.place(&motion.route, &motion.dragon, mid).unwrap();
                if motion.route.sigma_m(f.handles()[handle].at) < j {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            out.push(lo);
            out.push(lo + 1e-4);
        }
    }
    let (_, end) = setup.passage_sigma_m().unwrap();
    out.extend((0..400).map(|i| -5.0 + (end + 10.0) * i as f64 / 399.0));
    out
}

fn setups() -> Vec<Turnaround> {
    let c = Turnaround::CONTEST;
    // Turns the chain can follow (first_jump is None): tighter second arcs make the head
    // bench's rear handle leap, see `first_jump_sets_in_where_the_second_arc_gets_too_tight`.
    vec![
        c,
        c.with_ratio(1.0),
        c.with_ratio(1.5),
        c.with_radius(5.5),
        Turnaround {
            pitch_m: 1.0,
            radius_m: 3.2,
            ratio: 1.2,
            dragon: Dragon::new(40, 3.0, 2.0, 0.3, 0.2).unwrap(),
            head_speed_m_s: 1.3,
        },
    ]
}

#[test]
fn chords_are_exact_and_each_follower_is_the_first_point_behind() {
    for setup in setups() {
        assert!(first_jump(&setup).unwrap().is_none());
        let motion = setup.motion().unwrap();
        let route = &motion.route;
        let mut f = Formation::new(&setup.dragon);
        for head in join_heavy_head_sigmas(&setup) {
            f.place(route, &setup.dragon, head).unwrap();
            for (i, w) in f.handles().windows(2).enumerate() {
                let spacing = setup.dragon.spacing_m(i);
                let chord = (w[0].position - w[1].position).length();
                assert!(
                    (chord - spacing).abs() <= 1e-12,
                    "head σ {head}: bench {i} chord {chord} vs {spacing}"
                );
                let (s_front, s_rear) = (route.sigma_m(w[0].at), route.sigma_m(w[1].at));
                assert!(s_rear < s_front, "bench {i} rear not behind its front");
                // Every route point strictly between the two handles is closer than the spacing.
                let n = 32;
                for k in 1..n {
                    let s = s_rear + (s_front - s_rear) * k as f64 / n as f64;
                    let d = (point_at(route, s) - w[0].position).length();
                    assert!(
                        d < spacing - 1e-9,
                        "head σ {head}: bench {i} has an earlier chord root at σ {s} ({d})"
                    );
                }
            }
        }
    }
}

#[test]
fn speeds_match_finite_differences_away_from_and_across_joins() {
    for setup in setups() {
        let motion = setup.motion().unwrap();
        let v = setup.head_speed_m_s;
        let h = 1e-5;
        let mut a = Formation::new(&setup.dragon);
        let mut b = Formation::new(&setup.dragon);
        let mut c = Formation::new(&setup.dragon);
        for head in join_heavy_head_sigmas(&setup) {
            let t = head / v;
            motion.place(&mut a, t - h).unwrap();
            motion.place(&mut b, t + h).unwrap();
            motion.place(&mut c, t).unwrap();
            for i in 0..setup.dragon.handles() {
                let fd = (b.handles()[i].position - a.handles()[i].position) / (2.0 * h);
                let vel = c.handles()[i].velocity(v);
                // Central differences are O(h²) on smooth stretches and O(h) where a handle
                // crosses a join (curvature jumps there), so the bound allows for the latter.
                assert!(
                    (fd - vel).length() <= 5e-5,
                    "head σ {head}, handle {i}: fd {fd} vs {vel}"
                );
            }
        }
    }
}

#[test]
fn speeds_match_finite_differences_tightly_away_from_joins() {
    let setup = Turnaround::CONTEST;
    let motion = setup.motion().unwrap();
    let h = 1e-5;
    for t in [-100.0, -37.3, 2.1, 7.7, 55.5, 100.0] {
        let (a, b, c) = (
            motion.formation_at(t - h).unwrap(),
            motion.formation_at(t + h).unwrap(),
            motion.formation_at(t).unwrap(),
        );
        for i in 0..setup.dragon.handles() {
            let fd = (b.handles()[i].position - a.handles()[i].position) / (2.0 * h);
            let vel = c.handles()[i].velocity(1.0);
            assert!((fd - vel).length() <= 1e-7, "t {t}, handle {i}");
        }
    }
}

#[test]
fn question_four_table_has_exact_chords_at_every_second() {
    let setup = Turnaround::CONTEST;
    let table = turn_table(&setup, -100.0, 100.0, 1.0).unwrap();
    for ti in 0..table.times_s.len() {
        for bench in 0..setup.dragon.benches() {
            let chord = (table.position(ti, bench) - table.position(ti, bench + 1)).length();
            assert!((chord - setup.dragon.spacing_m(bench)).abs() <= 1e-12);
        }
        assert_eq!(table.speed_m_s(ti, 0), 1.0);
    }
}

#[test]
fn followers_lie_on_the_coil_in_spiral_or_the_arcs_while_the_head_turns() {
    let setup = Turnaround::CONTEST;
    let motion = setup.motion().unwrap();
    let g = setup.geometry().unwrap();
    for t in [0.0, 3.0, 9.0, 13.0] {
        let f = motion.formation_at(t).unwrap();
        for h in &f.handles()[1..] {
            assert!(
                h.at.segment <= 2,
                "a follower is on the coil-out spiral at {t} s"
            );
            assert!(motion.route.sigma_m(h.at) < t.min(g.length_m()) + 1e-12);
        }
    }
}

#[test]
fn the_turn_starts_on_the_circle_and_ends_at_the_mirror_point() {
    let g = TurnGeometry::contest();
    let route = g.route();
    let start = point_at(&route, 0.0);
    let end = point_at(&route, g.length_m());
    assert!((start - g.entry).length() < 1e-12);
    assert!((end + g.entry).length() < 1e-12);
    assert!((start.length() - 4.5).abs() < 1e-12);
}

#[test]
fn first_jump_sets_in_where_the_second_arc_gets_too_tight() {
    // The contest turn's second arc (r2 = 1.5027 m) is just wide enough for the head bench
    // (2.86 m between handles); k = 3 makes it 1.127 m and the rear handle leaps.
    let c = Turnaround::CONTEST;
    assert!(first_jump(&c).unwrap().is_none());
    let j = first_jump(&c.with_ratio(3.0)).unwrap().unwrap();
    assert_eq!(j.bench, 0);
    // Recomputed independently: the head bench's rear handle moves by far more than its
    // speed allows between two close head positions around the reported place.
    let motion = c.with_ratio(3.0).motion().unwrap();
    let mut f = Formation::new(&c.dragon);
    let mut worst: f64 = 0.0;
    let mut last = None;
    for i in 0..4000 {
        let s = j.front_sigma_m - 0.2 + 1e-4 * i as f64;
        f.place(&motion.route, &motion.dragon, s).unwrap();
        let rear = motion.route.sigma_m(f.handles()[1].at);
        if let Some(prev) = last {
            worst = worst.max(rear - prev);
        }
        last = Some(rear);
    }
    assert!(worst > 0.01, "no leap seen: {worst}");
}

mod shortest_and_max_speed {
    use dragon_core::Formation;
    use dragon_core::solve::max_speed::{max_head_speed, ratio_profile};
    use dragon_core::solve::turnaround::{
        Obstacle, ShortestOptions, Turnaround, first_jump, shortest_turn,
    };
    use dragon_core::{ContactOptions, ContactSearch};

    /// The largest |speed| over every handle at head speed `v`, sampled every `step_m` of
    /// head route position over `[from, to]`, with full formations.
    fn largest_speed(setup: &Turnaround, v: f64, from: f64, to: f64, step_m: f64) -> f64 {
        let motion = setup.motion().unwrap();
        let mut f = Formation::new(&setup.dragon);
        let n = ((to - from) / step_m).ceil() as usize;
        let mut worst: f64 = 0.0;
        for k in 0..=n {
            let s = (from + step_m * k as f64).min(to);
            f.place(&motion.route, &motion.dragon, s).unwrap();
            for h in f.handles() {
                worst = worst.max((h.speed_ratio * v).abs());
            }
        }
        worst
    }

    #[test]
    fn at_v_max_no_handle_exceeds_the_limit_and_just_above_one_does() {
        let setup = Turnaround::CONTEST;
        let m = max_head_speed(&setup, 2.0).unwrap();
        assert!(((m.head_speed_m_s * 1e6).round() / 1e6 - 1.246266).abs() < 1e-9);
        let (from, to) = setup.passage_sigma_m().unwrap();
        // Dense over the passage and beyond it on both spirals.
        let coarse = largest_speed(&setup, m.head_speed_m_s, from - 60.0, to + 60.0, 0.02);
        assert!(coarse <= 2.0 + 1e-9, "{coarse}");
        let near = largest_speed(
            &setup,
            m.head_speed_m_s,
            m.head_sigma_m - 1e-4,
            m.head_sigma_m + 1e-4,
            1e-7,
        );
        assert!(near <= 2.0 + 1e-9, "{near}");
        let above = largest_speed(
            &setup,
            m.head_speed_m_s * (1.0 + 1e-6),
            m.head_sigma_m - 1e-4,
            m.head_sigma_m + 1e-4,
            1e-7,
        );
        assert!(above > 2.0, "{above}");
    }

    #[test]
    fn ratio_table_is_consistent_with_each_profile() {
        let base = Turnaround::CONTEST;
        let mut last = f64::INFINITY;
        for k in [1.0, 1.5, 2.0] {
            let setup = base.with_ratio(k);
            let m = max_head_speed(&setup, 2.0).unwrap();
            let profile = ratio_profile(&setup, 0.01).unwrap();
            let top = profile.iter().map(|p| p.ratio).fold(0.0, f64::max);
            assert!(top <= m.max_ratio + 1e-12);
            assert!(
                top >= m.max_ratio * (1.0 - 1e-3),
                "k {k}: {top} vs {}",
                m.max_ratio
            );
            // A larger first arc leaves a tighter second one, and faster handles.
            assert!(m.head_speed_m_s < last);
            last = m.head_speed_m_s;
        }
        // k = 3: the second arc is too tight for the head bench; speeds are unbounded.
        let e = max_head_speed(&base.with_ratio(3.0), 2.0).unwrap_err();
        assert_eq!(
            e.quantity,
            dragon_core::Quantity::new(dragon_core::Subject::Turnaround, dragon_core::Role::Ratio)
        );
    }

    #[test]
    fn shortest_turn_from_a_wide_circle_is_found_below_half_its_radius() {
        // With equal arcs the turns from r = 7 m stay free of jumps below 3.5 m, half the
        // radius, so the scan goes on below it until the chain jumps (once an error: "free of
        // jumps down to the end of the search range"); the shortest passable turn is the same
        // as from the contest's circle, whatever circle it starts from.
        let equal_arcs = Turnaround::CONTEST.with_ratio(1.0);
        let contest = shortest_turn(&equal_arcs, &ShortestOptions::default()).unwrap();
        let wide = equal_arcs.with_radius(7.0);
        let s = shortest_turn(&wide, &ShortestOptions::default()).unwrap();
        assert!(s.radius_m < 0.5 * wide.radius_m, "{}", s.radius_m);
        assert!(!s.scan.last().unwrap().1, "the scan ends on a jump");
        assert!(
            (s.radius_m - contest.radius_m).abs() <= 2e-7,
            "{} {}",
            s.radius_m,
            contest.radius_m
        );
    }

    #[test]
    fn shortest_turn_is_passable_and_just_below_it_is_not() {
        let setup = Turnaround::CONTEST;
        let s = shortest_turn(&setup, &ShortestOptions::default()).unwrap();
        assert!(s.radius_m < setup.radius_m);
        assert!(s.saving_m > 0.0);
        assert!(s.radius_m - s.blocked_radius_m <= 1e-7 + 1e-12);
        let g = setup.geometry().unwrap();
        assert!((g.length_m() - s.geometry.length_m() - s.saving_m).abs() < 1e-12);
        // At R′: no jump, and no contact over the whole passage (recomputed here).
        let at = setup.with_radius(s.radius_m);
        assert!(first_jump(&at).unwrap().is_none());
        let motion = at.motion().unwrap();
        let (from, to) = at.passage_sigma_m().unwrap();
        let mut search = ContactSearch::new(&setup.dragon);
        let contact = search
            .first_contact(&motion, from, to, &ContactOptions::default())
            .unwrap();
        assert!(contact.is_none(), "{contact:?}");
        // Slightly below: the head bench's rear handle leaps, seen in full formations; at R′
        // it moves on smoothly over the same stretch. Where the contact search cannot certify
        // the passage before the chain jumps (the head bench spans a stretch tighter than half
        // its spacing), the shortest certified turn lies above the jump, and that stretch is
        // the obstacle just below it.
        let Obstacle::Jump(j) = s.obstacle else {
            assert!(
                matches!(s.obstacle, Obstacle::Uncertified { bench: 0, .. }),
                "{:?}",
                s.obstacle
            );
            return;
        };
        // (largest step of the head bench's rear handle, where) over a stretch of head
        // positions, sampled every `step_m`.
        let largest_rear_step = |radius_m: f64, from_m: f64, to_m: f64, step_m: f64| {
            let motion = setup.with_radius(radius_m).motion().unwrap();
            let mut f = Formation::new(&setup.dragon);
            let (mut prev, mut worst): (Option<f64>, (f64, f64)) = (None, (0.0, from_m));
            let n = ((to_m - from_m) / step_m) as usize;
            for i in 0..=n {
                let head = from_m + step_m * i as f64;
                f.place(&motion.route, &motion.dragon, head).unwrap();
                let rear = motion.route.sigma_m(f.handles()[1].at);
                if let Some(p) = prev
                    && (rear - p).abs() > worst.0
                {
                    worst = ((rear - p).abs(), head);
                }
                prev = Some(rear);
            }
            worst
        };
        // A leap stays a leap however finely the head moves; continuous motion, however
        // fast, shrinks with the step. Zoom in twice on the largest step of the rear handle.
        let zoom = |radius_m: f64| {
            let (_, at) =
                largest_rear_step(radius_m, j.front_sigma_m - 0.5, j.front_sigma_m + 0.5, 5e-5);
            let (d1, at1) = largest_rear_step(radius_m, at - 1e-4, at + 1e-4, 1e-8);
            let (d2, _) = largest_rear_step(radius_m, at1 - 2e-8, at1 + 1e-8, 1e-11);
            (d1, d2)
        };
        let (b1, b2) = zoom(s.radius_m - 1e-5);
        assert!(
            b1 > 1e-5 && b2 > 0.5 * b1,
            "no leap below R′: {b1} then {b2}"
        );
        let (a1, a2) = zoom(s.radius_m);
        assert!(a2 < 0.2 * a1, "a leap at R′: {a1} then {a2}");
        // The tighter turn has faster handles.
        let q5 = max_head_speed(&setup, 2.0).unwrap();
        let tight = max_head_speed(&at, 2.0).unwrap();
        assert!(tight.head_speed_m_s < q5.head_speed_m_s);
    }
}

#[test]
fn equal_arcs_allow_the_tightest_turn() {
    // The head bench is stopped by the tighter arc; for a given sum of radii k = 1 makes the
    // tighter arc as wide as it can be, so equal arcs let the tangent points move in furthest.
    use dragon_core::solve::turnaround::{ShortestOptions, shortest_turn};
    let c = Turnaround::CONTEST;
    let r = |k: f64| {
        shortest_turn(&c.with_ratio(k), &ShortestOptions::default())
            .unwrap()
            .radius_m
    };
    let (r09, r10, r11, r20) = (r(0.9), r(1.0), r(1.1), r(2.0));
    assert!(
        r10 < r09 && r10 < r11 && r11 < r20,
        "{r09} {r10} {r11} {r20}"
    );
}

#[test]
fn the_jump_test_of_the_search_agrees_with_the_first_jump_everywhere() {
    // The shortest-turn search asks only whether a turn jumps (`jumps`, which stops at the
    // first sample that shows one); it must say so exactly when `first_jump` finds a jump,
    // on both sides of each ratio's fold and far from it.
    use dragon_core::solve::turnaround::{first_jump, jumps};
    let c = Turnaround::CONTEST;
    let (mut free, mut jumped) = (0, 0);
    for k in [1.0, 2.0, 3.0] {
        for i in 0..=23 {
            let setup = c.with_ratio(k).with_radius(2.3 + 0.1 * i as f64);
            let full = first_jump(&setup).unwrap();
            assert_eq!(
                jumps(&setup).unwrap(),
                full.is_some(),
                "k {k}, r {}",
                setup.radius_m
            );
            if full.is_some() {
                jumped += 1
            } else {
                free += 1
            }
        }
    }
    // Just either side of the k = 2 fold (4.2699976 m to the tolerance of the search).
    for r in [4.2699970, 4.2699975, 4.2699977, 4.2699985] {
        let setup = c.with_radius(r);
        assert_eq!(
            jumps(&setup).unwrap(),
            first_jump(&setup).unwrap().is_some(),
            "r {r}"
        );
    }
    assert!(free > 10 && jumped > 10, "{free} free, {jumped} jumped");
}

#[test]
fn a_guess_of_where_a_turn_jumps_never_changes_whether_it_does() {
    // `jump_seen_on` tries a guessed place first (the shortest-turn search passes where the
    // last radius jumped); right, wrong, for another spacing or off the route, the answer is
    // `first_jump`'s, and a jump it reports is one the full scan confirms at that radius.
    use dragon_core::solve::turnaround::{first_jump, jump_seen_on};
    let c = Turnaround::CONTEST;
    let mut reported = 0;
    for (k, radii) in [
        (2.0, [4.1, 4.25, 4.2699970, 4.2699977, 4.3, 4.5]),
        (1.0, [2.6, 2.8, 2.8342496, 2.8342498, 2.9, 3.5]),
    ] {
        for r in radii {
            let setup = c.with_ratio(k).with_radius(r);
            let geometry = setup.geometry().unwrap();
            let route = geometry.route();
            let (from, to) = (
                0.0,
                geometry.length_m() + 4.0 * setup.dragon.max_spacing_m(),
            );
            let full = first_jump(&setup).unwrap();
            let end = geometry.length_m();
            let (head, body) = (setup.dragon.spacing_m(0), setup.dragon.spacing_m(1));
            for near in [
                None,
                full.map(|j| (j.spacing_m, j.front_sigma_m)),
                Some((head, end + 0.18)),
                Some((head, end + 0.27)),
                Some((body, end)),
                Some((head, -50.0)),
                Some((0.5, end)),
            ] {
                let seen = jump_seen_on(&route, &setup.dragon, from, to, near);
                assert_eq!(
                    seen.is_some(),
                    full.is_some(),
                    "k {k}, r {r}, near {near:?}"
                );
                if let (Some((spacing, _)), Some(_)) = (seen, near) {
                    assert!(spacing == head || spacing == body);
                    reported += 1;
                }
            }
        }
    }
    assert!(reported > 0);
}
