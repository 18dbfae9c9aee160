//! The acceleration limit between stations. The passes impose it at both ends of each
//! interval; inside, every interval with a handle within 2 % of it at either end is checked
//! densely. The formation is placed exactly at the interval's ends and middle; each handle
//! that comes near the limit there is modelled by the quintic Hermite interpolant of its
//! exact ratio and slope at the three points (see `hermite`), and its rate of change of speed
//! r′ᵢx + rᵢα under the plan is searched densely for its largest magnitude. Where that
//! exceeds the limit, the interval's limit is scaled down by the excess and the passes run
//! again.
//!
//! A check keeps the models of the handles that came near the limit ([`AccelCheck`]), so the
//! later passes check again without placing formations while a bound on how far the plan
//! moved shows that the other handles stay clear.

use std::sync::Arc;

use super::Planner;
use super::constraints::{EndLimits, Interval};
use super::grid::StationState;
use super::hermite::ModelSpan;
use super::passes::{IntervalPlan, Passes};
use super::speed_check::{SAMPLES, sampled_peak};
use crate::chain::PlaceError;

/// A handle whose screen value (its largest sampled rate plus its second difference, as a
/// share of the limit) reaches this is kept by [`AccelCheck`].
const NEAR_LIMIT: f64 = 0.99;

/// A handle whose screen value stays below this cannot reach the limit inside its interval.
const SCREEN_CLEAR: f64 = 1.0 - 1e-4;

/// The smallest scale the acceleration check puts on an interval's limit (the envelopes are
/// kept over twice the reach for it).
const MIN_ACCEL_SCALE: f64 = 0.5;

/// How far above the acceleration limit the checked plan may come (relative): well inside
/// the 1e-6 asked of the written plan.
const ACCEL_CHECK_TOLERANCE: f64 = 1e-9;

/// What the acceleration check keeps of an interval it has placed formations for, so that
/// it can check the interval again under a changed plan without placing them again.
///
/// It keeps the quintic models, from the exact ratios and slopes at the interval's ends and
/// middle, of every handle whose screen value reached [`NEAR_LIMIT`] under the plan it was
/// built for, and of the others only the largest screen value (see [`screen_rates`]). Each
/// handle's rate r′ᵢx + rᵢα is linear in the plan's (xₐ, αₐ, α_b), so at the three points a
/// change of plan moves it by at most the bound of [`AccelCheck::drift`]; while that cannot
/// lift the others to the screen's threshold, the kept handles decide the check exactly as
/// a fresh one would.
#[derive(Clone, Debug)]
pub(super) struct AccelCheck {
    /// The plan (xₐ, αₐ, α_b) it was built for.
    built: [f64; 3],
    /// The plan it last searched the kept handles under, and the largest rate it found.
    searched: [f64; 3],
    searched_peak: f64,
    /// The interval's ratio model.
    model: ModelSpan,
    /// The quintic models of the handles near the limit; the pieces of one cut interval
    /// share theirs (see `subdivision`).
    near: Arc<[[f64; 6]]>,
    /// The largest screen value of the other handles.
    rest_screen: f64,
    /// The largest |r| and |r′| of any handle inside the interval (from the three exact
    /// states, with a quarter more for what lies between them).
    ratio_max: f64,
    slope_max: f64,
}

impl AccelCheck {
    /// This check for a part of its interval, on `model`, built for the part's `plan`, with
    /// the near handles' models `near`: a cut interval's pieces share their screen, and each
    /// is searched when the check next asks.
    pub(super) fn for_part(
        &self,
        plan: IntervalPlan,
        model: ModelSpan,
        near: Arc<[[f64; 6]]>,
    ) -> Self {
        Self {
            built: plan.key(),
            searched: plan.key(),
            model,
            near,
            ..self.clone()
        }
    }

    /// The largest change, as a share of the limit `accel`, that `plan` makes to any
    /// handle's rate at the three points against the plan `from`, on an interval `d` long.
    fn drift(&self, from: [f64; 3], plan: IntervalPlan, d: f64, accel: f64) -> f64 {
        let dx = (plan.x_a - from[0]).abs();
        let (da, db) = (
            (plan.alpha_a - from[1]).abs(),
            (plan.alpha_b - from[2]).abs(),
        );
        // x moves by at most |Δxₐ| + Δ(|Δαₐ| + |Δα_b|) inside, α by max(|Δαₐ|, |Δα_b|).
        (self.slope_max * (dx + d * (da + db)) + self.ratio_max * da.max(db)) / accel
    }

