//! The certificate of a step: a proof, from the two ends of a step alone, that no pair of
//! benches reached the contact level anywhere inside it. The walk proposes steps from the
//! rates at their start; only a step this module certifies is taken.
//!
//! # Every handle moves forwards
//!
//! The head's route station σ grows with time. A handle's station is the first point behind
//! its leader at the bench's spacing L. Say the stretch S of route from the rear handle's
//! station at the step's start to the front handle's at its end has largest curvature κ with
//! κL < 2, or turns in all by less than π/2. Walking back from the front along S, the distance
//! to the front grows strictly (the chord of a stretch that turns by less than π, or by less
//! than π/2 in the second case, makes an acute angle with every tangent on it) and, by Schur's
//! comparison with the circle of curvature κ, reaches L within arc length 2 asin(κL/2)/κ < π/κ.
//! So the rear root is simple, its grip and the front's pull are both positive, and it moves
//! continuously and forwards while its front does. By induction from the head, along the chain,
//! every handle's station is nondecreasing over the step and lies between its values at the
//! two ends, which the formations placed there give exactly. Where neither condition holds the
//! walk cannot certify the step ([`Verdict::Unfollowable`]); that happens only where a bench
//! spans a stretch tighter than its own spacing, next to a chain jump.
//!
//! # How far a bench moves inside the step
//!
//! Take the step from its start (the end is the same, backwards). A handle that moves ℓ ≤ Δs
//! along the route, from x₀ with tangent T, is at x₀ + ℓT + ε with |ε| ≤ κℓ²/2 (Taylor, |x''| =
//! |curvature| ≤ κ). The bench direction e = (p_f − p_r)/L then changes by Δd/L with
//! |e⊥·Δd| ≤ S = max(|a|, |b|, |a − b|) + ε_f + ε_r, a = Δs_f e⊥·T_f, b = Δs_r e⊥·T_r (the
//! worst corner of the box of the two unknown travels). While S < L the bench cannot turn by a
//! right angle, and it turns by at most asin(S/L), so |Δe| ≤ E = 2 sin(asin(S/L)/2). Every
//! point of the outline, at most ρ (the circumradius) from the handles' midpoint c, moves by
//! at most |Δc| + ρE ≤ (Δs_f + Δs_r)/2 + ρE.
//!
//! # A pair that cannot touch
//!
//! For any fixed direction n, the gap between the projections of two outlines on n is a lower
//! bound of their signed distance. Over the step, B's projection moves by n·Δc_B, which lies
//! between ½(min(0, Δs_f n·T_f) + min(0, Δs_r n·T_r)) − ½(ε_f + ε_r) and the like with max, and
//! its half-extent along n changes by at most ρ_B E_B. So each of the four separating-axis
//! gaps at the start, less these drifts, bounds the pair's distance throughout the step, and so
//! does each of the four at the end. Benches that slide past each other along their length
//! lose only second-order terms this way. A pair is safe if the best of the eight bounds stays
//! above the level. Pairs whose bounding boxes, grown by each bench's displacement bound, do not
//! meet at the start are safe without a look.
//!
//! A pair none of the eight bounds clears is tried once more in a frame turning with one of
//! its benches, to second order (the `curvature_bound` module): two benches that swing round
//! a coil together lose their whole travel across a fixed axis, but almost nothing in a frame
//! that swings with them. A pair whose crude bound falls short by most of the two benches'
//! travel is such a pair, so it tries the turning frame first. The order only saves work:
//! each bound is valid alone, and the pair is safe if any clears the level.
//!
//! From a full snapshot whose broad-phase growths cover every bench's displacement bound (plus
//! half the level), only the snapshot's near pairs are judged: every other pair the filter
//! accepts had a gap above the two growths, so its crude bound already clears the level.
//!
//! Every bound is checked to be finite where it is formed; a bound that is not finite
//! certifies nothing.

use glam::DVec2;

use crate::chain::{Dragon, Handle, Motion};
use crate::collide::{BroadPhase, PairFilter, cross_axis_gap_m, half_extents, sat_axis_gaps_m};
use crate::geometry::Rect;
use crate::route::{Route, RoutePoint};

use super::curvature_bound::{PairSide, StepRates, turning_frame_lower_bound_m};
use super::snapshot::NearPair;
use super::station_rates::EndShape;

/// Rounding slack when a handle's station is compared at the two ends of a step: a station
/// may come out a few ulps behind its earlier value where the handle barely moves.
const STATION_SLACK_M: f64 = 1e-9;

