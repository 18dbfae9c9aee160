//! The tempo plan: the fastest head-speed schedule along a route that keeps every handle's
//! speed at most V and every handle's rate of change of speed within ±A.
//!
//! # The model
//!
//! With the head at station σ moving at v, handle i moves at rᵢ(σ)·v and its speed changes at
//! aᵢ = r′ᵢ(σ)·x + rᵢ(σ)·α, where x = v² and α = dv/dt = x′/2 is the head's acceleration.
//! Both limits, rᵢ²x ≤ V² and −A ≤ aᵢ ≤ A, are linear in (x, α). The ratios are the exact
//! rigid-bench ratios of question 5 and their slopes r′ᵢ come from
//! [`ratio_slopes`](crate::ratio_slopes), exactly.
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
//! On each interval between stations the head's acceleration α is linear in σ, so x is
//! quadratic. Both limits are imposed at both ends of every interval ("first-order
//! interpolation" in TOPP-RA's terms); a backward pass gives each station the largest x from
//! which the end is still reachable, and a forward pass takes the largest admissible α at
//! every station, which TOPP-RA shows is time-optimal for the discretised problem. Unlike
//! TOPP-RA, the plan then checks both limits between its stations and tightens or cuts the
//! intervals where they fail, until none does.
//!
//! With A = ∞ the plan is the envelope V / max rᵢ; held constant, it is question 5's speed,
//! which [`plan_tempo`] reports beside the plan from [`speed_limit`].
//!
//! # The files, in the order of the plan
//!
//! - here, the limits, the plan's public types and the driver, [`plan_tempo`];
//! - `profile`: the finished plan, its stations' times and lookups by station or time;
//! - `grid`: the station grid, cut at kinks and corners, and the formations it places;
//! - `constraints`: both limits as lines in (x, α) at an interval's ends;
//! - `envelope`: those lines pruned to their envelopes;
//! - `passes`: the backward and forward reachability passes;
//! - `hermite`: the cubic and quintic models of the ratios between stations;
//! - `speed_check`: the speed limit inside each interval;
//! - `accel_check`: the acceleration limit inside each interval;
//! - `subdivision`: where and how intervals are cut finer.
//!
//! And the sectioned plan, a few constant speeds a team can hold, built on the same planner:
//!
//! - `sections`: the family of sectioned schedules, the choice of bounds and speeds, and how
//!   far from optimal it is, with its driver [`plan_sections`];
//! - `ceiling`: the constant-speed ceiling along the span, from the exact plan's intervals;
//! - `head_steps`: the stepped cap on the head's speed the planner runs under;
//! - `range_min`: the least of any run of a list, which the choice of sections asks.

mod accel_check;
mod ceiling;
mod constraints;
mod envelope;
mod grid;
mod head_steps;
mod hermite;
mod passes;
mod profile;
mod range_min;
mod sections;
mod speed_check;
mod subdivision;
#[cfg(test)]
mod tests;

pub use sections::{
    AUTO_WITHIN, BOUND_STEP_M, MAX_SECTIONS, Section, SectionCount, SectionedPlan,
    beats_per_minute, check_beats, plan_sections,
};

use crate::chain::{Dragon, PlaceError};
use crate::error::{InputError, Quantity, Role, Subject};
use crate::route::Route;
use crate::solve::perform::{ChainJump, PerformError, Performance, SpeedLimit, speed_limit};

use accel_check::AccelCheck;
use constraints::Interval;
use grid::{BuiltGrid, COARSE_FACTOR};
use head_steps::HeadSteps;
use passes::{Passes, passes};

/// Default largest distance between the plan's stations, in metres of head travel.
pub const STATION_STEP_M: f64 = 0.02;

/// The most stations a plan may have.
pub const MAX_STATIONS: f64 = 5e6;

/// The most passes of the between-stations checks.
const MAX_REFINEMENTS: usize = 24;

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

/// Why a plan cannot be made.
#[derive(Clone, Debug, PartialEq)]
pub enum TempoError {
    /// A limit is unusable (bad input): which of the plan's quantities, and why.
    Limit(InputError),
    /// The performance itself cannot be analysed.
    Perform(PerformError),
    /// The chain cannot follow the route: some handle's speed grows without bound.
    ChainJump(ChainJump),
}

impl std::fmt::Display for TempoError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Limit(e) => e.fmt(f),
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

/// The error for the plan's quantity `role`.
fn bad_limit(role: Role, reason: String) -> TempoError {
    TempoError::Limit(InputError::new(Quantity::new(Subject::Tempo, role), reason))
}

