//! `fit` held to what it claims: each figure's fitted route, performed again from its own
//! configuration, fits with no contact; 1 % larger, no placement tried fits; every trial's
//! verdict agrees with the full performance of that trial's route; and a placed check (the
//! footprint moved, the obstacles moved back) finds the same distances as the check of the
//! route actually moved.

use dragon_answers::fit::{Family, Fitting};
use dragon_answers::{FitFor, FitQuestion, PerformQuestion, Question, Quiet};
use dragon_core::DVec2;
use dragon_core::solve::hall_placement::{HallPlacement, placed_gaps};
use dragon_core::solve::perform::perform;
use dragon_core::solve::venue::{VenueCheck, VenueGap};
use dragon_io::Config;

fn hall(benches: usize, width_m: f64, depth_m: f64, obstacles: &str) -> Config {
    Config::from_toml(
        &format!(
            "[dragon]\nbenches = {benches}\n[venue]\nwidth_m = {width_m}\ndepth_m = {depth_m}\n\
             clearance_m = 0.5\nobstacles = [{obstacles}]\n"
        ),
        "test",
    )
    .unwrap()
}

/// The full performance of a route: whether it fits the hall with no contact and no jump.
fn performs_inside(config: &Config) -> bool {
    let p = PerformQuestion.solve(config, &Quiet).unwrap();
    p.report.windows.is_empty()
        && p.report.chain_jump.is_none()
        && p.venue.as_ref().is_some_and(|v| v.fits())
}

/// The full venue check of `config` as performed.
fn venue_check(config: &Config) -> VenueCheck {
    PerformQuestion
        .solve(config, &Quiet)
        .unwrap()
        .venue
        .unwrap()
        .check
}

/// Each of `gaps`, found for a placement, is the gap the full check of `moved`, the route so
/// placed, finds, to 2e-6 m.
fn assert_gaps_are_the_moved_routes(gaps: &[VenueGap], moved: &Config, label: &str) {
    let check = venue_check(moved);
    for (a, b) in gaps.iter().zip(&check.gaps) {
        assert_eq!(a.against, b.against);
        assert!(
            (a.distance_m - b.distance_m).abs() < 2e-6,
            "{label}, {}: placed {} moved {}",
            a.against,
            a.distance_m,
            b.distance_m
        );
    }
}

#[test]
fn every_figure_fits_as_fitted_and_not_one_percent_larger() {
    // The double spiral's two coils side by side need a large hall.
    for (figure, width_m, depth_m) in [
        (Family::Circle, 24.0, 20.0),
        (Family::Serpentine { lanes: 3 }, 24.0, 20.0),
        (Family::Eight, 24.0, 20.0),
        (Family::Coil, 24.0, 20.0),
        (Family::DoubleSpiral, 48.0, 30.0),
    ] {
        let config = hall(8, width_m, depth_m, "");
        let q = FitQuestion {
            figure: Some(figure),
            wanted: FitFor::Scale,
            rotate: false,
            through_door: false,
        };
        let answer = q.solve(&config, &Quiet).unwrap();
        let f = answer
            .fitted
            .as_ref()
            .unwrap_or_else(|| panic!("{figure:?}: {}", answer.sentence()));
        assert!(performs_inside(&f.config), "{figure:?} as fitted");
        assert!(f.margin_m() >= 0.0);
        let route = figure.unit_route();
        let venue = config.venue().unwrap().unwrap();
        let fitting = Fitting {
            config: &config,
            route: &route,
            venue: &venue,
            rotate: false,
            door: None,
        };
        let larger = fitting.trial(f.scale * 1.01, 8, "test");
        assert!(!larger.fits, "{figure:?} 1 % larger: {larger:?}");
    }
}

#[test]
fn every_trial_agrees_with_the_performance_of_its_route() {
    // Turned to any angle as well: the pillar is then taken into the turned route's frame.
    for rotate in [false, true] {
        every_trial_agrees(rotate);
    }
}

