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
//! Pairs further apart than the broad-phase margin m (see [`crate::collide::BroadPhase`]) get
//! one global bound instead: the sum of the two largest point-speed bounds |u_k| + |ω_k| R_k
//! over all benches, in the world frame.
//!
//! # The step and why it is safe
//!
//! At time t each near pair has a separating-axis gap g_AB ≥ 0 above the level L that counts as
//! contact (L = 0 for touching). The SAT gap is a lower bound of the Euclidean distance, so
//! the distance cannot fall to L before t + (g_AB − L)/ρ_AB. The step is the smallest of these
//! times over the near pairs, (m − L)/ρ_far for the rest, and a cap.
//!
//! The rates are those at the step's start, so they are inflated by a safety factor κ
//! ([`ContactOptions::safety`], 1.25) and checked again at the step's end: if any near pair's
//! rate, or the global rate, has grown past κ times its value at the start, the step is halved
//! and retried. The rates are continuous along any route (handle tangents and speed ratios are
//! continuous, also across segment joins), and the cap ([`ContactOptions::max_step_s`]) keeps
//! steps short against their rate of change, so checking both ends of a step suffices in
//! practice. A contact window can therefore never be jumped over, however short it is:
//! unlike a fixed-step scan, the walk slows down wherever any pair comes close.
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
use crate::collide::{BroadPhase, Feature, PairFilter, Separation, sat_gap_m, separation};
use crate::dragon::Dragon;
use crate::rect::Rect;
use crate::roots::{brent_root, golden_max};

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
    /// Broad-phase margin: pairs further apart share one global rate bound.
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
            margin_m: 1.0,
            safety: 1.25,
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

#[derive(Clone, Copy, Debug)]
struct NearPair {
    i: u32,
    j: u32,
    gap_m: f64,
    rate: f64,
}

/// Everything known about one moment of the walk.
#[derive(Clone, Debug, Default)]
struct Snapshot {
    time_s: f64,
    rects: Vec<Rect>,
    motions: Vec<BenchMotion>,
    pairs: Vec<NearPair>,
    far_rate: f64,
}

impl Snapshot {
    /// The near pair with the smallest gap.
    fn limiting(&self) -> Option<NearPair> {
        self.pairs
            .iter()
            .copied()
            .min_by(|a, b| a.gap_m.total_cmp(&b.gap_m))
    }
}

/// Reusable storage for contact searches: a formation, two snapshots and the broad phase.
/// After the first search on a dragon of a given size, searches allocate nothing per step.
#[derive(Clone, Debug)]
pub struct ContactSearch {
    formation: Formation,
    broad: BroadPhase,
    now: Snapshot,
    next: Snapshot,
    samples: Vec<(f64, f64, u32, u32)>,
}

impl ContactSearch {
    /// Storage for motions of `dragon`.
    pub fn new(dragon: &Dragon) -> Self {
        Self {
            formation: Formation::new(dragon),
            broad: BroadPhase::new(),
            now: Snapshot::default(),
            next: Snapshot::default(),
            samples: Vec::new(),
        }
    }

    /// Place the motion at `time_s` and fill `snap` (a field of `self`, selected by `which`).
    fn snapshot(
        &mut self,
        motion: &Motion,
        time_s: f64,
        opts: &ContactOptions,
        into_next: bool,
    ) -> Result<(), PlaceError> {
        motion.place(&mut self.formation, time_s)?;
        let snap = if into_next {
            &mut self.next
        } else {
            &mut self.now
        };
        let dragon = &motion.dragon;
        let handles = self.formation.handles();
        snap.time_s = time_s;
        snap.rects.clear();
        snap.motions.clear();
        let (mut top1, mut top2) = (0.0_f64, 0.0_f64);
        for bench in 0..dragon.benches() {
            let r = self.formation.outline(dragon, bench);
            let m = BenchMotion::of(
                &handles[bench],
                &handles[bench + 1],
                &r,
                motion.head_speed_m_s,
            );
            let p = m.point_speed_bound();
            if p > top1 {
                top2 = top1;
                top1 = p;
            } else if p > top2 {
                top2 = p;
            }
            snap.rects.push(r);
            snap.motions.push(m);
        }
        snap.far_rate = (top1 + top2).max(1e-12);
        snap.pairs.clear();
        let (rects, motions, pairs) = (&snap.rects, &snap.motions, &mut snap.pairs);
        self.broad
            .for_each_pair(rects, opts.margin_m, opts.pairs, |i, j| {
                pairs.push(NearPair {
                    i: i as u32,
                    j: j as u32,
                    gap_m: sat_gap_m(&rects[i], &rects[j]),
                    rate: closing_rate_bound(&motions[i], &motions[j]).max(1e-12),
                });
            });
        Ok(())
    }

