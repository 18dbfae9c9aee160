//! The station grid and the formations it rests on. The span is cut into coarse intervals of
//! [`COARSE_FACTOR`] default steps; each where some ratio moves is cut into that many, and
//! every piece again at every station where some handle crosses a join (found by Newton's
//! method, with Brent's as the fallback), so that inside an interval every rᵢ is smooth. At
//! such a kink station r′ has a value on each side, and each interval uses the one on its own
//! side. The grid is also cut wherever the fastest handle changes, where the speed envelope
//! has a corner that no station's quadratic could follow.
//!
//! An [`Evaluator`] places the formation and reads every handle's exact ratio and slope at a
//! station; [`Planner::in_parallel`] runs one on every core.

use super::Planner;
use super::constraints::{Interval, IntervalChain};
use super::head_steps::HeadSteps;
use crate::chain::{CurvatureOverride, Formation, PlaceError, ratio_slopes};
use crate::roots::brent_root;
use crate::route::Route;
use crate::route::{SegmentCurvature, SegmentCurve};

/// Coarse intervals are this many default steps long; where the ratios move they are cut
/// into that many.
pub(super) const COARSE_FACTOR: usize = 16;

/// A coarse interval is cut into fine ones where some ratio changes faster than this, per
/// metre of head travel: elsewhere (the whole dragon on one open coil or a straight) the
/// limits are nearly constant and one interval's quadratic follows them.
const ACTIVE_SLOPE_PER_M: f64 = 1e-3;

/// What is known of the formation at one station.
#[derive(Clone, Debug)]
pub(super) struct StationState {
    pub(super) sigma: f64,
    pub(super) ratios: Vec<f64>,
    /// dr/dσ on the side before and after the station (equal but at kinks).
    pub(super) slopes_before: Vec<f64>,
    pub(super) slopes_after: Vec<f64>,
    pub(super) segments: Vec<usize>,
    /// The handle exactly on a join here and the segment it enters, at a kink station.
    pub(super) kink: Option<(usize, usize)>,
    /// The cap on the head's speed from a [`HeadSteps`] just before and just after the
    /// station, m/s (infinite without one).
    pub(super) head_cap: [f64; 2],
}

impl Default for StationState {
    fn default() -> Self {
        Self {
            sigma: 0.0,
            ratios: Vec::new(),
            slopes_before: Vec::new(),
            slopes_after: Vec::new(),
            segments: Vec::new(),
            kink: None,
            head_cap: [f64::INFINITY; 2],
        }
    }
}

/// Places the formation at stations, one station after another.
pub(super) struct Evaluator<'a> {
    pub(super) route: &'a Route,
    pub(super) dragon: &'a crate::chain::Dragon,
    pub(super) formation: Formation,
    /// The stepped cap on the head's speed, if the plan has one.
    pub(super) steps: Option<&'a HeadSteps>,
}