fn every_trial_agrees(rotate: bool) {
    let config = hall(8, 12.0, 10.0, "{ x_m = 6.0, y_m = 5.0, radius_m = 0.4 }");
    let q = FitQuestion {
        figure: Some(Family::Serpentine { lanes: 3 }),
        wanted: FitFor::Scale,
        rotate,
        through_door: false,
    };
    let answer = q.solve(&config, &Quiet).unwrap();
    let route = Family::Serpentine { lanes: 3 }.unit_route();
    let venue = config.venue().unwrap().unwrap();
    let fitting = Fitting {
        config: &config,
        route: &route,
        venue: &venue,
        rotate,
        door: None,
    };
    let mut checked = 0;
    for t in answer.trials.iter().filter(|t| t.placement.is_some()) {
        let placed = fitting
            .config_at(t.scale, t.benches, &t.placement.unwrap())
            .unwrap();
        let p = PerformQuestion.solve(&placed, &Quiet).unwrap();
        assert_eq!(p.report.windows.len(), t.contacts, "{t:?}");
        assert_eq!(
            p.report.chain_jump.is_some(),
            t.chain_jump.is_some(),
            "{t:?}"
        );
        let v = p.venue.as_ref().unwrap();
        if t.margin_certified {
            assert_eq!(
                v.fits(),
                t.margin_m.unwrap() >= 0.0,
                "{t:?}: {}",
                v.check.margin_m
            );
        } else {
            // An uncertified margin is a sampled distance: the true one is no larger.
            assert!(v.check.margin_m <= t.margin_m.unwrap() + 1e-6, "{t:?}");
        }
        assert_eq!(t.fits, performs_inside(&placed), "{t:?}");
        checked += 1;
    }
    assert!(checked >= 10, "{checked} trials");
    if rotate {
        assert!(
            answer
                .trials
                .iter()
                .any(|t| t.placement.is_some_and(|p| p.tilt_rad > 0.0)),
            "some trial is turned off the quarter turns"
        );
    }
}

#[test]
fn a_placed_check_equals_the_check_of_the_moved_route() {
    let config = hall(
        6,
        14.0,
        11.0,
        "{ x_m = 5.0, y_m = 4.0, radius_m = 0.3 }, { x_m = 8.0, y_m = 6.0, width_m = 2.0, depth_m = 1.5 }",
    );
    let route = Family::Eight.unit_route();
    let venue = config.venue().unwrap().unwrap();
    let fitting = Fitting {
        config: &config,
        route: &route,
        venue: &venue,
        rotate: false,
        door: None,
    };
    let at_origin = fitting.config_at(2.0, 6, &HallPlacement::IDENTITY).unwrap();
    let p = at_origin.performance().unwrap();
    let report = perform(&p, &mut |_, _| {}).unwrap();
    let motion = p.motion();
    let (s0, s1) = report.span_sigma_m(&motion);
    let found = report.footprint_found();
    for quarter_turns in 0..4 {
        let placement = HallPlacement {
            quarter_turns,
            offset_m: DVec2::new(7.0, 5.5),
            ..HallPlacement::IDENTITY
        };
        let gaps = placed_gaps(&motion, s0, s1, &venue, &found, &placement, f64::INFINITY).unwrap();
        // Stopped at the clearance, each obstacle's search still decides which side of it
        // the least distance lies on, and below it gives the distance itself.
        let floored = placed_gaps(
            &motion,
            s0,
            s1,
            &venue,
            &found,
            &placement,
            venue.clearance_m,
        )
        .unwrap();
        for (exact, quick) in gaps.iter().zip(&floored) {
            if exact.distance_m >= venue.clearance_m {
                assert!(quick.distance_m >= venue.clearance_m, "{exact:?} {quick:?}");
            } else {
                assert!(
                    (exact.distance_m - quick.distance_m).abs() < 2e-6,
                    "{exact:?} {quick:?}"
                );
            }
        }
        let moved = fitting.config_at(2.0, 6, &placement).unwrap();
        assert_gaps_are_the_moved_routes(&gaps, &moved, &format!("{quarter_turns} quarter turns"));
    }
}

