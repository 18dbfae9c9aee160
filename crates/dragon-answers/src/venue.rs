//! The performance checked against its hall (`[venue]`): whether every bench outline keeps
//! the clearance from every wall and obstacle over the span, the margin by which it does or
//! does not, what comes nearest, and every wall or obstacle the dragon comes within the
//! clearance of, with when. Asked once here; `perform` and `floor-plan` carry the same answer
//! as their `venue`.

use dragon_core::solve::footprint::{FootprintFound, footprint};
use dragon_core::solve::perform::{PerformReport, Performance};
use dragon_core::solve::venue::{Venue, VenueCheck, VenueGap, venue_check};
use dragon_io::Config;
use serde::{Serialize, Serializer};

use crate::perform::{PerformQuestion, perform_problem};
use crate::problem::Problem;
use crate::question::{Progress, Question};
use crate::report::{Form, Report};

/// The performance of the route in force checked against the configuration's `[venue]`.
#[derive(Clone, Copy, Debug, Default)]
pub struct VenueQuestion;

/// The check, with what it was made of.
#[derive(Clone, Debug, PartialEq)]
pub struct VenueAnswer {
    /// The hall.
    pub venue: Venue,
    /// What the check found.
    pub check: VenueCheck,
    /// Head σ to time and station.
    head_sigma_at_zero_m: f64,
    head_speed_m_s: f64,
    route_start_m: f64,
}

impl VenueAnswer {
    /// Check the performance `p`, whose analysis is `report`, against `venue`; the walls come
    /// from the report's footprint, so only the obstacles are searched again.
    pub fn new(p: &Performance, report: &PerformReport, venue: Venue) -> Result<Self, Problem> {
        let motion = p.motion();
        let (s0, s1) = report.span_sigma_m(&motion);
        let found = report.footprint_found();
        Self::checked(p, s0, s1, &found, venue)
    }

    /// Check the performance `p` over its span against `venue` when no analysis of it is at
    /// hand (the tempo plan): the footprint is found first, as `perform` finds it, then the
    /// obstacles; the same answer as [`VenueAnswer::new`] on `perform`'s report.
    pub fn over_span(p: &Performance, venue: Venue) -> Result<Self, Problem> {
        let (t0, t1) = p.span_s().map_err(perform_problem)?;
        let motion = p.motion();
        let (s0, s1) = (motion.head_sigma_m(t0), motion.head_sigma_m(t1));
        let found = footprint(&motion, s0, s1).map_err(|e| perform_problem(e.into()))?;
        Self::checked(p, s0, s1, &found, venue)
    }

    fn checked(
        p: &Performance,
        s0: f64,
        s1: f64,
        found: &FootprintFound,
        venue: Venue,
    ) -> Result<Self, Problem> {
        let motion = p.motion();
        let check =
            venue_check(&motion, s0, s1, &venue, found).map_err(|e| perform_problem(e.into()))?;
        Ok(Self {
            venue,
            check,
            head_sigma_at_zero_m: motion.head_sigma_at_zero_m,
            head_speed_m_s: motion.head_speed_m_s,
            route_start_m: p.route.sigma_start_m(),
        })
    }

    /// Whether the dragon keeps its clearance throughout.
    pub fn fits(&self) -> bool {
        self.check.fits()
    }

    fn time_s(&self, sigma_m: f64) -> f64 {
        (sigma_m - self.head_sigma_at_zero_m) / self.head_speed_m_s
    }

    /// The one-line warning of a dragon that does not keep its clearance, or `None`.
    pub fn warning(&self) -> Option<String> {
        if self.fits() {
            return None;
        }
        let w = &self.check.worst;
        Some(format!(
            "the dragon does not fit the {} m × {} m hall with {} m clearance: margin {:.6} m, bench {} at t = {:.3} s against {}",
            self.venue.width_m,
            self.venue.depth_m,
            self.venue.clearance_m,
            self.check.margin_m,
            w.bench + 1,
            self.time_s(w.head_sigma_m),
            w.against
        ))
    }

    /// The summary lines of the human report.
    pub fn lines(&self) -> String {
        use std::fmt::Write as _;
        let v = &self.venue;
        let c = &self.check;
        let w = &c.worst;
        let mut out = format!(
            "Venue {} m × {} m, clearance {} m: {}, margin {:.6} m (bench {}, corner {}, at t = {:.6} s, head station {:.3} m, against {})\n",
            v.width_m,
            v.depth_m,
            v.clearance_m,
            if c.fits() { "fits" } else { "does NOT fit" },
            c.margin_m,
            w.bench + 1,
            w.corner,
            self.time_s(w.head_sigma_m),
            w.head_sigma_m - self.route_start_m,
            w.against
        );
        for t in &c.touches {
            let _ = writeln!(
                out,
                "  within the clearance of {} from t = {:.3} s to {:.3} s",
                t.against,
                self.time_s(t.from_sigma_m),
                self.time_s(t.to_sigma_m)
            );
        }
        out
    }
}