/// A pair whose crude bound falls below the level by more than this share of its benches'
/// displacement bounds tries the turning frame first.
const NEAR_SHARE: f64 = 0.8;

/// What the two ends of a step show.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Verdict {
    /// No accepted pair reaches the level inside the step.
    Safe,
    /// Some pair might: a shorter step may still be certified.
    TooLong,
    /// Bench `bench` spans a stretch too tight to show that its handles move forwards.
    Unfollowable {
        /// The bench, 0-based.
        bench: usize,
    },
}

/// One end of a step, as the certificate reads it: per handle its route station and unit
/// tangent, per bench its outline.
#[derive(Clone, Copy, Debug)]
pub(super) struct StepEnd<'a> {
    pub(super) time_s: f64,
    /// Per handle, its place on the route (segment and parameter) and its route station.
    pub(super) points: &'a [RoutePoint],
    pub(super) stations_m: &'a [f64],
    pub(super) tangents: &'a [DVec2],
    /// Per handle, its speed along the route over the head's.
    pub(super) speed_ratios: &'a [f64],
    /// Per handle, the route's signed curvature there, 1/m.
    pub(super) curvatures_per_m: &'a [f64],
    /// Per bench, its shape against the route.
    pub(super) shapes: &'a [EndShape],
    /// For a full snapshot, its near pairs (see [`NearList`]).
    pub(super) near: Option<NearList<'a>>,
    pub(super) rects: &'a [Rect],
}

/// Per handle, what the certificate reads of one end of a step: its route station, unit
/// tangent, speed over the head's and the route's signed curvature there. Kept by the walk's
/// snapshots and by the window closer alike.
#[derive(Clone, Debug, Default)]
pub(super) struct HandleStates {
    points: Vec<RoutePoint>,
    stations_m: Vec<f64>,
    tangents: Vec<DVec2>,
    speed_ratios: Vec<f64>,
    curvatures_per_m: Vec<f64>,
    shapes: Vec<EndShape>,
}

impl HandleStates {
    /// Record `handles` of `dragon`, reusing the storage.
    pub(super) fn record(&mut self, route: &Route, dragon: &Dragon, handles: &[Handle]) {
        self.shapes.clear();
        self.points.clear();
        self.stations_m.clear();
        self.tangents.clear();
        self.speed_ratios.clear();
        self.curvatures_per_m.clear();
        for h in handles {
            self.points.push(h.at);
            self.stations_m.push(route.sigma_m(h.at));
            self.tangents.push(h.tangent);
            self.speed_ratios.push(h.speed_ratio);
            self.curvatures_per_m.push(route.curvature_per_m(h.at));
        }
        for (k, pair) in handles.windows(2).enumerate() {
            let spacing_m = dragon.spacing_m(k);
            let e = (pair[0].position - pair[1].position) / spacing_m;
            self.shapes.push(EndShape::of(
                e,
                (pair[0].tangent, pair[1].tangent),
                (self.curvatures_per_m[k], self.curvatures_per_m[k + 1]),
                spacing_m,
            ));
        }
    }

    /// The end of a step at `time_s` with these handles and the outlines `rects`.
    pub(super) fn step_end<'a>(
        &'a self,
        time_s: f64,
        rects: &'a [Rect],
        near: Option<NearList<'a>>,
    ) -> StepEnd<'a> {
        StepEnd {
            time_s,
            points: &self.points,
            stations_m: &self.stations_m,
            tangents: &self.tangents,
            speed_ratios: &self.speed_ratios,
            curvatures_per_m: &self.curvatures_per_m,
            shapes: &self.shapes,
            near,
            rects,
        }
    }
}

/// A full snapshot's near pairs and the broad-phase growth of each bench they were found
/// with: every pair the filter accepts that is not among them had a gap above the two
/// benches' growths. A step whose displacement bounds (plus half the level) stay within
/// those growths leaves every such pair certified by the first-order bound, so only the
/// listed ones need a look.
#[derive(Clone, Copy, Debug)]
pub(super) struct NearList<'a> {
    pub(super) pairs: &'a [NearPair],
    pub(super) grow_m: &'a [f64],
}

/// How one handle moves over a step.
#[derive(Clone, Copy, Debug, Default)]
struct Travel {
    /// Route distance covered.
    along_m: f64,
    /// Bound on how far it strays from the tangent line at the end it is measured from.
    stray_m: f64,
}

/// How one bench moves over a step, measured from one of its ends.
#[derive(Clone, Copy, Debug, Default)]
struct Drift {
    front: Travel,
    rear: Travel,
    /// Bound on |Δe|, the change of the bench's unit direction.
    turn: f64,
    /// The outline's circumradius about the handles' midpoint.
    reach_m: f64,
    /// Bound on how far any point of the outline moves.
    displacement_m: f64,
}

