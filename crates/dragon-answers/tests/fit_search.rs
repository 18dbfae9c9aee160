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
        };
        let larger = fitting.trial(f.scale * 1.01, 8, "test");
        assert!(!larger.fits, "{figure:?} 1 % larger: {larger:?}");
    }
}

#[test]
fn every_trial_agrees_with_the_performance_of_its_route() {
    let config = hall(8, 12.0, 10.0, "{ x_m = 6.0, y_m = 5.0, radius_m = 0.4 }");
    let q = FitQuestion {
        figure: Some(Family::Serpentine { lanes: 3 }),
        wanted: FitFor::Scale,
    };
    let answer = q.solve(&config, &Quiet).unwrap();
    let route = Family::Serpentine { lanes: 3 }.unit_route();
    let venue = config.venue().unwrap().unwrap();
    let fitting = Fitting {
        config: &config,
        route: &route,
        venue: &venue,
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
        let check = PerformQuestion
            .solve(&moved, &Quiet)
            .unwrap()
            .venue
            .unwrap()
            .check;
        for (a, b) in gaps.iter().zip(&check.gaps) {
            assert_eq!(a.against, b.against);
            assert!(
                (a.distance_m - b.distance_m).abs() < 2e-6,
                "{quarter_turns} quarter turns, {}: placed {} moved {}",
                a.against,
                a.distance_m,
                b.distance_m
            );
        }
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
                },
            )
            .unwrap(),
    );
    let q = FitQuestion {
        figure: None,
        wanted: FitFor::MostBenches,
    };
    let answer = q.solve(&c, &Quiet).unwrap();
    let f = answer.fitted.as_ref().expect("some dragon fits");
    assert!(performs_inside(&f.config));
    let more = answer.trials.iter().find(|t| t.benches == f.benches + 1);
    if let Some(t) = more {
        assert!(!t.fits, "{t:?}");
    }
}