    /// The longest safe step from `now` for separations to stay above `level_m`.
    fn budget(&self, level_m: f64, opts: &ContactOptions) -> f64 {
        let k = opts.safety;
        let mut dt = ((opts.margin_m - level_m) / (k * self.now.far_rate)).min(opts.max_step_s);
        for p in &self.now.pairs {
            dt = dt.min((p.gap_m - level_m) / (k * p.rate));
        }
        dt.max(0.0)
    }

    /// Whether the rates at `next` stay within the safety factor of those at `now`.
    fn rates_hold(&self, opts: &ContactOptions) -> bool {
        let k = opts.safety;
        if self.next.far_rate > k * self.now.far_rate {
            return false;
        }
        let m = &self.next.motions;
        self.now
            .pairs
            .iter()
            .all(|p| closing_rate_bound(&m[p.i as usize], &m[p.j as usize]) <= k * p.rate + 1e-12)
    }

    /// Take one validated step of at most `dt` from `now` into `next`; returns its length.
    fn step(
        &mut self,
        motion: &Motion,
        mut dt: f64,
        opts: &ContactOptions,
    ) -> Result<f64, PlaceError> {
        let t = self.now.time_s;
        loop {
            self.snapshot(motion, t + dt, opts, true)?;
            if self.rates_hold(opts) || dt <= 1e-15 * t.abs().max(1.0) {
                return Ok(dt);
            }
            dt *= 0.5;
        }
    }