    /// Whether the kept handles decide the check under `plan`: the others' screen values,
    /// moved by five times the drift (once for the sampled rate, four times for its second
    /// difference), stay clear of the limit.
    fn covers(&self, plan: IntervalPlan, d: f64, accel: f64) -> bool {
        let drift = self.drift(self.built, plan, d, accel);
        drift.is_finite() && self.rest_screen + 5.0 * drift < SCREEN_CLEAR
    }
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

impl Planner<'_> {
    /// The between-stations acceleration check over every interval where some handle is
    /// within 2 % of the acceleration limit at either end. An interval checked before is
    /// checked again from what its [`AccelCheck`] kept, without formations, when that
    /// decides it. Returns how many intervals it scaled.
    pub(super) fn tighten_accels(
        &self,
        intervals: &mut [Interval],
        plan: &Passes,
        checks: &mut [Option<AccelCheck>],
    ) -> Result<usize, PlaceError> {
        let accel = self.limits.max_handle_accel_m_s2;
        if !accel.is_finite() {
            return Ok(0);
        }
        let candidates = accel_candidates(intervals, plan, accel);
        let (ivs, kept) = (&*intervals, &*checks);
        let results: Vec<(usize, f64, Kept)> =
            self.in_parallel(candidates.len(), |eval, range| {
                let mut out = Vec::with_capacity(range.len());
                // The state at the end of the last interval placed, which starts the next.
                let mut carried: Option<StationState> = None;
                for &k in &candidates[range] {
                    let iv = &ivs[k];
                    let d = iv.delta();
                    let covering = kept[k].as_ref().filter(|c| c.covers(plan.on(k), d, accel));
                    if let Some(check) = covering {
                        let (peak, searched) = largest_rate_kept(check, plan.on(k), d, accel);
                        let kept = if searched {
                            Kept::Searched(peak)
                        } else {
                            Kept::Same
                        };
                        out.push((k, peak, kept));
                        continue;
                    }
                    let [left, mid, right] = eval.exact_states(iv, carried.take())?;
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
            let scale = (iv.accel_scale / (ratio * (1.0 + ACCEL_CHECK_TOLERANCE)))
                .clamp(MIN_ACCEL_SCALE, 1.0);
            iv.accel_scale = scale;
            for end in &mut iv.ends {
                end.feasible = end.accel.feasible_at(scale);
            }
        }
        Ok(scaled)
    }
}

/// The intervals with a handle within 2 % of the acceleration limit at either end.
pub(super) fn accel_candidates(intervals: &[Interval], plan: &Passes, accel: f64) -> Vec<usize> {
    let near = |end: &EndLimits, x: f64, alpha: f64, scale: f64| {
        let slack = 0.02 * accel;
        end.upper_at(x, scale).0 - alpha <= slack || alpha - end.lower_at(x, scale).0 <= slack
    };
    (0..intervals.len())
        .filter(|&k| {
            let iv = &intervals[k];
            let [a, b] = &iv.ends;
            near(&a.accel, plan.x[k], plan.alpha_a[k], iv.accel_scale)
                || near(&b.accel, plan.x[k + 1], plan.alpha_b[k], iv.accel_scale)
        })
        .collect()
}

/// What a screen of every handle's rate at an interval's start, middle and end finds.
pub(super) struct Screened {
    /// The check, with no models yet and no search.
    pub(super) check: AccelCheck,
    /// The largest sampled rate.
    sampled: f64,
    /// The handles near the limit, in order.
    pub(super) near: Vec<u32>,
    /// Those of them to search: screen value, rate at the start, and index in `near`.
    to_search: Vec<(f64, f64, usize)>,
}

/// Screen every handle's rate |r′ᵢx + rᵢα| / A at the start, middle and end of an interval of
/// length `d` under `plan`: the handles whose screen value reaches [`NEAR_LIMIT`] are near
/// the limit and kept, and the others leave only their largest screen value.
pub(super) fn screen_rates(
    states: [&StationState; 3],
    d: f64,
    plan: IntervalPlan,
    accel: f64,
) -> Screened {
    let [a, m, b] = states;
    let mut check = AccelCheck {
        built: plan.key(),
        searched: plan.key(),
        searched_peak: f64::INFINITY,
        model: ModelSpan::whole(d),
        near: Arc::new([]),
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

/// The largest of three sampled rates, and the screen value: that plus their second
/// difference. A handle inside the limit at all three points, with a second difference too
/// small to lift it there in between, cannot reach the limit inside: the parabola through
/// the three points rises at most |Δ²|/8 above them, and this allows eight times that.
fn screen_of(ea: f64, em: f64, eb: f64) -> (f64, f64) {
    let sampled = ea.max(em).max(eb);
    (sampled, sampled + (ea - 2.0 * em + eb).abs())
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
        .map(|&i| model.quintic_of(states, i as usize))
        .collect();
    let rates = Rates {
        model,
        plan,
        d,
        accel,
    };
    let worst = search_by_screen(sampled, to_search, |ea, j| rates.searched(&models[j], ea));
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
    let rates = Rates {
        model: check.model,
        plan,
        d,
        accel,
    };
    let mut peak = 0.0_f64;
    let mut to_search = Vec::new();
    for (j, q) in check.near.iter().enumerate() {
        let (sampled, screen, ea) = rates.sampled(q);
        peak = peak.max(sampled);
        if screen >= SCREEN_CLEAR {
            to_search.push((screen, ea, j));
        }
    }
    let peak = search_by_screen(peak, to_search, |ea, j| rates.searched(&check.near[j], ea));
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

/// A handle's rate |r′x + rα| / A on its quintic ratio model on `model`, under the plan of
/// an interval `d` long.
#[derive(Clone, Copy)]
struct Rates {
    model: ModelSpan,
    plan: IntervalPlan,
    d: f64,
    accel: f64,
}

impl Rates {
    /// The rate of the handle modelled by `q` at fraction `l` of the interval.
    #[inline]
    fn at(&self, q: &[f64; 6], l: f64) -> f64 {
        let (r, s) = self.model.at(q, l);
        (s * self.plan.x_at(self.d, l) + r * self.plan.alpha_at(l)).abs() / self.accel
    }

    /// The largest of its rates at the interval's ends and middle, its screen value (that
    /// plus their second difference) and its rate at the start.
    fn sampled(&self, q: &[f64; 6]) -> (f64, f64, f64) {
        let (ea, em, eb) = (self.at(q, 0.0), self.at(q, 0.5), self.at(q, 1.0));
        let (sampled, screen) = screen_of(ea, em, eb);
        (sampled, screen, ea)
    }

    /// Its largest rate inside, searched densely from its value `ea` at the start (its value
    /// at the end is sampled by the caller). The rate is flat at its peak: 1e-7 in λ leaves
    /// its value exact to ~1e-14.
    fn searched(&self, q: &[f64; 6], ea: f64) -> f64 {
        sampled_peak(|l| self.at(q, l), ea, SAMPLES - 1, 1e-7)
    }
}
