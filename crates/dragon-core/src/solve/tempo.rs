//! The tempo plan: the fastest head-speed schedule along a route that keeps every handle's
//! speed at most V and every handle's rate of change of speed within ±A.
//!
//! # The model
//!
//! With the head at station σ moving at v, handle i moves at rᵢ(σ)·v and its speed changes at
//! aᵢ = r′ᵢ(σ)·x + rᵢ(σ)·α, where x = v² and α = dv/dt = x′/2 is the head's acceleration.
//! Both limits, rᵢ²x ≤ V² and −A ≤ aᵢ ≤ A, are linear in (x, α). The ratios are the exact
//! rigid-bench ratios of question 5 and their slopes r′ᵢ come from [`ratio_slopes`], exactly.
//!
//! # Method: reachability over a station grid
//!
//! This is time-optimal path parameterisation, solved by reachability analysis in the manner
//! of TOPP-RA (Pham & Pham, 2018), chosen over numerical integration of the extremal
//! accelerations because it needs no switch-point search: with 224 handles the maximum-speed
//! curve has hundreds of kinks (a handle crossing a join makes every r′ behind it jump), and
//! each would be a singular switch point for integration, while a backward pass of small
//! linear programmes handles them like any other station.
//!
//! - The span is cut into intervals of at most `station_step_m`, and split again at every
//!   station where some handle crosses a join (found by Brent's method), so that inside an
//!   interval every rᵢ is smooth. At such a kink station r′ has a value on each side; each
//!   interval uses the one on its own side.
//! - On each interval the head's acceleration α is linear in σ, so x is quadratic and the time
//!   is a short Gauss–Legendre sum. Both limits are imposed at both ends of every interval ("first-order
//!   interpolation" in TOPP-RA's terms): 4 half-planes per handle in the (x, α) plane. They
//!   are pruned to their lower and upper envelopes over the reachable x.
//! - Where the acceleration limit binds, the exact schedule (r′ᵢx + rᵢx′/2 = A) is curved to
//!   every order and a quadratic x under it loses O(Δ²) whatever it does inside an interval.
//!   Every interval near that limit (and its neighbours) is therefore cut into 4 pieces, whose
//!   stations take every handle's ratio and slope from the quintic model of the exact ones at
//!   the interval's start, middle and end (see `subdivide_accels`): the planned time is then
//!   within 1e-6 of the next finer grid's, for the formations the acceleration check places
//!   anyway.
//! - A backward pass gives each station the largest x from which the end is still reachable
//!   (a 2-D linear programme: the largest x at which a convex piecewise-linear function stays
//!   at most a level, which is the least of the bounds its few lines set). A forward pass then
//!   takes the largest admissible α at every station, which TOPP-RA shows is time-optimal for
//!   the discretised problem.
//!
//! # Between stations
//!
//! The speed limit must also hold inside each interval, where x is quadratic and rᵢ is not. Each
//! interval keeps the handles whose ratio is within 1e-3 of the largest; their rᵢ is modelled
//! by the cubic Hermite interpolant of the exact values and slopes at its ends (error
//! Δ⁴·max|r⁗|/384, about 1e-12 at the default step), and the largest rᵢ²x/V² inside is found
//! by sampling and golden-section search; where that comes within 1e-8 of 1, the formation is
//! placed at the middle and quintic models decide instead (the cubic's error reached 2.3e-9
//! in the S-turn). Where it exceeds 1, that interval's speed caps are
//! scaled down by the excess and the passes are run again, until no interval exceeds the
//! limit by more than 1e-10. Where it exceeds 1 by more than 1e-4 (a sharp feature of the
//! envelope inside, which scaling the whole interval would pay for over all of it), the
//! interval is cut instead, into pieces no shorter than a millimetre. The acceleration limit is imposed at both ends of each interval;
//! inside, every interval with a handle near it is checked densely on a quintic model of the
//! exact ratios at its ends and middle, and scaled down where exceeded (see
//! `tighten_accels`). A check keeps the models of the handles that came near the limit, so
//! the later passes check again without placing formations while a bound on how far the
//! plan moved shows that the other handles stay clear (see `AccelCheck`). The grid is also cut wherever the fastest handle changes, where the
//! speed envelope has a corner that no station's quadratic could follow.
//!
//! With A = ∞ the plan is the envelope V / max rᵢ; held constant, it is question 5's speed,
//! which [`plan_tempo`] reports beside the plan from [`speed_limit`].

use crate::chain::{CurvatureOverride, ratio_slopes};
use crate::chain::{Formation, PlaceError};
use crate::roots::{brent_root, golden_max};
use crate::route::Route;
use crate::route::{SegmentCurvature, SegmentCurve};
use crate::solve::perform::{ChainJump, PerformError, Performance, SpeedLimit, speed_limit};

/// Default largest distance between the plan's stations, in metres of head travel.
pub const STATION_STEP_M: f64 = 0.02;

/// The most stations a plan may have.
pub const MAX_STATIONS: f64 = 5e6;

/// The limits a plan must keep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TempoLimits {
    /// The largest speed of any handle, m/s.
    pub max_handle_speed_m_s: f64,
    /// The largest rate of change of any handle's speed, m/s² (may be infinite).
    pub max_handle_accel_m_s2: f64,
    /// An optional cap on the head's own speed, m/s.
    pub max_head_speed_m_s: Option<f64>,
    /// Whether the head starts and ends the span at rest.
    pub from_rest: bool,
}

impl Default for TempoLimits {
    fn default() -> Self {
        Self {
            max_handle_speed_m_s: 2.0,
            max_handle_accel_m_s2: 0.5,
            max_head_speed_m_s: None,
            from_rest: true,
        }
    }
}

/// Which limit holds the plan at a station.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Binding {
    /// A handle is at the speed limit.
    HandleSpeed {
        /// The handle (0-based).
        handle: usize,
    },
    /// A handle's speed changes at the acceleration limit (speeding up or slowing down).
    HandleAccel {
        /// The handle (0-based).
        handle: usize,
    },
    /// The head is at its own cap.
    HeadSpeed,
    /// The head is at rest (start or end of a plan from rest).
    Rest,
}

impl Binding {
    /// The limit's name: `handle_speed`, `handle_accel`, `head_speed` or `rest`.
    pub fn limit_name(&self) -> &'static str {
        match self {
            Self::HandleSpeed { .. } => "handle_speed",
            Self::HandleAccel { .. } => "handle_accel",
            Self::HeadSpeed => "head_speed",
            Self::Rest => "rest",
        }
    }

    /// The handle concerned; the head (0) for the head's own limits.
    pub fn handle(&self) -> usize {
        match self {
            Self::HandleSpeed { handle } | Self::HandleAccel { handle } => *handle,
            Self::HeadSpeed | Self::Rest => 0,
        }
    }
}

/// One station of the plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TempoStation {
    /// The head's station (route σ), m.
    pub station_m: f64,
    /// When the head is there, s from the span's start.
    pub time_s: f64,
    /// The head's speed there, m/s.
    pub head_speed_m_s: f64,
    /// The speed envelope there: min(V / max rᵢ, head cap), m/s.
    pub envelope_m_s: f64,
    /// What holds the plan there.
    pub binding: Binding,
}

/// The tempo plan over a performance's span.
#[derive(Clone, Debug, PartialEq)]
pub struct TempoPlan {
    /// The stations, in route order.
    pub stations: Vec<TempoStation>,
    /// The head's acceleration (m/s²) at the start and the end of each interval between
    /// stations; in between it is linear in the station, so v² is quadratic.
    pub head_accel_m_s2: Vec<[f64; 2]>,
    /// The planned duration, s.
    pub time_s: f64,
    /// The duration with unlimited acceleration (head speed min(V / max rᵢ, head cap)), s.
    pub envelope_time_s: f64,
    /// The best constant head speed over the span (question 5 on this route), m/s.
    pub constant_head_speed_m_s: f64,
    /// The duration at that constant speed, s.
    pub constant_time_s: f64,
    /// The span, as head stations (route σ), m.
    pub span_m: (f64, f64),
    /// Passes of the between-stations checks (speed or acceleration) that tightened some
    /// interval.
    pub refinements: usize,
    /// Stations placed where a handle crosses a join.
    pub kink_stations: usize,
}

impl TempoPlan {
    /// 1 − time / constant time: the share of the constant-speed duration the plan saves.
    pub fn saving(&self) -> f64 {
        1.0 - self.time_s / self.constant_time_s
    }

    /// The interval that holds `key` (a station or a time, by `of`): its start station, its
    /// start x, accelerations, length and start and end times.
    fn interval_at(&self, key: f64, of: impl Fn(&TempoStation) -> f64) -> Span {
        let s = &self.stations;
        let k = s.partition_point(|p| of(p) <= key).clamp(1, s.len() - 1) - 1;
        let (a, b) = (&s[k], &s[k + 1]);
        let [aa, ab] = self.head_accel_m_s2[k];
        Span {
            station_m: a.station_m,
            xa: a.head_speed_m_s * a.head_speed_m_s,
            aa,
            ab,
            d: b.station_m - a.station_m,
            times_s: (a.time_s, b.time_s),
        }
    }

    /// When the head passes `station_m` (clamped to the span), s after the span's start, and
    /// its speed there.
    pub fn at_station(&self, station_m: f64) -> (f64, f64) {
        let Span {
            station_m: from,
            xa,
            aa,
            ab,
            d,
            times_s,
        } = self.interval_at(station_m, |p| p.station_m);
        let u = (station_m - from).clamp(0.0, d);
        (
            times_s.0 + crossing_time_s(xa, aa, ab, d, u),
            x_within(xa, aa, ab, d, u / d).sqrt(),
        )
    }

    /// The head's station, speed and acceleration at `time_s` after the span's start
    /// (clamped to the plan).
    pub fn at_time(&self, time_s: f64) -> (f64, f64, f64) {
        let Span {
            station_m: from,
            xa,
            aa,
            ab,
            d,
            times_s,
        } = self.interval_at(time_s, |p| p.time_s);
        let tau = (time_s - times_s.0).clamp(0.0, times_s.1 - times_s.0);
        // The time to reach u is increasing in u: bisect for the u reached at τ.
        let (mut lo, mut hi) = (0.0, d);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if crossing_time_s(xa, aa, ab, d, mid) <= tau {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo <= 1e-15 * (1.0 + from.abs()) {
                break;
            }
        }
        let u = 0.5 * (lo + hi);
        let v = x_within(xa, aa, ab, d, u / d).sqrt();
        (from + u, v, aa + (ab - aa) * u / d)
    }
}

/// One interval of a plan, as [`TempoPlan::interval_at`] finds it.
struct Span {
    station_m: f64,
    xa: f64,
    aa: f64,
    ab: f64,
    d: f64,
    times_s: (f64, f64),
}

/// Why a plan cannot be made.
#[derive(Clone, Debug, PartialEq)]
pub enum TempoError {
    /// A limit is unusable (bad input): the `[tempo]` key and the reason.
    Limit {
        /// The configuration key.
        key: &'static str,
        /// Why.
        reason: String,
    },
    /// The performance itself cannot be analysed.
    Perform(PerformError),
    /// The chain cannot follow the route: some handle's speed grows without bound.
    ChainJump(ChainJump),
}

impl std::fmt::Display for TempoError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Limit { key, reason } => write!(f, "{key}: {reason}"),
            Self::Perform(e) => e.fmt(f),
            Self::ChainJump(j) => write!(
                f,
                "the chain cannot follow the route at t = {:.3} s (handle {}), so no tempo keeps the handles' speeds bounded",
                j.time_s, j.handle
            ),
        }
    }
}

impl std::error::Error for TempoError {}

impl From<PlaceError> for TempoError {
    fn from(e: PlaceError) -> Self {
        Self::Perform(PerformError::Place(e))
    }
}

