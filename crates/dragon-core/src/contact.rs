//! First contact along a motion, and the smallest separation over a time interval, by
//! conservative advancement: a walk in time whose every step is provably too short for any
//! pair of benches to close the gap it had at the step's start.
//!
//! # The bound
//!
//! Bench k is rigid. From its two handles (positions p_f, p_r, velocities v_f, v_r, from
//! [`Handle::velocity`]) come its centre c_k = (p_f + p_r)/2, the centre's velocity
//! u_k = (v_f + v_r)/2 and its angular velocity ω_k = (p_f − p_r) × (v_f − v_r) / |p_f − p_r|².
//! Every point x of its outline moves at u_k + ω_k (x − c_k)⊥, and |x − c_k| ≤ R_k, the
//! outline's circumradius.
//!
//! The distance between two outlines A and B does not change when one rigid motion is applied
//! to both, so measure it in the frame that moves with A. There A is still, and a point x of B
//! moves at
//!
//! ```text
//! (u_B − u_A) − ω_A (c_B − c_A)⊥ + (ω_B − ω_A)(x − c_B)⊥,
//! ```
//!
//! whose length is at most ρ_AB = |Δu − ω_A Δc⊥| + |Δω| R_B. A set that stays still and a set
//! whose points move no faster than ρ cannot change their distance faster than ρ: the signed
//! distance (gap, or minus the penetration depth) is 1-Lipschitz in the Hausdorff distance of
//! the two sets. The same holds in B's frame; the smaller of the two bounds is used. Benches on
//! neighbouring turns of a spiral turn at almost the same rate, so the rotation nearly
//! cancels and the bound is far tighter than the sum of the two benches' speeds.
//!
//! A sharper bound per separating axis: the SAT gap is the largest of four gaps, one per face
//! normal. For a normal n of A, fixed in A's frame, the gap |Δc·n| − r_A(n) − r_B(n) falls no
//! faster than ρ_n = |V·n| + |Δω| R_B, where V = Δu − ω_A Δc⊥ is B's centre velocity in A's
//! frame (B's half-extent along n changes by at most |Δω| R_B as it turns, by Cauchy–Schwarz).
//! Likewise for B's normals in B's frame. While any one axis gap stays above the level, so does
//! the SAT gap, so a pair may use the longest of its budgets (g_n − L)/ρ_n and the distance
//! budget. Benches on neighbouring turns slide along each other; their normal gaps barely move.
//!
//! Pairs the broad phase leaves out share one bound instead. Let P_k bound the speed of every
//! point of bench k in one common rigid frame, fitted by least squares to the benches' motion
//! (any rigid frame preserves distances; this one follows the dragon's swirl, so the bounds are
//! several times smaller than world-frame speeds). With P_ref the 80th percentile of the P_k
//! and the far horizon H = m / (2κ P_ref), bench k's bounds are grown by κ H max(P_k, P_ref)
//! (plus half the level when it is positive). A pair left out is further apart than the two
//! growths, m + κH(P_i + P_j − 2P_ref)⁺ ≥ κ H (P_i + P_j), so it cannot reach the level
//! within H. The few fast benches (the head deep in the coil) get wide bounds rather than
//! shortening every step. A pair whose boxes overlap but whose separating-axis gap (a lower
//! bound of its distance) already exceeds the two growths is just as safe, so it joins the far
//! pairs; a single cross-axis gap, tried first, usually shows this at a third of the cost.
//!
//! # The step and why it is safe
//!
//! At time t each near pair has a separating-axis gap g_AB above the level L that counts as
//! contact (L = 0 for touching). The SAT gap is a lower bound of the Euclidean distance, and
//! equals the signed distance at and below zero, so the pair cannot reach L before
//! t + (g_AB − L)/ρ_AB. The step is the smallest of these times over the near pairs, the far
//! horizon H for the rest, and a cap.
//!
//! The rates are those at the step's start, so they are inflated by a safety factor κ
//! ([`ContactOptions::safety`], 1.1) and checked again at the step's end: if any near pair's
//! rate has grown past the rate that would close its gap within the step, or any bench's
//! speed bound past what its growth covers, the step is halved and retried. The rates are continuous along any route (handle tangents and speed ratios are
//! continuous, also across segment joins), and the cap ([`ContactOptions::max_step_s`]) keeps
//! steps short against their rate of change, so checking both ends of a step suffices in
//! practice. A contact window can therefore never be jumped over, however short it is:
//! unlike a fixed-step scan, the walk slows down wherever any pair comes close.
//!
//! # Focused stretches
//!
//! Late in a coil the step is limited by a few pairs near the head while every other pair has
//! seconds of budget. The walk then places only the first K benches (those the limiting pairs
//! need) until the untracked pairs' budgets from the last full snapshot run out. At the end of
//! such a stretch, or at a contact found inside it, a full snapshot checks that the untracked
//! pairs and the far pairs kept within those budgets; if not, the stretch is undone and tried
//! again half as long.
//!
//! # Refinement
//!
//! Near a contact the gap shrinks geometrically with each step. Once the limiting pair's gap
//! is below [`ContactOptions::touch_m`], probes at growing offsets find a time where that pair
//! overlaps, and [`brent_root`] on its exact signed distance pins the crossing to
//! [`ContactOptions::time_tol_s`]. A graze that comes within `touch_m` and never crosses counts
//! as a touch at the walk's time.

use glam::DVec2;

use crate::chain::{Formation, Handle, Motion, PlaceError};
use crate::collide::{
    BroadPhase, Feature, PairFilter, Separation, cross_axis_gap_m, sat_axis_gaps_m, separation,
};
use crate::dragon::Dragon;
use crate::rect::Rect;
use crate::roots::{brent_root, golden_max};

/// The span over which [`ContactSearch::min_separation`] follows one pair's valley directly.
pub const VALLEY_SPAN_S: f64 = 0.5;

/// How close to the best separation so far a pair must come for
/// [`ContactSearch::min_separation`] to search its valley directly rather than walk through it.
pub const VALLEY_TRIGGER_M: f64 = 1e-3;

/// How a contact search walks and what counts as a contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactOptions {
    /// Signed separation that counts as contact: 0 for touching; −d to look for overlaps
    /// deeper than d.
    pub level_m: f64,
    /// Accuracy of the reported contact time.
    pub time_tol_s: f64,
    /// A gap this close to the level ends the walk and starts the refinement.
    pub touch_m: f64,
    /// Broad-phase margin m: the growth of the slower benches' bounds is m/2; it sets the far
    /// horizon (see the module doc).
    pub margin_m: f64,
    /// Factor by which rates may grow within one step before it is shortened.
    pub safety: f64,
    /// Longest step.
    pub max_step_s: f64,
    /// Which pairs count.
    pub pairs: PairFilter,
    /// Give up after this many steps (a guard against endless grazes).
    pub max_steps: usize,
}