fn check_limits(limits: &TempoLimits, station_step_m: f64) -> Result<(), TempoError> {
    let v = limits.max_handle_speed_m_s;
    if !(v.is_finite() && v > 0.0) {
        return Err(bad_limit(
            Role::HandleSpeedLimit,
            format!("must be a positive number of m/s, got {v}"),
        ));
    }
    let a = limits.max_handle_accel_m_s2;
    if a.is_nan() || a <= 0.0 {
        return Err(bad_limit(
            Role::HandleAccelLimit,
            format!("must be a positive number of m/s² (inf for no limit), got {a}"),
        ));
    }
    if let Some(h) = limits.max_head_speed_m_s {
        if !(h.is_finite() && h > 0.0) {
            return Err(bad_limit(
                Role::HeadSpeedLimit,
                format!("must be a positive number of m/s, got {h}"),
            ));
        }
        if h > v {
            return Err(bad_limit(
                Role::HeadSpeedLimit,
                format!(
                    "{h} m/s is above the handle speed limit of {v} m/s, and the head is a handle"
                ),
            ));
        }
    }
    if !(station_step_m.is_finite() && station_step_m > 0.0) {
        return Err(bad_limit(
            Role::StationStep,
            format!("must be a positive number of metres, got {station_step_m}"),
        ));
    }
    Ok(())
}

/// What every step of the plan works on: the route, the dragon on it and the limits.
#[derive(Clone, Copy)]
struct Planner<'a> {
    route: &'a Route,
    dragon: &'a Dragon,
    limits: &'a TempoLimits,
    /// The stepped cap on the head's speed of a sectioned plan.
    steps: Option<&'a HeadSteps>,
}

/// Plan the fastest tempo for performance `p` under `limits`, with stations at most
/// `station_step_m` apart ([`STATION_STEP_M`] by default). The span is `p`'s.
pub fn plan_tempo(
    p: &Performance,
    limits: &TempoLimits,
    station_step_m: f64,
) -> Result<TempoPlan, TempoError> {
    plan_stepped(p, limits, station_step_m, None, false).map(|(plan, _, _)| plan)
}

/// The span of `p` as head stations, and the number of stations `station_step_m` apart over
/// it, after checking `limits`.
fn span_and_count(
    p: &Performance,
    limits: &TempoLimits,
    station_step_m: f64,
) -> Result<((f64, f64), f64), TempoError> {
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
        return Err(bad_limit(
            Role::StationStep,
            format!(
                "{station_step_m} m over a {:.0} m span needs {count:.0} stations, more than {MAX_STATIONS:.0}",
                s1 - s0
            ),
        ));
    }
    Ok(((s0, s1), count))
}

/// What [`plan_stepped`] is given besides the limits: the head's stepped cap, the best
/// constant speed already found (the exact plan's) and the grid the exact plan built, or
/// none of them.
struct Stepped<'a> {
    steps: &'a HeadSteps,
    constant_head_speed_m_s: f64,
    built: &'a BuiltGrid,
}

