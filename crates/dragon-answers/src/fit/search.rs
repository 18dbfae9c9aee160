//! The search of `dragon fit`: one trial is a route at one scale with one number of benches,
//! performed in full (contacts, chain jumps, speeds, footprint) and then placed in the hall as
//! well as it goes, and the search is the trials that find the largest scale, or the most
//! benches, that fit.
//!
//! **Placement.** A rigid motion of the route changes no contact, jump or speed, so a trial
//! is performed once, in the route's own frame, and placed afterwards ([`HallPlacement`]): in
//! each of the four quarter turns the footprint is centred in the hall, which is the best
//! shift against the walls alone, and when the hall has obstacles a grid of
//! [`GRID`] × [`GRID`] shifts over the room the walls leave is tried as well. Each placement's
//! margin is the certified least distance of [`placed_gaps`], so the margin of the placement
//! kept is exact to the venue check's 1e-6 m; the grid only chooses which placement that is.
//!
//! **Scale.** Fitting is not monotone in scale: a tight figure collides or its chain jumps, a
//! large one meets the walls, and between them contacts can come and go. So the search first
//! scans [`SCAN_TRIALS`] scales spaced evenly in ratio from the least that holds the dragon to
//! a little past the largest whose route box fits the hall; then every fitting scan trial
//! followed by one that does not opens a stretch, refined by trisection until the fitting end
//! and the failing end differ by less than [`SCALE_TOL`] in ratio. A stretch whose middle
//! third fails while its upper third fits is followed upwards, so a gap inside a stretch does
//! not end the search early. The answer is the largest fitting scale of any stretch, and it
//! is checked again, in full, as the route the user gets. What the scan cannot see is a
//! fitting island narrower than its spacing between two failing scan trials.

use dragon_core::solve::footprint::FootprintFound;
use dragon_core::solve::hall_placement::{HallPlacement, SampledOutlines, placed_gaps};
use dragon_core::solve::perform::{PerformError, perform};
use dragon_core::solve::venue::Venue;
use dragon_core::{DVec2, Dragon};
use dragon_io::Config;
use dragon_io::route::{Placement, RouteConfig};
use rayon::prelude::*;
use serde::Serialize;

use crate::perform::perform_problem;
use crate::problem::Problem;
use crate::question::Progress;

/// Scales tried before refining.
pub const SCAN_TRIALS: usize = 16;

/// The refined stretch's width, as a ratio less one: the fitting scale is within 1e-4 of
/// one that does not fit.
pub const SCALE_TOL: f64 = 1e-4;

/// Shifts tried along each axis when the hall has obstacles.
pub const GRID: usize = 7;

/// Placements, best estimate first, given the certified search before a trial is called
/// one that does not fit.
pub const CERTIFIED_PLACEMENTS: usize = 3;

/// The most benches `--benches max` tries.
pub const MAX_BENCHES_TRIED: usize = 300;

/// What a trial found.
#[derive(Clone, Debug, Serialize)]
pub struct Trial {
    /// The route's scale.
    pub scale: f64,
    /// Benches.
    pub benches: usize,
    /// `scan`, `refine`, `benches` or `final`.
    pub stage: &'static str,
    /// Whether it fits: placed inside the hall with its clearance, no contact, no jump.
    pub fits: bool,
    /// The best placement's margin (least distance less the clearance), when the dragon
    /// could stand on the route.
    pub margin_m: Option<f64>,
    /// Whether its sign is certified: the footprint's exact margin when the hall has no
    /// obstacles; with obstacles, the certified search, stopped once it has shown the
    /// clearance kept (a positive margin is then one attained, the true one between 0 and
    /// it). `false` where a contact, a jump or a sampled obstacle distance below the
    /// clearance already rules the trial out: the margin is then the sampled upper bound.
    pub margin_certified: bool,
    /// What sets that margin (`wall:west`, `obstacle[2]`).
    pub against: Option<String>,
    /// The placement that attains it.
    #[serde(skip)]
    pub placement: Option<HallPlacement>,
    /// Contact windows over the span.
    pub contacts: usize,
    /// The bench (1-based) that cannot follow, if the chain jumps.
    pub chain_jump: Option<usize>,
    /// The largest head speed under the handle limit, unless the chain jumps.
    pub head_speed_limit_m_s: Option<f64>,
    /// Why the dragon could not be performed at all, if it could not.
    pub cannot: Option<String>,
}

