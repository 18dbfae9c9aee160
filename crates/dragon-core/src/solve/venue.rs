//! The hall a performance takes place in: a rectangle with its origin at one corner, the
//! obstacles on its floor (pillars as circles, a stage or seating as rectangles), the
//! clearance kept from both, and the check of a performance against it: the least distance
//! from any bench outline to a wall or an obstacle over a span, exact to [`VENUE_TOL_M`],
//! what attains it, and every wall or obstacle the dragon comes within the clearance of.
//!
//! Walls come from the footprint ([`crate::solve::footprint`]): the gap to the west wall is the
//! footprint's smallest x, to the east wall the hall's width less its largest x, and so on, so
//! each is exact to the footprint's 1e-6 m with the corner and moment that attain it.
//!
//! Obstacles take the same branch and bound over head travel σ, on a signed distance instead
//! of a coordinate. The distance of a bench outline to a fixed set (Euclidean when apart,
//! minus the penetration depth when overlapping) changes no faster than the outline's fastest
//! point moves: a rigid motion that moves every point by at most δ keeps the outline inside
//! the δ-neighbourhood of where it was. Per metre of head travel that point speed is at most
//! |u_k| + |ω_k| R_k (the centre's velocity, the angular rate, the circumradius, from the
//! handles' exact velocities), so on an interval [a, b] of width w in which it stays below L
//! the distance is above both d(a) − L(σ − a) and d(b) − L(b − σ), hence above
//! (d(a) + d(b) − L w) / 2. As in the footprint and the contact search, L is the larger rate
//! at the two ends times the safety factor κ ([`ContactOptions::safety`]). Formations every
//! [`crate::solve::footprint::FOOTPRINT_STEP_M`] give a first least distance; intervals whose
//! bound is within [`VENUE_TOL_M`] of it are done, the others are split at their midpoints,
//! and every new formation may lower it. Intervals narrower than
//! [`crate::solve::footprint::MIN_WIDTH_M`] (near a chain jump) and all that remain after
//! [`crate::solve::footprint::MAX_FORMATIONS`] are closed with their bound, and
//! [`VenueGap::undershoot_m`] says by how much the distance may be below the attained one.
//! The bound is first order only, and its rate is not directional: a bench running parallel
//! to an obstacle at a constant distance moves fast but does not approach it, and the
//! intervals along such a stretch close only at micrometres. There the search ends at its
//! cap and says so in `undershoot_m` (a pillar beside two straight lanes of routes/hall.toml:
//! 0.066 m). A second-order bound like the footprint's, on the obstacle's position in the
//! bench's frame, would close them; it is not written yet.
//!
//! Touches are found by conservative advancement on the same rate: from a formation whose
//! distance is g above (or below) the clearance, no bench crosses it within g/(κL) of head
//! travel, so the walk steps by that (at least [`TOUCH_MIN_STEP_M`]) and refines each
//! crossing it brackets to 1e-9 m with Brent's method.

use glam::DVec2;

use crate::cancel::Cancel;
use crate::chain::{Formation, Motion};
use crate::collide::signed_distance_m;
use crate::contact::{BenchMotion, ContactOptions};
use crate::geometry::Rect;
use crate::roots::brent_root;
use crate::solve::footprint::{
    CHECK_EVERY, FOOTPRINT_STEP_M, FootprintError, FootprintFound, MAX_FORMATIONS, MIN_WIDTH_M,
    Side,
};

/// How far below the attained least distance the true one may lie when the search ends.
pub const VENUE_TOL_M: f64 = 1e-6;

/// The smallest step of head travel of the touch walk, in metres: a graze of the clearance
/// shorter than this may go unreported (the margin still counts it).
pub const TOUCH_MIN_STEP_M: f64 = 1e-6;

/// Steps the touch walk takes against one wall or obstacle before it stops.
pub const MAX_TOUCH_STEPS: usize = 1_000_000;

/// An obstacle on the hall's floor, in hall coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Obstacle {
    /// A pillar: a disc.
    Circle {
        /// Its centre.
        centre_m: DVec2,
        /// Its radius.
        radius_m: f64,
    },
    /// A stage, seating, a table: a rectangle with sides along the hall's walls.
    Rect {
        /// The corner of smallest x and y.
        corner_m: DVec2,
        /// Extent along x.
        width_m: f64,
        /// Extent along y.
        depth_m: f64,
    },
}

