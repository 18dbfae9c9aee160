//! What the plan counts as the plaza: every bench while both its handles are on the marked
//! route, between its start (J1) and its end, at every moment of the span.
//!
//! The performance's own footprint ([`PerformReport::footprint`]) also holds the run-up, the
//! whole dragon lined up on the route's continuation behind the start, and the run-out, the
//! head walking off past the end until the tail arrives. For a dragon much longer than its
//! route those two straight or coiling tails are most of the box, though nobody stakes them
//! out. The plan counts only what is performed on the staked route, draws the run-up and the
//! run-out dashed as far as the sheet reaches, and says how long each is.
//!
//! The box is sampled every [`FOOTPRINT_STEP_M`] of head travel and widened by how far a
//! corner can move in a whole sample (not half): a bench is counted from the first sample
//! with both handles on the route, which may be up to one sample after it got there. The plan
//! then takes the overlap of this box and the performance's: each holds every counted outline.
//!
//! [`PerformReport::footprint`]: dragon_core::solve::perform::PerformReport::footprint

use dragon_core::BenchMotion;
use dragon_core::solve::perform::{FOOTPRINT_STEP_M, Footprint};
use dragon_core::{ContactOptions, Formation, Motion, PlaceError};

/// The box of every bench outline with both handles on the route between its start and end,
/// with the head between route σ `s0_m` and `s1_m`; `None` when no bench is ever wholly on
/// the route (a route shorter than every bench).
pub fn on_route_footprint(
    motion: &Motion,
    s0_m: f64,
    s1_m: f64,
) -> Result<Option<Footprint>, PlaceError> {
    let route = &motion.route;
    let dragon = &motion.dragon;
    let (start, end) = (route.sigma_start_m(), route.sigma_end_m());
    let n = ((s1_m - s0_m) / FOOTPRINT_STEP_M).ceil().max(1.0) as usize;
    let step = (s1_m - s0_m) / n as f64;
    let mut f = Formation::new(dragon);
    let mut b = Footprint {
        min_x_m: f64::INFINITY,
        max_x_m: f64::NEG_INFINITY,
        min_y_m: f64::INFINITY,
        max_y_m: f64::NEG_INFINITY,
    };
    // Fastest corner of a counted bench, per metre of head travel.
    let mut corner_rate = 0.0_f64;
    let on_route = |sigma: f64| (start - 1e-9..=end + 1e-9).contains(&sigma);
    for k in 0..=n {
        f.place(route, dragon, s0_m + step * k as f64)?;
        let h = f.handles();
        for bench in 0..dragon.benches() {
            if !(on_route(route.sigma_m(h[bench].at)) && on_route(route.sigma_m(h[bench + 1].at))) {
                continue;
            }
            let outline = f.outline(dragon, bench);
            for c in outline.corners() {
                b.min_x_m = b.min_x_m.min(c.x);
                b.max_x_m = b.max_x_m.max(c.x);
                b.min_y_m = b.min_y_m.min(c.y);
                b.max_y_m = b.max_y_m.max(c.y);
            }
            let m = BenchMotion::of(&h[bench], &h[bench + 1], &outline, 1.0);
            corner_rate = corner_rate.max(m.point_speed_bound());
        }
    }
    if !b.min_x_m.is_finite() {
        return Ok(None);
    }
    let pad = ContactOptions::default().safety * corner_rate * step;
    b.min_x_m -= pad;
    b.min_y_m -= pad;
    b.max_x_m += pad;
    b.max_y_m += pad;
    Ok(Some(b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use dragon_core::{DVec2, Dragon};
    use dragon_core::{RouteDescription, SegmentShape};

    #[test]
    fn a_straight_route_counts_the_benches_on_it_and_not_the_run_up() {
        let route = RouteDescription {
            start_m: DVec2::ZERO,
            heading_deg: 0.0,
            segments: vec![SegmentShape::Line { length_m: 30.0 }],
        }
        .build()
        .unwrap();
        let dragon = Dragon::new(10, 3.41, 2.2, 0.3, 0.275).unwrap();
        let motion = Motion {
            route: route.clone(),
            dragon,
            head_sigma_at_zero_m: route.sigma_start_m(),
            head_speed_m_s: 1.0,
        };
        let s0 = route.sigma_start_m();
        let f = on_route_footprint(&motion, s0, s0 + 60.0).unwrap().unwrap();
        // The benches stand on y = 0, 0.3 m wide, from x = -0.275 (a board's end before its
        // first hole at the start) to 30.275: the run-up at x < 0 and the run-out past 30 m
        // are not counted. The box holds that, widened by at most one sample's corner travel
        // (0.1 m, times the safety factor).
        let pad = 1.1 * FOOTPRINT_STEP_M + 1e-9;
        for (what, got, exact) in [
            ("min x", -f.min_x_m, 0.275),
            ("max x", f.max_x_m, 30.275),
            ("min y", -f.min_y_m, 0.15),
            ("max y", f.max_y_m, 0.15),
        ] {
            assert!(got >= exact - 1e-9 && got <= exact + pad, "{what}: {f:?}");
        }
    }
}
