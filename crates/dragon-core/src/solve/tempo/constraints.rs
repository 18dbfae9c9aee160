//! Both limits at an interval's ends, as constraints on the head's (x, α). The speed limit
//! rᵢ²x ≤ V² caps x at V²/max rᵢ² (or the head's own cap). The acceleration limit
//! −A ≤ r′ᵢx + rᵢα ≤ A is, divided by rᵢ, a pair of lines in the (x, α) plane per handle:
//! α below an upper line and above a lower one. Each end keeps only the lines on the lower
//! envelope of the upper ones and the upper envelope of the lower ones (see `envelope`),
//! over the x its speed cap leaves.
//!
//! An [`Interval`] holds its two [`End`]s, its fastest handles for the speed check, and the
//! scales the between-stations checks put on its limits.

use super::envelope::envelope;
use super::grid::StationState;
use super::passes::largest_where;
use super::{Binding, TempoLimits};

/// A constraint line in the (x, α) plane: α ≤ `alpha` + `beta`·x on an upper envelope,
/// α ≥ … on a lower one, set by `handle`. `alpha` scales with the acceleration limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Line {
    pub(super) alpha: f64,
    pub(super) beta: f64,
    pub(super) handle: u32,
}

impl Line {
    #[inline]
    pub(super) fn at(&self, x: f64) -> f64 {
        self.alpha + self.beta * x
    }
}

/// The acceleration limits at one end of an interval: the admissible head accelerations at x
/// lie between the largest lower line and the smallest upper line.
#[derive(Clone, Debug, Default)]
pub(super) struct EndLimits {
    pub(super) upper: Vec<Line>,
    pub(super) lower: Vec<Line>,
    /// The largest x at which the lines leave any admissible α (at `scale` = 1).
    pub(super) feasible_x: f64,
}

impl EndLimits {
    /// The smallest upper line at x, with the limit scaled by `scale`, and its handle.
    #[inline]
    pub(super) fn upper_at(&self, x: f64, scale: f64) -> (f64, u32) {
        let mut best = (f64::INFINITY, u32::MAX);
        for l in &self.upper {
            let v = scale * l.alpha + l.beta * x;
            if v < best.0 {
                best = (v, l.handle);
            }
        }
        best
    }

    /// The largest lower line at x, with the limit scaled by `scale`, and its handle.
    #[inline]
    pub(super) fn lower_at(&self, x: f64, scale: f64) -> (f64, u32) {
        let mut best = (f64::NEG_INFINITY, u32::MAX);
        for l in &self.lower {
            let v = scale * l.alpha + l.beta * x;
            if v > best.0 {
                best = (v, l.handle);
            }
        }
        best
    }

    /// The largest x that leaves an admissible α with the limit scaled by `scale` ≤ 1: the
    /// root of the concave gap between the envelopes, which shrinks with the scale.
    pub(super) fn feasible_at(&self, scale: f64) -> f64 {
        if scale >= 1.0 || !self.feasible_x.is_finite() {
            return self.feasible_x;
        }
        let gap = |x: f64| self.upper_at(x, scale).0 - self.lower_at(x, scale).0;
        largest_where(self.feasible_x, |x| gap(x) >= 0.0)
    }

    /// The acceleration limits −A ≤ r′ᵢx + rᵢα ≤ A at one end, with `accel` = A, as envelope
    /// lines over x ∈ [0, reach], of the handles `among` (all when `None`).
    pub(super) fn of(
        ratios: &[f64],
        slopes: &[f64],
        accel: f64,
        reach: f64,
        among: Option<&[u32]>,
    ) -> Self {
        if !accel.is_finite() {
            return Self {
                feasible_x: f64::INFINITY,
                ..Self::default()
            };
        }
        let mut upper = Vec::with_capacity(ratios.len());
        let mut lower = Vec::with_capacity(ratios.len());
        let all: Vec<u32>;
        let among = match among {
            Some(h) => h,
            None => {
                all = (0..ratios.len() as u32).collect();
                &all
            }
        };
        // The last handle's ratio and slope, bit for bit: a handle that repeats them (every
        // handle on a straight behind the same bench) has the same lines, and the envelopes
        // keep the first of equal lines anyway.
        let mut last = None;
        for &i in among {
            let (r, s) = (ratios[i as usize], slopes[i as usize]);
            if r == 0.0 || last == Some((r.to_bits(), s.to_bits())) {
                continue;
            }
            last = Some((r.to_bits(), s.to_bits()));
            // −A ≤ s·x + r·α ≤ A, divided by r (flipping for a handle pushed backwards).
            let line = |alpha| Line {
                alpha,
                beta: -s / r,
                handle: i,
            };
            upper.push(line(accel / r.abs()));
            lower.push(line(-accel / r.abs()));
        }
        // Over twice the reach: with the limit scaled by s ≥ ½ the envelope over [0, reach]
        // is the unscaled one's over [0, reach / s].
        let mut end = Self {
            upper: envelope(upper, 2.0 * reach, false),
            lower: envelope(lower, 2.0 * reach, true),
            feasible_x: reach,
        };
        end.feasible_x = end.feasible_below(reach);
        end
    }

