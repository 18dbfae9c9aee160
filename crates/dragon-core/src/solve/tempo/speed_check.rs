//! The speed limit between stations. Inside an interval x is quadratic and rᵢ is not, so
//! the limit can fail between two stations that keep it. Each interval near its speed caps
//! has its fastest handles (those within 1e-3 of the largest ratio, six at most) modelled by
//! cubic Hermite interpolants (see `hermite`), and the largest rᵢ²x/V² inside is found by
//! sampling and golden-section search. Where that comes within [`SPEED_MODEL_MARGIN`] of 1,
//! the formation is placed at the middle and quintic models decide instead.
//!
//! Where the peak exceeds 1, that interval's speed caps are scaled down by the excess and the
//! passes run again, until no interval exceeds the limit by more than 1e-10. Where it exceeds
//! 1 by more than [`SPLIT_EXCESS`] (a sharp feature of the envelope inside, which scaling
//! the whole interval would pay for over all of it), the interval is cut instead, into pieces
//! no shorter than [`SPLIT_MIN_M`].

use super::constraints::Interval;
use super::hermite::{ModelSpan, hermite};
use super::passes::Passes;
use super::{Planner, TempoLimits};
use crate::chain::{PlaceError, ratio_slopes};
use crate::roots::golden_max;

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

/// How many equal steps the between-stations checks sample [0, 1] in before refining.
pub(super) const SAMPLES: usize = 16;

/// The largest value of `f` on [0, 1], from `at_zero` (its value at 0), its samples at
/// j / [`SAMPLES`] for j = 1 ..= `last`, and a golden-section search to `tol` around the
/// largest of them.
pub(super) fn sampled_peak(f: impl Fn(f64) -> f64, at_zero: f64, last: usize, tol: f64) -> f64 {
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

/// Whether interval `k`'s plan is near its speed caps at either end, where the speed check
/// looks inside it.
fn near_speed_caps(iv: &Interval, plan: &Passes, k: usize) -> bool {
    let [a, b] = &iv.ends;
    plan.x[k] >= 0.999 * a.cap * iv.shrink || plan.x[k + 1] >= 0.999 * b.cap * iv.shrink
}

/// The largest rᵢ²x / V² inside interval `k` of `plan` over its fastest handles, on their
/// quintic models where the middle was placed and their cubic Hermite models elsewhere.
fn speed_peak_inside(iv: &Interval, plan: &Passes, k: usize, v2: f64) -> f64 {
    let (on, d) = (plan.on(k), iv.delta());
    let x = |lambda: f64| on.x_at(d, lambda) / v2;
    let model = ModelSpan::whole(d);
    let mut worst = 0.0_f64;
    for h in &iv.top {
        let peak = match &h.quintic {
            Some(q) => {
                let excess = |lambda: f64| x(lambda) * model.at(q, lambda).0.powi(2);
                sampled_peak(excess, excess(0.0), SAMPLES, 1e-9)
            }
            None => {
                let excess = |lambda: f64| x(lambda) * hermite(&h.cubic, lambda).powi(2);
                sampled_peak(excess, excess(0.0), SAMPLES, 1e-9)
            }
        };
        worst = worst.max(peak);
    }
    worst
}

/// The speed check's peak of interval `k` under `plan`: the kept one where it was found
/// under the same plan, else worked out.
fn speed_peak_of(iv: &Interval, plan: &Passes, k: usize, v2: f64) -> f64 {
    match iv.speed_peak {
        Some((at, peak)) if at == plan.on(k).key() => peak,
        _ => speed_peak_inside(iv, plan, k, v2),
    }
}

impl Planner<'_> {
    /// Place the formation at the middle of every interval whose speed peak on the cubic
    /// models comes within [`SPEED_MODEL_MARGIN`] of the limit (and is not to be cut), and
    /// give its fastest handles quintic models from their exact ratios and slopes at its ends
    /// and there.
    pub(super) fn model_close_speeds(
        &self,
        intervals: &mut [Interval],
        plan: &Passes,
    ) -> Result<(), PlaceError> {
        let v2 = self.limits.max_handle_speed_m_s.powi(2);
        self.refresh_speed_peaks(intervals, plan, v2)?;
        let close: Vec<usize> = (0..intervals.len())
            .filter(|&k| {
                let iv = &intervals[k];
                if iv.middle_modelled() || iv.top.is_empty() || !near_speed_caps(iv, plan, k) {
                    return false;
                }
                let peak = speed_peak_of(iv, plan, k, v2);
                peak > 1.0 - SPEED_MODEL_MARGIN && peak <= 1.0 + SPLIT_EXCESS
            })
            .collect();
        let ivs = &*intervals;
        let models: Vec<Vec<[f64; 6]>> = self.in_parallel(close.len(), |eval, range| {
            let mut out = Vec::with_capacity(range.len());
            for &k in &close[range] {
                let iv = &ivs[k];
                let d = iv.delta();
                eval.formation.place(eval.route, eval.dragon, iv.middle())?;
                let mut slopes = vec![0.0; eval.formation.handles().len()];
                ratio_slopes(eval.route, eval.formation.handles(), None, &mut slopes);
                let handles = eval.formation.handles();
                let model = ModelSpan::whole(d);
                out.push(
                    iv.top
                        .iter()
                        .map(|h| {
                            let i = h.handle as usize;
                            let r = handles[i].speed_ratio;
                            let dd = d.max(f64::MIN_POSITIVE);
                            let c = &h.cubic;
                            model.quintic(
                                [c[0], r.abs(), c[2]],
                                [c[1] / dd, r.signum() * slopes[i], c[3] / dd],
                            )
                        })
                        .collect(),
                );
            }
            Ok(out)
        })?;
        for (k, quintics) in close.into_iter().zip(models) {
            let iv = &mut intervals[k];
            for (h, q) in iv.top.iter_mut().zip(quintics) {
                h.quintic = Some(q);
            }
            iv.speed_peak = None;
        }
        self.refresh_speed_peaks(intervals, plan, v2)
    }

    /// Work out (on every core) the speed peak of each interval near its caps whose plan
    /// moved since its last check, and keep it.
    fn refresh_speed_peaks(
        &self,
        intervals: &mut [Interval],
        plan: &Passes,
        v2: f64,
    ) -> Result<(), PlaceError> {
        let ivs = &*intervals;
        let found: Vec<Option<([f64; 3], f64)>> = self.in_parallel(ivs.len(), |_, range| {
            Ok(range
                .map(|k| {
                    let iv = &ivs[k];
                    let key = plan.on(k).key();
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
}

/// The between-stations speed check: scale down the caps of every interval where a fast
/// handle's modelled ratio exceeds the limit inside, or list it in `split` with the number
/// of pieces to cut it into where it exceeds the limit by more than [`SPLIT_EXCESS`].
/// Returns whether any changed.
pub(super) fn tighten_speeds(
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
            let [a, b] = &iv.ends;
            let level = (xa / a.cap).max(xb / b.cap).min(iv.shrink);
            iv.shrink = level / (worst * (1.0 + 1e-12));
            changed = true;
        }
    }
    changed
}