impl Obstacle {
    /// Signed distance from the outline `r` to the obstacle: the gap when apart, minus the
    /// penetration depth when they overlap.
    pub fn signed_distance_m(&self, r: &Rect) -> f64 {
        match *self {
            Self::Circle { centre_m, radius_m } => point_signed_distance_m(r, centre_m) - radius_m,
            Self::Rect {
                corner_m,
                width_m,
                depth_m,
            } => {
                let half = DVec2::new(0.5 * width_m, 0.5 * depth_m);
                let o = Rect {
                    centre: corner_m + half,
                    axis: DVec2::X,
                    half_length_m: half.x,
                    half_width_m: half.y,
                };
                signed_distance_m(r, &o)
            }
        }
    }

    /// Whether the obstacle lies within the `width_m` × `depth_m` hall.
    pub fn inside(&self, width_m: f64, depth_m: f64) -> bool {
        let (lo, hi) = match *self {
            Self::Circle { centre_m, radius_m } => (
                centre_m - DVec2::splat(radius_m),
                centre_m + DVec2::splat(radius_m),
            ),
            Self::Rect {
                corner_m,
                width_m: w,
                depth_m: d,
            } => (corner_m, corner_m + DVec2::new(w, d)),
        };
        lo.x >= 0.0 && lo.y >= 0.0 && hi.x <= width_m && hi.y <= depth_m
    }
}

/// Signed distance from a point to a filled rectangle: negative inside, by the depth to the
/// nearest side.
fn point_signed_distance_m(r: &Rect, p: DVec2) -> f64 {
    let l = p - r.centre;
    let u = l.dot(r.axis).abs() - r.half_length_m;
    let v = l.dot(r.axis.perp()).abs() - r.half_width_m;
    if u <= 0.0 && v <= 0.0 {
        u.max(v)
    } else {
        u.max(0.0).hypot(v.max(0.0))
    }
}

/// A door in one wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Entrance {
    /// The middle of the door, on a wall.
    pub centre_m: DVec2,
    /// Its width along the wall.
    pub width_m: f64,
}

/// The hall.
#[derive(Clone, Debug, PartialEq)]
pub struct Venue {
    /// Extent along x, from the origin corner.
    pub width_m: f64,
    /// Extent along y.
    pub depth_m: f64,
    /// The least distance to keep from walls and obstacles.
    pub clearance_m: f64,
    /// The obstacles, in the order given.
    pub obstacles: Vec<Obstacle>,
    /// An optional door.
    pub entrance: Option<Entrance>,
    /// Whether the dragon comes in or goes out through the door: its wall is then open across
    /// the doorway (see [`Venue::door_wall`]).
    pub door_open: bool,
}

impl Venue {
    /// With the door open, its wall and the two stretches of it beside the doorway, as
    /// rectangles of no thickness (a stretch of no length left out). An outline is then
    /// measured against those stretches instead of the whole wall: an outline in the doorway
    /// or outside the hall beyond it is not held to the wall, and one beside the doorway is
    /// held to the wall and to the door's jambs. The distance to a segment is continuous, so
    /// the obstacles' bound holds for it.
    pub fn door_wall(&self) -> Option<(Wall, Vec<Obstacle>)> {
        let e = self.entrance.filter(|_| self.door_open)?;
        let (w, d) = (self.width_m, self.depth_m);
        let half = 0.5 * e.width_m;
        let c = e.centre_m;
        let on = |v: f64| v.abs() <= 1e-9 * (1.0 + w.max(d));
        let (wall, along, length, fixed) = if on(c.y) {
            (Wall::South, c.x, w, DVec2::ZERO)
        } else if on(c.y - d) {
            (Wall::North, c.x, w, DVec2::new(0.0, d))
        } else if on(c.x) {
            (Wall::West, c.y, d, DVec2::ZERO)
        } else if on(c.x - w) {
            (Wall::East, c.y, d, DVec2::new(w, 0.0))
        } else {
            return None;
        };
        let horizontal = matches!(wall, Wall::South | Wall::North);
        let stretch = |from: f64, to: f64| {
            (to > from).then(|| {
                let (corner_m, width_m, depth_m) = if horizontal {
                    (fixed + DVec2::new(from, 0.0), to - from, 0.0)
                } else {
                    (fixed + DVec2::new(0.0, from), 0.0, to - from)
                };
                Obstacle::Rect {
                    corner_m,
                    width_m,
                    depth_m,
                }
            })
        };
        let stretches = [stretch(0.0, along - half), stretch(along + half, length)]
            .into_iter()
            .flatten()
            .collect();
        Some((wall, stretches))
    }
}