#[test]
fn the_most_benches_fit_and_one_more_does_not() {
    let config = hall(10, 16.0, 12.0, "");
    let mut c = config.clone();
    c.route = Some(
        Family::Serpentine { lanes: 3 }
            .unit_route()
            .placed(
                9.0,
                &HallPlacement {
                    quarter_turns: 0,
                    offset_m: DVec2::new(2.0, 3.0),
                    ..HallPlacement::IDENTITY
                },
            )
            .unwrap(),
    );
    let q = FitQuestion {
        figure: None,
        wanted: FitFor::MostBenches,
        rotate: false,
        through_door: false,
    };
    let answer = q.solve(&c, &Quiet).unwrap();
    let f = answer.fitted.as_ref().expect("some dragon fits");
    assert!(performs_inside(&f.config));
    let more = answer.trials.iter().find(|t| t.benches == f.benches + 1);
    if let Some(t) = more {
        assert!(!t.fits, "{t:?}");
    }
}

#[test]
fn turning_freely_fits_a_long_serpentine_larger_than_any_quarter_turn() {
    let config = hall(12, 14.0, 12.0, "");
    let figure = Family::Serpentine { lanes: 2 };
    let fit = |rotate| {
        FitQuestion {
            figure: Some(figure),
            wanted: FitFor::Scale,
            rotate,
            through_door: false,
        }
        .solve(&config, &Quiet)
        .unwrap()
        .fitted
        .expect("it fits")
    };
    let (square, free) = (fit(false), fit(true));
    assert!(
        free.scale > 1.05 * square.scale,
        "{} {}",
        free.scale,
        square.scale
    );
    // Turning freely searches every scale the quarter turns search, and more.
    let scales = |rotate| {
        let q = FitQuestion {
            figure: Some(figure),
            wanted: FitFor::Scale,
            rotate,
            through_door: false,
        }
        .solve(&config, &Quiet)
        .unwrap();
        q.trials
            .iter()
            .map(|t| t.scale.to_bits())
            .collect::<Vec<_>>()
    };
    let (square_scales, free_scales) = (scales(false), scales(true));
    assert!(
        square_scales.iter().all(|s| free_scales.contains(s)),
        "every quarter-turn scale is tried turned too"
    );
    assert!(free.placement.tilt_rad > 0.0, "{:?}", free.placement);
    assert!(performs_inside(&free.config), "as fitted, turned");
    let venue = config.venue().unwrap().unwrap();
    let route = figure.unit_route();
    let fitting = Fitting {
        config: &config,
        route: &route,
        venue: &venue,
        rotate: true,
        door: None,
    };
    // 1 % larger: no rotation tried fits, and at the fitted one the footprint itself is
    // wider or deeper than the room the walls leave, wherever it is shifted.
    let larger = fitting.trial(free.scale * 1.01, 12, "test");
    assert!(!larger.fits, "1 % larger: {larger:?}");
    let turned = fitting
        .config_at(free.scale * 1.01, 12, &free.placement.tilt())
        .unwrap();
    let p = turned.performance().unwrap();
    let (w, d) = perform(&p, &mut |_, _| {}).unwrap().footprint.size_m();
    let (w, d) = if free.placement.quarter_turns % 2 == 1 {
        (d, w)
    } else {
        (w, d)
    };
    let c = venue.clearance_m;
    assert!(
        w > venue.width_m - 2.0 * c || d > venue.depth_m - 2.0 * c,
        "{w} × {d}"
    );
}