impl Question for VenueQuestion {
    type Answer = VenueAnswer;
    const NAME: &'static str = "venue";

    fn steps(&self) -> Option<(u64, &'static str)> {
        PerformQuestion.steps()
    }

    fn solve(&self, config: &Config, progress: &dyn Progress) -> Result<VenueAnswer, Problem> {
        if config.venue.is_none() {
            return Err(Problem::bad_input(
                "venue",
                "the configuration has no [venue] to check against",
            ));
        }
        PerformQuestion
            .solve(config, progress)?
            .venue
            .ok_or_else(|| Problem::failure("the performance was not checked against its venue"))
    }
}

/// The closest approach: which bench and corner, when, where the head is, and to what.
#[derive(Serialize)]
struct WorstDocument {
    bench: usize,
    corner: usize,
    time_s: f64,
    station_m: f64,
    against: String,
    distance_m: f64,
}

#[derive(Serialize)]
struct GapDocument {
    against: String,
    distance_m: f64,
    time_s: f64,
    bench: usize,
    within_m: f64,
}

#[derive(Serialize)]
struct TouchDocument {
    against: String,
    from_s: f64,
    to_s: f64,
}

#[derive(Serialize)]
struct VenueDocument {
    width_m: f64,
    depth_m: f64,
    clearance_m: f64,
    fits: bool,
    margin_m: f64,
    worst: WorstDocument,
    gaps: Vec<GapDocument>,
    touches: Vec<TouchDocument>,
}

impl VenueAnswer {
    fn worst(&self, g: &VenueGap) -> WorstDocument {
        WorstDocument {
            bench: g.bench + 1,
            corner: g.corner,
            time_s: self.time_s(g.head_sigma_m),
            station_m: g.head_sigma_m - self.route_start_m,
            against: g.against.to_string(),
            distance_m: g.distance_m,
        }
    }
}

impl Serialize for VenueAnswer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let c = &self.check;
        VenueDocument {
            width_m: self.venue.width_m,
            depth_m: self.venue.depth_m,
            clearance_m: self.venue.clearance_m,
            fits: c.fits(),
            margin_m: c.margin_m,
            worst: self.worst(&c.worst),
            gaps: c
                .gaps
                .iter()
                .map(|g| GapDocument {
                    against: g.against.to_string(),
                    distance_m: g.distance_m,
                    time_s: self.time_s(g.head_sigma_m),
                    bench: g.bench + 1,
                    within_m: g.undershoot_m,
                })
                .collect(),
            touches: c
                .touches
                .iter()
                .map(|t| TouchDocument {
                    against: t.against.to_string(),
                    from_s: self.time_s(t.from_sigma_m),
                    to_s: self.time_s(t.to_sigma_m),
                })
                .collect(),
        }
        .serialize(s)
    }
}

impl Report for VenueAnswer {
    fn title(&self) -> String {
        "Venue check".into()
    }

    fn headline(&self) -> String {
        format!(
            "{}, margin {:.6} m",
            if self.fits() { "fits" } else { "does not fit" },
            self.check.margin_m
        )
    }

    fn report(&self, _: Form) -> String {
        self.lines()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::question::{Quiet, document};

    const HALL: &str = r#"
        [dragon]
        benches = 12
        [venue]
        width_m = 40.0
        depth_m = 30.0
        clearance_m = 1.0
        obstacles = [{ x_m = 20.0, y_m = 13.0, radius_m = 0.5 }]
        [route]
        start = [2.0, 15.0]
        [[route.segment]]
        kind = "line"
        length_m = 30.0
    "#;

    #[test]
    fn a_pillar_beside_a_straight_route_is_passed_at_its_distance() {
        let config = Config::from_toml(HALL, "hall.toml").unwrap();
        let answer = VenueQuestion.solve(&config, &Quiet).unwrap();
        let doc = document(&answer).unwrap();
        // The benches run along y = 15, 0.15 m either side: the pillar's edge is 2 − 0.5 −
        // 0.15 m from their near side. The line-up behind the start runs out of the hall.
        let pillar = doc["gaps"]
            .as_array()
            .unwrap()
            .iter()
            .find(|g| g["against"] == "obstacle[1]")
            .unwrap();
        assert!(
            (pillar["distance_m"].as_f64().unwrap() - 1.35).abs() < 1e-6,
            "{pillar}"
        );
        assert_eq!(doc["fits"], false, "{doc}");
        assert_eq!(doc["worst"]["against"], "wall:west", "{doc}");
        assert!(doc["margin_m"].as_f64().unwrap() < 0.0);
    }
}