/// One of the hall's four walls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wall {
    /// x = 0.
    West,
    /// x = width.
    East,
    /// y = 0.
    South,
    /// y = depth.
    North,
}

impl Wall {
    /// The four, in [`Side::ALL`]'s order (the footprint side each faces).
    pub const ALL: [Wall; 4] = [Self::West, Self::East, Self::South, Self::North];

    /// Its name (`west`, `east`, `south`, `north`).
    pub fn name(self) -> &'static str {
        match self {
            Self::West => "west",
            Self::East => "east",
            Self::South => "south",
            Self::North => "north",
        }
    }

    /// The wall an entrance at `p` lies on in a `width_m` × `depth_m` hall, if any (within
    /// 1e-9 m).
    pub fn at(p: DVec2, width_m: f64, depth_m: f64) -> Option<Wall> {
        let on = |a: f64, b: f64| (a - b).abs() <= 1e-9;
        let along_x = (0.0..=width_m).contains(&p.x);
        let along_y = (0.0..=depth_m).contains(&p.y);
        if on(p.y, 0.0) && along_x {
            Some(Self::South)
        } else if on(p.y, depth_m) && along_x {
            Some(Self::North)
        } else if on(p.x, 0.0) && along_y {
            Some(Self::West)
        } else if on(p.x, width_m) && along_y {
            Some(Self::East)
        } else {
            None
        }
    }
}

/// What a distance is measured against.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Against {
    /// A wall.
    Wall(Wall),
    /// An obstacle, by its index (0-based) in [`Venue::obstacles`].
    Obstacle(usize),
}

impl std::fmt::Display for Against {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Wall(w) => write!(f, "wall:{}", w.name()),
            Self::Obstacle(k) => write!(f, "obstacle[{}]", k + 1),
        }
    }
}

/// The least distance from any bench outline to one wall or obstacle over the span.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VenueGap {
    /// What the distance is to.
    pub against: Against,
    /// The least distance attained (negative: past the wall, or into the obstacle), metres.
    pub distance_m: f64,
    /// The head's route position when it is attained.
    pub head_sigma_m: f64,
    /// The bench (0-based) attaining it.
    pub bench: usize,
    /// The corner of that bench ([`Rect::corners`]'s order) for a wall; for an obstacle, the
    /// corner nearest it.
    pub corner: usize,
    /// How far below `distance_m` the true least distance may lie: [`VENUE_TOL_M`] when the
    /// search closed every interval, more where it had to stop.
    pub undershoot_m: f64,
}

/// A stretch of the span during which some bench is within the clearance of one wall or
/// obstacle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Touch {
    /// What is touched.
    pub against: Against,
    /// Head position when the stretch begins.
    pub from_sigma_m: f64,
    /// Head position when it ends.
    pub to_sigma_m: f64,
}

/// The performance checked against the hall.
#[derive(Clone, Debug, PartialEq)]
pub struct VenueCheck {
    /// The least distance minus the clearance; negative when the dragon does not fit.
    pub margin_m: f64,
    /// The gap that attains it.
    pub worst: VenueGap,
    /// Every wall and obstacle, walls first in [`Wall::ALL`]'s order.
    pub gaps: Vec<VenueGap>,
    /// Every stretch within the clearance, in order of what is touched, then of time.
    pub touches: Vec<Touch>,
}

impl VenueCheck {
    /// Whether every outline keeps the clearance from every wall and obstacle.
    pub fn fits(&self) -> bool {
        self.margin_m >= 0.0
    }
}

/// Per bench at one formation: its outline and the fastest any of its points moves per metre
/// of head travel.
#[derive(Clone, Debug)]
struct Probe {
    sigma_m: f64,
    outlines: Vec<Rect>,
    rates: Vec<f64>,
}