impl Drift {
    /// Bounds (lo, hi) of n·Δc, the move of the handles' midpoint along `n`, given the
    /// handles' tangents at the end measured from and `dir` (+1 from the start, −1 from the
    /// end).
    #[inline]
    fn shift_along(&self, n: DVec2, tf: DVec2, tr: DVec2, dir: f64) -> (f64, f64) {
        let a = dir * self.front.along_m * n.dot(tf);
        let b = dir * self.rear.along_m * n.dot(tr);
        let stray = 0.5 * (self.front.stray_m + self.rear.stray_m);
        (
            0.5 * (a.min(0.0) + b.min(0.0)) - stray,
            0.5 * (a.max(0.0) + b.max(0.0)) + stray,
        )
    }
}

/// Reusable storage for certificates.
#[derive(Clone, Debug, Default)]
pub(super) struct Certifier {
    from_start: Vec<Drift>,
    from_end: Vec<Drift>,
    grow_m: Vec<f64>,
    /// Per bench, a box that holds its outline throughout the step (see [`swept_boxes`]).
    boxes: Vec<(DVec2, DVec2)>,
    /// Whether the last step's pairs needed the turning frame.
    turning_wanted: bool,
    broad: BroadPhase,
    broad_swept: BroadPhase,
    rates: StepRates,
}