    /// Exact signed distance of benches `i < j` at `time_s`.
    fn pair_distance(
        &mut self,
        motion: &Motion,
        i: usize,
        j: usize,
        time_s: f64,
    ) -> Result<Separation, PlaceError> {
        motion.place(&mut self.formation, time_s)?;
        let d = &motion.dragon;
        Ok(separation(
            &self.formation.outline(d, i),
            &self.formation.outline(d, j),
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
        self.snapshot(motion, t0_s, opts, false)?;
        let mut steps = 0usize;
        if let Some(p) = self.now.limiting()
            && p.gap_m <= level
        {
            return Ok(Some(self.contact_at(motion, p, t0_s, steps)?));
        }
        loop {
            let t = self.now.time_s;
            if let Some(p) = self.now.limiting()
                && p.gap_m - level <= opts.touch_m
            {
                return Ok(Some(self.refine(motion, p, opts, steps)?));
            }
            if t >= t1_s {
                return Ok(None);
            }
            if steps >= opts.max_steps {
                return Err(ContactError::StepLimit { time_s: t });
            }
            let dt = self.budget(level, opts).min(t1_s - t);
            let dt = self.step(motion, dt, opts)?;
            steps += 1;
            let t_next = t + dt;
            if let Some(p) = self.next.limiting()
                && p.gap_m < level
            {
                // The bound was beaten (only by rounding): the crossing lies in this step.
                let (i, j) = (p.i as usize, p.j as usize);
                let root = brent_root(
                    |tau| {
                        self.pair_distance(motion, i, j, tau)
                            .map_or(f64::NAN, |s| s.distance_m - level)
                    },
                    t,
                    t_next,
                    0.1 * opts.time_tol_s,
                )
                .unwrap_or(t_next);
                return Ok(Some(self.contact_at(motion, p, root, steps)?));
            }
            std::mem::swap(&mut self.now, &mut self.next);
            if dt == 0.0 {
                return Err(ContactError::StepLimit { time_s: t });
            }
        }
    }

    /// A contact of pair `p` at `time_s`.
    fn contact_at(
        &mut self,
        motion: &Motion,
        p: NearPair,
        time_s: f64,
        steps: usize,
    ) -> Result<Contact, PlaceError> {
        let (i, j) = (p.i as usize, p.j as usize);
        let s = self.pair_distance(motion, i, j, time_s)?;
        Ok(Contact {
            time_s,
            benches: (i, j),
            feature: s.feature,
            separation_m: s.distance_m,
            steps,
        })
    }

    /// The walk stands within `touch_m` of the level with pair `p`: find where it crosses.
    fn refine(
        &mut self,
        motion: &Motion,
        p: NearPair,
        opts: &ContactOptions,
        steps: usize,
    ) -> Result<Contact, PlaceError> {
        let t = self.now.time_s;
        let (i, j) = (p.i as usize, p.j as usize);
        let level = opts.level_m;
        // No other pair can reach the level before t + other_budget.
        let k = opts.safety;
        let mut other = (opts.margin_m - level) / (k * self.now.far_rate);
        for q in &self.now.pairs {
            if (q.i, q.j) != (p.i, p.j) {
                other = other.min((q.gap_m - level) / (k * q.rate));
            }
        }
        let mut lo = t;
        let mut h = opts.time_tol_s;
        while h <= other.min(1e-3) {
            let tau = t + h;
            let f = self.pair_distance(motion, i, j, tau)?.distance_m - level;
            if f < 0.0 {
                let root = brent_root(
                    |x| {
                        self.pair_distance(motion, i, j, x)
                            .map_or(f64::NAN, |s| s.distance_m - level)
                    },
                    lo,
                    tau,
                    0.1 * opts.time_tol_s,
                )
                .unwrap_or(tau);
                return self.contact_at(motion, p, root, steps);
            }
            lo = tau;
            h *= 2.0;
        }
        // A graze within touch_m that does not cross (yet): a touch at t.
        self.contact_at(motion, p, t, steps)
    }

    /// The smallest signed separation of any accepted pair over `[t0, t1]`.
    ///
    /// The walk advances against a moving level, `tol_m` below the best separation seen so
    /// far, so every moment of the interval is certified to stay above `best − tol_m`
    /// ([`Extreme::lower_bound_m`]). Every local minimum of the walk's samples within `tol_m`
    /// of the best is then refined by golden-section search on the exact signed distance of
    /// the pairs that limited it, and the smallest result is returned. `None` if no accepted
    /// pair ever came within the broad-phase margin.
    pub fn min_separation(
        &mut self,
        motion: &Motion,
        t0_s: f64,
        t1_s: f64,
        tol_m: f64,
        opts: &ContactOptions,
    ) -> Result<Option<Extreme>, ContactError> {
        let tol_m = tol_m.max(1e-12);
        self.samples.clear();
        self.snapshot(motion, t0_s, opts, false)?;
        let mut best = f64::INFINITY;
        let mut steps = 0usize;
        loop {
            let t = self.now.time_s;
            if let Some(p) = self.now.limiting() {
                best = best.min(p.gap_m);
                self.samples.push((t, p.gap_m, p.i, p.j));
            } else {
                self.samples.push((t, f64::INFINITY, 0, 0));
            }
            if t >= t1_s {
                break;
            }
            if steps >= opts.max_steps {
                return Err(ContactError::StepLimit { time_s: t });
            }
            let level = best.min(opts.margin_m) - tol_m;
            let dt = self.budget(level, opts).min(t1_s - t);
            let dt = self.step(motion, dt, opts)?;
            steps += 1;
            std::mem::swap(&mut self.now, &mut self.next);
            if dt == 0.0 {
                return Err(ContactError::StepLimit { time_s: t });
            }
        }
        if !best.is_finite() {
            return Ok(None);
        }
        let samples = std::mem::take(&mut self.samples);
        let n = samples.len();
        let mut result: Option<Extreme> = None;
        for k in 0..n {
            let g = samples[k].1;
            let left = if k > 0 {
                samples[k - 1].1
            } else {
                f64::INFINITY
            };
            let right = if k + 1 < n {
                samples[k + 1].1
            } else {
                f64::INFINITY
            };
            if g > best + tol_m || g > left || g > right {
                continue;
            }
            let lo = samples[k.saturating_sub(1)].0;
            let hi = samples[(k + 1).min(n - 1)].0;
            let mut pairs = [(samples[k].2, samples[k].3); 3];
            if k > 0 {
                pairs[1] = (samples[k - 1].2, samples[k - 1].3);
            }
            if k + 1 < n {
                pairs[2] = (samples[k + 1].2, samples[k + 1].3);
            }
            let mut eval = |tau: f64| -> f64 {
                if motion.place(&mut self.formation, tau).is_err() {
                    return f64::NEG_INFINITY;
                }
                let d = &motion.dragon;
                let mut m = f64::INFINITY;
                for &(i, j) in &pairs {
                    let (i, j) = (i as usize, j as usize);
                    m = m.min(crate::collide::signed_distance_m(
                        &self.formation.outline(d, i),
                        &self.formation.outline(d, j),
                    ));
                }
                -m
            };
            let (tau, neg) = if hi > lo {
                golden_max(&mut eval, lo, hi, opts.time_tol_s)
            } else {
                (lo, eval(lo))
            };
            let value = -neg;
            if result.is_none_or(|r| value < r.separation.distance_m) {
                // Name the pair that attains the minimum at tau.
                motion.place(&mut self.formation, tau)?;
                let d = &motion.dragon;
                let mut pick = (pairs[0].0 as usize, pairs[0].1 as usize);
                let mut sep = separation(
                    &self.formation.outline(d, pick.0),
                    &self.formation.outline(d, pick.1),
                );
                for &(i, j) in &pairs[1..] {
                    let s = separation(
                        &self.formation.outline(d, i as usize),
                        &self.formation.outline(d, j as usize),
                    );
                    if s.distance_m < sep.distance_m {
                        sep = s;
                        pick = (i as usize, j as usize);
                    }
                }
                result = Some(Extreme {
                    time_s: tau,
                    benches: pick,
                    separation: sep,
                    lower_bound_m: best - tol_m,
                    steps,
                });
            }
        }
        self.samples = samples;
        Ok(result)
    }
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
    fn no_contact_early_on_the_contest_coil() {
        let m = CoilIn::CONTEST.motion();
        let c = first_contact(&m, 0.0, 100.0, &ContactOptions::default()).unwrap();
        assert!(c.is_none());
    }
}