fn probe(f: &mut Formation, motion: &Motion, sigma_m: f64) -> Result<Probe, FootprintError> {
    f.place(&motion.route, &motion.dragon, sigma_m)?;
    let h = f.handles();
    let n = motion.dragon.benches();
    let mut outlines = Vec::with_capacity(n);
    let mut rates = Vec::with_capacity(n);
    for bench in 0..n {
        let outline = f.outline(&motion.dragon, bench);
        let m = BenchMotion::of(&h[bench], &h[bench + 1], &outline, 1.0);
        rates.push(m.velocity.length() + m.omega_rad_s.abs() * m.reach_m);
        outlines.push(outline);
    }
    Ok(Probe {
        sigma_m,
        outlines,
        rates,
    })
}

/// Each bench's signed distance to `what` in this formation.
fn distances(p: &Probe, venue: &Venue, what: Against, out: &mut Vec<f64>) {
    out.clear();
    out.extend(p.outlines.iter().map(|r| distance_to(r, venue, what)));
}

/// The signed distance of one outline to a wall (inwards positive) or an obstacle.
pub fn distance_to(r: &Rect, venue: &Venue, what: Against) -> f64 {
    let c = r.corners();
    let least = |f: &dyn Fn(DVec2) -> f64| c.iter().map(|&p| f(p)).fold(f64::INFINITY, f64::min);
    match what {
        Against::Wall(Wall::West) => least(&|p| p.x),
        Against::Wall(Wall::East) => least(&|p| venue.width_m - p.x),
        Against::Wall(Wall::South) => least(&|p| p.y),
        Against::Wall(Wall::North) => least(&|p| venue.depth_m - p.y),
        Against::Obstacle(k) => venue.obstacles[k].signed_distance_m(r),
    }
}

/// The corner of `r` nearest the obstacle's centre, for the report.
fn nearest_corner(r: &Rect, o: &Obstacle) -> usize {
    let target = match *o {
        Obstacle::Circle { centre_m, .. } => centre_m,
        Obstacle::Rect {
            corner_m,
            width_m,
            depth_m,
        } => corner_m + 0.5 * DVec2::new(width_m, depth_m),
    };
    r.corners()
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.distance(target).total_cmp(&b.1.distance(target)))
        .map_or(0, |(k, _)| k)
}

/// The least distance and the bench attaining it.
fn least(d: &[f64]) -> (f64, usize) {
    d.iter().enumerate().fold(
        (f64::INFINITY, 0),
        |a, (k, &v)| if v < a.0 { (v, k) } else { a },
    )
}