impl Trial {
    fn cannot(scale: f64, benches: usize, stage: &'static str, why: String) -> Self {
        Self {
            scale,
            benches,
            stage,
            fits: false,
            margin_m: None,
            margin_certified: false,
            against: None,
            placement: None,
            contacts: 0,
            chain_jump: None,
            head_speed_limit_m_s: None,
            cannot: Some(why),
        }
    }

    /// The rotation of its placement, degrees.
    pub fn rotation_deg(&self) -> Option<f64> {
        self.placement.map(|p| p.rotation_deg())
    }

    /// The shift of its placement.
    pub fn offset_m(&self) -> Option<DVec2> {
        self.placement.map(|p| p.offset_m)
    }
}

/// The figure being fitted: the configuration (its dragon and `[venue]`), the route at scale
/// 1 and the hall.
pub struct Fitting<'a> {
    /// The configuration whose route is replaced.
    pub config: &'a Config,
    /// The route at scale 1.
    pub route: &'a RouteConfig,
    /// The hall.
    pub venue: &'a Venue,
}

/// The length along its handles of a dragon of `benches` benches shaped like `config`'s.
pub fn dragon_length_m(config: &Config, benches: usize) -> Result<f64, Problem> {
    let d: Dragon = with_benches(config, benches).dragon()?;
    Ok((0..d.benches()).map(|k| d.spacing_m(k)).sum())
}

fn with_benches(config: &Config, benches: usize) -> Config {
    let mut c = config.clone();
    c.dragon.benches = benches as i64;
    c
}