#[test]
fn a_turned_trial_keeps_the_margin_the_check_of_the_turned_route_finds() {
    let config = hall(12, 14.0, 12.0, "");
    let route = Family::Serpentine { lanes: 2 }.unit_route();
    let venue = config.venue().unwrap().unwrap();
    let fitting = Fitting {
        config: &config,
        route: &route,
        venue: &venue,
        rotate: true,
        door: None,
    };
    for scale in [9.0, 11.0, 11.5] {
        let t = fitting.trial(scale, 12, "test");
        let placement = t.placement.unwrap();
        assert!(t.margin_certified, "{t:?}");
        let moved = fitting.config_at(scale, 12, &placement).unwrap();
        let check = venue_check(&moved);
        let margin = t.margin_m.unwrap();
        assert!(
            (margin - check.margin_m).abs() < 2e-6,
            "{scale}: trial {margin} check {}",
            check.margin_m
        );
    }
}

#[test]
fn a_tilted_placed_check_equals_the_check_of_the_moved_route() {
    let config = hall(
        6,
        14.0,
        11.0,
        "{ x_m = 5.0, y_m = 4.0, radius_m = 0.3 }, { x_m = 8.0, y_m = 6.0, width_m = 2.0, depth_m = 1.5 }",
    );
    let route = Family::Eight.unit_route();
    let venue = config.venue().unwrap().unwrap();
    let fitting = Fitting {
        config: &config,
        route: &route,
        venue: &venue,
        rotate: true,
        door: None,
    };
    for rotation_deg in [23.0, 137.0] {
        let placement = HallPlacement::turned(f64::to_radians(rotation_deg), DVec2::new(7.0, 5.5));
        let tilted = fitting.config_at(2.0, 6, &placement.tilt()).unwrap();
        let p = tilted.performance().unwrap();
        let report = perform(&p, &mut |_, _| {}).unwrap();
        let motion = p.motion();
        let (s0, s1) = report.span_sigma_m(&motion);
        let found = report.footprint_found();
        let gaps = placed_gaps(&motion, s0, s1, &venue, &found, &placement, f64::INFINITY).unwrap();
        let moved = fitting.config_at(2.0, 6, &placement).unwrap();
        assert_gaps_are_the_moved_routes(&gaps, &moved, &format!("{rotation_deg}°"));
    }
}

#[test]
fn a_figure_through_the_door_starts_in_the_doorway_and_performs_inside_the_hall() {
    let config = Config::from_toml(
        "[dragon]\nbenches = 12\n[venue]\nwidth_m = 14.0\ndepth_m = 12.0\nclearance_m = 0.5\n\
         entrance = { x_m = 2.5, y_m = 0.0, width_m = 2.5 }\n",
        "test",
    )
    .unwrap();
    let figure = Family::Serpentine { lanes: 2 };
    let answer = FitQuestion {
        figure: Some(figure),
        wanted: FitFor::Scale,
        rotate: false,
        through_door: true,
    }
    .solve(&config, &Quiet)
    .unwrap();
    let f = answer.fitted.as_ref().expect("it fits through the door");
    let route = f.config.route.as_ref().unwrap();
    assert_eq!(route.start_at, dragon_io::route::Placement::Entrance);
    assert!((DVec2::from(route.start) - DVec2::new(2.5, 0.0)).length() < 1e-9);
    assert!(f.lead_in_m.is_some());
    assert!(performs_inside(&f.config), "as fitted, through the door");
    let toml = dragon_answers::fit::files::fit_toml(&answer, f).unwrap();
    assert!(toml.contains("start_at = \"entrance\""), "{toml}");
    let venue = config.venue().unwrap().unwrap();
    let unit = figure.unit_route();
    let fitting = Fitting {
        config: &config,
        route: &unit,
        venue: &venue,
        rotate: false,
        door: dragon_answers::fit::Door::of(&venue),
    };
    let larger = fitting.trial(f.scale * 1.01, 12, "test");
    assert!(!larger.fits, "1 % larger: {larger:?}");
}