/// The least distance from any bench to obstacle `k` with the head between route σ `s0` and
/// `s1`, by the branch and bound of the module doc.
fn obstacle_gap(
    motion: &Motion,
    venue: &Venue,
    k: usize,
    s0: f64,
    s1: f64,
    safety: f64,
    floor_m: f64,
) -> Result<VenueGap, FootprintError> {
    let what = Against::Obstacle(k);
    let cancel = Cancel::current();
    let n = ((s1 - s0) / FOOTPRINT_STEP_M).ceil().max(1.0) as usize;
    let step = (s1 - s0) / n as f64;
    let sigma = |i: usize| if i == n { s1 } else { s0 + step * i as f64 };
    let mut f = Formation::new(&motion.dragon);
    let mut d = Vec::new();
    // Per formation: each bench's distance and rate.
    let mut coarse: Vec<(f64, Vec<f64>, Vec<f64>)> = Vec::with_capacity(n + 1);
    let mut best = (f64::INFINITY, s0, 0usize);
    for i in 0..=n {
        if i.is_multiple_of(CHECK_EVERY) {
            cancel.check().map_err(FootprintError::Stopped)?;
        }
        let p = probe(&mut f, motion, sigma(i))?;
        distances(&p, venue, what, &mut d);
        let (v, bench) = least(&d);
        if v < best.0 {
            best = (v, p.sigma_m, bench);
        }
        coarse.push((p.sigma_m, d.clone(), p.rates));
    }
    let bound = |a: &(f64, Vec<f64>, Vec<f64>), b: &(f64, Vec<f64>, Vec<f64>)| {
        let w = b.0 - a.0;
        (0..a.1.len())
            .map(|j| 0.5 * (a.1[j] + b.1[j] - safety * a.2[j].max(b.2[j]) * w))
            .fold(f64::INFINITY, f64::min)
    };
    // An interval is done when its bound is within the tolerance of the least distance, or
    // when it is at least the floor.
    let done = |lower: f64, best: f64| lower >= (best - VENUE_TOL_M).min(floor_m);
    let mut open: Vec<usize> = (0..n)
        .filter(|&i| !done(bound(&coarse[i], &coarse[i + 1]), best.0))
        .collect();
    let first = coarse
        .iter()
        .position(|c| c.0 == best.1)
        .unwrap_or_default();
    open.sort_by_key(|&i| i.abs_diff(first));
    let mut formations = 0usize;
    let mut capped_m = 0.0_f64;
    for i in open {
        let mut stack = vec![(coarse[i].clone(), coarse[i + 1].clone())];
        while let Some((a, b)) = stack.pop() {
            let lower = bound(&a, &b);
            if done(lower, best.0) {
                continue;
            }
            if b.0 - a.0 < MIN_WIDTH_M || formations >= MAX_FORMATIONS {
                capped_m = capped_m.max(best.0 - lower);
                continue;
            }
            let p = probe(&mut f, motion, 0.5 * (a.0 + b.0))?;
            formations += 1;
            if formations.is_multiple_of(CHECK_EVERY) {
                cancel.check().map_err(FootprintError::Stopped)?;
            }
            distances(&p, venue, what, &mut d);
            let (v, bench) = least(&d);
            if v < best.0 {
                best = (v, p.sigma_m, bench);
            }
            let m = (p.sigma_m, d.clone(), p.rates);
            // The half with the smaller end distance is searched first (pushed last).
            let left_first = least(&a.1).0 < least(&b.1).0;
            let (left, right) = ((a, m.clone()), (m, b));
            if left_first {
                stack.push(right);
                stack.push(left);
            } else {
                stack.push(left);
                stack.push(right);
            }
        }
    }
    let p = probe(&mut f, motion, best.1)?;
    Ok(VenueGap {
        against: what,
        distance_m: best.0,
        head_sigma_m: best.1,
        bench: best.2,
        corner: nearest_corner(&p.outlines[best.2], &venue.obstacles[k]),
        undershoot_m: VENUE_TOL_M
            .max(capped_m)
            .max(best.0 - floor_m.max(best.0 - VENUE_TOL_M)),
    })
}

/// The gap to each wall, from the footprint's sides.
fn wall_gaps(venue: &Venue, found: &FootprintFound) -> [VenueGap; 4] {
    Wall::ALL.map(|wall| {
        let (side, inwards): (Side, fn(f64, &Venue) -> f64) = match wall {
            Wall::West => (Side::MinX, |v, _| v),
            Wall::East => (Side::MaxX, |v, h| h.width_m - v),
            Wall::South => (Side::MinY, |v, _| v),
            Wall::North => (Side::MaxY, |v, h| h.depth_m - v),
        };
        let s = found
            .sides
            .iter()
            .find(|s| s.side == side)
            .expect("every side searched");
        VenueGap {
            against: Against::Wall(wall),
            distance_m: inwards(s.value_m, venue),
            head_sigma_m: s.head_sigma_m,
            bench: s.bench,
            corner: s.corner,
            undershoot_m: s.overshoot_m,
        }
    })
}