impl Fitting<'_> {
    /// The configuration of the route at `scale` with `benches` benches, placed by
    /// `placement`.
    pub fn config_at(
        &self,
        scale: f64,
        benches: usize,
        placement: &HallPlacement,
    ) -> Result<Config, Problem> {
        let mut c = with_benches(self.config, benches);
        c.route = Some(self.route.placed(scale, placement)?);
        Ok(c)
    }

    /// The route's length at scale 1 and the box of its centre line, sampled at 1/4,000 of
    /// its length (for the scan's range only).
    pub fn unit_extent(&self) -> Result<(f64, DVec2), Problem> {
        let route = self
            .route
            .description()?
            .build()
            .map_err(|e| Problem::bad_input(format!("route.{}", e.field), e.reason))?;
        let (a, b) = (route.sigma_start_m(), route.sigma_end_m());
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for k in 0..=4000 {
            let s = a + (b - a) * f64::from(k) / 4000.0;
            if let Some(at) = route.locate(s) {
                let p = route.point(at);
                lo = lo.min(p);
                hi = hi.max(p);
            }
        }
        Ok((b - a, hi - lo))
    }

    /// One trial, performed in full and placed as well as it goes.
    pub fn trial(&self, scale: f64, benches: usize, stage: &'static str) -> Trial {
        match self.try_trial(scale, benches, stage) {
            Ok(t) => t,
            Err(p) => Trial::cannot(scale, benches, stage, p.to_string()),
        }
    }

    fn try_trial(&self, scale: f64, benches: usize, stage: &'static str) -> Result<Trial, Problem> {
        let config = self.config_at(scale, benches, &HallPlacement::IDENTITY)?;
        let p = config.performance()?;
        let report = match perform(&p, &mut |_, _| {}) {
            Ok(r) => r,
            Err(e @ (PerformError::Place(_) | PerformError::Span(_))) => {
                return Ok(Trial::cannot(
                    scale,
                    benches,
                    stage,
                    perform_problem(e).to_string(),
                ));
            }
            Err(e) => return Err(perform_problem(e)),
        };
        let motion = p.motion();
        let (s0, s1) = report.span_sigma_m(&motion);
        let found = report.footprint_found();
        let samples = if self.venue.obstacles.is_empty() {
            None
        } else {
            Some(SampledOutlines::new(&motion, s0, s1).map_err(|e| perform_problem(e.into()))?)
        };
        let mut estimates: Vec<(f64, String, HallPlacement)> = self
            .placements(&found)
            .into_iter()
            .map(|p| {
                let (m, against) = self.estimate(&found, samples.as_ref(), &p);
                (m, against, p)
            })
            .collect();
        estimates.sort_by(|a, b| b.0.total_cmp(&a.0));
        let contacts = report.windows.len();
        let chain_jump = report.chain_jump.as_ref().map(|j| j.jump.bench + 1);
        let (mut margin, mut against, mut placement) = estimates[0].clone();
        // Without obstacles the estimate is the footprint's exact margin; with them it is an
        // upper bound, certified where it could fit, best estimate first.
        let mut certified = samples.is_none();
        if samples.is_some() && contacts == 0 && chain_jump.is_none() {
            for (m, _, p) in estimates.iter().take(CERTIFIED_PLACEMENTS) {
                if *m < 0.0 {
                    break;
                }
                // Whether it fits is all a trial needs: the search stops at the clearance.
                let gaps = placed_gaps(
                    &motion,
                    s0,
                    s1,
                    self.venue,
                    &found,
                    p,
                    self.venue.clearance_m,
                )
                .map_err(|e| perform_problem(e.into()))?;
                let worst = *gaps
                    .iter()
                    .min_by(|a, b| a.distance_m.total_cmp(&b.distance_m))
                    .expect("four walls at least");
                let m = worst.distance_m - self.venue.clearance_m;
                if !certified || m > margin {
                    (margin, against, placement) = (m, worst.against.to_string(), *p);
                    certified = true;
                }
                if m >= 0.0 {
                    break;
                }
            }
        }
        Ok(Trial {
            scale,
            benches,
            stage,
            fits: certified && margin >= 0.0 && contacts == 0 && chain_jump.is_none(),
            margin_m: Some(margin),
            margin_certified: certified,
            against: Some(against),
            placement: Some(placement),
            contacts,
            chain_jump,
            head_speed_limit_m_s: report.head_speed_limit_m_s,
            cannot: None,
        })
    }

    /// The margin of `placement`: exact against the walls (the moved footprint), and against
    /// the obstacles the least sampled distance, which the true one does not exceed.
    fn estimate(
        &self,
        found: &FootprintFound,
        samples: Option<&SampledOutlines>,
        placement: &HallPlacement,
    ) -> (f64, String) {
        let v = self.venue;
        let b = placement.footprint_in_hall(found).footprint;
        let mut least = [
            (b.min_x_m, "wall:west".to_string()),
            (v.width_m - b.max_x_m, "wall:east".to_string()),
            (b.min_y_m, "wall:south".to_string()),
            (v.depth_m - b.max_y_m, "wall:north".to_string()),
        ]
        .into_iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .expect("four walls");
        if let Some(samples) = samples {
            for (k, o) in v.obstacles.iter().enumerate() {
                let d = samples.least_distance_m(o, placement);
                if d < least.0 {
                    least = (d, format!("obstacle[{}]", k + 1));
                }
            }
        }
        (least.0 - v.clearance_m, least.1)
    }

    /// The placements tried for a footprint: each quarter turn centred, and with obstacles a
    /// grid of shifts over the room the walls leave.
    fn placements(&self, found: &FootprintFound) -> Vec<HallPlacement> {
        let v = self.venue;
        let hall = DVec2::new(v.width_m, v.depth_m);
        let mut out = Vec::new();
        for quarter_turns in 0..4u8 {
            let turned = HallPlacement {
                quarter_turns,
                offset_m: DVec2::ZERO,
            }
            .footprint_in_hall(found)
            .footprint;
            let lo = DVec2::new(turned.min_x_m, turned.min_y_m);
            let hi = DVec2::new(turned.max_x_m, turned.max_y_m);
            let centred = (hall - lo - hi) / 2.0;
            out.push(HallPlacement {
                quarter_turns,
                offset_m: centred,
            });
            if v.obstacles.is_empty() {
                continue;
            }
            // Shifts keeping the box the clearance from every wall.
            let room = (hall - (hi - lo) - 2.0 * v.clearance_m).max(DVec2::ZERO);
            for i in 0..GRID {
                for j in 0..GRID {
                    let f = DVec2::new(i as f64, j as f64) / (GRID - 1) as f64 - 0.5;
                    let offset_m = centred + f * room;
                    if (i, j) != (GRID / 2, GRID / 2) && room != DVec2::ZERO {
                        out.push(HallPlacement {
                            quarter_turns,
                            offset_m,
                        });
                    }
                }
            }
        }
        out
    }

    /// The scales the scan covers for `benches` benches: from the least whose route holds
    /// the dragon (when it must stand on the route) to 1.25 times the largest whose route box
    /// fits the hall in some quarter turn.
    pub fn scan_range(&self, benches: usize) -> Result<(f64, f64), Problem> {
        let (length, size) = self.unit_extent()?;
        let on_route =
            self.route.start_at == Placement::OnRoute || self.route.end_at == Placement::OnRoute;
        let least = if on_route {
            dragon_length_m(self.config, benches)? / length * (1.0 + 1e-6)
        } else {
            1e-3
        };
        let v = self.venue;
        let room = DVec2::new(v.width_m, v.depth_m) - 2.0 * v.clearance_m;
        let fit_of = |w: f64, d: f64| (room.x / w.max(1e-9)).min(room.y / d.max(1e-9));
        let largest = fit_of(size.x, size.y).max(fit_of(size.y, size.x));
        Ok((least, (1.25 * largest).max(least * 1.5)))
    }

    /// The largest scale that fits with `benches` benches, with every trial made; `None`
    /// when no scale tried fits.
    pub fn largest_scale(
        &self,
        benches: usize,
        progress: &dyn Progress,
    ) -> Result<(Option<Trial>, Vec<Trial>), Problem> {
        let (lo, hi) = self.scan_range(benches)?;
        let ratio = (hi / lo).powf(1.0 / (SCAN_TRIALS - 1) as f64);
        let scales: Vec<f64> = (0..SCAN_TRIALS)
            .map(|k| lo * ratio.powi(k as i32))
            .collect();
        let mut trials: Vec<Trial> = scales
            .par_iter()
            .map(|&s| {
                let t = self.trial(s, benches, "scan");
                progress.step();
                t
            })
            .collect();
        let scan = trials.clone();
        let stretches: Vec<(f64, f64)> = scan
            .windows(2)
            .filter(|w| w[0].fits && !w[1].fits)
            .map(|w| (w[0].scale, w[1].scale))
            .collect();
        let refined: Vec<Vec<Trial>> = stretches
            .par_iter()
            .map(|&(a, b)| self.refine(a, b, benches, progress))
            .collect();
        trials.extend(refined.into_iter().flatten());
        let best = trials
            .iter()
            .filter(|t| t.fits)
            .max_by(|a, b| a.scale.total_cmp(&b.scale))
            .cloned();
        Ok((best, trials))
    }

    /// Trisection of a stretch from a fitting scale `a` to a failing one `b`, two trials at
    /// a time, following the largest fitting third.
    fn refine(
        &self,
        mut a: f64,
        mut b: f64,
        benches: usize,
        progress: &dyn Progress,
    ) -> Vec<Trial> {
        let mut out = Vec::new();
        while b / a - 1.0 > SCALE_TOL {
            let r = (b / a).powf(1.0 / 3.0);
            let (m1, m2) = (a * r, a * r * r);
            let (t1, t2) = rayon::join(
                || self.trial(m1, benches, "refine"),
                || self.trial(m2, benches, "refine"),
            );
            progress.step();
            (a, b) = if t2.fits {
                (m2, b)
            } else if t1.fits {
                (m1, m2)
            } else {
                (a, m1)
            };
            out.push(t1);
            out.push(t2);
        }
        out
    }

    /// The most benches below `benches` (which do not fit) that fit at some scale, found by
    /// bisection on the count between 2 and `benches`, each count by [`Self::largest_scale`];
    /// the trial of the count found, and every trial made. One more bench than the count
    /// found does not fit at any scale the search tried.
    pub fn most_benches_at_any_scale(
        &self,
        benches: usize,
        progress: &dyn Progress,
    ) -> Result<(Option<Trial>, Vec<Trial>), Problem> {
        let mut all = Vec::new();
        let (mut best, tried) = self.largest_scale(2, progress)?;
        all.extend(tried);
        if best.is_none() {
            return Ok((None, all));
        }
        let (mut lo, mut hi) = (2, benches);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            let (found, tried) = self.largest_scale(mid, progress)?;
            all.extend(tried);
            match found {
                Some(t) => {
                    lo = mid;
                    best = Some(t);
                }
                None => hi = mid,
            }
        }
        Ok((best, all))
    }

    /// The most benches, from 2 up to `most`, that fit the route at `scale`, with every
    /// trial made.
    pub fn most_benches(
        &self,
        scale: f64,
        most: usize,
        progress: &dyn Progress,
    ) -> Result<(Option<Trial>, Vec<Trial>), Problem> {
        let (length, _) = self.unit_extent()?;
        let on_route =
            self.route.start_at == Placement::OnRoute || self.route.end_at == Placement::OnRoute;
        let mut top = most.min(MAX_BENCHES_TRIED);
        if on_route {
            while top > 2 && dragon_length_m(self.config, top)? >= length * scale {
                top -= 1;
            }
        }
        let trials: Vec<Trial> = (2..=top.max(2))
            .into_par_iter()
            .map(|n| {
                let t = self.trial(scale, n, "benches");
                progress.step();
                t
            })
            .collect();
        let best = trials
            .iter()
            .filter(|t| t.fits)
            .max_by_key(|t| t.benches)
            .cloned();
        Ok((best, trials))
    }
}