fn check_limits(limits: &TempoLimits, station_step_m: f64) -> Result<(), TempoError> {
    let bad = |key, reason: String| Err(TempoError::Limit { key, reason });
    let v = limits.max_handle_speed_m_s;
    if !(v.is_finite() && v > 0.0) {
        return bad(
            "tempo.max_handle_speed_m_s",
            format!("must be a positive number of m/s, got {v}"),
        );
    }
    let a = limits.max_handle_accel_m_s2;
    if a.is_nan() || a <= 0.0 {
        return bad(
            "tempo.max_handle_accel_m_s2",
            format!("must be a positive number of m/s² (inf for no limit), got {a}"),
        );
    }
    if let Some(h) = limits.max_head_speed_m_s {
        if !(h.is_finite() && h > 0.0) {
            return bad(
                "tempo.max_head_speed_m_s",
                format!("must be a positive number of m/s, got {h}"),
            );
        }
        if h > v {
            return bad(
                "tempo.max_head_speed_m_s",
                format!(
                    "{h} m/s is above the handle limit tempo.max_handle_speed_m_s = {v} m/s, and the head is a handle"
                ),
            );
        }
    }
    if !(station_step_m.is_finite() && station_step_m > 0.0) {
        return bad(
            "tempo.station_step_m",
            format!("must be a positive number of metres, got {station_step_m}"),
        );
    }
    Ok(())
}

/// Plan the fastest tempo for performance `p` under `limits`, with stations at most
/// `station_step_m` apart ([`STATION_STEP_M`] by default). The span is `p`'s.
pub fn plan_tempo(
    p: &Performance,
    limits: &TempoLimits,
    station_step_m: f64,
) -> Result<TempoPlan, TempoError> {
    check_limits(limits, station_step_m)?;
    let (t0, t1) = p.span_s().map_err(TempoError::Perform)?;
    let motion = p.motion();
    let (s0, s1) = (motion.head_sigma_m(t0), motion.head_sigma_m(t1));
    if !(s0.is_finite() && s1.is_finite() && s1 > s0) {
        return Err(TempoError::Perform(PerformError::Span(format!(
            "the span must run forwards along the route, got stations {s0} m to {s1} m"
        ))));
    }
    let count = ((s1 - s0) / station_step_m).ceil();
    if count > MAX_STATIONS {
        return Err(TempoError::Limit {
            key: "tempo.station_step_m",
            reason: format!(
                "{station_step_m} m over a {:.0} m span needs {count:.0} stations, more than {MAX_STATIONS:.0}",
                s1 - s0
            ),
        });
    }
    let mut held = p.clone();
    held.max_handle_speed_m_s = limits.max_handle_speed_m_s;
    let coarse = ((count / COARSE_FACTOR as f64).ceil() as usize).max(1);
    let grid: Vec<f64> = (0..=coarse)
        .map(|k| s0 + (s1 - s0) * k as f64 / coarse as f64)
        .collect();
    // Question 5's constant speed runs on one thread of its own beside the grid, which keeps
    // every core busy; its errors come first, as if it had run first.
    let (constant, intervals) = std::thread::scope(|scope| {
        let constant = scope.spawn(|| speed_limit(&held));
        let intervals = build_intervals(&p.route, &p.dragon, &grid, limits);
        let constant = constant.join().expect("the constant-speed search panicked");
        (constant, intervals)
    });
    let constant = match constant.map_err(TempoError::Perform)? {
        SpeedLimit::Bounded { head_speed_m_s, .. } => head_speed_m_s,
        SpeedLimit::Unbounded(j) => return Err(TempoError::ChainJump(j)),
    };
    let constant = limits
        .max_head_speed_m_s
        .map_or(constant, |h| h.min(constant));
    let mut intervals = intervals?;
    let kink_stations = intervals.iter().filter(|iv| iv.ends_at_kink).count();

    let envelope_time_s = intervals.iter().map(Interval::envelope_time_s).sum();
    let mut refinements = 0;
    // What the acceleration check keeps of each interval it placed formations for.
    let mut checks: Vec<Option<AccelCheck>> = vec![None; intervals.len()];
    let plan = loop {
        let plan = passes(&intervals, limits);
        if refinements >= MAX_REFINEMENTS {
            break plan;
        }
        // Where the plan changes what binds it inside a plain coarse interval (setting off,
        // braking, reaching or leaving the envelope), cut that interval to the fine step; at
        // a start or a stop at rest, also grade the cuts geometrically towards the resting
        // end, so that a short burst of acceleration is resolved however short it is.
        let which = transitions(&intervals, &plan, limits);
        if !which.is_empty() {
            intervals = split_intervals(&p.route, &p.dragon, intervals, &which, limits)?;
            checks = checks_after_split(checks, &which);
            continue;
        }
        // The speed check needs no formation: settle it before checking accelerations, so
        // that the expensive check sees a plan that only it will still move.
        let mut split = Vec::new();
        model_close_speeds(&p.route, &p.dragon, &mut intervals, &plan, limits)?;
        if tighten_speeds(&mut intervals, &plan, limits, &mut split) {
            if !split.is_empty() {
                let which: Vec<(usize, Vec<f64>)> = split
                    .iter()
                    .map(|&(k, n)| (k, (1..n).map(|j| j as f64 / n as f64).collect()))
                    .collect();
                intervals = split_intervals(&p.route, &p.dragon, intervals, &which, limits)?;
                checks = checks_after_split(checks, &which);
            }
            refinements += 1;
            continue;
        }
        // Where the acceleration limit binds, the plan's quadratic x loses O(Δ²) against
        // the curved exact schedule: cut those intervals, from the formations the check
        // would place anyway, before checking them.
        let accel = limits.max_handle_accel_m_s2;
        let fresh: Vec<usize> = if accel.is_finite() {
            let near = accel_candidates(&intervals, &plan, accel);
            // With their neighbours: between a braking arc and an accelerating one the
            // plan switches inside an interval that may be clear of the limit at both ends.
            let last = intervals.len() - 1;
            let mut near: Vec<usize> = near
                .iter()
                .flat_map(|&k| [k.saturating_sub(1), k, (k + 1).min(last)])
                .collect();
            near.sort_unstable();
            near.dedup();
            near.into_iter()
                .filter(|&k| !intervals[k].piece && checks[k].is_none())
                .collect()
        } else {
            Vec::new()
        };
        if !fresh.is_empty() {
            (intervals, checks) = subdivide_accels(
                &p.route, &p.dragon, intervals, checks, &fresh, &plan, limits,
            )?;
            refinements += 1;
            continue;
        }
        let flagged = tighten_accels(
            &p.route,
            &p.dragon,
            &mut intervals,
            &plan,
            limits,
            &mut checks,
        )?;
        if flagged == 0 {
            break plan;
        }
        refinements += 1;
    };

    let mut stations = Vec::with_capacity(intervals.len() + 1);
    let mut head_accel_m_s2 = Vec::with_capacity(intervals.len());
    let mut time_s = 0.0;
    for (k, iv) in intervals.iter().enumerate() {
        stations.push(TempoStation {
            station_m: iv.sigma_a,
            time_s,
            head_speed_m_s: plan.x[k].sqrt(),
            envelope_m_s: iv.cap_a.sqrt(),
            binding: plan.binding[k],
        });
        let (aa, ab, d) = (plan.alpha_a[k], plan.alpha_b[k], iv.delta());
        head_accel_m_s2.push([aa, ab]);
        time_s += crossing_time_s(plan.x[k], aa, ab, d, d);
    }
    let last = intervals.len();
    stations.push(TempoStation {
        station_m: s1,
        time_s,
        head_speed_m_s: plan.x[last].sqrt(),
        envelope_m_s: intervals[last - 1].cap_b.sqrt(),
        binding: plan.binding[last],
    });
    if !time_s.is_finite() {
        return Err(TempoError::Perform(PerformError::Span(
            "the head cannot move on the span under these limits".into(),
        )));
    }
    Ok(TempoPlan {
        stations,
        head_accel_m_s2,
        time_s,
        envelope_time_s,
        constant_head_speed_m_s: constant,
        constant_time_s: (s1 - s0) / constant,
        span_m: (s0, s1),
        refinements,
        kink_stations,
    })
}

/// The plain coarse intervals to cut to the fine step under `plan`, with their cuts: the
/// first and last of a plan from rest (graded towards the resting end), and every one whose
/// ends differ in what binds them or in whether the plan is on the speed cap.
fn transitions(
    intervals: &[Interval],
    plan: &Passes,
    limits: &TempoLimits,
) -> Vec<(usize, Vec<f64>)> {
    let n = intervals.len();
    let fine: Vec<f64> = (1..COARSE_FACTOR)
        .map(|j| j as f64 / COARSE_FACTOR as f64)
        .collect();
    let graded = |towards_start: bool| -> Vec<f64> {
        let mut cuts: Vec<f64> = (1..40).map(|j| 0.5f64.powi(j)).collect();
        cuts.extend(fine.iter().copied());
        if !towards_start {
            cuts = cuts.iter().map(|c| 1.0 - c).collect();
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        cuts.retain(|&c| c > 0.0 && c < 1.0);
        cuts
    };
    let on_cap = |x: f64, cap: f64, shrink: f64| x >= cap * shrink * (1.0 - 1e-9);
    (0..n)
        .filter(|&k| intervals[k].refinable)
        .filter_map(|k| {
            let iv = &intervals[k];
            let name = |b: Binding| b.limit_name();
            if limits.from_rest && k == 0 {
                Some((k, graded(true)))
            } else if limits.from_rest && k == n - 1 {
                Some((k, graded(false)))
            } else if name(plan.binding[k]) != name(plan.binding[k + 1])
                || on_cap(plan.x[k], iv.cap_a, iv.shrink)
                    != on_cap(plan.x[k + 1], iv.cap_b, iv.shrink)
            {
                Some((k, fine.clone()))
            } else {
                None
            }
        })
        .collect()
}

/// The acceleration checks after the intervals in `which` were cut: none for the pieces,
/// which need checks of their own; every other interval keeps its own.
fn checks_after_split(
    checks: Vec<Option<AccelCheck>>,
    which: &[(usize, Vec<f64>)],
) -> Vec<Option<AccelCheck>> {
    let mut kept =
        Vec::with_capacity(checks.len() + which.iter().map(|(_, c)| c.len()).sum::<usize>());
    let mut cut = which.iter().peekable();
    for (k, check) in checks.into_iter().enumerate() {
        if let Some((_, cuts)) = cut.peek().filter(|(j, _)| *j == k) {
            kept.extend((0..=cuts.len()).map(|_| None));
            cut.next();
        } else {
            kept.push(check);
        }
    }
    kept
}

/// A constraint line in the (x, α) plane: α ≤ `alpha` + `beta`·x on an upper envelope,
/// α ≥ … on a lower one, set by `handle`. `alpha` scales with the acceleration limit.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Line {
    alpha: f64,
    beta: f64,
    handle: u32,
}

impl Line {
    #[inline]
    fn at(&self, x: f64) -> f64 {
        self.alpha + self.beta * x
    }
}

/// The acceleration limits at one end of an interval: the admissible head accelerations at x
/// lie between the largest lower line and the smallest upper line.
#[derive(Clone, Debug, Default)]
struct EndLimits {
    upper: Vec<Line>,
    lower: Vec<Line>,
    /// The largest x at which the lines leave any admissible α (at `scale` = 1).
    feasible_x: f64,
}

impl EndLimits {
    #[inline]
    fn upper_at(&self, x: f64, scale: f64) -> (f64, u32) {
        let mut best = (f64::INFINITY, u32::MAX);
        for l in &self.upper {
            let v = scale * l.alpha + l.beta * x;
            if v < best.0 {
                best = (v, l.handle);
            }
        }
        best
    }

    /// The largest x that leaves an admissible α with the limit scaled by `scale` ≤ 1: the
    /// root of the concave gap between the envelopes, which shrinks with the scale.
    fn feasible_at(&self, scale: f64) -> f64 {
        if scale >= 1.0 || !self.feasible_x.is_finite() {
            return self.feasible_x;
        }
        let gap = |x: f64| self.upper_at(x, scale).0 - self.lower_at(x, scale).0;
        largest_where(self.feasible_x, |x| gap(x) >= 0.0)
    }

    #[inline]
    fn lower_at(&self, x: f64, scale: f64) -> (f64, u32) {
        let mut best = (f64::NEG_INFINITY, u32::MAX);
        for l in &self.lower {
            let v = scale * l.alpha + l.beta * x;
            if v > best.0 {
                best = (v, l.handle);
            }
        }
        best
    }
}