/// Every stretch of head travel between `s0` and `s1` in which some bench is closer than the
/// clearance to `what`, by the conservative advancement of the module doc.
fn touches_of(
    motion: &Motion,
    venue: &Venue,
    what: Against,
    s0: f64,
    s1: f64,
    safety: f64,
) -> Result<Vec<Touch>, FootprintError> {
    let cancel = Cancel::current();
    let mut f = Formation::new(&motion.dragon);
    let mut d = Vec::new();
    let mut at = |f: &mut Formation, sigma: f64| -> Result<(f64, f64), FootprintError> {
        let p = probe(f, motion, sigma)?;
        distances(&p, venue, what, &mut d);
        // The excess over the clearance, and the fastest bench that could close it.
        let g = least(&d).0 - venue.clearance_m;
        let rate = p.rates.iter().fold(0.0_f64, |a, &r| a.max(r));
        Ok((g, rate))
    };
    let mut touches = Vec::new();
    let (mut sigma, (mut g, mut rate)) = (s0, at(&mut f, s0)?);
    let mut open = (g < 0.0).then_some(s0);
    let mut steps = 0usize;
    while sigma < s1 && steps < MAX_TOUCH_STEPS {
        steps += 1;
        if steps.is_multiple_of(CHECK_EVERY) {
            cancel.check().map_err(FootprintError::Stopped)?;
        }
        let advance = (g.abs() / (safety * rate.max(1e-12))).max(TOUCH_MIN_STEP_M);
        let next = (sigma + advance).min(s1);
        let (g1, r1) = at(&mut f, next)?;
        if (g < 0.0) != (g1 < 0.0) {
            let mut excess = |s: f64| at(&mut f, s).map_or(f64::NAN, |(g, _)| g);
            let cross = brent_root(&mut excess, sigma, next, 1e-9).unwrap_or(next);
            match open.take() {
                Some(from) => touches.push(Touch {
                    against: what,
                    from_sigma_m: from,
                    to_sigma_m: cross,
                }),
                None => open = Some(cross),
            }
        }
        (sigma, g, rate) = (next, g1, r1);
    }
    if let Some(from) = open {
        touches.push(Touch {
            against: what,
            from_sigma_m: from,
            to_sigma_m: sigma,
        });
    }
    Ok(touches)
}

/// The least distance from the performance `motion`, with the head between route σ `s0` and
/// `s1`, to each wall (from the footprint `found` of that span) and each obstacle of `venue`:
/// the check without its touches, walls first in [`Wall::ALL`]'s order. An obstacle's
/// search stops once it has shown the distance to be at least `floor_m`: a distance at or
/// above the floor is then one attained, with the true least one somewhere between the floor
/// and it ([`VenueGap::undershoot_m`] says how far); below the floor it is exact to
/// [`VENUE_TOL_M`]. `f64::INFINITY` asks for the exact least distance everywhere.
pub fn venue_gaps(
    motion: &Motion,
    s0: f64,
    s1: f64,
    venue: &Venue,
    found: &FootprintFound,
    floor_m: f64,
) -> Result<Vec<VenueGap>, FootprintError> {
    let safety = ContactOptions::default().safety;
    let mut gaps: Vec<VenueGap> = wall_gaps(venue, found).to_vec();
    for k in 0..venue.obstacles.len() {
        gaps.push(obstacle_gap(motion, venue, k, s0, s1, safety, floor_m)?);
    }
    if let Some((wall, stretches)) = venue.door_wall() {
        // The door's wall is measured by its stretches beside the doorway.
        let (walled, first) = with_stretches(venue, stretches);
        let mut least: Option<VenueGap> = None;
        for k in first..walled.obstacles.len() {
            let mut g = obstacle_gap(motion, &walled, k, s0, s1, safety, floor_m)?;
            g.against = Against::Wall(wall);
            if least.is_none_or(|l| g.distance_m < l.distance_m) {
                least = Some(g);
            }
        }
        let at = Wall::ALL.iter().position(|&w| w == wall).expect("a wall");
        gaps[at] = least.unwrap_or(VenueGap {
            against: Against::Wall(wall),
            distance_m: f64::INFINITY,
            ..gaps[at]
        });
    }
    Ok(gaps)
}

/// `venue` with `stretches` appended to its obstacles, and the index of the first.
fn with_stretches(venue: &Venue, stretches: Vec<Obstacle>) -> (Venue, usize) {
    let first = venue.obstacles.len();
    let mut walled = venue.clone();
    walled.obstacles.extend(stretches);
    (walled, first)
}