impl Certifier {
    /// Whether the step from `start` to `end` (both covering the first `benches` benches)
    /// keeps every pair that `pairs` and `select` accept above `level_m`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn check(
        &mut self,
        motion: &Motion,
        start: StepEnd<'_>,
        end: StepEnd<'_>,
        benches: usize,
        level_m: f64,
        pairs: PairFilter,
        select: impl Fn(usize, usize) -> bool,
    ) -> Verdict {
        if let Err(v) = self.drifts(&motion.route, &motion.dragon, start, end, benches) {
            return v;
        }
        let lift = 0.5 * level_m.max(0.0);
        self.grow_m.clear();
        self.grow_m
            .extend(self.from_start.iter().map(|d| d.displacement_m + lift));
        let (from_start, from_end) = (&self.from_start, &self.from_end);
        let rates = &mut self.rates;
        rates.clear();
        let h_s = end.time_s - start.time_s;
        let grow_m = &self.grow_m;
        let listed = start.near.filter(|n| {
            n.grow_m.len() >= benches && (0..benches).all(|k| grow_m[k] <= n.grow_m[k])
        });
        if listed.is_none() {
            // Bounding every bench's rates pays only where the turning frame needs them too:
            // where the last step's pairs did.
            let rated = self.turning_wanted.then_some(&mut *rates);
            swept_boxes(
                &mut self.boxes,
                motion,
                (start, end),
                benches,
                rated,
                grow_m,
                lift,
            );
        }
        let mut turned = false;
        let mut safe = true;
        let mut judge = |i: usize, j: usize| {
            if !safe || !select(i, j) {
                return;
            }
            let (ra, rb) = (&start.rects[i], &start.rects[j]);
            // One cross-axis gap less the two displacement bounds settles most pairs at a
            // third of the cost; then the start's four axes, then the end's, then the
            // turning frame's (first, for a pair that moves alongside the other).
            let crude = cross_axis_gap_m(ra, rb).max(cross_axis_gap_m(rb, ra))
                - from_start[i].displacement_m
                - from_start[j].displacement_m;
            if crude > level_m {
                return;
            }
            let known = rates.has(j);
            let mut turning = || match (
                rates.bench(motion, start, end, h_s, i),
                rates.bench(motion, start, end, h_s, j),
            ) {
                (Some(a), Some(b)) => {
                    let side = |k: usize, rates| PairSide {
                        start: &start.rects[k],
                        end: &end.rects[k],
                        rates,
                        displacement_m: from_start[k].displacement_m,
                    };
                    turned = true;
                    turning_frame_lower_bound_m(side(i, a), side(j, b), h_s, level_m)
                }
                _ => f64::NEG_INFINITY,
            };
            // A pair the crude bound misses by far more than the benches' travel is one
            // that moves alongside the other: the turning frame usually settles it, and the
            // fixed axes seldom do. Tried first only once the step's rates reach its benches,
            // so that a step the fixed axes settle never bounds the rates at all.
            let alongside = known
                && crude
                    < -NEAR_SHARE * (from_start[i].displacement_m + from_start[j].displacement_m);
            let mut lower = f64::NEG_INFINITY;
            let cleared = |lower: f64| lower > level_m;
            if alongside {
                lower = tighter(lower, turning());
            }
            if !cleared(lower) {
                lower = tighter(lower, pair_lower_bound(start, &from_start[..], i, j, 1.0));
            }
            if !cleared(lower) {
                lower = tighter(lower, pair_lower_bound(end, &from_end[..], i, j, -1.0));
            }
            if !cleared(lower) && !alongside {
                lower = tighter(lower, turning());
            }
            if !cleared(lower) {
                safe = false;
            }
        };
        match listed {
            Some(n) => {
                for p in n.pairs {
                    let (i, j) = (p.i as usize, p.j as usize);
                    if j < benches && pairs.accepts(i, j) {
                        judge(i, j);
                    }
                }
            }
            None => {
                let boxes = &self.boxes;
                // Each kind of box keeps its own sweep order, which then changes little from
                // one step to the next.
                let broad = if self.turning_wanted {
                    &mut self.broad_swept
                } else {
                    &mut self.broad
                };
                broad.for_each_pair_in_boxes(benches, |k| boxes[k], pairs, judge)
            }
        }
        self.turning_wanted = turned;
        if safe {
            Verdict::Safe
        } else {
            Verdict::TooLong
        }
    }

    /// How far benches `i` and `j` together can move over the step from `start` to `end`
    /// (both covering the first `j + 1` benches): the sum of their displacement bounds
    /// measured from the start, and from the end. Any separation of the two changes from its
    /// value at either end by at most that end's sum, anywhere inside the step.
    pub(super) fn pair_displacement_m(
        &mut self,
        motion: &Motion,
        start: StepEnd<'_>,
        end: StepEnd<'_>,
        (i, j): (usize, usize),
    ) -> Result<(f64, f64), Verdict> {
        self.drifts(&motion.route, &motion.dragon, start, end, j + 1)?;
        let sum = |d: &[Drift]| d[i].displacement_m + d[j].displacement_m;
        Ok((sum(&self.from_start), sum(&self.from_end)))
    }

    /// Each bench's drift from either end of the step, after checking that every handle
    /// moves forwards (see the module doc).
    fn drifts(
        &mut self,
        route: &Route,
        dragon: &Dragon,
        start: StepEnd<'_>,
        end: StepEnd<'_>,
        benches: usize,
    ) -> Result<(), Verdict> {
        self.from_start.clear();
        self.from_end.clear();
        for h in 0..=benches {
            let ds = end.stations_m[h] - start.stations_m[h];
            if ds.is_nan() || ds < -STATION_SLACK_M {
                // A handle went back (or a station is not finite): the step spans a jump.
                return Err(Verdict::TooLong);
            }
        }
        // The bend of the whole stretch the chain covers settles most steps at once.
        let whole = route.bend_between(start.points[benches], end.points[0]);
        let widest = (0..benches)
            .map(|k| dragon.spacing_m(k))
            .fold(0.0, f64::max);
        let all_follow = follows(whole.max_curvature_per_m, whole.turning_rad, widest);
        for k in 0..benches {
            let spacing = dragon.spacing_m(k);
            let kappa = if all_follow {
                whole.max_curvature_per_m
            } else {
                let bend = route.bend_between(start.points[k + 1], end.points[k]);
                if !follows(bend.max_curvature_per_m, bend.turning_rad, spacing) {
                    return Err(Verdict::Unfollowable { bench: k });
                }
                bend.max_curvature_per_m
            };
            let travel = |h: usize| {
                let along_m = (end.stations_m[h] - start.stations_m[h]).max(0.0);
                // Never more than twice the travel, whatever the curvature.
                let stray_m = (0.5 * kappa * along_m * along_m).min(2.0 * along_m);
                Travel { along_m, stray_m }
            };
            let (front, rear) = (travel(k), travel(k + 1));
            let reach = start.rects[k].circumradius_m();
            for (at, out) in [(start, &mut self.from_start), (end, &mut self.from_end)] {
                let e_perp = at.rects[k].axis.perp();
                let a = front.along_m * e_perp.dot(at.tangents[k]);
                let b = rear.along_m * e_perp.dot(at.tangents[k + 1]);
                let s = a.abs().max(b.abs()).max((a - b).abs()) + front.stray_m + rear.stray_m;
                let turn = if s < spacing {
                    2.0 * (0.5 * (s / spacing).asin()).sin()
                } else {
                    2.0
                };
                let displacement_m = 0.5 * (front.along_m + rear.along_m) + reach * turn;
                if !displacement_m.is_finite() {
                    return Err(Verdict::TooLong);
                }
                out.push(Drift {
                    front,
                    rear,
                    turn,
                    reach_m: reach,
                    displacement_m,
                });
            }
        }
        Ok(())
    }
}