impl Default for ContactOptions {
    fn default() -> Self {
        Self {
            level_m: 0.0,
            time_tol_s: 1e-9,
            touch_m: 1e-11,
            margin_m: 0.6,
            safety: 1.1,
            max_step_s: 2.0,
            pairs: PairFilter::All,
            max_steps: 5_000_000,
        }
    }
}

/// Why a contact search stopped without an answer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactError {
    /// The motion cannot be placed at this time.
    Place(PlaceError),
    /// The step limit was reached at this time.
    StepLimit {
        /// Where the walk was.
        time_s: f64,
    },
}

impl From<PlaceError> for ContactError {
    fn from(e: PlaceError) -> Self {
        Self::Place(e)
    }
}

impl std::fmt::Display for ContactError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Place(e) => e.fmt(f),
            Self::StepLimit { time_s } => {
                write!(
                    f,
                    "the contact search reached its step limit at t = {time_s} s"
                )
            }
        }
    }
}

impl std::error::Error for ContactError {}

/// The first contact found along a motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// When the separation of the pair first reaches the level.
    pub time_s: f64,
    /// The two benches, 0-based, `benches.0 < benches.1`.
    pub benches: (usize, usize),
    /// The touching corner and side; `feature.side_of_first` refers to `benches.0`.
    pub feature: Feature,
    /// The pair's signed distance at `time_s` (the level, to within the time tolerance).
    pub separation_m: f64,
    /// Conservative-advancement steps taken.
    pub steps: usize,
    /// Formations placed in all: steps, retried steps and refinement.
    pub placements: usize,
}

/// The smallest separation over an interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extreme {
    /// When it occurs.
    pub time_s: f64,
    /// The pair, 0-based, `benches.0 < benches.1`.
    pub benches: (usize, usize),
    /// Their separation there (`distance_m` is the exact signed distance).
    pub separation: Separation,
    /// A certified lower bound: no accepted pair comes closer than this anywhere in the
    /// interval (the walk's tolerance below the best value it saw).
    pub lower_bound_m: f64,
    /// Steps taken.
    pub steps: usize,
    /// Formations placed in all: steps, retried steps and refinement.
    pub placements: usize,
}

/// One sample of a formation's smallest separation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TracePoint {
    /// Time.
    pub time_s: f64,
    /// The closest pair's signed distance.
    pub separation_m: f64,
    /// The closest pair, 0-based.
    pub benches: (usize, usize),
}

/// The rigid motion of one bench at one moment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BenchMotion {
    /// Centre of the outline.
    pub centre: DVec2,
    /// Velocity of the centre.
    pub velocity: DVec2,
    /// Angular velocity, counterclockwise positive.
    pub omega_rad_s: f64,
    /// Circumradius of the outline about its centre.
    pub reach_m: f64,
}

impl BenchMotion {
    /// The motion of the bench spanning handles `front` and `rear` at `head_speed_m_s`.
    #[inline]
    pub fn of(front: &Handle, rear: &Handle, outline: &Rect, head_speed_m_s: f64) -> Self {
        let (vf, vr) = (
            front.velocity(head_speed_m_s),
            rear.velocity(head_speed_m_s),
        );
        let d = front.position - rear.position;
        Self {
            centre: outline.centre,
            velocity: 0.5 * (vf + vr),
            omega_rad_s: d.perp_dot(vf - vr) / d.length_squared(),
            reach_m: outline.circumradius_m(),
        }
    }

    /// No point of the outline moves faster than this.
    #[inline]
    pub fn point_speed_bound(&self) -> f64 {
        self.velocity.length() + self.omega_rad_s.abs() * self.reach_m
    }
}

/// How fast the distance between two benches can shrink: the smaller of the bounds in the
/// frames moving with either bench (see the module doc).
#[inline]
pub fn closing_rate_bound(a: &BenchMotion, b: &BenchMotion) -> f64 {
    let dc = b.centre - a.centre;
    let du = b.velocity - a.velocity;
    let dw = (b.omega_rad_s - a.omega_rad_s).abs();
    let in_a = (du - a.omega_rad_s * dc.perp()).length() + dw * b.reach_m;
    let in_b = (du - b.omega_rad_s * dc.perp()).length() + dw * a.reach_m;
    in_a.min(in_b)
}

/// Bounds on how fast each separating-axis gap of a pair can fall, in the order of
/// [`sat_axis_gaps_m`]: A's axes measured in A's frame, B's axes in B's frame (see the
/// module doc). Sliding past each other along their length costs nothing here.
#[inline]
fn axis_rate_bounds(a: &BenchMotion, ra: &Rect, b: &BenchMotion, rb: &Rect) -> [f64; 4] {
    let dc = b.centre - a.centre;
    let du = b.velocity - a.velocity;
    let dw = (b.omega_rad_s - a.omega_rad_s).abs();
    // B's centre velocity in A's frame, and (up to sign) A's in B's frame.
    let va = du - a.omega_rad_s * dc.perp();
    let vb = du - b.omega_rad_s * dc.perp();
    [
        va.dot(ra.axis).abs() + dw * b.reach_m,
        va.dot(ra.axis.perp()).abs() + dw * b.reach_m,
        vb.dot(rb.axis).abs() + dw * a.reach_m,
        vb.dot(rb.axis.perp()).abs() + dw * a.reach_m,
    ]
}

/// Which bound a pair's budget rests on: one of the four SAT axes, or the distance bound.
const BY_DISTANCE: u8 = 4;