/// One interval between stations, with its constraints.
#[derive(Clone, Debug)]
struct Interval {
    sigma_a: f64,
    sigma_b: f64,
    /// Speed caps on x at each end, and what sets them.
    cap_a: f64,
    cap_b: f64,
    cap_a_by: Binding,
    cap_b_by: Binding,
    /// d/dσ of 1/√cap at each end (inward one-sided), for the envelope integral.
    slope_inv_a: f64,
    slope_inv_b: f64,
    /// Acceleration limits at each end.
    end_a: EndLimits,
    end_b: EndLimits,
    /// Hermite data (r_a, Δ·r′_a, r_b, Δ·r′_b) of the fastest handles.
    top: Vec<[f64; 4]>,
    /// The handles of `top`, in its order.
    top_handles: Vec<u32>,
    /// Once the speed check has placed the formation at the middle (see
    /// [`model_close_speeds`]): the quintic models of `top`'s |rᵢ| on [0, 1], which replace
    /// the cubic ones.
    top_quintic: Vec<[f64; 6]>,
    /// The last speed check's peak (see [`speed_peak_inside`]) and the plan (xₐ, αₐ, α_b)
    /// it was found under: the same plan on the same models has the same peak.
    speed_peak: Option<([f64; 3], f64)>,
    /// Scale on both speed caps from the between-stations speed check.
    shrink: f64,
    /// Scale on the acceleration limit from the between-stations acceleration check, at
    /// least [`MIN_ACCEL_SCALE`].
    accel_scale: f64,
    /// The largest x leaving an admissible α at each end, under `accel_scale`.
    feasible_a: f64,
    feasible_b: f64,
    /// Whether the interval ends at a station where a handle crosses a join.
    ends_at_kink: bool,
    /// At a kink station, the handle on the join and the segment it enters, at each end.
    side_a: Option<(usize, usize)>,
    side_b: Option<(usize, usize)>,
    /// Whether it is a whole coarse interval between two plain stations, which may be cut
    /// finer where the plan changes its binding inside.
    refinable: bool,
    /// Whether it is a piece of an interval cut by [`subdivide_accels`] (or was cut so).
    piece: bool,
}

impl Interval {
    fn delta(&self) -> f64 {
        self.sigma_b - self.sigma_a
    }

    /// ∫ max(r/V, 1/V_head) dσ by the trapezoid with its end correction (exact to O(Δ⁴) on a
    /// smooth envelope).
    fn envelope_time_s(&self) -> f64 {
        let d = self.delta();
        let (fa, fb) = (1.0 / self.cap_a.sqrt(), 1.0 / self.cap_b.sqrt());
        d * (fa + fb) / 2.0 - d * d * (self.slope_inv_b - self.slope_inv_a) / 12.0
    }
}

/// What is known of the formation at one station.
#[derive(Clone, Debug, Default)]
struct StationState {
    sigma: f64,
    ratios: Vec<f64>,
    /// dr/dσ on the side before and after the station (equal but at kinks).
    slopes_before: Vec<f64>,
    slopes_after: Vec<f64>,
    segments: Vec<usize>,
    /// The handle exactly on a join here and the segment it enters, at a kink station.
    kink: Option<(usize, usize)>,
}

struct Evaluator<'a> {
    route: &'a Route,
    dragon: &'a crate::chain::Dragon,
    formation: Formation,
}