impl Evaluator<'_> {
    /// The state at `sigma`; `kink` names a handle exactly on the join into segment `.1`.
    pub(super) fn state(
        &mut self,
        sigma: f64,
        kink: Option<(usize, usize)>,
    ) -> Result<StationState, PlaceError> {
        self.formation.place(self.route, self.dragon, sigma)?;
        let h = self.formation.handles();
        let n = h.len();
        let mut s = StationState {
            sigma,
            ratios: h.iter().map(|h| h.speed_ratio).collect(),
            slopes_before: vec![0.0; n],
            slopes_after: vec![0.0; n],
            segments: h.iter().map(|h| h.at.segment).collect(),
            kink,
            head_cap: self
                .steps
                .map_or([f64::INFINITY; 2], |steps| steps.around(sigma)),
        };
        match kink {
            None => {
                ratio_slopes(self.route, h, None, &mut s.slopes_after);
                s.slopes_before.clone_from(&s.slopes_after);
            }
            Some((handle, segment)) => {
                let segs = self.route.segments();
                let before = &segs[segment - 1];
                let after = &segs[segment];
                let side = |curvature_per_m| {
                    Some(CurvatureOverride {
                        handle,
                        curvature_per_m,
                    })
                };
                ratio_slopes(
                    self.route,
                    h,
                    side(before.curvature_per_m(before.end_param())),
                    &mut s.slopes_before,
                );
                ratio_slopes(
                    self.route,
                    h,
                    side(after.curvature_per_m(after.start_param())),
                    &mut s.slopes_after,
                );
            }
        }
        Ok(s)
    }

    /// The exact states at the start, middle and end of `iv`, each end on the interval's own
    /// side of a kink; the start is `carried` where that is the state there (the end of the
    /// interval placed before).
    pub(super) fn exact_states(
        &mut self,
        iv: &Interval,
        carried: Option<StationState>,
    ) -> Result<[StationState; 3], PlaceError> {
        let [a, b] = &iv.ends;
        let left = match carried {
            Some(st) if st.sigma == a.sigma => st,
            _ => self.state(a.sigma, a.side)?,
        };
        let mid = self.state(iv.middle(), None)?;
        let right = self.state(b.sigma, b.side)?;
        Ok([left, mid, right])
    }

    /// Where the fastest handle changes inside (a, b): the station where the fastest handle at
    /// `a` and the one at `b` are equally fast, by Newton's method on the difference of their
    /// exact ratios (kept inside the bracket by bisection). The speed envelope has a corner
    /// there, which a station resolves exactly. `None` when the same handle is fastest at both
    /// ends, or the corner is within a hair of one.
    fn corner(
        &mut self,
        a: &StationState,
        b: &StationState,
    ) -> Result<Option<StationState>, PlaceError> {
        let fastest = |st: &StationState| {
            st.ratios
                .iter()
                .enumerate()
                .fold((0, 0.0_f64), |best, (i, r)| {
                    if r.abs() > best.1 { (i, r.abs()) } else { best }
                })
                .0
        };
        let (j, k) = (fastest(a), fastest(b));
        if j == k {
            return Ok(None);
        }
        let gap = |st: &StationState| st.ratios[j].abs() - st.ratios[k].abs();
        let slope = |st: &StationState| {
            st.ratios[j].signum() * st.slopes_after[j] - st.ratios[k].signum() * st.slopes_after[k]
        };
        // Where the two ratios run alike (a straight, a coil far from the turn) the envelope
        // has no corner worth a station, and rounding may swap the fastest handle at will.
        if slope(a).abs().max(slope(b).abs()) <= ACTIVE_SLOPE_PER_M {
            return Ok(None);
        }
        let (mut lo, mut hi) = (a.sigma, b.sigma);
        let (g_lo, g_hi) = (gap(a), gap(b));
        if !(g_lo >= 0.0 && g_hi <= 0.0) || g_lo == g_hi {
            return Ok(None);
        }
        let mut sigma = lo + (hi - lo) * g_lo / (g_lo - g_hi);
        let mut st = self.state(sigma, None)?;
        for _ in 0..8 {
            let g = gap(&st);
            if g >= 0.0 {
                lo = sigma;
            } else {
                hi = sigma;
            }
            let newton = sigma - g / slope(&st);
            let next = if newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            let done = (next - sigma).abs() <= 1e-12 * (1.0 + sigma.abs());
            sigma = next;
            st = self.state(sigma, None)?;
            if done {
                break;
            }
        }
        let clear = sigma - a.sigma > 1e-7 && b.sigma - sigma > 1e-7;
        Ok(clear.then_some(st))
    }

    /// Head stations inside (a, b) at which some handle crosses a join, with the handle and
    /// the segment it enters, in route order.
    fn kinks(&mut self, a: &StationState, b: &StationState) -> Vec<(f64, usize, usize)> {
        let mut found = Vec::new();
        for handle in 0..a.segments.len() {
            for segment in a.segments[handle] + 1..=b.segments[handle] {
                let join = self.route.segment_start_m(segment);
                let (route, dragon) = (self.route, self.dragon);
                let f = &mut self.formation;
                // The handle's lag behind the join and its rate, dσᵢ/dσ = rᵢ.
                let mut lag = |head: f64| match f.place_prefix(route, dragon, head, handle) {
                    Ok(()) => {
                        let h = &f.handles()[handle];
                        (route.sigma_m(h.at) - join, h.speed_ratio)
                    }
                    Err(_) => (f64::NAN, f64::NAN),
                };
                // Newton's method from the middle converges in a few steps, since the lag
                // is smooth inside (a, b); Brent's method is the fallback.
                let newton = {
                    let mut head = 0.5 * (a.sigma + b.sigma);
                    let mut root = None;
                    for _ in 0..8 {
                        let (l, r) = lag(head);
                        if !(l.is_finite() && r.is_finite() && r > 0.0) {
                            break;
                        }
                        let next = head - l / r;
                        if !(next > a.sigma && next < b.sigma) {
                            break;
                        }
                        let done = (next - head).abs() <= 1e-13 * (1.0 + head.abs());
                        head = next;
                        if done {
                            root = Some(head);
                            break;
                        }
                    }
                    root
                };
                let root = newton.or_else(|| brent_root(|h| lag(h).0, a.sigma, b.sigma, 1e-13));
                if let Some(at) = root {
                    // A kink within a hair of a station changes nothing measurable.
                    if at - a.sigma > 1e-7 && b.sigma - at > 1e-7 {
                        found.push((at, handle, segment));
                    }
                }
            }
        }
        found.sort_by(|x, y| x.0.total_cmp(&y.0));
        found.dedup_by(|x, y| x.0 - y.0 < 1e-7);
        found
    }
}