/// The performance `motion` with the head between route σ `s0` and `s1` checked against
/// `venue`, its walls from the footprint `found` of that span (see the module doc).
pub fn venue_check(
    motion: &Motion,
    s0: f64,
    s1: f64,
    venue: &Venue,
    found: &FootprintFound,
) -> Result<VenueCheck, FootprintError> {
    let safety = ContactOptions::default().safety;
    let gaps = venue_gaps(motion, s0, s1, venue, found, f64::INFINITY)?;
    let worst = *gaps
        .iter()
        .min_by(|a, b| a.distance_m.total_cmp(&b.distance_m))
        .expect("four walls at least");
    let mut touches = Vec::new();
    let door = venue.door_wall();
    for gap in &gaps {
        if gap.distance_m >= venue.clearance_m {
            continue;
        }
        match &door {
            Some((wall, stretches)) if gap.against == Against::Wall(*wall) => {
                let (walled, first) = with_stretches(venue, stretches.clone());
                for k in first..walled.obstacles.len() {
                    let found = touches_of(motion, &walled, Against::Obstacle(k), s0, s1, safety)?;
                    touches.extend(found.into_iter().map(|t| Touch {
                        against: gap.against,
                        ..t
                    }));
                }
            }
            _ => touches.extend(touches_of(motion, venue, gap.against, s0, s1, safety)?),
        }
    }
    Ok(VenueCheck {
        margin_m: worst.distance_m - venue.clearance_m,
        worst,
        gaps,
        touches,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::{assert_close, rect};

    #[test]
    fn an_open_door_leaves_its_wall_as_the_stretches_beside_the_doorway() {
        let mut v = Venue {
            width_m: 24.0,
            depth_m: 18.0,
            clearance_m: 1.0,
            obstacles: Vec::new(),
            entrance: Some(Entrance {
                centre_m: DVec2::new(12.0, 0.0),
                width_m: 3.0,
            }),
            door_open: false,
        };
        assert!(v.door_wall().is_none());
        v.door_open = true;
        let (wall, stretches) = v.door_wall().unwrap();
        assert_eq!(wall, Wall::South);
        assert_eq!(stretches.len(), 2);
        // A bench in the doorway is 1.35 m from either jamb; one beside it touches the wall.
        let doorway = rect(12.0, 0.0, std::f64::consts::FRAC_PI_2, 1.0, 0.15);
        let beside = rect(6.0, 0.0, std::f64::consts::FRAC_PI_2, 1.0, 0.15);
        let least = |r: &Rect| {
            stretches
                .iter()
                .map(|o| o.signed_distance_m(r))
                .fold(f64::INFINITY, f64::min)
        };
        assert_close(least(&doorway), 1.35, 1e-12);
        assert!(least(&beside) <= 0.0);
        // A door in the corner leaves one stretch.
        v.entrance = Some(Entrance {
            centre_m: DVec2::new(0.0, 1.5),
            width_m: 3.0,
        });
        let (wall, stretches) = v.door_wall().unwrap();
        assert_eq!((wall, stretches.len()), (Wall::West, 1));
    }

    #[test]
    fn a_point_inside_a_rectangle_is_as_deep_as_its_nearest_side() {
        let r = rect(0.0, 0.0, 0.0, 2.0, 1.0);
        assert_close(
            point_signed_distance_m(&r, DVec2::new(0.5, 0.2)),
            -0.8,
            1e-12,
        );
        assert_close(
            point_signed_distance_m(&r, DVec2::new(5.0, 0.0)),
            3.0,
            1e-12,
        );
        assert_close(
            point_signed_distance_m(&r, DVec2::new(5.0, 5.0)),
            5.0,
            1e-12,
        );
    }

    #[test]
    fn a_pillar_is_a_disc_and_a_stage_a_rectangle() {
        let bench = rect(0.0, 0.0, 0.0, 1.1, 0.15);
        let pillar = Obstacle::Circle {
            centre_m: DVec2::new(0.0, 1.15),
            radius_m: 0.5,
        };
        assert_close(pillar.signed_distance_m(&bench), 0.5, 1e-12);
        let stage = Obstacle::Rect {
            corner_m: DVec2::new(2.1, -3.0),
            width_m: 4.0,
            depth_m: 6.0,
        };
        assert_close(stage.signed_distance_m(&bench), 1.0, 1e-12);
        assert!(!stage.inside(10.0, 10.0));
        assert!(!pillar.inside(10.0, 10.0));
    }

    #[test]
    fn an_entrance_lies_on_the_wall_it_names() {
        assert_eq!(
            Wall::at(DVec2::new(12.0, 0.0), 24.0, 18.0),
            Some(Wall::South)
        );
        assert_eq!(
            Wall::at(DVec2::new(24.0, 3.0), 24.0, 18.0),
            Some(Wall::East)
        );
        assert_eq!(Wall::at(DVec2::new(12.0, 1.0), 24.0, 18.0), None);
        assert_eq!(Wall::at(DVec2::new(30.0, 0.0), 24.0, 18.0), None);
    }
}
