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
//! **Rotation** (`rotate`). Any angle is tried as well, in three steps. The bench outlines
//! every [`FOOTPRINT_STEP_M`](dragon_core::solve::footprint::FOOTPRINT_STEP_M) of head travel
//! are sampled once ([`SampledOutlines`]) and kept as the convex hull of their corners, so
//! the box of the route turned by any angle costs a pass over the hull. The walls-only margin
//! of that box, centred, is scanned every [`ROTATION_SCAN_DEG`] over a half turn (the box of
//! a half turn more is the same box, and the quarter turns swap its sides); the
//! [`ROTATION_CANDIDATES`] best local maxima of the scan are each refined by golden-section
//! search over the scan step either side to [`ROTATION_TOL_RAD`]. Fitting is not unimodal in
//! angle (a long figure fits near a diagonal of the hall, of which there are two, and the
//! corners of its box pass from one bench to another as it turns), which is why every scanned peak is a candidate and not only the best one; a
//! peak narrower than the scan's spacing whose neighbours both lie below a higher peak's, or
//! the fourth best peak, is what the scan cannot see. A sampled box lies inside the true
//! one, so its margin is an upper bound: each refined angle's placements are tried with the
//! quarter turns' exact ones, best bound first, and before one is kept the route turned by
//! its angle is built and its footprint searched ([`footprint`], exact to 1e-6 m), which
//! with [`placed_gaps`] certifies its margin. No symmetry of the figure is assumed, and a
//! figure that fits no better turned keeps its quarter turn with its exact coordinates.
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

use dragon_core::solve::footprint::{Footprint, FootprintFound, footprint};
use dragon_core::solve::hall_placement::{HallPlacement, placed_gaps};
use dragon_core::solve::perform::{PerformError, perform};
use dragon_core::solve::sampled_outlines::SampledOutlines;
use dragon_core::solve::venue::Venue;
use dragon_core::{DVec2, Dragon};
use dragon_io::Config;
use dragon_io::route::{Placement, RouteConfig};
use rayon::prelude::*;
use serde::Serialize;

use super::door::{Door, DoorRoute, start_frame_box};
use crate::perform::{PerformAnswer, PerformQuestion, perform_problem};
use crate::problem::Problem;
use crate::question::Progress;
use crate::question::{Question, Quiet};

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

/// The spacing of the rotations scanned with `--rotate`, degrees, over a half turn (a half turn
/// more turns the box into itself).
pub const ROTATION_SCAN_DEG: f64 = 1.0;

/// The best scanned rotations refined and placed with `--rotate`.
pub const ROTATION_CANDIDATES: usize = 3;