impl Evaluator<'_> {
    /// The state at `sigma`; `kink` names a handle exactly on the join into segment `.1`.
    fn state(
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

/// Run `work` over `0..count` split into contiguous chunks, each thread with its own
/// evaluator taking the next chunk as it finishes one (the work is uneven along a route: an
/// active stretch costs many formations, an open coil few), and concatenate the results in
/// order.
fn in_parallel<T: Send>(
    route: &Route,
    dragon: &crate::chain::Dragon,
    count: usize,
    work: impl Fn(&mut Evaluator, std::ops::Range<usize>) -> Result<Vec<T>, PlaceError> + Sync,
) -> Result<Vec<T>, PlaceError> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(count.div_ceil(64))
        .max(1);
    // Eight chunks a thread balance the load; each chunk costs one extra formation at most.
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

/// Coarse intervals are this many default steps long; where the ratios move they are cut
/// into that many.
const COARSE_FACTOR: usize = 16;

/// A coarse interval is cut into fine ones where some ratio changes faster than this, per
/// metre of head travel: elsewhere (the whole dragon on one open coil or a straight) the
/// limits are nearly constant and one interval's quadratic follows them.
const ACTIVE_SLOPE_PER_M: f64 = 1e-3;

fn active(a: &StationState, b: &StationState) -> bool {
    let moving = |s: &[f64]| s.iter().any(|v| v.abs() > ACTIVE_SLOPE_PER_M);
    moving(&a.slopes_after) || moving(&b.slopes_before)
}

/// Evaluate the stations of the coarse `grid` (in parallel), cut each coarse interval where
/// the ratios move into `COARSE_FACTOR` pieces, split every piece at its kinks, and build the
/// intervals.
fn build_intervals(
    route: &Route,
    dragon: &crate::chain::Dragon,
    grid: &[f64],
    limits: &TempoLimits,
) -> Result<Vec<Interval>, PlaceError> {
    in_parallel(route, dragon, grid.len() - 1, |eval, range| {
        let mut out = Vec::with_capacity(range.len() * 4 + 8);
        if range.is_empty() {
            return Ok(out);
        }
        let mut prev = eval.state(grid[range.start], None)?;
        let mut chain = Chain::new(limits, None);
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

/// The speed cap on x at one end: min(V²/max r², V_head²), what sets it, and the slope of
/// 1/√cap there.
fn cap(ratios: &[f64], slopes: &[f64], limits: &TempoLimits) -> (f64, Binding, f64) {
    let v = limits.max_handle_speed_m_s;
    let (mut best, mut handle) = (0.0_f64, 0);
    for (i, r) in ratios.iter().enumerate() {
        if r.abs() > best * (1.0 + 1e-12) {
            best = r.abs();
            handle = i;
        }
    }
    let by_handles = (v / best).powi(2);
    match limits.max_head_speed_m_s {
        Some(h) if h * h <= by_handles => (h * h, Binding::HeadSpeed, 0.0),
        _ => (
            by_handles,
            Binding::HandleSpeed { handle },
            ratios[handle].signum() * slopes[handle] / v,
        ),
    }
}

/// The acceleration limits −A ≤ r′ᵢx + rᵢα ≤ A of every handle at one end, as envelope lines
/// over x ∈ [0, reach].
fn end_limits(ratios: &[f64], slopes: &[f64], accel: f64, reach: f64) -> EndLimits {
    end_limits_among(ratios, slopes, accel, reach, None)
}

/// [`end_limits`] over the handles `among` only (all when `None`).
fn end_limits_among(
    ratios: &[f64],
    slopes: &[f64],
    accel: f64,
    reach: f64,
    among: Option<&[u32]>,
) -> EndLimits {
    if !accel.is_finite() {
        return EndLimits {
            feasible_x: f64::INFINITY,
            ..EndLimits::default()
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
    // handle on a straight behind the same bench) has the same lines, and the envelopes keep
    // the first of equal lines anyway.
    let mut last = None;
    for &i in among {
        let (r, s) = (ratios[i as usize], slopes[i as usize]);
        if r == 0.0 || last == Some((r.to_bits(), s.to_bits())) {
            continue;
        }
        last = Some((r.to_bits(), s.to_bits()));
        // −A ≤ s·x + r·α ≤ A, divided by r (flipping for a handle pushed backwards).
        let (hi, lo) = (
            Line {
                alpha: accel / r.abs(),
                beta: -s / r,
                handle: i,
            },
            Line {
                alpha: -accel / r.abs(),
                beta: -s / r,
                handle: i,
            },
        );
        upper.push(hi);
        lower.push(lo);
    }
    // Over twice the reach: with the limit scaled by s ≥ ½ the envelope over [0, reach] is
    // the unscaled one's over [0, reach / s].
    let upper = envelope(upper, 2.0 * reach, false);
    let lower = envelope(lower, 2.0 * reach, true);
    let mut end = EndLimits {
        upper,
        lower,
        feasible_x: reach,
    };
    let gap = |x: f64| end.upper_at(x, 1.0).0 - end.lower_at(x, 1.0).0;
    if gap(reach) < 0.0 {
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
        end.feasible_x = lo;
    }
    end
}

/// The limits at one end of an interval: the speed cap, what sets it, the slope of 1/√cap,
/// and the acceleration limits.
#[derive(Clone, Debug)]
struct End {
    cap: f64,
    by: Binding,
    slope_inv: f64,
    limits: EndLimits,
}

impl End {
    fn of(ratios: &[f64], slopes: &[f64], limits: &TempoLimits, among: Option<&[u32]>) -> Self {
        let (cap, by, slope_inv) = cap(ratios, slopes, limits);
        let accel = limits.max_handle_accel_m_s2;
        Self {
            cap,
            by,
            slope_inv,
            limits: end_limits_among(ratios, slopes, accel, cap, among),
        }
    }
}

/// Builds intervals one after another, each starting where the last ended, so that a
/// station that is not a kink (where both sides share their slopes) has its limits worked
/// out once for both intervals that meet there. With `among`, the acceleration limits come
/// from those handles only.
struct Chain<'a> {
    limits: &'a TempoLimits,
    among: Option<&'a [u32]>,
    carried: Option<(f64, End)>,
}

impl<'a> Chain<'a> {
    fn new(limits: &'a TempoLimits, among: Option<&'a [u32]>) -> Self {
        Self {
            limits,
            among,
            carried: None,
        }
    }

    fn interval(&mut self, a: &StationState, b: &StationState) -> Interval {
        let end_a = match self.carried.take() {
            Some((sigma, end)) if sigma == a.sigma && a.kink.is_none() => end,
            _ => End::of(&a.ratios, &a.slopes_after, self.limits, self.among),
        };
        let end_b = End::of(&b.ratios, &b.slopes_before, self.limits, self.among);
        if b.kink.is_none() {
            self.carried = Some((b.sigma, end_b.clone()));
        }
        interval_between(a, b, end_a, end_b)
    }
}

fn interval_between(a: &StationState, b: &StationState, end_a: End, end_b: End) -> Interval {
    let delta = b.sigma - a.sigma;
    let (ra, sa) = (&a.ratios, &a.slopes_after);
    let (rb, sb) = (&b.ratios, &b.slopes_before);
    let End {
        cap: cap_a,
        by: cap_a_by,
        slope_inv: slope_inv_a,
        limits: end_a,
    } = end_a;
    let End {
        cap: cap_b,
        by: cap_b_by,
        slope_inv: slope_inv_b,
        limits: end_b,
    } = end_b;

    // The handles that could be fastest inside the interval.
    let fastest = ra
        .iter()
        .zip(rb)
        .map(|(x, y)| x.abs().max(y.abs()))
        .fold(0.0_f64, f64::max);
    // The six fastest of them, fastest first and in handle order on a tie (on a straight
    // every handle is among them: a full sort of hundreds would keep only these).
    const TOP: usize = 6;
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
    let top_handles: Vec<u32> = ranked.iter().map(|&(_, i)| i).collect();
    let top: Vec<[f64; 4]> = top_handles
        .iter()
        .map(|&i| {
            let i = i as usize;
            [
                ra[i].abs(),
                ra[i].signum() * delta * sa[i],
                rb[i].abs(),
                rb[i].signum() * delta * sb[i],
            ]
        })
        .collect();
    let (feasible_a, feasible_b) = (end_a.feasible_x, end_b.feasible_x);
    Interval {
        sigma_a: a.sigma,
        sigma_b: b.sigma,
        cap_a,
        cap_b,
        cap_a_by,
        cap_b_by,
        slope_inv_a,
        slope_inv_b,
        end_a,
        end_b,
        top,
        top_handles,
        top_quintic: Vec::new(),
        speed_peak: None,
        shrink: 1.0,
        accel_scale: 1.0,
        feasible_a,
        feasible_b,
        ends_at_kink: false,
        side_a: a.kink,
        side_b: b.kink,
        refinable: false,
        piece: false,
    }
}

/// Keep only the lines on the lower envelope (`max = false`: α ≤ min of lines) or upper
/// envelope (`max = true`: α ≥ max of lines) over x ∈ [0, reach], in the order they take
/// over as x grows.
///
/// The envelope is walked from x = 0: from each line on it, the next is the line of smaller
/// slope that passes below it first. An envelope has a few lines among hundreds, so the walk
/// is a few sweeps, cheaper than sorting the lines by slope for a hull (1.6 times fewer
/// instructions on the contest route's envelopes).
fn envelope(mut lines: Vec<Line>, reach: f64, max: bool) -> Vec<Line> {
    if lines.len() <= 1 {
        lines.shrink_to_fit();
        return lines;
    }
    let reach = if reach.is_finite() { reach } else { 1e12 };
    // Work on a min-envelope; negate for a max.
    let sign = if max { -1.0 } else { 1.0 };
    for l in &mut lines {
        l.alpha *= sign;
        l.beta *= sign;
    }
    // A line on the envelope touches it at some x* and so is, at one end at least, no higher
    // than the envelope's largest value, which no line's larger end value can exceed.
    let ceiling = lines
        .iter()
        .map(|l| l.alpha.max(l.at(reach)))
        .fold(f64::INFINITY, f64::min);
    lines.retain(|l| l.alpha.min(l.at(reach)) <= ceiling);
    // Of two lines through one point, the one of smaller slope is the lower after it; of two
    // equal ones, +0 before −0 and then the first, as a sort by slope would leave them.
    let lower_after = |l: &Line, than: &Line| {
        l.beta < than.beta || (l.beta == than.beta && l.beta.total_cmp(&than.beta).is_gt())
    };
    // The least line at x = 0.
    let first = (1..lines.len()).fold(0, |best, j| {
        let (l, b) = (&lines[j], &lines[best]);
        if l.alpha < b.alpha || (l.alpha == b.alpha && lower_after(l, b)) {
            j
        } else {
            best
        }
    });
    let mut hull = vec![lines[first]];
    let mut current = first;
    loop {
        let c = lines[current];
        // The line of smaller slope that passes below `c` first, before the reach; of lines
        // passing there together, the one lower after it (the others meet the envelope at a
        // point only).
        let mut next: Option<(usize, f64)> = None;
        for (j, l) in lines.iter().enumerate() {
            if l.beta >= c.beta {
                continue;
            }
            let cross = (l.alpha - c.alpha) / (c.beta - l.beta);
            let better = match next {
                None => cross < reach,
                Some((n, at)) => cross < at || (cross == at && lower_after(l, &lines[n])),
            };
            if better {
                next = Some((j, cross));
            }
        }
        // Each step takes a smaller slope, so the walk ends.
        let Some((j, _)) = next else { break };
        hull.push(lines[j]);
        current = j;
    }
    for l in &mut hull {
        l.alpha *= sign;
        l.beta *= sign;
    }
    // Every interval keeps its envelopes for the whole plan: hold only the lines.
    hull.shrink_to_fit();
    hull
}

/// The largest x in [0, hi] with `ok(x)`, for a predicate true on an interval from 0.
fn largest_where(hi: f64, ok: impl Fn(f64) -> bool) -> f64 {
    if ok(hi) {
        return hi;
    }
    let (mut lo, mut hi) = (0.0, hi);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid
        } else {
            hi = mid
        }
        if hi - lo <= 4.0 * f64::EPSILON * hi {
            break;
        }
    }
    lo
}

/// The largest x in [0, `hi`] with x + c·(scale·αᵢ + βᵢx) ≤ `w` for every line i of `lines`,
/// which `ok` tests: that is, with x + c·(highest lower line) or x − Δ·(lowest upper line)
/// at most w. Each line bounds x by (w − c·scale·αᵢ) / (1 + c·βᵢ) while 1 + c·βᵢ > 0, which
/// every interval keeps (Δ·|r′/r| < 1), so the root is the least of those bounds, found in
/// one sweep; where a line breaks that, or rounding leaves the bound just outside `ok`, the
/// bisection of [`largest_where`] decides instead.
fn largest_on_lines(
    lines: &[Line],
    c: f64,
    scale: f64,
    w: f64,
    hi: f64,
    ok: impl Fn(f64) -> bool,
) -> f64 {
    let mut x = hi;
    for l in lines {
        let g = 1.0 + c * l.beta;
        if g.is_nan() || g <= 0.0 {
            return largest_where(hi, ok);
        }
        x = x.min((w - c * scale * l.alpha) / g);
    }
    if x.is_nan() || x < 0.0 {
        x = 0.0;
    }
    if ok(x) { x } else { largest_where(x, ok) }
}

/// The head's squared speed x and acceleration α at each end of every interval: between its
/// ends α is linear in σ, so x is quadratic and x_b = x_a + Δ(α_a + α_b).
#[derive(Clone, Debug)]
struct Passes {
    x: Vec<f64>,
    alpha_a: Vec<f64>,
    alpha_b: Vec<f64>,
    binding: Vec<Binding>,
}

impl Passes {
    /// The plan on interval `k`.
    #[inline]
    fn on(&self, k: usize) -> IntervalPlan {
        IntervalPlan {
            x_a: self.x[k],
            alpha_a: self.alpha_a[k],
            alpha_b: self.alpha_b[k],
            x_b: self.x[k + 1],
        }
    }
}

/// The plan on one interval: x and α at its start, α at its end and x there.
#[derive(Clone, Copy, Debug, PartialEq)]
struct IntervalPlan {
    x_a: f64,
    alpha_a: f64,
    alpha_b: f64,
    x_b: f64,
}

impl IntervalPlan {
    /// (xₐ, αₐ, α_b), which fix the plan on an interval of known length.
    #[inline]
    fn key(&self) -> [f64; 3] {
        [self.x_a, self.alpha_a, self.alpha_b]
    }

    /// x at fraction λ of the interval, `d` long.
    #[inline]
    fn x_at(&self, d: f64, lambda: f64) -> f64 {
        x_within(self.x_a, self.alpha_a, self.alpha_b, d, lambda)
    }

    /// α at fraction λ.
    #[inline]
    fn alpha_at(&self, lambda: f64) -> f64 {
        self.alpha_a + (self.alpha_b - self.alpha_a) * lambda
    }
}

/// The backward pass (the largest x at every station from which the end is reachable) and the
/// forward pass (from each station the largest reachable x at the next), both exact up to
/// bisection on monotone piecewise-linear functions.
///
/// With the head's acceleration αₐ at the start of an interval and α_b at its end,
/// w = xₐ + Δαₐ = x_b − Δα_b. For Δ·|r′/r| < 1, which every interval keeps, xₐ ↦ xₐ + Δαₐ and
/// x_b ↦ x_b − Δα_b are increasing over each end's admissible accelerations, so each
/// reachability question is one root of an increasing function.
fn passes(intervals: &[Interval], limits: &TempoLimits) -> Passes {
    let n = intervals.len();
    let mut reachable = vec![0.0; n + 1];
    reachable[n] = if limits.from_rest {
        0.0
    } else {
        let last = &intervals[n - 1];
        (last.cap_b * last.shrink).min(last.feasible_b)
    };
    for k in (0..n).rev() {
        let iv = &intervals[k];
        let (d, sc) = (iv.delta(), iv.accel_scale);
        let hi_b = reachable[k + 1]
            .min(iv.cap_b * iv.shrink)
            .min(iv.feasible_b);
        // The largest w any admissible end state reaches: x_b − Δ·(lowest α_b) at x_b = hi_b.
        let w_hi = hi_b - d * iv.end_b.lower_at(hi_b, sc).0;
        let top = (iv.cap_a * iv.shrink).min(iv.feasible_a);
        let ok = |x: f64| {
            let (lo, _) = iv.end_a.lower_at(x, sc);
            let (up, _) = iv.end_a.upper_at(x, sc);
            lo <= up && x + d * lo <= w_hi
        };
        // Below `top` the lower line stays under the upper one, so the root is that of
        // x + Δ·(lowest α), a maximum of lines.
        reachable[k] = largest_on_lines(&iv.end_a.lower, d, sc, w_hi, top, ok);
    }
    let mut x = vec![0.0; n + 1];
    let mut alpha_a = vec![0.0; n];
    let mut alpha_b = vec![0.0; n];
    let mut binding = vec![Binding::Rest; n + 1];
    x[0] = if limits.from_rest { 0.0 } else { reachable[0] };
    for k in 0..n {
        let iv = &intervals[k];
        let (d, sc) = (iv.delta(), iv.accel_scale);
        let xa = x[k];
        let (up_a, up_handle) = iv.end_a.upper_at(xa, sc);
        let (lo_a, lo_handle) = iv.end_a.lower_at(xa, sc);
        let w_max = xa + d * up_a;
        let hi_b = reachable[k + 1]
            .min(iv.cap_b * iv.shrink)
            .min(iv.feasible_b);
        let xb = largest_on_lines(&iv.end_b.upper, -d, sc, w_max, hi_b, |y| {
            y - d * iv.end_b.upper_at(y, sc).0 <= w_max
        });
        // Any w in this range reaches x_b. Take the chord (equal accelerations at both ends)
        // where it is admissible: it keeps x inside the interval between its end values
        // instead of bulging above them.
        let w_hi = w_max.min(xb - d * iv.end_b.lower_at(xb, sc).0);
        let w_lo = (xa + d * lo_a).max(xb - d * iv.end_b.upper_at(xb, sc).0);
        // On the speed envelope at both ends, follow its tangents instead, so that x hugs
        // the envelope to third order and the between-stations check seldom bites.
        let near_cap = |x: f64, cap: f64| x >= cap * iv.shrink * (1.0 - 1e-3);
        let pref = if near_cap(xa, iv.cap_a) && near_cap(xb, iv.cap_b) {
            // The envelope's slope, scaled to where the plan runs beneath it.
            let slope = |x: f64, cap: f64, slope_inv: f64| -2.0 * x * cap.sqrt() * slope_inv;
            let from_a = xa + 0.5 * d * slope(xa, iv.cap_a, iv.slope_inv_a);
            let from_b = xb - 0.5 * d * slope(xb, iv.cap_b, iv.slope_inv_b);
            0.5 * (from_a + from_b)
        } else {
            0.5 * (xa + xb)
        };
        let w = pref.min(w_hi).max(w_lo.min(w_hi));
        let (aa, ab) = if d > 0.0 {
            ((w - xa) / d, (xb - w) / d)
        } else {
            (0.0, 0.0)
        };
        x[k + 1] = xb;
        alpha_a[k] = if aa.is_finite() { aa } else { 0.0 };
        alpha_b[k] = if ab.is_finite() { ab } else { 0.0 };
        let tol = 1e-9 * (1.0 + up_a.abs().min(1e6));
        binding[k] = if k == 0 && limits.from_rest {
            Binding::Rest
        } else if xa >= iv.cap_a * iv.shrink * (1.0 - 1e-9) {
            iv.cap_a_by
        } else if up_handle != u32::MAX && aa >= up_a - tol {
            Binding::HandleAccel {
                handle: up_handle as usize,
            }
        } else if lo_handle != u32::MAX && aa <= lo_a + tol {
            Binding::HandleAccel {
                handle: lo_handle as usize,
            }
        } else {
            iv.cap_b_by
        };
    }
    binding[n] = if limits.from_rest {
        Binding::Rest
    } else {
        intervals[n - 1].cap_b_by
    };
    Passes {
        x,
        alpha_a,
        alpha_b,
        binding,
    }
}

/// x at fraction λ of an interval of length `d`, from its start state.
#[inline]
fn x_within(xa: f64, aa: f64, ab: f64, d: f64, lambda: f64) -> f64 {
    let u = lambda * d;
    (xa + 2.0 * aa * u + (ab - aa) * u * u / d.max(f64::MIN_POSITIVE)).max(0.0)
}

/// An interval whose plan exceeds the speed limit inside by more than this (relative) is
/// cut rather than scaled, into pieces no shorter than [`SPLIT_MIN_M`].
const SPLIT_EXCESS: f64 = 1e-4;

/// The shortest piece the speed check cuts an interval into, m.
const SPLIT_MIN_M: f64 = 1e-3;

/// The speed check's Hermite models are trusted only this far below the limit: where an
/// interval's modelled peak comes closer, the formation is placed at its middle and the
/// quintic models decide (the cubic's error, Δ⁴·max|r⁗|/384, was measured up to 2.3e-9 of
/// the ratio in the S-turn at the default step; the quintic's is below 1e-12).
const SPEED_MODEL_MARGIN: f64 = 1e-8;

/// Whether interval `k`'s plan is near its speed caps at either end, where the speed check
/// looks inside it.
fn near_speed_caps(iv: &Interval, plan: &Passes, k: usize) -> bool {
    plan.x[k] >= 0.999 * iv.cap_a * iv.shrink || plan.x[k + 1] >= 0.999 * iv.cap_b * iv.shrink
}

/// The largest rᵢ²x / V² inside interval `k` of `plan` over its fastest handles, on their
/// quintic models where the middle was placed and their cubic Hermite models elsewhere.
fn speed_peak_inside(iv: &Interval, plan: &Passes, k: usize, v2: f64) -> f64 {
    let (xa, aa, ab, d) = (plan.x[k], plan.alpha_a[k], plan.alpha_b[k], iv.delta());
    let x = |lambda: f64| x_within(xa, aa, ab, d, lambda) / v2;
    let model = ModelSpan::whole(d);
    let mut worst = 0.0_f64;
    for (j, h) in iv.top.iter().enumerate() {
        let peak = match iv.top_quintic.get(j) {
            Some(q) => {
                let excess = |lambda: f64| x(lambda) * model.at(q, lambda).0.powi(2);
                sampled_peak(excess, excess(0.0), SAMPLES, 1e-9)
            }
            None => {
                let excess = |lambda: f64| x(lambda) * hermite(h, lambda).powi(2);
                sampled_peak(excess, excess(0.0), SAMPLES, 1e-9)
            }
        };
        worst = worst.max(peak);
    }
    worst
}

/// Place the formation at the middle of every interval whose speed peak on the cubic models
/// comes within [`SPEED_MODEL_MARGIN`] of the limit (and is not to be cut), and give its
/// fastest handles quintic models from their exact ratios and slopes at its ends and there.
fn model_close_speeds(
    route: &Route,
    dragon: &crate::chain::Dragon,
    intervals: &mut [Interval],
    plan: &Passes,
    limits: &TempoLimits,
) -> Result<(), PlaceError> {
    let v2 = limits.max_handle_speed_m_s.powi(2);
    refresh_speed_peaks(route, dragon, intervals, plan, v2)?;
    let close: Vec<usize> = (0..intervals.len())
        .filter(|&k| {
            let iv = &intervals[k];
            if !iv.top_quintic.is_empty() || iv.top.is_empty() || !near_speed_caps(iv, plan, k) {
                return false;
            }
            let peak = speed_peak_of(iv, plan, k, v2);
            peak > 1.0 - SPEED_MODEL_MARGIN && peak <= 1.0 + SPLIT_EXCESS
        })
        .collect();
    let ivs = &*intervals;
    let models: Vec<Vec<[f64; 6]>> = in_parallel(route, dragon, close.len(), |eval, range| {
        let mut out = Vec::with_capacity(range.len());
        for &k in &close[range] {
            let iv = &ivs[k];
            let d = iv.delta();
            eval.formation
                .place(eval.route, eval.dragon, 0.5 * (iv.sigma_a + iv.sigma_b))?;
            let mut slopes = vec![0.0; eval.formation.handles().len()];
            ratio_slopes(eval.route, eval.formation.handles(), None, &mut slopes);
            let handles = eval.formation.handles();
            let model = ModelSpan::whole(d);
            out.push(
                iv.top
                    .iter()
                    .zip(&iv.top_handles)
                    .map(|(h, &i)| {
                        let r = handles[i as usize].speed_ratio;
                        let dd = d.max(f64::MIN_POSITIVE);
                        model.quintic(
                            [h[0], r.abs(), h[2]],
                            [h[1] / dd, r.signum() * slopes[i as usize], h[3] / dd],
                        )
                    })
                    .collect(),
            );
        }
        Ok(out)
    })?;
    for (k, q) in close.into_iter().zip(models) {
        intervals[k].top_quintic = q;
        intervals[k].speed_peak = None;
    }
    refresh_speed_peaks(route, dragon, intervals, plan, v2)
}

/// The speed check's peak of interval `k` under `plan`: the kept one where it was found
/// under the same plan, else worked out.
fn speed_peak_of(iv: &Interval, plan: &Passes, k: usize, v2: f64) -> f64 {
    let key = [plan.x[k], plan.alpha_a[k], plan.alpha_b[k]];
    match iv.speed_peak {
        Some((at, peak)) if at == key => peak,
        _ => speed_peak_inside(iv, plan, k, v2),
    }
}

/// Work out (on every core) the speed peak of each interval near its caps whose plan moved
/// since its last check, and keep it.
fn refresh_speed_peaks(
    route: &Route,
    dragon: &crate::chain::Dragon,
    intervals: &mut [Interval],
    plan: &Passes,
    v2: f64,
) -> Result<(), PlaceError> {
    let ivs = &*intervals;
    let found: Vec<Option<([f64; 3], f64)>> = in_parallel(route, dragon, ivs.len(), |_, range| {
        Ok(range
            .map(|k| {
                let iv = &ivs[k];
                let key = [plan.x[k], plan.alpha_a[k], plan.alpha_b[k]];
                let kept = iv.speed_peak.is_some_and(|(at, _)| at == key);
                (!kept && !iv.top.is_empty() && near_speed_caps(iv, plan, k))
                    .then(|| (key, speed_peak_inside(iv, plan, k, v2)))
            })
            .collect())
    })?;
    for (iv, peak) in intervals.iter_mut().zip(found) {
        if peak.is_some() {
            iv.speed_peak = peak;
        }
    }
    Ok(())
}

/// The between-stations speed check: scale down the caps of every interval where a fast
/// handle's modelled ratio exceeds the limit inside, or list it in `split` where it
/// exceeds the limit by more than [`SPLIT_EXCESS`]. Returns whether any changed.
fn tighten_speeds(
    intervals: &mut [Interval],
    plan: &Passes,
    limits: &TempoLimits,
    split: &mut Vec<(usize, usize)>,
) -> bool {
    let v2 = limits.max_handle_speed_m_s.powi(2);
    let mut changed = false;
    for (k, iv) in intervals.iter_mut().enumerate() {
        if !near_speed_caps(iv, plan, k) {
            continue;
        }
        let (xa, xb, d) = (plan.x[k], plan.x[k + 1], iv.delta());
        let worst = speed_peak_of(iv, plan, k, v2);
        if worst > 1.0 + SPLIT_EXCESS && d > 2.0 * SPLIT_MIN_M {
            // Scaling a whole interval for a sharp excess inside costs time: cut it, into
            // enough pieces for the excess, which falls at least as fast as the length (at
            // a corner of the envelope), to fall below the threshold in one go.
            let pieces = ((worst - 1.0) / SPLIT_EXCESS)
                .ceil()
                .clamp(2.0, 16.0)
                .min((d / SPLIT_MIN_M).floor()) as usize;
            split.push((k, pieces));
            changed = true;
        } else if worst > 1.0 + 1e-10 {
            // Scale from where the plan is, which may sit just below the caps.
            let level = (xa / iv.cap_a).max(xb / iv.cap_b).min(iv.shrink);
            iv.shrink = level / (worst * (1.0 + 1e-12));
            changed = true;
        }
    }
    changed
}

/// How many equal steps the between-stations checks sample [0, 1] in before refining.
const SAMPLES: usize = 16;

/// The largest value of `f` on [0, 1], from `at_zero` (its value at 0), its samples at
/// j / [`SAMPLES`] for j = 1 ..= `last`, and a golden-section search to `tol` around the
/// largest of them.
fn sampled_peak(f: impl Fn(f64) -> f64, at_zero: f64, last: usize, tol: f64) -> f64 {
    let (mut best_l, mut best) = (0.0, at_zero);
    for j in 1..=last {
        let l = j as f64 / SAMPLES as f64;
        let e = f(l);
        if e > best {
            (best_l, best) = (l, e);
        }
    }
    let lo = (best_l - 1.0 / SAMPLES as f64).max(0.0);
    let hi = (best_l + 1.0 / SAMPLES as f64).min(1.0);
    let (_, refined) = golden_max(f, lo, hi, tol);
    best.max(refined)
}

/// The most passes of the between-stations checks.
const MAX_REFINEMENTS: usize = 24;

/// What the acceleration check keeps of an interval it has placed formations for, so that
/// it can check the interval again under a changed plan without placing them again.
///
/// It keeps the exact ratios and slopes, at the interval's ends and middle, of every handle
/// whose rate came within [`NEAR_LIMIT`] of the limit under the plan it was built for, and
/// for the others only the largest screen value (see [`largest_rate_inside`]). Each handle's
/// rate r′ᵢx + rᵢα is linear in the plan's (xₐ, αₐ, α_b), so at the three points a change of
/// plan moves it by at most the bound of [`AccelCheck::drift`]; while that cannot lift the
/// others to the screen's threshold, the kept handles decide the check exactly as a fresh
/// one would.
#[derive(Clone, Debug)]
struct AccelCheck {
    /// The plan (xₐ, αₐ, α_b) it was built for.
    built: [f64; 3],
    /// The plan it last searched the kept handles under, and the largest rate it found.
    searched: [f64; 3],
    searched_peak: f64,
    /// The interval's ratio model.
    model: ModelSpan,
    /// The quintic models (Newton coefficients on [`QUINTIC_NODES`]) of the handles near the
    /// limit; the pieces of one cut interval share theirs (see [`subdivide_accels`]).
    near: std::sync::Arc<[[f64; 6]]>,
    /// The largest screen value of the other handles.
    rest_screen: f64,
    /// The largest |r| and |r′| of any handle inside the interval (from five points, with a
    /// quarter more for what lies between them).
    ratio_max: f64,
    slope_max: f64,
}

/// The quintic Hermite interpolant of a handle's exact ratio and slope at the start, middle
/// and end of an interval `span_m` long, on t ∈ [0, 1], evaluated over the part of it from
/// t = `from`, `width` long, as λ ∈ [0, 1].
#[derive(Clone, Copy, Debug)]
struct ModelSpan {
    span_m: f64,
    from: f64,
    width: f64,
}

/// The nodes of the quintic Hermite interpolant on [0, 1]: each of 0, ½ and 1 twice.
const QUINTIC_NODES: [f64; 6] = [0.0, 0.0, 0.5, 0.5, 1.0, 1.0];

impl ModelSpan {
    /// The model of a whole interval `span_m` long.
    fn whole(span_m: f64) -> Self {
        Self {
            span_m,
            from: 0.0,
            width: 1.0,
        }
    }

    /// The Newton coefficients of the quintic through ratios `r` and slopes `s` (per metre)
    /// at the interval's start, middle and end (divided differences on the doubled nodes).
    fn quintic(&self, r: [f64; 3], s: [f64; 3]) -> [f64; 6] {
        let z = QUINTIC_NODES;
        let df = s.map(|v| v * self.span_m);
        let mut c = [r[0], r[0], r[1], r[1], r[2], r[2]];
        for j in 1..6 {
            for i in (j..6).rev() {
                c[i] = if j == 1 && i % 2 == 1 {
                    df[i / 2]
                } else {
                    (c[i] - c[i - 1]) / (z[i] - z[i - j])
                };
            }
        }
        c
    }

    /// The modelled ratio and its slope (per metre) at fraction `l` of the part modelled.
    #[inline]
    fn at(&self, c: &[f64; 6], l: f64) -> (f64, f64) {
        let l = self.from + self.width * l;
        let z = QUINTIC_NODES;
        let (mut p, mut dp) = (c[5], 0.0);
        for k in (0..5).rev() {
            dp = dp * (l - z[k]) + p;
            p = p * (l - z[k]) + c[k];
        }
        (p, dp / self.span_m)
    }
}

/// A handle whose screen value (its largest sampled rate plus its second difference, as a
/// share of the limit) reaches this is kept by [`AccelCheck`].
const NEAR_LIMIT: f64 = 0.99;

/// A handle whose screen value stays below this cannot reach the limit inside its interval.
const SCREEN_CLEAR: f64 = 1.0 - 1e-4;

impl AccelCheck {
    /// The largest change, as a share of the limit `accel`, that the plan of interval `k`
    /// makes to any handle's rate at the three points, against the plan it was built for.
    fn drift(&self, from: [f64; 3], plan: IntervalPlan, d: f64, accel: f64) -> f64 {
        let dx = (plan.x_a - from[0]).abs();
        let (da, db) = (
            (plan.alpha_a - from[1]).abs(),
            (plan.alpha_b - from[2]).abs(),
        );
        // x moves by at most |Δxₐ| + Δ(|Δαₐ| + |Δα_b|) inside, α by max(|Δαₐ|, |Δα_b|).
        (self.slope_max * (dx + d * (da + db)) + self.ratio_max * da.max(db)) / accel
    }

    /// Whether the kept handles decide the check of interval `k` under `plan`: the others'
    /// screen values, moved by five times the drift (once for the sampled rate, four times
    /// for its second difference), stay clear of the limit.
    fn covers(&self, plan: IntervalPlan, d: f64, accel: f64) -> bool {
        let drift = self.drift(self.built, plan, d, accel);
        drift.is_finite() && self.rest_screen + 5.0 * drift < SCREEN_CLEAR
    }
}

/// The between-stations acceleration check, over every interval where some handle is within
/// 2 % of the acceleration limit at either end.
///
/// The formation is placed exactly at both ends and the middle of the interval; each handle
/// that comes near the limit there is modelled by the quintic Hermite interpolant of its
/// exact ratio and slope at the three points (error O(Δ⁶·r⁽⁶⁾), below 1e-12 of the ratio at
/// the default step), and its rate of change of speed r′ᵢx + rᵢα under the plan is searched
/// densely for its largest magnitude. Where that exceeds the limit, the interval's limit is
/// scaled down by the excess and the passes run again. An interval checked before is checked
/// again from what [`AccelCheck`] kept of it, without formations, when that decides it.
/// Returns how many intervals it scaled.
fn tighten_accels(
    route: &Route,
    dragon: &crate::chain::Dragon,
    intervals: &mut [Interval],
    plan: &Passes,
    limits: &TempoLimits,
    checks: &mut [Option<AccelCheck>],
) -> Result<usize, PlaceError> {
    let accel = limits.max_handle_accel_m_s2;
    if !accel.is_finite() {
        return Ok(0);
    }
    let candidates = accel_candidates(intervals, plan, accel);
    let (ivs, kept) = (&*intervals, &*checks);
    let results: Vec<(usize, f64, Kept)> =
        in_parallel(route, dragon, candidates.len(), |eval, range| {
            let mut out = Vec::with_capacity(range.len());
            let list = &candidates[range];
            // The state at the end of the last interval placed, which starts the next one.
            let mut carried: Option<StationState> = None;
            let mut j = 0;
            while j < list.len() {
                let k = list[j];
                j += 1;
                let iv = &ivs[k];
                let d = iv.delta();
                let covered = |k: usize| {
                    kept[k]
                        .as_ref()
                        .is_some_and(|c| c.covers(plan.on(k), ivs[k].delta(), accel))
                };
                if covered(k) {
                    let check = kept[k].as_ref().expect("covered");
                    let (peak, searched) = largest_rate_kept(check, plan.on(k), d, accel);
                    out.push((
                        k,
                        peak,
                        if searched {
                            Kept::Searched(peak)
                        } else {
                            Kept::Same
                        },
                    ));
                    continue;
                }
                let left = match carried.take() {
                    Some(st) if st.sigma == iv.sigma_a => st,
                    _ => eval.state(iv.sigma_a, iv.side_a)?,
                };
                let mid = eval.state(0.5 * (iv.sigma_a + iv.sigma_b), None)?;
                let right = eval.state(iv.sigma_b, iv.side_b)?;
                let (peak, check) =
                    largest_rate_inside([&left, &mid, &right], d, plan.on(k), accel);
                carried = Some(right);
                out.push((k, peak, Kept::New(check)));
            }
            Ok(out)
        })?;
    let mut scaled = 0;
    for (k, ratio, kept) in results {
        match kept {
            Kept::Same => {}
            Kept::Searched(peak) => {
                let check = checks[k].as_mut().expect("a kept check");
                check.searched = plan.on(k).key();
                check.searched_peak = peak;
            }
            Kept::New(check) => checks[k] = Some(check),
        }
        if ratio <= 1.0 + ACCEL_CHECK_TOLERANCE {
            continue;
        }
        scaled += 1;
        let iv = &mut intervals[k];
        iv.accel_scale =
            (iv.accel_scale / (ratio * (1.0 + ACCEL_CHECK_TOLERANCE))).clamp(MIN_ACCEL_SCALE, 1.0);
        iv.feasible_a = iv.end_a.feasible_at(iv.accel_scale);
        iv.feasible_b = iv.end_b.feasible_at(iv.accel_scale);
    }
    Ok(scaled)
}

/// The smallest scale the acceleration check puts on an interval's limit (the envelopes are
/// kept over twice the reach for it).
const MIN_ACCEL_SCALE: f64 = 0.5;

/// How far above the acceleration limit the checked plan may come (relative): well inside
/// the 1e-6 asked of the written plan.
const ACCEL_CHECK_TOLERANCE: f64 = 1e-9;

/// The intervals with a handle within 2 % of the acceleration limit at either end.
fn accel_candidates(intervals: &[Interval], plan: &Passes, accel: f64) -> Vec<usize> {
    let near = |end: &EndLimits, x: f64, alpha: f64, scale: f64| {
        let slack = 0.02 * accel;
        end.upper_at(x, scale).0 - alpha <= slack || alpha - end.lower_at(x, scale).0 <= slack
    };
    (0..intervals.len())
        .filter(|&k| {
            let iv = &intervals[k];
            near(&iv.end_a, plan.x[k], plan.alpha_a[k], iv.accel_scale)
                || near(&iv.end_b, plan.x[k + 1], plan.alpha_b[k], iv.accel_scale)
        })
        .collect()
}

/// What a screen of every handle's rate at an interval's start, middle and end finds.
struct Screened {
    /// The check, with no models yet and no search.
    check: AccelCheck,
    /// The largest sampled rate.
    sampled: f64,
    /// The handles near the limit, in order.
    near: Vec<u32>,
    /// Those of them to search: screen value, rate at the start, and index in `near`.
    to_search: Vec<(f64, f64, usize)>,
}

/// Screen every handle's rate |r′ᵢx + rᵢα| / A at the start, middle and end of an interval of
/// length `d` under `plan`: the handles whose screen value reaches [`NEAR_LIMIT`] are near
/// the limit and kept, and the others leave only their largest screen value.
fn screen_rates(states: [&StationState; 3], d: f64, plan: IntervalPlan, accel: f64) -> Screened {
    let [a, m, b] = states;
    let mut check = AccelCheck {
        built: plan.key(),
        searched: plan.key(),
        searched_peak: f64::INFINITY,
        model: ModelSpan::whole(d),
        near: std::sync::Arc::new([]),
        rest_screen: 0.0,
        ratio_max: 0.0,
        slope_max: 0.0,
    };
    let mut worst = 0.0_f64;
    let mut near = Vec::new();
    let mut to_search: Vec<(f64, f64, usize)> = Vec::new();
    let (xa, aa, ab) = (plan.x_a, plan.alpha_a, plan.alpha_b);
    let (xm, am, xb) = (plan.x_at(d, 0.5), 0.5 * (aa + ab), plan.x_b);
    for i in 0..a.ratios.len() {
        let r = [a.ratios[i], m.ratios[i], b.ratios[i]];
        let s = [a.slopes_after[i], m.slopes_after[i], b.slopes_before[i]];
        // Between the three points a ratio and its slope move by far less than a quarter.
        for j in 0..3 {
            check.ratio_max = check.ratio_max.max(1.25 * r[j].abs());
            check.slope_max = check.slope_max.max(1.25 * s[j].abs());
        }
        let rate = |j: usize, x: f64, alpha: f64| (s[j] * x + r[j] * alpha).abs() / accel;
        let (ea, em, eb) = (rate(0, xa, aa), rate(1, xm, am), rate(2, xb, ab));
        let (sampled, screen) = screen_of(ea, em, eb);
        worst = worst.max(sampled);
        if screen < NEAR_LIMIT {
            check.rest_screen = check.rest_screen.max(screen);
            continue;
        }
        if screen >= SCREEN_CLEAR {
            to_search.push((screen, ea, near.len()));
        }
        near.push(i as u32);
    }
    Screened {
        check,
        sampled: worst,
        near,
        to_search,
    }
}

/// The quintic model, on `model`, of handle `i`'s ratio from its exact ratios and slopes at
/// an interval's start, middle and end.
fn quintic_of(model: ModelSpan, [a, m, b]: [&StationState; 3], i: usize) -> [f64; 6] {
    model.quintic(
        [a.ratios[i], m.ratios[i], b.ratios[i]],
        [a.slopes_after[i], m.slopes_after[i], b.slopes_before[i]],
    )
}

/// The largest |r′ᵢx + rᵢα| / A inside an interval of length `d` under `plan`, from the
/// exact states at its start, middle and end, with what [`AccelCheck`] keeps of them.
fn largest_rate_inside(
    states: [&StationState; 3],
    d: f64,
    plan: IntervalPlan,
    accel: f64,
) -> (f64, AccelCheck) {
    let Screened {
        mut check,
        sampled,
        near,
        to_search,
    } = screen_rates(states, d, plan, accel);
    let model = check.model;
    let models: Vec<[f64; 6]> = near
        .iter()
        .map(|&i| quintic_of(model, states, i as usize))
        .collect();
    let worst = search_by_screen(sampled, to_search, |ea, j| {
        search_rate(&models[j], model, plan, d, accel, ea)
    });
    check.near = models.into();
    check.searched_peak = worst;
    (worst, check)
}

/// [`largest_rate_inside`] over the handles an [`AccelCheck`] kept, or, while the plan has
/// moved so little since their last search that no rate can have come within the check's
/// tolerance of the limit, a bound from that search. Returns the rate and whether it
/// searched.
fn largest_rate_kept(check: &AccelCheck, plan: IntervalPlan, d: f64, accel: f64) -> (f64, bool) {
    let bound = check.searched_peak + check.drift(check.searched, plan, d, accel);
    if bound <= 1.0 + ACCEL_CHECK_TOLERANCE {
        return (bound, false);
    }
    let mut peak = 0.0_f64;
    let mut to_search = Vec::new();
    for (j, q) in check.near.iter().enumerate() {
        let (sampled, screen, ea) = handle_rate_sampled(q, check.model, plan, d, accel);
        peak = peak.max(sampled);
        if screen >= SCREEN_CLEAR {
            to_search.push((screen, ea, j));
        }
    }
    let peak = search_by_screen(peak, to_search, |ea, j| {
        search_rate(&check.near[j], check.model, plan, d, accel, ea)
    });
    (peak, true)
}

/// The largest of `worst` (at least every handle's sampled rate) and the searched rates of
/// the handles in `to_search` (screen value, rate at the start, index for `search`), searched
/// from the highest screen down: a handle whose screen value is no more than the largest rate
/// found so far cannot raise it (its rate inside stays under its screen value; see
/// [`screen_of`]), nor can any after it. Where many handles run at nearly the same rate (the
/// whole dragon on one coil) that leaves one search instead of one a handle.
fn search_by_screen(
    mut worst: f64,
    mut to_search: Vec<(f64, f64, usize)>,
    search: impl Fn(f64, usize) -> f64,
) -> f64 {
    to_search.sort_unstable_by(|a, b| b.0.total_cmp(&a.0).then(a.2.cmp(&b.2)));
    for (screen, ea, j) in to_search {
        if screen <= worst {
            break;
        }
        worst = worst.max(search(ea, j));
    }
    worst
}

/// What one interval's acceleration check leaves for the next.
enum Kept {
    /// Nothing new.
    Same,
    /// A search of the kept handles under the plan, with its peak.
    Searched(f64),
    /// A new check from formations.
    New(AccelCheck),
}

/// One handle's sampled rate |r′x + rα| / A in interval `k` (of length `d`) of `plan`, from
/// its quintic ratio model `q` on `model`: the largest of its rates at the interval's ends
/// and middle, its screen value (that plus their second difference) and its rate at the start.
fn handle_rate_sampled(
    q: &[f64; 6],
    model: ModelSpan,
    plan: IntervalPlan,
    d: f64,
    accel: f64,
) -> (f64, f64, f64) {
    let at = |l: f64| {
        let (r, s) = model.at(q, l);
        (s * plan.x_at(d, l) + r * plan.alpha_at(l)).abs() / accel
    };
    let (ea, em, eb) = (at(0.0), at(0.5), at(1.0));
    let (sampled, screen) = screen_of(ea, em, eb);
    (sampled, screen, ea)
}

/// The largest of three sampled rates, and the screen value: that plus their second
/// difference. A handle inside the limit at all three points, with a second difference too
/// small to lift it there in between, cannot reach the limit inside: the parabola through
/// the three points rises at most |Δ²|/8 above them, and this allows eight times that.
fn screen_of(ea: f64, em: f64, eb: f64) -> (f64, f64) {
    let sampled = ea.max(em).max(eb);
    (sampled, sampled + (ea - 2.0 * em + eb).abs())
}

/// The largest rate |r′x + rα| / A inside interval `k` on the handle's quintic model `q`,
/// searched densely from its value `ea` at the start.
fn search_rate(
    q: &[f64; 6],
    model: ModelSpan,
    plan: IntervalPlan,
    d: f64,
    accel: f64,
    ea: f64,
) -> f64 {
    let at = |l: f64| {
        let (r, s) = model.at(q, l);
        (s * plan.x_at(d, l) + r * plan.alpha_at(l)).abs() / accel
    };
    // Its value at the end is sampled by the caller. The rate is flat at its peak: 1e-7 in
    // λ leaves its value exact to ~1e-14.
    sampled_peak(at, ea, SAMPLES - 1, 1e-7)
}

/// How many pieces [`subdivide_accels`] cuts each interval near the acceleration limit into.
const ACCEL_PIECES: usize = 4;

/// Cut each interval listed in `fresh` (in order; each near the acceleration limit under
/// `plan`) into [`ACCEL_PIECES`] equal pieces, and give each piece the acceleration check it
/// will be searched with.
///
/// Where a handle's acceleration limit binds, the exact schedule solves
/// r′ᵢx + rᵢx′/2 = A, whose x is curved to every order, while the plan's x is quadratic on
/// each interval; whatever the plan does inside, it loses O(Δ²) of x against the exact one
/// (it must stay under the limit everywhere, and it can meet it only at isolated points).
/// Cutting those intervals into n pieces cuts that loss n²-fold. The pieces' stations need
/// no formations of their own: the formation is placed at the interval's start, middle and
/// end (where the acceleration check would place it anyway), and every handle's ratio and
/// slope at the pieces' ends and middles come from the quintic Hermite model of its exact
/// ratios and slopes there, the model the acceleration check searches. The quintic through
/// a piece's own three modelled points is the same quintic, so each piece's check is the
/// check the whole interval would have had: its handles near the limit are screened once,
/// at the three exact states, and the pieces share their models. Only those handles, the
/// ones on the exact stations' envelopes and the nearly fastest are modelled at the pieces'
/// stations; no other can set a limit there. The pieces are searched when the check next
/// asks, under the plan the cut leads to.
#[allow(clippy::too_many_arguments)]
fn subdivide_accels(
    route: &Route,
    dragon: &crate::chain::Dragon,
    intervals: Vec<Interval>,
    checks: Vec<Option<AccelCheck>>,
    fresh: &[usize],
    plan: &Passes,
    limits: &TempoLimits,
) -> Result<(Vec<Interval>, Vec<Option<AccelCheck>>), PlaceError> {
    let accel = limits.max_handle_accel_m_s2;
    let ivs = &intervals;
    let pieces: Vec<Vec<(Interval, AccelCheck)>> =
        in_parallel(route, dragon, fresh.len(), |eval, range| {
            let mut out = Vec::with_capacity(range.len());
            let mut carried: Option<StationState> = None;
            for &k in &fresh[range] {
                let iv = &ivs[k];
                let d = iv.delta();
                let left = match carried.take() {
                    Some(st) if st.sigma == iv.sigma_a => st,
                    _ => eval.state(iv.sigma_a, iv.side_a)?,
                };
                let mid = eval.state(0.5 * (iv.sigma_a + iv.sigma_b), None)?;
                let right = eval.state(iv.sigma_b, iv.side_b)?;
                let exact = [&left, &mid, &right];
                // Which handles come near the limit is screened once for the whole interval;
                // the pieces' checks share it (and search the near ones when next asked).
                let screened = screen_rates(exact, d, plan.on(k), accel);
                // The modelled stations' limits come from the handles on the exact ones'
                // envelopes; the pieces' checks, over every handle, certify the rest.
                let (cap_m, _, _) = cap(&mid.ratios, &mid.slopes_after, limits);
                let at_mid = end_limits(&mid.ratios, &mid.slopes_after, accel, cap_m);
                let mut among: Vec<u32> = [&iv.end_a, &iv.end_b, &at_mid]
                    .iter()
                    .flat_map(|e| e.upper.iter().chain(&e.lower).map(|l| l.handle))
                    .collect();
                among.sort_unstable();
                among.dedup();
                // The modelled stations need only the handles that can set a limit there:
                // those on the envelopes, those near the acceleration limit, and those
                // within a percent of the fastest (the speed caps and the speed check's).
                let fastest = (0..left.ratios.len())
                    .map(|i| peak_ratio(exact, i))
                    .fold(0.0_f64, f64::max);
                let mut modelled = vec![false; left.ratios.len()];
                for &i in among.iter().chain(&screened.near) {
                    modelled[i as usize] = true;
                }
                for (i, m) in modelled.iter_mut().enumerate() {
                    *m |= peak_ratio(exact, i) >= fastest * (1.0 - FAST_BAND);
                }
                let (between, models) = modelled_states(exact, d, 2 * ACCEL_PIECES, &modelled);
                let state = |j: usize| match j {
                    0 => &left,
                    ACCEL_PIECES => &mid,
                    j if j == 2 * ACCEL_PIECES => &right,
                    j if j < ACCEL_PIECES => &between[j - 1],
                    j => &between[j - 2],
                };
                let on_interval = plan.on(k);
                let shared: std::sync::Arc<[[f64; 6]]> =
                    screened.near.iter().map(|&i| models[i as usize]).collect();
                let mut parts = Vec::with_capacity(ACCEL_PIECES);
                let mut chain = Chain::new(limits, Some(&among));
                for j in 0..ACCEL_PIECES {
                    let mut piece = chain.interval(state(2 * j), state(2 * j + 2));
                    piece.piece = true;
                    if j + 1 == ACCEL_PIECES {
                        piece.ends_at_kink = iv.ends_at_kink;
                    }
                    // The interval's plan on the piece, which the check is built for.
                    let (l0, l1) = (
                        j as f64 / ACCEL_PIECES as f64,
                        (j + 1) as f64 / ACCEL_PIECES as f64,
                    );
                    let on_piece = IntervalPlan {
                        x_a: on_interval.x_at(d, l0),
                        alpha_a: on_interval.alpha_at(l0),
                        alpha_b: on_interval.alpha_at(l1),
                        x_b: on_interval.x_at(d, l1),
                    };
                    let check = AccelCheck {
                        built: on_piece.key(),
                        searched: on_piece.key(),
                        model: ModelSpan {
                            span_m: d,
                            from: l0,
                            width: 1.0 / ACCEL_PIECES as f64,
                        },
                        near: shared.clone(),
                        ..screened.check.clone()
                    };
                    parts.push((piece, check));
                }
                carried = Some(right);
                out.push(parts);
            }
            Ok(out)
        })?;
    let added = pieces.len() * (ACCEL_PIECES - 1);
    let mut out = Vec::with_capacity(intervals.len() + added);
    let mut out_checks = Vec::with_capacity(intervals.len() + added);
    let mut next = fresh.iter().copied().zip(pieces).peekable();
    for (k, (iv, check)) in intervals.into_iter().zip(checks).enumerate() {
        match next.peek() {
            Some((j, _)) if *j == k => {
                let (_, parts) = next.next().expect("peeked");
                for (piece, check) in parts {
                    out.push(piece);
                    out_checks.push(Some(check));
                }
            }
            _ => {
                out.push(iv);
                out_checks.push(check);
            }
        }
    }
    Ok((out, out_checks))
}

/// A handle is modelled at the pieces' stations if its ratio comes within this share of the
/// fastest handle's at the interval's start, middle or end.
const FAST_BAND: f64 = 1e-2;

/// The largest |rᵢ| of handle `i` at the three states.
fn peak_ratio(states: [&StationState; 3], i: usize) -> f64 {
    states.iter().map(|s| s.ratios[i].abs()).fold(0.0, f64::max)
}

/// The states at fractions j / `count` of an interval of length `d` (j = 1 ..= `count` − 1,
/// but for its middle, with `count` even), with the ratio and slope of every handle marked in
/// `modelled` from the quintic Hermite model of its exact ones at the interval's start,
/// middle and end, and zero for the others; and the models (zero for the others).
fn modelled_states(
    exact: [&StationState; 3],
    d: f64,
    count: usize,
    modelled: &[bool],
) -> (Vec<StationState>, Vec<[f64; 6]>) {
    let model = ModelSpan::whole(d);
    let models: Vec<[f64; 6]> = modelled
        .iter()
        .enumerate()
        .map(|(i, &m)| {
            if m {
                quintic_of(model, exact, i)
            } else {
                [0.0; 6]
            }
        })
        .collect();
    let half = count / 2;
    let states: Vec<StationState> = (1..count)
        .filter(|&j| j != half)
        .map(|j| {
            let l = j as f64 / count as f64;
            let (ratios, slopes): (Vec<f64>, Vec<f64>) = models
                .iter()
                .zip(modelled)
                .map(|(q, &m)| if m { model.at(q, l) } else { (0.0, 0.0) })
                .unzip();
            StationState {
                sigma: exact[0].sigma + d * l,
                ratios,
                slopes_before: slopes.clone(),
                slopes_after: slopes,
                segments: Vec::new(),
                kink: None,
            }
        })
        .collect();
    (states, models)
}

/// Cut the intervals listed in `which` (in order) at their fractions (in (0, 1), increasing),
/// re-evaluating their end stations on their own sides of any kink.
fn split_intervals(
    route: &Route,
    dragon: &crate::chain::Dragon,
    intervals: Vec<Interval>,
    which: &[(usize, Vec<f64>)],
    limits: &TempoLimits,
) -> Result<Vec<Interval>, PlaceError> {
    let ivs = &intervals;
    let pieces: Vec<Vec<Interval>> = in_parallel(route, dragon, which.len(), |eval, range| {
        let mut out = Vec::new();
        for (k, cuts) in &which[range] {
            let iv = &ivs[*k];
            let d = iv.delta();
            let mut left = eval.state(iv.sigma_a, iv.side_a)?;
            let mut parts = Vec::with_capacity(cuts.len() + 1);
            let mut chain = Chain::new(limits, None);
            for t in cuts.iter().copied().chain(std::iter::once(1.0)) {
                let right = if t >= 1.0 {
                    eval.state(iv.sigma_b, iv.side_b)?
                } else {
                    eval.state(iv.sigma_a + d * t, None)?
                };
                parts.push(chain.interval(&left, &right));
                left = right;
            }
            out.push(parts);
        }
        Ok(out)
    })?;
    let mut out = Vec::with_capacity(intervals.len() + pieces.iter().map(Vec::len).sum::<usize>());
    let mut next = which.iter().map(|(k, _)| *k).zip(pieces).peekable();
    for (k, iv) in intervals.into_iter().enumerate() {
        match next.peek() {
            Some((j, _)) if *j == k => {
                let (_, parts) = next.next().expect("peeked");
                out.extend(parts);
            }
            _ => out.push(iv),
        }
    }
    Ok(out)
}

/// The time to cross an interval: ∫ dσ/√x with x quadratic, by Gauss–Legendre on each half
/// after u = s² from the nearer end, which removes the 1/√u of a start or stop at rest.
fn crossing_time_s(xa: f64, aa: f64, ab: f64, d: f64, upto: f64) -> f64 {
    const NODES: [(f64, f64); 8] = [
        (0.183_434_642_495_650, 0.362_683_783_378_362),
        (-0.183_434_642_495_650, 0.362_683_783_378_362),
        (0.525_532_409_916_329, 0.313_706_645_877_887),
        (-0.525_532_409_916_329, 0.313_706_645_877_887),
        (0.796_666_477_413_627, 0.222_381_034_453_374),
        (-0.796_666_477_413_627, 0.222_381_034_453_374),
        (0.960_289_856_497_536, 0.101_228_536_290_376),
        (-0.960_289_856_497_536, 0.101_228_536_290_376),
    ];
    let upto = upto.clamp(0.0, d);
    if upto <= 0.0 {
        return 0.0;
    }
    if (ab - aa).abs() <= 1e-14 * (aa.abs() + ab.abs()) {
        // Constant acceleration: x is linear and the time is closed-form.
        let xb = x_within(xa, aa, ab, d, upto / d);
        let sum = xa.sqrt() + xb.sqrt();
        return if sum > 0.0 { 2.0 * upto / sum } else { 0.0 };
    }
    let x = |u: f64| x_within(xa, aa, ab, d, u / d);
    // From the start: u = h s², s ∈ [0, 1], du = 2 h s ds.
    let half = (0.5 * d).min(upto);
    let mut t = 0.0;
    for (z, w) in NODES {
        let s = 0.5 * (z + 1.0);
        let xv = x(half * s * s);
        if xv > 0.0 {
            t += 0.5 * w * 2.0 * half * s / xv.sqrt();
        }
    }
    if upto > 0.5 * d {
        // From the end backwards over [d/2, upto]: u = d − g s², s ∈ [s₀, 1].
        let g = 0.5 * d;
        let s0 = ((d - upto) / g).sqrt();
        for (z, w) in NODES {
            let s = s0 + (1.0 - s0) * 0.5 * (z + 1.0);
            let xv = x(d - g * s * s);
            if xv > 0.0 {
                t += (1.0 - s0) * 0.5 * w * 2.0 * g * s / xv.sqrt();
            }
        }
    }
    t
}

/// The cubic Hermite interpolant of (r_a, Δr′_a, r_b, Δr′_b) at λ ∈ [0, 1].
#[inline]
fn hermite(h: &[f64; 4], l: f64) -> f64 {
    let (l2, l3) = (l * l, l * l * l);
    (2.0 * l3 - 3.0 * l2 + 1.0) * h[0]
        + (l3 - 2.0 * l2 + l) * h[1]
        + (-2.0 * l3 + 3.0 * l2) * h[2]
        + (l3 - l2) * h[3]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn envelope_keeps_only_the_lines_that_bind() {
        let lines = vec![
            Line {
                alpha: 1.0,
                beta: 0.0,
                handle: 0,
            },
            Line {
                alpha: 3.0,
                beta: -1.0,
                handle: 1,
            },
            // Above the others everywhere on [0, 10].
            Line {
                alpha: 5.0,
                beta: 0.1,
                handle: 2,
            },
            Line {
                alpha: 10.0,
                beta: -2.0,
                handle: 3,
            },
        ];
        let kept = envelope(lines.clone(), 10.0, false);
        let names: Vec<u32> = kept.iter().map(|l| l.handle).collect();
        assert_eq!(names, vec![0, 1, 3]);
        for x in [0.0, 1.0, 2.5, 4.0, 7.0, 10.0] {
            let full = lines.iter().map(|l| l.at(x)).fold(f64::INFINITY, f64::min);
            let end = EndLimits {
                upper: kept.clone(),
                ..EndLimits::default()
            };
            assert_eq!(end.upper_at(x, 1.0).0, full, "at x = {x}");
        }
        let kept = envelope(lines.clone(), 10.0, true);
        for x in [0.0, 1.0, 2.5, 4.0, 7.0, 10.0] {
            let full = lines
                .iter()
                .map(|l| l.at(x))
                .fold(f64::NEG_INFINITY, f64::max);
            let end = EndLimits {
                lower: kept.clone(),
                ..EndLimits::default()
            };
            assert_eq!(end.lower_at(x, 1.0).0, full, "at x = {x}");
        }
    }

    /// The envelope as the hull of the lines sorted by slope (the way [`envelope`] once
    /// worked it out), on every line, to hold the walk to.
    fn sorted_hull(lines: Vec<Line>, reach: f64, max: bool) -> Vec<Line> {
        let reach = if reach.is_finite() { reach } else { 1e12 };
        // A min-envelope of the lines, negated for a max.
        let sign = if max { -1.0 } else { 1.0 };
        let mut lines: Vec<Line> = lines
            .into_iter()
            .map(|l| Line {
                alpha: sign * l.alpha,
                beta: sign * l.beta,
                ..l
            })
            .collect();
        // Over increasing x the minimal line's slope falls: sort by slope, steepest first.
        lines.sort_by(|a, b| b.beta.total_cmp(&a.beta).then(a.alpha.total_cmp(&b.alpha)));
        lines.dedup_by(|next, kept| next.beta == kept.beta);
        let cross = |a: &Line, b: &Line| (b.alpha - a.alpha) / (a.beta - b.beta);
        let mut hull: Vec<Line> = Vec::with_capacity(lines.len());
        for l in lines {
            while let Some(last) = hull.last() {
                // The newcomer (smaller slope) is below `last` from x = cross onwards.
                let x = cross(last, &l);
                if x <= 0.0 {
                    hull.pop();
                    continue;
                }
                if hull.len() >= 2 && x <= cross(&hull[hull.len() - 2], last) {
                    hull.pop();
                    continue;
                }
                break;
            }
            if hull.is_empty() || cross(hull.last().expect("non-empty"), &l) < reach {
                hull.push(l);
            }
        }
        hull.into_iter()
            .map(|l| Line {
                alpha: sign * l.alpha,
                beta: sign * l.beta,
                ..l
            })
            .collect()
    }

    /// The walked envelope is the sorted hull's, line for line, on spread-out lines, on a
    /// crowd of nearly equal ones (the whole dragon on one coil) and on exact repeats (a
    /// straight, where every handle has the same ratio).
    #[test]
    fn the_walked_envelope_is_the_sorted_hull() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut uniform = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for trial in 0..400 {
            let spread = [1.0, 1e-3, 1e-7, 0.0][trial % 4];
            let count = [2, 3, 7, 224][trial / 4 % 4];
            let lines: Vec<Line> = (0..count)
                .map(|i| {
                    let repeat = trial % 8 >= 4 && i % 3 == 1;
                    let (a, b) = if repeat {
                        (0.5, 0.0)
                    } else {
                        (0.5 * (1.0 + spread * uniform()), spread * (uniform() - 0.5))
                    };
                    Line {
                        alpha: a,
                        beta: b,
                        handle: i,
                    }
                })
                .collect();
            for max in [false, true] {
                for reach in [0.5, 8.0, f64::INFINITY] {
                    assert_eq!(
                        envelope(lines.clone(), reach, max),
                        sorted_hull(lines.clone(), reach, max),
                        "trial {trial}, reach {reach}, max {max}"
                    );
                }
            }
        }
    }

    #[test]
    fn hermite_reproduces_a_cubic() {
        let f = |t: f64| 1.0 + 0.3 * t - 0.2 * t * t + 0.05 * t * t * t;
        let df = |t: f64| 0.3 - 0.4 * t + 0.15 * t * t;
        let h = [f(0.0), df(0.0), f(1.0), df(1.0)];
        for l in [0.0, 0.2, 0.5, 0.9, 1.0] {
            assert!((hermite(&h, l) - f(l)).abs() < 1e-15);
        }
    }

    /// The claim [`subdivide_accels`] rests on: a piece's quintic, rebuilt from the modelled
    /// ratios and slopes at its own start, middle and end, is the interval's quintic over that
    /// piece, so the shared model and a piece's own agree.
    #[test]
    fn a_piece_of_a_quintic_model_is_the_same_quintic() {
        let d = 0.02;
        let r = |s: f64| 1.2 + 3.0 * s - 40.0 * s * s + 900.0 * s.powi(3) - 2e4 * s.powi(5);
        let dr = |s: f64| 3.0 - 80.0 * s + 2700.0 * s * s - 1e5 * s.powi(4);
        // A second handle, not modelled, is left at zero.
        let state = |s: f64| StationState {
            sigma: s,
            ratios: vec![r(s), 0.9],
            slopes_before: vec![dr(s), 0.1],
            slopes_after: vec![dr(s), 0.1],
            ..StationState::default()
        };
        let (a, m, b) = (state(0.0), state(0.5 * d), state(d));
        let count = 2 * ACCEL_PIECES;
        let (between, models) = modelled_states([&a, &m, &b], d, count, &[true, false]);
        assert_eq!(between.len(), count - 2);
        let mut states: Vec<&StationState> = between.iter().collect();
        states.insert(count / 2 - 1, &m);
        states.insert(0, &a);
        states.push(&b);
        for (j, st) in states.iter().enumerate() {
            let s = d * j as f64 / count as f64;
            assert!((st.sigma - s).abs() < 1e-15, "station {j}");
            assert!((st.ratios[0] - r(s)).abs() < 1e-13, "ratio at {s}");
            assert!((st.slopes_after[0] - dr(s)).abs() < 1e-10, "slope at {s}");
            if ![0, count / 2, count].contains(&j) {
                assert_eq!((st.ratios[1], st.slopes_after[1]), (0.0, 0.0));
            }
        }
        for j in 0..ACCEL_PIECES {
            let [pa, pm, pb] = [states[2 * j], states[2 * j + 1], states[2 * j + 2]];
            let piece_d = d / ACCEL_PIECES as f64;
            let own = ModelSpan::whole(piece_d).quintic(
                [pa.ratios[0], pm.ratios[0], pb.ratios[0]],
                [pa.slopes_after[0], pm.slopes_after[0], pb.slopes_before[0]],
            );
            let shared = ModelSpan {
                span_m: d,
                from: j as f64 / ACCEL_PIECES as f64,
                width: 1.0 / ACCEL_PIECES as f64,
            };
            for l in [0.0, 0.13, 0.5, 0.77, 1.0] {
                let (r1, s1) = ModelSpan::whole(piece_d).at(&own, l);
                let (r2, s2) = shared.at(&models[0], l);
                assert!(
                    (r1 - r2).abs() < 1e-13 && (s1 - s2).abs() < 1e-9,
                    "piece {j} at {l}"
                );
            }
        }
    }

    #[test]
    fn bad_limits_name_their_key() {
        let cases = [
            (
                TempoLimits {
                    max_handle_accel_m_s2: 0.0,
                    ..Default::default()
                },
                "tempo.max_handle_accel_m_s2",
            ),
            (
                TempoLimits {
                    max_handle_accel_m_s2: f64::NAN,
                    ..Default::default()
                },
                "tempo.max_handle_accel_m_s2",
            ),
            (
                TempoLimits {
                    max_handle_speed_m_s: f64::NAN,
                    ..Default::default()
                },
                "tempo.max_handle_speed_m_s",
            ),
            (
                TempoLimits {
                    max_head_speed_m_s: Some(2.5),
                    ..Default::default()
                },
                "tempo.max_head_speed_m_s",
            ),
        ];
        for (limits, key) in cases {
            match check_limits(&limits, STATION_STEP_M) {
                Err(TempoError::Limit { key: k, .. }) => assert_eq!(k, key),
                other => panic!("{limits:?}: {other:?}"),
            }
        }
    }
}