/// Per bench, an axis-aligned box holding its outline throughout the step from `start` to
/// `end`, grown by `lift_m`: the start's box grown by the bench's displacement bound
/// (`grow_m`, which includes the lift), cut down, where the step's `rates` (if given) bound
/// the bench, to the box swept between its two ends. Benches whose boxes do not meet stay
/// more than twice the lift apart throughout.
///
/// The swept box: the centre stays within sup|c̈| h²/8 of the chord between its end values
/// (so of the segment between them), and each point's offset from the centre turns on a
/// circle of radius at most ρ through an angle that stays within sup|ω̇| h²/8 of the
/// interval between its end values (below π, since sup|ω| h < π/2), so within ρ(Δθ²/8 +
/// sup|ω̇| h²/8) of the chord of its two end offsets. Every point then stays near the
/// parallelogram of the two segments, inside the centres' box widened by the larger of the
/// two ends' half-extents.
pub(super) fn swept_boxes(
    boxes: &mut Vec<(DVec2, DVec2)>,
    motion: &Motion,
    (start, end): (StepEnd<'_>, StepEnd<'_>),
    benches: usize,
    mut rates: Option<&mut StepRates>,
    grow_m: &[f64],
    lift_m: f64,
) {
    let h_s = end.time_s - start.time_s;
    boxes.clear();
    for (k, grow) in grow_m.iter().enumerate().take(benches) {
        let (r0, r1) = (&start.rects[k], &end.rects[k]);
        let grown = half_extents(r0) + grow;
        let (mut lo, mut hi) = (r0.centre - grown, r0.centre + grown);
        if let Some(b) = rates
            .as_deref_mut()
            .and_then(|r| r.bench(motion, start, end, h_s, k))
            && b.spin_rad_s * h_s < std::f64::consts::FRAC_PI_2
        {
            let turn = b.turned_rad.abs();
            let stray = b.centre_accel_m_s2 * h_s * h_s / 8.0
                + r0.circumradius_m() * (turn * turn / 8.0 + b.spin_accel_rad_s2 * h_s * h_s / 8.0);
            if stray.is_finite() {
                let ext = half_extents(r0).max(half_extents(r1)) + stray + lift_m;
                lo = lo.max(r0.centre.min(r1.centre) - ext);
                hi = hi.min(r0.centre.max(r1.centre) + ext);
            }
        }
        boxes.push((lo, hi));
    }
}

/// The better of a pair's lower bound so far and a new one. A NaN bound certifies nothing, so
/// `max` passes over it.
#[inline]
fn tighter(lower: f64, bound: f64) -> f64 {
    lower.max(bound)
}

/// Whether a bench of spacing `spacing_m` follows a stretch of largest curvature
/// `curvature_per_m` and total turning `turning_rad` with its handles moving forwards.
#[inline]
fn follows(curvature_per_m: f64, turning_rad: f64, spacing_m: f64) -> bool {
    curvature_per_m * spacing_m < 2.0 || turning_rad < std::f64::consts::FRAC_PI_2
}

/// The best of the four separating-axis bounds on the distance of benches `i`, `j` over the
/// step, measured from the end `at` (`dir` +1 for the start, −1 for the end).
#[inline]
fn pair_lower_bound(at: StepEnd<'_>, drifts: &[Drift], i: usize, j: usize, dir: f64) -> f64 {
    let (ra, rb) = (&at.rects[i], &at.rects[j]);
    let (da, db) = (&drifts[i], &drifts[j]);
    let gaps = sat_axis_gaps_m(ra, rb);
    let turning = da.reach_m * da.turn + db.reach_m * db.turn;
    let d = rb.centre - ra.centre;
    let axes = [ra.axis, ra.axis.perp(), rb.axis, rb.axis.perp()];
    let mut best = f64::NEG_INFINITY;
    for (gap, n) in gaps.into_iter().zip(axes) {
        // Orient n from A towards B, as the gap measures it.
        let n = if d.dot(n) >= 0.0 { n } else { -n };
        let (lo_b, _) = db.shift_along(n, at.tangents[j], at.tangents[j + 1], dir);
        let (_, hi_a) = da.shift_along(n, at.tangents[i], at.tangents[i + 1], dir);
        best = best.max(gap + lo_b - hi_a - turning);
    }
    best
}