/// The width, radians, to which golden-section search refines a scanned rotation.
pub const ROTATION_TOL_RAD: f64 = 1e-9;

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
    /// Through the door: the lead-in's length, metres.
    #[serde(skip)]
    pub lead_in_m: Option<f64>,
    /// Through the door: whether the figure is its mirror image.
    #[serde(skip)]
    pub mirrored: bool,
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
            lead_in_m: None,
            mirrored: false,
        }
    }

    /// This trial as the full performance `p` of its route found it: the venue check's
    /// certified margin, contacts, jump and speed.
    pub fn performed(self, p: &PerformAnswer) -> Self {
        let v = p.venue.as_ref();
        Self {
            fits: v.is_some_and(|v| v.fits())
                && p.report.windows.is_empty()
                && p.report.chain_jump.is_none(),
            margin_m: v.map(|v| v.check.margin_m),
            margin_certified: v.is_some(),
            against: v.map(|v| v.check.worst.against.to_string()),
            contacts: p.report.windows.len(),
            chain_jump: p.report.chain_jump.as_ref().map(|j| j.jump.bench + 1),
            head_speed_limit_m_s: p.report.head_speed_limit_m_s,
            cannot: None,
            ..self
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
    /// Whether rotations are searched continuously, not in quarter turns only.
    pub rotate: bool,
    /// The door a built-in figure comes in through, which fixes its turn and start
    /// ([`door`](super::door)); `None` to place it freely.
    pub door: Option<Door>,
}

/// A placement tried, with its margin: exact when `exact`, otherwise an upper bound (sampled).
#[derive(Clone, Debug)]
struct Estimate {
    margin_m: f64,
    against: String,
    placement: HallPlacement,
    exact: bool,
}

/// The motion of the route turned by a tilt, with its span and footprint, for certifying
/// the tilt's placements.
struct TiltedMotion {
    tilt_rad: f64,
    motion: dragon_core::Motion,
    span: (f64, f64),
    found: FootprintFound,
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

    /// The configuration of `door`'s route of the figure at `scale` with `benches` benches,
    /// `mirrored` or not.
    pub fn door_config(
        &self,
        door: &Door,
        scale: f64,
        benches: usize,
        mirrored: bool,
    ) -> Result<(Config, DoorRoute), Problem> {
        let frame = start_frame_box(self.route)?;
        let r = door.route(self.route, frame, scale, mirrored)?;
        let mut c = with_benches(self.config, benches);
        c.route = Some(r.unit.placed(scale, &r.placement)?);
        Ok((c, r))
    }

    /// The configuration of what trial `t` tried: its route placed, or through the door.
    pub fn config_of(&self, t: &Trial) -> Result<Config, Problem> {
        match &self.door {
            Some(door) => Ok(self.door_config(door, t.scale, t.benches, t.mirrored)?.0),
            None => self.config_at(
                t.scale,
                t.benches,
                &t.placement.expect("a trial that was performed was placed"),
            ),
        }
    }

    /// A trial through the door: both mirror images performed in full against the hall with
    /// its door open, the better kept (one that fits, then the larger margin).
    fn door_trial(&self, door: &Door, scale: f64, benches: usize, stage: &'static str) -> Trial {
        let mut best: Option<Trial> = None;
        for mirrored in [false, true] {
            let t = match self.door_config(door, scale, benches, mirrored) {
                Ok((config, r)) => match PerformQuestion.solve(&config, &Quiet) {
                    Ok(p) => Trial {
                        placement: Some(r.placement),
                        lead_in_m: Some(r.lead_in_m),
                        mirrored,
                        ..Trial::cannot(scale, benches, stage, String::new())
                    }
                    .performed(&p),
                    Err(p) => Trial::cannot(scale, benches, stage, p.to_string()),
                },
                Err(p) => Trial::cannot(scale, benches, stage, p.to_string()),
            };
            // One that fits first, then the larger margin.
            let better = |t: &Trial, b: &Trial| {
                let (m, n) = (
                    t.margin_m.unwrap_or(f64::NEG_INFINITY),
                    b.margin_m.unwrap_or(f64::NEG_INFINITY),
                );
                (t.fits && !b.fits) || (t.fits == b.fits && m > n)
            };
            if best.as_ref().is_none_or(|b| better(&t, b)) {
                best = Some(t);
            }
        }
        best.expect("two mirror images tried")
    }

    /// One trial, performed in full and placed as well as it goes.
    pub fn trial(&self, scale: f64, benches: usize, stage: &'static str) -> Trial {
        if let Some(door) = &self.door {
            return self.door_trial(door, scale, benches, stage);
        }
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
        let obstacles = !self.venue.obstacles.is_empty();
        let samples = if obstacles || self.rotate {
            Some(SampledOutlines::new(&motion, s0, s1).map_err(|e| perform_problem(e.into()))?)
        } else {
            None
        };
        let mut placements: Vec<(HallPlacement, Footprint)> = self
            .placements(0.0, &found.footprint)
            .into_iter()
            .map(|p| (p, found.footprint))
            .collect();
        if let (true, Some(samples)) = (self.rotate, samples.as_ref()) {
            for rotation_rad in self.best_rotations(samples) {
                let tilt_rad = HallPlacement::turned(rotation_rad, DVec2::ZERO).tilt_rad;
                if tilt_rad == 0.0 {
                    // A whole quarter turn: placed above from the exact footprint.
                    continue;
                }
                let turned = samples.box_turned(tilt_rad);
                placements.extend(
                    self.placements(tilt_rad, &turned)
                        .into_iter()
                        .map(|p| (p, turned)),
                );
            }
        }
        let mut estimates: Vec<Estimate> = placements
            .into_iter()
            .map(|(p, turned)| {
                let (m, against) = self.estimate(&turned, samples.as_ref(), &p);
                Estimate {
                    margin_m: m,
                    against,
                    placement: p,
                    exact: !obstacles && p.tilt_rad == 0.0,
                }
            })
            .collect();
        estimates.sort_by(|a, b| b.margin_m.total_cmp(&a.margin_m));
        let contacts = report.windows.len();
        let chain_jump = report.chain_jump.as_ref().map(|j| j.jump.bench + 1);
        let first = &estimates[0];
        let (mut margin, mut against, mut placement) =
            (first.margin_m, first.against.clone(), first.placement);
        // An exact estimate is the footprint's margin; the others are upper bounds, certified
        // where they could fit, best estimate first.
        let mut certified = first.exact;
        if !certified && contacts == 0 && chain_jump.is_none() {
            let mut tilted: Vec<TiltedMotion> = Vec::new();
            let mut searched = 0;
            for e in &estimates {
                if certified && !obstacles && e.margin_m <= margin {
                    // An exact margin that no bound below it can beat. (With obstacles a
                    // certified margin stops at the clearance: the first fitting is kept.)
                    break;
                }
                if obstacles && e.margin_m < 0.0 {
                    break;
                }
                let (m, by) = if e.exact {
                    (e.margin_m, e.against.clone())
                } else {
                    if searched == CERTIFIED_PLACEMENTS {
                        // The exact placements below are still taken: a turned placement
                        // whose sampled bound is high never hides a quarter turn that fits.
                        continue;
                    }
                    searched += 1;
                    self.certify(
                        e,
                        scale,
                        benches,
                        &motion,
                        (s0, s1),
                        &found,
                        &report,
                        &mut tilted,
                    )?
                };
                if !certified || m > margin {
                    (margin, against, placement) = (m, by, e.placement);
                    certified = true;
                }
                if obstacles && m >= 0.0 {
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
            lead_in_m: None,
            mirrored: false,
        })
    }

    /// The margin of `placement`, whose tilted route's box is `turned`: against the walls
    /// exact when that box is the footprint's, and against the obstacles the least sampled
    /// distance, which the true one does not exceed.
    fn estimate(
        &self,
        turned: &Footprint,
        samples: Option<&SampledOutlines>,
        placement: &HallPlacement,
    ) -> (f64, String) {
        let v = self.venue;
        let b = placement.box_in_hall(turned);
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

    /// The placements tried for the box `tilted` of the route turned by `tilt_rad`: each
    /// quarter turn centred, and with obstacles a grid of shifts over the room the walls leave.
    fn placements(&self, tilt_rad: f64, tilted: &Footprint) -> Vec<HallPlacement> {
        let v = self.venue;
        let hall = DVec2::new(v.width_m, v.depth_m);
        let mut out = Vec::new();
        for quarter_turns in 0..4u8 {
            let turned = HallPlacement {
                tilt_rad,
                quarter_turns,
                offset_m: DVec2::ZERO,
            }
            .box_in_hall(tilted);
            let lo = DVec2::new(turned.min_x_m, turned.min_y_m);
            let hi = DVec2::new(turned.max_x_m, turned.max_y_m);
            let centred = (hall - lo - hi) / 2.0;
            out.push(HallPlacement {
                tilt_rad,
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
                            tilt_rad,
                            quarter_turns,
                            offset_m,
                        });
                    }
                }
            }
        }
        out
    }

    /// The walls-only margin of the sampled box of the route turned by `rotation_rad`, centred.
    fn walls_margin_m(&self, samples: &SampledOutlines, rotation_rad: f64) -> f64 {
        let v = self.venue;
        let (w, d) = samples.box_turned(rotation_rad).size_m();
        0.5 * (v.width_m - w).min(v.depth_m - d) - v.clearance_m
    }

    /// The rotations, radians in [0, π), whose sampled box fits the hall best against the
    /// walls: each of the [`ROTATION_CANDIDATES`] best local maxima of the scan every
    /// [`ROTATION_SCAN_DEG`], refined by golden-section search over the scan steps either
    /// side of it to [`ROTATION_TOL_RAD`].
    fn best_rotations(&self, samples: &SampledOutlines) -> Vec<f64> {
        let n = (180.0 / ROTATION_SCAN_DEG).round() as usize;
        let step = std::f64::consts::PI / n as f64;
        let g = |r: f64| self.walls_margin_m(samples, r);
        let scan: Vec<f64> = (0..n).map(|k| g(step * k as f64)).collect();
        // Local maxima on the circle of rotations (a half turn is the same box).
        let mut peaks: Vec<usize> = (0..n)
            .filter(|&k| scan[k] >= scan[(k + n - 1) % n] && scan[k] >= scan[(k + 1) % n])
            .collect();
        peaks.sort_by(|&a, &b| scan[b].total_cmp(&scan[a]));
        peaks.truncate(ROTATION_CANDIDATES);
        let phi = (5f64.sqrt() - 1.0) / 2.0;
        peaks
            .into_iter()
            .map(|k| {
                let (mut a, mut b) = (step * (k as f64 - 1.0), step * (k as f64 + 1.0));
                let (mut x1, mut x2) = (b - phi * (b - a), a + phi * (b - a));
                let (mut g1, mut g2) = (g(x1), g(x2));
                while b - a > ROTATION_TOL_RAD {
                    if g1 >= g2 {
                        (b, x2, g2) = (x2, x1, g1);
                        x1 = b - phi * (b - a);
                        g1 = g(x1);
                    } else {
                        (a, x1, g1) = (x1, x2, g2);
                        x2 = a + phi * (b - a);
                        g2 = g(x2);
                    }
                }
                // The refined point, unless the scan's own was better.
                let (_, at) = [(scan[k], step * k as f64), (g1, x1), (g2, x2)]
                    .into_iter()
                    .fold(
                        (f64::NEG_INFINITY, 0.0),
                        |m, c| if c.0 > m.0 { c } else { m },
                    );
                at.rem_euclid(std::f64::consts::PI)
            })
            .collect()
    }

    /// The certified margin of the placement of `e` and what sets it: the gaps of
    /// [`placed_gaps`] in the frame of the route turned by its tilt, that motion's footprint
    /// searched once per tilt (kept in `tilted`).
    #[allow(clippy::too_many_arguments)]
    fn certify(
        &self,
        e: &Estimate,
        scale: f64,
        benches: usize,
        motion: &dragon_core::Motion,
        span: (f64, f64),
        found: &FootprintFound,
        report: &dragon_core::solve::perform::PerformReport,
        tilted: &mut Vec<TiltedMotion>,
    ) -> Result<(f64, String), Problem> {
        let tilt_rad = e.placement.tilt_rad;
        let (motion, (s0, s1), found) = if tilt_rad == 0.0 {
            (motion, span, found)
        } else {
            if !tilted.iter().any(|t| t.tilt_rad == tilt_rad) {
                let p = self
                    .config_at(scale, benches, &e.placement.tilt())?
                    .performance()?;
                let motion = p.motion();
                let span = report.span_sigma_m(&motion);
                let found =
                    footprint(&motion, span.0, span.1).map_err(|e| perform_problem(e.into()))?;
                tilted.push(TiltedMotion {
                    tilt_rad,
                    motion,
                    span,
                    found,
                });
            }
            let t = tilted
                .iter()
                .find(|t| t.tilt_rad == tilt_rad)
                .expect("searched above");
            (&t.motion, t.span, &t.found)
        };
        // Whether it fits is all a trial needs: an obstacle's search stops at the clearance.
        let gaps = placed_gaps(
            motion,
            s0,
            s1,
            self.venue,
            found,
            &e.placement,
            self.venue.clearance_m,
        )
        .map_err(|e| perform_problem(e.into()))?;
        let worst = *gaps
            .iter()
            .min_by(|a, b| a.distance_m.total_cmp(&b.distance_m))
            .expect("four walls at least");
        Ok((
            worst.distance_m - self.venue.clearance_m,
            worst.against.to_string(),
        ))
    }

    /// The scales the scan covers for `benches` benches: from the least whose route holds
    /// the dragon (when it must stand on the route) to 1.25 times the largest whose route box
    /// fits the hall in some quarter turn (with `rotate`, at any angle: the largest whose box's
    /// longer side is the hall's diagonal).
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
        let mut largest = fit_of(size.x, size.y).max(fit_of(size.y, size.x));
        if self.rotate {
            // Turned, the route still spans its box's longer side, and no segment longer
            // than the hall's diagonal fits.
            largest = largest.max(room.length() / size.max_element().max(1e-9));
        }
        Ok((least, (1.25 * largest).max(least * 1.5)))
    }

    /// The largest scale that fits with `benches` benches, with every trial made; `None`
    /// when no scale tried fits.
    ///
    /// With `rotate` the search in quarter turns is made as well, and its trials kept: the
    /// turned search scans a wider range of scales, so its trials fall elsewhere and its
    /// scan may miss a fitting stretch the other finds. A turned trial also tries every
    /// quarter turn, so with both, turning freely never fits a smaller scale, and the most
    /// benches found by bisection on the count are never fewer (the two bisections go alike
    /// until the first count that fits only turned, where the turned one goes higher).
    pub fn largest_scale(
        &self,
        benches: usize,
        progress: &dyn Progress,
    ) -> Result<(Option<Trial>, Vec<Trial>), Problem> {
        let (best, mut trials) = self.largest_scale_by_scan(benches, progress)?;
        if !self.rotate {
            return Ok((best, trials));
        }
        let square = Fitting {
            config: self.config,
            route: self.route,
            venue: self.venue,
            rotate: false,
            door: self.door,
        };
        let (square_best, square_trials) = square.largest_scale_by_scan(benches, progress)?;
        trials.extend(square_trials);
        let best = match (best, square_best) {
            (Some(a), Some(b)) => Some(if b.scale > a.scale { b } else { a }),
            (a, b) => a.or(b),
        };
        Ok((best, trials))
    }

    /// [`Self::largest_scale`]'s scan and refinement in this fitting's placements alone.
    fn largest_scale_by_scan(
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