/// Whether some ratio moves faster than [`ACTIVE_SLOPE_PER_M`] between `a` and `b`.
fn active(a: &StationState, b: &StationState) -> bool {
    let moving = |s: &[f64]| s.iter().any(|v| v.abs() > ACTIVE_SLOPE_PER_M);
    moving(&a.slopes_after) || moving(&b.slopes_before)
}

impl Planner<'_> {
    /// Run `work` over `0..count` split into contiguous chunks, each thread with its own
    /// evaluator taking the next chunk as it finishes one (the work is uneven along a route:
    /// an active stretch costs many formations, an open coil few), and concatenate the
    /// results in order.
    pub(super) fn in_parallel<T: Send>(
        &self,
        count: usize,
        work: impl Fn(&mut Evaluator, std::ops::Range<usize>) -> Result<Vec<T>, PlaceError> + Sync,
    ) -> Result<Vec<T>, PlaceError> {
        use std::sync::atomic::{AtomicUsize, Ordering};
        let (route, dragon, steps) = (self.route, self.dragon, self.steps);
        let threads = std::thread::available_parallelism()
            .map_or(1, |n| n.get())
            .min(count.div_ceil(64))
            .max(1);
        // Eight chunks a thread balance the load; each chunk costs one extra formation at
        // most.
        let chunks = if threads > 1 {
            (threads * 8).min(count.div_ceil(16))
        } else {
            1
        };
        let chunk = count.div_ceil(chunks.max(1)).max(1);
        let chunks = count.div_ceil(chunk);
        let next = AtomicUsize::new(0);
        let (work, next) = (&work, &next);
        let mut done: Vec<(usize, Result<Vec<T>, PlaceError>)> = std::thread::scope(|scope| {
            let handles: Vec<_> = (0..threads)
                .map(|_| {
                    scope.spawn(move || {
                        let mut eval = Evaluator {
                            route,
                            dragon,
                            formation: Formation::new(dragon),
                            steps,
                        };
                        let mut out = Vec::new();
                        loop {
                            let c = next.fetch_add(1, Ordering::Relaxed);
                            if c >= chunks {
                                break out;
                            }
                            let range = c * chunk..((c + 1) * chunk).min(count);
                            out.push((c, work(&mut eval, range)));
                        }
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().expect("a tempo worker panicked"))
                .collect()
        });
        done.sort_by_key(|(c, _)| *c);
        let mut all = Vec::with_capacity(count + count / 16);
        for (_, r) in done {
            all.extend(r?);
        }
        Ok(all)
    }

    /// Evaluate the stations of the coarse `grid` (in parallel), cut each coarse interval
    /// where the ratios move into [`COARSE_FACTOR`] pieces, split every piece at its kinks
    /// and its corner, and build the intervals.
    pub(super) fn build_intervals(&self, grid: &[f64]) -> Result<Vec<Interval>, PlaceError> {
        self.in_parallel(grid.len() - 1, |eval, range| {
            let mut out = Vec::with_capacity(range.len() * 4 + 8);
            if range.is_empty() {
                return Ok(out);
            }
            let mut prev = eval.state(grid[range.start], None)?;
            let mut chain = IntervalChain::new(self.limits, None);
            for k in range {
                let next = eval.state(grid[k + 1], None)?;
                let pieces = if active(&prev, &next) {
                    COARSE_FACTOR
                } else {
                    1
                };
                let mut left = prev;
                for j in 1..=pieces {
                    let right = if j == pieces {
                        next.clone()
                    } else {
                        let t = j as f64 / pieces as f64;
                        eval.state(grid[k] + (grid[k + 1] - grid[k]) * t, None)?
                    };
                    let kinks = eval.kinks(&left, &right);
                    let plain = kinks.is_empty() && pieces == 1;
                    for (at, handle, segment) in kinks {
                        let mid = eval.state(at, Some((handle, segment)))?;
                        let mut iv = chain.interval(&left, &mid);
                        iv.ends_at_kink = true;
                        out.push(iv);
                        left = mid;
                    }
                    if !plain && let Some(corner) = eval.corner(&left, &right)? {
                        out.push(chain.interval(&left, &corner));
                        left = corner;
                    }
                    let mut iv = chain.interval(&left, &right);
                    iv.refinable = plain;
                    out.push(iv);
                    left = right;
                }
                prev = next;
            }
            Ok(out)
        })
    }
}

/// The coarse grid and the intervals built on it, before any plan refined them: what a
/// stepped plan on the same span starts from instead of placing every formation again.
#[derive(Clone, Debug)]
pub(super) struct BuiltGrid {
    pub(super) grid: Vec<f64>,
    pub(super) intervals: Vec<Interval>,
}

impl Planner<'_> {
    /// The intervals a stepped plan on `base`'s grid with a station at every inner bound of
    /// `steps` would build: `base`'s, each end under the cap of its own side, where no bound
    /// falls inside a coarse interval; the coarse intervals a bound cuts are built again, cut
    /// there. The grid's formations, kinks and corners do not depend on the cap, so the two
    /// agree ([`End::under_head_cap`](super::constraints::End::under_head_cap)).
    pub(super) fn intervals_under_steps(
        &self,
        base: &BuiltGrid,
        steps: &HeadSteps,
    ) -> Result<Vec<Interval>, PlaceError> {
        let grid = &base.grid;
        let bounds = steps.inner_bounds();
        let mut out = Vec::with_capacity(base.intervals.len() + 16 * bounds.len());
        let mut next = 0;
        for k in 0..grid.len() - 1 {
            let (a, b) = (grid[k], grid[k + 1]);
            // The base's intervals of this coarse interval: those from its start to its end.
            let from = next;
            while next < base.intervals.len() && base.intervals[next].ends[1].sigma <= b {
                next += 1;
            }
            // The bounds strictly inside (a, b); they are increasing.
            let inside =
                &bounds[bounds.partition_point(|&x| x <= a)..bounds.partition_point(|&x| x < b)];
            if inside.is_empty() {
                out.extend(base.intervals[from..next].iter().map(|iv| {
                    let mut iv = iv.clone();
                    let [start, end] = &iv.ends;
                    iv.ends = [
                        start.under_head_cap(steps.around(start.sigma)[1]),
                        end.under_head_cap(steps.around(end.sigma)[0]),
                    ];
                    iv
                }));
            } else {
                let mut cut = Vec::with_capacity(inside.len() + 2);
                cut.push(a);
                cut.extend_from_slice(inside);
                cut.push(b);
                out.extend(self.build_intervals(&cut)?);
            }
        }
        debug_assert_eq!(next, base.intervals.len(), "every base interval is used");
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::tempo::tests::{bend, limits};

    /// A stepped plan's intervals taken from the exact plan's grid are those it would build
    /// afresh on the grid with its bounds added: bounds on a grid station, inside a coarse
    /// interval, and two inside one.
    #[test]
    fn stepped_intervals_from_the_built_grid_match_a_fresh_build() {
        let p = bend();
        let l = limits(2.0, 0.5);
        let motion = p.motion();
        let (t0, t1) = p.span_s().expect("a span");
        let (s0, s1) = (motion.head_sigma_m(t0), motion.head_sigma_m(t1));
        let coarse = 120;
        let grid: Vec<f64> = (0..=coarse)
            .map(|k| s0 + (s1 - s0) * k as f64 / coarse as f64)
            .collect();
        let inner = |k: usize, t: f64| grid[k] + t * (grid[k + 1] - grid[k]);
        let bounds = vec![
            s0,
            grid[17],
            inner(40, 0.3),
            inner(61, 0.25),
            inner(61, 0.7),
            s1,
        ];
        let steps = HeadSteps::new(bounds.clone(), vec![1.3, 0.6, 2.5, 0.45, 3.0]);
        let planner = |steps| Planner {
            route: &p.route,
            dragon: &p.dragon,
            limits: &l,
            steps,
        };
        let base = BuiltGrid {
            intervals: planner(None).build_intervals(&grid).expect("built"),
            grid: grid.clone(),
        };
        let reused = planner(Some(&steps))
            .intervals_under_steps(&base, &steps)
            .expect("reused");
        let mut with_bounds = grid.clone();
        with_bounds.extend_from_slice(&bounds[1..bounds.len() - 1]);
        with_bounds.sort_by(f64::total_cmp);
        with_bounds.dedup();
        let fresh = planner(Some(&steps))
            .build_intervals(&with_bounds)
            .expect("fresh");
        assert_eq!(reused.len(), fresh.len());
        let mut head_bound = 0;
        for (a, b) in reused.iter().zip(&fresh) {
            for (x, y) in a.ends.iter().zip(&b.ends) {
                assert_eq!(x.sigma, y.sigma);
                assert_eq!(
                    (x.cap, x.cap_by, x.slope_inv),
                    (y.cap, y.cap_by, y.slope_inv)
                );
                assert_eq!(x.feasible, y.feasible, "at {}", x.sigma);
                assert_eq!(x.side, y.side);
                for share in [0.0, 0.3, 0.7, 1.0, 1.6] {
                    let at = share * x.cap;
                    assert_eq!(x.accel.upper_at(at, 1.0).0, y.accel.upper_at(at, 1.0).0);
                    assert_eq!(x.accel.lower_at(at, 1.0).0, y.accel.lower_at(at, 1.0).0);
                }
                head_bound += usize::from(x.cap_by == crate::solve::tempo::Binding::HeadSpeed);
            }
            assert_eq!(
                a.top.iter().map(|h| h.handle).collect::<Vec<_>>(),
                b.top.iter().map(|h| h.handle).collect::<Vec<_>>()
            );
            assert_eq!(
                (a.ends_at_kink, a.refinable, a.piece),
                (b.ends_at_kink, b.refinable, b.piece)
            );
        }
        // The steps bind somewhere, and not everywhere.
        assert!(
            head_bound > 0 && head_bound < 2 * fresh.len(),
            "{head_bound}"
        );
    }
}