    /// The largest x ≤ `reach` that leaves an admissible α, at `scale` = 1: `reach` itself, or
    /// the root of the gap between the envelopes below it. `reach` must be at most the one the
    /// lines were kept over, where they give the envelopes exactly.
    fn feasible_below(&self, reach: f64) -> f64 {
        let gap = |x: f64| self.upper_at(x, 1.0).0 - self.lower_at(x, 1.0).0;
        if gap(reach) >= 0.0 {
            return reach;
        }
        // The gap is concave with gap(0) = 2A/r > 0: one root in (0, reach).
        let (mut lo, mut hi) = (0.0, reach);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if gap(mid) >= 0.0 {
                lo = mid
            } else {
                hi = mid
            }
            if hi - lo <= 1e-15 * hi {
                break;
            }
        }
        lo
    }
}

/// The speed cap on x at one end: min(V²/max r², V_head²), what sets it, and the slope of
/// 1/√cap there.
///
/// `head_cap_m_s` is a stepped cap on the head's speed there (infinite for none), which
/// binds like the head's own cap.
pub(super) fn cap(
    ratios: &[f64],
    slopes: &[f64],
    limits: &TempoLimits,
    head_cap_m_s: f64,
) -> (f64, Binding, f64) {
    let v = limits.max_handle_speed_m_s;
    let (mut best, mut handle) = (0.0_f64, 0);
    for (i, r) in ratios.iter().enumerate() {
        if r.abs() > best * (1.0 + 1e-12) {
            best = r.abs();
            handle = i;
        }
    }
    let by_handles = (v / best).powi(2);
    let head = limits
        .max_head_speed_m_s
        .map_or(head_cap_m_s, |h| h.min(head_cap_m_s));
    match head {
        h if h.is_finite() && h * h <= by_handles => (h * h, Binding::HeadSpeed, 0.0),
        _ => (
            by_handles,
            Binding::HandleSpeed { handle },
            ratios[handle].signum() * slopes[handle] / v,
        ),
    }
}

/// The limits at one end of an interval.
#[derive(Clone, Debug)]
pub(super) struct End {
    /// The station, m.
    pub(super) sigma: f64,
    /// The speed cap on x, and what sets it.
    pub(super) cap: f64,
    pub(super) cap_by: Binding,
    /// d/dσ of 1/√cap (inward one-sided), for the envelope integral.
    pub(super) slope_inv: f64,
    /// The acceleration limits.
    pub(super) accel: EndLimits,
    /// The largest x leaving an admissible α, under the interval's `accel_scale`.
    pub(super) feasible: f64,
    /// At a kink station, the handle on the join and the segment it enters.
    pub(super) side: Option<(usize, usize)>,
}

impl End {
    /// The limits at station `st`, with the slopes and the head's stepped cap on the
    /// interval's side of it (`after`: the interval starts there), from the handles `among`
    /// (all when `None`).
    fn of(st: &StationState, after: bool, limits: &TempoLimits, among: Option<&[u32]>) -> Self {
        let (slopes, head_cap) = if after {
            (&st.slopes_after, st.head_cap[1])
        } else {
            (&st.slopes_before, st.head_cap[0])
        };
        let (cap, cap_by, slope_inv) = cap(&st.ratios, slopes, limits, head_cap);
        let accel = EndLimits::of(&st.ratios, slopes, limits.max_handle_accel_m_s2, cap, among);
        Self {
            sigma: st.sigma,
            cap,
            cap_by,
            slope_inv,
            feasible: accel.feasible_x,
            accel,
            side: st.kink,
        }
    }
}

impl End {
    /// These limits with the head's speed also capped at `head_cap_m_s` (infinite for no
    /// cap): the same as [`End::of`] gives for the station with that cap, from the limits
    /// without it. The cap only lowers x's ceiling, and the envelope lines were kept over twice
    /// the old ceiling, so on the new range they are the envelopes still.
    pub(super) fn under_head_cap(&self, head_cap_m_s: f64) -> Self {
        let capped = head_cap_m_s * head_cap_m_s;
        // As in `cap`: a head cap binds where it is at most the handles' (or the head's own,
        // which already bound where its square is this end's cap).
        if !(capped.is_finite() && capped <= self.cap) {
            return self.clone();
        }
        let mut end = self.clone();
        end.cap = capped;
        end.cap_by = Binding::HeadSpeed;
        end.slope_inv = 0.0;
        if self.accel.feasible_x.is_finite() {
            end.accel.feasible_x = self.accel.feasible_below(capped);
        }
        end.feasible = end.accel.feasible_x;
        end
    }
}

/// One of an interval's fastest handles, as the speed check models its |rᵢ|.
#[derive(Clone, Debug)]
pub(super) struct FastHandle {
    pub(super) handle: u32,
    /// The cubic Hermite data (r_a, Δ·r′_a, r_b, Δ·r′_b).
    pub(super) cubic: [f64; 4],
    /// Once the speed check has placed the formation at the middle: the quintic model on
    /// [0, 1], which replaces the cubic.
    pub(super) quintic: Option<[f64; 6]>,
}