/// The plan of [`plan_tempo`], under the stepped head cap of `stepped` when given, its final
/// intervals and, when `keep_built`, the grid as built before the plan refined it. With a
/// stepped cap the grid also has a station at every inner bound, its intervals come from the
/// exact plan's grid, and the best constant speed is the one given instead of a search of its
/// own.
fn plan_stepped(
    p: &Performance,
    limits: &TempoLimits,
    station_step_m: f64,
    stepped: Option<Stepped>,
    keep_built: bool,
) -> Result<(TempoPlan, Vec<Interval>, Option<BuiltGrid>), TempoError> {
    let ((s0, s1), count) = span_and_count(p, limits, station_step_m)?;
    let mut held = p.clone();
    held.max_handle_speed_m_s = limits.max_handle_speed_m_s;
    let coarse = ((count / COARSE_FACTOR as f64).ceil() as usize).max(1);
    let grid: Vec<f64> = (0..=coarse)
        .map(|k| s0 + (s1 - s0) * k as f64 / coarse as f64)
        .collect();
    let planner = Planner {
        route: &p.route,
        dragon: &p.dragon,
        limits,
        steps: stepped.as_ref().map(|st| st.steps),
    };
    // Question 5's constant speed runs on one thread of its own beside the grid, which keeps
    // every core busy; its errors come first, as if it had run first.
    let (constant, intervals) = std::thread::scope(|scope| {
        let given = stepped.as_ref().map(|st| st.constant_head_speed_m_s);
        let held = &held;
        let constant = scope.spawn(move || match given {
            Some(v) => Ok(Ok(v)),
            None => speed_limit(held).map(|s| match s {
                SpeedLimit::Bounded { head_speed_m_s, .. } => Ok(head_speed_m_s),
                SpeedLimit::Unbounded(j) => Err(j),
            }),
        });
        let intervals = match &stepped {
            Some(st) => {
                debug_assert_eq!(
                    st.built.grid, grid,
                    "a stepped plan keeps the exact one's span"
                );
                planner.intervals_under_steps(st.built, st.steps)
            }
            None => planner.build_intervals(&grid),
        };
        let constant = constant.join().expect("the constant-speed search panicked");
        (constant, intervals)
    });
    let constant = constant
        .map_err(TempoError::Perform)?
        .map_err(TempoError::ChainJump)?;
    let constant = limits
        .max_head_speed_m_s
        .map_or(constant, |h| h.min(constant));
    let intervals = intervals?;
    let kink_stations = intervals.iter().filter(|iv| iv.ends_at_kink).count();
    let envelope_time_s = intervals.iter().map(Interval::envelope_time_s).sum();

    let built = keep_built.then(|| BuiltGrid {
        grid,
        intervals: intervals.clone(),
    });
    let (intervals, plan, refinements) = planner.refine(intervals)?;
    let profile = profile::Profile::of(&intervals, &plan, s1);
    if !profile.time_s.is_finite() {
        return Err(TempoError::Perform(PerformError::Span(
            "the head cannot move on the span under these limits".into(),
        )));
    }
    let plan = TempoPlan {
        stations: profile.stations,
        head_accel_m_s2: profile.head_accel_m_s2,
        time_s: profile.time_s,
        envelope_time_s,
        constant_head_speed_m_s: constant,
        constant_time_s: (s1 - s0) / constant,
        span_m: (s0, s1),
        refinements,
        kink_stations,
    };
    Ok((plan, intervals, built))
}

impl Planner<'_> {
    /// Run the passes over `intervals`, then check the plan between stations and cut or
    /// tighten the intervals where it fails, until it passes (or after
    /// [`MAX_REFINEMENTS`] passes of the checks). Returns the intervals, their plan and
    /// how many passes of the checks tightened some interval.
    fn refine(
        &self,
        mut intervals: Vec<Interval>,
    ) -> Result<(Vec<Interval>, Passes, usize), PlaceError> {
        let limits = self.limits;
        let mut refinements = 0;
        // What the acceleration check keeps of each interval it placed formations for.
        let mut checks: Vec<Option<AccelCheck>> = vec![None; intervals.len()];
        loop {
            let plan = passes(&intervals, limits);
            if refinements >= MAX_REFINEMENTS {
                return Ok((intervals, plan, refinements));
            }
            // Where the plan changes what binds it inside a plain coarse interval (setting
            // off, braking, reaching or leaving the envelope), cut that interval to the fine
            // step; at a start or a stop at rest, also grade the cuts geometrically towards
            // the resting end, so that a short burst of acceleration is resolved however
            // short it is.
            let which = subdivision::transitions(&intervals, &plan, limits);
            if !which.is_empty() {
                (intervals, checks) = self.split_intervals(intervals, checks, &which)?;
                continue;
            }
            // The speed check needs no formation: settle it before checking accelerations,
            // so that the expensive check sees a plan that only it will still move.
            self.model_close_speeds(&mut intervals, &plan)?;
            let mut split = Vec::new();
            if speed_check::tighten_speeds(&mut intervals, &plan, limits, &mut split) {
                if !split.is_empty() {
                    let which: Vec<(usize, Vec<f64>)> = split
                        .iter()
                        .map(|&(k, n)| (k, (1..n).map(|j| j as f64 / n as f64).collect()))
                        .collect();
                    (intervals, checks) = self.split_intervals(intervals, checks, &which)?;
                }
                refinements += 1;
                continue;
            }
            // Where the acceleration limit binds, the plan's quadratic x loses O(Δ²) against
            // the curved exact schedule: cut those intervals, from the formations the check
            // would place anyway, before checking them.
            let fresh = subdivision::to_subdivide(&intervals, &plan, &checks, limits);
            if !fresh.is_empty() {
                (intervals, checks) = self.subdivide_accels(intervals, checks, &fresh, &plan)?;
                refinements += 1;
                continue;
            }
            if self.tighten_accels(&mut intervals, &plan, &mut checks)? == 0 {
                return Ok((intervals, plan, refinements));
            }
            refinements += 1;
        }
    }
}