/// The rate bound `bound` (an axis index or [`BY_DISTANCE`]) of benches `i`, `j` in `snap`.
#[inline]
fn rate_bound(snap: &Snapshot, i: usize, j: usize, bound: u8) -> f64 {
    let (a, b) = (&snap.motions[i], &snap.motions[j]);
    if bound == BY_DISTANCE {
        return closing_rate_bound(a, b);
    }
    // One entry of `axis_rate_bounds`, without the other three.
    let (ra, rb) = (&snap.rects[i], &snap.rects[j]);
    let dc = b.centre - a.centre;
    let du = b.velocity - a.velocity;
    let dw = (b.omega_rad_s - a.omega_rad_s).abs();
    match bound {
        0 | 1 => {
            let va = du - a.omega_rad_s * dc.perp();
            let n = if bound == 0 { ra.axis } else { ra.axis.perp() };
            va.dot(n).abs() + dw * b.reach_m
        }
        _ => {
            let vb = du - b.omega_rad_s * dc.perp();
            let n = if bound == 2 { rb.axis } else { rb.axis.perp() };
            vb.dot(n).abs() + dw * a.reach_m
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct NearPair {
    i: u32,
    j: u32,
    /// The separating-axis gap.
    sat_m: f64,
    /// The gap the budget rests on: that of axis `bound`, or `sat_m` for the distance bound.
    gap_m: f64,
    /// How fast `gap_m` can fall.
    rate: f64,
    bound: u8,
}

/// Everything known about one moment of the walk.
#[derive(Clone, Debug, Default)]
struct Snapshot {
    time_s: f64,
    /// Whether every bench was placed and the broad phase run (else: a focused snapshot).
    full: bool,
    rects: Vec<Rect>,
    motions: Vec<BenchMotion>,
    /// Point-speed bounds in the fitted common frame (see [`common_frame_bounds`]).
    speed_bounds: Vec<f64>,
    pairs: Vec<NearPair>,
    /// The reference speed bound: benches slower than this get half the margin of growth in
    /// the broad phase, faster ones proportionally more.
    p_ref: f64,
    /// No pair the broad phase left out can reach the level sooner than this (at rates up to
    /// the safety factor times the speed bounds).
    far_s: f64,
    /// Broad-phase growth of each bench's bounds.
    grow_m: Vec<f64>,
    /// The pair with the smallest separating-axis gap.
    limiting: Option<NearPair>,
    /// The smallest budget of any pair, at the level the snapshot was taken for.
    min_budget_s: f64,
}

impl Snapshot {
    /// The near pair with the smallest gap.
    fn limiting(&self) -> Option<NearPair> {
        self.limiting
    }
}

/// Point-speed bounds of every bench in one common rigid frame, fitted by least squares to the
/// benches' motion, and the sum of the two largest.
///
/// Distances do not change under a rigid motion of the whole plane, so any frame gives valid
/// bounds; the frame that follows the dragon's overall swirl makes them several times smaller
/// than world-frame speeds, which lets the walk take longer steps.
fn common_frame_bounds(motions: &[BenchMotion], out: &mut Vec<f64>) -> f64 {
    out.clear();
    let n = motions.len().max(1) as f64;
    let (mut c_bar, mut u_bar) = (DVec2::ZERO, DVec2::ZERO);
    for m in motions {
        c_bar += m.centre;
        u_bar += m.velocity;
    }
    c_bar /= n;
    u_bar /= n;
    let (mut num, mut den) = (0.0, 0.0);
    for m in motions {
        let dc = m.centre - c_bar;
        num += (m.velocity - u_bar).dot(dc.perp());
        den += dc.length_squared();
    }
    let w = if den > 0.0 { num / den } else { 0.0 };
    let (mut top1, mut top2) = (0.0_f64, 0.0_f64);
    for m in motions {
        let p = (m.velocity - u_bar - w * (m.centre - c_bar).perp()).length()
            + (m.omega_rad_s - w).abs() * m.reach_m;
        if p > top1 {
            top2 = top1;
            top1 = p;
        } else if p > top2 {
            top2 = p;
        }
        out.push(p);
    }
    (top1 + top2).max(1e-12)
}

/// Place handles `0..=benches` of `motion` at `time_s` into `out`, exactly as
/// [`Formation::place`] does (same chord query, same rigid-bench speed identity), for the
/// focused stretches of the walk that only need the first few benches.
fn place_prefix(
    motion: &Motion,
    time_s: f64,
    benches: usize,
    out: &mut Vec<Handle>,
) -> Result<(), PlaceError> {
    let route = &motion.route;
    let sigma_m = motion.head_sigma_m(time_s);
    let head = route
        .locate(sigma_m)
        .ok_or(PlaceError::HeadOffRoute { sigma_m })?;
    out.clear();
    let mut prev = Handle {
        at: head,
        position: route.point(head),
        tangent: route.tangent(head),
        speed_ratio: 1.0,
    };
    out.push(prev);
    for bench in 0..benches {
        let spacing = motion.dragon.spacing_m(bench);
        let at = route
            .chord_behind(prev.at, prev.position, spacing, None)
            .ok_or(PlaceError::NoRoomBehind { handle: bench + 1 })?;
        let position = route.point(at);
        let tangent = route.tangent(at);
        let e = (prev.position - position) / spacing;
        let speed_ratio = prev.speed_ratio * prev.tangent.dot(e) / tangent.dot(e);
        prev = Handle {
            at,
            position,
            tangent,
            speed_ratio,
        };
        out.push(prev);
    }
    Ok(())
}

/// A focused stretch of the walk: until `end_s`, no pair outside the first `benches` benches
/// can reach `level_m` (their budgets at `start_s` say so), so only those benches are placed.
#[derive(Clone, Copy, Debug)]
struct Focus {
    benches: usize,
    start_s: f64,
    end_s: f64,
    level_m: f64,
}

/// A pair left out of the walk until `until_s`, because its valley there was searched
/// directly (see [`ContactSearch::min_separation`]).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Skip {
    i: u32,
    j: u32,
    until_s: f64,
}

/// How a walk ended.
#[derive(Clone, Copy, Debug)]
enum Stop {
    /// The pair stands within `touch_m` of the level at the walk's time.
    Touch(NearPair),
    /// The pair's separation went below the level between the two times.
    Crossed(NearPair, f64, f64),
    /// The end of the interval was reached.
    End,
}

/// Reusable storage for contact searches: a formation, snapshots and the broad phase.
/// After the first search on a dragon of a given size, searches allocate nothing per step.
#[derive(Clone, Debug)]
pub struct ContactSearch {
    formation: Formation,
    prefix: Vec<Handle>,
    broad: BroadPhase,
    now: Snapshot,
    next: Snapshot,
    base: Snapshot,
    focus: Option<Focus>,
    focus_limit_s: f64,
    by_bench: Vec<f64>,
    skips: Vec<Skip>,
    scratch: Vec<f64>,
    placements: usize,
    steps: usize,
}

impl ContactSearch {
    /// Storage for motions of `dragon`.
    pub fn new(dragon: &Dragon) -> Self {
        Self {
            formation: Formation::new(dragon),
            prefix: Vec::new(),
            broad: BroadPhase::new(),
            now: Snapshot::default(),
            next: Snapshot::default(),
            base: Snapshot::default(),
            focus: None,
            focus_limit_s: f64::INFINITY,
            by_bench: Vec::new(),
            skips: Vec::new(),
            scratch: Vec::new(),
            placements: 0,
            steps: 0,
        }
    }

    /// Fill `next` (or `now`) at `time_s`: every bench and the broad phase when `full`,
    /// else the focused benches and their tracked pairs (the pairs of `now`).
    fn snapshot(
        &mut self,
        motion: &Motion,
        time_s: f64,
        level_m: f64,
        opts: &ContactOptions,
        full: bool,
        into_next: bool,
    ) -> Result<(), PlaceError> {
        self.placements += 1;
        let dragon = &motion.dragon;
        let benches = if full {
            dragon.benches()
        } else {
            self.focus.map_or(dragon.benches(), |f| f.benches)
        };
        let handles: &[Handle] = if benches == dragon.benches() {
            motion.place(&mut self.formation, time_s)?;
            self.formation.handles()
        } else {
            place_prefix(motion, time_s, benches, &mut self.prefix)?;
            &self.prefix
        };
        let (snap, tracked) = if into_next {
            (&mut self.next, &self.now.pairs)
        } else {
            (&mut self.now, &self.next.pairs)
        };
        snap.time_s = time_s;
        snap.full = full;
        snap.rects.clear();
        snap.motions.clear();
        for bench in 0..benches {
            let r = dragon.outline(bench, handles[bench].position, handles[bench + 1].position);
            snap.rects.push(r);
            snap.motions.push(BenchMotion::of(
                &handles[bench],
                &handles[bench + 1],
                &r,
                motion.head_speed_m_s,
            ));
        }
        common_frame_bounds(&snap.motions, &mut snap.speed_bounds);
        // The 80th percentile of the speed bounds sets the far-pair horizon; the few faster
        // benches get a wider broad-phase growth instead of shortening every step.
        self.scratch.clear();
        self.scratch.extend_from_slice(&snap.speed_bounds);
        let nth = (self.scratch.len() * 4 / 5).min(self.scratch.len().saturating_sub(1));
        let p_ref = if self.scratch.is_empty() {
            1e-12
        } else {
            *self.scratch.select_nth_unstable_by(nth, f64::total_cmp).1
        }
        .max(1e-12);
        let k = opts.safety;
        snap.p_ref = p_ref;
        snap.far_s = opts.margin_m / (2.0 * k * p_ref);
        snap.grow_m.clear();
        let (far_s, lift) = (snap.far_s, 0.5 * level_m.max(0.0));
        snap.grow_m.extend(
            snap.speed_bounds
                .iter()
                .map(|&p| k * far_s * p.max(p_ref) + lift),
        );
        let (rects, motions, bounds) = (&snap.rects, &snap.motions, &snap.speed_bounds);
        let pairs = &mut snap.pairs;
        pairs.clear();
        // A pair whose gap lasts longer than the longest possible step even at the crude rate
        // P_i + P_j cannot limit the step: skip its exact rate.
        let horizon = k * far_s.min(opts.max_step_s);
        let mut limiting: Option<NearPair> = None;
        let mut min_budget_s = f64::INFINITY;
        let inv_k = 1.0 / opts.safety;
        let grow = &snap.grow_m;
        let mut push = |i: usize, j: usize, drop_far: bool| {
            let (ra, rb) = (&rects[i], &rects[j]);
            // A pair whose gap already exceeds the two growths is as safe as one the broad
            // phase left out (the far bound covers it); one cross-axis gap, far cheaper than
            // the full test, usually shows it for benches on the next turn but one.
            let far_m = if drop_far {
                grow[i] + grow[j]
            } else {
                f64::INFINITY
            };
            if cross_axis_gap_m(ra, rb) > far_m || cross_axis_gap_m(rb, ra) > far_m {
                return;
            }
            let gaps = sat_axis_gaps_m(ra, rb);
            let sat_m = gaps[0].max(gaps[1]).max(gaps[2].max(gaps[3]));
            if sat_m > far_m {
                return;
            }
            let crude = bounds[i] + bounds[j];
            let (mut gap_m, mut rate, mut bound) = (sat_m, crude, BY_DISTANCE);
            if sat_m - level_m < crude * horizon {
                // Could limit the step: take the bound that gives the longest budget.
                let d = closing_rate_bound(&motions[i], &motions[j]);
                if d < rate {
                    rate = d;
                }
                // The axis bounds only lengthen budgets, so they are not needed when the
                // distance bound already gives more than the longest possible step.
                let axes = if sat_m - level_m < rate * horizon {
                    axis_rate_bounds(&motions[i], ra, &motions[j], rb)
                } else {
                    [f64::INFINITY; 4]
                };
                for k in 0..4 {
                    if (gaps[k] - level_m) * rate > (gap_m - level_m) * axes[k] {
                        (gap_m, rate, bound) = (gaps[k], axes[k], k as u8);
                    }
                }
            }
            let p = NearPair {
                i: i as u32,
                j: j as u32,
                sat_m,
                gap_m,
                rate: rate.max(1e-12),
                bound,
            };
            min_budget_s = min_budget_s.min((gap_m - level_m) * inv_k / p.rate);
            if limiting.is_none_or(|q| sat_m < q.sat_m) {
                limiting = Some(p);
            }
            pairs.push(p);
        };
        let skips = &self.skips;
        let skipped = |i: usize, j: usize| {
            skips
                .iter()
                .any(|k| time_s < k.until_s && (k.i as usize, k.j as usize) == (i, j))
        };
        if full {
            self.broad
                .for_each_pair_grown(rects, grow, opts.pairs, |i, j| {
                    if !skipped(i, j) {
                        push(i, j, true)
                    }
                });
        } else {
            // The tracked pairs are those of the other snapshot.
            for p in tracked {
                if !skipped(p.i as usize, p.j as usize) {
                    push(p.i as usize, p.j as usize, false);
                }
            }
        }
        snap.limiting = limiting;
        snap.min_budget_s = min_budget_s;
        Ok(())
    }

    /// The longest safe step from `now` for separations to stay above `level_m`.
    fn budget(&self, opts: &ContactOptions) -> f64 {
        let mut dt = opts.max_step_s;
        match self.focus {
            Some(f) => dt = dt.min(f.end_s - self.now.time_s),
            None => dt = dt.min(self.now.far_s),
        }
        dt = dt.min(self.now.min_budget_s);
        // Land where a skipped pair rejoins the walk.
        for s in &self.skips {
            if s.until_s > self.now.time_s {
                dt = dt.min(s.until_s - self.now.time_s);
            }
        }
        dt.max(0.0)
    }

    /// Whether the step from `now` to `next`, of length `dt`, was safe at the rates found at
    /// its end: no pair's rate may exceed the one that would close its gap within `dt`.
    fn rates_hold(&self, level_m: f64, dt: f64, opts: &ContactOptions) -> bool {
        if self.focus.is_none() && !benches_hold(&self.now, &self.next, dt, opts) {
            return false;
        }
        pairs_hold(&self.now.pairs, &self.next, level_m, dt, |_| true)
    }

    /// Take one validated step of at most `dt` from `now` into `next`, landing exactly on
    /// `t1_s` when it reaches it; returns its length. A step that reaches the end of a focused
    /// stretch lands on it with a full snapshot.
    fn step(
        &mut self,
        motion: &Motion,
        level_m: f64,
        mut dt: f64,
        t1_s: f64,
        opts: &ContactOptions,
    ) -> Result<f64, PlaceError> {
        let t = self.now.time_s;
        loop {
            let mut target = if t + dt >= t1_s { t1_s } else { t + dt };
            let full = self.focus.is_none_or(|f| target >= f.end_s);
            if let Some(f) = self.focus
                && full
            {
                target = f.end_s;
            }
            self.snapshot(motion, target, level_m, opts, full, true)?;
            let taken = target - t;
            if self.rates_hold(level_m, taken, opts) || taken <= 1e-15 * t.abs().max(1.0) {
                return Ok(taken);
            }
            dt = 0.5 * taken;
        }
    }

    /// From a full snapshot `now` whose smallest budget is `dt`: start a focused stretch if the
    /// pairs among the first few benches limit the step far more than everything else.
    fn try_focus(&mut self, level_m: f64, dt: f64, t1_s: f64, opts: &ContactOptions) {
        const GAIN: f64 = 2.0;
        let n = self.now.rects.len();
        let k = opts.safety;
        let far = self.now.far_s;
        let cap = far.min(self.focus_limit_s).min(opts.max_step_s * 64.0);
        if cap < GAIN * dt || n < 8 {
            return;
        }
        self.by_bench.clear();
        self.by_bench.resize(n + 1, f64::INFINITY);
        for p in &self.now.pairs {
            let b = (p.gap_m - level_m) / (k * p.rate);
            let slot = &mut self.by_bench[p.j as usize];
            *slot = slot.min(b);
        }
        // Suffix minima: by_bench[j] = smallest budget of any pair whose larger bench is ≥ j.
        for j in (0..n).rev() {
            self.by_bench[j] = self.by_bench[j].min(self.by_bench[j + 1]);
        }
        let Some(benches) = (2..=n / 2).find(|&b| self.by_bench[b] >= GAIN * dt) else {
            return;
        };
        let mut end_s = (self.now.time_s + cap.min(self.by_bench[benches])).min(t1_s);
        for s in &self.skips {
            if s.until_s > self.now.time_s {
                // A skipped pair must rejoin at a full snapshot.
                end_s = end_s.min(s.until_s);
            }
        }
        self.base.clone_from(&self.now);
        self.now.pairs.retain(|p| (p.j as usize) < benches);
        let now = &mut self.now;
        now.limiting = now
            .pairs
            .iter()
            .copied()
            .min_by(|a, b| a.sat_m.total_cmp(&b.sat_m));
        now.min_budget_s = now
            .pairs
            .iter()
            .map(|p| (p.gap_m - level_m) / (k * p.rate))
            .fold(f64::INFINITY, f64::min);
        self.focus = Some(Focus {
            benches,
            start_s: self.now.time_s,
            end_s,
            level_m,
        });
    }

    /// At the end of a focused stretch (or at a contact inside it), with a full snapshot in
    /// `check`: did the untracked pairs and the far pairs keep to their budgets?
    fn focus_held(&self, f: &Focus, check: &Snapshot, opts: &ContactOptions) -> bool {
        let dt = check.time_s - f.start_s;
        if dt <= 0.0 {
            return true;
        }
        benches_hold(&self.base, check, dt, opts)
            && pairs_hold(&self.base.pairs, check, f.level_m, dt, |p| {
                (p.j as usize) >= f.benches
            })
    }

    /// Undo a focused stretch whose assumptions failed and forbid one as long again.
    fn abandon_focus(&mut self, f: &Focus) {
        self.now.clone_from(&self.base);
        self.focus = None;
        self.focus_limit_s = 0.5 * (f.end_s - f.start_s);
    }

    /// Conservative advancement over `[t0, t1]` until a pair's gap comes within `touch_m` of
    /// `level_m` (or crosses it).
    fn walk(
        &mut self,
        motion: &Motion,
        t0_s: f64,
        t1_s: f64,
        level: f64,
        touch_m: f64,
        opts: &ContactOptions,
    ) -> Result<Stop, ContactError> {
        self.steps = 0;
        self.focus = None;
        self.focus_limit_s = f64::INFINITY;
        self.snapshot(motion, t0_s, level, opts, true, false)?;
        loop {
            let t = self.now.time_s;
            let limiting = self.now.limiting();
            let mut stop = None;
            if let Some(p) = limiting
                && p.sat_m - level <= touch_m
            {
                stop = Some(Stop::Touch(p));
            }
            if stop.is_none() && t >= t1_s && self.focus.is_none() {
                return Ok(Stop::End);
            }
            if let Some(s) = stop {
                if let Some(f) = self.focus {
                    // Check the untracked pairs at this moment before trusting the contact.
                    self.snapshot(motion, t, f.level_m, opts, true, true)?;
                    if !self.focus_held(&f, &self.next, opts) {
                        self.abandon_focus(&f);
                        continue;
                    }
                }
                return Ok(s);
            }
            if self.steps >= opts.max_steps {
                return Err(ContactError::StepLimit { time_s: t });
            }
            let mut dt = self.budget(opts).min(t1_s - t);
            if self.focus.is_none() && dt < t1_s - t {
                self.try_focus(level, dt, t1_s, opts);
                dt = self.budget(opts).min(t1_s - t);
            }
            let dt = self.step(motion, level, dt, t1_s, opts)?;
            self.steps += 1;
            if let Some(p) = self.next.limiting()
                && p.sat_m < level
            {
                // The bound was beaten (only by rounding): the crossing lies in this step.
                let stop = Stop::Crossed(p, t, t + dt);
                if let Some(f) = self.focus {
                    let held = if self.next.full {
                        self.focus_held(&f, &self.next, opts)
                    } else {
                        self.snapshot(motion, t + dt, f.level_m, opts, true, false)?;
                        self.focus_held(&f, &self.now, opts)
                    };
                    if !held {
                        self.abandon_focus(&f);
                        continue;
                    }
                }
                return Ok(stop);
            }
            let landed_full = self.next.full;
            std::mem::swap(&mut self.now, &mut self.next);
            if let Some(f) = self.focus
                && landed_full
            {
                if self.focus_held(&f, &self.now, opts) {
                    self.focus = None;
                    self.focus_limit_s = f64::INFINITY;
                } else {
                    self.abandon_focus(&f);
                }
            }
            if dt == 0.0 {
                return Err(ContactError::StepLimit { time_s: t });
            }
        }
    }

    /// Exact separation of benches `i < j` at `time_s`, placing only the benches needed.
    fn pair_separation(
        &mut self,
        motion: &Motion,
        i: usize,
        j: usize,
        time_s: f64,
    ) -> Result<Separation, PlaceError> {
        self.placements += 1;
        place_prefix(motion, time_s, j + 1, &mut self.prefix)?;
        let (h, d) = (&self.prefix, &motion.dragon);
        Ok(separation(
            &d.outline(i, h[i].position, h[i + 1].position),
            &d.outline(j, h[j].position, h[j + 1].position),
        ))
    }

    /// The first time in `[t0, t1]` at which an accepted pair's separation reaches
    /// `opts.level_m`, or `None` if none does.
    pub fn first_contact(
        &mut self,
        motion: &Motion,
        t0_s: f64,
        t1_s: f64,
        opts: &ContactOptions,
    ) -> Result<Option<Contact>, ContactError> {
        let level = opts.level_m;
        self.placements = 0;
        self.skips.clear();
        let stop = self.walk(motion, t0_s, t1_s, level, opts.touch_m, opts)?;
        let (p, lo, hi) = match stop {
            Stop::End => return Ok(None),
            Stop::Crossed(p, lo, hi) => (p, lo, hi),
            Stop::Touch(p) => {
                let t = self.now.time_s;
                if p.sat_m <= level {
                    // Already at or past the level where the walk stands (e.g. at t0).
                    return Ok(Some(self.contact_at(motion, p, t)?));
                }
                match self.probe_crossing(motion, p, opts)? {
                    Some((lo, hi)) => (p, lo, hi),
                    // A graze within touch_m that does not cross: a touch at t.
                    None => return Ok(Some(self.contact_at(motion, p, t)?)),
                }
            }
        };
        let (i, j) = (p.i as usize, p.j as usize);
        let root = brent_root(
            |tau| {
                self.pair_separation(motion, i, j, tau)
                    .map_or(f64::NAN, |s| s.distance_m - level)
            },
            lo,
            hi,
            0.1 * opts.time_tol_s,
        )
        .unwrap_or(hi);
        Ok(Some(self.contact_at(motion, p, root)?))
    }

    /// The walk stands within `touch_m` of the level with pair `p`: probe at growing offsets,
    /// never beyond what the other pairs' budgets allow, for a time where `p` has crossed.
    fn probe_crossing(
        &mut self,
        motion: &Motion,
        p: NearPair,
        opts: &ContactOptions,
    ) -> Result<Option<(f64, f64)>, PlaceError> {
        let t = self.now.time_s;
        let (i, j) = (p.i as usize, p.j as usize);
        let level = opts.level_m;
        let k = opts.safety;
        let mut other = match self.focus {
            Some(f) => f.end_s - t,
            None => self.now.far_s,
        };
        for q in &self.now.pairs {
            if (q.i, q.j) != (p.i, p.j) {
                other = other.min((q.gap_m - level) / (k * q.rate));
            }
        }
        let mut lo = t;
        let mut h = opts.time_tol_s;
        while h <= other.min(1e-3) {
            let tau = t + h;
            if self.pair_separation(motion, i, j, tau)?.distance_m - level < 0.0 {
                return Ok(Some((lo, tau)));
            }
            lo = tau;
            h *= 2.0;
        }
        Ok(None)
    }

    /// A contact of pair `p` at `time_s`.
    fn contact_at(
        &mut self,
        motion: &Motion,
        p: NearPair,
        time_s: f64,
    ) -> Result<Contact, PlaceError> {
        let (i, j) = (p.i as usize, p.j as usize);
        let s = self.pair_separation(motion, i, j, time_s)?;
        Ok(Contact {
            time_s,
            benches: (i, j),
            feature: s.feature,
            separation_m: s.distance_m,
            steps: self.steps,
            placements: self.placements,
        })
    }

    /// The smallest signed separation of any accepted pair over `[t0, t1]`.
    ///
    /// Alternates two moves. A walk at the level `best − tol_m` stops where some pair comes
    /// within [`VALLEY_TRIGGER_M`] of the best value found so far; golden-section search on that pair's exact signed
    /// distance over the next [`VALLEY_SPAN_S`] then finds the bottom of its valley (or the
    /// lowest point of the span, if it keeps falling), which becomes the new best. The walk
    /// resumes from there with that pair left out for the span it was searched over. So every
    /// moment is certified to stay above `best − tol_m` ([`Extreme::lower_bound_m`]), and the
    /// reported minimum is the exact bottom of the deepest valley, to the time tolerance.
    ///
    /// `None` if no accepted pair ever came within the broad-phase margin.
    pub fn min_separation(
        &mut self,
        motion: &Motion,
        t0_s: f64,
        t1_s: f64,
        tol_m: f64,
        opts: &ContactOptions,
    ) -> Result<Option<Extreme>, ContactError> {
        let tol_m = tol_m.max(1e-12);
        self.placements = 0;
        self.skips.clear();
        let mut steps = 0usize;
        // Start from the closest pair at t0.
        self.snapshot(motion, t0_s, opts.margin_m, opts, true, false)?;
        let Some(first) = self.now.limiting() else {
            return Ok(None);
        };
        let mut best = self.valley(motion, first, t0_s, t1_s, opts.time_tol_s)?;
        let mut from = t0_s;
        loop {
            let level = best.separation.distance_m - tol_m;
            let stop = self.walk(motion, from, t1_s, level, tol_m + VALLEY_TRIGGER_M, opts)?;
            steps += self.steps;
            let (p, at) = match stop {
                Stop::End => break,
                Stop::Touch(p) => (p, self.now.time_s),
                Stop::Crossed(p, lo, _) => (p, lo),
            };
            let v = self.valley(motion, p, at, t1_s, opts.time_tol_s)?;
            if v.separation.distance_m < best.separation.distance_m {
                best = v;
            }
            from = at;
        }
        self.skips.clear();
        Ok(Some(Extreme {
            lower_bound_m: best.separation.distance_m - tol_m,
            steps,
            placements: self.placements,
            ..best
        }))
    }

    /// Search the valley of pair `p` over `[at, at + VALLEY_SPAN_S]` (clipped to `t1_s`) and
    /// leave the pair out of the walk over that span.
    fn valley(
        &mut self,
        motion: &Motion,
        p: NearPair,
        at: f64,
        t1_s: f64,
        tol_s: f64,
    ) -> Result<Extreme, PlaceError> {
        let (i, j) = (p.i as usize, p.j as usize);
        let hi = (at + VALLEY_SPAN_S).min(t1_s);
        let (tau, _) = self.pair_minimum(motion, (i, j), at, hi, tol_s)?;
        let separation = self.pair_separation(motion, i, j, tau)?;
        self.skips
            .retain(|k| k.until_s > at && (k.i, k.j) != (p.i, p.j));
        self.skips.push(Skip {
            i: p.i,
            j: p.j,
            until_s: hi,
        });
        Ok(Extreme {
            time_s: tau,
            benches: (i, j),
            separation,
            lower_bound_m: f64::NEG_INFINITY,
            steps: 0,
            placements: 0,
        })
    }

    /// The smallest separation of the pair `benches` (0-based, i < j) over `[lo, hi]`, by
    /// golden-section search on its exact signed distance: the bottom of one valley, assuming
    /// the pair's distance is unimodal on the window. Only the benches up to `j` are placed.
    pub fn pair_valley(
        &mut self,
        motion: &Motion,
        benches: (usize, usize),
        lo_s: f64,
        hi_s: f64,
        tol_s: f64,
    ) -> Result<Extreme, PlaceError> {
        self.placements = 0;
        let (tau, _) = self.pair_minimum(motion, benches, lo_s, hi_s, tol_s)?;
        let separation = self.pair_separation(motion, benches.0, benches.1, tau)?;
        Ok(Extreme {
            time_s: tau,
            benches,
            separation,
            lower_bound_m: f64::NEG_INFINITY,
            steps: 0,
            placements: self.placements,
        })
    }

    /// Golden-section minimum of the exact signed distance of `pair` over `[lo, hi]`.
    fn pair_minimum(
        &mut self,
        motion: &Motion,
        (i, j): (usize, usize),
        lo: f64,
        hi: f64,
        tol_s: f64,
    ) -> Result<(f64, f64), PlaceError> {
        if hi <= lo {
            return Ok((lo, self.pair_separation(motion, i, j, lo)?.distance_m));
        }
        let mut failed = None;
        let (tau, neg) = golden_max(
            |x| match self.pair_separation(motion, i, j, x) {
                Ok(s) => -s.distance_m,
                Err(e) => {
                    failed = Some(e);
                    f64::NEG_INFINITY
                }
            },
            lo,
            hi,
            tol_s,
        );
        match failed {
            Some(e) => Err(e),
            None => Ok((tau, -neg)),
        }
    }
}

/// Whether, `dt` after the full snapshot `from`, every pair its broad phase left out is still
/// safe: bench k may cover at most κ·far·max(P_k, P_ref), the share of the growth that keeps
/// each left-out pair's gap above the level (see the module doc).
fn benches_hold(from: &Snapshot, check: &Snapshot, dt: f64, opts: &ContactOptions) -> bool {
    let reach = opts.safety * from.far_s;
    from.speed_bounds
        .iter()
        .zip(&check.speed_bounds)
        .all(|(&p, &q)| q * dt <= reach * p.max(from.p_ref))
}

/// Whether every pair of `pairs` accepted by `select`, with the gap it had `dt` earlier,
/// still moves no faster than the rate that would close that gap within `dt`, at `check`.
fn pairs_hold(
    pairs: &[NearPair],
    check: &Snapshot,
    level_m: f64,
    dt: f64,
    select: impl Fn(&NearPair) -> bool,
) -> bool {
    let crude = &check.speed_bounds;
    pairs.iter().filter(|p| select(p)).all(|p| {
        let (i, j) = (p.i as usize, p.j as usize);
        let allowed = (p.gap_m - level_m) / dt;
        (p.bound == BY_DISTANCE && crude[i] + crude[j] <= allowed)
            || rate_bound(check, i, j, p.bound) <= allowed
    })
}

/// The first contact of `motion` in `[t0_s, t1_s]` (see the module doc), or `None`.
pub fn first_contact(
    motion: &Motion,
    t0_s: f64,
    t1_s: f64,
    opts: &ContactOptions,
) -> Result<Option<Contact>, ContactError> {
    ContactSearch::new(&motion.dragon).first_contact(motion, t0_s, t1_s, opts)
}

/// The smallest separation of `motion` over `[t0_s, t1_s]`, certified to within `tol_m`
/// and refined at its minima (see [`ContactSearch::min_separation`]).
pub fn min_separation(
    motion: &Motion,
    t0_s: f64,
    t1_s: f64,
    tol_m: f64,
    opts: &ContactOptions,
) -> Result<Option<Extreme>, ContactError> {
    ContactSearch::new(&motion.dragon).min_separation(motion, t0_s, t1_s, tol_m, opts)
}

/// The closest pair's signed distance at each of `times_s`, for plotting contact windows.
pub fn separation_trace(
    motion: &Motion,
    times_s: &[f64],
    pairs: PairFilter,
) -> Result<Vec<TracePoint>, PlaceError> {
    let mut formation = Formation::new(&motion.dragon);
    let mut collider = crate::collide::Collider::new();
    let mut out = Vec::with_capacity(times_s.len());
    for &t in times_s {
        motion.place(&mut formation, t)?;
        if let Some(p) = collider.closest_pair(&motion.dragon, &formation, pairs) {
            out.push(TracePoint {
                time_s: t,
                separation_m: p.separation.distance_m,
                benches: p.benches,
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collide::PairFilter;
    use crate::solve::coil::CoilIn;
    use crate::testutil::assert_close;

    #[test]
    fn rate_bound_is_zero_for_a_common_rigid_motion() {
        // Two benches carried by one rotation about the origin: their distance is constant.
        let w = 0.7;
        let mk = |c: DVec2| BenchMotion {
            centre: c,
            velocity: w * c.perp(),
            omega_rad_s: w,
            reach_m: 1.0,
        };
        let (a, b) = (mk(DVec2::new(3.0, 1.0)), mk(DVec2::new(-2.0, 4.0)));
        assert_close(closing_rate_bound(&a, &b), 0.0, 1e-12);
    }

    #[test]
    fn rate_bound_holds_along_the_coil() {
        // The separation of every near pair changes no faster than its bound.
        let m = CoilIn::CONTEST.motion();
        let (t, h) = (300.0, 1e-4);
        let (a, b) = (m.formation_at(t).unwrap(), m.formation_at(t + h).unwrap());
        let d = &m.dragon;
        for i in 0..40 {
            for j in i + 2..d.benches() {
                let (ra, rb) = (a.outline(d, i), a.outline(d, j));
                if crate::collide::signed_distance_m(&ra, &rb) > 1.0 {
                    continue;
                }
                let ma = BenchMotion::of(&a.handles()[i], &a.handles()[i + 1], &ra, 1.0);
                let mb = BenchMotion::of(&a.handles()[j], &a.handles()[j + 1], &rb, 1.0);
                let s0 = crate::collide::signed_distance_m(&ra, &rb);
                let s1 = crate::collide::signed_distance_m(&b.outline(d, i), &b.outline(d, j));
                assert!((s1 - s0).abs() / h <= closing_rate_bound(&ma, &mb) * 1.001 + 1e-9);
            }
        }
    }

    #[test]
    fn single_axis_rate_bound_matches_the_four() {
        let m = CoilIn::CONTEST.motion();
        let f = m.formation_at(250.0).unwrap();
        let d = &m.dragon;
        let mut snap = Snapshot::default();
        for b in 0..d.benches() {
            let r = f.outline(d, b);
            snap.rects.push(r);
            snap.motions.push(BenchMotion::of(
                &f.handles()[b],
                &f.handles()[b + 1],
                &r,
                1.0,
            ));
        }
        let all = axis_rate_bounds(
            &snap.motions[3],
            &snap.rects[3],
            &snap.motions[40],
            &snap.rects[40],
        );
        for k in 0..4u8 {
            assert_close(rate_bound(&snap, 3, 40, k), all[k as usize], 1e-15);
        }
    }

    #[test]
    fn axis_rate_bounds_hold_along_the_coil() {
        // Each separating-axis gap changes no faster than its own bound.
        let m = CoilIn::CONTEST.motion();
        let d = &m.dragon;
        for t in [100.0, 380.0, 410.0] {
            let h = 1e-5;
            let (a, b) = (m.formation_at(t).unwrap(), m.formation_at(t + h).unwrap());
            for i in 0..30 {
                for j in i + 2..d.benches() {
                    let (ra, rb) = (a.outline(d, i), a.outline(d, j));
                    if crate::collide::signed_distance_m(&ra, &rb) > 1.0 {
                        continue;
                    }
                    let ma = BenchMotion::of(&a.handles()[i], &a.handles()[i + 1], &ra, 1.0);
                    let mb = BenchMotion::of(&a.handles()[j], &a.handles()[j + 1], &rb, 1.0);
                    let bounds = axis_rate_bounds(&ma, &ra, &mb, &rb);
                    let g0 = sat_axis_gaps_m(&ra, &rb);
                    let g1 = sat_axis_gaps_m(&b.outline(d, i), &b.outline(d, j));
                    for k in 0..4 {
                        let rate = (g0[k] - g1[k]) / h;
                        assert!(
                            rate <= bounds[k] * 1.001 + 1e-7,
                            "t {t} pair {i} {j} axis {k}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn first_contact_works_on_a_turnaround_route() {
        // Any motion will do: here the question-4 route with a tight turn (tangent points on
        // r = 2.5 m), where the tighter S-curve makes benches meet.
        let geometry = crate::TurnGeometry::new(1.7, 2.5, 2.0).unwrap();
        let m = Motion {
            route: geometry.route(),
            dragon: crate::Dragon::CONTEST,
            head_sigma_at_zero_m: 0.0,
            head_speed_m_s: 1.0,
        };
        let found = first_contact(&m, -20.0, 60.0, &ContactOptions::default()).unwrap();
        let times: Vec<f64> = (0..=8000).map(|k| -20.0 + k as f64 * 0.01).collect();
        let trace = separation_trace(&m, &times, PairFilter::All).unwrap();
        match found {
            Some(c) => {
                assert!(
                    trace
                        .iter()
                        .filter(|p| p.time_s < c.time_s)
                        .all(|p| p.separation_m >= 0.0)
                );
                let f = m.formation_at(c.time_s + 1e-4).unwrap();
                let d = &m.dragon;
                let (i, j) = c.benches;
                assert!(
                    crate::collide::signed_distance_m(&f.outline(d, i), &f.outline(d, j)) < 0.0
                );
            }
            None => assert!(trace.iter().all(|p| p.separation_m >= 0.0)),
        }
    }

    #[test]
    fn prefix_placement_matches_the_formation() {
        let m = CoilIn::CONTEST.motion();
        let f = m.formation_at(333.3).unwrap();
        let mut prefix = Vec::new();
        place_prefix(&m, 333.3, 30, &mut prefix).unwrap();
        assert_eq!(prefix.len(), 31);
        for (a, b) in prefix.iter().zip(f.handles()) {
            assert_close(a.position.x, b.position.x, 1e-12);
            assert_close(a.position.y, b.position.y, 1e-12);
            assert_close(a.speed_ratio, b.speed_ratio, 1e-12);
        }
    }

    #[test]
    fn min_separation_agrees_with_dense_sampling() {
        // Over a stretch with near-contact valleys, the refined minimum is no larger than any
        // directly sampled separation and lies above the certified bound.
        let m = CoilIn::CONTEST.motion();
        let opts = ContactOptions::default();
        let e = min_separation(&m, 395.0, 405.0, 1e-4, &opts)
            .unwrap()
            .unwrap();
        let times: Vec<f64> = (0..=2000).map(|k| 395.0 + k as f64 * 0.005).collect();
        let trace = separation_trace(&m, &times, PairFilter::All).unwrap();
        let sampled = trace
            .iter()
            .map(|p| p.separation_m)
            .fold(f64::INFINITY, f64::min);
        assert!(e.separation.distance_m <= sampled + 1e-12);
        assert!(e.separation.distance_m >= e.lower_bound_m);
        assert!(sampled - e.separation.distance_m < 1e-4);
    }

    #[test]
    fn no_contact_early_on_the_contest_coil() {
        let m = CoilIn::CONTEST.motion();
        let c = first_contact(&m, 0.0, 100.0, &ContactOptions::default()).unwrap();
        assert!(c.is_none());
    }
}