/// One interval between stations, with its constraints.
#[derive(Clone, Debug)]
pub(super) struct Interval {
    /// Its start and its end.
    pub(super) ends: [End; 2],
    /// Its fastest handles, fastest first.
    pub(super) top: Vec<FastHandle>,
    /// The last speed check's peak and the plan (xₐ, αₐ, α_b) it was found under: the same
    /// plan on the same models has the same peak.
    pub(super) speed_peak: Option<([f64; 3], f64)>,
    /// Scale on both speed caps from the between-stations speed check.
    pub(super) shrink: f64,
    /// Scale on the acceleration limit from the between-stations acceleration check, at
    /// least `MIN_ACCEL_SCALE`.
    pub(super) accel_scale: f64,
    /// Whether the interval ends at a station where a handle crosses a join.
    pub(super) ends_at_kink: bool,
    /// Whether it is a whole coarse interval between two plain stations, which may be cut
    /// finer where the plan changes its binding inside.
    pub(super) refinable: bool,
    /// Whether it is a piece of an interval cut near the acceleration limit.
    pub(super) piece: bool,
}

impl Interval {
    pub(super) fn delta(&self) -> f64 {
        self.ends[1].sigma - self.ends[0].sigma
    }

    /// The station halfway along.
    pub(super) fn middle(&self) -> f64 {
        0.5 * (self.ends[0].sigma + self.ends[1].sigma)
    }

    /// Whether the speed check has modelled its fastest handles from the middle.
    pub(super) fn middle_modelled(&self) -> bool {
        self.top.first().is_some_and(|h| h.quintic.is_some())
    }

    /// ∫ max(r/V, 1/V_head) dσ by the trapezoid with its end correction (exact to O(Δ⁴) on a
    /// smooth envelope).
    pub(super) fn envelope_time_s(&self) -> f64 {
        let d = self.delta();
        let [a, b] = &self.ends;
        let (fa, fb) = (1.0 / a.cap.sqrt(), 1.0 / b.cap.sqrt());
        d * (fa + fb) / 2.0 - d * d * (b.slope_inv - a.slope_inv) / 12.0
    }
}

/// Builds intervals one after another, each starting where the last ended, so that a
/// station that is not a kink (where both sides share their slopes) has its limits worked
/// out once for both intervals that meet there. With `among`, the acceleration limits come
/// from those handles only.
pub(super) struct IntervalChain<'a> {
    limits: &'a TempoLimits,
    among: Option<&'a [u32]>,
    carried: Option<End>,
}

impl<'a> IntervalChain<'a> {
    pub(super) fn new(limits: &'a TempoLimits, among: Option<&'a [u32]>) -> Self {
        Self {
            limits,
            among,
            carried: None,
        }
    }

    /// The interval from `a` to `b`.
    pub(super) fn interval(&mut self, a: &StationState, b: &StationState) -> Interval {
        let start = match self.carried.take() {
            Some(end)
                if end.sigma == a.sigma && a.kink.is_none() && a.head_cap[0] == a.head_cap[1] =>
            {
                end
            }
            _ => End::of(a, true, self.limits, self.among),
        };
        let end = End::of(b, false, self.limits, self.among);
        // A station that is a kink or a step's bound has two sides.
        if b.kink.is_none() && b.head_cap[0] == b.head_cap[1] {
            self.carried = Some(end.clone());
        }
        Interval {
            top: fastest_handles(a, b),
            ends: [start, end],
            speed_peak: None,
            shrink: 1.0,
            accel_scale: 1.0,
            ends_at_kink: false,
            refinable: false,
            piece: false,
        }
    }
}

/// The handles that could be fastest between `a` and `b`: the six fastest of those within
/// 1e-3 of the fastest, fastest first and in handle order on a tie (on a straight every
/// handle is among them: a full sort of hundreds would keep only these).
fn fastest_handles(a: &StationState, b: &StationState) -> Vec<FastHandle> {
    const TOP: usize = 6;
    let delta = b.sigma - a.sigma;
    let (ra, sa) = (&a.ratios, &a.slopes_after);
    let (rb, sb) = (&b.ratios, &b.slopes_before);
    let fastest = ra
        .iter()
        .zip(rb)
        .map(|(x, y)| x.abs().max(y.abs()))
        .fold(0.0_f64, f64::max);
    let mut ranked: Vec<(f64, u32)> = Vec::with_capacity(TOP + 1);
    for i in 0..ra.len() {
        let peak = ra[i].abs().max(rb[i].abs());
        if peak >= fastest * (1.0 - 1e-3) {
            let at = ranked.partition_point(|&(p, _)| p.total_cmp(&peak).is_ge());
            if at < TOP {
                ranked.insert(at, (peak, i as u32));
                ranked.truncate(TOP);
            }
        }
    }
    ranked
        .iter()
        .map(|&(_, handle)| {
            let i = handle as usize;
            FastHandle {
                handle,
                cubic: [
                    ra[i].abs(),
                    ra[i].signum() * delta * sa[i],
                    rb[i].abs(),
                    rb[i].signum() * delta * sb[i],
                ],
                quintic: None,
            }
        })
        .collect()
}
